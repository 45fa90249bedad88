//! Force models for low Earth orbit (paper 001), to be summed with [`PointMassGravity`] in a
//! [`super::Dynamics`]:
//!
//! - [`J2Gravity`]: the Earth's J2 perturbation alone ([`crate::leo::j2`]).
//! - [`FlatPlateLeo`]: the paper's flat plate ([`FlatPlate`]) under SRP and free-molecular
//!   drag and lift, pointed by a [`PlateSteering`] law that gives the plate normal in t,n,h
//!   (see [`crate::leo`] for the frames), with a [`SunEphemeris`] ([`CircularSun`], the
//!   paper's, by default; [`LowPrecisionSun`] for dated runs), an [`AtmosphereModel`]
//!   ([`ExponentialAtmosphere`] by default), an optional Earth [`Shadow`] (off by default)
//!   and an optional co-rotating atmosphere (off by default, as the paper).
//! - Two plate laws: [`FixedNormal`] and [`InclinationOptimum`] (the SRP-only optimum or the
//!   no-drag solution of [`crate::leo::optima`], signed to raise or lower the inclination).
//!
//! The inertial frame is Earth-centred with its z axis along the Earth's polar axis (J2, the
//! co-rotating atmosphere) and the equator and equinox of date (the Sun models).
//!
//! [`PointMassGravity`]: super::PointMassGravity
//!
//! ```
//! use sail_core::leo::{FlatPlate, FreeMolecular, MU_EARTH_PAPER, R_EARTH_PAPER_M};
//! use sail_core::propagation::leo::{FlatPlateLeo, InclinationOptimum};
//! use sail_core::propagation::{circular_orbit, Dynamics, ForceModel, PointMassGravity};
//! use std::sync::Arc;
//! let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default())?;
//! let sail = FlatPlateLeo::new(plate, Arc::new(InclinationOptimum::srp_only(1)?))?;
//! let s0 = circular_orbit(MU_EARTH_PAPER, R_EARTH_PAPER_M + 700e3)?;
//! let a = sail.acceleration(0.0, &s0)?;
//! assert!(a.norm() > 0.0 && a.norm() < 2.1e-4);
//! let _dynamics = Dynamics::new().with(PointMassGravity::new(MU_EARTH_PAPER)?).with(sail);
//! # Ok::<(), sail_core::SailError>(())
//! ```

use super::dynamics::{ForceModel, OrbitState, SunEphemeris};
use crate::error::{Result, SailError};
use crate::leo::frames::{relative_velocity, Tnh};
use crate::leo::j2::{j2_acceleration, J2_EARTH};
use crate::leo::sun::{
    low_precision_sun, paper_sun_direction, OBLIQUITY_PAPER_RAD, TROPICAL_YEAR_S,
};
use crate::leo::{optima, shadow, srp, ExponentialAtmosphere, FlatPlate, FreeMolecular};
use crate::leo::{MU_EARTH, R_EARTH_M, R_EARTH_PAPER_M};
use crate::Vec3;
use std::sync::Arc;

fn positive(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SailError::invalid(name, "a finite number > 0", value))
    }
}

// ---------------------------------------------------------------------------------------------
// J2

/// The J2 perturbation of the central body alone (add [`super::PointMassGravity`] for the
/// central term), from [`j2_acceleration`]. The inertial z axis must be the polar axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct J2Gravity {
    mu_m3_s2: f64,
    radius_m: f64,
    j2: f64,
}

impl J2Gravity {
    /// J2 of a body with gravitational parameter `mu_m3_s2` (m³/s²), reference radius
    /// `radius_m` (m) and unnormalised coefficient `j2`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2` or `radius_m` (not finite and > 0) or
    /// `j2` (not finite).
    pub fn new(mu_m3_s2: f64, radius_m: f64, j2: f64) -> Result<Self> {
        Ok(J2Gravity {
            mu_m3_s2: super::check_mu(mu_m3_s2)?,
            radius_m: positive("radius_m", radius_m)?,
            j2: crate::error::finite("j2", j2)?,
        })
    }

    /// The Earth: [`MU_EARTH`], [`R_EARTH_M`], [`J2_EARTH`] (EGM96 / WGS 84).
    pub fn earth() -> Self {
        J2Gravity {
            mu_m3_s2: MU_EARTH,
            radius_m: R_EARTH_M,
            j2: J2_EARTH,
        }
    }

    /// μ, m³/s².
    pub fn mu_m3_s2(&self) -> f64 {
        self.mu_m3_s2
    }

    /// The reference radius, m.
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// J2.
    pub fn j2(&self) -> f64 {
        self.j2
    }
}

impl ForceModel for J2Gravity {
    /// The J2 acceleration at `state.r_m` (inertial z along the polar axis).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r` for a zero or non-finite position.
    fn acceleration(&self, _t_s: f64, state: &OrbitState) -> Result<Vec3> {
        j2_acceleration(&state.r_m, self.mu_m3_s2, self.radius_m, self.j2)
    }

    fn name(&self) -> &str {
        "j2_gravity"
    }
}

// ---------------------------------------------------------------------------------------------
// Sun models

/// The paper's Sun (§V, [`paper_sun_direction`]): uniform circular motion on the ecliptic at
/// a fixed distance. The paper's Sun is infinitely far; at the default 1 AU the direction seen
/// from a LEO spacecraft differs from the geocentric one by less than |r|/AU ≈ 5e-5 rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularSun {
    lambda0: f64,
    period_s: f64,
    obliquity: f64,
    distance_m: f64,
}

impl CircularSun {
    /// A Sun at ecliptic longitude `lambda0` (rad) at t = 0, going round once per `period_s`
    /// (s) at `distance_m` (m), on an ecliptic of obliquity `obliquity` (rad).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `lambda0` (not finite), `period_s` or `distance_m`
    /// (not > 0) or `obliquity` (outside [0, π/2]).
    pub fn new(lambda0: f64, period_s: f64, obliquity: f64, distance_m: f64) -> Result<Self> {
        paper_sun_direction(0.0, lambda0, period_s, obliquity)?;
        Ok(CircularSun {
            lambda0,
            period_s,
            obliquity,
            distance_m: positive("distance_m", distance_m)?,
        })
    }

    /// The paper's defaults: λ0 = 0 (vernal equinox), one tropical year, obliquity 23.44°,
    /// 1 AU.
    pub fn paper() -> Self {
        CircularSun {
            lambda0: 0.0,
            period_s: TROPICAL_YEAR_S,
            obliquity: OBLIQUITY_PAPER_RAD,
            distance_m: crate::AU_M,
        }
    }
}

impl Default for CircularSun {
    /// [`CircularSun::paper`].
    fn default() -> Self {
        CircularSun::paper()
    }
}

impl SunEphemeris for CircularSun {
    /// distance · [`paper_sun_direction`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `t_s` if not finite.
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3> {
        Ok(
            self.distance_m
                * paper_sun_direction(t_s, self.lambda0, self.period_s, self.obliquity)?,
        )
    }
}

/// The Astronomical Almanac's low-precision Sun ([`low_precision_sun`], direction and
/// distance), with t = 0 at the Julian date `jd_epoch`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPrecisionSun {
    jd_epoch: f64,
}

impl LowPrecisionSun {
    /// The ephemeris with t = 0 at Julian date `jd_epoch` (see
    /// [`crate::leo::sun::julian_date`]).
    ///
    /// # Errors
    /// As [`low_precision_sun`]: [`SailError::InvalidArgument`] naming `jd`.
    pub fn new(jd_epoch: f64) -> Result<Self> {
        low_precision_sun(jd_epoch)?;
        Ok(LowPrecisionSun { jd_epoch })
    }

    /// The Julian date at t = 0.
    pub fn jd_epoch(&self) -> f64 {
        self.jd_epoch
    }
}

impl SunEphemeris for LowPrecisionSun {
    /// The geocentric Sun at JD = epoch + t_s / 86400.
    ///
    /// # Errors
    /// As [`low_precision_sun`] (naming `jd`; also for a non-finite `t_s`).
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3> {
        let (d, r) = low_precision_sun(self.jd_epoch + t_s / 86_400.0)?;
        Ok(r * d)
    }
}

// ---------------------------------------------------------------------------------------------
// Atmosphere and shadow

/// Air density along the trajectory.
pub trait AtmosphereModel: Send + Sync {
    /// Density, kg/m³, at time `t_s`, inertial position `r_m` (m) and altitude `altitude_m`
    /// (m above the reference sphere of the force model).
    ///
    /// # Errors
    /// Whatever the model cannot give there (named in the error).
    fn density_kg_m3(&self, t_s: f64, r_m: &Vec3, altitude_m: f64) -> Result<f64>;
}

impl AtmosphereModel for ExponentialAtmosphere {
    /// [`ExponentialAtmosphere::density`] at `altitude_m`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `altitude_m` below −100 km or not finite.
    fn density_kg_m3(&self, _t_s: f64, _r_m: &Vec3, altitude_m: f64) -> Result<f64> {
        self.density(altitude_m)
    }
}

/// No atmosphere (ρ = 0): SRP-only runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NoAtmosphere;

impl AtmosphereModel for NoAtmosphere {
    /// 0.
    ///
    /// # Errors
    /// None.
    fn density_kg_m3(&self, _t_s: f64, _r_m: &Vec3, _altitude_m: f64) -> Result<f64> {
        Ok(0.0)
    }
}

/// The Earth shadow model multiplying the SRP acceleration ([`crate::leo::shadow`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shadow {
    /// Always in sunlight (the paper).
    #[default]
    Off,
    /// [`shadow::cylindrical`].
    Cylindrical,
    /// [`shadow::conical`] with penumbra (Sun radius [`crate::R_SUN_M`]).
    Conical,
}

// ---------------------------------------------------------------------------------------------
// Steering

/// What a [`PlateSteering`] law sees at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeoContext {
    /// Time since the start of the run, s.
    pub t_s: f64,
    /// Inertial position, m.
    pub r_m: Vec3,
    /// Inertial velocity, m/s.
    pub v_m_s: Vec3,
    /// Unit vector from the spacecraft to the Sun, t,n,h components (r̂_s⊙ of the paper).
    pub sun_tnh: Vec3,
    /// Air density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed relative to the atmosphere, m/s (|v| without co-rotation).
    pub relative_speed_m_s: f64,
    /// Visible fraction of the solar disk (1 with [`Shadow::Off`]).
    pub sunlit_fraction: f64,
}

impl LeoContext {
    /// The t,n,h frame of the state.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` if they are zero or parallel.
    pub fn tnh(&self) -> Result<Tnh> {
        Tnh::from_state(&self.r_m, &self.v_m_s)
    }

    /// The sign of cos θ (θ the argument of latitude), +1 or −1, i.e. of di/dt per unit a_h
    /// (eq 15). The node line is ẑ × ĥ; for an equatorial orbit (|ẑ × ĥ| ≤ 1e-14) θ is measured
    /// from the inertial x axis, as [`crate::leo::Keplerian`] sets Ω = 0. cos θ = 0 gives +1.
    ///
    /// # Errors
    /// As [`LeoContext::tnh`].
    pub fn cos_latitude_sign(&self) -> Result<f64> {
        let h = self.tnh()?.h;
        let node = Vec3::z().cross(&h);
        let node = if node.norm() > 1e-14 { node } else { Vec3::x() };
        Ok(if self.r_m.dot(&node) >= 0.0 {
            1.0
        } else {
            -1.0
        })
    }
}

/// A rule giving the plate normal in t,n,h (either side of the plate; normalised by the
/// force model).
pub trait PlateSteering: Send + Sync {
    /// The plate normal, t,n,h components.
    ///
    /// # Errors
    /// Whatever the law cannot handle at this state (named in the error).
    fn normal_tnh(&self, ctx: &LeoContext) -> Result<Vec3>;

    /// A short name for reports.
    fn name(&self) -> &str;
}

/// A normal fixed in t,n,h (t̂: face-on to the flow; n̂ or ĥ: edge-on, no drag).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedNormal {
    normal: Vec3,
}

impl FixedNormal {
    /// The law with normal `normal_tnh` (normalised here).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `normal_tnh` if zero or not finite.
    pub fn new(normal_tnh: Vec3) -> Result<Self> {
        Ok(FixedNormal {
            normal: crate::unit("normal_tnh", &normal_tnh)?,
        })
    }

    /// The unit normal.
    pub fn normal(&self) -> Vec3 {
        self.normal
    }
}

impl PlateSteering for FixedNormal {
    /// The fixed normal.
    ///
    /// # Errors
    /// None.
    fn normal_tnh(&self, _ctx: &LeoContext) -> Result<Vec3> {
        Ok(self.normal)
    }

    fn name(&self) -> &str {
        "fixed_normal"
    }
}

/// Which SRP optimum of [`crate::leo::optima`] an [`InclinationOptimum`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OptimumKind {
    /// [`optima::srp_only_optimum`] (drag ignored in the choice).
    SrpOnly,
    /// [`optima::no_drag_solution`] (normal ⊥ t̂: no aerodynamic force).
    NoDrag,
}

/// The locally optimal SRP attitude for the inclination: maximises `goal`·di/dt =
/// `goal`·(r cos θ / h) a_h (eq 15) by asking [`crate::leo::optima`] for the extremum of a_h
/// with sign `goal`·sgn(cos θ) (so the sign of a_h flips twice per orbit, at the nodes'
/// quadrature points θ = ±π/2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InclinationOptimum {
    kind: OptimumKind,
    goal: i32,
}

impl InclinationOptimum {
    /// The law of `kind`, raising the inclination for `goal` = +1 and lowering it for −1.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `goal` unless it is ±1.
    pub fn new(kind: OptimumKind, goal: i32) -> Result<Self> {
        if goal != 1 && goal != -1 {
            return Err(SailError::invalid("goal", "+1 or -1", goal));
        }
        Ok(InclinationOptimum { kind, goal })
    }

    /// [`OptimumKind::SrpOnly`].
    ///
    /// # Errors
    /// As [`InclinationOptimum::new`].
    pub fn srp_only(goal: i32) -> Result<Self> {
        Self::new(OptimumKind::SrpOnly, goal)
    }

    /// [`OptimumKind::NoDrag`].
    ///
    /// # Errors
    /// As [`InclinationOptimum::new`].
    pub fn no_drag(goal: i32) -> Result<Self> {
        Self::new(OptimumKind::NoDrag, goal)
    }

    /// +1 (raise i) or −1 (lower i).
    pub fn goal(&self) -> i32 {
        self.goal
    }

    /// The optimum used.
    pub fn kind(&self) -> OptimumKind {
        self.kind
    }
}

impl PlateSteering for InclinationOptimum {
    /// The optimum normal for the a_h sign `goal`·sgn(cos θ).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` (no orbit plane) or `sun` (not a unit
    /// vector) from [`crate::leo::optima`].
    fn normal_tnh(&self, ctx: &LeoContext) -> Result<Vec3> {
        let s = ctx.cos_latitude_sign()?;
        let sign = if s * f64::from(self.goal) > 0.0 {
            1
        } else {
            -1
        };
        match self.kind {
            OptimumKind::SrpOnly => optima::srp_only_optimum(&ctx.sun_tnh, sign),
            OptimumKind::NoDrag => optima::no_drag_solution(&ctx.sun_tnh, sign),
        }
    }

    fn name(&self) -> &str {
        match (self.kind, self.goal) {
            (OptimumKind::SrpOnly, 1) => "srp_only_optimum (raise i)",
            (OptimumKind::SrpOnly, _) => "srp_only_optimum (lower i)",
            (OptimumKind::NoDrag, 1) => "no_drag_solution (raise i)",
            (OptimumKind::NoDrag, _) => "no_drag_solution (lower i)",
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The flat plate

/// Everything [`FlatPlateLeo`] computes at one state (accelerations in t,n,h, m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateEvaluation {
    /// What the law saw.
    pub context: LeoContext,
    /// The t,n,h frame (inertial unit vectors).
    pub frame: Tnh,
    /// The unit plate normal the law chose, t,n,h.
    pub normal_tnh: Vec3,
    /// SRP acceleration, shadow included.
    pub srp_tnh: Vec3,
    /// Aerodynamic (drag + lift) acceleration.
    pub aero_tnh: Vec3,
}

impl PlateEvaluation {
    /// SRP + aerodynamics, t,n,h.
    pub fn total_tnh(&self) -> Vec3 {
        self.srp_tnh + self.aero_tnh
    }

    /// SRP + aerodynamics, inertial.
    pub fn total_inertial(&self) -> Vec3 {
        self.frame.vector_to_inertial(&self.total_tnh())
    }
}

/// The paper-001 flat plate under SRP (eq 12, constant a0: not scaled with the Sun's
/// distance) and hyperthermal free-molecular flow (eqs 4–10), its normal set by a
/// [`PlateSteering`] law.
///
/// At each state: the Sun from the ephemeris (spacecraft-to-Sun direction), the density at
/// altitude |r| − R (R = [`R_EARTH_PAPER_M`] unless set), the velocity relative to the
/// atmosphere (v, or v − ω ẑ × r when co-rotating), the sunlit fraction, then the law's normal
/// and a = fraction·a_SRP + a_aero along the relative flow.
#[derive(Clone)]
pub struct FlatPlateLeo {
    plate: FlatPlate,
    law: Arc<dyn PlateSteering>,
    sun: Arc<dyn SunEphemeris>,
    atmosphere: Arc<dyn AtmosphereModel>,
    shadow: Shadow,
    earth_radius_m: f64,
    omega_rad_s: f64,
    name: String,
}

impl std::fmt::Debug for FlatPlateLeo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlatPlateLeo")
            .field("plate", &self.plate)
            .field("law", &self.law.name())
            .field("shadow", &self.shadow)
            .field("earth_radius_m", &self.earth_radius_m)
            .field("omega_rad_s", &self.omega_rad_s)
            .finish_non_exhaustive()
    }
}

impl FlatPlateLeo {
    /// The plate pointed by `law`, with the paper's setting: [`CircularSun::paper`],
    /// [`ExponentialAtmosphere`], no shadow, no co-rotation, R = [`R_EARTH_PAPER_M`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `a0`, `area_to_mass` or a gas parameter of
    /// `plate` out of range (re-checked with [`FlatPlate::new`]: its fields are public).
    pub fn new(plate: FlatPlate, law: Arc<dyn PlateSteering>) -> Result<Self> {
        let plate = FlatPlate::new(plate.a0, plate.area_to_mass, plate.gas)?;
        let name = format!("flat_plate_leo ({})", law.name());
        Ok(FlatPlateLeo {
            plate,
            law,
            sun: Arc::new(CircularSun::paper()),
            atmosphere: Arc::new(ExponentialAtmosphere),
            shadow: Shadow::Off,
            earth_radius_m: R_EARTH_PAPER_M,
            omega_rad_s: 0.0,
            name,
        })
    }

    /// A plate of area `area_m2` and mass `mass_kg` with sail efficiency `eta`: A/m =
    /// area/mass and a0 = 2ηPA/m with P = [`crate::P_1AU_N_M2`] (eq 13); otherwise as
    /// [`FlatPlateLeo::new`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `area_m2` or `mass_kg` (not finite and > 0),
    /// `eta` (outside (0, 1]) or a gas parameter.
    pub fn from_area_mass(
        area_m2: f64,
        mass_kg: f64,
        eta: f64,
        gas: FreeMolecular,
        law: Arc<dyn PlateSteering>,
    ) -> Result<Self> {
        let area = positive("area_m2", area_m2)?;
        let mass = positive("mass_kg", mass_kg)?;
        let am = area / mass;
        positive("area_m2 / mass_kg", am)?;
        let a0 = srp::characteristic_acceleration(eta, crate::P_1AU_N_M2, am)?;
        Self::new(FlatPlate::new(a0, am, gas)?, law)
    }

    /// The same model with another Sun ephemeris.
    pub fn with_sun(mut self, sun: Arc<dyn SunEphemeris>) -> Self {
        self.sun = sun;
        self
    }

    /// The same model with another atmosphere.
    pub fn with_atmosphere(mut self, atmosphere: Arc<dyn AtmosphereModel>) -> Self {
        self.atmosphere = atmosphere;
        self
    }

    /// The same model with an Earth shadow model.
    pub fn with_shadow(mut self, shadow: Shadow) -> Self {
        self.shadow = shadow;
        self
    }

    /// The same model with an atmosphere co-rotating at `omega_rad_s` about the inertial z
    /// axis (e.g. [`crate::leo::OMEGA_EARTH_RAD_S`]; 0 switches it off).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `omega_rad_s` if not finite.
    pub fn with_corotation(mut self, omega_rad_s: f64) -> Result<Self> {
        self.omega_rad_s = crate::error::finite("omega_rad_s", omega_rad_s)?;
        Ok(self)
    }

    /// The same model with another Earth radius for altitudes and shadow.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `earth_radius_m` unless finite and > 0.
    pub fn with_earth_radius(mut self, earth_radius_m: f64) -> Result<Self> {
        self.earth_radius_m = positive("earth_radius_m", earth_radius_m)?;
        Ok(self)
    }

    /// The plate.
    pub fn plate(&self) -> &FlatPlate {
        &self.plate
    }

    /// The steering law.
    pub fn law(&self) -> &dyn PlateSteering {
        self.law.as_ref()
    }

    /// The context the law sees at this state.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` (zero, not finite or parallel), the
    /// ephemeris' or atmosphere's argument, `sun_position` (the Sun at the spacecraft) or the
    /// shadow model's argument (e.g. `r` inside the Earth for [`Shadow::Conical`]).
    pub fn context(&self, t_s: f64, state: &OrbitState) -> Result<LeoContext> {
        self.context_and_frame(t_s, state).map(|(c, _, _)| c)
    }

    /// The context, the frame and the velocity relative to the air (inertial).
    fn context_and_frame(&self, t_s: f64, state: &OrbitState) -> Result<(LeoContext, Tnh, Vec3)> {
        let (r, v) = (state.r_m, state.v_m_s);
        let frame = Tnh::from_state(&r, &v)?;
        let sun = self.sun.sun_position_m(t_s)?;
        crate::leo::finite_vec("sun_position", &sun)?;
        let sun_dir = crate::unit("sun_position", &(sun - r))?;
        let altitude = r.norm() - self.earth_radius_m;
        let density = self.atmosphere.density_kg_m3(t_s, &r, altitude)?;
        if !(density.is_finite() && density >= 0.0) {
            return Err(SailError::invalid(
                "density",
                "a finite density ≥ 0 kg/m³ from the atmosphere model",
                density,
            ));
        }
        let v_rel = relative_velocity(&r, &v, self.omega_rad_s)?;
        let sunlit = match self.shadow {
            Shadow::Off => 1.0,
            Shadow::Cylindrical => shadow::cylindrical(&r, &sun, self.earth_radius_m)?,
            Shadow::Conical => shadow::conical(&r, &sun, self.earth_radius_m, crate::R_SUN_M)?,
        };
        Ok((
            LeoContext {
                t_s,
                r_m: r,
                v_m_s: v,
                sun_tnh: frame.vector_from_inertial(&sun_dir),
                density_kg_m3: density,
                relative_speed_m_s: v_rel.norm(),
                sunlit_fraction: sunlit,
            },
            frame,
            v_rel,
        ))
    }

    /// Context, normal and the two accelerations at this state.
    ///
    /// # Errors
    /// As [`FlatPlateLeo::context`]; the law's error; [`SailError::InvalidArgument`] naming
    /// `normal_tnh` if the law's normal is zero or not finite.
    pub fn evaluate(&self, t_s: f64, state: &OrbitState) -> Result<PlateEvaluation> {
        let (ctx, frame, v_rel) = self.context_and_frame(t_s, state)?;
        let n = crate::unit("normal_tnh", &self.law.normal_tnh(&ctx)?)?;
        let srp = if ctx.sunlit_fraction > 0.0 {
            ctx.sunlit_fraction * self.plate.srp_acceleration(&n, &ctx.sun_tnh)?
        } else {
            Vec3::zeros()
        };
        let aero = self.plate.aero_acceleration_relative(
            &n,
            ctx.density_kg_m3,
            &frame.vector_from_inertial(&v_rel),
        )?;
        Ok(PlateEvaluation {
            context: ctx,
            frame,
            normal_tnh: n,
            srp_tnh: srp,
            aero_tnh: aero,
        })
    }
}

impl ForceModel for FlatPlateLeo {
    /// SRP + aerodynamics of [`FlatPlateLeo::evaluate`], inertial.
    ///
    /// # Errors
    /// As [`FlatPlateLeo::evaluate`].
    fn acceleration(&self, t_s: f64, state: &OrbitState) -> Result<Vec3> {
        Ok(self.evaluate(t_s, state)?.total_inertial())
    }

    fn name(&self) -> &str {
        &self.name
    }
}
