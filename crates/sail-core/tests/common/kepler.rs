//! The analytic solution of an elliptic Kepler orbit, the reference the DOP853 runs of the
//! propagation tests are checked against.

use std::f64::consts::{PI, TAU};

use sail_core::orbit::OrbitState;
use sail_core::propagation::{Dynamics, IntegratorOptions, PointMassGravity};
use sail_core::{Mat3, Vec3};

use super::{rot_x, rot_z};

/// The Earth's μ, m³/s², for the test orbits.
pub const MU_EARTH: f64 = 3.986_004_418e14;

/// An elliptic test orbit, tilted out of the x–y plane, with its analytic solution.
pub struct Kepler {
    pub mu: f64,
    pub a: f64,
    pub e: f64,
    /// Perifocal → inertial.
    pub rot: Mat3,
}

impl Kepler {
    pub fn new(mu: f64, a: f64, e: f64) -> Self {
        // Ω = 1.0, i = 0.5, ω = 2.0 rad.
        Kepler {
            mu,
            a,
            e,
            rot: rot_z(1.0) * rot_x(0.5) * rot_z(2.0),
        }
    }

    pub fn mean_motion(&self) -> f64 {
        (self.mu / self.a.powi(3)).sqrt()
    }

    pub fn period(&self) -> f64 {
        TAU / self.mean_motion()
    }

    /// Eccentric anomaly from the mean anomaly: Newton on Kepler's equation M = E − e sin E.
    pub fn eccentric_anomaly(&self, m: f64) -> f64 {
        let m = m.rem_euclid(TAU);
        let mut ea = if self.e < 0.8 { m } else { PI };
        for _ in 0..50 {
            let d = (ea - self.e * ea.sin() - m) / (1.0 - self.e * ea.cos());
            ea -= d;
            if d.abs() < 1e-15 {
                break;
            }
        }
        ea
    }

    /// The state at time t, periapsis at t = 0.
    pub fn state(&self, t: f64) -> OrbitState {
        let (a, e, n) = (self.a, self.e, self.mean_motion());
        let ea = self.eccentric_anomaly(n * t);
        let (s, c) = ea.sin_cos();
        let b = a * (1.0 - e * e).sqrt();
        let edot = n / (1.0 - e * c);
        let r = Vec3::new(a * (c - e), b * s, 0.0);
        let v = Vec3::new(-a * s * edot, b * c * edot, 0.0);
        OrbitState::new(self.rot * r, self.rot * v)
    }

    pub fn energy(&self) -> f64 {
        -self.mu / (2.0 * self.a)
    }

    pub fn h(&self) -> f64 {
        (self.mu * self.a * (1.0 - self.e * self.e)).sqrt()
    }

    /// Tolerances relative to the orbit's scale: positions to rtol·a, velocities to
    /// rtol·(mean speed).
    pub fn options(&self, rtol: f64) -> IntegratorOptions {
        let v = self.a * self.mean_motion();
        IntegratorOptions::new(rtol, 0.0).with_atol(vec![
            rtol * self.a,
            rtol * self.a,
            rtol * self.a,
            rtol * v,
            rtol * v,
            rtol * v,
        ])
    }

    pub fn dynamics(&self) -> Dynamics {
        Dynamics::new().with(PointMassGravity::new(self.mu).unwrap())
    }
}
