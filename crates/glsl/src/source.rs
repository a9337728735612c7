//! [`Source`]: a shader file as the user wrote it, its `#include`s spliced
//! in, remembering which file each stretch of text came from.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use shadelab_files::FileSource;

use crate::{Error, lex};

/// A shader file as the user wrote it, with the files it `#include`s
/// spliced in.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Source {
    /// Where it came from (used in error messages).
    pub path: PathBuf,
    /// Its text, included files spliced in.
    pub text: String,
    /// Which file each stretch of `text` comes from; empty when all of it
    /// is `path`'s.
    parts: Vec<Part>,
    /// What was assumed to find an included file, as Windows finds it (a
    /// `\` read as a folder separator, a name that differs in case): each
    /// a warning at its `#include`, which the translated program's
    /// [`warnings`](crate::ShaderProgram::warnings) start with.
    pub notes: Vec<Error>,
}

/// A stretch of a [`Source`]'s text and the file it was copied from.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct Part {
    /// Byte range in the source's text.
    range: Range<usize>,
    /// The file, and its whole text (for error lines).
    path: PathBuf,
    file_text: Arc<str>,
    /// Where the stretch starts in the file's text.
    file_start: usize,
}

/// How deep `#include`s may nest (a file that includes itself stops here).
const MAX_INCLUDE_DEPTH: usize = 16;

impl Source {
    /// A source from a path and its text, as it is (no `#include` spliced).
    pub fn new(path: impl Into<PathBuf>, text: impl Into<String>) -> Source {
        Source { path: path.into(), text: text.into(), parts: Vec::new(), notes: Vec::new() }
    }

    /// Reads the shader file at `path` of `files`, splicing the files it
    /// `#include`s (read from `files` too).
    pub fn read(files: &dyn FileSource, path: impl AsRef<Path>) -> Result<Source, Error> {
        let path = path.as_ref();
        let text = shadelab_files::read_text(files, path)
            .map_err(|e| Error::without_location(path, format!("cannot read the shader: {e}")))?;
        Source::with_includes(files, path, text)
    }

    /// A shader file's text with the files it `#include`s spliced in, read
    /// beside it: each line `#include "NAME"` (the syntax of
    /// `GL_ARB_shading_language_include`) is replaced by the text of the file
    /// NAME, relative to the including file's folder, read from `files`.
    /// Errors in spliced text name the included file and its line.
    pub fn with_includes(
        files: &dyn FileSource,
        path: impl Into<PathBuf>,
        text: impl Into<String>,
    ) -> Result<Source, Error> {
        let read = |folder: &Path, name: &str| {
            let found = files.find(folder, name);
            let text = shadelab_files::read_text(files, &found.path).map_err(|e| e.to_string())?;
            Ok(Included { path: found.path, text, note: found.note })
        };
        splice(path.into(), text.into(), &read, 0)
    }

    /// The file, its text and the byte offset in it that byte `offset` of
    /// [`Source::text`] was copied from.
    pub fn locate(&self, offset: usize) -> (&Path, &str, usize) {
        match self.parts.iter().find(|p| p.range.contains(&offset)).or(self.parts.last()) {
            Some(part) => {
                let at = part.file_start + offset.saturating_sub(part.range.start).min(part.range.len());
                (&part.path, &part.file_text, at.min(part.file_text.len()))
            }
            None => (&self.path, &self.text, offset),
        }
    }

    /// Appends `text`, copied from `file_start` of the file `path`.
    fn push(&mut self, text: &str, path: &Path, file_text: &Arc<str>, file_start: usize) {
        let start = self.text.len();
        self.text.push_str(text);
        let range = start..self.text.len();
        self.parts.push(Part { range, path: path.to_path_buf(), file_text: file_text.clone(), file_start });
    }

    /// Appends a whole spliced source, keeping where its text came from.
    fn append(&mut self, child: Source) {
        self.notes.extend(child.notes);
        let offset = self.text.len();
        if child.parts.is_empty() {
            let file_text: Arc<str> = child.text.as_str().into();
            self.push(&child.text, &child.path, &file_text, 0);
            return;
        }
        self.text.push_str(&child.text);
        for mut part in child.parts {
            part.range = part.range.start + offset..part.range.end + offset;
            self.parts.push(part);
        }
    }

    /// The file, 1-based line and column that byte `offset` came from.
    pub fn place(&self, offset: usize) -> (&Path, u32, u32) {
        let (path, text, at) = self.locate(offset);
        let (line, column, _) = lex::line_col(text, at);
        (path, line, column)
    }
}

/// An included file, found.
pub(crate) struct Included {
    /// Where it was found.
    pub path: PathBuf,
    pub text: String,
    /// What was assumed to find it.
    pub note: Option<String>,
}

/// Finds and reads the file an `#include "NAME"` names, given the including
/// file's folder and NAME.
pub(crate) type ReadInclude<'a> = dyn Fn(&Path, &str) -> Result<Included, String> + 'a;

/// `text` (of the file `path`) with each `#include "NAME"` line replaced by
/// NAME's spliced text, NAME read by `read` beside `path`.
pub(crate) fn splice(path: PathBuf, text: String, read: &ReadInclude, depth: usize) -> Result<Source, Error> {
    let file = Source::new(&path, text);
    if !file.text.lines().any(|line| include_name(line).is_some()) {
        return Ok(file);
    }
    let file_text: Arc<str> = file.text.as_str().into();
    let mut spliced = Source::new(&path, String::new());
    let mut line_start = 0;
    for line in file.text.split_inclusive('\n') {
        let Some(name) = include_name(line) else {
            spliced.push(line, &path, &file_text, line_start);
            line_start += line.len();
            continue;
        };
        let at = line_start + line.find('"').unwrap_or(0);
        if depth >= MAX_INCLUDE_DEPTH {
            let message = format!("`#include`s nest deeper than {MAX_INCLUDE_DEPTH} (does a file include itself?)");
            return Err(Error::at(&file, at, message));
        }
        let folder = path.parent().unwrap_or(Path::new(""));
        let included = read(folder, name).map_err(|e| {
            Error::at(&file, at, format!("cannot read the included `{}`: {e}", folder.join(name).display()))
        })?;
        if let Some(note) = included.note {
            spliced.notes.push(Error::at(&file, at, note));
        }
        let child = splice(included.path, included.text, read, depth + 1)?;
        spliced.append(child);
        if !spliced.text.ends_with('\n') {
            let newline = line.len() - 1;
            spliced.push("\n", &path, &file_text, line_start + newline);
        }
        line_start += line.len();
    }
    Ok(spliced)
}

/// The NAME of a line `#include "NAME"`.
fn include_name(line: &str) -> Option<&str> {
    let rest = line.trim().strip_prefix('#')?.trim_start().strip_prefix("include")?.trim();
    rest.strip_prefix('"')?.strip_suffix('"')
}
