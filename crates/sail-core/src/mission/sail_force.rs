//! The tensor sail's radiation-pressure acceleration under a [`SteeringLaw`], as a
//! [`ForceModel`] for any central body.

use super::ephemeris::{SunAtOrigin, SunEphemeris};
use crate::check;
use crate::error::{Result, SailError};
use crate::math::{rotation_error, Mat3, Vec3};
use crate::orbit::OrbitState;
use crate::propagation::ForceModel;
use crate::sail::{Sail, Validity};
use crate::steering::{LawContext, SteeringLaw};
use std::sync::Arc;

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
    /// `mu_m3_s2` unless finite and positive.
    pub fn new(sail: Sail, law: Arc<dyn SteeringLaw>, mass_kg: f64, mu_m3_s2: f64) -> Result<Self> {
        check::mass("mass_kg", mass_kg)?;
        let name = format!("sail ({})", law.name());
        Ok(SailForce {
            sail,
            law,
            mass_kg,
            mu_m3_s2: check::mu(mu_m3_s2)?,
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
        let sun_to_sail = crate::check::unit("sun-to-sail vector", &d)?;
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
    pub fn attitude(&self, ctx: &LawContext) -> Result<Mat3> {
        let r = self.law.body_to_inertial(ctx)?;
        let dev = rotation_error(&r);
        if dev > check::ROTATION_TOLERANCE {
            return Err(SailError::Numerical {
                what: format!(
                    "steering law `{}`: body_to_inertial is not a rotation (departure {dev:e})",
                    self.law.name(),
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
