//! Diagnosis: naga's errors in the user's words and at the user's line. A
//! parse or validation error and the output offset naga gives in; an
//! [`Error`] at the user's file, line and column out, worded for someone
//! who wrote desktop GLSL (which built-in form a call missed, which token
//! was expected, what a type mismatch means).

use super::emit::MappedText;
use super::scan::StageEdits;
use crate::Error;

/// A naga parse error in words a glman user knows.
pub(super) fn explain_parse(kind: &naga::front::glsl::ErrorKind) -> String {
    use naga::front::glsl::ErrorKind;
    match kind {
        ErrorKind::UnknownVariable(name) if name.starts_with("gl_") => {
            format!("unknown variable `{name}` (not a built-in shadelab provides)")
        }
        ErrorKind::UnknownVariable(name) => format!("unknown variable `{name}`"),
        ErrorKind::UnknownType(name) => format!("unknown type `{name}`"),
        ErrorKind::UnknownField(name) => format!("unknown field `{name}`"),
        ErrorKind::VariableAlreadyDeclared(name) => format!("`{name}` is already declared"),
        ErrorKind::NotImplemented(what) => format!("not supported by naga's GLSL front end: {what}"),
        ErrorKind::SemanticError(message) if message.starts_with("Unknown function '") => {
            let name = message.trim_start_matches("Unknown function '").trim_end_matches('\'');
            match BUILTIN_SIGNATURES.iter().find(|(n, _)| *n == name) {
                Some((_, signature)) => {
                    format!("no form of the built-in `{name}` takes these arguments: it is `{signature}`")
                }
                None => format!(
                    "unknown function `{name}`, or no form of it takes these arguments (check their number and types)"
                ),
            }
        }
        ErrorKind::InvalidToken(found, expected) => {
            use naga::front::glsl::ExpectedToken;
            let expected: Vec<String> = expected
                .iter()
                .map(|e| match e {
                    ExpectedToken::Token(t) => token_text(t),
                    ExpectedToken::TypeName => "a type".into(),
                    ExpectedToken::Identifier => "a name".into(),
                    ExpectedToken::IntLiteral => "an integer".into(),
                    ExpectedToken::FloatLiteral => "a number".into(),
                    ExpectedToken::BoolLiteral => "`true` or `false`".into(),
                    ExpectedToken::Eof => "the end of the file".into(),
                })
                .collect();
            let missing_semicolon = expected.iter().any(|e| e == "`;`");
            let hint =
                if missing_semicolon { " (is a `;` missing at the end of the statement before it?)" } else { "" };
            format!("expected {}, found {}{hint}", expected.join(" or "), token_text(found))
        }
        other => other.to_string(),
    }
}

/// The GLSL built-in functions shaders call most, as a message shows them
/// when a call matches none of their forms.
const BUILTIN_SIGNATURES: &[(&str, &str)] = &[
    ("reflect", "reflect(I, N), I and N of one vector type"),
    ("refract", "refract(I, N, eta), I and N of one vector type, eta a float"),
    ("dot", "dot(x, y), x and y of one type"),
    ("cross", "cross(x, y), both vec3"),
    ("normalize", "normalize(x)"),
    ("length", "length(x)"),
    ("distance", "distance(p0, p1)"),
    ("max", "max(x, y), y of x's type or a float"),
    ("min", "min(x, y), y of x's type or a float"),
    ("clamp", "clamp(x, minVal, maxVal)"),
    ("mix", "mix(x, y, a), x and y of one type"),
    ("step", "step(edge, x)"),
    ("smoothstep", "smoothstep(edge0, edge1, x)"),
    ("pow", "pow(x, y), x and y of one type"),
    ("mod", "mod(x, y)"),
    (
        "texture",
        "texture(sampler, coordinate): a vec2 for a sampler2D, a vec3 for a sampler3D or samplerCube \
                 (texture2D, texture3D and textureCube read as texture)",
    ),
];

/// A GLSL token as a message names it: punctuation quoted, a name quoted,
/// the others by kind.
fn token_text(token: &naga::front::glsl::TokenValue) -> String {
    use naga::front::glsl::TokenValue as T;
    let punctuation = match token {
        T::Identifier(name) => return format!("`{name}`"),
        T::FloatConstant(_) | T::IntConstant(_) => return "a number".into(),
        T::BoolConstant(b) => return format!("`{b}`"),
        T::TypeName(_) => return "a type name".into(),
        T::Assign => "=",
        T::Comma => ",",
        T::Semicolon => ";",
        T::Colon => ":",
        T::Dot => ".",
        T::LeftBrace => "{",
        T::RightBrace => "}",
        T::LeftParen => "(",
        T::RightParen => ")",
        T::LeftBracket => "[",
        T::RightBracket => "]",
        T::LeftAngle => "<",
        T::RightAngle => ">",
        T::Plus => "+",
        T::Dash => "-",
        T::Star => "*",
        T::Slash => "/",
        T::Question => "?",
        other => return format!("`{}`", format!("{other:?}").to_lowercase()),
    };
    format!("`{punctuation}`")
}

/// A naga validation message, with the plain words for the common cases
/// first (naga's own text, which names IR handles, follows).
pub(super) fn explain_validation(message: &str) -> String {
    let plain = if message.contains("doesn't match the type stored in") {
        Some(
            "type mismatch: the value assigned has a different type than the variable (GLSL does not convert vectors implicitly)",
        )
    } else if message.contains("Argument") && message.contains("type") {
        Some("an argument has the wrong type for this function")
    } else if message.contains("NonHostShareable") || message.contains("host-shareable") {
        Some("this type cannot be stored in a uniform block")
    } else {
        None
    };
    match plain {
        Some(plain) => format!("{plain} (naga: {message})"),
        None => format!("naga validation: {message}"),
    }
}

/// An error at output byte `at`, mapped back to the user's file: a byte of
/// generated text maps to the nearest user byte on its output line.
pub(super) fn located(s: &StageEdits, out: &MappedText, at: Option<usize>, message: String) -> Error {
    let origin = at.and_then(|at| {
        let at = at.min(out.origin.len().saturating_sub(1));
        let line_start = out.text[..at].rfind('\n').map_or(0, |p| p + 1);
        let line_end = out.text[at..].find('\n').map_or(out.text.len(), |p| at + p);
        out.origin[at]
            .or_else(|| out.origin[line_start..at].iter().rev().find_map(|o| *o))
            .or_else(|| out.origin[at..line_end].iter().find_map(|o| *o))
    });
    match origin {
        Some(offset) => Error::at(s.source, offset, message),
        None => match s.main_at {
            // Generated code (the prelude or the entry point) can only fail
            // when the user's names collide with it.
            Some(main) => Error::at(
                s.source,
                main,
                format!(
                    "{message} (in code shadelab generates; a name of yours may collide with `shadelab_…` or `Shadelab…`)"
                ),
            ),
            None => Error::without_location(&s.source.path, message),
        },
    }
}
