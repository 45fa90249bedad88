//! The one home of argument validation. Every public function checks its arguments through
//! these, so that a rejection always names the argument as the caller spells it and states the
//! accepted range in the same words.
//!
//! ## Domains
//! Each accepted input gives a finite result; everything outside is an
//! [`SailError::InvalidArgument`] naming the argument, raised before anything is allocated,
//! read or integrated.
//!
//! | argument | domain | where |
//! |---|---|---|
//! | spacecraft mass | [1e-6, 1e9] kg ([`MASS_RANGE_KG`]) | [`mass`] |
//! | gravitational parameter μ | [1e-6, 1e22] m³/s² ([`MIN_MU_M3_S2`], [`MAX_MU_M3_S2`]) | [`mu`] |
//! | optical ρ, s, B_f, B_b, ε_f, ε_b | [0, 1] each, ε_f + ε_b > 0 | [`crate::Optics::new`] |
//! | sail lengths (sides, radii, vertex coordinates) | [1e-6, 1e7] m ([`LENGTH_RANGE_M`]) | [`length`] |
//! | points of the body frame (vertices, reference points, offsets) | coordinates within ±1e7 m | [`coordinates`] |
//! | sail areas | [1e-13, 1e15] m² ([`AREA_RANGE_M2`]) | [`area`] |
//! | distance from the Sun | above the solar radius, ≤ 1e14 m | [`crate::SolarPressure::pressure`] |
//! | orbit radii of initial states | [1e3, 1e14] m ([`DISTANCE_RANGE_M`]) | [`distance`] |
//! | speeds (flow, initial states) | [0, 1e6] m/s ([`MAX_SPEED_M_S`]) | [`speed`] |
//! | orbit states given to element conversions and Gauss' equations | 1 m ≤ \|r\| ≤ 1e14 m, \|v\| ≤ 1e6 m/s | [`position`], [`velocity`] |
//! | element sets | e ≤ 1e6, tan(i/2) ≤ 1e8, a state within the bounds above | [`crate::orbit::Keplerian::new`], [`crate::orbit::Equinoctial::to_state`] |
//! | perturbing accelerations (Gauss' equations) | \|a\| ≤ 1e4 m/s² ([`MAX_ACCELERATION_M_S2`]) | [`acceleration`] |
//! | rotation rate of the atmosphere | \|ω\| ≤ 1 rad/s ([`MAX_ANGULAR_RATE_RAD_S`]) | [`angular_rate`] |
//! | air density | [0, 1e3] kg/m³ ([`MAX_DENSITY_KG_M3`]) | [`density`] |
//! | tensors given as arrays or read from a state | the identities of a surface (J2 symmetric PSD with trace = area, J3 symmetric, J3_ijj = J1_i, tr K2 = 0, …) | [`crate::SailTensors::check_invariants`] |
//! | facets | unit normals, areas > 0 summing into the area range, centroids as points | [`crate::SailTensors::from_facets`] |
//! | quadrature nodes | 1 to 4096 per parameter, ≤ 2²² in all; ≤ 10⁵ edge samples | [`crate::shapes::parametric::check_quadrature`] |
//! | parametric mesh cells | ≤ 2²² | [`crate::shapes::parametric::mesh`] |
//! | mesh files | regular files of ≤ 1 GiB | [`crate::shapes::TriangleMesh::from_obj`], [`crate::shapes::TriangleMesh::from_stl`] |
//! | optics groups of a mesh | indices below the number of triangles, none empty | [`crate::shapes::TriangleMesh::tensors_by_group`] |
//! | altitude, exponential atmosphere | ≥ 0 m | [`crate::leo::ExponentialAtmosphere::density`] |
//! | NRLMSISE-00 indices | ap in [0, 250], F10.7 (daily and 81-day) in [60, 350] sfu and within 200 sfu of each other, altitude [0, 3000 km] | [`crate::leo::msis`] |
//! | dates | Gregorian 1583–9999, days that exist | [`crate::leo::sun::julian_date`] |
//! | J2 position | outside the body's reference sphere | [`crate::leo::j2::j2_acceleration`] |
//! | rows of a batched attitude solve | ≤ 2²² | [`crate::guidance::attitude::batch::MAX_ROWS`] |
//! | heliocentric step budget | 10⁶ attempts by default | [`crate::mission::HeliocentricConfig`] |

use crate::error::{Result, SailError};
use crate::math::{rotation_error, Mat3, Vec3};

/// Largest departure from a proper rotation accepted from a caller (see
/// [`crate::math::rotation_error`]).
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// `value` if it is finite.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` when `value` is NaN or infinite.
pub fn finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SailError::invalid(name, "a finite number", value))
    }
}

/// `value` if it is finite and > 0; `unit` (e.g. `"m"`, or `""`) is quoted in the error.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn positive(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            with_unit("a finite number > 0", unit),
            value,
        ))
    }
}

/// `value` if it is finite and ≥ 0.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn non_negative(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            with_unit("a finite number ≥ 0", unit),
            value,
        ))
    }
}

/// `value` if it is finite and in the closed range [`lo`, `hi`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn in_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            format!("a finite number in [{}, {}]", number(lo), number(hi)),
            value,
        ))
    }
}

/// `v` if every component is finite.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn finite_vec(name: &str, v: &Vec3) -> Result<Vec3> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(*v)
    } else {
        Err(SailError::invalid(
            name,
            "a finite 3-vector",
            [v.x, v.y, v.z],
        ))
    }
}

/// `v` normalised (scaled by its largest component first, so that the squares neither under-
/// nor overflow).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` for a zero, NaN or infinite vector.
pub fn unit(name: &str, v: &Vec3) -> Result<Vec3> {
    // most vectors are neither tiny nor huge: their squared norm is a normal number and one
    // square root normalises them (to within an ulp of the scaled route below)
    let n2 = v.norm_squared();
    if (1e-290..1e290).contains(&n2) {
        return Ok(v / n2.sqrt());
    }
    let m = v.amax();
    if v.iter().all(|c| c.is_finite()) && m > 0.0 {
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

/// `q` if it is a proper rotation (qᵀq = I and det q = +1 to [`ROTATION_TOLERANCE`]).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn rotation(name: &str, q: &Mat3) -> Result<Mat3> {
    if q.iter().all(|v| v.is_finite()) && rotation_error(q) < ROTATION_TOLERANCE {
        Ok(*q)
    } else {
        Err(SailError::invalid(
            name,
            "a proper rotation matrix (qᵀq = I, det q = +1)",
            q,
        ))
    }
}

/// The largest gravitational parameter accepted, m³/s² (about 75 solar masses).
pub const MAX_MU_M3_S2: f64 = 1e22;
/// The smallest gravitational parameter accepted, m³/s² (a body of 15 kg; a 1 km asteroid's is
/// about 50).
pub const MIN_MU_M3_S2: f64 = 1e-6;
/// The accepted spacecraft masses, kg.
pub const MASS_RANGE_KG: (f64, f64) = (1e-6, 1e9);

/// A gravitational parameter, named `mu_m3_s2`, in [[`MIN_MU_M3_S2`], [`MAX_MU_M3_S2`]].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `mu_m3_s2` otherwise.
pub fn mu(mu_m3_s2: f64) -> Result<f64> {
    if mu_m3_s2.is_finite() && (MIN_MU_M3_S2..=MAX_MU_M3_S2).contains(&mu_m3_s2) {
        Ok(mu_m3_s2)
    } else {
        Err(SailError::invalid(
            "mu_m3_s2",
            format!("a finite number in [{MIN_MU_M3_S2:e}, {MAX_MU_M3_S2:e}] m³/s²"),
            mu_m3_s2,
        ))
    }
}

/// The accepted lengths of a sail (sides, radii, vertex coordinates), m.
pub const LENGTH_RANGE_M: (f64, f64) = (1e-6, 1e7);
/// The accepted areas of a sail, m² (from a quadrant of the shortest side in
/// [`LENGTH_RANGE_M`] to a billowed disk or square of the longest).
pub const AREA_RANGE_M2: (f64, f64) = (1e-13, 1e15);
/// The accepted distances from the Sun and orbit radii, m (1 km to 670 AU).
pub const DISTANCE_RANGE_M: (f64, f64) = (1e3, 1e14);
/// The largest accepted speed, m/s (c / 300).
pub const MAX_SPEED_M_S: f64 = 1e6;
/// The largest accepted air density, kg/m³ (about 800 times sea level).
pub const MAX_DENSITY_KG_M3: f64 = 1e3;
/// The largest accepted perturbing acceleration, m/s² (about 1000 g).
pub const MAX_ACCELERATION_M_S2: f64 = 1e4;
/// The largest accepted rotation rate of a central body, rad/s (a turn in 6.3 s).
pub const MAX_ANGULAR_RATE_RAD_S: f64 = 1.0;

fn within(name: &str, value: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(SailError::invalid(
            name,
            format!("a number in [{lo:e}, {hi:e}] {unit}"),
            value,
        ))
    }
}

/// A length named `name`, in [`LENGTH_RANGE_M`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn length(name: &str, length_m: f64) -> Result<f64> {
    within(name, length_m, LENGTH_RANGE_M, "m")
}

/// An area named `name`, in [`AREA_RANGE_M2`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn area(name: &str, area_m2: f64) -> Result<f64> {
    within(name, area_m2, AREA_RANGE_M2, "m²")
}

/// A distance named `name`, in [`DISTANCE_RANGE_M`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn distance(name: &str, distance_m: f64) -> Result<f64> {
    within(name, distance_m, DISTANCE_RANGE_M, "m")
}

/// A speed named `name`, in [0, [`MAX_SPEED_M_S`]].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn speed(name: &str, speed_m_s: f64) -> Result<f64> {
    within(name, speed_m_s, (0.0, MAX_SPEED_M_S), "m/s")
}

/// An air density named `name`, in [0, [`MAX_DENSITY_KG_M3`]].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn density(name: &str, density_kg_m3: f64) -> Result<f64> {
    within(name, density_kg_m3, (0.0, MAX_DENSITY_KG_M3), "kg/m³")
}

/// A spacecraft mass named `name`, in [`MASS_RANGE_KG`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn mass(name: &str, mass_kg: f64) -> Result<f64> {
    let (lo, hi) = MASS_RANGE_KG;
    if mass_kg.is_finite() && (lo..=hi).contains(&mass_kg) {
        Ok(mass_kg)
    } else {
        Err(SailError::invalid(
            name,
            format!("a mass in [{lo:e}, {hi:e}] kg"),
            mass_kg,
        ))
    }
}

/// A point of a sail's body frame (a vertex, a reference point, an offset) named `name`: every
/// coordinate finite and within ±[`LENGTH_RANGE_M`]'s upper end.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn coordinates(name: &str, p_m: &Vec3) -> Result<Vec3> {
    let hi = LENGTH_RANGE_M.1;
    if p_m.iter().all(|x| x.is_finite() && x.abs() <= hi) {
        Ok(*p_m)
    } else {
        Err(SailError::invalid(
            name,
            format!("finite coordinates within ±{hi:e} m"),
            [p_m.x, p_m.y, p_m.z],
        ))
    }
}

/// A perturbing acceleration named `name`: finite, |a| ≤ [`MAX_ACCELERATION_M_S2`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn acceleration(name: &str, a_m_s2: &Vec3) -> Result<Vec3> {
    bounded_vec(name, a_m_s2, MAX_ACCELERATION_M_S2, "m/s²")
}

/// A rotation rate named `name` (either sense), |ω| ≤ [`MAX_ANGULAR_RATE_RAD_S`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn angular_rate(name: &str, omega_rad_s: f64) -> Result<f64> {
    let hi = MAX_ANGULAR_RATE_RAD_S;
    within(name, omega_rad_s, (-hi, hi), "rad/s")
}

/// An orbit state's position named `name`: finite, 1 m ≤ |r| ≤ the largest of
/// [`DISTANCE_RANGE_M`] (an orbit closer than a metre to a point mass is no orbit a sail flies).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn position(name: &str, r_m: &Vec3) -> Result<Vec3> {
    let hi = DISTANCE_RANGE_M.1;
    let n = r_m.norm();
    if r_m.iter().all(|x| x.is_finite()) && (1.0..=hi).contains(&n) {
        Ok(*r_m)
    } else {
        Err(SailError::invalid(
            name,
            format!("a finite position with 1 m ≤ |r| ≤ {hi:e} m"),
            [r_m.x, r_m.y, r_m.z],
        ))
    }
}

/// An orbit state's velocity named `name`: finite, |v| ≤ [`MAX_SPEED_M_S`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `name` otherwise.
pub fn velocity(name: &str, v_m_s: &Vec3) -> Result<Vec3> {
    bounded_vec(name, v_m_s, MAX_SPEED_M_S, "m/s")
}

fn bounded_vec(name: &str, v: &Vec3, hi: f64, unit: &str) -> Result<Vec3> {
    let n = v.norm();
    if v.iter().all(|x| x.is_finite()) && n <= hi {
        Ok(*v)
    } else {
        Err(SailError::invalid(
            name,
            format!("a finite vector of length ≤ {hi:e} {unit}"),
            [v.x, v.y, v.z],
        ))
    }
}

/// `x` as written in a message: plainly between 1e-4 and 1e6 (and 0), in exponent form beyond.
fn number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn with_unit(what: &str, unit: &str) -> String {
    if unit.is_empty() {
        what.to_string()
    } else {
        format!("{what} {unit}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::test_rng::Lcg;

    #[test]
    fn unit_vectors_of_every_scale_have_unit_length_and_bad_ones_are_named() {
        let mut rng = Lcg::new(7);
        // from 1e-300 to 1e300: below 1e-145 and above 1e145 the squared norm leaves the
        // normal range and the scaled route takes over
        for k in -300..=300 {
            let scale = 10f64.powi(k);
            let mut c = || 2.0 * rng.uniform() - 1.0;
            let v = Vec3::new(c(), c(), c()) * scale;
            let u = unit("v", &v).unwrap();
            assert!((u.norm() - 1.0).abs() < 4.0 * f64::EPSILON, "{k}: {u:?}");
            assert!((u - v / v.amax() / (v / v.amax()).norm()).amax() < 4.0 * f64::EPSILON);
        }
        for bad in [
            Vec3::zeros(),
            Vec3::new(f64::NAN, 0.0, 1.0),
            Vec3::new(f64::INFINITY, 0.0, 0.0),
        ] {
            let e = unit("sun_position", &bad).unwrap_err();
            assert!(e.to_string().contains("sun_position"), "{e}");
        }
        // subnormal but non-zero: the scaled route normalises it
        let tiny = unit("v", &Vec3::new(3e-320, 4e-320, 0.0)).unwrap();
        assert!((tiny.norm() - 1.0).abs() < 1e-3, "{tiny:?}");
    }
}
