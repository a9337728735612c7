//! Splitting GLIB text into logical lines of tokens.
//!
//! GLIB is line-oriented: one command per line, a `\` at the end of a line
//! joining the next one to it. The lexer knows nothing of commands; it only
//! produces, for each logical line, its tokens with their byte spans in the
//! original text (spans of a joined line point into several physical lines).
//!
//! Rules, as glman's users write files:
//!
//! - runs of white space count as one; `,` counts as white space too, so
//!   `{1, .5, 0}` reads as `{1 .5 0}`; `\r` is white space, so CRLF files read
//!   like LF ones;
//! - `#` starts a comment anywhere outside a quoted string; `/` starts one
//!   where a token would start, so `//` comments work while a path such as
//!   `shaders/light.vert` stays one word;
//! - a `\` followed by nothing but white space (or a comment) up to the end
//!   of the line joins the next line; elsewhere `\` is part of a word;
//! - `[ ] < > { }` are tokens of their own; `"…"` is a quoted string on one
//!   line (shadelab's addition, for file names with spaces);
//! - everything else is a word: command names, numbers, file names.

use crate::diag::{Error, ErrorKind};
use crate::source::{Source, Span};

/// Which pair of brackets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Delim {
    /// `[ … ]`: an array or vector.
    Bracket,
    /// `< … >`: a slider or a check box.
    Angle,
    /// `{ … }`: a colour.
    Brace,
}

impl Delim {
    /// The opening character.
    pub fn open(self) -> char {
        match self {
            Delim::Bracket => '[',
            Delim::Angle => '<',
            Delim::Brace => '{',
        }
    }

    /// The closing character.
    pub fn close(self) -> char {
        match self {
            Delim::Bracket => ']',
            Delim::Angle => '>',
            Delim::Brace => '}',
        }
    }
}

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TokenKind {
    /// A run of non-special characters: a command, a number, a file name.
    Word,
    /// A `"quoted string"`; its span includes the quotes.
    Str,
    /// An opening bracket.
    Open(Delim),
    /// A closing bracket.
    Close(Delim),
}

/// One token and where it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Token {
    /// What kind of token.
    pub kind: TokenKind,
    /// Its bytes in the source.
    pub span: Span,
}

/// One logical line: the tokens of a physical line and of every line joined
/// to it by a trailing `\`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Line {
    /// The tokens, never empty.
    pub tokens: Vec<Token>,
    /// Whether a lexical error (an unterminated string) is on this line;
    /// the parser skips such a line, its error already reported.
    pub broken: bool,
}

impl Line {
    /// From the first token's start to the last token's end.
    pub fn span(&self) -> Span {
        match (self.tokens.first(), self.tokens.last()) {
            (Some(first), Some(last)) => first.span.to(last.span),
            _ => Span::default(),
        }
    }
}

fn is_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\r' | ',' | '\u{b}' | '\u{c}' | '\u{feff}')
}

fn is_special(c: char) -> bool {
    is_space(c) || matches!(c, '\n' | '[' | ']' | '<' | '>' | '{' | '}' | '#' | '"')
}

/// Whether only white space, or a comment, follows `from` up to the end of
/// the physical line.
fn rest_is_blank(text: &str, from: usize) -> bool {
    let rest = &text[from..];
    let line = rest.split('\n').next().unwrap_or("");
    let trimmed = line.trim_start_matches(is_space);
    trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with('/')
}

/// The byte offset of the `\n` ending the physical line containing `from`,
/// or the end of the text.
fn line_end(text: &str, from: usize) -> usize {
    text[from..].find('\n').map_or(text.len(), |i| from + i)
}

/// The byte offset just past the end of the physical line containing `from`
/// (past its `\n`), or the end of the text.
fn next_line_start(text: &str, from: usize) -> usize {
    text[from..].find('\n').map_or(text.len(), |i| from + i + 1)
}

/// Splits `source` into logical lines. Errors (an unterminated string) are
/// collected; the line they are on still yields its other tokens.
pub fn lex(source: &Source) -> (Vec<Line>, Vec<Error>) {
    let text = source.text();
    let mut lines = Vec::new();
    let mut errors = Vec::new();
    let mut tokens: Vec<Token> = Vec::new();
    let mut broken = false;
    let mut i = 0;
    while i < text.len() {
        let c = text[i..].chars().next().unwrap_or(' ');
        let width = c.len_utf8();
        match c {
            '\n' => {
                if !tokens.is_empty() {
                    lines.push(Line { tokens: std::mem::take(&mut tokens), broken });
                }
                broken = false;
                i += 1;
            }
            c if is_space(c) => i += width,
            '#' | '/' => i = line_end(text, i),
            '\\' if rest_is_blank(text, i + 1) => i = next_line_start(text, i),
            '[' | ']' | '<' | '>' | '{' | '}' => {
                let kind = match c {
                    '[' => TokenKind::Open(Delim::Bracket),
                    '<' => TokenKind::Open(Delim::Angle),
                    '{' => TokenKind::Open(Delim::Brace),
                    ']' => TokenKind::Close(Delim::Bracket),
                    '>' => TokenKind::Close(Delim::Angle),
                    _ => TokenKind::Close(Delim::Brace),
                };
                tokens.push(Token { kind, span: Span::new(i, i + 1) });
                i += 1;
            }
            '"' => {
                let end_of_line = line_end(text, i);
                match text[i + 1..end_of_line].find('"') {
                    Some(close) => {
                        let end = i + 1 + close + 1;
                        tokens.push(Token { kind: TokenKind::Str, span: Span::new(i, end) });
                        i = end;
                    }
                    None => {
                        let end = text[i..end_of_line].trim_end_matches('\r').len() + i;
                        errors.push(Error::at(source, Span::new(i, end.max(i + 1)), ErrorKind::UnterminatedString));
                        broken = true;
                        i = end_of_line;
                    }
                }
            }
            _ => {
                let start = i;
                let mut j = i;
                while j < text.len() {
                    let d = text[j..].chars().next().unwrap_or(' ');
                    if is_special(d) || (d == '\\' && rest_is_blank(text, j + 1)) {
                        break;
                    }
                    j += d.len_utf8();
                }
                tokens.push(Token { kind: TokenKind::Word, span: Span::new(start, j) });
                i = j;
            }
        }
    }
    if !tokens.is_empty() {
        lines.push(Line { tokens, broken });
    }
    (lines, errors)
}

/// A number as GLIB writes it: `[+-]` then digits with an optional `.` and
/// fraction, or `.` and digits, then an optional exponent. `1.`, `.5` and
/// `-.78` are numbers; `inf`, `nan`, `1.2.3` and `0x10` are not. Returns the
/// value and whether it was written as an integer (no `.`, no exponent).
/// A value too large for `f32` is not a number either.
pub fn parse_number(text: &str) -> Option<(f32, bool)> {
    let bytes = text.as_bytes();
    let mut i = 0;
    if matches!(bytes.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    let digits = |i: &mut usize| {
        let start = *i;
        while *i < bytes.len() && bytes[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - start
    };
    let whole = digits(&mut i);
    let mut integer = true;
    let mut fraction = 0;
    if i < bytes.len() && bytes[i] == b'.' {
        integer = false;
        i += 1;
        fraction = digits(&mut i);
    }
    if whole + fraction == 0 {
        return None;
    }
    if i < bytes.len() && matches!(bytes[i], b'e' | b'E') {
        integer = false;
        i += 1;
        if i < bytes.len() && matches!(bytes[i], b'+' | b'-') {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return None;
        }
    }
    if i != bytes.len() {
        return None;
    }
    // Rust's parser does not take a leading '+' before '.', nor "1." forms in
    // every version: normalise to a form it certainly accepts.
    let mut normal = String::with_capacity(text.len() + 2);
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    if text.starts_with('-') {
        normal.push('-');
    }
    if unsigned.starts_with('.') {
        normal.push('0');
    }
    normal.push_str(unsigned);
    let value: f32 = normal.parse().ok()?;
    value.is_finite().then_some((value, integer))
}

/// A number as C's `atof` reads it, which glman uses: the longest prefix
/// [`parse_number`] takes, when what follows is only stray dots and digits
/// (`0.9.` is 0.9, `1..` is 1, `1.2.3` is 1.2). Returns the number and the
/// stray text; `None` when the whole word is a number or none is a prefix.
/// Letters after a number (`2x`) stay an error: a typo more often than not.
pub fn parse_number_prefix(text: &str) -> Option<((f32, bool), &str)> {
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    let dots_and_digits = !unsigned.is_empty() && unsigned.bytes().all(|b| b == b'.' || b.is_ascii_digit());
    if parse_number(text).is_some() || !dots_and_digits {
        return None;
    }
    (1..text.len()).rev().find_map(|end| parse_number(&text[..end]).map(|number| (number, &text[end..])))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(text: &str) -> Vec<Vec<String>> {
        let source = Source::new("t.glib", text);
        let (lines, errors) = lex(&source);
        assert!(errors.is_empty(), "{errors:?}");
        lines.iter().map(|l| l.tokens.iter().map(|t| source.slice(t.span).to_string()).collect()).collect()
    }

    #[test]
    fn comments_continuations_and_brackets() {
        assert_eq!(
            words("Program P \\\r\n  uA <0 .5 1> // slider\r\n# all\nVertex dir/x.vert # c\n"),
            vec![vec!["Program", "P", "uA", "<", "0", ".5", "1", ">"], vec!["Vertex", "dir/x.vert"]]
        );
        assert_eq!(words("a\\b c\\ # note\nd"), vec![vec!["a\\b", "c", "d"]]);
        assert_eq!(words("{1, .5,0}"), vec![vec!["{", "1", ".5", "0", "}"]]);
        assert_eq!(words("Obj \"my model.obj\" x"), vec![vec!["Obj", "\"my model.obj\"", "x"]]);
    }

    #[test]
    fn numbers() {
        assert_eq!(parse_number("1."), Some((1.0, false)));
        assert_eq!(parse_number(".5"), Some((0.5, false)));
        assert_eq!(parse_number("-.78"), Some((-0.78, false)));
        assert_eq!(parse_number("+2"), Some((2.0, true)));
        assert_eq!(parse_number("1e3"), Some((1000.0, false)));
        for bad in ["", "-", ".", "inf", "nan", "1.2.3", "0x10", "1e", "1e400", "5a"] {
            assert_eq!(parse_number(bad), None, "{bad}");
        }
    }
}
