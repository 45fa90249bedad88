//! What a run is made of, above the generic integrator: the force models of a sail under a
//! steering law ([`SailForce`] for a tensor sail about any body, [`FlatPlateLeo`] for paper
//! 001's plate in low Earth orbit, [`J2Gravity`]), the Sun ephemerides they see, and the
//! heliocentric run of paper 000's Figs 2–3 ([`heliocentric_run`]).

pub mod ephemeris;
pub mod heliocentric;
pub mod leo;
pub mod sail_force;

pub use ephemeris::{CircularSun, LowPrecisionSun, SunAtOrigin, SunEphemeris};
pub use heliocentric::{
    heliocentric_run, HeliocentricConfig, HeliocentricRecord, HeliocentricRun, Sample, Summary,
    DAY_S, MU_SUN_M3_S2,
};
pub use leo::{AtmosphereModel, FlatPlateLeo, J2Gravity, NoAtmosphere, PlateEvaluation, Shadow};
pub use sail_force::SailForce;
