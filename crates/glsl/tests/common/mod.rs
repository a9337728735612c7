//! Helpers shared by the integration tests.

#![allow(dead_code)]

use std::path::PathBuf;

use shadelab_glsl::{ShaderProgram, Source, Stage};

/// `tests/<dir>/<name>.vert` and `.frag`.
pub fn pair(dir: &str, name: &str) -> (Source, Source) {
    let base = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests").join(dir);
    let read = |ext: &str| {
        let path = base.join(format!("{name}.{ext}"));
        Source::read(&shadelab_files::DiskFiles, &path).unwrap_or_else(|e| panic!("{e}"))
    };
    (read("vert"), read("frag"))
}

/// The names of the shader pairs in `tests/<dir>` (file stems, each once, sorted).
pub fn pair_names(dir: &str) -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests").join(dir);
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.path().file_stem()?.to_str().map(String::from))
        .collect();
    names.sort();
    names.dedup();
    names
}

/// Translates a pair, panicking with the rendered error.
pub fn translate(dir: &str, name: &str) -> ShaderProgram {
    let (v, f) = pair(dir, name);
    shadelab_glsl::translate(&v, &f).unwrap_or_else(|e| panic!("{name} does not translate:\n{e}"))
}

/// The stage's WGSL, parsed and validated again by naga: what `shader export
/// --wgsl` writes must be usable on its own.
pub fn wgsl_round_trip(name: &str, stage: &Stage) {
    let wgsl = stage.wgsl().unwrap_or_else(|e| panic!("{name}: {e}"));
    let module =
        naga::front::wgsl::parse_str(&wgsl).unwrap_or_else(|e| panic!("{name}: WGSL does not parse: {e}\n{wgsl}"));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: WGSL does not validate: {e:?}\n{wgsl}"));
}
