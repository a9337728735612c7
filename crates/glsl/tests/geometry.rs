//! Programs with a geometry shader (`tests/geometry/`, shaders written for
//! these tests): each translates into its compute stages and the generated
//! vertex stage, all valid for naga, with the layout, records and
//! reflection the emulation needs; bad input fails at the user's line.

use std::path::PathBuf;

use shadelab_glsl::geometry_stage::{InputPrimitive, OutputPrimitive};
use shadelab_glsl::{GeometryPrimitives, ShaderProgram, Source};

fn source(name: &str) -> Source {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/geometry").join(name);
    Source::read(&shadelab_files::DiskFiles, &path).unwrap_or_else(|e| panic!("{e}"))
}

fn translate(vert: &str, geom: &str, frag: &str, given: GeometryPrimitives) -> Result<ShaderProgram, String> {
    shadelab_glsl::translate_geometry(&source(vert), &source(geom), &source(frag), &given).map_err(|e| e.to_string())
}

fn translated(vert: &str, geom: &str, frag: &str) -> ShaderProgram {
    translate(vert, geom, frag, GeometryPrimitives::default()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_pass_through_geometry_shader_translates() {
    let p = translated("pass.vert", "pass.geom", "pass.frag");
    let g = p.geometry.as_ref().expect("a geometry stage");
    for stage in [&g.vertex, &g.geometry, &p.vertex, &p.fragment] {
        println!("{}", stage.glsl);
    }
    assert_eq!((g.input, g.output, g.max_vertices), (InputPrimitive::Triangles, OutputPrimitive::TriangleStrip, 3));
    assert_eq!((g.vertex_slots, g.emitted_slots), (3, 3));
}

#[test]
fn every_test_program_translates_with_its_primitives_and_records() {
    use InputPrimitive as I;
    use OutputPrimitive as O;
    let ext = GeometryPrimitives { input: Some(I::Triangles), output: Some(O::TriangleStrip) };
    let cases = [
        ("ext.vert", "ext.geom", "ext.frag", ext, (O::TriangleStrip, 256, 2, 2)),
        ("pass.vert", "shrink.geom", "shaded.frag", GeometryPrimitives::default(), (O::TriangleStrip, 3, 2, 2)),
        ("object.vert", "explode.geom", "copies.frag", GeometryPrimitives::default(), (O::TriangleStrip, 12, 1, 2)),
        ("pass.vert", "hedgehog.geom", "color.frag", GeometryPrimitives::default(), (O::LineStrip, 6, 2, 2)),
        ("object.vert", "centroids.geom", "color.frag", GeometryPrimitives::default(), (O::Points, 1, 1, 2)),
    ];
    for (vert, geom, frag, given, expected) in cases {
        let p = translate(vert, geom, frag, given).unwrap_or_else(|e| panic!("{geom}: {e}"));
        let g = p.geometry.as_ref().unwrap();
        assert_eq!(g.input, I::Triangles, "{geom}");
        assert_eq!((g.output, g.max_vertices, g.vertex_slots, g.emitted_slots), expected, "{geom}");
    }
}

#[test]
fn an_ext_shader_without_max_vertices_is_warned_of_the_bound_it_gets() {
    let given =
        GeometryPrimitives { input: Some(InputPrimitive::Triangles), output: Some(OutputPrimitive::TriangleStrip) };
    let p = translate("ext.vert", "ext.geom", "ext.frag", given).unwrap();
    let warnings: Vec<String> = p.warnings.iter().map(|w| w.headline()).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("ext.geom:8:6: the geometry shader gives no `max_vertices`"), "{}", warnings[0]);
    assert!(warnings[0].contains("up to 256 vertices"), "{}", warnings[0]);
}

#[test]
fn the_uniforms_of_all_three_stages_share_one_block() {
    let p = translated("object.vert", "explode.geom", "copies.frag");
    let names: Vec<&str> = p.reflection.uniforms.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["uExplode", "uCopies"]);
    let v = &p.reflection.varyings;
    assert_eq!((v.len(), v[0].name.as_str(), v[0].flat), (1, "gCopy", true));
    assert!(p.reflection.uses_state, "the geometry shader reads gl_ModelViewProjectionMatrix");
}

/// The error a geometry shader `text` (with pass.vert and shaded.frag) gives.
fn geometry_error(text: &str) -> String {
    let g = Source::new("bad.geom", text);
    let e = shadelab_glsl::translate_geometry(
        &source("pass.vert"),
        &g,
        &source("shaded.frag"),
        &GeometryPrimitives::default(),
    )
    .map(|_| ())
    .expect_err("the shader is refused");
    e.headline()
}

#[test]
fn bad_geometry_shaders_are_refused_at_the_users_line() {
    let head = "#version 330\nlayout(triangles) in;\n";
    let out = "layout(triangle_strip, max_vertices = 3) out;\n";
    let body =
        "out vec3 gNormal;\nvoid main() { gNormal = vNormal[0]; gl_Position = gl_in[0].gl_Position; EmitVertex(); }\n";
    let cases = [
        (
            format!("{head}layout(triangle_strip, max_vertices = 2000) out;\nin vec3 vNormal[];\n{body}"),
            "bad.geom:3:24: `max_vertices = 2000` is more than the 1024 vertices",
        ),
        (format!("{head}{out}in vec3 vNormal;\n{body}"), "bad.geom:4:9: a geometry shader's inputs are arrays"),
        (
            format!("{head}{out}in vec3 vNormal[];\nin vec3 vColor[];\n{body}"),
            "bad.geom:5:9: geometry input `vColor` is not linked: the vertex shader",
        ),
        (
            format!("{head}{out}in vec2 vNormal[];\n{body}"),
            "bad.geom:4:9: `vNormal` is `vec2[]` here but `vec3` in the vertex shader",
        ),
        (format!("#version 330\n{out}in vec3 vNormal[];\n{body}"), "the geometry shader names no input primitive"),
        (
            format!("{head}layout(quads) out;\nin vec3 vNormal[];\n{body}"),
            "bad.geom:3:8: `quads` is not a geometry shader output layout",
        ),
        (
            format!("{head}{out}in vec3 vNormal[];\nout vec3 gNormal;\nvoid main() {{ gl_Layer = 1; }}\n"),
            "bad.geom:6:15: `gl_Layer` is not supported",
        ),
        (
            format!("{head}{out}in vec3 vNormal[];\n{body}")
                .replace("gl_in[0].gl_Position", "gl_in[0].gl_ClipDistance[0]"),
            "`gl_in[i].gl_ClipDistance`",
        ),
    ];
    for (text, expected) in cases {
        let error = geometry_error(&text);
        assert!(error.contains(expected), "expected {expected:?}, got {error:?} for\n{text}");
    }
}
