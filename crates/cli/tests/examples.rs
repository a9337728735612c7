//! End to end: every example scene renders, is not blank, and matches its
//! golden image; the `shadelab render` command writes PNGs and reports bad
//! input clearly.
//!
//! Tolerance: the CPU renderer is deterministic; a channel may differ by 1
//! (libm's `powf` rounding on another platform) in at most 0.5% of pixels.

use std::path::Path;
use std::process::Output;

use glam::UVec2;
use shadelab_golden::{Tolerance, assert_golden};
use shadelab_raster::{RenderOptions, render};
use shadelab_scene::{Overrides, Scene};
use shadelab_testkit::{examples, fit_long_side, scratch, workspace};

const LONG_SIDE: u32 = 160;
const TOLERANCE: Tolerance = Tolerance { max_channel_delta: 1, max_bad_fraction: 0.005 };

/// The scene's window size scaled so its long side is `LONG_SIDE`.
fn test_size(scene: &Scene) -> UVec2 {
    fit_long_side(scene.window_size, LONG_SIDE)
}

#[test]
fn every_example_renders_and_matches_its_golden() {
    let examples = examples();
    assert!(examples.len() >= 14, "the chapter's scenes are missing: {examples:?}");
    for path in examples {
        let scene = Scene::load(&path, &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()));
        let size = test_size(&scene);
        let image = render(&scene, &RenderOptions { size: Some(size), samples: 1 }).unwrap();
        let background = shadelab_raster::to_rgba8(scene.background);
        let lit = image.rgba8().chunks_exact(4).filter(|p| **p != background).count();
        let share = lit as f32 / (size.x * size.y) as f32;
        assert!(share > 0.03, "{} is nearly blank ({:.1}% of pixels drawn)", path.display(), share * 100.0);
        let name = path.file_stem().unwrap().to_string_lossy();
        let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/examples/{name}.png"));
        assert_golden(&golden, image.rgba8(), size.x, size.y, TOLERANCE);
    }
}

fn shadelab(args: &[&str]) -> Output {
    shadelab_testkit::cli::run(env!("CARGO_BIN_EXE_shadelab"), args)
}

#[test]
fn render_writes_a_png_and_honours_set() {
    let dir = scratch!("cli-examples", "render");
    let out = dir.join("teapot.png");
    let out_text = out.to_string_lossy().into_owned();
    let args = ["render", "examples/phong-teapot.glib", "-o", &out_text, "--size", "64x48"];
    let run = shadelab(&args);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let first = image::open(&out).unwrap().to_rgba8();
    assert_eq!(first.dimensions(), (64, 48));
    let run = shadelab(&[&args[..], &["--set", "uKd=0", "--set", "uKs=0"]].concat());
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let dimmer = image::open(&out).unwrap().to_rgba8();
    let sum = |i: &image::RgbaImage| i.as_raw().iter().map(|&b| u64::from(b)).sum::<u64>();
    assert!(sum(&dimmer) < sum(&first), "--set uKd=0 uKs=0 must darken the teapot");
    // No temporary files are left beside the output.
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, vec![std::ffi::OsString::from("teapot.png")]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn render_reports_bad_input() {
    let out = std::env::temp_dir().join("shadelab-cli-never-written.png");
    let out = out.to_string_lossy();
    let cases: [(&[&str], &str); 5] = [
        (&["render", "examples/phong-teapot.glib", "-o", &out, "--set", "uNope=1"], "uNope"),
        (&["render", "examples/phong-teapot.glib", "-o", &out, "--size", "0x10"], "1 to 8192"),
        (&["render", "examples/phong-teapot.glib", "-o", &out, "--samples", "3"], "1, 4, 9 or 16"),
        (&["render", "examples/phong-teapot.glib", "-o", "never-written.jpg"], "name the file .png, not .jpg"),
        (&["render", "no-such-scene.glib", "-o", &out], "no-such-scene.glib"),
    ];
    for (args, expected) in cases {
        let run = shadelab(args);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{args:?} succeeded");
        assert!(stderr.contains(expected), "{args:?}: expected {expected:?} in:\n{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    assert!(!Path::new(&*out).exists());
}

#[test]
fn the_cpu_renderer_runs_a_geometry_shader() {
    let dir = scratch!("cli-examples", "geometry-cpu");
    let out = dir.join("sphere.png");
    let out_text = out.to_string_lossy().into_owned();
    let args =
        ["render", "examples/course/geometry-sphere.glib", "-o", &out_text, "--renderer", "cpu", "--size", "48x48"];
    let run = shadelab(&args);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(stderr.contains("CPU renderer"), "{stderr}");
    let image = image::open(&out).unwrap().to_rgba8();
    let centre = image.get_pixel(24, 24).0;
    assert!(centre[0] > 150 && centre[2] < 80, "the orange ball the geometry shader made: {centre:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn supersampling_smooths_edges() {
    let scene = Scene::load(workspace().join("examples/flat-teapot.glib"), &Overrides::new()).unwrap();
    let size = Some(UVec2::new(80, 80));
    let one = render(&scene, &RenderOptions { size, samples: 1 }).unwrap();
    let four = render(&scene, &RenderOptions { size, samples: 4 }).unwrap();
    let distinct = |t: &shadelab_raster::Target| {
        t.rgba8().chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect::<std::collections::HashSet<_>>().len()
    };
    // Resolved edge pixels blend face and background colours.
    assert!(distinct(&four) > distinct(&one));
}

#[test]
fn big_triangles_lose_their_pool_of_light_to_gouraud() {
    let scene = Scene::load(workspace().join("examples/big-triangles.glib"), &Overrides::new()).unwrap();
    let image = render(&scene, &RenderOptions { size: Some(UVec2::new(200, 100)), samples: 1 }).unwrap();
    let luma = |x: u32, y: u32| image.pixel(x, y)[..3].iter().map(|&c| u32::from(c)).sum::<u32>();
    // The light is above each square's centre (the left one's at pixel
    // 73, 50, the right one's at 127, 50). Its four corners are equally far
    // from it, so per-vertex lighting gives them one colour and interpolates
    // it: the left square is one flat colour, centre as corner. Per-fragment
    // lighting finds the bright pool and the highlight under the light.
    let gouraud = luma(73, 50);
    assert_eq!([luma(45, 67), luma(60, 50), luma(90, 35)], [gouraud; 3]);
    let phong = luma(127, 50);
    assert!(phong > 4 * gouraud, "Phong {phong}, Gouraud {gouraud}");
}

#[test]
fn render_writes_opaque_pixels_unless_alpha_is_asked_for() {
    // A transparent background: glman's window shows it opaque, and so does the PNG.
    let dir = scratch!("cli-examples", "alpha");
    std::fs::write(dir.join("clear.glib"), "##OpenGL GLIB\nBackground 0 0 0 0\nTranslate 0 0 -3\nSphere .5\n").unwrap();
    let (scene, out) = (dir.join("clear.glib"), dir.join("clear.png"));
    let render = |extra: &[&str]| {
        let args =
            [&["render", scene.to_str().unwrap(), "-o", out.to_str().unwrap(), "--size", "16x16"], extra].concat();
        let run = shadelab(&args);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        image::open(&out).unwrap().to_rgba8().get_pixel(0, 0).0
    };
    assert_eq!(render(&[]), [0, 0, 0, 255]);
    assert_eq!(render(&["--alpha"]), [0, 0, 0, 0]);
}
