//! Evaluating the equation at a point: the per-light terms, their sum, and
//! the breakdown `shadelab explain` prints.
//!
//! [`light_terms`] is the one place a light's contribution is computed;
//! [`shade`] adds those contributions, and [`breakdown`] keeps them. The
//! per-fragment loops of the renderers call [`shade`], so it allocates
//! nothing and computes only the specular vector the rules ask for.

use glam::{Vec3, Vec4, Vec4Swizzles};

use crate::terms;
use crate::{AmbientRule, Brush, Light, LightModel, Material, Rules, Specular, Viewer};

/// A point being lit, in eye coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SurfacePoint {
    /// Eye-space position V.
    pub position: Vec3,
    /// Surface normal N (normalized here; zero length is allowed).
    pub normal: Vec3,
    /// Tangent T for anisotropic specular (normalized here; zero when the
    /// surface has none).
    pub tangent: Vec3,
    /// The diffuse cosine `max(N·L, 0)` when the program computed it
    /// elsewhere, for every light: the chapter's spot shader (Figure 6.2)
    /// lights diffusely at the vertices and interpolates that intensity
    /// (`vLightIntensity`) to the fragment. `None`: computed here from N and L.
    pub diffuse_cosine: Option<f32>,
}

impl SurfacePoint {
    /// A point whose diffuse cosine is computed from its own N and L.
    pub fn new(position: Vec3, normal: Vec3, tangent: Vec3) -> SurfacePoint {
        SurfacePoint { position, normal, tangent, diffuse_cosine: None }
    }
}

/// The vector the specular term was measured against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecularVector {
    /// R, the reflection of L; the cosine is R·E.
    Reflection(Vec3),
    /// H, the half-angle vector; the cosine is N·H.
    HalfAngle(Vec3),
    /// T, the brush direction; the cosine is the anisotropic term.
    Brush(Vec3),
}

/// One light's contribution at a point, term by term.
///
/// `ambient`, `diffuse` and `specular` are final: the attenuation and spot
/// factors that apply under the [`Rules`] are already multiplied in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightTerms {
    /// L, unit vector from the point to the light (zero at the light).
    pub l: Vec3,
    /// Distance to a positional light; `None` for a directional one.
    pub distance: Option<f32>,
    /// N·L (not clamped).
    pub n_dot_l: f32,
    /// The diffuse cosine the diffuse term used: `max(N·L, 0)`, or the one the
    /// point was given ([`SurfacePoint::diffuse_cosine`]).
    pub lambert: f32,
    /// The specular vector R, H or T.
    pub specular_vector: SpecularVector,
    /// R·E, N·H or the anisotropic cosine (not clamped).
    pub specular_cosine: f32,
    /// `max(cosine, 0)^SH` (before the `N·L > 0` test).
    pub specular_power: f32,
    /// The spot-axis cosine `−L·D` (1 when the light is not a spot).
    pub spot_cosine: f32,
    /// The attenuation factor (1 for a directional light).
    pub attenuation: f32,
    /// The spot factor (1 when the light is not a spot).
    pub spot: f32,
    /// Ambient contribution.
    pub ambient: Vec3,
    /// Diffuse contribution.
    pub diffuse: Vec3,
    /// Specular contribution.
    pub specular: Vec3,
}

impl LightTerms {
    /// The light's whole contribution, `ambient + diffuse + specular`.
    pub fn sum(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }
}

/// The lighting at a point with every term that made it.
#[derive(Debug, Clone, PartialEq)]
pub struct Breakdown {
    /// N as used (normalized).
    pub n: Vec3,
    /// E as used.
    pub e: Vec3,
    /// T as used (normalized; zero when none).
    pub t: Vec3,
    /// The material's emission `e_m`.
    pub emission: Vec3,
    /// The global ambient term `a_m·a_scene`.
    pub scene_ambient: Vec3,
    /// Each light's terms, in light order.
    pub lights: Vec<LightTerms>,
    /// The sum of everything before clamping.
    pub sum: Vec3,
    /// The final colour: the sum clamped to [0, 1], alpha from the material's
    /// diffuse; equal to what [`shade`] returns.
    pub color: Vec4,
}

/// The eye vector E at eye-space `position` for a viewer.
#[inline]
pub fn eye_vector(viewer: Viewer, position: Vec3) -> Vec3 {
    match viewer {
        Viewer::Infinite => Vec3::Z,
        Viewer::Local => (-position).normalize_or_zero(),
    }
}

/// L, the unit vector from eye-space `position` to the light, and the
/// distance to a positional light: a directional light (w = 0) shines from
/// xyz, a positional one sits at xyz / w (OpenGL 2.1 §2.14.1). L is zero at
/// the light.
#[inline]
pub fn light_vector(light: &Light, position: Vec3) -> (Vec3, Option<f32>) {
    if light.position.w == 0.0 {
        return (light.position.xyz().normalize_or_zero(), None);
    }
    let to_light = light.position.xyz() / light.position.w - position;
    let distance = to_light.length();
    let l = if distance > 0.0 && distance.is_finite() { to_light / distance } else { Vec3::ZERO };
    (l, Some(distance))
}

/// A [`SurfacePoint`] with its unit vectors, as each light's terms read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitPoint {
    /// Eye-space position V.
    pub position: Vec3,
    /// Unit normal N (zero where the point's normal was).
    pub n: Vec3,
    /// Unit eye vector E.
    pub e: Vec3,
    /// Unit tangent T, or zero (only anisotropic specular reads it).
    pub t: Vec3,
    /// [`SurfacePoint::diffuse_cosine`].
    pub diffuse_cosine: Option<f32>,
}

impl UnitPoint {
    /// `point`'s unit vectors under `model` (the local or infinite viewer)
    /// and `rules`.
    #[inline]
    pub fn of(point: &SurfacePoint, model: &LightModel, rules: Rules) -> UnitPoint {
        // Only anisotropic specular reads the tangent.
        let t = match rules.specular {
            Specular::Anisotropic(_) => point.tangent.normalize_or_zero(),
            _ => Vec3::ZERO,
        };
        let (n, e) = (point.normal.normalize_or_zero(), eye_vector(model.viewer, point.position));
        UnitPoint { position: point.position, n, e, t, diffuse_cosine: point.diffuse_cosine }
    }
}

/// One light's terms at `point`.
#[inline]
pub fn light_terms(point: &UnitPoint, material: &Material, light: &Light, rules: Rules) -> LightTerms {
    let UnitPoint { position, n, e, t, diffuse_cosine } = *point;
    let (l, distance) = light_vector(light, position);
    // OpenGL's default attenuation (1, 0, 0) is exactly 1: skip the division.
    let attenuation = match distance {
        Some(d) if light.attenuation != crate::Attenuation::NONE => terms::attenuation(&light.attenuation, d),
        _ => 1.0,
    };
    let spot_cosine = if light.spot.is_spot() { terms::spot_cosine(&light.spot, l) } else { 1.0 };
    let spot = terms::spot_factor(&light.spot, spot_cosine);
    let scale = attenuation * spot;

    let n_dot_l = n.dot(l);
    let (specular_vector, specular_cosine) = match rules.specular {
        Specular::Reflection => {
            let r = terms::reflection(n, l);
            (SpecularVector::Reflection(r), r.dot(e))
        }
        Specular::HalfAngle => {
            let h = terms::half_angle(l, e);
            (SpecularVector::HalfAngle(h), n.dot(h))
        }
        Specular::Anisotropic(brush) => {
            let brush = match brush {
                Brush::Tangent => t,
                Brush::Bitangent => n.cross(t).normalize_or_zero(),
            };
            // A surface without a tangent has no brushing direction, hence no
            // anisotropic highlight.
            let cosine = if brush == Vec3::ZERO { 0.0 } else { terms::anisotropic_cosine(brush, l, e) };
            (SpecularVector::Brush(brush), cosine)
        }
    };
    let specular_power = terms::specular_power(specular_cosine, material.shininess);

    let ambient = terms::ambient(light.ambient.xyz(), material.ambient.xyz());
    let ambient = match rules.ambient {
        AmbientRule::OpenGl => ambient * scale,
        AmbientRule::Book => ambient,
    };
    let lambert = diffuse_cosine.unwrap_or_else(|| terms::lambert(n, l));
    let diffuse = terms::diffuse(light.diffuse.xyz(), material.diffuse.xyz(), lambert) * scale;
    let specular = terms::specular(light.specular.xyz(), material.specular.xyz(), n_dot_l, specular_power) * scale;

    LightTerms {
        l,
        distance,
        n_dot_l,
        lambert,
        specular_vector,
        specular_cosine,
        specular_power,
        spot_cosine,
        attenuation,
        spot,
        ambient,
        diffuse,
        specular,
    }
}

/// The lit colour at `point` (the crate docs give the equation).
#[inline]
pub fn shade(point: &SurfacePoint, material: &Material, lights: &[Light], model: &LightModel, rules: Rules) -> Vec4 {
    let unit = UnitPoint::of(point, model, rules);
    let mut sum = unlit(material, model);
    for light in lights {
        sum += light_terms(&unit, material, light, rules).sum();
    }
    finish(sum, material.diffuse.w)
}

/// The lit colour at `point` split as OpenGL's colour control splits it:
/// `(primary, secondary)`. Under [`LightModel::separate_specular`] the
/// primary colour is the emission, ambient and diffuse terms and the
/// secondary the specular sum, each clamped to [0, 1] (OpenGL 2.1 §2.14.1;
/// the secondary's alpha is 0); otherwise the primary is [`shade`]'s colour
/// and the secondary black. Texturing modulates the primary only; the colour
/// sum (OpenGL 2.1 §3.11) adds the secondary after it.
#[inline]
pub fn shade_separate(
    point: &SurfacePoint,
    material: &Material,
    lights: &[Light],
    model: &LightModel,
    rules: Rules,
) -> (Vec4, Vec4) {
    if !model.separate_specular {
        return (shade(point, material, lights, model, rules), Vec4::ZERO);
    }
    let unit = UnitPoint::of(point, model, rules);
    let mut primary = unlit(material, model);
    let mut secondary = Vec3::ZERO;
    for light in lights {
        let terms = light_terms(&unit, material, light, rules);
        primary += terms.ambient + terms.diffuse;
        secondary += terms.specular;
    }
    (finish(primary, material.diffuse.w), finish(secondary, 0.0))
}

/// The same evaluation as [`shade`], with every term kept.
#[inline]
pub fn breakdown(
    point: &SurfacePoint,
    material: &Material,
    lights: &[Light],
    model: &LightModel,
    rules: Rules,
) -> Breakdown {
    let unit = UnitPoint::of(point, model, rules);
    let lights: Vec<LightTerms> = lights.iter().map(|light| light_terms(&unit, material, light, rules)).collect();
    let UnitPoint { n, e, t, .. } = unit;
    // Summed in the same order as `shade`, so the colours agree to the bit.
    let sum = lights.iter().fold(unlit(material, model), |sum, terms| sum + terms.sum());
    Breakdown {
        n,
        e,
        t,
        emission: material.emission.xyz(),
        scene_ambient: terms::ambient(model.ambient.xyz(), material.ambient.xyz()),
        lights,
        sum,
        color: finish(sum, material.diffuse.w),
    }
}

/// Emission plus the global ambient term: what a point gets with no light.
#[inline]
fn unlit(material: &Material, model: &LightModel) -> Vec3 {
    material.emission.xyz() + terms::ambient(model.ambient.xyz(), material.ambient.xyz())
}

/// Clamp each channel to [0, 1] as OpenGL does, with NaN as 0.
#[inline]
fn finish(sum: Vec3, alpha: f32) -> Vec4 {
    let clamp = |x: f32| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    Vec4::new(clamp(sum.x), clamp(sum.y), clamp(sum.z), clamp(alpha))
}
