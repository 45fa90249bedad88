//! Gauss' variational equations against finite differences of the elements along short arcs
//! integrated numerically (a fixed-step RK4 kept here, in the test).

mod common;

use common::{state_of, wrap_angle};
use sail_core::leo::j2::{j2_acceleration, j2_node_rate, J2_EARTH};
use sail_core::leo::{MU_EARTH, R_EARTH_M};
use sail_core::orbit::elements::{Equinoctial, Keplerian};
use sail_core::orbit::frames::{Rth, Tnh};
use sail_core::orbit::gauss::{
    equinoctial_rates, keplerian_rates_rth, keplerian_rates_tnh, perigee_radius_rate,
    rth_from_tnh_on,
};
use sail_core::orbit::OrbitState;
use sail_core::Vec3;
use std::f64::consts::TAU;

const MU: f64 = MU_EARTH;

#[derive(Clone, Copy)]
enum Frame {
    Rth,
    Tnh,
}

/// Two-body plus a perturbation fixed in the local frame (a constant vector in r,θ,h or t,n,h).
fn deriv(y: &[f64; 6], acc: &Vec3, frame: Frame) -> [f64; 6] {
    let s = state_of(y);
    let (r, v) = (s.r_m, s.v_m_s);
    let p = match frame {
        Frame::Rth => Rth::from_state(&s).unwrap().vector_to_inertial(acc),
        Frame::Tnh => Tnh::from_state(&s).unwrap().vector_to_inertial(acc),
    };
    let a = -MU / r.norm().powi(3) * r + p;
    [v.x, v.y, v.z, a.x, a.y, a.z]
}

fn rk4(y0: [f64; 6], acc: &Vec3, frame: Frame, dt: f64, steps: usize) -> [f64; 6] {
    let mut y = y0;
    let add = |y: &[f64; 6], k: &[f64; 6], h: f64| {
        let mut o = *y;
        for i in 0..6 {
            o[i] += h * k[i];
        }
        o
    };
    for _ in 0..steps {
        let k1 = deriv(&y, acc, frame);
        let k2 = deriv(&add(&y, &k1, dt / 2.0), acc, frame);
        let k3 = deriv(&add(&y, &k2, dt / 2.0), acc, frame);
        let k4 = deriv(&add(&y, &k3, dt), acc, frame);
        for i in 0..6 {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    y
}

/// Central differences over ±H and ±H/2 s (RK4 with 0.025 s steps), combined by Richardson
/// extrapolation so that the O(H²) truncation (relative 3e-6 at H = 4 s) cancels.
const H: f64 = 2.0;
const STEPS: usize = 80;

type States = [OrbitState; 4];

/// States at +H, −H, +H/2, −H/2.
fn arc(y0: [f64; 6], acc: &Vec3, frame: Frame) -> States {
    let dt = H / STEPS as f64;
    let f2 = rk4(y0, acc, frame, dt, STEPS / 2);
    let f1 = rk4(f2, acc, frame, dt, STEPS / 2);
    let b2 = rk4(y0, acc, frame, -dt, STEPS / 2);
    let b1 = rk4(b2, acc, frame, -dt, STEPS / 2);
    [state_of(&f1), state_of(&b1), state_of(&f2), state_of(&b2)]
}

/// Richardson-extrapolated derivative of `g` (differences passed through `wrap`).
fn fd<T>(s: &States, elems: impl Fn(&OrbitState) -> T, g: impl Fn(&T) -> f64, wrap: bool) -> f64 {
    let e: Vec<T> = s.iter().map(elems).collect();
    let w = |d: f64| if wrap { wrap_angle(d) } else { d };
    let d1 = w(g(&e[0]) - g(&e[1])) / (2.0 * H);
    let d2 = w(g(&e[2]) - g(&e[3])) / H;
    (4.0 * d2 - d1) / 3.0
}

fn check(got: f64, fd: f64, scale: f64, what: &str) {
    assert!(
        (got - fd).abs() <= 1e-6 * scale,
        "{what}: analytic {got:e}, finite difference {fd:e}"
    );
}

fn keplerian_case(el: Keplerian, acc: Vec3, frame: Frame) {
    let s0 = el.to_state(MU).unwrap();
    let v0 = s0.v_m_s;
    let y0 = s0.to_array();
    let arcs = arc(y0, &acc, frame);
    let kep = |x: &OrbitState| Keplerian::from_state(x, MU).unwrap();
    let d = |g: &dyn Fn(&Keplerian) -> f64, wrap: bool| fd(&arcs, kep, g, wrap);
    let rates = match frame {
        Frame::Rth => keplerian_rates_rth(&el, MU, &acc).unwrap(),
        Frame::Tnh => keplerian_rates_tnh(&el, MU, &acc).unwrap(),
    };
    let amag = acc.norm();
    let v = v0.norm();
    // scales: the size of each perturbative rate, |a|/v (and a·|a|/v for a)
    check(
        rates.a,
        d(&|k| k.a_m, false),
        2.0 * el.a_m.powi(2) * v * amag / MU,
        "a",
    );
    check(rates.e, d(&|k| k.e, false), 2.0 * amag / v, "e");
    check(rates.i, d(&|k| k.i_rad, false), amag / v, "i");
    check(
        rates.raan.unwrap(),
        d(&|k| k.raan_rad, true),
        amag / v,
        "raan",
    );
    check(
        rates.argp.unwrap(),
        d(&|k| k.argp_rad, true),
        amag / (v * el.e),
        "argp",
    );
    check(
        rates.true_anomaly.unwrap(),
        d(&|k| k.true_anomaly_rad, true),
        amag / (v * el.e),
        "f",
    );
    check(
        rates.mean_anomaly.unwrap(),
        d(&|k| k.mean_anomaly_rad(), true),
        amag / (v * el.e),
        "M",
    );
    check(
        rates.argument_of_latitude.unwrap(),
        d(&|k| k.argument_of_latitude_rad(), true),
        amag / v,
        "theta",
    );
    let rp = |k: &Keplerian| k.a_m * (1.0 - k.e);
    let acc_rth = match frame {
        Frame::Rth => acc,
        Frame::Tnh => rth_from_tnh_on(&el, &acc),
    };
    check(
        perigee_radius_rate(&el, MU, &acc_rth).unwrap(),
        d(&rp, false),
        4.0 * el.a_m.powi(2) * v * amag / MU,
        "a(1 - e)",
    );
}

#[test]
fn keplerian_rates_rth_match_finite_differences() {
    let el = Keplerian::new(7.1e6, 0.08, 0.9, 0.5, 1.2, 2.0).unwrap();
    for acc in [
        Vec3::new(1e-3, 0.0, 0.0),
        Vec3::new(0.0, 1e-3, 0.0),
        Vec3::new(0.0, 0.0, 1e-3),
        Vec3::new(-4e-4, 7e-4, 5e-4),
    ] {
        keplerian_case(el, acc, Frame::Rth);
    }
    let el2 = Keplerian::new(2.4e7, 0.6, 0.3, 4.0, 5.0, 4.0).unwrap();
    keplerian_case(el2, Vec3::new(2e-4, -3e-4, 4e-4), Frame::Rth);
}

#[test]
fn keplerian_rates_tnh_match_finite_differences() {
    let el = Keplerian::new(7.1e6, 0.08, 0.9, 0.5, 1.2, 2.0).unwrap();
    for acc in [
        Vec3::new(1e-3, 0.0, 0.0),
        Vec3::new(0.0, 1e-3, 0.0),
        Vec3::new(0.0, 0.0, 1e-3),
        Vec3::new(3e-4, -6e-4, -5e-4),
    ] {
        keplerian_case(el, acc, Frame::Tnh);
    }
}

#[test]
fn eq15_and_eq17_component_forms() {
    for (e, f) in [(0.0, 0.7), (0.1, 2.0), (0.5, 5.5)] {
        let el = Keplerian::new(7.0e6, e, 0.6, 0.2, 0.9, f).unwrap();
        let s = el.to_state(MU).unwrap();
        let (r, v) = (s.r_m, s.v_m_s);
        let acc = Vec3::new(2e-4, -1e-4, 3e-4);
        let rates = keplerian_rates_tnh(&el, MU, &acc).unwrap();
        // eq 17: da/dt = 2a²v a_t / μ
        let eq17 = 2.0 * el.a_m * el.a_m * v.norm() * acc.x / MU;
        assert!((rates.a - eq17).abs() < 1e-12 * eq17.abs());
        // eq 15: di/dt = r cos θ a_h / h
        let h = r.cross(&v).norm();
        let eq15 = r.norm() * el.argument_of_latitude_rad().cos() * acc.z / h;
        assert!((rates.i - eq15).abs() < 1e-12 * eq15.abs());
    }
    // circular / equatorial: the undefined rates are None, not NaN
    let c = Keplerian::new(7.0e6, 0.0, 0.0, 0.0, 0.0, 1.0).unwrap();
    let r = keplerian_rates_rth(&c, MU, &Vec3::new(1e-4, 1e-4, 1e-4)).unwrap();
    assert!(r.argp.is_none() && r.raan.is_none() && r.true_anomaly.is_none());
    assert!(r.a.is_finite() && r.e.is_finite() && r.i.is_finite());
    assert!(keplerian_rates_rth(&c, MU, &Vec3::new(f64::NAN, 0.0, 0.0)).is_err());
}

#[test]
fn equinoctial_rates_match_finite_differences_at_e_and_i_zero() {
    for el in [
        Keplerian::new(6.9e6, 0.0, 0.0, 0.0, 0.0, 0.4).unwrap(),
        Keplerian::new(7.3e6, 0.05, 1.1, 2.0, 0.3, 5.0).unwrap(),
    ] {
        let eq = el.to_equinoctial().unwrap();
        let s0 = eq.to_state(MU).unwrap();
        let v0 = s0.v_m_s;
        let y0 = s0.to_array();
        for acc in [Vec3::new(5e-4, -8e-4, 6e-4), Vec3::new(0.0, 0.0, 1e-3)] {
            let arcs = arc(y0, &acc, Frame::Rth);
            let eqf = |x: &OrbitState| Equinoctial::from_state(x, MU).unwrap();
            let d = |g: &dyn Fn(&Equinoctial) -> f64, wrap: bool| fd(&arcs, eqf, g, wrap);
            let rates = equinoctial_rates(&eq, MU, &acc).unwrap();
            let s = acc.norm() / v0.norm();
            check(rates.p, d(&|e| e.p_m, false), 2.0 * eq.p_m * s, "p");
            check(rates.f, d(&|e| e.f, false), s, "f");
            check(rates.g, d(&|e| e.g, false), s, "g");
            check(rates.h, d(&|e| e.h, false), s, "h");
            check(rates.k, d(&|e| e.k, false), s, "k");
            check(rates.l, d(&|e| e.l_rad, true), s, "L");
        }
    }
}

#[test]
fn j2_acceleration_is_the_gradient_of_its_potential() {
    let pot = |r: &Vec3| {
        let rn = r.norm();
        let s = r.z / rn;
        -MU / rn * J2_EARTH * (R_EARTH_M / rn).powi(2) * 0.5 * (3.0 * s * s - 1.0)
    };
    let r = Vec3::new(4.1e6, -3.3e6, 4.4e6);
    let a = j2_acceleration(&r, MU, R_EARTH_M, J2_EARTH).unwrap();
    let h = 10.0;
    for k in 0..3 {
        let mut e = Vec3::zeros();
        e[k] = h;
        let g = (pot(&(r + e)) - pot(&(r - e))) / (2.0 * h);
        assert!((a[k] - g).abs() < 1e-7 * a.norm(), "{k}: {} vs {g}", a[k]);
    }
}

#[test]
fn orbit_averaged_gauss_node_rate_from_j2_is_the_secular_rate() {
    let el0 = Keplerian::new(7.0e6, 0.05, 0.9, 0.3, 1.0, 0.0).unwrap();
    let n_pts = 720;
    let (mut sum_node, mut sum_a) = (0.0, 0.0);
    for j in 0..n_pts {
        // uniform in mean anomaly: M → E → f
        let m = j as f64 * TAU / n_pts as f64;
        let mut ea = m;
        for _ in 0..50 {
            ea -= (ea - el0.e * ea.sin() - m) / (1.0 - el0.e * ea.cos());
        }
        let f = 2.0 * (((1.0 + el0.e) / (1.0 - el0.e)).sqrt() * (ea / 2.0).tan()).atan();
        let el = Keplerian {
            true_anomaly_rad: f.rem_euclid(TAU),
            ..el0
        };
        let s = el.to_state(MU).unwrap();
        let acc = Rth::from_state(&s)
            .unwrap()
            .vector_from_inertial(&j2_acceleration(&s.r_m, MU, R_EARTH_M, J2_EARTH).unwrap());
        let rates = keplerian_rates_rth(&el, MU, &acc).unwrap();
        sum_node += rates.raan.unwrap();
        sum_a += rates.a;
    }
    let avg = sum_node / n_pts as f64;
    let secular = j2_node_rate(el0.a_m, el0.e, el0.i_rad, MU, R_EARTH_M, J2_EARTH).unwrap();
    assert!(
        (avg - secular).abs() < 1e-9 * secular.abs(),
        "{avg} {secular}"
    );
    assert!(
        (sum_a / n_pts as f64).abs() < 1e-9,
        "no secular change of a from J2"
    );
}

#[test]
fn the_attitude_problems_rows_are_the_rates_of_the_basis_vectors_to_the_bit() {
    // GaussRows::from_elements computes the orbit's part of the rates once for its three
    // basis vectors: its rows are keplerian_rates_tnh of t̂, n̂ and ĥ, bit for bit, and it
    // fails where that fails, with the same error
    use sail_core::guidance::attitude::{GaussRows, Rate};
    let mut seed = 5u64;
    let mut rnd = move || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut compared, mut failed) = (0, 0);
    for k in 0..20_000 {
        let e = [0.0, 1e-13, 0.3 * rnd(), 0.99 * rnd()][k % 4];
        let i = [0.0, std::f64::consts::PI, 3.1 * rnd()][k % 3];
        let f = 12.0 * rnd() - 6.0;
        let Ok(el) = Keplerian::new(R_EARTH_M + 3e7 * rnd(), e, i, 6.2 * rnd(), 6.2 * rnd(), f)
        else {
            continue;
        };
        let mu = if k % 997 == 0 { -1.0 } else { MU };
        let basis = [Vec3::x(), Vec3::y(), Vec3::z()].map(|b| keplerian_rates_tnh(&el, mu, &b));
        let rows = match GaussRows::from_elements(&el, mu) {
            Ok(rows) => rows,
            Err(err) => {
                let want = basis[0].as_ref().unwrap_err();
                assert_eq!(err.to_string(), want.to_string(), "case {k}");
                failed += 1;
                continue;
            }
        };
        let [x, y, z] = basis.map(|r| r.unwrap());
        for rate in Rate::ALL {
            let pick = |r: &sail_core::orbit::gauss::KeplerianRates| match rate {
                Rate::SemiMajorAxis => Some(r.a),
                Rate::Eccentricity => Some(r.e),
                Rate::Inclination => Some(r.i),
                Rate::Raan => r.raan,
                Rate::ArgumentOfPerigee => r.argp,
                _ => Some((1.0 - el.e) * r.a - el.a_m * r.e),
            };
            match (rows.row(rate), pick(&x), pick(&y), pick(&z)) {
                (Ok(row), Some(a), Some(b), Some(c)) => {
                    let want = [a, b, c].map(f64::to_bits);
                    assert_eq!([row.x, row.y, row.z].map(f64::to_bits), want, "case {k}");
                    compared += 1;
                }
                (Err(_), None, None, None) => {}
                (got, ..) => panic!("case {k}, {rate:?}: {got:?}"),
            }
        }
    }
    assert!(
        compared > 80_000 && failed > 10,
        "{compared} rows, {failed} failures"
    );
}
