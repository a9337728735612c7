//! glman's textures and built-ins on the GPU: a `Texture2D` image (PNG and
//! BMP) sampled by the user's GLSL through the unit its `Program` line
//! gives, repeat wrap and mipmaps, a raw `Texture3D`, a `CubeMap`'s faces,
//! glman's `Timer` fed from `--set Timer=…` and [`Renderer::set_timer`], the
//! `Noise2`/`Noise3` textures texel for texel, and clear errors for a
//! sampler with no texture. (The course-style scenes are in `course.rs`.)

mod common;

use std::path::PathBuf;

use glam::UVec2;
use shadelab_gpu::Renderer;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Overrides, Scene, Source, noise};

fn data() -> PathBuf {
    shadelab_testkit::workspace().join("crates/agreement/tests/data/textures")
}

fn load(name: &str, set: &[&str]) -> Scene {
    Scene::load(data().join(name), &Overrides::parse(set).unwrap()).unwrap_or_else(|e| panic!("{}", e.render()))
}

/// `textured.glib` with its last lines replaced by `tail`.
fn textured_with(tail: &str) -> Scene {
    let path = data().join("textured.glib");
    let text = std::fs::read_to_string(&path).unwrap();
    let head = &text[..text.find("Program").unwrap()];
    Scene::from_source(&Source::new(path, format!("{head}{tail}")), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()))
}

fn options(size: u32) -> RenderOptions {
    RenderOptions { size: Some(UVec2::splat(size)), samples: 1 }
}

/// The four quadrants' centres of a `size`² image: top-left, top-right,
/// bottom-left, bottom-right. (With `size` = 4k + 2 each is a pixel centre,
/// and on the full-view quad the centre of one of a 2×2 texture's texels.)
fn quadrants(renderer: &mut Renderer, scene: &Scene, size: u32) -> [[u8; 4]; 4] {
    let image = renderer.render(scene, &options(size)).unwrap_or_else(|e| panic!("{e}"));
    let (a, b) = (size / 4, 3 * size / 4);
    [image.pixel(a, a), image.pixel(b, a), image.pixel(a, b), image.pixel(b, b)]
}

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];
const BLUE: [u8; 4] = [0, 0, 255, 255];
const WHITE: [u8; 4] = [255, 255, 255, 255];

#[test]
fn a_png_and_a_bmp_texture_show_their_texels_the_right_way_up() {
    let Some(mut renderer) = common::renderer("a_png_and_a_bmp_texture_show_their_texels_the_right_way_up") else {
        return;
    };
    // The quad's (s, t) run with x and y, so each quadrant's centre is a
    // texel's centre: linear filtering gives the texel exactly, and the
    // image's top row (red, green) is at the top (t = 1), as in glman.
    let png = load("textured.glib", &[]);
    assert_eq!(quadrants(&mut renderer, &png, 66), [RED, GREEN, BLUE, WHITE]);
    // The same texels from the 24-bit BMP on unit 7, chosen by `--set`.
    let bmp = load("textured.glib", &["uTexUnit=7"]);
    assert_eq!(quadrants(&mut renderer, &bmp, 66), [RED, GREEN, BLUE, WHITE]);
    // On glman's Noise2 unit, the user's 2D texture takes the noise's place.
    let on_noise = textured_with("Texture2D 2 checker.png\nProgram Textured uTexUnit 2\nQuadXY 0 1 1 1\n");
    assert_eq!(quadrants(&mut renderer, &on_noise, 66), [RED, GREEN, BLUE, WHITE]);
    // Between two texel centres linear filtering blends them: the middle of
    // the top edge's row is half red, half green.
    let image = renderer.render(&png, &options(66)).unwrap();
    let middle = image.pixel(32, 16);
    assert!((120..=136).contains(&middle[0]) && (120..=136).contains(&middle[1]) && middle[2] == 0, "{middle:?}");
    // Preparing again uploads nothing new: the textures are cached.
    let uploads = renderer.textures_uploaded();
    renderer.render(&png, &options(64)).unwrap();
    assert_eq!(renderer.textures_uploaded(), uploads);
}

#[test]
fn texture_coordinates_repeat_and_minified_textures_use_mipmaps() {
    let Some(mut renderer) = common::renderer("texture_coordinates_repeat_and_minified_textures_use_mipmaps") else {
        return;
    };
    // Two tiles across: GL_REPEAT shows the checker twice, the top-left
    // quadrant's centre is the red texel's centre of the second copy,
    let twice = textured_with("Vertex textured\nFragment tiled\nProgram Tiled uTexUnit 6 uTiles 2.\nQuadXY 0 1 1 1\n");
    // At 68 pixels, pixels 8, 25, 42 and 59 are texel centres.
    let image = renderer.render(&twice, &options(68)).unwrap();
    assert_eq!(image.pixel(8, 8), RED);
    assert_eq!(image.pixel(25, 8), GREEN);
    assert_eq!(image.pixel(42, 8), RED, "the texture does not repeat");
    assert_eq!(image.pixel(59, 59), WHITE);
    // and 64 tiles across 64 pixels minify the 2×2 texture by two: its
    // 1×1 mipmap, the average of the four texels, fills the image.
    let minified =
        textured_with("Vertex textured\nFragment tiled\nProgram Tiled uTexUnit 6 uTiles 64.\nQuadXY 0 1 1 1\n");
    let image = renderer.render(&minified, &options(64)).unwrap();
    let p = image.pixel(20, 30);
    // (255 + 0 + 0 + 255) / 2 / 2 ≈ 128 red, 128 green, 128 blue.
    for c in &p[..3] {
        assert!((118..=138).contains(c), "minified texel {p:?} is not the mipmap average");
    }
}

#[test]
fn the_timer_comes_from_set_and_from_set_timer() {
    let Some(mut renderer) = common::renderer("the_timer_comes_from_set_and_from_set_timer") else { return };
    let still = load("timer.glib", &[]);
    assert_eq!(still.timer.period, 4.0);
    let image = renderer.render(&still, &options(16)).unwrap();
    assert_eq!(image.pixel(8, 8), [0, 0, 255, 255], "Timer defaults to 0");
    let half = load("timer.glib", &["Timer=0.5"]);
    let image = renderer.render(&half, &options(16)).unwrap();
    assert_eq!(image.pixel(8, 8), [128, 0, 128, 255], "--set Timer=0.5");
    // A viewer animates it: one write per program, no new pipeline.
    let prepared = renderer.prepare(&still, &options(16)).unwrap();
    let pipelines = renderer.pipelines_built();
    renderer.set_timer(&prepared, &still, still.timer.at(1.0)).unwrap();
    renderer.frame(&prepared, false).unwrap();
    assert_eq!(renderer.read(&prepared).unwrap().pixel(8, 8), [64, 0, 191, 255], "1 s of a 4 s Timer");
    assert_eq!(renderer.pipelines_built(), pipelines);
}

#[test]
fn noise3_and_noise2_are_glmans_units_3_and_2_texel_for_texel() {
    let Some(mut renderer) = common::renderer("noise3_and_noise2_are_glmans_units_3_and_2_texel_for_texel") else {
        return;
    };
    for two in [false, true] {
        let set = |alpha: bool| [format!("uTwo={two}"), format!("uAlpha={alpha}")];
        let scene = load("noise.glib", &set(false).each_ref().map(String::as_str));
        assert_eq!((scene.noise.noise3, scene.noise.noise2), (32, 32));
        let rgb = renderer.render(&scene, &options(32)).unwrap();
        let alpha =
            renderer.render(&load("noise.glib", &set(true).each_ref().map(String::as_str)), &options(32)).unwrap();
        let texture = if two { noise::noise2(32) } else { noise::noise3(32) };
        let mut sums = [0.0f64; 4];
        for y in 0..32 {
            for x in 0..32 {
                // Pixel row y is t = 1 − (y + ½)/32: texel row 31 − y; slice 5.
                let want: Vec<u8> = (0..4).map(|c| (texture.get(x, 31 - y, 5, c) * 255.0).round() as u8).collect();
                let [r, g, b, _] = rgb.pixel(x, y);
                let got = [r, g, b, alpha.pixel(x, y)[0]];
                for c in 0..4 {
                    assert!(
                        got[c].abs_diff(want[c]) <= 1,
                        "Noise{} at ({x}, {y}) channel {c}: GPU {got:?}, texture {want:?}",
                        if two { 2 } else { 3 }
                    );
                    sums[c] += f64::from(got[c]) / 255.0;
                }
            }
        }
        for (c, sum) in sums.iter().enumerate() {
            let mean = sum / 1024.0;
            assert!((mean - 127.0 / 255.0).abs() < 0.06, "channel {c}: mean {mean}");
        }
    }
}

#[test]
fn a_sampler_without_a_texture_samples_black_with_a_note_at_the_program_line() {
    let Some(mut renderer) =
        common::renderer("a_sampler_without_a_texture_samples_black_with_a_note_at_the_program_line")
    else {
        return;
    };
    let line = |scene: &Scene| scene.programs.last().unwrap().line;
    // Not set on the Program line: unit 0, which has no texture; OpenGL's
    // incomplete texture samples (0, 0, 0, 1), so the textured colour is black.
    let scene = textured_with("Vertex textured\nFragment textured\nProgram Textured\nQuadXY 0 1 1 1\n");
    let prepared = renderer.prepare(&scene, &options(16)).unwrap();
    renderer.frame(&prepared, false).unwrap();
    let image = renderer.read(&prepared).unwrap();
    assert_eq!(&image.pixel(8, 8)[..3], &[0, 0, 0]);
    let want = format!(
        "{}:{}: program `Textured`: `sampler2D uTexUnit` reads texture unit 0 (not set on the Program line), \
         which has no texture: it samples black",
        scene.path.display(),
        line(&scene)
    );
    assert!(prepared.notes().iter().any(|n| n.starts_with(&want)), "{:?}\nwanted: {want}", prepared.notes());
    // Set there: the note is at the value, line and column.
    let scene = textured_with("Vertex textured\nFragment textured\nProgram Textured uTexUnit 9\nQuadXY 0 1 1 1\n");
    let prepared = renderer.prepare(&scene, &options(16)).unwrap();
    let place = format!("{}:{}:27: ", scene.path.display(), line(&scene));
    let note =
        prepared.notes().iter().find(|n| n.starts_with(&place)).unwrap_or_else(|| panic!("{:?}", prepared.notes()));
    assert!(note.contains("add a `Texture2D 9"), "{note}");
    // A 2D sampler on glman's 3D noise unit finds no 2D texture there.
    let scene = textured_with("Vertex textured\nFragment textured\nProgram Textured uTexUnit 3\nQuadXY 0 1 1 1\n");
    assert_black_with_note(
        &mut renderer,
        &scene,
        "reads texture unit 3, which holds a 3D texture but not a 2D texture",
    );
    let scene = textured_with("Vertex textured\nFragment textured\nProgram Textured uTexUnit <true>\nQuadXY 0 1 1 1\n");
    let text = renderer.render(&scene, &options(16)).unwrap_err().to_string();
    assert!(text.contains("sampler uniform `uTexUnit` takes a texture unit"), "{text}");
}

#[test]
fn a_raw_3d_texture_samples_to_its_texels() {
    let Some(mut renderer) = common::renderer("a_raw_3d_texture_samples_to_its_texels") else { return };
    // Row 0 of the file is t = 0, the bottom of the quad.
    let slice0 = load("volume.glib", &[]);
    assert_eq!(quadrants(&mut renderer, &slice0, 66), [BLUE, WHITE, RED, GREEN]);
    let slice1 = load("volume.glib", &["uSlice=0.75"]);
    assert_eq!(
        quadrants(&mut renderer, &slice1, 66),
        [[255, 255, 0, 255], [0, 0, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255]]
    );
    // Halfway between the slices, linear filtering blends them.
    let between = load("volume.glib", &["uSlice=0.5"]);
    let [top_left, ..] = quadrants(&mut renderer, &between, 66);
    assert!(top_left[0].abs_diff(128) <= 2 && top_left[1].abs_diff(128) <= 2 && top_left[2].abs_diff(128) <= 2);
    // A 2D sampler on it finds the unit's 2D target empty.
    let scene =
        textured_with("Texture3D 5 volume.tex\nVertex textured\nFragment textured\nProgram T uTexUnit 5\nQuadXY 0 1\n");
    assert_black_with_note(
        &mut renderer,
        &scene,
        "reads texture unit 5, which holds a 3D texture but not a 2D texture",
    );
}

/// Asserts `scene` draws its quad black, with a note that has `words`.
fn assert_black_with_note(renderer: &mut Renderer, scene: &Scene, words: &str) {
    let prepared = renderer.prepare(scene, &options(16)).unwrap();
    renderer.frame(&prepared, false).unwrap();
    let image = renderer.read(&prepared).unwrap();
    assert_eq!(&image.pixel(8, 8)[..3], &[0, 0, 0]);
    assert!(prepared.notes().iter().any(|n| n.contains(words)), "{:?}\nwanted: {words}", prepared.notes());
}

#[test]
fn a_raw_1d_texture_samples_to_its_texels() {
    let Some(mut renderer) = common::renderer("a_raw_1d_texture_samples_to_its_texels") else { return };
    let scene = load("ramp.glib", &[]);
    assert_eq!(quadrants(&mut renderer, &scene, 66), [RED, BLUE, RED, BLUE]);
    // Linear filtering between the two texels in the middle.
    let image = renderer.render(&scene, &options(66)).unwrap();
    let middle = image.pixel(33, 16);
    assert!(middle[0].abs_diff(middle[2]) <= 12 && middle[0] > 100, "{middle:?}");
}

#[test]
fn a_cube_map_gives_each_face_in_opengl_order() {
    let Some(mut renderer) = common::renderer("a_cube_map_gives_each_face_in_opengl_order") else { return };
    for (dir, want) in [
        ("1,0,0", [255, 0, 0, 255]),
        ("-1,0,0", [0, 255, 255, 255]),
        ("0,1,0", [0, 255, 0, 255]),
        ("0,-1,0", [255, 0, 255, 255]),
        ("0,0,1", [0, 0, 255, 255]),
        ("0,0,-1", [255, 255, 0, 255]),
        ("0.2,-0.9,0.3", [255, 0, 255, 255]),
    ] {
        let scene = load("cube.glib", &[&format!("uDir={dir}")]);
        let image = renderer.render(&scene, &options(8)).unwrap();
        assert_eq!(image.pixel(4, 4), want, "direction {dir}");
    }
    // A cube sampler on an empty unit samples black and is told the command
    // that fills it, and that --set gave the unit.
    let scene = load("cube.glib", &["uCube=5"]);
    let prepared = renderer.prepare(&scene, &options(8)).unwrap();
    renderer.frame(&prepared, false).unwrap();
    assert_eq!(renderer.read(&prepared).unwrap().pixel(4, 4), [0, 0, 0, 255]);
    let text = prepared.notes().join("\n");
    assert!(text.contains("add a `CubeMap 5 +x -x +y -y +z -z` line"), "{text}");
    assert!(text.contains("(`uCube=5` was set in place of the file's value)"), "{text}");
}

/// A render target read before its pass is empty in every frame, on the
/// GPU as on the CPU (not the last frame's image).
#[test]
fn a_render_target_read_before_its_pass_is_empty_every_frame() {
    let Some(mut renderer) = common::renderer("a_render_target_read_before_its_pass_is_empty_every_frame") else {
        return;
    };
    let text = "##OpenGL GLIB\nBackground 1 1 1\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n\
                LightModel  ambient {1 1 1}\nLight 0  ambient {0 0 0}  diffuse {0 0 0}  specular {0 0 0}\n\
                Material  ambient {1 1 1}  diffuse {0 0 0}  specular {0 0 0}\nTexture2D 5 8 8\n\
                Builtin phong\nProgram Early  uTexUnit 5\nQuadXY 0 1\nRenderToTexture 5\nClear\nRenderToTexture\n";
    let scene = Scene::from_source(&Source::new(data().join("early.glib"), text), &Overrides::new())
        .unwrap_or_else(|e| panic!("{}", e.render()));
    // Transparent black, which blends to nothing over the white background.
    let cpu = shadelab_raster::render(&scene, &options(8)).unwrap();
    assert_eq!(cpu.pixel(4, 4), [255; 4], "the CPU reads the target empty");
    let prepared = renderer.prepare(&scene, &options(8)).unwrap();
    for frame in 0..3 {
        renderer.frame(&prepared, false).unwrap();
        let image = renderer.read(&prepared).unwrap();
        assert_eq!(image.pixel(4, 4), [255; 4], "frame {frame}");
    }
}
