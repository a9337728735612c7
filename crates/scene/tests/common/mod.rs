//! Helpers shared by the integration tests: a small course folder held in
//! memory (or written to a scratch folder, for the tests of the disk), and
//! loading GLIB text beside it.

#![allow(dead_code)]

use std::fs;
use std::path::PathBuf;
use std::sync::Arc;

use shadelab_files::{FileSource, MemoryFiles};
use shadelab_scene::{Error, Overrides, Scene, Source};

/// A fresh, empty scratch folder under Cargo's test temp dir.
pub fn scratch(name: &str) -> PathBuf {
    shadelab_testkit::scratch!("scene-tests", name)
}

/// The files of a small course folder, `project/`: `light.vert`,
/// `light.frag`, `ovals.vert`, `ovals.frag`, `pleats.vert`, `pleats.frag`
/// and a small `tri.obj`.
pub fn project_files() -> MemoryFiles {
    let mut files = MemoryFiles::new();
    for stem in ["light", "ovals", "pleats"] {
        let vertex = "#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n";
        files.insert(format!("project/{stem}.vert"), vertex);
        files.insert(
            format!("project/{stem}.frag"),
            "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(1.); }\n",
        );
    }
    files.with("project/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
}

/// A scratch folder on disk holding [`project_files`], for the tests that
/// write more files beside them.
pub fn project(name: &str) -> PathBuf {
    let dir = scratch(name);
    let files = project_files();
    for path in files.paths() {
        let name = path.strip_prefix("project").expect("under project/");
        fs::write(dir.join(name), files.read(path).unwrap()).unwrap();
    }
    dir
}

/// `##OpenGL GLIB` and then `body`.
pub fn glib(body: &str) -> String {
    format!("##OpenGL GLIB\n{body}")
}

/// Lowers `text` as the file `project/t.glib` of [`project_files`], held in memory.
pub fn lower(text: &str) -> Result<Scene, Error> {
    lower_set(text, &[])
}

/// [`lower`] with `--set` items.
pub fn lower_set(text: &str, set: &[&str]) -> Result<Scene, Error> {
    let overrides = Overrides::parse(set).expect("overrides parse");
    Scene::from_source_in(Arc::new(project_files()), &Source::new("project/t.glib", text), &overrides)
}

/// Lowers `text` as `project/t.glib` among `files`, and unwraps, printing
/// every error on failure.
pub fn scene_in(files: MemoryFiles, text: &str) -> Scene {
    Scene::from_source_in(Arc::new(files), &Source::new("project/t.glib", text), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()))
}

/// Lowers and unwraps, printing every error on failure.
pub fn scene(text: &str) -> Scene {
    lower(text).unwrap_or_else(|e| panic!("{}", e.render()))
}

/// The error's messages, one `line:col: message` per error, without the file.
pub fn messages(error: &Error) -> Vec<String> {
    error.iter().map(|e| format!("{}:{}: {}", e.line(), e.column(), e.kind())).collect()
}

/// Lowers `text`, expecting failure; the errors as [`messages`].
pub fn errors(text: &str) -> Vec<String> {
    match lower(text) {
        Ok(_) => panic!("expected errors from:\n{text}"),
        Err(e) => messages(&e),
    }
}
