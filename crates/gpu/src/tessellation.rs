//! The tessellation stages on the device: a program's pipelines
//! ([`TessellationPipelines`]) and one object's buffers for them
//! (`TessellationDraw`). What the shaders do is told in
//! [`shadelab_glsl::geometry_stage`].
//!
//! # A frame
//!
//! 1. A compute pass runs the vertex shader (once per mesh vertex) and the
//!    control shader (once per patch), which writes each patch's record:
//!    its tessellation levels, `patch` outputs and output vertices.
//! 2. The records are read back, and the fixed-function tessellator
//!    ([`shadelab_geometry::tessellation`], OpenGL 4.0 §2.12.2) runs on the
//!    CPU for each patch's levels, giving the domain coordinates
//!    (`gl_TessCoord`) and the triangles, lines or points that join them;
//!    they are uploaded as a vertex buffer (u, v, w, patch) and an index
//!    buffer. Levels that did not change since the last frame reuse them.
//! 3. The draw runs the evaluation shader as its vertex stage on those
//!    vertices, reading its patch's record, and the user's fragment shader.
//!
//! The readback is a wait per frame; it keeps the tessellator exact and
//! testable on the CPU, where the GPU would need a pass per ring.

use std::sync::{Arc, Mutex};

use bytemuck::Zeroable;
use shadelab_geometry::tessellation::{TessLayout, TessPrimitive, tessellate};
use shadelab_glsl::Reflection;
use shadelab_glsl::geometry_stage::{
    EMITTED_BINDING, GeometryParams, PARAMS_BINDING, PRIMITIVES_BINDING, RECORDS_BINDING, TessellationStages,
    WORKGROUP_SIZE,
};

use crate::GpuError;
use crate::attributes::AttributeSource;
use crate::device::Gpu;
use crate::geometry_stage::{
    GeometryDraw, GeometryPipelines, Primitives, Records, VertexInputs, compute_pipeline, entry, storage,
    uniform_buffer, vertex_group_layout,
};
use crate::mesh::{MeshBuffers, Primitive};
use shadelab_glsl::AttributeKind;

/// A program's tessellation stages on the device.
#[derive(Debug)]
pub struct TessellationPipelines {
    /// The evaluation shader's domain, spacing, winding and point mode.
    pub layout: TessLayout,
    vertex_slots: u32,
    patch_slots: u32,
    vertex_pipeline: wgpu::ComputePipeline,
    control_pipeline: wgpu::ComputePipeline,
    vertex_group: wgpu::BindGroupLayout,
    control_group: wgpu::BindGroupLayout,
    /// Group 1 of the draw: the patch records, which the evaluation shader
    /// (the vertex stage) reads.
    pub(crate) evaluation_group: wgpu::BindGroupLayout,
}

/// The draw's vertex: `gl_TessCoord` at location 0, the patch at 1.
const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] = [
    wgpu::VertexAttribute { format: wgpu::VertexFormat::Float32x3, offset: 0, shader_location: 0 },
    wgpu::VertexAttribute { format: wgpu::VertexFormat::Uint32, offset: 12, shader_location: 1 },
];

impl TessellationPipelines {
    /// The compute pipelines and layouts of `stages`, group 0 laid out as `group0`.
    pub(crate) fn new(
        gpu: &Gpu,
        name: &str,
        stages: &TessellationStages,
        reflection: &Reflection,
        group0: &wgpu::BindGroupLayout,
    ) -> TessellationPipelines {
        let vertex_group = vertex_group_layout(gpu, reflection);
        let control_group = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("tessellation control stage (compute)"),
            entries: &[
                entry(PARAMS_BINDING, wgpu::BufferBindingType::Uniform),
                entry(RECORDS_BINDING, storage(true)),
                entry(PRIMITIVES_BINDING, storage(true)),
                entry(EMITTED_BINDING, storage(false)),
            ],
        });
        let evaluation_group = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("tessellation evaluation stage"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer { ty: storage(true), has_dynamic_offset: false, min_binding_size: None },
                count: None,
            }],
        });
        TessellationPipelines {
            layout: stages.layout,
            vertex_slots: stages.vertex_slots,
            patch_slots: stages.patch_slots,
            vertex_pipeline: compute_pipeline(
                gpu,
                &stages.vertex,
                group0,
                &vertex_group,
                format!("{name}: vertex stage"),
            ),
            control_pipeline: compute_pipeline(
                gpu,
                &stages.control,
                group0,
                &control_group,
                format!("{name}: tessellation control stage"),
            ),
            vertex_group,
            control_group,
            evaluation_group,
        }
    }

    /// The draw's vertex buffer layout: its stride and attributes.
    pub(crate) fn vertex_layout(&self) -> (u64, &'static [wgpu::VertexAttribute]) {
        (16, &VERTEX_ATTRIBUTES)
    }

    /// What the draw's indices make.
    pub(crate) fn primitive(&self) -> Primitive {
        match (self.layout.point_mode, self.layout.domain) {
            (true, _) => Primitive::Points,
            (_, shadelab_geometry::tessellation::Domain::Isolines) => Primitive::Lines,
            _ => Primitive::Triangles,
        }
    }
}

/// What the tessellator generated for the last levels read.
#[derive(Debug, Default)]
struct Generated {
    /// Each patch's levels: outer 4, inner 2.
    levels: Vec<[f32; 6]>,
    vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    index_count: u32,
    primitives: u64,
    /// The geometry stage over the generated primitives, when one follows.
    geometry: Option<Arc<GeometryDraw>>,
}

/// One object's tessellation stages: its buffers and bind groups.
#[derive(Debug)]
pub(crate) struct TessellationDraw {
    vertex_pipeline: wgpu::ComputePipeline,
    control_pipeline: wgpu::ComputePipeline,
    vertex_group: wgpu::BindGroup,
    control_group: wgpu::BindGroup,
    /// The draw's group 1.
    pub(crate) evaluation_group: wgpu::BindGroup,
    patches: wgpu::Buffer,
    read: wgpu::Buffer,
    patch_count: u32,
    vertex_workgroups: u32,
    layout: TessLayout,
    patch_slots: u32,
    generated: Mutex<Generated>,
    /// The geometry stage after the evaluation stage, if any, with the
    /// scene's provoking vertex (first?) and the device's rotation.
    geometry: Option<(GeometryPipelines, (bool, u32))>,
    /// Bytes of the records on the device.
    pub bytes: u64,
}

/// What a [`TessellationDraw`] is made from.
pub(crate) struct TessellationInputs<'a> {
    pub pipelines: &'a TessellationPipelines,
    pub program: &'a str,
    pub mesh: &'a MeshBuffers,
    pub attributes: &'a [(AttributeKind, AttributeSource)],
    pub constants: &'a wgpu::Buffer,
    /// A geometry stage after the evaluation stage, with the scene's
    /// provoking vertex (first?) and the device's rotation.
    pub geometry: Option<(&'a GeometryPipelines, (bool, u32))>,
}

/// What a tessellation draw holds, checked against what the device binds.
struct Sizes<'a> {
    /// The mesh's patch indices.
    patch_indices: &'a wgpu::Buffer,
    /// Vertices per patch.
    per_patch: u32,
    patch_count: u32,
    /// Bytes of the vertex stage's records and of the control stage's.
    record_bytes: u64,
    patch_bytes: u64,
}

impl<'a> Sizes<'a> {
    /// The sizes of the draw `inputs`, or why the device cannot run it (a
    /// shape drawn as something other than patches, buffers larger than it binds).
    fn of(gpu: &Gpu, inputs: &TessellationInputs<'a>) -> Result<Sizes<'a>, GpuError> {
        let p = inputs.pipelines;
        let unsupported = |message: String| GpuError::Unsupported { program: inputs.program.to_string(), message };
        let Some((patch_indices, index_count)) = &inputs.mesh.indices else {
            return Err(unsupported("tessellation shaders need patches".to_string()));
        };
        if inputs.mesh.primitive != Primitive::Patches {
            return Err(unsupported(format!(
                "tessellation shaders draw patches, but the shape is drawn as {:?}",
                inputs.mesh.primitive
            )));
        }
        let per_patch = inputs.mesh.patch_vertices.max(1);
        let patch_count = index_count / per_patch;
        let vertices = inputs.mesh.vertex_count;
        let limits = gpu.device.limits();
        let record_bytes = u64::from(vertices) * u64::from(p.vertex_slots) * 16;
        let patch_bytes = u64::from(patch_count) * u64::from(p.patch_slots) * 16;
        let binding_limit = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
        let workgroup_limit = u64::from(limits.max_compute_workgroups_per_dimension) * u64::from(WORKGROUP_SIZE);
        if record_bytes.max(patch_bytes) > binding_limit || u64::from(vertices.max(patch_count)) > workgroup_limit {
            return Err(unsupported(format!(
                "{vertices} vertices in {patch_count} patches need more than the device binds ({binding_limit} bytes)"
            )));
        }
        Ok(Sizes { patch_indices, per_patch, patch_count, record_bytes, patch_bytes })
    }
}

impl TessellationDraw {
    /// The buffers and bind groups that run `inputs.pipelines` over `inputs.mesh`'s patches.
    pub(crate) fn new(gpu: &Gpu, inputs: &TessellationInputs) -> Result<TessellationDraw, GpuError> {
        let p = inputs.pipelines;
        let Sizes { patch_indices, per_patch, patch_count, record_bytes, patch_bytes } = Sizes::of(gpu, inputs)?;
        let vertices = inputs.mesh.vertex_count;
        let device = &gpu.device;
        let buffer = |label: &str, size: u64, usage: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor { label: Some(label), size, usage, mapped_at_creation: false })
        };
        let records = buffer("tessellation: vertex records", record_bytes.max(16), wgpu::BufferUsages::STORAGE);
        let patches = buffer(
            "tessellation: patch records",
            patch_bytes.max(16),
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        );
        let read = buffer(
            "tessellation: patch records read",
            patch_bytes.max(16),
            wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        );
        let mut params = GeometryParams {
            vertex_count: vertices,
            primitive_count: patch_count,
            patch_vertices: per_patch,
            ..GeometryParams::zeroed()
        };
        let vertex = VertexInputs { mesh: inputs.mesh, attributes: inputs.attributes, constants: inputs.constants };
        vertex.strides(&mut params);
        let params = uniform_buffer(gpu, "tessellation params", &params);
        let vertex_group = vertex.bind_group(gpu, &p.vertex_group, &params, &records);
        fn bind(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
            wgpu::BindGroupEntry { binding, resource: buffer.as_entire_binding() }
        }
        let control_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tessellation control stage"),
            layout: &p.control_group,
            entries: &[
                bind(PARAMS_BINDING, &params),
                bind(RECORDS_BINDING, &records),
                bind(PRIMITIVES_BINDING, patch_indices),
                bind(EMITTED_BINDING, &patches),
            ],
        });
        let evaluation_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tessellation evaluation stage"),
            layout: &p.evaluation_group,
            entries: &[bind(0, &patches)],
        });
        Ok(TessellationDraw {
            vertex_pipeline: p.vertex_pipeline.clone(),
            control_pipeline: p.control_pipeline.clone(),
            vertex_group,
            control_group,
            evaluation_group,
            patches,
            read,
            patch_count,
            vertex_workgroups: vertices.div_ceil(WORKGROUP_SIZE),
            layout: p.layout,
            patch_slots: p.patch_slots,
            generated: Mutex::new(Generated::default()),
            geometry: inputs.geometry.map(|(g, order)| (g.clone(), order)),
            bytes: record_bytes + 2 * patch_bytes,
        })
    }

    /// Encodes the vertex and control stages, with `group0` the object's
    /// bind group, and the copy of the patch records for reading.
    pub(crate) fn encode_compute(&self, encoder: &mut wgpu::CommandEncoder, group0: &wgpu::BindGroup) {
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
            pass.set_bind_group(0, group0, &[]);
            pass.set_pipeline(&self.vertex_pipeline);
            pass.set_bind_group(1, &self.vertex_group, &[]);
            pass.dispatch_workgroups(self.vertex_workgroups, 1, 1);
            pass.set_pipeline(&self.control_pipeline);
            pass.set_bind_group(1, &self.control_group, &[]);
            pass.dispatch_workgroups(self.patch_count.div_ceil(WORKGROUP_SIZE), 1, 1);
        }
        encoder.copy_buffer_to_buffer(&self.patches, 0, &self.read, 0, self.patches.size());
    }

    /// The buffer the patch records are read from.
    pub(crate) fn read_buffer(&self) -> &wgpu::Buffer {
        &self.read
    }

    /// Tessellates each patch at the levels in `records` (the patch records
    /// read back) and uploads the vertices and indices, unless the levels
    /// are those of the last call.
    pub(crate) fn generate(&self, gpu: &Gpu, records: &[u8]) -> Result<(), GpuError> {
        let words: &[f32] = bytemuck::cast_slice(records);
        let stride = self.patch_slots as usize * 4;
        let levels: Vec<[f32; 6]> = (0..self.patch_count as usize)
            .map(|p| {
                let w = &words[p * stride..p * stride + 6];
                [w[0], w[1], w[2], w[3], w[4], w[5]]
            })
            .collect();
        let mut generated = self.generated.lock().unwrap_or_else(|e| e.into_inner());
        if generated.vertices.is_some() && bits(&generated.levels) == bits(&levels) {
            return Ok(());
        }
        let (mut vertices, mut indices, mut primitives): (Vec<[u32; 4]>, Vec<u32>, u64) = (Vec::new(), Vec::new(), 0);
        for (patch, l) in levels.iter().enumerate() {
            let t = tessellate(&self.layout, [l[0], l[1], l[2], l[3]], [l[4], l[5]]);
            let base = vertices.len() as u32;
            vertices.extend(t.coords.iter().map(|c| [c[0].to_bits(), c[1].to_bits(), c[2].to_bits(), patch as u32]));
            indices.extend(t.indices.iter().map(|i| base + i));
            primitives += (t.indices.len()
                / match t.primitive {
                    TessPrimitive::Triangles => 3,
                    TessPrimitive::Lines => 2,
                    TessPrimitive::Points => 1,
                }) as u64;
        }
        use wgpu::util::DeviceExt;
        let upload = |label: &str, contents: &[u8], usage| {
            gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
        };
        // Never empty: a buffer of zero bytes cannot be bound. (STORAGE:
        // a geometry stage after the evaluation stage reads them.)
        let vertex_count = vertices.len() as u32;
        vertices.push([0; 4]);
        let storage = wgpu::BufferUsages::STORAGE;
        let vertex_buffer =
            upload("tessellated vertices", bytemuck::cast_slice(&vertices), wgpu::BufferUsages::VERTEX | storage);
        generated.index_count = indices.len() as u32;
        indices.push(0);
        let index_buffer =
            upload("tessellated indices", bytemuck::cast_slice(&indices), wgpu::BufferUsages::INDEX | storage);
        generated.geometry = match &self.geometry {
            None => None,
            Some((g, order)) => {
                let generated_vertices = (&vertex_buffer, vertex_count);
                let generated_indices = (&index_buffer, generated.index_count);
                Some(Arc::new(self.geometry_after(gpu, g, *order, generated_vertices, generated_indices)?))
            }
        };
        generated.vertices = Some(vertex_buffer);
        generated.indices = Some(index_buffer);
        generated.primitives = primitives;
        generated.levels = levels;
        Ok(())
    }

    /// The geometry stage over the generated primitives: the evaluation
    /// shader, a compute shader here, writes a record per generated vertex.
    fn geometry_after(
        &self,
        gpu: &Gpu,
        g: &GeometryPipelines,
        order: (bool, u32),
        (vertices, vertex_count): (&wgpu::Buffer, u32),
        (indices, index_count): (&wgpu::Buffer, u32),
    ) -> Result<GeometryDraw, GpuError> {
        let unsupported = |message: String| GpuError::Unsupported { program: "tessellation".to_string(), message };
        let records = Records::new(gpu, g, vertex_count).map_err(unsupported)?;
        let params = GeometryParams { vertex_count, ..GeometryParams::zeroed() };
        let params = uniform_buffer(gpu, "tessellation evaluation params", &params);
        fn bind(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
            wgpu::BindGroupEntry { binding, resource: buffer.as_entire_binding() }
        }
        let vertex_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tessellation evaluation stage (compute)"),
            layout: g.vertex_group_layout(),
            entries: &[
                bind(PARAMS_BINDING, &params),
                bind(RECORDS_BINDING, &records.buffer),
                bind(PRIMITIVES_BINDING, vertices),
                bind(EMITTED_BINDING, &self.patches),
            ],
        });
        let primitives = Primitives { indices, count: index_count / g.input.vertices() };
        GeometryDraw::from_parts(gpu, g, vertex_group, records, primitives, order).map_err(unsupported)
    }

    /// The geometry stage after the evaluation stage, for the last levels.
    pub(crate) fn geometry(&self) -> Option<Arc<GeometryDraw>> {
        self.generated.lock().unwrap_or_else(|e| e.into_inner()).geometry.clone()
    }

    /// Triangles (lines, points) the last frame drew.
    pub(crate) fn primitives(&self) -> u64 {
        self.generated.lock().unwrap_or_else(|e| e.into_inner()).primitives
    }

    /// Each patch's levels the last frame read: outer 4, inner 2.
    pub(crate) fn levels(&self) -> Vec<[f32; 6]> {
        self.generated.lock().unwrap_or_else(|e| e.into_inner()).levels.clone()
    }

    /// Draws the generated vertices (the pipeline and group 0 set).
    pub(crate) fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        let generated = self.generated.lock().unwrap_or_else(|e| e.into_inner());
        let (Some(vertices), Some(indices)) = (&generated.vertices, &generated.indices) else { return };
        pass.set_bind_group(1, &self.evaluation_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..generated.index_count, 0, 0..1);
    }
}

/// Levels by their bits (NaN equal to itself), for the reuse test.
fn bits(levels: &[[f32; 6]]) -> Vec<[u32; 6]> {
    levels.iter().map(|l| l.map(f32::to_bits)).collect()
}
