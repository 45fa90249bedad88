//! The adaptive integrator: DOP853 (Dormand–Prince 8(5,3)) with Hairer's step-size control,
//! its 7th-order continuous extension as dense output, event location on that dense output,
//! and a failing right-hand side reported as an error rather than a NaN.
//!
//! Error control is per component: with sk_i = atol_i + rtol·max(|y_i|, |y1_i|), a step is
//! accepted when Hairer's combined 5th/3rd-order error norm is ≤ 1, and the next step is
//! h·min(6, max(1/3, 0.9·err^(−1/8))) (the constants of `dop853.f`). The first step is
//! Hairer's estimate unless given.
//!
//! The dense output costs three more evaluations a step; they are made only for an accepted
//! step that needs them: one whose dense output is kept, that holds a sample time, or over
//! which an event function changes sign (the event functions are evaluated at every step's
//! end).
//!
//! A right-hand side that fails (returns an error or non-finite values) at a trial stage
//! rejects the step and retries it four times shorter; if the failure persists down to the
//! smallest representable step, the run ends with that error, stamped with the time at which
//! it happened (a failure at the initial state ends the run at once).

use super::dop853 as tab;
use super::events::{brent, Event, EventHit};
use crate::error::{Result, SailError};

/// A system of first-order ODEs dy/dt = f(t, y) whose evaluation may fail.
pub trait OdeSystem {
    /// Number of state components.
    fn dim(&self) -> usize;

    /// Writes f(t, y) into `dydt` (both of length [`OdeSystem::dim`]).
    ///
    /// # Errors
    /// Whatever makes f undefined at (t, y); the integrator ends the run with it.
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<()>;
}

/// Tolerances and step control.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegratorOptions {
    /// Relative tolerance, in [1e-14, 1).
    pub rtol: f64,
    /// Absolute tolerance: one value for every component, or one per component (≥ 0).
    pub atol: Vec<f64>,
    /// First step, s (positive); `None` for Hairer's estimate.
    pub initial_step: Option<f64>,
    /// Largest step (positive); `None` for the whole interval.
    pub max_step: Option<f64>,
    /// Most step attempts (accepted and rejected) before giving up.
    pub max_steps: usize,
}

impl Default for IntegratorOptions {
    /// rtol = atol = 1e-10, automatic first step, no step limit, 10⁷ attempts.
    fn default() -> Self {
        IntegratorOptions {
            rtol: 1e-10,
            atol: vec![1e-10],
            initial_step: None,
            max_step: None,
            max_steps: 10_000_000,
        }
    }
}

impl IntegratorOptions {
    /// Options with these tolerances (scalar `atol`) and the other defaults.
    pub fn new(rtol: f64, atol: f64) -> Self {
        IntegratorOptions {
            rtol,
            atol: vec![atol],
            ..IntegratorOptions::default()
        }
    }

    /// The same options with one absolute tolerance per component.
    pub fn with_atol(mut self, atol: Vec<f64>) -> Self {
        self.atol = atol;
        self
    }

    /// The same options with a largest step.
    pub fn with_max_step(mut self, max_step: f64) -> Self {
        self.max_step = Some(max_step);
        self
    }

    /// Checks the options for a system of dimension `dim`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `rtol`, `atol`, `initial_step`, `max_step` or
    /// `max_steps`.
    pub fn validate(&self, dim: usize) -> Result<()> {
        if !(self.rtol.is_finite() && (1e-14..1.0).contains(&self.rtol)) {
            return Err(SailError::invalid(
                "rtol",
                "a number in [1e-14, 1)",
                self.rtol,
            ));
        }
        if !(self.atol.len() == 1 || self.atol.len() == dim)
            || !self.atol.iter().all(|a| a.is_finite() && *a >= 0.0)
        {
            return Err(SailError::invalid(
                "atol",
                format!("one or {dim} finite values ≥ 0"),
                &self.atol,
            ));
        }
        for (name, v) in [
            ("initial_step", self.initial_step),
            ("max_step", self.max_step),
        ] {
            if let Some(h) = v {
                if !(h.is_finite() && h > 0.0) {
                    return Err(SailError::invalid(name, "a finite step > 0", h));
                }
            }
        }
        if self.max_steps == 0 {
            return Err(SailError::invalid("max_steps", "at least 1", 0));
        }
        Ok(())
    }

    fn atol_at(&self, i: usize) -> f64 {
        if self.atol.len() == 1 {
            self.atol[0]
        } else {
            self.atol[i]
        }
    }
}

/// What the integrator returns besides the final state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Output {
    /// Times at which to sample the solution from the dense output: non-decreasing, within
    /// [t0, t_end]. Those after a terminal event are not sampled.
    pub sample_times: Vec<f64>,
    /// Keep every accepted step's end point.
    pub keep_steps: bool,
    /// Keep the dense output of every step ([`DenseOutput`]), ~8·dim numbers per step.
    pub keep_dense: bool,
}

impl Output {
    /// Sampling at `times` only.
    pub fn sampled(times: Vec<f64>) -> Self {
        Output {
            sample_times: times,
            ..Output::default()
        }
    }
}

/// A time and a state.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Time.
    pub t: f64,
    /// State at `t`.
    pub y: Vec<f64>,
}

/// Why the integration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// `t_end` was reached.
    Completed,
    /// A terminal event (its index in the event list) occurred.
    Event(usize),
    /// The run used its `max_steps` step attempts before `t_end`: the solution ends at the last
    /// accepted step.
    StepBudget,
    /// The observer of [`integrate_observed`] asked to stop after an accepted step: the
    /// solution ends there.
    Observer,
}

/// Counters of the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Steps rejected by the error test.
    pub rejected: usize,
    /// Steps retried shorter because the right-hand side failed at a trial stage.
    pub failed: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

/// The continuous extension of one step: y(t0 + s·h) for s in [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct DenseStep {
    /// Start of the step.
    pub t0: f64,
    /// Length of the step.
    pub h: f64,
    /// End of the part of the step that the run used (t0 + h, or a terminal event).
    t1: f64,
    /// The 8 coefficient vectors of `dop853.f`'s `CONTD8`, stored one after the other.
    coeffs: Vec<f64>,
}

impl DenseStep {
    /// End of the part of the step that the run used (t0 + h, or the terminal event).
    pub fn t1(&self) -> f64 {
        self.t1
    }

    /// Writes y(t) into `out`, of the system's dimension (t is not checked against the step;
    /// the polynomial is only accurate inside it).
    pub(crate) fn eval_into(&self, t: f64, out: &mut [f64]) {
        let n = out.len();
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let c = |k: usize, i: usize| self.coeffs[k * n + i];
        for (i, o) in out.iter_mut().enumerate() {
            let conf1 = c(4, i) + s * (c(5, i) + s1 * (c(6, i) + s * c(7, i)));
            *o = c(0, i) + s * (c(1, i) + s1 * (c(2, i) + s * (c(3, i) + s1 * conf1)));
        }
    }

    /// y(t), for t in [t0, t0 + h] (the polynomial is only accurate there).
    pub fn eval(&self, t: f64) -> Vec<f64> {
        let mut out = vec![0.0; self.coeffs.len() / 8];
        self.eval_into(t, &mut out);
        out
    }
}

/// The dense output of a whole run: one polynomial per accepted step.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DenseOutput {
    /// The steps in time order.
    pub steps: Vec<DenseStep>,
}

impl DenseOutput {
    /// The time span covered.
    pub fn span(&self) -> Option<(f64, f64)> {
        Some((self.steps.first()?.t0, self.steps.last()?.t1()))
    }

    /// The state at `t`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `t` outside the span (or if no step was kept).
    pub fn eval(&self, t: f64) -> Result<Vec<f64>> {
        let (a, b) = self
            .span()
            .ok_or_else(|| SailError::invalid("t", "a time inside the dense output", t))?;
        if !(t >= a && t <= b) {
            return Err(SailError::invalid(
                "t",
                format!("a time in [{a:e}, {b:e}]"),
                t,
            ));
        }
        let k = self
            .steps
            .partition_point(|s| s.t1() < t)
            .min(self.steps.len() - 1);
        Ok(self.steps[k].eval(t))
    }
}

/// The result of [`integrate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Final time (`t_end`, or the time of the terminal event).
    pub t: f64,
    /// Final state.
    pub y: Vec<f64>,
    /// Why it stopped.
    pub stop: Stop,
    /// The events that occurred, in time order.
    pub events: Vec<EventHit>,
    /// The requested samples ([`Output::sample_times`]).
    pub samples: Vec<Point>,
    /// The start and every accepted step's end, when [`Output::keep_steps`].
    pub steps: Vec<Point>,
    /// The dense output, when [`Output::keep_dense`].
    pub dense: Option<DenseOutput>,
    /// The length of the last accepted step before the one that reached `t` (the end, or a
    /// stop after a step) or that held the terminal event: the last step the error control
    /// chose whole, which a run continued from `t` may start with. `None` before two steps
    /// (one, at a terminal event). With [`Output::keep_steps`] it is the difference of the
    /// last two `steps` but one, kept without them.
    pub last_whole_step: Option<f64>,
    /// Counters.
    pub stats: Stats,
}

/// Adds "at t = …" to an error's free-text field (the argument name, or the routine).
pub(crate) fn with_context(e: SailError, what: &str) -> SailError {
    match e {
        SailError::InvalidArgument {
            name,
            expected,
            got,
        } => SailError::InvalidArgument {
            name: format!("{name} ({what})"),
            expected,
            got,
        },
        SailError::Numerical { what: w } => SailError::Numerical {
            what: format!("{w} ({what})"),
        },
        // variants without a free-text field keep the context in a wrapper
        SailError::During { context, source } => SailError::During {
            context: format!("{context} ({what})"),
            source,
        },
        other => SailError::During {
            context: what.to_string(),
            source: Box::new(other),
        },
    }
}

/// Scratch space of a step: the 16 stage derivatives, the new solution and a stage state.
struct Work {
    k: Vec<Vec<f64>>,
    y1: Vec<f64>,
    ystage: Vec<f64>,
}

impl Work {
    fn new(n: usize) -> Self {
        Work {
            k: vec![vec![0.0; n]; 16],
            y1: vec![0.0; n],
            ystage: vec![0.0; n],
        }
    }
}

/// The time and error of a right-hand side that failed at a trial stage.
type StageFailure = (f64, SailError);

/// An accepted step: err^(1/8) of its error test and its dense output (when needed).
struct Accepted {
    fac11: f64,
}

/// Integrates `system` from (t0, y0) to `t_end` (> t0) with DOP853.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `t0`, `t_end`, `y0`, `sample_times` or an option;
/// the system's error when it fails on the trajectory (stamped with the time);
/// [`SailError::Numerical`] when the step size underflows, or for an event function that
/// returns NaN. A run that exceeds `max_steps` is not an error: it ends with
/// [`Stop::StepBudget`].
pub fn integrate<S: OdeSystem + ?Sized>(
    system: &S,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    options: &IntegratorOptions,
    events: &[Event],
    output: &Output,
) -> Result<Solution> {
    integrate_observed(
        system,
        t0,
        y0,
        t_end,
        options,
        events,
        output,
        &mut |_, _| true,
    )
}

/// [`integrate`] with `observer` called after every accepted step but the one that reaches
/// `t_end` (or an event), with the step's end (t, y); it returning `false` ends the run there
/// with [`Stop::Observer`]. For progress reports and interruptions that do not split the
/// integration (a restart resets the step-size control).
///
/// # Errors
/// As [`integrate`].
#[allow(clippy::too_many_arguments)]
pub fn integrate_observed<S: OdeSystem + ?Sized>(
    system: &S,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    options: &IntegratorOptions,
    events: &[Event],
    output: &Output,
    observer: &mut dyn FnMut(f64, &[f64]) -> bool,
) -> Result<Solution> {
    check_arguments(system.dim(), t0, y0, t_end, options, &output.sample_times)?;
    let mut run = Run::start(system, t0, y0, t_end, options, events, output)?;
    loop {
        if run.out_of_steps() {
            return Ok(run.finish_with(Stop::StepBudget));
        }
        run.check_progress()?;
        let last = run.clamp_to_end();
        let Some(Accepted { fac11 }) = run.attempt() else {
            continue;
        };
        let t_new = if last { t_end } else { run.t + run.h };
        run.events_at_end(t_new)?;
        // the dense output (three more stages) only for a step that needs it: kept, sampled
        // or holding an event
        let dense = if run.needs_dense(t_new) {
            match run.dense() {
                Ok(d) => Some(d),
                Err(failure) => {
                    run.reject_for(failure);
                    continue;
                }
            }
        } else {
            None
        };
        if let Some(d) = &dense {
            let stop_at = run.locate_events(d, t_new)?;
            let t_stop = stop_at.map_or(f64::INFINITY, |s| s.0);
            run.emit_samples(d, t_new, t_stop.min(t_new));
            if let Some((te, ev)) = stop_at {
                return Ok(run.stop_at_event(d, te, ev));
            }
        }
        std::mem::swap(&mut run.g_prev, &mut run.g_end);
        run.accept(dense, t_new);
        if last {
            return Ok(run.finish());
        }
        if !observer(run.t, &run.y) {
            return Ok(run.finish_with(Stop::Observer));
        }
        run.next_step_size(fac11);
    }
}

/// Checks the arguments of [`integrate`] for a system of dimension `n`.
fn check_arguments(
    n: usize,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    options: &IntegratorOptions,
    times: &[f64],
) -> Result<()> {
    options.validate(n)?;
    if !t0.is_finite() {
        return Err(SailError::invalid("t0", "a finite time", t0));
    }
    if !(t_end.is_finite() && t_end > t0) {
        return Err(SailError::invalid(
            "t_end",
            format!("a finite time after t0 = {t0:e}"),
            t_end,
        ));
    }
    if n == 0 || y0.len() != n || !y0.iter().all(|v| v.is_finite()) {
        return Err(SailError::invalid(
            "y0",
            format!("{n} finite numbers (n > 0)"),
            y0,
        ));
    }
    if !times
        .iter()
        .all(|t| t.is_finite() && *t >= t0 && *t <= t_end)
        || times.windows(2).any(|w| w[1] < w[0])
    {
        return Err(SailError::invalid(
            "sample_times",
            format!("non-decreasing times in [{t0:e}, {t_end:e}]"),
            format!("{} times", times.len()),
        ));
    }
    Ok(())
}

/// The state of a run of [`integrate`] between step attempts.
struct Run<'a, S: ?Sized> {
    system: &'a S,
    options: &'a IntegratorOptions,
    events: &'a [Event],
    output: &'a Output,
    t_end: f64,
    h_max: f64,
    w: Work,
    /// Current time and state; f(t, y) is in `w.k[0]`.
    t: f64,
    y: Vec<f64>,
    /// Length of the next step attempt.
    h: f64,
    /// Whether the last attempt was rejected (the next step may then not grow).
    rejected_last: bool,
    /// The lengths of the last two steps moved over ([`Run::accept`]), the later second, and
    /// how many there were (up to 2).
    last_two: ([f64; 2], usize),
    /// The last failure of the right-hand side since the last accepted step.
    failure: Option<StageFailure>,
    attempts: usize,
    /// The event functions at (t, y).
    g_prev: Vec<f64>,
    /// The event functions at the end of the accepted step being processed.
    g_end: Vec<f64>,
    /// Index of the first sample time not yet emitted.
    next_sample: usize,
    /// What the run has produced so far.
    sol: Solution,
}

impl<'a, S: OdeSystem + ?Sized> Run<'a, S> {
    /// Evaluates f at the initial state, emits the start (step point, samples at t0) and
    /// chooses the first step.
    fn start(
        system: &'a S,
        t0: f64,
        y0: &[f64],
        t_end: f64,
        options: &'a IntegratorOptions,
        events: &'a [Event],
        output: &'a Output,
    ) -> Result<Self> {
        let times = &output.sample_times;
        let mut w = Work::new(y0.len());
        let mut stats = Stats::default();
        eval(system, t0, y0, &mut w.k[0], &mut stats)
            .map_err(|e| with_context(e, &format!("at t = {t0:e}, the initial state")))?;
        let mut sol = Solution {
            t: t0,
            y: Vec::new(),
            stop: Stop::Completed,
            events: Vec::new(),
            samples: Vec::with_capacity(times.len()),
            steps: Vec::new(),
            dense: output.keep_dense.then(DenseOutput::default),
            last_whole_step: None,
            stats,
        };
        if output.keep_steps {
            sol.steps.push(Point {
                t: t0,
                y: y0.to_vec(),
            });
        }
        let mut next_sample = 0;
        while next_sample < times.len() && times[next_sample] <= t0 {
            sol.samples.push(Point {
                t: times[next_sample],
                y: y0.to_vec(),
            });
            next_sample += 1;
        }
        let g_prev = events
            .iter()
            .map(|e| e.value(t0, y0))
            .collect::<Result<Vec<f64>>>()?;
        let span = t_end - t0;
        let h_max = options.max_step.unwrap_or(span).min(span);
        let h = match options.initial_step {
            Some(h) => h.min(h_max),
            None => initial_step(system, t0, y0, h_max, options, &mut w, &mut sol.stats)?,
        };
        Ok(Run {
            system,
            options,
            events,
            output,
            t_end,
            h_max,
            w,
            t: t0,
            y: y0.to_vec(),
            h,
            rejected_last: false,
            last_two: ([0.0; 2], 0),
            failure: None,
            attempts: 0,
            g_end: vec![0.0; g_prev.len()],
            g_prev,
            next_sample,
            sol,
        })
    }

    /// Counts an attempt; whether it is one more than `max_steps`.
    fn out_of_steps(&mut self) -> bool {
        self.attempts += 1;
        self.attempts > self.options.max_steps
    }

    /// Ends the run when the step is too short to advance t (with the last failure of the
    /// right-hand side, if any).
    fn check_progress(&mut self) -> Result<()> {
        let (t, h) = (self.t, self.h);
        if 0.1 * h.abs() <= t.abs() * f64::EPSILON || h < f64::MIN_POSITIVE {
            return Err(match self.failure.take() {
                Some((tf, e)) => with_context(e, &format!("at t = {tf:e}")),
                None => SailError::Numerical {
                    what: format!("DOP853: step size underflow (h = {h:e}) at t = {t:e}"),
                },
            });
        }
        Ok(())
    }

    /// Stretches the step to end exactly at `t_end` when it (nearly) reaches it; returns
    /// whether this is the last step.
    fn clamp_to_end(&mut self) -> bool {
        let last = self.t + 1.01 * self.h >= self.t_end || self.h >= self.t_end - self.t;
        if last {
            self.h = self.t_end - self.t;
        }
        last
    }

    /// Attempts a step of length h and returns it if accepted. A failing right-hand side
    /// rejects the step: it is retried four times shorter.
    fn attempt(&mut self) -> Option<Accepted> {
        match self.trial() {
            Ok(accepted) => accepted,
            Err(failure) => {
                self.retry_shorter(failure);
                self.rejected_last = true;
                None
            }
        }
    }

    /// The stages of a step and its error test (a step that fails the test is shortened
    /// here), then the dense stages of an accepted one. A failing stage gives its time and
    /// error.
    fn trial(&mut self) -> std::result::Result<Option<Accepted>, StageFailure> {
        let (system, t, h) = (self.system, self.t, self.h);
        let stats = &mut self.sol.stats;
        let err = try_step(system, t, &self.y, h, self.options, &mut self.w, stats)?;
        let fac11 = err.powf(0.125);
        if err > 1.0 {
            stats.rejected += 1;
            self.h /= 3.0_f64.min(fac11 / 0.9);
            self.rejected_last = true;
            return Ok(None);
        }
        stats.accepted += 1;
        Ok(Some(Accepted { fac11 }))
    }

    /// The event functions at the end (t_new, y1) of the accepted step, into `g_end`.
    fn events_at_end(&mut self, t_new: f64) -> Result<()> {
        for (g, ev) in self.g_end.iter_mut().zip(self.events) {
            *g = ev.value(t_new, &self.w.y1)?;
        }
        Ok(())
    }

    /// Whether the accepted step ending at `t_new` (event functions `g_end` there) needs its
    /// dense output: kept, a sample inside it, or an event function changing sign.
    fn needs_dense(&self, t_new: f64) -> bool {
        let times = &self.output.sample_times;
        self.output.keep_dense
            || (self.next_sample < times.len() && times[self.next_sample] <= t_new)
            || self
                .events
                .iter()
                .zip(self.g_prev.iter().zip(&self.g_end))
                .any(|(ev, (&g0, &g1))| ev.direction.detect(g0, g1).is_some())
    }

    /// The dense output of the accepted step (its stages still in the workspace).
    fn dense(&mut self) -> std::result::Result<DenseStep, StageFailure> {
        let stats = &mut self.sol.stats;
        dense_step(self.system, self.t, &self.y, self.h, &mut self.w, stats)
    }

    /// Takes back an accepted step whose dense stages failed: it is retried four times
    /// shorter, as a step with a failing stage is.
    fn reject_for(&mut self, failure: StageFailure) {
        self.sol.stats.accepted -= 1;
        self.retry_shorter(failure);
    }

    /// Records a failing stage and shortens the step four times for its retry.
    fn retry_shorter(&mut self, failure: StageFailure) {
        self.failure = Some(failure);
        self.sol.stats.failed += 1;
        self.h *= 0.25;
    }

    /// Records the events that occur inside (t, t_new] of the accepted step `d`, up to the
    /// first terminal one, and returns that one's time and index.
    fn locate_events(&mut self, d: &DenseStep, t_new: f64) -> Result<Option<(f64, usize)>> {
        let (t, events) = (self.t, self.events);
        let mut hits: Vec<EventHit> = Vec::new();
        let mut buf = vec![0.0; self.y.len()];
        for (i, ev) in events.iter().enumerate() {
            let g1 = self.g_end[i];
            if let Some(crossing) = ev.direction.detect(self.g_prev[i], g1) {
                let tol = (4.0 * f64::EPSILON * t.abs().max(t_new.abs())).max(ev.tolerance_s);
                let (te, ge) = brent(
                    |s| {
                        d.eval_into(s, &mut buf);
                        ev.value(s, &buf)
                    },
                    t,
                    t_new,
                    self.g_prev[i],
                    g1,
                    tol,
                )?;
                hits.push(EventHit {
                    event: i,
                    t: te,
                    y: if te == t_new {
                        self.w.y1.clone()
                    } else {
                        d.eval(te)
                    },
                    crossing,
                    g: ge,
                });
            }
        }
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        let stop_at = hits
            .iter()
            .find(|h| events[h.event].terminal)
            .map(|first| (first.t, first.event));
        let t_stop = stop_at.map_or(f64::INFINITY, |s| s.0);
        self.sol
            .events
            .extend(hits.into_iter().filter(|h| h.t <= t_stop));
        Ok(stop_at)
    }

    /// Emits the samples at times up to `t_lim` from the accepted step `d` (ending at
    /// `t_new`).
    fn emit_samples(&mut self, d: &DenseStep, t_new: f64, t_lim: f64) {
        let times = &self.output.sample_times;
        while self.next_sample < times.len() && times[self.next_sample] <= t_lim {
            let ts = times[self.next_sample];
            let ys = if ts == t_new {
                self.w.y1.clone()
            } else {
                d.eval(ts)
            };
            self.sol.samples.push(Point { t: ts, y: ys });
            self.next_sample += 1;
        }
    }

    /// Ends the run at the terminal event `ev` at `te`, inside the accepted step `d`.
    fn stop_at_event(mut self, d: &DenseStep, te: f64, ev: usize) -> Solution {
        let ye = self
            .sol
            .events
            .iter()
            .rev()
            .find(|h| h.event == ev && h.t == te)
            .map_or_else(|| d.eval(te), |h| h.y.clone());
        if self.output.keep_steps {
            self.sol.steps.push(Point {
                t: te,
                y: ye.clone(),
            });
        }
        if let Some(all) = self.sol.dense.as_mut() {
            all.steps.push(DenseStep {
                t1: te,
                ..d.clone()
            });
        }
        self.sol.t = te;
        self.sol.y = ye;
        self.sol.stop = Stop::Event(ev);
        // the step that held the event was not moved over: the last one before it was whole
        let (lengths, n) = self.last_two;
        self.sol.last_whole_step = (n >= 1).then_some(lengths[1]);
        self.sol
    }

    /// Moves to the end of the accepted step (at `t_new`): keeps its dense output and end
    /// point when asked, and makes f(t_new, y1) the first stage of the next step.
    fn accept(&mut self, dense: Option<DenseStep>, t_new: f64) {
        if let (Some(all), Some(d)) = (self.sol.dense.as_mut(), dense) {
            all.steps.push(d);
        }
        let (lengths, n) = self.last_two;
        self.last_two = ([lengths[1], t_new - self.t], (n + 1).min(2));
        self.t = t_new;
        std::mem::swap(&mut self.y, &mut self.w.y1);
        self.w.k.swap(0, 12);
        if self.output.keep_steps {
            self.sol.steps.push(Point {
                t: self.t,
                y: self.y.clone(),
            });
        }
        self.failure = None;
    }

    /// Ends the run at `t_end`.
    fn finish(self) -> Solution {
        self.finish_with(Stop::Completed)
    }

    /// The solution at the last accepted step, stopped for `why`.
    fn finish_with(mut self, why: Stop) -> Solution {
        self.sol.t = self.t;
        self.sol.y = self.y;
        self.sol.stop = why;
        let (lengths, n) = self.last_two;
        self.sol.last_whole_step = (n >= 2).then_some(lengths[0]);
        self.sol
    }

    /// The next step after an accepted one with err^(1/8) = `fac11` (dop853.f with β = 0:
    /// h / max(1/6, min(3, err^(1/8) / 0.9)), not longer than h after a rejection).
    fn next_step_size(&mut self, fac11: f64) {
        let h = self.h;
        let mut h_new = (h / (1.0 / 6.0_f64).max(3.0_f64.min(fac11 / 0.9))).min(self.h_max);
        if self.rejected_last {
            h_new = h_new.min(h);
        }
        self.rejected_last = false;
        self.h = h_new;
    }
}

/// One right-hand-side evaluation, with the non-finite check.
fn eval<S: OdeSystem + ?Sized>(
    system: &S,
    t: f64,
    y: &[f64],
    out: &mut [f64],
    stats: &mut Stats,
) -> Result<()> {
    stats.evaluations += 1;
    system.rhs(t, y, out)?;
    if out.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(SailError::Numerical {
            what: format!("the right-hand side is not finite: {out:?}"),
        })
    }
}

/// Stages 1–12 of a step of length h from (t, y) (k[0] = f(t, y) given); leaves y1 in
/// `w.y1` and f(t + h, y1) in `w.k[12]`, returns the error norm. A failing stage gives its
/// time and error.
#[allow(clippy::needless_range_loop)] // parallel arrays indexed together
fn try_step<S: OdeSystem + ?Sized>(
    system: &S,
    t: f64,
    y: &[f64],
    h: f64,
    options: &IntegratorOptions,
    w: &mut Work,
    stats: &mut Stats,
) -> std::result::Result<f64, (f64, SailError)> {
    let n = y.len();
    for s in 1..12 {
        stage(y, h, &tab::A[s], s, &w.k, &mut w.ystage);
        let ts = t + tab::C[s] * h;
        let (_, rest) = w.k.split_at_mut(s);
        eval(system, ts, &w.ystage, &mut rest[0], stats).map_err(|e| (ts, e))?;
    }
    let mut err5 = 0.0;
    let mut err3 = 0.0;
    for i in 0..n {
        let mut inc = 0.0;
        let mut e5 = 0.0;
        for j in 0..12 {
            inc += tab::B[j] * w.k[j][i];
            e5 += tab::ER[j] * w.k[j][i];
        }
        w.y1[i] = y[i] + h * inc;
        let e3 =
            inc - tab::BHH[0] * w.k[0][i] - tab::BHH[8] * w.k[8][i] - tab::BHH[11] * w.k[11][i];
        let sk = options.atol_at(i) + options.rtol * y[i].abs().max(w.y1[i].abs());
        if sk > 0.0 {
            err5 += (e5 / sk).powi(2);
            err3 += (e3 / sk).powi(2);
        } else if e5 != 0.0 || e3 != 0.0 {
            err5 = f64::INFINITY;
        }
    }
    let t1 = t + h;
    {
        let (k12, y1) = (&mut w.k[12], &w.y1);
        eval(system, t1, y1, k12, stats).map_err(|e| (t1, e))?;
    }
    let mut deno = err5 + 0.01 * err3;
    if deno <= 0.0 {
        deno = 1.0;
    }
    let err = h.abs() * err5 * (1.0 / (n as f64 * deno)).sqrt();
    Ok(if err.is_nan() { f64::INFINITY } else { err })
}

/// y + h Σ_j a_sj k_j into `out`.
fn stage(y: &[f64], h: f64, a: &[f64; 16], s: usize, k: &[Vec<f64>], out: &mut [f64]) {
    for (i, o) in out.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in 0..s {
            if a[j] != 0.0 {
                acc += a[j] * k[j][i];
            }
        }
        *o = y[i] + h * acc;
    }
}

/// The three extra stages and the dense-output coefficients of an accepted step.
#[allow(clippy::needless_range_loop)] // parallel arrays indexed together
fn dense_step<S: OdeSystem + ?Sized>(
    system: &S,
    t: f64,
    y: &[f64],
    h: f64,
    w: &mut Work,
    stats: &mut Stats,
) -> std::result::Result<DenseStep, (f64, SailError)> {
    let n = y.len();
    for s in 13..16 {
        stage(y, h, &tab::A[s], s, &w.k, &mut w.ystage);
        let ts = t + tab::C[s] * h;
        let (_, rest) = w.k.split_at_mut(s);
        eval(system, ts, &w.ystage, &mut rest[0], stats).map_err(|e| (ts, e))?;
    }
    let mut c = vec![0.0; 8 * n];
    for i in 0..n {
        let ydiff = w.y1[i] - y[i];
        let bspl = h * w.k[0][i] - ydiff;
        c[i] = y[i];
        c[n + i] = ydiff;
        c[2 * n + i] = bspl;
        c[3 * n + i] = ydiff - h * w.k[12][i] - bspl;
        for r in 0..4 {
            let mut acc = 0.0;
            for (j, d) in tab::D[r].iter().enumerate() {
                if *d != 0.0 {
                    acc += d * w.k[j][i];
                }
            }
            c[(4 + r) * n + i] = h * acc;
        }
    }
    Ok(DenseStep {
        t0: t,
        h,
        t1: t + h,
        coeffs: c,
    })
}

/// Hairer's first-step estimate (`HINIT` of `dop853.f`, order 8).
#[allow(clippy::needless_range_loop)] // parallel arrays indexed together
fn initial_step<S: OdeSystem + ?Sized>(
    system: &S,
    t: f64,
    y: &[f64],
    h_max: f64,
    options: &IntegratorOptions,
    w: &mut Work,
    stats: &mut Stats,
) -> Result<f64> {
    let n = y.len();
    let sk = |i: usize, yi: f64| options.atol_at(i) + options.rtol * yi.abs();
    let (mut dnf, mut dny) = (0.0, 0.0);
    for i in 0..n {
        let s = sk(i, y[i]);
        if s > 0.0 {
            dnf += (w.k[0][i] / s).powi(2);
            dny += (y[i] / s).powi(2);
        }
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    for i in 0..n {
        w.ystage[i] = y[i] + h * w.k[0][i];
    }
    // A failing probe only means the guess is too long: fall back to a small first step.
    // k[1] is free until the first step: use it for f(t + h, y + h f0).
    let (f0, rest) = w.k.split_at_mut(1);
    let (f0, f1) = (&f0[0], &mut rest[0]);
    if eval(system, t + h, &w.ystage, f1, stats).is_err() {
        return Ok((h * 1e-3).max(f64::EPSILON * t.abs().max(1.0) * 1e3));
    }
    let mut der2 = 0.0;
    for i in 0..n {
        let s = sk(i, y[i]);
        if s > 0.0 {
            der2 += ((f1[i] - f0[i]) / s).powi(2);
        }
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        1e-6_f64.max(h.abs() * 1e-3)
    } else {
        (0.01 / der12).powf(1.0 / 8.0)
    };
    Ok((100.0 * h.abs()).min(h1).min(h_max))
}
