//! What a run is made of, above the generic integrator: the force models of a sail under a
//! steering law ([`SailForce`] for a tensor sail about any body, [`FlatPlateLeo`] for paper
//! 001's plate in low Earth orbit, [`J2Gravity`]), the Sun ephemerides they see, and the
//! heliocentric run of paper 000's Figs 2–3 ([`heliocentric_run`]), and the LEO missions of
//! paper 001 §V ([`LeoMission`]: a full Cartesian run, [`run_full`], and an orbit-averaged
//! one, [`run_averaged`]; many missions in parallel, [`run_missions`]; from named arguments or a
//! TOML mission file, [`file`](mod@file)).

pub mod averaged;
pub mod ephemeris;
pub mod file;
pub mod heliocentric;
pub mod leo;
pub mod leo_mission;
pub mod leo_results;
pub mod leo_run;
pub mod leo_sweep;
pub mod msis_air;
pub mod sail_force;
pub mod table1;

pub use averaged::{averaged_rates, run_averaged, AveragedRates, Quadrature};
pub use file::{mission_from_toml, MissionArguments};
pub use leo_mission::{
    AttitudeMode, FullCoordinates, InitialOrbit, LeoAtmosphere, LeoMission, Propagation, SunStart,
    Switches, AVERAGED_RTOL, FULL_RTOL, PAPER_YEAR_S,
};
pub use leo_results::{LeoEnd, LeoRun, LeoSample, LeoSummary, SampleAttitude};
pub use leo_run::{run_full, Progress, PROGRESS_WALL_S, SWITCH_TOLERANCE_S};
pub use leo_sweep::run_missions;
pub use msis_air::{MsisAlongOrbit, EQUINOX_2020_JD};

pub use ephemeris::{CircularSun, LowPrecisionSun, SunAtOrigin, SunEphemeris};
pub use heliocentric::{
    heliocentric_run, HeliocentricConfig, HeliocentricRecord, HeliocentricRun, Sample, Summary,
    DAY_S, MU_SUN_M3_S2,
};
pub use leo::{
    AtmosphereModel, FlatPlateLeo, Held, J2Gravity, NoAtmosphere, PlateEvaluation, Shadow,
};
pub use sail_force::SailForce;
pub use table1::{
    paper_law, paper_law_perigee, table1_missions, PrintedCell, PRINTED_TABLE1, TABLE1_DURATION_S,
};
