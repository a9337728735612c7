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

impl MeshBuffers {
    /// Uploads `mesh` in `layout`.
    pub fn upload(device: &wgpu::Device, mesh: &Mesh, layout: Layout) -> MeshBuffers {
        let n = mesh.positions.len();
        // A triangle whose index is out of range is skipped, as the CPU
        // pipeline skips it.
        let valid: Vec<[u32; 3]> = mesh.triangles().filter(|t| t.iter().all(|&i| (i as usize) < n)).collect();
        let has = |len: usize| len == n && n > 0;
        // STORAGE too: a geometry stage's compute shaders read the mesh.
        let vertex = wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::STORAGE;
        let mut bytes = 0u64;
        let mut up = |label: &str, data: &[u8], usage| {
            bytes += data.len() as u64;
            buffer(device, label, data, usage)
        };
        let triangles = valid.len() as u32;
        match layout {
            Layout::Indexed { .. } | Layout::Edges { .. } | Layout::Adjacency | Layout::Patches => {
                let (indices, primitive) = indices(mesh, &valid, layout);
                let count = indices.len() as u32;
                let with_w = mesh.position_w.len() == n;
                let positions: Vec<f32> = match with_w {
                    true => {
                        mesh.positions.iter().zip(&mesh.position_w).flat_map(|(p, w)| [p.x, p.y, p.z, *w]).collect()
                    }
                    false => bytemuck::cast_slice(&mesh.positions).to_vec(),
                };
                MeshBuffers {
                    positions: up("aVertex", bytemuck::cast_slice(&positions), vertex),
                    position_words: if with_w { 4 } else { 3 },
                    patch_vertices: match primitive {
                        Primitive::Patches if mesh.patch_vertices > 0 => mesh.patch_vertices,
                        Primitive::Patches => 3,
                        _ => 0,
                    },
                    normals: up("aNormal", bytemuck::cast_slice(&mesh.normals_or_zero()), vertex),
                    tex_coords: has(mesh.tex_coords.len())
                        .then(|| up("aTexCoord0", bytemuck::cast_slice(&mesh.tex_stp()), vertex)),
                    tangents: mesh
                        .tangents
                        .as_ref()
                        .filter(|t| has(t.len()))
                        .map(|t| up("aTangent", bytemuck::cast_slice(t), vertex)),
                    colors: mesh
                        .colors
                        .as_ref()
                        .filter(|c| has(c.len()))
                        .map(|c| up("aColor", bytemuck::cast_slice(c), vertex)),
                    barycentric: None,
                    patches: has(mesh.patches.len()).then(|| up("aPatch", bytemuck::cast_slice(&mesh.patches), vertex)),
                    pole_tangents: up("Tangent", bytemuck::cast_slice(&mesh.pole_tangents()), vertex),
                    indices: Some((
                        up(
                            "indices",
                            bytemuck::cast_slice(&indices),
                            wgpu::BufferUsages::INDEX | wgpu::BufferUsages::STORAGE,
                        ),
                        count,
                    )),
                    primitive,
                    triangles,
                    vertex_count: n as u32,
                    bytes,
                }
            }
            Layout::Corners => {
                let corners: Vec<u32> = valid.iter().flatten().copied().collect();
                let gather = |data: &[Vec3]| -> Vec<Vec3> { corners.iter().map(|&i| data[i as usize]).collect() };
                let normals = mesh.normals_or_zero();
                let bary: Vec<Vec3> = (0..corners.len()).map(|k| Vec3::AXES[k % 3]).collect();
                let positions = gather(&mesh.positions);
                let normals = gather(&normals);
                let tex: Option<Vec<Vec3>> = has(mesh.tex_coords.len()).then(|| gather(&mesh.tex_stp()));
                let tangents = mesh.tangents.as_ref().filter(|t| has(t.len())).map(|t| gather(t));
                let colors: Option<Vec<glam::Vec4>> = mesh
                    .colors
                    .as_ref()
                    .filter(|c| has(c.len()))
                    .map(|c| corners.iter().map(|&i| c[i as usize]).collect());
                MeshBuffers {
                    positions: up("aVertex", bytemuck::cast_slice(&positions), vertex),
                    position_words: 3,
                    patch_vertices: 0,
                    normals: up("aNormal", bytemuck::cast_slice(&normals), vertex),
                    tex_coords: tex.map(|t| up("aTexCoord0", bytemuck::cast_slice(&t), vertex)),
                    tangents: tangents.map(|t| up("aTangent", bytemuck::cast_slice(&t), vertex)),
                    colors: colors.map(|c| up("aColor", bytemuck::cast_slice(&c), vertex)),
                    barycentric: Some(up("aBarycentric", bytemuck::cast_slice(&bary), vertex)),
                    pole_tangents: up("Tangent", bytemuck::cast_slice(&gather(&mesh.pole_tangents())), vertex),
                    patches: has(mesh.patches.len()).then(|| {
                        let p: Vec<u32> = corners.iter().map(|&i| mesh.patches[i as usize]).collect();
                        up("aPatch", bytemuck::cast_slice(&p), vertex)
                    }),
                    indices: None,
                    primitive: Primitive::Triangles,
                    triangles,
                    vertex_count: corners.len() as u32,
                    bytes,
                }
            }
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
