//! `explain` against `render`: on a scene with one object per built-in
//! program (tests/data/explain.glib), the explanation of a pixel must give
//! exactly the rendered pixel, its single fragment evaluation must be the
//! colour to the bit, and a per-vertex program's weighted vertex colours must
//! sum to the interpolated colour.

use std::collections::BTreeSet;
use std::path::PathBuf;

use glam::{UVec2, Vec4};
use shadelab_raster::detail::Stage;
use shadelab_raster::{RenderError, RenderOptions, explain, render, to_rgba8};
use shadelab_scene::{Overrides, Scene};

fn scene() -> Scene {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/explain.glib");
    Scene::load(&path, &Overrides::default()).expect("test scene loads")
}

#[test]
fn every_explained_pixel_is_the_rendered_pixel() {
    let scene = scene();
    let image = render(&scene, &RenderOptions::default()).unwrap();
    let (width, height) = (image.width(), image.height());
    let mut programs = BTreeSet::new();
    let mut explained = 0;
    for y in (1..height).step_by(3) {
        for x in (1..width).step_by(3) {
            let pixel = image.pixel(x, y);
            let Some(e) = explain(&scene, None, UVec2::new(x, y)).unwrap() else {
                assert_eq!(pixel, to_rgba8(scene.background), "pixel {x},{y} explained as background");
                continue;
            };
            explained += 1;
            assert_eq!(e.rgba8, pixel, "pixel {x},{y}: {} ({:?})", e.label, e.shading);
            programs.insert(if e.wireframe { "wireframe" } else { e.shading.name() });
            match e.detail.evaluations.as_slice() {
                [one] => {
                    assert_eq!(one.stage, Stage::Fragment);
                    assert_eq!(one.breakdown.color, e.color, "pixel {x},{y}: breakdown differs from the fragment");
                }
                three => {
                    assert_eq!(three.len(), 3, "pixel {x},{y}");
                    let weighted: Vec4 = three.iter().map(|v| v.weight * v.breakdown.color).sum();
                    let error = (weighted - e.color).abs().max_element();
                    assert!(error < 2e-3, "pixel {x},{y}: Σ w·c = {weighted} but the fragment has {}", e.color);
                    let weights: f32 = three.iter().map(|v| v.weight).sum();
                    assert!((weights - 1.0).abs() < 1e-4, "pixel {x},{y}: weights sum to {weights}");
                }
            }
        }
    }
    let expected = ["anisotropic", "exact", "fixedfunction", "flat", "phong", "smooth", "spot", "wireframe"];
    assert_eq!(programs, expected.into_iter().collect(), "every built-in program explained");
    assert!(explained > 150, "only {explained} pixels hit an object");
}

#[test]
fn a_back_face_is_explained_with_the_back_material() {
    let scene = scene();
    // The spot quad is turned away from the viewer, and two-sided lighting is on.
    let e = explain(&scene, None, UVec2::new(20, 45)).unwrap().expect("the quad covers this pixel");
    assert!(!e.front_facing);
    assert!(e.detail.evaluations.iter().all(|v| !v.front));
    // Without two-sided lighting the same back face is lit with the front material.
    let mut one_sided = scene.clone();
    for object in &mut one_sided.objects {
        object.light_model.two_sided = false;
    }
    let e = explain(&one_sided, None, UVec2::new(20, 45)).unwrap().expect("the quad covers this pixel");
    assert!(!e.front_facing);
    assert!(e.detail.evaluations.iter().all(|v| v.front), "{:?}", e.detail.evaluations);
}

#[test]
fn a_pixel_outside_the_image_is_an_error() {
    let scene = scene();
    let error = explain(&scene, None, UVec2::new(120, 0)).unwrap_err();
    assert_eq!(error, RenderError::Pixel { x: 120, y: 0, width: 120, height: 64 });
    assert!(error.to_string().contains("outside the 120×64 image"));
}

/// The explain scene with every built-in program textured by glman's
/// `Noise2` (`uTexUnit 2`): each explained pixel is still the rendered one,
/// and its colour is the lit colour times the texel it reports.
#[test]
fn a_textured_pixel_is_explained_with_its_texel() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/explain.glib");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut textured = String::new();
    for line in text.lines() {
        textured.push_str(line);
        if line.trim_start().starts_with("Builtin") && !line.contains("spot") {
            textured.push_str("\nProgram Textured  uTexUnit 2");
        } else if line.trim_start().starts_with("Program Spot") {
            textured.push_str("  uTexUnit 2");
        }
        textured.push('\n');
    }
    let scene = Scene::from_source(&shadelab_scene::Source::new(path, textured), &Overrides::default())
        .unwrap_or_else(|e| panic!("{}", e.render()));
    let image = render(&scene, &RenderOptions::default()).unwrap();
    let mut seen = 0;
    for y in (1..image.height()).step_by(4) {
        for x in (1..image.width()).step_by(4) {
            let Some(e) = explain(&scene, None, UVec2::new(x, y)).unwrap() else { continue };
            assert_eq!(e.rgba8, image.pixel(x, y), "pixel {x},{y}: {}", e.label);
            if e.wireframe {
                assert!(e.detail.texture.is_none(), "lines are not textured");
                continue;
            }
            let t = e.detail.texture.unwrap_or_else(|| panic!("pixel {x},{y}: {} has no texel", e.label));
            assert_eq!(t.unit, 2);
            let lit: Vec4 = e.detail.evaluations.iter().map(|v| v.weight * v.breakdown.color).sum();
            let error = (lit * t.texel - e.color).abs().max_element();
            assert!(error < 2e-3, "pixel {x},{y}: lit {lit} × texel {} ≠ {}", t.texel, e.color);
            seen += 1;
        }
    }
    assert!(seen > 60, "only {seen} textured pixels");
}

/// A course scene of the user's GLSL (examples/course/noise-bumped-sphere):
/// the trace of its fragment shader ends in the rendered pixel, and names
/// the user's variables on the user's lines.
#[test]
fn the_users_glsl_is_traced_to_the_rendered_pixel() {
    use shadelab_raster::detail::TraceKind;
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/course/noise-bumped-sphere.glib");
    let scene = Scene::load(&path, &Overrides::default()).expect("the course scene loads");
    let size = UVec2::new(96, 96);
    let image = render(&scene, &RenderOptions { size: Some(size), samples: 1 }).unwrap();
    let mut traced = 0;
    for (x, y) in [(48, 48), (40, 30), (60, 66), (30, 50)] {
        let e = explain(&scene, Some(size), UVec2::new(x, y)).unwrap().expect("the sphere covers the centre");
        assert_eq!(e.rgba8, image.pixel(x, y), "pixel {x},{y}");
        let trace = e.detail.shader.as_ref().expect("a trace of the user's shaders");
        assert_eq!(trace.colour, Some(e.color), "pixel {x},{y}: the traced colour is the drawn one");
        assert_eq!(trace.vertices.len(), 3);
        assert!(trace.inputs.iter().any(|(name, v)| name == "vN" && v.len() == 3), "{:?}", trace.inputs);
        // `float d = max( dot( Normal, Light ), 0. );` is line 59 of the file.
        let d = trace.lines.iter().find(|l| l.what == TraceKind::Store("d".to_string())).expect("d is traced");
        assert_eq!((d.file.file_name().unwrap().to_str(), d.line), (Some("noise-bumped-sphere.frag"), 59));
        let last = trace.lines.iter().rfind(|l| l.what == TraceKind::Store("gl_FragColor".to_string()));
        assert!(last.is_some(), "gl_FragColor is traced: {:?}", trace.lines);
        traced += 1;
    }
    assert_eq!(traced, 4);
}

/// Results no variable holds are traced too: on line 66 of the course's
/// `s = pow( max( dot( ref, Eye ), 0. ), uShininess );` the dot product and
/// the max, each the value the line's formula gives.
#[test]
fn built_in_function_results_are_traced_by_their_line() {
    use shadelab_raster::detail::TraceKind;
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/course/noise-bumped-sphere.glib");
    let scene = Scene::load(&path, &Overrides::default()).expect("the course scene loads");
    let e = explain(&scene, Some(UVec2::new(96, 96)), UVec2::new(48, 48)).unwrap().expect("the sphere");
    let trace = e.detail.shader.expect("a trace");
    let on = |line: u32, what: TraceKind| trace.lines.iter().find(|l| l.line == line && l.what == what).cloned();
    let dot = on(66, TraceKind::Value("dot".into())).unwrap_or_else(|| panic!("{:#?}", trace.lines));
    let max = on(66, TraceKind::Value("max".into())).expect("max on line 66");
    let s = on(66, TraceKind::Store("s".into())).expect("s on line 66");
    let number = |v: &str| v.parse::<f64>().unwrap();
    assert_eq!(dot.values, max.values, "dot(ref, Eye) > 0 at the centre: max changes nothing");
    // s = max^uShininess, within the four digits shown.
    let shininess = 30.0;
    let want = number(&max.values[0]).powf(shininess);
    assert!((number(&s.values[0]) - want).abs() <= want * 0.01, "{} vs {want}", s.values[0]);
    // A result stored as it is shows once, as the store.
    assert!(on(65, TraceKind::Value("normalize".into())).is_none(), "{:#?}", trace.lines);
}

/// A fragment shader that cannot finish at the pixel (here a loop that
/// never ends) is still explained up to where it stopped, with the error at
/// the loop's line; the varyings and the vertex outputs are there.
#[test]
fn a_shader_that_stops_is_explained_up_to_where_it_stopped() {
    let dir = shadelab_testkit::scratch!("explain", "stops");
    let vert =
        "#version 330 compatibility\nout vec3 vN;\nvoid main() { vN = gl_Normal; gl_Position = ftransform(); }\n";
    let frag = "#version 330 compatibility\nuniform int uStep;\nin vec3 vN;\nvoid main()\n{\n    float d = vN.z;\n    \
                for (int i = 0; i < 10; i += uStep)\n        d += 1.;\n    gl_FragColor = vec4(d);\n}\n";
    std::fs::write(dir.join("s.vert"), vert).unwrap();
    std::fs::write(dir.join("s.frag"), frag).unwrap();
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nVertex s.vert\nFragment s.frag\nProgram P uStep 0\nQuadXY 0 2\n";
    std::fs::write(dir.join("s.glib"), glib).unwrap();
    let scene = Scene::load(dir.join("s.glib"), &Overrides::default()).unwrap_or_else(|e| panic!("{}", e.render()));
    let size = Some(UVec2::new(4, 4));
    assert!(render(&scene, &RenderOptions { size, samples: 1 }).is_err(), "the render fails");
    let e = explain(&scene, size, UVec2::new(2, 2)).unwrap().expect("the quad is explained");
    let trace = e.detail.shader.expect("a trace");
    let error = trace.error.as_deref().expect("why it stopped");
    assert!(error.contains("s.frag:7:5") && error.contains("loop ran more than"), "{error}");
    assert_eq!(trace.colour, None);
    assert!(trace.inputs.iter().any(|(name, _)| name == "vN"), "{:?}", trace.inputs);
    let d = trace.lines.iter().find(|l| l.line == 8).expect("the loop's body ran");
    assert_eq!(d.count as u64, shadelab_interp::MAX_ITERATIONS, "{d:?}");
}
