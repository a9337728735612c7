//! The geometry stage as compute shaders (the design is told in
//! [`crate::geometry_stage`]): a program's vertex and geometry [`StageEdits`] in,
//! their compute shaders out, with the records that carry the values
//! between the stages and the generated vertex stage that feeds the
//! fragment shader.
//!
//! Every value crosses a stage in vec4 *slots* of a record: floats and
//! vectors as they are (padded), integers and booleans bit-cast or
//! converted, a matrix one slot per column. The vertex record's slot 0 is
//! `gl_Position` as the vertex shader wrote it; the emitted record's slot 0
//! the position with wgpu's depth (`z' = (z + w) / 2`, as every translated
//! vertex stage ends).

use super::edits::StageEdits;
use super::emit::{self, MappedText};
use super::link::{Linkage, UserInterface, matrix_shape};
use crate::geometry_stage::{InputPrimitive, MAX_VERTICES, OutputPrimitive, PARAMS_GLSL, WORKGROUP_SIZE};
use crate::{AttributeKind, Error};

/// One value in a record: its name, type and first slot.
#[derive(Debug, Clone)]
pub(super) struct RecordField {
    pub name: String,
    pub ty: String,
    pub slot: u32,
}

/// The values one vertex carries between two stages, slot 0 its position.
#[derive(Debug, Clone, Default)]
pub(super) struct Record {
    pub fields: Vec<RecordField>,
    /// vec4 slots per vertex, the position's included.
    pub slots: u32,
}

impl Record {
    /// A record of `values` (name, type, where declared), in order, after
    /// the position; a type no record can carry is an error there.
    pub(super) fn new<'a>(
        s: &StageEdits,
        values: impl Iterator<Item = (&'a str, &'a str, usize)>,
    ) -> Result<Record, Error> {
        let mut record = Record { fields: Vec::new(), slots: 1 };
        for (name, ty, at) in values {
            let Some(n) = slots(ty) else {
                let message = format!(
                    "`{name}` is a `{ty}`: between a geometry shader and the stages beside it shadelab carries \
                     scalars, vectors and matrices (not arrays or structs)"
                );
                return Err(Error::at(s.source, at, message));
            };
            record.fields.push(RecordField { name: name.to_string(), ty: ty.to_string(), slot: record.slots });
            record.slots += n;
        }
        Ok(record)
    }
}

/// What a GLSL type is made of: its scalar kind and component count.
fn scalar_shape(ty: &str) -> Option<(char, u32)> {
    let size = |rest: &str| rest.parse::<u32>().ok().filter(|n| (2..=4).contains(n));
    Some(match ty {
        "float" => ('f', 1),
        "int" => ('i', 1),
        "uint" => ('u', 1),
        "bool" => ('b', 1),
        _ if ty.starts_with("vec") => ('f', size(&ty[3..])?),
        _ if ty.starts_with("ivec") => ('i', size(&ty[4..])?),
        _ if ty.starts_with("uvec") => ('u', size(&ty[4..])?),
        _ if ty.starts_with("bvec") => ('b', size(&ty[4..])?),
        _ => return None,
    })
}

/// Slots a value of `ty` takes (`None`: not one a record carries).
pub(super) fn slots(ty: &str) -> Option<u32> {
    match matrix_shape(ty) {
        Some((columns, _)) => Some(columns),
        None => scalar_shape(ty).map(|_| 1),
    }
}

/// The vec4 expressions that store `value` (of type `ty`), one per slot.
pub(super) fn pack(ty: &str, value: &str) -> Vec<String> {
    if let Some((columns, rows)) = matrix_shape(ty) {
        return (0..columns).flat_map(|c| pack(&format!("vec{rows}"), &format!("{value}[{c}]"))).collect();
    }
    let Some((kind, n)) = scalar_shape(ty) else { return Vec::new() };
    let bits = match kind {
        'i' => format!("intBitsToFloat({value})"),
        'u' => format!("uintBitsToFloat({value})"),
        'b' if n == 1 => format!("float({value})"),
        'b' => format!("vec{n}({value})"),
        _ => value.to_string(),
    };
    let padding = ", 0.".repeat(4 - n as usize);
    vec![if n == 4 { bits } else { format!("vec4({bits}{padding})") }]
}

/// The value of type `ty` that `slots` (vec4 expressions) hold.
pub(super) fn unpack(ty: &str, slots: &[String]) -> String {
    if let Some((columns, rows)) = matrix_shape(ty) {
        let parts: Vec<String> = (0..columns as usize).map(|c| unpack(&format!("vec{rows}"), &slots[c..])).collect();
        return format!("{ty}({})", parts.join(", "));
    }
    let Some((kind, n)) = scalar_shape(ty) else { return String::new() };
    let swizzle = ["x", "xy", "xyz", "xyzw"][n as usize - 1];
    let value = format!("{}.{swizzle}", slots[0]);
    match kind {
        'i' => format!("floatBitsToInt({value})"),
        'u' => format!("floatBitsToUint({value})"),
        'b' if n == 1 => format!("({value} != 0.)"),
        'b' => format!("notEqual({value}, vec{n}(0.))"),
        _ => value,
    }
}

/// The slot expressions of `field` in `buffer` for the record at `base`.
pub(super) fn field_slots(field: &RecordField, buffer: &str, base: &str) -> Vec<String> {
    let n = slots(&field.ty).unwrap_or(1);
    (0..n).map(|k| format!("{buffer}.data[{base} + {}u]", field.slot + k)).collect()
}

/// The input and output primitives and `max_vertices` of the geometry
/// shader `g`: its layout qualifiers, or else GLIB's `GeometryInput` and
/// `GeometryOutput` (`given`, the old EXT form), else an error. The input's
/// vertex count is noted in `g` for the input arrays.
pub(super) fn resolve_layout(
    g: &mut StageEdits,
    given: &crate::GeometryPrimitives,
) -> Result<(InputPrimitive, OutputPrimitive, u32), Error> {
    let main_at = g.main_at.unwrap_or(0);
    let input = match &g.geometry.input {
        Some((word, _)) => InputPrimitive::from_name(word),
        None => given.input,
    };
    let Some(input) = input else {
        let message = "the geometry shader names no input primitive: add `layout(triangles) in;` (or points, lines, \
                       lines_adjacency, triangles_adjacency), or `GeometryInput gl_triangles` in the GLIB file";
        return Err(Error::at(g.source, main_at, message));
    };
    let output = match &g.geometry.output {
        Some((word, _)) => OutputPrimitive::from_name(word),
        None => given.output,
    };
    let Some(output) = output else {
        let message = "the geometry shader names no output primitive: add `layout(triangle_strip, max_vertices = N) \
                       out;` (or points, line_strip), or `GeometryOutput gl_triangle_strip` in the GLIB file";
        return Err(Error::at(g.source, main_at, message));
    };
    let max_vertices = match g.geometry.max_vertices {
        Some((n, at)) if n > MAX_VERTICES => {
            let message = format!(
                "`max_vertices = {n}` is more than the {MAX_VERTICES} vertices a geometry shader may emit \
                 (GL_MAX_GEOMETRY_OUTPUT_VERTICES on NVIDIA's drivers)"
            );
            return Err(Error::at(g.source, at, message));
        }
        Some((n, _)) => n,
        None => {
            let message = format!(
                "the geometry shader gives no `max_vertices`: shadelab lets it emit up to {DEFAULT_MAX_VERTICES} \
                 vertices per primitive (write `layout({}, max_vertices = N) out;` to say how many)",
                output.name()
            );
            g.warnings.push(Error::at(g.source, main_at, message));
            DEFAULT_MAX_VERTICES
        }
    };
    g.geometry.input_vertices = input.vertices();
    Ok((input, output, max_vertices))
}

/// `max_vertices` of a shader that gives none (an EXT-style shader, whose
/// count OpenGL took from `glProgramParameteriEXT`): OpenGL's minimum of
/// `GL_MAX_GEOMETRY_OUTPUT_VERTICES`.
const DEFAULT_MAX_VERTICES: u32 = 256;

/// The vertex record: `gl_Position`, then each vertex output the geometry
/// shader reads (by name, as OpenGL links them). Every geometry input must
/// be an array (`in vec3 vN[];`) of the type of a vertex output.
pub(super) fn vertex_record(v: &StageEdits, g: &StageEdits) -> Result<Record, Error> {
    let mut values = Vec::new();
    for input in &g.inputs {
        let Some((element, _)) = input.ty.split_once('[') else {
            let message = format!(
                "a {} shader's inputs are arrays, one value per vertex: `in {1} {2}[];`",
                g.stage_name(),
                input.ty,
                input.name
            );
            return Err(Error::at(g.source, input.at, message));
        };
        let Some(output) = v.outputs.iter().find(|o| o.name == input.name) else {
            let message = format!(
                "{} input `{}` is not linked: the vertex shader ({}) has no output of that name",
                g.stage_name(),
                input.name,
                v.source.path.display()
            );
            return Err(Error::at(g.source, input.at, message));
        };
        if output.ty != element {
            let (path, line, col) = v.source.place(output.at);
            let message = format!(
                "`{}` is `{element}[]` here but `{}` in the vertex shader ({}:{line}:{col})",
                input.name,
                output.ty,
                path.display()
            );
            return Err(Error::at(g.source, input.at, message));
        }
        values.push((output.name.as_str(), output.ty.as_str(), output.at));
    }
    Record::new(v, values.into_iter())
}

/// The emitted record: the position, then each geometry output the
/// fragment shader reads, at the varying locations of `linkage`.
pub(super) fn emitted_record(g: &StageEdits, linkage: &Linkage) -> Result<Record, Error> {
    let at = |name: &str| g.outputs.iter().find(|o| o.name == name).map_or(g.main_at.unwrap_or(0), |o| o.at);
    let used = linkage.varyings.iter().filter(|v| v.used_by_fragment);
    let values: Vec<(&str, &str, usize)> = used.map(|v| (v.name.as_str(), v.ty.as_str(), at(&v.name))).collect();
    Record::new(g, values.into_iter())
}

/// The compute shader's opening: the header, the workgroup size, the
/// emulation's block, then `buffers`.
pub(super) fn opening(s: &StageEdits, interface: &UserInterface, what: &str, buffers: &[String]) -> MappedText {
    let mut out = emit::header(s, interface, what);
    out.generated(&format!("layout(local_size_x = {WORKGROUP_SIZE}) in;\n"));
    out.generated(PARAMS_GLSL);
    for buffer in buffers {
        out.generated(buffer);
    }
    out
}

/// A storage buffer declaration of group 1: `binding`, access, element type.
pub(super) fn storage(binding: u32, access: &str, block: &str, element: &str) -> String {
    format!(
        "layout(set = 1, binding = {binding}, std430) {access}buffer Shadelab{block} {{ {element} data[]; }} \
         shadelab_{block};\n"
    )
}

/// The attributes the vertex stage reads, each with the type it has there.
fn attributes(v: &StageEdits) -> Vec<(AttributeKind, String)> {
    let mut found: Vec<(AttributeKind, String)> = Vec::new();
    for edit in v.edits.values() {
        if let super::edits::Edit::Declare(d) = edit
            && d.storage == "in"
        {
            for (name, ty, _) in &d.variables {
                if let Some(kind) = AttributeKind::from_name(name) {
                    found.push((kind, ty.clone()));
                }
            }
        }
    }
    found.extend(v.implicit_attributes.iter().map(|&k| (k, k.glsl_type().to_string())));
    found.sort_by_key(|(k, _)| k.location());
    found.dedup_by_key(|(k, _)| *k);
    found
}

/// The attributes a vertex stage run as a compute shader reads.
pub(super) fn attribute_kinds(v: &StageEdits) -> Vec<AttributeKind> {
    attributes(v).into_iter().map(|(k, _)| k).collect()
}

/// Reads attribute `kind` of vertex `i` from its buffer, as the vertex
/// fetch does: the uploaded components, then OpenGL's defaults (0, 0, 1).
fn attribute_load(kind: AttributeKind, ty: &str) -> String {
    let l = kind.location();
    let (row, column) = (l / 4, l % 4);
    let word = format!(
        "shadelab_geometry.attributeOffset[{row}][{column}] + i * shadelab_geometry.attributeStride[{row}][{column}]"
    );
    let buffer = format!("shadelab_Attribute{l}.data");
    if kind == AttributeKind::Patch {
        return format!("{ty}({buffer}[{word}])");
    }
    let components = if kind == AttributeKind::Color { 4 } else { 3 };
    let values: Vec<String> =
        (0..4).map(|c| if c < components { format!("{buffer}[o{l} + {c}u]") } else { "1.".to_string() }).collect();
    format!("{{ uint o{l} = {word}; {name} = {ty}(vec4({})); }}", values.join(", "), name = kind.name())
}

/// The user's vertex shader as a compute shader: one invocation per mesh
/// vertex, its record written at `i · slots`.
pub(super) fn emit_vertex(v: &StageEdits, interface: &UserInterface, record: &Record) -> MappedText {
    let attributes = attributes(v);
    let mut buffers = vec![storage(crate::geometry_stage::RECORDS_BINDING, "", "Records", "vec4")];
    for (kind, _) in &attributes {
        let element = if *kind == AttributeKind::Patch { "uint" } else { "float" };
        let binding = crate::geometry_stage::FIRST_ATTRIBUTE_BINDING + kind.location();
        buffers.push(storage(binding, "readonly ", &format!("Attribute{}", kind.location()), element));
    }
    let mut out = opening(v, interface, " (the vertex stage, run as a compute shader)", &buffers);
    let linkage = Linkage::default();
    emit::declarations(&mut out, v, interface, &linkage);
    out.generated("uint shadelab_VertexIndex;\nvec4 shadelab_Position;\n// ---- user code ----\n");
    emit::user_code(&mut out, v, &linkage);
    out.generated("\n// ---- generated entry point ----\nvoid main() {\n    uint i = gl_GlobalInvocationID.x;\n");
    out.generated("    if (i >= shadelab_geometry.vertexCount) { return; }\n    shadelab_VertexIndex = i;\n");
    for (kind, ty) in &attributes {
        match kind {
            AttributeKind::Patch => out.generated(&format!("    aPatch = {};\n", attribute_load(*kind, ty))),
            _ => out.generated(&format!("    {}\n", attribute_load(*kind, ty))),
        }
    }
    out.generated("    shadelab_Position = vec4(0., 0., 0., 1.);\n");
    emit::initializers_and_main(&mut out, v);
    store_record(&mut out, record);
    out.generated("}\n");
    out
}

/// Writes vertex `i`'s record: `shadelab_Position`, then `record`'s fields.
pub(super) fn store_record(out: &mut MappedText, record: &Record) {
    let slots = record.slots;
    out.generated(&format!("    uint r = i * {slots}u;\n    shadelab_Records.data[r] = shadelab_Position;\n"));
    for field in &record.fields {
        for (k, value) in pack(&field.ty, &field.name).into_iter().enumerate() {
            out.generated(&format!("    shadelab_Records.data[r + {}u] = {value};\n", field.slot + k as u32));
        }
    }
}

/// What the geometry shader's compute shader is made for.
pub(super) struct GeometryShape<'r> {
    pub vertex_record: &'r Record,
    pub emitted: &'r Record,
    pub output: OutputPrimitive,
    pub max_vertices: u32,
}

/// The user's geometry shader as a compute shader: one invocation per
/// input primitive of the chunk (see [`crate::geometry_stage`]).
pub(super) fn emit_geometry(g: &StageEdits, interface: &UserInterface, shape: &GeometryShape) -> MappedText {
    use crate::geometry_stage::{DRAW_INDICES_BINDING, EMITTED_BINDING, PRIMITIVES_BINDING, RECORDS_BINDING};
    let buffers = [
        storage(RECORDS_BINDING, "readonly ", "Records", "vec4"),
        storage(PRIMITIVES_BINDING, "readonly ", "Primitives", "uint"),
        storage(EMITTED_BINDING, "", "Emitted", "vec4"),
        storage(DRAW_INDICES_BINDING, "", "DrawIndices", "uint"),
    ];
    let mut out = opening(g, interface, " (the geometry stage, run as a compute shader)", &buffers);
    emit::declarations(&mut out, g, interface, &Linkage::default());
    let k = g.geometry.input_vertices;
    out.generated(&format!(
        "struct ShadelabPerVertex {{ vec4 shadelab_Position; float shadelab_PointSize; }};\n\
         ShadelabPerVertex shadelab_gl_in[{k}];\nvec4 shadelab_PositionIn[{k}];\nfloat shadelab_PointSizeIn[{k}];\n\
         const int shadelab_VerticesIn = {k};\nuint shadelab_PrimitiveID;\nint shadelab_PrimitiveIDOut;\n\
         vec4 shadelab_Position;\nuint shadelab_count;\nuint shadelab_strip;\nuint shadelab_written;\n\
         uint shadelab_base;\nuint shadelab_index_base;\n\
         void shadelab_EmitVertex();\nvoid shadelab_EndPrimitive();\n// ---- user code ----\n"
    ));
    emit::user_code(&mut out, g, &Linkage::default());
    out.generated("\n// ---- generated: EmitVertex, EndPrimitive, main ----\n");
    emit_vertex_function(&mut out, shape);
    out.generated("void shadelab_EndPrimitive() { shadelab_strip = 0u; }\n");
    geometry_main(&mut out, g, shape);
    out
}

/// `EmitVertex()`: the outputs into the next emitted record of the
/// primitive's region (none past `max_vertices`), and the primitive the
/// strip completes, if any, into its draw indices.
fn emit_vertex_function(out: &mut MappedText, shape: &GeometryShape) {
    let (max, slots) = (shape.max_vertices, shape.emitted.slots);
    out.generated(&format!(
        "void shadelab_EmitVertex() {{\n    if (shadelab_count < {max}u) {{\n\
         \x20       uint slot = shadelab_base + shadelab_count;\n        uint e = slot * {slots}u;\n\
         \x20       vec4 p = shadelab_Position;\n\
         \x20       shadelab_Emitted.data[e] = vec4(p.xy, 0.5 * (p.z + p.w), p.w);\n"
    ));
    for field in &shape.emitted.fields {
        for (k, value) in pack(&field.ty, &field.name).into_iter().enumerate() {
            out.generated(&format!("        shadelab_Emitted.data[e + {}u] = {value};\n", field.slot + k as u32));
        }
    }
    out.generated("        shadelab_strip += 1u;\n");
    let write = |out: &mut MappedText, n: u32, value: &str| {
        out.generated(&format!(
            "        for (uint j = 0u; j < {n}u; j++) {{ shadelab_DrawIndices.data[shadelab_index_base + \
             shadelab_written + j] = {value}[j]; }}\n        shadelab_written += {n}u;\n"
        ));
    };
    match shape.output {
        OutputPrimitive::Points => write(out, 1, "uvec2(slot, 0u)"),
        OutputPrimitive::LineStrip => {
            out.generated(
                "        if (shadelab_strip >= 2u) {\n        uvec2 l = uvec2(slot - 1u, slot);\n\
                 \x20       if (shadelab_geometry.rotation != 0u) { l = l.yx; }\n",
            );
            write(out, 2, "l");
            out.generated("        }\n");
        }
        OutputPrimitive::TriangleStrip => {
            // OpenGL's triangle i of a strip is (i, i+1, i+2), every odd one
            // wound the other way; its provoking vertex is i+2 (the last
            // vertex convention) or i (the first): the triple is written
            // with that vertex last or first, then turned for the device.
            out.generated(
                "        if (shadelab_strip >= 3u) {\n        uint a = slot - 2u; uint b = slot - 1u;\n\
                 \x20       bool even = (shadelab_strip & 1u) == 1u;\n\
                 \x20       uvec3 t = even ? uvec3(a, b, slot) : (shadelab_geometry.provokingFirst == 1u ? \
                 uvec3(a, slot, b) : uvec3(b, a, slot));\n\
                 \x20       if (shadelab_geometry.rotation == 1u) { t = t.zxy; }\n\
                 \x20       if (shadelab_geometry.rotation == 2u) { t = t.yzx; }\n",
            );
            write(out, 3, "t");
            out.generated("        }\n");
        }
    }
    out.generated("    }\n    shadelab_count += 1u;\n}\n");
}

/// The entry point: the primitive's vertices gathered from their records,
/// the user's `main`, and the draw indices it left unused pointed at the
/// record outside the clip volume.
fn geometry_main(out: &mut MappedText, g: &StageEdits, shape: &GeometryShape) {
    let k = g.geometry.input_vertices;
    let (max, indices) = (shape.max_vertices, shape.output.indices_per_primitive(shape.max_vertices));
    let vertex_slots = shape.vertex_record.slots;
    out.generated(&format!(
        "void main() {{\n    uint p = gl_GlobalInvocationID.x;\n\
         \x20   if (p >= shadelab_geometry.primitiveCount) {{ return; }}\n\
         \x20   shadelab_PrimitiveID = shadelab_geometry.firstPrimitive + p;\n\
         \x20   for (uint k = 0u; k < {k}u; k++) {{\n\
         \x20       uint r = shadelab_Primitives.data[shadelab_PrimitiveID * {k}u + k] * {vertex_slots}u;\n\
         \x20       shadelab_PositionIn[k] = shadelab_Records.data[r];\n\
         \x20       shadelab_PointSizeIn[k] = 1.;\n\
         \x20       shadelab_gl_in[k] = ShadelabPerVertex(shadelab_PositionIn[k], 1.);\n"
    ));
    for field in &shape.vertex_record.fields {
        let value = unpack(&field.ty, &field_slots(field, "shadelab_Records", "r"));
        out.generated(&format!("        {}[k] = {value};\n", field.name));
    }
    out.generated(&format!(
        "    }}\n    shadelab_base = 1u + p * {max}u;\n    shadelab_index_base = p * {indices}u;\n\
         \x20   shadelab_count = 0u;\n    shadelab_strip = 0u;\n    shadelab_written = 0u;\n\
         \x20   shadelab_Position = vec4(0., 0., 0., 1.);\n"
    ));
    emit::initializers_and_main(out, g);
    out.generated(&format!(
        "    for (uint j = shadelab_written; j < {indices}u; j++) {{ \
         shadelab_DrawIndices.data[shadelab_index_base + j] = 0u; }}\n}}\n"
    ));
}

/// The program's vertex stage: each emitted record (slot `k` at location
/// `k`) into the fragment shader's inputs, at their linked locations.
pub(super) fn passthrough(emitted: &Record, linkage: &Linkage) -> String {
    let mut text = String::from("#version 450\n// generated by shadelab-glsl: the geometry shader's vertices\n");
    for k in 0..emitted.slots {
        text += &format!("layout(location = {k}) in vec4 shadelab_slot{k};\n");
    }
    let mut body = String::from("    gl_Position = shadelab_slot0;\n");
    for field in &emitted.fields {
        let Some(varying) = linkage.varyings.iter().find(|v| v.name == field.name) else { continue };
        let qualifier = match (varying.flat, varying.noperspective) {
            (true, _) => "flat ",
            (_, true) => "noperspective ",
            _ => "",
        };
        let slots: Vec<String> =
            (0..slots(&field.ty).unwrap_or(1)).map(|k| format!("shadelab_slot{}", field.slot + k)).collect();
        match matrix_shape(&field.ty) {
            Some((columns, rows)) => {
                for c in 0..columns {
                    let location = varying.location + c;
                    text += &format!(
                        "layout(location = {location}) {qualifier}out vec{rows} shadelab_{}_{c};\n",
                        field.name
                    );
                    let value = unpack(&format!("vec{rows}"), &slots[c as usize..]);
                    body += &format!("    shadelab_{}_{c} = {value};\n", field.name);
                }
            }
            None => {
                text +=
                    &format!("layout(location = {}) {qualifier}out {} {};\n", varying.location, field.ty, field.name);
                body += &format!("    {} = {};\n", field.name, unpack(&field.ty, &slots));
            }
        }
    }
    text + "void main() {\n" + &body + "}\n"
}
