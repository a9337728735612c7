//! Programs with tessellation shaders (`tests/tessellation/`, shaders
//! written for these tests): each translates into its compute stages and
//! the evaluation stage, valid for naga, with the layout and records the
//! emulation needs; bad input fails at the user's line.

use std::path::PathBuf;

use shadelab_geometry::tessellation::{Domain, Spacing};
use shadelab_glsl::{ShaderProgram, Source};

fn source(name: &str) -> Source {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tessellation").join(name);
    Source::read(&shadelab_files::DiskFiles, &path).unwrap_or_else(|e| panic!("{e}"))
}

fn translate(control: &Source, evaluation: &Source) -> Result<ShaderProgram, String> {
    shadelab_glsl::translate_tessellation(&source("patch.vert"), control, evaluation, &source("orange.frag"))
        .map_err(|e| e.to_string())
}

#[test]
fn the_test_programs_translate_with_their_layouts() {
    let cases = [
        ("levels.tcs", "flat.tes", 3, Domain::Triangles, Spacing::Equal, 2 + 1 + 3 * 2),
        ("quad.tcs", "quad.tes", 4, Domain::Quads, Spacing::FractionalOdd, 2 + 4),
        ("quad.tcs", "isolines.tes", 4, Domain::Isolines, Spacing::Equal, 2 + 4),
    ];
    for (control, evaluation, points, domain, spacing, slots) in cases {
        let p = translate(&source(control), &source(evaluation)).unwrap_or_else(|e| panic!("{evaluation}: {e}"));
        let t = p.tessellation.as_ref().expect("tessellation stages");
        assert_eq!((t.output_vertices, t.layout.domain, t.layout.spacing), (points, domain, spacing), "{evaluation}");
        assert_eq!(t.patch_slots, slots, "{evaluation}: levels, patch values, then each vertex's");
    }
}

#[test]
fn bad_tessellation_shaders_are_refused_at_the_users_line() {
    let tcs = std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tessellation/levels.tcs"))
        .unwrap();
    let tes =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tessellation/flat.tes")).unwrap();
    let cases = [
        (tcs.replace("layout(vertices = 3) out;", ""), tes.clone(), "no `layout(vertices = N) out;`"),
        (
            tcs.replace("vertices = 3", "vertices = 40"),
            tes.clone(),
            "bad.tcs:4:8: `vertices = N` takes a whole number from 1 to 32",
        ),
        (tcs.clone(), tes.replace("layout(triangles, equal_spacing, ccw) in;", "layout(ccw) in;"), "names no domain"),
        (
            tcs.clone(),
            tes.replace("equal_spacing", "even_spacing"),
            "bad.tes:4:19: `even_spacing` is not a tessellation evaluation layout",
        ),
        (
            tcs.replace("patch out float tcScale;", "out float tcScale[];")
                .replace("tcScale = 1.;", "tcScale[0] = 1.;"),
            tes.clone(),
            "`tcScale` is `float` here but `float[]` in the control shader",
        ),
        (
            tcs.clone(),
            tes.replace("in vec3 tcPosition[];", "in vec3 tcPosition[];\nin vec3 tcNormal[];"),
            "tessellation evaluation input `tcNormal` is not linked",
        ),
    ];
    for (control, evaluation, expected) in cases {
        let error =
            translate(&Source::new("bad.tcs", control), &Source::new("bad.tes", evaluation)).expect_err("refused");
        assert!(error.contains(expected), "expected {expected:?}, got {error}");
    }
}

#[test]
fn a_geometry_shader_may_follow_the_tessellation_shaders() {
    let given = shadelab_glsl::GeometryPrimitives::default();
    let p = shadelab_glsl::translate_tessellation_geometry(
        &source("patch.vert"),
        &source("levels.tcs"),
        &source("flat.tes"),
        &source("shrink.geom"),
        &source("orange.frag"),
        &given,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let g = p.geometry.as_ref().expect("a geometry stage");
    assert_eq!(g.vertex_slots, 2, "the evaluation shader's position and teCoord");
    assert!(g.vertex.glsl.contains("shadelab_Generated"), "the evaluation stage reads the tessellator's vertices");
    let isolines =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tessellation/flat.tes"))
            .unwrap()
            .replace("triangles, equal_spacing", "isolines, equal_spacing");
    let error = shadelab_glsl::translate_tessellation_geometry(
        &source("patch.vert"),
        &source("levels.tcs"),
        &Source::new("lines.tes", isolines),
        &source("shrink.geom"),
        &source("orange.frag"),
        &given,
    )
    .expect_err("triangles after isolines");
    assert!(
        error
            .to_string()
            .contains("shrink.geom:4:8: the geometry shader takes triangles, but the tessellator makes lines"),
        "{error}"
    );
}
