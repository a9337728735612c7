//! The corpus of broken shader pairs (`tests/broken/`): each must fail with
//! an error in the right file, on the right line (and, where given, column),
//! with a message that names the problem — and never panic.

mod common;

/// (pair, file extension the error must be in, line, column or 0 for any, message fragment)
const CASES: &[(&str, &str, u32, u32, &str)] = &[
    ("attribute-in-fragment", "frag", 6, 24, "`aNormal` is a vertex attribute"),
    ("bad-version", "vert", 1, 10, "unknown GLSL version `999`"),
    ("builtin-wrong-type", "vert", 2, 14, "`uNormalMatrix` is glman's built-in mat3"),
    ("column-after-renames", "vert", 6, 62, "unknown variable `uOffset`"),
    ("constant-nan", "frag", 6, 6, "out of valid range (somewhere in this stage: naga does not say where)"),
    ("error-in-moved-initializer", "vert", 5, 41, "unknown variable `uLightZ`"),
    ("frag-color-and-output", "frag", 3, 10, "would both be output 0"),
    ("frag-data-index", "frag", 5, 5, "only `gl_FragData[0]` is supported"),
    ("gl-color-unwritten", "frag", 5, 20, "never writes `gl_FrontColor`"),
    ("interface-block", "vert", 2, 1, "interface blocks"),
    ("interpolation-mismatch", "frag", 2, 23, "is `noperspective` here but `flat` in the vertex shader"),
    (
        "missing-semicolon",
        "frag",
        7,
        5,
        "expected `,` or `;`, found `fFragColor` (is a `;` missing at the end of the statement before it?)",
    ),
    ("no-main", "frag", 7, 1, "has no `void main()`"),
    ("sampler-parameter", "frag", 5, 14, "a `sampler2D` can only be a uniform"),
    ("shadow-sampler", "frag", 2, 9, "`sampler2DShadow` uniforms are not supported"),
    ("type-error", "frag", 7, 18, "type mismatch"),
    ("unclosed-brace", "frag", 5, 1, "`{` is never closed"),
    ("uniform-array", "vert", 2, 15, "uniform arrays (`uWeights[]`) need a length from 1 to 256"),
    ("uniform-type-conflict", "frag", 2, 14, "uniform `uK` is `vec3` here but `float`"),
    ("unknown-attribute", "vert", 2, 9, "`aWobble` is not an attribute shadelab feeds"),
    ("unknown-variable", "frag", 6, 53, "unknown variable `vColour`"),
    ("unsupported-builtin", "frag", 5, 20, "the compatibility built-in `gl_Fog` is not supported"),
    ("varying-type-mismatch", "frag", 2, 9, "varying `vNormal` is `vec4` here but `vec3` in the vertex shader"),
    ("varying-unlinked", "frag", 3, 9, "fragment input `vECpos` is not linked"),
    ("wrong-argument-type", "frag", 6, 15, "no form of the built-in `dot` takes these arguments: it is `dot(x, y)"),
];

#[test]
fn broken_pairs_fail_where_they_are_broken() {
    let mut failures = Vec::new();
    for &(name, ext, line, column, fragment) in CASES {
        let (v, f) = common::pair("broken", name);
        let result = std::panic::catch_unwind(|| shadelab_glsl::translate(&v, &f));
        let error = match result {
            Err(_) => {
                failures.push(format!("{name}: the translator panicked"));
                continue;
            }
            Ok(Ok(_)) => {
                failures.push(format!("{name}: translated without an error"));
                continue;
            }
            Ok(Err(e)) => e,
        };
        let rendered = error.to_string();
        let ok_file = error.file.extension().and_then(|e| e.to_str()) == Some(ext);
        let ok_line = error.line == line;
        let ok_column = column == 0 || error.column == column;
        let ok_message = error.message.contains(fragment);
        // The offending line is shown, and it is the user's line.
        let source = if ext == "vert" { &v } else { &f };
        let ok_shown = error.line == 0
            || source.text.lines().nth(error.line as usize - 1).map(str::trim_end) == Some(error.source_line.as_str());
        if !(ok_file && ok_line && ok_column && ok_message && ok_shown) {
            failures.push(format!("{name}: expected {ext}:{line}:{column} containing {fragment:?}, got:\n{rendered}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn every_broken_pair_has_a_case() {
    let names = common::pair_names("broken");
    let cases: Vec<&str> = CASES.iter().map(|c| c.0).collect();
    assert_eq!(names, cases);
}

#[test]
fn errors_render_file_line_column_and_the_line() {
    let (v, f) = common::pair("broken", "unknown-variable");
    let e = shadelab_glsl::translate(&v, &f).unwrap_err();
    let text = e.to_string();
    let first = text.lines().next().unwrap();
    assert!(first.ends_with("unknown-variable.frag:6:53: unknown variable `vColour`"), "{text}");
    assert!(text.contains(" 6 |     fFragColor = vec4( normalize( vNormal ), 1. ) * vColour;"), "{text}");
    let caret = text.lines().last().unwrap();
    assert_eq!(caret.find('^'), text.lines().nth(1).unwrap().find("vColour"), "{text}");
}

#[test]
fn garbage_never_panics() {
    // Fragments of shaders, cut anywhere, give errors and not panics.
    let (v, f) = common::pair("corpus", "course-ads-perfragment");
    for cut in (0..f.text.len()).step_by(7) {
        if !f.text.is_char_boundary(cut) {
            continue;
        }
        let broken = shadelab_glsl::Source::new(&f.path, &f.text[..cut]);
        let result = std::panic::catch_unwind(|| shadelab_glsl::translate(&v, &broken));
        assert!(result.is_ok(), "panicked on the fragment shader cut at byte {cut}");
    }
    for text in ["", "#", "#version", "}", "{", "uniform", "uniform float", "in", "void main() { gl_FragData[", "/*"] {
        let broken = shadelab_glsl::Source::new("x.frag", text);
        let result = std::panic::catch_unwind(|| shadelab_glsl::translate(&v, &broken));
        assert!(matches!(result, Ok(Err(_))), "{text:?} did not give an error");
    }
}
