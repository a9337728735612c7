//! Hand-computed values of each term, light kind, ambient rule and specular
//! choice.

use shadelab_light::*;

const EPS: f32 = 1e-5;

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < EPS
}

fn assert_close(actual: Vec3, expected: Vec3) {
    assert!(close(actual, expected), "got {actual:?}, expected {expected:?}");
}

/// The chapter's `ADSLightModel` stub values.
fn chapter_light() -> Light {
    Light {
        position: Vec4::new(1.0, 0.5, 0.0, 1.0),
        ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
        diffuse: Vec4::ONE,
        specular: Vec4::ONE,
        ..Light::default()
    }
}

fn chapter_material() -> Material {
    Material {
        emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
        ambient: Vec4::new(1.0, 0.5, 0.0, 1.0),
        diffuse: Vec4::new(1.0, 0.5, 0.0, 1.0),
        specular: Vec4::new(0.6, 0.6, 0.6, 1.0),
        shininess: 80.0,
    }
}

#[test]
fn chapter_stub_at_the_mirror_point() {
    // At V = (.5, .25, −.5) with N = +z, the light (1, .5, 0) and the eye are
    // mirror images about N: L = (.5, .25, .5)/.75, E = (−.5, −.25, .5)/.75,
    // so R = E, R·E = 1 and N·L = .5/.75 = 2/3.
    let point = SurfacePoint::new(Vec3::new(0.5, 0.25, -0.5), Vec3::Z, Vec3::ZERO);
    let b = breakdown(&point, &chapter_material(), &[chapter_light()], &LightModel::BOOK, Rules::BOOK);
    let t = &b.lights[0];
    assert_close(t.l, Vec3::new(0.5, 0.25, 0.5) / 0.75);
    assert!((t.n_dot_l - 2.0 / 3.0).abs() < EPS);
    assert!((t.specular_cosine - 1.0).abs() < EPS);
    assert_close(t.ambient, Vec3::new(0.2, 0.1, 0.0));
    assert_close(t.diffuse, Vec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0));
    assert_close(t.specular, Vec3::splat(0.6));
    assert_close(b.sum, Vec3::new(0.2 + 2.0 / 3.0 + 0.6, 0.1 + 1.0 / 3.0 + 0.6, 0.6));
    // Clamped as OpenGL clamps.
    assert_eq!(b.color, Vec4::new(1.0, 1.0, 0.6, 1.0));
}

#[test]
fn chapter_stub_off_the_highlight() {
    // V = (0, .5, 0), N = +x: L = +x, E = −y, R = +x, R·E = 0: no highlight;
    // ambient .2·(1,.5,0) plus diffuse 1·(1,.5,0) = (1.2, .6, 0) → (1, .6, 0).
    let point = SurfacePoint::new(Vec3::new(0.0, 0.5, 0.0), Vec3::X, Vec3::ZERO);
    let c = shade(&point, &chapter_material(), &[chapter_light()], &LightModel::BOOK, Rules::BOOK);
    assert!((c - Vec4::new(1.0, 0.6, 0.0, 1.0)).abs().max_element() < EPS, "{c:?}");
}

#[test]
fn a_given_diffuse_cosine_replaces_n_dot_l_in_the_diffuse_term_only() {
    // The chapter's spot shader interpolates the vertices' diffuse intensity:
    // at the mirror point (N·L = 2/3, R·E = 1) a given cosine of 1/4 makes
    // the diffuse (1, .5, 0)/4; the specular test still reads N·L.
    let point = SurfacePoint {
        diffuse_cosine: Some(0.25),
        ..SurfacePoint::new(Vec3::new(0.5, 0.25, -0.5), Vec3::Z, Vec3::ZERO)
    };
    let b = breakdown(&point, &chapter_material(), &[chapter_light()], &LightModel::BOOK, Rules::BOOK);
    let t = &b.lights[0];
    assert!((t.n_dot_l - 2.0 / 3.0).abs() < EPS);
    assert_eq!(t.lambert, 0.25);
    assert_close(t.diffuse, Vec3::new(0.25, 0.125, 0.0));
    assert_close(t.specular, Vec3::splat(0.6));
    let c = shade(&point, &chapter_material(), &[chapter_light()], &LightModel::BOOK, Rules::BOOK);
    assert_eq!(c, b.color);
}

#[test]
fn half_angle_and_reflection_differ_off_the_mirror() {
    // Light straight above (directional +z), N = +z, infinite viewer, so
    // E = +z: R = +z, R·E = 1 and H = +z, N·H = 1 — both 1. Tilt N by 30°
    // about x: N·L = cos 30°, R = 2cos30°·N − L is 60° from E: R·E = .5;
    // H = +z is 30° from N: N·H = cos 30°.
    let n = Vec3::new(0.0, 30f32.to_radians().sin(), 30f32.to_radians().cos());
    let point = SurfacePoint::new(Vec3::new(0.0, 0.0, -3.0), n, Vec3::ZERO);
    let light = Light::gl_default(0);
    let material = Material { specular: Vec4::ONE, shininess: 2.0, ..Material::default() };
    let model = LightModel { ambient: Vec4::ZERO, ..LightModel::default() };
    let reflection = breakdown(&point, &material, &[light], &model, Rules::BOOK);
    let half = breakdown(&point, &material, &[light], &model, Rules::OPENGL);
    assert!((reflection.lights[0].specular_cosine - 0.5).abs() < EPS);
    assert!((reflection.lights[0].specular_power - 0.25).abs() < EPS);
    assert!((half.lights[0].specular_cosine - 30f32.to_radians().cos()).abs() < EPS);
    assert!((half.lights[0].specular_power - 0.75).abs() < EPS);
    // Diffuse: OpenGL's default material diffuse .8 times cos 30°.
    assert_close(half.lights[0].diffuse, Vec3::splat(0.8 * 30f32.to_radians().cos()));
}

#[test]
fn opengl_default_state() {
    // glEnable(GL_LIGHTING) with every default: light 0 directional from +z,
    // light-model ambient .2, material ambient .2 / diffuse .8 / specular 0.
    // Facing the light: .2·.2 + .8·1 = .84.
    let point = SurfacePoint::new(Vec3::new(0.3, -0.2, -5.0), Vec3::Z, Vec3::ZERO);
    let lights = [Light::gl_default(0), Light::gl_default(1)];
    let c = shade(&point, &Material::default(), &lights, &LightModel::default(), Rules::OPENGL);
    assert!((c - Vec4::new(0.84, 0.84, 0.84, 1.0)).abs().max_element() < EPS, "{c:?}");
}

#[test]
fn attenuation_and_the_two_ambient_rules() {
    // A light 2 units above the point, k = (1, .5, .25): 1/(1 + 1 + 1) = 1/3.
    let light = Light {
        position: Vec4::new(0.0, 0.0, 2.0, 1.0),
        ambient: Vec4::splat(0.5),
        attenuation: Attenuation { constant: 1.0, linear: 0.5, quadratic: 0.25 },
        ..Light::gl_default(0)
    };
    let material = Material { ambient: Vec4::ONE, diffuse: Vec4::ONE, ..Material::default() };
    let model = LightModel { ambient: Vec4::ZERO, ..LightModel::default() };
    let point = SurfacePoint::new(Vec3::ZERO, Vec3::Z, Vec3::ZERO);
    let gl = breakdown(&point, &material, &[light], &model, Rules::OPENGL);
    let book = breakdown(&point, &material, &[light], &model, Rules::BOOK);
    for b in [&gl, &book] {
        assert_eq!(b.lights[0].distance, Some(2.0));
        assert!((b.lights[0].attenuation - 1.0 / 3.0).abs() < EPS);
        assert_close(b.lights[0].diffuse, Vec3::splat(1.0 / 3.0));
    }
    assert_close(gl.lights[0].ambient, Vec3::splat(0.5 / 3.0));
    assert_close(book.lights[0].ambient, Vec3::splat(0.5));
}

#[test]
fn homogeneous_positions_divide_by_w() {
    // (6, 6, 8, 2) is the point (3, 3, 4): from the origin, L = (3,3,4)/√34.
    let light = Light { position: Vec4::new(6.0, 6.0, 8.0, 2.0), ..Light::gl_default(0) };
    let point = SurfacePoint::new(Vec3::ZERO, Vec3::Z, Vec3::ZERO);
    let b = breakdown(&point, &Material::default(), &[light], &LightModel::default(), Rules::OPENGL);
    assert_close(b.lights[0].l, Vec3::new(3.0, 3.0, 4.0) / 34f32.sqrt());
    assert!((b.lights[0].distance.unwrap() - 34f32.sqrt()).abs() < EPS);
}

#[test]
fn directional_light_uses_its_direction_everywhere() {
    let light = Light { position: Vec4::new(0.0, 3.0, 4.0, 0.0), ..Light::gl_default(0) };
    let b = breakdown(
        &SurfacePoint::new(Vec3::new(100.0, -7.0, 2.0), Vec3::Y, Vec3::ZERO),
        &Material::default(),
        &[light],
        &LightModel::default(),
        Rules::OPENGL,
    );
    assert_close(b.lights[0].l, Vec3::new(0.0, 0.6, 0.8));
    assert_eq!(b.lights[0].distance, None);
    assert_eq!(b.lights[0].attenuation, 1.0);
    assert!((b.lights[0].n_dot_l - 0.6).abs() < EPS);
}

fn spot_light(cutoff: f32, exponent: f32, edge: SpotEdge) -> Light {
    // At (0,0,1) pointing down −z.
    Light {
        position: Vec4::new(0.0, 0.0, 1.0, 1.0),
        spot: Spot { direction: Vec3::NEG_Z, exponent, cutoff, edge },
        ..Light::gl_default(0)
    }
}

/// The point on the plane z = 0 seen from the light at angle `degrees` off the axis.
fn point_at_angle(degrees: f32) -> SurfacePoint {
    SurfacePoint::new(Vec3::new(degrees.to_radians().tan(), 0.0, 0.0), Vec3::Z, Vec3::ZERO)
}

#[test]
fn hard_spot_inside_and_outside() {
    let light = spot_light(30.0, 2.0, SpotEdge::Hard);
    let material = Material::default();
    let model = LightModel::default();
    let inside = breakdown(&point_at_angle(20.0), &material, &[light], &model, Rules::OPENGL);
    let c20 = 20f32.to_radians().cos();
    assert!((inside.lights[0].spot_cosine - c20).abs() < EPS);
    assert!((inside.lights[0].spot - c20 * c20).abs() < EPS);
    let outside = breakdown(&point_at_angle(31.0), &material, &[light], &model, Rules::OPENGL);
    assert_eq!(outside.lights[0].spot, 0.0);
    assert_eq!(outside.lights[0].sum(), Vec3::ZERO);
}

#[test]
fn book_rule_keeps_ambient_outside_the_spot() {
    let light = Light { ambient: Vec4::splat(0.5), ..spot_light(30.0, 0.0, SpotEdge::Hard) };
    let material = Material { ambient: Vec4::ONE, ..Material::default() };
    let model = LightModel { ambient: Vec4::ZERO, ..LightModel::default() };
    let book = breakdown(&point_at_angle(45.0), &material, &[light], &model, Rules::BOOK);
    assert_close(book.lights[0].ambient, Vec3::splat(0.5));
    assert_eq!(book.lights[0].diffuse, Vec3::ZERO);
}

#[test]
fn fuzzy_spot_ramps_across_its_width() {
    let spot = Spot { direction: Vec3::NEG_Z, exponent: 0.0, cutoff: 30.0, edge: SpotEdge::Fuzzy { width: 10.0 } };
    let factor = |deg: f32| terms::spot_factor(&spot, deg.to_radians().cos());
    assert_eq!(factor(24.0), 1.0);
    assert_eq!(factor(36.0), 0.0);
    // Halfway in cosine between cos 25° and cos 35° the smoothstep is 1/2.
    let mid = (25f32.to_radians().cos() + 35f32.to_radians().cos()) / 2.0;
    assert!((terms::spot_factor(&spot, mid) - 0.5).abs() < EPS);
    // Monotonic across the edge.
    let samples: Vec<f32> = (0..=100).map(|i| factor(25.0 + i as f32 * 0.1)).collect();
    assert!(samples.windows(2).all(|w| w[1] <= w[0]));
}

#[test]
fn anisotropic_term_and_its_bitangent_variant() {
    // T = +x, L = E = +z: dl = de = 0, the term is 0 + 1·1 = 1.
    assert!((terms::anisotropic_cosine(Vec3::X, Vec3::Z, Vec3::Z) - 1.0).abs() < EPS);
    // L along T: dl = 1, de = 0: the term is 0.
    assert!(terms::anisotropic_cosine(Vec3::X, Vec3::X, Vec3::Z).abs() < EPS);
    // With N = +z and T = +x the bitangent is N × T = +y.
    let point = SurfacePoint::new(Vec3::new(0.0, 0.0, -1.0), Vec3::Z, Vec3::X);
    let light = Light { position: Vec4::new(0.0, 1.0, 1.0, 0.0), ..Light::gl_default(0) };
    let material = Material { specular: Vec4::ONE, shininess: 1.0, ..Material::default() };
    let along = Rules { specular: Specular::Anisotropic(Brush::Tangent), ambient: AmbientRule::OpenGl };
    let across = Rules { specular: Specular::Anisotropic(Brush::Bitangent), ambient: AmbientRule::OpenGl };
    let a = breakdown(&point, &material, &[light], &LightModel::default(), along);
    let b = breakdown(&point, &material, &[light], &LightModel::default(), across);
    assert_eq!(a.lights[0].specular_vector, SpecularVector::Brush(Vec3::X));
    assert_eq!(b.lights[0].specular_vector, SpecularVector::Brush(Vec3::Y));
    // L = (0,1,1)/√2, E = +z. Along x: dl = de = 0 → 1. Along y: dl = 1/√2,
    // de = 0 → 0 + (1/√2)·1.
    assert!((a.lights[0].specular_cosine - 1.0).abs() < EPS);
    assert!((b.lights[0].specular_cosine - 0.5f32.sqrt()).abs() < EPS);
}

#[test]
fn no_specular_where_the_face_turns_from_the_light() {
    // Light behind the surface, eye in front: a mirror highlight is possible
    // for R, but OpenGL's f_i = 0 when N·L ≤ 0.
    let light = Light { position: Vec4::new(0.0, 0.0, -1.0, 0.0), ..Light::gl_default(0) };
    let material = Material { specular: Vec4::ONE, shininess: 0.0, ..Material::default() };
    let point = SurfacePoint::new(Vec3::ZERO, Vec3::Z, Vec3::ZERO);
    for rules in [Rules::OPENGL, Rules::BOOK] {
        let b = breakdown(&point, &material, &[light], &LightModel::default(), rules);
        assert_eq!(b.lights[0].specular, Vec3::ZERO);
        assert_eq!(b.lights[0].diffuse, Vec3::ZERO);
    }
}

#[test]
fn shininess_zero_is_one_where_lit() {
    assert_eq!(terms::specular_power(0.0, 0.0), 1.0);
    assert_eq!(terms::specular_power(-0.5, 0.0), 1.0);
    assert_eq!(terms::specular_power(-0.5, 3.0), 0.0);
    assert_eq!(terms::specular_power(0.5, 1.0), 0.5);
}

#[test]
fn two_sided_lighting_flips_the_normal_for_back_faces() {
    let materials = Materials { front: Material::default(), back: Material { shininess: 7.0, ..Material::default() } };
    let two = LightModel { two_sided: true, ..LightModel::default() };
    let (n, m) = two.orient(Vec3::Z, false, &materials);
    assert_eq!((n, m.shininess), (Vec3::NEG_Z, 7.0));
    let (n, m) = LightModel::default().orient(Vec3::Z, false, &materials);
    assert_eq!((n, m.shininess), (Vec3::Z, 0.0));
}

#[test]
fn degenerate_input_is_finite() {
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    let lights = [
        Light { position: Vec4::new(0.0, 0.0, 0.0, 1.0), ..Light::gl_default(0) }, // at the point
        Light {
            attenuation: Attenuation { constant: 0.0, linear: 0.0, quadratic: 0.0 },
            ..spot_light(30.0, 1.0, SpotEdge::Hard)
        },
        Light { position: Vec4::new(nan, 1.0, 1.0, 1.0), diffuse: Vec4::splat(inf), ..Light::gl_default(0) },
        Light {
            spot: Spot { direction: Vec3::ZERO, exponent: nan, cutoff: nan, edge: SpotEdge::Fuzzy { width: nan } },
            ..Light::gl_default(0)
        },
    ];
    let materials = [
        Material::default(),
        Material { shininess: nan, specular: Vec4::ONE, ..Material::default() },
        Material { diffuse: Vec4::splat(inf), shininess: inf, ..Material::default() },
    ];
    let points = [
        SurfacePoint::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
        SurfacePoint::new(Vec3::new(nan, 0.0, 0.0), Vec3::Z, Vec3::X),
        SurfacePoint::new(Vec3::new(0.0, 0.0, -1.0), Vec3::splat(inf), Vec3::ZERO),
    ];
    let anisotropic = Rules { specular: Specular::Anisotropic(Brush::Bitangent), ambient: AmbientRule::Book };
    for point in &points {
        for material in &materials {
            for rules in [Rules::OPENGL, Rules::BOOK, anisotropic] {
                for model in [LightModel::default(), LightModel::BOOK] {
                    let c = shade(point, material, &lights, &model, rules);
                    assert!(c.is_finite() && c.min_element() >= 0.0 && c.max_element() <= 1.0, "{c:?}");
                }
            }
        }
    }
    // A zero normal keeps ambient and emission only.
    let c = shade(&points[0], &Material::default(), &[Light::gl_default(0)], &LightModel::default(), Rules::OPENGL);
    assert!((c.x - 0.04).abs() < EPS);
    // A zero attenuation denominator turns the light off.
    assert_eq!(terms::attenuation(&Attenuation { constant: 0.0, linear: 0.0, quadratic: 0.0 }, 0.0), 0.0);
}
