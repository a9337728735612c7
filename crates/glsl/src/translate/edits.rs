//! What a stage declares and the edits planned for its tokens:
//! [`StageEdits`] and its parts. [`super::scan`] builds it; every later
//! pass reads it (and [`super::rename`] adds to its edits), so the passes
//! depend on this file and not on each other's.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::ops::Range;

use crate::lex::{Kind, Token};
use crate::{AttributeKind, Error, SamplerKind, Source, UniformType};

/// Which shader of a program a stage is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum StageKind {
    Vertex,
    /// A geometry shader, run as a compute shader (see [`super::compute`]).
    Geometry,
    /// A tessellation control shader, run as a compute shader (see
    /// [`super::tessellation`]).
    TessControl,
    /// A tessellation evaluation shader, run as the vertex stage of the
    /// draw of the generated vertices.
    TessEvaluation,
    Fragment,
}

/// What a geometry shader's `layout(…) in;` and `layout(…) out;` say, each
/// with the byte offset where it was written.
#[derive(Debug, Clone, Default)]
pub(super) struct GeometryLayout {
    /// `points`, `lines`, `lines_adjacency`, `triangles` or `triangles_adjacency`.
    pub input: Option<(String, usize)>,
    /// `points`, `line_strip` or `triangle_strip`.
    pub output: Option<(String, usize)>,
    /// `max_vertices = N`.
    pub max_vertices: Option<(u32, usize)>,
    /// Vertices of the input primitive, once known (the input arrays' length).
    pub input_vertices: u32,
    /// A control shader's `layout(vertices = N) out;`.
    pub output_vertices: Option<(u32, usize)>,
    /// An evaluation shader's `layout(…) in;` words (domain, spacing,
    /// winding, `point_mode`).
    pub tess: Vec<(String, usize)>,
}

/// Interpolation qualifier of a varying.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Interpolation {
    Default,
    Smooth,
    Flat,
    NoPerspective,
}

impl Interpolation {
    /// The qualifier as written before a declaration (`"flat "`), or nothing.
    pub(super) fn qualifier(self) -> &'static str {
        match self {
            Interpolation::Default => "",
            Interpolation::Smooth => "smooth ",
            Interpolation::Flat => "flat ",
            Interpolation::NoPerspective => "noperspective ",
        }
    }
}

/// A stage input or output the user declared (or a built-in varying used).
#[derive(Debug, Clone)]
pub(super) struct StageVariable {
    pub name: String,
    /// Type text, with an array suffix if any.
    pub ty: String,
    pub interpolation: Interpolation,
    /// Byte offset of the name in the user's file.
    pub at: usize,
    /// `layout(location = N)` the user wrote, if any.
    pub location: Option<u32>,
}

/// A loose uniform: a member of the user block.
#[derive(Debug, Clone)]
pub(super) struct LooseUniform {
    pub name: String,
    pub ty: UniformType,
    /// The length of an array uniform (`uniform float uW[5];`).
    pub count: Option<u32>,
    pub at: usize,
    /// The numbers of its initializer (`uniform float uKa = 0.5;`).
    pub default: Option<Vec<f32>>,
}

impl LooseUniform {
    /// Its type as declared: `float`, `vec3[4]`.
    pub(super) fn declared(&self) -> String {
        match self.count {
            Some(n) => format!("{}[{n}]", self.ty),
            None => self.ty.to_string(),
        }
    }
}

/// A sampler uniform (`uniform sampler2D uTex;`).
#[derive(Debug, Clone)]
pub(super) struct SamplerUniform {
    pub name: String,
    pub kind: SamplerKind,
    pub at: usize,
}

/// A global initializer moved into `main`: the variable's name and the
/// token range of the initializer expression.
#[derive(Debug, Clone)]
pub(super) struct MovedInitializer {
    pub name: String,
    pub name_at: usize,
    pub expr: Range<usize>,
}

/// A located declaration of stage inputs or outputs: the storage word and
/// each declarator's (name, type, interpolation).
#[derive(Debug, Clone)]
pub(super) struct StageDeclaration {
    pub storage: &'static str,
    pub variables: Vec<(String, String, Interpolation)>,
}

/// What the passes do to one token (by index).
#[derive(Debug, Clone)]
pub(super) enum Edit {
    /// Drop the token (newlines are kept so the text keeps its lines).
    Drop,
    /// Replace the token's text.
    Text(String),
    /// Replace by the located declaration of stage inputs or outputs
    /// (located after linking).
    Declare(StageDeclaration),
}

/// The names one function definition declares (parameters and locals), and
/// the token indices its header and body span.
#[derive(Debug, Clone)]
pub(super) struct FunctionScope {
    pub tokens: Range<usize>,
    pub names: HashSet<String>,
}

/// One stage after the scan (and, once [`super::rename`] ran, after the
/// renaming): what it declares and uses, and the edits to its tokens.
pub(super) struct StageEdits<'a> {
    pub source: &'a Source,
    pub stage: StageKind,
    /// Whether the stage is emitted as a compute shader: a geometry shader,
    /// and the vertex shader of a program with one.
    pub compute: bool,
    /// A geometry shader's input and output layout.
    pub geometry: GeometryLayout,
    pub tokens: Vec<Token>,
    pub edits: HashMap<usize, Edit>,
    /// The `#define`s in effect at the end of the file.
    pub defines: Defines,
    pub inputs: Vec<StageVariable>,
    pub outputs: Vec<StageVariable>,
    pub uniforms: Vec<LooseUniform>,
    pub samplers: Vec<SamplerUniform>,
    pub initializers: Vec<MovedInitializer>,
    /// Tokens of moved initializers (`= expr`): not emitted in place.
    pub moved: HashSet<usize>,
    /// Names declared at global scope (variables, functions, structs):
    /// they shadow shadelab's own state names.
    pub globals: HashSet<String>,
    /// Each function's parameters and locals: they shadow shadelab's names
    /// inside that function.
    pub scopes: Vec<FunctionScope>,
    /// Attributes used without a declaration (the translator declares them).
    pub implicit_attributes: Vec<AttributeKind>,
    /// Attributes the user declared.
    pub declared_attributes: Vec<AttributeKind>,
    pub uses_frag_color: bool,
    /// Whether the stage names the surface block.
    pub uses_surface: bool,
    /// Whether the stage writes `gl_PointSize`.
    pub uses_point_size: bool,
    /// Whether the fragment stage reads `gl_FragCoord`.
    pub uses_frag_coord: bool,
    /// The derivative functions it calls (`dFdx`, `dFdy`, `fwidth`).
    pub uses_derivatives: BTreeSet<&'static str>,
    /// Built-in varyings used: index into `GL_VARYINGS`, first use offset.
    pub gl_varyings: Vec<(usize, usize)>,
    /// Offset of the user's `main` name.
    pub main_at: Option<usize>,
    /// Inputs and outputs declared but not emitted: a fragment input no
    /// vertex output feeds and nothing reads, a user output beside
    /// `gl_FragColor` that nothing writes (OpenGL links both).
    pub unused: HashSet<String>,
    /// Fragment inputs the shader writes to (NVIDIA's driver accepts it):
    /// each is read into a global of its name before the user's `main`.
    pub written_inputs: HashSet<String>,
    /// What was read more leniently than GLSL's rules, as the drivers glman
    /// runs on read it ([`crate::ShaderProgram::warnings`]).
    pub warnings: Vec<Error>,
}

impl StageEdits<'_> {
    pub(super) fn text(&self, i: usize) -> &str {
        self.tokens[i].text(&self.source.text)
    }

    pub(super) fn err(&self, i: usize, message: impl Into<String>) -> Error {
        Error::at(self.source, self.tokens[i].start, message)
    }

    pub(super) fn stage_name(&self) -> &'static str {
        match self.stage {
            StageKind::Vertex => "vertex",
            StageKind::Geometry => "geometry",
            StageKind::TessControl => "tessellation control",
            StageKind::TessEvaluation => "tessellation evaluation",
            StageKind::Fragment => "fragment",
        }
    }

    /// Whether the shader declares `word` itself where token `i` stands: a
    /// global, or a parameter or local of the function around it.
    pub(super) fn declares(&self, word: &str, i: usize) -> bool {
        self.globals.contains(word)
            || self.scopes.iter().any(|scope| scope.tokens.contains(&i) && scope.names.contains(word))
    }

    /// Whether a name token `name` stands anywhere outside its declaration
    /// (whose tokens are all edited) and outside member selections.
    pub(super) fn mentions(&self, name: &str) -> bool {
        (0..self.tokens.len()).any(|i| {
            self.tokens[i].kind == Kind::Ident
                && !self.edits.contains_key(&i)
                && self.text(i) == name
                && self.previous_text(i) != Some(".")
        })
    }

    /// The index of the next significant token after `i`.
    pub(super) fn next_significant(&self, i: usize) -> Option<usize> {
        (i + 1..self.tokens.len()).find(|&j| self.tokens[j].significant())
    }

    /// The text of the significant token before `i`.
    pub(super) fn previous_text(&self, i: usize) -> Option<&str> {
        (0..i).rev().find(|&j| self.tokens[j].significant()).map(|j| self.text(j))
    }

    /// The significant token closing the bracket that token `open` opens
    /// (`(`, `[` or `{`), brackets inside it balanced.
    pub(super) fn closing(&self, open: usize) -> Option<usize> {
        let mut depth = 0i32;
        (open..self.tokens.len()).filter(|&j| self.tokens[j].significant()).find(|&j| {
            match self.text(j) {
                "(" | "[" | "{" => depth += 1,
                ")" | "]" | "}" => depth -= 1,
                _ => {}
            }
            depth == 0
        })
    }

    /// The next `n` significant tokens after `i`.
    pub(super) fn following(&self, i: usize, n: usize) -> Vec<usize> {
        (i + 1..self.tokens.len()).filter(|&j| self.tokens[j].significant()).take(n).collect()
    }

    /// The source text of tokens, joined without spaces.
    pub(super) fn joined(&self, tokens: &[usize]) -> String {
        tokens.iter().map(|&i| self.text(i)).collect()
    }

    /// Drops every token from `code[from]` to `code[to]` inclusive, keeping newlines.
    pub(super) fn drop_tokens(&mut self, code: &[usize], from: usize, to: usize) {
        if from > to || from >= code.len() {
            return;
        }
        for i in code[from]..=code[to] {
            if self.tokens[i].kind != Kind::Newline && !self.edits.contains_key(&i) {
                self.edits.insert(i, Edit::Drop);
            }
        }
    }

    /// Index (in `code`) of the token closing the bracket opened at `code[k]`.
    pub(super) fn matching(&self, code: &[usize], k: usize) -> Result<usize, Error> {
        let mut depth = 0i32;
        for (m, &i) in code.iter().enumerate().skip(k) {
            match self.text(i) {
                "(" | "[" | "{" => depth += 1,
                ")" | "]" | "}" => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(m);
                    }
                }
                _ => {}
            }
        }
        Err(self.err(code[k], format!("`{}` is never closed", self.text(code[k]))))
    }
}

/// The object-like macros: name → body; `None` for a function-like one
/// (defined, but not expanded here).
pub(super) type Defines = HashMap<String, Option<String>>;
