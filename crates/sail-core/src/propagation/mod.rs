//! Trajectory propagation, generic: an adaptive, error-controlled integrator with dense output
//! and events, and orbital dynamics as a sum of pluggable force models. It knows no sail and no
//! Earth: those force models, and the runs built from them, are in [`crate::mission`].
//!
//! - [`integrator`]: DOP853 on any [`OdeSystem`] (a right-hand side that may fail), with
//!   per-component tolerances, sampled output from its 7th-order dense output, the whole
//!   [`DenseOutput`] on request, and [`Event`]s located by Brent's method on it.
//! - [`dynamics`]: the [`ForceModel`] trait on a [`crate::orbit::OrbitState`] and
//!   [`Dynamics`] (their sum, an `OdeSystem`); [`PointMassGravity`] for any μ.
//! - [`events`]: event functions (radius crossings, apsides) and Brent's root finder.
//!
//! ```
//! use sail_core::orbit::OrbitState;
//! use sail_core::propagation::{integrate, Dynamics, IntegratorOptions, Output, PointMassGravity};
//! let mu = 3.986_004_418e14;
//! let s0 = OrbitState::circular(mu, 7.0e6)?;
//! let period = std::f64::consts::TAU * (7.0e6_f64.powi(3) / mu).sqrt();
//! let dynamics = Dynamics::new().with(PointMassGravity::new(mu)?);
//! let options = IntegratorOptions::new(1e-12, 1e-6);
//! let sol = integrate(&dynamics, 0.0, &s0.to_array(), period, &options, &[], &Output::default())?;
//! assert!((sol.y[0] - 7.0e6).abs() < 1e-3 && sol.y[1].abs() < 1e-3); // back where it started
//! # Ok::<(), sail_core::SailError>(())
//! ```

mod dop853;
pub mod dynamics;
pub mod events;
pub mod integrator;

pub use dynamics::{Dynamics, ForceModel, PointMassGravity};
pub use events::{apoapsis, periapsis, radius_crossing, Crossing, Event, EventHit};
pub use integrator::{
    integrate, integrate_observed, DenseOutput, DenseStep, IntegratorOptions, OdeSystem, Output,
    Point, Solution, Stats, Stop,
};
