//! Hyperthermal free-molecular aerodynamics (paper 001 eqs 4–10) of a flat plate and, beyond
//! the paper, of any sail described by its tensors.
//!
//! Per element of area dA with unit normal n̂ moving at speed v along t̂ through gas of density
//! ρ, eqs 5, 7 and 9 sum to
//!
//! dF = −ρv² dA [σ_t |c| t̂ + (ε1 + ε2 |c|) c n̂],  c = t̂·n̂, ε1 = σ_n v_b/v, ε2 = 2 − σ_n − σ_t
//!
//! (drag −2(σ_t + ε1|c| + ε2c²)|c| t̂ plus lift 2(ε1 + ε2|c|) c (c t̂ − n̂), the ε1c² and ε2|c|c²
//! terms of the two cancelling along t̂). It is even in n̂ (eq 10). When every facet of a
//! surface meets the flow from the same side, |c| = s c with one sign s for all facets, and the
//! surface integral is exactly
//!
//! F = −ρv² [s σ_t (J1·t̂) t̂ + ε1 J2·t̂ + s ε2 J3:t̂t̂],
//! M = −ρv² [s σ_t (t̂·L) × t̂ + ε1 K2·t̂ + s ε2 K3:t̂t̂]
//!
//! (about the tensors' reference point; ∫(n̂·t̂) ϱ dA = t̂·L). Molecules arrive along −t̂ in the
//! sail frame, so the rule is the light rule of the crate with r̂ = −t̂ (s = +1) or r̂ = +t̂
//! (s = −1). Like the light model, this ignores self-shadowing of the flow.

use crate::check::{self, finite_vec, in_range};
use crate::error::{Result, SailError};
use crate::sail::{ForceMoment, Validity};
use crate::tensors::SailTensors;
use crate::Vec3;

/// The gas–surface parameters of eq 5: accommodation coefficients σ_n, σ_t and the thermal
/// ratio v_b/v (the paper: 0.8, 0.8, 0.05).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeMolecular {
    /// Normal momentum accommodation σ_n ∈ [0, 1].
    pub sigma_n: f64,
    /// Tangential momentum accommodation σ_t ∈ [0, 1].
    pub sigma_t: f64,
    /// Mean normal thermal speed of re-emitted particles over the flow speed, v_b/v ∈ [0, 1].
    pub vb_over_v: f64,
}

impl Default for FreeMolecular {
    /// The paper's values σ_n = σ_t = 0.8, v_b/v = 0.05.
    fn default() -> Self {
        FreeMolecular {
            sigma_n: 0.8,
            sigma_t: 0.8,
            vb_over_v: 0.05,
        }
    }
}

impl FreeMolecular {
    /// Validated parameters.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sigma_n`, `sigma_t` or `vb_over_v` when outside
    /// [0, 1] or not finite.
    pub fn new(sigma_n: f64, sigma_t: f64, vb_over_v: f64) -> Result<Self> {
        Ok(FreeMolecular {
            sigma_n: in_range("sigma_n", sigma_n, 0.0, 1.0)?,
            sigma_t: in_range("sigma_t", sigma_t, 0.0, 1.0)?,
            vb_over_v: in_range("vb_over_v", vb_over_v, 0.0, 1.0)?,
        })
    }

    /// ε1 = σ_n v_b/v.
    pub fn eps1(&self) -> f64 {
        self.sigma_n * self.vb_over_v
    }

    /// ε2 = 2 − σ_n − σ_t.
    pub fn eps2(&self) -> f64 {
        2.0 - self.sigma_n - self.sigma_t
    }

    /// Drag coefficient c_D (eq 5) at cos ζ = |t̂·N̂|.
    pub fn drag_coefficient(&self, cos_zeta: f64) -> f64 {
        let c = cos_zeta.abs();
        2.0 * (self.sigma_t + self.eps1() * c + self.eps2() * c * c) * c
    }

    /// Lift coefficient c_L (eq 5) at cos ζ = |t̂·N̂|: 2(ε1 + ε2 cos ζ)|sin ζ| cos ζ.
    pub fn lift_coefficient(&self, cos_zeta: f64) -> f64 {
        let c = cos_zeta.abs().min(1.0);
        2.0 * (self.eps1() + self.eps2() * c) * (1.0 - c * c).sqrt() * c
    }

    /// The dimensionless force per unit area and unit ½ρv², c_L L̂ + c_D D̂ (eqs 7 + 9), for a
    /// plate with unit normal `n` (either side) moving along the unit vector `t`:
    /// −2[σ_t|c| t̂ + (ε1 + ε2|c|) c n̂], c = t̂·n̂. Inputs must be unit vectors.
    pub fn coefficient_vector(&self, n: &Vec3, t: &Vec3) -> Vec3 {
        let c = t.dot(n);
        let ac = c.abs();
        -2.0 * (self.sigma_t * ac * t + (self.eps1() + self.eps2() * ac) * c * n)
    }

    /// Drag and lift vectors c_D D̂ and c_L L̂ separately (eqs 7 and 9; L̂ per eq 8), per unit
    /// ½ρv² and area, for unit `n` and `t`.
    pub fn drag_and_lift(&self, n: &Vec3, t: &Vec3) -> (Vec3, Vec3) {
        let c = t.dot(n);
        let ac = c.abs();
        let drag = -2.0 * (self.sigma_t + self.eps1() * ac + self.eps2() * c * c) * ac * t;
        let lift = 2.0 * (self.eps1() + self.eps2() * ac) * c * t.cross(&t.cross(n));
        (drag, lift)
    }
}

/// Free-molecular force and moment of a tensor sail (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensorAero {
    /// The gas–surface parameters.
    pub gas: FreeMolecular,
}

/// Checks density and relative velocity; returns (ρv², t̂).
fn flow(density: f64, velocity: &Vec3) -> Result<(f64, Vec3)> {
    check::density("density", density)?;
    finite_vec("velocity", velocity)?;
    let v = check::speed("velocity", velocity.norm())?;
    if v.is_nan() || v <= 0.0 {
        return Err(SailError::invalid(
            "velocity",
            "a non-zero relative velocity",
            [velocity.x, velocity.y, velocity.z],
        ));
    }
    Ok((density * v * v, velocity / v))
}

/// The side of a sail the free-molecular flow meets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlowSide {
    /// n̂·t̂ ≥ 0 on every facet: s = +1.
    Front,
    /// n̂·t̂ ≤ 0 on every facet: s = −1.
    Back,
    /// Facets on both sides; `minority` counts those (or the normal samples) on the smaller one.
    Both {
        /// Facets or normal samples met from the minority side.
        minority: usize,
    },
}

impl FlowSide {
    /// [`FlowSide::Front`] for `x` ≥ 0, else [`FlowSide::Back`].
    fn by_sign(x: f64) -> Self {
        if x >= 0.0 {
            FlowSide::Front
        } else {
            FlowSide::Back
        }
    }

    /// s = +1 for [`FlowSide::Front`], −1 otherwise (the majority's sign is the caller's to pick
    /// for [`FlowSide::Both`]).
    pub fn sign(self) -> f64 {
        match self {
            FlowSide::Front => 1.0,
            _ => -1.0,
        }
    }
}

impl TensorAero {
    /// A model with the given gas–surface parameters.
    pub fn new(gas: FreeMolecular) -> Self {
        TensorAero { gas }
    }

    /// Which side of the sail `t`, moving along `dir` (normalised here), the flow meets: s = +1
    /// when n̂·t̂ ≥ 0 on every facet, −1 when ≤ 0 on every facet, or both sides. Tensors without
    /// regions (assembled by hand) take s from the sign of J1·t̂.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `velocity` if `dir` is zero or not finite.
    pub fn flow_side(t: &SailTensors, dir: &Vec3) -> Result<FlowSide> {
        let d = check::unit("velocity", dir)?;
        if t.regions().is_empty() {
            return Ok(FlowSide::by_sign(t.j1.dot(&d)));
        }
        // s = +1: no facet with n·t̂ < 0, i.e. none "back-lit" by molecules arriving along −t̂.
        let behind_plus = t.back_lit_count(&(-d))?;
        if behind_plus == 0 {
            return Ok(FlowSide::Front);
        }
        let behind_minus = t.back_lit_count(&d)?;
        if behind_minus == 0 {
            return Ok(FlowSide::Back);
        }
        Ok(FlowSide::Both {
            minority: behind_plus.min(behind_minus),
        })
    }

    /// Force (N) and moment about the reference point (N·m), body frame, for the sail moving at
    /// `velocity` (m/s, body frame, relative to the atmosphere) through gas of `density`
    /// (kg/m³), with the validity policy: [`Validity::Error`] errors when the flow meets facets
    /// from both sides, [`Validity::FacetSum`] then sums facet by facet (exact for meshes),
    /// [`Validity::Unchecked`] evaluates the tensor formula with s from the majority side.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `density` (not finite, < 0) or `velocity` (zero,
    /// not finite); under [`Validity::Error`], [`SailError::NotLit`] (inside a
    /// [`SailError::During`] naming `velocity`) with `r_hat` the direction the molecules travel
    /// (−v̂) and the count of facets met from the other side;
    /// [`SailError::NoFacets`] under [`Validity::FacetSum`] if the tensors keep no facets.
    pub fn force_moment(
        &self,
        t: &SailTensors,
        velocity: &Vec3,
        density: f64,
        validity: Validity,
    ) -> Result<ForceMoment> {
        let (rv2, d) = flow(density, velocity)?;
        let s = match (TensorAero::flow_side(t, &d)?, validity) {
            (FlowSide::Both { minority }, Validity::Error) => {
                return Err(SailError::During {
                    context: format!(
                        "for `velocity` = {:?} (the molecules travel along r_hat)",
                        [velocity.x, velocity.y, velocity.z]
                    ),
                    source: Box::new(SailError::NotLit {
                        r_hat: [-d.x, -d.y, -d.z],
                        back_lit: minority,
                    }),
                })
            }
            (FlowSide::Both { .. }, Validity::FacetSum) => {
                if !t.has_facets() {
                    return Err(SailError::NoFacets { part: 0 });
                }
                let mut acc = ForceMoment {
                    force: Vec3::zeros(),
                    moment: Vec3::zeros(),
                };
                for f in t.regions().iter().filter_map(|g| g.facets.as_ref()) {
                    let fm = self.facet_sum(f, &d, &t.reference_point);
                    acc.force += fm.force;
                    acc.moment += fm.moment;
                }
                return Ok(ForceMoment {
                    force: acc.force * rv2,
                    moment: acc.moment * rv2,
                });
            }
            (FlowSide::Both { .. }, Validity::Unchecked) => FlowSide::by_sign(t.j1.dot(&d)).sign(),
            (side, _) => side.sign(),
        };
        let fm = self.tensor_unit(t, &d, s);
        Ok(ForceMoment {
            force: fm.force * rv2,
            moment: fm.moment * rv2,
        })
    }

    /// The tensor formula for unit ρv², flow direction `d` (unit) and side `s`.
    pub fn tensor_unit(&self, t: &SailTensors, d: &Vec3, s: f64) -> ForceMoment {
        let (st, e1, e2) = (self.gas.sigma_t, self.gas.eps1(), self.gas.eps2());
        let force = -(s * st * t.j1.dot(d) * d + e1 * (t.j2 * d) + s * e2 * t.j3.dot_last_two(d));
        let lt = t.l.transpose() * d;
        let moment = -(s * st * lt.cross(d) + e1 * (t.k2 * d) + s * e2 * t.k3.dot_last_two(d));
        ForceMoment { force, moment }
    }

    /// The facet-by-facet sum for unit ρv² and unit flow direction `d`, moment about `about`:
    /// Σ −A_f [σ_t|c| t̂ + (ε1 + ε2|c|) c n̂_f]. Independent of the tensors: the reference the
    /// tensor formula is tested against.
    pub fn facet_sum(&self, f: &crate::FacetSet, d: &Vec3, about: &Vec3) -> ForceMoment {
        let mut force = Vec3::zeros();
        let mut moment = Vec3::zeros();
        for ((n, a), c) in f.normals.iter().zip(&f.areas).zip(&f.centroids) {
            let df = 0.5 * a * self.gas.coefficient_vector(n, d);
            force += df;
            moment += (c - about).cross(&df);
        }
        ForceMoment { force, moment }
    }
}
