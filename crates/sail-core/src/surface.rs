//! What a set of tensors remembers of its surface: enough to tell whether the tensor model is
//! valid for a Sun direction (every facet lit from the front), and, where facets are kept, the
//! data for the exact facet-by-facet sum; and the bounding cones ([`NormalBound`]) that decide
//! validity with one dot product wherever they can.

use crate::error::{Result, SailError};
use crate::math::{Mat3, Vec3};
use std::f64::consts::FRAC_PI_2;
use std::sync::Arc;

/// A facet counts as back-lit when n̂·r̂ exceeds this (grazing facets contribute nothing).
pub const LIT_TOLERANCE: f64 = 1e-12;

/// Flat surface elements: unit normal (sun-facing side), area and centroid, in the body frame.
///
/// Serialized as its four fields; deserialized with the checks of
/// [`crate::SailTensors::from_facets`] ([`crate::state`]).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct FacetSet {
    /// Unit normals of the sun-facing side.
    pub normals: Vec<Vec3>,
    /// Areas, m².
    pub areas: Vec<f64>,
    /// Centroids (the point the force of a flat facet acts through), body frame, m.
    pub centroids: Vec<Vec3>,
    /// `true` when the facets are the surface itself (a mesh, a flat plate); `false` when they
    /// are quadrature nodes of a curved surface, whose facet sum is then a quadrature rule.
    pub exact: bool,
}

impl FacetSet {
    /// Number of facets.
    pub fn len(&self) -> usize {
        self.normals.len()
    }

    /// `true` if there are no facets.
    pub fn is_empty(&self) -> bool {
        self.normals.is_empty()
    }

    /// `Ok` when the arrays have equal, non-zero lengths and every normal is finite and unit
    /// (to `unit_tolerance`), every area finite and > 0 with a sum in
    /// [`crate::check::AREA_RANGE_M2`], every centroid within [`crate::check::coordinates`];
    /// errors name
    /// `name` and the entry, e.g. `facets.areas[3]`.
    pub(crate) fn check(&self, name: &str, unit_tolerance: f64) -> Result<()> {
        let n = self.normals.len();
        if n == 0 || self.areas.len() != n || self.centroids.len() != n {
            return Err(SailError::invalid(
                name,
                "equal, non-zero numbers of normals, areas and centroids",
                (n, self.areas.len(), self.centroids.len()),
            ));
        }
        for (idx, ((nrm, a), c)) in self
            .normals
            .iter()
            .zip(&self.areas)
            .zip(&self.centroids)
            .enumerate()
        {
            if !(nrm.iter().all(|v| v.is_finite()) && (nrm.norm() - 1.0).abs() < unit_tolerance) {
                return Err(SailError::invalid(
                    format!("{name}.normals[{idx}]"),
                    "a finite unit vector",
                    [nrm.x, nrm.y, nrm.z],
                ));
            }
            let max_area = crate::check::AREA_RANGE_M2.1;
            if !(a.is_finite() && *a > 0.0 && *a <= max_area) {
                return Err(SailError::invalid(
                    format!("{name}.areas[{idx}]"),
                    format!("a finite area in (0, {max_area:e}] m²"),
                    a,
                ));
            }
            crate::check::coordinates(&format!("{name}.centroids[{idx}]"), c)?;
        }
        let total: f64 = self.areas.iter().sum();
        let (lo, hi) = crate::check::AREA_RANGE_M2;
        if !(lo..=hi).contains(&total) {
            return Err(SailError::invalid(
                format!("{name}.areas"),
                format!("areas whose sum is in [{lo:e}, {hi:e}] m²"),
                total,
            ));
        }
        Ok(())
    }

    fn rotated(&self, q: &Mat3) -> Self {
        FacetSet {
            normals: self.normals.iter().map(|n| q * n).collect(),
            areas: self.areas.clone(),
            centroids: self.centroids.iter().map(|c| q * c).collect(),
            exact: self.exact,
        }
    }

    fn translated(&self, offset: &Vec3) -> Self {
        FacetSet {
            centroids: self.centroids.iter().map(|c| c + offset).collect(),
            ..self.clone()
        }
    }
}

/// The set of unit normals a surface has, in a form that answers "is every normal facing
/// away from r̂?" exactly.
///
/// Serialized as `{"kind": "cone", "axis", "half_angle"}` or `{"kind": "finite", "normals",
/// "bound_axis", "bound_half_angle"}` (the sine and cosine are recomputed); deserialized with
/// every invariant checked ([`crate::state`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NormalSet {
    /// Every unit normal within `half_angle` of `axis`, and only those (a paraboloid of
    /// revolution: the billowed circular sail).
    Cone {
        /// Unit axis.
        axis: Vec3,
        /// Half-angle in radians, `0 ≤ half_angle < π/2`.
        half_angle: f64,
    },
    /// A finite set of normals, with a bounding cone for an O(1) pre-test.
    Finite {
        /// The normals.
        normals: Arc<Vec<Vec3>>,
        /// Axis of a cone containing every normal.
        bound_axis: Vec3,
        /// Half-angle of that cone, radians (may exceed π/2, then the pre-test never passes).
        bound_half_angle: f64,
        /// (sin, cos) of `bound_half_angle`, kept so the pre-test needs no trigonometry.
        #[serde(skip_serializing)]
        bound_sin_cos: (f64, f64),
    },
}

/// `true` when every unit vector within the half-angle θ (given as (sin θ, cos θ)) of `axis`
/// has n·r̂ ≤ [`LIT_TOLERANCE`]: the largest n·r̂ over the cone is cos(φ − θ) when the angle φ
/// between axis and r̂ exceeds θ (and 1 otherwise).
fn cone_faces_away(axis: &Vec3, (sin_t, cos_t): (f64, f64), r_hat: &Vec3) -> bool {
    let c = axis.dot(r_hat);
    let s = axis.cross(r_hat).norm();
    // φ ∈ [0, π] and θ ∈ [0, π/2): φ − θ ∈ (−π/2, π]. Where φ > θ the largest n·r̂ over the
    // cone is cos(φ − θ); sin(φ − θ) ≥ 0 keeps φ − θ = π (r̂ exactly opposite the axis, where
    // the sine vanishes) and the cosine test then excludes φ = θ
    s * cos_t - c * sin_t >= 0.0 && c * cos_t + s * sin_t <= LIT_TOLERANCE
}

impl NormalSet {
    /// A finite set with its bounding cone around the mean normal.
    pub fn finite(normals: Vec<Vec3>) -> Self {
        let sum: Vec3 = normals.iter().sum();
        let axis = if sum.norm() > 0.0 {
            sum.normalize()
        } else {
            Vec3::z()
        };
        let half = normals
            .iter()
            .map(|n| axis.cross(n).norm().atan2(axis.dot(n))) // accurate near 0, unlike acos
            .fold(0.0_f64, f64::max);
        NormalSet::Finite {
            normals: Arc::new(normals),
            bound_axis: axis,
            bound_half_angle: half,
            bound_sin_cos: half.sin_cos(),
        }
    }

    /// How many normals are lit from behind for the Sun direction `r_hat` (unit). A cone that
    /// is not entirely facing the Sun counts as one. This is the exact count; the tensors test
    /// their [`NormalBound`]s first and make it only where those do not decide.
    pub fn count_back_lit(&self, r_hat: &Vec3) -> usize {
        match self {
            NormalSet::Cone { axis, half_angle } => {
                usize::from(!cone_faces_away(axis, half_angle.sin_cos(), r_hat))
            }
            NormalSet::Finite {
                normals,
                bound_axis,
                bound_sin_cos,
                ..
            } => {
                if cone_faces_away(bound_axis, *bound_sin_cos, r_hat) {
                    0
                } else {
                    normals
                        .iter()
                        .filter(|n| n.dot(r_hat) > LIT_TOLERANCE)
                        .count()
                }
            }
        }
    }

    fn rotated(&self, q: &Mat3) -> Self {
        match self {
            NormalSet::Cone { axis, half_angle } => NormalSet::Cone {
                axis: q * axis,
                half_angle: *half_angle,
            },
            NormalSet::Finite {
                normals,
                bound_axis,
                bound_half_angle,
                bound_sin_cos,
            } => NormalSet::Finite {
                normals: Arc::new(normals.iter().map(|n| q * n).collect()),
                bound_axis: q * bound_axis,
                bound_half_angle: *bound_half_angle,
                bound_sin_cos: *bound_sin_cos,
            },
        }
    }
}

/// Angle, radians, by which the one-dot test ([`NormalBound::proves_lit`]) keeps clear of the
/// validity limit: it decides only when every normal is at least acos(tol) + this from r̂.
/// Every rounding error of the test and of the exact count it stands for is ≲ 1e-14 in the
/// cosine, and the margin buys ≥ 4e-12 there (see [`NormalBound`]).
pub const BOUND_MARGIN: f64 = 1e-8;

/// The widest bounding cone the one-dot test uses, radians: θ + acos(tol) + margin then stays
/// 1e-3 below π, where sin ≥ 9e-4 turns the margin angle into a margin in the cosine.
pub const MAX_BOUND_HALF_ANGLE: f64 = FRAC_PI_2 - 1e-3;

/// Closed-form cones narrower than this (the flat disc, half-angle 0) get no bound: their exact
/// test rests on sin(φ − θ) > 0, which rounding decides when both θ and π − φ vanish.
const MIN_CONE_HALF_ANGLE: f64 = 1e-6;

/// Added to every computed angle of a bound: covers the rounding of atan2, cross and dot
/// products (a few 1e-16 rad).
const ANGLE_SLACK: f64 = 1e-12;

/// How far from unit length an axis or normal may be for a bound to be built on it (rotations
/// are accepted to 1e-9, so normals drift by about that much per rotation).
const UNIT_SLACK: f64 = 1e-6;

/// A cone of directions (unit `axis`, half-angle θ) containing every normal of a region (or of
/// several), kept with the threshold cos(θ + acos(tol) + margin) so that "every normal is lit"
/// is decided by one dot product where the cone decides it.
///
/// **The threshold.** For r̂ at angle φ from the axis, the largest n̂·r̂ over the unit normals
/// within θ of the axis is cos(max(φ − θ, 0)). With β = acos(tol) ∈ (0, π/2), "every n̂·r̂ ≤ tol"
/// is cos(max(φ − θ, 0)) ≤ tol ⟺ max(φ − θ, 0) ≥ β ⟺ φ ≥ θ + β, and for θ + β ≤ π (φ ≤ π,
/// cos decreasing on [0, π]) that is cos φ ≤ cos(θ + β), i.e. axis·r̂ ≤ cos(θ + β).
///
/// **The margin.** The test passes when fl(axis·r̂) ≤ T = fl(cos(θ + β + η)), η =
/// [`BOUND_MARGIN`]. Both vectors are unit to a few ulps, so cos φ ≤ cos(θ + β + η) + 2e-15,
/// while cos(θ + β + η/2) − cos(θ + β + η) ≥ (η/2)·sin(π − 9e-4) ≥ 4.5e-12 (θ ≤
/// [`MAX_BOUND_HALF_ANGLE`]): hence φ > θ + β + η/2, and every normal is at least β + η/3 from
/// r̂ (and from the ulp-different r̂ the exact count normalises again). Then
/// - a finite set: n̂·r̂ ≤ cos(β + η/3) ≤ tol − 3.3e-9 < 0, so fl(n·r̂) ≤ tol for every
///   normal (|n| within 1e-6 of 1), and [`NormalSet::count_back_lit`] is 0 whether or not its
///   own cone pre-test passes;
/// - a closed-form cone (θ ≥ 1e-6): ψ = φ − θ ∈ (β + η/3, π − θ], so sin ψ ≥ 9.9e-7 and
///   cos ψ ≤ −3.3e-9, each far beyond the ≲ 3e-15 error of the exact test's
///   `s cos θ − c sin θ > 0` and `c cos θ + s sin θ ≤ tol`: both hold, the count is 0.
///
/// A merged cone (axis A, half-angle Θ ≥ ∠(A, aᵢ) + θᵢ for every part i) contains each part's
/// cone (triangle inequality on the sphere), so when it passes, ∠(aᵢ, r̂) ≥ ∠(A, r̂) − ∠(A, aᵢ)
/// > θᵢ + β + η/2 for every part, and the same holds part by part.
///
/// A bound never decides "back-lit": where it does not pass, the exact count is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalBound {
    axis: Vec3,
    half_angle: f64,
    threshold: f64,
}

impl NormalBound {
    /// No normals at all: nothing can be back-lit, the test always passes.
    fn empty() -> Self {
        NormalBound {
            axis: Vec3::zeros(),
            half_angle: f64::NEG_INFINITY,
            threshold: f64::INFINITY,
        }
    }

    /// No usable cone: the test never passes.
    fn unbounded() -> Self {
        NormalBound {
            axis: Vec3::zeros(),
            half_angle: f64::INFINITY,
            threshold: f64::NEG_INFINITY,
        }
    }

    fn is_empty(&self) -> bool {
        self.threshold == f64::INFINITY
    }

    /// The cone about unit `axis` of `half_angle` (unbounded when too wide or not finite).
    fn cone(axis: Vec3, half_angle: f64) -> Self {
        if !(half_angle.is_finite() && (0.0..=MAX_BOUND_HALF_ANGLE).contains(&half_angle)) {
            return NormalBound::unbounded();
        }
        NormalBound {
            axis,
            half_angle,
            threshold: (half_angle + LIT_TOLERANCE.acos() + BOUND_MARGIN).cos(),
        }
    }

    /// The bound of one normal set, built on the normals themselves (a finite set: the cone
    /// about their normalised sum through the farthest normal) or on the closed-form cone.
    pub fn of_normals(set: &NormalSet) -> Self {
        match set {
            NormalSet::Cone { axis, half_angle } => {
                let near_unit =
                    axis.iter().all(|v| v.is_finite()) && (axis.norm() - 1.0).abs() <= UNIT_SLACK;
                if !(near_unit && *half_angle >= MIN_CONE_HALF_ANGLE) {
                    return NormalBound::unbounded();
                }
                NormalBound::cone(axis.normalize(), half_angle + ANGLE_SLACK)
            }
            NormalSet::Finite {
                normals,
                bound_axis,
                bound_half_angle,
                ..
            } => {
                if normals.is_empty() {
                    return NormalBound::empty();
                }
                let usable = normals.iter().all(|n| {
                    n.iter().all(|v| v.is_finite()) && (n.norm() - 1.0).abs() <= UNIT_SLACK
                });
                let sum: Vec3 = normals.iter().sum();
                let len = sum.norm();
                if !(usable && len.is_finite() && len > 0.0) {
                    return NormalBound::unbounded();
                }
                let axis = sum / len;
                // the set's own bounding cone is this one (same axis, same angles) when it was
                // made by `NormalSet::finite`; anything else is measured again
                let half = if *bound_axis == axis && bound_half_angle.is_finite() {
                    *bound_half_angle
                } else {
                    normals
                        .iter()
                        .map(|n| angle_between(&axis, n))
                        .fold(0.0_f64, f64::max)
                };
                NormalBound::cone(axis, half + ANGLE_SLACK)
            }
        }
    }

    /// One bound containing all of `bounds`: the cone about the normalised sum of their axes
    /// through the farthest of their cones (unbounded if any is, empty if all are).
    pub fn merged<'a>(bounds: impl IntoIterator<Item = &'a NormalBound>) -> Self {
        let cones: Vec<&NormalBound> = bounds.into_iter().filter(|b| !b.is_empty()).collect();
        if cones.is_empty() {
            return NormalBound::empty();
        }
        if cones.iter().any(|b| b.half_angle().is_none()) {
            return NormalBound::unbounded();
        }
        let sum: Vec3 = cones.iter().map(|b| b.axis).sum();
        let len = sum.norm();
        if !(len.is_finite() && len > 0.0) {
            return NormalBound::unbounded();
        }
        let axis = sum / len;
        let half = cones
            .iter()
            .map(|b| angle_between(&axis, &b.axis) + b.half_angle)
            .fold(0.0_f64, f64::max);
        NormalBound::cone(axis, half + ANGLE_SLACK)
    }

    /// `true` when the cone alone proves every normal lit (n̂·r̂ ≤ tol, and the exact count is
    /// 0) for the unit Sun direction `r_hat` (unit to within 1e-14); `false` says nothing.
    #[inline]
    pub fn proves_lit(&self, r_hat: &Vec3) -> bool {
        self.axis.dot(r_hat) <= self.threshold
    }

    /// The unit axis (zero for a bound without a cone).
    pub fn axis(&self) -> Vec3 {
        self.axis
    }

    /// The half-angle, radians, or `None` when there is no cone (no normals, or none usable).
    pub fn half_angle(&self) -> Option<f64> {
        self.half_angle.is_finite().then_some(self.half_angle)
    }
}

/// The angle between two vectors, accurate near 0 (unlike acos) and independent of their
/// lengths.
fn angle_between(a: &Vec3, b: &Vec3) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}

/// One piece of surface behind a set of tensors: its normal set and, if kept, its facets.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Region {
    /// The normals, for the validity test.
    pub normals: NormalSet,
    /// The facets, for the facet-sum fallback (none for closed forms without a discretisation).
    pub facets: Option<Arc<FacetSet>>,
}

impl Region {
    /// A region whose normal set is exactly its facets' normals.
    pub fn from_facets(facets: FacetSet) -> Self {
        Region {
            normals: NormalSet::finite(facets.normals.clone()),
            facets: Some(Arc::new(facets)),
        }
    }

    pub(crate) fn rotated(&self, q: &Mat3) -> Self {
        Region {
            normals: self.normals.rotated(q),
            facets: self.facets.as_ref().map(|f| Arc::new(f.rotated(q))),
        }
    }

    pub(crate) fn translated(&self, offset: &Vec3) -> Self {
        Region {
            normals: self.normals.clone(),
            facets: self.facets.as_ref().map(|f| Arc::new(f.translated(offset))),
        }
    }
}

/// The normal set of a paraboloid-like surface whose normals are exactly a cone.
pub(crate) fn cone_region(axis: Vec3, half_angle: f64, facets: Option<FacetSet>) -> Region {
    Region {
        normals: NormalSet::Cone { axis, half_angle },
        facets: facets.map(Arc::new),
    }
}
