//! Table 1 of paper 001 (§V): the inclination and semi-major-axis gains of one-year missions
//! under the paper's law from circular equatorial orbits at 500, 600 and 700 km with
//! a0 = 0.1, 0.2 and 0.3 mm/s², as printed ([`PRINTED_TABLE1`]), and the nine missions that
//! reproduce it ([`table1_missions`], the conventions of [`LeoMission::paper`]).

use super::leo_mission::{LeoMission, PAPER_YEAR_S};
use crate::error::Result;
use crate::guidance::attitude::{Objective, Rate, RateBound};
use crate::leo::srp;
use crate::leo::{FlatPlate, FreeMolecular, ETA_PAPER};
use crate::steering::{ConstrainedAttitude, PlateSteering};
use std::sync::Arc;

/// One cell of Table 1 as printed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedCell {
    /// Start altitude of the circular equatorial orbit, km.
    pub altitude_km: f64,
    /// Characteristic acceleration, mm/s².
    pub a0_mm_s2: f64,
    /// Inclination gain over the year (or up to the impact), deg.
    pub di_deg: f64,
    /// Semi-major-axis gain over the year (or up to the impact), km.
    pub da_km: f64,
    /// Marked with an asterisk: the value is at Earth impact.
    pub impact: bool,
}

const fn cell(
    altitude_km: f64,
    a0_mm_s2: f64,
    di_deg: f64,
    da_km: f64,
    impact: bool,
) -> PrintedCell {
    PrintedCell {
        altitude_km,
        a0_mm_s2,
        di_deg,
        da_km,
        impact,
    }
}

/// Table 1 as printed, by start altitude (500, 600, 700 km) then a0 (0.1, 0.2, 0.3 mm/s²).
/// The 500 km, 0.3 mm/s² cell is at Earth impact (the text says after about 110 days; the
/// caption of Fig 16 says about 100).
pub const PRINTED_TABLE1: [PrintedCell; 9] = [
    cell(500.0, 0.1, 3.4968, 56.4, false),
    cell(500.0, 0.2, 7.8917, 786.55, false),
    cell(500.0, 0.3, 3.1713, 12.937, true),
    cell(600.0, 0.1, 4.0631, 401.9, false),
    cell(600.0, 0.2, 8.1803, 1053.9, false),
    cell(600.0, 0.3, 12.4152, 1777.8, false),
    cell(700.0, 0.1, 4.8803, 828.2, false),
    cell(700.0, 0.2, 9.3107, 1637.2, false),
    cell(700.0, 0.3, 13.8496, 2526.5, false),
];

/// The paper's law ([`ConstrainedAttitude::paper`]) for the study's plate of
/// characteristic acceleration `a0_m_s2` (A/m = a0/(2ηP), η = 0.85). It steers by the
/// osculating orbit about the μ of the mission that flies it (the study's
/// [`crate::leo::MU_EARTH_PAPER`] in [`LeoMission::paper`]).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `a0` (not finite and > 0, or above the
/// plate's bound).
pub fn paper_law(a0_m_s2: f64) -> Result<Arc<dyn PlateSteering>> {
    let am = srp::area_to_mass_from_a0(a0_m_s2, ETA_PAPER, crate::P_1AU_N_M2)?;
    let plate = FlatPlate::new(a0_m_s2, am, FreeMolecular::default())?;
    Ok(Arc::new(ConstrainedAttitude::paper(plate)?))
}

/// The variant of the paper's law that §V suggests: maximum di/dt subject to
/// d(a(1 − e))/dt ≥ 0 (the perigee radius, rather than the semi-major axis, never falls) and
/// a sun-facing plate, for the plate of [`paper_law`]. It is solved by the general solver
/// (the fast path is for da/dt ≥ 0), warm-started from the previous normal.
///
/// On a circular orbit the constraint is ȧ − a·|de/dt| ≥ 0 (e the eccentricity vector,
/// |de/dt| = √(4a_θ² + a_r²)/(na)), which only a_r = 0 with a_θ ≥ 0 meets; while e is tiny the
/// row of d(a(1 − e))/dt turns with a perigee that is barely defined, and the optimum moves
/// between the seam and the back of the plate from one evaluation to the next. From a
/// circular start the warm solves then fall back to the SQP method and to cold solves (at
/// 700 km, 0.2 mm/s², i = 0.1 rad: 547 µs an evaluation over 0.1 day, against 118 µs from
/// e = 0.001).
///
/// # Errors
/// As [`paper_law`].
pub fn paper_law_perigee(a0_m_s2: f64) -> Result<Arc<dyn PlateSteering>> {
    let am = srp::area_to_mass_from_a0(a0_m_s2, ETA_PAPER, crate::P_1AU_N_M2)?;
    let plate = FlatPlate::new(a0_m_s2, am, FreeMolecular::default())?;
    Ok(Arc::new(
        ConstrainedAttitude::new(
            plate,
            Objective::maximize(Rate::Inclination),
            vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
        )?
        .local(),
    ))
}

/// The nine missions of Table 1, in the order of [`PRINTED_TABLE1`]: the paper's study
/// ([`LeoMission::paper`]) under its law ([`paper_law`]) for `duration_s`
/// (the paper: [`PAPER_YEAR_S`]).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `duration_s` (not finite and > 0).
pub fn table1_missions(duration_s: f64) -> Result<Vec<LeoMission>> {
    PRINTED_TABLE1
        .iter()
        .map(|c| {
            let a0 = c.a0_mm_s2 * 1e-3;
            let law = paper_law(a0)?;
            LeoMission::paper(c.altitude_km * 1e3, a0, duration_s, law)
        })
        .collect()
}

/// The length of the paper's missions, s (one year of its Sun, 365.25 d).
pub const TABLE1_DURATION_S: f64 = PAPER_YEAR_S;
