//! Optics coefficients (eqs 1–2) and solar pressure (eq 3, point source), with derivatives.

use sail_core::{Optics, SailError, SolarPressure, AU_M, P_1AU_N_M2, R_SUN_M};

#[test]
fn coefficients_of_the_paper_study() {
    let o = Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap();
    assert!((o.a1() - 1.9).abs() < 1e-15);
    assert!((o.a3() - 0.1).abs() < 1e-15);
    // a2 = B_f(1−s)ρ + (1−ρ)(ε_f B_f − ε_b B_b)/(ε_f + ε_b) = 0 + 0.1·(0.04 − 0.15)/0.35
    assert!((o.a2() - 0.1 * (0.04 - 0.15) / 0.35).abs() < 1e-15);
    let ideal = Optics::ideal();
    assert_eq!((ideal.a1(), ideal.a2(), ideal.a3()), (2.0, 0.0, 0.0));
    // Flipping swaps front and back, twice is the identity.
    assert_eq!(o.flipped().flipped(), o);
    assert_eq!((o.flipped().b_front, o.flipped().eps_back), (0.5, 0.05));
}

#[test]
fn each_bad_field_is_named() {
    let good = [0.9, 1.0, 0.8, 0.5, 0.05, 0.3];
    let names = ["rho", "s", "b_front", "b_back", "eps_front", "eps_back"];
    let bad = [
        [1.1, -0.1, f64::NAN],
        [1.5, -1e-9, f64::INFINITY],
        [-0.1, f64::NAN, -1.0],
        [-0.2, f64::NAN, -5.0],
        [-1e-3, f64::NAN, -1.0],
        [-1.0, f64::NAN, -0.3],
    ];
    for (k, name) in names.iter().enumerate() {
        for &v in &bad[k] {
            let mut p = good;
            p[k] = v;
            let e = Optics::new(p[0], p[1], p[2], p[3], p[4], p[5]).unwrap_err();
            assert!(
                matches!(&e, SailError::InvalidArgument { name: n, .. } if n == name),
                "{name}={v}: {e}"
            );
            assert!(e.to_string().contains(name));
        }
    }
    let e = Optics::new(0.9, 1.0, 0.8, 0.5, 0.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("eps_front, eps_back"));
}

#[test]
fn pressure_models_at_and_away_from_1_au() {
    let ps = SolarPressure::default();
    let fd = SolarPressure::finite_disk(P_1AU_N_M2).unwrap();
    assert_eq!(ps.pressure(AU_M).unwrap(), P_1AU_N_M2);
    assert!((fd.pressure(AU_M).unwrap() - P_1AU_N_M2).abs() < 1e-15 * P_1AU_N_M2);
    assert!((ps.pressure(2.0 * AU_M).unwrap() - P_1AU_N_M2 / 4.0).abs() < 1e-20);
    // Far from the Sun the disk is a point: at 1 AU vs 10 AU the two agree to (R_s/r)² ~ 2e-5.
    let r = 10.0 * AU_M;
    assert!((fd.pressure(r).unwrap() / ps.pressure(r).unwrap() - 1.0).abs() < 3e-5);
    // Close in, the finite disk gives less than the point source (limb at grazing angles):
    // at the solar surface g = 1 against the point-source 3x/2 = 1.5 (x = 1), ratio 2/3.
    let near = R_SUN_M * (1.0 + 1e-12);
    let ratio = fd.pressure(near).unwrap() / ps.pressure(near).unwrap();
    assert!(
        (ratio - 2.0 / 3.0).abs() < 1e-4,
        "ratio at the surface {ratio}"
    );
}

#[test]
fn pressure_derivatives_match_central_differences() {
    for p in [
        SolarPressure::default(),
        SolarPressure::finite_disk(4.56e-6).unwrap(),
    ] {
        for r in [1.5 * R_SUN_M, 5.0 * R_SUN_M, 0.3 * AU_M, AU_M, 5.2 * AU_M] {
            let h = 1e-5 * r;
            let fd = (p.pressure(r + h).unwrap() - p.pressure(r - h).unwrap()) / (2.0 * h);
            let d = p.derivative(r).unwrap();
            // central difference error ~ (h²/6)P''' ~ 1e-10 relative; rounding ~ ε/1e-5 ~ 1e-11
            assert!((fd - d).abs() < 1e-8 * d.abs(), "{p:?} at {r}: {d} vs {fd}");
        }
    }
}

#[test]
fn bad_distances_and_pressures_are_named() {
    let p = SolarPressure::default();
    for r in [R_SUN_M, 0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = p.pressure(r).unwrap_err();
        assert!(e.to_string().contains("distance_m"), "{e}");
        assert!(p.derivative(r).is_err());
    }
    for v in [0.0, -1.0, f64::NAN] {
        assert!(SolarPressure::point_source(v)
            .unwrap_err()
            .to_string()
            .contains("p_1au_n_m2"));
        assert!(SolarPressure::finite_disk(v).is_err());
    }
}
