//! The geometry stage, emulated with compute shaders: what a translated
//! program with a geometry shader ([`crate::translate_geometry`]) gives the
//! runtime, and the interface the runtime feeds.
//!
//! wgpu has no geometry stage (nor has Metal), so a program with one runs
//! in three steps, all on the device:
//!
//! 1. [`GeometryStages::vertex`], the user's vertex shader as a compute
//!    shader, one invocation per mesh vertex: it reads the mesh's
//!    attributes from storage buffers and writes each vertex's outputs, a
//!    *record* of [`GeometryStages::vertex_slots`] vec4s (slot 0
//!    `gl_Position`, then each output the geometry shader reads).
//! 2. [`GeometryStages::geometry`], the user's geometry shader as a compute
//!    shader, one invocation per input primitive: it gathers its vertices'
//!    records into the shader's input arrays (`vN[i]`, `gl_in[i]`), runs
//!    the user's `main`, and each `EmitVertex()` writes the outputs into
//!    the primitive's own region of [`GeometryStages::max_vertices`]
//!    emitted records ([`GeometryStages::emitted_slots`] vec4s each, slot 0
//!    the position with wgpu's depth). Strips become lists as it goes: a
//!    triangle (line, point) of indices for each one the strip completes,
//!    in OpenGL's order and winding, with the provoking vertex where the
//!    device takes it. Index slots left over at the end point at emitted
//!    record 0, which the runtime fills with a position outside the clip
//!    volume, so they draw nothing.
//! 3. The program's ordinary vertex stage, generated, copies each emitted
//!    record into the fragment shader's inputs; the user's fragment shader
//!    runs as it is.
//!
//! Each primitive owns fixed regions, so the output keeps OpenGL's order
//! (primitive by primitive, vertex by vertex) whatever order the
//! invocations run in: blending and equal depths give OpenGL's image, and
//! every frame is the same. A mesh is processed in chunks of primitives
//! (the runtime picks the chunk, [`GeometryStages::bytes_per_primitive`]
//! says what one costs), so the emitted buffers stay bounded whatever the
//! mesh's size.
//!
//! # Bindings
//!
//! Group 0 is the program's, as for every program. Group 1 is the
//! emulation's: 0 the [`GeometryParams`] uniform block, 1 the vertex
//! records, 2 the input primitives' vertex indices (`u32`, [`InputPrimitive::vertices`]
//! each, OpenGL's order), 3 the emitted records, 4 the draw's index
//! buffer, and 8 + L the attribute at location L, a tightly packed array
//! of 32-bit words (`f32`, or `u32` for `aPatch`), read at
//! `offset + vertex · stride`.

use bytemuck::{Pod, Zeroable};

use crate::Stage;

/// The most vertices a geometry shader may declare (`max_vertices`):
/// NVIDIA's `GL_MAX_GEOMETRY_OUTPUT_VERTICES` (OpenGL asks for at least 256).
pub const MAX_VERTICES: u32 = 1024;

/// Workgroup size of both compute shaders (invocations along x).
pub const WORKGROUP_SIZE: u32 = 64;

/// Binding (group 1) of the [`GeometryParams`] block.
pub const PARAMS_BINDING: u32 = 0;
/// Binding (group 1) of the vertex records.
pub const RECORDS_BINDING: u32 = 1;
/// Binding (group 1) of the input primitives' indices.
pub const PRIMITIVES_BINDING: u32 = 2;
/// Binding (group 1) of the emitted records.
pub const EMITTED_BINDING: u32 = 3;
/// Binding (group 1) of the draw's indices.
pub const DRAW_INDICES_BINDING: u32 = 4;
/// Binding (group 1 of the draw) of the patch records the tessellation
/// evaluation stage reads.
pub const PATCHES_BINDING: u32 = 0;
/// Binding (group 1) of the tessellator's vertices (`uvec4`: u, v, w bits
/// and the patch) in the evaluation shader run as a compute shader, before
/// a geometry shader; its params are at 0, the vertex records it writes at
/// 1, the patch records at 3.
pub const GENERATED_BINDING: u32 = 2;
/// Binding (group 1) of the attribute at location 0; location L is at this + L.
pub const FIRST_ATTRIBUTE_BINDING: u32 = 8;

/// What a geometry shader takes: `layout(… ) in;` (or GLIB's `GeometryInput`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InputPrimitive {
    /// `points`: one vertex.
    Points,
    /// `lines`: two.
    Lines,
    /// `lines_adjacency`: four, the line's two in the middle.
    LinesAdjacency,
    /// `triangles`: three.
    Triangles,
    /// `triangles_adjacency`: six, the triangle's at 0, 2 and 4.
    TrianglesAdjacency,
}

impl InputPrimitive {
    /// The layout qualifier's word (`triangles`), or GLIB's
    /// `GeometryInput` word (`gl_triangles`, any case).
    pub fn from_name(name: &str) -> Option<InputPrimitive> {
        let name = name.to_ascii_lowercase();
        Some(match name.strip_prefix("gl_").unwrap_or(&name) {
            "points" => InputPrimitive::Points,
            "lines" => InputPrimitive::Lines,
            "lines_adjacency" => InputPrimitive::LinesAdjacency,
            "triangles" => InputPrimitive::Triangles,
            "triangles_adjacency" => InputPrimitive::TrianglesAdjacency,
            _ => return None,
        })
    }

    /// The layout qualifier's word.
    pub fn name(self) -> &'static str {
        match self {
            InputPrimitive::Points => "points",
            InputPrimitive::Lines => "lines",
            InputPrimitive::LinesAdjacency => "lines_adjacency",
            InputPrimitive::Triangles => "triangles",
            InputPrimitive::TrianglesAdjacency => "triangles_adjacency",
        }
    }

    /// The error of a draw of a shape drawn as `drawn` (`Triangles`)
    /// through a geometry shader that takes these primitives.
    pub fn mismatch(self, drawn: &str) -> String {
        let hint = match self {
            InputPrimitive::TrianglesAdjacency => " (ObjAdj loads an OBJ file's triangles with their neighbours)",
            InputPrimitive::LinesAdjacency => " (LinesAdjacency gives lines with their neighbours)",
            InputPrimitive::Points => " (PointCloud draws points)",
            _ => "",
        };
        format!(
            "the geometry shader takes {}, but the shape is drawn as {drawn}: OpenGL refuses such a draw \
             (GL_INVALID_OPERATION){hint}",
            self.name()
        )
    }

    /// Vertices per primitive (`gl_VerticesIn`, the input arrays' length).
    pub fn vertices(self) -> u32 {
        match self {
            InputPrimitive::Points => 1,
            InputPrimitive::Lines => 2,
            InputPrimitive::LinesAdjacency => 4,
            InputPrimitive::Triangles => 3,
            InputPrimitive::TrianglesAdjacency => 6,
        }
    }
}

/// What a geometry shader emits: `layout(… ) out;` (or GLIB's `GeometryOutput`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OutputPrimitive {
    /// `points`.
    Points,
    /// `line_strip`.
    LineStrip,
    /// `triangle_strip`.
    TriangleStrip,
}

impl OutputPrimitive {
    /// The layout qualifier's word (`triangle_strip`), or GLIB's
    /// `GeometryOutput` word (`gl_triangle_strip`, any case).
    pub fn from_name(name: &str) -> Option<OutputPrimitive> {
        let name = name.to_ascii_lowercase();
        Some(match name.strip_prefix("gl_").unwrap_or(&name) {
            "points" => OutputPrimitive::Points,
            "line_strip" => OutputPrimitive::LineStrip,
            "triangle_strip" => OutputPrimitive::TriangleStrip,
            _ => return None,
        })
    }

    /// The layout qualifier's word.
    pub fn name(self) -> &'static str {
        match self {
            OutputPrimitive::Points => "points",
            OutputPrimitive::LineStrip => "line_strip",
            OutputPrimitive::TriangleStrip => "triangle_strip",
        }
    }

    /// Indices one input primitive's draw region holds when it emits
    /// `max_vertices` vertices in one strip: the most it can complete.
    pub fn indices_per_primitive(self, max_vertices: u32) -> u32 {
        match self {
            OutputPrimitive::Points => max_vertices,
            OutputPrimitive::LineStrip => 2 * max_vertices.saturating_sub(1),
            OutputPrimitive::TriangleStrip => 3 * max_vertices.saturating_sub(2),
        }
    }
}

/// A program's geometry stage, as compute shaders (see the module docs).
#[derive(Debug, Clone)]
pub struct GeometryStages {
    /// The user's vertex shader: one invocation per mesh vertex.
    pub vertex: Stage,
    /// The user's geometry shader: one invocation per input primitive.
    pub geometry: Stage,
    /// What it takes.
    pub input: InputPrimitive,
    /// What it emits.
    pub output: OutputPrimitive,
    /// The most vertices one invocation emits; more are dropped, as OpenGL
    /// drops them (GLSL 4.60 §8.16).
    pub max_vertices: u32,
    /// vec4s per vertex record.
    pub vertex_slots: u32,
    /// vec4s per emitted record.
    pub emitted_slots: u32,
}

impl GeometryStages {
    /// Draw indices per input primitive.
    pub fn indices_per_primitive(&self) -> u32 {
        self.output.indices_per_primitive(self.max_vertices)
    }

    /// Bytes of emitted records and draw indices one input primitive owns.
    pub fn bytes_per_primitive(&self) -> u64 {
        u64::from(self.max_vertices) * u64::from(self.emitted_slots) * 16 + u64::from(self.indices_per_primitive()) * 4
    }
}

/// A program's tessellation stages: the vertex and control shaders as
/// compute shaders, and what the tessellator and the evaluation stage need.
#[derive(Debug, Clone)]
pub struct TessellationStages {
    /// The user's vertex shader: one invocation per mesh vertex, writing
    /// vertex records as a geometry stage's does.
    pub vertex: Stage,
    /// The user's control shader: one invocation per patch, which runs the
    /// user's `main` for each output vertex and writes the patch's record.
    pub control: Stage,
    /// The evaluation shader's domain, spacing, winding and point mode.
    pub layout: shadelab_geometry::tessellation::TessLayout,
    /// Vertices per output patch (`layout(vertices = N) out`).
    pub output_vertices: u32,
    /// vec4s per vertex record.
    pub vertex_slots: u32,
    /// vec4s per patch record: the outer levels, the inner levels, the
    /// `patch` outputs, then each output vertex's position and outputs.
    pub patch_slots: u32,
}

/// The emulation's uniform block (group 1, binding 0), std140, as
/// [`PARAMS_GLSL`] declares it.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Pod, Zeroable)]
pub struct GeometryParams {
    /// Mesh vertices (vertex-stage invocations).
    pub vertex_count: u32,
    /// Input primitives in this chunk (geometry-stage invocations).
    pub primitive_count: u32,
    /// The chunk's first primitive in the mesh.
    pub first_primitive: u32,
    /// The scene's provoking vertex: 0 the last (OpenGL's), 1 the first.
    pub provoking_first: u32,
    /// How each emitted triangle is rotated for the device: 0 not, 1 its
    /// last vertex first (`(c, a, b)`), 2 its first vertex last (`(b, c, a)`);
    /// a line is swapped when this is not 0.
    pub rotation: u32,
    /// Vertices per patch (a tessellation control shader's input).
    pub patch_vertices: u32,
    /// Padding to the next vec4.
    pub pad: [u32; 2],
    /// 32-bit words between one vertex's attribute and the next, by
    /// location (0: a constant, read at the offset for every vertex).
    pub attribute_stride: [u32; 8],
    /// Word offset of each attribute's first vertex, by location.
    pub attribute_offset: [u32; 8],
}

impl GeometryParams {
    /// The bytes to upload.
    pub fn as_bytes(&self) -> &[u8] {
        bytemuck::bytes_of(self)
    }
}

/// The GLSL of [`GeometryParams`].
pub const PARAMS_GLSL: &str = "layout(set = 1, binding = 0, std140) uniform ShadelabGeometry {
    uint vertexCount;
    uint primitiveCount;
    uint firstPrimitive;
    uint provokingFirst;
    uint rotation;
    uint patchVertices;
    uvec4 attributeStride[2];
    uvec4 attributeOffset[2];
} shadelab_geometry;
";
