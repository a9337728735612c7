//! Checks shared by the integration tests.

#![allow(dead_code)]

use shadelab_geometry::{Mesh, Vec3};

/// `validate()` passes, every normal (and tangent) is unit length, every
/// tangent is perpendicular to its normal.
pub fn assert_well_formed(name: &str, mesh: &Mesh) {
    mesh.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
    for (v, n) in mesh.normals.iter().enumerate() {
        assert!((n.length() - 1.0).abs() < 1e-5, "{name}: normal {v} = {n}");
    }
    if let Some(tangents) = &mesh.tangents {
        for (v, (t, n)) in tangents.iter().zip(&mesh.normals).enumerate() {
            assert!((t.length() - 1.0).abs() < 1e-5, "{name}: tangent {v} = {t}");
            assert!(t.dot(*n).abs() < 1e-5, "{name}: tangent {v} {t} vs normal {n}");
        }
    }
}

/// Calls `each` with every non-degenerate triangle and its unit geometric
/// normal (from the winding); returns how many triangles were degenerate.
pub fn for_each_face_normal(mesh: &Mesh, mut each: impl FnMut([u32; 3], Vec3)) -> usize {
    let mut degenerate = 0;
    for [a, b, c] in mesh.triangles() {
        let p = |i: u32| mesh.positions[i as usize];
        let g = (p(b) - p(a)).cross(p(c) - p(a));
        if g.length_squared() < 1e-20 {
            degenerate += 1;
            continue;
        }
        each([a, b, c], g.normalize());
    }
    degenerate
}

/// The share of non-degenerate triangles whose geometric normal (from the
/// winding) disagrees with one of its vertex normals, and how many
/// triangles were degenerate.
pub fn winding_disagreements(mesh: &Mesh) -> (usize, usize) {
    let mut bad = 0;
    let degenerate = for_each_face_normal(mesh, |corners, g| {
        if corners.iter().any(|&i| g.dot(mesh.normals[i as usize]) <= 0.0) {
            bad += 1;
        }
    });
    (bad, degenerate)
}

/// Every non-degenerate triangle's winding agrees with its vertex normals.
pub fn assert_winding_agrees(name: &str, mesh: &Mesh) {
    let (bad, _) = winding_disagreements(mesh);
    assert_eq!(bad, 0, "{name}: {bad} triangles wound against their normals");
}

/// The smallest cosine between a vertex normal and `outward(position)`.
pub fn min_outward_cosine(mesh: &Mesh, outward: impl Fn(Vec3) -> Vec3) -> f32 {
    mesh.positions.iter().zip(&mesh.normals).map(|(&p, &n)| n.dot(outward(p).normalize())).fold(f32::INFINITY, f32::min)
}
