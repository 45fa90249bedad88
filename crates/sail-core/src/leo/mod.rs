//! Sails in low Earth orbit (paper 001, Stolbunov, Ceriotti, Colombo & McInnes, "Locally
//! optimal law for maximum inclination change of a solar sail in an atmosphere", §II–IV and
//! appendix).
//!
//! ## Conventions of this module
//! - **Units** are SI (m, s, kg, rad) like the rest of the crate; the paper's km and mm/s² are
//!   converted at the boundary (its μ = 3.9860e5 km³/s² is [`MU_EARTH_PAPER`] in m³/s²).
//! - **t̂, n̂, ĥ** (the paper's spacecraft frame, [`crate::orbit::Tnh`]): t̂ along the velocity,
//!   ĥ along r × v, n̂ = ĥ × t̂ (in the orbit plane, on the Earth's side).
//! - **r̂, θ̂, ĥ** (radial frame, [`crate::orbit::Rth`]): r̂ from the Earth to the spacecraft,
//!   θ̂ = ĥ × r̂.
//! - **ECI**: any Earth-centred inertial frame; the Sun models return the equator and equinox
//!   of date ([`sun`]).
//! - **N̂** is the plate normal and **r̂_s⊙** the unit vector *from the spacecraft to the Sun*
//!   (note: the opposite of the crate's sun-to-sail `r_hat`), both given by right ascension α
//!   and declination β in t,n,h (eq 3, [`crate::orbit::frames::unit_from_angles`]).
//! - **Tensor sails**: [`aero::TensorAero`] gives the free-molecular force and moment of any
//!   [`crate::SailTensors`]; their SRP is the crate's [`crate::Sail`] with the body-frame
//!   sun-to-sail `r_hat` = −r̂_s⊙.
//! - **Atmosphere**: the paper's exponential model ([`atmosphere`]) and NRLMSISE-00
//!   ([`msis`], through the `nrlmsise00` crate) for real missions.
//! - The paper's perturbations only (flat-plate SRP and free-molecular aerodynamics) are on by
//!   default; Earth shadow ([`shadow`]) and J2 ([`j2`]) are separate functions a caller adds.
//!
//! ## Corrections to the printed paper (each with a test that fails on the printed form)
//! - §IV: the SRP-only optimum (eq 24) has a_t ≥ 0 only when the Sun is behind,
//!   π/2 ≤ α⊙ ≤ 3π/2, not for "0 < α⊙ < π/2" ([`optima::srp_only_optimum`]).
//! - Eq 21b: ∂a_h/∂α_N = 0 also at α_N = α⊙ + π (the same plate, flipped).
//! - Eq 25 is garbled; the limits are in [`optima::srp_only_optimum`].
//! - Eqs 31 and 52: χ is the two-argument arctangent (χ ∈ (0, π)); the printed one-argument
//!   arctan gives cos β_N > 1 when 16ε1² > 135ε2² ([`optima::aero_only_optimum`]).
//! - §IV/Fig 5: "an angle of attack of about ±54°" is 90° − |β_N| with |β_N| = 36.03°.
//! - The obliquity is printed as 23.48° and 23.5°; [`sun::OBLIQUITY_PAPER_RAD`] is 23.44°.
//! - §III-C: ½ρv²A/m = 2.63e-2 mm/s² at 700 km is 2.6254e-2 rounded, computed with
//!   A/m = a0/(2ηP) = 25.7998 m²/kg; the printed A/m = 25.79 would give 2.6244e-2.
//!
//! ```
//! use sail_core::leo::{optima, ExponentialAtmosphere, FlatPlate, FreeMolecular};
//! use sail_core::orbit::frames;
//! use sail_core::leo::{MU_EARTH_PAPER, R_EARTH_PAPER_M};
//! // the paper's sail at 700 km: ½ρv²A/m = 2.6254e-2 mm/s²
//! let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default())?;
//! let rho = ExponentialAtmosphere.density(700e3)?;
//! let v = (MU_EARTH_PAPER / (R_EARTH_PAPER_M + 700e3)).sqrt();
//! assert!((0.5 * rho * v * v * plate.area_to_mass * 1e3 - 2.6254e-2).abs() < 5e-7);
//! // the lift-only optimum: α_N = 0, β_N = −36.03° (angle of attack 53.97°)
//! let (alpha, beta) = optima::aero_only_optimum(&plate.gas, optima::Extremum::Max)?;
//! assert!(alpha == 0.0 && (beta.to_degrees() + 36.03).abs() < 0.005);
//! // the SRP-only optimum for the Sun of Figs 3–4 (α⊙ = π/4, β⊙ = π/6) pushes +ĥ
//! let sun = frames::unit_from_angles(std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_6)?;
//! let n = optima::srp_only_optimum(&sun, optima::Extremum::Max)?;
//! assert!(plate.srp_acceleration(&n, &sun)?.z > 0.0);
//! # Ok::<(), sail_core::SailError>(())
//! ```

pub mod aero;
pub mod atmosphere;
pub mod j2;
pub mod msis;
pub mod optima;
pub mod plate;
pub mod shadow;
pub mod srp;
pub mod sun;

pub use aero::{FlowSide, FreeMolecular, TensorAero};
pub use atmosphere::ExponentialAtmosphere;
pub use plate::FlatPlate;

/// The paper's gravitational parameter of the Earth, 3.9860e5 km³/s², in m³/s².
pub const MU_EARTH_PAPER: f64 = 3.9860e14;
/// The paper's Earth radius, 6378.16 km, in m.
pub const R_EARTH_PAPER_M: f64 = 6378.16e3;
/// EGM96 / WGS 84 gravitational parameter of the Earth, m³/s².
pub const MU_EARTH: f64 = 3.986_004_418e14;
/// WGS 84 equatorial radius of the Earth, m.
pub const R_EARTH_M: f64 = 6378.137e3;
/// Rotation rate of the Earth (IERS nominal), rad/s.
pub const OMEGA_EARTH_RAD_S: f64 = 7.292_115e-5;
/// The paper's sail efficiency η (eq 13).
pub const ETA_PAPER: f64 = 0.85;
