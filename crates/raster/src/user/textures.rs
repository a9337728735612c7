//! The textures of a draw of the user's GLSL sampled on the CPU for the
//! interpreter ([`CpuTextures`]); which texture each sampler reads is
//! glman's rule, in `shadelab_render::units`.

use glam::Vec3;
use shadelab_interp::{Error, Level, Sample, Textures};

use crate::texture::{Sample as _, Sampled, SamplerState, Texel};

/// One bound texture: its binding in the module, its texels and how it
/// is sampled.
pub struct Bound<'a> {
    /// The texture's binding (group 0).
    pub binding: u32,
    /// The texels, laid out for sampling.
    pub texels: Texels<'a>,
    /// Filters and wrap.
    pub state: SamplerState,
}

/// A texture's texels: bytes, or a raw texture's floats (sampled
/// unclamped, as the GPU renderer uploads them for the user's GLSL).
#[derive(Clone, Copy)]
pub enum Texels<'a> {
    /// RGBA8.
    Bytes(&'a Sampled),
    /// Floats.
    Floats(&'a Sampled<f32>),
}

impl Texels<'_> {
    /// Mip levels (of the first layer): their sizes.
    pub fn sizes(&self) -> Vec<[u32; 3]> {
        match self {
            Texels::Bytes(t) => t.layers[0].iter().map(|(w, h, d, _)| [*w, *h, *d]).collect(),
            Texels::Floats(t) => t.layers[0].iter().map(|(w, h, d, _)| [*w, *h, *d]).collect(),
        }
    }
}

/// The textures of one draw of the user's GLSL, sampled as the built-in
/// programs sample theirs (`crate::texture`: the same filtering, mipmaps
/// and level of detail).
pub struct CpuTextures<'a> {
    /// Each sampler's texture.
    pub bound: Vec<Bound<'a>>,
}

impl CpuTextures<'_> {
    fn find(&self, texture: &naga::ResourceBinding) -> Result<&Bound<'_>, Error> {
        self.bound
            .iter()
            .find(|b| b.binding == texture.binding)
            .ok_or_else(|| Error::binding(format!("no texture at binding {}", texture.binding)))
    }
}

impl Textures for CpuTextures<'_> {
    fn sample(&self, sample: &Sample) -> Result<[f32; 4], Error> {
        let bound = self.find(&sample.texture)?;
        Ok(match bound.texels {
            Texels::Bytes(t) => sample_from(t, &bound.state, sample),
            Texels::Floats(t) => sample_from(t, &bound.state, sample),
        })
    }

    fn fetch(&self, texture: &naga::ResourceBinding, c: [i32; 3], level: i32) -> Result<[f32; 4], Error> {
        Ok(match self.find(texture)?.texels {
            Texels::Bytes(t) => fetch_from(t, c, level),
            Texels::Floats(t) => fetch_from(t, c, level),
        })
    }

    fn size(&self, texture: &naga::ResourceBinding, level: u32) -> Result<[u32; 3], Error> {
        Ok(self.find(texture)?.texels.sizes().get(level as usize).copied().unwrap_or([0; 3]))
    }

    fn levels(&self, texture: &naga::ResourceBinding) -> Result<u32, Error> {
        Ok(self.find(texture)?.texels.sizes().len() as u32)
    }
}

/// `texture(…)` on `texels` sampled with `state`.
fn sample_from<T: Texel>(texels: &Sampled<T>, state: &SamplerState, sample: &Sample) -> [f32; 4] {
    let at = Vec3::from(sample.coordinate);
    let cube = sample.dim == naga::ImageDimension::Cube;
    let lod = match sample.level {
        Level::Lod(lod) => lod,
        Level::Gradient { dx, dy, bias } if cube => texels.cube_lod(at, Vec3::from(dx), Vec3::from(dy)) + bias,
        Level::Gradient { dx, dy, bias } => texels.lod(Vec3::from(dx), Vec3::from(dy)) + bias,
    };
    let texel = match cube {
        true => texels.sample_cube(state, at, lod),
        false => texels.sample(state, at, lod),
    };
    texel.to_array()
}

/// `texelFetch`: the texel at `c` of mip `level`; out of range reads
/// zeros, as robust buffer access gives them.
fn fetch_from<T: Texel>(texels: &Sampled<T>, c: [i32; 3], level: i32) -> [f32; 4] {
    let Some((w, h, d, texels)) = usize::try_from(level).ok().and_then(|l| texels.layers[0].get(l)) else {
        return [0.0; 4];
    };
    let inside = |v: i32, n: u32| v >= 0 && (v as u32) < n;
    if !(inside(c[0], *w) && inside(c[1], *h) && inside(c[2], *d)) {
        return [0.0; 4];
    }
    let i = (((c[2] as u32 * h + c[1] as u32) * w + c[0] as u32) * 4) as usize;
    let texel = glam::Vec4::from_array([0, 1, 2, 3].map(|k| texels[i + k].float()));
    T::normalized(texel).to_array()
}
