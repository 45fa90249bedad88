//! The batched attitude solve (guidance::attitude::batch): independent rows bit-identical to
//! single solves, trajectory rows optimal to 1e-9 relative against cold single solves, and
//! every bad row named with its index before anything is solved.

use sail_core::guidance::attitude::batch::MAX_ROWS;
use sail_core::guidance::attitude::{
    solve_attitude_warm, solve_cold, AttitudeBatch, BatchMode, CircularRow, Objective, Rate,
    RateBound, Workspace,
};
use sail_core::leo::{ExponentialAtmosphere, FlatPlate, FreeMolecular, MU_EARTH, R_EARTH_M};
use sail_core::{SailError, Vec3};
use std::f64::consts::TAU;

fn plate() -> FlatPlate {
    FlatPlate::new(2e-4, 25.7998, FreeMolecular::new(0.8, 0.8, 0.05).unwrap()).unwrap()
}

fn batch(objective: Objective, bounds: Vec<RateBound>) -> AttitudeBatch {
    AttitudeBatch::new(plate(), objective, bounds, MU_EARTH).unwrap()
}

fn paper() -> AttitudeBatch {
    batch(
        Objective::maximize(Rate::Inclination),
        vec![RateBound::non_decreasing(Rate::SemiMajorAxis)],
    )
}

fn perigee() -> AttitudeBatch {
    batch(
        Objective::new(vec![(Rate::Eccentricity, -1.0)]).unwrap(),
        vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
    )
}

/// Row `i` of `n` scattered over the Sun sphere, 300–1000 km and both signs of cos θ.
fn scattered(i: usize, n: usize) -> CircularRow {
    let f = (i as f64 + 0.5) / n as f64;
    let z = 1.0 - 2.0 * f;
    let phi = i as f64 * 2.399_963_229_728_653;
    let rz = (1.0 - z * z).sqrt();
    let h = 300e3 + 700e3 * ((i * 7 % n) as f64 / n as f64);
    let r = R_EARTH_M + h;
    CircularRow {
        sun_tnh: Vec3::new(rz * phi.cos(), rz * phi.sin(), z),
        density: ExponentialAtmosphere.density(h).unwrap(),
        speed: (MU_EARTH / r).sqrt(),
        radius_m: r,
        cos_theta: (3.1 * i as f64).cos(),
    }
}

/// Row `i` of one revolution at 700 km (θ advancing, the Sun turning in t,n,h).
fn revolution(i: usize, n: usize) -> CircularRow {
    let theta = TAU * i as f64 / n as f64;
    let (a, b) = (2.0 - theta, 0.4_f64);
    let r = R_EARTH_M + 700e3;
    CircularRow {
        sun_tnh: Vec3::new(a.cos() * b.cos(), a.sin() * b.cos(), b.sin()),
        density: ExponentialAtmosphere.density(700e3).unwrap(),
        speed: (MU_EARTH / r).sqrt(),
        radius_m: r,
        cos_theta: theta.cos(),
    }
}

#[test]
fn independent_rows_are_bit_identical_to_single_solves() {
    for (b, n) in [(paper(), 64), (perigee(), 6)] {
        let sols = b
            .solve(n, |i| scattered(i, n), BatchMode::Independent)
            .unwrap();
        assert_eq!(sols.len(), n);
        for (i, s) in sols.iter().enumerate() {
            let p = b.problem(&scattered(i, n)).unwrap();
            let one = solve_cold(&p, &mut Workspace::new()).unwrap();
            assert_eq!(one.normal_tnh, s.normal_tnh, "row {i}");
            assert_eq!(one.a_tnh, s.a_tnh, "row {i}");
            assert_eq!(one.status, s.status, "row {i}");
            assert_eq!(one.iterations, s.iterations, "row {i}");
            assert_eq!(
                one.kkt_residual.to_bits(),
                s.kkt_residual.to_bits(),
                "row {i}"
            );
        }
    }
}

#[test]
fn a_trajectory_is_optimal_to_1e9_relative() {
    let n = 24;
    for b in [paper(), perigee()] {
        let sols = b
            .solve(n, |i| revolution(i, n), BatchMode::Trajectory)
            .unwrap();
        assert_eq!(sols.len(), n);
        for (i, s) in sols.iter().enumerate() {
            let p = b.problem(&revolution(i, n)).unwrap();
            let one = solve_cold(&p, &mut Workspace::new()).unwrap();
            assert_eq!(one.fallback, s.fallback, "row {i}");
            let short = (one.objective - s.objective) / one.objective.abs().max(1e-300);
            assert!(short <= 1e-9, "row {i}: {short:e}");
            if !s.fallback {
                assert!(s.max_violation <= 1e-9, "row {i}");
            }
        }
    }
}

#[test]
fn warm_solves_along_a_revolution_reach_the_cold_optimum() {
    // each row warm-started from the previous row's optimum, 15° of θ apart (360 rows: 1°)
    for n in [24, 360] {
        for b in [paper(), perigee()] {
            let mut ws = Workspace::new();
            let mut prev = solve_cold(&b.problem(&revolution(0, n)).unwrap(), &mut ws)
                .unwrap()
                .normal_tnh;
            for i in 1..n {
                let p = b.problem(&revolution(i, n)).unwrap();
                let warm = solve_attitude_warm(&p, &prev, &mut ws).unwrap();
                let cold = solve_cold(&p, &mut ws).unwrap();
                let short = (cold.objective - warm.objective) / cold.objective.abs().max(1e-300);
                assert!(
                    short <= 1e-9,
                    "{n} rows, row {i}: {short:e}; {warm:?} {cold:?}"
                );
                prev = warm.normal_tnh;
            }
        }
    }
}

/// A change that makes a row invalid.
type Spoil = Box<dyn Fn(&mut CircularRow) + Sync>;

fn name_of(e: &SailError) -> String {
    match e {
        SailError::InvalidArgument { name, .. } => name.clone(),
        other => panic!("not an invalid argument: {other}"),
    }
}

#[test]
fn bad_rows_are_named_with_their_index() {
    let b = paper();
    let n = 8;
    let cases: Vec<(usize, Spoil, &str)> = vec![
        (
            3,
            Box::new(|r| r.sun_tnh = Vec3::new(0.6, 0.0, 0.9)),
            "sun_tnh[3]",
        ),
        (5, Box::new(|r| r.sun_tnh.x = f64::NAN), "sun_tnh[5]"),
        (0, Box::new(|r| r.density = -1e-13), "density[0]"),
        (7, Box::new(|r| r.speed = f64::INFINITY), "speed[7]"),
        (2, Box::new(|r| r.radius_m = 10.0), "radius[2]"),
        (4, Box::new(|r| r.cos_theta = 1.5), "cos_theta[4]"),
    ];
    for mode in [BatchMode::Independent, BatchMode::Trajectory] {
        for (bad, spoil, name) in &cases {
            let row = |i: usize| {
                let mut r = scattered(i, n);
                if i == *bad || i == 6 && *bad < 6 {
                    spoil(&mut r);
                }
                r
            };
            let e = b.solve(n, row, mode).unwrap_err();
            assert_eq!(name_of(&e), *name);
        }
    }
    let e = b
        .solve(MAX_ROWS + 1, |i| scattered(i, 8), BatchMode::Independent)
        .unwrap_err();
    assert_eq!(name_of(&e), "rows");
    assert!(b
        .solve(0, |i| scattered(i, 8), BatchMode::Trajectory)
        .unwrap()
        .is_empty());
}
