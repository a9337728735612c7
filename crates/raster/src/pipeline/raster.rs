//! Triangle setup and band rasterization (see the module docs of
//! [`pipeline`](super) for the rules).

use glam::{Vec2, Vec4};
use rayon::prelude::*;

use super::clip::{ClipVertex, clip_triangle, outcode};
use super::{Cull, DepthTest, DrawState, LANES, PipelineProgram, Provoking, Varyings, Weights};
use crate::Target;
use shadelab_render::to_rgba8;

/// Rows per band: the unit of parallel work.
pub const BAND_ROWS: usize = 16;

/// Sub-pixel precision of snapped vertices: 1/256 pixel.
const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// What the fragment stage knows about its fragment (GLSL's `gl_FragCoord`,
/// `gl_FrontFacing`, `gl_PrimitiveID`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fragment {
    /// Window position of the pixel centre, OpenGL's convention: (0.5, 0.5)
    /// is the centre of the bottom-left pixel.
    pub position: Vec2,
    /// Window depth in [0, 1].
    pub depth: f32,
    /// Whether the triangle is front-facing (counter-clockwise in window space).
    pub front_facing: bool,
    /// Index of the triangle in the draw's index list.
    pub primitive: u32,
}

/// A triangle ready to rasterize: its edge functions on the snapped window
/// coordinates (y down, in 1/256 pixel, positive area), and its vertices'
/// depth, 1/w and varyings.
pub(super) struct Triangle<V> {
    /// The edge functions ([`Edge`]), edge `k` opposite vertex `k`.
    edges: [Edge; 3],
    /// Whether every edge value [`depth_pass_lanes`] steps through fits in
    /// an `i32` ([`fits_lanes`]); the depth pass then tests [`GROUP`] pixels
    /// at a time.
    narrow: bool,
    /// Window depth of each vertex.
    z: [f32; 3],
    /// 1/w of each vertex, for perspective correction.
    inv_w: [f32; 3],
    /// 1 / (twice the area in snapped units), for barycentrics.
    inv_area: f32,
    varyings: [V; 3],
    /// Pixel bounds, inclusive, y down.
    min: (i32, i32),
    max: (i32, i32),
    front_facing: bool,
    primitive: u32,
}

/// One edge function of a triangle, `E(p) = (b.x − a.x)(p.y − a.y) −
/// (b.y − a.y)(p.x − a.x)` for the edge from `a` to `b` (positive inside),
/// at pixel centres: its value at the centre of the triangle's first pixel
/// (`min`), its steps one pixel right and one row down, and its top-left
/// bias: 0 on a top edge (horizontal, interior below) or a left edge
/// (interior to the right), whose pixels exactly on the edge are drawn; −1
/// on the others. Integer, so stepping is exact.
#[derive(Debug, Clone, Copy)]
struct Edge {
    origin: i64,
    step_x: i64,
    step_y: i64,
    bias: i64,
}

impl Edge {
    /// The edge from `a` to `b` (snapped coordinates), stepped from the
    /// centre of pixel `first`.
    fn new(a: (i64, i64), b: (i64, i64), first: (i32, i32)) -> Edge {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (px, py) = (i64::from(first.0) * ONE + HALF, i64::from(first.1) * ONE + HALF);
        let top_left = (dy == 0 && dx > 0) || dy < 0;
        Edge {
            origin: dx * (py - a.1) - dy * (px - a.0),
            step_x: -dy * ONE,
            step_y: dx * ONE,
            bias: if top_left { 0 } else { -1 },
        }
    }

    /// The value at the centre of pixel `(x, y)`, `(dx, dy)` pixels from
    /// the first.
    #[inline(always)]
    fn at(&self, dx: i32, dy: i32) -> i64 {
        self.origin + i64::from(dx) * self.step_x + i64::from(dy) * self.step_y
    }
}

/// Triangles set up per parallel task.
const SETUP_CHUNK: usize = 2048;

/// One parallel task's triangles, set up, and binned to bands: for each
/// band, the names ([`CHUNK_BITS`]) of those that reach it, in order.
pub(super) struct SetupChunk<V> {
    pub triangles: Vec<Triangle<V>>,
    bins: Vec<Vec<u32>>,
}

/// How a triangle is named in [`SetupChunk::bins`] and in the winners of
/// [`draw_deferred`]: its chunk's index above these bits, its index in the
/// chunk below (a chunk of [`SETUP_CHUNK`] triangles clips into at most 7
/// pieces each, fewer than 2^16).
const CHUNK_BITS: u32 = 16;

/// The bits of a triangle's name ([`CHUNK_BITS`]) that hold its index in
/// its chunk.
const INDEX_MASK: u32 = (1 << CHUNK_BITS) - 1;

/// No triangle: a pixel that none has won.
const NONE: u32 = u32::MAX;

/// The most triangles [`setup`] takes at once: as many chunks as the
/// names of [`CHUNK_BITS`] can tell apart. A draw with more is drawn in
/// pieces of this many, one after another.
pub(super) const MAX_TRIANGLES: usize = SETUP_CHUNK * ((1 << (32 - CHUNK_BITS)) - 1);

/// What triangle setup reads of a draw: the target's size, the pipeline
/// state, the vertex stage's outputs and their window positions.
pub(super) struct SetupDraw<'a, V> {
    pub width: u32,
    pub height: u32,
    pub state: &'a DrawState,
    pub vertices: &'a [ClipVertex<V>],
    pub window: &'a [WindowVertex],
}

/// Clips, divides, snaps, culls and bins the triangles of a draw (at most
/// [`MAX_TRIANGLES`], the first of them the draw's triangle `first`) into
/// `chunks` (whose buffers are reused), in parallel chunks whose results are
/// kept in submission order.
pub(super) fn setup<V: Varyings>(
    draw: &SetupDraw<'_, V>,
    indices: &[u32],
    first: u32,
    chunks: &mut Vec<SetupChunk<V>>,
) {
    debug_assert!(indices.len() <= 3 * MAX_TRIANGLES, "a piece of at most MAX_TRIANGLES");
    let count = indices.len().div_ceil(3 * SETUP_CHUNK);
    chunks.truncate(count);
    chunks.resize_with(count, || SetupChunk { triangles: Vec::new(), bins: Vec::new() });
    // The chunks stay apart (joining them was a serial copy of every
    // triangle); a band reads them in order.
    let bands = (draw.height as usize).div_ceil(BAND_ROWS);
    chunks.par_iter_mut().zip(indices.par_chunks(3 * SETUP_CHUNK)).enumerate().for_each(|(index, (chunk, indices))| {
        chunk.triangles.clear();
        let first = first + (index * SETUP_CHUNK) as u32;
        setup_chunk(draw, indices, first, &mut chunk.triangles);
        // Binned here, while the triangles are in the cache.
        chunk.bins.resize_with(bands, Vec::new);
        chunk.bins.iter_mut().for_each(Vec::clear);
        for (i, t) in chunk.triangles.iter().enumerate() {
            let name = (index as u32) << CHUNK_BITS | i as u32;
            for band in t.min.1 as usize / BAND_ROWS..=t.max.1 as usize / BAND_ROWS {
                chunk.bins[band].push(name);
            }
        }
    });
}

/// A vertex of the draw in the window, computed once for every triangle
/// that shares it: its outcode and, inside every clip plane, its snapped
/// position (y down, 1/256 pixel), window depth and 1/w.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct WindowVertex {
    code: u8,
    x: i64,
    y: i64,
    z: f32,
    inv_w: f32,
}

/// The window vertices of `vertices`, into `out` (reused), in parallel.
pub(super) fn window_vertices<V: Varyings>(
    width: u32,
    height: u32,
    vertices: &[ClipVertex<V>],
    out: &mut Vec<WindowVertex>,
) {
    vertices.par_iter().map(|v| window_vertex(width, height, v.position)).collect_into_vec(out);
}

/// Divides `p` by w and maps it to the window as glViewport does, then
/// flips y so that row 0 is the top of the image, and snaps.
#[inline(always)]
fn window_vertex(width: u32, height: u32, p: Vec4) -> WindowVertex {
    let (w, h) = (width as f32, height as f32);
    let r = 1.0 / p.w;
    let xw = (p.x * r + 1.0) * 0.5 * w;
    let yw = (p.y * r + 1.0) * 0.5 * h;
    WindowVertex {
        code: outcode(p),
        x: round(xw * ONE as f32),
        y: round((h - yw) * ONE as f32),
        z: (p.z * r + 1.0) * 0.5,
        inv_w: r,
    }
}

/// Sets up the triangles of `indices` (the first is the draw's triangle
/// `first_primitive`) into `triangles`: culled outside the clip volume,
/// clipped where they cross it, oriented and bounded in the window.
fn setup_chunk<V: Varyings>(
    draw: &SetupDraw<'_, V>,
    indices: &[u32],
    first_primitive: u32,
    triangles: &mut Vec<Triangle<V>>,
) {
    let SetupDraw { width, height, state, vertices, window } = *draw;
    let mut scratch = (Vec::new(), Vec::new());
    for (primitive, corners) in indices.chunks_exact(3).enumerate() {
        let primitive = first_primitive + primitive as u32;
        let [i, j, k] = [corners[0] as usize, corners[1] as usize, corners[2] as usize];
        if i.max(j).max(k) >= vertices.len() {
            continue;
        }
        let corners = [window[i], window[j], window[k]];
        let codes = corners.map(|c| c.code);
        if codes[0] & codes[1] & codes[2] != 0 {
            continue;
        }
        let mut varyings = [vertices[i].varyings, vertices[j].varyings, vertices[k].varyings];
        let provoking = match state.provoking {
            Provoking::Last => varyings[2],
            Provoking::First => varyings[0],
        };
        varyings.iter_mut().for_each(|v| v.provoke(&provoking));
        let planes = codes[0] | codes[1] | codes[2];
        let mut emit = |corners: [WindowVertex; 3], varyings: [V; 3]| {
            if let Some(t) = window_triangle(width, height, state.cull, corners, varyings, primitive) {
                triangles.push(t);
            }
        };
        if planes == 0 {
            emit(corners, varyings);
        } else {
            let clip = [(i, varyings[0]), (j, varyings[1]), (k, varyings[2])]
                .map(|(n, varyings)| ClipVertex { position: vertices[n].position, varyings });
            clip_triangle(clip, planes, &mut scratch, |piece| {
                emit(piece.map(|v| window_vertex(width, height, v.position)), piece.map(|v| v.varyings));
            });
        }
    }
}

/// Orients one triangle (inside the clip volume) in the window and sets up
/// its edges and bounds; `None` when it has no area, is culled or covers no
/// pixel.
#[inline(always)]
fn window_triangle<V: Varyings>(
    width: u32,
    height: u32,
    cull: Cull,
    corners: [WindowVertex; 3],
    mut varyings: [V; 3],
    primitive: u32,
) -> Option<Triangle<V>> {
    let mut x = corners.map(|c| c.x);
    let mut y = corners.map(|c| c.y);
    let mut z = corners.map(|c| c.z);
    let mut inv_w = corners.map(|c| c.inv_w);
    // Signed area in y-down coordinates: negative means counter-clockwise in
    // OpenGL's y-up window space, a front face.
    let area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if area == 0 {
        return None;
    }
    let front_facing = area < 0;
    match cull {
        Cull::Back if !front_facing => return None,
        Cull::Front if front_facing => return None,
        _ => {}
    }
    if area < 0 {
        x.swap(1, 2);
        y.swap(1, 2);
        z.swap(1, 2);
        inv_w.swap(1, 2);
        varyings.swap(1, 2);
    }
    // Pixel (px, py) is sampled at (px + ½, py + ½).
    let first = |v: i64| (v - HALF + ONE - 1).div_euclid(ONE) as i32;
    let last = |v: i64| (v - HALF).div_euclid(ONE) as i32;
    let min = (first(*x.iter().min()?).max(0), first(*y.iter().min()?).max(0));
    let max = (last(*x.iter().max()?).min(width as i32 - 1), last(*y.iter().max()?).min(height as i32 - 1));
    if min.0 > max.0 || min.1 > max.1 {
        return None;
    }
    let inv_area = 1.0 / area.abs() as f32;
    let edge = |k: usize| {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        Edge::new((x[a], y[a]), (x[b], y[b]), min)
    };
    let edges = [edge(0), edge(1), edge(2)];
    let narrow = edges.iter().all(|e| fits_lanes(e, max.0 - min.0, max.1 - min.1));
    Some(Triangle { edges, narrow, z, inv_w, inv_area, varyings, min, max, front_facing, primitive })
}

/// `v.round() as i64` (halves away from zero) without the call to libm's
/// `roundf` that it compiles to on x86-64's baseline: the fraction
/// `v − trunc(v)` of a float is exact.
#[inline(always)]
fn round(v: f32) -> i64 {
    if v.is_nan() || v.abs() >= (1u32 << (f32::MANTISSA_DIGITS - 1)) as f32 {
        return v as i64; // integral already, or NaN (0, as `round` gives)
    }
    let whole = v as i64;
    let fraction = v - whole as f32;
    whole + i64::from(fraction >= 0.5) - i64::from(fraction <= -0.5)
}

/// Whether edge `e` of a triangle whose bounds span `(w, h)` pixels past its
/// first stays within 32 bits wherever [`depth_pass_lanes`] steps it: two
/// groups of [`GROUP`] pixels past the right bound and a row past the
/// bottom, where `|E| ≤ |E(first)| + |step_x|·w' + |step_y|·h'`.
fn fits_lanes(e: &Edge, w: i32, h: i32) -> bool {
    const LIMIT: i64 = 1 << 29;
    let (w, h) = (i64::from(w) + 2 * GROUP as i64, i64::from(h) + 1);
    e.origin.abs() + e.step_x.abs() * w + e.step_y.abs() * h < LIMIT
}

/// Calls `visit(x, y, e)` for every pixel of the band's `rows` that `t`
/// covers, in row order, with the three edge values at the pixel's centre.
#[inline(always)]
fn cover<V>(t: &Triangle<V>, rows: std::ops::Range<i32>, mut visit: impl FnMut(i32, i32, [i64; 3])) {
    let y0 = t.min.1.max(rows.start);
    let y1 = t.max.1.min(rows.end - 1);
    if y0 > y1 {
        return;
    }
    let e = &t.edges;
    let mut row = [e[0].at(0, y0 - t.min.1), e[1].at(0, y0 - t.min.1), e[2].at(0, y0 - t.min.1)];
    for y in y0..=y1 {
        let mut w = row;
        for x in t.min.0..=t.max.0 {
            if ((w[0] + e[0].bias) | (w[1] + e[1].bias) | (w[2] + e[2].bias)) >= 0 {
                visit(x, y, w);
            }
            w[0] += e[0].step_x;
            w[1] += e[1].step_x;
            w[2] += e[2].step_x;
        }
        row[0] += e[0].step_y;
        row[1] += e[1].step_y;
        row[2] += e[2].step_y;
    }
}

/// The three edge values of `t` at the centre of pixel (x, y): exactly the
/// values [`cover`] reaches there by stepping.
#[inline(always)]
fn edges_at<V>(t: &Triangle<V>, x: i32, y: i32) -> [i64; 3] {
    let (dx, dy) = (x - t.min.0, y - t.min.1);
    [t.edges[0].at(dx, dy), t.edges[1].at(dx, dy), t.edges[2].at(dx, dy)]
}

/// Screen-space barycentrics and window depth from edge values.
#[inline(always)]
fn barycentrics<V>(t: &Triangle<V>, w: [i64; 3]) -> ([f32; 3], f32) {
    let b = [w[0] as f32 * t.inv_area, w[1] as f32 * t.inv_area, w[2] as f32 * t.inv_area];
    (b, b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2])
}

/// Perspective-correct barycentrics from screen-space ones:
/// `(b_i / w_i) / Σ_j (b_j / w_j)`.
#[inline(always)]
fn perspective_weights<V>(t: &Triangle<V>, b: [f32; 3]) -> [f32; 3] {
    let p = [b[0] * t.inv_w[0], b[1] * t.inv_w[1], b[2] * t.inv_w[2]];
    let s = 1.0 / (p[0] + p[1] + p[2]);
    [p[0] * s, p[1] * s, p[2] * s]
}

/// How the screen barycentrics of `t` change one pixel right and one pixel
/// up: the steps of its edge functions ([`Edge`]) times `1 / area`.
#[inline(always)]
fn screen_steps<V>(t: &Triangle<V>) -> ([f32; 3], [f32; 3]) {
    let right = t.edges.map(|e| e.step_x as f32 * t.inv_area);
    let up = t.edges.map(|e| (-e.step_y) as f32 * t.inv_area);
    (right, up)
}

/// Runs the fragment stage for pixel (x, y) of `t`.
#[inline(always)]
fn shade<P: PipelineProgram>(
    program: &P,
    t: &Triangle<P::Varyings>,
    x: i32,
    y: i32,
    height: usize,
    b: [f32; 3],
    z: f32,
) -> Option<Vec4> {
    let (fragment, varyings) = fragment_input(t, x, y, height, b, z);
    program.fragment(&fragment, &varyings)
}

/// What the fragment stage takes at pixel (x, y) of `t`, whose screen
/// barycentrics there are `b` and depth `z`: the fragment and its
/// interpolated varyings.
#[inline(always)]
fn fragment_input<V: Varyings>(t: &Triangle<V>, x: i32, y: i32, height: usize, b: [f32; 3], z: f32) -> (Fragment, V) {
    let perspective = perspective_weights(t, b);
    let mut differences = [[0.0; 3]; 2];
    if V::DERIVATIVES {
        // The screen barycentrics are linear: one pixel right adds the edge
        // functions' x steps, one pixel up (a row less) subtracts their y steps.
        let (right, up) = screen_steps(t);
        for (d, step) in differences.iter_mut().zip([right, up]) {
            let at = perspective_weights(t, [b[0] + step[0], b[1] + step[1], b[2] + step[2]]);
            *d = [at[0] - perspective[0], at[1] - perspective[1], at[2] - perspective[2]];
        }
    }
    let weights = Weights { screen: b, perspective, differences };
    let fragment = Fragment {
        position: Vec2::new(x as f32 + 0.5, (height as i32 - 1 - y) as f32 + 0.5),
        depth: z,
        front_facing: t.front_facing,
        primitive: t.primitive,
    };
    let varyings = V::interpolate([&t.varyings[0], &t.varyings[1], &t.varyings[2]], &weights);
    (fragment, varyings)
}

/// Fragments gathered for one [`PipelineProgram::fragment_batch`] call, with the
/// pixels they colour (the first `len` of each array; the rest are copies
/// of the first fragment, so nothing is allocated).
struct Batch<V> {
    len: usize,
    pixels: [usize; LANES],
    fragments: [Fragment; LANES],
    varyings: [V; LANES],
    colours: [Option<Vec4>; LANES],
}

impl<V: Varyings> Batch<V> {
    /// A batch holding pixel `p`'s fragment.
    fn first(p: usize, (fragment, varyings): (Fragment, V)) -> Batch<V> {
        Batch {
            len: 1,
            pixels: [p; LANES],
            fragments: [fragment; LANES],
            varyings: [varyings; LANES],
            colours: [None; LANES],
        }
    }

    /// Adds pixel `p`'s fragment to `batch`; shades the batch into `color`
    /// when full.
    fn push<P: PipelineProgram<Varyings = V>>(
        batch: &mut Option<Batch<V>>,
        program: &P,
        p: usize,
        input: (Fragment, V),
        color: &mut [[u8; 4]],
    ) {
        let Some(b) = batch else {
            *batch = Some(Batch::first(p, input));
            return;
        };
        // `len < LANES` here (a full batch is flushed); the mask lets the
        // compiler see it, with no bounds check per array.
        const _: () = assert!(LANES.is_power_of_two());
        debug_assert!(b.len < LANES, "a full batch is flushed");
        let i = b.len & (LANES - 1);
        (b.pixels[i], b.fragments[i], b.varyings[i]) = (p, input.0, input.1);
        b.len += 1;
        if b.len == LANES {
            b.flush(program, color);
        }
    }

    /// Shades the fragments gathered into their pixels of `color`.
    fn flush<P: PipelineProgram<Varyings = V>>(&mut self, program: &P, color: &mut [[u8; 4]]) {
        let n = self.len;
        program.fragment_batch(&self.fragments[..n], &self.varyings[..n], &mut self.colours[..n]);
        for (&p, colour) in self.pixels[..n].iter().zip(&self.colours) {
            if let Some(c) = colour {
                color[p] = to_rgba8(*c);
            }
        }
        self.len = 0;
    }
}

/// One band of the target: its rows, and its slices of the colour and
/// depth buffers.
struct Band<'a> {
    rows: std::ops::Range<i32>,
    width: usize,
    height: usize,
    color: &'a mut [[u8; 4]],
    depth: &'a mut [f32],
}

impl Band<'_> {
    /// Where pixel (x, y) of the band is in its slices.
    #[inline(always)]
    fn index(&self, x: i32, y: i32) -> usize {
        (y - self.rows.start) as usize * self.width + x as usize
    }
}

/// The triangles binned to one band, in submission order: each setup
/// chunk's, chunk by chunk.
#[derive(Clone, Copy)]
struct Binned<'a, V> {
    chunks: &'a [SetupChunk<V>],
    band: usize,
}

impl<V> Binned<'_, V> {
    /// Calls `f(name, triangle)` for each triangle of the band, in order.
    #[inline(always)]
    fn each(&self, mut f: impl FnMut(u32, &Triangle<V>)) {
        for chunk in self.chunks {
            for &name in &chunk.bins[self.band] {
                f(name, &chunk.triangles[(name & INDEX_MASK) as usize]);
            }
        }
    }

    /// The triangle named `name` ([`CHUNK_BITS`]).
    #[inline(always)]
    fn triangle(&self, name: u32) -> &Triangle<V> {
        &self.chunks[(name >> CHUNK_BITS) as usize].triangles[(name & INDEX_MASK) as usize]
    }
}

/// Whether a fragment at depth `z` passes the depth test against `stored`.
#[inline(always)]
fn passes(test: DepthTest, z: f32, stored: f32) -> bool {
    match test {
        DepthTest::Less => z < stored,
        DepthTest::Off => true,
    }
}

/// Draws a band's triangles forward, in order, and returns the fragments
/// shaded: each fragment shaded as its triangle covers it, for a program
/// that may discard, blends or writes its depth.
fn draw_forward<P: PipelineProgram>(
    binned: Binned<P::Varyings>,
    band: &mut Band,
    state: &DrawState,
    program: &P,
) -> u64 {
    // A shader that writes its depth is tested after it runs, on that
    // depth; any other fragment before it, on its own.
    let late = program.writes_depth();
    let mut fragments = 0;
    binned.each(|_, t| {
        cover(t, band.rows.clone(), |x, y, w| {
            let (b, z) = barycentrics(t, w);
            let i = band.index(x, y);
            if !late && !passes(state.depth, z, band.depth[i]) {
                return;
            }
            fragments += 1;
            let (fragment, varyings) = fragment_input(t, x, y, band.height, b, z);
            if let Some((c, z)) = program.fragment_depth(&fragment, &varyings)
                && (!late || passes(state.depth, z, band.depth[i]))
            {
                band.color[i] = if state.blend { blend(c, band.color[i]) } else { to_rgba8(c) };
                if state.depth == DepthTest::Less {
                    band.depth[i] = z;
                }
            }
        });
    });
    fragments
}

/// Draws a band of a program that never discards, blends nor writes its
/// depth in two passes, and returns the fragments shaded: the first
/// runs only the depth test and keeps, per pixel, the triangle that won it;
/// the second shades each pixel once. Its result is the same as drawing
/// forward (the same winner, the same arithmetic), but overdrawn fragments
/// — half a closed mesh's when back faces are not culled — cost no shading.
fn draw_deferred<P: PipelineProgram>(
    binned: Binned<P::Varyings>,
    band: &mut Band,
    winners: &mut Vec<u32>,
    state: &DrawState,
    program: &P,
) -> u64 {
    winners.clear();
    winners.resize(band.color.len(), NONE);
    binned.each(|name, t| depth_pass(t, name, band, state.depth, winners));
    // Shaded in batches of pixels where the program batches (each pixel's
    // colour is its own, so the order changes nothing).
    let mut batch = None;
    let mut fragments = 0;
    for (y, row) in band.rows.clone().zip(winners.chunks_exact(band.width)) {
        // The winner of the pixel before and its edge values there,
        // stepped (exactly) when its right neighbour has the same winner.
        let mut run: Option<Run<P::Varyings>> = None;
        for (x, &winner) in row.iter().enumerate() {
            let x = x as i32;
            if winner == NONE {
                run = None;
                continue;
            }
            let (t, w) = match run {
                Some((name, t, w)) if name == winner => (t, std::array::from_fn(|k| w[k] + t.edges[k].step_x)),
                _ => {
                    let t = binned.triangle(winner);
                    (t, edges_at(t, x, y))
                }
            };
            run = Some((winner, t, w));
            let (b, z) = barycentrics(t, w);
            let p = band.index(x, y);
            fragments += 1;
            if P::BATCHES {
                Batch::push(&mut batch, program, p, fragment_input(t, x, y, band.height, b, z), band.color);
            } else if let Some(c) = shade(program, t, x, y, band.height, b, z) {
                band.color[p] = to_rgba8(c);
            }
        }
    }
    if let Some(batch) = batch.as_mut().filter(|b| b.len > 0) {
        batch.flush(program, band.color);
    }
    fragments
}

/// Pixels of a row won by one triangle, in [`draw_deferred`]'s shading
/// pass: the triangle's name and the triangle, and its edge values at the
/// pixel last shaded.
type Run<'a, V> = (u32, &'a Triangle<V>, [i64; 3]);

/// The first pass of [`draw_deferred`] for triangle `id`: each pixel of the
/// band that it covers and whose depth test it passes gets its depth (when
/// the test writes depth) and `id` in `winners`.
#[inline(always)]
fn depth_pass<V>(t: &Triangle<V>, id: u32, band: &mut Band, test: DepthTest, winners: &mut [u32]) {
    if t.narrow && test == DepthTest::Less {
        return depth_pass_lanes(t, id, band, winners);
    }
    cover(t, band.rows.clone(), |x, y, w| {
        let (_, z) = barycentrics(t, w);
        let p = band.index(x, y);
        if passes(test, z, band.depth[p]) {
            winners[p] = id;
            if test == DepthTest::Less {
                band.depth[p] = z;
            }
        }
    });
}

/// Pixels of a row that [`depth_pass_lanes`] tests at once.
const GROUP: usize = 4;

/// [`depth_pass`] of a [`narrow`](Triangle::narrow) triangle under
/// `GL_LESS`, [`GROUP`] pixels of a row at a time in 32-bit lanes: the
/// same coverage as [`cover`] and the same depth as [`barycentrics`], lane
/// by lane, with the test and the writes as bit selects so that they
/// vectorize. A group may run past the triangle's bounds (uncovered there);
/// one that runs past the band's width is tested pixel by pixel.
fn depth_pass_lanes<V>(t: &Triangle<V>, id: u32, band: &mut Band, winners: &mut [u32]) {
    let y0 = t.min.1.max(band.rows.start);
    let y1 = t.max.1.min(band.rows.end - 1);
    if y0 > y1 {
        return;
    }
    let [e0, e1, e2] = &t.edges;
    // Every value stepped here fits in 32 bits (`fits_lanes`); the bias
    // is folded in, so a pixel is covered where all three are ≥ 0.
    let lanes = |e: &Edge| -> [i32; GROUP] {
        let (first, step) = ((e.at(0, y0 - t.min.1) + e.bias) as i32, e.step_x as i32);
        std::array::from_fn(|l| first + l as i32 * step)
    };
    let (mut r0, mut r1, mut r2) = (lanes(e0), lanes(e1), lanes(e2));
    let step_x = [e0, e1, e2].map(|e| (e.step_x * GROUP as i64) as i32);
    let step_y = [e0, e1, e2].map(|e| e.step_y as i32);
    let bias = [e0, e1, e2].map(|e| e.bias as i32);
    let (inv_area, z) = (t.inv_area, t.z);
    for y in y0..=y1 {
        let (mut w0, mut w1, mut w2) = (r0, r1, r2);
        let mut x = t.min.0;
        while x <= t.max.0 {
            let inside: [i32; GROUP] = std::array::from_fn(|l| w0[l] | w1[l] | w2[l]);
            if inside.iter().any(|&v| v >= 0) {
                // The depth from the unbiased edge values, as `barycentrics`.
                let depth: [f32; GROUP] = std::array::from_fn(|l| {
                    let b0 = (w0[l] - bias[0]) as f32 * inv_area;
                    let b1 = (w1[l] - bias[1]) as f32 * inv_area;
                    let b2 = (w2[l] - bias[2]) as f32 * inv_area;
                    b0 * z[0] + b1 * z[1] + b2 * z[2]
                });
                let p = band.index(x, y);
                if x as usize + GROUP <= band.width {
                    let stored: &mut [f32; GROUP] = (&mut band.depth[p..p + GROUP]).try_into().expect("a group");
                    let won: &mut [u32; GROUP] = (&mut winners[p..p + GROUP]).try_into().expect("a group");
                    depth_test_lanes(inside, depth, id, stored, won);
                } else {
                    for l in 0..band.width - x as usize {
                        if inside[l] >= 0 && depth[l] < band.depth[p + l] {
                            band.depth[p + l] = depth[l];
                            winners[p + l] = id;
                        }
                    }
                }
            }
            for l in 0..GROUP {
                w0[l] += step_x[0];
                w1[l] += step_x[1];
                w2[l] += step_x[2];
            }
            x += GROUP as i32;
        }
        for l in 0..GROUP {
            r0[l] += step_y[0];
            r1[l] += step_y[1];
            r2[l] += step_y[2];
        }
    }
}

/// `GL_LESS` for a group of pixels: where `inside` is ≥ 0 and `depth` is
/// less than the stored depth, `depth` and `id` replace the stored depth
/// and winner.
#[inline(always)]
fn depth_test_lanes(
    inside: [i32; GROUP],
    depth: [f32; GROUP],
    id: u32,
    stored: &mut [f32; GROUP],
    won: &mut [u32; GROUP],
) {
    for l in 0..GROUP {
        let pass = (-i32::from(inside[l] >= 0) & -i32::from(depth[l] < stored[l])) as u32;
        won[l] = (id & pass) | (won[l] & !pass);
        stored[l] = f32::from_bits((depth[l].to_bits() & pass) | (stored[l].to_bits() & !pass));
    }
}

/// Draws every band of `target` in parallel, each band's triangles in
/// order (each chunk's, chunk by chunk): deferred ([`draw_deferred`], with
/// `winners` as each band's reused buffer) when the program allows it,
/// else forward ([`draw_forward`]); returns the number of fragments shaded.
pub(super) fn rasterize<P: PipelineProgram>(
    target: &mut Target,
    state: &DrawState,
    program: &P,
    chunks: &[SetupChunk<P::Varyings>],
    winners: &mut Vec<Vec<u32>>,
) -> u64 {
    let width = target.width() as usize;
    let height = target.height() as usize;
    winners.resize_with(height.div_ceil(BAND_ROWS), Vec::new);
    let deferred = !(P::MAY_DISCARD || state.blend || program.writes_depth());
    let (color, depth) = target.buffers_mut();
    color
        .par_chunks_mut(width * BAND_ROWS)
        .zip(depth.par_chunks_mut(width * BAND_ROWS))
        .zip(winners.par_iter_mut())
        .enumerate()
        .map(|(index, ((color, depth), winners))| {
            let rows = (index * BAND_ROWS) as i32..((index + 1) * BAND_ROWS).min(height) as i32;
            let mut band = Band { rows, width, height, color, depth };
            let binned = Binned { chunks, band: index };
            if deferred {
                draw_deferred(binned, &mut band, winners, state, program)
            } else {
                draw_forward(binned, &mut band, state, program)
            }
        })
        .sum()
}

/// `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)` of fragment colour
/// `src` (clamped to [0, 1], as OpenGL clamps it for a fixed-point buffer)
/// over the stored `dst`, in every channel alpha included (OpenGL 2.1
/// §4.1.8: `a·src + (1 − a)·dst`), rounded to the nearest 8-bit value.
pub fn blend(src: Vec4, dst: [u8; 4]) -> [u8; 4] {
    let src = src.clamp(Vec4::ZERO, Vec4::ONE);
    let dst = Vec4::from_array(dst.map(f32::from)) / 255.0;
    to_rgba8(src * src.w + dst * (1.0 - src.w))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_is_f32_round() {
        let special =
            [0.5, -0.5, 1.5, -2.5, 0.49999997, -0.49999997, 8388607.5, 8388608.0, 3e9, -3e9, f32::NAN, 0.0, -0.0];
        let steps = (-40_000..40_000).flat_map(|i| [i as f32 * 0.25, i as f32 * 0.0625 + 0.03125]);
        for v in special.into_iter().chain(steps) {
            assert_eq!(round(v), v.round() as i64, "{v}");
        }
    }
}
