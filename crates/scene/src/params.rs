//! The scene's named parameters: registering them during lowering, and
//! applying `--set` overrides to them.
//!
//! Lowering asks this registry for every value it reads that has a name; the
//! registry records a [`Parameter`] (name, widget, value, span) and returns
//! the value in effect, which is the override's when one names it. Names:
//!
//! | what | name |
//! | --- | --- |
//! | a `Program` uniform | `uKa`; `Ovals.uKa` when several programs set `uKa` (`uKa` then sets them all) |
//! | a slider inside a uniform array / colour | `uPos[1]`, `uColor.g` |
//! | a `Light i` property | `light0.spotcutoff` (`light0#2.…` for a second `Light 0` line) |
//! | a `Material` / `LightModel` property | `material1.diffuse`, `lightmodel1.ambient` (numbered by occurrence) |
//! | a slider in any other command | `translate2.tx`, `teapot1.granularity`, `rotate1.angle` |
//! | a slider inside a vector property | `light0.position.x`, `material1.diffuse.r` |
//!
//! Names other than uniform names match case-insensitively with `_` and `-`
//! ignored (`light0.spot_cutoff` works).

use glam::Vec4;

use crate::ast::{Scalar, Vector};
use crate::commands::normalize_key;
use crate::diag::{Error, ErrorKind, suggest};
use crate::overrides::{Override, OverrideValue, Overrides};
use crate::scene::{Parameter, UniformValue, Widget};
use crate::source::{Source, Span};

/// How the numbers of a vector are named and shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum VectorKind {
    /// `{r g b [a]}`: components `.r .g .b .a`, a colour picker.
    Color,
    /// A position or direction: `.x .y .z .w`.
    Xyzw,
    /// A uniform array: `[0] [1] …`.
    Array,
}

pub(crate) struct Params<'a> {
    source: &'a Source,
    pub list: Vec<Parameter>,
    overrides: Vec<(Override, bool)>,
    pub errors: Vec<Error>,
    /// What glman reads leniently and shadelab read the same way, each
    /// `file:line:col: what was assumed`.
    pub warnings: Vec<String>,
}

fn matches(o: &Override, name: &str, aliases: &[String], uniform: bool) -> bool {
    let exact = o.name == name || aliases.contains(&o.name);
    exact || (!uniform && normalize_key(&o.name) == normalize_key(name))
}

impl<'a> Params<'a> {
    pub fn new(source: &'a Source, overrides: &Overrides) -> Params<'a> {
        Params {
            source,
            list: Vec::new(),
            overrides: overrides.iter().map(|o| (o.clone(), false)).collect(),
            errors: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// The last override naming this parameter (all matching ones count as used).
    fn take_override(&mut self, name: &str, aliases: &[String], uniform: bool) -> Option<Override> {
        let mut found = None;
        for (o, used) in &mut self.overrides {
            if matches(o, name, aliases, uniform) {
                *used = true;
                found = Some(o.clone());
            }
        }
        found
    }

    /// Records a parameter and returns the value in effect. `lengths` are the
    /// array lengths an override may have (for arrays).
    #[allow(clippy::too_many_arguments)]
    fn register(
        &mut self,
        name: String,
        aliases: Vec<String>,
        widget: Widget,
        written: UniformValue,
        span: Span,
        uniform: bool,
        lengths: &[usize],
    ) -> UniformValue {
        let value = match self.take_override(&name, &aliases, uniform) {
            Some(o) => match coerce(&o.value, &written, lengths) {
                Ok(v) => v,
                Err(message) => {
                    self.errors.push(Error::new(ErrorKind::BadOverride {
                        text: o.text.clone(),
                        message: format!("`{name}` {message}"),
                    }));
                    written.clone()
                }
            },
            None => written.clone(),
        };
        let position = self.source.position(span.start);
        self.list.push(Parameter { name, aliases, widget, value: value.clone(), written, span, position });
        value
    }

    /// The last override named exactly `name` (marked used), for values that
    /// are not parameters of the file (glman's built-in `Timer`).
    pub fn take_named(&mut self, name: &str) -> Option<Override> {
        let mut found = None;
        for (o, used) in &mut self.overrides {
            if o.name == name {
                *used = true;
                found = Some(o.clone());
            }
        }
        found
    }

    /// Records an error about the override typed as `text`.
    pub fn fail_override(&mut self, text: &str, message: &str) {
        self.errors.push(Error::new(ErrorKind::BadOverride { text: text.to_string(), message: message.to_string() }));
    }

    /// Records a warning at `span` of the file: what glman accepts and
    /// shadelab read as glman does.
    pub fn warn(&mut self, span: Span, message: impl std::fmt::Display) {
        let at = self.source.position(span.start);
        self.warnings.push(format!("{}:{}:{}: {message}", self.source.path().display(), at.line, at.column));
    }

    /// Records an error at `span` of the file.
    pub fn fail(&mut self, span: Span, kind: ErrorKind) {
        self.errors.push(Error::at(self.source, span, kind));
    }

    /// A number or slider as a uniform value (`Int` when written as an
    /// integer). Sliders are always parameters; a plain number is one when
    /// `always` is set.
    pub fn scalar_value(
        &mut self,
        name: &str,
        aliases: &[String],
        scalar: &Scalar,
        always: bool,
        uniform: bool,
    ) -> UniformValue {
        let written = if scalar.integer() && scalar.value().abs() < 2e9 {
            UniformValue::Int(scalar.value() as i32)
        } else {
            UniformValue::Float(scalar.value())
        };
        let widget = match scalar {
            Scalar::Slider(s) => Widget::Slider { min: s.min.value, max: s.max.value },
            Scalar::Num(_) if always => Widget::Value,
            Scalar::Num(_) => return written,
        };
        self.register(name.into(), aliases.to_vec(), widget, written, scalar.value_span(), uniform, &[])
    }

    /// [`Params::scalar_value`] as a number.
    pub fn scalar(&mut self, name: &str, aliases: &[String], scalar: &Scalar, always: bool, uniform: bool) -> f32 {
        self.scalar_value(name, aliases, scalar, always, uniform).as_f32().unwrap_or(scalar.value())
    }

    /// A check box or truth word (always a parameter).
    pub fn check(
        &mut self,
        name: &str,
        aliases: &[String],
        value: bool,
        word: Span,
        boxed: bool,
        uniform: bool,
    ) -> bool {
        let widget = if boxed { Widget::CheckBox } else { Widget::Value };
        match self.register(name.into(), aliases.to_vec(), widget, UniformValue::Bool(value), word, uniform, &[]) {
            UniformValue::Bool(b) => b,
            _ => value,
        }
    }

    /// A vector: the whole (when `always`) and each slider in it. Returns the
    /// numbers in effect.
    #[allow(clippy::too_many_arguments)]
    pub fn vector(
        &mut self,
        name: &str,
        aliases: &[String],
        vector: &Vector,
        kind: VectorKind,
        always: bool,
        uniform: bool,
        lengths: &[usize],
    ) -> Vec<f32> {
        let mut values: Vec<f32> = vector.items.iter().map(Scalar::value).collect();
        let whole = if always {
            let (widget, written) = match kind {
                VectorKind::Color => (Widget::ColorPicker, UniformValue::Color(color_of(&values))),
                _ => (Widget::Array, UniformValue::Array(values.clone())),
            };
            let index = self.list.len();
            values = match self.register(name.into(), aliases.to_vec(), widget, written, vector.span, uniform, lengths)
            {
                UniformValue::Color(c) => c.to_array()[..values.len().clamp(3, 4)].to_vec(),
                UniformValue::Array(a) => a,
                _ => values,
            };
            Some(index)
        } else {
            None
        };
        for (i, item) in vector.items.iter().enumerate() {
            if matches!(item, Scalar::Slider(_)) && i < values.len() {
                let suffix = match kind {
                    VectorKind::Color => format!(".{}", ["r", "g", "b", "a"][i.min(3)]),
                    VectorKind::Xyzw => format!(".{}", ["x", "y", "z", "w"][i.min(3)]),
                    VectorKind::Array => format!("[{i}]"),
                };
                let component_aliases: Vec<String> = aliases.iter().map(|a| format!("{a}{suffix}")).collect();
                let v = self.scalar(&format!("{name}{suffix}"), &component_aliases, item, true, uniform);
                // An override of the whole sets this slider too, unless one
                // names the slider itself.
                let whole_replaced = whole.is_some_and(|w| self.list[w].value != self.list[w].written);
                if whole_replaced && v == item.value() {
                    if let Some(component) = self.list.last_mut() {
                        component.value = UniformValue::Float(values[i]);
                    }
                } else {
                    values[i] = v;
                }
            }
        }
        if let Some(index) = whole {
            self.list[index].value = match kind {
                VectorKind::Color => UniformValue::Color(color_of(&values)),
                _ => UniformValue::Array(values.clone()),
            };
        }
        values
    }

    /// Errors for overrides that named nothing, listing every name; errors
    /// at a value an override replaced say so.
    pub fn finish(&mut self) {
        for error in &mut self.errors {
            let Some(at) = error.span() else { continue };
            // The error's span and a replaced value's overlap: an error is at
            // the value itself, or at the slider or vector holding it.
            let replaced = self.list.iter().filter(|p| p.span.start < at.end && at.start < p.span.end);
            if let Some(note) = replaced.filter_map(Parameter::replaced_note).next() {
                error.set_note(note);
            }
        }
        let mut known: Vec<String> = self.list.iter().map(|p| p.name.clone()).collect();
        // A uniform several programs set is known by its bare name too.
        known.extend(self.list.iter().flat_map(|p| p.aliases.iter()).filter(|a| !a.contains('.')).cloned());
        // glman's built-in `Timer` can always be set (`--set Timer=0.5`).
        known.push(crate::scene::TIMER_UNIFORM.to_string());
        known.sort();
        known.dedup();
        let mut candidates = known.clone();
        candidates.extend(self.list.iter().flat_map(|p| p.aliases.iter().cloned()));
        for (o, used) in &self.overrides {
            if !used
                && !self
                    .errors
                    .iter()
                    .any(|e| matches!(e.kind(), ErrorKind::BadOverride { text, .. } if *text == o.text))
            {
                let suggestion = suggest(&o.name, candidates.iter().map(String::as_str));
                self.errors.push(Error::new(ErrorKind::UnknownParameter {
                    name: o.name.clone(),
                    suggestion,
                    known: known.clone(),
                }));
            }
        }
    }
}

/// `[r g b]` or `[r g b a]` (or one grey number) as a colour, alpha 1 by default.
pub(crate) fn color_of(values: &[f32]) -> Vec4 {
    match *values {
        [g] => Vec4::new(g, g, g, 1.0),
        [r, g, b] => Vec4::new(r, g, b, 1.0),
        [r, g, b, a, ..] => Vec4::new(r, g, b, a),
        _ => Vec4::new(0.0, 0.0, 0.0, 1.0),
    }
}

/// Fits an override to the kind of value the file wrote.
fn coerce(value: &OverrideValue, written: &UniformValue, lengths: &[usize]) -> Result<UniformValue, String> {
    match (written, value) {
        (UniformValue::Float(_), OverrideValue::Number(x)) => Ok(UniformValue::Float(*x)),
        (UniformValue::Float(_), _) => Err("takes a number".into()),
        (UniformValue::Int(_), OverrideValue::Number(x)) if x.fract() == 0.0 && x.abs() < 2e9 => {
            Ok(UniformValue::Int(*x as i32))
        }
        (UniformValue::Int(_), OverrideValue::Number(x)) => Ok(UniformValue::Float(*x)),
        (UniformValue::Int(_), _) => Err("takes a number".into()),
        (UniformValue::Bool(_), OverrideValue::Bool(b)) => Ok(UniformValue::Bool(*b)),
        (UniformValue::Bool(_), OverrideValue::Number(x)) if *x == 0.0 || *x == 1.0 => {
            Ok(UniformValue::Bool(*x == 1.0))
        }
        (UniformValue::Bool(_), _) => Err("takes true or false".into()),
        (UniformValue::Color(_), OverrideValue::Number(g)) => Ok(UniformValue::Color(color_of(&[*g]))),
        (UniformValue::Color(_), OverrideValue::Numbers(n)) if (3..=4).contains(&n.len()) => {
            Ok(UniformValue::Color(color_of(n)))
        }
        (UniformValue::Color(_), _) => Err("takes a colour r,g,b or r,g,b,a".into()),
        (UniformValue::Array(a), value) => {
            let numbers = match value {
                OverrideValue::Number(x) => vec![*x],
                OverrideValue::Numbers(n) => n.clone(),
                OverrideValue::Bool(_) => Vec::new(),
            };
            let own = [a.len()];
            let allowed = if lengths.is_empty() { &own[..] } else { lengths };
            if allowed.contains(&numbers.len()) {
                Ok(UniformValue::Array(numbers))
            } else {
                let allowed: Vec<String> = allowed.iter().map(|n| n.to_string()).collect();
                Err(format!("takes {} numbers separated by commas", allowed.join(" or ")))
            }
        }
    }
}
