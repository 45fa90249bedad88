//! The constrained flat-plate attitude solver (paper 001 §III-C–IV) against independent
//! routes: a dense grid over (α_N, β_N) polished by a compass search, random conditions over
//! the Sun sphere, altitude 300–1000 km and a0 0.05–0.5 mm/s², both signs of cos θ and both
//! constraint sets; bad input and infeasible constraint sets.

use sail_core::guidance::attitude::{
    solve_attitude, solve_attitude_warm, solve_paper_law, AttitudeProblem, Conditions, GaussRows,
    Objective, Rate, RateBound, SolveStatus, Workspace,
};
use sail_core::leo::{ExponentialAtmosphere, FlatPlate, FreeMolecular, MU_EARTH, R_EARTH_M};
use sail_core::orbit::frames::unit_from_angles;
use sail_core::orbit::Keplerian;
use sail_core::{SailError, Vec3};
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

/// One random case of the paper's law.
struct Case {
    plate: FlatPlate,
    cond: Conditions,
    radius: f64,
    cos_theta: f64,
    constraint: &'static str,
}

fn random_case(rng: &mut Rng, k: usize) -> Case {
    let alt = rng.range(300e3, 1000e3);
    let a0 = rng.range(0.05e-3, 0.5e-3);
    let am = a0 / (2.0 * 0.85 * 4.56e-6);
    let plate = FlatPlate::new(a0, am, FreeMolecular::default()).unwrap();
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
        "perigee_nondecreasing"
    };
    Case {
        plate,
        cond,
        radius,
        cos_theta,
        constraint,
    }
}

/// Objective (normalised) and feasibility of a normal, straight from the plate's
/// accelerations (not the solver's model).
fn evaluate(p: &AttitudeProblem, n: &Vec3) -> (f64, f64) {
    let c = &p.conditions;
    let a = p
        .plate
        .acceleration(n, &c.sun_tnh, c.density, c.speed)
        .unwrap()
        / p.scale;
    let mut viol = (-c.sun_tnh.dot(n)).max(0.0);
    for (row, b) in &p.inequalities {
        viol = viol.max(b - row.dot(&a));
    }
    (p.objective.dot(&a), viol)
}

/// The best of a 720 × 360 grid over (α_N, β_N), polished by a compass search (8
/// directions, step halved to 1e-13 rad) that keeps every constraint within `tol`.
fn grid_optimum(p: &AttitudeProblem, tol: f64) -> f64 {
    let f = |al: f64, be: f64| {
        let n = unit_from_angles(al, be.clamp(-PI / 2.0, PI / 2.0)).unwrap();
        let (v, viol) = evaluate(p, &n);
        if viol <= tol {
            v
        } else {
            f64::NEG_INFINITY
        }
    };
    let (na, nb) = (720, 360);
    let mut best = (f64::NEG_INFINITY, 0.0, 0.0);
    for i in 0..na {
        let al = TAU * i as f64 / na as f64;
        for j in 0..=nb {
            let be = -PI / 2.0 + PI * j as f64 / nb as f64;
            let v = f(al, be);
            if v > best.0 {
                best = (v, al, be);
            }
        }
    }
    let (mut v, mut al, mut be) = best;
    let mut h = TAU / na as f64;
    let dirs = [
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
        (0.0, -1.0),
        (1.0, 1.0),
        (1.0, -1.0),
        (-1.0, 1.0),
        (-1.0, -1.0),
    ];
    while h > 1e-13 {
        let mut moved = false;
        for (da, db) in dirs {
            let w = f(al + h * da, be + h * db);
            if w > v {
                (v, al, be) = (w, al + h * da, be + h * db);
                moved = true;
            }
        }
        if !moved {
            h *= 0.5;
        }
    }
    v
}

fn problem(c: &Case) -> AttitudeProblem {
    AttitudeProblem::inclination(&c.plate, &c.cond, c.radius, c.cos_theta, c.constraint).unwrap()
}

#[test]
fn solver_beats_the_polished_grid_on_random_conditions() {
    let mut rng = Rng(9);
    let mut ws = Workspace::new();
    // ATTITUDE_GRID_CASES overrides the sample (e.g. 10000 for the full run, in release)
    let cases = std::env::var("ATTITUDE_GRID_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(12);
    let mut worst: f64 = f64::NEG_INFINITY;
    let mut worst_rel: f64 = f64::NEG_INFINITY;
    // ATTITUDE_GRID_FIRST skips the cases before it (to rerun one case of the full run)
    let first: usize = std::env::var("ATTITUDE_GRID_FIRST")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    for k in 0..cases {
        let case = random_case(&mut rng, k);
        if k < first {
            continue;
        }
        let p = problem(&case);
        let sol = solve_attitude(&p, None, &mut ws).unwrap();
        assert!(!sol.fallback, "case {k}: {sol:?}");
        let (v, viol) = evaluate(&p, &sol.normal_tnh);
        assert!(viol <= 1e-10, "case {k}: violation {viol:e}");
        assert!((sol.normal_tnh.norm() - 1.0).abs() < 1e-14);
        let g = grid_optimum(&p, 0.0);
        worst = worst.max(g - v);
        if g.abs() > 1e-6 {
            worst_rel = worst_rel.max((g - v) / g.abs());
        }
        // 1e-9 relative to the optimum, or to the objective's own scale where the optimum is
        // smaller (|w·a/scale| ≤ |w|: an optimum ~1e-10 of it, as in a case whose best
        // feasible rate is nearly zero, is resolved to the solver's absolute accuracy)
        assert!(
            v >= g - 1e-9 * g.abs().max(p.objective.norm()),
            "case {k}: solver {v:e} < grid {g:e}; {sol:?}"
        );
    }
    eprintln!(
        "{cases} cases: worst shortfall against the grid {worst:e} (units of the acceleration \
         scale), {worst_rel:e} relative where the optimum exceeds 1e-6"
    );
}

#[test]
fn a_warm_solve_from_the_seam_reaches_the_cold_optimum() {
    // from an edge-on normal (the seam, solved as a one-dimensional problem) the warm solve
    // must still find an optimum off the seam or in another region (its cold fallback)
    let mut rng = Rng(21);
    let mut ws = Workspace::new();
    let (mut on_seam, mut off_seam) = (0, 0);
    for k in 0..60 {
        let p = problem(&random_case(&mut rng, k));
        let s = p.conditions.sun_tnh;
        let prev = Vec3::new(0.0, s.y, s.z).normalize();
        let warm = solve_attitude_warm(&p, &prev, &mut ws).unwrap();
        let cold = solve_attitude(&p, None, &mut ws).unwrap();
        let scale = cold.objective.abs().max(p.objective.norm());
        // 1e-14: an optimum just off the seam (t.N ~ 5e-4) is above the seam's best by ~3e-12
        // of the scale here, and the warm solve must leave the seam for it
        assert!(
            warm.objective >= cold.objective - 1e-14 * scale,
            "case {k}: warm {:e} < cold {:e}",
            warm.objective,
            cold.objective
        );
        assert!(evaluate(&p, &warm.normal_tnh).1 <= 1e-10, "case {k}");
        if cold.normal_tnh.x == 0.0 {
            on_seam += 1;
        } else {
            off_seam += 1;
        }
    }
    // both kinds of optimum are exercised
    assert!(
        on_seam > 0 && off_seam > 0,
        "{on_seam} on, {off_seam} off the seam"
    );
}

/// The problem of `case` and its neighbour: the Sun 0.5° further along (about the axis
/// r̂_s⊙ × ĥ) and cos θ moved by 0.01.
fn neighbouring_pair(case: &Case) -> (AttitudeProblem, AttitudeProblem) {
    let s = case.cond.sun_tnh;
    let axis = s.cross(&Vec3::z());
    let axis = if axis.norm() > 1e-6 {
        axis.normalize()
    } else {
        Vec3::x()
    };
    let turned = nalgebra::Rotation3::from_axis_angle(
        &nalgebra::Unit::new_normalize(axis),
        0.5f64.to_radians(),
    ) * s;
    let c2 = (case.cos_theta + 0.01).clamp(-1.0, 1.0);
    let cond = Conditions {
        sun_tnh: turned.normalize(),
        ..case.cond
    };
    let next =
        AttitudeProblem::inclination(&case.plate, &cond, case.radius, c2, case.constraint).unwrap();
    (problem(case), next)
}

#[test]
fn warm_solves_that_went_astray_in_a_long_run_reach_the_certified_cold_optimum() {
    // three pairs of the long run of the test below (seed 33). In 4531 and 9033 the warm solve
    // kept an edge-on point of no force or the seam's best beside a certified optimum on a
    // rate constraint (d(a(1 − e))/dt ≥ 0 in 4531, a_t ≥ 0 in 9033), 5.2e-4 and 4.9e-4 of |w|
    // above it: from the lattice starts nearest it Newton's method without that constraint
    // overshoots across it and its next step is too long, and the constraint violated there
    // must join the active set. In 6182 the lattice starts nearest the optimum (on a
    // constraint, 0.9 % above the warm solve's) converge unconstrained to a saddle between it
    // and a maximum on the seam, which must be left to both sides. In 5799 the cold solve the
    // warm one falls back on, seeded with the previous normal, kept the SQP method's stop
    // from that seed (2e-7 from the maximum on a constraint, 2e-13 above it in the objective,
    // KKT residual 3.7e-7) over the same maximum certified from other starts
    let mut rng = Rng(33);
    let mut ws = Workspace::new();
    for k in 0..=9033 {
        let case = random_case(&mut rng, k);
        if ![4531, 5799, 6182, 9033].contains(&k) {
            continue;
        }
        let (p1, p2) = neighbouring_pair(&case);
        let prev = solve_attitude(&p1, None, &mut ws).unwrap().normal_tnh;
        let warm = solve_attitude_warm(&p2, &prev, &mut ws).unwrap();
        let cold = solve_attitude(&p2, None, &mut ws).unwrap();
        let (vw, vc) = (
            evaluate(&p2, &warm.normal_tnh).0,
            evaluate(&p2, &cold.normal_tnh).0,
        );
        assert!(
            cold.normal_tnh.x != 0.0 && vc > 4e-4 && cold.status == SolveStatus::Optimal,
            "case {k}: {cold:?}"
        );
        assert!(
            vw >= vc - 1e-9 * vc.abs().max(p2.objective.norm()),
            "case {k}: {warm:?}"
        );
        assert_eq!(warm.status, SolveStatus::Optimal, "case {k}");
    }
}

#[test]
fn a_warm_solve_from_a_neighbouring_optimum_reaches_the_cold_optimum() {
    // the Sun 0.5° further along and cos θ moved by 0.01: the warm solve (Newton on the KKT
    // conditions with the previous active set, else the SQP method, else cold) must reach
    // the cold solve's objective; with ATTITUDE_WARM_CASES for a longer run
    let cases = std::env::var("ATTITUDE_WARM_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(80);
    let mut rng = Rng(33);
    let mut ws = Workspace::new();
    let mut stalled = 0;
    let mut failures = Vec::new();
    // ATTITUDE_WARM_FIRST skips the cases before it (to rerun one case of a longer run)
    let first: usize = std::env::var("ATTITUDE_WARM_FIRST")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    for k in 0..cases {
        let case = random_case(&mut rng, k);
        if k < first {
            continue;
        }
        let (p1, p2) = neighbouring_pair(&case);
        let prev = solve_attitude(&p1, None, &mut ws).unwrap().normal_tnh;
        let warm = solve_attitude_warm(&p2, &prev, &mut ws).unwrap();
        let cold = solve_attitude(&p2, None, &mut ws).unwrap();
        // in the normalised units of the grid check (w·a/scale, |w·a/scale| ≤ |w|): the
        // solutions' own objectives are in the rates' units, ~1e-9 for these sails, where
        // 1e-9 of |w| would let a warm solve of no force pass beside a cold one of a_h =
        // 2.2e-5 m/s²
        let (vw, viol) = evaluate(&p2, &warm.normal_tnh);
        let vc = evaluate(&p2, &cold.normal_tnh).0;
        if vw < vc - 1e-9 * vc.abs().max(p2.objective.norm()) {
            failures.push(format!("case {k}: warm {vw:e} < cold {vc:e}; {warm:?}"));
        }
        if viol > 1e-10 {
            failures.push(format!("case {k}: violation {viol:e}"));
        }
        // a warm solve is certified wherever the cold one is
        if cold.status == SolveStatus::Optimal {
            if warm.status != SolveStatus::Optimal {
                failures.push(format!("case {k}: cold certified, warm {warm:?}"));
            }
        } else {
            stalled += 1;
        }
    }
    // every case runs before the verdict: a long run reports all it finds
    eprintln!(
        "{cases} warm solves; {stalled} cold solves not certified; {} failures",
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_workspace_carries_nothing_from_one_problem_to_the_next() {
    // the workspace keeps the lattice screening's buffers between solves: a warm solve after
    // solves of other problems (other constraint sets: other rows of violation) is the warm
    // solve in a fresh workspace, to the bit
    let mut rng = Rng(91);
    let mut used = Workspace::new();
    for k in 0..60 {
        let case = random_case(&mut rng, k);
        let p = problem(&case);
        let prev = solve_attitude(&p, None, &mut Workspace::new())
            .unwrap()
            .normal_tnh;
        let cond = Conditions {
            sun_tnh: (case.cond.sun_tnh + Vec3::new(0.004, -0.003, 0.002)).normalize(),
            ..case.cond
        };
        let next = AttitudeProblem::inclination(
            &case.plate,
            &cond,
            case.radius,
            case.cos_theta,
            case.constraint,
        )
        .unwrap();
        let fresh = solve_attitude_warm(&next, &prev, &mut Workspace::new()).unwrap();
        let reused = solve_attitude_warm(&next, &prev, &mut used).unwrap();
        assert_eq!(fresh, reused, "case {k}");
    }
}

fn name_of(e: &SailError) -> String {
    match e {
        SailError::InvalidArgument { name, .. } => name.clone(),
        other => panic!("not InvalidArgument: {other:?}"),
    }
}

#[test]
fn general_objectives_beat_the_grid_on_an_eccentric_orbit() {
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let el = Keplerian::new(R_EARTH_M + 800e3, 0.05, 0.9, 0.3, 1.1, 2.0).unwrap();
    let rows = GaussRows::from_elements(&el, MU_EARTH).unwrap();
    let r = el.radius_m();
    let cond = Conditions {
        sun_tnh: unit_from_angles(3.6, -0.3).unwrap(),
        density: ExponentialAtmosphere.density(r - R_EARTH_M).unwrap(),
        speed: 7400.0,
    };
    let sets: Vec<(Objective, Vec<RateBound>)> = vec![
        (Objective::maximize(Rate::SemiMajorAxis), vec![]),
        (
            Objective::from_name("-e").unwrap(),
            vec![RateBound::non_decreasing(Rate::SemiMajorAxis)],
        ),
        (
            Objective::maximize(Rate::Eccentricity),
            vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
        ),
        (
            Objective::maximize(Rate::Raan),
            vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
        ),
        (
            Objective::new(vec![
                (Rate::Inclination, 1.0),
                (Rate::ArgumentOfPerigee, -0.01),
            ])
            .unwrap(),
            vec![RateBound {
                rate: Rate::SemiMajorAxis,
                lower: 0.0,
                upper: 0.05,
            }],
        ),
    ];
    let mut ws = Workspace::new();
    for (k, (obj, bounds)) in sets.iter().enumerate() {
        let p = AttitudeProblem::new(&plate, &cond, &rows, obj, bounds).unwrap();
        let sol = solve_attitude(&p, None, &mut ws).unwrap();
        assert_eq!(sol.status, SolveStatus::Optimal, "set {k}: {sol:?}");
        let (v, viol) = evaluate(&p, &sol.normal_tnh);
        assert!(viol <= 1e-10, "set {k}: violation {viol:e}");
        let g = grid_optimum(&p, 0.0);
        assert!(
            v >= g - 1e-9 * g.abs() - 1e-13,
            "set {k}: solver {v:e} < grid {g:e}; {sol:?}"
        );
        // the reported objective is the rate itself
        let rate = obj.row(&rows).unwrap().dot(&sol.a_tnh);
        assert!((sol.objective - rate).abs() <= 1e-12 * rate.abs().max(1e-30));
    }
}

#[test]
fn bad_input_is_an_invalid_argument_naming_it() {
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let good = Conditions {
        sun_tnh: Vec3::new(0.6, 0.0, 0.8),
        density: 1e-13,
        speed: 7500.0,
    };
    let r = R_EARTH_M + 700e3;
    let bad = |c: Conditions| {
        AttitudeProblem::inclination(&plate, &c, r, 0.5, "sma_nondecreasing").unwrap_err()
    };
    assert_eq!(
        name_of(&bad(Conditions {
            sun_tnh: Vec3::new(0.6, 0.0, 0.9),
            ..good
        })),
        "sun_tnh"
    );
    assert_eq!(
        name_of(&bad(Conditions {
            sun_tnh: Vec3::new(f64::NAN, 0.0, 0.8),
            ..good
        })),
        "sun_tnh"
    );
    assert_eq!(
        name_of(&bad(Conditions {
            density: -1e-13,
            ..good
        })),
        "density"
    );
    assert_eq!(
        name_of(&bad(Conditions {
            density: f64::NAN,
            ..good
        })),
        "density"
    );
    assert_eq!(
        name_of(&bad(Conditions {
            speed: -1.0,
            ..good
        })),
        "speed"
    );
    assert_eq!(
        name_of(&Objective::from_name("inclinaton").unwrap_err()),
        "objective"
    );
    assert_eq!(
        name_of(&RateBound::set_from_name("sma").unwrap_err()),
        "constraint"
    );
    let e = AttitudeProblem::inclination(&plate, &good, r, 1.5, "none").unwrap_err();
    assert_eq!(name_of(&e), "cos_theta");
    // ω is undefined on a circular orbit
    let rows = GaussRows::circular(r, MU_EARTH, 0.3).unwrap();
    let e = AttitudeProblem::new(
        &plate,
        &good,
        &rows,
        &Objective::maximize(Rate::ArgumentOfPerigee),
        &[],
    )
    .unwrap_err();
    assert_eq!(name_of(&e), "rate");
    let e = AttitudeProblem::new(
        &plate,
        &good,
        &rows,
        &Objective::maximize(Rate::Inclination),
        &[RateBound {
            rate: Rate::SemiMajorAxis,
            lower: 1.0,
            upper: 0.0,
        }],
    )
    .unwrap_err();
    assert_eq!(name_of(&e), "bounds");
    let p = AttitudeProblem::inclination(&plate, &good, r, 0.5, "none").unwrap();
    let e = solve_attitude(
        &p,
        Some(&Vec3::new(f64::NAN, 0.0, 1.0)),
        &mut Workspace::new(),
    )
    .unwrap_err();
    assert_eq!(name_of(&e), "previous");
}

#[test]
fn an_infeasible_constraint_set_is_a_status_with_the_nds_flagged() {
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let r = R_EARTH_M + 700e3;
    let cond = Conditions {
        sun_tnh: Vec3::new(0.6, 0.0, 0.8),
        density: 1e-13,
        speed: 7500.0,
    };
    let rows = GaussRows::circular(r, MU_EARTH, 0.5).unwrap();
    // da/dt ≥ 1 m/s is beyond any attitude of this plate (|a| ≤ 0.2 mm/s² gives ≲ 0.5 m/s)
    let p = AttitudeProblem::new(
        &plate,
        &cond,
        &rows,
        &Objective::maximize(Rate::Inclination),
        &[RateBound {
            rate: Rate::SemiMajorAxis,
            lower: 1.0,
            upper: f64::INFINITY,
        }],
    )
    .unwrap();
    let sol = solve_attitude(&p, None, &mut Workspace::new()).unwrap();
    assert_eq!(sol.status, SolveStatus::Infeasible);
    assert!(sol.fallback && sol.max_violation > 0.0);
    let nds = sail_core::leo::optima::no_drag_solution(
        &cond.sun_tnh,
        sail_core::leo::optima::Extremum::Max,
    )
    .unwrap();
    assert!((sol.normal_tnh - nds).norm() < 1e-15);
}

/// Cases of the fast-path comparison (the default test; `ATTITUDE_CASES` overrides it, e.g.
/// 10000 for the full run).
fn comparison_cases() -> usize {
    std::env::var("ATTITUDE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(60)
}

#[test]
fn the_paper_law_structure_holds() {
    // N = (−sin ξ, cos ξ cos d, cos ξ sin d): a_t = sin ξ · G(ξ, d) and, on a_t = 0 with
    // t·N ≠ 0, a_h = −2κσ_t a0 N_h (κ = ½ρv²(A/m)/a0)
    let mut rng = Rng(3);
    let gas = FreeMolecular::default();
    for _ in 0..2000 {
        let a0 = rng.range(0.05e-3, 0.5e-3);
        let plate = FlatPlate::new(a0, 25.0, gas).unwrap();
        let (rho, v) = (rng.range(0.0, 5e-12), 7500.0);
        let q = 0.5 * rho * v * v * plate.area_to_mass;
        let s = rng.sphere();
        let (xi, d) = (rng.range(-PI / 2.0, PI / 2.0), rng.range(0.0, TAU));
        let n = Vec3::new(-xi.sin(), xi.cos() * d.cos(), xi.cos() * d.sin());
        if s.dot(&n) < 0.0 {
            continue;
        }
        let a = plate.acceleration(&n, &s, rho, v).unwrap();
        let (u, c) = (s.dot(&n), n.x);
        let g = a0 * u * u
            - 2.0
                * q
                * xi.sin().signum()
                * (gas.sigma_t + gas.eps1() * c.abs() + gas.eps2() * c * c);
        assert!((a.x - xi.sin() * g).abs() <= 1e-14 * (a0 + q));
        // move along the meridian of d to the boundary G = 0 (if it is crossed) and check a_h
        let gxi = |x: f64| {
            let m = Vec3::new(-x.sin(), x.cos() * d.cos(), x.cos() * d.sin());
            let (u, c) = (s.dot(&m), m.x);
            a0 * u * u - 2.0 * q * (gas.sigma_t + gas.eps1() * c.abs() + gas.eps2() * c * c)
        };
        let (mut lo, mut hi) = (1e-9, PI / 2.0 - 1e-9);
        if q == 0.0 || gxi(lo).signum() == gxi(hi).signum() {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if gxi(mid).signum() == gxi(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let m = Vec3::new(-lo.sin(), lo.cos() * d.cos(), lo.cos() * d.sin());
        if s.dot(&m) < 0.0 {
            continue;
        }
        let a = plate.acceleration(&m, &s, rho, v).unwrap();
        assert!(a.x.abs() <= 1e-12 * (a0 + q), "a_t = {:e}", a.x);
        let kappa = q / a0;
        assert!((a.z + 2.0 * kappa * gas.sigma_t * a0 * m.z).abs() <= 1e-12 * (a0 + q));
    }
}

#[test]
fn the_fast_path_agrees_with_the_general_solver() {
    let mut rng = Rng(17);
    let mut ws = Workspace::new();
    let n = comparison_cases();
    let mut worst: f64 = 0.0;
    for k in 0..n {
        let mut case = random_case(&mut rng, k);
        case.constraint = "sma_nondecreasing";
        let p = problem(&case);
        let fast = solve_paper_law(&p).unwrap().expect("the paper's law");
        let general = solve_attitude(&p, None, &mut ws).unwrap();
        let (vf, violf) = evaluate(&p, &fast.normal_tnh);
        let (vg, _) = evaluate(&p, &general.normal_tnh);
        assert!(violf <= 1e-10, "case {k}: fast violation {violf:e}");
        let rel = (vf - vg).abs() / vg.abs().max(1e-300);
        worst = worst.max(rel);
        // 1e-9 relative, with a floor of 1e-13 of the acceleration scale for objectives
        // that vanish (the Sun edge-on to every useful attitude)
        assert!(
            (vf - vg).abs() <= 1e-9 * vg.abs() + 1e-13,
            "case {k}: fast {vf:e} vs general {vg:e}\n{fast:?}\n{general:?}"
        );
    }
    eprintln!("{n} cases: worst relative difference {worst:e}");
}

/// Contexts along a circular orbit of radius `r` inclined by 0.5 rad, the Sun fixed in
/// inertial space, 12 points over one revolution.
fn orbit_contexts(r: f64) -> Vec<sail_core::steering::LeoContext> {
    use sail_core::orbit::Tnh;
    let v = (MU_EARTH / r).sqrt();
    let sun = Vec3::new(-0.3, 0.8, 0.2).normalize();
    (0..12)
        .map(|k| {
            let th = TAU * k as f64 / 12.0;
            let el = Keplerian::new(r, 0.0, 0.5, 0.2, 0.0, th).unwrap();
            let st = el.to_state(MU_EARTH).unwrap();
            let f = Tnh::from_state(&st).unwrap();
            sail_core::steering::LeoContext {
                t_s: th / v * r,
                r_m: st.r_m,
                v_m_s: st.v_m_s,
                sun_tnh: f.vector_from_inertial(&sun),
                density_kg_m3: ExponentialAtmosphere.density(r - R_EARTH_M).unwrap(),
                relative_speed_m_s: v,
                sunlit_fraction: 1.0,
                mu_m3_s2: MU_EARTH,
            }
        })
        .collect()
}

#[test]
fn the_steering_law_follows_the_solver_along_an_orbit() {
    use sail_core::steering::{ConstrainedAttitude, PlateSteering};
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let r = R_EARTH_M + 650e3;
    let paper = ConstrainedAttitude::paper(plate).unwrap();
    let general = ConstrainedAttitude::new(
        plate,
        Objective::maximize(Rate::Eccentricity),
        vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
    )
    .unwrap();
    let local = ConstrainedAttitude::new(
        plate,
        Objective::maximize(Rate::Eccentricity),
        vec![RateBound::non_decreasing(Rate::PerigeeRadius)],
    )
    .unwrap()
    .local();
    let mut ws = Workspace::new();
    let mut warm_iterations = Vec::new();
    for (k, ctx) in orbit_contexts(r).iter().enumerate() {
        // the paper's law: the fast path, equal to a cold general solve of the same problem
        let p = paper.problem_at(ctx).unwrap();
        let law = paper.solve_at(ctx).unwrap();
        let cold = solve_attitude(&p, None, &mut ws).unwrap();
        let (vl, viol) = evaluate(&p, &law.normal_tnh);
        let (vc, _) = evaluate(&p, &cold.normal_tnh);
        assert!(
            viol <= 1e-10 && (vl - vc).abs() <= 1e-9 * vc.abs() + 1e-13,
            "point {k}"
        );
        assert_eq!(paper.normal_tnh(ctx).unwrap(), law.normal_tnh);
        // di/dt ≥ 0 wherever the law is feasible (the NDS gives ≥ 0 too)
        assert!(law.objective >= 0.0);
        // another objective, seeded with the previous normal, equal to a cold solve
        let p = general.problem_at(ctx).unwrap();
        let warm = general.solve_at(ctx).unwrap();
        let cold = solve_attitude(&p, None, &mut ws).unwrap();
        let (vw, viol) = evaluate(&p, &warm.normal_tnh);
        let (vc, _) = evaluate(&p, &cold.normal_tnh);
        assert!(viol <= 1e-10, "point {k}: violation {viol:e}");
        // 1e-9 relative, 1e-12 of the acceleration scale where the rate itself vanishes
        assert!(
            vw >= vc - 1e-9 * vc.abs() - 1e-12,
            "point {k}: seeded {vw:e} < cold {vc:e}"
        );
        // the local warm law: feasible, and few subproblems from the previous optimum
        let lw = local.solve_at(ctx).unwrap();
        assert!(evaluate(&p, &lw.normal_tnh).1 <= 1e-10, "point {k}");
        if k > 0 {
            warm_iterations.push(lw.iterations);
        }
    }
    warm_iterations.sort_unstable();
    let median = warm_iterations[warm_iterations.len() / 2];
    eprintln!(
        "warm solves: median {median} subproblems, max {:?}",
        warm_iterations.last()
    );
}

/// A state on a random inclined orbit, 500–900 km up, e < 0.05.
fn random_eccentric_state(rng: &mut Rng) -> sail_core::orbit::OrbitState {
    Keplerian::new(
        R_EARTH_M + rng.range(500e3, 900e3),
        rng.range(0.0, 0.05),
        rng.range(0.01, 3.0),
        rng.range(0.0, TAU),
        rng.range(0.0, TAU),
        rng.range(0.0, TAU),
    )
    .unwrap()
    .to_state(MU_EARTH)
    .unwrap()
}

#[test]
fn the_paper_law_without_gauss_rows_is_the_law_with_them() {
    // the steering law builds the paper's problem from sign(cos θ) alone (the di/dt row is
    // (r cos θ / h) ĥ, the da/dt row ∝ t̂ on any orbit): the same normal, switching value and
    // branches as the fast path on the problem of the osculating elements, on eccentric
    // inclined orbits
    use sail_core::guidance::attitude::fast::paper_law_seam_switch;
    use sail_core::orbit::Tnh;
    use sail_core::steering::{ConstrainedAttitude, LeoContext, PlateSteering};
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let law = ConstrainedAttitude::paper(plate).unwrap();
    let mut rng = Rng(41);
    for k in 0..400 {
        let st = random_eccentric_state(&mut rng);
        let f = Tnh::from_state(&st).unwrap();
        let r = st.r_m.norm();
        let ctx = LeoContext {
            t_s: 0.0,
            r_m: st.r_m,
            v_m_s: st.v_m_s,
            sun_tnh: f.vector_from_inertial(&rng.sphere()),
            density_kg_m3: ExponentialAtmosphere.density(r - R_EARTH_M).unwrap(),
            relative_speed_m_s: st.v_m_s.norm(),
            sunlit_fraction: rng.range(0.0, 1.0),
            mu_m3_s2: MU_EARTH,
        };
        let p = law.problem_at(&ctx).unwrap();
        let fast = solve_paper_law(&p).unwrap().expect("the paper's law");
        assert_eq!(law.normal_tnh(&ctx).unwrap(), fast.normal_tnh, "case {k}");
        let switch = paper_law_seam_switch(&p).unwrap().unwrap();
        assert_eq!(law.switching_value(1, &ctx).unwrap(), switch, "case {k}");
        let b = law.branches(&ctx).unwrap();
        assert_eq!(
            law.normal_tnh_on(&ctx, &b).unwrap(),
            fast.normal_tnh,
            "case {k}: {b:?}"
        );
    }
}

#[test]
fn the_paper_law_remembers_its_model_only_for_its_own_plate_and_context() {
    // a law's normal, seam switching function and kink function at a context are the same
    // whether the thread asked another law, or the same law at another context, just before
    // (the law remembers the last model it built on a thread): checked against a fresh thread
    use sail_core::orbit::Tnh;
    use sail_core::steering::{ConstrainedAttitude, LeoContext, PlateSteering};
    let gas = FreeMolecular::default();
    let laws = [
        ConstrainedAttitude::paper(FlatPlate::new(2e-4, 25.7998, gas).unwrap()).unwrap(),
        ConstrainedAttitude::paper(FlatPlate::new(2e-4, 12.9, gas).unwrap()).unwrap(),
        ConstrainedAttitude::paper(FlatPlate::new(1e-4, 25.7998, gas).unwrap()).unwrap(),
    ];
    let read = |law: &ConstrainedAttitude, ctx: &LeoContext| {
        (
            law.normal_tnh(ctx).unwrap(),
            law.switching_value(1, ctx).unwrap().to_bits(),
            law.kink_value(0, ctx).unwrap().to_bits(),
        )
    };
    let mut rng = Rng(43);
    let mut contexts = Vec::new();
    for _ in 0..60 {
        let st = random_eccentric_state(&mut rng);
        let f = Tnh::from_state(&st).unwrap();
        contexts.push(LeoContext {
            t_s: 0.0,
            r_m: st.r_m,
            v_m_s: st.v_m_s,
            sun_tnh: f.vector_from_inertial(&rng.sphere()),
            density_kg_m3: ExponentialAtmosphere
                .density(st.r_m.norm() - R_EARTH_M)
                .unwrap(),
            relative_speed_m_s: st.v_m_s.norm(),
            sunlit_fraction: 1.0,
            mu_m3_s2: MU_EARTH,
        });
    }
    let (mut differ, mut mirrored_differ) = (0, 0);
    for (k, ctx) in contexts.iter().enumerate() {
        let other = &contexts[(k + 1) % contexts.len()];
        for (i, law) in laws.iter().enumerate() {
            let fresh = std::thread::scope(|s| s.spawn(|| read(law, ctx)).join().unwrap());
            // after another law at the same context, then after this law at another one
            let _ = read(&laws[(i + 1) % laws.len()], ctx);
            assert_eq!(read(law, ctx), fresh, "context {k}, law {i}");
            let _ = read(law, other);
            assert_eq!(read(law, ctx), fresh, "context {k}, law {i}");
            // the same context but the position's z: at times the other sign of cos θ
            let mirrored = LeoContext {
                r_m: Vec3::new(ctx.r_m.x, ctx.r_m.y, -ctx.r_m.z),
                ..*ctx
            };
            let fresh_mirrored =
                std::thread::scope(|s| s.spawn(|| read(law, &mirrored)).join().unwrap());
            let _ = read(law, ctx);
            assert_eq!(read(law, &mirrored), fresh_mirrored, "context {k}, law {i}");
            mirrored_differ += usize::from(fresh_mirrored != fresh);
            differ += usize::from(read(&laws[(i + 1) % laws.len()], ctx) != fresh);
        }
    }
    // the laws differ: a model remembered for the wrong plate would be seen
    assert!(
        differ > 60,
        "{differ} of 180 readings differ between the laws"
    );
    assert!(
        mirrored_differ > 10,
        "{mirrored_differ} of 180 mirrored readings differ"
    );
}

#[test]
fn with_the_sun_ahead_the_optimum_is_the_nds() {
    // §IV: where the spacecraft travels towards the Sun (−π/2 < α⊙ < π/2) the optimum of the
    // paper's law is the NDS at any altitude — checked on the fast path (and so, by the
    // agreement test, on the general solver) over random conditions with drag
    let mut rng = Rng(29);
    let mut off_seam = 0;
    let n = 2000;
    for k in 0..n {
        let mut case = random_case(&mut rng, k);
        case.constraint = "sma_nondecreasing";
        if case.cond.sun_tnh.x <= 0.0 {
            case.cond.sun_tnh.x = -case.cond.sun_tnh.x;
        }
        let p = problem(&case);
        let sol = solve_paper_law(&p).unwrap().unwrap();
        if sol.branch != sail_core::guidance::attitude::SolutionBranch::NoDrag {
            off_seam += 1;
        }
    }
    eprintln!("Sun ahead: {off_seam} of {n} optima off the seam");
    assert_eq!(off_seam, 0);
}

#[test]
fn the_paper_law_switches_where_its_normal_jumps() {
    use sail_core::guidance::attitude::fast::paper_law_sign;
    use sail_core::guidance::attitude::SolutionBranch;
    use sail_core::steering::{ConstrainedAttitude, PlateSteering};
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let paper = ConstrainedAttitude::paper(plate).unwrap();
    assert_eq!(paper.switching_count(), 2);
    let mut seen = [false; 2];
    for r in [R_EARTH_M + 650e3, R_EARTH_M + 300e3] {
        for ctx in orbit_contexts(r) {
            let p = paper.problem_at(&ctx).unwrap();
            // 0: the sign of cos θ, that of the objective row ±ĥ
            let g0 = paper.switching_value(0, &ctx).unwrap();
            assert_eq!(g0.signum(), paper_law_sign(&p).unwrap(), "{ctx:?}");
            // 1: positive exactly where the optimum leaves the seam
            let g1 = paper.switching_value(1, &ctx).unwrap();
            let sol = paper.solve_at(&ctx).unwrap();
            let off_seam = sol.branch != SolutionBranch::NoDrag;
            assert_eq!(g1 > 0.0, off_seam, "{g1} {:?}", sol.branch);
            seen[usize::from(off_seam)] = true;
            let region = paper.region(&ctx).unwrap().unwrap();
            assert_eq!(region == "no_drag", !off_seam, "{region}");
        }
    }
    // both sides of the seam switch occur along these orbits
    assert!(seen[0] && seen[1], "{seen:?}");
}

#[test]
fn the_seam_switch_is_positive_exactly_off_the_seam_on_random_conditions() {
    use sail_core::guidance::attitude::fast::paper_law_seam_switch;
    use sail_core::guidance::attitude::SolutionBranch;
    let mut rng = Rng(47);
    let mut off_seam = 0;
    let n = 4000;
    for k in 0..n {
        let mut c = random_case(&mut rng, k);
        c.constraint = "sma_nondecreasing";
        let p = problem(&c);
        let g = paper_law_seam_switch(&p).unwrap().unwrap();
        let sol = solve_paper_law(&p).unwrap().unwrap();
        let off = sol.branch != SolutionBranch::NoDrag;
        assert_eq!(g > 0.0, off, "case {k}: {g:e} {:?}", sol.branch);
        off_seam += usize::from(off);
    }
    assert!(off_seam > n / 10, "{off_seam} of {n} off the seam");
}

#[test]
fn the_kink_function_has_the_sign_of_the_region_and_passes_through_zero_between_them() {
    // paper_law_kink: −1 on the seam (region "nds"), ≤ 0 on the boundary a_t = 0 ("full"),
    // > 0 in the interior ("srp_dominated"); where the normal moves continuously from the
    // boundary into the interior it vanishes on both sides of the move
    use sail_core::guidance::attitude::fast::paper_law_kink;
    use sail_core::guidance::attitude::SolutionBranch;
    let mut rng = Rng(53);
    let mut seen = [0usize; 3];
    for k in 0..4000 {
        let mut c = random_case(&mut rng, k);
        c.constraint = "sma_nondecreasing";
        let p = problem(&c);
        let g = paper_law_kink(&p).unwrap().unwrap();
        let sol = solve_paper_law(&p).unwrap().unwrap();
        match sol.branch {
            SolutionBranch::NoDrag => {
                assert_eq!(g, -1.0, "case {k}");
                seen[0] += 1;
            }
            SolutionBranch::Full => {
                assert!(g <= 1e-9, "case {k}: {g:e}");
                seen[1] += 1;
            }
            SolutionBranch::SrpDominated => {
                assert!(g > -1e-9, "case {k}: {g:e}");
                seen[2] += 1;
            }
        }
    }
    // (seen: 2921 on the seam, 51 on the boundary, 1028 in the interior)
    assert!(seen.iter().all(|&n| n > 30), "{seen:?}");
    // along a path of the Sun, where the function changes sign between the boundary and the
    // interior (bisected on its sign): it is small on both sides of the change, not a jump
    // (the regions' labels change where a_t = 1e-8, the activity tolerance, next to it)
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let r = R_EARTH_M + 700e3;
    let cond = Conditions {
        sun_tnh: Vec3::x(),
        density: ExponentialAtmosphere.density(700e3).unwrap(),
        speed: (MU_EARTH / r).sqrt(),
    };
    let at = |beta: f64| {
        let cond = Conditions {
            sun_tnh: unit_from_angles(3.6, beta).unwrap(),
            ..cond
        };
        let p = AttitudeProblem::paper_law_signed(&plate, &cond, 1.0).unwrap();
        (
            paper_law_kink(&p).unwrap().unwrap(),
            solve_paper_law(&p).unwrap().unwrap().branch,
        )
    };
    let off = |b: SolutionBranch| b != SolutionBranch::NoDrag;
    let path: Vec<f64> = (0..=400).map(|j| -1.2 + 2.4 * j as f64 / 400.0).collect();
    let mut moves = 0;
    for w in path.windows(2) {
        let ((g0, b0), (g1, b1)) = (at(w[0]), at(w[1]));
        if !(off(b0) && off(b1) && g0 * g1 < 0.0) {
            continue;
        }
        let (mut lo, mut hi) = (w[0], w[1]);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (at(mid).0 > 0.0) == (g0 > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let ((g0, b0), (g1, b1)) = (at(lo), at(hi));
        assert!(off(b0) && off(b1), "{b0:?} {b1:?} at {lo}");
        assert!(g0.abs() < 1e-9 && g1.abs() < 1e-9, "{g0:e} {g1:e} at {lo}");
        moves += 1;
    }
    assert!(
        moves > 0,
        "no move from the boundary into the interior along the path"
    );
}

#[test]
fn the_seam_switch_is_continuous_where_the_optimum_leaves_the_seam_continuously() {
    // The optimum leaves the NDS either with a jump (a point off the seam overtakes it) or
    // continuously (the back branch's ascent from the NDS into t̂·N̂ < 0 turns positive, or the
    // NDS reaches the boundary a_t = 0). The switching function changes sign at both; at a
    // continuous departure it is itself continuous, so that a root finder converges on it
    // (best-off-seam-minus-NDS alone jumps there, from ~0⁺ to the next local optimum).
    use sail_core::guidance::attitude::fast::{paper_law_normal, paper_law_seam_switch};
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    // the Sun turning about ĥ at elevation β while the altitude swings between 550 and
    // 850 km, as along an eccentric orbit
    let at = |beta: f64, tau: f64| {
        let alt = 700e3 + 150e3 * (tau + beta).cos();
        let radius = R_EARTH_M + alt;
        let cond = Conditions {
            sun_tnh: Vec3::new(beta.cos() * tau.cos(), beta.cos() * tau.sin(), beta.sin()),
            density: ExponentialAtmosphere.density(alt).unwrap(),
            speed: (MU_EARTH / radius).sqrt(),
        };
        let p =
            AttitudeProblem::inclination(&plate, &cond, radius, 0.7, "sma_nondecreasing").unwrap();
        (
            paper_law_seam_switch(&p).unwrap().unwrap(),
            paper_law_normal(&p).unwrap().unwrap(),
        )
    };
    let (mut smooth, mut jumps) = (0, 0);
    for beta in [-1.2, -0.6, -0.2, 0.3, 0.8] {
        let n = 720;
        let tau = |i: usize| TAU * i as f64 / n as f64;
        let mut g0 = at(beta, 0.0).0;
        for i in 1..=n {
            let g1 = at(beta, tau(i)).0;
            if (g0 > 0.0) != (g1 > 0.0) {
                let (mut lo, mut hi) = (tau(i - 1), tau(i));
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if (at(beta, mid).0 > 0.0) == (g0 > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let (a, b) = (at(beta, lo - 1e-9), at(beta, hi + 1e-9));
                if (a.1 - b.1).norm() < 1e-6 {
                    smooth += 1;
                    assert!(
                        a.0.abs() < 1e-7 && b.0.abs() < 1e-7,
                        "beta {beta}, tau {lo}: {} -> {}",
                        a.0,
                        b.0
                    );
                } else {
                    jumps += 1;
                }
            }
            g0 = g1;
        }
    }
    assert!(
        smooth >= 2 && jumps >= 2,
        "{smooth} continuous, {jumps} jumps"
    );
}

#[test]
fn the_followed_law_is_the_searched_law_wherever_its_switch_is_positive() {
    // Off the seam a full run follows the best point off the seam from one evaluation to the
    // next (paper_law_normal_tracked) and restarts where paper_law_track_switch turns
    // negative. Along revolutions (the Sun turning about ĥ at elevation β, the altitude
    // swinging by ±150 km about 450 or 750 km or ±250 km about 600 km, evaluations `step` apart as a run's stages are), the
    // followed law must be the globally searched one wherever that switch is positive; and
    // so too from a point followed from far away (`lag` steps back), where the switch must
    // say when the point reached is not the best.
    use sail_core::guidance::attitude::fast::{
        paper_law_normal_on, paper_law_normal_tracked, paper_law_track_switch, BOUNDARY, INTERIOR,
        SEAM_END, TRACK_TOLERANCE,
    };
    use sail_core::steering::Track;
    // (the problem scaled by its a0 depends on a0 only through A/m ∝ a0: one plate)
    let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
    let at = |(h0, swing): (f64, f64), beta: f64, tau: f64, sign: f64| {
        let alt = h0 + swing * (tau + beta).cos();
        let radius = R_EARTH_M + alt;
        let cond = Conditions {
            sun_tnh: Vec3::new(beta.cos() * tau.cos(), beta.cos() * tau.sin(), beta.sin()),
            density: ExponentialAtmosphere.density(alt).unwrap(),
            speed: (MU_EARTH / radius).sqrt(),
        };
        AttitudeProblem::paper_law_signed(&plate, &cond, sign).unwrap()
    };
    let (mut agreed, mut restarts, mut on) = (0, [0usize; 2], [0usize; 3]);
    // points where the followed one is the end of a boundary rising into the seam (the law
    // the NDS), followed there without a search
    let mut at_seam_end = 0;
    let grid = [(450e3, 150e3), (600e3, 250e3), (750e3, 150e3)]
        .into_iter()
        .flat_map(|h| [-1.3, -0.9, -0.5, -0.2, 0.0, 0.3, 0.6, 1.0, 1.4].map(|b| (h, b)));
    for (h0, beta) in grid {
        for sign in [1.0, -1.0] {
            for (step_deg, lag) in [(0.5, 1), (3.0, 1), (3.0, 10)] {
                let n = (360.0 / step_deg) as usize;
                let problem = |i: usize| at(h0, beta, (i as f64 * step_deg).to_radians(), sign);
                let mut track = Track::default();
                for i in lag..n + lag {
                    let p = problem(i);
                    if lag > 1 {
                        // the point followed from the optimum `lag` steps back
                        track = Track::default();
                        paper_law_normal_tracked(&problem(i - lag), sign, &mut track).unwrap();
                    }
                    let followed = paper_law_normal_tracked(&p, sign, &mut track)
                        .unwrap()
                        .unwrap();
                    let searched = paper_law_normal_on(&p, sign, false).unwrap().unwrap();
                    let g = paper_law_track_switch(&p, sign, &track).unwrap().unwrap();
                    let (vf, vs) = (evaluate(&p, &followed).0, evaluate(&p, &searched).0);
                    let at = format!("h {h0:?}, beta {beta}, sign {sign}, point {i}, lag {lag}");
                    if g <= 0.0 {
                        // the search's law is the better: the run restarts here, afresh
                        assert!(vs > vf, "{at}: searched {vs}, followed {vf}");
                        restarts[usize::from(lag > 1)] += 1;
                        track = Track::default();
                        continue;
                    }
                    assert!(vf >= vs - TRACK_TOLERANCE, "{at}: {vf} < searched {vs}");
                    if vf <= vs + TRACK_TOLERANCE {
                        let d = (followed - searched).norm();
                        assert!(d < 1e-6, "{at}: {followed:?} vs {searched:?}");
                    }
                    agreed += 1;
                    if track.piece == SEAM_END && track.point != Vec3::zeros() {
                        at_seam_end += 1;
                    }
                    if searched.x < -1e-9 {
                        on[usize::from(track.piece)] += 1;
                    }
                }
            }
        }
    }
    eprintln!(
        "{agreed} agreed, restarts {restarts:?}, off the seam on pieces {on:?}, \
         {at_seam_end} at the seam's end"
    );
    assert!(
        on[usize::from(BOUNDARY)] > 200 && on[usize::from(INTERIOR)] > 2000,
        "{on:?}"
    );
    assert!(at_seam_end > 100, "{at_seam_end}");
    // followed step by step the point is nearly always the best (at one point of these
    // paths the search finds another optimum 2e-3 rad away, 3.5e-6 of the scale higher)
    assert!(
        restarts[0] >= 1 && restarts[0] * 1000 < agreed,
        "{restarts:?} in {agreed}"
    );
}

#[test]
fn the_held_branches_continue_the_paper_law_past_its_switches() {
    use sail_core::guidance::attitude::fast::{
        paper_law_normal, paper_law_normal_on, paper_law_seam_switch, paper_law_sign,
    };
    use sail_core::leo::optima::{no_drag_solution, Extremum};
    let mut rng = Rng(23);
    let mut off_seam = 0;
    for k in 0..400 {
        let mut c = random_case(&mut rng, 4 * (k / 2) + k % 2);
        let p = problem(&c);
        let s = paper_law_sign(&p).unwrap();
        let seam = paper_law_seam_switch(&p).unwrap().unwrap() <= 0.0;
        off_seam += usize::from(!seam);
        let own = paper_law_normal(&p).unwrap().unwrap();
        // on the branches it is on, the held law is the law
        assert_eq!(
            paper_law_normal_on(&p, s, seam).unwrap(),
            Some(own),
            "case {k}"
        );
        if !seam {
            // off the seam the held law is the law wherever the seam is not held
            assert_eq!(paper_law_normal_on(&p, s, false).unwrap(), Some(own));
        }
        // the seam held: the NDS of the held sign, whatever the law would choose
        let ext = if s > 0.0 {
            Extremum::Max
        } else {
            Extremum::Min
        };
        let nds = no_drag_solution(&p.conditions.sun_tnh, ext).unwrap();
        assert_eq!(paper_law_normal_on(&p, s, true).unwrap(), Some(nds));
        // the other sign held: the law of the problem on the other side of cos θ = 0
        c.cos_theta = -c.cos_theta;
        let flipped = paper_law_normal(&problem(&c)).unwrap().unwrap();
        assert_eq!(
            paper_law_normal_on(&p, -s, false).unwrap(),
            Some(flipped),
            "case {k}"
        );
    }
    assert!(off_seam > 40, "{off_seam} of 400 off the seam");
    // not the paper's structure (d(a(1 − e))/dt ≥ 0): nothing to continue
    let c = random_case(&mut rng, 2);
    assert_eq!(c.constraint, "perigee_nondecreasing");
    assert_eq!(paper_law_normal_on(&problem(&c), 1.0, false).unwrap(), None);
}

#[test]
fn the_seam_held_from_the_plate_and_conditions_is_the_held_law_to_the_bit() {
    use sail_core::guidance::attitude::fast::{paper_law_normal_on, paper_law_seam_normal};
    let mut rng = Rng(29);
    for k in 0..400 {
        let mut c = random_case(&mut rng, 2 * k);
        // a Sun a few ulps off unit length, as a frame rotation leaves it (renormalised alike)
        c.cond.sun_tnh *= 1.0 + (k % 7) as f64 * f64::EPSILON;
        for s in [1.0, -1.0] {
            let p = AttitudeProblem::paper_law_signed(&c.plate, &c.cond, s).unwrap();
            let held = paper_law_normal_on(&p, s, true).unwrap().unwrap();
            let direct = paper_law_seam_normal(&c.plate, &c.cond, s).unwrap();
            assert_eq!(direct, held, "case {k}, sign {s}");
        }
    }
    // and the same checks of the arguments as the problem's
    let c = random_case(&mut rng, 0);
    for (name, cond) in [
        (
            "sun_tnh",
            Conditions {
                sun_tnh: 1.1 * c.cond.sun_tnh,
                ..c.cond
            },
        ),
        (
            "density",
            Conditions {
                density: -1e-12,
                ..c.cond
            },
        ),
        (
            "speed",
            Conditions {
                speed: f64::NAN,
                ..c.cond
            },
        ),
    ] {
        let direct = paper_law_seam_normal(&c.plate, &cond, 1.0).unwrap_err();
        let built = AttitudeProblem::paper_law_signed(&c.plate, &cond, 1.0).unwrap_err();
        assert_eq!(direct.to_string(), built.to_string());
        assert!(direct.to_string().contains(name), "{direct}");
    }
}

#[test]
fn the_fast_path_reports_its_exact_optima_as_optimal() {
    // the paper's law solved from its structure is the global optimum (checked above against
    // the general solver and the grid); on the seam its KKT estimate must say so too
    let mut rng = Rng(31);
    let mut seam = 0;
    for k in 0..2000 {
        let c = random_case(&mut rng, 4 * (k / 2) + k % 2);
        let sol = solve_paper_law(&problem(&c)).unwrap().unwrap();
        assert_eq!(sol.status, SolveStatus::Optimal, "case {k}: {sol:?}");
        seam += usize::from(sol.branch == sail_core::guidance::attitude::SolutionBranch::NoDrag);
    }
    assert!(seam > 200, "{seam} of 2000 on the seam");
}
