//! Analytic optima (paper 001 §III–IV) against brute-force grids over (α_N, β_N), and the
//! printed formulas that are wrong.

mod common;

use common::GAS;
use sail_core::leo::aero::FreeMolecular;
use sail_core::leo::optima::Extremum::{self, Max, Min};
use sail_core::leo::optima::{
    aero_only_cos_beta, aero_only_optimum, no_drag_solution, srp_only_optimum,
};
use sail_core::leo::srp::flat_plate_srp;
use sail_core::leo::FlatPlate;
use sail_core::orbit::frames::{angles_from_unit, unit_from_angles};
use sail_core::{SailError, Vec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// a_SRP,h / a0 (eq 19 for sun-facing N, the same plate otherwise).
fn srp_h(n: &Vec3, s: &Vec3) -> f64 {
    flat_plate_srp(1.0, n, s).unwrap().z
}

/// Max of f over a 1° × 1° grid of (α_N, β_N), then refined twice by local 100× finer grids
/// (0.01°, then 0.0001°) around the best point.
fn grid_max(f: impl Fn(&Vec3) -> f64) -> (f64, Vec3) {
    let step = 1.0_f64.to_radians();
    let mut best = (f64::NEG_INFINITY, Vec3::x());
    let (na, nb) = ((TAU / step) as usize, (PI / step) as usize);
    for i in 0..na {
        for j in 0..=nb {
            let n = unit_from_angles(i as f64 * step, -FRAC_PI_2 + j as f64 * step).unwrap();
            let v = f(&n);
            if v > best.0 {
                best = (v, n);
            }
        }
    }
    for fine in [step / 100.0, step / 10000.0] {
        let (a0, b0) = angles_from_unit(&best.1).unwrap();
        for i in -120..=120 {
            for j in -120..=120 {
                let b = (b0 + j as f64 * fine).clamp(-FRAC_PI_2, FRAC_PI_2);
                let n = unit_from_angles(a0 + i as f64 * fine, b).unwrap();
                let v = f(&n);
                if v > best.0 {
                    best = (v, n);
                }
            }
        }
    }
    best
}

fn suns() -> Vec<Vec3> {
    let mut v = Vec::new();
    for (a, b) in [
        (PI / 4.0, PI / 6.0), // the paper's Figs 3, 4 and 7
        (0.0, 0.0),
        (PI, 0.0),
        (4.0, -0.4),
        (2.0, 1.2),
        (5.5, -1.3),
        (1.0, 23.44f64.to_radians()),
    ] {
        v.push(unit_from_angles(a, b).unwrap());
    }
    v
}

#[test]
fn srp_only_optimum_is_the_grid_maximum_and_minimum() {
    for s in suns() {
        for sign in [Max, Min] {
            let n = srp_only_optimum(&s, sign).unwrap();
            assert!((n.norm() - 1.0).abs() < 1e-14);
            assert!(s.dot(&n) >= 0.0, "sun-facing (eq 11)");
            let sg = sign.sign();
            let got = sg * srp_h(&n, &s);
            let (best, _) = grid_max(|m| sg * srp_h(m, &s));
            // the analytic value is never beaten, and the refined grid gets within 1e-9 a0
            assert!(got >= best - 1e-12, "{s:?} {sign:?}: {got} < grid {best}");
            assert!(got - best < 1e-9, "{s:?} {sign:?}: {got} vs grid {best}");
            // "−" root maximum (a_h > 0, β_N < 0), "+" root minimum (a_h < 0, β_N > 0)
            assert!(sg * n.z < 0.0 && got > 0.0);
        }
    }
}

#[test]
fn srp_only_optimum_equals_printed_eq24() {
    for s in suns() {
        let (asun, bsun) = angles_from_unit(&s).unwrap();
        let t = bsun.tan();
        for (sign, root) in [(Max, -1.0), (Min, 1.0)] {
            let beta = ((3.0 * t + root * (9.0 * t * t + 8.0).sqrt()) / 4.0).atan();
            let printed = unit_from_angles(asun, beta).unwrap(); // α_N = α⊙ (eq 24)
            assert!((srp_only_optimum(&s, sign).unwrap() - printed).norm() < 1e-12);
        }
        // eq 23 is a stationary point of eq 19 in β_N for any fixed α_N (eq 22), and α_N = α⊙
        // a stationary point in α_N (eq 21b): central differences of a_h vanish there
        let n = srp_only_optimum(&s, Max).unwrap();
        let (an, bn) = angles_from_unit(&n).unwrap();
        let h = 1e-6;
        let eq19 = |a: f64, b: f64| {
            let x = bsun.cos() * b.cos() * (asun - a).cos() + bsun.sin() * b.sin();
            -b.sin() * x * x
        };
        assert!(((eq19(an + h, bn) - eq19(an - h, bn)) / (2.0 * h)).abs() < 1e-8);
        assert!(((eq19(an, bn + h) - eq19(an, bn - h)) / (2.0 * h)).abs() < 1e-8);
        // eq 21b omits α_N = α⊙ + π: eq 20 vanishes there too (the flipped plate)
        for b in [-1.0, -0.3, 0.4] {
            let g = (eq19(asun + PI + h, b) - eq19(asun + PI - h, b)) / (2.0 * h);
            assert!(g.abs() < 1e-8, "α⊙ + π is stationary in α_N");
        }
    }
}

#[test]
fn srp_only_limits_at_sun_on_the_orbit_normal_eq25_corrected() {
    // Sun on +ĥ: max a_h = 0 (edge-on, β_N = 0), min a_h = −a0 at β_N = π/2.
    let up = Vec3::z();
    let nmax = srp_only_optimum(&up, Max).unwrap();
    assert!(nmax.z.abs() < 1e-15 && srp_h(&nmax, &up).abs() < 1e-15);
    assert!(
        (nmax - Vec3::y()).norm() < 1e-15,
        "the documented choice n̂ (no drag)"
    );
    let nmin = srp_only_optimum(&up, Min).unwrap();
    assert!((nmin - Vec3::z()).norm() < 1e-15 && (srp_h(&nmin, &up) + 1.0).abs() < 1e-15);
    // Sun on −ĥ: max a_h = a0 at β_N = −π/2, min a_h = 0 at β_N = 0.
    let down = -Vec3::z();
    let nmax = srp_only_optimum(&down, Max).unwrap();
    assert!((nmax + Vec3::z()).norm() < 1e-15 && (srp_h(&nmax, &down) - 1.0).abs() < 1e-15);
    let nmin = srp_only_optimum(&down, Min).unwrap();
    assert!(nmin.z.abs() < 1e-15 && srp_h(&nmin, &down).abs() < 1e-15);
    // and the limits are continuous: β⊙ → ±π/2 from inside (eqs 42–45)
    for (b, sign, expect_beta) in [
        (FRAC_PI_2 - 1e-7, Max, 0.0),
        (FRAC_PI_2 - 1e-7, Min, FRAC_PI_2),
        (-FRAC_PI_2 + 1e-7, Max, -FRAC_PI_2),
        (-FRAC_PI_2 + 1e-7, Min, 0.0),
    ] {
        let n = srp_only_optimum(&unit_from_angles(0.3, b).unwrap(), sign).unwrap();
        assert!((angles_from_unit(&n).unwrap().1 - expect_beta).abs() < 1e-6);
    }
    // grid check of the same four values
    for (s, sign, val) in [
        (up, Max, 0.0),
        (up, Min, 1.0),
        (down, Max, 1.0),
        (down, Min, 0.0),
    ] {
        let sg = sign.sign();
        let (best, _) = grid_max(|m| sg * srp_h(m, &s));
        assert!((best - val).abs() < 1e-9);
    }
}

#[test]
fn srp_only_optimum_has_positive_a_t_only_with_the_sun_behind() {
    // Correction to §IV: eq 24 satisfies a_t ≥ 0 (eq 18) iff cos α⊙ ≤ 0, i.e. for
    // π/2 ≤ α⊙ ≤ 3π/2 — the printed "0 < α⊙ < π/2" range has a_t < 0 throughout.
    for k in 0..72 {
        let a = k as f64 * 5f64.to_radians() + 0.001;
        for b in [-1.0, -0.2, 0.0, 0.5, 1.3] {
            let s = unit_from_angles(a, b).unwrap();
            for sign in [Max, Min] {
                let n = srp_only_optimum(&s, sign).unwrap();
                let at = flat_plate_srp(1.0, &n, &s).unwrap().x;
                assert_eq!(at >= 0.0, a.cos() <= 0.0, "α⊙ = {a}, β⊙ = {b}");
                if a > 0.0 && a < FRAC_PI_2 {
                    assert!(at < 0.0, "the printed range is infeasible");
                }
            }
        }
    }
}

/// a_aero,h / (½ρv²A/m) (eq 29).
fn aero_h(n: &Vec3, g: &FreeMolecular) -> f64 {
    g.coefficient_vector(n, &Vec3::x()).z
}

#[test]
fn aero_only_optimum_is_the_grid_maximum_and_the_paper_angle() {
    let (a, b) = aero_only_optimum(&GAS, Max).unwrap();
    assert_eq!(a, 0.0);
    // |β_N| = 36.03° (given to 0.01°: ±0.005°); β_N < 0 is the maximum at α_N = 0
    assert!((b.to_degrees() + 36.03).abs() < 0.005, "{}", b.to_degrees());
    // the paper's "angle of attack of about ±54°" is 90° − |β_N|
    assert!((90.0 - b.abs().to_degrees() - 54.0).abs() < 0.05);
    let n = unit_from_angles(a, b).unwrap();
    let (best, _) = grid_max(|m| aero_h(m, &GAS));
    assert!(aero_h(&n, &GAS) >= best - 1e-12 && aero_h(&n, &GAS) - best < 1e-9);
    // the minimum, and α_N = π with −β_N is the same plate (same acceleration)
    let (_, bm) = aero_only_optimum(&GAS, Min).unwrap();
    assert!((bm + b).abs() < 1e-15);
    let flipped = unit_from_angles(PI, -b).unwrap();
    assert!(
        (GAS.coefficient_vector(&flipped, &Vec3::x()) - GAS.coefficient_vector(&n, &Vec3::x()))
            .norm()
            < 1e-15
    );
    // eq 30b / 51 as printed agrees for the paper's parameters
    let (e1, e2) = (GAS.eps1(), GAS.eps2());
    let chi =
        (9.0 * e2 * (288.0 * e2.powi(4) - 33.0 * e2 * e2 * e1 * e1 + 96.0 * e1.powi(4)).sqrt()
            / (135.0 * e2 * e2 * e1 - 16.0 * e1.powi(3)))
        .atan();
    let x = 2.0 / (9.0 * e2)
        * (-e1 + (2.0 * (9.0 * e2 * e2 + 2.0 * e1 * e1)).sqrt() * (chi / 3.0).cos());
    assert!((x - b.cos()).abs() < 1e-12);
}

#[test]
fn eq52_needs_the_two_argument_arctangent() {
    // σ_n = σ_t = 0.99, v_b/v = 0.1: 16ε1² > 135ε2², the printed arctan gives cos β_N > 1
    for (sn, st, vb) in [
        (0.99, 0.99, 0.1),
        (1.0, 0.95, 0.3),
        (0.2, 0.1, 0.5),
        (1.0, 1.0, 0.2),
    ] {
        let g = FreeMolecular::new(sn, st, vb).unwrap();
        let (e1, e2) = (g.eps1(), g.eps2());
        let (a, b) = aero_only_optimum(&g, Max).unwrap();
        let n = unit_from_angles(a, b).unwrap();
        let (best, _) = grid_max(|m| aero_h(m, &g));
        assert!(
            aero_h(&n, &g) >= best - 1e-12 && aero_h(&n, &g) - best < 1e-9,
            "{sn} {st} {vb}"
        );
        if e2 > 0.0 && 16.0 * e1 * e1 > 135.0 * e2 * e2 {
            let chi = (9.0
                * e2
                * (288.0 * e2.powi(4) - 33.0 * e2 * e2 * e1 * e1 + 96.0 * e1.powi(4)).sqrt()
                / (135.0 * e2 * e2 * e1 - 16.0 * e1.powi(3)))
            .atan();
            let printed = 2.0 / (9.0 * e2)
                * (-e1 + (2.0 * (9.0 * e2 * e2 + 2.0 * e1 * e1)).sqrt() * (chi / 3.0).cos());
            assert!(printed > 1.0, "printed eq 52 gives cos β_N = {printed}");
            assert!((aero_only_cos_beta(e1, e2).unwrap() - b.cos()).abs() < 1e-12);
        }
    }
    let none = FreeMolecular::new(1.0, 1.0, 0.0).unwrap();
    assert!(matches!(
        aero_only_optimum(&none, Max),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "vb_over_v"
    ));
    // the extremum is an enum now; a sign given as an integer is checked where it is converted
    assert_eq!(Extremum::from_sign("sign", 1).unwrap(), Max);
    assert_eq!(Extremum::from_sign("sign", -1).unwrap(), Min);
    for bad in [0, 2] {
        assert!(matches!(
            Extremum::from_sign("sign", bad),
            Err(SailError::InvalidArgument { ref name, .. }) if name == "sign"
        ));
    }
}

#[test]
fn aero_tangential_is_nonpositive_and_zero_only_at_zero_angle_of_attack() {
    // eqs 32–34: a_t ≤ 0 everywhere, = 0 iff cos α_N cos β_N = 0
    for i in 0..=72 {
        for j in 0..=36 {
            let (a, b) = (i as f64 * TAU / 72.0, -FRAC_PI_2 + j as f64 * PI / 36.0);
            let n = unit_from_angles(a, b).unwrap();
            let at = GAS.coefficient_vector(&n, &Vec3::x()).x;
            assert!(at <= 0.0);
            assert_eq!(
                at.abs() < 1e-15,
                (a.cos() * b.cos()).abs() < 1e-15,
                "{a} {b}"
            );
        }
    }
}

#[test]
fn no_drag_solution_is_the_best_normal_perpendicular_to_t() {
    let plate = FlatPlate::new(2e-4, 25.79, GAS).unwrap();
    for s in suns()
        .into_iter()
        .chain([Vec3::x(), Vec3::new(1.0, 0.0, 1.0).normalize(), Vec3::z()])
    {
        let (asun, bsun) = angles_from_unit(&s).unwrap();
        for sign in [Max, Min] {
            let sg = sign.sign();
            let n = no_drag_solution(&s, sign).unwrap();
            assert!(
                n.x.abs() < 1e-15 && (n.norm() - 1.0).abs() < 1e-15,
                "α_N = π/2 or 3π/2"
            );
            assert!(s.dot(&n) >= -1e-15, "sun-facing");
            // zero drag and lift, a_t = 0: always feasible
            let acc = plate.acceleration(&n, &s, 3.614e-14, 7504.0).unwrap();
            assert!(acc.x.abs() < 1e-20);
            assert!(
                plate
                    .aero_acceleration(&n, 3.614e-14, 7504.0)
                    .unwrap()
                    .norm()
                    < 1e-25
            );
            // best over the great circle N ⊥ t̂ (1-D grid, refined)
            let f = |phi: f64| sg * srp_h(&Vec3::new(0.0, phi.cos(), phi.sin()), &s);
            let mut best = f64::NEG_INFINITY;
            let mut arg = 0.0;
            for k in 0..36000 {
                let phi = k as f64 * TAU / 36000.0;
                if f(phi) > best {
                    best = f(phi);
                    arg = phi;
                }
            }
            for k in -2000..=2000 {
                let phi = arg + k as f64 * 1e-7;
                best = best.max(f(phi));
            }
            let got = sg * srp_h(&n, &s);
            assert!(
                got >= best - 1e-13 && got - best < 1e-10,
                "{s:?}: {got} vs {best}"
            );
            // eq 23 with α_N = π/2 or 3π/2 (cos(α⊙ − α_N) = ±sin α⊙) where defined
            let bcos = asun.sin() * if n.y >= 0.0 { 1.0 } else { -1.0 };
            if bcos.abs() > 1e-6 && bsun.abs() < FRAC_PI_2 - 1e-6 {
                let t = bsun.tan();
                let root = -sg;
                let tb = (3.0 * t + root * (9.0 * t * t + 8.0 * bcos * bcos).sqrt()) / (4.0 * bcos);
                let beta = angles_from_unit(&n).unwrap().1;
                assert!(
                    (beta - tb.atan()).abs() < 1e-10,
                    "eq 23: {beta} vs {}",
                    tb.atan()
                );
            }
        }
    }
}

#[test]
fn with_the_sun_ahead_the_constrained_optimum_is_the_nds() {
    // §IV: for −π/2 < α⊙ < π/2 the best feasible (a_t ≥ 0, eq 18) attitude is the NDS, at any
    // altitude. Checked on a grid with SRP + drag at 700 km (½ρv²A/m = 2.6254e-5 m/s²) and
    // with ten times the density.
    let plate = FlatPlate::new(2e-4, 25.7998, GAS).unwrap();
    for rho in [3.614e-14, 3.614e-13] {
        for (a, b) in [(0.3, 0.2), (-1.2, -0.5), (1.0, 0.4), (0.0, -1.0)] {
            let s = unit_from_angles(a, b).unwrap();
            for sign in [Max, Min] {
                let sg = sign.sign();
                let nds = no_drag_solution(&s, sign).unwrap();
                let nds_val = sg * plate.acceleration(&nds, &s, rho, 7504.3).unwrap().z;
                let step = 1f64.to_radians();
                let mut best = f64::NEG_INFINITY;
                for i in 0..360 {
                    for j in 0..=180 {
                        let n = unit_from_angles(i as f64 * step, -FRAC_PI_2 + j as f64 * step)
                            .unwrap();
                        let acc = plate.acceleration(&n, &s, rho, 7504.3).unwrap();
                        if acc.x >= 0.0 {
                            best = best.max(sg * acc.z);
                        }
                    }
                }
                assert!(
                    nds_val >= best - 1e-15,
                    "α⊙ = {a}: NDS {nds_val} < grid {best}"
                );
            }
        }
    }
}

/// Principal cube root of a complex number (re, im).
fn cbrt_c(re: f64, im: f64) -> (f64, f64) {
    let r = re.hypot(im).cbrt();
    let t = im.atan2(re) / 3.0;
    (r * t.cos(), r * t.sin())
}

#[test]
fn eq49_cardano_form_equals_eq51() {
    // eqs 49–50 with the complex square root of the negative discriminant, principal roots:
    // the imaginary parts cancel and the real part is eq 51's root (checked, not corrected)
    for (sn, st, vb) in [(0.8, 0.8, 0.05), (0.5, 0.3, 0.2), (0.9, 0.6, 0.01)] {
        let g = FreeMolecular::new(sn, st, vb).unwrap();
        let (e1, e2) = (g.eps1(), g.eps2());
        let disc = -288.0 * e2.powi(4) + 33.0 * e2 * e2 * e1 * e1 - 96.0 * e1.powi(4);
        assert!(disc < 0.0);
        let (ar, ai) = cbrt_c(
            135.0 * e2 * e2 * e1 - 16.0 * e1.powi(3),
            9.0 * e2 * (-disc).sqrt(),
        );
        // 4·2^(1/3)(9ε2² + 2ε1²)/A + 2^(2/3)A
        let k = 4.0 * 2f64.cbrt() * (9.0 * e2 * e2 + 2.0 * e1 * e1);
        let a2 = ar * ar + ai * ai;
        let (inv_r, inv_i) = (ar / a2, -ai / a2);
        let re = (-4.0 * e1 + k * inv_r + 4f64.cbrt() * ar) / (18.0 * e2);
        let im = (k * inv_i + 4f64.cbrt() * ai) / (18.0 * e2);
        assert!(im.abs() < 1e-12, "{im}");
        assert!((re - aero_only_cos_beta(e1, e2).unwrap()).abs() < 1e-12);
    }
}

#[test]
fn sun_above_the_plane_favours_the_downward_push() {
    // §III-A and Fig 3: with β⊙ > 0 the largest upward a_h is smaller than the largest
    // downward one (and the other way round for β⊙ < 0)
    for b in [0.3, PI / 6.0, 1.2] {
        for sgn in [1.0, -1.0] {
            let s = unit_from_angles(0.8, sgn * b).unwrap();
            let up = srp_h(&srp_only_optimum(&s, Max).unwrap(), &s);
            let down = -srp_h(&srp_only_optimum(&s, Min).unwrap(), &s);
            assert!((up < down) == (sgn > 0.0), "{b} {sgn}: {up} {down}");
        }
    }
}
