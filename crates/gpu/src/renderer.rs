//! [`Renderer`]: a GLIB [`Scene`] drawn on the device, the way
//! `shadelab_raster::render` draws it on the CPU.
//!
//! # Per object, as the CPU renderer does it
//!
//! Each object gets the program the CPU renderer would run (a `WireTeapot`
//! the wireframe program; a built-in its shader pair from `shaders/`, with
//! fixed-function forced to OpenGL's rules; no program fixed-function
//! OpenGL; the user's GLSL translated by [`shadelab_glsl`]), its state block
//! (binding 0, [`GpuState`]: matrices from the camera and its model matrix,
//! its materials, lights already in eye space, light model, rules, and the
//! viewport in target pixels), and its program's user block (binding 1,
//! see [`crate::uniforms`]), and the textures its samplers read (a
//! built-in's `uTexUnit` the object's texture or a white texel). Objects are
//! drawn in scene order, one render pass per `Scene::passes` entry: into the
//! window, cleared to the background colour and depth 1 (`glClear`) at the
//! frame's start, or into a `RenderToTexture` target (cleared to
//! transparent black), each pass with the projection of its target's aspect
//! (`Camera::projection_matrix`). After a pass into a target, its rows are
//! copied turned into the texture samplers read, so that t = 0 is the
//! rendered image's bottom as in OpenGL.
//!
//! # Orientation and depth
//!
//! Shaders write OpenGL clip coordinates; the translator's epilogue maps
//! depth from OpenGL's [-1, 1] to wgpu's [0, 1] (`z' = (z + w)/2`, the same
//! clip volume, so the image is unchanged). wgpu's normalized device
//! coordinates have +y up like OpenGL's, and its framebuffer row 0 is the
//! top of the image: reading the texture back row by row gives the CPU
//! renderer's top-row-first layout with no flip, and window-space winding,
//! hence `gl_FrontFacing` and the front face (CCW), is OpenGL's.
//!
//! # Frames
//!
//! [`Renderer::prepare`] uploads a scene once (meshes cached by identity,
//! programs and pipelines cached by key) into a [`PreparedScene`];
//! [`Renderer::update`] rewrites every object's blocks after the scene
//! changed, and [`Renderer::set_uniform`] rewrites one user uniform, one
//! buffer write ([`Renderer::set_timer`] glman's `Timer`, which a user
//! block gets from `Scene::timer` unless its `Program` line sets it);
//! [`Renderer::frame`] encodes and submits a frame, optionally timing it on
//! the GPU with timestamp queries; [`Renderer::read`] copies
//! it back (rows padded to 256 bytes on the GPU, unpadded here) and resolves
//! supersampling. [`Renderer::render`] does all of that once.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use glam::{UVec2, Vec2, Vec4};
use shadelab_geometry::{Mesh, Surface};
use shadelab_glsl::state::{GpuState, GpuSurface, MAX_LIGHTS, surface_kind};
use shadelab_glsl::{AttributeKind, Source};
use shadelab_light::Rules;
use shadelab_raster::{RenderError, RenderOptions};
use shadelab_scene::{ProgramSource, Scene, Shading, TIMER_UNIFORM, UniformValue};
use wgpu::util::DeviceExt;

use crate::device::{AdapterChoice, AdapterSummary, Gpu};
use crate::mesh::{Layout, MeshBuffers, Rotation};
use crate::program::{
    AttributeSource, COLOR_FORMAT, CompiledProgram, DEPTH_FORMAT, PipelineKey, Pipelines, ProgramKey, constant_offset,
};
use crate::textures::Textures;
use crate::{GpuError, Image, uniforms};

/// The supersampling factor per side for a sample count (the CPU
/// renderer's ordered grids: 1, 4, 9 or 16 samples).
pub fn supersampling_factor(samples: u32) -> Result<u32, RenderError> {
    match samples {
        1 => Ok(1),
        4 => Ok(2),
        9 => Ok(3),
        16 => Ok(4),
        n => Err(RenderError::Samples(n)),
    }
}

/// The colour target, depth buffer and readback buffer of one size.
#[derive(Debug)]
struct RenderTarget {
    size: UVec2,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

/// Timestamp queries around the render pass.
#[derive(Debug)]
struct Timer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
}

/// One object's draw.
#[derive(Debug)]
struct Draw {
    object: usize,
    /// The compiled program (an index into `Renderer::programs`).
    program: usize,
    /// The scene program, when it is the user's GLSL (not a built-in).
    user_program: Option<usize>,
    rules: Rules,
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    state: wgpu::Buffer,
    constants: wgpu::Buffer,
    mesh: Arc<MeshBuffers>,
    attributes: Vec<(AttributeKind, AttributeSource)>,
    /// Its pass's projection and viewport (the window's or a render target's).
    projection: glam::Mat4,
    viewport: UVec2,
    /// Target pixels per image pixel along a side: the supersampling factor
    /// in the window's pass, 1 in a render target's.
    supersample: u32,
}

/// A run of draws into one target ([`shadelab_scene::Scene::passes`]).
#[derive(Debug)]
struct PreparedPass {
    /// The window, or a `RenderToTexture` unit.
    target: Option<u32>,
    /// Whether it begins with `Clear`.
    clear: bool,
    /// Its draws, indices into `PreparedScene::draws`.
    draws: std::ops::Range<usize>,
}

/// A program's user block, shared by the objects that use the program.
#[derive(Debug)]
struct UserBlock {
    program: usize,
    buffer: wgpu::Buffer,
}

/// A scene uploaded for drawing: buffers, bind groups and pipelines.
#[derive(Debug)]
pub struct PreparedScene {
    size: UVec2,
    factor: u32,
    passes: Vec<PreparedPass>,
    clear: wgpu::Color,
    draws: Vec<Draw>,
    /// Per scene program (index into `Scene::programs`).
    user_blocks: Vec<Option<UserBlock>>,
    triangles: u64,
    notes: Vec<String>,
}

impl PreparedScene {
    /// The render target's size (the image size times the supersampling factor).
    pub fn target_size(&self) -> UVec2 {
        self.size
    }

    /// The image size after the resolve.
    pub fn image_size(&self) -> UVec2 {
        self.size / self.factor
    }

    /// Triangles drawn per frame.
    pub fn triangles(&self) -> u64 {
        self.triangles
    }

    /// What a user should know of the scene's GLSL programs: uniforms their
    /// `Program` lines set that the shaders do not declare.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Draw calls per frame.
    pub fn draw_calls(&self) -> usize {
        self.draws.len()
    }

    /// Bytes of vertex and index data the draws read (each mesh once).
    pub fn mesh_bytes(&self) -> u64 {
        let mut seen = std::collections::HashSet::new();
        self.draws.iter().filter(|d| seen.insert(Arc::as_ptr(&d.mesh))).map(|d| d.mesh.bytes).sum()
    }
}

/// How long a frame took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTiming {
    /// CPU time to encode the frame's commands and submit them.
    pub encode: Duration,
    /// GPU time of the render pass, from timestamp queries (`None` when the
    /// adapter has none).
    pub gpu: Option<Duration>,
    /// Wall time from submission until the GPU finished.
    pub wait: Duration,
}

/// The GPU renderer: a device with its caches.
#[derive(Debug)]
pub struct Renderer {
    gpu: Gpu,
    program_index: HashMap<ProgramKey, usize>,
    programs: Vec<CompiledProgram>,
    pipelines: Pipelines,
    meshes: HashMap<(usize, Layout), (Arc<Mesh>, Arc<MeshBuffers>)>,
    target: Option<RenderTarget>,
    timer: Option<Timer>,
    textures: Textures,
}

/// The program an object is drawn with, and its rules, as
/// `shadelab_raster::render` chooses them.
fn program_of(scene: &Scene, object: &shadelab_scene::Object) -> Result<(ProgramKey, Rules, String), GpuError> {
    let source = object.program.map(|p| &scene.programs[p]);
    let builtin_rules = match source.map(|p| &p.source) {
        Some(ProgramSource::Builtin(b)) if b.shading != Shading::FixedFunction => b.rules,
        _ => Rules::OPENGL,
    };
    if object.wireframe {
        return Ok((ProgramKey::Builtin("wireframe"), builtin_rules, "wireframe".to_string()));
    }
    match source {
        None => Ok((ProgramKey::Builtin("fixedfunction"), Rules::OPENGL, "fixedfunction".to_string())),
        Some(program) => match &program.source {
            ProgramSource::Builtin(b) => {
                Ok((ProgramKey::Builtin(b.shading.name()), builtin_rules, program.name.clone()))
            }
            ProgramSource::Glsl { vertex, fragment } => {
                let read = |path: &std::path::Path| {
                    std::fs::read_to_string(path).map_err(|source| GpuError::Read { path: path.to_path_buf(), source })
                };
                Ok((
                    ProgramKey::Glsl {
                        vertex: vertex.clone(),
                        fragment: fragment.clone(),
                        vertex_text: read(vertex)?,
                        fragment_text: read(fragment)?,
                    },
                    Rules::OPENGL,
                    program.name.clone(),
                ))
            }
        },
    }
}

/// The surface block of exact shading (binding 2) for a mesh: which
/// analytic surface it samples and its parameters, as
/// `shadelab_geometry::Surface` holds them.
///
/// The teapot's 32 patches go in `uPatchPoints` as the shader reads them:
/// patch p's point `4·row + column` at `16·p + 4·row + column`, in Newell's
/// Z-up frame, with w = −1 on point 0 of a patch whose `∂P/∂u × ∂P/∂v`
/// points inward.
fn surface_block(surface: Option<&Surface>) -> GpuSurface {
    match surface {
        None => GpuSurface::new(surface_kind::NONE, [0.0; 4]),
        Some(Surface::Teapot { .. }) => {
            let mut block = GpuSurface::new(surface_kind::TEAPOT, [0.0; 4]);
            for (p, patch) in shadelab_geometry::teapot_patches().iter().enumerate() {
                for (k, point) in patch.points.iter().enumerate() {
                    let w = if k == 0 && patch.flipped { -1.0 } else { 1.0 };
                    if let Some(slot) = block.patch_points.get_mut(16 * p + k) {
                        *slot = point.extend(w).to_array();
                    }
                }
            }
            block
        }
        Some(Surface::Sphere { radius }) => GpuSurface::new(surface_kind::SPHERE, [*radius, 0.0, 0.0, 0.0]),
        Some(Surface::Torus { major, minor }) => GpuSurface::new(surface_kind::TORUS, [*major, *minor, 0.0, 0.0]),
        Some(Surface::Plane { normal }) => GpuSurface::new(surface_kind::PLANE, normal.extend(0.0).to_array()),
        Some(Surface::Cuboid { half_extents }) => {
            GpuSurface::new(surface_kind::CUBOID, half_extents.extend(0.0).to_array())
        }
        Some(Surface::Cylinder { radius, length }) => {
            GpuSurface::new(surface_kind::CYLINDER, [*radius, *length, 0.0, 0.0])
        }
        Some(Surface::Cone { radius, height }) => GpuSurface::new(surface_kind::CONE, [*radius, *height, 0.0, 0.0]),
    }
}

impl Renderer {
    /// Opens the adapter `choice` picks.
    pub fn new(choice: &AdapterChoice) -> Result<Renderer, GpuError> {
        Ok(Renderer::with_gpu(Gpu::open(choice)?))
    }

    /// A renderer on an open device.
    pub fn with_gpu(gpu: Gpu) -> Renderer {
        Renderer {
            gpu,
            program_index: HashMap::new(),
            programs: Vec::new(),
            pipelines: Pipelines::default(),
            meshes: HashMap::new(),
            target: None,
            timer: None,
            textures: Textures::default(),
        }
    }

    /// The adapter in use.
    pub fn adapter(&self) -> &AdapterSummary {
        &self.gpu.info
    }

    /// The device.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// The colour texture the last frame was drawn into (`Rgba8Unorm`, the
    /// target size: the image size times the supersampling factor), for a
    /// window to show without reading it back; `None` before the first
    /// [`prepare`](Renderer::prepare).
    pub fn color_texture(&self) -> Option<&wgpu::Texture> {
        self.target.as_ref().map(|t| &t.color)
    }

    /// Render pipelines built so far (each cache miss builds one).
    pub fn pipelines_built(&self) -> u64 {
        self.pipelines.built()
    }

    /// Meshes held in vertex buffers now.
    pub fn meshes_cached(&self) -> usize {
        self.meshes.len()
    }

    /// Programs compiled so far.
    pub fn programs_compiled(&self) -> usize {
        self.programs.len()
    }

    /// Renders `scene` to an image, as `shadelab_raster::render` does on the CPU.
    pub fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<Image, GpuError> {
        let prepared = self.prepare(scene, options)?;
        self.frame(&prepared, false)?;
        self.read(&prepared)
    }

    /// The compiled program for `key`, compiling it on first use.
    fn program(&mut self, key: ProgramKey, name: &str) -> Result<usize, GpuError> {
        if let Some(&i) = self.program_index.get(&key) {
            return Ok(i);
        }
        let program = match &key {
            ProgramKey::Builtin(builtin) => shadelab_glsl::builtin(builtin)?,
            ProgramKey::Glsl { vertex, fragment, vertex_text, fragment_text } => shadelab_glsl::translate(
                &Source::new(vertex.clone(), vertex_text.clone()),
                &Source::new(fragment.clone(), fragment_text.clone()),
            )?,
        };
        let compiled = CompiledProgram::new(&self.gpu, name, &program)?;
        self.programs.push(compiled);
        let index = self.programs.len() - 1;
        self.program_index.insert(key, index);
        Ok(index)
    }

    fn mesh(&mut self, mesh: &Arc<Mesh>, layout: Layout) -> Result<Arc<MeshBuffers>, GpuError> {
        let key = (Arc::as_ptr(mesh) as usize, layout);
        if let Some((_, buffers)) = self.meshes.get(&key) {
            return Ok(buffers.clone());
        }
        let device = &self.gpu.device;
        let buffers =
            Arc::new(self.gpu.scoped(|| "uploading a mesh".to_string(), || MeshBuffers::upload(device, mesh, layout))?);
        // The Arc is kept so the address stays this mesh's for the cache's life.
        self.meshes.insert(key, (mesh.clone(), buffers.clone()));
        Ok(buffers)
    }

    fn ensure_target(&mut self, size: UVec2) -> Result<(), GpuError> {
        if self.target.as_ref().is_some_and(|t| t.size == size) {
            return Ok(());
        }
        self.target = None;
        let device = &self.gpu.device;
        let target = self.gpu.scoped(
            || format!("creating a {}×{} render target", size.x, size.y),
            || {
                let texture = |label, format, usage| crate::textures::attachment(device, label, size, format, usage);
                let color = texture(
                    "colour",
                    COLOR_FORMAT,
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                );
                let depth = texture("depth", DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);
                let padded_row =
                    (size.x * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
                let readback = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("readback"),
                    size: u64::from(padded_row) * u64::from(size.y),
                    usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                    mapped_at_creation: false,
                });
                RenderTarget {
                    size,
                    color_view: color.create_view(&Default::default()),
                    depth_view: depth.create_view(&Default::default()),
                    color,
                    readback,
                    padded_row,
                }
            },
        )?;
        self.target = Some(target);
        Ok(())
    }

    /// The draw of object `index` of `scene` in a pass with `projection`
    /// and `viewport`: its program, pipeline, buffers and bind group
    /// (`None` for a mesh with no triangles). A program's user block is
    /// made once, in `user_blocks`, and shared by its objects.
    fn prepare_draw(
        &mut self,
        scene: &Scene,
        index: usize,
        rotation: Rotation,
        projection: glam::Mat4,
        viewport: UVec2,
        user_blocks: &mut [Option<UserBlock>],
    ) -> Result<Option<Draw>, GpuError> {
        let object = &scene.objects[index];
        if object.lights.len() > MAX_LIGHTS {
            return Err(GpuError::TooManyLights {
                object: object.label.clone(),
                count: object.lights.len(),
                max: MAX_LIGHTS,
            });
        }
        let (key, rules, name) = program_of(scene, object)?;
        let is_user = matches!(key, ProgramKey::Glsl { .. });
        let program = self.program(key, &name)?;
        let layout = if object.wireframe { Layout::Corners } else { Layout::Indexed { rotation } };
        let mesh = self.mesh(&object.mesh, layout)?;
        if mesh.triangle_count() == 0 {
            return Ok(None);
        }
        let compiled = &self.programs[program];
        let attributes: Vec<(AttributeKind, AttributeSource)> = {
            let mut kinds: Vec<AttributeKind> = compiled.reflection.attributes.iter().map(|a| a.kind).collect();
            kinds.sort_by_key(|k| k.location());
            kinds.dedup();
            kinds
                .into_iter()
                .map(|k| {
                    (k, if mesh.attribute(k).is_some() { AttributeSource::Mesh } else { AttributeSource::Constant })
                })
                .collect()
        };
        if let Some(&(AttributeKind::Barycentric, AttributeSource::Constant)) =
            attributes.iter().find(|a| a.0 == AttributeKind::Barycentric)
        {
            return Err(GpuError::Unsupported {
                program: name,
                message: "`aBarycentric` exists only for wireframe objects (WireTeapot)".to_string(),
            });
        }
        let pipeline =
            self.pipelines.get(&self.gpu, compiled, &PipelineKey { program, attributes: attributes.clone() })?;
        let device = &self.gpu.device;
        let scene_program = object.program.filter(|_| is_user || compiled.reflection.uniform_block_size > 0);
        let user_buffer = match (scene_program, compiled.reflection.uniform_block_size) {
            (_, 0) => None,
            (None, size) => Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("ShadelabUniforms (unset)"),
                size: u64::from(size.max(16)),
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })),
            (Some(p), size) => {
                let slot = &mut user_blocks[p];
                if slot.as_ref().is_none_or(|b| b.program != program) {
                    *slot = Some(UserBlock {
                        program,
                        buffer: device.create_buffer(&wgpu::BufferDescriptor {
                            label: Some("ShadelabUniforms"),
                            size: u64::from(size.max(16)),
                            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                            mapped_at_creation: false,
                        }),
                    });
                }
                slot.as_ref().map(|b| b.buffer.clone())
            }
        };
        // The textures its sampler uniforms read: a user program's by
        // glman's rules, a built-in's `uTexUnit` the object's texture
        // (lowering checked it) or a white texel.
        let mut views = Vec::new();
        for sampler in &compiled.reflection.samplers {
            let view = match object.program.filter(|_| is_user) {
                Some(p) => self.textures.view_for(&self.gpu, scene, &scene.programs[p], sampler, object.target)?,
                None => match object.texture {
                    Some(unit) => self
                        .textures
                        .view_of_unit(&self.gpu, scene, unit, sampler.kind, &sampler.name, true)
                        .map_err(|message| GpuError::Unsupported { program: name.clone(), message })?,
                    None => self.textures.white(&self.gpu)?,
                },
            };
            views.push((sampler.texture_binding, sampler.sampler_binding, view));
        }
        let texture_sampler = (!views.is_empty()).then(|| self.textures.sampler(&self.gpu));
        let compiled = &self.programs[program];
        let device = &self.gpu.device;
        let (state, constants, bind_group) = self.gpu.scoped(
            || format!("the buffers of {}", object.label),
            || {
                let state = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("ShadelabState"),
                    size: std::mem::size_of::<GpuState>() as u64,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let constants = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("constant attributes"),
                    size: 32,
                    usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let surface = compiled.uses_surface.then(|| {
                    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("ShadelabSurface"),
                        contents: surface_block(object.mesh.surface.as_ref()).as_bytes(),
                        usage: wgpu::BufferUsages::UNIFORM,
                    })
                });
                let mut entries = vec![wgpu::BindGroupEntry { binding: 0, resource: state.as_entire_binding() }];
                if let Some(user) = &user_buffer {
                    entries.push(wgpu::BindGroupEntry { binding: 1, resource: user.as_entire_binding() });
                }
                if let Some(surface) = &surface {
                    entries.push(wgpu::BindGroupEntry { binding: 2, resource: surface.as_entire_binding() });
                }
                for (texture, sampler, view) in &views {
                    entries.push(wgpu::BindGroupEntry {
                        binding: *texture,
                        resource: wgpu::BindingResource::TextureView(view),
                    });
                    if let Some(s) = &texture_sampler {
                        entries.push(wgpu::BindGroupEntry {
                            binding: *sampler,
                            resource: wgpu::BindingResource::Sampler(s),
                        });
                    }
                }
                let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&object.label),
                    layout: &compiled.bind_group_layout,
                    entries: &entries,
                });
                (state, constants, bind_group)
            },
        )?;
        Ok(Some(Draw {
            object: index,
            program,
            user_program: object.program.filter(|_| is_user),
            rules,
            pipeline,
            bind_group,
            state,
            constants,
            mesh,
            attributes,
            projection,
            viewport,
            supersample: 1,
        }))
    }

    /// Uploads `scene` for drawing at the size and sample count of `options`.
    pub fn prepare(&mut self, scene: &Scene, options: &RenderOptions) -> Result<PreparedScene, GpuError> {
        let image = options.size.unwrap_or(scene.window_size);
        if image.x == 0
            || image.y == 0
            || image.x > shadelab_raster::render::MAX_SIZE
            || image.y > shadelab_raster::render::MAX_SIZE
        {
            return Err(RenderError::Size(image.x, image.y).into());
        }
        let factor = supersampling_factor(options.samples)?;
        let size = image * factor;
        let max = self.gpu.max_texture_side();
        if size.x > max || size.y > max {
            return Err(GpuError::TooLarge { width: size.x, height: size.y, max });
        }
        self.gpu.check("preparing a scene")?;
        // Meshes no scene holds any more (a reloaded file's old shapes) leave
        // the cache; the current scene's are held by its objects.
        // (The viewer's granularity slider makes a new mesh per step.)
        self.meshes.retain(|_, (mesh, _)| Arc::strong_count(mesh) > 1);
        self.textures.trim();
        self.textures.prepare_targets(&self.gpu, scene)?;
        let rotation = Rotation::between(scene.provoking, self.gpu.provoking_vertex());
        let mut user_blocks: Vec<Option<UserBlock>> = (0..scene.programs.len()).map(|_| None).collect();
        let mut draws = Vec::with_capacity(scene.objects.len());
        let mut passes = Vec::new();
        let mut scene_passes = scene.passes();
        if !scene_passes.iter().any(|p| p.target.is_none()) {
            // The window is cleared even when nothing is drawn into it.
            scene_passes.push(shadelab_scene::Pass { target: None, clear: false, objects: 0..0 });
        }
        for scene_pass in scene_passes {
            // The pass's viewport and projection: the window's, or its texture's.
            let viewport = match scene_pass.target {
                None => size,
                Some(unit) => self.textures.target(unit).expect("prepared above").size,
            };
            let projection = scene.camera.projection_matrix(viewport.x as f32 / viewport.y as f32);
            let first_draw = draws.len();
            for index in scene_pass.objects.clone() {
                if let Some(mut draw) =
                    self.prepare_draw(scene, index, rotation, projection, viewport, &mut user_blocks)?
                {
                    // The user's GLSL reads gl_FragCoord and derivatives in image
                    // pixels; the built-ins (wireframe's line width) stay in
                    // target pixels, as the CPU renderer draws them.
                    let window = scene_pass.target.is_none();
                    draw.supersample = if window && draw.user_program.is_some() { factor } else { 1 };
                    draws.push(draw);
                }
            }
            passes.push(PreparedPass {
                target: scene_pass.target,
                clear: scene_pass.clear,
                draws: first_draw..draws.len(),
            });
        }
        let background = shadelab_raster::to_rgba8(scene.background).map(|c| f64::from(c) / 255.0);
        // One note per user program drawn.
        let mut drawn = std::collections::BTreeMap::new();
        for draw in &draws {
            if let Some(p) = draw.user_program {
                drawn.insert(p, draw.program);
            }
        }
        let notes = (drawn.into_iter())
            .filter_map(|(p, compiled)| uniforms::undeclared(&scene.programs[p], &self.programs[compiled].reflection))
            .collect();
        let prepared = PreparedScene {
            size,
            factor,
            passes,
            clear: wgpu::Color { r: background[0], g: background[1], b: background[2], a: background[3] },
            triangles: draws.iter().map(|d| u64::from(d.mesh.triangle_count())).sum(),
            draws,
            user_blocks,
            notes,
        };
        self.ensure_target(size)?;
        self.update(&prepared, scene)?;
        Ok(prepared)
    }

    /// Rewrites every object's state block, constants and every program's
    /// user block from `scene` (the scene `prepared` was made from, with
    /// new values: a moved light, a slider).
    pub fn update(&self, prepared: &PreparedScene, scene: &Scene) -> Result<(), GpuError> {
        let queue = &self.gpu.queue;
        for draw in &prepared.draws {
            let viewport = Vec2::new(draw.viewport.x as f32, draw.viewport.y as f32);
            let object = &scene.objects[draw.object];
            let mut state = GpuState::new(
                scene.camera.view * object.model,
                draw.projection,
                object.model,
                object.color,
                viewport,
                &object.materials,
                &object.lights,
                &object.light_model,
                draw.rules,
            );
            state.supersample = draw.supersample as i32;
            queue.write_buffer(&draw.state, 0, state.as_bytes());
            let constants = [object.color, Vec4::ZERO];
            queue.write_buffer(&draw.constants, 0, bytemuck::cast_slice(&constants));
        }
        for (p, block) in prepared.user_blocks.iter().enumerate() {
            let Some(block) = block else { continue };
            let program = &scene.programs[p];
            let reflection = &self.programs[block.program].reflection;
            // glman's built-in `Timer`, unless the Program line sets it.
            let timer = UniformValue::Float(scene.timer.value);
            let bytes =
                uniforms::pack(reflection, |name| program.uniform(name).or((name == TIMER_UNIFORM).then_some(&timer)))
                    .map_err(|e| GpuError::at_uniform(scene, program, &e.name, e.to_string()))?;
            queue.write_buffer(&block.buffer, 0, &bytes);
        }
        Ok(())
    }

    /// Sets one user uniform of scene program `program` (an index into
    /// `Scene::programs`): one buffer write, whatever the scene's size.
    /// Returns whether the program's shaders declare the uniform.
    pub fn set_uniform(
        &self,
        prepared: &PreparedScene,
        program: usize,
        name: &str,
        value: &UniformValue,
    ) -> Result<bool, GpuError> {
        let Some(Some(block)) = prepared.user_blocks.get(program) else { return Ok(false) };
        let compiled = &self.programs[block.program];
        let Some(field) = compiled.reflection.uniform(name) else { return Ok(false) };
        let bytes = uniforms::encode_field(field, value)
            .map_err(|e| GpuError::Unsupported { program: compiled.name.clone(), message: e.to_string() })?;
        self.gpu.queue.write_buffer(&block.buffer, u64::from(field.offset), &bytes);
        Ok(true)
    }

    /// Sets glman's `Timer` uniform to `value` in every program that
    /// declares it and whose `Program` line does not set it: one buffer
    /// write per such program. A viewer calls this each frame with
    /// [`shadelab_scene::Timer::at`] of the time since it started.
    pub fn set_timer(&self, prepared: &PreparedScene, scene: &Scene, value: f32) -> Result<(), GpuError> {
        for (p, block) in prepared.user_blocks.iter().enumerate() {
            if block.is_none() {
                continue;
            }
            if scene.programs.get(p).is_some_and(|program| program.uniform(TIMER_UNIFORM).is_some()) {
                continue;
            }
            self.set_uniform(prepared, p, TIMER_UNIFORM, &UniformValue::Float(value))?;
        }
        Ok(())
    }

    /// Textures uploaded so far (images and noise; each cache miss uploads one).
    pub fn textures_uploaded(&self) -> u64 {
        self.textures.uploads()
    }

    /// Encodes and submits one frame of `prepared` and waits for it;
    /// `time_gpu` adds timestamp queries around the pass where the adapter
    /// has them.
    pub fn frame(&mut self, prepared: &PreparedScene, time_gpu: bool) -> Result<FrameTiming, GpuError> {
        let time_gpu = time_gpu && self.gpu.has_timestamps();
        if time_gpu && self.timer.is_none() {
            let device = &self.gpu.device;
            self.timer = Some(Timer {
                queries: device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("frame timestamps"),
                    ty: wgpu::QueryType::Timestamp,
                    count: 2,
                }),
                resolve: device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamps"),
                    size: 16,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                }),
                read: device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamps read"),
                    size: 16,
                    usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                    mapped_at_creation: false,
                }),
            });
        }
        let target = self.target.as_ref().filter(|t| t.size == prepared.size).ok_or_else(|| GpuError::Validation {
            during: "drawing a frame".to_string(),
            message: "the scene was prepared for another target size; prepare it again".to_string(),
        })?;
        let timer = self.timer.as_ref().filter(|_| time_gpu);
        let start = Instant::now();
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        // Each target starts the frame cleared (the window to the background,
        // a render target to transparent black), and again at a `Clear`.
        let mut targets: Vec<u32> = prepared.passes.iter().filter_map(|p| p.target).collect();
        targets.sort_unstable();
        targets.dedup();
        for unit in targets {
            if let Some(t) = self.textures.target(unit) {
                t.clear_sampled(&mut encoder);
            }
        }
        let mut started: Vec<Option<u32>> = Vec::new();
        let last = prepared.passes.len().saturating_sub(1);
        for (i, scene_pass) in prepared.passes.iter().enumerate() {
            let first_use = !started.contains(&scene_pass.target);
            started.push(scene_pass.target);
            let (color_view, depth_view, initial) = match scene_pass.target {
                None => (&target.color_view, &target.depth_view, prepared.clear),
                Some(unit) => {
                    let t = self.textures.target(unit).ok_or_else(|| GpuError::Validation {
                        during: "drawing a frame".to_string(),
                        message: format!("the render target of texture unit {unit} is gone; prepare the scene again"),
                    })?;
                    (&t.color_view, &t.depth_view, wgpu::Color::TRANSPARENT)
                }
            };
            let (color_load, depth_load) = if scene_pass.clear {
                (wgpu::LoadOp::Clear(prepared.clear), wgpu::LoadOp::Clear(1.0))
            } else if first_use {
                (wgpu::LoadOp::Clear(initial), wgpu::LoadOp::Clear(1.0))
            } else {
                (wgpu::LoadOp::Load, wgpu::LoadOp::Load)
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: color_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: color_load, store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: depth_view,
                    depth_ops: Some(wgpu::Operations { load: depth_load, store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: timer.map(|t| wgpu::RenderPassTimestampWrites {
                    query_set: &t.queries,
                    beginning_of_pass_write_index: (i == 0).then_some(0),
                    end_of_pass_write_index: (i == last).then_some(1),
                }),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            for draw in &prepared.draws[scene_pass.draws.clone()] {
                pass.set_pipeline(&draw.pipeline);
                pass.set_bind_group(0, &draw.bind_group, &[]);
                for (slot, &(kind, source)) in draw.attributes.iter().enumerate() {
                    match source {
                        AttributeSource::Mesh => {
                            let buffer = draw.mesh.attribute(kind).expect("checked when prepared");
                            pass.set_vertex_buffer(slot as u32, buffer.slice(..));
                        }
                        AttributeSource::Constant => {
                            let offset = constant_offset(kind);
                            pass.set_vertex_buffer(slot as u32, draw.constants.slice(offset..offset + 16));
                        }
                    }
                }
                match &draw.mesh.indices {
                    Some((indices, count)) => {
                        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
                        pass.draw_indexed(0..*count, 0, 0..1);
                    }
                    None => pass.draw(0..draw.mesh.vertex_count, 0..1),
                }
            }
            drop(pass);
            if let Some(unit) = scene_pass.target {
                // What later passes sample: the image with OpenGL's row order.
                self.textures.target(unit).expect("found above").copy_turned(&mut encoder);
            }
        }
        if let Some(t) = timer {
            encoder.resolve_query_set(&t.queries, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.read, 0, 16);
        }
        let commands = encoder.finish();
        let submission = self.gpu.scoped(|| "submitting a frame".to_string(), || self.gpu.queue.submit([commands]))?;
        let encode = start.elapsed();
        let (sender, receiver) = std::sync::mpsc::channel();
        if let Some(t) = timer {
            t.read.slice(..).map_async(wgpu::MapMode::Read, move |r| {
                sender.send(r).ok();
            });
        }
        let waited = Instant::now();
        self.gpu.wait(submission, "drawing a frame")?;
        let wait = waited.elapsed();
        let gpu = match timer {
            None => None,
            Some(t) => {
                receiver
                    .recv_timeout(crate::device::WAIT_TIMEOUT)
                    .map_err(|e| GpuError::Readback(e.to_string()))?
                    .map_err(|e| GpuError::Readback(e.to_string()))?;
                let ticks: [u64; 2] = {
                    let view = t.read.slice(..).get_mapped_range().map_err(|e| GpuError::Readback(e.to_string()))?;
                    bytemuck::pod_read_unaligned(&view[..16])
                };
                t.read.unmap();
                let period = f64::from(self.gpu.queue.get_timestamp_period());
                Some(Duration::from_nanos((ticks[1].saturating_sub(ticks[0]) as f64 * period) as u64))
            }
        };
        Ok(FrameTiming { encode, gpu, wait })
    }

    /// Copies the last frame drawn for `prepared` back and resolves its
    /// supersampling.
    pub fn read(&mut self, prepared: &PreparedScene) -> Result<Image, GpuError> {
        let target = self
            .target
            .as_ref()
            .filter(|t| t.size == prepared.size)
            .ok_or_else(|| GpuError::Readback("the scene was prepared for another target size".to_string()))?;
        let size = target.size;
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("readback") });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target.color,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &target.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(target.padded_row),
                    rows_per_image: Some(size.y),
                },
            },
            wgpu::Extent3d { width: size.x, height: size.y, depth_or_array_layers: 1 },
        );
        let submission = self.gpu.queue.submit([encoder.finish()]);
        let (sender, receiver) = std::sync::mpsc::channel();
        target.readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            sender.send(r).ok();
        });
        self.gpu.wait(submission, "reading the image back")?;
        receiver
            .recv_timeout(crate::device::WAIT_TIMEOUT)
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let row = size.x as usize * 4;
        let mut rgba = Vec::with_capacity(row * size.y as usize);
        {
            let view = target.readback.slice(..).get_mapped_range().map_err(|e| GpuError::Readback(e.to_string()))?;
            for y in 0..size.y as usize {
                let start = y * target.padded_row as usize;
                rgba.extend_from_slice(&view[start..start + row]);
            }
        }
        target.readback.unmap();
        Ok(Image::from_rgba8(size.x, size.y, rgba).downsample(prepared.factor))
    }
}
