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
//! of c alone (`Boundary`), maximized by a scan and a safeguarded Newton search on its
//! derivative; or an interior stationary point of S·a_h (c < 0, a_t > 0), found by Newton's
//! method on the sphere from the SRP-only optimum (eq 24) and, where the objective rises from
//! it into a_t > 0, from the best boundary point.
//!
//! Where the boundary's value rises all the way to c = 0 its supremum is the seam point with
//! u = u_req(0) (k0u² = kqσ_t, a_h = −k0u²N_h there as on the seam), which is feasible on the
//! seam and so no better than the NDS: the search stops early there.

use super::model::{pull_back, retract, tangent_basis, Model};
use super::problem::AttitudeProblem;
use super::solve::{finish, kkt_estimate, AttitudeSolution};
use super::sqp::Branch;
use crate::error::Result;
use crate::leo::optima::{self, Extremum};
use crate::steering::Track;
use crate::Vec3;
use std::cell::Cell;

/// Samples of the boundary scan over c ∈ (−1, 0).
const SCAN: usize = 96;

/// Step halvings of one Newton iteration on the interior before it gives up (a step that
/// keeps leaving a_t > 0 is heading for the boundary, whose best point is a candidate anyway).
const BACKTRACKS: usize = 8;

/// Width in c at which the search of the boundary's maximum stops.
const BRACKET: f64 = 1e-13;

/// The point c = −SEAM_PROBE where the boundary's slope at the seam is probed.
const SEAM_PROBE: f64 = 1e-12;

/// How far (relative) a point of the boundary's search may lie above its converged maximum in
/// value and still count as rounding of that maximum ([`best_boundary`]).
const BOUNDARY_ROUNDING: f64 = 16.0 * f64::EPSILON;

/// Iterations of the safeguarded Newton search of the boundary's maximum.
const REFINE: usize = 40;

/// Largest departure of the objective row from ±ĥ, and of the bound's row from t̂, taken as
/// the paper's law (rounding in the Gauss rows of an osculating orbit).
pub const ROW_TOLERANCE: f64 = 1e-12;

/// `Some(S)` when `p` is the paper's law: the objective is ±ĥ and the only bound is
/// a_t ≥ 0 (da/dt ≥ 0 on any orbit), each row to [`ROW_TOLERANCE`].
pub fn paper_law_sign(p: &AttitudeProblem) -> Option<f64> {
    let w = p.objective;
    let s = w.z.signum();
    let on_h = (w.z - s).abs() <= ROW_TOLERANCE && w.z != 0.0;
    (on_h && paper_law_structure(p)).then_some(s)
}

/// Whether `p` has the structure of the paper's law whatever the sign of its objective:
/// the objective row along ĥ (or zero) and the only bound a_t ≥ 0, each to
/// [`ROW_TOLERANCE`].
fn paper_law_structure(p: &AttitudeProblem) -> bool {
    let w = p.objective;
    let sma = matches!(p.inequalities.as_slice(),
        [(row, b)] if (row - Vec3::x()).amax() <= ROW_TOLERANCE && *b == 0.0);
    sma && w.x.abs() <= ROW_TOLERANCE && w.y.abs() <= ROW_TOLERANCE
}

/// The paper's law on held branches: the optimum of S·a_h with S = `sign` (±1) whatever the
/// sign of `p`'s objective — on the seam (the NDS) if `on_seam`, else the better of the NDS
/// and the best point off the seam, as [`paper_law_normal`] chooses. This is the law's
/// continuation past a switch of cos θ, and past a switch from the seam to the back branch
/// ([`crate::steering::PlateSteering::normal_tnh_on`]). `None` when `p` does not have the
/// paper's structure.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_normal_on(p: &AttitudeProblem, sign: f64, on_seam: bool) -> Result<Option<Vec3>> {
    if !paper_law_structure(p) {
        return Ok(None);
    }
    Ok(Some(normal_on_model(&Model::of(p), sign, on_seam)?))
}

/// The model of the paper's law for a plate valid by construction (a law's own plate, its
/// a0 scaled by a sunlit fraction in [0, 1]) in `conditions`: the model of
/// [`AttitudeProblem::paper_law_signed`]'s problem to the last bit, without the problem
/// (whose rows are the paper's by construction) and without checking the plate again. The
/// `*_model` functions below are the public ones of this module on it.
///
/// # Errors
/// As [`AttitudeProblem::paper_law_signed`] for the conditions.
pub(crate) fn paper_model(
    plate: &crate::leo::FlatPlate,
    conditions: &super::problem::Conditions,
) -> Result<Model> {
    let (cond, q, scale) = super::problem::parts_for_valid_plate(plate, conditions)?;
    Ok(Model::of_parts(plate, &cond.sun_tnh, q, scale))
}

/// S as ±1: −1 for a negative `sign`, +1 otherwise.
fn unit_sign(sign: f64) -> f64 {
    if sign < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The extremum of a_h that S = `sg` (±1) asks for.
fn extremum(sg: f64) -> Extremum {
    if sg > 0.0 {
        Extremum::Max
    } else {
        Extremum::Min
    }
}

/// [`paper_law_normal_on`] on the model.
pub(crate) fn normal_on_model(m: &Model, sign: f64, on_seam: bool) -> Result<Vec3> {
    let sg = unit_sign(sign);
    if on_seam {
        return optima::no_drag_solution(&m.sun, extremum(sg));
    }
    let c = candidates(m, sg)?;
    Ok(match c.back {
        Some((v, n)) if v > c.nds.0 => n,
        _ => c.nds.1,
    })
}

/// The paper's law held on the seam ([`paper_law_normal_on`] with `on_seam`): the NDS for
/// S = `sign`, from the plate and the conditions without building the problem (which the
/// NDS does not need; they are checked as [`AttitudeProblem::paper_law_signed`] checks them,
/// and the Sun renormalised as it is there, so the normal is the same to the last bit).
///
/// # Errors
/// As [`AttitudeProblem::paper_law_signed`].
pub fn paper_law_seam_normal(
    plate: &crate::leo::FlatPlate,
    conditions: &super::problem::Conditions,
    sign: f64,
) -> Result<Vec3> {
    let (plate, cond, q, scale) = super::problem::validated_parts(plate, conditions)?;
    normal_on_model(
        &Model::of_parts(&plate, &cond.sun_tnh, q, scale),
        sign,
        true,
    )
}

/// The boundary a_t = 0, c < 0 of one problem as a function of c (module docs).
///
/// With d(c) = u_req(c) − s_x c, the normals of the boundary at c are
/// N = (c, d s⊥/|s⊥|² ± √D (−s_z, s_y)/|s⊥|²), D(c) = |s⊥|²(1 − c²) − d², |s⊥|² = s_y² + s_z²;
/// of the two, the one with the larger −S·N_h has −S·N_h = (−S s_z d + |s_y| √D)/|s⊥|²,
/// the boundary's value. It is smooth where D > 0, and its derivative tends to +∞ into the
/// interval at a root of D (when s_y ≠ 0), so its maximum is a zero of the derivative.
struct Boundary {
    sg: f64,
    sun: Vec3,
    sp2: f64,
    /// u_req² = q0 + q1|c| + q2c².
    q: [f64; 3],
}

impl Boundary {
    fn of(m: &Model, sg: f64) -> Option<Boundary> {
        let s = m.sun;
        let sp2 = s.y * s.y + s.z * s.z;
        if sp2 < 1e-24 || m.k0 <= 0.0 || m.kq <= 0.0 {
            return None;
        }
        let r = m.kq / m.k0;
        // u_req ≥ √(rσ_t) ≥ 1 where u = s·N ≤ 1: no point (D ≤ 0 everywhere)
        if r * m.sigma_t >= 1.0 {
            return None;
        }
        Some(Boundary {
            sg,
            sun: s,
            sp2,
            q: [r * m.sigma_t, r * m.e1, r * m.e2],
        })
    }

    /// (d, D) at c < 0.
    fn d_and_disc(&self, c: f64) -> (f64, f64) {
        let ureq = (self.q[0] - self.q[1] * c + self.q[2] * c * c).sqrt();
        let d = ureq - self.sun.x * c;
        (d, self.sp2 * (1.0 - c * c) - d * d)
    }

    /// The value −S·N_h at c, −∞ where the boundary has no point.
    fn value(&self, c: f64) -> f64 {
        let (d, disc) = self.d_and_disc(c);
        self.value_from(d, disc)
    }

    /// The value from (d, D) at a point ([`Boundary::d_and_disc`]).
    fn value_from(&self, d: f64, disc: f64) -> f64 {
        if disc < 0.0 {
            return f64::NEG_INFINITY;
        }
        (-self.sg * self.sun.z * d + self.sun.y.abs() * disc.sqrt()) / self.sp2
    }

    /// The value and its first two derivatives in c where D > 0.
    fn jet(&self, c: f64) -> Option<(f64, f64, f64)> {
        let [q0, q1, q2] = self.q;
        let big_q = q0 - q1 * c + q2 * c * c;
        let ureq = big_q.sqrt();
        let (dq, ddq) = (-q1 + 2.0 * q2 * c, 2.0 * q2);
        let du = 0.5 * dq / ureq;
        let ddu = (0.5 * ddq - du * du) / ureq;
        let d = ureq - self.sun.x * c;
        let dd = du - self.sun.x;
        let disc = self.sp2 * (1.0 - c * c) - d * d;
        if disc <= 0.0 {
            return None;
        }
        let ddisc = -2.0 * self.sp2 * c - 2.0 * d * dd;
        let dddisc = -2.0 * self.sp2 - 2.0 * (dd * dd + d * ddu);
        let root = disc.sqrt();
        let (a, b) = (-self.sg * self.sun.z, self.sun.y.abs());
        let v = (a * d + b * root) / self.sp2;
        let dv = (a * dd + b * 0.5 * ddisc / root) / self.sp2;
        let ddv =
            (a * ddu + b * (0.5 * dddisc / root - 0.25 * ddisc * ddisc / (disc * root))) / self.sp2;
        Some((v, dv, ddv))
    }

    /// The boundary's normal at c with the larger −S·N_h, if any.
    fn point(&self, c: f64) -> Option<Vec3> {
        let (d, disc) = self.d_and_disc(c);
        if disc < 0.0 {
            return None;
        }
        let s = self.sun;
        let r = disc.sqrt() / self.sp2;
        let (y0, z0) = (d * s.y / self.sp2, d * s.z / self.sp2);
        let a = Vec3::new(c, y0 - r * s.z, z0 + r * s.y);
        let b = Vec3::new(c, y0 + r * s.z, z0 - r * s.y);
        let n = if self.sg * a.z <= self.sg * b.z { a } else { b };
        Some(n / n.norm())
    }
}

/// The best point of the boundary a_t = 0, c < 0: a scan of its value, then a safeguarded
/// Newton search for the zero of its derivative between the best sample's neighbours (a
/// bisection step on the derivative's sign where Newton leaves the bracket or does not rise;
/// a point off the boundary counts as lying beyond the maximum). Where no sample lies on the
/// boundary, its points, if any, form an interval narrower than the samples' spacing about
/// the sample of largest D (where the boundary is born as the conditions change, its best
/// point can beat the NDS at once): D is maximized there ([`widest_point`]) and the search
/// starts from that maximum if D > 0 there. Returns (normal, evaluations, whether the value
/// rises all the way to the seam: the normal is then the best point seen, not a maximum).
fn best_boundary(m: &Model, sg: f64) -> (Option<Vec3>, usize, bool) {
    let Some(bd) = Boundary::of(m, sg) else {
        return (None, 0, false);
    };
    let x = |i: usize| -1.0 + i as f64 * (1.0 / SCAN as f64);
    // the scan: D and the value's numerator (the value times |s⊥|² > 0, which orders the
    // samples alike) at every sample first, in a loop without branches, then their maxima
    let (a, b) = (-sg * bd.sun.z, bd.sun.y.abs());
    let mut disc = [0.0; SCAN];
    let mut num = [0.0; SCAN];
    for i in 1..SCAN {
        let (d, dd) = bd.d_and_disc(x(i));
        disc[i] = dd;
        num[i] = a * d + b * dd.max(0.0).sqrt();
    }
    let mut best = (f64::NEG_INFINITY, 0);
    let mut widest = (f64::NEG_INFINITY, 0);
    for i in 1..SCAN {
        if disc[i] > widest.0 {
            widest = (disc[i], i);
        }
        if disc[i] >= 0.0 && num[i] > best.0 {
            best = (num[i], i);
        }
    }
    let mut evals = SCAN;
    let (at, c0) = if best.0 > f64::NEG_INFINITY {
        (best.1, x(best.1))
    } else {
        let (a, b) = (x(widest.1 - 1), x(widest.1 + 1).min(-1e-300));
        let (c, n) = widest_point(&bd, a, b);
        evals += n;
        match c {
            Some(c) => (widest.1, c),
            None => return (None, evals, false),
        }
    };
    let seam = x(at + 1).min(-1e-300);
    let (mut lo, mut hi) = (x(at - 1), seam);
    let (mut c, mut top) = (c0, (bd.value(c0), c0));
    let (mut converged, mut to_seam) = (false, false);
    for _ in 0..REFINE {
        evals += 1;
        let next = match bd.jet(c) {
            Some((v, dv, ddv)) => {
                if v > top.0 {
                    top = (v, c);
                }
                if dv > 0.0 {
                    lo = c;
                } else {
                    hi = c;
                }
                let newton = c - dv / ddv;
                // rising towards c = 0 with nothing to stop it: if it still rises at the seam,
                // the supremum is the seam's point, which the NDS beats (module docs); if it
                // falls there, a maximum lies between, bracketed by [c, 0⁻]
                if hi == seam && at + 1 == SCAN && dv > 0.0 && (ddv >= 0.0 || newton >= hi) {
                    evals += 1;
                    match bd.jet(-SEAM_PROBE) {
                        Some((_, d0, _)) if d0 > 0.0 => {
                            to_seam = true;
                            break;
                        }
                        _ => hi = -SEAM_PROBE,
                    }
                }
                if ddv < 0.0 && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                }
            }
            // off the boundary (D ≤ 0): the maximum lies on the best sample's side
            None if c == c0 => break,
            None => {
                if c > c0 {
                    hi = c;
                } else {
                    lo = c;
                }
                0.5 * (lo + hi)
            }
        };
        let done = (next - c).abs() <= 4.0 * f64::EPSILON || hi - lo <= BRACKET;
        c = next;
        if done {
            converged = true;
            break;
        }
    }
    // The value is flat at the maximum: an iterate ~1e-8 before it can round a few ulps above
    // the converged point, which would put the normal ~1e-9 off the maximum (and off the
    // point a search from elsewhere converges to: [`paper_law_normal_tracked`]'s). The
    // converged point is kept unless an iterate beats it by more than that rounding.
    let rounding = BOUNDARY_ROUNDING * top.0.abs();
    let c = if bd.value(c) >= top.0 - if converged { rounding } else { 0.0 } {
        c
    } else {
        top.1
    };
    let n = bd.point(c).or_else(|| bd.point(c0));
    (n, evals, to_seam)
}

/// Golden-section steps of [`widest_point`] (the bracket shrinks by 0.618 a step: from the
/// scan's spacing to ~1e-15).
const WIDEST_STEPS: usize = 70;

/// A point of [a, b] where D(c) > 0 (a point of the boundary), found by a golden-section
/// search for the maximum of D that stops at the first such point; `None` if D's maximum
/// over [a, b] is not positive. Returns the point and the evaluations of D.
fn widest_point(bd: &Boundary, a: f64, b: f64) -> (Option<f64>, usize) {
    let disc = |c: f64| bd.d_and_disc(c).1;
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (disc(x1), disc(x2));
    let mut evals = 2;
    for _ in 0..WIDEST_STEPS {
        if f1 > 0.0 {
            return (Some(x1), evals);
        }
        if f2 > 0.0 {
            return (Some(x2), evals);
        }
        if f1 >= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = disc(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = disc(x2);
        }
        evals += 1;
    }
    ((f1 > 0.0).then_some(x1).or((f2 > 0.0).then_some(x2)), evals)
}

/// The gradients of f = S·a_h and of a_t on the back branch at the unit `n`, projected onto
/// the sphere's tangent plane there: f rises into a_t > 0 where their product is positive.
fn tangent_gradients(m: &Model, sg: f64, n: &Vec3) -> (Vec3, Vec3) {
    let tangent = |g: Vec3| g - g.dot(n) * n;
    (
        tangent(m.gradient(&Vec3::new(0.0, 0.0, sg), -1.0, n)),
        tangent(m.gradient(&Vec3::x(), -1.0, n)),
    )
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
        let newton = h[0][0] < 0.0 && det > 0.0;
        let mut p = if newton {
            [
                -(h[1][1] * g[0] - h[0][1] * g[1]) / det,
                -(-h[1][0] * g[0] + h[0][0] * g[1]) / det,
            ]
        } else {
            [0.1 * g[0] / gn, 0.1 * g[1] / gn]
        };
        // a full Newton step this short lands within ~|p|² of the stationary point: it is
        // taken (where it stays inside) without another functional to confirm it
        let last = newton && p[0] * p[0] + p[1] * p[1] <= NEWTON_LAST_STEP * NEWTON_LAST_STEP;
        let mut accepted = false;
        for _ in 0..BACKTRACKS {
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
        if last {
            return Some(n);
        }
    }
    None
}

/// Length (rad) of a full Newton step of [`interior`] after which the point is taken as the
/// stationary point without one more functional to confirm |∇| < 1e-14: over 1267 random
/// models the gradient left is at most 1.9e-12 (normalised units; 9.5e-15 when confirmed),
/// the points moving by ~1e-12 rad. Saves 3.1 % of the instructions of 3 full days at
/// 700 km / 0.2 mm/s² (callgrind).
const NEWTON_LAST_STEP: f64 = 1e-10;

/// The candidates of the paper's law: the NDS and the best point off the seam (boundary or
/// interior), each with its value S·a_h/scale.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Candidates {
    nds: (f64, Vec3),
    back: Option<(f64, Vec3)>,
    /// The piece the best point off the seam lies on ([`BOUNDARY`] or [`INTERIOR`];
    /// [`SEAM_END`] for a point of a boundary rising into the seam, which is no maximum:
    /// [`seam_end`] follows the seam's end instead).
    piece: u8,
    iters: usize,
}

thread_local! {
    /// The last candidates computed on this thread, with their model and sign. The full run
    /// asks for the same ones twice at the end of every step off the seam: its right-hand
    /// side's last stage, then the seam's switching function at the same state (one call in
    /// nine over 20 days at 700 km, a0 = 0.2 mm/s²).
    static LAST: Cell<Option<(Model, f64, Candidates)>> = const { Cell::new(None) };
}

/// [`candidates_of`], remembered for the last model and sign asked on this thread.
fn candidates(m: &Model, sg: f64) -> Result<Candidates> {
    if let Some((lm, ls, c)) = LAST.with(Cell::get) {
        if lm == *m && ls == sg {
            return Ok(c);
        }
    }
    let c = candidates_of(m, sg)?;
    LAST.with(|last| last.set(Some((*m, sg, c))));
    Ok(c)
}

fn candidates_of(m: &Model, sg: f64) -> Result<Candidates> {
    let ext = extremum(sg);
    let value = |n: &Vec3| sg * m.accel(n).z;
    let nds = optima::no_drag_solution(&m.sun, ext)?;
    let mut back: Option<(f64, Vec3)> = None;
    let mut piece = 0;
    let mut iters = 1;
    let (bnd, evals, to_seam) = best_boundary(m, sg);
    iters += evals;
    let srp = optima::srp_only_optimum(&m.sun, ext)?;
    let mut consider = |n: Vec3, on: u8| {
        let v = value(&n);
        if back.is_none_or(|(b, _)| v > b) {
            back = Some((v, n));
            piece = on;
        }
    };
    if let Some(n) = bnd {
        consider(n, if to_seam { 0 } else { BOUNDARY });
    }
    // from the boundary's best point only where the objective rises into a_t > 0 (else that
    // point is a KKT point of a_t ≥ 0 and Newton's ascent leaves the region at once)
    let rises = |n: &Vec3| {
        let (gf, ga) = tangent_gradients(m, sg, n);
        gf.dot(&ga) > 0.0
    };
    let from_boundary = bnd.filter(|n| rises(n));
    for s in std::iter::once(&srp).chain(from_boundary.as_ref()) {
        if let Some(n) = interior(m, sg, s, &mut iters) {
            consider(n, INTERIOR);
        }
    }
    Ok(Candidates {
        nds: (value(&nds), nds),
        back,
        piece,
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
    Ok(Some(normal_on_model(&Model::of(p), sg, false)?))
}

/// The switching function of the paper's law between the seam and the back branch, positive
/// where [`solve_paper_law`] leaves the seam: max(v_off − v_NDS, min(λ, u_NDS − u_req(0))),
/// with v_off − v_NDS the best value S·a_h/scale off the seam minus the NDS's (−1 where there
/// is none), λ the ascent of S·a_h on the back branch from the NDS into t̂·N̂ < 0, and
/// u_NDS − u_req(0) how far the NDS lies inside the region where that branch is feasible next
/// to the seam (k0u² ≥ kqσ_t; `Boundary`).
///
/// The optimum leaves the NDS in two ways. With a jump, where a point off the seam overtakes
/// it (v_off − v_NDS crosses zero). Continuously, where the NDS stops being a local optimum:
/// λ or u_NDS − u_req(0) crosses zero with the other positive, and the optimum moves off the
/// seam by a distance linear in the change of the conditions, its value above the NDS's
/// quadratic in it. There v_off − v_NDS alone jumps (from ~0⁺ to the next local optimum
/// off the seam, −1 or −0.1…−0.6 of the scale along the paper's orbits), on which a root
/// finder can only bisect; the second term crosses zero linearly. `None` when `p` is not the
/// paper's law; v_off − v_NDS alone where the back branch has no feasible point next to the
/// seam anywhere (no air, or k0 ≤ kqσ_t).
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_seam_switch(p: &AttitudeProblem) -> Result<Option<f64>> {
    let Some(sg) = paper_law_sign(p) else {
        return Ok(None);
    };
    Ok(Some(seam_switch_model(&Model::of(p), sg)?))
}

/// [`paper_law_seam_switch`] on the model for S = `sign`.
pub(crate) fn seam_switch_model(m: &Model, sign: f64) -> Result<f64> {
    let sg = unit_sign(sign);
    let c = candidates(m, sg)?;
    let off = c.back.map_or(-1.0, |(v, _)| v - c.nds.0);
    let Some(bd) = Boundary::of(m, sg) else {
        return Ok(off);
    };
    Ok(off.max(nds_leaving(m, sg, &bd, &c.nds.1)))
}

/// The continuous part of [`seam_switch_model`] at the NDS `nds` of boundary `bd`:
/// min(λ, u_NDS − u_req(0)), positive where the NDS is no local optimum and the optimum leaves
/// it continuously.
fn nds_leaving(m: &Model, sg: f64, bd: &Boundary, nds: &Vec3) -> f64 {
    // t̂ is tangent to the sphere at the NDS (t̂·N̂ = 0 there), so −∂/∂c is the ascent off it
    let ascent = -m.gradient(&Vec3::new(0.0, 0.0, sg), -1.0, nds).x;
    let inside = m.sun.dot(nds) - bd.q[0].sqrt();
    ascent.min(inside)
}

/// The kink function of the paper's law ([`crate::steering::PlateSteering::kink_value`]):
/// where the law is off the seam, at its normal N̂, a_t(N̂)/scale > 0 where N̂ is an interior
/// stationary point (the region `"srp_dominated"`) and (∇f·∇a_t)/|∇a_t| ≤ 0 (tangent
/// gradients of f = S·a_h and of a_t) where N̂ is the boundary's maximum (`"full"`), a KKT
/// point of a_t ≥ 0 with multiplier λ = −(∇f·∇a_t)/|∇a_t|² ≥ 0; −1 on the seam (the NDS)
/// and at the end of a boundary rising into it. Where the law's normal moves from the
/// boundary into the interior both a_t and λ pass through zero: the function is continuous
/// there and changes sign, where the normal keeps its value but its derivative jumps. (Its
/// other sign changes, NDS ↔ interior, are jumps of the law, where the seam's switching
/// function changes sign too.) `None` when `p` does not have the paper's structure.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_kink(p: &AttitudeProblem) -> Result<Option<f64>> {
    let Some(sg) = paper_law_sign(p) else {
        return Ok(None);
    };
    Ok(Some(kink_model(&Model::of(p), sg)?))
}

/// [`paper_law_kink`] on the model for S = `sign`.
pub(crate) fn kink_model(m: &Model, sign: f64) -> Result<f64> {
    let sg = unit_sign(sign);
    let c = candidates(m, sg)?;
    let n = match c.back {
        Some((v, n)) if v > c.nds.0 => n,
        _ => return Ok(-1.0),
    };
    Ok(match c.piece {
        INTERIOR => a_t(m, &n),
        BOUNDARY => {
            let (gf, ga) = tangent_gradients(m, sg, &n);
            let norm = ga.norm();
            if norm > 0.0 {
                gf.dot(&ga) / norm
            } else {
                -1.0
            }
        }
        _ => -1.0,
    })
}

/// [`Track::piece`] of a point on the boundary a_t = 0, c < 0.
pub const BOUNDARY: u8 = 1;

/// [`Track::piece`] of an interior stationary point (c < 0, a_t > 0).
pub const INTERIOR: u8 = 2;

/// How far (in the law's value S·a_h/scale) the global search's optimum may lie above the
/// followed one before [`paper_law_track_switch`] turns negative. Above the noise of the two
/// routes to one maximum: where the boundary's maximum lies next to the end of its interval
/// (the square root of D → 0, its curvature ~1e6) the acceleration's own a_h at the two
/// normals differs by up to ~1e-11 (measured over 60 days at 700 km, a0 = 0.2 mm/s²: with
/// 1e-12 there, 657 false switches; with 1e-9, none); far below any jump of the law.
pub const TRACK_TOLERANCE: f64 = 1e-9;

/// Half-width in c of the bracket about the followed boundary point in which its maximum is
/// sought (over 60 days at 700 km, a0 = 0.2 mm/s², with the scan's spacing 1/96 a quarter of
/// the follows ended on the bracket's edge and fell back to the global search; with 0.25,
/// 155 of ~270 000, all at the seam).
const TRACK_BRACKET: f64 = 0.25;

/// The maximum of the boundary's value in c next to `c0`, by the safeguarded Newton search of
/// [`best_boundary`] in [c0 − [`TRACK_BRACKET`], c0 + [`TRACK_BRACKET`]] ∩ (−1, 0); `None`
/// where the boundary has no point at c0, or the search ends on the bracket's edge (the
/// maximum left it, or the boundary rises into the seam).
fn boundary_near(bd: &Boundary, c0: f64) -> Option<f64> {
    let (edge_lo, edge_hi) = (
        (c0 - TRACK_BRACKET).max(-1.0),
        (c0 + TRACK_BRACKET).min(0.0),
    );
    let (mut lo, mut hi) = (edge_lo, edge_hi);
    let mut c = c0;
    for _ in 0..REFINE {
        let (_, dv, ddv) = bd.jet(c)?;
        if dv > 0.0 {
            lo = c;
        } else {
            hi = c;
        }
        let newton = c - dv / ddv;
        // a Newton step below the resolution of c: the maximum is here
        let here = ddv < 0.0 && (newton - c).abs() <= 4.0 * f64::EPSILON;
        let next = if here || (ddv < 0.0 && newton > lo && newton < hi) {
            newton
        } else {
            0.5 * (lo + hi)
        };
        let done = here || (next - c).abs() <= 4.0 * f64::EPSILON || hi - lo <= BRACKET;
        c = next;
        if done {
            let inside = c > edge_lo + BRACKET && c < edge_hi - BRACKET;
            return (inside && bd.jet(c).is_some_and(|(_, _, ddv)| ddv < 0.0)).then_some(c);
        }
    }
    None
}

/// The point off the seam that `track` follows, continued to `m`: an interior stationary point
/// by Newton's method from the tracked one, or a boundary maximum by [`boundary_near`] (and
/// into the interior where the objective rises off it, as [`candidates_of`] does). Returns
/// (value S·a_h/scale, normal, piece), or `None` when the point is lost (an interior point
/// heading for the boundary, a boundary point off its interval): the caller searches
/// globally.
fn follow(m: &Model, sg: f64, track: &Track) -> Option<(f64, Vec3, u8)> {
    let value = |n: &Vec3| sg * m.accel(n).z;
    let start = track.point;
    let mut iters = 0;
    if track.piece == INTERIOR {
        // (where Newton's method leaves a_t > 0 the point is heading for the boundary: the
        // global search takes over there)
        let n = interior(m, sg, &start, &mut iters)?;
        return Some((value(&n), n, INTERIOR));
    } else if track.piece == SEAM_END && track.point != Vec3::zeros() {
        return seam_end(m, sg);
    } else if track.piece != BOUNDARY {
        return None;
    }
    let bd = Boundary::of(m, sg)?;
    let c = boundary_near(&bd, start.x.clamp(-1.0, -f64::MIN_POSITIVE))?;
    let n = bd.point(c)?;
    let (gf, ga) = tangent_gradients(m, sg, &n);
    if gf.dot(&ga) > 0.0 {
        if let Some(i) = interior(m, sg, &n, &mut iters) {
            let (vi, vb) = (value(&i), value(&n));
            if vi > vb {
                return Some((vi, i, INTERIOR));
            }
        }
    }
    Some((value(&n), n, BOUNDARY))
}

/// The end of the boundary a_t = 0 at the seam where the boundary's value still rises into
/// it (the best point off the seam of a search that found no maximum, [`best_boundary`]'s
/// `to_seam`) and the NDS beats it: (value, normal at c = −[`SEAM_PROBE`], [`SEAM_END`]), for
/// a segment held off the seam whose law is then the NDS (measured over 3 days at 700 km,
/// a0 = 0.2 mm/s²: 762 of 12 231 evaluations, each a global search before). `None` where the
/// boundary no longer rises there, that point is not below the NDS, or the NDS is no local
/// optimum: the global search then takes over. Where the search would find another optimum
/// above the NDS, the track's switching function ([`paper_law_track_switch`]) turns negative
/// and the switch is located.
fn seam_end(m: &Model, sg: f64) -> Option<(f64, Vec3, u8)> {
    let bd = Boundary::of(m, sg)?;
    match bd.jet(-SEAM_PROBE) {
        Some((_, d0, _)) if d0 > 0.0 => {}
        _ => return None,
    }
    let n = bd.point(-SEAM_PROBE)?;
    let v = sg * m.accel(&n).z;
    let nds = optima::no_drag_solution(&m.sun, extremum(sg)).ok()?;
    // where the NDS stops being a local optimum the optimum leaves it continuously, to a
    // point next to the seam the search finds at once and the track's function would see only
    // once it is 1e-9 higher
    if nds_leaving(m, sg, &bd, &nds) > 0.0 {
        return None;
    }
    (v < sg * m.accel(&nds).z).then_some((v, n, SEAM_END))
}

/// [`Track::piece`] of the end of a boundary rising into the seam, which the NDS beats: a
/// segment held off the seam then follows the seam's end (the law is the NDS there) without
/// a search, until [`paper_law_track_switch`] sees a better optimum.
pub const SEAM_END: u8 = 0;

/// The paper's law held off the seam with S = `sign` ([`paper_law_normal_on`] without
/// `on_seam`), following `track` ([`crate::steering::PlateSteering::normal_tnh_tracked`]):
/// the better of the NDS and the point off the seam continued from `track` (by Newton's
/// method on the interior or on the boundary a_t = 0, a few iterations from a nearby point),
/// or, with nothing to follow or the point lost, of [`paper_law_normal_on`]'s candidates;
/// `track` is set to the point off the seam used (the followed one or the new search's best).
/// [`paper_law_track_switch`] tells where the followed point stops being the best off the
/// seam. `None` when `p` does not have the paper's structure.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_normal_tracked(
    p: &AttitudeProblem,
    sign: f64,
    track: &mut Track,
) -> Result<Option<Vec3>> {
    if !paper_law_structure(p) {
        return Ok(None);
    }
    Ok(Some(normal_tracked_model(&Model::of(p), sign, track)?))
}

/// [`paper_law_normal_tracked`] on the model.
pub(crate) fn normal_tracked_model(m: &Model, sign: f64, track: &mut Track) -> Result<Vec3> {
    let sg = unit_sign(sign);
    let (nds, back) = match follow(m, sg, track) {
        Some((v, n, piece)) => {
            *track = Track { piece, point: n };
            let nds = optima::no_drag_solution(&m.sun, extremum(sg))?;
            ((sg * m.accel(&nds).z, nds), Some((v, n)))
        }
        None => {
            let c = candidates(m, sg)?;
            *track = match c.back {
                Some((_, n)) => Track {
                    piece: c.piece,
                    point: n,
                },
                None => Track::default(),
            };
            (c.nds, c.back)
        }
    };
    Ok(match back {
        Some((v, n)) if v > nds.0 => n,
        _ => nds.1,
    })
}

/// The switching function of a segment held off the seam that follows `track`
/// ([`paper_law_normal_tracked`]): [`TRACK_TOLERANCE`] − (max(v_best, v_NDS) −
/// max(v_followed, v_NDS)), with v_best the value of the best point off the seam of the global
/// search ([`paper_law_normal_on`]'s), v_followed that of the point `track` follows, continued
/// to `p`, and v_NDS the NDS's: the law's value by the search less the law's value by the
/// followed point. Positive while the two give the law alike (or the followed point is the
/// better); it crosses zero (just after) where another local optimum overtakes the followed
/// one, a jump of the law the followed point would miss. [`TRACK_TOLERANCE`] where nothing is followed, the point is
/// lost, or there is no point off the seam. `None` when `p` does not have the paper's
/// structure.
///
/// # Errors
/// None for a validated problem.
pub fn paper_law_track_switch(
    p: &AttitudeProblem,
    sign: f64,
    track: &Track,
) -> Result<Option<f64>> {
    if !paper_law_structure(p) {
        return Ok(None);
    }
    Ok(Some(track_switch_model(&Model::of(p), sign, track)?))
}

/// [`paper_law_track_switch`] on the model.
pub(crate) fn track_switch_model(m: &Model, sign: f64, track: &Track) -> Result<f64> {
    let sg = unit_sign(sign);
    let Some((followed, _, _)) = follow(m, sg, track) else {
        return Ok(TRACK_TOLERANCE);
    };
    let c = candidates(m, sg)?;
    Ok(match c.back {
        Some((best, _)) => TRACK_TOLERANCE - (best.max(c.nds.0) - followed.max(c.nds.0)),
        None => TRACK_TOLERANCE,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remembered_candidates_are_those_of_their_own_model() {
        let (a, b) = (
            model(Vec3::new(0.3, -0.8, 0.4)),
            model(Vec3::new(0.5, 0.6, -0.2)),
        );
        let fresh = |m: &Model, sg: f64| candidates_of(m, sg).unwrap();
        for (m, sg) in [
            (a, 1.0),
            (a, 1.0),
            (b, 1.0),
            (a, -1.0),
            (b, -1.0),
            (b, -1.0),
            (a, 1.0),
        ] {
            assert_eq!(candidates(&m, sg).unwrap(), fresh(&m, sg));
        }
        assert_ne!(fresh(&a, 1.0), fresh(&b, 1.0));
    }

    /// The model a law builds from its own plate (`paper_model`) is the model of the
    /// problem `AttitudeProblem::paper_law_signed` builds, to the last bit, and the two reject
    /// the same bad conditions with the same error.
    #[test]
    fn a_laws_model_is_its_problems_model_to_the_last_bit() {
        use super::super::problem::Conditions;
        use crate::leo::{FlatPlate, FreeMolecular};
        let mut rng = crate::math::test_rng::Lcg::new(7);
        let mut rnd = || rng.uniform();
        for k in 0..2000 {
            let gas =
                FreeMolecular::new(0.5 + 0.5 * rnd(), 0.5 + 0.5 * rnd(), 0.1 * rnd()).unwrap();
            let plate = FlatPlate::new(5e-4 * rnd(), 50.0 * rnd() + 1e-3, gas).unwrap();
            let sun = Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
            // lengths 1 ± 1e-10: renormalised alike by both routes
            let cond = Conditions {
                sun_tnh: sun / sun.norm() * (1.0 + 1e-10 * (rnd() - 0.5)),
                density: if k % 7 == 0 { 0.0 } else { 1e-11 * rnd() },
                speed: 7.5e3 * rnd(),
            };
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let p = AttitudeProblem::paper_law_signed(&plate, &cond, sign).unwrap();
            assert_eq!(paper_model(&plate, &cond).unwrap(), Model::of(&p));
        }
        let plate =
            FlatPlate::new(2e-4, 29.0, FreeMolecular::new(0.8, 0.8, 0.05).unwrap()).unwrap();
        for cond in [
            Conditions {
                sun_tnh: Vec3::new(0.0, 0.0, 2.0),
                density: 1e-12,
                speed: 7e3,
            },
            Conditions {
                sun_tnh: Vec3::z(),
                density: -1.0,
                speed: 7e3,
            },
            Conditions {
                sun_tnh: Vec3::z(),
                density: 1e-12,
                speed: f64::NAN,
            },
        ] {
            let built = AttitudeProblem::paper_law_signed(&plate, &cond, 1.0).unwrap_err();
            assert_eq!(
                paper_model(&plate, &cond).unwrap_err().to_string(),
                built.to_string()
            );
        }
    }

    fn model(sun: Vec3) -> Model {
        Model {
            k0: 0.6,
            kq: 0.3,
            sigma_t: 0.8,
            e1: 0.04,
            e2: 0.4,
            sun: sun.normalize(),
        }
    }

    /// The largest D over (−1, 0) and where, by a dense scan polished by golden sections.
    fn max_disc(bd: &Boundary) -> (f64, f64) {
        let n = 20_000;
        let (mut best, mut at) = (f64::NEG_INFINITY, 0.0);
        for i in 1..n {
            let c = -1.0 + i as f64 / n as f64;
            let d = bd.d_and_disc(c).1;
            if d > best {
                (best, at) = (d, c);
            }
        }
        let h = 1.0 / n as f64;
        let (mut a, mut b) = (at - h, (at + h).min(-1e-300));
        for _ in 0..200 {
            let (x1, x2) = (a + 0.382 * (b - a), a + 0.618 * (b - a));
            if bd.d_and_disc(x1).1 >= bd.d_and_disc(x2).1 {
                b = x2;
            } else {
                a = x1;
            }
        }
        let c = 0.5 * (a + b);
        (bd.d_and_disc(c).1, c)
    }

    #[test]
    fn a_boundary_maximum_between_the_last_sample_and_the_seam_is_found() {
        // the boundary's best point can lie between the scan's last sample (c = −1/SCAN) and
        // the seam, reached rising from that sample: against a brute force on (−1/SCAN, 0)
        let mut rng = crate::math::test_rng::Lcg::new(0x5EED);
        let mut next = || rng.uniform();
        let (mut near_seam, mut tried) = (0, 0);
        while near_seam < 6 && tried < 100_000 {
            tried += 1;
            // (the case needs a Sun nearly in the x–z plane: |s_y| small)
            let sun = Vec3::new(next() - 0.5, 0.2 * next() - 0.1, 2.0 * next() - 1.0);
            let mut m = model(sun);
            m.kq = m.k0 * next() / m.sigma_t;
            let sg = if next() < 0.5 { 1.0 } else { -1.0 };
            let Some(bd) = Boundary::of(&m, sg) else {
                continue;
            };
            // the scan's best sample its last, rising convexly there (a Newton step from it
            // points past the seam)
            let last = bd.value(-1.0 / SCAN as f64);
            let best = (1..SCAN)
                .map(|i| bd.value(-1.0 + i as f64 / SCAN as f64))
                .fold(f64::NEG_INFINITY, f64::max);
            let convex = bd.jet(-1.0 / SCAN as f64).is_some_and(|(_, dv, ddv)| {
                dv > 0.0 && (ddv >= 0.0 || dv / ddv < -1.0 / SCAN as f64)
            });
            if best > last || !convex {
                continue;
            }
            // and a maximum strictly inside (−1/SCAN, 0), above the value at the seam
            let n = 4000;
            let (mut brute, mut at) = (f64::NEG_INFINITY, 0.0);
            for i in 0..n {
                let c = -(i as f64 + 0.5) / (n as f64 * SCAN as f64);
                let v = bd.value(c);
                if v > brute {
                    (brute, at) = (v, c);
                }
            }
            let at_seam = bd.value(-0.5 / (n as f64 * SCAN as f64));
            if !(brute > at_seam + 1e-9 && at < -2.0 / (n as f64 * SCAN as f64)) {
                continue;
            }
            near_seam += 1;
            let (p, _, _) = best_boundary(&m, sg);
            let v = -sg * p.expect("a boundary point").z;
            assert!(
                v >= brute - 1e-12,
                "{sun:?} kq {}: {v} against {brute} at c = {at}",
                m.kq
            );
        }
        assert!(
            near_seam >= 5,
            "{near_seam} cases with the maximum by the seam in {tried}"
        );
    }

    #[test]
    fn a_boundary_narrower_than_the_scan_is_found() {
        // where the boundary a_t = 0 is born (the drag rising until only a sliver of attitudes
        // keeps a_t ≥ 0), its points span less than the scan's spacing: the search must still
        // find them, and their best value (a brute force over the sliver)
        let mut found = 0;
        for (k, sun) in [
            Vec3::new(-0.3, -0.5, 0.8),
            Vec3::new(-0.6, 0.4, -0.3),
            Vec3::new(-0.2, 0.9, 0.1),
            Vec3::new(-0.8, -0.3, 0.2),
            Vec3::new(-0.5, 0.5, 0.6),
        ]
        .into_iter()
        .enumerate()
        {
            let sg = if k % 2 == 0 { 1.0 } else { -1.0 };
            let mut m = model(sun);
            // the drag at which the boundary is born: bisection on the sign of D's maximum
            let (mut lo, mut hi) = (0.0, m.k0 / m.sigma_t);
            for _ in 0..200 {
                m.kq = 0.5 * (lo + hi);
                let Some(bd) = Boundary::of(&m, sg) else {
                    hi = m.kq;
                    continue;
                };
                if max_disc(&bd).0 > 0.0 {
                    lo = m.kq;
                } else {
                    hi = m.kq;
                }
            }
            if lo <= 0.0 {
                continue;
            }
            // just inside: a sliver of width ≪ 1/SCAN
            m.kq = lo * (1.0 - 1e-7);
            let bd = Boundary::of(&m, sg).unwrap();
            let (dmax, cm) = max_disc(&bd);
            assert!(dmax > 0.0, "case {k}");
            // the sliver's ends, by bisection on D from its maximum
            let root = |mut inside: f64, mut outside: f64| {
                for _ in 0..200 {
                    let mid = 0.5 * (inside + outside);
                    if bd.d_and_disc(mid).1 > 0.0 {
                        inside = mid;
                    } else {
                        outside = mid;
                    }
                }
                inside
            };
            let (a, b) = (root(cm, -1.0), root(cm, -1e-300));
            assert!(b - a < 0.1 / SCAN as f64, "case {k}: width {}", b - a);
            let x = |i: usize| -1.0 + i as f64 / SCAN as f64;
            if (1..SCAN).any(|i| x(i) >= a && x(i) <= b) {
                continue;
            }
            let brute = (0..=100_000)
                .map(|i| bd.value(a + (b - a) * i as f64 / 100_000.0))
                .fold(f64::NEG_INFINITY, f64::max);
            let (n, _, _) = best_boundary(&m, sg);
            let n = n.unwrap_or_else(|| panic!("case {k}: the sliver [{a}, {b}] was missed"));
            assert!(m.accel(&n).x.abs() < 1e-12, "case {k}: on the boundary");
            let v = -sg * n.z;
            assert!(
                v >= brute - 1e-12,
                "case {k}: {v} against the brute force {brute}"
            );
            found += 1;
        }
        assert!(found >= 3, "{found} slivers between the samples");
    }

    #[test]
    fn an_interior_point_taken_after_a_short_newton_step_is_stationary() {
        // the interior search stops after a full Newton step shorter than NEWTON_LAST_STEP
        // without evaluating the gradient there: that point's gradient must still vanish, to
        // 1e-11 (normalised units; the law's values are compared to 1e-9)
        let mut rng = crate::math::test_rng::Lcg::new(7);
        let mut found = 0;
        let mut worst = 0.0f64;
        for _ in 0..4000 {
            let sun = Vec3::new(
                2.0 * rng.uniform() - 1.0,
                2.0 * rng.uniform() - 1.0,
                2.0 * rng.uniform() - 1.0,
            );
            if sun.norm() < 0.1 {
                continue;
            }
            let m = Model {
                k0: 0.2 + rng.uniform(),
                kq: 0.05 + 0.5 * rng.uniform(),
                ..model(sun)
            };
            let sg = if rng.uniform() < 0.5 { 1.0 } else { -1.0 };
            let Ok(start) = optima::srp_only_optimum(&m.sun, extremum(sg)) else {
                continue;
            };
            let mut iters = 0;
            let Some(n) = interior(&m, sg, &start, &mut iters) else {
                continue;
            };
            found += 1;
            let j = m.functional(&Vec3::new(0.0, 0.0, sg), 0.0, -1.0, &n);
            let (g, _) = pull_back(&j, &n, &tangent_basis(&n));
            worst = worst.max(g[0].hypot(g[1]));
            assert!(n.x < 0.0 && a_t(&m, &n) > 0.0);
        }
        assert!(found > 500, "{found} interior points");
        // (measured over these 1267 points: 1.9e-12 at worst, as at a last step of 1e-6;
        // 9.5e-15 when every point is confirmed by one more functional; at 1e-4, 1.1e-8)
        assert!(worst < 1e-11, "gradient {worst:e}");
    }

    #[test]
    fn the_boundary_jet_matches_finite_differences_and_the_points() {
        for (sun, sg) in [
            (Vec3::new(-0.3, -0.5, 0.8), 1.0),
            (Vec3::new(-0.6, 0.4, -0.3), -1.0),
            (Vec3::new(0.2, 0.9, 0.1), 1.0),
        ] {
            let m = model(sun);
            let bd = Boundary::of(&m, sg).unwrap();
            let mut checked = 0;
            for i in 1..40 {
                let c = -1.0 + i as f64 / 40.0;
                let Some((v, dv, ddv)) = bd.jet(c) else {
                    continue;
                };
                let h = 1e-5;
                let (vp, vm) = (bd.value(c + h), bd.value(c - h));
                if !(vp.is_finite() && vm.is_finite() && bd.jet(c + 2.0 * h).is_some()) {
                    continue;
                }
                assert!((v - bd.value(c)).abs() < 1e-15);
                assert!(
                    ((vp - vm) / (2.0 * h) - dv).abs() < 1e-6 * (1.0 + dv.abs()),
                    "c {c} fd {} dv {dv} disc {:?}",
                    (vp - vm) / (2.0 * h),
                    bd.d_and_disc(c)
                );
                let (_, dp, _) = bd.jet(c + h).unwrap();
                let (_, dm, _) = bd.jet(c - h).unwrap();
                assert!(((dp - dm) / (2.0 * h) - ddv).abs() < 1e-5 * (1.0 + ddv.abs()));
                // the point is on the boundary (a_t = 0, unit) with −S·N_h the value
                let n = bd.point(c).unwrap();
                assert!((n.norm() - 1.0).abs() < 1e-15);
                assert!((-sg * n.z - v).abs() < 1e-14, "{} vs {v}", -sg * n.z);
                assert!(m.accel(&n).x.abs() < 1e-14);
                checked += 1;
            }
            assert!(checked >= 5, "{checked} points checked");
        }
    }
}
