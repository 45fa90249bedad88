//! The identities of a real surface's tensors (`SailTensors::check_invariants`): every
//! constructor's tensors satisfy them, moved, rotated and added; tensors that break one are
//! refused by `SailTensors::from_arrays` naming the array.

mod common;

use common::{assert_names, rot_x, rot_z};
use sail_core::shapes::{self, parametric};
use sail_core::{Mat3, SailTensors, Tensor3, Vec3};

fn constructed() -> Vec<(&'static str, SailTensors)> {
    vec![
        ("flat_plate", shapes::flat_plate(100.0).unwrap()),
        (
            "flat_rectangle",
            shapes::flat_rectangle(3.0, 7.0, Vec3::new(5.0, -2.0, 1.0)).unwrap(),
        ),
        ("quadrant", shapes::quadrant(100.0, 0.04).unwrap()),
        ("four_quadrant", shapes::four_quadrant(100.0, 0.04).unwrap()),
        (
            "four_quadrant_mesh",
            shapes::four_quadrant_mesh(100.0, 0.04, 8, 8)
                .unwrap()
                .tensors()
                .unwrap(),
        ),
        (
            "circular_billowed",
            shapes::circular_billowed(20.0, 0.3).unwrap(),
        ),
        (
            "circular_billowed_quadrature",
            shapes::circular_billowed_quadrature(
                20.0,
                0.3,
                parametric::Quadrature {
                    nodes_u: 16,
                    nodes_v: 32,
                    edge_samples: 8,
                },
            )
            .unwrap(),
        ),
    ]
}

fn rebuilt(t: &SailTensors) -> sail_core::Result<SailTensors> {
    SailTensors::from_arrays(t.j1, t.j2, t.j3, t.k2, t.k3, t.l, t.reference_point)
}

#[test]
fn every_constructor_satisfies_the_identities() {
    for (name, t) in constructed() {
        t.check_invariants()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let moved = t
            .about(&Vec3::new(3.0, -40.0, 7.5))
            .unwrap()
            .rotated(&(rot_z(0.7) * rot_x(-1.1)))
            .unwrap()
            .translated(&Vec3::new(-12.0, 0.5, 9.0))
            .unwrap();
        moved
            .check_invariants()
            .unwrap_or_else(|e| panic!("{name} moved: {e}"));
        rebuilt(&moved).unwrap_or_else(|e| panic!("{name} rebuilt: {e}"));
        // the reduced-moment tensors (eq 33) are tensors of the crate too
        let reduced = moved.reduced(&moved.centres_of_pressure().unwrap());
        rebuilt(&reduced).unwrap_or_else(|e| panic!("{name} reduced: {e}"));
    }
}

#[test]
fn negated_tensors_are_refused_naming_j2() {
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    let neg = SailTensors::from_arrays(
        -t.j1,
        -t.j2,
        t.j3 * -1.0,
        -t.k2,
        t.k3 * -1.0,
        -t.l,
        t.reference_point,
    );
    assert_names(neg, "j2");
}

/// One identity broken at a time, each by a relative amount 1e-6 (above the tolerance 1e-8),
/// is refused naming the array that breaks it.
#[test]
fn each_broken_identity_names_its_array() {
    let t = shapes::quadrant(100.0, 0.04)
        .unwrap()
        .about(&Vec3::new(10.0, 20.0, -5.0))
        .unwrap();
    let a = t.area_m2();
    let bump = 1e-6 * a;
    let mut e01 = Mat3::zeros();
    e01[(0, 1)] = 1.0;
    // an indefinite J2 with the right trace
    let mut indefinite = t.clone();
    indefinite.j2 = Mat3::from_diagonal(&Vec3::new(2.0 * a, -a, 0.0));
    let cases: Vec<(&str, SailTensors)> = vec![
        ("j2", {
            let mut x = t.clone();
            x.j2 += bump * e01;
            x
        }),
        ("j2", indefinite.clone()),
        ("j1", {
            let mut x = t.clone();
            x.j1 = Vec3::new(0.0, 0.0, 2.0 * a);
            x
        }),
        ("j3", {
            let mut x = t.clone();
            x.j3 += Tensor3::outer(&Vec3::x(), &Vec3::y(), &Vec3::y()) * bump;
            x
        }),
        ("j3", {
            // symmetric, but J3_ijj ≠ J1_i
            let mut x = t.clone();
            x.j3 += Tensor3::outer(&Vec3::z(), &Vec3::z(), &Vec3::z()) * bump;
            x
        }),
        ("k2", {
            let mut x = t.clone();
            x.k2 += Mat3::identity() * (1e-6 * x.k2.abs().max());
            x
        }),
        ("k3", {
            let mut x = t.clone();
            let s = 1e-6 * x.k3.max_abs();
            x.k3 += Tensor3::outer(&Vec3::x(), &Vec3::x(), &Vec3::y()) * s;
            x
        }),
        ("k2", {
            let mut x = t.clone();
            x.k2[(0, 1)] = 1e3 * sail_core::tensors::MAX_MOMENT_ARM_M * a;
            x
        }),
        ("reference_point", {
            let mut x = t.clone();
            x.reference_point = Vec3::new(2e7, 0.0, 0.0);
            x
        }),
    ];
    for (name, x) in cases {
        assert_names(rebuilt(&x), name);
    }
    // the tensors themselves pass, so each refusal is the bump's
    rebuilt(&t).unwrap();
}

#[test]
fn parametric_tensors_satisfy_the_identities() {
    // a paraboloid dish z = (x² + y²)/(4f) over a square, by quadrature
    struct Dish;
    impl parametric::ParametricSurface for Dish {
        fn domain(&self) -> ((f64, f64), (f64, f64)) {
            ((-3.0, 3.0), (-2.0, 2.0))
        }
        fn point(&self, u: f64, v: f64) -> Vec3 {
            Vec3::new(u, v, (u * u + v * v) / 40.0)
        }
        fn tangents(&self, u: f64, v: f64) -> (Vec3, Vec3) {
            (Vec3::new(1.0, 0.0, u / 20.0), Vec3::new(0.0, 1.0, v / 20.0))
        }
    }
    let q = parametric::Quadrature {
        nodes_u: 12,
        nodes_v: 12,
        edge_samples: 2,
    };
    let t = parametric::integrate(&Dish, q).unwrap();
    t.check_invariants().unwrap();
}

/// Shapes at the ends of their domains keep the identities (a subnormal billow once lost
/// J3_ijj = J1_i to the quotient ln(1 + x)/x of two subnormals; the largest disk and square
/// once had areas above the accepted range).
#[test]
fn shapes_at_the_ends_of_their_domains_satisfy_the_identities() {
    for (name, t) in [
        (
            "tiny billow",
            shapes::circular_billowed(1.0, 2.7396591921957825e-160),
        ),
        ("largest disk", shapes::circular_billowed(1e7, -1e-300)),
        ("largest billowed disk", shapes::circular_billowed(1e7, 0.9)),
        ("largest square", shapes::four_quadrant(1e7, 0.0796)),
        ("smallest square", shapes::quadrant(1e-6, 0.01)),
    ] {
        let t = t.unwrap_or_else(|e| panic!("{name}: {e}"));
        t.check_invariants()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
