//! The fast path of the paper's law: maximize S·a_h (S = ±1, the sign of di/dt per unit
//! a_h) subject to a_t ≥ 0 (eq 18) and r̂_s⊙·N̂ ≥ 0 (eq 11), from the structure of the
//! flat plate's acceleration rather than an interior-point solve.
//!
//! ## The structure (proved in the tests against the acceleration itself)
//! With c = t̂·N̂, u = r̂_s⊙·N̂ and, in units of the scale, k0 = a0, kq = 2·½ρv²A/m:
//! - a_t = −k0u²c − kq(σ_t|c| + (ε1 + ε2|c|)c²); writing N̂ = (−sin ξ, cos ξ cos d,
//!   cos ξ sin d), c = −sin ξ and a_t = sin ξ · G(ξ, d) with
//!   G = k0u² − kq sgn(sin ξ)(σ_t + ε1|c| + ε2c²). With drag (kq > 0)
//!   a_t ≥ 0 holds exactly on the seam c = 0 and where c < 0 and k0u² ≥ kq(σ_t + ε1|c| + ε2c²).
//! - a_h = −N_h [k0u² + kq(ε1 + ε2|c|)c]; on the boundary a_t = 0 with c ≠ 0,
//!   k0u² = kq(σ_t + ε1|c| + ε2c²), so a_h = −kq σ_t N_h.
//!
//! So the optimum is one of: the no-drag solution (the best point of the seam, closed form,
//! [`crate::leo::optima::no_drag_solution`]); the best point of the boundary a_t = 0, c < 0 —
//! for each c the boundary holds the two normals with u = u_req(c), and S·N_h is a function
//! of c alone, minimized by a scan and a golden-section search; or an interior stationary
//! point of S·a_h (c < 0, a_t > 0), found by Newton's method on the sphere from the SRP-only
//! optimum (eq 24) and from the best boundary point.

use super::model::{pull_back, retract, tangent_basis, Model};
use super::problem::AttitudeProblem;
use super::solve::{finish, kkt_estimate, AttitudeSolution};
use super::sqp::Branch;
use crate::error::Result;
use crate::leo::optima::{self, Extremum};
use crate::Vec3;

/// Samples of the boundary scan over c ∈ (−1, 0).
const SCAN: usize = 96;

/// Width in c at which the golden-section search of the boundary stops (a parabolic step
/// follows).
const GOLDEN_WIDTH: f64 = 1e-6;

/// Largest departure of the objective row from ±ĥ, and of the bound's row from t̂, taken as
/// the paper's law (rounding in the Gauss rows of an osculating orbit).
pub const ROW_TOLERANCE: f64 = 1e-12;

/// `Some(S)` when `p` is the paper's law: the objective is ±ĥ and the only bound is
/// a_t ≥ 0 (da/dt ≥ 0 on any orbit), each row to [`ROW_TOLERANCE`].
pub fn paper_law_sign(p: &AttitudeProblem) -> Option<f64> {
    let w = p.objective;
    let s = w.z.signum();
    let on_h = (w - s * Vec3::z()).amax() <= ROW_TOLERANCE && w.z != 0.0;
    let sma = matches!(p.inequalities.as_slice(),
        [(row, b)] if (row - Vec3::x()).amax() <= ROW_TOLERANCE && *b == 0.0);
    (on_h && sma).then_some(s)
}

/// The boundary point(s) at `c`: the normal with u = u_req(c) minimizing S·N_h, if any.
fn boundary_point(m: &Model, sg: f64, c: f64) -> Option<Vec3> {
    let s = m.sun;
    let sp2 = s.y * s.y + s.z * s.z;
    if sp2 < 1e-24 || m.k0 <= 0.0 {
        return None;
    }
    let ac = c.abs();
    let ureq = (m.kq * (m.sigma_t + m.e1 * ac + m.e2 * c * c) / m.k0).sqrt();
    let rho2 = 1.0 - c * c;
    // N = (c, y, z) with s_y y + s_z z = ureq − s_x c =: d and y² + z² = ρ²
    let d = ureq - s.x * c;
    let disc = rho2 - d * d / sp2;
    if disc < 0.0 {
        return None;
    }
    let r = disc.max(0.0).sqrt() / sp2.sqrt();
    // the two points: d (s_y, s_z)/|s⊥|² ± r (−s_z, s_y)
    let (y0, z0) = (d * s.y / sp2, d * s.z / sp2);
    let a = Vec3::new(c, y0 - r * s.z, z0 + r * s.y);
    let b = Vec3::new(c, y0 + r * s.z, z0 - r * s.y);
    Some(if sg * a.z <= sg * b.z { a } else { b })
}

fn boundary_value(m: &Model, sg: f64, c: f64) -> f64 {
    boundary_point(m, sg, c).map_or(f64::NEG_INFINITY, |n| -sg * n.z)
}

/// The best point of the boundary a_t = 0, c < 0: scan, then golden section around the best
/// sample. Returns (normal, evaluations).
fn best_boundary(m: &Model, sg: f64) -> (Option<Vec3>, usize) {
    if m.kq <= 0.0 || m.k0 <= 0.0 {
        return (None, 0);
    }
    let x = |i: usize| -1.0 + i as f64 / SCAN as f64;
    let mut best = (f64::NEG_INFINITY, 0);
    for i in 1..SCAN {
        let v = boundary_value(m, sg, x(i));
        if v > best.0 {
            best = (v, i);
        }
    }
    if best.0 == f64::NEG_INFINITY {
        return (None, SCAN);
    }
    let (mut a, mut b) = (x(best.1 - 1), x(best.1 + 1).min(-1e-300));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (boundary_value(m, sg, x1), boundary_value(m, sg, x2));
    let mut evals = SCAN + 2;
    while b - a > GOLDEN_WIDTH {
        if f1 >= f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = boundary_value(m, sg, x1);
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = boundary_value(m, sg, x2);
        }
        evals += 1;
    }
    let (mut c, f0) = if f1 >= f2 { (x1, f1) } else { (x2, f2) };
    // one parabolic step through c ± h (the maximum is smooth there): from a bracket of
    // GOLDEN_WIDTH to ~1e-13 in c, where the golden section alone needs 30 more evaluations
    let h = GOLDEN_WIDTH;
    if c - h > -1.0 && c + h < 0.0 {
        let (fm, fp) = (boundary_value(m, sg, c - h), boundary_value(m, sg, c + h));
        evals += 2;
        let curv = fp - 2.0 * f0 + fm;
        if fm.is_finite() && fp.is_finite() && curv < 0.0 {
            let step = -0.5 * h * (fp - fm) / curv;
            if step.abs() <= h {
                let fc = boundary_value(m, sg, c + step);
                evals += 1;
                if fc >= f0 {
                    c += step;
                }
            }
        }
    }
    let n = boundary_point(m, sg, c).or_else(|| boundary_point(m, sg, x(best.1)));
    (n.map(|n| n / n.norm()), evals)
}

/// a_t·(1/scale) of the model (true |c|).
fn a_t(m: &Model, n: &Vec3) -> f64 {
    m.accel(n).x
}

/// Newton's method for a stationary point of S·a_h on the back branch from `start`, kept
/// where a_t > 0 and c < 0; `Some` if it converges there.
fn interior(m: &Model, sg: f64, start: &Vec3, iters: &mut usize) -> Option<Vec3> {
    let w = Vec3::new(0.0, 0.0, sg);
    let mut n = *start;
    if n.x >= 0.0 || a_t(m, &n) < -1e-12 {
        return None;
    }
    for _ in 0..40 {
        *iters += 1;
        let j = m.functional(&w, 0.0, -1.0, &n);
        let b = tangent_basis(&n);
        let (g, h) = pull_back(&j, &n, &b);
        let gn = (g[0] * g[0] + g[1] * g[1]).sqrt();
        if gn < 1e-14 {
            return Some(n);
        }
        // Newton for a maximum: needs h negative definite; otherwise a gradient step
        let det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
        let mut p = if h[0][0] < 0.0 && det > 0.0 {
            [
                -(h[1][1] * g[0] - h[0][1] * g[1]) / det,
                -(-h[1][0] * g[0] + h[0][0] * g[1]) / det,
            ]
        } else {
            [0.1 * g[0] / gn, 0.1 * g[1] / gn]
        };
        let mut accepted = false;
        for _ in 0..30 {
            let plen = (p[0] * p[0] + p[1] * p[1]).sqrt();
            if plen > 0.5 {
                p = [0.5 * p[0] / plen, 0.5 * p[1] / plen];
            }
            let t = retract(&n, &b, &p);
            // where c < 0 and u ≥ 0 the back branch's w·a_σ is w·a itself: one acceleration
            // gives the value and a_t (the Hessian of the functional is not needed here)
            let a = m.accel(&t);
            let v = sg * a.z;
            if t.x < 0.0 && a.x > 0.0 && m.sun.dot(&t) >= 0.0 && v >= j.v - 1e-15 * j.v.abs() {
                n = t;
                accepted = true;
                break;
            }
            p = [0.5 * p[0], 0.5 * p[1]];
        }
        if !accepted {
            return None;
        }
    }
    None
}

/// The candidates of the paper's law: the NDS and the best point off the seam (boundary or
/// interior), each with its value S·a_h/scale.
struct Candidates {
    nds: (f64, Vec3),
    back: Option<(f64, Vec3)>,
    iters: usize,
}

fn candidates(m: &Model, sg: f64) -> Result<Candidates> {
    let ext = if sg > 0.0 {
        Extremum::Max
    } else {
        Extremum::Min
    };
    let value = |n: &Vec3| sg * m.accel(n).z;
    let nds = optima::no_drag_solution(&m.sun, ext)?;
    let mut back: Option<(f64, Vec3)> = None;
    let mut iters = 1;
    let (bnd, evals) = best_boundary(m, sg);
    iters += evals;
    let srp = optima::srp_only_optimum(&m.sun, ext)?;
    let mut consider = |n: Vec3| {
        let v = value(&n);
        if back.is_none_or(|(b, _)| v > b) {
            back = Some((v, n));
        }
    };
    if let Some(n) = bnd {
        consider(n);
    }
    for s in std::iter::once(&srp).chain(bnd.as_ref()) {
        if let Some(n) = interior(m, sg, s, &mut iters) {
            consider(n);
        }
    }
    Ok(Candidates {
        nds: (value(&nds), nds),
        back,
        iters,
    })
}

/// The paper's law solved from its structure (module docs), or `None` when `p` is not the
/// paper's law ([`paper_law_sign`]).
///
/// # Errors
/// None for a validated problem.
pub fn solve_paper_law(p: &AttitudeProblem) -> Result<Option<AttitudeSolution>> {
    let Some(sg) = paper_law_sign(p) else {
        return Ok(None);
    };
    let c = candidates(&Model::of(p), sg)?;
    let (n, branch) = match c.back {
        Some((v, n)) if v > c.nds.0 => (n, Branch::Back),
        _ => (c.nds.1, Branch::Seam),
    };
    let kkt = kkt_estimate(p, &n, branch);
    Ok(Some(finish(p, &n, kkt, c.iters, false, true)?))
}

/// The normal of [`solve_paper_law`] alone (without the acceleration, the KKT estimate and
/// the region it reports), or `None` when `p` is not the paper's law.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_normal(p: &AttitudeProblem) -> Result<Option<Vec3>> {
    let Some(sg) = paper_law_sign(p) else {
        return Ok(None);
    };
    let c = candidates(&Model::of(p), sg)?;
    Ok(Some(match c.back {
        Some((v, n)) if v > c.nds.0 => n,
        _ => c.nds.1,
    }))
}

/// The switching function of the paper's law between the seam and the back branch: the best
/// value S·a_h/scale off the seam minus the NDS's (positive where [`solve_paper_law`] leaves
/// the seam, where its normal jumps from the NDS); −1 where nothing off the seam is feasible
/// (no air, or no boundary point), `None` when `p` is not the paper's law.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_seam_switch(p: &AttitudeProblem) -> Result<Option<f64>> {
    let Some(sg) = paper_law_sign(p) else {
        return Ok(None);
    };
    let c = candidates(&Model::of(p), sg)?;
    Ok(Some(c.back.map_or(-1.0, |(v, _)| v - c.nds.0)))
}
