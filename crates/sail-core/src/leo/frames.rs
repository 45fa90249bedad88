//! The spacecraft frames of paper 001 §II: t̂, n̂, ĥ (along the velocity) and r̂, θ̂, ĥ
//! (radial), built from an inertial state, and the right ascension / declination of a unit
//! vector in t,n,h (eq 3).

use super::finite_vec;
use crate::error::{Result, SailError};
use crate::{Mat3, Vec3};
use std::f64::consts::TAU;

/// The unit vector with right ascension `alpha` (from t̂ towards n̂ in the orbit plane) and
/// declination `beta` (towards ĥ) in t,n,h: (cos α cos β, sin α cos β, sin β) (eq 3).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `alpha` or `beta` if not finite, or `beta` outside
/// [−π/2, π/2].
pub fn unit_from_angles(alpha: f64, beta: f64) -> Result<Vec3> {
    crate::error::finite("alpha", alpha)?;
    let half = std::f64::consts::FRAC_PI_2;
    super::in_range("beta", beta, -half, half)?;
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Ok(Vec3::new(ca * cb, sa * cb, sb))
}

/// The right ascension α ∈ [0, 2π) and declination β ∈ [−π/2, π/2] of `v` in t,n,h (the inverse
/// of eq 3; `v` is normalised first). At β = ±π/2 the right ascension is undefined and 0 is
/// returned.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `v` if it is zero or not finite.
pub fn angles_from_unit(v: &Vec3) -> Result<(f64, f64)> {
    let u = crate::unit("v", v)?;
    let beta = u.z.atan2(u.x.hypot(u.y));
    let alpha = u.y.atan2(u.x).rem_euclid(TAU);
    // rem_euclid can return TAU itself for tiny negative input
    Ok((if alpha >= TAU { 0.0 } else { alpha }, beta))
}

/// The paper's spacecraft frame t̂ (along v), n̂ = ĥ × t̂ (in the plane, Earth side), ĥ (along
/// r × v), as unit vectors in the inertial frame of the state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tnh {
    /// Along the velocity.
    pub t: Vec3,
    /// In the orbit plane, normal to the velocity, towards the Earth's side.
    pub n: Vec3,
    /// Along the angular momentum r × v.
    pub h: Vec3,
}

/// The radial frame r̂ (from the Earth), θ̂ = ĥ × r̂, ĥ, in the inertial frame of the state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rth {
    /// Radial, outward.
    pub r: Vec3,
    /// Transverse, in the direction of motion.
    pub theta: Vec3,
    /// Along the angular momentum r × v.
    pub h: Vec3,
}

fn orbit_normal(r: &Vec3, v: &Vec3) -> Result<Vec3> {
    finite_vec("r", r)?;
    finite_vec("v", v)?;
    let h = r.cross(v);
    let scale = r.norm() * v.norm();
    if scale.is_nan() || scale <= 0.0 || h.norm() <= 1e-12 * scale {
        return Err(SailError::invalid(
            "r, v",
            "a non-zero position and velocity that are not parallel",
            ([r.x, r.y, r.z], [v.x, v.y, v.z]),
        ));
    }
    Ok(h / h.norm())
}

impl Tnh {
    /// The frame of the inertial state (`r`, `v`) (m, m/s; any consistent units).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` if either is zero or not finite, or they are
    /// parallel (no orbit plane).
    pub fn from_state(r: &Vec3, v: &Vec3) -> Result<Self> {
        let h = orbit_normal(r, v)?;
        let t = v / v.norm();
        Ok(Tnh {
            t,
            n: h.cross(&t),
            h,
        })
    }

    /// The matrix whose columns are t̂, n̂, ĥ: it maps t,n,h components to inertial ones.
    pub fn to_inertial(&self) -> Mat3 {
        Mat3::from_columns(&[self.t, self.n, self.h])
    }

    /// Inertial components of a vector given in t,n,h.
    pub fn vector_to_inertial(&self, v_tnh: &Vec3) -> Vec3 {
        self.to_inertial() * v_tnh
    }

    /// t,n,h components of an inertial vector.
    pub fn vector_from_inertial(&self, v: &Vec3) -> Vec3 {
        Vec3::new(self.t.dot(v), self.n.dot(v), self.h.dot(v))
    }
}

impl Rth {
    /// The frame of the inertial state (`r`, `v`).
    ///
    /// # Errors
    /// As [`Tnh::from_state`].
    pub fn from_state(r: &Vec3, v: &Vec3) -> Result<Self> {
        let h = orbit_normal(r, v)?;
        let rr = r / r.norm();
        Ok(Rth {
            r: rr,
            theta: h.cross(&rr),
            h,
        })
    }

    /// The matrix whose columns are r̂, θ̂, ĥ: it maps r,θ,h components to inertial ones.
    pub fn to_inertial(&self) -> Mat3 {
        Mat3::from_columns(&[self.r, self.theta, self.h])
    }

    /// Inertial components of a vector given in r,θ,h.
    pub fn vector_to_inertial(&self, v_rth: &Vec3) -> Vec3 {
        self.to_inertial() * v_rth
    }

    /// r,θ,h components of an inertial vector.
    pub fn vector_from_inertial(&self, v: &Vec3) -> Vec3 {
        Vec3::new(self.r.dot(v), self.theta.dot(v), self.h.dot(v))
    }
}

/// The rotation taking t,n,h components to r,θ,h components for the state (`r`, `v`). With the
/// flight-path angle γ (sin γ = v_r / v): a_r = a_t sin γ − a_n cos γ,
/// a_θ = a_t cos γ + a_n sin γ, a_h unchanged.
///
/// # Errors
/// As [`Tnh::from_state`].
pub fn tnh_to_rth(r: &Vec3, v: &Vec3) -> Result<Mat3> {
    let a = Tnh::from_state(r, v)?;
    let b = Rth::from_state(r, v)?;
    Ok(b.to_inertial().transpose() * a.to_inertial())
}

/// t,n,h components of the unit vector from the spacecraft at `r` (with velocity `v`) to the Sun,
/// given the Sun's inertial position `sun_position` relative to the same centre (m). Use
/// [`sun_tnh_from_direction`] when only the direction of the Sun is known (the paper's
/// infinitely distant Sun).
///
/// # Errors
/// As [`Tnh::from_state`]; [`SailError::InvalidArgument`] naming `sun_position` if it is not
/// finite or coincides with `r`.
pub fn sun_tnh(r: &Vec3, v: &Vec3, sun_position: &Vec3) -> Result<Vec3> {
    finite_vec("sun_position", sun_position)?;
    let d = crate::unit("sun_position", &(sun_position - r))?;
    Ok(Tnh::from_state(r, v)?.vector_from_inertial(&d))
}

/// t,n,h components of the inertial unit direction `sun_direction` (from the Earth, or the
/// spacecraft: the same for a Sun at infinity).
///
/// # Errors
/// As [`Tnh::from_state`]; [`SailError::InvalidArgument`] naming `sun_direction` if it is zero
/// or not finite.
pub fn sun_tnh_from_direction(r: &Vec3, v: &Vec3, sun_direction: &Vec3) -> Result<Vec3> {
    let d = crate::unit("sun_direction", sun_direction)?;
    Ok(Tnh::from_state(r, v)?.vector_from_inertial(&d))
}

/// The velocity relative to an atmosphere co-rotating with the Earth at `omega` (rad/s about
/// the inertial z axis): v − ω ẑ × r, inertial components. The paper uses v itself (`omega` = 0).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `r`, `v` or `omega` if not finite.
pub fn relative_velocity(r: &Vec3, v: &Vec3, omega: f64) -> Result<Vec3> {
    finite_vec("r", r)?;
    finite_vec("v", v)?;
    crate::error::finite("omega", omega)?;
    Ok(v - Vec3::new(0.0, 0.0, omega).cross(r))
}
