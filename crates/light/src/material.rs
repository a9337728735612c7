//! Surface materials: OpenGL's `gl_FrontMaterial` and `gl_BackMaterial`.

use glam::Vec4;

/// A surface material, with OpenGL's defaults (OpenGL 2.1 table 6.11).
///
/// Mirrors the GLSL struct `uFrontMaterial` / `uBackMaterial`
/// (`gl_MaterialParameters`: `emission`, `ambient`, `diffuse`, `specular`,
/// `shininess`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Emitted colour `e_m`, added unlit (default black).
    pub emission: Vec4,
    /// Ambient reflectance `a_m`, the chapter's `M_A` (default 0.2).
    pub ambient: Vec4,
    /// Diffuse reflectance `d_m`, `M_D` (default 0.8); its alpha is the lit
    /// colour's alpha.
    pub diffuse: Vec4,
    /// Specular reflectance `s_m`, `M_S` (default black).
    pub specular: Vec4,
    /// Specular exponent `SH` (default 0; OpenGL allows 0–128).
    pub shininess: f32,
}

impl Material {
    /// OpenGL's initial material.
    pub const GL_DEFAULT: Material = Material {
        emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
        ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
        diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
        specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
        shininess: 0.0,
    };
}

impl Default for Material {
    fn default() -> Self {
        Material::GL_DEFAULT
    }
}

/// The front and back materials of a surface (`uFrontMaterial`,
/// `uBackMaterial`); the back one is used only with two-sided lighting.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Materials {
    /// Material of front faces (counter-clockwise in window space).
    pub front: Material,
    /// Material of back faces under two-sided lighting.
    pub back: Material,
}

impl Materials {
    /// The same material on both sides.
    pub fn both(material: Material) -> Materials {
        Materials { front: material, back: material }
    }
}
