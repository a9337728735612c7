//! [`RenderError`]: why a scene cannot be drawn, the same whichever
//! renderer was asked, and where in the user's files the fault lies.

use std::path::PathBuf;

use shadelab_scene::{Program, Scene};

use crate::{MAX_PIXELS, MAX_SIZE};

/// Why a scene cannot be rendered.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum RenderError {
    /// The scene draws points (`PointCloud`) or lines (`Shp`), which only
    /// the GPU renderer draws.
    #[error(
        "{shape} draws {what}, which the CPU renderer (behind `render --renderer cpu`, `explain`, `compare` and `experiment`) does not draw; the GPU renderer does: `shadelab render --renderer gpu`, or `shadelab view` without `--renderer cpu`"
    )]
    NeedsGpuFor {
        /// The shape and its line (`"PointCloud (line 4)"`).
        shape: String,
        /// "points" or "lines".
        what: &'static str,
    },
    /// The user's GLSL asks for what a renderer does not run.
    #[error("program `{program}` (line {line}): {message}")]
    User {
        /// The program's name.
        program: String,
        /// Its line in the GLIB file.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A uniform of a `Program` line that does not fit the program (a value
    /// of the wrong shape, a sampler on a unit holding another kind of
    /// texture), at the uniform on that line (or the line, when it is not
    /// found).
    #[error("{shown}")]
    ProgramLine {
        /// The GLIB file.
        file: PathBuf,
        /// The line.
        line: usize,
        /// The uniform's column on it.
        column: Option<usize>,
        /// The program's name.
        program: String,
        /// What is wrong.
        message: String,
        /// All of it as scene errors show it: `file:line:col: program …`,
        /// with the file's line and a caret under the uniform's value.
        shown: String,
    },
    /// An error in the user's shader file, at its line and column (the
    /// translator's, or the interpreter's as it ran the shader).
    #[error(transparent)]
    Shader(#[from] shadelab_glsl::Error),
    /// The size is 0 or too large.
    #[error("image size {0}×{1} is out of range (1 to {MAX_SIZE} per side)")]
    Size(u32, u32),
    /// Not a supported sample count.
    #[error("{0} samples per pixel: use 1, 4, 9 or 16 (an n×n ordered grid)")]
    Samples(u32),
    /// The image times the samples' grid is more than any renderer holds.
    #[error(
        "a {width}×{height} image at {samples} samples per pixel draws {} pixels, more than the {MAX_PIXELS} shadelab draws; use a smaller --size or fewer --samples",
        u64::from(*width) * u64::from(*height) * u64::from(*samples)
    )]
    TooManyPixels {
        /// The image width.
        width: u32,
        /// The image height.
        height: u32,
        /// The samples per pixel.
        samples: u32,
    },
    /// A pixel outside the image.
    #[error("pixel {x},{y} is outside the {width}×{height} image (x from 0 to width − 1, y from 0 at the top)")]
    Pixel {
        /// Its column.
        x: u32,
        /// Its row from the top.
        y: u32,
        /// The image width.
        width: u32,
        /// The image height.
        height: u32,
    },
}

impl RenderError {
    /// An error of scene program `program`.
    pub fn user(program: &Program, message: impl Into<String>) -> RenderError {
        RenderError::User { program: program.name.clone(), line: program.line, message: message.into() }
    }

    /// A [`RenderError::ProgramLine`] about `uniform` of scene program
    /// `program`, shown by the scene's own error renderer.
    pub fn at_uniform(scene: &Scene, program: &Program, uniform: &str, message: String) -> RenderError {
        let written = written_value(scene, program, uniform);
        let headline = format!("program `{}`: {message}", program.name);
        let shown = match written {
            Some(p) => {
                let source = shadelab_scene::Source::new(&scene.path, scene.text.clone());
                let mut error =
                    shadelab_scene::Error::at(&source, p.span, shadelab_scene::ErrorKind::Invalid(headline));
                if let Some(note) = p.replaced_note() {
                    error.set_note(note);
                }
                error.render().trim_end().to_string()
            }
            None => format!("{}:{}: {headline}", scene.path.display(), program.line),
        };
        RenderError::ProgramLine {
            file: scene.path.clone(),
            line: written.map_or(program.line, |p| p.position.line),
            column: written.map(|p| p.position.column),
            program: program.name.clone(),
            message,
            shown,
        }
    }
}

/// The parameter of `uniform`'s value on `program`'s line, if the line gives one.
fn written_value<'s>(scene: &'s Scene, program: &Program, uniform: &str) -> Option<&'s shadelab_scene::Parameter> {
    let qualified = format!("{}.{uniform}", program.name);
    scene.parameters.iter().find(|p| (p.name == uniform || p.name == qualified) && p.position.line >= program.line)
}

/// A note about `uniform` of `program`, placed as
/// [`RenderError::at_uniform`] places an error: `file:line[:column]:
/// program `P`: note`.
pub fn uniform_note(scene: &Scene, program: &Program, uniform: &str, note: &str) -> String {
    let written = written_value(scene, program, uniform);
    let place = match written {
        Some(p) => format!("{}:{}:{}", scene.path.display(), p.position.line, p.position.column),
        None => format!("{}:{}", scene.path.display(), program.line),
    };
    let replaced = written.and_then(|p| p.replaced_note()).map(|n| format!(" ({n})")).unwrap_or_default();
    format!("{place}: program `{}`: {note}{replaced}", program.name)
}
