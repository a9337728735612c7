//! Tessellation shaders on the GPU: the control stage as a compute pass,
//! OpenGL's tessellator on the CPU, the evaluation stage as the draw's
//! vertex stage; the shaders of `crates/glsl/tests/tessellation/` (written
//! for these tests) in GLIB scenes, checked against exact expectations.

mod common;

use std::path::{Path, PathBuf};

use glam::UVec2;
use shadelab_raster::{RenderOptions, Target};
use shadelab_scene::Scene;

fn shaders() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../glsl/tests/tessellation")
}

/// A scene of `body` (`@file`: a test shader) in a scratch folder.
fn scene(name: &str, body: &str) -> Scene {
    let dir = shadelab_testkit::scratch!("tessellation", name);
    common::scene_with_shaders(&dir, &shaders(), "Ortho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0", body)
}

/// The render of `scene`, the primitives tessellated and draw 0's levels.
fn render(name: &str, scene: &Scene) -> Option<(Target, u64, Vec<[f32; 6]>)> {
    let mut renderer = common::renderer(name)?;
    let options = RenderOptions { size: Some(UVec2::splat(96)), samples: 1 };
    let prepared = renderer.prepare(scene, &options).unwrap_or_else(|e| panic!("{e}"));
    renderer.frame(&prepared, false).unwrap_or_else(|e| panic!("{e}"));
    let image = renderer.read(&prepared).unwrap();
    let levels = prepared.tessellation_levels(0).unwrap_or_default();
    Some((image, prepared.tessellated_primitives(), levels))
}

const TRIANGLE: &str = "Triangles [-1 -1 0] [1 -1 0] [-1 1 0]";

fn differing(a: &Target, b: &Target) -> usize {
    (0..a.height())
        .flat_map(|y| (0..a.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| a.pixel(x, y) != b.pixel(x, y))
        .count()
}

#[test]
fn a_flat_patch_at_levels_3_and_5_makes_the_specs_31_triangles_and_the_untessellated_image() {
    let body = format!(
        "Vertex @patch.vert\nTessControl @levels.tcs\nTessEvaluation @flat.tes\nFragment @orange.frag\n\
         Program P uOuter 3 uInner 5\n{TRIANGLE}"
    );
    let Some((image, primitives, levels)) = render("flat", &scene("flat", &body)) else { return };
    assert_eq!(levels, [[3.0, 3.0, 3.0, 0.0, 5.0, 0.0]], "the control shader's levels");
    assert_eq!(primitives, 31);
    let direct = format!("Vertex @direct.vert\nFragment @orange.frag\nProgram P\n{TRIANGLE}");
    let Some((plain, _, _)) = render("flat", &scene("flat-direct", &direct)) else { return };
    let lit = (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| plain.pixel(x, y)[0] == 255).count();
    assert!(lit > 4000, "{lit} pixels");
    assert_eq!(differing(&image, &plain), 0, "the tessellated patch covers what the triangle covers");
}

#[test]
fn immediate_mode_patches_of_four_make_a_grid_of_quads() {
    for (level, triangles) in [(1.0, 2), (3.0, 18), (4.0, 32)] {
        let body = format!(
            "NumPatchVertices 4\nVertex @patch.vert\nTessControl @quad.tcs\nTessEvaluation @quad.tes\n\
             Fragment @orange.frag\nProgram P uLevel {level}\n\
             glBegin gl_patches\nglVertex -1 -1 0\nglVertex 1 -1 0\nglVertex 1 1 0\nglVertex -1 1 0\nglEnd"
        );
        let Some((image, primitives, _)) = render("quads", &scene("quads", &body)) else { return };
        // fractional_odd_spacing: 3 and 4 round to 3 and 5.
        let expected = match level as u32 {
            4 => 50,
            _ => triangles,
        };
        assert_eq!(primitives, expected, "level {level}");
        assert!((0..96).all(|y| (0..96).all(|x| image.pixel(x, y)[..3] == [255, 128, 0])), "the quad fills the window");
    }
}

#[test]
fn isolines_draw_lines_of_constant_v() {
    let body = "NumPatchVertices 4\nVertex @patch.vert\nTessControl @quad.tcs\nTessEvaluation @isolines.tes\n\
                Fragment @orange.frag\nProgram P uLevel 4\n\
                glBegin gl_patches\nglVertex -1 -1 0\nglVertex 1 -1 0\nglVertex 1 1 0\nglVertex -1 1 0\nglEnd";
    let Some((image, primitives, _)) = render("isolines", &scene("isolines", body)) else { return };
    assert_eq!(primitives, 16, "4 lines of 4 segments");
    // Lines at v = 0, 1/4, 1/2, 3/4: rows 95, 72, 48, 24 or so are lit.
    let lit_rows = (0..96).filter(|&y| (0..96).filter(|&x| image.pixel(x, y)[0] == 255).count() > 80).count();
    assert_eq!(lit_rows, 4, "four horizontal lines");
}

#[test]
fn a_shape_without_patches_is_tessellated_as_patches_of_three() {
    let body = "Vertex @patch.vert\nTessControl @levels.tcs\nTessEvaluation @flat.tes\nFragment @orange.frag\n\
                Program P uOuter 2 uInner 2\nSphere 1 8 8";
    let scene = scene("sphere", body);
    let triangles = scene.objects[0].mesh.triangle_count() as u64;
    let Some((_, primitives, levels)) = render("sphere", &scene) else { return };
    assert_eq!(levels.len() as u64, triangles);
    assert_eq!(primitives, 6 * triangles, "level 2: six triangles a patch");
}

#[test]
fn a_geometry_shader_after_tessellation_sees_the_tessellated_triangles() {
    let stages = "Vertex @patch.vert\nTessControl @levels.tcs\nTessEvaluation @flat.tes\nGeometry @shrink.geom\n\
                  Fragment @orange.frag";
    let whole = format!("{stages}\nProgram P uOuter 3 uInner 5 uShrink 1\n{TRIANGLE}");
    let Some((image, primitives, _)) = render("tess-geometry", &scene("tess-geometry", &whole)) else { return };
    assert_eq!(primitives, 31);
    let direct = format!("Vertex @direct.vert\nFragment @orange.frag\nProgram P\n{TRIANGLE}");
    let Some((plain, _, _)) = render("tess-geometry", &scene("tess-geometry-direct", &direct)) else { return };
    assert_eq!(differing(&image, &plain), 0, "a pass-through geometry shader after tessellation changes nothing");
    let shrunk = format!("{stages}\nProgram P uOuter 3 uInner 5 uShrink .5\n{TRIANGLE}");
    let Some((gaps, _, _)) = render("tess-geometry", &scene("tess-geometry-shrunk", &shrunk)) else { return };
    let lit = |t: &Target| {
        (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| t.pixel(x, y)[0] == 255).count()
    };
    // Each of the 31 triangles halved: about a quarter of the area.
    let (a, b) = (lit(&gaps), lit(&plain));
    assert!(a * 3 < b && a * 6 > b, "{a} of {b} pixels");
}
