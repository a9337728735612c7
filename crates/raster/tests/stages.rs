//! Geometry and tessellation shaders on the CPU renderer: their compute
//! stages run by the interpreter (`shadelab_raster::user`), on the test
//! shaders of `crates/glsl/tests/{geometry,tessellation}/` (written for
//! these tests), checked against exact expectations — the same ones the
//! GPU renderer's tests (crates/agreement/tests/{geometry,tessellation}.rs) meet.

use std::path::{Path, PathBuf};

use glam::UVec2;
use shadelab_raster::{RenderOptions, Target};
use shadelab_scene::Scene;

/// A test shader folder: `geometry` or `tessellation`.
fn shaders(kind: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../glsl/tests").join(kind)
}

/// A scene of `prelude` and `body`, where `@file` is a test shader of
/// `kind`, written into a scratch folder for test `name`.
fn scene(kind: &str, name: &str, prelude: &str, body: &str) -> Scene {
    let dir = shadelab_testkit::scratch!("stages", name);
    let quoted = |word: &str| match word.strip_prefix('@') {
        Some(file) => format!("\"{}\"", shaders(kind).join(file).display()),
        None => word.to_string(),
    };
    let glib = format!("##OpenGL GLIB\n{prelude}\n{body}\n");
    let glib: Vec<String> = glib.lines().map(|l| l.split(' ').map(quoted).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(dir.join("s.glib"), glib.join("\n")).unwrap();
    Scene::load(dir.join("s.glib"), &Default::default()).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn geometry(name: &str, body: &str) -> Scene {
    scene("geometry", name, "Perspective 70\nLookAt 0 0 3  0 0 0  0 1 0", body)
}

fn tessellation(name: &str, body: &str) -> Scene {
    scene("tessellation", name, "Ortho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0", body)
}

const OPTIONS: RenderOptions = RenderOptions { size: Some(UVec2::splat(96)), samples: 1 };

/// The CPU's image of `scene` and the triangles it drew.
fn render(scene: &Scene) -> (Target, u64) {
    let (image, stats) = shadelab_raster::render_counted(scene, &OPTIONS).unwrap_or_else(|e| panic!("{e}"));
    (image, stats.triangles)
}

fn differing(a: &Target, b: &Target) -> usize {
    (0..a.height())
        .flat_map(|y| (0..a.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| a.pixel(x, y) != b.pixel(x, y))
        .count()
}

fn lit(t: &Target) -> usize {
    (0..t.height()).flat_map(|y| (0..t.width()).map(move |x| (x, y))).filter(|&(x, y)| t.pixel(x, y)[0] > 100).count()
}

#[test]
fn a_pass_through_geometry_shader_draws_the_image_drawn_without_one_bit_for_bit() {
    let with =
        geometry("pass", "Vertex @pass.vert\nGeometry @pass.geom\nFragment @pass.frag\nProgram P\nSphere 1 24 24");
    let without = geometry("direct", "Vertex @direct.vert\nFragment @pass.frag\nProgram P\nSphere 1 24 24");
    let ((a, triangles), (b, plain)) = (render(&with), render(&without));
    assert!(lit(&b) > 1000, "the sphere is drawn ({} lit pixels)", lit(&b));
    assert_eq!(triangles, plain, "one emitted triangle per input triangle");
    assert_eq!(differing(&a, &b), 0, "pixels differ");
}

#[test]
fn strips_keep_opengls_provoking_vertex_the_last_or_with_provokingvertex_first_the_first() {
    for (provoking, lower_left, upper_right) in [("", 128, 191), ("ProvokingVertex first\n", 0, 64)] {
        let body =
            format!("{provoking}Vertex @object.vert\nGeometry @strip.geom\nFragment @index.frag\nProgram P\n{HALF}");
        let (image, triangles) = render(&geometry("strip", &body));
        assert_eq!(triangles, 2, "a strip of four vertices is two triangles");
        assert_eq!(image.pixel(5, 90)[0], lower_left, "{provoking}lower left");
        assert_eq!(image.pixel(90, 5)[0], upper_right, "{provoking}upper right");
    }
}

/// The lower-left half of the window, as one triangle, seen through Ortho.
const HALF: &str = "Ortho -1 1 -1 1\nTriangles [-1 -1 0] [1 -1 0] [-1 1 0]";

#[test]
fn an_exploding_shader_emits_its_copies_and_drops_what_exceeds_max_vertices() {
    let body = format!(
        "Vertex @object.vert\nGeometry @explode.geom\nFragment @copies.frag\nProgram P uExplode .25 uCopies 5\n{HALF}"
    );
    let (image, triangles) = render(&geometry("explode", &body));
    // 5 copies asked, 12 vertices declared: 4 triangles, the fifth dropped.
    assert_eq!(triangles, 4);
    // The nearest copy (k = 3) wins the depth test: green 3/4.
    assert_eq!(image.pixel(10, 80)[..3], [255, 191, 0], "{:?}", image.pixel(10, 80));
}

#[test]
fn an_ext_shader_takes_its_primitives_from_the_glib_file() {
    let body = "GeometryInput gl_triangles\nGeometryOutput gl_triangle_strip\n\
                Vertex @ext.vert\nGeometry @ext.geom\nFragment @ext.frag\nProgram P\nSphere 1 16 16";
    let (image, _) = render(&geometry("ext", body));
    assert!(image.pixel(48, 48)[2] > 200, "facing the eye, the normal is +z: {:?}", image.pixel(48, 48));
}

#[test]
fn a_geometry_shader_drawing_lines_is_refused_by_name() {
    let body = "Vertex @object.vert\nGeometry @hedgehog.geom\nFragment @color.frag\nProgram P uLength .2\nSphere 1 8 8";
    let error = shadelab_raster::render(&geometry("hedgehog", body), &OPTIONS).expect_err("lines").to_string();
    assert!(error.contains("emits line_strip") && error.contains("--renderer gpu"), "{error}");
}

#[test]
fn a_shape_of_another_primitive_than_the_shader_takes_is_refused_as_opengl_refuses_the_draw() {
    let body = "Vertex @object.vert\nGeometry @silhouette.geom\nFragment @color.frag\nProgram P\nSphere 1 8 8";
    let error = shadelab_raster::render(&geometry("mismatch", body), &OPTIONS).expect_err("refused").to_string();
    assert!(error.contains("takes triangles_adjacency, but the shape is drawn as Triangles"), "{error}");
    assert!(error.contains("ObjAdj"), "the hint: {error}");
}

#[test]
fn a_runaway_loop_in_a_geometry_shader_is_an_error_at_its_line() {
    let dir = shadelab_testkit::scratch!("stages", "runaway");
    let geom = "#version 330 compatibility\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n\
                uniform int uStep;\nout vec3 gColor;\nvoid main() {\n    for (int i = 0; i < 10; i += uStep) { }\n    gColor = vec3(1.);\n    EmitVertex();\n}\n";
    std::fs::write(dir.join("hang.geom"), geom).unwrap();
    let body = format!(
        "Vertex @object.vert\nGeometry \"{}\"\nFragment @color.frag\nProgram P uStep 0\nSphere 1 4 4",
        dir.join("hang.geom").display()
    );
    let error = shadelab_raster::render(&geometry("runaway", &body), &OPTIONS).expect_err("a runaway loop").to_string();
    assert!(error.contains("hang.geom:7"), "{error}");
}

const TRIANGLE: &str = "Triangles [-1 -1 0] [1 -1 0] [-1 1 0]";

#[test]
fn a_flat_patch_at_levels_3_and_5_makes_the_specs_31_triangles_and_the_untessellated_image() {
    let body = format!(
        "Vertex @patch.vert\nTessControl @levels.tcs\nTessEvaluation @flat.tes\nFragment @orange.frag\n\
         Program P uOuter 3 uInner 5\n{TRIANGLE}"
    );
    let (image, triangles) = render(&tessellation("flat", &body));
    assert_eq!(triangles, 31);
    let direct = format!("Vertex @direct.vert\nFragment @orange.frag\nProgram P\n{TRIANGLE}");
    let (plain, _) = render(&tessellation("flat-direct", &direct));
    assert!(lit(&plain) > 4000, "{} pixels", lit(&plain));
    assert_eq!(differing(&image, &plain), 0, "the tessellated patch covers what the triangle covers");
}

#[test]
fn a_geometry_shader_after_tessellation_sees_the_tessellated_triangles() {
    let stages = "Vertex @patch.vert\nTessControl @levels.tcs\nTessEvaluation @flat.tes\nGeometry @shrink.geom\n\
                  Fragment @orange.frag";
    let (image, triangles) =
        render(&tessellation("tess-geometry", &format!("{stages}\nProgram P uOuter 3 uInner 5 uShrink 1\n{TRIANGLE}")));
    assert_eq!(triangles, 31);
    let direct = format!("Vertex @direct.vert\nFragment @orange.frag\nProgram P\n{TRIANGLE}");
    let (plain, _) = render(&tessellation("tess-geometry-direct", &direct));
    assert_eq!(differing(&image, &plain), 0, "a pass-through geometry shader after tessellation changes nothing");
    let shrunk = format!("{stages}\nProgram P uOuter 3 uInner 5 uShrink .5\n{TRIANGLE}");
    let (gaps, _) = render(&tessellation("tess-geometry-shrunk", &shrunk));
    // Each of the 31 triangles halved: about a quarter of the area.
    let (a, b) = (lit(&gaps), lit(&plain));
    assert!(a * 3 < b && a * 6 > b, "{a} of {b} pixels");
}

#[test]
fn isolines_are_refused_by_name() {
    let body = "NumPatchVertices 4\nVertex @patch.vert\nTessControl @quad.tcs\nTessEvaluation @isolines.tes\n\
                Fragment @orange.frag\nProgram P uLevel 4\n\
                glBegin gl_patches\nglVertex -1 -1 0\nglVertex 1 -1 0\nglVertex 1 1 0\nglVertex -1 1 0\nglEnd";
    let error = shadelab_raster::render(&tessellation("isolines", body), &OPTIONS).expect_err("lines").to_string();
    assert!(error.contains("isolines or points") && error.contains("--renderer gpu"), "{error}");
}
