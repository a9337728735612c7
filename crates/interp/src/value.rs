//! The values an invocation computes: scalars, small vectors held inline,
//! composites (a matrix's columns, an array's elements, a struct's members),
//! pointers into the invocation's memory, and texture and sampler handles.

use naga::{Handle, Scalar as NagaScalar, ScalarKind, Type, TypeInner, UniqueArena};

use crate::Error;

/// One scalar, of one of the types shaders compute with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    /// `bool`.
    Bool(bool),
    /// `int`.
    I32(i32),
    /// `uint`.
    U32(u32),
    /// `float`.
    F32(f32),
    /// `double`.
    F64(f64),
    /// `int64_t`.
    I64(i64),
    /// `uint64_t`.
    U64(u64),
}

impl Scalar {
    /// The zero of a naga scalar type (`false` for `bool`).
    pub fn zero(scalar: NagaScalar) -> Result<Scalar, Error> {
        Ok(match (scalar.kind, scalar.width) {
            (ScalarKind::Bool, _) => Scalar::Bool(false),
            (ScalarKind::Sint, 4) => Scalar::I32(0),
            (ScalarKind::Uint, 4) => Scalar::U32(0),
            (ScalarKind::Float, 4) => Scalar::F32(0.0),
            (ScalarKind::Float, 8) => Scalar::F64(0.0),
            (ScalarKind::Sint, 8) => Scalar::I64(0),
            (ScalarKind::Uint, 8) => Scalar::U64(0),
            _ => return Err(Error::unsupported(format!("{}-byte {:?} scalars", scalar.width, scalar.kind))),
        })
    }

    /// The value as a float (numbers converted, `true` as 1).
    pub fn as_f32(self) -> f32 {
        match self {
            Scalar::Bool(b) => f32::from(u8::from(b)),
            Scalar::I32(v) => v as f32,
            Scalar::U32(v) => v as f32,
            Scalar::F32(v) => v,
            Scalar::F64(v) => v as f32,
            Scalar::I64(v) => v as f32,
            Scalar::U64(v) => v as f32,
        }
    }

    /// The value as a double (numbers converted, `true` as 1).
    pub fn as_f64(self) -> f64 {
        match self {
            Scalar::F64(v) => v,
            Scalar::I64(v) => v as f64,
            Scalar::U64(v) => v as f64,
            other => f64::from(other.as_f32_exact()),
        }
    }

    /// The value as a float, exactly for the 32-bit types' floats.
    fn as_f32_exact(self) -> f32 {
        match self {
            Scalar::F32(v) => v,
            other => other.as_f32(),
        }
    }

    /// The value as a signed integer (floats truncated toward zero and
    /// saturated, as WGSL converts; `true` as 1).
    pub fn as_i64(self) -> i64 {
        match self {
            Scalar::Bool(b) => i64::from(b),
            Scalar::I32(v) => i64::from(v),
            Scalar::U32(v) => i64::from(v),
            Scalar::F32(v) => v as i64,
            Scalar::F64(v) => v as i64,
            Scalar::I64(v) => v,
            Scalar::U64(v) => v as i64,
        }
    }

    /// The value as a truth value (non-zero is true).
    pub fn as_bool(self) -> bool {
        match self {
            Scalar::Bool(b) => b,
            Scalar::F32(v) => v != 0.0,
            Scalar::F64(v) => v != 0.0,
            other => other.as_i64() != 0,
        }
    }

    /// The value as an index (negative ones as 0, for clamping).
    pub fn as_index(self) -> u64 {
        match self {
            Scalar::U32(v) => u64::from(v),
            Scalar::U64(v) => v,
            other => other.as_i64().max(0) as u64,
        }
    }

    /// The same value converted to the kind and width of `to`, as naga's
    /// `As { convert: Some(_) }` (and WGSL's conversions) do it.
    pub fn convert(self, to: Scalar) -> Scalar {
        match to {
            Scalar::Bool(_) => Scalar::Bool(self.as_bool()),
            Scalar::I32(_) => Scalar::I32(match self {
                Scalar::F32(v) => v as i32,
                Scalar::F64(v) => v as i32,
                other => other.as_i64() as i32,
            }),
            Scalar::U32(_) => Scalar::U32(match self {
                Scalar::F32(v) => v as u32,
                Scalar::F64(v) => v as u32,
                other => other.as_i64() as u32,
            }),
            Scalar::F32(_) => Scalar::F32(self.as_f32()),
            Scalar::F64(_) => Scalar::F64(self.as_f64()),
            Scalar::I64(_) => Scalar::I64(self.as_i64()),
            Scalar::U64(_) => Scalar::U64(match self {
                Scalar::U64(v) => v,
                Scalar::F32(v) => v as u64,
                Scalar::F64(v) => v as u64,
                other => other.as_i64() as u64,
            }),
        }
    }

    /// The same bits read as the type of `to` (`As { convert: None }`).
    pub fn bitcast(self, to: Scalar) -> Scalar {
        let bits32 = match self {
            Scalar::I32(v) => v as u32,
            Scalar::U32(v) => v,
            Scalar::F32(v) => v.to_bits(),
            Scalar::Bool(b) => u32::from(b),
            other => other.as_i64() as u32,
        };
        let bits64 = match self {
            Scalar::F64(v) => v.to_bits(),
            Scalar::I64(v) => v as u64,
            Scalar::U64(v) => v,
            _ => u64::from(bits32),
        };
        match to {
            Scalar::I32(_) => Scalar::I32(bits32 as i32),
            Scalar::U32(_) => Scalar::U32(bits32),
            Scalar::F32(_) => Scalar::F32(f32::from_bits(bits32)),
            Scalar::Bool(_) => Scalar::Bool(bits32 != 0),
            Scalar::F64(_) => Scalar::F64(f64::from_bits(bits64)),
            Scalar::I64(_) => Scalar::I64(bits64 as i64),
            Scalar::U64(_) => Scalar::U64(bits64),
        }
    }

    /// A float of this scalar's float width holding `v` (a 32-bit one
    /// flushed: [`flush`]).
    pub fn float_like(self, v: f64) -> Scalar {
        match self {
            Scalar::F64(_) => Scalar::F64(v),
            _ => Scalar::F32(flush(v as f32)),
        }
    }
}

impl std::fmt::Display for Scalar {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Scalar::Bool(b) => write!(f, "{b}"),
            Scalar::I32(v) => write!(f, "{v}"),
            Scalar::U32(v) => write!(f, "{v}u"),
            Scalar::F32(v) => write!(f, "{}", float(f64::from(*v))),
            Scalar::F64(v) => write!(f, "{}lf", float(*v)),
            Scalar::I64(v) => write!(f, "{v}l"),
            Scalar::U64(v) => write!(f, "{v}ul"),
        }
    }
}

/// A vector of two to four scalars of one type, held inline.
#[derive(Debug, Clone, Copy)]
pub struct Vector {
    /// How many components (2, 3 or 4).
    pub len: u8,
    /// The components; those past `len` are unused.
    pub c: [Scalar; 4],
}

impl PartialEq for Vector {
    fn eq(&self, other: &Vector) -> bool {
        self.components() == other.components()
    }
}

impl Vector {
    /// The components in use.
    pub fn components(&self) -> &[Scalar] {
        &self.c[..usize::from(self.len)]
    }

    /// A vector of `len` copies of `s`.
    pub fn splat(s: Scalar, len: u8) -> Vector {
        Vector { len, c: [s; 4] }
    }

    /// The vector of `f` applied to each component.
    pub fn map(&self, f: impl Fn(Scalar) -> Scalar) -> Vector {
        let mut out = *self;
        for c in &mut out.c[..usize::from(self.len)] {
            *c = f(*c);
        }
        out
    }

    /// The vector from components (2 to 4 of them).
    pub fn from_slice(components: &[Scalar]) -> Vector {
        let mut c = [components[0]; 4];
        c[..components.len()].copy_from_slice(components);
        Vector { len: components.len() as u8, c }
    }
}

/// Where a pointer points: a global variable or a local of a call frame,
/// then a path of indices into it (member, element, column or component).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pointer {
    /// The variable.
    pub root: Root,
    /// The indices, outermost first.
    pub path: Path,
}

/// The variable a [`Pointer`] starts at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Root {
    /// A module-scope variable.
    Global(Handle<naga::GlobalVariable>),
    /// A local variable of the call frame at this depth.
    Local {
        /// The frame's depth (0: the entry point).
        frame: u32,
        /// The variable.
        variable: Handle<naga::LocalVariable>,
    },
}

/// A short path of indices, held inline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Path {
    len: u8,
    steps: [u32; 8],
}

impl Path {
    /// The indices.
    pub fn steps(&self) -> &[u32] {
        &self.steps[..usize::from(self.len)]
    }

    /// The path one index deeper.
    pub fn then(mut self, index: u32) -> Result<Path, Error> {
        let slot = self
            .steps
            .get_mut(usize::from(self.len))
            .ok_or_else(|| Error::unsupported("pointers nested more than 8 deep"))?;
        *slot = index;
        self.len += 1;
        Ok(self)
    }
}

/// A value an invocation computes or holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A scalar.
    Scalar(Scalar),
    /// A vector.
    Vector(Vector),
    /// A matrix (its column vectors), an array (its elements) or a struct
    /// (its members).
    Composite(Vec<Value>),
    /// A pointer into the invocation's memory.
    Pointer(Pointer),
    /// A texture or sampler global variable, as a handle.
    Resource(Handle<naga::GlobalVariable>),
}

impl Value {
    /// The zero value of type `ty` (naga's `ZeroValue`).
    pub fn zero(types: &UniqueArena<Type>, ty: Handle<Type>) -> Result<Value, Error> {
        Value::zero_of(types, &types[ty].inner)
    }

    /// The zero value of a type's inner description.
    pub fn zero_of(types: &UniqueArena<Type>, inner: &TypeInner) -> Result<Value, Error> {
        Ok(match *inner {
            TypeInner::Scalar(s) | TypeInner::Atomic(s) => Value::Scalar(Scalar::zero(s)?),
            TypeInner::Vector { size, scalar } => Value::Vector(Vector::splat(Scalar::zero(scalar)?, size as u8)),
            TypeInner::Matrix { columns, rows, scalar } => {
                let column = Value::Vector(Vector::splat(Scalar::zero(scalar)?, rows as u8));
                Value::Composite(vec![column; columns as usize])
            }
            TypeInner::Array { base, size, .. } => {
                let n = match size {
                    naga::ArraySize::Constant(n) => n.get() as usize,
                    _ => return Err(Error::unsupported("arrays whose size is not a constant")),
                };
                Value::Composite(vec![Value::zero(types, base)?; n])
            }
            TypeInner::Struct { ref members, .. } => {
                Value::Composite(members.iter().map(|m| Value::zero(types, m.ty)).collect::<Result<_, _>>()?)
            }
            ref other => return Err(Error::unsupported(format!("values of type {other:?}"))),
        })
    }

    /// The scalar, or an error naming what was expected.
    pub fn scalar(&self) -> Result<Scalar, Error> {
        match self {
            Value::Scalar(s) => Ok(*s),
            other => Err(Error::internal(format!("a scalar was expected, not {other:?}"))),
        }
    }

    /// The components of a scalar (one) or a vector.
    pub fn components(&self) -> Result<&[Scalar], Error> {
        match self {
            Value::Scalar(s) => Ok(std::slice::from_ref(s)),
            Value::Vector(v) => Ok(v.components()),
            other => Err(Error::internal(format!("a scalar or vector was expected, not {other:?}"))),
        }
    }

    /// The value as floats: a scalar's or vector's components, a matrix's
    /// column by column.
    pub fn floats(&self) -> Vec<f32> {
        match self {
            Value::Scalar(s) => vec![s.as_f32()],
            Value::Vector(v) => v.components().iter().map(|s| s.as_f32()).collect(),
            Value::Composite(parts) => parts.iter().flat_map(Value::floats).collect(),
            Value::Pointer(_) | Value::Resource(_) => Vec::new(),
        }
    }

    /// A float vector (or a scalar when `values` has one element).
    pub fn from_f32s(values: &[f32]) -> Value {
        let scalars: Vec<Scalar> = values.iter().map(|&v| Scalar::F32(v)).collect();
        match scalars.len() {
            1 => Value::Scalar(scalars[0]),
            _ => Value::Vector(Vector::from_slice(&scalars)),
        }
    }

    /// The part of the value at index `i` (a vector's component, a
    /// composite's part), clamped to the last part as wgpu's bounds checks
    /// clamp (`BoundsCheckPolicy::Restrict`).
    pub fn part(&self, i: u64) -> Result<Value, Error> {
        match self {
            Value::Vector(v) => Ok(Value::Scalar(v.c[i.min(u64::from(v.len) - 1) as usize])),
            Value::Composite(parts) if !parts.is_empty() => Ok(parts[(i as usize).min(parts.len() - 1)].clone()),
            other => Err(Error::internal(format!("cannot index {other:?}"))),
        }
    }

    /// The part at index `i`, to write into (clamped as [`Value::part`]).
    pub fn part_mut(&mut self, i: u32) -> Result<PartMut<'_>, Error> {
        match self {
            Value::Vector(v) => {
                let k = (i as usize).min(usize::from(v.len) - 1);
                Ok(PartMut::Component(&mut v.c[k]))
            }
            Value::Composite(parts) if !parts.is_empty() => {
                let k = (i as usize).min(parts.len() - 1);
                Ok(PartMut::Value(&mut parts[k]))
            }
            _ => Err(Error::internal("cannot index a scalar")),
        }
    }
}

/// A place inside a value: a vector component or a composite's part.
pub enum PartMut<'a> {
    /// A vector's component.
    Component(&'a mut Scalar),
    /// A composite's part.
    Value(&'a mut Value),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Scalar(s) => write!(f, "{s}"),
            Value::Vector(v) => {
                write!(f, "(")?;
                for (i, c) in v.components().iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{c}")?;
                }
                write!(f, ")")
            }
            Value::Composite(parts) => {
                write!(f, "[")?;
                for (i, p) in parts.iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{p}")?;
                }
                write!(f, "]")
            }
            Value::Pointer(_) => write!(f, "<pointer>"),
            Value::Resource(_) => write!(f, "<texture>"),
        }
    }
}

/// A float written short: `0.3172`, `1`, `-2.5e-7`, `NaN`.
pub(crate) fn float(v: f64) -> String {
    if v.is_nan() {
        return "NaN".to_string();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞".to_string() } else { "−∞".to_string() };
    }
    if v == 0.0 || (1e-4..1e7).contains(&v.abs()) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" { "0".to_string() } else { s.to_string() }
    } else {
        format!("{v:.3e}")
    }
}

/// `x`, or a zero of its sign where it is a denormal: GPUs flush 32-bit
/// denormals to zero, as operands and as results (lavapipe and llvmpipe
/// run shaders with the CPU's flush-to-zero and denormals-are-zero modes
/// on; NVIDIA flushes 32-bit denormals by default), so a product that
/// underflows compares equal to 0 and has `sign` 0 there.
pub fn flush(x: f32) -> f32 {
    if x.is_subnormal() { 0.0_f32.copysign(x) } else { x }
}
