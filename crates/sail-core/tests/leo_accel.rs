//! Accelerations: free-molecular flat plate (eqs 4–10), SRP flat plate (eqs 11–14), and the
//! tensor-sail aerodynamics against the facet-by-facet sum.

mod common;

use common::GAS;
use sail_core::leo::aero::{FreeMolecular, TensorAero};
use sail_core::leo::srp::{area_to_mass_from_a0, characteristic_acceleration, flat_plate_srp};
use sail_core::leo::FlatPlate;
use sail_core::orbit::frames::unit_from_angles;
use sail_core::{shapes, SailError, Validity, Vec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

fn grid() -> impl Iterator<Item = (f64, f64)> {
    (0..48).flat_map(|i| {
        (0..=24).map(move |j| {
            (
                i as f64 * TAU / 48.0 + 0.013,
                -FRAC_PI_2 + j as f64 * PI / 24.0,
            )
        })
    })
}

/// Eq 10 exactly as printed, per unit ½ρv²A/m, in t,n,h.
fn eq10(a: f64, b: f64, g: &FreeMolecular) -> Vec3 {
    let (sn, st, vb) = (g.sigma_n, g.sigma_t, g.vb_over_v);
    let (ca, sa, cb, sb) = (a.cos(), a.sin(), b.cos(), b.sin());
    let k = sn * vb + (2.0 - sn - st) * ca.abs() * cb;
    Vec3::new(
        -2.0 * ca.abs() * cb * (st + sn * vb * ca.abs() * cb + (2.0 - sn - st) * ca * ca * cb * cb),
        -2.0 * ca * cb * cb * sa * k,
        -2.0 * ca * cb * sb * k,
    )
}

/// An independent derivation: momentum exchange of molecules arriving at −v t̂ on the
/// windward face n_w, re-emitted with normal speed (1 − σ_n) v cos ζ + σ_n v_b and tangential
/// speed (1 − σ_t) of the incident one; force per unit ½ρv²A.
fn momentum_exchange(n: &Vec3, t: &Vec3, g: &FreeMolecular) -> Vec3 {
    let c = t.dot(n);
    if c == 0.0 {
        return Vec3::zeros();
    }
    let nw = c.signum() * n; // face the flow hits
    let cz = c.abs();
    let vin = -t; // unit speed
    let tang = vin - vin.dot(&nw) * nw;
    let vout = ((1.0 - g.sigma_n) * cz + g.sigma_n * g.vb_over_v) * nw + (1.0 - g.sigma_t) * tang;
    // mass flux ρ v cos ζ per area; force on the plate = flux × (v_in − v_out); / (½ρv²)
    2.0 * cz * (vin - vout)
}

#[test]
fn aero_vector_form_equals_eq10_drag_plus_lift_and_momentum_exchange() {
    let t = Vec3::x();
    for (a, b) in grid() {
        let n = unit_from_angles(a, b).unwrap();
        let v = GAS.coefficient_vector(&n, &t);
        assert!((v - eq10(a, b, &GAS)).norm() < 1e-14, "eq 10 at {a} {b}");
        let (drag, lift) = GAS.drag_and_lift(&n, &t);
        assert!((v - drag - lift).norm() < 1e-14);
        // eq 5 magnitudes, eq 8 direction of lift (⊥ t̂), drag along −t̂
        let cz = t.dot(&n).abs();
        assert!((drag.norm() - GAS.drag_coefficient(cz)).abs() < 1e-14);
        assert!((lift.norm() - GAS.lift_coefficient(cz)).abs() < 1e-14);
        assert!(lift.dot(&t).abs() < 1e-14 && drag.dot(&t) <= 0.0);
        assert!((v - momentum_exchange(&n, &t, &GAS)).norm() < 1e-14);
        // same plate for N and −N (eq 10)
        assert!((v - GAS.coefficient_vector(&(-n), &t)).norm() < 1e-15);
    }
}

#[test]
fn flat_plate_aero_is_half_rho_v2_area_to_mass_times_coefficients() {
    let plate = FlatPlate::new(2e-4, 25.79, GAS).unwrap();
    let n = unit_from_angles(0.4, -0.6).unwrap();
    let (rho, v) = (3.614e-14, 7504.0);
    let a = plate.aero_acceleration(&n, rho, v).unwrap();
    let q = 0.5 * rho * v * v * 25.79;
    assert!((a - q * eq10(0.4, -0.6, &GAS)).norm() < 1e-15 * q);
    // the relative-velocity form with v along t̂ is the same; a rotated flow rotates it
    let ar = plate
        .aero_acceleration_relative(&n, rho, &Vec3::new(v, 0.0, 0.0))
        .unwrap();
    assert!((a - ar).norm() < 1e-20);
    assert_eq!(
        plate.aero_acceleration(&n, rho, 0.0).unwrap(),
        Vec3::zeros()
    );
    assert!(matches!(
        plate.aero_acceleration(&n, -1.0, v),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "density"
    ));
    assert!(matches!(
        plate.aero_acceleration(&n, rho, f64::NAN),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "speed"
    ));
    assert!(matches!(
        plate.aero_acceleration(&Vec3::zeros(), rho, v),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "normal"
    ));
    for (sn, st, vb, bad) in [
        (1.2, 0.8, 0.05, "sigma_n"),
        (0.8, -0.1, 0.05, "sigma_t"),
        (0.8, 0.8, f64::INFINITY, "vb_over_v"),
    ] {
        let g = FreeMolecular {
            sigma_n: sn,
            sigma_t: st,
            vb_over_v: vb,
        };
        assert!(matches!(
            FlatPlate::new(2e-4, 25.79, g),
            Err(SailError::InvalidArgument { ref name, .. }) if name == bad
        ));
    }
}

#[test]
fn srp_vector_form_equals_eq14_and_the_same_plate_both_ways() {
    let a0 = 2e-4;
    for (i, (a, b)) in grid().enumerate() {
        let n = unit_from_angles(a, b).unwrap();
        let (asun, bsun) = (0.7 + 0.37 * i as f64, -1.2 + (i % 13) as f64 * 0.19);
        let s = unit_from_angles(asun, bsun).unwrap();
        let acc = flat_plate_srp(a0, &n, &s).unwrap();
        let bracket = bsun.cos() * b.cos() * (asun - a).cos() + bsun.sin() * b.sin();
        if s.dot(&n) >= 0.0 {
            // eq 11 holds: eq 14 (and eq 12) exactly
            let d = (acc - (-a0 * bracket * bracket * n)).norm();
            assert!(d < 1e-13 * a0, "{d} {bracket} {}", s.dot(&n));
            // eq 26: a_t = −a0 cos α cos β [..]², ≥ 0 iff N̂·t̂ ≤ 0 (eqs 27–28)
            let at = -a0 * a.cos() * b.cos() * bracket * bracket;
            assert!((acc.x - at).abs() < 1e-13 * a0);
            assert_eq!(acc.x >= 0.0, n.x <= 0.0 || bracket == 0.0);
        }
        // a flat plate: N̂ and −N̂ are the same plate
        assert!((acc - flat_plate_srp(a0, &(-n), &s).unwrap()).norm() < 1e-19);
        // always pushes away from the Sun
        assert!(acc.dot(&s) <= 1e-20);
    }
}

#[test]
fn characteristic_acceleration_eq13_and_the_paper_area_to_mass() {
    let am = area_to_mass_from_a0(2e-4, 0.85, 4.56e-6).unwrap();
    // a0/(2ηP) = 25.7998 m²/kg (the paper prints 25.79, truncated)
    assert!((am - 25.7998).abs() < 5e-5, "{am}");
    assert!((characteristic_acceleration(0.85, 4.56e-6, am).unwrap() - 2e-4).abs() < 1e-18);
    assert!(characteristic_acceleration(1.5, 4.56e-6, am).is_err());
}

fn mass_of(area: f64, area_to_mass: f64) -> f64 {
    area / area_to_mass
}

#[test]
fn tensor_aero_of_a_flat_plate_equals_the_flat_plate_model() {
    let area = 40.0;
    let am = 25.79;
    let plate = FlatPlate::new(2e-4, am, GAS).unwrap();
    let model = TensorAero::new(GAS);
    let base = shapes::flat_plate(area).unwrap();
    for (a, b) in grid() {
        // flat plate rotated so its normal is N; flow along body velocity
        let n = unit_from_angles(a, b).unwrap();
        let rot = rotation_taking_z_to(&n);
        let t = base.rotated(&rot).unwrap();
        for vel in [
            Vec3::new(7500.0, 0.0, 0.0),
            Vec3::new(-3000.0, 6000.0, 1000.0),
        ] {
            let fm = model
                .force_moment(&t, &vel, 1e-12, Validity::Error)
                .unwrap();
            let expect = plate.aero_acceleration_relative(&n, 1e-12, &vel).unwrap();
            let acc = fm.force / mass_of(area, am);
            // facets within the crate's LIT_TOLERANCE (1e-12) of grazing may take either side
            let grazing = 4.0 * 1e-12 * vel.norm_squared() * area * 1e-12 / mass_of(area, am);
            assert!(
                (acc - expect).norm() <= 1e-12 * expect.norm() + grazing,
                "{a} {b}"
            );
            assert!(fm.moment.norm() <= 1e-12 * fm.force.norm() * area.sqrt() + 1e-30);
        }
    }
}

fn rotation_taking_z_to(n: &Vec3) -> sail_core::Mat3 {
    let z = Vec3::z();
    let axis = z.cross(n);
    let s = axis.norm();
    let c = z.dot(n);
    if s < 1e-12 {
        return if c > 0.0 {
            sail_core::Mat3::identity()
        } else {
            sail_core::Mat3::from_diagonal(&Vec3::new(1.0, -1.0, -1.0))
        };
    }
    let k = axis / s;
    let kx = sail_core::math::skew(&k);
    sail_core::Mat3::identity() + s * kx + (1.0 - c) * kx * kx
}

#[test]
fn tensor_aero_of_a_billowed_mesh_equals_its_facet_sum() {
    let mesh = shapes::four_quadrant_mesh(100.0, 0.04, 6, 6).unwrap();
    let t = mesh.tensors().unwrap();
    let t = t.about(&Vec3::new(0.0, 0.0, -3.0)).unwrap(); // a moment point off the surface
    let model = TensorAero::new(GAS);
    let facets = mesh.facets();
    let (rho, speed) = (2.0e-12, 7600.0);
    let mut checked = [0, 0];
    for (a, b) in grid() {
        let d = unit_from_angles(a, b).unwrap();
        let vel = speed * d;
        let reference = model.facet_sum(&facets, &d, &t.reference_point);
        let (fref, mref) = (
            reference.force * rho * speed * speed,
            reference.moment * rho * speed * speed,
        );
        let got = model.force_moment(&t, &vel, rho, Validity::Error);
        if let Err(e) = &got {
            assert!(
                e.to_string().contains("`velocity`"),
                "names the velocity: {e}"
            );
        }
        match got.map_err(|e| e.root().clone()) {
            Ok(fm) => {
                checked[0] += 1;
                assert!((fm.force - fref).norm() <= 1e-11 * fref.norm() + 1e-30);
                assert!((fm.moment - mref).norm() <= 1e-11 * (mref.norm() + 100.0 * fref.norm()));
            }
            Err(SailError::NotLit { back_lit, r_hat }) => {
                checked[1] += 1;
                assert!(back_lit > 0);
                assert!(
                    (Vec3::from(r_hat) + d).norm() < 1e-12,
                    "r_hat is the molecules' direction"
                );
                // the facets really are met from both sides
                let pos = facets.normals.iter().filter(|n| n.dot(&d) > 1e-12).count();
                let neg = facets.normals.iter().filter(|n| n.dot(&d) < -1e-12).count();
                assert!(pos > 0 && neg > 0);
                let fs = model
                    .force_moment(&t, &vel, rho, Validity::FacetSum)
                    .unwrap();
                assert!((fs.force - fref).norm() <= 1e-12 * fref.norm());
                assert!((fs.moment - mref).norm() <= 1e-12 * (mref.norm() + 100.0 * fref.norm()));
                // the tensor formula itself is then wrong (this is why it is refused)
                let un = model
                    .force_moment(&t, &vel, rho, Validity::Unchecked)
                    .unwrap();
                assert!((un.force - fref).norm() > 1e-9 * fref.norm());
            }
            Err(e) => panic!("{e}"),
        }
    }
    assert!(checked[0] > 100 && checked[1] > 10, "{checked:?}");
}

#[test]
fn tensor_aero_validity_without_facets_and_bad_input() {
    let t = shapes::four_quadrant(100.0, 0.04).unwrap(); // quadrature tensors
    let model = TensorAero::new(GAS);
    let grazing = Vec3::new(7500.0, 0.0, 10.0);
    match model.force_moment(&t, &grazing, 1e-12, Validity::FacetSum) {
        Ok(_) | Err(SailError::NoFacets { .. }) => {}
        Err(e) => panic!("{e}"),
    }
    assert!(matches!(
        model.force_moment(&t, &Vec3::zeros(), 1e-12, Validity::Error),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "velocity"
    ));
    assert!(matches!(
        model.force_moment(&t, &Vec3::x(), f64::NAN, Validity::Error),
        Err(SailError::InvalidArgument { ref name, .. }) if name == "density"
    ));
}
