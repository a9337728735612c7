//! [`Mesh`], the indexed triangle list every generator returns, its
//! bounding box [`Aabb`], and what the generators build meshes with: an
//! empty mesh of the right capacity ([`Mesh::with_capacity`]), a vertex at a
//! time, the triangles of a grid of quads, and the points of a circle.
//!
//! A mesh is a struct of arrays (one entry per vertex in each) rather than an
//! array of vertex structs: renderers upload the arrays as separate vertex
//! attributes (`aVertex`, `aNormal`, `aTexCoord0`, `aTangent`, `aColor`), and
//! optional attributes cost nothing when absent.

use std::f64::consts::TAU;
use std::io::{self, Write};

use glam::{Vec2, Vec3, Vec4};

use crate::error::GeometryError;
use crate::surface::Surface;

/// An indexed triangle mesh with per-vertex attributes.
///
/// Every per-vertex array has [`Mesh::vertex_count`] entries (`tangents`,
/// `colors` when present; `patches` when not empty). Triangles are wound
/// counter-clockwise seen from outside, i.e. from the side the normals point
/// to: OpenGL's default front face.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Object-space positions (GLSL `aVertex`).
    pub positions: Vec<Vec3>,
    /// Unit normals, one per vertex (`aNormal`).
    pub normals: Vec<Vec3>,
    /// Unit tangents perpendicular to the normal (`aTangent`), where the shape
    /// defines a direction (the sphere's latitude or longitude, a hair strand,
    /// the teapot's ∂P/∂u, the texture's s direction for OBJ files).
    pub tangents: Option<Vec<Vec3>>,
    /// Texture coordinates (`aTexCoord0`), zeros if the shape has none. For the
    /// teapot these are the (u, v) Bézier parameters within each patch.
    pub tex_coords: Vec<Vec2>,
    /// Optional per-vertex colours (`aColor`).
    pub colors: Option<Vec<Vec4>>,
    /// Triangle list: three indices per triangle.
    pub indices: Vec<u32>,
    /// The exact surface this mesh samples, for exact shading.
    pub surface: Option<Surface>,
    /// Per-vertex Bézier patch number (0–31) for the teapot, empty otherwise;
    /// with `tex_coords` it lets [`Surface::normal_at`] evaluate the patch.
    pub patches: Vec<u32>,
    /// The third texture coordinate p (`gl_MultiTexCoord0.p`) per vertex,
    /// for the shapes made for 3D textures (glman's `QuadBox`,
    /// `PointCloud`); empty otherwise (p = 0).
    pub tex_p: Vec<f32>,
    /// Vertices drawn as points (`GL_POINTS`, glman's `PointCloud`), one
    /// index each; a mesh of points has no triangles.
    pub points: Vec<u32>,
    /// Line segments (`GL_LINES`, glman's `Shp` outlines), two indices each.
    pub lines: Vec<u32>,
    /// Triangles with their neighbours (`GL_TRIANGLES_ADJACENCY`, glman's
    /// `ObjAdj`), six indices each, for a geometry shader; empty otherwise
    /// (see [`crate::with_adjacency`]).
    pub triangles_adjacency: Vec<u32>,
    /// Lines with their neighbours (`GL_LINES_ADJACENCY`, glman's
    /// `LinesAdjacency`), four indices each; the line itself is indices 1
    /// and 2, also in `lines`.
    pub lines_adjacency: Vec<u32>,
    /// Vertices per tessellation patch (`GL_PATCHES`, glman's
    /// `NumPatchVertices`); 0 when the mesh is no patches.
    pub patch_vertices: u32,
    /// The patches, `patch_vertices` indices each (`glBegin gl_patches`,
    /// `ObjPatch`).
    pub patch_indices: Vec<u32>,
    /// Each vertex's w (`glVertex x y z w`: shaders read it as data); empty
    /// for w = 1 everywhere.
    pub position_w: Vec<f32>,
}

/// An axis-aligned bounding box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// The smallest coordinates.
    pub min: Vec3,
    /// The largest coordinates.
    pub max: Vec3,
}

impl Aabb {
    /// The smallest box containing all `points`; a box of zero size at the
    /// origin when there are none.
    pub fn from_points(points: &[Vec3]) -> Aabb {
        let Some(&first) = points.first() else {
            return Aabb { min: Vec3::ZERO, max: Vec3::ZERO };
        };
        let (min, max) = points.iter().fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        Aabb { min, max }
    }

    /// The centre of the box.
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// The box's extent along each axis (`max - min`).
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }
}

/// How far a unit vector's length may be from 1 in [`Mesh::validate`].
const UNIT_TOLERANCE: f32 = 1e-3;

/// [`Mesh::write_obj`] hands its text to the writer in chunks of this size.
const OBJ_CHUNK: usize = 1 << 16;

impl Mesh {
    /// The mesh's normals, or zeros when it has none (a malformed mesh).
    pub fn normals_or_zero(&self) -> Vec<Vec3> {
        if self.normals.len() == self.positions.len() {
            self.normals.clone()
        } else {
            vec![Vec3::ZERO; self.positions.len()]
        }
    }

    /// glman's `Tangent` attribute: on its sphere the tangent toward the north
    /// pole (+Y); here, on every mesh, the direction in the surface most nearly
    /// +Y, `normalize(Y − (Y·N) N)`, which on the sphere is exactly that
    /// (∂P/∂φ). Where the normal is ±Y (the poles, a flat floor) the mesh's own
    /// tangent, or +X.
    pub fn pole_tangents(&self) -> Vec<Vec3> {
        let normals = self.normals_or_zero();
        let fallback = |i: usize| self.tangents.as_ref().and_then(|t| t.get(i).copied()).unwrap_or(Vec3::X);
        normals
            .iter()
            .enumerate()
            .map(|(i, n)| (Vec3::Y - Vec3::Y.dot(*n) * *n).try_normalize().unwrap_or_else(|| fallback(i)))
            .collect()
    }

    /// The texture coordinates as `aTexCoord0` is uploaded: (s, t, p), p from
    /// [`Mesh::tex_p`] or 0 (OpenGL's default for a missing component; q is 1).
    pub fn tex_stp(&self) -> Vec<Vec3> {
        let p = |i: usize| self.tex_p.get(i).copied().unwrap_or(0.0);
        self.tex_coords.iter().enumerate().map(|(i, st)| st.extend(p(i))).collect()
    }

    /// An empty mesh with room for `vertices` vertices and `triangles`
    /// triangles, as the generators start one: with tangents (empty), no
    /// colours, no surface and no patch numbers.
    pub fn with_capacity(vertices: usize, triangles: usize) -> Mesh {
        Mesh {
            positions: Vec::with_capacity(vertices),
            normals: Vec::with_capacity(vertices),
            tangents: Some(Vec::with_capacity(vertices)),
            tex_coords: Vec::with_capacity(vertices),
            colors: None,
            indices: Vec::with_capacity(3 * triangles),
            surface: None,
            patches: Vec::new(),
            tex_p: Vec::new(),
            points: Vec::new(),
            lines: Vec::new(),
            triangles_adjacency: Vec::new(),
            lines_adjacency: Vec::new(),
            patch_vertices: 0,
            patch_indices: Vec::new(),
            position_w: Vec::new(),
        }
    }

    /// Appends one vertex and returns its index; a mesh without tangents
    /// drops `tangent`.
    pub(crate) fn push_vertex(&mut self, position: Vec3, normal: Vec3, tangent: Vec3, uv: Vec2) -> u32 {
        let index = self.positions.len() as u32;
        self.positions.push(position);
        self.normals.push(normal);
        if let Some(t) = self.tangents.as_mut() {
            t.push(tangent);
        }
        self.tex_coords.push(uv);
        index
    }

    /// Appends the triangles of the `nx` × `ny` quads of [`grid_quads`],
    /// each quad [a, b, c, d] as (a, b, c) and (a, c, d): counter-clockwise
    /// around s × t, where s runs along a row and t from row to row.
    pub(crate) fn push_grid(&mut self, base: u32, nx: u32, ny: u32) {
        for (_, [a, b, c, d]) in grid_quads(base, nx, ny) {
            self.indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The triangles as index triples.
    pub fn triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        self.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]])
    }

    /// The bounding box of the positions (zero-sized at the origin for an
    /// empty mesh).
    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(&self.positions)
    }

    /// Checks that the mesh is consistent: every per-vertex array has one
    /// entry per vertex, the index count is a multiple of three, every index
    /// is in range, every number is finite, normals and tangents are unit
    /// length (within 10⁻³) and tangents perpendicular to normals (within
    /// 10⁻³), and teapot patch numbers are below 32.
    pub fn validate(&self) -> Result<(), GeometryError> {
        let fail = |reason: String| Err(GeometryError::InvalidMesh { reason });
        let n = self.vertex_count();
        let check_len = |name: &str, len: usize| {
            if len == n { Ok(()) } else { fail(format!("{len} {name} for {n} vertices")) }
        };
        check_len("normals", self.normals.len())?;
        check_len("texture coordinates", self.tex_coords.len())?;
        if let Some(t) = &self.tangents {
            check_len("tangents", t.len())?;
        }
        if let Some(c) = &self.colors {
            check_len("colours", c.len())?;
        }
        if !self.patches.is_empty() {
            check_len("patch numbers", self.patches.len())?;
        }
        if !self.tex_p.is_empty() {
            check_len("p texture coordinates", self.tex_p.len())?;
        }
        if let Some(i) = self.points.iter().chain(&self.lines).find(|&&i| i as usize >= n) {
            return fail(format!("point or line index {i} out of range ({n} vertices)"));
        }
        if !self.lines.len().is_multiple_of(2) {
            return fail(format!("{} line indices is not a whole number of segments", self.lines.len()));
        }
        if !self.indices.chunks_exact(3).remainder().is_empty() {
            return fail(format!("{} indices is not a whole number of triangles", self.indices.len()));
        }
        if let Some(i) = self.indices.iter().find(|&&i| i as usize >= n) {
            return fail(format!("index {i} out of range ({n} vertices)"));
        }
        if let Some(v) = self.positions.iter().position(|p| !p.is_finite()) {
            return fail(format!("vertex {v} has a non-finite position"));
        }
        if let Some(v) = self.tex_coords.iter().position(|t| !t.is_finite()) {
            return fail(format!("vertex {v} has non-finite texture coordinates"));
        }
        if let Some(v) = self.normals.iter().position(|m| !is_unit(*m)) {
            return fail(format!(
                "vertex {v} has a normal of length {} ({:?})",
                self.normals[v].length(),
                self.normals[v]
            ));
        }
        if let Some(t) = &self.tangents {
            if let Some(v) = t.iter().position(|t| !is_unit(*t)) {
                return fail(format!("vertex {v} has a tangent of length {}", t[v].length()));
            }
            if let Some(v) = (0..n).find(|&v| t[v].dot(self.normals[v]).abs() > UNIT_TOLERANCE) {
                return fail(format!(
                    "vertex {v}'s tangent is not perpendicular to its normal (cosine {})",
                    t[v].dot(self.normals[v])
                ));
            }
        }
        let bad_colour = (self.colors.as_ref()).and_then(|c| c.iter().position(|c| !c.is_finite()));
        if let Some(v) = bad_colour {
            return fail(format!("vertex {v} has a non-finite colour"));
        }
        if let Some(&p) = self.patches.iter().find(|&&p| p as usize >= crate::TEAPOT_PATCH_COUNT) {
            return fail(format!("patch number {p} out of range"));
        }
        Ok(())
    }

    /// Writes the mesh as a Wavefront OBJ file: one `v` (with `r g b` when the
    /// mesh has colours; alpha is not written), `vt` and `vn` line per vertex
    /// and one `f a/a/a b/b/b c/c/c` line per triangle. Numbers are written so
    /// that [`crate::parse_obj`] reads back the very same `f32` values.
    /// Tangents, the surface and patch numbers are not written.
    pub fn write_obj(&self, w: &mut impl Write) -> io::Result<()> {
        use std::fmt::Write as _;
        let mut buf = String::with_capacity(OBJ_CHUNK + 256);
        // Formatting into a String cannot fail.
        let _ = writeln!(
            buf,
            "# shadelab-geometry mesh: {} vertices, {} triangles",
            self.vertex_count(),
            self.triangle_count()
        );
        for (v, p) in self.positions.iter().enumerate() {
            let _ = write!(buf, "v {} {} {}", p.x, p.y, p.z);
            if let Some(c) = self.colors.as_ref().and_then(|c| c.get(v)) {
                let _ = write!(buf, " {} {} {}", c.x, c.y, c.z);
            }
            buf.push('\n');
            flush(&mut buf, w, false)?;
        }
        for t in &self.tex_coords {
            let _ = writeln!(buf, "vt {} {}", t.x, t.y);
            flush(&mut buf, w, false)?;
        }
        for m in &self.normals {
            let _ = writeln!(buf, "vn {} {} {}", m.x, m.y, m.z);
            flush(&mut buf, w, false)?;
        }
        let has_uv = self.tex_coords.len() == self.vertex_count();
        let has_normals = self.normals.len() == self.vertex_count();
        for tri in self.triangles() {
            buf.push('f');
            for i in tri {
                let i = u64::from(i) + 1;
                let _ = match (has_uv, has_normals) {
                    (true, true) => write!(buf, " {i}/{i}/{i}"),
                    (true, false) => write!(buf, " {i}/{i}"),
                    (false, true) => write!(buf, " {i}//{i}"),
                    (false, false) => write!(buf, " {i}"),
                };
            }
            buf.push('\n');
            flush(&mut buf, w, false)?;
        }
        flush(&mut buf, w, true)
    }
}

/// Writes `buf` out and empties it when it is full, or always if `force`.
fn flush(buf: &mut String, w: &mut impl Write, force: bool) -> io::Result<()> {
    if force || buf.len() >= OBJ_CHUNK {
        w.write_all(buf.as_bytes())?;
        buf.clear();
    }
    Ok(())
}

/// The quads of a grid whose (nx + 1)(ny + 1) vertices start at index
/// `base`, row after row of nx + 1: for each, row by row, its row j and its
/// corners [a, b, c, d], a at column i of row j, b at column i + 1, c at
/// column i + 1 of row j + 1 and d at column i of row j + 1.
pub(crate) fn grid_quads(base: u32, nx: u32, ny: u32) -> impl Iterator<Item = (u32, [u32; 4])> {
    let row = nx + 1;
    (0..ny).flat_map(move |j| {
        (0..nx).map(move |i| {
            let a = base + j * row + i;
            (j, [a, a + 1, a + row + 1, a + row])
        })
    })
}

/// (sin θ, cos θ) for θ = `angle(k)`, k = 0..=n, computed in `f64`; entry n
/// is a copy of entry 0, so a ring of vertices closes without a crack.
pub(crate) fn ring(n: u32, angle: impl Fn(u32) -> f64) -> Vec<(f32, f32)> {
    (0..=n).map(|k| sin_cos(angle(if k == n { 0 } else { k }))).collect()
}

/// [`ring`] for θ = 2πk/n: n steps around a full turn from θ = 0.
pub(crate) fn circle(n: u32) -> Vec<(f32, f32)> {
    ring(n, |k| TAU * f64::from(k) / f64::from(n))
}

/// (sin a, cos a), computed in `f64` and rounded to `f32`.
pub(crate) fn sin_cos(a: f64) -> (f32, f32) {
    (a.sin() as f32, a.cos() as f32)
}

fn is_unit(v: Vec3) -> bool {
    v.is_finite() && (v.length() - 1.0).abs() <= UNIT_TOLERANCE
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> Mesh {
        Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            normals: vec![Vec3::Z; 3],
            tangents: Some(vec![Vec3::X; 3]),
            tex_coords: vec![Vec2::ZERO, Vec2::X, Vec2::Y],
            colors: None,
            indices: vec![0, 1, 2],
            surface: None,
            patches: Vec::new(),
            tex_p: Vec::new(),
            points: Vec::new(),
            lines: Vec::new(),
            triangles_adjacency: Vec::new(),
            lines_adjacency: Vec::new(),
            patch_vertices: 0,
            patch_indices: Vec::new(),
            position_w: Vec::new(),
        }
    }

    #[test]
    fn a_consistent_mesh_validates() {
        triangle().validate().unwrap();
    }

    #[test]
    fn validate_catches_each_inconsistency() {
        type Breakage = fn(&mut Mesh);
        let cases: Vec<(Breakage, &str)> = vec![
            (|m| m.indices[2] = 3, "index 3 out of range (3 vertices)"),
            (|m| m.indices.push(0), "not a whole number of triangles"),
            (
                |m| {
                    m.normals.pop();
                },
                "2 normals for 3 vertices",
            ),
            (|m| m.positions[1].x = f32::NAN, "non-finite position"),
            (|m| m.normals[0] = Vec3::new(0.0, 0.0, 2.0), "normal of length 2"),
            (|m| m.tangents = Some(vec![Vec3::Z; 3]), "not perpendicular"),
            (|m| m.patches = vec![0, 1, 40], "patch number 40"),
            (|m| m.colors = Some(vec![Vec4::ONE]), "1 colours for 3 vertices"),
        ];
        for (break_it, expected) in cases {
            let mut m = triangle();
            break_it(&mut m);
            let message = m.validate().unwrap_err().to_string();
            assert!(message.contains(expected), "{message:?} lacks {expected:?}");
        }
    }

    #[test]
    fn bounds_of_points_and_of_nothing() {
        let b = triangle().bounds();
        assert_eq!((b.min, b.max), (Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0)));
        assert_eq!(b.center(), Vec3::new(0.5, 0.5, 0.0));
        assert_eq!(b.size(), Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(Mesh::default().bounds().size(), Vec3::ZERO);
    }

    #[test]
    fn obj_text_lists_every_attribute() {
        let mut m = triangle();
        m.colors = Some(vec![Vec4::new(1.0, 0.5, 0.25, 1.0); 3]);
        let mut out = Vec::new();
        m.write_obj(&mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.contains("\nv 1 0 0 1 0.5 0.25\n"), "{text}");
        assert!(text.contains("\nvt 0 1\n"), "{text}");
        assert!(text.contains("\nvn 0 0 1\n"), "{text}");
        assert!(text.ends_with("\nf 1/1/1 2/2/2 3/3/3\n"), "{text}");
    }
}
