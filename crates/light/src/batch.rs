//! [`shade`](crate::shade) for [`LANES`] points at once, in
//! structure-of-arrays form: each step of the equation is a loop over the
//! lanes, which the compiler turns into SIMD instructions (square roots,
//! divisions, products), where the per-point [`shade`](crate::shade) does
//! one point at a time.
//!
//! Every lane does the very operations [`shade`](crate::shade) does, in the
//! same order and in `f32` (glam's `normalize_or_zero`, `length`, `dot` as
//! they are written), so its colour is the same to the bit; a test checks
//! it. The power is raised in lanes too when the shininess is a whole
//! number ([`power`](crate::power)); else `powf` stays one call per lane.
//! What the batch does not cover (spot lights, anisotropic specular, a
//! given diffuse cosine, the specular kept apart) is left to
//! [`shade`](crate::shade): [`shade_batch`] says so by returning `None`.

use glam::{Vec3, Vec4, Vec4Swizzles};

use crate::{AmbientRule, Attenuation, Light, LightModel, Material, Rules, Specular, Viewer};

/// Points per batch.
pub const LANES: usize = 8;

/// A lane of floats.
type Lane = [f32; LANES];

/// Three lanes: a vector per point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Lanes3 {
    /// The x components.
    pub x: Lane,
    /// The y components.
    pub y: Lane,
    /// The z components.
    pub z: Lane,
}

impl Lanes3 {
    /// The vector of lane `i`.
    pub fn get(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    /// Sets lane `i` to `v`.
    pub fn set(&mut self, i: usize, v: Vec3) {
        (self.x[i], self.y[i], self.z[i]) = (v.x, v.y, v.z);
    }

    /// Each lane's `dot(self, other)`, as glam's `Vec3::dot` sums it.
    fn dot(&self, o: &Lanes3) -> Lane {
        std::array::from_fn(|i| (self.x[i] * o.x[i]) + (self.y[i] * o.y[i]) + (self.z[i] * o.z[i]))
    }

    /// Each lane's `normalize_or_zero`, as glam's: times the reciprocal of
    /// the length when that is finite and positive, else zero.
    fn normalize_or_zero(&self) -> Lanes3 {
        let length = self.dot(self).map(f32::sqrt);
        let rcp = length.map(|l| 1.0 / l);
        let usable = positive_finite(&rcp);
        let keep = |i: usize, c: f32| select(usable[i], c * rcp[i]);
        Lanes3 {
            x: std::array::from_fn(|i| keep(i, self.x[i])),
            y: std::array::from_fn(|i| keep(i, self.y[i])),
            z: std::array::from_fn(|i| keep(i, self.z[i])),
        }
    }

    /// Each lane's vector with `f` applied to every component.
    fn map(&self, f: impl Fn(f32) -> f32) -> Lanes3 {
        Lanes3 { x: self.x.map(&f), y: self.y.map(&f), z: self.z.map(&f) }
    }

    /// Each lane's vector combined with `o`'s by `f`.
    fn zip(&self, o: &Lanes3, f: impl Fn(f32, f32) -> f32) -> Lanes3 {
        Lanes3 {
            x: std::array::from_fn(|i| f(self.x[i], o.x[i])),
            y: std::array::from_fn(|i| f(self.y[i], o.y[i])),
            z: std::array::from_fn(|i| f(self.z[i], o.z[i])),
        }
    }

    /// Every lane `v`.
    fn splat(v: Vec3) -> Lanes3 {
        Lanes3 { x: [v.x; LANES], y: [v.y; LANES], z: [v.z; LANES] }
    }
}

/// Each lane's `v > 0 && v.is_finite()` as a mask (all ones or zero),
/// tested on the bits: a positive finite float's, read as an `i32`, lie in
/// `(0, 0x7f80_0000)`. Two integer comparisons vectorize; the float test
/// becomes a class test lane by lane.
#[inline(always)]
fn positive_finite(v: &Lane) -> [u32; LANES] {
    std::array::from_fn(|i| {
        let bits = v[i].to_bits() as i32;
        (-i32::from(bits > 0) & -i32::from(bits < 0x7f80_0000)) as u32
    })
}

/// `v` where `mask` is all ones, `+0` where it is zero.
#[inline(always)]
fn select(mask: u32, v: f32) -> f32 {
    f32::from_bits(v.to_bits() & mask)
}

/// The lit colours of `count` points (lanes `0..count`) at eye-space
/// `position` with normal `normal` (oriented already; normalized here),
/// all of `material`: [`shade`](crate::shade)'s colour of each, or `None`
/// when the lights or rules need what the batch does not do (module docs).
pub fn shade_batch(
    position: &Lanes3,
    normal: &Lanes3,
    material: &Material,
    lights: &[Light],
    model: &LightModel,
    rules: Rules,
) -> Option<[Vec4; LANES]> {
    let specular_rule = rules.specular;
    if matches!(specular_rule, Specular::Anisotropic(_)) || lights.iter().any(|l| l.spot.is_spot()) {
        return None;
    }
    let n = normal.normalize_or_zero();
    let e = match model.viewer {
        Viewer::Infinite => Lanes3::splat(Vec3::Z),
        Viewer::Local => position.map(|p| -p).normalize_or_zero(),
    };
    let unlit = material.emission.xyz() + crate::terms::ambient(model.ambient.xyz(), material.ambient.xyz());
    let mut sum = Lanes3::splat(unlit);
    for light in lights {
        let terms = light_lanes(position, &n, &e, material, light, rules);
        sum = sum.zip(&terms, |s, t| s + t);
    }
    let clamp = |x: f32| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    let alpha = clamp(material.diffuse.w);
    // Clamped channel by channel, in lanes, before the lanes become colours.
    let [r, g, b] = [&sum.x, &sum.y, &sum.z].map(|c| c.map(clamp));
    Some(std::array::from_fn(|i| Vec4::new(r[i], g[i], b[i], alpha)))
}

/// One light's `ambient + diffuse + specular` in each lane, as
/// [`light_terms`](crate::light_terms) computes it (no spot).
fn light_lanes(position: &Lanes3, n: &Lanes3, e: &Lanes3, material: &Material, light: &Light, rules: Rules) -> Lanes3 {
    let (l, attenuation) = light_vector(position, light);
    let n_dot_l = n.dot(&l);
    let cosine = match rules.specular {
        Specular::Reflection => {
            // R = 2 (N·L) N − L
            let r = Lanes3 {
                x: std::array::from_fn(|i| 2.0 * n_dot_l[i] * n.x[i] - l.x[i]),
                y: std::array::from_fn(|i| 2.0 * n_dot_l[i] * n.y[i] - l.y[i]),
                z: std::array::from_fn(|i| 2.0 * n_dot_l[i] * n.z[i] - l.z[i]),
            };
            r.dot(e)
        }
        _ => n.dot(&l.zip(e, |a, b| a + b).normalize_or_zero()),
    };
    // `specular_power` in lanes (its `x^0 = 1` is `powf`'s too).
    let power = crate::power::pow_lanes(cosine.map(|c| c.max(0.0)), material.shininess);
    let ambient = crate::terms::ambient(light.ambient.xyz(), material.ambient.xyz());
    let diffuse = light.diffuse.xyz() * material.diffuse.xyz();
    let specular = light.specular.xyz() * material.specular.xyz();
    // Each channel as `light_terms` sums it: (ambient + diffuse) + specular,
    // every term scaled by the attenuation (the spot factor is 1).
    let channel = |a: f32, d: f32, s: f32| -> Lane {
        std::array::from_fn(|i| {
            // `light_terms`' scale is attenuation × spot, and the spot
            // factor is exactly 1 here.
            let scale = attenuation[i];
            let ambient = match rules.ambient {
                AmbientRule::OpenGl => a * scale,
                AmbientRule::Book => a,
            };
            let lambert = n_dot_l[i].max(0.0);
            let diffuse = d * lambert * scale;
            let specular = (if n_dot_l[i] > 0.0 { s * power[i] } else { 0.0 }) * scale;
            ambient + diffuse + specular
        })
    };
    Lanes3 {
        x: channel(ambient.x, diffuse.x, specular.x),
        y: channel(ambient.y, diffuse.y, specular.y),
        z: channel(ambient.z, diffuse.z, specular.z),
    }
}

/// L in each lane and the attenuation there, as
/// [`light_vector`](crate::light_vector) and the attenuation factor give
/// them.
fn light_vector(position: &Lanes3, light: &Light) -> (Lanes3, Lane) {
    if light.position.w == 0.0 {
        return (Lanes3::splat(light.position.xyz().normalize_or_zero()), [1.0; LANES]);
    }
    let at = light.position.xyz() / light.position.w;
    let to_light = Lanes3::splat(at).zip(position, |a, p| a - p);
    let distance = to_light.dot(&to_light).map(f32::sqrt);
    let inside = positive_finite(&distance);
    let l = Lanes3 {
        x: std::array::from_fn(|i| select(inside[i], to_light.x[i] / distance[i])),
        y: std::array::from_fn(|i| select(inside[i], to_light.y[i] / distance[i])),
        z: std::array::from_fn(|i| select(inside[i], to_light.z[i] / distance[i])),
    };
    let attenuation = match light.attenuation == Attenuation::NONE {
        true => [1.0; LANES],
        false => distance.map(|d| crate::terms::attenuation(&light.attenuation, d)),
    };
    (l, attenuation)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Materials, SurfacePoint, shade};

    /// A small deterministic generator of floats in [-1, 1).
    struct Numbers(u64);

    impl Numbers {
        fn next(&mut self) -> f32 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((self.0 >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        }

        fn vec3(&mut self, scale: f32) -> Vec3 {
            Vec3::new(self.next(), self.next(), self.next()) * scale
        }
    }

    #[test]
    fn a_batch_gives_shade_s_colour_to_the_bit() {
        let mut rng = Numbers(7);
        let mut material = Materials::default().front;
        material.shininess = 37.0;
        material.specular = Vec4::new(0.9, 0.8, 0.7, 1.0);
        let mut directional = Light::gl_default(0);
        directional.position = Vec4::new(1.0, 2.0, 3.0, 0.0);
        let mut positional = Light::gl_default(1);
        positional.position = Vec4::new(2.0, -1.0, 4.0, 1.0);
        positional.diffuse = Vec4::new(0.6, 0.7, 0.8, 1.0);
        positional.ambient = Vec4::new(0.1, 0.1, 0.2, 1.0);
        positional.attenuation = Attenuation { constant: 1.0, linear: 0.1, quadratic: 0.02 };
        let lights = [directional, positional];
        for (specular, viewer, ambient) in [
            (Specular::HalfAngle, Viewer::Infinite, AmbientRule::OpenGl),
            (Specular::Reflection, Viewer::Local, AmbientRule::Book),
        ] {
            let model = LightModel { viewer, ..LightModel::default() };
            let rules = Rules { specular, ambient };
            for _ in 0..200 {
                let (mut position, mut normal) = (Lanes3::default(), Lanes3::default());
                for i in 0..LANES {
                    position.set(i, rng.vec3(3.0) - Vec3::Z * 4.0);
                    // Some normals are zero: no diffuse and no specular.
                    normal.set(i, if i == 3 { Vec3::ZERO } else { rng.vec3(1.0) });
                }
                let batch = shade_batch(&position, &normal, &material, &lights, &model, rules).expect("no spot");
                for (i, colour) in batch.iter().enumerate() {
                    let point = SurfacePoint::new(position.get(i), normal.get(i), Vec3::ZERO);
                    let one = shade(&point, &material, &lights, &model, rules);
                    assert_eq!(colour.to_array().map(f32::to_bits), one.to_array().map(f32::to_bits), "lane {i}");
                }
            }
        }
    }

    #[test]
    fn spots_and_anisotropic_specular_are_left_to_shade() {
        let material = Materials::default().front;
        let mut spot = Light::gl_default(0);
        spot.spot.cutoff = 30.0;
        let (p, n) = (Lanes3::default(), Lanes3::default());
        assert!(shade_batch(&p, &n, &material, &[spot], &LightModel::default(), Rules::OPENGL).is_none());
        let brushed = Rules { specular: Specular::Anisotropic(crate::Brush::Tangent), ..Rules::OPENGL };
        assert!(shade_batch(&p, &n, &material, &[], &LightModel::default(), brushed).is_none());
    }
}
