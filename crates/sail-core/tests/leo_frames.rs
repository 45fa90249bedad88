//! Frames (t,n,h; r,θ,h; eq 3) and orbital elements (Keplerian ⇄ state via equinoctial).

mod common;

use common::ang_diff;
use sail_core::leo::{MU_EARTH, MU_EARTH_PAPER};
use sail_core::orbit::elements::{Equinoctial, Keplerian};
use sail_core::orbit::frames::{
    angles_from_unit, relative_velocity, sun_tnh, sun_tnh_from_direction, tnh_to_rth_by_angle,
    tnh_to_rth_matrix, unit_from_angles, Rth, Tnh,
};
use sail_core::orbit::{gauss, OrbitState};
use sail_core::{SailError, Vec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

fn close(a: &Vec3, b: &Vec3, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + b.norm())
}

#[test]
fn eq3_components_and_inverse() {
    for i in 0..36 {
        for j in 0..19 {
            let a = i as f64 * TAU / 36.0 + 0.01;
            let b = -FRAC_PI_2 + j as f64 * PI / 18.0;
            let u = unit_from_angles(a, b).unwrap();
            let expect = Vec3::new(a.cos() * b.cos(), a.sin() * b.cos(), b.sin());
            assert!(close(&u, &expect, 1e-15));
            let (a2, b2) = angles_from_unit(&(3.0 * u)).unwrap();
            assert!((b2 - b).abs() < 1e-12);
            if b.abs() < FRAC_PI_2 - 1e-9 {
                assert!(ang_diff(a2, a).abs() < 1e-12, "{a} {a2}");
                assert!((0.0..TAU).contains(&a2));
            }
        }
    }
    assert!(matches!(
        unit_from_angles(0.0, 2.0),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "beta"
    ));
    assert!(angles_from_unit(&Vec3::zeros()).is_err());
}

fn sample_state() -> OrbitState {
    let el = Keplerian::new(7.2e6, 0.12, 0.9, 1.1, 0.4, 2.3).unwrap();
    el.to_state(MU_EARTH).unwrap()
}

#[test]
fn tnh_and_rth_are_right_handed_and_n_points_earthwards() {
    let s = sample_state();
    let (r, v) = (s.r_m, s.v_m_s);
    let f = Tnh::from_state(&s).unwrap();
    let g = Rth::from_state(&s).unwrap();
    for m in [f.to_inertial(), g.to_inertial()] {
        assert!((m.transpose() * m - sail_core::Mat3::identity()).norm() < 1e-14);
        assert!((m.determinant() - 1.0).abs() < 1e-14);
    }
    assert!(close(&f.t, &v.normalize(), 1e-15));
    assert!(close(&f.h, &r.cross(&v).normalize(), 1e-15));
    assert!(f.n.dot(&r) < 0.0, "n̂ is on the Earth's side");
    assert!(close(&g.theta.cross(&g.h), &g.r, 1e-14));
    // circular orbit: n̂ = −r̂ exactly (the paper's "points in the direction of the Earth")
    let sc = Keplerian::new(7.0e6, 0.0, 0.3, 0.2, 0.0, 1.0)
        .unwrap()
        .to_state(MU_EARTH)
        .unwrap();
    let fc = Tnh::from_state(&sc).unwrap();
    assert!(close(&fc.n, &(-sc.r_m.normalize()), 1e-12));
    // round trip of components
    let w = Vec3::new(0.3, -1.2, 2.0);
    assert!(close(
        &f.vector_from_inertial(&f.vector_to_inertial(&w)),
        &w,
        1e-15
    ));
    assert!(close(
        &g.vector_from_inertial(&g.vector_to_inertial(&w)),
        &w,
        1e-15
    ));
    assert!(Tnh::from_state(&OrbitState::new(r, 2.0 * r)).is_err());
    assert!(Tnh::from_state(&OrbitState::new(Vec3::new(f64::NAN, 0.0, 0.0), v)).is_err());
}

#[test]
fn tnh_to_rth_matrix_equals_flight_path_angle_form() {
    for (e, f) in [(0.0, 0.3), (0.3, 1.0), (0.7, 4.0), (0.05, 3.1)] {
        let el = Keplerian::new(8.0e6, e, 0.4, 0.1, 0.7, f).unwrap();
        let s = el.to_state(MU_EARTH).unwrap();
        let m = tnh_to_rth_matrix(&s).unwrap();
        for a in [Vec3::x(), Vec3::y(), Vec3::z(), Vec3::new(0.3, -0.2, 0.9)] {
            assert!(close(&(m * a), &gauss::rth_from_tnh_on(&el, &a), 1e-12));
            assert!(close(
                &(m * a),
                &tnh_to_rth_by_angle(el.flight_path_angle_sin_cos(), &a),
                1e-12
            ));
        }
    }
}

#[test]
fn sun_in_tnh() {
    // equatorial circular orbit at +x moving +y: t = +y, h = +z, n = −x
    let r = Vec3::new(7.0e6, 0.0, 0.0);
    let v = Vec3::new(0.0, 7.5e3, 0.0);
    let st = OrbitState::new(r, v);
    let s = sun_tnh_from_direction(&st, &Vec3::new(1.0, 0.0, 0.0)).unwrap();
    assert!(close(&s, &Vec3::new(0.0, -1.0, 0.0), 1e-15));
    let s = sun_tnh_from_direction(&st, &Vec3::new(0.0, 2.0, 2.0)).unwrap();
    let (a, b) = angles_from_unit(&s).unwrap();
    assert!(a.abs() < 1e-15 && (b - PI / 4.0).abs() < 1e-15);
    // finite distance: direction from the spacecraft
    let sun = Vec3::new(0.0, 1.0e11, 0.0);
    let s = sun_tnh(&st, &sun).unwrap();
    let d = (sun - r).normalize();
    assert!(close(&s, &Vec3::new(d.y, -d.x, d.z), 1e-15));
    // co-rotating atmosphere: relative speed is v − ωr on the equator
    let vr = relative_velocity(&st, 7.292115e-5).unwrap();
    assert!((vr.y - (7.5e3 - 7.292115e-5 * 7.0e6)).abs() < 1e-9);
}

#[test]
fn vallado_example_2_5_rv2coe() {
    // Vallado, Fundamentals of Astrodynamics and Applications, example 2-5 (μ = 398600.4418
    // km³/s²): printed to the digits compared here.
    let r = Vec3::new(6524.834, 6862.875, 6448.296) * 1e3;
    let v = Vec3::new(4.901327, 5.533756, -1.976341) * 1e3;
    let state = OrbitState::new(r, v);
    let k = Keplerian::from_state(&state, MU_EARTH).unwrap();
    let d = 180.0 / PI;
    assert!((k.a_m / 1e3 - 36127.343).abs() < 0.01, "{}", k.a_m);
    assert!((k.e - 0.832853).abs() < 1e-6, "{}", k.e);
    assert!((k.i_rad * d - 87.870).abs() < 1e-3, "{}", k.i_rad * d);
    assert!(
        (k.raan_rad * d - 227.898).abs() < 1e-3,
        "{}",
        k.raan_rad * d
    );
    assert!((k.argp_rad * d - 53.38).abs() < 1e-2, "{}", k.argp_rad * d);
    assert!(
        (k.true_anomaly_rad * d - 92.335).abs() < 1e-3,
        "{}",
        k.true_anomaly_rad * d
    );
    let eq = Equinoctial::from_state(&state, MU_EARTH).unwrap();
    assert!((eq.p_m / 1e3 - 11067.790).abs() < 0.01);
}

#[test]
fn keplerian_state_round_trips_including_circular_and_equatorial() {
    let cases = [
        (7.0e6, 0.0, 0.0, 0.0, 0.0, 1.3),
        (7.0e6, 0.0, 0.6, 2.0, 0.0, 5.0),
        (7.0e6, 0.2, 0.0, 0.0, 1.0, 0.3),
        (2.6e7, 0.7, 1.2, 4.0, 3.0, 3.0),
        (6.9e6, 1e-9, 1e-9, 0.3, 0.4, 0.5),
        (4.2e7, 0.01, 3.0, 1.0, 2.0, 6.0),
    ];
    for &(a, e, i, raan, argp, f) in &cases {
        let k = Keplerian::new(a, e, i, raan, argp, f).unwrap();
        let s = k.to_state(MU_EARTH_PAPER).unwrap();
        let (r, v) = (s.r_m, s.v_m_s);
        // energy and angular momentum of the state are those of the elements
        let energy = 0.5 * v.norm_squared() - MU_EARTH_PAPER / r.norm();
        assert!((energy + MU_EARTH_PAPER / (2.0 * a)).abs() < 1e-9 * energy.abs());
        let h = (MU_EARTH_PAPER * k.semi_latus_rectum_m()).sqrt();
        assert!(((r.cross(&v)).norm() - h).abs() < 1e-13 * h);
        let back = Keplerian::from_state(&s, MU_EARTH_PAPER).unwrap();
        let s2 = back.to_state(MU_EARTH_PAPER).unwrap();
        let (r2, v2) = (s2.r_m, s2.v_m_s);
        assert!(close(&r2, &r, 1e-12) && close(&v2, &v, 1e-12));
        assert!((back.a_m - a).abs() < 1e-6 * a && (back.e - e).abs() < 1e-11);
        assert!((back.i_rad - i).abs() < 1e-11);
        // θ = ω + f is regular through e → 0 and i → 0 (equinoctial inside)
        assert!(
            ang_diff(
                back.argument_of_latitude_rad(),
                k.argument_of_latitude_rad()
            )
            .abs()
                < 1e-9
        );
        if e > 1e-6 && i > 1e-6 {
            assert!(ang_diff(back.raan_rad, raan).abs() < 1e-10);
            assert!(ang_diff(back.argp_rad, argp).abs() < 1e-9);
            assert!(ang_diff(back.true_anomaly_rad, f).abs() < 1e-9);
        }
        if e == 0.0 {
            assert_eq!(back.argp_rad, 0.0);
        }
        if i == 0.0 {
            assert_eq!(back.raan_rad, 0.0);
        }
    }
}

#[test]
fn equinoctial_is_continuous_at_e_and_i_zero() {
    let base = Keplerian::new(7.0e6, 0.0, 0.0, 0.0, 0.0, 1.0).unwrap();
    let near = Keplerian::new(7.0e6, 1e-12, 1e-12, 2.0, 1.0, 1.0 - 3.0).unwrap();
    let a = base.to_equinoctial().unwrap();
    let b = near.to_equinoctial().unwrap();
    assert!((a.p_m - b.p_m).abs() < 1e-4);
    assert!((a.f - b.f).abs() < 1e-11 && (a.g - b.g).abs() < 1e-11);
    assert!((a.h - b.h).abs() < 1e-11 && (a.k - b.k).abs() < 1e-11);
    assert!(ang_diff(a.l_rad, b.l_rad).abs() < 1e-12);
    // retrograde equatorial is the one singular case and is reported, not NaN
    let r = Vec3::new(7.0e6, 0.0, 0.0);
    let v = Vec3::new(0.0, -7.5e3, 0.0);
    assert!(matches!(
        Equinoctial::from_state(&OrbitState::new(r, v), MU_EARTH),
        Err(SailError::InvalidArgument { .. })
    ));
    assert!(Keplerian::new(7e6, 1.0, 0.0, 0.0, 0.0, 0.0).is_err());
    // a hyperbolic state is represented (a < 0, e > 1), not rejected
    let hyp =
        Keplerian::from_state(&OrbitState::new(r, Vec3::new(0.0, 2e4, 0.0)), MU_EARTH).unwrap();
    assert!(hyp.e > 1.0 && hyp.a_m < 0.0, "{hyp:?}");
}

#[test]
fn mean_anomaly_by_kepler_equation() {
    let k = Keplerian::new(7e6, 0.3, 0.1, 0.0, 0.0, 2.0).unwrap();
    let m = k.mean_anomaly_rad();
    // solve Kepler's equation independently by bisection and compare the true anomaly
    let (mut lo, mut hi) = (0.0, TAU);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid - 0.3 * mid.sin() < m {
            lo = mid
        } else {
            hi = mid
        }
    }
    let ea: f64 = lo;
    let f = 2.0 * ((1.3f64 / 0.7).sqrt() * (ea / 2.0).tan()).atan();
    assert!(ang_diff(f, 2.0).abs() < 1e-12);
}
