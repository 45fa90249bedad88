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

pub mod centres;
pub mod circular;
pub mod error;
pub mod evaluation;
pub mod geometry;
pub mod guidance;
pub mod leo;
pub mod mesh;
pub mod optics;
pub mod parametric;
pub mod partials;
pub mod pressure;
pub mod propagation;
pub mod sail;
pub mod shapes;
pub mod steering;
pub mod tensor3;
pub mod tensors;

pub use centres::CentresOfPressure;
pub use error::{Result, SailError};
pub use geometry::{FacetSet, NormalSet, Region};
pub use mesh::TriangleMesh;
pub use optics::Optics;
pub use pressure::{SolarPressure, AU_M, P_1AU_N_M2, R_SUN_M};
pub use sail::{ForceMoment, Sail, SailPart, Validity};
pub use tensor3::Tensor3;
pub use tensors::SailTensors;

/// The README's Rust example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

/// 3-vector of f64 (nalgebra).
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3×3 matrix of f64 (nalgebra).
pub type Mat3 = nalgebra::Matrix3<f64>;

/// The skew matrix ṽ of Appendix A (eq 116): ṽ·w = v × w.
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// `v` normalised, or an error naming `name` if it is zero or not finite.
///
/// # Errors
/// [`SailError::InvalidArgument`] for a zero, NaN or infinite vector.
pub fn unit(name: &str, v: &Vec3) -> Result<Vec3> {
    let m = v.amax();
    if v.iter().all(|c| c.is_finite()) && m > 0.0 {
        // scaled by the largest component first: the squares neither under- nor overflow
        let w = v / m;
        Ok(w / w.norm())
    } else {
        Err(SailError::invalid(
            name,
            "a finite, non-zero 3-vector",
            [v.x, v.y, v.z],
        ))
    }
}

/// Euclidean norm without under- or overflow of the squares (scaled by the largest component).
pub fn norm_scaled(v: &Vec3) -> f64 {
    let m = v.amax();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).norm()
}
