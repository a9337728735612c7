//! Which renderer draws: [`RendererChoice`], the `--renderer` a user typed,
//! and [`Backend`], the renderer it opened (the CPU, or the GPU with its
//! device). `render`, `bench` and the viewer share both, and the
//! arguments that choose them and the scene ([`SceneArgs`]).
//!
//! They resolve `auto` differently. `render` and `bench` ([`Backend::open`])
//! take the CPU reference renderer for a scene it draws (only built-in
//! programs: the bit-exact image) and the GPU for a scene with the user's
//! GLSL, as a glman user's first `shadelab render course.glib` expects; a
//! GPU that is needed and exists but does not open is an error. The viewer
//! tries to open a GPU first and falls back to the CPU with a notice in the
//! window (`view::run`), since a window with the CPU's image beats no window.

use std::path::PathBuf;

use anyhow::{Result, bail};
use shadelab_gpu::{AdapterChoice, GpuError};
use shadelab_scene::Scene;

/// The scene and what draws it, as `render`, `bench` and `view` take them.
#[derive(Debug, clap::Args)]
pub struct SceneArgs {
    /// The GLIB scene file.
    pub scene: PathBuf,
    /// Set a uniform, slider or lighting parameter: NAME=VALUE (a number, r,g,b or r,g,b,a, or true/false).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Which renderer draws.
    #[arg(long, value_enum, default_value_t = RendererChoice::Auto)]
    pub renderer: RendererChoice,
    /// The GPU adapter: an index or part of a name from `shadelab adapters` (default: the best).
    #[arg(long, value_name = "NAME|INDEX")]
    pub adapter: Option<String>,
}

/// `--renderer`: the renderer the user asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RendererChoice {
    /// The CPU reference renderer.
    Cpu,
    /// The GPU renderer (wgpu: Vulkan, Metal, DX12 or OpenGL; Mesa's lavapipe without a GPU).
    Gpu,
    /// render and bench: the CPU for scenes of built-in programs, the GPU for the user's GLSL;
    /// view: the GPU when an adapter opens, else the CPU (stderr, or the viewer's window, says which).
    Auto,
}

/// The renderer that draws, opened.
pub enum Backend {
    /// The CPU reference renderer.
    Cpu,
    /// The GPU renderer, with its device on the adapter chosen.
    Gpu(Box<shadelab_gpu::Renderer>),
}

/// `--adapter` as typed (an index or part of a name), or the best adapter.
pub fn adapter_choice(adapter: Option<&str>) -> AdapterChoice {
    adapter.map(AdapterChoice::parse).unwrap_or_default()
}

impl Backend {
    /// The GPU renderer on the adapter `adapter` chooses.
    pub fn gpu(adapter: &AdapterChoice) -> Result<Backend, GpuError> {
        Ok(Backend::Gpu(Box::new(shadelab_gpu::Renderer::new(adapter)?)))
    }

    /// The renderer of `render` and `bench` for `scene`: `auto` takes the
    /// CPU when it draws the scene with the built-in programs, and the GPU
    /// when the scene has the user's GLSL (the CPU without an adapter) or
    /// what only the GPU draws; `--adapter` goes only with a GPU renderer.
    pub fn open(choice: RendererChoice, adapter: Option<&str>, scene: &Scene) -> Result<Backend> {
        match choice {
            RendererChoice::Cpu => {
                if adapter.is_some() {
                    bail!("--adapter chooses a GPU adapter; use it with --renderer gpu or auto");
                }
                shadelab_raster::render::check(scene)?;
                Ok(Backend::Cpu)
            }
            RendererChoice::Gpu => Ok(Backend::gpu(&adapter_choice(adapter))?),
            RendererChoice::Auto => match shadelab_raster::render::check(scene) {
                // The user's GLSL goes to a GPU where there is one: the CPU
                // interprets it, many times slower.
                Ok(()) if adapter.is_none() && !shadelab_raster::render::uses_user_glsl(scene) => Ok(Backend::Cpu),
                Ok(()) if adapter.is_none() && !shadelab_gpu::adapter_available() => Ok(Backend::Cpu),
                Ok(()) => Ok(Backend::gpu(&adapter_choice(adapter))?),
                Err(needs_gpu) if !shadelab_gpu::adapter_available() => {
                    bail!(
                        "{needs_gpu}\nno GPU adapter was found (without a GPU, Mesa's lavapipe is one: apt-get install mesa-vulkan-drivers)"
                    )
                }
                Err(_) => Ok(Backend::gpu(&adapter_choice(adapter))?),
            },
        }
    }
}
