//! The GPU renderer's own behaviour: the pipeline cache, OpenGL's provoking
//! vertex, supersampling, the user's GLSL with typed sliders and its notes,
//! and clear errors (tests/compat.rs checks the GLSL's OpenGL semantics).

mod common;

use glam::UVec2;
use shadelab_gpu::{AdapterChoice, GpuError, Renderer};
use shadelab_raster::{RenderOptions, render};
use shadelab_scene::{Overrides, Scene, Source};

fn example(name: &str) -> Scene {
    let path = shadelab_testkit::workspace().join("examples").join(name);
    Scene::load(&path, &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn small(size: u32) -> RenderOptions {
    RenderOptions { size: Some(UVec2::splat(size)), samples: 1 }
}

#[test]
fn rendering_the_same_scene_twice_builds_no_new_pipeline() {
    let Some(mut renderer) = common::renderer("rendering_the_same_scene_twice_builds_no_new_pipeline") else { return };
    let scene = example("specular-half-angle-vs-reflection.glib");
    let first = renderer.render(&scene, &small(64)).unwrap();
    let (pipelines, programs) = (renderer.pipelines_built(), renderer.programs_compiled());
    assert!(pipelines >= 1);
    let second = renderer.render(&scene, &small(64)).unwrap();
    assert_eq!(renderer.pipelines_built(), pipelines, "the second render built pipelines");
    assert_eq!(renderer.programs_compiled(), programs, "the second render compiled programs");
    assert_eq!(first, second, "the same scene rendered twice differs");
    // Frames of a prepared scene build nothing either, whatever the uniforms do.
    let prepared = renderer.prepare(&scene, &small(64)).unwrap();
    for _ in 0..3 {
        renderer.update(&prepared, &scene).unwrap();
        renderer.frame(&prepared, false).unwrap();
    }
    assert_eq!(renderer.pipelines_built(), pipelines);
}

#[test]
fn meshes_no_scene_holds_are_dropped() {
    let Some(mut renderer) = common::renderer("meshes_no_scene_holds_are_dropped") else { return };
    let path = shadelab_testkit::workspace().join("examples/granularity-teapot.glib");
    for granularity in [2, 3, 4, 5] {
        let set = Overrides::parse([format!("teapot1.granularity={granularity}")]).unwrap();
        let scene = Scene::load(&path, &set).unwrap();
        renderer.render(&scene, &small(32)).unwrap();
    }
    // Each render's scene is gone by the next prepare: only the last mesh stays.
    assert_eq!(renderer.meshes_cached(), 1);
    let scene = example("granularity.glib");
    let prepared = renderer.prepare(&scene, &small(32)).unwrap();
    let held = renderer.meshes_cached();
    // Five spheres, two of them alike (16 × 8), which the scene shares.
    assert_eq!(held, 4, "the granularity ladder's meshes");
    renderer.prepare(&scene, &small(32)).unwrap();
    assert_eq!(renderer.meshes_cached(), held, "a scene still held keeps its meshes");
    drop(prepared);
}

/// The flat teapot with `ProvokingVertex first` prepended or not.
fn flat_teapot(first: bool) -> Scene {
    let path = shadelab_testkit::workspace().join("examples/flat-teapot.glib");
    let mut text = std::fs::read_to_string(&path).unwrap();
    if first {
        text = text.replacen("WindowSize", "ProvokingVertex first\nWindowSize", 1);
    }
    Scene::from_source(&Source::new(path, text), &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()))
}

#[test]
fn flat_shading_takes_the_provoking_vertex_the_scene_names() {
    let Some(mut renderer) = common::renderer("flat_shading_takes_the_provoking_vertex_the_scene_names") else {
        return;
    };
    let options = small(128);
    let mut images = Vec::new();
    for first in [false, true] {
        let scene = flat_teapot(first);
        let cpu = render(&scene, &options).unwrap();
        let gpu = renderer.render(&scene, &options).unwrap();
        let background = shadelab_raster::to_rgba8(scene.background);
        let (a, _) = common::compare(&cpu, &gpu, 3, background);
        assert!(a.bad_share() < 0.005, "provoking first = {first}: {a:?}");
        images.push(gpu);
    }
    // The two conventions give visibly different facets: the test has teeth.
    let differing = images[0].rgba8().chunks(4).zip(images[1].rgba8().chunks(4)).filter(|(a, b)| a != b).count();
    assert!(differing > 500, "last and first provoking vertex look the same ({differing} pixels differ)");
}

#[test]
fn supersampling_resolves_like_the_cpu_renderer() {
    let Some(mut renderer) = common::renderer("supersampling_resolves_like_the_cpu_renderer") else { return };
    // A lit teapot, and a wire one (whose line width the built-in
    // wireframe program measures in target pixels on both renderers).
    let wire = Scene::from_source(
        &Source::new("wire.glib", "##OpenGL GLIB\nLookAt 0 0 4  0 0 0  0 1 0\nColor 1 .5 0\nWireTeapot 6\n"),
        &Overrides::new(),
    )
    .unwrap();
    for (name, scene) in [("phong-teapot", example("phong-teapot.glib")), ("wire", wire)] {
        let options = RenderOptions { size: Some(UVec2::new(96, 96)), samples: 4 };
        let cpu = render(&scene, &options).unwrap();
        let gpu = renderer.render(&scene, &options).unwrap();
        assert_eq!((gpu.width(), gpu.height()), (96, 96));
        let background = shadelab_raster::to_rgba8(scene.background);
        let (a, _) = common::compare(&cpu, &gpu, 3, background);
        // Supersampled edges are smooth, so most of them are compared too.
        assert!(a.bad_share() < 0.005, "{name}: {a:?}");
    }
}

/// A user program with an int, a float, a bool and a vec3 uniform, whose
/// colour shows them: red = uN/10, green = uK, blue = uC.b, or all white
/// when uFlag is false.
fn user_scene(dir: &std::path::Path, set: &[&str]) -> Scene {
    std::fs::write(
        dir.join("typed.vert"),
        "#version 330 compatibility\nvoid main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("typed.frag"),
        "#version 330 compatibility
uniform int uN;
uniform float uK;
uniform bool uFlag;
uniform vec3 uC;
void main() { gl_FragColor = uFlag ? vec4(float(uN) / 10., uK, uC.b, 1.) : vec4(1.); }
",
    )
    .unwrap();
    let glib = "##OpenGL GLIB
Ortho -1 1 -1 1
LookAt 0 0 3  0 0 0  0 1 0
Vertex typed.vert
Fragment typed.frag
Program Typed  uN <0 4 10>  uK <0. .5 1.>  uFlag <true>  uC {0 0 .25}
QuadXY 0 4
";
    let path = dir.join("typed.glib");
    std::fs::write(&path, glib).unwrap();
    Scene::load(&path, &Overrides::parse(set).unwrap()).unwrap_or_else(|e| panic!("{}", e.render()))
}

#[test]
fn user_glsl_uniforms_convert_by_their_declared_type() {
    let Some(mut renderer) = common::renderer("user_glsl_uniforms_convert_by_their_declared_type") else { return };
    let dir = shadelab_testkit::scratch!("gpu-renderer", "typed-uniforms");
    let centre = |scene: &Scene, renderer: &mut Renderer| renderer.render(scene, &small(16)).unwrap().pixel(8, 8);
    let scene = user_scene(&dir, &[]);
    // round(.4·255) = 102, round(.5·255) = 128, round(.25·255) = 64.
    assert_eq!(centre(&scene, &mut renderer), [102, 128, 64, 255]);
    let scene = user_scene(&dir, &["uN=6", "uK=0.2"]);
    assert_eq!(centre(&scene, &mut renderer), [153, 51, 64, 255]);
    let scene = user_scene(&dir, &["uFlag=false"]);
    assert_eq!(centre(&scene, &mut renderer), [255, 255, 255, 255]);
    // A slider moved on a prepared scene is one buffer write, and shows.
    let scene = user_scene(&dir, &[]);
    let prepared = renderer.prepare(&scene, &small(16)).unwrap();
    let program = shadelab_scene::ProgramId(scene.programs.iter().position(|p| p.name == "Typed").unwrap());
    assert!(renderer.set_uniform(&prepared, program, "uN", &shadelab_scene::UniformValue::Int(10)).unwrap());
    renderer.frame(&prepared, false).unwrap();
    assert_eq!(renderer.read(&prepared).unwrap().pixel(8, 8), [255, 128, 64, 255]);
    assert!(prepared.notes().is_empty(), "{:?}", prepared.notes());
}

#[test]
fn a_uniform_the_shaders_do_not_declare_is_noted() {
    let Some(mut renderer) = common::renderer("a_uniform_the_shaders_do_not_declare_is_noted") else { return };
    let dir = shadelab_testkit::scratch!("gpu-renderer", "undeclared-uniforms");
    user_scene(&dir, &[]);
    let glib = std::fs::read_to_string(dir.join("typed.glib")).unwrap().replace("uK <0. .5 1.>", "uKk .5  uQ 1");
    std::fs::write(dir.join("typed.glib"), glib).unwrap();
    let scene = Scene::load(dir.join("typed.glib"), &Overrides::new()).unwrap();
    let prepared = renderer.prepare(&scene, &small(8)).unwrap();
    assert_eq!(
        prepared.notes(),
        ["line 6: Program Typed: the shaders declare none of the uniforms `uKk`, `uQ`, so they are not used \
          (they declare: uN, uK, uFlag, uC)"]
    );
}

#[test]
fn errors_are_clear() {
    let Some(mut renderer) = common::renderer("errors_are_clear") else { return };
    let scene = example("flat-teapot.glib");
    let error = renderer.render(&scene, &RenderOptions { size: Some(UVec2::splat(8192)), samples: 16 }).unwrap_err();
    assert!(error.to_string().contains("draws 1073741824 pixels, more than the 268435456"), "{error}");
    // Few pixels, but a side past what a texture can hold.
    let error = renderer.render(&scene, &RenderOptions { size: Some(UVec2::new(8192, 16)), samples: 16 }).unwrap_err();
    assert!(matches!(error, GpuError::TooLarge { width: 32768, .. }), "{error}");
    let error = renderer.render(&scene, &RenderOptions { size: Some(UVec2::splat(64)), samples: 3 }).unwrap_err();
    assert!(error.to_string().contains("3 samples per pixel"), "{error}");
    drop(renderer);
    let error = Renderer::new(&AdapterChoice::Name("no such adapter anywhere".into())).unwrap_err();
    let text = error.to_string();
    assert!(text.contains("no adapter matches `no such adapter anywhere`") && text.contains("0: "), "{text}");
    let error = Renderer::new(&AdapterChoice::Index(99)).unwrap_err();
    assert!(matches!(error, GpuError::AdapterNotFound { .. }), "{error}");
}

#[test]
fn a_scene_prepared_for_another_size_is_refused_until_prepared_again() {
    let test = "a_scene_prepared_for_another_size_is_refused_until_prepared_again";
    let Some(mut renderer) = common::renderer(test) else { return };
    let scene = example("flat-teapot.glib");
    let stale = renderer.prepare(&scene, &small(16)).unwrap();
    let current = renderer.prepare(&scene, &small(24)).unwrap();
    // Drawing and reading name the same condition.
    assert!(matches!(renderer.frame(&stale, false), Err(GpuError::StaleSize)));
    assert!(matches!(renderer.read(&stale), Err(GpuError::StaleSize)));
    renderer.frame(&current, false).unwrap();
    assert_eq!(renderer.read(&current).unwrap().width(), 24);
}

#[test]
fn a_lost_device_is_an_error_not_a_hang() {
    if common::renderer("a_lost_device_is_an_error_not_a_hang").is_none() {
        return;
    }
    // A device of its own, destroyed: what a driver reset looks like to wgpu.
    let mut renderer = Renderer::new(&AdapterChoice::Best).unwrap();
    let scene = example("flat-teapot.glib");
    renderer.render(&scene, &small(32)).unwrap();
    renderer.gpu().device.destroy();
    let error = renderer.render(&scene, &small(32)).unwrap_err();
    assert!(matches!(error, GpuError::DeviceLost { .. }), "{error}");
    assert!(error.to_string().contains("device was lost"), "{error}");
}

/// Backends differ in conventions wgpu does not unify (the OpenGL backend
/// keeps OpenGL's last provoking vertex, Vulkan's is the first): every
/// adapter, not only the default one, must give the CPU renderer's image.
#[test]
fn every_adapter_agrees_with_the_cpu_renderer() {
    if common::renderer("every_adapter_agrees_with_the_cpu_renderer").is_none() {
        return;
    }
    let options = small(96);
    for adapter in shadelab_gpu::adapters() {
        let mut renderer = Renderer::new(&AdapterChoice::Index(adapter.index)).unwrap();
        for (name, scene) in [
            ("flat, last", flat_teapot(false)),
            ("flat, first", flat_teapot(true)),
            ("phong", example("phong-teapot.glib")),
        ] {
            let cpu = render(&scene, &options).unwrap();
            let gpu = renderer.render(&scene, &options).unwrap_or_else(|e| panic!("{adapter}: {name}: {e}"));
            let (a, _) = common::compare(&cpu, &gpu, 2, shadelab_raster::to_rgba8(scene.background));
            assert!(a.bad_share() < 0.002, "{adapter}: {name}: {a:?}");
        }
    }
}
