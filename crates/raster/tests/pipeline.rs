//! The pipeline's rules: coverage, clipping, culling, interpolation, depth,
//! blending, and thread-count independence.

use glam::{Mat4, Vec2, Vec3, Vec4};
use shadelab_raster::*;

/// Positions given directly in clip space, one colour, and optional varyings.
struct Direct<'a, V> {
    positions: &'a [Vec4],
    varyings: &'a [V],
    /// Fragment colour from the varyings.
    color: fn(&Fragment, &V) -> Vec4,
}

impl<V: Varyings> PipelineProgram for Direct<'_, V> {
    type Varyings = V;
    fn vertex(&self, index: u32) -> (Vec4, V) {
        (self.positions[index as usize], self.varyings[index as usize])
    }
    fn fragment(&self, fragment: &Fragment, v: &V) -> Option<Vec4> {
        Some((self.color)(fragment, v))
    }
}

/// Counts how many times each pixel is drawn, by drawing with depth off and
/// reading a counter out of the colour: each draw of a triangle adds 1.
fn coverage(positions: &[Vec4], indices: &[u32], size: u32) -> Vec<u32> {
    let mut counts = vec![0u32; (size * size) as usize];
    for triangle in indices.chunks_exact(3) {
        let mut target = Target::new(size, size, Vec4::ZERO);
        let program = Direct { positions, varyings: &vec![(); positions.len()], color: |_, _| Vec4::ONE };
        draw(
            &mut target,
            &DrawState { depth: DepthTest::Off, ..DrawState::default() },
            &program,
            positions.len() as u32,
            triangle,
        );
        for (count, pixel) in counts.iter_mut().zip(target.rgba8().chunks_exact(4)) {
            *count += u32::from(pixel[0] == 255);
        }
    }
    counts
}

/// gluPerspective, written out from its manual page.
fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fovy / 2.0).tan();
    Mat4::from_cols(
        Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
        Vec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
    )
}

fn ndc(x: f32, y: f32) -> Vec4 {
    Vec4::new(x, y, 0.0, 1.0)
}

#[test]
fn two_triangles_sharing_an_edge_cover_each_pixel_once() {
    // A full-screen quad split along a diagonal, and a skewed quad whose
    // shared edge passes exactly through pixel centres and corners.
    let quads = [
        [ndc(-1.0, -1.0), ndc(1.0, -1.0), ndc(1.0, 1.0), ndc(-1.0, 1.0)],
        [ndc(-0.75, -0.5), ndc(0.5, -0.875), ndc(0.75, 0.75), ndc(-0.5, 0.5)],
    ];
    for quad in quads {
        let counts = coverage(&quad, &[0, 1, 2, 0, 2, 3], 32);
        assert!(counts.iter().all(|&c| c <= 1), "a pixel was drawn twice");
        let drawn = counts.iter().filter(|&&c| c == 1).count();
        if quad[0] == ndc(-1.0, -1.0) {
            assert_eq!(drawn, 32 * 32, "the full-screen quad must cover every pixel");
        }
        assert!(drawn > 0);
    }
}

#[test]
fn a_fan_of_triangles_covers_each_pixel_once() {
    // Eight triangles around a centre on exact pixel corners and centres.
    let mut positions = vec![ndc(0.0625, -0.03125)];
    for i in 0..8 {
        let a = i as f32 * std::f32::consts::TAU / 8.0;
        positions.push(ndc(0.9 * a.cos(), 0.9 * a.sin()));
    }
    let indices: Vec<u32> = (0..8).flat_map(|i| [0, 1 + i, 1 + (i + 1) % 8]).collect();
    let counts = coverage(&positions, &indices, 40);
    assert!(counts.iter().all(|&c| c <= 1));
    // The octagon's pixels are all covered: no holes along the spokes.
    let inner = counts.iter().filter(|&&c| c == 1).count();
    assert!(inner > 900, "{inner}");
}

#[test]
fn top_left_rule_on_an_axis_aligned_square() {
    // A square from pixel edge 2 to 6 covers exactly the 4×4 pixels whose
    // centres are inside; one whose edges lie on pixel centres 2.5..6.5 takes
    // its left and top rows, not its right and bottom ones.
    let size = 8.0;
    let p = |x: f32, y: f32| ndc(x / size * 2.0 - 1.0, 1.0 - y / size * 2.0); // y down in pixels
    for (lo, hi) in [(2.0, 6.0), (2.5, 6.5)] {
        let quad = [p(lo, lo), p(lo, hi), p(hi, hi), p(hi, lo)];
        let counts = coverage(&quad, &[0, 1, 2, 0, 2, 3], 8);
        let drawn: Vec<(usize, usize)> = (0..64).filter(|&i| counts[i] == 1).map(|i| (i % 8, i / 8)).collect();
        assert_eq!(drawn.len(), 16, "{lo}..{hi}");
        // Centres on the left and top edges are in, on the right and bottom out.
        assert_eq!(drawn.first(), Some(&(2, 2)), "{lo}..{hi}");
        assert_eq!(drawn.last(), Some(&(5, 5)), "{lo}..{hi}");
    }
}

#[test]
fn a_triangle_behind_the_eye_draws_nothing() {
    let projection = perspective(60f32.to_radians(), 1.0, 0.5, 10.0);
    let behind = [Vec3::new(-1.0, -1.0, 2.0), Vec3::new(1.0, -1.0, 2.0), Vec3::new(0.0, 1.0, 2.0)];
    let positions: Vec<Vec4> = behind.iter().map(|p| projection * p.extend(1.0)).collect();
    assert!(coverage(&positions, &[0, 1, 2], 16).iter().all(|&c| c == 0));
}

#[test]
fn a_triangle_crossing_the_near_plane_draws_its_visible_part() {
    // A floor triangle from behind the eye to far ahead, below the eye: only
    // the part beyond the near plane may draw, and it reaches the bottom of
    // the image without smearing into the top half.
    let projection = perspective(90f32.to_radians(), 1.0, 1.0, 100.0);
    let floor = [Vec3::new(-2.0, -1.0, 5.0), Vec3::new(2.0, -1.0, 5.0), Vec3::new(0.0, -1.0, -50.0)];
    let positions: Vec<Vec4> = floor.iter().map(|p| projection * p.extend(1.0)).collect();
    let counts = coverage(&positions, &[0, 1, 2], 32);
    let rows_drawn: Vec<usize> = (0..32).filter(|r| (0..32).any(|c| counts[r * 32 + c] == 1)).collect();
    assert!(!rows_drawn.is_empty());
    assert!(rows_drawn.iter().all(|&r| r >= 16), "the floor is below the horizon: {rows_drawn:?}");
    assert_eq!(*rows_drawn.last().unwrap(), 31, "the near part reaches the bottom row");
}

#[test]
fn culling_follows_counter_clockwise_front_faces() {
    let ccw = [ndc(-0.8, -0.8), ndc(0.8, -0.8), ndc(0.0, 0.8)];
    let program = Direct {
        positions: &ccw,
        varyings: &[(); 3],
        color: |f, _| if f.front_facing { Vec4::new(1.0, 0.0, 0.0, 1.0) } else { Vec4::new(0.0, 0.0, 1.0, 1.0) },
    };
    let drawn = |cull, indices: &[u32]| {
        let mut target = Target::new(8, 8, Vec4::ZERO);
        draw(&mut target, &DrawState { cull, ..DrawState::default() }, &program, 3, indices);
        target.pixel(4, 5)
    };
    assert_eq!(drawn(Cull::None, &[0, 1, 2]), [255, 0, 0, 255]);
    assert_eq!(drawn(Cull::None, &[0, 2, 1]), [0, 0, 255, 255]);
    assert_eq!(drawn(Cull::Back, &[0, 2, 1]), [0, 0, 0, 0]);
    assert_eq!(drawn(Cull::Front, &[0, 1, 2]), [0, 0, 0, 0]);
    assert_eq!(drawn(Cull::Back, &[0, 1, 2]), [255, 0, 0, 255]);
}

#[test]
fn flat_varyings_take_the_provoking_vertex() {
    let positions = [ndc(-1.0, -1.0), ndc(1.0, -1.0), ndc(-1.0, 1.0)];
    let varyings =
        [Flat(Vec4::new(1.0, 0.0, 0.0, 1.0)), Flat(Vec4::new(0.0, 1.0, 0.0, 1.0)), Flat(Vec4::new(0.0, 0.0, 1.0, 1.0))];
    let program = Direct { positions: &positions, varyings: &varyings, color: |_, v| v.0 };
    for (provoking, expected) in [(Provoking::Last, [0, 0, 255, 255]), (Provoking::First, [255, 0, 0, 255])] {
        let mut target = Target::new(16, 16, Vec4::ZERO);
        draw(&mut target, &DrawState { provoking, ..DrawState::default() }, &program, 3, &[0, 1, 2]);
        let covered: Vec<[u8; 4]> =
            target.rgba8().chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).filter(|p| p[3] != 0).collect();
        assert!(covered.len() > 100);
        assert!(covered.iter().all(|p| *p == expected), "{provoking:?}");
    }
}

#[test]
fn flat_values_survive_clipping() {
    // A triangle poking out of the view on the left and through the near
    // plane: every piece keeps the provoking vertex's flat value.
    let positions = [Vec4::new(-3.0, -0.5, 0.0, 1.0), Vec4::new(0.5, -0.5, -2.0, 1.0), Vec4::new(0.5, 0.8, 0.0, 1.0)];
    let varyings = [Flat(0.2f32), Flat(0.4), Flat(0.8)];
    let program = Direct { positions: &positions, varyings: &varyings, color: |_, v| Vec4::new(v.0, 0.0, 0.0, 1.0) };
    let mut target = Target::new(32, 32, Vec4::ZERO);
    draw(&mut target, &DrawState::default(), &program, 3, &[0, 1, 2]);
    let reds: std::collections::BTreeSet<u8> =
        target.rgba8().chunks_exact(4).filter(|p| p[3] != 0).map(|p| p[0]).collect();
    assert_eq!(reds.into_iter().collect::<Vec<_>>(), vec![204]);
}

#[test]
fn smooth_varyings_are_perspective_correct() {
    // A plane at a steep angle, x in [-1, 1] at z from −1.5 to −20, carrying
    // its eye-space position as a smooth varying. At each fragment the
    // interpolated position must lie on the plane and project to the pixel:
    // that is exactly perspective-correct interpolation (affine interpolation
    // would be off by up to tens of percent here).
    let projection = perspective(70f32.to_radians(), 1.0, 1.0, 50.0);
    let corners = [
        Vec3::new(-1.0, -1.0, -1.5),
        Vec3::new(1.0, -1.0, -1.5),
        Vec3::new(1.0, -1.0, -20.0),
        Vec3::new(-1.0, -1.0, -20.0),
    ];
    let positions: Vec<Vec4> = corners.iter().map(|p| projection * p.extend(1.0)).collect();
    let varyings: Vec<Smooth<Vec3>> = corners.iter().map(|&p| Smooth(p)).collect();
    struct Check {
        positions: Vec<Vec4>,
        varyings: Vec<Smooth<Vec3>>,
        projection: Mat4,
        worst: std::sync::Mutex<f32>,
    }
    impl PipelineProgram for Check {
        type Varyings = Smooth<Vec3>;
        fn vertex(&self, i: u32) -> (Vec4, Smooth<Vec3>) {
            (self.positions[i as usize], self.varyings[i as usize])
        }
        fn fragment(&self, f: &Fragment, v: &Smooth<Vec3>) -> Option<Vec4> {
            let clip = self.projection * v.0.extend(1.0);
            let window = (Vec2::new(clip.x, clip.y) / clip.w + 1.0) * 0.5 * 64.0;
            let error = (window - f.position).abs().max_element().max((v.0.y + 1.0).abs());
            let mut worst = self.worst.lock().unwrap();
            *worst = worst.max(error);
            Some(Vec4::ONE)
        }
    }
    let check = Check { positions, varyings, projection, worst: std::sync::Mutex::new(0.0) };
    let mut target = Target::new(64, 64, Vec4::ZERO);
    draw(&mut target, &DrawState::default(), &check, 4, &[0, 1, 2, 0, 2, 3]);
    let worst = *check.worst.lock().unwrap();
    assert!(worst < 0.01, "perspective error {worst} pixels");
    assert!(target.rgba8().chunks_exact(4).filter(|p| p[0] == 255).count() > 500);
}

#[test]
fn nearer_fragments_win_the_depth_test() {
    let near = [Vec4::new(-1.0, -1.0, -0.5, 1.0), Vec4::new(1.0, -1.0, -0.5, 1.0), Vec4::new(0.0, 1.0, -0.5, 1.0)];
    let far = [Vec4::new(-1.0, 1.0, 0.5, 1.0), Vec4::new(0.0, -1.0, 0.5, 1.0), Vec4::new(1.0, 1.0, 0.5, 1.0)];
    let positions: Vec<Vec4> = near.iter().chain(&far).copied().collect();
    let varyings = [Flat(1.0f32), Flat(1.0), Flat(1.0), Flat(0.0), Flat(0.0), Flat(0.0)];
    let program =
        Direct { positions: &positions, varyings: &varyings, color: |_, v| Vec4::new(v.0, 0.0, 1.0 - v.0, 1.0) };
    for order in [[0u32, 1, 2, 3, 5, 4], [3, 5, 4, 0, 1, 2]] {
        let mut target = Target::new(16, 16, Vec4::ZERO);
        draw(&mut target, &DrawState::default(), &program, 6, &order);
        assert_eq!(target.pixel(8, 8), [255, 0, 0, 255], "{order:?}");
        assert!((target.depth(8, 8) - 0.25).abs() < 1e-6);
    }
}

#[test]
fn the_image_is_the_same_with_one_thread_or_many() {
    // Many overlapping triangles crossing band boundaries.
    let mut positions = Vec::new();
    let mut varyings = Vec::new();
    let mut seed = 12345u32;
    let mut next = || {
        seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
        (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.4 - 1.2
    };
    for _ in 0..300 {
        positions.push(Vec4::new(next(), next(), next() * 0.8, 1.0));
        varyings.push(Smooth(Vec3::new(next(), next(), next()).abs()));
    }
    let indices: Vec<u32> = (0..300).collect();
    let program = Direct { positions: &positions, varyings: &varyings, color: |_, v| v.0.extend(1.0) };
    let render = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut target = Target::new(97, 83, Vec4::ZERO);
            draw(&mut target, &DrawState::default(), &program, 300, &indices);
            target
        })
    };
    let one = render(1);
    assert_eq!(one, render(2));
    assert_eq!(one, render(5));
}

#[test]
fn bad_indices_are_skipped() {
    let positions = [ndc(-1.0, -1.0), ndc(1.0, -1.0), ndc(0.0, 1.0)];
    let program = Direct { positions: &positions, varyings: &[(); 3], color: |_, _| Vec4::ONE };
    let mut target = Target::new(8, 8, Vec4::ZERO);
    draw(&mut target, &DrawState::default(), &program, 3, &[0, 1, 7, 0, 1]);
    assert!(target.rgba8().iter().all(|&b| b == 0));
}

#[test]
fn supersampling_resolves_to_the_average() {
    let mut target = Target::new(4, 4, Vec4::ZERO);
    let positions = [ndc(-1.0, -1.0), ndc(1.0, -1.0), ndc(-1.0, 1.0)];
    let program = Direct { positions: &positions, varyings: &[(); 3], color: |_, _| Vec4::ONE };
    draw(&mut target, &DrawState::default(), &program, 3, &[0, 1, 2]);
    let small = target.downsample(2);
    assert_eq!((small.width(), small.height()), (2, 2));
    // Centres strictly below the hypotenuse x + y = 4 (6 of them) are in; the
    // four exactly on it are not, since it is a right edge.
    let full = target.rgba8().chunks_exact(4).filter(|p| p[0] == 255).count();
    assert_eq!(full, 6);
    // Bottom-left block: 4 of 4 samples; top-left: 1 of 4; top-right: none.
    assert_eq!(small.pixel(0, 1), [255, 255, 255, 255]);
    assert_eq!(small.pixel(0, 0), [64, 64, 64, 64]);
    assert_eq!(small.pixel(1, 0), [0, 0, 0, 0]);
}

#[test]
fn blending_is_src_alpha_one_minus_src_alpha_in_every_channel_and_in_order() {
    // One triangle over the whole target, depth test off, drawn as a red
    // at alpha .5, then as a blue at alpha .25, over white.
    let positions = [ndc(-3.0, -3.0), ndc(3.0, -3.0), ndc(0.0, 3.0)];
    let red = Direct { positions: &positions, varyings: &[(); 3], color: |_, _| Vec4::new(1.0, 0.0, 0.0, 0.5) };
    let blue = Direct { positions: &positions, varyings: &[(); 3], color: |_, _| Vec4::new(0.0, 0.0, 1.0, 0.25) };
    let state = DrawState { depth: DepthTest::Off, blend: true, ..DrawState::default() };
    let mut target = Target::new(4, 4, Vec4::ONE);
    draw(&mut target, &state, &red, 3, &[0, 1, 2]);
    // (1, .5, .5, .75) exactly: 0.5·255 = 127.5 rounds up.
    assert_eq!(target.pixel(1, 1), [255, 128, 128, 191]);
    draw(&mut target, &state, &blue, 3, &[0, 1, 2]);
    // .25·(0, 0, 1, .25) + .75·(255, 128, 128, 191)/255.
    let want = |s: f32, d: u8| ((0.25 * s + 0.75 * f32::from(d) / 255.0) * 255.0).round() as u8;
    assert_eq!(target.pixel(1, 1), [want(0.0, 255), want(0.0, 128), want(1.0, 128), want(0.25, 191)]);
    // Without blending the last fragment's colour is written as it is.
    let mut plain = Target::new(4, 4, Vec4::ONE);
    draw(&mut plain, &DrawState { blend: false, ..state }, &red, 3, &[0, 1, 2]);
    assert_eq!(plain.pixel(1, 1), [255, 0, 0, 128]);
}
