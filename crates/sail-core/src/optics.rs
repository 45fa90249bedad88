//! Optical properties of the sail film and the coefficients a1, a2, a3 (paper 000, eqs 1–2).

use crate::error::{Result, SailError};

/// Optical properties of one side-pair of a sail film (McInnes' non-ideal model).
///
/// `rho` is the reflectivity ρ, `s` the specular fraction, `b_front`/`b_back` the Lambertian
/// coefficients B_f/B_b and `eps_front`/`eps_back` the emissivities ε_f/ε_b of the front
/// (sun-facing) and back surfaces.
/// Serialized as its six fields; deserialized through [`Optics::new`]'s checks
/// ([`crate::state`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Optics {
    /// Reflectivity ρ, 0 ≤ ρ ≤ 1.
    pub rho: f64,
    /// Fraction of specular reflection s, 0 ≤ s ≤ 1.
    pub s: f64,
    /// Lambertian coefficient of the front surface B_f ≥ 0.
    pub b_front: f64,
    /// Lambertian coefficient of the back surface B_b ≥ 0.
    pub b_back: f64,
    /// Emissivity of the front surface ε_f ≥ 0.
    pub eps_front: f64,
    /// Emissivity of the back surface ε_b ≥ 0 (ε_f + ε_b > 0).
    pub eps_back: f64,
}

impl Optics {
    /// Builds and validates optical properties.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the field when a value is not finite, ρ or s is
    /// outside [0, 1], a B or ε is outside [0, 1], or ε_f + ε_b = 0.
    ///
    /// # Examples
    /// ```
    /// use sail_core::Optics;
    /// let o = Optics::new(0.9, 1.0, 0.8, 0.5, 0.05, 0.3)?;
    /// assert!((o.a1() - 1.9).abs() < 1e-15 && (o.a3() - 0.1).abs() < 1e-15);
    /// let err = Optics::new(1.2, 1.0, 0.8, 0.5, 0.05, 0.3).unwrap_err();
    /// assert!(err.to_string().contains("rho"));
    /// # Ok::<(), sail_core::SailError>(())
    /// ```
    pub fn new(
        rho: f64,
        s: f64,
        b_front: f64,
        b_back: f64,
        eps_front: f64,
        eps_back: f64,
    ) -> Result<Self> {
        let o = Optics {
            rho,
            s,
            b_front,
            b_back,
            eps_front,
            eps_back,
        };
        o.validate()?;
        Ok(o)
    }

    /// The ideal sail: ρ = s = 1 (a1 = 2, a2 = 0, a3 = 0). B and ε are set to the values of
    /// the paper's study (0.8, 0.5, 0.05, 0.3); they do not enter the force when ρ = 1.
    pub fn ideal() -> Self {
        Optics {
            rho: 1.0,
            s: 1.0,
            b_front: 0.8,
            b_back: 0.5,
            eps_front: 0.05,
            eps_back: 0.3,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    /// As [`Optics::new`].
    pub fn validate(&self) -> Result<()> {
        let unit = [("rho", self.rho), ("s", self.s)];
        for (name, v) in unit {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(SailError::invalid(name, "a finite number in [0, 1]", v));
            }
        }
        // B is 2/3 for a Lambertian surface and between 0 and 1 for real films; emissivities
        // are fractions of black-body emission
        let fractions = [
            ("b_front", self.b_front),
            ("b_back", self.b_back),
            ("eps_front", self.eps_front),
            ("eps_back", self.eps_back),
        ];
        for (name, v) in fractions {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(SailError::invalid(name, "a finite number in [0, 1]", v));
            }
        }
        if self.eps_front + self.eps_back <= 0.0 {
            return Err(SailError::invalid(
                "eps_front, eps_back",
                "a positive sum of emissivities",
                self.eps_front + self.eps_back,
            ));
        }
        Ok(())
    }

    /// a1 = 1 + ρs (eq 1).
    pub fn a1(&self) -> f64 {
        1.0 + self.rho * self.s
    }

    /// a2 = B_f(1 − s)ρ + (1 − ρ)(ε_f B_f − ε_b B_b)/(ε_f + ε_b) (eq 1).
    pub fn a2(&self) -> f64 {
        self.b_front * (1.0 - self.s) * self.rho
            + (1.0 - self.rho) * (self.eps_front * self.b_front - self.eps_back * self.b_back)
                / (self.eps_front + self.eps_back)
    }

    /// a3 = 1 − ρs (eq 2).
    pub fn a3(&self) -> f64 {
        1.0 - self.rho * self.s
    }

    /// The coefficient of the rank-3 term, 2ρs = a1 − a3.
    pub fn two_rho_s(&self) -> f64 {
        2.0 * self.rho * self.s
    }

    /// The same film seen from its back: front and back Lambertian coefficients and
    /// emissivities swapped. Used for facets lit from behind in the exact facet sum.
    pub fn flipped(&self) -> Self {
        Optics {
            b_front: self.b_back,
            b_back: self.b_front,
            eps_front: self.eps_back,
            eps_back: self.eps_front,
            ..*self
        }
    }
}
