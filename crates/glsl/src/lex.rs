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
    let bytes = source.as_bytes();
    let mut tokens = Vec::new();
    let mut i = 0;
    let mut line_start = true; // only spaces or comments since the last newline
    let mut directive = false;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        let kind = if c == b'\n' || (c == b'\r' && bytes.get(i + 1) == Some(&b'\n')) {
            i += if c == b'\r' { 2 } else { 1 };
            Kind::Newline
        } else if c == b'\\' && matches!(bytes.get(i + 1), Some(b'\n') | Some(b'\r')) {
            // Line continuation: the directive goes on.
            i += 1;
            if bytes.get(i) == Some(&b'\r') {
                i += 1;
            }
            if bytes.get(i) == Some(&b'\n') {
                i += 1;
            }
            tokens.push(Token { kind: Kind::Newline, start, end: i, directive });
            continue;
        } else if c == b' ' || c == b'\t' || c == b'\r' || c == 0x0b || c == 0x0c {
            while i < bytes.len() && matches!(bytes[i], b' ' | b'\t' | 0x0b | 0x0c)
                || (i < bytes.len() && bytes[i] == b'\r' && bytes.get(i + 1) != Some(&b'\n'))
            {
                i += 1;
            }
            Kind::Space
        } else if c == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' && !(bytes[i] == b'\r' && bytes.get(i + 1) == Some(&b'\n')) {
                i += 1;
            }
            Kind::Comment
        } else if c == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            Kind::Comment
        } else if c.is_ascii_alphabetic() || c == b'_' {
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            Kind::Ident
        } else if c.is_ascii_digit() || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            while i < bytes.len() {
                let b = bytes[i];
                let exponent_sign =
                    (b == b'+' || b == b'-') && matches!(bytes[i - 1], b'e' | b'E') && !is_hex(&bytes[start..i]);
                if b.is_ascii_alphanumeric() || b == b'.' || exponent_sign {
                    i += 1;
                } else {
                    break;
                }
            }
            Kind::Number
        } else if c == b'#' && line_start {
            i += 1;
            directive = true;
            Kind::Hash
        } else {
            let rest = &source[i..];
            let len = if PUNCT3.iter().any(|p| rest.starts_with(p)) {
                3
            } else if PUNCT2.iter().any(|p| rest.starts_with(p)) {
                2
            } else {
                // One character, whole even if it is not ASCII.
                rest.chars().next().map_or(1, char::len_utf8)
            };
            i += len;
            Kind::Punct
        };
        tokens.push(Token { kind, start, end: i, directive: directive || kind == Kind::Hash });
        match kind {
            Kind::Newline => {
                line_start = true;
                directive = false;
            }
            Kind::Space | Kind::Comment => {}
            _ => line_start = false,
        }
    }
    tokens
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
