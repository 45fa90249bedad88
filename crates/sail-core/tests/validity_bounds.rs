//! The one-dot validity test of the bounding cones ([`NormalBound`]) against the exact count.
//!
//! The exact count is the one `back_lit_count` has always made: r̂ normalised, then every
//! region's [`NormalSet::count_back_lit`] (the bounding-cone pre-test, then per-facet work).
//! The bounding cones may only short-cut it: wherever a bound proves every facet lit, the
//! exact count must be zero, and the answer of every public entry point (counts, `NotLit`
//! errors, the facet-sum fallback) must be the exact one, bit for bit, for every input —
//! including Sun directions right at the validity limit, where the bounds must not decide.

use proptest::prelude::*;
use sail_core::evaluation::{facet_sum, tensor_force_moment};
use sail_core::math::{rot_z, rotation_error};
use sail_core::surface::{NormalBound, LIT_TOLERANCE};
use sail_core::{
    check, shapes, FacetSet, ForceMoment, Mat3, NormalSet, Optics, Region, Sail, SailError,
    SailPart, SailTensors, SolarPressure, Validity, Vec3, AU_M,
};

// ---------------------------------------------------------------------------------------------
// The reference: the exact count as it was before the bounds existed
// ---------------------------------------------------------------------------------------------

fn exact_tensors(t: &SailTensors, r_hat: &Vec3) -> sail_core::Result<usize> {
    let r = check::unit("r_hat", r_hat)?;
    Ok(t.regions()
        .iter()
        .map(|g| g.normals.count_back_lit(&r))
        .sum())
}

fn exact_sail(s: &Sail, r_hat: &Vec3) -> sail_core::Result<usize> {
    s.parts()
        .iter()
        .map(|p| exact_tensors(&p.tensors, r_hat))
        .sum()
}

/// `Sail::evaluate` as it was: normalise, pressure, exact check, tensor route or facet sum.
fn exact_evaluate(s: &Sail, r_hat: &Vec3, validity: Validity) -> sail_core::Result<ForceMoment> {
    let r = check::unit("r_hat", r_hat)?;
    let p = s.pressure().pressure(AU_M)?;
    if validity == Validity::Error {
        let back = exact_sail(s, &r)?;
        if back > 0 {
            let rr = check::unit("r_hat", &r)?;
            return Err(SailError::NotLit {
                r_hat: [rr.x, rr.y, rr.z],
                back_lit: back,
            });
        }
    }
    let mut out = ForceMoment {
        force: Vec3::zeros(),
        moment: Vec3::zeros(),
    };
    for (idx, part) in s.parts().iter().enumerate() {
        let t = &part.tensors;
        let fm = if validity == Validity::FacetSum && exact_tensors(t, &r)? > 0 {
            if !t.has_facets() {
                return Err(SailError::NoFacets { part: idx });
            }
            let mut acc = ForceMoment {
                force: Vec3::zeros(),
                moment: Vec3::zeros(),
            };
            for f in t.regions().iter().filter_map(|g| g.facets.as_ref()) {
                let fm = facet_sum(f, &part.optics, &r, &t.reference_point);
                acc.force += fm.force;
                acc.moment += fm.moment;
            }
            acc
        } else {
            tensor_force_moment(t, &part.optics, &r)
        };
        out.force += fm.force;
        out.moment += fm.moment;
    }
    out.force *= p;
    out.moment *= p;
    Ok(out)
}

/// Brute force over the normals themselves (no cone at all): back-lit normal samples.
fn brute_force(t: &SailTensors, r_hat: &Vec3) -> usize {
    let r = check::unit("r_hat", r_hat).unwrap();
    t.regions()
        .iter()
        .map(|g| match &g.normals {
            NormalSet::Finite { normals, .. } => {
                normals.iter().filter(|n| n.dot(&r) > LIT_TOLERANCE).count()
            }
            // rim of the cone, densely: the largest n·r̂ over the cone is on its rim
            NormalSet::Cone { axis, half_angle } => {
                let (u, v) = basis(axis);
                let back = (0..2000).any(|k| {
                    let psi = k as f64 * std::f64::consts::TAU / 2000.0;
                    let n = axis * half_angle.cos()
                        + (u * psi.cos() + v * psi.sin()) * half_angle.sin();
                    n.dot(&r) > LIT_TOLERANCE
                });
                usize::from(back)
            }
        })
        .sum()
}

/// Two unit vectors completing `a` (unit) to an orthonormal basis.
fn basis(a: &Vec3) -> (Vec3, Vec3) {
    let t = if a.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let u = a.cross(&t).normalize();
    (u, a.cross(&u).normalize())
}

fn unit_from(theta: f64, phi: f64) -> Vec3 {
    Vec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// The unit vector at angle `angle` from unit `a`, towards azimuth `psi` around it.
fn at_angle(a: &Vec3, angle: f64, psi: f64) -> Vec3 {
    let (u, v) = basis(a);
    a * angle.cos() + (u * psi.cos() + v * psi.sin()) * angle.sin()
}

fn rotation(axis: Vec3, angle: f64) -> Mat3 {
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle).into_inner()
}

fn film() -> Optics {
    Optics::new(0.9, 0.8, 0.8, 0.5, 0.05, 0.3).unwrap()
}

/// Checks every entry point against the reference for one Sun direction.
fn assert_same(s: &Sail, r: &Vec3) {
    for p in s.parts() {
        let t = &p.tensors;
        let exact = exact_tensors(t, r);
        assert_eq!(t.back_lit_count(r), exact, "tensors, r = {r:?}");
        assert_eq!(
            t.is_lit(r),
            exact.clone().map(|n| n == 0),
            "is_lit, r = {r:?}"
        );
        let rr = check::unit("r_hat", r).unwrap();
        if t.normal_bound().proves_lit(&rr) {
            assert_eq!(exact, Ok(0), "merged bound proved lit, r = {r:?}");
            assert_eq!(
                brute_force(t, r),
                0,
                "merged bound vs brute force, r = {r:?}"
            );
        }
        for (g, b) in t.regions().iter().zip(t.region_bounds()) {
            if b.proves_lit(&rr) {
                assert_eq!(g.normals.count_back_lit(&rr), 0, "region bound, r = {r:?}");
            }
        }
    }
    assert_eq!(s.back_lit_count(r), exact_sail(s, r), "sail, r = {r:?}");
    assert_eq!(s.ensure_lit(r).is_ok(), exact_sail(s, r) == Ok(0));
    for v in [Validity::Error, Validity::FacetSum, Validity::Unchecked] {
        assert_eq!(
            s.evaluate(r, AU_M, v),
            exact_evaluate(s, r, v),
            "{v:?}, r = {r:?}"
        );
    }
}

/// Directions around the validity limit of every region and of the merged bound: at the
/// limit angle θ + acos(tol) from each axis, and at steps of 1e-16 … 1e-6 rad either side;
/// perpendicular to single normals, and nudged by an ulp or by the tolerance.
fn limit_directions(s: &Sail, psi: f64) -> Vec<Vec3> {
    let limit = LIT_TOLERANCE.acos();
    let steps = [
        0.0, 1e-16, -1e-16, 1e-14, -1e-14, 1e-12, -1e-12, 1e-10, -1e-10, 5e-9, -5e-9, 1e-8, -1e-8,
        2e-8, -2e-8, 1e-6, -1e-6,
    ];
    let mut out = Vec::new();
    let mut cones = Vec::new();
    for p in s.parts() {
        for g in p.tensors.regions() {
            match &g.normals {
                NormalSet::Cone { axis, half_angle } => cones.push((*axis, *half_angle)),
                NormalSet::Finite { normals, .. } => {
                    for n in normals.iter().step_by((normals.len() / 8).max(1)) {
                        let (u, v) = basis(&n.normalize());
                        let w = u * psi.cos() + v * psi.sin();
                        for e in [0.0, 1e-16, -1e-16, LIT_TOLERANCE, 2.0 * LIT_TOLERANCE] {
                            out.push(w + n * e);
                        }
                    }
                }
            }
        }
        let b = p.tensors.normal_bound();
        if let Some(h) = b.half_angle() {
            cones.push((b.axis(), h));
        }
    }
    if let Some(h) = s.normal_bound().half_angle() {
        cones.push((s.normal_bound().axis(), h));
    }
    for (a, h) in cones {
        for d in steps {
            let angle = h + limit + d;
            if angle <= std::f64::consts::PI {
                out.push(at_angle(&a.normalize(), angle, psi));
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// The threshold: one dot product decides the cone
// ---------------------------------------------------------------------------------------------

#[test]
fn threshold_is_the_largest_dot_over_the_cone() {
    // max over unit n within θ of a of n·r̂ is cos(max(φ − θ, 0)), φ = ∠(a, r̂); so "every n has
    // n·r̂ ≤ tol" ⟺ φ − θ ≥ acos(tol) ⟺ a·r̂ ≤ cos(θ + acos(tol)) (θ + acos(tol) ≤ π)
    let a = unit_from(0.4, 1.1);
    for theta in [0.05_f64, 0.3, 1.0, 1.5] {
        for phi in [0.0_f64, 0.2, 1.0, 2.0, 2.8, std::f64::consts::PI] {
            let r = at_angle(&a, phi, 0.3);
            let (u, v) = basis(&a);
            // sampled over the whole cap: rings of angle t ≤ θ about the axis
            let max = (0..=100)
                .flat_map(|i| (0..720).map(move |k| (theta * i as f64 / 100.0, k)))
                .map(|(t, k)| {
                    let psi = k as f64 * std::f64::consts::TAU / 720.0;
                    let n = a * t.cos() + (u * psi.cos() + v * psi.sin()) * t.sin();
                    n.dot(&r)
                })
                .fold(f64::MIN, f64::max);
            let want = (phi - theta).max(0.0).cos();
            assert!(
                (max - want).abs() < 1e-4,
                "θ {theta} φ {phi}: {max} vs {want}"
            );
        }
    }
}

#[test]
fn bench_sail_is_decided_by_its_bounds() {
    // the four-quadrant sail at the bench's attitude: decided by the Sail's merged cone
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    let sail = Sail::new(t.clone(), film()).unwrap();
    let (a, d) = (0.3_f64, 0.2_f64);
    let r = Vec3::new(-d.cos() * a.sin(), -d.sin() * a.sin(), -a.cos());
    assert!(sail.normal_bound().proves_lit(&r));
    assert!(t.normal_bound().proves_lit(&r));
    assert!(t.region_bounds().iter().all(|b| b.proves_lit(&r)));
    assert_same(&sail, &r);
    // and it stays exact all the way to and past the limit
    for k in 0..2 {
        for r in limit_directions(&sail, 0.27 + k as f64 * 1.57) {
            assert_same(&sail, &r);
        }
    }
}

#[test]
fn closed_form_cones_are_decided_and_exact_at_the_limit() {
    let limit = LIT_TOLERANCE.acos();
    for alpha in [-0.3, -0.1, 0.02, 0.1, 0.5] {
        let t = shapes::circular_billowed(10.0, alpha).unwrap();
        let sail = Sail::new(t.clone(), film()).unwrap();
        let half = alpha.abs().atan();
        // well inside: decided; beyond the limit: not decided (and back-lit)
        let inside = at_angle(&-Vec3::z(), 0.5 * (limit - half), 0.7);
        assert!(sail.normal_bound().proves_lit(&inside), "alpha {alpha}");
        let outside = at_angle(&Vec3::z(), half + limit - 1e-9, 0.7);
        assert!(!sail.normal_bound().proves_lit(&outside));
        assert_eq!(sail.back_lit_count(&outside), Ok(1));
        for k in 0..3 {
            for r in limit_directions(&sail, 0.39 + k as f64 * 2.1) {
                assert_same(&sail, &r);
            }
        }
    }
}

#[test]
fn degenerate_regions_are_never_decided_by_bounds() {
    // a flat closed-form cone (half-angle 0): its exact count depends on ∠(a, r̂) to the ulp,
    // so no bound is used for it
    let flat = shapes::circular_billowed(10.0, 0.0).unwrap();
    assert_eq!(flat.region_bounds()[0].half_angle(), None);
    assert_eq!(flat.normal_bound().half_angle(), None);
    // cones too wide (> π/2 − 1e-3), a non-unit axis, a NaN half-angle: no bound
    let wide = SailTensors::from_facets(FacetSet {
        normals: vec![Vec3::z(), Vec3::x(), -Vec3::x()],
        areas: vec![1.0; 3],
        centroids: vec![Vec3::zeros(); 3],
        exact: true,
    })
    .unwrap();
    assert_eq!(wide.normal_bound().half_angle(), None);
    for normals in [
        NormalSet::Cone {
            axis: 2.0 * Vec3::z(),
            half_angle: 0.1,
        },
        NormalSet::Cone {
            axis: Vec3::z(),
            half_angle: f64::NAN,
        },
        NormalSet::Cone {
            axis: Vec3::z(),
            half_angle: 1.6,
        },
    ] {
        let t = shapes::flat_plate(1.0).unwrap().with_regions(vec![Region {
            normals,
            facets: None,
        }]);
        assert_eq!(t.normal_bound().half_angle(), None);
        let sail = Sail::new(t, film()).unwrap();
        for k in 0..40 {
            let r = unit_from(k as f64 * 0.08, k as f64 * 0.7);
            assert_same(&sail, &r);
        }
    }
    for s in [flat, wide] {
        let sail = Sail::new(s, film()).unwrap();
        for r in [-Vec3::z(), Vec3::z(), Vec3::x(), unit_from(3.0, 0.2)] {
            assert_same(&sail, &r);
        }
        for r in limit_directions(&sail, 0.4) {
            assert_same(&sail, &r);
        }
    }
    // regions without normals and tensors without regions: nothing to be back-lit
    let none = shapes::flat_plate(1.0).unwrap().with_regions(Vec::new());
    assert!(none.normal_bound().proves_lit(&Vec3::z()));
    let empty = shapes::flat_plate(1.0).unwrap().with_regions(vec![Region {
        normals: NormalSet::finite(Vec::new()),
        facets: None,
    }]);
    assert!(empty.normal_bound().proves_lit(&Vec3::z()));
    assert_same(&Sail::new(empty, film()).unwrap(), &Vec3::z());
}

#[test]
fn bounds_follow_rotation_translation_and_combination() {
    let q = shapes::quadrant(20.0, 0.05).unwrap();
    let rot = rotation(Vec3::new(0.3, -0.5, 0.8), 0.9);
    let moved = q
        .rotated(&rot)
        .unwrap()
        .translated(&Vec3::new(1.0, 2.0, 3.0))
        .unwrap()
        .combined(&q.rotated(&rot_z(1.0)).unwrap())
        .unwrap();
    assert_eq!(moved.region_bounds().len(), moved.regions().len());
    // the bounds are those of the regions as they are now
    for (g, b) in moved.regions().iter().zip(moved.region_bounds()) {
        assert_eq!(*b, NormalBound::of_normals(&g.normals));
    }
    assert_eq!(
        moved.normal_bound(),
        NormalBound::merged(moved.region_bounds())
    );
    let replaced = moved.clone().with_regions(q.regions().to_vec());
    assert_eq!(replaced.normal_bound(), q.normal_bound());
    let sail = Sail::from_parts(
        vec![
            SailPart {
                tensors: moved.clone(),
                optics: film(),
            },
            SailPart {
                tensors: q.clone(),
                optics: Optics::ideal(),
            },
        ],
        SolarPressure::default(),
    )
    .unwrap();
    let all: Vec<NormalBound> = sail
        .parts()
        .iter()
        .flat_map(|p| p.tensors.region_bounds().to_vec())
        .collect();
    assert_eq!(sail.normal_bound(), NormalBound::merged(&all));
    assert_eq!(sail.reduced().unwrap().normal_bound(), sail.normal_bound());
    for k in 0..3 {
        for r in limit_directions(&sail, 0.8 + k as f64 * 2.1) {
            assert_same(&sail, &r);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Random meshes, rotations and Sun directions
// ---------------------------------------------------------------------------------------------

/// A random facet set: `n` normals within `spread` of a random axis, random areas and
/// centroids.
fn facets(axis: Vec3, spread: f64, seeds: &[(f64, f64, f64)]) -> FacetSet {
    let mut f = FacetSet {
        exact: true,
        ..FacetSet::default()
    };
    for &(u, v, w) in seeds {
        let n = at_angle(&axis, spread * u, std::f64::consts::TAU * v);
        f.normals.push(n.normalize());
        f.areas.push(0.1 + w);
        f.centroids.push(Vec3::new(u - 0.5, v - 0.5, w) * 10.0);
    }
    f
}

/// A proper rotation, optionally spoilt by up to ~1e-10 (still accepted: error < 1e-9).
fn sloppy_rotation(axis: Vec3, angle: f64, spoil: f64) -> Mat3 {
    let e = Mat3::new(
        0.0, spoil, 0.0, //
        0.0, 0.0, -spoil, //
        spoil, 0.0, spoil,
    );
    let q = rotation(axis, angle) * (Mat3::identity() + e);
    assert!(rotation_error(&q) < 1e-9);
    q
}

fn unit_vec() -> impl Strategy<Value = Vec3> {
    (0.0..std::f64::consts::PI, 0.0..std::f64::consts::TAU).prop_map(|(t, p)| unit_from(t, p))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn fast_test_equals_exact_count(
        axes in proptest::collection::vec(unit_vec(), 1..4),
        spreads in proptest::collection::vec(prop_oneof![0.0..0.6_f64, 0.0..1.7_f64], 4),
        seeds in proptest::collection::vec((0.0..1.0_f64, 0.0..1.0_f64, 0.0..1.0_f64), 1..40),
        rot_axis in unit_vec(),
        rot_angle in -3.2..3.2_f64,
        spoil in prop_oneof![Just(0.0), -1e-10..1e-10_f64],
        cone in prop_oneof![Just(None), (unit_vec(), 1e-7..1.6_f64).prop_map(Some)],
        offset in (-5.0..5.0_f64, -5.0..5.0_f64, -5.0..5.0_f64),
        suns in proptest::collection::vec(unit_vec(), 8),
        inside in proptest::collection::vec((0.0..1.0_f64, 0.0..std::f64::consts::TAU), 24),
        psi in 0.0..std::f64::consts::TAU,
        scale in prop_oneof![Just(1.0), 1e-3..1e3_f64],
    ) {
        let mut t: Option<SailTensors> = None;
        for (k, a) in axes.iter().enumerate() {
            let f = facets(*a, spreads[k], &seeds[..seeds.len().min(5 + 11 * k)]);
            let part = SailTensors::from_facets(f).unwrap();
            t = Some(match t {
                None => part,
                Some(t) => t.combined(&part).unwrap(),
            });
        }
        let mut t = t.unwrap();
        if let Some((a, h)) = cone {
            let mut regions = t.regions().to_vec();
            regions.push(Region { normals: NormalSet::Cone { axis: a, half_angle: h }, facets: None });
            t = t.with_regions(regions);
        }
        let q = sloppy_rotation(rot_axis, rot_angle, spoil);
        let t = t
            .rotated(&q)
            .unwrap()
            .translated(&Vec3::new(offset.0, offset.1, offset.2))
            .unwrap();
        let sail = Sail::from_parts(
            vec![
                SailPart { tensors: t.clone(), optics: film() },
                SailPart { tensors: t.rotated(&q).unwrap(), optics: Optics::ideal() },
            ],
            SolarPressure::default(),
        )
        .unwrap();
        for s in [Sail::new(t, film()).unwrap(), sail] {
            for r in &suns {
                assert_same(&s, &(r * scale));
                assert_same(&s, &(-r * scale));
            }
            for r in limit_directions(&s, psi) {
                assert_same(&s, &(r * scale));
            }
            // between the limit of the merged cone and the Sun side of its axis, where the
            // bounds decide
            let b = s.normal_bound();
            if let Some(h) = b.half_angle() {
                let edge = h + LIT_TOLERANCE.acos() + 2.0 * sail_core::surface::BOUND_MARGIN;
                for (f, p) in &inside {
                    let r = at_angle(&b.axis(), edge + f * (std::f64::consts::PI - edge), *p);
                    prop_assert!(b.proves_lit(&r));
                    assert_same(&s, &(r * scale));
                }
            }
        }
    }
}
