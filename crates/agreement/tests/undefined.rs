//! Results the GLSL spec leaves undefined where Mesa's compiler gives a
//! definite one, which course shaders rely on: the CPU interpreter gives
//! Mesa's result, and the GPU renderer (on lavapipe in CI) shows the same
//! pixels. Each case is a fragment stage on a quad filling the window, read
//! at its centre, against the value the arithmetic gives.

mod common;

use std::path::Path;
use std::sync::Arc;

use glam::UVec2;
use shadelab_files::MemoryFiles;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Overrides, Scene};

/// A scene whose fragment stage writes `colour` (an RGB expression that may
/// read `uniform float uX = -0.5`, `uN = 2.` and `const float TWO = 2.`).
fn scene(colour: &str) -> Scene {
    let vertex =
        "#version 330 compatibility\nvoid main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n";
    let fragment = format!(
        "#version 330 compatibility\nuniform float uX;\nuniform float uN;\nconst float TWO = 2.;\n\
         void main() {{ gl_FragColor = vec4({colour}, 1.); }}\n"
    );
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nVertex p.vert\nFragment p.frag\n\
                Program P  uX -0.5  uN 2.\nQuadXY 0 2\n";
    let files = MemoryFiles::new().with("t/p.vert", vertex).with("t/p.frag", fragment).with("t/t.glib", glib);
    Scene::load_in(Arc::new(files), Path::new("t/t.glib"), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()))
}

/// Draws [`scene`] of `colour` on the CPU, whose centre pixel must be
/// `want`, and on the GPU where there is one, whose pixel must be the CPU's.
fn agrees(test: &str, colour: &str, want: [u8; 3]) {
    let scene = scene(colour);
    let options = RenderOptions { size: Some(UVec2::splat(4)), samples: 1 };
    let cpu = shadelab_raster::render(&scene, &options).unwrap().pixel(2, 2);
    assert_eq!(cpu[..3], want, "CPU: {colour}");
    if let Some(mut renderer) = common::renderer(test) {
        assert_eq!(renderer.render(&scene, &options).unwrap().pixel(2, 2), cpu, "GPU and CPU: {colour}");
    }
}

/// `pow(x, y)` with x < 0 is undefined (GLSL 4.60 §8.2); Mesa's NIR turns
/// a constant exponent of 0, 1, 2 or 4 into multiplications, per
/// component, and computes any other as `exp2(y·log2(x))` = NaN, which
/// the target stores as 0 (`shadelab_interp::math::constant_pow`).
#[test]
fn pow_of_a_negative_base_is_mesas_for_constant_exponents() {
    // x = -0.5: x² = .25, x⁴ = .0625, x¹ = -.5, x⁰ = 1; NaN reads as 0.
    let cases = [
        ("0.5 + pow(uX, 1.)*0.5, -pow(uX, 3.)*4., pow(uX, 2.)*2.", [64, 0, 128]),
        ("pow(uX, 4.)*8., -pow(uX, 5.)*16., pow(uX, 0.)*0.5", [128, 0, 128]),
        ("-pow(uX, -1.)*0.25, pow(uX, -2.)*0.125, 0.5+0.5*pow(uX, 0.5)", [0, 0, 0]),
        ("pow(uX, TWO)*2., pow(vec2(uX), vec2(2.)).y*2., pow(vec2(uX), vec2(3., 4.)).y*8.", [128, 128, 128]),
        ("0.5 + pow(uX, uN)*2., pow(vec2(uX), vec2(3., 4.)).x, 0.5", [0, 0, 128]),
    ];
    for (colour, want) in cases {
        agrees("pow_of_a_negative_base_is_mesas_for_constant_exponents", colour, want);
    }
}

/// GPUs compute in 32 bits: `length` of a vector whose square overflows is
/// ∞ there (the interpreter once summed in 64 bits and gave a number), and
/// `smoothstep` with equal edges saturates its NaN to 0, as `clamp` does.
#[test]
fn arithmetic_overflows_and_saturates_as_on_the_gpu() {
    let colour = "isinf(length(vec2(uX * 4e30, 1.))) ? 1. : 0., isnan(smoothstep(uN, uN, uN)) ? 1. : 0.5, \
                  smoothstep(uN, uN, uN) + 0.5";
    agrees("arithmetic_overflows_and_saturates_as_on_the_gpu", colour, [255, 128, 128]);
}

/// `float(int(x))` within the integers is `trunc(x)` on lavapipe, the sign
/// of a zero kept (`1. / float(int(-0.5))` is −∞); out of range it is the
/// conversion's (the integer nearest −∞ there, not −1e20).
#[test]
fn float_of_int_keeps_the_sign_of_zero() {
    let colour = "1. / float(int(uX)) < 0. ? 1. : 0., float(int(uX * 2e20)) < -1e19 ? 1. : 0., \
                  float(int(uX * 5.)) == -2. ? 1. : 0.";
    agrees("float_of_int_keeps_the_sign_of_zero", colour, [255, 0, 255]);
}

/// GPUs flush 32-bit denormals to zero: a product that underflows into
/// them compares equal to 0 and has `sign` 0.
#[test]
fn denormals_are_flushed_to_zero() {
    let colour = "uX * 1e-38 == 0. ? 1. : 0., sign(uX * 1e-38) + 0.5, uX * 1e-38 < 0. ? 1. : 0.5";
    agrees("denormals_are_flushed_to_zero", colour, [255, 128, 128]);
}
