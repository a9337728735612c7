//! glman's built-in noise textures: `Noise2` (2D, texture unit 2) and
//! `Noise3` (3D, unit 3), generated once per size and cached.
//!
//! # What glman gives, and what this builds
//!
//! Graphics Shaders (p. 252) describes glman's 3D noise texture: its four
//! channels are four octaves of noise, each twice the frequency and half the
//! amplitude of the one before, each centred on 0.5, so a shader sums
//! `texture(Noise3, p)` over the channels (or picks one) for turbulence. The
//! construction follows the one glman's noise texture descends from (Rost's
//! *OpenGL Shading Language*, "make3DNoiseTexture"): periodic gradient
//! (Perlin) noise whose lattice repeats exactly once across the texture, so
//! the texture tiles seamlessly under `GL_REPEAT`.
//!
//! - Octave k (k = 0…3, channel r g b a) has `4·2^k` lattice cells across
//!   the texture (Rost's base frequency 4); the channel is
//!   `127/255 + amplitude_k · noise`, clamped to [0, 1] and stored as 8-bit
//!   unsigned (glman's `GL_RGBA8`).
//! - The amplitudes match glman's own texture statistically: measured from
//!   the noise files glman caches beside GLIB files (131 identical copies of
//!   its 64³ texture), each channel of glman's is centred on byte 127 and
//!   has the standard deviation [`AMPLITUDE_3D`] and [`AMPLITUDE_2D`] name;
//!   the amplitudes here give the same deviations (within 1 %) and about
//!   the same range (3D r: 0.28…0.69 here, 0.29…0.67 in glman's). The
//!   manual's nominal table (amplitude 0.5, halving) is twice as noisy as
//!   what glman makes, and shaders tuned in glman are tuned to its texture.
//! - Texel i samples the lattice at `i·cells / size`, without an offset, as
//!   glman's does: every lattice point's texel is exactly 127, where
//!   gradient noise is 0.
//! - Gradients come from a fixed integer hash of the wrapped lattice point
//!   and the octave, so every run (and the CPU and GPU renderers) sees the
//!   same texture.
//!
//! glman makes both at 64 by default (64³ and 64², its cache files show):
//! [`DEFAULT_NOISE3_SIZE`] and [`DEFAULT_NOISE2_SIZE`]; `Noise3D n` /
//! `Noise2D n` change them.
//!
//! This lives in `shadelab-scene`, not in a renderer: the noise is scene
//! data (like an image a `Texture2D` line loads), pure computation with no
//! device, and both renderers (the GPU one today, the CPU one when it
//! samples textures) must read the same texels.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// `Noise3`'s size per side when the file has no `Noise3D` (64³ texels, 1 MiB).
pub const DEFAULT_NOISE3_SIZE: u32 = 64;
/// `Noise2`'s size per side when the file has no `Noise2D`.
pub const DEFAULT_NOISE2_SIZE: u32 = 64;
/// The largest `Noise3D n` (256³ texels, 64 MiB).
pub const MAX_NOISE3_SIZE: u32 = 256;
/// The largest `Noise2D n`.
pub const MAX_NOISE2_SIZE: u32 = 4096;
/// The texture unit of `Noise2`.
pub const NOISE2_UNIT: u32 = 2;
/// The texture unit of `Noise3`.
pub const NOISE3_UNIT: u32 = 3;
/// The uniform name of the 2D noise texture.
pub const NOISE2_UNIFORM: &str = "Noise2";
/// The uniform name of the 3D noise texture.
pub const NOISE3_UNIFORM: &str = "Noise3";
/// Octaves, one per channel.
pub const OCTAVES: usize = 4;
/// Lattice cells across the texture in octave 0.
pub const BASE_CELLS: u32 = 4;
/// Every channel's centre, glman's byte 127 (its value at the lattice points).
pub const CENTRE: f32 = 127.0 / 255.0;
/// Each octave's (channel's) amplitude in `Noise3`: the gradient noise
/// scaled so that each channel's standard deviation is glman's (its cached
/// 64³ texture: 0.066, 0.032, 0.017, 0.008).
pub const AMPLITUDE_3D: [f32; OCTAVES] = [0.2427, 0.1170, 0.0629, 0.0301];
/// The same for `Noise2` (glman's 64²: 0.074, 0.024, 0.014, 0.007).
pub const AMPLITUDE_2D: [f32; OCTAVES] = [0.2398, 0.0753, 0.0449, 0.0228];

/// A generated noise texture: `size` texels per side, `dimensions` sides
/// (2 or 3), RGBA8, x fastest, then y, then z.
#[derive(Clone, PartialEq, Eq)]
pub struct NoiseTexture {
    /// Texels per side.
    pub size: u32,
    /// 2 (`Noise2`) or 3 (`Noise3`).
    pub dimensions: u32,
    /// The texels, 4 bytes each.
    pub rgba: Vec<u8>,
}

impl std::fmt::Debug for NoiseTexture {
    /// The size, not the texels.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "NoiseTexture({}^{}, {} bytes)", self.size, self.dimensions, self.rgba.len())
    }
}

impl NoiseTexture {
    /// Channel `c` of texel (x, y, z) in [0, 1] (z is 0 for 2D); indices wrap.
    pub fn get(&self, x: u32, y: u32, z: u32, c: usize) -> f32 {
        let n = self.size as usize;
        let (x, y, z) = (x as usize % n, y as usize % n, z as usize % n);
        let i = if self.dimensions == 2 { y * n + x } else { (z * n + y) * n + x };
        f32::from(self.rgba[4 * i + c.min(3)]) / 255.0
    }
}

/// The `Noise3` texture of `size`³ texels, generated on first use and
/// shared after (a size of 0 is taken as 1).
pub fn noise3(size: u32) -> Arc<NoiseTexture> {
    cached(3, size.max(1))
}

/// The `Noise2` texture of `size`² texels, generated on first use and shared after.
pub fn noise2(size: u32) -> Arc<NoiseTexture> {
    cached(2, size.max(1))
}

/// Generated textures by (dimensions, size).
type Cache = Mutex<HashMap<(u32, u32), Arc<NoiseTexture>>>;

fn cached(dimensions: u32, size: u32) -> Arc<NoiseTexture> {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    // A poisoned lock only means another thread panicked mid-insert; the map
    // itself is still valid.
    let mut map = cache.lock().unwrap_or_else(|e| e.into_inner());
    map.entry((dimensions, size)).or_insert_with(|| Arc::new(generate(dimensions, size))).clone()
}

/// Builds the texture (uncached).
fn generate(dimensions: u32, size: u32) -> NoiseTexture {
    let n = size as usize;
    let depth = if dimensions == 2 { 1 } else { n };
    let mut rgba = vec![0u8; n * n * depth * 4];
    let coordinate = |i: usize, cells: u32| i as f32 * cells as f32 / size as f32;
    let amplitudes = if dimensions == 2 { AMPLITUDE_2D } else { AMPLITUDE_3D };
    for z in 0..depth {
        for y in 0..n {
            for x in 0..n {
                let texel = 4 * ((z * n + y) * n + x);
                for octave in 0..OCTAVES {
                    let cells = BASE_CELLS << octave;
                    let amplitude = amplitudes[octave];
                    let (px, py) = (coordinate(x, cells), coordinate(y, cells));
                    let value = if dimensions == 2 {
                        gradient_noise2(px, py, cells, octave as u32)
                    } else {
                        gradient_noise3(px, py, coordinate(z, cells), cells, octave as u32)
                    };
                    let v = (CENTRE + amplitude * value).clamp(0.0, 1.0);
                    rgba[texel + octave] = (v * 255.0).round() as u8;
                }
            }
        }
    }
    NoiseTexture { size, dimensions, rgba }
}

/// A 32-bit integer hash (lowbias32, by Chris Wellons) of a lattice point.
fn hash(mut h: u32) -> u32 {
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    h
}

fn lattice_hash(x: i64, y: i64, z: i64, period: u32, octave: u32) -> u32 {
    let p = i64::from(period);
    let wrap = |v: i64| v.rem_euclid(p) as u32;
    hash(wrap(x) ^ hash(wrap(y) ^ hash(wrap(z) ^ hash(octave.wrapping_mul(0x9e37_79b9)))))
}

/// Perlin's quintic fade, 6t⁵ − 15t⁴ + 10t³.
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

/// The twelve cube-edge gradients of Perlin's improved noise.
const GRADIENTS3: [[f32; 3]; 12] = [
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, -1.0, 1.0],
    [0.0, 1.0, -1.0],
    [0.0, -1.0, -1.0],
];

/// Gradient noise at p with a lattice of period `period` cells in x, y, z;
/// values lie in about [−1, 1].
fn gradient_noise3(x: f32, y: f32, z: f32, period: u32, octave: u32) -> f32 {
    let (x0, y0, z0) = (x.floor(), y.floor(), z.floor());
    let (fx, fy, fz) = (x - x0, y - y0, z - z0);
    let (ix, iy, iz) = (x0 as i64, y0 as i64, z0 as i64);
    let corner = |dx: i64, dy: i64, dz: i64| {
        let g = GRADIENTS3[(lattice_hash(ix + dx, iy + dy, iz + dz, period, octave) % 12) as usize];
        g[0] * (fx - dx as f32) + g[1] * (fy - dy as f32) + g[2] * (fz - dz as f32)
    };
    let (u, v, w) = (fade(fx), fade(fy), fade(fz));
    let x00 = lerp(corner(0, 0, 0), corner(1, 0, 0), u);
    let x10 = lerp(corner(0, 1, 0), corner(1, 1, 0), u);
    let x01 = lerp(corner(0, 0, 1), corner(1, 0, 1), u);
    let x11 = lerp(corner(0, 1, 1), corner(1, 1, 1), u);
    lerp(lerp(x00, x10, v), lerp(x01, x11, v), w)
}

/// Gradient noise in 2D (eight unit gradients), period `period` cells;
/// values lie in about [−1, 1].
fn gradient_noise2(x: f32, y: f32, period: u32, octave: u32) -> f32 {
    const S: f32 = std::f32::consts::FRAC_1_SQRT_2;
    const GRADIENTS2: [[f32; 2]; 8] =
        [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0], [S, S], [-S, S], [S, -S], [-S, -S]];
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let (ix, iy) = (x0 as i64, y0 as i64);
    let corner = |dx: i64, dy: i64| {
        let g = GRADIENTS2[(lattice_hash(ix + dx, iy + dy, 0, period, octave) % 8) as usize];
        // Scaled by √2 so 2D values span about the same range as 3D ones.
        std::f32::consts::SQRT_2 * (g[0] * (fx - dx as f32) + g[1] * (fy - dy as f32))
    };
    let (u, v) = (fade(fx), fade(fy));
    lerp(lerp(corner(0, 0), corner(1, 0), u), lerp(corner(0, 1), corner(1, 1), u), v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lattice_wraps_with_its_period() {
        for (x, y, z) in [(0.3, 1.7, 2.2), (3.9, 0.1, 0.5)] {
            let a = gradient_noise3(x, y, z, 4, 0);
            let b = gradient_noise3(x + 4.0, y - 4.0, z + 8.0, 4, 0);
            assert!((a - b).abs() < 1e-5, "{a} {b}");
            let a = gradient_noise2(x, y, 8, 1);
            let b = gradient_noise2(x - 8.0, y + 16.0, 8, 1);
            assert!((a - b).abs() < 1e-5, "{a} {b}");
        }
    }

    #[test]
    fn the_cache_shares_one_texture_per_size() {
        assert!(Arc::ptr_eq(&noise3(8), &noise3(8)));
        assert!(!Arc::ptr_eq(&noise3(8), &noise2(8)));
        assert_eq!(noise2(8).rgba.len(), 8 * 8 * 4);
        assert_eq!(noise3(8).rgba.len(), 8 * 8 * 8 * 4);
    }
}
