//! [`RenderOptions`] and their one check, [`resolve`]: the image size and
//! supersampling both renderers draw at.

use glam::UVec2;
use shadelab_scene::Scene;

use crate::RenderError;

/// The largest image, per side, before supersampling.
pub const MAX_SIZE: u32 = 8192;
/// The most samples per pixel.
pub const MAX_SAMPLES: u32 = 16;
/// The most pixels drawn (the image times the samples' grid): 16384², 2 GiB
/// of colour and depth on the CPU, a quarter of an 8192² image at 16
/// samples, which no machine this runs on would hold.
pub const MAX_PIXELS: u64 = 16384 * 16384;

/// How to render a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Image size; `None` takes the scene's `WindowSize`.
    pub size: Option<UVec2>,
    /// Samples per pixel on an ordered grid: 1, 4, 9 or 16.
    pub samples: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions { size: None, samples: 1 }
    }
}

/// The image size (before supersampling) and the supersampling factor per
/// side that `options` ask of `scene`, checked: each side 1 to
/// [`MAX_SIZE`], 1, 4, 9 or 16 samples (an n×n ordered grid), and at most
/// [`MAX_PIXELS`] drawn.
pub fn resolve(scene: &Scene, options: &RenderOptions) -> Result<(UVec2, u32), RenderError> {
    let size = options.size.unwrap_or(scene.window_size);
    if size.x == 0 || size.y == 0 || size.x > MAX_SIZE || size.y > MAX_SIZE {
        return Err(RenderError::Size(size.x, size.y));
    }
    let factor = match options.samples {
        1 => 1,
        4 => 2,
        9 => 3,
        16 => 4,
        n => return Err(RenderError::Samples(n)),
    };
    let drawn = u64::from(size.x * factor) * u64::from(size.y * factor);
    if drawn > MAX_PIXELS {
        return Err(RenderError::TooManyPixels { width: size.x, height: size.y, samples: options.samples });
    }
    Ok((size, factor))
}
