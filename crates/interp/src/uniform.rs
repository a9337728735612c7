//! Uniform buffers decoded into values, by the layout the module's types
//! declare: struct members at their `offset`, array elements at their
//! `stride`, matrix columns at the alignment of their column vector (8
//! bytes for two rows, 16 for three or four, WGSL's and naga's rule).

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
            let stride = usize::from(s.width) * if rows == naga::VectorSize::Bi { 2 } else { 4 };
            let parts = (0..columns as usize).map(|c| decode(types, &column, bytes, offset + c * stride));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        TypeInner::Array { base, size: naga::ArraySize::Constant(n), stride } => {
            let parts =
                (0..n.get() as usize).map(|i| decode(types, &types[base].inner, bytes, offset + i * stride as usize));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        TypeInner::Struct { ref members, .. } => {
            let parts = members.iter().map(|m| decode(types, &types[m.ty].inner, bytes, offset + m.offset as usize));
            Value::Composite(parts.collect::<Result<_, _>>()?)
        }
        ref other => return Err(Error::unsupported(format!("a uniform of type {other:?}"))),
    })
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
        _ => return Err(Error::unsupported(format!("a uniform {}-byte {:?}", s.width, s.kind))),
    })
}
