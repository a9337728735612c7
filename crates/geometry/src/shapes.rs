//! The flat-faced and ruled shapes: [`cube`], [`quad`], [`cylinder`], [`cone`]
//! and [`disk`], each laid out as glman, GLUT or GLU lays it out, and the
//! [`triangles`] a GLIB file lists vertex by vertex.
//!
//! Every face carries a tangent along its texture's s direction. Round shapes
//! are built from one row along their axis: their normals do not change along
//! it, so more rows would add vertices without changing what smooth shading
//! shows. Angles are computed in `f64` and seams are exact copies.

use glam::{Vec2, Vec3};

use crate::limits::{MAX_SEGMENTS, MIN_SLICES};
use crate::mesh::{Mesh, circle, sin_cos};
use crate::surface::Surface;

/// The plane a [`quad`] lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QuadPlane {
    /// glman's `QuadXY`: normal +Z, s along +X, t along +Y.
    XY,
    /// glman's `QuadXZ`: normal +Y, s along +X, t along −Z.
    XZ,
    /// glman's `QuadYZ`: normal +X, s along −Z, t along +Y.
    YZ,
}

impl QuadPlane {
    /// The plane's (normal, s axis, t axis), with s × t = normal.
    fn frame(self) -> (Vec3, Vec3, Vec3) {
        match self {
            QuadPlane::XY => (Vec3::Z, Vec3::X, Vec3::Y),
            QuadPlane::XZ => (Vec3::Y, Vec3::X, Vec3::NEG_Z),
            QuadPlane::YZ => (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        }
    }
}

/// Appends an (nx + 1) × (ny + 1) grid spanning `origin + a s + b t` for
/// a ∈ [0, `extent_s`], b ∈ [0, `extent_t`], with texture coordinates 0–1,
/// wound counter-clockwise around `s × t`.
fn grid(mesh: &mut Mesh, origin: Vec3, s: Vec3, t: Vec3, extent: Vec2, nx: u32, ny: u32) {
    let normal = s.cross(t);
    let base = mesh.positions.len() as u32;
    for j in 0..=ny {
        for i in 0..=nx {
            let uv = Vec2::new(i as f32 / nx as f32, j as f32 / ny as f32);
            let p = origin + s * (uv.x * extent.x) + t * (uv.y * extent.y);
            mesh.push_vertex(p, normal, s, uv);
        }
    }
    mesh.push_grid(base, nx, ny);
}

/// A box `size_x` × `size_y` × `size_z` centred at the origin, with flat
/// faces: 24 vertices (4 per face, so each face has its own normal, tangent
/// and 0–1 texture square) and 12 triangles; `surface` is
/// [`Surface::Cuboid`].
pub fn cube(size_x: f32, size_y: f32, size_z: f32) -> Mesh {
    let half = Vec3::new(size_x, size_y, size_z).abs() * 0.5;
    let mut mesh = Mesh { surface: Some(Surface::Cuboid { half_extents: half }), ..Mesh::with_capacity(24, 12) };
    // (normal, s, t) per face, s × t = normal; each face as seen from outside.
    let faces = [
        (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::X, Vec3::NEG_Z),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
    ];
    for (n, s, t) in faces {
        let origin = (n - s - t) * half;
        let extent = Vec2::new((s * half).length(), (t * half).length()) * 2.0;
        grid(&mut mesh, origin, s, t, extent, 1, 1);
    }
    mesh
}

/// A square in `plane` at `offset` along the plane's normal axis, spanning
/// ±`half_size` in the other two, split into `nx` × `ny` quads (each clamped
/// to 1..=[`MAX_SEGMENTS`]): glman's `QuadXY z size [nx ny]` and its
/// siblings. The normal is +Z, +Y or +X (see [`QuadPlane`] for the texture
/// axes); (nx + 1)(ny + 1) vertices, 2 · nx · ny triangles; `surface` is
/// [`Surface::Plane`].
pub fn quad(plane: QuadPlane, offset: f32, half_size: f32, nx: u32, ny: u32) -> Mesh {
    let half = half_size.abs();
    let nx = nx.clamp(1, MAX_SEGMENTS);
    let ny = ny.clamp(1, MAX_SEGMENTS);
    let (normal, s, t) = plane.frame();
    let vertices = (nx as usize + 1) * (ny as usize + 1);
    let triangles = 2 * nx as usize * ny as usize;
    let mut mesh = Mesh { surface: Some(Surface::Plane { normal }), ..Mesh::with_capacity(vertices, triangles) };
    let origin = normal * offset - (s + t) * half;
    grid(&mut mesh, origin, s, t, Vec2::splat(2.0 * half), nx, ny);
    mesh
}

/// Appends a ring of a round side's vertices at height `z`: at each
/// (sin θ, cos θ) of `ring` the point at `radius` from the Z axis, with
/// normal `normal(sin θ, cos θ)`, the tangent around the axis and texture
/// coordinates (θ / 2π, `t`).
fn side_ring(mesh: &mut Mesh, radius: f32, z: f32, ring: &[(f32, f32)], t: f32, normal: impl Fn(f32, f32) -> Vec3) {
    let slices = ring.len() - 1;
    for (i, &(sin, cos)) in ring.iter().enumerate() {
        let uv = Vec2::new(i as f32 / slices as f32, t);
        mesh.push_vertex(Vec3::new(radius * cos, radius * sin, z), normal(sin, cos), Vec3::new(-sin, cos, 0.0), uv);
    }
}

/// Appends a disk of `radius` at height `z` facing +Z (`up`) or −Z, as a fan
/// of `slices` triangles around a centre vertex, with planar texture
/// coordinates (s along +X, t along +Y, the disk inscribed in the unit
/// square) and tangents along +X.
fn fan(mesh: &mut Mesh, radius: f32, z: f32, ring: &[(f32, f32)], up: bool) {
    let normal = if up { Vec3::Z } else { Vec3::NEG_Z };
    let centre = mesh.push_vertex(Vec3::new(0.0, 0.0, z), normal, Vec3::X, Vec2::splat(0.5));
    let slices = ring.len() - 1;
    for &(sin, cos) in &ring[..slices] {
        let uv = Vec2::new(0.5 + 0.5 * cos, 0.5 + 0.5 * sin);
        mesh.push_vertex(Vec3::new(radius * cos, radius * sin, z), normal, Vec3::X, uv);
    }
    for i in 0..slices as u32 {
        let a = centre + 1 + i;
        let b = centre + 1 + (i + 1) % slices as u32;
        if up {
            mesh.indices.extend_from_slice(&[centre, a, b]);
        } else {
            mesh.indices.extend_from_slice(&[centre, b, a]);
        }
    }
}

/// A disk of `radius` in the XY plane centred at the origin, normal +Z
/// (glman's `DiskXY`): a fan of `slices` (clamped to 3..=[`MAX_SEGMENTS`])
/// triangles, slices + 1 vertices, planar texture coordinates; `surface` is
/// [`Surface::Plane`].
pub fn disk(radius: f32, slices: u32) -> Mesh {
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let plane = Surface::Plane { normal: Vec3::Z };
    let mut mesh = Mesh { surface: Some(plane), ..Mesh::with_capacity(slices as usize + 1, slices as usize) };
    fan(&mut mesh, radius.abs(), 0.0, &circle(slices), true);
    mesh
}

/// A disk of `radius` at height `z` facing +Z, cut into `rings` rings of
/// `slices` (glman's four-number `DiskXY z radius slices rings`; its meaning
/// is inferred from the course's lens demo): ring k of `rings` at radius
/// k/rings · radius, outermost first, then the centre, fanned to the
/// innermost ring; planar texture coordinates as [`disk`]'s. With one ring at
/// z = 0 it is [`disk`] itself. `slices` is clamped to 3..=[`MAX_SEGMENTS`],
/// `rings` to 1..=[`MAX_SEGMENTS`].
pub fn disk_rings(z: f32, radius: f32, slices: u32, rings: u32) -> Mesh {
    if rings <= 1 && z == 0.0 {
        return disk(radius, slices);
    }
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let rings = rings.clamp(1, MAX_SEGMENTS);
    let radius = radius.abs();
    let plane = Surface::Plane { normal: Vec3::Z };
    let vertices = (slices as usize + 1) * rings as usize + 1;
    let mut mesh =
        Mesh { surface: Some(plane), ..Mesh::with_capacity(vertices, (2 * rings as usize - 1) * slices as usize) };
    for k in (1..=rings).rev() {
        let f = k as f32 / rings as f32;
        for &(sin, cos) in &circle(slices) {
            let uv = Vec2::new(0.5 + 0.5 * f * cos, 0.5 + 0.5 * f * sin);
            mesh.push_vertex(Vec3::new(f * radius * cos, f * radius * sin, z), Vec3::Z, Vec3::X, uv);
        }
    }
    // Rows run inward, so the grid's quads turn counter-clockwise seen from +Z.
    mesh.push_grid(0, slices, rings - 1);
    let inner = (slices + 1) * (rings - 1);
    let centre = mesh.push_vertex(Vec3::new(0.0, 0.0, z), Vec3::Z, Vec3::X, Vec2::splat(0.5));
    for i in 0..slices {
        mesh.indices.extend_from_slice(&[centre, inner + i, inner + i + 1]);
    }
    mesh
}

/// Triangles given corner by corner, three corners each (glman's
/// `Triangles [x y z] …`; a remainder of one or two corners is ignored), with
/// flat faces: each triangle has its own three vertices, all with its face
/// normal (from the winding: counter-clockwise seen from the front, as
/// OpenGL's `GL_CCW`), a tangent along its first edge, and texture
/// coordinates (0, 0). A degenerate triangle gets the normal +Z. `surface` is
/// `None`.
pub fn triangles(corners: &[Vec3]) -> Mesh {
    let count = corners.len() / 3;
    let mut mesh = Mesh::with_capacity(3 * count, count);
    for corner in corners.chunks_exact(3) {
        let (a, b, c) = (corner[0], corner[1], corner[2]);
        let normal = (b - a).cross(c - a).try_normalize().unwrap_or(Vec3::Z);
        let edge = (b - a).reject_from_normalized(normal);
        let tangent = edge.try_normalize().unwrap_or_else(|| normal.any_orthonormal_vector());
        let vertices = [a, b, c].map(|p| mesh.push_vertex(p, normal, tangent, Vec2::ZERO));
        mesh.indices.extend(vertices);
    }
    mesh
}

/// A capped cylinder of `radius` along +Z from z = 0 to z = `length`, as
/// `gluCylinder` places it (and glman's `Cylinder radius length`), closed by
/// a disk at each end as `glutSolidCylinder` closes it.
///
/// `slices` is clamped to 3..=[`MAX_SEGMENTS`]. The side has
/// 2 (slices + 1) vertices with texture coordinates (θ / 2π, z / length) and
/// tangents around the axis; each cap is a fan of its own slices + 1 vertices
/// facing −Z or +Z. In all 4 · slices + 4 vertices and 4 · slices triangles;
/// `surface` is [`Surface::Cylinder`].
pub fn cylinder(radius: f32, length: f32, slices: u32) -> Mesh {
    let (radius, length) = (radius.abs(), length.abs());
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let ring = circle(slices);
    let surface = Surface::Cylinder { radius, length };
    let mut mesh = Mesh { surface: Some(surface), ..Mesh::with_capacity(4 * slices as usize + 4, 4 * slices as usize) };
    for (t, z) in [(0.0, 0.0), (1.0, length)] {
        side_ring(&mut mesh, radius, z, &ring, t, |sin, cos| Vec3::new(cos, sin, 0.0));
    }
    // ∂P/∂θ × ∂P/∂z points outward: the side's row of quads is wound
    // counter-clockwise seen from outside.
    mesh.push_grid(0, slices, 1);
    fan(&mut mesh, radius, 0.0, &ring, false);
    fan(&mut mesh, radius, length, &ring, true);
    mesh
}

/// A cone as `glutSolidCone` builds it: base of `radius` in the XY plane at
/// z = 0, apex on the Z axis at z = `height`, with a base disk facing −Z.
///
/// `slices` is clamped to 3..=[`MAX_SEGMENTS`]. The side's normal at angle θ
/// is `normalize(h cos θ, h sin θ, r)`, the same along the whole line from
/// base to apex; the apex, where no normal exists, is one vertex per slice
/// carrying the normal at the slice's middle angle. Texture coordinates on
/// the side are (θ / 2π, z / height); tangents run around the axis. In all
/// 3 · slices + 2 vertices and 2 · slices triangles; `surface` is
/// [`Surface::Cone`].
pub fn cone(radius: f32, height: f32, slices: u32) -> Mesh {
    let (radius, height) = (radius.abs(), height.abs());
    let slices = slices.clamp(MIN_SLICES, MAX_SEGMENTS);
    let ring = circle(slices);
    let surface = Surface::Cone { radius, height };
    let mut mesh = Mesh { surface: Some(surface), ..Mesh::with_capacity(3 * slices as usize + 2, 2 * slices as usize) };
    let side_normal =
        |sin: f32, cos: f32| Vec3::new(height * cos, height * sin, radius).normalize_or(Vec3::new(cos, sin, 0.0));
    side_ring(&mut mesh, radius, 0.0, &ring, 0.0, side_normal);
    let apex = mesh.positions.len() as u32;
    for i in 0..slices {
        let (sin, cos) = sin_cos(std::f64::consts::TAU * (f64::from(i) + 0.5) / f64::from(slices));
        mesh.push_vertex(
            Vec3::new(0.0, 0.0, height),
            side_normal(sin, cos),
            Vec3::new(-sin, cos, 0.0),
            Vec2::new((i as f32 + 0.5) / slices as f32, 1.0),
        );
    }
    for i in 0..slices {
        mesh.indices.extend_from_slice(&[i, i + 1, apex + i]);
    }
    fan(&mut mesh, radius, 0.0, &ring, false);
    mesh
}

/// glman's `QuadBox n`: `n` squares parallel to XY filling the cube
/// −1…1, from z = −1 (drawn first, the farthest from glman's default eye)
/// to z = 1, each with 3D texture coordinates (s, t, p) = ((x, y, z) + 1) / 2
/// for slicing a volume texture (`sampler3D`) — the course's volume
/// rendering, which blends the slices back to front. One slice sits at
/// z = 0. Normals +Z, tangents +X; `surface` is `None`.
pub fn quad_box(n: u32) -> Mesh {
    let n = n.clamp(1, MAX_SEGMENTS);
    let mut mesh = Mesh::with_capacity(4 * n as usize, 2 * n as usize);
    for k in 0..n {
        let z = if n == 1 { 0.0 } else { -1.0 + 2.0 * k as f32 / (n - 1) as f32 };
        let base = mesh.positions.len() as u32;
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            mesh.push_vertex(Vec3::new(x, y, z), Vec3::Z, Vec3::X, Vec2::new((x + 1.0) / 2.0, (y + 1.0) / 2.0));
            mesh.tex_p.push((z + 1.0) / 2.0);
        }
        mesh.indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    mesh
}

/// glman's `PointCloud nx ny nz`: an `nx × ny × nz` lattice of points
/// filling the cube −1…1 (each count at least 1; one point on an axis sits
/// at 0), x fastest, then y, then z from −1 to 1, each point with 3D
/// texture coordinates (s, t, p) = ((x, y, z) + 1) / 2, normal +Z and
/// tangent +X, drawn as points ([`Mesh::points`]).
pub fn point_cloud(nx: u32, ny: u32, nz: u32) -> Mesh {
    let at = |i: u32, n: u32| if n <= 1 { 0.0 } else { -1.0 + 2.0 * i as f32 / (n - 1) as f32 };
    let (nx, ny, nz) = (nx.max(1), ny.max(1), nz.max(1));
    let count = nx as usize * ny as usize * nz as usize;
    let mut mesh = Mesh::with_capacity(count, 0);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                let p = Vec3::new(at(i, nx), at(j, ny), at(k, nz));
                let index = mesh.push_vertex(p, Vec3::Z, Vec3::X, Vec2::new((p.x + 1.0) / 2.0, (p.y + 1.0) / 2.0));
                mesh.tex_p.push((p.z + 1.0) / 2.0);
                mesh.points.push(index);
            }
        }
    }
    mesh
}

#[cfg(test)]
mod volume_tests {
    use super::*;

    #[test]
    fn a_quad_box_stacks_its_slices_back_to_front_with_p_from_0_to_1() {
        let mesh = quad_box(5);
        mesh.validate().unwrap();
        assert_eq!((mesh.positions.len(), mesh.triangle_count()), (20, 10));
        let z: Vec<f32> = mesh.positions.iter().step_by(4).map(|p| p.z).collect();
        assert_eq!(z, [-1.0, -0.5, 0.0, 0.5, 1.0]);
        let p: Vec<f32> = mesh.tex_p.iter().step_by(4).copied().collect();
        assert_eq!(p, [0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(&mesh.tex_coords[..4], &[Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y]);
        assert_eq!(quad_box(1).positions[0].z, 0.0);
    }

    #[test]
    fn a_point_cloud_is_a_lattice_of_points_with_3d_texture_coordinates() {
        let mesh = point_cloud(3, 2, 2);
        mesh.validate().unwrap();
        assert_eq!((mesh.points.len(), mesh.triangle_count()), (12, 0));
        assert_eq!(mesh.positions[0], Vec3::splat(-1.0));
        assert_eq!(mesh.positions[1], Vec3::new(0.0, -1.0, -1.0));
        assert_eq!(mesh.positions[11], Vec3::ONE);
        assert_eq!((mesh.tex_coords[11], mesh.tex_p[11]), (Vec2::ONE, 1.0));
        assert_eq!(point_cloud(1, 1, 1).positions, [Vec3::ZERO]);
    }
}

/// glman's `Xarrow n`: an arrow along +X from x = 0 to 1, as glman's
/// manual places it — a shaft of radius 0.02 to x = 0.8 and a head of
/// radius 0.06 from there to the tip — `slices` around its axis (glman's
/// `n`; its shape beyond the extent is *inferred*). The shaft is
/// [`cylinder`]'s and the head [`cone`]'s, turned from +Z to +X; `surface`
/// is `None`.
pub fn x_arrow(slices: u32) -> Mesh {
    const SHAFT: (f32, f32) = (0.02, 0.8);
    const HEAD_RADIUS: f32 = 0.06;
    let mut arrow = cylinder(SHAFT.0, SHAFT.1, slices);
    arrow.surface = None;
    let head = cone(HEAD_RADIUS, 1.0 - SHAFT.1, slices);
    let base = arrow.positions.len() as u32;
    arrow.positions.extend(head.positions.iter().map(|p| *p + Vec3::Z * SHAFT.1));
    arrow.normals.extend(&head.normals);
    if let (Some(t), Some(h)) = (arrow.tangents.as_mut(), &head.tangents) {
        t.extend(h);
    }
    arrow.tex_coords.extend(&head.tex_coords);
    arrow.indices.extend(head.indices.iter().map(|i| i + base));
    // Turn +Z to +X: a quarter turn about +Y, (x, y, z) → (z, y, −x).
    let turn = |v: &mut Vec3| *v = Vec3::new(v.z, v.y, -v.x);
    arrow.positions.iter_mut().chain(arrow.normals.iter_mut()).for_each(turn);
    arrow.tangents.iter_mut().flatten().for_each(turn);
    arrow
}

#[cfg(test)]
mod arrow_tests {
    use super::*;

    #[test]
    fn the_x_arrow_runs_from_0_to_1_along_x() {
        let arrow = x_arrow(16);
        arrow.validate().unwrap();
        let b = arrow.bounds();
        assert!((b.min.x - 0.0).abs() < 1e-6 && (b.max.x - 1.0).abs() < 1e-6, "{b:?}");
        assert!((b.max.y - 0.06).abs() < 1e-6 && (b.max.z - 0.06).abs() < 1e-6, "{b:?}");
        assert_eq!(arrow.triangle_count(), 4 * 16 + 2 * 16);
    }
}
