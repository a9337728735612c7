//! Preparing a scene: takes a [`Scene`] and [`RenderOptions`], gives a
//! [`PreparedScene`] (every object's program, pipeline, buffers and bind
//! group, grouped in passes) and the render target of its size; rewrites
//! the prepared blocks when the scene's values change.
//!
//! # Per object, as the CPU renderer does it
//!
//! Each object gets the program the CPU renderer would run (a `WireTeapot`
//! the wireframe program; a built-in its shader pair from `shaders/`, with
//! fixed-function forced to OpenGL's rules; no program fixed-function
//! OpenGL; the user's GLSL translated by [`shadelab_glsl`]), its state block
//! (binding 0, [`StateBlock`]: matrices from the camera and its model matrix,
//! its materials, lights already in eye space, light model, rules, and the
//! viewport in target pixels), and its program's user block (binding 1,
//! see [`shadelab_render::blocks`]), and the textures its samplers read (a
//! built-in's `uTexUnit` the object's texture or a white texel). Objects are
//! drawn in scene order, one pass per `Scene::passes` entry (see
//! `super::frame`), each pass with the projection of its target's aspect
//! (`Camera::projection_matrix`).

use std::sync::Arc;

use glam::{UVec2, Vec2, Vec4};
use shadelab_geometry::{Mesh, Surface};
use shadelab_glsl::AttributeKind;
use shadelab_glsl::state::{GpuSurface, MAX_LIGHTS, StateBlock, surface_kind};
use shadelab_light::Rules;
use shadelab_render::blocks::{state_block, user_block};
use shadelab_render::texture::SamplerState;
use shadelab_render::{ObjectProgram, ProgramSources, RenderError, RenderOptions, uniforms};
use shadelab_scene::{Object, ObjectId, ProgramId, Scene, TIMER_UNIFORM, UniformValue};
use wgpu::util::DeviceExt;

use super::{RenderTarget, Renderer};
use crate::GpuError;
use crate::attributes::AttributeSource;
use crate::geometry_stage::{GeometryDraw, GeometryInputs};
use crate::mesh::{Layout, MeshBuffers, Rotation};
use crate::program::{COLOR_FORMAT, CompiledProgram, DEPTH_FORMAT, PipelineKey, ProgramKey};
use crate::tessellation::{TessellationDraw, TessellationInputs};

/// One object's draw.
#[derive(Debug)]
pub(super) struct Draw {
    object: ObjectId,
    /// The compiled program (an index into `Renderer::programs`).
    program: usize,
    /// The scene program, when it is the user's GLSL (not a built-in).
    user_program: Option<ProgramId>,
    rules: Rules,
    pub(super) pipeline: wgpu::RenderPipeline,
    pub(super) bind_group: wgpu::BindGroup,
    state: wgpu::Buffer,
    pub(super) constants: wgpu::Buffer,
    pub(super) mesh: Arc<MeshBuffers>,
    pub(super) attributes: Vec<(AttributeKind, AttributeSource)>,
    /// Its pass's projection and viewport (the window's or a render target's).
    projection: glam::Mat4,
    viewport: UVec2,
    /// Target pixels per image pixel along a side: the supersampling factor
    /// in the window's pass, 1 in a render target's.
    supersample: u32,
    /// Its geometry stage, when its program has a geometry shader (and no
    /// tessellation shaders: see [`Draw::geometry`]).
    geometry: Option<Arc<GeometryDraw>>,
    /// Its tessellation stages, when its program has tessellation shaders.
    pub(super) tessellation: Option<TessellationDraw>,
}

impl Draw {
    /// Its geometry stage: its own, or after tessellation shaders the one
    /// over the primitives the tessellator made for the last levels.
    pub(super) fn geometry(&self) -> Option<Arc<GeometryDraw>> {
        self.geometry.clone().or_else(|| self.tessellation.as_ref().and_then(|t| t.geometry()))
    }
}

/// A run of draws into one target ([`shadelab_scene::Scene::passes`]).
#[derive(Debug)]
pub(super) struct PreparedPass {
    /// The window, or a `RenderToTexture` texture (its index in `Scene::textures`).
    pub(super) target: Option<usize>,
    /// Whether it begins with `Clear`.
    pub(super) clear: bool,
    /// Its draws, indices into `PreparedScene::draws`.
    pub(super) draws: std::ops::Range<usize>,
}

/// A program's user block, shared by the objects that use the program.
#[derive(Debug)]
struct UserBlock {
    program: usize,
    buffer: wgpu::Buffer,
}

/// The textures a draw's samplers read, as (texture binding, sampler
/// binding, view, sampler).
struct SamplerBindings {
    views: Vec<(u32, u32, wgpu::TextureView, wgpu::Sampler)>,
}

/// A scene uploaded for drawing: buffers, bind groups and pipelines.
#[derive(Debug)]
pub struct PreparedScene {
    pub(super) size: UVec2,
    pub(super) factor: u32,
    pub(super) passes: Vec<PreparedPass>,
    pub(super) clear: wgpu::Color,
    pub(super) draws: Vec<Draw>,
    /// Per scene program (index into `Scene::programs`).
    user_blocks: Vec<Option<UserBlock>>,
    triangles: u64,
    notes: Vec<String>,
    warnings: Vec<String>,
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
    /// (A tessellated draw's are those the tessellator made for the last
    /// frame drawn.)
    pub fn triangles(&self) -> u64 {
        self.triangles + self.tessellated_primitives()
    }

    /// What a user should know of the scene's GLSL programs: uniforms their
    /// `Program` lines set that the shaders do not declare.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Where the scene's GLSL was read more leniently than GLSL's rules, as
    /// the drivers glman runs on read it (`file:line:col: message`).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Bytes of the geometry stages' intermediate buffers (vertex records,
    /// emitted vertices, draw indices), all objects together.
    pub fn geometry_bytes(&self) -> u64 {
        let geometry = self.draws.iter().filter_map(|d| d.geometry()).map(|g| g.bytes);
        geometry.chain(self.draws.iter().filter_map(|d| d.tessellation.as_ref()).map(|t| t.bytes)).sum()
    }

    /// Chunks the geometry stages process per frame, all objects together.
    pub fn geometry_chunks(&self) -> usize {
        self.draws.iter().filter_map(|d| d.geometry()).map(|g| g.chunk_count()).sum()
    }

    /// Primitives the tessellator generated for the last frame drawn, all
    /// objects together.
    pub fn tessellated_primitives(&self) -> u64 {
        self.draws.iter().filter_map(|d| d.tessellation.as_ref()).map(|t| t.primitives()).sum()
    }

    /// The tessellation levels of draw `draw`'s patches in the last frame
    /// (outer 4, inner 2 each), as its control shader wrote them.
    pub fn tessellation_levels(&self, draw: usize) -> Option<Vec<[f32; 6]>> {
        self.draws.get(draw)?.tessellation.as_ref().map(|t| t.levels())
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

/// The program `object` is drawn with ([`ObjectProgram::of`], as the CPU
/// renderer chooses it), its rules, and a name for messages.
fn program_of(scene: &Scene, object: &Object) -> Result<(ProgramKey, Rules, String), GpuError> {
    let name = |builtin: &str| object.program.map_or(builtin.to_string(), |p| scene.program(p).name.clone());
    Ok(match ObjectProgram::of(scene, object) {
        ObjectProgram::Wireframe { rules, .. } => (ProgramKey::Builtin("wireframe"), rules, "wireframe".to_string()),
        ObjectProgram::Builtin { shading, rules } => (ProgramKey::Builtin(shading.name()), rules, name(shading.name())),
        ObjectProgram::Glsl(p) => {
            let sources = ProgramSources::of(scene, p).expect("a GLSL program").map_err(RenderError::Shader)?;
            (ProgramKey::Glsl(Box::new(sources)), Rules::OPENGL, scene.program(p).name.clone())
        }
    })
}

/// What the geometry and tessellation stages of one draw are made from.
struct MiddleStages<'a> {
    scene: &'a Scene,
    object: &'a Object,
    /// The program's name, for messages.
    name: &'a str,
    mesh: &'a MeshBuffers,
    attributes: &'a [(AttributeKind, AttributeSource)],
    constants: &'a wgpu::Buffer,
    rotation: Rotation,
}

impl MiddleStages<'_> {
    /// Whether OpenGL's provoking vertex is the first (`ProvokingVertex first`).
    fn provoking_first(&self) -> bool {
        self.scene.provoking == shadelab_scene::ProvokingVertex::First
    }
}

/// `GeometryParams::rotation` for a rotation of the index triples.
fn rotation_code(rotation: Rotation) -> u32 {
    match rotation {
        Rotation::None => 0,
        Rotation::LastFirst => 1,
        Rotation::FirstLast => 2,
    }
}

/// The attributes `compiled` reads, by location, each from the mesh when
/// it has it and else from the object's constants; `aBarycentric` must
/// come from the mesh (only wireframe corners have it).
fn attribute_sources(
    compiled: &CompiledProgram,
    mesh: &MeshBuffers,
    name: &str,
) -> Result<Vec<(AttributeKind, AttributeSource)>, GpuError> {
    let mut kinds: Vec<AttributeKind> = compiled.reflection.attributes.iter().map(|a| a.kind).collect();
    kinds.sort_by_key(|k| k.location());
    kinds.dedup();
    let attributes: Vec<(AttributeKind, AttributeSource)> = kinds
        .into_iter()
        .map(|k| (k, if mesh.attribute(k).is_some() { AttributeSource::Mesh } else { AttributeSource::Constant }))
        .collect();
    if let Some(&(AttributeKind::Barycentric, AttributeSource::Constant)) =
        attributes.iter().find(|a| a.0 == AttributeKind::Barycentric)
    {
        return Err(GpuError::Unsupported {
            program: name.to_string(),
            message: "`aBarycentric` exists only for wireframe objects (WireTeapot)".to_string(),
        });
    }
    Ok(attributes)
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

/// The entries of a draw's bind group 0: the state block (0), the user
/// block (1) and the surface block (2) where there are, then each
/// sampler's texture and sampler.
fn bind_group_entries<'a>(
    state: &'a wgpu::Buffer,
    user: Option<&'a wgpu::Buffer>,
    surface: Option<&'a wgpu::Buffer>,
    textures: &'a SamplerBindings,
) -> Vec<wgpu::BindGroupEntry<'a>> {
    let mut entries = vec![wgpu::BindGroupEntry { binding: 0, resource: state.as_entire_binding() }];
    if let Some(user) = user {
        entries.push(wgpu::BindGroupEntry { binding: 1, resource: user.as_entire_binding() });
    }
    if let Some(surface) = surface {
        entries.push(wgpu::BindGroupEntry { binding: 2, resource: surface.as_entire_binding() });
    }
    for (texture, sampler, view, s) in &textures.views {
        entries.push(wgpu::BindGroupEntry { binding: *texture, resource: wgpu::BindingResource::TextureView(view) });
        entries.push(wgpu::BindGroupEntry { binding: *sampler, resource: wgpu::BindingResource::Sampler(s) });
    }
    entries
}

/// A uniform buffer of a user block of `size` bytes (at least 16).
fn user_block_buffer(device: &wgpu::Device, label: &str, size: u32) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: u64::from(size.max(16)),
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

impl Renderer {
    /// Uploads `scene` for drawing at the size and sample count of `options`.
    pub fn prepare(&mut self, scene: &Scene, options: &RenderOptions) -> Result<PreparedScene, GpuError> {
        let (size, factor) = self.checked_size(scene, options)?;
        self.gpu.check("preparing a scene")?;
        // Meshes no scene holds any more (a reloaded file's old shapes) leave
        // the cache; the current scene's are held by its objects.
        // (The viewer's granularity slider makes a new mesh per step.)
        self.meshes.retain(|_, (mesh, _)| Arc::strong_count(mesh) > 1);
        self.textures.trim();
        self.textures.take_notes(); // a failed prepare may have left some
        self.textures.prepare_targets(&self.gpu, scene)?;
        let mut user_blocks: Vec<Option<UserBlock>> = (0..scene.programs.len()).map(|_| None).collect();
        let (draws, passes) = self.prepare_passes(scene, size, factor, &mut user_blocks)?;
        let background = shadelab_render::to_rgba8(scene.background).map(|c| f64::from(c) / 255.0);
        let (warnings, mut notes) = self.program_report(scene, &draws);
        notes.extend(self.textures.take_notes());
        let prepared = PreparedScene {
            size,
            factor,
            passes,
            clear: wgpu::Color { r: background[0], g: background[1], b: background[2], a: background[3] },
            triangles: draws
                .iter()
                .filter(|d| d.tessellation.is_none())
                .map(|d| u64::from(d.mesh.triangle_count()))
                .sum(),
            draws,
            user_blocks,
            notes,
            warnings,
        };
        self.ensure_target(size)?;
        self.update(&prepared, scene)?;
        Ok(prepared)
    }

    /// The render target's size for `options` (the image size times the
    /// supersampling factor) and the factor, checked as the CPU renderer
    /// checks them ([`shadelab_render::resolve`]) and against the device's
    /// largest texture.
    fn checked_size(&self, scene: &Scene, options: &RenderOptions) -> Result<(UVec2, u32), GpuError> {
        let (image, factor) = shadelab_render::resolve(scene, options)?;
        let size = image * factor;
        let max = self.gpu.max_texture_side();
        if size.x > max || size.y > max {
            return Err(GpuError::TooLarge { width: size.x, height: size.y, max });
        }
        Ok((size, factor))
    }

    /// The draws of `scene`, pass by pass (`Scene::passes`, plus a pass into
    /// the window when none draws there), and the passes that hold them.
    fn prepare_passes(
        &mut self,
        scene: &Scene,
        size: UVec2,
        factor: u32,
        user_blocks: &mut [Option<UserBlock>],
    ) -> Result<(Vec<Draw>, Vec<PreparedPass>), GpuError> {
        let rotation = Rotation::between(scene.provoking, self.gpu.provoking_vertex());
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
            for id in scene_pass.object_ids() {
                if let Some(mut draw) = self.prepare_draw(scene, id, rotation, projection, viewport, user_blocks)? {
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
        Ok((draws, passes))
    }

    /// The translator's warnings and the undeclared-uniform notes of the
    /// user programs `draws` draw with ([`shadelab_render::program_report`]).
    fn program_report(&self, scene: &Scene, draws: &[Draw]) -> (Vec<String>, Vec<String>) {
        let drawn = (draws.iter())
            .filter_map(|d| d.user_program.map(|p| (p, &self.programs[d.program])))
            .map(|(p, compiled)| (p, (compiled.warnings.clone(), &compiled.reflection)))
            .collect();
        shadelab_render::program_report(scene, &drawn)
    }

    /// The compiled program for `key`, compiling it on first use.
    fn program(&mut self, key: ProgramKey, name: &str) -> Result<usize, GpuError> {
        if let Some(&i) = self.program_index.get(&key) {
            return Ok(i);
        }
        let program = match &key {
            ProgramKey::Builtin(builtin) => shadelab_glsl::builtin(builtin)?,
            ProgramKey::Glsl(sources) => sources.translate()?,
        };
        let compiled = CompiledProgram::new(&self.gpu, name, &program)?;
        self.programs.push(compiled);
        let index = self.programs.len() - 1;
        self.program_index.insert(key, index);
        Ok(index)
    }

    /// The buffers of `mesh` in `layout`, uploaded on first use.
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

    /// Makes the window's colour, depth and readback buffers at `size`,
    /// keeping them when they are that size already.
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

    /// The draw of object `id` of `scene` in a pass with `projection`
    /// and `viewport`: its program, pipeline, buffers and bind group
    /// (`None` for a mesh with no triangles). A program's user block is
    /// made once, in `user_blocks`, and shared by its objects.
    fn prepare_draw(
        &mut self,
        scene: &Scene,
        id: ObjectId,
        rotation: Rotation,
        projection: glam::Mat4,
        viewport: UVec2,
        user_blocks: &mut [Option<UserBlock>],
    ) -> Result<Option<Draw>, GpuError> {
        let object = scene.object(id);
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
        let mesh = self.mesh(&object.mesh, self.layout(object, program, is_user, rotation))?;
        if mesh.is_empty() {
            return Ok(None);
        }
        let compiled = &self.programs[program];
        let attributes = attribute_sources(compiled, &mesh, &name)?;
        let key = match (&compiled.geometry, &compiled.tessellation) {
            (Some(g), _) => PipelineKey { program, attributes: Vec::new(), primitive: g.primitive() },
            (_, Some(t)) => PipelineKey { program, attributes: Vec::new(), primitive: t.primitive() },
            _ => PipelineKey { program, attributes: attributes.clone(), primitive: mesh.primitive },
        };
        let pipeline = self.pipelines.get(&self.gpu, compiled, &key)?;
        let user_buffer = self.user_buffer(object, is_user, program, user_blocks);
        let user_program = object.program.filter(|_| is_user);
        let textures = self.sampler_bindings(scene, object, user_program, program, &name)?;
        let (state, constants, bind_group) = self.bind_object(object, program, user_buffer.as_ref(), &textures)?;
        let stages = MiddleStages {
            scene,
            object,
            name: &name,
            mesh: &mesh,
            attributes: &attributes,
            constants: &constants,
            rotation,
        };
        let (geometry, tessellation) =
            (self.geometry_draw(program, &stages)?, self.tessellation_draw(program, &stages)?);
        let attributes = if geometry.is_some() || tessellation.is_some() { Vec::new() } else { attributes };
        Ok(Some(Draw {
            object: id,
            program,
            user_program,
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
            geometry: geometry.map(Arc::new),
            tessellation,
        }))
    }

    /// How `object`'s mesh is laid out for compiled program `program`:
    /// patches for tessellation, adjacency for a geometry shader that takes
    /// it, edges or corners for a wire shape, else indexed triangles (turned
    /// by `rotation` unless a middle stage sees them: a geometry shader sees
    /// each primitive's vertices in OpenGL's order).
    fn layout(&self, object: &Object, program: usize, is_user: bool, rotation: Rotation) -> Layout {
        let geometry = self.programs[program].geometry.as_ref();
        let tessellated = self.programs[program].tessellation.is_some();
        let input_rotation = if geometry.is_some() || tessellated { Rotation::None } else { rotation };
        match (object.wireframe, is_user) {
            _ if tessellated => Layout::Patches,
            _ if geometry.is_some_and(|g| g.takes_adjacency()) => Layout::Adjacency,
            (true, true) => Layout::Edges { rotation: input_rotation },
            (true, false) => Layout::Corners,
            (false, _) => Layout::Indexed { rotation: input_rotation },
        }
    }

    /// The geometry stage of compiled program `program` for the draw, when
    /// it has one and no tessellation stages (after them the geometry stage
    /// runs over the tessellator's primitives, made anew with each frame's
    /// levels).
    fn geometry_draw(&self, program: usize, stages: &MiddleStages) -> Result<Option<GeometryDraw>, GpuError> {
        let compiled = &self.programs[program];
        let (Some(pipelines), None) = (&compiled.geometry, &compiled.tessellation) else { return Ok(None) };
        let inputs = GeometryInputs {
            pipelines,
            program: stages.name,
            mesh: stages.mesh,
            attributes: stages.attributes,
            constants: stages.constants,
            provoking_first: stages.provoking_first(),
            rotation: rotation_code(stages.rotation),
        };
        let what = || format!("the geometry stage of {}", stages.object.label);
        Ok(Some(self.gpu.scoped(what, || GeometryDraw::new(&self.gpu, &inputs))??))
    }

    /// The tessellation stages of compiled program `program` for the draw
    /// (and the geometry stage after them), when it has them.
    fn tessellation_draw(&self, program: usize, stages: &MiddleStages) -> Result<Option<TessellationDraw>, GpuError> {
        let compiled = &self.programs[program];
        let Some(pipelines) = &compiled.tessellation else { return Ok(None) };
        let order = (stages.provoking_first(), rotation_code(stages.rotation));
        let inputs = TessellationInputs {
            pipelines,
            program: stages.name,
            mesh: stages.mesh,
            attributes: stages.attributes,
            constants: stages.constants,
            geometry: compiled.geometry.as_ref().map(|g| (g, order)),
        };
        let what = || format!("the tessellation stages of {}", stages.object.label);
        Ok(Some(self.gpu.scoped(what, || TessellationDraw::new(&self.gpu, &inputs))??))
    }

    /// The user block `object` binds at 1 (`None` when its program has
    /// none): its scene program's, made once in `user_blocks` and shared,
    /// or, for a built-in with no `Program` line, one of its own left unset.
    fn user_buffer(
        &self,
        object: &Object,
        is_user: bool,
        program: usize,
        user_blocks: &mut [Option<UserBlock>],
    ) -> Option<wgpu::Buffer> {
        let size = self.programs[program].reflection.uniform_block_size;
        let scene_program = object.program.filter(|_| is_user || size > 0);
        let device = &self.gpu.device;
        match (scene_program, size) {
            (_, 0) => None,
            (None, size) => Some(user_block_buffer(device, "ShadelabUniforms (unset)", size)),
            (Some(p), size) => {
                let slot = &mut user_blocks[p.0];
                if slot.as_ref().is_none_or(|b| b.program != program) {
                    *slot = Some(UserBlock { program, buffer: user_block_buffer(device, "ShadelabUniforms", size) });
                }
                slot.as_ref().map(|b| b.buffer.clone())
            }
        }
    }

    /// The textures the sampler uniforms of `program` read for `object`: a
    /// user program's (`user_program`) by glman's rules, a built-in's
    /// `uTexUnit` the object's texture (lowering checked it) or a white
    /// texel.
    fn sampler_bindings(
        &mut self,
        scene: &Scene,
        object: &Object,
        user_program: Option<ProgramId>,
        program: usize,
        name: &str,
    ) -> Result<SamplerBindings, GpuError> {
        let mut views = Vec::new();
        for sampler in &self.programs[program].reflection.samplers {
            let (view, with) = match user_program {
                Some(p) => self.textures.view_for(&self.gpu, scene, object, scene.program(p), sampler)?,
                None => match object.texture {
                    Some(unit) => self
                        .textures
                        .view_of_unit(&self.gpu, scene, object, unit, sampler, true, false)
                        .map(|(view, with, _)| (view, with)) // lowering checks a built-in's unit has a texture
                        .map_err(|message| GpuError::Unsupported { program: name.to_string(), message })?,
                    None => (self.textures.white(&self.gpu)?, self.textures.sampler(&self.gpu, SamplerState::GLMAN)),
                },
            };
            views.push((sampler.texture_binding, sampler.sampler_binding, view, with));
        }
        Ok(SamplerBindings { views })
    }

    /// `object`'s state block and constant attributes (written later by
    /// [`Renderer::update`]), and its bind group for `program`, with the
    /// surface block when the program samples one.
    fn bind_object(
        &self,
        object: &Object,
        program: usize,
        user: Option<&wgpu::Buffer>,
        textures: &SamplerBindings,
    ) -> Result<(wgpu::Buffer, wgpu::Buffer, wgpu::BindGroup), GpuError> {
        let compiled = &self.programs[program];
        let device = &self.gpu.device;
        self.gpu.scoped(
            || format!("the buffers of {}", object.label),
            || {
                let state = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("ShadelabState"),
                    size: std::mem::size_of::<StateBlock>() as u64,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let constants = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("constant attributes"),
                    size: 32,
                    // STORAGE: a geometry stage's vertex shader reads constants there.
                    usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let surface = compiled.uses_surface.then(|| {
                    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("ShadelabSurface"),
                        contents: surface_block(object.mesh.surface.as_ref()).as_bytes(),
                        usage: wgpu::BufferUsages::UNIFORM,
                    })
                });
                let entries = bind_group_entries(&state, user, surface.as_ref(), textures);
                let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&object.label),
                    layout: &compiled.bind_group_layout,
                    entries: &entries,
                });
                (state, constants, bind_group)
            },
        )
    }

    /// Rewrites every object's state block, constants and every program's
    /// user block from `scene` (the scene `prepared` was made from, with
    /// new values: a moved light, a slider).
    pub fn update(&self, prepared: &PreparedScene, scene: &Scene) -> Result<(), GpuError> {
        let queue = &self.gpu.queue;
        for draw in &prepared.draws {
            let viewport = Vec2::new(draw.viewport.x as f32, draw.viewport.y as f32);
            let object = scene.object(draw.object);
            let state = state_block(scene, object, draw.projection, viewport, draw.rules, draw.supersample);
            queue.write_buffer(&draw.state, 0, state.as_bytes());
            let constants = [object.color, Vec4::ZERO];
            queue.write_buffer(&draw.constants, 0, bytemuck::cast_slice(&constants));
        }
        for (p, block) in prepared.user_blocks.iter().enumerate() {
            let Some(block) = block else { continue };
            let bytes = user_block(scene, ProgramId(p), &self.programs[block.program].reflection)?;
            queue.write_buffer(&block.buffer, 0, &bytes);
        }
        Ok(())
    }

    /// Sets one user uniform of scene program `program`: one buffer write, whatever the scene's size.
    /// Returns whether the program's shaders declare the uniform.
    pub fn set_uniform(
        &self,
        prepared: &PreparedScene,
        program: ProgramId,
        name: &str,
        value: &UniformValue,
    ) -> Result<bool, GpuError> {
        let Some(Some(block)) = prepared.user_blocks.get(program.0) else { return Ok(false) };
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
            self.set_uniform(prepared, ProgramId(p), TIMER_UNIFORM, &UniformValue::Float(value))?;
        }
        Ok(())
    }
}
