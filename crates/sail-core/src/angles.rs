//! Attitude angles of the Sun direction in the body frame: the paper's sun-line angle α and
//! cone angle δ (eq 73), r̂ = (−cos δ sin α, −sin δ sin α, −cos α), and the gnomonic
//! coordinates (x, y) = tan α (cos δ, sin δ), r̂ = −(x, y, 1)/√(1 + x² + y²), which are regular at
//! α = 0 where (α, δ) are not. Shared by the partials (§III) and the guidance laws (§IV).

use crate::math::Vec3;

/// Unit Sun direction from the sun-line angle α and cone angle δ (eq 73).
pub fn sun_direction(alpha: f64, delta: f64) -> Vec3 {
    Vec3::new(
        -delta.cos() * alpha.sin(),
        -delta.sin() * alpha.sin(),
        -alpha.cos(),
    )
}

/// (∂r̂/∂α, ∂r̂/∂δ) (eqs 78–79).
pub fn sun_direction_partials(alpha: f64, delta: f64) -> (Vec3, Vec3) {
    let (sa, ca) = alpha.sin_cos();
    let (sd, cd) = delta.sin_cos();
    (
        Vec3::new(-cd * ca, -sd * ca, sa),
        Vec3::new(sd * sa, -cd * sa, 0.0),
    )
}

/// r̂ from gnomonic coordinates.
pub fn gnomonic_direction(x: f64, y: f64) -> Vec3 {
    -Vec3::new(x, y, 1.0) / (1.0 + x * x + y * y).sqrt()
}

/// (∂r̂/∂x, ∂r̂/∂y) of [`gnomonic_direction`]: with w = (x, y, 1), r̂ = −w/|w| and
/// ∂r̂/∂x = −(e_x − (w·e_x) w/|w|²)/|w|, likewise for y.
pub fn gnomonic_partials(x: f64, y: f64) -> (Vec3, Vec3) {
    let w = Vec3::new(x, y, 1.0);
    let n2 = w.norm_squared();
    let n = n2.sqrt();
    (
        -(Vec3::x() - w * (x / n2)) / n,
        -(Vec3::y() - w * (y / n2)) / n,
    )
}

/// (α, δ) of eq 73 from gnomonic coordinates, with α ≥ 0 and δ in [0, 2π).
pub fn gnomonic_to_angles(x: f64, y: f64) -> (f64, f64) {
    let alpha = x.hypot(y).atan();
    let delta = if x == 0.0 && y == 0.0 {
        0.0
    } else {
        y.atan2(x).rem_euclid(std::f64::consts::TAU)
    };
    (alpha, delta)
}
