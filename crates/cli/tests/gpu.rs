//! The GPU renderer through the command line: `--renderer gpu|auto`,
//! `--adapter`, `shadelab adapters`, a user's GLSL program with sliders and
//! `--set`, and `shadelab bench --renderer gpu`.
//!
//! Without an adapter these tests skip with a loud message, unless
//! `SHADELAB_REQUIRE_GPU=1` (set by `.ci/run`), which makes that a failure.

use std::path::{Path, PathBuf};
use std::process::Output;

use shadelab_testkit::cli::text;

fn shadelab(args: &[&str]) -> Output {
    shadelab_testkit::cli::run(env!("CARGO_BIN_EXE_shadelab"), args)
}

/// `shadelab render SCENE -o OUT` with more arguments.
fn render(scene: &str, out: &Path, more: &[&str]) -> Output {
    shadelab(&[&["render", scene, "-o", out.to_str().unwrap()], more].concat())
}

fn out_dir() -> PathBuf {
    shadelab_testkit::tmp_dir!("cli-gpu")
}

fn pixel(path: &Path, x: u32, y: u32) -> [u8; 4] {
    image::open(path).unwrap().to_rgba8().get_pixel(x, y).0
}

#[test]
fn render_gpu_writes_the_cpu_renderers_image() {
    if !shadelab_gpu::testing::adapter_or_skip("render_gpu_writes_the_cpu_renderers_image") {
        return;
    }
    let (gpu, cpu) = (out_dir().join("phong-gpu.png"), out_dir().join("phong-cpu.png"));
    for (renderer, path) in [("gpu", &gpu), ("cpu", &cpu)] {
        let output = render("examples/phong-teapot.glib", path, &["--size", "128x128", "--renderer", renderer]);
        assert!(output.status.success(), "{}", text(&output));
    }
    let (a, b) = (image::open(&gpu).unwrap().to_rgba8(), image::open(&cpu).unwrap().to_rgba8());
    assert_eq!(a.dimensions(), (128, 128));
    let far = a.pixels().zip(b.pixels()).filter(|(p, q)| (0..4).any(|c| p.0[c].abs_diff(q.0[c]) > 3)).count();
    assert!(far < 128 * 128 / 100, "{far} pixels differ by more than 3/255");
}

#[test]
fn auto_draws_built_ins_on_the_cpu_and_the_users_glsl_on_the_gpu() {
    // `auto` is the default: built-in programs get the bit-exact CPU image.
    let path = out_dir().join("auto.png");
    let output = render("examples/flat-teapot.glib", &path, &["--size", "64x64"]);
    assert!(output.status.success(), "{}", text(&output));
    assert!(text(&output).contains("CPU renderer)"), "{}", text(&output));
    // A scene with the user's GLSL goes to the GPU, and says so.
    let output = render("crates/cli/tests/data/ovals.glib", &path, &["--size", "64x64"]);
    if shadelab_gpu::adapter_available() {
        assert!(output.status.success(), "{}", text(&output));
        assert!(text(&output).contains("GPU renderer on"), "{}", text(&output));
    } else {
        assert!(text(&output).contains("no GPU adapter was found"), "{}", text(&output));
    }
}

#[test]
fn user_glsl_with_sliders_renders_and_follows_set() {
    if !shadelab_gpu::testing::adapter_or_skip("user_glsl_with_sliders_renders_and_follows_set") {
        return;
    }
    let glib = "crates/cli/tests/data/ovals.glib";
    let (plain, set) = (out_dir().join("ovals.png"), out_dir().join("ovals-set.png"));
    let output = render(glib, &plain, &["--size", "96x96", "--renderer", "gpu"]);
    assert!(output.status.success(), "{}", text(&output));
    let output = render(glib, &set, &["--size", "96x96", "--renderer", "gpu", "--set", "uColor=0,1,0,1"]);
    assert!(output.status.success(), "{}", text(&output));
    // ovals.frag: gl_FragColor = uColor * vST.s, so the sphere's centre is
    // orange, and green once uColor is (alpha s, blended over glman's
    // dark background).
    let (a, b) = (pixel(&plain, 48, 48), pixel(&set, 48, 48));
    assert!(a[0] > 60 && a[1] > 20 && a[1] < a[0] && a[2] < 20, "{a:?}");
    assert!(b[1] > 60 && b[1] > 3 * b[0] && b[1] > 3 * b[2], "{b:?}");
    // The CPU renderer interprets the user's GLSL: the same image.
    let cpu = out_dir().join("ovals-cpu.png");
    let output = render(glib, &cpu, &["--size", "96x96", "--renderer", "cpu"]);
    assert!(output.status.success() && text(&output).contains("CPU renderer)"), "{}", text(&output));
    let c = pixel(&cpu, 48, 48);
    assert!(c.iter().zip(a).all(|(x, y)| x.abs_diff(y) <= 2), "{c:?} vs {a:?}");
}

#[test]
fn adapters_are_listed_and_chosen() {
    if !shadelab_gpu::testing::adapter_or_skip("adapters_are_listed_and_chosen") {
        return;
    }
    let output = shadelab(&["adapters"]);
    assert!(output.status.success(), "{}", text(&output));
    assert!(String::from_utf8_lossy(&output.stdout).starts_with("0: "), "{}", text(&output));
    let path = out_dir().join("adapter0.png");
    let output =
        render("examples/flat-teapot.glib", &path, &["--size", "32x32", "--renderer", "gpu", "--adapter", "0"]);
    assert!(output.status.success(), "{}", text(&output));
    let output = render("examples/flat-teapot.glib", &path, &["--renderer", "gpu", "--adapter", "no-such-gpu"]);
    assert!(!output.status.success());
    assert!(text(&output).contains("no adapter matches `no-such-gpu`; the adapters are:"), "{}", text(&output));
    // With `auto`, the default, an adapter asked for is used; the CPU takes none.
    let output = render("examples/flat-teapot.glib", &path, &["--size", "32x32", "--adapter", "0"]);
    assert!(output.status.success() && text(&output).contains("GPU renderer on"), "{}", text(&output));
    let output = render("examples/flat-teapot.glib", &path, &["--renderer", "cpu", "--adapter", "0"]);
    assert!(!output.status.success() && text(&output).contains("--adapter chooses a GPU adapter"), "{}", text(&output));
}

#[test]
fn bench_reports_cpu_and_gpu_time_separately() {
    if !shadelab_gpu::testing::adapter_or_skip("bench_reports_cpu_and_gpu_time_separately") {
        return;
    }
    let output = shadelab(&[
        "bench",
        "crates/cli/tests/data/ovals.glib",
        "--renderer",
        "gpu",
        "--size",
        "64x64",
        "--frames",
        "2",
    ]);
    assert!(output.status.success(), "{}", text(&output));
    let said = String::from_utf8_lossy(&output.stdout);
    assert!(said.contains("CPU ") && said.contains("ms/frame median: uniform updates"), "{said}");
    assert!(said.contains("GPU ") && (said.contains("timestamp queries") || said.contains("wall time")), "{said}");
    assert!(said.contains("slider      `uAd`") && said.contains("one buffer write"), "{said}");
}

#[test]
fn render_gpu_takes_the_timer_from_set_and_shows_a_texture() {
    if !shadelab_gpu::testing::adapter_or_skip("render_gpu_takes_the_timer_from_set_and_shows_a_texture") {
        return;
    }
    let data = "crates/agreement/tests/data/textures";
    let render_66 = |scene: &str, name: &str, set: &[&str]| {
        let path = out_dir().join(name);
        let mut args = vec!["--size", "66x66", "--renderer", "gpu"];
        for s in set {
            args.extend(["--set", s]);
        }
        let output = render(scene, &path, &args);
        assert!(output.status.success(), "{}", text(&output));
        path
    };
    // glman's Timer: 0 in a still image unless --set gives it.
    let timer = format!("{data}/timer.glib");
    assert_eq!(pixel(&render_66(&timer, "timer-0.png", &[]), 33, 33), [0, 0, 255, 255]);
    assert_eq!(pixel(&render_66(&timer, "timer-half.png", &["Timer=0.5"]), 33, 33), [128, 0, 128, 255]);
    // The 2×2 checker PNG on unit 6: its top-left texel (red) at the top left.
    let textured = render_66(&format!("{data}/textured.glib"), "textured.png", &[]);
    assert_eq!(pixel(&textured, 16, 16), [255, 0, 0, 255]);
    assert_eq!(pixel(&textured, 49, 49), [255, 255, 255, 255]);
}

#[test]
fn render_prints_where_the_glsl_was_read_as_the_drivers_read_it() {
    if !shadelab_gpu::testing::adapter_or_skip("render_prints_where_the_glsl_was_read_as_the_drivers_read_it") {
        return;
    }
    let dir = out_dir();
    std::fs::write(dir.join("lenient.vert"), "#version 120\nvoid main() { gl_Position = ftransform(); }\n").unwrap();
    std::fs::write(
        dir.join("lenient.frag"),
        "#version 120\nfloat zero() { return 0; }\nvoid main() { gl_FragColor = vec4(zero()); }\n",
    )
    .unwrap();
    let glib =
        "##OpenGL GLIB\nLookAt 0 0 3  0 0 0  0 1 0\nVertex lenient.vert\nFragment lenient.frag\nProgram L\nSphere\n";
    std::fs::write(dir.join("lenient.glib"), glib).unwrap();
    let output = render(dir.join("lenient.glib").to_str().unwrap(), &dir.join("lenient.png"), &["--size", "16x16"]);
    assert!(output.status.success(), "{}", text(&output));
    let want = format!("warning: {}:2:23: `return 0;` in a float function", dir.join("lenient.frag").display());
    assert!(text(&output).contains(&want), "{}\nwanted: {want}", text(&output));
}

/// The `warning:` and `note:` lines of a run's stderr.
fn reported(output: &Output) -> Vec<String> {
    let stderr = String::from_utf8_lossy(&output.stderr);
    stderr.lines().filter(|l| l.starts_with("warning:") || l.starts_with("note:")).map(String::from).collect()
}

#[test]
fn both_renderers_report_the_same_warnings_and_notes() {
    let dir = out_dir().join("notes");
    std::fs::create_dir_all(dir.join("lib")).unwrap();
    // Two `Program` lines of the same shaders: their warnings show once.
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nVertex t.vert\nFragment t.frag\nProgram T  uTint {1 .5 1 1}  uTnit 3.\n\
                QuadXY 0 1\nProgram U  uTint {1 1 1 1}\nQuadXY 0 .5\n";
    let vertex =
        "#version 330 compatibility\nvoid main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n";
    let fragment =
        "#version 330 compatibility\n#include \"LIB\\tint.glsl\"\nvoid main() { gl_FragColor = tinted(vec4(1.)); }\n";
    let tint = "uniform vec4 uTint;\nvec4 tinted(vec4 c) { return c * uTint; }\n";
    for (name, text) in [("t.glib", glib), ("t.vert", vertex), ("t.frag", fragment), ("lib/tint.glsl", tint)] {
        std::fs::write(dir.join(name), text).unwrap();
    }
    let scene = dir.join("t.glib");
    let cpu = render(scene.to_str().unwrap(), &dir.join("cpu.png"), &["--renderer", "cpu", "--size", "8x8"]);
    assert!(cpu.status.success(), "{}", text(&cpu));
    let lines = reported(&cpu);
    let found = lines.iter().filter(|l| l.contains("`LIB\\tint.glsl` found as `lib/tint.glsl`")).count();
    assert_eq!(found, 1, "{lines:?}");
    assert!(lines.iter().any(|l| l.starts_with("note: line 5: Program T") && l.contains("`uTnit`")), "{lines:?}");
    if !shadelab_gpu::testing::adapter_or_skip("both_renderers_report_the_same_warnings_and_notes") {
        return;
    }
    let gpu = render(scene.to_str().unwrap(), &dir.join("gpu.png"), &["--renderer", "gpu", "--size", "8x8"]);
    assert!(gpu.status.success(), "{}", text(&gpu));
    assert_eq!(reported(&gpu), lines, "the GPU renderer reports what the CPU renderer does");
}
