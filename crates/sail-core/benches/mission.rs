//! LEO missions of paper 001 §V: one simulated day at 700 km with a0 = 0.2 mm/s² under the
//! SRP-only inclination law, in the full run (attitude recomputed, switches located) and in the
//! orbit-averaged run (the first revolution full, then averaged); and 30 days averaged.
//!
//! `cargo bench -p sail-core --bench mission`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::mission::{LeoAtmosphere, LeoMission, Propagation};
use sail_core::steering::{InclinationGoal, InclinationOptimum};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

fn one_day(c: &mut Criterion) {
    let law = Arc::new(InclinationOptimum::srp_only(InclinationGoal::Raise));
    let full = LeoMission::paper(700e3, 2e-4, 86_400.0, law).unwrap();
    let mut averaged = full.clone();
    averaged.propagation = Propagation::Averaged;
    let mut g = c.benchmark_group("leo_mission_one_day");
    g.measurement_time(Duration::from_secs(5));
    g.sample_size(20);
    g.bench_function("full", |b| b.iter(|| black_box(&full).run(None).unwrap()));
    g.bench_function("averaged", |b| {
        b.iter(|| black_box(&averaged).run(None).unwrap())
    });
    g.finish();
    // the averaged run's cost barely grows with the duration: 30 days, SRP only (with air the
    // SRP-only law decays from 700 km within two weeks)
    let mut month = averaged.clone();
    month.duration_s = 30.0 * 86_400.0;
    month.atmosphere = LeoAtmosphere::None;
    let mut g = c.benchmark_group("leo_mission_30_days_srp_only");
    g.measurement_time(Duration::from_secs(5));
    g.sample_size(20);
    g.bench_function("averaged", |b| {
        b.iter(|| black_box(&month).run(None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, one_day);
criterion_main!(benches);
