//! Maximum propulsive force (paper 000 §IV, eqs 108–110): the stationary points of |F| over the
//! Sun directions and the attitude of largest |F|, planar (δ ∈ {0, π}) and three-dimensional,
//! at 1 AU (the attitude does not depend on the distance).
//!
//! Planar attitudes are parametrized by the planar angle a ∈ (−π/2, π/2), gnomonic x = tan a,
//! y = 0; the derivative of |F|² comes from the analytic direction Jacobian (§III).

use super::domain::{ensure_faces_sun, is_lit, on_domain, PlanarRange};
use super::search::{brent_root, maximize_sphere, polar_grid, scan, sign_changes};
use crate::angles::{gnomonic_direction, gnomonic_partials, gnomonic_to_angles};
use crate::error::Result;
use crate::math::Vec3;
use crate::sail::{Sail, Validity};
use crate::AU_M;

/// A stationary point of an attitude objective.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationaryPoint {
    /// Sun-line angle α ≥ 0, rad (eq 73).
    pub alpha: f64,
    /// Cone angle δ, rad.
    pub delta: f64,
    /// The objective there (|F| in N for the force law).
    pub value: f64,
    /// `Maximum`, `Minimum` or `Saddle` (`Saddle` only in the two-dimensional search).
    pub kind: StationaryKind,
}

/// Classification of a stationary point by the Hessian of the objective.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationaryKind {
    /// Local maximum.
    Maximum,
    /// Local minimum.
    Minimum,
    /// Saddle (two-dimensional search only).
    Saddle,
}

/// Cells of the planar scan for every stationary point: a uniform grid in the planar angle (not
/// in tan α), under 0.09° apart, so that steep limbs and close pairs are resolved.
const STATIONARY_CELLS: usize = 2000;

/// F at 1 AU for the gnomonic coordinates (x, y), tensor model unchecked.
fn force_at(sail: &Sail, x: f64, y: f64) -> Result<Vec3> {
    Ok(sail
        .evaluate(&gnomonic_direction(x, y), AU_M, Validity::Unchecked)?
        .force)
}

/// ∇|F|² in gnomonic coordinates (x, y) at 1 AU, from the analytic direction Jacobian.
fn force2_gradient(sail: &Sail, x: f64, y: f64) -> Result<(f64, f64)> {
    let r = gnomonic_direction(x, y);
    let f = sail.evaluate(&r, AU_M, Validity::Unchecked)?.force;
    let j = sail
        .direction_jacobians(&r, AU_M, Validity::Unchecked)?
        .force;
    let (dx, dy) = gnomonic_partials(x, y);
    Ok((2.0 * f.dot(&(j * dx)), 2.0 * f.dot(&(j * dy))))
}

/// ∂|F|²/∂x at the planar angle `a`: the sign and the zeros of d|F|/da (dx/da > 0).
fn planar_slope(sail: &Sail) -> impl Fn(f64) -> Result<f64> + '_ {
    move |a| Ok(force2_gradient(sail, a.tan(), 0.0)?.0)
}

/// Every stationary point of |F| over planar attitudes (δ ∈ {0, π}) within the validity domain
/// (eq 108), at 1 AU (the attitude does not depend on the distance): the sign changes of
/// d|F|²/dx on a grid of 2001 planar angles, each refined by Brent's method.
///
/// # Errors
/// [`SailError::InvalidArgument`](crate::SailError::InvalidArgument) naming `sail` if it is
/// not valid facing the Sun.
pub fn max_force_stationary_planar(sail: &Sail) -> Result<Vec<StationaryPoint>> {
    let (lo, hi) = PlanarRange::of(sail)?.angles();
    let slope = planar_slope(sail);
    let samples = scan(&slope, lo, hi, STATIONARY_CELLS)?;
    sign_changes(&samples)
        .into_iter()
        .map(|cell| {
            let x = brent_root(&slope, cell)?.root().tan();
            let (alpha, delta) = gnomonic_to_angles(x, 0.0);
            let kind = if cell.falls() {
                StationaryKind::Maximum
            } else {
                StationaryKind::Minimum
            };
            let value = force_at(sail, x, 0.0)?.norm();
            Ok(StationaryPoint {
                alpha,
                delta,
                value,
                kind,
            })
        })
        .collect()
}

/// The planar attitude of maximum |F|: (α, δ) with α ≥ 0 and δ ∈ {0, π}, searched over the
/// whole valid planar range including its ends (the best of 181 samples, under 1° apart, then
/// the root of d|F|²/dx beside it by Brent's method).
///
/// # Errors
/// As [`max_force_stationary_planar`].
///
/// # Examples
/// ```
/// use sail_core::{guidance::max_force_attitude_planar, shapes::quadrant, Optics, Sail};
/// let sail = Sail::new(quadrant(100.0, 0.04)?, Optics::ideal())?;
/// let (alpha, delta) = max_force_attitude_planar(&sail)?; // eq 110: −6.0856° at δ = 0
/// assert!((alpha.to_degrees() - 6.0856).abs() < 5e-4);
/// assert!((delta - std::f64::consts::PI).abs() < 1e-12);
/// # Ok::<(), sail_core::SailError>(())
/// ```
pub fn max_force_attitude_planar(sail: &Sail) -> Result<(f64, f64)> {
    let value = |a: f64| Ok(force_at(sail, a.tan(), 0.0)?.norm());
    let a = PlanarRange::of(sail)?.maximum(value, planar_slope(sail))?;
    Ok(gnomonic_to_angles(a.tan(), 0.0))
}

/// The Hessian of |F|² in gnomonic coordinates, [xx, xy, yx, yy]: central differences of the
/// analytic gradient, symmetrized.
fn force2_hessian(sail: &Sail, x: f64, y: f64) -> Result<[f64; 4]> {
    let h = 1e-6 * (1.0 + x.hypot(y));
    let (gxp, gyp) = force2_gradient(sail, x + h, y)?;
    let (gxm, gym) = force2_gradient(sail, x - h, y)?;
    let (hxp, hyp) = force2_gradient(sail, x, y + h)?;
    let (hxm, hym) = force2_gradient(sail, x, y - h)?;
    let (a, b) = ((gxp - gxm) / (2.0 * h), (gyp - gym) / (2.0 * h));
    let (c, d) = ((hxp - hxm) / (2.0 * h), (hyp - hym) / (2.0 * h));
    Ok([a, 0.5 * (b + c), 0.5 * (b + c), d])
}

/// Newton's method on ∇|F|² = 0 from (x, y): at most 50 steps, stopping when a step is below
/// 1e-13 (1 + |(x, y)|). `None` if it diverges, leaves |(x, y)| ≤ 1e3 or meets a singular
/// Hessian.
fn newton_stationary(sail: &Sail, mut x: f64, mut y: f64) -> Result<Option<(f64, f64)>> {
    for _ in 0..50 {
        let (gx, gy) = force2_gradient(sail, x, y)?;
        let h = force2_hessian(sail, x, y)?;
        let det = h[0] * h[3] - h[1] * h[2];
        if det == 0.0 || !det.is_finite() {
            return Ok(None);
        }
        let (sx, sy) = ((h[3] * gx - h[1] * gy) / det, (h[0] * gy - h[2] * gx) / det);
        x -= sx;
        y -= sy;
        if !(x.is_finite() && y.is_finite()) || x.hypot(y) > 1e3 {
            return Ok(None);
        }
        if sx.hypot(sy) < 1e-13 * (1.0 + x.hypot(y)) {
            return Ok(Some((x, y)));
        }
    }
    Ok(None)
}

/// A stationary point at gnomonic (x, y), classified by the Hessian of |F|² there.
fn stationary_point(sail: &Sail, x: f64, y: f64) -> Result<StationaryPoint> {
    let h = force2_hessian(sail, x, y)?;
    let kind = if h[0] * h[3] - h[1] * h[2] < 0.0 {
        StationaryKind::Saddle
    } else if h[0] + h[3] < 0.0 {
        StationaryKind::Maximum
    } else {
        StationaryKind::Minimum
    };
    let (alpha, delta) = gnomonic_to_angles(x, y);
    let value = force_at(sail, x, y)?.norm();
    Ok(StationaryPoint {
        alpha,
        delta,
        value,
        kind,
    })
}

/// Every stationary point of |F| over the valid Sun directions (eq 108 in 3-D): Newton's
/// method on the analytic gradient of |F|² in gnomonic coordinates, started from α = 0 and a
/// polar grid of 23 × 36 attitudes (3.5° rings, 10° spokes) inside the validity domain, kept
/// if it converges inside the domain with a vanishing gradient, duplicates merged, each
/// classified by its Hessian (central differences of the analytic gradient) as a maximum,
/// minimum or saddle.
///
/// # Errors
/// [`SailError::InvalidArgument`](crate::SailError::InvalidArgument) naming `sail` if it is
/// not valid facing the Sun.
pub fn max_force_stationary_points(sail: &Sail) -> Result<Vec<StationaryPoint>> {
    ensure_faces_sun(sail)?;
    let valid = |x: f64, y: f64| is_lit(sail, &gnomonic_direction(x, y));
    let gradient_tol = 1e-9 * force_at(sail, 0.0, 0.0)?.norm_squared();
    let mut found: Vec<(f64, f64)> = Vec::new();
    for (x0, y0) in polar_grid(3.5_f64.to_radians(), 23, 36) {
        if !valid(x0, y0)? {
            continue;
        }
        let Some((x, y)) = newton_stationary(sail, x0, y0)? else {
            continue;
        };
        let (gx, gy) = force2_gradient(sail, x, y)?;
        let new = found
            .iter()
            .all(|p| (p.0 - x).hypot(p.1 - y) > 1e-7 * (1.0 + x.hypot(y)));
        if new && gx.hypot(gy) <= gradient_tol && valid(x, y)? {
            found.push((x, y));
        }
    }
    found
        .into_iter()
        .map(|(x, y)| stationary_point(sail, x, y))
        .collect()
}

/// The attitude of maximum |F| over all valid Sun directions (α, δ) (eq 108 in 3-D), by the
/// grid-started compass search of the lit hemisphere.
///
/// # Errors
/// [`SailError::InvalidArgument`](crate::SailError::InvalidArgument) naming `sail` if it is
/// not valid facing the Sun.
pub fn max_force_attitude(sail: &Sail) -> Result<(f64, f64)> {
    ensure_faces_sun(sail)?;
    let force = |r: &Vec3| Ok(sail.evaluate(r, AU_M, Validity::Unchecked)?.force.norm());
    let (x, y, _) = maximize_sphere(on_domain(sail, force))?;
    Ok(gnomonic_to_angles(x, y))
}
