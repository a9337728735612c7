//! The viewer's render cache: the [`Backend`] that draws each half of the
//! view, the scenes it keeps prepared on the GPU, and what the shown images
//! were made from.
//!
//! On the GPU each half's scene stays prepared: when only values changed (a
//! slider, the view) a frame rewrites the uniform buffers and draws; only a
//! change of its [`Structure`] (meshes, programs, texture units, size)
//! prepares the scene again, and pipelines and meshes stay cached in the
//! renderer even then. The CPU renderer keeps nothing between frames.
//!
//! A frame in which nothing a [`ShownKey`] holds changed renders nothing:
//! it repaints the [`Shown`] images.
//!
//! When the GPU renderer runs on the window's own device (the viewer opens
//! it through eframe), a frame is shown without a round trip: the
//! renderer's colour texture is copied, on the device, into the half's
//! [`NativeDisplay`] texture, which egui draws directly. Pixels come back to
//! the CPU only where they are needed: the difference view, `F12`.

use std::sync::Arc;

use eframe::egui::mutex::RwLock;

use eframe::egui::{TextureHandle, TextureId};
use eframe::{egui_wgpu, wgpu};
use glam::UVec2;
use shadelab_gpu::PreparedScene;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Object, Program, ProgramSource, Scene, UniformValue};

use super::controls::ViewControls;
use crate::look::Look;
use crate::renderer::Backend;

/// The backend and, on the GPU, each half's prepared scene.
pub struct RenderCache {
    backend: Backend,
    /// Where frames are shown from the device, when the renderer runs on
    /// the window's.
    display: Option<NativeDisplay>,
    /// Per half (left, right): the scene prepared on the GPU, if any.
    prepared: Box<[Option<Prepared>; 2]>,
    /// Scenes prepared so far (a slider should prepare none).
    prepares: u64,
    /// On the CPU: the translator's warnings and the notes on the user's
    /// programs (`shadelab_raster::program_notes`), and the count of file
    /// reads they were made at (a reload makes them anew).
    cpu_reported: Option<(u64, Vec<String>, Vec<String>)>,
}

/// A scene prepared on the GPU, with what it was prepared from.
struct Prepared {
    structure: Structure,
    scene: PreparedScene,
}

/// What decides whether a prepared scene can be reused: everything its bind
/// groups and passes are made from.
#[derive(Debug, Clone, PartialEq)]
pub struct Structure {
    /// How many times the files were read (a shader edit needs its program
    /// built again).
    loads: u64,
    /// The image size.
    size: UVec2,
    /// Each program's source, and for the user's GLSL its integer uniforms
    /// (a sampler's texture unit is one: another unit needs another bind group).
    programs: Vec<(ProgramSource, Vec<i32>)>,
    /// Each object's part.
    objects: Vec<ObjectStructure>,
}

/// What of one object a prepared scene is made from.
#[derive(Debug, Clone, PartialEq)]
struct ObjectStructure {
    /// The mesh, by identity (the address of its shared data).
    mesh: usize,
    /// Its program, an index into the scene's (`None`: fixed-function).
    program: Option<shadelab_scene::ProgramId>,
    /// Drawn as lines.
    wireframe: bool,
    /// The texture unit a built-in program textures it with.
    texture: Option<u32>,
    /// The textures its units hold, indices into the scene's.
    textures: Arc<[usize]>,
    /// Where it is drawn: the window (`None`) or this texture of the scene's.
    target: Option<usize>,
}

impl Structure {
    /// The structure of `scene` at `size`, after the `loads`-th read of its files.
    fn of(scene: &Scene, size: UVec2, loads: u64) -> Structure {
        Structure {
            loads,
            size,
            programs: scene.programs.iter().map(|p| (p.source.clone(), int_uniforms(p))).collect(),
            objects: scene.objects.iter().map(ObjectStructure::of).collect(),
        }
    }
}

impl ObjectStructure {
    fn of(object: &Object) -> ObjectStructure {
        ObjectStructure {
            mesh: Arc::as_ptr(&object.mesh) as usize,
            program: object.program,
            wireframe: object.wireframe,
            texture: object.texture,
            textures: object.textures.clone(),
            target: object.target,
        }
    }
}

/// The integer uniforms of a program of the user's GLSL (none for a built-in).
fn int_uniforms(program: &Program) -> Vec<i32> {
    match program.source {
        ProgramSource::Glsl { .. } => program
            .uniforms
            .iter()
            .filter_map(|u| match u.value {
                UniformValue::Int(i) => Some(i),
                _ => None,
            })
            .collect(),
        ProgramSource::Builtin(_) => Vec::new(),
    }
}

impl RenderCache {
    /// A cache drawing with `backend`, with nothing prepared yet.
    pub fn new(backend: Backend) -> RenderCache {
        RenderCache { backend, display: None, prepared: Box::new([None, None]), prepares: 0, cpu_reported: None }
    }

    /// Shows the GPU's frames through `display` (the renderer must run on
    /// the window's device).
    pub fn with_display(mut self, display: NativeDisplay) -> RenderCache {
        self.display = Some(display);
        self
    }

    /// How frames reach the window, for the frame-time readout.
    pub fn display_name(&self) -> &'static str {
        match (&self.backend, self.shows_natively()) {
            (Backend::Cpu, _) => "the CPU renderer's pixels uploaded",
            (Backend::Gpu(_), true) => "the GPU's texture shown directly",
            (Backend::Gpu(_), false) => "the GPU's frame read back and uploaded",
        }
    }

    /// Whether frames are shown from the device (no readback).
    pub fn shows_natively(&self) -> bool {
        self.display.is_some() && matches!(self.backend, Backend::Gpu(_))
    }

    /// Renders `scene` as half `half` of the view, `size` pixels, RGBA8;
    /// `loads` counts the times the files were read (a shader edit needs its
    /// program built again).
    pub fn render(&mut self, half: usize, scene: &Scene, size: UVec2, loads: u64) -> Result<Vec<u8>, String> {
        let Backend::Gpu(renderer) = &mut self.backend else {
            if half == 0 && self.cpu_reported.as_ref().is_none_or(|(at, ..)| *at != loads) {
                let (warnings, notes) = shadelab_raster::program_notes(scene);
                self.cpu_reported = Some((loads, warnings, notes));
            }
            let options = RenderOptions { size: Some(size), samples: 1 };
            return shadelab_raster::render(scene, &options).map(|t| t.rgba8().to_vec()).map_err(|e| e.to_string());
        };
        let slot = &mut self.prepared[half.min(1)];
        let prepared = frame(renderer, slot, &mut self.prepares, scene, size, loads)?;
        Ok(renderer.read(prepared).map_err(|e| e.to_string())?.rgba8().to_vec())
    }

    /// Renders `scene` as half `half` on the GPU and shows it from the
    /// device ([`NativeDisplay`]): the texture egui draws. `None` when
    /// frames are not shown natively ([`RenderCache::render`] then).
    pub fn render_native(
        &mut self,
        half: usize,
        scene: &Scene,
        size: UVec2,
        loads: u64,
    ) -> Option<Result<TextureId, String>> {
        let (Backend::Gpu(renderer), Some(display)) = (&mut self.backend, &mut self.display) else { return None };
        let slot = &mut self.prepared[half.min(1)];
        if let Err(e) = frame(renderer, slot, &mut self.prepares, scene, size, loads) {
            return Some(Err(e));
        }
        let source = renderer.color_texture()?;
        Some(Ok(display.show(half, renderer.gpu(), source, size)))
    }

    /// What the renderer noted of the scene's GLSL programs (uniforms their
    /// `Program` lines set that the shaders do not declare).
    pub fn notes(&self) -> &[String] {
        match &self.cpu_reported {
            Some((_, _, notes)) => notes,
            None => self.prepared[0].as_ref().map_or(&[][..], |p| p.scene.notes()),
        }
    }

    /// Where the translator read the scene's GLSL leniently.
    pub fn warnings(&self) -> &[String] {
        match &self.cpu_reported {
            Some((_, warnings, _)) => warnings,
            None => self.prepared[0].as_ref().map_or(&[][..], |p| p.scene.warnings()),
        }
    }

    /// How many times the GPU prepared a scene (0 on the CPU).
    pub fn prepares(&self) -> u64 {
        self.prepares
    }

    /// The renderer, for the status line.
    pub fn name(&self) -> String {
        match &self.backend {
            Backend::Cpu => "CPU renderer".into(),
            Backend::Gpu(renderer) => format!("GPU: {}", renderer.adapter().name),
        }
    }
}

/// Draws a frame of `scene` at `size` on the GPU with the half's prepared
/// scene in `slot`, preparing it again (counted in `prepares`) when its
/// structure changed; `loads` counts the times the files were read.
fn frame<'p>(
    renderer: &mut shadelab_gpu::Renderer,
    slot: &'p mut Option<Prepared>,
    prepares: &mut u64,
    scene: &Scene,
    size: UVec2,
    loads: u64,
) -> Result<&'p PreparedScene, String> {
    let options = RenderOptions { size: Some(size), samples: 1 };
    let structure = Structure::of(scene, size, loads);
    match slot {
        Some(prepared) if prepared.structure == structure => {
            renderer.update(&prepared.scene, scene).map_err(|e| e.to_string())?;
        }
        _ => {
            *slot = None;
            *prepares += 1;
            let prepared = renderer.prepare(scene, &options).map_err(|e| e.to_string())?;
            *slot = Some(Prepared { structure, scene: prepared });
        }
    }
    let prepared = &slot.as_ref().ok_or("the scene was not prepared")?.scene;
    renderer.frame(prepared, false).map_err(|e| e.to_string())?;
    Ok(prepared)
}

/// What the shown images were rendered from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShownKey {
    /// The session's revision (a value set, a reload).
    pub revision: u64,
    /// The mouse's view.
    pub view: ViewControls,
    /// The (left half's) look.
    pub look: Look,
    /// The right half's look, in compare mode.
    pub compare: Option<Look>,
    /// The difference heat map instead of the right half.
    pub difference: bool,
    /// Each half's size in pixels.
    pub size: UVec2,
    /// `Timer`'s value as bits (`f32::to_bits`), when it is animated.
    pub timer_bits: Option<u32>,
}

/// One rendered half (or the whole) of the view.
pub struct Shown {
    /// Its pixels, RGBA8, top row first, opaque (as glman's window shows
    /// them); empty when it is shown from the device.
    pub rgba: Vec<u8>,
    /// Its size.
    pub size: UVec2,
    /// The texture egui paints it from.
    pub texture: ShownTexture,
}

/// Where a [`Shown`] image's texels are.
pub enum ShownTexture {
    /// Uploaded from its pixels.
    Uploaded(TextureHandle),
    /// A [`NativeDisplay`] texture on the device, drawn over black so that
    /// its colour shows opaque whatever the alpha blending left.
    Native(TextureId),
}

impl ShownTexture {
    /// The id egui paints.
    pub fn id(&self) -> TextureId {
        match self {
            ShownTexture::Uploaded(handle) => handle.id(),
            ShownTexture::Native(id) => *id,
        }
    }
}

/// The textures the GPU's frames are shown from, one per half, registered
/// with the window's egui renderer. Each is `Rgba8Unorm`: the renderer's
/// colour format (a frame is a texture-to-texture copy) and the one egui
/// keeps its own images in (it samples them as an uploaded image of the
/// same bytes; a view as `Rgba8UnormSrgb` was tried and shows them darker).
pub struct NativeDisplay {
    renderer: Arc<RwLock<egui_wgpu::Renderer>>,
    halves: [Option<DisplayTexture>; 2],
}

struct DisplayTexture {
    texture: wgpu::Texture,
    id: TextureId,
}

impl NativeDisplay {
    /// A display drawing with the window's egui renderer.
    pub fn new(renderer: Arc<RwLock<egui_wgpu::Renderer>>) -> NativeDisplay {
        NativeDisplay { renderer, halves: [None, None] }
    }

    /// Copies `source` (the renderer's colour texture, `size`) into half
    /// `half`'s texture, made or remade at that size: its egui id.
    fn show(&mut self, half: usize, gpu: &shadelab_gpu::Gpu, source: &wgpu::Texture, size: UVec2) -> TextureId {
        let slot = &mut self.halves[half.min(1)];
        let extent = wgpu::Extent3d { width: size.x, height: size.y, depth_or_array_layers: 1 };
        if slot.as_ref().is_none_or(|d| d.texture.size() != extent) {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("shown frame"),
                size: extent,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            let mut renderer = self.renderer.write();
            let id = match slot.take() {
                Some(old) => {
                    renderer.update_egui_texture_from_wgpu_texture(
                        &gpu.device,
                        &view,
                        wgpu::FilterMode::Nearest,
                        old.id,
                    );
                    old.id
                }
                None => renderer.register_native_texture(&gpu.device, &view, wgpu::FilterMode::Nearest),
            };
            *slot = Some(DisplayTexture { texture, id });
        }
        let Some(display) = slot.as_ref() else { return TextureId::default() };
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("show frame") });
        encoder.copy_texture_to_texture(source.as_image_copy(), display.texture.as_image_copy(), extent);
        gpu.queue.submit([encoder.finish()]);
        display.id
    }
}
