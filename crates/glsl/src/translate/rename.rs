//! The renaming: the second walk, over every name token the scan left alone.
//! A [`StageEdits`] and the [`UserInterface`] in; edits that turn glman's
//! names into the translated program's out, and notes of what the stage
//! uses (attributes, built-in varyings, outputs, derivatives).
//!
//! One function per family of names, tried in order: attributes, built-in
//! varyings, the GL state, outputs and built-in functions, samplers and
//! `bool` uniforms. A name the shader declares itself is left alone.

use super::edits::{Edit, StageEdits, StageKind};
use super::link::UserInterface;
use super::names::{
    FRAG_COLOR, GL_DERIVED, GL_STATE, GL_UNSUPPORTED, GL_VARYINGS, STATE, STATE_MEMBERS, SURFACE, SURFACE_MEMBERS,
    TEXTURE_FUNCTIONS, sampler_kind, sampler_types,
};
use crate::lex::Kind;
use crate::{AttributeKind, Error};

/// What a family made of a token.
enum Renamed {
    /// Not this family's name.
    No,
    /// Renamed; the walk goes on after token `usize`.
    After(usize),
}

/// One name token as the families see it.
struct Name {
    i: usize,
    word: String,
    /// Whether the shader (or the user block) declares it.
    shadowed: bool,
    /// The text of the next significant token.
    next: String,
}

/// Rewrites names in one stage (the edits go into `s.edits`), noting the
/// attributes, outputs and built-in varyings it uses.
pub(super) fn rename(s: &mut StageEdits, interface: &UserInterface) -> Result<(), Error> {
    let mut i = 0;
    while i < s.tokens.len() {
        double_literal(s, i);
        if s.tokens[i].kind != Kind::Ident || s.edits.contains_key(&i) || s.previous_text(i) == Some(".") {
            i += 1; // not a name, already edited, or a member name
            continue;
        }
        let word = s.text(i).to_string();
        let shadowed = s.declares(&word, i) || interface.names.contains(&word);
        let next = s.next_significant(i).map(|j| s.text(j).to_string()).unwrap_or_default();
        let name = Name { i, word, shadowed, next };
        let families = [emulated_builtin, attribute, gl_varying, gl_state, output_or_function, user_uniform];
        let mut after = i;
        for family in families {
            if let Renamed::After(last) = family(s, &name, interface)? {
                after = last;
                break;
            }
        }
        i = after + 1;
    }
    Ok(())
}

/// GLSL 4.00's double literal, `2.0lf` (or `LF`), which naga's reader does
/// not take: written `double(2.0)`.
fn double_literal(s: &mut StageEdits, i: usize) {
    if s.tokens[i].kind != Kind::Number {
        return;
    }
    let text = s.text(i);
    let value = text.strip_suffix("lf").or_else(|| text.strip_suffix("LF"));
    if let Some(value) = value.filter(|v| !v.starts_with("0x") && !v.starts_with("0X")) {
        let double = format!("double({value})");
        s.edits.insert(i, Edit::Text(double));
    }
}

/// Attributes: the `gl_` names become the book's; a vertex shader's use
/// declares them; a fragment shader cannot read one. glman's `Tangent` is
/// an attribute only where the shader declares it so (`attribute vec3
/// Tangent;`): elsewhere the word is the user's own name.
fn attribute(s: &mut StageEdits, n: &Name, _: &UserInterface) -> Result<Renamed, Error> {
    let Some(kind) = AttributeKind::from_name(&n.word) else { return Ok(Renamed::No) };
    if kind == AttributeKind::PoleTangent {
        return Ok(Renamed::No);
    }
    if s.stage == StageKind::Vertex {
        note_attribute(s, kind);
        if n.word.starts_with("gl_") {
            s.edits.insert(n.i, Edit::Text(kind.name().to_string()));
        }
        return Ok(Renamed::After(n.i));
    }
    if (s.stage == StageKind::Geometry || n.word != "gl_Color") && !n.shadowed {
        // The fragment's gl_Color is the interpolated gl_FrontColor (a built-in varying).
        return Err(s.err(
            n.i,
            format!(
                "`{}` is a vertex attribute: a {} shader reads it through a varying set by the vertex shader",
                n.word,
                s.stage_name()
            ),
        ));
    }
    Ok(Renamed::No)
}

/// The built-ins of the stages shadelab emulates ([`super::compute`],
/// [`super::tessellation`]): what a geometry or tessellation shader reads
/// of its input (`gl_in[i]`, the EXT names `gl_PositionIn[i]` and
/// `gl_VerticesIn`, `gl_PrimitiveIDIn`, `gl_TessCoord`, …) and writes
/// (`gl_out[i]`, `gl_TessLevelOuter`, …), and the functions that emit
/// (`EmitVertex`, `EndPrimitive`) become the emulation's private variables
/// and functions, as do `gl_Position` and `gl_VertexID` in a vertex
/// shader run as a compute shader.
fn emulated_builtin(s: &mut StageEdits, n: &Name, _: &UserInterface) -> Result<Renamed, Error> {
    let word = n.word.as_str();
    let text = match s.stage {
        StageKind::Geometry => {
            match word {
                "gl_in" => return per_vertex_array(s, n.i, "shadelab_gl_in"),
                "gl_Position" => "shadelab_Position",
                "gl_PositionIn" => "shadelab_PositionIn",
                "gl_PointSizeIn" => "shadelab_PointSizeIn",
                "gl_VerticesIn" => "shadelab_VerticesIn",
                "gl_PrimitiveIDIn" => "int(shadelab_PrimitiveID)",
                // Written for a fragment shader that reads gl_PrimitiveID, which
                // shadelab's fragment stage does not have: kept, unread.
                "gl_PrimitiveID" => "shadelab_PrimitiveIDOut",
                "EmitVertex" if !n.shadowed => "shadelab_EmitVertex",
                "EndPrimitive" if !n.shadowed => "shadelab_EndPrimitive",
                "gl_Layer" | "gl_ViewportIndex" | "gl_InvocationID" | "EmitStreamVertex" | "EndStreamPrimitive" => {
                    return Err(s.err(
                    n.i,
                    format!("`{word}` is not supported: shadelab's geometry stage draws one layer, one viewport and one stream"),
                ));
                }
                w if w.starts_with("gl_") && w.ends_with("In") => {
                    return Err(s.err(
                    n.i,
                    format!("`{w}` is not supported: pass the value from the vertex shader in an `out` variable of your own"),
                ));
                }
                _ => return Ok(Renamed::No),
            }
        }
        StageKind::TessControl => match word {
            "gl_in" => return per_vertex_array(s, n.i, "shadelab_gl_in"),
            "gl_out" => return per_vertex_array(s, n.i, "shadelab_gl_out"),
            "gl_Position" => "shadelab_Position",
            "gl_InvocationID" => "int(shadelab_InvocationID)",
            "gl_PatchVerticesIn" => "int(shadelab_geometry.patchVertices)",
            "gl_PrimitiveID" => "int(shadelab_PrimitiveID)",
            "gl_TessLevelOuter" => "shadelab_TessLevelOuter",
            "gl_TessLevelInner" => "shadelab_TessLevelInner",
            "barrier" if !n.shadowed && n.next == "(" => {
                let message = "barrier(): shadelab runs a patch's control shader invocations one after another \
                               (gl_InvocationID 0, 1, …), so an invocation sees the outputs of those before it";
                s.warnings.push(s.err(n.i, message));
                "shadelab_barrier"
            }
            _ => return Ok(Renamed::No),
        },
        StageKind::TessEvaluation => match word {
            "gl_in" => return per_vertex_array(s, n.i, "shadelab_gl_in"),
            "gl_Position" if s.compute => "shadelab_Position",
            "gl_TessCoord" => "shadelab_TessCoord",
            "gl_PatchVerticesIn" => "shadelab_PatchVerticesIn",
            "gl_PrimitiveID" => "int(shadelab_PrimitiveID)",
            "gl_TessLevelOuter" => "shadelab_TessLevelOuter",
            "gl_TessLevelInner" => "shadelab_TessLevelInner",
            _ => return Ok(Renamed::No),
        },
        StageKind::Vertex if s.compute => match word {
            "gl_Position" => "shadelab_Position",
            "gl_VertexID" => "int(shadelab_VertexIndex)",
            "gl_InstanceID" => "0",
            _ => return Ok(Renamed::No),
        },
        _ => return Ok(Renamed::No),
    };
    s.edits.insert(n.i, Edit::Text(text.to_string()));
    Ok(Renamed::After(n.i))
}

/// `gl_in[i].gl_Position` (and `.gl_PointSize`; `gl_out[i]` likewise): the
/// element of the emulation's array `array` of the vertices, its member
/// renamed; `gl_in.length()` as it is.
fn per_vertex_array(s: &mut StageEdits, i: usize, array: &str) -> Result<Renamed, Error> {
    let word = s.text(i).to_string();
    s.edits.insert(i, Edit::Text(array.to_string()));
    if s.next_significant(i).is_some_and(|j| s.text(j) == ".") {
        return Ok(Renamed::After(i)); // gl_in.length()
    }
    let open = s.next_significant(i).filter(|&j| s.text(j) == "[");
    let Some(close) = open.and_then(|j| s.closing(j)) else {
        return Err(s.err(i, format!("`{word}` is read one vertex at a time: `{word}[i].gl_Position`")));
    };
    let member = s.next_significant(close).filter(|&j| s.text(j) == ".").and_then(|j| s.next_significant(j));
    match member.map(|m| (m, s.text(m))) {
        Some((m, "gl_Position")) => s.edits.insert(m, Edit::Text("shadelab_Position".to_string())),
        Some((m, "gl_PointSize")) => s.edits.insert(m, Edit::Text("shadelab_PointSize".to_string())),
        Some((m, other)) => {
            return Err(s.err(m, format!("`{word}[i].{other}`: shadelab's {word} has gl_Position and gl_PointSize")));
        }
        None => None,
    };
    Ok(Renamed::After(i))
}

/// Notes that the vertex stage reads an attribute it may not declare.
fn note_attribute(s: &mut StageEdits, kind: AttributeKind) {
    if !s.declared_attributes.contains(&kind) && !s.implicit_attributes.contains(&kind) {
        s.implicit_attributes.push(kind);
    }
}

/// OpenGL's built-in varyings (`gl_FrontColor` → `gl_Color`,
/// `gl_TexCoord[0]`) become generated ones.
fn gl_varying(s: &mut StageEdits, n: &Name, _: &UserInterface) -> Result<Renamed, Error> {
    let vertex = s.stage != StageKind::Fragment;
    let Some(g) = GL_VARYINGS.iter().position(|(v, f, _)| {
        let name = if vertex { v } else { f };
        name.split('[').next() == Some(n.word.as_str())
    }) else {
        return Ok(Renamed::No);
    };
    let (in_vertex, in_fragment, generated) = GL_VARYINGS[g];
    if (if vertex { in_vertex } else { in_fragment }).contains('[') {
        // gl_TexCoord[0]: exactly `[ 0 ]` must follow.
        drop_index_zero(s, n.i, &format!("only `{}[0]` is supported", n.word))?;
    }
    s.edits.insert(n.i, Edit::Text(generated.to_string()));
    if !s.gl_varyings.iter().any(|(x, _)| *x == g) {
        s.gl_varyings.push((g, s.tokens[n.i].start));
    }
    Ok(Renamed::After(n.i))
}

/// Drops the `[ 0 ]` after token `i`, or fails with `message`.
fn drop_index_zero(s: &mut StageEdits, i: usize, message: &str) -> Result<(), Error> {
    let index = s.following(i, 3);
    if index.iter().map(|&j| s.text(j)).ne(["[", "0", "]"]) {
        return Err(s.err(i, message));
    }
    for j in index {
        s.edits.insert(j, Edit::Drop);
    }
    Ok(())
}

/// The state: OpenGL's names and the book's become members of the state
/// block (or the surface block), the derived matrices computed from them.
fn gl_state(s: &mut StageEdits, n: &Name, _: &UserInterface) -> Result<Renamed, Error> {
    let (i, word) = (n.i, n.word.as_str());
    if let Some(&(_, member)) = GL_STATE.iter().find(|(name, _)| *name == word) {
        s.edits.insert(i, Edit::Text(format!("{STATE}.{member}")));
        return Ok(Renamed::After(i));
    }
    if let Some(&(_, function, member)) = GL_DERIVED.iter().find(|(name, _, _)| *name == word) {
        let close = if function.contains('(') { "))" } else { ")" };
        s.edits.insert(i, Edit::Text(format!("{function}({STATE}.{member}{close}")));
        return Ok(Renamed::After(i));
    }
    if (word == "gl_LightModel" || (word == "uLightModel" && !n.shadowed)) && n.next == "." {
        let dot = s.next_significant(i).unwrap_or(i);
        if let Some(member) = s.next_significant(dot).filter(|&m| s.text(m) == "ambient") {
            s.edits.insert(i, Edit::Text(format!("{STATE}.uLightModelAmbient")));
            s.edits.insert(dot, Edit::Drop);
            s.edits.insert(member, Edit::Drop);
            return Ok(Renamed::After(member));
        }
    }
    if word == "gl_LightModel" {
        return Err(s.err(i, "only `gl_LightModel.ambient` is supported"));
    }
    if STATE_MEMBERS.contains(&word) && !n.shadowed {
        s.edits.insert(i, Edit::Text(format!("{STATE}.{word}")));
        return Ok(Renamed::After(i));
    }
    if SURFACE_MEMBERS.contains(&word) && !n.shadowed {
        s.uses_surface = true;
        s.edits.insert(i, Edit::Text(format!("{SURFACE}.{word}")));
        return Ok(Renamed::After(i));
    }
    Ok(Renamed::No)
}

/// Outputs and built-in variables and functions: `gl_FragColor`,
/// `gl_FragData[0]`, `gl_PointSize`, `gl_FragCoord`, the derivatives,
/// `ftransform()`, the texture functions of GLSL ≤ 1.20, and the
/// compatibility names shadelab refuses.
fn output_or_function(s: &mut StageEdits, n: &Name, _: &UserInterface) -> Result<Renamed, Error> {
    let (i, word) = (n.i, n.word.as_str());
    let fragment = s.stage == StageKind::Fragment;
    let text = |t: &str| Edit::Text(t.to_string());
    match word {
        "gl_FragColor" if fragment => {
            s.uses_frag_color = true;
            s.edits.insert(i, text(FRAG_COLOR));
        }
        "gl_FragData" if fragment => {
            drop_index_zero(s, i, "only `gl_FragData[0]` is supported (one colour target)")?;
            s.uses_frag_color = true;
            s.edits.insert(i, text(FRAG_COLOR));
        }
        // Only points have a size; shadelab draws triangles, where OpenGL
        // ignores it (and WGSL has no point size): a private variable.
        "gl_PointSize" => {
            s.uses_point_size = true;
            s.edits.insert(i, text("shadelab_PointSize"));
        }
        // Window coordinates: OpenGL's origin is the bottom-left pixel and y
        // runs up; wgpu's is the top-left and y runs down. gl_FragCoord reads
        // OpenGL's, and a derivative along y has OpenGL's sign.
        "gl_FragCoord" if fragment => {
            s.uses_frag_coord = true;
            s.edits.insert(i, text("shadelab_FragCoord()"));
        }
        "dFdx" | "dFdxFine" | "dFdxCoarse" | "dFdy" | "dFdyFine" | "dFdyCoarse" | "fwidth"
            if !n.shadowed && n.next == "(" && fragment =>
        {
            let function = match word {
                "fwidth" => "fwidth",
                w if w.starts_with("dFdx") => "dFdx",
                _ => "dFdy",
            };
            s.uses_derivatives.insert(function);
            s.edits.insert(i, Edit::Text(format!("shadelab_{function}")));
        }
        // naga takes no `const` on a parameter; it changes nothing there.
        "const" if matches!(n.next.as_str(), "in" | "out" | "inout") => {
            s.edits.insert(i, Edit::Drop);
        }
        "gl_MaxLights" => {
            s.edits.insert(i, Edit::Text(crate::state::MAX_LIGHTS.to_string()));
        }
        "gl_VertexID" => {
            s.edits.insert(i, text("int(gl_VertexIndex)"));
        }
        "gl_InstanceID" => {
            s.edits.insert(i, text("int(gl_InstanceIndex)"));
        }
        "ftransform" if !fragment => return ftransform(s, i),
        "texture" | "texture1D" | "texture2D" | "texture3D" | "textureCube"
            if !fragment && !n.shadowed && n.next == "(" =>
        {
            return vertex_texture(s, i);
        }
        w if w.starts_with("gl_TextureMatrix") => return texture_matrix(s, i),
        w if !n.shadowed && n.next == "(" && TEXTURE_FUNCTIONS.iter().any(|(old, _)| *old == w) => {
            let new = TEXTURE_FUNCTIONS.iter().find(|(old, _)| *old == w).map_or("texture", |(_, new)| new);
            s.edits.insert(i, text(new));
        }
        _ => return refused(s, n).map(|()| Renamed::No),
    }
    Ok(Renamed::After(i))
}

/// `ftransform()`: the fixed-function transform of `gl_Vertex`.
fn ftransform(s: &mut StageEdits, i: usize) -> Result<Renamed, Error> {
    let call = s.following(i, 2);
    if call.iter().map(|&j| s.text(j)).ne(["(", ")"]) {
        return Err(s.err(i, "`ftransform` takes no arguments: `ftransform()`"));
    }
    note_attribute(s, AttributeKind::Vertex);
    s.edits.insert(i, Edit::Text(format!("({STATE}.uModelViewProjectionMatrix * aVertex)")));
    for j in call {
        s.edits.insert(j, Edit::Drop);
    }
    Ok(Renamed::After(i))
}

/// A texture lookup in a vertex shader (displacement mapping): OpenGL
/// samples the base level there, as no derivatives exist (GLSL 4.60
/// §8.9.1), so it becomes `textureLod(…, 0.)`, which every backend takes.
fn vertex_texture(s: &mut StageEdits, i: usize) -> Result<Renamed, Error> {
    let open = s.next_significant(i).unwrap_or(i);
    let Some(close) = s.closing(open) else {
        return Err(s.err(open, "`(` is never closed"));
    };
    s.edits.insert(i, Edit::Text("textureLod".to_string()));
    s.edits.insert(close, Edit::Text(", 0.)".to_string()));
    Ok(Renamed::After(i))
}

/// GLIB has no command for texture matrices, so each keeps OpenGL's initial
/// value, the identity (and so do its inverse and transpose).
fn texture_matrix(s: &mut StageEdits, i: usize) -> Result<Renamed, Error> {
    let index = s.following(i, 3);
    let texts: Vec<&str> = index.iter().map(|&j| s.text(j)).collect();
    if !matches!(texts.as_slice(), ["[", unit, "]"] if unit.parse::<u32>().is_ok()) {
        let word = s.text(i);
        return Err(s.err(i, format!("`{word}` is read one unit at a time: `{word}[0]`")));
    }
    s.edits.insert(i, Edit::Text("mat4(1.)".to_string()));
    for j in index {
        s.edits.insert(j, Edit::Drop);
    }
    Ok(Renamed::After(i))
}

/// The names shadelab refuses, each with what to do instead: a sampler
/// parameter, shadow samplers, and compatibility state it has no data for.
fn refused(s: &StageEdits, n: &Name) -> Result<(), Error> {
    let word = n.word.as_str();
    let is_parameter_type = sampler_kind(word).is_some()
        && s.next_significant(n.i).is_some_and(|j| s.tokens[j].kind == Kind::Ident)
        && !matches!(s.previous_text(n.i), Some("uniform" | "lowp" | "mediump" | "highp"));
    if is_parameter_type {
        return Err(s.err(
            n.i,
            format!(
                "a `{word}` can only be a uniform: shadelab splits each sampler uniform into a texture and a \
                 sampler, so a function cannot take one as a parameter; read the uniform in the function"
            ),
        ));
    }
    if matches!(word, "shadow2D" | "shadow2DProj" | "shadow1D") {
        return Err(s.err(n.i, format!("`{word}` (shadow samplers) is not supported")));
    }
    if let Some((_, _, hint)) =
        GL_UNSUPPORTED.iter().find(|(name, prefix, _)| word == *name || (*prefix && word.starts_with(name)))
        && word.starts_with("gl_")
    {
        return Err(s.err(n.i, format!("the compatibility built-in `{word}` is not supported: {hint}")));
    }
    Ok(())
}

/// The user's samplers become `sampler2D(texture, sampler)`, and `bool`
/// uniforms a comparison of the int the block holds.
fn user_uniform(s: &mut StageEdits, n: &Name, interface: &UserInterface) -> Result<Renamed, Error> {
    if s.globals.contains(&n.word) {
        return Ok(Renamed::No);
    }
    let word = &n.word;
    if let Some(sampler) = interface.samplers.iter().find(|t| t.name == *word) {
        let (combined, _) = sampler_types(sampler.kind);
        let text = format!("{combined}({word}_shadelab_texture, {word}_shadelab_sampler)");
        s.edits.insert(n.i, Edit::Text(text));
    } else if interface.bool_uniforms.contains(word) {
        s.edits.insert(n.i, Edit::Text(format!("({word}_shadelab_bool != 0)")));
    } else {
        return Ok(Renamed::No);
    }
    Ok(Renamed::After(n.i))
}
