//! The validity policy of the tensor model (paper 000: the model holds while every facet is lit
//! from the front): `Validity::Error` refusing a back-lit sail with `NotLit` and the number of
//! back-lit facets or cones, `Validity::FacetSum` falling back to the facet-by-facet sum (or
//! `NoFacets` when there are none), `Validity::Unchecked`, and `is_lit` / `back_lit_count`, on
//! shapes whose answer is known independently of the crate: hand-made tensors without regions,
//! the flat plate lit from behind (McInnes' flat-plate model) and the billowed circular sail.

mod common;

use std::f64::consts::FRAC_PI_2;

use common::{assert_close, assert_names, film};
use sail_core::evaluation::tensor_force_moment;
use sail_core::shapes::circular::circular_billowed;
use sail_core::{
    shapes, ForceMoment, Mat3, NormalSet, Optics, Region, Sail, SailError, SailPart, SailTensors,
    SolarPressure, Tensor3, TriangleMesh, Validity, Vec3, AU_M, P_1AU_N_M2,
};

// ---------------------------------------------------------------------------------------------
// Tensors without regions
// ---------------------------------------------------------------------------------------------

#[test]
fn tensors_without_regions_pass_the_check() {
    // A 10 m² flat plate entered by hand: no regions, so nothing to check against.
    let a = 10.0;
    let mut j3 = Tensor3::zeros();
    j3.data[2][2][2] = a;
    let t = SailTensors::from_parts(
        Vec3::new(0.0, 0.0, a),
        Mat3::from_diagonal(&Vec3::new(0.0, 0.0, a)),
        j3,
        Mat3::zeros(),
        Tensor3::zeros(),
        Mat3::zeros(),
        Vec3::zeros(),
        Vec::new(),
    )
    .unwrap();
    assert!(t.regions().is_empty());
    assert!(!t.has_facets());
    let sail = Sail::new(t.clone(), film()).unwrap();
    // even from behind (which would be back-lit for a real plate)
    for r in [
        Vec3::new(0.0, 0.0, -1.0),
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(1.0, 0.0, 0.0),
    ] {
        assert_eq!(t.back_lit_count(&r).unwrap(), 0);
        assert!(t.is_lit(&r).unwrap());
        let model = tensor_force_moment(&t, &film(), &r);
        for v in [Validity::Error, Validity::FacetSum, Validity::Unchecked] {
            let fm = sail.evaluate(&r, AU_M, v).unwrap();
            assert_close(
                "no regions: force",
                &fm.force,
                &(P_1AU_N_M2 * model.force),
                1e-20,
            );
        }
    }
    // a non-finite entry is refused
    let bad = SailTensors::from_parts(
        Vec3::new(0.0, 0.0, f64::NAN),
        Mat3::zeros(),
        Tensor3::zeros(),
        Mat3::zeros(),
        Tensor3::zeros(),
        Mat3::zeros(),
        Vec3::zeros(),
        Vec::new(),
    );
    assert_names(bad, "tensors");
}

// ---------------------------------------------------------------------------------------------
// The back-lit flat plate
// ---------------------------------------------------------------------------------------------

/// Force on a flat plate of area `a` lit on the side with unit normal `n` (pointing at the
/// Sun), Sun-to-sail direction `r`, pressure `p`, written out from McInnes' model (Solar
/// Sailing §2.6): incident momentum p a cos α r̂, minus the specularly reflected momentum
/// ρs p a cos α (r̂ + 2 cos α n̂), minus the recoil of the diffusely reflected
/// (ρ(1 − s) B_lit) and re-emitted ((1 − ρ)(ε_lit B_lit − ε_dark B_dark)/(ε_lit + ε_dark))
/// light along n̂. `lit`/`dark` are the (B, ε) of the lit and the unlit side.
#[allow(clippy::too_many_arguments)] // the physical parameters of one plate, spelled out
fn mcinnes_plate(
    a: f64,
    n: Vec3,
    r: Vec3,
    p: f64,
    (rho, s): (f64, f64),
    lit: (f64, f64),
    dark: (f64, f64),
) -> Vec3 {
    let cos_a = -n.dot(&r);
    assert!(cos_a > 0.0);
    let ((b_l, e_l), (b_d, e_d)) = (lit, dark);
    let incident = p * a * cos_a * r;
    let specular = rho * s * p * a * cos_a * (r + 2.0 * cos_a * n);
    let recoil = p
        * a
        * cos_a
        * (rho * (1.0 - s) * b_l + (1.0 - rho) * (e_l * b_l - e_d * b_d) / (e_l + e_d))
        * n;
    incident - specular - recoil
}

#[test]
fn back_lit_flat_plate() {
    let plate = shapes::flat_plate(10.0).unwrap(); // normal +z
    let o = film();
    let sail = Sail::new(plate.clone(), o).unwrap();
    let p = P_1AU_N_M2;
    // the same plate turned over (normal −z: clockwise seen from +z) with the optics swapped
    let h = 10.0_f64.sqrt() / 2.0;
    let v = vec![
        Vec3::new(-h, -h, 0.0),
        Vec3::new(h, -h, 0.0),
        Vec3::new(h, h, 0.0),
        Vec3::new(-h, h, 0.0),
    ];
    let turned = TriangleMesh::new(v, vec![[0, 2, 1], [0, 3, 2]]).unwrap();
    assert_close(
        "turned plate J1",
        &turned.tensors().unwrap().j1,
        &Vec3::new(0.0, 0.0, -10.0),
        1e-13,
    );
    let swapped = Optics::new(o.rho, o.s, o.b_back, o.b_front, o.eps_back, o.eps_front).unwrap();
    let turned = Sail::new(turned.tensors().unwrap(), swapped).unwrap();

    for angle in [0.0_f64, 0.3, 1.2] {
        // Sun behind the plate (on −z), at `angle` from the normal
        let r = Vec3::new(angle.sin(), 0.0, angle.cos());
        match sail.evaluate(&r, AU_M, Validity::Error) {
            Err(SailError::NotLit { back_lit, r_hat }) => {
                assert_eq!(back_lit, 1);
                assert_close("NotLit.r_hat", &Vec3::from(r_hat), &r, 1e-15);
            }
            other => panic!("expected NotLit, got {other:?}"),
        }
        assert!(matches!(
            sail.force(&r, AU_M),
            Err(SailError::NotLit { back_lit: 1, .. })
        ));
        assert_eq!(plate.back_lit_count(&r).unwrap(), 1);

        let want = mcinnes_plate(
            10.0,
            -Vec3::z(),
            r,
            p,
            (o.rho, o.s),
            (o.b_back, o.eps_back),
            (o.b_front, o.eps_front),
        );
        // a handful of flops on numbers of size p·a: 1e-12 relative is ample
        let tol = 1e-12 * p * 10.0;
        let fm = sail.evaluate(&r, AU_M, Validity::FacetSum).unwrap();
        assert_close(
            &format!("FacetSum force at {angle} rad"),
            &fm.force,
            &want,
            tol,
        );
        assert_close(
            "FacetSum moment (centroid at the origin)",
            &fm.moment,
            &Vec3::zeros(),
            tol,
        );
        // the force pushes away from the Sun (+z) and is not the front side's force
        assert!(fm.force.z > 0.0);
        let front = mcinnes_plate(
            10.0,
            -Vec3::z(),
            r,
            p,
            (o.rho, o.s),
            (o.b_front, o.eps_front),
            (o.b_back, o.eps_back),
        );
        assert!((front - want).norm() > 1e3 * tol);

        let t = turned.evaluate(&r, AU_M, Validity::Error).unwrap();
        assert_close("turned plate, swapped optics", &t.force, &want, tol);
        assert_close("turned plate moment", &t.moment, &Vec3::zeros(), tol);
    }

    // the ideal sail seen from behind: F = 2 p A cos²α along the back normal (+z)
    let ideal = Sail::new(plate, Optics::ideal()).unwrap();
    let r = Vec3::new(0.6, 0.0, 0.8);
    let f = ideal.evaluate(&r, AU_M, Validity::FacetSum).unwrap().force;
    assert_close(
        "ideal, back-lit",
        &f,
        &Vec3::new(0.0, 0.0, 2.0 * p * 10.0 * 0.64),
        1e-12 * p * 10.0,
    );
}

#[test]
fn facet_sum_without_facets_is_an_error() {
    // a closed form stripped of its facets: only the normal cone is left
    let t = circular_billowed(10.0, -0.1)
        .unwrap()
        .with_regions(vec![Region {
            normals: NormalSet::Cone {
                axis: Vec3::z(),
                half_angle: 0.1_f64.atan(),
            },
            facets: None,
        }]);
    assert!(!t.has_facets());
    let sail = Sail::new(t, film()).unwrap();
    let back = Vec3::new(0.0, 0.0, 1.0);
    assert_eq!(
        sail.evaluate(&back, AU_M, Validity::FacetSum),
        Err(SailError::NoFacets { part: 0 })
    );
    // lit: the tensor model, no facets needed
    assert!(sail.evaluate(&-back, AU_M, Validity::FacetSum).is_ok());
    // the second part is the one without facets
    let parts = vec![
        SailPart {
            tensors: shapes::flat_plate(1.0).unwrap(),
            optics: film(),
        },
        SailPart {
            tensors: sail.parts()[0].tensors.clone(),
            optics: film(),
        },
    ];
    let two = Sail::from_parts(parts, SolarPressure::default()).unwrap();
    assert_eq!(
        two.evaluate(&back, AU_M, Validity::FacetSum),
        Err(SailError::NoFacets { part: 1 })
    );
}

// ---------------------------------------------------------------------------------------------
// The billowed circular sail (closed form)
// ---------------------------------------------------------------------------------------------

/// Sun-to-sail direction at `beta` from −z, azimuth `phi`.
fn sun_at(beta: f64, phi: f64) -> Vec3 {
    Vec3::new(beta.sin() * phi.cos(), beta.sin() * phi.sin(), -beta.cos())
}

#[test]
fn circular_sail_validity_limit() {
    // α_max = −0.1 (and −0.5, the other branch of the closed forms): concave towards the Sun,
    // normals within atan|α| of +z, so every normal is lit from the front exactly while the
    // sun angle from −z is below 90° − atan|α|.
    for alpha in [-0.1_f64, -0.5] {
        let t = circular_billowed(10.0, alpha).unwrap();
        let sail = Sail::new(t.clone(), film()).unwrap();
        let limit = FRAC_PI_2 - alpha.abs().atan();
        let margin = 1e-6; // max n̂·r̂ = ∓sin(1e-6): far from the 1e-12 lit tolerance either way
        for phi in [0.0, 1.0, 2.5, 4.0, 5.9] {
            let inside = sun_at(limit - margin, phi);
            let outside = sun_at(limit + margin, phi);
            assert!(t.is_lit(&inside).unwrap(), "alpha = {alpha}, phi = {phi}");
            assert!(sail.force(&inside, AU_M).is_ok());
            assert!(!t.is_lit(&outside).unwrap(), "alpha = {alpha}, phi = {phi}");
            assert_eq!(
                t.back_lit_count(&outside).unwrap(),
                1,
                "a cone counts as one"
            );
            assert!(matches!(
                sail.force(&outside, AU_M),
                Err(SailError::NotLit { back_lit: 1, .. })
            ));
        }
        // well inside and well outside
        assert!(sail.force(&sun_at(0.0, 0.0), AU_M).is_ok());
        assert!(sail.force(&sun_at(limit - 0.3, 0.3), AU_M).is_ok());
        assert!(sail.force(&sun_at(FRAC_PI_2, 0.3), AU_M).is_err());
        assert!(sail.force(&Vec3::z(), AU_M).is_err());
    }
}

#[test]
fn circular_sail_facet_sum_fallback() {
    for alpha in [-0.1_f64, -0.5] {
        circular_facet_sum(alpha);
    }
}

fn circular_facet_sum(alpha: f64) {
    let o = film();
    let t = circular_billowed(10.0, alpha).unwrap();
    assert!(
        t.has_facets(),
        "the closed form keeps its quadrature facets"
    );
    let sail = Sail::new(t.clone(), o).unwrap();
    let limit = FRAC_PI_2 - alpha.abs().atan();

    // Tolerance: 24 × 64 Gauss–Legendre nodes on integrands analytic in r (|k|·R₀ ≤ 0.5) and
    // low-degree trigonometric in θ converge to rounding, and the closed forms are good to
    // ~3e-14 (circular.rs). The observed differences are ≤ 1.3e-15 of the scale p·A (force)
    // and p·A·R₀ (moment); 1e-12 of it leaves a margin of several hundred and still sees a
    // 1e-9 relative error in a single closed-form entry.
    let p = P_1AU_N_M2;
    let area = std::f64::consts::PI * 100.0;
    let (f_tol, m_tol) = (1e-12 * p * area, 1e-12 * p * area * 10.0);
    let check = |what: &str, got: &ForceMoment, want: &ForceMoment| {
        assert!(
            got.force
                .iter()
                .chain(got.moment.iter())
                .all(|v| v.is_finite()),
            "{what}: {got:?}"
        );
        let what = format!("alpha = {alpha}, {what}");
        assert_close(&format!("{what}: force"), &got.force, &want.force, f_tol);
        assert_close(&format!("{what}: moment"), &got.moment, &want.moment, m_tol);
    };

    // Just outside the limit only a rim sliver is (barely) back-lit: the fallback is the
    // quadrature of the tensor model, equal to the closed form to quadrature accuracy.
    let r = sun_at(limit + 1e-6, 0.7);
    assert!(matches!(
        sail.force(&r, AU_M),
        Err(SailError::NotLit { back_lit: 1, .. })
    ));
    let fs = sail.evaluate(&r, AU_M, Validity::FacetSum).unwrap();
    let un = sail.evaluate(&r, AU_M, Validity::Unchecked).unwrap();
    check("just outside the limit", &fs, &un);
    // and inside the limit FacetSum is the closed form itself
    let r = sun_at(0.5 * limit, 0.7);
    let fs = sail.evaluate(&r, AU_M, Validity::FacetSum).unwrap();
    assert_eq!(fs, sail.evaluate(&r, AU_M, Validity::Error).unwrap());
    let model = tensor_force_moment(&t, &o, &r);
    let model = ForceMoment {
        force: p * model.force,
        moment: p * model.moment,
    };
    check("lit", &fs, &model);

    // Fully back-lit (Sun behind, on the −z side): the mirror image z → −z of the concave
    // sail is the convex one, α_max = −alpha, lit from the front with the optics swapped.
    // Force is a vector (F = S F'), moment an axial vector (M = −S M'), S = diag(1, 1, −1).
    let swapped = Optics::new(o.rho, o.s, o.b_back, o.b_front, o.eps_back, o.eps_front).unwrap();
    let convex = Sail::new(circular_billowed(10.0, -alpha).unwrap(), swapped).unwrap();
    let s = Mat3::from_diagonal(&Vec3::new(1.0, 1.0, -1.0));
    for (beta, phi) in [(0.0, 0.0), (0.4, 0.2), (0.9 * limit, 2.0)] {
        let r = -sun_at(beta, phi);
        assert!(matches!(
            sail.force(&r, AU_M),
            Err(SailError::NotLit { back_lit: 1, .. })
        ));
        let got = sail.evaluate(&r, AU_M, Validity::FacetSum).unwrap();
        let want = convex.evaluate(&(s * r), AU_M, Validity::Error).unwrap();
        let want = ForceMoment {
            force: s * want.force,
            moment: -(s * want.moment),
        };
        check(&format!("back-lit at {beta} rad"), &got, &want);
    }
}

// ---------------------------------------------------------------------------------------------
// Back-lit counts
// ---------------------------------------------------------------------------------------------

/// Regression: the bounding-cone pre-test once computed its half-angle by `acos(axis·n)`, which
/// is 0 within ~1.5e-8 rad of the axis: a roof folded by ±1e-8 rad seen edge-on (r̂ = +x) has one
/// facet with n̂·r̂ = 1e-8 > LIT_TOLERANCE, which the count must see.
#[test]
fn grazing_back_lit_facet_is_counted() {
    let d = 1e-8;
    let v = vec![
        Vec3::zeros(),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(-1.0, 0.0, -d),
        Vec3::new(1.0, 0.0, -d),
    ];
    let m = TriangleMesh::new(v, vec![[0, 1, 2], [0, 3, 1]]).unwrap();
    let r = Vec3::x();
    let mine = m
        .facets()
        .normals
        .iter()
        .filter(|n| n.dot(&r) > 1e-12)
        .count();
    assert_eq!(mine, 1);
    assert_eq!(m.tensors().unwrap().back_lit_count(&r).unwrap(), mine);
}

#[test]
fn not_lit_counts_back_lit_facets_of_every_part() {
    let parts = vec![
        sail_core::SailPart {
            tensors: shapes::flat_plate(1.0).unwrap(),
            optics: Optics::ideal(),
        },
        sail_core::SailPart {
            tensors: shapes::flat_plate(2.0).unwrap(),
            optics: Optics::ideal(),
        },
    ];
    let sail = Sail::from_parts(parts, sail_core::SolarPressure::default()).unwrap();
    match sail.force(&Vec3::new(0.0, 0.0, 1.0), AU_M) {
        Err(SailError::NotLit { back_lit, .. }) => assert_eq!(back_lit, 2),
        other => panic!("expected NotLit, got {other:?}"),
    }
}

#[test]
fn a_flat_cone_facing_the_sun_exactly_is_lit() {
    // r̂ exactly opposite the cone axis (φ = π) with half-angle 0: every normal faces the Sun
    let t = sail_core::shapes::circular_billowed(10.0, 0.0).unwrap();
    let r = sail_core::Vec3::new(0.0, 0.0, -1.0);
    assert_eq!(t.back_lit_count(&r).unwrap(), 0);
    let sail = sail_core::Sail::new(t, sail_core::Optics::ideal()).unwrap();
    let f = sail.force(&r, sail_core::AU_M).unwrap();
    assert!((f.z + 2.0 * 4.56e-6 * std::f64::consts::PI * 100.0).abs() < 1e-15);
}
