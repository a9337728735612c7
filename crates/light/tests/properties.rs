//! Properties of the lighting equation, checked over random states.

use proptest::prelude::*;
use shadelab_light::*;

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-degenerate", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

fn colour() -> impl Strategy<Value = Vec4> {
    (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0).prop_map(|(r, g, b)| Vec4::new(r, g, b, 1.0))
}

fn point() -> impl Strategy<Value = Vec3> {
    (-5.0f32..5.0, -5.0f32..5.0, -10.0f32..-1.0).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn material() -> impl Strategy<Value = Material> {
    (colour(), colour(), colour(), colour(), 0.0f32..128.0).prop_map(
        |(emission, ambient, diffuse, specular, shininess)| Material {
            emission: emission * 0.2,
            ambient,
            diffuse,
            specular,
            shininess,
        },
    )
}

fn rules() -> impl Strategy<Value = Rules> {
    let specular = prop_oneof![
        Just(Specular::Reflection),
        Just(Specular::HalfAngle),
        Just(Specular::Anisotropic(Brush::Tangent)),
        Just(Specular::Anisotropic(Brush::Bitangent)),
    ];
    let ambient = prop_oneof![Just(AmbientRule::OpenGl), Just(AmbientRule::Book)];
    (specular, ambient).prop_map(|(specular, ambient)| Rules { specular, ambient })
}

fn surface() -> impl Strategy<Value = SurfacePoint> {
    (point(), unit(), unit()).prop_map(|(position, normal, t)| {
        SurfacePoint::new(position, normal, (t - normal * normal.dot(t)).normalize_or_zero())
    })
}

proptest! {
    #[test]
    fn directional_light_ignores_position(
        a in surface(), b in point(), m in material(), r in rules(), dir in unit(), lc in colour()
    ) {
        let light = Light { position: dir.extend(0.0), ambient: lc * 0.3, diffuse: lc, specular: Vec4::ONE, ..Light::default() };
        let model = LightModel::default(); // infinite viewer
        let moved = SurfacePoint { position: b, ..a };
        let ca = shade(&a, &m, &[light], &model, r);
        let cb = shade(&moved, &m, &[light], &model, r);
        prop_assert!((ca - cb).abs().max_element() < 1e-5, "{ca:?} vs {cb:?}");
    }

    #[test]
    fn attenuation_never_brightens(
        s in surface(), m in material(), r in rules(), lp in point(), lc in colour(),
        kc in 1.0f32..4.0, kl in 0.0f32..2.0, kq in 0.0f32..2.0, model_local in any::<bool>()
    ) {
        let plain = Light { position: (lp + Vec3::new(0.0, 0.0, 6.0)).extend(1.0), ambient: lc * 0.3, diffuse: lc, specular: lc, ..Light::default() };
        let dimmed = Light { attenuation: Attenuation { constant: kc, linear: kl, quadratic: kq }, ..plain };
        let model = if model_local { LightModel::BOOK } else { LightModel::default() };
        let bright = shade(&s, &m, &[plain], &model, r);
        let dim = shade(&s, &m, &[dimmed], &model, r);
        prop_assert!((dim - bright).max_element() <= 1e-6, "{dim:?} > {bright:?}");
    }

    #[test]
    fn spot_gives_nothing_outside_its_cone(
        s in surface(), m in material(), lp in point(), axis in unit(), cutoff in 1.0f32..89.0,
        exponent in 0.0f32..64.0, fuzzy in prop_oneof![Just(0.0f32), 0.1f32..20.0]
    ) {
        let edge = if fuzzy > 0.0 { SpotEdge::Fuzzy { width: fuzzy } } else { SpotEdge::Hard };
        let light = Light {
            position: lp.extend(1.0), ambient: Vec4::ONE,
            spot: Spot { direction: axis, exponent, cutoff, edge }, ..Light::gl_default(0)
        };
        let b = breakdown(&s, &m, &[light], &LightModel::default(), Rules::OPENGL);
        let angle = b.lights[0].spot_cosine.clamp(-1.0, 1.0).acos().to_degrees();
        prop_assume!(angle > cutoff + fuzzy / 2.0 + 1e-2);
        prop_assert_eq!(b.lights[0].sum(), Vec3::ZERO);
    }

    #[test]
    fn fuzzy_spot_is_continuous_and_tends_to_hard(
        cutoff in 5.0f32..85.0, width in 0.5f32..10.0, exponent in 0.0f32..8.0, angle in 0.0f32..90.0
    ) {
        let spot = |edge| Spot { direction: Vec3::NEG_Z, exponent, cutoff, edge };
        let fuzzy = spot(SpotEdge::Fuzzy { width });
        let f = |deg: f32| terms::spot_factor(&fuzzy, deg.to_radians().cos());
        // Continuity: a step of 0.001° changes the factor by at most the
        // smoothstep's steepest slope (1.5 per unit of t) across the ramp.
        let ramp = (cutoff - width / 2.0).to_radians().cos() - (cutoff + width / 2.0).to_radians().cos();
        let step = (angle.to_radians().cos() - (angle + 0.001).to_radians().cos()).abs();
        prop_assert!((f(angle) - f(angle + 0.001)).abs() <= 1.5 * step / ramp + 1e-4);
        // The limit of vanishing width is the hard spot (away from the edge itself).
        prop_assume!((angle - cutoff).abs() > 0.01);
        let thin = spot(SpotEdge::Fuzzy { width: 1e-4 });
        let hard = spot(SpotEdge::Hard);
        let c = angle.to_radians().cos();
        prop_assert!((terms::spot_factor(&thin, c) - terms::spot_factor(&hard, c)).abs() < 1e-4);
    }

    #[test]
    fn half_angle_highlight_is_wider(shininess in 2.0f32..128.0, incidence in 0.0f32..60.0) {
        // In the plane of incidence, sweep the eye away from the mirror
        // direction and measure where each highlight falls to half its peak.
        let n = Vec3::Z;
        let li = incidence.to_radians();
        let l = Vec3::new(-li.sin(), 0.0, li.cos());
        let half_width = |specular: Specular| {
            let mut degrees = 0.0f32;
            while degrees < 180.0 {
                let phi = li + degrees.to_radians();
                let e = Vec3::new(phi.sin(), 0.0, phi.cos());
                let cosine = match specular {
                    Specular::Reflection => terms::reflection(n, l).dot(e),
                    _ => n.dot(terms::half_angle(l, e)),
                };
                if terms::specular_power(cosine, shininess) < 0.5 { break; }
                degrees += 0.01;
            }
            degrees
        };
        let reflection = half_width(Specular::Reflection);
        let half = half_width(Specular::HalfAngle);
        prop_assert!(half > reflection, "half-angle {half}° vs reflection {reflection}°");
    }

    #[test]
    fn breakdown_sums_to_the_total(
        s in surface(), m in material(), r in rules(), lps in prop::collection::vec((point(), colour(), any::<bool>()), 0..4)
    ) {
        let lights: Vec<Light> = lps.iter().map(|&(p, c, dir)| Light {
            position: if dir { p.extend(0.0) } else { (p + Vec3::Z * 8.0).extend(1.0) },
            ambient: c * 0.2, diffuse: c, specular: c,
            attenuation: Attenuation { constant: 1.0, linear: 0.1, quadratic: 0.01 }, ..Light::default()
        }).collect();
        let model = LightModel::BOOK;
        let b = breakdown(&s, &m, &lights, &model, r);
        let total = shade(&s, &m, &lights, &model, r);
        prop_assert_eq!(b.color, total);
        let parts = b.emission + b.scene_ambient + b.lights.iter().map(|t| t.ambient + t.diffuse + t.specular).sum::<Vec3>();
        prop_assert!((parts - b.sum).abs().max_element() < 1e-5);
        let clamped = b.sum.clamp(Vec3::ZERO, Vec3::ONE);
        prop_assert!((clamped - total.truncate()).abs().max_element() < 1e-6);
    }
}
