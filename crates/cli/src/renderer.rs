//! Which renderer draws: [`RendererChoice`], the `--renderer` a user typed,
//! and [`Backend`], the renderer it opened (the CPU, or the GPU with its
//! device). `render`, `bench` and the viewer share both.
//!
//! They resolve `auto` differently. `render` and `bench` ask whether any
//! adapter exists ([`Backend::open`]): a GPU that exists but does not open is
//! an error, since a script asked for it. The viewer tries to open one and
//! falls back to the CPU with a notice in the window (`view::run`), since a
//! window with the CPU's image beats no window.

use anyhow::{Result, bail};
use shadelab_gpu::{AdapterChoice, GpuError};

/// `--renderer`: the renderer the user asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RendererChoice {
    /// The CPU reference renderer.
    Cpu,
    /// The GPU renderer (wgpu: Vulkan, Metal, DX12 or OpenGL; Mesa's lavapipe without a GPU).
    Gpu,
    /// The GPU when an adapter opens, else the CPU (stderr, or the viewer's window, says which).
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

    /// The renderer of `render` and `bench`: `auto` takes the GPU when any
    /// adapter exists and notes on stderr when it does not; `--adapter` goes
    /// only with a GPU renderer.
    pub fn open(choice: RendererChoice, adapter: Option<&str>) -> Result<Backend> {
        match choice {
            RendererChoice::Cpu => {
                if adapter.is_some() {
                    bail!("--adapter chooses a GPU adapter; use it with --renderer gpu or auto");
                }
                Ok(Backend::Cpu)
            }
            RendererChoice::Gpu => Ok(Backend::gpu(&adapter_choice(adapter))?),
            RendererChoice::Auto => {
                if shadelab_gpu::adapter_available() {
                    Ok(Backend::gpu(&adapter_choice(adapter))?)
                } else {
                    eprintln!("note: --renderer auto: no GPU adapter found, using the CPU renderer");
                    Ok(Backend::Cpu)
                }
            }
        }
    }
}
