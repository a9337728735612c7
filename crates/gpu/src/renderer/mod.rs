//! [`Renderer`]: a GLIB [`Scene`] drawn on the device, the way
//! `shadelab_raster::render` draws it on the CPU.
//!
//! [`Renderer::prepare`] uploads a scene once (meshes cached by identity,
//! programs and pipelines cached by key) into a [`PreparedScene`];
//! [`Renderer::update`] rewrites its blocks after the scene changed and
//! [`Renderer::set_uniform`] one user uniform (one buffer write);
//! [`Renderer::frame`] encodes and submits a frame, optionally timing it on
//! the GPU; [`Renderer::read`] copies it back into a
//! [`shadelab_render::Target`] and resolves supersampling.
//! [`Renderer::render`] does all of that once.
//!
//! | module | owns |
//! | --- | --- |
//! | `prepare` | program choice, meshes, the render target, buffers and bind groups; rewriting the blocks |
//! | `frame` | encoding a frame's passes and draws, timestamp queries |
//! | `readback` | mapping a buffer and reading it; the image copied back |

mod frame;
mod prepare;
mod readback;

use std::collections::HashMap;
use std::sync::Arc;

use glam::UVec2;
use shadelab_geometry::Mesh;
use shadelab_render::{RenderOptions, Target};
use shadelab_scene::Scene;

use crate::GpuError;
use crate::device::{AdapterChoice, AdapterSummary, Gpu};
use crate::mesh::{Layout, MeshBuffers};
use crate::program::{CompiledProgram, Pipelines, ProgramKey};
use crate::textures::Textures;

pub use frame::FrameTiming;
pub use prepare::PreparedScene;

/// The colour target, depth buffer and readback buffer of one size.
#[derive(Debug)]
struct RenderTarget {
    size: UVec2,
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    /// Bytes per row in `readback`: the row padded to wgpu's 256-byte copy alignment.
    padded_row: u32,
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
    timer: Option<frame::Timer>,
    textures: Textures,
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

    /// Textures uploaded so far (images and noise; each cache miss uploads one).
    pub fn textures_uploaded(&self) -> u64 {
        self.textures.uploads()
    }

    /// Renders `scene` to an image, as `shadelab_raster::render` does on the CPU.
    pub fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<Target, GpuError> {
        let prepared = self.prepare(scene, options)?;
        self.frame(&prepared, false)?;
        self.read(&prepared)
    }

    /// The window's render target, if it is the size `prepared` was made for.
    fn target_for(&self, prepared: &PreparedScene) -> Result<&RenderTarget, GpuError> {
        self.target.as_ref().filter(|t| t.size == prepared.size).ok_or(GpuError::StaleSize)
    }
}
