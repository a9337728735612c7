//! Linking, as OpenGL links a program: both stages' [`StageEdits`] in; out,
//! the [`UserInterface`] they share (one user block, one binding pair per
//! sampler) and the [`Linkage`] of vertex outputs to fragment inputs by
//! name, with one location and one interpolation each.

use std::collections::{HashMap, HashSet};

use super::edits::{Interpolation, LooseUniform, StageEdits, StageVariable};
use super::names::{FIRST_TEXTURE_BINDING, GL_VARYINGS};
use crate::{Error, Sampler, UniformType, Varying};

/// What both stages share after the scans: the user block and the samplers.
pub(super) struct UserInterface {
    /// The user block's members, vertex declarations first.
    pub uniforms: Vec<LooseUniform>,
    /// Each sampler uniform with its texture and sampler bindings.
    pub samplers: Vec<Sampler>,
    /// Every uniform and sampler name (they shadow shadelab's names).
    pub names: HashSet<String>,
    /// The `bool` uniforms (read as `(name_shadelab_bool != 0)`).
    pub bool_uniforms: HashSet<String>,
}

impl UserInterface {
    /// One user block and one set of samplers for all stages, in stage
    /// order (vertex declarations first); a name two declare must agree.
    pub(super) fn merge(stages: &[&StageEdits]) -> Result<UserInterface, Error> {
        let uniforms = merge_uniforms(stages)?;
        let samplers = merge_samplers(stages)?;
        let names = uniforms.iter().map(|u| u.name.clone()).chain(samplers.iter().map(|t| t.name.clone())).collect();
        let bool_uniforms = uniforms.iter().filter(|u| u.ty == UniformType::Bool).map(|u| u.name.clone()).collect();
        Ok(UserInterface { uniforms, samplers, names, bool_uniforms })
    }
}

fn merge_uniforms(stages: &[&StageEdits]) -> Result<Vec<LooseUniform>, Error> {
    let mut uniforms: Vec<LooseUniform> = Vec::new();
    for (stage, u) in stages.iter().flat_map(|s| s.uniforms.iter().map(move |u| (*s, u))) {
        match uniforms.iter().find(|x| x.name == u.name) {
            Some(prev) if prev.ty != u.ty || prev.count != u.count => {
                let declares = |s: &&&StageEdits| s.uniforms.iter().any(|x| x.name == u.name && x.at == prev.at);
                let first = stages.iter().find(declares).copied().unwrap_or(stage);
                let (path, line, col) = first.source.place(prev.at);
                let message = format!(
                    "uniform `{}` is `{}` here but `{}` at {}:{line}:{col}",
                    u.name,
                    u.declared(),
                    prev.declared(),
                    path.display()
                );
                return Err(Error::at(stage.source, u.at, message));
            }
            Some(prev) if u.default.is_some() && prev.default.is_some() && prev.default != u.default => {
                let message = format!(
                    "uniform `{}` has another initializer in the other shader; OpenGL cannot link that",
                    u.name
                );
                return Err(Error::at(stage.source, u.at, message));
            }
            Some(_) => {}
            None => uniforms.push(u.clone()),
        }
    }
    Ok(uniforms)
}

fn merge_samplers(stages: &[&StageEdits]) -> Result<Vec<Sampler>, Error> {
    let mut samplers: Vec<Sampler> = Vec::new();
    for (stage, t) in stages.iter().flat_map(|s| s.samplers.iter().map(move |t| (*s, t))) {
        match samplers.iter().find(|x| x.name == t.name) {
            Some(prev) if prev.kind != t.kind => {
                let message = format!("sampler `{}` is declared with two different types", t.name);
                return Err(Error::at(stage.source, t.at, message));
            }
            Some(_) => {}
            None => {
                let texture_binding = FIRST_TEXTURE_BINDING + 2 * samplers.len() as u32;
                let sampler_binding = texture_binding + 1;
                samplers.push(Sampler { name: t.name.clone(), kind: t.kind, texture_binding, sampler_binding });
            }
        }
    }
    Ok(samplers)
}

/// The link: each varying's location and interpolation.
#[derive(Default)]
pub(super) struct Linkage {
    pub varyings: Vec<Varying>,
    pub interpolation: HashMap<String, Interpolation>,
}

/// The built-in varyings a stage uses, as the variables they become.
fn builtin_varyings<'s>(s: &'s StageEdits) -> impl Iterator<Item = StageVariable> + 's {
    s.gl_varyings.iter().map(|&(g, at)| StageVariable {
        name: GL_VARYINGS[g].2.to_string(),
        ty: "vec4".into(),
        interpolation: Interpolation::Default,
        at,
        location: None,
    })
}

/// What OpenGL's linker lets pass that a located pipeline would not, made
/// explicit in the fragment stage: an input no vertex output feeds and the
/// shader never reads, and a user output beside `gl_FragColor` it never
/// writes, are left out (GLSL 4.60 §4.3.4: only statically used inputs
/// must be linked; §7.1.7: a shader may not statically assign both); an
/// input the shader writes to is read into a global of its name.
pub(super) fn settle(v: &StageEdits, f: &mut StageEdits) {
    let fed = |name: &str| v.outputs.iter().any(|o| o.name == name);
    let unlinked_unread: Vec<String> =
        f.inputs.iter().filter(|i| !fed(&i.name) && !f.mentions(&i.name)).map(|i| i.name.clone()).collect();
    let unwritten: Vec<String> = match f.uses_frag_color {
        true => f.outputs.iter().filter(|o| !f.mentions(&o.name)).map(|o| o.name.clone()).collect(),
        false => Vec::new(),
    };
    f.inputs.retain(|i| !unlinked_unread.contains(&i.name));
    f.outputs.retain(|o| !unwritten.contains(&o.name));
    f.unused.extend(unlinked_unread.into_iter().chain(unwritten));
    let written: Vec<(String, usize)> = (f.inputs.iter())
        .filter(|i| matrix_shape(&i.ty).is_none())
        .filter_map(|i| first_write(f, &i.name).map(|at| (i.name.clone(), at)))
        .collect();
    for (name, at) in written {
        let message = format!(
            "`{name}` is an input of the fragment shader, which GLSL does not let a shader assign; it reads as a \
             variable that starts with the input's value, as NVIDIA's driver does"
        );
        f.warnings.push(f.err(at, message));
        f.written_inputs.insert(name);
    }
}

/// The first token where the stage assigns to `name` (or a component or
/// element of it), or increments or decrements it.
fn first_write(s: &StageEdits, name: &str) -> Option<usize> {
    const ASSIGNMENTS: [&str; 13] = ["=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "^=", "|=", "++", "--"];
    (0..s.tokens.len()).find(|&i| {
        if s.tokens[i].kind != crate::lex::Kind::Ident || s.edits.contains_key(&i) || s.text(i) != name {
            return false;
        }
        if matches!(s.previous_text(i), Some("++" | "--")) {
            return true;
        }
        // Past `.member` and `[index]` selections to the operator.
        let mut j = s.next_significant(i);
        while let Some(k) = j {
            match s.text(k) {
                "." => j = s.next_significant(k).and_then(|m| s.next_significant(m)),
                "[" => j = s.closing(k).and_then(|m| s.next_significant(m)),
                op => return ASSIGNMENTS.contains(&op),
            }
        }
        false
    })
}

/// Links the vertex outputs (in declaration order, then the built-in
/// varyings) to the fragment inputs of the same name.
pub(super) fn link(v: &StageEdits, f: &StageEdits) -> Result<Linkage, Error> {
    if f.uses_frag_color
        && let Some(out) = f.outputs.first()
    {
        let message = format!("`{}` and gl_FragColor/gl_FragData[0] would both be output 0: use one of them", out.name);
        return Err(Error::at(f.source, out.at, message));
    }
    let outputs: Vec<StageVariable> = v.outputs.iter().cloned().chain(builtin_varyings(v)).collect();
    let inputs: Vec<StageVariable> = f.inputs.iter().cloned().chain(builtin_varyings(f)).collect();
    let mut linkage = Linkage { varyings: Vec::new(), interpolation: HashMap::new() };
    let mut location = 0;
    for (k, out) in outputs.iter().enumerate() {
        if outputs[..k].iter().any(|o| o.name == out.name) {
            return Err(Error::at(v.source, out.at, format!("`{}` is declared twice", out.name)));
        }
        let input = inputs.iter().find(|i| i.name == out.name);
        let mut mode = match input {
            Some(input) => agreed_interpolation(v, f, out, input)?,
            None => out.interpolation,
        };
        if is_integer(&out.ty) {
            mode = Interpolation::Flat;
        }
        linkage.interpolation.insert(out.name.clone(), mode);
        linkage.varyings.push(Varying {
            name: out.name.clone(),
            ty: out.ty.clone(),
            location,
            flat: mode == Interpolation::Flat,
            noperspective: mode == Interpolation::NoPerspective,
            used_by_fragment: input.is_some(),
        });
        // A matrix travels as its columns, one location each.
        location += matrix_shape(&out.ty).map_or(1, |(columns, _)| columns);
    }
    if let Some(input) = inputs.iter().find(|i| !outputs.iter().any(|o| o.name == i.name)) {
        return Err(unlinked(v, f, input));
    }
    Ok(linkage)
}

/// The interpolation of a varying both stages declare: their types must
/// match, and their qualifiers, where both give one.
fn agreed_interpolation(
    v: &StageEdits,
    f: &StageEdits,
    out: &StageVariable,
    input: &StageVariable,
) -> Result<Interpolation, Error> {
    let mismatch = |here: &str, there: &str| {
        let (path, line, col) = v.source.place(out.at);
        let message = format!(
            "varying `{}` is `{here}` here but `{there}` in the {} shader ({}:{line}:{col})",
            input.name,
            v.stage_name(),
            path.display()
        );
        Error::at(f.source, input.at, message)
    };
    if input.ty != out.ty {
        return Err(mismatch(&input.ty, &out.ty));
    }
    Ok(match (out.interpolation, input.interpolation) {
        (a, Interpolation::Default) => a,
        (Interpolation::Default, b) => b,
        (a, b) if a == b => a,
        (a, b) => return Err(mismatch(b.qualifier().trim(), a.qualifier().trim())),
    })
}

/// A fragment input no vertex output feeds.
fn unlinked(v: &StageEdits, f: &StageEdits, input: &StageVariable) -> Error {
    let (stage, path) = (v.stage_name(), v.source.path.display());
    let message = match GL_VARYINGS.iter().find(|g| g.2 == input.name) {
        Some(g) => {
            format!("fragment input `{}` is not linked: the {stage} shader ({path}) never writes `{}`", g.1, g.0)
        }
        None => format!(
            "fragment input `{}` is not linked: the {stage} shader ({path}) has no output of that name",
            input.name
        ),
    };
    Error::at(f.source, input.at, message)
}

/// Whether a GLSL type is integer-valued (such varyings must be `flat`).
fn is_integer(ty: &str) -> bool {
    let base = ty.split('[').next().unwrap_or(ty);
    matches!(base, "int" | "uint" | "bool") || base.starts_with("ivec") || base.starts_with("uvec")
}

/// The columns and rows of a matrix type (`mat3`, `mat2x4`), which no
/// stage interface carries whole (WGSL allows only scalars and vectors).
pub(super) fn matrix_shape(ty: &str) -> Option<(u32, u32)> {
    let shape = ty.strip_prefix("mat")?;
    let digit = |s: &str| s.parse::<u32>().ok().filter(|n| (2..=4).contains(n));
    match shape.split_once('x') {
        Some((c, r)) => Some((digit(c)?, digit(r)?)),
        None => digit(shape).map(|n| (n, n)),
    }
}
