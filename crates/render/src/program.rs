//! Which program each object is drawn with ([`ObjectProgram`]), and the
//! user's GLSL files of a program read and translated
//! ([`ProgramSources`]): one choice, one reading, for both renderers.

use std::path::Path;

use shadelab_files::FileSource;
use shadelab_glsl::{GeometryPrimitives, MiddleStages, Source};
use shadelab_light::Rules;
use shadelab_scene::{GeometryShader, Object, ProgramId, ProgramSource, Scene, Shading, TessellationShaders};

/// The program an object is drawn with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectProgram {
    /// A built-in shading model under its lighting rules.
    Builtin {
        /// The chapter's shading method.
        shading: Shading,
        /// The lighting rules.
        rules: Rules,
    },
    /// A wire shape (`Wire…`) with no GLSL of the user's: its edges, lit
    /// under these rules as the program it names would light them.
    Wireframe {
        /// The shading the shape's program names (what a solid shape
        /// would be drawn with).
        shading: Shading,
        /// The lighting rules.
        rules: Rules,
    },
    /// The user's GLSL: this program of the scene.
    Glsl(ProgramId),
}

impl ObjectProgram {
    /// The program `object` of `scene` is drawn with: the user's GLSL or
    /// the built-in program it names, or fixed-function OpenGL (per vertex,
    /// OpenGL's rules; flat after GLIB's `Flat`, `glShadeModel(GL_FLAT)`)
    /// when it names none. A wire shape with the user's GLSL is drawn as
    /// lines through it; any other wire shape with the wireframe program.
    pub fn of(scene: &Scene, object: &Object) -> ObjectProgram {
        let source = object.program.map(|p| (p, &scene.program(p).source));
        let (shading, rules) = match source {
            Some((p, ProgramSource::Glsl { .. })) => return ObjectProgram::Glsl(p),
            Some((_, ProgramSource::Builtin(builtin))) if builtin.shading != Shading::FixedFunction => {
                (builtin.shading, builtin.rules)
            }
            None if object.shade_flat => (Shading::Flat, Rules::OPENGL),
            _ => (Shading::FixedFunction, Rules::OPENGL),
        };
        if object.wireframe {
            ObjectProgram::Wireframe { shading, rules }
        } else {
            ObjectProgram::Builtin { shading, rules }
        }
    }
}

/// The user's GLSL files of one program, each with its `#include`s
/// spliced in: what a renderer translates, and (hashed) the key under which
/// the GPU keeps the compiled program.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct ProgramSources {
    /// The vertex shader.
    pub vertex: Source,
    /// The geometry shader, with the primitives GLIB's lines gave.
    pub geometry: Option<(Source, GeometryPrimitives)>,
    /// The tessellation control and evaluation shaders.
    pub tessellation: Option<(Source, Source)>,
    /// The fragment shader.
    pub fragment: Source,
}

impl ProgramSources {
    /// The files of scene program `p`, read through the scene's
    /// [`FileSource`]; `None` when it is a built-in program.
    pub fn of(scene: &Scene, p: ProgramId) -> Option<Result<ProgramSources, shadelab_glsl::Error>> {
        let ProgramSource::Glsl { vertex, fragment, geometry, tessellation } = &scene.program(p).source else {
            return None;
        };
        let files = scene.files.as_ref();
        Some(ProgramSources::read(files, vertex, geometry.as_ref(), tessellation.as_ref(), fragment))
    }

    /// The shaders at these paths, read from `files`.
    pub fn read(
        files: &dyn FileSource,
        vertex: &Path,
        geometry: Option<&GeometryShader>,
        tessellation: Option<&TessellationShaders>,
        fragment: &Path,
    ) -> Result<ProgramSources, shadelab_glsl::Error> {
        let geometry = match geometry {
            Some(g) => Some((
                Source::read(files, &g.path)?,
                GeometryPrimitives::from_names(g.input.as_deref(), g.output.as_deref()),
            )),
            None => None,
        };
        let tessellation = match tessellation {
            Some(t) => Some((Source::read(files, &t.control)?, Source::read(files, &t.evaluation)?)),
            None => None,
        };
        Ok(ProgramSources {
            vertex: Source::read(files, vertex)?,
            geometry,
            tessellation,
            fragment: Source::read(files, fragment)?,
        })
    }

    /// The program translated and validated, every stage it has.
    pub fn translate(&self) -> Result<shadelab_glsl::ShaderProgram, shadelab_glsl::Error> {
        let middle = MiddleStages {
            geometry: self.geometry.as_ref().map(|(source, given)| (source, *given)),
            tessellation: self.tessellation.as_ref().map(|(control, evaluation)| (control, evaluation)),
        };
        shadelab_glsl::translate_program(&self.vertex, middle, &self.fragment)
    }
}
