//! LEO dynamics per call: flat-plate SRP and aerodynamic accelerations, the tensor-sail
//! aerodynamics (tensor formula against the facet sum), the analytic optima, and Gauss' rates.
//!
//! `cargo bench -p sail-core --bench leo`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_core::leo::aero::{FreeMolecular, TensorAero};
use sail_core::leo::msis::{Ap, MsisInput, Nrlmsise00};
use sail_core::leo::optima::{aero_only_optimum, no_drag_solution, srp_only_optimum, Extremum};
use sail_core::leo::{ExponentialAtmosphere, FlatPlate, MU_EARTH};
use sail_core::orbit::elements::{Equinoctial, Keplerian};
use sail_core::orbit::frames::unit_from_angles;
use sail_core::orbit::gauss::{equinoctial_rates, keplerian_rates_rth, keplerian_rates_tnh};
use sail_core::shapes::four_quadrant_mesh;
use sail_core::{Validity, Vec3};
use std::hint::black_box;
use std::time::Duration;

fn accelerations(c: &mut Criterion) {
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let n = unit_from_angles(2.5, -0.6).unwrap();
    let s = unit_from_angles(std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_6).unwrap();
    let mut g = c.benchmark_group("accelerations");
    g.bench_function("flat_plate_srp", |b| {
        b.iter(|| {
            plate
                .srp_acceleration(black_box(&n), black_box(&s))
                .unwrap()
        })
    });
    g.bench_function("flat_plate_aero", |b| {
        b.iter(|| {
            plate
                .aero_acceleration(black_box(&n), black_box(3.614e-14), black_box(7504.3))
                .unwrap()
        })
    });
    g.bench_function("exponential_density", |b| {
        b.iter(|| ExponentialAtmosphere.density(black_box(700e3)).unwrap())
    });
    let msis = Nrlmsise00::new();
    let input = MsisInput {
        day_of_year: 172,
        seconds_ut: 29000.0,
        altitude_m: 700e3,
        latitude_rad: 0.5,
        longitude_rad: -1.2,
        f107_average: 150.0,
        f107_previous_day: 150.0,
        ap: Ap::Daily(4.0),
        local_solar_time_h: None,
    };
    g.bench_function("nrlmsise00_evaluate", |b| {
        b.iter(|| msis.evaluate(black_box(&input)).unwrap())
    });
    let mesh = four_quadrant_mesh(100.0, 0.04, 28, 5).unwrap();
    let t = mesh.tensors().unwrap();
    let facets = mesh.facets();
    let model = TensorAero::new(FreeMolecular::default());
    let vel = 7500.0 * unit_from_angles(0.4, 1.0).unwrap();
    g.bench_function("tensor_aero_checked", |b| {
        b.iter(|| {
            model
                .force_moment(black_box(&t), black_box(&vel), 1e-12, Validity::Error)
                .unwrap()
        })
    });
    g.bench_function(format!("facet_sum_{}_facets", facets.len()), |b| {
        b.iter(|| {
            model.facet_sum(
                black_box(&facets),
                black_box(&vel.normalize()),
                &Vec3::zeros(),
            )
        })
    });
    g.bench_function("srp_only_optimum", |b| {
        b.iter(|| srp_only_optimum(black_box(&s), Extremum::Max).unwrap())
    });
    g.bench_function("no_drag_solution", |b| {
        b.iter(|| no_drag_solution(black_box(&s), Extremum::Max).unwrap())
    });
    g.bench_function("aero_only_optimum", |b| {
        b.iter(|| aero_only_optimum(black_box(&FreeMolecular::default()), Extremum::Max).unwrap())
    });
    g.finish();
}

fn gauss(c: &mut Criterion) {
    let el = Keplerian::new(7.0781e6, 0.01, 0.5, 0.3, 1.0, 2.0).unwrap();
    let eq = el.to_equinoctial().unwrap();
    let state = el.to_state(MU_EARTH).unwrap();
    let a = Vec3::new(1e-5, -2e-5, 3e-5);
    let mut g = c.benchmark_group("gauss");
    g.bench_function("keplerian_rates_rth", |b| {
        b.iter(|| keplerian_rates_rth(black_box(&el), MU_EARTH, black_box(&a)).unwrap())
    });
    g.bench_function("keplerian_rates_tnh", |b| {
        b.iter(|| keplerian_rates_tnh(black_box(&el), MU_EARTH, black_box(&a)).unwrap())
    });
    g.bench_function("equinoctial_rates", |b| {
        b.iter(|| equinoctial_rates(black_box(&eq), MU_EARTH, black_box(&a)).unwrap())
    });
    g.bench_function("state_to_keplerian", |b| {
        b.iter(|| Keplerian::from_state(black_box(&state), MU_EARTH).unwrap())
    });
    g.bench_function("state_to_equinoctial", |b| {
        b.iter(|| Equinoctial::from_state(black_box(&state), MU_EARTH).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(500));
    targets = accelerations, gauss
}
criterion_main!(benches);
