//! Solar radiation pressure as a function of distance: point source and finite solar disk
//! (paper 000, eq 3).

use crate::check;
use crate::error::{Result, SailError};

/// The astronomical unit in metres (IAU 2012 Resolution B2, exact).
pub const AU_M: f64 = 1.495_978_707e11;
/// Nominal solar radius in metres (IAU 2015 Resolution B3).
pub const R_SUN_M: f64 = 6.957e8;
/// Solar radiation pressure on a perfectly absorbing surface at 1 AU, N/m²
/// (McInnes 1999, *Solar Sailing*, §2.3; the value used by both papers).
pub const P_1AU_N_M2: f64 = 4.56e-6;

/// How the pressure varies with distance from the Sun. Both models return `p_1au_n_m2` at
/// exactly 1 AU; they differ in shape (the finite disk matters only near the Sun).
///
/// Serialized as `{"kind": "point_source" | "finite_disk", "p_1au_n_m2": …}`; deserialized
/// through the constructors' checks ([`crate::state`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SolarPressure {
    /// P(r) = P₁ (AU/r)².
    PointSource {
        /// Pressure at 1 AU, N/m².
        p_1au_n_m2: f64,
    },
    /// Eq 3, P(r) = (2π I₀ / 3c){1 − [1 − (R_s/r)²]^{3/2}}, with I₀ fixed so that P(1 AU) = P₁.
    FiniteDisk {
        /// Pressure at 1 AU, N/m².
        p_1au_n_m2: f64,
    },
}

impl Default for SolarPressure {
    fn default() -> Self {
        SolarPressure::PointSource {
            p_1au_n_m2: P_1AU_N_M2,
        }
    }
}

/// g(r) = 1 − (1 − x)^{3/2} with x = (R_s/r)², computed without cancellation.
fn disk_shape(r_m: f64) -> f64 {
    let x = (R_SUN_M / r_m).powi(2);
    -(1.5 * (-x).ln_1p()).exp_m1()
}

impl SolarPressure {
    /// Point-source model with the given pressure at 1 AU.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `p_1au_n_m2` is not finite and positive.
    pub fn point_source(p_1au_n_m2: f64) -> Result<Self> {
        check_p(p_1au_n_m2)?;
        Ok(SolarPressure::PointSource { p_1au_n_m2 })
    }

    /// Finite-disk model (eq 3) normalised to the given pressure at 1 AU.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `p_1au_n_m2` is not finite and positive.
    pub fn finite_disk(p_1au_n_m2: f64) -> Result<Self> {
        check_p(p_1au_n_m2)?;
        Ok(SolarPressure::FiniteDisk { p_1au_n_m2 })
    }

    /// Pressure at 1 AU, N/m².
    pub fn p_1au_n_m2(&self) -> f64 {
        match *self {
            SolarPressure::PointSource { p_1au_n_m2 }
            | SolarPressure::FiniteDisk { p_1au_n_m2 } => p_1au_n_m2,
        }
    }

    /// Pressure P(r) in N/m² at `distance_m` from the centre of the Sun.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `distance_m` if it is not finite or not above the
    /// solar radius.
    ///
    /// # Examples
    /// ```
    /// use sail_core::{SolarPressure, AU_M};
    /// let p = SolarPressure::finite_disk(4.56e-6)?;
    /// assert!((p.pressure(AU_M)? - 4.56e-6).abs() < 1e-20);
    /// assert!(p.pressure(1.0).is_err()); // inside the Sun
    /// # Ok::<(), sail_core::SailError>(())
    /// ```
    pub fn pressure(&self, distance_m: f64) -> Result<f64> {
        check_r(distance_m)?;
        Ok(match *self {
            SolarPressure::PointSource { p_1au_n_m2 } => p_1au_n_m2 * (AU_M / distance_m).powi(2),
            SolarPressure::FiniteDisk { p_1au_n_m2 } => {
                p_1au_n_m2 * disk_shape(distance_m) / disk_shape(AU_M)
            }
        })
    }

    /// dP/dr in N/m³ (eq 84 for the disk: dP/dr = −(2π I₀ R_s²/(c r³))·√(1 − R_s²/r²)).
    ///
    /// # Errors
    /// As [`SolarPressure::pressure`].
    pub fn derivative(&self, distance_m: f64) -> Result<f64> {
        check_r(distance_m)?;
        Ok(match *self {
            SolarPressure::PointSource { p_1au_n_m2 } => {
                -2.0 * p_1au_n_m2 * AU_M * AU_M / distance_m.powi(3)
            }
            SolarPressure::FiniteDisk { p_1au_n_m2 } => {
                let x = (R_SUN_M / distance_m).powi(2);
                // g'(r) = -3 (R_s²/r³) √(1 − x)
                let dg = -3.0 * R_SUN_M * R_SUN_M / distance_m.powi(3) * (1.0 - x).sqrt();
                p_1au_n_m2 * dg / disk_shape(AU_M)
            }
        })
    }
}

/// The largest pressure at 1 AU accepted, N/m² (about 2 × 10⁵ times the Sun's).
pub const MAX_P_1AU_N_M2: f64 = 1.0;

fn check_p(p: f64) -> Result<f64> {
    check::positive("p_1au_n_m2", p, "N/m²")?;
    check::in_range("p_1au_n_m2", p, 0.0, MAX_P_1AU_N_M2)
}

fn check_r(r: f64) -> Result<()> {
    let far = crate::check::DISTANCE_RANGE_M.1;
    if r.is_finite() && r > R_SUN_M && r <= far {
        Ok(())
    } else {
        Err(SailError::invalid(
            "distance_m",
            format!("a distance in (R_sun = {R_SUN_M} m, {far:e} m]"),
            r,
        ))
    }
}

impl SolarPressure {
    /// P(r) in any scalar type (for dual-number derivatives); `r_m` must already be valid
    /// (finite, above the solar radius) — use [`SolarPressure::pressure`] for checked input.
    pub fn pressure_generic<T: crate::math::Scalar>(&self, r_m: T) -> T {
        match *self {
            SolarPressure::PointSource { p_1au_n_m2 } => (r_m / AU_M).powi(-2) * p_1au_n_m2,
            SolarPressure::FiniteDisk { p_1au_n_m2 } => {
                let x = (r_m / R_SUN_M).powi(-2);
                -((-x).ln_1p() * 1.5).exp_m1() * (p_1au_n_m2 / disk_shape(AU_M))
            }
        }
    }
}
