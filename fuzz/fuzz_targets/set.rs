//! `--set NAME=VALUE` parsing, one item a line of the input, and the
//! overrides applied to a small scene.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shadelab_scene::{Overrides, Scene, Source};

const SCENE: &str = "##OpenGL GLIB\nLight 0  position [1 2 3 1]  spotcutoff <0 30 90>\nBuiltin phong\n\
                     Program P  uKa <0. .2 1.>  uColor {1. .5 0.}  uCheck <true>\nTeapot <1 4 8>\n";

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(overrides) = Overrides::parse(text.lines()) else { return };
    let source = Source::new("/nonexistent/fuzz/set.glib", SCENE);
    if let Err(e) = Scene::from_source(&source, &overrides) {
        let _ = e.render();
    }
});
