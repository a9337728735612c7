//! glman's textures and built-ins in the scene: `Texture2D` (BMP, PNG, JPEG
//! files and empty textures), `Timer` with `--set Timer=…`, `Noise2D` /
//! `Noise3D` sizes, and the noise textures' octave structure.

mod common;

use std::fs;
use std::path::Path;

use common::{glib, messages, project};
use shadelab_scene::noise::{self, NoiseTexture};
use shadelab_scene::{DEFAULT_TIMER_PERIOD, Error, Overrides, Scene, Source, TextureKind, Timer};

/// Lowers `body` (after the header) as `t.glib` in `dir`, with `--set` items.
fn lower_in(dir: &Path, body: &str, set: &[&str]) -> Result<Scene, Error> {
    let overrides = Overrides::parse(set).expect("overrides parse");
    Scene::from_source(&Source::new(dir.join("t.glib"), glib(body)), &overrides)
}

fn ok(dir: &Path, body: &str) -> Scene {
    lower_in(dir, body, &[]).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn fail(dir: &Path, body: &str) -> Vec<String> {
    match lower_in(dir, body, &[]) {
        Ok(_) => panic!("expected errors from:\n{body}"),
        Err(e) => messages(&e),
    }
}

/// A 24-bit uncompressed BMP (rows stored bottom-up, each padded to 4
/// bytes), written byte by byte as glman's reader expects them; `rows` are
/// top row first, RGB.
fn bmp24(rows: &[Vec<[u8; 3]>]) -> Vec<u8> {
    bmp(rows, 24)
}

/// An uncompressed (`BI_RGB`) BMP of 24 or 32 bits per texel (B, G, R and,
/// for 32, an unused byte).
fn bmp(rows: &[Vec<[u8; 3]>], bits: u16) -> Vec<u8> {
    let bytes = u32::from(bits / 8);
    let (h, w) = (rows.len() as u32, rows[0].len() as u32);
    let stride = (w * bytes).div_ceil(4) * 4;
    let size = 54 + stride * h;
    let mut b = Vec::new();
    b.extend(b"BM");
    b.extend(size.to_le_bytes());
    b.extend([0u8; 4]);
    b.extend(54u32.to_le_bytes());
    b.extend(40u32.to_le_bytes());
    b.extend(w.to_le_bytes());
    b.extend(h.to_le_bytes());
    b.extend(1u16.to_le_bytes());
    b.extend(bits.to_le_bytes());
    b.extend([0u8; 4]); // BI_RGB
    b.extend((stride * h).to_le_bytes());
    b.extend([0u8; 16]);
    for row in rows.iter().rev() {
        let start = b.len();
        for [r, g, bl] in row {
            b.extend([*bl, *g, *r]);
            if bits == 32 {
                b.push(0);
            }
        }
        b.resize(start + stride as usize, 0);
    }
    b
}

fn png(path: &Path, w: u32, h: u32, texel: impl Fn(u32, u32) -> [u8; 4]) {
    image::RgbaImage::from_fn(w, h, |x, y| image::Rgba(texel(x, y))).save(path).unwrap();
}

#[test]
fn a_png_loads_with_its_texels_top_row_first() {
    let dir = project("tex-png");
    png(&dir.join("checker.png"), 2, 2, |x, y| if (x + y) % 2 == 0 { [255, 0, 0, 255] } else { [0, 0, 255, 128] });
    let scene = ok(&dir, "Texture2D 5 checker.png\nSphere");
    let t = scene.texture(5).expect("unit 5");
    assert_eq!((t.unit, t.width, t.height, t.line), (5, 2, 2, 2));
    assert_eq!(t.path.as_deref(), Some(dir.join("checker.png").as_path()));
    assert_eq!(t.texel(0, 0).unwrap().to_array(), [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(t.texel(1, 0).unwrap().to_array(), [0.0, 0.0, 1.0, 128.0 / 255.0]);
    assert!(t.texel(2, 0).is_none());
    assert!(scene.texture(6).is_none());
}

#[test]
fn a_24_bit_bmp_reads_bottom_up_rows_and_padding() {
    let dir = project("tex-bmp");
    // 3 wide: rows of 9 bytes padded to 12, so padding is exercised.
    let rows = vec![vec![[255, 0, 0], [0, 255, 0], [0, 0, 255]], vec![[10, 20, 30], [40, 50, 60], [70, 80, 90]]];
    fs::write(dir.join("wood.bmp"), bmp24(&rows)).unwrap();
    // Quoted, with a relative folder: resolved against the GLIB file's folder.
    fs::create_dir_all(dir.join("img")).unwrap();
    fs::copy(dir.join("wood.bmp"), dir.join("img/my wood.bmp")).unwrap();
    let scene = ok(&dir, "Texture2D 6 wood.bmp\nTexture2D 7 \"img/my wood.bmp\"\n");
    for unit in [6, 7] {
        let t = scene.texture(unit).unwrap();
        assert_eq!((t.width, t.height), (3, 2));
        assert_eq!(t.texel(0, 0).unwrap().to_array(), [1.0, 0.0, 0.0, 1.0], "top-left");
        assert_eq!(t.texel(2, 0).unwrap().to_array(), [0.0, 0.0, 1.0, 1.0], "top-right");
        let bottom = t.texel(1, 1).unwrap() * 255.0;
        assert_eq!(bottom.to_array().map(f32::round), [40.0, 50.0, 60.0, 255.0], "bottom row");
    }
}

#[test]
fn a_32_bit_bmp_loads() {
    let dir = project("tex-bmp32");
    let rows = vec![vec![[255, 0, 0], [0, 255, 0]], vec![[0, 0, 255], [10, 20, 30]]];
    fs::write(dir.join("w32.bmp"), bmp(&rows, 32)).unwrap();
    let t = ok(&dir, "Texture2D 1 w32.bmp").texture(1).cloned().unwrap();
    assert_eq!((t.width, t.height), (2, 2));
    assert_eq!(t.texel(0, 0).unwrap().truncate().to_array(), [1.0, 0.0, 0.0]);
    assert_eq!(t.texel(1, 0).unwrap().truncate().to_array(), [0.0, 1.0, 0.0]);
    assert_eq!((t.texel(1, 1).unwrap() * 255.0).truncate().to_array().map(f32::round), [10.0, 20.0, 30.0]);
}

#[test]
fn a_jpeg_loads() {
    let dir = project("tex-jpeg");
    let image = image::RgbImage::from_pixel(8, 8, image::Rgb([200, 100, 50]));
    image.save(dir.join("flat.jpg")).unwrap_or_else(|e| panic!("the image crate cannot write JPEG: {e}"));
    let t = ok(&dir, "Texture2D 4 flat.jpg").texture(4).cloned().unwrap();
    assert_eq!((t.width, t.height), (8, 8));
    let c = t.texel(3, 3).unwrap() * 255.0;
    for (got, want) in c.to_array().iter().zip([200.0, 100.0, 50.0, 255.0]) {
        assert!((got - want).abs() <= 3.0, "{c:?}");
    }
}

#[test]
fn an_empty_texture_has_its_size_and_no_file() {
    let dir = project("tex-empty");
    let scene = ok(&dir, "Texture2D 6 512 256");
    let t = scene.texture(6).unwrap();
    assert_eq!((t.width, t.height, t.rgba.is_none(), t.path.is_none()), (512, 256, true, true));
    assert_eq!(t.texel(511, 255).unwrap().to_array(), [0.0; 4]);
}

#[test]
fn loading_a_unit_twice_replaces_the_first_for_the_shapes_after_it() {
    let dir = project("tex-twice");
    let scene = ok(&dir, "Texture2D 6 4 4\nQuadXY\nTexture2D 6 8 8\nQuadXY\n");
    assert_eq!(scene.textures.len(), 2);
    assert_eq!(scene.texture(6).unwrap().width, 8);
    let widths: Vec<u32> =
        scene.objects.iter().map(|o| scene.bound(o, 6, TextureKind::D2).map(|(_, t)| t.width).unwrap()).collect();
    assert_eq!(widths, [4, 8]);
    // The skybox idiom is no mistake; a texture no shape used is told.
    assert!(!scene.messages.iter().any(|m| m.contains("loaded again")), "{:?}", scene.messages);
    let unused = ok(&dir, "Texture2D 6 4 4\nTexture2D 6 8 8\nQuadXY\n");
    let want = "line 3: texture unit 6 is loaded again before any shape was drawn with line 2's 2D texture";
    assert!(unused.messages.iter().any(|m| m.starts_with(want)), "{:?}", unused.messages);
}

#[test]
fn a_unit_holds_a_texture_of_each_kind_at_once() {
    let dir = project("tex-kinds");
    fs::write(dir.join("a.bmp"), bmp24(&[vec![[255, 0, 0]; 2], vec![[255, 0, 0]; 2]])).unwrap();
    let faces = "a.bmp a.bmp a.bmp a.bmp a.bmp a.bmp";
    let scene = ok(&dir, &format!("Texture2D 6 4 4\nCubeMap 6 {faces}\nQuadXY\n"));
    let quad = &scene.objects[0];
    let kinds: Vec<_> = scene.bound_on_unit(quad, 6).map(|t| t.kind).collect();
    assert_eq!(kinds, [TextureKind::D2, TextureKind::Cube]);
    assert!(!scene.messages.iter().any(|m| m.contains("loaded again")), "{:?}", scene.messages);
}

#[test]
fn bad_texture_lines_say_what_and_where() {
    let dir = project("tex-errors");
    let d = dir.display();
    png(&dir.join("ok.png"), 2, 2, |_, _| [0, 0, 0, 255]);
    fs::write(dir.join("notes.bmp"), "this is not an image").unwrap();
    let whole = fs::read(dir.join("ok.png")).unwrap();
    fs::write(dir.join("cut.png"), &whole[..whole.len() / 2]).unwrap();
    png(&dir.join("wide.png"), 8193, 1, |_, _| [0, 0, 0, 255]);

    assert_eq!(
        fail(&dir, "Texture2D 5 wood.bmp"),
        [format!("2:13: cannot load texture image {d}/wood.bmp: No such file or directory (os error 2)")]
    );
    fs::write(dir.join("notes.txt"), "this is not an image").unwrap();
    assert_eq!(
        fail(&dir, "Texture2D 5 notes.txt"),
        [format!("2:13: cannot load texture image {d}/notes.txt: not a BMP, PNG or JPEG image")]
    );
    // Named .bmp, the decoder says what is wrong with it.
    assert_eq!(
        fail(&dir, "Texture2D 5 notes.bmp"),
        [format!("2:13: cannot load texture image {d}/notes.bmp: Format error decoding Bmp: BMP signature not found")]
    );
    let cut = fail(&dir, "Texture2D 5 cut.png");
    assert_eq!(cut.len(), 1);
    assert!(cut[0].starts_with(&format!("2:13: cannot load texture image {d}/cut.png: ")), "{cut:?}");
    // A BMP cut short says so; a program texturing with its unit adds no
    // second error that the unit is empty.
    let bmp = dir.join("whole.bmp");
    image::save_buffer(&bmp, &[9u8; 4 * 4 * 3], 4, 4, image::ColorType::Rgb8).unwrap();
    let whole = fs::read(&bmp).unwrap();
    fs::write(dir.join("cut.bmp"), &whole[..whole.len() - 20]).unwrap();
    assert_eq!(
        fail(&dir, "Texture2D 5 cut.bmp\nBuiltin phong\nProgram P uTexUnit 5\nTeapot"),
        [format!(
            "2:13: cannot load texture image {d}/cut.bmp: the 4×4 image's texels end early: the file is cut short (truncated?)"
        )]
    );
    assert_eq!(
        fail(&dir, "Texture2D 5 wide.png"),
        [format!(
            "2:13: cannot load texture image {d}/wide.png: the image is 8193×1 texels; textures are at most 8192 on a side"
        )]
    );
    assert_eq!(fail(&dir, "Texture2D 16 ok.png"), ["2:11: texture unit 16 is over the limit of 15"]);
    assert_eq!(fail(&dir, "Texture2D 1.5 ok.png"), ["2:11: texture unit must be a whole number, found 1.5"]);
    // glman's noise units take a user's texture, which replaces the noise
    // for samplers of its kind (a note says so).
    let on_noise = ok(&dir, "Texture2D 2 ok.png");
    assert!(on_noise.texture(2).is_some());
    assert!(
        on_noise.messages.iter().any(|m| m.contains("texture unit 2 holds glman's Noise2")),
        "{:?}",
        on_noise.messages
    );
    assert_eq!(fail(&dir, "Texture2D x ok.png"), ["2:11: expected a number (texture unit), found `x`"]);
    assert_eq!(
        fail(&dir, "Texture2D 5"),
        ["2:1: Texture2D: missing `file` (or `w h`) (usage: `Texture2D unit file  or  Texture2D unit w h`)"]
    );
    assert_eq!(
        fail(&dir, "Texture2D 5 4 4 4"),
        ["2:17: Texture2D: unexpected argument `4` (usage: `Texture2D unit file  or  Texture2D unit w h`)"]
    );
    assert_eq!(fail(&dir, "Texture2D 5 0 4"), ["2:13: texture width must be at least 1, found 0"]);
    assert_eq!(fail(&dir, "Texture2D 5 4 9000"), ["2:15: texture height 9000 is over the limit of 8192"]);
}

#[test]
fn timer_period_and_value() {
    let dir = project("timer");
    let scene = ok(&dir, "Sphere");
    assert_eq!(scene.timer, Timer { period: DEFAULT_TIMER_PERIOD, value: 0.0 });
    assert_eq!(DEFAULT_TIMER_PERIOD, 10.0);
    let scene = ok(&dir, "Timer 60.\nSphere");
    assert_eq!(scene.timer.period, 60.0);
    // A slider period is a parameter like any other.
    let scene = lower_in(&dir, "Timer <1. 3. 10.>", &["timer1.seconds=5"]).unwrap();
    assert_eq!(scene.timer.period, 5.0);
    // `--set Timer=…` is the still image's value, with or without a Timer line.
    assert_eq!(lower_in(&dir, "Sphere", &["Timer=0.5"]).unwrap().timer.value, 0.5);
    assert_eq!(lower_in(&dir, "Timer 3\nSphere", &["Timer=.25"]).unwrap().timer, Timer { period: 3.0, value: 0.25 });

    assert_eq!(fail(&dir, "Timer 0"), ["2:7: the Timer period must be a positive number of seconds, found 0"]);
    assert_eq!(fail(&dir, "Timer -2."), ["2:7: the Timer period must be a positive number of seconds, found -2"]);
    assert_eq!(fail(&dir, "Timer"), ["2:1: Timer: missing `seconds` (usage: `Timer seconds`)"]);
    let e = lower_in(&dir, "Sphere", &["Timer=1,2"]).unwrap_err();
    assert_eq!(messages(&e), ["0:0: --set Timer=1,2: `Timer` takes a number (glman's Timer runs from 0 to 1)"]);
}

#[test]
fn the_timer_ramps_from_0_to_1_each_period() {
    let timer = Timer { period: 10.0, value: 0.0 };
    assert_eq!(timer.at(0.0), 0.0);
    assert!((timer.at(2.5) - 0.25).abs() < 1e-6);
    assert!((timer.at(12.5) - 0.25).abs() < 1e-6);
    assert!((timer.at(9.999) - 0.9999).abs() < 1e-4);
    assert_eq!(timer.at(f64::NAN), 0.0);
    assert!((Timer { period: 2.0, value: 0.0 }.at(3.0) - 0.5).abs() < 1e-6);
}

#[test]
fn noise_sizes() {
    let dir = project("noise-size");
    let scene = ok(&dir, "Sphere");
    assert_eq!((scene.noise.noise2, scene.noise.noise3), (noise::DEFAULT_NOISE2_SIZE, noise::DEFAULT_NOISE3_SIZE));
    let scene = ok(&dir, "Noise3D 32\nNoise2D 128\nSphere");
    assert_eq!((scene.noise.noise2, scene.noise.noise3), (128, 32));
    assert_eq!(fail(&dir, "Noise3D 0"), ["2:9: Noise3D size must be at least 1, found 0"]);
    assert_eq!(fail(&dir, "Noise3D 1000"), ["2:9: Noise3D size 1000 is over the limit of 256"]);
    assert_eq!(fail(&dir, "Noise2D 12.5"), ["2:9: Noise2D size must be a whole number, found 12.5"]);
}

/// Per channel: mean, standard deviation, mean |difference| between x
/// neighbours inside the texture, and the same across the wrap (x = n−1 to 0).
fn stats(t: &NoiseTexture) -> [(f64, f64, f64, f64); 4] {
    let n = t.size;
    let depth = if t.dimensions == 2 { 1 } else { n };
    let mut out = [(0.0, 0.0, 0.0, 0.0); 4];
    for (c, slot) in out.iter_mut().enumerate() {
        let (mut sum, mut sq, mut wrap, mut count) = (0.0, 0.0, 0.0, 0.0);
        for z in 0..depth {
            for y in 0..n {
                for x in 0..n {
                    let v = f64::from(t.get(x, y, z, c));
                    sum += v;
                    sq += v * v;
                    count += 1.0;
                }
                wrap += f64::from((t.get(0, y, z, c) - t.get(n - 1, y, z, c)).abs());
            }
        }
        let mean = sum / count;
        let rows = f64::from(n * depth);
        let mut all_inner = 0.0;
        for z in 0..depth {
            for y in 0..n {
                for x in 0..n - 1 {
                    all_inner += f64::from((t.get(x + 1, y, z, c) - t.get(x, y, z, c)).abs());
                }
            }
        }
        *slot = (mean, (sq / count - mean * mean).sqrt(), all_inner / (rows * f64::from(n - 1)), wrap / rows);
    }
    out
}

/// Checks `t` against glman's own noise texture of its kind, as measured
/// from the files glman caches (`glman_std`: each channel's standard
/// deviation there): centred on byte 127, each channel twice the frequency
/// of the one before, tileable, exactly 127 at the lattice points.
fn check_octaves(t: &NoiseTexture, glman_std: [f64; 4]) {
    let s = stats(t);
    for (c, &(mean, std, inner, wrap)) in s.iter().enumerate() {
        assert!((mean - 127.0 / 255.0).abs() < 0.005, "channel {c}: mean {mean}");
        // Tileable: the step across the wrap is an ordinary neighbour step
        // (a non-periodic noise jumps by about √2·σ there).
        assert!(wrap < 1.3 * inner + 0.004, "channel {c}: wrap step {wrap} vs inner step {inner}");
        assert!((std / glman_std[c] - 1.0).abs() < 0.1, "channel {c}: std {std}, glman's {}", glman_std[c]);
        // Texel 0 is a lattice point of every octave: gradient noise is 0.
        assert_eq!(t.rgba[c], 127, "channel {c} at texel 0");
    }
    for c in 1..4 {
        // Twice the frequency: the neighbour step relative to the amplitude
        // doubles (near the texel size it saturates a little).
        let frequency = (s[c].2 / s[c].1) / (s[c - 1].2 / s[c - 1].1);
        let low = if c == 3 { 1.3 } else { 1.7 };
        assert!((low..2.3).contains(&frequency), "channel {c}: frequency ratio {frequency} ({s:?})");
    }
}

#[test]
fn noise3_matches_glmans_statistics_and_tiles() {
    let t = noise::noise3(64);
    assert_eq!((t.size, t.dimensions, t.rgba.len()), (64, 3, 64 * 64 * 64 * 4));
    check_octaves(&t, [0.066, 0.032, 0.017, 0.008]);
    // glman's channel r spans 0.29…0.67.
    let r: Vec<u8> = t.rgba.iter().step_by(4).copied().collect();
    let (lo, hi) = (*r.iter().min().unwrap(), *r.iter().max().unwrap());
    assert!((60..=85).contains(&lo) && (160..=185).contains(&hi), "channel r spans {lo}..{hi}");
}

#[test]
fn noise2_matches_glmans_statistics_and_tiles() {
    let t = noise::noise2(noise::DEFAULT_NOISE2_SIZE);
    assert_eq!((t.size, t.dimensions, t.rgba.len()), (64, 2, 64 * 64 * 4));
    check_octaves(&t, [0.074, 0.024, 0.014, 0.007]);
}

#[test]
fn noise_is_the_same_every_time() {
    let a = noise::noise3(16);
    // Regenerate through another size and back: the cache returns the same
    // texture, and the hash makes the texels a fixed function of the size.
    let b = noise::noise3(16);
    assert_eq!(a.rgba, b.rgba);
    assert_ne!(noise::noise3(16).rgba[..64], noise::noise3(17).rgba[..64]);
}

fn raw3d(sizes: [i32; 3], texels: &[u8]) -> Vec<u8> {
    let mut b: Vec<u8> = sizes.iter().flat_map(|s| s.to_le_bytes()).collect();
    b.extend(texels);
    b
}

#[test]
fn a_tex_file_is_glmans_raw_2d_texture() {
    // int32 width, int32 height, then RGBA float32 texels, s fastest, the
    // file's first row at t = 0: the bottom row of the image.
    let dir = project("tex-2d");
    let mut file: Vec<u8> = [2i32, 2].iter().flat_map(|s| s.to_le_bytes()).collect();
    file.extend((0..16).flat_map(|i| (i as f32 / 15.0).to_le_bytes()));
    fs::write(dir.join("Flow.tex"), file).unwrap();
    let t = ok(&dir, "Texture2D 5 Flow.tex").texture(5).cloned().unwrap();
    assert_eq!((t.kind, t.width, t.height), (TextureKind::D2, 2, 2));
    // The images' convention: row 0 of `rgba` is the top, t = 1.
    assert_eq!((t.texel_at(0, 1, 0).unwrap() * 255.0).to_array().map(f32::round), [0.0, 17.0, 34.0, 51.0]);
    assert_eq!((t.texel_at(1, 0, 0).unwrap() * 255.0).to_array().map(f32::round), [204.0, 221.0, 238.0, 255.0]);
    // The floats stay as the file has them (laid out as the bytes), beyond
    // 0…1 too: course data sets hold temperatures and signed vectors.
    let floats = t.floats.as_deref().unwrap();
    assert_eq!(floats[..4], [8.0 / 15.0, 9.0 / 15.0, 10.0 / 15.0, 11.0 / 15.0]);
    let mut hot: Vec<u8> = [1i32, 1].iter().flat_map(|s| s.to_le_bytes()).collect();
    hot.extend([169.0f32, -0.5, 0.25, 1.0].iter().flat_map(|v| v.to_le_bytes()));
    fs::write(dir.join("hot.tex"), hot).unwrap();
    let t = ok(&dir, "Texture2D 5 hot.tex").texture(5).cloned().unwrap();
    assert_eq!(t.floats.as_deref(), Some(&[169.0, -0.5, 0.25, 1.0][..]));
    assert_eq!(t.rgba.as_deref(), Some(&[255, 0, 64, 255][..]));
    fs::write(dir.join("cut.tex"), [2, 0, 0, 0, 2, 0, 0, 0, 1]).unwrap();
    let e = fail(&dir, "Texture2D 5 cut.tex");
    assert!(e[0].contains("a 2×2 texture needs 16 bytes of texels"), "{e:?}");
}

#[test]
fn a_raw_3d_texture_loads_as_bytes_or_floats() {
    let dir = project("tex-3d");
    let d = dir.display();
    // 2×1×2 texels, bytes: x fastest, then y, then z.
    let bytes: Vec<u8> = (0..16).map(|i| i * 16).collect();
    fs::write(dir.join("b.tex"), raw3d([2, 1, 2], &bytes)).unwrap();
    let scene = ok(&dir, "Texture3D 5 b.tex");
    let t = scene.texture(5).unwrap();
    assert_eq!((t.kind, t.width, t.height, t.depth), (TextureKind::D3, 2, 1, 2));
    assert_eq!((t.texel_at(1, 0, 1).unwrap() * 255.0).to_array(), [192.0, 208.0, 224.0, 240.0]);
    // The same sizes with 32-bit floats.
    let floats: Vec<u8> = (0..16).flat_map(|i| (i as f32 / 15.0).to_le_bytes()).collect();
    fs::write(dir.join("f.tex"), raw3d([2, 1, 2], &floats)).unwrap();
    let t = ok(&dir, "Texture3D 6 f.tex").texture(6).cloned().unwrap();
    assert_eq!((t.texel_at(1, 0, 1).unwrap() * 255.0).to_array().map(f32::round), [204.0, 221.0, 238.0, 255.0]);

    fs::write(dir.join("cut.tex"), raw3d([2, 2, 2], &[0; 20])).unwrap();
    assert_eq!(
        fail(&dir, "Texture3D 5 cut.tex"),
        [format!(
            "2:13: cannot load texture image {d}/cut.tex: a 2×2×2 texture needs 32 bytes of texels (RGBA bytes) or \
             128 (RGBA floats) after the 12-byte header; the file has 20 (truncated?)"
        )]
    );
    fs::write(dir.join("short.tex"), [1, 0, 0, 0, 1]).unwrap();
    assert_eq!(
        fail(&dir, "Texture3D 5 short.tex"),
        [format!(
            "2:13: cannot load texture image {d}/short.tex: a raw 3D texture starts with three 32-bit sizes; \
             the file has 5 bytes"
        )]
    );
    fs::write(dir.join("zero.tex"), raw3d([2, 0, 2], &[])).unwrap();
    assert_eq!(
        fail(&dir, "Texture3D 5 zero.tex"),
        [format!("2:13: cannot load texture image {d}/zero.tex: the sizes 2×0×2 in the header are not all at least 1")]
    );
    fs::write(dir.join("huge.tex"), raw3d([4096, 4096, 4096], &[])).unwrap();
    let huge = fail(&dir, "Texture3D 5 huge.tex");
    assert!(huge[0].ends_with("4096×4096×4096 texels is over the limit of 16777216 texels (2048 a side)"), "{huge:?}");
    assert_eq!(
        fail(&dir, "Texture3D 5 none.tex"),
        [format!("2:13: cannot load texture image {d}/none.tex: No such file or directory (os error 2)")]
    );
    assert_eq!(fail(&dir, "Texture3D 5"), ["2:1: Texture3D: missing `file` (usage: `Texture3D unit file`)"]);
    assert_eq!(
        fail(&dir, "Texture3D 5 b.tex x"),
        ["2:19: Texture3D: unexpected argument `x` (usage: `Texture3D unit file`)"]
    );
}

#[test]
fn a_cube_map_loads_six_square_faces_of_one_size() {
    let dir = project("tex-cube");
    let d = dir.display();
    let faces = ["px", "nx", "py", "ny", "pz", "nz"];
    for (i, face) in faces.iter().enumerate() {
        png(&dir.join(format!("{face}.png")), 2, 2, |_, _| [i as u8 * 40, 0, 0, 255]);
    }
    png(&dir.join("big.png"), 4, 4, |_, _| [0, 0, 0, 255]);
    png(&dir.join("wide.png"), 4, 2, |_, _| [0, 0, 0, 255]);
    let scene = ok(&dir, "CubeMap 4 px.png nx.png py.png ny.png pz.png nz.png");
    let t = scene.texture(4).unwrap();
    assert_eq!((t.kind, t.width, t.height, t.depth), (TextureKind::Cube, 2, 2, 6));
    for face in 0..6 {
        assert_eq!(t.texel_at(1, 1, face).unwrap().x * 255.0, face as f32 * 40.0, "face {face} in OpenGL's order");
    }
    assert_eq!(
        fail(&dir, "CubeMap 4 px.png nx.png py.png ny.png big.png nz.png"),
        [format!(
            "2:39: cannot load texture image {d}/big.png: the +z face is 4×4 texels but the +x face is 2×2; all six \
             must match"
        )]
    );
    assert_eq!(
        fail(&dir, "CubeMap 4 wide.png nx.png py.png ny.png pz.png nz.png"),
        [format!("2:11: cannot load texture image {d}/wide.png: the +x face is 4×2 texels; cube map faces are square")]
    );
    let missing = fail(&dir, "CubeMap 4 px.png nx.png py.png none.png pz.png nz.png");
    assert_eq!(missing.len(), 1);
    assert!(missing[0].starts_with(&format!("2:32: cannot load texture image {d}/none.png: ")), "{missing:?}");
    assert_eq!(
        fail(&dir, "CubeMap 4 px.png nx.png"),
        ["2:1: CubeMap: missing the `+y` face's file (usage: `CubeMap unit +x -x +y -y +z -z`)"]
    );
}

#[test]
fn a_raw_1d_texture_loads_and_bad_ones_are_named() {
    let dir = project("tex-1d");
    let d = dir.display();
    // Three texels, bytes: one int size, then RGBA each.
    let mut file = 3i32.to_le_bytes().to_vec();
    file.extend([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255]);
    fs::write(dir.join("ramp.tex"), &file).unwrap();
    let scene = ok(&dir, "Texture1D 4 ramp.tex");
    let t = scene.texture(4).unwrap();
    assert_eq!((t.kind, t.width, t.height, t.depth), (TextureKind::D1, 3, 1, 1));
    assert_eq!((t.texel_at(1, 0, 0).unwrap() * 255.0).to_array(), [0.0, 255.0, 0.0, 255.0]);
    fs::write(dir.join("cut.tex"), &file[..10]).unwrap();
    assert_eq!(
        fail(&dir, "Texture1D 4 cut.tex"),
        [format!(
            "2:13: cannot load texture image {d}/cut.tex: a 3 texture needs 12 bytes of texels (RGBA bytes) or 48 \
             (RGBA floats) after the 4-byte header; the file has 6 (truncated?)"
        )]
    );
    fs::write(dir.join("empty.tex"), [7, 0]).unwrap();
    assert_eq!(
        fail(&dir, "Texture1D 4 empty.tex"),
        [format!(
            "2:13: cannot load texture image {d}/empty.tex: a raw 1D texture starts with its 32-bit size; the file \
             has 2 bytes"
        )]
    );
    fs::write(dir.join("zero.tex"), 0i32.to_le_bytes()).unwrap();
    assert_eq!(
        fail(&dir, "Texture1D 4 zero.tex"),
        [format!("2:13: cannot load texture image {d}/zero.tex: the size 0 in the header is not at least 1")]
    );
}

#[test]
fn render_to_texture_and_clear_make_passes() {
    let dir = project("passes");
    let scene = ok(
        &dir,
        "Texture2D 5 64 32\nSphere\nRenderToTexture 5\nClear\nTeapot\nCube\nRenderToTexture\nClear\nTorus\n\
         RenderToTexture 5\nSphere",
    );
    // Targets are textures of the scene, here its one.
    let targets: Vec<_> = scene.objects.iter().map(|o| o.target).collect();
    assert_eq!(targets, [None, Some(0), Some(0), None, Some(0)]);
    assert_eq!(scene.textures[0].unit, 5);
    let passes: Vec<_> = scene.passes().into_iter().map(|p| (p.target, p.clear, p.objects)).collect();
    assert_eq!(passes, [(None, false, 0..1), (Some(0), true, 1..3), (None, true, 3..4), (Some(0), false, 4..5)],);
    assert_eq!(scene.render_targets(), [0]);
    // A file without them draws everything into the window in one pass.
    let plain = ok(&dir, "Sphere\nTeapot");
    let passes: Vec<_> = plain.passes().into_iter().map(|p| (p.target, p.clear, p.objects)).collect();
    assert_eq!(passes, [(None, false, 0..2)]);
    // A Clear with nothing after it still clears.
    let cleared = ok(&dir, "Texture2D 5 8 8\nRenderToTexture 5\nClear");
    let passes: Vec<_> = cleared.passes().into_iter().map(|p| (p.target, p.clear, p.objects)).collect();
    assert_eq!(passes, [(Some(0), true, 0..0)]);
}

#[test]
fn render_to_texture_needs_an_empty_texture_on_its_unit() {
    let dir = project("rtt-errors");
    png(&dir.join("i.png"), 2, 2, |_, _| [9, 9, 9, 255]);
    assert_eq!(
        fail(&dir, "RenderToTexture 5"),
        ["2:17: texture unit 5 has no 2D texture: create the target first with `Texture2D 5 w h`"]
    );
    let image = fail(&dir, "Texture2D 5 i.png\nRenderToTexture 5");
    assert_eq!(image.len(), 1);
    assert!(image[0].starts_with("3:17: texture unit 5 holds the image "), "{image:?}");
    assert!(image[0].ends_with("i.png (line 2); render into an empty texture made by `Texture2D 5 w h`"), "{image:?}");
    assert_eq!(
        fail(&dir, "RenderToTexture 3"),
        ["2:17: texture unit 3 has no 2D texture: create the target first with `Texture2D 3 w h`"]
    );
    assert_eq!(fail(&dir, "Texture2D 5 8 8\nRenderToTexture 5 6").len(), 1);
}

#[test]
fn a_built_in_program_textures_with_utexunit() {
    let dir = project("builtin-texture");
    png(&dir.join("i.png"), 2, 2, |_, _| [9, 9, 9, 255]);
    let body =
        "Texture2D 5 i.png\nBuiltin phong\nProgram P  uTexUnit 5\nTranslate 0 0 -3\nSphere\nBuiltin smooth\nTeapot";
    let scene = ok(&dir, body);
    let textures: Vec<_> = scene.objects.iter().map(|o| o.texture).collect();
    assert_eq!(textures, [Some(5), None]);
    assert!(scene.messages.is_empty(), "{:?}", scene.messages);
    // glman's Noise2 on unit 2 is a 2D texture too; fixed function textures.
    let noise = ok(&dir, "Builtin fixedfunction\nProgram F  uTexUnit 2\nTranslate 0 0 -3\nSphere");
    assert_eq!(noise.objects[0].texture, Some(2));
    assert!(noise.messages.is_empty(), "{:?}", noise.messages);
    // The unit is checked at each shape, as OpenGL samples at the draw.
    let missing = fail(&dir, "Builtin phong\nProgram P  uTexUnit 6\nSphere");
    assert_eq!(
        missing,
        ["4:1: this shape's program `P` is a built-in, which textures with a 2D texture at the shape's texture \
          coordinates, and texture unit 6 (`uTexUnit 6` on line 3) holds no 2D texture: load one first with \
          `Texture2D 6 file`"]
    );
    let later = ok(&dir, "Builtin phong\nProgram P  uTexUnit 5\nTexture2D 5 i.png\nSphere");
    assert_eq!(later.objects[0].texture, Some(5));
    let three_d = fail(&dir, "Builtin phong\nProgram P  uTexUnit 3\nSphere");
    assert!(three_d[0].ends_with("holds glman's 3D noise texture"), "{three_d:?}");
    let fraction = fail(&dir, "Texture2D 5 i.png\nBuiltin phong\nProgram P  uTexUnit 5.5\nSphere");
    assert!(
        fraction[0].starts_with("4:21: `uTexUnit` names a texture unit, a whole number from 0 to 15"),
        "{fraction:?}"
    );
    // A shape may not sample the texture it is drawn into.
    let feedback = fail(&dir, "Texture2D 5 8 8\nRenderToTexture 5\nBuiltin phong\nProgram P  uTexUnit 5\nSphere");
    assert_eq!(
        feedback,
        ["6:1: this shape is drawn into texture unit 5 (RenderToTexture 5) and its program `P` textures with \
          that unit: a texture cannot be read while it is drawn into"]
    );
}

/// Found by the `texture` fuzz target (docs/fuzzing.md): a raw 3D header of
/// three huge sizes overflowed the texel count's product. Each reader takes
/// the input as the fuzz target does (its first byte picks the reader).
#[test]
fn fuzz_found_inputs_are_errors() {
    let crash = include_bytes!("data/fuzz/raw3d-size-overflow.bin");
    let error = shadelab_scene::read_raw3d(&crash[1..]).unwrap_err();
    assert!(error.contains("over the limit"), "{error}");
    let huge: Vec<u8> = [i32::MAX; 3].iter().flat_map(|n| n.to_le_bytes()).collect();
    let error = shadelab_scene::read_raw3d(&huge).unwrap_err();
    assert!(error.contains("over the limit of 16777216 texels (2048 a side)"), "{error}");
}
