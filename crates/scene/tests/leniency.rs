//! What glman reads leniently, read the same way, each with a warning that
//! names the file, line and column and what was assumed.

mod common;

use common::{glib, scene};
use glam::Vec4;
use shadelab_scene::{UniformValue, Widget};

/// The warnings without the file name: `line:col: message`.
fn warnings(s: &shadelab_scene::Scene) -> Vec<String> {
    s.warnings.iter().map(|w| w.split_once(".glib:").map_or(w.as_str(), |(_, rest)| rest).to_string()).collect()
}

#[test]
fn numbers_read_as_atof_reads_them() {
    let s = scene(&glib("Translate 0.9. 1.. 1.2.3\nSphere <0.05. 1. 2.>\n"));
    let t = s.objects[0].model.w_axis;
    assert_eq!((t.x, t.y, t.z), (0.9, 1.0, 1.2));
    let slider = s.parameters.iter().find_map(|p| match p.widget {
        Widget::Slider { min, max } => Some((min, max)),
        _ => None,
    });
    assert_eq!(slider, Some((0.05, 2.0)));
    assert_eq!(
        warnings(&s),
        [
            "2:11: `0.9.` reads as 0.9, as glman's atof reads it: the stray `.` is ignored",
            "2:16: `1..` reads as 1, as glman's atof reads it: the stray `.` is ignored",
            "2:20: `1.2.3` reads as 1.2, as glman's atof reads it: the stray `.3` is ignored",
            "3:9: `0.05.` reads as 0.05, as glman's atof reads it: the stray `.` is ignored",
        ]
    );
    // A letter after a number is still refused: more often a typo than a number.
    assert!(common::lower(&glib("Translate 1 2x 3\nSphere\n")).is_err());
    // Commas separate numbers inside sliders and colours.
    let s = scene(&glib("Color {1, .5, 0}\nSphere <-10, -5, 10> 8 8\n"));
    assert_eq!(s.objects[0].color, Vec4::new(1.0, 0.5, 0.0, 1.0));
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
}

#[test]
fn colours_in_brackets_or_braces_or_bare() {
    for written in ["[1 0 0]", "{1 0 0}", "1 0 0", "[1. 0. 0. 1.]"] {
        let s = scene(&glib(&format!("Background {written}\nColor {written}\nSphere\n")));
        assert_eq!(s.background, Vec4::new(1.0, 0.0, 0.0, 1.0), "{written}");
        assert_eq!(s.objects[0].color, Vec4::new(1.0, 0.0, 0.0, 1.0), "{written}");
    }
}

#[test]
fn a_push_never_popped_is_a_warning_and_the_file_draws() {
    let s = scene(&glib("PushMatrix\nPushMatrix\nTranslate 1 0 0\nPopMatrix\nTeapot\n"));
    assert_eq!(s.objects.len(), 1);
    assert_eq!(warnings(&s), ["2:1: PushMatrix is never popped; glman draws the file as it is"]);
}

#[test]
fn missing_numbers_read_as_zero_and_extra_words_are_ignored() {
    let s = scene(&glib("Translate 1 2\nScale 1 2 3 4 extra\nCylinder 1\nSphere\n"));
    let t = s.objects[1].model.w_axis;
    assert_eq!((t.x, t.y, t.z), (1.0, 2.0, 0.0));
    assert_eq!(
        warnings(&s),
        [
            "2:1: Translate: no `tz`; read as 0, as glman reads a missing number",
            "3:13: Scale: `4 extra` after its arguments is ignored, as glman ignores it",
            "4:1: Cylinder: no `length`; read as 0, as glman reads a missing number",
        ]
    );
    // What is no number stays an error: a missing file, or a word where a number goes.
    assert!(common::lower(&glib("Vertex\n")).is_err());
}

#[test]
fn quads_take_any_of_their_arguments_and_check_boxes_take_0_and_1() {
    let s = scene(&glib("Ortho -1 1 -1 1\nQuadXY\nQuadYZ -5. 5. 10\nQuadXZ 0. 1 2 3\n"));
    let triangles: Vec<usize> = s.objects.iter().map(|o| o.mesh.indices.len() / 3).collect();
    assert_eq!(triangles, [2 * 16 * 16, 2 * 10 * 10, 2 * 2 * 3]);
    assert_eq!(warnings(&s), ["4:1: QuadYZ with one count: ny reads as nx, 10 (inferred from glman's course files)"]);
    let s = scene(&glib("Vertex light.vert\nFragment light.frag\nProgram P uOn <1> uOff <0>\n"));
    let values: Vec<&UniformValue> = s.programs[0].uniforms.iter().map(|u| &u.value).collect();
    assert_eq!(values, [&UniformValue::Bool(true), &UniformValue::Bool(false)]);
}

#[test]
fn a_file_is_found_as_windows_finds_it_whatever_its_case() {
    // The project folder holds light.vert, light.frag and tri.obj.
    let s = scene(&glib("Vertex LIGHT.vert\nFragment Light\nProgram P\nObj Tri.OBJ\n"));
    let shadelab_scene::ProgramSource::Glsl { vertex, fragment, .. } = &s.programs[0].source else { panic!() };
    assert!(vertex.ends_with("light.vert") && fragment.ends_with("light.frag"), "{vertex:?} {fragment:?}");
    assert_eq!(s.objects.len(), 1);
    assert_eq!(
        warnings(&s),
        [
            "2:8: `LIGHT.vert` found as `light.vert`, as Windows finds it (letter case differs)",
            "3:10: `Light.frag` found as `light.frag`, as Windows finds it (letter case differs)",
            "5:5: `Tri.OBJ` found as `tri.obj`, as Windows finds it (letter case differs)",
        ]
    );
    // No file of that name in any case is the error it was.
    assert!(common::lower(&glib("Obj cow.obj\n")).is_err());
}

#[test]
fn diskxy_takes_glmans_four_numbers() {
    let s = scene(&glib("DiskXY -2. 5. 120 10\nDiskXY 2 32\n"));
    let lens = &s.objects[0].mesh;
    assert_eq!(lens.triangle_count(), 120 * (2 * 10 - 1));
    assert!(lens.positions.iter().all(|p| p.z == -2.0));
    let widest = lens.positions.iter().map(|p| p.truncate().length()).fold(0.0, f32::max);
    assert!((widest - 5.0).abs() < 1e-5, "{widest}");
    // shadelab's own form stays radius and slices.
    assert_eq!(s.objects[1].mesh.triangle_count(), 32);
    assert_eq!(
        warnings(&s),
        [
            "2:1: DiskXY z radius slices rings: the four numbers read as z, radius, slices and rings (inferred from glman's course files)"
        ]
    );
}

#[test]
fn glmans_state_commands_are_accepted_with_a_note() {
    let s = scene(&glib(
        "Pointsize 2.\nPointSizeMode 1\nClamp\nFlat\nSmooth\nGeometryInput gl_triangles\nGeometryOutput gl_triangle_strip\nSphere\n",
    ));
    assert_eq!(s.objects.len(), 1);
    let notes = s.messages.join("\n");
    for said in ["line 2: Pointsize sizes points", "line 5: Flat is glShadeModel"] {
        assert!(notes.contains(said), "{said}:\n{notes}");
    }
    // GeometryInput/Output act: the next geometry shader's primitive types.
    assert!(!notes.contains("Geometry"), "{notes}");
    // Clamp acts, on an inferred meaning: a warning says so.
    assert_eq!(
        warnings(&s),
        ["4:1: Clamp: the textures loaded after it clamp their coordinates to the edge texels (GL_CLAMP_TO_EDGE) \
          instead of repeating (inferred from glman's course files)"]
    );
    // Flat shades the fixed function until Smooth.
    let flat = scene(&glib("Sphere\nFlat\nSphere\nSmooth\nSphere\n"));
    let shades: Vec<bool> = flat.objects.iter().map(|o| o.shade_flat).collect();
    assert_eq!(shades, [false, true, false]);
}

#[test]
fn glmans_wire_shapes_draw_as_lines() {
    let s = scene(&glib("WireSphere 1 16 8\nWireTorus\nWireCone 1 2\nWireBox\nWireCylinder 1 2\nSphere\n"));
    let wire: Vec<bool> = s.objects.iter().map(|o| o.wireframe).collect();
    assert_eq!(wire, [true, true, true, true, true, false]);
}

#[test]
fn glmans_volume_shapes_quadbox_and_pointcloud() {
    let s = scene(&glib("QuadBox\nQuadBox 50\nPointCloud\nPointCloud 2 3 4\nSphere\nCylinder\nTorus\n"));
    let meshes: Vec<_> = s.objects.iter().map(|o| &o.mesh).collect();
    // glman's defaults: 10 slices, a 10³ lattice.
    assert_eq!((meshes[0].triangle_count(), meshes[1].triangle_count()), (20, 100));
    assert_eq!((meshes[2].points.len(), meshes[3].points.len()), (1000, 24));
    assert!(meshes[1].tex_p.first() == Some(&0.0) && meshes[1].tex_p.last() == Some(&1.0));
    // And glman's other defaults: Sphere 1 60 60, Cylinder 1 1, Torus 1 .5 20 40.
    assert_eq!(meshes[4].triangle_count(), 2 * 60 * (60 - 1));
    assert_eq!(meshes[5].bounds().max.z, 1.0);
    assert_eq!(meshes[6].bounds().max.x, 1.5);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    assert!(common::lower(&glib("QuadBox 0\n")).is_err());
    assert!(common::lower(&glib("PointCloud 10 10\n")).is_err());
}
