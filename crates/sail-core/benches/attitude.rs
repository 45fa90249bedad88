//! The constrained flat-plate attitude solver (paper 001 §III-C): the fast path of the
//! paper's law and the general Clarabel-based SQP solve, cold (global) and warm (from the
//! solution of a neighbouring instant, the Sun 0.5° away along the orbit).
//!
//! `cargo bench -p sail-core --bench attitude`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::guidance::attitude::{
    solve_attitude, solve_attitude_warm, solve_paper_law, AttitudeProblem, Conditions, Workspace,
};
use sail_core::leo::{ExponentialAtmosphere, FlatPlate, FreeMolecular, MU_EARTH, R_EARTH_M};
use sail_core::orbit::frames::unit_from_angles;
use std::hint::black_box;
use std::time::Duration;

fn problems(constraint: &str) -> (AttitudeProblem, AttitudeProblem) {
    // the paper's sail at 700 km, the Sun behind and below the orbit plane (the full region)
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let r = R_EARTH_M + 700e3;
    let at = |alpha: f64| Conditions {
        sun_tnh: unit_from_angles(alpha, -0.3).unwrap(),
        density: ExponentialAtmosphere.density(700e3).unwrap(),
        speed: (MU_EARTH / r).sqrt(),
    };
    let a = AttitudeProblem::inclination(&plate, &at(3.6), r, 0.7, constraint).unwrap();
    let b =
        AttitudeProblem::inclination(&plate, &at(3.6 + 0.5f64.to_radians()), r, 0.7, constraint)
            .unwrap();
    (a, b)
}

fn attitude(c: &mut Criterion) {
    let mut g = c.benchmark_group("attitude_solver");
    let (p, next) = problems("sma_nondecreasing");
    // two problems in turn: the fast path remembers the last one it solved on this thread
    let pair = [p.clone(), next.clone()];
    let mut k = 0;
    g.bench_function("fast_path", |b| {
        b.iter(|| {
            k ^= 1;
            solve_paper_law(black_box(&pair[k])).unwrap()
        })
    });
    let mut ws = Workspace::new();
    g.bench_function("general_cold", |b| {
        b.iter(|| solve_attitude(black_box(&p), None, &mut ws).unwrap())
    });
    let prev = solve_attitude(&p, None, &mut ws).unwrap().normal_tnh;
    g.bench_function("general_warm", |b| {
        b.iter(|| solve_attitude_warm(black_box(&next), &prev, &mut ws).unwrap())
    });
    let (p, next) = problems("perigee_nondecreasing");
    g.bench_function("general_cold_perigee", |b| {
        b.iter(|| solve_attitude(black_box(&p), None, &mut ws).unwrap())
    });
    let prev = solve_attitude(&p, None, &mut ws).unwrap().normal_tnh;
    g.bench_function("general_warm_perigee", |b| {
        b.iter(|| solve_attitude_warm(black_box(&next), &prev, &mut ws).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = attitude
}
criterion_main!(benches);
