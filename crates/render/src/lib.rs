//! What shadelab's two renderers share: the rules by which a GLIB scene
//! becomes an image, whichever of them draws it.
//!
//! # Brief overview
//!
//! The CPU renderer (`shadelab_raster`) and the GPU renderer
//! (`shadelab_gpu`) are siblings that must agree pixel for pixel; neither
//! depends on the other, and each takes from here what they must agree on:
//!
//! - [`Target`], the one RGBA8 image (with its depth), [`to_rgba8`], the
//!   one colour-to-byte rule, and [`resolve_rgba8`], the one resolve of
//!   supersampling;
//! - [`RenderOptions`] and [`resolve`], the image size and sample count
//!   checked in one place, and [`RenderError`], the one error both report
//!   for a scene they cannot draw (the GLSL translator's errors kept typed);
//! - [`ObjectProgram`], the program each object is drawn with, and
//!   [`ProgramSources`], the user's GLSL files of a `Program` read through
//!   the scene's [`shadelab_files::FileSource`] and translated;
//! - [`blocks`]: the state block (binding 0) and the user uniform block
//!   (binding 1, packed by [`uniforms`], glman's `Timer` included);
//! - [`units`]: which texture unit each sampler uniform reads (glman's
//!   rules), and [`texture`]: how texels are laid out and mipmapped;
//! - [`program_report`]: the warnings and notes both report of the user's
//!   programs.

#![forbid(unsafe_code)]

pub mod blocks;
mod error;
mod options;
mod program;
mod report;
mod target;
pub mod texture;
pub mod uniforms;
pub mod units;

pub use error::{RenderError, uniform_note};
pub use options::{MAX_PIXELS, MAX_SAMPLES, MAX_SIZE, RenderOptions, resolve};
pub use program::{ObjectProgram, ProgramSources};
pub use report::program_report;
#[cfg(not(target_arch = "wasm32"))]
pub use target::write_png_atomic;
pub use target::{Target, encode_png, resolve_rgba8, to_rgba8};
