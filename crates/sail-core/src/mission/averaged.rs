//! The orbit-averaged LEO run: the Gauss rates of the equinoctial elements (p, f, g, h, k)
//! under the mission's law, averaged over one revolution with the Sun and the elements frozen,
//! integrated with DOP853 in steps of many revolutions.
//!
//! The average of a rate ẋ over a revolution is (1/T)∫ẋ dt = (1/2π)∫₀^{2π} ẋ (1 − e cos E) dE
//! in the eccentric anomaly E. The interval is cut into [`Quadrature::panels`] equal panels
//! (starting at perigee, E = 0); on each panel the law's switching functions
//! ([`crate::steering::PlateSteering::switching_value`]) are evaluated at the ends and every
//! sign change is located by Brent's method; each sub-interval between cuts then gets a
//! Gauss–Legendre rule of [`Quadrature::nodes`] nodes, so the integrand is smooth on every
//! sub-interval (for the inclination law: cos θ = 0, θ = ±π/2). For a circular equatorial
//! orbit, where the switching function of [`crate::steering::InclinationOptimum`] vanishes and
//! the law measures θ from +x, the panels with an even count start at θ = 0 and cut at
//! θ = ±π/2 anyway. The rows of the exponential table are cut too (where r = R_E + h0).
//! The switching functions are read again at every node: a sign change between two nodes is
//! a pair of zeros inside one panel (a switch there and back, which the samples at the panel
//! ends cannot see; over Table 1's nine years 0.8 to 16 % of the averages had one, at 700 km,
//! 0.3 mm/s² 41 of 250), located by Brent's method between those nodes and cut too. So are
//! the law's kink functions ([`crate::steering::PlateSteering::kink_value`]: where its normal,
//! continuous, changes the law of its motion, for the paper's law where it moves from the
//! boundary a_t = 0 into the interior), read at the nodes only: between two cuts the law is
//! on one side of the seam, where its kinks are continuous sign changes. Cut there, the
//! 8 × 8 rule matches a 64 × 24 one over a year of Table 1's states to 1.5e-5 to 5.8e-5 of
//! the largest element rate instead of 3.5e-4 to 7.1e-4 (at 500 km / 0.3 mm/s², 2.9e-4
//! instead of 2.7e-4),
//! and the nine averaged years take 10 % fewer instructions (smoother rates: fewer steps).
//! Jumps the law does not expose, and the edges of an Earth shadow, are integrated across,
//! at the cost of accuracy.
//!
//! The mean elements start equal to the initial osculating ones; the summary's gains are final
//! mean minus initial osculating elements. Impact is the mean perigee altitude reaching the
//! floor, or [`AVERAGED_MIN_PERIGEE_ALTITUDE_M`] if higher. J2 is averaged like the plate's
//! acceleration.

use super::leo::{FlatPlateLeo, J2Gravity};
use super::leo_mission::{LeoAtmosphere, LeoMission};
use super::leo_results::{summarize, Counters, LeoEnd, LeoRun, LeoSample};
use super::leo_run::{run_full, Progress};
use crate::error::{Result, SailError};
use crate::leo::atmosphere::VALLADO_TABLE;
use crate::orbit::gauss::equinoctial_rates;
use crate::orbit::{Equinoctial, OrbitState, Rth};
use crate::propagation::events::brent;
use crate::propagation::{
    integrate_observed, Crossing, Event, ForceModel, IntegratorOptions, OdeSystem, Output, Stop,
};
use crate::steering::{LeoContext, PlateSteering};
use gauss_quad::legendre::GaussLegendre;
use std::f64::consts::TAU;
use std::num::NonZeroUsize;

/// Shortest simulated time between two calls of the averaged run's progress callback, s. The
/// run is one integration: the callback is called after the first accepted step past each
/// mark, and does not bound the step.
pub const MIN_AVERAGED_SEGMENT_S: f64 = 86_400.0;

/// The first step of the averaged integration, s. Hairer's estimate, made for a time scale of
/// order one, gives about a second for these rates, which change over days: the step then
/// grew by at most 6× a step, and at 700 km, 0.2 mm/s² took 8 steps to reach a day. From a
/// day, Table 1's nine averaged years take 5388 evaluations instead of 6021 (700 km /
/// 0.2 mm/s²: 688 instead of 830), the gains moving by at most 4.5e-4° and 0.39 km, inside
/// the tolerance's own error ([`super::AVERAGED_RTOL`]).
pub const AVERAGED_FIRST_STEP_S: f64 = 86_400.0;

/// The lowest mean perigee altitude of the averaged run, m: below 100 km a revolution loses
/// much of its energy to drag near perigee and the averaging over a frozen revolution no longer
/// holds, so the averaged run ends there as an impact (or at the mission's floor if higher).
pub const AVERAGED_MIN_PERIGEE_ALTITUDE_M: f64 = 100e3;

/// Width of the bracket (rad of E) at which the search of a switching function's zero
/// stops. A cut misplaced by δ changes the average of a jump J by at most δ·J/2π (1.6e-10 J);
/// most of the law's switches are jumps of its seam function, on which Brent's method
/// bisects, 13 bisections fewer than at 1e-13.
const CUT_TOLERANCE_RAD: f64 = 1e-9;

/// The quadrature over a revolution.
#[derive(Debug, Clone)]
pub struct Quadrature {
    panels: usize,
    nodes: Vec<(f64, f64)>,
    radii_m: Vec<f64>,
}

impl Quadrature {
    /// `panels` equal panels in E, `nodes` Gauss–Legendre nodes per sub-interval.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `panels` or `nodes` outside 1..=256.
    pub fn new(panels: usize, nodes: usize) -> Result<Self> {
        for (name, n) in [("panels", panels), ("nodes", nodes)] {
            if !(1..=256).contains(&n) {
                return Err(SailError::invalid(name, "1 to 256", n));
            }
        }
        let rule = GaussLegendre::new(NonZeroUsize::new(nodes).unwrap_or(NonZeroUsize::MIN));
        Ok(Quadrature {
            panels,
            nodes: rule.as_node_weight_pairs().to_vec(),
            radii_m: Vec::new(),
        })
    }

    /// The same rule also cut where the orbit crosses the radii `radii_m` (m): r = a(1 − e cos E)
    /// gives cos E = (1 − r/a)/e. [`run_averaged`] passes the row altitudes of the exponential
    /// table, where the slope of its density changes (a kink, which a rule across it resolves
    /// only to second order).
    pub fn with_radius_cuts(mut self, radii_m: Vec<f64>) -> Self {
        self.radii_m = radii_m;
        self
    }

    /// The panels.
    pub fn panels(&self) -> usize {
        self.panels
    }

    /// The nodes per sub-interval.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }
}

impl Default for Quadrature {
    /// 8 panels of 8 nodes.
    fn default() -> Self {
        Quadrature::new(8, 8).unwrap_or_else(|_| unreachable!("8 and 8 are in range"))
    }
}

/// The averaged rates of (p, f, g, h, k) (m/s and 1/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AveragedRates {
    /// ⟨dp/dt⟩, m/s.
    pub p: f64,
    /// ⟨df/dt⟩, 1/s.
    pub f: f64,
    /// ⟨dg/dt⟩, 1/s.
    pub g: f64,
    /// ⟨dh/dt⟩, 1/s.
    pub h: f64,
    /// ⟨dk/dt⟩, 1/s.
    pub k: f64,
    /// Cuts found from the switching and kink functions (the radius cuts not counted).
    pub cuts: usize,
}

/// The frozen orbit of one average.
struct Frozen {
    el: Equinoctial,
    e: f64,
    varpi: f64,
    mu: f64,
}

impl Frozen {
    /// The elements at eccentric anomaly `ecc` (true longitude from it).
    fn at(&self, ecc: f64) -> Equinoctial {
        let e = self.e;
        let nu = 2.0
            * ((1.0 + e).sqrt() * (0.5 * ecc).sin()).atan2((1.0 - e).sqrt() * (0.5 * ecc).cos());
        Equinoctial {
            l_rad: self.varpi + nu,
            ..self.el
        }
    }

    fn state(&self, ecc: f64) -> Result<OrbitState> {
        self.at(ecc).to_state(self.mu)
    }
}

/// The rates of the equinoctial elements `el` (its `l_rad` is ignored) averaged over one
/// revolution at time `t_s` under `model` (and `j2`), about a body of parameter `mu_m3_s2`.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `p_m` (not > 0), `f, g` (not an ellipse) or the
/// error of the model or of the law at a node.
pub fn averaged_rates(
    model: &FlatPlateLeo,
    j2: Option<&J2Gravity>,
    mu_m3_s2: f64,
    t_s: f64,
    el: &Equinoctial,
    quad: &Quadrature,
) -> Result<AveragedRates> {
    let e = el.f.hypot(el.g);
    if e.is_nan() || e >= 1.0 {
        return Err(SailError::invalid("f, g", "an ellipse (e < 1)", e));
    }
    let orbit = Frozen {
        el: *el,
        e,
        varpi: el.g.atan2(el.f),
        mu: mu_m3_s2,
    };
    let mut cuts = cuts(model, t_s, &orbit, quad.panels)?;
    let n_switch = cuts.len() - quad.panels - 1;
    let a = el.p_m / (1.0 - e * e);
    for r in &quad.radii_m {
        let c = (1.0 - r / a) / e;
        if c.abs() < 1.0 {
            let ecc = c.acos();
            cuts.extend([ecc, TAU - ecc]);
        }
    }
    cuts.sort_by(f64::total_cmp);
    let rule = Rule {
        model,
        j2,
        mu: mu_m3_s2,
        t_s,
        orbit: &orbit,
        nodes: &quad.nodes,
    };
    let mut found = 0;
    let sum = rule.over(&cuts, 0, &mut found)?;
    let [p, f, g, h, k] = sum.map(|x| x / TAU);
    Ok(AveragedRates {
        p,
        f,
        g,
        h,
        k,
        cuts: n_switch + found,
    })
}

/// How many times [`Rule::piece`] cuts a sub-interval again at zeros its nodes reveal.
const MAX_RECUTS: usize = 2;

/// The switching functions [`Rule::piece`] reads at its nodes: the first four (the laws here
/// have at most two; [`crate::steering::Branches`] holds four).
const READ_AT_NODES: usize = 4;

/// How many functions the quadrature cuts at the zeros of: the law's switching functions
/// (where its normal jumps), then its kink functions (where the normal's derivative jumps).
fn cut_count(law: &dyn PlateSteering) -> usize {
    law.switching_count() + law.kink_count()
}

/// Function `k` of [`cut_count`] at `ctx`.
fn cut_value(law: &dyn PlateSteering, k: usize, ctx: &LeoContext) -> Result<f64> {
    let switches = law.switching_count();
    if k < switches {
        law.switching_value(k, ctx)
    } else {
        law.kink_value(k - switches, ctx)
    }
}

/// Function `k` of [`cut_count`] of `model`'s law at eccentric anomaly `ecc` of the frozen
/// orbit.
fn switch_at(model: &FlatPlateLeo, t: f64, orbit: &Frozen, k: usize, ecc: f64) -> Result<f64> {
    let ctx = model.context(t, &orbit.state(ecc)?)?;
    cut_value(model.law(), k, &ctx)
}

/// The Gauss–Legendre rule of one average.
struct Rule<'a> {
    model: &'a FlatPlateLeo,
    j2: Option<&'a J2Gravity>,
    mu: f64,
    t_s: f64,
    orbit: &'a Frozen,
    nodes: &'a [(f64, f64)],
}

impl Rule<'_> {
    /// [`Rule::piece`] summed over the sub-intervals between consecutive `ends` (sorted).
    fn over(&self, ends: &[f64], depth: usize, found: &mut usize) -> Result<[f64; 5]> {
        let mut total = [0.0; 5];
        for w in ends.windows(2) {
            if w[1] > w[0] {
                let part = self.piece(w[0], w[1], depth, found)?;
                for (acc, x) in total.iter_mut().zip(part) {
                    *acc += x;
                }
            }
        }
        Ok(total)
    }

    /// ∫ẋ(1 − e cos E) dE over [a, b] for the five rates. The law's switching functions are
    /// read at every node (from the context the node's acceleration was computed with): where
    /// one changes sign between two nodes, a pair of zeros fell between two samples of
    /// [`cuts`] (a switch there and back within one panel, which a sample at each panel end
    /// cannot see); the zero is located by Brent's method between those nodes and the
    /// sub-interval is cut there and integrated again, up to [`MAX_RECUTS`] deep. `found`
    /// counts the zeros so located.
    fn piece(&self, a: f64, b: f64, depth: usize, found: &mut usize) -> Result<[f64; 5]> {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let law = self.model.law();
        let n_switch = cut_count(law).min(READ_AT_NODES);
        let mut sum = [0.0; 5];
        // per node: its E and the switching functions' values
        let mut seen: Vec<(f64, [f64; READ_AT_NODES])> = Vec::with_capacity(self.nodes.len());
        for &(x, wt) in self.nodes {
            let ecc = mid + half * x;
            let local = self.orbit.at(ecc);
            let s = local.to_state(self.mu)?;
            let ev = self.model.evaluate(self.t_s, &s)?;
            let mut acc = ev.total_inertial();
            if let Some(j) = self.j2 {
                acc += j.acceleration(self.t_s, &s)?;
            }
            let a_rth = Rth::from_state(&s)?.vector_from_inertial(&acc);
            let r = equinoctial_rates(&local, self.mu, &a_rth)?;
            let weight = wt * half * (1.0 - self.orbit.e * ecc.cos());
            for (acc_k, rate) in sum.iter_mut().zip([r.p, r.f, r.g, r.h, r.k]) {
                *acc_k += weight * rate;
            }
            if depth < MAX_RECUTS {
                let mut g = [0.0; READ_AT_NODES];
                for (k, gk) in g.iter_mut().enumerate().take(n_switch) {
                    *gk = cut_value(law, k, &ev.context)?;
                }
                seen.push((ecc, g));
            }
        }
        let switches = law.switching_count().min(n_switch);
        let mut extra = Vec::new();
        for pair in seen.windows(2) {
            let ((e0, g0), (e1, g1)) = (pair[0], pair[1]);
            let changes = |k: usize| (g0[k] < 0.0 && g1[k] > 0.0) || (g0[k] > 0.0 && g1[k] < 0.0);
            // where the law switches between two nodes, a kink function's sign change there
            // is (as a rule) that jump: the kinks are sought again in the pieces, one level on
            let last = if (0..switches).any(changes) {
                switches
            } else {
                n_switch
            };
            for k in (0..last).filter(|&k| changes(k)) {
                let g = |ecc: f64| switch_at(self.model, self.t_s, self.orbit, k, ecc);
                extra.push(brent(&g, e0, e1, g0[k], g1[k], CUT_TOLERANCE_RAD)?.0);
            }
        }
        if extra.is_empty() {
            return Ok(sum);
        }
        *found += extra.len();
        extra.sort_by(f64::total_cmp);
        let mut ends = vec![a];
        ends.extend(extra);
        ends.push(b);
        self.over(&ends, depth + 1, found)
    }
}

/// The panel ends and the zeros of the switching functions in [0, 2π], sorted.
fn cuts(model: &FlatPlateLeo, t: f64, orbit: &Frozen, panels: usize) -> Result<Vec<f64>> {
    let law = model.law();
    let mut out: Vec<f64> = (0..=panels)
        .map(|j| TAU * j as f64 / panels as f64)
        .collect();
    for k in 0..law.switching_count() {
        let g = |ecc: f64| switch_at(model, t, orbit, k, ecc);
        let mut g0 = g(0.0)?;
        for j in 0..panels {
            let (a, b) = (out[j], out[j + 1]);
            let g1 = g(b)?;
            if (g0 < 0.0 && g1 > 0.0) || (g0 > 0.0 && g1 < 0.0) {
                out.push(brent(&g, a, b, g0, g1, CUT_TOLERANCE_RAD)?.0);
            }
            g0 = g1;
        }
    }
    out.sort_by(f64::total_cmp);
    Ok(out)
}

/// The averaged dynamics of the mean equinoctial elements [p, f, g, h, k].
struct Averaged<'a> {
    model: &'a FlatPlateLeo,
    j2: Option<J2Gravity>,
    mu: f64,
    quad: Quadrature,
}

impl OdeSystem for Averaged<'_> {
    fn dim(&self) -> usize {
        5
    }

    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<()> {
        let el = mean_elements(y);
        let r = averaged_rates(self.model, self.j2.as_ref(), self.mu, t, &el, &self.quad)?;
        dydt.copy_from_slice(&[r.p, r.f, r.g, r.h, r.k]);
        Ok(())
    }
}

fn mean_elements(y: &[f64]) -> Equinoctial {
    Equinoctial {
        p_m: y[0],
        f: y[1],
        g: y[2],
        h: y[3],
        k: y[4],
        l_rad: 0.0,
    }
}

/// Runs `mission` in the orbit-averaged mode (whatever its `propagation` field says; its
/// `attitude` and `switches` are for the full run and are not used), with
/// [`Quadrature::default`]. `progress` is called after the first step past every
/// max(`progress_step_s`, [`MIN_AVERAGED_SEGMENT_S`]) of simulated time.
///
/// # Errors
/// As [`LeoMission::validate`] before anything runs; the error of the law or of a force model
/// where it fails; [`SailError::Numerical`] if the integrator cannot proceed.
pub fn run_averaged(mission: &LeoMission, mut progress: Option<Progress<'_>>) -> Result<LeoRun> {
    mission.validate()?;
    let m = mission;
    let model = m.force_model(m.law.clone())?;
    let system = Averaged {
        model: &model,
        j2: m.j2_model()?,
        mu: m.mu_m3_s2,
        quad: match m.atmosphere {
            LeoAtmosphere::Exponential => Quadrature::default().with_radius_cuts(
                VALLADO_TABLE
                    .iter()
                    .skip(1)
                    .map(|row| m.earth_radius_m + row.0 * 1e3)
                    .collect(),
            ),
            _ => Quadrature::default(),
        },
    };
    let el0 = m.initial_elements()?;
    let warmup_s = m.averaged_warmup_revolutions * m.initial_period_s()?;
    let (mut t, mut samples, s0, mut counters) = if warmup_s > 0.0 {
        let mut w = m.clone();
        w.duration_s = warmup_s.min(m.duration_s);
        let warm = run_full(&w, progress.as_mut().map(|p| &mut **p as Progress<'_>))?;
        if warm.summary.end != LeoEnd::Completed || w.duration_s >= m.duration_s {
            return Ok(warm);
        }
        let samples = warm.samples;
        let c = Counters {
            switches: warm.summary.switches,
            evaluations: warm.summary.evaluations,
            steps: warm.summary.steps,
            rejected_steps: warm.summary.rejected_steps,
        };
        (w.duration_s, samples, warm.final_state, c)
    } else {
        (0.0, Vec::new(), m.initial_state()?, Counters::default())
    };
    let eq0 = Equinoctial::from_state(&s0, m.mu_m3_s2)?;
    let mut y = vec![eq0.p_m, eq0.f, eq0.g, eq0.h, eq0.k];
    let tol = m.averaged_rtol;
    let atol = vec![eq0.p_m * tol, tol, tol, tol, tol];
    let mut options = IntegratorOptions::new(tol, 0.0).with_atol(atol);
    options.initial_step = Some(AVERAGED_FIRST_STEP_S.min(m.duration_s - t));
    let floor_r = m.earth_radius_m + m.floor_altitude_m.max(AVERAGED_MIN_PERIGEE_ALTITUDE_M);
    let impact = Event::new("impact", move |_, y| match y {
        [p, f, g, ..] => p / (1.0 + f.hypot(*g)) - floor_r,
        _ => f64::NAN,
    })
    .direction(Crossing::Falling)
    .terminal();
    let events = [impact];
    let times = m.sample_times();
    let first = times.partition_point(|x| *x < t);
    samples.truncate(first);
    options.max_steps = m.max_steps;
    let output = Output {
        sample_times: times[first..].to_vec(),
        keep_steps: false,
        keep_dense: false,
    };
    // one integration over the whole duration: the progress callback is called from the
    // observer, every `every` of simulated time, so it never restarts the step-size control
    let every = m.progress_step_s.max(MIN_AVERAGED_SEGMENT_S);
    let mut report = t + every;
    let mut observer = |ts: f64, _: &[f64]| {
        if ts < report {
            return true;
        }
        report = ts + every;
        progress.as_mut().is_none_or(|cb| cb(ts))
    };
    // (t < duration here: a warm-up as long as the mission returned above)
    let sol = integrate_observed(
        &system,
        t,
        &y,
        m.duration_s,
        &options,
        &events,
        &output,
        &mut observer,
    )?;
    counters.evaluations += sol.stats.evaluations;
    counters.steps += sol.stats.accepted;
    counters.rejected_steps += sol.stats.rejected;
    for p in &sol.samples {
        let el = mean_elements(&p.y).to_keplerian()?;
        samples.push(LeoSample::of(p.t, &el, m.earth_radius_m, None));
    }
    t = sol.t;
    y.copy_from_slice(&sol.y);
    let end = match sol.stop {
        Stop::Event(_) => LeoEnd::Impact,
        Stop::StepBudget => LeoEnd::StepBudget,
        Stop::Observer => LeoEnd::Interrupted,
        Stop::Completed => LeoEnd::Completed,
    };
    if let Some(cb) = progress.as_mut() {
        if end != LeoEnd::Interrupted {
            cb(t);
        }
    }
    let final_el = mean_elements(&y).to_keplerian()?;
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
        final_state: mean_elements(&y).to_state(m.mu_m3_s2)?,
    })
}
