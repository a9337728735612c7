//! The reference frame of issue 4, built in Rust: a UV sphere (radius 1, 256
//! slices, 128 stacks: 65,024 triangles) at the origin, `gluPerspective(40,
//! 1, 1, 10)`, `gluLookAt(0 0 4, 0 0 0, 0 1 0)`, 1024×1024, one positional
//! light at (3, 3, 4) in world space (ambient .1, diffuse 1, specular 1),
//! material ambient (.3, .08, .08), diffuse (.8, .2, .2), specular
//! (.9, .9, .9), shininess 32; once per fragment (Phong, half-angle) and once
//! per vertex (Gouraud). `examples/bench-sphere.glib` is the same frame as a
//! scene, for `shadelab bench`.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Vec3, Vec4};
use shadelab_geometry::{SphereTangent, sphere};
use shadelab_light::{Light, LightModel, Material, Materials, Rules};
use shadelab_raster::programs::{PerVertex, Phong, Uniforms};
use shadelab_raster::{DrawState, Target, draw};
use shadelab_scene::camera::{look_at, perspective};

fn frame(c: &mut Criterion) {
    let mesh = sphere(1.0, 256, 128, SphereTangent::AroundAxis);
    let view = look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, Vec3::Y);
    let projection = perspective(40.0, 1.0, 1.0, 10.0);
    let light = Light {
        position: view * Vec4::new(3.0, 3.0, 4.0, 1.0),
        ambient: Vec4::new(0.1, 0.1, 0.1, 1.0),
        diffuse: Vec4::ONE,
        specular: Vec4::ONE,
        ..Light::default()
    };
    let materials = Materials::both(Material {
        ambient: Vec4::new(0.3, 0.08, 0.08, 1.0),
        diffuse: Vec4::new(0.8, 0.2, 0.2, 1.0),
        specular: Vec4::new(0.9, 0.9, 0.9, 1.0),
        shininess: 32.0,
        ..Material::default()
    });
    let lights = [light];
    let model = LightModel::default();
    let uniforms = Uniforms::new(&mesh, view, projection, &materials, &lights, &model, Rules::OPENGL);
    let vertices = mesh.positions.len() as u32;
    let mut group = c.benchmark_group("reference frame 1024² sphere 65k triangles");
    group.sample_size(20);
    group.bench_function("per fragment (Phong, half-angle)", |b| {
        b.iter(|| {
            let mut target = Target::new(1024, 1024, Vec4::ZERO);
            draw(&mut target, &DrawState::default(), &Phong { uniforms }, vertices, &mesh.indices);
            target
        })
    });
    group.bench_function("per vertex (Gouraud)", |b| {
        b.iter(|| {
            let mut target = Target::new(1024, 1024, Vec4::ZERO);
            draw(&mut target, &DrawState::default(), &PerVertex::smooth(uniforms), vertices, &mesh.indices);
            target
        })
    });
    group.finish();
}

criterion_group!(benches, frame);
criterion_main!(benches);
