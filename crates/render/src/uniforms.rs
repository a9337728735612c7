//! The user uniform block (`ShadelabUniforms`, binding 1): the values of a
//! GLIB `Program` line packed at the std140 offsets the translator reflects.
//!
//! GLIB writes numbers without types, so a value is converted by the type the
//! shader declares, as glman does when it calls `glUniform*`: a slider
//! `uN <1 4 10>` feeds `uniform int uN` as 4 and `uniform float uN` as 4.0;
//! a float given to an `int` rounds to nearest; a `bool` is 0 or 1 (std140
//! stores bools as 4-byte ints); a colour `{r g b a}` feeds a `vec4` whole,
//! a `vec3` its rgb; an array fills components in order; a matrix takes its
//! numbers column by column (OpenGL's `glUniformMatrix*` with transpose
//! false). A uniform the file does not set is its initializer in the shader
//! (`uniform float uKa = 0.5;`), else 0, OpenGL's initial value of every
//! uniform (OpenGL 2.1 §2.15.3). A value of the wrong shape is an
//! error naming the uniform.

use shadelab_glsl::{Reflection, UniformField, UniformType};
use shadelab_scene::UniformValue;

/// Why a value does not fit its uniform.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("uniform `{name}` is declared `{ty}` in the shader, but the GLIB file gives it {given}")]
pub struct UniformMismatch {
    /// The uniform.
    pub name: String,
    /// Its declared type.
    pub ty: UniformType,
    /// What the file gives, in words.
    pub given: String,
}

/// The numbers a value supplies, in order.
fn numbers(value: &UniformValue) -> Vec<f32> {
    match value {
        UniformValue::Float(v) => vec![*v],
        UniformValue::Int(v) => vec![*v as f32],
        UniformValue::Bool(b) => vec![f32::from(u8::from(*b))],
        UniformValue::Array(a) => a.clone(),
        UniformValue::Color(c) => c.to_array().to_vec(),
    }
}

fn describe(value: &UniformValue) -> String {
    match value {
        UniformValue::Float(v) => format!("the number {v}"),
        UniformValue::Int(v) => format!("the integer {v}"),
        UniformValue::Bool(b) => format!("<{b}>"),
        UniformValue::Array(a) => format!("an array of {} numbers", a.len()),
        UniformValue::Color(_) => "a colour".to_string(),
    }
}

/// Converts `value` to the bytes of a `ty` in std140 (a `mat3`'s columns
/// padded to 16 bytes).
pub fn encode(name: &str, ty: UniformType, value: &UniformValue) -> Result<Vec<u8>, UniformMismatch> {
    let n = numbers(value);
    let mismatch = || UniformMismatch { name: name.to_string(), ty, given: describe(value) };
    let wanted = ty.components();
    // A scalar feeds one component; a colour may feed a vec3 (its rgb);
    // otherwise the count must match.
    let n: Vec<f32> = match (n.len(), wanted) {
        (a, b) if a == b => n,
        (4, 3) if matches!(value, UniformValue::Color(_)) => n[..3].to_vec(),
        (1, _) if wanted > 1 && !matches!(ty, UniformType::Mat3 | UniformType::Mat4) => vec![n[0]; wanted],
        _ => return Err(mismatch()),
    };
    let int =
        |v: f32| -> i32 { if v.is_finite() { v.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32 } else { 0 } };
    let mut bytes = Vec::with_capacity(ty.size() as usize);
    match ty {
        UniformType::Float | UniformType::Vec2 | UniformType::Vec3 | UniformType::Vec4 | UniformType::Mat4 => {
            for v in &n {
                bytes.extend(v.to_le_bytes());
            }
        }
        UniformType::Int | UniformType::IVec2 | UniformType::IVec3 | UniformType::IVec4 => {
            for v in &n {
                bytes.extend(int(*v).to_le_bytes());
            }
        }
        UniformType::Bool => bytes.extend(i32::from(n[0] != 0.0).to_le_bytes()),
        UniformType::Double => bytes.extend(f64::from(n[0]).to_le_bytes()),
        UniformType::Mat3 => {
            for column in n.chunks_exact(3) {
                for v in column {
                    bytes.extend(v.to_le_bytes());
                }
                bytes.extend(0f32.to_le_bytes());
            }
        }
    }
    Ok(bytes)
}

/// The bytes of `field` holding `value`, from its offset: one value as
/// [`encode`] makes it, or an array's elements at its std140 stride (the
/// value's numbers in order, element after element; one number fills every
/// element).
pub fn encode_field(field: &UniformField, value: &UniformValue) -> Result<Vec<u8>, UniformMismatch> {
    let Some(count) = field.count else { return encode(&field.name, field.ty, value) };
    let n = numbers(value);
    let per = field.ty.components();
    let count = count as usize;
    let elements: Vec<UniformValue> = match n.len() {
        1 => vec![UniformValue::Float(n[0]); count],
        len if len == per * count => n.chunks_exact(per).map(|c| UniformValue::Array(c.to_vec())).collect(),
        _ => {
            return Err(UniformMismatch {
                name: field.name.clone(),
                ty: field.ty,
                given: format!("{} (an array of {count} takes {} numbers)", describe(value), per * count),
            });
        }
    };
    let stride = field.ty.array_stride() as usize;
    let mut bytes = vec![0u8; stride * (count - 1) + field.ty.size() as usize];
    for (k, element) in elements.iter().enumerate() {
        let encoded = encode(&field.name, field.ty, element)?;
        bytes[k * stride..k * stride + encoded.len()].copy_from_slice(&encoded);
    }
    Ok(bytes)
}

/// A note on the uniforms that `program`'s `Program` line sets and its
/// shaders do not declare (a misspelt name sets nothing, which would
/// otherwise go unseen), naming those they do declare; `None` when all are.
pub fn undeclared(program: &shadelab_scene::Program, reflection: &Reflection) -> Option<String> {
    let declared =
        |name: &str| reflection.uniform(name).is_some() || reflection.samplers.iter().any(|s| s.name == name);
    let unused: Vec<String> =
        program.uniforms.iter().filter(|u| !declared(&u.name)).map(|u| format!("`{}`", u.name)).collect();
    if unused.is_empty() {
        return None;
    }
    let mut names: Vec<&str> = reflection.uniforms.iter().map(|u| u.name.as_str()).collect();
    names.extend(reflection.samplers.iter().map(|s| s.name.as_str()));
    let names = if names.is_empty() { "none".to_string() } else { names.join(", ") };
    let (which, them) = if unused.len() == 1 { ("no uniform", "it is") } else { ("none of the uniforms", "they are") };
    Some(format!(
        "line {}: Program {}: the shaders declare {which} {}, so {them} not used (they declare: {names})",
        program.line,
        program.name,
        unused.join(", ")
    ))
}

/// The whole user block for `reflection`, with the values `lookup` finds by
/// name (an unset uniform is its shader initializer, else 0).
pub fn pack<'a>(
    reflection: &Reflection,
    lookup: impl Fn(&str) -> Option<&'a UniformValue>,
) -> Result<Vec<u8>, UniformMismatch> {
    let mut block = vec![0u8; reflection.uniform_block_size as usize];
    for field in &reflection.uniforms {
        let initializer = field.default.clone().map(UniformValue::Array);
        if let Some(value) = lookup(&field.name).or(initializer.as_ref()) {
            let bytes = encode_field(field, value)?;
            let start = field.offset as usize;
            if let Some(slot) = block.get_mut(start..start + bytes.len()) {
                slot.copy_from_slice(&bytes);
            }
        }
    }
    Ok(block)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    fn f32s(bytes: &[u8]) -> Vec<f32> {
        bytes.chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect()
    }

    #[test]
    fn values_convert_by_the_declared_type() {
        assert_eq!(encode("u", UniformType::Int, &UniformValue::Int(4)).unwrap(), 4i32.to_le_bytes());
        assert_eq!(encode("u", UniformType::Int, &UniformValue::Float(3.6)).unwrap(), 4i32.to_le_bytes());
        assert_eq!(encode("u", UniformType::Float, &UniformValue::Int(4)).unwrap(), 4f32.to_le_bytes());
        assert_eq!(encode("u", UniformType::Bool, &UniformValue::Bool(true)).unwrap(), 1i32.to_le_bytes());
        let colour = UniformValue::Color(Vec4::new(1.0, 0.5, 0.0, 1.0));
        assert_eq!(f32s(&encode("u", UniformType::Vec3, &colour).unwrap()), [1.0, 0.5, 0.0]);
        assert_eq!(f32s(&encode("u", UniformType::Vec4, &colour).unwrap()), [1.0, 0.5, 0.0, 1.0]);
        let m = UniformValue::Array((1..=9).map(|i| i as f32).collect());
        let bytes = encode("u", UniformType::Mat3, &m).unwrap();
        assert_eq!(f32s(&bytes), [1.0, 2.0, 3.0, 0.0, 4.0, 5.0, 6.0, 0.0, 7.0, 8.0, 9.0, 0.0]);
        let error = encode("uC", UniformType::Vec2, &UniformValue::Array(vec![1.0, 2.0, 3.0])).unwrap_err();
        assert!(error.to_string().contains("`uC` is declared `vec2`"), "{error}");
    }

    #[test]
    fn an_array_lays_its_elements_at_the_std140_stride() {
        let field = |ty, count| UniformField { name: "u".into(), ty, count: Some(count), offset: 0, default: None };
        // float[3]: each element padded to 16 bytes, the last not.
        let bytes = encode_field(&field(UniformType::Float, 3), &UniformValue::Array(vec![1.0, 2.0, 3.0])).unwrap();
        assert_eq!(f32s(&bytes), [1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 3.0]);
        let bytes =
            encode_field(&field(UniformType::Vec3, 2), &UniformValue::Array(vec![1., 2., 3., 4., 5., 6.])).unwrap();
        assert_eq!(f32s(&bytes), [1.0, 2.0, 3.0, 0.0, 4.0, 5.0, 6.0]);
        // One number fills every element.
        let bytes = encode_field(&field(UniformType::Float, 2), &UniformValue::Float(0.5)).unwrap();
        assert_eq!(f32s(&bytes), [0.5, 0.0, 0.0, 0.0, 0.5]);
        let error = encode_field(&field(UniformType::Vec2, 2), &UniformValue::Array(vec![1.0; 3])).unwrap_err();
        assert!(error.to_string().contains("an array of 2 takes 4 numbers"), "{error}");
    }
}
