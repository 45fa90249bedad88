//! The attitude problem of a tensor sail (paper 000) in low Earth orbit: the acceleration
//! a(R) = R·(F_srp(Rᵀ r̂) + F_aero(Rᵀ v))/m in t,n,h of a sail of mass m, R the body → t,n,h
//! rotation, r̂ = −`sun_tnh` the Sun → sail direction, v = speed·t̂ (the flow along t̂, as in
//! paper 001), and the validity domain of the tensor model as constraints.
//!
//! ## Validity and flow regimes
//! The sail's [`crate::NormalBound`] is a cone (body axis A, half-angle β) holding every
//! facet normal. Every facet is lit (the tensor closed form of SRP holds) where
//! r̂_s⊙·(R A) ≥ sin β, a smooth constraint (for a flat plate β = 0: eq 11's sun-facing
//! condition). The flow meets one side of every facet where |t̂·(R A)| ≥ sin β; there the
//! aerodynamic tensor formula with the fixed side s = ±1 is a smooth polynomial in R. The
//! attitude space is therefore split into three [`FlowRegime`]s, each a smooth problem with
//! its regime's bounds on t̂·(R A) as constraints: `Front` (s = +1), `Back` (s = −1) and `Band`
//! (|t̂·(R A)| ≤ sin β: the facet sum of [`crate::leo::TensorAero::facet_sum`], the route of
//! [`crate::Validity::FacetSum`]; for β = 0 the seam t̂·(R A) = 0 where the paper's no-drag
//! solution lies). A sail built by quadrature keeps facets whose sums are its tensors, so the
//! facet sum and the tensor formula agree at the band's edges.
//!
//! ## Attitude parameters
//! [`Dof::Axis`]: the attitude is the axis N̂ = R ẑ (body +z in t,n,h) and R is the minimal
//! rotation from the reference R = I (body axes along t̂, n̂, ĥ) that takes ĥ to N̂ (about
//! ĥ × N̂; for N̂ = −ĥ the half turn about t̂): the roll about the axis is fixed by that
//! choice. This suffices for a sail axially symmetric about body z (the circular billowed
//! sail, [`crate::shapes::circular_billowed`]): its tensors are invariant under rotations about
//! z (a quadrature's to its accuracy in azimuth), so a(R) and the validity
//! constraints depend on N̂ alone and any roll gives the same acceleration; the tests check
//! that the three-parameter solve finds the same optimum. [`Dof::Full`]: R itself, moved by
//! rotations exp(\[ω\]×) R in t,n,h (for sails without that symmetry).

use super::problem::{Conditions, GaussRows, Objective, Rate, RateBound};
use crate::check;
use crate::error::{Result, SailError};
use crate::evaluation::tensor_force_moment;
use crate::leo::{FreeMolecular, TensorAero};
use crate::{Mat3, Sail, Vec3};

/// The attitude degrees of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// Two: the axis N̂ = R ẑ, roll fixed by the minimal rotation from R = I (module docs).
    Axis,
    /// Three: the full rotation R.
    Full,
}

impl Dof {
    /// The number of parameters (2 or 3).
    pub fn count(self) -> usize {
        match self {
            Dof::Axis => 2,
            Dof::Full => 3,
        }
    }

    /// The degrees of freedom called `dof`: 2 ([`Dof::Axis`]) or 3 ([`Dof::Full`]).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `dof` for any other number.
    pub fn from_count(dof: usize) -> Result<Dof> {
        match dof {
            2 => Ok(Dof::Axis),
            3 => Ok(Dof::Full),
            _ => Err(SailError::invalid("dof", "2 or 3", dof)),
        }
    }
}

/// Where the flow meets the sail (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FlowRegime {
    /// t̂·(R A) ≥ sin β: the flow meets every facet's front (s = +1).
    Front,
    /// t̂·(R A) ≤ −sin β: every facet's back (s = −1).
    Back,
    /// |t̂·(R A)| ≤ sin β: possibly both sides (the facet sum; edge-on for a flat sail).
    Band,
}

/// The minimal rotation from R = I taking ĥ to the unit `n` (the half turn about t̂ for
/// n = −ĥ): the attitude of [`Dof::Axis`].
pub fn axis_rotation(n: &Vec3) -> Mat3 {
    let c = n.z;
    if c <= -1.0 + 1e-15 {
        return Mat3::from_diagonal(&Vec3::new(1.0, -1.0, -1.0));
    }
    let v = Vec3::z().cross(n);
    let k = v.cross_matrix();
    Mat3::identity() + k + k * k / (1.0 + c)
}

/// A validated, normalised attitude problem of a tensor sail: maximize w·a(R) subject to
/// lo ≤ c·a(R) ≤ hi and the validity of the model (module docs); accelerations in units of
/// `scale`, every rate row of unit length.
#[derive(Debug, Clone)]
pub struct TensorAttitudeProblem {
    /// The sail (SRP by its tensors and optics, at `sun_distance_m` from the Sun).
    pub sail: Sail,
    /// The free-molecular model of the same tensors.
    pub aero: TensorAero,
    /// Mass, kg.
    pub mass_kg: f64,
    /// The conditions (Sun of unit length, flow along t̂).
    pub conditions: Conditions,
    /// Distance from the Sun, m (the solar pressure there).
    pub sun_distance_m: f64,
    /// Solar pressure at `sun_distance_m`, N/m².
    pub pressure: f64,
    /// Acceleration scale (2P + ρv²(σ_t + ε1 + ε2))·area/m, a bound on |a|, m/s².
    pub scale: f64,
    /// Unit objective row (zero when the objective does not depend on a).
    pub objective: Vec3,
    /// The objective's length: objective value = `objective_norm` · (unit row · a).
    pub objective_norm: f64,
    /// Rate inequalities row · a/scale ≥ bound, unit rows (upper bounds negated).
    pub inequalities: Vec<(Vec3, f64)>,
    /// Axis A of the sail's normal cone, body frame.
    pub cone_axis: Vec3,
    /// sin β of the cone's half-angle β.
    pub sin_half_angle: f64,
    /// Whether every part keeps facets (the band's facet sum needs them).
    pub has_facets: bool,
}

/// Half-angles of the normal cone at or below which the band is the seam t̂·(R A) = 0
/// (the cone of a flat sail carries 1e-12 of slack).
pub const FLAT_HALF_ANGLE: f64 = 1e-9;

impl TensorAttitudeProblem {
    /// The problem of maximizing `objective` under `bounds` (rates of `rows`) for `sail` of
    /// `mass_kg` with the gas `gas`, in `conditions` at `sun_distance_m` from the Sun.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mass_kg` (see [`check::mass`]), `sun_distance_m`
    /// (see [`crate::SolarPressure::pressure`]), `sun_tnh` (not finite, not of unit length to
    /// [`super::problem::UNIT_TOLERANCE`]), `density`, `speed`, a gas parameter ([`FreeMolecular::new`]),
    /// `bounds` (NaN, lower > upper), `sail` (no normal cone, or one of half-angle ≥ 90°:
    /// never entirely lit), or a rate undefined on the orbit ([`GaussRows::row`]).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        sail: &Sail,
        gas: &FreeMolecular,
        mass_kg: f64,
        conditions: &Conditions,
        sun_distance_m: f64,
        rows: &GaussRows,
        objective: &Objective,
        bounds: &[RateBound],
    ) -> Result<Self> {
        let mass_kg = check::mass("mass_kg", mass_kg)?;
        let pressure = sail
            .pressure()
            .pressure(sun_distance_m)
            .map_err(|e| e.renamed(|_| "sun_distance_m".to_string()))?;
        let conditions = super::problem::checked_conditions(conditions)?;
        let (density, speed) = (conditions.density, conditions.speed);
        let gas = FreeMolecular::new(gas.sigma_n, gas.sigma_t, gas.vb_over_v)?;
        let (cone_axis, half) = validity_cone(sail).ok_or_else(|| {
            SailError::invalid("sail", "a sail with a cone bounding its normals", "none")
        })?;
        if half >= std::f64::consts::FRAC_PI_2 {
            return Err(SailError::invalid(
                "sail",
                "a normal cone of half-angle below 90° (a sail that can be entirely lit)",
                half,
            ));
        }
        let area: f64 = sail.parts().iter().map(|p| p.tensors.area_m2()).sum();
        let scale = (2.0 * pressure
            + density * speed * speed * (gas.sigma_t + gas.eps1() + gas.eps2()))
            * area
            / mass_kg;
        let (objective, objective_norm, inequalities) =
            super::problem::normalised_rows(rows, objective, bounds, scale)?;
        Ok(TensorAttitudeProblem {
            sail: sail.clone(),
            aero: TensorAero::new(gas),
            mass_kg,
            conditions,
            sun_distance_m,
            pressure,
            scale,
            objective,
            objective_norm,
            inequalities,
            cone_axis,
            sin_half_angle: if half <= FLAT_HALF_ANGLE {
                0.0
            } else {
                half.sin()
            },
            has_facets: sail.parts().iter().all(|p| p.tensors.has_facets()),
        })
    }

    /// The paper's law (§III) for the sail: maximize di/dt on a circular orbit of radius
    /// `radius_m` at cos θ = `cos_theta` (μ = [`crate::leo::MU_EARTH`]) under the constraint
    /// set `constraint` ([`RateBound::set_from_name`]), at 1 AU from the Sun.
    ///
    /// # Errors
    /// As [`GaussRows::circular`], [`RateBound::set_from_name`] and
    /// [`TensorAttitudeProblem::new`].
    pub fn inclination(
        sail: &Sail,
        gas: &FreeMolecular,
        mass_kg: f64,
        conditions: &Conditions,
        radius_m: f64,
        cos_theta: f64,
        constraint: &str,
    ) -> Result<Self> {
        let rows = GaussRows::circular(radius_m, crate::leo::MU_EARTH, cos_theta)?;
        let bounds = RateBound::set_from_name(constraint)?;
        TensorAttitudeProblem::new(
            sail,
            gas,
            mass_kg,
            conditions,
            crate::AU_M,
            &rows,
            &Objective::maximize(Rate::Inclination),
            &bounds,
        )
    }

    /// The flow regime of the attitude `r` (by t̂·(R A)).
    pub fn regime(&self, r: &Mat3) -> FlowRegime {
        let c = (r * self.cone_axis).x;
        if c >= self.sin_half_angle && c > 0.0 {
            FlowRegime::Front
        } else if c <= -self.sin_half_angle && c < 0.0 {
            FlowRegime::Back
        } else {
            FlowRegime::Band
        }
    }

    /// a(R)/scale on `regime` (t,n,h): SRP by the tensor closed form (valid where the lit
    /// constraint holds), aerodynamics by the tensor formula of the regime's side or, on the
    /// band, the facet sum (the tensor formula with s = +1 for a flat sail without facets).
    pub fn accel(&self, r: &Mat3, regime: FlowRegime) -> Vec3 {
        let rt = r.transpose();
        let r_hat = rt * (-self.conditions.sun_tnh);
        let d = rt * Vec3::x();
        let mut srp = Vec3::zeros();
        let mut aero = Vec3::zeros();
        for part in self.sail.parts() {
            let t = &part.tensors;
            srp += tensor_force_moment(t, &part.optics, &r_hat).force;
            aero += match regime {
                FlowRegime::Front => self.aero.tensor_unit(t, &d, 1.0).force,
                FlowRegime::Back => self.aero.tensor_unit(t, &d, -1.0).force,
                FlowRegime::Band if !self.has_facets => self.aero.tensor_unit(t, &d, 1.0).force,
                FlowRegime::Band => t
                    .regions()
                    .iter()
                    .filter_map(|g| g.facets.as_ref())
                    .map(|f| self.aero.facet_sum(f, &d, &t.reference_point).force)
                    .sum(),
            };
        }
        let c = &self.conditions;
        let f = self.pressure * srp + c.density * c.speed * c.speed * aero;
        if self.scale > 0.0 {
            r * f / (self.mass_kg * self.scale)
        } else {
            Vec3::zeros()
        }
    }

    /// The lit margin r̂_s⊙·(R A) − sin β of the attitude `r` (≥ 0: every facet lit).
    pub fn lit_margin(&self, r: &Mat3) -> f64 {
        self.conditions.sun_tnh.dot(&(r * self.cone_axis)) - self.sin_half_angle
    }

    /// The values the solver differentiates at `r` on `regime`: a/scale (3), the lit margin
    /// r̂_s⊙·(R A) − sin β and the flow coordinate t̂·(R A).
    pub(crate) fn values(&self, r: &Mat3, regime: FlowRegime) -> [f64; 5] {
        let a = self.accel(r, regime);
        let axis = r * self.cone_axis;
        [
            a.x,
            a.y,
            a.z,
            self.conditions.sun_tnh.dot(&axis) - self.sin_half_angle,
            axis.x,
        ]
    }

    /// The constraint values g ≥ 0 from [`Self::values`]: the rate rows, the lit margin and
    /// the regime's bounds on t̂·(R A).
    pub(crate) fn constraints(&self, v: &[f64; 5], regime: FlowRegime, out: &mut Vec<f64>) {
        out.clear();
        let a = Vec3::new(v[0], v[1], v[2]);
        out.extend(self.inequalities.iter().map(|(row, b)| row.dot(&a) - b));
        out.push(v[3]);
        let sb = self.sin_half_angle;
        match regime {
            FlowRegime::Front => out.push(v[4] - sb),
            FlowRegime::Back => out.push(-v[4] - sb),
            FlowRegime::Band => {
                out.push(sb - v[4]);
                out.push(v[4] + sb);
            }
        }
    }

    /// The objective (unit row · a/scale) from [`Self::values`].
    pub(crate) fn objective_value(&self, v: &[f64; 5]) -> f64 {
        self.objective.dot(&Vec3::new(v[0], v[1], v[2]))
    }
}

/// The narrowest cone (axis, half-angle) holding every normal of `sail` among those about
/// the axis of [`Sail::normal_bound`], body +z and each closed-form region's axis (the merged
/// bound's axis is a normalised sum of normal samples, which a sampled seam can tilt); `None`
/// when the sail has no bound.
fn validity_cone(sail: &Sail) -> Option<(Vec3, f64)> {
    use crate::NormalSet;
    let bound = sail.normal_bound();
    bound.half_angle()?;
    let angle = |a: &Vec3, b: &Vec3| a.cross(b).norm().atan2(a.dot(b));
    let regions: Vec<&crate::Region> = sail
        .parts()
        .iter()
        .flat_map(|p| p.tensors.regions().iter())
        .collect();
    let mut candidates = vec![bound.axis(), Vec3::z()];
    for g in &regions {
        if let NormalSet::Cone { axis, .. } = &g.normals {
            candidates.push(axis.normalize());
        }
    }
    let half_about = |c: &Vec3| {
        regions.iter().fold(0.0_f64, |h, g| match &g.normals {
            NormalSet::Cone { axis, half_angle } => h.max(angle(c, axis) + half_angle),
            NormalSet::Finite { normals, .. } => normals.iter().fold(h, |h, n| h.max(angle(c, n))),
        })
    };
    let mut best: Option<(Vec3, f64)> = None;
    for c in candidates {
        if !(c.iter().all(|v| v.is_finite()) && c.norm() > 0.5) {
            continue;
        }
        let c = c.normalize();
        let h = half_about(&c);
        if best.is_none_or(|(_, b)| h < b) {
            best = Some((c, h));
        }
    }
    // the bound's own cone when no region says more (tensors assembled by hand)
    best.filter(|_| !regions.is_empty())
        .or_else(|| Some((bound.axis(), bound.half_angle()?)))
}
