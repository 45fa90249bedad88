//! The solar sail as a force model in heliocentric runs (paper 000 §IV): the Sun-facing ideal
//! sail as reduced gravity (the orbit stays a conic of μ(1 − β)), the flat-sail energy law
//! (eqs 102–107: the root of eq 107 that maximizes da/dt, and eq 106 through the force model),
//! and `heliocentric_run` over a year (energy rising by the work of the sail, convergence in
//! rtol) and from any initial state and sampling.

mod common;

use common::kepler::Kepler;
use common::{energy, ideal_flat_sail, pos_err, state_of, study_sail};
use sail_core::mission::{heliocentric_run, HeliocentricConfig, SailForce, DAY_S, MU_SUN_M3_S2};
use sail_core::orbit::{Keplerian, OrbitState};
use sail_core::propagation::{integrate, Dynamics, ForceModel, Output, PointMassGravity};
use sail_core::steering::{
    planar_body_to_inertial, FixedSunAngle, FlatSailMaxEnergy, LawContext, SteeringLaw,
};
use sail_core::{Mat3, AU_M, P_1AU_N_M2};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

// ------------------------------------------------------------- sail: reduced gravity at α = 0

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
