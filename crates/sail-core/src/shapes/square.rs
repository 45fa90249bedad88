//! The four-quadrant billowed square sail of paper 000, Appendix B (eqs 135–154): one
//! quadrant as a parametric surface, its tensors by quadrature, the whole sail by rotation and
//! sum, and a triangle mesh of it.

use super::mesh::TriangleMesh;
use super::parametric::{integrate, ParametricSurface, Quadrature};
use crate::check;
use crate::error::{Result, SailError};
use crate::math::{rot_z, Vec3};
use crate::tensors::SailTensors;

/// One quadrant of the four-quadrant square sail: the part on −x. It is a section of an
/// oblique circular cone with its apex at the sail centre (origin): booms run from the apex to
/// the corners (−h, ±h, 0), h = side/2, and the outer edge is a circular arc in the plane
/// x = −h through both corners, sagging by `billow·side` away from the Sun (towards −z) at its
/// middle. Parameters: u = y along the edge, v = t ∈ [0, 1] from apex to edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrant {
    /// Side of the square sail, m.
    pub side_m: f64,
    /// Maximum billow as a fraction of the side (0 ≤ billow < 0.5).
    pub billow: f64,
}

impl Quadrant {
    /// Sag z(y) of the edge arc and its slope.
    fn edge(&self, y: f64) -> (f64, f64) {
        let h = 0.5 * self.side_m;
        let d = self.billow * self.side_m;
        if d == 0.0 {
            return (0.0, 0.0);
        }
        let rad = (h * h + d * d) / (2.0 * d);
        if (rad * rad).is_finite() {
            let s = (rad * rad - y * y).sqrt();
            return ((rad - d) - s, y / s);
        }
        // a billow so small that rad² overflows: with u = y/rad, rad − s = y²/(rad(1 + √(1 − u²)))
        // and the slope y/s = u/√(1 − u²), neither of which overflows
        let u = y / rad;
        let c = (1.0 - u * u).sqrt();
        (y * (y / rad) / (1.0 + c) - d, u / c)
    }
}

impl ParametricSurface for Quadrant {
    fn domain(&self) -> ((f64, f64), (f64, f64)) {
        let h = 0.5 * self.side_m;
        ((-h, h), (0.0, 1.0))
    }
    fn point(&self, y: f64, t: f64) -> Vec3 {
        let (z, _) = self.edge(y);
        t * Vec3::new(-0.5 * self.side_m, y, z)
    }
    fn tangents(&self, y: f64, t: f64) -> (Vec3, Vec3) {
        let (z, dz) = self.edge(y);
        (
            t * Vec3::new(0.0, 1.0, dz),
            Vec3::new(-0.5 * self.side_m, y, z),
        )
    }
}

fn check_square(side_m: f64, billow: f64) -> Result<()> {
    check::length("side", side_m)?;
    if !(billow.is_finite() && (0.0..0.5).contains(&billow)) {
        return Err(SailError::invalid(
            "billow",
            "a fraction of the side in [0, 0.5)",
            billow,
        ));
    }
    Ok(())
}

/// Quadrature used for the quadrant: the integrands are polynomial (degree ≤ 2) along the
/// generator, so 4 nodes there are exact; 64 along the smooth edge arc.
const QUADRANT_QUADRATURE: Quadrature = Quadrature {
    nodes_u: 64,
    nodes_v: 4,
    edge_samples: 129,
};

/// Tensors of the single quadrant on −x (eqs 135–144 for side 100 m, billow 0.04), about the
/// sail centre.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `side` or `billow` when out of range.
pub fn quadrant(side_m: f64, billow: f64) -> Result<SailTensors> {
    check_square(side_m, billow)?;
    integrate(&Quadrant { side_m, billow }, QUADRANT_QUADRATURE)
}

/// Tensors of the full four-quadrant sail (eqs 145–154): the −x quadrant rotated by 0, 90,
/// 180 and 270° about z and added, about the sail centre.
///
/// # Errors
/// As [`quadrant`].
///
/// # Examples
/// ```
/// let t = sail_core::shapes::four_quadrant(100.0, 0.04)?;
/// assert!((t.j1.z - 1.0e4).abs() < 1e-6);          // eq 145: the projected area
/// assert!((t.j2[(0, 0)] - 101.26).abs() < 0.005);  // eq 146
/// # Ok::<(), sail_core::SailError>(())
/// ```
pub fn four_quadrant(side_m: f64, billow: f64) -> Result<SailTensors> {
    let q = quadrant(side_m, billow)?;
    let mut total = q.clone();
    for k in 1..4 {
        total = total.combined(&q.rotated(&rot_z(k as f64 * std::f64::consts::FRAC_PI_2))?)?;
    }
    Ok(total)
}

/// A triangle mesh of the four-quadrant sail: each quadrant on a `cells_edge × cells_radial`
/// grid (apex triangles dropped), rotated into place. For facet sums and mesh benchmarks.
///
/// # Errors
/// As [`quadrant`]; [`SailError::InvalidArgument`] for zero cell counts.
pub fn four_quadrant_mesh(
    side_m: f64,
    billow: f64,
    cells_edge: usize,
    cells_radial: usize,
) -> Result<TriangleMesh> {
    check_square(side_m, billow)?;
    let q = super::parametric::mesh(&Quadrant { side_m, billow }, cells_edge, cells_radial)?;
    let mut vertices = Vec::with_capacity(4 * q.vertices().len());
    let mut triangles = Vec::with_capacity(4 * q.triangles().len());
    for k in 0..4 {
        let rot = rot_z(k as f64 * std::f64::consts::FRAC_PI_2);
        let base = vertices.len();
        vertices.extend(q.vertices().iter().map(|v| rot * v));
        triangles.extend(
            q.triangles()
                .iter()
                .map(|t| [t[0] + base, t[1] + base, t[2] + base]),
        );
    }
    TriangleMesh::new(vertices, triangles)
}
