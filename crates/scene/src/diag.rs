//! The crate's one error type: what went wrong, where, and everything else
//! that went wrong in the same file.
//!
//! An [`Error`] is a message ([`ErrorKind`]) with the file, line and column
//! it concerns, the byte span a caret goes under, and the other errors found
//! in the same pass ([`Error::related`]): the parser and the lowering keep
//! going after a bad line so that one run reports every bad line. The plain
//! `Display` is the first error as `file:line:col: message`;
//! [`Error::render`] prints every error with its source line and a caret,
//! and the [`miette::Diagnostic`] implementation gives the same to miette's
//! fancy reporter (source code, label, related errors).

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use miette::{LabeledSpan, NamedSource, SourceCode};

use crate::source::{Position, Source, Span};

/// What went wrong. The `Display` text is the message, without a location.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read.
    #[error("cannot read the file: {0}")]
    Io(String),
    /// The first line is not `##OpenGL GLIB`.
    #[error("a GLIB file starts with the line `##OpenGL GLIB`, found `{0}`")]
    MissingHeader(String),
    /// The file is binary (an image, a program), not a GLIB text file.
    #[error("this is not a GLIB file but binary data; a GLIB file is text starting with the line `##OpenGL GLIB`")]
    NotText,
    /// A `"` without its closing partner on the same line.
    #[error("unterminated string: the closing `\"` is missing")]
    UnterminatedString,
    /// A command name that GLIB does not have.
    #[error("unknown command `{name}`{}", did_you_mean(suggestion))]
    UnknownCommand {
        /// The name as written.
        name: String,
        /// The nearest known command, when one is close.
        suggestion: Option<String>,
    },
    /// A required argument is absent.
    #[error("{command}: missing {argument} (usage: `{usage}`)")]
    MissingArgument {
        /// The command, as GLIB's documentation spells it.
        command: String,
        /// What is missing.
        argument: String,
        /// The command's argument forms.
        usage: String,
    },
    /// More arguments than the command takes.
    #[error("{command}: unexpected argument `{found}` (usage: `{usage}`)")]
    UnexpectedArgument {
        /// The command.
        command: String,
        /// The first extra argument as written.
        found: String,
        /// The command's argument forms.
        usage: String,
    },
    /// Something else was expected here.
    #[error("expected {expected}, found `{found}`")]
    Expected {
        /// What was expected ("a number", "a file name", …).
        expected: String,
        /// What was written.
        found: String,
    },
    /// An opening bracket without its closing one on the logical line.
    #[error("`{0}` is never closed")]
    Unclosed(char),
    /// A slider `<min current max>` whose minimum exceeds its maximum.
    #[error("slider minimum {min} is greater than its maximum {max}")]
    SliderRange {
        /// The minimum written.
        min: f32,
        /// The maximum written.
        max: f32,
    },
    /// A keyword that is not one of the allowed ones.
    #[error("unknown {what} `{found}`{}; expected one of: {}", did_you_mean(suggestion), choices.join(", "))]
    UnknownWord {
        /// What kind of word ("Light property", "shading", …).
        what: String,
        /// The word as written.
        found: String,
        /// The nearest allowed word, when one is close.
        suggestion: Option<String>,
        /// Every allowed word.
        choices: Vec<String>,
    },
    /// A value that is outside what it may be.
    #[error("{0}")]
    Invalid(String),
    /// A value beyond one of shadelab's size limits.
    #[error("{what} {value} is over the limit of {limit}")]
    Limit {
        /// What is limited.
        what: String,
        /// The value asked for.
        value: u64,
        /// The largest value allowed.
        limit: u64,
    },
    /// `PopMatrix` with nothing pushed.
    #[error("{0} without a matching PushMatrix")]
    PopWithoutPush(String),
    /// A shader file that does not exist.
    #[error("{stage} shader not found: {}", tried_list(tried))]
    ShaderNotFound {
        /// "vertex", "fragment", …
        stage: String,
        /// Every path tried.
        tried: Vec<PathBuf>,
    },
    /// A `Program` with no vertex or fragment shader to link.
    #[error("Program `{program}` has no {stage} shader: put a `{command} file` line (or a `Builtin` line) before it")]
    ProgramIncomplete {
        /// The program's name.
        program: String,
        /// The missing stage ("vertex", "fragment").
        stage: String,
        /// The command that would give it.
        command: String,
    },
    /// An OBJ file that could not be loaded.
    #[error("cannot load OBJ file: {message}")]
    Obj {
        /// The resolved path.
        path: PathBuf,
        /// What the loader said, starting with the OBJ file's name (and its
        /// line and column when a line is at fault).
        message: String,
    },
    /// A shapefile (`Shp`) that could not be loaded.
    #[error("cannot load shapefile: {message}")]
    Shapefile {
        /// The resolved path.
        path: PathBuf,
        /// What the reader said, starting with the file's name.
        message: String,
    },
    /// An image a `Texture2D` line names that could not be loaded.
    #[error("cannot load texture image {}: {message}", path.display())]
    Texture {
        /// The resolved path.
        path: PathBuf,
        /// Why not.
        message: String,
    },
    /// A glman command shadelab cannot implement on its GPU back end.
    #[error("{command} is not supported yet: shadelab runs geometry shaders, not tessellation shaders")]
    NoSuchStage {
        /// The command as written.
        command: String,
    },
    /// A `--set` name that the scene does not have.
    #[error(
        "--set {name}: the scene has no parameter `{name}`{}; its parameters are: {}",
        did_you_mean(suggestion),
        list_or_none(known)
    )]
    UnknownParameter {
        /// The name given.
        name: String,
        /// The nearest existing name, when one is close.
        suggestion: Option<String>,
        /// Every name that exists.
        known: Vec<String>,
    },
    /// A `--set` item that is not `name=value`, or whose value does not fit.
    #[error("--set {text}: {message}")]
    BadOverride {
        /// The item as typed.
        text: String,
        /// What is wrong with it.
        message: String,
    },
}

/// `text` with each control character but tab shown as one replacement
/// character: file text in a message must not garble the terminal, and one
/// character for one keeps a caret under its column.
fn printable(text: &str) -> String {
    text.chars().map(|c| if c.is_control() && c != '\t' { '\u{fffd}' } else { c }).collect()
}

fn did_you_mean(suggestion: &Option<String>) -> String {
    suggestion.as_ref().map_or(String::new(), |s| format!("; did you mean `{s}`?"))
}

fn tried_list(tried: &[PathBuf]) -> String {
    tried.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(" or ")
}

fn list_or_none(known: &[String]) -> String {
    if known.is_empty() { "(none)".to_string() } else { known.join(", ") }
}

/// An error in a GLIB file (or in the overrides given with it), with the
/// other errors found alongside it.
///
/// (Boxed inside, so a `Result<_, Error>` stays one pointer wide.)
#[derive(Debug, Clone)]
pub struct Error(Box<Inner>);

#[derive(Debug, Clone)]
struct Inner {
    kind: ErrorKind,
    file: Option<PathBuf>,
    position: Option<Position>,
    span: Option<Span>,
    source: Option<NamedSource<Arc<str>>>,
    source_text: Option<Arc<str>>,
    /// Where the value at fault came from when not from the file (a
    /// `--set` item), said after the message.
    note: Option<String>,
    related: Vec<Error>,
}

impl Inner {
    /// An error of `kind` with no file, place, note or related errors.
    fn bare(kind: ErrorKind) -> Inner {
        Inner {
            kind,
            file: None,
            position: None,
            span: None,
            source: None,
            source_text: None,
            note: None,
            related: Vec::new(),
        }
    }
}

impl Error {
    /// An error at `span` of `source`.
    pub fn at(source: &Source, span: Span, kind: ErrorKind) -> Error {
        let text = source.shared_text();
        Error(Box::new(Inner {
            file: Some(source.path().to_path_buf()),
            position: Some(source.position(span.start)),
            span: Some(span),
            source: Some(NamedSource::new(source.path().display().to_string(), text.clone())),
            source_text: Some(text),
            ..Inner::bare(kind)
        }))
    }

    /// An error about a whole file (it cannot be read, …).
    pub fn in_file(path: &Path, kind: ErrorKind) -> Error {
        Error(Box::new(Inner { file: Some(path.to_path_buf()), ..Inner::bare(kind) }))
    }

    /// An error with no file (a bad `--set` item).
    pub fn new(kind: ErrorKind) -> Error {
        Error(Box::new(Inner::bare(kind)))
    }

    /// Joins several errors into one: the first in file order leads, the
    /// others become [`Error::related`]. `None` when the list is empty.
    pub fn combine(errors: Vec<Error>) -> Option<Error> {
        let mut all: Vec<Error> = errors.into_iter().flat_map(Error::into_all).collect();
        for error in &mut all {
            error.hint_slash_comment();
        }
        all.sort_by_key(|e| (e.0.file.clone(), e.0.position));
        all.dedup_by(|a, b| a.0.position == b.0.position && a.0.kind == b.0.kind && a.0.file == b.0.file);
        let mut iter = all.into_iter();
        let mut first = iter.next()?;
        first.0.related = iter.collect();
        Some(first)
    }

    fn into_all(mut self) -> Vec<Error> {
        let related = std::mem::take(&mut self.0.related);
        let mut all = vec![self];
        all.extend(related.into_iter().flat_map(Error::into_all));
        all
    }

    /// What went wrong (of the first error).
    pub fn kind(&self) -> &ErrorKind {
        &self.0.kind
    }

    pub(crate) fn kind_mut(&mut self) -> &mut ErrorKind {
        &mut self.0.kind
    }

    /// Says `note` after the message (see [`Error::note`]).
    pub fn set_note(&mut self, note: String) {
        self.0.note = Some(note);
    }

    /// What else the user should know: where the value at fault came from
    /// when not from the file, or why an argument that seems written is
    /// missing.
    pub fn note(&self) -> Option<&str> {
        self.0.note.as_deref()
    }

    /// For a missing argument on a line where `/` begins a comment right
    /// before a word (`Texture2D 6 /tmp/x.png`, glman's single-slash
    /// comment), a note that the path needs quotes.
    fn hint_slash_comment(&mut self) {
        let (ErrorKind::MissingArgument { .. }, Some(text), Some(p)) =
            (&self.0.kind, &self.0.source_text, self.0.position)
        else {
            return;
        };
        let source = Source::new("", text.clone());
        let line = source.line_text(p.line);
        let after_space = line.char_indices().filter(|&(i, c)| {
            c == '/' && (i == 0 || line[..i].ends_with(char::is_whitespace)) && !line[..i].contains('#')
        });
        for (i, _) in after_space {
            let word = line[i..].split_whitespace().next().unwrap_or("");
            if word.len() > 1 && !word.starts_with("//") {
                self.0.note = Some(format!(
                    "`/` starts a comment in GLIB, so `{word}` is not read: write the path in quotes, \"{word}\""
                ));
                return;
            }
        }
    }

    /// The file concerned, if any.
    pub fn file(&self) -> Option<&Path> {
        self.0.file.as_deref()
    }

    /// Line and column, if the error is at a place in the file.
    pub fn position(&self) -> Option<Position> {
        self.0.position
    }

    /// The 1-based line, 0 when the error has no place in a file.
    pub fn line(&self) -> usize {
        self.0.position.map_or(0, |p| p.line)
    }

    /// The 1-based column, 0 when the error has no place in a file.
    pub fn column(&self) -> usize {
        self.0.position.map_or(0, |p| p.column)
    }

    /// The bytes the error is about.
    pub fn span(&self) -> Option<Span> {
        self.0.span
    }

    /// The other errors found in the same pass, in file order.
    pub fn related(&self) -> &[Error] {
        &self.0.related
    }

    /// This error and every related one, in file order.
    pub fn iter(&self) -> impl Iterator<Item = &Error> {
        std::iter::once(self).chain(self.0.related.iter())
    }

    /// How many errors this is (1 + the related ones).
    pub fn count(&self) -> usize {
        1 + self.0.related.len()
    }

    /// The location prefix and message of this one error, without the
    /// related ones: `file:line:col: message`.
    pub fn headline(&self) -> String {
        let mut out = String::new();
        if let Some(file) = &self.0.file {
            out.push_str(&file.display().to_string());
            if let Some(p) = self.0.position {
                out.push_str(&format!(":{}:{}", p.line, p.column));
            }
            out.push_str(": ");
        }
        out.push_str(&self.0.kind.to_string());
        if let Some(note) = &self.0.note {
            out.push_str(&format!(" ({note})"));
        }
        printable(&out)
    }

    /// Every error, each as its headline, the source line and a caret under
    /// the problem, in the style of rustc:
    ///
    /// ```text
    /// scene.glib:3:13: expected a number, found `2x`
    ///   3 | Translate 1 2x 3
    ///     |             ^^
    /// ```
    pub fn render(&self) -> String {
        let mut out = String::new();
        for error in self.iter() {
            out.push_str(&error.headline());
            out.push('\n');
            let binary = error.0.kind == ErrorKind::NotText;
            if let (Some(text), Some(span), Some(p), false) =
                (&error.0.source_text, error.0.span, error.0.position, binary)
            {
                let source = Source::new("", text.clone());
                let line_end = source.position(span.end);
                let width = if line_end.line == p.line { line_end.column - p.column } else { 1 };
                let number = u32::try_from(p.line).unwrap_or(u32::MAX);
                out.push_str(&shadelab_diag::caret_lines(number, source.line_text(p.line), p.column, width));
                out.push('\n');
            }
        }
        out
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.headline())
    }
}

impl std::error::Error for Error {}

impl miette::Diagnostic for Error {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new("shadelab::glib"))
    }

    fn source_code(&self) -> Option<&dyn SourceCode> {
        self.0.source.as_ref().map(|s| s as &dyn SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        let span = self.0.span?;
        let label = if self.0.note.is_some() { "replaced" } else { "here" };
        Some(Box::new(std::iter::once(LabeledSpan::new_primary_with_span(Some(label.to_string()), span))))
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        if self.0.related.is_empty() {
            None
        } else {
            Some(Box::new(self.0.related.iter().map(|e| e as &dyn miette::Diagnostic)))
        }
    }
}

/// Levenshtein distance between two strings, ignoring ASCII case.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().map(|c| c.to_ascii_lowercase()).collect();
    let b: Vec<char> = b.chars().map(|c| c.to_ascii_lowercase()).collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        current[0] = i;
        for j in 1..=b.len() {
            let substitution = previous[j - 1] + usize::from(a[i - 1] != b[j - 1]);
            current[j] = substitution.min(previous[j] + 1).min(current[j - 1] + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

/// The candidate nearest to `word`, if it is close enough to be a likely
/// typo: at most 3 edits, and fewer than half the word's length.
pub(crate) fn suggest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let length = word.chars().count();
    candidates
        .into_iter()
        .map(|c| (edit_distance(word, c), c))
        .filter(|&(d, c)| d <= 3 && d * 2 <= length.max(c.chars().count()) && d > 0)
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_and_suggestions() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("TEAPOT", "teapot"), 0);
        assert_eq!(suggest("Teapott", ["Torus", "Teapot", "Translate"]), Some("Teapot".to_string()));
        assert_eq!(suggest("Zzzzzz", ["Torus", "Teapot"]), None);
    }

    #[test]
    fn render_shows_line_and_caret() {
        let source = Source::new("s.glib", "##OpenGL GLIB\nTranslate 1 2x 3\n");
        let error = Error::at(
            &source,
            Span::new(26, 28),
            ErrorKind::Expected { expected: "a number".into(), found: "2x".into() },
        );
        assert_eq!(error.to_string(), "s.glib:2:13: expected a number, found `2x`");
        assert_eq!(
            error.render(),
            "s.glib:2:13: expected a number, found `2x`\n 2 | Translate 1 2x 3\n   |             ^^\n"
        );
    }
}
