//! The LEO force models of `mission::leo` in integrated runs, checked against the secular
//! J2 node rate and against Gauss' equations evaluated independently of the integrator.

mod common;

use common::{name_of, state_of};
use sail_core::leo::j2::{j2_node_rate, J2_EARTH};
use sail_core::leo::optima::Extremum;
use sail_core::leo::sun::{julian_date, low_precision_sun};
use sail_core::leo::{
    FlatPlate, FreeMolecular, MU_EARTH, MU_EARTH_PAPER, OMEGA_EARTH_RAD_S, R_EARTH_M,
    R_EARTH_PAPER_M,
};
use sail_core::mission::{
    AtmosphereModel, FlatPlateLeo, J2Gravity, LowPrecisionSun, NoAtmosphere, Shadow, SunEphemeris,
};
use sail_core::orbit::elements::Keplerian;
use sail_core::orbit::OrbitState;
use sail_core::propagation::{
    integrate, Dynamics, ForceModel, IntegratorOptions, Output, PointMassGravity, Solution,
};
use sail_core::steering::{FixedNormal, InclinationGoal, InclinationOptimum};
use sail_core::Vec3;
use std::f64::consts::TAU;
use std::sync::Arc;

fn elements(y: &[f64], mu: f64) -> Keplerian {
    let s = state_of(y);
    Keplerian::from_state(&s, mu).unwrap()
}

fn circular(mu: f64, a: f64, i: f64, raan: f64) -> [f64; 6] {
    Keplerian::new(a, 0.0, i, raan, 0.0, 0.0)
        .unwrap()
        .to_state(mu)
        .unwrap()
        .to_array()
}

/// Runs `dynamics` from `y0` for `t_end` s with `n + 1` evenly spaced samples (0 and t_end
/// included), DOP853 at rtol 1e-12.
fn run(dynamics: &Dynamics, y0: &[f64; 6], t_end: f64, n: usize) -> Solution {
    // the last sample is t_end itself (t_end·n/n may round past it)
    let times: Vec<f64> = (0..=n)
        .map(|k| {
            if k == n {
                t_end
            } else {
                t_end * k as f64 / n as f64
            }
        })
        .collect();
    let options = IntegratorOptions::new(1e-12, 1e-6);
    let sol = integrate(
        dynamics,
        0.0,
        y0,
        t_end,
        &options,
        &[],
        &Output::sampled(times),
    )
    .unwrap();
    assert_eq!(sol.samples.len(), n + 1);
    sol
}

fn period(mu: f64, a: f64) -> f64 {
    TAU * (a.powi(3) / mu).sqrt()
}

fn paper_plate(a0: f64, area_to_mass: f64) -> FlatPlate {
    FlatPlate::new(a0, area_to_mass, FreeMolecular::default()).unwrap()
}

#[test]
fn j2_node_regression_matches_the_secular_rate() {
    // 700 km, 98°, circular; point mass + J2 of the Earth (EGM96).
    let a = R_EARTH_M + 700e3;
    let i = 98f64.to_radians();
    let y0 = circular(MU_EARTH, a, i, 40f64.to_radians());
    let dynamics = Dynamics::new()
        .with(PointMassGravity::new(MU_EARTH).unwrap())
        .with(J2Gravity::earth());
    let orbits = 10.0;
    let per_orbit = 200;
    let t_end = orbits * period(MU_EARTH, a);
    let sol = run(&dynamics, &y0, t_end, 10 * per_orbit);

    // Osculating Ω (unwrapped), a and i at every sample.
    let mut raan = Vec::new();
    let (mut a_sum, mut i_sum) = (0.0, 0.0);
    let mut prev: Option<f64> = None;
    for p in &sol.samples {
        let el = elements(&p.y, MU_EARTH);
        let mut w = el.raan_rad;
        if let Some(q) = prev {
            w += TAU * ((q - w) / TAU).round();
        }
        prev = Some(w);
        raan.push((p.t, w));
        a_sum += el.a_m;
        i_sum += el.i_rad;
    }
    let m = raan.len() as f64;
    // The mean elements are the averages of the osculating ones over whole orbits: the J2
    // short-period terms of a (≈ 9 km here, 1.3e-3 of a, which would move the rate by
    // 3.5 × that) and of i average out (to O(J2²)).
    let (a_mean, i_mean) = (a_sum / m, i_sum / m);
    // Least-squares slope of Ω(t) over whole orbits: the short-period terms of Ω (≈ 1e-4 rad,
    // twice per orbit) contribute ~A/(ωT) ≈ 1e-6 rad over T against a secular 1.2e-2 rad.
    let (tm, wm) = (
        raan.iter().map(|p| p.0).sum::<f64>() / m,
        raan.iter().map(|p| p.1).sum::<f64>() / m,
    );
    let num: f64 = raan.iter().map(|p| (p.0 - tm) * (p.1 - wm)).sum();
    let den: f64 = raan.iter().map(|p| (p.0 - tm).powi(2)).sum();
    let measured = num / den;
    let expected = j2_node_rate(a_mean, 0.0, i_mean, MU_EARTH, R_EARTH_M, J2_EARTH).unwrap();
    // i > 90°: the node advances (the sun-synchronous direction), about +1 °/day.
    assert!(expected > 0.0 && measured > 0.0);
    let rel = (measured - expected).abs() / expected.abs();
    // 1e-3: the first-order secular formula omits terms O(J2 (R/p)²) ≈ 9e-4 relative to it
    // (second order in J2); the averaging above errs by ~1e-5 (observed: 3e-5 in all).
    assert!(
        rel < 1e-3,
        "measured {measured:e}, expected {expected:e}, rel {rel:e}"
    );
}

/// The drag-only plate (a0 = 0) at 305 km, pointed by a fixed normal. 305 km rather than 300:
/// the run (≈ 500 m of decay) then stays inside the 300–350 km row of the exponential table,
/// one exponential with H = 53.628 km (at exactly 300 km, |r| − R rounds to 299999.9999999972 m
/// and picks the 250 km row).
const DRAG_ALT_M: f64 = 305e3;

/// The drag-only plate (a0 = 0), pointed by a fixed normal.
fn drag_run(normal_tnh: Vec3, orbits: f64) -> (f64, f64, FlatPlateLeo, [f64; 6]) {
    let a = R_EARTH_PAPER_M + DRAG_ALT_M;
    let y0 = circular(MU_EARTH_PAPER, a, 51.6f64.to_radians(), 0.3);
    // A/m = 0.01 m²/kg (a compact satellite, not the paper's 25.8 m²/kg which would re-enter
    // within an orbit at 300 km): decay ≈ 170 m per orbit.
    let plate = FlatPlateLeo::new(
        paper_plate(0.0, 0.01),
        Arc::new(FixedNormal::new(normal_tnh).unwrap()),
    )
    .unwrap();
    let dynamics = Dynamics::new()
        .with(PointMassGravity::new(MU_EARTH_PAPER).unwrap())
        .with(plate.clone());
    let t_end = orbits * period(MU_EARTH_PAPER, a);
    let sol = run(&dynamics, &y0, t_end, 10);
    let a0 = elements(&sol.samples[0].y, MU_EARTH_PAPER).a_m;
    let a1 = elements(&sol.samples[10].y, MU_EARTH_PAPER).a_m;
    (a1 - a0, t_end, plate, y0)
}

#[test]
fn drag_face_on_decays_at_the_gauss_rate_and_edge_on_not_at_all() {
    let orbits = 3.0;
    let (da_face, t_end, plate, y0) = drag_run(Vec3::x(), orbits);
    let (da_edge_h, ..) = drag_run(Vec3::z(), orbits);
    let (da_edge_n, ..) = drag_run(Vec3::y(), orbits);

    // The Gauss rate on the initial circular orbit, built from the paper's formulas here:
    // a_drag = ½ ρ v² (A/m) c_D(cos ζ = 1), da/dt = −(2a²/μ) v a_drag (eq 17).
    let a = R_EARTH_PAPER_M + DRAG_ALT_M;
    let v = (MU_EARTH_PAPER / a).sqrt();
    let rho = sail_core::leo::ExponentialAtmosphere
        .density(DRAG_ALT_M)
        .unwrap();
    let gas = FreeMolecular::default();
    let a_drag = 0.5 * rho * v * v * 0.01 * gas.drag_coefficient(1.0);
    let rate = -2.0 * a * a / MU_EARTH_PAPER * v * a_drag;

    // The model's acceleration at t = 0 is that drag, along −t̂ (same formula, different code
    // path: rounding only).
    let ev = plate.evaluate(0.0, &state_of(&y0)).unwrap();
    assert!((ev.aero_tnh - Vec3::new(-a_drag, 0.0, 0.0)).norm() < 1e-12 * a_drag);
    assert_eq!(ev.srp_tnh, Vec3::zeros());

    let predicted = rate * t_end;
    let rel = (da_face - predicted).abs() / predicted.abs();
    // 2 %: over the run a drops by ≈ 500 m, 0.9 % of the 53.6 km scale height, so the density
    // (and with it the rate) grows by up to ≈ 0.9 % along the way (≈ 0.45 % on average); the
    // constant rate on the initial orbit ignores that.
    assert!(
        predicted < -100.0,
        "decay {predicted} m is too small to test"
    );
    assert!(
        rel < 0.02,
        "Δa {da_face} m, predicted {predicted} m, rel {rel:e}"
    );
    // Edge-on (normal ĥ or n̂, ⊥ the flow): no force at all; what is left is integration
    // error at rtol 1e-12 (observed 4e-7 m on a ≈ 6.7e6 m), bounded here by 0.1 mm, 4e6
    // times below the face-on decay.
    assert!(da_edge_h.abs() < 1e-4, "edge-on (ĥ) Δa = {da_edge_h} m");
    assert!(da_edge_n.abs() < 1e-4, "edge-on (n̂) Δa = {da_edge_n} m");
}

#[test]
fn srp_optimum_changes_the_inclination_as_gauss_says() {
    let mu = MU_EARTH_PAPER;
    let a = R_EARTH_PAPER_M + 700e3;
    let y0 = circular(mu, a, 98f64.to_radians(), 30f64.to_radians());
    let n = 4000;
    for (goal, sign) in [
        (InclinationGoal::Raise, 1.0),
        (InclinationGoal::Lower, -1.0),
    ] {
        let plate = FlatPlateLeo::new(
            paper_plate(2e-4, 25.7998),
            Arc::new(InclinationOptimum::srp_only(goal)),
        )
        .unwrap()
        .with_atmosphere(Arc::new(NoAtmosphere));
        let dynamics = Dynamics::new()
            .with(PointMassGravity::new(mu).unwrap())
            .with(plate.clone());
        let sol = run(&dynamics, &y0, 86_400.0, n);

        // di/dt = r cos θ a_h / h (eq 15) at every sample, a_h from the model, θ and h from
        // the sampled state.
        let rates: Vec<(f64, f64)> = sol
            .samples
            .iter()
            .map(|p| {
                let s = state_of(&p.y);
                let el = elements(&p.y, mu);
                let ah = plate.evaluate(p.t, &s).unwrap().total_tnh().z;
                let h = s.r_m.cross(&s.v_m_s).norm();
                (
                    p.t,
                    s.r_m.norm() * el.argument_of_latitude_rad().cos() * ah / h,
                )
            })
            .collect();
        // The law maximises goal·di/dt pointwise, and the maximum is ≥ 0 (edge-on gives 0).
        let floor = 1e-12 * rates.iter().map(|r| r.1.abs()).fold(0.0, f64::max);
        assert!(rates.iter().all(|r| sign * r.1 >= -floor));
        let integral: f64 = rates
            .windows(2)
            .map(|w| 0.5 * (w[1].0 - w[0].0) * (w[0].1 + w[1].1))
            .sum();
        let di = elements(&sol.samples[n].y, mu).i_rad - elements(&sol.samples[0].y, mu).i_rad;
        // the sign the law asks for, and a change well above the integration noise (~1e-10)
        assert!(sign * di > 1e-5, "goal {goal:?}: Δi = {di:e}");
        let rel = (di - integral).abs() / di.abs();
        // 1e-3: eq 15 is exact for osculating i, so only the trapezoid rule errs: ≈ 270
        // samples per orbit give (Δθ)²/12 ≈ 5e-5 of the (single-signed) integrand, and the
        // kinks of a_h at cos θ = 0 sit where the integrand vanishes.
        assert!(
            rel < 1e-3,
            "goal {goal:?}: Δi {di:e}, ∫ {integral:e}, rel {rel:e}"
        );
    }
}

#[test]
fn bad_input_gives_typed_errors_naming_the_argument() {
    let law = Arc::new(FixedNormal::new(Vec3::x()).unwrap());
    let gas = FreeMolecular::default();
    let e = FlatPlateLeo::from_area_mass(100.0, 0.0, 0.85, gas, law.clone()).unwrap_err();
    assert_eq!(name_of(e), "mass_kg");
    let e = FlatPlateLeo::from_area_mass(-1.0, 10.0, 0.85, gas, law.clone()).unwrap_err();
    assert_eq!(name_of(e), "area_m2");
    let e = FlatPlateLeo::from_area_mass(100.0, 10.0, 1.5, gas, law.clone()).unwrap_err();
    assert_eq!(name_of(e), "eta");
    assert_eq!(name_of(FlatPlate::new(-1e-4, 25.8, gas).unwrap_err()), "a0");
    // the plate's fields are public: the force model re-checks them
    let bad = FlatPlate {
        a0: -1e-4,
        area_to_mass: 25.8,
        gas,
    };
    assert_eq!(
        name_of(FlatPlateLeo::new(bad, law.clone()).unwrap_err()),
        "a0"
    );
    let bad = FlatPlate {
        a0: f64::NAN,
        area_to_mass: 25.8,
        gas,
    };
    assert_eq!(
        name_of(FlatPlateLeo::new(bad, law.clone()).unwrap_err()),
        "a0"
    );
    let plate = FlatPlateLeo::new(paper_plate(2e-4, 25.8), law.clone()).unwrap();
    assert_eq!(
        name_of(plate.clone().with_corotation(f64::NAN).unwrap_err()),
        "omega_rad_s"
    );
    assert_eq!(
        name_of(plate.clone().with_earth_radius(0.0).unwrap_err()),
        "earth_radius_m"
    );
    assert_eq!(
        name_of(J2Gravity::new(MU_EARTH, -1.0, J2_EARTH).unwrap_err()),
        "radius_m"
    );
    assert_eq!(
        name_of(J2Gravity::new(0.0, R_EARTH_M, J2_EARTH).unwrap_err()),
        "mu_m3_s2"
    );
    assert_eq!(
        name_of(J2Gravity::new(MU_EARTH, R_EARTH_M, f64::INFINITY).unwrap_err()),
        "j2"
    );
    assert_eq!(
        name_of(FixedNormal::new(Vec3::zeros()).unwrap_err()),
        "normal_tnh"
    );
    // the goal is an enum (no bad value); a sign given as an integer is checked on conversion
    for bad in [0, 2] {
        assert_eq!(
            name_of(Extremum::from_sign("goal", bad).unwrap_err()),
            "goal"
        );
    }
    assert_eq!(name_of(LowPrecisionSun::new(f64::NAN).unwrap_err()), "jd");

    // States the model cannot handle: r ∥ v (no t,n,h frame), deep inside the Earth (no
    // density), an atmosphere model returning NaN.
    let r = Vec3::new(7e6, 0.0, 0.0);
    let e = plate
        .acceleration(0.0, &OrbitState::new(r, Vec3::new(1.0, 0.0, 0.0)))
        .unwrap_err();
    assert_eq!(name_of(e), "r, v");
    let deep = OrbitState::new(Vec3::new(1e6, 0.0, 0.0), Vec3::new(0.0, 7e3, 0.0));
    assert_eq!(
        name_of(plate.acceleration(0.0, &deep).unwrap_err()),
        "altitude_m"
    );
    struct NanAtmosphere;
    impl AtmosphereModel for NanAtmosphere {
        fn density_kg_m3(&self, _t: f64, _r: &Vec3, _h: f64) -> sail_core::Result<f64> {
            Ok(f64::NAN)
        }
    }
    let s = OrbitState::new(r, Vec3::new(0.0, 7.5e3, 0.0));
    let e = plate
        .clone()
        .with_atmosphere(Arc::new(NanAtmosphere))
        .acceleration(0.0, &s)
        .unwrap_err();
    assert_eq!(name_of(e), "density");
}

#[test]
fn options_shadow_corotation_and_ephemerides() {
    let law = Arc::new(FixedNormal::new(Vec3::y()).unwrap());
    let plate = FlatPlateLeo::new(paper_plate(2e-4, 25.8), law).unwrap();
    // The paper's Sun at t = 0 is at the vernal equinox, +x.
    let behind = OrbitState::new(Vec3::new(-7e6, 0.0, 0.0), Vec3::new(0.0, 7.5e3, 0.0));
    let lit = plate.evaluate(0.0, &behind).unwrap();
    assert!(lit.srp_tnh.norm() > 1e-5 && lit.context.sunlit_fraction == 1.0);
    for shadow in [Shadow::Cylindrical, Shadow::Conical] {
        let ev = plate
            .clone()
            .with_shadow(shadow)
            .evaluate(0.0, &behind)
            .unwrap();
        assert_eq!(ev.context.sunlit_fraction, 0.0);
        assert_eq!(ev.srp_tnh, Vec3::zeros());
        assert_eq!(ev.aero_tnh, lit.aero_tnh);
    }
    // Co-rotation: a prograde equatorial orbit moves ωr slower through the air.
    let s = OrbitState::new(Vec3::new(7e6, 0.0, 0.0), Vec3::new(0.0, 7.5e3, 0.0));
    let rot = plate
        .clone()
        .with_corotation(OMEGA_EARTH_RAD_S)
        .unwrap()
        .context(0.0, &s)
        .unwrap();
    let expected = 7.5e3 - OMEGA_EARTH_RAD_S * 7e6;
    assert!((rot.relative_speed_m_s - expected).abs() < 1e-9 * expected);
    assert_eq!(plate.context(0.0, &s).unwrap().relative_speed_m_s, 7.5e3);
    // The low-precision Sun is the Almanac formula at epoch + t.
    let jd = julian_date(2025, 6, 21.5).unwrap();
    let sun = LowPrecisionSun::new(jd).unwrap();
    let (d, r) = low_precision_sun(jd + 0.5).unwrap();
    assert!((sun.sun_position_m(43_200.0).unwrap() - r * d).norm() < 1e-6 * r);
    // Near the June solstice the Sun is north: the context's Sun direction agrees.
    let ctx = plate
        .clone()
        .with_sun(Arc::new(sun))
        .context(0.0, &s)
        .unwrap();
    let tnh = ctx.tnh().unwrap();
    let sun_inertial = tnh.vector_to_inertial(&ctx.sun_tnh);
    assert!((sun_inertial.z - 23.44f64.to_radians().sin()).abs() < 1e-3);
}
