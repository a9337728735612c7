//! The preprocessor directives, read before the scan: a stage's tokens in;
//! out, the directive lines dropped or kept (as edits on the
//! [`StageEdits`]) and the object-like `#define`s in effect.
//!
//! - `#version` is checked, then dropped (the output starts `#version 450`);
//!   `#extension` is dropped (naga knows none of the desktop ones).
//! - `#if`, `#ifdef`, `#ifndef`, `#elif`, `#else`, `#endif` are evaluated
//!   here as the GLSL preprocessor does (GLSL 4.60 §3.3, C's rules): the
//!   directives and every line of an arm not taken are dropped (their
//!   newlines kept, so lines still match), so the scan and naga see only the
//!   code that is compiled. `__VERSION__` is the version the user wrote,
//!   `GL_ES`, `GL_core_profile` and `GL_compatibility_profile` follow the
//!   profile, and a name no `#define` gives is 0.
//! - `#define` and `#undef` stay for naga, which expands the macros; the
//!   object-like ones are remembered here too, for conditions and for the
//!   length of a uniform array (`uniform float uW[N];`).
//!
//! Rejected: letting naga evaluate the conditionals. The scan must know
//! which declarations are compiled (a uniform in a dead `#else` is no
//! slider), and naga's preprocessor runs only after the scan.

use super::edits::{Defines, Edit, StageEdits};
use super::names::VERSIONS;
use crate::Error;
use crate::lex::{self, Kind};

/// One open conditional.
struct Conditional {
    /// The `#` that opened it (for an unterminated one).
    opened_at: usize,
    /// Whether the code around it is compiled.
    outer_active: bool,
    /// Whether an arm was taken already.
    taken: bool,
    /// Whether the current arm is compiled.
    active: bool,
    /// Whether `#else` was seen.
    seen_else: bool,
}

/// Reads every directive of the stage, in order, and drops what is not compiled.
pub(super) fn directives(s: &mut StageEdits) -> Result<(), Error> {
    let mut open: Vec<Conditional> = Vec::new();
    let mut i = 0;
    while i < s.tokens.len() {
        let active = open.last().is_none_or(|c| c.active);
        if s.tokens[i].kind != Kind::Hash {
            if !active && s.tokens[i].kind != Kind::Newline {
                s.edits.insert(i, Edit::Drop);
            }
            i += 1;
            continue;
        }
        let line = directive_line(s, i);
        let words: Vec<usize> = line.iter().copied().filter(|&j| s.tokens[j].significant()).collect();
        let name = words.get(1).map_or("", |&j| s.text(j)).to_string();
        let dropped = match name.as_str() {
            "if" | "ifdef" | "ifndef" | "elif" | "else" | "endif" => {
                conditional(s, &mut open, &name, &words)?;
                true
            }
            _ if !active => true,
            "version" => version(s, &words).map(|()| true)?,
            "extension" => true,
            "define" => define(s, &line),
            "undef" => {
                if let Some(&j) = words.get(2) {
                    let macro_name = s.text(j).to_string();
                    s.defines.remove(&macro_name);
                }
                false
            }
            _ => false,
        };
        if dropped {
            for &j in &line {
                if s.tokens[j].kind != Kind::Newline {
                    s.edits.insert(j, Edit::Drop);
                }
            }
        }
        i = line.last().map_or(i, |&j| j) + 1;
    }
    match open.last() {
        Some(c) => Err(s.err(c.opened_at, "this conditional is never closed by `#endif`")),
        None => Ok(()),
    }
}

/// The tokens of the directive starting at `hash`, through its (not
/// continued) line end.
fn directive_line(s: &StageEdits, hash: usize) -> Vec<usize> {
    let mut line = vec![hash];
    for j in hash + 1..s.tokens.len() {
        line.push(j);
        if s.tokens[j].kind == Kind::Newline && !s.text(j).starts_with('\\') {
            break;
        }
    }
    line
}

/// `#version N [profile]`: a version desktop or ES GLSL has; it defines
/// `__VERSION__` and the profile's macro.
fn version(s: &mut StageEdits, words: &[usize]) -> Result<(), Error> {
    let at = words.get(2).copied().unwrap_or(words[0]);
    let number = words.get(2).map_or("", |&j| s.text(j));
    let version = match number.parse::<u32>() {
        Ok(v) if VERSIONS.contains(&v) => v,
        _ => return Err(s.err(at, format!("unknown GLSL version `{number}` (known: 110 to 460)"))),
    };
    let profile = words.get(3).map(|&p| (p, s.text(p)));
    let profile = match profile {
        None if matches!(version, 100 | 300 | 310 | 320) => "es",
        None if version >= 150 => "core",
        None => "compatibility",
        Some((_, p @ ("core" | "compatibility" | "es"))) => p,
        Some((p, other)) => {
            return Err(s.err(p, format!("unknown profile `{other}` (core, compatibility or es)")));
        }
    };
    let macro_name = match profile {
        "es" => "GL_ES",
        "core" => "GL_core_profile",
        _ => "GL_compatibility_profile",
    };
    s.defines.insert("__VERSION__".into(), Some(version.to_string()));
    s.defines.insert(macro_name.into(), Some("1".into()));
    Ok(())
}

/// `#define NAME body` (kept for naga; remembered here). Returns whether
/// the line is dropped: never.
fn define(s: &mut StageEdits, line: &[usize]) -> bool {
    let mut rest = line.iter().copied().skip_while(|&j| s.text(j) != "define").skip(1);
    let Some(name) = rest.find(|&j| s.tokens[j].significant()) else { return false };
    let function_like = s.tokens.get(name + 1).is_some_and(|t| t.text(&s.source.text) == "(");
    let body: String = line
        .iter()
        .filter(|&&j| j > name && s.tokens[j].kind != Kind::Newline)
        .map(|&j| if s.tokens[j].kind == Kind::Comment { " " } else { s.text(j) })
        .collect();
    let macro_name = s.text(name).to_string();
    s.defines.insert(macro_name, (!function_like).then(|| body.trim().to_string()));
    false
}

/// `#if` … `#endif`: opens, switches or closes a conditional.
fn conditional(s: &StageEdits, open: &mut Vec<Conditional>, name: &str, words: &[usize]) -> Result<(), Error> {
    let hash = words[0];
    let outer_active = open.last().is_none_or(|c| c.active);
    let test = |s: &StageEdits| condition(s, name, words);
    match name {
        "if" | "ifdef" | "ifndef" => {
            let active = outer_active && test(s)?;
            open.push(Conditional { opened_at: hash, outer_active, taken: active, active, seen_else: false });
        }
        _ => {
            let Some(c) = open.last_mut() else {
                return Err(s.err(hash, format!("`#{name}` without an `#if` before it")));
            };
            if c.seen_else && name != "endif" {
                return Err(s.err(hash, format!("`#{name}` after `#else`")));
            }
            match name {
                "elif" => {
                    c.active = c.outer_active && !c.taken && test(s)?;
                    c.taken |= c.active;
                }
                "else" => {
                    c.active = c.outer_active && !c.taken;
                    c.taken = true;
                    c.seen_else = true;
                }
                _ => {
                    open.pop();
                }
            }
        }
    }
    Ok(())
}

/// Whether the condition of `#if`/`#elif`/`#ifdef`/`#ifndef` holds.
fn condition(s: &StageEdits, name: &str, words: &[usize]) -> Result<bool, Error> {
    let operand: Vec<String> = words.iter().skip(2).map(|&j| s.text(j).to_string()).collect();
    let at = words.get(2).copied().unwrap_or(words[0]);
    if matches!(name, "ifdef" | "ifndef") {
        let [macro_name] = operand.as_slice() else {
            return Err(s.err(at, format!("`#{name}` takes one name")));
        };
        return Ok(s.defines.contains_key(macro_name) == (name == "ifdef"));
    }
    match evaluate(&s.defines, &operand) {
        Some(value) => Ok(value != 0),
        None => Err(s.err(at, format!("cannot evaluate this `#{name}` condition (integers, defined, operators)"))),
    }
}

/// The value of an integer constant expression written as `text`, with
/// the macros of `defines` expanded (`5`, `N`, `2 * N + 1`).
pub(super) fn integer(defines: &Defines, text: &str) -> Option<i64> {
    let words: Vec<String> =
        lex::tokenize(text).iter().filter(|t| t.significant()).map(|t| t.text(text).to_string()).collect();
    evaluate(defines, &words)
}

/// Evaluates a condition's words: `defined` applied, macros expanded,
/// other names 0, then C's integer arithmetic.
fn evaluate(defines: &Defines, words: &[String]) -> Option<i64> {
    let expanded = expand(defines, words, 0)?;
    let mut parser = Parser { words: &expanded, at: 0 };
    let value = parser.expression(0)?;
    (parser.at == expanded.len()).then_some(value)
}

/// Replaces `defined NAME` / `defined(NAME)` by 1 or 0 and each object-like
/// macro by its expanded body; `None` past 32 levels (a macro that names itself).
fn expand(defines: &Defines, words: &[String], depth: u32) -> Option<Vec<String>> {
    if depth > 32 {
        return None;
    }
    let mut out = Vec::new();
    let mut k = 0;
    while k < words.len() {
        let word = words[k].as_str();
        if word == "defined" {
            let (name, next) = match words.get(k + 1).map(String::as_str) {
                Some("(") if words.get(k + 3).map(String::as_str) == Some(")") => (words.get(k + 2)?, k + 4),
                Some(_) => (&words[k + 1], k + 2),
                None => return None,
            };
            out.push(if defines.contains_key(name) { "1" } else { "0" }.to_string());
            k = next;
            continue;
        }
        match defines.get(word) {
            Some(Some(body)) => {
                let body_words: Vec<String> =
                    lex::tokenize(body).iter().filter(|t| t.significant()).map(|t| t.text(body).to_string()).collect();
                out.extend(expand(defines, &body_words, depth + 1)?);
            }
            _ if word.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') => out.push("0".into()),
            _ => out.push(word.to_string()),
        }
        k += 1;
    }
    Some(out)
}

/// A precedence-climbing parser of C's integer constant expressions.
struct Parser<'w> {
    words: &'w [String],
    at: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&str> {
        self.words.get(self.at).map(String::as_str)
    }

    /// An expression whose binary operators bind at least as tightly as `min`.
    fn expression(&mut self, min: u8) -> Option<i64> {
        let mut left = self.unary()?;
        loop {
            if self.peek() == Some("?") && min == 0 {
                self.at += 1;
                let yes = self.expression(0)?;
                (self.peek() == Some(":")).then_some(())?;
                self.at += 1;
                let no = self.expression(0)?;
                return Some(if left != 0 { yes } else { no });
            }
            let Some(op) = self.peek().filter(|op| precedence(op).is_some_and(|p| p >= min.max(1))) else {
                return Some(left);
            };
            let op = op.to_string();
            let p = precedence(&op)?;
            self.at += 1;
            let right = self.expression(p + 1)?;
            left = apply(&op, left, right)?;
        }
    }

    fn unary(&mut self) -> Option<i64> {
        let word = self.peek()?.to_string();
        self.at += 1;
        match word.as_str() {
            "(" => {
                let value = self.expression(0)?;
                (self.peek() == Some(")")).then_some(())?;
                self.at += 1;
                Some(value)
            }
            "-" => self.unary().map(i64::wrapping_neg),
            "+" => self.unary(),
            "!" => self.unary().map(|v| (v == 0) as i64),
            "~" => self.unary().map(|v| !v),
            number => literal(number),
        }
    }
}

/// C's binary operators by precedence, loosest first.
fn precedence(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "&&" => 2,
        "|" => 3,
        "^" => 4,
        "&" => 5,
        "==" | "!=" => 6,
        "<" | ">" | "<=" | ">=" => 7,
        "<<" | ">>" => 8,
        "+" | "-" => 9,
        "*" | "/" | "%" => 10,
        _ => return None,
    })
}

fn apply(op: &str, a: i64, b: i64) -> Option<i64> {
    Some(match op {
        "||" => (a != 0 || b != 0) as i64,
        "&&" => (a != 0 && b != 0) as i64,
        "|" => a | b,
        "^" => a ^ b,
        "&" => a & b,
        "==" => (a == b) as i64,
        "!=" => (a != b) as i64,
        "<" => (a < b) as i64,
        ">" => (a > b) as i64,
        "<=" => (a <= b) as i64,
        ">=" => (a >= b) as i64,
        "<<" => a.checked_shl(u32::try_from(b).ok()?)?,
        ">>" => a.checked_shr(u32::try_from(b).ok()?)?,
        "+" => a.wrapping_add(b),
        "-" => a.wrapping_sub(b),
        "*" => a.wrapping_mul(b),
        "/" => a.checked_div(b)?,
        "%" => a.checked_rem(b)?,
        _ => return None,
    })
}

/// An integer literal: decimal, octal (`017`) or hex (`0x1F`), with an
/// optional `u` suffix.
fn literal(word: &str) -> Option<i64> {
    let digits = word.trim_end_matches(['u', 'U']);
    if let Some(hex) = digits.strip_prefix("0x").or_else(|| digits.strip_prefix("0X")) {
        i64::from_str_radix(hex, 16).ok()
    } else if digits.len() > 1 && digits.starts_with('0') {
        i64::from_str_radix(&digits[1..], 8).ok()
    } else {
        digits.parse().ok()
    }
}
