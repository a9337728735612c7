//! [`Image`], the RGBA8 picture the GPU renderer hands back, and the resolve
//! of supersampling.
//!
//! The pixels are laid out exactly as `shadelab_raster::Target` lays out its
//! colour buffer: top row first (wgpu's framebuffer row 0 is the top of the
//! image, while OpenGL's window row 0 is the bottom; both renderers flip
//! OpenGL's convention the same way), four bytes per pixel, no sRGB
//! encoding. [`Image::downsample`] calls the CPU renderer's own resolve
//! ([`shadelab_raster::resolve_rgba8`]), so a supersampled frame resolves to
//! the same bytes on both renderers.
//!
//! `Target` has no public constructor from pixels, so the GPU path cannot
//! fill one; [`Image`] offers the same reading methods (`width`, `height`,
//! `rgba8`, `pixel`, `write_png`) and writes PNGs through the same atomic
//! [`shadelab_raster::write_png_atomic`].

use std::path::Path;

/// An RGBA8 image, top row first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

impl Image {
    /// An image from its pixels, top row first.
    ///
    /// # Panics
    /// If `rgba` does not hold `width × height` pixels or a side is 0.
    pub fn from_rgba8(width: u32, height: u32, rgba: Vec<u8>) -> Image {
        assert!(width > 0 && height > 0, "empty image");
        assert_eq!(rgba.len(), width as usize * height as usize * 4, "pixel count");
        Image { width, height, rgba }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixels as RGBA8 bytes, top row first.
    pub fn rgba8(&self) -> &[u8] {
        &self.rgba
    }

    /// The colour of pixel (x, y), y counted from the top.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2], self.rgba[i + 3]]
    }

    /// Averages each `factor × factor` block into one pixel: the resolve of
    /// ordered-grid supersampling, [`shadelab_raster::resolve_rgba8`], the
    /// CPU renderer's own.
    ///
    /// # Panics
    /// If the size is not a multiple of `factor`.
    pub fn downsample(&self, factor: u32) -> Image {
        let rgba = shadelab_raster::resolve_rgba8(&self.rgba, self.width, self.height, factor);
        Image { width: self.width / factor, height: self.height / factor, rgba }
    }

    /// Writes the image as a PNG, atomically (a temporary file beside `path`,
    /// then renamed over it).
    pub fn write_png(&self, path: &Path) -> Result<(), shadelab_raster::RasterError> {
        shadelab_raster::write_png_atomic(path, &self.rgba, self.width, self.height)
    }
}

impl From<&shadelab_raster::Target> for Image {
    /// The colour buffer of a CPU render, for comparing and writing alike.
    fn from(target: &shadelab_raster::Target) -> Image {
        Image::from_rgba8(target.width(), target.height(), target.rgba8().to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downsample_matches_the_cpu_target() {
        let mut rgba = Vec::new();
        for i in 0..16u32 {
            rgba.extend([(i * 17) as u8, (255 - i * 3) as u8, (i % 3) as u8 * 100, 255]);
        }
        let image = Image::from_rgba8(4, 4, rgba);
        let small = image.downsample(2);
        assert_eq!((small.width(), small.height()), (2, 2));
        // Top-left block: pixels 0, 1, 4, 5 → red (0 + 17 + 68 + 85) / 4 = 42.5 → 43.
        assert_eq!(small.pixel(0, 0)[0], 43);
        assert_eq!(image.downsample(1), image);
    }
}
