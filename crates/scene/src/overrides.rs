//! `--set name=value`: values typed on the command line that replace those
//! of the file.
//!
//! An override is recorded as typed ([`Override`]) and only resolved during
//! lowering, when the scene's parameters are known: a name that matches no
//! parameter is an error listing those that exist, and a value of the wrong
//! shape (a colour for a number) is an error naming what the parameter
//! takes. Values outside a slider's range are allowed (glman's sliders stop
//! at their ends, but a typed value need not); NaN and infinities are not.

use std::str::FromStr;

use crate::diag::{Error, ErrorKind};

/// The value of an override, as typed.
#[derive(Debug, Clone, PartialEq)]
pub enum OverrideValue {
    /// `0.5`, `-2`, `1e-3`.
    Number(f32),
    /// `r,g,b[,a]` or `x,y,z[,w]`: two or more numbers separated by commas.
    Numbers(Vec<f32>),
    /// `true` or `false`.
    Bool(bool),
}

impl std::fmt::Display for OverrideValue {
    /// As typed on the command line: `0.5`, `1,0.5,0`, `true`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OverrideValue::Number(x) => write!(f, "{x}"),
            OverrideValue::Numbers(n) => {
                let parts: Vec<String> = n.iter().map(f32::to_string).collect();
                f.write_str(&parts.join(","))
            }
            OverrideValue::Bool(b) => write!(f, "{b}"),
        }
    }
}

/// One `name=value` item.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The parameter's name (`uKa`, `light0.spotcutoff`, `Ovals.uKa`).
    pub name: String,
    /// The value.
    pub value: OverrideValue,
    /// The item as typed, for messages.
    pub text: String,
}

fn bad(text: &str, message: impl Into<String>) -> Error {
    Error::new(ErrorKind::BadOverride { text: text.to_string(), message: message.into() })
}

fn number(text: &str, item: &str) -> Result<f32, Error> {
    let value: f32 = text.trim().parse().map_err(|_| bad(item, format!("`{}` is not a number", text.trim())))?;
    if value.is_finite() { Ok(value) } else { Err(bad(item, format!("`{}` is not a finite number", text.trim()))) }
}

impl FromStr for Override {
    type Err = Error;

    /// Parses `name=value`.
    fn from_str(text: &str) -> Result<Override, Error> {
        let Some((name, value)) = text.split_once('=') else {
            return Err(bad(text, "expected name=value"));
        };
        let name = name.trim();
        let value = value.trim();
        if name.is_empty() {
            return Err(bad(text, "the name before `=` is empty"));
        }
        if value.is_empty() {
            return Err(bad(text, "the value after `=` is empty"));
        }
        let value = match value.to_ascii_lowercase().as_str() {
            "true" => OverrideValue::Bool(true),
            "false" => OverrideValue::Bool(false),
            _ if value.contains(',') => {
                OverrideValue::Numbers(value.split(',').map(|part| number(part, text)).collect::<Result<_, _>>()?)
            }
            _ if value.parse::<f32>().is_err() => {
                let message =
                    format!("`{value}` is not a number, `true`/`false` (a check box) or numbers like `1,.5,0`");
                return Err(bad(text, message));
            }
            _ => OverrideValue::Number(number(value, text)?),
        };
        Ok(Override { name: name.to_string(), value, text: text.to_string() })
    }
}

/// Every `--set` item of one command line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Overrides {
    items: Vec<Override>,
}

impl Overrides {
    /// No overrides.
    pub fn new() -> Overrides {
        Overrides::default()
    }

    /// Parses `name=value` items, reporting every bad one.
    pub fn parse<I, S>(items: I) -> Result<Overrides, Error>
    where
        I: IntoIterator<Item = S>,
        S: AsRef<str>,
    {
        let mut overrides = Overrides::new();
        let mut errors = Vec::new();
        for item in items {
            match item.as_ref().parse::<Override>() {
                Ok(o) => overrides.push(o),
                Err(e) => errors.push(e),
            }
        }
        match Error::combine(errors) {
            Some(error) => Err(error),
            None => Ok(overrides),
        }
    }

    /// Adds one override; a later one for the same name wins.
    pub fn push(&mut self, item: Override) {
        self.items.push(item);
    }

    /// Adds `name = value`.
    pub fn set(&mut self, name: impl Into<String>, value: OverrideValue) {
        let name = name.into();
        let text = format!("{name}={value}");
        self.items.push(Override { name, value, text });
    }

    /// The overrides in the order given.
    pub fn iter(&self) -> impl Iterator<Item = &Override> {
        self.items.iter()
    }

    /// How many there are.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms() {
        assert_eq!("uKa=.5".parse::<Override>().unwrap().value, OverrideValue::Number(0.5));
        assert_eq!("c = 1,0.5,0".parse::<Override>().unwrap().value, OverrideValue::Numbers(vec![1.0, 0.5, 0.0]));
        assert_eq!("on=TRUE".parse::<Override>().unwrap().value, OverrideValue::Bool(true));
        assert_eq!("x=nan".parse::<Override>().unwrap_err().to_string(), "--set x=nan: `nan` is not a finite number");
        assert_eq!("x".parse::<Override>().unwrap_err().to_string(), "--set x: expected name=value");
        assert_eq!("x=1,a".parse::<Override>().unwrap_err().to_string(), "--set x=1,a: `a` is not a number");
        assert_eq!(
            "uFlat=yes".parse::<Override>().unwrap_err().to_string(),
            "--set uFlat=yes: `yes` is not a number, `true`/`false` (a check box) or numbers like `1,.5,0`"
        );
        assert!(Overrides::parse(["a=1", "b", "c=inf"]).unwrap_err().count() == 2);
    }
}
