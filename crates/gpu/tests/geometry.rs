//! Geometry shaders on the GPU, run as compute passes: the shaders of
//! `crates/glsl/tests/geometry/` (written for these tests) drawn in GLIB
//! scenes, checked against exact expectations.

mod common;

use std::path::{Path, PathBuf};

use glam::UVec2;
use shadelab_raster::{RenderOptions, Target};
use shadelab_scene::{Overrides, Scene};

/// The test shaders' folder.
fn shaders() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../glsl/tests/geometry")
}

/// A scene of `body` (`@file`: a test shader), written
/// into a scratch folder for test `name`.
fn scene(name: &str, body: &str) -> Scene {
    let dir = shadelab_testkit::scratch!("geometry", name);
    let glib = format!("##OpenGL GLIB\nPerspective 70\nLookAt 0 0 3  0 0 0  0 1 0\n{body}\n");
    let quoted = |word: &str| match word.strip_prefix('@') {
        Some(file) => format!("\"{}\"", shaders().join(file).display()),
        None => word.to_string(),
    };
    let glib: Vec<String> = glib.lines().map(|l| l.split(' ').map(quoted).collect::<Vec<_>>().join(" ")).collect();
    let glib = glib.join("\n");
    std::fs::write(dir.join("s.glib"), glib).unwrap();
    Scene::load(dir.join("s.glib"), &Overrides::default()).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn render(name: &str, scene: &Scene) -> Option<Target> {
    let mut renderer = common::renderer(name)?;
    let options = RenderOptions { size: Some(UVec2::splat(96)), samples: 1 };
    Some(renderer.render(scene, &options).unwrap_or_else(|e| panic!("{e}")))
}

#[test]
fn a_pass_through_geometry_shader_draws_the_image_drawn_without_one_bit_for_bit() {
    let test = "pass_through";
    let with = scene(test, "Vertex @pass.vert\nGeometry @pass.geom\nFragment @pass.frag\nProgram P\nSphere 1 24 24");
    let without = scene("direct", "Vertex @direct.vert\nFragment @pass.frag\nProgram P\nSphere 1 24 24");
    let (Some(a), Some(b)) = (render(test, &with), render(test, &without)) else { return };
    let lit = (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| b.pixel(x, y)[0] > 100).count();
    a.write_png(Path::new("/tmp/geo-a.png")).ok();
    b.write_png(Path::new("/tmp/geo-b.png")).ok();
    assert!(lit > 1000, "the sphere is drawn ({lit} lit pixels)");
    let differ: Vec<(u32, u32)> =
        (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| a.pixel(x, y) != b.pixel(x, y)).collect();
    assert!(differ.is_empty(), "{} pixels differ, e.g. {:?}", differ.len(), &differ[..differ.len().min(5)]);
}
