//! Force models for low Earth orbit (paper 001), to be summed with [`PointMassGravity`] in a
//! [`crate::propagation::Dynamics`]:
//!
//! - [`J2Gravity`]: the Earth's J2 perturbation alone ([`crate::leo::j2`]).
//! - [`FlatPlateLeo`]: the paper's flat plate ([`FlatPlate`]) under SRP and free-molecular
//!   drag and lift, pointed by a [`PlateSteering`] law that gives the plate normal in t,n,h
//!   (see [`crate::leo`] for the frames), with a [`SunEphemeris`] ([`CircularSun`], the
//!   paper's, by default; [`LowPrecisionSun`] for dated runs), an [`AtmosphereModel`]
//!   ([`ExponentialAtmosphere`] by default), an optional Earth [`Shadow`] (off by default)
//!   and an optional co-rotating atmosphere (off by default, as the paper).
//! - The plate laws are in [`crate::steering`].
//!
//! The inertial frame is Earth-centred with its z axis along the Earth's polar axis (J2, the
//! co-rotating atmosphere) and the equator and equinox of date (the Sun models).
//!
//! [`PointMassGravity`]: crate::propagation::PointMassGravity
//! [`CircularSun`]: super::ephemeris::CircularSun
//! [`LowPrecisionSun`]: super::ephemeris::LowPrecisionSun
//!
//! ```
//! use sail_core::leo::{FlatPlate, FreeMolecular, MU_EARTH_PAPER, R_EARTH_PAPER_M};
//! use sail_core::mission::FlatPlateLeo;
//! use sail_core::orbit::OrbitState;
//! use sail_core::propagation::{Dynamics, ForceModel, PointMassGravity};
//! use sail_core::steering::{InclinationGoal, InclinationOptimum};
//! use std::sync::Arc;
//! let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default())?;
//! let sail = FlatPlateLeo::new(plate, Arc::new(InclinationOptimum::srp_only(InclinationGoal::Raise)))?;
//! let s0 = OrbitState::circular(MU_EARTH_PAPER, R_EARTH_PAPER_M + 700e3)?;
//! let a = sail.acceleration(0.0, &s0)?;
//! assert!(a.norm() > 0.0 && a.norm() < 2.1e-4);
//! let _dynamics = Dynamics::new().with(PointMassGravity::new(MU_EARTH_PAPER)?).with(sail);
//! # Ok::<(), sail_core::SailError>(())
//! ```

use super::ephemeris::{CircularSun, SunEphemeris};
use crate::check;
use crate::error::Result;
use crate::leo::j2::{j2_acceleration, J2_EARTH};
use crate::leo::{shadow, srp, ExponentialAtmosphere, FlatPlate, FreeMolecular};
use crate::leo::{MU_EARTH, MU_EARTH_PAPER, R_EARTH_M, R_EARTH_PAPER_M};
use crate::math::Vec3;
use crate::orbit::frames::relative_velocity_checked;
use crate::orbit::{OrbitState, Tnh};
use crate::propagation::ForceModel;
use crate::steering::{Branches, LeoContext, PlateSteering, Track};
use std::sync::{Arc, Mutex};

/// The J2 perturbation of the central body alone (add [`crate::propagation::PointMassGravity`] for the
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
    /// [`crate::SailError::InvalidArgument`] naming `mu_m3_s2`, `radius_m` or `j2` outside the
    /// domains of [`j2_acceleration`].
    pub fn new(mu_m3_s2: f64, radius_m: f64, j2: f64) -> Result<Self> {
        crate::leo::j2::check_body(mu_m3_s2, radius_m, j2)
            .map_err(|e| e.renamed(|n| if n == "mu" { "mu_m3_s2".into() } else { n }))?;
        Ok(J2Gravity {
            mu_m3_s2,
            radius_m,
            j2,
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
    /// [`crate::SailError::InvalidArgument`] naming `r` for a zero or non-finite position.
    fn acceleration(&self, _t_s: f64, state: &OrbitState) -> Result<Vec3> {
        j2_acceleration(&state.r_m, self.mu_m3_s2, self.radius_m, self.j2)
    }

    fn name(&self) -> &str {
        "j2_gravity"
    }
}

/// Air density along the trajectory.
pub trait AtmosphereModel: Send + Sync {
    /// Density, kg/m³, at time `t_s`, inertial position `r_m` (m) and altitude `altitude_m`
    /// (m above the reference sphere of the force model).
    ///
    /// # Errors
    /// Whatever the model cannot give there (named in the error).
    fn density_kg_m3(&self, t_s: f64, r_m: &Vec3, altitude_m: f64) -> Result<f64>;

    /// The smooth piece of a piecewise model in use at `altitude_m` (the exponential table's
    /// row), `None` for a smooth model (the default).
    fn piece(&self, _altitude_m: f64) -> Option<usize> {
        None
    }

    /// Density continued on `piece` (the default ignores it: a smooth model has one).
    ///
    /// # Errors
    /// As [`AtmosphereModel::density_kg_m3`], or naming `row` for a piece the model lacks.
    fn density_on_piece(
        &self,
        t_s: f64,
        r_m: &Vec3,
        altitude_m: f64,
        _piece: usize,
    ) -> Result<f64> {
        self.density_kg_m3(t_s, r_m, altitude_m)
    }
}

impl AtmosphereModel for ExponentialAtmosphere {
    /// [`ExponentialAtmosphere::density`] at `altitude_m`.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `altitude_m` below −100 km or not finite.
    fn density_kg_m3(&self, _t_s: f64, _r_m: &Vec3, altitude_m: f64) -> Result<f64> {
        self.density(altitude_m)
    }

    /// [`ExponentialAtmosphere::row_index`].
    fn piece(&self, altitude_m: f64) -> Option<usize> {
        Some(ExponentialAtmosphere::row_index(altitude_m))
    }

    /// [`ExponentialAtmosphere::density_on_row`].
    ///
    /// # Errors
    /// As [`ExponentialAtmosphere::density_on_row`].
    fn density_on_piece(
        &self,
        _t_s: f64,
        _r_m: &Vec3,
        altitude_m: f64,
        piece: usize,
    ) -> Result<f64> {
        self.density_on_row(altitude_m, piece)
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
    mu_m3_s2: f64,
    omega_rad_s: f64,
    name: String,
    held: Held,
    /// The law's [`Track`] over the held segment (a fresh one for each [`FlatPlateLeo::holding`]).
    track: Arc<Mutex<Track>>,
}

/// What [`FlatPlateLeo::held_at`] holds over an integration segment: the law's branches and
/// the atmosphere's piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Held {
    /// The law's branches ([`PlateSteering::branches`]).
    pub branches: Branches,
    /// The atmosphere's piece ([`AtmosphereModel::piece`]).
    pub piece: Option<usize>,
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
    /// [`ExponentialAtmosphere`], no shadow, no co-rotation, R = [`R_EARTH_PAPER_M`],
    /// μ = [`MU_EARTH_PAPER`] (the μ the law's context carries).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `a0`, `area_to_mass` or a gas parameter of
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
            mu_m3_s2: MU_EARTH_PAPER,
            omega_rad_s: 0.0,
            name,
            held: Held::default(),
            track: Arc::default(),
        })
    }

    /// A plate of area `area_m2` and mass `mass_kg` with sail efficiency `eta`: A/m =
    /// area/mass and a0 = 2ηPA/m with P = [`crate::P_1AU_N_M2`] (eq 13); otherwise as
    /// [`FlatPlateLeo::new`].
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `area_m2` or `mass_kg` (not finite and > 0),
    /// `eta` (outside (0, 1]) or a gas parameter.
    pub fn from_area_mass(
        area_m2: f64,
        mass_kg: f64,
        eta: f64,
        gas: FreeMolecular,
        law: Arc<dyn PlateSteering>,
    ) -> Result<Self> {
        let area = check::area("area_m2", area_m2)?;
        let mass = check::mass("mass_kg", mass_kg)?;
        let am = check::positive("area_m2 / mass_kg", area / mass, "m²/kg")?;
        let a0 = srp::characteristic_acceleration(eta, crate::P_1AU_N_M2, am)?;
        Self::new(FlatPlate::new(a0, am, gas)?, law)
    }

    /// The branches of the law and the piece of the atmosphere in use at `state`: what
    /// [`FlatPlateLeo::holding`] holds.
    ///
    /// # Errors
    /// As [`FlatPlateLeo::context`] and [`PlateSteering::branches`].
    pub fn held_at(&self, t_s: f64, state: &OrbitState) -> Result<Held> {
        let ctx = self.context(t_s, state)?;
        Ok(Held {
            branches: self.law.branches(&ctx)?,
            piece: self
                .atmosphere
                .piece(state.r_m.norm() - self.earth_radius_m),
        })
    }

    /// The same model holding `held`: the law continued on its branches
    /// ([`PlateSteering::normal_tnh_on`]) and the atmosphere on its piece
    /// ([`AtmosphereModel::density_on_piece`]), so that its acceleration is smooth up to and
    /// past the switches where they change — for an integration segment that ends at the first
    /// located switch ([`super::run_full`]). [`Held::default`] holds nothing.
    ///
    /// The law also keeps a [`Track`] over the segment (a new one here, shared by the clones
    /// of the returned model): [`PlateSteering::normal_tnh_tracked`] may follow the point it
    /// found at its last evaluation, and [`FlatPlateLeo::switching_count`] and
    /// [`FlatPlateLeo::switching_value`] include the functions that watch it.
    pub fn holding(&self, held: Held) -> FlatPlateLeo {
        FlatPlateLeo {
            held,
            track: Arc::default(),
            ..self.clone()
        }
    }

    /// What this model holds ([`Held::default`] for one that holds nothing).
    pub fn held(&self) -> Held {
        self.held
    }

    /// How many switching functions the law has here: [`PlateSteering::switching_count_on`]
    /// of the held branches on a held model, [`PlateSteering::switching_count`] otherwise.
    pub fn switching_count(&self) -> usize {
        if self.held.branches.any() {
            self.law.switching_count_on(&self.held.branches)
        } else {
            self.law.switching_count()
        }
    }

    /// The law's switching function `index` (< [`FlatPlateLeo::switching_count`]) at this
    /// state: [`PlateSteering::switching_value_on`] with the held branches and the segment's
    /// track on a held model, [`PlateSteering::switching_value`] otherwise.
    ///
    /// # Errors
    /// As [`FlatPlateLeo::context`] and the law's switching function.
    pub fn switching_value(&self, index: usize, t_s: f64, state: &OrbitState) -> Result<f64> {
        let ctx = self.context(t_s, state)?;
        if self.held.branches.any() {
            let track = *self.track.lock().unwrap_or_else(|e| e.into_inner());
            self.law
                .switching_value_on(index, &ctx, &self.held.branches, &track)
        } else {
            self.law.switching_value(index, &ctx)
        }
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
    /// [`crate::SailError::InvalidArgument`] naming `omega_rad_s` outside [`check::angular_rate`].
    pub fn with_corotation(mut self, omega_rad_s: f64) -> Result<Self> {
        self.omega_rad_s = check::angular_rate("omega_rad_s", omega_rad_s)?;
        Ok(self)
    }

    /// The same model with another Earth radius for altitudes and shadow.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `earth_radius_m` outside [`check::DISTANCE_RANGE_M`].
    pub fn with_earth_radius(mut self, earth_radius_m: f64) -> Result<Self> {
        self.earth_radius_m = check::distance("earth_radius_m", earth_radius_m)?;
        Ok(self)
    }

    /// The same model with another gravitational parameter (m³/s²) in the law's context
    /// ([`LeoContext::mu_m3_s2`]): the μ of the osculating orbit the law steers by. A
    /// [`super::LeoMission`] sets its own.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `mu_m3_s2` (see [`check::mu`]).
    pub fn with_mu(mut self, mu_m3_s2: f64) -> Result<Self> {
        self.mu_m3_s2 = check::mu(mu_m3_s2)?;
        Ok(self)
    }

    /// The gravitational parameter of the law's context, m³/s².
    pub fn mu_m3_s2(&self) -> f64 {
        self.mu_m3_s2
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
    /// [`crate::SailError::InvalidArgument`] naming `r, v` (zero, not finite or parallel), the
    /// ephemeris' or atmosphere's argument, `sun_position` (the Sun at the spacecraft) or the
    /// shadow model's argument (e.g. `r` inside the Earth for [`Shadow::Conical`]).
    pub fn context(&self, t_s: f64, state: &OrbitState) -> Result<LeoContext> {
        self.context_and_frame(t_s, state).map(|(c, _, _)| c)
    }

    /// The context, the frame and the velocity relative to the air (inertial).
    fn context_and_frame(&self, t_s: f64, state: &OrbitState) -> Result<(LeoContext, Tnh, Vec3)> {
        let r = state.r_m;
        let frame = Tnh::from_state(state)?;
        let sun = self.sun.sun_position_m(t_s)?;
        check::finite_vec("sun_position", &sun)?;
        let sun_dir = check::unit("sun_position", &(sun - r))?;
        let altitude = r.norm() - self.earth_radius_m;
        let density = match self.held.piece {
            Some(piece) => self.atmosphere.density_on_piece(t_s, &r, altitude, piece)?,
            None => self.atmosphere.density_kg_m3(t_s, &r, altitude)?,
        };
        check::non_negative("density", density, "kg/m³ from the atmosphere model")?;
        // r and v were checked by the frame, the rate when it was set
        let v_rel = relative_velocity_checked(state, self.omega_rad_s);
        let sunlit = match self.shadow {
            Shadow::Off => 1.0,
            Shadow::Cylindrical => shadow::cylindrical(&r, &sun, self.earth_radius_m)?,
            Shadow::Conical => shadow::conical(&r, &sun, self.earth_radius_m, crate::R_SUN_M)?,
        };
        Ok((
            LeoContext {
                t_s,
                r_m: r,
                v_m_s: state.v_m_s,
                sun_tnh: frame.vector_from_inertial(&sun_dir),
                density_kg_m3: density,
                relative_speed_m_s: v_rel.norm(),
                sunlit_fraction: sunlit,
                mu_m3_s2: self.mu_m3_s2,
            },
            frame,
            v_rel,
        ))
    }

    /// Context, normal and the two accelerations at this state.
    ///
    /// # Errors
    /// As [`FlatPlateLeo::context`]; the law's error; [`crate::SailError::InvalidArgument`] naming
    /// `normal_tnh` if the law's normal is zero or not finite.
    pub fn evaluate(&self, t_s: f64, state: &OrbitState) -> Result<PlateEvaluation> {
        let (ctx, frame, v_rel) = self.context_and_frame(t_s, state)?;
        let n = if self.held.branches.any() {
            let mut track = self.track.lock().unwrap_or_else(|e| e.into_inner());
            self.law
                .normal_tnh_tracked(&ctx, &self.held.branches, &mut track)?
        } else {
            self.law.normal_tnh(&ctx)?
        };
        let n = check::unit("normal_tnh", &n)?;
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
