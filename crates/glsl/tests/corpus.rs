//! The corpus of working glman-style shader pairs (`tests/corpus/`): the
//! chapter's shaders and the common patterns of course shaders. Each pair
//! must translate, validate in naga (both stages), export WGSL that parses
//! and validates again, and reflect exactly the uniforms (with std140
//! offsets), attributes and varyings listed here.

mod common;

use shadelab_glsl::{AttributeKind as A, SamplerKind, ShaderProgram, UniformType as T};

/// Checks a program's reflection against (uniforms, block size, attributes, varyings).
fn check(
    name: &str,
    uniforms: &[(&str, T, u32)],
    block_size: u32,
    attributes: &[A],
    varyings: &[(&str, &str, bool)],
) -> ShaderProgram {
    let program = common::translate("corpus", name);
    let r = &program.reflection;
    let got: Vec<(&str, T, u32)> = r.uniforms.iter().map(|u| (u.name.as_str(), u.ty, u.offset)).collect();
    assert_eq!(got, uniforms, "{name}: uniforms");
    assert_eq!(r.uniform_block_size, block_size, "{name}: user block size");
    let kinds: Vec<A> = r.attributes.iter().map(|a| a.kind).collect();
    assert_eq!(kinds, attributes, "{name}: attributes");
    assert!(r.attributes.iter().all(|a| a.location == a.kind.location()), "{name}: attribute locations");
    let got: Vec<(&str, &str, bool)> = r.varyings.iter().map(|v| (v.name.as_str(), v.ty.as_str(), v.flat)).collect();
    assert_eq!(got, varyings, "{name}: varyings");
    for (i, v) in r.varyings.iter().enumerate() {
        assert_eq!(v.location, i as u32, "{name}: varying {} location", v.name);
    }
    common::wgsl_round_trip(name, &program.vertex);
    common::wgsl_round_trip(name, &program.fragment);
    // The depth remap ends the vertex stage.
    assert!(program.vertex.glsl.contains("gl_Position.z = 0.5 * (gl_Position.z + gl_Position.w);"));
    program
}

#[test]
fn chapter_gouraud() {
    let p = check("chapter-gouraud", &[], 0, &[A::Vertex, A::Normal], &[("vColor", "vec3", false)]);
    assert!(p.reflection.uses_state);
}

#[test]
fn chapter_phong() {
    check(
        "chapter-phong",
        &[("uShininess", T::Float, 0), ("uHalfAngle", T::Bool, 4)],
        16,
        &[A::Vertex, A::Normal],
        &[("vNormal", "vec3", false), ("vECpos", "vec3", false)],
    );
}

#[test]
fn chapter_flat_with_a_global_initialized_from_uniforms() {
    let p = check(
        "chapter-flat",
        &[("uLightX", T::Float, 0), ("uLightY", T::Float, 4), ("uLightZ", T::Float, 8), ("uColor", T::Vec4, 16)],
        32,
        &[A::Vertex, A::Normal],
        &[("vLightIntensity", "float", true)],
    );
    // The initializer runs in the generated main, before the user's.
    let glsl = &p.vertex.glsl;
    let init = glsl.find("LightPosition = vec3( uLightX, uLightY, uLightZ )").expect("initializer moved into main");
    let call = glsl.find("    shadelab_user_main();").expect("user main called");
    assert!(init < call);
    assert!(glsl.contains("vec3 LightPosition ;"), "the global keeps its declaration");
}

#[test]
fn compatibility_light_products() {
    let p = check(
        "compat-light-products",
        &[],
        0,
        &[A::Vertex, A::Normal],
        &[("vNormal", "vec3", false), ("vECpos", "vec3", false)],
    );
    assert!(p.fragment.glsl.contains("shadelab_state.uFrontLightProduct[0].diffuse"), "{}", p.fragment.glsl);
    assert!(p.fragment.glsl.contains("shadelab_state.uBackLightModelProduct.sceneColor"));
}

#[test]
fn chapter_fuzzy_spot() {
    check(
        "chapter-spot",
        &[("uAngle", T::Float, 0), ("uLeftRight", T::Float, 4), ("uWidth", T::Float, 8)],
        16,
        &[A::Vertex, A::Normal, A::Color],
        &[("vColor", "vec4", false), ("vLightIntensity", "float", false), ("vECposition", "vec3", false)],
    );
}

#[test]
fn chapter_anisotropic() {
    check(
        "chapter-anisotropic",
        &[
            ("uLightX", T::Float, 0),
            ("uLightY", T::Float, 4),
            ("uLightZ", T::Float, 8),
            ("uKa", T::Float, 12),
            ("uKd", T::Float, 16),
            ("uKs", T::Float, 20),
            ("uShininess", T::Float, 24),
            ("uColor", T::Vec4, 32),
        ],
        48,
        &[A::Vertex, A::Normal],
        &[("vNs", "vec3", false), ("vTs", "vec3", false), ("vLs", "vec3", false), ("vEs", "vec3", false)],
    );
}

#[test]
fn course_per_vertex_ads_with_sliders() {
    check(
        "course-ads-pervertex",
        &[
            ("uKa", T::Float, 0),
            ("uKd", T::Float, 4),
            ("uKs", T::Float, 8),
            ("uColor", T::Vec4, 16),
            ("uSpecularColor", T::Vec4, 32),
            ("uShininess", T::Float, 48),
            ("uLightX", T::Float, 52),
            ("uLightY", T::Float, 56),
            ("uLightZ", T::Float, 60),
        ],
        64,
        &[A::Vertex, A::Normal],
        &[("vColor", "vec4", false)],
    );
}

#[test]
fn course_per_fragment_ads_with_flat_varyings() {
    let p = check(
        "course-ads-perfragment",
        &[
            ("uLightX", T::Float, 0),
            ("uLightY", T::Float, 4),
            ("uLightZ", T::Float, 8),
            ("uKa", T::Float, 12),
            ("uKd", T::Float, 16),
            ("uKs", T::Float, 20),
            ("uColor", T::Vec4, 32),
            ("uSpecularColor", T::Vec4, 48),
            ("uShininess", T::Float, 64),
            ("uFlat", T::Bool, 68),
        ],
        80,
        &[A::Vertex, A::Normal],
        &[
            ("vNf", "vec3", true),
            ("vNs", "vec3", false),
            ("vLf", "vec3", true),
            ("vLs", "vec3", false),
            ("vEf", "vec3", true),
            ("vEs", "vec3", false),
        ],
    );
    // Both stages declare the same locations and interpolation.
    assert!(p.vertex.glsl.contains("layout(location = 2) flat out vec3 vLf;"));
    assert!(p.fragment.glsl.contains("layout(location = 2) flat in vec3 vLf;"));
    // A bool uniform is an int in the block, read as a bool.
    assert!(p.fragment.glsl.contains("int uFlat_shadelab_bool;"));
}

#[test]
fn compatibility_glsl_120() {
    let p = check(
        "compat-120",
        &[],
        0,
        &[A::Vertex, A::Normal, A::Color, A::TexCoord0],
        &[
            ("vNormal", "vec3", false),
            ("vLightDir", "vec3", false),
            ("shadelab_FrontColor", "vec4", false),
            ("shadelab_TexCoord0", "vec4", false),
        ],
    );
    let s = &p.reflection.samplers;
    assert_eq!(s.len(), 1);
    assert_eq!(
        (s[0].name.as_str(), s[0].kind, s[0].texture_binding, s[0].sampler_binding),
        ("uTexUnit", SamplerKind::D2, 8, 9)
    );
    assert!(p.reflection.uses_state);
}

#[test]
fn language_features() {
    let p = check(
        "language-features",
        &[
            ("uTime", T::Float, 0),
            ("uAmp", T::Float, 4),
            ("uFreq", T::Float, 8),
            ("uCount", T::Int, 12),
            ("uWarp", T::Mat4, 16),
            ("uTint", T::Vec3, 80),
            ("uGrid", T::IVec2, 96),
        ],
        112,
        &[A::Vertex],
        &[
            ("vColor", "vec3", false),
            ("vMCposition", "vec3", false),
            ("vIndex", "int", true),
            ("vScreen", "vec2", false),
        ],
    );
    let screen = p.reflection.varyings.iter().find(|v| v.name == "vScreen").unwrap();
    assert!(screen.noperspective);
}

#[test]
fn glsl_110_attributes_and_frag_data() {
    check("gl-fragdata", &[("uLight", T::Vec3, 0)], 16, &[A::Vertex, A::Normal], &[("vN", "vec3", false)]);
}

#[test]
fn driver_leniency_and_rare_compatibility_names() {
    let p = check(
        "driver-leniency",
        &[("uScale", T::Float, 0), ("uLightX", T::Float, 4), ("uLightY", T::Float, 8), ("uLightZ", T::Float, 12)],
        16,
        &[A::Vertex],
        &[("vLight", "vec3", false), ("vObjectEye", "vec3", false), ("vVertex", "int", true)],
    );
    let kinds: Vec<(SamplerKind, u32, u32)> =
        p.reflection.samplers.iter().map(|s| (s.kind, s.texture_binding, s.sampler_binding)).collect();
    assert_eq!(kinds, [(SamplerKind::D3, 8, 9), (SamplerKind::Cube, 10, 11)]);
    // The non-constant const became a global initialized in main.
    assert!(p.vertex.glsl.contains("LIGHT = vec3( uLightX, uLightY, uLightZ );"));
    assert!(p.vertex.glsl.contains("inverse(shadelab_state.uModelViewMatrix)"));
}

#[test]
fn portability_idioms() {
    let p = check("portability", &[("uScale", T::Float, 0)], 16, &[A::Vertex, A::TexCoord0], &[("vST", "vec2", false)]);
    // The fragment stage's local `uViewport` is not taken for the state's.
    assert!(p.fragment.glsl.contains("vec2 uViewport = vST * 2.;"));
    assert!(!p.reflection.uses_state || p.vertex.glsl.contains("shadelab_state.uModelViewProjectionMatrix"));
    // The early return leaves the user's main; the depth remap is in the generated one.
    let remap = p.vertex.glsl.rfind("gl_Position.z = 0.5").unwrap();
    let user = p.vertex.glsl.rfind("shadelab_user_main();").unwrap();
    assert!(user < remap);
}

#[test]
fn every_corpus_pair_is_tested() {
    let names = common::pair_names("corpus");
    let tested = [
        "chapter-anisotropic",
        "chapter-flat",
        "chapter-gouraud",
        "chapter-phong",
        "chapter-spot",
        "compat-120",
        "compat-light-products",
        "course-ads-perfragment",
        "course-ads-pervertex",
        "driver-leniency",
        "gl-fragdata",
        "language-features",
        "portability",
    ];
    assert_eq!(names, tested);
}
