//! Programs with a geometry shader (`tests/geometry/`, shaders written for
//! these tests): each translates into its compute stages and the generated
//! vertex stage, all valid for naga, with the layout, records and
//! reflection the emulation needs; bad input fails at the user's line.

use std::path::PathBuf;

use shadelab_glsl::geometry::{InputPrimitive, OutputPrimitive};
use shadelab_glsl::{GeometryPrimitives, Program, Source};

fn source(name: &str) -> Source {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/geometry").join(name);
    Source::read(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn translate(vert: &str, geom: &str, frag: &str, given: GeometryPrimitives) -> Result<Program, String> {
    shadelab_glsl::translate_geometry(&source(vert), &source(geom), &source(frag), &given).map_err(|e| e.to_string())
}

fn translated(vert: &str, geom: &str, frag: &str) -> Program {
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
