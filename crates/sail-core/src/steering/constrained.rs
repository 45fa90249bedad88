//! The constrained locally optimal law of paper 001 (§III-C–V) and of any objective over
//! Gauss rates: at each instant the plate normal of
//! [`crate::guidance::attitude`], warm-started from the previous solution.

use super::{Branches, LeoContext, PlateSteering, Track};
use crate::check;
use crate::error::Result;
use crate::guidance::attitude::{
    fast::{
        kink_model, normal_on_model, normal_tracked_model, paper_law_sign, paper_model,
        seam_switch_model, track_switch_model,
    },
    solve_attitude, solve_attitude_warm, solve_paper_law, AttitudeProblem, AttitudeSolution,
    Conditions, GaussRows, Model, Objective, Rate, RateBound, SolutionBranch, Workspace,
};
use crate::leo::FlatPlate;
use crate::orbit::{Keplerian, OrbitState};
use crate::Vec3;
use std::cell::{Cell, RefCell};
use std::sync::Mutex;

/// The factor on the last whole step for the first step of a segment where the paper's law
/// leaves the held seam ([`PlateSteering::restart_step_factor`]). The paper's law leaves the seam
/// with a jump where a point of the boundary a_t = 0 beats the NDS as soon as that boundary
/// opens (its discriminant D turning positive), and that point moves as √(t − t0) from there
/// (the normal's h component at 700 km / 0.2 mm/s² on day 40: 0.026 in its first 0.25 s,
/// 0.036 in 0.5 s). A first step as long as the last one fails the error test some eight
/// times in a row there, shrinking by little each time (the error falls only as ~h, not h⁸).
/// Measured over the year of Table 1 at rtol 1e-10: with the last step itself (factor 1)
/// 18 939 rejected first attempts at 700 km / 0.2 mm/s² (1.98 × 10⁶ evaluations), with an
/// eighth 874 (1.83 × 10⁶), a sixteenth 67 (1.86 × 10⁶); and the steps across the
/// singularity resolve it better: Δi and Δa −0.00018° and −0.196 km from a converged run at
/// 700 km / 0.2 mm/s², −0.00002° and
/// −0.078 km with an eighth; at 500 km / 0.1 mm/s² −0.0014° and −0.38 km, +0.00006° and
/// +0.028 km (the converged run: equinoctial elements at rtol 1e-12, the table's rows
/// located).
pub const NEWBORN_STEP_FACTOR: f64 = 0.125;

thread_local! {
    /// The solver's workspace of this thread (Clarabel solvers are reused across calls).
    static WORKSPACE: RefCell<Workspace> = RefCell::new(Workspace::new());

    /// The last [`ConstrainedAttitude::paper_model_signed`] found on this thread, with what it
    /// was found from. The orbit-averaged quadrature asks for it three times at every node
    /// (the normal, then the seam's switching function and the kink function at the same
    /// context).
    static LAST_SIGNED: Cell<Option<(SignedKey, (Model, f64))>> = const { Cell::new(None) };
}

/// Everything [`ConstrainedAttitude::paper_model_signed`] reads, as bits, so that a hit gives
/// what a fresh call would to the bit: the law's plate and the context but its time. Only a
/// model found is kept (a context that fails, a NaN in it among others, is tried afresh).
#[derive(Clone, Copy, PartialEq, Eq)]
struct SignedKey([u64; 18]);

impl SignedKey {
    fn of(plate: &FlatPlate, ctx: &LeoContext) -> Self {
        let g = &plate.gas;
        let (r, v, s) = (&ctx.r_m, &ctx.v_m_s, &ctx.sun_tnh);
        SignedKey(
            [
                plate.a0,
                plate.area_to_mass,
                g.sigma_n,
                g.sigma_t,
                g.vb_over_v,
                r.x,
                r.y,
                r.z,
                v.x,
                v.y,
                v.z,
                s.x,
                s.y,
                s.z,
                ctx.density_kg_m3,
                ctx.relative_speed_m_s,
                ctx.sunlit_fraction,
                ctx.mu_m3_s2,
            ]
            .map(f64::to_bits),
        )
    }
}

/// Maximize Σ wₖ d(elementₖ)/dt of the osculating orbit subject to bounds on rates and the
/// sun-facing condition. [`ConstrainedAttitude::paper`] is the paper's law: maximize di/dt
/// (the largest a_h where cos θ > 0, the smallest where cos θ < 0, eq 15) subject to
/// da/dt ≥ 0 (eq 18), solved by the fast path of
/// [`crate::guidance::attitude::fast`]; other objectives use the SQP solver with the previous
/// normal as a start: by default a global solve seeded with it ([`solve_attitude`]), or, after
/// [`ConstrainedAttitude::local`], a local warm solve ([`solve_attitude_warm`]: the previous
/// optimum's branch, falling back to a global solve when it is not optimal or is beaten by a
/// sampled point — faster, but it can stay in a region the optimum has left through a
/// thin one). When nothing is feasible the NDS is used, as in §V.
///
/// The osculating orbit is the one about the context's μ ([`LeoContext::mu_m3_s2`], the force
/// model's: a [`crate::mission::LeoMission`] sets its own).
///
/// Switching functions ([`PlateSteering::switching_value`]): 0 is cos θ sin i cos γ
/// ([`LeoContext::cos_latitude_switch`]), where the objective row ∝ cos θ ĥ of di/dt changes
/// sign; for the paper's law, 1 is the best value off the seam minus the NDS's
/// ([`crate::guidance::attitude::fast::paper_law_seam_switch`]), where the optimum jumps
/// between the NDS and the full or SRP-dominated branch; on an integration segment held off
/// the seam ([`PlateSteering::normal_tnh_tracked`]: the best point off the seam followed from
/// one call to the next instead of searched for), 2 is
/// [`crate::guidance::attitude::fast::paper_law_track_switch`], where the followed point stops
/// being the best. The regions are those of
/// [`SolutionBranch`]: `"no_drag"`, `"full"`, `"srp_dominated"`.
#[derive(Debug)]
pub struct ConstrainedAttitude {
    plate: FlatPlate,
    objective: Objective,
    bounds: Vec<RateBound>,
    paper_form: bool,
    local: bool,
    previous: Mutex<Option<Vec3>>,
}

impl ConstrainedAttitude {
    /// The law for `plate` maximizing `objective` under `bounds` (about the body of the
    /// context's μ).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming a plate parameter or `bounds` (NaN,
    /// lower > upper).
    pub fn new(plate: FlatPlate, objective: Objective, bounds: Vec<RateBound>) -> Result<Self> {
        let plate = FlatPlate::new(plate.a0, plate.area_to_mass, plate.gas)?;
        for b in &bounds {
            if b.lower.is_nan() || b.upper.is_nan() || b.lower > b.upper {
                return Err(crate::SailError::invalid(
                    "bounds",
                    "lower ≤ upper, neither NaN",
                    [b.lower, b.upper],
                ));
            }
        }
        let paper_form = objective == Objective::maximize(Rate::Inclination)
            && bounds == [RateBound::non_decreasing(Rate::SemiMajorAxis)];
        Ok(ConstrainedAttitude {
            plate,
            objective,
            bounds,
            paper_form,
            local: false,
            previous: Mutex::new(None),
        })
    }

    /// The same law with local warm solves ([`solve_attitude_warm`]) after the first call.
    pub fn local(self) -> Self {
        ConstrainedAttitude {
            local: true,
            ..self
        }
    }

    /// The paper's law for `plate`: maximize di/dt subject to da/dt ≥ 0.
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::new`].
    pub fn paper(plate: FlatPlate) -> Result<Self> {
        ConstrainedAttitude::new(
            plate,
            Objective::maximize(Rate::Inclination),
            vec![RateBound::non_decreasing(Rate::SemiMajorAxis)],
        )
    }

    /// The problem at `ctx`: the rates of the osculating orbit, the Sun and flow of `ctx`,
    /// the SRP scaled by the visible fraction of the Sun.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `mu_m3_s2`, `r, v` (no orbit), `e` (not
    /// an ellipse), `sun_tnh`, `density`, `speed`, `sunlit_fraction` (outside [0, 1]) or a
    /// rate undefined on this orbit.
    pub fn problem_at(&self, ctx: &LeoContext) -> Result<AttitudeProblem> {
        let mu = check::mu(ctx.mu_m3_s2)?;
        let el = Keplerian::from_state(&OrbitState::new(ctx.r_m, ctx.v_m_s), mu)?;
        let rows = GaussRows::from_elements(&el, mu)?;
        let (plate, cond) = self.plate_and_conditions(ctx)?;
        AttitudeProblem::new(&plate, &cond, &rows, &self.objective, &self.bounds)
    }

    /// The model of the paper's law's problem at `ctx` ([`ConstrainedAttitude::paper_model`])
    /// and S = sign(cos θ) = ±1 ([`LeoContext::cos_latitude_sign`], the sign of the di/dt
    /// row's ĥ component that [`ConstrainedAttitude::problem_at`] would build from the
    /// osculating elements, with the same node convention): the paper's law needs no other
    /// Gauss row.
    ///
    /// # Errors
    /// As [`LeoContext::cos_latitude_sign`] and [`ConstrainedAttitude::paper_model`].
    fn paper_model_signed(&self, ctx: &LeoContext) -> Result<(Model, f64)> {
        let key = SignedKey::of(&self.plate, ctx);
        if let Some((k, found)) = LAST_SIGNED.with(Cell::get) {
            if k == key {
                return Ok(found);
            }
        }
        check::mu(ctx.mu_m3_s2)?;
        let sign = ctx.cos_latitude_sign()?;
        let found = (self.paper_model(ctx)?, sign);
        LAST_SIGNED.with(|last| last.set(Some((key, found))));
        Ok(found)
    }

    /// The model of the paper's law's problem at `ctx` ([`AttitudeProblem::paper_law_signed`]'s
    /// to the last bit), the SRP scaled by the visible fraction of the Sun, without building
    /// the problem: the plate was checked when the law was built, the conditions are checked
    /// here.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `sunlit_fraction` (outside [0, 1]),
    /// `sun_tnh`, `density` or `speed`.
    fn paper_model(&self, ctx: &LeoContext) -> Result<Model> {
        let (plate, cond) = self.plate_and_conditions(ctx)?;
        paper_model(&plate, &cond)
    }

    /// The plate with its SRP scaled by the visible fraction of the Sun, and the Sun and
    /// flow of `ctx`.
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `sunlit_fraction` (outside [0, 1]).
    fn plate_and_conditions(&self, ctx: &LeoContext) -> Result<(FlatPlate, Conditions)> {
        let lit = check::in_range("sunlit_fraction", ctx.sunlit_fraction, 0.0, 1.0)?;
        let plate = FlatPlate {
            a0: self.plate.a0 * lit,
            ..self.plate
        };
        let cond = Conditions {
            sun_tnh: ctx.sun_tnh,
            density: ctx.density_kg_m3,
            speed: ctx.relative_speed_m_s,
        };
        Ok((plate, cond))
    }

    /// The solution at `ctx` (and remembers its normal for the next warm start).
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    pub fn solve_at(&self, ctx: &LeoContext) -> Result<AttitudeSolution> {
        let p = self.problem_at(ctx)?;
        let prev = *self.previous.lock().unwrap_or_else(|e| e.into_inner());
        let sol = match (paper_law_sign(&p), prev) {
            (Some(_), _) => solve_paper_law(&p)?.ok_or_else(|| crate::SailError::Numerical {
                what: "the paper's law fast path".into(),
            })?,
            (None, Some(n)) if self.local => {
                WORKSPACE.with(|w| solve_attitude_warm(&p, &n, &mut w.borrow_mut()))?
            }
            (None, n) => WORKSPACE.with(|w| solve_attitude(&p, n.as_ref(), &mut w.borrow_mut()))?,
        };
        *self.previous.lock().unwrap_or_else(|e| e.into_inner()) = Some(sol.normal_tnh);
        Ok(sol)
    }
}

impl PlateSteering for ConstrainedAttitude {
    /// The optimal normal at `ctx` ([`ConstrainedAttitude::solve_at`]).
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn normal_tnh(&self, ctx: &LeoContext) -> Result<Vec3> {
        if self.paper_form {
            let (m, sign) = self.paper_model_signed(ctx)?;
            return normal_on_model(&m, sign, false);
        }
        Ok(self.solve_at(ctx)?.normal_tnh)
    }

    fn name(&self) -> &str {
        "constrained_attitude"
    }

    /// 2 for the paper's law (cos θ and the seam), 1 otherwise (cos θ).
    fn switching_count(&self) -> usize {
        if self.paper_form {
            2
        } else {
            1
        }
    }

    /// Switching function `index` (see the type's docs); index ≥ the count gives 0.
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`] for index 1.
    fn switching_value(&self, index: usize, ctx: &LeoContext) -> Result<f64> {
        match index {
            0 => Ok(ctx.cos_latitude_switch()),
            1 if self.paper_form => {
                let (m, sign) = self.paper_model_signed(ctx)?;
                seam_switch_model(&m, sign)
            }
            _ => Ok(0.0),
        }
    }

    /// 1 for the paper's law (where its normal, off the seam, moves between the boundary
    /// a_t = 0 and the interior a_t > 0: the regions `"full"` and `"srp_dominated"`), 0
    /// otherwise.
    fn kink_count(&self) -> usize {
        usize::from(self.paper_form)
    }

    /// For the paper's law, [`crate::guidance::attitude::fast::paper_law_kink`]; 0 otherwise.
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn kink_value(&self, index: usize, ctx: &LeoContext) -> Result<f64> {
        if index == 0 && self.paper_form {
            let (m, sign) = self.paper_model_signed(ctx)?;
            kink_model(&m, sign)
        } else {
            Ok(0.0)
        }
    }

    /// For the paper's law: entry 0 the sign S of the objective (S·a_h maximized) where the
    /// switching function 0 is nonzero and has that sign (an inclined orbit: on an equatorial
    /// one cos θ is measured from the x axis and no event marks its zeros, so nothing is
    /// held), entry 1 −1 where the law is on the seam (the NDS; 0 off it: nothing held).
    /// Other laws hold nothing.
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn branches(&self, ctx: &LeoContext) -> Result<Branches> {
        if !self.paper_form {
            return Ok(Branches::NONE);
        }
        let (m, sign) = self.paper_model_signed(ctx)?;
        let s = ctx.cos_latitude_branch(sign);
        // the seam is held where the law is on it (off it, the best point off the seam can
        // merge continuously into the NDS as t̂·N̂ → 0⁻ and has no continuation past that)
        let seam = seam_switch_model(&m, sign)?;
        Ok(Branches([s, if seam > 0.0 { 0 } else { -1 }, 0, 0]))
    }

    /// The paper's law continued on `branches`
    /// ([`crate::guidance::attitude::fast::paper_law_normal_on`]) where the sign is held;
    /// otherwise [`PlateSteering::normal_tnh`].
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn normal_tnh_on(&self, ctx: &LeoContext, branches: &Branches) -> Result<Vec3> {
        let [s, b, ..] = branches.0;
        if self.paper_form && s != 0 {
            // the sign is held: the problem needs no Gauss rows of the osculating orbit (and
            // on the held seam, the NDS, neither the orbit nor the air)
            return normal_on_model(&self.paper_model(ctx)?, f64::from(s), b < 0);
        }
        self.normal_tnh(ctx)
    }

    /// For the paper's law held off the seam with its sign:
    /// [`crate::guidance::attitude::fast::paper_law_normal_tracked`] (the best point off the seam
    /// followed by Newton's method from the last one instead of searched for at every call);
    /// otherwise [`PlateSteering::normal_tnh_on`].
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn normal_tnh_tracked(
        &self,
        ctx: &LeoContext,
        branches: &Branches,
        track: &mut Track,
    ) -> Result<Vec3> {
        let [s, b, ..] = branches.0;
        if self.paper_form && s != 0 && b == 0 {
            return normal_tracked_model(&self.paper_model(ctx)?, f64::from(s), track);
        }
        self.normal_tnh_on(ctx, branches)
    }

    /// 3 for the paper's law held off the seam with its sign (cos θ, the seam, and
    /// [`crate::guidance::attitude::fast::paper_law_track_switch`]: where the followed point stops
    /// being the best off the seam), otherwise [`PlateSteering::switching_count`].
    fn switching_count_on(&self, branches: &Branches) -> usize {
        let [s, b, ..] = branches.0;
        if self.paper_form && s != 0 && b == 0 {
            3
        } else {
            self.switching_count()
        }
    }

    /// Index 2 on a segment held off the seam:
    /// [`crate::guidance::attitude::fast::paper_law_track_switch`]; otherwise
    /// [`PlateSteering::switching_value`].
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::problem_at`].
    fn switching_value_on(
        &self,
        index: usize,
        ctx: &LeoContext,
        branches: &Branches,
        track: &Track,
    ) -> Result<f64> {
        let [s, b, ..] = branches.0;
        if index == 2 && self.paper_form && s != 0 && b == 0 {
            return track_switch_model(&self.paper_model(ctx)?, f64::from(s), track);
        }
        self.switching_value(index, ctx)
    }

    /// [`NEWBORN_STEP_FACTOR`] where the paper's law leaves the held seam for a point off it
    /// with its sign held; 1 otherwise.
    fn restart_step_factor(&self, before: &Branches, after: &Branches) -> f64 {
        let ([_, seam_before, ..], [s, seam_after, ..]) = (before.0, after.0);
        if self.paper_form && seam_before < 0 && seam_after == 0 && s != 0 {
            NEWBORN_STEP_FACTOR
        } else {
            1.0
        }
    }

    /// The region of the solution: `"no_drag"`, `"full"` or `"srp_dominated"`.
    ///
    /// # Errors
    /// As [`ConstrainedAttitude::solve_at`].
    fn region(&self, ctx: &LeoContext) -> Result<Option<&'static str>> {
        Ok(Some(match self.solve_at(ctx)?.branch {
            SolutionBranch::NoDrag => "no_drag",
            SolutionBranch::Full => "full",
            SolutionBranch::SrpDominated => "srp_dominated",
        }))
    }
}
