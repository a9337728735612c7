//! Geometry shaders on the GPU, run as compute passes: the shaders of
//! `crates/glsl/tests/geometry/` (written for these tests) drawn in GLIB
//! scenes, checked against exact expectations.

mod common;

use std::path::{Path, PathBuf};

use glam::UVec2;
use shadelab_raster::{RenderOptions, Target};
use shadelab_scene::Scene;

/// The test shaders' folder.
fn shaders() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../glsl/tests/geometry")
}

/// A scene of `body` (`@file`: a test shader), written
/// into a scratch folder for test `name`.
fn scene(name: &str, body: &str) -> Scene {
    let dir = shadelab_testkit::scratch!("geometry", name);
    common::scene_with_shaders(&dir, &shaders(), "Perspective 70\nLookAt 0 0 3  0 0 0  0 1 0", body)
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
    assert!(lit > 1000, "the sphere is drawn ({lit} lit pixels)");
    let differ: Vec<(u32, u32)> =
        (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| a.pixel(x, y) != b.pixel(x, y)).collect();
    assert!(differ.is_empty(), "{} pixels differ, e.g. {:?}", differ.len(), &differ[..differ.len().min(5)]);
}

/// The scene's render and the first draw's geometry output.
fn render_and_read(name: &str, scene: &Scene) -> Option<(Target, Vec<Vec<[f32; 4]>>)> {
    let mut renderer = common::renderer(name)?;
    let options = RenderOptions { size: Some(UVec2::splat(96)), samples: 1 };
    let prepared = renderer.prepare(scene, &options).unwrap_or_else(|e| panic!("{e}"));
    renderer.frame(&prepared, false).unwrap();
    let image = renderer.read(&prepared).unwrap();
    let output = renderer.geometry_output(&prepared, 0).unwrap().expect("a geometry stage");
    Some((image, output))
}

/// The lower-left half of the window, as one triangle, seen through Ortho.
const TRIANGLE: &str = "Ortho -1 1 -1 1\nTriangles [-1 -1 0] [1 -1 0] [-1 1 0]";

/// Whether a triangle's clip x, y and w are `want`'s (x, y), w = 1, its
/// corners in the same cyclic order (the device's provoking vertex may
/// start it elsewhere).
fn same_triangle(got: &[[f32; 4]], want: [[f32; 2]; 3]) -> bool {
    let close = |a: [f32; 4], b: [f32; 2]| (a[0] - b[0]).abs() < 1e-5 && (a[1] - b[1]).abs() < 1e-5 && a[3] == 1.0;
    got.len() == 3 && (0..3).any(|r| (0..3).all(|k| close(got[(k + r) % 3], want[k])))
}

#[test]
fn a_shrunk_triangle_has_the_predicted_corners_around_its_centroid() {
    let glib =
        format!("Vertex @pass.vert\nGeometry @shrink.geom\nFragment @shaded.frag\nProgram P uShrink .5\n{TRIANGLE}");
    let Some((image, output)) = render_and_read("shrink", &scene("shrink", &glib)) else { return };
    // Centroid (−1/3, −1/3); each corner halfway to it; wgpu depth (z + w)/2.
    let c = -1.0 / 3.0;
    let expected = [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0]].map(|[x, y]| [c + 0.5 * (x - c), c + 0.5 * (y - c)]);
    assert_eq!(output.len(), 1, "one triangle: {output:?}");
    assert!(same_triangle(&output[0], expected), "{:?} != {expected:?}", output[0]);
    // The lit pixels' centroid is the triangle's, (−1/3, −1/3) → pixel (32, 64).
    let lit: Vec<(f32, f32)> = (0..96u32)
        .flat_map(|y| (0..96u32).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y)[2] > 200)
        .map(|(x, y)| (x as f32 + 0.5, y as f32 + 0.5))
        .collect();
    let n = lit.len() as f32;
    let (cx, cy) = lit.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    assert!((cx - 32.0).abs() < 0.5 && (cy - 64.0).abs() < 0.5, "centroid ({cx}, {cy}) of {n} pixels");
    // Half the size: a quarter of the area (96² / 2 / 4 pixels).
    assert!((n - 1152.0).abs() < 60.0, "{n} pixels lit");
}

#[test]
fn an_exploding_shader_emits_its_copies_and_drops_what_exceeds_max_vertices() {
    let body = "Vertex @object.vert\nGeometry @explode.geom\nFragment @copies.frag\nProgram P uExplode .25 uCopies 5";
    let Some((image, output)) = render_and_read("explode", &scene("explode", &format!("{body}\n{TRIANGLE}"))) else {
        return;
    };
    // 5 copies asked, 12 vertices declared: 4 triangles, the fifth dropped.
    assert_eq!(output.len(), 4, "{output:?}");
    // The face normal is +z, toward the eye: each copy lies over the
    // triangle (Ortho), nearer than the one before.
    let mut depth = 1.0;
    for (k, triangle) in output.iter().enumerate() {
        assert!(same_triangle(triangle, [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0]]), "copy {k}: {triangle:?}");
        assert!(triangle.iter().all(|p| p[2] < depth), "copy {k} is nearer: {triangle:?}");
        depth = triangle[0][2];
    }
    // The nearest copy (k = 3) wins the depth test: green 3/4.
    assert_eq!(image.pixel(10, 80)[..3], [255, 191, 0], "{:?}", image.pixel(10, 80));
}

#[test]
fn a_hedgehog_draws_a_line_strip_per_vertex() {
    let body = "Vertex @pass.vert\nGeometry @hedgehog.geom\nFragment @color.frag\nProgram P uLength .5\nSphere 1 8 8";
    let scene = scene("hedgehog", body);
    let triangles = scene.objects[0].mesh.triangle_count();
    let Some((image, output)) = render_and_read("hedgehog", &scene) else { return };
    assert_eq!(output.len(), 3 * triangles, "one line per vertex of each triangle");
    assert!(output.iter().all(|line| line.len() == 2));
    let drawn = (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| image.pixel(x, y)[1] > 200).count();
    assert!(drawn > 200, "the lines are drawn ({drawn} pixels)");
}

#[test]
fn a_points_shader_draws_each_triangles_centroid() {
    let body = "Vertex @object.vert\nGeometry @centroids.geom\nFragment @color.frag\nProgram P\nSphere 1 8 8";
    let scene = scene("centroids", body);
    let triangles = scene.objects[0].mesh.triangle_count();
    let Some((image, output)) = render_and_read("centroids", &scene) else { return };
    assert_eq!(output.len(), triangles);
    let lit = (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| image.pixel(x, y)[0] == 255).count();
    assert!(lit > 20 && lit <= triangles, "{lit} points lit");
}

#[test]
fn strips_keep_opengls_provoking_vertex_the_last_or_with_provokingvertex_first_the_first() {
    for (provoking, lower_left, upper_right) in [("", 128, 191), ("ProvokingVertex first\n", 0, 64)] {
        let body = format!(
            "{provoking}Vertex @object.vert\nGeometry @strip.geom\nFragment @index.frag\nProgram P\n{TRIANGLE}"
        );
        let Some(image) = render("strip", &scene("strip", &body)) else { return };
        assert_eq!(image.pixel(5, 90)[0], lower_left, "{provoking}lower left");
        assert_eq!(image.pixel(90, 5)[0], upper_right, "{provoking}upper right");
    }
}

#[test]
fn an_ext_shader_takes_its_primitives_from_the_glib_file() {
    let body = "GeometryInput gl_triangles\nGeometryOutput gl_triangle_strip\n\
                Vertex @ext.vert\nGeometry @ext.geom\nFragment @ext.frag\nProgram P\nSphere 1 16 16";
    let Some(image) = render("ext", &scene("ext", body)) else { return };
    assert!(image.pixel(48, 48)[2] > 200, "facing the eye, the normal is +z: {:?}", image.pixel(48, 48));
}

#[test]
fn a_large_mesh_is_drawn_in_chunks_and_still_matches_the_image_without_a_geometry_shader() {
    let mut renderer = match common::renderer("chunks") {
        Some(r) => r,
        None => return,
    };
    // 64 vertices of 3 slots per primitive: 17,000-odd primitives per 64 MiB chunk.
    let geom =
        std::fs::read_to_string(shaders().join("pass.geom")).unwrap().replace("max_vertices = 3", "max_vertices = 64");
    let dir = shadelab_testkit::scratch!("geometry", "chunks");
    std::fs::write(dir.join("big.geom"), geom).unwrap();
    let with = scene(
        "chunks",
        &format!(
            "Vertex @pass.vert\nGeometry \"{}\"\nFragment @pass.frag\nProgram P\nSphere 1 150 150",
            dir.join("big.geom").display()
        ),
    );
    let without = scene("chunks-direct", "Vertex @direct.vert\nFragment @pass.frag\nProgram P\nSphere 1 150 150");
    let options = RenderOptions { size: Some(UVec2::splat(96)), samples: 1 };
    let prepared = renderer.prepare(&with, &options).unwrap();
    assert!(prepared.geometry_chunks() >= 2, "{} chunks", prepared.geometry_chunks());
    assert!(prepared.geometry_bytes() <= 128 << 20, "{} bytes", prepared.geometry_bytes());
    renderer.frame(&prepared, false).unwrap();
    let a = renderer.read(&prepared).unwrap();
    let b = renderer.render(&without, &options).unwrap();
    let differ =
        (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| a.pixel(x, y) != b.pixel(x, y)).count();
    assert_eq!(differ, 0, "pixels differ");
}

#[test]
fn a_shape_of_another_primitive_than_the_shader_takes_is_refused_as_opengl_refuses_the_draw() {
    let points = "#version 330\nlayout(points) in;\nlayout(points, max_vertices = 1) out;\nout vec3 gColor;\n\
                  void main() { gColor = vec3(1.); gl_Position = gl_in[0].gl_Position; EmitVertex(); }\n";
    let dir = shadelab_testkit::scratch!("geometry", "mismatch");
    std::fs::write(dir.join("points.geom"), points).unwrap();
    let scene = scene(
        "mismatch",
        &format!(
            "Vertex @object.vert\nGeometry \"{}\"\nFragment @color.frag\nProgram P\nSphere 1 8 8",
            dir.join("points.geom").display()
        ),
    );
    let Some(mut renderer) = common::renderer("mismatch") else { return };
    let options = RenderOptions { size: Some(UVec2::splat(16)), samples: 1 };
    let error = renderer.render(&scene, &options).expect_err("refused").to_string();
    assert!(error.contains("the geometry shader takes points, but the shape is drawn as Triangles"), "{error}");
}

/// A unit cube's OBJ file (12 triangles, vertices shared), in the scratch
/// folder of test `name`.
fn cube_obj(name: &str) -> PathBuf {
    let dir = shadelab_testkit::scratch!("geometry", name);
    let obj = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
               f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";
    std::fs::write(dir.join("cube.obj"), obj).unwrap();
    dir.join("cube.obj")
}

#[test]
fn a_silhouette_shader_finds_the_six_edges_of_a_cube_seen_from_a_corner() {
    let obj = cube_obj("silhouette");
    let body = format!(
        "LookAt 4 5 6  0 0 0  0 1 0\nVertex @object.vert\nGeometry @silhouette.geom\nFragment @color.frag\nProgram P\n\
         ObjAdj \"{}\"",
        obj.display()
    );
    let Some((image, output)) = render_and_read("silhouette", &scene("silhouette", &body)) else { return };
    assert_eq!(output.len(), 6, "the hexagon's edges: {output:?}");
    let drawn =
        (0..96).flat_map(|y| (0..96).map(move |x| (x, y))).filter(|&(x, y)| image.pixel(x, y)[0] == 255).count();
    assert!(drawn > 60, "the outline is drawn ({drawn} pixels)");
}

#[test]
fn lines_with_their_neighbours_feed_a_curve() {
    let body = "Ortho -4 4 -4 4\nVertex @object.vert\nGeometry @curve.geom\nFragment @color.frag\nProgram P uSegments 8\n\
                LinesAdjacency [0 0 0] [1 0 0] [2 0 0] [3 0 0]";
    let Some((_, output)) = render_and_read("curve", &scene("curve", body)) else { return };
    assert_eq!(output.len(), 8, "{output:?}");
    // Evenly spaced points on a line: the curve is the segment, evenly cut.
    for (k, line) in output.iter().enumerate() {
        let xs: Vec<f32> = line.iter().map(|p| p[0] * 4.0).collect();
        let ends = [1.0 + k as f32 / 8.0, 1.0 + (k + 1) as f32 / 8.0];
        let reversed = [ends[1], ends[0]];
        let close = |a: &[f32], b: [f32; 2]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5);
        assert!(close(&xs, ends) || close(&xs, reversed), "segment {k}: {xs:?}");
    }
}

#[test]
fn a_shader_taking_neighbours_on_a_shape_without_them_is_refused_with_a_hint() {
    let body = "Vertex @object.vert\nGeometry @silhouette.geom\nFragment @color.frag\nProgram P\nSphere 1 8 8";
    let scene = scene("no-adjacency", body);
    let Some(mut renderer) = common::renderer("no-adjacency") else { return };
    let options = RenderOptions { size: Some(UVec2::splat(16)), samples: 1 };
    let error = renderer.render(&scene, &options).expect_err("refused").to_string();
    assert!(error.contains("takes triangles_adjacency, but the shape is drawn as Triangles"), "{error}");
    assert!(error.contains("ObjAdj loads an OBJ file's triangles with their neighbours"), "{error}");
}
