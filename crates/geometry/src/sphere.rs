//! The UV sphere, with exact normals and the two tangent fields the chapter's
//! anisotropic shading needs ([`SphereTangent`]).
//!
//! The poles are on the Y axis (north at +Y), so with the default camera the
//! polar arcs of Figure 6.7 (right) run up and down the screen. Longitude λ
//! runs from −π at the back (−Z) through 0 at the front (+Z) to π at the back
//! again; latitude φ from −π/2 (south) to π/2. A vertex at (λ, φ) sits at
//! `r (cos φ sin λ, sin φ, cos φ cos λ)` with texture coordinates
//! `((λ + π) / 2π, φ / π + 1/2)`, so the texture seam is at the back.
//! Trigonometry is done in `f64` and the seam column and pole rows are exact
//! copies, so the sphere closes without cracks and the pole normals are
//! exactly ±Y.

use glam::{Vec2, Vec3};

use crate::limits::{MAX_SEGMENTS, MIN_SLICES, MIN_STACKS};
use crate::mesh::{Mesh, grid_quads, ring, sin_cos};
use crate::surface::Surface;

/// Which unit tangent field a [`sphere`] carries in [`Mesh::tangents`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SphereTangent {
    /// Along the circles of latitude, i.e. normal to the polar arc through the
    /// point: the brushing direction of Figure 6.7 (right), ∂P/∂λ normalised.
    #[default]
    AroundAxis,
    /// Along the polar arc, toward the north pole (+Y): the material of the
    /// chapter's exercise 5, ∂P/∂φ normalised. At the poles, the direction the
    /// arc of the vertex's own longitude arrives from.
    TowardPoles,
}

/// A sphere of `radius` centred at the origin, poles on the Y axis.
///
/// `slices` (around the axis) is clamped to 3..=[`MAX_SEGMENTS`], `stacks`
/// (pole to pole) to 2..=[`MAX_SEGMENTS`]. The mesh has
/// (slices + 1)(stacks + 1) vertices (the seam column and each pole are
/// repeated per slice, so texture coordinates and tangents are right there)
/// and 2 · slices · (stacks − 1) triangles (one, not two, per pole quad).
/// Normals are exact; `tangent` picks the tangent field; `surface` is
/// [`Surface::Sphere`].
pub fn sphere(radius: f32, slices: u32, stacks: u32, tangent: SphereTangent) -> Mesh {
    let radius = radius.abs();
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let stacks = stacks.clamp(MIN_STACKS, MAX_SEGMENTS);
    let columns = slices as usize + 1;
    let rows = stacks as usize + 1;

    // (sin λ, cos λ) per column, the seam column copying the first.
    let longitude = ring(slices, |i| std::f64::consts::PI * (2.0 * f64::from(i) / f64::from(slices) - 1.0));
    // (sin φ, cos φ) per row, exact at the poles.
    let latitude: Vec<(f32, f32)> = (0..=stacks)
        .map(|j| match j {
            0 => (-1.0, 0.0),
            j if j == stacks => (1.0, 0.0),
            j => sin_cos(std::f64::consts::PI * (f64::from(j) / f64::from(stacks) - 0.5)),
        })
        .collect();

    let count = columns * rows;
    let triangles = 2 * slices as usize * (stacks as usize - 1);
    let mut mesh = Mesh { surface: Some(Surface::Sphere { radius }), ..Mesh::with_capacity(count, triangles) };
    for (j, &(sin_p, cos_p)) in latitude.iter().enumerate() {
        for (i, &(sin_l, cos_l)) in longitude.iter().enumerate() {
            let normal = Vec3::new(cos_p * sin_l, sin_p, cos_p * cos_l);
            let tangent = match tangent {
                SphereTangent::AroundAxis => Vec3::new(cos_l, 0.0, -sin_l),
                SphereTangent::TowardPoles => Vec3::new(-sin_p * sin_l, cos_p, -sin_p * cos_l),
            };
            let uv = Vec2::new(i as f32 / slices as f32, j as f32 / stacks as f32);
            mesh.push_vertex(normal * radius, normal, tangent, uv);
        }
    }
    // ∂P/∂λ × ∂P/∂φ points outward, so (a, b, c) runs counter-clockwise; each
    // pole quad keeps only its triangle off the pole.
    for (j, [a, b, c, d]) in grid_quads(0, slices, stacks) {
        if j != 0 {
            mesh.indices.extend_from_slice(&[a, b, c]);
        }
        if j != stacks - 1 {
            mesh.indices.extend_from_slice(&[a, c, d]);
        }
    }
    mesh
}
