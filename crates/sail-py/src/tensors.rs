//! `SailTensors` and `CentresOfPressure`.

use crate::batch;
use crate::convert::{
    labels, mat_out, matrix, t3_out, tensor3, triangles, usize_in, vec_out, vector, vectors,
};
use crate::errors::{invalid, IntoPy};
use pyo3::prelude::*;
use sail_core as core;
use sail_core::Vec3;

/// Force tensors J1, J2, J3 and moment tensors K2, K3, L of a sail surface.
#[pyclass(
    module = "solarsail._native",
    name = "SailTensors",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct SailTensors {
    pub inner: core::SailTensors,
}

fn wrap(inner: core::SailTensors) -> SailTensors {
    SailTensors { inner }
}

/// A quadrature node count along one axis: the core's per-axis bound
/// ([`core::shapes::parametric::MAX_NODES_PER_AXIS`]); the product is checked by the core.
fn nodes(n: &Bound<'_, PyAny>, name: &str) -> PyResult<usize> {
    usize_in(n, name, 1, core::shapes::parametric::MAX_NODES_PER_AXIS)
}

/// The node counts of `parametric_tensors` (Python): each from 1 to the core's
/// [`MAX_NODES_PER_AXIS`](core::shapes::parametric::MAX_NODES_PER_AXIS), and their product at
/// most [`MAX_NODES`](core::shapes::parametric::MAX_NODES), as the core's quadratures take them.
///
/// # Errors
/// As [`crate::convert::int_in`] for each count (naming `nodes_u` or `nodes_v`); an
/// `InvalidInputError` naming `nodes_u, nodes_v` when their product is above the bound.
#[pyfunction]
pub fn quadrature_nodes(
    nodes_u: &Bound<'_, PyAny>,
    nodes_v: &Bound<'_, PyAny>,
) -> PyResult<(usize, usize)> {
    let q = core::shapes::Quadrature {
        nodes_u: nodes(nodes_u, "nodes_u")?,
        nodes_v: nodes(nodes_v, "nodes_v")?,
        edge_samples: 0,
    };
    core::shapes::parametric::check_quadrature(&q)
        .map_err(|e| crate::errors::python_names(e, &[("nodes_u * nodes_v", "nodes_u, nodes_v")]))
        .py()?;
    Ok((q.nodes_u, q.nodes_v))
}

fn mesh(vertices: &Bound<'_, PyAny>, tris: &Bound<'_, PyAny>) -> PyResult<core::TriangleMesh> {
    let (v, _) = vectors(vertices, "vertices")?;
    let t = triangles(tris, "triangles", v.len())?;
    core::TriangleMesh::new(v, t).py()
}

#[pymethods]
impl SailTensors {
    /// Tensors of a triangle mesh about the origin: vertices (N, 3) float, triangles (M, 3) int.
    #[staticmethod]
    fn from_mesh(vertices: &Bound<'_, PyAny>, triangles: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = mesh(vertices, triangles)?;
        Ok(wrap(m.tensors().py()?))
    }

    /// One SailTensors per optics group; groups (M,) int gives the group of each triangle.
    #[staticmethod]
    fn from_mesh_groups(
        vertices: &Bound<'_, PyAny>,
        triangles: &Bound<'_, PyAny>,
        groups: &Bound<'_, PyAny>,
    ) -> PyResult<Vec<Self>> {
        let m = mesh(vertices, triangles)?;
        let g = labels(groups, "groups", m.triangles().len())?;
        Ok(m.tensors_by_group(&g).py()?.into_iter().map(wrap).collect())
    }

    /// Tensors of a Wavefront OBJ mesh file.
    #[staticmethod]
    fn from_obj(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(wrap(
            core::TriangleMesh::from_obj(path).py()?.tensors().py()?,
        ))
    }

    /// Tensors of an STL mesh file (ASCII or binary).
    #[staticmethod]
    fn from_stl(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(wrap(
            core::TriangleMesh::from_stl(path).py()?.tensors().py()?,
        ))
    }

    /// Tensors of weighted surface samples about the origin: unit normals (N, 3), areas (N,)
    /// and positions (N, 3). exact=True for flat facets (the facet-sum fallback is then exact),
    /// False for quadrature nodes of a curved surface.
    #[staticmethod]
    #[pyo3(signature = (normals, areas, centroids, exact = true))]
    fn from_facets(
        normals: &Bound<'_, PyAny>,
        areas: &Bound<'_, PyAny>,
        centroids: &Bound<'_, PyAny>,
        exact: bool,
    ) -> PyResult<Self> {
        let (n, _) = vectors(normals, "normals")?;
        let a = crate::convert::f64_array(areas, "areas")?;
        if a.ndim() != 1 {
            return Err(invalid(
                "areas",
                "a 1-d array",
                format!("shape {:?}", a.shape()),
            ));
        }
        let (c, _) = vectors(centroids, "centroids")?;
        let f = core::FacetSet {
            normals: n,
            areas: a.iter().copied().collect(),
            centroids: c,
            exact,
        };
        // the core names the set `facets` and its arrays `facets.normals[i]`, …: the Python
        // arguments are the arrays themselves
        Ok(wrap(
            core::SailTensors::from_facets(f)
                .map_err(|e| {
                    e.renamed(|n| match n.strip_prefix("facets.") {
                        Some(rest) => rest.to_string(),
                        None if n == "facets" => "normals, areas, centroids".to_string(),
                        None => n,
                    })
                })
                .py()?,
        ))
    }

    /// Tensors assembled from arrays (no facet or normal data: the validity check passes).
    #[staticmethod]
    #[pyo3(signature = (j1, j2, j3, k2, k3, l, reference_point = None))]
    #[allow(clippy::too_many_arguments)]
    fn from_arrays(
        j1: &Bound<'_, PyAny>,
        j2: &Bound<'_, PyAny>,
        j3: &Bound<'_, PyAny>,
        k2: &Bound<'_, PyAny>,
        k3: &Bound<'_, PyAny>,
        l: &Bound<'_, PyAny>,
        reference_point: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let rp = reference_point
            .map(|p| vector(p, "reference_point"))
            .transpose()?
            .unwrap_or_else(Vec3::zeros);
        Ok(wrap(
            core::SailTensors::from_arrays(
                vector(j1, "j1")?,
                matrix(j2, "j2")?,
                tensor3(j3, "j3")?,
                matrix(k2, "k2")?,
                tensor3(k3, "k3")?,
                matrix(l, "l")?,
                rp,
            )
            .py()?,
        ))
    }

    /// A flat plate of area_m2 centred on the origin, normal +z.
    #[staticmethod]
    fn flat_plate(area_m2: f64) -> PyResult<Self> {
        Ok(wrap(core::shapes::flat_plate(area_m2).py()?))
    }

    /// A flat width_m x height_m rectangle centred at `centre`, normal +z, about the origin.
    #[staticmethod]
    #[pyo3(signature = (width_m, height_m, centre = None))]
    fn flat_rectangle(
        width_m: f64,
        height_m: f64,
        centre: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let c = centre
            .map(|p| vector(p, "centre"))
            .transpose()?
            .unwrap_or_else(Vec3::zeros);
        Ok(wrap(
            core::shapes::flat_rectangle(width_m, height_m, c).py()?,
        ))
    }

    /// The billowed circular sail (eq 124), closed forms (corrected eqs 125-134).
    #[staticmethod]
    fn circular_billowed(radius: f64, alpha_max: f64) -> PyResult<Self> {
        Ok(wrap(
            core::shapes::circular_billowed(radius, alpha_max).py()?,
        ))
    }

    /// The billowed circular sail by Gauss-Legendre quadrature in (r, theta).
    #[staticmethod]
    #[pyo3(
        signature = (radius, alpha_max, nodes_r = None, nodes_theta = None),
        text_signature = "(radius, alpha_max, nodes_r=48, nodes_theta=96)"
    )]
    fn circular_billowed_quadrature(
        radius: f64,
        alpha_max: f64,
        nodes_r: Option<&Bound<'_, PyAny>>,
        nodes_theta: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let q = core::shapes::Quadrature {
            nodes_u: nodes_r.map_or(Ok(48), |n| nodes(n, "nodes_r"))?,
            nodes_v: nodes_theta.map_or(Ok(96), |n| nodes(n, "nodes_theta"))?,
            edge_samples: 65,
        };
        Ok(wrap(
            core::shapes::circular_billowed_quadrature(radius, alpha_max, q)
                .map_err(|e| {
                    crate::errors::python_names(
                        e,
                        &[
                            ("nodes_u", "nodes_r"),
                            ("nodes_v", "nodes_theta"),
                            ("nodes_u * nodes_v", "nodes_r * nodes_theta"),
                        ],
                    )
                })
                .py()?,
        ))
    }

    /// The four-quadrant billowed square sail (side in m, billow as a fraction of the side).
    #[staticmethod]
    fn four_quadrant(side: f64, billow: f64) -> PyResult<Self> {
        Ok(wrap(core::shapes::four_quadrant(side, billow).py()?))
    }

    /// Its single quadrant on -x (eqs 135-144).
    #[staticmethod]
    fn quadrant(side: f64, billow: f64) -> PyResult<Self> {
        Ok(wrap(core::shapes::quadrant(side, billow).py()?))
    }

    /// J1, shape (3,), m^2.
    #[getter]
    fn j1<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.j1)
    }
    /// J2, shape (3, 3), m^2.
    #[getter]
    fn j2<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        mat_out(py, &self.inner.j2)
    }
    /// J3, shape (3, 3, 3), m^2; j3[i, j, k] = J3_ijk.
    #[getter]
    fn j3<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        t3_out(py, &self.inner.j3)
    }
    /// K2, shape (3, 3), m^3.
    #[getter]
    fn k2<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        mat_out(py, &self.inner.k2)
    }
    /// K3, shape (3, 3, 3), m^3; moment index first.
    #[getter]
    fn k3<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        t3_out(py, &self.inner.k3)
    }
    /// L, shape (3, 3), m^3; normal index first.
    #[getter]
    fn l<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        mat_out(py, &self.inner.l)
    }
    /// The point about which K2, K3 and L are taken, shape (3,), m.
    #[getter]
    fn reference_point<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.reference_point)
    }
    /// Total surface area, m^2 (trace of J2).
    #[getter]
    fn area_m2(&self) -> f64 {
        self.inner.area_m2()
    }
    /// True if facets are kept, so Sail(..., validity="facet_sum") can fall back to them.
    #[getter]
    fn has_facets(&self) -> bool {
        self.inner.has_facets()
    }

    /// The same tensors about another reference point (eqs 27-29, corrected).
    fn about(&self, point: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(wrap(self.inner.about(&vector(point, "point")?).py()?))
    }

    /// The surface moved by `offset`, reference point kept.
    fn translated(&self, offset: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(wrap(
            self.inner.translated(&vector(offset, "offset")?).py()?,
        ))
    }

    /// The tensors in a frame rotated by the proper rotation matrix (new = rotation @ old).
    fn rotated(&self, rotation: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(wrap(
            self.inner.rotated(&matrix(rotation, "rotation")?).py()?,
        ))
    }

    /// The union of two surfaces, about this one's reference point.
    fn combined(&self, other: &SailTensors) -> PyResult<Self> {
        Ok(wrap(self.inner.combined(&other.inner).py()?))
    }

    fn __add__(&self, other: &SailTensors) -> PyResult<Self> {
        self.combined(other)
    }

    /// Number of back-lit facets (or normal samples) for r_hat (3,) -> int, (N, 3) -> array.
    fn back_lit_count<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let r = batch::vectors(r_hat, "r_hat")?;
        let t = &self.inner;
        // a mesh's check visits every facet
        batch::rows(&[&r])?
            .costly()
            .run(py, |i| t.back_lit_count(&r.at(i)))?
            .counts(py)
    }

    /// True where the tensor model is valid (no back-lit facet) for r_hat (3,) or (N, 3).
    fn is_lit<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let r = batch::vectors(r_hat, "r_hat")?;
        let t = &self.inner;
        Ok(batch::rows(&[&r])?
            .costly()
            .run(py, |i| t.is_lit(&r.at(i)))?
            .bools(py))
    }

    /// The generalized centres of pressure R_L, R_K2, R_K3 (section II) with fit residuals.
    fn centres_of_pressure(&self) -> PyResult<CentresOfPressure> {
        Ok(CentresOfPressure {
            inner: self.inner.centres_of_pressure().py()?,
        })
    }

    /// The reduced-moment tensors (eq 33) from the centres of pressure (fitted if not given).
    #[pyo3(signature = (centres = None))]
    fn reduced(&self, centres: Option<&CentresOfPressure>) -> PyResult<Self> {
        let c = match centres {
            Some(c) => c.inner,
            None => self.inner.centres_of_pressure().py()?,
        };
        Ok(wrap(self.inner.reduced(&c)))
    }

    /// Slice J3[:, :, k] or K3[:, :, k] as the paper prints them ("J3_ij1" is k = 0).
    #[pyo3(signature = (name, k))]
    fn slice<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        k: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let k = usize_in(k, "k", 0, 2)?;
        let t = match name {
            "j3" => &self.inner.j3,
            "k3" => &self.inner.k3,
            _ => return Err(invalid("name", "\"j3\" or \"k3\"", name)),
        };
        Ok(mat_out(py, &t.slice_last(k)))
    }

    /// Pickle support: the core's JSON document of the tensors (with regions and facets).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds tensors from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(wrap(core::SailTensors::from_json(&text).py()?))
    }

    fn __repr__(&self) -> String {
        let t = &self.inner;
        format!(
            "SailTensors(area_m2={:.6}, j1={:?}, reference_point={:?}, has_facets={})",
            t.area_m2(),
            [t.j1.x, t.j1.y, t.j1.z],
            [
                t.reference_point.x,
                t.reference_point.y,
                t.reference_point.z
            ],
            t.has_facets()
        )
    }
}

/// Generalized centres of pressure (body coordinates, m) and the quality of each fit.
#[pyclass(
    module = "solarsail._native",
    name = "CentresOfPressure",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct CentresOfPressure {
    pub inner: core::CentresOfPressure,
}

#[pymethods]
impl CentresOfPressure {
    /// R_L of eq 35 (corrected): L ~ J1 (x) (R_L - R0).
    #[getter]
    fn r_l<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.r_l)
    }
    #[getter]
    fn residual_l(&self) -> f64 {
        self.inner.residual_l
    }
    /// R_L of the moment-exact fit L ~ J1 (x) (R - R0) + lambda I.
    #[getter]
    fn r_l_iso<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.r_l_iso)
    }
    #[getter]
    fn lambda_l(&self) -> f64 {
        self.inner.lambda_l
    }
    #[getter]
    fn residual_l_iso(&self) -> f64 {
        self.inner.residual_l_iso
    }
    #[getter]
    fn r_k2<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.r_k2)
    }
    #[getter]
    fn residual_k2(&self) -> f64 {
        self.inner.residual_k2
    }
    #[getter]
    fn rank_k2(&self) -> usize {
        self.inner.rank_k2
    }
    #[getter]
    fn r_k3<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.r_k3)
    }
    #[getter]
    fn residual_k3(&self) -> f64 {
        self.inner.residual_k3
    }
    #[getter]
    fn rank_k3(&self) -> usize {
        self.inner.rank_k3
    }

    /// Pickle support: the core's JSON document of the centres and their fits.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds the centres and their fits from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(CentresOfPressure {
            inner: core::CentresOfPressure::from_json(&text).py()?,
        })
    }
    fn __repr__(&self) -> String {
        let c = &self.inner;
        format!(
            "CentresOfPressure(r_l={:?}, r_l_iso={:?}, lambda_l={:.6e}, r_k2={:?}, r_k3={:?}, residuals=(l={:.2e}, l_iso={:.2e}, k2={:.2e}, k3={:.2e}))",
            [c.r_l.x, c.r_l.y, c.r_l.z],
            [c.r_l_iso.x, c.r_l_iso.y, c.r_l_iso.z],
            c.lambda_l,
            [c.r_k2.x, c.r_k2.y, c.r_k2.z],
            [c.r_k3.x, c.r_k3.y, c.r_k3.z],
            c.residual_l,
            c.residual_l_iso,
            c.residual_k2,
            c.residual_k3
        )
    }
}
