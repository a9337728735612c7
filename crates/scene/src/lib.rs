//! GLIB scene files: glman's scene language, parsed with diagnostics and
//! lowered to a [`Scene`] that shadelab's renderers draw.
//!
//! # Brief overview
//!
//! A GLIB file's text is a [`Source`]; [`parse`] turns it into a [`Glib`]
//! syntax tree ([`ast`]) whose every value keeps its byte [`Span`], and
//! [`Scene::load`] (or [`Scene::from_source`]) lowers that tree into a
//! [`Scene`]: a [`Camera`] built as `gluLookAt`/`gluPerspective`/`glOrtho`
//! build theirs, [`Object`]s (a shared mesh from `shadelab-geometry`, the
//! model matrix the matrix stack gave it, its colour, its resolved
//! materials, its eye-space lights and light model from `shadelab-light`,
//! and the [`ProgramId`] of one of the scene's [`Program`]s), and the [`Parameter`]s a
//! viewer shows as glman's sliders, check boxes and colour pickers.
//! [`Overrides`] (`--set name=value`) replace parameter values while
//! lowering. glman's textures and built-ins are scene data too: the
//! [`Texture`]s a file loads per unit (`Texture2D`, `Texture3D`, `CubeMap`),
//! the [`Timer`] (`Timer seconds`, `--set Timer=…`), and the sizes of the
//! built-in noise textures, which [`noise`] generates and caches.
//! Every file the scene names (the GLIB file, shaders, meshes, images) is
//! read through a `shadelab_files::FileSource` ([`Scene::load_in`]): the
//! disk by default, or files held in memory.
//! Everything that can go wrong is an [`Error`]: file, line, column, a
//! caret-ready span, and every other error found in the same pass.
//!
//! # The language
//!
//! `docs/glib.md` is the reference: glman's commands as course files write
//! them, and shadelab's additions for lighting (`Light`, `Material`,
//! `LightModel`, `Builtin`, `ProvokingVertex`, `Hair`, shape granularity,
//! sliders in any numeric argument).
//!
//! ```
//! use shadelab_scene::{Overrides, Scene, Source};
//!
//! let text = "##OpenGL GLIB\nLookAt 0 0 5  0 0 0  0 1 0\nBuiltin phong\n\
//!             Program Phong uKa <0. .2 1.> uKd .6 uKs .3 uShininess 40\nSphere 1 32 16\n";
//! let scene = Scene::from_source(&Source::new("demo.glib", text), &Overrides::new()).unwrap();
//! assert_eq!(scene.objects.len(), 1);
//! assert_eq!(scene.parameter("uKa").unwrap().position.line, 4);
//! ```

#![forbid(unsafe_code)]

pub mod ast;
pub mod camera;
mod commands;
mod diag;
pub mod lex;
mod lighting;
mod lower;
pub mod noise;
mod overrides;
mod params;
mod parse;
mod scene;
mod shapes;
mod source;
mod textures;

pub use ast::Glib;
pub use camera::{Camera, Projection};
pub use diag::{Error, ErrorKind};
pub use lower::MAX_WINDOW_SIZE;
pub use overrides::{Override, OverrideValue, Overrides};
pub use parse::parse;
pub use scene::{
    Builtin, Clear, DEFAULT_BACKGROUND, DEFAULT_TIMER_PERIOD, DEFAULT_WINDOW_SIZE, GeometryShader, NoiseSizes, Object,
    ObjectId, Parameter, Pass, Program, ProgramId, ProgramSource, ProvokingVertex, Scene, Shading, TIMER_UNIFORM,
    TessellationShaders, Texture, TextureKind, Timer, Uniform, UniformValue, Widget,
};
pub use shapes::{DEFAULT_TEAPOT_GRANULARITY, DEFAULT_WIRE_TEAPOT_GRANULARITY, MAX_TRIANGLES};
pub use source::{Position, Source, Span};

/// The GLIB scene files (`*.glib`) directly in `dir`, sorted by path.
pub fn glib_files(dir: impl AsRef<std::path::Path>) -> std::io::Result<Vec<std::path::PathBuf>> {
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("glib")) {
            paths.push(path);
        }
    }
    paths.sort();
    Ok(paths)
}
pub use textures::{
    MAX_TEXTURE_SIZE, MAX_TEXTURE_UNIT, MAX_TEXTURE3D_TEXELS, RawTexels, TEXTURE_UNIFORM, decode_image, read_raw,
    read_raw3d,
};
