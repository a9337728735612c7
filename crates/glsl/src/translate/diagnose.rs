//! Diagnosis: naga's errors in the user's words and at the user's line. A
//! parse or validation error and the output offset naga gives in; an
//! [`Error`] at the user's file, line and column out, worded for someone
//! who wrote desktop GLSL (which built-in form a call missed, which token
//! was expected, what a type mismatch means).

use super::edits::StageEdits;
use super::emit::MappedText;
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
        ErrorKind::SemanticError(message) if message.ends_with("cannot be in the left hand side") => {
            "this cannot be assigned to: the left of `=`, and an `out` or `inout` argument, must be a variable".into()
        }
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
        other => without_dumps(&other.to_string()),
    }
}

/// naga's text with its dumps of its own expressions (`HirExpr { … }`,
/// `Span { … }`) said as "this expression", and its IR handles dropped.
fn without_dumps(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = ["HirExpr {", "Span {"].iter().filter_map(|d| rest.find(d)).min() {
        out.push_str(&rest[..at]);
        let mut depth = 0;
        let end = rest[at..].char_indices().find_map(|(k, c)| {
            match c {
                '{' => depth += 1,
                '}' if depth == 1 => return Some(at + k + 1),
                '}' => depth -= 1,
                _ => {}
            }
            None
        });
        out.push_str("this expression");
        rest = end.map_or("", |e| &rest[e..]);
    }
    out.push_str(rest);
    without_handles(&literal_values(&out))
}

/// naga's dumps of literals (`Literal(F64(0.5))`, with a space before it
/// inside quotes) said as their values (`0.5`).
fn literal_values(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("Literal(") {
        let inner = &rest[at + "Literal(".len()..];
        let value = inner.find('(').zip(inner.find("))")).filter(|(open, close)| open < close);
        let Some((open, close)) = value else { break };
        out.push_str(rest[..at].strip_suffix(' ').unwrap_or(&rest[..at]));
        out.push_str(&inner[open + 1..close]);
        rest = &inner[close + 2..];
    }
    out.push_str(rest);
    out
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

/// A naga validation message in a GLSL user's words: the common cases
/// said plainly, the rest with naga's IR handles (`[45]`, `Some([2])`) and
/// IR type dumps turned into GLSL, never naga's own framing.
pub(super) fn explain_validation(message: &str) -> String {
    let (function, detail) = split_function(message);
    let variable = quoted_after(detail, "Local variable ");
    let plain = if detail.contains("doesn't match the type stored in") {
        "type mismatch: the value assigned has a different type than the variable (GLSL does not convert vectors implicitly)".to_string()
    } else if detail.contains("The `return` expression") {
        "the value returned is not of the function's return type (GLSL converts an int to a float, but no other type)"
            .to_string()
    } else if detail.contains("Initializer doesn't match the variable type") {
        let name = variable.map_or(String::new(), |v| format!(" of `{v}`"));
        format!("the initial value{name} is not of its type (write the conversion, e.g. `int(1.5)`)")
    } else if detail.contains("Accessing with index") {
        "an index must be an int: write `int(…)` around it".to_string()
    } else if let Some(operation) = operation_types(detail) {
        operation
    } else if detail.contains("Argument") && detail.contains("type") {
        "an argument has the wrong type for this function".to_string()
    } else if detail.contains("NonHostShareable") || detail.contains("host-shareable") {
        "this type cannot be stored in a uniform block".to_string()
    } else {
        format!("this is not valid GLSL: {}", without_handles(detail))
    };
    match function {
        Some(name) => format!("{plain} (in `{name}`)"),
        None => plain,
    }
}

/// `Function [0] 'f' is invalid: rest` as the function's name (the user's
/// `main` for the renamed one) and the rest.
fn split_function(message: &str) -> (Option<String>, &str) {
    let Some(rest) = message.strip_prefix("Function ") else { return (None, message) };
    let name = quoted_after(rest, "");
    let detail = rest.split_once("is invalid: ").map_or(rest, |(_, d)| d);
    (name.map(|n| if n == super::names::USER_MAIN { "main".into() } else { n }), detail)
}

/// The text between the first pair of `'` after `prefix`.
fn quoted_after(text: &str, prefix: &str) -> Option<String> {
    let after = &text[text.find(prefix)? + prefix.len()..];
    let (_, rest) = after.split_once('\'')?;
    Some(rest.split_once('\'')?.0.to_string())
}

/// `Operation Multiply can't work with [45] (of type …) and [51] (of type …)`
/// as `` `*` cannot combine a vec4 and a mat3 ``.
fn operation_types(detail: &str) -> Option<String> {
    let operation = detail.split("Operation ").nth(1)?.split_whitespace().next()?;
    let symbol = match operation {
        "Add" => "+",
        "Subtract" => "-",
        "Multiply" => "*",
        "Divide" => "/",
        "Modulo" => "%",
        "Equal" => "==",
        "NotEqual" => "!=",
        "Less" => "<",
        "LessEqual" => "<=",
        "Greater" => ">",
        "GreaterEqual" => ">=",
        "LogicalAnd" => "&&",
        "LogicalOr" => "||",
        other => other,
    };
    let types: Vec<String> = detail.split("(of type ").skip(1).map(glsl_type).collect();
    match types.as_slice() {
        [a, b] => Some(format!("`{symbol}` cannot combine a {a} and a {b}")),
        _ => None,
    }
}

/// The GLSL name of naga's `Vector { size: Quad, scalar: Scalar { kind: Float, … } }`.
fn glsl_type(dump: &str) -> String {
    let kind = |prefix_float: &'static str| match () {
        _ if dump.contains("Sint") => ("int", "ivec"),
        _ if dump.contains("Uint") => ("uint", "uvec"),
        _ if dump.contains("Bool") => ("bool", "bvec"),
        _ => ("float", prefix_float),
    };
    let size = |key: &str| {
        let word = dump.split(key).nth(1)?.split([',', ' ', '}']).find(|w| !w.is_empty())?;
        Some(match word {
            "Bi" => 2,
            "Tri" => 3,
            _ => 4,
        })
    };
    if dump.starts_with("Matrix") {
        let (c, r) = (size("columns: ").unwrap_or(4), size("rows: ").unwrap_or(4));
        return if c == r { format!("mat{c}") } else { format!("mat{c}x{r}") };
    }
    let (scalar, vector) = kind("vec");
    match dump.starts_with("Vector").then(|| size("size: ")).flatten() {
        Some(n) => format!("{vector}{n}"),
        None => scalar.to_string(),
    }
}

/// naga's text without its IR handles (`[45]`, `Some([2])`).
fn without_handles(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('[') {
        let close = rest[open..].find(']').map(|c| open + c);
        let inside = close.map(|c| &rest[open + 1..c]);
        if let (Some(close), Some(inside)) = (close, inside)
            && !inside.is_empty()
            && inside.bytes().all(|b| b.is_ascii_digit())
        {
            let before = rest[..open].strip_suffix("Some(").unwrap_or(&rest[..open]);
            out.push_str(before.trim_end());
            rest = rest[close + 1..].strip_prefix(')').unwrap_or(&rest[close + 1..]);
            continue;
        }
        out.push_str(&rest[..=open]);
        rest = &rest[open + 1..];
    }
    out.push_str(rest);
    out.split_whitespace().collect::<Vec<_>>().join(" ")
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
    match (origin, s.main_at) {
        (Some(offset), _) => Error::at(s.source, offset, message),
        // Generated code (the prelude or the entry point) can only fail
        // when the user's names collide with it.
        (None, Some(main)) if at.is_some() => Error::at(
            s.source,
            main,
            format!(
                "{message} (in code shadelab generates; a name of yours may collide with `shadelab_…` or `Shadelab…`)"
            ),
        ),
        // naga gave no place (its constant evaluator does not): the
        // shader's `main` stands for the whole stage.
        (None, Some(main)) => {
            Error::at(s.source, main, format!("{message} (somewhere in this stage: naga does not say where)"))
        }
        (None, None) => Error::without_location(&s.source.path, message),
    }
}
