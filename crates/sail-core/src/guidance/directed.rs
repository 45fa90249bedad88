//! The attitude maximizing F·d for any direction d (paper 000 §IV): the primitive of every
//! locally optimal law, with all three attitude degrees of freedom (the Sun direction in the
//! body frame and the roll about the Sun line).

use super::domain::{ensure_faces_sun, on_domain};
use super::search::maximize_sphere;
use crate::angles::gnomonic_direction;
use crate::check;
use crate::error::Result;
use crate::math::{rot_axis, rotation_between, Mat3, Vec3};
use crate::sail::{Sail, Validity};

/// The best attitude for pushing along `d`: the body-frame Sun direction and the roll about the
/// Sun line that maximize F·d, with `sun_to_sail` and `d` in any common frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectedAttitude {
    /// Sun direction in the body frame at the optimum.
    pub r_hat_body: Vec3,
    /// Rotation from body to the frame of `d` and `sun_to_sail`.
    pub body_to_frame: Mat3,
    /// The maximum F·d, N (for unit d).
    pub value_n: f64,
}

/// Maximizes F·d over every attitude (3 degrees of freedom: the Sun direction in the body frame
/// and the roll about the Sun line). For a body Sun direction r̂_b with force F_b, the best roll
/// gives (F_b·r̂_b)(d·ŝ) + |F_b⊥|·|d⊥| (ŝ = `sun_to_sail`, ⊥ = normal to the Sun line), which is
/// maximized over the lit hemisphere by the grid-started compass search; the roll then turns
/// F⊥ onto d⊥.
///
/// # Errors
/// [`SailError::InvalidArgument`](crate::SailError::InvalidArgument) for zero or non-finite
/// `d`, `sun_to_sail`, or a sail not valid facing the Sun.
pub fn max_dot_attitude(
    sail: &Sail,
    d: &Vec3,
    sun_to_sail: &Vec3,
    distance_m: f64,
) -> Result<DirectedAttitude> {
    let d = check::unit("d", d)?;
    let s = check::unit("sun_to_sail", sun_to_sail)?;
    sail.pressure().pressure(distance_m)?;
    ensure_faces_sun(sail)?;
    let ds = d.dot(&s);
    let dp = d - ds * s;
    let dperp = dp.norm();
    let force = |r: &Vec3| Ok(sail.evaluate(r, distance_m, Validity::Unchecked)?.force);
    let along_d = |r: &Vec3| -> Result<f64> {
        let f = force(r)?;
        let fr = f.dot(r);
        Ok(fr * ds + (f - fr * r).norm() * dperp)
    };
    let (x, y, value) = maximize_sphere(on_domain(sail, along_d))?;
    let rb = gnomonic_direction(x, y);
    let r0 = rotation_between(&rb, &s);
    let roll = roll_onto(&(r0 * force(&rb)?), &dp, &s);
    Ok(DirectedAttitude {
        r_hat_body: rb,
        body_to_frame: roll * r0,
        value_n: value,
    })
}

/// The rotation about the unit `axis` turning the part of `f` normal to it onto the direction
/// of `target` (normal to `axis`); the identity if either vanishes (any roll is then optimal).
fn roll_onto(f: &Vec3, target: &Vec3, axis: &Vec3) -> Mat3 {
    let fp = f - f.dot(axis) * axis;
    if fp.norm() > 1e-300 && target.norm() > 1e-12 {
        let (u, w) = (fp.normalize(), target.normalize());
        let angle = u.cross(&w).dot(axis).atan2(u.dot(&w));
        rot_axis(&nalgebra::Unit::new_normalize(*axis), angle)
    } else {
        Mat3::identity()
    }
}
