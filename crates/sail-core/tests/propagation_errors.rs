//! Errors of the propagation code: every bad argument of `heliocentric_run`, of `integrate` and
//! of the force models and elements they use is an `InvalidArgument` naming it; a steering law,
//! force model or event function failing in the middle of a run ends it with an error that
//! names the culprit and says when.

mod common;

use common::kepler::{Kepler, MU_EARTH};
use common::{ideal_flat_sail, invalid_name};
use sail_core::mission::{heliocentric_run, HeliocentricConfig, SailForce, DAY_S, MU_SUN_M3_S2};
use sail_core::orbit::{Keplerian, OrbitState};
use sail_core::propagation::{
    integrate, Event, ForceModel, IntegratorOptions, Output, PointMassGravity,
};
use sail_core::steering::{FixedSunAngle, FlatSailMaxEnergy, LawContext, SteeringLaw};
use sail_core::{Mat3, SailError, Vec3, AU_M};
use std::sync::Arc;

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
    assert_eq!(invalid_name(run(&c)), "initial.r_m");
    let mut c = base.clone();
    c.initial = Some(OrbitState::new(
        Vec3::new(f64::NAN, 0.0, 0.0),
        Vec3::zeros(),
    ));
    assert_eq!(invalid_name(run(&c)), "initial.r_m");
    let mut c = base.clone();
    c.initial = Some(OrbitState::new(
        Vec3::new(AU_M, 0.0, 0.0),
        Vec3::new(0.0, f64::INFINITY, 0.0),
    ));
    assert_eq!(invalid_name(run(&c)), "initial.v_m_s");
    let mut c = base.clone();
    c.initial = Some(OrbitState::new(
        Vec3::new(AU_M, 0.0, 0.0),
        Vec3::new(0.0, f64::NAN, 0.0),
    ));
    assert_eq!(invalid_name(run(&c)), "initial.v_m_s");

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
