//! NRLMSISE-00 ([`crate::leo::msis::Nrlmsise00`]) along a LEO trajectory ([`MsisAlongOrbit`]):
//! constant space weather, a spherical Earth and the Earth's rotation from the Greenwich mean
//! sidereal time, so that the density follows the day–night bulge and the season.
//!
//! Conventions: the inertial frame of the run is taken as the true equator and equinox of date
//! (the precession over a run is ignored); the latitude is geocentric, asin(z/|r|), and the
//! altitude the run's (above its spherical Earth), both standing in for geodetic ones (at most
//! 0.19° and about 21 km apart); the longitude is atan2(y, x) − GMST with GMST of IAU 1982 in
//! the linear form of Meeus eq 12.4 (UT1 = the run's time scale).

use super::leo::AtmosphereModel;
use crate::check;
use crate::error::{Result, SailError};
use crate::leo::msis::{Ap, MsisInput, Nrlmsise00, MSIS_MAX_ALTITUDE_M};
use crate::Vec3;

/// Julian date of the March equinox of 2020 (2020-03-20 03:50 UT): the epoch at which the
/// paper's circular Sun (ecliptic longitude 0 at t = 0) is where the real Sun is.
pub const EQUINOX_2020_JD: f64 = 2_458_928.659_722_222;

/// The accepted epochs, Julian dates (years 1583 to 9999 of the Gregorian calendar).
pub const EPOCH_JD_RANGE: (f64, f64) = (2_299_238.5, 5_373_484.5);

/// NRLMSISE-00 asked at each point of a trajectory with time t (s) since `epoch_jd`, under
/// constant F10.7 (daily `f107`, 81-day mean `f107_average`) and daily Ap. Above
/// [`MSIS_MAX_ALTITUDE_M`] the density is taken as 0 (below 1e-16 kg/m³ there; the model
/// is not fitted so high).
#[derive(Debug, Clone)]
pub struct MsisAlongOrbit {
    model: Nrlmsise00,
    epoch_jd: f64,
    f107: f64,
    f107_average: f64,
    ap: f64,
}

impl MsisAlongOrbit {
    /// The model at `epoch_jd` under the given space weather.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `epoch_jd` (outside [`EPOCH_JD_RANGE`]), `f107`,
    /// `f107_average` or `ap` (outside the ranges of [`Nrlmsise00::evaluate`]).
    pub fn new(epoch_jd: f64, f107: f64, f107_average: f64, ap: f64) -> Result<Self> {
        check::in_range("epoch_jd", epoch_jd, EPOCH_JD_RANGE.0, EPOCH_JD_RANGE.1)?;
        let air = MsisAlongOrbit {
            model: Nrlmsise00::new(),
            epoch_jd,
            f107,
            f107_average,
            ap,
        };
        // the space weather is checked once, by the model, at a point of its domain
        air.model
            .evaluate(&air.input(0.0, &Vec3::new(7e6, 0.0, 0.0), 400e3))
            .map_err(|e| {
                e.renamed(|n| {
                    if n == "f107_previous_day" {
                        "f107".into()
                    } else {
                        n
                    }
                })
            })?;
        Ok(air)
    }

    /// The moderate-activity default (F10.7 = 150 sfu daily and mean, Ap = 15) at the March
    /// equinox of 2020 ([`EQUINOX_2020_JD`]).
    pub fn moderate() -> Self {
        MsisAlongOrbit {
            model: Nrlmsise00::new(),
            epoch_jd: EQUINOX_2020_JD,
            f107: 150.0,
            f107_average: 150.0,
            ap: 15.0,
        }
    }

    fn input(&self, t_s: f64, r_m: &Vec3, altitude_m: f64) -> MsisInput {
        let jd = self.epoch_jd + t_s / 86_400.0;
        let (day_of_year, seconds_ut) = day_and_seconds(jd);
        let norm = r_m.norm();
        let lat = if norm > 0.0 {
            (r_m.z / norm).clamp(-1.0, 1.0).asin()
        } else {
            0.0
        };
        let lon = r_m.y.atan2(r_m.x) - gmst_rad(jd);
        MsisInput {
            day_of_year,
            seconds_ut,
            altitude_m,
            latitude_rad: lat,
            longitude_rad: lon.rem_euclid(std::f64::consts::TAU),
            f107_average: self.f107_average,
            f107_previous_day: self.f107,
            ap: Ap::Daily(self.ap),
            local_solar_time_h: None,
        }
    }
}

impl AtmosphereModel for MsisAlongOrbit {
    /// NRLMSISE-00's total mass density for drag at the point (0 above
    /// [`MSIS_MAX_ALTITUDE_M`]).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `altitude_m` (negative or not finite) or
    /// `t_s` (an epoch outside the calendar); [`SailError::Numerical`] if the model fails.
    fn density_kg_m3(&self, t_s: f64, r_m: &Vec3, altitude_m: f64) -> Result<f64> {
        check::non_negative("altitude_m", altitude_m, "m")?;
        let jd = self.epoch_jd + check::finite("t_s", t_s)? / 86_400.0;
        if !(EPOCH_JD_RANGE.0..=EPOCH_JD_RANGE.1).contains(&jd) {
            return Err(SailError::invalid("t_s", "a date in 1583–9999", t_s));
        }
        if altitude_m > MSIS_MAX_ALTITUDE_M {
            return Ok(0.0);
        }
        self.model.density(&self.input(t_s, r_m, altitude_m))
    }
}

/// Greenwich mean sidereal time at Julian date `jd` (UT1), rad in [0, 2π): Meeus eq 12.4
/// without its T² and T³ terms (below 0.1 s of time over a century).
pub fn gmst_rad(jd: f64) -> f64 {
    let d = jd - 2_451_545.0;
    // the fraction of the day first, so that a large d loses no precision in the product
    let deg = 280.460_618_37 + 360.0 * (d.fract()) + 0.985_647_366_29 * d;
    deg.to_radians().rem_euclid(std::f64::consts::TAU)
}

/// Day of the year (1–366) and seconds of the day (UT) of the Julian date `jd` (Meeus ch. 7,
/// Gregorian calendar).
pub fn day_and_seconds(jd: f64) -> (u32, f64) {
    let j = jd + 0.5;
    let z = j.floor();
    let f = j - z;
    let alpha = ((z - 1_867_216.25) / 36_524.25).floor();
    let a = z + 1.0 + alpha - (alpha / 4.0).floor();
    let b = a + 1524.0;
    let c = ((b - 122.1) / 365.25).floor();
    let d = (365.25 * c).floor();
    let e = ((b - d) / 30.6001).floor();
    let day = b - d - (30.6001 * e).floor();
    let month = if e < 14.0 { e - 1.0 } else { e - 13.0 };
    let year = if month > 2.0 { c - 4716.0 } else { c - 4715.0 };
    let y = year as i64;
    let leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    let k = if leap { 1.0 } else { 2.0 };
    // Meeus p. 65: N = ⌊275M/9⌋ − K⌊(M + 9)/12⌋ + D − 30
    let n = (275.0 * month / 9.0).floor() - k * ((month + 9.0) / 12.0).floor() + day - 30.0;
    let seconds = (f * 86_400.0).clamp(0.0, 86_400.0);
    (n as u32, seconds)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::leo::sun::julian_date;

    #[test]
    fn day_of_year_and_time_round_trip_the_julian_date() {
        for (y, m, d, doy) in [
            (2000, 1, 1.5, 1),
            (2020, 3, 20.16, 80),
            (2021, 12, 31.75, 365),
            (2024, 12, 31.25, 366),
            (1900, 3, 1.0, 60),
        ] {
            let jd = julian_date(y, m, d).unwrap();
            let (n, s) = day_and_seconds(jd);
            assert_eq!(n, doy, "{y}-{m}-{d}");
            assert!((s - d.fract() * 86_400.0).abs() < 1e-3, "{s}");
        }
    }

    #[test]
    fn gmst_matches_meeus_example_12a() {
        // Meeus example 12.a: 1987 April 10, 0h UT: GMST = 13h10m46.3668s
        let jd = julian_date(1987, 4, 10.0).unwrap();
        let want = (13.0 + 10.0 / 60.0 + 46.3668 / 3600.0) * 15.0;
        let got = gmst_rad(jd).to_degrees();
        assert!((got - want).abs() < 1e-4, "{got} {want}");
    }

    #[test]
    fn density_follows_the_sun_and_vanishes_above_the_fit() {
        let air = MsisAlongOrbit::moderate();
        let r = 6.778e6;
        // at the March equinox near 03:50 UT the subsolar point is near longitude 120° E
        let rho = |lon_deg: f64| {
            let l = lon_deg.to_radians() + gmst_rad(EQUINOX_2020_JD);
            let p = Vec3::new(r * l.cos(), r * l.sin(), 0.0);
            air.density_kg_m3(0.0, &p, 400e3).unwrap()
        };
        let (day, night) = (rho(135.0), rho(-45.0));
        assert!(day > 1.5 * night, "{day} {night}");
        assert!(day > 1e-12 && day < 1e-11, "{day}");
        let p = Vec3::new(1e7, 0.0, 0.0);
        assert_eq!(air.density_kg_m3(0.0, &p, 3.5e6).unwrap(), 0.0);
        assert!(air.density_kg_m3(0.0, &p, -1.0).is_err());
    }

    #[test]
    fn bad_space_weather_is_named() {
        let e = MsisAlongOrbit::new(EQUINOX_2020_JD, 500.0, 150.0, 15.0).unwrap_err();
        assert!(e.to_string().contains("f107"), "{e}");
        let e = MsisAlongOrbit::new(EQUINOX_2020_JD, 150.0, 150.0, 300.0).unwrap_err();
        assert!(e.to_string().contains("ap"), "{e}");
        let e = MsisAlongOrbit::new(f64::NAN, 150.0, 150.0, 15.0).unwrap_err();
        assert!(e.to_string().contains("epoch_jd"), "{e}");
    }
}
