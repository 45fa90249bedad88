//! The DOP853 integrator of `sail_core::propagation` against the analytic Kepler solution
//! (`common::kepler`): energy, angular momentum and position over ten orbits, the dense output
//! between steps, the convergence order of the method and of its dense output; and a
//! constant tangential thrust, whose change of a and of the energy Gauss' equation and the
//! work of the thrust predict.

mod common;

use common::kepler::{Kepler, MU_EARTH};
use common::{energy, pos_err, state_of};
use sail_core::orbit::{Keplerian, OrbitState};
use sail_core::propagation::{
    apoapsis, integrate, integrate_observed, Dynamics, ForceModel, IntegratorOptions, Output,
    PointMassGravity, Stop,
};
use sail_core::{SailError, Vec3};

// ---------------------------------------------------------------- Kepler: invariants, position

#[test]
fn the_observer_sees_every_step_but_the_last_and_can_stop_the_run() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let y0 = k.state(0.0).to_array();
    let out = Output {
        keep_steps: true,
        ..Output::default()
    };
    let t_end = 2.0 * k.period();
    let (dynamics, options) = (k.dynamics(), k.options(1e-10));
    let plain = integrate(&dynamics, 0.0, &y0, t_end, &options, &[], &out).unwrap();
    let mut seen = Vec::new();
    let mut all = |t: f64, y: &[f64]| {
        seen.push((t, y.to_vec()));
        true
    };
    let watched =
        integrate_observed(&dynamics, 0.0, &y0, t_end, &options, &[], &out, &mut all).unwrap();
    assert_eq!(watched, plain);
    let ends: Vec<(f64, Vec<f64>)> = plain.steps[1..]
        .iter()
        .map(|p| (p.t, p.y.clone()))
        .collect();
    assert_eq!(seen.as_slice(), &ends[..ends.len() - 1]);
    // stopped after the first step past one period
    let mut until = |t: f64, _: &[f64]| t < k.period();
    let stopped =
        integrate_observed(&dynamics, 0.0, &y0, t_end, &options, &[], &out, &mut until).unwrap();
    assert_eq!(stopped.stop, Stop::Observer);
    let first_past = ends.iter().find(|(t, _)| *t >= k.period()).unwrap();
    assert_eq!((stopped.t, stopped.y.clone()), first_past.clone());
    assert_eq!(stopped.steps, plain.steps[..stopped.steps.len()]);
}

#[test]
fn kepler_ten_orbits_conserve_energy_and_momentum_and_match_the_analytic_position() {
    for e in [0.0, 0.3, 0.7] {
        let k = Kepler::new(MU_EARTH, 1.0e7, e);
        let rtol = 1e-12;
        let t_end = 10.0 * k.period();
        let times: Vec<f64> = (0..=200).map(|j| t_end * j as f64 / 200.0).collect();
        let sol = integrate(
            &k.dynamics(),
            0.0,
            &k.state(0.0).to_array(),
            t_end,
            &k.options(rtol),
            &[],
            &Output {
                sample_times: times,
                keep_steps: true,
                keep_dense: false,
            },
        )
        .unwrap();
        assert_eq!(sol.stop, Stop::Completed);
        assert_eq!(sol.t, t_end);
        let steps = sol.stats.accepted as f64;
        // Each accepted step commits a local error ≤ rtol in the scaled norm, so an invariant
        // (a smooth function with O(1) relative sensitivity to the scaled state) drifts by at
        // most ~steps·rtol; DOP853's errors do not all add up, so this is a generous bound
        // that a wrong coefficient or a broken step control still fails by orders of magnitude.
        let bound = steps * rtol;
        let mut worst_e: f64 = 0.0;
        let mut worst_h: f64 = 0.0;
        for p in &sol.steps {
            let s = state_of(&p.y);
            worst_e = worst_e.max(((energy(&s, k.mu) - k.energy()) / k.energy()).abs());
            worst_h = worst_h.max((s.r_m.cross(&s.v_m_s).norm() - k.h()).abs() / k.h());
        }
        assert!(
            worst_e < bound,
            "e = {e}: energy drift {worst_e:e} vs {bound:e}"
        );
        assert!(
            worst_h < bound,
            "e = {e}: |h| drift {worst_h:e} vs {bound:e}"
        );
        // Position: the along-track error grows with the period error (∝ energy error) times
        // the number of orbits, ~2π·10·1.5·worst_e·a; 1e-8·a leaves room for that.
        let mut worst_r: f64 = 0.0;
        for p in sol.samples.iter().chain(sol.steps.iter()) {
            worst_r = worst_r.max(pos_err(&p.y, &k.state(p.t)) / k.a);
        }
        assert!(worst_r < 1e-8, "e = {e}: position error {worst_r:e} a");
        // The step count of an 8th-order method at this tolerance: ~10² steps an orbit.
        assert!(steps < 10.0 * 400.0, "e = {e}: {steps} steps");
        println!(
            "e = {e}: {steps} steps, energy {worst_e:.2e}, |h| {worst_h:.2e}, r {worst_r:.2e} a"
        );
    }
}

#[test]
fn dense_output_between_steps_matches_the_analytic_solution() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.5);
    let t_end = 3.0 * k.period();
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &k.state(0.0).to_array(),
        t_end,
        &k.options(1e-12),
        &[],
        &Output {
            sample_times: vec![],
            keep_steps: true,
            keep_dense: true,
        },
    )
    .unwrap();
    let dense = sol.dense.as_ref().unwrap();
    assert_eq!(dense.steps.len(), sol.stats.accepted);
    assert_eq!(dense.span(), Some((0.0, t_end)));
    // At the step ends the interpolant is the step's solution.
    for (st, p) in dense.steps.iter().zip(sol.steps.iter().skip(1)) {
        let y = st.eval(st.t0 + st.h);
        for (a, b) in y.iter().zip(&p.y) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0));
        }
    }
    // Between the steps: the error of the 7th-order interpolant is of the size of the step
    // error, so the interpolated states are as good as the step ends (global error ≤ 1e-9 a
    // over three orbits, see the test above).
    let mut end_err: f64 = 0.0;
    for p in &sol.steps {
        end_err = end_err.max(pos_err(&p.y, &k.state(p.t)) / k.a);
    }
    let mut mid_err: f64 = 0.0;
    for st in &dense.steps {
        for frac in [0.13, 0.5, 0.77] {
            let t = st.t0 + frac * st.h;
            mid_err = mid_err.max(pos_err(&dense.eval(t).unwrap(), &k.state(t)) / k.a);
        }
    }
    println!("dense: step-end error {end_err:.2e} a, between steps {mid_err:.2e} a");
    assert!(mid_err < 1e-9, "{mid_err:e}");
    assert!(
        mid_err < 10.0 * end_err + 1e-12,
        "{mid_err:e} vs {end_err:e}"
    );
    // Outside the span: an error naming t.
    match dense.eval(t_end * 1.01) {
        Err(SailError::InvalidArgument { name, .. }) => assert_eq!(name, "t"),
        other => panic!("{other:?}"),
    }
}

/// Fixed steps (every step accepted: huge atol, max_step = initial step = h) to measure the
/// order of the method and of its dense output.
fn fixed_step_errors(k: &Kepler, h: f64, t_end: f64) -> (f64, f64) {
    let mut o = IntegratorOptions::new(1e-3, 1e30).with_max_step(h);
    o.initial_step = Some(h);
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &k.state(0.0).to_array(),
        t_end,
        &o,
        &[],
        &Output {
            sample_times: vec![],
            keep_steps: false,
            keep_dense: true,
        },
    )
    .unwrap();
    assert_eq!(sol.stats.rejected, 0);
    let end = pos_err(&sol.y, &k.state(t_end)) / k.a;
    let d = sol.dense.unwrap();
    let mut mid: f64 = 0.0;
    for st in &d.steps {
        let t = st.t0 + 0.5 * st.h;
        mid = mid.max(pos_err(&st.eval(t), &k.state(t)) / k.a);
    }
    (end, mid)
}

#[test]
fn convergence_order_is_eight_and_the_dense_output_keeps_it() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.2);
    let t_end = k.period();
    let h = t_end / 40.0;
    let (e1, m1) = fixed_step_errors(&k, h, t_end);
    let (e2, m2) = fixed_step_errors(&k, h / 2.0, t_end);
    let p_end = (e1 / e2).log2();
    let p_mid = (m1 / m2).log2();
    println!(
        "order: end {p_end:.2} ({e1:.2e} → {e2:.2e}), mid-step {p_mid:.2} ({m1:.2e} → {m2:.2e})"
    );
    // Global order 8 (±1 for the pre-asymptotic range); the dense output is a 7th-order
    // continuous extension: its local error O(h⁸) matches the global error's order.
    assert!((7.0..9.5).contains(&p_end), "{p_end}");
    assert!((6.5..9.5).contains(&p_mid), "{p_mid}");
}

// ------------------------------------------------------------------- constant thrust

/// Constant-magnitude thrust along the velocity.
struct Tangential {
    accel_m_s2: f64,
}

impl ForceModel for Tangential {
    fn acceleration(&self, _t: f64, s: &OrbitState) -> sail_core::Result<Vec3> {
        Ok(self.accel_m_s2 * s.v_m_s.normalize())
    }
    fn name(&self) -> &str {
        "tangential"
    }
}

#[test]
fn tangential_thrust_raises_a_at_the_gauss_rate() {
    let (mu, a0, at) = (MU_EARTH, 7.0e6, 1.0e-5);
    let s0 = OrbitState::circular(mu, a0).unwrap();
    let dynamics = Dynamics::new()
        .with(PointMassGravity::new(mu).unwrap())
        .with(Tangential { accel_m_s2: at });
    let dt = 600.0;
    let n = 600;
    let times: Vec<f64> = (0..=n).map(|j| dt * j as f64 / n as f64).collect();
    let v0 = (mu / a0).sqrt();
    let o = IntegratorOptions::new(1e-12, 0.0).with_atol(vec![
        1e-12 * a0,
        1e-12 * a0,
        1e-12 * a0,
        1e-12 * v0,
        1e-12 * v0,
        1e-12 * v0,
    ]);
    let sol = integrate(
        &dynamics,
        0.0,
        &s0.to_array(),
        dt,
        &o,
        &[],
        &Output::sampled(times),
    )
    .unwrap();
    let end = state_of(&sol.y);
    let el = Keplerian::from_state(&end, mu).unwrap();
    // Gauss for a circular orbit: da/dt = 2a²v·a_T/μ. Over the arc a and v change by
    // Δa/a ≈ 1.6e-6 and e grows to ~2·a_T·Δt/v ≈ 1.6e-6, so the linear prediction holds to a
    // few 1e-6 relative; 2e-5 allows that and fails on any wrong factor or sign.
    let predicted = 2.0 * a0 * a0 * v0 * at / mu * dt;
    let got = el.a_m - a0;
    println!("tangential: Δa = {got:.6} m, Gauss {predicted:.6} m");
    assert!(((got - predicted) / predicted).abs() < 2e-5);
    // Exactly: dε/dt = v·a_T (the thrust's power per unit mass); Simpson over the 601 dense
    // samples (error ~ (Δt/n)⁴ · ε⁗ ≪ 1e-9 relative).
    let power: Vec<f64> = sol
        .samples
        .iter()
        .map(|p| at * state_of(&p.y).v_m_s.norm())
        .collect();
    let hs = dt / n as f64;
    let mut simpson = power[0] + power[n];
    for (j, p) in power.iter().enumerate().take(n).skip(1) {
        simpson += if j % 2 == 1 { 4.0 * p } else { 2.0 * p };
    }
    simpson *= hs / 3.0;
    let de = end.specific_energy(mu) - energy(&s0, mu);
    assert!(((de - simpson) / simpson).abs() < 1e-8, "{de} vs {simpson}");
}

// ------------------------------------------------------------- the last whole step

/// `Solution::last_whole_step` is what a run continued from the end would start with: the
/// step before the last one as `steps` records them (before the one holding a terminal event),
/// for runs that complete, stop at an event, stop at the observer or run out of steps.
#[test]
fn the_last_whole_step_is_the_one_before_the_last_of_the_kept_steps() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let y0 = k.state(0.0).to_array();
    let (dynamics, t_end) = (k.dynamics(), 1.3 * k.period());
    let kept = Output {
        keep_steps: true,
        ..Output::default()
    };
    let expect = |sol: &sail_core::propagation::Solution| match sol.steps.as_slice() {
        [.., a, b, _] => Some(b.t - a.t),
        _ => None,
    };
    let apo = [apoapsis().terminal()];
    let mut budget = k.options(1e-10);
    budget.max_steps = 7;
    let mut stop_after_a_third = |t: f64, _: &[f64]| t < t_end / 3.0;
    let runs = [
        integrate(&dynamics, 0.0, &y0, t_end, &k.options(1e-10), &[], &kept).unwrap(),
        integrate(&dynamics, 0.0, &y0, t_end, &k.options(1e-10), &apo, &kept).unwrap(),
        integrate(&dynamics, 0.0, &y0, t_end, &budget, &[], &kept).unwrap(),
        integrate_observed(
            &dynamics,
            0.0,
            &y0,
            t_end,
            &k.options(1e-10),
            &[],
            &kept,
            &mut stop_after_a_third,
        )
        .unwrap(),
    ];
    let stops: Vec<Stop> = runs.iter().map(|s| s.stop).collect();
    assert_eq!(
        stops,
        [
            Stop::Completed,
            Stop::Event(0),
            Stop::StepBudget,
            Stop::Observer
        ]
    );
    for sol in &runs {
        assert!(sol.last_whole_step.is_some());
        assert_eq!(sol.last_whole_step, expect(sol), "{:?}", sol.stop);
    }
    let unkept = integrate(
        &dynamics,
        0.0,
        &y0,
        t_end,
        &k.options(1e-10),
        &apo,
        &Output::default(),
    )
    .unwrap();
    assert!(unkept.steps.is_empty());
    assert_eq!(unkept.last_whole_step, runs[1].last_whole_step);
    // a run of one step has none
    let mut whole = k.options(1e-10);
    whole.initial_step = Some(1.0);
    let one = integrate(&dynamics, 0.0, &y0, 1.0, &whole, &[], &kept).unwrap();
    assert_eq!((one.stats.accepted, one.last_whole_step), (1, None));
}
