//! Which formulas apply: the specular choice and the ambient rule.

/// The rules a lighting evaluation follows: the chapter's and OpenGL's
/// programs differ only here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rules {
    /// How the specular highlight is computed.
    pub specular: Specular,
    /// Whether attenuation and the spot act on each light's ambient term.
    pub ambient: AmbientRule,
}

impl Rules {
    /// Fixed-function OpenGL: half-angle specular, ambient attenuated and
    /// spot-scaled.
    pub const OPENGL: Rules = Rules { specular: Specular::HalfAngle, ambient: AmbientRule::OpenGl };
    /// The chapter's `ADSLightModel`: reflection-vector specular, ambient
    /// neither attenuated nor spot-scaled.
    pub const BOOK: Rules = Rules { specular: Specular::Reflection, ambient: AmbientRule::Book };
}

impl Default for Rules {
    fn default() -> Self {
        Rules::OPENGL
    }
}

/// The specular term's formula.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Specular {
    /// `max(R·E, 0)^SH` with `R = 2(N·L)N − L`: the chapter's `ADSLightModel`
    /// (GLSL `reflect(-L, N)`).
    Reflection,
    /// `max(N·H, 0)^SH` with `H = normalize(L + E)`: fixed-function OpenGL
    /// (OpenGL 2.1 eq. 2.1) and the chapter's alternative (Figure 6.6, left).
    #[default]
    HalfAngle,
    /// The chapter's anisotropic term (Figure 6.7):
    /// `(dl·de + sqrt(1−dl²)·sqrt(1−de²))^SH` with `dl = T·L`, `de = T·E`,
    /// where T is the brush direction the [`Brush`] picks.
    Anisotropic(Brush),
}

/// The brush direction T of anisotropic specular.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Brush {
    /// T is the surface tangent as given (on the chapter's sphere, the tangent
    /// normal to the polar arc: Figure 6.7, right).
    #[default]
    Tangent,
    /// T is the tangent turned 90° about N, `B = N × T` (on the sphere, the
    /// direction along the polar arc toward the poles: exercise 5).
    Bitangent,
}

/// What happens to each light's ambient term `a_m·a_i`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AmbientRule {
    /// OpenGL 2.1 eq. 2.1: attenuation and the spot factor scale the ambient
    /// term like the diffuse and specular ones.
    #[default]
    OpenGl,
    /// The chapter: "Attenuation does not act on the ambient light
    /// component", and a spot light's ambient is always present ("The color
    /// always includes the ambient light").
    Book,
}
