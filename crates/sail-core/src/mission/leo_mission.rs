//! A low-Earth-orbit mission of paper 001 §V: the initial orbit, the start (the Sun's
//! longitude or an epoch), the flat plate, the atmosphere, the optional Earth shadow and J2,
//! the steering law, the duration and how to propagate ([`LeoMission`]); run it with
//! [`LeoMission::run`] (the full run of [`super::leo_run`] or the orbit-averaged one of
//! [`super::averaged`]).
//!
//! ## The paper's study ([`LeoMission::paper`])
//! μ = 398600 km³/s² ([`MU_EARTH_PAPER`]), R_E = 6378.16 km ([`R_EARTH_PAPER_M`]);
//! σ_n = σ_t = 0.8, v_b/v = 0.05 ([`FreeMolecular::default`]); η = 0.85, P = 4.56e-6 N/m²,
//! A/m = a0/(2ηP); a0 constant (not scaled with the Sun's distance); the exponential table of
//! [`ExponentialAtmosphere`] with q from the inertial speed (a non-rotating atmosphere); no
//! Earth shadow, no J2; the Sun direction s = (cos L, cos ε sin L, sin ε sin L) in the
//! equatorial frame with ε = 23.44°, L = 2πt/365.25 d, L = 0 at t = 0; the start
//! r0 = (R_E + h0, 0, 0), v0 = (0, √(μ/r0), 0) (circular, equatorial, prograde); the attitude
//! recomputed at every right-hand-side evaluation; gains are final minus initial osculating
//! elements.

use super::ephemeris::{CircularSun, LowPrecisionSun, SunEphemeris};
use super::heliocentric::DAY_S;
use super::leo::{AtmosphereModel, FlatPlateLeo, J2Gravity, NoAtmosphere, Shadow};
use crate::check;
use crate::error::{Result, SailError};
use crate::leo::j2::J2_EARTH;
use crate::leo::sun::OBLIQUITY_PAPER_RAD;
use crate::leo::{srp, ExponentialAtmosphere, FlatPlate, FreeMolecular};
use crate::leo::{ETA_PAPER, MU_EARTH_PAPER, R_EARTH_PAPER_M};
use crate::math::Vec3;
use crate::orbit::{Keplerian, OrbitState};
use crate::steering::PlateSteering;
use std::sync::Arc;

/// The year of the paper's Sun, 365.25 d, s.
pub const PAPER_YEAR_S: f64 = 365.25 * DAY_S;

/// The averaged run's default relative tolerance. The averaged rates are those of a frozen
/// revolution and differ from the full run's: over the year of Table 1's nine cells the
/// averaged gains at 1e-6 are within 4.1e-4° (Δi) and 0.31 km (Δa) of those at 1e-10 (and
/// within 4.2e-4° and 0.21 km of those at 1e-7), in 21–33 % of the evaluations (1e-7:
/// 30–42 %), while the averaged gains at 1e-6 lie up to 0.0021° and 0.54 km from the full
/// run's (at its default [`FULL_RTOL`]; at 1e-10, up to 0.8 km: the frozen revolution's own
/// error). At 1e-5 the 700 km / 0.3 mm/s² cell moves by 0.0031° and 1.2 km.
pub const AVERAGED_RTOL: f64 = 1e-6;

/// The full run's default relative tolerance ([`LeoMission::rtol`]). Over the year of
/// Table 1's nine cells the gains at 1e-9 lie within 0.00086° (Δi) and 0.96 km (Δa) of a
/// reference run (equinoctial elements, rtol 1e-12, the table's rows located), about as close
/// as at 1e-10 (0.00059°, 0.93 km: what is left there is the rows stepped through), in 76 % of
/// the evaluations of 1e-10; at 1e-8 they lie up to 0.0061° and 4.2 km from it.
pub const FULL_RTOL: f64 = 1e-9;

/// The largest number of samples of a run.
pub const MAX_SAMPLES: f64 = 1e7;

/// Where the run starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InitialOrbit {
    /// Osculating elements (an ellipse).
    Elements(Keplerian),
    /// An inertial state.
    State(OrbitState),
}

/// Where the Sun is at t = 0, and how it moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SunStart {
    /// The paper's circular Sun ([`CircularSun`], obliquity 23.44°, 1 AU) at ecliptic
    /// longitude `lambda0_rad` at t = 0, going round once per `period_s`.
    Circular {
        /// Ecliptic longitude at t = 0, rad.
        lambda0_rad: f64,
        /// Period, s (the paper: [`PAPER_YEAR_S`]).
        period_s: f64,
    },
    /// The low-precision Sun ([`LowPrecisionSun`]) with t = 0 at the Julian date `jd`.
    Epoch {
        /// Julian date at t = 0.
        jd: f64,
    },
}

/// The air.
#[derive(Clone)]
pub enum LeoAtmosphere {
    /// The exponential table ([`ExponentialAtmosphere`]). Its density is continuous across
    /// the row boundaries (to the 4 digits of the table, 1.4e-3 at 25 km, ≤ 1e-4 above);
    /// its slope changes there. The full run locates them only with
    /// [`Switches::LocateWithRows`].
    Exponential,
    /// No air (SRP only).
    None,
    /// Any model.
    Model(Arc<dyn AtmosphereModel>),
}

impl std::fmt::Debug for LeoAtmosphere {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            LeoAtmosphere::Exponential => "Exponential",
            LeoAtmosphere::None => "None",
            LeoAtmosphere::Model(_) => "Model(..)",
        })
    }
}

/// How the attitude follows the state in the full run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeMode {
    /// The law is asked at every right-hand-side evaluation (the paper's study).
    Recomputed,
    /// The law is asked at the start of each interval of `interval_s` and its normal is held
    /// fixed in t,n,h over it (as a fixed-step integrator holding the attitude over a step).
    /// The switches then happen at the next interval boundary, late by up to `interval_s`.
    /// Measured over one year at 700 km, a0 = 0.2 mm/s², under the no-drag law: holding for
    /// 60 s lowers Δi by 0.28 % (6.5185° against 6.5371°), holding for 10 s by 0.04 %; and it
    /// costs more, every interval being a restart (7.0 s and 39 s against 2.4 s).
    Held {
        /// Length of each interval, s.
        interval_s: f64,
    },
}

/// What the full run does at the law's switches (and the exponential table's rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switches {
    /// Locate each zero of the law's switching functions as an event and restart the
    /// integrator there; step through the exponential table's row boundaries, where the
    /// density is continuous and only its slope changes (a kink of the right-hand side, which
    /// the adaptive step crosses without grinding). One year at 700 km, 0.2 mm/s²: 20 291
    /// switches located, against 57 696 with [`Switches::LocateWithRows`].
    Locate,
    /// Locate the law's switches and each crossing of a row altitude of the exponential
    /// table, the segment holding the row of its start (for convergence studies).
    LocateWithRows,
    /// Let the adaptive integrator step through them all (for convergence studies).
    Ignore,
}

/// The coordinates the full run integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FullCoordinates {
    /// The ECI position and velocity under gravity and the plate: the integrator's error is
    /// relative to |r| and |v|, i.e. to the Keplerian motion, ~10⁴ times the plate's
    /// acceleration in LEO.
    Cartesian,
    /// The modified equinoctial elements (p, f, g, h, k, L) under the perturbation alone
    /// (the Gauss equations of [`crate::orbit::gauss::equinoctial_rates`]): the error is
    /// relative to the elements, which only the perturbation changes; L restarts in
    /// (−π, π] at each segment. Singular only for a retrograde equatorial orbit.
    Equinoctial,
}

/// Full Cartesian run or orbit-averaged run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Propagation {
    /// ECI Cartesian state, DOP853 ([`super::leo_run`]).
    Full,
    /// Orbit-averaged Gauss rates, DOP853 on the mean elements ([`super::averaged`]).
    Averaged,
}

/// A LEO mission: everything a run needs. Fields are public; [`LeoMission::validate`] (called
/// by every run) checks them all.
#[derive(Clone)]
pub struct LeoMission {
    /// Gravitational parameter of the Earth, m³/s².
    pub mu_m3_s2: f64,
    /// Earth radius for altitudes, the atmosphere and the shadow, m.
    pub earth_radius_m: f64,
    /// The initial orbit.
    pub initial: InitialOrbit,
    /// The Sun.
    pub sun: SunStart,
    /// The flat plate (a0, A/m, gas).
    pub plate: FlatPlate,
    /// The atmosphere.
    pub atmosphere: LeoAtmosphere,
    /// Rotation rate of the atmosphere about the z axis, rad/s (0: non-rotating, the paper).
    pub corotation_rad_s: f64,
    /// The Earth shadow model.
    pub shadow: Shadow,
    /// Add the Earth's J2 ([`J2_EARTH`] about `earth_radius_m`).
    pub j2: bool,
    /// The steering law.
    pub law: Arc<dyn PlateSteering>,
    /// Length of the run, s.
    pub duration_s: f64,
    /// Spacing of the time series, s; the final time is always included.
    pub sample_step_s: f64,
    /// Altitude at which the run ends as an impact, m (≥ 0; default 0, the surface).
    pub floor_altitude_m: f64,
    /// Full or averaged.
    pub propagation: Propagation,
    /// The attitude in the full run.
    pub attitude: AttitudeMode,
    /// The switches in the full run.
    pub switches: Switches,
    /// The coordinates of the full run.
    pub coordinates: FullCoordinates,
    /// Relative tolerance of the integrator in the full run (absolute: this times the initial
    /// |r| and |v|, or p and 1 for the equinoctial elements; default [`FULL_RTOL`]).
    pub rtol: f64,
    /// Relative tolerance of the integrator in the averaged run (absolute: this times p and 1
    /// for the mean elements; default [`AVERAGED_RTOL`]).
    pub averaged_rtol: f64,
    /// Most integrator step attempts over the whole run.
    pub max_steps: usize,
    /// Simulated time between calls of the progress callback, s.
    pub progress_step_s: f64,
    /// Revolutions (of the initial orbit) run in the full mode before the averaged mode takes
    /// over from the osculating state reached (≥ 0; default 1). From a circular equatorial
    /// start the first revolution sets the node (pushed by the law, it settles ~90° ahead of
    /// the start, where the orbit-averaged rates with i = 0 would put it at the start).
    pub averaged_warmup_revolutions: f64,
}

impl std::fmt::Debug for LeoMission {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LeoMission")
            .field("initial", &self.initial)
            .field("sun", &self.sun)
            .field("plate", &self.plate)
            .field("atmosphere", &self.atmosphere)
            .field("shadow", &self.shadow)
            .field("j2", &self.j2)
            .field("law", &self.law.name())
            .field("duration_s", &self.duration_s)
            .field("propagation", &self.propagation)
            .field("attitude", &self.attitude)
            .field("coordinates", &self.coordinates)
            .finish_non_exhaustive()
    }
}

impl LeoMission {
    /// The paper's study (see the module docs) starting on a circular equatorial orbit at
    /// `altitude_m`, with characteristic acceleration `a0_m_s2`, for `duration_s`, steered by
    /// `law`: one sample a day, floor at the surface, full run, attitude recomputed, switches
    /// located, rtol [`FULL_RTOL`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `altitude_m` (not finite, or not above the
    /// surface), `a0` (not finite and > 0, or above [`crate::leo::plate::MAX_A0_M_S2`]) or
    /// `duration_s` (not finite and > 0).
    pub fn paper(
        altitude_m: f64,
        a0_m_s2: f64,
        duration_s: f64,
        law: Arc<dyn PlateSteering>,
    ) -> Result<Self> {
        check::positive("altitude_m", altitude_m, "m above the surface")?;
        check::positive("a0", a0_m_s2, "m/s²")?;
        check::positive("duration_s", duration_s, "s")?;
        let am = srp::area_to_mass_from_a0(a0_m_s2, ETA_PAPER, crate::P_1AU_N_M2)?;
        let plate = FlatPlate::new(a0_m_s2, am, FreeMolecular::default())?;
        let r0 = R_EARTH_PAPER_M + altitude_m;
        let state = OrbitState::new(
            Vec3::new(r0, 0.0, 0.0),
            Vec3::new(0.0, (MU_EARTH_PAPER / r0).sqrt(), 0.0),
        );
        let m = LeoMission {
            mu_m3_s2: MU_EARTH_PAPER,
            earth_radius_m: R_EARTH_PAPER_M,
            initial: InitialOrbit::State(state),
            sun: SunStart::Circular {
                lambda0_rad: 0.0,
                period_s: PAPER_YEAR_S,
            },
            plate,
            atmosphere: LeoAtmosphere::Exponential,
            corotation_rad_s: 0.0,
            shadow: Shadow::Off,
            j2: false,
            law,
            duration_s,
            sample_step_s: DAY_S,
            floor_altitude_m: 0.0,
            propagation: Propagation::Full,
            attitude: AttitudeMode::Recomputed,
            switches: Switches::Locate,
            coordinates: FullCoordinates::Cartesian,
            rtol: FULL_RTOL,
            averaged_rtol: AVERAGED_RTOL,
            max_steps: 100_000_000,
            progress_step_s: DAY_S,
            averaged_warmup_revolutions: 1.0,
        };
        m.validate()?;
        Ok(m)
    }

    /// The initial inertial state.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `initial` (elements out of range, or a state that
    /// is not finite).
    pub fn initial_state(&self) -> Result<OrbitState> {
        let s = match self.initial {
            InitialOrbit::Elements(el) => el
                .to_state(self.mu_m3_s2)
                .map_err(|e| e.renamed(|n| format!("initial.{n}")))?,
            InitialOrbit::State(s) => s,
        };
        check::finite_vec("initial.r_m", &s.r_m)?;
        check::finite_vec("initial.v_m_s", &s.v_m_s)?;
        Ok(s)
    }

    /// The osculating elements of the initial state.
    ///
    /// # Errors
    /// As [`LeoMission::initial_state`]; [`SailError::InvalidArgument`] naming `initial` for a
    /// state with no orbit plane.
    pub fn initial_elements(&self) -> Result<Keplerian> {
        Keplerian::from_state(&self.initial_state()?, self.mu_m3_s2)
            .map_err(|e| e.renamed(|n| format!("initial ({n})")))
    }

    /// Checks every field (before anything runs).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2`, `earth_radius_m`, `initial` (not an
    /// ellipse, or a perigee at or below the floor), `sun` (the ephemeris' argument), a plate
    /// field (`a0`, `area_to_mass`, a gas parameter), `corotation_rad_s`, `duration_s`,
    /// `sample_step_s` (or more than [`MAX_SAMPLES`] samples), `floor_altitude_m`,
    /// `attitude.interval_s`, `rtol` or `averaged_rtol` (outside [1e-14, 1e-3]), `max_steps` (0),
    /// `progress_step_s` or `averaged_warmup_revolutions` (outside [0, 1000]).
    pub fn validate(&self) -> Result<()> {
        check::mu(self.mu_m3_s2)?;
        check::positive("earth_radius_m", self.earth_radius_m, "m")?;
        FlatPlate::new(self.plate.a0, self.plate.area_to_mass, self.plate.gas)?;
        check::angular_rate("corotation_rad_s", self.corotation_rad_s)?;
        check::positive("duration_s", self.duration_s, "s")?;
        check::positive("sample_step_s", self.sample_step_s, "s")?;
        if (self.duration_s / self.sample_step_s).ceil() > MAX_SAMPLES {
            return Err(SailError::invalid(
                "sample_step_s",
                "at most 10⁷ samples over the run",
                self.sample_step_s,
            ));
        }
        check::non_negative("floor_altitude_m", self.floor_altitude_m, "m")?;
        if let AttitudeMode::Held { interval_s } = self.attitude {
            check::positive("attitude.interval_s", interval_s, "s")?;
        }
        check::in_range("rtol", self.rtol, 1e-14, 1e-3)?;
        check::in_range("averaged_rtol", self.averaged_rtol, 1e-14, 1e-3)?;
        if self.max_steps == 0 {
            return Err(SailError::invalid("max_steps", "at least 1", 0));
        }
        check::positive("progress_step_s", self.progress_step_s, "s")?;
        check::in_range(
            "averaged_warmup_revolutions",
            self.averaged_warmup_revolutions,
            0.0,
            1e3,
        )?;
        self.sun_ephemeris()?;
        let el = self.initial_elements()?;
        if el.e.is_nan() || el.e >= 1.0 {
            return Err(SailError::invalid(
                "initial",
                "an elliptic orbit (e < 1)",
                el.e,
            ));
        }
        let perigee = el.a_m * (1.0 - el.e) - self.earth_radius_m;
        if perigee.is_nan() || perigee <= self.floor_altitude_m {
            return Err(SailError::invalid(
                "initial",
                format!(
                    "a perigee altitude above the floor ({} m)",
                    self.floor_altitude_m
                ),
                perigee,
            ));
        }
        Ok(())
    }

    /// The Sun ephemeris of [`LeoMission::sun`].
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sun.lambda0_rad`, `sun.period_s` or `sun.jd`.
    pub fn sun_ephemeris(&self) -> Result<Arc<dyn SunEphemeris>> {
        Ok(match self.sun {
            SunStart::Circular {
                lambda0_rad,
                period_s,
            } => Arc::new(
                CircularSun::new(lambda0_rad, period_s, OBLIQUITY_PAPER_RAD, crate::AU_M)
                    .map_err(|e| e.renamed(|n| format!("sun.{n}")))?,
            ),
            SunStart::Epoch { jd } => {
                Arc::new(LowPrecisionSun::new(jd).map_err(|e| e.renamed(|_| "sun.jd".into()))?)
            }
        })
    }

    /// The plate force model under `law` with this mission's Sun, atmosphere, shadow,
    /// co-rotation, Earth radius and μ (so the law steers by the osculating orbit about the
    /// mission's μ, [`crate::steering::LeoContext::mu_m3_s2`]). Below the surface the atmosphere is asked for the density
    /// at the surface: only trial stages of the step that crosses the floor go there, and the
    /// run ends at the floor (impact) before any accepted state does.
    ///
    /// # Errors
    /// As [`LeoMission::validate`] for the fields it uses.
    pub fn force_model(&self, law: Arc<dyn PlateSteering>) -> Result<FlatPlateLeo> {
        let atmosphere: Arc<dyn AtmosphereModel> = match &self.atmosphere {
            LeoAtmosphere::Exponential => Arc::new(AboveSurface(Arc::new(ExponentialAtmosphere))),
            LeoAtmosphere::None => Arc::new(NoAtmosphere),
            LeoAtmosphere::Model(m) => Arc::new(AboveSurface(m.clone())),
        };
        FlatPlateLeo::new(self.plate, law)?
            .with_sun(self.sun_ephemeris()?)
            .with_atmosphere(atmosphere)
            .with_shadow(self.shadow)
            .with_corotation(self.corotation_rad_s)?
            .with_earth_radius(self.earth_radius_m)?
            .with_mu(self.mu_m3_s2)
    }

    /// J2 of this mission's Earth, when on.
    ///
    /// # Errors
    /// As [`J2Gravity::new`].
    pub fn j2_model(&self) -> Result<Option<J2Gravity>> {
        self.j2
            .then(|| J2Gravity::new(self.mu_m3_s2, self.earth_radius_m, J2_EARTH))
            .transpose()
    }

    /// The initial Keplerian period, s.
    ///
    /// # Errors
    /// As [`LeoMission::initial_elements`].
    pub fn initial_period_s(&self) -> Result<f64> {
        let a = self.initial_elements()?.a_m;
        Ok(std::f64::consts::TAU * (a.powi(3) / self.mu_m3_s2).sqrt())
    }

    /// The output times: k·`sample_step_s` below `duration_s`, then `duration_s`.
    pub(crate) fn sample_times(&self) -> Vec<f64> {
        let n = (self.duration_s / self.sample_step_s).ceil() as usize;
        let mut times: Vec<f64> = (0..n)
            .map(|k| k as f64 * self.sample_step_s)
            .filter(|t| *t < self.duration_s)
            .collect();
        times.push(self.duration_s);
        times
    }
}

/// An atmosphere asked at max(altitude, 0).
struct AboveSurface(Arc<dyn AtmosphereModel>);

impl AtmosphereModel for AboveSurface {
    fn density_kg_m3(&self, t_s: f64, r_m: &Vec3, altitude_m: f64) -> Result<f64> {
        self.0.density_kg_m3(t_s, r_m, altitude_m.max(0.0))
    }

    fn piece(&self, altitude_m: f64) -> Option<usize> {
        self.0.piece(altitude_m.max(0.0))
    }

    fn density_on_piece(&self, t_s: f64, r_m: &Vec3, altitude_m: f64, piece: usize) -> Result<f64> {
        self.0
            .density_on_piece(t_s, r_m, altitude_m.max(0.0), piece)
    }
}
