//! The CPU renderer's textures: a PNG, a BMP and a raw 3D texture made in memory
//! load through a GLIB file and sample to their texels (t = 0 the image's
//! bottom), a built-in program textured with them shows each texel the
//! right way up, and a two-pass scene's first pass textures its second.

use std::sync::Arc;

use glam::{Vec3, Vec4};
use shadelab_files::MemoryFiles;
use shadelab_raster::texture::{Sample as _, Sampled, SamplerState};
use shadelab_raster::{RenderOptions, render};
use shadelab_scene::{Overrides, Scene, Source};

/// Image quadrants, top row first: red, green / blue, grey.
const QUADRANTS: [[u8; 3]; 4] = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [128, 128, 128]];

/// The 4×4 RGB image of [`QUADRANTS`], 2×2 texels each, top row first.
fn quadrant_texels() -> Vec<u8> {
    (0..16).flat_map(|i| QUADRANTS[(i / 8) * 2 + (i % 4) / 2]).collect()
}

/// An image file's bytes, encoded in memory.
fn encoded(rgb: &[u8], width: u32, height: u32, format: image::ImageFormat) -> Vec<u8> {
    let mut bytes = Vec::new();
    let mut cursor = std::io::Cursor::new(&mut bytes);
    image::write_buffer_with_format(&mut cursor, rgb, width, height, image::ExtendedColorType::Rgb8, format).unwrap();
    bytes
}

/// The test's files, in memory: `q.png`, `q.bmp` (24-bit) and `v.tex`, a
/// raw 2×2×2 texture whose texel (x, y, z) is `(40x + 1, 40y + 2, 40z + 3, 255)`.
fn data() -> MemoryFiles {
    let mut raw: Vec<u8> = [2i32, 2, 2].iter().flat_map(|n| n.to_le_bytes()).collect();
    for z in 0..2u8 {
        for y in 0..2u8 {
            for x in 0..2u8 {
                raw.extend([40 * x + 1, 40 * y + 2, 40 * z + 3, 255]);
            }
        }
    }
    MemoryFiles::new()
        .with("course/q.png", encoded(&quadrant_texels(), 4, 4, image::ImageFormat::Png))
        .with("course/q.bmp", encoded(&quadrant_texels(), 4, 4, image::ImageFormat::Bmp))
        .with("course/v.tex", raw)
}

fn scene(files: &MemoryFiles, body: &str) -> Scene {
    let text = format!("##OpenGL GLIB\n{body}\n");
    Scene::from_source_in(Arc::new(files.clone()), &Source::new("course/t.glib", text), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()))
}

fn rgba(c: [u8; 3]) -> Vec4 {
    Vec4::new(f32::from(c[0]), f32::from(c[1]), f32::from(c[2]), 255.0) / 255.0
}

#[test]
fn a_png_a_bmp_and_a_raw_3d_texture_sample_to_their_texels() {
    let files = data();
    let scene = scene(&files, "Texture2D 6 q.png\nTexture2D 7 q.bmp\nTexture3D 8 v.tex");
    let glman = SamplerState::GLMAN;
    for unit in [6, 7] {
        let t = Sampled::from_scene(scene.texture(unit).unwrap());
        assert_eq!(t.layers[0].len(), 3, "4×4, 2×2 and 1×1 mipmaps");
        // Inside a quadrant every linear neighbour is the same colour; the
        // image's top-left quadrant is at t near 1.
        let at = |s: f32, t_: f32| t.sample(&glman, Vec3::new(s, t_, 0.0), -1.0);
        assert_eq!(at(0.25, 0.75), rgba(QUADRANTS[0]), "unit {unit}: top-left");
        assert_eq!(at(0.75, 0.75), rgba(QUADRANTS[1]), "unit {unit}: top-right");
        assert_eq!(at(0.25, 0.25), rgba(QUADRANTS[2]), "unit {unit}: bottom-left");
        assert_eq!(at(0.75, 0.25), rgba(QUADRANTS[3]), "unit {unit}: bottom-right");
        // The last mipmap is the average (rounded), which λ = 2 reads.
        let mean = |c: usize| (QUADRANTS.iter().map(|q| u32::from(q[c])).sum::<u32>() + 2) / 4;
        let want = Vec4::new(mean(0) as f32, mean(1) as f32, mean(2) as f32, 255.0) / 255.0;
        assert_eq!(t.sample(&glman, Vec3::new(0.3, 0.6, 0.0), 2.0), want, "unit {unit}: level 2");
    }
    let volume = Sampled::from_scene(scene.texture(8).unwrap());
    for (x, y, z) in [(0u8, 0u8, 0u8), (1, 0, 0), (0, 1, 1), (1, 1, 1)] {
        let centre = Vec3::new(f32::from(x) + 0.5, f32::from(y) + 0.5, f32::from(z) + 0.5) / 2.0;
        let want = Vec4::new(f32::from(40 * x + 1), f32::from(40 * y + 2), f32::from(40 * z + 3), 255.0) / 255.0;
        assert_eq!(volume.sample(&glman, centre, -1.0), want, "texel {x},{y},{z}");
    }
    // Halfway between slices (p = ½, on texel centres in s and t): their mean.
    let between = volume.sample(&glman, Vec3::new(0.25, 0.25, 0.5), -1.0);
    assert_eq!(between, Vec4::new(1.0, 2.0, 23.0, 255.0) / 255.0);
}

/// A quad filling the view, lit so that its colour is exactly 1 (the
/// global ambient on a white ambient material, no light's terms): textured,
/// each pixel is the texel.
const UNLIT_QUAD: &str = "Ortho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\nLightModel  ambient {1 1 1}\n\
                          Light 0  ambient {0 0 0}  diffuse {0 0 0}  specular {0 0 0}\n\
                          Material  ambient {1 1 1}  diffuse {0 0 0}  specular {0 0 0}\n";

#[test]
fn a_textured_built_in_shows_each_texel_the_right_way_up() {
    let files = data();
    for (builtin, unit) in [("phong", 6), ("smooth", 7), ("flat", 6), ("fixedfunction", 7)] {
        let body = format!(
            "WindowSize 64 64\nTexture2D 6 q.png\nTexture2D 7 q.bmp\n{UNLIT_QUAD}\
             Builtin {builtin}\nProgram Unlit  uTexUnit {unit}\nQuadXY 0 1"
        );
        let image = render(&scene(&files, &body), &RenderOptions::default()).unwrap();
        let quadrant = |i: usize| {
            let c = QUADRANTS[i];
            [c[0], c[1], c[2], 255]
        };
        // Image rows run from the top, as the texture's.
        assert_eq!(image.pixel(16, 16), quadrant(0), "{builtin}: top-left");
        assert_eq!(image.pixel(48, 16), quadrant(1), "{builtin}: top-right");
        assert_eq!(image.pixel(16, 48), quadrant(2), "{builtin}: bottom-left");
        assert_eq!(image.pixel(48, 48), quadrant(3), "{builtin}: bottom-right");
    }
}

#[test]
fn a_first_pass_textures_the_second() {
    let files = data();
    // Pass 1 draws the PNG, textured on the unlit quad, into unit 5; pass 2
    // draws unit 5 on the same quad: the window shows the PNG again.
    let body = format!(
        "WindowSize 64 64\nBackground 0 0 0\nTexture2D 6 q.png\nTexture2D 5 32 32\n{UNLIT_QUAD}\
         RenderToTexture 5\nBuiltin phong\nProgram First  uTexUnit 6\nQuadXY 0 1\n\
         RenderToTexture\nBuiltin phong\nProgram Second  uTexUnit 5\nQuadXY 0 1"
    );
    let image = render(&scene(&files, &body), &RenderOptions::default()).unwrap();
    for (i, (x, y)) in [(16, 16), (48, 16), (16, 48), (48, 48)].into_iter().enumerate() {
        let c = QUADRANTS[i];
        assert_eq!(image.pixel(x, y), [c[0], c[1], c[2], 255], "pixel {x},{y}");
    }
    // Without the first pass, unit 5 is transparent black: its alpha 0
    // blends the quad away, and the background shows.
    let body = format!(
        "WindowSize 64 64\nBackground .5 .5 .5\nTexture2D 5 32 32\n{UNLIT_QUAD}\
         Builtin phong\nProgram Second  uTexUnit 5\nQuadXY 0 1"
    );
    let image = render(&scene(&files, &body), &RenderOptions::default()).unwrap();
    assert_eq!(image.pixel(32, 32), [128, 128, 128, 255]);
}

#[test]
fn each_shape_is_textured_with_what_its_unit_held_when_it_was_drawn() {
    let mut files = data();
    files.insert("course/white.png", encoded(&[255; 3], 1, 1, image::ImageFormat::Png));
    // The skybox idiom: one program on unit 6, a new image before each quad.
    let body = format!(
        "WindowSize 64 64\n{UNLIT_QUAD}Builtin phong\nProgram Unlit  uTexUnit 6\nTexture2D 6 q.png\n\
         Translate -.5 0 0\nQuadXY 0 .5\nTexture2D 6 white.png\nTranslate 1 0 0\nQuadXY 0 .5"
    );
    let image = render(&scene(&files, &body), &RenderOptions::default()).unwrap();
    assert_eq!(image.pixel(8, 24), [255, 0, 0, 255], "the left quad keeps the PNG (its top-left quadrant)");
    assert_eq!(image.pixel(52, 28), [255, 255, 255, 255], "the right quad has the white image");
    // A render target's unit loaded with an image later: the shapes after
    // it read the image, not the target.
    let body = format!(
        "WindowSize 64 64\nBackground 0 0 0\nTexture2D 5 32 32\n{UNLIT_QUAD}RenderToTexture 5\nClear\n\
         RenderToTexture\nTexture2D 5 white.png\nBuiltin phong\nProgram Reads  uTexUnit 5\nQuadXY 0 1"
    );
    let image = render(&scene(&files, &body), &RenderOptions::default()).unwrap();
    assert_eq!(image.pixel(32, 32), [255, 255, 255, 255]);
}

#[test]
fn a_texture_loaded_after_clamp_does_not_wrap_at_its_edges() {
    let mut files = data();
    files.insert("course/rb.png", encoded(&[255, 0, 0, 0, 0, 255], 2, 1, image::ImageFormat::Png));
    // Magnified 32 times: at the left edge, repeat blends in the blue
    // texel from the far side; clamp-to-edge keeps the red one.
    let body = |clamp: &str| {
        format!(
            "WindowSize 64 64\n{clamp}Texture2D 6 rb.png\n{UNLIT_QUAD}Builtin phong\nProgram P  uTexUnit 6\nQuadXY 0 1"
        )
    };
    let repeat = render(&scene(&files, &body("")), &RenderOptions::default()).unwrap().pixel(0, 32);
    let clamped = render(&scene(&files, &body("Clamp\n")), &RenderOptions::default()).unwrap().pixel(0, 32);
    assert!(repeat[2] > 100 && repeat[0] > 100, "repeat blends red and blue: {repeat:?}");
    assert_eq!(clamped, [255, 0, 0, 255]);
}

/// `LightModel separatespecular true` (OpenGL 1.2's
/// `GL_SEPARATE_SPECULAR_COLOR`): under fixed-function lighting the specular
/// sum is added after texturing, so a white highlight stays white on a dark
/// texel, where `GL_SINGLE_COLOR` darkens it with the texel; where there is no
/// specular the two images are the same to the bit.
#[test]
fn separate_specular_adds_the_highlight_after_texturing() {
    let files = data();
    let body = |separate: bool| {
        format!(
            "WindowSize 64 64\nPerspective 40\nLookAt 0 0 4  0 0 0  0 1 0\nLightModel separatespecular {separate}\n\
             Light 0  position [0 0 10 1]  diffuse {{.6 .6 .6}}  specular {{1 1 1}}\n\
             Material  specular {{1 1 1}}  shininess 4\nTexture2D 6 q.png\nBuiltin fixedfunction\n\
             Program P  uTexUnit 6\nQuadXY 0 1.2"
        )
    };
    let options = RenderOptions::default();
    let single = render(&scene(&files, &body(false)), &options).unwrap();
    let separate = render(&scene(&files, &body(true)), &options).unwrap();
    // The quad faces the light: the highlight is at the centre, where the
    // four quadrants meet; the blue quadrant (bottom left) is darkest in red.
    let (mut brighter, mut same) = (0, 0);
    for y in 0..64 {
        for x in 0..64 {
            let (a, b) = (single.pixel(x, y), separate.pixel(x, y));
            if a == b {
                same += 1;
            } else {
                assert!((0..3).all(|c| b[c] >= a[c]), "pixel {x},{y}: {b:?} is not {a:?} plus a highlight");
                brighter += 1;
            }
        }
    }
    assert!(brighter > 100 && same > 100, "{brighter} pixels brighter, {same} the same");
    // Near the centre of the blue quadrant the single-colour highlight is
    // tinted blue; the separate one is nearly white.
    let (a, b) = (single.pixel(18, 46), separate.pixel(18, 46));
    assert!(a[0] < 40 && b[0] > a[0] + 100, "single {a:?}, separate {b:?}");
    // `explain` shows the sum: primary × texel + secondary is the fragment's colour.
    let scene = scene(&files, &body(true));
    let e = shadelab_raster::explain(&scene, None, glam::UVec2::new(18, 46)).unwrap().expect("the quad is there");
    let t = e.detail.texture.expect("textured");
    let (primary, secondary) = t.parts;
    assert!(secondary.max_element() > 0.1, "{secondary}");
    assert_eq!(shadelab_raster::programs::colour_sum(primary * t.texel, secondary), e.color);
}
