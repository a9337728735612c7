//! The course-style scenes of `examples/course/`, written as students write
//! GLIB files and shaders for glman, run unchanged on the GPU and look as
//! their comments say: every one renders, a Noise3-bumped sphere is bumpy,
//! an OBJ's texture is the right way up, the Timer moves a pattern and
//! loops, a `uFlat` check box switches flat and smooth shading, and a
//! two-pass `RenderToTexture` scene post-processes its first pass, a
//! skybox room gives each wall its own image on one unit, and the geometry
//! shaders make a sphere, outline a barrel and blow a teapot apart.

mod common;

use std::collections::HashSet;
use std::path::PathBuf;

use glam::UVec2;
use shadelab_gpu::Renderer;
use shadelab_raster::{RenderOptions, Target};
use shadelab_scene::{Overrides, Scene};

const SIZE: u32 = 160;

fn course() -> PathBuf {
    shadelab_testkit::workspace().join("examples/course")
}

fn render(renderer: &mut Renderer, name: &str, set: &[&str]) -> Target {
    let scene =
        Scene::load(course().join(name), &Overrides::parse(set).unwrap()).unwrap_or_else(|e| panic!("{}", e.render()));
    let options = RenderOptions { size: Some(UVec2::splat(SIZE)), samples: 1 };
    renderer.render(&scene, &options).unwrap_or_else(|e| panic!("{name} {set:?}: {e}"))
}

fn pixels(image: &Target) -> impl Iterator<Item = [u8; 4]> + '_ {
    (0..image.height()).flat_map(move |y| (0..image.width()).map(move |x| image.pixel(x, y)))
}

fn differing(a: &Target, b: &Target) -> usize {
    pixels(a).zip(pixels(b)).filter(|(p, q)| p != q).count()
}

/// Whether `p` is glman's default background, RGB8 (18, 27, 33), which the
/// course files (they have no `Background`) clear to.
fn background(p: &[u8; 4]) -> bool {
    p[..3] == [18, 27, 33]
}

/// Mean |second difference| `|a − 2b + c|` (summed over r, g, b) along rows,
/// over runs of three pixels on the object (not the background), and
/// how many there are. Smooth shading's gradients cancel; bumps do not.
fn roughness(image: &Target) -> (f64, usize) {
    let (mut sum, mut count) = (0.0, 0);
    for y in 0..image.height() {
        for x in 1..image.width() - 1 {
            let [a, b, c] = [image.pixel(x - 1, y), image.pixel(x, y), image.pixel(x + 1, y)];
            if [a, b, c].iter().all(|p| !background(p)) {
                sum += (0..3).map(|k| (f64::from(a[k]) - 2.0 * f64::from(b[k]) + f64::from(c[k])).abs()).sum::<f64>();
                count += 1;
            }
        }
    }
    (sum / count.max(1) as f64, count)
}

#[test]
fn every_course_scene_renders_on_the_gpu() {
    let Some(mut renderer) = common::renderer("every_course_scene_renders_on_the_gpu") else { return };
    let scenes = shadelab_testkit::course_examples();
    assert!(scenes.len() >= 5, "{scenes:?}");
    for path in scenes {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let scene = Scene::load(&path, &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()));
        let image = render(&mut renderer, &name, &[]);
        let background = shadelab_raster::to_rgba8(scene.background);
        let drawn = pixels(&image).filter(|p| *p != background).count();
        assert!(drawn > (SIZE * SIZE / 20) as usize, "{name}: only {drawn} pixels drawn");
        let dir = shadelab_testkit::tmp_dir!("course");
        image.write_png(&dir.join(format!("{}.png", path.file_stem().unwrap().to_string_lossy()))).unwrap();
    }
}

#[test]
fn the_noise3_bumped_sphere_is_bumpy() {
    let Some(mut renderer) = common::renderer("the_noise3_bumped_sphere_is_bumpy") else { return };
    let bumped = render(&mut renderer, "noise-bumped-sphere.glib", &[]);
    let smooth = render(&mut renderer, "noise-bumped-sphere.glib", &["uNoiseAmp=0"]);
    // Lit: the centre is orange (red > green > blue).
    let centre = smooth.pixel(SIZE / 2, SIZE / 2);
    assert!(centre[0] > centre[1] && centre[1] > centre[2] && centre[0] > 60, "{centre:?}");
    let (smooth_step, runs) = roughness(&smooth);
    let (bumped_step, _) = roughness(&bumped);
    eprintln!("roughness: bumped {bumped_step:.2}, smooth {smooth_step:.2} over {runs} runs");
    assert!(runs > 4000, "the sphere covers {runs} pixel runs");
    // Unbumped, shading varies smoothly (second differences near 0); Noise3
    // tilting the normals makes them several times larger.
    assert!(bumped_step > 3.0 * smooth_step, "bumped {bumped_step} vs smooth {smooth_step}");
}

/// The centroid and extent (x, y, width, height) of the pixels `keep` picks.
fn blob(image: &Target, keep: impl Fn([u8; 4]) -> bool) -> (f32, f32, u32, u32, usize) {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0);
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for y in 0..image.height() {
        for x in 0..image.width() {
            if keep(image.pixel(x, y)) {
                (sx, sy, n) = (sx + x as f32, sy + y as f32, n + 1);
                (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            }
        }
    }
    (sx / n.max(1) as f32, sy / n.max(1) as f32, x1.saturating_sub(x0), y1.saturating_sub(y0), n)
}

#[test]
fn the_textured_obj_shows_its_texture_the_right_way_up() {
    let Some(mut renderer) = common::renderer("the_textured_obj_shows_its_texture_the_right_way_up") else { return };
    // Unlit (ambient 1, no diffuse or specular): the texture as it is.
    let image = render(&mut renderer, "textured-obj.glib", &["uKa=1", "uKd=0", "uKs=0"]);
    // The texture paints a red arrow along +s and a green one along +t.
    let red = blob(&image, |p| p[0] > 150 && p[1] < 80 && p[2] < 80);
    let green = blob(&image, |p| p[1] > 150 && p[0] < 100 && p[2] < 100);
    eprintln!("red arrow {red:?}, green arrow {green:?}");
    assert!(red.4 > 20 && green.4 > 20, "the arrows are missing: red {red:?}, green {green:?}");
    // +s runs to the right along the barrel, +t up it (image y grows down).
    assert!(red.2 > 2 * red.3, "the red (+s) arrow is not horizontal: {red:?}");
    assert!(green.3 > 2 * green.2, "the green (+t) arrow is not vertical: {green:?}");
    assert!(green.1 < red.1, "the green (+t) arrow is below the red one: the texture is upside down");
    // Lit, the wood is brown: red > green > blue at the barrel's middle.
    let lit = render(&mut renderer, "textured-obj.glib", &[]);
    let wood = blob(&lit, |p| p[0] > p[1] && p[1] > p[2] && p[0] > 60);
    assert!(wood.4 > 2000, "the barrel's wood covers only {} pixels", wood.4);
}

#[test]
fn the_timer_moves_the_stripes_and_loops() {
    let Some(mut renderer) = common::renderer("the_timer_moves_the_stripes_and_loops") else { return };
    let start = render(&mut renderer, "timer-pattern.glib", &[]);
    let zero = render(&mut renderer, "timer-pattern.glib", &["Timer=0"]);
    let quarter = render(&mut renderer, "timer-pattern.glib", &["Timer=0.25"]);
    let one = render(&mut renderer, "timer-pattern.glib", &["Timer=1"]);
    assert_eq!(differing(&start, &zero), 0, "a still image has Timer = 0");
    assert!(differing(&zero, &quarter) > 2000, "Timer 0.25 moves the stripes");
    // The phase moves by whole stripes per period: Timer 1 is Timer 0.
    assert!(differing(&zero, &one) < 20, "the loop jumps: {} pixels", differing(&zero, &one));
}

/// How many horizontally adjacent pairs of object pixels are exactly equal.
fn equal_neighbours(image: &Target) -> usize {
    let mut equal = 0;
    for y in 0..image.height() {
        for x in 1..image.width() {
            let (a, b) = (image.pixel(x - 1, y), image.pixel(x, y));
            equal += usize::from(a == b && !background(&a));
        }
    }
    equal
}

#[test]
fn the_uflat_check_box_switches_flat_and_smooth_shading() {
    let Some(mut renderer) = common::renderer("the_uflat_check_box_switches_flat_and_smooth_shading") else { return };
    let smooth = render(&mut renderer, "flat-smooth-toggle.glib", &[]);
    let flat = render(&mut renderer, "flat-smooth-toggle.glib", &["uFlat=true"]);
    let (smooth_equal, flat_equal) = (equal_neighbours(&smooth), equal_neighbours(&flat));
    eprintln!("equal neighbours: smooth {smooth_equal}, flat {flat_equal}");
    // Flat: each facet one colour, so most neighbours match; smooth: few do.
    assert!(flat_equal > 3 * smooth_equal.max(1), "flat {flat_equal} vs smooth {smooth_equal}");
    assert!(differing(&smooth, &flat) > 3000, "the check box changes little");
}

#[test]
fn the_two_pass_scene_post_processes_its_first_pass() {
    let Some(mut renderer) = common::renderer("the_two_pass_scene_post_processes_its_first_pass") else { return };
    let toon = render(&mut renderer, "two-pass-toon.glib", &[]);
    let plain = render(&mut renderer, "two-pass-toon.glib", &["uLevels=256", "uEdge=100"]);
    let colours = |image: &Target| pixels(image).collect::<HashSet<_>>().len();
    let black = |image: &Target| pixels(image).filter(|p| p[..3] == [0, 0, 0]).count();
    eprintln!("toon: {} colours, {} black; plain: {} colours", colours(&toon), black(&toon), colours(&plain));
    // The first pass's teapot reaches the window through the texture: orange.
    let teapot = blob(&plain, |p| p[0] > p[1].saturating_add(30) && p[1] > p[2]);
    eprintln!("teapot {teapot:?}");
    assert!(teapot.4 > 2000, "the teapot covers only {} pixels", teapot.4);
    // Toon shading bands it into a few colours and inks its outlines.
    assert!(colours(&toon) * 4 < colours(&plain), "toon {} vs plain {}", colours(&toon), colours(&plain));
    assert!(black(&toon) > 100 && black(&plain) == 0, "outlines: toon {}, plain {}", black(&toon), black(&plain));
}

#[test]
fn the_noise3_displaced_sphere_loses_its_round_silhouette() {
    let Some(mut renderer) = common::renderer("the_noise3_displaced_sphere_loses_its_round_silhouette") else {
        return;
    };
    // The vertex shader samples Noise3 (texture3D in a vertex shader).
    let displaced = render(&mut renderer, "noise-displaced-sphere.glib", &[]);
    let round = render(&mut renderer, "noise-displaced-sphere.glib", &["uDisplace=0"]);
    let drawn = |image: &Target| pixels(image).filter(|p| !background(p)).count();
    assert!(drawn(&round) > 2000, "the sphere is drawn");
    // The geometry moved: the silhouettes differ, not just the shading.
    let outline = |image: &Target| -> Vec<bool> { pixels(image).map(|p| !background(&p)).collect() };
    let moved = outline(&displaced).iter().zip(outline(&round)).filter(|(a, b)| **a != *b).count();
    assert!(moved > 300, "only {moved} pixels changed coverage");
}

#[test]
fn the_skybox_room_gives_each_wall_its_image_and_the_teapot_the_cube_map() {
    let Some(mut renderer) = common::renderer("the_skybox_room_gives_each_wall_its_image_and_the_teapot_the_cube_map")
    else {
        return;
    };
    // One sampler on unit 6 throughout; each wall's `Texture2D 6 …` stood before it.
    let room = render(&mut renderer, "skybox-room.glib", &[]);
    let at = |x: f32, y: f32| room.pixel((x * SIZE as f32) as u32, (y * SIZE as f32) as u32);
    let [back, left, right, ceiling] = [at(0.5, 0.2), at(0.04, 0.35), at(0.96, 0.35), at(0.5, 0.03)];
    eprintln!("back {back:?} left {left:?} right {right:?} ceiling {ceiling:?}");
    assert!(back[2] > back[0] + 60 && back[2] > back[1] + 40, "the back wall is blue: {back:?}");
    assert!(left[1] > left[0] + 60 && left[2] > left[0] + 60, "the left wall is cyan: {left:?}");
    assert!(right[0] > right[1] + 60 && right[0] > right[2] + 60, "the right wall is red: {right:?}");
    assert!(ceiling[2] > ceiling[0] + 30 && ceiling[0] > 150, "the ceiling is pale sky: {ceiling:?}");
    // The floor's checkerboard: grey squares, dark and light.
    let floor: Vec<[u8; 4]> = (0..SIZE).map(|x| room.pixel(x, SIZE - 3)).collect();
    assert!(floor.iter().all(|p| p[0].abs_diff(p[1]) < 8 && p[1].abs_diff(p[2]) < 8), "a grey floor");
    assert!(floor.iter().any(|p| p[0] < 100) && floor.iter().any(|p| p[0] > 170), "a checkerboard floor");
    // The mirror teapot reflects the room behind the eye (the yellow +z
    // wall), read from the cube map on the same unit 6 as the walls' images.
    let teapot = at(0.5, 0.53);
    eprintln!("teapot {teapot:?}");
    assert!(teapot[0] > teapot[2] + 60 && teapot[1] > teapot[2] + 60, "the teapot mirrors yellow: {teapot:?}");
    let plain = render(&mut renderer, "skybox-room.glib", &["uMirror=0"]);
    let grey = plain.pixel(SIZE / 2, (0.53 * SIZE as f32) as u32);
    assert!(grey[0] == grey[1] && grey[1] == grey[2], "uMirror 0 is plain grey: {grey:?}");
}

/// Pixels that are not the background.
fn covered(image: &Target) -> usize {
    pixels(image).filter(|p| !background(p)).count()
}

#[test]
fn the_geometry_sphere_is_round_at_level_six_an_octahedron_at_one_and_shrinks_apart() {
    let Some(mut renderer) = common::renderer("geometry_sphere") else { return };
    let round = covered(&render(&mut renderer, "geometry-sphere.glib", &[]));
    let octahedron = covered(&render(&mut renderer, "geometry-sphere.glib", &["uLevel=1"]));
    let shrunk = covered(&render(&mut renderer, "geometry-sphere.glib", &["uShrink=0.5"]));
    eprintln!("covered: round {round}, octahedron {octahedron}, shrunk {shrunk}");
    // The octahedron is inscribed in the sphere: it covers less.
    assert!(octahedron < round * 9 / 10 && octahedron > round / 3, "octahedron {octahedron}, sphere {round}");
    // Halving every little triangle leaves about three quarters of the sphere's pixels to the background.
    assert!(shrunk < round / 2 && shrunk > round / 8, "shrunk {shrunk}, sphere {round}");
}

#[test]
fn the_silhouette_outlines_the_barrel_and_vanishes_at_width_zero() {
    let Some(mut renderer) = common::renderer("geometry_silhouette") else { return };
    let red = |image: &Target| pixels(image).filter(|p| p[0] > 200 && p[1] < 60 && p[2] < 60).count();
    let outlined = red(&render(&mut renderer, "geometry-silhouette.glib", &["uLineColor=1,0,0"]));
    let none = red(&render(&mut renderer, "geometry-silhouette.glib", &["uLineColor=1,0,0", "uWidth=0"]));
    assert!(outlined > 200, "{outlined} outline pixels");
    assert_eq!(none, 0, "a zero-width outline covers nothing");
}

#[test]
fn the_explode_flies_apart_and_at_zero_is_the_whole_teapot() {
    let Some(mut renderer) = common::renderer("geometry_explode") else { return };
    let whole = render(&mut renderer, "geometry-explode.glib", &["uExplode=0", "uCopies=1"]);
    let again = render(&mut renderer, "geometry-explode.glib", &["uExplode=0", "uCopies=3"]);
    let apart = render(&mut renderer, "geometry-explode.glib", &[]);
    // At zero the trail's copies lie inside the triangle itself: the same teapot.
    assert_eq!(covered(&whole), covered(&again));
    assert!(differing(&whole, &apart) > 2000, "the default explodes");
}

#[test]
fn the_bezier_surface_is_smooth_when_finely_tessellated_and_two_triangles_at_level_one() {
    let Some(mut renderer) = common::renderer("tessellation_bezier") else { return };
    let fine = render(&mut renderer, "tessellation-bezier.glib", &[]);
    let coarse = render(&mut renderer, "tessellation-bezier.glib", &["uOuter=1", "uInner=1"]);
    let finer = render(&mut renderer, "tessellation-bezier.glib", &["uOuter=64", "uInner=64"]);
    assert!(covered(&fine) > 3000, "the sheet is drawn: {} pixels", covered(&fine));
    assert!(differing(&fine, &coarse) > 1000, "two triangles are not the curved sheet");
    // Past 16 the sheet hardly changes: its shading is converged (no pixel
    // more than 8/255 off, but for a few along the silhouette).
    let far = |a: &Target, b: &Target| {
        pixels(a).zip(pixels(b)).filter(|(p, q)| (0..3).any(|k| p[k].abs_diff(q[k]) > 8)).count()
    };
    let (a, b) = (far(&fine, &finer), far(&fine, &coarse));
    assert!(a * 10 < b, "16 vs 64: {a} pixels differ by more than 8/255; 16 vs 1: {b}");
    let (_, rough_fine) = roughness(&fine);
    assert!(rough_fine > 1000, "{rough_fine} runs on the sheet");
}
