//! The viewer's logic in egui_kittest's harness: a slider for every
//! parameter, a slider that changes the image, a broken edit that keeps the
//! last image, save that writes back only what changed, compare and explain.

use std::path::{Path, PathBuf};

use eframe::egui;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use shadelab_scene::OverrideValue;

use super::app::{Backend, Viewer};
use super::session::Session;

fn copy_example(name: &str, test: &str) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    let dir = std::env::temp_dir().join(format!("shadelab-viewer-{test}-{}", std::process::id()));
    let path = dir.join(name);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::copy(source, &path).unwrap();
    path
}

fn harness(path: &Path) -> Harness<'static, Viewer> {
    let viewer = Viewer::new(Session::open(path, &[]).unwrap(), Backend::Cpu, None);
    let mut harness = Harness::builder()
        .with_size(egui::Vec2::new(900.0, 600.0))
        .build_ui_state(|ui, viewer: &mut Viewer| viewer.show(ui), viewer);
    harness.run();
    harness
}

fn image(harness: &Harness<'_, Viewer>) -> Vec<u8> {
    harness.state().shown().first().expect("an image is shown").rgba.clone()
}

/// Pixels that are not the background's colour (the top-left pixel's).
fn drawn(rgba: &[u8]) -> usize {
    rgba.chunks_exact(4).filter(|p| *p != &rgba[..4]).count()
}

#[test]
fn every_parameter_of_an_example_has_a_widget() {
    let path = copy_example("phong-teapot.glib", "widgets");
    let harness = harness(&path);
    for slider in ["uKa", "uKd", "uKs", "uShininess", "uLightX", "uLightY", "uLightZ"] {
        harness.get_by_role_and_label(Role::Slider, slider);
    }
    harness.get_by_label_contains("uSpecularColor");
    assert_eq!(harness.state().session.parameters().len(), 8);
    assert!(harness.state().renders >= 1);
}

#[test]
fn dragging_a_slider_changes_the_image() {
    let path = copy_example("phong-teapot.glib", "drag");
    let mut harness = harness(&path);
    let before = image(&harness);
    let renders = harness.state().renders;
    harness.get_by_role_and_label(Role::Slider, "uShininess").set_value_accesskit(8.0);
    harness.run();
    assert!(harness.state().renders > renders, "no new render");
    assert!(image(&harness) != before, "the image did not change");
    // A frame with nothing changed renders nothing.
    let renders = harness.state().renders;
    harness.run();
    assert_eq!(harness.state().renders, renders);
}

#[test]
fn a_broken_edit_shows_its_error_and_keeps_the_last_image() {
    let path = copy_example("phong-teapot.glib", "broken");
    let mut harness = harness(&path);
    let before = image(&harness);
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, text.replace("Teapot 16", "Teapott 16")).unwrap();
    harness.state_mut().session.reload();
    harness.run();
    let error = harness.state().session.error.clone().expect("the error is kept");
    assert!(error.contains("Teapott"), "{error}");
    harness.get_by_label_contains("Teapott");
    assert!(image(&harness) == before, "the last good image was replaced");
    std::fs::write(&path, text).unwrap();
    harness.state_mut().session.reload();
    harness.run();
    assert!(harness.state().session.error.is_none());
}

#[test]
fn save_writes_back_only_the_changed_values() {
    let path = copy_example("phong-teapot.glib", "save");
    let original = std::fs::read_to_string(&path).unwrap();
    // The user's file keeps its mode (here: readable by its group only).
    #[cfg(unix)]
    let mode = {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
        || std::fs::metadata(&path).unwrap().permissions().mode() & 0o777
    };
    let mut harness = harness(&path);
    harness.get_by_role_and_label(Role::Slider, "uKd").set_value_accesskit(0.45);
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert_eq!(saved, original.replace("uKd <0. .7 1.>", "uKd <0. 0.45 1.>"));
    #[cfg(unix)]
    assert_eq!(mode(), 0o640, "the saved file keeps its mode");
    assert!(harness.state().status.starts_with("saved 1 value"), "{}", harness.state().status);
}

#[test]
fn compare_mode_shows_two_halves_and_their_difference() {
    let path = copy_example("specular-half-angle-vs-reflection.glib", "compare");
    let mut harness = harness(&path);
    harness.state_mut().toggle_compare();
    harness.run();
    let shown = harness.state().shown();
    assert_eq!(shown.len(), 2);
    assert!(shown[0].rgba != shown[1].rgba, "half-angle and reflection look the same");
    harness.state_mut().difference = true;
    harness.run();
    let heat = &harness.state().shown()[1].rgba;
    assert!(heat.chunks_exact(4).any(|p| p[0] > 0 || p[2] > 0), "the heat map is black");
}

#[test]
fn a_preset_button_compares_flat_with_smooth() {
    let path = copy_example("phong-teapot.glib", "preset");
    let mut harness = harness(&path);
    harness.get_by_label("flat | smooth").click();
    harness.run();
    let viewer = harness.state();
    assert_eq!(viewer.look.shading, Some(shadelab_scene::Shading::Flat));
    assert_eq!(viewer.compare.and_then(|l| l.shading), Some(shadelab_scene::Shading::Smooth));
    assert_eq!(viewer.shown().len(), 2);
    assert!(viewer.shown()[0].rgba != viewer.shown()[1].rgba);
}

#[test]
fn clicking_the_image_explains_the_pixel() {
    let path = copy_example("phong-teapot.glib", "explain");
    let mut harness = harness(&path);
    let size = harness.state().shown()[0].size;
    harness.state_mut().explain(0, size / 2, size);
    harness.run();
    let text = harness.state().explanation.clone().unwrap();
    assert!(text.contains("Teapot") && text.contains("light 0"), "{text}");
    harness.get_by_label_contains("lighting at the fragment");
}

#[test]
fn clicking_a_pixel_of_the_users_glsl_shows_its_trace() {
    // The course scene opens on the CPU, whose interpreter runs its GLSL.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/course/flat-smooth-toggle.glib");
    let mut harness = harness(&path);
    let size = harness.state().shown()[0].size;
    assert!(drawn(&image(&harness)) > 1000, "the CPU draws the user's GLSL");
    harness.state_mut().explain(0, size / 2, size);
    harness.run();
    let text = harness.state().explanation.clone().unwrap();
    assert!(text.contains("fragment shader, by line:") && text.contains("flat-smooth-toggle.frag:17"), "{text}");
    // The explain window shows it.
    harness.get_by_label_contains("flat-smooth-toggle.frag:17");
}

/// The GPU backend, or a loud skip (a failure with `SHADELAB_REQUIRE_GPU=1`).
fn gpu_backend(test: &str) -> Option<Backend> {
    if !shadelab_gpu::testing::adapter_or_skip(test) {
        return None;
    }
    Some(Backend::gpu(&Default::default()).expect("the adapter opens"))
}

fn gpu_harness(path: &Path, backend: Backend) -> Harness<'static, Viewer> {
    let viewer = Viewer::new(Session::open(path, &[]).unwrap(), backend, None);
    let mut harness = Harness::builder()
        .with_size(egui::Vec2::new(900.0, 600.0))
        .build_ui_state(|ui, viewer: &mut Viewer| viewer.show(ui), viewer);
    harness.run();
    harness
}

#[test]
fn on_the_gpu_a_slider_is_a_buffer_write_not_a_new_scene() {
    let Some(backend) = gpu_backend("on_the_gpu_a_slider_is_a_buffer_write_not_a_new_scene") else { return };
    let path = copy_example("phong-teapot.glib", "gpu-slider");
    let mut harness = gpu_harness(&path, backend);
    assert!(harness.state().render_error.is_none(), "{:?}", harness.state().render_error);
    let before = image(&harness);
    let prepares = harness.state().backend().prepares();
    assert!(prepares >= 1);
    harness.get_by_role_and_label(Role::Slider, "uShininess").set_value_accesskit(8.0);
    harness.run();
    assert!(image(&harness) != before, "the image did not change");
    assert_eq!(harness.state().backend().prepares(), prepares, "a slider prepared the scene again");
}

#[test]
fn on_the_gpu_a_broken_shader_edit_shows_its_error_and_keeps_the_last_image() {
    let Some(backend) = gpu_backend("on_the_gpu_a_broken_shader_edit_shows_its_error_and_keeps_the_last_image") else {
        return;
    };
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let dir = std::env::temp_dir().join(format!("shadelab-viewer-shader-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for file in ["ovals.glib", "ovals.vert", "ovals.frag"] {
        std::fs::copy(data.join(file), dir.join(file)).unwrap();
    }
    let mut harness = gpu_harness(&dir.join("ovals.glib"), backend);
    assert!(harness.state().render_error.is_none(), "{:?}", harness.state().render_error);
    let before = image(&harness);
    assert!(drawn(&before) > before.len() / 40, "the ovals sphere is not drawn");
    let fragment = std::fs::read_to_string(dir.join("ovals.frag")).unwrap();
    std::fs::write(dir.join("ovals.frag"), fragment.replacen("void main", "void main_is_missing_a_brace(", 1)).unwrap();
    harness.state_mut().session.reload();
    harness.run();
    let error = harness.state().render_error.clone().expect("the shader error is shown");
    assert!(error.contains("ovals.frag"), "{error}");
    assert!(image(&harness) == before, "the last good image was replaced");
    std::fs::write(dir.join("ovals.frag"), fragment).unwrap();
    harness.state_mut().session.reload();
    // The colour picker's value (ovals.frag colours by uColor).
    harness.state_mut().session.set("uColor", OverrideValue::Numbers(vec![0.0, 1.0, 0.0, 1.0])).unwrap();
    harness.run();
    assert!(harness.state().render_error.is_none(), "{:?}", harness.state().render_error);
    assert!(image(&harness) != before, "the new colour does not show");
}

#[test]
fn on_the_gpu_a_misspelt_uniform_is_noted_in_the_panel() {
    let Some(backend) = gpu_backend("on_the_gpu_a_misspelt_uniform_is_noted_in_the_panel") else { return };
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let dir = std::env::temp_dir().join(format!("shadelab-viewer-notes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for file in ["ovals.vert", "ovals.frag"] {
        std::fs::copy(data.join(file), dir.join(file)).unwrap();
    }
    let glib = std::fs::read_to_string(data.join("ovals.glib")).unwrap();
    let (head, tail) = glib.split_once("Program Ovals").expect("ovals.glib has its Program line");
    std::fs::write(dir.join("ovals.glib"), format!("{head}Program Ovals  uColour {{1 0 0}}{tail}")).unwrap();
    let harness = gpu_harness(&dir.join("ovals.glib"), backend);
    let notes = harness.state().notes();
    assert!(notes.iter().any(|n| n.contains("declare no uniform `uColour`")), "{notes:?}");
    harness.get_by_label_contains("note: ");
}

#[test]
fn a_screenshot_is_written_beside_the_scene() {
    let path = copy_example("phong-teapot.glib", "screenshot");
    let mut harness = harness(&path);
    harness.state_mut().screenshot();
    let shot = path.with_file_name("phong-teapot-screenshot-1.png");
    assert_eq!(harness.state().status, format!("wrote {}", shot.display()));
    let written = image::open(&shot).unwrap();
    assert_eq!(written.width(), harness.state().shown()[0].size.x);
}

#[test]
fn a_builtin_programs_unused_uniform_is_noted_in_the_panel() {
    let path = copy_example("phong-teapot.glib", "notes");
    let glib = std::fs::read_to_string(&path).unwrap().replace("uKa ", "uKaa .1 uKa ");
    std::fs::write(&path, glib).unwrap();
    let harness = harness(&path);
    assert!(harness.state().notes().iter().any(|n| n.contains("`uKaa`")), "{:?}", harness.state().notes());
    harness.get_by_label_contains("note: ");
}

#[test]
fn on_the_gpu_another_texture_unit_binds_the_other_texture() {
    let Some(backend) = gpu_backend("on_the_gpu_another_texture_unit_binds_the_other_texture") else { return };
    let dir = std::env::temp_dir().join(format!("shadelab-viewer-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, rgb) in [("red.png", [255, 0, 0]), ("green.png", [0, 255, 0])] {
        image::RgbaImage::from_pixel(2, 2, image::Rgba([rgb[0], rgb[1], rgb[2], 255])).save(dir.join(name)).unwrap();
    }
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nLightModel  ambient {1 1 1}\n\
                Light 0  ambient {0 0 0}  diffuse {0 0 0}  specular {0 0 0}\n\
                Material  ambient {1 1 1}  diffuse {0 0 0}  specular {0 0 0}\n\
                Texture2D 5 red.png\nTexture2D 6 green.png\nBuiltin phong\nProgram P  uTexUnit 5\nQuadXY 0 1\n";
    std::fs::write(dir.join("units.glib"), glib).unwrap();
    let mut harness = gpu_harness(&dir.join("units.glib"), backend);
    assert!(harness.state().render_error.is_none(), "{:?}", harness.state().render_error);
    let centre = |rgba: &[u8]| {
        let i = rgba.len() / 2 + 4 * 10;
        [rgba[i], rgba[i + 1], rgba[i + 2]]
    };
    assert_eq!(centre(&image(&harness)), [255, 0, 0]);
    harness.state_mut().session.set("uTexUnit", OverrideValue::Number(6.0)).unwrap();
    harness.run();
    assert!(harness.state().render_error.is_none(), "{:?}", harness.state().render_error);
    assert_eq!(centre(&image(&harness)), [0, 255, 0], "the old texture stayed bound");
}

#[test]
fn dragging_the_image_turns_the_teapot() {
    let path = copy_example("phong-teapot.glib", "trackball");
    let mut harness = harness(&path);
    let before = image(&harness);
    let start = egui::pos2(200.0, 300.0);
    harness.hover_at(start);
    harness.drag_at(start);
    harness.step();
    for dx in [20.0, 40.0, 60.0] {
        harness.hover_at(start + egui::vec2(dx, 0.0));
        harness.step();
    }
    harness.drop_at(start + egui::vec2(60.0, 0.0));
    harness.run();
    assert!(harness.state().view.rotation != glam::Quat::IDENTITY, "the drag did not rotate");
    assert!(image(&harness) != before, "the image did not turn");
    harness.key_press(egui::Key::R);
    harness.run();
    assert_eq!(harness.state().view.rotation, glam::Quat::IDENTITY, "R resets the view");
    assert!(image(&harness) == before);
}

#[test]
fn on_the_gpu_the_viewer_animates_timer() {
    let Some(backend) = gpu_backend("on_the_gpu_the_viewer_animates_timer") else { return };
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../agreement/tests/data/textures/timer.glib");
    let viewer = Viewer::new(Session::open(&data, &[]).unwrap(), backend, None);
    let mut harness = Harness::builder()
        .with_size(egui::Vec2::new(700.0, 400.0))
        .build_ui_state(|ui, viewer: &mut Viewer| viewer.show(ui), viewer);
    // Timer 4.: one second in is a quarter cycle, three seconds three quarters.
    harness.state_mut().clock = super::app::Clock::At(1.0);
    harness.run_steps(3);
    let quarter = image(&harness);
    harness.state_mut().clock = super::app::Clock::At(3.0);
    harness.run_steps(3);
    let three_quarters = image(&harness);
    let centre = |rgba: &[u8], size: glam::UVec2| {
        let i = ((size.y / 2 * size.x + size.x / 2) * 4) as usize;
        [rgba[i], rgba[i + 1], rgba[i + 2]]
    };
    let size = harness.state().shown()[0].size;
    assert_eq!(centre(&quarter, size), [64, 0, 191], "Timer = 0.25");
    assert_eq!(centre(&three_quarters, size), [191, 0, 64], "Timer = 0.75");
    harness.get_by_label_contains("animate Timer");
}

#[test]
fn every_example_opens_and_renders_in_the_viewer() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut opened = 0;
    for path in shadelab_scene::glib_files(examples).unwrap() {
        let viewer = Viewer::new(Session::open(&path, &[]).unwrap(), Backend::Cpu, None);
        let mut harness = Harness::builder()
            .with_size(egui::Vec2::new(640.0, 400.0))
            .build_ui_state(|ui, viewer: &mut Viewer| viewer.show(ui), viewer);
        harness.run();
        let viewer = harness.state();
        assert!(viewer.render_error.is_none(), "{}: {:?}", path.display(), viewer.render_error);
        let shown = &viewer.shown()[0].rgba;
        assert!(drawn(shown) > shown.len() / 4 / 50, "{} is nearly blank in the viewer", path.display());
        opened += 1;
    }
    assert!(opened >= 16, "only {opened} examples");
}

#[test]
fn a_users_programs_unused_uniform_is_noted_on_the_cpu_too() {
    let path = copy_example("course/flat-smooth-toggle.glib", "glsl-notes");
    for shader in ["flat-smooth-toggle.vert", "flat-smooth-toggle.frag"] {
        let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/course").join(shader);
        std::fs::copy(source, path.with_file_name(shader)).unwrap();
    }
    let glib = std::fs::read_to_string(&path).unwrap().replace("uFlat <false>", "uFlat <false>  uFlta 1.");
    std::fs::write(&path, glib).unwrap();
    let harness = harness(&path);
    let notes = harness.state().notes();
    assert!(notes.iter().any(|n| n.contains("Program FlatSmooth") && n.contains("`uFlta`")), "{notes:?}");
}
