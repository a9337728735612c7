//! Values in buffers, by the layout the module's types declare: struct
//! members at their `offset`, array elements at their `stride`, matrix
//! columns at the alignment of their column vector (8 bytes for two rows,
//! 16 for three or four, WGSL's and naga's rule). A runtime-sized array
//! (a storage buffer's `data[]`) holds as many elements as the buffer's
//! bytes after its start.

use naga::{ScalarKind, Type, TypeInner, UniqueArena};

use crate::Error;
use crate::value::{Scalar, Value, Vector};

/// The value of type `inner` at byte `offset` of `bytes`.
pub fn decode(types: &UniqueArena<Type>, inner: &TypeInner, bytes: &[u8], offset: usize) -> Result<Value, Error> {
    Ok(match *inner {
        TypeInner::Scalar(s) => Value::Scalar(scalar(s, bytes, offset)?),
        TypeInner::Vector { size, scalar: s } => {
            let width = usize::from(s.width);
            let c: Vec<Scalar> =
                (0..size as usize).map(|i| scalar(s, bytes, offset + i * width)).collect::<Result<_, _>>()?;
            Value::Vector(Vector::from_slice(&c))
        }
        TypeInner::Matrix { columns, rows, scalar: s } => {
            let column = TypeInner::Vector { size: rows, scalar: s };
            let parts =
                (0..columns as usize).map(|c| decode(types, &column, bytes, offset + c * column_stride(rows, s)));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        TypeInner::Array { base, size, stride } => {
            let n = length(size, stride, bytes.len(), offset)?;
            let parts = (0..n).map(|i| decode(types, &types[base].inner, bytes, offset + i * stride as usize));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        TypeInner::Struct { ref members, .. } => {
            let parts = members.iter().map(|m| decode(types, &types[m.ty].inner, bytes, offset + m.offset as usize));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        ref other => return Err(Error::unsupported(format!("a buffer of type {other:?}"))),
    })
}

/// Elements of an array of `size` whose stride is `stride`, starting at
/// byte `offset` of a buffer of `len` bytes.
fn length(size: naga::ArraySize, stride: u32, len: usize, offset: usize) -> Result<usize, Error> {
    match size {
        naga::ArraySize::Constant(n) => Ok(n.get() as usize),
        naga::ArraySize::Dynamic => Ok(len.saturating_sub(offset) / (stride as usize).max(1)),
        naga::ArraySize::Pending(_) => Err(Error::unsupported("arrays sized by an override")),
    }
}

/// Writes `value`, of type `inner`, at byte `offset` of `bytes` (what lies
/// past the end is dropped, as wgpu's robust access drops such writes).
pub fn encode(
    types: &UniqueArena<Type>,
    inner: &TypeInner,
    value: &Value,
    bytes: &mut [u8],
    offset: usize,
) -> Result<(), Error> {
    match (inner, value) {
        (&TypeInner::Scalar(_), Value::Scalar(s)) => put(*s, bytes, offset),
        (&TypeInner::Vector { scalar, .. }, Value::Vector(v)) => {
            for (i, c) in v.components().iter().enumerate() {
                put(*c, bytes, offset + i * usize::from(scalar.width));
            }
        }
        (&TypeInner::Matrix { rows, scalar, .. }, Value::Composite(columns)) => {
            let column = TypeInner::Vector { size: rows, scalar };
            for (c, part) in columns.iter().enumerate() {
                encode(types, &column, part, bytes, offset + c * column_stride(rows, scalar))?;
            }
        }
        (&TypeInner::Array { base, stride, .. }, Value::Composite(parts)) => {
            for (i, part) in parts.iter().enumerate() {
                encode(types, &types[base].inner, part, bytes, offset + i * stride as usize)?;
            }
        }
        (TypeInner::Struct { members, .. }, Value::Composite(parts)) => {
            for (m, part) in members.iter().zip(parts) {
                encode(types, &types[m.ty].inner, part, bytes, offset + m.offset as usize)?;
            }
        }
        (inner, value) => return Err(Error::internal(format!("a {value:?} stored as a {inner:?}"))),
    }
    Ok(())
}

/// Where `steps` (a pointer's path) lead from a value of type `inner` at
/// byte `offset` of a buffer of `len` bytes: the byte offset and the type
/// there. An index past an array's end is clamped to its last element.
pub fn locate(
    types: &UniqueArena<Type>,
    inner: &TypeInner,
    steps: &[u32],
    len: usize,
    offset: usize,
) -> Result<(usize, TypeInner), Error> {
    let Some((&step, rest)) = steps.split_first() else { return Ok((offset, inner.clone())) };
    let step = step as usize;
    match *inner {
        TypeInner::Vector { size, scalar } if rest.is_empty() => {
            let i = step.min(size as usize - 1);
            Ok((offset + i * usize::from(scalar.width), TypeInner::Scalar(scalar)))
        }
        TypeInner::Matrix { columns, rows, scalar } => {
            let column = TypeInner::Vector { size: rows, scalar };
            let c = step.min(columns as usize - 1);
            locate(types, &column, rest, len, offset + c * column_stride(rows, scalar))
        }
        TypeInner::Array { base, size, stride } => {
            let n = length(size, stride, len, offset)?.max(1);
            locate(types, &types[base].inner, rest, len, offset + step.min(n - 1) * stride as usize)
        }
        TypeInner::Struct { ref members, .. } => {
            let m = members.get(step).ok_or_else(|| Error::internal("a member past the struct's end"))?;
            locate(types, &types[m.ty].inner, rest, len, offset + m.offset as usize)
        }
        _ => Err(Error::internal("a pointer path past its value")),
    }
}

/// Bytes between a matrix's columns.
fn column_stride(rows: naga::VectorSize, scalar: naga::Scalar) -> usize {
    usize::from(scalar.width) * if rows == naga::VectorSize::Bi { 2 } else { 4 }
}

/// Writes scalar `s` at byte `offset` (nothing past the end of `bytes`).
fn put(s: Scalar, bytes: &mut [u8], offset: usize) {
    let word: Vec<u8> = match s {
        Scalar::F32(v) => v.to_le_bytes().to_vec(),
        Scalar::F64(v) => v.to_le_bytes().to_vec(),
        Scalar::I32(v) => v.to_le_bytes().to_vec(),
        Scalar::U32(v) => v.to_le_bytes().to_vec(),
        Scalar::I64(v) => v.to_le_bytes().to_vec(),
        Scalar::U64(v) => v.to_le_bytes().to_vec(),
        Scalar::Bool(b) => u32::from(b).to_le_bytes().to_vec(),
    };
    if let Some(place) = bytes.get_mut(offset..offset + word.len()) {
        place.copy_from_slice(&word);
    }
}

/// The scalar of type `s` at byte `offset` (zero past the end of `bytes`,
/// as a buffer shorter than its block reads on wgpu's robust access).
fn scalar(s: naga::Scalar, bytes: &[u8], offset: usize) -> Result<Scalar, Error> {
    let width = usize::from(s.width);
    let mut word = [0u8; 8];
    if let Some(b) = bytes.get(offset..offset + width) {
        word[..width].copy_from_slice(b);
    }
    let w32 = u32::from_le_bytes([word[0], word[1], word[2], word[3]]);
    let w64 = u64::from_le_bytes(word);
    Ok(match (s.kind, s.width) {
        (ScalarKind::Float, 4) => Scalar::F32(f32::from_bits(w32)),
        (ScalarKind::Float, 8) => Scalar::F64(f64::from_bits(w64)),
        (ScalarKind::Sint, 4) => Scalar::I32(w32 as i32),
        (ScalarKind::Uint, 4) => Scalar::U32(w32),
        (ScalarKind::Sint, 8) => Scalar::I64(w64 as i64),
        (ScalarKind::Uint, 8) => Scalar::U64(w64),
        (ScalarKind::Bool, _) => Scalar::Bool(w32 != 0),
        _ => return Err(Error::unsupported(format!("a buffer {}-byte {:?}", s.width, s.kind))),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use naga::{ArraySize, Span, StructMember, VectorSize};

    const F32: naga::Scalar = naga::Scalar::F32;

    /// `struct { mat3x3<f32> m; vec4<f32> data[]; }` (std430: the matrix's
    /// columns 16 bytes apart, the array at 48).
    fn buffer(types: &mut UniqueArena<Type>) -> TypeInner {
        let vec4 = types.insert(
            Type { name: None, inner: TypeInner::Vector { size: VectorSize::Quad, scalar: F32 } },
            Span::UNDEFINED,
        );
        let mat = types.insert(
            Type {
                name: None,
                inner: TypeInner::Matrix { columns: VectorSize::Tri, rows: VectorSize::Tri, scalar: F32 },
            },
            Span::UNDEFINED,
        );
        let array = types.insert(
            Type { name: None, inner: TypeInner::Array { base: vec4, size: ArraySize::Dynamic, stride: 16 } },
            Span::UNDEFINED,
        );
        let member = |name: &str, ty, offset| StructMember { name: Some(name.into()), ty, binding: None, offset };
        TypeInner::Struct { members: vec![member("m", mat, 0), member("data", array, 48)], span: 48 }
    }

    #[test]
    fn a_path_leads_to_the_byte_offset_of_its_part() {
        let mut types = UniqueArena::new();
        let inner = buffer(&mut types);
        let len = 48 + 3 * 16;
        let at = |steps: &[u32]| locate(&types, &inner, steps, len, 0).unwrap();
        assert_eq!(at(&[1, 2, 1]), (48 + 32 + 4, TypeInner::Scalar(F32)), "data[2].y");
        assert_eq!(at(&[0, 1, 2]), (16 + 8, TypeInner::Scalar(F32)), "m[1][2]");
        assert_eq!(at(&[1, 7]).0, 48 + 32, "an index past the end is clamped to the last element");
        assert!(matches!(at(&[1]).1, TypeInner::Array { size: ArraySize::Dynamic, .. }));
    }

    #[test]
    fn encoding_then_decoding_gives_the_value_back() {
        let mut types = UniqueArena::new();
        let inner = buffer(&mut types);
        let mut bytes = vec![0u8; 48 + 2 * 16];
        let column = |a: f32| Value::from_f32s(&[a, a + 1.0, a + 2.0]);
        let value = Value::Composite(vec![
            Value::Composite(vec![column(1.0), column(4.0), column(7.0)]),
            Value::Composite(vec![Value::from_f32s(&[1.0, 2.0, 3.0, 4.0]), Value::from_f32s(&[5.0, 6.0, 7.0, 8.0])]),
        ]);
        encode(&types, &inner, &value, &mut bytes, 0).unwrap();
        assert_eq!(decode(&types, &inner, &bytes, 0).unwrap(), value);
        assert_eq!(f32::from_le_bytes(bytes[48 + 20..48 + 24].try_into().unwrap()), 6.0, "data[1].y");
        assert_eq!(bytes[12..16], [0; 4], "the matrix column's padding is left alone");
    }
}
