//! The constrained attitude of a flat plate in low Earth orbit (paper 001 §III-C–IV): the
//! normal N̂ in t,n,h that maximizes a weighted sum of Gauss rates subject to bounds on named
//! rates and to the sun-facing condition r̂_s⊙·N̂ ≥ 0 (eq 11), under SRP (eq 12) and
//! free-molecular aerodynamics (eqs 4–10) together. The paper's law (§III) maximizes
//! di/dt = (r cos θ / h) a_h subject to da/dt ≥ 0 (eq 18).
//!
//! ## Method
//! A trust-region SQP method on the sphere (retraction), whose subproblems Clarabel solves
//! with the trust region as a second-order cone. The aerodynamic force contains |t̂·N̂|: each
//! smooth side (t̂·N̂ ≥ 0, ≤ 0) is solved with its sign as a constraint, and the seam t̂·N̂ = 0
//! (where the no-drag solution lies) as a branch of its own, where the problem is
//! one-dimensional and solved globally by a sampled search with Newton refinement. Global by construction: every
//! branch is started from the analytic candidates (NDS, SRP-only and atmosphere-only optima),
//! the previous solution and a fixed lattice; the best feasible point wins, and the NDS is
//! returned, flagged, when nothing is feasible (as the paper does in §V). A point on the seam
//! is certified only where the objective does not rise off it to either side.
//!
//! Warm solves (along a trajectory) first try Newton's method on the KKT conditions with the
//! active set of the previous optimum (no subproblem), and the same Newton iteration from the
//! screened lattice starts (the optimum may have jumped to another local maximum); the best
//! certified local maximum that no analytic candidate or lattice point beats is accepted,
//! otherwise the SQP method, and a cold solve when that fails too. A stalled SQP solve (its subproblem step at Clarabel's
//! tolerance beside an active constraint) is polished by the same Newton iteration.
//!
//! ## Verification and known limits
//! `tests/attitude_solver.rs`: against a polished 720 × 361 grid over (α_N, β_N), the fast path
//! against the general solve, the structure of the fast path, bad input, infeasibility and the
//! steering law (`ATTITUDE_GRID_CASES`, `ATTITUDE_CASES` set the samples of the full runs). In
//! a full run of 10⁴ grid cases four fell short of the grid, each where the optimum itself is
//! below 3e-9 of the acceleration scale and lies within 1e-6 rad of the seam (shortfalls of
//! 3e-13 to 4e-12 of the scale): the SQP method converges slowly beside the kink there.
//!
//! The tensor sail (paper 000's sail, [`solve_tensor_attitude`]): `tests/attitude_tensor.rs`
//! against a polished grid over the axis for the circular billowed sail, the flat-plate solve
//! for a flat tensor sail, the three-parameter solve against the two-parameter one for an
//! axisymmetric sail, and bad input (`ATTITUDE_TENSOR_GRID_CASES`,
//! `ATTITUDE_TENSOR_PLATE_CASES`, `ATTITUDE_TENSOR_DOF_CASES` set the samples).
//!
//! ## Files
//! | file | what it holds |
//! |---|---|
//! | `problem` | rates, objective, bounds and conditions as data; the normalised [`AttitudeProblem`] |
//! | `model` | the branch acceleration and any functional w·a(N̂) with gradient and Hessian |
//! | `qp` | the Clarabel subproblem, built once per structure and updated in place |
//! | `sqp` | the trust-region SQP method on one branch, and its [`Workspace`] |
//! | `newton` | Newton's method on the KKT conditions with a guessed active set (warm starts, polish) |
//! | `seam` | the seam t̂·N̂ = 0 as the one-dimensional problem it is, solved globally |
//! | `solve` | the global driver, [`AttitudeSolution`], statuses and regions |
//! | `tensor_model` | the tensor sail's problem: acceleration, validity, flow regimes, attitude parameters |
//! | `tensor_sqp` | the tensor sail's local SQP method (finite differences, Clarabel subproblems) |
//! | `tensor` | the tensor sail's global driver and [`TensorAttitudeSolution`] |
//! | `fast` | the paper's law from the structure of the plate's acceleration (closed forms and 1-D searches) |
//! | `batch` | many rows at once on rayon's pool, independent or along a trajectory ([`AttitudeBatch`]) |

pub mod batch;
pub mod fast;
mod model;
pub(crate) use model::Model;
mod newton;
pub mod problem;
mod qp;
mod screening;
mod seam;
pub mod solve;
pub mod sqp;
pub mod tensor;
pub mod tensor_batch;
pub mod tensor_model;
mod tensor_sqp;

pub use batch::{solve_cold, AttitudeBatch, BatchMode, CircularRow};
pub use fast::solve_paper_law;
pub use problem::{AttitudeProblem, Conditions, GaussRows, Objective, Rate, RateBound};
pub use solve::{
    solve_attitude, solve_attitude_tracking, solve_attitude_warm, AttitudeSolution, SolutionBranch,
    SolveStatus,
};
pub use sqp::Workspace;
pub use tensor::{
    polish_tensor_attitude, solve_tensor_attitude, solve_tensor_attitude_tracking,
    TensorAttitudeSolution,
};
pub use tensor_batch::TensorAttitudeBatch;
pub use tensor_model::{axis_rotation, Dof, FlowRegime, TensorAttitudeProblem};
