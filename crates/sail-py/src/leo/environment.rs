//! Atmospheres (exponential, NRLMSISE-00), the Sun, and Earth's shadow.

#[allow(unused_imports)]
use super::*;

/// Vallado's exponential atmosphere, as the paper uses.
#[pyclass(
    module = "solarsail._native",
    name = "ExponentialAtmosphere",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct ExponentialAtmosphere;

#[pymethods]
impl ExponentialAtmosphere {
    #[new]
    fn new() -> Self {
        ExponentialAtmosphere
    }

    /// Density in kg/m^3 at altitude_m (a number or an array).
    fn density<'py>(
        &self,
        py: Python<'py>,
        altitude_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let h = batch::scalars(altitude_m, "altitude_m")?;
        Ok(batch::rows(&[&h])?
            .run(py, |i| l::ExponentialAtmosphere.density(h.at(i)))?
            .scalars(py))
    }

    /// Scale height in m of the table row used at altitude_m.
    fn scale_height<'py>(
        &self,
        py: Python<'py>,
        altitude_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let h = batch::scalars(altitude_m, "altitude_m")?;
        Ok(batch::rows(&[&h])?
            .run(py, |i| l::ExponentialAtmosphere.scale_height(h.at(i)))?
            .scalars(py))
    }

    /// The rows (h0 km, rho0 kg/m^3, H km), shape (28, 3).
    #[staticmethod]
    fn table<'py>(py: Python<'py>) -> Bound<'py, PyAny> {
        let t = l::atmosphere::VALLADO_TABLE;
        Array2::from_shape_fn((t.len(), 3), |(i, j)| [t[i].0, t[i].1, t[i].2][j])
            .into_pyarray(py)
            .into_any()
    }

    fn __repr__(&self) -> String {
        "ExponentialAtmosphere()".to_string()
    }
}

/// The paper's Sun: unit Earth-to-Sun direction(s) at t_s seconds (circular on the ecliptic).
#[pyfunction]
#[pyo3(signature = (t_s, lambda0 = 0.0, period_s = l::sun::TROPICAL_YEAR_S, obliquity = l::sun::OBLIQUITY_PAPER_RAD))]
pub(super) fn paper_sun_direction<'py>(
    py: Python<'py>,
    t_s: &Bound<'py, PyAny>,
    lambda0: f64,
    period_s: f64,
    obliquity: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let t = batch::scalars(t_s, "t_s")?;
    Ok(batch::rows(&[&t])?
        .run(py, |i| {
            l::sun::paper_sun_direction(t.at(i), lambda0, period_s, obliquity)
        })?
        .vectors(py))
}

/// Low-precision solar position (Astronomical Almanac, ~0.01 deg): (unit direction, distance m),
/// equator and equinox of date, at Julian date jd.
#[pyfunction]
pub(super) fn low_precision_sun<'py>(
    py: Python<'py>,
    jd: f64,
) -> PyResult<(Bound<'py, PyAny>, f64)> {
    let (u, d) = l::sun::low_precision_sun(jd).py()?;
    Ok((vec_out(py, &u), d))
}

/// Julian date of a Gregorian calendar date (day may be fractional).
#[pyfunction]
pub(super) fn julian_date(
    year: &Bound<'_, PyAny>,
    month: &Bound<'_, PyAny>,
    day: f64,
) -> PyResult<f64> {
    let (first, last) = l::sun::GREGORIAN_YEAR_RANGE;
    let year = crate::convert::i32_in(year, "year", first, last)?;
    let month = crate::convert::u32_in(month, "month", 1, 12)?;
    l::sun::julian_date(year, month, day).py()
}

/// Cylindrical Earth shadow: 0 in shadow, 1 in sunlight, for r (3,) or (N, 3) in m.
#[pyfunction]
#[pyo3(signature = (r, sun_direction, body_radius_m = l::R_EARTH_M))]
pub(super) fn shadow_cylindrical<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    sun_direction: &Bound<'py, PyAny>,
    body_radius_m: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = vector(sun_direction, "sun_direction")?;
    let r = batch::vectors(r, "r")?;
    Ok(batch::rows(&[&r])?
        .run(py, |i| l::shadow::cylindrical(&r.at(i), &s, body_radius_m))?
        .scalars(py))
}

/// Conical Earth shadow with penumbra: the visible fraction of the solar disk (0 to 1).
#[pyfunction]
#[pyo3(signature = (r, sun_position, body_radius_m = l::R_EARTH_M, sun_radius_m = core::R_SUN_M))]
pub(super) fn shadow_conical<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    sun_position: &Bound<'py, PyAny>,
    body_radius_m: f64,
    sun_radius_m: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = vector(sun_position, "sun_position")?;
    let r = batch::vectors(r, "r")?;
    Ok(batch::rows(&[&r])?
        .run(py, |i| {
            l::shadow::conical(&r.at(i), &s, body_radius_m, sun_radius_m)
        })?
        .scalars(py))
}

/// NRLMSISE-00 (through the `nrlmsise00` crate), SI units, local solar time from UT and longitude.
#[pyclass(module = "solarsail._native", name = "Nrlmsise00", frozen)]
pub struct Nrlmsise00 {
    inner: l::msis::Nrlmsise00,
}

impl Nrlmsise00 {
    /// Evaluates the model at every row of the broadcast position/time arguments.
    #[allow(clippy::too_many_arguments)]
    fn rows(
        &self,
        py: Python<'_>,
        day_of_year: &Bound<'_, PyAny>,
        seconds_ut: &Bound<'_, PyAny>,
        altitude_m: &Bound<'_, PyAny>,
        latitude_rad: &Bound<'_, PyAny>,
        longitude_rad: &Bound<'_, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'_, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<batch::Out<Vec<l::msis::MsisOutput>>> {
        let (first, last) = l::msis::DAY_OF_YEAR_RANGE;
        let day_of_year = crate::convert::u32_in(day_of_year, "day_of_year", first, last)?;
        let t = batch::scalars(seconds_ut, "seconds_ut")?;
        let h = batch::scalars(altitude_m, "altitude_m")?;
        let lat = batch::scalars(latitude_rad, "latitude_rad")?;
        let lon = batch::scalars(longitude_rad, "longitude_rad")?;
        let apv = f64_array(ap, "ap")?;
        let ap = match apv.shape() {
            [] => l::msis::Ap::Daily(apv.iter().copied().next().unwrap_or(f64::NAN)),
            [7] => {
                let mut h = [0.0; 7];
                for (k, x) in apv.iter().enumerate() {
                    h[k] = *x;
                }
                l::msis::Ap::History(h)
            }
            s => {
                return Err(invalid(
                    "ap",
                    "a daily Ap (number) or the 7-element ap history",
                    format!("shape {s:?}"),
                ))
            }
        };
        let model = &self.inner;
        batch::rows(&[&t, &h, &lat, &lon])?.costly().run(py, |i| {
            model.evaluate(&l::msis::MsisInput {
                day_of_year,
                seconds_ut: t.at(i),
                altitude_m: h.at(i),
                latitude_rad: lat.at(i),
                longitude_rad: lon.at(i),
                f107_average,
                f107_previous_day,
                ap,
                local_solar_time_h,
            })
        })
    }
}

#[pymethods]
impl Nrlmsise00 {
    #[new]
    fn new() -> Self {
        Nrlmsise00 {
            inner: l::msis::Nrlmsise00::new(),
        }
    }

    /// Total mass density for drag (with anomalous oxygen), kg/m^3. Position and time arguments
    /// are numbers or 1-d arrays of one length; ap is the daily Ap or the 7-element history.
    #[pyo3(signature = (day_of_year, seconds_ut, altitude_m, latitude_rad, longitude_rad, f107_average, f107_previous_day, ap, local_solar_time_h = None))]
    #[allow(clippy::too_many_arguments)]
    fn density<'py>(
        &self,
        py: Python<'py>,
        day_of_year: &Bound<'py, PyAny>,
        seconds_ut: &Bound<'py, PyAny>,
        altitude_m: &Bound<'py, PyAny>,
        latitude_rad: &Bound<'py, PyAny>,
        longitude_rad: &Bound<'py, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'py, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let out = self.rows(
            py,
            day_of_year,
            seconds_ut,
            altitude_m,
            latitude_rad,
            longitude_rad,
            f107_average,
            f107_previous_day,
            ap,
            local_solar_time_h,
        )?;
        Ok(out.scalars_of(py, |o| o.density))
    }

    /// Everything the model returns, as an Nrlmsise00Output of numbers or arrays: density,
    /// density_without_anomalous_oxygen [kg/m^3], temperature, exospheric_temperature [K],
    /// number_densities [m^-3] ((8,) or (N, 8): He, O, N2, O2, Ar, H, N, anomalous O).
    #[pyo3(signature = (day_of_year, seconds_ut, altitude_m, latitude_rad, longitude_rad, f107_average, f107_previous_day, ap, local_solar_time_h = None))]
    #[allow(clippy::too_many_arguments)]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        day_of_year: &Bound<'py, PyAny>,
        seconds_ut: &Bound<'py, PyAny>,
        altitude_m: &Bound<'py, PyAny>,
        latitude_rad: &Bound<'py, PyAny>,
        longitude_rad: &Bound<'py, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'py, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let out = self.rows(
            py,
            day_of_year,
            seconds_ut,
            altitude_m,
            latitude_rad,
            longitude_rad,
            f107_average,
            f107_previous_day,
            ap,
            local_solar_time_h,
        )?;
        let d = PyDict::new(py);
        d.set_item("density", out.scalars_of(py, |o| o.density))?;
        d.set_item(
            "density_without_anomalous_oxygen",
            out.scalars_of(py, |o| o.density_without_anomalous_oxygen),
        )?;
        d.set_item("temperature", out.scalars_of(py, |o| o.temperature))?;
        d.set_item(
            "exospheric_temperature",
            out.scalars_of(py, |o| o.exospheric_temperature),
        )?;
        d.set_item(
            "number_densities",
            out.arrays_of(py, |o| o.number_densities),
        )?;
        crate::results::record(py, "Nrlmsise00Output", &d)
    }

    /// Pickle support: the core's JSON document of the model (it has no parameters).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds the model (it has no parameters) from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(Nrlmsise00 {
            inner: l::msis::Nrlmsise00::from_json(&text).py()?,
        })
    }

    fn __repr__(&self) -> String {
        "Nrlmsise00()".to_string()
    }
}
