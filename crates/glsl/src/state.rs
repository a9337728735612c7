//! The state block's Rust mirror: what crates/gpu uploads to binding 0.
//!
//! The block is defined once, as GLSL text, in `state.glsl` ([`GLSL`]); the
//! translator inserts that text into every stage, and the types here repeat
//! its std140 layout byte for byte: `#[repr(C)]`, only `[f32; 4]`, `f32` and
//! `i32` members, vec3s paired with a scalar, `mat3` as three padded columns,
//! explicit tail padding. `tests/layout.rs` compiles the GLSL with naga and
//! compares every member's offset and each struct's size with these types, so
//! a layout slip fails on any machine, GPU or not.
//!
//! [`StateBlock::new`] fills the block from `shadelab_light`'s domain types the
//! way OpenGL derives its state (OpenGL 2.1 §2.11.3 for the normal matrix,
//! §2.14.1 and table 6.10 for the light parameters).

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4, Vec4Swizzles};
use shadelab_light::{AmbientRule, Brush, Light, LightModel, Material, Materials, Rules, Specular, SpotEdge, Viewer};

/// The GLSL text of the state block (`ShadelabLight`, `ShadelabMaterial` and
/// the `ShadelabState` uniform block at set 0, binding 0).
pub const GLSL: &str = include_str!("state.glsl");

/// The GLSL text of the surface block (`ShadelabSurface`, set 0, binding 2),
/// read by the `exact` program only.
pub const SURFACE_GLSL: &str = include_str!("surface.glsl");

/// Binding of the surface block in bind group 0.
pub const SURFACE_BINDING: u32 = 2;

/// Control points the surface block holds: 32 bicubic patches of 16.
pub const PATCH_POINTS: usize = 32 * 16;

/// `uSurfaceKind.x` values: which analytic surface the mesh samples.
pub mod surface_kind {
    /// No analytic surface: the interpolated normal (Phong).
    pub const NONE: i32 = 0;
    /// Sphere at the origin; params.x = radius.
    pub const SPHERE: i32 = 1;
    /// Torus around Z; params.x = major, y = minor radius.
    pub const TORUS: i32 = 2;
    /// Plane; params.xyz = normal.
    pub const PLANE: i32 = 3;
    /// Axis-aligned box; params.xyz = half extents.
    pub const CUBOID: i32 = 4;
    /// Cylinder along +Z; params.x = radius, y = length.
    pub const CYLINDER: i32 = 5;
    /// Cone along +Z; params.x = base radius, y = height.
    pub const CONE: i32 = 6;
    /// The teapot's Bézier patches in `uPatchPoints`.
    pub const TEAPOT: i32 = 7;
}

/// Lights the block holds (`uLightSource[MAX_LIGHTS]`); more are ignored.
pub const MAX_LIGHTS: usize = 8;

/// Binding of the state block in bind group 0.
pub const STATE_BINDING: u32 = 0;

/// Binding of the user block (`ShadelabUniforms`) in bind group 0.
pub const USER_BINDING: u32 = 1;

/// `uSpecularRule` values (the [`Specular`] choice).
pub mod specular_rule {
    /// `max(R·E, 0)^SH`.
    pub const REFLECTION: i32 = 0;
    /// `max(N·H, 0)^SH`.
    pub const HALF_ANGLE: i32 = 1;
    /// Anisotropic along the tangent T.
    pub const ANISOTROPIC_TANGENT: i32 = 2;
    /// Anisotropic along the bitangent N × T.
    pub const ANISOTROPIC_BITANGENT: i32 = 3;
}

/// `uAmbientRule` values (the [`AmbientRule`]).
pub mod ambient_rule {
    /// OpenGL: each light's ambient is attenuated and spot-scaled.
    pub const OPENGL: i32 = 0;
    /// The book: each light's ambient is always present, unscaled.
    pub const BOOK: i32 = 1;
}

/// One light, GLSL `ShadelabLight` (`gl_LightSource[i]`, `uLightSource[i]`),
/// eye space, 128 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct LightBlock {
    /// `ambient` (offset 0).
    pub ambient: [f32; 4],
    /// `diffuse` (16).
    pub diffuse: [f32; 4],
    /// `specular` (32).
    pub specular: [f32; 4],
    /// `position` (48), homogeneous; w = 0 is directional.
    pub position: [f32; 4],
    /// `halfVector` (64): OpenGL's `normalize(normalize(position.xyz) + (0,0,1))`.
    pub half_vector: [f32; 4],
    /// `spotDirection` (80).
    pub spot_direction: [f32; 3],
    /// `spotExponent` (92).
    pub spot_exponent: f32,
    /// `spotCutoff` (96), degrees; 180 = not a spot.
    pub spot_cutoff: f32,
    /// `spotCosCutoff` (100), `cos(spotCutoff)`.
    pub spot_cos_cutoff: f32,
    /// `constantAttenuation` (104).
    pub constant_attenuation: f32,
    /// `linearAttenuation` (108).
    pub linear_attenuation: f32,
    /// `quadraticAttenuation` (112).
    pub quadratic_attenuation: f32,
    /// `spotEdgeWidth` (116): fuzzy edge width in degrees, 0 = hard edge.
    pub spot_edge_width: f32,
    /// `_pad0` (120).
    pub _pad0: f32,
    /// `_pad1` (124).
    pub _pad1: f32,
}

/// A material, GLSL `ShadelabMaterial` (`gl_FrontMaterial`, `uFrontMaterial`), 80 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct GpuMaterial {
    /// `emission` (0).
    pub emission: [f32; 4],
    /// `ambient` (16).
    pub ambient: [f32; 4],
    /// `diffuse` (32).
    pub diffuse: [f32; 4],
    /// `specular` (48).
    pub specular: [f32; 4],
    /// `shininess` (64).
    pub shininess: f32,
    /// `_pad0`, `_pad1`, `_pad2` (68..80).
    pub _pad: [f32; 3],
}

/// A light's products with a material, GLSL `ShadelabLightProduct`
/// (`gl_FrontLightProduct[i]`, `gl_BackLightProduct[i]`), 48 bytes: each
/// colour the componentwise product of the material's and the light's
/// (GLSL 1.20 §7.5, as Mesa derives it).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct LightProductBlock {
    /// `ambient` (0).
    pub ambient: [f32; 4],
    /// `diffuse` (16).
    pub diffuse: [f32; 4],
    /// `specular` (32).
    pub specular: [f32; 4],
}

impl LightProductBlock {
    /// The products of `material` and `light`.
    pub fn new(material: &Material, light: &Light) -> LightProductBlock {
        LightProductBlock {
            ambient: (material.ambient * light.ambient).to_array(),
            diffuse: (material.diffuse * light.diffuse).to_array(),
            specular: (material.specular * light.specular).to_array(),
        }
    }
}

/// `gl_FrontLightModelProduct.sceneColor`: the material's emission plus its
/// ambient times the light model's, alpha the material's diffuse alpha (as
/// Mesa derives it; GLSL 1.20 §7.5).
pub fn scene_color(material: &Material, model: &LightModel) -> [f32; 4] {
    let rgb = material.emission.xyz() + material.ambient.xyz() * model.ambient.xyz();
    rgb.extend(material.diffuse.w).to_array()
}

/// The light-model part of the state (`uLightModelAmbient`, `uLocalViewer`,
/// `uTwoSided`) as the block stores it; [`StateBlock::new`] writes these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightModelBlock {
    /// `uLightModelAmbient` (`gl_LightModel.ambient`).
    pub ambient: [f32; 4],
    /// `uLocalViewer`: 1 for [`Viewer::Local`], else 0.
    pub local_viewer: i32,
    /// `uTwoSided`: 1 for two-sided lighting, else 0.
    pub two_sided: i32,
}

/// The whole block, GLSL `ShadelabState` (set 0, binding 0), 2368 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct StateBlock {
    /// `uModelViewMatrix` (0), columns.
    pub model_view: [[f32; 4]; 4],
    /// `uProjectionMatrix` (64), OpenGL clip space.
    pub projection: [[f32; 4]; 4],
    /// `uModelViewProjectionMatrix` (128) = projection · model-view.
    pub model_view_projection: [[f32; 4]; 4],
    /// `uModelMatrix` (192), object → world.
    pub model: [[f32; 4]; 4],
    /// `uNormalMatrix` (256): three columns, each padded to a vec4 (std140).
    pub normal_matrix: [[f32; 4]; 3],
    /// `uLightModelAmbient` (304).
    pub light_model_ambient: [f32; 4],
    /// `uColor` (320): the GLIB `Color`.
    pub color: [f32; 4],
    /// `uLightCount` (336).
    pub light_count: i32,
    /// `uLocalViewer` (340).
    pub local_viewer: i32,
    /// `uTwoSided` (344).
    pub two_sided: i32,
    /// `uSpecularRule` (348), see [`specular_rule`].
    pub specular_rule: i32,
    /// `uAmbientRule` (352), see [`ambient_rule`].
    pub ambient_rule: i32,
    /// `uSupersample` (356): target pixels per image pixel along each side
    /// (2 for `--samples 4`), which `gl_FragCoord` and the derivatives of the
    /// user's GLSL divide out; 1 in a render-to-texture pass, and for the
    /// built-in programs (drawn in target pixels, as the CPU draws them).
    pub supersample: i32,
    /// `uViewport` (360): target size in pixels.
    pub viewport: [f32; 2],
    /// `uSeparateSpecular` (368): 1 under `GL_SEPARATE_SPECULAR_COLOR`
    /// ([`LightModel::separate_specular`]), else 0.
    pub separate_specular: i32,
    /// Padding to the materials' 16-byte alignment (372..384).
    pub _pad0: [i32; 3],
    /// `uFrontMaterial` (384).
    pub front_material: GpuMaterial,
    /// `uBackMaterial` (464).
    pub back_material: GpuMaterial,
    /// `uLightSource[8]` (544..1568).
    pub lights: [LightBlock; MAX_LIGHTS],
    /// `uFrontLightModelProduct` (1568): `gl_FrontLightModelProduct.sceneColor`.
    pub front_scene_color: [f32; 4],
    /// `uBackLightModelProduct` (1584).
    pub back_scene_color: [f32; 4],
    /// `uFrontLightProduct[8]` (1600..1984): `gl_FrontLightProduct[i]`.
    pub front_light_products: [LightProductBlock; MAX_LIGHTS],
    /// `uBackLightProduct[8]` (1984..2368).
    pub back_light_products: [LightProductBlock; MAX_LIGHTS],
}

/// The surface block, GLSL `ShadelabSurface` (set 0, binding 2), 8224 bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct GpuSurface {
    /// `uSurfaceKind` (0): x is a [`surface_kind`] value, yzw 0.
    pub kind: [i32; 4],
    /// `uSurfaceParams` (16): the shape's parameters.
    pub params: [f32; 4],
    /// `uPatchPoints` (32): teapot control points, see `surface.glsl`.
    pub patch_points: [[f32; 4]; PATCH_POINTS],
}

impl GpuSurface {
    /// A surface of `kind` with `params` and no patch points.
    pub fn new(kind: i32, params: [f32; 4]) -> GpuSurface {
        GpuSurface { kind: [kind, 0, 0, 0], params, patch_points: [[0.0; 4]; PATCH_POINTS] }
    }

    /// The block's bytes.
    pub fn as_bytes(&self) -> &[u8] {
        bytemuck::bytes_of(self)
    }
}

impl From<&Light> for LightBlock {
    fn from(light: &Light) -> LightBlock {
        let spot = &light.spot;
        LightBlock {
            ambient: light.ambient.to_array(),
            diffuse: light.diffuse.to_array(),
            specular: light.specular.to_array(),
            position: light.position.to_array(),
            half_vector: half_vector(light.position).extend(0.0).to_array(),
            spot_direction: spot.direction.to_array(),
            spot_exponent: spot.exponent,
            spot_cutoff: spot.cutoff,
            spot_cos_cutoff: spot.cutoff.to_radians().cos(),
            constant_attenuation: light.attenuation.constant,
            linear_attenuation: light.attenuation.linear,
            quadratic_attenuation: light.attenuation.quadratic,
            spot_edge_width: match spot.edge {
                SpotEdge::Hard => 0.0,
                SpotEdge::Fuzzy { width } => width,
            },
            _pad0: 0.0,
            _pad1: 0.0,
        }
    }
}

impl From<&Material> for GpuMaterial {
    fn from(m: &Material) -> GpuMaterial {
        GpuMaterial {
            emission: m.emission.to_array(),
            ambient: m.ambient.to_array(),
            diffuse: m.diffuse.to_array(),
            specular: m.specular.to_array(),
            shininess: m.shininess,
            _pad: [0.0; 3],
        }
    }
}

impl From<&LightModel> for LightModelBlock {
    fn from(model: &LightModel) -> LightModelBlock {
        LightModelBlock {
            ambient: model.ambient.to_array(),
            local_viewer: i32::from(model.viewer == Viewer::Local),
            two_sided: i32::from(model.two_sided),
        }
    }
}

impl StateBlock {
    /// The block for one object: matrices derived as OpenGL derives them, the
    /// first [`MAX_LIGHTS`] lights, and the [`Rules`] as `uSpecularRule` /
    /// `uAmbientRule`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model_view: Mat4,
        projection: Mat4,
        model: Mat4,
        color: Vec4,
        viewport: Vec2,
        materials: &Materials,
        lights: &[Light],
        light_model: &LightModel,
        rules: Rules,
    ) -> StateBlock {
        let mut gpu_lights = [LightBlock::from(&Light::default()); MAX_LIGHTS];
        let count = lights.len().min(MAX_LIGHTS);
        for (slot, light) in gpu_lights.iter_mut().zip(lights) {
            *slot = LightBlock::from(light);
        }
        let products = |material: &Material| {
            let mut products = [LightProductBlock::zeroed(); MAX_LIGHTS];
            for (slot, light) in products.iter_mut().zip(lights) {
                *slot = LightProductBlock::new(material, light);
            }
            products
        };
        let n = normal_matrix(model_view);
        let model_state = LightModelBlock::from(light_model);
        StateBlock {
            model_view: model_view.to_cols_array_2d(),
            projection: projection.to_cols_array_2d(),
            model_view_projection: (projection * model_view).to_cols_array_2d(),
            model: model.to_cols_array_2d(),
            normal_matrix: [
                n.x_axis.extend(0.0).to_array(),
                n.y_axis.extend(0.0).to_array(),
                n.z_axis.extend(0.0).to_array(),
            ],
            light_model_ambient: model_state.ambient,
            color: color.to_array(),
            light_count: count as i32,
            local_viewer: model_state.local_viewer,
            two_sided: model_state.two_sided,
            specular_rule: match rules.specular {
                Specular::Reflection => specular_rule::REFLECTION,
                Specular::HalfAngle => specular_rule::HALF_ANGLE,
                Specular::Anisotropic(Brush::Tangent) => specular_rule::ANISOTROPIC_TANGENT,
                Specular::Anisotropic(Brush::Bitangent) => specular_rule::ANISOTROPIC_BITANGENT,
            },
            ambient_rule: match rules.ambient {
                AmbientRule::OpenGl => ambient_rule::OPENGL,
                AmbientRule::Book => ambient_rule::BOOK,
            },
            supersample: 1,
            viewport: viewport.to_array(),
            separate_specular: i32::from(light_model.separate_specular),
            _pad0: [0; 3],
            front_material: GpuMaterial::from(&materials.front),
            back_material: GpuMaterial::from(&materials.back),
            lights: gpu_lights,
            front_scene_color: scene_color(&materials.front, light_model),
            back_scene_color: scene_color(&materials.back, light_model),
            front_light_products: products(&materials.front),
            back_light_products: products(&materials.back),
        }
    }

    /// The block's bytes, ready for a uniform buffer.
    pub fn as_bytes(&self) -> &[u8] {
        bytemuck::bytes_of(self)
    }
}

/// The normal matrix, the inverse transpose of the model-view's upper 3×3
/// (OpenGL 2.1 §2.11.3), exactly as `shadelab_raster::programs::normal_matrix`
/// computes it: a singular matrix gives the upper 3×3 itself, never NaN.
pub fn normal_matrix(model_view: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(model_view);
    if m.determinant().abs() > f32::MIN_POSITIVE { m.inverse().transpose() } else { m }
}

/// OpenGL's `halfVector` of a light (the infinite-viewer half vector that
/// fixed-function lighting uses for directional lights):
/// `normalize(normalize(position.xyz) + (0, 0, 1))`; zero where undefined.
pub fn half_vector(position: Vec4) -> Vec3 {
    (position.xyz().normalize_or_zero() + Vec3::Z).normalize_or_zero()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_the_std140_sizes() {
        assert_eq!(std::mem::size_of::<LightBlock>(), 128);
        assert_eq!(std::mem::size_of::<GpuMaterial>(), 80);
        assert_eq!(std::mem::size_of::<LightProductBlock>(), 48);
        assert_eq!(std::mem::size_of::<StateBlock>(), 2368);
        assert_eq!(std::mem::size_of::<GpuSurface>(), 8224);
    }

    #[test]
    fn new_derives_what_opengl_derives() {
        let mv = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0)) * Mat4::from_scale(Vec3::splat(2.0));
        let p =
            Mat4::from_cols(Vec4::X, Vec4::Y * 2.0, Vec4::new(0.0, 0.0, -1.2, -1.0), Vec4::new(0.0, 0.0, -2.2, 0.0));
        let lights = [Light::gl_default(0); 10];
        let s = StateBlock::new(
            mv,
            p,
            Mat4::IDENTITY,
            Vec4::ONE,
            Vec2::new(64.0, 32.0),
            &Materials::default(),
            &lights,
            &LightModel::BOOK,
            Rules::BOOK,
        );
        assert_eq!(s.light_count, 8);
        assert_eq!(s.model_view_projection, (p * mv).to_cols_array_2d());
        assert_eq!(s.normal_matrix[0], [0.5, 0.0, 0.0, 0.0]);
        assert_eq!((s.local_viewer, s.specular_rule, s.ambient_rule), (1, 0, 1));
        assert_eq!(s.lights[0].spot_cos_cutoff, -1.0);
        let h = s.lights[0].half_vector;
        assert_eq!(h, [0.0, 0.0, 1.0, 0.0]);
    }

    #[test]
    fn light_and_light_model_products_are_componentwise() {
        let material = Material {
            emission: Vec4::new(0.1, 0.0, 0.0, 1.0),
            ambient: Vec4::new(0.5, 0.5, 0.5, 1.0),
            diffuse: Vec4::new(0.5, 0.25, 1.0, 0.75),
            specular: Vec4::new(1.0, 1.0, 1.0, 1.0),
            shininess: 10.0,
        };
        let light = Light {
            ambient: Vec4::new(0.5, 0.5, 0.5, 1.0),
            diffuse: Vec4::new(1.0, 0.5, 0.5, 1.0),
            ..Light::gl_default(0)
        };
        let model = LightModel { ambient: Vec4::new(0.2, 0.4, 0.6, 1.0), ..LightModel::GL_DEFAULT };
        let p = LightProductBlock::new(&material, &light);
        assert_eq!(p.ambient, [0.25, 0.25, 0.25, 1.0]);
        assert_eq!(p.diffuse, [0.5, 0.125, 0.5, 0.75]);
        assert_eq!(p.specular, [1.0; 4]);
        // Emission + ambient × the model's, alpha from the diffuse.
        assert_eq!(scene_color(&material, &model), [0.2, 0.2, 0.3, 0.75]);
        let s = StateBlock::new(
            Mat4::IDENTITY,
            Mat4::IDENTITY,
            Mat4::IDENTITY,
            Vec4::ONE,
            Vec2::ONE,
            &Materials { front: material, back: Material::default() },
            &[light],
            &model,
            Rules::OPENGL,
        );
        assert_eq!(s.front_light_products[0], p);
        assert_eq!(s.front_light_products[1], LightProductBlock::zeroed());
        assert_eq!(s.front_scene_color, [0.2, 0.2, 0.3, 0.75]);
    }
}
