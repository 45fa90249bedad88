//! The full LEO run: the ECI Cartesian state under two-body gravity, the plate of
//! [`FlatPlateLeo`] pointed by the mission's law and optionally J2, integrated with DOP853 —
//! in the Cartesian state itself or, with [`FullCoordinates::Equinoctial`], in the modified
//! equinoctial elements under the perturbation alone (the state between segments, the events'
//! functions and the samples stay Cartesian: each is converted from the elements).
//!
//! The run is a sequence of integrations ("segments"), each with an adaptive step:
//! - With [`AttitudeMode::Recomputed`] and [`Switches::Locate`], every zero of the law's
//!   switching functions ([`crate::steering::PlateSteering::switching_value`]) (and with
//!   [`Switches::LocateWithRows`] every crossing of a row altitude of the exponential table)
//!   is a terminal event, located on the dense output by Brent's method; the run restarts there, so no step straddles a jump of the right-hand
//!   side. The restart state is moved past the zero by a first-order step of a few ulps of t
//!   (at most ~1e-6 s) until the switching function has its new sign, so the first stage
//!   of the new segment already sees the new branch. The step is at most a sixth of the
//!   initial period so that no two switches fall in one step.
//!   Each such segment holds the law's branches (and the table's row) of its start
//!   ([`FlatPlateLeo::held_at`], [`FlatPlateLeo::holding`]: for the paper's law the sign of
//!   cos θ, and the seam where the law is on the NDS): its right-hand side is the smooth
//!   continuation of the start's branch, so a trial step that reaches past the next switch
//!   sees no jump, is accepted, and the switch is located on its dense output. Without the
//!   hold an adaptive step halves its way down to every jump (at 700 km, a0 = 0.2 mm/s²: over
//!   10 days 2968 rejected trial steps against 6339 accepted, 32 % of the trials; over 30
//!   days 426 563 evaluations, against 211 732 held, and 183 151 with the dense stages
//!   computed only for the steps that need them).
//!   A segment held off the seam also keeps the law's [`crate::steering::Track`]
//!   ([`FlatPlateLeo::holding`]): the paper's law follows its best point off the seam from one
//!   evaluation to the next by a few Newton iterations instead of searching for it at every
//!   stage, and adds a third switching function
//!   ([`crate::guidance::attitude::fast::paper_law_track_switch`]) that turns negative where
//!   the global search, run once a step for the seam's switching function anyway, finds a
//!   better law than the followed point: a jump between two optima off the seam, located and
//!   restarted at as the others are.
//! - With [`AttitudeMode::Held`], each segment is one hold interval: the law is asked at its
//!   start and its normal is held fixed in t,n,h (the right-hand side is then smooth).
//! - Segments also end every `progress_step_s`, where the progress callback is called; a
//!   segment that runs longer than [`PROGRESS_WALL_S`] of wall time calls it from within too.
//!
//! Two zeros of one switching function inside one step cancel and are missed (a row altitude
//! grazed near perigee or apogee); the error is then that of the adaptive step across a jump,
//! as with [`Switches::Ignore`]. Measured over one year at 700 km, a0 = 0.2 mm/s², no-drag law:
//! at rtol 1e-10 the located run's Δi is 3.7e-5° from a converged run (rtol 1e-13 stepping
//! through), the unlocated one's 1.2e-4°.
//!
//! The table's rows are kinks, not jumps (its density is continuous across them to its 4
//! digits; [`super::LeoAtmosphere::Exponential`]): stepped through by default. One year,
//! against a reference in equinoctial elements at rtol 1e-12 with the rows located, at rtol
//! 1e-10 (at the default [`super::FULL_RTOL`] of 1e-9, stepped through: 1.7e-4° and 0.18 km
//! at 700 km, 4e-5° and 0.079 km at 500 km): at 700 km / 0.2 mm/s² the rows located put Δi
//! 4e-5° and Δa 0.011 km from it, stepped through 2e-5° and 0.078 km (2.33 × 10⁶ evaluations against 1.83 × 10⁶;
//! 57 696 switches against 20 291 when this was first measured); at 500 km / 0.1 mm/s² 8e-5°
//! and 0.031 km, against 6e-5° and 0.028 km. The reference itself, rows stepped through,
//! moves by 1.1e-4° and 0.025 km at 700 km and by 9.4e-4° and 0.25 km at 500 km. (Before the
//! first step after a jump onto a newborn point was cut short, the
//! default stepping through was 2.0e-4° and 0.21 km from it at 700 km and 1.42e-3° and 0.38 km
//! at 500 km.)
//!
//! After a switch where the held law starts following a point off the seam, the first step
//! is an eighth of the last whole one
//! ([`crate::steering::PlateSteering::restart_step_factor`]): the point may have been born
//! at the switch and move as √(t − t0) from it.
//!
//! The impact (|r| − R_E falling to the floor altitude) is a terminal event in every segment.

use super::leo::FlatPlateLeo;
use super::leo_mission::{
    AttitudeMode, FullCoordinates, LeoAtmosphere, LeoMission, Propagation, Switches,
};
use super::leo_results::{summarize, Counters, LeoEnd, LeoRun, LeoSample, SampleAttitude};
use crate::error::Result;
use crate::leo::atmosphere::VALLADO_TABLE;
use crate::orbit::frames::angles_from_unit;
use crate::orbit::gauss::equinoctial_rates;
use crate::orbit::{Equinoctial, Keplerian, OrbitState, Rth};
use crate::propagation::{
    integrate_observed, Crossing, Dynamics, Event, IntegratorOptions, OdeSystem, Output,
    PointMassGravity, Stop,
};
use crate::steering::FixedNormal;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// The longest wall time between two calls of the full run's progress callback while a
/// segment runs: a segment that grinds through many small steps (a law sliding along its own
/// switch, for which the run has no Filippov sliding motion) still reports, and can be
/// interrupted, twice a second.
pub const PROGRESS_WALL_S: f64 = 0.5;

/// Accepted steps between two looks at the clock.
const CLOCK_EVERY_STEPS: u32 = 64;

/// A progress callback: called with the simulated time reached (s); returning `false` stops
/// the run, which then returns what it has, marked [`LeoEnd::Interrupted`].
pub type Progress<'a> = &'a mut dyn FnMut(f64) -> bool;

/// What ends a segment besides its end time.
enum Hit {
    /// The segment reached its end time.
    End,
    /// Impact at the floor.
    Impact,
    /// Switch `k` of the event list (index ≥ 1), crossing as given, with the value of its
    /// function at the located state.
    Switch(usize, Crossing, Option<f64>),
    /// Out of step attempts.
    Budget,
    /// The progress callback, called from within the segment, said stop.
    Interrupted,
}

impl LeoMission {
    /// Runs the mission in its [`LeoMission::propagation`] mode ([`run_full`] or
    /// [`super::averaged::run_averaged`]), calling `progress` every `progress_step_s` of
    /// simulated time (and in the full run at least every [`PROGRESS_WALL_S`] of wall time).
    ///
    /// # Errors
    /// As [`run_full`] or [`super::averaged::run_averaged`].
    pub fn run(&self, progress: Option<Progress<'_>>) -> Result<LeoRun> {
        match self.propagation {
            Propagation::Full => run_full(self, progress),
            Propagation::Averaged => super::averaged::run_averaged(self, progress),
        }
    }
}

/// Runs `mission` in the full Cartesian mode (whatever its `propagation` field says), calling
/// `progress` every `progress_step_s` of simulated time and, within a segment that runs
/// longer, every [`PROGRESS_WALL_S`] of wall time; returning `false` ends the run
/// ([`LeoEnd::Interrupted`]) with what it has.
///
/// # Errors
/// As [`LeoMission::validate`] before anything runs; the error of the law or of a force model
/// (stamped with the time) where it fails; [`crate::SailError::Numerical`] if the integrator cannot
/// proceed.
pub fn run_full(mission: &LeoMission, mut progress: Option<Progress<'_>>) -> Result<LeoRun> {
    mission.validate()?;
    let m = mission;
    let model = Arc::new(m.force_model(m.law.clone())?);
    let gravity = PointMassGravity::new(m.mu_m3_s2)?;
    let j2 = m.j2_model()?;
    let s0 = m.initial_state()?;
    let el0 = m.initial_elements()?;
    let (r0, v0) = (s0.r_m.norm(), s0.v_m_s.norm());
    let coords = match m.coordinates {
        FullCoordinates::Cartesian => Coords::Cartesian,
        FullCoordinates::Equinoctial => Coords::Equinoctial(m.mu_m3_s2),
    };
    let atol = match coords {
        Coords::Cartesian => [r0, r0, r0, v0, v0, v0].map(|x| x * m.rtol).to_vec(),
        Coords::Equinoctial(_) => {
            let p0 = Equinoctial::from_state(&s0, m.mu_m3_s2)?.p_m;
            [p0, 1.0, 1.0, 1.0, 1.0, 1.0].map(|x| x * m.rtol).to_vec()
        }
    };
    let period = std::f64::consts::TAU * (el0.a_m.powi(3) / m.mu_m3_s2).sqrt();
    let mut options = IntegratorOptions::new(m.rtol, 0.0)
        .with_atol(atol)
        .with_max_step(period / 6.0);
    let times = m.sample_times();

    let impact = |c: Coords| {
        c.radius_crossing("impact", m.earth_radius_m + m.floor_altitude_m)
            .direction(Crossing::Falling)
            .terminal()
    };
    let locate = m.attitude == AttitudeMode::Recomputed && m.switches != Switches::Ignore;
    // the events in Cartesian coordinates (for the restart past a switch) and in the
    // integrated ones (the same list, index for index)
    let mut located_cartesian = vec![impact(Coords::Cartesian)];
    let mut located = vec![impact(coords)];
    if locate {
        located_cartesian.extend(switch_events(&model, m, Coords::Cartesian));
        located.extend(switch_events(&model, m, coords));
    }
    // A switching function that stays at zero (cos θ on an exactly equatorial orbit, a
    // circular orbit on a table row) or keeps changing sign a hair apart (the seam's, where
    // it jumps at its zero) would be located again and again: after CHATTER_LIMIT switches
    // each within CHATTER_FRACTION of an orbit of the one before, that function is stepped
    // through (as `Switches::Ignore` does, the law not held) for one initial period, the
    // others still located ([`ChatterGuard`]; before, every switch was stepped through for
    // the rest of the progress segment, a day).
    // The events of a calm segment: those of `located` not muted, and their indices there.
    let calm_events = |muted: &[bool]| {
        let (mut ev, mut evc, mut at) = (
            vec![impact(coords)],
            vec![impact(Coords::Cartesian)],
            vec![0],
        );
        let both = switch_events(&model, m, coords)
            .into_iter()
            .zip(switch_events(&model, m, Coords::Cartesian));
        for (j, (e, ec)) in both.enumerate() {
            if !muted.get(j + 1).copied().unwrap_or(false) {
                ev.push(e);
                evc.push(ec);
                at.push(j + 1);
            }
        }
        (ev, evc, at)
    };
    // (one more for the function a held segment adds: [`switch_events`])
    let mut guard = ChatterGuard::new(located.len() + 1, period);
    let (mut stepped, mut stepped_cartesian, mut stepped_at) = calm_events(guard.muted());

    let (mut t, mut y) = (0.0, s0.to_array());
    let mut samples = Vec::with_capacity(times.len());
    let mut next = 0;
    let mut counters = Counters::default();
    // the branches held by the segment before, when it ended at a switch
    let mut held_before: Option<crate::steering::Branches> = None;
    let mut attempts_left = m.max_steps;
    let mut last_progress = 0.0;
    let mut last_wall = Instant::now();
    let wall = Duration::from_secs_f64(PROGRESS_WALL_S);
    let end = loop {
        let (seg_model, seg_end) = match m.attitude {
            // with the switches located, the segment holds the law's branches and the table's
            // row of its start: the right-hand side stays smooth up to (and past) the first
            // switch, which ends the segment, so no trial step straddles a jump
            AttitudeMode::Recomputed if locate && !guard.is_calm(t) => {
                let mut held = model.held_at(t, &OrbitState::from_slice(&y)?)?;
                if m.switches != Switches::LocateWithRows {
                    held.piece = None;
                }
                (
                    Arc::new(model.holding(held)),
                    (t + m.progress_step_s).min(m.duration_s),
                )
            }
            AttitudeMode::Recomputed => (
                model.clone(),
                (t + m.progress_step_s).min(m.duration_s).min(if locate {
                    guard.until
                } else {
                    f64::INFINITY
                }),
            ),
            AttitudeMode::Held { interval_s } => {
                let n = model.evaluate(t, &OrbitState::from_slice(&y)?)?.normal_tnh;
                let held = m.force_model(Arc::new(FixedNormal::new(n)?))?;
                (Arc::new(held), (t + interval_s).min(m.duration_s))
            }
        };
        let seg_end = if seg_end > t { seg_end } else { m.duration_s };
        // a law whose path may start from a singularity at the switch starts with a
        // shorter step ([`PlateSteering::restart_step_factor`])
        if let Some(before) = held_before.take() {
            let factor = m
                .law
                .restart_step_factor(&before, &seg_model.held().branches);
            if factor > 0.0 && factor < 1.0 {
                options.initial_step = options.initial_step.map(|h| h * factor);
            }
        }
        let mut dynamics = Dynamics::new().with(gravity);
        let mut perturbation = Dynamics::new();
        if let Some(j) = j2 {
            dynamics = dynamics.with(j);
            perturbation = perturbation.with(j);
        }
        dynamics.push(seg_model.clone());
        perturbation.push(seg_model.clone());
        let first = next;
        while next < times.len() && times[next] <= seg_end {
            next += 1;
        }
        options.max_steps = attempts_left;
        let output = Output {
            sample_times: times[first..next].to_vec(),
            keep_steps: false,
            keep_dense: false,
        };
        let seg_calm = guard.is_calm(t);
        if locate && !seg_calm {
            // the held segment's own functions (those watching its law's track)
            located = vec![impact(coords)];
            located.extend(switch_events(&seg_model, m, coords));
            located_cartesian = vec![impact(Coords::Cartesian)];
            located_cartesian.extend(switch_events(&seg_model, m, Coords::Cartesian));
        }
        let (events, cartesian) = if seg_calm {
            (&stepped, &stepped_cartesian)
        } else {
            (&located, &located_cartesian)
        };
        // between the segment's ends, the progress callback every PROGRESS_WALL_S of wall time
        let mut steps_seen = 0u32;
        let mut observer = |ts: f64, _: &[f64]| -> bool {
            steps_seen = steps_seen.wrapping_add(1);
            if !steps_seen.is_multiple_of(CLOCK_EVERY_STEPS) || last_wall.elapsed() < wall {
                return true;
            }
            last_wall = Instant::now();
            progress.as_mut().is_none_or(|cb| cb(ts))
        };
        let sol = match coords {
            Coords::Cartesian => integrate_observed(
                &dynamics,
                t,
                &y,
                seg_end,
                &options,
                events,
                &output,
                &mut observer,
            )?,
            Coords::Equinoctial(mu) => {
                let system = EquinoctialSystem {
                    perturbation: &perturbation,
                    mu,
                };
                let e = Equinoctial::from_state(&OrbitState::from_slice(&y)?, mu)?;
                let y_el = [e.p_m, e.f, e.g, e.h, e.k, e.l_rad];
                let mut sol = integrate_observed(
                    &system,
                    t,
                    &y_el,
                    seg_end,
                    &options,
                    events,
                    &output,
                    &mut observer,
                )?;
                for p in &mut sol.samples {
                    p.y = coords.cartesian(&p.y)?.to_vec();
                }
                sol.y = coords.cartesian(&sol.y)?.to_vec();
                sol
            }
        };
        // the next segment starts with the last whole step of this one
        if let Some(h) = sol.last_whole_step {
            options.initial_step = Some(h);
        }
        counters.evaluations += sol.stats.evaluations;
        counters.steps += sol.stats.accepted;
        counters.rejected_steps += sol.stats.rejected;
        attempts_left = attempts_left.saturating_sub(sol.stats.accepted + sol.stats.rejected);
        for p in &sol.samples {
            samples.push(sample(&seg_model, m, p.t, &p.y)?);
        }
        next = first + sol.samples.len();
        t = sol.t;
        y.copy_from_slice(&sol.y);
        let hit = match sol.stop {
            Stop::Completed => Hit::End,
            Stop::Observer => Hit::Interrupted,
            Stop::StepBudget => Hit::Budget,
            Stop::Event(0) => Hit::Impact,
            Stop::Event(k) => {
                let (crossing, g) = sol
                    .events
                    .last()
                    .map_or((Crossing::Either, None), |h| (h.crossing, Some(h.g)));
                Hit::Switch(k, crossing, g)
            }
        };
        match hit {
            Hit::Interrupted => break LeoEnd::Interrupted,
            Hit::Impact => break LeoEnd::Impact,
            Hit::Budget => break LeoEnd::StepBudget,
            Hit::End if t >= m.duration_s => break LeoEnd::Completed,
            Hit::End => {}
            Hit::Switch(k, crossing, g) => {
                counters.switches += 1;
                held_before = Some(seg_model.held().branches);
                let at = t;
                (t, y) = nudge(
                    &dynamics,
                    [&cartesian[k], &events[k]],
                    coords,
                    (crossing, g),
                    t,
                    &y,
                )?;
                // the chattering function (its index in `located`) muted for a period
                let in_located = if seg_calm { stepped_at[k] } else { k };
                if guard.record(at, in_located, seg_calm, m.duration_s) {
                    (stepped, stepped_cartesian, stepped_at) = calm_events(guard.muted());
                }
                while next < times.len() && times[next] <= t {
                    samples.push(sample(&seg_model, m, times[next], &y)?);
                    next += 1;
                }
            }
        }
        if let Some(cb) = progress.as_mut() {
            if t - last_progress >= m.progress_step_s || t >= m.duration_s {
                last_progress = t;
                last_wall = Instant::now();
                if !cb(t) {
                    break LeoEnd::Interrupted;
                }
            }
        }
    };
    if let Some(cb) = progress.as_mut() {
        if end != LeoEnd::Interrupted && t > last_progress {
            cb(t);
        }
    }
    let final_state = OrbitState::from_slice(&y)?;
    let final_el = Keplerian::from_state(&final_state, m.mu_m3_s2)?;
    Ok(LeoRun {
        summary: summarize(
            m.law.name(),
            end,
            t,
            el0,
            final_el,
            m.earth_radius_m,
            &samples,
            counters,
        ),
        samples,
        final_state,
    })
}

/// Switches located one after another within this fraction of an initial period count as
/// chatter.
const CHATTER_FRACTION: f64 = 1e-3;

/// Chattering switches (beyond the first) that mute their function.
const CHATTER_LIMIT: usize = 3;

/// The guard of [`run_full`] against a switching function located again and again a hair
/// apart: after [`CHATTER_LIMIT`] switches, each within [`CHATTER_FRACTION`] of a period of
/// the one before, the last one's function is muted (stepped through) for one period.
#[derive(Debug, Clone)]
struct ChatterGuard {
    count: usize,
    last_t: f64,
    /// The end of the calm (muted) interval, s.
    until: f64,
    muted: Vec<bool>,
    window_s: f64,
    calm_s: f64,
}

impl ChatterGuard {
    /// The guard of `events` located events for an orbit of `period_s`.
    fn new(events: usize, period_s: f64) -> Self {
        ChatterGuard {
            count: 0,
            last_t: f64::NEG_INFINITY,
            until: f64::NEG_INFINITY,
            muted: vec![false; events],
            window_s: CHATTER_FRACTION * period_s,
            calm_s: period_s,
        }
    }

    /// Whether a segment starting at `t` is calm (some function muted).
    fn is_calm(&self, t: f64) -> bool {
        t < self.until
    }

    /// Which located events are muted in a calm segment.
    fn muted(&self) -> &[bool] {
        &self.muted
    }

    /// Records a switch of located event `index` at `t` in a segment that was calm or not;
    /// `true` when it mutes `index` from `t` for a period (to `end_s` at most), with the
    /// functions muted before if the segment was calm, alone otherwise.
    fn record(&mut self, t: f64, index: usize, was_calm: bool, end_s: f64) -> bool {
        self.count = if t - self.last_t < self.window_s {
            self.count + 1
        } else {
            0
        };
        self.last_t = t;
        if self.count < CHATTER_LIMIT || index >= self.muted.len() {
            return false;
        }
        if !was_calm {
            self.muted.iter_mut().for_each(|x| *x = false);
        }
        self.muted[index] = true;
        self.until = (t + self.calm_s).min(end_s);
        self.count = 0;
        true
    }
}

/// How closely (s) a switch of the law is located. The segment's held law continues past the
/// zero smoothly, so a switch located δt late integrates the old branch for δt: a velocity
/// error below |Δa|·δt for a jump Δa of the acceleration, at most about twice the plate's
/// face-on acceleration (for the study's plate at 0.2 mm/s²: 2.7e-4 m/s² at 700 km, 1.5e-3 at
/// 500 km, 4.6e-2 at 300 km, so 5e-8 to 9e-6 m/s a switch at 1e-4 s). Measured over the
/// nine Table 1 years, 1e-4 s instead of machine precision moved Δi by ≤ 4.1e-6° and Δa by
/// ≤ 2.6 m, and Brent's method needs fewer iterations (the switching functions of the
/// paper's law are global searches).
pub const SWITCH_TOLERANCE_S: f64 = 1e-4;

/// The terminal events of the law's switching functions and, for the exponential table with
/// [`Switches::LocateWithRows`], of its row altitudes.
fn switch_events(model: &Arc<FlatPlateLeo>, m: &LeoMission, coords: Coords) -> Vec<Event> {
    let law_event = |k: usize| {
        let model = model.clone();
        Event::new(format!("switch {k}"), move |t, y| {
            let value = coords
                .cartesian(y)
                .and_then(|y| OrbitState::from_slice(&y))
                .and_then(|s| model.switching_value(k, t, &s));
            value.unwrap_or(f64::NAN)
        })
        .terminal()
        .tolerance(SWITCH_TOLERANCE_S)
    };
    // the law's own functions, the table's rows, then those a held segment adds (so that
    // the indices of the first two groups are those of every segment)
    let (own, held) = (m.law.switching_count(), model.switching_count());
    let mut events: Vec<Event> = (0..own).map(law_event).collect();
    if matches!(m.atmosphere, LeoAtmosphere::Exponential) && m.switches == Switches::LocateWithRows
    {
        for row in VALLADO_TABLE.iter().skip(1) {
            let radius = m.earth_radius_m + row.0 * 1e3;
            let name = format!("table row {} km", row.0);
            events.push(coords.radius_crossing(name, radius).terminal());
        }
    }
    events.extend((own..held).map(law_event));
    events
}

/// The coordinates of the integration (with μ for the elements).
#[derive(Debug, Clone, Copy)]
enum Coords {
    Cartesian,
    Equinoctial(f64),
}

impl Coords {
    /// The ECI state [r, v] of `y`.
    fn cartesian(self, y: &[f64]) -> Result<[f64; 6]> {
        match self {
            Coords::Cartesian => OrbitState::from_slice(y).map(|s| s.to_array()),
            Coords::Equinoctial(mu) => {
                let [p_m, f, g, h, k, l_rad] = <[f64; 6]>::try_from(y).map_err(|_| {
                    crate::SailError::invalid("y", "six equinoctial elements", y.len())
                })?;
                let e = Equinoctial {
                    p_m,
                    f,
                    g,
                    h,
                    k,
                    l_rad,
                };
                Ok(e.to_state(mu)?.to_array())
            }
        }
    }

    /// |r| − `radius_m` (non-terminal, both directions).
    /// `y` (an ECI state [r, v]) in these coordinates, as a segment starts from it.
    fn integrated(self, y: &[f64; 6]) -> Result<Vec<f64>> {
        match self {
            Coords::Cartesian => Ok(y.to_vec()),
            Coords::Equinoctial(mu) => {
                let e = Equinoctial::from_state(&OrbitState::from_slice(y)?, mu)?;
                Ok(vec![e.p_m, e.f, e.g, e.h, e.k, e.l_rad])
            }
        }
    }

    fn radius_crossing(self, name: impl Into<String>, radius_m: f64) -> Event {
        Event::new(name, move |_, y| match self.cartesian(y) {
            Ok([x, y, z, ..]) => (x * x + y * y + z * z).sqrt() - radius_m,
            Err(_) => f64::NAN,
        })
    }
}

/// The modified equinoctial elements [p, f, g, h, k, L] under `perturbation` (everything but
/// the central term) about `mu`.
struct EquinoctialSystem<'a> {
    perturbation: &'a Dynamics,
    mu: f64,
}

impl OdeSystem for EquinoctialSystem<'_> {
    fn dim(&self) -> usize {
        6
    }

    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<()> {
        let e = Equinoctial {
            p_m: y[0],
            f: y[1],
            g: y[2],
            h: y[3],
            k: y[4],
            l_rad: y[5],
        };
        let s = e.to_state(self.mu)?;
        let a = self.perturbation.acceleration(t, &s)?;
        let a_rth = Rth::from_state(&s)?.vector_from_inertial(&a);
        let r = equinoctial_rates(&e, self.mu, &a_rth)?;
        dydt.copy_from_slice(&[r.p, r.f, r.g, r.h, r.k, r.l]);
        Ok(())
    }
}

/// The state a hair after the zero of `event` at (t, y): first-order steps of growing length
/// (from a few ulps of t up to ~1e-6 s) until the event function has the sign it crosses to.
/// The error of the step, O(dt²·|a|), is far below any tolerance.
fn nudge(
    dynamics: &Dynamics,
    [event, integrated]: [&Event; 2],
    coords: Coords,
    (crossing, located): (Crossing, Option<f64>),
    t: f64,
    y: &[f64],
) -> Result<(f64, [f64; 6])> {
    use crate::propagation::OdeSystem;
    let arrived = |g: f64| match crossing {
        Crossing::Rising => g > 0.0,
        Crossing::Falling => g < 0.0,
        Crossing::Either => g != 0.0,
    };
    let mut out = [0.0; 6];
    out.copy_from_slice(y);
    // the zero is located at the end of its final bracket past it: in Cartesian coordinates
    // (the located state itself) the function's value there already tells
    if matches!(coords, Coords::Cartesian) && located.is_some_and(arrived) {
        return Ok((t, out));
    }
    // past the zero in the Cartesian state and in the integrated coordinates it restarts in
    // (their rounding differs: the next segment would find the zero again at once)
    let past = |t: f64, y: &[f64; 6]| -> Result<bool> {
        Ok(arrived(event.value(t, y)?) && arrived(integrated.value(t, &coords.integrated(y)?)?))
    };
    if past(t, &out)? {
        return Ok((t, out));
    }
    let mut f = [0.0; 6];
    dynamics.rhs(t, y, &mut f)?;
    let mut dt = 4.0 * f64::EPSILON * t.abs().max(1.0);
    while dt < 1e-6 {
        let t1 = t + dt;
        let mut y1 = [0.0; 6];
        for i in 0..6 {
            y1[i] = y[i] + dt * f[i];
        }
        if past(t1, &y1)? {
            return Ok((t1, y1));
        }
        dt *= 2.0;
    }
    // a zero that does not clear (a tangency): restart from it as it is
    Ok((t, out))
}

/// The sample at (t, y) under the segment's force model.
fn sample(model: &FlatPlateLeo, m: &LeoMission, t: f64, y: &[f64]) -> Result<LeoSample> {
    let s = OrbitState::from_slice(y)?;
    let el = Keplerian::from_state(&s, m.mu_m3_s2)?;
    let ev = model.evaluate(t, &s)?;
    let (alpha, beta) = angles_from_unit(&ev.normal_tnh)?;
    let region = m.law.region(&ev.context)?;
    Ok(LeoSample::of(
        t,
        &el,
        m.earth_radius_m,
        Some(SampleAttitude {
            normal_alpha_rad: alpha,
            normal_beta_rad: beta,
            acceleration_tnh: ev.total_tnh(),
            region,
        }),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chattering_function_alone_is_muted_for_one_period() {
        let period = 6000.0;
        let mut g = ChatterGuard::new(4, period);
        // event 2 located at 0, 1, 2, 3 s (each within 6 s of the one before): muted at the
        // fourth, alone, for one period
        for (i, t) in [0.0, 1.0, 2.0].into_iter().enumerate() {
            assert!(!g.record(t, 2, false, 1e9), "switch {i}");
        }
        assert!(g.record(3.0, 2, false, 1e9));
        assert_eq!(g.muted(), &[false, false, true, false]);
        assert!(g.is_calm(3.0 + period - 1.0));
        assert!(!g.is_calm(3.0 + period + 1.0));
        // switches far apart do not mute
        let mut h = ChatterGuard::new(4, period);
        for k in 0..10 {
            assert!(!h.record(100.0 * k as f64, 1, false, 1e9));
        }
        // another function chattering inside the calm interval is muted with it; after the
        // interval a new chatter mutes its function alone
        for t in [10.0, 11.0, 12.0] {
            assert!(!g.record(t, 1, true, 1e9));
        }
        assert!(g.record(13.0, 1, true, 1e9));
        assert_eq!(g.muted(), &[false, true, true, false]);
        let later = 13.0 + 2.0 * period;
        assert!(!g.is_calm(later));
        for t in [later, later + 1.0, later + 2.0] {
            assert!(!g.record(t, 3, false, 1e9));
        }
        assert!(g.record(later + 3.0, 3, false, later + 100.0));
        assert_eq!(g.muted(), &[false, false, false, true]);
        // the calm interval ends with the run
        assert!(g.is_calm(later + 99.0) && !g.is_calm(later + 100.0));
    }
}
