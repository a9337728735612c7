//! The chapter's exercises answered with glman-style GLSL
//! (`examples/exercises/`): each exercise scene, drawn by its own shaders on
//! the GPU, against the same scene drawn by the built-in program that
//! computes the same thing on the CPU renderer. That proves the published
//! answers right: a built-in program's equations are tested term by term in
//! crates/light.
//!
//! Tolerance: away from edge pixels (see `common::compare`; edges are found
//! with a 2/255 jump), no channel differs by more than 1/255, and the two
//! cover the same pixels. Rendered at a long side of 192 pixels.

mod common;

use shadelab_raster::{RenderOptions, render};
use shadelab_scene::{Overrides, Scene, Source};

/// Each exercise with, for each of its `Program` lines in order, the
/// built-in program that computes what its GLSL computes.
const EXERCISES: [(&str, &[&str]); 4] = [
    ("exercise2-half-angle", &["Builtin phong  specular reflection", "Builtin phong  specular halfangle"]),
    ("exercise3-homogeneous", &["Builtin phong"]),
    ("exercise4-spot-ads", &["Builtin spotads"]),
    ("exercise5-anisotropic-poles", &["Builtin anisotropic  brush bitangent"]),
];

/// The exercise's GLIB text with its `Vertex` and `Fragment` lines dropped
/// and each `Program` line preceded by its built-in program.
fn with_builtins(text: &str, builtins: &[&str]) -> String {
    let mut builtins = builtins.iter();
    let mut out = String::new();
    for line in text.lines() {
        let command = line.split_whitespace().next().unwrap_or("");
        match command {
            "Vertex" | "Fragment" => continue,
            "Program" => {
                out.push_str(builtins.next().expect("a built-in program for every Program line"));
                out.push('\n');
            }
            _ => {}
        }
        out.push_str(line);
        out.push('\n');
    }
    assert!(builtins.next().is_none(), "more built-in programs than Program lines");
    out
}

#[test]
fn every_exercise_shader_draws_what_its_built_in_program_draws() {
    let Some(mut renderer) = common::renderer("every_exercise_shader_draws_what_its_built_in_program_draws") else {
        return;
    };
    let dir = shadelab_testkit::workspace().join("examples/exercises");
    let mut failures = Vec::new();
    for (name, builtins) in EXERCISES {
        let path = dir.join(format!("{name}.glib"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let glsl = Scene::load(&path, &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()));
        let reference =
            Scene::from_source(&Source::new(path.clone(), with_builtins(&text, builtins)), &Overrides::new())
                .unwrap_or_else(|e| panic!("{name} with built-ins: {}", e.render()));
        let options = RenderOptions { size: Some(common::test_size(&glsl)), samples: 1 };
        let gpu = renderer.render(&glsl, &options).unwrap_or_else(|e| panic!("{name}: GPU: {e}"));
        let cpu = render(&reference, &options).unwrap_or_else(|e| panic!("{name}: CPU: {e}"));
        let background = shadelab_raster::to_rgba8(glsl.background);
        let (a, diff) = common::compare(&cpu, &gpu, 2, background);
        let images = common::write_images(name, &cpu, &gpu, &diff);
        let line = format!(
            "{name:28} {} compared, max {}/255, coverage mismatch {}; {} edge pixels, {} beyond 2/255",
            a.compared, a.max_delta, a.coverage_mismatch, a.edges, a.edge_bad
        );
        eprintln!("{line}");
        if a.max_delta > 1 || a.coverage_mismatch > 0 || a.compared < 5000 {
            failures.push(format!("{line}\n    images in {}", images.display()));
        }
    }
    assert!(failures.is_empty(), "an exercise's shader and its built-in program disagree:\n{}", failures.join("\n"));
}
