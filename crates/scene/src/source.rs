//! The text of a GLIB file, byte spans into it, and line/column positions.
//!
//! Every span is a byte range into the file exactly as it was read, so a
//! viewer can replace the bytes of one value (a slider's current value, a
//! colour) and leave every other byte of the file as the user wrote it.
//! Columns count characters (Unicode scalar values) from 1; a tab is one
//! column.

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A byte range `start..end` into a [`Source`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub const fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span { start: self.start.min(other.start), end: self.end.max(other.end) }
    }

    /// Length in bytes.
    pub fn len(&self) -> usize {
        self.end.saturating_sub(self.start)
    }

    /// Whether the span covers no byte.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl From<Span> for miette::SourceSpan {
    fn from(span: Span) -> Self {
        miette::SourceSpan::new(span.start.into(), span.len())
    }
}

/// A 1-based line and column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Position {
    /// Line number, from 1.
    pub line: usize,
    /// Column in characters, from 1.
    pub column: usize,
}

/// A GLIB file's name and text, with the start of each line.
#[derive(Debug, Clone)]
pub struct Source {
    path: PathBuf,
    text: Arc<str>,
    line_starts: Vec<usize>,
}

impl Source {
    /// Wraps `text` read from `path`.
    pub fn new(path: impl Into<PathBuf>, text: impl Into<Arc<str>>) -> Source {
        let text = text.into();
        let mut line_starts = vec![0];
        line_starts.extend(text.bytes().enumerate().filter(|&(_, b)| b == b'\n').map(|(i, _)| i + 1));
        Source { path: path.into(), text, line_starts }
    }

    /// Builds a source from raw bytes. Bytes that are not UTF-8 each become
    /// one `?`, so byte offsets stay those of the file; the second value says
    /// whether that happened.
    pub fn from_bytes(path: impl Into<PathBuf>, bytes: &[u8]) -> (Source, bool) {
        match std::str::from_utf8(bytes) {
            Ok(text) => (Source::new(path, text), false),
            Err(_) => {
                let mut text = String::with_capacity(bytes.len());
                let mut rest = bytes;
                loop {
                    match std::str::from_utf8(rest) {
                        Ok(valid) => {
                            text.push_str(valid);
                            break;
                        }
                        Err(error) => {
                            let good = error.valid_up_to();
                            // `good` bytes are valid UTF-8 by the contract of `valid_up_to`.
                            text.push_str(std::str::from_utf8(&rest[..good]).unwrap_or_default());
                            let bad = error.error_len().unwrap_or(rest.len() - good);
                            text.extend(std::iter::repeat_n('?', bad));
                            rest = &rest[good + bad..];
                        }
                    }
                }
                (Source::new(path, text), true)
            }
        }
    }

    /// The file's path, as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The whole text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The whole text, shared.
    pub fn shared_text(&self) -> Arc<str> {
        self.text.clone()
    }

    /// The text of a span (empty when the span is out of bounds).
    pub fn slice(&self, span: Span) -> &str {
        self.text.get(span.start..span.end).unwrap_or("")
    }

    /// The line and column of a byte offset (clamped to the text).
    pub fn position(&self, offset: usize) -> Position {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&start| start <= offset) - 1;
        let start = self.line_starts[line];
        let column = self.text.get(start..offset).map_or(offset - start, |s| s.chars().count()) + 1;
        Position { line: line + 1, column }
    }

    /// The text of line `line` (1-based) without its line ending.
    pub fn line_text(&self, line: usize) -> &str {
        let Some(&start) = self.line_starts.get(line.wrapping_sub(1)) else { return "" };
        let end = self.line_starts.get(line).map_or(self.text.len(), |&next| next);
        self.text.get(start..end).unwrap_or("").trim_end_matches(['\n', '\r'])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_characters_from_one() {
        let source = Source::new("a.glib", "ab\r\n\u{e9}x y\nz");
        assert_eq!(source.position(0), Position { line: 1, column: 1 });
        assert_eq!(source.position(1), Position { line: 1, column: 2 });
        assert_eq!(source.position(4), Position { line: 2, column: 1 });
        assert_eq!(source.position(6), Position { line: 2, column: 2 });
        assert_eq!(source.position(10), Position { line: 3, column: 1 });
        assert_eq!(source.line_text(1), "ab");
        assert_eq!(source.line_text(2), "\u{e9}x y");
        assert_eq!(source.line_text(9), "");
    }

    #[test]
    fn invalid_utf8_keeps_offsets() {
        let (source, lossy) = Source::from_bytes("a.glib", b"ab\xffcd\xe9\n");
        assert!(lossy);
        assert_eq!(source.text(), "ab?cd?\n");
    }
}
