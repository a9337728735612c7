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
//!    [`edits::StageEdits`]: what the stage declares, and the edits planned.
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

use compute::{GeometryShape, Record};
use edits::{StageEdits, StageKind};
use emit::MappedText;
use link::{Linkage, UserInterface};

use crate::geometry_stage::{self, GeometryStages, InputPrimitive, OutputPrimitive, TessellationStages};
use crate::{Attribute, Error, ShaderProgram, Source, Stage};

mod compile;
mod compute;
mod declare;
mod diagnose;
mod edits;
mod emit;
mod link;
mod names;
mod preprocess;
mod rename;
mod scan;
mod tessellation;
#[cfg(test)]
mod tests;

/// Translates and validates a glman-style vertex + fragment pair.
pub fn translate(vertex: &Source, fragment: &Source) -> Result<ShaderProgram, Error> {
    translate_program(vertex, MiddleStages::default(), fragment)
}

/// The primitive types a GLIB file gives an old-style (EXT) geometry
/// shader that has no layout qualifiers: `GeometryInput gl_triangles`,
/// `GeometryOutput gl_triangle_strip`. A shader's own layout wins.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct GeometryPrimitives {
    /// `GeometryInput`.
    pub input: Option<geometry_stage::InputPrimitive>,
    /// `GeometryOutput`.
    pub output: Option<geometry_stage::OutputPrimitive>,
}

impl GeometryPrimitives {
    /// GLIB's `GeometryInput` and `GeometryOutput` words (`gl_triangles`,
    /// any case); a word that names no primitive gives none.
    pub fn from_names(input: Option<&str>, output: Option<&str>) -> GeometryPrimitives {
        GeometryPrimitives {
            input: input.and_then(geometry_stage::InputPrimitive::from_name),
            output: output.and_then(geometry_stage::OutputPrimitive::from_name),
        }
    }
}

/// The shaders a program may have between its vertex and fragment shaders.
#[derive(Debug, Clone, Copy, Default)]
pub struct MiddleStages<'a> {
    /// A geometry shader, with the primitives GLIB's lines gave.
    pub geometry: Option<(&'a Source, GeometryPrimitives)>,
    /// Tessellation control and evaluation shaders.
    pub tessellation: Option<(&'a Source, &'a Source)>,
}

/// Translates and validates a glman-style program with a geometry shader:
/// the vertex and geometry stages become compute shaders and the fragment
/// stage reads what the geometry shader emits (see [`geometry_stage`]).
pub fn translate_geometry(
    vertex: &Source,
    geometry: &Source,
    fragment: &Source,
    given: &GeometryPrimitives,
) -> Result<ShaderProgram, Error> {
    translate_program(vertex, MiddleStages { geometry: Some((geometry, *given)), tessellation: None }, fragment)
}

/// Translates and validates a glman-style program with tessellation
/// shaders: the vertex and control stages become compute shaders, the
/// evaluation stage the vertex stage of the tessellator's vertices (see
/// [`geometry_stage`]).
pub fn translate_tessellation(
    vertex: &Source,
    control: &Source,
    evaluation: &Source,
    fragment: &Source,
) -> Result<ShaderProgram, Error> {
    translate_program(vertex, MiddleStages { geometry: None, tessellation: Some((control, evaluation)) }, fragment)
}

/// Translates and validates a glman-style program with tessellation
/// shaders and a geometry shader after them: the evaluation stage becomes a
/// compute shader too, feeding the geometry stage (see [`geometry_stage`]).
pub fn translate_tessellation_geometry(
    vertex: &Source,
    control: &Source,
    evaluation: &Source,
    geometry: &Source,
    fragment: &Source,
    given: &GeometryPrimitives,
) -> Result<ShaderProgram, Error> {
    let middle = MiddleStages { geometry: Some((geometry, *given)), tessellation: Some((control, evaluation)) };
    translate_program(vertex, middle, fragment)
}

/// Translates and validates a program with any of the middle stages
/// ([`translate`] and the others call it), in one pipeline: scan
/// each stage, merge what they share, rename, link the last stage before
/// the fragment shader to it, emit and compile each stage (the emulated
/// ones as compute shaders, the `compute` and `tessellation` passes), reflect.
pub fn translate_program(vertex: &Source, middle: MiddleStages<'_>, fragment: &Source) -> Result<ShaderProgram, Error> {
    let emulated = middle.geometry.is_some() || middle.tessellation.is_some();
    let mut v = scan::scan(vertex, StageKind::Vertex, emulated)?;
    let mut tess = match middle.tessellation {
        Some((control, evaluation)) => Some((
            scan::scan(control, StageKind::TessControl, true)?,
            scan::scan(evaluation, StageKind::TessEvaluation, middle.geometry.is_some())?,
        )),
        None => None,
    };
    let mut g = middle.geometry.map(|(source, _)| scan::scan(source, StageKind::Geometry, true)).transpose()?;
    let mut f = scan::scan(fragment, StageKind::Fragment, false)?;
    let tess_layout = tess.as_mut().map(|(c, e)| tessellation::resolve(c, e)).transpose()?;
    let geometry_layout = match (&mut g, middle.geometry) {
        (Some(g), Some((_, given))) => Some(compute::resolve_layout(g, &given)?),
        _ => None,
    };
    let (c, e) = tess.as_mut().map(|(c, e)| (c, e)).unzip();
    let mut stages: Vec<&mut StageEdits> = vec![&mut v];
    stages.extend(c.into_iter().chain(e).chain(g.as_mut()));
    stages.push(&mut f);
    let interface = UserInterface::merge(&stages.iter().map(|s| &**s).collect::<Vec<_>>())?;
    for s in stages {
        rename::rename(s, &interface)?;
    }
    let last = g.as_ref().or(tess.as_ref().map(|(_, e)| e)).unwrap_or(&v);
    link::settle(last, &mut f);
    let linkage = link::link(last, &f)?;
    let geometry = g.as_ref().zip(geometry_layout);
    let front = match (&tess, tess_layout) {
        (Some((c, e)), Some(layout)) => tessellated(&v, c, e, layout, geometry, &interface, &linkage)?,
        _ => untessellated(&v, geometry, &interface, &linkage)?,
    };
    let fragment_stage = compile::compile(&f, &emit::emit(&f, &interface, &linkage))?;
    let mut compiled: Vec<&Stage> = Vec::new();
    if let Some(t) = &front.tessellation {
        compiled.extend([&t.vertex, &t.control]);
    }
    match &front.geometry {
        Some(gs) => compiled.extend([&gs.vertex, &gs.geometry]),
        None => compiled.push(&front.vertex),
    }
    compiled.push(&fragment_stage);
    let reflection = compile::reflect(front.attributes, &compiled, &interface, linkage);
    let sources = [Some(vertex), middle.tessellation.map(|(c, _)| c), middle.tessellation.map(|(_, e)| e)];
    let sources = sources.into_iter().chain([middle.geometry.map(|(g, _)| g), Some(fragment)]).flatten();
    let mut warnings: Vec<Error> = sources.flat_map(|s| s.notes.iter().cloned()).collect();
    warnings.extend(v.warnings);
    warnings.extend(tess.into_iter().flat_map(|(c, e)| c.warnings.into_iter().chain(e.warnings)));
    warnings.extend(g.into_iter().flat_map(|g| g.warnings).chain(f.warnings));
    Ok(ShaderProgram {
        vertex: front.vertex,
        fragment: fragment_stage,
        reflection,
        warnings,
        geometry: front.geometry,
        tessellation: front.tessellation,
    })
}

/// The compiled stages before the fragment shader.
struct Front {
    /// The vertex stage the rasterizer runs: the user's vertex shader, the
    /// evaluation shader, or the generated one after a geometry shader.
    vertex: Stage,
    /// The vertex inputs.
    attributes: Vec<Attribute>,
    geometry: Option<GeometryStages>,
    tessellation: Option<TessellationStages>,
}

/// A geometry shader, scanned, with the primitives and vertex count it
/// takes and makes.
type GeometryOf<'s, 'a> = Option<(&'s StageEdits<'a>, (InputPrimitive, OutputPrimitive, u32))>;

/// The vertex inputs of a vertex shader run as a compute shader.
fn emulated_attributes(v: &StageEdits) -> Vec<Attribute> {
    compute::attribute_kinds(v).into_iter().map(|kind| Attribute { kind, location: kind.location() }).collect()
}

/// The front of a program without tessellation: the vertex shader as it
/// is, or run as a compute shader feeding a geometry shader.
fn untessellated(
    v: &StageEdits,
    geometry: GeometryOf,
    interface: &UserInterface,
    linkage: &Linkage,
) -> Result<Front, Error> {
    let Some((g, layout)) = geometry else {
        let vertex = compile::compile(v, &emit::emit(v, interface, linkage))?;
        let attributes = compile::attributes(&vertex);
        return Ok(Front { vertex, attributes, geometry: None, tessellation: None });
    };
    let feed = |record: &Record| compute::emit_vertex(v, interface, record);
    let (vertex, stages) = geometry_stages(v, feed, g, layout, interface, linkage)?;
    Ok(Front { vertex, attributes: emulated_attributes(v), geometry: Some(stages), tessellation: None })
}

/// The front of a program with tessellation shaders: the vertex and
/// control shaders as compute shaders, then the evaluation shader as the
/// vertex stage of the tessellator's vertices, or as a compute shader
/// feeding a geometry shader.
fn tessellated(
    v: &StageEdits,
    c: &StageEdits,
    e: &StageEdits,
    (layout, points): (shadelab_geometry::tessellation::TessLayout, u32),
    geometry: GeometryOf,
    interface: &UserInterface,
    linkage: &Linkage,
) -> Result<Front, Error> {
    let vertex_record = compute::vertex_record(v, c)?;
    let patch_record = tessellation::patch_record(c, e, points)?;
    let vertex_stage = compile::compile(v, &compute::emit_vertex(v, interface, &vertex_record))?;
    let control_text = tessellation::emit_control(c, interface, &vertex_record, &patch_record);
    let control_stage = compile::compile(c, &control_text)?;
    let (vertex, geometry) = match geometry {
        Some((g, shape)) => {
            check_tessellator_feeds(g, &layout, shape.0)?;
            let feed = |record: &Record| tessellation::emit_evaluation_compute(e, interface, &patch_record, record);
            let (vertex, stages) = geometry_stages(e, feed, g, shape, interface, linkage)?;
            (vertex, Some(stages))
        }
        None => (compile::compile(e, &tessellation::emit_evaluation(e, interface, linkage, &patch_record))?, None),
    };
    let tessellation = TessellationStages {
        vertex: vertex_stage,
        control: control_stage,
        layout,
        output_vertices: points,
        vertex_slots: vertex_record.slots,
        patch_slots: patch_record.slots(),
    };
    Ok(Front { vertex, attributes: emulated_attributes(v), geometry, tessellation: Some(tessellation) })
}

/// A geometry shader after tessellation must take the primitives the
/// tessellator makes, as OpenGL requires.
fn check_tessellator_feeds(
    g: &StageEdits,
    layout: &shadelab_geometry::tessellation::TessLayout,
    input: InputPrimitive,
) -> Result<(), Error> {
    use shadelab_geometry::tessellation::Domain;
    let makes = match (layout.point_mode, layout.domain) {
        (true, _) => InputPrimitive::Points,
        (_, Domain::Isolines) => InputPrimitive::Lines,
        _ => InputPrimitive::Triangles,
    };
    if input == makes {
        return Ok(());
    }
    let message = format!(
        "the geometry shader takes {}, but the tessellator makes {} here (OpenGL refuses such a program)",
        input.name(),
        makes.name()
    );
    Err(Error::at(g.source, g.geometry.input.as_ref().map_or(0, |(_, at)| *at), message))
}

/// A geometry shader's stages: `feeder` (the vertex or the evaluation
/// shader) as the compute shader `feed` emits for the geometry shader's
/// vertex record, the geometry shader as a compute shader, and the
/// generated vertex stage that hands what it emits to the rasterizer.
fn geometry_stages(
    feeder: &StageEdits,
    feed: impl FnOnce(&Record) -> MappedText,
    g: &StageEdits,
    (input, output, max_vertices): (InputPrimitive, OutputPrimitive, u32),
    interface: &UserInterface,
    linkage: &Linkage,
) -> Result<(Stage, GeometryStages), Error> {
    let vertex_record = compute::vertex_record(feeder, g)?;
    let emitted = compute::emitted_record(g, linkage)?;
    let vertex = compile::compile(feeder, &feed(&vertex_record))?;
    let shape = GeometryShape { vertex_record: &vertex_record, emitted: &emitted, output, max_vertices };
    let geometry = compile::compile(g, &compute::emit_geometry(g, interface, &shape))?;
    let passthrough = compile::compile_generated(g, compute::passthrough(&emitted, linkage))?;
    let stages = GeometryStages {
        vertex,
        geometry,
        input,
        output,
        max_vertices,
        vertex_slots: vertex_record.slots,
        emitted_slots: emitted.slots,
    };
    Ok((passthrough, stages))
}
