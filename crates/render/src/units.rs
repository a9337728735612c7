//! Which texture each sampler uniform of the user's GLSL reads: glman's
//! rules, the same on both renderers.
//!
//! A sampler uniform holds a texture unit, which the `Program` line gives as
//! an integer (`uTexUnit 6`, glman's `glUniform1i`). A sampler the line does
//! not set reads unit 0 (every uniform starts at 0, OpenGL 2.1 §2.15.3),
//! except glman's own `Noise2` and `Noise3`, which glman sets to units 2 and
//! 3 ([`unit_of`]). Unit 2 holds the 2D noise texture and unit 3 the 3D one
//! ([`shadelab_scene::noise`]); any other unit holds what the file's
//! `Texture2D unit …`, `Texture3D unit file` or `CubeMap unit …` line
//! loaded, of the sampler's dimension ([`texture_kind_of`]); a unit that
//! holds nothing of it reads black. A draw may not read the texture it
//! draws into ([`sampler_unit`]).

use shadelab_glsl::{Sampler, SamplerKind};
use shadelab_scene::noise::{NOISE2_UNIFORM, NOISE2_UNIT, NOISE3_UNIFORM, NOISE3_UNIT};
use shadelab_scene::{Object, Program, Scene, TextureKind, UniformValue};

use crate::RenderError;

/// The texture unit a sampler reads, by glman's rules (module docs).
pub fn unit_of(program: &Program, sampler: &Sampler) -> Result<u32, String> {
    let default = match sampler.name.as_str() {
        NOISE2_UNIFORM => NOISE2_UNIT,
        NOISE3_UNIFORM => NOISE3_UNIT,
        _ => 0,
    };
    match program.uniform(&sampler.name) {
        None => Ok(default),
        Some(UniformValue::Int(u)) if *u >= 0 => Ok(*u as u32),
        Some(UniformValue::Float(f)) if *f >= 0.0 && f.fract() == 0.0 && *f < 1e6 => Ok(*f as u32),
        Some(other) => Err(format!(
            "sampler uniform `{}` takes a texture unit, a whole number ≥ 0 (`{} 6`), not {other}",
            sampler.name, sampler.name
        )),
    }
}

/// The kind of texture a sampler of `kind` reads.
pub fn texture_kind_of(kind: SamplerKind) -> TextureKind {
    match kind {
        SamplerKind::D1 => TextureKind::D1,
        SamplerKind::D2 => TextureKind::D2,
        SamplerKind::D3 => TextureKind::D3,
        SamplerKind::Cube => TextureKind::Cube,
    }
}

/// The unit `sampler` of scene program `program` reads when it draws
/// `object`, and the scene texture of its kind there (`None`: glman's noise
/// or black). An error at the sampler's uniform when the line gives no unit,
/// or when the unit holds the texture this draw renders into.
pub fn sampler_unit(
    scene: &Scene,
    object: &Object,
    program: &Program,
    sampler: &Sampler,
) -> Result<(u32, Option<usize>), RenderError> {
    let fail = |message: String| RenderError::at_uniform(scene, program, &sampler.name, message);
    let unit = unit_of(program, sampler).map_err(fail)?;
    let reads = scene.bound(object, unit, texture_kind_of(sampler.kind)).map(|(i, _)| i);
    if object.target.is_some() && object.target == reads {
        return Err(fail(format!(
            "sampler `{}` reads texture unit {unit}, which this shape is drawn into (RenderToTexture {unit}): \
             a texture cannot be read while it is drawn into",
            sampler.name
        )));
    }
    Ok((unit, reads))
}
