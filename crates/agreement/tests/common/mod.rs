//! What the GPU tests share: one renderer per test binary (opening a device
//! per test would multiply lavapipe's threads on a small machine), the test
//! image size, and the CPU ↔ GPU comparison with its edge mask.

#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard, OnceLock};

use glam::UVec2;
use shadelab_gpu::Renderer;
use shadelab_raster::Target;
use shadelab_scene::Scene;

/// The long side of test images.
pub const LONG_SIDE: u32 = 192;

/// The shared renderer, or `None` (after a loud SKIP) when there is no adapter.
pub fn renderer(test: &str) -> Option<MutexGuard<'static, Renderer>> {
    static RENDERER: OnceLock<Option<Mutex<Renderer>>> = OnceLock::new();
    let slot = RENDERER.get_or_init(|| shadelab_gpu::testing::renderer_or_skip(test).map(Mutex::new));
    match slot {
        Some(r) => Some(r.lock().unwrap_or_else(|e| e.into_inner())),
        None => {
            shadelab_gpu::testing::renderer_or_skip(test);
            None
        }
    }
}

/// A scene written into `dir` as `s.glib`: the header, `prelude`, then
/// `body`, in which a word `@file` is the quoted path of `file` in
/// `shaders` (the GLSL test shaders of another crate).
pub fn scene_with_shaders(dir: &std::path::Path, shaders: &std::path::Path, prelude: &str, body: &str) -> Scene {
    let glib = format!("##OpenGL GLIB\n{prelude}\n{body}\n");
    let quoted = |word: &str| match word.strip_prefix('@') {
        Some(file) => format!("\"{}\"", shaders.join(file).display()),
        None => word.to_string(),
    };
    let glib: Vec<String> = glib.lines().map(|l| l.split(' ').map(quoted).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(dir.join("s.glib"), glib.join("\n")).unwrap();
    let overrides = shadelab_scene::Overrides::default();
    Scene::load(dir.join("s.glib"), &overrides).unwrap_or_else(|e| panic!("{}", e.render()))
}

/// The scene's window size scaled so its long side is [`LONG_SIDE`].
pub fn test_size(scene: &Scene) -> UVec2 {
    shadelab_testkit::fit_long_side(scene.window_size, LONG_SIDE)
}

/// How far apart two renders are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agreement {
    /// Pixels compared (edge pixels excluded).
    pub compared: usize,
    /// Edge pixels left out.
    pub edges: usize,
    /// Compared pixels whose largest channel difference exceeds the threshold.
    pub bad: usize,
    /// The largest channel difference over compared pixels.
    pub max_delta: u8,
    /// Compared pixels covered on one renderer and not the other.
    pub coverage_mismatch: usize,
    /// Edge pixels whose largest channel difference exceeds the threshold
    /// (reported, so a rasterization difference shows even where it is allowed).
    pub edge_bad: usize,
}

impl Agreement {
    /// `bad / compared`.
    pub fn bad_share(&self) -> f64 {
        self.bad as f64 / self.compared.max(1) as f64
    }
}

fn delta(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..4).map(|c| a[c].abs_diff(b[c])).max().unwrap()
}

/// Compares `gpu` with the CPU's `cpu` target.
///
/// Edge pixels are left out: a pixel is an edge when its CPU coverage
/// (depth < 1) differs from one of its 8 neighbours' (silhouettes, where
/// the two rasterizers' sub-pixel snapping may disagree by a pixel), or when
/// the CPU colour jumps by more than `threshold` to one of its 4 neighbours
/// (facet boundaries of flat shading, wire lines, occlusion edges and hard
/// spot edges: there one pixel's shift is a large difference that says
/// nothing about the shading). Of the rest, a pixel is bad when a channel
/// differs by more than `threshold`.
pub fn compare(cpu: &Target, gpu: &Target, threshold: u8, background: [u8; 4]) -> (Agreement, Target) {
    assert_eq!((cpu.width(), cpu.height()), (gpu.width(), gpu.height()));
    let (w, h) = (cpu.width() as i32, cpu.height() as i32);
    let covered = |x: i32, y: i32| cpu.depth(x as u32, y as u32) < 1.0;
    let mut agreement = Agreement { compared: 0, edges: 0, bad: 0, max_delta: 0, coverage_mismatch: 0, edge_bad: 0 };
    let mut diff = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            let c = cpu.pixel(x as u32, y as u32);
            let g = gpu.pixel(x as u32, y as u32);
            let mut edge = false;
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx < 0 || ny < 0 || nx >= w || ny >= h {
                        continue;
                    }
                    if covered(nx, ny) != covered(x, y) {
                        edge = true;
                    }
                    if (dx == 0) != (dy == 0) && delta(c, cpu.pixel(nx as u32, ny as u32)) > threshold {
                        edge = true;
                    }
                }
            }
            let d = delta(c, g);
            if edge {
                agreement.edges += 1;
                agreement.edge_bad += usize::from(d > threshold);
                diff.extend([0, 0, d.saturating_mul(4) / 2, 255]);
                continue;
            }
            agreement.compared += 1;
            agreement.max_delta = agreement.max_delta.max(d);
            if covered(x, y) != (g != background) {
                agreement.coverage_mismatch += 1;
            }
            if d > threshold {
                agreement.bad += 1;
                diff.extend([255, 0, 0, 255]);
            } else {
                let v = d.saturating_mul(16);
                diff.extend([v, v, v, 255]);
            }
        }
    }
    (agreement, Target::from_rgba8(w as u32, h as u32, diff))
}

/// Writes `cpu`, `gpu` and `diff` PNGs under the test's temporary folder;
/// returns the folder.
pub fn write_images(name: &str, cpu: &Target, gpu: &Target, diff: &Target) -> PathBuf {
    let dir = shadelab_testkit::tmp_dir!("agreement");
    cpu.write_png(&dir.join(format!("{name}.cpu.png"))).unwrap();
    gpu.write_png(&dir.join(format!("{name}.gpu.png"))).unwrap();
    diff.write_png(&dir.join(format!("{name}.diff.png"))).unwrap();
    dir
}
