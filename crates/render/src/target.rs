//! The render target: an RGBA8 colour buffer and a float depth buffer, and
//! writing it as PNG.
//!
//! [`Target`] is shadelab's one RGBA8 image type: the CPU renderer draws
//! into it, the GPU renderer's readback and a loaded PNG fill one with
//! [`Target::from_rgba8`], and comparing, resolving supersampling and
//! writing PNGs read it the same way whichever renderer made it. Colours
//! become bytes by one rule ([`to_rgba8`]), OpenGL's.

use std::path::Path;

use glam::Vec4;
use rayon::prelude::*;
use shadelab_files::WriteError;

/// A colour and depth buffer, top row first (as images are stored; OpenGL's
/// window row 0 is the last row here).
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    width: u32,
    height: u32,
    color: Vec<[u8; 4]>,
    depth: Vec<f32>,
}

impl Target {
    /// A target cleared to `background` and depth 1 (`glClear`).
    ///
    /// # Panics
    /// If either size is 0.
    pub fn new(width: u32, height: u32, background: Vec4) -> Target {
        assert!(width > 0 && height > 0, "empty target");
        let n = width as usize * height as usize;
        // Cleared in parallel: the first touch of a fresh buffer is also
        // where its pages fault in, which is most of a clear's time.
        let clear = to_rgba8(background);
        let mut color = Vec::with_capacity(n);
        let mut depth = Vec::with_capacity(n);
        rayon::join(
            || color.par_extend(rayon::iter::repeat_n(clear, n)),
            || depth.par_extend(rayon::iter::repeat_n(1.0f32, n)),
        );
        Target { width, height, color, depth }
    }

    /// A target holding `rgba` (RGBA8, top row first), its depth cleared to
    /// 1 as `glClear` leaves it: the picture of a renderer that hands back
    /// colour only (the GPU renderer's readback) or of a PNG.
    ///
    /// # Panics
    /// If either size is 0 or `rgba` does not hold `width × height` pixels.
    pub fn from_rgba8(width: u32, height: u32, rgba: Vec<u8>) -> Target {
        assert!(width > 0 && height > 0, "empty target");
        let n = width as usize * height as usize;
        assert_eq!(rgba.len(), n * 4, "pixel count");
        let color = rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        Target { width, height, color, depth: vec![1.0; n] }
    }

    /// Clears colour to `background` and depth to 1 (`glClear`).
    pub fn clear(&mut self, background: Vec4) {
        let clear = to_rgba8(background);
        const CHUNK: usize = 1 << 14;
        rayon::join(
            || self.color.par_chunks_mut(CHUNK).for_each(|c| c.fill(clear)),
            || self.depth.par_chunks_mut(CHUNK).for_each(|d| d.fill(1.0)),
        );
    }

    /// Makes this a `width × height` target cleared to `background`: in
    /// place when it has that size already, else a new one.
    pub fn reset(&mut self, width: u32, height: u32, background: Vec4) {
        if (self.width, self.height) == (width, height) {
            self.clear(background);
        } else {
            *self = Target::new(width, height, background);
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour buffer as RGBA8 bytes, top row first.
    pub fn rgba8(&self) -> &[u8] {
        self.color.as_flattened()
    }

    /// The colour of pixel (x, y), y counted from the top.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.color[y as usize * self.width as usize + x as usize]
    }

    /// The depth at pixel (x, y), y counted from the top.
    pub fn depth(&self, x: u32, y: u32) -> f32 {
        self.depth[y as usize * self.width as usize + x as usize]
    }

    /// The colour and depth buffers, for a renderer drawing into them.
    pub fn buffers_mut(&mut self) -> (&mut [[u8; 4]], &mut [f32]) {
        (&mut self.color, &mut self.depth)
    }

    /// Averages each `factor × factor` block into one pixel (the resolve of
    /// ordered-grid supersampling, [`resolve_rgba8`]); the depth keeps each
    /// block's nearest.
    ///
    /// # Panics
    /// If the size is not a multiple of `factor`.
    pub fn downsample(&self, factor: u32) -> Target {
        if factor == 1 {
            return self.clone();
        }
        let rgba = resolve_rgba8(self.rgba8(), self.width, self.height, factor);
        let (w, h) = (self.width / factor, self.height / factor);
        let color = rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        let mut depth = Vec::with_capacity(w as usize * h as usize);
        for y in 0..h {
            for x in 0..w {
                let block = (0..factor).flat_map(|sy| (0..factor).map(move |sx| (sx, sy)));
                let nearest = block.fold(1.0f32, |d, (sx, sy)| {
                    d.min(self.depth[((y * factor + sy) * self.width + x * factor + sx) as usize])
                });
                depth.push(nearest);
            }
        }
        Target { width: w, height: h, color, depth }
    }

    /// Every pixel's alpha set to 1 (255): the image as a window shows it
    /// (glman's window, like any default framebuffer on screen, shows no
    /// transparency).
    pub fn opaque(mut self) -> Target {
        self.color.iter_mut().for_each(|c| c[3] = 255);
        self
    }

    /// Writes the colour buffer as a PNG, atomically: into a temporary file
    /// beside `path`, then renamed over it, so a crash never leaves a
    /// half-written image.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn write_png(&self, path: &Path) -> Result<(), WriteError> {
        write_png_atomic(path, self.rgba8(), self.width, self.height)
    }
}

/// The resolve of ordered-grid supersampling: each `factor × factor` block
/// of a `width × height` RGBA8 image averaged into one pixel, rounding to
/// nearest. Both renderers resolve with it, so their images agree exactly.
///
/// # Panics
/// If the size is not a multiple of `factor`, or `rgba` is not that size.
pub fn resolve_rgba8(rgba: &[u8], width: u32, height: u32, factor: u32) -> Vec<u8> {
    assert!(
        factor > 0 && width.is_multiple_of(factor) && height.is_multiple_of(factor),
        "size not a multiple of {factor}"
    );
    assert_eq!(rgba.len(), width as usize * height as usize * 4, "not a {width}×{height} RGBA8 image");
    if factor == 1 {
        return rgba.to_vec();
    }
    let (w, h) = (width / factor, height / factor);
    let n = factor * factor;
    let mut out = Vec::with_capacity(w as usize * h as usize * 4);
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0u32; 4];
            for sy in 0..factor {
                for sx in 0..factor {
                    let i = (((y * factor + sy) * width + x * factor + sx) * 4) as usize;
                    for c in 0..4 {
                        sum[c] += u32::from(rgba[i + c]);
                    }
                }
            }
            out.extend(sum.map(|s| ((s + n / 2) / n) as u8));
        }
    }
    out
}

/// Writes RGBA8 pixels as a PNG at `path` atomically
/// ([`shadelab_files::write_atomic`]). A name with another extension
/// (`out.jpg`) is refused rather than given PNG bytes under a misleading
/// name.
#[cfg(not(target_arch = "wasm32"))]
pub fn write_png_atomic(path: &Path, rgba: &[u8], width: u32, height: u32) -> Result<(), WriteError> {
    shadelab_files::check_png_name(path)?;
    let png = encode_png(rgba, width, height)
        .map_err(|e| WriteError { path: path.to_path_buf(), source: std::io::Error::other(e) })?;
    shadelab_files::write_atomic(path, &png)
}

/// RGBA8 pixels, top row first, as the bytes of a PNG file.
pub fn encode_png(rgba: &[u8], width: u32, height: u32) -> Result<Vec<u8>, image::ImageError> {
    let mut png = Vec::new();
    image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut png),
        rgba,
        width,
        height,
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    )?;
    Ok(png)
}

/// Converts a colour to 8 bits as OpenGL writes it: clamp to [0, 1], then
/// `round(c·255)` (halves up); NaN is 0.
#[inline(always)]
pub fn to_rgba8(c: Vec4) -> [u8; 4] {
    // glam's `max` is `if self > rhs { self } else { rhs }` on every
    // backend (SSE's `maxps` returns its second operand), so NaN becomes 0.
    let q = c.max(Vec4::ZERO).min(Vec4::ONE) * 255.0 + 0.5;
    truncated_bytes(q)
}

/// `v.map(|v| v as u8)` for `v` in [0, 256): truncated and packed to bytes
/// in three SSE2 instructions (LLVM extracts and shifts each lane of the
/// portable form).
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[inline(always)]
fn truncated_bytes(v: Vec4) -> [u8; 4] {
    use safe_arch::{get_i32_from_m128i_s, m128, pack_i16_to_u8_m128i, pack_i32_to_i16_m128i, truncate_m128_to_m128i};
    let whole = truncate_m128_to_m128i(m128(v.into()));
    let words = pack_i32_to_i16_m128i(whole, whole);
    get_i32_from_m128i_s(pack_i16_to_u8_m128i(words, words)).to_le_bytes()
}

/// `v.map(|v| v as u8)` for `v` in [0, 256).
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
#[inline(always)]
fn truncated_bytes(v: Vec4) -> [u8; 4] {
    v.to_array().map(|v| v as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_rgba8_keeps_the_pixels_and_clears_depth() {
        let target = Target::from_rgba8(2, 1, vec![1, 2, 3, 4, 5, 6, 7, 8]);
        assert_eq!((target.pixel(0, 0), target.pixel(1, 0)), ([1, 2, 3, 4], [5, 6, 7, 8]));
        assert_eq!((target.depth(0, 0), target.depth(1, 0)), (1.0, 1.0));
    }

    #[test]
    #[should_panic(expected = "pixel count")]
    fn from_rgba8_refuses_a_wrong_length() {
        Target::from_rgba8(2, 2, vec![0; 12]);
    }

    #[test]
    fn downsample_resolves_rgba8_pixels() {
        let mut rgba = Vec::new();
        for i in 0..16u32 {
            rgba.extend([(i * 17) as u8, (255 - i * 3) as u8, (i % 3) as u8 * 100, 255]);
        }
        let target = Target::from_rgba8(4, 4, rgba);
        let small = target.downsample(2);
        assert_eq!((small.width(), small.height()), (2, 2));
        // Top-left block: pixels 0, 1, 4, 5 → red (0 + 17 + 68 + 85) / 4 = 42.5 → 43.
        assert_eq!(small.pixel(0, 0)[0], 43);
        assert_eq!(target.downsample(1), target);
    }

    #[test]
    fn to_rgba8_rounds_as_the_saturating_conversion() {
        let reference = |c: f32| if c.is_nan() { 0 } else { (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8 };
        // Every step of 2^-20 across [−1/16, 1 + 1/16], the halfway points
        // and their neighbours, and the special values.
        let steps = (-65_536..=1_114_112).map(|i| i as f32 / 1_048_576.0);
        let halves = (0..=255).flat_map(|k| {
            let half = (k as f32 + 0.5) / 255.0;
            [half, f32::from_bits(half.to_bits() - 1), f32::from_bits(half.to_bits() + 1), k as f32 / 255.0]
        });
        let special = [f32::NAN, -f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 1e-45, f32::MAX];
        let values: Vec<f32> = steps.chain(halves).chain(special).collect();
        for v in values.chunks(4) {
            let c = Vec4::from_array(std::array::from_fn(|i| v[i % v.len()]));
            assert_eq!(to_rgba8(c), c.to_array().map(reference), "{c}");
        }
    }
}
