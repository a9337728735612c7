//! Watching an invocation: a [`Tracer`] hears of every value the entry
//! point and its callees compute, every store, branch and loop, with the
//! span naga recorded for it, which a caller maps to the user's lines.

use crate::value::Value;

/// What an invocation reports as it runs. Every method does nothing by
/// default.
pub trait Tracer {
    /// An expression of `function` (`None`: the entry point), or a call
    /// it made, computed `value`; `what` says what it was.
    fn value(
        &mut self,
        function: Option<naga::Handle<naga::Function>>,
        what: &Computed<'_>,
        span: naga::Span,
        value: &Value,
    ) {
        let _ = (function, what, span, value);
    }
    /// A variable was assigned `value` (`name` when the variable has one).
    fn store(&mut self, name: Option<&str>, span: naga::Span, value: &Value) {
        let _ = (name, span, value);
    }
    /// An `if` at `span` took its `accept` branch or not.
    fn branch(&mut self, span: naga::Span, taken: bool) {
        let _ = (span, taken);
    }
    /// A loop at `span` ended after `iterations` iterations.
    fn looped(&mut self, span: naga::Span, iterations: u64) {
        let _ = (span, iterations);
    }
}

/// What computed a value a [`Tracer`] hears of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Computed<'a> {
    /// An expression with a name in the source.
    Named(&'a str),
    /// A built-in function, by its GLSL name (`pow`, `texture`, `dFdx`).
    Builtin(String),
    /// A call of one of the module's functions, by its name.
    Call(&'a str),
    /// Anything else: an operator, a load, a constant, a constructor.
    Other,
}

impl Computed<'_> {
    /// What `expression` is.
    pub(crate) fn of<'m>(expression: &naga::Expression, name: Option<&'m str>) -> Computed<'m> {
        use naga::{DerivativeAxis, Expression, MathFunction};
        if let Some(name) = name {
            return Computed::Named(name);
        }
        match expression {
            Expression::Math { fun: MathFunction::Atan2, .. } => Computed::Builtin("atan".to_string()),
            Expression::Math { fun, .. } => Computed::Builtin(crate::variant_name(fun).to_lowercase()),
            Expression::ImageSample { .. } => Computed::Builtin("texture".to_string()),
            Expression::ImageLoad { .. } => Computed::Builtin("texelFetch".to_string()),
            Expression::Derivative { axis, .. } => Computed::Builtin(
                match axis {
                    DerivativeAxis::X => "dFdx",
                    DerivativeAxis::Y => "dFdy",
                    DerivativeAxis::Width => "fwidth",
                }
                .to_string(),
            ),
            Expression::Relational { fun, .. } => Computed::Builtin(crate::variant_name(fun).to_lowercase()),
            _ => Computed::Other,
        }
    }
}
