//! One simulated year of the heliocentric study: the four-quadrant sail (100 m, 4 % billow, the
//! study's optics, finite-disk pressure), 80 kg, from a circular orbit at 1 AU, under the
//! ideal flat-sail energy law (eq 107), DOP853 at rtol 1e-10 with daily samples.
//!
//! `cargo bench -p sail-core --bench propagation`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::mission::{heliocentric_run, HeliocentricConfig, DAY_S};
use sail_core::steering::FlatSailMaxEnergy;
use sail_core::{shapes, Optics, Sail, SolarPressure, P_1AU_N_M2};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

fn one_year(c: &mut Criterion) {
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    let o = Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap();
    let sail = Sail::new(t, o)
        .unwrap()
        .with_pressure(SolarPressure::finite_disk(P_1AU_N_M2).unwrap());
    let cfg = HeliocentricConfig::new(80.0, 365.25 * DAY_S);
    let mut g = c.benchmark_group("propagation");
    g.sample_size(20).measurement_time(Duration::from_secs(5));
    g.bench_function("heliocentric_year_flat_sail_law", |b| {
        b.iter(|| {
            heliocentric_run(black_box(&sail), Arc::new(FlatSailMaxEnergy), &cfg)
                .unwrap()
                .summary
        })
    });
    g.finish();
}

criterion_group!(benches, one_year);
criterion_main!(benches);
