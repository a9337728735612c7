//! The geometry stage on the device: a program's compute pipelines
//! ([`GeometryPipelines`], one per program) and one object's buffers and
//! bind groups for them (`GeometryDraw`), encoded before the object's
//! draw. What the shaders do is told in [`shadelab_glsl::geometry_stage`].
//!
//! # Memory
//!
//! An object drawn through a geometry shader holds its vertex records
//! (`vertices × vertex_slots × 16` bytes, beside the mesh's own buffers of
//! the same order of size) and the buffers of one chunk of primitives: the
//! emitted records and the draw's indices, at most [`CHUNK_BYTES`] however
//! large the mesh (and never more than the device binds in one storage
//! buffer). A mesh with more primitives than a chunk holds is drawn chunk
//! by chunk: the compute pass of a chunk, then its draw, then the next.

use bytemuck::Zeroable;
use shadelab_glsl::Reflection;
use shadelab_glsl::geometry_stage::{
    DRAW_INDICES_BINDING, EMITTED_BINDING, FIRST_ATTRIBUTE_BINDING, GeometryParams, GeometryStages, InputPrimitive,
    OutputPrimitive, PARAMS_BINDING, PRIMITIVES_BINDING, RECORDS_BINDING, WORKGROUP_SIZE,
};
use shadelab_glsl::{AttributeKind, Stage};
use wgpu::util::DeviceExt;

use crate::GpuError;
use crate::attributes::{AttributeSource, constant_offset};
use crate::device::Gpu;
use crate::mesh::{MeshBuffers, Primitive};

/// The most bytes of emitted records and draw indices one object's chunk
/// of primitives holds.
pub const CHUNK_BYTES: u64 = 64 << 20;

/// A program's geometry stage on the device.
#[derive(Debug, Clone)]
pub struct GeometryPipelines {
    /// What the geometry shader takes.
    pub input: InputPrimitive,
    /// What it emits.
    pub output: OutputPrimitive,
    /// The most vertices one primitive emits.
    pub max_vertices: u32,
    vertex_slots: u32,
    emitted_slots: u32,
    vertex_pipeline: wgpu::ComputePipeline,
    geometry_pipeline: wgpu::ComputePipeline,
    vertex_group: wgpu::BindGroupLayout,
    geometry_group: wgpu::BindGroupLayout,
    /// The emitted record's vec4s as vertex attributes, slot k at location k.
    emitted_attributes: Vec<wgpu::VertexAttribute>,
}

/// A layout entry of group 1, seen by compute shaders.
pub(crate) fn entry(binding: u32, ty: wgpu::BufferBindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer { ty, has_dynamic_offset: false, min_binding_size: None },
        count: None,
    }
}

pub(crate) fn storage(read_only: bool) -> wgpu::BufferBindingType {
    wgpu::BufferBindingType::Storage { read_only }
}

/// The group-1 layout of a vertex stage run as a compute shader: the
/// params, the records it writes, and each attribute `reflection` reads.
pub(crate) fn vertex_group_layout(gpu: &Gpu, reflection: &Reflection) -> wgpu::BindGroupLayout {
    let mut entries =
        vec![entry(PARAMS_BINDING, wgpu::BufferBindingType::Uniform), entry(RECORDS_BINDING, storage(false))];
    for a in &reflection.attributes {
        entries.push(entry(FIRST_ATTRIBUTE_BINDING + a.location, storage(true)));
    }
    gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("vertex stage (compute)"),
        entries: &entries,
    })
}

/// A compute pipeline of `stage` with bind groups 0 and 1 laid out as given.
pub(crate) fn compute_pipeline(
    gpu: &Gpu,
    stage: &Stage,
    group0: &wgpu::BindGroupLayout,
    group1: &wgpu::BindGroupLayout,
    label: String,
) -> wgpu::ComputePipeline {
    let device = &gpu.device;
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(&label),
        source: wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(stage.module.clone())),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(&label),
        bind_group_layouts: &[Some(group0), Some(group1)],
        immediate_size: 0,
    });
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(&label),
        layout: Some(&layout),
        module: &module,
        entry_point: None,
        compilation_options: Default::default(),
        cache: None,
    })
}

impl GeometryPipelines {
    /// The compute pipelines of `stages`, group 0 laid out as `group0`.
    pub(crate) fn new(
        gpu: &Gpu,
        name: &str,
        stages: &GeometryStages,
        reflection: &Reflection,
        group0: &wgpu::BindGroupLayout,
        after_tessellation: bool,
    ) -> GeometryPipelines {
        // After tessellation shaders the "vertex stage" is the evaluation
        // shader, reading the tessellator's vertices and the patch records.
        let vertex_group = match after_tessellation {
            false => vertex_group_layout(gpu, reflection),
            true => gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("tessellation evaluation stage (compute)"),
                entries: &[
                    entry(PARAMS_BINDING, wgpu::BufferBindingType::Uniform),
                    entry(RECORDS_BINDING, storage(false)),
                    entry(PRIMITIVES_BINDING, storage(true)),
                    entry(EMITTED_BINDING, storage(true)),
                ],
            }),
        };
        let geometry_group = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("geometry stage (compute)"),
            entries: &[
                entry(PARAMS_BINDING, wgpu::BufferBindingType::Uniform),
                entry(RECORDS_BINDING, storage(true)),
                entry(PRIMITIVES_BINDING, storage(true)),
                entry(EMITTED_BINDING, storage(false)),
                entry(DRAW_INDICES_BINDING, storage(false)),
            ],
        });
        let pipeline = |stage: &Stage, group: &wgpu::BindGroupLayout, label: String| {
            compute_pipeline(gpu, stage, group0, group, label)
        };
        let emitted_attributes = (0..stages.emitted_slots)
            .map(|k| wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x4,
                offset: 16 * u64::from(k),
                shader_location: k,
            })
            .collect();
        GeometryPipelines {
            input: stages.input,
            output: stages.output,
            max_vertices: stages.max_vertices,
            vertex_slots: stages.vertex_slots,
            emitted_slots: stages.emitted_slots,
            vertex_pipeline: pipeline(&stages.vertex, &vertex_group, format!("{name}: vertex stage (compute)")),
            geometry_pipeline: pipeline(&stages.geometry, &geometry_group, format!("{name}: geometry stage (compute)")),
            vertex_group,
            geometry_group,
            emitted_attributes,
        }
    }

    /// The group-1 layout of its vertex (or evaluation) stage.
    pub(crate) fn vertex_group_layout(&self) -> &wgpu::BindGroupLayout {
        &self.vertex_group
    }

    /// The render pipeline's vertex buffer: its stride and attributes.
    pub(crate) fn emitted_layout(&self) -> (u64, &[wgpu::VertexAttribute]) {
        (16 * u64::from(self.emitted_slots), &self.emitted_attributes)
    }

    /// Draw indices per input primitive.
    fn indices_per_primitive(&self) -> u32 {
        self.output.indices_per_primitive(self.max_vertices)
    }

    /// What the draw's indices make.
    pub(crate) fn primitive(&self) -> Primitive {
        match self.output {
            OutputPrimitive::Points => Primitive::Points,
            OutputPrimitive::LineStrip => Primitive::Lines,
            OutputPrimitive::TriangleStrip => Primitive::Triangles,
        }
    }

    /// The mesh primitive the geometry shader's input needs.
    pub(crate) fn needs(&self) -> Primitive {
        match self.input {
            InputPrimitive::Points => Primitive::Points,
            InputPrimitive::Lines => Primitive::Lines,
            InputPrimitive::Triangles => Primitive::Triangles,
            InputPrimitive::LinesAdjacency => Primitive::LinesAdjacency,
            InputPrimitive::TrianglesAdjacency => Primitive::TrianglesAdjacency,
        }
    }

    /// Whether the shader takes primitives with their neighbours.
    pub(crate) fn takes_adjacency(&self) -> bool {
        matches!(self.input, InputPrimitive::LinesAdjacency | InputPrimitive::TrianglesAdjacency)
    }
}

/// What a vertex stage run as a compute shader reads: the mesh's
/// attributes, or the draw's constants for those it lacks.
pub(crate) struct VertexInputs<'a> {
    pub mesh: &'a MeshBuffers,
    pub attributes: &'a [(AttributeKind, AttributeSource)],
    pub constants: &'a wgpu::Buffer,
}

impl VertexInputs<'_> {
    /// Each attribute's stride and offset, in 32-bit words, into `params`.
    pub(crate) fn strides(&self, params: &mut GeometryParams) {
        for &(kind, source) in self.attributes {
            let l = kind.location() as usize;
            let words = match kind {
                AttributeKind::Vertex => self.mesh.position_words,
                _ => crate::mesh::format(kind).size() as u32 / 4,
            };
            (params.attribute_stride[l], params.attribute_offset[l]) = match source {
                AttributeSource::Mesh => (words, 0),
                AttributeSource::Constant => (0, constant_offset(kind) as u32 / 4),
            };
        }
    }

    /// The vertex stage's group 1: `params`, the `records` it writes, the attributes.
    pub(crate) fn bind_group(
        &self,
        gpu: &Gpu,
        layout: &wgpu::BindGroupLayout,
        params: &wgpu::Buffer,
        records: &wgpu::Buffer,
    ) -> wgpu::BindGroup {
        let mut entries = vec![
            wgpu::BindGroupEntry { binding: PARAMS_BINDING, resource: params.as_entire_binding() },
            wgpu::BindGroupEntry { binding: RECORDS_BINDING, resource: records.as_entire_binding() },
        ];
        for &(kind, source) in self.attributes {
            let resource = match source {
                AttributeSource::Mesh => self.mesh.attribute(kind).expect("checked when prepared"),
                AttributeSource::Constant => self.constants,
            };
            let binding = FIRST_ATTRIBUTE_BINDING + kind.location();
            entries.push(wgpu::BindGroupEntry { binding, resource: resource.as_entire_binding() });
        }
        gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("vertex stage (compute)"),
            layout,
            entries: &entries,
        })
    }
}

/// A uniform buffer holding `params`.
pub(crate) fn uniform_buffer(gpu: &Gpu, label: &str, params: &GeometryParams) -> wgpu::Buffer {
    gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: params.as_bytes(),
        usage: wgpu::BufferUsages::UNIFORM,
    })
}

/// The vertex records a geometry stage reads: the buffer its vertex (or
/// evaluation) stage writes, for `vertices` vertices.
pub(crate) struct Records {
    pub buffer: wgpu::Buffer,
    pub vertices: u32,
    pub bytes: u64,
}

impl Records {
    /// The records of `vertices` vertices for `p`, or why the device cannot hold them.
    pub(crate) fn new(gpu: &Gpu, p: &GeometryPipelines, vertices: u32) -> Result<Records, String> {
        let limits = gpu.device.limits();
        let bytes = u64::from(vertices) * u64::from(p.vertex_slots) * 16;
        let binding_limit = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
        let workgroup_limit = u64::from(limits.max_compute_workgroups_per_dimension) * u64::from(WORKGROUP_SIZE);
        if bytes > binding_limit || u64::from(vertices) > workgroup_limit {
            return Err(format!(
                "{vertices} vertices need {bytes} bytes of vertex records, more than the device binds ({binding_limit})"
            ));
        }
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("geometry: vertex records"),
            size: bytes.max(16),
            usage: wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        });
        Ok(Records { buffer, vertices, bytes })
    }
}

/// The input primitives of a geometry stage: an index buffer and how many
/// primitives it holds.
pub(crate) struct Primitives<'a> {
    pub indices: &'a wgpu::Buffer,
    pub count: u32,
}

/// One chunk of primitives: its bind group (its params) and size.
#[derive(Debug)]
struct Chunk {
    group: wgpu::BindGroup,
    primitives: u32,
}

/// One object's geometry stage: its buffers and bind groups.
#[derive(Debug)]
pub(crate) struct GeometryDraw {
    vertex_pipeline: wgpu::ComputePipeline,
    geometry_pipeline: wgpu::ComputePipeline,
    vertex_group: wgpu::BindGroup,
    vertex_workgroups: u32,
    chunks: Vec<Chunk>,
    emitted: wgpu::Buffer,
    draw_indices: wgpu::Buffer,
    indices_per_primitive: u32,
    emitted_slots: u32,
    /// Vertices per drawn primitive: 1, 2 or 3.
    pub(crate) vertices_per_primitive: usize,
    /// Bytes of the intermediate buffers (records, emitted, indices).
    pub bytes: u64,
}

/// What a [`GeometryDraw`] is made from.
pub(crate) struct GeometryInputs<'a> {
    pub pipelines: &'a GeometryPipelines,
    pub program: &'a str,
    pub mesh: &'a MeshBuffers,
    pub attributes: &'a [(AttributeKind, AttributeSource)],
    pub constants: &'a wgpu::Buffer,
    /// The scene's provoking vertex is the first.
    pub provoking_first: bool,
    /// `GeometryParams::rotation`.
    pub rotation: u32,
}

impl GeometryDraw {
    /// The buffers and bind groups that run `inputs.pipelines` over `inputs.mesh`.
    pub(crate) fn new(gpu: &Gpu, inputs: &GeometryInputs) -> Result<GeometryDraw, GpuError> {
        let p = inputs.pipelines;
        let unsupported = |message: String| GpuError::Unsupported { program: inputs.program.to_string(), message };
        let Some((primitive_indices, index_count)) = &inputs.mesh.indices else {
            return Err(unsupported("a geometry shader needs an indexed mesh".to_string()));
        };
        let needed = p.needs();
        if inputs.mesh.primitive != needed {
            return Err(unsupported(p.input.mismatch(&format!("{:?}", inputs.mesh.primitive))));
        }
        let vertices = inputs.mesh.vertex_count;
        let records = Records::new(gpu, p, vertices).map_err(unsupported)?;
        let mut params = GeometryParams { vertex_count: vertices, ..GeometryParams::zeroed() };
        let vertex = VertexInputs { mesh: inputs.mesh, attributes: inputs.attributes, constants: inputs.constants };
        vertex.strides(&mut params);
        let vertex_group = vertex.bind_group(
            gpu,
            &p.vertex_group,
            &uniform_buffer(gpu, "geometry: vertex params", &params),
            &records.buffer,
        );
        let primitives = Primitives { indices: primitive_indices, count: index_count / p.input.vertices() };
        let order = (inputs.provoking_first, inputs.rotation);
        GeometryDraw::from_parts(gpu, p, vertex_group, records, primitives, order).map_err(unsupported)
    }

    /// The geometry stage over `primitives`, whose vertices `vertex_group`'s
    /// stage writes into `records`; `order` is the scene's provoking vertex
    /// (first?) and the device's rotation (see [`GeometryParams`]).
    pub(crate) fn from_parts(
        gpu: &Gpu,
        p: &GeometryPipelines,
        vertex_group: wgpu::BindGroup,
        records: Records,
        primitives: Primitives,
        order: (bool, u32),
    ) -> Result<GeometryDraw, String> {
        let limits = gpu.device.limits();
        let binding_limit = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
        let workgroup_limit = u64::from(limits.max_compute_workgroups_per_dimension) * u64::from(WORKGROUP_SIZE);
        let per_primitive =
            u64::from(p.max_vertices) * u64::from(p.emitted_slots) * 16 + u64::from(p.indices_per_primitive()) * 4;
        let budget = CHUNK_BYTES.min(binding_limit);
        let count = primitives.count;
        let chunk = (budget / per_primitive).clamp(1, workgroup_limit).min(u64::from(count.max(1))) as u32;
        let device = &gpu.device;
        let buffer = |label: &str, size: u64, usage: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor { label: Some(label), size, usage, mapped_at_creation: false })
        };
        let storage = wgpu::BufferUsages::STORAGE;
        let emitted_bytes = (1 + u64::from(chunk) * u64::from(p.max_vertices)) * u64::from(p.emitted_slots) * 16;
        let copy = wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST;
        let emitted = buffer("geometry: emitted", emitted_bytes, storage | wgpu::BufferUsages::VERTEX | copy);
        // Record 0: outside the clip volume (w < 0), where unused indices point.
        gpu.queue.write_buffer(&emitted, 0, bytemuck::cast_slice(&[0.0f32, 0.0, 0.0, -1.0]));
        let index_bytes = (u64::from(chunk) * u64::from(p.indices_per_primitive()) * 4).max(4);
        let draw_indices = buffer("geometry: draw indices", index_bytes, storage | wgpu::BufferUsages::INDEX | copy);
        let mut params = GeometryParams {
            vertex_count: records.vertices,
            provoking_first: u32::from(order.0),
            rotation: order.1,
            ..GeometryParams::zeroed()
        };
        let chunks = (0..count.div_ceil(chunk))
            .map(|c| {
                params.first_primitive = c * chunk;
                params.primitive_count = chunk.min(count - c * chunk);
                let chunk_params = uniform_buffer(gpu, "geometry: chunk params", &params);
                fn bind(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
                    wgpu::BindGroupEntry { binding, resource: buffer.as_entire_binding() }
                }
                let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("geometry: geometry stage"),
                    layout: &p.geometry_group,
                    entries: &[
                        bind(PARAMS_BINDING, &chunk_params),
                        bind(RECORDS_BINDING, &records.buffer),
                        bind(PRIMITIVES_BINDING, primitives.indices),
                        bind(EMITTED_BINDING, &emitted),
                        bind(DRAW_INDICES_BINDING, &draw_indices),
                    ],
                });
                Chunk { group, primitives: params.primitive_count }
            })
            .collect();
        Ok(GeometryDraw {
            vertex_pipeline: p.vertex_pipeline.clone(),
            geometry_pipeline: p.geometry_pipeline.clone(),
            vertex_group,
            vertex_workgroups: records.vertices.div_ceil(WORKGROUP_SIZE),
            chunks,
            emitted,
            draw_indices,
            indices_per_primitive: p.indices_per_primitive(),
            emitted_slots: p.emitted_slots,
            vertices_per_primitive: match p.output {
                OutputPrimitive::Points => 1,
                OutputPrimitive::LineStrip => 2,
                OutputPrimitive::TriangleStrip => 3,
            },
            bytes: records.bytes + emitted_bytes + index_bytes,
        })
    }

    /// Chunks the mesh is drawn in.
    pub(crate) fn chunk_count(&self) -> usize {
        self.chunks.len()
    }

    /// Encodes the vertex stage (when `with_vertices`, before the first
    /// chunk) and the geometry stage of chunk `k`, with `group0` the
    /// object's bind group.
    pub(crate) fn encode_compute(
        &self,
        pass: &mut wgpu::ComputePass<'_>,
        group0: &wgpu::BindGroup,
        k: usize,
        with_vertices: bool,
    ) {
        pass.set_bind_group(0, group0, &[]);
        if with_vertices {
            pass.set_pipeline(&self.vertex_pipeline);
            pass.set_bind_group(1, &self.vertex_group, &[]);
            pass.dispatch_workgroups(self.vertex_workgroups, 1, 1);
        }
        let Some(chunk) = self.chunks.get(k) else { return };
        pass.set_pipeline(&self.geometry_pipeline);
        pass.set_bind_group(1, &chunk.group, &[]);
        pass.dispatch_workgroups(chunk.primitives.div_ceil(WORKGROUP_SIZE), 1, 1);
    }

    /// The emitted records and the draw indices, with the index count of
    /// the last chunk (what a readback of the last frame finds).
    pub(crate) fn outputs(&self) -> (&wgpu::Buffer, &wgpu::Buffer, u32) {
        let last = self.chunks.last().map_or(0, |c| c.primitives * self.indices_per_primitive);
        (&self.emitted, &self.draw_indices, last)
    }

    /// vec4s per emitted record.
    pub(crate) fn emitted_slots(&self) -> u32 {
        self.emitted_slots
    }

    /// Draws chunk `k`'s emitted primitives (the pipeline and group 0 set).
    pub(crate) fn draw(&self, pass: &mut wgpu::RenderPass<'_>, k: usize) {
        let Some(chunk) = self.chunks.get(k) else { return };
        pass.set_vertex_buffer(0, self.emitted.slice(..));
        pass.set_index_buffer(self.draw_indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..chunk.primitives * self.indices_per_primitive, 0, 0..1);
    }
}
