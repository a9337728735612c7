//! The viewer in a real window: under Xvfb, `shadelab view` opens on an
//! example, the GPU renderer draws on the window's device and the window
//! shows its texture directly, a screenshot of the screen (ImageMagick's
//! `import`) shows the lit teapot, and the viewer exits cleanly after the
//! frames asked for.
//!
//! Needs `Xvfb` and `import` (Debian: xvfb, imagemagick) and a wgpu adapter
//! that can present (Mesa's lavapipe will do). Without them the test says so
//! loudly and passes, unless `SHADELAB_REQUIRE_WINDOW=1` (set by `.ci/run`).
#![cfg(feature = "viewer")]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn available(program: &str) -> bool {
    Command::new("sh").arg("-c").arg(format!("command -v {program}")).output().is_ok_and(|o| o.status.success())
}

fn required() -> bool {
    std::env::var_os("SHADELAB_REQUIRE_WINDOW").is_some_and(|v| v == "1")
}

/// The share of the screen the teapot must cover: in the 1024×768 screen
/// the square image of phong-teapot.glib is about 510 pixels wide and the
/// teapot covers about 4.4%; a black, blank or unlit window has none.
const TEAPOT_SHARE: f32 = 0.03;

/// Share of pixels that look like the orange teapot.
fn teapot_share(png: &Path) -> f32 {
    let Ok(image) = image::open(png) else { return 0.0 };
    let image = image.to_rgb8();
    let orange = image.pixels().filter(|p| p[0] > 140 && p[1] > 40 && p[1] < 200 && p[2] < 60).count();
    orange as f32 / (image.width() * image.height()).max(1) as f32
}

#[test]
fn the_viewer_shows_the_lit_teapot_in_a_window_and_exits() {
    if !available("Xvfb") || !available("import") {
        assert!(!required(), "SHADELAB_REQUIRE_WINDOW=1 but Xvfb or ImageMagick's import is missing");
        eprintln!(
            "SKIP the_viewer_shows_the_lit_teapot_in_a_window_and_exits: Xvfb or import (ImageMagick) not installed"
        );
        return;
    }
    let display = format!(":{}", 60 + std::process::id() % 200);
    let mut xvfb = Command::new("Xvfb")
        .args([display.as_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb starts");
    std::thread::sleep(Duration::from_millis(800));
    let workspace = shadelab_testkit::workspace();
    let mut viewer = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["view", "examples/phong-teapot.glib", "--exit-after-frames", "400"])
        .current_dir(&workspace)
        .env("DISPLAY", &display)
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the viewer starts");
    let shot: PathBuf = std::env::temp_dir().join(format!("shadelab-window-{}.png", std::process::id()));
    let start = Instant::now();
    let mut best = 0.0f32;
    let mut status = None;
    while start.elapsed() < Duration::from_secs(90) {
        if let Some(exit) = viewer.try_wait().unwrap() {
            status = Some(exit);
            break;
        }
        if best < TEAPOT_SHARE {
            let ok = Command::new("import")
                .args(["-display", display.as_str(), "-window", "root", shot.to_str().unwrap()])
                .status()
                .is_ok_and(|s| s.success());
            if ok {
                best = best.max(teapot_share(&shot));
            }
        }
        std::thread::sleep(Duration::from_millis(300));
    }
    let status = match status {
        Some(status) => status,
        None => {
            viewer.kill().ok();
            viewer.wait().unwrap()
        }
    };
    let stderr = std::io::read_to_string(viewer.stderr.take().unwrap()).unwrap_or_default();
    xvfb.kill().ok();
    xvfb.wait().ok();
    if !status.success() && stderr.contains("could not open") && !required() {
        eprintln!("SKIP the_viewer_shows_the_lit_teapot_in_a_window_and_exits: no adapter can present here:\n{stderr}");
        return;
    }
    assert!(status.success(), "the viewer did not exit cleanly ({status}):\n{stderr}");
    // The GPU renders on the window's device and its texture is shown as
    // it is (a wrong view of it shows the teapot dark: the share below).
    assert!(stderr.contains("the GPU's texture shown directly"), "{stderr}");
    assert!(
        best > TEAPOT_SHARE,
        "the window never showed the teapot (best orange share {best:.3}); last screenshot {}",
        shot.display()
    );
}
