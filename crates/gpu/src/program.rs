//! Programs on the device: translated GLSL ([`shadelab_glsl`]) made into
//! shader modules and a bind group layout, and the render pipelines built
//! from them, cached.
//!
//! # Design
//!
//! A program is compiled once per renderer ([`ProgramKey`]: a built-in's
//! name, or the user's two files with their text, so an edited file
//! compiles anew). A pipeline is one program with one vertex layout: which
//! attributes come from the mesh and which are constants
//! ([`PipelineKey`]); everything else about it is fixed by the GLIB model
//! and the same for every draw — triangle lists (line lists for a wire
//! shape drawn with the user's GLSL), counter-clockwise front
//! faces (`glFrontFace(GL_CCW)`), no culling (OpenGL's default), depth test
//! `GL_LESS` with writes into `Depth32Float`, glman's blending ([`BLEND`]),
//! one `Rgba8Unorm` target (never `…Srgb`: OpenGL and glman write shader
//! output as it is).
//! Pipelines are cached by key and never rebuilt per frame;
//! [`Pipelines::built`] counts how many were ever built, so a test can see
//! that drawing a scene again builds none.
//!
//! Bindings (all group 0) are read from the naga modules' global variables
//! rather than assumed: 0 is the state block, 1 the user block, 2 the
//! surface block of exact shading, 8 and up a texture and a sampler per
//! sampler uniform (see [`crate::textures`]); anything else is reported as
//! unsupported instead of failing inside wgpu.

use std::borrow::Cow;
use std::collections::HashMap;

use shadelab_glsl::{AttributeKind, Reflection, SamplerKind, ShaderProgram};

use crate::attributes::AttributeSource;

use crate::GpuError;
use crate::device::Gpu;
use crate::mesh::{self, Primitive};

/// glman's blending, on for every draw: `glBlendFunc(GL_SRC_ALPHA,
/// GL_ONE_MINUS_SRC_ALPHA)`, the same factors for colour and alpha (OpenGL
/// 2.1 §4.1.8: `glBlendFunc` sets both), so a fragment of alpha a leaves
/// `a·src + (1 − a)·dst` in every channel, alpha included. (Inferred from
/// the course demos, which draw with alpha < 1 and rely on it showing; an
/// opaque fragment, a = 1, writes its colour as it is.)
pub const BLEND: wgpu::BlendState = {
    let component = wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::SrcAlpha,
        dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
        operation: wgpu::BlendOperation::Add,
    };
    wgpu::BlendState { color: component, alpha: component }
};

/// The colour target's format: 8-bit unsigned normalized, no sRGB encoding.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The depth buffer's format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Which program: a built-in by name, or the user's files with their text.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum ProgramKey {
    /// One of [`shadelab_glsl::BUILTINS`].
    Builtin(&'static str),
    /// The user's shaders, with the text compiled.
    Glsl(Box<shadelab_render::ProgramSources>),
}

/// A program compiled for the device.
#[derive(Debug)]
pub struct CompiledProgram {
    /// A name for messages.
    pub name: String,
    /// What it reads.
    pub reflection: Reflection,
    /// Whether it declares the surface block (binding 2).
    pub uses_surface: bool,
    /// The translator's warnings, `file:line:col: message` each.
    pub warnings: Vec<String>,
    vertex: wgpu::ShaderModule,
    fragment: wgpu::ShaderModule,
    /// The layout of its bind group 0.
    pub bind_group_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    /// The compute pipelines of its geometry stage, when it has one.
    pub geometry: Option<crate::geometry_stage::GeometryPipelines>,
    /// Its tessellation stages, when it has them.
    pub tessellation: Option<crate::tessellation::TessellationPipelines>,
}

/// What makes two pipelines different.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// Index into the renderer's compiled programs.
    pub program: usize,
    /// The attributes the program reads, by location, and where each comes from.
    pub attributes: Vec<(AttributeKind, AttributeSource)>,
    /// What the draw's indices make: triangles, lines (a wire shape with
    /// the user's program) or points (`PointCloud`).
    pub primitive: Primitive,
}

/// Bindings of group 0 a module declares.
fn bindings(module: &naga::Module) -> Vec<(u32, naga::AddressSpace)> {
    module
        .global_variables
        .iter()
        .filter_map(|(_, var)| var.binding.as_ref().filter(|b| b.group == 0).map(|b| (b.binding, var.space)))
        .collect()
}

impl CompiledProgram {
    /// Makes the shader modules and layouts of `program`.
    pub fn new(gpu: &Gpu, name: &str, program: &ShaderProgram) -> Result<CompiledProgram, GpuError> {
        if let Some(error) = &program.reflection.needs_f64
            && !gpu.device.features().contains(wgpu::Features::SHADER_F64)
        {
            return Err(GpuError::Shader(error.clone()));
        }
        let uses_surface = checked_bindings(name, program)?;
        let entries = layout_entries(program, uses_surface);
        let geometry = program.geometry.as_ref();
        gpu.scoped(
            || format!("the shaders of program `{name}`"),
            || {
                let module = |stage: &shadelab_glsl::Stage, label: String| {
                    gpu.device.create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some(&label),
                        source: wgpu::ShaderSource::Naga(Cow::Owned(stage.module.clone())),
                    })
                };
                let vertex = module(&program.vertex, format!("{name}.vert"));
                let fragment = module(&program.fragment, format!("{name}.frag"));
                let bind_group_layout = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some(name),
                    entries: &entries,
                });
                let geometry = geometry.map(|stages| {
                    let after_tessellation = program.tessellation.is_some();
                    let reflection = &program.reflection;
                    crate::geometry_stage::GeometryPipelines::new(
                        gpu,
                        name,
                        stages,
                        reflection,
                        &bind_group_layout,
                        after_tessellation,
                    )
                });
                let tessellation = program.tessellation.as_ref().map(|stages| {
                    crate::tessellation::TessellationPipelines::new(
                        gpu,
                        name,
                        stages,
                        &program.reflection,
                        &bind_group_layout,
                    )
                });
                // The evaluation stage reads the patch records from group 1
                // (unless it is a compute shader before a geometry stage).
                let group1 = tessellation.as_ref().filter(|_| geometry.is_none()).map(|t| &t.evaluation_group);
                let layout = gpu.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some(name),
                    bind_group_layouts: &[Some(&bind_group_layout), group1],
                    immediate_size: 0,
                });
                CompiledProgram {
                    name: name.to_string(),
                    reflection: program.reflection.clone(),
                    uses_surface,
                    warnings: program.warnings.iter().map(|w| w.to_string()).collect(),
                    vertex,
                    fragment,
                    bind_group_layout,
                    layout,
                    geometry,
                    tessellation,
                }
            },
        )
    }
}

/// Checks that every binding of group 0 the stages declare is one the
/// renderer feeds; returns whether the surface block (binding 2) is one.
fn checked_bindings(name: &str, program: &ShaderProgram) -> Result<bool, GpuError> {
    let mut used: Vec<(u32, naga::AddressSpace)> = bindings(&program.vertex.module);
    used.extend(bindings(&program.fragment.module));
    if let Some(g) = &program.geometry {
        used.extend(bindings(&g.vertex.module));
        used.extend(bindings(&g.geometry.module));
    }
    if let Some(t) = &program.tessellation {
        used.extend(bindings(&t.vertex.module));
        used.extend(bindings(&t.control.module));
    }
    used.sort_by_key(|b| b.0);
    used.dedup_by_key(|b| b.0);
    let samplers = &program.reflection.samplers;
    let is_texture =
        |binding: u32| samplers.iter().any(|s| s.texture_binding == binding || s.sampler_binding == binding);
    for &(binding, space) in &used {
        let known = (matches!(space, naga::AddressSpace::Uniform) && binding <= 2)
            || (matches!(space, naga::AddressSpace::Handle) && is_texture(binding));
        if !known {
            return Err(GpuError::Unsupported {
                program: name.to_string(),
                message: format!(
                    "binding {binding} ({space:?}) is not one the GPU renderer feeds (0 state, 1 user uniforms, \
                     2 surface, 8 and up textures)"
                ),
            });
        }
    }
    Ok(used.iter().any(|&(binding, _)| binding == 2))
}

/// The bind group layout: the state block, the user block and the surface
/// block where the program has them, and each sampler uniform as a
/// filterable float texture of its dimension and a filtering sampler (the
/// translator's split of `sampler2D`).
fn layout_entries(program: &ShaderProgram, uses_surface: bool) -> Vec<wgpu::BindGroupLayoutEntry> {
    // The compute shaders of a geometry stage read the same group.
    let visibility = match program.geometry.is_some() || program.tessellation.is_some() {
        true => wgpu::ShaderStages::VERTEX_FRAGMENT | wgpu::ShaderStages::COMPUTE,
        false => wgpu::ShaderStages::VERTEX_FRAGMENT,
    };
    let entry =
        |binding: u32, ty: wgpu::BindingType| wgpu::BindGroupLayoutEntry { binding, visibility, ty, count: None };
    let uniform = |binding: u32| {
        let ty = wgpu::BufferBindingType::Uniform;
        entry(binding, wgpu::BindingType::Buffer { ty, has_dynamic_offset: false, min_binding_size: None })
    };
    let mut entries = vec![uniform(0)];
    if program.reflection.uniform_block_size > 0 {
        entries.push(uniform(1));
    }
    if uses_surface {
        entries.push(uniform(2));
    }
    for sampler in &program.reflection.samplers {
        let view_dimension = match sampler.kind {
            SamplerKind::D1 => wgpu::TextureViewDimension::D1,
            SamplerKind::D2 => wgpu::TextureViewDimension::D2,
            SamplerKind::D3 => wgpu::TextureViewDimension::D3,
            SamplerKind::Cube => wgpu::TextureViewDimension::Cube,
        };
        let sample_type = wgpu::TextureSampleType::Float { filterable: true };
        let texture = wgpu::BindingType::Texture { sample_type, view_dimension, multisampled: false };
        entries.push(entry(sampler.texture_binding, texture));
        let filtering = wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering);
        entries.push(entry(sampler.sampler_binding, filtering));
    }
    entries
}

/// The pipeline cache.
#[derive(Debug, Default)]
pub struct Pipelines {
    cache: HashMap<PipelineKey, wgpu::RenderPipeline>,
    built: u64,
}

impl Pipelines {
    /// Pipelines built since the renderer was made (cache misses).
    pub fn built(&self) -> u64 {
        self.built
    }

    /// The pipeline for `key`, built on first use.
    pub fn get(
        &mut self,
        gpu: &Gpu,
        program: &CompiledProgram,
        key: &PipelineKey,
    ) -> Result<wgpu::RenderPipeline, GpuError> {
        if let Some(p) = self.cache.get(key) {
            return Ok(p.clone());
        }
        // A geometry stage's emitted records, slot k at location k; the
        // tessellator's vertices, (u, v, w) and the patch.
        let emitted = match (&program.geometry, &program.tessellation) {
            (Some(g), _) => Some(g.emitted_layout()),
            (_, Some(t)) => Some(t.vertex_layout()),
            _ => None,
        };
        let attributes: Vec<[wgpu::VertexAttribute; 1]> = key
            .attributes
            .iter()
            .map(|&(kind, _)| {
                [wgpu::VertexAttribute { format: mesh::format(kind), offset: 0, shader_location: kind.location() }]
            })
            .collect();
        let buffers = mesh_buffer_layouts(key, &attributes);
        let buffers = match &emitted {
            Some((stride, slots)) => vec![Some(wgpu::VertexBufferLayout {
                array_stride: *stride,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: slots,
            })],
            None => buffers,
        };
        let pipeline = gpu.scoped(
            || format!("the pipeline of program `{}`", program.name),
            || {
                gpu.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some(&program.name),
                    layout: Some(&program.layout),
                    vertex: wgpu::VertexState {
                        module: &program.vertex,
                        entry_point: None,
                        compilation_options: Default::default(),
                        buffers: &buffers,
                    },
                    primitive: primitive_state(key.primitive),
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: DEPTH_FORMAT,
                        depth_write_enabled: Some(true),
                        depth_compare: Some(wgpu::CompareFunction::Less),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: Default::default(),
                    fragment: Some(wgpu::FragmentState {
                        module: &program.fragment,
                        entry_point: None,
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format: COLOR_FORMAT,
                            blend: Some(BLEND),
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            },
        )?;
        self.built += 1;
        self.cache.insert(key.clone(), pipeline.clone());
        Ok(pipeline)
    }
}

/// How a pipeline assembles `primitive`s: lists, counter-clockwise front
/// faces, nothing culled (glman's state), filled.
fn primitive_state(primitive: Primitive) -> wgpu::PrimitiveState {
    let topology = match primitive {
        // Adjacency only feeds a geometry stage, whose pipeline draws what
        // it emits; patches feed the tessellation stages, whose evaluation
        // stage draws triangles.
        Primitive::Triangles | Primitive::TrianglesAdjacency | Primitive::Patches => {
            wgpu::PrimitiveTopology::TriangleList
        }
        Primitive::Lines | Primitive::LinesAdjacency => wgpu::PrimitiveTopology::LineList,
        Primitive::Points => wgpu::PrimitiveTopology::PointList,
    };
    wgpu::PrimitiveState {
        topology,
        strip_index_format: None,
        front_face: wgpu::FrontFace::Ccw,
        cull_mode: None,
        unclipped_depth: false,
        polygon_mode: wgpu::PolygonMode::Fill,
        conservative: false,
    }
}

/// The vertex buffers a draw of `key` reads from the mesh, one per
/// attribute (`attributes`, each its one [`wgpu::VertexAttribute`]): per
/// vertex, or once for the draw where the attribute is a constant.
fn mesh_buffer_layouts<'a>(
    key: &PipelineKey,
    attributes: &'a [[wgpu::VertexAttribute; 1]],
) -> Vec<Option<wgpu::VertexBufferLayout<'a>>> {
    (key.attributes.iter().zip(attributes))
        .map(|(&(kind, source), attribute)| {
            Some(wgpu::VertexBufferLayout {
                array_stride: mesh::format(kind).size(),
                step_mode: match source {
                    AttributeSource::Mesh => wgpu::VertexStepMode::Vertex,
                    AttributeSource::Constant => wgpu::VertexStepMode::Instance,
                },
                attributes: attribute,
            })
        })
        .collect()
}
