//! The translator: glman-style GLSL in, Vulkan-style GLSL 450 out, compiled
//! and validated by naga, with the reflection read back from naga's modules.
//!
//! # Design
//!
//! naga's GLSL front end accepts only Vulkan GLSL 440–460: every uniform in a
//! block with a binding, every stage input and output with a location, no
//! compatibility built-ins, no `attribute`/`varying`, no `texture2D()` call.
//! glman users write desktop GLSL of every version from 110 to 460. The gap
//! is closed by a *token pass*, not by a GLSL parser of our own. The passes,
//! one file each, in the order [`translate`] runs them:
//!
//! 1. [`crate::lex`] splits each file into tokens that cover every byte.
//! 2. [`preprocess`] reads the directives: `#version` is checked, the
//!    conditionals (`#if`, `#ifdef`, …) are evaluated as the driver's
//!    preprocessor would, so that later passes see only the code that is
//!    compiled, and object-like `#define`s are remembered (an array's length
//!    may be one).
//! 3. [`scan`] walks the top level (brace depth 0) and [`declare`] classifies
//!    each declaration: loose `uniform`s (gathered into one std140 block,
//!    `ShadelabUniforms`, binding 1, in declaration order, vertex stage
//!    first), stage inputs and outputs (`in`/`out`/`attribute`/`varying`,
//!    re-declared with locations), global variables with initializers (the
//!    initialization is moved into `main`, as an OpenGL driver runs it before
//!    `main`), function definitions (the user's `main` is renamed so that a
//!    generated `main` can run the initializers before it and the depth
//!    remap after it, whatever `return`s it has). The result is a
//!    [`scan::StageEdits`]: what the stage declares, and the edits planned.
//! 4. [`link`] merges both stages' uniforms and samplers into the
//!    [`link::UserInterface`] they share.
//! 5. [`rename`] rewrites names everywhere else, token by token: the
//!    compatibility names and the book's names of the state
//!    (`gl_ModelViewMatrix`, `uLightSource`, …) become members of the state
//!    block instance `shadelab_state` ([`crate::state::GLSL`]); `gl_Vertex`
//!    becomes the located input `aVertex`; `gl_FragColor` and
//!    `gl_FragData[0]` the located output; `texture2D(` becomes `texture(`;
//!    a `sampler2D` uniform becomes `sampler2D(texture, sampler)`;
//!    `ftransform()` becomes `uModelViewProjectionMatrix * aVertex`.
//! 6. [`link`] links vertex outputs and fragment inputs by name, as OpenGL
//!    links them, and gives them the same locations.
//! 7. [`emit`] writes each stage's Vulkan GLSL, every output byte mapped to
//!    the user byte it came from; [`compile`] has naga parse and validate it
//!    and reads the reflection back; [`diagnose`] words naga's errors for a
//!    glman user and places them in the user's file.
//!
//! # Desktop GLSL handled as an OpenGL driver handles it
//!
//! - `#version` 100–460 with any profile (`core`, `compatibility`, `es`)
//!   becomes `#version 450`; `#extension` lines are dropped; `#if`/`#ifdef`/
//!   `#ifndef`/`#elif`/`#else`/`#endif` select the code as the user's
//!   driver would (`__VERSION__` is the user's version).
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
//!   [`names::GL_UNSUPPORTED`]). `gl_TextureMatrix[i]` is the identity, as GLIB never
//!   sets a texture matrix.
//!
//! Names a shader declares itself (globals, functions, structs, and locals or
//! parameters declared with a built-in or struct type) are never renamed:
//! a user's `uniform vec4 uColor;` or local `vec2 uViewport` wins over
//! shadelab's state member of the same name. A local shadows only inside the
//! function that declares it.
//!
//! Renaming tokens ourselves rather than by `#define`s in a prelude keeps
//! naga's error spans on the user's own tokens. Every output byte remembers
//! the user byte it came from ([`emit::MappedText`]), so a naga error at any
//! output offset maps back to the user's file, line and column.
//!
//! Rejected: writing our own GLSL parser (a large grammar to get right, when
//! naga's parser already reports errors well once the input is Vulkan GLSL);
//! a prelude of `#define gl_ModelViewMatrix …` macros alone (naga's
//! preprocessor expands them, but errors then point into the prelude, and
//! `attribute`, `gl_FragData[0]` or global initializers cannot be macros).

use scan::{StageEdits, StageKind};

use crate::{Error, Program, Source};

mod compile;
mod compute;
mod declare;
mod diagnose;
mod emit;
mod link;
mod names;
mod preprocess;
mod rename;
mod scan;
mod tessellation;
#[cfg(test)]
mod tests;

/// Translates a pair: scan both, merge what they share, rename, link, emit,
/// compile, reflect.
pub(crate) fn translate(vertex: &Source, fragment: &Source) -> Result<Program, Error> {
    let mut v = scan::scan(vertex, StageKind::Vertex, false)?;
    let mut f = scan::scan(fragment, StageKind::Fragment, false)?;
    let interface = link::UserInterface::merge(&[&v, &f])?;
    rename::rename(&mut v, &interface)?;
    rename::rename(&mut f, &interface)?;
    link::settle(&v, &mut f);
    let linkage = link::link(&v, &f)?;
    let vertex_stage = compile::compile(&v, &emit::emit(&v, &interface, &linkage))?;
    let fragment_stage = compile::compile(&f, &emit::emit(&f, &interface, &linkage))?;
    let attributes = compile::attributes(&vertex_stage);
    let reflection = compile::reflect(attributes, &[&vertex_stage, &fragment_stage], &interface, linkage);
    let warnings = v.warnings.into_iter().chain(f.warnings).collect();
    Ok(Program {
        vertex: vertex_stage,
        fragment: fragment_stage,
        reflection,
        warnings,
        geometry: None,
        tessellation: None,
    })
}

/// Translates a program with a geometry shader: the vertex and geometry
/// stages as compute shaders ([`compute`]), the fragment stage as for a
/// pair, linked to the geometry shader's outputs, and the generated vertex
/// stage between them.
pub(crate) fn translate_geometry(
    vertex: &Source,
    geometry: &Source,
    fragment: &Source,
    given: &crate::GeometryPrimitives,
) -> Result<Program, Error> {
    let mut v = scan::scan(vertex, StageKind::Vertex, true)?;
    let mut g = scan::scan(geometry, StageKind::Geometry, true)?;
    let mut f = scan::scan(fragment, StageKind::Fragment, false)?;
    let (input, output, max_vertices) = compute::resolve_layout(&mut g, given)?;
    let interface = link::UserInterface::merge(&[&v, &g, &f])?;
    rename::rename(&mut v, &interface)?;
    rename::rename(&mut g, &interface)?;
    rename::rename(&mut f, &interface)?;
    link::settle(&g, &mut f);
    let linkage = link::link(&g, &f)?;
    let vertex_record = compute::vertex_record(&v, &g)?;
    let emitted = compute::emitted_record(&g, &linkage)?;
    let shape = compute::GeometryShape { vertex_record: &vertex_record, emitted: &emitted, output, max_vertices };
    let vertex_stage = compile::compile(&v, &compute::emit_vertex(&v, &interface, &vertex_record))?;
    let geometry_stage = compile::compile(&g, &compute::emit_geometry(&g, &interface, &shape))?;
    let fragment_stage = compile::compile(&f, &emit::emit(&f, &interface, &linkage))?;
    let passthrough = compile::compile_generated(&g, compute::passthrough(&emitted, &linkage))?;
    let attributes = compute::attribute_kinds(&v)
        .into_iter()
        .map(|kind| crate::Attribute { kind, location: kind.location() })
        .collect();
    let stages = [&vertex_stage, &geometry_stage, &fragment_stage];
    let reflection = compile::reflect(attributes, &stages, &interface, linkage);
    let warnings = v.warnings.into_iter().chain(g.warnings).chain(f.warnings).collect();
    let geometry = crate::geometry::GeometryStages {
        vertex: vertex_stage,
        geometry: geometry_stage,
        input,
        output,
        max_vertices,
        vertex_slots: vertex_record.slots,
        emitted_slots: emitted.slots,
    };
    Ok(Program {
        vertex: passthrough,
        fragment: fragment_stage,
        reflection,
        warnings,
        geometry: Some(geometry),
        tessellation: None,
    })
}

/// Translates a program with tessellation shaders: the vertex and control
/// stages as compute shaders, the evaluation stage as the vertex stage of
/// the generated vertices ([`tessellation`]), the fragment stage linked to
/// the evaluation shader's outputs. With a geometry shader after them, the
/// evaluation stage is a compute shader too, writing the geometry shader's
/// vertex records, and the geometry stage follows as [`translate_geometry`]'s.
pub(crate) fn translate_tessellation(
    vertex: &Source,
    control: &Source,
    evaluation: &Source,
    geometry: Option<(&Source, &crate::GeometryPrimitives)>,
    fragment: &Source,
) -> Result<Program, Error> {
    let mut v = scan::scan(vertex, StageKind::Vertex, true)?;
    let mut c = scan::scan(control, StageKind::TessControl, true)?;
    let mut e = scan::scan(evaluation, StageKind::TessEvaluation, geometry.is_some())?;
    let mut g = geometry.map(|(source, _)| scan::scan(source, StageKind::Geometry, true)).transpose()?;
    let mut f = scan::scan(fragment, StageKind::Fragment, false)?;
    let (layout, points) = tessellation::resolve(&mut c, &mut e)?;
    let shape = match (&mut g, geometry) {
        (Some(g), Some((_, given))) => Some(compute::resolve_layout(g, given)?),
        _ => None,
    };
    let mut stages: Vec<&StageEdits> = vec![&v, &c, &e];
    stages.extend(g.as_ref());
    stages.push(&f);
    let interface = link::UserInterface::merge(&stages)?;
    for s in [&mut v, &mut c, &mut e, &mut f].into_iter().chain(g.as_mut()) {
        rename::rename(s, &interface)?;
    }
    let last = g.as_ref().unwrap_or(&e);
    link::settle(last, &mut f);
    let linkage = link::link(last, &f)?;
    let vertex_record = compute::vertex_record(&v, &c)?;
    let patch_record = tessellation::patch_record(&c, &e, points)?;
    let vertex_stage = compile::compile(&v, &compute::emit_vertex(&v, &interface, &vertex_record))?;
    let control_stage =
        compile::compile(&c, &tessellation::emit_control(&c, &interface, &vertex_record, &patch_record))?;
    let fragment_stage = compile::compile(&f, &emit::emit(&f, &interface, &linkage))?;
    let attributes: Vec<crate::Attribute> = compute::attribute_kinds(&v)
        .into_iter()
        .map(|kind| crate::Attribute { kind, location: kind.location() })
        .collect();
    let (program_vertex, geometry_stages) = match (&g, shape) {
        (Some(g), Some((input, output, max_vertices))) => {
            use crate::geometry::InputPrimitive;
            use shadelab_geometry::tessellation::Domain;
            let makes = match (layout.point_mode, layout.domain) {
                (true, _) => InputPrimitive::Points,
                (_, Domain::Isolines) => InputPrimitive::Lines,
                _ => InputPrimitive::Triangles,
            };
            if input != makes {
                let message = format!(
                    "the geometry shader takes {}, but the tessellator makes {} here (OpenGL refuses such a program)",
                    input.name(),
                    makes.name()
                );
                return Err(Error::at(g.source, g.geometry.input.as_ref().map_or(0, |(_, at)| *at), message));
            }
            let evaluation_record = compute::vertex_record(&e, g)?;
            let emitted = compute::emitted_record(g, &linkage)?;
            let text = tessellation::emit_evaluation_compute(&e, &interface, &patch_record, &evaluation_record);
            let evaluation_stage = compile::compile(&e, &text)?;
            let shape =
                compute::GeometryShape { vertex_record: &evaluation_record, emitted: &emitted, output, max_vertices };
            let geometry_stage = compile::compile(g, &compute::emit_geometry(g, &interface, &shape))?;
            let passthrough = compile::compile_generated(g, compute::passthrough(&emitted, &linkage))?;
            let stages = crate::geometry::GeometryStages {
                vertex: evaluation_stage,
                geometry: geometry_stage,
                input,
                output,
                max_vertices,
                vertex_slots: evaluation_record.slots,
                emitted_slots: emitted.slots,
            };
            (passthrough, Some(stages))
        }
        _ => (compile::compile(&e, &tessellation::emit_evaluation(&e, &interface, &linkage, &patch_record))?, None),
    };
    let mut compiled = vec![&vertex_stage, &control_stage, &program_vertex, &fragment_stage];
    if let Some(gs) = &geometry_stages {
        compiled.extend([&gs.vertex, &gs.geometry]);
    }
    let reflection = compile::reflect(attributes, &compiled, &interface, linkage);
    let warnings =
        [v.warnings, c.warnings, e.warnings, f.warnings].into_iter().chain(g.map(|g| g.warnings)).flatten().collect();
    let tessellation = crate::geometry::TessellationStages {
        vertex: vertex_stage,
        control: control_stage,
        layout,
        output_vertices: points,
        vertex_slots: vertex_record.slots,
        patch_slots: patch_record.slots(),
    };
    Ok(Program {
        vertex: program_vertex,
        fragment: fragment_stage,
        reflection,
        warnings,
        geometry: geometry_stages,
        tessellation: Some(tessellation),
    })
}
