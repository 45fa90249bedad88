//! Steering laws: how a sail is pointed, as a rotation from its body frame to the inertial
//! frame, given the state. The propagation module asks a [`SteeringLaw`] at every step; the
//! guidance module supplies the locally optimal ones.
//!
//! Local orbit frame (heliocentric laws): r̂ radial (from the central body to the sail), ĥ the
//! orbit normal (r × v), θ̂ = ĥ × r̂ transverse. A planar law with sun-line angle α (eq 73,
//! δ = 0) puts the Sun-to-sail direction at r̂_body = (−sin α, 0, −cos α); eq 103's T then maps
//! body components to (radial, out-of-plane, transverse) = (F_r, F_{r×θ}, F_θ), with the
//! body y axis along −ĥ.

use crate::error::{Result, SailError};
use crate::{Mat3, Vec3};

/// What a steering law sees at one instant (inertial frame, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawContext {
    /// Time since the start of the run, s.
    pub t_s: f64,
    /// Position of the sail relative to the central body, m.
    pub r_m: Vec3,
    /// Velocity relative to the central body, m/s.
    pub v_m_s: Vec3,
    /// Unit vector from the Sun to the sail.
    pub sun_to_sail: Vec3,
    /// Distance from the Sun, m.
    pub sun_distance_m: f64,
    /// Gravitational parameter of the central body, m³/s².
    pub mu_m3_s2: f64,
}

impl LawContext {
    /// The local orbit frame (r̂, θ̂, ĥ).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `state` if r and v are zero or parallel.
    pub fn orbit_frame(&self) -> Result<(Vec3, Vec3, Vec3)> {
        let r = crate::unit("state.r", &self.r_m)?;
        let h = self.r_m.cross(&self.v_m_s);
        let h = crate::unit("state (r × v)", &h).map_err(|_| {
            SailError::invalid(
                "state",
                "position and velocity not parallel",
                [h.x, h.y, h.z],
            )
        })?;
        Ok((r, h.cross(&r), h))
    }
}

/// A rule that points the sail.
pub trait SteeringLaw: Send + Sync {
    /// Rotation taking sail body coordinates to inertial coordinates.
    ///
    /// # Errors
    /// Whatever the law cannot handle for this state (named in the error).
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3>;

    /// A short name for reports.
    fn name(&self) -> &str;
}

/// Body-to-inertial rotation of a planar attitude with sun-line angle `alpha` (rad), δ = 0,
/// in the local frame (r̂, θ̂, ĥ): inertial = [r̂ ĥ θ̂] · T(α) · body (eq 103).
pub fn planar_body_to_inertial(r_hat: &Vec3, theta_hat: &Vec3, h_hat: &Vec3, alpha: f64) -> Mat3 {
    let (s, c) = alpha.sin_cos();
    let t = Mat3::new(-s, 0.0, -c, 0.0, -1.0, 0.0, c, 0.0, -s);
    Mat3::from_columns(&[*r_hat, *h_hat, *theta_hat]) * t
}

/// A fixed sun-line angle in the orbit plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedSunAngle {
    /// Sun-line angle α, rad (0 faces the Sun).
    pub alpha: f64,
}

impl SteeringLaw for FixedSunAngle {
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3> {
        let (r, th, h) = ctx.orbit_frame()?;
        Ok(planar_body_to_inertial(&r, &th, &h, self.alpha))
    }
    fn name(&self) -> &str {
        "fixed_sun_angle"
    }
}

/// The locally optimal energy law of an ideal flat sail about the Sun (paper 000, eq 107, after
/// McInnes): the sun-line angle that maximizes da/dt = (2a²/h)[e sin f F_r + (1 + e cos f) F_θ]
/// for the ideal flat-sail force F_p = 2PA(cos³α, 0, sin α cos²α) (eq 106), i.e. the root of
/// 0 = 2(1 + e cos f) − 6 e sin f tan α − 4(1 + e cos f) tan²α that gives the larger rate.
/// Applied to any sail it points that sail as if it were flat and ideal (the comparison law of
/// the paper's Figs 2–3). The central body of the [`LawContext`] must be the Sun.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FlatSailMaxEnergy;

impl FlatSailMaxEnergy {
    /// The optimal α (rad, in (−π/2, π/2)) for 1 + e cos f = `one_plus_e_cos_f` (> 0: it is
    /// p/r on any conic) and e sin f = `e_sin_f`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `one_plus_e_cos_f` unless finite and > 0, or
    /// `e_sin_f` unless finite.
    pub fn sun_angle(one_plus_e_cos_f: f64, e_sin_f: f64) -> Result<f64> {
        let (c, s) = (one_plus_e_cos_f, e_sin_f);
        if !(c.is_finite() && c > 0.0) {
            return Err(SailError::invalid(
                "one_plus_e_cos_f",
                "a finite number > 0 (p / r)",
                c,
            ));
        }
        crate::error::finite("e_sin_f", s)?;
        // 2c T² + 3s T − c = 0: real roots of opposite sign (product −1/2), computed without
        // cancellation.
        let q = -0.5 * (3.0 * s + (9.0 * s * s + 8.0 * c * c).sqrt().copysign(s));
        let rate = |t: f64| (s + c * t) / (1.0 + t * t).powf(1.5); // ∝ cos³α (s + c tan α)
        let (t1, t2) = (q / (2.0 * c), -c / q);
        Ok(if rate(t1) >= rate(t2) { t1 } else { t2 }.atan())
    }

    /// The optimal α for the osculating orbit of `ctx` (1 + e cos f = h²/(μr),
    /// e sin f = h (r·v)/(μr)).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2` unless finite and > 0, or `state` for
    /// r = 0 or r ∥ v.
    pub fn sun_angle_at(ctx: &LawContext) -> Result<f64> {
        let mu = ctx.mu_m3_s2;
        if !(mu.is_finite() && mu > 0.0) {
            return Err(SailError::invalid(
                "mu_m3_s2",
                "a finite gravitational parameter > 0",
                mu,
            ));
        }
        let r = ctx.r_m.norm();
        let h = ctx.r_m.cross(&ctx.v_m_s).norm();
        if !(r > 0.0 && h > 0.0 && r.is_finite() && h.is_finite()) {
            return Err(SailError::invalid(
                "state",
                "finite, non-zero r and v, not parallel",
                [r, h],
            ));
        }
        FlatSailMaxEnergy::sun_angle(h * h / (mu * r), h * ctx.r_m.dot(&ctx.v_m_s) / (mu * r))
    }
}

impl SteeringLaw for FlatSailMaxEnergy {
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3> {
        let alpha = FlatSailMaxEnergy::sun_angle_at(ctx)?;
        let (r, th, h) = ctx.orbit_frame()?;
        Ok(planar_body_to_inertial(&r, &th, &h, alpha))
    }
    fn name(&self) -> &str {
        "flat_sail_max_energy"
    }
}
