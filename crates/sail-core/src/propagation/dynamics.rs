//! Orbital dynamics as a sum of force models: r̈ = Σ a_k(t, r, v). Gravity of a point mass, the
//! sail's radiation force under a steering law, and whatever else (atmosphere, J2, third
//! bodies) implements [`ForceModel`].
//!
//! The state is inertial position and velocity relative to the central body, in SI units,
//! laid out `[x, y, z, vx, vy, vz]` for the integrator.

use super::integrator::{with_context, OdeSystem};
use crate::error::{Result, SailError};
use crate::sail::{Sail, Validity};
use crate::steering::{LawContext, SteeringLaw};
use crate::Vec3;
use std::sync::Arc;

/// Position and velocity relative to the central body (inertial frame).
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

    /// Checks that every component is finite and r ≠ 0.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `name`.
    pub fn validate(&self, name: &str) -> Result<()> {
        let a = self.to_array();
        if a.iter().all(|x| x.is_finite()) && self.r_m.norm() > 0.0 {
            Ok(())
        } else {
            Err(SailError::invalid(
                name,
                "a finite state [r, v] with r ≠ 0",
                a,
            ))
        }
    }
}

/// A perturbing (or main) acceleration, summed with the others by [`Dynamics`].
pub trait ForceModel: Send + Sync {
    /// Acceleration in m/s² (inertial frame) at time `t_s` (since the start of the run).
    ///
    /// # Errors
    /// Whatever makes the model undefined at this state (named in the error); the run ends
    /// with it.
    fn acceleration(&self, t_s: f64, state: &OrbitState) -> Result<Vec3>;

    /// A short name for reports and errors.
    fn name(&self) -> &str;
}

/// Checks a gravitational parameter.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `mu_m3_s2` unless finite and positive.
pub fn check_mu(mu_m3_s2: f64) -> Result<f64> {
    if mu_m3_s2.is_finite() && mu_m3_s2 > 0.0 {
        Ok(mu_m3_s2)
    } else {
        Err(SailError::invalid(
            "mu_m3_s2",
            "a finite gravitational parameter > 0 m³/s²",
            mu_m3_s2,
        ))
    }
}

/// Point-mass gravity of the central body: a = −μ r / |r|³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMassGravity {
    mu_m3_s2: f64,
}

impl PointMassGravity {
    /// Gravity of a body with gravitational parameter `mu_m3_s2`.
    ///
    /// # Errors
    /// As [`check_mu`].
    pub fn new(mu_m3_s2: f64) -> Result<Self> {
        Ok(PointMassGravity {
            mu_m3_s2: check_mu(mu_m3_s2)?,
        })
    }

    /// μ, m³/s².
    pub fn mu_m3_s2(&self) -> f64 {
        self.mu_m3_s2
    }
}

impl ForceModel for PointMassGravity {
    /// −μ r / |r|³.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `state.r` when r is zero or not finite.
    fn acceleration(&self, _t_s: f64, state: &OrbitState) -> Result<Vec3> {
        let r = state.r_m.norm();
        if !(r.is_finite() && r > 0.0) {
            return Err(SailError::invalid(
                "state.r",
                "a finite, non-zero position",
                [state.r_m.x, state.r_m.y, state.r_m.z],
            ));
        }
        Ok(-self.mu_m3_s2 / (r * r * r) * state.r_m)
    }

    fn name(&self) -> &str {
        "point_mass_gravity"
    }
}

/// Where the Sun is, relative to the central body, as a function of time.
pub trait SunEphemeris: Send + Sync {
    /// Position of the Sun relative to the central body, m, inertial frame.
    ///
    /// # Errors
    /// Whatever the ephemeris cannot give at `t_s`.
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3>;
}

/// The Sun is the central body (heliocentric runs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SunAtOrigin;

impl SunEphemeris for SunAtOrigin {
    fn sun_position_m(&self, _t_s: f64) -> Result<Vec3> {
        Ok(Vec3::zeros())
    }
}

/// Largest departure of RᵀR from the identity accepted from a steering law.
const ROTATION_TOLERANCE: f64 = 1e-9;

/// The sail's radiation-pressure acceleration with its attitude set by a steering law.
///
/// At each evaluation: the law gives the body→inertial rotation R for a [`LawContext`];
/// r̂_body = Rᵀ·(unit Sun→sail); F_body = sail.evaluate(r̂_body, distance, validity).force;
/// a = R·F_body / mass.
#[derive(Clone)]
pub struct SailForce {
    sail: Sail,
    law: Arc<dyn SteeringLaw>,
    mass_kg: f64,
    mu_m3_s2: f64,
    validity: Validity,
    sun: Arc<dyn SunEphemeris>,
    name: String,
}

impl std::fmt::Debug for SailForce {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SailForce")
            .field("law", &self.law.name())
            .field("mass_kg", &self.mass_kg)
            .field("mu_m3_s2", &self.mu_m3_s2)
            .field("validity", &self.validity)
            .finish_non_exhaustive()
    }
}

impl SailForce {
    /// The force of `sail` (mass `mass_kg`) pointed by `law`, about a central body of
    /// gravitational parameter `mu_m3_s2` (passed to the law), with the Sun at the central
    /// body ([`SunAtOrigin`]) and [`Validity::Error`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mass_kg` unless finite and positive, or
    /// `mu_m3_s2` (as [`check_mu`]).
    pub fn new(sail: Sail, law: Arc<dyn SteeringLaw>, mass_kg: f64, mu_m3_s2: f64) -> Result<Self> {
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return Err(SailError::invalid(
                "mass_kg",
                "a finite mass > 0 kg",
                mass_kg,
            ));
        }
        let name = format!("sail ({})", law.name());
        Ok(SailForce {
            sail,
            law,
            mass_kg,
            mu_m3_s2: check_mu(mu_m3_s2)?,
            validity: Validity::Error,
            sun: Arc::new(SunAtOrigin),
            name,
        })
    }

    /// The same force with another validity policy for the tensor model.
    pub fn with_validity(mut self, validity: Validity) -> Self {
        self.validity = validity;
        self
    }

    /// The same force with another Sun ephemeris (planet-centred runs).
    pub fn with_sun(mut self, sun: Arc<dyn SunEphemeris>) -> Self {
        self.sun = sun;
        self
    }

    /// The steering law.
    pub fn law(&self) -> &dyn SteeringLaw {
        self.law.as_ref()
    }

    /// The mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    /// The context the law sees at this state.
    ///
    /// # Errors
    /// The ephemeris' error; [`SailError::InvalidArgument`] naming `sun-to-sail vector` when
    /// the sail is at the Sun.
    pub fn context(&self, t_s: f64, state: &OrbitState) -> Result<LawContext> {
        let d = state.r_m - self.sun.sun_position_m(t_s)?;
        let sun_to_sail = crate::unit("sun-to-sail vector", &d)?;
        Ok(LawContext {
            t_s,
            r_m: state.r_m,
            v_m_s: state.v_m_s,
            sun_to_sail,
            sun_distance_m: d.norm(),
            mu_m3_s2: self.mu_m3_s2,
        })
    }

    /// The body→inertial rotation the law gives here, checked to be a rotation.
    ///
    /// # Errors
    /// The law's error; [`SailError::Numerical`] naming the law if its matrix is not finite
    /// or not orthonormal with determinant +1 (to 1e-9).
    pub fn attitude(&self, ctx: &LawContext) -> Result<crate::Mat3> {
        let r = self.law.body_to_inertial(ctx)?;
        let dev = (r.transpose() * r - crate::Mat3::identity()).abs().max();
        if !(dev <= ROTATION_TOLERANCE && (r.determinant() - 1.0).abs() <= ROTATION_TOLERANCE) {
            return Err(SailError::Numerical {
                what: format!(
                    "steering law `{}`: body_to_inertial is not a rotation (|RᵀR − I| = {dev:e}, \
                     det = {:e})",
                    self.law.name(),
                    r.determinant()
                ),
            });
        }
        Ok(r)
    }
}

impl ForceModel for SailForce {
    /// R·F_body / m with R from the law and F_body from [`Sail::evaluate`].
    ///
    /// # Errors
    /// As [`SailForce::context`] and [`SailForce::attitude`]; the sail's errors:
    /// [`SailError::NotLit`] when the attitude back-lights a facet under [`Validity::Error`],
    /// [`SailError::InvalidArgument`] naming `distance_m` inside the Sun.
    fn acceleration(&self, t_s: f64, state: &OrbitState) -> Result<Vec3> {
        let ctx = self.context(t_s, state)?;
        let r = self.attitude(&ctx)?;
        let r_body = r.transpose() * ctx.sun_to_sail;
        let f = self
            .sail
            .evaluate(&r_body, ctx.sun_distance_m, self.validity)?
            .force;
        Ok(r * f / self.mass_kg)
    }

    fn name(&self) -> &str {
        &self.name
    }
}

/// r̈ = Σ of the force models' accelerations; an [`OdeSystem`] of dimension 6.
#[derive(Default, Clone)]
pub struct Dynamics {
    models: Vec<Arc<dyn ForceModel>>,
}

impl std::fmt::Debug for Dynamics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries(self.models.iter().map(|m| m.name()))
            .finish()
    }
}

impl Dynamics {
    /// No force at all (straight-line motion) until models are added.
    pub fn new() -> Self {
        Dynamics::default()
    }

    /// The same dynamics with `model` added.
    pub fn with(mut self, model: impl ForceModel + 'static) -> Self {
        self.models.push(Arc::new(model));
        self
    }

    /// Adds a shared model.
    pub fn push(&mut self, model: Arc<dyn ForceModel>) {
        self.models.push(model);
    }

    /// The models, in order.
    pub fn models(&self) -> &[Arc<dyn ForceModel>] {
        &self.models
    }

    /// The total acceleration.
    ///
    /// # Errors
    /// The first failing model's error, with the model's name added to argument names;
    /// [`SailError::Numerical`] naming a model whose acceleration is not finite.
    pub fn acceleration(&self, t_s: f64, state: &OrbitState) -> Result<Vec3> {
        let mut a = Vec3::zeros();
        for m in &self.models {
            let am = m
                .acceleration(t_s, state)
                .map_err(|e| with_context(e, &format!("in force model \"{}\"", m.name())))?;
            if !am.iter().all(|x| x.is_finite()) {
                return Err(SailError::Numerical {
                    what: format!(
                        "force model `{}`: non-finite acceleration {:?}",
                        m.name(),
                        [am.x, am.y, am.z]
                    ),
                });
            }
            a += am;
        }
        Ok(a)
    }
}

impl OdeSystem for Dynamics {
    fn dim(&self) -> usize {
        6
    }

    /// [v, Σ a] for the state [r, v].
    ///
    /// # Errors
    /// As [`Dynamics::acceleration`].
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<()> {
        let s = OrbitState::from_slice(y)?;
        let a = self.acceleration(t, &s)?;
        dydt[..3].copy_from_slice(&y[3..6]);
        dydt[3] = a.x;
        dydt[4] = a.y;
        dydt[5] = a.z;
        Ok(())
    }
}
