//! `shadelab shader check` and `shadelab shader export --wgsl`, run as a user runs them.

use std::process::Output;

use shadelab_testkit::scratch;

fn shadelab(args: &[&str]) -> Output {
    shadelab_testkit::cli::run(env!("CARGO_BIN_EXE_shadelab"), args)
}

/// `shader check` of the pair whose fragment shader reads a misspelt varying.
const CHECK_UNKNOWN_VARIABLE: [&str; 4] = [
    "shader",
    "check",
    "crates/glsl/tests/broken/unknown-variable.vert",
    "crates/glsl/tests/broken/unknown-variable.frag",
];

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_reports_uniforms_attributes_and_varyings() {
    let out = shadelab(&[
        "shader",
        "check",
        "crates/glsl/tests/corpus/course-ads-perfragment.vert",
        "crates/glsl/tests/corpus/course-ads-perfragment.frag",
    ]);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", text(&out.stderr));
    assert!(stdout.contains("translate and validate"), "{stdout}");
    assert!(stdout.contains("location 0  aVertex"), "{stdout}");
    assert!(stdout.contains("location 1  aNormal"), "{stdout}");
    assert!(stdout.contains("uniforms (block ShadelabUniforms, group 0 binding 1, std140, 80 bytes):"), "{stdout}");
    assert!(stdout.contains("offset   12  float  uKa"), "{stdout}");
    assert!(stdout.contains("offset   32  vec4   uColor"), "{stdout}");
    assert!(stdout.contains("offset   68  bool   uFlat"), "{stdout}");
    assert!(stdout.contains("location 0  flat          vec3   vNf"), "{stdout}");
    assert!(stdout.contains("location 1  smooth        vec3   vNs"), "{stdout}");
    assert!(stdout.contains("state block (ShadelabState, binding 0): read"), "{stdout}");
}

#[test]
fn check_accepts_the_builtin_programs() {
    let out = shadelab(&["shader", "check", "shaders/phong.vert", "shaders/phong.frag"]);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", text(&out.stderr));
    assert!(stdout.contains("uniforms: none"), "{stdout}");
    assert!(stdout.contains("vECpos"), "{stdout}");
}

#[test]
fn check_reports_errors_at_the_users_line_and_column() {
    let out = shadelab(&CHECK_UNKNOWN_VARIABLE);
    assert!(!out.status.success());
    let stderr = text(&out.stderr);
    assert!(stderr.contains("unknown-variable.frag:6:53: unknown variable `vColour`"), "{stderr}");
    assert!(stderr.contains("6 |     fFragColor = vec4( normalize( vNormal ), 1. ) * vColour;"), "{stderr}");
    assert!(stderr.contains('^'), "{stderr}");
}

#[test]
fn check_hints_at_a_pair_given_the_wrong_way_round() {
    let out = shadelab(&["shader", "check", "shaders/phong.frag", "shaders/phong.vert"]);
    assert!(!out.status.success());
    let stderr = text(&out.stderr);
    assert!(stderr.contains("hint: the vertex shader comes first: shaders/phong.vert shaders/phong.frag"), "{stderr}");
    // A pair in the right order that fails gets no such hint.
    let out = shadelab(&CHECK_UNKNOWN_VARIABLE);
    assert!(!text(&out.stderr).contains("hint:"), "{}", text(&out.stderr));
}

#[test]
fn check_of_a_scene_refuses_program_values_the_shaders_cannot_take() {
    let dir = scratch!("cli-shader", "check-values");
    std::fs::write(dir.join("s.vert"), "#version 120\nvoid main() { gl_Position = ftransform(); }\n").unwrap();
    std::fs::write(dir.join("s.frag"), "#version 120\nuniform float uF;\nvoid main() { gl_FragColor = vec4(uF); }\n")
        .unwrap();
    std::fs::write(
        dir.join("s.glib"),
        "##OpenGL GLIB\nVertex s.vert\nFragment s.frag\nProgram P  uF {1 0 0}\nTeapot 2\n",
    )
    .unwrap();
    let out = shadelab(&["shader", "check", dir.join("s.glib").to_str().unwrap()]);
    assert!(!out.status.success());
    let stderr = text(&out.stderr);
    assert!(stderr.contains("s.glib:4:15: program `P`: uniform `uF` is declared `float`"), "{stderr}");
    assert!(stderr.contains(" 4 | Program P  uF {1 0 0}"), "{stderr}");
}

#[test]
fn check_takes_a_scene_alone() {
    let out = shadelab(&["shader", "check", "examples/course/timer-pattern.glib", "shaders/phong.frag"]);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("a GLIB scene is checked alone"), "{}", text(&out.stderr));
}

#[test]
fn check_reports_a_missing_file() {
    let out = shadelab(&["shader", "check", "no/such.vert", "shaders/phong.frag"]);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("no/such.vert: cannot read the shader"), "{}", text(&out.stderr));
}

#[test]
fn export_writes_wgsl_for_both_stages() {
    // A folder that does not exist yet: export makes it.
    let dir = scratch!("cli-shader", "export").join("wgsl");
    let out = shadelab(&[
        "shader",
        "export",
        "--wgsl",
        "crates/glsl/tests/corpus/chapter-spot.vert",
        "crates/glsl/tests/corpus/chapter-spot.frag",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let vert = std::fs::read_to_string(dir.join("chapter-spot.vert.wgsl")).expect("vertex WGSL written");
    let frag = std::fs::read_to_string(dir.join("chapter-spot.frag.wgsl")).expect("fragment WGSL written");
    assert!(vert.contains("@vertex"), "{vert}");
    assert!(frag.contains("@fragment"), "{frag}");
    assert!(frag.contains("// group 0, binding 1: ShadelabUniforms, 16 bytes: float uAngle @0"), "{frag}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_of_a_glib_scene_checks_each_of_its_programs() {
    let out = shadelab(&["shader", "check", "examples/course/two-pass-toon.glib"]);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", text(&out.stderr));
    assert!(stdout.contains("== program Scene (line 30): examples/course/two-pass-scene.vert + "), "{stdout}");
    assert!(stdout.contains("== program Toon (line 43): examples/course/two-pass-toon.vert + "), "{stdout}");
    assert_eq!(stdout.matches("translate and validate").count(), 2, "{stdout}");
    assert!(stdout.contains("uImageUnit"), "{stdout}");
    // Only built-ins: nothing to check, said so.
    let out = shadelab(&["shader", "check", "examples/phong-teapot.glib"]);
    assert!(out.status.success());
    assert!(text(&out.stdout).contains("no program uses the user's GLSL"), "{}", text(&out.stdout));
    // One shader alone is neither a pair nor a scene.
    let out = shadelab(&["shader", "check", "examples/course/two-pass-toon.vert"]);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("give a vertex and a fragment shader"), "{}", text(&out.stderr));
}

#[test]
fn export_glsl_writes_a_builtin_self_contained_and_keeps_what_exists() {
    let dir = scratch!("cli-shader", "export-glsl").join("mine");
    let export = |extra: &[&str]| {
        shadelab(&[&["shader", "export", "--format", "glsl", "phong", "-o", dir.to_str().unwrap()], extra].concat())
    };
    let out = export(&[]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let frag = std::fs::read_to_string(dir.join("phong.frag")).expect("fragment shader written");
    assert!(!frag.contains("#include") && frag.contains("vec4 ADSLightModel("), "the library is spliced in:\n{frag}");
    // The copy checks as a user's own pair.
    let (v, f) = (dir.join("phong.vert"), dir.join("phong.frag"));
    let out = shadelab(&["shader", "check", v.to_str().unwrap(), f.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    // A second export does not replace the user's edits, unless told to.
    std::fs::write(&f, "// my edits\n").unwrap();
    let out = export(&[]);
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("phong.vert exists already; pass --force to replace it"),
        "{}",
        text(&out.stderr)
    );
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "// my edits\n");
    assert!(export(&["--force"]).status.success());
    assert_eq!(std::fs::read_to_string(&f).unwrap(), frag);
    // No format, or a name that is no built-in, says what to give.
    let out = shadelab(&["shader", "export", "phong"]);
    assert!(text(&out.stderr).contains("say which format to export"), "{}", text(&out.stderr));
    let out = shadelab(&["shader", "export", "--format", "wgsl", "toon"]);
    assert!(text(&out.stderr).contains("no built-in program `toon`"), "{}", text(&out.stderr));
}

#[test]
fn check_takes_a_scenes_geometry_and_tessellation_shaders() {
    let out = shadelab(&["shader", "check", "examples/course/geometry-sphere.glib"]);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", text(&out.stderr));
    assert!(stdout.contains("+ a geometry shader +"), "{stdout}");
    assert!(stdout.contains("geometry: takes triangles, emits triangle_strip (at most 240 vertices each)"), "{stdout}");
    let out = shadelab(&["shader", "check", "examples/course/tessellation-bezier.glib", "--glsl"]);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", text(&out.stderr));
    assert!(stdout.contains("tessellation: patches of 16 vertices out, quads, equal_spacing"), "{stdout}");
    assert!(stdout.contains("tessellation-bezier.tcs (generated: a compute shader)"), "{stdout}");
}
