//! The scan: one stage's tokens in, a [`StageEdits`] out — what the stage
//! declares (inputs, outputs, uniforms, samplers, globals, each function's
//! locals) and the edits planned for its tokens.
//!
//! It walks the top level (brace depth 0) statement by statement: function
//! definitions are noted here (the user's `main` is renamed), declarations
//! go to [`super::declare`]. Directives are read first by
//! [`super::preprocess`], so code in an inactive `#if` arm is never seen.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::ops::Range;

use super::edits::{Edit, FunctionScope, GeometryLayout, StageEdits, StageKind};
use super::names::{USER_MAIN, is_builtin_type};
use super::{declare, preprocess};
use crate::lex::{self, Kind};
use crate::{Error, Source};

/// Scans one stage: reads its directives, classifies the top-level
/// statements and plans the edits.
pub(super) fn scan(source: &Source, stage: StageKind, compute: bool) -> Result<StageEdits<'_>, Error> {
    let mut s = StageEdits {
        source,
        stage,
        compute,
        geometry: GeometryLayout::default(),
        tokens: lex::tokenize(&source.text),
        edits: HashMap::new(),
        defines: HashMap::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        uniforms: Vec::new(),
        samplers: Vec::new(),
        initializers: Vec::new(),
        moved: HashSet::new(),
        globals: HashSet::new(),
        scopes: Vec::new(),
        implicit_attributes: Vec::new(),
        declared_attributes: Vec::new(),
        uses_frag_color: false,
        uses_surface: false,
        uses_point_size: false,
        uses_frag_coord: false,
        uses_derivatives: BTreeSet::new(),
        gl_varyings: Vec::new(),
        main_at: None,
        unused: HashSet::new(),
        written_inputs: HashSet::new(),
        warnings: Vec::new(),
    };
    // A byte-order mark (editors on Windows write one) is no GLSL.
    if source.text.starts_with('\u{feff}') {
        s.edits.insert(0, Edit::Drop);
    }
    preprocess::directives(&mut s)?;
    refuse_reserved_names(&s)?;
    // The significant code tokens that are compiled, by index into `s.tokens`.
    let code: Vec<usize> = (0..s.tokens.len())
        .filter(|&i| s.tokens[i].significant() && !s.tokens[i].directive && !s.edits.contains_key(&i))
        .collect();
    let mut bodies = Vec::new();
    let mut k = 0;
    while k < code.len() {
        k = top_level(&mut s, &code, k, &mut bodies)?;
    }
    s.scopes = bodies.iter().map(|body| function_scope(&s, &code, body.clone())).collect();
    for body in &bodies {
        convert_float_returns(&mut s, &code, body.clone());
        inline_local_constants(&mut s, &code, body.clone());
    }
    if s.main_at.is_none() {
        let last = s.tokens.iter().rev().find(|t| t.significant()).map_or(0, |t| t.start);
        return Err(Error::at(source, last, format!("the {} shader has no `void main()`", s.stage_name())));
    }
    Ok(s)
}

/// Names starting `shadelab_` or `Shadelab` are the translator's.
fn refuse_reserved_names(s: &StageEdits) -> Result<(), Error> {
    let reserved = s.tokens.iter().enumerate().find(|(i, t)| {
        t.kind == Kind::Ident && !s.edits.contains_key(i) && {
            let word = t.text(&s.source.text);
            word.starts_with("shadelab_") || word.starts_with("Shadelab")
        }
    });
    match reserved {
        Some((i, _)) => Err(s.err(
            i,
            format!("`{}`: names starting with `shadelab_` or `Shadelab` are reserved for the translator", s.text(i)),
        )),
        None => Ok(()),
    }
}

/// Handles the top-level statement starting at `code[k]`; returns the index
/// after it. A function definition's span (in `code`) goes to `bodies`.
fn top_level(s: &mut StageEdits, code: &[usize], k: usize, bodies: &mut Vec<Range<usize>>) -> Result<usize, Error> {
    // Find the statement's end: a `;` at depth 0, or a function body.
    if s.text(code[k]) == ";" {
        // A stray `;` at file scope (`};` after a function): drivers accept it.
        s.edits.insert(code[k], Edit::Drop);
        return Ok(k + 1);
    }
    let mut m = k;
    let mut has_struct = false;
    let mut has_initializer = false;
    while m < code.len() {
        match s.text(code[m]) {
            ";" => break,
            "=" => has_initializer = true,
            // A C-style initializer list (`vec4 Red = { 1., 0., 0., 1. };`, GLSL 4.20).
            "{" if has_initializer => m = s.matching(code, m)?,
            "struct" => has_struct = true,
            "(" | "[" => m = s.matching(code, m)?,
            "{" => {
                let end = s.matching(code, m)?;
                let words: Vec<&str> = code[k..m].iter().map(|&i| s.text(i)).collect();
                if has_struct {
                    // A struct definition: `struct S { … } [declarators];`
                    if let Some(p) = words.iter().position(|w| *w == "struct")
                        && let Some(name) = words.get(p + 1)
                    {
                        s.globals.insert(name.to_string());
                    }
                    m = end;
                } else if words.last() != Some(&")") {
                    // `uniform Name {`: a function header always ends with `)`.
                    let storage = words.first().copied().unwrap_or("");
                    return Err(s.err(
                        code[k],
                        format!(
                            "interface blocks (`{storage} Name {{ … }}`) are not supported: declare loose uniforms, ins and outs"
                        ),
                    ));
                } else {
                    function(s, code, k, m)?;
                    bodies.push(k..end + 1);
                    return Ok(end + 1);
                }
            }
            "}" => return Err(s.err(code[m], "unmatched `}`")),
            _ => {}
        }
        m += 1;
    }
    if m >= code.len() {
        let last = code[code.len() - 1];
        return Err(Error::at(s.source, s.tokens[last].end, "expected `;` after this declaration"));
    }
    declare::declaration(s, code, k, m)?;
    Ok(m + 1)
}

/// A function definition whose body opens at `code[brace]`: its name is a
/// global, but for `main`, which is renamed.
fn function(s: &mut StageEdits, code: &[usize], k: usize, brace: usize) -> Result<(), Error> {
    // `type name ( params )`: the name is the token before the first `(`.
    let Some(paren) = (k..brace).find(|&m| s.text(code[m]) == "(") else {
        return Err(s.err(code[k], "expected a declaration or a function definition"));
    };
    if paren == k {
        return Err(s.err(code[k], "expected a function name before `(`"));
    }
    let name_tok = code[paren - 1];
    let name = s.text(name_tok).to_string();
    if name == "main" {
        s.main_at = Some(s.tokens[name_tok].start);
        s.edits.insert(name_tok, Edit::Text(USER_MAIN.to_string()));
    } else {
        s.globals.insert(name);
    }
    Ok(())
}

/// In a function that returns `float`, each `return expr;` becomes
/// `return float(expr);`: GLSL 1.20 converts an int there implicitly
/// (`return 0;`, GLSL 4.60 §4.1.10), naga does not.
fn convert_float_returns(s: &mut StageEdits, code: &[usize], span: Range<usize>) {
    let Some(open) = span.clone().find(|&m| s.text(code[m]) == "(") else { return };
    if open < 2 || s.text(code[open - 2]) != "float" {
        return;
    }
    let mut m = open;
    while m < span.end {
        if s.text(code[m]) == "return" && code.get(m + 1).is_some_and(|&i| s.text(i) != ";") {
            let mut depth = 0i32;
            let end = (m + 1..span.end).find(|&e| {
                match s.text(code[e]) {
                    "(" | "[" => depth += 1,
                    ")" | "]" => depth -= 1,
                    ";" if depth == 0 => return true,
                    _ => {}
                }
                false
            });
            if let Some(end) = end {
                let value = s.text(code[m + 1]);
                if end == m + 2 && value.bytes().all(|b| b.is_ascii_digit()) {
                    let message = format!(
                        "`return {value};` in a float function: the int reads as a float, as NVIDIA's and AMD's \
                         drivers read it (GLSL asks for `{value}.`)"
                    );
                    s.warnings.push(s.err(code[m + 1], message));
                }
                s.edits.insert(code[m], Edit::Text("return float(".into()));
                s.edits.insert(code[end], Edit::Text(");".into()));
                m = end;
            }
        }
        m += 1;
    }
}

/// A local `const int N = 4;` stands for its number wherever the function
/// uses it after its declaration: drivers take it as an array length
/// (`float a[N];`, GLSL 4.60 §4.3.3), naga takes only a global one.
fn inline_local_constants(s: &mut StageEdits, code: &[usize], span: Range<usize>) {
    let texts =
        |m: usize, n: usize| -> Vec<&str> { code[m..(m + n).min(span.end)].iter().map(|&i| s.text(i)).collect() };
    let mut constants: Vec<(usize, String, String)> = Vec::new();
    for m in span.clone() {
        if let ["const", "int", name, "=", number, ";"] = texts(m, 6).as_slice()
            && s.tokens[code[m + 4]].kind == Kind::Number
            && number.bytes().all(|b| b.is_ascii_digit())
        {
            constants.push((m + 5, name.to_string(), number.to_string()));
        }
    }
    for (after, name, number) in constants {
        for m in after..span.end {
            let i = code[m];
            let member = m > 0 && s.text(code[m - 1]) == ".";
            if s.tokens[i].kind == Kind::Ident && !member && !s.edits.contains_key(&i) && s.text(i) == name {
                s.edits.insert(i, Edit::Text(number.clone()));
            }
        }
    }
}

/// The parameters and locals of the function definition `code[span]`:
/// every `TYPE name` where TYPE is a built-in type or a struct of the
/// shader, and the name is no member (`.name`) or call (`name(`).
fn function_scope(s: &StageEdits, code: &[usize], span: Range<usize>) -> FunctionScope {
    let Some(open) = span.clone().find(|&m| s.text(code[m]) == "(") else {
        return FunctionScope { tokens: code[span.start]..code[span.end - 1] + 1, names: HashSet::new() };
    };
    let mut names = HashSet::new();
    for m in open + 1..span.end {
        let i = code[m];
        if s.tokens[i].kind != Kind::Ident {
            continue;
        }
        let ty = s.text(code[m - 1]);
        let before = if m >= 2 { s.text(code[m - 2]) } else { "" };
        let next = code.get(m + 1).map_or("", |&j| s.text(j));
        if (is_builtin_type(ty) || s.globals.contains(ty)) && before != "." && next != "(" {
            names.insert(s.text(i).to_string());
        }
    }
    FunctionScope { tokens: code[span.start]..code[span.end - 1] + 1, names }
}
