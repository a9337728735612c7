//! `shadelab explain` and `shadelab compare` end to end: the explained colour
//! is the rendered pixel, the JSON has the documented schema
//! (docs/explain.md), and compare's numbers are the known ones.

use std::process::Output;

use serde_json::Value;
use shadelab_testkit::cli::ok;
use shadelab_testkit::scratch;

fn shadelab(args: &[&str]) -> Output {
    shadelab_testkit::cli::run(env!("CARGO_BIN_EXE_shadelab"), args)
}

const SCENE: &str = "crates/raster/tests/data/explain.glib";

#[test]
fn explain_json_has_the_schema_and_the_rendered_colour() {
    let dir = scratch!("cli-insight", "explain");
    let png = dir.join("scene.png");
    ok(shadelab(&["render", SCENE, "-o", png.to_str().unwrap()]));
    let image = image::open(&png).unwrap().to_rgba8();
    for (x, y, shading) in [(15, 15, "flat"), (100, 15, "anisotropic"), (20, 45, "spot"), (55, 17, "smooth")] {
        let text = ok(shadelab(&["explain", SCENE, "--pixel", &format!("{x},{y}"), "--json"]));
        let json: Value = serde_json::from_str(&text).expect("explain --json prints JSON");
        assert_eq!(json["program"]["shading"], shading, "pixel {x},{y}");
        let rgba: Vec<u8> = json["rgba8"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as u8).collect();
        assert_eq!(rgba, image.get_pixel(x, y).0, "pixel {x},{y}");
        for key in ["object", "label", "triangle", "vertices", "front_facing", "depth", "provoking", "weights"] {
            assert!(!json["hit"][key].is_null(), "hit.{key} missing at {x},{y}");
        }
        let evaluations = json["evaluations"].as_array().unwrap();
        assert!(!evaluations.is_empty());
        for evaluation in evaluations {
            for key in ["stage", "weight", "front", "V", "N", "E", "emission", "global_ambient", "sum", "color"] {
                assert!(!evaluation[key].is_null(), "evaluation.{key} missing at {x},{y}");
            }
            let light = &evaluation["lights"][0];
            for key in ["L", "n_dot_l", "specular_vector", "specular_power", "attenuation", "spot", "diffuse"] {
                assert!(!light[key].is_null(), "lights[0].{key} missing at {x},{y}");
            }
        }
    }
    let background = ok(shadelab(&["explain", SCENE, "--pixel", "60,45", "--json"]));
    let json: Value = serde_json::from_str(&background).unwrap();
    assert!(json["hit"].is_null());
}

#[test]
fn explain_text_shows_the_equation() {
    let text = ok(shadelab(&["explain", SCENE, "--pixel", "100,15"]));
    for needle in ["Sphere (line", "program anisotropic", "light 0: L =", "N·L =", "attenuation", "pixel  = ["] {
        assert!(text.contains(needle), "`{needle}` missing from:\n{text}");
    }
    let error = shadelab(&["explain", SCENE, "--pixel", "500,1"]);
    assert!(!error.status.success());
    assert!(String::from_utf8_lossy(&error.stderr).contains("outside the 120×64 image"));
}

#[test]
fn compare_of_a_scene_with_itself_is_zero_and_of_two_known_images_known() {
    let dir = scratch!("cli-insight", "compare");
    let out = dir.join("same.png");
    let same = ok(shadelab(&["compare", SCENE, SCENE, "-o", out.to_str().unwrap()]));
    assert!(same.contains("max difference   0 / 255"), "{same}");
    assert!(same.contains("PSNR             ∞"), "{same}");
    assert!(same.contains("above threshold  0 of 7680 pixels"), "{same}");
    let sheet = image::open(&out).unwrap();
    assert_eq!((sheet.width(), sheet.height()), (3 * 120 + 8, 64));

    // Two 2×1 images: pixel 0 differs by (10, 0, 0), pixel 1 by (0, 0, 1).
    let a = dir.join("a.png");
    let b = dir.join("b.png");
    image::save_buffer(&a, &[100, 100, 100, 255, 50, 50, 50, 255], 2, 1, image::ExtendedColorType::Rgba8).unwrap();
    image::save_buffer(&b, &[110, 100, 100, 255, 50, 50, 51, 255], 2, 1, image::ExtendedColorType::Rgba8).unwrap();
    let known = ok(shadelab(&["compare", a.to_str().unwrap(), b.to_str().unwrap(), "-o", out.to_str().unwrap()]));
    // mean = 11 / 6 channels; mse = 101 / 6; PSNR = 10 log10(255² · 6 / 101) = 35.87 dB.
    assert!(known.contains("max difference   10 / 255"), "{known}");
    assert!(known.contains("mean difference  1.8333"), "{known}");
    assert!(known.contains("PSNR             35.87 dB"), "{known}");
    assert!(known.contains("above threshold  1 of 2 pixels (50.000%)"), "{known}");
}

#[test]
fn compare_shading_b_differs_from_a() {
    let dir = scratch!("cli-insight", "compare-shading");
    let out = dir.join("flat-vs-phong.png");
    let text =
        ok(shadelab(&["compare", SCENE, "-o", out.to_str().unwrap(), "--shading-a", "flat", "--shading-b", "phong"]));
    assert!(!text.contains("max difference   0 / 255"), "{text}");
}

#[test]
fn the_granularity_experiment_writes_its_csv_plot_and_sheet() {
    let dir = scratch!("cli-insight", "granularity");
    let text = ok(shadelab(&[
        "experiment",
        "granularity",
        "examples/granularity-teapot.glib",
        "--ladder",
        "1, 4 16",
        "--size",
        "48x48",
        "-o",
        dir.to_str().unwrap(),
    ]));
    assert!(text.contains("varying teapot1.granularity"), "{text}");
    let csv = std::fs::read_to_string(dir.join("granularity.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 4, "{csv}");
    assert!(rows[0].starts_with("granularity,triangles,max_difference"));
    // Granularity 1 is 32 patches × 2 triangles; the mean difference falls as it grows.
    assert!(rows[1].starts_with("1,64,"), "{csv}");
    let mean = |row: &str| row.split(',').nth(3).unwrap().parse::<f64>().unwrap();
    assert!(mean(rows[3]) < mean(rows[1]), "{csv}");
    let svg = std::fs::read_to_string(dir.join("granularity.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Gouraud against Phong"));
    let sheet = image::open(dir.join("granularity.png")).unwrap();
    assert_eq!((sheet.width(), sheet.height()), (3 * 48 + 8, 3 * 48 + 8));
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    // A parameter that is no granularity is refused before anything renders.
    let run = shadelab(&["experiment", "granularity", "--parameter", "uKa", "-o", dir.to_str().unwrap()]);
    assert!(!run.status.success());
    assert!(String::from_utf8_lossy(&run.stderr).contains("--parameter uKa is not a granularity"));
}

#[test]
fn the_shininess_experiment_finds_about_four_times() {
    let dir = scratch!("cli-insight", "shininess");
    let text = ok(shadelab(&["experiment", "shininess", "--exponents", "32,128", "-o", dir.to_str().unwrap()]));
    let csv = std::fs::read_to_string(dir.join("shininess.csv")).unwrap();
    for row in csv.lines().skip(1) {
        let ratio: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
        assert!((ratio - 4.0).abs() < 0.1, "{row}");
    }
    assert!(text.contains("s' = 4 cos(α/2) s = 4.000 s"), "{text}");
}

#[test]
fn explain_traces_the_users_glsl_by_its_lines() {
    let scene = "examples/course/flat-smooth-toggle.glib";
    let args = ["explain", scene, "--pixel", "30,30", "--size", "64x64"];
    let text = ok(shadelab(&args));
    // flat-smooth-toggle.frag: `if( uFlat )` on line 14, `color = vColorSmooth;` on 17.
    for expected in [
        "your GLSL (flat-smooth-toggle.vert + flat-smooth-toggle.frag)",
        "flat-smooth-toggle.frag:14   if: not taken",
        "flat-smooth-toggle.frag:17   color = ",
        "gl_FragColor = ",
    ] {
        assert!(text.contains(expected), "{expected:?} missing in:\n{text}");
    }
    let json: Value = serde_json::from_str(&ok(shadelab(&[&args[..], &["--json"]].concat()))).expect("JSON");
    assert_eq!(json["program"]["shading"], "glsl");
    assert_eq!(json["program"]["name"], "FlatSmooth");
    let lines = json["shader"]["lines"].as_array().expect("the trace's lines");
    let color = lines.iter().find(|l| l["name"] == "color").expect("the store to color");
    assert_eq!((color["line"].as_u64(), color["kind"].as_str()), (Some(17), Some("store")));
    assert_eq!(json["shader"]["color"], json["color"], "the traced colour is the drawn one");
    assert_eq!(json["shader"]["vertices"].as_array().map(Vec::len), Some(3));
}
