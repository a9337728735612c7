//! One light source: OpenGL's `gl_LightSource[i]`, the book's `uLightSource[i]`.

use glam::{Vec3, Vec4};

/// A light source, with OpenGL's state and defaults (OpenGL 2.1 table 6.10).
///
/// Mirrors the GLSL struct `uLightSource[i]` (`gl_LightSourceParameters`):
/// `position`, `ambient`, `diffuse`, `specular`, `spotDirection`,
/// `spotExponent`, `spotCutoff`, `constantAttenuation`, `linearAttenuation`,
/// `quadraticAttenuation`. Positions and directions are in eye coordinates,
/// as OpenGL stores them after `glLight` applied the modelview matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Homogeneous eye-space position (`position`). `w = 0` makes a
    /// directional light shining from the direction `xyz` (a point at
    /// infinity); otherwise the light sits at `xyz / w`.
    pub position: Vec4,
    /// Ambient colour `a_i` (`ambient`).
    pub ambient: Vec4,
    /// Diffuse colour `d_i` (`diffuse`).
    pub diffuse: Vec4,
    /// Specular colour `s_i` (`specular`).
    pub specular: Vec4,
    /// The spot cone (`spotDirection`, `spotExponent`, `spotCutoff`); a cutoff
    /// of 180° is no spot at all.
    pub spot: Spot,
    /// Distance attenuation (`constantAttenuation`, `linearAttenuation`,
    /// `quadraticAttenuation`).
    pub attenuation: Attenuation,
}

impl Light {
    /// OpenGL's initial state of `GL_LIGHT0 + index`: light 0 has white diffuse
    /// and specular, every other light black ones; all are directional from
    /// +z, `(0, 0, 1, 0)`, with black ambient and no spot or attenuation.
    pub fn gl_default(index: usize) -> Light {
        let colour = if index == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Light {
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: colour,
            specular: colour,
            spot: Spot::NONE,
            attenuation: Attenuation::NONE,
        }
    }

    /// A white light at `position` (eye space), ambient black, as the chapter's
    /// stubs and most course shaders set one up.
    pub fn white_at(position: Vec4) -> Light {
        Light { position, ..Light::gl_default(0) }
    }

    /// Whether this is a directional light (w = 0).
    pub fn is_directional(&self) -> bool {
        self.position.w == 0.0
    }
}

impl Default for Light {
    /// The state of a light other than light 0 (black diffuse and specular).
    fn default() -> Self {
        Light::gl_default(1)
    }
}

/// A spot light's cone: OpenGL's `spotDirection`, `spotExponent` and
/// `spotCutoff`, plus the edge the chapter's Figure 6.2 contrasts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    /// Eye-space axis of the cone (`spotDirection`); normalized before use.
    pub direction: Vec3,
    /// Exponent of the cosine fall-off inside the cone (`spotExponent`).
    pub exponent: f32,
    /// Half-angle of the cone in degrees (`spotCutoff`); 180 means the light
    /// is not a spot. OpenGL accepts 0–90 and 180.
    pub cutoff: f32,
    /// Hard edge (OpenGL) or the chapter's fuzzy smoothstep edge.
    pub edge: SpotEdge,
}

impl Spot {
    /// No cone: OpenGL's default (cutoff 180°, direction (0,0,−1), exponent 0).
    pub const NONE: Spot =
        Spot { direction: Vec3::new(0.0, 0.0, -1.0), exponent: 0.0, cutoff: 180.0, edge: SpotEdge::Hard };

    /// Whether the light is a spot at all (cutoff ≠ 180°).
    pub fn is_spot(&self) -> bool {
        self.cutoff != 180.0
    }
}

impl Default for Spot {
    fn default() -> Self {
        Spot::NONE
    }
}

/// The edge of a spot light's cone.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum SpotEdge {
    /// OpenGL's edge: full light inside the cutoff, none outside
    /// (Figure 6.2, top).
    #[default]
    Hard,
    /// The chapter's fuzzy spot (Figure 6.2, bottom): a `smoothstep` ramp of
    /// `width` degrees centred on the cutoff angle.
    Fuzzy {
        /// Width of the ramp in degrees, centred on the cutoff.
        width: f32,
    },
}

/// OpenGL's distance attenuation `1 / (k_c + k_l·d + k_q·d²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attenuation {
    /// `k_c`, `constantAttenuation` (default 1).
    pub constant: f32,
    /// `k_l`, `linearAttenuation` (default 0).
    pub linear: f32,
    /// `k_q`, `quadraticAttenuation` (default 0).
    pub quadratic: f32,
}

impl Attenuation {
    /// No attenuation: OpenGL's default (1, 0, 0).
    pub const NONE: Attenuation = Attenuation { constant: 1.0, linear: 0.0, quadratic: 0.0 };
}

impl Default for Attenuation {
    fn default() -> Self {
        Attenuation::NONE
    }
}
