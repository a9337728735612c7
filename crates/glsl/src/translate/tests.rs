//! Unit tests of the translator's passes, on small shader pairs.

use super::declare::fill_initializer;
use super::names::is_builtin_type;
use super::translate;
use crate::{Attribute, AttributeKind, Error, ShaderProgram, Source, UniformType};

const FRAG: &str = "#version 330\nin vec4 vC;\nout vec4 c;\nvoid main() { c = vC; }\n";

fn pair(vertex: &str, fragment: &str) -> Result<ShaderProgram, Error> {
    translate(&Source::new("t.vert", vertex), &Source::new("t.frag", fragment))
}

#[test]
fn dfdy_is_negated_in_any_expression() {
    let f = "#version 130\nin vec4 vC;\nout vec4 c;\n\
             void main() { c = vC-dFdy(vC) + 2./dFdy(vC) + dFdy(vC).xxxx; }\n";
    let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        p.fragment.glsl.contains("c = vC-shadelab_dFdy(vC) + 2./shadelab_dFdy(vC) + shadelab_dFdy(vC).xxxx;"),
        "{}",
        p.fragment.glsl
    );
    let negated = "vec4 shadelab_dFdy(vec4 v) { return -float(shadelab_state.uSupersample) * dFdy(v); }";
    assert!(p.fragment.glsl.contains(negated), "{}", p.fragment.glsl);
}

#[test]
fn a_texture_matrix_is_the_identity() {
    let v = "#version 120\nvoid main() { gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0; \
             gl_Position = ftransform(); }\n";
    let f = "#version 120\nvoid main() { gl_FragColor = gl_TexCoord[0]; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.vertex.glsl.contains("= mat4(1.) * aTexCoord0"), "{}", p.vertex.glsl);
    let bare = v.replace("gl_TextureMatrix[0]", "gl_TextureMatrix");
    let e = pair(&bare, f).unwrap_err().to_string();
    assert!(e.contains("`gl_TextureMatrix` is read one unit at a time: `gl_TextureMatrix[0]`"), "{e}");
}

#[test]
fn a_redeclared_built_in_is_refused_by_name() {
    let f = "#version 330\nlayout(origin_upper_left) in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n";
    let v = "#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n";
    let e = pair(v, f).unwrap_err().to_string();
    assert!(e.contains(":2:35: redeclaring the built-in `gl_FragCoord` is not supported"), "{e}");
}

#[test]
fn const_on_a_parameter_is_dropped() {
    let f = "#version 130\nin vec4 vC;\nout vec4 c;\nvec4 twice(const in vec4 x) { return 2. * x; }\n\
             void main() { c = twice(vC); }\n";
    let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("vec4 twice( in vec4 x)"), "{}", p.fragment.glsl);
}

#[test]
fn a_uniforms_initializer_of_numbers_is_its_default() {
    let f = "#version 130\nuniform float uKa = 0.5;\nuniform vec3 uC = vec3(1., -.5, 2e-1);\n\
             uniform bool uOn = true;\nuniform float uK;\nin vec4 vC;\nout vec4 c;\n\
             void main() { c = vC * uKa + vec4(uC, 1.) * float(uOn) * uK; }\n";
    let v = "#version 130\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let defaults: Vec<Option<Vec<f32>>> = p.reflection.uniforms.iter().map(|u| u.default.clone()).collect();
    assert_eq!(defaults, [Some(vec![0.5]), Some(vec![1.0, -0.5, 0.2]), Some(vec![1.0]), None]);
    // One number in a constructor fills a vector, or a matrix's diagonal;
    // numbers that make no value of the type are an error.
    let m = fill_initializer(UniformType::Mat3, vec![2.0], true).unwrap();
    assert_eq!(m, [2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0]);
    assert_eq!(fill_initializer(UniformType::Vec3, vec![0.5], true), Some(vec![0.5; 3]));
    assert_eq!(fill_initializer(UniformType::Vec3, vec![0.5], false), None);
    let short = f.replace("vec3(1., -.5, 2e-1)", "vec3(1., .5)");
    let e = pair(v, &short).unwrap_err().to_string();
    assert!(e.contains("uniform `uC` is a vec3, which its initializer does not make"), "{e}");
    // Two stages may not initialize one uniform differently.
    let vk = "#version 130\nuniform float uK = .25;\nout vec4 vC;\nvoid main() { vC = vec4(uK); gl_Position = ftransform(); }\n";
    let fk = "#version 130\nuniform float uK = .75;\nin vec4 vC;\nout vec4 c;\nvoid main() { c = vC * uK; }\n";
    let e = pair(vk, fk).unwrap_err().to_string();
    assert!(e.contains("uniform `uK` has another initializer in the other shader"), "{e}");
    // An initializer that is no list of numbers says what shadelab reads.
    let f = f.replace("= 0.5", "= 0.5 * 2.");
    let e = pair(v, &f).unwrap_err().to_string();
    assert!(e.contains(":2:19: shadelab reads the initializer of uniform `uKa` when it is numbers"), "{e}");
}

#[test]
fn moved_initializers_keep_their_renames() {
    let v = "#version 120\nvarying vec4 vC;\nvec4 A = gl_LightModel.ambient * gl_FrontMaterial.ambient;\n\
             void main() { vC = A; gl_Position = ftransform(); }\n";
    let p = pair(v, FRAG).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.vertex.glsl.contains(
        "    A = shadelab_state.uLightModelAmbient * shadelab_state.uFrontMaterial.ambient;\n    shadelab_user_main();"
    ));
}

#[test]
fn generated_names_are_reserved() {
    let v = "#version 330\nout vec4 vC;\nvoid shadelab_user_main() {}\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let e = pair(v, FRAG).unwrap_err();
    assert_eq!((e.line, e.column), (3, 6), "{e}");
    assert!(e.message.contains("reserved"), "{e}");
}

#[test]
fn a_varying_declared_twice_is_an_error() {
    let v = "#version 330\nout vec4 vC;\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let e = pair(v, FRAG).unwrap_err();
    assert_eq!(e.line, 3, "{e}");
    assert!(e.message.contains("declared twice"), "{e}");
}

#[test]
fn defines_with_continuations_are_renamed_inside() {
    let v = "#version 330\nout vec4 vC;\n#define POSITION \\\n    (gl_ModelViewProjectionMatrix * gl_Vertex)\n\
             void main() { vC = vec4(1.); gl_Position = POSITION; }\n";
    let p = pair(v, FRAG).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.vertex.glsl.contains("(shadelab_state.uModelViewProjectionMatrix * aVertex)"));
    assert_eq!(p.reflection.attributes, [Attribute { kind: AttributeKind::Vertex, location: 0 }]);
}

#[test]
fn integer_varyings_are_flat() {
    let v = "#version 330\nout int vI;\nvoid main() { vI = 1; gl_Position = aVertex; }\n";
    let f = "#version 330\nin int vI;\nout vec4 c;\nvoid main() { c = vec4(float(vI)); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.reflection.varyings[0].flat);
    assert!(p.fragment.glsl.contains("layout(location = 0) flat in int vI;"));
}

#[test]
fn builtin_types_are_recognized() {
    for t in ["float", "vec3", "ivec2", "mat4", "mat3x4", "dvec4", "bvec2"] {
        assert!(is_builtin_type(t), "{t}");
    }
    for t in ["vec5", "mat", "sampler2D", "uColor"] {
        assert!(!is_builtin_type(t), "{t}");
    }
}

#[test]
fn a_local_shadows_a_state_name_only_in_its_own_function() {
    // `uColor` is a local of `tint` only: in `main` it is still shadelab's state member.
    let f = "#version 330\nin vec4 vC;\nout vec4 c;\n\
             vec4 tint() { vec4 uColor = vec4(.5); return uColor; }\n\
             void main() { c = vC * tint() * uColor; }\n";
    let v = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("vec4 tint() { vec4 uColor = vec4(.5); return uColor; }"), "{}", p.fragment.glsl);
    assert!(p.fragment.glsl.contains("c = vC * tint() * shadelab_state.uColor;"), "{}", p.fragment.glsl);
    // A parameter shadows inside its function too, and only there.
    let f = f
        .replace("vec4 tint() { vec4 uColor = vec4(.5); return uColor; }", "vec4 tint(vec4 uColor) { return uColor; }");
    let f = f.replace("tint()", "tint(vC)");
    let p = pair(v, &f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("vec4 tint(vec4 uColor) { return uColor; }"), "{}", p.fragment.glsl);
    assert!(p.fragment.glsl.contains("* shadelab_state.uColor;"), "{}", p.fragment.glsl);
}

#[test]
fn only_the_arm_an_if_takes_is_compiled() {
    // The `#else` arm declares a uniform and uses a name shadelab refuses:
    // neither matters, as the driver never compiles it.
    let f = "#version 330\nin vec4 vC;\nout vec4 c;\n#if 0\nuniform float uDead;\nvoid main() { c = gl_Fog.color; }\n\
             #else\nuniform float uLive;\nvoid main() { c = vC * uLive; }\n#endif\n";
    let v = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = p.reflection.uniforms.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["uLive"]);
    assert!(!p.fragment.glsl.contains("gl_Fog") && !p.fragment.glsl.contains("#if"), "{}", p.fragment.glsl);
    // Lines keep their numbers: an error after the conditional is on its own line.
    let broken = f.replace("#endif\n", "#endif\nfloat x = ;\n");
    let e = pair(v, &broken).unwrap_err();
    assert_eq!(e.line, 11, "{e}");
}

#[test]
fn ifdef_ifndef_elif_and_version_macros_select_as_a_driver_does() {
    let v = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let f = "#version 330 compatibility\nin vec4 vC;\nout vec4 c;\n#define FANCY\n\
             #ifdef FANCY\nuniform float uA;\n#endif\n#ifndef FANCY\nuniform float uB;\n#endif\n\
             #if __VERSION__ >= 400\nuniform float uC;\n#elif defined(GL_compatibility_profile) && __VERSION__ == 330\n\
             uniform float uD;\n#else\nuniform float uE;\n#endif\n\
             #undef FANCY\n#if defined FANCY || !defined(GL_ES)\nuniform float uF;\n#endif\n\
             void main() { c = vC; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = p.reflection.uniforms.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["uA", "uD", "uF"]);
}

#[test]
fn a_defined_constant_is_an_array_length() {
    let v = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let f = "#version 330\n#define N 3\n#define TWICE (2 * N)\nin vec4 vC;\nout vec4 c;\n\
             uniform float uW[N];\nuniform vec3 uP[TWICE];\n\
             void main() { c = vC * uW[N - 1] + vec4(uP[0], 1.); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let counts: Vec<Option<u32>> = p.reflection.uniforms.iter().map(|u| u.count).collect();
    assert_eq!(counts, [Some(3), Some(6)]);
}

#[test]
fn broken_conditionals_are_errors_at_the_directive() {
    let v = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    let cases = [
        ("#if 1\n", 4, "never closed by `#endif`"),
        ("#endif\n", 4, "`#endif` without an `#if` before it"),
        ("#if 1\n#else\n#elif 1\n#endif\n", 6, "`#elif` after `#else`"),
        ("#if 1 +\n#endif\n", 4, "cannot evaluate this `#if` condition"),
    ];
    for (directives, line, message) in cases {
        let f = format!("#version 330\nin vec4 vC;\nout vec4 c;\n{directives}void main() {{ c = vC; }}\n");
        let e = pair(v, &f).unwrap_err();
        assert!(e.line == line && e.message.contains(message), "{directives:?}: {e}");
    }
}

const VERTEX: &str = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";

#[test]
fn a_byte_order_mark_and_a_stray_semicolon_are_accepted_as_drivers_accept_them() {
    let f = "\u{feff}#version 330\nin vec4 vC;\nout vec4 c;\nvec4 twice(vec4 x) { return 2. * x; };\n\
             void main() { c = twice(vC); }\n";
    let p = pair(VERTEX, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(!p.fragment.glsl.contains('\u{feff}'));
    assert!(p.fragment.glsl.contains("vec4 twice(vec4 x) { return 2. * x; }\n"), "{}", p.fragment.glsl);
}

#[test]
fn c_style_initializer_lists_are_values() {
    // A global one moves into main as the constructor it means; a const one stays.
    let f = "#version 420\nin vec4 vC;\nout vec4 c;\nvec4 Red = { 1., 0., 0., 1. };\n\
             const float W[2] = { .25, .75 };\nvoid main() { c = vC * Red * W[1]; }\n";
    let p = pair(VERTEX, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("    Red = vec4( 1., 0., 0., 1. );"), "{}", p.fragment.glsl);
    assert!(p.fragment.glsl.contains("const float W[2] = { .25, .75 };"), "{}", p.fragment.glsl);
}

#[test]
fn an_unread_unlinked_input_and_an_unwritten_output_beside_gl_fragcolor_link() {
    // GLSL links only statically used inputs, and forbids assigning both
    // gl_FragColor and a user output, not declaring both.
    let f = "#version 330 compatibility\nin vec4 vC;\nin vec3 vNeverWritten;\nout vec4 fFragColor;\n\
             void main() { gl_FragColor = vC; }\n";
    let p = pair(VERTEX, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(!p.fragment.glsl.contains("vNeverWritten") && !p.fragment.glsl.contains("fFragColor"));
    // Read or written, each is an error as before.
    let e = pair(VERTEX, &f.replace("= vC;", "= vC + vec4(vNeverWritten, 0.);")).unwrap_err();
    assert!(e.message.contains("fragment input `vNeverWritten` is not linked"), "{e}");
    let e = pair(VERTEX, &f.replace("= vC;", "= vC; fFragColor = vC;")).unwrap_err();
    assert!(e.message.contains("would both be output 0"), "{e}");
}

#[test]
fn a_fragment_shader_may_write_its_inputs() {
    let v = "#version 330\nout vec4 vC;\nout vec2 vST;\nvoid main() { vC = vec4(1.); vST = vec2(.5); gl_Position = aVertex; }\n";
    let f = "#version 330\nin vec4 vC;\nin vec2 vST;\nout vec4 c;\n\
             void main() { vST.s *= 2.; vC[1] = 0.; c = vC * vST.s; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let glsl = &p.fragment.glsl;
    assert!(glsl.contains("layout(location = 0) in vec4 shadelab_in_vC; vec4 vC;"), "{glsl}");
    assert!(glsl.contains("layout(location = 1) in vec2 shadelab_in_vST; vec2 vST;"), "{glsl}");
    assert!(glsl.contains("    vC = shadelab_in_vC;\n    vST = shadelab_in_vST;\n    shadelab_user_main();"), "{glsl}");
}

#[test]
fn a_vertex_shader_samples_a_texture_at_its_base_level() {
    // Displacement mapping: OpenGL has no derivatives in a vertex shader and samples level 0.
    let v = "#version 120\nuniform sampler2D uHeight;\nvarying vec4 vC;\n\
             void main() { vec4 h = texture2D(uHeight, gl_MultiTexCoord0.st * (1. + 0.)); vC = h; \
             gl_Position = ftransform() + vec4(0., h.r, 0., 0.); }\n";
    let f = "#version 120\nvarying vec4 vC;\nvoid main() { gl_FragColor = vC; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let expected =
        "textureLod(sampler2D(uHeight_shadelab_texture, uHeight_shadelab_sampler), aTexCoord0.st * (1. + 0.), 0.)";
    assert!(p.vertex.glsl.contains(expected), "{}", p.vertex.glsl);
}

#[test]
fn an_int_returned_from_a_float_function_converts() {
    let f = "#version 120\nvarying vec4 vC;\nfloat f(float x) { if (x < 0.) return 0; return (x > 1.) ? 1 : x; }\n\
             void main() { gl_FragColor = vC * f(.5); }\n";
    let v = "#version 120\nvarying vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("return float( 0); return float( (x > 1.) ? 1 : x);"), "{}", p.fragment.glsl);
}

#[test]
fn naga_validation_errors_are_said_in_glsl_terms() {
    let v = "#version 120\nvarying vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let cases = [
        (
            "vec3 f() { return 1.; } void main() { gl_FragColor = vec4(f(), 1.); }",
            "the value returned is not of the function's return type",
            "(in `f`)",
        ),
        (
            "void main() { vec3 a = vC; gl_FragColor = vec4(a, 1.); }",
            "type mismatch: the value assigned has a different type",
            "(in `main`)",
        ),
        (
            "void main() { int i = 1.5; gl_FragColor = vC * float(i); }",
            "the initial value of `i` is not of its type",
            "(in `main`)",
        ),
        (
            "void main() { float a[2]; a[0] = 1.; gl_FragColor = vC * a[vC.x]; }",
            "an index must be an int",
            "(in `main`)",
        ),
        ("void main() { gl_FragColor = vC * mat3(1.); }", "`*` cannot combine a vec4 and a mat3", "(in `main`)"),
        ("void f(out float x) { x = 1.; } void main() { f(2.); gl_FragColor = vC; }", "this cannot be assigned to", ""),
    ];
    for (body, wording, context) in cases {
        let f = format!("#version 120\nvarying vec4 vC;\n{body}\n");
        let e = pair(v, &f).unwrap_err();
        assert!(e.line == 3 && e.message.contains(wording) && e.message.contains(context), "{body}: {e}");
        assert!(!e.message.contains("naga") && !e.message.contains('['), "{body}: {e}");
    }
}

#[test]
fn a_matrix_varying_travels_as_its_columns() {
    let v = "#version 120\nvarying vec4 vC;\nvarying mat3 vM;\n\
             void main() { vC = vec4(1.); vM = mat3(2.); gl_Position = ftransform(); }\n";
    let f = "#version 120\nvarying mat3 vM;\nvarying vec4 vC;\nvoid main() { gl_FragColor = vC * vec4(vM[1], 1.); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let (vs, fs) = (&p.vertex.glsl, &p.fragment.glsl);
    assert!(vs.contains("mat3 vM; layout(location = 1) out vec3 shadelab_vM_0; layout(location = 2) out vec3 shadelab_vM_1; layout(location = 3) out vec3 shadelab_vM_2;"), "{vs}");
    assert!(vs.contains("    shadelab_vM_2 = vM[2];\n"), "{vs}");
    assert!(fs.contains("    vM = mat3(shadelab_vM_0, shadelab_vM_1, shadelab_vM_2);\n"), "{fs}");
    let locations: Vec<(&str, u32)> = p.reflection.varyings.iter().map(|v| (v.name.as_str(), v.location)).collect();
    assert_eq!(locations, [("vC", 0), ("vM", 1)]);
}

#[test]
fn a_local_int_constant_is_an_array_length() {
    let v = "#version 120\nvarying vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = ftransform(); }\n";
    let f = "#version 120\nvarying vec4 vC;\nvoid main() { const int N = 3; float w[N]; \
             for (int i = 0; i < N; i++) w[i] = .25; gl_FragColor = vC * w[N - 1]; }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.fragment.glsl.contains("const int N = 3; float w[3];"), "{}", p.fragment.glsl);
}

#[test]
fn naga_dumps_of_its_expressions_never_reach_the_user() {
    let dumped = super::diagnose::explain_parse(&naga::front::glsl::ErrorKind::SemanticError(
        "HirExpr { kind: Literal(F32(2.0)), meta: Span { start: 4115, end: 4117 } } cannot be used here [12]".into(),
    ));
    assert_eq!(dumped, "this expression cannot be used here");
    let literal = super::diagnose::explain_parse(&naga::front::glsl::ErrorKind::SemanticError(
        "Cannot cast scalar components of expression ` Literal(F64(0.5))` to type `f32`".into(),
    ));
    assert_eq!(literal, "Cannot cast scalar components of expression `0.5` to type `f32`");
}

#[test]
fn double_precision_translates_and_says_where_it_is_first_used() {
    let v = "#version 400 compatibility\nout vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n";
    let f = "#version 400 compatibility\nin vec2 vST;\nuniform double uScale;\nvoid main() {\n\
             dvec2 c = dvec2(vST) * 2.0lf - 1.0LF;\n  gl_FragColor = vec4(float(length(c) * uScale), 0., 0., 1.);\n}\n";
    let program = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let uniform = program.reflection.uniform("uScale").unwrap();
    assert_eq!(uniform.ty, crate::UniformType::Double);
    let at = program.reflection.needs_f64.as_ref().unwrap();
    assert_eq!((at.line, at.column), (3, 9), "{at}");
    assert!(at.message.contains("needs the GPU feature SHADER_F64"), "{at}");
    // A `2.0lf` literal alone is double precision too; single precision is not.
    let literal = "#version 400\nuniform float uX;\nvoid main() { gl_FragColor = vec4(float(uX * 2.0lf)); }\n";
    let at = pair(v, literal).unwrap().reflection.needs_f64.unwrap();
    assert_eq!((at.line, at.column), (3, 46));
    assert!(
        pair(v, "#version 120\nvoid main() { gl_FragColor = vec4(1.); }\n").unwrap().reflection.needs_f64.is_none()
    );
}

#[test]
fn what_the_drivers_accept_and_glsl_does_not_is_a_warning_at_its_place() {
    let v =
        "#version 120\nvarying vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = ftransform(); }\n";
    let f = "#version 120\nvarying vec2 vST;\nfloat half(float x) { if (x < 0.) return 0; return x / 2.; }\n\
             void main() { vST.s *= 2.; gl_FragColor = vec4(half(vST.s)); }\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    let said: Vec<(u32, u32, &str)> = p.warnings.iter().map(|w| (w.line, w.column, w.message.as_str())).collect();
    assert_eq!(said.len(), 2, "{said:?}");
    assert_eq!((said[0].0, said[0].1), (3, 42), "{said:?}");
    assert!(said[0].2.starts_with("`return 0;` in a float function: the int reads as a float"), "{said:?}");
    assert_eq!((said[1].0, said[1].1), (4, 15), "{said:?}");
    assert!(said[1].2.starts_with("`vST` is an input of the fragment shader"), "{said:?}");
    // Plain GLSL has none.
    assert!(
        pair(v, "#version 120\nvarying vec2 vST;\nvoid main() { gl_FragColor = vec4(vST, 0., 1.); }\n")
            .unwrap()
            .warnings
            .is_empty()
    );
}

#[test]
fn implicit_int_to_float_conversions_translate_as_the_drivers_take_them() {
    // GLSL 1.20's implicit conversions, as NVIDIA's and AMD's drivers take
    // them: an int initializer, int arguments to float built-ins, int times
    // float, an int vector constructor scaled by an int.
    let v = "#version 120\nvoid main() { gl_Position = ftransform(); }\n";
    let f = "#version 120\nuniform int uN;\nvoid main() {\n  float x = 1;\n  float y = pow(2, 3);\n  \
             float z = uN * 0.5;\n  vec3 c = vec3(1, 0, 0) * 2;\n  float m = max(x, 0);\n  \
             gl_FragColor = vec4(x + y + z + m, c.r, 0, 1);\n}\n";
    let p = pair(v, f).unwrap_or_else(|e| panic!("{e}"));
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
}
