//! The problem on the seam t̂·N̂ = 0 (edge-on to the flow, where the no-drag solution lies),
//! solved globally as the one-dimensional problem it is.
//!
//! On the seam the plate meets no flow (c = t̂·N̂ = 0 in the model of [`super::model`]), so
//! a(N̂) = −k0 u² N̂ with u = r̂_s⊙·N̂, and the sun-facing half of the seam circle is
//! N̂(τ) = cos τ ĉ + sin τ ŝ, τ ∈ [−π/2, π/2], ĉ the Sun's direction projected on the seam
//! plane and ŝ = t̂ × ĉ. Every functional w·a − b is then a trigonometric polynomial of degree
//! three in τ. The search samples [`SEAM_SAMPLES`] points, refines each feasible local
//! maximum by a safeguarded Newton iteration on the derivative (from the functional's jet:
//! f′ = ∇f·N̂′, f″ = N̂′ᵀ∇²f N̂′ − ∇f·N̂), and locates each boundary of the feasible set
//! between samples by bisection; the best feasible point wins. Sampled at 1.9° spacing, a
//! feasible interval or a local maximum narrower than the spacing can be missed (the SQP
//! starts of the front and back branches that climb onto the seam stop there and are left
//! out: their points, unrefined, beat the search's only by what the feasibility tolerance
//! allows; against the polished grid on 10⁴ random problems the global solve then falls
//! short by at most 2.1e-11 of the acceleration scale).

use super::model::Model;
use super::problem::AttitudeProblem;
use super::sqp::{Branch, Local};
use crate::Vec3;
use std::f64::consts::FRAC_PI_2;

/// Samples of τ over [−π/2, π/2].
pub(crate) const SEAM_SAMPLES: usize = 97;

/// The seam's parameterisation: the centre ĉ and the side ŝ.
struct Circle {
    centre: Vec3,
    side: Vec3,
}

impl Circle {
    fn of(sun: &Vec3) -> Circle {
        let proj = Vec3::new(0.0, sun.y, sun.z);
        let centre = if proj.norm() > 1e-12 {
            proj / proj.norm()
        } else {
            Vec3::y()
        };
        Circle {
            centre,
            side: Vec3::x().cross(&centre),
        }
    }

    fn at(&self, tau: f64) -> Vec3 {
        let (s, c) = tau.sin_cos();
        c * self.centre + s * self.side
    }

    fn tangent(&self, tau: f64) -> Vec3 {
        let (s, c) = tau.sin_cos();
        -s * self.centre + c * self.side
    }
}

/// The objective and the smallest constraint slack (feasible where ≥ 0) at `n`.
fn evaluate(model: &Model, p: &AttitudeProblem, n: &Vec3) -> (f64, f64) {
    let a = model.accel(n);
    let slack = p
        .inequalities
        .iter()
        .fold(f64::INFINITY, |m, (row, b)| m.min(row.dot(&a) - b));
    (p.objective.dot(&a), slack)
}

/// The best feasible point of the seam by the search of the module docs; where no point of
/// the seam is feasible, the sample of smallest violation.
pub(crate) fn solve_seam(model: &Model, p: &AttitudeProblem) -> Local {
    let circle = Circle::of(&p.conditions.sun_tnh);
    let k = SEAM_SAMPLES;
    let taus: Vec<f64> = (0..k)
        .map(|i| -FRAC_PI_2 + std::f64::consts::PI * i as f64 / (k - 1) as f64)
        .collect();
    let vals: Vec<(f64, f64)> = taus
        .iter()
        .map(|&t| evaluate(model, p, &circle.at(t)))
        .collect();
    let mut best: Option<(f64, f64)> = None; // (objective, tau) of the best feasible point
    let mut offer = |f: f64, tau: f64| {
        if best.is_none_or(|(bf, _)| f > bf) {
            best = Some((f, tau));
        }
    };
    let slack_at = |tau: f64| evaluate(model, p, &circle.at(tau)).1;
    for i in 0..k {
        let (f, g) = vals[i];
        if g >= 0.0 {
            offer(f, taus[i]);
            let left = i == 0 || vals[i - 1].0 <= f;
            let right = i + 1 == k || vals[i + 1].0 <= f;
            if left && right {
                let lo = taus[i.saturating_sub(1)];
                let hi = taus[(i + 1).min(k - 1)];
                let t = newton_max(model, p, &circle, taus[i], lo, hi);
                let (ft, gt) = evaluate(model, p, &circle.at(t));
                if gt >= 0.0 {
                    offer(ft, t);
                } else {
                    // the refined maximum is cut off: the boundary between it and the sample
                    let t = boundary(&slack_at, taus[i], t);
                    offer(evaluate(model, p, &circle.at(t)).0, t);
                }
            }
        }
        if i + 1 < k && (g >= 0.0) != (vals[i + 1].1 >= 0.0) {
            let (feasible, infeasible) = if g >= 0.0 {
                (taus[i], taus[i + 1])
            } else {
                (taus[i + 1], taus[i])
            };
            let t = boundary(&slack_at, feasible, infeasible);
            offer(evaluate(model, p, &circle.at(t)).0, t);
        }
    }
    let (tau, objective, violation) = match best {
        Some((f, t)) => (t, f, 0.0),
        None => {
            let (i, (f, g)) = vals
                .iter()
                .enumerate()
                .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
                .map(|(i, v)| (i, *v))
                .unwrap_or((k / 2, (0.0, f64::NEG_INFINITY)));
            (taus[i], f, -g)
        }
    };
    Local {
        branch: Branch::Seam,
        n: circle.at(tau),
        objective,
        violation,
        kkt: f64::INFINITY,
        iterations: 0,
        converged: false,
    }
}

/// A stationary point of the objective along the circle in [lo, hi] from `tau`: Newton on
/// the derivative, bisection of the bracket when a step leaves it or the curvature is not
/// negative.
fn newton_max(model: &Model, p: &AttitudeProblem, c: &Circle, tau: f64, lo: f64, hi: f64) -> f64 {
    let (mut lo, mut hi, mut t) = (lo, hi, tau);
    for _ in 0..60 {
        let n = c.at(t);
        let d = c.tangent(t);
        let j = model.functional(&p.objective, 0.0, 1.0, &n);
        let f1 = j.g.dot(&d);
        let f2 = d.dot(&(j.h * d)) - j.g.dot(&n);
        if f1 > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let newton = t - f1 / f2;
        let next = if f2 < 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - t).abs() <= 1e-15 * (1.0 + t.abs()) || hi - lo <= 1e-15 {
            return next;
        }
        t = next;
    }
    t
}

/// The boundary of the feasible set between `feasible` (slack ≥ 0) and `infeasible`, by
/// bisection to the spacing of floating-point numbers; the point returned is feasible.
fn boundary(slack: &dyn Fn(f64) -> f64, feasible: f64, infeasible: f64) -> f64 {
    let (mut good, mut bad) = (feasible, infeasible);
    for _ in 0..80 {
        let mid = 0.5 * (good + bad);
        if mid == good || mid == bad {
            break;
        }
        if slack(mid) >= 0.0 {
            good = mid;
        } else {
            bad = mid;
        }
    }
    good
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::attitude::problem::Conditions;
    use crate::leo::{FlatPlate, FreeMolecular};

    /// Deterministic problems: Sun over the sphere, a0 and density over the paper's ranges,
    /// both signs of cos θ, both constraint sets.
    fn problems(count: usize) -> Vec<AttitudeProblem> {
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..count)
            .map(|k| {
                let z: f64 = 2.0 * next() - 1.0;
                let phi = std::f64::consts::TAU * next();
                let r = (1.0 - z * z).sqrt();
                let sun = Vec3::new(r * phi.cos(), r * phi.sin(), z);
                let a0 = 5e-5 + 4.5e-4 * next();
                let plate =
                    FlatPlate::new(a0, a0 / (2.0 * 0.85 * 4.56e-6), FreeMolecular::default())
                        .unwrap();
                let cond = Conditions {
                    sun_tnh: sun,
                    density: 10f64.powf(-14.0 + 4.0 * next()),
                    speed: 7600.0,
                };
                let c = 2.0 * next() - 1.0;
                let set = ["sma_nondecreasing", "perigee_nondecreasing"][k % 2];
                AttitudeProblem::inclination(&plate, &cond, 6.9e6, c, set).unwrap()
            })
            .collect()
    }

    #[test]
    fn the_seam_search_is_at_least_the_best_point_of_a_fine_grid_on_the_seam() {
        let fine = 200_001;
        for (k, p) in problems(200).iter().enumerate() {
            let model = Model::of(p);
            let circle = Circle::of(&p.conditions.sun_tnh);
            let grid = (0..fine)
                .map(|i| -FRAC_PI_2 + std::f64::consts::PI * i as f64 / (fine - 1) as f64)
                .map(|t| evaluate(&model, p, &circle.at(t)))
                .filter(|(_, g)| *g >= 0.0)
                .map(|(f, _)| f)
                .fold(f64::NEG_INFINITY, f64::max);
            let r = solve_seam(&model, p);
            if grid == f64::NEG_INFINITY {
                assert!(
                    r.violation > 0.0,
                    "case {k}: feasible seam point the grid misses"
                );
                continue;
            }
            assert_eq!(r.violation, 0.0, "case {k}: infeasible, grid best {grid}");
            assert!(r.n.x == 0.0 && (r.n.norm() - 1.0).abs() < 1e-15, "case {k}");
            let (f, g) = evaluate(&model, p, &r.n);
            assert!(g >= 0.0 && f == r.objective, "case {k}");
            // the grid's spacing is 1.6e-5 rad: its best is below the optimum by O(1e-10)
            assert!(
                f >= grid - 1e-13,
                "case {k}: seam search {f} below the grid's {grid}"
            );
        }
    }

    #[test]
    fn newton_finds_the_stationary_point_of_a_smooth_maximum() {
        for p in &problems(40) {
            let model = Model::of(p);
            let c = Circle::of(&p.conditions.sun_tnh);
            let t = newton_max(&model, p, &c, 0.1, -1.2, 1.2);
            let j = model.functional(&p.objective, 0.0, 1.0, &c.at(t));
            let d1 = j.g.dot(&c.tangent(t));
            // either stationary inside the bracket or at a bracket end
            assert!(
                d1.abs() < 1e-12 || (t + 1.2).abs() < 1e-12 || (t - 1.2).abs() < 1e-12,
                "{t} {d1}"
            );
        }
    }
}
