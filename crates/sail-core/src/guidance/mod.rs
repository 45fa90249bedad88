//! Locally optimal attitudes (paper 000 §IV): maximum propulsive force (eqs 108–110) and the
//! attitude maximizing F·d for any direction d — the primitive of every locally optimal law —
//! with the maximum energy (semi-major-axis rate) law of eqs 102–104 built on it, planar and
//! three-dimensional, for any tensor sail and any optics.
//!
//! Attitudes are Sun directions in the body frame. In the lit hemisphere they are written in
//! gnomonic coordinates (x, y) = tan α (cos δ, sin δ), r̂ = −(x, y, 1)/√(1 + x² + y²), which
//! are regular at α = 0 (the (α, δ) pair of eq 73 is not); the planar family is y = 0
//! (δ = 0 for x ≥ 0, δ = π for x < 0).

use crate::angles::gnomonic_partials;
pub use crate::angles::{gnomonic_direction, gnomonic_to_angles};
use crate::check;
use crate::error::{Result, SailError};
use crate::math::{rotation_between, Mat3, Vec3};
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

/// The valid planar attitudes of a sail: tan α from −`x_neg` (δ = π) to `x_pos` (δ = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarRange {
    /// Largest valid tan α at δ = π.
    pub x_neg: f64,
    /// Largest valid tan α at δ = 0.
    pub x_pos: f64,
}

impl PlanarRange {
    /// Scans the sail's validity along both planar rays (0.05° steps, then bisection).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
    pub fn of(sail: &Sail) -> Result<Self> {
        Ok(PlanarRange {
            x_neg: planar_limit(sail, -1.0)?,
            x_pos: planar_limit(sail, 1.0)?,
        })
    }
}

/// Every optimizer here starts from α = 0: the sail must be valid facing the Sun.
fn ensure_faces_sun(sail: &Sail) -> Result<()> {
    if sail.back_lit_count(&gnomonic_direction(0.0, 0.0))? > 0 {
        return Err(SailError::invalid(
            "sail",
            "a sail valid when facing the Sun (α = 0)",
            "back-lit facets at α = 0",
        ));
    }
    Ok(())
}

/// The largest gnomonic radius tan α for which `sail` is valid along the planar ray of sign
/// `dir` (1 for δ = 0, −1 for δ = π), scanned at 0.05° steps and refined by bisection.
fn planar_limit(sail: &Sail, dir: f64) -> Result<f64> {
    let lit = |a: f64| -> Result<bool> {
        let r = gnomonic_direction(dir * a.tan(), 0.0);
        Ok(sail.back_lit_count(&r)? == 0)
    };
    ensure_faces_sun(sail)?;
    let step = 0.05_f64.to_radians();
    let mut a = 0.0;
    while a + step < std::f64::consts::FRAC_PI_2 - 1e-9 && lit(a + step)? {
        a += step;
    }
    let (mut lo, mut hi) = (a, (a + step).min(std::f64::consts::FRAC_PI_2 - 1e-9));
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if lit(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(lo.tan())
}

/// Brent-free golden/bisection refinement of a sign change of `g` on [a, b].
fn bisect(g: &dyn Fn(f64) -> Result<f64>, mut a: f64, mut b: f64) -> Result<f64> {
    let mut ga = g(a)?;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let gm = g(m)?;
        if (gm > 0.0) == (ga > 0.0) {
            a = m;
            ga = gm;
        } else {
            b = m;
        }
        if (b - a).abs() < 1e-15 * (1.0 + a.abs()) {
            break;
        }
    }
    Ok(0.5 * (a + b))
}

/// Stationary points of `value(x)` along the planar ray x ∈ [−x_neg, x_pos], from sign
/// changes of its derivative `slope(x)` on a fine grid, refined by bisection.
fn planar_stationary(
    value: &dyn Fn(f64) -> Result<f64>,
    slope: &dyn Fn(f64) -> Result<f64>,
    x_neg: f64,
    x_pos: f64,
) -> Result<Vec<StationaryPoint>> {
    // a uniform grid in α (not in tan α) so that steep limbs are resolved
    let (a0, a1) = (-x_neg.atan(), x_pos.atan());
    let n = 2000;
    let xs: Vec<f64> = (0..=n)
        .map(|i| (a0 + (a1 - a0) * i as f64 / n as f64).tan())
        .collect();
    let gs = xs.iter().map(|&x| slope(x)).collect::<Result<Vec<_>>>()?;
    let mut out = Vec::new();
    for i in 0..n {
        let (g0, g1) = (gs[i], gs[i + 1]);
        if g0 == 0.0 || (g0 > 0.0) != (g1 > 0.0) {
            let x = if g0 == 0.0 {
                xs[i]
            } else {
                bisect(slope, xs[i], xs[i + 1])?
            };
            let kind = if g0 > 0.0 || (g0 == 0.0 && g1 < 0.0) {
                StationaryKind::Maximum
            } else {
                StationaryKind::Minimum
            };
            let (alpha, delta) = gnomonic_to_angles(x, 0.0);
            out.push(StationaryPoint {
                alpha,
                delta,
                value: value(x)?,
                kind,
            });
        }
    }
    Ok(out)
}

/// |F|² and its derivative along the planar ray, from the analytic Jacobian (eq 108).
fn planar_force_fns(
    sail: &Sail,
    distance_m: f64,
) -> (
    impl Fn(f64) -> Result<f64> + '_,
    impl Fn(f64) -> Result<f64> + '_,
) {
    let value = move |x: f64| -> Result<f64> {
        Ok(sail
            .evaluate(&gnomonic_direction(x, 0.0), distance_m, Validity::Unchecked)?
            .force
            .norm())
    };
    let slope = move |x: f64| -> Result<f64> {
        let r = gnomonic_direction(x, 0.0);
        let f = sail.evaluate(&r, distance_m, Validity::Unchecked)?.force;
        let j = sail
            .direction_jacobians(&r, distance_m, Validity::Unchecked)?
            .force;
        // ∂r̂/∂x for r̂ = −(x, 0, 1)/√(1+x²)
        let s = (1.0 + x * x).sqrt();
        let dr = -Vec3::new(1.0 / s - x * x / s.powi(3), 0.0, -x / s.powi(3));
        Ok(2.0 * f.dot(&(j * dr)))
    };
    (value, slope)
}

/// Every stationary point of |F| over planar attitudes (δ ∈ {0, π}) within the validity domain
/// (eq 108), at 1 AU (the attitude does not depend on the distance).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
pub fn max_force_stationary_planar(sail: &Sail) -> Result<Vec<StationaryPoint>> {
    let (x_neg, x_pos) = (planar_limit(sail, -1.0)?, planar_limit(sail, 1.0)?);
    let (value, slope) = planar_force_fns(sail, AU_M);
    planar_stationary(&value, &slope, x_neg, x_pos)
}

/// The planar attitude of maximum |F|: (α, δ) with α ≥ 0 and δ ∈ {0, π}, searched over the
/// whole valid planar range including its ends.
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
    let (x_neg, x_pos) = (planar_limit(sail, -1.0)?, planar_limit(sail, 1.0)?);
    let (value, slope) = planar_force_fns(sail, AU_M);
    let mut best = (0.0, value(0.0)?);
    for x in [-x_neg, x_pos] {
        let v = value(x)?;
        if v > best.1 {
            best = (x, v);
        }
    }
    for p in planar_stationary(&value, &slope, x_neg, x_pos)? {
        if p.value > best.1 {
            let x = if p.delta == 0.0 {
                p.alpha.tan()
            } else {
                -p.alpha.tan()
            };
            best = (x, p.value);
        }
    }
    Ok(gnomonic_to_angles(best.0, 0.0))
}

/// Maximizes `objective(r̂)` over the lit hemisphere in gnomonic coordinates: multi-start
/// Nelder–Mead-free projected gradient ascent with numerical gradients, started from a grid,
/// keeping only valid attitudes. Returns (x, y, value).
fn maximize_sphere(
    sail: &Sail,
    objective: &dyn Fn(&Vec3) -> Result<f64>,
) -> Result<(f64, f64, f64)> {
    let valid = |x: f64, y: f64| -> Result<bool> {
        let r = gnomonic_direction(x, y);
        Ok(sail.back_lit_count(&r)? == 0)
    };
    let f = |x: f64, y: f64| -> Result<f64> {
        if !valid(x, y)? {
            return Ok(f64::NEG_INFINITY);
        }
        objective(&gnomonic_direction(x, y))
    };
    // coarse grid over α ≤ 85°, δ full circle
    let mut best = (0.0, 0.0, f(0.0, 0.0)?);
    for i in 1..=17 {
        let t = (i as f64 * 5.0_f64.to_radians()).tan();
        for j in 0..36 {
            let d = j as f64 * 10.0_f64.to_radians();
            let (x, y) = (t * d.cos(), t * d.sin());
            let v = f(x, y)?;
            if v > best.2 {
                best = (x, y, v);
            }
        }
    }
    // pattern search refinement (robust to the validity boundary)
    let (mut x, mut y, mut v) = best;
    let mut h = 0.05 * (1.0 + x.hypot(y));
    while h > 1e-12 {
        let mut moved = false;
        for (dx, dy) in [
            (h, 0.0),
            (-h, 0.0),
            (0.0, h),
            (0.0, -h),
            (h, h),
            (-h, -h),
            (h, -h),
            (-h, h),
        ] {
            let w = f(x + dx, y + dy)?;
            if w > v {
                (x, y, v) = (x + dx, y + dy, w);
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

/// Every stationary point of |F| over the valid Sun directions (eq 108 in 3-D): Newton's
/// method on the analytic gradient of |F|² in gnomonic coordinates, started from a polar grid
/// of 24 × 36 attitudes up to the validity limit, duplicates merged, each classified by its
/// Hessian (central differences of the analytic gradient) as a maximum, minimum or saddle.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
pub fn max_force_stationary_points(sail: &Sail) -> Result<Vec<StationaryPoint>> {
    ensure_faces_sun(sail)?;
    let valid = |x: f64, y: f64| -> Result<bool> {
        Ok(sail.back_lit_count(&gnomonic_direction(x, y))? == 0)
    };
    let hess = |x: f64, y: f64| -> Result<[f64; 4]> {
        let h = 1e-6 * (1.0 + x.hypot(y));
        let (gxp, gyp) = force2_gradient(sail, x + h, y)?;
        let (gxm, gym) = force2_gradient(sail, x - h, y)?;
        let (hxp, hyp) = force2_gradient(sail, x, y + h)?;
        let (hxm, hym) = force2_gradient(sail, x, y - h)?;
        let (a, b) = ((gxp - gxm) / (2.0 * h), (gyp - gym) / (2.0 * h));
        let (c, d) = ((hxp - hxm) / (2.0 * h), (hyp - hym) / (2.0 * h));
        Ok([a, 0.5 * (b + c), 0.5 * (b + c), d])
    };
    let f0 = sail
        .evaluate(&gnomonic_direction(0.0, 0.0), AU_M, Validity::Unchecked)?
        .force
        .norm_squared();
    let mut found: Vec<(f64, f64, [f64; 4])> = Vec::new();
    for i in 0..24 {
        let t = (i as f64 * 3.5_f64.to_radians()).tan();
        for j in 0..36 {
            let dl = j as f64 * 10.0_f64.to_radians();
            let (mut x, mut y) = (t * dl.cos(), t * dl.sin());
            if !valid(x, y)? {
                continue;
            }
            let mut converged = false;
            for _ in 0..50 {
                let (gx, gy) = force2_gradient(sail, x, y)?;
                let h = hess(x, y)?;
                let det = h[0] * h[3] - h[1] * h[2];
                if det == 0.0 || !det.is_finite() {
                    break;
                }
                let (sx, sy) = ((h[3] * gx - h[1] * gy) / det, (h[0] * gy - h[2] * gx) / det);
                x -= sx;
                y -= sy;
                if !(x.is_finite() && y.is_finite()) || x.hypot(y) > 1e3 {
                    break;
                }
                if sx.hypot(sy) < 1e-13 * (1.0 + x.hypot(y)) {
                    converged = true;
                    break;
                }
            }
            if !converged || !valid(x, y)? {
                continue;
            }
            let (gx, gy) = force2_gradient(sail, x, y)?;
            if gx.hypot(gy) > 1e-9 * f0 {
                continue;
            }
            if found
                .iter()
                .all(|p| (p.0 - x).hypot(p.1 - y) > 1e-7 * (1.0 + x.hypot(y)))
            {
                found.push((x, y, hess(x, y)?));
            }
        }
    }
    found
        .into_iter()
        .map(|(x, y, h)| {
            let det = h[0] * h[3] - h[1] * h[2];
            let kind = if det < 0.0 {
                StationaryKind::Saddle
            } else if h[0] + h[3] < 0.0 {
                StationaryKind::Maximum
            } else {
                StationaryKind::Minimum
            };
            let (alpha, delta) = gnomonic_to_angles(x, y);
            let value = sail
                .evaluate(&gnomonic_direction(x, y), AU_M, Validity::Unchecked)?
                .force
                .norm();
            Ok(StationaryPoint {
                alpha,
                delta,
                value,
                kind,
            })
        })
        .collect()
}

/// The attitude of maximum |F| over all valid Sun directions (α, δ) (eq 108 in 3-D).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
pub fn max_force_attitude(sail: &Sail) -> Result<(f64, f64)> {
    ensure_faces_sun(sail)?;
    let (x, y, _) = maximize_sphere(sail, &|r| {
        Ok(sail.evaluate(r, AU_M, Validity::Unchecked)?.force.norm())
    })?;
    Ok(gnomonic_to_angles(x, y))
}

/// The best attitude for pushing along `d`: the body-frame Sun direction and the roll about the
/// Sun line that maximize F·d, with `sun_to_sail` and `d` in any common frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectedAttitude {
    /// Sun direction in the body frame at the optimum.
    pub r_hat_body: Vec3,
    /// Rotation from body to the frame of `d` and `sun_to_sail`.
    pub body_to_frame: Mat3,
    /// The maximum F·d, N (for unit d).
    pub value_n: f64,
}

/// Maximizes F·d over every attitude (3 degrees of freedom: the Sun direction in the body frame
/// and the roll about the Sun line). For a body Sun direction r̂_b with force F_b, the best roll
/// gives (F_b·r̂_b)(d·ŝ) + |F_b⊥|·|d⊥| (ŝ = `sun_to_sail`, ⊥ = normal to the Sun line), which is
/// maximized over the lit hemisphere; the roll then turns F⊥ onto d⊥.
///
/// # Errors
/// [`SailError::InvalidArgument`] for zero or non-finite `d`, `sun_to_sail`, or a sail not
/// valid facing the Sun.
pub fn max_dot_attitude(
    sail: &Sail,
    d: &Vec3,
    sun_to_sail: &Vec3,
    distance_m: f64,
) -> Result<DirectedAttitude> {
    let d = check::unit("d", d)?;
    let s = check::unit("sun_to_sail", sun_to_sail)?;
    sail.pressure().pressure(distance_m)?;
    ensure_faces_sun(sail)?;
    let ds = d.dot(&s);
    let dperp = (d - ds * s).norm();
    let obj = |r: &Vec3| -> Result<f64> {
        let f = sail.evaluate(r, distance_m, Validity::Unchecked)?.force;
        let fr = f.dot(r);
        Ok(fr * ds + (f - fr * r).norm() * dperp)
    };
    let (x, y, value) = maximize_sphere(sail, &obj)?;
    let rb = gnomonic_direction(x, y);
    let f = sail.evaluate(&rb, distance_m, Validity::Unchecked)?.force;
    let r0 = rotation_between(&rb, &s);
    let f0 = r0 * f;
    let f0p = f0 - f0.dot(&s) * s;
    let dp = d - ds * s;
    // roll about s taking f0⊥ onto d⊥ (if either vanishes any roll is optimal)
    let roll = if f0p.norm() > 1e-300 && dp.norm() > 1e-12 {
        let (u, w) = (f0p.normalize(), dp.normalize());
        let ang = u.cross(&w).dot(&s).atan2(u.dot(&w));
        crate::math::rot_axis(&nalgebra::Unit::new_normalize(s), ang)
    } else {
        Mat3::identity()
    };
    Ok(DirectedAttitude {
        r_hat_body: rb,
        body_to_frame: roll * r0,
        value_n: value,
    })
}

/// The planar sun-line angle (eq 103 frame, δ = 0, body y along −ĥ) maximizing
/// e sin f F_r + (1 + e cos f) F_θ, i.e. F·v̂ (da/dt = 2a²(v·F)/(μm), eqs 102–104), for any
/// tensor sail and optics, searched over the sail's valid planar range.
///
/// `e_sin_f` and `one_plus_e_cos_f` are the weights of the radial and transverse components.
///
/// # Errors
/// [`SailError::InvalidArgument`] for non-finite weights or a sail not valid facing the Sun.
pub fn max_energy_alpha_planar(sail: &Sail, e_sin_f: f64, one_plus_e_cos_f: f64) -> Result<f64> {
    max_energy_alpha_in(sail, &PlanarRange::of(sail)?, e_sin_f, one_plus_e_cos_f)
}

/// [`max_energy_alpha_planar`] with the valid range computed once by the caller.
///
/// # Errors
/// [`SailError::InvalidArgument`] for non-finite weights.
pub fn max_energy_alpha_in(
    sail: &Sail,
    range: &PlanarRange,
    e_sin_f: f64,
    one_plus_e_cos_f: f64,
) -> Result<f64> {
    check::finite("e_sin_f", e_sin_f)?;
    check::finite("one_plus_e_cos_f", one_plus_e_cos_f)?;
    let (x_neg, x_pos) = (range.x_neg, range.x_pos);
    let (e, g) = (e_sin_f, one_plus_e_cos_f);
    // body components → (F_r, F_θ) rows of T(α): r̂_b and q = (cos α, 0, −sin α)
    let j = |alpha: f64| -> Result<f64> {
        let (s, c) = alpha.sin_cos();
        let r = Vec3::new(-s, 0.0, -c);
        let f = sail.evaluate(&r, AU_M, Validity::Unchecked)?.force;
        Ok(e * f.dot(&r) + g * (c * f.x - s * f.z))
    };
    // dJ/dα with dr̂/dα = −q, dq/dα = r̂ and dF/dα = (∂F/∂r̂)(−q): for a full-precision root
    let dj = |alpha: f64| -> Result<f64> {
        let (s, c) = alpha.sin_cos();
        let (r, q) = (Vec3::new(-s, 0.0, -c), Vec3::new(c, 0.0, -s));
        let f = sail.evaluate(&r, AU_M, Validity::Unchecked)?.force;
        let df = sail
            .direction_jacobians(&r, AU_M, Validity::Unchecked)?
            .force
            * (-q);
        Ok(e * (df.dot(&r) - f.dot(&q)) + g * (df.dot(&q) + f.dot(&r)))
    };
    let (lo, hi) = (-x_neg.atan(), x_pos.atan());
    let a = golden_max(&j, lo, hi)?;
    // polish: the golden section leaves ~√ε; bisect the derivative around an interior optimum
    let h = 1e-6;
    if a - h > lo && a + h < hi {
        let (d0, d1) = (dj(a - h)?, dj(a + h)?);
        if d0 > 0.0 && d1 < 0.0 {
            return bisect(&dj, a - h, a + h);
        }
    }
    Ok(a)
}

/// Global maximum of a smooth function on [a, b]: a 181-point scan (under 1° apart for a range
/// below 180°), then golden-section refinement around the best sample.
fn golden_max(g: &dyn Fn(f64) -> Result<f64>, a: f64, b: f64) -> Result<f64> {
    let n = 180;
    let mut best = (a, g(a)?);
    for i in 1..=n {
        let x = a + (b - a) * i as f64 / n as f64;
        let v = g(x)?;
        if v > best.1 {
            best = (x, v);
        }
    }
    let h = (b - a) / n as f64;
    let (mut lo, mut hi) = ((best.0 - h).max(a), (best.0 + h).min(b));
    let phi = 0.5 * (5.0_f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
    let (mut g1, mut g2) = (g(x1)?, g(x2)?);
    while hi - lo > 1e-13 {
        if g1 < g2 {
            lo = x1;
            x1 = x2;
            g1 = g2;
            x2 = lo + phi * (hi - lo);
            g2 = g(x2)?;
        } else {
            hi = x2;
            x2 = x1;
            g2 = g1;
            x1 = hi - phi * (hi - lo);
            g1 = g(x1)?;
        }
    }
    let x = 0.5 * (lo + hi);
    Ok(if g(x)? >= best.1 { x } else { best.0 })
}

/// Coefficients of the ideal-optics (ρ = s = 1) planar maximum-energy condition (eq 105) for
/// tensors `t`: 0 = Σₖ (E pₖ + G qₖ) tanᵏα with E = e sin f, G = 1 + e cos f, returned as
/// (p, q) for k = 0..3, normalized by the projected area J1_z (the print's normalization; the
/// force of the ideal sail is −2P J3:r̂r̂).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `tensors` if J1_z ≤ 0.
pub fn energy_law_cubic(t: &crate::SailTensors) -> Result<([f64; 4], [f64; 4])> {
    if t.j1.z.is_nan() || t.j1.z <= 0.0 {
        return Err(SailError::invalid(
            "tensors",
            "a projected area J1_z > 0",
            t.j1.z,
        ));
    }
    // objective ∝ cos³α [E c(u) + G g(u)], with c(u) = J3(w,w,w), g(u) = −J3(q,w,w),
    // w = (u, 0, 1), q = (1, 0, −u); stationary: c'(1+u²) − 3u c = 0 (and likewise g).
    let j = |a: usize, b: usize, c: usize| t.j3.get(a, b, c);
    let c = [j(2, 2, 2), 3.0 * j(0, 2, 2), 3.0 * j(0, 0, 2), j(0, 0, 0)];
    // J3(q,w,w) = [J3_111 u² + 2J3_113 u + J3_133] − u[J3_311 u² + 2J3_331 u + J3_333]
    let qww = [
        j(0, 2, 2),
        2.0 * j(0, 0, 2) - j(2, 2, 2),
        j(0, 0, 0) - 2.0 * j(0, 2, 2),
        -j(0, 0, 2),
    ];
    let g = [-qww[0], -qww[1], -qww[2], -qww[3]];
    let cond = |p: [f64; 4]| {
        // d/du [p(u)] (1+u²) − 3u p(u), degree ≤ 3 (the u⁴ terms cancel)
        let dp = [p[1], 2.0 * p[2], 3.0 * p[3], 0.0];
        let mut out = [0.0; 5];
        for k in 0..4 {
            out[k] += dp[k];
            if k + 2 < 5 {
                out[k + 2] += dp[k];
            }
            if k + 1 < 5 {
                out[k + 1] -= 3.0 * p[k];
            }
        }
        let s = 2.0 / t.j1.z;
        [out[0] * s, out[1] * s, out[2] * s, out[3] * s]
    };
    Ok((cond(c), cond(g)))
}
