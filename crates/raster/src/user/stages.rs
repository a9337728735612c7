//! The stages before the rasterizer that the translator makes compute
//! shaders of ([`shadelab_glsl::geometry_stage`]): the user's vertex shader once
//! per mesh vertex, then a geometry shader once per primitive, or a
//! tessellation control shader once per patch and the fixed-function
//! tessellator ([`shadelab_geometry::tessellation`]). They run here through
//! the interpreter with the very buffers the GPU renderer binds
//! (crates/gpu/src/geometry_stage.rs and tessellation.rs), so the draw that
//! follows reads the vertices the device would.
//!
//! A geometry stage's output is compacted: the emitted records its
//! triangles use, in OpenGL's order (primitive by primitive, vertex by
//! vertex), and the triangles' indices, wound and ordered for the scene's
//! provoking vertex. Only triangles reach the CPU's rasterizer: a geometry
//! shader emitting points or line strips, and tessellation into isolines
//! or points, are a [`RenderError`] naming the GPU renderer.

use naga::{ResourceBinding, ShaderStage};
use shadelab_geometry::tessellation::{TessPrimitive, tessellate};
use shadelab_glsl::Stage;
use shadelab_glsl::geometry_stage::{
    DRAW_INDICES_BINDING, EMITTED_BINDING, FIRST_ATTRIBUTE_BINDING, GENERATED_BINDING, GeometryParams, GeometryStages,
    InputPrimitive, OutputPrimitive, PARAMS_BINDING, PATCHES_BINDING, PRIMITIVES_BINDING, RECORDS_BINDING,
    TessellationStages,
};
use shadelab_interp::{Interpreter, Memory};

use super::{Feed, UserDraw, VertexInput, mesh_attribute};
use shadelab_render::RenderError;

/// The most bytes of emitted records and draw indices one chunk of
/// primitives holds (as the GPU renderer's `CHUNK_BYTES`).
const CHUNK_BYTES: u64 = 64 << 20;

/// What a program's stages before the rasterizer made of an object.
pub(crate) struct Expanded<'a> {
    /// What the draw's vertex stage reads.
    pub feed: Feed<'a>,
    /// Vertices of the draw.
    pub vertices: u32,
    /// Its triangles.
    pub indices: Vec<u32>,
}

/// The draw of `ctx`'s object through `program`'s geometry or tessellation
/// stages, or `None` when it has neither.
pub(crate) fn expand<'a>(
    program: &shadelab_glsl::ShaderProgram,
    ctx: &UserDraw<'_>,
) -> Result<Option<Expanded<'a>>, RenderError> {
    Ok(Some(match (&program.tessellation, &program.geometry) {
        (None, None) => return Ok(None),
        (None, Some(g)) => {
            let records = run_vertices(&g.vertex, g.vertex_slots, ctx)?;
            let primitives = mesh_primitives(g.input, ctx)?;
            geometry(g, records, &primitives, ctx)?
        }
        (Some(t), geometry_after) => {
            let (patches, generated) = tessellation(t, ctx)?;
            match geometry_after {
                None => Expanded {
                    vertices: generated.coords.len() as u32,
                    feed: Feed::Given {
                        attributes: vec![(0, generated.coord_input()), (1, generated.patch_input())],
                        buffers: vec![(group1(PATCHES_BINDING), patches)],
                    },
                    indices: generated.indices,
                },
                Some(g) => {
                    let records = run_evaluation(&g.vertex, g.vertex_slots, &generated, patches, ctx)?;
                    geometry(g, records, &generated.indices, ctx)?
                }
            }
        }
    }))
}

/// A binding of group 1, the emulation's.
fn group1(binding: u32) -> ResourceBinding {
    ResourceBinding { group: 1, binding }
}

/// Runs compute `stage` over `count` invocations with the read-only
/// `buffers` (group 1) beside the program's blocks, writing `memory`.
fn dispatch(
    stage: &Stage,
    buffers: &[(ResourceBinding, Vec<u8>)],
    count: u32,
    memory: &mut Memory,
    ctx: &UserDraw<'_>,
) -> Result<(), RenderError> {
    let mut all = ctx.blocks.buffers().to_vec();
    all.extend(buffers.iter().map(|(binding, bytes)| (*binding, bytes.as_slice())));
    let interp = Interpreter::new(&stage.module, ShaderStage::Compute, &all).map_err(|e| ctx.error(e.to_string()))?;
    interp
        .dispatch(count, memory, &ctx.textures)
        .map_err(|e| RenderError::Shader(stage.error_at(e.span.as_ref().map(|s| s.start), e.to_string())))
}

/// The user's vertex shader as a compute stage over the mesh's vertices:
/// the vertex records, `slots` vec4s each.
fn run_vertices(stage: &Stage, slots: u32, ctx: &UserDraw<'_>) -> Result<Vec<u8>, RenderError> {
    let vertices = ctx.cx.object().mesh.positions.len() as u32;
    let mut params = GeometryParams { vertex_count: vertices, ..Default::default() };
    let mut buffers = Vec::new();
    for var in stage.module.global_variables.iter().map(|(_, v)| v) {
        let Some(binding) = var.binding.filter(|b| b.group == 1 && b.binding >= FIRST_ATTRIBUTE_BINDING) else {
            continue;
        };
        let location = binding.binding - FIRST_ATTRIBUTE_BINDING;
        let attribute = mesh_attribute(ctx.cx.object(), location).map_err(|message| ctx.error(message))?;
        let (stride, words) = attribute_words(&attribute, vertices as usize);
        params.attribute_stride[location as usize] = stride;
        buffers.push((binding, words));
    }
    buffers.push((group1(PARAMS_BINDING), params.as_bytes().to_vec()));
    let mut memory = Memory::default();
    memory.insert(group1(RECORDS_BINDING), zeros(u64::from(vertices) * u64::from(slots) * 16));
    dispatch(stage, &buffers, vertices, &mut memory, ctx)?;
    Ok(memory.bytes(group1(RECORDS_BINDING)).unwrap_or_default().to_vec())
}

/// An attribute as the compute stage reads it: the words between one
/// vertex and the next (0: one value for all), and the words.
fn attribute_words(attribute: &VertexInput, vertices: usize) -> (u32, Vec<u8>) {
    let VertexInput::Attribute { values, components, integer } = attribute else { return (0, zeros(16)) };
    let per_vertex = values.len() == vertices && vertices > 0;
    let stride = if per_vertex { *components as u32 } else { 0 };
    let words: Vec<u8> = match integer {
        true => bytes(&values.iter().map(|v| v[0] as u32).collect::<Vec<_>>()),
        false => bytes(&values.iter().flat_map(|v| v[..*components].to_vec()).collect::<Vec<_>>()),
    };
    (stride, words)
}

/// The bytes of 32-bit words, as a buffer holds them.
fn bytes<T: bytemuck::Pod>(words: &[T]) -> Vec<u8> {
    bytemuck::cast_slice(words).to_vec()
}

/// `n` zero bytes (at least one vec4: no buffer is empty).
fn zeros(n: u64) -> Vec<u8> {
    vec![0; n.max(16) as usize]
}

/// The mesh's primitives a geometry shader taking `input` reads, as the
/// GPU renderer picks them; a shape drawn otherwise is OpenGL's error.
fn mesh_primitives(input: InputPrimitive, ctx: &UserDraw<'_>) -> Result<Vec<u32>, RenderError> {
    let mesh = &ctx.cx.object().mesh;
    let adjacency = matches!(input, InputPrimitive::LinesAdjacency | InputPrimitive::TrianglesAdjacency);
    let (drawn, indices) = match adjacency {
        true if !mesh.lines_adjacency.is_empty() => (InputPrimitive::LinesAdjacency, &mesh.lines_adjacency),
        true if !mesh.triangles_adjacency.is_empty() => (InputPrimitive::TrianglesAdjacency, &mesh.triangles_adjacency),
        _ if !adjacency && !mesh.lines.is_empty() => (InputPrimitive::Lines, &mesh.lines),
        _ if !adjacency && !mesh.points.is_empty() => (InputPrimitive::Points, &mesh.points),
        _ => (InputPrimitive::Triangles, &mesh.indices),
    };
    if drawn != input {
        let name = match drawn {
            InputPrimitive::Points => "Points",
            InputPrimitive::Lines => "Lines",
            InputPrimitive::LinesAdjacency => "LinesAdjacency",
            InputPrimitive::Triangles => "Triangles",
            InputPrimitive::TrianglesAdjacency => "TrianglesAdjacency",
        };
        return Err(ctx.error(input.mismatch(name)));
    }
    let n = mesh.positions.len() as u32;
    let per = input.vertices() as usize;
    // Primitives with a vertex out of range draw nothing.
    let valid = indices.chunks_exact(per).filter(|p| p.iter().all(|&i| i < n));
    Ok(valid.flatten().copied().collect())
}

/// The geometry shader over `primitives` (indices into `records`, its
/// vertex stage's): the emitted vertices its triangles use, compacted.
fn geometry<'a>(
    g: &GeometryStages,
    records: Vec<u8>,
    primitives: &[u32],
    ctx: &UserDraw<'_>,
) -> Result<Expanded<'a>, RenderError> {
    if g.output != OutputPrimitive::TriangleStrip {
        let message = format!(
            "the geometry shader emits {}, and the CPU renderer draws triangles only: `--renderer gpu`",
            g.output.name()
        );
        return Err(ctx.error(message));
    }
    let vertex_count = (records.len() / (16 * g.vertex_slots.max(1) as usize)) as u32;
    let count = (primitives.len() / g.input.vertices() as usize) as u32;
    let chunk = (CHUNK_BYTES / g.bytes_per_primitive().max(1)).clamp(1, u64::from(count.max(1))) as u32;
    let provoking_first = ctx.cx.scene.provoking == shadelab_scene::ProvokingVertex::First;
    let mut buffers = vec![
        (group1(RECORDS_BINDING), records),
        (group1(PRIMITIVES_BINDING), bytes(primitives)),
        (group1(PARAMS_BINDING), Vec::new()),
    ];
    let mut out = Compacted::new(g.emitted_slots);
    for first in (0..count).step_by(chunk as usize) {
        let primitive_count = chunk.min(count - first);
        let params = GeometryParams {
            vertex_count,
            primitive_count,
            first_primitive: first,
            provoking_first: u32::from(provoking_first),
            ..Default::default()
        };
        buffers[2].1 = params.as_bytes().to_vec();
        let mut memory = Memory::default();
        let emitted_bytes =
            (1 + u64::from(primitive_count) * u64::from(g.max_vertices)) * u64::from(g.emitted_slots) * 16;
        memory.insert(group1(EMITTED_BINDING), zeros(emitted_bytes));
        let index_bytes = u64::from(primitive_count) * u64::from(g.indices_per_primitive()) * 4;
        memory.insert(group1(DRAW_INDICES_BINDING), zeros(index_bytes));
        dispatch(&g.geometry, &buffers, primitive_count, &mut memory, ctx)?;
        out.add(&memory);
    }
    Ok(out.finish())
}

/// A geometry stage's triangles and the emitted records they use.
struct Compacted {
    slots: usize,
    /// The used records' slots, vertex by vertex.
    records: Vec<[f32; 4]>,
    indices: Vec<u32>,
}

impl Compacted {
    fn new(slots: u32) -> Compacted {
        Compacted { slots: slots as usize, records: Vec::new(), indices: Vec::new() }
    }

    /// Adds one chunk's triangles: those of indices not 0 (record 0 is
    /// where the unused slots point).
    fn add(&mut self, memory: &Memory) {
        let words = |binding| -> Vec<u32> {
            let bytes = memory.bytes(group1(binding)).unwrap_or_default();
            bytes.chunks_exact(4).map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]])).collect()
        };
        let (emitted, indices) = (words(EMITTED_BINDING), words(DRAW_INDICES_BINDING));
        let mut placed: std::collections::HashMap<u32, u32> = std::collections::HashMap::new();
        for triangle in indices.chunks_exact(3).filter(|t| t.iter().all(|&i| i != 0)) {
            for &e in triangle {
                let next = (self.records.len() / self.slots) as u32;
                let index = *placed.entry(e).or_insert_with(|| {
                    let start = e as usize * self.slots * 4;
                    for s in 0..self.slots {
                        let w = |k: usize| f32::from_bits(emitted.get(start + 4 * s + k).copied().unwrap_or(0));
                        self.records.push([w(0), w(1), w(2), w(3)]);
                    }
                    next
                });
                self.indices.push(index);
            }
        }
    }

    /// The draw: slot k of each record at location k.
    fn finish<'a>(self) -> Expanded<'a> {
        let vertices = (self.records.len() / self.slots.max(1)) as u32;
        let attributes = (0..self.slots)
            .map(|k| {
                let values = self.records.iter().skip(k).step_by(self.slots).copied().collect();
                (k as u32, VertexInput::Attribute { values, components: 4, integer: false })
            })
            .collect();
        Expanded { feed: Feed::Given { attributes, buffers: Vec::new() }, vertices, indices: self.indices }
    }
}

/// What the tessellator made of every patch.
struct Generated {
    /// `gl_TessCoord` of each vertex.
    coords: Vec<[f32; 3]>,
    /// Each vertex's patch.
    patches: Vec<u32>,
    /// The triangles.
    indices: Vec<u32>,
}

impl Generated {
    /// `gl_TessCoord`, the evaluation stage's input at location 0.
    fn coord_input(&self) -> VertexInput {
        let values = self.coords.iter().map(|c| [c[0], c[1], c[2], 0.0]).collect();
        VertexInput::Attribute { values, components: 3, integer: false }
    }

    /// The patch, the evaluation stage's input at location 1.
    fn patch_input(&self) -> VertexInput {
        let values = self.patches.iter().map(|&p| [p as f32, 0.0, 0.0, 0.0]).collect();
        VertexInput::Attribute { values, components: 1, integer: true }
    }
}

/// The vertex and control stages over the mesh's patches, and the
/// tessellator at each patch's levels: the patch records and what the
/// tessellator made.
fn tessellation(t: &TessellationStages, ctx: &UserDraw<'_>) -> Result<(Vec<u8>, Generated), RenderError> {
    let records = run_vertices(&t.vertex, t.vertex_slots, ctx)?;
    let mesh = &ctx.cx.object().mesh;
    let (per_patch, indices) = match mesh.patch_vertices {
        // A shape that is no patches: its triangles, as patches of 3.
        0 => (3, &mesh.indices),
        n => (n, &mesh.patch_indices),
    };
    let n = mesh.positions.len() as u32;
    let indices: Vec<u32> = match indices.iter().all(|&i| i < n) {
        true => indices.clone(),
        false => Vec::new(),
    };
    let patch_count = indices.len() as u32 / per_patch;
    let params = GeometryParams {
        vertex_count: n,
        primitive_count: patch_count,
        patch_vertices: per_patch,
        ..Default::default()
    };
    let buffers = [
        (group1(PARAMS_BINDING), params.as_bytes().to_vec()),
        (group1(RECORDS_BINDING), records),
        (group1(PRIMITIVES_BINDING), bytes(&indices)),
    ];
    let mut memory = Memory::default();
    memory.insert(group1(EMITTED_BINDING), zeros(u64::from(patch_count) * u64::from(t.patch_slots) * 16));
    dispatch(&t.control, &buffers, patch_count, &mut memory, ctx)?;
    let patches = memory.bytes(group1(EMITTED_BINDING)).unwrap_or_default().to_vec();
    let words: Vec<f32> = patches.chunks_exact(4).map(|w| f32::from_le_bytes([w[0], w[1], w[2], w[3]])).collect();
    let mut generated = Generated { coords: Vec::new(), patches: Vec::new(), indices: Vec::new() };
    for patch in 0..patch_count as usize {
        let l = &words[patch * t.patch_slots as usize * 4..][..6];
        let cut = tessellate(&t.layout, [l[0], l[1], l[2], l[3]], [l[4], l[5]]);
        if cut.primitive != TessPrimitive::Triangles && !cut.indices.is_empty() {
            let message = "the tessellation makes isolines or points, and the CPU renderer draws triangles only: \
                           `--renderer gpu`";
            return Err(ctx.error(message));
        }
        let base = generated.coords.len() as u32;
        generated.indices.extend(cut.indices.iter().map(|i| base + i));
        generated.patches.extend(std::iter::repeat_n(patch as u32, cut.coords.len()));
        generated.coords.extend(cut.coords);
    }
    Ok((patches, generated))
}

/// The evaluation shader as a compute stage over the tessellator's
/// vertices (before a geometry shader): their vertex records.
fn run_evaluation(
    stage: &Stage,
    slots: u32,
    generated: &Generated,
    patches: Vec<u8>,
    ctx: &UserDraw<'_>,
) -> Result<Vec<u8>, RenderError> {
    let vertices = generated.coords.len() as u32;
    let words: Vec<u32> = (generated.coords.iter().zip(&generated.patches))
        .flat_map(|(c, &p)| [c[0].to_bits(), c[1].to_bits(), c[2].to_bits(), p])
        .collect();
    let params = GeometryParams { vertex_count: vertices, ..Default::default() };
    let buffers = [
        (group1(PARAMS_BINDING), params.as_bytes().to_vec()),
        (group1(GENERATED_BINDING), bytes(&words)),
        (group1(EMITTED_BINDING), patches),
    ];
    let mut memory = Memory::default();
    memory.insert(group1(RECORDS_BINDING), zeros(u64::from(vertices) * u64::from(slots) * 16));
    dispatch(stage, &buffers, vertices, &mut memory, ctx)?;
    Ok(memory.bytes(group1(RECORDS_BINDING)).unwrap_or_default().to_vec())
}
