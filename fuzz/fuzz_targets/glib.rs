//! The GLIB parser and the lowering: any text ends in a scene or in errors
//! that render, never in a panic, a hang or an unbounded allocation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shadelab_scene::{Overrides, Scene, Source, parse};

fuzz_target!(|data: &[u8]| {
    // Files the input names are looked up in a folder that has none.
    let (source, _) = Source::from_bytes(std::path::Path::new("/nonexistent/fuzz/f.glib"), data);
    if let Err(e) = parse(&source) {
        let _ = e.render();
    }
    if let Err(e) = Scene::from_source(&source, &Overrides::new()) {
        let _ = e.render();
    }
});
