//! The force model itself (paper 000, eqs 1–10): the tensor force against McInnes' flat-plate
//! formulas, the printed eq 8 shown wrong, and the count of independent J3 entries.

mod common;

use common::study_optics;
use sail_core::evaluation::{facet_sum, tensor_force_moment};
use sail_core::shapes::{flat_plate, four_quadrant, quadrant};
use sail_core::{Optics, Sail, Vec3, AU_M, P_1AU_N_M2};

fn sun(alpha: f64, delta: f64) -> Vec3 {
    Vec3::new(
        -delta.cos() * alpha.sin(),
        -delta.sin() * alpha.sin(),
        -alpha.cos(),
    )
}

#[test]
fn flat_plate_equals_mcinnes_normal_and_transverse_components() {
    // McInnes (1999) §2.6: F_n = P A (a1 cos²α + a2 cos α) along −n̂, F_t = P A a3 cos α sin α
    // along the transverse direction of r̂ — written out here independently of the tensors.
    let area = 37.0;
    let sail = Sail::new(flat_plate(area).unwrap(), study_optics()).unwrap();
    let o = study_optics();
    for &(alpha, delta) in &[(0.0, 0.0), (0.4, 0.0), (1.0, 2.0), (1.4, -0.7)] {
        let r = sun(alpha, delta);
        let f = sail.force(&r, AU_M).unwrap();
        let (c, s) = (alpha.cos(), alpha.sin());
        let n = Vec3::z();
        let t = if s > 0.0 {
            (r - n * n.dot(&r)) / s
        } else {
            Vec3::zeros()
        };
        let expected = -P_1AU_N_M2 * area * (o.a1() * c * c + o.a2() * c) * n
            + P_1AU_N_M2 * area * o.a3() * c * s * t;
        assert!(
            (f - expected).norm() < 1e-15 * expected.norm(),
            "α={alpha}: {f:?} vs {expected:?}"
        );
    }
}

/// Eq 8 as printed: −P[a1(r̂·n̂)n̂(n̂·r̂) − a2(r̂·n̂)n̂ + a3(r̂·n̂)ñ·ñ·r̂], with ñ·ñ·r̂ = n̂×(n̂×r̂).
fn printed_eq8(n: &Vec3, r: &Vec3, o: &Optics) -> Vec3 {
    let nr = n.dot(r);
    -(o.a1() * nr * nr * n - o.a2() * nr * n + o.a3() * nr * n.cross(&n.cross(r)))
}

#[test]
fn printed_eq_8_has_the_wrong_sign_on_the_a3_term() {
    let q = quadrant(100.0, 0.04).unwrap();
    let facets = q.regions()[0].facets.as_ref().unwrap();
    let o = study_optics();
    let r = sun(0.5, 0.3);
    let reference = facet_sum(facets, &o, &r, &Vec3::zeros()).force; // eqs 1-2 per element
    let tensor = tensor_force_moment(&q, &o, &r).force; // eq 10
    let printed: Vec3 = facets
        .normals
        .iter()
        .zip(&facets.areas)
        .map(|(n, a)| *a * printed_eq8(n, &r, &o))
        .sum();
    assert!((tensor - reference).norm() < 1e-12 * reference.norm());
    assert!(
        (printed - reference).norm() > 0.05 * reference.norm(),
        "printed eq 8 would pass"
    );
    // with the sign of the a3 term flipped, eq 8 is eqs 1–2
    let fixed: Vec3 = facets
        .normals
        .iter()
        .zip(&facets.areas)
        .map(|(n, a)| {
            let nr = n.dot(&r);
            -*a * (o.a1() * nr * nr * n - o.a2() * nr * n - o.a3() * nr * n.cross(&n.cross(&r)))
        })
        .sum();
    assert!((fixed - reference).norm() < 1e-12 * reference.norm());
}

#[test]
fn j3_has_ten_independent_entries_not_nine() {
    // §I.B says "3m unique terms" (9 for J3); a fully symmetric rank-3 tensor in 3-D has
    // C(3+2, 3) = 10, and the single quadrant (no symmetry) has all 10 distinct.
    let q = quadrant(100.0, 0.04).unwrap();
    let mut unique: Vec<f64> = Vec::new();
    for i in 0..3 {
        for j in i..3 {
            for k in j..3 {
                unique.push(q.j3.get(i, j, k));
            }
        }
    }
    assert_eq!(unique.len(), 10);
    // the quadrant's y-mirror symmetry zeroes the entries with an odd count of index 2 (y);
    // rotating it by an angle that is not a multiple of 90° breaks that and all ten differ
    let rot = sail_core::math::rot_z(0.3);
    let rq = q.rotated(&rot).unwrap();
    let mut vals: Vec<f64> = Vec::new();
    for i in 0..3 {
        for j in i..3 {
            for k in j..3 {
                vals.push(rq.j3.get(i, j, k));
            }
        }
    }
    for a in 0..10 {
        for b in a + 1..10 {
            assert!(
                (vals[a] - vals[b]).abs() > 1e-6 * rq.j3.max_abs(),
                "entries {a} and {b} coincide"
            );
        }
    }
    // and the full sail, by symmetry, needs only J3_113 = J3_223 and J3_333
    let t = four_quadrant(100.0, 0.04).unwrap();
    assert!((t.j3.get(0, 0, 2) - t.j3.get(1, 1, 2)).abs() < 1e-10);
}
