//! From tokens to the syntax tree, checking each line against the command
//! table.
//!
//! Each logical line is parsed on its own: an error ends that line, is
//! recorded, and parsing goes on with the next line, so one run reports
//! every bad line of a file. Within a line the first problem is reported.

use crate::ast::{Check, Command, Glib, Num, Op, Prop, Scalar, Slider, UniformDecl, Value, Vector, Word};
use crate::commands::{self, ArgKind, KeySpec, Spec, ValueKind};
use crate::diag::{Error, ErrorKind, suggest};
use crate::lex::{self, Delim, Line, Token, TokenKind, parse_number};
use crate::source::{Source, Span};

/// Parses a GLIB file. On failure the error carries every problem found.
pub fn parse(source: &Source) -> Result<Glib, Error> {
    let mut errors = Vec::new();
    let header = check_header(source, &mut errors);
    if !errors.is_empty() && looks_binary(source.text()) {
        // An image or a program given as the scene: one error, not one per
        // "line" of bytes.
        return Err(Error::at(source, header, ErrorKind::NotText));
    }
    let (lines, lex_errors) = lex::lex(source);
    errors.extend(lex_errors);
    let mut warnings = Vec::new();
    let mut commands = Vec::new();
    for line in lines.iter().filter(|l| !l.broken) {
        let mut parser = Parser { source, tokens: &line.tokens, pos: 0, line, warnings: Vec::new() };
        match parser.command() {
            Ok(command) => commands.push(command),
            Err(error) => errors.push(error),
        }
        warnings.append(&mut parser.warnings);
    }
    match Error::combine(errors) {
        Some(error) => Err(error),
        None => Ok(Glib { header, commands, warnings }),
    }
}

/// Whether the start of `text` holds control characters that no text file
/// has (NUL, or any but tab, line feed, form feed and carriage return).
fn looks_binary(text: &str) -> bool {
    text.chars().take(1024).any(|c| c.is_control() && !matches!(c, '\t' | '\n' | '\r' | '\x0c'))
}

/// The `##OpenGL GLIB` line: the first line that is not blank, with any
/// words after it (`##OpenGL GLIB 8`), as glman takes it.
fn check_header(source: &Source, errors: &mut Vec<Error>) -> Span {
    let mut start = 0;
    for line in source.text().split_inclusive('\n') {
        if !line.trim_start_matches('\u{feff}').trim().is_empty() {
            break;
        }
        start += line.len();
    }
    let first = source.text()[start..].lines().next().unwrap_or("");
    let span = Span::new(start, start + first.len());
    let text = first.trim_start_matches('\u{feff}').trim();
    let words: Vec<String> = text.trim_start_matches('#').split_whitespace().map(str::to_ascii_lowercase).collect();
    if !text.starts_with('#') || !words.starts_with(&["opengl".to_string(), "glib".to_string()]) {
        let shown: String = text.chars().take(40).collect();
        errors.push(Error::at(source, span, ErrorKind::MissingHeader(shown)));
    }
    span
}

/// The count `spec` allows that a line of `given` arguments (one at least:
/// a bare command missing all its numbers is an error) reaches by adding
/// numbers only: the smallest above `given` whose arguments after `given`
/// are all numbers.
fn zero_padded(spec: &Spec, given: usize) -> Option<usize> {
    (given + 1..=spec.args.len())
        .filter(|_| given > 0)
        .take_while(|&n| spec.args[n - 1].kind == ArgKind::Num)
        .find(|&n| spec.allows(n))
}

fn is_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn truth(text: &str) -> Option<bool> {
    match text.to_ascii_lowercase().as_str() {
        "true" | "on" | "yes" | "1" => Some(true),
        "false" | "off" | "no" | "0" => Some(false),
        _ => None,
    }
}

/// How an argument is named in a message: identifiers in back-quotes.
fn argument_name(name: &str) -> String {
    if name.contains(' ') { name.to_string() } else { format!("`{name}`") }
}

struct Parser<'a> {
    source: &'a Source,
    tokens: &'a [Token],
    pos: usize,
    line: &'a Line,
    /// What the line writes that glman reads leniently, and how it was read.
    warnings: Vec<(Span, String)>,
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<Token> {
        self.tokens.get(self.pos).copied()
    }

    fn bump(&mut self) -> Option<Token> {
        let token = self.peek();
        self.pos += usize::from(token.is_some());
        token
    }

    fn text(&self, token: Token) -> &'a str {
        self.source.slice(token.span)
    }

    fn error(&self, span: Span, kind: ErrorKind) -> Error {
        Error::at(self.source, span, kind)
    }

    fn expected(&self, token: Token, expected: impl Into<String>) -> Error {
        self.error(token.span, ErrorKind::Expected { expected: expected.into(), found: self.text(token).to_string() })
    }

    /// A word token's text, or a string token's text without its quotes.
    fn word_text(&self, token: Token) -> Option<String> {
        let text = self.text(token);
        match token.kind {
            TokenKind::Word => Some(text.to_string()),
            TokenKind::Str => Some(text.get(1..text.len().saturating_sub(1)).unwrap_or("").to_string()),
            _ => None,
        }
    }

    fn number(&self, token: Token) -> Option<Num> {
        if token.kind != TokenKind::Word {
            return None;
        }
        let text = self.text(token);
        let (value, integer) = parse_number(text).or_else(|| lex::parse_number_prefix(text).map(|(n, _)| n))?;
        Some(Num { value, integer, span: token.span })
    }

    /// [`Parser::number`] for a number the line is read as: one written
    /// with stray characters after it is noted as a warning.
    fn take_number(&mut self, token: Token) -> Option<Num> {
        let num = self.number(token)?;
        let text = self.text(token);
        if let Some(((value, _), stray)) = lex::parse_number_prefix(text) {
            let message =
                format!("`{text}` reads as {value}, as glman's atof reads it: the stray `{stray}` is ignored");
            self.warnings.push((token.span, message));
        }
        Some(num)
    }

    fn starts_scalar(&self, token: Token) -> bool {
        token.kind == TokenKind::Open(Delim::Angle) || self.number(token).is_some()
    }

    fn command(&mut self) -> Result<Command, Error> {
        let Some(first) = self.bump() else {
            return Err(self.error(self.line.span(), ErrorKind::Invalid("empty line".into())));
        };
        let Some(name) = self.word_text(first).filter(|_| first.kind == TokenKind::Word) else {
            return Err(self.expected(first, "a command"));
        };
        let Some(spec) = commands::lookup(&name) else {
            let suggestion = suggest(&name, commands::all_names());
            return Err(self.error(first.span, ErrorKind::UnknownCommand { name, suggestion }));
        };
        let name = Word { text: name, span: first.span };
        let args = self.positional(spec, &name)?;
        let mut props = Vec::new();
        let mut uniforms = Vec::new();
        if spec.uniforms {
            uniforms = self.uniforms(spec)?;
        } else {
            self.props(spec, &mut props)?;
        }
        Ok(Command { op: spec.op, name, args, props, uniforms, span: self.line.span() })
    }

    fn positional(&mut self, spec: &'static Spec, name: &Word) -> Result<Vec<Value>, Error> {
        let mut args = Vec::new();
        // glman reads a colour in brackets or braces as well as bare:
        // `Color [1 0 0]`, `Background {1. 1. 1.}`.
        let grouped = self.peek().is_some_and(|t| matches!(t.kind, TokenKind::Open(Delim::Bracket | Delim::Brace)));
        if grouped && matches!(spec.op, Op::Background | Op::Color) {
            args.extend(self.group()?.items.into_iter().map(Value::Scalar));
        }
        for arg in spec.args.iter().skip(args.len()) {
            let Some(token) = self.peek() else { break };
            let is_key = token.kind == TokenKind::Word && spec.key(self.text(token)).is_some();
            match arg.kind {
                ArgKind::Num => {
                    if self.starts_scalar(token) {
                        args.push(Value::Scalar(self.scalar()?));
                    } else if is_key && spec.allows(args.len()) {
                        break;
                    } else if token.kind == TokenKind::Word || token.kind == TokenKind::Str {
                        return Err(self.expected(token, format!("a number ({})", argument_name(arg.name))));
                    } else {
                        return Err(self.expected(token, "a number"));
                    }
                }
                ArgKind::Word => match self.word_text(token) {
                    Some(text) => {
                        self.bump();
                        args.push(Value::Word(Word { text, span: token.span }));
                    }
                    None => return Err(self.expected(token, arg.name)),
                },
                ArgKind::Choice(choices) => {
                    let text = self.text(token).to_ascii_lowercase();
                    if token.kind == TokenKind::Word && choices.contains(&text.as_str()) {
                        self.bump();
                        args.push(Value::Word(Word { text, span: token.span }));
                    } else if is_key && spec.allows(args.len()) {
                        break;
                    } else {
                        return Err(self.unknown_word(token, arg.name, choices));
                    }
                }
                ArgKind::Rest => {
                    let start = token.span;
                    let mut end = token.span;
                    let mut words = Vec::new();
                    while let Some(t) = self.bump() {
                        end = t.span;
                        words.push(self.word_text(t).unwrap_or_else(|| self.text(t).to_string()));
                    }
                    args.push(Value::Word(Word { text: words.join(" "), span: start.to(end) }));
                }
                ArgKind::Raw => {
                    while let Some(t) = self.bump() {
                        args.push(Value::Word(Word { text: self.text(t).to_string(), span: t.span }));
                    }
                }
            }
        }
        self.pad_missing_numbers(spec, name, &mut args);
        if !spec.allows(args.len()) {
            let missing = spec.args.get(args.len()).map_or("an argument", |a| a.name);
            return Err(self.error(
                name.span,
                ErrorKind::MissingArgument {
                    command: spec.name.to_string(),
                    argument: argument_name(missing),
                    usage: spec.usage.to_string(),
                },
            ));
        }
        Ok(args)
    }

    /// `Translate 1 2`: glman's `sscanf` leaves the missing numbers 0, so
    /// a line short of numbers only (after one at least) gets zeros, with a
    /// warning.
    fn pad_missing_numbers(&mut self, spec: &Spec, name: &Word, args: &mut Vec<Value>) {
        if spec.allows(args.len()) {
            return;
        }
        let Some(count) = zero_padded(spec, args.len()) else { return };
        let missing: Vec<String> = spec.args[args.len()..count].iter().map(|a| argument_name(a.name)).collect();
        let message = format!("{}: no {}; read as 0, as glman reads a missing number", spec.name, missing.join(", "));
        self.warnings.push((name.span, message));
        let end = self.line.span().end;
        let zero = Num { value: 0.0, integer: true, span: Span::new(end, end) };
        args.resize(count, Value::Scalar(Scalar::Num(zero)));
    }

    fn unknown_word(&self, token: Token, what: &str, choices: &[&str]) -> Error {
        let found = self.text(token).to_string();
        self.error(
            token.span,
            ErrorKind::UnknownWord {
                what: what.trim_start_matches("a ").to_string(),
                suggestion: suggest(&found, choices.iter().copied()),
                found,
                choices: choices.iter().map(|c| c.to_string()).collect(),
            },
        )
    }

    fn props(&mut self, spec: &'static Spec, props: &mut Vec<Prop>) -> Result<(), Error> {
        while let Some(token) = self.peek() {
            let text = self.text(token);
            let unexpected = || ErrorKind::UnexpectedArgument {
                command: spec.name.to_string(),
                found: text.to_string(),
                usage: spec.usage.to_string(),
            };
            if spec.keys.is_empty() && !matches!(spec.args.last().map(|a| a.kind), Some(ArgKind::Raw | ArgKind::Rest)) {
                // glman reads what a command takes and ignores the rest of the line.
                let rest = Span::new(token.span.start, self.line.span().end);
                let ignored = self.source.slice(rest).to_string();
                self.warnings.push((
                    rest,
                    format!("{}: `{ignored}` after its arguments is ignored, as glman ignores it", spec.name),
                ));
                self.pos = self.tokens.len();
                return Ok(());
            }
            if token.kind != TokenKind::Word || parse_number(text).is_some() {
                return Err(self.error(token.span, unexpected()));
            }
            let Some(key) = spec.key(text) else {
                let names: Vec<&str> = spec.keys.iter().map(|k| k.name).collect();
                let what = format!("{} property", spec.name);
                let mut error = self.unknown_word(token, &what, &names);
                if let ErrorKind::UnknownWord { suggestion, .. } = error.kind_mut() {
                    *suggestion = suggest(&commands::normalize_key(text), names.iter().copied());
                }
                return Err(error);
            };
            self.bump();
            if props.iter().any(|p: &Prop| p.key.text == key.name) {
                return Err(self.error(token.span, ErrorKind::Invalid(format!("`{}` is given twice", key.name))));
            }
            let value = self.prop_value(spec, key, token)?;
            props.push(Prop { key: Word { text: key.name.to_string(), span: token.span }, value });
        }
        Ok(())
    }

    fn missing_value(&self, spec: &Spec, what: &str, at: Token) -> Error {
        self.error(
            at.span,
            ErrorKind::MissingArgument {
                command: spec.name.to_string(),
                argument: format!("the value of `{what}`"),
                usage: spec.usage.to_string(),
            },
        )
    }

    fn prop_value(&mut self, spec: &Spec, key: &KeySpec, key_token: Token) -> Result<Value, Error> {
        let Some(token) = self.peek() else { return Err(self.missing_value(spec, key.name, key_token)) };
        match key.kind {
            ValueKind::Scalar => Ok(Value::Scalar(self.scalar()?)),
            ValueKind::Vector(counts) => self.vector(key.name, counts, key_token, spec),
            ValueKind::Color => self.vector(key.name, &[1, 3, 4], key_token, spec),
            ValueKind::Bool => {
                if token.kind == TokenKind::Open(Delim::Angle) {
                    return match self.angle()? {
                        Value::Check(check) => Ok(Value::Check(check)),
                        other => Err(self.error(
                            other.span(),
                            ErrorKind::Expected {
                                expected: "`true` or `false`".into(),
                                found: self.source.slice(other.span()).into(),
                            },
                        )),
                    };
                }
                match truth(self.text(token)).filter(|_| token.kind == TokenKind::Word) {
                    Some(value) => {
                        self.bump();
                        Ok(Value::Check(Check { value, boxed: false, word: token.span, span: token.span }))
                    }
                    None => Err(self.expected(token, "`true` or `false`")),
                }
            }
            ValueKind::Choice(choices) => {
                let text = self.text(token).to_ascii_lowercase();
                if token.kind == TokenKind::Word && choices.contains(&text.as_str()) {
                    self.bump();
                    Ok(Value::Word(Word { text, span: token.span }))
                } else {
                    Err(self.unknown_word(token, &format!("{} value", key.name), choices))
                }
            }
        }
    }

    /// A bracketed group or a bare run of numbers, with one of `counts` items.
    fn vector(&mut self, what: &str, counts: &[usize], key_token: Token, spec: &Spec) -> Result<Value, Error> {
        let vector = match self.peek() {
            Some(t) if matches!(t.kind, TokenKind::Open(Delim::Bracket | Delim::Brace)) => self.group()?,
            Some(t) if self.starts_scalar(t) => {
                let mut items = vec![self.scalar()?];
                while self.peek().is_some_and(|t| self.starts_scalar(t)) && items.len() < 4 {
                    items.push(self.scalar()?);
                }
                let span = items[0].span().to(items[items.len() - 1].span());
                Vector { delim: None, items, span }
            }
            Some(t) => return Err(self.expected(t, format!("numbers for `{what}`"))),
            None => return Err(self.missing_value(spec, what, key_token)),
        };
        if !counts.contains(&vector.items.len()) {
            let allowed: Vec<String> = counts.iter().map(|c| c.to_string()).collect();
            let allowed = match allowed.split_last() {
                Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
                _ => allowed.join(""),
            };
            return Err(self.error(
                vector.span,
                ErrorKind::Invalid(format!("`{what}` takes {allowed} numbers, found {}", vector.items.len())),
            ));
        }
        Ok(Value::Vector(vector))
    }

    fn scalar(&mut self) -> Result<Scalar, Error> {
        let Some(token) = self.peek() else {
            return Err(self.error(self.line.span(), ErrorKind::Invalid("a number is missing".into())));
        };
        if let Some(num) = self.take_number(token) {
            self.bump();
            return Ok(Scalar::Num(num));
        }
        if token.kind != TokenKind::Open(Delim::Angle) {
            return Err(self.expected(token, "a number"));
        }
        match self.angle()? {
            Value::Scalar(scalar) => Ok(scalar),
            other => Err(self.error(
                other.span(),
                ErrorKind::Expected {
                    expected: "a number or a slider `<min current max>`".into(),
                    found: self.source.slice(other.span()).into(),
                },
            )),
        }
    }

    /// `<min current max>` (a slider) or `<true>` / `<false>` (a check box).
    fn angle(&mut self) -> Result<Value, Error> {
        let open = self.bump().unwrap_or(Token { kind: TokenKind::Open(Delim::Angle), span: self.line.span() });
        let mut items = Vec::new();
        let close = loop {
            match self.bump() {
                None => return Err(self.error(open.span, ErrorKind::Unclosed('<'))),
                Some(t) if t.kind == TokenKind::Close(Delim::Angle) => break t,
                Some(t) if t.kind == TokenKind::Word => items.push(t),
                Some(t) => return Err(self.expected(t, "a number, `true`, `false` or `>`")),
            }
        };
        let span = open.span.to(close.span);
        let form = || ErrorKind::Expected {
            expected: "a slider `<min current max>` or a check box `<true>`/`<false>`".into(),
            found: self.source.slice(span).into(),
        };
        match items.as_slice() {
            // glman's check boxes are `<true>`/`<false>`, and `<1>`/`<0>` too.
            [word] if matches!(self.text(*word), "0" | "1") => {
                let value = self.text(*word) == "1";
                Ok(Value::Check(Check { value, boxed: true, word: word.span, span }))
            }
            [word] if self.number(*word).is_none() => match truth(self.text(*word)) {
                Some(value) => Ok(Value::Check(Check { value, boxed: true, word: word.span, span })),
                None => Err(self.error(span, form())),
            },
            [min, current, max] => {
                let mut nums = [Num { value: 0.0, integer: true, span }; 3];
                for (slot, token) in nums.iter_mut().zip([min, current, max]) {
                    *slot = self.take_number(*token).ok_or_else(|| self.expected(*token, "a number"))?;
                }
                let [min, current, max] = nums;
                if min.value > max.value {
                    return Err(self.error(span, ErrorKind::SliderRange { min: min.value, max: max.value }));
                }
                Ok(Value::Scalar(Scalar::Slider(Slider { min, current, max, span })))
            }
            _ => Err(self.error(span, form())),
        }
    }

    /// `[ … ]` or `{ … }` of numbers and sliders.
    fn group(&mut self) -> Result<Vector, Error> {
        let open = self.bump().unwrap_or(Token { kind: TokenKind::Open(Delim::Bracket), span: self.line.span() });
        let delim = match open.kind {
            TokenKind::Open(d) => d,
            _ => Delim::Bracket,
        };
        let mut items = Vec::new();
        loop {
            match self.peek() {
                None => return Err(self.error(open.span, ErrorKind::Unclosed(delim.open()))),
                Some(t) if t.kind == TokenKind::Close(delim) => {
                    self.bump();
                    return Ok(Vector { delim: Some(delim), items, span: open.span.to(t.span) });
                }
                Some(t) if self.starts_scalar(t) => items.push(self.scalar()?),
                Some(t) => return Err(self.expected(t, format!("a number or `{}`", delim.close()))),
            }
        }
    }

    fn uniforms(&mut self, spec: &Spec) -> Result<Vec<UniformDecl>, Error> {
        let mut uniforms: Vec<UniformDecl> = Vec::new();
        while let Some(token) = self.bump() {
            let text = self.text(token);
            if token.kind != TokenKind::Word || !is_identifier(text) {
                return Err(self.expected(token, "a uniform name"));
            }
            if uniforms.iter().any(|u| u.name.text == text) {
                return Err(self.error(token.span, ErrorKind::Invalid(format!("uniform `{text}` is given twice"))));
            }
            let name = Word { text: text.to_string(), span: token.span };
            let value = self.uniform_value(spec, &name, token)?;
            uniforms.push(UniformDecl { name, value });
        }
        Ok(uniforms)
    }

    fn uniform_value(&mut self, spec: &Spec, name: &Word, name_token: Token) -> Result<Value, Error> {
        let Some(token) = self.peek() else { return Err(self.missing_value(spec, &name.text, name_token)) };
        let forms = "a number, <min current max>, <true|false>, [a b c] or {r g b [a]}";
        match token.kind {
            TokenKind::Word => match self.take_number(token) {
                Some(num) => {
                    self.bump();
                    Ok(Value::Scalar(Scalar::Num(num)))
                }
                None => Err(self.expected(token, format!("a value for `{}` ({forms})", name.text))),
            },
            TokenKind::Open(Delim::Angle) => self.angle(),
            TokenKind::Open(Delim::Bracket) => {
                let vector = self.group()?;
                if vector.items.is_empty() {
                    return Err(
                        self.error(vector.span, ErrorKind::Invalid("an array needs at least one number".into()))
                    );
                }
                Ok(Value::Vector(vector))
            }
            TokenKind::Open(Delim::Brace) => {
                let vector = self.group()?;
                if !(3..=4).contains(&vector.items.len()) {
                    return Err(self.error(
                        vector.span,
                        ErrorKind::Invalid(format!(
                            "a colour {{r g b [a]}} takes 3 or 4 numbers, found {}",
                            vector.items.len()
                        )),
                    ));
                }
                Ok(Value::Vector(vector))
            }
            _ => Err(self.expected(token, format!("a value for `{}` ({forms})", name.text))),
        }
    }
}
