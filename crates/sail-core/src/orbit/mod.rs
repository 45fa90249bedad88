//! Two-body orbits: the state ([`OrbitState`]), one element set (classical [`Keplerian`] and
//! modified [`Equinoctial`], with one degeneracy tolerance), the spacecraft frames t̂, n̂, ĥ and
//! r̂, θ̂, ĥ ([`frames`]) and Gauss' variational equations ([`gauss`]). Nothing here knows of
//! sails, the Sun or the Earth.
//!
//! - **t̂, n̂, ĥ** ([`Tnh`]): t̂ along the velocity, ĥ along r × v, n̂ = ĥ × t̂ (in the orbit plane,
//!   on the central body's side).
//! - **r̂, θ̂, ĥ** ([`Rth`]): r̂ from the central body to the spacecraft, θ̂ = ĥ × r̂.
//! - Angles about the inertial z axis: i ∈ [0, π), Ω, ω, f ∈ [0, 2π).

pub mod elements;
pub mod frames;
pub mod gauss;
pub mod state;

pub use elements::{Equinoctial, Keplerian};
pub use frames::{Rth, Tnh};
pub use state::OrbitState;

/// The one degeneracy tolerance of this module: below it e is taken as 0 (circular) and
/// sin i as 0 (equatorial) for the angle conventions, and |r × v| / (|r| |v|) as 0 (no orbit
/// plane).
pub const DEGENERATE: f64 = 1e-12;
