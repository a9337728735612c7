//! Triangle setup and band rasterization (see the module docs of
//! [`pipeline`](super) for the rules).

use glam::{Vec2, Vec4};
use rayon::prelude::*;

use super::clip::{ClipVertex, clip_triangle, outcode};
use super::{Cull, DepthTest, DrawState, Program, Provoking, Varyings, Weights};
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
    varyings: [V; 3],
    /// Pixel bounds, inclusive, y down.
    min: (i32, i32),
    max: (i32, i32),
    front_facing: bool,
    primitive: u32,
}

/// Clips, divides, snaps, culls and bins the triangles of a draw, in order.
pub(super) fn setup<V: Varyings>(
    width: u32,
    height: u32,
    state: &DrawState,
    vertices: &[ClipVertex<V>],
    indices: &[u32],
) -> Vec<Triangle<V>> {
    let mut triangles = Vec::with_capacity(indices.len() / 3);
    let mut scratch = (Vec::new(), Vec::new());
    for (primitive, corners) in indices.chunks_exact(3).enumerate() {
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
            if let Some(t) = window_triangle(width, height, state.cull, t, primitive as u32) {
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
    Some(Triangle { x, y, z, inv_w, varyings, min, max, front_facing, primitive })
}

/// One edge function `E(p) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x)`,
/// positive inside.
#[derive(Clone, Copy)]
struct Edge {
    /// E at the first pixel centre of the current row.
    row: i64,
    /// E change per pixel to the right and per row down.
    step_x: i64,
    step_y: i64,
    /// The top-left rule: 0 on a top edge (horizontal, interior below) or a
    /// left edge (interior to the right), whose pixels exactly on the edge are
    /// drawn; −1 on the others, whose are not.
    bias: i64,
}

impl Edge {
    fn new(ax: i64, ay: i64, bx: i64, by: i64, px: i64, py: i64) -> Edge {
        let (dx, dy) = (bx - ax, by - ay);
        let top_left = (dy == 0 && dx > 0) || dy < 0;
        Edge {
            row: dx * (py - ay) - dy * (px - ax),
            step_x: -dy * ONE,
            step_y: dx * ONE,
            bias: if top_left { 0 } else { -1 },
        }
    }
}

/// Draws every band of `target` in parallel, each band's triangles in order.
/// Returns the number of fragments shaded.
pub(super) fn rasterize<P: Program>(
    target: &mut Target,
    state: &DrawState,
    program: &P,
    triangles: &[Triangle<P::Varyings>],
) -> u64 {
    let width = target.width() as usize;
    let height = target.height() as usize;
    let bands = height.div_ceil(BAND_ROWS);
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands];
    for (i, t) in triangles.iter().enumerate() {
        for band in t.min.1 as usize / BAND_ROWS..=t.max.1 as usize / BAND_ROWS {
            bins[band].push(i as u32);
        }
    }
    let (color, depth) = target.buffers_mut();
    color
        .par_chunks_mut(width * BAND_ROWS)
        .zip(depth.par_chunks_mut(width * BAND_ROWS))
        .zip(bins.par_iter())
        .enumerate()
        .map(|(band, ((color, depth), bin))| {
            let rows = (band * BAND_ROWS) as i32..((band + 1) * BAND_ROWS).min(height) as i32;
            let mut fragments = 0;
            for &i in bin {
                fragments +=
                    draw_in_band(&triangles[i as usize], rows.clone(), width, height, state, program, color, depth);
            }
            fragments
        })
        .sum()
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn draw_in_band<P: Program>(
    t: &Triangle<P::Varyings>,
    rows: std::ops::Range<i32>,
    width: usize,
    height: usize,
    state: &DrawState,
    program: &P,
    color: &mut [[u8; 4]],
    depth: &mut [f32],
) -> u64 {
    let y0 = t.min.1.max(rows.start);
    let y1 = t.max.1.min(rows.end - 1);
    if y0 > y1 {
        return 0;
    }
    let mut fragments = 0;
    let (px, py) = (i64::from(t.min.0) * ONE + HALF, i64::from(y0) * ONE + HALF);
    let mut e = [
        Edge::new(t.x[1], t.y[1], t.x[2], t.y[2], px, py), // opposite vertex 0
        Edge::new(t.x[2], t.y[2], t.x[0], t.y[0], px, py), // opposite vertex 1
        Edge::new(t.x[0], t.y[0], t.x[1], t.y[1], px, py), // opposite vertex 2
    ];
    let area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
    let inv_area = 1.0 / area as f32;
    let bias = [e[0].bias, e[1].bias, e[2].bias];
    let band_top = rows.start as usize;
    let v = [&t.varyings[0], &t.varyings[1], &t.varyings[2]];
    for y in y0..=y1 {
        let mut w = [e[0].row, e[1].row, e[2].row];
        let row = (y as usize - band_top) * width;
        for x in t.min.0..=t.max.0 {
            if ((w[0] + bias[0]) | (w[1] + bias[1]) | (w[2] + bias[2])) >= 0 {
                let b = [w[0] as f32 * inv_area, w[1] as f32 * inv_area, w[2] as f32 * inv_area];
                let z = b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2];
                let index = row + x as usize;
                let passes = match state.depth {
                    DepthTest::Less => z < depth[index],
                    DepthTest::Off => true,
                };
                if passes {
                    fragments += 1;
                    let p = [b[0] * t.inv_w[0], b[1] * t.inv_w[1], b[2] * t.inv_w[2]];
                    let s = 1.0 / (p[0] + p[1] + p[2]);
                    let weights = Weights { screen: b, perspective: [p[0] * s, p[1] * s, p[2] * s] };
                    let fragment = Fragment {
                        position: Vec2::new(x as f32 + 0.5, (height as i32 - 1 - y) as f32 + 0.5),
                        depth: z,
                        front_facing: t.front_facing,
                        primitive: t.primitive,
                    };
                    let varyings = P::Varyings::interpolate(v, &weights);
                    if let Some(c) = program.fragment(&fragment, &varyings) {
                        color[index] = to_rgba8(c);
                        if state.depth == DepthTest::Less {
                            depth[index] = z;
                        }
                    }
                }
            }
            w[0] += e[0].step_x;
            w[1] += e[1].step_x;
            w[2] += e[2].step_x;
        }
        for edge in &mut e {
            edge.row += edge.step_y;
        }
    }
    fragments
}

/// Converts a colour to 8 bits as OpenGL writes it: clamp to [0, 1], then
/// `round(c·255)`; NaN is 0.
#[inline(always)]
pub fn to_rgba8(c: Vec4) -> [u8; 4] {
    let q = |v: f32| if v > 0.0 { (v.min(1.0) * 255.0 + 0.5) as u8 } else { 0 };
    [q(c.x), q(c.y), q(c.z), q(c.w)]
}
