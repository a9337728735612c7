//! The programmable pipeline: vertex stage → clip → rasterize → fragment
//! stage, with a depth test, in parallel bands.
//!
//! # Design
//!
//! A [`PipelineProgram`] is a vertex function and a fragment function; its fields are
//! its uniforms (euc's convention), and its [`Varyings`] type says how each
//! value crosses the triangle. Fixed-function state is plain data
//! ([`DrawState`]).
//!
//! [`draw`] runs the vertex stage once per vertex (not per corner), in
//! parallel, [`LANES`] vertices at a time ([`PipelineProgram::vertex_batch`]), and
//! maps each vertex to the window once: divided by w, mapped as OpenGL maps
//! it (`x_w = (x_ndc + 1)·w/2`, depth `(z_ndc + 1)/2`) and snapped to 1/256
//! pixel. Triangles are then set up in submission order: the provoking
//! vertex's flat values are copied to its neighbours, a triangle that
//! crosses a clip plane is clipped in clip space ([`clip`]) and its pieces
//! mapped, each is culled by its window-space winding (counter-clockwise is
//! front), its edge functions are set up, and it is binned to horizontal
//! bands of [`BAND_ROWS`] rows (in parallel chunks, whose bins each band
//! reads in order). Each band owns its rows of the colour and depth buffers
//! and draws its triangles in submission order, so the image is the same,
//! bit for bit, with any number of threads. The buffers a draw needs
//! (vertices, triangles, bins, each band's winners) are kept for the next
//! draw (`scratch`), so frame after frame allocates nothing.
//!
//! Coverage follows the rules GPUs and OpenGL implementations use: pixel
//! centres at half-integers, integer edge functions on the snapped vertices,
//! and the top-left rule, so two triangles sharing an edge cover each pixel
//! of it exactly once. The depth test (`GL_LESS`) runs before the fragment
//! stage, unless the stage writes its own depth ([`PipelineProgram::writes_depth`]:
//! then after it, on that depth); a discarded fragment writes nothing.
//!
//! A program that never discards is drawn deferred: a depth pass keeps,
//! per pixel, the triangle that won the depth test, and a shading pass
//! shades each pixel once (overdrawn fragments cost no shading). The depth
//! pass tests four pixels of a row at once in 32-bit lanes when the
//! triangle's edge values fit (`narrow`: any triangle up to about fifty
//! pixels across), with the same integers and the same depth
//! arithmetic as one pixel at a time.
//!
//! Tried and rejected, each measured slower or no faster on the reference
//! frame:
//!
//! - floating-point edge functions (shared edges leak or double-draw under
//!   rounding);
//! - a tile grid instead of bands (no faster on two cores for these
//!   scenes, and bands keep each thread's writes contiguous), and bands of
//!   32 rows (Gouraud on two threads 20% slower: fewer bands balance worse);
//! - in the depth pass, eight pixels per lane group instead of four (SSE2
//!   has sixteen registers), groups on a grid of four columns (more groups
//!   per row), and testing every group without first asking whether any
//!   of its pixels is covered (more loads and stores), ending a row
//!   at the first empty group after a covered one (no faster), the group
//!   written with the `wide` crate's explicit SIMD types (the same speed:
//!   LLVM vectorizes the arrays already), and only the "any covered" test
//!   as one `movmskps` (15% slower: LLVM then stepped the edge values in
//!   scalar registers);
//! - depth as a plane over the pixels (`z₀ + dy·∂z/∂y + dx·∂z/∂x`, the
//!   same operations in every pass so that `explain` still agrees): 0–5%
//!   slower, though it leaves the depth pass 3 operations a group of 14 —
//!   the pass's time is not in its arithmetic;
//! - the shading pass's weights four pixels of a run at a time;
//! - a 16-byte `Edge` (steps derived from the edge's extent) to
//!   make a triangle smaller: the derivations cost more than the memory;
//! - `pow` as Cephes' `exp2(n·log2 x)` polynomials in SIMD lanes: slower
//!   on SSE2 than glibc's `powf` (which picks its FMA version at run time);
//!   whole exponents are raised by squaring instead
//!   (`shadelab_light::power`).
//!
//! # What was measured
//!
//! The reference frame (examples/bench-sphere.glib: 65,024 triangles,
//! 1024², 414,372 fragments, Phong with half-angle specular, and Gouraud):
//! see the README's Speed section for the table (`scripts/bench-compare.sh`)
//! and the profile of what is left.

pub mod clip;
mod raster;
mod scratch;
mod varying;

use glam::Vec4;
use rayon::prelude::*;

pub use raster::{BAND_ROWS, Fragment, blend};
pub use shadelab_light::batch::LANES;
pub use shadelab_render::to_rgba8;
pub use varying::{Derivatives, Flat, Interpolate, NoPerspective, Smooth, Varyings, Weights};

use crate::Target;

/// A shader program: the vertex and fragment stages of one draw.
pub trait PipelineProgram: Sync {
    /// What the vertex stage passes to the fragment stage.
    type Varyings: Varyings;

    /// Whether [`fragment`](PipelineProgram::fragment) may return `None`. A program
    /// that never discards sets this to `false`, which lets the rasterizer
    /// shade each pixel once instead of once per fragment that passes the
    /// depth test (the image is the same).
    const MAY_DISCARD: bool = true;

    /// Whether this program's fragment stage may discard: by default
    /// [`PipelineProgram::MAY_DISCARD`]; a program that knows better at run time
    /// (the user's GLSL without `discard`) says so.
    fn may_discard(&self) -> bool {
        Self::MAY_DISCARD
    }

    /// The vertex stage for vertex `index` of the draw's vertex range:
    /// its clip-space position (`gl_Position`) and varyings.
    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings);

    /// The vertex stage for the vertices `first..first + out.len()` (at
    /// most [`LANES`]), into `out`: what [`vertex`](PipelineProgram::vertex) gives
    /// each, to the bit. By default one at a time; a program that lights
    /// its vertices in SIMD lanes overrides it.
    fn vertex_batch(&self, first: u32, out: &mut [clip::ClipVertex<Self::Varyings>]) {
        vertex_each(self, first, out);
    }

    /// The fragment stage: the colour of one fragment, or `None` to discard it.
    fn fragment(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<Vec4>;

    /// Whether [`fragment_batch`](PipelineProgram::fragment_batch) is worth
    /// gathering fragments for (a program that overrides it says so); the
    /// rasterizer otherwise shades one fragment at a time.
    const BATCHES: bool = false;

    /// The fragment stage of several fragments at once (at most [`LANES`]),
    /// each colour (or `None`) into `colours`: what [`fragment`](PipelineProgram::fragment)
    /// gives each, to the bit. By default one at a time; a program whose
    /// lighting runs in SIMD lanes (`shadelab_light::batch`) overrides it.
    fn fragment_batch(&self, fragments: &[Fragment], varyings: &[Self::Varyings], colours: &mut [Option<Vec4>]) {
        fragment_each(self, fragments, varyings, colours);
    }

    /// Whether the fragment stage writes its own depth (`gl_FragDepth`):
    /// then the depth test runs after it, on [`fragment_depth`]'s depth.
    ///
    /// [`fragment_depth`]: PipelineProgram::fragment_depth
    fn writes_depth(&self) -> bool {
        false
    }

    /// The fragment stage with the depth it writes (window depth, clamped
    /// to [0, 1] as OpenGL clamps `gl_FragDepth`); by default the
    /// fragment's own.
    fn fragment_depth(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<(Vec4, f32)> {
        self.fragment(fragment, varyings).map(|colour| (colour, fragment.depth))
    }

    /// The fragment's colour in the two parts texturing treats apart: the
    /// primary colour, which a texture modulates, and the secondary colour
    /// OpenGL adds after texturing (the colour sum, OpenGL 2.1 §3.11; only
    /// separate specular makes one). By default the whole colour is primary.
    fn fragment_parts(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<(Vec4, Vec4)> {
        self.fragment(fragment, varyings).map(|colour| (colour, Vec4::ZERO))
    }
}

/// [`PipelineProgram::vertex`] of each vertex in turn, into `out`: what a
/// [`PipelineProgram::vertex_batch`] gives, the way a program without lanes gives it.
pub fn vertex_each<P: PipelineProgram + ?Sized>(program: &P, first: u32, out: &mut [clip::ClipVertex<P::Varyings>]) {
    for (vertex, index) in out.iter_mut().zip(first..) {
        let (position, varyings) = program.vertex(index);
        *vertex = clip::ClipVertex { position, varyings };
    }
}

/// [`PipelineProgram::fragment`] of each fragment in turn, into `colours`: what a
/// [`PipelineProgram::fragment_batch`] gives, the way a program without lanes (or
/// one whose lanes do not apply) gives it.
pub fn fragment_each<P: PipelineProgram + ?Sized>(
    program: &P,
    fragments: &[Fragment],
    varyings: &[P::Varyings],
    colours: &mut [Option<Vec4>],
) {
    for ((fragment, varyings), colour) in fragments.iter().zip(varyings).zip(colours.iter_mut()) {
        *colour = program.fragment(fragment, varyings);
    }
}

/// Which faces are culled (`glCullFace`); front faces are counter-clockwise in
/// window space (`glFrontFace(GL_CCW)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cull {
    /// Draw both sides (OpenGL's default: culling disabled).
    #[default]
    None,
    /// Drop back faces.
    Back,
    /// Drop front faces.
    Front,
}

/// Which vertex of a triangle gives its flat varyings (`glProvokingVertex`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Provoking {
    /// The last vertex: OpenGL's default (and so glman's).
    #[default]
    Last,
    /// The first vertex: Vulkan's, Metal's and wgpu's.
    First,
}

/// The depth test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DepthTest {
    /// `GL_LESS` with depth writes: the nearest fragment wins.
    #[default]
    Less,
    /// No test and no depth writes: later triangles paint over earlier ones.
    Off,
}

/// Fixed-function state of a draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DrawState {
    /// Face culling.
    pub cull: Cull,
    /// The provoking-vertex convention.
    pub provoking: Provoking,
    /// The depth test.
    pub depth: DepthTest,
    /// glman's blending, `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)`
    /// for colour and alpha ([`blend`]); every fragment that passes the
    /// depth test is shaded and blended in order. Off, only the nearest
    /// fragment is shaded and written, which is the same image when every
    /// fragment is opaque (a = 1 blends to the source exactly), so a
    /// renderer turns it on for the draws that may be translucent.
    pub blend: bool,
}

/// What a draw did, for benchmarks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DrawStats {
    /// Triangles submitted.
    pub triangles: u64,
    /// Triangles that reached the rasterizer (after clipping and culling;
    /// clipped pieces count separately).
    pub rasterized: u64,
    /// Fragments that passed the depth test and ran the fragment stage.
    pub fragments: u64,
}

impl std::ops::AddAssign for DrawStats {
    fn add_assign(&mut self, other: DrawStats) {
        self.triangles += other.triangles;
        self.rasterized += other.rasterized;
        self.fragments += other.fragments;
    }
}

/// Draws the triangle list `indices` (three vertex indices each, below
/// `vertex_count`) with `program` into `target`.
///
/// Triangles with an index out of range are skipped; a trailing partial
/// triangle is ignored.
pub fn draw<P: PipelineProgram>(
    target: &mut Target,
    state: &DrawState,
    program: &P,
    vertex_count: u32,
    indices: &[u32],
) -> DrawStats {
    draw_in_pieces(target, state, program, vertex_count, indices, raster::MAX_TRIANGLES)
}

/// [`draw`], setting up and rasterizing at most `piece_triangles` triangles
/// at a time (the vertex stage runs once).
fn draw_in_pieces<P: PipelineProgram>(
    target: &mut Target,
    state: &DrawState,
    program: &P,
    vertex_count: u32,
    indices: &[u32],
    piece_triangles: usize,
) -> DrawStats {
    let mut vertices: Vec<clip::ClipVertex<P::Varyings>> = scratch::take();
    vertex_stage(program, vertex_count, &mut vertices);
    let mut window: Vec<raster::WindowVertex> = scratch::take();
    raster::window_vertices(target.width(), target.height(), &vertices, &mut window);
    let mut chunks: Vec<raster::SetupChunk<P::Varyings>> = scratch::take();
    let mut winners: Vec<Vec<u32>> = scratch::take();
    let mut stats = DrawStats { triangles: (indices.len() / 3) as u64, ..DrawStats::default() };
    // In order, each piece over the one before: the image a single pass
    // over all of them would draw (depth-tested or painted over in order).
    let (width, height) = (target.width(), target.height());
    let draw = raster::SetupDraw { width, height, state, vertices: &vertices, window: &window };
    for (piece, indices) in indices.chunks(3 * piece_triangles).enumerate() {
        let first = (piece * piece_triangles) as u32;
        raster::setup(&draw, indices, first, &mut chunks);
        stats.rasterized += chunks.iter().map(|c| c.triangles.len() as u64).sum::<u64>();
        stats.fragments += raster::rasterize(target, state, program, &chunks, &mut winners);
    }
    scratch::give(vertices);
    scratch::give(window);
    scratch::give(chunks);
    scratch::give(winners);
    stats
}

/// Runs the vertex stage of `program` for vertices `0..count` into
/// `vertices`, [`LANES`] at a time ([`PipelineProgram::vertex_batch`]), in parallel.
fn vertex_stage<P: PipelineProgram>(program: &P, count: u32, vertices: &mut Vec<clip::ClipVertex<P::Varyings>>) {
    vertices.truncate(count as usize);
    if vertices.len() < count as usize {
        // Grown with any vertex (each is overwritten); a reused buffer of
        // the right length needs none.
        let (position, varyings) = program.vertex(0);
        vertices.resize(count as usize, clip::ClipVertex { position, varyings });
    }
    vertices
        .par_chunks_mut(LANES)
        .enumerate()
        .for_each(|(chunk, out)| program.vertex_batch((chunk * LANES) as u32, out));
}

#[cfg(test)]
mod tests {
    use glam::{Vec3, Vec4};

    use super::*;

    /// Random triangles overlapping in depth, coloured by their smooth
    /// varying and their primitive number; `DISCARD` draws them forward.
    struct Overlapping<const DISCARD: bool> {
        positions: Vec<Vec4>,
        colours: Vec<Smooth<Vec3>>,
    }

    impl<const DISCARD: bool> Overlapping<DISCARD> {
        fn new(count: usize) -> Self {
            let mut seed = 2024u32;
            let mut next = || {
                seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
                (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.4 - 1.2
            };
            let positions = (0..count).map(|_| Vec4::new(next(), next(), next() * 0.8, 1.0)).collect();
            let colours = (0..count).map(|_| Smooth(Vec3::new(next(), next(), next()).abs())).collect();
            Overlapping { positions, colours }
        }
    }

    impl<const DISCARD: bool> PipelineProgram for Overlapping<DISCARD> {
        type Varyings = Smooth<Vec3>;
        const MAY_DISCARD: bool = DISCARD;
        fn vertex(&self, index: u32) -> (Vec4, Smooth<Vec3>) {
            (self.positions[index as usize], self.colours[index as usize])
        }
        fn fragment(&self, fragment: &Fragment, v: &Smooth<Vec3>) -> Option<Vec4> {
            Some(v.0.extend(fragment.primitive as f32 / 255.0))
        }
    }

    /// The image of `program`'s 100 triangles drawn with at most `piece`
    /// triangles set up at a time, and the fragments shaded.
    fn drawn<P: PipelineProgram>(program: &P, piece: usize) -> (Target, u64) {
        let mut target = Target::new(61, 53, Vec4::ZERO);
        let indices: Vec<u32> = (0..300).collect();
        let stats = draw_in_pieces(&mut target, &DrawState::default(), program, 300, &indices, piece);
        assert_eq!((stats.triangles, stats.rasterized > 50), (100, true), "piece {piece}");
        (target, stats.fragments)
    }

    #[test]
    fn a_draw_in_pieces_is_the_draw_in_one() {
        let deferred = Overlapping::<false>::new(300);
        let (whole, shaded) = drawn(&deferred, raster::MAX_TRIANGLES);
        for piece in [1, 7, 64] {
            let (image, shaded_in_pieces) = drawn(&deferred, piece);
            assert_eq!(image, whole, "deferred, pieces of {piece}");
            // Pixels overdrawn by a later piece are shaded in both.
            assert!(shaded_in_pieces >= shaded, "{shaded_in_pieces} < {shaded}");
        }
        let forward = Overlapping::<true>::new(300);
        let (whole, shaded) = drawn(&forward, raster::MAX_TRIANGLES);
        for piece in [1, 7, 64] {
            assert_eq!(drawn(&forward, piece), (whole.clone(), shaded), "forward, pieces of {piece}");
        }
    }
}
