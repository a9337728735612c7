//! The GLIB syntax tree: commands with their arguments, every value with its
//! span.
//!
//! The tree is uniform rather than one type per command: a [`Command`] is an
//! [`Op`] (which command), its positional arguments, its `key value`
//! properties (shadelab's lighting commands and shape options) and, for
//! `Program`, its uniforms. The parser has already checked each command's
//! argument forms against its table entry (see `commands.rs`), so lowering
//! reads arguments by position without re-checking their kinds.
//!
//! Spans are kept for every number, and for a slider for each of its three
//! numbers, so a viewer that moves a slider can rewrite exactly the bytes of
//! its current value and nothing else.

use crate::lex::Delim;
use crate::source::Span;

/// A parsed GLIB file.
#[derive(Debug, Clone, PartialEq)]
pub struct Glib {
    /// The `##OpenGL GLIB` line.
    pub header: Span,
    /// The commands in file order.
    pub commands: Vec<Command>,
    /// What was read leniently, as glman reads it, and where.
    pub warnings: Vec<(Span, String)>,
}

/// One command (one logical line).
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    /// Which command.
    pub op: Op,
    /// The command name as written (e.g. `persp` for [`Op::Perspective`]).
    pub name: Word,
    /// Positional arguments, in order, as the command's table entry allows.
    pub args: Vec<Value>,
    /// `key value` properties, in order (keys canonical, lower case).
    pub props: Vec<Prop>,
    /// `Program` only: its uniforms.
    pub uniforms: Vec<UniformDecl>,
    /// The whole logical line.
    pub span: Span,
}

impl Command {
    /// Positional argument `i`, if given.
    pub fn arg(&self, i: usize) -> Option<&Value> {
        self.args.get(i)
    }

    /// Positional argument `i` if it is a number or a slider.
    pub fn scalar(&self, i: usize) -> Option<&Scalar> {
        match self.args.get(i) {
            Some(Value::Scalar(s)) => Some(s),
            _ => None,
        }
    }

    /// The positional arguments that are words (all of a raw command's).
    pub fn word_args(&self) -> impl Iterator<Item = &Word> {
        self.args.iter().filter_map(|a| match a {
            Value::Word(w) => Some(w),
            _ => None,
        })
    }

    /// Positional argument `i` if it is a word (a name, a file, a choice).
    pub fn word(&self, i: usize) -> Option<&Word> {
        match self.args.get(i) {
            Some(Value::Word(w)) => Some(w),
            _ => None,
        }
    }

    /// The first property with the canonical key `key`.
    pub fn prop(&self, key: &str) -> Option<&Prop> {
        self.props.iter().find(|p| p.key.text == key)
    }
}

/// Every command GLIB knows: glman's and shadelab's additions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Op {
    /// `WindowSize wx wy`.
    WindowSize,
    /// `Perspective [fovy [near far]]` (also `Persp`).
    Perspective,
    /// `Ortho [xl xr yb yt [near far]]`.
    Ortho,
    /// `LookAt ex ey ez  cx cy cz  ux uy uz`.
    LookAt,
    /// `Background r g b [a]`.
    Background,
    /// `Color r g b [a]` (also `Colour`).
    Color,
    /// `Translate tx ty tz`.
    Translate,
    /// `Rotate angle ax ay az`.
    Rotate,
    /// `Scale s  or  Scale sx sy sz`.
    Scale,
    /// `PushMatrix` (also `TransformBegin`): saves the model matrix.
    PushMatrix,
    /// `PopMatrix` (also `TransformEnd`): restores the saved model matrix.
    PopMatrix,
    /// `Vertex file[.vert]`.
    Vertex,
    /// `Fragment file[.frag]`.
    Fragment,
    /// `Geometry file[.geom]`.
    Geometry,
    /// `TessControl file[.tcs]`.
    TessControl,
    /// `TessEvaluation file[.tes]`.
    TessEvaluation,
    /// `Program Name [uName value ...]`.
    Program,
    /// `Builtin flat|smooth|phong|anisotropic|spot|spotads|exact|fixedfunction [specular reflection|halfangle|anisotropic] [brush tangent|bitangent] [ambient opengl|book]`.
    Builtin,
    /// `Teapot [granularity] [bottom true|false]`.
    Teapot,
    /// `WireTeapot [granularity] [bottom true|false]`.
    WireTeapot,
    /// `Sphere [radius [slices stacks]] [tangent around|poles]`.
    Sphere,
    /// `Torus [rmajor rminor [slices rings]]`.
    Torus,
    /// `Cube [size]  or  Cube sx sy sz` (also `Box`).
    Cube,
    /// `Cylinder radius length [slices]`.
    Cylinder,
    /// `Cone radius height [slices]`.
    Cone,
    /// `DiskXY [radius [slices]]`.
    DiskXY,
    /// `QuadXY z size [nx ny]`.
    QuadXY,
    /// `QuadXZ y size [nx ny]`.
    QuadXZ,
    /// `QuadYZ x size [nx ny]`.
    QuadYZ,
    /// `Obj file.obj [crease degrees]`.
    Obj,
    /// `ObjAdj file.obj`.
    ObjAdj,
    /// `Hair [count [length [curl [seed]]]] [width w] [segments n] [capangle degrees] [radius r]`.
    Hair,
    /// `Triangles [x y z] ...`.
    Triangles,
    /// `QuadBox [n]`: glman's stack of slices for volume rendering.
    QuadBox,
    /// `PointCloud [nx ny nz]`: glman's lattice of points.
    PointCloud,
    /// `Xarrow [n]`: glman's arrow along X.
    Xarrow,
    /// `Shp file.shp`: an ESRI shapefile's outlines as lines.
    Shp,
    /// `ObjPatch file.obj`: an OBJ's triangles as tessellation patches (refused).
    ObjPatch,
    /// `LinesAdjacency [x y z] ...`.
    LinesAdjacency,
    /// `glBegin type`.
    GlBegin,
    /// `glVertex x y z`.
    GlVertex,
    /// `glEnd`.
    GlEnd,
    /// `NumPatchVertices n`.
    NumPatchVertices,
    /// `LineWidth w`.
    LineWidth,
    /// `Texture1D unit file`.
    Texture1D,
    /// `Texture2D unit file  or  Texture2D unit w h`.
    Texture2D,
    /// `Texture3D unit file`.
    Texture3D,
    /// `CubeMap unit +x -x +y -y +z -z`.
    CubeMap,
    /// `RenderToTexture [unit]`.
    RenderToTexture,
    /// `Clear`.
    Clear,
    /// `Noise2D n`.
    Noise2D,
    /// `Noise3D n`.
    Noise3D,
    /// `Timer seconds`.
    Timer,
    /// `Verbose`.
    Verbose,
    /// `MessageBox text`.
    MessageBox,
    /// `Gstap`.
    Gstap,
    /// `PointSize s` (also `Pointsize`): `glPointSize`.
    PointSize,
    /// `PointSizeMode n`: whether a vertex shader's `gl_PointSize` sizes points.
    PointSizeMode,
    /// `Clamp`: texture wrapping for the textures after it (inferred).
    Clamp,
    /// `Flat`, `Smooth`: `glShadeModel`.
    ShadeModel,
    /// `GeometryInput type`, `GeometryOutput type`: an old-style geometry
    /// shader's primitive types.
    GeometryPrimitive,
    /// `Light i [position [x y z w]] [ambient {r g b}] [diffuse ...] ...`.
    Light,
    /// `Material [front|back|both] [emission {r g b}] [ambient ...] [diffuse ...] [specular ...] [shininess s]`.
    Material,
    /// `LightModel [ambient {r g b}] [localviewer true|false] [twosided true|false] [separatespecular true|false]`.
    LightModel,
    /// `ProvokingVertex last|first`.
    ProvokingVertex,
}

/// A word as written: a name, a file name (quotes removed), a keyword.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Word {
    /// The text (for choices and keys: canonical lower case).
    pub text: String,
    /// Where it is.
    pub span: Span,
}

/// A number as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num {
    /// Its value.
    pub value: f32,
    /// Whether it was written without `.` or exponent (`5`, not `5.`).
    pub integer: bool,
    /// Where it is.
    pub span: Span,
}

/// glman's slider `<min current max>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slider {
    /// Lower end.
    pub min: Num,
    /// Current (initial) value.
    pub current: Num,
    /// Upper end.
    pub max: Num,
    /// From `<` to `>`.
    pub span: Span,
}

/// A number or a slider: anywhere GLIB takes a number, shadelab takes either.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    /// A plain number.
    Num(Num),
    /// A slider; its value is the current value.
    Slider(Slider),
}

impl Scalar {
    /// The value (a slider's current value).
    pub fn value(&self) -> f32 {
        match self {
            Scalar::Num(n) => n.value,
            Scalar::Slider(s) => s.current.value,
        }
    }

    /// Whether it was written as an integer (all three numbers of a slider).
    pub fn integer(&self) -> bool {
        match self {
            Scalar::Num(n) => n.integer,
            Scalar::Slider(s) => s.min.integer && s.current.integer && s.max.integer,
        }
    }

    /// The whole thing as written.
    pub fn span(&self) -> Span {
        match self {
            Scalar::Num(n) => n.span,
            Scalar::Slider(s) => s.span,
        }
    }

    /// The bytes of the value itself (a slider's current value).
    pub fn value_span(&self) -> Span {
        match self {
            Scalar::Num(n) => n.span,
            Scalar::Slider(s) => s.current.span,
        }
    }
}

/// glman's check box `<true>` / `<false>`, or a plain `true`/`false`/`on`/`off`
/// word where shadelab's properties take a truth value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Check {
    /// The value.
    pub value: bool,
    /// Whether it was written as a check box `<…>`.
    pub boxed: bool,
    /// The word `true` / `false` itself.
    pub word: Span,
    /// The whole thing as written.
    pub span: Span,
}

/// Several numbers: `[a b c]` (array, vector), `{r g b [a]}` (colour), or, in
/// properties, a bare run `a b c`.
#[derive(Debug, Clone, PartialEq)]
pub struct Vector {
    /// `[`, `{`, or `None` for a bare run.
    pub delim: Option<Delim>,
    /// The numbers (each may be a slider).
    pub items: Vec<Scalar>,
    /// The whole thing as written.
    pub span: Span,
}

/// Any argument or property value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number or slider.
    Scalar(Scalar),
    /// A check box or truth word.
    Check(Check),
    /// Several numbers.
    Vector(Vector),
    /// A word.
    Word(Word),
}

impl Value {
    /// The whole value as written.
    pub fn span(&self) -> Span {
        match self {
            Value::Scalar(s) => s.span(),
            Value::Check(c) => c.span,
            Value::Vector(v) => v.span,
            Value::Word(w) => w.span,
        }
    }
}

/// One `key value` property of a command.
#[derive(Debug, Clone, PartialEq)]
pub struct Prop {
    /// The key, canonical lower case (the span is the key as written).
    pub key: Word,
    /// The value.
    pub value: Value,
}

/// One uniform on a `Program` line: `uName value`.
#[derive(Debug, Clone, PartialEq)]
pub struct UniformDecl {
    /// The uniform's name, as written (GLSL names are case-sensitive).
    pub name: Word,
    /// Its value: a number, a slider, a check box, an array or a colour.
    pub value: Value,
}
