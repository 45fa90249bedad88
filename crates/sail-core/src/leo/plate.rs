//! The paper's spacecraft: a flat plate under SRP (eqs 11–14) and free-molecular flow
//! (eqs 4–10), accelerations in t,n,h.

use super::aero::FreeMolecular;
use crate::check::{self, finite_vec};
use crate::error::Result;
use crate::Vec3;

/// A flat plate with characteristic acceleration `a0` (eq 13), area-to-mass ratio and
/// gas–surface parameters. `a0` and `area_to_mass` are independent inputs, as in the paper
/// (which derives A/m from a0 with η = 0.85, P = 4.56e-6 N/m²; see
/// [`super::srp::area_to_mass_from_a0`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatPlate {
    /// Characteristic SRP acceleration a0 = 2ηPA/m, m/s² (≥ 0).
    pub a0: f64,
    /// Area-to-mass ratio A/m, m²/kg (> 0).
    pub area_to_mass: f64,
    /// The gas–surface parameters.
    pub gas: FreeMolecular,
}

/// The largest characteristic acceleration of a plate, m/s² (10⁴ times the paper's 0.1 mm/s²).
pub const MAX_A0_M_S2: f64 = 1.0;
/// The largest area-to-mass ratio of a plate, m²/kg (a film of 1 mg/m²).
pub const MAX_AREA_TO_MASS_M2_KG: f64 = 1e6;

impl FlatPlate {
    /// A validated plate.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `a0` (outside [0, [`MAX_A0_M_S2`]]),
    /// `area_to_mass` (outside (0, [`MAX_AREA_TO_MASS_M2_KG`]]) or a gas parameter (see
    /// [`FreeMolecular::new`]).
    pub fn new(a0: f64, area_to_mass: f64, gas: FreeMolecular) -> Result<Self> {
        check::in_range("a0", a0, 0.0, MAX_A0_M_S2)?;
        check::positive("area_to_mass", area_to_mass, "m²/kg")?;
        check::in_range("area_to_mass", area_to_mass, 0.0, MAX_AREA_TO_MASS_M2_KG)?;
        let gas = FreeMolecular::new(gas.sigma_n, gas.sigma_t, gas.vb_over_v)?;
        Ok(FlatPlate {
            a0,
            area_to_mass,
            gas,
        })
    }

    /// SRP acceleration (m/s²) for the plate normal `normal` and the spacecraft-to-Sun unit
    /// vector `sun`, both in t,n,h (eq 12 with the sun-facing side, see
    /// [`super::srp::flat_plate_srp`]).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `normal` or `sun` (zero, not finite).
    pub fn srp_acceleration(&self, normal: &Vec3, sun: &Vec3) -> Result<Vec3> {
        super::srp::flat_plate_srp(self.a0, normal, sun)
    }

    /// Aerodynamic acceleration (m/s², t,n,h) moving at `speed` (m/s) along t̂ through gas of
    /// `density` (kg/m³): ½ρv²(A/m)(c_L L̂ + c_D D̂) (eqs 4–10; the paper's flow along the
    /// orbital velocity).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `normal` (zero, not finite), `density` (not finite,
    /// < 0) or `speed` (not finite, < 0).
    pub fn aero_acceleration(&self, normal: &Vec3, density: f64, speed: f64) -> Result<Vec3> {
        check::speed("speed", speed)?;
        if speed == 0.0 {
            check_density(density)?;
            check::unit("normal", normal)?;
            return Ok(Vec3::zeros());
        }
        self.aero_acceleration_relative(normal, density, &Vec3::new(speed, 0.0, 0.0))
    }

    /// Aerodynamic acceleration (m/s²) for the velocity `velocity` relative to the atmosphere
    /// (m/s, same frame as `normal`; e.g. from [`crate::orbit::frames::relative_velocity`] for a
    /// co-rotating atmosphere): the flow direction is v̂ instead of t̂.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `normal` (zero, not finite), `density` (not finite,
    /// < 0) or `velocity` (not finite). A zero velocity gives zero.
    pub fn aero_acceleration_relative(
        &self,
        normal: &Vec3,
        density: f64,
        velocity: &Vec3,
    ) -> Result<Vec3> {
        check_density(density)?;
        let n = check::unit("normal", normal)?;
        finite_vec("velocity", velocity)?;
        let v = check::speed("velocity", velocity.norm())?;
        if v == 0.0 {
            return Ok(Vec3::zeros());
        }
        let t = velocity / v;
        let q = 0.5 * density * v * v * self.area_to_mass;
        Ok(q * self.gas.coefficient_vector(&n, &t))
    }

    /// The total non-gravitational acceleration of eq 2, a_aero + a_SRP (m/s², t,n,h).
    ///
    /// # Errors
    /// As [`FlatPlate::srp_acceleration`] and [`FlatPlate::aero_acceleration`].
    pub fn acceleration(
        &self,
        normal: &Vec3,
        sun: &Vec3,
        density: f64,
        speed: f64,
    ) -> Result<Vec3> {
        Ok(self.srp_acceleration(normal, sun)? + self.aero_acceleration(normal, density, speed)?)
    }
}

fn check_density(density: f64) -> Result<f64> {
    check::density("density", density)
}
