//! The torus, laid out as `glutSolidTorus` lays it out: around the Z axis, in
//! the XY plane, centred at the origin.
//!
//! A vertex at angle θ around the Z axis and φ around the tube sits at
//! `((R + r cos φ) cos θ, (R + r cos φ) sin θ, r sin φ)` with normal
//! `(cos φ cos θ, cos φ sin θ, sin φ)` and texture coordinates
//! `(θ / 2π, φ / 2π)`. Its tangent runs around the Z axis (∂P/∂θ), the
//! direction a lathe would brush it. Angles are computed in `f64` and the
//! seams are exact copies, so the surface closes without cracks.

use glam::{Vec2, Vec3};

use crate::limits::{MAX_SEGMENTS, MIN_SLICES};
use crate::mesh::{Mesh, circle};
use crate::surface::Surface;

/// A torus with ring radius `major` (centre to the middle of the tube) and
/// tube radius `minor`.
///
/// `slices` is the number of segments around the tube (GLUT's `nsides`),
/// `rings` the number around the Z axis; both are clamped to
/// 3..=[`MAX_SEGMENTS`]. The mesh has (rings + 1)(slices + 1) vertices and
/// 2 · rings · slices triangles, exact normals, tangents around the axis, and
/// `surface` = [`Surface::Torus`]. With `minor` > `major` the torus
/// intersects itself; the mesh is still well formed.
pub fn torus(major: f32, minor: f32, slices: u32, rings: u32) -> Mesh {
    let (major, minor) = (major.abs(), minor.abs());
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let rings = rings.clamp(MIN_SLICES, MAX_SEGMENTS);
    let around_axis = circle(rings);
    let around_tube = circle(slices);

    let count = around_axis.len() * around_tube.len();
    let triangles = 2 * rings as usize * slices as usize;
    let mut mesh = Mesh { surface: Some(Surface::Torus { major, minor }), ..Mesh::with_capacity(count, triangles) };
    for (j, &(sin_p, cos_p)) in around_tube.iter().enumerate() {
        for (i, &(sin_t, cos_t)) in around_axis.iter().enumerate() {
            let normal = Vec3::new(cos_p * cos_t, cos_p * sin_t, sin_p);
            let rho = major + minor * cos_p;
            let position = Vec3::new(rho * cos_t, rho * sin_t, minor * sin_p);
            let uv = Vec2::new(i as f32 / rings as f32, j as f32 / slices as f32);
            mesh.push_vertex(position, normal, Vec3::new(-sin_t, cos_t, 0.0), uv);
        }
    }
    // ∂P/∂θ × ∂P/∂φ = ρ r N points outward: (a, b, c) is counter-clockwise.
    mesh.push_grid(0, rings, slices);
    mesh
}
