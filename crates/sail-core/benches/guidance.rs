//! Per-call cost of the partial derivatives and the locally optimal attitudes.
//!
//! `cargo bench -p sail-core --bench guidance`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::guidance::{
    max_dot_attitude, max_energy_alpha_in, max_force_attitude_planar, PlanarRange,
};
use sail_core::partials::sun_direction;
use sail_core::shapes::four_quadrant;
use sail_core::{Optics, Sail, Validity, Vec3, AU_M};
use std::hint::black_box;

fn sail() -> Sail {
    Sail::new(
        four_quadrant(100.0, 0.04).unwrap(),
        Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap(),
    )
    .unwrap()
}

fn jacobians(c: &mut Criterion) {
    let s = sail();
    let r = sun_direction(0.3, 0.2);
    let mut g = c.benchmark_group("jacobians");
    g.bench_function("direction (dF/dr, dM/dr)", |b| {
        b.iter(|| {
            s.direction_jacobians(black_box(&r), AU_M, Validity::Unchecked)
                .unwrap()
        })
    });
    g.bench_function("optics (3x6 force and moment)", |b| {
        b.iter(|| {
            s.optics_jacobians(black_box(&r), AU_M, 0, Validity::Unchecked)
                .unwrap()
        })
    });
    g.bench_function("angles (alpha, delta)", |b| {
        b.iter(|| {
            s.angle_partials(black_box(0.3), 0.2, AU_M, Validity::Unchecked)
                .unwrap()
        })
    });
    g.bench_function("tensor coefficients", |b| {
        b.iter(|| {
            s.tensor_partials(black_box(&r), AU_M, 0, Validity::Unchecked)
                .unwrap()
        })
    });
    g.finish();
}

fn attitudes(c: &mut Criterion) {
    let s = sail();
    let range = PlanarRange::of(&s).unwrap();
    let mut g = c.benchmark_group("attitudes");
    g.sample_size(20);
    g.bench_function("max_energy_alpha (planar, range cached)", |b| {
        b.iter(|| max_energy_alpha_in(&s, &range, black_box(0.05), 1.02).unwrap())
    });
    g.bench_function("max_force_attitude_planar", |b| {
        b.iter(|| max_force_attitude_planar(black_box(&s)).unwrap())
    });
    let (sun, d) = (Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    g.bench_function("max_dot_attitude (3-D)", |b| {
        b.iter(|| max_dot_attitude(&s, black_box(&d), &sun, AU_M).unwrap())
    });
    g.finish();
}

criterion_group!(benches, jacobians, attitudes);
criterion_main!(benches);
