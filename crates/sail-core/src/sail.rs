//! A sail: one or more parts, each a set of tensors with its optics, and a pressure model.
//! Force (eq 10), moment (eq 17), moment about any point (eq 24), centre-of-pressure line
//! (eq 26), the validity check and the exact facet-sum fallback.

use crate::check;
use crate::error::{Result, SailError};
pub use crate::evaluation::ForceMoment;
use crate::evaluation::{facet_sum, tensor_force_moment};
use crate::math::Vec3;
use crate::optics::Optics;
use crate::pressure::SolarPressure;
use crate::surface::NormalBound;
use crate::tensors::SailTensors;

/// Tensors with the optics of the film they describe (one optics group).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SailPart {
    /// The tensors.
    pub tensors: SailTensors,
    /// The optics inside the integrals of these tensors.
    pub optics: Optics,
}

/// What to do when the tensor model is not valid for a Sun direction (a facet is back-lit).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Validity {
    /// Return [`SailError::NotLit`] (the default).
    #[default]
    Error,
    /// Sum facet by facet instead (eqs 1–2 and 13 per facet; a back-lit facet is lit on its
    /// back side: its normal flipped and its front and back optics swapped). Exact for meshes
    /// and flat plates; a quadrature rule for curved closed forms. Errors with
    /// [`SailError::NoFacets`] if a part keeps no facets.
    FacetSum,
    /// Evaluate the tensor model without checking (the paper's formulas as they are).
    Unchecked,
}

/// A sail made of parts sharing one body frame and one moment reference point.
///
/// Serialized as its parts and pressure model; deserialized through [`Sail::from_parts`]
/// ([`crate::state`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Sail {
    parts: Vec<SailPart>,
    pressure: SolarPressure,
    /// One cone containing the normals of every region of every part (the one-dot test).
    #[serde(skip_serializing)]
    bound: NormalBound,
}

/// The merged bound of every region of every part.
fn bound_of(parts: &[SailPart]) -> NormalBound {
    NormalBound::merged(parts.iter().flat_map(|p| p.tensors.region_bounds()))
}

impl Sail {
    /// A one-part sail with the point-source pressure model (4.56e-6 N/m² at 1 AU).
    ///
    /// # Errors
    /// The optics' validation error.
    pub fn new(tensors: SailTensors, optics: Optics) -> Result<Self> {
        Sail::from_parts(vec![SailPart { tensors, optics }], SolarPressure::default())
    }

    /// A sail of several parts (optics groups). All parts are moved to the first part's
    /// reference point.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `parts` if there are none; optics validation errors.
    pub fn from_parts(parts: Vec<SailPart>, pressure: SolarPressure) -> Result<Self> {
        let first = parts
            .first()
            .ok_or_else(|| SailError::invalid("parts", "at least one part", 0))?;
        let r0 = first.tensors.reference_point;
        let parts = parts
            .into_iter()
            .map(|p| {
                p.optics.validate()?;
                // a part already about r0 is kept as it is (bit for bit, signs of zeros too)
                let tensors = if p.tensors.reference_point == r0 {
                    p.tensors
                } else {
                    p.tensors.about(&r0)?
                };
                Ok(SailPart {
                    tensors,
                    optics: p.optics,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Sail {
            bound: bound_of(&parts),
            parts,
            pressure,
        })
    }

    /// The same sail with another pressure model.
    pub fn with_pressure(mut self, pressure: SolarPressure) -> Self {
        self.pressure = pressure;
        self
    }

    /// The parts.
    pub fn parts(&self) -> &[SailPart] {
        &self.parts
    }

    /// The pressure model.
    pub fn pressure(&self) -> SolarPressure {
        self.pressure
    }

    /// A cone containing the normals of every part: where it proves r̂ lit, the tensor model
    /// is valid (see [`NormalBound`]).
    pub fn normal_bound(&self) -> NormalBound {
        self.bound
    }

    /// The moment reference point shared by all parts, body frame, m.
    pub fn reference_point(&self) -> Vec3 {
        self.parts[0].tensors.reference_point
    }

    /// Force (eq 10) and moment (eq 17) for the unit Sun-to-sail direction `r_hat` (body frame;
    /// it is normalised if not unit) at `distance_m` from the Sun, with the validity policy.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] for a zero or non-finite `r_hat` or a bad distance;
    /// [`SailError::NotLit`] under [`Validity::Error`] when a facet is back-lit;
    /// [`SailError::NoFacets`] under [`Validity::FacetSum`] when a part keeps no facets.
    pub fn evaluate(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        validity: Validity,
    ) -> Result<ForceMoment> {
        let r = check::unit("r_hat", r_hat)?;
        let p = self.pressure.pressure(distance_m)?;
        // r is normalised once; only where the merged cone does not decide is the exact count
        // made, as `ensure_lit` always made it (from r, normalised again by each part)
        if validity == Validity::Error && !self.bound.proves_lit(&r) {
            self.ensure_lit(&r)?;
        }
        let mut out = ForceMoment {
            force: Vec3::zeros(),
            moment: Vec3::zeros(),
        };
        for (idx, part) in self.parts.iter().enumerate() {
            let t = &part.tensors;
            let fm = match validity {
                Validity::Unchecked => tensor_force_moment(t, &part.optics, &r),
                Validity::Error => tensor_force_moment(t, &part.optics, &r),
                Validity::FacetSum => {
                    if t.back_lit_count(&r)? == 0 {
                        tensor_force_moment(t, &part.optics, &r)
                    } else {
                        if !t.has_facets() {
                            return Err(SailError::NoFacets { part: idx });
                        }
                        let mut acc = ForceMoment {
                            force: Vec3::zeros(),
                            moment: Vec3::zeros(),
                        };
                        for f in t.regions().iter().filter_map(|g| g.facets.as_ref()) {
                            let fm = facet_sum(f, &part.optics, &r, &t.reference_point);
                            acc.force += fm.force;
                            acc.moment += fm.moment;
                        }
                        acc
                    }
                }
            };
            out.force += fm.force;
            out.moment += fm.moment;
        }
        out.force *= p;
        out.moment *= p;
        Ok(out)
    }

    /// [`Sail::evaluate`] for a batch of Sun directions at one distance.
    ///
    /// # Errors
    /// As [`Sail::evaluate`]; an argument error names the row, e.g. `r_hat[3]`.
    pub fn evaluate_many(
        &self,
        r_hats: &[Vec3],
        distance_m: f64,
        validity: Validity,
    ) -> Result<Vec<ForceMoment>> {
        r_hats
            .iter()
            .enumerate()
            .map(|(i, r)| {
                self.evaluate(r, distance_m, validity).map_err(|e| {
                    e.renamed(|name| {
                        if name == "r_hat" {
                            format!("r_hat[{i}]")
                        } else {
                            name
                        }
                    })
                })
            })
            .collect()
    }

    /// Back-lit facets (or normal samples) of every part for the Sun direction `r_hat`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] for a zero or non-finite `r_hat`.
    pub fn back_lit_count(&self, r_hat: &Vec3) -> Result<usize> {
        // the same normalisation (and error) as each part's
        let r = check::unit("r_hat", r_hat)?;
        if self.bound.proves_lit(&r) {
            return Ok(0);
        }
        Ok(self
            .parts
            .iter()
            .map(|p| p.tensors.back_lit_count_unit(&r))
            .sum())
    }

    /// `Ok(())` when the tensor model is valid for `r_hat`, else [`SailError::NotLit`] with
    /// the back-lit count over all parts.
    ///
    /// # Errors
    /// [`SailError::NotLit`]; [`SailError::InvalidArgument`] for a bad `r_hat`.
    pub fn ensure_lit(&self, r_hat: &Vec3) -> Result<()> {
        let back = self.back_lit_count(r_hat)?;
        if back > 0 {
            let r = check::unit("r_hat", r_hat)?;
            return Err(SailError::NotLit {
                r_hat: [r.x, r.y, r.z],
                back_lit: back,
            });
        }
        Ok(())
    }

    /// Force, N, body frame (eq 10), checked for validity ([`Validity::Error`]).
    ///
    /// # Errors
    /// As [`Sail::evaluate`].
    pub fn force(&self, r_hat: &Vec3, distance_m: f64) -> Result<Vec3> {
        Ok(self.evaluate(r_hat, distance_m, Validity::Error)?.force)
    }

    /// Moment about [`Sail::reference_point`], N·m (eq 17), checked for validity.
    ///
    /// # Errors
    /// As [`Sail::evaluate`].
    pub fn moment(&self, r_hat: &Vec3, distance_m: f64) -> Result<Vec3> {
        Ok(self.evaluate(r_hat, distance_m, Validity::Error)?.moment)
    }

    /// Moment about `point` (body frame): M_R = M − (R − R₀) × F (eq 24).
    ///
    /// # Errors
    /// As [`Sail::evaluate`]; [`SailError::InvalidArgument`] for a non-finite `point`.
    pub fn moment_about(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        point: &Vec3,
        validity: Validity,
    ) -> Result<Vec3> {
        check::finite_vec("point", point)?;
        let fm = self.evaluate(r_hat, distance_m, validity)?;
        Ok(fm.moment - (point - self.reference_point()).cross(&fm.force))
    }

    /// The centre-of-pressure line (eq 26): the point `F × M / F²` (relative to the reference
    /// point, returned in body coordinates) and the unit direction F̂. This is the central axis
    /// of the force–moment wrench: about any point on it the moment is the pitch F(F·M)/F²,
    /// which vanishes when F·M = 0 (always for a flat sail; not in general for a billowed one,
    /// so eq 25's "R_p × F = 0" defines the line only up to that pitch).
    ///
    /// # Errors
    /// As [`Sail::evaluate`]; [`SailError::InvalidArgument`] naming `r_hat` when the force is
    /// zero (edge-on to every facet), where no centre of pressure exists.
    pub fn centre_of_pressure_line(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        validity: Validity,
    ) -> Result<(Vec3, Vec3)> {
        let fm = self.evaluate(r_hat, distance_m, validity)?;
        let f2 = fm.force.norm_squared();
        if f2.is_nan() || f2 <= 0.0 {
            return Err(SailError::invalid(
                "r_hat",
                "a direction with non-zero force",
                [r_hat.x, r_hat.y, r_hat.z],
            ));
        }
        Ok((
            self.reference_point() + fm.force.cross(&fm.moment) / f2,
            fm.force / f2.sqrt(),
        ))
    }
}

impl Sail {
    /// The same sail with every part's moment tensors replaced by the reduced 9-constant model
    /// of eq 33 (see [`SailTensors::reduced`]); compare its moments with this sail's to see the
    /// reduction's error, or read the fit residuals from [`SailTensors::centres_of_pressure`].
    ///
    /// # Errors
    /// [`SailError::Numerical`] if a centre-of-pressure fit fails.
    pub fn reduced(&self) -> Result<Sail> {
        let parts = self
            .parts
            .iter()
            .map(|p| {
                Ok(SailPart {
                    tensors: p.tensors.reduced(&p.tensors.centres_of_pressure()?),
                    optics: p.optics,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        // the reduced moments keep every region, so the bound is unchanged
        Ok(Sail {
            parts,
            pressure: self.pressure,
            bound: self.bound,
        })
    }
}
