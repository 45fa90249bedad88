//! The attitude problem as data: an objective (weights over named element rates), bounds on
//! named rates, and the conditions (plate, Sun, flow) that give the acceleration.
//!
//! Every element rate of Gauss' equations is linear in the perturbing acceleration, so each
//! named rate is a row vector in t,n,h: rate = row · a_tnh ([`GaussRows`]). The objective is
//! Σ wₖ rateₖ and each bound lo ≤ rate ≤ hi; both are stored as rows, so the solver sees only
//! linear functionals of the acceleration a(N̂).

use crate::check;
use crate::error::{Result, SailError};
use crate::leo::FlatPlate;
use crate::orbit::frames::tnh_to_rth_by_angle;
use crate::orbit::gauss::GaussFrame;
use crate::orbit::Keplerian;
use crate::Vec3;

/// A named rate of an osculating element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rate {
    /// da/dt, m/s (`"a"`, `"sma"`, `"semi_major_axis"`).
    SemiMajorAxis,
    /// de/dt, 1/s (`"e"`, `"eccentricity"`).
    Eccentricity,
    /// di/dt, rad/s (`"i"`, `"inclination"`).
    Inclination,
    /// dΩ/dt, rad/s (`"raan"`, `"node"`).
    Raan,
    /// dω/dt, rad/s (`"argp"`, `"argument_of_perigee"`).
    ArgumentOfPerigee,
    /// d(a(1 − e))/dt, m/s: the perigee radius (`"perigee_radius"`, `"rp"`).
    PerigeeRadius,
}

impl Rate {
    /// Every rate, in the order of [`GaussRows`].
    pub const ALL: [Rate; 6] = [
        Rate::SemiMajorAxis,
        Rate::Eccentricity,
        Rate::Inclination,
        Rate::Raan,
        Rate::ArgumentOfPerigee,
        Rate::PerigeeRadius,
    ];

    /// The rate called `name` (see the variants for the accepted spellings).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `arg` (the caller's argument) for an unknown name.
    pub fn from_name(arg: &str, name: &str) -> Result<Rate> {
        Ok(match name {
            "a" | "sma" | "semi_major_axis" => Rate::SemiMajorAxis,
            "e" | "eccentricity" => Rate::Eccentricity,
            "i" | "inclination" => Rate::Inclination,
            "raan" | "node" => Rate::Raan,
            "argp" | "argument_of_perigee" => Rate::ArgumentOfPerigee,
            "perigee_radius" | "rp" => Rate::PerigeeRadius,
            _ => {
                return Err(SailError::invalid(
                    arg,
                    "a rate name: a, e, i, raan, argp or perigee_radius",
                    name,
                ))
            }
        })
    }

    fn index(self) -> usize {
        Rate::ALL.iter().position(|r| *r == self).unwrap_or(0)
    }
}

/// The rows of Gauss' equations in t,n,h: `rate = row · a_tnh` for each [`Rate`] (units of the
/// rate per m/s²); `None` where the element is undefined (Ω of an equatorial orbit, ω of a
/// circular one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussRows {
    rows: [Option<Vec3>; 6],
}

impl GaussRows {
    /// The rows on the orbit `el` about a body of parameter `mu` (m³/s²), from
    /// [`crate::orbit::gauss::keplerian_rates_tnh`] applied to t̂, n̂ and ĥ (the rates are linear
    /// in a).
    ///
    /// # Errors
    /// As [`crate::orbit::gauss::keplerian_rates_tnh`] (`mu_m3_s2`, an element, or `e` for a
    /// non-elliptic orbit).
    pub fn from_elements(el: &Keplerian, mu: f64) -> Result<Self> {
        let basis = [Vec3::x(), Vec3::y(), Vec3::z()];
        let mut comps = [[None; 3]; 6];
        // keplerian_rates_tnh for each basis vector, the orbit's part computed once (the
        // basis vectors and their r,θ,h components are in range: nothing else to check)
        let frame = GaussFrame::new(el, mu)?;
        let fpa = el.flight_path_angle_sin_cos();
        for (k, b) in basis.iter().enumerate() {
            let r = frame.rates_rth(&tnh_to_rth_by_angle(fpa, b));
            let rp = (1.0 - el.e) * r.a - el.a_m * r.e;
            let vals = [Some(r.a), Some(r.e), Some(r.i), r.raan, r.argp, Some(rp)];
            for (j, v) in vals.iter().enumerate() {
                comps[j][k] = *v;
            }
        }
        let rows = comps.map(|c| match c {
            [Some(x), Some(y), Some(z)] => Some(Vec3::new(x, y, z)),
            _ => None,
        });
        Ok(GaussRows { rows })
    }

    /// The rows on a circular orbit of radius `radius_m` about `mu` (m³/s²) at an argument of
    /// latitude θ with cos θ = `cos_theta` (sin θ ≥ 0 taken; the a, e, i and perigee-radius
    /// rows do not depend on the inclination, 45° is used): di/dt = (r cos θ / h) a_h (eq 15)
    /// and da/dt = (2a²v/μ) a_t (eq 17).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `radius` (see [`check::distance`]), `cos_theta`
    /// (outside [−1, 1]) or `mu_m3_s2`.
    pub fn circular(radius_m: f64, mu: f64, cos_theta: f64) -> Result<Self> {
        check::distance("radius", radius_m)?;
        check::in_range("cos_theta", cos_theta, -1.0, 1.0)?;
        check::mu(mu)?;
        let el = Keplerian::new(
            radius_m,
            0.0,
            std::f64::consts::FRAC_PI_4,
            0.0,
            0.0,
            cos_theta.acos(),
        )?;
        GaussRows::from_elements(&el, mu)
    }

    /// The row of `rate`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `rate` where the element is undefined on this
    /// orbit (Ω for i = 0, ω for e = 0).
    pub fn row(&self, rate: Rate) -> Result<Vec3> {
        self.rows[rate.index()].ok_or_else(|| {
            SailError::invalid(
                "rate",
                "an element defined on this orbit (Ω needs sin i > 0, ω needs e > 0)",
                rate,
            )
        })
    }
}

/// What to maximize: Σ wₖ d(elementₖ)/dt.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// The (rate, weight) terms.
    pub terms: Vec<(Rate, f64)>,
}

impl Objective {
    /// The objective with `terms`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `weight` for a weight that is not finite, or
    /// `objective` for no terms.
    pub fn new(terms: Vec<(Rate, f64)>) -> Result<Self> {
        if terms.is_empty() {
            return Err(SailError::invalid("objective", "at least one term", "[]"));
        }
        for (_, w) in &terms {
            check::finite("weight", *w)?;
        }
        Ok(Objective { terms })
    }

    /// Maximize one rate (weight +1).
    pub fn maximize(rate: Rate) -> Self {
        Objective {
            terms: vec![(rate, 1.0)],
        }
    }

    /// The objective called `name`: a rate name (maximize it), or `"-name"` (minimize it).
    /// `"inclination"` is the paper's law: maximize di/dt = (r cos θ / h) a_h, i.e. the largest
    /// a_h where cos θ > 0 and the smallest where cos θ < 0.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `objective` for an unknown name.
    pub fn from_name(name: &str) -> Result<Self> {
        let (sign, rest) = match name.strip_prefix('-') {
            Some(r) => (-1.0, r),
            None => (1.0, name),
        };
        Ok(Objective {
            terms: vec![(Rate::from_name("objective", rest)?, sign)],
        })
    }

    /// The objective as a row in t,n,h.
    ///
    /// # Errors
    /// As [`GaussRows::row`].
    pub fn row(&self, rows: &GaussRows) -> Result<Vec3> {
        self.terms
            .iter()
            .try_fold(Vec3::zeros(), |acc, (r, w)| Ok(acc + *w * rows.row(*r)?))
    }
}

/// A bound lower ≤ d(element)/dt ≤ upper (either may be infinite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateBound {
    /// The bounded rate.
    pub rate: Rate,
    /// Lower bound (units of the rate; −∞ for none).
    pub lower: f64,
    /// Upper bound (+∞ for none).
    pub upper: f64,
}

impl RateBound {
    /// rate ≥ 0 (e.g. the paper's da/dt ≥ 0, eq 18).
    pub fn non_decreasing(rate: Rate) -> Self {
        RateBound {
            rate,
            lower: 0.0,
            upper: f64::INFINITY,
        }
    }

    /// The constraint set called `name`: `"none"`, `"sma_nondecreasing"` (da/dt ≥ 0, eq 18) or
    /// `"perigee_nondecreasing"` (d(a(1 − e))/dt ≥ 0, the paper's suggestion of §V).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `constraint` for an unknown name.
    pub fn set_from_name(name: &str) -> Result<Vec<RateBound>> {
        match name {
            "none" => Ok(vec![]),
            "sma_nondecreasing" => Ok(vec![RateBound::non_decreasing(Rate::SemiMajorAxis)]),
            "perigee_nondecreasing" => Ok(vec![RateBound::non_decreasing(Rate::PerigeeRadius)]),
            _ => Err(SailError::invalid(
                "constraint",
                "none, sma_nondecreasing or perigee_nondecreasing",
                name,
            )),
        }
    }
}

/// The environment of one instant: the Sun and the flow, in t,n,h (flow along t̂, as in the
/// paper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conditions {
    /// Unit vector from the spacecraft to the Sun, t,n,h.
    pub sun_tnh: Vec3,
    /// Air density, kg/m³.
    pub density: f64,
    /// Speed relative to the atmosphere (along t̂), m/s.
    pub speed: f64,
}

/// Relative tolerance on the length of the Sun vector.
pub const UNIT_TOLERANCE: f64 = 1e-9;

/// A validated, normalised problem: maximize w·a(N̂) subject to lo_j ≤ c_j·a(N̂) ≤ hi_j and
/// r̂_s⊙·N̂ ≥ 0, with accelerations in units of `scale` and every row of unit length.
#[derive(Debug, Clone, PartialEq)]
pub struct AttitudeProblem {
    /// The plate.
    pub plate: FlatPlate,
    /// The conditions (validated, Sun of unit length).
    pub conditions: Conditions,
    /// ½ρv²(A/m), m/s².
    pub q: f64,
    /// The acceleration scale a0 + 2q(σ_t + ε1 + ε2) (a bound on |a|), m/s².
    pub scale: f64,
    /// Unit objective row (zero when the objective does not depend on the acceleration).
    pub objective: Vec3,
    /// The objective's length: objective value = `objective_norm` · (unit row · a).
    pub objective_norm: f64,
    /// Inequalities row · a/scale ≥ bound, unit rows (each finite bound is one row; upper
    /// bounds enter negated).
    pub inequalities: Vec<(Vec3, f64)>,
}

impl AttitudeProblem {
    /// The problem of maximizing `objective` under `bounds` for `plate` in `conditions`, with
    /// the rates of `rows`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sun_tnh` (not finite, or not of unit length to
    /// [`UNIT_TOLERANCE`]), `density` (see [`check::density`]), `speed` (see [`check::speed`]),
    /// `bounds` (a NaN bound, or lower > upper), or a rate undefined on the orbit
    /// ([`GaussRows::row`]).
    pub fn new(
        plate: &FlatPlate,
        conditions: &Conditions,
        rows: &GaussRows,
        objective: &Objective,
        bounds: &[RateBound],
    ) -> Result<Self> {
        let mut p = AttitudeProblem::validated(plate, conditions)?;
        (p.objective, p.objective_norm, p.inequalities) =
            normalised_rows(rows, objective, bounds, p.scale)?;
        Ok(p)
    }

    /// The plate and the conditions checked, with q and the scale; no objective and no rows
    /// yet (the constructors fill them).
    fn validated(plate: &FlatPlate, conditions: &Conditions) -> Result<Self> {
        let (plate, conditions, q, scale) = validated_parts(plate, conditions)?;
        Ok(AttitudeProblem {
            plate,
            conditions,
            q,
            scale,
            objective: Vec3::zeros(),
            objective_norm: 0.0,
            inequalities: Vec::new(),
        })
    }

    /// The paper's law with the sign S (±1) of di/dt per unit a_h given: maximize S·a_h
    /// subject to a_t ≥ 0 (da/dt ∝ a_t on any orbit, eq 17 with a_t along the velocity) and
    /// sun-facing, with unit rows S ĥ and t̂ and `objective_norm` 1 (the objective is S·a_h, not
    /// di/dt: for the normal and the region, without the orbit's Gauss rows).
    ///
    /// # Errors
    /// As [`AttitudeProblem::new`] for the plate and the conditions.
    pub fn paper_law_signed(plate: &FlatPlate, conditions: &Conditions, sign: f64) -> Result<Self> {
        let mut p = AttitudeProblem::validated(plate, conditions)?;
        p.objective = Vec3::new(0.0, 0.0, if sign < 0.0 { -1.0 } else { 1.0 });
        p.objective_norm = 1.0;
        p.inequalities = vec![(Vec3::x(), 0.0)];
        Ok(p)
    }

    /// The paper's law (§III): maximize di/dt on a circular orbit of radius `radius_m` at
    /// cos θ = `cos_theta` (μ = [`crate::leo::MU_EARTH`]), with the constraint set `constraint`
    /// ([`RateBound::set_from_name`]).
    ///
    /// # Errors
    /// As [`GaussRows::circular`], [`RateBound::set_from_name`] and [`AttitudeProblem::new`].
    pub fn inclination(
        plate: &FlatPlate,
        conditions: &Conditions,
        radius_m: f64,
        cos_theta: f64,
        constraint: &str,
    ) -> Result<Self> {
        let rows = GaussRows::circular(radius_m, crate::leo::MU_EARTH, cos_theta)?;
        let bounds = RateBound::set_from_name(constraint)?;
        AttitudeProblem::new(
            plate,
            conditions,
            &rows,
            &Objective::maximize(Rate::Inclination),
            &bounds,
        )
    }
}

/// The plate and the conditions of a problem checked (as [`AttitudeProblem::new`] checks
/// them), the Sun renormalised, with the dynamic pressure q·(A/m) = ½ρv²A/m and the scale
/// a0 + 2q(σ_t + ε1 + ε2), without building the problem.
///
/// # Errors
/// As [`AttitudeProblem::new`] for the plate and the conditions.
pub(crate) fn validated_parts(
    plate: &FlatPlate,
    conditions: &Conditions,
) -> Result<(FlatPlate, Conditions, f64, f64)> {
    let plate = FlatPlate::new(plate.a0, plate.area_to_mass, plate.gas)?;
    let (conditions, q, scale) = parts_for_valid_plate(&plate, conditions)?;
    Ok((plate, conditions, q, scale))
}

/// [`validated_parts`] for a plate that is valid by construction (a law's own plate, checked
/// when the law was built, its a0 scaled by a sunlit fraction in [0, 1]): the conditions
/// checked and the Sun renormalised as there, the plate taken as it is, so a law evaluated
/// at every stage of a run does not check its plate again.
///
/// # Errors
/// As [`checked_conditions`].
pub(crate) fn parts_for_valid_plate(
    plate: &FlatPlate,
    conditions: &Conditions,
) -> Result<(Conditions, f64, f64)> {
    let conditions = checked_conditions(conditions)?;
    let q = 0.5 * conditions.density * conditions.speed * conditions.speed * plate.area_to_mass;
    let g = plate.gas;
    let scale = plate.a0 + 2.0 * q * (g.sigma_t + g.eps1() + g.eps2());
    Ok((conditions, q, scale))
}

/// The conditions of an attitude problem checked as every problem checks them (the flat
/// plate's and the tensor sail's): the Sun finite and of unit length to [`UNIT_TOLERANCE`]
/// (then renormalised), the density ([`check::density`]) and the speed ([`check::speed`]).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sun_tnh`, `density` or `speed`.
pub(crate) fn checked_conditions(conditions: &Conditions) -> Result<Conditions> {
    let s = check::finite_vec("sun_tnh", &conditions.sun_tnh)?;
    if (s.norm() - 1.0).abs() > UNIT_TOLERANCE {
        return Err(SailError::invalid(
            "sun_tnh",
            "a unit vector (|s| = 1 to 1e-9)",
            [s.x, s.y, s.z],
        ));
    }
    Ok(Conditions {
        sun_tnh: s / s.norm(),
        density: check::density("density", conditions.density)?,
        speed: check::speed("speed", conditions.speed)?,
    })
}

/// The unit objective row, its length, and the normalised inequalities.
type NormalisedRows = (Vec3, f64, Vec<(Vec3, f64)>);

/// The unit objective row, its length, and the normalised inequalities (as
/// [`AttitudeProblem`] holds
/// them; the tensor sail's problem builds its rows the same way).
pub(crate) fn normalised_rows(
    rows: &GaussRows,
    objective: &Objective,
    bounds: &[RateBound],
    scale: f64,
) -> Result<NormalisedRows> {
    let w = objective.row(rows)?;
    let wn = w.norm();
    let mut inequalities = Vec::new();
    for b in bounds {
        if b.lower.is_nan() || b.upper.is_nan() || b.lower > b.upper {
            return Err(SailError::invalid(
                "bounds",
                "lower ≤ upper, neither NaN",
                [b.lower, b.upper],
            ));
        }
        let c = rows.row(b.rate)?;
        let cn = c.norm();
        for (sign, value) in [(1.0, b.lower), (-1.0, b.upper)] {
            if !value.is_finite() {
                continue;
            }
            let bound = sign * value;
            if cn > 0.0 && scale > 0.0 {
                inequalities.push((sign * c / cn, bound / (cn * scale)));
            } else {
                // the rate is identically 0: a constant constraint 0 ≥ bound
                inequalities.push((Vec3::zeros(), if bound <= 0.0 { -1.0 } else { 1.0 }));
            }
        }
    }
    let unit = if wn > 0.0 { w / wn } else { Vec3::zeros() };
    Ok((unit, wn, inequalities))
}
