//! The lowered scene: what a renderer draws.
//!
//! A [`Scene`] is plain data: a camera, a list of [`Object`]s (each a mesh with
//! its model matrix, colour, resolved materials, the lights in effect when it
//! was drawn, in eye space, and the [`Program`] that shades it), and the
//! [`Parameter`]s a viewer shows as sliders. Everything a GLIB file leaves
//! implicit (OpenGL's default light, the book uniforms of a built-in
//! program) is already resolved here, so renderers read values and never
//! interpret GLIB.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{Mat4, UVec2, Vec4};
use shadelab_geometry::Mesh;
use shadelab_light::{Light, LightModel, Materials, Rules};

use crate::camera::Camera;
use crate::diag::Error;
use crate::overrides::Overrides;
use crate::source::{Position, Source, Span};
use shadelab_files::{DiskFiles, FileSource};

/// glman's window size when a file has no `WindowSize` (the book's default).
pub const DEFAULT_WINDOW_SIZE: UVec2 = UVec2::new(600, 600);

/// The window's clear colour when a file has no `Background`: recent
/// glman's dark blue-grey, RGB8 (18, 27, 33), measured from its
/// screenshots (older versions cleared to black).
pub const DEFAULT_BACKGROUND: Vec4 = Vec4::new(18.0 / 255.0, 27.0 / 255.0, 33.0 / 255.0, 1.0);

/// A GLIB scene, lowered and ready to render.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The GLIB file it came from.
    pub path: PathBuf,
    /// The text it was read from, for messages that point into it (a
    /// renderer's error at a `Program` line's uniform).
    pub text: Arc<str>,
    /// `WindowSize` (default 600 × 600).
    pub window_size: UVec2,
    /// `Background` (default [`DEFAULT_BACKGROUND`], glman's).
    pub background: Vec4,
    /// `LookAt` and `Perspective`/`Ortho`.
    pub camera: Camera,
    /// Every shape, in drawing order.
    pub objects: Vec<Object>,
    /// Every program (`Program` lines, and built-ins named by `Builtin`).
    pub programs: Vec<Program>,
    /// Which vertex of a triangle gives a flat-shaded face its colour.
    pub provoking: ProvokingVertex,
    /// Every named value `--set` can change: uniforms, sliders, lighting
    /// properties, in file order.
    pub parameters: Vec<Parameter>,
    /// `MessageBox` texts and notes about things parsed but ignored.
    pub messages: Vec<String>,
    /// What the file writes that glman accepts and shadelab read as glman
    /// does, each `file:line:col: what was assumed` (printed as warnings).
    pub warnings: Vec<String>,
    /// Whether the file asked for `Verbose` output.
    pub verbose: bool,
    /// glman's `Timer` uniform: its period (`Timer seconds`) and the value
    /// a still image uses (`--set Timer=…`).
    pub timer: Timer,
    /// Every texture the file loads (`Texture2D …`), in file order; a
    /// shape's [`Object::textures`] say which of them its units hold.
    pub textures: Vec<Texture>,
    /// The sizes of glman's built-in noise textures (`Noise2D n`, `Noise3D n`).
    pub noise: NoiseSizes,
    /// The `Clear` commands, in file order ([`Scene::passes`] places them).
    pub clears: Vec<Clear>,
    /// Where the scene's files were read from, and where the renderers read
    /// its shaders (and their `#include`s): the disk, or memory.
    pub files: Arc<dyn FileSource>,
}

impl Scene {
    /// Reads, parses and lowers the GLIB file at `path` on disk, applying
    /// `overrides` ([`Scene::load_in`] the disk's files).
    pub fn load(path: impl AsRef<Path>, overrides: &Overrides) -> Result<Scene, Error> {
        Scene::load_in(Arc::new(DiskFiles), path, overrides)
    }

    /// Reads, parses and lowers the GLIB file at `path` of `files`, and
    /// every file it names from there, applying `overrides`.
    pub fn load_in(files: Arc<dyn FileSource>, path: impl AsRef<Path>, overrides: &Overrides) -> Result<Scene, Error> {
        crate::lower::load(files, path.as_ref(), overrides)
    }

    /// Parses and lowers GLIB text, reading the files it names from disk
    /// ([`Scene::from_source_in`] the disk's files).
    pub fn from_source(source: &Source, overrides: &Overrides) -> Result<Scene, Error> {
        Scene::from_source_in(Arc::new(DiskFiles), source, overrides)
    }

    /// Parses and lowers GLIB text; relative file names resolve against the
    /// folder of `source.path()`, in `files`.
    pub fn from_source_in(files: Arc<dyn FileSource>, source: &Source, overrides: &Overrides) -> Result<Scene, Error> {
        crate::lower::lower_source(files, source, overrides)
    }

    /// The object `id`.
    pub fn object(&self, id: ObjectId) -> &Object {
        &self.objects[id.0]
    }

    /// The program `id`.
    pub fn program(&self, id: ProgramId) -> &Program {
        &self.programs[id.0]
    }

    /// The program of `object`, if it has one.
    pub fn program_of(&self, object: &Object) -> Option<&Program> {
        object.program.map(|id| self.program(id))
    }

    /// `window_size.x / window_size.y`, the aspect `gluPerspective` gets.
    pub fn aspect(&self) -> f32 {
        self.window_size.x as f32 / self.window_size.y.max(1) as f32
    }

    /// The parameter named `name` (its name or one of its aliases).
    pub fn parameter(&self, name: &str) -> Option<&Parameter> {
        self.parameters.iter().find(|p| p.name == name || p.aliases.iter().any(|a| a == name))
    }

    /// The last texture the file loads onto texture unit `unit`, of any
    /// kind (what a shape after every texture command would see there).
    pub fn texture(&self, unit: u32) -> Option<&Texture> {
        self.textures.iter().rev().find(|t| t.unit == unit)
    }

    /// The texture `object` finds on `unit` for a sampler of `kind`, and
    /// its index in [`Scene::textures`]: OpenGL binds one texture per unit
    /// and target, and a texture command binds it for the shapes after it.
    pub fn bound(&self, object: &Object, unit: u32, kind: TextureKind) -> Option<(usize, &Texture)> {
        self.bound_in(&object.textures, unit, kind)
    }

    /// Every texture `object` finds on `unit`, one per kind.
    pub fn bound_on_unit<'s>(&'s self, object: &'s Object, unit: u32) -> impl Iterator<Item = &'s Texture> {
        self.bound_on_unit_in(&object.textures, unit)
    }

    /// [`Scene::bound`] for a list of bindings (indices into `textures`).
    pub(crate) fn bound_in(&self, bindings: &[usize], unit: u32, kind: TextureKind) -> Option<(usize, &Texture)> {
        bindings.iter().map(|&i| (i, &self.textures[i])).find(|(_, t)| t.unit == unit && t.kind == kind)
    }

    /// [`Scene::bound_on_unit`] for a list of bindings.
    pub(crate) fn bound_on_unit_in<'s>(
        &'s self,
        bindings: &'s [usize],
        unit: u32,
    ) -> impl Iterator<Item = &'s Texture> {
        bindings.iter().map(|&i| &self.textures[i]).filter(move |t| t.unit == unit)
    }

    /// The passes a frame draws, in order: runs of objects with one target
    /// ([`Object::target`]), split where a `Clear` stands.
    ///
    /// Before the first pass the window is cleared to the background and
    /// depth 1 (glman clears it every frame), and each render target to
    /// transparent black and depth 1 (`Texture2D unit w h` is empty); a
    /// pass that starts with `Clear` clears its target to the background
    /// and depth 1 first (`glClear` with glman's clear colour).
    pub fn passes(&self) -> Vec<Pass> {
        let mut passes: Vec<Pass> = Vec::new();
        let mut clears = self.clears.iter().peekable();
        for n in 0..=self.objects.len() {
            while let Some(clear) = clears.next_if(|c| c.before <= n) {
                passes.push(Pass { target: clear.target, clear: true, objects: n..n });
            }
            let Some(object) = self.objects.get(n) else { break };
            match passes.last_mut() {
                Some(last) if last.target == object.target && last.objects.end == n => last.objects.end = n + 1,
                _ => passes.push(Pass { target: object.target, clear: false, objects: n..n + 1 }),
            }
        }
        passes
    }

    /// The textures drawn into (`RenderToTexture unit`), each once, by
    /// their index in [`Scene::textures`].
    pub fn render_targets(&self) -> Vec<usize> {
        let mut units: Vec<usize> =
            self.objects.iter().filter_map(|o| o.target).chain(self.clears.iter().filter_map(|c| c.target)).collect();
        units.sort_unstable();
        units.dedup();
        units
    }

    /// Triangles in all objects together.
    pub fn triangle_count(&self) -> usize {
        self.objects.iter().map(|o| o.mesh.triangle_count()).sum()
    }

    /// What the file made, a line per object, for GLIB's `Verbose`: each
    /// object with its program, lights, triangles, texture and target.
    pub fn summary(&self) -> String {
        let count = |n: usize, one: &str| match (n, one) {
            (1, _) => format!("1 {one}"),
            (_, "pass") => format!("{n} passes"),
            _ => format!("{n} {one}s"),
        };
        let size = self.window_size;
        let mut out = format!(
            "{}: {}×{} window, {}, {}, {}, {}\n",
            self.path.display(),
            size.x,
            size.y,
            count(self.programs.len(), "program"),
            count(self.objects.len(), "object"),
            count(self.triangle_count(), "triangle"),
            count(self.passes().len(), "pass")
        );
        for object in &self.objects {
            let program = match self.program_of(object) {
                None => "fixed-function OpenGL".to_string(),
                Some(p) => match &p.source {
                    ProgramSource::Builtin(b) => format!("program {} (built-in {})", p.name, b.shading.name()),
                    ProgramSource::Glsl { vertex, fragment, geometry, tessellation } => {
                        let mut files = vec![vertex.display().to_string()];
                        if let Some(t) = tessellation {
                            files.extend([t.control.display().to_string(), t.evaluation.display().to_string()]);
                        }
                        files.extend(geometry.iter().map(|g| g.path.display().to_string()));
                        files.push(fragment.display().to_string());
                        format!("program {} ({})", p.name, files.join(" + "))
                    }
                },
            };
            out.push_str(&format!(
                "  {}: {program}, {}, {}",
                object.label,
                count(object.lights.len(), "light"),
                count(object.mesh.triangle_count(), "triangle")
            ));
            if let Some(unit) = object.texture {
                out.push_str(&format!(", textured from unit {unit}"));
            }
            if let Some(target) = object.target {
                out.push_str(&format!(", drawn into texture unit {}", self.textures[target].unit));
            }
            out.push('\n');
        }
        out
    }
}

impl Default for Scene {
    /// An empty scene with glman's defaults.
    fn default() -> Self {
        Scene {
            path: PathBuf::new(),
            text: Arc::from(""),
            window_size: DEFAULT_WINDOW_SIZE,
            background: DEFAULT_BACKGROUND,
            camera: Camera::default(),
            objects: Vec::new(),
            programs: Vec::new(),
            provoking: ProvokingVertex::Last,
            parameters: Vec::new(),
            messages: Vec::new(),
            warnings: Vec::new(),
            verbose: false,
            timer: Timer::default(),
            textures: Vec::new(),
            noise: NoiseSizes::default(),
            clears: Vec::new(),
            files: Arc::new(DiskFiles),
        }
    }
}

/// Which vertex of a triangle a flat-shaded face takes its values from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ProvokingVertex {
    /// OpenGL's convention (and GLIB's default): the last vertex.
    #[default]
    Last,
    /// Vulkan's and wgpu's convention: the first vertex.
    First,
}

/// An object of a scene: its place in [`Scene::objects`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjectId(pub usize);

/// A program of a scene: its place in [`Scene::programs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ProgramId(pub usize);

/// One shape to draw.
#[derive(Debug, Clone)]
pub struct Object {
    /// The mesh in model coordinates; identical shapes share one mesh.
    pub mesh: Arc<Mesh>,
    /// The model matrix (the matrix stack when the shape appeared); the
    /// modelview is `camera.view * model`.
    pub model: Mat4,
    /// The current `Color` (the book's `aColor`; default white).
    pub color: Vec4,
    /// Its program; `None` is fixed-function OpenGL.
    pub program: Option<ProgramId>,
    /// Front and back materials, resolved (book uniforms applied).
    pub materials: Materials,
    /// The lights in effect, in eye space (book uniforms applied). For the
    /// user's GLSL they are indexed as OpenGL's are, `lights[i]` being
    /// `Light i` (up to the highest defined; one switched off, or not
    /// defined, is black), since a shader reads `gl_LightSource[i]` by number.
    pub lights: Arc<[Light]>,
    /// The light model in effect (book uniforms applied).
    pub light_model: LightModel,
    /// Drawn as lines (`WireTeapot`).
    pub wireframe: bool,
    /// What it is and where: `"Teapot (line 12)"`.
    pub label: String,
    /// The 2D texture unit a built-in program textures it with (`uTexUnit`
    /// on the program's `Program` line; OpenGL's `GL_MODULATE`); `None`
    /// for an untextured built-in and for the user's GLSL, whose samplers
    /// say what they read.
    pub texture: Option<u32>,
    /// The textures its units hold when it is drawn, indices into
    /// [`Scene::textures`], at most one per unit and kind: each texture
    /// command binds its texture for the shapes after it, replacing the one
    /// of its unit and kind (OpenGL's `glBindTexture`, one binding per unit
    /// and target). Shapes with the same bindings share the list.
    pub textures: Arc<[usize]>,
    /// `glShadeModel(GL_FLAT)` (glman's `Flat`, until `Smooth`): drawn with
    /// OpenGL's fixed function (no program), each triangle takes the colour
    /// of its provoking vertex. A program shades by its own varyings.
    pub shade_flat: bool,
    /// Where it is drawn: the window (`None`), or this texture of
    /// [`Scene::textures`] (after `RenderToTexture unit`, the unit's empty
    /// 2D texture then, until a `RenderToTexture` without one).
    pub target: Option<usize>,
}

/// A `Clear` command: it clears `target` (the window, or a render
/// target's unit) after the first `before` objects are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Clear {
    /// How many objects come before it.
    pub before: usize,
    /// What it clears: the window or a `RenderToTexture` texture (its
    /// index in [`Scene::textures`]).
    pub target: Option<usize>,
}

/// A run of objects drawn into one target ([`Scene::passes`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pass {
    /// The window (`None`) or this texture of [`Scene::textures`].
    pub target: Option<usize>,
    /// Whether it begins with a `Clear`.
    pub clear: bool,
    /// Its objects, indices into [`Scene::objects`] ([`Pass::object_ids`]).
    pub objects: std::ops::Range<usize>,
}

impl Pass {
    /// Its objects.
    pub fn object_ids(&self) -> impl Iterator<Item = ObjectId> + use<> {
        self.objects.clone().map(ObjectId)
    }
}

/// A shader program.
#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    /// The name on its `Program` line (a built-in used without one is named
    /// after its shading, e.g. `phong`).
    pub name: String,
    /// Built-in or the user's GLSL.
    pub source: ProgramSource,
    /// The uniforms its `Program` line sets, with current values.
    pub uniforms: Vec<Uniform>,
    /// The line of its `Program` (or `Builtin`) command.
    pub line: usize,
}

impl Program {
    /// The uniform named `name`.
    pub fn uniform(&self, name: &str) -> Option<&UniformValue> {
        self.uniforms.iter().find(|u| u.name == name).map(|u| &u.value)
    }
}

/// Where a program's shaders come from.
#[derive(Debug, Clone, PartialEq)]
pub enum ProgramSource {
    /// One of the CPU renderer's built-in programs.
    Builtin(Builtin),
    /// The user's GLSL files (paths resolved, files known to exist).
    Glsl {
        /// The vertex shader.
        vertex: PathBuf,
        /// The fragment shader.
        fragment: PathBuf,
        /// The geometry shader (`Geometry file.geom`), if any.
        geometry: Option<GeometryShader>,
        /// The tessellation shaders (`TessControl`, `TessEvaluation`), if any.
        tessellation: Option<TessellationShaders>,
    },
}

/// A program's tessellation control and evaluation shaders.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TessellationShaders {
    /// `TessControl file.tcs`.
    pub control: PathBuf,
    /// `TessEvaluation file.tes`.
    pub evaluation: PathBuf,
}

/// A program's geometry shader: its file and the primitive types GLIB's
/// `GeometryInput` and `GeometryOutput` gave (the words as written, e.g.
/// `gl_triangles`, for an old-style shader without layout qualifiers).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeometryShader {
    /// The file.
    pub path: PathBuf,
    /// `GeometryInput`'s word.
    pub input: Option<String>,
    /// `GeometryOutput`'s word.
    pub output: Option<String>,
}

/// A built-in program: a shading method and the lighting rules it follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Builtin {
    /// Where lighting is computed and how it is interpolated.
    pub shading: Shading,
    /// Specular formula and ambient rule.
    pub rules: Rules,
}

/// The shading methods of the chapter (and OpenGL's fixed function).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shading {
    /// Lighting per vertex, the provoking vertex's colour over the face (Figure 6.3).
    Flat,
    /// Lighting per vertex, colours interpolated (Gouraud, Figure 6.4).
    Smooth,
    /// Normals interpolated, lighting per fragment (Figure 6.5).
    Phong,
    /// Per-fragment lighting with anisotropic specular (Figure 6.7).
    Anisotropic,
    /// The chapter's spot-light program (Figure 6.2): the diffuse intensity
    /// lit at each vertex and interpolated, the spot's edge per fragment.
    Spot,
    /// Exercise 4's spot-light program: the whole ADS function at each
    /// fragment, the spot's edge fading the highlight too.
    SpotAds,
    /// Per-fragment lighting with exact surface normals (chapter 8).
    Exact,
    /// OpenGL's fixed-function per-vertex lighting.
    FixedFunction,
}

impl Shading {
    /// The lower-case name `Builtin` takes.
    pub fn name(self) -> &'static str {
        match self {
            Shading::Flat => "flat",
            Shading::Smooth => "smooth",
            Shading::Phong => "phong",
            Shading::Anisotropic => "anisotropic",
            Shading::Spot => "spot",
            Shading::SpotAds => "spotads",
            Shading::Exact => "exact",
            Shading::FixedFunction => "fixedfunction",
        }
    }
}

/// One uniform of a program and its value.
#[derive(Debug, Clone, PartialEq)]
pub struct Uniform {
    /// The GLSL name.
    pub name: String,
    /// The current value (a slider's current value; its range is in the
    /// matching [`Parameter`]).
    pub value: UniformValue,
}

/// A uniform's or parameter's value.
#[derive(Debug, Clone, PartialEq)]
pub enum UniformValue {
    /// A number written with a `.` or exponent, or a slider with one.
    Float(f32),
    /// A number written as an integer (`uTexUnit 6`), or a slider whose
    /// three numbers all are. A GPU back end converts by the shader's
    /// declaration, as glman does.
    Int(i32),
    /// `[a b c]`, or a vector property such as a light's position.
    Array(Vec<f32>),
    /// `<true>` / `<false>`.
    Bool(bool),
    /// `{r g b [a]}` (alpha 1 when not given).
    Color(Vec4),
}

impl UniformValue {
    /// The value as one number (an int widened, a bool as 0/1); `None` for
    /// arrays and colours.
    pub fn as_f32(&self) -> Option<f32> {
        match *self {
            UniformValue::Float(v) => Some(v),
            UniformValue::Int(v) => Some(v as f32),
            UniformValue::Bool(v) => Some(f32::from(u8::from(v))),
            _ => None,
        }
    }

    /// The value as a colour: a colour, a 3- or 4-array (alpha 1), or a
    /// number as a grey.
    pub fn as_color(&self) -> Option<Vec4> {
        match self {
            UniformValue::Color(c) => Some(*c),
            UniformValue::Array(a) if a.len() == 3 => Some(Vec4::new(a[0], a[1], a[2], 1.0)),
            UniformValue::Array(a) if a.len() == 4 => Some(Vec4::from_slice(a)),
            other => other.as_f32().map(|v| Vec4::new(v, v, v, 1.0)),
        }
    }
}

impl std::fmt::Display for UniformValue {
    /// As a GLIB file writes it: `2.5`, `6`, `[1 2 3]`, `true`, `{1 .5 0 1}`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let join = |v: &[f32]| v.iter().map(f32::to_string).collect::<Vec<_>>().join(" ");
        match self {
            UniformValue::Float(v) => write!(f, "{v}"),
            UniformValue::Int(v) => write!(f, "{v}"),
            UniformValue::Array(a) => write!(f, "[{}]", join(a)),
            UniformValue::Bool(b) => write!(f, "{b}"),
            UniformValue::Color(c) => write!(f, "{{{}}}", join(&c.to_array())),
        }
    }
}

/// How a viewer shows a parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Widget {
    /// A plain value (a number field).
    Value,
    /// glman's slider, with its range.
    Slider {
        /// Lower end.
        min: f32,
        /// Upper end.
        max: f32,
    },
    /// glman's check box.
    CheckBox,
    /// glman's colour picker.
    ColorPicker,
    /// Several numbers.
    Array,
}

/// A named value of the scene that `--set name=value` (or a viewer) can
/// change.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The unique name: a uniform's name (`uKa`), qualified by its program
    /// when several programs have it (`Ovals.uKa`); `light0.spotcutoff`;
    /// `translate2.tx` for a slider in the second `Translate`; …
    pub name: String,
    /// Other names `--set` accepts for it (a uniform's bare name when it is
    /// qualified: `--set uKa=…` sets every program's `uKa`).
    pub aliases: Vec<String>,
    /// How a viewer shows it.
    pub widget: Widget,
    /// The value in effect (after overrides).
    pub value: UniformValue,
    /// The value as the file writes it.
    pub written: UniformValue,
    /// The bytes to rewrite to store a new value in the file: a slider's
    /// current value, a check box's word, or the whole value otherwise.
    pub span: Span,
    /// Where `span` starts.
    pub position: Position,
}

impl Parameter {
    /// When an override (a `--set` item, a viewer's slider) replaced the
    /// file's value, the note an error at the file's value adds: the caret
    /// points at the file's text, the message speaks of this value.
    pub fn replaced_note(&self) -> Option<String> {
        (self.value != self.written)
            .then(|| format!("`{}={}` was set in place of the file's value", self.name, self.value))
    }
}

/// glman's built-in `uniform float Timer`: it ramps from 0 to 1 over
/// `period` seconds and starts again (Graphics Shaders, p. 478: 10 s a cycle
/// unless `Timer seconds` says otherwise).
///
/// A still image has no clock: it uses `value`, 0 unless
/// `--set Timer=…` gives one. A viewer animates it as
/// [`Timer::at`] says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timer {
    /// Seconds per cycle (`Timer seconds`; default [`DEFAULT_TIMER_PERIOD`]).
    pub period: f32,
    /// The value of `Timer` for a still image (`--set Timer=…`; default 0).
    pub value: f32,
}

/// glman's Timer period when a file has no `Timer` command, in seconds.
pub const DEFAULT_TIMER_PERIOD: f32 = 10.0;

/// The name of glman's built-in timer uniform (and of the `--set` name).
pub const TIMER_UNIFORM: &str = "Timer";

impl Default for Timer {
    fn default() -> Self {
        Timer { period: DEFAULT_TIMER_PERIOD, value: 0.0 }
    }
}

impl Timer {
    /// The value `Timer` has `seconds` after the start: the fraction of the
    /// current cycle, in [0, 1). A non-finite time gives 0.
    pub fn at(&self, seconds: f64) -> f32 {
        let period = f64::from(self.period);
        let t = (seconds / period).rem_euclid(1.0);
        if t.is_finite() { t as f32 } else { 0.0 }
    }
}

/// What kind of texture a unit holds, which decides the sampler type that
/// may read it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TextureKind {
    /// `Texture1D`: a `sampler1D` reads it.
    D1,
    /// `Texture2D`: a `sampler2D` reads it.
    D2,
    /// `Texture3D`: a `sampler3D` reads it.
    D3,
    /// `CubeMap`: six square faces, +x −x +y −y +z −z; a `samplerCube` reads it.
    Cube,
}

/// A texture a GLIB file binds to a texture unit.
#[derive(Clone, PartialEq)]
pub struct Texture {
    /// The texture unit (`Texture2D unit …`), which a sampler uniform names
    /// on the `Program` line (`uTexUnit 6`).
    pub unit: u32,
    /// 2D or 3D.
    pub kind: TextureKind,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Depth in texels (1 for a 2D texture; 6 faces for a cube map).
    pub depth: u32,
    /// The texels, RGBA8, x fastest, then y, then z (`None`: an empty
    /// texture, all zeros, `Texture2D unit w h`). A 2D image's (and each
    /// cube face's) rows run from the image's top; a 3D file's slices and rows are as the file
    /// stores them (glman hands them to `glTexImage3D` as they are, so row
    /// 0 is t = 0 and slice 0 is p = 0).
    pub rgba: Option<Arc<[u8]>>,
    /// A raw `.tex` file's float texels as they are, unclamped, laid out as
    /// `rgba` (which holds them clamped to bytes); `None` for bytes.
    pub floats: Option<Arc<[f32]>>,
    /// Whether texture coordinates clamp to its edge texels
    /// (`GL_CLAMP_TO_EDGE`) instead of repeating: a `Clamp` line came before
    /// its command (glman's `Clamp`, *inferred*).
    pub clamp: bool,
    /// The file it was read from (`None` for an empty texture and for a cube
    /// map, which has six).
    pub path: Option<PathBuf>,
    /// The line of its command.
    pub line: usize,
}

impl std::fmt::Debug for Texture {
    /// The texels by their count, not one by one.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Texture")
            .field("unit", &self.unit)
            .field("kind", &self.kind)
            .field("size", &(self.width, self.height, self.depth))
            .field("bytes", &self.rgba.as_ref().map(|r| r.len()))
            .field("path", &self.path)
            .field("line", &self.line)
            .finish()
    }
}

impl Texture {
    /// The texel at column `x`, row `y` of slice 0 (row 0 a 2D image's top),
    /// as floats in [0, 1]; `None` outside the texture. An empty texture is
    /// all zeros.
    pub fn texel(&self, x: u32, y: u32) -> Option<Vec4> {
        self.texel_at(x, y, 0)
    }

    /// The texel at column `x`, row `y`, slice `z`, as [`Texture::texel`].
    pub fn texel_at(&self, x: u32, y: u32, z: u32) -> Option<Vec4> {
        if x >= self.width || y >= self.height || z >= self.depth {
            return None;
        }
        let Some(rgba) = &self.rgba else { return Some(Vec4::ZERO) };
        let i = 4 * ((z as usize * self.height as usize + y as usize) * self.width as usize + x as usize);
        let c = rgba.get(i..i + 4)?;
        Some(Vec4::new(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32) / 255.0)
    }
}

/// The sizes of glman's built-in noise textures: `Noise2` (a 2D texture on
/// unit 2) is `noise2 × noise2` texels, `Noise3` (3D, unit 3) `noise3`³.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NoiseSizes {
    /// `Noise2D n` (default [`crate::noise::DEFAULT_NOISE2_SIZE`]).
    pub noise2: u32,
    /// `Noise3D n` (default [`crate::noise::DEFAULT_NOISE3_SIZE`]).
    pub noise3: u32,
}

impl Default for NoiseSizes {
    fn default() -> Self {
        NoiseSizes { noise2: crate::noise::DEFAULT_NOISE2_SIZE, noise3: crate::noise::DEFAULT_NOISE3_SIZE }
    }
}
