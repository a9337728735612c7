//! Generation speed of the two heaviest built-in meshes.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use shadelab_geometry::{SphereTangent, sphere, teapot};

fn generate(c: &mut Criterion) {
    c.bench_function("teapot(64)", |b| b.iter(|| teapot(black_box(64), true)));
    c.bench_function("sphere(256, 128)", |b| {
        b.iter(|| sphere(1.0, black_box(256), black_box(128), SphereTangent::AroundAxis))
    });
}

criterion_group!(benches, generate);
criterion_main!(benches);
