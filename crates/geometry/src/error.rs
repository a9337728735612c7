//! The crate's one error type, [`GeometryError`], and what can be wrong in an
//! OBJ file, [`ObjErrorKind`].
//!
//! OBJ errors carry the file name as the caller gave it and, where a line is
//! at fault, its 1-based line and column (columns count characters), so they
//! print the way compilers do: `model.obj:12:3: face index 9 out of range (the
//! file has 8 vertices)`.

use std::fmt;

/// Everything that can go wrong in this crate.
#[derive(Debug, thiserror::Error)]
pub enum GeometryError {
    /// A line of an OBJ file is malformed or out of bounds.
    #[error("{file}:{line}:{column}: {kind}")]
    Obj {
        /// The file name, as given to [`crate::load_obj`] or [`crate::parse_obj`].
        file: String,
        /// 1-based line number.
        line: usize,
        /// 1-based column, in characters.
        column: usize,
        /// What is wrong.
        kind: ObjErrorKind,
    },
    /// An OBJ file is wrong as a whole (too large, no faces).
    #[error("{file}: {kind}")]
    ObjFile {
        /// The file name, as given.
        file: String,
        /// What is wrong.
        kind: ObjErrorKind,
    },
    /// A file could not be read.
    #[error("{file}: {source}")]
    Io {
        /// The file name, as given.
        file: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A shapefile is malformed.
    #[error("{file}: {reason}")]
    Shapefile {
        /// The file name, as given to [`crate::load_shp`].
        file: String,
        /// What is wrong, and at which byte.
        reason: String,
    },
    /// [`crate::Mesh::validate`] found an inconsistency.
    #[error("invalid mesh: {reason}")]
    InvalidMesh {
        /// What is inconsistent, e.g. `index 9 out of range (8 vertices)`.
        reason: String,
    },
}

impl GeometryError {
    /// The OBJ error kind, if this is an OBJ error.
    pub fn obj_kind(&self) -> Option<&ObjErrorKind> {
        match self {
            GeometryError::Obj { kind, .. } | GeometryError::ObjFile { kind, .. } => Some(kind),
            _ => None,
        }
    }

    /// The 1-based (line, column) the error points at, if it points at one.
    pub fn location(&self) -> Option<(usize, usize)> {
        match self {
            GeometryError::Obj { line, column, .. } => Some((*line, *column)),
            _ => None,
        }
    }
}

/// The three kinds of element an OBJ face indexes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// A position (`v` line).
    Vertex,
    /// A texture coordinate (`vt` line).
    TexCoord,
    /// A normal (`vn` line).
    Normal,
}

impl ElementKind {
    /// The OBJ keyword that defines this element.
    pub fn keyword(self) -> &'static str {
        match self {
            ElementKind::Vertex => "v",
            ElementKind::TexCoord => "vt",
            ElementKind::Normal => "vn",
        }
    }

    /// The word placed before "index" in messages ("" for positions).
    fn index_label(self) -> &'static str {
        match self {
            ElementKind::Vertex => "",
            ElementKind::TexCoord => "texture-coordinate ",
            ElementKind::Normal => "normal ",
        }
    }

    /// "1 vertex", "8 vertices", "2 texture coordinates", ...
    fn count(self, n: usize) -> String {
        let (one, many) = match self {
            ElementKind::Vertex => ("vertex", "vertices"),
            ElementKind::TexCoord => ("texture coordinate", "texture coordinates"),
            ElementKind::Normal => ("normal", "normals"),
        };
        format!("{n} {}", if n == 1 { one } else { many })
    }
}

impl fmt::Display for ElementKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ElementKind::Vertex => "vertices",
            ElementKind::TexCoord => "texture coordinates",
            ElementKind::Normal => "normals",
        })
    }
}

/// What is wrong with an OBJ file or one of its lines.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ObjErrorKind {
    /// The file is larger than [`crate::limits::MAX_OBJ_BYTES`].
    #[error("the file is {size} bytes, more than the limit of {limit} bytes")]
    TooLarge {
        /// The file's size in bytes.
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// The file is not UTF-8 text (the column points at the first bad byte).
    #[error("invalid UTF-8")]
    InvalidUtf8,
    /// A token that should be a number is not one.
    #[error("expected a number, found `{token}`")]
    NotANumber {
        /// The offending token.
        token: String,
    },
    /// A number is infinite or NaN (or overflows `f32`).
    #[error("`{token}` is not a finite number")]
    NotFinite {
        /// The offending token.
        token: String,
    },
    /// A `v`, `vt` or `vn` line has the wrong number of numbers.
    #[error("`{keyword}` needs {expected}, found {found}")]
    WrongArity {
        /// The line's keyword.
        keyword: &'static str,
        /// What it needs, in words.
        expected: &'static str,
        /// How many numbers the line has.
        found: usize,
    },
    /// A `v` line's homogeneous w is zero.
    #[error("vertex w is 0")]
    ZeroW,
    /// A face lists fewer than three vertices.
    #[error("a face needs at least 3 vertices, found {found}")]
    TooFewCorners {
        /// How many it lists.
        found: usize,
    },
    /// A face vertex is not `v`, `v/vt`, `v//vn` or `v/vt/vn`.
    #[error("malformed face vertex `{token}` (expected v, v/vt, v//vn or v/vt/vn)")]
    MalformedCorner {
        /// The offending token.
        token: String,
    },
    /// A face index is 0 (OBJ counts from 1).
    #[error("face {}index 0 is invalid (OBJ indices start at 1)", .what.index_label())]
    ZeroIndex {
        /// Which kind of element the index refers to.
        what: ElementKind,
    },
    /// A positive face index is larger than the number of elements in the file.
    #[error("face {}index {index} out of range (the file has {})", .what.index_label(), .what.count(*.count))]
    IndexOutOfRange {
        /// Which kind of element the index refers to.
        what: ElementKind,
        /// The index as written.
        index: String,
        /// How many such elements the file defines.
        count: usize,
    },
    /// A negative (relative) face index reaches before the first element.
    #[error("relative face {}index {index} out of range ({} defined before this line)", .what.index_label(), .what.count(*.count))]
    RelativeIndexOutOfRange {
        /// Which kind of element the index refers to.
        what: ElementKind,
        /// The index as written.
        index: String,
        /// How many such elements precede the line.
        count: usize,
    },
    /// The file has more elements than [`crate::limits`] allows.
    #[error("more than {limit} {what}")]
    TooMany {
        /// What there are too many of ("vertices", "triangles", ...).
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// A line ends with `\` (line continuation), which is not supported.
    #[error("line continuation (`\\` at the end of a line) is not supported")]
    LineContinuation,
    /// The file has no faces (it may be empty).
    #[error("the file has no faces")]
    NoFaces,
    /// `tobj` rejected text this crate had already checked (a bug here).
    #[error("tobj rejected the file: {0}")]
    Tobj(String),
}
