//! The partial derivatives of §III of paper 000 with respect to the Sun direction, the sun
//! angles, the distance and the optics, each checked two ways: central finite differences,
//! and forward dual numbers through the generic evaluation code (`sail_core::evaluation`);
//! the optics dependences and rank, the printed eq 75, and the errors of the Jacobian calls.
//! The tensor and centre partials are in `partials_tensors.rs`.

mod common;

use common::{close_to_scale, partials_optics};
use num_dual::{Dual64, DualNum};
use sail_core::evaluation::{coefficients, force_moment};
use sail_core::partials::{optics_dependences, optics_rank, sun_direction, sun_direction_partials};
use sail_core::shapes::{flat_plate, four_quadrant, quadrant};
use sail_core::{Mat3, Optics, Sail, SailTensors, SolarPressure, Validity, Vec3, AU_M};

fn sails() -> Vec<Sail> {
    let q = quadrant(100.0, 0.04)
        .unwrap()
        .about(&Vec3::new(-10.0, 3.0, 1.0))
        .unwrap();
    vec![
        Sail::new(q, partials_optics()).unwrap(),
        Sail::new(four_quadrant(100.0, 0.04).unwrap(), partials_optics())
            .unwrap()
            .with_pressure(SolarPressure::finite_disk(4.56e-6).unwrap()),
    ]
}

const DIRS: [(f64, f64); 4] = [(0.3, 0.2), (0.0, 0.0), (0.9, -1.3), (1.2, 2.5)];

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
                    close_to_scale(&(j.force.column(k).into_owned()), &cf, 1e-8, scale_f),
                    "dF col {k}"
                );
                assert!(
                    close_to_scale(&(j.moment.column(k).into_owned()), &cm, 1e-8, scale_m),
                    "dM col {k}"
                );
                let (df, dm) =
                    dual_direction_column(&sail.parts()[0].tensors, &sail.parts()[0].optics, &r, k);
                // duals are exact up to rounding
                assert!(
                    close_to_scale(&j.force.column(k).into_owned(), &(p * df), 1e-13, scale_f),
                    "dual dF col {k}"
                );
                assert!(
                    close_to_scale(&j.moment.column(k).into_owned(), &(p * dm), 1e-13, scale_m),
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
            assert!(close_to_scale(
                &fa,
                &((pa.force - na.force) / (2.0 * h)),
                1e-8,
                s
            ));
            assert!(close_to_scale(
                &fd,
                &((pd.force - nd.force) / (2.0 * h)),
                1e-8,
                s
            ));
            assert!(close_to_scale(
                &ma,
                &((pa.moment - na.moment) / (2.0 * h)),
                1e-8,
                sm
            ));
            assert!(close_to_scale(
                &md,
                &((pd.moment - nd.moment) / (2.0 * h)),
                1e-8,
                sm
            ));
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
            assert!(close_to_scale(&fa, &dfa, 1e-13, s) && close_to_scale(&fd, &dfd, 1e-13, s));
            assert!(close_to_scale(&ma, &dma, 1e-13, sm) && close_to_scale(&md, &dmd, 1e-13, sm));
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
            assert!(close_to_scale(
                &df,
                &((p.force - n.force) / (2.0 * h)),
                1e-8,
                df.norm()
            ));
            assert!(close_to_scale(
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
            assert!(close_to_scale(&df, &(f * dp), 1e-12, df.norm()));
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
            close_to_scale(&jf.column(k).into_owned(), &cf, 1e-8, jf.norm()),
            "force column {k}"
        );
        assert!(
            close_to_scale(&jm.column(k).into_owned(), &cm, 1e-8, jm.norm()),
            "moment column {k}"
        );
        let mut x: Vec<Dual64> = base.iter().map(|&v| Dual64::from(v)).collect();
        x[k] = x[k].derivative();
        let (a2, a3, c3) = coefficients(x[0], x[1], x[2], x[3], x[4], x[5]);
        let (f, m) = force_moment(&t, a2, a3, c3, [r.x.into(), r.y.into(), r.z.into()]);
        let p = 4.56e-6;
        assert!(close_to_scale(
            &jf.column(k).into_owned(),
            &(p * Vec3::new(f[0].eps, f[1].eps, f[2].eps)),
            1e-13,
            jf.norm()
        ));
        assert!(close_to_scale(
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
fn jacobian_errors_are_typed() {
    let sail = Sail::new(flat_plate(1.0).unwrap(), partials_optics()).unwrap();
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
