//! Differential test of the CPU interpreter against the GPU (lavapipe in
//! CI): seeded random GLSL expressions over the built-ins, with negative,
//! zero, huge and NaN-producing operands, integer conversions and vector
//! swizzles, each drawn on its own pixel by both renderers and compared.
//! Where the spec leaves a result undefined, the interpreter must give the
//! driver's (see `shadelab_interp`'s crate docs); a difference is a bug in
//! the interpreter or a driver rule it does not know yet.
//!
//! `cargo test -p shadelab-agreement --test differential` runs the short
//! seeded run, over the functions whose undefined cases drivers agree on;
//! `… -- --ignored` the long one over every function, which also lists
//! llvmpipe's own answers to undefined cases (not bugs; see
//! [`LLVMPIPE_APPROXIMATED`]) and what is left to hunt.

mod common;

use std::path::Path;
use std::sync::Arc;

use glam::UVec2;
use shadelab_files::MemoryFiles;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Overrides, Scene};

/// Expressions per shader: one per pixel of an 8×8 image.
const PER_SHADER: usize = 64;

/// SplitMix64: a small seeded generator, so every run draws the same cases.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[(self.next() % items.len() as u64) as usize]
    }
}

/// The operands: uniforms set on the `Program` line (a literal-only
/// subexpression would be folded by naga's constant evaluator, which
/// refuses one that folds to NaN or ∞, before either renderer runs it).
/// `uC` is huge (its square overflows), `uL` small (GPUs and the
/// interpreter flush the denormals it can lead to; where a compiler
/// reassociates a product through them the results may still differ).
const LEAVES: [&str; 12] = ["uA", "uB", "uC", "uD", "uE", "uF", "uG", "uH", "uI", "uJ", "uK", "uL"];
const UNIFORMS: &str = "uA -0.5  uB 0.  uC 1e20  uD 2.5  uE -3.  uF 0.75  uG -2.  uH 0.5  uI 1.  uJ 2.  uK 3.  uL 1e-8";

const UNARY: [&str; 22] = [
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "exp",
    "exp2",
    "log",
    "log2",
    "sqrt",
    "inversesqrt",
    "abs",
    "sign",
    "floor",
    "ceil",
    "fract",
    "round",
    "trunc",
    "radians",
    "degrees",
    "-",
];
const BINARY: [&str; 10] = ["+", "-", "*", "/", "mod", "min", "max", "pow", "atan", "step"];
const TERNARY: [&str; 3] = ["clamp", "mix", "smoothstep"];

/// The functions whose undefined or unspecified cases Mesa's llvmpipe
/// answers its own way: its `exp2`, `log2` and `atan` approximations take
/// a NaN to a number where other drivers give NaN, its `pow(0, y)` is 0
/// for y ≤ 0, and its `sin`, `cos` and `tan` of a huge argument (GLSL sets
/// no precision there) are its range reduction's. The interpreter keeps
/// NaN and computes the trigonometry exactly, so a run that draws them
/// reports such differences, which are not bugs ([`differential`]'s `all`).
const LLVMPIPE_APPROXIMATED: [&str; 9] = ["exp", "exp2", "log", "log2", "pow", "atan", "sin", "cos", "tan"];

/// A random float expression, at most `depth` calls deep, drawing
/// [`LLVMPIPE_APPROXIMATED`] functions only when `all`.
fn expression(rng: &mut Rng, depth: u32, all: bool) -> String {
    if depth == 0 || rng.next().is_multiple_of(4) {
        return rng.pick(&LEAVES).to_string();
    }
    let drawn = |f: &str| all || !LLVMPIPE_APPROXIMATED.contains(&f);
    let mut sub = || expression(rng, depth - 1, all);
    let (a, b, c) = (sub(), sub(), sub());
    match rng.next() % 8 {
        0 | 1 => match rng.pick(&UNARY) {
            "-" => format!("(-{a})"),
            f if drawn(f) => format!("{f}({a})"),
            _ => a,
        },
        2 | 3 => match rng.pick(&BINARY) {
            op @ ("+" | "-" | "*" | "/") => format!("({a} {op} {b})"),
            f if drawn(f) => format!("{f}({a}, {b})"),
            _ => format!("({a} + {b})"),
        },
        4 => format!("{}({a}, {b}, {c})", rng.pick(&TERNARY)),
        5 => match rng.next() % 3 {
            0 => format!("float(int(clamp({a}, -1e6, 1e6)))"),
            1 => format!("length(vec2({a}, {b}))"),
            _ => format!("dot(vec2({a}, {b}), vec2({c}, {a}))"),
        },
        6 => format!("normalize(vec2({a}, {b})).y"),
        _ => format!("vec3({a}, {b}, {c}).zx.y"),
    }
}

/// A fragment stage that writes expression `i` of `cases` at pixel `i`:
/// red `0.5 + atan(e) / 3.2` (±∞ to the edges), green whether it is NaN,
/// blue whether it is ±∞ (drivers differ on `atan(NaN)`: red is compared
/// only where neither renderer gave NaN).
fn fragment(cases: &[String]) -> String {
    let mut body = String::new();
    for (i, e) in cases.iter().enumerate() {
        body += &format!("    {}if (i == {i}) e = {e};\n", if i == 0 { "" } else { "else " });
    }
    format!(
        "#version 330 compatibility\nuniform float uA, uB, uC, uD, uE, uF, uG, uH, uI, uJ, uK, uL;\nvoid main()\n{{\n\
         \tint i = int(gl_FragCoord.x) + 8 * int(gl_FragCoord.y);\n\tfloat e = 0.;\n{body}\
         \tgl_FragColor = vec4(0.5 + atan(e) / 3.2, isnan(e) ? 1. : 0., isinf(e) ? 1. : 0., 1.);\n}}\n"
    )
}

fn scene(cases: &[String]) -> Scene {
    let vertex =
        "#version 330 compatibility\nvoid main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n";
    let glib = format!(
        "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nVertex d.vert\nFragment d.frag\n\
         Program D  {UNIFORMS}\nQuadXY 0 2\n"
    );
    let files = MemoryFiles::new().with("d/d.vert", vertex).with("d/d.frag", fragment(cases)).with("d/d.glib", glib);
    Scene::load_in(Arc::new(files), Path::new("d/d.glib"), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()))
}

/// Runs `shaders` shaders of random expressions from `seed` on both
/// renderers; panics listing every expression whose pixels differ by more
/// than 2/255 (the red channel only where neither is NaN).
fn differential(test: &str, seed: u64, shaders: usize, all: bool) {
    let Some(mut renderer) = common::renderer(test) else { return };
    let mut rng = Rng(seed);
    let options = RenderOptions { size: Some(UVec2::splat(8)), samples: 1 };
    let mut differ = Vec::new();
    for _ in 0..shaders {
        let cases: Vec<String> = (0..PER_SHADER).map(|_| expression(&mut rng, 3, all)).collect();
        let scene = scene(&cases);
        let cpu = shadelab_raster::render(&scene, &options).unwrap_or_else(|e| panic!("CPU: {e}"));
        let gpu = renderer.render(&scene, &options).unwrap_or_else(|e| panic!("GPU: {e}"));
        for (i, e) in cases.iter().enumerate() {
            // Pixel i is at x = i % 8 from the left, row i / 8 from the
            // bottom (gl_FragCoord's y is up).
            let (x, y) = ((i % 8) as u32, 7 - (i / 8) as u32);
            let (c, g) = (cpu.pixel(x, y), gpu.pixel(x, y));
            let nan = c[1] > 127 || g[1] > 127;
            let value = |p: [u8; 4]| if nan { [0, p[1], p[2]] } else { [p[0], p[1], p[2]] };
            if value(c).iter().zip(value(g)).any(|(a, b)| a.abs_diff(b) > 2) {
                differ.push(format!("{e}: CPU {:?}, GPU {:?}", &c[..3], &g[..3]));
            }
        }
    }
    assert!(
        differ.is_empty(),
        "{} of {} expressions differ:\n{}",
        differ.len(),
        shaders * PER_SHADER,
        differ.join("\n")
    );
}

#[test]
fn random_expressions_agree_with_the_gpu() {
    differential("random_expressions_agree_with_the_gpu", 1, 6, false);
}

#[test]
#[ignore = "the long run, every function: lists llvmpipe's answers to undefined cases too"]
fn many_random_expressions_agree_with_the_gpu() {
    differential("many_random_expressions_agree_with_the_gpu", 2, 60, true);
}
