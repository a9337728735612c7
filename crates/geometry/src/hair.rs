//! Hair for Figure 6.7 (left): strands grown from a cap of a sphere, each a
//! curve drawn as a thin ribbon of triangles that carries the strand's
//! tangent, the direction anisotropic shading needs.
//!
//! # How a strand grows
//!
//! Roots are spread uniformly (by area) over the cap of half-angle
//! `cap_angle_degrees` around +Y on a sphere of `radius` centred at the
//! origin. From its root a strand's centre line leaves the scalp at a slight
//! lift and flows away from the crown, bending down under a gravity that
//! turns it about one radian over its length, and is kept just outside the
//! sphere. Around that centre line the strand winds a helix of `curl` turns
//! whose radius is 5% of the length, phased and handed at random per strand
//! and faded in over the first fifth so the root stays on the scalp.
//!
//! # The ribbon
//!
//! At each of the `segments + 1` points the tangent T is the central
//! difference of the curve; the normal N is the direction away from the
//! sphere's centre made perpendicular to T (so it faces away from the head);
//! the ribbon spans ±width/2 along T × N (tapering to 30% at the tip) and is
//! wound counter-clockwise seen from N. Texture coordinates are (0 or 1
//! across the ribbon, fraction of the length along it).
//!
//! Randomness comes from splitmix64, so a seed always gives the same hair, on
//! every platform. Nothing else draws from the generator, so changing `count`
//! keeps the first strands as they were.

use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

use crate::limits::{MAX_HAIR_SEGMENTS, MAX_HAIR_STRANDS};
use crate::mesh::Mesh;
use crate::normals::any_perpendicular;

/// The parameters of [`hair`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HairParams {
    /// Number of strands, clamped to 0..=[`MAX_HAIR_STRANDS`].
    pub count: u32,
    /// Length of each strand, in object units.
    pub length: f32,
    /// Turns of the helix each strand winds along its length (0: straight).
    pub curl: f32,
    /// Width of the ribbon at the root (it tapers to 30% at the tip).
    pub width: f32,
    /// Segments per strand, clamped to 1..=[`MAX_HAIR_SEGMENTS`].
    pub segments: u32,
    /// Seed of the random generator: the same seed gives the same hair.
    pub seed: u64,
    /// Half-angle of the cap around +Y that strands grow from, in degrees
    /// (clamped to 0–180; 180 covers the whole sphere).
    pub cap_angle_degrees: f32,
    /// Radius of the sphere (the head), centred at the origin.
    pub radius: f32,
}

impl Default for HairParams {
    /// 3000 strands of length 0.8 with 1.5 turns of curl, width 0.01, 16
    /// segments, seed 1, on a 70° cap of the unit sphere.
    fn default() -> Self {
        HairParams {
            count: 3000,
            length: 0.8,
            curl: 1.5,
            width: 0.01,
            segments: 16,
            seed: 1,
            cap_angle_degrees: 70.0,
            radius: 1.0,
        }
    }
}

/// How far the strand rises from the scalp at the root (tangent of the angle).
const LIFT: f32 = 0.4;
/// How much gravity turns a strand over its whole length, in radians (about).
const GRAVITY: f32 = 1.0;
/// Helix radius as a fraction of the strand's length.
const HELIX: f32 = 0.05;
/// Share of the length over which the helix fades in.
const HELIX_RAMP: f32 = 0.2;
/// Clearance kept above the scalp, as a fraction of the radius.
const CLEARANCE: f32 = 0.01;
/// Width at the tip as a fraction of the width at the root.
const TIP_WIDTH: f32 = 0.3;

/// Grows hair as described in the module documentation: a ribbon of
/// 2 · segments triangles and 2 (segments + 1) vertices per strand, with
/// unit tangents along the strand, unit normals perpendicular to them facing
/// away from the sphere, and no `surface`.
pub fn hair(params: &HairParams) -> Mesh {
    let count = params.count.min(MAX_HAIR_STRANDS) as usize;
    let segments = params.segments.clamp(1, MAX_HAIR_SEGMENTS) as usize;
    let radius = params.radius.abs();
    let length = params.length.abs();
    let cap =
        if params.cap_angle_degrees.is_nan() { 0.0 } else { params.cap_angle_degrees.clamp(0.0, 180.0).to_radians() };
    let cos_cap = cap.cos();

    let mut mesh = Mesh::with_capacity(count * 2 * (segments + 1), count * segments * 2);
    let mut rng = SplitMix64(params.seed);
    let mut points = Vec::with_capacity(segments + 1);
    let mut directions = Vec::with_capacity(segments + 1);
    for _ in 0..count {
        let strand = Strand::random(&mut rng, cos_cap, params.curl);
        strand.grow(radius, length, segments, &mut points, &mut directions);
        ribbon(&mut mesh, &points, &directions, params.width.abs());
    }
    mesh
}

/// One strand's random choices.
struct Strand {
    /// Unit direction from the centre to the root.
    root: Vec3,
    /// Helix phase, radians.
    phase: f32,
    /// Helix turns, signed by handedness.
    turns: f32,
}

impl Strand {
    fn random(rng: &mut SplitMix64, cos_cap: f32, curl: f32) -> Strand {
        // Uniform by area on the cap: cos θ uniform in [cos cap, 1].
        let cos_t = 1.0 - rng.next_f32() * (1.0 - cos_cap);
        let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
        let azimuth = TAU * rng.next_f32();
        let phase = TAU * rng.next_f32();
        let handed = if rng.next_u64() & 1 == 0 { 1.0 } else { -1.0 };
        Strand { root: Vec3::new(sin_t * azimuth.cos(), cos_t, sin_t * azimuth.sin()), phase, turns: curl * handed }
    }

    /// Fills `points` with the strand's segments + 1 points and `directions`
    /// with the centre line's unit direction at each.
    fn grow(&self, radius: f32, length: f32, segments: usize, points: &mut Vec<Vec3>, directions: &mut Vec<Vec3>) {
        points.clear();
        directions.clear();
        let step = length / segments as f32;
        let floor = radius * (1.0 + CLEARANCE);
        let n0 = self.root;
        let outward = Vec3::new(n0.x, 0.0, n0.z).normalize_or(Vec3::X);
        let down = (Vec3::NEG_Y + n0 * n0.y).normalize_or(outward);
        let mut dir = (down + n0 * LIFT).normalize_or(n0);
        let mut centre = n0 * radius;
        for k in 0..=segments {
            if k > 0 {
                dir = (dir + Vec3::NEG_Y * (GRAVITY / segments as f32)).normalize_or(dir);
                let mut next = centre + dir * step;
                if next.length() < floor {
                    next = next.normalize_or(n0) * floor;
                    dir = (next - centre).normalize_or(dir);
                }
                centre = next;
            }
            let s = k as f32 / segments as f32;
            let away = centre.normalize_or(n0);
            let b1 = (away - dir * dir.dot(away)).normalize_or(any_perpendicular(dir));
            let b2 = dir.cross(b1);
            let angle = self.phase + TAU * self.turns * s;
            let ramp = (s / HELIX_RAMP).min(1.0);
            let offset = (b1 * angle.cos() + b2 * angle.sin()) * (HELIX * length * ramp);
            let mut p = centre + offset;
            if k > 0 && p.length() < radius {
                p = p.normalize_or(n0) * radius;
            }
            points.push(p);
            directions.push(dir);
        }
    }
}

/// Appends the ribbon along `points` (see the module documentation).
fn ribbon(mesh: &mut Mesh, points: &[Vec3], directions: &[Vec3], width: f32) {
    let last = points.len() - 1;
    let base = mesh.positions.len() as u32;
    for (k, &p) in points.iter().enumerate() {
        let (before, after) = (points[k.saturating_sub(1)], points[(k + 1).min(last)]);
        let t = (after - before).normalize_or(directions[k]);
        let away = p.normalize_or(Vec3::Y);
        let n = (away - t * t.dot(away)).normalize_or(any_perpendicular(t));
        let side = t.cross(n);
        let s = k as f32 / last as f32;
        let half = 0.5 * width * (1.0 - (1.0 - TIP_WIDTH) * s);
        for (across, offset) in [(0.0, -half), (1.0, half)] {
            mesh.push_vertex(p + side * offset, n, t, Vec2::new(across, s));
        }
    }
    // A grid one quad wide: left and right at k, then at k + 1, wound
    // counter-clockwise around across × along = side × T = N.
    mesh.push_grid(base, 1, last as u32);
}

/// Sebastiano Vigna's splitmix64: tiny, fast, and the same everywhere.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), from the top 24 bits.
    fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u32 << 24) as f32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // First outputs for seed 1234567 from the reference C implementation.
        let mut r = SplitMix64(1234567);
        let got: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(got, vec![6457827717110365317, 3203168211198807973, 9817491932198370423]);
    }

    #[test]
    fn roots_lie_on_the_cap() {
        let p = HairParams { cap_angle_degrees: 30.0, ..HairParams::default() };
        let m = hair(&p);
        let stride = 2 * (p.segments as usize + 1);
        let cos_cap = 30f32.to_radians().cos();
        for strand in 0..p.count as usize {
            let root = (m.positions[strand * stride] + m.positions[strand * stride + 1]) / 2.0;
            assert!((root.length() - 1.0).abs() < 1e-3, "{root}");
            assert!(root.normalize().y >= cos_cap - 1e-3, "{root}");
        }
    }
}
