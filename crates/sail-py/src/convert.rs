//! numpy ⇄ nalgebra conversions. Everything the user passes goes through `numpy.asarray`, so
//! lists, tuples and integer arrays are accepted; shapes are checked and named in errors.

use crate::errors::invalid;
use numpy::ndarray::{Array2, Array3, ArrayD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyInt;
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

/// A list or tuple of three Python floats or ints (bools and numpy's float64 scalars among
/// them: subclasses), read without numpy: what `numpy.asarray(obj, dtype=float64)` gives for
/// it. `None` for anything else, or an int beyond the floats, which the numpy route then
/// handles (and names in its error) as before.
fn three_numbers(obj: &Bound<'_, PyAny>) -> Option<Vec3> {
    let number = |x: Bound<'_, PyAny>| -> Option<f64> {
        if let Ok(f) = x.cast::<pyo3::types::PyFloat>() {
            Some(f.value())
        } else if x.is_instance_of::<PyInt>() {
            x.extract::<f64>().ok()
        } else {
            None
        }
    };
    let [a, b, c] = if let Ok(l) = obj.cast::<pyo3::types::PyList>() {
        if l.len() != 3 {
            return None;
        }
        [
            l.get_item(0).ok()?,
            l.get_item(1).ok()?,
            l.get_item(2).ok()?,
        ]
    } else if let Ok(t) = obj.cast::<pyo3::types::PyTuple>() {
        if t.len() != 3 {
            return None;
        }
        [
            t.get_item(0).ok()?,
            t.get_item(1).ok()?,
            t.get_item(2).ok()?,
        ]
    } else {
        return None;
    };
    Some(Vec3::new(number(a)?, number(b)?, number(c)?))
}

/// A single 3-vector.
pub fn vector(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec3> {
    // fast paths: a float64 array of shape (3,), read in place; a list or tuple of three
    // numbers (numpy.asarray's two calls cost ~1.2 µs, against ~1.8 µs for a whole call of
    // `optimal_attitude` whose solve is remembered)
    if let Ok(arr) = obj.cast::<numpy::PyArray1<f64>>() {
        // SAFETY: the three numbers are copied at once, with the GIL held, and this crate
        // never writes into an array it was given (it takes no read-write borrow anywhere):
        // nothing can change them meanwhile. (The borrow checker's shared borrow cost ~0.9k
        // instructions, ~5 % of a call of `optimal_attitude` whose solve is remembered.)
        if let Ok(&[x, y, z]) = unsafe { arr.as_slice() } {
            return Ok(Vec3::new(x, y, z));
        }
    }
    if let Some(v) = three_numbers(obj) {
        return Ok(v);
    }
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

// ---------------------------------------------------------------------------------------------
// Integers: the one checked path of every integer argument
// ---------------------------------------------------------------------------------------------

/// How an out-of-range integer reads in a message: its value, or its size when it is too long
/// to print (Python refuses `str` of an int of more than 4300 digits).
fn int_text(int: &Bound<'_, PyAny>) -> String {
    let bits: u64 = int
        .call_method0("bit_length")
        .and_then(|b| b.extract())
        .unwrap_or(u64::MAX);
    if bits <= 256 {
        if let Ok(s) = int.str() {
            return s.to_string();
        }
    }
    let sign = match int.lt(0i64) {
        Ok(true) => "a negative ",
        _ => "an ",
    };
    format!("{sign}integer of {bits} bits")
}

/// The accepted range of an integer argument as the messages state it.
fn int_range(lo: i64, hi: i64) -> String {
    format!("an integer from {lo} to {hi}")
}

/// The integer argument `name` in `lo..=hi`: the one checked path every integer argument of the
/// binding takes.
///
/// Accepts what Python's `operator.index` accepts: `int` (a `bool` is an `int`, `True` is 1),
/// numpy integer scalars, 0-d numpy integer arrays and anything else with `__index__`. A numpy
/// bool is refused, as numpy refuses it as an index (`numpy.bool` has no `__index__`); so is a
/// float, even an integral one: an integer argument is a count or an index, not a measurement.
///
/// # Errors
/// `TypeError` naming `name` when `obj` is not an integer (a float, a string, `None`, ...);
/// [`InvalidInputError`](crate::errors::InvalidInputError) naming `name` and the range
/// `lo..=hi` when it is outside it, huge integers (beyond 64 bits) included.
pub fn int_in(obj: &Bound<'_, PyAny>, name: &str, lo: i64, hi: i64) -> PyResult<i64> {
    let py = obj.py();
    let int = if obj.is_instance_of::<PyInt>() {
        obj.clone()
    } else {
        // SAFETY: `obj` is a valid reference for the call; PyNumber_Index returns a new
        // reference or NULL with an exception set, which `from_owned_ptr_or_err` takes over.
        let got =
            unsafe { Bound::from_owned_ptr_or_err(py, pyo3::ffi::PyNumber_Index(obj.as_ptr())) };
        match got {
            Ok(i) => i,
            Err(e) if e.is_instance_of::<PyTypeError>(py) => {
                // numpy's scalar types are named as the builtins (numpy.bool is "bool")
                let t = obj.get_type();
                let name_of = |attr: &str| {
                    t.getattr(attr)
                        .and_then(|n| n.extract::<String>())
                        .unwrap_or_else(|_| "?".to_string())
                };
                let ty = match name_of("__module__").as_str() {
                    "builtins" => name_of("__qualname__"),
                    m => format!("{m}.{}", name_of("__qualname__")),
                };
                return Err(PyTypeError::new_err(format!(
                    "invalid `{name}`: expected {}, got a {ty}",
                    int_range(lo, hi)
                )));
            }
            Err(e) => return Err(e),
        }
    };
    match int.extract::<i64>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        Ok(v) => Err(invalid(name, &int_range(lo, hi), v)),
        Err(_) => Err(invalid(name, &int_range(lo, hi), int_text(&int))),
    }
}

/// [`int_in`] for a count or an index: `name` in `lo..=hi` as a `usize`.
///
/// # Errors
/// As [`int_in`].
pub fn usize_in(obj: &Bound<'_, PyAny>, name: &str, lo: usize, hi: usize) -> PyResult<usize> {
    let cap = |n: usize| i64::try_from(n).unwrap_or(i64::MAX);
    // in range, so non-negative and at most `hi`: the conversion back cannot fail
    int_in(obj, name, cap(lo), cap(hi)).map(|v| v as usize)
}

/// [`int_in`] as a `u32` in `lo..=hi`.
///
/// # Errors
/// As [`int_in`].
pub fn u32_in(obj: &Bound<'_, PyAny>, name: &str, lo: u32, hi: u32) -> PyResult<u32> {
    int_in(obj, name, i64::from(lo), i64::from(hi)).map(|v| v as u32)
}

/// [`int_in`] as an `i32` in `lo..=hi`.
///
/// # Errors
/// As [`int_in`].
pub fn i32_in(obj: &Bound<'_, PyAny>, name: &str, lo: i32, hi: i32) -> PyResult<i32> {
    int_in(obj, name, i64::from(lo), i64::from(hi)).map(|v| v as i32)
}

/// An integer array whose shape passes `shape_ok` (described as `shape`, e.g. "(M, 3)"), every
/// entry in `lo..=hi`, flattened row-major: the array form of [`int_in`], with the same range
/// message, naming the row (`name[j]`, the index along the first axis). Integer and bool dtypes
/// are read as integers; a float dtype is accepted when every entry is integral (as
/// `numpy.loadtxt` gives index tables) and a non-integral entry is refused like an
/// out-of-range one; complex arrays are refused.
///
/// # Errors
/// [`InvalidInputError`](crate::errors::InvalidInputError) naming `name` (not an array of
/// numbers, complex, the wrong shape) or `name[j]` (an entry of row `j` that is not an integer
/// in `lo..=hi`).
pub fn int_array_in(
    obj: &Bound<'_, PyAny>,
    name: &str,
    shape: &str,
    shape_ok: impl Fn(&[usize]) -> bool,
    lo: i64,
    hi: i64,
) -> PyResult<Vec<i64>> {
    let np = obj.py().import("numpy")?;
    let asarray = np.getattr("asarray")?;
    let expected = format!("an integer array of shape {shape}");
    let raw = asarray
        .call1((obj,))
        .map_err(|e| invalid(name, &expected, e))?;
    let dims: Vec<usize> = raw.getattr("shape")?.extract()?;
    if !shape_ok(&dims) {
        return Err(invalid(name, &expected, format!("shape {dims:?}")));
    }
    let row = dims.iter().skip(1).product::<usize>().max(1);
    let refuse = |j: usize, got: &dyn std::fmt::Display| {
        invalid(&format!("{name}[{}]", j / row), &int_range(lo, hi), got)
    };
    let kind: String = raw.getattr("dtype")?.getattr("kind")?.extract()?;
    let values: Vec<i64> = match kind.as_str() {
        "i" | "b" => {
            let a = asarray
                .call1((raw, "int64"))?
                .cast_into::<PyArrayDyn<i64>>()
                .map_err(|_| invalid(name, &expected, "another type"))?;
            let ro = a.readonly();
            let v = ro.as_array();
            v.iter().copied().collect()
        }
        "u" => {
            let a = asarray
                .call1((raw, "uint64"))?
                .cast_into::<PyArrayDyn<u64>>()
                .map_err(|_| invalid(name, &expected, "another type"))?;
            let ro = a.readonly();
            let mut out = Vec::with_capacity(ro.len()?);
            for (j, x) in ro.as_array().iter().enumerate() {
                out.push(i64::try_from(*x).map_err(|_| refuse(j, x))?);
            }
            out
        }
        "c" => return Err(invalid(name, &expected, "complex numbers")),
        _ => {
            let a = f64_array(&raw, name)?;
            let mut out = Vec::with_capacity(a.len());
            for (j, x) in a.iter().enumerate() {
                // integers are exact in f64 up to 2^53 only
                if !(x.is_finite() && x.fract() == 0.0 && x.abs() <= 9.007_199_254_740_992e15) {
                    return Err(refuse(j, x));
                }
                out.push(*x as i64);
            }
            out
        }
    };
    match values.iter().position(|v| !(lo..=hi).contains(v)) {
        None => Ok(values),
        Some(j) => Err(refuse(j, &values[j])),
    }
}

/// The largest index of `count` items (0 for none, so that the range stays well formed; the
/// core reports the missing items).
fn last_index(count: usize) -> i64 {
    i64::try_from(count.max(1) - 1).unwrap_or(i64::MAX)
}

/// Vertex indices: an (M, 3) integer array, each from 0 to `vertex_count - 1` (integral
/// floats accepted; see [`int_array_in`]).
///
/// # Errors
/// [`InvalidInputError`](crate::errors::InvalidInputError) naming `name` (not of shape
/// (M, 3)) or `name[j]` (triangle `j` holds an index outside the range).
pub fn triangles(
    obj: &Bound<'_, PyAny>,
    name: &str,
    vertex_count: usize,
) -> PyResult<Vec<[usize; 3]>> {
    let v = int_array_in(
        obj,
        name,
        "(M, 3)",
        |s| s.len() == 2 && s[1] == 3,
        0,
        last_index(vertex_count),
    )?;
    // in range, so non-negative
    Ok(v.chunks_exact(3)
        .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
        .collect())
}

/// Integer labels (a 1-d array), each from 0 to `count - 1` (see [`int_array_in`]).
///
/// # Errors
/// [`InvalidInputError`](crate::errors::InvalidInputError) naming `name` (not 1-d) or
/// `name[j]` (a label outside the range).
pub fn labels(obj: &Bound<'_, PyAny>, name: &str, count: usize) -> PyResult<Vec<usize>> {
    let v = int_array_in(obj, name, "(N,)", |s| s.len() == 1, 0, last_index(count))?;
    Ok(v.into_iter().map(|x| x as usize).collect())
}

/// numpy (3,) from a vector.
pub fn vec_out<'py>(py: Python<'py>, v: &Vec3) -> Bound<'py, PyAny> {
    numpy::PyArray1::from_slice(py, &[v.x, v.y, v.z]).into_any()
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
