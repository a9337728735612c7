//! What a program tells about the fragments it shades, for `explain`: the
//! records ([`Detail`], [`Evaluation`], [`ShaderTrace`], …) and the
//! [`Explain`] trait every program of the CPU pipeline implements. The
//! probe that draws a scene and collects them for one pixel is
//! [`crate::explain()`].

use glam::Vec4;
use shadelab_light::{Breakdown, SurfacePoint};

use crate::pipeline::{Fragment, PipelineProgram, Weights};

/// Where a fragment lies in its triangle, for [`Explain::explain`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Site {
    /// The fragment.
    pub fragment: Fragment,
    /// The triangle's three vertices, as indices into the draw's vertex range.
    pub vertices: [u32; 3],
    /// The fragment's weights, recomputed from the vertices' clip positions
    /// (the rasterizer's own, from snapped coordinates, differ in the last bits).
    pub weights: Weights,
    /// Which of the three is the provoking vertex.
    pub provoking: usize,
}

/// Where a lighting evaluation ran.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// In the fragment stage, at the fragment.
    Fragment,
    /// In the vertex stage, at this mesh vertex.
    Vertex(u32),
}

/// One evaluation of the lighting equation that went into the pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Where it ran.
    pub stage: Stage,
    /// Its weight in the pixel's colour (1 for a fragment evaluation).
    pub weight: f32,
    /// The point lit, in eye space, as the program passed it (before the
    /// normal is normalized or flipped for a back face).
    pub point: SurfacePoint,
    /// Which side was lit (the back with two-sided lighting on a back face).
    pub front: bool,
    /// Every term.
    pub breakdown: Breakdown,
}

/// What a program tells about one of its fragments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Detail {
    /// The interpolated varyings, by their GLSL names, as the fragment stage saw them.
    pub varyings: Vec<(&'static str, Vec<f32>)>,
    /// The lighting evaluations the colour came from.
    pub evaluations: Vec<Evaluation>,
    /// The texel that multiplied the lit colour, for a textured program.
    pub texture: Option<TextureLookup>,
    /// For the user's GLSL: what its shaders computed (`crate::user`).
    pub shader: Option<ShaderTrace>,
}

/// What the user's shaders computed for one fragment, from the
/// interpreter's trace ([`shadelab_interp::Tracer`]) of a second run of the
/// fragment with the very varyings the rasterizer gave it, so its colour is
/// the one drawn.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShaderTrace {
    /// The vertex stage's outputs at the triangle's three vertices, by name
    /// (`gl_Position` in wgpu's clip space, as the translated shader writes it).
    pub vertices: Vec<Vec<(String, Vec<f32>)>>,
    /// The fragment stage's inputs as interpolated, by name.
    pub inputs: Vec<(String, Vec<f32>)>,
    /// What the fragment stage did, in the order of the user's lines.
    pub lines: Vec<TraceLine>,
    /// The colour it wrote; `None` when it discarded the fragment or stopped.
    pub colour: Option<Vec4>,
    /// Why the fragment stage stopped before its end (a construct the
    /// interpreter does not run, a runaway loop), at the user's
    /// `file:line:col`: `lines` hold what it did before.
    pub error: Option<String>,
}

/// One line's worth of a [`ShaderTrace`]: a variable assigned, a branch
/// taken or a loop run, with the values it had (at most
/// [`TraceLine::SHOWN`] of them, in order, and how many there were).
#[derive(Debug, Clone, PartialEq)]
pub struct TraceLine {
    /// The user's file.
    pub file: std::path::PathBuf,
    /// Its 1-based line.
    pub line: u32,
    /// What happened: `d = …` (a store), `if` (a branch) or `loop`.
    pub what: TraceKind,
    /// The values (a store's value; `taken`/`not taken`; iteration counts).
    pub values: Vec<String>,
    /// How many times it happened (loops run a line many times).
    pub count: usize,
}

impl TraceLine {
    /// The most values kept per line.
    pub const SHOWN: usize = 8;
}

/// The kinds of [`TraceLine`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TraceKind {
    /// A variable assigned, by name.
    Store(String),
    /// An `if` on the line: whether it took its branch.
    Branch,
    /// A loop starting on the line: its iteration counts.
    Loop,
    /// A built-in function's result (`pow`), or a call of the user's
    /// function, by its name.
    Value(String),
}

/// A program that can say how it coloured a fragment.
pub trait Explain: PipelineProgram {
    /// The varyings and lighting evaluations behind `varyings` at `site`.
    fn explain(&self, site: &Site, varyings: &Self::Varyings) -> Detail;

    /// The mesh vertex that draw vertex `index` is (programs that de-index
    /// the mesh map it back).
    fn mesh_vertex(&self, index: u32) -> u32 {
        index
    }
}

/// The lookup of one textured fragment, for `explain`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureLookup {
    /// The texture unit.
    pub unit: u32,
    /// The texture coordinate (s, t).
    pub st: glam::Vec2,
    /// The level of detail λ (≤ 0: magnified, level 0).
    pub lod: f32,
    /// The filtered texel, which multiplies the program's colour.
    pub texel: Vec4,
    /// The program's primary colour, which the texel multiplies, and its
    /// secondary colour, added after (separate specular; else black and the
    /// primary colour is the whole lit colour).
    pub parts: (Vec4, Vec4),
}
