//! What the tensor model buys: force and moment per call from tensors, against building the
//! tensors from meshes of 10³–10⁶ facets and against the facet-by-facet sum on those meshes.
//!
//! `cargo bench -p sail-core --bench tensors`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use sail_core::evaluation::{facet_sum, tensor_force_moment};
use sail_core::shapes::{four_quadrant, four_quadrant_mesh};
use sail_core::{Optics, Sail, Validity, Vec3, AU_M};
use std::hint::black_box;
use std::time::Duration;

fn optics() -> Optics {
    Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap()
}

fn r_hat() -> Vec3 {
    let (a, d) = (0.3_f64, 0.2_f64);
    Vec3::new(-d.cos() * a.sin(), -d.sin() * a.sin(), -a.cos())
}

/// (cells along the edge, cells along the generator) giving ≈10³, 10⁴, 10⁵, 10⁶ facets.
const SIZES: [(usize, usize); 4] = [(28, 5), (132, 10), (500, 25), (2000, 63)];

fn evaluate(c: &mut Criterion) {
    let t = four_quadrant(100.0, 0.04).unwrap();
    let o = optics();
    let r = r_hat();
    let mut g = c.benchmark_group("evaluate");
    g.bench_function("tensor_force_moment", |b| {
        b.iter(|| tensor_force_moment(black_box(&t), &o, black_box(&r)))
    });
    let sail = Sail::new(t.clone(), o).unwrap();
    g.bench_function("sail_evaluate_unchecked", |b| {
        b.iter(|| {
            sail.evaluate(black_box(&r), AU_M, Validity::Unchecked)
                .unwrap()
        })
    });
    g.bench_function("sail_evaluate_checked", |b| {
        b.iter(|| sail.evaluate(black_box(&r), AU_M, Validity::Error).unwrap())
    });
    g.finish();
}

fn meshes(c: &mut Criterion) {
    let o = optics();
    let r = r_hat();
    let meshes: Vec<_> = SIZES
        .iter()
        .map(|&(ce, cr)| four_quadrant_mesh(100.0, 0.04, ce, cr).unwrap())
        .collect();
    let mut build = c.benchmark_group("tensors_from_mesh");
    build
        .sample_size(10)
        .measurement_time(Duration::from_secs(3));
    for mesh in &meshes {
        let n = mesh.triangles().len();
        build.bench_with_input(BenchmarkId::from_parameter(n), mesh, |b, m| {
            b.iter(|| m.tensors().unwrap())
        });
    }
    build.finish();
    let mut sum = c.benchmark_group("facet_sum");
    sum.sample_size(10).measurement_time(Duration::from_secs(3));
    for mesh in &meshes {
        let facets = mesh.facets();
        sum.bench_with_input(
            BenchmarkId::from_parameter(facets.len()),
            &facets,
            |b, f| b.iter(|| facet_sum(black_box(f), &o, black_box(&r), &Vec3::zeros())),
        );
    }
    sum.finish();
}

criterion_group!(benches, evaluate, meshes);
criterion_main!(benches);
