//! shadelab's GPU renderer: GLIB scenes drawn with wgpu, on any backend wgpu
//! finds (Vulkan, Metal, DX12, OpenGL), Mesa's lavapipe included.
//!
//! # Brief overview
//!
//! [`Renderer`] owns an open device ([`Gpu`], chosen by [`AdapterChoice`]
//! from [`adapters`]) and its caches. [`Renderer::render`] draws a
//! `shadelab_scene::Scene` into a [`shadelab_render::Target`] (the one
//! RGBA8 image type of both renderers) exactly as the CPU renderer
//! (`shadelab_raster`) draws it, because both take the rules from
//! `shadelab_render`: the same program per object
//! ([`shadelab_render::ObjectProgram`]; the built-in programs are the GLSL
//! pairs in `shaders/`, the user's GLSL is translated by `shadelab_glsl`),
//! the same state (the state block at binding 0, the user's uniforms at
//! binding 1, both from `shadelab_render::blocks`), the same texture units
//! and texel layout, image orientation, 8-bit conversion and supersampling
//! resolve. This crate holds only the wgpu work. For interactive use a scene is
//! [prepared](Renderer::prepare) once and then drawn frame after frame
//! ([`Renderer::frame`]), a slider being one buffer write
//! ([`Renderer::set_uniform`]).
//!
//! | module | owns |
//! | --- | --- |
//! | [`attributes`] | where each attribute a draw reads comes from (the mesh or a constant), and where a constant lies in the constants buffer |
//! | [`device`] | adapters, the device, and turning wgpu's asynchronous failures into errors |
//! | `mesh` (private) | meshes in vertex and index buffers, OpenGL's provoking vertex, wireframe corners, line and point primitives |
//! | [`program`] | shader modules, bind group layouts, the pipeline cache |
//! | [`geometry_stage`] | the geometry stage as compute passes: its pipelines, an object's records, emitted vertices and chunks |
//! | [`tessellation`] | the tessellation stages: the control shader as a compute pass, the tessellator on the CPU, the evaluation shader as the draw's vertex stage |
//! | [`textures`] | every texture a GLIB file loads (`Texture1D`/`2D`/`3D`, `CubeMap`, raw floats, render targets) and glman's `Noise2`/`Noise3`, with mipmaps; which texture a sampler finds on its unit |
//! | [`renderer`] | preparing a scene (programs, buffers, bind groups), encoding frames and timing them, reading the image back and resolving supersampling |
//! | [`testing`] | how tests find an adapter or loudly skip |
//!
//! OpenGL conventions kept, and where: counter-clockwise front faces and
//! `GL_LESS` ([`program`]); OpenGL's last provoking vertex by rotating each
//! index triple where the backend's convention differs (`mesh`,
//! [`Gpu::provoking_vertex`]); clip depth mapped from [-1, 1] to [0, 1] in the
//! translated vertex shader (`shadelab_glsl`); no sRGB anywhere
//! ([`program::COLOR_FORMAT`]); glman's blending ([`program::BLEND`]).
//!
//! Not yet: more than [`MAX_LIGHTS`](shadelab_glsl::state::MAX_LIGHTS)
//! lights on one object is an error (the CPU renderer draws them all).

#![forbid(unsafe_code)]

pub mod attributes;
pub mod device;
mod error;
pub mod geometry_stage;
mod mesh;
pub mod program;
pub mod renderer;
pub mod tessellation;
pub mod testing;
pub mod textures;

pub use device::{AdapterChoice, AdapterSummary, Gpu, adapter_available, adapters, device_descriptor};
pub use error::GpuError;
pub use renderer::{FrameTiming, PreparedScene, Renderer};
