//! The command table: every GLIB command's names, argument forms and
//! properties, which the parser checks lines against.
//!
//! One table drives parsing, error messages (the `usage` string is quoted in
//! "missing argument" errors) and the unknown-command suggestion, so a
//! command cannot be parsed one way and documented another. `docs/glib.md`
//! is the prose version of this table.

use crate::ast::Op;

/// What a positional argument must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ArgKind {
    /// A number or a slider.
    Num,
    /// A word: a name or a file name (quoted or not).
    Word,
    /// One of these words (case-insensitive).
    Choice(&'static [&'static str]),
    /// The rest of the line as text.
    Rest,
    /// Anything at all (commands that only need to be recognised).
    Raw,
}

/// One positional argument.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ArgSpec {
    /// Its name in messages and parameter names.
    pub name: &'static str,
    /// What it must be.
    pub kind: ArgKind,
}

/// What a property's value must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ValueKind {
    /// A number or slider.
    Scalar,
    /// Several numbers, one of these counts.
    Vector(&'static [usize]),
    /// A colour: 3 or 4 numbers, or 1 for a grey.
    Color,
    /// `true`/`false`/`on`/`off` or a check box.
    Bool,
    /// One of these words.
    Choice(&'static [&'static str]),
}

/// One `key value` property.
#[derive(Debug, Clone, Copy)]
pub(crate) struct KeySpec {
    /// Canonical key (lower case, no `_`).
    pub name: &'static str,
    /// Other spellings (also lower case, no `_`).
    pub aliases: &'static [&'static str],
    /// What the value must be.
    pub kind: ValueKind,
}

/// One command.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Spec {
    /// Which command.
    pub op: Op,
    /// The spelling used in documentation and messages.
    pub name: &'static str,
    /// Other spellings.
    pub aliases: &'static [&'static str],
    /// The argument forms, as quoted in messages.
    pub usage: &'static str,
    /// The positional arguments, in order.
    pub args: &'static [ArgSpec],
    /// The allowed numbers of positional arguments (empty: any up to `args.len()`).
    pub counts: &'static [usize],
    /// The properties that may follow the positional arguments.
    pub keys: &'static [KeySpec],
    /// Whether uniforms follow (`Program`).
    pub uniforms: bool,
}

impl Spec {
    /// Whether `n` positional arguments are allowed.
    pub fn allows(&self, n: usize) -> bool {
        if self.args.iter().any(|a| a.kind == ArgKind::Raw) {
            true
        } else if self.counts.is_empty() {
            n <= self.args.len()
        } else {
            self.counts.contains(&n)
        }
    }

    /// The key spec for a key as written (case, `_` and `-` ignored).
    pub fn key(&self, written: &str) -> Option<&'static KeySpec> {
        let normal = normalize_key(written);
        self.keys.iter().find(|k| k.name == normal || k.aliases.contains(&normal.as_str()))
    }
}

/// Lower case with `_` and `-` removed: `spot_Cutoff` → `spotcutoff`.
pub(crate) fn normalize_key(written: &str) -> String {
    written.chars().filter(|c| *c != '_' && *c != '-').flat_map(char::to_lowercase).collect()
}

const fn num(name: &'static str) -> ArgSpec {
    ArgSpec { name, kind: ArgKind::Num }
}

const fn word(name: &'static str) -> ArgSpec {
    ArgSpec { name, kind: ArgKind::Word }
}

const fn key(name: &'static str, aliases: &'static [&'static str], kind: ValueKind) -> KeySpec {
    KeySpec { name, aliases, kind }
}

const fn spec(op: Op, name: &'static str, usage: &'static str, args: &'static [ArgSpec]) -> Spec {
    Spec { op, name, aliases: &[], usage, args, counts: &[], keys: &[], uniforms: false }
}

const fn raw(op: Op, name: &'static str, usage: &'static str) -> Spec {
    const RAW: &[ArgSpec] = &[ArgSpec { name: "arguments", kind: ArgKind::Raw }];
    spec(op, name, usage, RAW)
}

/// The built-in programs' names, as `Builtin` takes them.
pub(crate) const SHADINGS: &[&str] =
    &["flat", "smooth", "gouraud", "phong", "anisotropic", "spot", "spotads", "exact", "fixedfunction", "fixed"];

const LIGHT_KEYS: &[KeySpec] = &[
    key("position", &[], ValueKind::Vector(&[3, 4])),
    key("ambient", &[], ValueKind::Color),
    key("diffuse", &[], ValueKind::Color),
    key("specular", &[], ValueKind::Color),
    key("spotdirection", &["direction"], ValueKind::Vector(&[3])),
    key("spotexponent", &["exponent"], ValueKind::Scalar),
    key("spotcutoff", &["cutoff"], ValueKind::Scalar),
    key("spotwidth", &["width", "fuzzy", "edge"], ValueKind::Scalar),
    key("constant", &["constantattenuation"], ValueKind::Scalar),
    key("linear", &["linearattenuation"], ValueKind::Scalar),
    key("quadratic", &["quadraticattenuation"], ValueKind::Scalar),
    key("attenuation", &[], ValueKind::Vector(&[3])),
    key("space", &[], ValueKind::Choice(&["world", "eye"])),
    key("enabled", &["enable"], ValueKind::Bool),
];

const MATERIAL_KEYS: &[KeySpec] = &[
    key("emission", &["emissive"], ValueKind::Color),
    key("ambient", &[], ValueKind::Color),
    key("diffuse", &[], ValueKind::Color),
    key("ambientdiffuse", &["ambientanddiffuse"], ValueKind::Color),
    key("specular", &[], ValueKind::Color),
    key("shininess", &["shine"], ValueKind::Scalar),
];

const LIGHT_MODEL_KEYS: &[KeySpec] = &[
    key("ambient", &[], ValueKind::Color),
    key("localviewer", &["local"], ValueKind::Bool),
    key("twosided", &["twoside"], ValueKind::Bool),
    key("separatespecular", &["separatespecularcolor"], ValueKind::Bool),
];

const BUILTIN_KEYS: &[KeySpec] = &[
    key("specular", &[], ValueKind::Choice(&["reflection", "halfangle", "anisotropic"])),
    key("brush", &[], ValueKind::Choice(&["tangent", "bitangent"])),
    key("ambient", &[], ValueKind::Choice(&["opengl", "book"])),
];

const HAIR_KEYS: &[KeySpec] = &[
    key("width", &[], ValueKind::Scalar),
    key("segments", &[], ValueKind::Scalar),
    key("capangle", &["cap"], ValueKind::Scalar),
    key("radius", &[], ValueKind::Scalar),
];

const QUAD: &[ArgSpec] = &[num("offset"), num("size"), num("nx"), num("ny")];
const RGBA: &[ArgSpec] = &[num("r"), num("g"), num("b"), num("a")];
const FILE: &[ArgSpec] = &[word("file")];

/// Every command. Order only matters for documentation.
pub(crate) const COMMANDS: &[Spec] = &[
    Spec { counts: &[0, 2], ..spec(Op::WindowSize, "WindowSize", "WindowSize wx wy", &[num("wx"), num("wy")]) },
    Spec {
        aliases: &["Persp"],
        counts: &[0, 1, 3],
        ..spec(Op::Perspective, "Perspective", "Perspective [fovy [near far]]", &[num("fovy"), num("near"), num("far")])
    },
    Spec {
        counts: &[0, 4, 6],
        ..spec(
            Op::Ortho,
            "Ortho",
            "Ortho [xl xr yb yt [near far]]",
            &[num("xl"), num("xr"), num("yb"), num("yt"), num("near"), num("far")],
        )
    },
    Spec {
        counts: &[9],
        ..spec(
            Op::LookAt,
            "LookAt",
            "LookAt ex ey ez  cx cy cz  ux uy uz",
            &[num("ex"), num("ey"), num("ez"), num("cx"), num("cy"), num("cz"), num("ux"), num("uy"), num("uz")],
        )
    },
    Spec { counts: &[3, 4], ..spec(Op::Background, "Background", "Background r g b [a]", RGBA) },
    Spec { aliases: &["Colour"], counts: &[3, 4], ..spec(Op::Color, "Color", "Color r g b [a]", RGBA) },
    Spec { counts: &[3], ..spec(Op::Translate, "Translate", "Translate tx ty tz", &[num("tx"), num("ty"), num("tz")]) },
    Spec {
        counts: &[4],
        ..spec(Op::Rotate, "Rotate", "Rotate angle ax ay az", &[num("angle"), num("ax"), num("ay"), num("az")])
    },
    Spec {
        counts: &[1, 3],
        ..spec(Op::Scale, "Scale", "Scale s  or  Scale sx sy sz", &[num("sx"), num("sy"), num("sz")])
    },
    Spec { aliases: &["TransformBegin"], ..spec(Op::PushMatrix, "PushMatrix", "PushMatrix", &[]) },
    Spec { aliases: &["TransformEnd"], ..spec(Op::PopMatrix, "PopMatrix", "PopMatrix", &[]) },
    Spec { counts: &[1], ..spec(Op::Vertex, "Vertex", "Vertex file[.vert]", FILE) },
    Spec { counts: &[1], ..spec(Op::Fragment, "Fragment", "Fragment file[.frag]", FILE) },
    Spec { counts: &[1], ..spec(Op::Geometry, "Geometry", "Geometry file[.geom]", FILE) },
    Spec { counts: &[1], ..spec(Op::TessControl, "TessControl", "TessControl file[.tcs]", FILE) },
    Spec { counts: &[1], ..spec(Op::TessEvaluation, "TessEvaluation", "TessEvaluation file[.tes]", FILE) },
    Spec {
        counts: &[1],
        uniforms: true,
        ..spec(Op::Program, "Program", "Program Name [uName value ...]", &[word("a program name")])
    },
    Spec {
        counts: &[1],
        keys: BUILTIN_KEYS,
        ..spec(
            Op::Builtin,
            "Builtin",
            "Builtin flat|smooth|phong|anisotropic|spot|spotads|exact|fixedfunction [specular reflection|halfangle|anisotropic] [brush tangent|bitangent] [ambient opengl|book]",
            &[ArgSpec { name: "a shading name", kind: ArgKind::Choice(SHADINGS) }],
        )
    },
    Spec {
        keys: &[key("bottom", &[], ValueKind::Bool)],
        ..spec(Op::Teapot, "Teapot", "Teapot [granularity] [bottom true|false]", &[num("granularity")])
    },
    Spec {
        keys: &[key("bottom", &[], ValueKind::Bool)],
        ..spec(Op::WireTeapot, "WireTeapot", "WireTeapot [granularity] [bottom true|false]", &[num("granularity")])
    },
    Spec {
        aliases: &["WireSphere"],
        counts: &[0, 1, 3],
        keys: &[key("tangent", &[], ValueKind::Choice(&["around", "poles"]))],
        ..spec(
            Op::Sphere,
            "Sphere",
            "Sphere [radius [slices stacks]] [tangent around|poles]",
            &[num("radius"), num("slices"), num("stacks")],
        )
    },
    Spec {
        aliases: &["WireTorus"],
        counts: &[0, 2, 4],
        ..spec(
            Op::Torus,
            "Torus",
            "Torus [rmajor rminor [slices rings]]",
            &[num("rmajor"), num("rminor"), num("slices"), num("rings")],
        )
    },
    Spec {
        aliases: &["Box", "WireBox", "WireCube"],
        counts: &[0, 1, 3],
        ..spec(Op::Cube, "Cube", "Cube [size]  or  Cube sx sy sz", &[num("sx"), num("sy"), num("sz")])
    },
    Spec {
        aliases: &["WireCylinder"],
        counts: &[0, 2, 3],
        ..spec(
            Op::Cylinder,
            "Cylinder",
            "Cylinder [radius length [slices]]",
            &[num("radius"), num("length"), num("slices")],
        )
    },
    Spec {
        aliases: &["WireCone"],
        counts: &[0, 2, 3],
        ..spec(Op::Cone, "Cone", "Cone [radius height [slices]]", &[num("radius"), num("height"), num("slices")])
    },
    Spec {
        ..spec(
            Op::DiskXY,
            "DiskXY",
            "DiskXY [radius [slices]]  or  DiskXY z radius slices [rings]",
            &[num("z"), num("radius"), num("slices"), num("rings")],
        )
    },
    Spec { counts: &[0, 1], ..spec(Op::QuadBox, "QuadBox", "QuadBox [n]", &[num("n")]) },
    Spec { counts: &[0, 1], ..spec(Op::Xarrow, "Xarrow", "Xarrow [n]", &[num("n")]) },
    Spec {
        counts: &[0, 3],
        ..spec(Op::PointCloud, "PointCloud", "PointCloud [nx ny nz]", &[num("nx"), num("ny"), num("nz")])
    },
    Spec { ..spec(Op::QuadXY, "QuadXY", "QuadXY [z [size [nx [ny]]]]", QUAD) },
    Spec { ..spec(Op::QuadXZ, "QuadXZ", "QuadXZ [y [size [nx [ny]]]]", QUAD) },
    Spec { ..spec(Op::QuadYZ, "QuadYZ", "QuadYZ [x [size [nx [ny]]]]", QUAD) },
    Spec {
        counts: &[1],
        keys: &[key("crease", &["creaseangle"], ValueKind::Scalar)],
        ..spec(Op::Obj, "Obj", "Obj file.obj [crease degrees]", FILE)
    },
    Spec { counts: &[1], ..spec(Op::ObjAdj, "ObjAdj", "ObjAdj file.obj", FILE) },
    Spec { counts: &[1], ..spec(Op::ObjPatch, "ObjPatch", "ObjPatch file.obj", FILE) },
    Spec { counts: &[1], ..spec(Op::Shp, "Shp", "Shp file.shp", FILE) },
    Spec {
        keys: HAIR_KEYS,
        ..spec(
            Op::Hair,
            "Hair",
            "Hair [count [length [curl [seed]]]] [width w] [segments n] [capangle degrees] [radius r]",
            &[num("count"), num("length"), num("curl"), num("seed")],
        )
    },
    raw(Op::Triangles, "Triangles", "Triangles [x y z] ..."),
    raw(Op::LinesAdjacency, "LinesAdjacency", "LinesAdjacency [x y z] ..."),
    raw(Op::GlBegin, "glBegin", "glBegin type"),
    raw(Op::GlVertex, "glVertex", "glVertex x y z"),
    raw(Op::GlEnd, "glEnd", "glEnd"),
    raw(Op::NumPatchVertices, "NumPatchVertices", "NumPatchVertices n"),
    Spec { counts: &[1], ..spec(Op::LineWidth, "LineWidth", "LineWidth w", &[num("w")]) },
    raw(Op::Texture1D, "Texture1D", "Texture1D unit file"),
    raw(Op::Texture2D, "Texture2D", "Texture2D unit file  or  Texture2D unit w h"),
    raw(Op::Texture3D, "Texture3D", "Texture3D unit file"),
    raw(Op::CubeMap, "CubeMap", "CubeMap unit +x -x +y -y +z -z"),
    raw(Op::RenderToTexture, "RenderToTexture", "RenderToTexture [unit]"),
    raw(Op::Clear, "Clear", "Clear"),
    Spec { counts: &[1], ..spec(Op::Noise2D, "Noise2D", "Noise2D n", &[num("n")]) },
    Spec { counts: &[1], ..spec(Op::Noise3D, "Noise3D", "Noise3D n", &[num("n")]) },
    Spec { counts: &[1], ..spec(Op::Timer, "Timer", "Timer seconds", &[num("seconds")]) },
    spec(Op::Verbose, "Verbose", "Verbose", &[]),
    spec(Op::MessageBox, "MessageBox", "MessageBox text", &[ArgSpec { name: "text", kind: ArgKind::Rest }]),
    spec(Op::Gstap, "Gstap", "Gstap", &[]),
    Spec { counts: &[1], ..spec(Op::PointSize, "PointSize", "PointSize s", &[num("s")]) },
    Spec { counts: &[1], ..spec(Op::PointSizeMode, "PointSizeMode", "PointSizeMode n", &[num("n")]) },
    spec(Op::Clamp, "Clamp", "Clamp", &[]),
    Spec { aliases: &["Smooth"], ..spec(Op::ShadeModel, "Flat", "Flat  or  Smooth", &[]) },
    Spec {
        aliases: &["GeometryOutput"],
        counts: &[1],
        ..spec(Op::GeometryPrimitive, "GeometryInput", "GeometryInput type  or  GeometryOutput type", &[word("type")])
    },
    Spec {
        counts: &[1],
        keys: LIGHT_KEYS,
        ..spec(Op::Light, "Light", "Light i [position [x y z w]] [ambient {r g b}] [diffuse ...] ...", &[num("i")])
    },
    Spec {
        counts: &[0, 1],
        keys: MATERIAL_KEYS,
        ..spec(
            Op::Material,
            "Material",
            "Material [front|back|both] [emission {r g b}] [ambient ...] [diffuse ...] [specular ...] [shininess s]",
            &[ArgSpec { name: "face", kind: ArgKind::Choice(&["front", "back", "both"]) }],
        )
    },
    Spec {
        keys: LIGHT_MODEL_KEYS,
        ..spec(
            Op::LightModel,
            "LightModel",
            "LightModel [ambient {r g b}] [localviewer true|false] [twosided true|false] [separatespecular true|false]",
            &[],
        )
    },
    Spec {
        counts: &[1],
        ..spec(
            Op::ProvokingVertex,
            "ProvokingVertex",
            "ProvokingVertex last|first",
            &[ArgSpec { name: "a provoking vertex", kind: ArgKind::Choice(&["last", "first"]) }],
        )
    },
];

/// The command named `written` (case-insensitive, aliases included).
pub(crate) fn lookup(written: &str) -> Option<&'static Spec> {
    COMMANDS
        .iter()
        .find(|s| s.name.eq_ignore_ascii_case(written) || s.aliases.iter().any(|a| a.eq_ignore_ascii_case(written)))
}

/// The table entry of `op`.
pub(crate) fn spec_of(op: Op) -> &'static Spec {
    COMMANDS.iter().find(|s| s.op == op).unwrap_or(&COMMANDS[0])
}

/// Every spelling of every command, for suggestions.
pub(crate) fn all_names() -> impl Iterator<Item = &'static str> {
    COMMANDS.iter().flat_map(|s| std::iter::once(s.name).chain(s.aliases.iter().copied()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_op_has_one_entry_and_names_are_unique() {
        let mut names: Vec<String> = all_names().map(|n| n.to_ascii_lowercase()).collect();
        let count = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), count);
        for s in COMMANDS {
            assert_eq!(spec_of(s.op).name, s.name);
            assert!(s.counts.iter().all(|&c| c <= s.args.len()), "{}", s.name);
        }
    }
}
