//! The names the translator knows: the generated names it writes, the
//! members of shadelab's state and surface blocks, OpenGL's compatibility
//! built-ins with what each becomes, the ones it refuses, and the words of
//! GLSL the scan recognizes. Tables and predicates only; the passes read them.

use crate::SamplerKind;

/// The state block's instance name in generated code.
pub(super) const STATE: &str = "shadelab_state";
/// The user's `main`, renamed.
pub(super) const USER_MAIN: &str = "shadelab_user_main";
/// The fragment colour output that `gl_FragColor` / `gl_FragData[0]` become.
pub(super) const FRAG_COLOR: &str = "shadelab_FragColor";
/// First binding of texture/sampler pairs.
pub(super) const FIRST_TEXTURE_BINDING: u32 = 8;

/// The state block's members (the book's names), all reachable as
/// `shadelab_state.NAME`.
pub(super) const STATE_MEMBERS: [&str; 22] = [
    "uModelViewMatrix",
    "uProjectionMatrix",
    "uModelViewProjectionMatrix",
    "uModelMatrix",
    "uNormalMatrix",
    "uLightModelAmbient",
    "uColor",
    "uLightCount",
    "uLocalViewer",
    "uTwoSided",
    "uSpecularRule",
    "uAmbientRule",
    "uSeparateSpecular",
    "uSupersample",
    "uViewport",
    "uFrontMaterial",
    "uBackMaterial",
    "uLightSource",
    "uFrontLightModelProduct",
    "uBackLightModelProduct",
    "uFrontLightProduct",
    "uBackLightProduct",
];

/// The surface block's members, reachable as `shadelab_surface.NAME`.
pub(super) const SURFACE_MEMBERS: [&str; 3] = ["uSurfaceKind", "uSurfaceParams", "uPatchPoints"];
/// The surface block's instance name.
pub(super) const SURFACE: &str = "shadelab_surface";

/// The glman built-ins among them: a user's `uniform mat4 uModelViewMatrix;`
/// declares the built-in (glman supplies it), so the declaration is dropped.
/// The others (`uColor`, `uLightCount`, …) are shadelab's and yield to a
/// user uniform of the same name.
pub(super) const GLMAN_BUILTINS: [(&str, &str); 8] = [
    ("uModelViewMatrix", "mat4"),
    ("uProjectionMatrix", "mat4"),
    ("uModelViewProjectionMatrix", "mat4"),
    ("uModelMatrix", "mat4"),
    ("uNormalMatrix", "mat3"),
    ("uFrontMaterial", ""),
    ("uBackMaterial", ""),
    ("uLightSource", ""),
];

/// OpenGL's compatibility names of the state, and the member each denotes.
pub(super) const GL_STATE: [(&str, &str); 11] = [
    ("gl_ModelViewMatrix", "uModelViewMatrix"),
    ("gl_ProjectionMatrix", "uProjectionMatrix"),
    ("gl_ModelViewProjectionMatrix", "uModelViewProjectionMatrix"),
    ("gl_NormalMatrix", "uNormalMatrix"),
    ("gl_LightSource", "uLightSource"),
    ("gl_FrontMaterial", "uFrontMaterial"),
    ("gl_BackMaterial", "uBackMaterial"),
    ("gl_FrontLightModelProduct", "uFrontLightModelProduct"),
    ("gl_BackLightModelProduct", "uBackLightModelProduct"),
    ("gl_FrontLightProduct", "uFrontLightProduct"),
    ("gl_BackLightProduct", "uBackLightProduct"),
];

/// Derived compatibility matrices (OpenGL 2.1 §2.11.2 / GLSL 1.20 §7.5),
/// computed from the stored ones.
pub(super) const GL_DERIVED: [(&str, &str, &str); 9] = [
    ("gl_ModelViewMatrixInverse", "inverse", "uModelViewMatrix"),
    ("gl_ModelViewMatrixTranspose", "transpose", "uModelViewMatrix"),
    ("gl_ModelViewMatrixInverseTranspose", "transpose(inverse", "uModelViewMatrix"),
    ("gl_ProjectionMatrixInverse", "inverse", "uProjectionMatrix"),
    ("gl_ProjectionMatrixTranspose", "transpose", "uProjectionMatrix"),
    ("gl_ProjectionMatrixInverseTranspose", "transpose(inverse", "uProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixInverse", "inverse", "uModelViewProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixTranspose", "transpose", "uModelViewProjectionMatrix"),
    ("gl_ModelViewProjectionMatrixInverseTranspose", "transpose(inverse", "uModelViewProjectionMatrix"),
];

/// Compatibility built-ins the translator does not provide, with what to do
/// instead: (name, whether it names a family by prefix, hint).
pub(super) const GL_UNSUPPORTED: [(&str, bool, &str); 15] = [
    ("gl_SecondaryColor", false, "pass a varying"),
    ("gl_FrontSecondaryColor", false, "pass a varying"),
    ("gl_BackSecondaryColor", false, "pass a varying"),
    ("gl_BackColor", false, "compute both colours and pick by gl_FrontFacing in the fragment shader"),
    ("gl_FogCoord", false, "compute fog from the eye-space position"),
    ("gl_FogFragCoord", false, "compute fog from the eye-space position"),
    ("gl_Fog", false, "use uniforms for fog parameters"),
    ("gl_MultiTexCoord", true, "only aTexCoord0 / gl_MultiTexCoord0 is fed"),
    ("gl_ClipVertex", false, "clip planes are not supported"),
    ("gl_ClipPlane", true, "clip planes are not supported"),
    ("gl_EyePlane", true, "texture-coordinate generation is not supported"),
    ("gl_ObjectPlane", true, "texture-coordinate generation is not supported"),
    ("gl_NormalScale", false, "normalize the transformed normal"),
    ("gl_DepthRange", false, "depth range is fixed"),
    ("gl_Point", false, "point parameters are not supported"),
];

/// Texture lookup functions of GLSL ≤ 1.20 and their GLSL 1.30+ names.
pub(super) const TEXTURE_FUNCTIONS: [(&str, &str); 9] = [
    ("texture1D", "texture"),
    ("texture2D", "texture"),
    ("texture3D", "texture"),
    ("textureCube", "texture"),
    ("texture2DProj", "textureProj"),
    ("texture3DProj", "textureProj"),
    ("texture2DLod", "textureLod"),
    ("texture3DLod", "textureLod"),
    ("textureCubeLod", "textureLod"),
];

/// `#version` numbers of desktop GLSL (and ES 100/300) that are accepted.
pub(super) const VERSIONS: [u32; 17] =
    [100, 110, 120, 130, 140, 150, 300, 310, 320, 330, 400, 410, 420, 430, 440, 450, 460];

/// Synthetic varyings for OpenGL's built-in ones: (vertex name, fragment
/// name, generated name), all vec4. `gl_TexCoord[0]` is matched as four tokens.
pub(super) const GL_VARYINGS: [(&str, &str, &str); 2] =
    [("gl_FrontColor", "gl_Color", "shadelab_FrontColor"), ("gl_TexCoord[0]", "gl_TexCoord[0]", "shadelab_TexCoord0")];

/// Storage qualifiers (GLSL 4.60 §4.3).
pub(super) fn is_storage(word: &str) -> bool {
    matches!(word, "uniform" | "in" | "out" | "attribute" | "varying" | "const" | "buffer" | "shared" | "inout")
}

/// Any qualifier a declaration may open with (GLSL 4.60 §4.3–4.10).
pub(super) fn is_qualifier(word: &str) -> bool {
    is_storage(word)
        || matches!(
            word,
            "flat"
                | "smooth"
                | "noperspective"
                | "centroid"
                | "sample"
                | "invariant"
                | "precise"
                | "highp"
                | "mediump"
                | "lowp"
                | "patch"
                | "readonly"
                | "writeonly"
                | "coherent"
                | "volatile"
                | "restrict"
        )
}

/// GLSL's built-in type names (GLSL 4.60 §4.1).
pub(super) fn is_builtin_type(word: &str) -> bool {
    matches!(word, "void" | "bool" | "int" | "uint" | "float" | "double")
        || ["vec", "ivec", "uvec", "bvec", "dvec"]
            .iter()
            .any(|p| word.strip_prefix(p).is_some_and(|n| matches!(n, "2" | "3" | "4")))
        || ["mat", "dmat"].iter().any(|p| {
            word.strip_prefix(p).is_some_and(|n| {
                matches!(n, "2" | "3" | "4" | "2x2" | "2x3" | "2x4" | "3x2" | "3x3" | "3x4" | "4x2" | "4x3" | "4x4")
            })
        })
}

/// The sampler types the translator splits into a texture and a sampler.
pub(super) fn sampler_kind(ty: &str) -> Option<SamplerKind> {
    match ty {
        "sampler1D" => Some(SamplerKind::D1),
        "sampler2D" => Some(SamplerKind::D2),
        "sampler3D" => Some(SamplerKind::D3),
        "samplerCube" => Some(SamplerKind::Cube),
        _ => None,
    }
}

/// The combined sampler type of a kind (`sampler2D`), and its texture type
/// (`texture2D`) in Vulkan GLSL.
pub(super) fn sampler_types(kind: SamplerKind) -> (&'static str, &'static str) {
    match kind {
        SamplerKind::D1 => ("sampler1D", "texture1D"),
        SamplerKind::D2 => ("sampler2D", "texture2D"),
        SamplerKind::D3 => ("sampler3D", "texture3D"),
        SamplerKind::Cube => ("samplerCube", "textureCube"),
    }
}
