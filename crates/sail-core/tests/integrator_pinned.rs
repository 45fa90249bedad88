//! Bit-for-bit pinning of the DOP853 integrator: a fingerprint of every number a run returns
//! (final state, events, samples, steps, dense output, counters) for runs with events, a
//! terminal event, plain runs, right-hand sides failing now and then, and a heliocentric run
//! of the study's sail, and the exact text of the errors of failing runs. Any change to the
//! arithmetic of the integrator shows here.

mod common;

use common::apoapsis_g;
use common::kepler::{Kepler, MU_EARTH};
use common::study_sail;
use sail_core::mission::{heliocentric_run, HeliocentricConfig, DAY_S};
use sail_core::propagation::{
    apoapsis, integrate, periapsis, radius_crossing, Crossing, Dynamics, Event, IntegratorOptions,
    OdeSystem, Output, Solution, Stop,
};
use sail_core::steering::FlatSailMaxEnergy;
use sail_core::SailError;
use std::sync::Arc;

/// FNV-1a over 64-bit words: a fingerprint of every number a run returns.
struct Fingerprint(u64);

impl Fingerprint {
    fn new() -> Self {
        Fingerprint(0xcbf2_9ce4_8422_2325)
    }

    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    fn num(&mut self, x: f64) {
        self.word(x.to_bits());
    }

    fn nums(&mut self, xs: &[f64]) {
        self.word(xs.len() as u64);
        xs.iter().for_each(|x| self.num(*x));
    }

    /// Final state, stop, events, samples, steps, dense output (sampled inside every step)
    /// and stats.
    fn solution(sol: &Solution) -> u64 {
        let mut f = Fingerprint::new();
        f.num(sol.t);
        f.nums(&sol.y);
        f.word(match sol.stop {
            Stop::Completed => u64::MAX,
            Stop::Event(i) => i as u64,
            Stop::StepBudget => u64::MAX - 1,
            Stop::Observer => u64::MAX - 2,
        });
        f.word(sol.events.len() as u64);
        for h in &sol.events {
            f.word(h.event as u64);
            f.num(h.t);
            f.nums(&h.y);
            f.word(u64::from(h.crossing == Crossing::Rising));
        }
        for points in [&sol.samples, &sol.steps] {
            f.word(points.len() as u64);
            for p in points.iter() {
                f.num(p.t);
                f.nums(&p.y);
            }
        }
        if let Some(d) = &sol.dense {
            f.word(d.steps.len() as u64);
            for s in &d.steps {
                f.num(s.t0);
                f.num(s.h);
                f.num(s.t1());
                for frac in [0.0, 0.3, 0.7, 1.0] {
                    f.nums(&s.eval(s.t0 + frac * (s.t1() - s.t0)));
                }
            }
        }
        let st = sol.stats;
        for c in [st.accepted, st.rejected, st.failed, st.evaluations] {
            f.word(c as u64);
        }
        f.0
    }
}

/// A system whose right-hand side fails on every `every`-th evaluation (alternately with an
/// error and with a NaN), or at every time after `wall`.
struct Flaky {
    inner: Dynamics,
    every: usize,
    wall: f64,
    calls: std::cell::Cell<usize>,
}

impl Flaky {
    fn new(inner: Dynamics, every: usize, wall: f64) -> Self {
        Flaky {
            inner,
            every,
            wall,
            calls: std::cell::Cell::new(0),
        }
    }
}

impl OdeSystem for Flaky {
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) -> sail_core::Result<()> {
        let n = self.calls.get() + 1;
        self.calls.set(n);
        if t > self.wall {
            return Err(SailError::invalid("flaky", "a time before the wall", t));
        }
        self.inner.rhs(t, y, dydt)?;
        if n.is_multiple_of(self.every) {
            if (n / self.every).is_multiple_of(2) {
                return Err(SailError::Numerical {
                    what: "flaky failure".into(),
                });
            }
            dydt[0] = f64::NAN;
        }
        Ok(())
    }
}

/// dy/dt = y², y(0) = 1: blows up at t = 1.
struct BlowUp;

impl OdeSystem for BlowUp {
    fn dim(&self) -> usize {
        1
    }

    fn rhs(&self, _t: f64, y: &[f64], dydt: &mut [f64]) -> sail_core::Result<()> {
        dydt[0] = y[0] * y[0];
        Ok(())
    }
}

fn report(name: &str, sol: &Solution) -> (u64, String) {
    let fp = Fingerprint::solution(sol);
    let pinned = format!(
        "t = {:?}, y0 = {:?}, stats = {:?}, events = {}, samples = {}, steps = {}",
        sol.t,
        sol.y[0],
        sol.stats,
        sol.events.len(),
        sol.samples.len(),
        sol.steps.len()
    );
    println!("{name}: {fp:#018x} {pinned}");
    (fp, pinned)
}

#[test]
fn integrator_runs_are_reproduced_bit_for_bit() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let p = k.period();
    let y0 = k.state(0.0).to_array();
    // Samples every P/12 inside [a, b] (one of them twice) and at both ends.
    let all = |a: f64, b: f64| {
        let mut times: Vec<f64> = (0..=60)
            .map(|j| j as f64 * p / 12.0)
            .filter(|t| *t > a && *t < b)
            .collect();
        times.insert(0, a);
        times.insert(2, times[1]);
        times.push(b);
        Output {
            sample_times: times,
            keep_steps: true,
            keep_dense: true,
        }
    };
    let mut got: Vec<(u64, String)> = Vec::new();

    // Non-terminal apsis events, samples, steps and dense output over 3.25 orbits.
    let events = [apoapsis(), periapsis(), Event::new("both", apoapsis_g)];
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &y0,
        3.25 * p,
        &k.options(1e-12),
        &events,
        &all(0.0, 3.25 * p),
    );
    got.push(report("events", &sol.unwrap()));

    // A terminal event (r = a on the way out, in the second orbit).
    let ev = [
        periapsis(),
        radius_crossing("r = a", k.a)
            .direction(Crossing::Rising)
            .terminal(),
    ];
    let sol = integrate(
        &k.dynamics(),
        0.5 * p,
        &k.state(0.5 * p).to_array(),
        3.0 * p,
        &k.options(1e-11),
        &ev,
        &all(0.5 * p, 3.0 * p),
    );
    got.push(report("terminal", &sol.unwrap()));

    // No dense output needed, a given first step and a largest step.
    let mut opts = k.options(1e-9).with_max_step(0.05 * p);
    opts.initial_step = Some(3.0);
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &y0,
        2.0 * p,
        &opts,
        &[],
        &Output::default(),
    );
    got.push(report("plain", &sol.unwrap()));

    // A right-hand side failing now and then, in the main and in the dense stages.
    let flaky = Flaky::new(k.dynamics(), 101, f64::INFINITY);
    let sol = integrate(
        &flaky,
        0.0,
        &y0,
        1.5 * p,
        &k.options(1e-10),
        &events,
        &all(0.0, 1.5 * p),
    );
    got.push(report("flaky", &sol.unwrap()));
    let flaky = Flaky::new(k.dynamics(), 37, f64::INFINITY);
    let sol = integrate(
        &flaky,
        0.0,
        &y0,
        0.5 * p,
        &k.options(1e-10),
        &[],
        &Output::default(),
    );
    got.push(report("flaky_plain", &sol.unwrap()));

    // The study's sail under the flat-sail energy law for 60 days.
    let cfg = HeliocentricConfig::new(80.0, 60.0 * DAY_S);
    let run = heliocentric_run(&study_sail(), Arc::new(FlatSailMaxEnergy), &cfg).unwrap();
    let mut f = Fingerprint::new();
    for q in &run.samples {
        f.nums(&[q.t_s, q.a_m, q.e, q.energy_j_kg]);
        f.nums(q.r_m.as_slice());
        f.nums(q.v_m_s.as_slice());
    }
    let summary = format!("{:?}", run.summary);
    println!("heliocentric: {:#018x} {summary}", f.0);
    got.push((f.0, summary));

    let mut errors: Vec<String> = Vec::new();
    // A wall in time: the failure persists and ends the run with its time.
    let wall = Flaky::new(k.dynamics(), usize::MAX, 0.4 * p);
    errors.push(format!(
        "{:?}",
        integrate(&wall, 0.0, &y0, p, &k.options(1e-10), &events, &all(0.0, p)).unwrap_err()
    ));
    let wall = Flaky::new(k.dynamics(), usize::MAX, 0.4 * p);
    errors.push(format!(
        "{:?}",
        integrate(
            &wall,
            0.0,
            &y0,
            p,
            &k.options(1e-10),
            &[],
            &Output::default()
        )
        .unwrap_err()
    ));
    // Failing at the initial state.
    let wall = Flaky::new(k.dynamics(), usize::MAX, -1.0);
    errors.push(format!(
        "{:?}",
        integrate(&wall, 0.0, &y0, p, &k.options(1e-10), &[], &all(0.0, p)).unwrap_err()
    ));
    // Too many steps: not an error, the run ends at its last accepted step (the time the
    // former error message gave).
    let mut few = k.options(1e-12);
    few.max_steps = 25;
    let short = integrate(&k.dynamics(), 0.0, &y0, p, &few, &[], &all(0.0, p)).unwrap();
    assert_eq!(short.stop, Stop::StepBudget);
    assert_eq!(short.t, 3.2266708063563024e3);
    assert_eq!(short.stats.accepted + short.stats.rejected, 25);
    // A blow-up.
    errors.push(format!(
        "{:?}",
        integrate(
            &BlowUp,
            0.0,
            &[1.0],
            2.0,
            &IntegratorOptions::default(),
            &[],
            &Output::sampled(vec![0.5, 2.0])
        )
        .unwrap_err()
    ));
    // A NaN event function after some steps.
    let ev = [Event::new(
        "late",
        move |t, _| if t > 0.3 * p { f64::NAN } else { 1.0 },
    )];
    errors.push(format!(
        "{:?}",
        integrate(
            &k.dynamics(),
            0.0,
            &y0,
            p,
            &k.options(1e-10),
            &ev,
            &all(0.0, p)
        )
        .unwrap_err()
    ));
    for e in &errors {
        println!("error: {e}");
    }

    let expected: [(u64, &str); 6] = [
        (
            // events: each located at the end of its final bracket past the zero (Brent's
            // method had returned its best estimate, on either side); times move by at most the
            // location tolerance (4 ε |t|, ~3e-11 s here)
            0x6aa8_497f_c37a_f99a,
            r#"t = 32344.045664096364, y0 = 3549029.4442292494, stats = Stats { accepted: 172, rejected: 6, failed: 0, evaluations: 2654 }, events = 14, samples = 41, steps = 173"#,
        ),
        (
            0x08a9_45d1_5e8b_0067, // terminal
            r#"t = 11964.843894479298, y0 = 933845.5513729701, stats = Stats { accepted: 34, rejected: 7, failed: 0, evaluations: 596 }, events = 2, samples = 10, steps = 35"#,
        ),
        (
            0x68c1_a6ac_736d_49a0, // plain
            r#"t = 19904.028100982378, y0 = -6274275.86558007, stats = Stats { accepted: 52, rejected: 6, failed: 0, evaluations: 697 }, events = 0, samples = 0, steps = 0"#,
        ),
        (
            // flaky: the dense stages are computed only for a step that needs them (a sample or
            // an event inside it), so a step whose dense stages alone would have reached past
            // the wall is no longer retried shorter; the other runs are unchanged
            // (and its events located past their zeros, as above)
            0x752b_8427_9c43_33e9,
            r#"t = 14928.021075736782, y0 = 11652226.453325376, stats = Stats { accepted: 62, rejected: 6, failed: 10, evaluations: 1100 }, events = 6, samples = 20, steps = 63"#,
        ),
        (
            0x3a1f_978f_6081_f5d3, // flaky_plain
            r#"t = 4976.007025245594, y0 = 11652226.458839374, stats = Stats { accepted: 38, rejected: 0, failed: 12, evaluations: 480 }, events = 0, samples = 0, steps = 0"#,
        ),
        (
            // heliocentric: the orbit frame (r̂, θ̂, ĥ) is normalised by `orbit::Rth` and e is
            // the length of the eccentricity vector, whose rounding differs in the last bits
            // from the former per-law normalisation and element route; the step sequence and
            // counters are the same. Evaluations 197 -> 173: the dense stages of the steps
            // without a sample (the solution is the same to the bit). Then `check::unit`
            // normalising by one square root of the squared norm (the scaled route only for
            // tiny or huge vectors): e and r move in the last bits, the steps do not.
            0xe1be_2a04_1235_aeae,
            r#"Summary { law: "flat_sail_max_energy", final_t_s: 5184000.0, final_a_au: 1.1617009406764816, final_e: 0.16423515800566696, final_energy_km2_s2: -381.8228239500925, initial_energy_km2_s2: -443.56393375457316, final_r_au: 1.0706222709621342, stop: Completed, stats: Stats { accepted: 13, rejected: 0, failed: 0, evaluations: 173 } }"#,
        ),
    ];
    let expected_errors: [&str; 5] = [
        r#"InvalidArgument { name: "flaky (at t = 3.980805620196476e3)", expected: "a time before the wall", got: "3980.805620196476" }"#,
        r#"InvalidArgument { name: "flaky (at t = 3.980805620196476e3)", expected: "a time before the wall", got: "3980.805620196476" }"#,
        r#"InvalidArgument { name: "flaky (at t = 0e0, the initial state)", expected: "a time before the wall", got: "0.0" }"#,
        r#"Numerical { what: "DOP853: step size underflow (h = 2.0119932635088774e-15) at t = 1.0000000000124938e0" }"#,
        r#"Numerical { what: "event `late`: g(t, y) is NaN at t = 3.0288338663364448e3" }"#,
    ];
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(expected.iter()) {
        assert_eq!((g.0, g.1.as_str()), *e);
    }
    assert_eq!(errors, expected_errors);
}
