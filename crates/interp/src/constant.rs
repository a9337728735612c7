//! The values of the module's constant expressions, and the literals and
//! composites that expressions anywhere build.

use naga::{Expression, Handle, Module, TypeInner};

use crate::Error;
use crate::value::{Scalar, Value, Vector};

/// The value of a constant expression of the module (`values`: those of the
/// expressions before it).
pub(crate) fn constant(module: &Module, expr: &Expression, values: &[Option<Value>]) -> Result<Value, Error> {
    let get = |h: Handle<Expression>| {
        values.get(h.index()).cloned().flatten().ok_or_else(|| Error::unsupported("this constant"))
    };
    Ok(match *expr {
        Expression::Literal(literal) => literal_value(literal)?,
        Expression::Constant(c) => get(module.constants[c].init)?,
        Expression::ZeroValue(ty) => Value::zero(&module.types, ty)?,
        Expression::Compose { ty, ref components } => {
            compose(&module.types[ty].inner, components.iter().map(|&c| get(c)).collect::<Result<_, _>>()?)?
        }
        Expression::Splat { size, value } => Value::Vector(Vector::splat(get(value)?.scalar()?, size as u8)),
        ref other => return Err(Error::unsupported(format!("the constant expression {other:?}"))),
    })
}

/// A literal's value (abstract numbers as 32-bit ones: validated modules
/// have none left).
pub(crate) fn literal_value(literal: naga::Literal) -> Result<Value, Error> {
    use naga::Literal as L;
    Ok(Value::Scalar(match literal {
        L::F64(v) => Scalar::F64(v),
        L::F32(v) => Scalar::F32(v),
        L::U32(v) => Scalar::U32(v),
        L::I32(v) => Scalar::I32(v),
        L::U64(v) => Scalar::U64(v),
        L::I64(v) => Scalar::I64(v),
        L::Bool(v) => Scalar::Bool(v),
        L::AbstractInt(v) => Scalar::I32(v as i32),
        L::AbstractFloat(v) => Scalar::F32(v as f32),
        other => return Err(Error::unsupported(format!("the literal {other:?}"))),
    }))
}

/// A value of type `inner` from its parts: a vector's scalars or smaller
/// vectors, a matrix's columns, an array's elements, a struct's members.
pub(crate) fn compose(inner: &TypeInner, parts: Vec<Value>) -> Result<Value, Error> {
    match inner {
        TypeInner::Vector { .. } => {
            let mut scalars = Vec::with_capacity(4);
            for part in &parts {
                scalars.extend_from_slice(part.components()?);
            }
            Ok(Value::Vector(Vector::from_slice(&scalars)))
        }
        _ => Ok(Value::Composite(parts)),
    }
}
