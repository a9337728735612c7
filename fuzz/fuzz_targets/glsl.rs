//! The GLSL translator and naga's validation, as `shadelab shader check`
//! runs them (no GPU): a vertex and a fragment shader, split at the first
//! NUL byte of the input (all of it is the vertex shader when there is none,
//! and the fragment shader is then a minimal one).
#![no_main]

use libfuzzer_sys::fuzz_target;
use shadelab_glsl::{Source, translate};

const FRAGMENT: &str = "#version 330 compatibility\nout vec4 fFragColor;\nvoid main() { fFragColor = vec4(1.); }\n";

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let (vertex, fragment) = text.split_once('\0').unwrap_or((&text, FRAGMENT));
    let vertex = Source::new("fuzz.vert", vertex);
    let fragment = Source::new("fuzz.frag", fragment);
    if let Err(e) = translate(&vertex, &fragment) {
        let _ = e.to_string();
    }
});
