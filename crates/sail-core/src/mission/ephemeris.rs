//! Where the Sun is, relative to the central body, as a function of time: the
//! [`SunEphemeris`] trait and its models (the Sun at the origin for heliocentric runs, the
//! paper-001 circular Sun, the Astronomical Almanac's low-precision Sun).

use crate::check;
use crate::error::Result;
use crate::leo::sun::{
    low_precision_sun, paper_sun_direction, OBLIQUITY_PAPER_RAD, TROPICAL_YEAR_S,
};
use crate::math::Vec3;
use std::f64::consts::TAU;

/// Where the Sun is, relative to the central body, as a function of time.
pub trait SunEphemeris: Send + Sync {
    /// Position of the Sun relative to the central body, m, inertial frame.
    ///
    /// # Errors
    /// Whatever the ephemeris cannot give at `t_s`.
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3>;
}

/// The Sun is the central body (heliocentric runs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SunAtOrigin;

impl SunEphemeris for SunAtOrigin {
    fn sun_position_m(&self, _t_s: f64) -> Result<Vec3> {
        Ok(Vec3::zeros())
    }
}

/// The paper's Sun (§V, [`paper_sun_direction`]): uniform circular motion on the ecliptic at
/// a fixed distance. The paper's Sun is infinitely far; at the default 1 AU the direction seen
/// from a LEO spacecraft differs from the geocentric one by less than |r|/AU ≈ 5e-5 rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularSun {
    lambda0: f64,
    period_s: f64,
    obliquity: f64,
    distance_m: f64,
    /// sin and cos of the obliquity, which every position needs.
    sin_cos_obliquity: (f64, f64),
}

impl CircularSun {
    /// A Sun at ecliptic longitude `lambda0` (rad) at t = 0, going round once per `period_s`
    /// (s) at `distance_m` (m), on an ecliptic of obliquity `obliquity` (rad).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `lambda0` (not finite), `period_s` or `distance_m`
    /// (not > 0) or `obliquity` (outside [0, π/2]).
    pub fn new(lambda0: f64, period_s: f64, obliquity: f64, distance_m: f64) -> Result<Self> {
        paper_sun_direction(0.0, lambda0, period_s, obliquity)?;
        Ok(CircularSun {
            lambda0,
            period_s,
            obliquity,
            distance_m: check::positive("distance_m", distance_m, "m")?,
            sin_cos_obliquity: obliquity.sin_cos(),
        })
    }

    /// The paper's defaults: λ0 = 0 (vernal equinox), one tropical year, obliquity 23.44°,
    /// 1 AU.
    pub fn paper() -> Self {
        CircularSun {
            lambda0: 0.0,
            period_s: TROPICAL_YEAR_S,
            obliquity: OBLIQUITY_PAPER_RAD,
            distance_m: crate::AU_M,
            sin_cos_obliquity: OBLIQUITY_PAPER_RAD.sin_cos(),
        }
    }
}

impl Default for CircularSun {
    /// [`CircularSun::paper`].
    fn default() -> Self {
        CircularSun::paper()
    }
}

impl SunEphemeris for CircularSun {
    /// distance · [`paper_sun_direction`] (the same arithmetic, with the parameters checked
    /// once, when the Sun was built, and the obliquity's sine and cosine kept).
    ///
    /// # Errors
    /// [`crate::SailError::InvalidArgument`] naming `t_s` if not finite.
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3> {
        let t_s = check::finite("t_s", t_s)?;
        let lam = self.lambda0 + TAU * (t_s / self.period_s).rem_euclid(1.0);
        let (sl, cl) = lam.sin_cos();
        let (se, ce) = self.sin_cos_obliquity;
        Ok(self.distance_m * Vec3::new(cl, ce * sl, se * sl))
    }
}

/// The Astronomical Almanac's low-precision Sun ([`low_precision_sun`], direction and
/// distance), with t = 0 at the Julian date `jd_epoch`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPrecisionSun {
    jd_epoch: f64,
}

impl LowPrecisionSun {
    /// The ephemeris with t = 0 at Julian date `jd_epoch` (see
    /// [`crate::leo::sun::julian_date`]).
    ///
    /// # Errors
    /// As [`low_precision_sun`]: [`crate::SailError::InvalidArgument`] naming `jd`.
    pub fn new(jd_epoch: f64) -> Result<Self> {
        low_precision_sun(jd_epoch)?;
        Ok(LowPrecisionSun { jd_epoch })
    }

    /// The Julian date at t = 0.
    pub fn jd_epoch(&self) -> f64 {
        self.jd_epoch
    }
}

impl SunEphemeris for LowPrecisionSun {
    /// The geocentric Sun at JD = epoch + t_s / 86400.
    ///
    /// # Errors
    /// As [`low_precision_sun`] (naming `jd`; also for a non-finite `t_s`).
    fn sun_position_m(&self, t_s: f64) -> Result<Vec3> {
        let (d, r) = low_precision_sun(self.jd_epoch + t_s / 86_400.0)?;
        Ok(r * d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The circular Sun keeps the obliquity's sine and cosine; its positions are distance ·
    /// paper_sun_direction to the last bit, for the paper's Sun and for another.
    #[test]
    fn the_circular_sun_is_the_papers_direction_to_the_last_bit() {
        let other = CircularSun::new(1.3, 2.0e7, 0.3, 2.0e11).unwrap();
        for (sun, (l0, period, eps, dist)) in [
            (
                CircularSun::paper(),
                (0.0, TROPICAL_YEAR_S, OBLIQUITY_PAPER_RAD, crate::AU_M),
            ),
            (other, (1.3, 2.0e7, 0.3, 2.0e11)),
        ] {
            for k in 0..2000 {
                let t = -3.0e7 + 7.77e4 * k as f64 + 0.123 * (k * k) as f64;
                let direct = dist * paper_sun_direction(t, l0, period, eps).unwrap();
                assert_eq!(sun.sun_position_m(t).unwrap(), direct, "t = {t}");
            }
        }
        assert!(CircularSun::paper().sun_position_m(f64::NAN).is_err());
    }
}
