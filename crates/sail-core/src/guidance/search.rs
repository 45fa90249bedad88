//! The searches behind every guidance law, generic over a closure and blind to sails.
//!
//! - **On an interval**: [`scan`] samples a function at evenly spaced points; [`sign_changes`]
//!   lists the cells where it changes sign; [`brent_root`] (Brent's method: inverse quadratic
//!   interpolation and secant steps, safeguarded by bisection) tightens such a cell to full
//!   precision; [`maximize`] combines them for a maximum, finding the root of the derivative in
//!   the cell beside the best sample, which pins the optimum to rounding where a search on
//!   the values alone stops near √ε (the objective is flat there).
//! - **On the lit hemisphere**, in gnomonic coordinates: [`polar_grid`] lays the starting
//!   attitudes out on rings of constant α; [`maximize_sphere`] takes the best of them and refines
//!   it by compass search, which needs neither derivatives nor smoothness and so copes with an
//!   objective that is −∞ off the validity domain and with the kinks of F·d at F ⊥ r̂.

use crate::error::Result;

/// Absolute part of the tolerance on a root, rad: [`brent_root`] stops when the bracket is
/// narrower than 2(2ε|x| + `X_TOL`/2).
const X_TOL: f64 = 1e-15;

/// A bound on the steps of [`brent_root`]; the brackets here are angles, at most π wide, which
/// bisection alone narrows below [`X_TOL`] in 52 steps.
const MAX_ITERATIONS: usize = 200;

/// A cell [a, b] with the function's values at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Bracket {
    pub a: f64,
    pub fa: f64,
    pub b: f64,
    pub fb: f64,
}

impl Bracket {
    /// The end where the function is smaller in magnitude: the best estimate of the root.
    pub fn root(&self) -> f64 {
        if self.fb.abs() < self.fa.abs() {
            self.b
        } else {
            self.a
        }
    }

    /// `true` when the function falls through the cell (+ to −): a maximum of its integral.
    pub fn falls(&self) -> bool {
        self.fa > 0.0 || self.fb < 0.0
    }

    fn straddles(&self) -> bool {
        (self.fa > 0.0 && self.fb < 0.0) || (self.fa < 0.0 && self.fb > 0.0)
    }
}

/// `f` at the n + 1 evenly spaced points of [a, b] (both ends exact), as (x, f(x)).
pub(super) fn scan(
    f: impl Fn(f64) -> Result<f64>,
    a: f64,
    b: f64,
    n: usize,
) -> Result<Vec<(f64, f64)>> {
    (0..=n)
        .map(|i| {
            let x = if i == n {
                b
            } else {
                a + (b - a) * i as f64 / n as f64
            };
            Ok((x, f(x)?))
        })
        .collect()
}

/// The cells of a [`scan`] holding a zero: those whose first sample is zero, those with values
/// of opposite signs at their ends, and the last cell if the last sample is zero.
pub(super) fn sign_changes(samples: &[(f64, f64)]) -> Vec<Bracket> {
    let last = samples.len().saturating_sub(2);
    samples
        .windows(2)
        .enumerate()
        .map(|(i, w)| {
            (
                i,
                Bracket {
                    a: w[0].0,
                    fa: w[0].1,
                    b: w[1].0,
                    fb: w[1].1,
                },
            )
        })
        .filter(|(i, c)| c.fa == 0.0 || c.straddles() || (*i == last && c.fb == 0.0))
        .map(|(_, c)| c)
        .collect()
}

/// Brent's root finder (Brent 1973, ch. 4) on a `cell` whose ends have values of opposite signs
/// (or a zero): each step is inverse quadratic interpolation through the last three iterates
/// (secant when two coincide), kept only if it lands well inside the bracket and shrinks faster
/// than the step before last, else bisection. Returns the final cell, at most
/// 2(2ε|x| + [`X_TOL`]/2) wide, still bracketing the sign change. On a step function (a
/// validity indicator) every step is a bisection.
pub(super) fn brent_root(f: impl Fn(f64) -> Result<f64>, cell: Bracket) -> Result<Bracket> {
    let Bracket {
        mut a,
        mut fa,
        mut b,
        mut fb,
    } = cell;
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for iteration in 0.. {
        if (fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0) {
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa, b, fb, c, fc) = (b, fb, c, fc, b, fb);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * X_TOL;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 || iteration == MAX_ITERATIONS {
            break;
        }
        let (d_prev, e_prev) = (d, e);
        (d, e) = (m, m); // bisection unless the interpolation is accepted
        if e_prev.abs() >= tol && fa.abs() > fb.abs() {
            let (p, q) = interpolate(a, fa, b, fb, c, fc);
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e_prev * q).abs()) {
                (d, e) = (p / q, d_prev);
            }
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Ok(Bracket {
        a: b,
        fa: fb,
        b: c,
        fb: fc,
    })
}

/// Brent's interpolated step from `b` as p/q with p ≥ 0: inverse quadratic interpolation
/// through (a, b, c), the secant through (a, b) when a = c.
fn interpolate(a: f64, fa: f64, b: f64, fb: f64, c: f64, fc: f64) -> (f64, f64) {
    let (m, s) = (0.5 * (c - b), fb / fa);
    let (p, q) = if a == c {
        (2.0 * m * s, 1.0 - s)
    } else {
        let (qa, r) = (fa / fc, fb / fc);
        (
            s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0)),
            (qa - 1.0) * (r - 1.0) * (s - 1.0),
        )
    };
    if p > 0.0 {
        (p, -q)
    } else {
        (-p, q)
    }
}

/// The maximum of a smooth `value` on [a, b], given `slope` with the sign and the zeros of
/// its derivative: the best of n + 1 evenly spaced samples, then the root of `slope`
/// ([`brent_root`]) in the cell beside it where `slope` falls through zero. The best sample
/// itself when there is no such cell: the maximum is at an end of [a, b] (or, were the
/// samples too coarse, between two extrema closer than a cell).
pub(super) fn maximize(
    value: impl Fn(f64) -> Result<f64>,
    slope: impl Fn(f64) -> Result<f64>,
    a: f64,
    b: f64,
    n: usize,
) -> Result<f64> {
    let samples = scan(&value, a, b, n)?;
    let i = (0..samples.len()).fold(0, |k, j| if samples[j].1 > samples[k].1 { j } else { k });
    let (x, v) = samples[i];
    let g = slope(x)?;
    let cell = if g > 0.0 {
        let hi = samples[(i + 1).min(n)].0;
        Bracket {
            a: x,
            fa: g,
            b: hi,
            fb: slope(hi)?,
        }
    } else {
        let lo = samples[i.saturating_sub(1)].0;
        Bracket {
            a: lo,
            fa: slope(lo)?,
            b: x,
            fb: g,
        }
    };
    if !(cell.fa >= 0.0 && cell.fb <= 0.0 && cell.a < cell.b) {
        return Ok(x);
    }
    let top = brent_root(&slope, cell)?.root();
    Ok(if value(top)? >= v { top } else { x })
}

/// Gnomonic coordinates of α = 0 and of `rings` circles α = k·`step` (k = 1..=`rings`), each at
/// `spokes` cone angles δ = 2πj/`spokes`, in that order.
pub(super) fn polar_grid(
    step: f64,
    rings: usize,
    spokes: usize,
) -> impl Iterator<Item = (f64, f64)> {
    let ring = move |k: usize| {
        let t = (k as f64 * step).tan();
        (0..spokes).map(move |j| {
            let (s, c) = (j as f64 * std::f64::consts::TAU / spokes as f64).sin_cos();
            (t * c, t * s)
        })
    };
    std::iter::once((0.0, 0.0)).chain((1..=rings).flat_map(ring))
}

/// Maximizes `f(x, y)` over the lit hemisphere in gnomonic coordinates; `f` is −∞ where an
/// attitude is excluded. Starts from the best point of a [`polar_grid`] (5° rings up to 85°,
/// 10° spokes), then refines by compass search: move to the first of the 8 neighbours at step
/// h (along the axes and the diagonals) that improves f, halve h when none does, stop below
/// h = 1e-12 (or after [`MAX_COMPASS_MOVES`] iterations; a move must gain more than 4 ulps of
/// f). Returns (x, y, f(x, y)).
/// Most iterations of the compass search (each a move or a halving of the step).
pub const MAX_COMPASS_MOVES: usize = 20_000;

pub(super) fn maximize_sphere(f: impl Fn(f64, f64) -> Result<f64>) -> Result<(f64, f64, f64)> {
    let mut best = (0.0, 0.0, f64::NEG_INFINITY);
    for (x, y) in polar_grid(5.0_f64.to_radians(), 17, 36) {
        let v = f(x, y)?;
        if v > best.2 {
            best = (x, y, v);
        }
    }
    let (mut x, mut y, mut v) = best;
    let mut h = 0.05 * (1.0 + x.hypot(y));
    // a move must gain more than rounding (else f's last-bit noise could walk on for ever),
    // and the walk is bounded in any case
    let mut moves = 0;
    while h > 1e-12 && moves < MAX_COMPASS_MOVES {
        moves += 1;
        let gain = 4.0 * f64::EPSILON * v.abs();
        let mut moved = false;
        for (dx, dy) in [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (-1, -1),
            (1, -1),
            (-1, 1),
        ] {
            let (u, w) = (x + dx as f64 * h, y + dy as f64 * h);
            let fu = f(u, w)?;
            if fu > v + gain {
                (x, y, v) = (u, w, fu);
                moved = true;
                break;
            }
        }
        if !moved {
            h *= 0.5;
        }
    }
    Ok((x, y, v))
}
