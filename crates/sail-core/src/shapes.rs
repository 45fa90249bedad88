//! Built-in sail shapes (paper 000, Appendix B): flat plates, the billowed circular sail and
//! the four-quadrant billowed square sail.

use crate::error::{Result, SailError};
use crate::geometry::FacetSet;
use crate::parametric::{integrate, ParametricSurface, Quadrature};
use crate::tensors::SailTensors;
use crate::{Mat3, Vec3};

/// A flat `width_m × height_m` rectangle in the plane z = centre.z, sides along x and y,
/// normal +z (Sun on +z), tensors about the origin. Exact: one facet at the centroid.
///
/// # Errors
/// [`SailError::InvalidArgument`] for a non-positive or non-finite side or a non-finite centre.
pub fn flat_rectangle(width_m: f64, height_m: f64, centre: Vec3) -> Result<SailTensors> {
    for (name, v) in [("width_m", width_m), ("height_m", height_m)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(SailError::invalid(name, "a finite length > 0 m", v));
        }
    }
    SailTensors::from_facets(FacetSet {
        normals: vec![Vec3::z()],
        areas: vec![width_m * height_m],
        centroids: vec![centre],
        exact: true,
    })
    .map_err(|e| match e {
        SailError::InvalidArgument { got, .. } => SailError::InvalidArgument {
            name: "centre".into(),
            expected: "a finite point".into(),
            got,
        },
        other => other,
    })
}

/// A flat plate of `area_m2` centred on the origin, normal +z (a square, for the facet data).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `area_m2` if it is not finite and positive.
pub fn flat_plate(area_m2: f64) -> Result<SailTensors> {
    if !(area_m2.is_finite() && area_m2 > 0.0) {
        return Err(SailError::invalid(
            "area_m2",
            "a finite area > 0 m²",
            area_m2,
        ));
    }
    let side = area_m2.sqrt();
    flat_rectangle(side, side, Vec3::zeros())
}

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
        let s = (rad * rad - y * y).sqrt();
        ((rad - d) - s, y / s)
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
    if !(side_m.is_finite() && side_m > 0.0) {
        return Err(SailError::invalid("side", "a finite length > 0 m", side_m));
    }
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

/// Rotation by `angle` radians about +z.
pub fn rot_z(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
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

/// Tensors of the billowed circular sail by quadrature (the check on the closed forms in
/// [`crate::circular`]).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `radius` or `alpha_max` when out of range.
pub fn circular_billowed_quadrature(
    radius_m: f64,
    alpha_max: f64,
    q: Quadrature,
) -> Result<SailTensors> {
    crate::circular::check(radius_m, alpha_max)?;
    integrate(
        &CircularBillowed {
            radius_m,
            alpha_max,
        },
        q,
    )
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
) -> Result<crate::TriangleMesh> {
    check_square(side_m, billow)?;
    let q = crate::parametric::mesh(&Quadrant { side_m, billow }, cells_edge, cells_radial)?;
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
    crate::TriangleMesh::new(vertices, triangles)
}
