//! Closed-form tensors of the billowed circular sail (paper 000, eqs 124–134, corrected).
//!
//! Surface z = −α r²/(2R₀) + αR₀/2 over r ≤ R₀, Sun on +z; α < 0 is concave seen from the
//! Sun. With k = α/R₀ the sun-facing normal is n̂ = (k x, k y, 1)/√(1 + k²r²).

use super::parametric::{integrate, ParametricSurface, Quadrature};
use crate::check;
use crate::error::{Result, SailError};
use crate::math::{Mat3, Tensor3, Vec3};
use crate::surface::cone_region;
use crate::tensors::SailTensors;
use std::f64::consts::PI;

/// The billowed circular sail of eq 124, z = −α r²/(2R₀) + αR₀/2, as a parametric surface in
/// (r, θ). α < 0 is concave seen from the Sun (on +z); the rim is at z = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularBillowed {
    /// Radius R₀, m.
    pub radius_m: f64,
    /// Slope at the rim α_max (dimensionless).
    pub alpha_max: f64,
}

impl ParametricSurface for CircularBillowed {
    fn domain(&self) -> ((f64, f64), (f64, f64)) {
        ((0.0, self.radius_m), (0.0, std::f64::consts::TAU))
    }
    fn point(&self, r: f64, th: f64) -> Vec3 {
        let (a, r0) = (self.alpha_max, self.radius_m);
        Vec3::new(
            r * th.cos(),
            r * th.sin(),
            -a * r * r / (2.0 * r0) + a * r0 / 2.0,
        )
    }
    fn tangents(&self, r: f64, th: f64) -> (Vec3, Vec3) {
        let dz = -self.alpha_max * r / self.radius_m;
        (
            Vec3::new(th.cos(), th.sin(), dz),
            Vec3::new(-r * th.sin(), r * th.cos(), 0.0),
        )
    }
}

/// Tensors of the billowed circular sail by quadrature (the check on the closed forms in
/// this module).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `radius` or `alpha_max` when out of range.
pub fn circular_billowed_quadrature(
    radius_m: f64,
    alpha_max: f64,
    q: Quadrature,
) -> Result<SailTensors> {
    check(radius_m, alpha_max)?;
    integrate(
        &CircularBillowed {
            radius_m,
            alpha_max,
        },
        q,
    )
}

/// Validates the radius and rim slope.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `radius` (finite, > 0) or `alpha_max` (finite,
/// |α| ≤ 10).
pub fn check(radius_m: f64, alpha_max: f64) -> Result<()> {
    check::length("radius", radius_m)?;
    if !(alpha_max.is_finite() && alpha_max.abs() <= 10.0) {
        return Err(SailError::invalid(
            "alpha_max",
            "a finite rim slope with |alpha_max| <= 10",
            alpha_max,
        ));
    }
    Ok(())
}

/// Series coefficients (in x = α²) of (6 − 5x − √(1+x)(6 − 8x + x²))/(15x²).
const SERIES_K2: [f64; 18] = [
    0.25,
    -0.125,
    0.057291666666666664,
    -0.0359375,
    0.025390625,
    -0.019205729166666668,
    0.01519775390625,
    -0.012420654296875,
    0.010400899251302083,
    -0.008876800537109375,
    0.007692813873291016,
    -0.006751139958699544,
    0.0059874653816223145,
    -0.005357915163040161,
    0.004831625459094842,
    -0.004386312793940306,
    0.004005524679087102,
    -0.003676875203382224,
];
/// Series coefficients of (−x² + 2x + 2(x − 1) ln(1 + x))/(8x²).
const SERIES_K3: [f64; 18] = [
    0.25,
    -0.20833333333333334,
    0.14583333333333334,
    -0.1125,
    0.09166666666666666,
    -0.07738095238095238,
    0.06696428571428571,
    -0.059027777777777776,
    0.05277777777777778,
    -0.04772727272727273,
    0.043560606060606064,
    -0.04006410256410257,
    0.03708791208791209,
    -0.034523809523809526,
    0.03229166666666667,
    -0.030330882352941176,
    0.028594771241830064,
    -0.027046783625730993,
];
/// Below this x = α² the series are used (truncation < 1e-16 relative; the closed forms lose
/// about ε/x² to cancellation, < 3e-14 above it).
const SERIES_BELOW: f64 = 0.1;

fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, k| acc * x + k)
}

/// (x − ln(1 + x))/(2x²), stable for all x ≥ 0.
fn s_j3(x: f64) -> f64 {
    if x < SERIES_BELOW {
        // Σ (−1)^k x^k / (2(k + 2))
        (0..18).rev().fold(0.0, |acc, k| {
            acc * x + if k % 2 == 0 { 1.0 } else { -1.0 } / (2.0 * (k as f64 + 2.0))
        })
    } else {
        (x - x.ln_1p()) / (2.0 * x * x)
    }
}

fn s_k2(x: f64) -> f64 {
    if x < SERIES_BELOW {
        horner(&SERIES_K2, x)
    } else {
        (6.0 - 5.0 * x - (1.0 + x).sqrt() * (6.0 - 8.0 * x + x * x)) / (15.0 * x * x)
    }
}

fn s_k3(x: f64) -> f64 {
    if x < SERIES_BELOW {
        horner(&SERIES_K3, x)
    } else {
        (-x * x + 2.0 * x + 2.0 * (x - 1.0) * x.ln_1p()) / (8.0 * x * x)
    }
}

/// Closed-form tensors of the billowed circular sail about the origin (the centre of the rim
/// plane), corrected against quadrature (tests/appendix_b.rs):
/// - J2_11 = J2_22 = πR₀²(2 + (α² − 2)√(1+α²))/(3α²) (eq 126 prints (−2 + α));
///   J2_33 = 2πR₀²(√(1+α²) − 1)/α²;
/// - J3_113 (and its permutations, and the same with 2) = πR₀²(α² − ln(1+α²))/(2α²),
///   J3_333 = πR₀² ln(1+α²)/α² (eqs 127–129 are right);
/// - L = (πR₀³α/4)·I (eq 130 is right);
/// - K2_12 = −K2_21 = πR₀³(6 − 5α² − √(1+α²)(6 − 8α² + α⁴))/(15α³) (eq 131 is right);
/// - K3_123 = K3_132 = −K3_213 = −K3_231 = πR₀³(−α⁴ + 2α² + 2(α² − 1)ln(1+α²))/(8α³): eqs
///   132–134 print the prefactor πR₀³/(8α) with the opposite sign and put the entries in
///   slices that break the symmetry K3_ijk = K3_ikj.
///
/// Small |α| uses series of the same expressions (no cancellation; α = 0 gives the flat disk).
/// The result keeps the exact normal cone (half-angle atan|α|) for the validity test and a
/// 24 × 64 quadrature discretisation for the facet-sum fallback.
///
/// # Errors
/// As [`check()`].
pub fn circular_billowed(radius_m: f64, alpha_max: f64) -> Result<SailTensors> {
    check(radius_m, alpha_max)?;
    let (r0, a) = (radius_m, alpha_max);
    let x = a * a;
    let s = (1.0 + x).sqrt();
    let m = x / (s + 1.0); // √(1+x) − 1 without cancellation
    let area_p = PI * r0 * r0;
    let j2_11 = area_p * m * (s + 2.0) / (3.0 * (s + 1.0));
    let j2_33 = 2.0 * area_p / (s + 1.0);
    let j3_113 = area_p * x * s_j3(x);
    // ln(1 + x)/x by its series below 1e-6 (error below x³/4 < 1e-18): for a subnormal x the
    // quotient of two subnormals keeps only a few bits
    let j3_333 = if x < 1e-6 {
        area_p * (1.0 - x / 2.0 + x * x / 3.0)
    } else {
        area_p * x.ln_1p() / x
    };
    let k2_12 = PI * r0.powi(3) * a * s_k2(x);
    let k3_123 = PI * r0.powi(3) * a * s_k3(x);
    let lam = PI * r0.powi(3) * a / 4.0;

    let mut j3 = Tensor3::zeros();
    for (i, j, k) in [
        (0, 0, 2),
        (0, 2, 0),
        (2, 0, 0),
        (1, 1, 2),
        (1, 2, 1),
        (2, 1, 1),
    ] {
        j3.data[i][j][k] = j3_113;
    }
    j3.data[2][2][2] = j3_333;
    let mut k3 = Tensor3::zeros();
    k3.data[0][1][2] = k3_123;
    k3.data[0][2][1] = k3_123;
    k3.data[1][0][2] = -k3_123;
    k3.data[1][2][0] = -k3_123;
    let k2 = Mat3::new(0.0, k2_12, 0.0, -k2_12, 0.0, 0.0, 0.0, 0.0, 0.0);

    let disc = circular_billowed_quadrature(
        r0,
        a,
        Quadrature {
            nodes_u: 24,
            nodes_v: 64,
            edge_samples: 2,
        },
    )?;
    let facets = disc
        .regions()
        .first()
        .and_then(|g| g.facets.as_ref())
        .map(|f| (**f).clone());
    let region = cone_region(Vec3::z(), a.abs().atan(), facets);
    SailTensors::from_parts(
        Vec3::new(0.0, 0.0, area_p),
        Mat3::from_diagonal(&Vec3::new(j2_11, j2_11, j2_33)),
        j3,
        k2,
        k3,
        lam * Mat3::identity(),
        Vec3::zeros(),
        vec![region],
    )
}
