//! NRLMSISE-00 (Picone, Hedin, Drob & Aikin 2002) through the `nrlmsise00` crate, a port that
//! reproduces the reference C code bit for bit on its published cases. Driven by F10.7 and Ap;
//! the local solar time is derived from universal time and longitude.

use crate::check::{self, in_range};
use crate::error::{Result, SailError};
use nrlmsise00::{Input, MagneticActivity, Model};

/// Highest accepted altitude, m. The model is fitted up to about 1000 km; above, its diffusive
/// profiles extrapolate.
pub const MSIS_MAX_ALTITUDE_M: f64 = 3000e3;
/// Largest accepted ap index. The ap scale ends at 400 (Kp = 9o), but above about 250 the model
/// returns negative densities and temperatures near 110–120 km at high latitude (the reference
/// Fortran code too, with its "DNET LOG ERROR"): a scan of the domain below finds none.
pub const MAX_AP: f64 = 250.0;
/// The accepted F10.7 fluxes (daily and 81-day mean), solar flux units: the solar-minimum floor
/// (about 65) to above almost every daily value observed since 1947; beyond them the fit
/// extrapolates and, with a large ap, fails.
pub const F107_RANGE: (f64, f64) = (60.0, 350.0);
/// The largest accepted difference between the daily and the 81-day F10.7, sfu (observed
/// differences stay below about 150).
pub const MAX_F107_SPREAD: f64 = 200.0;

/// Geomagnetic activity for [`Nrlmsise00`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ap {
    /// The daily mean Ap.
    Daily(f64),
    /// The seven-element history of the reference model (switch 9 = −1): daily Ap, the 3-h ap
    /// for the current interval, 3, 6 and 9 h before, the mean of the eight intervals 12–33 h
    /// before and of the eight 36–57 h before.
    History([f64; 7]),
}

/// Where, when and under which space weather the density is asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MsisInput {
    /// Day of the year, 1 to 366.
    pub day_of_year: u32,
    /// Universal time, seconds of the day in [0, 86400].
    pub seconds_ut: f64,
    /// Geodetic altitude, m, in [0, [`MSIS_MAX_ALTITUDE_M`]].
    pub altitude_m: f64,
    /// Geodetic latitude, rad, in [−π/2, π/2].
    pub latitude_rad: f64,
    /// Geodetic longitude (east), rad.
    pub longitude_rad: f64,
    /// 81-day centred average of F10.7 (solar flux units), > 0.
    pub f107_average: f64,
    /// F10.7 of the previous day (solar flux units), > 0.
    pub f107_previous_day: f64,
    /// Geomagnetic activity (values ≥ 0).
    pub ap: Ap,
    /// Local apparent solar time, h. `None` (the normal use) derives it from universal time and
    /// longitude, UT/3600 + λ/15; a value overrides it, as the reference's published test
    /// cases do.
    pub local_solar_time_h: Option<f64>,
}

/// The model's answer in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MsisOutput {
    /// Total mass density including anomalous oxygen (the reference's `gtd7d`, "effective total
    /// mass density for drag"), kg/m³.
    pub density: f64,
    /// Total mass density without anomalous oxygen (`gtd7`), kg/m³.
    pub density_without_anomalous_oxygen: f64,
    /// Neutral temperature at the altitude, K.
    pub temperature: f64,
    /// Exospheric temperature, K.
    pub exospheric_temperature: f64,
    /// Number densities, m⁻³: He, O, N2, O2, Ar, H, N, anomalous O.
    pub number_densities: [f64; 8],
}

/// The days of the year [`Nrlmsise00::evaluate`] takes (366 in a leap year), inclusive.
pub const DAY_OF_YEAR_RANGE: (u32, u32) = (1, 366);

/// NRLMSISE-00 with every variation switched on (the reference's standard switches), SI units.
#[derive(Debug, Clone, Default)]
pub struct Nrlmsise00 {
    model: Model,
}

impl Nrlmsise00 {
    /// The model.
    pub fn new() -> Self {
        Nrlmsise00 {
            model: Model::new(),
        }
    }

    /// Density, temperatures and number densities at `input`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the field of [`MsisInput`] that is out of range or
    /// not finite (`day_of_year` 1–366, `seconds_ut` [0, 86400], `altitude_m`
    /// [0, 3e6], `latitude_rad` [−π/2, π/2], `longitude_rad` finite, F10.7 values in
    /// [`F107_RANGE`] and within [`MAX_F107_SPREAD`] of each other, `ap` values in
    /// [0, [`MAX_AP`]]); [`SailError::Numerical`] if the model returns a non-finite density
    /// (none is known inside this domain).
    pub fn evaluate(&self, input: &MsisInput) -> Result<MsisOutput> {
        if !(DAY_OF_YEAR_RANGE.0..=DAY_OF_YEAR_RANGE.1).contains(&input.day_of_year) {
            return Err(SailError::invalid(
                "day_of_year",
                "1 to 366",
                input.day_of_year,
            ));
        }
        in_range("seconds_ut", input.seconds_ut, 0.0, 86_400.0)?;
        in_range("altitude_m", input.altitude_m, 0.0, MSIS_MAX_ALTITUDE_M)?;
        let half = std::f64::consts::FRAC_PI_2;
        in_range("latitude_rad", input.latitude_rad, -half, half)?;
        check::finite("longitude_rad", input.longitude_rad)?;
        let (flo, fhi) = F107_RANGE;
        in_range("f107_average", input.f107_average, flo, fhi)?;
        in_range("f107_previous_day", input.f107_previous_day, flo, fhi)?;
        let spread = input.f107_previous_day - input.f107_average;
        if spread.abs() > MAX_F107_SPREAD {
            return Err(SailError::invalid(
                "f107_previous_day, f107_average",
                format!("daily and 81-day fluxes within {MAX_F107_SPREAD} sfu of each other"),
                spread,
            ));
        }
        let magnetic = match input.ap {
            Ap::Daily(a) => {
                in_range("ap", a, 0.0, MAX_AP)?;
                MagneticActivity::Daily { ap: a }
            }
            Ap::History(h) => {
                for (k, a) in h.iter().enumerate() {
                    in_range(&format!("ap[{k}]"), *a, 0.0, MAX_AP)?;
                }
                MagneticActivity::History { ap: h }
            }
        };
        // reduced in radians first: a huge finite longitude overflows in degrees
        let lon_deg = input
            .longitude_rad
            .rem_euclid(std::f64::consts::TAU)
            .to_degrees();
        // the longitude into (−180, 180] keeps the derived local time in the model's range
        let lon_deg = lon_deg - 360.0 * ((lon_deg + 180.0) / 360.0).floor();
        let mut i = Input::consistent(
            input.day_of_year as i32,
            input.seconds_ut,
            input.altitude_m / 1e3,
            input.latitude_rad.to_degrees(),
            lon_deg,
            input.f107_average,
            input.f107_previous_day,
            magnetic,
        );
        if let Some(lst) = input.local_solar_time_h {
            i.local_solar_time_h = in_range("local_solar_time_h", lst, 0.0, 24.0)?;
        }
        let d = self.model.gtd7d::<f64>(&i);
        let out = MsisOutput {
            density: d.total_mass,
            // gtd7's total: the reference sums 1.66e-24 g × (mass number × density) and gtd7d
            // adds 16 × anomalous O; in SI 1.66e-27 kg
            density_without_anomalous_oxygen: d.total_mass - 16.0 * 1.66e-27 * d.anomalous_oxygen,
            temperature: d.temperature,
            exospheric_temperature: d.exospheric_temperature,
            number_densities: [
                d.helium,
                d.atomic_oxygen,
                d.molecular_nitrogen,
                d.molecular_oxygen,
                d.argon,
                d.hydrogen,
                d.atomic_nitrogen,
                d.anomalous_oxygen,
            ],
        };
        if out.density.is_finite() && out.temperature.is_finite() {
            Ok(out)
        } else {
            Err(SailError::Numerical {
                what: "NRLMSISE-00".to_string(),
            })
        }
    }

    /// Total mass density for drag (with anomalous oxygen), kg/m³.
    ///
    /// # Errors
    /// As [`Nrlmsise00::evaluate`].
    pub fn density(&self, input: &MsisInput) -> Result<f64> {
        Ok(self.evaluate(input)?.density)
    }
}
