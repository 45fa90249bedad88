//! Trajectory propagation: an adaptive, error-controlled integrator with dense output and
//! events, orbital dynamics built from pluggable force models, osculating elements, and the
//! heliocentric sail run.
//!
//! - [`integrator`]: DOP853 on any [`OdeSystem`] (a right-hand side that may fail), with
//!   per-component tolerances, sampled output from its 7th-order dense output, the whole
//!   [`DenseOutput`] on request, and [`Event`]s located by Brent's method on it.
//! - [`dynamics`]: [`OrbitState`], the [`ForceModel`] trait and [`Dynamics`] (their sum, an
//!   `OdeSystem`); [`PointMassGravity`] for any μ; [`SailForce`] for a [`crate::Sail`] pointed
//!   by any [`crate::steering::SteeringLaw`], with the Sun given by a [`SunEphemeris`].
//! - [`elements`]: osculating elements and conic states.
//! - [`heliocentric`]: Sun-centred runs of a sail ([`heliocentric_run`]).
//!
//! ```
//! use sail_core::propagation::{
//!     circular_orbit, integrate, Dynamics, IntegratorOptions, Output, PointMassGravity,
//! };
//! let mu = 3.986_004_418e14;
//! let s0 = circular_orbit(mu, 7.0e6)?;
//! let period = std::f64::consts::TAU * (7.0e6_f64.powi(3) / mu).sqrt();
//! let dynamics = Dynamics::new().with(PointMassGravity::new(mu)?);
//! let options = IntegratorOptions::new(1e-12, 1e-6);
//! let sol = integrate(&dynamics, 0.0, &s0.to_array(), period, &options, &[], &Output::default())?;
//! assert!((sol.y[0] - 7.0e6).abs() < 1e-3 && sol.y[1].abs() < 1e-3); // back where it started
//! # Ok::<(), sail_core::SailError>(())
//! ```

mod dop853;
pub mod dynamics;
pub mod elements;
pub mod events;
pub mod heliocentric;
pub mod integrator;
pub mod leo;

pub use dynamics::{
    check_mu, Dynamics, ForceModel, OrbitState, PointMassGravity, SailForce, SunAtOrigin,
    SunEphemeris,
};
pub use elements::{circular_orbit, specific_energy, Elements};
pub use events::{apoapsis, periapsis, radius_crossing, Crossing, Event, EventHit};
pub use heliocentric::{
    heliocentric_run, HeliocentricConfig, HeliocentricRun, Sample, Summary, DAY_S, MU_SUN_M3_S2,
};
pub use integrator::{
    integrate, DenseOutput, DenseStep, IntegratorOptions, OdeSystem, Output, Point, Solution,
    Stats, Stop,
};
pub use leo::{FlatPlateLeo, J2Gravity, LeoContext, PlateSteering};
