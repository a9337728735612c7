//! The Utah teapot, tessellated from Newell's 32 bicubic Bézier patches
//! ([`crate::teapot_data`]) at any granularity, with normals from the patch
//! derivatives.
//!
//! # Size and orientation
//!
//! The mesh is placed and sized as `glutSolidTeapot(1.0)` places it (GLUT's
//! own transform, as glman shows its teapot): Newell's Z-up data is moved down
//! by 1.5, scaled by 0.5 and turned −90° about X, so +Y is up, the spout points along +X and the handle along
//! −X. It spans x ∈ [−1.5, 1.72] (handle to spout tip), y ∈ [−0.75, 0.825]
//! (bottom to knob) and z ∈ [−1, 1]: about 3.2 units wide, 1.6 high and 2
//! deep, centred roughly at the origin.
//!
//! # Design
//!
//! - *Normals.* Each vertex normal is ∂P/∂u × ∂P/∂v of its patch, not an
//!   average of face normals, so smooth shading at any granularity shows the
//!   true surface. Where a row of control points collapses to one point (the
//!   knob's apex, the bottom's centre) ∂P/∂u vanishes along that edge; the
//!   normal there is the limit ∂²P/∂u∂v × ∂P/∂v (L'Hôpital: near v = 0,
//!   ∂P/∂u ≈ v ∂²P/∂u∂v), which at the apex and the bottom centre is exactly
//!   vertical. Collapsed rows are detected in the data and evaluated as the
//!   point itself with a derivative of exactly zero, so rounding noise cannot
//!   tip the limit. Evaluating at a nudged parameter was rejected: it tilts
//!   the apex normal by an amount that depends on the nudge.
//! - *No cracks.* Neighbouring patches share edge control points but may run
//!   along the shared edge in opposite directions, or have it as a row in one
//!   and a column in the other. The Bernstein weights at t and at 1 − t are
//!   computed from one expression with its arguments swapped, from `k / N`
//!   and `(N − k) / N` (never `1 − t`), and the four terms of every sum are
//!   added as `(w₀P₀ + w₃P₃) + (w₁P₁ + w₂P₂)`, which is symmetric under
//!   reversal. A weight of exactly 1 or 0 at a patch edge then makes both
//!   patches compute the same curve point bit for bit.
//! - *Orientation.* Each patch's winding follows its ∂P/∂u × ∂P/∂v; a patch
//!   whose normal at its centre points into its own bulge (towards the mean
//!   of its four edge midpoints) is flipped, normals and winding together.
//!   Newell's data turns out to be consistently oriented (no patch is
//!   flipped; a unit test checks each patch against an independent outward
//!   test), but the check keeps the code honest for any other patch set.
//! - *Texture coordinates* are each vertex's (u, v) within its patch, u along
//!   a row of control points and v across rows, as GLUT's teapot maps its
//!   texture; with `Mesh::patches` they let [`crate::Surface::normal_at`]
//!   re-evaluate the exact normal at any interpolated parameter.

use std::sync::OnceLock;

use glam::{Vec2, Vec3};

use crate::limits::MAX_TEAPOT_GRANULARITY;
use crate::mesh::Mesh;
use crate::normals::any_perpendicular;
use crate::surface::Surface;
use crate::teapot_data::{PATCH_COUNT, PATCH_COUNT_WITHOUT_BOTTOM, PATCHES, VERTICES};

/// Number of Bézier patches in the teapot with its bottom; patch numbers in
/// [`Mesh::patches`] are below this.
pub const TEAPOT_PATCH_COUNT: usize = PATCH_COUNT;

/// Below this squared length a cross product counts as vanished.
const VANISHED: f32 = 1e-12;

/// Tessellates the Utah teapot: each patch becomes an N × N grid of quads
/// (2N² triangles, (N + 1)² vertices of its own), N = `granularity` clamped
/// to 1..=[`MAX_TEAPOT_GRANULARITY`]. Without the bottom there are 28
/// patches, with it 32.
///
/// The mesh has unit normals from the patch derivatives, unit tangents along
/// ∂P/∂u, each vertex's patch parameters in `tex_coords` and its patch
/// number in `patches`, and `surface` = [`Surface::Teapot`]. See the module
/// documentation for size and orientation.
pub fn teapot(granularity: u32, with_bottom: bool) -> Mesh {
    let n = granularity.clamp(1, MAX_TEAPOT_GRANULARITY);
    let count = if with_bottom { PATCH_COUNT } else { PATCH_COUNT_WITHOUT_BOTTOM };
    let side = n as usize + 1;
    let per_patch = side * side;
    let vertices = count * per_patch;
    let samples: Vec<(f32, Basis)> = (0..=n).map(|k| (k as f32 / n as f32, Basis::sample(k, n))).collect();

    let triangles = 2 * count * (n as usize).pow(2);
    let mut mesh = Mesh {
        surface: Some(Surface::Teapot { with_bottom }),
        patches: Vec::with_capacity(vertices),
        ..Mesh::with_capacity(vertices, triangles)
    };
    for (number, patch) in patches().iter().enumerate().take(count) {
        let base = (number * per_patch) as u32;
        let rows: Vec<Rows> = samples.iter().map(|(u, bu)| patch.along(*u, bu)).collect();
        for (v, bv) in &samples {
            for (rows, (u, _)) in rows.iter().zip(&samples) {
                let d = patch.across(rows, bv);
                let normal = patch.normal(&d, *u, *v);
                let tangent = to_y_up_direction(patch.tangent(&d, normal, *v));
                mesh.push_vertex(to_y_up_point(d.p), to_y_up_direction(normal), tangent, Vec2::new(*u, *v));
                mesh.patches.push(number as u32);
            }
        }
        let first = mesh.indices.len();
        mesh.push_grid(base, n, n);
        if patch.flipped {
            // (a, b, c) and (a, c, d) become (a, c, b) and (a, d, c).
            for triangle in mesh.indices[first..].chunks_exact_mut(3) {
                triangle.swap(1, 2);
            }
        }
    }
    mesh
}

/// The exact unit normal (Y-up, like the mesh) of patch `patch` at `uv`,
/// for [`Surface::normal_at`]; `uv` is clamped to the unit square (NaN
/// becomes 0.5) and an out-of-range patch gives +Y.
pub(crate) fn patch_normal(patch: u32, uv: Vec2) -> Vec3 {
    let Some(p) = patches().get(patch as usize) else {
        return Vec3::Y;
    };
    let clamp = |t: f32| if t.is_nan() { 0.5 } else { t.clamp(0.0, 1.0) };
    let (u, v) = (clamp(uv.x), clamp(uv.y));
    let d = p.eval(u, &Basis::at(u), &Basis::at(v));
    to_y_up_direction(p.normal(&d, u, v))
}

/// Newell's Z-up frame to the mesh's: `glutSolidTeapot(1.0)`'s transform.
fn to_y_up_point(p: Vec3) -> Vec3 {
    Vec3::new(p.x, p.z - 1.5, -p.y) * 0.5
}

/// The rotation part of [`to_y_up_point`].
fn to_y_up_direction(d: Vec3) -> Vec3 {
    Vec3::new(d.x, d.z, -d.y)
}

/// Cubic Bernstein weights `b` and their derivatives `d` at one parameter.
#[derive(Debug, Clone, Copy)]
struct Basis {
    b: [f32; 4],
    d: [f32; 4],
}

impl Basis {
    /// The weights at t = k / n, with 1 − t computed as (n − k) / n so that
    /// sample k of a reversed curve is bit-for-bit sample n − k.
    fn sample(k: u32, n: u32) -> Basis {
        Basis::new((n - k) as f32 / n as f32, k as f32 / n as f32)
    }

    /// The weights at an arbitrary t in [0, 1].
    fn at(t: f32) -> Basis {
        Basis::new(1.0 - t, t)
    }

    /// The weights from s = 1 − t and t. Swapping s and t reverses `b` and
    /// negates-and-reverses `d`, exactly, because each mirrored pair comes
    /// from one expression with its arguments swapped.
    fn new(s: f32, t: f32) -> Basis {
        let cube = |a: f32| a * a * a;
        let mixed = |a: f32, b: f32| 3.0 * (a * a) * b;
        let end_slope = |a: f32| 3.0 * (a * a);
        let mid_slope = |a: f32, b: f32| 3.0 * a * (a - 2.0 * b);
        Basis {
            b: [cube(s), mixed(s, t), mixed(t, s), cube(t)],
            d: [-end_slope(s), mid_slope(s, t), -mid_slope(t, s), end_slope(t)],
        }
    }
}

/// Σ wᵢPᵢ, summed symmetrically so that a reversed curve gives the same bits.
fn combine(w: &[f32; 4], p: [Vec3; 4]) -> Vec3 {
    (p[0] * w[0] + p[3] * w[3]) + (p[1] * w[1] + p[2] * w[2])
}

/// A point of a patch with its first derivatives and the mixed second one.
#[derive(Debug, Clone, Copy)]
struct Derivatives {
    p: Vec3,
    pu: Vec3,
    pv: Vec3,
    puv: Vec3,
}

/// A patch's row curves at one u ([`Patch::along`]).
#[derive(Debug, Clone, Copy)]
struct Rows {
    u: f32,
    r: [Vec3; 4],
    dr: [Vec3; 4],
}

/// One patch, ready to evaluate, in Newell's Z-up frame.
#[derive(Debug, Clone)]
struct Patch {
    /// Control points, row by row (`cp[4 * row + column]`).
    cp: [Vec3; 16],
    /// Whether row 0 / row 3 collapses to one point.
    point_row: [bool; 2],
    /// Whether column 0 / column 3 collapses to one point.
    point_column: [bool; 2],
    /// Whether the patch's ∂P/∂u × ∂P/∂v points inward (then normals and
    /// winding are reversed).
    flipped: bool,
}

/// One of the teapot's patches as the GPU's exact shading needs it: its
/// control points in Newell's Z-up frame, row by row (`points[4 * row +
/// column]`), and whether its `∂P/∂u × ∂P/∂v` points inward (then the
/// outward normal is the negated cross product, as [`teapot`]'s normals are).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeapotPatch {
    /// Control points, row by row, Z up (the mesh turns them to Y up).
    pub points: [Vec3; 16],
    /// Whether the patch's derivative cross product points inward.
    pub flipped: bool,
}

/// The 32 patches in the order of the mesh's patch numbers
/// ([`Mesh::patches`](crate::Mesh)).
pub fn teapot_patches() -> Vec<TeapotPatch> {
    patches().iter().map(|p| TeapotPatch { points: p.cp, flipped: p.flipped }).collect()
}

/// The 32 patches, built once.
fn patches() -> &'static [Patch] {
    static PATCHES_READY: OnceLock<Vec<Patch>> = OnceLock::new();
    PATCHES_READY.get_or_init(|| PATCHES.iter().map(Patch::from_data).collect())
}

impl Patch {
    fn from_data(numbers: &[u16; 16]) -> Patch {
        let cp = numbers.map(|k| Vec3::from_array(VERTICES[usize::from(k) - 1]));
        let same = |idx: [usize; 4]| idx.iter().all(|&i| cp[i] == cp[idx[0]]);
        let mut patch = Patch {
            cp,
            point_row: [same([0, 1, 2, 3]), same([12, 13, 14, 15])],
            point_column: [same([0, 4, 8, 12]), same([3, 7, 11, 15])],
            flipped: false,
        };
        patch.flipped = patch.points_inward();
        patch
    }

    fn row(&self, j: usize) -> [Vec3; 4] {
        [self.cp[4 * j], self.cp[4 * j + 1], self.cp[4 * j + 2], self.cp[4 * j + 3]]
    }

    /// Evaluates the patch at (u, v), given the weights there.
    fn eval(&self, u: f32, bu: &Basis, bv: &Basis) -> Derivatives {
        self.across(&self.along(u, bu), bv)
    }

    /// The four row curves and their u-derivatives at u: the part of an
    /// evaluation shared by every v.
    fn along(&self, u: f32, bu: &Basis) -> Rows {
        let mut rows = Rows { u, r: [Vec3::ZERO; 4], dr: [Vec3::ZERO; 4] };
        for j in 0..4 {
            let row = self.row(j);
            let collapsed = (j == 0 && self.point_row[0]) || (j == 3 && self.point_row[1]);
            if collapsed {
                rows.r[j] = row[0];
            } else {
                rows.r[j] = combine(&bu.b, row);
                rows.dr[j] = combine(&bu.d, row);
            }
        }
        rows
    }

    /// Finishes an evaluation at the v whose weights are `bv`.
    fn across(&self, rows: &Rows, bv: &Basis) -> Derivatives {
        let mut d = Derivatives {
            p: combine(&bv.b, rows.r),
            pu: combine(&bv.b, rows.dr),
            pv: combine(&bv.d, rows.r),
            puv: combine(&bv.d, rows.dr),
        };
        // A collapsed column is a single point, along which P_v vanishes.
        for (edge, column) in [(0.0, 0), (1.0, 3)] {
            if rows.u == edge && self.point_column[column / 3] {
                d.p = self.cp[column];
                d.pv = Vec3::ZERO;
            }
        }
        d
    }

    /// The unit outward normal (Newell's frame) from the derivatives at
    /// (u, v), taking the limit where a derivative vanishes.
    fn normal(&self, d: &Derivatives, u: f32, v: f32) -> Vec3 {
        let sign = if self.flipped { -1.0 } else { 1.0 };
        let n = self.raw_normal(d, u, v);
        if n.length_squared() > VANISHED {
            return (n * sign).normalize();
        }
        // Last resort (not reached with Newell's data): a nearby interior point.
        let (u2, v2) = (u + (0.5 - u) * 1e-3, v + (0.5 - v) * 1e-3);
        let d2 = self.eval(u2, &Basis::at(u2), &Basis::at(v2));
        (self.raw_normal(&d2, u2, v2) * sign).normalize_or(Vec3::Z)
    }

    /// ∂P/∂u × ∂P/∂v, or its limit along an edge where one factor vanishes.
    fn raw_normal(&self, d: &Derivatives, u: f32, v: f32) -> Vec3 {
        let n = d.pu.cross(d.pv);
        if n.length_squared() > VANISHED {
            return n;
        }
        // P_u → 0 along a collapsed row: P_u ≈ (v − v₀) P_uv.
        let along_row = d.puv.cross(d.pv) * if v < 0.5 { 1.0 } else { -1.0 };
        // P_v → 0 along a collapsed column: P_v ≈ (u − u₀) P_uv.
        let along_column = d.pu.cross(d.puv) * if u < 0.5 { 1.0 } else { -1.0 };
        if along_row.length_squared() >= along_column.length_squared() { along_row } else { along_column }
    }

    /// The unit tangent along ∂P/∂u (its limit direction where it vanishes),
    /// perpendicular to `normal`.
    fn tangent(&self, d: &Derivatives, normal: Vec3, v: f32) -> Vec3 {
        let sign = if v < 0.5 { 1.0 } else { -1.0 };
        for t in [d.pu, d.puv * sign] {
            let t = (t - normal * normal.dot(t)).normalize_or_zero();
            if t != Vec3::ZERO {
                return t;
            }
        }
        any_perpendicular(normal)
    }

    /// The orientation test: at the patch centre, does ∂P/∂u × ∂P/∂v point
    /// towards the mean of the four edge midpoints (into the patch's bulge)?
    fn points_inward(&self) -> bool {
        let at = |u: f32, v: f32| self.eval(u, &Basis::at(u), &Basis::at(v));
        let centre = at(0.5, 0.5);
        let hull = (at(0.5, 0.0).p + at(0.5, 1.0).p + at(0.0, 0.5).p + at(1.0, 0.5).p) / 4.0;
        self.raw_normal(&centre, 0.5, 0.5).dot(centre.p - hull) < 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_at_mirrored_samples_are_mirror_images() {
        for n in [1, 3, 7, 64, 128] {
            for k in 0..=n {
                let a = Basis::sample(k, n);
                let b = Basis::sample(n - k, n);
                for i in 0..4 {
                    assert_eq!(a.b[i].to_bits(), b.b[3 - i].to_bits());
                    assert_eq!(a.d[i].to_bits(), (-b.d[3 - i]).to_bits());
                }
            }
        }
        let w = Basis::at(0.3);
        assert!((w.b.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        assert!(w.d.iter().sum::<f32>().abs() < 1e-6);
    }

    /// An orientation test independent of the one the code uses: each patch
    /// group's outward direction, known from the teapot's shape.
    #[test]
    fn every_patch_faces_outward() {
        for (number, patch) in patches().iter().enumerate() {
            let c = patch.eval(0.5, &Basis::at(0.5), &Basis::at(0.5));
            let n = patch.normal(&c, 0.5, 0.5);
            let radial = Vec3::new(c.p.x, c.p.y, 0.0).normalize();
            let outward = match number {
                // The rim, the spout's lip and the lid face up.
                0..=3 | 18 | 19 | 24..=27 => n.z,
                4..=11 | 20..=23 => n.dot(radial),
                28..=31 => -n.z,
                _ => {
                    // Handle and spout body: half-tubes whose two long edges
                    // lie in the y = 0 plane; the tube's axis is between them.
                    let a = patch.eval(0.0, &Basis::at(0.0), &Basis::at(0.5)).p;
                    let b = patch.eval(1.0, &Basis::at(1.0), &Basis::at(0.5)).p;
                    n.dot((c.p - (a + b) / 2.0).normalize())
                }
            };
            assert!(outward > 0.3, "patch {number}: normal {n} at {}", c.p);
            assert!(!patch.flipped, "patch {number}");
        }
    }

    #[test]
    fn collapsed_rows_are_found_where_the_data_has_them() {
        let collapsed: Vec<usize> = patches()
            .iter()
            .enumerate()
            .filter(|(_, p)| p.point_row[0] || p.point_row[1] || p.point_column.contains(&true))
            .map(|(i, _)| i)
            .collect();
        assert_eq!(collapsed, vec![20, 21, 22, 23, 28, 29, 30, 31]);
    }

    #[test]
    fn apex_and_bottom_centre_normals_are_vertical() {
        for u in [0.0, 0.25, 0.5, 1.0] {
            for patch in 20..24 {
                let n = patch_normal(patch, Vec2::new(u, 0.0));
                assert!((n - Vec3::Y).length() < 1e-6, "patch {patch} u {u}: {n}");
            }
            for patch in 28..32 {
                let n = patch_normal(patch, Vec2::new(u, 0.0));
                assert!((n + Vec3::Y).length() < 1e-6, "patch {patch} u {u}: {n}");
            }
        }
    }

    #[test]
    fn size_matches_glut_solid_teapot_one() {
        let b = teapot(16, true).bounds();
        let close = |a: Vec3, e: Vec3| (a - e).abs().max_element() < 1e-3;
        assert!(close(b.min, Vec3::new(-1.5, -0.75, -1.0)), "{b:?}");
        assert!(close(b.max.with_x(0.0), Vec3::new(0.0, 0.825, 1.0)), "{b:?}");
        // The spout's lip bulges towards, but does not reach, its control
        // points at x = 3.525 (1.7625 here).
        assert!(b.max.x > 1.71 && b.max.x < 1.7625, "{b:?}");
    }
}
