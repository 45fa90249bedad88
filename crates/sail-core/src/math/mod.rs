//! The mathematical leaf of the crate: 3-vectors and 3×3 matrices (nalgebra), the rank-3
//! tensor, the skew matrix, overflow-safe norms, rotations, and the scalar trait that lets the
//! model run in `f64` or in dual numbers. Nothing here knows of sails or orbits.

mod tensor3;
#[cfg(test)]
pub(crate) mod test_rng;

pub use tensor3::Tensor3;

use num_dual::DualNum;

/// 3-vector of f64 (nalgebra).
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3×3 matrix of f64 (nalgebra).
pub type Mat3 = nalgebra::Matrix3<f64>;

/// Scalar types the model can be evaluated in: `f64`, `num_dual::Dual64`, …
pub trait Scalar: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> Scalar for T {}

/// The skew matrix ṽ of Appendix A (eq 116): ṽ·w = v × w.
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Euclidean norm without under- or overflow of the squares (scaled by the largest component);
/// NaN if a component is NaN.
pub fn norm_scaled(v: &Vec3) -> f64 {
    if v.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let m = v.amax();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).norm()
}

/// Rotation by `angle` radians about +z.
pub fn rot_z(angle: f64) -> Mat3 {
    nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), angle).into_inner()
}

/// Rotation by `angle` radians about the unit `axis`.
pub fn rot_axis(axis: &nalgebra::Unit<Vec3>, angle: f64) -> Mat3 {
    nalgebra::Rotation3::from_axis_angle(axis, angle).into_inner()
}

/// A rotation taking unit `a` to unit `b` (the one about a × b; a half turn about an axis
/// normal to `a` when they are opposite).
pub fn rotation_between(a: &Vec3, b: &Vec3) -> Mat3 {
    match nalgebra::Rotation3::rotation_between(a, b) {
        Some(r) => r.into_inner(),
        None => {
            let axis = if a.x.abs() < 0.9 {
                a.cross(&Vec3::x())
            } else {
                a.cross(&Vec3::y())
            };
            rot_axis(&nalgebra::Unit::new_normalize(axis), std::f64::consts::PI)
        }
    }
}

/// The largest departure of a matrix from a proper rotation: max(|qᵀq − I|, |det q − 1|);
/// +∞ if an entry is not finite (never NaN: `f64::max` would drop a NaN term).
pub fn rotation_error(q: &Mat3) -> f64 {
    if !q.iter().all(|v| v.is_finite()) {
        return f64::INFINITY;
    }
    let ortho = (q.transpose() * q - Mat3::identity()).abs().max();
    ortho.max((q.determinant() - 1.0).abs())
}
