//! Orbital dynamics as a sum of force models: r̈ = Σ a_k(t, r, v). Gravity of a point mass here;
//! the sail's force under a steering law, the atmosphere, J2 and whatever else implements
//! [`ForceModel`] live in [`crate::mission`].
//!
//! The state is inertial position and velocity relative to the central body, in SI units,
//! laid out `[x, y, z, vx, vy, vz]` for the integrator.

use super::integrator::{with_context, OdeSystem};
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use crate::orbit::OrbitState;
use std::sync::Arc;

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

/// Point-mass gravity of the central body: a = −μ r / |r|³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMassGravity {
    mu_m3_s2: f64,
}

impl PointMassGravity {
    /// Gravity of a body with gravitational parameter `mu_m3_s2`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2` unless finite and positive.
    pub fn new(mu_m3_s2: f64) -> Result<Self> {
        Ok(PointMassGravity {
            mu_m3_s2: check::mu(mu_m3_s2)?,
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
