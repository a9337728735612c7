//! Watching an invocation: a [`Tracer`] hears of every value the entry
//! point and its callees compute, every store, branch and loop, with the
//! span naga recorded for it, which a caller maps to the user's lines.

use crate::value::Value;

/// What an invocation reports as it runs. Every method does nothing by
/// default.
pub trait Tracer {
    /// Expression `expression` of `function` (`None`: the entry point)
    /// computed `value`; `name` is its name in the source, when it has one.
    fn value(
        &mut self,
        function: Option<naga::Handle<naga::Function>>,
        name: Option<&str>,
        span: naga::Span,
        value: &Value,
    ) {
        let _ = (function, name, span, value);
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

/// A float written short: `0.3172`, `1`, `-2.5e-7`, `NaN`.
pub fn float(v: f64) -> String {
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
