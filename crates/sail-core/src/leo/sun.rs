//! Where the Sun is: the paper's model (circular motion on the ecliptic) and a low-precision
//! solar ephemeris (the Astronomical Almanac's formula, about 0.01° for 1950–2050).
//! Both return the geocentric direction in the Earth's equator and equinox of date.

use crate::check::{self, finite};
use crate::error::{Result, SailError};
use crate::Vec3;
use std::f64::consts::TAU;

/// The obliquity of the ecliptic used for the paper's model, 23.44° (the paper prints 23.48°
/// and 23.5°; 23.44° is the J2000 value 23.439°, rounded).
pub const OBLIQUITY_PAPER_RAD: f64 = 23.44 * std::f64::consts::PI / 180.0;
/// The tropical year (equinox to equinox), s: 365.24219 days.
pub const TROPICAL_YEAR_S: f64 = 365.242_19 * 86_400.0;
/// The Julian date of J2000.0.
pub const JD_J2000: f64 = 2_451_545.0;

/// The years [`julian_date`] takes, inclusive: Gregorian (from 1583, the first full year of
/// the calendar) with four digits.
pub const GREGORIAN_YEAR_RANGE: (i32, i32) = (1583, 9999);

/// The unit vector towards ecliptic longitude `lambda` (latitude 0) in the equator frame for
/// obliquity `eps`: (cos λ, cos ε sin λ, sin ε sin λ).
pub fn ecliptic_to_equatorial(lambda: f64, eps: f64) -> Vec3 {
    let (sl, cl) = lambda.sin_cos();
    let (se, ce) = eps.sin_cos();
    Vec3::new(cl, ce * sl, se * sl)
}

/// The accepted periods of the paper's Sun, s (a second to about 30 000 years).
pub const PERIOD_RANGE_S: (f64, f64) = (1.0, 1e12);

/// The paper's Sun (§V): moving uniformly on the ecliptic once per `period_s`, at ecliptic
/// longitude `lambda0` (rad) at t = 0 (0: the vernal equinox, where the paper starts), obliquity
/// `obliquity` (rad). Returns the unit Earth-to-Sun direction at `t_s` seconds.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `t_s` or `lambda0` (not finite), `period_s` (outside [`PERIOD_RANGE_S`])
/// or `obliquity` (outside [0, π/2]).
pub fn paper_sun_direction(t_s: f64, lambda0: f64, period_s: f64, obliquity: f64) -> Result<Vec3> {
    finite("t_s", t_s)?;
    finite("lambda0", lambda0)?;
    check::in_range("period_s", period_s, PERIOD_RANGE_S.0, PERIOD_RANGE_S.1)?;
    check::in_range("obliquity", obliquity, 0.0, std::f64::consts::FRAC_PI_2)?;
    let lam = lambda0 + TAU * (t_s / period_s).rem_euclid(1.0);
    Ok(ecliptic_to_equatorial(lam, obliquity))
}

/// The paper's model with its defaults: λ0 = 0 (vernal equinox), one tropical year,
/// obliquity 23.44°.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `t_s` if not finite.
pub fn paper_sun_default(t_s: f64) -> Result<Vec3> {
    paper_sun_direction(t_s, 0.0, TROPICAL_YEAR_S, OBLIQUITY_PAPER_RAD)
}

/// The low-precision solar position of the Astronomical Almanac (section C, "Sun, low
/// precision"): with n = JD − 2451545.0, L = 280.460° + 0.9856474° n, g = 357.528° +
/// 0.9856003° n, λ = L + 1.915° sin g + 0.020° sin 2g, β = 0, ε = 23.439° − 4e-7° n,
/// R = 1.00014 − 0.01671 cos g − 0.00014 cos 2g AU. Stated precision 0.01° in direction for
/// 1950–2050. Returns the unit geocentric direction (equator and mean equinox of date; λ
/// includes aberration) and the distance in m.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `jd` if not finite or more than 200 years from J2000
/// (the formula degrades outside its range).
pub fn low_precision_sun(jd: f64) -> Result<(Vec3, f64)> {
    let n = finite("jd", jd)? - JD_J2000;
    if n.abs() > 200.0 * 365.25 {
        return Err(SailError::invalid(
            "jd",
            "a Julian date within 200 years of J2000 (2451545.0 ± 73050)",
            jd,
        ));
    }
    let d = std::f64::consts::PI / 180.0;
    let l = (280.460 + 0.985_647_4 * n).rem_euclid(360.0);
    let g = ((357.528 + 0.985_600_3 * n).rem_euclid(360.0)) * d;
    let lam = (l + 1.915 * g.sin() + 0.020 * (2.0 * g).sin()) * d;
    let eps = (23.439 - 4.0e-7 * n) * d;
    let r_au = 1.000_14 - 0.016_71 * g.cos() - 0.000_14 * (2.0 * g).cos();
    Ok((ecliptic_to_equatorial(lam, eps), r_au * crate::AU_M))
}

/// The Julian date of a Gregorian calendar date and time (UT or TT as given; Meeus,
/// *Astronomical Algorithms*, ch. 7), valid for dates after 1582-10-15.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `month` (not 1–12), `day` (not in [1, n + 1) for a
/// month of n days) or `year` (not 1583–9999).
pub fn julian_date(year: i32, month: u32, day: f64) -> Result<f64> {
    if !(1..=12).contains(&month) {
        return Err(SailError::invalid("month", "1 to 12", month));
    }
    if !(GREGORIAN_YEAR_RANGE.0..=GREGORIAN_YEAR_RANGE.1).contains(&year) {
        return Err(SailError::invalid(
            "year",
            "a Gregorian year 1583 to 9999",
            year,
        ));
    }
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let days = match month {
        2 if leap => 29,
        2 => 28,
        4 | 6 | 9 | 11 => 30,
        _ => 31,
    };
    if !(day.is_finite() && day >= 1.0 && day < f64::from(days) + 1.0) {
        return Err(SailError::invalid(
            "day",
            format!("a day of the month in [1, {})", days + 1),
            day,
        ));
    }
    let (y, m) = if month <= 2 {
        (year - 1, month + 12)
    } else {
        (year, month)
    };
    let a = (f64::from(y) / 100.0).floor();
    let b = 2.0 - a + (a / 4.0).floor();
    Ok(
        (365.25 * (f64::from(y) + 4716.0)).floor() + (30.6001 * f64::from(m + 1)).floor() + day + b
            - 1524.5,
    )
}
