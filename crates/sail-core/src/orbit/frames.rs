//! The spacecraft frames of paper 001 §II: t̂, n̂, ĥ (along the velocity) and r̂, θ̂, ĥ
//! (radial), built from an inertial state, and the right ascension / declination of a unit
//! vector in t,n,h (eq 3).

use super::elements::wrap_angle;
use super::state::OrbitState;
use crate::check;
use crate::error::Result;
use crate::math::{Mat3, Vec3};

/// The unit vector with right ascension `alpha` (from t̂ towards n̂ in the orbit plane) and
/// declination `beta` (towards ĥ) in t,n,h: (cos α cos β, sin α cos β, sin β) (eq 3).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `alpha` or `beta` if not finite, or `beta` outside
/// [−π/2, π/2].
pub fn unit_from_angles(alpha: f64, beta: f64) -> Result<Vec3> {
    check::finite("alpha", alpha)?;
    let half = std::f64::consts::FRAC_PI_2;
    check::in_range("beta", beta, -half, half)?;
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    Ok(Vec3::new(ca * cb, sa * cb, sb))
}

/// The right ascension α ∈ [0, 2π) and declination β ∈ [−π/2, π/2] of `v` in t,n,h (the inverse
/// of eq 3; `v` is normalised first). At β = ±π/2 the right ascension is undefined and 0 is
/// returned.
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `v` if it is zero or not finite.
pub fn angles_from_unit(v: &Vec3) -> Result<(f64, f64)> {
    let u = check::unit("v", v)?;
    let beta = u.z.atan2(u.x.hypot(u.y));
    Ok((wrap_angle(u.y.atan2(u.x)), beta))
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

impl Tnh {
    /// The frame of the inertial `state`.
    ///
    /// # Errors
    /// As [`OrbitState::orbit_normal`]: [`crate::SailError::InvalidArgument`] naming `r, v` if
    /// either is zero or not finite, or they are parallel (no orbit plane).
    pub fn from_state(state: &OrbitState) -> Result<Self> {
        let h = state.orbit_normal()?;
        let t = state.v_m_s / state.v_m_s.norm();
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
    /// The frame of the inertial `state`.
    ///
    /// # Errors
    /// As [`Tnh::from_state`].
    pub fn from_state(state: &OrbitState) -> Result<Self> {
        let h = state.orbit_normal()?;
        let rr = state.r_m / state.r_m.norm();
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

/// The rotation taking t,n,h components to r,θ,h components for `state`. With the
/// flight-path angle γ (sin γ = v_r / v): a_r = a_t sin γ − a_n cos γ,
/// a_θ = a_t cos γ + a_n sin γ, a_h unchanged ([`tnh_to_rth_by_angle`]).
///
/// # Errors
/// As [`Tnh::from_state`].
pub fn tnh_to_rth_matrix(state: &OrbitState) -> Result<Mat3> {
    let a = Tnh::from_state(state)?;
    let b = Rth::from_state(state)?;
    Ok(b.to_inertial().transpose() * a.to_inertial())
}

/// r,θ,h components of the t,n,h vector `v_tnh` for the flight-path angle γ given as
/// (sin γ, cos γ): (v_t sin γ − v_n cos γ, v_t cos γ + v_n sin γ, v_h).
pub fn tnh_to_rth_by_angle((sin_g, cos_g): (f64, f64), v_tnh: &Vec3) -> Vec3 {
    Vec3::new(
        v_tnh.x * sin_g - v_tnh.y * cos_g,
        v_tnh.x * cos_g + v_tnh.y * sin_g,
        v_tnh.z,
    )
}

/// t,n,h components of the unit vector from the spacecraft of `state` to the Sun,
/// given the Sun's inertial position `sun_position` relative to the same centre (m). Use
/// [`sun_tnh_from_direction`] when only the direction of the Sun is known (the paper's
/// infinitely distant Sun).
///
/// # Errors
/// As [`Tnh::from_state`]; [`crate::SailError::InvalidArgument`] naming `sun_position` if it is not
/// finite or coincides with `r`.
pub fn sun_tnh(state: &OrbitState, sun_position: &Vec3) -> Result<Vec3> {
    check::finite_vec("sun_position", sun_position)?;
    let d = check::unit("sun_position", &(sun_position - state.r_m))?;
    Ok(Tnh::from_state(state)?.vector_from_inertial(&d))
}

/// t,n,h components of the inertial unit direction `sun_direction` (from the Earth, or the
/// spacecraft: the same for a Sun at infinity).
///
/// # Errors
/// As [`Tnh::from_state`]; [`crate::SailError::InvalidArgument`] naming `sun_direction` if it is zero
/// or not finite.
pub fn sun_tnh_from_direction(state: &OrbitState, sun_direction: &Vec3) -> Result<Vec3> {
    let d = check::unit("sun_direction", sun_direction)?;
    Ok(Tnh::from_state(state)?.vector_from_inertial(&d))
}

/// The velocity relative to an atmosphere co-rotating with the Earth at `omega` (rad/s about
/// the inertial z axis): v − ω ẑ × r, inertial components. The paper uses v itself (`omega` = 0).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `r` or `v` (see [`check::position`],
/// [`check::velocity`]) or `omega` (see [`check::angular_rate`]).
pub fn relative_velocity(state: &OrbitState, omega: f64) -> Result<Vec3> {
    check::position("r", &state.r_m)?;
    check::velocity("v", &state.v_m_s)?;
    check::angular_rate("omega", omega)?;
    Ok(relative_velocity_checked(state, omega))
}

/// [`relative_velocity`] of a state and a rate already checked (a force model's own rate,
/// checked when it was set, and a state its frame was just built from): the same arithmetic
/// without the checks, for a right-hand side evaluated at every stage.
pub(crate) fn relative_velocity_checked(state: &OrbitState, omega: f64) -> Vec3 {
    state.v_m_s - Vec3::new(0.0, 0.0, omega).cross(&state.r_m)
}
