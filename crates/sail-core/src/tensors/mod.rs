//! The force tensors J1, J2, J3 and moment tensors K2, K3, L of a sail surface
//! (paper 000, eqs 11–17 and Appendix A), and the operations on them: rotation, change of
//! reference point (eqs 27–29, corrected), translation of the surface, addition of parts.

use crate::check;
use crate::error::{Result, SailError};
use crate::math::{skew, Mat3, Tensor3, Vec3};
use crate::surface::{FacetSet, NormalBound, Region};

mod invariants;
pub use invariants::{INVARIANT_TOLERANCE, MAX_MOMENT_ARM_M};

/// The surface-normal distribution integrals of a sail, with the moment tensors taken about
/// [`SailTensors::reference_point`] (body frame). See the crate docs for index conventions.
///
/// Serialized as the tensors, the reference point and the regions; deserialized through
/// [`SailTensors::from_parts`] with every region checked ([`crate::state`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SailTensors {
    /// J1_i = ∫ n_i dA, m².
    pub j1: Vec3,
    /// J2_ij = ∫ n_i n_j dA, m² (symmetric; tr J2 = area).
    pub j2: Mat3,
    /// J3_ijk = ∫ n_i n_j n_k dA, m² (fully symmetric; J3_ijj = J1_i).
    pub j3: Tensor3,
    /// K2_ij = ∫ ((ϱ − R) × n)_i n_j dA, m³ (tr K2 = 0).
    pub k2: Mat3,
    /// K3_ijk = ∫ ((ϱ − R) × n)_i n_j n_k dA, m³ (symmetric in j, k; K3_ijj = −ε_ijk L_jk).
    pub k3: Tensor3,
    /// L_ij = ∫ n_i (ϱ − R)_j dA, m³ (normal index first).
    pub l: Mat3,
    /// The reference point R about which K2, K3 and L are taken, body frame, m.
    pub reference_point: Vec3,
    regions: Vec<Region>,
    /// The bound of each region's normals, and one containing them all: the one-dot validity
    /// test. Recomputed wherever the regions change (set, rotated, combined).
    #[serde(skip_serializing)]
    bounds: RegionBounds,
}

/// The bounds of a list of regions: one per region and their merger.
#[derive(Debug, Clone, PartialEq)]
struct RegionBounds {
    each: Vec<NormalBound>,
    all: NormalBound,
}

impl RegionBounds {
    fn of(regions: &[Region]) -> Self {
        let each: Vec<NormalBound> = regions
            .iter()
            .map(|r| NormalBound::of_normals(&r.normals))
            .collect();
        let all = NormalBound::merged(&each);
        RegionBounds { each, all }
    }
}

impl SailTensors {
    /// Assembles tensors from precomputed values and the regions that describe the surface.
    /// Use the constructors ([`SailTensors::from_facets`], the mesh, parametric and shape
    /// constructors) unless you have tensors from elsewhere.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if an entry is not finite.
    #[allow(clippy::too_many_arguments)]
    pub fn from_parts(
        j1: Vec3,
        j2: Mat3,
        j3: Tensor3,
        k2: Mat3,
        k3: Tensor3,
        l: Mat3,
        reference_point: Vec3,
        regions: Vec<Region>,
    ) -> Result<Self> {
        let t = SailTensors {
            j1,
            j2,
            j3,
            k2,
            k3,
            l,
            reference_point,
            bounds: RegionBounds::of(&regions),
            regions,
        };
        t.check_finite()?;
        Ok(t)
    }

    /// Tensors computed elsewhere, about `reference_point`, with no regions (so no validity
    /// domain is known: evaluate them with the unchecked policy), held to the identities of a
    /// real surface ([`SailTensors::check_invariants`]).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the array that is not finite or breaks an
    /// identity, or `reference_point`.
    pub fn from_arrays(
        j1: Vec3,
        j2: Mat3,
        j3: Tensor3,
        k2: Mat3,
        k3: Tensor3,
        l: Mat3,
        reference_point: Vec3,
    ) -> Result<Self> {
        for (name, entries) in [
            ("j1", j1.as_slice().to_vec()),
            ("j2", j2.as_slice().to_vec()),
            ("j3", j3.to_flat().to_vec()),
            ("k2", k2.as_slice().to_vec()),
            ("k3", k3.to_flat().to_vec()),
            ("l", l.as_slice().to_vec()),
            ("reference_point", reference_point.as_slice().to_vec()),
        ] {
            if let Some(bad) = entries.iter().find(|v| !v.is_finite()) {
                return Err(SailError::invalid(name, "finite entries", bad));
            }
        }
        let t = SailTensors::from_parts(j1, j2, j3, k2, k3, l, reference_point, Vec::new())?;
        t.check_invariants()?;
        Ok(t)
    }

    fn check_finite(&self) -> Result<()> {
        let all = self
            .j1
            .iter()
            .chain(self.j2.iter())
            .chain(self.k2.iter())
            .chain(self.l.iter())
            .chain(self.reference_point.iter())
            .chain(self.j3.to_flat().iter())
            .chain(self.k3.to_flat().iter())
            .all(|v| v.is_finite());
        if all {
            Ok(())
        } else {
            Err(SailError::invalid(
                "tensors",
                "finite entries",
                "a NaN or infinite entry",
            ))
        }
    }

    /// Tensors of a set of flat facets, exact for each facet (n̂ is constant on a flat facet and
    /// ϱ enters linearly, so the centroid carries the moment integrals), about the origin.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if the facet arrays differ in length, are empty, or hold
    /// a non-unit normal, a non-positive area or a non-finite value.
    pub fn from_facets(facets: FacetSet) -> Result<Self> {
        facets.check("facets", 1e-9)?;
        let t = SailTensors::accumulate(
            facets
                .normals
                .iter()
                .zip(&facets.areas)
                .zip(&facets.centroids)
                .map(|((n, a), c)| (*n, *a, *c)),
        );
        Ok(t.with_regions(vec![Region::from_facets(facets)]))
    }

    /// Sums the integrands over weighted samples `(normal, weight, position)` about the origin,
    /// with no regions attached. Shared by facets and quadrature.
    pub(crate) fn accumulate(samples: impl Iterator<Item = (Vec3, f64, Vec3)>) -> Self {
        let mut j1 = Vec3::zeros();
        let mut j2 = Mat3::zeros();
        let mut j3 = Tensor3::zeros();
        let mut k2 = Mat3::zeros();
        let mut k3 = Tensor3::zeros();
        let mut l = Mat3::zeros();
        for (n, w, p) in samples {
            let m = p.cross(&n);
            j1 += w * n;
            j2 += w * n * n.transpose();
            j3.add_outer(w, &n, &n, &n);
            k2 += w * m * n.transpose();
            k3.add_outer(w, &m, &n, &n);
            l += w * n * p.transpose();
        }
        SailTensors {
            j1,
            j2,
            j3,
            k2,
            k3,
            l,
            reference_point: Vec3::zeros(),
            regions: Vec::new(),
            bounds: RegionBounds::of(&[]),
        }
    }

    /// Total surface area, m² (tr J2).
    pub fn area_m2(&self) -> f64 {
        self.j2.trace()
    }

    /// The regions (normal sets and facets) behind these tensors.
    pub fn regions(&self) -> &[Region] {
        &self.regions
    }

    /// Replaces the regions (for tensors assembled by hand or closed forms).
    pub fn with_regions(mut self, regions: Vec<Region>) -> Self {
        self.bounds = RegionBounds::of(&regions);
        self.regions = regions;
        self
    }

    /// A cone containing the normals of every region: where it proves r̂ lit, so is every
    /// facet (see [`NormalBound`]).
    pub fn normal_bound(&self) -> NormalBound {
        self.bounds.all
    }

    /// The bound of each region's normals, in the order of [`SailTensors::regions`].
    pub fn region_bounds(&self) -> &[NormalBound] {
        &self.bounds.each
    }

    /// `true` if every region keeps facets, so the exact facet sum is available.
    pub fn has_facets(&self) -> bool {
        !self.regions.is_empty() && self.regions.iter().all(|r| r.facets.is_some())
    }

    /// How many facets (or normal samples; a closed-form cone counts as one) are lit from
    /// behind for the Sun direction `r_hat`. Zero means the tensor model is exact (up to
    /// self-shadowing, which the model ignores).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `r_hat` is zero or not finite.
    pub fn back_lit_count(&self, r_hat: &Vec3) -> Result<usize> {
        let r = check::unit("r_hat", r_hat)?;
        Ok(self.back_lit_count_unit(&r))
    }

    /// [`SailTensors::back_lit_count`] for a unit `r`: the bounds first, the exact per-region
    /// count ([`crate::NormalSet::count_back_lit`]) only where they do not decide. A bound that
    /// passes proves that count 0, so the result is the exact count for every `r`.
    pub(crate) fn back_lit_count_unit(&self, r: &Vec3) -> usize {
        if self.bounds.all.proves_lit(r) {
            return 0;
        }
        self.regions
            .iter()
            .zip(&self.bounds.each)
            .map(|(g, b)| {
                if b.proves_lit(r) {
                    0
                } else {
                    g.normals.count_back_lit(r)
                }
            })
            .sum()
    }

    /// `true` when the tensor model is valid for `r_hat` (no back-lit facet). Tensors without
    /// any region (assembled by hand) are taken as valid.
    ///
    /// # Errors
    /// As [`SailTensors::back_lit_count`].
    pub fn is_lit(&self, r_hat: &Vec3) -> Result<bool> {
        Ok(self.back_lit_count(r_hat)? == 0)
    }

    /// The same tensors with K2, K3 and L taken about `point` (body frame) instead:
    /// K2' = K2 − R̃·J2, K3' = K3 − R̃·J3, L' = L − J1⊗R with R = point − reference_point
    /// (eqs 27–29; eq 27 prints R J1, i.e. R⊗J1, which is the transpose of the right term).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `point` is not finite.
    pub fn about(&self, point: &Vec3) -> Result<Self> {
        check::coordinates("point", point)?;
        let d = point - self.reference_point;
        let sd = skew(&d);
        Ok(SailTensors {
            k2: self.k2 - sd * self.j2,
            k3: self.k3 - self.j3.left_mul(&sd),
            l: self.l - self.j1 * d.transpose(),
            reference_point: *point,
            ..self.clone()
        })
    }

    /// The surface moved by `offset` (body frame), the reference point kept: K2, K3 and L
    /// change as for a reference point moved by −offset; regions move with the surface.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `offset` is not finite.
    pub fn translated(&self, offset: &Vec3) -> Result<Self> {
        check::coordinates("offset", offset)?;
        let mut t = self
            .about(&(self.reference_point - offset))
            .map_err(|e| e.renamed(|_| "offset".into()))?;
        t.reference_point = self.reference_point;
        // translation moves facets, not normals: the bounds (cloned by `about`) still hold
        t.regions = self.regions.iter().map(|r| r.translated(offset)).collect();
        Ok(t)
    }

    /// The tensors in a body frame rotated by the proper rotation `q` (new = q·old): J1 → qJ1,
    /// rank-2 tensors → q T qᵀ, rank-3 tensors rotate on every index; the reference point and
    /// regions rotate too.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] if `q` is not orthogonal with determinant +1 (to 1e-9).
    pub fn rotated(&self, q: &Mat3) -> Result<Self> {
        check::rotation("rotation", q)?;
        Ok(SailTensors {
            j1: q * self.j1,
            j2: q * self.j2 * q.transpose(),
            j3: self.j3.rotated(q),
            k2: q * self.k2 * q.transpose(),
            k3: self.k3.rotated(q),
            l: q * self.l * q.transpose(),
            reference_point: q * self.reference_point,
            regions: Vec::new(),
            bounds: RegionBounds::of(&[]),
        }
        .with_regions(self.regions.iter().map(|r| r.rotated(q)).collect()))
    }

    /// The tensors of the union of two surfaces (they must not overlap), about this one's
    /// reference point (`other` is moved to it first).
    ///
    /// # Errors
    /// Never for finite tensors; kept fallible for the reference-point move.
    pub fn combined(&self, other: &SailTensors) -> Result<Self> {
        let o = other.about(&self.reference_point)?;
        let mut regions = self.regions.clone();
        regions.extend(o.regions.iter().cloned());
        let mut each = self.bounds.each.clone();
        each.extend(o.bounds.each.iter().copied());
        let bounds = RegionBounds {
            all: NormalBound::merged(&each),
            each,
        };
        Ok(SailTensors {
            j1: self.j1 + o.j1,
            j2: self.j2 + o.j2,
            j3: self.j3 + o.j3,
            k2: self.k2 + o.k2,
            k3: self.k3 + o.k3,
            l: self.l + o.l,
            reference_point: self.reference_point,
            regions,
            bounds,
        })
    }
}
