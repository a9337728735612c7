//! [`Error`]: a translation or compilation error, located in the user's
//! file, shown as a compiler shows one.

use std::path::PathBuf;

use crate::{Source, lex};

/// A translation or compilation error, located in the user's file.
///
/// Displayed as `file:line:col: message`, then the offending line and a
/// caret under the column. `line` and `column` are 1-based; 0 when the error
/// has no place in a file (an unreadable file).
#[derive(Debug, Clone, PartialEq, Eq, Hash, thiserror::Error)]
#[error("{}", self.render())]
pub struct Error {
    /// The user's file.
    pub file: PathBuf,
    /// 1-based line (0: none).
    pub line: u32,
    /// 1-based column in characters (0: none).
    pub column: u32,
    /// What is wrong.
    pub message: String,
    /// The text of the offending line (empty when there is none).
    pub source_line: String,
}

impl Error {
    pub(crate) fn without_location(file: impl Into<PathBuf>, message: impl Into<String>) -> Error {
        Error { file: file.into(), line: 0, column: 0, message: message.into(), source_line: String::new() }
    }

    /// Builds an error at byte `offset` of `source`.
    pub(crate) fn at(source: &Source, offset: usize, message: impl Into<String>) -> Error {
        let (path, file_text, at) = source.locate(offset);
        let (line, column, text) = lex::line_col(file_text, at);
        Error { file: path.to_path_buf(), line, column, message: message.into(), source_line: text.to_string() }
    }

    /// `file:line:col: message` (`file: message` without a place).
    pub fn headline(&self) -> String {
        if self.line == 0 {
            format!("{}: {}", self.file.display(), self.message)
        } else {
            format!("{}:{}:{}: {}", self.file.display(), self.line, self.column, self.message)
        }
    }

    /// The [`headline`](Self::headline), the line, and a caret.
    pub fn render(&self) -> String {
        let mut out = self.headline();
        if self.line > 0 && !self.source_line.is_empty() {
            out.push('\n');
            out.push_str(&shadelab_diag::caret_lines(self.line, &self.source_line, self.column as usize, 1));
        }
        out
    }
}

/// The error as miette reports it: the offending line is its source code,
/// numbered as in the user's file, and the label points at the column.
impl miette::Diagnostic for Error {
    fn code<'a>(&'a self) -> Option<Box<dyn std::fmt::Display + 'a>> {
        Some(Box::new("shadelab::glsl"))
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        (self.line > 0 && !self.source_line.is_empty()).then_some(self as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        self.source_code()?;
        let at: usize = self.source_line.chars().take(self.column.saturating_sub(1) as usize).map(char::len_utf8).sum();
        let width = self.source_line[at.min(self.source_line.len())..].chars().next().map_or(0, char::len_utf8);
        Some(Box::new(std::iter::once(miette::LabeledSpan::new_primary_with_span(Some("here".into()), (at, width)))))
    }
}

impl miette::SourceCode for Error {
    fn read_span<'a>(
        &'a self,
        _span: &miette::SourceSpan,
        _before: usize,
        _after: usize,
    ) -> Result<Box<dyn miette::SpanContents<'a> + 'a>, miette::MietteError> {
        let line = self.source_line.as_bytes();
        Ok(Box::new(miette::MietteSpanContents::new_named(
            self.file.display().to_string(),
            line,
            (0, line.len()).into(),
            self.line.saturating_sub(1) as usize,
            0,
            1,
        )))
    }
}
