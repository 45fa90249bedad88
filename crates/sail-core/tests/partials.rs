//! Every partial derivative of §III checked two ways: central finite differences, and forward
//! dual numbers through the generic evaluation code (`sail_core::evaluation`).

use num_dual::{Dual64, DualNum};
use sail_core::evaluation::{coefficients, force_moment};
use sail_core::partials::{
    optics_dependences, optics_rank, sun_direction, sun_direction_partials, tensor_partials, PAIRS,
    TRIPLES,
};
use sail_core::shapes::{flat_plate, four_quadrant, quadrant};
use sail_core::{Mat3, Optics, Sail, SailTensors, SolarPressure, Validity, Vec3, AU_M};

fn optics() -> Optics {
    Optics::new(0.9, 0.8, 0.8, 0.5, 0.05, 0.3).unwrap()
}

fn sails() -> Vec<Sail> {
    let q = quadrant(100.0, 0.04)
        .unwrap()
        .about(&Vec3::new(-10.0, 3.0, 1.0))
        .unwrap();
    vec![
        Sail::new(q, optics()).unwrap(),
        Sail::new(four_quadrant(100.0, 0.04).unwrap(), optics())
            .unwrap()
            .with_pressure(SolarPressure::finite_disk(4.56e-6).unwrap()),
    ]
}

const DIRS: [(f64, f64); 4] = [(0.3, 0.2), (0.0, 0.0), (0.9, -1.3), (1.2, 2.5)];

fn close(a: &Vec3, b: &Vec3, rel: f64, scale: f64) -> bool {
    (a - b).norm() <= rel * scale
}

/// ∂/∂x_k of F(x/|x|) by dual numbers: the projected Jacobian column k.
fn dual_direction_column(t: &SailTensors, o: &Optics, r: &Vec3, k: usize) -> (Vec3, Vec3) {
    let mut x = [Dual64::from(r.x), Dual64::from(r.y), Dual64::from(r.z)];
    x[k] = x[k].derivative();
    let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let x = [x[0] / n, x[1] / n, x[2] / n];
    let (f, m) = force_moment(
        t,
        Dual64::from(o.a2()),
        Dual64::from(o.a3()),
        Dual64::from(o.two_rho_s()),
        x,
    );
    (
        Vec3::new(f[0].eps, f[1].eps, f[2].eps),
        Vec3::new(m[0].eps, m[1].eps, m[2].eps),
    )
}

#[test]
fn direction_jacobians_by_differences_and_duals() {
    for sail in sails() {
        for &(a, d) in &DIRS {
            let r = sun_direction(a, d);
            let dist = 0.8 * AU_M;
            let j = sail.direction_jacobians(&r, dist, Validity::Error).unwrap();
            let p = sail.pressure().pressure(dist).unwrap();
            let scale_f = j.force.norm();
            let scale_m = j.moment.norm();
            for k in 0..3 {
                let h = 1e-6;
                let mut e = Vec3::zeros();
                e[k] = h;
                let fp = sail.evaluate(&(r + e), dist, Validity::Error).unwrap();
                let fm = sail.evaluate(&(r - e), dist, Validity::Error).unwrap();
                let (cf, cm) = (
                    (fp.force - fm.force) / (2.0 * h),
                    (fp.moment - fm.moment) / (2.0 * h),
                );
                // central differences: truncation ~h², rounding ~ε/h: 1e-8 relative is ample
                assert!(
                    close(&(j.force.column(k).into_owned()), &cf, 1e-8, scale_f),
                    "dF col {k}"
                );
                assert!(
                    close(&(j.moment.column(k).into_owned()), &cm, 1e-8, scale_m),
                    "dM col {k}"
                );
                let (df, dm) =
                    dual_direction_column(&sail.parts()[0].tensors, &sail.parts()[0].optics, &r, k);
                // duals are exact up to rounding
                assert!(
                    close(&j.force.column(k).into_owned(), &(p * df), 1e-13, scale_f),
                    "dual dF col {k}"
                );
                assert!(
                    close(&j.moment.column(k).into_owned(), &(p * dm), 1e-13, scale_m),
                    "dual dM col {k}"
                );
            }
            // projected: J · r̂ = 0
            assert!(
                (j.force * r).norm() < 1e-14 * scale_f && (j.moment * r).norm() < 1e-14 * scale_m
            );
        }
    }
}

#[test]
fn printed_eq_75_a3_term_order_is_wrong() {
    let t = quadrant(100.0, 0.04).unwrap();
    let o = Optics::new(0.3, 0.2, 0.8, 0.5, 0.05, 0.3).unwrap(); // a3 large
    let sail = Sail::new(t.clone(), o).unwrap();
    let r = sun_direction(0.5, 0.4);
    let j = sail.direction_jacobians(&r, AU_M, Validity::Error).unwrap();
    let proj = Mat3::identity() - r * r.transpose();
    let p = 4.56e-6;
    let printed = p
        * (o.a2() * t.j2
            - 4.0 * o.rho * o.s * t.j3.dot_last(&r)
            - o.a3() * t.j1 * r.transpose()
            - o.a3() * t.j1.dot(&r) * Mat3::identity())
        * proj;
    assert!(
        (printed - j.force).norm() > 1e-3 * j.force.norm(),
        "printed J1 r̂ order would pass"
    );
}

#[test]
fn angle_partials_by_differences_and_duals() {
    for sail in sails() {
        for &(a, d) in &DIRS[..3] {
            let [fa, fd, ma, md] = sail.angle_partials(a, d, AU_M, Validity::Error).unwrap();
            let h = 1e-6;
            let ev = |a: f64, d: f64| {
                sail.evaluate(&sun_direction(a, d), AU_M, Validity::Error)
                    .unwrap()
            };
            let (pa, na, pd, nd) = (ev(a + h, d), ev(a - h, d), ev(a, d + h), ev(a, d - h));
            let s = fa.norm().max(fd.norm()).max(1e-30);
            let sm = ma.norm().max(md.norm()).max(1e-30);
            assert!(close(&fa, &((pa.force - na.force) / (2.0 * h)), 1e-8, s));
            assert!(close(&fd, &((pd.force - nd.force) / (2.0 * h)), 1e-8, s));
            assert!(close(&ma, &((pa.moment - na.moment) / (2.0 * h)), 1e-8, sm));
            assert!(close(&md, &((pd.moment - nd.moment) / (2.0 * h)), 1e-8, sm));
            // duals through eq 73
            let pt = &sail.parts()[0];
            let o = pt.optics;
            let p = sail.pressure().pressure(AU_M).unwrap();
            let dual = |da: bool| {
                let (mut x, mut y) = (Dual64::from(a), Dual64::from(d));
                if da {
                    x = x.derivative();
                } else {
                    y = y.derivative();
                }
                let r = [-y.cos() * x.sin(), -y.sin() * x.sin(), -x.cos()];
                let (f, m) = force_moment(
                    &pt.tensors,
                    o.a2().into(),
                    o.a3().into(),
                    o.two_rho_s().into(),
                    r,
                );
                (
                    Vec3::new(f[0].eps, f[1].eps, f[2].eps) * p,
                    Vec3::new(m[0].eps, m[1].eps, m[2].eps) * p,
                )
            };
            let ((dfa, dma), (dfd, dmd)) = (dual(true), dual(false));
            assert!(close(&fa, &dfa, 1e-13, s) && close(&fd, &dfd, 1e-13, s));
            assert!(close(&ma, &dma, 1e-13, sm) && close(&md, &dmd, 1e-13, sm));
        }
    }
    // eqs 78-79 themselves
    let (a, d) = (0.7, -0.4);
    let (ra, rd) = sun_direction_partials(a, d);
    let h = 1e-6;
    assert!((ra - (sun_direction(a + h, d) - sun_direction(a - h, d)) / (2.0 * h)).norm() < 1e-9);
    assert!((rd - (sun_direction(a, d + h) - sun_direction(a, d - h)) / (2.0 * h)).norm() < 1e-9);
}

#[test]
fn distance_partials_by_differences_and_duals() {
    for sail in sails() {
        let r = sun_direction(0.4, 0.1);
        for dist in [0.05 * AU_M, 0.5 * AU_M, AU_M, 3.0 * AU_M] {
            let (df, dm) = sail.distance_partials(&r, dist, Validity::Error).unwrap();
            let h = 1e-5 * dist;
            let p = sail.evaluate(&r, dist + h, Validity::Error).unwrap();
            let n = sail.evaluate(&r, dist - h, Validity::Error).unwrap();
            assert!(close(
                &df,
                &((p.force - n.force) / (2.0 * h)),
                1e-8,
                df.norm()
            ));
            assert!(close(
                &dm,
                &((p.moment - n.moment) / (2.0 * h)),
                1e-8,
                dm.norm()
            ));
            let dp = sail
                .pressure()
                .pressure_generic(Dual64::from(dist).derivative())
                .eps;
            let f = sail.evaluate(&r, dist, Validity::Error).unwrap().force
                / sail.pressure().pressure(dist).unwrap();
            assert!(close(&df, &(f * dp), 1e-12, df.norm()));
        }
    }
}

fn optics_param(o: &Optics, k: usize, v: f64) -> Optics {
    let mut p = [o.rho, o.s, o.b_front, o.b_back, o.eps_front, o.eps_back];
    p[k] = v;
    Optics::new(p[0], p[1], p[2], p[3], p[4], p[5]).unwrap()
}

#[test]
fn optics_partials_by_differences_and_duals() {
    let t = quadrant(100.0, 0.04)
        .unwrap()
        .about(&Vec3::new(5.0, -2.0, 0.0))
        .unwrap();
    let o = Optics::new(0.7, 0.6, 0.8, 0.5, 0.2, 0.3).unwrap();
    let sail = Sail::new(t.clone(), o).unwrap();
    let r = sun_direction(0.5, 0.3);
    let (jf, jm) = sail.optics_jacobians(&r, AU_M, 0, Validity::Error).unwrap();
    let base = [o.rho, o.s, o.b_front, o.b_back, o.eps_front, o.eps_back];
    for k in 0..6 {
        let h = 1e-6;
        let fp = Sail::new(t.clone(), optics_param(&o, k, base[k] + h))
            .unwrap()
            .evaluate(&r, AU_M, Validity::Error)
            .unwrap();
        let fm = Sail::new(t.clone(), optics_param(&o, k, base[k] - h))
            .unwrap()
            .evaluate(&r, AU_M, Validity::Error)
            .unwrap();
        let cf = (fp.force - fm.force) / (2.0 * h);
        let cm = (fp.moment - fm.moment) / (2.0 * h);
        assert!(
            close(&jf.column(k).into_owned(), &cf, 1e-8, jf.norm()),
            "force column {k}"
        );
        assert!(
            close(&jm.column(k).into_owned(), &cm, 1e-8, jm.norm()),
            "moment column {k}"
        );
        let mut x: Vec<Dual64> = base.iter().map(|&v| Dual64::from(v)).collect();
        x[k] = x[k].derivative();
        let (a2, a3, c3) = coefficients(x[0], x[1], x[2], x[3], x[4], x[5]);
        let (f, m) = force_moment(&t, a2, a3, c3, [r.x.into(), r.y.into(), r.z.into()]);
        let p = 4.56e-6;
        assert!(close(
            &jf.column(k).into_owned(),
            &(p * Vec3::new(f[0].eps, f[1].eps, f[2].eps)),
            1e-13,
            jf.norm()
        ));
        assert!(close(
            &jm.column(k).into_owned(),
            &(p * Vec3::new(m[0].eps, m[1].eps, m[2].eps)),
            1e-13,
            jm.norm()
        ));
    }
    // eq 85 as printed ends with −(J1·r̂) r̂ s; the right sign is +
    let p = 4.56e-6;
    let sum = o.eps_front + o.eps_back;
    let da2 = o.b_front * (1.0 - o.s) - (o.eps_front * o.b_front - o.eps_back * o.b_back) / sum;
    let printed = p * (t.j2 * r * da2 - 2.0 * o.s * t.j3.dot_last_two(&r) - t.j1.dot(&r) * r * o.s);
    assert!((printed - jf.column(0)).norm() > 1e-3 * jf.column(0).norm());
}

#[test]
fn optics_dependences_and_rank() {
    let o = Optics::new(0.7, 0.6, 0.8, 0.5, 0.2, 0.3).unwrap();
    let t = quadrant(100.0, 0.04).unwrap();
    let sail = Sail::new(t, o).unwrap();
    let c = optics_dependences(&o).unwrap();
    for &(a, d) in &DIRS {
        let r = sun_direction(a, d);
        let (jf, jm) = sail.optics_jacobians(&r, AU_M, 0, Validity::Error).unwrap();
        for j in [jf, jm] {
            let bf = j.column(2).into_owned();
            let s = bf.norm();
            assert!((j.column(3) - c.c_b_back * bf).norm() < 1e-12 * s);
            assert!((j.column(4) - c.c_eps_front * bf).norm() < 1e-12 * s);
            assert!((j.column(5) - c.c_eps_back * bf).norm() < 1e-12 * s);
        }
        // F depends on the optics only through a2 and ρs (a3 = 1 − ρs, c3 = 2ρs): rank 2 at most
        assert_eq!(
            optics_rank(&jf),
            2,
            "a2 and ρs are separable for a generic direction"
        );
    }
    // the printed forms: eq 99's c1 is right for ∂F/∂B_b = c1 ∂F/∂B_f; eq 100 has the wrong sign
    let (rho, s, bf, bb, ef, eb) = (o.rho, o.s, o.b_front, o.b_back, o.eps_front, o.eps_back);
    let c1 = -(1.0 - rho) / ((1.0 - s) * rho + ef / eb * (1.0 - s * rho));
    let c2_printed =
        -(bb + bf) / (ef + eb) * (1.0 - rho) / ((1.0 - s) * rho + ef / eb * (1.0 - s * rho));
    assert!((c.c_b_back - c1).abs() < 1e-14);
    assert!(
        (c.c_eps_front + c2_printed).abs() < 1e-14,
        "c2 is the printed one with its sign flipped"
    );
    assert!((c.c_eps_back - (-(ef / eb) * c.c_eps_front)).abs() < 1e-14);
    // flat plate facing the Sun: J2·r̂, J3:r̂r̂ and r̂ are parallel, one direction only
    let flat = Sail::new(flat_plate(10.0).unwrap(), o).unwrap();
    let (jf, _) = flat
        .optics_jacobians(&Vec3::new(0.0, 0.0, -1.0), AU_M, 0, Validity::Error)
        .unwrap();
    assert_eq!(optics_rank(&jf), 1);
    let (jf, _) = flat
        .optics_jacobians(&sun_direction(0.6, 0.0), AU_M, 0, Validity::Error)
        .unwrap();
    assert_eq!(optics_rank(&jf), 2);
    // and the ρ and s columns are always parallel modulo J2·r̂ (both ∝ (J1·r̂)r̂ − 2J3:r̂r̂)
    assert!(optics_dependences(&Optics::ideal()).is_err());
}

#[test]
fn tensor_partials_are_exact_for_the_linear_model() {
    let o = optics();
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
    let o = optics();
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
                close(&d.column(k).into_owned(), &unit_shift, 1e-9, d.norm()),
                "centre {which} column {k} (linear)"
            );
            assert!(
                close(&d.column(k).into_owned(), &fd, 1e-9, d.norm()),
                "centre {which} column {k}"
            );
        }
    }
}

#[test]
fn jacobian_errors_are_typed() {
    let sail = Sail::new(flat_plate(1.0).unwrap(), optics()).unwrap();
    assert!(sail
        .direction_jacobians(&Vec3::new(0.0, 0.0, 1.0), AU_M, Validity::Error)
        .is_err());
    assert!(sail
        .direction_jacobians(&Vec3::zeros(), AU_M, Validity::Unchecked)
        .is_err());
    assert!(sail
        .optics_jacobians(&Vec3::new(0.0, 0.0, -1.0), AU_M, 1, Validity::Error)
        .is_err());
    assert!(sail
        .angle_partials(f64::NAN, 0.0, AU_M, Validity::Error)
        .is_err());
    assert!(sail
        .distance_partials(&Vec3::new(0.0, 0.0, -1.0), -1.0, Validity::Error)
        .is_err());
}
