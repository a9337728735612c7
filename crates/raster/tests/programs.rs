//! Each built-in program on a small scene against its golden image, and
//! single-thread against multi-thread rendering.
//!
//! Tolerance: the CPU renderer is deterministic, but `powf` and `sqrt` may
//! round differently across platforms' libm, so a channel may differ by 1 in
//! at most 0.5% of pixels.

use std::path::PathBuf;

use glam::{Mat4, Vec3, Vec4};
use shadelab_geometry::{Mesh, SphereTangent, sphere, teapot};
use shadelab_golden::{Tolerance, assert_golden};
use shadelab_light::{AmbientRule, Brush, Light, LightModel, Material, Materials, Rules, Specular, Spot, SpotEdge};
use shadelab_raster::programs::{Anisotropic, Exact, PerVertex, Phong, Spot as ChapterSpot, Uniforms, Wireframe};
use shadelab_raster::{DrawState, PipelineProgram, Target, draw};

const SIZE: u32 = 128;
const TOLERANCE: Tolerance = Tolerance { max_channel_delta: 1, max_bad_fraction: 0.005 };

/// gluPerspective, from its manual page.
fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fovy.to_radians() / 2.0).tan();
    Mat4::from_cols(
        Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
        Vec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
    )
}

fn golden(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/programs").join(format!("{name}.png"))
}

struct Setup {
    mesh: Mesh,
    model_view: Mat4,
    materials: Materials,
    lights: Vec<Light>,
    model: LightModel,
}

fn sphere_setup(tangent: SphereTangent) -> Setup {
    Setup {
        mesh: sphere(1.0, 24, 12, tangent),
        model_view: Mat4::from_translation(Vec3::new(0.0, 0.0, -3.5)) * Mat4::from_rotation_x(0.4),
        materials: Materials::both(Material {
            ambient: Vec4::new(0.3, 0.1, 0.05, 1.0),
            diffuse: Vec4::new(0.9, 0.4, 0.2, 1.0),
            specular: Vec4::new(0.8, 0.8, 0.8, 1.0),
            shininess: 40.0,
            ..Material::default()
        }),
        lights: vec![Light {
            position: Vec4::new(3.0, 3.0, 2.0, 1.0),
            ambient: Vec4::splat(0.2),
            ..Light::gl_default(0)
        }],
        model: LightModel { ambient: Vec4::ZERO, ..LightModel::BOOK },
    }
}

fn teapot_setup() -> Setup {
    Setup {
        mesh: teapot(4, false),
        model_view: Mat4::from_translation(Vec3::new(0.0, -0.4, -6.0))
            * Mat4::from_rotation_x(0.35)
            * Mat4::from_rotation_y(-0.5),
        ..sphere_setup(SphereTangent::AroundAxis)
    }
}

fn uniforms(s: &Setup, rules: Rules) -> Uniforms<'_> {
    Uniforms::new(&s.mesh, s.model_view, perspective(40.0, 1.0, 1.0, 20.0), &s.materials, &s.lights, &s.model, rules)
}

fn render<P: PipelineProgram>(program: &P, s: &Setup) -> Target {
    let mut target = Target::new(SIZE, SIZE, Vec4::new(0.1, 0.1, 0.15, 1.0));
    draw(&mut target, &DrawState::default(), program, s.mesh.positions.len() as u32, &s.mesh.indices);
    target
}

fn check(name: &str, target: &Target) {
    let lit = target.rgba8().chunks_exact(4).filter(|p| p[0] > 40).count();
    assert!(lit > 1000, "{name} is nearly blank ({lit} lit pixels)");
    assert_golden(&golden(name), target.rgba8(), SIZE, SIZE, TOLERANCE);
}

#[test]
fn flat_teapot() {
    let s = teapot_setup();
    check("flat-teapot", &render(&PerVertex::flat(uniforms(&s, Rules::BOOK)), &s));
}

#[test]
fn smooth_teapot() {
    let s = teapot_setup();
    check("smooth-teapot", &render(&PerVertex::smooth(uniforms(&s, Rules::BOOK)), &s));
}

#[test]
fn phong_teapot() {
    let s = teapot_setup();
    check("phong-teapot", &render(&Phong { uniforms: uniforms(&s, Rules::BOOK) }, &s));
}

#[test]
fn phong_sphere_reflection_and_half_angle() {
    let s = sphere_setup(SphereTangent::AroundAxis);
    check("phong-reflection", &render(&Phong { uniforms: uniforms(&s, Rules::BOOK) }, &s));
    let half = Rules { specular: Specular::HalfAngle, ambient: AmbientRule::Book };
    check("phong-half-angle", &render(&Phong { uniforms: uniforms(&s, half) }, &s));
}

#[test]
fn anisotropic_sphere_and_pole_variant() {
    let s = sphere_setup(SphereTangent::AroundAxis);
    let along = Rules { specular: Specular::Anisotropic(Brush::Tangent), ambient: AmbientRule::Book };
    check("anisotropic", &render(&Anisotropic { uniforms: uniforms(&s, along) }, &s));
    let poles = Rules { specular: Specular::Anisotropic(Brush::Bitangent), ambient: AmbientRule::Book };
    check("anisotropic-poles", &render(&Anisotropic { uniforms: uniforms(&s, poles) }, &s));
}

#[test]
fn hard_and_fuzzy_spot() {
    for (name, edge) in [("spot-hard", SpotEdge::Hard), ("spot-fuzzy", SpotEdge::Fuzzy { width: 12.0 })] {
        let mut s = teapot_setup();
        s.lights = vec![Light {
            position: Vec4::new(0.0, 0.0, 4.0, 1.0),
            ambient: Vec4::splat(0.15),
            spot: Spot { direction: Vec3::new(0.12, 0.0, -1.0), exponent: 1.0, cutoff: 10.0, edge },
            ..Light::gl_default(0)
        }];
        check(name, &render(&Phong { uniforms: uniforms(&s, Rules::BOOK) }, &s));
    }
}

#[test]
fn exact_torus_differs_from_phong() {
    // On a coarse torus the interpolated normal is not the surface's normal
    // at the interpolated point, so exact and Phong shading differ. (On a
    // sphere about its centre they agree exactly: the normal is the position.)
    let mut s = sphere_setup(SphereTangent::AroundAxis);
    s.mesh = shadelab_geometry::torus(0.8, 0.35, 10, 6);
    let exact = render(&Exact { uniforms: uniforms(&s, Rules::BOOK) }, &s);
    check("exact-torus", &exact);
    let phong = render(&Phong { uniforms: uniforms(&s, Rules::BOOK) }, &s);
    assert!(exact.rgba8() != phong.rgba8(), "exact and Phong shading gave the same image");
}

#[test]
fn fixed_function_teapot() {
    let mut s = teapot_setup();
    s.model = LightModel::default();
    s.materials = Materials::default();
    s.lights = vec![Light::gl_default(0)];
    check("fixed-function-teapot", &render(&PerVertex::smooth(uniforms(&s, Rules::OPENGL)), &s));
}

#[test]
fn wire_teapot() {
    let s = teapot_setup();
    let wire = Wireframe::new(uniforms(&s, Rules::BOOK), SIZE, SIZE);
    let mut target = Target::new(SIZE, SIZE, Vec4::new(0.1, 0.1, 0.15, 1.0));
    draw(&mut target, &DrawState::default(), &wire, wire.corners().len() as u32, wire.corners());
    let lit = target.rgba8().chunks_exact(4).filter(|p| p[0] > 40).count();
    assert!(lit > 300 && lit < 8000, "{lit}");
    assert_golden(&golden("wire-teapot"), target.rgba8(), SIZE, SIZE, TOLERANCE);
}

#[test]
fn threads_do_not_change_the_image() {
    let s = teapot_setup();
    let program = Phong { uniforms: uniforms(&s, Rules::BOOK) };
    let with = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap().install(|| render(&program, &s));
    assert_eq!(with(1), with(2));
    assert_eq!(with(1), with(3));
}

/// A program drawn forward: the same stages, but declared as discarding.
struct Forward<P>(P);

impl<P: PipelineProgram> PipelineProgram for Forward<P> {
    type Varyings = P::Varyings;
    fn vertex(&self, index: u32) -> (Vec4, P::Varyings) {
        self.0.vertex(index)
    }
    fn fragment(&self, fragment: &shadelab_raster::Fragment, v: &P::Varyings) -> Option<Vec4> {
        self.0.fragment(fragment, v)
    }
}

#[test]
fn deferred_shading_gives_the_forward_image() {
    let s = teapot_setup();
    let phong = Phong { uniforms: uniforms(&s, Rules::BOOK) };
    assert_eq!(render(&phong, &s), render(&Forward(phong), &s));
    let flat = PerVertex::flat(uniforms(&s, Rules::OPENGL));
    assert_eq!(render(&flat, &s), render(&Forward(flat), &s));
}

#[test]
fn the_chapters_spot_lights_diffusely_at_the_vertices() {
    // Without a cone to cut it and without specular, the chapter's spot
    // program (Figure 6.2) is Gouraud shading: its diffuse intensity is lit
    // at the vertices and interpolated. On this coarse sphere the per-fragment
    // N·L of Phong shading differs visibly.
    let mut s = sphere_setup(SphereTangent::AroundAxis);
    for m in [&mut s.materials.front, &mut s.materials.back] {
        m.specular = Vec4::W;
    }
    let spot = render(&ChapterSpot { uniforms: uniforms(&s, Rules::BOOK) }, &s);
    let gouraud = render(&PerVertex::smooth(uniforms(&s, Rules::BOOK)), &s);
    let phong = render(&Phong { uniforms: uniforms(&s, Rules::BOOK) }, &s);
    let largest =
        |a: &Target, b: &Target| a.rgba8().iter().zip(b.rgba8()).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
    assert!(largest(&spot, &gouraud) <= 1, "the spot program is not lit per vertex");
    assert!(largest(&spot, &phong) >= 8, "the spot program is lit per fragment");
}

#[test]
fn batched_vertex_lighting_gives_each_vertex_to_the_bit() {
    use shadelab_raster::pipeline::clip::ClipVertex;
    fn check<P: PipelineProgram>(program: &P, count: u32)
    where
        P::Varyings: PartialEq + std::fmt::Debug,
    {
        for first in (0..count).step_by(shadelab_raster::pipeline::LANES) {
            let n = (count - first).min(shadelab_raster::pipeline::LANES as u32);
            let (position, varyings) = program.vertex(0);
            let mut out = vec![ClipVertex { position, varyings }; n as usize];
            program.vertex_batch(first, &mut out);
            for (vertex, i) in out.iter().zip(first..) {
                assert_eq!((vertex.position, vertex.varyings), program.vertex(i), "vertex {i}");
            }
        }
    }
    let mut s = teapot_setup();
    let count = s.mesh.positions.len() as u32;
    for two_sided in [false, true] {
        s.model.two_sided = two_sided;
        for rules in [Rules::BOOK, Rules::OPENGL] {
            check(&PerVertex::smooth(uniforms(&s, rules)), count);
            check(&PerVertex::flat(uniforms(&s, rules)), count);
        }
    }
}
