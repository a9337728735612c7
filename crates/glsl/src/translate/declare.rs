//! Declarations at global scope: one statement's tokens in, its qualifiers,
//! type and declarators read, and the [`StageEdits`] told what it declares —
//! loose uniforms and samplers (their declarations dropped: the generated
//! block and bindings replace them), stage inputs and outputs (replaced by
//! located declarations after linking), and globals (initializers that read
//! uniforms moved into `main`).

use super::edits::{
    Edit, Interpolation, LooseUniform, MovedInitializer, SamplerUniform, StageDeclaration, StageEdits, StageKind,
    StageVariable,
};
use super::names::{GL_STATE, GLMAN_BUILTINS, STATE_MEMBERS, is_qualifier, sampler_kind};
use crate::{AttributeKind, Error, UniformType};

/// The longest uniform array (std140 pads each element to 16 bytes, and a
/// uniform block holds at least 16 KiB).
const MAX_UNIFORM_ARRAY: u32 = 256;

/// The qualifiers a declaration opens with.
struct Qualifiers {
    /// `uniform`, `in`, `out` or `const` (`attribute`/`varying` read as `in`/`out`).
    storage: Option<&'static str>,
    interpolation: Interpolation,
    /// `layout(location = N)`.
    location: Option<u32>,
    /// The tokens inside `layout( … )`, as indices into the statement.
    layout: Option<std::ops::Range<usize>>,
    /// Index (in the statement) of the first token after them.
    end: usize,
}

/// One declarator: `name`, `name[N]`, `name = expr`.
struct Declarator<'t> {
    /// The name's token index.
    name: usize,
    /// The array suffix as written (`[5]`), or empty.
    array: String,
    /// The `=` token and the index in `tokens` where the expression starts.
    init: Option<(usize, usize)>,
    /// The declarator's tokens.
    tokens: &'t [usize],
}

/// A declaration statement `code[k..semi]` (without the `;` at `code[semi]`).
pub(super) fn declaration(s: &mut StageEdits, code: &[usize], k: usize, semi: usize) -> Result<(), Error> {
    let statement = &code[k..semi];
    let qualifiers = qualifiers(s, statement)?;
    let mut q = qualifiers.end;
    if q >= statement.len()
        && matches!(s.stage, StageKind::Geometry | StageKind::TessControl | StageKind::TessEvaluation)
    {
        // `layout(triangles) in;`, `layout(triangle_strip, max_vertices = 3) out;`,
        // `layout(vertices = 16) out;`, `layout(quads, equal_spacing, ccw) in;`
        match s.stage {
            StageKind::Geometry => geometry_layout(s, statement, &qualifiers)?,
            _ => super::tessellation::layout(s, statement, qualifiers.storage, qualifiers.layout.clone())?,
        }
        s.drop_tokens(code, k, semi);
        return Ok(());
    }
    if q >= statement.len() || matches!(s.text(statement[q]), "precision" | "struct") {
        // `precision …`, struct definitions and `layout(…) in;` are naga's.
        return Ok(());
    }
    let type_token = statement[q];
    let ty = declared_type(s, statement, &mut q)?;
    let declarators = declarators(s, &statement[q..], statement[statement.len() - 1])?;
    if declarators.is_empty() {
        return Ok(()); // a bare type is naga's to judge
    }
    // A function prototype: `type name(…);`
    if let [_, open, ..] = declarators[0].tokens
        && s.text(*open) == "("
    {
        let name = s.text(declarators[0].name).to_string();
        if name != "main" {
            s.globals.insert(name);
        }
        return Ok(());
    }
    match qualifiers.storage {
        Some("uniform") => {
            for d in &declarators {
                uniform(s, d, &ty, type_token)?;
            }
            s.drop_tokens(code, k, semi);
        }
        Some(storage @ ("in" | "out")) => {
            let variables = stage_variables(s, &declarators, storage, &ty, &qualifiers)?;
            s.edits.insert(code[k], Edit::Declare(StageDeclaration { storage, variables }));
            s.drop_tokens(code, k + 1, semi);
        }
        storage => globals(s, &declarators, &ty, statement, qualifiers.end, storage == Some("const"))?,
    }
    Ok(())
}

/// Reads the qualifiers at the start of a statement.
fn qualifiers(s: &StageEdits, statement: &[usize]) -> Result<Qualifiers, Error> {
    let mut found =
        Qualifiers { storage: None, interpolation: Interpolation::Default, location: None, layout: None, end: 0 };
    let mut q = 0;
    while q < statement.len() {
        let word = s.text(statement[q]);
        if word == "layout" {
            if q + 1 < statement.len() && s.text(statement[q + 1]) == "(" {
                let close = s.matching(statement, q + 1)?;
                found.location = layout_location(s, &statement[q + 2..close]);
                found.layout = Some(q + 2..close);
                q = close + 1;
                continue;
            }
            return Err(s.err(statement[q], "expected `(` after `layout`"));
        }
        if !is_qualifier(word) {
            break;
        }
        let vertex = s.stage == StageKind::Vertex;
        match word {
            "flat" => found.interpolation = Interpolation::Flat,
            "smooth" => found.interpolation = Interpolation::Smooth,
            "noperspective" => found.interpolation = Interpolation::NoPerspective,
            "uniform" => found.storage = Some("uniform"),
            "in" => found.storage = Some("in"),
            "out" => found.storage = Some("out"),
            "attribute" if !vertex => {
                return Err(s.err(statement[q], "`attribute` is only allowed in a vertex shader"));
            }
            "attribute" => found.storage = Some("in"),
            "varying" => found.storage = Some(if vertex { "out" } else { "in" }),
            "const" => found.storage = found.storage.or(Some("const")),
            "buffer" | "shared" => {
                return Err(s.err(statement[q], format!("`{word}` variables are not supported in glman-style shaders")));
            }
            _ => {}
        }
        q += 1;
    }
    found.end = q;
    Ok(found)
}

/// The declared type at `statement[*q]`, with an optional array suffix;
/// moves `q` past it.
fn declared_type(s: &StageEdits, statement: &[usize], q: &mut usize) -> Result<String, Error> {
    let type_token = statement[*q];
    let mut ty = s.text(type_token).to_string();
    if s.tokens[type_token].kind != crate::lex::Kind::Ident {
        return Err(s.err(type_token, format!("expected a type, found `{ty}`")));
    }
    *q += 1;
    if *q < statement.len() && s.text(statement[*q]) == "[" {
        let close = s.matching(statement, *q)?;
        ty.push_str(&s.joined(&statement[*q..=close]));
        *q = close + 1;
    }
    Ok(ty)
}

/// The declarators after the type, split at top-level commas. `last` is the
/// statement's last token (where a missing name is reported).
fn declarators<'t>(s: &StageEdits, tokens: &'t [usize], last: usize) -> Result<Vec<Declarator<'t>>, Error> {
    let mut pieces: Vec<&[usize]> = Vec::new();
    let (mut start, mut m) = (0, 0);
    while m < tokens.len() {
        match s.text(tokens[m]) {
            "(" | "[" | "{" => m = s.matching(tokens, m)?,
            "," => {
                pieces.push(&tokens[start..m]);
                start = m + 1;
            }
            _ => {}
        }
        m += 1;
    }
    if start < tokens.len() {
        pieces.push(&tokens[start..]);
    }
    let prototype = pieces.first().is_some_and(|d| d.len() >= 2 && s.text(d[1]) == "(");
    if prototype {
        return Ok(vec![Declarator { name: pieces[0][0], array: String::new(), init: None, tokens: pieces[0] }]);
    }
    pieces.into_iter().map(|d| declarator(s, d, last)).collect()
}

/// One declarator: name, optional `[N]`, optional `= initializer`.
fn declarator<'t>(s: &StageEdits, tokens: &'t [usize], last: usize) -> Result<Declarator<'t>, Error> {
    let Some(&name) = tokens.first() else {
        return Err(s.err(last, "expected a name"));
    };
    if s.tokens[name].kind != crate::lex::Kind::Ident {
        return Err(s.err(name, format!("expected a name, found `{}`", s.text(name))));
    }
    let mut array = String::new();
    let mut j = 1;
    if j < tokens.len() && s.text(tokens[j]) == "[" {
        let close = s.matching(tokens, j)?;
        array = s.joined(&tokens[j..=close]);
        j = close + 1;
    }
    let init = (j < tokens.len() && s.text(tokens[j]) == "=").then(|| (tokens[j], j + 1));
    if init.is_none() && j < tokens.len() {
        return Err(s.err(tokens[j], format!("unexpected `{}` in a declaration", s.text(tokens[j]))));
    }
    Ok(Declarator { name, array, init, tokens })
}

/// A `uniform` declarator: glman's built-ins are dropped (the state block
/// has them), samplers noted, the rest members of the user block.
fn uniform(s: &mut StageEdits, d: &Declarator, ty: &str, type_token: usize) -> Result<(), Error> {
    let name = s.text(d.name).to_string();
    let at = s.tokens[d.name].start;
    if let Some(&(_, builtin_ty)) = GLMAN_BUILTINS.iter().find(|(n, _)| *n == name) {
        if !builtin_ty.is_empty() && builtin_ty != ty {
            let message = format!("`{name}` is glman's built-in {builtin_ty}; it cannot be declared as `{ty}`");
            return Err(s.err(d.name, message));
        }
        return Ok(());
    }
    if let Some(kind) = sampler_kind(ty) {
        if !d.array.is_empty() {
            return Err(s.err(d.name, "arrays of samplers are not supported"));
        }
        s.samplers.push(SamplerUniform { name, kind, at });
        return Ok(());
    }
    if ["sampler", "isampler", "usampler"].iter().any(|p| ty.starts_with(p)) {
        let message = format!("`{ty}` uniforms are not supported (sampler2D, sampler3D and samplerCube are)");
        return Err(s.err(type_token, message));
    }
    let Some(uniform_type) = UniformType::from_glsl(ty) else {
        return Err(s.err(
            type_token,
            format!("uniform `{name}` has type `{ty}`, which a slider cannot feed (float, int, bool, vec2–4, ivec2–4, mat3, mat4, double)"),
        ));
    };
    if ty.contains('[') {
        let element = ty.split('[').next().unwrap_or(ty);
        return Err(s.err(d.name, format!("write the array's length after its name: `uniform {element} {name}[…];`")));
    }
    let count = array_length(s, d, &name, uniform_type)?;
    let default = uniform_default(s, d, &name, uniform_type, count)?;
    s.uniforms.push(LooseUniform { name, ty: uniform_type, count, at, default });
    Ok(())
}

/// The length of a uniform array, a number or a `#define`d one.
fn array_length(s: &StageEdits, d: &Declarator, name: &str, ty: UniformType) -> Result<Option<u32>, Error> {
    if d.array.is_empty() {
        return Ok(None);
    }
    let written = d.array.trim_start_matches('[').trim_end_matches(']').trim();
    match super::preprocess::integer(&s.defines, written) {
        Some(n) if (1..=MAX_UNIFORM_ARRAY as i64).contains(&n) && ty != UniformType::Bool => Ok(Some(n as u32)),
        _ => Err(s.err(
            d.name,
            format!(
                "uniform arrays (`{name}{}`) need a length from 1 to {MAX_UNIFORM_ARRAY} \
                 written as a number, of a type other than bool",
                d.array
            ),
        )),
    }
}

/// A GLSL initializer (`uniform float uKa = 0.5;`) is the value until the
/// GLIB file gives one, as OpenGL sets it at link time.
fn uniform_default(
    s: &StageEdits,
    d: &Declarator,
    name: &str,
    ty: UniformType,
    count: Option<u32>,
) -> Result<Option<Vec<f32>>, Error> {
    let Some((eq, start)) = d.init else {
        return Ok(None);
    };
    if count.is_some() {
        return Err(s.err(eq, format!("give the values of array `{name}` on the GLIB Program line")));
    }
    let Some((numbers, constructed)) = initializer_numbers(s, &d.tokens[start..]) else {
        return Err(s.err(
            eq,
            format!(
                "shadelab reads the initializer of uniform `{name}` when it is numbers \
                 (`= 0.5`, `= vec3(1., .5, 0.)`); give the value on the GLIB Program line instead"
            ),
        ));
    };
    fill_initializer(ty, numbers, constructed)
        .map(Some)
        .ok_or_else(|| s.err(eq, format!("uniform `{name}` is a {ty}, which its initializer does not make")))
}

/// The declarators of an `in` or `out` declaration: attributes checked
/// against those shadelab feeds, varyings and outputs noted for the link.
fn stage_variables(
    s: &mut StageEdits,
    declarators: &[Declarator],
    storage: &'static str,
    ty: &str,
    qualifiers: &Qualifiers,
) -> Result<Vec<(String, String, Interpolation)>, Error> {
    let is_attribute = s.stage == StageKind::Vertex && storage == "in";
    let mut variables = Vec::new();
    for d in declarators {
        let name = s.text(d.name).to_string();
        if name.starts_with("gl_") {
            return Err(s.err(
                d.name,
                format!(
                    "redeclaring the built-in `{name}` is not supported: use it as it is \
                     (gl_FragCoord has OpenGL's origin, the bottom-left pixel)"
                ),
            ));
        }
        if let Some((eq, _)) = d.init {
            let what = if storage == "in" { "input" } else { "output" };
            return Err(s.err(eq, format!("a shader {what} cannot have an initializer")));
        }
        let full_ty = format!("{ty}{}", d.array);
        if is_attribute {
            let Some(kind) = AttributeKind::from_name(&name) else {
                let known: Vec<&str> = AttributeKind::ALL.iter().map(|k| k.name()).collect();
                let message = format!("`{name}` is not an attribute shadelab feeds (it feeds {})", known.join(", "));
                return Err(s.err(d.name, message));
            };
            if !s.declared_attributes.contains(&kind) {
                s.declared_attributes.push(kind);
            }
        } else {
            let at = s.tokens[d.name].start;
            let (interpolation, location) = (qualifiers.interpolation, qualifiers.location);
            let variable = StageVariable { name: name.clone(), ty: full_ty.clone(), interpolation, at, location };
            if storage == "in" { s.inputs.push(variable) } else { s.outputs.push(variable) }
        }
        variables.push((name, full_ty, qualifiers.interpolation));
    }
    Ok(variables)
}

/// Global variables: their names shadow shadelab's, and an initializer is
/// moved into `main` unless the variable is constant.
fn globals(
    s: &mut StageEdits,
    declarators: &[Declarator],
    ty: &str,
    statement: &[usize],
    qualifiers_end: usize,
    mut is_const: bool,
) -> Result<(), Error> {
    // `const vec3 L = vec3( uLightX, … );` is not constant, but drivers
    // (NVIDIA's among them) accept it: treat it as a global initialized
    // before main, and drop the `const`.
    let reads_uniforms = |d: &Declarator| d.init.is_some_and(|(_, first)| reads_uniforms(s, &d.tokens[first..]));
    if is_const && declarators.iter().any(reads_uniforms) {
        is_const = false;
        if let Some(&c) = statement[..qualifiers_end].iter().find(|&&i| s.text(i) == "const") {
            s.edits.insert(c, Edit::Drop);
        }
    }
    for d in declarators {
        let name = s.text(d.name).to_string();
        s.globals.insert(name.clone());
        let Some((eq, first)) = d.init.filter(|_| !is_const) else { continue };
        // Move `= expr` into main: OpenGL runs global initializers before main.
        let Some(&expr_start) = d.tokens.get(first) else {
            return Err(s.err(eq, "expected an initializer after `=`"));
        };
        let expr_end = *d.tokens.last().unwrap_or(&expr_start);
        if s.text(expr_start) == "{" {
            // An initializer list becomes the constructor it means: an
            // assignment in `main` cannot take a list.
            let close = d.tokens[s.matching(d.tokens, first)?];
            s.edits.insert(expr_start, Edit::Text(format!("{ty}{}(", d.array)));
            s.edits.insert(close, Edit::Text(")".into()));
        }
        let name_at = s.tokens[d.name].start;
        s.initializers.push(MovedInitializer { name, name_at, expr: expr_start..expr_end + 1 });
        s.moved.extend(eq..=expr_end);
    }
    Ok(())
}

/// The numbers of a constant initializer, and whether a constructor made
/// them: `0.5`, `-2`, `true`, or `vec3(1., .5, 0.)`; `None` for anything else.
pub(super) fn initializer_numbers(s: &StageEdits, tokens: &[usize]) -> Option<(Vec<f32>, bool)> {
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
pub(super) fn fill_initializer(ty: UniformType, numbers: Vec<f32>, constructed: bool) -> Option<Vec<f32>> {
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
fn reads_uniforms(s: &StageEdits, tokens: &[usize]) -> bool {
    tokens.iter().any(|&i| {
        let w = s.text(i);
        s.uniforms.iter().any(|u| u.name == w)
            || STATE_MEMBERS.contains(&w)
            || GL_STATE.iter().any(|(n, _)| *n == w)
            || w == "gl_LightModel"
    })
}

/// The primitive types a geometry shader's `layout(…) in;` may name.
pub(super) const GEOMETRY_INPUTS: [&str; 5] =
    ["points", "lines", "lines_adjacency", "triangles", "triangles_adjacency"];
/// The primitive types its `layout(…) out;` may name.
pub(super) const GEOMETRY_OUTPUTS: [&str; 3] = ["points", "line_strip", "triangle_strip"];

/// A geometry shader's `layout(…) in;` or `layout(…) out;`: the primitive
/// type and `max_vertices` noted in `s.geometry` (GLSL 4.60 §4.4.1.2 and
/// §4.4.2.2).
fn geometry_layout(s: &mut StageEdits, statement: &[usize], qualifiers: &Qualifiers) -> Result<(), Error> {
    let (Some(storage), Some(inner)) = (qualifiers.storage, qualifiers.layout.clone()) else {
        return Err(s.err(statement[0], "expected `layout(…) in;` or `layout(…) out;`"));
    };
    let inner = &statement[inner];
    let mut m = 0;
    while m < inner.len() {
        let (i, word) = (inner[m], s.text(inner[m]).to_string());
        let value = (inner.get(m + 1).map(|&j| s.text(j)) == Some("=")).then(|| inner.get(m + 2)).flatten();
        let at = s.tokens[i].start;
        match (storage, word.as_str(), value) {
            ("in", w, None) if GEOMETRY_INPUTS.contains(&w) => s.geometry.input = Some((word, at)),
            ("out", w, None) if GEOMETRY_OUTPUTS.contains(&w) => s.geometry.output = Some((word, at)),
            ("out", "max_vertices", Some(&v)) => {
                let n = super::preprocess::integer(&s.defines, s.text(v)).filter(|n| *n >= 1);
                let n = n.ok_or_else(|| s.err(v, "`max_vertices` is a whole number of at least 1"))?;
                s.geometry.max_vertices = Some((u32::try_from(n).unwrap_or(u32::MAX), at));
            }
            ("in", "invocations", Some(_)) => {
                return Err(s.err(i, "instanced geometry shaders (`invocations = N`) are not supported"));
            }
            (_, "stream", _) => return Err(s.err(i, "geometry shader output streams are not supported")),
            (_, ",", None) => {}
            _ => {
                let expected = if storage == "in" { GEOMETRY_INPUTS.join(", ") } else { GEOMETRY_OUTPUTS.join(", ") };
                let message = format!("`{word}` is not a geometry shader {storage}put layout (expected {expected})");
                return Err(s.err(i, message));
            }
        }
        m += if value.is_some() { 3 } else { 1 };
    }
    Ok(())
}

/// `location = N` inside a layout qualifier's parentheses.
fn layout_location(s: &StageEdits, inner: &[usize]) -> Option<u32> {
    let words: Vec<&str> = inner.iter().map(|&i| s.text(i)).collect();
    let p = words.iter().position(|w| *w == "location")?;
    if words.get(p + 1) == Some(&"=") { words.get(p + 2)?.parse().ok() } else { None }
}
