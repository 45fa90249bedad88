//! numpy ⇄ nalgebra conversions. Everything the user passes goes through `numpy.asarray`, so
//! lists, tuples and integer arrays are accepted; shapes are checked and named in errors.

use crate::errors::invalid;
use numpy::ndarray::{Array1, Array2, Array3, ArrayD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use sail_core::{Mat3, Tensor3, Vec3};

/// `numpy.asarray(obj, dtype=float64)` as an owned n-d array, or an error naming `name`.
pub fn f64_array(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<ArrayD<f64>> {
    // fast paths: a float64 ndarray as it is, a Python float as a 0-d array
    if let Ok(arr) = obj.cast::<PyArrayDyn<f64>>() {
        return Ok(arr.readonly().as_array().to_owned());
    }
    if let Ok(x) = obj.cast::<pyo3::types::PyFloat>() {
        return Ok(ArrayD::from_elem(IxDyn(&[]), x.value()));
    }
    let py = obj.py();
    let np = py.import("numpy")?;
    let asarray = np.getattr("asarray")?;
    // numpy casts complex to float64 by dropping the imaginary part (with a warning only):
    // refuse complex input instead
    let raw = asarray
        .call1((obj,))
        .map_err(|e| invalid(name, "an array-like of numbers", e))?;
    let kind: String = raw.getattr("dtype")?.getattr("kind")?.extract()?;
    if kind == "c" {
        return Err(invalid(name, "real numbers", "complex numbers"));
    }
    let arr = asarray
        .call1((raw, "float64"))
        .map_err(|e| invalid(name, "an array-like of numbers", e))?;
    let arr = arr
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| invalid(name, "an array-like of numbers", "another type"))?;
    let ro = arr.readonly();
    Ok(ro.as_array().to_owned())
}

/// A (3,) or (N, 3) array of vectors: returns the vectors and whether the input was a single one.
pub fn vectors(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<Vec3>, bool)> {
    let a = f64_array(obj, name)?;
    match a.shape() {
        [3] => Ok((vec![Vec3::new(a[[0]], a[[1]], a[[2]])], true)),
        [_, 3] => Ok((
            a.outer_iter()
                .map(|r| Vec3::new(r[0], r[1], r[2]))
                .collect(),
            false,
        )),
        s => Err(invalid(
            name,
            "an array of shape (3,) or (N, 3)",
            format!("shape {s:?}"),
        )),
    }
}

/// A single 3-vector.
pub fn vector(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec3> {
    match vectors(obj, name)? {
        (v, true) => Ok(v[0]),
        _ => Err(invalid(name, "an array of shape (3,)", "an (N, 3) array")),
    }
}

/// A 3×3 matrix.
pub fn matrix(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Mat3> {
    let a = f64_array(obj, name)?;
    if a.shape() != [3, 3] {
        return Err(invalid(
            name,
            "an array of shape (3, 3)",
            format!("shape {:?}", a.shape()),
        ));
    }
    Ok(Mat3::from_fn(|i, j| a[[i, j]]))
}

/// A 3×3×3 tensor.
pub fn tensor3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Tensor3> {
    let a = f64_array(obj, name)?;
    if a.shape() != [3, 3, 3] {
        return Err(invalid(
            name,
            "an array of shape (3, 3, 3)",
            format!("shape {:?}", a.shape()),
        ));
    }
    let mut t = Tensor3::zeros();
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                t.data[i][j][k] = a[[i, j, k]];
            }
        }
    }
    Ok(t)
}

/// Vertex indices: an (M, 3) array of non-negative integers (integer or integral float dtype).
pub fn triangles(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[usize; 3]>> {
    let a = f64_array(obj, name)?;
    if a.ndim() != 2 || a.shape()[1] != 3 {
        return Err(invalid(
            name,
            "an integer array of shape (M, 3)",
            format!("shape {:?}", a.shape()),
        ));
    }
    a.outer_iter()
        .enumerate()
        .map(|(j, row)| {
            let mut t = [0usize; 3];
            for (k, v) in row.iter().enumerate() {
                if !(v.is_finite() && *v >= 0.0 && v.fract() == 0.0 && *v < 9.0e15) {
                    return Err(invalid(
                        &format!("{name}[{j}]"),
                        "non-negative integer vertex indices",
                        v,
                    ));
                }
                t[k] = *v as usize;
            }
            Ok(t)
        })
        .collect()
}

/// Integer labels (one per triangle).
pub fn labels(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<usize>> {
    let a = f64_array(obj, name)?;
    if a.ndim() != 1 {
        return Err(invalid(
            name,
            "a 1-d integer array",
            format!("shape {:?}", a.shape()),
        ));
    }
    a.iter()
        .enumerate()
        .map(|(j, v)| {
            if v.is_finite() && *v >= 0.0 && v.fract() == 0.0 && *v < 1.0e9 {
                Ok(*v as usize)
            } else {
                Err(invalid(
                    &format!("{name}[{j}]"),
                    "a non-negative integer",
                    v,
                ))
            }
        })
        .collect()
}

/// numpy (3,) from a vector.
pub fn vec_out<'py>(py: Python<'py>, v: &Vec3) -> Bound<'py, PyAny> {
    Array1::from_vec(vec![v.x, v.y, v.z])
        .into_pyarray(py)
        .into_any()
}

/// numpy (3, 3) from a matrix.
pub fn mat_out<'py>(py: Python<'py>, m: &Mat3) -> Bound<'py, PyAny> {
    Array2::from_shape_fn((3, 3), |(i, j)| m[(i, j)])
        .into_pyarray(py)
        .into_any()
}

/// numpy (3, 3, 3) from a rank-3 tensor, `out[i, j, k] = T_ijk`.
pub fn t3_out<'py>(py: Python<'py>, t: &Tensor3) -> Bound<'py, PyAny> {
    Array3::from_shape_fn((3, 3, 3), |(i, j, k)| t.data[i][j][k])
        .into_pyarray(py)
        .into_any()
}

/// numpy array of any shape from a flat row-major buffer.
pub fn array_out<'py>(
    py: Python<'py>,
    shape: &[usize],
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| invalid("output", "a consistent shape", e))?;
    Ok(a.into_pyarray(py).into_any())
}

/// The validity policy from its Python name.
pub fn validity(v: &str) -> PyResult<sail_core::Validity> {
    match v {
        "error" => Ok(sail_core::Validity::Error),
        "facet_sum" => Ok(sail_core::Validity::FacetSum),
        "unchecked" => Ok(sail_core::Validity::Unchecked),
        _ => Err(invalid(
            "validity",
            "\"error\", \"facet_sum\" or \"unchecked\"",
            v,
        )),
    }
}
