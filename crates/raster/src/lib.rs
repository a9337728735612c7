//! shadelab's CPU reference renderer: a programmable pipeline, and the
//! chapter's shading models as programs on it.
//!
//! # Brief overview
//!
//! [`pipeline`] is a small GPU in software: a [`PipelineProgram`] (vertex and
//! fragment stages, with typed [`Varyings`] — [`Smooth`], [`Flat`],
//! [`NoPerspective`]) is drawn by [`draw`] under a [`DrawState`] into a
//! [`Target`]. [`programs`] holds the chapter's shading models as programs
//! (flat, smooth, Phong, anisotropic, exact, fixed-function), all of them
//! lighting through `shadelab_light`; [`texture`] samples textures as
//! OpenGL does, for built-ins textured with `GL_MODULATE`
//! ([`programs::Textured`]). [`render()`] draws a whole
//! `shadelab_scene::Scene` with them, pass by pass (`RenderToTexture`), and
//! returns the image; an object drawn with the user's GLSL runs it through
//! `shadelab_interp` ([`user`]). Every object's draw is given one
//! `DrawContext` (the scene, the object, the pass's projection, the
//! supersampling factor, the draw state) and goes through a pass: the plain
//! render, or [`explain()`]'s probe, which records what each program tells
//! of the fragments at one pixel ([`detail`]: the [`detail::Explain`] trait
//! and its records).
//!
//! What it must agree on with the GPU renderer (the target, the options and
//! their checks, the error, each object's program, the uniform blocks,
//! glman's texture units, the texel layout) it takes from `shadelab_render`,
//! as the GPU renderer does. This crate knows nothing of GPUs: it runs
//! anywhere, and the GPU renderer's images are checked against it.

#![forbid(unsafe_code)]

pub mod detail;
pub mod explain;
mod pass;
pub mod pipeline;
pub mod programs;
pub mod render;
pub mod texture;
pub mod user;

pub use explain::{Explanation, explain};
pub use pipeline::{
    Cull, DepthTest, DrawState, DrawStats, Flat, Fragment, NoPerspective, PipelineProgram, Provoking, Smooth, Varyings,
    Weights, draw,
};
pub use render::{program_notes, render, render_counted, render_into};
pub use shadelab_render::{RenderError, RenderOptions, Target, resolve_rgba8};

pub use pipeline::{blend, to_rgba8};
