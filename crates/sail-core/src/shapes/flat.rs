//! Flat plates: exact tensors from one facet.

use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use crate::surface::FacetSet;
use crate::tensors::SailTensors;

/// A flat `width_m × height_m` rectangle in the plane z = centre.z, sides along x and y,
/// normal +z (Sun on +z), tensors about the origin. Exact: one facet at the centroid.
///
/// # Errors
/// [`SailError::InvalidArgument`] for a non-positive or non-finite side or a non-finite centre.
pub fn flat_rectangle(width_m: f64, height_m: f64, centre: Vec3) -> Result<SailTensors> {
    check::length("width_m", width_m)?;
    check::length("height_m", height_m)?;
    check::finite_vec("centre", &centre)?;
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
/// [`SailError::InvalidArgument`] naming `area_m2` unless the square's side is in
/// [`check::LENGTH_RANGE_M`] (an area in [1e-12, 1e14] m²).
pub fn flat_plate(area_m2: f64) -> Result<SailTensors> {
    let (lo, hi) = check::LENGTH_RANGE_M;
    if !(area_m2.is_finite() && (lo * lo..=hi * hi).contains(&area_m2)) {
        return Err(SailError::invalid(
            "area_m2",
            format!(
                "a number in [{:e}, {:e}] m² (a square of side in [{lo:e}, {hi:e}] m)",
                lo * lo,
                hi * hi
            ),
            area_m2,
        ));
    }
    let side = area_m2.sqrt();
    flat_rectangle(side, side, Vec3::zeros())
}
