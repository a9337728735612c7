//! [`ShaderProgram`]: what the translator returns — a validated naga [`Stage`]
//! per shader and the [`Reflection`] of everything the runtime must feed.

use std::fmt;
use std::path::Path;

use crate::geometry_stage;
use crate::{Error, Source};

/// A translated, validated vertex + fragment pair.
#[derive(Debug, Clone)]
pub struct ShaderProgram {
    /// The vertex stage.
    pub vertex: Stage,
    /// The fragment stage.
    pub fragment: Stage,
    /// What the runtime must feed.
    pub reflection: Reflection,
    /// Where the shaders were read more leniently than GLSL's rules, as the
    /// drivers glman runs on read them (`return 0;` in a float function, an
    /// input assigned to): each at its place in the user's file.
    pub warnings: Vec<Error>,
    /// The geometry stage, run as compute shaders, when the program has a
    /// geometry shader ([`translate_geometry`](crate::translate_geometry)); `vertex` is then the
    /// generated stage that feeds the fragment shader the emitted vertices.
    /// After tessellation shaders, its `vertex` stage is the evaluation
    /// shader, run once per generated vertex.
    pub geometry: Option<geometry_stage::GeometryStages>,
    /// The tessellation stages, when the program has tessellation shaders
    /// ([`translate_tessellation`](crate::translate_tessellation)); `vertex` is then the evaluation
    /// shader, run on the tessellator's vertices.
    pub tessellation: Option<geometry_stage::TessellationStages>,
}

/// One translated stage.
#[derive(Debug, Clone)]
pub struct Stage {
    /// The naga module (entry point `main`).
    pub module: naga::Module,
    /// naga's validation result for it.
    pub info: naga::valid::ModuleInfo,
    /// The generated Vulkan-style GLSL the module was compiled from.
    pub glsl: String,
    /// Where the stage first uses double precision ([`Reflection::needs_f64`]).
    pub needs_f64: Option<Error>,
    /// The user's shader the stage was translated from.
    source: Source,
    /// Per byte of `glsl`: the byte of `source` it was copied from, or
    /// `None` for generated text.
    origin: Vec<Option<usize>>,
}

impl Stage {
    /// The stage from its parts.
    pub(crate) fn new(
        module: naga::Module,
        info: naga::valid::ModuleInfo,
        glsl: String,
        needs_f64: Option<Error>,
        source: &Source,
        origin: Vec<Option<usize>>,
    ) -> Stage {
        Stage { module, info, glsl, needs_f64, source: source.clone(), origin }
    }

    /// The place in the user's file (file, 1-based line and column) that
    /// byte `generated` of [`Stage::glsl`] (a naga span's start) was
    /// translated from: the nearest user text on its line, before it
    /// first; `None` for a line of generated code only.
    pub fn place(&self, generated: usize) -> Option<(&Path, u32, u32)> {
        self.user_offset(generated).map(|offset| self.source.place(offset))
    }

    /// [`Stage::place`]'s byte offset in the user's text.
    fn user_offset(&self, generated: usize) -> Option<usize> {
        let at = generated.min(self.origin.len().checked_sub(1)?);
        let line_start = self.glsl[..at].rfind('\n').map_or(0, |p| p + 1);
        let line_end = self.glsl[at..].find('\n').map_or(self.glsl.len(), |p| at + p);
        self.origin[at]
            .or_else(|| self.origin[line_start..at].iter().rev().find_map(|o| *o))
            .or_else(|| self.origin[at..line_end].iter().find_map(|o| *o))
    }

    /// An error with `message` at the user's place of byte `generated` of
    /// [`Stage::glsl`] (the file alone when there is none).
    pub fn error_at(&self, generated: Option<usize>, message: impl Into<String>) -> Error {
        match generated.and_then(|g| self.user_offset(g)) {
            Some(offset) => Error::at(&self.source, offset, message),
            None => Error::without_location(&self.source.path, message),
        }
    }

    /// The stage as WGSL (naga's WGSL back end), for use in one's own wgpu
    /// application.
    pub fn wgsl(&self) -> Result<String, Error> {
        naga::back::wgsl::write_string(&self.module, &self.info, naga::back::wgsl::WriterFlags::EXPLICIT_TYPES)
            .map_err(|e| Error::without_location("<generated>", format!("cannot write WGSL: {e}")))
    }
}

/// Everything a translated program reads from the runtime.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Reflection {
    /// The vertex inputs the vertex stage declares or uses, by location.
    pub attributes: Vec<Attribute>,
    /// The user's loose uniforms: the members of `ShadelabUniforms` (binding 1), in order.
    pub uniforms: Vec<UniformField>,
    /// Size in bytes of `ShadelabUniforms` (0: no user uniforms, binding 1 absent).
    pub uniform_block_size: u32,
    /// The linked varyings (vertex outputs), by location.
    pub varyings: Vec<Varying>,
    /// Whether either stage reads the state block (binding 0).
    pub uses_state: bool,
    /// Whether either stage reads the surface block (binding 2).
    pub uses_surface: bool,
    /// The texture uniforms, each a texture and a sampler binding.
    pub samplers: Vec<Sampler>,
    /// Where the program first uses double precision, as the error a
    /// renderer reports when its device lacks `SHADER_F64`.
    pub needs_f64: Option<Error>,
}

impl Reflection {
    /// The user uniform called `name`.
    pub fn uniform(&self, name: &str) -> Option<&UniformField> {
        self.uniforms.iter().find(|u| u.name == name)
    }
}

/// A vertex input the program reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Attribute {
    /// Which mesh attribute.
    pub kind: AttributeKind,
    /// Its shader location (always `kind.location()`).
    pub location: u32,
}

/// The mesh attributes shadelab feeds, at fixed locations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AttributeKind {
    /// Location 0: `gl_Vertex`, `aVertex` (vec4, w = 1).
    Vertex,
    /// Location 1: `gl_Normal`, `aNormal` (vec3).
    Normal,
    /// Location 2: `gl_Color`, `aColor` (vec4).
    Color,
    /// Location 3: `gl_MultiTexCoord0`, `aTexCoord0` (vec4 (s, t, 0, 1)).
    TexCoord0,
    /// Location 4: `aTangent` (vec3, shadelab).
    Tangent,
    /// Location 5: `aBarycentric` (vec3, shadelab; the wireframe program).
    Barycentric,
    /// Location 6: `aPatch` (uint, shadelab): the Bézier patch a vertex lies
    /// on (`Mesh::patches`), for exact shading of the teapot.
    Patch,
    /// Location 7: `Tangent` (vec3, glman's): the sphere's tangent toward
    /// its north pole (+Y), as glman feeds its `Sphere`; on other shapes
    /// the same rule, the surface direction most nearly +Y.
    PoleTangent,
}

impl AttributeKind {
    /// Every kind, by location.
    pub const ALL: [AttributeKind; 8] = [
        AttributeKind::Vertex,
        AttributeKind::Normal,
        AttributeKind::Color,
        AttributeKind::TexCoord0,
        AttributeKind::Tangent,
        AttributeKind::Barycentric,
        AttributeKind::Patch,
        AttributeKind::PoleTangent,
    ];

    /// The fixed shader location.
    pub fn location(self) -> u32 {
        self as u32
    }

    /// The book's name (`aVertex`, …), which the translated GLSL uses.
    pub fn name(self) -> &'static str {
        match self {
            AttributeKind::Vertex => "aVertex",
            AttributeKind::Normal => "aNormal",
            AttributeKind::Color => "aColor",
            AttributeKind::TexCoord0 => "aTexCoord0",
            AttributeKind::Tangent => "aTangent",
            AttributeKind::Barycentric => "aBarycentric",
            AttributeKind::Patch => "aPatch",
            AttributeKind::PoleTangent => "Tangent",
        }
    }

    /// OpenGL's compatibility name, where there is one.
    pub fn gl_name(self) -> Option<&'static str> {
        match self {
            AttributeKind::Vertex => Some("gl_Vertex"),
            AttributeKind::Normal => Some("gl_Normal"),
            AttributeKind::Color => Some("gl_Color"),
            AttributeKind::TexCoord0 => Some("gl_MultiTexCoord0"),
            AttributeKind::Tangent | AttributeKind::Barycentric | AttributeKind::Patch | AttributeKind::PoleTangent => {
                None
            }
        }
    }

    /// The GLSL type the translator declares when the shader uses the
    /// attribute without declaring it (OpenGL's types for the `gl_` names).
    pub fn glsl_type(self) -> &'static str {
        match self {
            AttributeKind::Vertex | AttributeKind::Color | AttributeKind::TexCoord0 => "vec4",
            AttributeKind::Normal
            | AttributeKind::Tangent
            | AttributeKind::Barycentric
            | AttributeKind::PoleTangent => "vec3",
            AttributeKind::Patch => "uint",
        }
    }

    /// The kind a GLSL name (book or OpenGL) denotes.
    pub fn from_name(name: &str) -> Option<AttributeKind> {
        AttributeKind::ALL.into_iter().find(|k| k.name() == name || k.gl_name() == Some(name))
    }
}

/// One member of the user block `ShadelabUniforms`.
#[derive(Debug, Clone, PartialEq)]
pub struct UniformField {
    /// The uniform's name as declared (what a GLIB slider binds to).
    pub name: String,
    /// Its type (an array's element type).
    pub ty: UniformType,
    /// An array's length (`uniform float uW[5];`); `None` for one value.
    pub count: Option<u32>,
    /// Its std140 byte offset in the block, as naga lays it out.
    pub offset: u32,
    /// The numbers of the shader's initializer (`uniform float uKa = 0.5;`):
    /// the value when the GLIB `Program` line gives none, as OpenGL sets an
    /// initialized uniform at link time.
    pub default: Option<Vec<f32>>,
}

/// The types a loose uniform may have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UniformType {
    /// `float`.
    Float,
    /// `int`.
    Int,
    /// `bool`, stored as a 4-byte int (0 or 1): GPU buffers cannot hold bools.
    Bool,
    /// `vec2`.
    Vec2,
    /// `vec3`.
    Vec3,
    /// `vec4`.
    Vec4,
    /// `ivec2`.
    IVec2,
    /// `ivec3`.
    IVec3,
    /// `ivec4`.
    IVec4,
    /// `mat3`, std140: three columns of 16 bytes.
    Mat3,
    /// `mat4`.
    Mat4,
    /// `double` (GLSL 4.00; needs the adapter's `SHADER_F64`): 8 bytes.
    Double,
}

impl UniformType {
    /// The type of a GLSL type name.
    pub fn from_glsl(name: &str) -> Option<UniformType> {
        Some(match name {
            "float" => UniformType::Float,
            "int" => UniformType::Int,
            "bool" => UniformType::Bool,
            "vec2" => UniformType::Vec2,
            "vec3" => UniformType::Vec3,
            "vec4" => UniformType::Vec4,
            "ivec2" => UniformType::IVec2,
            "ivec3" => UniformType::IVec3,
            "ivec4" => UniformType::IVec4,
            "mat3" | "mat3x3" => UniformType::Mat3,
            "mat4" | "mat4x4" => UniformType::Mat4,
            "double" => UniformType::Double,
            _ => return None,
        })
    }

    /// The GLSL name.
    pub fn glsl(self) -> &'static str {
        match self {
            UniformType::Float => "float",
            UniformType::Int => "int",
            UniformType::Bool => "bool",
            UniformType::Vec2 => "vec2",
            UniformType::Vec3 => "vec3",
            UniformType::Vec4 => "vec4",
            UniformType::IVec2 => "ivec2",
            UniformType::IVec3 => "ivec3",
            UniformType::IVec4 => "ivec4",
            UniformType::Mat3 => "mat3",
            UniformType::Mat4 => "mat4",
            UniformType::Double => "double",
        }
    }

    /// Bytes the value occupies in the block (a `mat3` is 48: std140 pads
    /// each column to 16).
    pub fn size(self) -> u32 {
        match self {
            UniformType::Float | UniformType::Int | UniformType::Bool => 4,
            UniformType::Vec2 | UniformType::IVec2 | UniformType::Double => 8,
            UniformType::Vec3 | UniformType::IVec3 => 12,
            UniformType::Vec4 | UniformType::IVec4 => 16,
            UniformType::Mat3 => 48,
            UniformType::Mat4 => 64,
        }
    }

    /// The std140 stride of an array of this type: its size rounded up to
    /// a vec4 (OpenGL 4.5 §7.6.2.2, rule 4).
    pub fn array_stride(self) -> u32 {
        self.size().next_multiple_of(16)
    }

    /// Number of scalar components (9 and 16 for the matrices).
    pub fn components(self) -> usize {
        match self {
            UniformType::Float | UniformType::Int | UniformType::Bool | UniformType::Double => 1,
            UniformType::Vec2 | UniformType::IVec2 => 2,
            UniformType::Vec3 | UniformType::IVec3 => 3,
            UniformType::Vec4 | UniformType::IVec4 => 4,
            UniformType::Mat3 => 9,
            UniformType::Mat4 => 16,
        }
    }
}

impl fmt::Display for UniformType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.glsl())
    }
}

/// A varying: a vertex output linked by name to a fragment input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Varying {
    /// Its name in both stages.
    pub name: String,
    /// Its GLSL type (`vec3`, `float`, …, with `[N]` for an array).
    pub ty: String,
    /// The location both stages use.
    pub location: u32,
    /// `flat`: not interpolated (the provoking vertex's value).
    pub flat: bool,
    /// `noperspective`: interpolated linearly in window space.
    pub noperspective: bool,
    /// Whether the fragment stage reads it.
    pub used_by_fragment: bool,
}

/// A texture uniform (`uniform sampler2D uTex;`), split as Vulkan GLSL needs
/// into a texture and a sampler binding.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sampler {
    /// The uniform's name.
    pub name: String,
    /// Its dimension.
    pub kind: SamplerKind,
    /// Binding of the texture in group 0.
    pub texture_binding: u32,
    /// Binding of the sampler in group 0.
    pub sampler_binding: u32,
}

/// The sampler types the translator understands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SamplerKind {
    /// `sampler1D`.
    D1,
    /// `sampler2D`.
    D2,
    /// `sampler3D`.
    D3,
    /// `samplerCube`.
    Cube,
}
