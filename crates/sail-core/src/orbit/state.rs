//! The two-body state: inertial position and velocity relative to the central body.

use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;

/// Position and velocity relative to the central body (inertial frame), laid out
/// `[x, y, z, vx, vy, vz]` for the integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitState {
    /// Position, m.
    pub r_m: Vec3,
    /// Velocity, m/s.
    pub v_m_s: Vec3,
}

impl OrbitState {
    /// A state from position and velocity.
    pub fn new(r_m: Vec3, v_m_s: Vec3) -> Self {
        OrbitState { r_m, v_m_s }
    }

    /// The state from `[x, y, z, vx, vy, vz]`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `state` if `y` does not have 6 components.
    pub fn from_slice(y: &[f64]) -> Result<Self> {
        if y.len() != 6 {
            return Err(SailError::invalid("state", "6 components [r, v]", y));
        }
        Ok(OrbitState {
            r_m: Vec3::new(y[0], y[1], y[2]),
            v_m_s: Vec3::new(y[3], y[4], y[5]),
        })
    }

    /// `[x, y, z, vx, vy, vz]`.
    pub fn to_array(&self) -> [f64; 6] {
        let (r, v) = (self.r_m, self.v_m_s);
        [r.x, r.y, r.z, v.x, v.y, v.z]
    }

    /// The unit orbit normal (r × v)/|r × v|.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r` or `v` outside [`check::position`] or
    /// [`check::velocity`], or `r, v` if either is zero, or they are parallel to [`super::DEGENERATE`] (no orbit plane).
    pub fn orbit_normal(&self) -> Result<Vec3> {
        let (r, v) = (&self.r_m, &self.v_m_s);
        check::position("r", r)?;
        check::velocity("v", v)?;
        let h = r.cross(v);
        let scale = r.norm() * v.norm();
        if scale.is_nan() || scale <= 0.0 || h.norm() <= super::DEGENERATE * scale {
            return Err(SailError::invalid(
                "r, v",
                "a non-zero position and velocity that are not parallel",
                ([r.x, r.y, r.z], [v.x, v.y, v.z]),
            ));
        }
        Ok(h / h.norm())
    }

    /// Specific orbital energy v²/2 − μ/r, J/kg (no checks).
    pub fn specific_energy(&self, mu_m3_s2: f64) -> f64 {
        0.5 * self.v_m_s.norm_squared() - mu_m3_s2 / self.r_m.norm()
    }

    /// The eccentricity vector ((v² − μ/r) r − (r·v) v)/μ (no checks): its length is e, its
    /// direction the pericentre.
    pub fn eccentricity_vector(&self, mu_m3_s2: f64) -> Vec3 {
        let (r, v) = (&self.r_m, &self.v_m_s);
        ((v.norm_squared() - mu_m3_s2 / r.norm()) * r - r.dot(v) * v) / mu_m3_s2
    }

    /// A circular orbit of radius `radius_m` in the x–y plane, prograde about +z, starting on
    /// +x.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `radius_m` unless finite and positive, or
    /// `mu_m3_s2`.
    pub fn circular(mu_m3_s2: f64, radius_m: f64) -> Result<OrbitState> {
        check::mu(mu_m3_s2)?;
        check::positive("radius_m", radius_m, "m")?;
        Ok(OrbitState::new(
            Vec3::new(radius_m, 0.0, 0.0),
            Vec3::new(0.0, (mu_m3_s2 / radius_m).sqrt(), 0.0),
        ))
    }
}
