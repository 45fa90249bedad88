//! Generalized centres of pressure (paper 000 §II.C, eqs 63–72), as corrected, and the
//! reduced 9-constant moment (eq 33) against the full tensors.

mod common;

use common::study_optics;
use sail_core::shapes::circular::circular_billowed;
use sail_core::shapes::{flat_rectangle, four_quadrant, quadrant};
use sail_core::{Sail, SailTensors, Validity, Vec3, AU_M};

/// Largest relative moment error of the reduced model over lit directions (sun angle < 60°).
fn reduced_moment_error(t: &SailTensors) -> f64 {
    let c = t.centres_of_pressure().unwrap();
    let full = Sail::new(t.clone(), study_optics()).unwrap();
    let red = Sail::new(t.reduced(&c), study_optics()).unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..12 {
        for j in 0..12 {
            let (a, d) = (
                i as f64 * 5.0_f64.to_radians(),
                j as f64 * 30.0_f64.to_radians(),
            );
            let r = Vec3::new(-d.cos() * a.sin(), -d.sin() * a.sin(), -a.cos());
            let m = full.evaluate(&r, AU_M, Validity::Unchecked).unwrap().moment;
            let mr = red.evaluate(&r, AU_M, Validity::Unchecked).unwrap().moment;
            let f = full.evaluate(&r, AU_M, Validity::Unchecked).unwrap().force;
            // relative to |F| times the sail size, so directions with M ≈ 0 do not blow up
            worst = worst.max((m - mr).norm() / (f.norm() * t.area_m2().sqrt()));
        }
    }
    worst
}

#[test]
fn flat_square_about_corner_eqs_63_65_corrected() {
    let l = 20.0;
    let t = flat_rectangle(l, l, Vec3::new(l / 2.0, l / 2.0, 0.0)).unwrap();
    let c = t.centres_of_pressure().unwrap();
    let half = Vec3::new(l / 2.0, l / 2.0, 0.0);
    // eq 63 prints R_L = 0; with L_31 = L_32 = l³/2 the exact solution is (l/2, l/2, 0).
    assert!((c.r_l - half).norm() < 1e-12 * l, "R_L = {:?}", c.r_l);
    assert!(c.r_l.norm() > 1.0, "the printed R_L = 0 would pass");
    assert!(c.residual_l < 1e-14);
    // eqs 64-65: (l/2)(1, 1, σ); the SVD minimum-norm solution takes σ = 0 and reports rank 2.
    assert!((c.r_k2 - half).norm() < 1e-12 * l && (c.r_k3 - half).norm() < 1e-12 * l);
    assert_eq!((c.rank_k2, c.rank_k3), (2, 2));
    assert!(c.residual_k2 < 1e-14 && c.residual_k3 < 1e-14);
    assert!(reduced_moment_error(&t) < 1e-14);
}

#[test]
fn circular_sail_eqs_66_68_corrected() {
    for &(r0, a) in &[(10.0_f64, -0.1_f64), (10.0, -0.5), (4.0, 0.3)] {
        let t = circular_billowed(r0, a).unwrap();
        let c = t.centres_of_pressure().unwrap();
        let (x, s) = (a * a, (1.0 + a * a).sqrt());
        // eq 66 as printed has the opposite sign.
        let printed_66 =
            r0 * (6.0 - 5.0 * x - s * (6.0 - 8.0 * x + x * x)) / (5.0 * a * (2.0 + (x - 2.0) * s));
        assert!(
            (c.r_k2.z + printed_66).abs() < 1e-9 * printed_66.abs(),
            "α={a}: R_K2z {} vs −eq66 {}",
            c.r_k2.z,
            -printed_66
        );
        // eq 67 is right.
        let eq67 = r0 / (4.0 * a) * (2.0 * x - 2.0 - x * x / (x - x.ln_1p()));
        assert!(
            (c.r_k3.z - eq67).abs() < 1e-9 * eq67.abs(),
            "α={a}: R_K3z {} vs eq67 {eq67}",
            c.r_k3.z
        );
        // eq 68 prints −R0α/4; eq 35 gives +R0α/4, and the moment-exact fit gives R_L = 0 with
        // λ = πR0³α/4 (L is isotropic).
        assert!((c.r_l.z - r0 * a / 4.0).abs() < 1e-12 * r0);
        assert!(c.r_l_iso.norm() < 1e-12 * r0);
        assert!(
            (c.lambda_l - std::f64::consts::PI * r0.powi(3) * a / 4.0).abs() < 1e-12 * r0.powi(3)
        );
        assert!(c.r_k2.x.abs() + c.r_k2.y.abs() + c.r_k3.x.abs() + c.r_k3.y.abs() < 1e-9 * r0);
        assert!(c.residual_k2 < 1e-12 && c.residual_k3 < 1e-12 && c.residual_l_iso < 1e-12);
        assert!(c.residual_l > 0.5, "without λ the L fit cannot be exact");
        assert!(reduced_moment_error(&t) < 1e-13, "α={a}");
    }
}

#[test]
fn four_quadrant_eqs_69_72_corrected() {
    let t = four_quadrant(100.0, 0.04).unwrap();
    let c = t.centres_of_pressure().unwrap();
    // eq 70: R_K2 = (0, 0, −88.54), printed to 4 digits.
    assert!((c.r_k2.z + 88.54).abs() < 0.005, "R_K2z = {}", c.r_k2.z);
    // eq 71: R_L = (0, 0, −1.7801).
    assert!((c.r_l.z + 1.7801).abs() < 0.00005, "R_L z = {}", c.r_l.z);
    // eq 72 prints +89.15; the fit gives −89.155 (K3_123 = +8900 with J3_223 = +99.8 fixes the sign).
    assert!((c.r_k3.z + 89.155).abs() < 0.001, "R_K3z = {}", c.r_k3.z);
    assert!(
        (c.r_k3.z - 89.15).abs() > 100.0,
        "the printed sign would pass"
    );
    for v in [c.r_k2, c.r_l, c.r_k3] {
        assert!(v.x.abs() < 1e-9 && v.y.abs() < 1e-9);
    }
    // With the isotropic term the 9-constant moment is exact for this sail.
    assert!(c.residual_k2 < 1e-12 && c.residual_k3 < 1e-12 && c.residual_l_iso < 1e-12);
    assert!(reduced_moment_error(&t) < 1e-13);
}

#[test]
fn single_quadrant_reduction_is_approximate_and_reported() {
    // An asymmetric part: eq 33 is only approximate, and the residuals say so.
    let t = quadrant(100.0, 0.04).unwrap();
    let c = t.centres_of_pressure().unwrap();
    assert!(c.residual_k2 > 1e-3 && c.residual_k3 > 1e-3, "{c:?}");
    let err = reduced_moment_error(&t);
    assert!(err > 1e-4, "reduced moment error {err:e} should be visible");
}
