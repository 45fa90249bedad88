//! What a LEO mission run returns ([`LeoRun`]): a time series of elements (osculating in the
//! full run, mean in the averaged one) and a summary of the gains and of why the run ended.

use crate::math::Vec3;
use crate::orbit::{Keplerian, OrbitState};

/// The attitude and the accelerations at a sample of the full run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleAttitude {
    /// Right ascension α_N of the plate normal in t,n,h (eq 3), rad in [0, 2π).
    pub normal_alpha_rad: f64,
    /// Declination β_N of the plate normal in t,n,h, rad.
    pub normal_beta_rad: f64,
    /// SRP + aerodynamic acceleration, t,n,h components, m/s².
    pub acceleration_tnh: Vec3,
    /// The law's active region, if it names one.
    pub region: Option<&'static str>,
}

/// One point of the time series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeoSample {
    /// Time since the start, s.
    pub t_s: f64,
    /// Semi-major axis, m.
    pub a_m: f64,
    /// Eccentricity.
    pub e: f64,
    /// Inclination, rad.
    pub i_rad: f64,
    /// Right ascension of the ascending node, rad (0 while equatorial).
    pub raan_rad: f64,
    /// Argument of perigee, rad (0 while circular).
    pub argp_rad: f64,
    /// Perigee altitude a(1 − e) − R_E, m.
    pub perigee_altitude_m: f64,
    /// The attitude (full run only; `None` in the averaged run).
    pub attitude: Option<SampleAttitude>,
}

impl LeoSample {
    /// The sample of elements `el` at `t_s` (perigee altitude above `earth_radius_m`).
    pub(crate) fn of(
        t_s: f64,
        el: &Keplerian,
        earth_radius_m: f64,
        attitude: Option<SampleAttitude>,
    ) -> Self {
        LeoSample {
            t_s,
            a_m: el.a_m,
            e: el.e,
            i_rad: el.i_rad,
            raan_rad: el.raan_rad,
            argp_rad: el.argp_rad,
            perigee_altitude_m: el.a_m * (1.0 - el.e) - earth_radius_m,
            attitude,
        }
    }
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LeoEnd {
    /// The whole duration was run.
    Completed,
    /// The altitude (full run) or the mean perigee altitude (averaged run) reached the floor.
    Impact,
    /// The progress callback asked to stop.
    Interrupted,
    /// The integrator used the mission's `max_steps` step attempts.
    StepBudget,
}

impl LeoEnd {
    /// A lower-case word for reports: `completed`, `impact`, `interrupted`, `step_budget`.
    pub fn as_str(self) -> &'static str {
        match self {
            LeoEnd::Completed => "completed",
            LeoEnd::Impact => "impact",
            LeoEnd::Interrupted => "interrupted",
            LeoEnd::StepBudget => "step_budget",
        }
    }
}

/// The numbers a study compares.
#[derive(Debug, Clone, PartialEq)]
pub struct LeoSummary {
    /// Name of the steering law.
    pub law: String,
    /// Why the run ended.
    pub end: LeoEnd,
    /// Time at which it ended, s.
    pub final_t_s: f64,
    /// Initial elements (osculating).
    pub initial: Keplerian,
    /// Final elements (osculating in the full run, mean in the averaged one).
    pub final_elements: Keplerian,
    /// Final minus initial inclination, rad.
    pub delta_i_rad: f64,
    /// Final minus initial semi-major axis, m.
    pub delta_a_m: f64,
    /// Final eccentricity.
    pub final_e: f64,
    /// Lowest perigee altitude among the samples and the final state, m.
    pub min_perigee_altitude_m: f64,
    /// When it was reached, s.
    pub min_perigee_t_s: f64,
    /// Time of the impact, if any, s.
    pub impact_t_s: Option<f64>,
    /// Switches located (full run with [`super::Switches::Locate`]).
    pub switches: usize,
    /// Right-hand-side evaluations of the integrator (each one a quadrature over a
    /// revolution in the averaged run).
    pub evaluations: usize,
    /// Accepted integrator steps.
    pub steps: usize,
    /// Integrator steps rejected by the error test (each cost the evaluations of a step).
    pub rejected_steps: usize,
    /// Share of the sampled time in each region the law named (empty for a law without
    /// regions), in order of first appearance.
    pub region_shares: Vec<(&'static str, f64)>,
}

/// A finished (or interrupted) run.
#[derive(Debug, Clone, PartialEq)]
pub struct LeoRun {
    /// The time series at the mission's cadence (up to the end of the run).
    pub samples: Vec<LeoSample>,
    /// The summary.
    pub summary: LeoSummary,
    /// The final inertial state (full run; in the averaged run the state of the mean
    /// elements at true longitude 0).
    pub final_state: OrbitState,
}

/// Counters gathered while running.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Counters {
    pub switches: usize,
    pub evaluations: usize,
    pub steps: usize,
    pub rejected_steps: usize,
}

/// The summary of `samples` ending at `final_el` (time `final_t`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn summarize(
    law: &str,
    end: LeoEnd,
    final_t: f64,
    initial: Keplerian,
    final_el: Keplerian,
    earth_radius_m: f64,
    samples: &[LeoSample],
    counters: Counters,
) -> LeoSummary {
    let final_perigee = final_el.a_m * (1.0 - final_el.e) - earth_radius_m;
    let (mut min_h, mut min_t) = (final_perigee, final_t);
    for s in samples {
        if s.perigee_altitude_m < min_h {
            min_h = s.perigee_altitude_m;
            min_t = s.t_s;
        }
    }
    LeoSummary {
        law: law.to_string(),
        end,
        final_t_s: final_t,
        initial,
        final_elements: final_el,
        delta_i_rad: final_el.i_rad - initial.i_rad,
        delta_a_m: final_el.a_m - initial.a_m,
        final_e: final_el.e,
        min_perigee_altitude_m: min_h,
        min_perigee_t_s: min_t,
        impact_t_s: (end == LeoEnd::Impact).then_some(final_t),
        switches: counters.switches,
        evaluations: counters.evaluations,
        steps: counters.steps,
        rejected_steps: counters.rejected_steps,
        region_shares: region_shares(samples),
    }
}

/// Share of the sampled time in each named region (each sample stands for the time to the
/// next one).
fn region_shares(samples: &[LeoSample]) -> Vec<(&'static str, f64)> {
    let mut shares: Vec<(&'static str, f64)> = Vec::new();
    let mut total = 0.0;
    for w in samples.windows(2) {
        let Some(name) = w[0].attitude.and_then(|a| a.region) else {
            continue;
        };
        let dt = w[1].t_s - w[0].t_s;
        total += dt;
        match shares.iter_mut().find(|(n, _)| *n == name) {
            Some(entry) => entry.1 += dt,
            None => shares.push((name, dt)),
        }
    }
    if total > 0.0 {
        for s in &mut shares {
            s.1 /= total;
        }
    }
    shares
}
