//! Helpers shared by the integration tests: scratch folders with shader
//! files, and loading GLIB text from them.

#![allow(dead_code)]

use std::fs;
use std::path::PathBuf;

use shadelab_scene::{Error, Overrides, Scene, Source};

/// A fresh, empty scratch folder under Cargo's test temp dir.
pub fn scratch(name: &str) -> PathBuf {
    shadelab_testkit::scratch!("scene-tests", name)
}

/// A scratch folder holding `light.vert`, `light.frag`, `ovals.vert`,
/// `ovals.frag`, `pleats.vert`, `pleats.frag` and a small `tri.obj`.
pub fn project(name: &str) -> PathBuf {
    let dir = scratch(name);
    for stem in ["light", "ovals", "pleats"] {
        fs::write(
            dir.join(format!("{stem}.vert")),
            "#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n",
        )
        .unwrap();
        fs::write(
            dir.join(format!("{stem}.frag")),
            "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(1.); }\n",
        )
        .unwrap();
    }
    fs::write(dir.join("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    dir
}

/// `##OpenGL GLIB` and then `body`.
pub fn glib(body: &str) -> String {
    format!("##OpenGL GLIB\n{body}")
}

/// Lowers `text` as the file `t.glib` of a fresh [`project`] folder.
pub fn lower(text: &str) -> Result<Scene, Error> {
    lower_set(text, &[])
}

/// [`lower`] with `--set` items.
pub fn lower_set(text: &str, set: &[&str]) -> Result<Scene, Error> {
    let dir = project("lower");
    let overrides = Overrides::parse(set).expect("overrides parse");
    Scene::from_source(&Source::new(dir.join("t.glib"), text), &overrides)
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
