//! Primitives with their neighbours, as a geometry shader that takes
//! `triangles_adjacency` or `lines_adjacency` reads them (OpenGL 4.6
//! §10.1.12–13): [`with_adjacency`] finds each triangle's three neighbours
//! (glman's `ObjAdj`), [`lines_adjacency`] makes glman's `LinesAdjacency`.
//!
//! A triangle `(a, b, c)` becomes six indices `(a, n_ab, b, n_bc, c, n_ca)`:
//! the triangle at 0, 2 and 4, and at 1, 3 and 5 the vertex opposite the
//! edge in the neighbour across it. Neighbours are found by position, not
//! index (to a millionth of the mesh's size), so a mesh whose vertices are split at seams (a sphere's, an OBJ
//! file's with per-face normals or texture coordinates) is still closed.
//! OpenGL leaves the rest to the application; shadelab's rules:
//! - at a boundary edge (no neighbour) the adjacent vertex is the
//!   triangle's own opposite vertex, so the "neighbour" is the triangle
//!   itself seen from behind (a silhouette shader then outlines the
//!   boundary, as an open mesh's edge is one);
//! - a triangle with two corners at one place covers nothing: it is no
//!   one's neighbour and takes its own opposite vertices;
//! - at a non-manifold edge (three or more triangles) each triangle takes
//!   the first other triangle along the edge, and [`Adjacency::non_manifold_edges`]
//!   counts such edges so the caller can say so.

use std::collections::HashMap;

use glam::Vec3;

use crate::Mesh;

/// A position on [`with_adjacency`]'s grid.
type Cell = [i64; 3];

/// What [`with_adjacency`] found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Adjacency {
    /// Edges with one triangle.
    pub boundary_edges: usize,
    /// Edges with three or more triangles.
    pub non_manifold_edges: usize,
}

/// `mesh` with [`Mesh::triangles_adjacency`] filled, and what was found.
pub fn with_adjacency(mut mesh: Mesh) -> (Mesh, Adjacency) {
    // Positions on a grid of a millionth of the mesh's size: a seam's two
    // copies of a vertex, computed apart (sin 2π ≠ 0, −0 ≠ +0), are one.
    let bounds = mesh.bounds();
    let cell = ((bounds.max - bounds.min).max_element() * 1e-6).max(f32::MIN_POSITIVE);
    let key = |i: u32| {
        let p = mesh.positions.get(i as usize).map_or(Vec3::splat(f32::MAX), |p| (*p - bounds.min) / cell);
        p.to_array().map(|c| c.round() as i64)
    };
    // Each edge (by its two positions, unordered): the triangles along it,
    // with the vertex each has opposite the edge.
    let mut edges: HashMap<(Cell, Cell), Vec<(usize, u32)>> = HashMap::new();
    let edge_key = |a: u32, b: u32| {
        let (ka, kb) = (key(a), key(b));
        if ka <= kb { (ka, kb) } else { (kb, ka) }
    };
    let triangles: Vec<[u32; 3]> = mesh.triangles().collect();
    // A triangle with two corners at one place (a sphere's at its poles)
    // covers nothing: it is no one's neighbour, and has none.
    let degenerate = |&[a, b, c]: &[u32; 3]| key(a) == key(b) || key(b) == key(c) || key(c) == key(a);
    for (t, &[a, b, c]) in triangles.iter().enumerate().filter(|(_, t)| !degenerate(t)) {
        for (p, q, opposite) in [(a, b, c), (b, c, a), (c, a, b)] {
            edges.entry(edge_key(p, q)).or_default().push((t, opposite));
        }
    }
    let mut found = Adjacency::default();
    for along in edges.values() {
        match along.len() {
            1 => found.boundary_edges += 1,
            2 => {}
            _ => found.non_manifold_edges += 1,
        }
    }
    let mut indices = Vec::with_capacity(6 * triangles.len());
    for (t, &[a, b, c]) in triangles.iter().enumerate() {
        for (p, q, opposite) in [(a, b, c), (b, c, a), (c, a, b)] {
            let along = edges.get(&edge_key(p, q)).map_or(&[][..], |a| a.as_slice());
            let neighbour = along.iter().find(|(other, _)| *other != t).map_or(opposite, |&(_, v)| v);
            indices.extend([p, neighbour]);
        }
    }
    mesh.triangles_adjacency = indices;
    (mesh, found)
}

/// glman's `LinesAdjacency [v0] [v1] [v2] [v3] …`: each four corners one
/// `GL_LINES_ADJACENCY` primitive, the line from the second to the third
/// (drawn as that line where no geometry shader takes the neighbours).
pub fn lines_adjacency(corners: &[Vec3]) -> Mesh {
    let count = corners.len() / 4;
    let mut mesh = Mesh::with_capacity(4 * count, 0);
    mesh.tangents = None;
    for group in corners.chunks_exact(4) {
        let base = mesh.positions.len() as u32;
        let direction = (group[2] - group[1]).try_normalize().unwrap_or(Vec3::X);
        for &p in group {
            mesh.positions.push(p);
            mesh.normals.push(direction.any_orthonormal_vector());
            mesh.tex_coords.push(glam::Vec2::ZERO);
        }
        mesh.lines.extend([base + 1, base + 2]);
        mesh.lines_adjacency.extend(base..base + 4);
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{SphereTangent, cube, sphere, triangles};

    #[test]
    fn a_closed_mesh_split_at_its_seams_has_no_boundary() {
        for mesh in [sphere(1.0, 12, 8, SphereTangent::AroundAxis), cube(1.0, 1.0, 1.0)] {
            let n = mesh.triangle_count();
            let (mesh, found) = with_adjacency(mesh);
            assert_eq!(found, Adjacency::default());
            assert_eq!(mesh.triangles_adjacency.len(), 6 * n);
        }
    }

    #[test]
    fn two_triangles_sharing_an_edge_see_each_other_across_it() {
        let corners = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::X, Vec3::ONE, Vec3::Y];
        let (mesh, found) = with_adjacency(triangles(&corners));
        assert_eq!(found, Adjacency { boundary_edges: 4, non_manifold_edges: 0 });
        // Triangle 0 is (0, 1, 2): across (1, 2) lies vertex 4 (1, 1, 1);
        // its boundary edges take its own opposite vertex.
        assert_eq!(mesh.triangles_adjacency[..6], [0, 2, 1, 4, 2, 1]);
        assert_eq!(mesh.triangles_adjacency[6..], [3, 5, 4, 3, 5, 0]);
    }

    #[test]
    fn a_non_manifold_edge_is_counted() {
        let corners = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::X, Vec3::ZERO, Vec3::Z, Vec3::ZERO, Vec3::X, -Vec3::Y];
        let (_, found) = with_adjacency(triangles(&corners));
        assert_eq!(found.non_manifold_edges, 1);
    }

    #[test]
    fn lines_adjacency_draws_the_middle_segment() {
        let corners = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let mesh = lines_adjacency(&corners);
        assert_eq!(
            (mesh.lines.as_slice(), mesh.lines_adjacency.as_slice()),
            ([1, 2].as_slice(), [0, 1, 2, 3].as_slice())
        );
        mesh.validate().unwrap();
    }
}
