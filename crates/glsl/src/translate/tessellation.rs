//! The tessellation stages (the design is told in [`crate::geometry_stage`]):
//! a program's control and evaluation [`StageEdits`] in; out, the control
//! shader as a compute shader (one invocation per patch, which runs the
//! user's `main` once per output vertex, `gl_InvocationID` 0, 1, …, and
//! writes the patch's record) and the evaluation shader as the vertex
//! stage of the draw of the vertices the tessellator generated (each reads
//! its patch's record and its `gl_TessCoord`).
//!
//! A patch record is `2 + patch slots + N · vertex slots` vec4s: slot 0
//! the outer levels, slot 1 the inner ones, then each `patch out` the
//! evaluation shader reads, then for each of the N output vertices its
//! `gl_Position` and each per-vertex output it reads.

use super::compute::{self, Record, RecordField};
use super::edits::StageEdits;
use super::emit::{self, MappedText};
use super::link::{Linkage, UserInterface, matrix_shape};
use crate::Error;
use shadelab_geometry::tessellation::{Domain, Spacing, TessLayout};

/// The most vertices a patch has (`GL_MAX_PATCH_VERTICES`, OpenGL's minimum).
pub(crate) const MAX_PATCH_VERTICES: u32 = 32;

/// A control shader's `layout(vertices = N) out;` or an evaluation
/// shader's `layout(quads, fractional_odd_spacing, cw, point_mode) in;`,
/// noted in `s.geometry`.
pub(super) fn layout(
    s: &mut StageEdits,
    statement: &[usize],
    storage: Option<&'static str>,
    inner: Option<std::ops::Range<usize>>,
) -> Result<(), Error> {
    let Some(inner) = inner else {
        return Err(s.err(statement[0], "expected `layout(…) in;` or `layout(…) out;`"));
    };
    let words: Vec<usize> = statement[inner].iter().copied().filter(|&i| s.text(i) != ",").collect();
    let control = s.stage == super::edits::StageKind::TessControl;
    let mut m = 0;
    while m < words.len() {
        let (i, word) = (words[m], s.text(words[m]).to_string());
        let at = s.tokens[i].start;
        match (control, storage, word.as_str()) {
            (true, Some("out"), "vertices") => {
                let value = (words.get(m + 1).map(|&j| s.text(j)) == Some("=")).then(|| words.get(m + 2)).flatten();
                let n = value.and_then(|&v| super::preprocess::integer(&s.defines, s.text(v)));
                match n {
                    Some(n) if (1..=i64::from(MAX_PATCH_VERTICES)).contains(&n) => {
                        s.geometry.output_vertices = Some((n as u32, at));
                    }
                    _ => {
                        let message = format!("`vertices = N` takes a whole number from 1 to {MAX_PATCH_VERTICES}");
                        return Err(s.err(i, message));
                    }
                }
                m += 3;
                continue;
            }
            (false, Some("in"), w) if layout_word(w).is_some() => s.geometry.tess.push((word, at)),
            _ => {
                let expected = if control {
                    "`layout(vertices = N) out;`"
                } else {
                    "triangles, quads, isolines, equal_spacing, fractional_even_spacing, fractional_odd_spacing, cw, ccw \
                     or point_mode in `layout(…) in;`"
                };
                return Err(s.err(i, format!("`{word}` is not a {} layout: expected {expected}", s.stage_name())));
            }
        }
        m += 1;
    }
    Ok(())
}

/// What one evaluation layout word sets.
enum LayoutWord {
    Domain(Domain),
    Spacing(Spacing),
    Clockwise(bool),
    PointMode,
}

fn layout_word(word: &str) -> Option<LayoutWord> {
    Some(match word {
        "triangles" => LayoutWord::Domain(Domain::Triangles),
        "quads" => LayoutWord::Domain(Domain::Quads),
        "isolines" => LayoutWord::Domain(Domain::Isolines),
        "equal_spacing" => LayoutWord::Spacing(Spacing::Equal),
        "fractional_even_spacing" => LayoutWord::Spacing(Spacing::FractionalEven),
        "fractional_odd_spacing" => LayoutWord::Spacing(Spacing::FractionalOdd),
        "cw" => LayoutWord::Clockwise(true),
        "ccw" => LayoutWord::Clockwise(false),
        "point_mode" => LayoutWord::PointMode,
        _ => return None,
    })
}

/// The evaluation shader's layout (equal spacing and `ccw` unless it says
/// otherwise; the domain it must name) and the control shader's output
/// vertex count (which it must give); the array lengths are noted in both.
pub(super) fn resolve(c: &mut StageEdits, e: &mut StageEdits) -> Result<(TessLayout, u32), Error> {
    let Some((n, _)) = c.geometry.output_vertices else {
        let message = "the tessellation control shader gives no `layout(vertices = N) out;`";
        return Err(Error::at(c.source, c.main_at.unwrap_or(0), message));
    };
    let mut layout =
        TessLayout { domain: Domain::Triangles, spacing: Spacing::Equal, clockwise: false, point_mode: false };
    let mut domain = false;
    for (word, _) in &e.geometry.tess {
        match layout_word(word) {
            Some(LayoutWord::Domain(d)) => (layout.domain, domain) = (d, true),
            Some(LayoutWord::Spacing(s)) => layout.spacing = s,
            Some(LayoutWord::Clockwise(cw)) => layout.clockwise = cw,
            Some(LayoutWord::PointMode) => layout.point_mode = true,
            None => {}
        }
    }
    if !domain {
        let message =
            "the tessellation evaluation shader names no domain: add `layout(triangles) in;` (or quads, isolines)";
        return Err(Error::at(e.source, e.main_at.unwrap_or(0), message));
    }
    c.geometry.input_vertices = MAX_PATCH_VERTICES;
    e.geometry.input_vertices = n;
    Ok((layout, n))
}

/// A patch record's layout.
pub(super) struct PatchRecord {
    /// `patch out` values, from slot 2.
    pub patch: Record,
    /// Per output vertex: `gl_Position` at 0, then the per-vertex outputs.
    pub point: Record,
    /// Output vertices.
    pub points: u32,
}

impl PatchRecord {
    /// vec4s per patch.
    pub fn slots(&self) -> u32 {
        self.patch.slots + self.points * self.point.slots
    }

    /// The first slot of output vertex `c` (an expression).
    fn point_base(&self, c: &str) -> String {
        format!("{}u + {c} * {}u", self.patch.slots, self.point.slots)
    }
}

/// The patch record: what the evaluation shader reads of the control
/// shader's outputs, linked by name (arrays per vertex, others `patch`).
pub(super) fn patch_record(c: &StageEdits, e: &StageEdits, points: u32) -> Result<PatchRecord, Error> {
    let (mut patch, mut point) = (Vec::new(), Vec::new());
    for input in &e.inputs {
        let Some(output) = c.outputs.iter().find(|o| o.name == input.name) else {
            let message = format!(
                "tessellation evaluation input `{}` is not linked: the control shader ({}) has no output of that name",
                input.name,
                c.source.path.display()
            );
            return Err(Error::at(e.source, input.at, message));
        };
        let element = |ty: &str| ty.split('[').next().unwrap_or("").trim().to_string();
        let (arrays, same) = (input.ty.contains('['), element(&input.ty) == element(&output.ty));
        if arrays != output.ty.contains('[') || !same {
            let (path, line, col) = c.source.place(output.at);
            let message = format!(
                "`{}` is `{}` here but `{}` in the control shader ({}:{line}:{col}); per-vertex values are arrays \
                 in both, `patch` ones in neither",
                input.name,
                input.ty,
                output.ty,
                path.display()
            );
            return Err(Error::at(e.source, input.at, message));
        }
        let value = (input.name.clone(), element(&input.ty), input.at);
        if arrays { point.push(value) } else { patch.push(value) }
    }
    // Patch values start at slot 2 (after the levels): a record with a
    // "position" slot shifted by one.
    let mut patch = Record::new(c, fields(&patch))?;
    for f in &mut patch.fields {
        f.slot += 1;
    }
    patch.slots += 1;
    Ok(PatchRecord { patch, point: Record::new(c, fields(&point))?, points })
}

/// `(name, type, where)` of each value, as [`Record::new`] takes them.
fn fields(values: &[(String, String, usize)]) -> impl Iterator<Item = (&str, &str, usize)> {
    values.iter().map(|(n, t, at)| (n.as_str(), t.as_str(), *at))
}

/// The control shader as a compute shader: one invocation per patch.
pub(super) fn emit_control(
    c: &StageEdits,
    interface: &UserInterface,
    vertex_record: &Record,
    record: &PatchRecord,
) -> MappedText {
    use crate::geometry_stage::{EMITTED_BINDING, PRIMITIVES_BINDING, RECORDS_BINDING};
    let buffers = [
        compute::storage(RECORDS_BINDING, "readonly ", "Records", "vec4"),
        compute::storage(PRIMITIVES_BINDING, "readonly ", "Primitives", "uint"),
        compute::storage(EMITTED_BINDING, "", "Patches", "vec4"),
    ];
    let mut out =
        compute::opening(c, interface, " (the tessellation control stage, run as a compute shader)", &buffers);
    emit::declarations(&mut out, c, interface, &Linkage::default());
    let (p, n) = (MAX_PATCH_VERTICES, record.points);
    out.generated(&format!(
        "struct ShadelabPerVertex {{ vec4 shadelab_Position; float shadelab_PointSize; }};\n\
         ShadelabPerVertex shadelab_gl_in[{p}];\nShadelabPerVertex shadelab_gl_out[{n}];\n\
         float shadelab_TessLevelOuter[4];\nfloat shadelab_TessLevelInner[2];\n\
         uint shadelab_PrimitiveID;\nuint shadelab_InvocationID;\nvec4 shadelab_Position;\n\
         void shadelab_barrier() {{}}\n// ---- user code ----\n"
    ));
    emit::user_code(&mut out, c, &Linkage::default());
    let slots = vertex_record.slots;
    out.generated(&format!(
        "\n// ---- generated entry point ----\nvoid main() {{\n    uint p = gl_GlobalInvocationID.x;\n\
         \x20   if (p >= shadelab_geometry.primitiveCount) {{ return; }}\n\
         \x20   shadelab_PrimitiveID = shadelab_geometry.firstPrimitive + p;\n\
         \x20   uint count = min(shadelab_geometry.patchVertices, {p}u);\n\
         \x20   for (uint k = 0u; k < count; k++) {{\n\
         \x20       uint r = shadelab_Primitives.data[shadelab_PrimitiveID * shadelab_geometry.patchVertices + k] * {slots}u;\n\
         \x20       shadelab_gl_in[k] = ShadelabPerVertex(shadelab_Records.data[r], 1.);\n"
    ));
    for field in &vertex_record.fields {
        let value = compute::unpack(&field.ty, &compute::field_slots(field, "shadelab_Records", "r"));
        out.generated(&format!("        {}[k] = {value};\n", field.name));
    }
    out.generated(&format!(
        "    }}\n    for (int l = 0; l < 4; l++) {{ shadelab_TessLevelOuter[l] = 0.; }}\n\
         \x20   shadelab_TessLevelInner[0] = 0.;\n    shadelab_TessLevelInner[1] = 0.;\n\
         \x20   for (uint id = 0u; id < {n}u; id++) {{\n        shadelab_InvocationID = id;\n\
         \x20       shadelab_gl_out[id] = ShadelabPerVertex(vec4(0., 0., 0., 1.), 1.);\n"
    ));
    emit::initializers_and_main(&mut out, c);
    let total = record.slots();
    out.generated(&format!(
        "    }}\n    uint t = shadelab_PrimitiveID * {total}u;\n\
         \x20   shadelab_Patches.data[t] = vec4(shadelab_TessLevelOuter[0], shadelab_TessLevelOuter[1], \
         shadelab_TessLevelOuter[2], shadelab_TessLevelOuter[3]);\n\
         \x20   shadelab_Patches.data[t + 1u] = vec4(shadelab_TessLevelInner[0], shadelab_TessLevelInner[1], 0., 0.);\n"
    ));
    store_fields(&mut out, &record.patch.fields, "t", "");
    out.generated(&format!(
        "    for (uint c = 0u; c < {n}u; c++) {{\n        uint v = t + {};\n",
        record.point_base("c")
    ));
    out.generated("        shadelab_Patches.data[v] = shadelab_gl_out[c].shadelab_Position;\n");
    store_fields(&mut out, &record.point.fields, "v", "[c]");
    out.generated("    }\n}\n");
    out
}

/// Stores `fields` (their values `NAME{index}`) at record slot `base + slot`.
fn store_fields(out: &mut MappedText, fields: &[RecordField], base: &str, index: &str) {
    for field in fields {
        for (k, value) in compute::pack(&field.ty, &format!("{}{index}", field.name)).into_iter().enumerate() {
            out.generated(&format!("    shadelab_Patches.data[{base} + {}u] = {value};\n", field.slot + k as u32));
        }
    }
}

use crate::geometry_stage::PATCHES_BINDING;

/// The evaluation shader as the vertex stage of the generated vertices:
/// `gl_TessCoord` at location 0, the patch at location 1, the patch's
/// record read from group 1; its outputs linked to the fragment shader.
pub(super) fn emit_evaluation(
    e: &StageEdits,
    interface: &UserInterface,
    linkage: &Linkage,
    record: &PatchRecord,
) -> MappedText {
    let mut out = emit::header(e, interface, " (the tessellation evaluation stage, run as a vertex shader)");
    out.generated(&format!(
        "layout(set = 1, binding = {PATCHES_BINDING}, std430) readonly buffer ShadelabPatches {{ vec4 data[]; }} \
         shadelab_Patches;\nlayout(location = 0) in vec3 shadelab_coord;\nlayout(location = 1) in uint shadelab_patch;\n"
    ));
    emit::declarations(&mut out, e, interface, linkage);
    let n = record.points;
    out.generated(&format!(
        "struct ShadelabPerVertex {{ vec4 shadelab_Position; float shadelab_PointSize; }};\n\
         ShadelabPerVertex shadelab_gl_in[{n}];\nconst int shadelab_PatchVerticesIn = {n};\n\
         float shadelab_TessLevelOuter[4];\nfloat shadelab_TessLevelInner[2];\n\
         vec3 shadelab_TessCoord;\nuint shadelab_PrimitiveID;\n// ---- user code ----\n"
    ));
    emit::user_code(&mut out, e, linkage);
    out.generated("\n// ---- generated entry point ----\nvoid main() {\n");
    load_patch(&mut out, record);
    emit::initializers_and_main(&mut out, e);
    for output in &e.outputs {
        for col in 0..matrix_shape(&output.ty).map_or(0, |(columns, _)| columns) {
            out.generated(&format!("    shadelab_{0}_{col} = {0}[{col}];\n", output.name));
        }
    }
    // OpenGL's clip depth [-w, w] to wgpu's [0, w]: z' = (z + w) / 2.
    out.generated("    gl_Position.z = 0.5 * (gl_Position.z + gl_Position.w);\n}\n");
    out
}

use crate::geometry_stage::GENERATED_BINDING;

/// The evaluation shader as a compute shader, for a geometry shader after
/// it: one invocation per generated vertex, its outputs the geometry shader
/// reads written as a vertex record (see [`compute::vertex_record`]).
pub(super) fn emit_evaluation_compute(
    e: &StageEdits,
    interface: &UserInterface,
    record: &PatchRecord,
    vertex_record: &Record,
) -> MappedText {
    use crate::geometry_stage::{EMITTED_BINDING, RECORDS_BINDING};
    let buffers = [
        compute::storage(RECORDS_BINDING, "", "Records", "vec4"),
        compute::storage(GENERATED_BINDING, "readonly ", "Generated", "uvec4"),
        compute::storage(EMITTED_BINDING, "readonly ", "Patches", "vec4"),
    ];
    let what = " (the tessellation evaluation stage, run as a compute shader)";
    let mut out = compute::opening(e, interface, what, &buffers);
    emit::declarations(&mut out, e, interface, &Linkage::default());
    let n = record.points;
    out.generated(&format!(
        "struct ShadelabPerVertex {{ vec4 shadelab_Position; float shadelab_PointSize; }};\n\
         ShadelabPerVertex shadelab_gl_in[{n}];\nconst int shadelab_PatchVerticesIn = {n};\n\
         float shadelab_TessLevelOuter[4];\nfloat shadelab_TessLevelInner[2];\n\
         vec3 shadelab_TessCoord;\nuint shadelab_PrimitiveID;\nvec4 shadelab_Position;\n// ---- user code ----\n"
    ));
    emit::user_code(&mut out, e, &Linkage::default());
    out.generated(
        "\n// ---- generated entry point ----\nvoid main() {\n    uint i = gl_GlobalInvocationID.x;\n\
         \x20   if (i >= shadelab_geometry.vertexCount) { return; }\n    uvec4 g = shadelab_Generated.data[i];\n\
         \x20   vec3 shadelab_coord = uintBitsToFloat(g.xyz);\n    uint shadelab_patch = g.w;\n",
    );
    load_patch(&mut out, record);
    out.generated("    shadelab_Position = vec4(0., 0., 0., 1.);\n");
    emit::initializers_and_main(&mut out, e);
    compute::store_record(&mut out, vertex_record);
    out.generated("}\n");
    out
}

/// The start of an evaluation stage's `main`: `gl_TessCoord`, the patch,
/// its levels, `patch` values and output vertices from its record (the
/// coordinate in `shadelab_coord`, the patch in `shadelab_patch`).
fn load_patch(out: &mut MappedText, record: &PatchRecord) {
    let n = record.points;
    out.generated(&format!(
        "    shadelab_TessCoord = shadelab_coord;\n\
         \x20   shadelab_PrimitiveID = shadelab_patch;\n    uint t = shadelab_patch * {}u;\n\
         \x20   vec4 outer = shadelab_Patches.data[t];\n    vec4 inner = shadelab_Patches.data[t + 1u];\n\
         \x20   for (int l = 0; l < 4; l++) {{ shadelab_TessLevelOuter[l] = outer[l]; }}\n\
         \x20   shadelab_TessLevelInner[0] = inner.x;\n    shadelab_TessLevelInner[1] = inner.y;\n",
        record.slots()
    ));
    for field in &record.patch.fields {
        let value = compute::unpack(&field.ty, &compute::field_slots(field, "shadelab_Patches", "t"));
        out.generated(&format!("    {} = {value};\n", field.name));
    }
    out.generated(&format!(
        "    for (uint c = 0u; c < {n}u; c++) {{\n        uint v = t + {};\n\
         \x20       shadelab_gl_in[c] = ShadelabPerVertex(shadelab_Patches.data[v], 1.);\n",
        record.point_base("c")
    ));
    for field in &record.point.fields {
        let value = compute::unpack(&field.ty, &compute::field_slots(field, "shadelab_Patches", "v"));
        out.generated(&format!("        {}[c] = {value};\n", field.name));
    }
    out.generated("    }\n");
}
