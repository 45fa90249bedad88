//! Steering laws: how a sail is pointed, given the state. Every law lives here, built on the
//! attitudes of [`crate::guidance`] and the optima of [`crate::leo::optima`]; the force models
//! of [`crate::mission`] ask a law at every evaluation.
//!
//! - [`SteeringLaw`] (a tensor sail: the rotation from its body frame to the inertial frame,
//!   from a [`LawContext`]): [`FixedSunAngle`], [`FlatSailMaxEnergy`] (eq 107), [`MaxEnergy`]
//!   (eqs 102–104, planar or over all attitudes).
//! - [`PlateSteering`] (paper 001's flat plate: its normal in t,n,h, from a [`LeoContext`]):
//!   [`FixedNormal`], [`InclinationOptimum`], [`ConstrainedAttitude`] (the combined SRP +
//!   atmosphere law of paper 001 §III-C and any objective over Gauss rates, in `constrained`).
//!
//! Local orbit frame (heliocentric laws): r̂ radial (from the central body to the sail), ĥ the
//! orbit normal (r × v), θ̂ = ĥ × r̂ transverse. A planar law with sun-line angle α (eq 73,
//! δ = 0) puts the Sun-to-sail direction at r̂_body = (−sin α, 0, −cos α); eq 103's T then maps
//! body components to (radial, out-of-plane, transverse) = (F_r, F_{r×θ}, F_θ), with the
//! body y axis along −ĥ.

pub mod constrained;

pub use constrained::{ConstrainedAttitude, NEWBORN_STEP_FACTOR};

use crate::check;
use crate::error::{Result, SailError};
use crate::guidance::{max_dot_attitude, max_energy_alpha_in, PlanarRange};
use crate::leo::optima::{self, Extremum};
use crate::math::{Mat3, Vec3};
use crate::orbit::{OrbitState, Rth, Tnh};
use crate::sail::Sail;

/// What a steering law sees at one instant (inertial frame, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawContext {
    /// Time since the start of the run, s.
    pub t_s: f64,
    /// Position of the sail relative to the central body, m.
    pub r_m: Vec3,
    /// Velocity relative to the central body, m/s.
    pub v_m_s: Vec3,
    /// Unit vector from the Sun to the sail.
    pub sun_to_sail: Vec3,
    /// Distance from the Sun, m.
    pub sun_distance_m: f64,
    /// Gravitational parameter of the central body, m³/s².
    pub mu_m3_s2: f64,
}

impl LawContext {
    /// The local orbit frame (r̂, θ̂, ĥ).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` if they are zero, not finite or parallel.
    pub fn orbit_frame(&self) -> Result<(Vec3, Vec3, Vec3)> {
        let f = Rth::from_state(&OrbitState::new(self.r_m, self.v_m_s))?;
        Ok((f.r, f.theta, f.h))
    }
}

/// A rule that points the sail.
pub trait SteeringLaw: Send + Sync {
    /// Rotation taking sail body coordinates to inertial coordinates.
    ///
    /// # Errors
    /// Whatever the law cannot handle for this state (named in the error).
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3>;

    /// A short name for reports.
    fn name(&self) -> &str;
}

/// Body-to-inertial rotation of a planar attitude with sun-line angle `alpha` (rad), δ = 0,
/// in the local frame (r̂, θ̂, ĥ): inertial = [r̂ ĥ θ̂] · T(α) · body (eq 103).
pub fn planar_body_to_inertial(r_hat: &Vec3, theta_hat: &Vec3, h_hat: &Vec3, alpha: f64) -> Mat3 {
    let (s, c) = alpha.sin_cos();
    let t = Mat3::new(-s, 0.0, -c, 0.0, -1.0, 0.0, c, 0.0, -s);
    Mat3::from_columns(&[*r_hat, *h_hat, *theta_hat]) * t
}

/// [`planar_body_to_inertial`] for a caller's frame: checks that (`r_hat`, `theta_hat`,
/// `h_hat`) is a right-handed orthonormal triad (to [`check::ROTATION_TOLERANCE`]) and that
/// `alpha` is finite.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `r_hat, theta_hat, h_hat` for a triad that is not
/// right-handed and orthonormal, or `alpha` if not finite.
pub fn planar_attitude(r_hat: &Vec3, theta_hat: &Vec3, h_hat: &Vec3, alpha: f64) -> Result<Mat3> {
    check::rotation(
        "r_hat, theta_hat, h_hat",
        &Mat3::from_columns(&[*r_hat, *theta_hat, *h_hat]),
    )?;
    check::finite("alpha", alpha)?;
    Ok(planar_body_to_inertial(r_hat, theta_hat, h_hat, alpha))
}

/// A fixed sun-line angle in the orbit plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedSunAngle {
    /// Sun-line angle α, rad (0 faces the Sun).
    pub alpha: f64,
}

impl SteeringLaw for FixedSunAngle {
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3> {
        let (r, th, h) = ctx.orbit_frame()?;
        Ok(planar_body_to_inertial(&r, &th, &h, self.alpha))
    }
    fn name(&self) -> &str {
        "fixed_sun_angle"
    }
}

/// The locally optimal energy law of an ideal flat sail about the Sun (paper 000, eq 107, after
/// McInnes): the sun-line angle that maximizes da/dt = (2a²/h)[e sin f F_r + (1 + e cos f) F_θ]
/// for the ideal flat-sail force F_p = 2PA(cos³α, 0, sin α cos²α) (eq 106), i.e. the root of
/// 0 = 2(1 + e cos f) − 6 e sin f tan α − 4(1 + e cos f) tan²α that gives the larger rate.
/// Applied to any sail it points that sail as if it were flat and ideal (the comparison law of
/// the paper's Figs 2–3). The central body of the [`LawContext`] must be the Sun.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FlatSailMaxEnergy;

impl FlatSailMaxEnergy {
    /// The optimal α (rad, in (−π/2, π/2)) for 1 + e cos f = `one_plus_e_cos_f` (> 0: it is
    /// p/r on any conic) and e sin f = `e_sin_f`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `one_plus_e_cos_f` unless finite and > 0, or
    /// `e_sin_f` unless finite.
    pub fn sun_angle(one_plus_e_cos_f: f64, e_sin_f: f64) -> Result<f64> {
        let (c, s) = (one_plus_e_cos_f, e_sin_f);
        check::positive("one_plus_e_cos_f", c, "(p / r)")?;
        check::finite("e_sin_f", s)?;
        // 2c T² + 3s T − c = 0: real roots of opposite sign (product −1/2), computed without
        // cancellation.
        let q = -0.5 * (3.0 * s + (9.0 * s * s + 8.0 * c * c).sqrt().copysign(s));
        let rate = |t: f64| (s + c * t) / (1.0 + t * t).powf(1.5); // ∝ cos³α (s + c tan α)
        let (t1, t2) = (q / (2.0 * c), -c / q);
        Ok(if rate(t1) >= rate(t2) { t1 } else { t2 }.atan())
    }

    /// The optimal α for the osculating orbit of `ctx` (1 + e cos f = h²/(μr),
    /// e sin f = h (r·v)/(μr)).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `mu_m3_s2` unless finite and > 0, or `state` for
    /// r = 0 or r ∥ v.
    pub fn sun_angle_at(ctx: &LawContext) -> Result<f64> {
        let mu = check::mu(ctx.mu_m3_s2)?;
        let r = ctx.r_m.norm();
        let h = ctx.r_m.cross(&ctx.v_m_s).norm();
        if !(r > 0.0 && h > 0.0 && r.is_finite() && h.is_finite()) {
            return Err(SailError::invalid(
                "r, v",
                "a non-zero position and velocity that are not parallel",
                [r, h],
            ));
        }
        FlatSailMaxEnergy::sun_angle(h * h / (mu * r), h * ctx.r_m.dot(&ctx.v_m_s) / (mu * r))
    }
}

impl SteeringLaw for FlatSailMaxEnergy {
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3> {
        let alpha = FlatSailMaxEnergy::sun_angle_at(ctx)?;
        let (r, th, h) = ctx.orbit_frame()?;
        Ok(planar_body_to_inertial(&r, &th, &h, alpha))
    }
    fn name(&self) -> &str {
        "flat_sail_max_energy"
    }
}

/// The generalized-model maximum-energy law (eqs 102–104): at each instant the attitude that
/// maximizes da/dt, i.e. F·v̂. Planar: δ = 0 with the body y axis along −ĥ and α from
/// [`crate::guidance::max_energy_alpha_planar`]; three-dimensional: [`max_dot_attitude`] with d = v̂.
#[derive(Debug, Clone)]
pub struct MaxEnergy {
    sail: Sail,
    attitudes: Attitudes,
    range: PlanarRange,
}

/// Which attitudes a law chooses among.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Attitudes {
    /// In the orbit plane: δ = 0 with the body y axis along −ĥ (the paper's study).
    Planar,
    /// Every attitude: the Sun direction in the body frame and the roll about the Sun line.
    All,
}

impl MaxEnergy {
    /// The law for `sail` over `attitudes`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
    pub fn new(sail: Sail, attitudes: Attitudes) -> Result<Self> {
        let range = PlanarRange::of(&sail)?;
        Ok(MaxEnergy {
            sail,
            attitudes,
            range,
        })
    }
}

impl SteeringLaw for MaxEnergy {
    fn body_to_inertial(&self, ctx: &LawContext) -> Result<Mat3> {
        let (r, th, h) = ctx.orbit_frame()?;
        let v = ctx.v_m_s;
        if self.attitudes == Attitudes::Planar {
            // v = (μ/h)(e sin f r̂ + (1 + e cos f) θ̂): the weights are v's components
            let alpha = max_energy_alpha_in(&self.sail, &self.range, v.dot(&r), v.dot(&th))?;
            Ok(planar_body_to_inertial(&r, &th, &h, alpha))
        } else {
            Ok(
                max_dot_attitude(&self.sail, &v, &ctx.sun_to_sail, ctx.sun_distance_m)?
                    .body_to_frame,
            )
        }
    }
    fn name(&self) -> &str {
        if self.attitudes == Attitudes::Planar {
            "max_energy"
        } else {
            "max_energy_3d"
        }
    }
}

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
    /// Visible fraction of the solar disk (1 without an Earth shadow).
    pub sunlit_fraction: f64,
    /// Gravitational parameter of the central body, m³/s² (the force model's, which a
    /// [`crate::mission::LeoMission`] sets to its own): the osculating orbit a law reads from
    /// `r_m`, `v_m_s` is the one about this μ.
    pub mu_m3_s2: f64,
}

impl LeoContext {
    /// The t,n,h frame of the state.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` if they are zero or parallel.
    pub fn tnh(&self) -> Result<Tnh> {
        Tnh::from_state(&OrbitState::new(self.r_m, self.v_m_s))
    }

    /// The sign of cos θ (θ the argument of latitude), +1 or −1, i.e. of di/dt per unit a_h
    /// (eq 15). The node line is ẑ × ĥ; for an equatorial orbit (|ẑ × ĥ| ≤ [`crate::orbit::DEGENERATE`]) θ is measured
    /// from the inertial x axis, as [`crate::orbit::Keplerian`] sets Ω = 0. cos θ = 0 gives +1.
    ///
    /// # Errors
    /// As [`LeoContext::tnh`].
    pub fn cos_latitude_sign(&self) -> Result<f64> {
        let h = self.tnh()?.h;
        let node = Vec3::z().cross(&h);
        let node = if node.norm() > crate::orbit::DEGENERATE {
            node
        } else {
            Vec3::x()
        };
        Ok(if self.r_m.dot(&node) >= 0.0 {
            1.0
        } else {
            -1.0
        })
    }

    /// `sign` (±1, the side of cos θ a law is on) as the branch a [`Branches`] entry holds, or 0
    /// where [`LeoContext::cos_latitude_switch`] is zero or disagrees with it (an equatorial
    /// orbit: θ is measured from the x axis there and no event marks its zeros).
    pub fn cos_latitude_branch(&self, sign: f64) -> i8 {
        let g = self.cos_latitude_switch();
        if g != 0.0 && g.signum() == sign {
            sign as i8
        } else {
            0
        }
    }

    /// (|r|² v_z − z (r·v))/(|r|²|v|) = cos θ sin i cos γ (γ the flight-path angle): smooth in
    /// the state, with the sign of cos θ on an inclined orbit (0 for a zero state).
    pub fn cos_latitude_switch(&self) -> f64 {
        let (r, v) = (self.r_m, self.v_m_s);
        let scale = r.norm_squared() * v.norm();
        let g = r.norm_squared() * v.z - r.z * r.dot(&v);
        if scale > 0.0 {
            g / scale
        } else {
            0.0
        }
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

    /// How many switching functions the law has (see [`PlateSteering::switching_value`]);
    /// 0 by default: a law that does not say where its normal jumps.
    fn switching_count(&self) -> usize {
        0
    }

    /// Switching function `index` (< [`PlateSteering::switching_count`]) at `ctx`: a function
    /// continuous along the trajectory whose sign is constant wherever the law's normal is
    /// continuous and changes where the normal jumps. The mission layer locates its zeros as
    /// events (restarting the integrator there) and splits its orbit-averaging quadrature at
    /// them. The default is 0 (no switch).
    ///
    /// # Errors
    /// Whatever the law cannot evaluate at `ctx` (the default never fails).
    fn switching_value(&self, _index: usize, _ctx: &LeoContext) -> Result<f64> {
        Ok(0.0)
    }

    /// How many kink functions the law has (see [`PlateSteering::kink_value`]); 0 by default.
    fn kink_count(&self) -> usize {
        0
    }

    /// Kink function `index` (< [`PlateSteering::kink_count`]) at `ctx`: a function that
    /// changes sign, continuously, where the law's normal, continuous, changes the law of its
    /// motion (a constraint of the law's problem turning active or inactive: the normal's
    /// derivative jumps there, and so does the acceleration's); it may jump where the law
    /// switches. The orbit-averaging quadrature reads it at its nodes, between the cuts at
    /// the switches, and cuts at its zeros too (a rule across a kink converges only to second
    /// order); the full run's integrator steps through them. The default is 0 (no kink).
    ///
    /// # Errors
    /// Whatever the law cannot evaluate at `ctx` (the default never fails).
    fn kink_value(&self, _index: usize, _ctx: &LeoContext) -> Result<f64> {
        Ok(0.0)
    }

    /// The name of the law's active region at `ctx` (e.g. which solution branch it uses),
    /// for the time series and the share of time in each region; `None` (the default) for a
    /// law with one region.
    ///
    /// # Errors
    /// Whatever the law cannot evaluate at `ctx` (the default never fails).
    fn region(&self, _ctx: &LeoContext) -> Result<Option<&'static str>> {
        Ok(None)
    }

    /// The branch of each switching function the law is on at `ctx` ([`Branches`]): what
    /// [`PlateSteering::normal_tnh_on`] holds over one integration segment. The default holds
    /// nothing.
    ///
    /// # Errors
    /// Whatever the law cannot evaluate at `ctx` (the default never fails).
    fn branches(&self, _ctx: &LeoContext) -> Result<Branches> {
        Ok(Branches::NONE)
    }

    /// The normal at `ctx` on `branches`: the law's smooth continuation past its switches
    /// (where a switching function has changed sign since `branches` were taken), for an
    /// integrator that locates each switch and restarts there, so that no trial step sees the
    /// jump. Where a held branch does not exist at `ctx` the law's own normal is returned. The
    /// default ignores `branches` ([`PlateSteering::normal_tnh`]).
    ///
    /// # Errors
    /// As [`PlateSteering::normal_tnh`].
    fn normal_tnh_on(&self, ctx: &LeoContext, _branches: &Branches) -> Result<Vec3> {
        self.normal_tnh(ctx)
    }

    /// [`PlateSteering::normal_tnh_on`] for an integration segment that also keeps the law's
    /// [`Track`]: the law may continue from what it found at its last evaluation of the
    /// segment (a local optimum followed by a few Newton steps instead of a global search),
    /// provided it also reports, through [`PlateSteering::switching_count_on`] and
    /// [`PlateSteering::switching_value_on`], a switching function that changes sign where
    /// the point it follows stops being the one its global search finds. The default ignores
    /// `track`.
    ///
    /// # Errors
    /// As [`PlateSteering::normal_tnh_on`].
    fn normal_tnh_tracked(
        &self,
        ctx: &LeoContext,
        branches: &Branches,
        _track: &mut Track,
    ) -> Result<Vec3> {
        self.normal_tnh_on(ctx, branches)
    }

    /// How many switching functions the law has on a segment holding `branches` with a
    /// [`Track`]: [`PlateSteering::switching_count`] and, after them, those that watch the
    /// track (the default: none).
    fn switching_count_on(&self, _branches: &Branches) -> usize {
        self.switching_count()
    }

    /// Switching function `index` (< [`PlateSteering::switching_count_on`]) on a segment
    /// holding `branches` with `track` (which it reads, not changes): for an index below
    /// [`PlateSteering::switching_count`] the same as [`PlateSteering::switching_value`]
    /// (the default for every index).
    ///
    /// # Errors
    /// As [`PlateSteering::switching_value`].
    fn switching_value_on(
        &self,
        index: usize,
        ctx: &LeoContext,
        _branches: &Branches,
        _track: &Track,
    ) -> Result<f64> {
        self.switching_value(index, ctx)
    }

    /// The factor (in (0, 1]) on the first step of an integration segment that starts at a
    /// switch from `before` to `after`, the branches held on each side: below 1 where the
    /// law's path may start from a singularity there (the default: 1). For the paper's law,
    /// leaving the seam can be a jump onto a point born at that instant whose path goes as
    /// √(t − t0) ([`NEWBORN_STEP_FACTOR`] states what a shorter first step saves).
    fn restart_step_factor(&self, _before: &Branches, _after: &Branches) -> f64 {
        1.0
    }
}

/// What a law remembers over one integration segment ([`PlateSteering::normal_tnh_tracked`]):
/// the point it found at its last evaluation there and which of its pieces that point lies on
/// (the law's own numbering; 0 with no point: nothing found yet). A new segment starts with
/// [`Track::default`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Track {
    /// The piece of the law the point lies on (0: none).
    pub piece: u8,
    /// The point, t,n,h.
    pub point: Vec3,
}

/// The branches of a law's switching functions held over an integration segment
/// ([`PlateSteering::branches`]): entry k is +1 or −1, the sign of switching function k the
/// law is on, or 0 where nothing is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Branches(pub [i8; 4]);

impl Branches {
    /// Nothing held.
    pub const NONE: Branches = Branches([0; 4]);

    /// Whether anything is held.
    pub fn any(&self) -> bool {
        self.0.iter().any(|&b| b != 0)
    }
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
            normal: check::unit("normal_tnh", &normal_tnh)?,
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

/// Whether a law raises or lowers the inclination.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InclinationGoal {
    /// di/dt ≥ 0.
    Raise,
    /// di/dt ≤ 0.
    Lower,
}

/// The locally optimal SRP attitude for the inclination: maximises di/dt (or −di/dt) =
/// (r cos θ / h) a_h (eq 15) by asking [`crate::leo::optima`] for the maximum of a_h where
/// cos θ has the sign of the goal and its minimum elsewhere (so the sign of a_h flips twice
/// per orbit, at θ = ±π/2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InclinationOptimum {
    kind: OptimumKind,
    goal: InclinationGoal,
}

impl InclinationOptimum {
    /// The law of `kind` with `goal`.
    pub fn new(kind: OptimumKind, goal: InclinationGoal) -> Self {
        InclinationOptimum { kind, goal }
    }

    /// [`OptimumKind::SrpOnly`].
    pub fn srp_only(goal: InclinationGoal) -> Self {
        Self::new(OptimumKind::SrpOnly, goal)
    }

    /// [`OptimumKind::NoDrag`].
    pub fn no_drag(goal: InclinationGoal) -> Self {
        Self::new(OptimumKind::NoDrag, goal)
    }

    /// Raise or lower.
    pub fn goal(&self) -> InclinationGoal {
        self.goal
    }

    /// The optimum used.
    pub fn kind(&self) -> OptimumKind {
        self.kind
    }
}

impl InclinationOptimum {
    /// The optimum where di/dt per unit a_h is positive (`raise_here`) or negative.
    fn normal_on_side(&self, ctx: &LeoContext, raise_here: bool) -> Result<Vec3> {
        let extremum = if raise_here == (self.goal == InclinationGoal::Raise) {
            Extremum::Max
        } else {
            Extremum::Min
        };
        match self.kind {
            OptimumKind::SrpOnly => optima::srp_only_optimum(&ctx.sun_tnh, extremum),
            OptimumKind::NoDrag => optima::no_drag_solution(&ctx.sun_tnh, extremum),
        }
    }
}

impl PlateSteering for InclinationOptimum {
    /// The optimum normal for the extremum of a_h that moves i towards the goal here.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `r, v` (no orbit plane) or `sun` (not a unit
    /// vector) from [`crate::leo::optima`].
    fn normal_tnh(&self, ctx: &LeoContext) -> Result<Vec3> {
        self.normal_on_side(ctx, ctx.cos_latitude_sign()? > 0.0)
    }

    /// Entry 0: the sign of cos θ where the switching function is nonzero and agrees with it
    /// (an inclined orbit; nothing is held on an equatorial one, where θ is measured from the
    /// x axis and no event marks its zeros).
    ///
    /// # Errors
    /// As [`LeoContext::cos_latitude_sign`].
    fn branches(&self, ctx: &LeoContext) -> Result<Branches> {
        let s = ctx.cos_latitude_branch(ctx.cos_latitude_sign()?);
        Ok(Branches([s, 0, 0, 0]))
    }

    /// The optimum for the side of cos θ held in `branches` (else [`PlateSteering::normal_tnh`]).
    ///
    /// # Errors
    /// As [`PlateSteering::normal_tnh`].
    fn normal_tnh_on(&self, ctx: &LeoContext, branches: &Branches) -> Result<Vec3> {
        match branches.0[0] {
            0 => self.normal_tnh(ctx),
            s => self.normal_on_side(ctx, s > 0),
        }
    }

    /// One switching function: r·(ẑ × h)/(|r|²|v|) = cos θ sin i cos γ (γ the flight-path
    /// angle), whose sign is that of cos θ for an inclined orbit; it equals
    /// (|r|² v_z − z (r·v))/(|r|²|v|), smooth in the state.
    fn switching_count(&self) -> usize {
        1
    }

    /// The function of [`InclinationOptimum::switching_count`] (any `index`).
    ///
    /// # Errors
    /// None (0 for a zero state).
    fn switching_value(&self, _index: usize, ctx: &LeoContext) -> Result<f64> {
        Ok(ctx.cos_latitude_switch())
    }

    fn name(&self) -> &str {
        match (self.kind, self.goal) {
            (OptimumKind::SrpOnly, InclinationGoal::Raise) => "srp_only_optimum (raise i)",
            (OptimumKind::SrpOnly, InclinationGoal::Lower) => "srp_only_optimum (lower i)",
            (OptimumKind::NoDrag, InclinationGoal::Raise) => "no_drag_solution (raise i)",
            (OptimumKind::NoDrag, InclinationGoal::Lower) => "no_drag_solution (lower i)",
        }
    }
}
