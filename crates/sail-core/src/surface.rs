//! What a set of tensors remembers of its surface: enough to tell whether the tensor model is
//! valid for a Sun direction (every facet lit from the front), and, where facets are kept, the
//! data for the exact facet-by-facet sum.

use crate::math::{Mat3, Vec3};
use std::sync::Arc;

/// A facet counts as back-lit when n̂·r̂ exceeds this (grazing facets contribute nothing).
pub const LIT_TOLERANCE: f64 = 1e-12;

/// Flat surface elements: unit normal (sun-facing side), area and centroid, in the body frame.
#[derive(Debug, Clone, PartialEq, Default)]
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
#[derive(Debug, Clone, PartialEq)]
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
        bound_sin_cos: (f64, f64),
    },
}

/// `true` when every unit vector within the half-angle θ (given as (sin θ, cos θ)) of `axis`
/// has n·r̂ ≤ [`LIT_TOLERANCE`]: the largest n·r̂ over the cone is cos(φ − θ) when the angle φ
/// between axis and r̂ exceeds θ (and 1 otherwise).
fn cone_faces_away(axis: &Vec3, (sin_t, cos_t): (f64, f64), r_hat: &Vec3) -> bool {
    let c = axis.dot(r_hat);
    let s = axis.cross(r_hat).norm();
    // φ > θ  ⟺  sin(φ − θ) > 0;  then max n·r̂ = cos(φ − θ)
    s * cos_t - c * sin_t > 0.0 && c * cos_t + s * sin_t <= LIT_TOLERANCE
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
    /// is not entirely facing the Sun counts as one.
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

/// One piece of surface behind a set of tensors: its normal set and, if kept, its facets.
#[derive(Debug, Clone, PartialEq)]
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
