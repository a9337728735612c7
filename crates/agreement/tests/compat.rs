//! The user's GLSL against OpenGL's compatibility semantics, on the GPU:
//! `gl_LightSource[i]` by light number, the derived light products,
//! window coordinates (`gl_FragCoord`, `dFdy`), uniform initializers and
//! uniform arrays, and glman's blending. Each test writes a shader pair, draws it on a quad that
//! fills the window, and reads pixels.

mod common;

use std::path::{Path, PathBuf};

use glam::UVec2;
use shadelab_gpu::Renderer;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Overrides, Scene, UniformValue};

/// `gl_Position = ftransform()`, all most tests' vertex stage needs.
const FTRANSFORM: &str = "#version 120\nvoid main() { gl_Position = ftransform(); }\n";

/// A folder for test `name` holding `s.vert` and `s.frag`.
fn shaders(name: &str, vertex: &str, fragment: &str) -> PathBuf {
    let dir = shadelab_testkit::scratch!("compat", name);
    std::fs::write(dir.join("s.vert"), vertex).unwrap();
    std::fs::write(dir.join("s.frag"), fragment).unwrap();
    dir
}

/// `s.glib` in `dir`: a camera on the unit square, `body`, the shader pair
/// as `program` (a `Program` line), a quad filling the window; with `set`.
fn scene(dir: &Path, body: &str, program: &str, set: &[&str]) -> Scene {
    let glib = format!(
        "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n{body}\n\
         Vertex s.vert\nFragment s.frag\n{program}\nQuadXY 0 1\n"
    );
    load_glib(dir, &glib, set)
}

/// `glib` written as `s.glib` in `dir` and loaded, with `set`.
fn load_glib(dir: &Path, glib: &str, set: &[&str]) -> Scene {
    std::fs::write(dir.join("s.glib"), glib).unwrap();
    Scene::load(dir.join("s.glib"), &Overrides::parse(set).unwrap()).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn options(size: u32) -> RenderOptions {
    RenderOptions { size: Some(UVec2::splat(size)), samples: 1 }
}

/// The centre pixel of an 8×8 render.
fn centre(renderer: &mut Renderer, scene: &Scene) -> [u8; 4] {
    renderer.render(scene, &options(8)).unwrap().pixel(4, 4)
}

#[test]
fn gl_light_source_is_indexed_by_the_light_number() {
    let Some(mut renderer) = common::renderer("gl_light_source_is_indexed_by_the_light_number") else { return };
    // Red from light 1's diffuse, green from light 0's, blue from light 2's.
    let dir = shaders(
        "indexed-lights",
        FTRANSFORM,
        "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(gl_LightSource[1].diffuse.r, \
         gl_LightSource[0].diffuse.g, gl_LightSource[2].diffuse.b, 1.); }\n",
    );
    let mut lit = |lights: &str| centre(&mut renderer, &scene(&dir, lights, "Program L", &[]));
    // Light 1 is gl_LightSource[1] even with light 0 switched off.
    assert_eq!(lit("Light 0 diffuse {0 1 0} enabled false\nLight 1 diffuse {1 0 0}"), [255, 0, 0, 255]);
    assert_eq!(lit("Light 1 diffuse {1 1 1}"), [255, 0, 0, 255]);
    assert_eq!(lit("Light 0 diffuse {1 1 1}\nLight 2 diffuse {1 1 1}"), [0, 255, 255, 255]);
}

#[test]
fn gl_light_products_are_the_material_times_the_light() {
    let Some(mut renderer) = common::renderer("gl_light_products_are_the_material_times_the_light") else { return };
    let dir = shaders(
        "light-products",
        FTRANSFORM,
        "#version 120\nvoid main() { gl_FragColor = vec4(gl_FrontLightProduct[1].diffuse.rg, \
         gl_FrontLightModelProduct.sceneColor.b, 1.); }\n",
    );
    let state = "LightModel ambient {0 0 .5}\nLight 1 diffuse {1 .5 1}\n\
                 Material diffuse {.8 .8 .8} ambient {1 1 1} emission {0 0 .25}";
    // .8 × 1 = .8 (204), .8 × .5 = .4 (102); .25 + 1 × .5 = .75 (191).
    assert_eq!(centre(&mut renderer, &scene(&dir, state, "Program P", &[])), [204, 102, 191, 255]);
}

#[test]
fn gl_frag_coord_and_dfdy_follow_opengls_window_coordinates() {
    let Some(mut renderer) = common::renderer("gl_frag_coord_and_dfdy_follow_opengls_window_coordinates") else {
        return;
    };
    // Red: the bottom 4 rows (y from the bottom, as in OpenGL); green: t
    // grows upward, so dFdy(t) > 0; blue: gl_FragCoord.x in the left half.
    let dir = shaders(
        "frag-coord",
        "#version 120\nvarying vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n",
        "#version 120\nvarying vec2 vST;\nvoid main() { gl_FragColor = vec4(gl_FragCoord.y < 4. ? 1. : 0., \
         dFdy(vST.t) > 0. ? 1. : 0., gl_FragCoord.x < 8. ? 1. : 0., 1.); }\n",
    );
    // In image pixels with --samples too (the target is then larger), as
    // OpenGL's multisampling keeps them.
    for samples in [1, 4, 16] {
        let options = RenderOptions { samples, ..options(16) };
        let image = renderer.render(&scene(&dir, "", "Program C", &[]), &options).unwrap();
        assert_eq!(image.pixel(2, 15), [255, 255, 255, 255], "bottom-left, {samples} samples");
        assert_eq!(image.pixel(13, 12), [255, 255, 0, 255], "bottom-right, {samples} samples");
        assert_eq!(image.pixel(2, 1), [0, 255, 255, 255], "top-left, {samples} samples");
        assert_eq!(image.pixel(13, 5), [0, 255, 0, 255], "top-right, {samples} samples");
    }
}

#[test]
fn derivatives_are_per_image_pixel_whatever_the_samples() {
    let Some(mut renderer) = common::renderer("derivatives_are_per_image_pixel_whatever_the_samples") else {
        return;
    };
    // s runs 0 → 1 across the 16-pixel quad: dFdx(s) = 1/16 per image
    // pixel, shown as 16 × it = 1 (white); dFdy(t) the same.
    let dir = shaders(
        "derivatives",
        "#version 120\nvarying vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n",
        "#version 120\nvarying vec2 vST;\nvoid main() { gl_FragColor = vec4(16. * dFdx(vST.s), 16. * dFdy(vST.t), \
         8. * fwidth(vST.s), 1.); }\n",
    );
    for samples in [1, 4] {
        let options = RenderOptions { samples, ..options(16) };
        let image = renderer.render(&scene(&dir, "", "Program D", &[]), &options).unwrap();
        assert_eq!(image.pixel(8, 8), [255, 255, 128, 255], "{samples} samples");
    }
}

#[test]
fn a_uniform_the_program_line_leaves_unset_is_its_initializer() {
    let Some(mut renderer) = common::renderer("a_uniform_the_program_line_leaves_unset_is_its_initializer") else {
        return;
    };
    let dir = shaders(
        "uniform-initializers",
        FTRANSFORM,
        "#version 130\nuniform float uKa = 0.5;\nuniform vec3 uC = vec3(0., 1., .25);\n\
         void main() { gl_FragColor = vec4(uKa, uC.gb, 1.); }\n",
    );
    assert_eq!(centre(&mut renderer, &scene(&dir, "", "Program I", &[])), [128, 255, 64, 255]);
    // The Program line's value wins.
    assert_eq!(centre(&mut renderer, &scene(&dir, "", "Program I  uKa 1.  uC {0 0 0}", &[])), [255, 0, 0, 255]);
}

#[test]
fn uniform_arrays_take_their_numbers_in_order() {
    let Some(mut renderer) = common::renderer("uniform_arrays_take_their_numbers_in_order") else { return };
    let dir = shaders(
        "uniform-arrays",
        FTRANSFORM,
        "#version 330 compatibility\nuniform float uW[3];\nuniform vec3 uC[2];\nuniform int uN[2];\n\
         void main() { gl_FragColor = vec4(uW[0] + uW[2], uC[1].g, float(uN[1]) / 4., 1.); }\n",
    );
    let program = "Program A  uW [.1 .2 .3]  uC [0 0 0  0 1 0]  uN [3 1]";
    // .1 + .3 = .4 (102), 1 (255), 1/4 (64).
    assert_eq!(centre(&mut renderer, &scene(&dir, "", program, &[])), [102, 255, 64, 255]);
    // The whole array from --set, and a slider's write on a prepared scene.
    let set = scene(&dir, "", program, &["uW=0.1,0.2,0.7"]);
    let prepared = renderer.prepare(&set, &options(8)).unwrap();
    renderer.frame(&prepared, false).unwrap();
    assert_eq!(renderer.read(&prepared).unwrap().pixel(4, 4), [204, 255, 64, 255]);
    assert!(
        renderer
            .set_uniform(&prepared, shadelab_scene::ProgramId(0), "uN", &UniformValue::Array(vec![0.0, 4.0]))
            .unwrap()
    );
    renderer.frame(&prepared, false).unwrap();
    assert_eq!(renderer.read(&prepared).unwrap().pixel(4, 4), [204, 255, 255, 255]);
    // The wrong count is an error naming what the array takes.
    let wrong = scene(&dir, "", &program.replace("uC [0 0 0  0 1 0]", "uC [1 2 3]"), &[]);
    let text = renderer.render(&wrong, &options(8)).unwrap_err().to_string();
    assert!(text.contains("an array of 2 takes 6 numbers"), "{text}");
}

#[test]
fn a_user_shader_includes_a_file_from_beside_it() {
    let Some(mut renderer) = common::renderer("a_user_shader_includes_a_file_from_beside_it") else { return };
    let dir = shaders(
        "include",
        FTRANSFORM,
        "#version 120\n#include \"lib/red.glsl\"\nvoid main() { gl_FragColor = red(); }\n",
    );
    std::fs::create_dir_all(dir.join("lib")).unwrap();
    std::fs::write(dir.join("lib/red.glsl"), "vec4 red() { return vec4(1., 0., 0., 1.); }\n").unwrap();
    assert_eq!(centre(&mut renderer, &scene(&dir, "", "Program Red", &[])), [255, 0, 0, 255]);
}

#[test]
fn matrix_varyings_and_written_inputs_reach_the_fragment_shader() {
    let Some(mut renderer) = common::renderer("matrix_varyings_and_written_inputs_reach_the_fragment_shader") else {
        return;
    };
    let dir = shaders(
        "matrix-varying",
        "#version 120\nvarying mat3 vM;\nvarying vec2 vST;\n\
         void main() { vM = mat3(vec3(0.), vec3(1., 0., 0.), vec3(0.)); vST = vec2(.25); gl_Position = ftransform(); }\n",
        "#version 120\nvarying mat3 vM;\nvarying vec2 vST;\n\
         void main() { vST.t *= 4.; gl_FragColor = vec4(vM[1].r, vST.t, 0., 1.); }\n",
    );
    assert_eq!(centre(&mut renderer, &scene(&dir, "", "Program M", &[])), [255, 255, 0, 255]);
}

#[test]
fn fragments_blend_over_what_is_drawn_as_glman_blends_them() {
    let Some(mut renderer) = common::renderer("fragments_blend_over_what_is_drawn_as_glman_blends_them") else {
        return;
    };
    // glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) in every channel:
    // red at alpha .5 over white is (1, .5, .5), alpha .5·.5 + 1·.5 = .75.
    let dir = shaders(
        "blending",
        FTRANSFORM,
        "#version 330 compatibility\nuniform float uAlpha;\nvoid main() { gl_FragColor = vec4(1., 0., 0., uAlpha); }\n",
    );
    let mut over_white = |alpha: &str| {
        centre(&mut renderer, &scene(&dir, "Background 1 1 1", &format!("Program B  uAlpha {alpha}"), &[]))
    };
    let half = over_white(".5");
    assert!(half[0] == 255 && half[1].abs_diff(128) <= 1 && half[2].abs_diff(128) <= 1, "{half:?}");
    assert!(half[3].abs_diff(191) <= 1, "{half:?}");
    assert_eq!(over_white("1."), [255, 0, 0, 255], "an opaque fragment writes its colour");
    assert_eq!(over_white("0."), [255, 255, 255, 255], "a transparent one leaves the background");
}

#[test]
fn a_wire_shape_is_drawn_as_lines_through_the_users_program() {
    let Some(mut renderer) = common::renderer("a_wire_shape_is_drawn_as_lines_through_the_users_program") else {
        return;
    };
    // The fragment shader colours by the eye-space x the vertex shader
    // passes: red on the left, green on the right, only on the lines.
    let dir = shaders(
        "wire-lines",
        "#version 330 compatibility\nout float vX;\nvoid main() { vX = (gl_ModelViewMatrix * gl_Vertex).x; \
         gl_Position = ftransform(); }\n",
        "#version 330 compatibility\nin float vX;\nvoid main() { gl_FragColor = vX < 0. ? vec4(1., 0., 0., 1.) \
         : vec4(0., 1., 0., 1.); }\n",
    );
    let glib = "##OpenGL GLIB\nBackground 0 0 0\nLookAt 0 0 3  0 0 0  0 1 0\nVertex s.vert\nFragment s.frag\n\
                Program Wire\nWireSphere 1 16 8\n";
    let scene = load_glib(&dir, glib, &[]);
    const N: u32 = 160;
    let image = renderer.render(&scene, &options(N)).unwrap();
    let pixels: Vec<(u32, [u8; 4])> =
        (0..N * N).map(|i| (i % N, image.pixel(i % N, i / N))).filter(|(_, p)| p[..3] != [0, 0, 0]).collect();
    // Only the user's two colours, and lines, not a filled disk.
    assert!(pixels.iter().all(|(_, p)| *p == [255, 0, 0, 255] || *p == [0, 255, 0, 255]), "{:?}", &pixels[..9]);
    // The sphere's outline: radius ≈ N/2 / (3 tan 25°) pixels.
    let disk = std::f32::consts::PI * (N as f32 * 0.5 / (25f32.to_radians().tan() * 3.0)).powi(2);
    assert!(pixels.len() > 200 && (pixels.len() as f32) < 0.5 * disk, "{} pixels of a {disk} disk", pixels.len());
    let red_left = pixels.iter().filter(|(_, p)| p[0] == 255).all(|(x, _)| *x <= N / 2 + 1);
    let green_right = pixels.iter().filter(|(_, p)| p[1] == 255).all(|(x, _)| *x >= N / 2 - 2);
    assert!(red_left && green_right, "red left, green right");
}

/// The pixels of `image` that are not black.
fn lit(image: &shadelab_raster::Target) -> Vec<[u8; 4]> {
    let (w, h) = (image.width(), image.height());
    (0..w * h).map(|i| image.pixel(i % w, i / w)).filter(|p| p[..3] != [0, 0, 0]).collect()
}

#[test]
fn a_point_cloud_draws_one_point_per_lattice_vertex_with_3d_texture_coordinates() {
    let Some(mut renderer) =
        common::renderer("a_point_cloud_draws_one_point_per_lattice_vertex_with_3d_texture_coordinates")
    else {
        return;
    };
    let dir = shaders(
        "point-cloud",
        "#version 330 compatibility\nout vec3 vSTP;\nvoid main() { vSTP = gl_MultiTexCoord0.stp; \
         gl_Position = ftransform(); }\n",
        "#version 330 compatibility\nin vec3 vSTP;\nvoid main() { gl_FragColor = vec4(vSTP, 1.); }\n",
    );
    let glib = "##OpenGL GLIB\nBackground 0 0 0\nOrtho -1.53 1.47 -1.53 1.47\nLookAt 0 0 3  0 0 0  0 1 0\n\
                Vertex s.vert\nFragment s.frag\nProgram Points\nPointCloud 4 4 1\n";
    let scene = load_glib(&dir, glib, &[]);
    let mut points = lit(&renderer.render(&scene, &options(60)).unwrap());
    points.sort_unstable();
    // Sixteen one-pixel points, s and t from 0 to 1 in thirds, p = ½.
    let third = |k: u8| (f32::from(k) / 3.0 * 255.0).round() as u8;
    let mut want: Vec<[u8; 4]> = (0..16).map(|i| [third(i % 4), third(i / 4), 128, 255]).collect();
    want.sort_unstable();
    assert_eq!(points.len(), 16, "{points:?}");
    for (got, want) in points.iter().zip(&want) {
        assert!(got.iter().zip(want).all(|(a, b)| a.abs_diff(*b) <= 1), "{points:?}\nwanted {want:?}");
    }
}

#[test]
fn a_quad_box_slices_a_3d_texture_back_to_front() {
    let Some(mut renderer) = common::renderer("a_quad_box_slices_a_3d_texture_back_to_front") else { return };
    // Each slice shows its p as blue, at alpha .5: blended back to front,
    // the nearest slice (p = 1) counts most.
    let dir = shaders(
        "quad-box",
        "#version 330 compatibility\nout vec3 vSTP;\nvoid main() { vSTP = gl_MultiTexCoord0.stp; \
         gl_Position = ftransform(); }\n",
        "#version 330 compatibility\nin vec3 vSTP;\nvoid main() { gl_FragColor = vec4(0., 0., vSTP.p, .5); }\n",
    );
    let glib = "##OpenGL GLIB\nBackground 0 0 0\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n\
                Vertex s.vert\nFragment s.frag\nProgram Slices\nQuadBox 3\n";
    let scene = load_glib(&dir, glib, &[]);
    let centre = renderer.render(&scene, &options(8)).unwrap().pixel(4, 4);
    // p = 0, .5, 1 over black: ((0·.5)·.5 + .5·.5)·.5 + 1·.5 = .625.
    assert!(centre[2].abs_diff(159) <= 1 && centre[..2] == [0, 0], "{centre:?}");
}

#[test]
fn glmans_tangent_attribute_points_toward_the_spheres_north_pole() {
    let Some(mut renderer) = common::renderer("glmans_tangent_attribute_points_toward_the_spheres_north_pole") else {
        return;
    };
    // glman's sphere feeds `attribute vec3 Tangent`, toward +Y; the colour
    // shows it: (0, 1, 0) at the front, where it is exactly +Y.
    let dir = shaders(
        "glman-tangent",
        "#version 120\nattribute vec3 Tangent;\nvarying vec3 vT;\nvoid main() { vT = Tangent; \
         gl_Position = ftransform(); }\n",
        "#version 120\nvarying vec3 vT;\nvoid main() { vec3 Tangent = vT; gl_FragColor = vec4(abs(Tangent), 1.); }\n",
    );
    let glib = "##OpenGL GLIB\nBackground 0 0 0\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n\
                Vertex s.vert\nFragment s.frag\nProgram T\nSphere 1 64 64\n";
    let scene = load_glib(&dir, glib, &[]);
    let image = renderer.render(&scene, &options(33)).unwrap();
    let front = image.pixel(16, 16);
    assert!(front[0] < 8 && front[1] > 250 && front[2] < 8, "{front:?}");
    // Halfway up, the tangent leans toward -z as well: y and z of a unit vector.
    let [_, g, b, _] = image.pixel(16, 5);
    let (y, z) = (f32::from(g) / 255.0, f32::from(b) / 255.0);
    assert!((y * y + z * z - 1.0).abs() < 0.05 && z > 0.3, "{g} {b}");
}

#[test]
fn a_shapefile_draws_its_outlines_as_lines_at_its_own_coordinates() {
    let Some(mut renderer) = common::renderer("a_shapefile_draws_its_outlines_as_lines_at_its_own_coordinates") else {
        return;
    };
    // A polygon record (type 5): a 10-foot square at state-plane coordinates,
    // which the course's shader recentres and scales with uniforms.
    let dir = shaders(
        "shapefile",
        "#version 330 compatibility\nuniform float uX0, uY0, uScale;\nvoid main() { \
         gl_Position = gl_ModelViewProjectionMatrix * vec4((gl_Vertex.xy - vec2(uX0, uY0)) * uScale, 0., 1.); }\n",
        "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(1.); }\n",
    );
    let square = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0), (0.0, 0.0)];
    let mut content = 5i32.to_le_bytes().to_vec();
    content.extend([0u8; 32]);
    content.extend(1i32.to_le_bytes().iter().chain(&5i32.to_le_bytes()).chain(&0i32.to_le_bytes()));
    for (x, y) in square {
        content.extend((1_270_000.0f64 + x).to_le_bytes().iter().chain(&(250_000.0f64 + y).to_le_bytes()));
    }
    let mut shp = vec![0u8; 100];
    shp[..4].copy_from_slice(&9994i32.to_be_bytes());
    shp.extend(1i32.to_be_bytes().iter().chain(&(content.len() as i32 / 2).to_be_bytes()));
    shp.extend(content);
    std::fs::write(dir.join("Roads.shp"), shp).unwrap();
    let glib = "##OpenGL GLIB\nBackground 0 0 0\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n\
                Vertex s.vert\nFragment s.frag\nProgram Map  uX0 1270005.  uY0 250005.  uScale .1\nShp roads.shp\n";
    let scene = load_glib(&dir, glib, &[]);
    assert!(
        scene.warnings.iter().any(|w| w.contains("roads.shp")),
        "the file found in another case: {:?}",
        scene.warnings
    );
    let image = renderer.render(&scene, &options(40)).unwrap();
    // The outline of a 20-pixel square around the centre; its inside empty.
    let drawn = lit(&image).len();
    assert!((70..=90).contains(&drawn), "{drawn} pixels");
    assert_eq!(image.pixel(20, 20), [0, 0, 0, 255]);
    let on_edge = (0..40).filter(|&y| image.pixel(10, y)[0] == 255 || image.pixel(9, y)[0] == 255).count();
    assert!((18..=22).contains(&on_edge), "the left edge covers {on_edge} rows");
}

#[test]
fn double_precision_runs_where_the_adapter_has_it_and_is_refused_clearly_elsewhere() {
    let Some(mut renderer) =
        common::renderer("double_precision_runs_where_the_adapter_has_it_and_is_refused_clearly_elsewhere")
    else {
        return;
    };
    let dir = shaders(
        "doubles",
        FTRANSFORM,
        "#version 400 compatibility\nuniform double uHalf;\nvoid main() {\n  double d = uHalf * 2.0lf - 0.25LF;\n  \
         gl_FragColor = vec4(float(d), 0., 0., 1.);\n}\n",
    );
    let scene = scene(&dir, "", "Program D  uHalf <0. .375 1.>", &[]);
    match renderer.render(&scene, &options(8)) {
        // .375 · 2 − .25 = .5
        Ok(image) => assert_eq!(image.pixel(4, 4), [128, 0, 0, 255]),
        Err(e) => {
            let text = e.to_string();
            assert!(text.contains("s.frag:2:9") && text.contains("SHADER_F64"), "{text}");
        }
    }
}

#[test]
fn a_raw_float_texture_keeps_its_values_unclamped_for_the_users_glsl() {
    // A 1×1 `.tex` of floats (a temperature of 169 and a signed vector),
    // and a 1×1×1 raw 3D one; the shader scales them back into view.
    let dir = shaders(
        "float-texture",
        "#version 330 compatibility\nout vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; \
         gl_Position = ftransform(); }\n",
        "#version 330 compatibility\nuniform sampler2D uData;\nuniform sampler3D uVolume;\nin vec2 vST;\n\
         void main() { vec4 t = texture(uData, vST); float v = texture(uVolume, vec3(vST, .5)).r;\n\
         gl_FragColor = vec4(t.r / 200., t.g < 0. ? 1. : 0., v / 4., 1.); }\n",
    );
    let floats = |sizes: &[i32], texel: [f32; 4]| -> Vec<u8> {
        sizes.iter().flat_map(|s| s.to_le_bytes()).chain(texel.iter().flat_map(|v| v.to_le_bytes())).collect()
    };
    std::fs::write(dir.join("data.tex"), floats(&[1, 1], [169.0, -0.5, 0.0, 1.0])).unwrap();
    std::fs::write(dir.join("volume.tex"), floats(&[1, 1, 1], [3.0, 0.0, 0.0, 1.0])).unwrap();
    let body = "Texture2D 5 data.tex\nTexture3D 6 volume.tex";
    let scene = scene(&dir, body, "Program F  uData 5  uVolume 6", &[]);
    // 169 / 200 = .845; the negative component is seen; 3 / 4 = .75: on
    // the CPU (its interpreter samples the floats) and on the GPU.
    let expected = |image: &shadelab_raster::Target, renderer: &str| {
        let [r, g, b, _] = image.pixel(4, 4);
        assert!(r.abs_diff(215) <= 1 && g == 255 && b.abs_diff(191) <= 1, "{renderer}: {:?}", image.pixel(4, 4));
    };
    expected(&shadelab_raster::render(&scene, &options(8)).unwrap(), "cpu");
    let Some(mut renderer) = common::renderer("a_raw_float_texture_keeps_its_values_unclamped_for_the_users_glsl")
    else {
        return;
    };
    expected(&renderer.render(&scene, &options(8)).unwrap(), "gpu");
}

#[test]
fn clamp_makes_the_textures_after_it_clamp_to_their_edge() {
    let Some(mut renderer) = common::renderer("clamp_makes_the_textures_after_it_clamp_to_their_edge") else {
        return;
    };
    // A 2×1 image, red then blue, sampled at s = 1.25: repeating, that is
    // s = .25, the red texel's centre; clamped, the blue edge texel.
    let dir = shaders(
        "clamp",
        FTRANSFORM,
        "#version 330 compatibility\nuniform sampler2D uT;\nvoid main() { gl_FragColor = texture(uT, vec2(1.25, .5)); }\n",
    );
    let tex: Vec<u8> = [2i32, 1].iter().flat_map(|n| n.to_le_bytes()).chain([255, 0, 0, 255, 0, 0, 255, 255]).collect();
    std::fs::write(dir.join("rb.tex"), tex).unwrap();
    let mut at = |body: &str| centre(&mut renderer, &scene(&dir, body, "Program C  uT 5", &[]));
    assert_eq!(at("Texture2D 5 rb.tex"), [255, 0, 0, 255]);
    assert_eq!(at("Clamp\nTexture2D 5 rb.tex"), [0, 0, 255, 255]);
    // Clamp acts on the textures loaded after it only.
    assert_eq!(at("Texture2D 5 rb.tex\nClamp"), [255, 0, 0, 255]);
}

#[test]
fn gl_frag_depth_decides_the_depth_test_on_both_renderers() {
    // A red quad in front pushed behind a green one by its shader; then
    // pulled in front of everything (clamped from −5 to 0).
    let dir = shaders(
        "frag-depth",
        FTRANSFORM,
        "#version 330 compatibility\nuniform float uDepth;\nvoid main() { gl_FragColor = vec4(1., 0., 0., 1.); \
         gl_FragDepth = uDepth; }\n",
    );
    std::fs::write(
        dir.join("green.frag"),
        "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(0., 1., 0., 1.); }\n",
    )
    .unwrap();
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nVertex s.vert\nFragment s.frag\n\
                Program Red uDepth .99\nQuadXY .5 2\nVertex s.vert\nFragment green.frag\nProgram Green\nQuadXY -.5 2\n";
    let mut renderer = common::renderer("gl_frag_depth_decides_the_depth_test_on_both_renderers");
    for (depth, want) in [(".99", [0, 255, 0, 255]), ("-5", [255, 0, 0, 255])] {
        let scene = load_glib(&dir, glib, &[&format!("uDepth={depth}")]);
        let cpu = shadelab_raster::render(&scene, &options(8)).unwrap().pixel(4, 4);
        assert_eq!(cpu, want, "cpu, gl_FragDepth = {depth}");
        if let Some(renderer) = renderer.as_mut() {
            assert_eq!(centre(renderer, &scene), want, "gpu, gl_FragDepth = {depth}");
        }
    }
}
