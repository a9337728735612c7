//! shadelab's CPU reference renderer: a programmable pipeline, and the
//! chapter's shading models as programs on it.
//!
//! # Brief overview
//!
//! [`pipeline`] is a small GPU in software: a [`Program`] (vertex and
//! fragment stages, with typed [`Varyings`] — [`Smooth`], [`Flat`],
//! [`NoPerspective`]) is drawn by [`draw`] under a [`DrawState`] into a
//! [`Target`]. [`programs`] holds the chapter's shading models as programs
//! (flat, smooth, Phong, anisotropic, exact, fixed-function), all of them
//! lighting through `shadelab_light`; [`texture`] samples textures as
//! OpenGL does, for built-ins textured with `GL_MODULATE`
//! ([`programs::Textured`]). [`render()`] draws a whole
//! `shadelab_scene::Scene` with them, pass by pass (`RenderToTexture`), and
//! returns the image.
//!
//! This crate knows nothing of GPUs: it runs anywhere, and the GPU renderer's
//! images are checked against it.

#![forbid(unsafe_code)]

pub mod explain;
pub mod pipeline;
pub mod programs;
pub mod render;
mod target;
pub mod texture;
pub mod uniforms;
pub mod user;

pub use explain::{Explanation, explain};
pub use pipeline::{
    Cull, DepthTest, DrawState, DrawStats, Flat, Fragment, NoPerspective, Program, Provoking, Smooth, Varyings,
    Weights, draw,
};
pub use render::{RenderError, RenderOptions, render, render_counted, render_into};
pub use target::{Target, check_png_name, resolve_rgba8, write_atomic, write_png_atomic};

pub use pipeline::{blend, to_rgba8};

/// What can go wrong when rendering to a file.
#[derive(Debug, thiserror::Error)]
pub enum RasterError {
    /// The image could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The image's path.
        path: std::path::PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}
