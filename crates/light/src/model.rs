//! Scene-wide lighting state: OpenGL's light model (`gl_LightModel`).

use glam::{Vec3, Vec4};

use crate::Material;
use crate::Materials;

/// OpenGL's light model, with its defaults (OpenGL 2.1 table 6.9).
///
/// Mirrors the GLSL struct `uLightModel` (`gl_LightModelParameters`, whose only
/// member is `ambient`); the viewer, two-sidedness and colour control are
/// OpenGL state that GLSL does not expose (`GL_LIGHT_MODEL_LOCAL_VIEWER`,
/// `GL_LIGHT_MODEL_TWO_SIDE`, `GL_LIGHT_MODEL_COLOR_CONTROL`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightModel {
    /// Global ambient light `a_scene` (`ambient`, default 0.2).
    pub ambient: Vec4,
    /// Where the eye vector E points from.
    pub viewer: Viewer,
    /// Two-sided lighting: back faces lit with −N and the back material.
    pub two_sided: bool,
    /// `GL_SEPARATE_SPECULAR_COLOR` (OpenGL 1.2's colour control, 2.1
    /// §2.14.1): the specular sum is a secondary colour, added after
    /// texturing instead of modulated by it (see
    /// [`shade_separate`](crate::shade_separate)). Default `false`
    /// (`GL_SINGLE_COLOR`).
    pub separate_specular: bool,
}

impl LightModel {
    /// OpenGL's initial light model: ambient 0.2, infinite viewer, one-sided.
    pub const GL_DEFAULT: LightModel = LightModel {
        ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
        viewer: Viewer::Infinite,
        two_sided: false,
        separate_specular: false,
    };

    /// The model the chapter's `ADSLightModel` implies: no global ambient
    /// (only each light's ambient) and a local viewer
    /// (`viewv = normalize(vec3(0.) - myPosition)`).
    pub const BOOK: LightModel =
        LightModel { ambient: Vec4::new(0.0, 0.0, 0.0, 1.0), viewer: Viewer::Local, ..LightModel::GL_DEFAULT };

    /// The normal and material that light a face, as OpenGL chooses them
    /// (OpenGL 2.1 §2.14.1, "two-sided lighting"): back faces of a two-sided
    /// model are lit with −N and the back material; everything else with N and
    /// the front material.
    pub fn orient<'a>(&self, normal: Vec3, front_facing: bool, materials: &'a Materials) -> (Vec3, &'a Material) {
        if self.lights_back(front_facing) { (-normal, &materials.back) } else { (normal, &materials.front) }
    }

    /// Whether a face is lit as a back face (−N, the back material): only
    /// a back face of a two-sided model.
    pub fn lights_back(&self, front_facing: bool) -> bool {
        self.two_sided && !front_facing
    }
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel::GL_DEFAULT
    }
}

/// Where the eye vector E comes from (`GL_LIGHT_MODEL_LOCAL_VIEWER`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Viewer {
    /// OpenGL's default: E = (0, 0, 1) everywhere, even under a perspective
    /// camera.
    #[default]
    Infinite,
    /// E points from the point to the eye at the origin, as the chapter's
    /// `ADSLightModel` computes it.
    Local,
}
