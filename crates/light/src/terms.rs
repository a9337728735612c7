//! The terms of the lighting equation, one small function each.
//!
//! These are the functions the built-in GLSL programs in `shaders/` write
//! out under the same names, so the Rust and the GLSL read alike. Vectors are
//! unit length unless a function says otherwise; see the crate docs for the
//! symbols.

use glam::Vec3;

use crate::{Attenuation, Spot, SpotEdge};

/// The ambient term `A = L_A * M_A` (chapter; OpenGL 2.1 eq. 2.1 `a_cm·a_cli`).
#[inline]
pub fn ambient(light: Vec3, material: Vec3) -> Vec3 {
    light * material
}

/// Lambert's cosine `max(N·L, 0)`, the diffuse factor (chapter's `D`;
/// OpenGL's `n ⊙ VP_pli`).
#[inline]
pub fn lambert(n: Vec3, l: Vec3) -> f32 {
    n.dot(l).max(0.0)
}

/// The diffuse term `D = L_D * M_D * max(N·L, 0)`.
#[inline]
pub fn diffuse(light: Vec3, material: Vec3, lambert: f32) -> Vec3 {
    light * material * lambert
}

/// The reflection of the light vector about the normal, `R = 2(N·L)N − L`
/// (chapter; GLSL `reflect(-L, N)`). Unit when N and L are.
#[inline]
pub fn reflection(n: Vec3, l: Vec3) -> Vec3 {
    2.0 * n.dot(l) * n - l
}

/// The half-angle vector `H = normalize(L + E)` (chapter; OpenGL 2.1 eq. 2.1
/// `ĥ_i`). Zero when L and E are opposite.
#[inline]
pub fn half_angle(l: Vec3, e: Vec3) -> Vec3 {
    (l + e).normalize_or_zero()
}

/// The chapter's anisotropic cosine with brush direction T (Figure 6.7):
/// `dl·de + sqrt(1 − dl²)·sqrt(1 − de²)` with `dl = T·L`, `de = T·E`, which
/// is the cosine of the angle between E and the mirror of L on the cone
/// around T. The radicands are clamped at 0 against rounding.
#[inline]
pub fn anisotropic_cosine(t: Vec3, l: Vec3, e: Vec3) -> f32 {
    let dl = t.dot(l);
    let de = t.dot(e);
    dl * de + (1.0 - dl * dl).max(0.0).sqrt() * (1.0 - de * de).max(0.0).sqrt()
}

/// The specular power `max(cosine, 0)^SH`, with `x^0 = 1` (also `0^0`), as
/// the OpenGL 2.1 specification defines it, raised by [`power::pow`](crate::power::pow).
///
/// Mesa's fixed-function path departs from this for shininess 0 when the
/// light is a spot or has non-default attenuation (it computes
/// `pow(N·L, N·L)`); shadelab follows the specification.
#[inline]
pub fn specular_power(cosine: f32, shininess: f32) -> f32 {
    crate::power::pow(cosine.max(0.0), shininess)
}

/// The specular term `S = L_S * M_S * power`, present only where `N·L > 0`
/// (OpenGL's `f_i`: no highlight on a face turned away from the light).
#[inline]
pub fn specular(light: Vec3, material: Vec3, n_dot_l: f32, power: f32) -> Vec3 {
    if n_dot_l > 0.0 { light * material * power } else { Vec3::ZERO }
}

/// The attenuation factor `1 / (k_c + k_l·d + k_q·d²)` at eye-space distance
/// `d` from a positional light (chapter; OpenGL 2.1 eq. 2.1 `att_i`).
///
/// A denominator that is not positive and finite gives 0: the light is
/// off at that point rather than infinitely bright or NaN.
#[inline]
pub fn attenuation(k: &Attenuation, distance: f32) -> f32 {
    let denominator = k.constant + k.linear * distance + k.quadratic * distance * distance;
    if denominator > 0.0 && denominator.is_finite() { 1.0 / denominator } else { 0.0 }
}

/// GLSL's `smoothstep(edge0, edge1, x)`: 0 below `edge0`, 1 above `edge1`,
/// the cubic `3t² − 2t³` between. `edge0` must be less than `edge1`.
#[inline]
pub fn smoothstep(edge0: f32, edge1: f32, x: f32) -> f32 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The cosine of the angle between the spot axis and the ray from the light
/// to the point: `−L · normalize(spotDirection)` (OpenGL's `P_pli V · ŝ_dli`).
#[inline]
pub fn spot_cosine(spot: &Spot, l: Vec3) -> f32 {
    (-l).dot(spot.direction.normalize_or_zero())
}

/// The spot factor for a light whose spot-axis cosine is `cosine`
/// (OpenGL 2.1 eq. 2.1 `spot_i`, and the chapter's fuzzy spot).
///
/// - Not a spot (cutoff 180°): 1.
/// - Hard edge: `max(cosine, 0)^exponent` where `cosine ≥ cos(cutoff)`, else 0.
///   (The specification's `≥`; Mesa tests `>`, which differs only exactly on
///   the edge.)
/// - Fuzzy edge of width w: `max(cosine, 0)^exponent ·
///   smoothstep(cos(cutoff + w/2), cos(cutoff − w/2), cosine)`, the chapter's
///   smoothstep between two cosines around the cutoff. A width that is not
///   positive is the hard edge, which is also the limit as w → 0.
#[inline]
pub fn spot_factor(spot: &Spot, cosine: f32) -> f32 {
    if !spot.is_spot() {
        return 1.0;
    }
    let falloff = crate::power::pow(cosine.max(0.0), spot.exponent);
    match spot.edge {
        SpotEdge::Fuzzy { width } if width > 0.0 => {
            let outer = (spot.cutoff + 0.5 * width).clamp(0.0, 180.0).to_radians().cos();
            let inner = (spot.cutoff - 0.5 * width).clamp(0.0, 180.0).to_radians().cos();
            falloff * smoothstep(outer, inner, cosine)
        }
        _ => {
            if cosine >= spot.cutoff.to_radians().cos() {
                falloff
            } else {
                0.0
            }
        }
    }
}
