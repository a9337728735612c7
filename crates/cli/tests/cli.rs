//! The command line as scripts use it: `--json` output that parses (the
//! schemas in docs/json.md), exit statuses (0 success, 1 a failed job, 2 a
//! usage error, 141 a closed pipe), `compare --fail-above` as a CI gate,
//! completions and the manual page.

use std::process::{Command, Output, Stdio};

use serde_json::Value;
use shadelab_testkit::{cli, scratch};

fn shadelab(args: &[&str]) -> Output {
    cli::run(env!("CARGO_BIN_EXE_shadelab"), args)
}

/// The command's stdout as JSON (it must succeed).
fn json(args: &[&str]) -> Value {
    let stdout = cli::ok(shadelab(args));
    serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}):\n{stdout}"))
}

#[test]
fn bench_json_reports_the_frame_times() {
    let v = json(&[
        "bench",
        "examples/phong-teapot.glib",
        "--renderer",
        "cpu",
        "--size",
        "48x48",
        "--frames",
        "3",
        "--json",
    ]);
    assert_eq!(v["renderer"], "cpu");
    assert_eq!(v["size"], serde_json::json!([48, 48]));
    assert_eq!(v["frames"], 3);
    let (min, median, max) =
        (v["min_ms"].as_f64().unwrap(), v["median_ms"].as_f64().unwrap(), v["max_ms"].as_f64().unwrap());
    assert!(0.0 < min && min <= median && median <= max, "{v}");
    assert!(v["fragments"].as_u64().unwrap() > 100, "{v}");
    let rate = v["fragments"].as_f64().unwrap() / (median / 1e3);
    assert!((v["fragments_per_s"].as_f64().unwrap() / rate - 1.0).abs() < 1e-9, "{v}");
    assert!(v["adapter"].is_null() && v["threads"].as_u64().unwrap() >= 1, "{v}");
}

#[test]
fn compare_json_and_fail_above() {
    let dir = scratch!("cli-json", "compare");
    let out = dir.join("c.png");
    let out = out.to_string_lossy();
    let args = ["compare", "examples/phong-teapot.glib", "--shading-b", "smooth", "--size", "64x64", "-o", &out];
    let v = json(&[&args[..], &["--json"]].concat());
    let share = v["share_above_threshold"].as_f64().unwrap();
    assert!(share > 0.0 && share < 1.0, "Phong and Gouraud differ somewhere, not everywhere: {v}");
    assert_eq!(v["pixels"], 64 * 64);
    assert_eq!(v["failed"], false);
    // Over the limit: the image is written, and the status is 1.
    std::fs::remove_file(&*out).unwrap();
    let limit = format!("{}", share / 2.0);
    let run = shadelab(&[&args[..], &["--fail-above", &limit]].concat());
    assert_eq!(run.status.code(), Some(1), "{}", cli::text(&run));
    assert!(cli::text(&run).contains("more than --fail-above allows"), "{}", cli::text(&run));
    assert!(std::path::Path::new(&*out).is_file());
    // Under it: success.
    let limit = format!("{}", (share * 2.0).min(1.0));
    cli::ok(shadelab(&[&args[..], &["--fail-above", &limit]].concat()));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn shader_check_json_lists_the_interface() {
    let v = json(&["shader", "check", "shaders/phong.vert", "shaders/phong.frag", "--json"]);
    let attributes: Vec<&str> =
        v["attributes"].as_array().unwrap().iter().map(|a| a["name"].as_str().unwrap()).collect();
    assert_eq!(attributes, ["aVertex", "aNormal", "aTexCoord0"]);
    assert_eq!(v["varyings"][0]["name"], "vNormal");
    assert_eq!(v["uses_state"], true);
    let v = json(&["shader", "check", "examples/course/flat-smooth-toggle.glib", "--json"]);
    let program = &v["programs"][0];
    assert_eq!(program["program"], "FlatSmooth");
    let names: Vec<&str> =
        program["uniforms"].as_array().unwrap().iter().map(|u| u["name"].as_str().unwrap()).collect();
    assert!(names.contains(&"uShininess") && names.contains(&"uFlat"), "{names:?}");
}

#[test]
fn experiment_json_gives_the_rows_and_the_answer() {
    let dir = scratch!("cli-json", "experiment");
    let out = dir.to_string_lossy();
    let v = json(&["experiment", "shininess", "--exponents", "8,64", "-o", &out, "--json"]);
    assert_eq!(v["experiment"], "shininess");
    let ratios: Vec<f64> = v["rows"].as_array().unwrap().iter().map(|r| r["ratio"].as_f64().unwrap()).collect();
    assert_eq!(ratios.len(), 2);
    assert!(ratios.iter().all(|r| (3.8..4.3).contains(r)), "s'/s is about 4: {ratios:?}");
    let v = json(&["experiment", "granularity", "--ladder", "1,8", "--size", "48x48", "-o", &out, "--json"]);
    assert_eq!(v["rungs"].as_array().unwrap().len(), 2);
    assert!(v["rungs"][0]["triangles"].as_u64() < v["rungs"][1]["triangles"].as_u64());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn adapters_json_parses_and_none_is_a_failure() {
    let run = shadelab(&["adapters", "--json"]);
    let v: Value = serde_json::from_slice(&run.stdout).expect("JSON even with no adapter");
    let count = v["adapters"].as_array().unwrap().len();
    assert_eq!(run.status.success(), count > 0, "{}", cli::text(&run));
}

#[test]
fn usage_errors_exit_with_2_before_any_work() {
    for args in [
        &["render", "examples/phong-teapot.glib", "-o", "never.png", "--samples", "3"][..],
        &["bench", "examples/phong-teapot.glib", "--frames", "0"],
        &["render", "examples/phong-teapot.glib", "-o", "never.png", "--threads", "0"],
        &["shader", "export", "--format", "hlsl", "phong"],
        &["compare", "examples/phong-teapot.glib", "-o", "never.png", "--fail-above", "2"],
        &["no-such-command"],
    ] {
        let run = shadelab(args);
        assert_eq!(run.status.code(), Some(2), "{args:?}: {}", cli::text(&run));
    }
    // A bad scene is a failed job, not a usage error.
    let run = shadelab(&["render", "no-such-scene.glib", "-o", "never.png"]);
    assert_eq!(run.status.code(), Some(1));
}

#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_quietly_with_141() {
    // `shadelab man | head -1`: the reader closes the pipe after a line.
    let mut child = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["shader", "check", "shaders/exact.vert", "shaders/exact.frag", "--glsl"])
        .current_dir(shadelab_testkit::workspace())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let run = child.wait_with_output().unwrap();
    assert_eq!(run.status.code(), Some(141), "{}", cli::text(&run));
    assert!(run.stderr.is_empty(), "nothing on stderr: {}", String::from_utf8_lossy(&run.stderr));
}

#[test]
fn completions_and_the_manual_page() {
    let bash = cli::ok(shadelab(&["completions", "bash"]));
    assert!(bash.contains("_shadelab()") && bash.contains("render"), "{}", &bash[..200.min(bash.len())]);
    let man = cli::ok(shadelab(&["man"]));
    assert!(man.contains(".TH shadelab 1") && man.contains("Exit status"), "{}", &man[..200.min(man.len())]);
}
