//! # sail-core
//!
//! The generalized solar-sail model of Rios-Reyes and Scheeres ("Applications of the
//! Generalized Model for Solar Sails"): a sail of any shape is summarised by force tensors
//! J1, J2, J3 and moment tensors K2, K3, L computed once from its geometry; force and moment
//! then follow in closed form for any Sun direction and distance, with non-ideal optics and
//! either a point-source or a finite-disk Sun.
//!
//! ## Conventions (stated once, used everywhere)
//! - **Units** are SI: m, m², N, N·m, N/m². Angles are radians.
//! - **Body frame.** The nominal sail plane is x–y; the Sun is on the +z side at zero sun angle.
//! - **n̂** is the unit normal of the *sun-facing* side of a surface element. For a triangle
//!   (v0, v1, v2) it is (v1 − v0) × (v2 − v0) normalised: counter-clockwise winding seen from
//!   the Sun.
//! - **r̂** is the unit vector *from the Sun to the sail*, in the body frame. A facet is lit
//!   (from the front) iff n̂·r̂ < 0, and cos α = −n̂·r̂ (eq 5). In the paper's sun-line angle α
//!   and cone angle δ (eq 73), r̂ = (−cos δ sin α, −sin δ sin α, −cos α).
//! - **Tensors** (about a reference point R₀, ϱ the element position):
//!   J1_i = ∫n_i, J2_ij = ∫n_i n_j, J3_ijk = ∫n_i n_j n_k;
//!   K2_ij = ∫((ϱ−R₀)×n)_i n_j, K3_ijk = ∫((ϱ−R₀)×n)_i n_j n_k (moment index first, symmetric
//!   in j, k); L_ij = ∫n_i (ϱ−R₀)_j (normal index first).
//! - **Force** F_i = P[a2 J2_ij r_j − 2ρs J3_ijk r_j r_k − a3 (J1·r̂) r_i] (eq 10);
//!   **moment** M_i = P[a2 K2_ij r_j − 2ρs K3_ijk r_j r_k − a3 ((r̂·L)×r̂)_i] (eq 17), about R₀.
//! - **Validity.** The tensor model equals the physical force only while every facet is lit
//!   from the front (and nothing self-shadows, which the model ignores). [`Sail::evaluate`]
//!   checks it and either errors or falls back to the exact facet sum ([`Validity`]).
//!
//! ## Modules, bottom to top
//! Each module uses only those above it in this list (the layers), never one below.
//!
//! | layer | module | what it holds |
//! |---|---|---|
//! | leaf | [`math`] | `Vec3`, `Mat3`, [`Tensor3`], skew, overflow-safe norms, rotations, the `Scalar` trait |
//! | leaf | [`error`] | [`SailError`], the one error type |
//! | leaf | [`check`] | argument validation: finite, positive, in range, unit, rotation, μ |
//! | leaf | [`angles`] | Sun direction from the sun-line and cone angles (eq 73), gnomonic coordinates |
//! | sail | [`optics`] | optical parameters (ρ, s, B_f, B_b, ε_f, ε_b) and the coefficients a1–a3 |
//! | sail | [`pressure`] | solar radiation pressure against distance: point source, finite disk (eq 3) |
//! | sail | [`surface`] | what tensors remember of their surface: facets, normal sets, regions, the bounding cones of the validity test |
//! | sail | [`tensors`] | J1, J2, J3, K2, K3, L and their rotation, translation and sum |
//! | sail | [`shapes`] | tensors from meshes, parametric surfaces, flat plates, the square and circular sails |
//! | sail | [`evaluation`] | force and moment by the tensor route and by the facet sum, side by side |
//! | sail | [`sail`] | [`Sail`]: parts with optics, a pressure model and the validity policy |
//! | sail | [`state`] | the serialized form (serde), read back through the constructors' checks; versioned JSON documents |
//! | sail | [`centres`] | generalized centres of pressure and the 9-constant moment (§II) |
//! | sail | [`partials`] | analytic partial derivatives of force and moment (§III) |
//! | orbit | [`orbit`] | two-body state, Keplerian and equinoctial elements, frames, Gauss' equations |
//! | environment | [`leo`] | paper 001's flat plate, free-molecular flow, SRP, analytic optima, atmospheres, Sun, shadow, J2 |
//! | guidance | [`guidance`] | locally optimal attitudes: maximum force, maximum F·d, maximum energy; paper 001's constrained LEO attitude (Clarabel-based SQP) |
//! | steering | [`steering`] | the steering-law traits and every law, heliocentric and LEO |
//! | propagation | [`propagation`] | DOP853 with dense output and events, force-model sums: generic, no sail and no Earth |
//! | mission | [`mission`] | the force models of a sail under a law, Sun ephemerides, heliocentric runs, LEO missions (full and orbit-averaged) |
//!
//! ```
//! use sail_core::{shapes, Optics, Sail, Vec3, AU_M};
//! let t = shapes::flat_plate(100.0)?;                 // 100 m², normal +z
//! let sail = Sail::new(t, Optics::ideal())?;
//! let f = sail.force(&Vec3::new(0.0, 0.0, -1.0), AU_M)?;
//! // an ideal flat sail facing the Sun: F = 2 P A, away from the Sun (−z)
//! assert!((f.z + 2.0 * 4.56e-6 * 100.0).abs() < 1e-15);
//! # Ok::<(), sail_core::SailError>(())
//! ```

#![warn(missing_docs)]

pub mod angles;
pub mod centres;
pub mod check;
pub mod error;
pub mod evaluation;
pub mod guidance;
pub mod leo;
pub mod math;
pub mod mission;
pub mod optics;
pub mod orbit;
pub mod partials;
pub mod pressure;
pub mod propagation;
pub mod sail;
pub mod shapes;
pub mod state;
pub mod steering;
pub mod surface;
pub mod tensors;

pub use centres::CentresOfPressure;
pub use error::{Result, SailError};
pub use math::{Mat3, Tensor3, Vec3};
pub use optics::Optics;
pub use pressure::{SolarPressure, AU_M, P_1AU_N_M2, R_SUN_M};
pub use sail::{ForceMoment, Sail, SailPart, Validity};
pub use shapes::TriangleMesh;
pub use surface::{FacetSet, NormalBound, NormalSet, Region};
pub use tensors::SailTensors;

/// The README's Rust example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
