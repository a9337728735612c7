//! Texture sampling as OpenGL does it, for the CPU renderer — and the one
//! place that decides how a scene's texels are laid out for sampling, which
//! the GPU renderer uploads as they are here.
//!
//! - Layout: a 2D image's (and each cube face's) rows go bottom row first,
//!   as glman hands a BMP's rows to `glTexImage2D`, so t = 0 is the image's
//!   bottom edge; a raw 1D/3D file's texels as the file stores them.
//! - Mipmaps ([`mip_chain`]): each level the rounded average of 2×2(×2)
//!   blocks of the one before, as `gluBuild2DMipmaps` builds them. A 1D
//!   texture has one level (WebGPU's 1D textures cannot have more).
//! - Level of detail (OpenGL 2.1 §3.8.8, eq. 3.18–3.20):
//!   ρ = max(|∂(u,v,w)/∂x|, |∂(u,v,w)/∂y|) with u = s·width (and so on),
//!   λ = log2 ρ, clamped to the levels there are.
//! - Filtering: λ ≤ 0 magnifies (the magnification filter on level 0); else
//!   the minification filter, with `*_MIPMAP_LINEAR` blending levels ⌊λ⌋
//!   and ⌊λ⌋ + 1 by the fraction of λ (§3.8.8). `LINEAR` is eq. 3.23:
//!   u' = u − ½, the texels ⌊u'⌋ and ⌊u'⌋ + 1 weighted by the fraction.
//! - Wrap modes (§3.8.7): `REPEAT` takes coordinates modulo the size,
//!   `CLAMP_TO_EDGE` clamps to the edge texels, `MIRRORED_REPEAT` mirrors
//!   every other repeat.
//! - Cube maps (§3.8.6, Table 3.21): the major axis picks the face, which is
//!   sampled with `CLAMP_TO_EDGE`.
//!
//! glman samples every texture `GL_LINEAR_MIPMAP_LINEAR` / `GL_LINEAR` /
//! `GL_REPEAT` ([`SamplerState::GLMAN`]); the other states exist so the
//! sampler is the whole of OpenGL's, and are tested against its formulas.

use glam::{Vec3, Vec4};
use shadelab_scene::{Texture, TextureKind};

use crate::Target;

/// The cube face that direction `r` selects (the major axis, Table 3.21):
/// +X, −X, +Y, −Y, +Z, −Z.
fn cube_face(r: Vec3) -> usize {
    let a = r.abs();
    if a.x >= a.y && a.x >= a.z {
        if r.x >= 0.0 { 0 } else { 1 }
    } else if a.y >= a.z {
        if r.y >= 0.0 { 2 } else { 3 }
    } else if r.z >= 0.0 {
        4
    } else {
        5
    }
}

/// The (s, t, 0) of direction `r` on cube face `face` (Table 3.21:
/// s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2).
fn cube_st(face: usize, r: Vec3) -> Vec3 {
    let (sc, tc, ma) = match face {
        0 => (-r.z, -r.y, r.x),
        1 => (r.z, -r.y, -r.x),
        2 => (r.x, r.z, r.y),
        3 => (r.x, -r.z, -r.y),
        4 => (r.x, -r.y, r.z),
        _ => (-r.x, -r.y, -r.z),
    };
    Vec3::new((sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0, 0.0)
}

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

impl<T: Texel> Sampled<T> {
    /// The level of detail λ for coordinate derivatives `dx`, `dy` (per
    /// pixel right and up; in texture coordinates, s t r), before clamping
    /// (module docs).
    pub fn lod(&self, dx: Vec3, dy: Vec3) -> f32 {
        let (w, h, d) = self.size();
        let scale = match self.kind {
            TextureKind::D1 => Vec3::new(w as f32, 0.0, 0.0),
            TextureKind::D2 | TextureKind::Cube => Vec3::new(w as f32, h as f32, 0.0),
            TextureKind::D3 => Vec3::new(w as f32, h as f32, d as f32),
        };
        let rho = (dx * scale).length().max((dy * scale).length());
        rho.log2()
    }

    /// The filtered texel at coordinate `stp` (1D reads s, 2D s t, 3D all
    /// three) and level of detail `lod`, as floats (in [0, 1] for bytes).
    pub fn sample(&self, state: &SamplerState, stp: Vec3, lod: f32) -> Vec4 {
        self.sample_layer(0, state, stp, lod)
    }

    /// A cube map's filtered texel in direction `r` (OpenGL 2.1 Table 3.21).
    pub fn sample_cube(&self, state: &SamplerState, r: Vec3, lod: f32) -> Vec4 {
        let face = cube_face(r);
        let st = cube_st(face, r);
        self.sample_layer(face, &SamplerState { wrap: Wrap::ClampToEdge, ..*state }, st, lod)
    }

    /// The level of detail of a cube map sampled in direction `r` whose
    /// changes one pixel right and up are `dx` and `dy`: [`Sampled::lod`]
    /// of the face coordinates' changes, on `r`'s face (OpenGL 4.6
    /// §8.13.4: the derivatives of s and t after the face is chosen).
    pub fn cube_lod(&self, r: Vec3, dx: Vec3, dy: Vec3) -> f32 {
        let face = cube_face(r);
        let st = cube_st(face, r);
        self.lod(cube_st(face, r + dx) - st, cube_st(face, r + dy) - st)
    }

    fn sample_layer(&self, layer: usize, state: &SamplerState, stp: Vec3, lod: f32) -> Vec4 {
        let levels = &self.layers[layer];
        let last = (levels.len() - 1) as f32;
        // λ ≤ 0 magnifies (c = 0 for a LINEAR magnification filter, §3.8.8).
        if lod.is_nan() || lod <= 0.0 {
            return filter(&levels[0], state.mag, state.wrap, stp);
        }
        match state.mipmap {
            None => filter(&levels[0], state.min, state.wrap, stp),
            Some(Filter::Nearest) => {
                // The level nearest λ: ⌈λ + ½⌉ − 1, clamped (§3.8.8).
                let level = ((lod + 0.5).ceil() - 1.0).clamp(0.0, last) as usize;
                filter(&levels[level], state.min, state.wrap, stp)
            }
            Some(Filter::Linear) => {
                let lod = lod.min(last);
                let base = lod.floor();
                let lower = filter(&levels[base as usize], state.min, state.wrap, stp);
                if base == last {
                    return lower;
                }
                let upper = filter(&levels[base as usize + 1], state.min, state.wrap, stp);
                lower.lerp(upper, lod - base)
            }
        }
    }
}

/// RGBA8 rows `w × h` (per slice), reordered bottom row first.
fn bottom_up<T: Copy>(rgba: &[T], w: u32, h: u32) -> Vec<T> {
    let row = w as usize * 4;
    rgba.chunks_exact(row * h as usize).flat_map(|f| f.chunks_exact(row).rev().flatten().copied()).collect()
}

/// Texel index `i` on an axis of `n` texels under `wrap` (§3.8.7, §3.8.8).
#[inline]
fn wrap_index(i: i64, n: u32, wrap: Wrap) -> u32 {
    let n = i64::from(n);
    let j = match wrap {
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::ClampToEdge => i.clamp(0, n - 1),
        Wrap::MirroredRepeat => {
            let m = i.rem_euclid(2 * n);
            if m < n { m } else { 2 * n - 1 - m }
        }
    };
    j as u32
}

/// One level filtered at `stp`: the texels and weights along each axis the
/// level has (a side of 1 is one texel), combined.
fn filter<T: Texel>(level: &MipLevel<T>, filter: Filter, wrap: Wrap, stp: Vec3) -> Vec4 {
    let (w, h, d, texels) = level;
    let axis = |coord: f32, n: u32| -> [(u32, f32); 2] {
        if n == 1 {
            return [(0, 1.0), (0, 0.0)];
        }
        // A coordinate beyond ±2²⁴ texels has no fraction left; a NaN reads texel 0.
        let u = coord * n as f32;
        let u = if u.is_nan() { 0.0 } else { u.clamp(-16_777_216.0, 16_777_216.0) };
        match filter {
            Filter::Nearest => [(wrap_index(u.floor() as i64, n, wrap), 1.0), (0, 0.0)],
            Filter::Linear => {
                let u = u - 0.5;
                let i = u.floor();
                let a = u - i;
                let i = i as i64;
                [(wrap_index(i, n, wrap), 1.0 - a), (wrap_index(i + 1, n, wrap), a)]
            }
        }
    };
    let (xs, ys, zs) = (axis(stp.x, *w), axis(stp.y, *h), axis(stp.z, *d));
    let mut sum = Vec4::ZERO;
    for (z, wz) in zs {
        for (y, wy) in ys {
            for (x, wx) in xs {
                let weight = wx * wy * wz;
                if weight == 0.0 {
                    continue;
                }
                let i = (((z * h + y) * w + x) * 4) as usize;
                let c = &texels[i..i + 4];
                sum += Vec4::new(c[0].float(), c[1].float(), c[2].float(), c[3].float()) * weight;
            }
        }
    }
    T::normalized(sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2×2 texture, bottom row red, green; top row blue, white.
    fn checker() -> Sampled {
        let rgba = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];
        Sampled::new(TextureKind::D2, 2, 2, 1, &rgba)
    }

    const RED: Vec4 = Vec4::new(1.0, 0.0, 0.0, 1.0);
    const GREEN: Vec4 = Vec4::new(0.0, 1.0, 0.0, 1.0);
    const BLUE: Vec4 = Vec4::new(0.0, 0.0, 1.0, 1.0);

    #[test]
    fn mipmaps_average_blocks_down_to_one_texel() {
        let levels = &checker().layers[0];
        assert_eq!(levels.len(), 2);
        assert_eq!(levels[1].3, [128, 128, 128, 255]);
        // 4×1×2 goes 2×1×1, then 1×1×1.
        let levels = mip_chain(4, 1, 2, &[10; 32]);
        let sizes: Vec<_> = levels.iter().map(|l| (l.0, l.1, l.2)).collect();
        assert_eq!(sizes, [(4, 1, 2), (2, 1, 1), (1, 1, 1)]);
        assert_eq!(levels[2].3, [10; 4]);
    }

    #[test]
    fn texel_centres_give_the_texels_and_between_them_the_average() {
        let t = checker();
        let s = SamplerState::GLMAN;
        assert_eq!(t.sample(&s, Vec3::new(0.25, 0.25, 0.0), -1.0), RED);
        assert_eq!(t.sample(&s, Vec3::new(0.75, 0.25, 0.0), -1.0), GREEN);
        assert_eq!(t.sample(&s, Vec3::new(0.25, 0.75, 0.0), -1.0), BLUE);
        // Halfway between red and green: (½, 0.25) → (0.5, 0.5, 0, 1).
        assert_eq!(t.sample(&s, Vec3::new(0.5, 0.25, 0.0), -1.0), Vec4::new(0.5, 0.5, 0.0, 1.0));
        // At s = 0 the linear filter wraps: half red, half green (REPEAT) …
        assert_eq!(t.sample(&s, Vec3::new(0.0, 0.25, 0.0), -1.0), Vec4::new(0.5, 0.5, 0.0, 1.0));
        // … and clamps to red (CLAMP_TO_EDGE); 1.25 repeats to 0.25.
        let clamp = SamplerState { wrap: Wrap::ClampToEdge, ..s };
        assert_eq!(t.sample(&clamp, Vec3::new(0.0, 0.25, 0.0), -1.0), RED);
        assert_eq!(t.sample(&s, Vec3::new(1.25, 0.25, 0.0), -1.0), RED);
        // Mirrored: 1.25 reads 0.75's texel (green).
        let mirror = SamplerState { wrap: Wrap::MirroredRepeat, mag: Filter::Nearest, ..s };
        assert_eq!(t.sample(&mirror, Vec3::new(1.25, 0.25, 0.0), -1.0), GREEN);
        // Coordinates that are not numbers, or huge, still give a texel.
        for s_ in [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30] {
            let texel = t.sample(&s, Vec3::new(s_, 0.25, 0.0), f32::NAN);
            assert!(texel.is_finite(), "{s_}: {texel}");
        }
    }

    #[test]
    fn minification_blends_levels_by_the_fraction_of_lambda() {
        let t = checker();
        let s = SamplerState::GLMAN;
        // One texel per pixel: λ = log2(1 · 2) … here derivatives of ½ per pixel → ρ = 1, λ = 0.
        assert_eq!(t.lod(Vec3::new(0.5, 0.0, 0.0), Vec3::new(0.0, 0.25, 0.0)), 0.0);
        assert_eq!(t.lod(Vec3::new(1.0, 0.0, 0.0), Vec3::ZERO), 1.0);
        let grey = Vec4::new(128.0, 128.0, 128.0, 255.0) / 255.0;
        assert_eq!(t.sample(&s, Vec3::new(0.25, 0.25, 0.0), 1.0), grey);
        assert_eq!(t.sample(&s, Vec3::new(0.25, 0.25, 0.0), 5.0), grey);
        let half = t.sample(&s, Vec3::new(0.25, 0.25, 0.0), 0.5);
        assert!((half - (RED + grey) / 2.0).abs().max_element() < 1e-6, "{half}");
        // MIPMAP_NEAREST switches levels at λ = ½.
        let nearest = SamplerState { mipmap: Some(Filter::Nearest), ..s };
        assert_eq!(t.sample(&nearest, Vec3::new(0.25, 0.25, 0.0), 0.4), RED);
        assert_eq!(t.sample(&nearest, Vec3::new(0.25, 0.25, 0.0), 0.6), grey);
    }

    #[test]
    fn three_d_textures_filter_between_slices() {
        // 1×1×2: slice 0 black, slice 1 white.
        let t = Sampled::new(TextureKind::D3, 1, 1, 2, &[0, 0, 0, 255, 255, 255, 255, 255]);
        let s = SamplerState { wrap: Wrap::ClampToEdge, ..SamplerState::GLMAN };
        assert_eq!(t.sample(&s, Vec3::new(0.5, 0.5, 0.25), 0.0), Vec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(t.sample(&s, Vec3::new(0.5, 0.5, 0.5), 0.0), Vec4::new(0.5, 0.5, 0.5, 1.0));
        assert_eq!(t.sample(&s, Vec3::new(0.5, 0.5, 0.75), 0.0), Vec4::ONE);
    }

    #[test]
    fn a_cube_map_picks_the_face_of_the_major_axis() {
        // Six 1×1 faces, grey levels 10, 20, … 60 in +x −x +y −y +z −z order.
        let rgba: Vec<u8> = (1..=6).flat_map(|i| [i * 10, 0, 0, 255]).collect();
        let t = Sampled::new(TextureKind::Cube, 1, 1, 6, &rgba);
        let s = SamplerState::GLMAN;
        let dirs = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
        for (i, dir) in dirs.into_iter().enumerate() {
            let expect = ((i + 1) * 10) as f32 / 255.0;
            assert_eq!(t.sample_cube(&s, dir * 3.0 + Vec3::splat(0.1), 0.0).x, expect, "{dir}");
        }
    }

    #[test]
    fn a_rendered_image_is_sampled_bottom_row_first() {
        let mut target = Target::new(1, 2, Vec4::ZERO);
        target.buffers_mut().0[0] = [255, 0, 0, 255];
        let t = Sampled::from_target(&target);
        // Row 0 of the image is its top: t = 0.75.
        assert_eq!(t.sample(&SamplerState::GLMAN, Vec3::new(0.5, 0.75, 0.0), 0.0), RED);
        assert_eq!(t.sample(&SamplerState::GLMAN, Vec3::new(0.5, 0.25, 0.0), 0.0), Vec4::ZERO);
    }
}
