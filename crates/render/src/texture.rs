//! How a scene's texels are laid out for sampling: the one place both
//! renderers take it from (the CPU samples these levels, the GPU uploads
//! them as they are), and the sampler state glman gives every texture.
//!
//! - Layout: a 2D image's (and each cube face's) rows go bottom row first,
//!   as glman hands a BMP's rows to `glTexImage2D`, so t = 0 is the image's
//!   bottom edge; a raw 1D/3D file's texels as the file stores them.
//! - Mipmaps ([`mip_chain`]): each level the rounded average of 2×2(×2)
//!   blocks of the one before, as `gluBuild2DMipmaps` builds them. A 1D
//!   texture has one level (WebGPU's 1D textures cannot have more).
//!
//! glman samples every texture `GL_LINEAR_MIPMAP_LINEAR` / `GL_LINEAR` /
//! `GL_REPEAT` ([`SamplerState::GLMAN`]); the other states exist so the
//! sampler is the whole of OpenGL's.

use glam::Vec4;
use shadelab_scene::{Texture, TextureKind};

use crate::Target;

/// How texels are filtered (`GL_NEAREST`, `GL_LINEAR`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filter {
    /// The texel the coordinate falls in.
    Nearest,
    /// The 2ⁿ nearest texels, weighted by distance.
    Linear,
}

/// What happens outside [0, 1] (`GL_TEXTURE_WRAP_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wrap {
    /// `GL_REPEAT`.
    Repeat,
    /// `GL_CLAMP_TO_EDGE`.
    ClampToEdge,
    /// `GL_MIRRORED_REPEAT`.
    MirroredRepeat,
}

/// A sampler's state: filters and wrap mode (one for every axis).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SamplerState {
    /// `GL_TEXTURE_MAG_FILTER`.
    pub mag: Filter,
    /// The within-level part of `GL_TEXTURE_MIN_FILTER`.
    pub min: Filter,
    /// Between levels: `None` is no mipmapping (`GL_NEAREST`/`GL_LINEAR`),
    /// else `*_MIPMAP_NEAREST` or `*_MIPMAP_LINEAR`.
    pub mipmap: Option<Filter>,
    /// `GL_TEXTURE_WRAP_S/T/R`.
    pub wrap: Wrap,
}

impl SamplerState {
    /// glman's: `GL_LINEAR_MIPMAP_LINEAR`, `GL_LINEAR`, `GL_REPEAT`.
    pub const GLMAN: SamplerState =
        SamplerState { mag: Filter::Linear, min: Filter::Linear, mipmap: Some(Filter::Linear), wrap: Wrap::Repeat };

    /// glman's state for `texture`: [`SamplerState::GLMAN`], clamped to the
    /// edge (`GL_CLAMP_TO_EDGE`) for a texture loaded after `Clamp`.
    pub fn of(texture: &Texture) -> SamplerState {
        let wrap = if texture.clamp { Wrap::ClampToEdge } else { Wrap::Repeat };
        SamplerState { wrap, ..SamplerState::GLMAN }
    }
}

/// One mip level: width, height, depth and its RGBA texels (x fastest),
/// bytes (RGBA8) or, for a raw texture of floats, `f32`.
pub type MipLevel<T = u8> = (u32, u32, u32, Vec<T>);

/// A texel component: a byte (RGBA8) or a float (a raw float texture).
pub trait Texel: Copy + Default {
    /// The mean of components summing to `sum` over `count` texels: a byte
    /// rounds to nearest, a float is as it is.
    fn mean(sum: f64, count: u32) -> Self;
    /// The component as a number.
    fn value(self) -> f64;
    /// The component as a float, before [`Texel::normalized`].
    fn float(self) -> f32;
    /// A weighted sum of components as the colour it reads as: bytes over
    /// 255 (UNORM), floats as they are.
    fn normalized(sum: Vec4) -> Vec4;
}

impl Texel for u8 {
    fn mean(sum: f64, count: u32) -> u8 {
        ((sum as u32 + count / 2) / count) as u8
    }
    fn value(self) -> f64 {
        f64::from(self)
    }
    fn float(self) -> f32 {
        f32::from(self)
    }
    fn normalized(sum: Vec4) -> Vec4 {
        sum / 255.0
    }
}

impl Texel for f32 {
    fn mean(sum: f64, count: u32) -> f32 {
        (sum / f64::from(count)) as f32
    }
    fn value(self) -> f64 {
        f64::from(self)
    }
    fn float(self) -> f32 {
        self
    }
    fn normalized(sum: Vec4) -> Vec4 {
        sum
    }
}

/// The mip chain of an RGBA image `w × h × d`: level 0 as given, then
/// each level the average of 2×2×2 blocks of the one before (a side of 1
/// stays 1; bytes round to nearest), down to 1×1×1.
pub fn mip_chain<T: Texel>(width: u32, height: u32, depth: u32, rgba: &[T]) -> Vec<MipLevel<T>> {
    let mut levels = vec![(width, height, depth, rgba.to_vec())];
    loop {
        let (w, h, d, ref src) = *levels.last().expect("level 0");
        if w == 1 && h == 1 && d == 1 {
            break;
        }
        let (nw, nh, nd) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
        let mut dst = vec![T::default(); (nw * nh * nd * 4) as usize];
        let at = |x: u32, y: u32, z: u32, c: usize| src[(((z * h + y) * w + x) * 4) as usize + c].value();
        let span = |n: u32, i: u32| if n > 1 { 2 * i..2 * i + 2 } else { 0..1 };
        for z in 0..nd {
            for y in 0..nh {
                for x in 0..nw {
                    let count = span(w, x).len() * span(h, y).len() * span(d, z).len();
                    for c in 0..4 {
                        let mut sum = 0.0;
                        for sz in span(d, z) {
                            for sy in span(h, y) {
                                for sx in span(w, x) {
                                    sum += at(sx, sy, sz, c);
                                }
                            }
                        }
                        dst[(((z * nh + y) * nw + x) * 4) as usize + c] = T::mean(sum, count as u32);
                    }
                }
            }
        }
        levels.push((nw, nh, nd, dst));
    }
    levels
}

/// A texture ready to sample: its kind and, per layer (six for a cube map,
/// else one), the mip chain, of bytes (RGBA8, what the CPU samples) or of
/// a raw texture's floats (what the GPU uploads for the user's GLSL).
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled<T = u8> {
    /// What samples it.
    pub kind: TextureKind,
    /// Per layer, levels 0 … n.
    pub layers: Vec<Vec<MipLevel<T>>>,
}

impl<T: Texel> Sampled<T> {
    /// The texels laid out for sampling (module docs): `width × height ×
    /// depth` RGBA (six faces for a cube map), already bottom row first.
    pub fn new(kind: TextureKind, width: u32, height: u32, depth: u32, rgba: &[T]) -> Sampled<T> {
        let layers = match kind {
            TextureKind::D1 => vec![vec![(width, 1, 1, rgba.to_vec())]],
            TextureKind::Cube => {
                rgba.chunks_exact((width * height * 4) as usize).map(|f| mip_chain(width, height, 1, f)).collect()
            }
            TextureKind::D2 | TextureKind::D3 => vec![mip_chain(width, height, depth, rgba)],
        };
        Sampled { kind, layers }
    }

    /// Level 0's width, height and depth.
    pub fn size(&self) -> (u32, u32, u32) {
        let (w, h, d, _) = &self.layers[0][0];
        (*w, *h, *d)
    }
}

impl Sampled<f32> {
    /// A scene texture's float texels, unclamped, laid out for sampling as
    /// [`Sampled::from_scene`] lays out its bytes; `None` for a texture of
    /// bytes.
    pub fn floats_of(texture: &Texture) -> Option<Sampled<f32>> {
        let floats = texture.floats.as_ref()?;
        let (w, h, d) = (texture.width, texture.height, texture.depth);
        let texels = match texture.kind {
            TextureKind::D2 | TextureKind::Cube => bottom_up(floats, w, h),
            TextureKind::D1 | TextureKind::D3 => floats.to_vec(),
        };
        Some(Sampled::new(texture.kind, w, h, d, &texels))
    }
}

impl Sampled {
    /// A scene's texture, laid out for sampling (2D rows and cube faces
    /// turned bottom row first; an empty texture all zeros).
    pub fn from_scene(texture: &Texture) -> Sampled {
        let (w, h, d) = (texture.width, texture.height, texture.depth);
        let texels = match &texture.rgba {
            None => vec![0; (w * h * d * 4) as usize],
            Some(rgba) => match texture.kind {
                TextureKind::D2 | TextureKind::Cube => bottom_up(rgba, w, h),
                TextureKind::D1 | TextureKind::D3 => rgba.to_vec(),
            },
        };
        Sampled::new(texture.kind, w, h, d, &texels)
    }

    /// A rendered image as a 2D texture (one level, as a render target is
    /// sampled): the image's bottom row is t = 0, as OpenGL's framebuffer.
    pub fn from_target(target: &Target) -> Sampled {
        let (w, h) = (target.width(), target.height());
        let levels = vec![(w, h, 1, bottom_up(target.rgba8(), w, h))];
        Sampled { kind: TextureKind::D2, layers: vec![levels] }
    }
}

/// RGBA8 rows `w × h` (per slice), reordered bottom row first.
pub(crate) fn bottom_up<T: Copy>(rgba: &[T], w: u32, h: u32) -> Vec<T> {
    let row = w as usize * 4;
    rgba.chunks_exact(row * h as usize).flat_map(|f| f.chunks_exact(row).rev().flatten().copied()).collect()
}
