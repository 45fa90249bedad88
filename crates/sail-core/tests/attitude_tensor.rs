//! The constrained attitude of a tensor sail in LEO (paper 000's sail under paper 001's law)
//! against independent routes: the flat-plate solver for a flat tensor sail, a polished grid
//! over the axis for the circular billowed sail, the 3-DOF solve against the 2-DOF one for an
//! axisymmetric sail, and bad input.

use sail_core::guidance::attitude::{
    axis_rotation, polish_tensor_attitude, solve_attitude, solve_tensor_attitude, AttitudeProblem,
    Conditions, Dof, FlowRegime, SolveStatus, TensorAttitudeProblem, Workspace,
};
use sail_core::leo::{ExponentialAtmosphere, FlatPlate, FreeMolecular, MU_EARTH, R_EARTH_M};
use sail_core::shapes::parametric::Quadrature;
use sail_core::shapes::{circular_billowed, circular_billowed_quadrature, flat_plate};
use sail_core::{Optics, Sail, SailError, SolarPressure, Vec3, P_1AU_N_M2};
use std::f64::consts::{PI, TAU};

/// A small deterministic generator (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn sphere(&mut self) -> Vec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, TAU);
        let r = (1.0 - z * z).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

fn cases(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

const ETA: f64 = 0.85;

/// Random LEO conditions: altitude 300–1000 km, cos θ of both signs.
fn conditions(rng: &mut Rng, k: usize) -> (Conditions, f64, f64, &'static str) {
    let alt = rng.range(300e3, 1000e3);
    let radius = R_EARTH_M + alt;
    let cond = Conditions {
        sun_tnh: rng.sphere(),
        density: ExponentialAtmosphere.density(alt).unwrap(),
        speed: (MU_EARTH / radius).sqrt(),
    };
    let cos_theta = rng.range(0.05, 1.0) * if k.is_multiple_of(2) { 1.0 } else { -1.0 };
    let constraint = if (k / 2).is_multiple_of(2) {
        "sma_nondecreasing"
    } else {
        "none"
    };
    (cond, radius, cos_theta, constraint)
}

/// The flat tensor sail of the plate: ideal optics under the pressure ηP reproduce
/// −a0 (r̂_s⊙·N̂)² N̂ with a0 = 2ηPA/m; the aerodynamics are the same tensors.
fn flat_sail(area: f64) -> Sail {
    Sail::new(flat_plate(area).unwrap(), Optics::ideal())
        .unwrap()
        .with_pressure(SolarPressure::point_source(ETA * P_1AU_N_M2).unwrap())
}

#[test]
fn the_flat_tensor_sail_reproduces_the_plate_acceleration() {
    let (area, mass) = (100.0, 2.0);
    let sail = flat_sail(area);
    let gas = FreeMolecular::default();
    let plate = FlatPlate::new(2.0 * ETA * P_1AU_N_M2 * area / mass, area / mass, gas).unwrap();
    let mut rng = Rng(5);
    for k in 0..20 {
        let (cond, radius, ct, cons) = conditions(&mut rng, k);
        let pb =
            TensorAttitudeProblem::inclination(&sail, &gas, mass, &cond, radius, ct, cons).unwrap();
        let mut n = rng.sphere();
        if n.dot(&cond.sun_tnh) < 0.0 {
            n = -n;
        }
        let r = axis_rotation(&n);
        let ours = pb.accel(&r, pb.regime(&r)) * pb.scale;
        let theirs = plate
            .acceleration(&n, &cond.sun_tnh, cond.density, cond.speed)
            .unwrap();
        assert!(
            (ours - theirs).norm() <= 1e-13 * pb.scale,
            "{ours:?} vs {theirs:?}"
        );
    }
}

#[test]
fn the_flat_tensor_sail_has_the_plate_optimum() {
    let (area, mass) = (100.0, 2.0);
    let sail = flat_sail(area);
    let gas = FreeMolecular::default();
    let plate = FlatPlate::new(2.0 * ETA * P_1AU_N_M2 * area / mass, area / mass, gas).unwrap();
    let mut rng = Rng(11);
    let mut ws = Workspace::new();
    let mut worst = 0.0_f64;
    for k in 0..cases("ATTITUDE_TENSOR_PLATE_CASES", 4) {
        let (cond, radius, ct, cons) = conditions(&mut rng, k);
        let pb =
            TensorAttitudeProblem::inclination(&sail, &gas, mass, &cond, radius, ct, cons).unwrap();
        let pp = AttitudeProblem::inclination(&plate, &cond, radius, ct, cons).unwrap();
        let theirs = solve_attitude(&pp, None, &mut ws).unwrap();
        for dof in [Dof::Axis, Dof::Full] {
            let ours = solve_tensor_attitude(&pb, dof).unwrap();
            let unit = pb.objective_norm * pb.scale;
            let gap = (ours.objective - theirs.objective) / unit;
            worst = worst.max(gap.abs());
            assert!(
                gap.abs() <= 1e-8,
                "case {k} {dof:?}: {} vs {} ({gap:e} of the scale)",
                ours.objective,
                theirs.objective
            );
            assert!(ours.max_violation <= 1e-10);
            assert!(!ours.fallback);
        }
    }
    println!("flat tensor sail vs plate: worst |gap| {worst:e} of the scale");
}

fn billowed_sail(alpha: f64) -> Sail {
    let q = Quadrature {
        nodes_u: 6,
        nodes_v: 24,
        edge_samples: 25,
    };
    Sail::new(
        circular_billowed_quadrature(6.0, alpha, q).unwrap(),
        Optics::new(0.88, 0.94, 0.79, 0.67, 0.05, 0.55).unwrap(),
    )
    .unwrap()
}

/// The best feasible point of a grid over the axis (α_N, β_N), on the regime each lies in.
fn grid_best(pb: &TensorAttitudeProblem, na: usize, nb: usize) -> Option<(f64, Vec3)> {
    let mut best: Option<(f64, Vec3)> = None;
    for i in 0..na {
        for j in 0..nb {
            let al = TAU * i as f64 / na as f64;
            let be = -0.5 * PI + PI * (j as f64 + 0.5) / nb as f64;
            let n = Vec3::new(be.cos() * al.cos(), be.cos() * al.sin(), be.sin());
            let r = axis_rotation(&n);
            let regime = pb.regime(&r);
            let a = pb.accel(&r, regime);
            let lit = pb.lit_margin(&r) >= 0.0;
            let ok = lit && pb.inequalities.iter().all(|(row, b)| row.dot(&a) >= *b);
            let v = pb.objective.dot(&a);
            if ok && best.is_none_or(|(b, _)| v > b) {
                best = Some((v, n));
            }
        }
    }
    best
}

/// The normalised objective (unit row · a/scale) of a solution.
fn normalised(pb: &TensorAttitudeProblem, objective: f64) -> f64 {
    objective / (pb.objective_norm * pb.scale)
}

#[test]
fn the_billowed_sail_beats_the_polished_grid() {
    let sail = billowed_sail(-0.15);
    let gas = FreeMolecular::default();
    let mass = 1.5;
    let (na, nb) = (
        cases("ATTITUDE_TENSOR_GRID_A", 120),
        cases("ATTITUDE_TENSOR_GRID_B", 60),
    );
    let mut rng = Rng(23);
    let mut worst = f64::NEG_INFINITY;
    let (mut compared, mut infeasible) = (0, 0);
    let n_cases = cases("ATTITUDE_TENSOR_GRID_CASES", 8);
    for k in 0..n_cases {
        let (mut cond, radius, ct, cons) = conditions(&mut rng, k);
        if k % 4 == 0 {
            // half the constrained cases with the Sun behind (t̂·r̂_s⊙ < 0), where SRP can
            // keep da/dt ≥ 0 against the drag of the lit sail
            cond.sun_tnh.x = -cond.sun_tnh.x.abs();
        }
        let pb =
            TensorAttitudeProblem::inclination(&sail, &gas, mass, &cond, radius, ct, cons).unwrap();
        let ours = solve_tensor_attitude(&pb, Dof::Axis).unwrap();
        assert!(ours.objective.is_finite() && ours.max_violation.is_finite());
        let Some((gv, gn)) = grid_best(&pb, na, nb) else {
            // no grid point is feasible: the solver either finds a feasible point the grid
            // misses or returns the plate's no-drag solution, flagged
            if ours.fallback {
                assert_eq!(ours.status, SolveStatus::Infeasible, "case {k}");
                // the plate's no-drag solution misses the constraints (by its residual)
                assert!(ours.max_violation > 0.0, "case {k}");
                assert_eq!(ours.kkt_residual, ours.max_violation, "case {k}");
                infeasible += 1;
            } else {
                assert!(ours.max_violation <= 1e-10, "case {k}");
            }
            continue;
        };
        compared += 1;
        let polished = polish_tensor_attitude(&pb, Dof::Axis, &axis_rotation(&gn)).unwrap();
        let reference = if polished.max_violation <= 1e-10 {
            gv.max(normalised(&pb, polished.objective))
        } else {
            gv
        };
        let value = normalised(&pb, ours.objective);
        assert!(!ours.fallback, "case {k}");
        assert_eq!(ours.status, SolveStatus::Optimal, "case {k}: {ours:?}");
        assert!(ours.kkt_residual <= 1e-6, "case {k}: {}", ours.kkt_residual);
        assert!(
            ours.max_violation <= 1e-10,
            "case {k}: {}",
            ours.max_violation
        );
        // every facet lit at the solution (the tensor closed form holds)
        let r_body = ours.rotation.transpose() * (-cond.sun_tnh);
        assert_eq!(sail.parts()[0].tensors.back_lit_count(&r_body).unwrap(), 0);
        assert!(
            value >= reference - 1e-9 * reference.abs().max(1e-3),
            "case {k}: ours {value:e}, grid {reference:e} ({:?})",
            ours.regime
        );
        worst = worst.max(reference - value);
        // the solution is stationary: polished again (from the optimum, often on the lit
        // boundary, where the subproblem's step is Clarabel's tolerance) it ends optimal,
        // not lower
        let again = polish_tensor_attitude(&pb, Dof::Axis, &ours.rotation).unwrap();
        assert_eq!(again.status, SolveStatus::Optimal, "case {k}: {again:?}");
        assert!(
            normalised(&pb, again.objective) >= value - 1e-12,
            "case {k}"
        );
    }
    assert!(2 * compared >= n_cases, "{compared} of {n_cases} compared");
    println!(
        "billowed sail vs grid {na}×{nb}: {compared} compared, {infeasible} infeasible, \
         worst shortfall {worst:e} of the scale"
    );
}

#[test]
fn three_dof_agrees_with_two_dof_for_an_axisymmetric_sail() {
    let sail = Sail::new(
        circular_billowed(6.0, -0.1).unwrap(),
        Optics::new(0.88, 0.94, 0.79, 0.67, 0.05, 0.55).unwrap(),
    )
    .unwrap();
    let gas = FreeMolecular::default();
    let mut rng = Rng(31);
    let mut worst = 0.0_f64;
    for k in 0..cases("ATTITUDE_TENSOR_DOF_CASES", 2) {
        // 3k: both signs of cos θ and both constraint sets within the first two cases
        let (cond, radius, ct, cons) = conditions(&mut rng, 3 * k);
        let pb =
            TensorAttitudeProblem::inclination(&sail, &gas, 1.5, &cond, radius, ct, cons).unwrap();
        let two = solve_tensor_attitude(&pb, Dof::Axis).unwrap();
        let three = solve_tensor_attitude(&pb, Dof::Full).unwrap();
        assert_eq!(two.fallback, three.fallback, "case {k}");
        if two.fallback {
            // nothing feasible for either (the lit sail cannot keep da/dt ≥ 0 here)
            assert_eq!(three.status, SolveStatus::Infeasible, "case {k}");
            continue;
        }
        let gap = normalised(&pb, three.objective - two.objective);
        worst = worst.max(gap.abs());
        assert!(
            gap.abs() <= 1e-7,
            "case {k}: {gap:e} ({:?} / {:?})",
            two.regime,
            three.regime
        );
        if two.regime != FlowRegime::Band {
            assert!((two.axis_tnh - three.axis_tnh).norm() <= 1e-4, "case {k}");
        }
        for sol in [&two, &three] {
            assert_eq!(sol.status, SolveStatus::Optimal, "case {k}: {sol:?}");
            assert!(sol.max_violation <= 1e-10, "case {k}");
        }
    }
    println!("3-DOF vs 2-DOF: worst |gap| {worst:e} of the scale");
}

fn named(e: SailError, name: &str) {
    match e {
        SailError::InvalidArgument { name: n, .. } => assert_eq!(n, name),
        other => panic!("expected InvalidArgument({name}), got {other:?}"),
    }
}

#[test]
fn bad_input_is_named() {
    let sail = billowed_sail(-0.1);
    let gas = FreeMolecular::default();
    let cond = Conditions {
        sun_tnh: Vec3::new(0.0, 0.6, 0.8),
        density: 1e-12,
        speed: 7600.0,
    };
    let r = 7e6;
    let mk = |m: f64, c: &Conditions| {
        TensorAttitudeProblem::inclination(&sail, &gas, m, c, r, 0.5, "sma_nondecreasing")
    };
    named(mk(f64::NAN, &cond).unwrap_err(), "mass_kg");
    named(mk(-1.0, &cond).unwrap_err(), "mass_kg");
    let mut c = cond;
    c.sun_tnh = Vec3::new(0.0, 1.0, 1.0);
    named(mk(1.0, &c).unwrap_err(), "sun_tnh");
    let mut c = cond;
    c.density = -1.0;
    named(mk(1.0, &c).unwrap_err(), "density");
    let mut c = cond;
    c.speed = f64::NAN;
    named(mk(1.0, &c).unwrap_err(), "speed");
    named(
        TensorAttitudeProblem::inclination(&sail, &gas, 1.0, &cond, r, 2.0, "none").unwrap_err(),
        "cos_theta",
    );
    named(
        TensorAttitudeProblem::inclination(&sail, &gas, 1.0, &cond, r, 0.5, "x").unwrap_err(),
        "constraint",
    );
    let pb = mk(1.0, &cond).unwrap();
    let mut bad = sail_core::Mat3::identity();
    bad[(0, 0)] = 2.0;
    named(
        polish_tensor_attitude(&pb, Dof::Full, &bad).unwrap_err(),
        "start",
    );
    named(Dof::from_count(4).unwrap_err(), "dof");
    // facets facing opposite ways: never every one lit
    let two_sided = sail_core::SailTensors::from_facets(sail_core::FacetSet {
        normals: vec![Vec3::z(), -Vec3::z()],
        areas: vec![1.0, 1.0],
        centroids: vec![Vec3::zeros(), Vec3::x()],
        exact: true,
    })
    .unwrap();
    let two_sided = Sail::new(two_sided, Optics::ideal()).unwrap();
    named(
        TensorAttitudeProblem::inclination(&two_sided, &gas, 1.0, &cond, r, 0.5, "none")
            .unwrap_err(),
        "sail",
    );
    // a vacuum and a grazing cos θ are valid: finite results, never NaN
    let mut c = cond;
    c.density = 0.0;
    for ct in [0.0, -1.0] {
        let pb = TensorAttitudeProblem::inclination(&sail, &gas, 1.0, &c, r, ct, "none").unwrap();
        let sol = solve_tensor_attitude(&pb, Dof::Axis).unwrap();
        assert!(sol.objective.is_finite() && sol.a_tnh.iter().all(|v| v.is_finite()));
        assert!(sol.rotation.iter().all(|v| v.is_finite()) && sol.kkt_residual.is_finite());
    }
}
