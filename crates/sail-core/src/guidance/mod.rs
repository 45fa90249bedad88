//! Locally optimal attitudes (paper 000 §IV): maximum propulsive force (eqs 108–110) and the
//! attitude maximizing F·d for any direction d — the primitive of every locally optimal law —
//! with the maximum energy (semi-major-axis rate) law of eqs 102–105 built on it, planar and
//! three-dimensional, for any tensor sail and any optics.
//!
//! ## Conventions
//! - Attitudes are Sun directions r̂ in the body frame. In the lit hemisphere they are written
//!   in gnomonic coordinates (x, y) = tan α (cos δ, sin δ), r̂ = −(x, y, 1)/√(1 + x² + y²),
//!   which are regular at α = 0 (the (α, δ) pair of eq 73 is not); the planar family is y = 0
//!   (δ = 0 for x ≥ 0, δ = π for x < 0), searched in the planar angle a = atan x.
//! - Every search stays in the validity domain (no facet lit from behind) and starts from
//!   α = 0, where the sail must be valid; the force is evaluated at 1 AU where the attitude
//!   does not depend on the distance.
//!
//! ## Files
//! | file | what it holds |
//! |---|---|
//! | `search` | the 1-D scan, Brent root and maximum, and the grid-started compass search of the hemisphere |
//! | `domain` | the validity domain: [`PlanarRange`], the check at α = 0 |
//! | `force` | maximum force: planar and 3-D stationary points, planar and 3-D maxima |
//! | `directed` | [`max_dot_attitude`]: the attitude maximizing F·d |
//! | `energy` | maximum energy: [`max_energy_alpha_planar`], the cubic of eq 105 |
//! | `attitude` | paper 001's constrained flat-plate attitude in LEO: the Clarabel-based SQP solver ([`attitude::solve_attitude`]) |

pub mod attitude;
mod directed;
mod domain;
mod energy;
mod force;
mod search;

pub use crate::angles::{gnomonic_direction, gnomonic_to_angles};
pub use directed::{max_dot_attitude, DirectedAttitude};
pub use domain::PlanarRange;
pub use energy::{energy_law_cubic, max_energy_alpha_in, max_energy_alpha_planar};
pub use force::{
    max_force_attitude, max_force_attitude_planar, max_force_stationary_planar,
    max_force_stationary_points, StationaryKind, StationaryPoint,
};
