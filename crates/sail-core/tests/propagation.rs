//! The propagation module: DOP853 against the analytic Kepler solution (energy, angular
//! momentum, position, dense output, convergence order), events, a constant-thrust case, the
//! radial-sail reduced-gravity case, the flat-sail energy law, heliocentric runs and errors.

use sail_core::mission::{heliocentric_run, HeliocentricConfig, SailForce, DAY_S, MU_SUN_M3_S2};
use sail_core::orbit::{Keplerian, OrbitState};
use sail_core::propagation::{
    apoapsis, integrate, periapsis, radius_crossing, Crossing, Dynamics, Event, ForceModel,
    IntegratorOptions, OdeSystem, Output, PointMassGravity, Solution, Stop,
};
use sail_core::steering::{
    planar_body_to_inertial, FixedSunAngle, FlatSailMaxEnergy, LawContext, SteeringLaw,
};
use sail_core::{shapes, Mat3, Optics, Sail, SailError, SolarPressure, Vec3, AU_M, P_1AU_N_M2};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

const MU_EARTH: f64 = 3.986_004_418e14;

/// An elliptic test orbit, tilted out of the x–y plane, with its analytic solution.
struct Kepler {
    mu: f64,
    a: f64,
    e: f64,
    /// Perifocal → inertial.
    rot: Mat3,
}

fn rot_z(x: f64) -> Mat3 {
    let (s, c) = x.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn rot_x(x: f64) -> Mat3 {
    let (s, c) = x.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

impl Kepler {
    fn new(mu: f64, a: f64, e: f64) -> Self {
        // Ω = 1.0, i = 0.5, ω = 2.0 rad.
        Kepler {
            mu,
            a,
            e,
            rot: rot_z(1.0) * rot_x(0.5) * rot_z(2.0),
        }
    }

    fn mean_motion(&self) -> f64 {
        (self.mu / self.a.powi(3)).sqrt()
    }

    fn period(&self) -> f64 {
        TAU / self.mean_motion()
    }

    /// Eccentric anomaly from the mean anomaly: Newton on Kepler's equation M = E − e sin E.
    fn eccentric_anomaly(&self, m: f64) -> f64 {
        let m = m.rem_euclid(TAU);
        let mut ea = if self.e < 0.8 { m } else { PI };
        for _ in 0..50 {
            let d = (ea - self.e * ea.sin() - m) / (1.0 - self.e * ea.cos());
            ea -= d;
            if d.abs() < 1e-15 {
                break;
            }
        }
        ea
    }

    /// The state at time t, periapsis at t = 0.
    fn state(&self, t: f64) -> OrbitState {
        let (a, e, n) = (self.a, self.e, self.mean_motion());
        let ea = self.eccentric_anomaly(n * t);
        let (s, c) = ea.sin_cos();
        let b = a * (1.0 - e * e).sqrt();
        let edot = n / (1.0 - e * c);
        let r = Vec3::new(a * (c - e), b * s, 0.0);
        let v = Vec3::new(-a * s * edot, b * c * edot, 0.0);
        OrbitState::new(self.rot * r, self.rot * v)
    }

    fn energy(&self) -> f64 {
        -self.mu / (2.0 * self.a)
    }

    fn h(&self) -> f64 {
        (self.mu * self.a * (1.0 - self.e * self.e)).sqrt()
    }

    /// Tolerances relative to the orbit's scale: positions to rtol·a, velocities to
    /// rtol·(mean speed).
    fn options(&self, rtol: f64) -> IntegratorOptions {
        let v = self.a * self.mean_motion();
        IntegratorOptions::new(rtol, 0.0).with_atol(vec![
            rtol * self.a,
            rtol * self.a,
            rtol * self.a,
            rtol * v,
            rtol * v,
            rtol * v,
        ])
    }

    fn dynamics(&self) -> Dynamics {
        Dynamics::new().with(PointMassGravity::new(self.mu).unwrap())
    }
}

fn state_of(y: &[f64]) -> OrbitState {
    OrbitState::from_slice(y).unwrap()
}

fn energy(s: &OrbitState, mu: f64) -> f64 {
    0.5 * s.v_m_s.norm_squared() - mu / s.r_m.norm()
}

fn pos_err(y: &[f64], exact: &OrbitState) -> f64 {
    (state_of(y).r_m - exact.r_m).norm()
}

// ---------------------------------------------------------------- Kepler: invariants, position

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

// -------------------------------------------------------------------------------- events

#[test]
fn apsis_events_are_located_to_a_microsecond() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    let p = k.period();
    let t_end = 10.25 * p;
    let events = [apoapsis(), periapsis(), Event::new("both", apoapsis_g)];
    // Start 100 s after periapsis (at periapsis itself r·v is ±round-off, which may or may not
    // count as a crossing).
    let sol = integrate(
        &k.dynamics(),
        100.0,
        &k.state(100.0).to_array(),
        t_end,
        &k.options(1e-13),
        &events,
        &Output::default(),
    )
    .unwrap();
    let apo: Vec<_> = sol.events.iter().filter(|h| h.event == 0).collect();
    let peri: Vec<_> = sol.events.iter().filter(|h| h.event == 1).collect();
    let both: Vec<_> = sol.events.iter().filter(|h| h.event == 2).collect();
    assert_eq!(apo.len(), 10);
    // Periapses at k·P, k = 1..10.
    assert_eq!(peri.len(), 10);
    assert_eq!(both.len(), 20);
    // The root finder works to machine precision on the dense output, so the timing error is
    // the integration's along-track drift over the orbits divided by the speed: at rtol 1e-13
    // (1e-12 gives ~1e-9 a ≈ 1e-2 m after 10 orbits, i.e. ~2e-6 s) it is a few 1e-7 s.
    let worst = apo
        .iter()
        .enumerate()
        .map(|(j, h)| (h.t - (j as f64 + 0.5) * p).abs())
        .fold(0.0, f64::max);
    println!("apoapsis times: worst error {worst:.2e} s");
    for (j, h) in apo.iter().enumerate() {
        let exact = (j as f64 + 0.5) * p;
        assert!(
            (h.t - exact).abs() < 1e-6,
            "apoapsis {j}: {:e} s",
            h.t - exact
        );
        assert_eq!(h.crossing, Crossing::Falling);
        let r = state_of(&h.y).r_m.norm();
        assert!((r - k.a * (1.0 + k.e)).abs() < 1e-8 * k.a);
    }
    for (j, h) in peri.iter().enumerate() {
        let exact = (j as f64 + 1.0) * p;
        assert!(
            (h.t - exact).abs() < 1e-6,
            "periapsis {j}: {:e} s",
            h.t - exact
        );
        assert_eq!(h.crossing, Crossing::Rising);
    }
    // In time order.
    assert!(sol.events.windows(2).all(|w| w[0].t <= w[1].t));
}

fn apoapsis_g(_t: f64, y: &[f64]) -> f64 {
    y[0] * y[3] + y[1] * y[4] + y[2] * y[5]
}

#[test]
fn a_terminal_event_stops_the_run_at_the_analytic_time() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    // Radius r_c = a on the way out: E = π/2, t = (E − e sin E)/n.
    let t_exact = (PI / 2.0 - k.e) / k.mean_motion();
    let ev = [radius_crossing("r = a", k.a)
        .direction(Crossing::Rising)
        .terminal()];
    let times: Vec<f64> = (0..=10).map(|j| j as f64 * k.period() / 10.0).collect();
    let sol = integrate(
        &k.dynamics(),
        0.0,
        &k.state(0.0).to_array(),
        5.0 * k.period(),
        &k.options(1e-12),
        &ev,
        &Output {
            sample_times: times,
            keep_steps: true,
            keep_dense: true,
        },
    )
    .unwrap();
    assert_eq!(sol.stop, Stop::Event(0));
    assert_eq!(sol.events.len(), 1);
    assert!((sol.t - t_exact).abs() < 1e-6, "{:e}", sol.t - t_exact);
    assert!((state_of(&sol.y).r_m.norm() - k.a).abs() < 1e-6);
    // Samples stop at the event; the dense output ends there.
    assert!(sol.samples.iter().all(|p| p.t <= sol.t));
    assert_eq!(sol.samples.len(), 3); // t = 0, P/10, 2P/10 (t_exact ≈ 0.2 P)
    assert_eq!(sol.dense.as_ref().unwrap().span().unwrap().1, sol.t);
    assert_eq!(sol.steps.last().unwrap().t, sol.t);
}

#[test]
fn crossing_filters() {
    assert_eq!(Crossing::Rising.detect(-1.0, 1.0), Some(Crossing::Rising));
    assert_eq!(Crossing::Rising.detect(1.0, -1.0), None);
    assert_eq!(Crossing::Falling.detect(1.0, 0.0), Some(Crossing::Falling));
    assert_eq!(Crossing::Either.detect(1.0, -1.0), Some(Crossing::Falling));
    assert_eq!(Crossing::Either.detect(0.0, 1.0), None);
    assert_eq!(Crossing::Either.detect(1.0, 2.0), None);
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

// ------------------------------------------------------------- sail: reduced gravity at α = 0

fn ideal_flat_sail(area_m2: f64) -> Sail {
    Sail::new(shapes::flat_plate(area_m2).unwrap(), Optics::ideal()).unwrap()
}

#[test]
fn sun_facing_ideal_sail_is_reduced_gravity_and_the_orbit_stays_conic() {
    // Point-source pressure: a_srp = 2 P₁ (AU/r)² A / m radial = β μ / r².
    let (area, mass) = (1.0e4, 100.0);
    let sail = ideal_flat_sail(area);
    let beta = 2.0 * P_1AU_N_M2 * AU_M * AU_M * area / (mass * MU_SUN_M3_S2);
    let mu_eff = (1.0 - beta) * MU_SUN_M3_S2;
    let law = Arc::new(FixedSunAngle { alpha: 0.0 });
    let force = SailForce::new(sail.clone(), law, mass, MU_SUN_M3_S2).unwrap();
    let dynamics = Dynamics::new()
        .with(PointMassGravity::new(MU_SUN_M3_S2).unwrap())
        .with(force);
    // Circular speed for the full μ at 1 AU is above the circular speed for μ_eff: the start is
    // the periapsis of a conic with e = μ/μ_eff − 1 = β/(1 − β).
    let s0 = OrbitState::circular(MU_SUN_M3_S2, AU_M).unwrap();
    let e_eff = beta / (1.0 - beta);
    let a_eff = AU_M / (1.0 - e_eff);
    let k = Kepler {
        mu: mu_eff,
        a: a_eff,
        e: e_eff,
        rot: Mat3::identity(),
    };
    let t_end = 1.5 * k.period();
    let times: Vec<f64> = (0..=100).map(|j| t_end * j as f64 / 100.0).collect();
    let sol = integrate(
        &dynamics,
        0.0,
        &s0.to_array(),
        t_end,
        &k.options(1e-11),
        &[],
        &Output::sampled(times),
    )
    .unwrap();
    println!(
        "β = {beta:.4}, e_eff = {e_eff:.4}, {} steps",
        sol.stats.accepted
    );
    for p in &sol.samples {
        let s = state_of(&p.y);
        // Conserved with μ_eff (not with μ: the energy with μ changes by ~β μ/r along the way).
        let de = (energy(&s, mu_eff) - k.energy()) / k.energy();
        assert!(de.abs() < 1e-9, "t = {}: {de:e}", p.t);
        let el = Keplerian::from_state(&s, mu_eff).unwrap();
        assert!((el.e - e_eff).abs() < 1e-9);
        assert!((el.a_m - a_eff).abs() < 1e-9 * a_eff);
        // The analytic conic of μ_eff, over 1.5 of its orbits.
        assert!(pos_err(&p.y, &k.state(p.t)) < 1e-8 * a_eff, "t = {}", p.t);
    }
}

// ---------------------------------------------------------------- the flat-sail energy law

/// cos³α (e sin f + (1 + e cos f) tan α) ∝ da/dt for the ideal flat sail (eqs 102, 106).
fn flat_rate(c: f64, s: f64, alpha: f64) -> f64 {
    alpha.cos().powi(2) * (s * alpha.cos() + c * alpha.sin())
}

/// Brute force: a 20 001-point grid over (−π/2, π/2), then golden-section refinement.
fn brute_force_alpha(c: f64, s: f64) -> f64 {
    let n = 20_000;
    let (lo, hi) = (-PI / 2.0, PI / 2.0);
    let best = (0..=n)
        .map(|j| lo + (hi - lo) * j as f64 / n as f64)
        .max_by(|a, b| flat_rate(c, s, *a).total_cmp(&flat_rate(c, s, *b)))
        .unwrap();
    let step = (hi - lo) / n as f64;
    let (mut a, mut b) = (best - step, best + step);
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let x1 = b - g * (b - a);
        let x2 = a + g * (b - a);
        if flat_rate(c, s, x1) > flat_rate(c, s, x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    0.5 * (a + b)
}

#[test]
fn flat_sail_law_picks_the_root_that_maximizes_da_dt() {
    let mut checked = 0;
    for e in [0.0, 0.1, 0.5, 0.9, 1.5] {
        for j in 0..24 {
            let f = -PI + TAU * j as f64 / 24.0 + 0.01;
            let c = 1.0 + e * f.cos();
            if c <= 0.05 {
                continue; // beyond a hyperbola's asymptote
            }
            let s = e * f.sin();
            let alpha = FlatSailMaxEnergy::sun_angle(c, s).unwrap();
            // Eq 107 holds at the chosen root…
            let t = alpha.tan();
            let residual = 2.0 * c - 6.0 * s * t - 4.0 * c * t * t;
            assert!(
                residual.abs() < 1e-12 * (1.0 + t * t) * (c + s.abs()),
                "{residual}"
            );
            // …and it is the maximum (the golden section ends within ~1e-8 rad of it: the
            // rate is flat there, to second order).
            let brute = brute_force_alpha(c, s);
            assert!(
                (alpha - brute).abs() < 1e-6,
                "e {e}, f {f}: {alpha} vs {brute}"
            );
            assert!(flat_rate(c, s, alpha) >= flat_rate(c, s, brute) - 1e-15);
            checked += 1;
        }
    }
    assert!(checked > 100);
    // Circular orbit: tan α = 1/√2 (35.26°), the classic result.
    let a0 = FlatSailMaxEnergy::sun_angle(1.0, 0.0).unwrap();
    assert!((a0 - (0.5_f64.sqrt()).atan()).abs() < 1e-15);
    assert!(FlatSailMaxEnergy::sun_angle(0.0, 0.0).is_err());
    assert!(FlatSailMaxEnergy::sun_angle(1.0, f64::NAN).is_err());
}

fn context(state: &OrbitState, mu: f64) -> LawContext {
    LawContext {
        t_s: 0.0,
        r_m: state.r_m,
        v_m_s: state.v_m_s,
        sun_to_sail: state.r_m.normalize(),
        sun_distance_m: state.r_m.norm(),
        mu_m3_s2: mu,
    }
}

#[test]
fn flat_sail_law_through_the_force_model_gives_eq_106_and_the_best_energy_rate() {
    let (area, mass) = (1.0e4, 100.0);
    let sail = ideal_flat_sail(area);
    let mu = MU_SUN_M3_S2;
    let law = Arc::new(FlatSailMaxEnergy);
    let force = SailForce::new(sail.clone(), law.clone(), mass, mu).unwrap();
    for f in [0.0, 1.0, 2.5, 4.0, 5.5] {
        let (p, e) = (1.2 * AU_M, 0.4);
        let el = Keplerian::new(p / (1.0 - e * e), e, 0.3, 0.7, 1.1, f).unwrap();
        let s = el.to_state(mu).unwrap();
        let ctx = context(&s, mu);
        let alpha = FlatSailMaxEnergy::sun_angle_at(&ctx).unwrap();
        // e and f from the state agree with the conic's.
        let expect = FlatSailMaxEnergy::sun_angle(1.0 + 0.4 * f.cos(), 0.4 * f.sin()).unwrap();
        assert!((alpha - expect).abs() < 1e-12);
        // Eq 106: in (r̂, ĥ, θ̂), F_p = 2 P(r) A (cos³α, 0, sin α cos²α).
        let acc = force.acceleration(0.0, &s).unwrap();
        let (rh, th, hh) = ctx.orbit_frame().unwrap();
        let p = P_1AU_N_M2 * (AU_M / s.r_m.norm()).powi(2);
        let scale = 2.0 * p * area / mass;
        let (ca, sa) = (alpha.cos(), alpha.sin());
        assert!((acc.dot(&rh) - scale * ca.powi(3)).abs() < 1e-12 * scale);
        assert!((acc.dot(&th) - scale * sa * ca * ca).abs() < 1e-12 * scale);
        assert!(acc.dot(&hh).abs() < 1e-12 * scale);
        // da/dt = (2a²/μ) v·a: no fixed angle does better.
        let rate = s.v_m_s.dot(&acc);
        for j in 0..=180 {
            let fixed = FixedSunAngle {
                alpha: -PI / 2.0 + PI * j as f64 / 180.0,
            };
            let fa = SailForce::new(sail.clone(), Arc::new(fixed), mass, mu)
                .unwrap()
                .acceleration(0.0, &s);
            if let Ok(a) = fa {
                assert!(
                    s.v_m_s.dot(&a) <= rate * (1.0 + 1e-12) + 1e-18,
                    "f {f} α {}",
                    fixed.alpha
                );
            }
        }
        // The attitude is the planar one of eq 103.
        let r = law.body_to_inertial(&ctx).unwrap();
        assert!(
            (r - planar_body_to_inertial(&rh, &th, &hh, alpha))
                .abs()
                .max()
                < 1e-15
        );
    }
}

// ------------------------------------------------------------------------ heliocentric runs

fn study_sail() -> Sail {
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    let o = Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap();
    Sail::new(t, o)
        .unwrap()
        .with_pressure(SolarPressure::finite_disk(P_1AU_N_M2).unwrap())
}

#[test]
fn heliocentric_year_with_the_flat_sail_law_raises_the_energy_monotonically() {
    let sail = study_sail();
    let cfg = HeliocentricConfig::new(80.0, 365.25 * DAY_S);
    let run = heliocentric_run(&sail, Arc::new(FlatSailMaxEnergy), &cfg).unwrap();
    let s = &run.summary;
    println!(
        "flat-sail law, four-quadrant sail, 80 kg, 1 yr: a = {:.6} AU, e = {:.6}, ε = {:.6} \
         km²/s² (from {:.6}), {} steps",
        s.final_a_au, s.final_e, s.final_energy_km2_s2, s.initial_energy_km2_s2, s.stats.accepted
    );
    assert_eq!(run.samples.len(), 367); // days 0..=365 and the final 365.25
    assert_eq!(run.samples[0].t_s, 0.0);
    assert_eq!(run.samples.last().unwrap().t_s, 365.25 * DAY_S);
    // Start: circular at 1 AU.
    assert!((run.samples[0].a_m - AU_M).abs() < 1e-6 * AU_M);
    assert!(run.samples[0].e < 1e-12);
    // A locally optimal energy law maximizes v·a_sail over α, and some α (slightly towards +θ̂)
    // always gives v·a_sail > 0, so the energy rises sample after sample.
    assert!(run
        .samples
        .windows(2)
        .all(|w| w[1].energy_j_kg > w[0].energy_j_kg));
    assert!(s.final_a_au > 1.0);
    let last = run.samples.last().unwrap();
    assert_eq!(s.final_a_au, last.a_m / AU_M);
    assert_eq!(s.final_energy_km2_s2, last.energy_j_kg * 1e-6);
    assert_eq!(s.final_e, last.e);
    assert_eq!(s.law, "flat_sail_max_energy");

    // The energy gained is the work of the sail: ∫ v·a_sail dt (Simpson over the daily
    // samples, with the last quarter day added by the trapezoid rule — error ≪ 1e-6).
    let force = SailForce::new(
        sail.clone(),
        Arc::new(FlatSailMaxEnergy),
        80.0,
        MU_SUN_M3_S2,
    )
    .unwrap();
    let power: Vec<f64> = run
        .samples
        .iter()
        .map(|p| {
            let st = OrbitState::new(p.r_m, p.v_m_s);
            st.v_m_s.dot(&force.acceleration(p.t_s, &st).unwrap())
        })
        .collect();
    let n = 364; // even number of whole-day intervals
    let mut w = power[0] + power[n];
    for (j, p) in power.iter().enumerate().take(n).skip(1) {
        w += if j % 2 == 1 { 4.0 * p } else { 2.0 * p };
    }
    w *= DAY_S / 3.0;
    w += 0.5 * DAY_S * (power[n] + power[n + 1]);
    w += 0.5 * 0.25 * DAY_S * (power[n + 1] + power[n + 2]);
    let gained = last.energy_j_kg - run.samples[0].energy_j_kg;
    assert!(((gained - w) / gained).abs() < 1e-5, "{gained} vs {w}");

    // The run converges: tightening rtol by 100 moves the final state by ≪ the 1e-10 level.
    let mut tight = cfg.clone();
    tight.rtol = 1e-12;
    let run2 = heliocentric_run(&sail, Arc::new(FlatSailMaxEnergy), &tight).unwrap();
    let d = (run2.samples.last().unwrap().r_m - last.r_m).norm() / AU_M;
    println!("rtol 1e-10 vs 1e-12: final position differs by {d:.2e} AU");
    assert!(d < 1e-8, "{d:e}");
}

#[test]
fn heliocentric_run_from_any_state_and_sampling() {
    let sail = ideal_flat_sail(1.0e4);
    let mut cfg = HeliocentricConfig::new(1000.0, 10.0 * DAY_S);
    cfg.initial = Some(OrbitState::circular(MU_SUN_M3_S2, 0.7 * AU_M).unwrap());
    cfg.sample_step_s = 3.0 * DAY_S;
    let run = heliocentric_run(&sail, Arc::new(FixedSunAngle { alpha: 0.6 }), &cfg).unwrap();
    let t: Vec<f64> = run.samples.iter().map(|s| s.t_s / DAY_S).collect();
    assert_eq!(t, vec![0.0, 3.0, 6.0, 9.0, 10.0]);
    assert!((run.samples[0].r_m.norm() - 0.7 * AU_M).abs() < 1.0);
    assert_eq!(run.summary.law, "fixed_sun_angle");
    // α > 0 thrusts along +θ̂: energy rises.
    assert!(run.summary.final_energy_km2_s2 > run.summary.initial_energy_km2_s2);
}

// ------------------------------------------------------------------------------ errors

fn invalid_name(r: sail_core::Result<impl std::fmt::Debug>) -> String {
    match r {
        Err(SailError::InvalidArgument { name, .. }) => name,
        other => panic!("expected InvalidArgument, got {other:?}"),
    }
}

#[test]
fn bad_arguments_are_named() {
    let sail = ideal_flat_sail(100.0);
    let law = || -> Arc<dyn SteeringLaw> { Arc::new(FlatSailMaxEnergy) };
    let run = |c: &HeliocentricConfig| heliocentric_run(&sail, law(), c);
    let base = HeliocentricConfig::new(80.0, DAY_S);
    for (m, name) in [(0.0, "mass_kg"), (-1.0, "mass_kg"), (f64::NAN, "mass_kg")] {
        let mut c = base.clone();
        c.mass_kg = m;
        assert_eq!(invalid_name(run(&c)), name);
    }
    for d in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let mut c = base.clone();
        c.duration_s = d;
        assert_eq!(invalid_name(run(&c)), "duration_s");
    }
    let mut c = base.clone();
    c.rtol = 0.0;
    assert_eq!(invalid_name(run(&c)), "rtol");
    let mut c = base.clone();
    c.mu_m3_s2 = -1.0;
    assert_eq!(invalid_name(run(&c)), "mu_m3_s2");
    let mut c = base.clone();
    c.sample_step_s = 0.0;
    assert_eq!(invalid_name(run(&c)), "sample_step_s");
    let mut c = base.clone();
    c.initial = Some(OrbitState::new(Vec3::zeros(), Vec3::zeros()));
    assert_eq!(invalid_name(run(&c)), "initial");
    let mut c = base.clone();
    c.initial = Some(OrbitState::new(
        Vec3::new(f64::NAN, 0.0, 0.0),
        Vec3::zeros(),
    ));
    assert_eq!(invalid_name(run(&c)), "initial");

    // The integrator's own arguments.
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.1);
    let y0 = k.state(0.0).to_array();
    let go = |t_end: f64, y: &[f64], o: &IntegratorOptions, out: &Output| {
        integrate(&k.dynamics(), 0.0, y, t_end, o, &[], out)
    };
    let o = IntegratorOptions::default();
    let out = Output::default();
    assert_eq!(invalid_name(go(-1.0, &y0, &o, &out)), "t_end");
    assert_eq!(invalid_name(go(f64::NAN, &y0, &o, &out)), "t_end");
    assert_eq!(invalid_name(go(1.0, &y0[..5], &o, &out)), "y0");
    assert_eq!(invalid_name(go(1.0, &[f64::NAN; 6], &o, &out)), "y0");
    assert_eq!(
        invalid_name(go(1.0, &y0, &o, &Output::sampled(vec![0.5, 0.2]))),
        "sample_times"
    );
    assert_eq!(
        invalid_name(go(1.0, &y0, &o, &Output::sampled(vec![2.0]))),
        "sample_times"
    );
    let bad_atol = IntegratorOptions::new(1e-10, 0.0).with_atol(vec![1.0; 4]);
    assert_eq!(invalid_name(go(1.0, &y0, &bad_atol, &out)), "atol");
    let bad_max = IntegratorOptions {
        max_step: Some(0.0),
        ..IntegratorOptions::default()
    };
    assert_eq!(invalid_name(go(1.0, &y0, &bad_max, &out)), "max_step");
    assert_eq!(invalid_name(PointMassGravity::new(0.0)), "mu_m3_s2");
    assert_eq!(
        invalid_name(SailForce::new(sail.clone(), law(), 0.0, MU_SUN_M3_S2)),
        "mass_kg"
    );
    assert_eq!(
        invalid_name(OrbitState::circular(MU_EARTH, -1.0)),
        "radius_m"
    );
    assert_eq!(
        invalid_name(Keplerian::from_state(
            &OrbitState::new(Vec3::new(1e7, 0.0, 0.0), Vec3::new(1e3, 0.0, 0.0)),
            MU_EARTH
        )),
        "r, v"
    );
    // A zero state at the start of a run: the gravity model names the position.
    let name = invalid_name(go(1.0, &[0.0; 6], &o, &out));
    assert!(
        name.starts_with("state.r") && name.contains("point_mass_gravity"),
        "{name}"
    );
}

/// Fails (as a law would on a state it cannot handle) once t passes `after_s`.
struct FailsLater {
    after_s: f64,
}

impl SteeringLaw for FailsLater {
    fn body_to_inertial(&self, ctx: &LawContext) -> sail_core::Result<Mat3> {
        if ctx.t_s > self.after_s {
            return Err(SailError::invalid("law state", "t ≤ after_s", ctx.t_s));
        }
        FixedSunAngle { alpha: 0.3 }.body_to_inertial(ctx)
    }
    fn name(&self) -> &str {
        "fails_later"
    }
}

/// A model that returns NaN.
struct NanModel;

impl ForceModel for NanModel {
    fn acceleration(&self, _t: f64, _s: &OrbitState) -> sail_core::Result<Vec3> {
        Ok(Vec3::new(f64::NAN, 0.0, 0.0))
    }
    fn name(&self) -> &str {
        "nan_model"
    }
}

/// A law whose matrix is not a rotation.
struct Squashed;

/// A law whose matrix is the identity but for one NaN entry.
struct OneNan;

impl SteeringLaw for OneNan {
    fn body_to_inertial(&self, _ctx: &LawContext) -> sail_core::Result<Mat3> {
        let mut m = Mat3::identity();
        m[(0, 0)] = f64::NAN;
        Ok(m)
    }
    fn name(&self) -> &str {
        "one_nan"
    }
}

impl SteeringLaw for Squashed {
    fn body_to_inertial(&self, _ctx: &LawContext) -> sail_core::Result<Mat3> {
        Ok(Mat3::identity() * 2.0)
    }
    fn name(&self) -> &str {
        "squashed"
    }
}

#[test]
fn a_law_or_model_failing_mid_run_ends_it_with_an_error_that_says_when() {
    let sail = ideal_flat_sail(1.0e4);
    let after = 5.0 * DAY_S;
    let cfg = HeliocentricConfig::new(100.0, 30.0 * DAY_S);
    let err = heliocentric_run(&sail, Arc::new(FailsLater { after_s: after }), &cfg).unwrap_err();
    let SailError::InvalidArgument { name, .. } = &err else {
        panic!("{err:?}")
    };
    assert!(name.starts_with("law state"), "{name}");
    assert!(name.contains("sail (fails_later)"), "{name}");
    // The time in the message is where it failed: just after 5 days (the failing stages are
    // retried shorter until the step is exhausted, so the time is pinned to ~1e-8 s).
    let t: f64 = name
        .split("at t = ")
        .nth(1)
        .and_then(|s| s.trim_end_matches(')').parse().ok())
        .unwrap_or_else(|| panic!("{name}"));
    assert!(t > after && t - after < 1e-3, "{t} vs {after}");
    println!("{err}");

    // A back-lit sail (α = 100°) under Validity::Error: NotLit at the first evaluation.
    let err = heliocentric_run(
        &sail,
        Arc::new(FixedSunAngle {
            alpha: 100f64.to_radians(),
        }),
        &cfg,
    )
    .unwrap_err();
    assert!(matches!(err.root(), SailError::NotLit { .. }), "{err:?}");
    // and says when and where it happened
    assert!(err.to_string().contains("at t = 0"), "{err}");
    // A NaN law angle gives a non-rotation: a numerical error naming the law, not a NaN state.
    let err =
        heliocentric_run(&sail, Arc::new(FixedSunAngle { alpha: f64::NAN }), &cfg).unwrap_err();
    assert!(
        matches!(&err, SailError::Numerical { what } if what.contains("fixed_sun_angle")),
        "{err:?}"
    );
    let err = heliocentric_run(&sail, Arc::new(Squashed), &cfg).unwrap_err();
    assert!(
        matches!(&err, SailError::Numerical { what } if what.contains("not a rotation")),
        "{err:?}"
    );
    // a single non-finite entry is not a rotation either
    let err = heliocentric_run(&sail, Arc::new(OneNan), &cfg).unwrap_err();
    assert!(
        matches!(&err, SailError::Numerical { what } if what.contains("one_nan")),
        "{err:?}"
    );
    // A model that returns NaN is named.
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.1);
    let d = k.dynamics().with(NanModel);
    let err = integrate(
        &d,
        0.0,
        &k.state(0.0).to_array(),
        10.0,
        &IntegratorOptions::default(),
        &[],
        &Output::default(),
    )
    .unwrap_err();
    assert!(
        matches!(&err, SailError::Numerical { what } if what.contains("nan_model")),
        "{err:?}"
    );
    // An event function that returns NaN is named too.
    let ev = [Event::new("broken", |_, _| f64::NAN)];
    let err = integrate(
        &k.dynamics(),
        0.0,
        &k.state(0.0).to_array(),
        10.0,
        &IntegratorOptions::default(),
        &ev,
        &Output::default(),
    )
    .unwrap_err();
    assert!(
        matches!(&err, SailError::Numerical { what } if what.contains("broken")),
        "{err:?}"
    );
}

// ------------------------------------------------------------------------------ elements

#[test]
fn elements_round_trip_and_match_the_analytic_orbit() {
    let k = Kepler::new(MU_EARTH, 1.0e7, 0.3);
    for j in 0..12 {
        let t = k.period() * j as f64 / 12.0 + 1.0;
        let s = k.state(t);
        let el = Keplerian::from_state(&s, MU_EARTH).unwrap();
        assert!((el.a_m - k.a).abs() < 1e-6);
        assert!((el.e - k.e).abs() < 1e-12);
        assert!((el.i_rad - 0.5).abs() < 1e-12);
        assert!((el.raan_rad - 1.0).abs() < 1e-12);
        assert!((el.argp_rad - 2.0).abs() < 1e-10);
        let back = el.to_state(MU_EARTH).unwrap();
        assert!((back.r_m - s.r_m).norm() < 1e-6);
        assert!((back.v_m_s - s.v_m_s).norm() < 1e-9);
    }
    // Degenerate conventions: circular equatorial → Ω = ω = 0, f measured from +x.
    let c = OrbitState::circular(MU_EARTH, 7e6).unwrap();
    let el = Keplerian::from_state(&c, MU_EARTH).unwrap();
    assert_eq!((el.raan_rad, el.argp_rad), (0.0, 0.0));
    assert!(el.true_anomaly_rad.abs() < 1e-15 && el.e < 1e-15 && el.i_rad == 0.0);
    // Hyperbola: a < 0.
    let hyp_a = 1e7 / (1.0 - 1.5 * 1.5);
    let h = Keplerian::new(hyp_a, 1.5, 0.1, 0.2, 0.3, 0.4).unwrap();
    assert!(h.a_m < 0.0);
    let back = Keplerian::from_state(&h.to_state(MU_EARTH).unwrap(), MU_EARTH).unwrap();
    assert!((back.e - 1.5).abs() < 1e-12 && (back.true_anomaly_rad - 0.4).abs() < 1e-12);
    assert_eq!(
        invalid_name(Keplerian::new(hyp_a, 1.5, 0.0, 0.0, 0.0, 3.0)),
        "true_anomaly_rad"
    );
}

// ------------------------------------------------------------------ bit-for-bit reference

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
    // Too many steps.
    let mut few = k.options(1e-12);
    few.max_steps = 25;
    errors.push(format!(
        "{:?}",
        integrate(&k.dynamics(), 0.0, &y0, p, &few, &[], &all(0.0, p)).unwrap_err()
    ));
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
            0xc68a_234c_48dd_6d56, // events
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
            0x61af_60c4_02ad_3cc2, // flaky
            r#"t = 14928.021075736782, y0 = 11652226.453743339, stats = Stats { accepted: 65, rejected: 6, failed: 11, evaluations: 1156 }, events = 6, samples = 20, steps = 66"#,
        ),
        (
            0x3a1f_978f_6081_f5d3, // flaky_plain
            r#"t = 4976.007025245594, y0 = 11652226.458839374, stats = Stats { accepted: 38, rejected: 0, failed: 12, evaluations: 480 }, events = 0, samples = 0, steps = 0"#,
        ),
        (
            // heliocentric: the orbit frame (r̂, θ̂, ĥ) is normalised by `orbit::Rth`, whose
            // rounding differs from the former per-law normalisation in the last bits; the
            // step sequence and counters are the same.
            0xb600_5412_f1b8_a384,
            r#"Summary { law: "flat_sail_max_energy", final_t_s: 5184000.0, final_a_au: 1.1617009406764816, final_e: 0.16423515800566732, final_energy_km2_s2: -381.8228239500925, initial_energy_km2_s2: -443.56393375457316, final_r_au: 1.070622270962135, stats: Stats { accepted: 13, rejected: 0, failed: 0, evaluations: 197 } }"#,
        ),
    ];
    let expected_errors: [&str; 6] = [
        r#"InvalidArgument { name: "flaky (at t = 3.980805620196476e3)", expected: "a time before the wall", got: "3980.805620196476" }"#,
        r#"InvalidArgument { name: "flaky (at t = 3.980805620196476e3)", expected: "a time before the wall", got: "3980.805620196476" }"#,
        r#"InvalidArgument { name: "flaky (at t = 0e0, the initial state)", expected: "a time before the wall", got: "0.0" }"#,
        r#"Numerical { what: "DOP853: more than max_steps = 25 step attempts at t = 3.2266708063563024e3" }"#,
        r#"Numerical { what: "DOP853: step size underflow (h = 2.0119932635088774e-15) at t = 1.0000000000124938e0" }"#,
        r#"Numerical { what: "event `late`: g(t, y) is NaN at t = 3.0288338663364448e3" }"#,
    ];
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(expected.iter()) {
        assert_eq!((g.0, g.1.as_str()), *e);
    }
    assert_eq!(errors, expected_errors);
}
