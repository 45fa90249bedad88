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
