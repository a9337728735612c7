//! Lowering: walking a parsed GLIB file as glman runs it, into a [`Scene`].
//!
//! The walk keeps OpenGL's state: the matrix stack (each `Translate`,
//! `Rotate`, `Scale` post-multiplies the current matrix, so the transform
//! listed last acts first on the geometry; `PushMatrix`/`PopMatrix` save and
//! restore it), the current colour, the current program, and the lighting
//! state (`lighting.rs`). Each shape becomes an [`Object`] with the state in
//! effect when it appears.
//!
//! The camera commands (`WindowSize`, `Perspective`, `Ortho`, `LookAt`) are
//! global in glman, wherever they appear: a first pass reads them, so that a
//! `Light` placed before the `LookAt` is still transformed by the view. When
//! one appears twice, the later one wins (with a message).
//!
//! Errors do not stop the walk: every problem is collected and reported
//! together; a shape whose arguments are wrong is skipped.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{Mat4, UVec2, Vec3, Vec4};
use shadelab_light::{AmbientRule, Brush, Rules, Specular};

use crate::ast::{Command, Glib, Op, Value};
use crate::camera::{self, Camera, DEFAULT_FAR, DEFAULT_FOVY, DEFAULT_NEAR, Projection};
use crate::commands::spec_of;
use crate::diag::{Error, ErrorKind};
use crate::lighting::{BOOK_UNIFORMS, Lighting, MAX_LIGHTS};
use crate::overrides::Overrides;
use crate::params::{Params, VectorKind, color_of};
use crate::parse::parse;
use crate::scene::TextureKind;
use crate::scene::{
    Builtin, GeometryShader, Object, Program, ProgramSource, ProvokingVertex, Scene, Shading, TessellationShaders,
    Uniform, UniformValue,
};
use crate::shapes::ShapeCache;
use crate::source::{Source, Span};
use crate::textures::TEXTURE_UNIFORM;
use shadelab_files::FileSource;

/// Largest window side.
pub const MAX_WINDOW_SIZE: u32 = 8192;

/// Reads, parses and lowers the file at `path`.
pub(crate) fn load(files: Arc<dyn FileSource>, path: &Path, overrides: &Overrides) -> Result<Scene, Error> {
    let bytes = files.read(path).map_err(|e| Error::in_file(path, ErrorKind::Io(e.to_string())))?;
    let (source, lossy) = Source::from_bytes(path, &bytes);
    let mut scene = lower_source(files, &source, overrides)?;
    if lossy {
        scene.messages.insert(0, format!("{}: not valid UTF-8; each bad byte reads as `?`", path.display()));
    }
    Ok(scene)
}

/// Parses and lowers `source`.
pub(crate) fn lower_source(files: Arc<dyn FileSource>, source: &Source, overrides: &Overrides) -> Result<Scene, Error> {
    let glib = parse(source)?;
    let mut lowerer = Lowerer::new(files, source, overrides, &glib);
    for (span, warning) in &glib.warnings {
        lowerer.params.warn(*span, warning);
    }
    lowerer.run(&glib);
    lowerer.finish()
}

/// The name of positional argument `i` as the line's form has it (`Scale s`
/// or `Scale sx sy sz`; `DiskXY radius slices` or `DiskXY z radius …`).
pub(crate) fn arg_name(cmd: &Command, i: usize) -> &'static str {
    match (cmd.op, cmd.args.len()) {
        (Op::Scale, 1) => "s",
        (Op::Cube, 1) => "size",
        (Op::DiskXY, 1 | 2) => ["radius", "slices"][i],
        _ => spec_of(cmd.op).args[i].name,
    }
}

/// Whether `object`'s bounding box, placed by its model matrix, holds the
/// origin: the default eye would be inside it.
fn surrounds_origin(object: &Object) -> bool {
    let positions = &object.mesh.positions;
    let (lo, hi) = positions.iter().fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    // The origin in the object's own coordinates, against the box there.
    let origin = object.model.inverse().transform_point3(Vec3::ZERO);
    !positions.is_empty() && origin.cmpge(lo).all() && origin.cmple(hi).all()
}

/// `GeometryInput`'s words: OpenGL's primitive names (`GL_TRIANGLES`).
const GEOMETRY_INPUTS: [&str; 5] =
    ["gl_points", "gl_lines", "gl_lines_adjacency", "gl_triangles", "gl_triangles_adjacency"];
/// `GeometryOutput`'s words.
const GEOMETRY_OUTPUTS: [&str; 3] = ["gl_points", "gl_line_strip", "gl_triangle_strip"];

/// Where the next `Program` gets its shaders.
#[derive(Debug, Clone, Copy)]
enum Mode {
    /// No `Vertex`, `Fragment` or `Builtin` yet.
    Nothing,
    /// The last shader lines were `Vertex`/`Fragment`.
    Glsl,
    /// The last was `Builtin`; the program it made, while no shape used it
    /// yet, is the one a following `Program` line names.
    Builtin(Builtin, Option<usize>),
}

/// The walk's state.
pub(crate) struct Lowerer<'a> {
    source: &'a Source,
    pub(crate) base_dir: PathBuf,
    pub(crate) params: Params<'a>,
    pub(crate) scene: Scene,
    view: Mat4,
    model: Mat4,
    stack: Vec<(Mat4, Span, String)>,
    color: Vec4,
    lighting: Lighting,
    /// The last `Vertex`/`Fragment` files (`Err` after a reported error).
    vertex: Option<Result<PathBuf, ()>>,
    fragment: Option<Result<PathBuf, ()>>,
    /// The last `Geometry` file, and what `GeometryInput`/`GeometryOutput` gave.
    geometry: Option<Result<PathBuf, ()>>,
    geometry_input: Option<String>,
    geometry_output: Option<String>,
    /// The last `TessControl` and `TessEvaluation` files.
    tess_control: Option<Result<PathBuf, ()>>,
    tess_evaluation: Option<Result<PathBuf, ()>>,
    /// `NumPatchVertices` (OpenGL's `GL_PATCH_VERTICES`, 3 until set).
    pub(crate) patch_vertices: u32,
    /// The `glBegin` being read, and the `glVertex`es since (`None` for a
    /// refused `glBegin`, whose vertices are read and dropped).
    immediate: Option<(Command, Option<Vec<[f32; 4]>>)>,
    mode: Mode,
    /// The program shapes are drawn with now.
    pub(crate) current: Option<usize>,
    pub(crate) shapes: ShapeCache,
    counts: HashMap<&'static str, usize>,
    light_counts: HashMap<usize, usize>,
    program_counts: HashMap<String, usize>,
    /// How many `Program` lines set each uniform name.
    uniform_programs: HashMap<String, usize>,
    /// Where each camera command (and `Background`) was last seen, for
    /// repeat messages.
    camera_lines: HashMap<Op, usize>,
    /// Where shapes are drawn: the window, or a `RenderToTexture`
    /// texture (its index in `scene.textures`).
    pub(crate) target: Option<usize>,
    /// What the texture units hold now, for the next shape
    /// ([`Object::textures`]).
    pub(crate) bindings: Arc<[usize]>,
    /// `Flat` (`glShadeModel(GL_FLAT)`) until `Smooth`.
    pub(crate) shade_flat: bool,
    /// Whether the textures loaded from here on clamp (after `Clamp`).
    pub(crate) clamp_textures: bool,
    /// Texture units whose texture command failed (already reported).
    pub(crate) failed_textures: std::collections::HashSet<u32>,
}

impl<'a> Lowerer<'a> {
    fn new(files: Arc<dyn FileSource>, source: &'a Source, overrides: &Overrides, glib: &Glib) -> Lowerer<'a> {
        // Files the scene names are relative to its folder; for a scene in
        // the working directory that is "", so they read as written.
        let base_dir = source.path().parent().map(Path::to_path_buf).unwrap_or_default();
        let mut uniform_programs = HashMap::new();
        for cmd in glib.commands.iter().filter(|c| c.op == Op::Program) {
            for u in &cmd.uniforms {
                *uniform_programs.entry(u.name.text.clone()).or_insert(0) += 1;
            }
        }
        let file_has_lights = glib.commands.iter().any(|c| c.op == Op::Light);
        Lowerer {
            source,
            base_dir,
            params: Params::new(source, overrides),
            scene: Scene { path: source.path().to_path_buf(), text: source.shared_text(), files, ..Scene::default() },
            view: Camera::default().view,
            model: Mat4::IDENTITY,
            stack: Vec::new(),
            color: Vec4::ONE,
            lighting: Lighting::new(file_has_lights),
            vertex: None,
            fragment: None,
            geometry: None,
            geometry_input: None,
            geometry_output: None,
            tess_control: None,
            tess_evaluation: None,
            patch_vertices: 3,
            immediate: None,
            mode: Mode::Nothing,
            current: None,
            shapes: ShapeCache::default(),
            counts: HashMap::new(),
            light_counts: HashMap::new(),
            program_counts: HashMap::new(),
            uniform_programs,
            camera_lines: HashMap::new(),
            target: None,
            bindings: Arc::from([]),
            clamp_textures: false,
            shade_flat: false,
            failed_textures: Default::default(),
        }
    }

    pub(crate) fn line(&self, span: Span) -> usize {
        self.source.position(span.start).line
    }

    /// `translate2`: the command's name and its occurrence number, which
    /// prefixes its parameters' names.
    pub(crate) fn base(&mut self, op: Op) -> String {
        let name = spec_of(op).name;
        let n = self.counts.entry(name).or_insert(0);
        *n += 1;
        format!("{}{n}", name.to_ascii_lowercase())
    }

    /// Positional argument `i` as a number (a slider is registered).
    pub(crate) fn num_arg(&mut self, cmd: &Command, base: &str, i: usize) -> Option<f32> {
        let scalar = cmd.scalar(i)?;
        Some(self.params.scalar(&format!("{base}.{}", arg_name(cmd, i)), &[], scalar, false, false))
    }

    fn run(&mut self, glib: &Glib) {
        let is_camera = |op| matches!(op, Op::WindowSize | Op::Perspective | Op::Ortho | Op::LookAt);
        for cmd in glib.commands.iter().filter(|c| is_camera(c.op)) {
            self.camera_command(cmd);
        }
        self.view = self.scene.camera.view;
        for cmd in glib.commands.iter().filter(|c| !is_camera(c.op)) {
            self.command(cmd);
        }
        for (_, span, name) in std::mem::take(&mut self.stack) {
            self.params.warn(span, format!("{name} is never popped; glman draws the file as it is"));
        }
    }

    fn finish(mut self) -> Result<Scene, Error> {
        self.timer_override();
        if !self.camera_lines.contains_key(&Op::LookAt)
            && let Some(around) = self.scene.objects.iter().find(|o| surrounds_origin(o))
        {
            self.scene.messages.push(format!(
                "no LookAt: the eye is at the origin looking down -Z, as glman's, and {} is around it \
                 (`Translate 0 0 -3` before it, or `LookAt 0 0 3  0 0 0  0 1 0`, steps back from it)",
                around.label
            ));
        }
        self.params.finish();
        let mut parameters = std::mem::take(&mut self.params.list);
        parameters.sort_by_key(|p| p.span.start);
        self.scene.parameters = parameters;
        self.scene.warnings = std::mem::take(&mut self.params.warnings);
        match Error::combine(std::mem::take(&mut self.params.errors)) {
            Some(error) => Err(error),
            None => Ok(self.scene),
        }
    }

    fn note_repeat(&mut self, cmd: &Command) {
        let line = self.line(cmd.span);
        let op = if cmd.op == Op::Ortho { Op::Perspective } else { cmd.op };
        if let Some(previous) = self.camera_lines.insert(op, line) {
            let what = if op == Op::Background { "the background colour" } else { "the projection or view" };
            self.scene.messages.push(format!(
                "{}: line {line}: {} replaces {what} given on line {previous}",
                self.source.path().display(),
                cmd.name.text
            ));
        }
    }

    fn camera_command(&mut self, cmd: &Command) {
        self.note_repeat(cmd);
        let base = self.base(cmd.op);
        let nums: Vec<Option<f32>> = (0..cmd.args.len()).map(|i| self.num_arg(cmd, &base, i)).collect();
        let n = |i: usize| nums.get(i).copied().flatten();
        let span = |i: usize| cmd.scalar(i).map_or(cmd.name.span, |s| s.value_span());
        match cmd.op {
            Op::WindowSize => {
                if let (Some(w), Some(h)) = (n(0), n(1)) {
                    let w = self.check_count("window width", w, span(0), 1, MAX_WINDOW_SIZE);
                    let h = self.check_count("window height", h, span(1), 1, MAX_WINDOW_SIZE);
                    if let (Some(w), Some(h)) = (w, h) {
                        self.scene.window_size = UVec2::new(w, h);
                    }
                }
            }
            Op::Perspective => {
                let fovy = n(0).unwrap_or(DEFAULT_FOVY);
                let (near, far) = (n(1).unwrap_or(DEFAULT_NEAR), n(2).unwrap_or(DEFAULT_FAR));
                let mut ok = true;
                if !(fovy > 0.0 && fovy < 180.0) {
                    self.invalid(span(0), format!("the field of view must be between 0 and 180 degrees, found {fovy}"));
                    ok = false;
                }
                if near <= 0.0 {
                    self.invalid(span(1), format!("the near plane must be in front of the eye (> 0), found {near}"));
                    ok = false;
                } else if far <= near {
                    self.invalid(span(2), format!("the far plane ({far}) must be beyond the near plane ({near})"));
                    ok = false;
                }
                if ok {
                    self.scene.camera.projection = Projection::Perspective { fovy_degrees: fovy, near, far };
                }
            }
            Op::Ortho => {
                let [left, right, bottom, top] =
                    [0, 1, 2, 3].map(|i| n(i).unwrap_or(if i % 2 == 0 { -1.0 } else { 1.0 }));
                let (near, far) = (n(4).unwrap_or(DEFAULT_NEAR), n(5).unwrap_or(DEFAULT_FAR));
                let mut ok = true;
                for (a, b, i, what) in [
                    (left, right, 1, "left and right"),
                    (bottom, top, 3, "bottom and top"),
                    (near, far, 5, "near and far"),
                ] {
                    if a == b {
                        self.invalid(span(i), format!("Ortho: the {what} planes are the same ({a})"));
                        ok = false;
                    }
                }
                if ok {
                    self.scene.camera.projection = Projection::Ortho { left, right, bottom, top, near, far };
                }
            }
            _ => {
                let v = |i: usize| Vec3::new(n(i).unwrap_or(0.0), n(i + 1).unwrap_or(0.0), n(i + 2).unwrap_or(0.0));
                let (eye, center, up) = (v(0), v(3), v(6));
                let sight = center - eye;
                if sight.length_squared() == 0.0 {
                    self.invalid(cmd.name.span, "LookAt: the eye and the center are the same point".into());
                } else if sight.normalize().cross(up).length_squared() <= 1e-12 {
                    self.invalid(span(6), "LookAt: the up vector is zero or along the line of sight".into());
                } else {
                    let projection = self.scene.camera.projection;
                    self.scene.camera = Camera { projection, view: camera::look_at(eye, center, up), eye, center, up };
                }
            }
        }
    }

    fn invalid(&mut self, span: Span, message: String) {
        self.params.fail(span, ErrorKind::Invalid(message));
    }

    fn command(&mut self, cmd: &Command) {
        match cmd.op {
            Op::Background | Op::Color => {
                let base = self.base(cmd.op);
                let values: Vec<f32> = (0..cmd.args.len()).filter_map(|i| self.num_arg(cmd, &base, i)).collect();
                let c = color_of(&values);
                if cmd.op == Op::Color {
                    self.color = c;
                } else {
                    // One background for the whole scene (every pass's Clear too).
                    self.note_repeat(cmd);
                    self.scene.background = c;
                }
            }
            Op::Translate | Op::Rotate | Op::Scale => self.transform(cmd),
            Op::PushMatrix => self.stack.push((self.model, cmd.name.span, cmd.name.text.clone())),
            Op::PopMatrix => match self.stack.pop() {
                Some((m, _, _)) => self.model = m,
                None => self.params.fail(cmd.name.span, ErrorKind::PopWithoutPush(cmd.name.text.clone())),
            },
            // A shader line replaces a `Builtin` as what the next `Program` links.
            Op::Vertex => {
                self.vertex = Some(self.shader(cmd, "vertex", "vert"));
                self.mode = Mode::Glsl;
            }
            Op::Fragment => {
                self.fragment = Some(self.shader(cmd, "fragment", "frag"));
                self.mode = Mode::Glsl;
            }
            Op::Geometry => {
                self.geometry = Some(self.shader(cmd, "geometry", "geom"));
                self.mode = Mode::Glsl;
            }
            Op::TessControl => {
                self.tess_control = Some(self.shader(cmd, "tessellation control", "tcs"));
                self.mode = Mode::Glsl;
            }
            Op::TessEvaluation => {
                self.tess_evaluation = Some(self.shader(cmd, "tessellation evaluation", "tes"));
                self.mode = Mode::Glsl;
            }
            Op::NumPatchVertices | Op::GlBegin | Op::GlVertex | Op::GlEnd => self.immediate(cmd),
            Op::Program => self.program(cmd),
            Op::Builtin => self.builtin(cmd),
            Op::Light => self.light(cmd),
            Op::Material => {
                let base = self.base(cmd.op);
                self.lighting.material(cmd, &base, &mut self.params);
            }
            Op::LightModel => {
                let base = self.base(cmd.op);
                self.lighting.light_model(cmd, &base, &mut self.params);
            }
            Op::ProvokingVertex => {
                let first = cmd.word(0).is_some_and(|w| w.text == "first");
                self.scene.provoking = if first { ProvokingVertex::First } else { ProvokingVertex::Last };
            }
            Op::Verbose => self.scene.verbose = true,
            Op::MessageBox => self.scene.messages.push(cmd.word(0).map_or(String::new(), |w| w.text.clone())),
            Op::Gstap => {} // the book's names are always available
            Op::Clamp | Op::ShadeModel | Op::PointSize | Op::PointSizeMode | Op::GeometryPrimitive | Op::LineWidth => {
                self.gl_state(cmd)
            }
            Op::Texture2D | Op::Texture3D | Op::CubeMap | Op::Texture1D | Op::RenderToTexture
                if cmd.word_args().any(|w| w.text == "<") =>
            {
                let slider = cmd.word_args().find(|w| w.text == "<").expect("found above");
                let message = format!("{} takes plain numbers and file names, not sliders", cmd.name.text);
                self.params.fail(slider.span, ErrorKind::Invalid(message));
            }
            Op::Texture2D | Op::Texture3D | Op::CubeMap | Op::Texture1D => {
                let before = self.params.errors.len();
                match cmd.op {
                    Op::Texture2D => self.texture2d(cmd),
                    Op::Texture3D => self.texture_raw(cmd, TextureKind::D3),
                    Op::CubeMap => self.cube_map(cmd),
                    _ => self.texture_raw(cmd, TextureKind::D1),
                }
                // A unit whose texture failed to load is not also "empty" later.
                let unit = cmd.word(0).and_then(|w| w.text.parse::<u32>().ok());
                if let (true, Some(unit)) = (self.params.errors.len() > before, unit) {
                    self.failed_textures.insert(unit);
                }
            }
            Op::RenderToTexture => self.render_to_texture(cmd),
            Op::Clear => {
                let clear = crate::scene::Clear { before: self.scene.objects.len(), target: self.target };
                self.scene.clears.push(clear);
            }
            Op::Noise2D | Op::Noise3D => self.noise_size(cmd),
            Op::Timer => self.timer(cmd),
            Op::Teapot
            | Op::WireTeapot
            | Op::Sphere
            | Op::Torus
            | Op::Cube
            | Op::Cylinder
            | Op::Cone
            | Op::DiskXY
            | Op::QuadXY
            | Op::QuadXZ
            | Op::QuadYZ
            | Op::Obj
            | Op::ObjAdj
            | Op::ObjPatch
            | Op::Triangles
            | Op::LinesAdjacency
            | Op::QuadBox
            | Op::PointCloud
            | Op::Xarrow
            | Op::Shp
            | Op::Hair => self.shape(cmd),
            Op::WindowSize | Op::Perspective | Op::Ortho | Op::LookAt => {}
        }
    }

    fn transform(&mut self, cmd: &Command) {
        let base = self.base(cmd.op);
        let n: Vec<f32> = (0..cmd.args.len()).map(|i| self.num_arg(cmd, &base, i).unwrap_or(0.0)).collect();
        let get = |i: usize| n.get(i).copied().unwrap_or(0.0);
        let m = match cmd.op {
            Op::Translate => Mat4::from_translation(Vec3::new(get(0), get(1), get(2))),
            Op::Scale if n.len() == 1 => Mat4::from_scale(Vec3::splat(get(0))),
            Op::Scale => Mat4::from_scale(Vec3::new(get(0), get(1), get(2))),
            _ => {
                let axis = Vec3::new(get(1), get(2), get(3));
                if axis.length_squared() == 0.0 {
                    self.invalid(cmd.name.span, "Rotate: the axis is zero".into());
                    return;
                }
                camera::rotate(get(0), axis)
            }
        };
        self.model *= m;
    }

    /// The file `written` names, beside the scene, found as glman on
    /// Windows finds it ([`FileSource::find`]: `\` for `/`, names whose
    /// case differs), with a warning saying what was assumed.
    pub(crate) fn file_path(&mut self, span: Span, written: &str) -> PathBuf {
        let found = self.scene.files.find(&self.base_dir, written);
        if let Some(note) = found.note {
            self.params.warn(span, note);
        }
        found.path
    }

    /// glman's commands that set OpenGL state: `Clamp` (textures after it
    /// clamp, with a warning: inferred) and `Flat`/`Smooth` (the fixed
    /// function's shade model) act; the others are read (their numbers may
    /// be sliders), and a note says what they do.
    fn gl_state(&mut self, cmd: &Command) {
        match cmd.op {
            Op::Clamp => {
                self.clamp_textures = true;
                let message = "Clamp: the textures loaded after it clamp their coordinates to the edge texels \
                               (GL_CLAMP_TO_EDGE) instead of repeating (inferred from glman's course files)";
                return self.params.warn(cmd.name.span, message);
            }
            Op::ShadeModel => self.shade_flat = cmd.name.text.eq_ignore_ascii_case("flat"),
            Op::GeometryPrimitive => return self.geometry_primitive(cmd),
            Op::PointSize | Op::PointSizeMode | Op::LineWidth => {
                let base = self.base(cmd.op);
                self.num_arg(cmd, &base, 0);
            }
            _ => {}
        }
        let what = match cmd.op {
            Op::LineWidth => "is ignored: lines are drawn one pixel wide",
            Op::PointSize | Op::PointSizeMode => {
                "sizes points; wgpu draws every point one pixel wide (WebGPU has no point size), so points stay 1 pixel"
            }
            Op::ShadeModel => {
                "is glShadeModel: it shades the shapes drawn with no program (OpenGL's fixed function); a program shades flat or smooth by its own `flat` varyings"
            }
            _ => return,
        };
        let line = self.line(cmd.span);
        self.scene.messages.push(format!("line {line}: {} {what}", cmd.name.text));
    }

    /// `GeometryInput type` / `GeometryOutput type`: the primitive types
    /// of the geometry shaders that follow, for old-style (EXT) shaders
    /// that have no layout qualifiers (a shader's own layout wins).
    fn geometry_primitive(&mut self, cmd: &Command) {
        let Some(word) = cmd.word(0) else { return };
        let input = cmd.name.text.eq_ignore_ascii_case("GeometryInput");
        let known: &[&str] = if input { &GEOMETRY_INPUTS } else { &GEOMETRY_OUTPUTS };
        let lower = word.text.to_ascii_lowercase();
        if !known.contains(&lower.as_str()) {
            let message = format!("{} takes one of {}", cmd.name.text, known.join(", "));
            return self.params.fail(word.span, ErrorKind::Invalid(message));
        }
        if input { self.geometry_input = Some(lower) } else { self.geometry_output = Some(lower) }
    }

    /// Finds a shader file: as written, then with the stage's extension.
    fn shader(&mut self, cmd: &Command, stage: &str, extension: &str) -> Result<PathBuf, ()> {
        let Some(file) = cmd.word(0) else { return Err(()) };
        let given = self.file_path(file.span, &file.text);
        let mut tried = vec![given.clone()];
        if self.scene.files.is_file(&given) {
            return Ok(given);
        }
        if Path::new(&file.text).extension().is_none_or(|e| e != extension) {
            let with = self.file_path(file.span, &format!("{}.{extension}", file.text));
            if self.scene.files.is_file(&with) {
                return Ok(with);
            }
            tried.push(with);
        }
        self.params.fail(file.span, ErrorKind::ShaderNotFound { stage: stage.into(), tried });
        Err(())
    }

    fn builtin(&mut self, cmd: &Command) {
        let shading = match cmd.word(0).map_or("phong", |w| w.text.as_str()) {
            "flat" => Shading::Flat,
            "smooth" | "gouraud" => Shading::Smooth,
            "phong" => Shading::Phong,
            "anisotropic" => Shading::Anisotropic,
            "spot" => Shading::Spot,
            "spotads" => Shading::SpotAds,
            "exact" => Shading::Exact,
            _ => Shading::FixedFunction,
        };
        let mut rules = match shading {
            Shading::FixedFunction => Rules::OPENGL,
            Shading::Anisotropic => Rules { specular: Specular::Anisotropic(Brush::Tangent), ..Rules::BOOK },
            _ => Rules::BOOK,
        };
        let word = |key: &str| match cmd.prop(key).map(|p| &p.value) {
            Some(Value::Word(w)) => Some(w.clone()),
            _ => None,
        };
        if let Some(w) = word("specular") {
            rules.specular = match w.text.as_str() {
                "reflection" => Specular::Reflection,
                "halfangle" => Specular::HalfAngle,
                _ => Specular::Anisotropic(Brush::Tangent),
            };
        }
        if let Some(w) = word("brush") {
            let brush = if w.text == "bitangent" { Brush::Bitangent } else { Brush::Tangent };
            match rules.specular {
                Specular::Anisotropic(_) => rules.specular = Specular::Anisotropic(brush),
                _ => self.invalid(w.span, "`brush` applies to anisotropic specular: add `specular anisotropic`".into()),
            }
        }
        if let Some(w) = word("ambient") {
            rules.ambient = if w.text == "book" { AmbientRule::Book } else { AmbientRule::OpenGl };
        }
        let builtin = Builtin { shading, rules };
        let index = self.scene.programs.len();
        let line = self.line(cmd.span);
        self.scene.programs.push(Program {
            name: shading.name().to_string(),
            source: ProgramSource::Builtin(builtin),
            uniforms: Vec::new(),
            line,
        });
        self.current = Some(index);
        self.mode = Mode::Builtin(builtin, Some(index));
    }

    fn program(&mut self, cmd: &Command) {
        let name = cmd.word(0).map_or(String::new(), |w| w.text.clone());
        let line = self.line(cmd.span);
        let Some((source, reuse)) = self.program_source(cmd, &name) else {
            self.current = None;
            return;
        };
        let k = self.program_counts.entry(name.clone()).or_insert(0);
        *k += 1;
        let qualified = if *k > 1 { format!("{name}#{k}") } else { name.clone() };
        let shading = match source {
            ProgramSource::Builtin(b) => Some(b.shading),
            ProgramSource::Glsl { .. } => None,
        };
        let uniforms =
            cmd.uniforms.iter().filter_map(|u| self.program_uniform(u, &name, &qualified, line, shading)).collect();
        let program = Program { name, source, uniforms, line };
        let index = match reuse {
            Some(index) if index < self.scene.programs.len() => {
                self.scene.programs[index] = program;
                index
            }
            _ => {
                self.scene.programs.push(program);
                self.scene.programs.len() - 1
            }
        };
        if let Mode::Builtin(_, reuse) = &mut self.mode {
            *reuse = None;
        }
        self.current = Some(index);
    }

    /// What a `Program` line draws with: the built-in a `Builtin` chose (and
    /// the program it replaces), or the `Vertex` and `Fragment` files before
    /// it; `None` (the error noted) when a shader is missing or unreadable.
    fn program_source(&mut self, cmd: &Command, name: &str) -> Option<(ProgramSource, Option<usize>)> {
        if let Mode::Builtin(builtin, reuse) = self.mode {
            return Some((ProgramSource::Builtin(builtin), reuse));
        }
        let missing = |stage: &str, command: &str| ErrorKind::ProgramIncomplete {
            program: name.to_string(),
            stage: stage.into(),
            command: command.into(),
        };
        match (&self.vertex, &self.fragment) {
            _ if [&self.geometry, &self.tess_control, &self.tess_evaluation]
                .iter()
                .any(|s| matches!(s, Some(Err(())))) =>
            {
                None
            }
            (Some(Ok(vertex)), Some(Ok(fragment))) => {
                let tessellation = match (&self.tess_control, &self.tess_evaluation) {
                    (Some(Ok(control)), Some(Ok(evaluation))) => {
                        Some(TessellationShaders { control: control.clone(), evaluation: evaluation.clone() })
                    }
                    (None, None) => None,
                    (None, _) => {
                        self.params.fail(cmd.name.span, missing("tessellation control", "TessControl"));
                        return None;
                    }
                    _ => {
                        self.params.fail(cmd.name.span, missing("tessellation evaluation", "TessEvaluation"));
                        return None;
                    }
                };
                let geometry = match &self.geometry {
                    Some(Ok(path)) => Some(GeometryShader {
                        path: path.clone(),
                        input: self.geometry_input.clone(),
                        output: self.geometry_output.clone(),
                    }),
                    _ => None,
                };
                let source =
                    ProgramSource::Glsl { vertex: vertex.clone(), fragment: fragment.clone(), geometry, tessellation };
                Some((source, None))
            }
            (Some(Err(())), _) | (_, Some(Err(()))) => None,
            (None, _) => {
                self.params.fail(cmd.name.span, missing("vertex", "Vertex"));
                None
            }
            (_, None) => {
                self.params.fail(cmd.name.span, missing("fragment", "Fragment"));
                None
            }
        }
    }

    /// One `name value` of a `Program` line as a uniform (its slider made,
    /// under the program-qualified name when several programs share it);
    /// on a built-in program, a note where the built-in does not use it.
    fn program_uniform(
        &mut self,
        u: &crate::ast::UniformDecl,
        program: &str,
        qualified: &str,
        line: usize,
        shading: Option<Shading>,
    ) -> Option<Uniform> {
        let short = u.name.text.clone();
        let long = format!("{qualified}.{short}");
        let shared = self.uniform_programs.get(&short).copied().unwrap_or(0) > 1;
        let (pname, aliases) = if shared { (long, vec![short.clone()]) } else { (short.clone(), vec![long]) };
        let mut value = match &u.value {
            Value::Scalar(s) => self.params.scalar_value(&pname, &aliases, s, true, true),
            Value::Check(c) => UniformValue::Bool(self.params.check(&pname, &aliases, c.value, c.word, c.boxed, true)),
            Value::Vector(v) if v.delim == Some(crate::lex::Delim::Brace) => UniformValue::Color(color_of(
                &self.params.vector(&pname, &aliases, v, VectorKind::Color, true, true, &[]),
            )),
            Value::Vector(v) => {
                UniformValue::Array(self.params.vector(&pname, &aliases, v, VectorKind::Array, true, true, &[]))
            }
            Value::Word(_) => return None,
        };
        if shading.is_some() && short == TEXTURE_UNIFORM {
            value = self.builtin_texture_unit(&value, u.value.span());
        } else if shading == Some(Shading::FixedFunction) {
            self.scene.messages.push(format!(
                "line {line}: Program {program}: the fixed-function program uses no uniform but {TEXTURE_UNIFORM}; \
                 `{short}` is ignored"
            ));
        } else if shading.is_some() {
            if !BOOK_UNIFORMS.contains(&short.as_str()) {
                self.scene.messages.push(format!(
                    "line {line}: Program {program}: the built-in program does not use `{short}` (it uses {}, {TEXTURE_UNIFORM})",
                    BOOK_UNIFORMS.join(", ")
                ));
            } else if let UniformValue::Int(i) = value {
                value = UniformValue::Float(i as f32);
            }
        }
        Some(Uniform { name: short, value })
    }

    fn light(&mut self, cmd: &Command) {
        let Some(scalar) = cmd.scalar(0) else { return };
        let span = scalar.value_span();
        let Some(index) = self.check_count("Light index", scalar.value(), span, 0, MAX_LIGHTS as u32 - 1) else {
            return;
        };
        let index = index as usize;
        let k = self.light_counts.entry(index).or_insert(0);
        *k += 1;
        let base = if *k > 1 { format!("light{index}#{k}") } else { format!("light{index}") };
        let modelview = self.view * self.model;
        self.lighting.light(cmd, index, &base, modelview, &mut self.params);
    }

    fn shape(&mut self, cmd: &Command) {
        let base = self.base(cmd.op);
        let Some(mesh) = self.shape_mesh(cmd, &base) else { return };
        self.object(cmd, mesh);
    }

    /// `NumPatchVertices n`, and the immediate-mode patches
    /// `glBegin gl_patches`, `glVertex x y z [w]` …, `glEnd`: the vertices
    /// between `glBegin` and `glEnd`, `n` per patch, become one shape.
    fn immediate(&mut self, cmd: &Command) {
        let numbers: Vec<(f32, Span)> =
            cmd.word_args().filter_map(|w| crate::lex::parse_number(&w.text).map(|(v, _)| (v, w.span))).collect();
        let given = cmd.word_args().count();
        match cmd.op {
            Op::NumPatchVertices => match numbers.as_slice() {
                [(n, _)] if given == 1 && n.fract() == 0.0 && (1.0..=32.0).contains(n) => {
                    self.patch_vertices = *n as u32
                }
                _ => self.invalid(cmd.name.span, "NumPatchVertices takes one whole number from 1 to 32".into()),
            },
            Op::GlBegin => {
                if self.immediate.is_some() {
                    return self.invalid(cmd.name.span, "glBegin inside glBegin … glEnd".into());
                }
                let kind = cmd.word(0).map(|w| w.text.to_ascii_lowercase());
                let patches = kind.as_deref() == Some("gl_patches");
                if !patches {
                    let message = "glBegin takes gl_patches (immediate-mode patches for tessellation shaders)";
                    self.invalid(cmd.word(0).map_or(cmd.name.span, |w| w.span), message.into());
                }
                self.immediate = Some((cmd.clone(), patches.then(Vec::new)));
            }
            Op::GlVertex => {
                let Some((_, read)) = &mut self.immediate else {
                    return self.invalid(cmd.name.span, "glVertex outside glBegin … glEnd".into());
                };
                let Some(vertices) = read else { return };
                match numbers.as_slice() {
                    [x, y, z] if given == 3 => vertices.push([x.0, y.0, z.0, 1.0]),
                    [x, y, z, w] if given == 4 => vertices.push([x.0, y.0, z.0, w.0]),
                    _ => {
                        // The shape is dropped with its bad vertex, said once.
                        *read = None;
                        self.invalid(cmd.name.span, "glVertex takes three numbers (x y z) or four (x y z w)".into())
                    }
                }
            }
            _ => match self.immediate.take() {
                None => self.invalid(cmd.name.span, "glEnd without glBegin".into()),
                Some((begin, Some(vertices))) => self.patches(&begin, &vertices),
                Some((_, None)) => {}
            },
        }
    }

    /// The shape `glBegin gl_patches` … `glEnd` made of `vertices`.
    fn patches(&mut self, begin: &Command, vertices: &[[f32; 4]]) {
        let n = self.patch_vertices as usize;
        if vertices.len() < n {
            let message = format!("glBegin gl_patches … glEnd: {} vertices make no patch of {n}", vertices.len());
            return self.invalid(begin.name.span, message);
        }
        if !vertices.len().is_multiple_of(n) {
            let message = format!(
                "glBegin gl_patches: {} vertices in patches of {n} (NumPatchVertices) leave {} over, which OpenGL ignores",
                vertices.len(),
                vertices.len() % n
            );
            self.params.warn(begin.name.span, &message);
        }
        let mut mesh = shadelab_geometry::Mesh::with_capacity(vertices.len(), 0);
        mesh.tangents = None;
        for v in vertices {
            mesh.positions.push(Vec3::new(v[0], v[1], v[2]));
            mesh.normals.push(Vec3::Z);
            mesh.tex_coords.push(glam::Vec2::ZERO);
        }
        if vertices.iter().any(|v| v[3] != 1.0) {
            mesh.position_w = vertices.iter().map(|v| v[3]).collect();
        }
        mesh.patch_vertices = n as u32;
        mesh.patch_indices = (0..(vertices.len() / n * n) as u32).collect();
        self.object(begin, Arc::new(mesh));
    }

    /// Draws `mesh` as the object of shape command `cmd`, with the current
    /// matrix, colour, program and lighting.
    fn object(&mut self, cmd: &Command, mesh: Arc<shadelab_geometry::Mesh>) {
        let tessellated = self
            .current
            .and_then(|i| self.scene.programs.get(i))
            .is_some_and(|p| matches!(&p.source, ProgramSource::Glsl { tessellation: Some(_), .. }));
        if mesh.patch_vertices > 0 && !tessellated {
            // OpenGL refuses to draw GL_PATCHES without tessellation shaders.
            let message = format!(
                "{} draws patches, which only tessellation shaders draw: put TessControl and TessEvaluation \
                 lines before the Program",
                cmd.name.text
            );
            return self.invalid(cmd.name.span, message);
        }
        let texture = self.builtin_texture(cmd);
        // No program at all draws with the fixed-function program.
        let builtin = match self.current.and_then(|i| self.scene.programs.get(i)) {
            None => Some((crate::scene::Shading::FixedFunction, &[][..])),
            Some(p) => match p.source {
                ProgramSource::Builtin(b) => Some((b.shading, p.uniforms.as_slice())),
                ProgramSource::Glsl { .. } => None,
            },
        };
        let resolved = self.lighting.resolve(self.color, builtin, self.view * self.model);
        let line = self.line(cmd.span);
        self.scene.objects.push(Object {
            mesh,
            model: self.model,
            color: self.color,
            program: self.current.map(crate::scene::ProgramId),
            materials: resolved.materials,
            lights: resolved.lights,
            light_model: resolved.light_model,
            // `WireTeapot`, and glman's `WireSphere`, `WireTorus`, `WireCone`, … (aliases).
            wireframe: cmd.op == Op::WireTeapot || cmd.name.text.to_ascii_lowercase().starts_with("wire"),
            label: format!("{} (line {line})", spec_of(cmd.op).name),
            texture,
            textures: self.bindings.clone(),
            shade_flat: self.shade_flat,
            target: self.target,
        });
        if let Mode::Builtin(_, reuse) = &mut self.mode
            && *reuse == self.current
        {
            *reuse = None;
        }
    }
}
