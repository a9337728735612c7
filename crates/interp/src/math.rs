//! The math built-ins (naga's `MathFunction`), componentwise over scalars
//! and vectors as GLSL defines them (GLSL 4.60 §8.1–8.7).
//!
//! Floats are computed in double precision and rounded to the argument's
//! width, so a result is at least as accurate as a GPU's. Where GLSL leaves
//! a result undefined, it is what Mesa's lavapipe and llvmpipe give:
//! `pow(x, y)` is `exp2(y·log2(x))` (NaN for x < 0 and for `pow(0, 0)`)
//! except for the constant exponents Mesa's compiler rewrites
//! ([`constant_pow`]: `pow(x, 2.)` is `x·x` for a negative `x` too),
//! `normalize` of the zero vector and `inversesqrt(0)`-based results are NaN
//! or ∞, `min`/`max` with one NaN give the other argument.

use naga::MathFunction as M;

use crate::Error;
use crate::ops::{binary, dot};
use crate::value::{Scalar, Value, Vector};

/// `fun(args…)`, `args` as many as the function takes.
pub fn math(fun: M, args: &[Value]) -> Result<Value, Error> {
    let arg = |i: usize| args.get(i).ok_or_else(|| Error::internal(format!("{fun:?} lacks argument {i}")));
    let f1 = |g: fn(f64) -> f64| each(&[arg(0)?], |s| Ok(s[0].float_like(g(s[0].as_f64()))));
    let f2 =
        |g: fn(f64, f64) -> f64| each(&[arg(0)?, arg(1)?], |s| Ok(s[0].float_like(g(s[0].as_f64(), s[1].as_f64()))));
    if let Some(g) = elementary(fun) {
        return f1(g);
    }
    Ok(match fun {
        M::Abs => each(&[arg(0)?], |s| numeric(s, f64::abs, i64::abs))?,
        M::Min => each(&[arg(0)?, arg(1)?], |s| numeric(s, Two(f64::min), Two(i64::min)))?,
        M::Max => each(&[arg(0)?, arg(1)?], |s| numeric(s, Two(f64::max), Two(i64::max)))?,
        M::Clamp => each(&[arg(0)?, arg(1)?, arg(2)?], |s| {
            numeric(s, Three(|x: f64, lo, hi| x.max(lo).min(hi)), Three(|x: i64, lo, hi| x.max(lo).min(hi)))
        })?,
        M::Atan2 => f2(f64::atan2)?,
        M::Ldexp => f2(|x, e| x * (e as i32 as f64).exp2())?,
        M::Pow => f2(pow)?,
        M::Sign => each(&[arg(0)?], |s| {
            numeric(
                s,
                |x| {
                    if x > 0.0 {
                        1.0
                    } else if x < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                },
                i64::signum,
            )
        })?,
        M::Fma => each(&[arg(0)?, arg(1)?, arg(2)?], |s| {
            Ok(s[0].float_like(s[0].as_f64().mul_add(s[1].as_f64(), s[2].as_f64())))
        })?,
        M::Mix => each(&[arg(0)?, arg(1)?, arg(2)?], |s| {
            let (x, y, a) = (s[0].as_f64(), s[1].as_f64(), s[2].as_f64());
            Ok(s[0].float_like(x * (1.0 - a) + y * a))
        })?,
        M::Step => f2(|edge, x| if x < edge { 0.0 } else { 1.0 })?,
        M::SmoothStep => each(&[arg(0)?, arg(1)?, arg(2)?], |s| {
            let (e0, e1, x) = (s[0].as_f64(), s[1].as_f64(), s[2].as_f64());
            // Clamped as `clamp` clamps: a NaN (edge0 = edge1, a NaN edge)
            // becomes 0, as GPUs saturate it.
            let t = ((x - e0) / (e1 - e0)).max(0.0);
            let t = t.min(1.0);
            Ok(s[2].float_like(t * t * (3.0 - 2.0 * t)))
        })?,
        M::Dot => Value::Scalar(dot(arg(0)?, arg(1)?)?),
        M::Length => length(arg(0)?)?,
        M::Distance => length(&binary(naga::BinaryOperator::Subtract, arg(0)?, arg(1)?)?)?,
        M::Normalize => {
            let v = arg(0)?;
            let n = length(v)?;
            binary(naga::BinaryOperator::Divide, v, &n)?
        }
        M::Cross => cross(arg(0)?, arg(1)?)?,
        M::Reflect => {
            // I − 2 (N·I) N.
            let (i, n) = (arg(0)?, arg(1)?);
            let d = dot(n, i)?;
            let twice = Value::Scalar(d.float_like(2.0 * d.as_f64()));
            binary(naga::BinaryOperator::Subtract, i, &binary(naga::BinaryOperator::Multiply, n, &twice)?)?
        }
        M::Refract => refract(arg(0)?, arg(1)?, arg(2)?)?,
        M::FaceForward => {
            let (n, i, nref) = (arg(0)?, arg(1)?, arg(2)?);
            if dot(nref, i)?.as_f64() < 0.0 { n.clone() } else { crate::ops::unary(naga::UnaryOperator::Negate, n)? }
        }
        M::Outer => {
            let (c, r) = (arg(0)?, arg(1)?);
            let columns = r.components()?.iter().map(|s| binary(naga::BinaryOperator::Multiply, c, &Value::Scalar(*s)));
            Value::Composite(columns.collect::<Result<_, _>>()?)
        }
        M::Transpose => {
            let rows = rows_of(arg(0)?)?;
            let columns = rows.first().map_or(0, Vec::len);
            let transposed: Vec<Vec<f64>> = (0..columns).map(|c| rows.iter().map(|row| row[c]).collect()).collect();
            to_matrix(&transposed, first_scalar(arg(0)?)?)
        }
        M::Determinant => {
            let m = rows_of(arg(0)?)?;
            Value::Scalar(first_scalar(arg(0)?)?.float_like(determinant(&m)))
        }
        M::Inverse => {
            let like = first_scalar(arg(0)?)?;
            let inverse = inverse(&rows_of(arg(0)?)?);
            to_matrix(&inverse, like)
        }
        M::CountOneBits => each(&[arg(0)?], |s| bits(s[0], |b| b.count_ones(), |b| b.count_ones()))?,
        M::ReverseBits => each(&[arg(0)?], |s| bits(s[0], u32::reverse_bits, |b| b.reverse_bits() as u32))?,
        other => return Err(Error::unsupported(format!("the built-in function {other:?}"))),
    })
}

/// The one-argument float function `fun` is, for the functions that are one.
fn elementary(fun: M) -> Option<fn(f64) -> f64> {
    Some(match fun {
        M::Saturate => |x| x.clamp(0.0, 1.0),
        M::Cos => f64::cos,
        M::Cosh => f64::cosh,
        M::Sin => f64::sin,
        M::Sinh => f64::sinh,
        M::Tan => f64::tan,
        M::Tanh => f64::tanh,
        M::Acos => f64::acos,
        M::Asin => f64::asin,
        M::Atan => f64::atan,
        M::Asinh => f64::asinh,
        M::Acosh => f64::acosh,
        M::Atanh => f64::atanh,
        M::Radians => f64::to_radians,
        M::Degrees => f64::to_degrees,
        M::Ceil => f64::ceil,
        M::Floor => f64::floor,
        M::Round => f64::round_ties_even,
        M::Fract => |x| x - x.floor(),
        M::Trunc => f64::trunc,
        M::Exp => f64::exp,
        M::Exp2 => f64::exp2,
        M::Log => f64::ln,
        M::Log2 => f64::log2,
        M::Sqrt => f64::sqrt,
        M::InverseSqrt => |x| 1.0 / x.sqrt(),
        _ => return None,
    })
}

/// `pow(x, y)` for an exponent `y` that is a constant of the shader (a
/// literal, a `const`, or a vector of them), as Mesa's compiler computes
/// it: NIR's algebraic pass (`nir_opt_algebraic`), on each component after
/// the vector is split, rewrites `pow(a, 0.)` as 1, `pow(a, 1.)` as `a`,
/// `pow(a, 2.)` as `a·a` and `pow(a, 4.)` as `(a·a)·(a·a)`, so on lavapipe
/// and llvmpipe these are defined for a negative `a` (course shaders square
/// a signed distance with `pow(d, 2.)`); any other exponent stays
/// `exp2(y·log2(a))`, NaN for a < 0 (measured on lavapipe: exponents 0, 1,
/// 2 and 4 multiply, 3, 5, 6, 7, −1, −2, 0.5 and 1.5 do not, and
/// `pow(vec2(a), vec2(2., 4.))` multiplies in both components). Products
/// are rounded at the argument's width after each multiplication, as the
/// rewritten shader computes them.
pub fn constant_pow(x: &Value, y: &Value) -> Result<Value, Error> {
    each(&[x, y], |s| {
        let n = s[1].as_f64();
        if ![0.0, 1.0, 2.0, 4.0].contains(&n) {
            return Ok(s[0].float_like(pow(s[0].as_f64(), n)));
        }
        Ok(match s[0] {
            Scalar::F64(a) => Scalar::F64(power(a, n as u32)),
            other => Scalar::F32(power(other.as_f64() as f32, n as u32)),
        })
    })
}

/// `pow(x, y)` as Mesa computes it where no rewrite applies:
/// `exp2(y·log2(x))`, NaN for x < 0 (and for `pow(0, 0)`).
fn pow(x: f64, y: f64) -> f64 {
    (y * x.log2()).exp2()
}

/// `a` to the power 0, 1, 2 or 4 by multiplication, at `a`'s width.
fn power<T: Copy + std::ops::Mul<Output = T> + From<u8>>(a: T, n: u32) -> T {
    match n {
        0 => T::from(1),
        1 => a,
        2 => a * a,
        _ => (a * a) * (a * a),
    }
}

/// `f` applied to the components of `args` at each index (scalars
/// repeated against vectors): the result has the shape of the widest
/// argument.
fn each(args: &[&Value], f: impl Fn(&[Scalar]) -> Result<Scalar, Error>) -> Result<Value, Error> {
    if let Some(Value::Composite(_)) = args.first() {
        return Err(Error::internal("a componentwise function of a matrix"));
    }
    let len = args.iter().map(|a| a.components().map(<[Scalar]>::len)).collect::<Result<Vec<_>, _>>()?;
    let n = len.iter().copied().max().unwrap_or(1);
    let mut out = Vec::with_capacity(n);
    let mut scalars = Vec::with_capacity(args.len());
    for i in 0..n {
        scalars.clear();
        for a in args {
            let c = a.components()?;
            scalars.push(c[i.min(c.len() - 1)]);
        }
        out.push(f(&scalars)?);
    }
    Ok(if len.iter().all(|&l| l == 1) { Value::Scalar(out[0]) } else { Value::Vector(Vector::from_slice(&out)) })
}

/// A function of numbers: `float` on floats, `int` on integers (the
/// result converted back to the first argument's type).
fn numeric<F, I>(s: &[Scalar], float: F, int: I) -> Result<Scalar, Error>
where
    F: Numeric<f64>,
    I: Numeric<i64>,
{
    match s[0] {
        Scalar::F32(_) | Scalar::F64(_) => {
            Ok(s[0].float_like(float.call(&s.iter().map(|c| c.as_f64()).collect::<Vec<_>>())))
        }
        Scalar::Bool(_) => Err(Error::internal("arithmetic on a boolean")),
        Scalar::U32(_) | Scalar::U64(_) => {
            let v: Vec<i64> = s.iter().map(|c| c.as_index() as i64).collect();
            Ok(Scalar::I64(int.call(&v)).convert(s[0]))
        }
        _ => Ok(Scalar::I64(int.call(&s.iter().map(|c| c.as_i64()).collect::<Vec<_>>())).convert(s[0])),
    }
}

/// A function of one to three numbers of type `T`.
trait Numeric<T> {
    fn call(&self, args: &[T]) -> T;
}

impl<T: Copy, F: Fn(T) -> T> Numeric<T> for F {
    fn call(&self, args: &[T]) -> T {
        self(args[0])
    }
}

/// Two-argument functions.
struct Two<F>(F);
/// Three-argument functions.
struct Three<F>(F);

impl<T: Copy, F: Fn(T, T) -> T> Numeric<T> for Two<F> {
    fn call(&self, args: &[T]) -> T {
        (self.0)(args[0], args[1])
    }
}

impl<T: Copy, F: Fn(T, T, T) -> T> Numeric<T> for Three<F> {
    fn call(&self, args: &[T]) -> T {
        (self.0)(args[0], args[1], args[2])
    }
}

/// A bit function of a 32- or 64-bit integer.
fn bits(s: Scalar, b32: fn(u32) -> u32, b64: fn(u64) -> u32) -> Result<Scalar, Error> {
    Ok(match s {
        Scalar::I32(v) => Scalar::I32(b32(v as u32) as i32),
        Scalar::U32(v) => Scalar::U32(b32(v)),
        Scalar::I64(v) => Scalar::I64(i64::from(b64(v as u64))),
        Scalar::U64(v) => Scalar::U64(u64::from(b64(v))),
        other => return Err(Error::internal(format!("a bit function of {other:?}"))),
    })
}

/// `length(v)`: the square root of the sum of squares (`abs` of a scalar).
/// `length(v)`: `sqrt(dot(v, v))`, the dot product at `v`'s width, as
/// every GPU computes it — so a 32-bit vector with a component beyond
/// about 1.8e19 has an infinite length (its square overflows), and
/// `normalize` of it gives zeros there, as on the GPU.
fn length(v: &Value) -> Result<Value, Error> {
    let square = dot(v, v)?;
    Ok(Value::Scalar(square.float_like(square.as_f64().sqrt())))
}

/// `cross(a, b)` of two 3-vectors.
fn cross(a: &Value, b: &Value) -> Result<Value, Error> {
    let (a, b) = (a.components()?, b.components()?);
    let (x, y) = (|i: usize| a[i].as_f64(), |i: usize| b[i].as_f64());
    let like = a[0];
    let c = [x(1) * y(2) - x(2) * y(1), x(2) * y(0) - x(0) * y(2), x(0) * y(1) - x(1) * y(0)];
    Ok(Value::Vector(Vector::from_slice(&c.map(|v| like.float_like(v)))))
}

/// `refract(I, N, η)` (GLSL 4.60 §8.5).
fn refract(i: &Value, n: &Value, eta: &Value) -> Result<Value, Error> {
    let d = dot(n, i)?.as_f64();
    let e = eta.scalar()?.as_f64();
    let k = 1.0 - e * e * (1.0 - d * d);
    let like = i.components()?[0];
    if k < 0.0 {
        return Value::zero_of(&naga::UniqueArena::new(), &vector_type(i.components()?.len(), like));
    }
    let scaled = |v: &Value, by: f64| binary(naga::BinaryOperator::Multiply, v, &Value::Scalar(like.float_like(by)));
    binary(naga::BinaryOperator::Subtract, &scaled(i, e)?, &scaled(n, e * d + k.sqrt())?)
}

/// The naga type of an `n`-vector of `like`'s float width.
fn vector_type(n: usize, like: Scalar) -> naga::TypeInner {
    let width = if matches!(like, Scalar::F64(_)) { 8 } else { 4 };
    let size = match n {
        2 => naga::VectorSize::Bi,
        3 => naga::VectorSize::Tri,
        _ => naga::VectorSize::Quad,
    };
    naga::TypeInner::Vector { size, scalar: naga::Scalar { kind: naga::ScalarKind::Float, width } }
}

/// The first scalar of a matrix (for its width).
fn first_scalar(m: &Value) -> Result<Scalar, Error> {
    match m {
        Value::Composite(columns) => {
            Ok(columns.first().ok_or_else(|| Error::internal("an empty matrix"))?.components()?[0])
        }
        other => Err(Error::internal(format!("a matrix was expected, not {other:?}"))),
    }
}

/// A matrix as rows of doubles: `rows[r][c]`.
fn rows_of(m: &Value) -> Result<Vec<Vec<f64>>, Error> {
    let Value::Composite(columns) = m else { return Err(Error::internal("a matrix was expected")) };
    let columns: Vec<&[Scalar]> = columns.iter().map(Value::components).collect::<Result<_, _>>()?;
    let rows = columns.first().map_or(0, |c| c.len());
    Ok((0..rows).map(|r| columns.iter().map(|c| c[r].as_f64()).collect()).collect())
}

/// The matrix with rows `rows` in the float width of `like`.
fn to_matrix(rows: &[Vec<f64>], like: Scalar) -> Value {
    let n = rows.len();
    let columns = (0..rows.first().map_or(0, Vec::len))
        .map(|c| Value::Vector(Vector::from_slice(&(0..n).map(|r| like.float_like(rows[r][c])).collect::<Vec<_>>())));
    Value::Composite(columns.collect())
}

/// The determinant of a square matrix, by Laplace expansion along row 0.
fn determinant(m: &[Vec<f64>]) -> f64 {
    match m.len() {
        0 => 1.0,
        1 => m[0][0],
        2 => m[0][0] * m[1][1] - m[0][1] * m[1][0],
        n => (0..n)
            .map(|c| {
                let sign = if c % 2 == 0 { 1.0 } else { -1.0 };
                sign * m[0][c] * determinant(&minor(m, 0, c))
            })
            .sum(),
    }
}

/// `m` without row `row` and column `column`.
fn minor(m: &[Vec<f64>], row: usize, column: usize) -> Vec<Vec<f64>> {
    m.iter()
        .enumerate()
        .filter(|(r, _)| *r != row)
        .map(|(_, cells)| cells.iter().enumerate().filter(|(c, _)| *c != column).map(|(_, v)| *v).collect())
        .collect()
}

/// The inverse of a square matrix: the adjugate over the determinant (∞
/// and NaN for a singular one, as GLSL leaves it undefined).
fn inverse(m: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = m.len();
    let det = determinant(m);
    (0..n)
        .map(|r| {
            (0..n)
                .map(|c| {
                    let sign = if (r + c) % 2 == 0 { 1.0 } else { -1.0 };
                    sign * determinant(&minor(m, c, r)) / det
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(values: &[f32]) -> Value {
        Value::from_f32s(values)
    }

    fn close(a: &Value, b: &Value) -> bool {
        let (a, b) = (a.floats(), b.floats());
        a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 1e-6)
    }

    #[test]
    fn the_lighting_functions_give_their_definitions() {
        assert!(close(&math(M::Normalize, &[v(&[3.0, 0.0, 4.0])]).unwrap(), &v(&[0.6, 0.0, 0.8])));
        // reflect((1, −1, 0), (0, 1, 0)) = (1, 1, 0).
        assert!(close(&math(M::Reflect, &[v(&[1.0, -1.0, 0.0]), v(&[0.0, 1.0, 0.0])]).unwrap(), &v(&[1.0, 1.0, 0.0])));
        assert!(close(&math(M::Pow, &[v(&[0.5]), v(&[2.0])]).unwrap(), &v(&[0.25])));
        assert!(math(M::Pow, &[v(&[-2.0]), v(&[2.0])]).unwrap().floats()[0].is_nan());
        assert_eq!(math(M::Pow, &[v(&[0.0]), v(&[50.0])]).unwrap(), v(&[0.0]));
        // A constant exponent of 0, 1, 2 or 4 multiplies, per component.
        let x = v(&[-0.5, -0.5, -0.5, -0.5]);
        let powers = constant_pow(&x, &v(&[0.0, 1.0, 2.0, 4.0])).unwrap();
        assert_eq!(powers, v(&[1.0, -0.5, 0.25, 0.0625]));
        let others = constant_pow(&x, &v(&[3.0, -1.0, 0.5, 5.0])).unwrap().floats();
        assert!(others.iter().all(|f| f.is_nan()), "{others:?}");
        let positive = constant_pow(&v(&[1.5]), &v(&[3.0])).unwrap();
        assert_eq!(positive, math(M::Pow, &[v(&[1.5]), v(&[3.0])]).unwrap(), "other exponents as `math` computes them");
        assert!(close(&math(M::SmoothStep, &[v(&[0.0]), v(&[1.0]), v(&[0.25, 0.5])]).unwrap(), &v(&[0.15625, 0.5])));
        assert!(close(&math(M::Mix, &[v(&[0.0, 10.0]), v(&[1.0, 20.0]), v(&[0.25])]).unwrap(), &v(&[0.25, 12.5])));
        assert!(close(&math(M::Clamp, &[v(&[-1.0, 0.5, 2.0]), v(&[0.0]), v(&[1.0])]).unwrap(), &v(&[0.0, 0.5, 1.0])));
        assert!(close(&math(M::Fract, &[v(&[-0.25])]).unwrap(), &v(&[0.75])));
        assert_eq!(
            math(M::Max, &[Value::Scalar(Scalar::I32(-3)), Value::Scalar(Scalar::I32(2))]).unwrap(),
            Value::Scalar(Scalar::I32(2))
        );
    }

    #[test]
    fn a_matrix_times_its_inverse_is_the_identity() {
        let m = Value::Composite(vec![v(&[2.0, 0.0, 1.0]), v(&[1.0, 3.0, 0.0]), v(&[0.0, 1.0, 4.0])]);
        let product =
            binary(naga::BinaryOperator::Multiply, &m, &math(M::Inverse, std::slice::from_ref(&m)).unwrap()).unwrap();
        let identity = Value::Composite(vec![v(&[1.0, 0.0, 0.0]), v(&[0.0, 1.0, 0.0]), v(&[0.0, 0.0, 1.0])]);
        assert!(close(&product, &identity), "{product}");
        // Rows (2 1 0), (0 3 1), (1 0 4): det = 2·(12 − 0) − 1·(0 − 1) + 0 = 25.
        assert!(close(&math(M::Determinant, std::slice::from_ref(&m)).unwrap(), &v(&[25.0])));
        let t = math(M::Transpose, &[Value::Composite(vec![v(&[1.0, 2.0]), v(&[3.0, 4.0])])]).unwrap();
        assert_eq!(t, Value::Composite(vec![v(&[1.0, 3.0]), v(&[2.0, 4.0])]));
    }
}
