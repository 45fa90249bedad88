//! Helpers shared by the integration tests of `sail-core`: the optics sets of the papers, the
//! sails and gas they are used with, matchers for `InvalidArgument` errors, a vector closeness
//! assertion, rotations, angle wrapping and orbit-state helpers; the analytic Kepler orbit the
//! integrator is checked against ([`kepler`]) and the proptest generators of the property suite
//! ([`gen`]).
//!
//! Each test file is its own crate and uses only some of these, hence `dead_code` is allowed.

#![allow(dead_code)]

pub mod gen;
pub mod kepler;

use std::f64::consts::{PI, TAU};

use sail_core::leo::aero::FreeMolecular;
use sail_core::orbit::OrbitState;
use sail_core::{shapes, Mat3, Optics, Sail, SailError, SolarPressure, Vec3, P_1AU_N_M2};

// ---------------------------------------------------------------------------------------------
// Optics, sails and gas
// ---------------------------------------------------------------------------------------------

/// The optics of the study of paper 000: ρ = 0.9, s = 1, B_f = 0.8, B_b = 0.5, ε_f = 0.05,
/// ε_b = 0.3.
pub fn study_optics() -> Optics {
    Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap()
}

/// The paper's (and McInnes') film: ρ = 0.88, s = 0.94, B_f = 0.79, B_b = 0.55, ε_f = 0.05,
/// ε_b = 0.55. Front and back differ, so a swap shows.
pub fn film() -> Optics {
    Optics::new(0.88, 0.94, 0.79, 0.55, 0.05, 0.55).unwrap()
}

/// An ideal (perfectly reflecting) flat plate of `area_m2`, normal +z.
pub fn ideal_flat_sail(area_m2: f64) -> Sail {
    Sail::new(shapes::flat_plate(area_m2).unwrap(), Optics::ideal()).unwrap()
}

/// The study's four-quadrant sail (100 m², billow 0.04) with the study optics, under the
/// finite-disk pressure model.
pub fn study_sail() -> Sail {
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    Sail::new(t, study_optics())
        .unwrap()
        .with_pressure(SolarPressure::finite_disk(P_1AU_N_M2).unwrap())
}

/// The free-molecular gas of the LEO tests (paper 001): σ_n = σ_t = 0.8, v_b/v = 0.05.
pub const GAS: FreeMolecular = FreeMolecular {
    sigma_n: 0.8,
    sigma_t: 0.8,
    vb_over_v: 0.05,
};

// ---------------------------------------------------------------------------------------------
// Error matchers
// ---------------------------------------------------------------------------------------------

/// The `name` of an `InvalidArgument` error; panics on any other error.
pub fn name_of(e: SailError) -> String {
    match e {
        SailError::InvalidArgument { name, .. } => name,
        other => panic!("expected InvalidArgument, got {other:?}"),
    }
}

/// The `name` of the `InvalidArgument` error `r` holds; panics on success or any other error.
pub fn invalid_name(r: sail_core::Result<impl std::fmt::Debug>) -> String {
    match r {
        Err(SailError::InvalidArgument { name, .. }) => name,
        other => panic!("expected InvalidArgument, got {other:?}"),
    }
}

/// Asserts `res` is `InvalidArgument` whose `name` is `name` and whose Display text names it.
#[track_caller]
pub fn assert_names<T: std::fmt::Debug>(res: sail_core::Result<T>, name: &str) {
    match res {
        Err(e @ SailError::InvalidArgument { .. }) => {
            let text = e.to_string();
            let SailError::InvalidArgument { name: got, .. } = &e else {
                unreachable!()
            };
            assert_eq!(got, name, "error names the wrong argument: {text}");
            assert!(
                text.contains(&format!("`{name}`")),
                "Display text does not name `{name}`: {text}"
            );
        }
        other => panic!("expected InvalidArgument naming `{name}`, got {other:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// Closeness, rotations, angles
// ---------------------------------------------------------------------------------------------

/// Asserts `|got − want| ≤ tol` (vector norm).
#[track_caller]
pub fn assert_close(what: &str, got: &Vec3, want: &Vec3, tol: f64) {
    let d = (got - want).norm();
    assert!(
        d <= tol,
        "{what}: got {got:?}, want {want:?}, |diff| = {d:e} > {tol:e}"
    );
}

/// Rotation by `x` rad about +z, written out here (not `sail_core::math::rot_z`).
pub fn rot_z(x: f64) -> Mat3 {
    let (s, c) = x.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rotation by `x` rad about +x.
pub fn rot_x(x: f64) -> Mat3 {
    let (s, c) = x.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// An angle (difference) brought into [−π, π).
pub fn wrap_angle(d: f64) -> f64 {
    (d + PI).rem_euclid(TAU) - PI
}

/// `a − b` brought into [−π, π).
pub fn ang_diff(a: f64, b: f64) -> f64 {
    wrap_angle(a - b)
}

// ---------------------------------------------------------------------------------------------
// Orbit states
// ---------------------------------------------------------------------------------------------

/// The state of a 6-vector (r, v).
pub fn state_of(y: &[f64]) -> OrbitState {
    OrbitState::from_slice(y).unwrap()
}

/// Specific orbital energy v²/2 − μ/r, written out here.
pub fn energy(s: &OrbitState, mu: f64) -> f64 {
    0.5 * s.v_m_s.norm_squared() - mu / s.r_m.norm()
}

/// Position error of the 6-vector `y` against `exact`.
pub fn pos_err(y: &[f64], exact: &OrbitState) -> f64 {
    (state_of(y).r_m - exact.r_m).norm()
}

/// r·v: zero at the apsides, falling through zero at apoapsis.
pub fn apoapsis_g(_t: f64, y: &[f64]) -> f64 {
    y[0] * y[3] + y[1] * y[4] + y[2] * y[5]
}

// ---------------------------------------------------------------------------------------------
// Partials
// ---------------------------------------------------------------------------------------------

/// The optics of the partials tests: the study optics but s = 0.8 (ρ = 0.9, s = 0.8,
/// B_f = 0.8, B_b = 0.5, ε_f = 0.05, ε_b = 0.3).
pub fn partials_optics() -> Optics {
    Optics::new(0.9, 0.8, 0.8, 0.5, 0.05, 0.3).unwrap()
}

/// `|a − b| ≤ rel·scale`.
pub fn close_to_scale(a: &Vec3, b: &Vec3, rel: f64, scale: f64) -> bool {
    (a - b).norm() <= rel * scale
}
