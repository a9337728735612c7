//! Texture sampling as OpenGL does it, for the CPU renderer, on the texels
//! laid out by `shadelab_render::texture` (re-exported here): the layout and
//! mip chain both renderers share, sampled by the [`Sample`] methods.
//!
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
//! The sampler states other than glman's are tested against OpenGL's
//! formulas, so the sampler is the whole of OpenGL's.

use glam::{Vec3, Vec4};
use shadelab_scene::TextureKind;

pub use shadelab_render::texture::{Filter, MipLevel, Sampled, SamplerState, Texel, Wrap, mip_chain};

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

/// Sampling a [`Sampled`] texture as OpenGL samples it (module docs).
pub trait Sample {
    /// The level of detail λ for coordinate derivatives `dx`, `dy` (per
    /// pixel right and up; in texture coordinates, s t r), before clamping
    /// (module docs).
    fn lod(&self, dx: Vec3, dy: Vec3) -> f32;
    /// The filtered texel at coordinate `stp` (1D reads s, 2D s t, 3D all
    /// three) and level of detail `lod`, as floats (in [0, 1] for bytes).
    fn sample(&self, state: &SamplerState, stp: Vec3, lod: f32) -> Vec4;
    /// A cube map's filtered texel in direction `r` (OpenGL 2.1 Table 3.21).
    fn sample_cube(&self, state: &SamplerState, r: Vec3, lod: f32) -> Vec4;
    /// The level of detail of a cube map sampled in direction `r` whose
    /// changes one pixel right and up are `dx` and `dy`: [`Sample::lod`]
    /// of the face coordinates' changes, on `r`'s face (OpenGL 4.6
    /// §8.13.4: the derivatives of s and t after the face is chosen).
    fn cube_lod(&self, r: Vec3, dx: Vec3, dy: Vec3) -> f32;
}

impl<T: Texel> Sample for Sampled<T> {
    fn lod(&self, dx: Vec3, dy: Vec3) -> f32 {
        let (w, h, d) = self.size();
        let scale = match self.kind {
            TextureKind::D1 => Vec3::new(w as f32, 0.0, 0.0),
            TextureKind::D2 | TextureKind::Cube => Vec3::new(w as f32, h as f32, 0.0),
            TextureKind::D3 => Vec3::new(w as f32, h as f32, d as f32),
        };
        let rho = (dx * scale).length().max((dy * scale).length());
        rho.log2()
    }

    fn sample(&self, state: &SamplerState, stp: Vec3, lod: f32) -> Vec4 {
        sample_layer(self, 0, state, stp, lod)
    }

    fn sample_cube(&self, state: &SamplerState, r: Vec3, lod: f32) -> Vec4 {
        let face = cube_face(r);
        let st = cube_st(face, r);
        sample_layer(self, face, &SamplerState { wrap: Wrap::ClampToEdge, ..*state }, st, lod)
    }

    fn cube_lod(&self, r: Vec3, dx: Vec3, dy: Vec3) -> f32 {
        let face = cube_face(r);
        let st = cube_st(face, r);
        self.lod(cube_st(face, r + dx) - st, cube_st(face, r + dy) - st)
    }
}

/// Level of detail `lod` of layer `layer` filtered at `stp` (module docs).
fn sample_layer<T: Texel>(texture: &Sampled<T>, layer: usize, state: &SamplerState, stp: Vec3, lod: f32) -> Vec4 {
    let levels = &texture.layers[layer];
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
    use shadelab_render::Target;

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
