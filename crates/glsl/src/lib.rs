//! glman-style GLSL translated into the Vulkan-style GLSL 450 that naga
//! accepts, validated, with a reflection of everything the runtime must feed.
//!
//! # Brief overview
//!
//! [`translate`] takes a glman pair of [`Source`]s (a vertex and a fragment
//! shader as users write them for OpenGL: `#version 120`…`460`,
//! compatibility built-ins such as `gl_Vertex` and `gl_ModelViewMatrix`, the
//! book's aliases `aVertex` and `uModelViewMatrix`, loose `uniform float uKa;`
//! declarations, `attribute`/`varying`, `gl_FragColor`, `texture2D`) and
//! returns a [`Program`]: one validated naga [`Stage`] per shader, each with
//! the GLSL it was compiled from, and a [`Reflection`] of the vertex
//! [`Attribute`]s, the user's [`UniformField`]s with their std140 offsets, the
//! linked [`Varying`]s and whether the [state block](state) is read.
//! [`builtin`] does the same for the programs in the repository's `shaders/`
//! folder. Every failure is an [`Error`] that points into the user's file.
//!
//! # The interface a translated program has
//!
//! - Bind group 0, binding 0: `ShadelabState`, the state block
//!   ([`state::GLSL`], mirrored by [`state::GpuState`]).
//! - Binding 1: `ShadelabUniforms`, the user's loose uniforms in declaration
//!   order, vertex stage first (absent when [`Reflection::uniform_block_size`] is 0).
//! - Binding 2: `ShadelabSurface` ([`state::SURFACE_GLSL`], mirrored by
//!   [`state::GpuSurface`]), only in stages that read it (the `exact` program).
//! - Bindings 8 and up: a texture and a sampler for each `sampler2D`,
//!   `sampler3D` or `samplerCube` uniform ([`Sampler`]).
//! - Vertex inputs at the fixed locations of [`AttributeKind::location`].
//! - Varyings located in the vertex shader's declaration order.
//! - Fragment output 0: the colour (`gl_FragColor`, `gl_FragData[0]` or the
//!   user's first `out vec4`).
//! - The vertex stage writes OpenGL clip space; the translator's epilogue maps
//!   depth to wgpu's [0, 1] (`z' = (z + w) / 2`) after the user's `main`.
//!
//! How the translation works, and why it is a token pass and not a parser, is
//! told in the `translate` module.

#![forbid(unsafe_code)]

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use shadelab_files::FileSource;

pub mod geometry;
mod lex;
pub mod state;
mod translate;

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
        Source { path: path.into(), text: text.into(), parts: Vec::new() }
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
        let read = |path: &Path| shadelab_files::read_text(files, path).map_err(|e| e.to_string());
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

/// `text` (of the file `path`) with each `#include "NAME"` line replaced by
/// NAME's spliced text, NAME read by `read` beside `path`.
fn splice(
    path: PathBuf,
    text: String,
    read: &dyn Fn(&Path) -> Result<String, String>,
    depth: usize,
) -> Result<Source, Error> {
    let file = Source::new(&path, text);
    if !file.text.lines().any(|line| include_name(line).is_some()) {
        return Ok(file);
    }
    let file_text: Arc<str> = file.text.as_str().into();
    let mut spliced = Source { path: path.clone(), text: String::new(), parts: Vec::new() };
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
        let included = path.parent().unwrap_or(Path::new("")).join(name);
        let text = read(&included)
            .map_err(|e| Error::at(&file, at, format!("cannot read the included `{}`: {e}", included.display())))?;
        let child = splice(included, text, read, depth + 1)?;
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

/// A translated, validated vertex + fragment pair.
#[derive(Debug, Clone)]
pub struct Program {
    /// The vertex stage.
    pub vertex: Stage,
    /// The fragment stage.
    pub fragment: Stage,
    /// What the runtime must feed.
    pub reflection: Reflection,
    /// Where the shaders were read more leniently than GLSL's rules, as the
    /// drivers glman runs on read them (`return 0;` in a float function, an
    /// input assigned to): each at its place in the user's file.
    pub warnings: Vec<Error>,
    /// The geometry stage, run as compute shaders, when the program has a
    /// geometry shader ([`translate_geometry`]); `vertex` is then the
    /// generated stage that feeds the fragment shader the emitted vertices.
    /// After tessellation shaders, its `vertex` stage is the evaluation
    /// shader, run once per generated vertex.
    pub geometry: Option<geometry::GeometryStages>,
    /// The tessellation stages, when the program has tessellation shaders
    /// ([`translate_tessellation`]); `vertex` is then the evaluation
    /// shader, run on the tessellator's vertices.
    pub tessellation: Option<geometry::TessellationStages>,
}

/// One translated stage.
#[derive(Debug, Clone)]
pub struct Stage {
    /// The naga module (entry point `main`).
    pub module: naga::Module,
    /// naga's validation result for it.
    pub info: naga::valid::ModuleInfo,
    /// The generated Vulkan-style GLSL the module was compiled from.
    pub glsl: String,
    /// Where the stage first uses double precision ([`Reflection::needs_f64`]).
    pub needs_f64: Option<Error>,
    /// The user's shader the stage was translated from.
    source: Source,
    /// Per byte of `glsl`: the byte of `source` it was copied from, or
    /// `None` for generated text.
    origin: Vec<Option<usize>>,
}

impl Stage {
    /// The stage from its parts.
    pub(crate) fn new(
        module: naga::Module,
        info: naga::valid::ModuleInfo,
        glsl: String,
        needs_f64: Option<Error>,
        source: &Source,
        origin: Vec<Option<usize>>,
    ) -> Stage {
        Stage { module, info, glsl, needs_f64, source: source.clone(), origin }
    }

    /// The place in the user's file (file, 1-based line and column) that
    /// byte `generated` of [`Stage::glsl`] (a naga span's start) was
    /// translated from: the nearest user text on its line, before it
    /// first; `None` for a line of generated code only.
    pub fn place(&self, generated: usize) -> Option<(&Path, u32, u32)> {
        self.user_offset(generated).map(|offset| self.source.place(offset))
    }

    /// [`Stage::place`]'s byte offset in the user's text.
    fn user_offset(&self, generated: usize) -> Option<usize> {
        let at = generated.min(self.origin.len().checked_sub(1)?);
        let line_start = self.glsl[..at].rfind('\n').map_or(0, |p| p + 1);
        let line_end = self.glsl[at..].find('\n').map_or(self.glsl.len(), |p| at + p);
        self.origin[at]
            .or_else(|| self.origin[line_start..at].iter().rev().find_map(|o| *o))
            .or_else(|| self.origin[at..line_end].iter().find_map(|o| *o))
    }

    /// An error with `message` at the user's place of byte `generated` of
    /// [`Stage::glsl`] (the file alone when there is none).
    pub fn error_at(&self, generated: Option<usize>, message: impl Into<String>) -> Error {
        match generated.and_then(|g| self.user_offset(g)) {
            Some(offset) => Error::at(&self.source, offset, message),
            None => Error::without_location(&self.source.path, message),
        }
    }

    /// The stage as WGSL (naga's WGSL back end), for use in one's own wgpu
    /// application.
    pub fn wgsl(&self) -> Result<String, Error> {
        naga::back::wgsl::write_string(&self.module, &self.info, naga::back::wgsl::WriterFlags::EXPLICIT_TYPES)
            .map_err(|e| Error::without_location("<generated>", format!("cannot write WGSL: {e}")))
    }
}

/// Everything a translated program reads from the runtime.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Reflection {
    /// The vertex inputs the vertex stage declares or uses, by location.
    pub attributes: Vec<Attribute>,
    /// The user's loose uniforms: the members of `ShadelabUniforms` (binding 1), in order.
    pub uniforms: Vec<UniformField>,
    /// Size in bytes of `ShadelabUniforms` (0: no user uniforms, binding 1 absent).
    pub uniform_block_size: u32,
    /// The linked varyings (vertex outputs), by location.
    pub varyings: Vec<Varying>,
    /// Whether either stage reads the state block (binding 0).
    pub uses_state: bool,
    /// Whether either stage reads the surface block (binding 2).
    pub uses_surface: bool,
    /// The texture uniforms, each a texture and a sampler binding.
    pub samplers: Vec<Sampler>,
    /// Where the program first uses double precision, as the error a
    /// renderer reports when its device lacks `SHADER_F64`.
    pub needs_f64: Option<Error>,
}

impl Reflection {
    /// The user uniform called `name`.
    pub fn uniform(&self, name: &str) -> Option<&UniformField> {
        self.uniforms.iter().find(|u| u.name == name)
    }
}

/// A vertex input the program reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Attribute {
    /// Which mesh attribute.
    pub kind: AttributeKind,
    /// Its shader location (always `kind.location()`).
    pub location: u32,
}

/// The mesh attributes shadelab feeds, at fixed locations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AttributeKind {
    /// Location 0: `gl_Vertex`, `aVertex` (vec4, w = 1).
    Vertex,
    /// Location 1: `gl_Normal`, `aNormal` (vec3).
    Normal,
    /// Location 2: `gl_Color`, `aColor` (vec4).
    Color,
    /// Location 3: `gl_MultiTexCoord0`, `aTexCoord0` (vec4 (s, t, 0, 1)).
    TexCoord0,
    /// Location 4: `aTangent` (vec3, shadelab).
    Tangent,
    /// Location 5: `aBarycentric` (vec3, shadelab; the wireframe program).
    Barycentric,
    /// Location 6: `aPatch` (uint, shadelab): the Bézier patch a vertex lies
    /// on (`Mesh::patches`), for exact shading of the teapot.
    Patch,
    /// Location 7: `Tangent` (vec3, glman's): the sphere's tangent toward
    /// its north pole (+Y), as glman feeds its `Sphere`; on other shapes
    /// the same rule, the surface direction most nearly +Y.
    PoleTangent,
}

impl AttributeKind {
    /// Every kind, by location.
    pub const ALL: [AttributeKind; 8] = [
        AttributeKind::Vertex,
        AttributeKind::Normal,
        AttributeKind::Color,
        AttributeKind::TexCoord0,
        AttributeKind::Tangent,
        AttributeKind::Barycentric,
        AttributeKind::Patch,
        AttributeKind::PoleTangent,
    ];

    /// The fixed shader location.
    pub fn location(self) -> u32 {
        self as u32
    }

    /// The book's name (`aVertex`, …), which the translated GLSL uses.
    pub fn name(self) -> &'static str {
        match self {
            AttributeKind::Vertex => "aVertex",
            AttributeKind::Normal => "aNormal",
            AttributeKind::Color => "aColor",
            AttributeKind::TexCoord0 => "aTexCoord0",
            AttributeKind::Tangent => "aTangent",
            AttributeKind::Barycentric => "aBarycentric",
            AttributeKind::Patch => "aPatch",
            AttributeKind::PoleTangent => "Tangent",
        }
    }

    /// OpenGL's compatibility name, where there is one.
    pub fn gl_name(self) -> Option<&'static str> {
        match self {
            AttributeKind::Vertex => Some("gl_Vertex"),
            AttributeKind::Normal => Some("gl_Normal"),
            AttributeKind::Color => Some("gl_Color"),
            AttributeKind::TexCoord0 => Some("gl_MultiTexCoord0"),
            AttributeKind::Tangent | AttributeKind::Barycentric | AttributeKind::Patch | AttributeKind::PoleTangent => {
                None
            }
        }
    }

    /// The GLSL type the translator declares when the shader uses the
    /// attribute without declaring it (OpenGL's types for the `gl_` names).
    pub fn glsl_type(self) -> &'static str {
        match self {
            AttributeKind::Vertex | AttributeKind::Color | AttributeKind::TexCoord0 => "vec4",
            AttributeKind::Normal
            | AttributeKind::Tangent
            | AttributeKind::Barycentric
            | AttributeKind::PoleTangent => "vec3",
            AttributeKind::Patch => "uint",
        }
    }

    /// The kind a GLSL name (book or OpenGL) denotes.
    pub fn from_name(name: &str) -> Option<AttributeKind> {
        AttributeKind::ALL.into_iter().find(|k| k.name() == name || k.gl_name() == Some(name))
    }
}

/// One member of the user block `ShadelabUniforms`.
#[derive(Debug, Clone, PartialEq)]
pub struct UniformField {
    /// The uniform's name as declared (what a GLIB slider binds to).
    pub name: String,
    /// Its type (an array's element type).
    pub ty: UniformType,
    /// An array's length (`uniform float uW[5];`); `None` for one value.
    pub count: Option<u32>,
    /// Its std140 byte offset in the block, as naga lays it out.
    pub offset: u32,
    /// The numbers of the shader's initializer (`uniform float uKa = 0.5;`):
    /// the value when the GLIB `Program` line gives none, as OpenGL sets an
    /// initialized uniform at link time.
    pub default: Option<Vec<f32>>,
}

/// The types a loose uniform may have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UniformType {
    /// `float`.
    Float,
    /// `int`.
    Int,
    /// `bool`, stored as a 4-byte int (0 or 1): GPU buffers cannot hold bools.
    Bool,
    /// `vec2`.
    Vec2,
    /// `vec3`.
    Vec3,
    /// `vec4`.
    Vec4,
    /// `ivec2`.
    IVec2,
    /// `ivec3`.
    IVec3,
    /// `ivec4`.
    IVec4,
    /// `mat3`, std140: three columns of 16 bytes.
    Mat3,
    /// `mat4`.
    Mat4,
    /// `double` (GLSL 4.00; needs the adapter's `SHADER_F64`): 8 bytes.
    Double,
}

impl UniformType {
    /// The type of a GLSL type name.
    pub fn from_glsl(name: &str) -> Option<UniformType> {
        Some(match name {
            "float" => UniformType::Float,
            "int" => UniformType::Int,
            "bool" => UniformType::Bool,
            "vec2" => UniformType::Vec2,
            "vec3" => UniformType::Vec3,
            "vec4" => UniformType::Vec4,
            "ivec2" => UniformType::IVec2,
            "ivec3" => UniformType::IVec3,
            "ivec4" => UniformType::IVec4,
            "mat3" | "mat3x3" => UniformType::Mat3,
            "mat4" | "mat4x4" => UniformType::Mat4,
            "double" => UniformType::Double,
            _ => return None,
        })
    }

    /// The GLSL name.
    pub fn glsl(self) -> &'static str {
        match self {
            UniformType::Float => "float",
            UniformType::Int => "int",
            UniformType::Bool => "bool",
            UniformType::Vec2 => "vec2",
            UniformType::Vec3 => "vec3",
            UniformType::Vec4 => "vec4",
            UniformType::IVec2 => "ivec2",
            UniformType::IVec3 => "ivec3",
            UniformType::IVec4 => "ivec4",
            UniformType::Mat3 => "mat3",
            UniformType::Mat4 => "mat4",
            UniformType::Double => "double",
        }
    }

    /// Bytes the value occupies in the block (a `mat3` is 48: std140 pads
    /// each column to 16).
    pub fn size(self) -> u32 {
        match self {
            UniformType::Float | UniformType::Int | UniformType::Bool => 4,
            UniformType::Vec2 | UniformType::IVec2 | UniformType::Double => 8,
            UniformType::Vec3 | UniformType::IVec3 => 12,
            UniformType::Vec4 | UniformType::IVec4 => 16,
            UniformType::Mat3 => 48,
            UniformType::Mat4 => 64,
        }
    }

    /// The std140 stride of an array of this type: its size rounded up to
    /// a vec4 (OpenGL 4.5 §7.6.2.2, rule 4).
    pub fn array_stride(self) -> u32 {
        self.size().next_multiple_of(16)
    }

    /// Number of scalar components (9 and 16 for the matrices).
    pub fn components(self) -> usize {
        match self {
            UniformType::Float | UniformType::Int | UniformType::Bool | UniformType::Double => 1,
            UniformType::Vec2 | UniformType::IVec2 => 2,
            UniformType::Vec3 | UniformType::IVec3 => 3,
            UniformType::Vec4 | UniformType::IVec4 => 4,
            UniformType::Mat3 => 9,
            UniformType::Mat4 => 16,
        }
    }
}

impl fmt::Display for UniformType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.glsl())
    }
}

/// A varying: a vertex output linked by name to a fragment input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Varying {
    /// Its name in both stages.
    pub name: String,
    /// Its GLSL type (`vec3`, `float`, …, with `[N]` for an array).
    pub ty: String,
    /// The location both stages use.
    pub location: u32,
    /// `flat`: not interpolated (the provoking vertex's value).
    pub flat: bool,
    /// `noperspective`: interpolated linearly in window space.
    pub noperspective: bool,
    /// Whether the fragment stage reads it.
    pub used_by_fragment: bool,
}

/// A texture uniform (`uniform sampler2D uTex;`), split as Vulkan GLSL needs
/// into a texture and a sampler binding.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sampler {
    /// The uniform's name.
    pub name: String,
    /// Its dimension.
    pub kind: SamplerKind,
    /// Binding of the texture in group 0.
    pub texture_binding: u32,
    /// Binding of the sampler in group 0.
    pub sampler_binding: u32,
}

/// The sampler types the translator understands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SamplerKind {
    /// `sampler1D`.
    D1,
    /// `sampler2D`.
    D2,
    /// `sampler3D`.
    D3,
    /// `samplerCube`.
    Cube,
}

/// A translation or compilation error, located in the user's file.
///
/// Displayed as `file:line:col: message`, then the offending line and a
/// caret under the column. `line` and `column` are 1-based; 0 when the error
/// has no place in a file (an unreadable file).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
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

/// Translates and validates a glman-style vertex + fragment pair.
pub fn translate(vertex: &Source, fragment: &Source) -> Result<Program, Error> {
    translate::translate(vertex, fragment)
}

/// The primitive types a GLIB file gives an old-style (EXT) geometry
/// shader that has no layout qualifiers: `GeometryInput gl_triangles`,
/// `GeometryOutput gl_triangle_strip`. A shader's own layout wins.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct GeometryPrimitives {
    /// `GeometryInput`.
    pub input: Option<geometry::InputPrimitive>,
    /// `GeometryOutput`.
    pub output: Option<geometry::OutputPrimitive>,
}

impl GeometryPrimitives {
    /// GLIB's `GeometryInput` and `GeometryOutput` words (`gl_triangles`,
    /// any case); a word that names no primitive gives none.
    pub fn from_names(input: Option<&str>, output: Option<&str>) -> GeometryPrimitives {
        GeometryPrimitives {
            input: input.and_then(geometry::InputPrimitive::from_name),
            output: output.and_then(geometry::OutputPrimitive::from_name),
        }
    }
}

/// The shaders a program may have between its vertex and fragment shaders.
#[derive(Debug, Clone, Copy, Default)]
pub struct MiddleStages<'a> {
    /// A geometry shader, with the primitives GLIB's lines gave.
    pub geometry: Option<(&'a Source, GeometryPrimitives)>,
    /// Tessellation control and evaluation shaders.
    pub tessellation: Option<(&'a Source, &'a Source)>,
}

/// Translates and validates a program with any of the middle stages: the
/// one of [`translate`], [`translate_geometry`], [`translate_tessellation`]
/// and [`translate_tessellation_geometry`] that `middle` calls for.
pub fn translate_program(vertex: &Source, middle: MiddleStages<'_>, fragment: &Source) -> Result<Program, Error> {
    match (middle.geometry, middle.tessellation) {
        (None, None) => translate(vertex, fragment),
        (Some((geometry, given)), None) => translate_geometry(vertex, geometry, fragment, &given),
        (geometry, Some((control, evaluation))) => {
            let geometry = geometry.as_ref().map(|(source, given)| (*source, given));
            translate::translate_tessellation(vertex, control, evaluation, geometry, fragment)
        }
    }
}

/// Translates and validates a glman-style program with a geometry shader:
/// the vertex and geometry stages become compute shaders and the fragment
/// stage reads what the geometry shader emits (see [`geometry`]).
pub fn translate_geometry(
    vertex: &Source,
    geometry: &Source,
    fragment: &Source,
    given: &GeometryPrimitives,
) -> Result<Program, Error> {
    translate::translate_geometry(vertex, geometry, fragment, given)
}

/// Translates and validates a glman-style program with tessellation
/// shaders: the vertex and control stages become compute shaders, the
/// evaluation stage the vertex stage of the tessellator's vertices (see
/// [`geometry`]).
pub fn translate_tessellation(
    vertex: &Source,
    control: &Source,
    evaluation: &Source,
    fragment: &Source,
) -> Result<Program, Error> {
    translate::translate_tessellation(vertex, control, evaluation, None, fragment)
}

/// Translates and validates a glman-style program with tessellation
/// shaders and a geometry shader after them: the evaluation stage becomes a
/// compute shader too, feeding the geometry stage (see [`geometry`]).
pub fn translate_tessellation_geometry(
    vertex: &Source,
    control: &Source,
    evaluation: &Source,
    geometry: &Source,
    fragment: &Source,
    given: &GeometryPrimitives,
) -> Result<Program, Error> {
    translate::translate_tessellation(vertex, control, evaluation, Some((geometry, given)), fragment)
}

/// The names of the built-in programs, each `shaders/NAME.vert` + `.frag`.
pub const BUILTINS: [&str; 9] =
    ["flat", "smooth", "phong", "anisotropic", "spot", "spotads", "exact", "fixedfunction", "wireframe"];

/// A built-in program (one of [`BUILTINS`]), from the repository's `shaders/`
/// folder (embedded at build time), translated like any user program.
pub fn builtin(name: &str) -> Result<Program, Error> {
    let (vert, frag) = builtin_source(name)?;
    translate(&vert, &frag)
}

/// The shared GLSL of the built-in programs, `shaders/lib/`, which they
/// `#include`.
const SHADER_LIBRARY: [(&str, &str); 2] = [
    ("shaders/lib/ads.glsl", include_str!("../../../shaders/lib/ads.glsl")),
    ("shaders/lib/normalize.glsl", include_str!("../../../shaders/lib/normalize.glsl")),
];

/// The sources of a built-in program, as in `shaders/` (embedded at build
/// time) with the files of `shaders/lib/` they include spliced in: each
/// source is self-contained, and an error in spliced text names its
/// `shaders/lib/` file.
pub fn builtin_source(name: &str) -> Result<(Source, Source), Error> {
    macro_rules! pair {
        ($name:literal) => {
            (
                (concat!("shaders/", $name, ".vert"), include_str!(concat!("../../../shaders/", $name, ".vert"))),
                (concat!("shaders/", $name, ".frag"), include_str!(concat!("../../../shaders/", $name, ".frag"))),
            )
        };
    }
    let (vertex, fragment) = match name {
        "flat" => pair!("flat"),
        "smooth" => pair!("smooth"),
        "phong" => pair!("phong"),
        "anisotropic" => pair!("anisotropic"),
        "spot" => pair!("spot"),
        "spotads" => pair!("spotads"),
        "exact" => pair!("exact"),
        "fixedfunction" => pair!("fixedfunction"),
        "wireframe" => pair!("wireframe"),
        _ => {
            return Err(Error::without_location(
                format!("shaders/{name}"),
                format!("no built-in program `{name}` (there are: {})", BUILTINS.join(", ")),
            ));
        }
    };
    let library = |path: &Path| {
        let wanted = path.to_string_lossy().replace('\\', "/");
        SHADER_LIBRARY.iter().find(|(name, _)| *name == wanted).map(|(_, text)| text.to_string()).ok_or_else(|| {
            let names: Vec<&str> = SHADER_LIBRARY.iter().map(|(name, _)| *name).collect();
            format!("not in the built-in library ({})", names.join(", "))
        })
    };
    let spliced = |(path, text): (&str, &str)| splice(path.into(), text.to_string(), &library, 0);
    Ok((spliced(vertex)?, spliced(fragment)?))
}
