//! Meshes in GPU buffers: one vertex buffer per attribute (the mesh is a
//! struct of arrays, so each array uploads as it is) and an index buffer.
//!
//! # Provoking vertex
//!
//! OpenGL takes a flat varying from the LAST vertex of a triangle (OpenGL 2.1
//! §2.14.7, table 2.12); Vulkan, Metal and DX12, and so wgpu on them, from
//! the FIRST — but wgpu's OpenGL (ES) backend leaves OpenGL's default, the
//! last (found by the agreement test on Mesa's llvmpipe GL). When the scene's
//! convention is not the backend's, each index triple `(a, b, c)` is uploaded
//! rotated — as `(c, a, b)` to make the last vertex first, as `(b, c, a)` to
//! make the first vertex last: the same triangle with the same winding (a
//! rotation, not a swap, so front faces stay front faces). Smooth varyings
//! are unchanged by the rotation.
//!
//! # Wireframe
//!
//! The wireframe program needs each corner to know which corner it is, so
//! its mesh is de-indexed: three vertices per triangle, each with every
//! attribute copied and `aBarycentric` (location 5) set to (1,0,0), (0,1,0)
//! or (0,0,1), drawn without an index buffer.
//!
//! A wire shape drawn with the user's program is drawn as OpenGL draws a
//! line primitive through the user's shaders (`GL_LINES`): the mesh
//! indexed as it is, with an index buffer of line pairs, each edge of its
//! triangles once ([`Layout::Edges`]). A line's provoking vertex is its
//! second in OpenGL (§2.14.7) and its first in wgpu; a pair is swapped when
//! the conventions differ.

use glam::Vec3;
use shadelab_geometry::Mesh;
use wgpu::util::DeviceExt;

use shadelab_glsl::AttributeKind;
use shadelab_scene::ProvokingVertex;

/// What the index buffer's indices make.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Primitive {
    /// Triples (or de-indexed corners): `GL_TRIANGLES`.
    Triangles,
    /// Pairs, a wire shape with the user's program: `GL_LINES`.
    Lines,
    /// One vertex each, the mesh's points (`PointCloud`): `GL_POINTS`.
    Points,
    /// Six per triangle, its neighbours between its corners
    /// (`GL_TRIANGLES_ADJACENCY`, `ObjAdj`): a geometry stage's input only.
    TrianglesAdjacency,
    /// Four per line (`GL_LINES_ADJACENCY`, `LinesAdjacency`): a geometry
    /// stage's input only.
    LinesAdjacency,
    /// `GL_PATCHES` (`glBegin gl_patches`, `ObjPatch`, or a shape's
    /// triangles as patches of 3): a tessellation stage's input only.
    Patches,
}

/// How a mesh is laid out in its buffers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Layout {
    /// Indexed, each triple rotated as `rotation` says.
    Indexed {
        /// How the triples are rotated.
        rotation: Rotation,
    },
    /// De-indexed corners with barycentric coordinates (wireframe).
    Corners,
    /// The primitives with their neighbours, for a geometry shader that
    /// takes them ([`Primitive::TrianglesAdjacency`], [`Primitive::LinesAdjacency`]).
    Adjacency,
    /// The mesh's patches, for tessellation shaders ([`Primitive::Patches`]).
    Patches,
    /// Indexed line pairs, each triangle edge once, swapped when `rotation`
    /// is not [`Rotation::None`] (a wire shape with the user's program).
    Edges {
        /// The triangles' rotation, which says whether to swap.
        rotation: Rotation,
    },
}

/// How each index triple `(a, b, c)` is rotated (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Rotation {
    /// As it is.
    None,
    /// `(c, a, b)`: the last vertex becomes the first.
    LastFirst,
    /// `(b, c, a)`: the first vertex becomes the last.
    FirstLast,
}

impl Rotation {
    /// The rotation that makes the backend's provoking vertex the scene's.
    pub fn between(scene: ProvokingVertex, backend: ProvokingVertex) -> Rotation {
        match (scene, backend) {
            (ProvokingVertex::Last, ProvokingVertex::First) => Rotation::LastFirst,
            (ProvokingVertex::First, ProvokingVertex::Last) => Rotation::FirstLast,
            _ => Rotation::None,
        }
    }

    fn apply(self, [a, b, c]: [u32; 3]) -> [u32; 3] {
        match self {
            Rotation::None => [a, b, c],
            Rotation::LastFirst => [c, a, b],
            Rotation::FirstLast => [b, c, a],
        }
    }
}

/// A mesh's buffers on the GPU.
#[derive(Debug)]
pub(crate) struct MeshBuffers {
    positions: wgpu::Buffer,
    normals: wgpu::Buffer,
    tex_coords: Option<wgpu::Buffer>,
    tangents: Option<wgpu::Buffer>,
    colors: Option<wgpu::Buffer>,
    barycentric: Option<wgpu::Buffer>,
    patches: Option<wgpu::Buffer>,
    /// glman's `Tangent` ([`Mesh::pole_tangents`]).
    pole_tangents: wgpu::Buffer,
    /// The index buffer and its length; `None` for [`Layout::Corners`].
    pub indices: Option<(wgpu::Buffer, u32)>,
    /// What the indices make.
    pub primitive: Primitive,
    /// The mesh's triangles (drawn as their edges for [`Layout::Edges`]).
    triangles: u32,
    /// Vertices in the buffers.
    pub vertex_count: u32,
    /// 32-bit words per position: 3, or 4 where `glVertex` gave a w.
    pub position_words: u32,
    /// Vertices per patch ([`Layout::Patches`]), else 0.
    pub patch_vertices: u32,
    /// Bytes uploaded, for reports.
    pub bytes: u64,
}

fn buffer(device: &wgpu::Device, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}

/// A mesh's vertex data in a [`Layout`], on the CPU, each attribute's
/// bytes as its buffer holds them: what [`MeshBuffers::upload`] uploads.
struct Laid {
    positions: Vec<u8>,
    position_words: u32,
    normals: Vec<u8>,
    tex_coords: Option<Vec<u8>>,
    tangents: Option<Vec<u8>>,
    colors: Option<Vec<u8>>,
    barycentric: Option<Vec<u8>>,
    patches: Option<Vec<u8>>,
    pole_tangents: Vec<u8>,
    indices: Option<Vec<u32>>,
    primitive: Primitive,
    patch_vertices: u32,
    vertex_count: u32,
}

fn bytes_of<T: bytemuck::Pod>(data: &[T]) -> Vec<u8> {
    bytemuck::cast_slice(data).to_vec()
}

impl Laid {
    /// `mesh` indexed as it is: triangles (rotated), edges, adjacency or
    /// patches, by `layout`. `valid` are its triangles whose indices are in
    /// range.
    fn indexed(mesh: &Mesh, valid: &[[u32; 3]], layout: Layout) -> Laid {
        let n = mesh.positions.len();
        let has = |len: usize| len == n && n > 0;
        let (indices, primitive) = indices(mesh, valid, layout);
        let with_w = mesh.position_w.len() == n;
        let positions = match with_w {
            true => bytes_of(
                &mesh.positions.iter().zip(&mesh.position_w).flat_map(|(p, w)| [p.x, p.y, p.z, *w]).collect::<Vec<_>>(),
            ),
            false => bytes_of(&mesh.positions),
        };
        Laid {
            positions,
            position_words: if with_w { 4 } else { 3 },
            normals: bytes_of(&mesh.normals_or_zero()),
            tex_coords: has(mesh.tex_coords.len()).then(|| bytes_of(&mesh.tex_stp())),
            tangents: mesh.tangents.as_ref().filter(|t| has(t.len())).map(|t| bytes_of(t)),
            colors: mesh.colors.as_ref().filter(|c| has(c.len())).map(|c| bytes_of(c)),
            barycentric: None,
            patches: has(mesh.patches.len()).then(|| bytes_of(&mesh.patches)),
            pole_tangents: bytes_of(&mesh.pole_tangents()),
            indices: Some(indices),
            primitive,
            patch_vertices: match primitive {
                Primitive::Patches if mesh.patch_vertices > 0 => mesh.patch_vertices,
                Primitive::Patches => 3,
                _ => 0,
            },
            vertex_count: n as u32,
        }
    }

    /// `mesh` de-indexed into the corners of its `valid` triangles, each
    /// with its barycentric coordinate (the wireframe program's).
    fn corners(mesh: &Mesh, valid: &[[u32; 3]]) -> Laid {
        let n = mesh.positions.len();
        let has = |len: usize| len == n && n > 0;
        let corners: Vec<u32> = valid.iter().flatten().copied().collect();
        fn gather<T: bytemuck::Pod>(corners: &[u32], data: &[T]) -> Vec<u8> {
            bytes_of(&corners.iter().map(|&i| data[i as usize]).collect::<Vec<T>>())
        }
        let barycentric: Vec<Vec3> = (0..corners.len()).map(|k| Vec3::AXES[k % 3]).collect();
        Laid {
            positions: gather(&corners, &mesh.positions),
            position_words: 3,
            normals: gather(&corners, &mesh.normals_or_zero()),
            tex_coords: has(mesh.tex_coords.len()).then(|| gather(&corners, &mesh.tex_stp())),
            tangents: mesh.tangents.as_ref().filter(|t| has(t.len())).map(|t| gather(&corners, t)),
            colors: mesh.colors.as_ref().filter(|c| has(c.len())).map(|c| gather(&corners, c)),
            barycentric: Some(bytes_of(&barycentric)),
            patches: has(mesh.patches.len()).then(|| gather(&corners, &mesh.patches)),
            pole_tangents: gather(&corners, &mesh.pole_tangents()),
            indices: None,
            primitive: Primitive::Triangles,
            patch_vertices: 0,
            vertex_count: corners.len() as u32,
        }
    }
}

impl MeshBuffers {
    /// Uploads `mesh` in `layout`.
    pub fn upload(device: &wgpu::Device, mesh: &Mesh, layout: Layout) -> MeshBuffers {
        let n = mesh.positions.len();
        // A triangle whose index is out of range is skipped, as the CPU
        // pipeline skips it.
        let valid: Vec<[u32; 3]> = mesh.triangles().filter(|t| t.iter().all(|&i| (i as usize) < n)).collect();
        let laid = match layout {
            Layout::Corners => Laid::corners(mesh, &valid),
            _ => Laid::indexed(mesh, &valid, layout),
        };
        // STORAGE too: a geometry stage's compute shaders read the mesh.
        let vertex = wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::STORAGE;
        let index = wgpu::BufferUsages::INDEX | wgpu::BufferUsages::STORAGE;
        let mut bytes = 0u64;
        let mut up = |label: &str, data: &[u8], usage| {
            bytes += data.len() as u64;
            buffer(device, label, data, usage)
        };
        MeshBuffers {
            positions: up("aVertex", &laid.positions, vertex),
            normals: up("aNormal", &laid.normals, vertex),
            tex_coords: laid.tex_coords.map(|t| up("aTexCoord0", &t, vertex)),
            tangents: laid.tangents.map(|t| up("aTangent", &t, vertex)),
            colors: laid.colors.map(|c| up("aColor", &c, vertex)),
            barycentric: laid.barycentric.map(|b| up("aBarycentric", &b, vertex)),
            patches: laid.patches.map(|p| up("aPatch", &p, vertex)),
            pole_tangents: up("Tangent", &laid.pole_tangents, vertex),
            indices: laid.indices.map(|i| (up("indices", bytemuck::cast_slice(&i), index), i.len() as u32)),
            primitive: laid.primitive,
            triangles: valid.len() as u32,
            vertex_count: laid.vertex_count,
            position_words: laid.position_words,
            patch_vertices: laid.patch_vertices,
            bytes,
        }
    }

    /// The per-vertex buffer of an attribute, or `None` when the mesh lacks
    /// it (the draw then feeds a constant, see [`crate::renderer`]).
    pub fn attribute(&self, kind: AttributeKind) -> Option<&wgpu::Buffer> {
        match kind {
            AttributeKind::Vertex => Some(&self.positions),
            AttributeKind::Normal => Some(&self.normals),
            AttributeKind::Color => self.colors.as_ref(),
            AttributeKind::TexCoord0 => self.tex_coords.as_ref(),
            AttributeKind::Tangent => self.tangents.as_ref(),
            AttributeKind::Barycentric => self.barycentric.as_ref(),
            AttributeKind::Patch => self.patches.as_ref(),
            AttributeKind::PoleTangent => Some(&self.pole_tangents),
        }
    }

    /// The mesh's triangles (drawn whole, or as their edges).
    pub fn triangle_count(&self) -> u32 {
        self.triangles
    }

    /// Whether a draw of it draws nothing: no triangles, lines or points.
    pub fn is_empty(&self) -> bool {
        match &self.indices {
            Some((_, n)) => *n == 0,
            None => self.vertex_count == 0,
        }
    }
}

/// The index buffer of an indexed `layout` of `mesh` (its `valid`
/// triangles) and what the indices make: a shape of lines (`Shp`; a
/// shapefile with points too draws its lines) or points (`PointCloud`),
/// else the triangles' edges ([`Layout::Edges`]) or the triangles.
fn indices(mesh: &Mesh, valid: &[[u32; 3]], layout: Layout) -> (Vec<u32>, Primitive) {
    let rotation = match layout {
        Layout::Indexed { rotation } | Layout::Edges { rotation } => rotation,
        Layout::Corners | Layout::Adjacency | Layout::Patches => Rotation::None,
    };
    let swap = rotation != Rotation::None;
    let in_range = |indices: &[u32], n: usize| indices.iter().all(|&i| (i as usize) < mesh.positions.len()) && n > 0;
    if layout == Layout::Patches {
        // A shape that is no patches: its triangles, as patches of 3.
        return match mesh.patch_vertices {
            0 => (valid.iter().flatten().copied().collect(), Primitive::Patches),
            _ if in_range(&mesh.patch_indices, mesh.patch_indices.len()) => {
                (mesh.patch_indices.clone(), Primitive::Patches)
            }
            _ => (Vec::new(), Primitive::Patches),
        };
    }
    if layout == Layout::Adjacency {
        return if in_range(&mesh.lines_adjacency, mesh.lines_adjacency.len()) {
            (mesh.lines_adjacency.clone(), Primitive::LinesAdjacency)
        } else if in_range(&mesh.triangles_adjacency, mesh.triangles_adjacency.len()) {
            (mesh.triangles_adjacency.clone(), Primitive::TrianglesAdjacency)
        } else {
            (valid.iter().flatten().copied().collect(), Primitive::Triangles)
        };
    }
    if !mesh.lines.is_empty() {
        let pairs = mesh.lines.chunks_exact(2).flat_map(|l| if swap { [l[1], l[0]] } else { [l[0], l[1]] });
        (pairs.collect(), Primitive::Lines)
    } else if !mesh.points.is_empty() {
        (mesh.points.clone(), Primitive::Points)
    } else if let Layout::Edges { .. } = layout {
        (edges(valid, swap), Primitive::Lines)
    } else {
        (valid.iter().flat_map(|&t| rotation.apply(t)).collect(), Primitive::Triangles)
    }
}

/// Each edge of `triangles` once, as index pairs in the order first met,
/// each pair swapped when `swap` (see the module docs).
fn edges(triangles: &[[u32; 3]], swap: bool) -> Vec<u32> {
    let mut seen = std::collections::HashSet::new();
    let mut pairs = Vec::new();
    for &[a, b, c] in triangles {
        for (p, q) in [(a, b), (b, c), (c, a)] {
            if p != q && seen.insert((p.min(q), p.max(q))) {
                pairs.extend(if swap { [q, p] } else { [p, q] });
            }
        }
    }
    pairs
}

/// The vertex format each attribute is uploaded in (the contract's table;
/// the shader's wider types get OpenGL's defaults for missing components,
/// e.g. `aVertex.w = 1`, as Vulkan fills them).
pub(crate) fn format(kind: AttributeKind) -> wgpu::VertexFormat {
    match kind {
        AttributeKind::Vertex
        | AttributeKind::Normal
        | AttributeKind::Tangent
        | AttributeKind::Barycentric
        | AttributeKind::PoleTangent => wgpu::VertexFormat::Float32x3,
        AttributeKind::Color => wgpu::VertexFormat::Float32x4,
        AttributeKind::TexCoord0 => wgpu::VertexFormat::Float32x3,
        AttributeKind::Patch => wgpu::VertexFormat::Uint32,
    }
}
