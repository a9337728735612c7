//! Image comparison: golden images for shadelab's tests, and the numbers
//! and heat map of `shadelab compare` and of the viewer's compare mode.
//!
//! # Brief overview
//!
//! A test renders an RGBA8 image and calls [`assert_golden`] with the path of
//! its reference PNG (under the crate's `tests/golden/<feature>/`) and a
//! [`Tolerance`]. [`compare`] measures two images ([`Comparison`]: the largest
//! channel difference, the share of pixels beyond the tolerance, the mean).
//! On failure the actual image and a magnified difference image are written
//! under `target/golden/<name>/`, and the panic message names them.
//!
//! A missing golden fails. `SHADELAB_BLESS=1` writes the actual image as the
//! new golden instead, and is refused when `CI` is set, so a broken first run
//! can never bless itself.

#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

/// How far an image may stray from its golden.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// A pixel is "bad" when any channel differs by more than this.
    pub max_channel_delta: u8,
    /// The share of bad pixels allowed, 0 to 1.
    pub max_bad_fraction: f32,
}

impl Tolerance {
    /// Bit-exact.
    pub const EXACT: Tolerance = Tolerance { max_channel_delta: 0, max_bad_fraction: 0.0 };
}

/// The difference between two images of the same size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// The largest channel difference anywhere.
    pub max_delta: u8,
    /// Pixels where some channel differs by more than the threshold.
    pub bad_pixels: usize,
    /// All pixels.
    pub pixels: usize,
    /// Mean absolute difference of the colour channels (alpha aside), in
    /// 8-bit units.
    pub mean_delta: f64,
    /// Mean squared difference of the colour channels, in 8-bit units².
    pub mean_squared: f64,
}

impl Comparison {
    /// The share of bad pixels.
    pub fn bad_fraction(&self) -> f32 {
        if self.pixels == 0 { 0.0 } else { self.bad_pixels as f32 / self.pixels as f32 }
    }

    /// Peak signal-to-noise ratio of the colour channels in decibels,
    /// `10 log10(255² / mean_squared)`; infinite for identical images.
    pub fn psnr(&self) -> f64 {
        10.0 * (255.0f64 * 255.0 / self.mean_squared).log10()
    }

    /// Whether the comparison is within `tolerance` (whose channel delta must
    /// be the threshold it was measured with).
    pub fn within(&self, tolerance: Tolerance) -> bool {
        self.bad_fraction() <= tolerance.max_bad_fraction
    }
}

/// Compares two RGBA8 buffers of equal length; `threshold` is the channel
/// difference above which a pixel counts as bad.
///
/// # Panics
/// If the buffers differ in length or are not whole pixels.
pub fn compare(a: &[u8], b: &[u8], threshold: u8) -> Comparison {
    assert_eq!(a.len(), b.len(), "images differ in size");
    assert_eq!(a.len() % 4, 0, "not RGBA8");
    let mut max_delta = 0;
    let mut bad_pixels = 0;
    let (mut total, mut squares) = (0u64, 0u64);
    for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let delta = pa.iter().zip(pb).map(|(x, y)| x.abs_diff(*y)).fold(0, u8::max);
        for (x, y) in pa[..3].iter().zip(&pb[..3]) {
            let d = u64::from(x.abs_diff(*y));
            total += d;
            squares += d * d;
        }
        max_delta = max_delta.max(delta);
        bad_pixels += usize::from(delta > threshold);
    }
    let channels = (a.len() / 4 * 3).max(1) as f64;
    Comparison {
        max_delta,
        bad_pixels,
        pixels: a.len() / 4,
        mean_delta: total as f64 / channels,
        mean_squared: squares as f64 / channels,
    }
}

/// Checks an RGBA8 image against the golden PNG at `golden`; panics with a
/// readable report when it is missing or out of tolerance.
pub fn assert_golden(golden: &Path, rgba: &[u8], width: u32, height: u32, tolerance: Tolerance) {
    if let Err(message) = check_golden(golden, rgba, width, height, tolerance) {
        panic!("{message}");
    }
}

/// [`assert_golden`] as a `Result`: the error is the report.
pub fn check_golden(
    golden: &Path,
    rgba: &[u8],
    width: u32,
    height: u32,
    tolerance: Tolerance,
) -> Result<Comparison, String> {
    assert_eq!(rgba.len(), width as usize * height as usize * 4, "buffer is not {width}×{height} RGBA8");
    let bless = std::env::var_os("SHADELAB_BLESS").is_some_and(|v| v == "1");
    if bless && std::env::var_os("CI").is_some() {
        return Err("SHADELAB_BLESS is refused when CI is set".into());
    }
    if bless {
        save(golden, rgba, width, height);
        return Ok(compare(rgba, rgba, 0));
    }
    let reference = match image::open(golden) {
        Ok(image) => image.to_rgba8(),
        Err(error) => {
            let actual = write_artifacts(golden, rgba, width, height, None);
            return Err(format!(
                "golden {} cannot be read ({error}); the actual image is {}; \
                 bless it with SHADELAB_BLESS=1 after looking at it",
                golden.display(),
                actual.display()
            ));
        }
    };
    if reference.dimensions() != (width, height) {
        let actual = write_artifacts(golden, rgba, width, height, None);
        return Err(format!(
            "golden {} is {}×{}, the image is {width}×{height}; actual: {}",
            golden.display(),
            reference.width(),
            reference.height(),
            actual.display()
        ));
    }
    let comparison = compare(reference.as_raw(), rgba, tolerance.max_channel_delta);
    if comparison.within(tolerance) {
        return Ok(comparison);
    }
    let actual = write_artifacts(golden, rgba, width, height, Some(reference.as_raw()));
    Err(format!(
        "{} differs from its golden: {} of {} pixels ({:.3}%) differ by more than {} (allowed {:.3}%); \
         max difference {}, mean {:.3}. Actual and diff images: {}",
        golden.display(),
        comparison.bad_pixels,
        comparison.pixels,
        100.0 * comparison.bad_fraction(),
        tolerance.max_channel_delta,
        100.0 * tolerance.max_bad_fraction,
        comparison.max_delta,
        comparison.mean_delta,
        actual.parent().unwrap_or(Path::new(".")).display(),
    ))
}

/// An image that shows where two images differ: each channel's difference,
/// magnified 8× (so a difference of 32 is white), opaque.
pub fn diff_image(a: &[u8], b: &[u8]) -> Vec<u8> {
    a.chunks_exact(4)
        .zip(b.chunks_exact(4))
        .flat_map(|(pa, pb)| {
            let d = |i: usize| pa[i].abs_diff(pb[i]).saturating_mul(8);
            [d(0), d(1), d(2), 255]
        })
        .collect()
}

/// A heat map of where two images differ: each pixel's largest channel
/// difference `d` on a black → blue → red → yellow → white ramp, black for
/// equal pixels and white for `d ≥ 64` (a quarter of the range), with the ramp
/// following `sqrt(d / 64)` so that differences of 1 or 2 are visible.
pub fn heat_map(a: &[u8], b: &[u8]) -> Vec<u8> {
    const RAMP: [[f32; 3]; 5] = [[0.0, 0.0, 0.0], [0.1, 0.1, 0.8], [0.9, 0.1, 0.1], [1.0, 0.85, 0.0], [1.0, 1.0, 1.0]];
    a.chunks_exact(4)
        .zip(b.chunks_exact(4))
        .flat_map(|(pa, pb)| {
            let d = pa.iter().zip(pb).map(|(x, y)| x.abs_diff(*y)).fold(0, u8::max);
            if d == 0 {
                return [0, 0, 0, 255];
            }
            let t = (f32::from(d.min(64)) / 64.0).sqrt() * 4.0;
            let i = (t.floor() as usize).min(3);
            let f = t - i as f32;
            let c = |k: usize| ((RAMP[i][k] + (RAMP[i + 1][k] - RAMP[i][k]) * f) * 255.0).round() as u8;
            [c(0), c(1), c(2), 255]
        })
        .collect()
}

/// Writes `actual.png` (and `diff.png` when a reference is given) under
/// `target/golden/<name>/` and returns the actual image's path.
fn write_artifacts(golden: &Path, rgba: &[u8], width: u32, height: u32, reference: Option<&[u8]>) -> PathBuf {
    let name = golden.file_stem().map_or_else(|| "image".into(), |s| s.to_string_lossy().into_owned());
    let dir = target_dir(golden).join("golden").join(name);
    let actual = dir.join("actual.png");
    save(&actual, rgba, width, height);
    if let Some(reference) = reference {
        save(&dir.join("diff.png"), &diff_image(reference, rgba), width, height);
    }
    actual
}

/// `CARGO_TARGET_DIR`, or the `target` folder beside the workspace's
/// `Cargo.lock` above the golden.
fn target_dir(golden: &Path) -> PathBuf {
    if let Some(dir) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(dir);
    }
    let absolute = std::path::absolute(golden).unwrap_or_else(|_| golden.to_path_buf());
    absolute
        .ancestors()
        .find(|dir| dir.join("Cargo.lock").exists())
        .map_or_else(std::env::temp_dir, |dir| dir.join("target"))
}

fn save(path: &Path, rgba: &[u8], width: u32, height: u32) {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    }
    image::save_buffer(path, rgba, width, height, image::ExtendedColorType::Rgba8)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_images_compare_equal() {
        let a = [1, 2, 3, 255, 200, 100, 0, 255];
        let c = compare(&a, &a, 0);
        assert_eq!((c.max_delta, c.bad_pixels, c.mean_delta, c.mean_squared), (0, 0, 0.0, 0.0));
        assert_eq!(c.psnr(), f64::INFINITY);
        assert_eq!(heat_map(&a, &a), [0, 0, 0, 255, 0, 0, 0, 255]);
    }

    #[test]
    fn heat_map_ramps_from_blue_to_white() {
        let black = [0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255];
        let b = [4, 0, 0, 255, 16, 0, 0, 255, 200, 0, 0, 255];
        let map = heat_map(&black, &b);
        // d = 4: t = 1 exactly, the blue stop; d = 16: t = 2, red; d ≥ 64: white.
        assert_eq!(&map[..4], &[26, 26, 204, 255]);
        assert_eq!(&map[4..8], &[230, 26, 26, 255]);
        assert_eq!(&map[8..], &[255, 255, 255, 255]);
    }

    #[test]
    fn compare_counts_pixels_beyond_the_threshold() {
        let a = [10, 10, 10, 255, 0, 0, 0, 255, 100, 100, 100, 255];
        let b = [12, 10, 10, 255, 0, 0, 9, 255, 100, 100, 100, 255];
        let c = compare(&a, &b, 2);
        assert_eq!((c.max_delta, c.bad_pixels, c.pixels), (9, 1, 3));
        assert!((c.mean_delta - 11.0 / 9.0).abs() < 1e-9);
        assert!((c.mean_squared - 85.0 / 9.0).abs() < 1e-9);
        assert!((c.psnr() - 10.0 * (65025.0f64 * 9.0 / 85.0).log10()).abs() < 1e-9);
        assert!(c.within(Tolerance { max_channel_delta: 2, max_bad_fraction: 0.34 }));
        assert!(!c.within(Tolerance { max_channel_delta: 2, max_bad_fraction: 0.33 }));
    }

    #[test]
    fn a_missing_golden_fails_and_names_the_actual_image() {
        let missing = std::env::temp_dir().join("shadelab-golden-test/never-there.png");
        let error = check_golden(&missing, &[1, 2, 3, 255], 1, 1, Tolerance::EXACT);
        if std::env::var_os("SHADELAB_BLESS").is_none() {
            let message = error.unwrap_err();
            assert!(message.contains("cannot be read") && message.contains("actual.png"), "{message}");
        }
    }

    #[test]
    fn a_golden_round_trips_and_detects_a_change() {
        let dir = std::env::temp_dir().join(format!("shadelab-golden-{}", std::process::id()));
        let path = dir.join("square.png");
        let pixels: Vec<u8> = (0..16u8).flat_map(|i| [i * 10, 255 - i * 10, 7, 255]).collect();
        save(&path, &pixels, 4, 4);
        assert!(check_golden(&path, &pixels, 4, 4, Tolerance::EXACT).is_ok());
        let mut changed = pixels.clone();
        changed[0] ^= 0x40;
        let message = check_golden(&path, &changed, 4, 4, Tolerance::EXACT).unwrap_err();
        assert!(message.contains("1 of 16 pixels"), "{message}");
        std::fs::remove_dir_all(dir).ok();
    }
}
