//! The Utah teapot: counts, no cracks, outward unit normals equal to the
//! exact patch normals, vertical normals at the apex and the bottom centre.

mod common;

use common::{assert_well_formed, for_each_face_normal, winding_disagreements};
use shadelab_geometry::{Mesh, Surface, Vec2, Vec3, limits, teapot};

const GRANULARITIES: [u32; 4] = [1, 2, 5, 16];

/// The positions along each patch edge: (patch, edge) → N + 1 points, edge
/// 0..4 being v = 0, u = 1, v = 1, u = 0.
fn patch_edges(mesh: &Mesh, n: u32) -> Vec<((u32, usize), Vec<Vec3>)> {
    let side = (n + 1) as usize;
    let patches = mesh.vertex_count() / (side * side);
    let mut edges = Vec::new();
    for p in 0..patches {
        let at = |i: usize, j: usize| mesh.positions[p * side * side + j * side + i];
        let last = side - 1;
        let lines: [Vec<Vec3>; 4] = [
            (0..side).map(|i| at(i, 0)).collect(),
            (0..side).map(|j| at(last, j)).collect(),
            (0..side).map(|i| at(i, last)).collect(),
            (0..side).map(|j| at(0, j)).collect(),
        ];
        for (e, line) in lines.into_iter().enumerate() {
            edges.push(((p as u32, e), line));
        }
    }
    edges
}

/// Counts the patch edges whose every vertex coincides, bit for bit, with a
/// vertex of another patch's edge; and finds the worst near miss (a vertex
/// within 10⁻³ of another patch's edge vertex but not equal to any).
fn shared_edges(mesh: &Mesh, n: u32) -> (usize, f32) {
    let edges = patch_edges(mesh, n);
    let mut shared = 0;
    let mut worst_near_miss = 0.0f32;
    for ((p, _), line) in &edges {
        let others: Vec<&Vec3> = edges.iter().filter(|((q, _), _)| q != p).flat_map(|(_, l)| l).collect();
        let mut all_exact = true;
        for x in line {
            let nearest = others.iter().map(|y| (*x - **y).length()).fold(f32::INFINITY, f32::min);
            if nearest != 0.0 {
                all_exact = false;
                if nearest < 1e-3 {
                    worst_near_miss = worst_near_miss.max(nearest);
                }
            }
        }
        // An edge matches only if all its points lie on one other edge.
        let on_one_edge =
            edges.iter().any(|((q, _), other)| q != p && line.iter().all(|x| other.iter().any(|y| x == y)));
        if all_exact && on_one_edge {
            shared += 1;
        }
    }
    (shared, worst_near_miss)
}

#[test]
fn counts_follow_the_formulas() {
    for n in GRANULARITIES {
        for (with_bottom, patches) in [(true, 32usize), (false, 28)] {
            let m = teapot(n, with_bottom);
            let side = n as usize + 1;
            assert_eq!(m.vertex_count(), patches * side * side);
            assert_eq!(m.triangle_count(), patches * 2 * (n as usize).pow(2));
            assert_eq!(m.patches.len(), m.vertex_count());
            assert_eq!(*m.patches.iter().max().unwrap() as usize, patches - 1);
            assert_eq!(m.surface, Some(Surface::Teapot { with_bottom }));
        }
    }
    // Granularity is clamped to 1..=MAX_TEAPOT_GRANULARITY.
    assert_eq!(teapot(0, false).triangle_count(), 28 * 2);
    let max = limits::MAX_TEAPOT_GRANULARITY as usize;
    assert_eq!(teapot(u32::MAX, false).triangle_count(), 28 * 2 * max * max);
}

#[test]
fn unit_normals_and_tangents_no_nan() {
    for n in GRANULARITIES {
        for with_bottom in [true, false] {
            let m = teapot(n, with_bottom);
            assert_well_formed(&format!("teapot({n}, {with_bottom})"), &m);
        }
    }
}

#[test]
fn no_cracks_between_patches() {
    // Seams between patches: 4 within each of the 6 rings (rim, upper body,
    // lower body, bottom, knob, lid), 4 between rim and upper body, upper
    // and lower body, lower body and bottom, knob and lid; 6 in the handle
    // and 6 in the spout: 52 seams, 104 patch edges. The apex and the bottom
    // centre add 4 collapsed edges each (all one point). Without the bottom:
    // 44 seams and the apex.
    for n in GRANULARITIES {
        // At N = 1 an edge is only its two corners, and the open ends of
        // the handle's and spout's half-tubes (8 edges) have the same two
        // corners as the other half's.
        let coarse = if n == 1 { 8 } else { 0 };
        let (shared, near_miss) = shared_edges(&teapot(n, true), n);
        assert_eq!(shared, 104 + 8 + coarse, "N = {n}");
        assert_eq!(near_miss, 0.0, "N = {n}: a vertex misses its neighbour by {near_miss}");
        let (shared, near_miss) = shared_edges(&teapot(n, false), n);
        assert_eq!(shared, 88 + 4 + coarse, "N = {n}, no bottom");
        assert_eq!(near_miss, 0.0, "N = {n}, no bottom");
    }
}

#[test]
fn winding_agrees_with_the_surface() {
    for n in GRANULARITIES {
        let m = teapot(n, true);
        let s = m.surface.unwrap();
        let degenerate = for_each_face_normal(&m, |[a, b, c], g| {
            // The exact normal at the triangle's parametric centre.
            let uv = [a, b, c].map(|i| m.tex_coords[i as usize]);
            let centre = (uv[0] + uv[1] + uv[2]) / 3.0;
            let exact = s.normal_at(m.positions[a as usize], centre, m.patches[a as usize]);
            assert!(g.dot(exact) > 0.4, "N = {n}: triangle {a} {b} {c}");
        });
        // Degenerate triangles: one per quad along the apex and the bottom
        // centre; at N = 1 also the spout's lip, whose four corners are
        // collinear.
        let expected = 8 * n as usize + if n == 1 { 4 } else { 0 };
        assert_eq!(degenerate, expected, "N = {n}");
    }
}

#[test]
fn winding_agrees_with_vertex_normals() {
    // From N = 8 on, every triangle's geometric normal has a positive dot
    // product with each of its three vertex normals. Coarser tessellations
    // have exceptions where one triangle spans more than a right angle of the
    // surface (the spout's rolled lip, patches 18 and 19, up to N = 5; the
    // rim, handle, spout and knob at N = 1 and 2); their winding is still
    // right (see winding_agrees_with_the_surface).
    for n in [8, 16, 64] {
        let (bad, _) = winding_disagreements(&teapot(n, true));
        assert_eq!(bad, 0, "N = {n}");
    }
    let (bad, _) = winding_disagreements(&teapot(5, true));
    assert!(bad <= 3, "N = 5: {bad}");
}

#[test]
fn normals_point_outward() {
    let m = teapot(16, true);
    for (((p, normal), patch), uv) in m.positions.iter().zip(&m.normals).zip(&m.patches).zip(&m.tex_coords) {
        let radial = Vec3::new(p.x, 0.0, p.z).normalize_or_zero();
        let v = uv.y;
        let ok = match patch {
            // The rim's top, the lid and the bottom face up or down (the
            // rim curls inward at its inner edge, the lid's and the bottom's
            // outer edges turn vertical); the body faces away from the axis.
            0..=3 if (0.25..=0.75).contains(&v) => normal.y > 0.0,
            24..=27 if v < 0.8 => normal.y > 0.0,
            28..=31 if v < 0.8 => normal.y < 0.0,
            4..=11 => normal.dot(radial) > 0.0,
            // Handle and spout are tubes along x with their seams in z = 0;
            // away from the seams their normals point away from that plane.
            12..=17 if p.z.abs() > 0.05 => normal.z * p.z > 0.0,
            _ => true,
        };
        assert!(ok, "patch {patch} at {p} (v = {v}): {normal}");
    }
}

#[test]
fn mesh_normals_are_the_exact_patch_normals() {
    for n in [3, 16] {
        let m = teapot(n, true);
        let surface = m.surface.unwrap();
        for v in 0..m.vertex_count() {
            let exact = surface.normal_at(m.positions[v], m.tex_coords[v], m.patches[v]);
            let d = (exact - m.normals[v]).length();
            assert!(d < 1e-5, "N = {n} vertex {v}: {} vs {exact}", m.normals[v]);
        }
    }
}

#[test]
fn apex_and_bottom_centre_normals_are_vertical() {
    for n in GRANULARITIES {
        let m = teapot(n, true);
        let top = m.bounds().max.y;
        let bottom = m.bounds().min.y;
        let mut apex = 0;
        let mut centre = 0;
        for (p, normal) in m.positions.iter().zip(&m.normals) {
            if p.x == 0.0 && p.z == 0.0 && p.y == top {
                assert!((*normal - Vec3::Y).length() < 1e-6, "apex {normal}");
                apex += 1;
            }
            if p.x == 0.0 && p.z == 0.0 && p.y == bottom {
                assert!((*normal - Vec3::NEG_Y).length() < 1e-6, "bottom {normal}");
                centre += 1;
            }
        }
        // The apex row of each of the 4 knob patches, and the bottom's centre.
        assert_eq!((apex, centre), (4 * (n as usize + 1), 4 * (n as usize + 1)));
    }
}

#[test]
fn exact_normals_between_vertices_are_smooth() {
    // At parameters no vertex has, the exact normal is close to the mesh
    // normals nearby (the patches are smooth) and unit length.
    let m = teapot(32, true);
    let s = m.surface.unwrap();
    for patch in 0..32 {
        for (u, v) in [(0.01, 0.01), (0.5, 0.5), (0.99, 0.37), (0.25, 1e-6)] {
            let exact = s.normal_at(Vec3::ZERO, Vec2::new(u, v), patch);
            assert!((exact.length() - 1.0).abs() < 1e-6);
            let base = patch as usize * 33 * 33;
            let (i, j) = ((u * 32.0).round() as usize, (v * 32.0).round() as usize);
            let near = m.normals[base + j * 33 + i];
            assert!(exact.dot(near) > 0.95, "patch {patch} ({u}, {v}): {exact} vs {near}");
        }
    }
}
