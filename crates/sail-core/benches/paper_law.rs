//! One simulated day of paper 001's LEO study under the paper's law
//! ([`ConstrainedAttitude::paper`]: maximum di/dt with da/dt ≥ 0, solved at every evaluation)
//! at 700 km with a0 = 0.2 mm/s², in the full run (the mission's default coordinates, rtol and
//! located switches) and in the orbit-averaged run (the first revolution full, then averaged).
//!
//! `cargo bench -p sail-core --bench paper_law`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::leo::{srp, FlatPlate, FreeMolecular, ETA_PAPER};
use sail_core::mission::{LeoMission, Propagation};
use sail_core::steering::ConstrainedAttitude;
use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

fn one_day(c: &mut Criterion) {
    let a0 = 2e-4;
    let am = srp::area_to_mass_from_a0(a0, ETA_PAPER, sail_core::P_1AU_N_M2).unwrap();
    let plate = FlatPlate::new(a0, am, FreeMolecular::default()).unwrap();
    let law = Arc::new(ConstrainedAttitude::paper(plate).unwrap());
    let full = LeoMission::paper(700e3, a0, 86_400.0, law).unwrap();
    let mut averaged = full.clone();
    averaged.propagation = Propagation::Averaged;
    let mut g = c.benchmark_group("paper_law_one_day");
    g.measurement_time(Duration::from_secs(10));
    g.sample_size(10);
    g.bench_function("full", |b| b.iter(|| black_box(&full).run(None).unwrap()));
    g.bench_function("averaged", |b| {
        b.iter(|| black_box(&averaged).run(None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, one_day);
criterion_main!(benches);
