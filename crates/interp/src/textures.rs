//! What a stage reads of textures: [`Textures`], the interface the caller
//! implements (a sample, a texel fetch, a size, a level count), what a
//! sample asks for ([`Sample`], [`Level`]), and [`NoTextures`].

use naga::ImageDimension;

use crate::Error;

/// What a texture sample asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// The texture's binding.
    pub texture: naga::ResourceBinding,
    /// The sampler's binding.
    pub sampler: naga::ResourceBinding,
    /// The texture's dimension.
    pub dim: ImageDimension,
    /// The coordinates (s, t, p as the dimension has them; a cube map's
    /// direction).
    pub coordinate: [f32; 3],
    /// The level of detail.
    pub level: Level,
}

/// How a sample picks its mipmap level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Level {
    /// This level of detail (`textureLod`; 0 for the base level).
    Lod(f32),
    /// From the coordinates' screen-space derivatives, plus `bias`
    /// (`texture`, `textureGrad`).
    Gradient {
        /// The coordinates' change one pixel to the right.
        dx: [f32; 3],
        /// Their change one pixel down (wgpu's y).
        dy: [f32; 3],
        /// Added to the level of detail (`texture(s, p, bias)`).
        bias: f32,
    },
}

/// The textures an invocation reads, by binding.
pub trait Textures {
    /// The filtered texel of a sample, RGBA.
    fn sample(&self, sample: &Sample) -> Result<[f32; 4], Error>;
    /// The texel at integer coordinates of mipmap `level` (`texelFetch`).
    fn fetch(&self, texture: &naga::ResourceBinding, coordinate: [i32; 3], level: i32) -> Result<[f32; 4], Error>;
    /// The size of mipmap `level` (`textureSize`).
    fn size(&self, texture: &naga::ResourceBinding, level: u32) -> Result<[u32; 3], Error>;
    /// How many mipmap levels the texture has (`textureQueryLevels`).
    fn levels(&self, texture: &naga::ResourceBinding) -> Result<u32, Error>;
}

/// No textures: every access is an error.
pub struct NoTextures;

impl Textures for NoTextures {
    fn sample(&self, _: &Sample) -> Result<[f32; 4], Error> {
        Err(Error::binding("the stage samples a texture, but none is bound"))
    }
    fn fetch(&self, _: &naga::ResourceBinding, _: [i32; 3], _: i32) -> Result<[f32; 4], Error> {
        Err(Error::binding("the stage reads a texture, but none is bound"))
    }
    fn size(&self, _: &naga::ResourceBinding, _: u32) -> Result<[u32; 3], Error> {
        Err(Error::binding("the stage asks a texture's size, but none is bound"))
    }
    fn levels(&self, _: &naga::ResourceBinding) -> Result<u32, Error> {
        Err(Error::binding("the stage asks a texture's levels, but none is bound"))
    }
}
