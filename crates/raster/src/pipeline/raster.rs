//! Triangle setup and band rasterization (see the module docs of
//! [`pipeline`](super) for the rules).

use glam::{Vec2, Vec4};
use rayon::prelude::*;

use super::clip::{ClipVertex, clip_triangle, outcode};
use super::{Cull, DepthTest, DrawState, LANES, Program, Provoking, Varyings, Weights};
use crate::Target;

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

/// A triangle ready to rasterize: snapped window coordinates (y down, in
/// 1/256 pixel), positive area, and its vertices' depth, 1/w and varyings.
pub(super) struct Triangle<V> {
    x: [i64; 3],
    y: [i64; 3],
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

/// Triangles set up per parallel task.
const SETUP_CHUNK: usize = 2048;

/// One parallel task's triangles, set up, and binned to bands: for each
/// band, the indices (into `triangles`) of those that reach it, in order.
pub(super) struct SetupChunk<V> {
    pub triangles: Vec<Triangle<V>>,
    bins: Vec<Vec<u32>>,
}

/// Clips, divides, snaps, culls and bins the triangles of a draw, in
/// parallel chunks whose results are kept in submission order.
pub(super) fn setup<V: Varyings>(
    width: u32,
    height: u32,
    state: &DrawState,
    vertices: &[ClipVertex<V>],
    indices: &[u32],
) -> Vec<SetupChunk<V>> {
    // The chunks stay apart (joining them was a serial copy of every
    // triangle); `rasterize` reads them through a list of references.
    indices
        .par_chunks(3 * SETUP_CHUNK)
        .enumerate()
        .map(|(chunk, indices)| {
            let triangles = setup_chunk(width, height, state, vertices, indices, (chunk * SETUP_CHUNK) as u32);
            // Binned here, while the triangles are in the cache.
            let mut bins: Vec<Vec<u32>> = vec![Vec::new(); (height as usize).div_ceil(BAND_ROWS)];
            for (i, t) in triangles.iter().enumerate() {
                for band in t.min.1 as usize / BAND_ROWS..=t.max.1 as usize / BAND_ROWS {
                    bins[band].push(i as u32);
                }
            }
            SetupChunk { triangles, bins }
        })
        .collect()
}

fn setup_chunk<V: Varyings>(
    width: u32,
    height: u32,
    state: &DrawState,
    vertices: &[ClipVertex<V>],
    indices: &[u32],
    first_primitive: u32,
) -> Vec<Triangle<V>> {
    let mut triangles = Vec::with_capacity(indices.len() / 3);
    let mut scratch = (Vec::new(), Vec::new());
    for (primitive, corners) in indices.chunks_exact(3).enumerate() {
        let primitive = first_primitive + primitive as u32;
        let fetch = |i: u32| vertices.get(i as usize).copied();
        let (Some(mut a), Some(mut b), Some(mut c)) = (fetch(corners[0]), fetch(corners[1]), fetch(corners[2])) else {
            continue;
        };
        let provoking = match state.provoking {
            Provoking::Last => c.varyings,
            Provoking::First => a.varyings,
        };
        a.varyings.provoke(&provoking);
        b.varyings.provoke(&provoking);
        c.varyings.provoke(&provoking);
        let codes = [outcode(a.position), outcode(b.position), outcode(c.position)];
        if codes[0] & codes[1] & codes[2] != 0 {
            continue;
        }
        let planes = codes[0] | codes[1] | codes[2];
        let mut emit = |t: [ClipVertex<V>; 3]| {
            if let Some(t) = window_triangle(width, height, state.cull, t, primitive) {
                triangles.push(t);
            }
        };
        if planes == 0 {
            emit([a, b, c]);
        } else {
            clip_triangle([a, b, c], planes, &mut scratch, emit);
        }
    }
    triangles
}

/// Divides by w, maps to the window, snaps and orients one clipped triangle.
fn window_triangle<V: Varyings>(
    width: u32,
    height: u32,
    cull: Cull,
    t: [ClipVertex<V>; 3],
    primitive: u32,
) -> Option<Triangle<V>> {
    let (w, h) = (width as f32, height as f32);
    let mut x = [0i64; 3];
    let mut y = [0i64; 3];
    let mut z = [0f32; 3];
    let mut inv_w = [0f32; 3];
    for i in 0..3 {
        let p = t[i].position;
        let r = 1.0 / p.w;
        // Window coordinates as glViewport maps them, then y flipped so that
        // row 0 is the top of the image.
        let xw = (p.x * r + 1.0) * 0.5 * w;
        let yw = (p.y * r + 1.0) * 0.5 * h;
        x[i] = (xw * ONE as f32).round() as i64;
        y[i] = ((h - yw) * ONE as f32).round() as i64;
        z[i] = (p.z * r + 1.0) * 0.5;
        inv_w[i] = r;
    }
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
    let mut varyings = [t[0].varyings, t[1].varyings, t[2].varyings];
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
    Some(Triangle { x, y, z, inv_w, inv_area, varyings, min, max, front_facing, primitive })
}

/// The edge function of edge `k` (opposite vertex `k`) at `(px, py)`:
/// `E(p) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x)`, positive inside,
/// with its steps per pixel right and per row down, and its top-left bias: 0
/// on a top edge (horizontal, interior below) or a left edge (interior to the
/// right), whose pixels exactly on the edge are drawn; −1 on the others.
#[inline(always)]
fn edge<V>(t: &Triangle<V>, k: usize, px: i64, py: i64) -> (i64, i64, i64, i64) {
    let (a, b) = ((k + 1) % 3, (k + 2) % 3);
    let (dx, dy) = (t.x[b] - t.x[a], t.y[b] - t.y[a]);
    let top_left = (dy == 0 && dx > 0) || dy < 0;
    (dx * (py - t.y[a]) - dy * (px - t.x[a]), -dy * ONE, dx * ONE, if top_left { 0 } else { -1 })
}

/// Calls `visit(x, y, e)` for every pixel of the band's `rows` that `t`
/// covers, in row order, with the three edge values at the pixel's centre.
#[inline(always)]
fn cover<V>(t: &Triangle<V>, rows: &std::ops::Range<i32>, mut visit: impl FnMut(i32, i32, [i64; 3])) {
    let y0 = t.min.1.max(rows.start);
    let y1 = t.max.1.min(rows.end - 1);
    if y0 > y1 {
        return;
    }
    let (px, py) = (i64::from(t.min.0) * ONE + HALF, i64::from(y0) * ONE + HALF);
    let e = [edge(t, 0, px, py), edge(t, 1, px, py), edge(t, 2, px, py)];
    let mut row = [e[0].0, e[1].0, e[2].0];
    for y in y0..=y1 {
        let mut w = row;
        for x in t.min.0..=t.max.0 {
            if ((w[0] + e[0].3) | (w[1] + e[1].3) | (w[2] + e[2].3)) >= 0 {
                visit(x, y, w);
            }
            w[0] += e[0].1;
            w[1] += e[1].1;
            w[2] += e[2].1;
        }
        row[0] += e[0].2;
        row[1] += e[1].2;
        row[2] += e[2].2;
    }
}

/// The three edge values of `t` at the centre of pixel (x, y): exactly the
/// values [`cover`] reaches there by stepping.
#[inline(always)]
fn edges_at<V>(t: &Triangle<V>, x: i32, y: i32) -> [i64; 3] {
    let (px, py) = (i64::from(x) * ONE + HALF, i64::from(y) * ONE + HALF);
    [edge(t, 0, px, py).0, edge(t, 1, px, py).0, edge(t, 2, px, py).0]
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
/// up: the steps of its edge functions ([`edge`]) times `1 / area`.
#[inline(always)]
fn screen_steps<V>(t: &Triangle<V>) -> ([f32; 3], [f32; 3]) {
    let step = |k: usize| {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let (dx, dy) = (t.x[b] - t.x[a], t.y[b] - t.y[a]);
        ((-dy * ONE) as f32 * t.inv_area, (-dx * ONE) as f32 * t.inv_area)
    };
    let s = [step(0), step(1), step(2)];
    ([s[0].0, s[1].0, s[2].0], [s[0].1, s[1].1, s[2].1])
}

/// Runs the fragment stage for pixel (x, y) of `t`.
#[inline(always)]
fn shade<P: Program>(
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

/// Fragments gathered for one [`Program::fragment_batch`] call, with the
/// pixels they colour.
struct Batch<V> {
    pixels: Vec<usize>,
    fragments: Vec<Fragment>,
    varyings: Vec<V>,
    colours: Vec<Option<Vec4>>,
}

impl<V: Varyings> Batch<V> {
    fn new() -> Batch<V> {
        Batch {
            pixels: Vec::with_capacity(LANES),
            fragments: Vec::with_capacity(LANES),
            varyings: Vec::with_capacity(LANES),
            colours: vec![None; LANES],
        }
    }

    /// Adds pixel `p`'s fragment; shades the batch into `color` when full.
    fn push<P: Program<Varyings = V>>(&mut self, program: &P, p: usize, input: (Fragment, V), color: &mut [[u8; 4]]) {
        self.pixels.push(p);
        self.fragments.push(input.0);
        self.varyings.push(input.1);
        if self.pixels.len() == LANES {
            self.flush(program, color);
        }
    }

    /// Shades the fragments gathered into their pixels of `color`.
    fn flush<P: Program<Varyings = V>>(&mut self, program: &P, color: &mut [[u8; 4]]) {
        let n = self.pixels.len();
        if n == 0 {
            return;
        }
        program.fragment_batch(&self.fragments, &self.varyings, &mut self.colours[..n]);
        for (&p, colour) in self.pixels.iter().zip(&self.colours) {
            if let Some(c) = colour {
                color[p] = to_rgba8(*c);
            }
        }
        self.pixels.clear();
        self.fragments.clear();
        self.varyings.clear();
    }
}

/// Draws a band's triangles in order and returns the fragments shaded.
///
/// A program that never discards is drawn deferred: the first pass runs
/// only the depth test and keeps, per pixel, the triangle that won it; the
/// second shades each pixel once. Its result is the same as drawing forward
/// (the same winner, the same arithmetic), but overdrawn fragments — half a
/// closed mesh's when back faces are not culled — cost no shading.
#[allow(clippy::too_many_arguments)]
fn draw_band<P: Program>(
    triangles: &[&Triangle<P::Varyings>],
    bin: impl Iterator<Item = u32> + Clone,
    rows: std::ops::Range<i32>,
    width: usize,
    height: usize,
    state: &DrawState,
    program: &P,
    color: &mut [[u8; 4]],
    depth: &mut [f32],
) -> u64 {
    let top = rows.start as usize;
    let index = |x: i32, y: i32| (y as usize - top) * width + x as usize;
    let test = |z: f32, d: f32| match state.depth {
        DepthTest::Less => z < d,
        DepthTest::Off => true,
    };
    let mut fragments = 0;
    if P::MAY_DISCARD || state.blend || program.writes_depth() {
        // A shader that writes its depth is tested after it runs, on that
        // depth; any other fragment before it, on its own.
        let late = program.writes_depth();
        for i in bin {
            let t = &triangles[i as usize];
            cover(t, &rows, |x, y, w| {
                let (b, z) = barycentrics(t, w);
                let i = index(x, y);
                if !late && !test(z, depth[i]) {
                    return;
                }
                fragments += 1;
                let (fragment, varyings) = fragment_input(t, x, y, height, b, z);
                if let Some((c, z)) = program.fragment_depth(&fragment, &varyings)
                    && (!late || test(z, depth[i]))
                {
                    color[i] = if state.blend { blend(c, color[i]) } else { to_rgba8(c) };
                    if state.depth == DepthTest::Less {
                        depth[i] = z;
                    }
                }
            });
        }
        return fragments;
    }
    let mut winners = vec![u32::MAX; color.len()];
    for i in bin {
        let t = &triangles[i as usize];
        cover(t, &rows, |x, y, w| {
            let (_, z) = barycentrics(t, w);
            let p = index(x, y);
            if test(z, depth[p]) {
                winners[p] = i;
                if state.depth == DepthTest::Less {
                    depth[p] = z;
                }
            }
        });
    }
    // Shaded in batches of pixels where the program batches (each pixel's
    // colour is its own, so the order changes nothing).
    let mut batch = P::BATCHES.then(Batch::new);
    for (p, &winner) in winners.iter().enumerate() {
        if winner == u32::MAX {
            continue;
        }
        let t = &triangles[winner as usize];
        let (x, y) = ((p % width) as i32, (top + p / width) as i32);
        let (b, z) = barycentrics(t, edges_at(t, x, y));
        fragments += 1;
        if let Some(batch) = batch.as_mut() {
            batch.push(program, p, fragment_input(t, x, y, height, b, z), color);
        } else if let Some(c) = shade(program, t, x, y, height, b, z) {
            color[p] = to_rgba8(c);
        }
    }
    if let Some(batch) = batch.as_mut() {
        batch.flush(program, color);
    }
    fragments
}

/// Draws every band of `target` in parallel, each band's triangles in
/// order (each chunk's, chunk by chunk); returns the number of fragments
/// shaded.
pub(super) fn rasterize<P: Program>(
    target: &mut Target,
    state: &DrawState,
    program: &P,
    chunks: &[SetupChunk<P::Varyings>],
) -> u64 {
    let width = target.width() as usize;
    let height = target.height() as usize;
    let triangles: Vec<&Triangle<P::Varyings>> = chunks.iter().flat_map(|c| &c.triangles).collect();
    // Where each chunk's triangles start in `triangles`.
    let starts: Vec<u32> = chunks
        .iter()
        .scan(0u32, |start, c| {
            let here = *start;
            *start += c.triangles.len() as u32;
            Some(here)
        })
        .collect();
    let (color, depth) = target.buffers_mut();
    color
        .par_chunks_mut(width * BAND_ROWS)
        .zip(depth.par_chunks_mut(width * BAND_ROWS))
        .enumerate()
        .map(|(band, (color, depth))| {
            let rows = (band * BAND_ROWS) as i32..((band + 1) * BAND_ROWS).min(height) as i32;
            let bin = chunks.iter().zip(&starts).flat_map(|(c, &start)| c.bins[band].iter().map(move |&i| start + i));
            draw_band(&triangles, bin, rows, width, height, state, program, color, depth)
        })
        .sum()
}

/// Converts a colour to 8 bits as OpenGL writes it: clamp to [0, 1], then
/// `round(c·255)`; NaN is 0.
#[inline(always)]
pub fn to_rgba8(c: Vec4) -> [u8; 4] {
    let q = |v: f32| if v > 0.0 { (v.min(1.0) * 255.0 + 0.5) as u8 } else { 0 };
    [q(c.x), q(c.y), q(c.z), q(c.w)]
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
