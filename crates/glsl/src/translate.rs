//! The translator: glman-style GLSL in, Vulkan-style GLSL 450 out, compiled
//! and validated by naga, with the reflection read back from naga's modules.
//!
//! # Design
//!
//! naga's GLSL front end accepts only Vulkan GLSL 440–460: every uniform in a
//! block with a binding, every stage input and output with a location, no
//! compatibility built-ins, no `attribute`/`varying`, no `texture2D()` call.
//! glman users write desktop GLSL of every version from 110 to 460. The gap
//! is closed by a *token pass*, not by a GLSL parser of our own:
//!
//! 1. [`crate::lex`] splits each file into tokens that cover every byte.
//! 2. [`scan`] walks the top level (brace depth 0) and classifies each
//!    statement: loose `uniform`s (gathered into one std140 block,
//!    `ShadelabUniforms`, binding 1, in declaration order, vertex stage
//!    first), stage inputs and outputs (`in`/`out`/`attribute`/`varying`,
//!    re-declared with locations), global variables with initializers (the
//!    initialization is moved into `main`, as an OpenGL driver runs it before
//!    `main`), function definitions (the user's `main` is renamed so that a
//!    generated `main` can run the initializers before it and the depth
//!    remap after it, whatever `return`s it has).
//! 3. Everywhere else, names are rewritten token by token: the compatibility
//!    names and the book's names of the state (`gl_ModelViewMatrix`,
//!    `uLightSource`, …) become members of the state block instance
//!    `shadelab_state` ([`crate::state::GLSL`]); `gl_Vertex` becomes the
//!    located input `aVertex`; `gl_FragColor` and `gl_FragData[0]` the
//!    located output; `texture2D(` becomes `texture(`; a `sampler2D` uniform
//!    becomes `sampler2D(texture, sampler)`; `ftransform()` becomes
//!    `uModelViewProjectionMatrix * aVertex`.
//! 4. Vertex outputs and fragment inputs are linked by name, as OpenGL links
//!    them, and get the same locations.
//!
//! # Desktop GLSL handled as an OpenGL driver handles it
//!
//! - `#version` 100–460 with any profile (`core`, `compatibility`, `es`)
//!   becomes `#version 450`; `#extension` lines are dropped.
//! - `attribute` and `varying` are `in`/`out` by stage; un-located stage
//!   inputs and outputs get locations (attributes fixed, varyings linked by
//!   name, fragment outputs in order unless the user gave one).
//! - Global variables initialized from uniforms (and `const` ones that are
//!   not constant, which NVIDIA's driver accepts) are initialized at the start
//!   of `main`; a uniform's initializer of numbers is reflected as its
//!   default (the value until the GLIB `Program` line gives one).
//! - `gl_FragColor` / `gl_FragData[0]`, `gl_FrontColor` → `gl_Color` and
//!   `gl_TexCoord[0]` (as generated varyings), `gl_VertexID`/`gl_InstanceID`
//!   (as ints), `ftransform()`, `gl_MaxLights`, the `…Inverse`/`…Transpose`
//!   matrices, `texture2D`/`texture3D`/`textureCube`(`Proj`/`Lod`), `sampler2D`,
//!   `sampler3D` and `samplerCube` uniforms, `bool` uniforms (an int in the
//!   block), precision statements and qualifiers, `gl_PointSize` (ignored, as
//!   OpenGL ignores it for triangles); `gl_FragCoord` in OpenGL's window
//!   coordinates (origin at the bottom-left, y up, where wgpu's run down
//!   from the top-left) and `dFdy` with OpenGL's sign.
//! - Uniform arrays (`uniform float uW[5];`, any loose type but `bool`) are
//!   members of the user block at std140's stride.
//! - Refused with a message naming the construct: interface blocks, `bool`
//!   uniform arrays, struct-typed uniforms, other samplers, and the compatibility
//!   state shadelab has no data for (`gl_Fog`, clip planes, …; see
//!   `GL_UNSUPPORTED`). `gl_TextureMatrix[i]` is the identity, as GLIB never
//!   sets a texture matrix.
//!
//! Names a shader declares itself (globals, functions, structs, and locals or
//! parameters declared with a built-in or struct type) are never renamed:
//! a user's `uniform vec4 uColor;` or local `vec2 uViewport` wins over
//! shadelab's state member of the same name.
//!
//! Renaming tokens ourselves rather than by `#define`s in a prelude keeps
//! naga's error spans on the user's own tokens. Every output byte remembers
//! the user byte it came from ([`Out`]), so a naga error at any output offset
//! maps back to the user's file, line and column.
//!
//! Rejected: writing our own GLSL parser (a large grammar to get right, when
//! naga's parser already reports errors well once the input is Vulkan GLSL);
//! a prelude of `#define gl_ModelViewMatrix …` macros alone (naga's
//! preprocessor expands them, but errors then point into the prelude, and
//! `attribute`, `gl_FragData[0]` or global initializers cannot be macros).

use std::collections::{HashMap, HashSet};

use naga::ShaderStage;

use crate::lex::{self, Kind, Token};
use crate::{
    Attribute, AttributeKind, Error, Program, Reflection, Sampler, SamplerKind, Source, Stage, UniformField,
    UniformType, Varying,
};

/// The state block's instance name in generated code.
const STATE: &str = "shadelab_state";
/// The user's `main`, renamed.
const USER_MAIN: &str = "shadelab_user_main";
/// The fragment colour output that `gl_FragColor` / `gl_FragData[0]` become.
const FRAG_COLOR: &str = "shadelab_FragColor";
/// First binding of texture/sampler pairs.
const FIRST_TEXTURE_BINDING: u32 = 8;

/// The state block's members (the book's names), all reachable as
/// `shadelab_state.NAME`.
const STATE_MEMBERS: [&str; 21] = [
    "uModelViewMatrix",
    "uProjectionMatrix",
    "uModelViewProjectionMatrix",
    "uModelMatrix",
    "uNormalMatrix",
    "uLightModelAmbient",
    "uColor",
    "uLightCount",
    "uLocalViewer",
    "uTwoSided",
    "uSpecularRule",
    "uAmbientRule",
    "uSupersample",
    "uViewport",
    "uFrontMaterial",
    "uBackMaterial",
    "uLightSource",
    "uFrontLightModelProduct",
    "uBackLightModelProduct",
    "uFrontLightProduct",
    "uBackLightProduct",
];

/// The surface block's members, reachable as `shadelab_surface.NAME`.
const SURFACE_MEMBERS: [&str; 3] = ["uSurfaceKind", "uSurfaceParams", "uPatchPoints"];
/// The surface block's instance name.
const SURFACE: &str = "shadelab_surface";

/// The glman built-ins among them: a user's `uniform mat4 uModelViewMatrix;`
/// declares the built-in (glman supplies it), so the declaration is dropped.
/// The others (`uColor`, `uLightCount`, …) are shadelab's and yield to a
/// user uniform of the same name.
const GLMAN_BUILTINS: [(&str, &str); 8] = [
    ("uModelViewMatrix", "mat4"),
    ("uProjectionMatrix", "mat4"),
    ("uModelViewProjectionMatrix", "mat4"),
    ("uModelMatrix", "mat4"),
    ("uNormalMatrix", "mat3"),
    ("uFrontMaterial", ""),
    ("uBackMaterial", ""),
    ("uLightSource", ""),
];

/// OpenGL's compatibility names of the state, and the member each denotes.
const GL_STATE: [(&str, &str); 11] = [
    ("gl_ModelViewMatrix", "uModelViewMatrix"),
    ("gl_ProjectionMatrix", "uProjectionMatrix"),
    ("gl_ModelViewProjectionMatrix", "uModelViewProjectionMatrix"),
    ("gl_NormalMatrix", "uNormalMatrix"),
    ("gl_LightSource", "uLightSource"),
    ("gl_FrontMaterial", "uFrontMaterial"),
    ("gl_BackMaterial", "uBackMaterial"),
    ("gl_FrontLightModelProduct", "uFrontLightModelProduct"),
    ("gl_BackLightModelProduct", "uBackLightModelProduct"),
    ("gl_FrontLightProduct", "uFrontLightProduct"),
    ("gl_BackLightProduct", "uBackLightProduct"),
];

/// Derived compatibility matrices (OpenGL 2.1 §2.11.2 / GLSL 1.20 §7.5),
/// computed from the stored ones.
const GL_DERIVED: [(&str, &str, &str); 9] = [
    ("gl_ModelViewMatrixInverse", "inverse", "uModelViewMatrix"),
    ("gl_ModelViewMatrixTranspose", "transpose", "uModelViewMatrix"),
    ("gl_ModelViewMatrixInverseTranspose", "transpose(inverse", "uModelViewMatrix"),
    ("gl_ProjectionMatrixInverse", "inverse", "uProjectionMatrix"),
    ("gl_ProjectionMatrixTranspose", "transpose", "uProjectionMatrix"),
    ("gl_ProjectionMatrixInverseTranspose", "transpose(inverse", "uProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixInverse", "inverse", "uModelViewProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixTranspose", "transpose", "uModelViewProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixInverseTranspose", "transpose(inverse", "uModelViewProjectionMatrix"),
];

/// Compatibility built-ins the translator does not provide, with what to do
/// instead: (name, whether it names a family by prefix, hint).
const GL_UNSUPPORTED: [(&str, bool, &str); 15] = [
    ("gl_SecondaryColor", false, "pass a varying"),
    ("gl_FrontSecondaryColor", false, "pass a varying"),
    ("gl_BackSecondaryColor", false, "pass a varying"),
    ("gl_BackColor", false, "compute both colours and pick by gl_FrontFacing in the fragment shader"),
    ("gl_FogCoord", false, "compute fog from the eye-space position"),
    ("gl_FogFragCoord", false, "compute fog from the eye-space position"),
    ("gl_Fog", false, "use uniforms for fog parameters"),
    ("gl_MultiTexCoord", true, "only aTexCoord0 / gl_MultiTexCoord0 is fed"),
    ("gl_ClipVertex", false, "clip planes are not supported"),
    ("gl_ClipPlane", true, "clip planes are not supported"),
    ("gl_EyePlane", true, "texture-coordinate generation is not supported"),
    ("gl_ObjectPlane", true, "texture-coordinate generation is not supported"),
    ("gl_NormalScale", false, "normalize the transformed normal"),
    ("gl_DepthRange", false, "depth range is fixed"),
    ("gl_Point", false, "point parameters are not supported"),
];

/// Texture lookup functions of GLSL ≤ 1.20 and their GLSL 1.30+ names.
const TEXTURE_FUNCTIONS: [(&str, &str); 9] = [
    ("texture1D", "texture"),
    ("texture2D", "texture"),
    ("texture3D", "texture"),
    ("textureCube", "texture"),
    ("texture2DProj", "textureProj"),
    ("texture3DProj", "textureProj"),
    ("texture2DLod", "textureLod"),
    ("texture3DLod", "textureLod"),
    ("textureCubeLod", "textureLod"),
];

/// `#version` numbers of desktop GLSL (and ES 100/300) that are accepted.
const VERSIONS: [u32; 17] = [100, 110, 120, 130, 140, 150, 300, 310, 320, 330, 400, 410, 420, 430, 440, 450, 460];

/// Synthetic varyings for OpenGL's built-in ones: (vertex name, fragment
/// name, generated name), all vec4. `gl_TexCoord[0]` is matched as four tokens.
const GL_VARYINGS: [(&str, &str, &str); 2] =
    [("gl_FrontColor", "gl_Color", "shadelab_FrontColor"), ("gl_TexCoord[0]", "gl_TexCoord[0]", "shadelab_TexCoord0")];

// ---------------------------------------------------------------------------
// Scanning: what each stage declares and uses.

/// Interpolation qualifier of a varying.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Interp {
    Default,
    Smooth,
    Flat,
    NoPerspective,
}

/// A stage input or output the user declared (or a built-in varying used).
#[derive(Debug, Clone)]
struct InOut {
    name: String,
    /// Type text, with an array suffix if any.
    ty: String,
    interp: Interp,
    /// Byte offset of the name in the user's file.
    at: usize,
    /// `layout(location = N)` the user wrote, if any.
    location: Option<u32>,
}

/// A loose uniform.
#[derive(Debug, Clone)]
struct Loose {
    name: String,
    ty: UniformType,
    /// The length of an array uniform (`uniform float uW[5];`).
    count: Option<u32>,
    at: usize,
    /// The numbers of its initializer (`uniform float uKa = 0.5;`).
    default: Option<Vec<f32>>,
}

impl Loose {
    /// Its type as declared: `float`, `vec3[4]`.
    fn declared(&self) -> String {
        match self.count {
            Some(n) => format!("{}[{n}]", self.ty),
            None => self.ty.to_string(),
        }
    }
}

/// The longest uniform array (std140 pads each element to 16 bytes, and a
/// uniform block holds at least 16 KiB).
const MAX_UNIFORM_ARRAY: u32 = 256;

/// A texture uniform.
#[derive(Debug, Clone)]
struct Tex {
    name: String,
    kind: SamplerKind,
    at: usize,
}

/// A global initializer moved into `main`: the variable's name and the
/// token range of the initializer expression.
#[derive(Debug, Clone)]
struct Init {
    name: String,
    name_at: usize,
    expr: std::ops::Range<usize>,
}

/// What the token pass does to one token (by index).
#[derive(Debug, Clone)]
enum Edit {
    /// Drop the token (newlines are kept so the text keeps its lines).
    Drop,
    /// Replace the token's text.
    Text(String),
    /// Replace by the located declaration of the stage input/output `names`
    /// (resolved after linking).
    InOutDecl { storage: &'static str, decls: Vec<(String, String, Interp)> },
}

/// One stage after the scan.
struct Scan<'a> {
    source: &'a Source,
    stage: ShaderStage,
    tokens: Vec<Token>,
    edits: HashMap<usize, Edit>,
    inputs: Vec<InOut>,
    outputs: Vec<InOut>,
    uniforms: Vec<Loose>,
    textures: Vec<Tex>,
    inits: Vec<Init>,
    /// Tokens of moved initializers (`= expr`): not emitted in place.
    moved: HashSet<usize>,
    /// Names declared at global scope (variables, functions, structs):
    /// they shadow shadelab's own state names.
    globals: HashSet<String>,
    /// Names declared inside function bodies (locals and parameters): they
    /// shadow shadelab's names too.
    locals: HashSet<String>,
    /// Attributes used without a declaration (the translator declares them).
    implicit_attributes: Vec<AttributeKind>,
    /// Attributes the user declared.
    declared_attributes: Vec<AttributeKind>,
    uses_frag_color: bool,
    /// Whether the stage names the surface block.
    uses_surface: bool,
    /// Whether the stage writes `gl_PointSize`.
    uses_point_size: bool,
    /// Whether the fragment stage reads `gl_FragCoord`.
    uses_frag_coord: bool,
    /// The derivative functions it calls (`dFdx`, `dFdy`, `fwidth`).
    uses_derivatives: std::collections::BTreeSet<&'static str>,
    /// Built-in varyings used: index into GL_VARYINGS, first use offset.
    gl_varyings: Vec<(usize, usize)>,
    /// Offset of the user's `main` name.
    main_at: Option<usize>,
}

impl Scan<'_> {
    fn text(&self, i: usize) -> &str {
        self.tokens[i].text(&self.source.text)
    }

    fn err(&self, i: usize, message: impl Into<String>) -> Error {
        Error::at(self.source, self.tokens[i].start, message)
    }

    fn stage_name(&self) -> &'static str {
        match self.stage {
            ShaderStage::Vertex => "vertex",
            _ => "fragment",
        }
    }
}

fn is_storage(word: &str) -> bool {
    matches!(word, "uniform" | "in" | "out" | "attribute" | "varying" | "const" | "buffer" | "shared" | "inout")
}

fn is_qualifier(word: &str) -> bool {
    is_storage(word)
        || matches!(
            word,
            "flat"
                | "smooth"
                | "noperspective"
                | "centroid"
                | "sample"
                | "invariant"
                | "precise"
                | "highp"
                | "mediump"
                | "lowp"
                | "patch"
                | "readonly"
                | "writeonly"
                | "coherent"
                | "volatile"
                | "restrict"
        )
}

/// Scans one stage: classifies the top-level statements and plans the edits.
fn scan(source: &Source, stage: ShaderStage) -> Result<Scan<'_>, Error> {
    let tokens = lex::tokenize(&source.text);
    let mut s = Scan {
        source,
        stage,
        tokens,
        edits: HashMap::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        uniforms: Vec::new(),
        textures: Vec::new(),
        inits: Vec::new(),
        moved: HashSet::new(),
        globals: HashSet::new(),
        locals: HashSet::new(),
        implicit_attributes: Vec::new(),
        declared_attributes: Vec::new(),
        uses_frag_color: false,
        uses_surface: false,
        uses_point_size: false,
        uses_frag_coord: false,
        uses_derivatives: Default::default(),
        gl_varyings: Vec::new(),
        main_at: None,
    };
    directives(&mut s)?;
    if let Some(t) = s.tokens.iter().find(|t| {
        t.kind == Kind::Ident && {
            let w = t.text(&source.text);
            w.starts_with("shadelab_") || w.starts_with("Shadelab")
        }
    }) {
        return Err(Error::at(
            source,
            t.start,
            format!(
                "`{}`: names starting with `shadelab_` or `Shadelab` are reserved for the translator",
                t.text(&source.text)
            ),
        ));
    }
    // The significant code tokens, by index into `s.tokens`.
    let code: Vec<usize> =
        (0..s.tokens.len()).filter(|&i| s.tokens[i].significant() && !s.tokens[i].directive).collect();
    let mut k = 0;
    while k < code.len() {
        k = top_level(&mut s, &code, k)?;
    }
    local_names(&mut s, &code);
    if s.main_at.is_none() {
        let last = s.tokens.iter().rev().find(|t| t.significant()).map_or(0, |t| t.start);
        return Err(Error::at(source, last, format!("the {} shader has no `void main()`", s.stage_name())));
    }
    Ok(s)
}

/// GLSL's built-in type names (GLSL 4.60 §4.1).
fn is_builtin_type(word: &str) -> bool {
    matches!(word, "void" | "bool" | "int" | "uint" | "float" | "double")
        || ["vec", "ivec", "uvec", "bvec", "dvec"]
            .iter()
            .any(|p| word.strip_prefix(p).is_some_and(|n| matches!(n, "2" | "3" | "4")))
        || ["mat", "dmat"].iter().any(|p| {
            word.strip_prefix(p).is_some_and(|n| {
                matches!(n, "2" | "3" | "4" | "2x2" | "2x3" | "2x4" | "3x2" | "3x3" | "3x4" | "4x2" | "4x3" | "4x4")
            })
        })
}

/// Collects the names declared inside function bodies and parameter lists
/// (`TYPE name` where TYPE is a built-in type or a struct of the shader).
fn local_names(s: &mut Scan, code: &[usize]) {
    let mut depth = 0i32;
    let mut parens = 0i32;
    for (m, &i) in code.iter().enumerate() {
        match s.text(i) {
            "{" => depth += 1,
            "}" => depth -= 1,
            "(" => parens += 1,
            ")" => parens -= 1,
            _ => {}
        }
        if (depth == 0 && parens == 0) || m == 0 || s.tokens[i].kind != Kind::Ident {
            continue;
        }
        let ty = s.text(code[m - 1]);
        let before = if m >= 2 { s.text(code[m - 2]) } else { "" };
        let next = code.get(m + 1).map_or("", |&j| s.text(j));
        if (is_builtin_type(ty) || s.globals.contains(ty)) && before != "." && next != "(" {
            let name = s.text(i).to_string();
            s.locals.insert(name);
        }
    }
}

/// `#version` (checked, then dropped: the output starts with `#version
/// 450`) and `#extension` (dropped: naga knows none of the desktop ones).
fn directives(s: &mut Scan) -> Result<(), Error> {
    let mut i = 0;
    while i < s.tokens.len() {
        if s.tokens[i].kind != Kind::Hash {
            i += 1;
            continue;
        }
        // The directive's tokens, through its (not continued) line end.
        let mut line = vec![i];
        for j in i + 1..s.tokens.len() {
            line.push(j);
            if s.tokens[j].kind == Kind::Newline && !s.text(j).starts_with('\\') {
                break;
            }
        }
        let words: Vec<usize> = line.iter().copied().filter(|&j| s.tokens[j].significant()).collect();
        let name = words.get(1).map(|&j| s.text(j)).unwrap_or("");
        match name {
            "version" => {
                let number = words.get(2).map(|&j| s.text(j)).unwrap_or("");
                match number.parse::<u32>() {
                    Ok(v) if VERSIONS.contains(&v) => {}
                    _ => {
                        let at = words.get(2).copied().unwrap_or(i);
                        return Err(s.err(at, format!("unknown GLSL version `{number}` (known: 110 to 460)")));
                    }
                }
                if let Some(&p) = words.get(3) {
                    let profile = s.text(p);
                    if !matches!(profile, "core" | "compatibility" | "es") {
                        return Err(s.err(p, format!("unknown profile `{profile}` (core, compatibility or es)")));
                    }
                }
                for &j in &line {
                    if s.tokens[j].kind != Kind::Newline {
                        s.edits.insert(j, Edit::Drop);
                    }
                }
            }
            "extension" => {
                for &j in &line {
                    if s.tokens[j].kind != Kind::Newline {
                        s.edits.insert(j, Edit::Drop);
                    }
                }
            }
            _ => {}
        }
        i = line.last().map_or(i, |&j| j) + 1;
    }
    Ok(())
}

/// Index (in `code`) of the token closing the bracket opened at `code[k]`.
fn matching(s: &Scan, code: &[usize], k: usize) -> Result<usize, Error> {
    let mut depth = 0i32;
    for (m, &i) in code.iter().enumerate().skip(k) {
        match s.text(i) {
            "(" | "[" | "{" => depth += 1,
            ")" | "]" | "}" => {
                depth -= 1;
                if depth == 0 {
                    return Ok(m);
                }
            }
            _ => {}
        }
    }
    Err(s.err(code[k], format!("`{}` is never closed", s.text(code[k]))))
}

/// Handles the top-level statement starting at `code[k]`; returns the index after it.
fn top_level(s: &mut Scan, code: &[usize], k: usize) -> Result<usize, Error> {
    // Find the statement's end: a `;` at depth 0, or a function body.
    let mut m = k;
    let mut has_struct = false;
    while m < code.len() {
        let t = s.text(code[m]);
        match t {
            ";" => break,
            "struct" => has_struct = true,
            "(" | "[" => m = matching(s, code, m)?,
            "{" => {
                let end = matching(s, code, m)?;
                let words: Vec<&str> = code[k..m].iter().map(|&i| s.text(i)).collect();
                if has_struct {
                    // A struct definition: `struct S { … } [declarators];`
                    if let Some(p) = words.iter().position(|w| *w == "struct")
                        && let Some(name) = words.get(p + 1)
                    {
                        s.globals.insert(name.to_string());
                    }
                    m = end;
                } else if words.last() != Some(&")") {
                    // `uniform Name {`: a function header always ends with `)`.
                    let storage = words.first().copied().unwrap_or("");
                    return Err(s.err(
                        code[k],
                        format!(
                            "interface blocks (`{storage} Name {{ … }}`) are not supported: declare loose uniforms, ins and outs"
                        ),
                    ));
                } else {
                    function(s, code, k, m)?;
                    return Ok(end + 1);
                }
            }
            "}" => return Err(s.err(code[m], "unmatched `}`")),
            _ => {}
        }
        m += 1;
    }
    if m >= code.len() {
        let last = code[code.len() - 1];
        return Err(Error::at(s.source, s.tokens[last].end, "expected `;` after this declaration"));
    }
    declaration(s, code, k, m)?;
    Ok(m + 1)
}

/// A function definition whose body opens at `code[brace]`.
fn function(s: &mut Scan, code: &[usize], k: usize, brace: usize) -> Result<(), Error> {
    // `type name ( params )`: the name is the token before the first `(`.
    let Some(paren) = (k..brace).find(|&m| s.text(code[m]) == "(") else {
        return Err(s.err(code[k], "expected a declaration or a function definition"));
    };
    if paren == k {
        return Err(s.err(code[k], "expected a function name before `(`"));
    }
    let name_tok = code[paren - 1];
    let name = s.text(name_tok).to_string();
    if name == "main" {
        s.main_at = Some(s.tokens[name_tok].start);
        s.edits.insert(name_tok, Edit::Text(USER_MAIN.to_string()));
    } else {
        s.globals.insert(name);
    }
    Ok(())
}

/// A declaration statement `code[k..semi]` (without the `;` at `code[semi]`).
fn declaration(s: &mut Scan, code: &[usize], k: usize, semi: usize) -> Result<(), Error> {
    let stmt = &code[k..semi];
    let mut q = 0;
    let mut storage: Option<&'static str> = None;
    let mut interp = Interp::Default;
    let mut location = None;
    while q < stmt.len() {
        let w = s.text(stmt[q]).to_string();
        if w == "layout" {
            if q + 1 < stmt.len() && s.text(stmt[q + 1]) == "(" {
                let close = matching(s, stmt, q + 1)?;
                location = layout_location(s, &stmt[q + 2..close]);
                q = close + 1;
                continue;
            }
            return Err(s.err(stmt[q], "expected `(` after `layout`"));
        }
        if !is_qualifier(&w) {
            break;
        }
        match w.as_str() {
            "flat" => interp = Interp::Flat,
            "smooth" => interp = Interp::Smooth,
            "noperspective" => interp = Interp::NoPerspective,
            "uniform" => storage = Some("uniform"),
            "in" => storage = Some("in"),
            "out" => storage = Some("out"),
            "attribute" => {
                if s.stage != ShaderStage::Vertex {
                    return Err(s.err(stmt[q], "`attribute` is only allowed in a vertex shader"));
                }
                storage = Some("in");
            }
            "varying" => storage = Some(if s.stage == ShaderStage::Vertex { "out" } else { "in" }),
            "const" => storage = storage.or(Some("const")),
            "buffer" | "shared" => {
                return Err(s.err(stmt[q], format!("`{w}` variables are not supported in glman-style shaders")));
            }
            _ => {}
        }
        q += 1;
    }
    if q >= stmt.len() {
        return Ok(()); // `precision …` is handled by naga; `layout(…) in;` and the like pass through
    }
    if matches!(s.text(stmt[q]), "precision" | "struct") {
        return Ok(()); // naga handles precision statements and struct definitions
    }
    // The type, with an optional array suffix.
    let ty_tok = stmt[q];
    let ty_word = s.text(ty_tok).to_string();
    if s.tokens[ty_tok].kind != Kind::Ident {
        return Err(s.err(ty_tok, format!("expected a type, found `{ty_word}`")));
    }
    let mut ty = ty_word.clone();
    q += 1;
    if q < stmt.len() && s.text(stmt[q]) == "[" {
        let close = matching(s, stmt, q)?;
        ty.push_str(&tokens_text(s, &stmt[q..=close]));
        q = close + 1;
    }
    // Declarators, split at top-level commas.
    let mut declarators: Vec<&[usize]> = Vec::new();
    let mut start = q;
    let mut m = q;
    while m < stmt.len() {
        match s.text(stmt[m]) {
            "(" | "[" | "{" => m = matching(s, stmt, m)?,
            "," => {
                declarators.push(&stmt[start..m]);
                start = m + 1;
            }
            _ => {}
        }
        m += 1;
    }
    if start < stmt.len() {
        declarators.push(&stmt[start..]);
    }
    if declarators.is_empty() {
        return Ok(()); // `struct S {…};` is handled by the caller; a bare type is naga's to judge
    }
    // A function prototype: `type name(…);`
    if declarators[0].len() >= 2 && s.text(declarators[0][1]) == "(" {
        let name = s.text(declarators[0][0]).to_string();
        if name != "main" {
            s.globals.insert(name);
        }
        return Ok(());
    }
    // Each declarator: name, optional [N], optional = initializer.
    let mut parsed = Vec::new();
    for d in &declarators {
        let Some(&name_tok) = d.first() else {
            return Err(s.err(stmt[semi - k - 1], "expected a name"));
        };
        if s.tokens[name_tok].kind != Kind::Ident {
            return Err(s.err(name_tok, format!("expected a name, found `{}`", s.text(name_tok))));
        }
        let mut array = String::new();
        let mut j = 1;
        if j < d.len() && s.text(d[j]) == "[" {
            let close = matching(s, d, j)?;
            array = tokens_text(s, &d[j..=close]);
            j = close + 1;
        }
        let init = if j < d.len() && s.text(d[j]) == "=" { Some((d[j], j + 1)) } else { None };
        if init.is_none() && j < d.len() {
            return Err(s.err(d[j], format!("unexpected `{}` in a declaration", s.text(d[j]))));
        }
        parsed.push((name_tok, array, init, *d));
    }
    let stage = s.stage;
    match storage {
        Some("uniform") => {
            for (name_tok, array, init, declarator) in &parsed {
                let name = s.text(*name_tok).to_string();
                let at = s.tokens[*name_tok].start;
                if let Some(&(_, builtin_ty)) = GLMAN_BUILTINS.iter().find(|(n, _)| *n == name) {
                    if !builtin_ty.is_empty() && builtin_ty != ty {
                        return Err(s.err(
                            *name_tok,
                            format!("`{name}` is glman's built-in {builtin_ty}; it cannot be declared as `{ty}`"),
                        ));
                    }
                    continue;
                }
                if let Some(kind) = sampler_kind(&ty) {
                    if !array.is_empty() {
                        return Err(s.err(*name_tok, "arrays of samplers are not supported"));
                    }
                    s.textures.push(Tex { name, kind, at });
                    continue;
                }
                if ty.starts_with("sampler") || ty.starts_with("isampler") || ty.starts_with("usampler") {
                    return Err(s.err(
                        ty_tok,
                        format!("`{ty}` uniforms are not supported (sampler2D, sampler3D and samplerCube are)"),
                    ));
                }
                let Some(uty) = UniformType::from_glsl(&ty) else {
                    return Err(s.err(
                        ty_tok,
                        format!("uniform `{name}` has type `{ty}`, which a slider cannot feed (float, int, bool, vec2–4, ivec2–4, mat3, mat4)"),
                    ));
                };
                if ty.contains('[') {
                    return Err(s.err(
                        *name_tok,
                        format!(
                            "write the array's length after its name: `uniform {} {name}[…];`",
                            ty.split('[').next().unwrap_or(&ty)
                        ),
                    ));
                }
                let count = match array.trim_start_matches('[').trim_end_matches(']').trim() {
                    "" if array.is_empty() => None,
                    n => match n.parse::<u32>() {
                        Ok(n @ 1..=MAX_UNIFORM_ARRAY) if uty != UniformType::Bool => Some(n),
                        _ => {
                            return Err(s.err(
                                *name_tok,
                                format!(
                                    "uniform arrays (`{name}{array}`) need a length from 1 to {MAX_UNIFORM_ARRAY} \
                                     written as a number, of a type other than bool"
                                ),
                            ));
                        }
                    },
                };
                // A GLSL initializer (`uniform float uKa = 0.5;`) is the value
                // until the GLIB file gives one, as OpenGL sets it at link time.
                let default = match init {
                    Some((eq, start)) if count.is_none() => {
                        let Some((numbers, constructed)) = initializer_numbers(s, &declarator[*start..]) else {
                            return Err(s.err(
                                *eq,
                                format!(
                                    "shadelab reads the initializer of uniform `{name}` when it is numbers \
                                     (`= 0.5`, `= vec3(1., .5, 0.)`); give the value on the GLIB Program line instead"
                                ),
                            ));
                        };
                        Some(fill_initializer(uty, numbers, constructed).ok_or_else(|| {
                            s.err(*eq, format!("uniform `{name}` is a {uty}, which its initializer does not make"))
                        })?)
                    }
                    Some((eq, _)) => {
                        return Err(s.err(*eq, format!("give the values of array `{name}` on the GLIB Program line")));
                    }
                    None => None,
                };
                s.uniforms.push(Loose { name, ty: uty, count, at, default });
            }
            drop_tokens(s, code, k, semi);
        }
        Some(dir @ ("in" | "out")) => {
            let is_attribute = stage == ShaderStage::Vertex && dir == "in";
            let mut decls = Vec::new();
            for (name_tok, array, init, _) in &parsed {
                let name = s.text(*name_tok).to_string();
                if name.starts_with("gl_") {
                    return Err(s.err(
                        *name_tok,
                        format!(
                            "redeclaring the built-in `{name}` is not supported: use it as it is \
                             (gl_FragCoord has OpenGL's origin, the bottom-left pixel)"
                        ),
                    ));
                }
                let at = s.tokens[*name_tok].start;
                if let Some((eq, _)) = init {
                    return Err(s.err(
                        *eq,
                        format!("a shader {} cannot have an initializer", if dir == "in" { "input" } else { "output" }),
                    ));
                }
                let full_ty = format!("{ty}{array}");
                if is_attribute {
                    let Some(kind) = AttributeKind::from_name(&name) else {
                        let known: Vec<&str> = AttributeKind::ALL.iter().map(|k| k.name()).collect();
                        return Err(s.err(
                            *name_tok,
                            format!("`{name}` is not an attribute shadelab feeds (it feeds {})", known.join(", ")),
                        ));
                    };
                    if !s.declared_attributes.contains(&kind) {
                        s.declared_attributes.push(kind);
                    }
                    decls.push((name.clone(), full_ty, interp));
                } else {
                    let io = InOut { name: name.clone(), ty: full_ty.clone(), interp, at, location };
                    if dir == "in" {
                        s.inputs.push(io)
                    } else {
                        s.outputs.push(io)
                    }
                    decls.push((name, full_ty, interp));
                }
            }
            s.edits.insert(code[k], Edit::InOutDecl { storage: dir, decls });
            drop_tokens(s, code, k + 1, semi);
        }
        _ => {
            // `const vec3 L = vec3( uLightX, … );` is not constant, but drivers
            // (NVIDIA's among them) accept it: treat it as a global initialized
            // before main, and drop the `const`.
            let mut is_const = storage == Some("const");
            if is_const
                && parsed.iter().any(|(_, _, init, d)| init.is_some_and(|(_, first)| reads_uniforms(s, &d[first..])))
            {
                is_const = false;
                if let Some(&c) = stmt[..q].iter().find(|&&i| s.text(i) == "const") {
                    s.edits.insert(c, Edit::Drop);
                }
            }
            for (name_tok, _, init, d) in &parsed {
                let name = s.text(*name_tok).to_string();
                s.globals.insert(name.clone());
                if is_const {
                    continue;
                }
                if let Some((eq, first)) = init {
                    // Move `= expr` into main: OpenGL runs global initializers before main.
                    let expr_start = d.get(*first).copied();
                    let Some(expr_start) = expr_start else {
                        return Err(s.err(*eq, "expected an initializer after `=`"));
                    };
                    let expr_end = *d.last().unwrap_or(&expr_start);
                    s.inits.push(Init { name, name_at: s.tokens[*name_tok].start, expr: expr_start..expr_end + 1 });
                    s.moved.extend(*eq..=expr_end);
                }
            }
        }
    }
    Ok(())
}

/// The numbers of a constant initializer, and whether a constructor made
/// them: `0.5`, `-2`, `true`, or `vec3(1., .5, 0.)`; `None` for anything else.
fn initializer_numbers(s: &Scan, tokens: &[usize]) -> Option<(Vec<f32>, bool)> {
    let texts: Vec<&str> = tokens.iter().filter(|&&t| s.tokens[t].significant()).map(|&t| s.text(t)).collect();
    let (items, constructed) = match texts.as_slice() {
        [ty, "(", inner @ .., ")"] if UniformType::from_glsl(ty).is_some() => (inner, true),
        all => (all, false),
    };
    let mut numbers = Vec::new();
    for item in items.split(|t| *t == ",") {
        let value = match item {
            ["true"] => 1.0,
            ["false"] => 0.0,
            [sign @ ("-" | "+"), number] => {
                let v: f32 = number.trim_end_matches(['f', 'F']).parse().ok()?;
                if *sign == "-" { -v } else { v }
            }
            [number] => number.trim_end_matches(['f', 'F']).parse().ok()?,
            _ => return None,
        };
        numbers.push(value);
    }
    Some((numbers, constructed))
}

/// An initializer's numbers as the uniform's components, as GLSL's
/// constructors fill them: one number per component, or one in a
/// constructor for every component of a vector (the diagonal of a matrix).
fn fill_initializer(ty: UniformType, numbers: Vec<f32>, constructed: bool) -> Option<Vec<f32>> {
    let components = ty.components();
    match (numbers.as_slice(), constructed) {
        (all, _) if all.len() == components => Some(numbers),
        (&[x], true) if matches!(ty, UniformType::Mat3 | UniformType::Mat4) => {
            let n = if ty == UniformType::Mat3 { 3 } else { 4 };
            Some((0..n * n).map(|i| if i % (n + 1) == 0 { x } else { 0.0 }).collect())
        }
        (&[x], true) => Some(vec![x; components]),
        _ => None,
    }
}

/// Whether an initializer names a uniform (a loose one declared so far, or
/// the state), which makes it a run-time value.
fn reads_uniforms(s: &Scan, toks: &[usize]) -> bool {
    toks.iter().any(|&i| {
        let w = s.text(i);
        s.uniforms.iter().any(|u| u.name == w)
            || STATE_MEMBERS.contains(&w)
            || GL_STATE.iter().any(|(n, _)| *n == w)
            || w == "gl_LightModel"
    })
}

/// `location = N` inside a layout qualifier's parentheses.
fn layout_location(s: &Scan, inner: &[usize]) -> Option<u32> {
    let words: Vec<&str> = inner.iter().map(|&i| s.text(i)).collect();
    let p = words.iter().position(|w| *w == "location")?;
    if words.get(p + 1) == Some(&"=") { words.get(p + 2)?.parse().ok() } else { None }
}

fn sampler_kind(ty: &str) -> Option<SamplerKind> {
    match ty {
        "sampler1D" => Some(SamplerKind::D1),
        "sampler2D" => Some(SamplerKind::D2),
        "sampler3D" => Some(SamplerKind::D3),
        "samplerCube" => Some(SamplerKind::Cube),
        _ => None,
    }
}

/// The source text of significant tokens, joined without spaces.
fn tokens_text(s: &Scan, toks: &[usize]) -> String {
    toks.iter().map(|&i| s.text(i)).collect()
}

/// Drops every token from `code[from]` to `code[to]` inclusive, keeping newlines.
fn drop_tokens(s: &mut Scan, code: &[usize], from: usize, to: usize) {
    if from > to || from >= code.len() {
        return;
    }
    for i in code[from]..=code[to] {
        if s.tokens[i].kind != Kind::Newline && !s.edits.contains_key(&i) {
            s.edits.insert(i, Edit::Drop);
        }
    }
}

// ---------------------------------------------------------------------------
// Renaming: the second walk over every token not already edited.

/// What both stages share after the scans: the user block and the textures.
struct Shared {
    /// The user block's members, vertex declarations first.
    uniforms: Vec<Loose>,
    /// Each texture uniform with its texture and sampler bindings.
    textures: Vec<(Tex, u32, u32)>,
    /// Every uniform and texture name (they shadow shadelab's names).
    user_names: HashSet<String>,
    /// The `bool` uniforms (read as `(name_shadelab_bool != 0)`).
    bool_uniforms: HashSet<String>,
}

/// Rewrites names in one stage (the edits go into `s.edits`), noting the
/// attributes, outputs and built-in varyings it uses.
fn rename(s: &mut Scan, shared: &Shared) -> Result<(), Error> {
    let n = s.tokens.len();
    let prev_sig =
        |s: &Scan, i: usize| (0..i).rev().find(|&j| s.tokens[j].significant()).map(|j| s.text(j).to_string());
    let next_sig = |s: &Scan, i: usize| (i + 1..n).find(|&j| s.tokens[j].significant());
    let mut i = 0;
    while i < n {
        if s.tokens[i].kind != Kind::Ident || s.edits.contains_key(&i) {
            i += 1;
            continue;
        }
        if prev_sig(s, i).as_deref() == Some(".") {
            i += 1;
            continue; // a member name
        }
        let word = s.text(i).to_string();
        let shadowed = s.globals.contains(&word) || s.locals.contains(&word) || shared.user_names.contains(&word);
        let next = next_sig(s, i);
        let next_text = next.map(|j| s.text(j).to_string()).unwrap_or_default();
        // Attributes.
        if let Some(kind) = AttributeKind::from_name(&word) {
            let is_gl = word.starts_with("gl_");
            if s.stage == ShaderStage::Vertex {
                if !s.declared_attributes.contains(&kind) && !s.implicit_attributes.contains(&kind) {
                    s.implicit_attributes.push(kind);
                }
                if is_gl {
                    s.edits.insert(i, Edit::Text(kind.name().to_string()));
                }
                i += 1;
                continue;
            } else if word == "gl_Color" {
                // the fragment's gl_Color is the interpolated gl_FrontColor
            } else if !shadowed {
                return Err(s.err(
                    i,
                    format!("`{word}` is a vertex attribute: a fragment shader reads it through a varying set by the vertex shader"),
                ));
            }
        }
        // Built-in varyings.
        let gl_varying = GL_VARYINGS.iter().position(|(v, f, _)| {
            let name = if s.stage == ShaderStage::Vertex { v } else { f };
            name.split('[').next() == Some(word.as_str())
        });
        if let Some(g) = gl_varying {
            let generated = GL_VARYINGS[g].2;
            let spec = if s.stage == ShaderStage::Vertex { GL_VARYINGS[g].0 } else { GL_VARYINGS[g].1 };
            if spec.contains('[') {
                // gl_TexCoord[0]: exactly `[ 0 ]` must follow.
                let toks: Vec<usize> = (i + 1..n).filter(|&j| s.tokens[j].significant()).take(3).collect();
                let texts: Vec<&str> = toks.iter().map(|&j| s.text(j)).collect();
                if texts != ["[", "0", "]"] {
                    return Err(s.err(i, format!("only `{word}[0]` is supported")));
                }
                for &j in &toks {
                    s.edits.insert(j, Edit::Drop);
                }
            }
            s.edits.insert(i, Edit::Text(generated.to_string()));
            if !s.gl_varyings.iter().any(|(x, _)| *x == g) {
                s.gl_varyings.push((g, s.tokens[i].start));
            }
            i += 1;
            continue;
        }
        // The state.
        if let Some(&(_, member)) = GL_STATE.iter().find(|(n, _)| *n == word) {
            s.edits.insert(i, Edit::Text(format!("{STATE}.{member}")));
            i += 1;
            continue;
        }
        if let Some(&(_, function, member)) = GL_DERIVED.iter().find(|(n, _, _)| *n == word) {
            let close = if function.contains('(') { "))" } else { ")" };
            s.edits.insert(i, Edit::Text(format!("{function}({STATE}.{member}{close}")));
            i += 1;
            continue;
        }
        if (word == "gl_LightModel" || (word == "uLightModel" && !shadowed)) && next_text == "." {
            let dot = next.unwrap_or(i);
            let member = next_sig(s, dot);
            if member.map(|m| s.text(m)) == Some("ambient") {
                let m = member.unwrap_or(dot);
                s.edits.insert(i, Edit::Text(format!("{STATE}.uLightModelAmbient")));
                s.edits.insert(dot, Edit::Drop);
                s.edits.insert(m, Edit::Drop);
                i = m + 1;
                continue;
            }
        }
        if word == "gl_LightModel" {
            return Err(s.err(i, "only `gl_LightModel.ambient` is supported"));
        }
        if STATE_MEMBERS.contains(&word.as_str()) && !shadowed {
            s.edits.insert(i, Edit::Text(format!("{STATE}.{word}")));
            i += 1;
            continue;
        }
        if SURFACE_MEMBERS.contains(&word.as_str()) && !shadowed {
            s.uses_surface = true;
            s.edits.insert(i, Edit::Text(format!("{SURFACE}.{word}")));
            i += 1;
            continue;
        }
        // Outputs and functions.
        match word.as_str() {
            "gl_FragColor" if s.stage != ShaderStage::Vertex => {
                s.uses_frag_color = true;
                s.edits.insert(i, Edit::Text(FRAG_COLOR.to_string()));
            }
            "gl_FragData" if s.stage != ShaderStage::Vertex => {
                let toks: Vec<usize> = (i + 1..n).filter(|&j| s.tokens[j].significant()).take(3).collect();
                let texts: Vec<&str> = toks.iter().map(|&j| s.text(j)).collect();
                if texts != ["[", "0", "]"] {
                    return Err(s.err(i, "only `gl_FragData[0]` is supported (one colour target)"));
                }
                s.uses_frag_color = true;
                s.edits.insert(i, Edit::Text(FRAG_COLOR.to_string()));
                for &j in &toks {
                    s.edits.insert(j, Edit::Drop);
                }
            }
            "gl_PointSize" => {
                // Only points have a size; shadelab draws triangles, where
                // OpenGL ignores it (and WGSL has no point size): write it to
                // a private variable.
                s.uses_point_size = true;
                s.edits.insert(i, Edit::Text("shadelab_PointSize".to_string()));
            }
            // Window coordinates: OpenGL's origin is the bottom-left pixel and
            // y runs up; wgpu's is the top-left and y runs down. gl_FragCoord
            // reads OpenGL's, and a derivative along y has OpenGL's sign.
            "gl_FragCoord" if s.stage != ShaderStage::Vertex => {
                s.uses_frag_coord = true;
                s.edits.insert(i, Edit::Text("shadelab_FragCoord()".to_string()));
            }
            "dFdx" | "dFdxFine" | "dFdxCoarse" | "dFdy" | "dFdyFine" | "dFdyCoarse" | "fwidth"
                if !shadowed && next_text == "(" && s.stage != ShaderStage::Vertex =>
            {
                let function = if word == "fwidth" {
                    "fwidth"
                } else if word.starts_with("dFdx") {
                    "dFdx"
                } else {
                    "dFdy"
                };
                s.uses_derivatives.insert(function);
                s.edits.insert(i, Edit::Text(format!("shadelab_{function}")));
            }
            // naga takes no `const` on a parameter; it changes nothing there.
            "const" if matches!(next_text.as_str(), "in" | "out" | "inout") => {
                s.edits.insert(i, Edit::Drop);
            }
            w if sampler_kind(w).is_some()
                && next.is_some_and(|j| s.tokens[j].kind == Kind::Ident)
                && !matches!(prev_sig(s, i).as_deref(), Some("uniform" | "lowp" | "mediump" | "highp")) =>
            {
                return Err(s.err(
                    i,
                    format!(
                        "a `{w}` can only be a uniform: shadelab splits each sampler uniform into a texture and a \
                         sampler, so a function cannot take one as a parameter; read the uniform in the function"
                    ),
                ));
            }
            // GLIB has no command for texture matrices, so each keeps
            // OpenGL's initial value, the identity (and so do its inverse
            // and transpose).
            w if w.starts_with("gl_TextureMatrix") => {
                let toks: Vec<usize> = (i + 1..n).filter(|&j| s.tokens[j].significant()).take(3).collect();
                let texts: Vec<&str> = toks.iter().map(|&j| s.text(j)).collect();
                if !matches!(texts.as_slice(), ["[", index, "]"] if index.parse::<u32>().is_ok()) {
                    return Err(s.err(i, format!("`{w}` is read one unit at a time: `{w}[0]`")));
                }
                s.edits.insert(i, Edit::Text("mat4(1.)".to_string()));
                for &j in &toks {
                    s.edits.insert(j, Edit::Drop);
                }
            }
            "gl_MaxLights" => {
                s.edits.insert(i, Edit::Text(crate::state::MAX_LIGHTS.to_string()));
            }
            "gl_VertexID" => {
                s.edits.insert(i, Edit::Text("int(gl_VertexIndex)".to_string()));
            }
            "gl_InstanceID" => {
                s.edits.insert(i, Edit::Text("int(gl_InstanceIndex)".to_string()));
            }
            "ftransform" if s.stage == ShaderStage::Vertex => {
                let toks: Vec<usize> = (i + 1..n).filter(|&j| s.tokens[j].significant()).take(2).collect();
                let texts: Vec<&str> = toks.iter().map(|&j| s.text(j)).collect();
                if texts != ["(", ")"] {
                    return Err(s.err(i, "`ftransform` takes no arguments: `ftransform()`"));
                }
                if !s.declared_attributes.contains(&AttributeKind::Vertex)
                    && !s.implicit_attributes.contains(&AttributeKind::Vertex)
                {
                    s.implicit_attributes.push(AttributeKind::Vertex);
                }
                s.edits.insert(i, Edit::Text(format!("({STATE}.uModelViewProjectionMatrix * aVertex)")));
                for &j in &toks {
                    s.edits.insert(j, Edit::Drop);
                }
            }
            w if !shadowed && next_text == "(" && TEXTURE_FUNCTIONS.iter().any(|(old, _)| *old == w) => {
                let new = TEXTURE_FUNCTIONS.iter().find(|(old, _)| *old == w).map_or("texture", |(_, n)| n);
                s.edits.insert(i, Edit::Text(new.to_string()));
            }
            "shadow2D" | "shadow2DProj" | "shadow1D" => {
                return Err(s.err(i, format!("`{word}` (shadow samplers) is not supported")));
            }
            w if w.starts_with("gl_") => {
                if let Some((_, _, hint)) =
                    GL_UNSUPPORTED.iter().find(|(n, prefix, _)| w == *n || (*prefix && w.starts_with(n)))
                {
                    return Err(s.err(i, format!("the compatibility built-in `{w}` is not supported: {hint}")));
                }
            }
            _ => {
                if let Some((tex, _, _)) = shared.textures.iter().find(|(t, _, _)| t.name == word)
                    && !s.globals.contains(&word)
                {
                    let ctor = match tex.kind {
                        SamplerKind::D1 => "sampler1D",
                        SamplerKind::D2 => "sampler2D",
                        SamplerKind::D3 => "sampler3D",
                        SamplerKind::Cube => "samplerCube",
                    };
                    s.edits.insert(i, Edit::Text(format!("{ctor}({word}_shadelab_texture, {word}_shadelab_sampler)")));
                } else if shared.bool_uniforms.contains(&word) && !s.globals.contains(&word) {
                    s.edits.insert(i, Edit::Text(format!("({word}_shadelab_bool != 0)")));
                }
            }
        }
        i += 1;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Output with a map back to the user's bytes.

/// Generated text, with the user byte each output byte came from.
struct Out {
    text: String,
    /// Per output byte: the user byte offset, or `None` for generated text.
    origin: Vec<Option<usize>>,
}

impl Out {
    fn generated(&mut self, text: &str) {
        self.text.push_str(text);
        self.origin.extend(std::iter::repeat_n(None, text.len()));
    }

    /// User text copied verbatim from `offset`.
    fn copied(&mut self, text: &str, offset: usize) {
        self.text.push_str(text);
        self.origin.extend((0..text.len()).map(|i| Some(offset + i)));
    }

    /// Text that replaces a user token at `offset`: every byte maps there.
    fn replaced(&mut self, text: &str, offset: usize) {
        self.text.push_str(text);
        self.origin.extend(std::iter::repeat_n(Some(offset), text.len()));
    }
}

/// The link: each varying's location and interpolation.
struct Link {
    varyings: Vec<Varying>,
    interp: HashMap<String, Interp>,
}

fn interp_word(interp: Interp) -> &'static str {
    match interp {
        Interp::Default => "",
        Interp::Smooth => "smooth ",
        Interp::Flat => "flat ",
        Interp::NoPerspective => "noperspective ",
    }
}

/// Whether a GLSL type is integer-valued (such varyings must be `flat`).
fn is_integer(ty: &str) -> bool {
    let base = ty.split('[').next().unwrap_or(ty);
    matches!(base, "int" | "uint" | "bool") || base.starts_with("ivec") || base.starts_with("uvec")
}

fn emit(s: &Scan, shared: &Shared, link: &Link) -> Out {
    let mut out = Out { text: String::new(), origin: Vec::new() };
    out.generated("#version 450\n// generated by shadelab-glsl from ");
    out.generated(&format!("{}\n", s.source.path.display()));
    out.generated(crate::state::GLSL);
    if s.uses_surface {
        out.generated(crate::state::SURFACE_GLSL);
    }
    if !shared.uniforms.is_empty() {
        out.generated(&format!(
            "layout(set = 0, binding = {}, std140) uniform ShadelabUniforms {{\n",
            crate::state::USER_BINDING
        ));
        for u in &shared.uniforms {
            if u.ty == UniformType::Bool {
                out.generated(&format!("    int {}_shadelab_bool;\n", u.name));
            } else if let Some(n) = u.count {
                out.generated(&format!("    {} {}[{n}];\n", u.ty.glsl(), u.name));
            } else {
                out.generated(&format!("    {} {};\n", u.ty.glsl(), u.name));
            }
        }
        out.generated("};\n");
    }
    for (tex, texture_binding, sampler_binding) in &shared.textures {
        let ty = match tex.kind {
            SamplerKind::D1 => "texture1D",
            SamplerKind::D2 => "texture2D",
            SamplerKind::D3 => "texture3D",
            SamplerKind::Cube => "textureCube",
        };
        out.generated(&format!(
            "layout(set = 0, binding = {texture_binding}) uniform {ty} {0}_shadelab_texture;\n\
             layout(set = 0, binding = {sampler_binding}) uniform sampler {0}_shadelab_sampler;\n",
            tex.name
        ));
    }
    for kind in &s.implicit_attributes {
        out.generated(&format!("layout(location = {}) in {} {};\n", kind.location(), kind.glsl_type(), kind.name()));
    }
    if s.uses_point_size {
        out.generated("float shadelab_PointSize;\n");
    }
    // OpenGL's window coordinates from wgpu's: y up from the bottom, and in
    // image pixels when --samples renders a larger target (gl_FragCoord is
    // the image pixel's centre, as OpenGL's multisampling gives it).
    if s.uses_frag_coord {
        out.generated(&format!(
            "vec4 shadelab_FragCoord() {{ float s = float({STATE}.uSupersample); \
             vec2 p = vec2(gl_FragCoord.x, {STATE}.uViewport.y - gl_FragCoord.y); \
             return vec4(floor(p / s) + 0.5, gl_FragCoord.zw); }}\n"
        ));
    }
    for function in &s.uses_derivatives {
        let sign = if *function == "dFdy" { "-" } else { "" };
        for ty in ["float", "vec2", "vec3", "vec4"] {
            out.generated(&format!(
                "{ty} shadelab_{function}({ty} v) {{ return {sign}float({STATE}.uSupersample) * {function}(v); }}\n"
            ));
        }
    }
    if s.uses_frag_color {
        out.generated(&format!("layout(location = 0) out vec4 {FRAG_COLOR};\n"));
    }
    for &(g, _) in &s.gl_varyings {
        let name = GL_VARYINGS[g].2;
        if let Some(v) = link.varyings.iter().find(|v| v.name == name) {
            let dir = if s.stage == ShaderStage::Vertex { "out" } else { "in" };
            out.generated(&format!("layout(location = {}) {dir} vec4 {name};\n", v.location));
        }
    }
    out.generated("// ---- user code ----\n");
    // The user's text, edited.
    let src = &s.source.text;
    for (i, t) in s.tokens.iter().enumerate() {
        if s.moved.contains(&i) {
            if t.kind == Kind::Newline {
                out.copied(t.text(src), t.start);
            }
            continue;
        }
        match s.edits.get(&i) {
            None => out.copied(t.text(src), t.start),
            Some(Edit::Drop) => {}
            Some(Edit::Text(text)) => out.replaced(text, t.start),
            Some(Edit::InOutDecl { storage, decls }) => {
                for (k, (name, ty, interp)) in decls.iter().enumerate() {
                    let location = if s.stage == ShaderStage::Vertex && *storage == "in" {
                        AttributeKind::from_name(name).map_or(0, |a| a.location())
                    } else if s.stage != ShaderStage::Vertex && *storage == "out" {
                        // fragment outputs: the user's location or the next one
                        let user = s.outputs.iter().find(|o| &o.name == name).and_then(|o| o.location);
                        let index = s.outputs.iter().position(|o| &o.name == name).unwrap_or(k) as u32;
                        user.unwrap_or(index)
                    } else {
                        link.varyings.iter().find(|v| &v.name == name).map_or(0, |v| v.location)
                    };
                    let interp = if s.stage == ShaderStage::Vertex && *storage == "in" {
                        Interp::Default
                    } else if s.stage != ShaderStage::Vertex && *storage == "out" {
                        *interp
                    } else {
                        link.interp.get(name).copied().unwrap_or(*interp)
                    };
                    let text = format!("layout(location = {location}) {}{storage} {ty} {name};", interp_word(interp));
                    out.replaced(&text, t.start);
                    if k + 1 < decls.len() {
                        out.replaced(" ", t.start);
                    }
                }
            }
        }
    }
    // The generated main: initializers, the user's main, the depth remap.
    let main_at = s.main_at.unwrap_or(0);
    out.generated("\n// ---- generated entry point ----\nvoid main() {\n");
    for init in &s.inits {
        out.generated("    ");
        out.replaced(&init.name, init.name_at);
        out.generated(" = ");
        for i in init.expr.clone() {
            let t = &s.tokens[i];
            match s.edits.get(&i) {
                Some(Edit::Text(text)) => out.replaced(text, t.start),
                Some(_) => {}
                None if t.kind == Kind::Newline => out.replaced(" ", t.start),
                None => out.copied(t.text(src), t.start),
            }
        }
        out.generated(";\n");
    }
    out.generated("    ");
    out.replaced(USER_MAIN, main_at);
    out.generated("();\n");
    if s.stage == ShaderStage::Vertex {
        // OpenGL's clip depth [-w, w] to wgpu's [0, w]: z' = (z + w) / 2.
        out.generated("    gl_Position.z = 0.5 * (gl_Position.z + gl_Position.w);\n");
    }
    out.generated("}\n");
    out
}

// ---------------------------------------------------------------------------
// Linking and compiling.

fn link(v: &Scan, f: &Scan) -> Result<Link, Error> {
    let mut varyings: Vec<Varying> = Vec::new();
    let mut interp = HashMap::new();
    // Vertex outputs, in declaration order, then built-in varyings.
    let builtin = |s: &Scan| -> Vec<InOut> {
        s.gl_varyings
            .iter()
            .map(|&(g, at)| InOut {
                name: GL_VARYINGS[g].2.to_string(),
                ty: "vec4".into(),
                interp: Interp::Default,
                at,
                location: None,
            })
            .collect()
    };
    let outputs: Vec<InOut> = v.outputs.iter().cloned().chain(builtin(v)).collect();
    let inputs: Vec<InOut> = f.inputs.iter().cloned().chain(builtin(f)).collect();
    for (location, out) in outputs.iter().enumerate() {
        if outputs[..location].iter().any(|o| o.name == out.name) {
            return Err(Error::at(v.source, out.at, format!("`{}` is declared twice", out.name)));
        }
        let input = inputs.iter().find(|i| i.name == out.name);
        let mut mode = out.interp;
        if let Some(input) = input {
            // The fragment shader's declaration disagrees with the vertex shader's.
            let mismatch = |here: &str, there: &str| {
                let (line, col, _) = lex::line_col(&v.source.text, out.at);
                let path = v.source.path.display();
                let message = format!(
                    "varying `{}` is `{here}` here but `{there}` in the vertex shader ({path}:{line}:{col})",
                    input.name
                );
                Error::at(f.source, input.at, message)
            };
            if input.ty != out.ty {
                return Err(mismatch(&input.ty, &out.ty));
            }
            mode = match (out.interp, input.interp) {
                (a, Interp::Default) => a,
                (Interp::Default, b) => b,
                (a, b) if a == b => a,
                (a, b) => return Err(mismatch(interp_word(b).trim(), interp_word(a).trim())),
            };
        }
        if is_integer(&out.ty) {
            mode = Interp::Flat;
        }
        interp.insert(out.name.clone(), mode);
        varyings.push(Varying {
            name: out.name.clone(),
            ty: out.ty.clone(),
            location: location as u32,
            flat: mode == Interp::Flat,
            noperspective: mode == Interp::NoPerspective,
            used_by_fragment: input.is_some(),
        });
    }
    for input in &inputs {
        if !outputs.iter().any(|o| o.name == input.name) {
            let shown = match GL_VARYINGS.iter().find(|g| g.2 == input.name) {
                Some(g) => g.1.to_string(),
                None => input.name.clone(),
            };
            let written = match GL_VARYINGS.iter().find(|g| g.2 == input.name) {
                Some(g) => format!("the vertex shader ({}) never writes `{}`", v.source.path.display(), g.0),
                None => format!("the vertex shader ({}) has no output of that name", v.source.path.display()),
            };
            return Err(Error::at(f.source, input.at, format!("fragment input `{shown}` is not linked: {written}")));
        }
    }
    Ok(Link { varyings, interp })
}

/// Compiles and validates one stage's generated text.
fn compile(s: &Scan, out: &Out) -> Result<Stage, Error> {
    let mut frontend = naga::front::glsl::Frontend::default();
    let options = naga::front::glsl::Options::from(s.stage);
    let module = frontend.parse(&options, &out.text).map_err(|errors| {
        let mut errors = errors.errors;
        errors.sort_by_key(|e| e.meta.to_range().map_or(usize::MAX, |r| r.start));
        match errors.first() {
            Some(e) => located(s, out, e.meta.to_range().map(|r| r.start), explain_parse(&e.kind)),
            None => Error::without_location(&s.source.path, "naga rejected the shader without saying why"),
        }
    })?;
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default());
    let info = validator.validate(&module).map_err(|e| {
        // naga lists the enclosing function first and the offending
        // expressions after it: the last span is the most precise.
        let span = e.spans().filter_map(|(span, _)| span.to_range()).map(|r| r.start).last();
        let mut message = e.as_inner().to_string();
        let mut source = std::error::Error::source(e.as_inner());
        while let Some(inner) = source {
            message.push_str(": ");
            message.push_str(&inner.to_string());
            source = inner.source();
        }
        located(s, out, span, explain_validation(&message))
    })?;
    Ok(Stage { module, info, glsl: out.text.clone() })
}

/// A naga parse error in words a glman user knows.
fn explain_parse(kind: &naga::front::glsl::ErrorKind) -> String {
    use naga::front::glsl::ErrorKind;
    match kind {
        ErrorKind::UnknownVariable(name) if name.starts_with("gl_") => {
            format!("unknown variable `{name}` (not a built-in shadelab provides)")
        }
        ErrorKind::UnknownVariable(name) => format!("unknown variable `{name}`"),
        ErrorKind::UnknownType(name) => format!("unknown type `{name}`"),
        ErrorKind::UnknownField(name) => format!("unknown field `{name}`"),
        ErrorKind::VariableAlreadyDeclared(name) => format!("`{name}` is already declared"),
        ErrorKind::NotImplemented(what) => format!("not supported by naga's GLSL front end: {what}"),
        ErrorKind::SemanticError(message) if message.starts_with("Unknown function '") => {
            let name = message.trim_start_matches("Unknown function '").trim_end_matches('\'');
            match BUILTIN_SIGNATURES.iter().find(|(n, _)| *n == name) {
                Some((_, signature)) => {
                    format!("no form of the built-in `{name}` takes these arguments: it is `{signature}`")
                }
                None => format!(
                    "unknown function `{name}`, or no form of it takes these arguments (check their number and types)"
                ),
            }
        }
        ErrorKind::InvalidToken(found, expected) => {
            use naga::front::glsl::ExpectedToken;
            let expected: Vec<String> = expected
                .iter()
                .map(|e| match e {
                    ExpectedToken::Token(t) => token_text(t),
                    ExpectedToken::TypeName => "a type".into(),
                    ExpectedToken::Identifier => "a name".into(),
                    ExpectedToken::IntLiteral => "an integer".into(),
                    ExpectedToken::FloatLiteral => "a number".into(),
                    ExpectedToken::BoolLiteral => "`true` or `false`".into(),
                    ExpectedToken::Eof => "the end of the file".into(),
                })
                .collect();
            let missing_semicolon = expected.iter().any(|e| e == "`;`");
            let hint =
                if missing_semicolon { " (is a `;` missing at the end of the statement before it?)" } else { "" };
            format!("expected {}, found {}{hint}", expected.join(" or "), token_text(found))
        }
        other => other.to_string(),
    }
}

/// The GLSL built-in functions shaders call most, as a message shows them
/// when a call matches none of their forms.
const BUILTIN_SIGNATURES: &[(&str, &str)] = &[
    ("reflect", "reflect(I, N), I and N of one vector type"),
    ("refract", "refract(I, N, eta), I and N of one vector type, eta a float"),
    ("dot", "dot(x, y), x and y of one type"),
    ("cross", "cross(x, y), both vec3"),
    ("normalize", "normalize(x)"),
    ("length", "length(x)"),
    ("distance", "distance(p0, p1)"),
    ("max", "max(x, y), y of x's type or a float"),
    ("min", "min(x, y), y of x's type or a float"),
    ("clamp", "clamp(x, minVal, maxVal)"),
    ("mix", "mix(x, y, a), x and y of one type"),
    ("step", "step(edge, x)"),
    ("smoothstep", "smoothstep(edge0, edge1, x)"),
    ("pow", "pow(x, y), x and y of one type"),
    ("mod", "mod(x, y)"),
    (
        "texture",
        "texture(sampler, coordinate): a vec2 for a sampler2D, a vec3 for a sampler3D or samplerCube \
                 (texture2D, texture3D and textureCube read as texture)",
    ),
];

/// A GLSL token as a message names it: punctuation quoted, a name quoted,
/// the others by kind.
fn token_text(token: &naga::front::glsl::TokenValue) -> String {
    use naga::front::glsl::TokenValue as T;
    let punctuation = match token {
        T::Identifier(name) => return format!("`{name}`"),
        T::FloatConstant(_) | T::IntConstant(_) => return "a number".into(),
        T::BoolConstant(b) => return format!("`{b}`"),
        T::TypeName(_) => return "a type name".into(),
        T::Assign => "=",
        T::Comma => ",",
        T::Semicolon => ";",
        T::Colon => ":",
        T::Dot => ".",
        T::LeftBrace => "{",
        T::RightBrace => "}",
        T::LeftParen => "(",
        T::RightParen => ")",
        T::LeftBracket => "[",
        T::RightBracket => "]",
        T::LeftAngle => "<",
        T::RightAngle => ">",
        T::Plus => "+",
        T::Dash => "-",
        T::Star => "*",
        T::Slash => "/",
        T::Question => "?",
        other => return format!("`{}`", format!("{other:?}").to_lowercase()),
    };
    format!("`{punctuation}`")
}

/// A naga validation message, with the plain words for the common cases
/// first (naga's own text, which names IR handles, follows).
fn explain_validation(message: &str) -> String {
    let plain = if message.contains("doesn't match the type stored in") {
        Some(
            "type mismatch: the value assigned has a different type than the variable (GLSL does not convert vectors implicitly)",
        )
    } else if message.contains("Argument") && message.contains("type") {
        Some("an argument has the wrong type for this function")
    } else if message.contains("NonHostShareable") || message.contains("host-shareable") {
        Some("this type cannot be stored in a uniform block")
    } else {
        None
    };
    match plain {
        Some(plain) => format!("{plain} (naga: {message})"),
        None => format!("naga validation: {message}"),
    }
}

/// An error at output byte `at`, mapped back to the user's file: a byte of
/// generated text maps to the nearest user byte on its output line.
fn located(s: &Scan, out: &Out, at: Option<usize>, message: String) -> Error {
    let origin = at.and_then(|at| {
        let at = at.min(out.origin.len().saturating_sub(1));
        let line_start = out.text[..at].rfind('\n').map_or(0, |p| p + 1);
        let line_end = out.text[at..].find('\n').map_or(out.text.len(), |p| at + p);
        out.origin[at]
            .or_else(|| out.origin[line_start..at].iter().rev().find_map(|o| *o))
            .or_else(|| out.origin[at..line_end].iter().find_map(|o| *o))
    });
    match origin {
        Some(offset) => Error::at(s.source, offset, message),
        None => match s.main_at {
            // Generated code (the prelude or the entry point) can only fail
            // when the user's names collide with it.
            Some(main) => Error::at(
                s.source,
                main,
                format!(
                    "{message} (in code shadelab generates; a name of yours may collide with `shadelab_…` or `Shadelab…`)"
                ),
            ),
            None => Error::without_location(&s.source.path, message),
        },
    }
}

/// Translates a pair: scan both, merge the user block, link, rename, emit,
/// compile, reflect.
pub(crate) fn translate(vertex: &Source, fragment: &Source) -> Result<Program, Error> {
    let mut v = scan(vertex, ShaderStage::Vertex)?;
    let mut f = scan(fragment, ShaderStage::Fragment)?;

    // One user block for both stages, vertex declarations first.
    let mut uniforms: Vec<Loose> = Vec::new();
    for (scan, u) in v.uniforms.iter().map(|u| (&v, u)).chain(f.uniforms.iter().map(|u| (&f, u))) {
        match uniforms.iter().find(|x| x.name == u.name) {
            Some(prev) if prev.ty != u.ty || prev.count != u.count => {
                let first = if v.uniforms.iter().any(|x| x.name == u.name && x.at == prev.at) { &v } else { &f };
                let (line, col, _) = lex::line_col(&first.source.text, prev.at);
                return Err(Error::at(
                    scan.source,
                    u.at,
                    format!(
                        "uniform `{}` is `{}` here but `{}` at {}:{line}:{col}",
                        u.name,
                        u.declared(),
                        prev.declared(),
                        first.source.path.display()
                    ),
                ));
            }
            Some(prev) if u.default.is_some() && prev.default.is_some() && prev.default != u.default => {
                return Err(Error::at(
                    scan.source,
                    u.at,
                    format!(
                        "uniform `{}` has another initializer in the other shader; OpenGL cannot link that",
                        u.name
                    ),
                ));
            }
            Some(_) => {}
            None => uniforms.push(u.clone()),
        }
    }
    let mut textures: Vec<(Tex, u32, u32)> = Vec::new();
    for t in v.textures.iter().chain(f.textures.iter()) {
        if let Some((prev, _, _)) = textures.iter().find(|(x, _, _)| x.name == t.name) {
            if prev.kind != t.kind {
                let source =
                    if f.textures.iter().any(|x| x.at == t.at && x.name == t.name) { fragment } else { vertex };
                return Err(Error::at(
                    source,
                    t.at,
                    format!("sampler `{}` is declared with two different types", t.name),
                ));
            }
            continue;
        }
        let n = textures.len() as u32;
        textures.push((t.clone(), FIRST_TEXTURE_BINDING + 2 * n, FIRST_TEXTURE_BINDING + 2 * n + 1));
    }
    let user_names: HashSet<String> =
        uniforms.iter().map(|u| u.name.clone()).chain(textures.iter().map(|(t, _, _)| t.name.clone())).collect();
    let bool_uniforms = uniforms.iter().filter(|u| u.ty == UniformType::Bool).map(|u| u.name.clone()).collect();
    let shared = Shared { uniforms, textures, user_names, bool_uniforms };

    rename(&mut v, &shared)?;
    rename(&mut f, &shared)?;
    if f.uses_frag_color
        && let Some(out) = f.outputs.first()
    {
        return Err(Error::at(
            fragment,
            out.at,
            format!("`{}` and gl_FragColor/gl_FragData[0] would both be output 0: use one of them", out.name),
        ));
    }
    let link = link(&v, &f)?;

    let vout = emit(&v, &shared, &link);
    let fout = emit(&f, &shared, &link);
    let vstage = compile(&v, &vout)?;
    let fstage = compile(&f, &fout)?;

    // Reflection, from naga's modules where naga knows best.
    let mut attributes: Vec<Attribute> = Vec::new();
    if let Some(ep) = vstage.module.entry_points.first() {
        for arg in &ep.function.arguments {
            if let Some(naga::Binding::Location { location, .. }) = arg.binding
                && let Some(kind) = AttributeKind::ALL.into_iter().find(|k| k.location() == location)
            {
                attributes.push(Attribute { kind, location });
            }
        }
    }
    attributes.sort_by_key(|a| a.location);
    let (fields, uniform_block_size) = user_block_layout(&vstage.module, &shared.uniforms);
    let uses_state =
        uses_binding(&vstage, crate::state::STATE_BINDING) || uses_binding(&fstage, crate::state::STATE_BINDING);
    let uses_surface =
        uses_binding(&vstage, crate::state::SURFACE_BINDING) || uses_binding(&fstage, crate::state::SURFACE_BINDING);
    let samplers = shared
        .textures
        .iter()
        .map(|(t, texture_binding, sampler_binding)| Sampler {
            name: t.name.clone(),
            kind: t.kind,
            texture_binding: *texture_binding,
            sampler_binding: *sampler_binding,
        })
        .collect();
    let reflection = Reflection {
        attributes,
        uniforms: fields,
        uniform_block_size,
        varyings: link.varyings,
        uses_state,
        uses_surface,
        samplers,
    };
    Ok(Program { vertex: vstage, fragment: fstage, reflection })
}

/// The user block's members with naga's std140 offsets, and its size.
fn user_block_layout(module: &naga::Module, uniforms: &[Loose]) -> (Vec<UniformField>, u32) {
    for (_, var) in module.global_variables.iter() {
        if var.binding == Some(naga::ResourceBinding { group: 0, binding: crate::state::USER_BINDING })
            && let naga::TypeInner::Struct { members, span } = &module.types[var.ty].inner
        {
            let fields = uniforms
                .iter()
                .zip(members)
                .map(|(u, m)| UniformField {
                    name: u.name.clone(),
                    ty: u.ty,
                    count: u.count,
                    offset: m.offset,
                    default: u.default.clone(),
                })
                .collect();
            // std140 rounds a block's size up to a multiple of 16 (a vec4).
            return (fields, span.next_multiple_of(16));
        }
    }
    (Vec::new(), 0)
}

/// Whether the stage's entry point reads the global at `binding` of group 0.
fn uses_binding(stage: &Stage, binding: u32) -> bool {
    let Some(index) = stage.module.entry_points.iter().position(|_| true) else {
        return false;
    };
    let info = stage.info.get_entry_point(index);
    stage.module.global_variables.iter().any(|(handle, var)| {
        var.binding == Some(naga::ResourceBinding { group: 0, binding }) && !info[handle].is_empty()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAG: &str = "#version 330\nin vec4 vC;\nout vec4 c;\nvoid main() { c = vC; }\n";

    fn pair(vertex: &str, fragment: &str) -> Result<Program, Error> {
        translate(&Source::new("t.vert", vertex), &Source::new("t.frag", fragment))
    }

    #[test]
    fn dfdy_is_negated_in_any_expression() {
        let f = "#version 130\nin vec4 vC;\nout vec4 c;\n\
                 void main() { c = vC-dFdy(vC) + 2./dFdy(vC) + dFdy(vC).xxxx; }\n";
        let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
        let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            p.fragment.glsl.contains("c = vC-shadelab_dFdy(vC) + 2./shadelab_dFdy(vC) + shadelab_dFdy(vC).xxxx;"),
            "{}",
            p.fragment.glsl
        );
        let negated = "vec4 shadelab_dFdy(vec4 v) { return -float(shadelab_state.uSupersample) * dFdy(v); }";
        assert!(p.fragment.glsl.contains(negated), "{}", p.fragment.glsl);
    }

    #[test]
    fn a_texture_matrix_is_the_identity() {
        let v = "#version 120\nvoid main() { gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0; \
                 gl_Position = ftransform(); }\n";
        let f = "#version 120\nvoid main() { gl_FragColor = gl_TexCoord[0]; }\n";
        let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
        assert!(p.vertex.glsl.contains("= mat4(1.) * aTexCoord0"), "{}", p.vertex.glsl);
        let bare = v.replace("gl_TextureMatrix[0]", "gl_TextureMatrix");
        let e = pair(&bare, f).unwrap_err().to_string();
        assert!(e.contains("`gl_TextureMatrix` is read one unit at a time: `gl_TextureMatrix[0]`"), "{e}");
    }

    #[test]
    fn a_redeclared_built_in_is_refused_by_name() {
        let f = "#version 330\nlayout(origin_upper_left) in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n";
        let v = "#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n";
        let e = pair(v, f).unwrap_err().to_string();
        assert!(e.contains(":2:35: redeclaring the built-in `gl_FragCoord` is not supported"), "{e}");
    }

    #[test]
    fn const_on_a_parameter_is_dropped() {
        let f = "#version 130\nin vec4 vC;\nout vec4 c;\nvec4 twice(const in vec4 x) { return 2. * x; }\n\
                 void main() { c = twice(vC); }\n";
        let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
        let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
        assert!(p.fragment.glsl.contains("vec4 twice( in vec4 x)"), "{}", p.fragment.glsl);
    }

    #[test]
    fn a_uniforms_initializer_of_numbers_is_its_default() {
        let f = "#version 130\nuniform float uKa = 0.5;\nuniform vec3 uC = vec3(1., -.5, 2e-1);\n\
                 uniform bool uOn = true;\nuniform float uK;\nin vec4 vC;\nout vec4 c;\n\
                 void main() { c = vC * uKa + vec4(uC, 1.) * float(uOn) * uK; }\n";
        let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
        let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
        let defaults: Vec<Option<Vec<f32>>> = p.reflection.uniforms.iter().map(|u| u.default.clone()).collect();
        assert_eq!(defaults, [Some(vec![0.5]), Some(vec![1.0, -0.5, 0.2]), Some(vec![1.0]), None]);
        // One number in a constructor fills a vector, or a matrix's diagonal;
        // numbers that make no value of the type are an error.
        let m = fill_initializer(UniformType::Mat3, vec![2.0], true).unwrap();
        assert_eq!(m, [2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0]);
        assert_eq!(fill_initializer(UniformType::Vec3, vec![0.5], true), Some(vec![0.5; 3]));
        assert_eq!(fill_initializer(UniformType::Vec3, vec![0.5], false), None);
        let short = f.replace("vec3(1., -.5, 2e-1)", "vec3(1., .5)");
        let e = pair(v, &short).unwrap_err().to_string();
        assert!(e.contains("uniform `uC` is a vec3, which its initializer does not make"), "{e}");
        // Two stages may not initialize one uniform differently.
        let vk = "#version 130\nuniform float uK = .25;\nout vec4 vC;\nvoid main() { vC = vec4(uK); gl_Position = ftransform(); }\n";
        let fk = "#version 130\nuniform float uK = .75;\nin vec4 vC;\nout vec4 c;\nvoid main() { c = vC * uK; }\n";
        let e = pair(vk, fk).unwrap_err().to_string();
        assert!(e.contains("uniform `uK` has another initializer in the other shader"), "{e}");
        // An initializer that is no list of numbers says what shadelab reads.
        let f = f.replace("= 0.5", "= 0.5 * 2.");
        let e = pair(v, &f).unwrap_err().to_string();
        assert!(e.contains(":2:19: shadelab reads the initializer of uniform `uKa` when it is numbers"), "{e}");
    }

    #[test]
    fn moved_initializers_keep_their_renames() {
        let v = "#version 120\nvarying vec4 vC;\nvec4 A = gl_LightModel.ambient * gl_FrontMaterial.ambient;\n\
                 void main() { vC = A; gl_Position = ftransform(); }\n";
        let p = pair(v, FRAG).unwrap_or_else(|e| panic!("{e}"));
        assert!(p.vertex.glsl.contains(
            "    A = shadelab_state.uLightModelAmbient * shadelab_state.uFrontMaterial.ambient;\n    shadelab_user_main();"
        ));
    }

    #[test]
    fn generated_names_are_reserved() {
        let v = "#version 330\nout vec4 vC;\nvoid shadelab_user_main() {}\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
        let e = pair(v, FRAG).unwrap_err();
        assert_eq!((e.line, e.column), (3, 6), "{e}");
        assert!(e.message.contains("reserved"), "{e}");
    }

    #[test]
    fn a_varying_declared_twice_is_an_error() {
        let v = "#version 330\nout vec4 vC;\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
        let e = pair(v, FRAG).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
        assert!(e.message.contains("declared twice"), "{e}");
    }

    #[test]
    fn defines_with_continuations_are_renamed_inside() {
        let v = "#version 330\nout vec4 vC;\n#define POSITION \\\n    (gl_ModelViewProjectionMatrix * gl_Vertex)\n\
                 void main() { vC = vec4(1.); gl_Position = POSITION; }\n";
        let p = pair(v, FRAG).unwrap_or_else(|e| panic!("{e}"));
        assert!(p.vertex.glsl.contains("(shadelab_state.uModelViewProjectionMatrix * aVertex)"));
        assert_eq!(p.reflection.attributes, [Attribute { kind: AttributeKind::Vertex, location: 0 }]);
    }

    #[test]
    fn integer_varyings_are_flat() {
        let v = "#version 330\nout int vI;\nvoid main() { vI = 1; gl_Position = aVertex; }\n";
        let f = "#version 330\nin int vI;\nout vec4 c;\nvoid main() { c = vec4(float(vI)); }\n";
        let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
        assert!(p.reflection.varyings[0].flat);
        assert!(p.fragment.glsl.contains("layout(location = 0) flat in int vI;"));
    }

    #[test]
    fn builtin_types_are_recognized() {
        for t in ["float", "vec3", "ivec2", "mat4", "mat3x4", "dvec4", "bvec2"] {
            assert!(is_builtin_type(t), "{t}");
        }
        for t in ["vec5", "mat", "sampler2D", "uColor"] {
            assert!(!is_builtin_type(t), "{t}");
        }
    }
}
