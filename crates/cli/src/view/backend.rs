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

use std::sync::Arc;

use eframe::egui::TextureHandle;
use glam::UVec2;
use shadelab_gpu::PreparedScene;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Object, Program, ProgramSource, Scene, UniformValue};

use super::app::ViewControls;
use crate::look::Look;
use crate::renderer::Backend;

/// The backend and, on the GPU, each half's prepared scene.
pub struct RenderCache {
    backend: Backend,
    /// Per half (left, right): the scene prepared on the GPU, if any.
    prepared: Box<[Option<Prepared>; 2]>,
    /// Scenes prepared so far (a slider should prepare none).
    prepares: u64,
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
    program: Option<usize>,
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
        RenderCache { backend, prepared: Box::new([None, None]), prepares: 0 }
    }

    /// Renders `scene` as half `half` of the view, `size` pixels, RGBA8;
    /// `loads` counts the times the files were read (a shader edit needs its
    /// program built again).
    pub fn render(&mut self, half: usize, scene: &Scene, size: UVec2, loads: u64) -> Result<Vec<u8>, String> {
        let options = RenderOptions { size: Some(size), samples: 1 };
        let renderer = match &mut self.backend {
            Backend::Cpu => {
                return shadelab_raster::render(scene, &options).map(|t| t.rgba8().to_vec()).map_err(|e| e.to_string());
            }
            Backend::Gpu(renderer) => renderer,
        };
        let structure = Structure::of(scene, size, loads);
        let slot = &mut self.prepared[half.min(1)];
        match slot {
            Some(prepared) if prepared.structure == structure => {
                renderer.update(&prepared.scene, scene).map_err(|e| e.to_string())?;
            }
            _ => {
                *slot = None;
                self.prepares += 1;
                let prepared = renderer.prepare(scene, &options).map_err(|e| e.to_string())?;
                *slot = Some(Prepared { structure, scene: prepared });
            }
        }
        let prepared = &slot.as_ref().expect("prepared").scene;
        renderer.frame(prepared, false).map_err(|e| e.to_string())?;
        Ok(renderer.read(prepared).map_err(|e| e.to_string())?.rgba8().to_vec())
    }

    /// What the GPU noted of the scene's GLSL programs (uniforms their
    /// `Program` lines set that the shaders do not declare).
    pub fn notes(&self) -> &[String] {
        self.prepared[0].as_ref().map_or(&[][..], |p| p.scene.notes())
    }

    /// Where the GPU's translator read the scene's GLSL leniently.
    pub fn warnings(&self) -> &[String] {
        self.prepared[0].as_ref().map_or(&[][..], |p| p.scene.warnings())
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
    /// Its pixels, RGBA8, top row first.
    pub rgba: Vec<u8>,
    /// Its size.
    pub size: UVec2,
    /// The texture egui paints it from.
    pub texture: TextureHandle,
}
