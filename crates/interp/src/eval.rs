//! Expressions: computing each one of a function from those it uses;
//! texture access through [`crate::Textures`]; derivatives through the quad's
//! recorded sites.

use naga::{Expression, Handle, ImageDimension, ImageQuery, SampleLevel, TypeInner};

use crate::Error;
use crate::constant::{compose, literal_value};
use crate::exec::{Frame, Invocation, Site, Sites};
use crate::ops;
use crate::textures::{Level, Sample};
use crate::value::{Pointer, Root, Scalar, Value, Vector};

/// The operand `x` when expression `h` is `int(x)`, a conversion to a
/// 32-bit signed integer (`Invocation::compute` rewrites `float(int(x))`
/// of a float `x` as `trunc(x)`).
fn int_of_float(expressions: &naga::Arena<Expression>, h: Handle<Expression>) -> Option<Handle<Expression>> {
    match expressions[h] {
        Expression::As { expr, kind: naga::ScalarKind::Sint, convert: Some(4) } => Some(expr),
        _ => None,
    }
}

/// Whether every component of `x` is a float within the 32-bit signed
/// integers (where `trunc(x)` and `float(int(x))` are the same number).
fn in_int_range(x: &Value) -> Result<bool, Error> {
    let range = -2_147_483_648.0..2_147_483_648.0;
    Ok(x.components()?.iter().all(|s| matches!(s, Scalar::F32(_) | Scalar::F64(_)) && range.contains(&s.as_f64())))
}

/// Whether expression `h` is a constant of the shader: a literal, a
/// `const`, or a vector built of them (what a compiler folds before it
/// optimizes; `crate::math::constant_pow`).
fn is_constant(expressions: &naga::Arena<Expression>, h: Handle<Expression>) -> bool {
    match &expressions[h] {
        Expression::Literal(_) | Expression::Constant(_) | Expression::ZeroValue(_) => true,
        Expression::Splat { value, .. } => is_constant(expressions, *value),
        Expression::Compose { components, .. } => components.iter().all(|&c| is_constant(expressions, c)),
        _ => false,
    }
}

impl<'m> Invocation<'_, 'm> {
    /// The value of expression `h`: computed before (an emitted one, or a
    /// constant, pointer or argument computed when first used).
    pub(crate) fn eval(&mut self, frame: &mut Frame<'m>, h: Handle<Expression>) -> Result<Value, Error> {
        self.ensure(frame, h)?;
        Ok(cached(frame, h)?.clone())
    }

    /// Computes expression `h` and keeps its value, unless that was done;
    /// [`cached`] then borrows it (no copy of a matrix or a struct).
    pub(crate) fn ensure(&mut self, frame: &mut Frame<'m>, h: Handle<Expression>) -> Result<(), Error> {
        if frame.exprs[h.index()].is_none() {
            let value = self.compute(frame, h).map_err(|e| e.at(frame.function.expressions.get_span(h)))?;
            frame.exprs[h.index()] = Some(value);
        }
        Ok(())
    }

    /// Computes expression `h` of the frame's function.
    pub(crate) fn compute(&mut self, frame: &mut Frame<'m>, h: Handle<Expression>) -> Result<Value, Error> {
        let module = self.interp.module;
        let function = frame.function;
        Ok(match function.expressions[h] {
            Expression::Literal(literal) => literal_value(literal)?,
            Expression::Constant(c) => self.interp.constants[module.constants[c].init.index()]
                .clone()
                .ok_or_else(|| Error::unsupported("this constant"))?,
            Expression::Override(_) => return Err(Error::unsupported("pipeline-overridable constants")),
            Expression::ZeroValue(ty) => Value::zero(&module.types, ty)?,
            Expression::Compose { ty, ref components } => {
                let parts = components.iter().map(|&c| self.eval(frame, c)).collect::<Result<_, _>>()?;
                compose(&module.types[ty].inner, parts)?
            }
            Expression::Access { base, index } => {
                let index = self.eval(frame, index)?.scalar()?.as_index();
                self.index(frame, base, index)?
            }
            Expression::AccessIndex { base, index } => self.index(frame, base, u64::from(index))?,
            Expression::Splat { size, value } => {
                Value::Vector(Vector::splat(self.eval(frame, value)?.scalar()?, size as u8))
            }
            Expression::Swizzle { size, vector, pattern } => {
                self.ensure(frame, vector)?;
                let c = cached(frame, vector)?.components()?;
                let picked: Vec<Scalar> = pattern[..size as usize].iter().map(|&p| c[p as usize]).collect();
                Value::Vector(Vector::from_slice(&picked))
            }
            Expression::FunctionArgument(i) => {
                frame.args.get(i as usize).cloned().ok_or_else(|| Error::internal("an argument out of range"))?
            }
            Expression::GlobalVariable(g) => match module.global_variables[g].space {
                naga::AddressSpace::Handle => Value::Resource(g),
                _ => Value::Pointer(Pointer { root: Root::Global(g), path: Default::default() }),
            },
            Expression::LocalVariable(variable) => {
                Value::Pointer(Pointer { root: Root::Local { frame: frame.depth, variable }, path: Default::default() })
            }
            Expression::Load { pointer } => match self.eval(frame, pointer)? {
                Value::Pointer(p) => self.load(&p)?,
                other => return Err(Error::internal(format!("a load of {other:?}"))),
            },
            Expression::ImageSample {
                image,
                sampler,
                gather: None,
                coordinate,
                array_index: None,
                offset: None,
                level,
                depth_ref: None,
                ..
            } => self.sample(frame, h, image, sampler, coordinate, level)?,
            Expression::ImageSample { .. } => {
                return Err(Error::unsupported("texture gathers, array textures, shadow samplers and texel offsets"));
            }
            Expression::ImageLoad { image, coordinate, array_index: None, sample: None, level } => {
                self.fetch(frame, image, coordinate, level)?
            }
            Expression::ImageLoad { .. } => {
                return Err(Error::unsupported("texel fetches from arrays or multisampled textures"));
            }
            Expression::ImageQuery { image, query } => self.query(frame, image, query)?,
            Expression::Unary { op, expr } => {
                self.ensure(frame, expr)?;
                ops::unary(op, cached(frame, expr)?)?
            }
            Expression::Binary { op, left, right } => {
                self.ensure(frame, left)?;
                self.ensure(frame, right)?;
                ops::binary(op, cached(frame, left)?, cached(frame, right)?)?
            }
            Expression::Select { condition, accept, reject } => {
                for e in [condition, accept, reject] {
                    self.ensure(frame, e)?;
                }
                ops::select(cached(frame, condition)?, cached(frame, accept)?, cached(frame, reject)?)?
            }
            Expression::Derivative { axis, expr, .. } => self.derivative(frame, h, axis, expr)?,
            Expression::Relational { fun, argument } => ops::relational(fun, &self.eval(frame, argument)?)?,
            Expression::Math { fun, arg, arg1, arg2, arg3 } => {
                let mut args = vec![self.eval(frame, arg)?];
                for a in [arg1, arg2, arg3].into_iter().flatten() {
                    args.push(self.eval(frame, a)?);
                }
                let constant_exponent =
                    fun == naga::MathFunction::Pow && arg1.is_some_and(|e| is_constant(&function.expressions, e));
                match constant_exponent {
                    true => crate::math::constant_pow(&args[0], &args[1])?,
                    false => crate::math::math(fun, &args)?,
                }
            }
            // `float(int(x))` of a float `x` within the 32-bit integers is
            // `trunc(x)`, keeping the sign of a zero, as lavapipe computes
            // it: `float(int(-0.5))` is −0, so `1. / float(int(-0.5))` is
            // −∞ (measured). Out of range it converts as `int` does.
            Expression::As { expr, kind: naga::ScalarKind::Float, convert: Some(width) } => {
                let float = |value: Value| ops::cast(&value, naga::ScalarKind::Float, Some(width));
                match int_of_float(&function.expressions, expr) {
                    Some(inner) => match self.eval(frame, inner)? {
                        x if in_int_range(&x)? => float(crate::math::math(naga::MathFunction::Trunc, &[x])?)?,
                        _ => float(self.eval(frame, expr)?)?,
                    },
                    None => float(self.eval(frame, expr)?)?,
                }
            }
            Expression::As { expr, kind, convert } => ops::cast(&self.eval(frame, expr)?, kind, convert)?,
            Expression::CallResult(_) => return Err(Error::internal("a call's result before the call")),
            ref other => return Err(Error::unsupported(format!("the `{}` expression", crate::variant_name(other)))),
        })
    }

    /// Part `index` of expression `base`: a pointer one step deeper, or
    /// the part of a value.
    fn index(&mut self, frame: &mut Frame<'m>, base: Handle<Expression>, index: u64) -> Result<Value, Error> {
        self.ensure(frame, base)?;
        match cached(frame, base)? {
            Value::Pointer(p) => {
                Ok(Value::Pointer(Pointer { root: p.root, path: p.path.then(index.min(u64::from(u32::MAX)) as u32)? }))
            }
            value => value.part(index),
        }
    }

    /// `texelFetch`: the texel of `image` at integer `coordinate` of
    /// mipmap `level` (0 without one).
    fn fetch(
        &mut self,
        frame: &mut Frame<'m>,
        image: Handle<Expression>,
        coordinate: Handle<Expression>,
        level: Option<Handle<Expression>>,
    ) -> Result<Value, Error> {
        let texture = self.binding_of(frame, image)?;
        let c: Vec<i32> = self.eval(frame, coordinate)?.components()?.iter().map(|s| s.as_i64() as i32).collect();
        let level = match level {
            Some(l) => self.eval(frame, l)?.scalar()?.as_i64() as i32,
            None => 0,
        };
        let coordinate = [c[0], c.get(1).copied().unwrap_or(0), c.get(2).copied().unwrap_or(0)];
        Ok(Value::from_f32s(&self.textures.fetch(&texture, coordinate, level)?))
    }

    /// `dFdx`, `dFdy` or `fwidth` of `expr` (derivative site `h`).
    fn derivative(
        &mut self,
        frame: &mut Frame<'m>,
        h: Handle<Expression>,
        axis: naga::DerivativeAxis,
        expr: Handle<Expression>,
    ) -> Result<Value, Error> {
        let value = self.eval(frame, expr)?;
        let (dx, dy) = self.differences(frame, h, &value)?;
        Ok(match axis {
            naga::DerivativeAxis::X => dx,
            naga::DerivativeAxis::Y => dy,
            naga::DerivativeAxis::Width => {
                let abs = |v: &Value| crate::math::math(naga::MathFunction::Abs, std::slice::from_ref(v));
                ops::binary(naga::BinaryOperator::Add, &abs(&dx)?, &abs(&dy)?)?
            }
        })
    }

    /// The binding of the texture or sampler that `expr` names.
    fn binding_of(&mut self, frame: &mut Frame<'m>, expr: Handle<Expression>) -> Result<naga::ResourceBinding, Error> {
        match self.eval(frame, expr)? {
            Value::Resource(g) => self.interp.module.global_variables[g]
                .binding
                .ok_or_else(|| Error::internal("a texture without a binding")),
            other => Err(Error::internal(format!("a texture was expected, not {other:?}"))),
        }
    }

    /// `texture(…)` and its variants.
    fn sample(
        &mut self,
        frame: &mut Frame<'m>,
        h: Handle<Expression>,
        image: Handle<Expression>,
        sampler: Handle<Expression>,
        coordinate: Handle<Expression>,
        level: SampleLevel,
    ) -> Result<Value, Error> {
        let texture = self.binding_of(frame, image)?;
        let sampler = self.binding_of(frame, sampler)?;
        let dim = match frame.function.expressions[image] {
            Expression::GlobalVariable(g) => {
                match self.interp.module.types[self.interp.module.global_variables[g].ty].inner {
                    TypeInner::Image { dim, .. } => dim,
                    _ => return Err(Error::internal("a sample of a non-image")),
                }
            }
            _ => return Err(Error::unsupported("textures passed as function arguments")),
        };
        let coordinates = self.eval(frame, coordinate)?;
        let level = match level {
            SampleLevel::Zero => Level::Lod(0.0),
            SampleLevel::Exact(l) => Level::Lod(self.eval(frame, l)?.scalar()?.as_f32()),
            SampleLevel::Auto | SampleLevel::Bias(_) => {
                let bias = match level {
                    SampleLevel::Bias(b) => self.eval(frame, b)?.scalar()?.as_f32(),
                    _ => 0.0,
                };
                let (dx, dy) = self.differences(frame, h, &coordinates)?;
                Level::Gradient { dx: three(&dx)?, dy: three(&dy)?, bias }
            }
            SampleLevel::Gradient { x, y } => {
                let (dx, dy) = (self.eval(frame, x)?, self.eval(frame, y)?);
                Level::Gradient { dx: three(&dx)?, dy: three(&dy)?, bias: 0.0 }
            }
        };
        let sample = Sample { texture, sampler, dim, coordinate: three(&coordinates)?, level };
        Ok(Value::from_f32s(&self.textures.sample(&sample)?))
    }

    /// `textureSize` and `textureQueryLevels`.
    fn query(&mut self, frame: &mut Frame<'m>, image: Handle<Expression>, query: ImageQuery) -> Result<Value, Error> {
        let texture = self.binding_of(frame, image)?;
        let dims = match frame.function.expressions[image] {
            Expression::GlobalVariable(g) => {
                match self.interp.module.types[self.interp.module.global_variables[g].ty].inner {
                    TypeInner::Image { dim: ImageDimension::D1, .. } => 1,
                    TypeInner::Image { dim: ImageDimension::D3, .. } => 3,
                    _ => 2,
                }
            }
            _ => return Err(Error::unsupported("textures passed as function arguments")),
        };
        match query {
            ImageQuery::Size { level } => {
                let level = match level {
                    Some(l) => self.eval(frame, l)?.scalar()?.as_index() as u32,
                    None => 0,
                };
                let size = self.textures.size(&texture, level)?;
                let c: Vec<Scalar> = size[..dims].iter().map(|&s| Scalar::U32(s)).collect();
                Ok(if dims == 1 { Value::Scalar(c[0]) } else { Value::Vector(Vector::from_slice(&c)) })
            }
            ImageQuery::NumLevels => Ok(Value::Scalar(Scalar::U32(self.textures.levels(&texture)?))),
            other => Err(Error::unsupported(format!("the texture query {other:?}"))),
        }
    }

    /// The differences of `value` at derivative site `h` with the quad's
    /// neighbours along x and y (zero without a quad; see the crate docs).
    fn differences(
        &mut self,
        frame: &Frame<'m>,
        h: Handle<Expression>,
        value: &Value,
    ) -> Result<(Value, Value), Error> {
        let zero = || crate::ops::binary(naga::BinaryOperator::Subtract, value, value);
        match &mut self.sites {
            Sites::Ignore => Ok((zero()?, zero()?)),
            Sites::Record(sites) => {
                sites.push((frame.handle, h, value.clone()));
                Ok((zero()?, zero()?))
            }
            Sites::Replay { horizontal, vertical, next } => {
                let k = *next;
                *next += 1;
                let difference = |(sites, after): &(Vec<Site>, bool)| match sites.get(k) {
                    Some((f, e, theirs)) if *f == frame.handle && *e == h => {
                        let (later, earlier) = if *after { (theirs, value) } else { (value, theirs) };
                        crate::ops::binary(naga::BinaryOperator::Subtract, later, earlier)
                    }
                    _ => zero(),
                };
                Ok((difference(horizontal)?, difference(vertical)?))
            }
        }
    }
}

/// The kept value of expression `h` ([`Invocation::ensure`] made it).
fn cached<'f>(frame: &'f Frame<'_>, h: Handle<Expression>) -> Result<&'f Value, Error> {
    frame.exprs[h.index()].as_ref().ok_or_else(|| Error::internal("an expression used before it was computed"))
}

/// The first three components of a float vector (zeros after).
fn three(v: &Value) -> Result<[f32; 3], Error> {
    let c = v.components()?;
    Ok([0, 1, 2].map(|i| c.get(i).map_or(0.0, |s| s.as_f32())))
}
