//! Batches of tensor-sail attitude problems (`TensorAttitudeBatch`): independent rows against
//! single cold solves, a trajectory's solves (the cold starts and the previous row's optimum)
//! against the cold optimum of every row along a revolution, and bad rows named with their
//! index.

use sail_core::guidance::attitude::{
    solve_tensor_attitude, solve_tensor_attitude_tracking, BatchMode, CircularRow, Dof, Objective,
    Rate, RateBound, TensorAttitudeBatch,
};
use sail_core::leo::{ExponentialAtmosphere, FreeMolecular, MU_EARTH, R_EARTH_M};
use sail_core::shapes::circular_billowed_quadrature;
use sail_core::shapes::parametric::Quadrature;
use sail_core::{Optics, Sail, SailError, Vec3, AU_M};
use std::f64::consts::TAU;

/// The circular billowed sail (a coarse quadrature: the tests solve many rows in the dev
/// profile).
fn billowed() -> Sail {
    let q = Quadrature {
        nodes_u: 4,
        nodes_v: 16,
        edge_samples: 17,
    };
    Sail::new(
        circular_billowed_quadrature(6.0, -0.1, q).unwrap(),
        Optics::new(0.88, 0.94, 0.79, 0.67, 0.05, 0.55).unwrap(),
    )
    .unwrap()
}

/// The paper's law for the billowed sail of 1.5 kg, `dof` degrees of freedom.
fn batch(dof: Dof) -> TensorAttitudeBatch {
    TensorAttitudeBatch {
        sail: billowed(),
        gas: FreeMolecular::default(),
        mass_kg: 1.5,
        sun_distance_m: AU_M,
        objective: Objective::maximize(Rate::Inclination),
        bounds: RateBound::set_from_name("sma_nondecreasing").unwrap(),
        mu: MU_EARTH,
        dof,
    }
}

/// Row `i` of `n` along one 700 km revolution, the Sun fixed inertially (turning in t,n,h).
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
    let b = batch(Dof::Axis);
    let n = 4;
    let sols = b
        .solve(n, |i| revolution(i, n), BatchMode::Independent)
        .unwrap();
    assert_eq!(sols.len(), n);
    for (i, s) in sols.iter().enumerate() {
        let one = solve_tensor_attitude(&b.problem(&revolution(i, n)).unwrap(), b.dof).unwrap();
        assert_eq!(one.rotation, s.rotation, "row {i}");
        assert_eq!(one.a_tnh, s.a_tnh, "row {i}");
        assert_eq!(one.iterations, s.iterations, "row {i}");
    }
}

#[test]
fn a_trajectory_reaches_the_cold_optimum_of_every_row() {
    // 12 rows of one revolution (30° of θ apart): each row also started from the previous
    // one's rotation, against the cold solve of the same row
    let n = 12;
    let b = batch(Dof::Axis);
    let cold = b
        .solve(n, |i| revolution(i, n), BatchMode::Independent)
        .unwrap();
    let mut previous = cold[0].rotation;
    for (i, c) in cold.iter().enumerate().skip(1) {
        let p = b.problem(&revolution(i, n)).unwrap();
        let warm = solve_tensor_attitude_tracking(&p, b.dof, &previous).unwrap();
        let scale = p.objective_norm * p.scale;
        assert!(
            warm.objective >= c.objective - 1e-9 * scale,
            "row {i}: warm {} against cold {}",
            warm.objective,
            c.objective
        );
        // a fallback (nothing feasible found: row 3 of this revolution, where cos θ = 0) only
        // where the cold solve falls back too
        assert!(!warm.fallback || c.fallback, "row {i}: {warm:?} cold {c:?}");
        if !warm.fallback {
            assert!(warm.max_violation <= 1e-10, "row {i}: {warm:?}");
        }
        previous = warm.rotation;
    }
    // the batch's trajectory mode does the same, chunk by chunk
    let traj = b
        .solve(n, |i| revolution(i, n), BatchMode::Trajectory)
        .unwrap();
    for (i, (t, c)) in traj.iter().zip(&cold).enumerate() {
        let p = b.problem(&revolution(i, n)).unwrap();
        assert!(
            t.objective >= c.objective - 1e-9 * p.objective_norm * p.scale,
            "row {i}"
        );
    }
}

#[test]
fn a_previous_attitude_that_is_not_a_rotation_is_refused() {
    let b = batch(Dof::Axis);
    let p = b.problem(&revolution(0, 4)).unwrap();
    let bad = sail_core::Mat3::identity() * 2.0;
    match solve_tensor_attitude_tracking(&p, b.dof, &bad) {
        Err(SailError::InvalidArgument { name, .. }) => assert_eq!(name, "previous"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_rows_are_named_with_their_index() {
    let b = batch(Dof::Axis);
    let n = 5;
    let row = |i: usize| {
        let mut r = revolution(i, n);
        if i == 3 {
            r.sun_tnh = Vec3::new(f64::NAN, 0.0, 1.0);
        }
        r
    };
    for mode in [BatchMode::Independent, BatchMode::Trajectory] {
        match b.solve(n, row, mode) {
            Err(SailError::InvalidArgument { name, .. }) => assert_eq!(name, "sun_tnh[3]"),
            other => panic!("{other:?}"),
        }
    }
    let mut heavy = batch(Dof::Axis);
    heavy.mass_kg = -1.0;
    match heavy.solve(2, |i| revolution(i, 2), BatchMode::Independent) {
        Err(SailError::InvalidArgument { name, .. }) => assert_eq!(name, "mass_kg[0]"),
        other => panic!("{other:?}"),
    }
    match b.solve(
        sail_core::guidance::attitude::batch::MAX_ROWS + 1,
        |i| revolution(i, 2),
        BatchMode::Independent,
    ) {
        Err(SailError::InvalidArgument { name, .. }) => assert_eq!(name, "rows"),
        other => panic!("{other:?}"),
    }
}
