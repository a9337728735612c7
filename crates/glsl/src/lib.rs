//! glman-style GLSL translated into the Vulkan-style GLSL 450 that naga
//! accepts, validated, with a reflection of everything the runtime must feed.
//!
//! # Brief overview
//!
//! [`translate`] takes a glman pair of [`Source`]s (a vertex and a fragment
//! shader as users write them for OpenGL: `#version 120`…`460`,
//! compatibility built-ins such as `gl_Vertex` and `gl_ModelViewMatrix`, the
//! book's aliases `aVertex` and `uModelViewMatrix`, loose `uniform float uKa;`
//! declarations, `attribute`/`varying`, `gl_FragColor`, `texture2D`) and
//! returns a [`ShaderProgram`]: one validated naga [`Stage`] per shader, each with
//! the GLSL it was compiled from, and a [`Reflection`] of the vertex
//! [`Attribute`]s, the user's [`UniformField`]s with their std140 offsets, the
//! linked [`Varying`]s and whether the [state block](state) is read.
//! [`builtin`] does the same for the programs in the repository's `shaders/`
//! folder. Every failure is an [`Error`] that points into the user's file.
//!
//! # The interface a translated program has
//!
//! - Bind group 0, binding 0: `ShadelabState`, the state block
//!   ([`state::GLSL`], mirrored by [`state::StateBlock`]).
//! - Binding 1: `ShadelabUniforms`, the user's loose uniforms in declaration
//!   order, vertex stage first (absent when [`Reflection::uniform_block_size`] is 0).
//! - Binding 2: `ShadelabSurface` ([`state::SURFACE_GLSL`], mirrored by
//!   [`state::GpuSurface`]), only in stages that read it (the `exact` program).
//! - Bindings 8 and up: a texture and a sampler for each `sampler2D`,
//!   `sampler3D` or `samplerCube` uniform ([`Sampler`]).
//! - Vertex inputs at the fixed locations of [`AttributeKind::location`].
//! - Varyings located in the vertex shader's declaration order.
//! - Fragment output 0: the colour (`gl_FragColor`, `gl_FragData[0]` or the
//!   user's first `out vec4`).
//! - The vertex stage writes OpenGL clip space; the translator's epilogue maps
//!   depth to wgpu's [0, 1] (`z' = (z + w) / 2`) after the user's `main`.
//!
//! How the translation works, and why it is a token pass and not a parser, is
//! told in the `translate` module.

#![forbid(unsafe_code)]

mod builtin;
mod error;
pub mod geometry_stage;
mod lex;
mod program;
mod source;
pub mod state;
mod translate;

pub use builtin::{BUILTINS, builtin, builtin_source};
pub use error::Error;
pub use program::{
    Attribute, AttributeKind, Reflection, Sampler, SamplerKind, ShaderProgram, Stage, UniformField, UniformType,
    Varying,
};
pub use source::Source;
pub use translate::{
    GeometryPrimitives, MiddleStages, translate, translate_geometry, translate_program, translate_tessellation,
    translate_tessellation_geometry,
};
