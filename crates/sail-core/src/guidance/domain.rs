//! The validity domain the guidance laws search over: the Sun directions for which no facet of
//! the sail is lit from behind, so that the tensor force (eq 10) is the physical one.
//!
//! Along a planar ray the domain is an interval starting at α = 0. On the planar great circle
//! r̂(α), a facet normal n̂ faces away from the Sun (n̂·r̂ ≤ the lit tolerance) on an arc of about
//! half the circle, and a cone of normals on the arc inside a cap around −axis; every such arc
//! contains α = 0 when the sail is valid there, and so does their intersection, one arc. Its
//! end on [0, π/2) is therefore the one sign change of the validity indicator, found by
//! [`brent_root`] (which bisects a step function).

use super::search::{brent_root, maximize, Bracket};
use crate::angles::gnomonic_direction;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use crate::sail::Sail;

/// The valid planar attitudes of a sail: tan α from −`x_neg` (δ = π) to `x_pos` (δ = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarRange {
    /// Largest valid tan α at δ = π.
    pub x_neg: f64,
    /// Largest valid tan α at δ = 0.
    pub x_pos: f64,
}

impl PlanarRange {
    /// The ends of the sail's validity along both planar rays, each the largest valid α to
    /// within 3e-15 rad (capped at π/2 − 1e-9), as tan α.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `sail` if it is not valid facing the Sun.
    pub fn of(sail: &Sail) -> Result<Self> {
        ensure_faces_sun(sail)?;
        Ok(PlanarRange {
            x_neg: planar_limit(sail, -1.0)?,
            x_pos: planar_limit(sail, 1.0)?,
        })
    }

    /// The range as planar angles: from −atan(`x_neg`) (δ = π) to atan(`x_pos`) (δ = 0).
    pub(super) fn angles(&self) -> (f64, f64) {
        (-self.x_neg.atan(), self.x_pos.atan())
    }

    /// The planar angle of the range maximizing `value`, given `slope` with the sign and the
    /// zeros of its derivative: [`maximize`] on 180 cells, under 1° apart.
    pub(super) fn maximum(
        &self,
        value: impl Fn(f64) -> Result<f64>,
        slope: impl Fn(f64) -> Result<f64>,
    ) -> Result<f64> {
        let (lo, hi) = self.angles();
        maximize(value, slope, lo, hi, 180)
    }
}

/// Every optimizer here starts from α = 0: the sail must be valid facing the Sun.
pub(super) fn ensure_faces_sun(sail: &Sail) -> Result<()> {
    if !is_lit(sail, &gnomonic_direction(0.0, 0.0))? {
        return Err(SailError::invalid(
            "sail",
            "a sail valid when facing the Sun (α = 0)",
            "back-lit facets at α = 0",
        ));
    }
    Ok(())
}

/// `true` when no facet of `sail` is lit from behind for the Sun direction `r`.
pub(super) fn is_lit(sail: &Sail, r: &Vec3) -> Result<bool> {
    Ok(sail.back_lit_count(r)? == 0)
}

/// `objective` over gnomonic coordinates, −∞ off the validity domain.
pub(super) fn on_domain<'a>(
    sail: &'a Sail,
    objective: impl Fn(&Vec3) -> Result<f64> + 'a,
) -> impl Fn(f64, f64) -> Result<f64> + 'a {
    move |x, y| {
        let r = gnomonic_direction(x, y);
        if is_lit(sail, &r)? {
            objective(&r)
        } else {
            Ok(f64::NEG_INFINITY)
        }
    }
}

/// The largest valid tan α along the planar ray of sign `dir` (1 for δ = 0, −1 for δ = π), for a
/// sail valid at α = 0: the valid end of the indicator's sign change on [0, π/2 − 1e-9].
fn planar_limit(sail: &Sail, dir: f64) -> Result<f64> {
    let indicator = |a: f64| -> Result<f64> {
        let lit = is_lit(sail, &gnomonic_direction(dir * a.tan(), 0.0))?;
        Ok(if lit { 1.0 } else { -1.0 })
    };
    let top = std::f64::consts::FRAC_PI_2 - 1e-9;
    let f_top = indicator(top)?;
    if f_top > 0.0 {
        return Ok(top.tan());
    }
    let cell = brent_root(
        indicator,
        Bracket {
            a: 0.0,
            fa: 1.0,
            b: top,
            fb: f_top,
        },
    )?;
    Ok(if cell.fa > 0.0 { cell.a } else { cell.b }.tan())
}
