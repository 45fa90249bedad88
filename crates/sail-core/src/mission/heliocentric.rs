//! Heliocentric sail runs: Sun-centred two-body gravity plus the tensor-sail force under a
//! steering law, integrated with DOP853 and sampled on a regular grid from its dense output.

use super::sail_force::SailForce;
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use crate::orbit::OrbitState;
use crate::pressure::AU_M;
use crate::propagation::{
    integrate, Dynamics, IntegratorOptions, Output, PointMassGravity, Stats, Stop,
};
use crate::sail::{Sail, Validity};
use crate::steering::SteeringLaw;
use std::sync::Arc;

/// Gravitational parameter of the Sun, m³/s² (IAU/DE405 GM_sun = 1.32712440018e20).
pub const MU_SUN_M3_S2: f64 = 1.327_124_400_18e20;

/// Seconds per day.
pub const DAY_S: f64 = 86_400.0;

/// How to run.
#[derive(Debug, Clone, PartialEq)]
pub struct HeliocentricConfig {
    /// Sail mass, kg (> 0).
    pub mass_kg: f64,
    /// Length of the run, s (> 0).
    pub duration_s: f64,
    /// Gravitational parameter of the Sun, m³/s².
    pub mu_m3_s2: f64,
    /// Initial state; `None` for a circular orbit of 1 AU in the ecliptic (x–y plane),
    /// starting on +x, prograde about +z.
    pub initial: Option<OrbitState>,
    /// Relative tolerance of the integrator. The absolute tolerance is rtol times the initial
    /// |r| for positions and the initial |v| for velocities, so the error control is relative
    /// to the orbit's scale (a component crossing zero does not force tiny steps).
    pub rtol: f64,
    /// Spacing of the output grid, s (> 0); the final time is always included.
    pub sample_step_s: f64,
    /// What to do where the tensor model is invalid (a back-lit facet).
    pub validity: Validity,
    /// Largest integrator step, s; `None` for no limit.
    pub max_step_s: Option<f64>,
    /// Most integrator step attempts: a run that needs more ends with an error saying so
    /// (a year about the Sun takes a few dozen).
    pub max_steps: usize,
}

impl HeliocentricConfig {
    /// A run of `duration_s` for a sail of `mass_kg` with the defaults: μ_sun, circular at
    /// 1 AU, rtol 1e-10, one sample a day, [`Validity::Error`], no step limit, 10⁶ attempts.
    pub fn new(mass_kg: f64, duration_s: f64) -> Self {
        HeliocentricConfig {
            mass_kg,
            duration_s,
            mu_m3_s2: MU_SUN_M3_S2,
            initial: None,
            rtol: 1e-10,
            sample_step_s: DAY_S,
            validity: Validity::Error,
            max_step_s: None,
            max_steps: 1_000_000,
        }
    }
}

/// One point of the time series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time since the start, s.
    pub t_s: f64,
    /// Position relative to the Sun, m.
    pub r_m: Vec3,
    /// Velocity, m/s.
    pub v_m_s: Vec3,
    /// Osculating semi-major axis, m (negative once hyperbolic).
    pub a_m: f64,
    /// Osculating eccentricity.
    pub e: f64,
    /// Specific orbital energy v²/2 − μ/r, J/kg.
    pub energy_j_kg: f64,
}

/// The numbers a study compares.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Name of the steering law.
    pub law: String,
    /// Final time, s.
    pub final_t_s: f64,
    /// Final osculating semi-major axis, AU.
    pub final_a_au: f64,
    /// Final eccentricity.
    pub final_e: f64,
    /// Final specific energy, km²/s².
    pub final_energy_km2_s2: f64,
    /// Initial specific energy, km²/s².
    pub initial_energy_km2_s2: f64,
    /// Final distance from the Sun, AU.
    pub final_r_au: f64,
    /// Why the run ended: [`Stop::Completed`], or [`Stop::StepBudget`] when `max_steps` ran
    /// out first (the samples then end at `final_t_s`).
    pub stop: Stop,
    /// Integrator counters.
    pub stats: Stats,
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct HeliocentricRun {
    /// The time series on the output grid.
    pub samples: Vec<Sample>,
    /// The summary.
    pub summary: Summary,
}

/// A finished run with the two inputs its summary repeats, as a caller keeps it (the Python
/// `HeliocentricRun`); its JSON document is [`HeliocentricRecord::to_json`] (see
/// [`crate::state`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HeliocentricRecord {
    /// The run.
    pub run: HeliocentricRun,
    /// The sail mass the run was made with, kg.
    pub mass_kg: f64,
    /// The length of the run as it was asked for, days (the duration is `days` ×
    /// [`DAY_S`]; kept as given, since the product does not always divide back to it).
    pub days: f64,
}

fn sample(t_s: f64, y: &[f64], mu: f64) -> Result<Sample> {
    // a and e are invariants of the state: no element angles are needed for a sample
    let s = OrbitState::from_slice(y)?;
    let energy = s.specific_energy(mu);
    Ok(Sample {
        t_s,
        r_m: s.r_m,
        v_m_s: s.v_m_s,
        a_m: -mu / (2.0 * energy),
        e: s.eccentricity_vector(mu).norm(),
        energy_j_kg: energy,
    })
}

/// Propagates `sail` pointed by `law` about the Sun.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `mass_kg`, `duration_s`, `mu_m3_s2`, `initial`,
/// `rtol`, `sample_step_s` or `max_step_s`; the error of the law or the sail model (stamped
/// with the time) when the run reaches a state where it fails; [`SailError::Numerical`] if
/// the integrator cannot proceed.
pub fn heliocentric_run(
    sail: &Sail,
    law: Arc<dyn SteeringLaw>,
    config: &HeliocentricConfig,
) -> Result<HeliocentricRun> {
    let c = config;
    check::positive("duration_s", c.duration_s, "s")?;
    check::positive("sample_step_s", c.sample_step_s, "s")?;
    let n_samples = (c.duration_s / c.sample_step_s).ceil();
    if n_samples > 1e7 {
        return Err(SailError::invalid(
            "sample_step_s",
            "at most 10⁷ samples over the run",
            c.sample_step_s,
        ));
    }
    let gravity = PointMassGravity::new(c.mu_m3_s2)?;
    let sail_force =
        SailForce::new(sail.clone(), law, c.mass_kg, c.mu_m3_s2)?.with_validity(c.validity);
    let law_name = sail_force.law().name().to_string();
    let s0 = match c.initial {
        Some(s) => {
            check::finite_vec("initial.r_m", &s.r_m)?;
            check::finite_vec("initial.v_m_s", &s.v_m_s)?;
            check::distance("initial.r_m", crate::math::norm_scaled(&s.r_m))?;
            check::speed("initial.v_m_s", crate::math::norm_scaled(&s.v_m_s))?;
            // a parabola has no semi-major axis (the samples report a = −μ/(2E))
            let kinetic = 0.5 * s.v_m_s.norm_squared();
            let energy = s.specific_energy(c.mu_m3_s2);
            if energy.abs() <= crate::orbit::DEGENERATE * (kinetic + c.mu_m3_s2 / s.r_m.norm()) {
                return Err(SailError::invalid(
                    "initial.v_m_s",
                    "a velocity off the escape speed √(2μ/r) (a parabolic state has no semi-major axis)",
                    [s.v_m_s.x, s.v_m_s.y, s.v_m_s.z],
                ));
            }
            s
        }
        None => OrbitState::circular(c.mu_m3_s2, AU_M)?,
    };
    let (r0, v0) = (s0.r_m.norm(), s0.v_m_s.norm());
    let v_scale = if v0 > 0.0 {
        v0
    } else {
        (c.mu_m3_s2 / r0).sqrt()
    };
    let atol = [r0, r0, r0, v_scale, v_scale, v_scale]
        .map(|x| x * c.rtol)
        .to_vec();
    let mut options = IntegratorOptions::new(c.rtol, 0.0).with_atol(atol);
    options.max_step = c.max_step_s;
    options.max_steps = c.max_steps;

    let mut times: Vec<f64> = (0..n_samples as usize)
        .map(|k| k as f64 * c.sample_step_s)
        .filter(|t| *t < c.duration_s)
        .collect();
    times.push(c.duration_s);

    let dynamics = Dynamics::new().with(gravity).with(sail_force);
    let sol = integrate(
        &dynamics,
        0.0,
        &s0.to_array(),
        c.duration_s,
        &options,
        &[],
        &Output::sampled(times),
    )?;
    let samples = sol
        .samples
        .iter()
        .map(|p| sample(p.t, &p.y, c.mu_m3_s2))
        .collect::<Result<Vec<_>>>()?;
    let last = sample(sol.t, &sol.y, c.mu_m3_s2)?;
    let first = samples.first().copied().unwrap_or(last);
    Ok(HeliocentricRun {
        summary: Summary {
            law: law_name,
            final_t_s: sol.t,
            final_a_au: last.a_m / AU_M,
            final_e: last.e,
            final_energy_km2_s2: last.energy_j_kg * 1e-6,
            initial_energy_km2_s2: first.energy_j_kg * 1e-6,
            final_r_au: last.r_m.norm() / AU_M,
            stop: sol.stop,
            stats: sol.stats,
        },
        samples,
    })
}
