//! The operators: unary and binary operators over scalars, vectors and
//! matrices (naga's `Unary`, `Binary`), `Select`, the relational functions
//! and the conversions (`As`).
//!
//! Floats follow IEEE 754, as GPUs do for these operations (division by
//! zero gives ±∞ or NaN). Integers follow WGSL, which is what naga's back
//! ends emit for wgpu: arithmetic wraps, `x / 0` is `x`, `x % 0` is 0, the
//! most negative integer divided by −1 is itself, and shifts take the shift
//! count modulo the bit width.

use naga::{BinaryOperator, RelationalFunction, ScalarKind, UnaryOperator};

use crate::Error;
use crate::value::{Scalar, Value, Vector, flush};

/// `x op y` on integers of type `$t`, by WGSL's rules.
macro_rules! int_binary {
    ($op:expr, $x:expr, $y:expr, $t:ty, $u:ty) => {{
        let (x, y): ($t, $t) = ($x, $y);
        let bits = <$t>::BITS;
        Ok::<$t, Error>(match $op {
            BinaryOperator::Add => x.wrapping_add(y),
            BinaryOperator::Subtract => x.wrapping_sub(y),
            BinaryOperator::Multiply => x.wrapping_mul(y),
            BinaryOperator::Divide if y == 0 => x,
            BinaryOperator::Divide => x.checked_div(y).unwrap_or(x),
            BinaryOperator::Modulo if y == 0 => 0,
            BinaryOperator::Modulo => x.checked_rem(y).unwrap_or(0),
            BinaryOperator::And => x & y,
            BinaryOperator::InclusiveOr => x | y,
            BinaryOperator::ExclusiveOr => x ^ y,
            BinaryOperator::ShiftLeft => x.wrapping_shl((y as $u) % bits),
            BinaryOperator::ShiftRight => x.wrapping_shr((y as $u) % bits),
            op => return Err(Error::internal(format!("{op:?} of integers"))),
        })
    }};
}

/// `op a` on a scalar, vector or matrix.
pub fn unary(op: UnaryOperator, a: &Value) -> Result<Value, Error> {
    let scalar = |s: Scalar| -> Result<Scalar, Error> {
        Ok(match (op, s) {
            (UnaryOperator::Negate, Scalar::F32(v)) => Scalar::F32(-v),
            (UnaryOperator::Negate, Scalar::F64(v)) => Scalar::F64(-v),
            (UnaryOperator::Negate, Scalar::I32(v)) => Scalar::I32(v.wrapping_neg()),
            (UnaryOperator::Negate, Scalar::I64(v)) => Scalar::I64(v.wrapping_neg()),
            (UnaryOperator::LogicalNot, Scalar::Bool(b)) => Scalar::Bool(!b),
            (UnaryOperator::BitwiseNot, Scalar::I32(v)) => Scalar::I32(!v),
            (UnaryOperator::BitwiseNot, Scalar::U32(v)) => Scalar::U32(!v),
            (UnaryOperator::BitwiseNot, Scalar::I64(v)) => Scalar::I64(!v),
            (UnaryOperator::BitwiseNot, Scalar::U64(v)) => Scalar::U64(!v),
            (op, s) => return Err(Error::internal(format!("{op:?} of {s:?}"))),
        })
    };
    map_value(a, &scalar)
}

/// Applies `f` to each scalar of a scalar, vector or matrix.
fn map_value(a: &Value, f: &dyn Fn(Scalar) -> Result<Scalar, Error>) -> Result<Value, Error> {
    Ok(match a {
        Value::Scalar(s) => Value::Scalar(f(*s)?),
        Value::Vector(v) => {
            let mut out = *v;
            for c in &mut out.c[..usize::from(v.len)] {
                *c = f(*c)?;
            }
            Value::Vector(out)
        }
        Value::Composite(parts) => Value::Composite(parts.iter().map(|p| map_value(p, f)).collect::<Result<_, _>>()?),
        other => return Err(Error::internal(format!("an operator on {other:?}"))),
    })
}

/// `a op b` on two scalars of one type.
pub fn scalar_binary(op: BinaryOperator, a: Scalar, b: Scalar) -> Result<Scalar, Error> {
    use BinaryOperator as B;
    use Scalar as S;
    let compared = |ordering: Option<std::cmp::Ordering>| {
        use std::cmp::Ordering::*;
        S::Bool(match op {
            B::Equal => ordering == Some(Equal),
            B::NotEqual => ordering != Some(Equal),
            B::Less => ordering == Some(Less),
            B::LessEqual => matches!(ordering, Some(Less | Equal)),
            B::Greater => ordering == Some(Greater),
            _ => matches!(ordering, Some(Greater | Equal)),
        })
    };
    if matches!(op, B::Equal | B::NotEqual | B::Less | B::LessEqual | B::Greater | B::GreaterEqual) {
        return Ok(compared(match (a, b) {
            (S::F32(x), S::F32(y)) => flush(x).partial_cmp(&flush(y)),
            (S::F64(x), S::F64(y)) => x.partial_cmp(&y),
            (S::I32(x), S::I32(y)) => Some(x.cmp(&y)),
            (S::U32(x), S::U32(y)) => Some(x.cmp(&y)),
            (S::I64(x), S::I64(y)) => Some(x.cmp(&y)),
            (S::U64(x), S::U64(y)) => Some(x.cmp(&y)),
            (S::Bool(x), S::Bool(y)) => Some(x.cmp(&y)),
            _ => return Err(Error::internal(format!("{op:?} of {a:?} and {b:?}"))),
        }));
    }
    Ok(match (a, b) {
        (S::F32(x), S::F32(y)) => S::F32(flush(float_binary(op, flush(x), flush(y))?)),
        (S::F64(x), S::F64(y)) => S::F64(float_binary(op, x, y)?),
        (S::I32(x), S::I32(y)) => S::I32(int_binary!(op, x, y, i32, u32)?),
        (S::U32(x), S::U32(y)) => S::U32(int_binary!(op, x, y, u32, u32)?),
        (S::I64(x), S::I64(y)) => S::I64(int_binary!(op, x, y, i64, u32)?),
        (S::U64(x), S::U64(y)) => S::U64(int_binary!(op, x, y, u64, u32)?),
        // A shift's count is unsigned whatever the value's type.
        (S::I32(x), S::U32(y)) => S::I32(int_binary!(op, x, y as i32, i32, u32)?),
        (S::I64(x), S::U32(y)) => S::I64(int_binary!(op, x, i64::from(y), i64, u32)?),
        (S::U64(x), S::U32(y)) => S::U64(int_binary!(op, x, u64::from(y), u64, u32)?),
        (S::Bool(x), S::Bool(y)) => S::Bool(match op {
            B::And | B::LogicalAnd => x & y,
            B::InclusiveOr | B::LogicalOr => x | y,
            B::ExclusiveOr => x ^ y,
            _ => return Err(Error::internal(format!("{op:?} of booleans"))),
        }),
        _ => return Err(Error::internal(format!("{op:?} of {a:?} and {b:?}"))),
    })
}

/// `x op y` on floats.
fn float_binary<F>(op: BinaryOperator, x: F, y: F) -> Result<F, Error>
where
    F: std::ops::Add<Output = F> + std::ops::Sub<Output = F> + std::ops::Mul<Output = F>,
    F: std::ops::Div<Output = F> + std::ops::Rem<Output = F>,
{
    Ok(match op {
        BinaryOperator::Add => x + y,
        BinaryOperator::Subtract => x - y,
        BinaryOperator::Multiply => x * y,
        BinaryOperator::Divide => x / y,
        // OpFRem: the remainder of truncated division, the dividend's sign.
        BinaryOperator::Modulo => x % y,
        op => return Err(Error::internal(format!("{op:?} of floats"))),
    })
}

/// `a op b` on scalars, vectors and matrices, with naga's shapes: the same
/// shape componentwise, a vector and a scalar (the scalar repeated), and
/// for `*` the linear-algebra products of matrices and vectors.
pub fn binary(op: BinaryOperator, a: &Value, b: &Value) -> Result<Value, Error> {
    let each = |x: Scalar, y: Scalar| scalar_binary(op, x, y);
    Ok(match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Value::Scalar(each(*x, *y)?),
        (Value::Vector(x), Value::Vector(y)) => Value::Vector(zip(x, |i| each(x.c[i], y.c[i]))?),
        (Value::Vector(x), Value::Scalar(y)) => Value::Vector(zip(x, |i| each(x.c[i], *y))?),
        (Value::Scalar(x), Value::Vector(y)) => Value::Vector(zip(y, |i| each(*x, y.c[i]))?),
        (Value::Composite(m), Value::Vector(v)) if op == BinaryOperator::Multiply => matrix_times_vector(m, v)?,
        (Value::Vector(v), Value::Composite(m)) if op == BinaryOperator::Multiply => {
            let dots = m.iter().map(|column| dot(&Value::Vector(*v), column)).collect::<Result<Vec<_>, _>>()?;
            Value::Vector(Vector::from_slice(&dots))
        }
        (Value::Composite(x), Value::Composite(y)) if op == BinaryOperator::Multiply => {
            let columns = y.iter().map(|column| match column {
                Value::Vector(v) => matrix_times_vector(x, v),
                other => Err(Error::internal(format!("a matrix column {other:?}"))),
            });
            Value::Composite(columns.collect::<Result<_, _>>()?)
        }
        (Value::Composite(x), Value::Composite(y)) => {
            Value::Composite(x.iter().zip(y).map(|(p, q)| binary(op, p, q)).collect::<Result<_, _>>()?)
        }
        (Value::Composite(x), s @ Value::Scalar(_)) => {
            Value::Composite(x.iter().map(|p| binary(op, p, s)).collect::<Result<_, _>>()?)
        }
        (s @ Value::Scalar(_), Value::Composite(y)) => {
            Value::Composite(y.iter().map(|q| binary(op, s, q)).collect::<Result<_, _>>()?)
        }
        _ => return Err(Error::internal(format!("{op:?} of {a:?} and {b:?}"))),
    })
}

/// A vector of `f(i)` for each component index of `like`.
fn zip(like: &Vector, f: impl Fn(usize) -> Result<Scalar, Error>) -> Result<Vector, Error> {
    let mut out = *like;
    for i in 0..usize::from(like.len) {
        out.c[i] = f(i)?;
    }
    Ok(out)
}

/// `M v`: the columns of `m` weighted by the components of `v`.
fn matrix_times_vector(m: &[Value], v: &Vector) -> Result<Value, Error> {
    let mut sum: Option<Value> = None;
    for (column, weight) in m.iter().zip(v.components()) {
        let term = binary(BinaryOperator::Multiply, column, &Value::Scalar(*weight))?;
        sum = Some(match sum {
            None => term,
            Some(s) => binary(BinaryOperator::Add, &s, &term)?,
        });
    }
    sum.ok_or_else(|| Error::internal("an empty matrix"))
}

/// `dot(a, b)`: the sum of the componentwise products, added in order.
pub fn dot(a: &Value, b: &Value) -> Result<Scalar, Error> {
    let (a, b) = (a.components()?, b.components()?);
    let mut sum = scalar_binary(BinaryOperator::Multiply, a[0], b[0])?;
    for i in 1..a.len().min(b.len()) {
        let product = scalar_binary(BinaryOperator::Multiply, a[i], b[i])?;
        sum = scalar_binary(BinaryOperator::Add, sum, product)?;
    }
    Ok(sum)
}

/// `select`: `accept` where `condition` holds, else `reject`, for the
/// whole value or, with a vector condition, componentwise.
pub fn select(condition: &Value, accept: &Value, reject: &Value) -> Result<Value, Error> {
    match (condition, accept, reject) {
        (Value::Scalar(c), _, _) => Ok(if c.as_bool() { accept.clone() } else { reject.clone() }),
        (Value::Vector(c), Value::Vector(a), Value::Vector(r)) => {
            Ok(Value::Vector(zip(a, |i| Ok(if c.c[i].as_bool() { a.c[i] } else { r.c[i] }))?))
        }
        _ => Err(Error::internal("select of mismatched shapes")),
    }
}

/// The relational functions: `all`, `any` of a boolean vector, `isnan`,
/// `isinf` of floats.
pub fn relational(fun: RelationalFunction, a: &Value) -> Result<Value, Error> {
    let bools = || a.components().map(|c| c.iter().map(|s| s.as_bool()).collect::<Vec<_>>());
    Ok(match fun {
        RelationalFunction::All => Value::Scalar(Scalar::Bool(bools()?.iter().all(|&b| b))),
        RelationalFunction::Any => Value::Scalar(Scalar::Bool(bools()?.iter().any(|&b| b))),
        RelationalFunction::IsNan => map_value(a, &|s| Ok(Scalar::Bool(s.as_f64().is_nan())))?,
        RelationalFunction::IsInf => map_value(a, &|s| Ok(Scalar::Bool(s.as_f64().is_infinite())))?,
    })
}

/// `As`: each scalar converted (`convert` the target width) or, without a
/// width, its bits reinterpreted as `kind`.
pub fn cast(a: &Value, kind: ScalarKind, convert: Option<u8>) -> Result<Value, Error> {
    map_value(a, &|s| {
        let width = convert.unwrap_or(match s {
            Scalar::F64(_) | Scalar::I64(_) | Scalar::U64(_) => 8,
            _ => 4,
        });
        let to = Scalar::zero(naga::Scalar { kind, width })?;
        Ok(if convert.is_some() { s.convert(to) } else { s.bitcast(to) })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: f32) -> Value {
        Value::Scalar(Scalar::F32(v))
    }

    fn vec(v: &[f32]) -> Value {
        Value::from_f32s(v)
    }

    #[test]
    fn integers_follow_wgsl_at_the_edges() {
        let div = |x, y| scalar_binary(BinaryOperator::Divide, Scalar::I32(x), Scalar::I32(y)).unwrap();
        assert_eq!(div(7, 0), Scalar::I32(7));
        assert_eq!(div(i32::MIN, -1), Scalar::I32(i32::MIN));
        assert_eq!(div(-7, 2), Scalar::I32(-3));
        let rem = |x, y| scalar_binary(BinaryOperator::Modulo, Scalar::I32(x), Scalar::I32(y)).unwrap();
        assert_eq!(rem(7, 0), Scalar::I32(0));
        assert_eq!(rem(-7, 2), Scalar::I32(-1));
        let shl = scalar_binary(BinaryOperator::ShiftLeft, Scalar::U32(1), Scalar::U32(33)).unwrap();
        assert_eq!(shl, Scalar::U32(2));
    }

    #[test]
    fn a_matrix_times_a_vector_weights_its_columns() {
        // Columns (1, 2) and (3, 4): M (5, 6) = 5 (1, 2) + 6 (3, 4).
        let m = Value::Composite(vec![vec(&[1.0, 2.0]), vec(&[3.0, 4.0])]);
        assert_eq!(binary(BinaryOperator::Multiply, &m, &vec(&[5.0, 6.0])).unwrap(), vec(&[23.0, 34.0]));
        // v M: the dots with the columns.
        assert_eq!(binary(BinaryOperator::Multiply, &vec(&[5.0, 6.0]), &m).unwrap(), vec(&[17.0, 39.0]));
        // M M: M applied to each column of the right one.
        let square = binary(BinaryOperator::Multiply, &m, &m).unwrap();
        assert_eq!(square, Value::Composite(vec![vec(&[7.0, 10.0]), vec(&[15.0, 22.0])]));
    }

    #[test]
    fn a_scalar_broadcasts_and_comparisons_give_booleans() {
        assert_eq!(binary(BinaryOperator::Multiply, &vec(&[1.0, 2.0]), &f(3.0)).unwrap(), vec(&[3.0, 6.0]));
        assert_eq!(binary(BinaryOperator::Subtract, &f(1.0), &vec(&[1.0, 2.0])).unwrap(), vec(&[0.0, -1.0]));
        let less = binary(BinaryOperator::Less, &vec(&[1.0, 2.0]), &vec(&[2.0, 2.0])).unwrap();
        assert_eq!(less, Value::Vector(Vector::from_slice(&[Scalar::Bool(true), Scalar::Bool(false)])));
        assert_eq!(
            scalar_binary(BinaryOperator::NotEqual, Scalar::F32(f32::NAN), Scalar::F32(f32::NAN)).unwrap(),
            Scalar::Bool(true)
        );
    }

    #[test]
    fn casts_convert_or_reinterpret() {
        assert_eq!(cast(&f(-2.7), ScalarKind::Sint, Some(4)).unwrap(), Value::Scalar(Scalar::I32(-2)));
        assert_eq!(cast(&f(1.0), ScalarKind::Uint, None).unwrap(), Value::Scalar(Scalar::U32(0x3f80_0000)));
        assert_eq!(cast(&Value::Scalar(Scalar::Bool(true)), ScalarKind::Float, Some(4)).unwrap(), f(1.0));
    }
}
