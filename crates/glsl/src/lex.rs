//! A GLSL tokenizer that loses nothing: every byte of the input belongs to
//! exactly one token (whitespace and comments included), so the translator
//! can rewrite a few tokens and copy the rest verbatim, and every token knows
//! its byte offset in the user's file.
//!
//! Preprocessor directives are tokenized too (their tokens carry
//! `directive: true`), so names inside `#define` bodies are renamed like the
//! rest of the code; the directive itself is left to naga's preprocessor.

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// Spaces and tabs (never a newline).
    Space,
    /// One line end (`\n`, `\r\n`) or a backslash-newline continuation.
    Newline,
    /// `// ...` or `/* ... */`.
    Comment,
    /// A name or keyword.
    Ident,
    /// A number literal.
    Number,
    /// An operator or punctuation, multi-character operators whole.
    Punct,
    /// `#` opening a preprocessor directive.
    Hash,
}

/// One token: its kind, its byte range in the source, and whether it is part
/// of a preprocessor directive line.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Token {
    pub kind: Kind,
    pub start: usize,
    pub end: usize,
    pub directive: bool,
}

impl Token {
    pub fn text<'a>(&self, source: &'a str) -> &'a str {
        &source[self.start..self.end]
    }

    /// Whether this token matters to the grammar (not space, newline or comment).
    pub fn significant(&self) -> bool {
        !matches!(self.kind, Kind::Space | Kind::Newline | Kind::Comment)
    }
}

const PUNCT3: [&str; 2] = ["<<=", ">>="];
const PUNCT2: [&str; 19] =
    ["++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="];

/// Splits `source` into tokens. An unterminated block comment runs to the
/// end of the text (naga then reports the missing code).
pub(crate) fn tokenize(source: &str) -> Vec<Token> {
    let mut tokens = Vec::new();
    let (mut i, mut line_start, mut directive) = (0, true, false);
    while i < source.len() {
        let (kind, end) = next_token(source, i, line_start);
        directive |= kind == Kind::Hash;
        tokens.push(Token { kind, start: i, end, directive });
        // A backslash-newline continues the line (and its directive).
        let continuation = source.as_bytes()[i] == b'\\';
        match kind {
            Kind::Newline if !continuation => {
                line_start = true;
                directive = false;
            }
            Kind::Newline | Kind::Space | Kind::Comment => {}
            _ => line_start = false,
        }
        i = end;
    }
    tokens
}

/// The kind and the end of the token starting at byte `i`; `line_start`:
/// only spaces or comments stand before it on its line.
fn next_token(source: &str, i: usize, line_start: bool) -> (Kind, usize) {
    let bytes = source.as_bytes();
    let (c, next) = (bytes[i], bytes.get(i + 1).copied());
    match c {
        b'\n' => (Kind::Newline, i + 1),
        b'\r' if next == Some(b'\n') => (Kind::Newline, i + 2),
        b'\\' if matches!(next, Some(b'\n' | b'\r')) => {
            let end = if next == Some(b'\r') && bytes.get(i + 2) == Some(&b'\n') { i + 3 } else { i + 2 };
            (Kind::Newline, end)
        }
        b' ' | b'\t' | b'\r' | 0x0b | 0x0c => (Kind::Space, space_end(bytes, i)),
        // A byte-order mark at the start is no token of the shader's.
        0xef if i == 0 && source.starts_with('\u{feff}') => (Kind::Space, 3),
        b'/' if next == Some(b'/') => (Kind::Comment, line_end(bytes, i)),
        b'/' if next == Some(b'*') => {
            let close = (i + 2..bytes.len()).find(|&k| bytes[k] == b'*' && bytes.get(k + 1) == Some(&b'/'));
            (Kind::Comment, close.map_or(bytes.len(), |k| k + 2))
        }
        b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
            let end = (i..bytes.len()).find(|&k| !(bytes[k].is_ascii_alphanumeric() || bytes[k] == b'_'));
            (Kind::Ident, end.unwrap_or(bytes.len()))
        }
        b'0'..=b'9' => (Kind::Number, number_end(bytes, i)),
        b'.' if next.is_some_and(|n| n.is_ascii_digit()) => (Kind::Number, number_end(bytes, i)),
        b'#' if line_start => (Kind::Hash, i + 1),
        _ => (Kind::Punct, i + punct_len(&source[i..])),
    }
}

/// The end of a run of spaces, tabs and lone carriage returns.
fn space_end(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len()
        && (matches!(bytes[i], b' ' | b'\t' | 0x0b | 0x0c) || (bytes[i] == b'\r' && bytes.get(i + 1) != Some(&b'\n')))
    {
        i += 1;
    }
    i
}

/// The end of the line (before its `\n` or `\r\n`).
fn line_end(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() && bytes[i] != b'\n' && !(bytes[i] == b'\r' && bytes.get(i + 1) == Some(&b'\n')) {
        i += 1;
    }
    i
}

/// The end of a number literal: digits, letters (suffixes, hex, exponent),
/// dots, and an exponent's sign.
fn number_end(bytes: &[u8], start: usize) -> usize {
    let mut i = start;
    while i < bytes.len() {
        let b = bytes[i];
        let exponent_sign =
            (b == b'+' || b == b'-') && matches!(bytes[i - 1], b'e' | b'E') && !is_hex(&bytes[start..i]);
        if !(b.is_ascii_alphanumeric() || b == b'.' || exponent_sign) {
            break;
        }
        i += 1;
    }
    i
}

/// The length of an operator or punctuation: multi-character operators
/// whole, otherwise one character, whole even if it is not ASCII.
fn punct_len(rest: &str) -> usize {
    if PUNCT3.iter().any(|p| rest.starts_with(p)) {
        3
    } else if PUNCT2.iter().any(|p| rest.starts_with(p)) {
        2
    } else {
        rest.chars().next().map_or(1, char::len_utf8)
    }
}

fn is_hex(number: &[u8]) -> bool {
    number.len() >= 2 && number[0] == b'0' && (number[1] == b'x' || number[1] == b'X')
}

/// 1-based line and column (in characters) of byte `offset` in `source`,
/// and the text of that line.
pub(crate) fn line_col(source: &str, offset: usize) -> (u32, u32, &str) {
    let offset = offset.min(source.len());
    let offset = (0..=offset).rev().find(|&o| source.is_char_boundary(o)).unwrap_or(0);
    let line_start = source[..offset].rfind('\n').map_or(0, |p| p + 1);
    let line_end = source[offset..].find('\n').map_or(source.len(), |p| offset + p);
    let line = source[..line_start].matches('\n').count() as u32 + 1;
    let column = source[line_start..offset].chars().count() as u32 + 1;
    (line, column, source[line_start..line_end].trim_end_matches('\r'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_cover_the_text() {
        let src = "#define X 1.5e-3\nvoid main() { a <<= b == c; /* x */ }\n// end";
        let tokens = tokenize(src);
        let joined: String = tokens.iter().map(|t| t.text(src)).collect();
        assert_eq!(joined, src);
        let texts: Vec<&str> = tokens.iter().filter(|t| t.significant()).map(|t| t.text(src)).collect();
        assert_eq!(
            texts,
            ["#", "define", "X", "1.5e-3", "void", "main", "(", ")", "{", "a", "<<=", "b", "==", "c", ";", "}"]
        );
        assert!(tokens[..4].iter().all(|t| t.directive));
        assert!(!tokens.iter().find(|t| t.text(src) == "void").unwrap().directive);
    }

    #[test]
    fn line_and_column() {
        assert_eq!(line_col("ab\ncd", 4), (2, 2, "cd"));
        assert_eq!(line_col("ab\r\ncd", 0), (1, 1, "ab"));
    }
}
