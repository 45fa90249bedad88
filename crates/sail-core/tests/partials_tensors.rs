//! The partial derivatives of §III of paper 000 with respect to the tensors (exact: the model
//! is linear in them) and to the generalized centres of pressure of the reduced model, against
//! differences.

mod common;

use common::{close_to_scale, partials_optics};
use sail_core::evaluation::force_moment;
use sail_core::partials::{sun_direction, tensor_partials, PAIRS, TRIPLES};
use sail_core::shapes::quadrant;
use sail_core::{Sail, SailTensors, Validity, Vec3, AU_M};

#[test]
fn tensor_partials_are_exact_for_the_linear_model() {
    let o = partials_optics();
    let t = quadrant(100.0, 0.04).unwrap();
    let r = sun_direction(0.5, 0.3);
    let p = 4.56e-6;
    let tp = tensor_partials(&o, p, &r);
    let eval = |t: &SailTensors| {
        let (f, m) = force_moment(t, o.a2(), o.a3(), o.two_rho_s(), [r.x, r.y, r.z]);
        (Vec3::from(f) * p, Vec3::from(m) * p)
    };
    let (f0, m0) = eval(&t);
    let h = 1.0; // the model is linear in the tensors: any step is exact up to rounding
    let tol = 1e-9 * f0.norm().max(m0.norm());
    for k in 0..3 {
        let mut t1 = t.clone();
        t1.j1[k] += h;
        let (f1, _) = eval(&t1);
        for i in 0..3 {
            assert!((f1[i] - f0[i] - h * tp.d_j1[i][k]).abs() < tol);
        }
        for l in 0..3 {
            let (mut a, mut b, mut c) = (t.clone(), t.clone(), t.clone());
            a.j2[(k, l)] += h;
            b.k2[(k, l)] += h;
            c.l[(k, l)] += h;
            let ((fa, _), (_, mb), (_, mc)) = (eval(&a), eval(&b), eval(&c));
            for i in 0..3 {
                assert!((fa[i] - f0[i] - h * tp.d_j2[i][k][l]).abs() < tol);
                assert!((mb[i] - m0[i] - h * tp.d_k2[i][k][l]).abs() < tol);
                assert!(
                    (mc[i] - m0[i] - h * tp.d_l[i][k][l]).abs() < tol,
                    "L {i}{k}{l}"
                );
            }
            for m in 0..3 {
                let (mut a, mut b) = (t.clone(), t.clone());
                a.j3.data[k][l][m] += h;
                b.k3.data[k][l][m] += h;
                let ((fa, _), (_, mb)) = (eval(&a), eval(&b));
                for i in 0..3 {
                    assert!((fa[i] - f0[i] - h * tp.d_j3[i][k][l][m]).abs() < tol);
                    assert!((mb[i] - m0[i] - h * tp.d_k3[i][k][l][m]).abs() < tol);
                }
            }
        }
    }
    // unique components move every entry they stand for
    for (u, &(k, l)) in PAIRS.iter().enumerate() {
        let mut a = t.clone();
        a.j2[(k, l)] += h;
        if k != l {
            a.j2[(l, k)] += h;
        }
        let (fa, _) = eval(&a);
        for i in 0..3 {
            assert!((fa[i] - f0[i] - h * tp.d_j2_unique[i][u]).abs() < tol);
        }
    }
    for (u, &(k, l, m)) in TRIPLES.iter().enumerate() {
        let mut a = t.clone();
        let mut set = vec![
            (k, l, m),
            (k, m, l),
            (l, k, m),
            (l, m, k),
            (m, k, l),
            (m, l, k),
        ];
        set.sort_unstable();
        set.dedup();
        for (x, y, z) in set {
            a.j3.data[x][y][z] += h;
        }
        let (fa, _) = eval(&a);
        for i in 0..3 {
            assert!((fa[i] - f0[i] - h * tp.d_j3_unique[i][u]).abs() < tol);
        }
    }
    // Second route, through the generic evaluation itself: the model is linear in the tensors,
    // so evaluating it on a tensor set with a single unit entry gives that entry's partial
    // exactly (no step), for every entry of every tensor.
    let zero = SailTensors::from_parts(
        Vec3::zeros(),
        sail_core::Mat3::zeros(),
        sail_core::Tensor3::zeros(),
        sail_core::Mat3::zeros(),
        sail_core::Tensor3::zeros(),
        sail_core::Mat3::zeros(),
        Vec3::zeros(),
        Vec::new(),
    )
    .unwrap();
    let exact = 1e-15 * f0.norm().max(m0.norm());
    for k in 0..3 {
        let mut u = zero.clone();
        u.j1[k] = 1.0;
        let (f, _) = eval(&u);
        for i in 0..3 {
            assert!((f[i] - tp.d_j1[i][k]).abs() < exact);
        }
        for l in 0..3 {
            let (mut a, mut b, mut c) = (zero.clone(), zero.clone(), zero.clone());
            a.j2[(k, l)] = 1.0;
            b.k2[(k, l)] = 1.0;
            c.l[(k, l)] = 1.0;
            let ((fa, _), (_, mb), (_, mc)) = (eval(&a), eval(&b), eval(&c));
            for i in 0..3 {
                assert!((fa[i] - tp.d_j2[i][k][l]).abs() < exact);
                assert!((mb[i] - tp.d_k2[i][k][l]).abs() < exact);
                assert!((mc[i] - tp.d_l[i][k][l]).abs() < exact);
            }
            for m in 0..3 {
                let (mut a, mut b) = (zero.clone(), zero.clone());
                a.j3.data[k][l][m] = 1.0;
                b.k3.data[k][l][m] = 1.0;
                let ((fa, _), (_, mb)) = (eval(&a), eval(&b));
                for i in 0..3 {
                    assert!((fa[i] - tp.d_j3[i][k][l][m]).abs() < exact);
                    assert!((mb[i] - tp.d_k3[i][k][l][m]).abs() < exact);
                }
            }
        }
    }
    // Euler's theorem for the linear terms: Σ ∂F/∂J2_kl J2_kl is the a2 term of F
    let mut s = Vec3::zeros();
    for i in 0..3 {
        for k in 0..3 {
            for l in 0..3 {
                s[i] += tp.d_j2[i][k][l] * t.j2[(k, l)];
            }
        }
    }
    assert!((s - p * o.a2() * (t.j2 * r)).norm() < 1e-12 * s.norm());
}

#[test]
fn centre_partials_by_differences() {
    let o = partials_optics();
    let t = quadrant(100.0, 0.04).unwrap();
    let c = t.centres_of_pressure().unwrap();
    let red = t.reduced(&c);
    let sail = Sail::new(red.clone(), o).unwrap();
    let r = sun_direction(0.4, 0.2);
    let (d2, d3, dl) = sail.centre_partials(&r, AU_M, 0, Validity::Error).unwrap();
    for k in 0..3 {
        let h = 1e-3;
        let mut e = Vec3::zeros();
        e[k] = h;
        for (which, d) in [(0, d2), (1, d3), (2, dl)] {
            let shifted = |s: f64| {
                let mut cc = c;
                match which {
                    0 => cc.r_k2 += s * e,
                    1 => cc.r_k3 += s * e,
                    _ => cc.r_l_iso += s * e,
                }
                Sail::new(t.reduced(&cc), o)
                    .unwrap()
                    .moment(&r, AU_M)
                    .unwrap()
            };
            let fd = (shifted(1.0) - shifted(-1.0)) / (2.0 * h);
            // second route: the reduced moment is linear in each centre, so a unit shift
            // gives the column exactly
            let unit_shift = (shifted(1.0 / h) - shifted(0.0)) / 1.0;
            assert!(
                close_to_scale(&d.column(k).into_owned(), &unit_shift, 1e-9, d.norm()),
                "centre {which} column {k} (linear)"
            );
            assert!(
                close_to_scale(&d.column(k).into_owned(), &fd, 1e-9, d.norm()),
                "centre {which} column {k}"
            );
        }
    }
}
