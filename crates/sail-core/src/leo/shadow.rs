//! Earth shadow: the fraction of the solar disk visible from the spacecraft (1 in sunlight,
//! 0 in umbra), multiplying the SRP acceleration. Off by default (the paper has no eclipses).

use crate::check;
use crate::error::{Result, SailError};
use crate::Vec3;

/// Cylindrical shadow: 0 if the spacecraft at `r` (m, from the Earth's centre) is behind the
/// Earth (r·ŝ < 0) within the cylinder of radius `body_radius_m` along the unit Earth-to-Sun
/// direction `sun_direction`, else 1.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `r` (outside [`check::position`]), `sun_direction`
/// (zero, not finite) or `body_radius_m` (outside [`check::DISTANCE_RANGE_M`]).
pub fn cylindrical(r: &Vec3, sun_direction: &Vec3, body_radius_m: f64) -> Result<f64> {
    check::position("r", r)?;
    let s = check::unit("sun_direction", sun_direction)?;
    check::distance("body_radius_m", body_radius_m)?;
    let along = r.dot(&s);
    let perp = (r - along * s).norm();
    Ok(if along < 0.0 && perp < body_radius_m {
        0.0
    } else {
        1.0
    })
}

/// Conical shadow with penumbra (Montenbruck & Gill, *Satellite Orbits*, §3.4.2): the visible
/// fraction of the solar disk, from the apparent radii of the Sun a = asin(R⊙/|s − r|) and of
/// the Earth b = asin(R/|r|) and their separation c, as 1 − (overlap area)/(πa²). Annular
/// eclipses (a > b) give 1 − b²/a².
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `r` (outside [`check::position`], or inside the body),
/// `sun_position` (the Sun's geocentric position, m; outside [`check::position`], or not
/// farther than `r` plus the Sun's radius), `body_radius_m` or `sun_radius_m` (outside
/// [`check::DISTANCE_RANGE_M`]).
pub fn conical(
    r: &Vec3,
    sun_position: &Vec3,
    body_radius_m: f64,
    sun_radius_m: f64,
) -> Result<f64> {
    check::position("r", r)?;
    check::position("sun_position", sun_position)?;
    check::distance("body_radius_m", body_radius_m)?;
    check::distance("sun_radius_m", sun_radius_m)?;
    let rn = r.norm();
    if rn.is_nan() || rn <= body_radius_m {
        return Err(SailError::invalid(
            "r",
            "a position outside the body (|r| > body_radius_m)",
            rn,
        ));
    }
    let d = sun_position - r;
    let dn = d.norm();
    if dn.is_nan() || dn <= sun_radius_m {
        return Err(SailError::invalid(
            "sun_position",
            "a Sun farther from the spacecraft than its radius",
            dn,
        ));
    }
    let a = (sun_radius_m / dn).asin();
    let b = (body_radius_m / rn).asin();
    let c = (-r.dot(&d) / (rn * dn)).clamp(-1.0, 1.0).acos();
    Ok(visible_fraction(a, b, c))
}

/// The visible fraction of a disk of angular radius `a` behind an occulting disk of angular
/// radius `b` at angular separation `c` (radians; small-angle planar geometry of the disks).
pub fn visible_fraction(a: f64, b: f64, c: f64) -> f64 {
    if c >= a + b {
        return 1.0;
    }
    if c <= b - a {
        return 0.0; // umbra
    }
    if c <= a - b {
        return 1.0 - (b * b) / (a * a); // annular
    }
    let x = (c * c + a * a - b * b) / (2.0 * c);
    let y = (a * a - x * x).max(0.0).sqrt();
    let area = a * a * (x / a).clamp(-1.0, 1.0).acos()
        + b * b * ((c - x) / b).clamp(-1.0, 1.0).acos()
        - c * y;
    (1.0 - area / (std::f64::consts::PI * a * a)).clamp(0.0, 1.0)
}
