//! The exponential atmosphere the paper uses (ref 13: Vallado, *Fundamentals of Astrodynamics
//! and Applications*, table 8-4): ρ = ρ0 exp(−(h − h0)/H) with the row h0 ≤ h < next h0.

use crate::error::{Result, SailError};

/// Vallado's rows (base altitude h0 km, base density ρ0 kg/m³, scale height H km).
pub const VALLADO_TABLE: [(f64, f64, f64); 28] = [
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
];

/// Lowest accepted altitude, m: the surface (the table starts there; below it a spacecraft
/// has hit the ground).
pub const MIN_ALTITUDE_M: f64 = 0.0;

/// The piecewise-exponential density model of [`VALLADO_TABLE`], from the surface
/// ([`MIN_ALTITUDE_M`]) up; above 1000 km the last row.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExponentialAtmosphere;

impl ExponentialAtmosphere {
    /// Vallado's table.
    pub fn new() -> Self {
        ExponentialAtmosphere
    }

    /// The row (h0 km, ρ0, H km) used at `altitude_m`.
    fn row(altitude_m: f64) -> (f64, f64, f64) {
        VALLADO_TABLE[Self::row_index(altitude_m)]
    }

    /// The index in [`VALLADO_TABLE`] of the row used at `altitude_m` (0 below the surface
    /// or for NaN).
    pub fn row_index(altitude_m: f64) -> usize {
        let h_km = altitude_m / 1e3;
        VALLADO_TABLE.iter().rposition(|r| r.0 <= h_km).unwrap_or(0)
    }

    /// Density at `altitude_m` from row `index` of [`VALLADO_TABLE`] whatever the altitude
    /// (the row's exponential continued past its ends), kg/m³: the smooth piece an integrator
    /// holds up to a located row crossing.
    ///
    /// # Errors
    /// As [`ExponentialAtmosphere::density`]; [`SailError::InvalidArgument`] naming `row` past
    /// the table's end.
    pub fn density_on_row(&self, altitude_m: f64, index: usize) -> Result<f64> {
        self.density(altitude_m)?;
        let &(h0, rho0, big_h) = VALLADO_TABLE
            .get(index)
            .ok_or_else(|| SailError::invalid("row", "an index of the table (0 to 27)", index))?;
        Ok(rho0 * (-(altitude_m / 1e3 - h0) / big_h).exp())
    }

    /// Density at geometric altitude `altitude_m` (m above the reference sphere), kg/m³.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `altitude_m` if not finite or below
    /// [`MIN_ALTITUDE_M`] (the surface).
    pub fn density(&self, altitude_m: f64) -> Result<f64> {
        if !(altitude_m.is_finite() && altitude_m >= MIN_ALTITUDE_M) {
            return Err(SailError::invalid(
                "altitude_m",
                "a finite altitude ≥ 0 m (above the surface)",
                altitude_m,
            ));
        }
        let (h0, rho0, big_h) = Self::row(altitude_m);
        Ok(rho0 * (-(altitude_m / 1e3 - h0) / big_h).exp())
    }

    /// The density scale height at `altitude_m`, m (H of the row used).
    ///
    /// # Errors
    /// As [`ExponentialAtmosphere::density`].
    pub fn scale_height(&self, altitude_m: f64) -> Result<f64> {
        self.density(altitude_m)?;
        Ok(Self::row(altitude_m).2 * 1e3)
    }
}
