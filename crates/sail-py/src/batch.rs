//! Batched calls, written once for every batched method of the binding.
//!
//! 1. Parse each row argument: [`vectors`] takes a (3,) or (N, 3) array, [`scalars`] a number
//!    or a length-N array (and [`scalars_any`] a number or an array of any shape).
//! 2. Broadcast them against each other with [`rows`]: N is the length of the first argument
//!    given per row, a single (3,) vector or number stands for every row, and an argument of
//!    another length is an `InvalidInputError` naming it and the expected length. When every
//!    argument was single, the outputs come back single: (3,) and numbers instead of (N, 3)
//!    and (N,).
//! 3. [`Rows::run`] evaluates a closure `row -> sail_core::Result<T>` on rows `0..N`. An
//!    `InvalidArgument` error of row `i` names the argument as `name[i]` (a single call keeps
//!    the plain name); the error reported is the one of the first failing row in index order.
//!    Batches of [`DETACH_ROWS`] rows or more run with the GIL released, and batches of
//!    [`PARALLEL_ROWS`] or more run on rayon's global pool (its size follows
//!    `RAYON_NUM_THREADS`). Each row is computed by the same code whichever thread runs it and
//!    results are stored at their row index, so parallel and serial results are bit-identical.
//! 4. [`Out`] turns the per-row results into numpy arrays of the input's form.
//!
//! ```ignore
//! let r = batch::vectors(r_hat, "r_hat")?;
//! let d = batch::scalars(distance_m, "distance_m")?;
//! let out = batch::rows(&[&r, &d])?.run(py, |i| sail.evaluate(&r.at(i), d.at(i), v))?;
//! Ok((out.vectors(py, |x| x.force), out.vectors(py, |x| x.moment)))
//! ```

use crate::errors::{invalid, row_error, to_py};
use numpy::ndarray::{Array1, Array2, ArrayD, ArrayViewD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat};
use rayon::prelude::*;
use sail_core::{SailError, Vec3};
use std::mem::MaybeUninit;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Batches of at least this many rows are evaluated on rayon's global pool. Below it the
/// cost of waking the pool is not repaid even for the cheapest rows (a J2 acceleration or
/// an exponential-atmosphere density, tens of ns each); `benches/batch_speed.py` measures it.
pub const PARALLEL_ROWS: usize = 1024;

/// Batches of at least this many rows are evaluated with the GIL released, so that other
/// Python threads run meanwhile (releasing and taking back the GIL costs about 1 µs).
pub const DETACH_ROWS: usize = 256;

/// Rows per parallel task: large enough that scheduling (~0.1 µs a task) is negligible,
/// small enough that both threads stay busy until the end and that a failure stops the rest
/// of the batch early.
const CHUNK_ROWS: usize = 256;

/// The form of an argument, for the message of a length mismatch.
#[derive(Clone, Copy)]
enum Form {
    Vectors,
    Scalars,
}

/// A row argument: one value per row, or one value standing for every row.
pub struct Arg<T> {
    name: &'static str,
    values: Vec<T>,
    single: bool,
    form: Form,
}

impl<T: Copy> Arg<T> {
    /// The value of row `i` (the single value for every row).
    #[inline]
    pub fn at(&self, i: usize) -> T {
        if self.single {
            self.values[0]
        } else {
            self.values[i]
        }
    }
}

/// An argument taking part in broadcasting (see [`rows`]).
pub trait Broadcast {
    /// The number of rows given, `None` for a single value.
    fn len(&self) -> Option<usize>;
    /// The error for a length other than `n`.
    fn mismatch(&self, n: usize) -> PyErr;
}

impl<T> Broadcast for Arg<T> {
    fn len(&self) -> Option<usize> {
        (!self.single).then_some(self.values.len())
    }

    fn mismatch(&self, n: usize) -> PyErr {
        let len = self.values.len();
        match self.form {
            Form::Vectors => invalid(
                self.name,
                &format!("shape (3,) or ({n}, 3) to match the other arguments"),
                format!("({len}, 3)"),
            ),
            Form::Scalars => invalid(
                self.name,
                &format!("a number or an array of length {n} to match the other arguments"),
                format!("length {len}"),
            ),
        }
    }
}

/// Runs `f` on a read-only view of `obj` as float64: a float64 ndarray is read in place, any
/// other array-like goes through `numpy.asarray` first.
fn with_view<R>(
    obj: &Bound<'_, PyAny>,
    name: &str,
    f: impl FnOnce(ArrayViewD<'_, f64>) -> PyResult<R>,
) -> PyResult<R> {
    if let Ok(arr) = obj.cast::<PyArrayDyn<f64>>() {
        let ro = arr.readonly();
        return f(ro.as_array());
    }
    if let Ok(x) = obj.cast::<PyFloat>() {
        return f(ArrayD::from_elem(IxDyn(&[]), x.value()).view());
    }
    let a = crate::convert::f64_array(obj, name)?;
    f(a.view())
}

/// A (3,) vector or an (N, 3) array of vectors.
pub fn vectors(obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<Arg<Vec3>> {
    with_view(obj, name, |a| {
        let (values, single) = match a.shape() {
            [3] => (vec![Vec3::new(a[[0]], a[[1]], a[[2]])], true),
            [_, 3] => match a.as_slice() {
                Some(s) => (
                    s.chunks_exact(3)
                        .map(|r| Vec3::new(r[0], r[1], r[2]))
                        .collect(),
                    false,
                ),
                None => (
                    a.outer_iter()
                        .map(|r| Vec3::new(r[0], r[1], r[2]))
                        .collect(),
                    false,
                ),
            },
            s => {
                return Err(invalid(
                    name,
                    "an array of shape (3,) or (N, 3)",
                    format!("shape {s:?}"),
                ))
            }
        };
        Ok(Arg {
            name,
            values,
            single,
            form: Form::Vectors,
        })
    })
}

/// A number or a 1-d array of numbers.
pub fn scalars(obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<Arg<f64>> {
    with_view(obj, name, |a| match a.ndim() {
        0 | 1 => Ok(Arg {
            name,
            values: a.iter().copied().collect(),
            single: a.ndim() == 0,
            form: Form::Scalars,
        }),
        _ => Err(invalid(
            name,
            "a number or a 1-d array",
            format!("shape {:?}", a.shape()),
        )),
    })
}

/// A number or an array of numbers of any shape, row-major, with that shape (rows are
/// counted in the flattened array).
pub fn scalars_any(obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<(Arg<f64>, Vec<usize>)> {
    with_view(obj, name, |a| {
        Ok((
            Arg {
                name,
                values: a.iter().copied().collect(),
                single: a.ndim() == 0,
                form: Form::Scalars,
            },
            a.shape().to_vec(),
        ))
    })
}

/// The rows of a batch: how many, and whether every argument was single.
#[derive(Clone, Copy, Debug)]
pub struct Rows {
    n: usize,
    single: bool,
}

/// Broadcasts the row arguments against each other (see the module documentation).
pub fn rows(args: &[&dyn Broadcast]) -> PyResult<Rows> {
    let Some(n) = args.iter().find_map(|a| a.len()) else {
        return Ok(Rows { n: 1, single: true });
    };
    if let Some(a) = args.iter().find(|a| a.len().is_some_and(|l| l != n)) {
        return Err(a.mismatch(n));
    }
    Ok(Rows { n, single: false })
}

/// The outcome of one parallel chunk.
enum Chunk {
    /// Every row was computed and stored.
    Done,
    /// Row `.0` failed; the rows after it were not computed.
    Failed(usize, SailError),
    /// An earlier row of another chunk had failed: the rest was not computed.
    Abandoned,
}

impl Rows {
    /// `f(i)` for every row `i`, in row order; the first failing row's error, its argument
    /// named `name[i]`.
    pub fn run<T, F>(self, py: Python<'_>, f: F) -> PyResult<Out<T>>
    where
        T: Copy + Send,
        F: Fn(usize) -> sail_core::Result<T> + Sync,
    {
        let Rows { n, single } = self;
        let go = || evaluate(n, &f).map_err(|(i, e)| row_error(e, i, single));
        let values = if n >= DETACH_ROWS {
            py.detach(go)
        } else {
            go()
        }
        .map_err(to_py)?;
        Ok(Out { values, single })
    }
}

/// `f(i)` for `i` in `0..n`, or the first failing row and its error.
fn evaluate<T, F>(n: usize, f: &F) -> Result<Vec<T>, (usize, SailError)>
where
    T: Copy + Send,
    F: Fn(usize) -> sail_core::Result<T> + Sync,
{
    if n < PARALLEL_ROWS {
        return (0..n).map(|i| f(i).map_err(|e| (i, e))).collect();
    }
    let mut out: Vec<T> = Vec::with_capacity(n);
    // The lowest failing row seen so far: rows after it need not be computed.
    let first_failure = AtomicUsize::new(usize::MAX);
    let chunks: Vec<Chunk> = out.spare_capacity_mut()[..n]
        .par_chunks_mut(CHUNK_ROWS)
        .enumerate()
        .map(|(c, slots): (usize, &mut [MaybeUninit<T>])| {
            let start = c * CHUNK_ROWS;
            for (k, slot) in slots.iter_mut().enumerate() {
                let i = start + k;
                if i > first_failure.load(Ordering::Relaxed) {
                    return Chunk::Abandoned;
                }
                match f(i) {
                    Ok(v) => {
                        slot.write(v);
                    }
                    Err(e) => {
                        first_failure.fetch_min(i, Ordering::Relaxed);
                        return Chunk::Failed(i, e);
                    }
                }
            }
            Chunk::Done
        })
        .collect();
    // Every row before the lowest failing row was computed (a chunk is abandoned only past a
    // failure), so that row is the first failing one, as in a serial run.
    let failure = chunks
        .into_iter()
        .filter_map(|c| match c {
            Chunk::Failed(i, e) => Some((i, e)),
            Chunk::Done | Chunk::Abandoned => None,
        })
        .min_by_key(|(i, _)| *i);
    if let Some(fail) = failure {
        // `T: Copy`: the rows already written need no drop.
        return Err(fail);
    }
    // SAFETY: no chunk failed or was abandoned (a chunk is abandoned only after a failure),
    // so every chunk wrote all its slots: the first `n` elements are initialised.
    unsafe { out.set_len(n) };
    Ok(out)
}

/// The per-row results of a batch and the form they return in.
pub struct Out<T> {
    values: Vec<T>,
    single: bool,
}

impl<T: Sync> Out<T> {
    /// `K` numbers per row, row-major, filled in parallel for large batches.
    fn flat<const K: usize>(&self, py: Python<'_>, f: impl Fn(&T) -> [f64; K] + Sync) -> Vec<f64> {
        let fill = |dst: &mut [f64], src: &[T]| {
            for (d, s) in dst.chunks_exact_mut(K).zip(src) {
                d.copy_from_slice(&f(s));
            }
        };
        let n = self.values.len();
        let mut data = vec![0.0; n * K];
        if n >= PARALLEL_ROWS {
            py.detach(|| {
                data.par_chunks_mut(K * CHUNK_ROWS)
                    .zip(self.values.par_chunks(CHUNK_ROWS))
                    .for_each(|(d, s)| fill(d, s));
            });
        } else {
            fill(&mut data, &self.values);
        }
        data
    }

    /// An array of shape `shape` (single) or (N, *shape) from `K` numbers per row.
    pub fn arrays<'py, const K: usize>(
        &self,
        py: Python<'py>,
        shape: &[usize],
        f: impl Fn(&T) -> [f64; K] + Sync,
    ) -> Bound<'py, PyAny> {
        debug_assert_eq!(shape.iter().product::<usize>(), K);
        let mut dims = Vec::with_capacity(shape.len() + 1);
        if !self.single {
            dims.push(self.values.len());
        }
        dims.extend_from_slice(shape);
        let data = self.flat(py, f);
        ArrayD::from_shape_vec(IxDyn(&dims), data)
            .expect("K numbers per row")
            .into_pyarray(py)
            .into_any()
    }

    /// (3,) or (N, 3) from one vector per row.
    pub fn vectors<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&T) -> Vec3 + Sync,
    ) -> Bound<'py, PyAny> {
        let data = self.flat(py, |t| {
            let v = f(t);
            [v.x, v.y, v.z]
        });
        if self.single {
            return Array1::from_vec(data).into_pyarray(py).into_any();
        }
        Array2::from_shape_vec((self.values.len(), 3), data)
            .expect("3 numbers per row")
            .into_pyarray(py)
            .into_any()
    }

    /// A float or an (N,) array from one number per row.
    pub fn scalars<'py>(&self, py: Python<'py>, f: impl Fn(&T) -> f64 + Sync) -> Bound<'py, PyAny> {
        if self.single {
            return PyFloat::new(py, f(&self.values[0])).into_any();
        }
        self.flat(py, |t| [f(t)]).into_pyarray(py).into_any()
    }

    /// A float or an array of shape `shape` from one number per row (the counterpart of
    /// [`scalars_any`]).
    pub fn scalars_shaped<'py>(
        &self,
        py: Python<'py>,
        shape: &[usize],
        f: impl Fn(&T) -> f64 + Sync,
    ) -> Bound<'py, PyAny> {
        if self.single {
            return PyFloat::new(py, f(&self.values[0])).into_any();
        }
        ArrayD::from_shape_vec(IxDyn(shape), self.flat(py, |t| [f(t)]))
            .expect("one number per element")
            .into_pyarray(py)
            .into_any()
    }

    /// A bool or an (N,) bool array.
    pub fn bools<'py>(&self, py: Python<'py>, f: impl Fn(&T) -> bool) -> Bound<'py, PyAny> {
        if self.single {
            return PyBool::new(py, f(&self.values[0])).to_owned().into_any();
        }
        let v: Vec<bool> = self.values.iter().map(f).collect();
        v.into_pyarray(py).into_any()
    }

    /// An int or an (N,) unsigned integer array.
    pub fn counts<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&T) -> usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        if self.single {
            return Ok(f(&self.values[0]).into_pyobject(py)?.into_any());
        }
        let v: Vec<usize> = self.values.iter().map(f).collect();
        Ok(v.into_pyarray(py).into_any())
    }
}
