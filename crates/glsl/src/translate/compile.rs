//! Compiling and reflecting: a stage's [`MappedText`] in, naga's validated
//! module out as a [`Stage`] (errors placed by [`super::diagnose`]); both
//! stages and the link in, the [`Reflection`] out, read from naga's modules
//! where naga knows best (attribute locations, std140 offsets, which blocks
//! an entry point reads).

use super::diagnose::{explain_parse, explain_validation, located};
use super::edits::{LooseUniform, StageEdits, StageKind};
use super::emit::MappedText;
use super::link::{Linkage, UserInterface};
use crate::{Attribute, AttributeKind, Error, Reflection, Stage, UniformField};

/// Compiles and validates one stage's generated text.
pub(super) fn compile(s: &StageEdits, out: &MappedText) -> Result<Stage, Error> {
    let mut frontend = naga::front::glsl::Frontend::default();
    let stage = match s.stage {
        _ if s.compute => naga::ShaderStage::Compute,
        StageKind::Fragment => naga::ShaderStage::Fragment,
        _ => naga::ShaderStage::Vertex,
    };
    let options = naga::front::glsl::Options::from(stage);
    let module = frontend.parse(&options, &out.text).map_err(|errors| {
        let mut errors = errors.errors;
        errors.sort_by_key(|e| e.meta.to_range().map_or(usize::MAX, |r| r.start));
        match errors.first() {
            Some(e) => located(s, out, e.meta.to_range().map(|r| r.start), explain_parse(&e.kind)),
            None => Error::without_location(&s.source.path, "naga rejected the shader without saying why"),
        }
    })?;
    // Double precision validates here; a renderer whose device lacks
    // SHADER_F64 refuses the program with `Stage::needs_f64`.
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::FLOAT64);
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
    let needs_f64 = uses_f64(&module).then(|| first_double(s));
    Ok(Stage::new(module, info, out.text.clone(), needs_f64, s.source, out.origin.clone()))
}

/// Whether `module` has a double-precision type.
fn uses_f64(module: &naga::Module) -> bool {
    let f64 = |s: &naga::Scalar| s.kind == naga::ScalarKind::Float && s.width == 8;
    module.types.iter().any(|(_, ty)| match &ty.inner {
        naga::TypeInner::Scalar(s) | naga::TypeInner::Vector { scalar: s, .. } => f64(s),
        naga::TypeInner::Matrix { scalar, .. } => f64(scalar),
        _ => false,
    })
}

/// The error for a device without double precision, at the stage's first
/// `double`, `dvec…`, `dmat…` or `lf` literal.
fn first_double(s: &StageEdits) -> Error {
    let is_double = |i: usize| {
        let word = s.text(i);
        let literal = word.ends_with("lf") || word.ends_with("LF");
        match s.tokens[i].kind {
            crate::lex::Kind::Ident => word == "double" || word.starts_with("dvec") || word.starts_with("dmat"),
            crate::lex::Kind::Number => literal,
            _ => false,
        }
    };
    let at = (0..s.tokens.len()).find(|&i| is_double(i));
    let message = "double precision (`double`, `dvec2`–`dvec4`, `dmat…`, `1.0lf`) needs the GPU feature \
                   SHADER_F64 (Vulkan's shaderFloat64), which this adapter does not have";
    match at {
        Some(i) => s.err(i, message),
        None => Error::without_location(&s.source.path, message),
    }
}

/// What the runtime must feed the compiled stages: `attributes` (what the
/// vertex stage reads), and of `stages` the user block (from the first,
/// which every stage declares alike), the blocks any reads and the first
/// use of double precision.
pub(super) fn reflect(
    attributes: Vec<Attribute>,
    stages: &[&Stage],
    interface: &UserInterface,
    linkage: Linkage,
) -> Reflection {
    let (uniforms, uniform_block_size) = user_block_layout(&stages[0].module, &interface.uniforms);
    let reads = |binding| stages.iter().any(|s| uses_binding(s, binding));
    Reflection {
        attributes,
        uniforms,
        uniform_block_size,
        varyings: linkage.varyings,
        uses_state: reads(crate::state::STATE_BINDING),
        uses_surface: reads(crate::state::SURFACE_BINDING),
        samplers: interface.samplers.clone(),
        // The stage that writes a `double` names it (the others may only
        // share the user block that holds one).
        needs_f64: stages.iter().filter_map(|s| s.needs_f64.as_ref()).min_by_key(|e| e.line == 0).cloned(),
    }
}

/// Compiles text the translator generated whole (no user code), for a
/// vertex stage; an error is the translator's, reported against `s`.
pub(super) fn compile_generated(s: &StageEdits, text: String) -> Result<Stage, Error> {
    let fail = |what: String| Error::without_location(&s.source.path, format!("shadelab's generated stage: {what}"));
    let mut frontend = naga::front::glsl::Frontend::default();
    let options = naga::front::glsl::Options::from(naga::ShaderStage::Vertex);
    let module = frontend.parse(&options, &text).map_err(|e| fail(format!("{e:?}")))?;
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::FLOAT64);
    let info = validator.validate(&module).map_err(|e| fail(e.as_inner().to_string()))?;
    let origin = vec![None; text.len()];
    Ok(Stage::new(module, info, text, None, s.source, origin))
}

/// The vertex inputs of the entry point, by location.
pub(super) fn attributes(vertex: &Stage) -> Vec<Attribute> {
    let mut attributes: Vec<Attribute> = Vec::new();
    for arg in vertex.module.entry_points.iter().take(1).flat_map(|ep| &ep.function.arguments) {
        if let Some(naga::Binding::Location { location, .. }) = arg.binding
            && let Some(kind) = AttributeKind::ALL.into_iter().find(|k| k.location() == location)
        {
            attributes.push(Attribute { kind, location });
        }
    }
    attributes.sort_by_key(|a| a.location);
    attributes
}

/// The user block's members with naga's std140 offsets, and its size.
fn user_block_layout(module: &naga::Module, uniforms: &[LooseUniform]) -> (Vec<UniformField>, u32) {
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
    if stage.module.entry_points.is_empty() {
        return false;
    }
    let info = stage.info.get_entry_point(0);
    stage.module.global_variables.iter().any(|(handle, var)| {
        var.binding == Some(naga::ResourceBinding { group: 0, binding }) && !info[handle].is_empty()
    })
}
