//! Batched calls, written once for every batched method of the binding.
//!
//! 1. Parse each row argument: [`vectors`] takes a (3,) or (N, 3) array, [`scalars`] a number
//!    or a length-N array (and [`scalars_any`] a number or an array of any shape).
//! 2. Broadcast them against each other with [`rows`]: N is the length of the first argument
//!    given per row, a single (3,) vector or number stands for every row, and an argument of
//!    another length is an `InvalidInputError` naming it and the expected length. When every
//!    argument was single, the outputs come back single: (3,) and numbers instead of (N, 3)
//!    and (N,).
//! 3. [`Rows::run`] evaluates a closure `row -> sail_core::Result<R>` on rows `0..N`. An
//!    `InvalidArgument` error of row `i` names the argument as `name[i]` (a single call keeps
//!    the plain name); the error reported is the one of the first failing row in index order.
//!    Batches of [`DETACH_ROWS`] rows or more run with the GIL released, and batches of
//!    [`PARALLEL_ROWS`] or more ([`PARALLEL_COSTLY_ROWS`] for rows marked [`Rows::costly`])
//!    run on rayon's global pool (its size follows `RAYON_NUM_THREADS`). Each row is
//!    computed by the same code whichever thread runs it and is stored at its row index, so
//!    parallel and serial results are bit-identical.
//! 4. A row is one value per output array ([`Cell`]: a number, a `Vec3`, `[f64; K]`, a bool, a
//!    count, a record) or a pair of them; each output array's values are written straight
//!    into the buffer that numpy then owns, and [`Out`] hands them over in the input's form.
//!
//! ```ignore
//! let r = batch::vectors(r_hat, "r_hat")?;
//! let d = batch::scalars(distance_m, "distance_m")?;
//! let out = batch::rows(&[&r, &d])?.run(py, |i| {
//!     sail.evaluate(&r.at(i), d.at(i), v).map(|x| (x.force, x.moment))
//! })?;
//! let (f, m) = out.split();
//! Ok((f.vectors(py), m.vectors(py)))
//! ```

use crate::errors::{invalid, row_error, to_py};
use numpy::ndarray::{ArrayD, ArrayViewD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat};
use rayon::prelude::*;
use sail_core::{SailError, Vec3};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Batches of at least this many rows are evaluated on rayon's global pool. Handing a batch
/// to the pool and back costs some 10-20 µs (more on a loaded machine): the cheapest rows (a
/// J2 acceleration, an exponential-atmosphere density, ~10-15 ns each with their share of
/// the conversions) gain from two threads only above about 2000 rows.
/// `benches/batch_speed.py --threshold` measures it.
pub const PARALLEL_ROWS: usize = 2048;

/// The same for rows of 0.1 µs or more ([`Rows::costly`]: a sail evaluation or its
/// partials, tensor-sail aerodynamics, NRLMSISE-00), which gain from two threads from a few
/// hundred rows on.
pub const PARALLEL_COSTLY_ROWS: usize = 512;

/// Batches of at least this many rows are evaluated with the GIL released, so that other
/// Python threads run meanwhile (releasing and taking back the GIL costs about 1 µs).
pub const DETACH_ROWS: usize = 256;

/// Rows per parallel task: large enough that scheduling (~0.1 µs a task) is negligible,
/// small enough that the threads stay busy until the end, also when one of them is held up
/// by other processes, and that a failure stops the rest of the batch early.
const CHUNK_ROWS: usize = 256;

/// An empty vector with room for `n` values, a large one on transparent huge pages.
fn buffer<T>(n: usize) -> Vec<T> {
    let v = Vec::with_capacity(n);
    #[cfg(target_os = "linux")]
    advise_huge_pages(v.as_ptr() as usize, n * std::mem::size_of::<T>());
    v
}

/// Marks a large buffer for transparent huge pages before it is first written, as numpy
/// does for its own arrays: on a virtual machine the first touch of a 4 KiB page costs about
/// 5 µs, some 30 ns per row of three numbers (more than many rows take to evaluate), and a
/// 2 MiB page costs as much for 512 times the memory.
#[cfg(target_os = "linux")]
fn advise_huge_pages(addr: usize, bytes: usize) {
    const FROM_BYTES: usize = 4 << 20;
    const PAGE: usize = 4096;
    if bytes < FROM_BYTES {
        return;
    }
    let start = addr.div_ceil(PAGE) * PAGE;
    let end = (addr + bytes) / PAGE * PAGE;
    // SAFETY: the range lies inside an allocation of the caller; the advice changes how the
    // kernel backs the pages, never their contents. A refusal (another page size, huge
    // pages disabled) only leaves the default.
    unsafe {
        libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
    }
}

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
            [n, 3] => {
                let mut v = buffer(*n);
                match a.as_slice() {
                    Some(s) => v.extend(s.chunks_exact(3).map(|r| Vec3::new(r[0], r[1], r[2]))),
                    None => v.extend(a.outer_iter().map(|r| Vec3::new(r[0], r[1], r[2]))),
                }
                (v, false)
            }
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

/// The numbers of `a` in row-major order.
fn copied(a: &ArrayViewD<'_, f64>) -> Vec<f64> {
    let mut v = buffer(a.len());
    match a.as_slice() {
        Some(s) => v.extend_from_slice(s),
        None => v.extend(a.iter().copied()),
    }
    v
}

/// A number or a 1-d array of numbers.
pub fn scalars(obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<Arg<f64>> {
    with_view(obj, name, |a| match a.ndim() {
        0 | 1 => Ok(Arg {
            name,
            values: copied(&a),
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
                values: copied(&a),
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
    parallel_from: usize,
}

/// Broadcasts the row arguments against each other (see the module documentation).
pub fn rows(args: &[&dyn Broadcast]) -> PyResult<Rows> {
    let Some(n) = args.iter().find_map(|a| a.len()) else {
        return Ok(Rows {
            n: 1,
            single: true,
            parallel_from: PARALLEL_ROWS,
        });
    };
    if let Some(a) = args.iter().find(|a| a.len().is_some_and(|l| l != n)) {
        return Err(a.mismatch(n));
    }
    Ok(Rows {
        n,
        single: false,
        parallel_from: PARALLEL_ROWS,
    })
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
    /// Marks the rows as costly (0.1 µs or more each): parallel from [`PARALLEL_COSTLY_ROWS`].
    pub fn costly(self) -> Self {
        Rows {
            parallel_from: PARALLEL_COSTLY_ROWS,
            ..self
        }
    }

    /// `f(i)` for every row `i`, stored in row order as numpy will hold it; the first failing
    /// row's error, its argument named `name[i]`.
    pub fn run<R, F>(self, py: Python<'_>, f: F) -> PyResult<Out<R::Store>>
    where
        R: Row,
        F: Fn(usize) -> sail_core::Result<R> + Sync,
    {
        let Rows {
            n,
            single,
            parallel_from,
        } = self;
        let go =
            || R::Store::collect(n, parallel_from, &f).map_err(|(i, e)| row_error(e, i, single));
        let store = if n >= DETACH_ROWS {
            py.detach(go)
        } else {
            go()
        }
        .map_err(to_py)?;
        Ok(Out { store, single })
    }
}

/// A value of one output array per row, and the form it is stored in: numbers, bools,
/// counts, `[f64; K]` rows (a `Vec3` is stored as `[f64; 3]`), or a record kept as it is.
pub trait Cell: Send {
    /// The stored form.
    type C: Copy + Send;
    /// This value in its stored form.
    fn cell(self) -> Self::C;
}

macro_rules! cells_as_they_are {
    ($($t:ty),*) => {
        $(impl Cell for $t {
            type C = $t;
            #[inline]
            fn cell(self) -> $t {
                self
            }
        })*
    };
}
cells_as_they_are!(f64, bool, usize, sail_core::leo::msis::MsisOutput);

impl<const K: usize> Cell for [f64; K] {
    type C = [f64; K];
    #[inline]
    fn cell(self) -> [f64; K] {
        self
    }
}

impl Cell for Vec3 {
    type C = [f64; 3];
    #[inline]
    fn cell(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

/// What the closure of [`Rows::run`] returns for a row: a [`Cell`] (one output array) or a
/// pair of cells (two output arrays, each written in place: no intermediate copy).
pub trait Row: Send + Sized {
    /// The per-row results, one `Vec` per output array.
    type Store: Store<Self>;
}

impl<T: Cell> Row for T {
    type Store = Vec<T::C>;
}

impl<A: Cell, B: Cell> Row for (A, B) {
    type Store = (Vec<A::C>, Vec<B::C>);
}

/// The results of all rows, evaluated serially or in parallel.
pub trait Store<R>: Sized + Send {
    /// `f(i)` for `i` in `0..n`, in parallel from `parallel_from` rows on, or the first
    /// failing row and its error.
    fn collect<F>(n: usize, parallel_from: usize, f: &F) -> Result<Self, (usize, SailError)>
    where
        F: Fn(usize) -> sail_core::Result<R> + Sync;
}

impl<T: Cell> Store<T> for Vec<T::C> {
    fn collect<F>(n: usize, parallel_from: usize, f: &F) -> Result<Self, (usize, SailError)>
    where
        F: Fn(usize) -> sail_core::Result<T> + Sync,
    {
        if n < parallel_from {
            return (0..n)
                .map(|i| f(i).map(Cell::cell).map_err(|e| (i, e)))
                .collect();
        }
        let mut out = buffer(n);
        let slots = out.spare_capacity_mut()[..n].par_chunks_mut(CHUNK_ROWS);
        in_parallel(n, slots, f, |s, k, row: T| {
            s[k].write(row.cell());
        })?;
        // SAFETY: `in_parallel` returned Ok, so every row 0..n was written.
        unsafe { out.set_len(n) };
        Ok(out)
    }
}

impl<A: Cell, B: Cell> Store<(A, B)> for (Vec<A::C>, Vec<B::C>) {
    fn collect<F>(n: usize, parallel_from: usize, f: &F) -> Result<Self, (usize, SailError)>
    where
        F: Fn(usize) -> sail_core::Result<(A, B)> + Sync,
    {
        let (mut a, mut b) = (buffer(n), buffer(n));
        if n < parallel_from {
            for i in 0..n {
                let (x, y) = f(i).map_err(|e| (i, e))?;
                a.push(x.cell());
                b.push(y.cell());
            }
            return Ok((a, b));
        }
        let slots = a.spare_capacity_mut()[..n]
            .par_chunks_mut(CHUNK_ROWS)
            .zip(b.spare_capacity_mut()[..n].par_chunks_mut(CHUNK_ROWS));
        in_parallel(n, slots, f, |(sa, sb), k, (x, y): (A, B)| {
            sa[k].write(x.cell());
            sb[k].write(y.cell());
        })?;
        // SAFETY: `in_parallel` returned Ok, so every row 0..n was written to both.
        unsafe {
            a.set_len(n);
            b.set_len(n);
        }
        Ok((a, b))
    }
}

/// Rows `0..n` on rayon's global pool, `CHUNK_ROWS` rows to a task: `slots` yields each
/// chunk's output slots in order and `write(slots, k, row)` stores row `k` of the chunk. Ok
/// when every row was written; else the first failing row in index order and its error.
fn in_parallel<S, R, F>(
    n: usize,
    slots: impl IndexedParallelIterator<Item = S>,
    f: &F,
    write: impl Fn(&mut S, usize, R) + Sync,
) -> Result<(), (usize, SailError)>
where
    S: Send,
    F: Fn(usize) -> sail_core::Result<R> + Sync,
{
    // The lowest failing row seen so far: rows after it need not be computed.
    let first_failure = AtomicUsize::new(usize::MAX);
    // One chunk per rayon task at most: a thread that the OS sets aside holds back one chunk,
    // not a share of the batch.
    let chunks: Vec<Chunk> = slots
        .enumerate()
        .with_max_len(1)
        .map(|(c, mut s)| {
            let start = c * CHUNK_ROWS;
            for k in 0..CHUNK_ROWS.min(n - start) {
                let i = start + k;
                if i > first_failure.load(Ordering::Relaxed) {
                    return Chunk::Abandoned;
                }
                match f(i) {
                    Ok(row) => write(&mut s, k, row),
                    Err(e) => {
                        first_failure.fetch_min(i, Ordering::Relaxed);
                        return Chunk::Failed(i, e);
                    }
                }
            }
            Chunk::Done
        })
        .collect();
    // A chunk is abandoned only past a failing row, so every row before the lowest failing
    // row was computed: that row is the first failing one, as in a serial run. The rows
    // already written are `Copy` and need no drop.
    let failure = chunks
        .into_iter()
        .filter_map(|c| match c {
            Chunk::Failed(i, e) => Some((i, e)),
            Chunk::Done | Chunk::Abandoned => None,
        })
        .min_by_key(|(i, _)| *i);
    match failure {
        Some(fail) => Err(fail),
        None => Ok(()),
    }
}

/// The per-row results of a batch and the form they return in: single (every argument was)
/// or one entry per row.
pub struct Out<S> {
    store: S,
    single: bool,
}

impl<A, B> Out<(A, B)> {
    /// The two output arrays' results.
    pub fn split(self) -> (Out<A>, Out<B>) {
        let (a, b) = self.store;
        (
            Out {
                store: a,
                single: self.single,
            },
            Out {
                store: b,
                single: self.single,
            },
        )
    }
}

impl<const K: usize> Out<Vec<[f64; K]>> {
    /// An array of shape `shape` (single) or (N, *shape), from `K` numbers per row.
    pub fn arrays<'py>(self, py: Python<'py>, shape: &[usize]) -> Bound<'py, PyAny> {
        debug_assert_eq!(shape.iter().product::<usize>(), K);
        let mut dims = Vec::with_capacity(shape.len() + 1);
        if !self.single {
            dims.push(self.store.len());
        }
        dims.extend_from_slice(shape);
        let mut rows = self.store;
        if self.single {
            rows.truncate(1);
        }
        ArrayD::from_shape_vec(IxDyn(&dims), rows.into_flattened())
            .expect("K numbers per row")
            .into_pyarray(py)
            .into_any()
    }
}

impl Out<Vec<[f64; 3]>> {
    /// (3,) or (N, 3), from one vector per row.
    pub fn vectors<'py>(self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays(py, &[3])
    }
}

impl Out<Vec<f64>> {
    /// A float or an (N,) array.
    pub fn scalars<'py>(self, py: Python<'py>) -> Bound<'py, PyAny> {
        if self.single {
            return PyFloat::new(py, self.store[0]).into_any();
        }
        self.store.into_pyarray(py).into_any()
    }

    /// A float or an array of shape `shape` (the counterpart of [`scalars_any`]).
    pub fn scalars_shaped<'py>(self, py: Python<'py>, shape: &[usize]) -> Bound<'py, PyAny> {
        if self.single {
            return PyFloat::new(py, self.store[0]).into_any();
        }
        ArrayD::from_shape_vec(IxDyn(shape), self.store)
            .expect("one number per element")
            .into_pyarray(py)
            .into_any()
    }
}

impl Out<Vec<bool>> {
    /// A bool or an (N,) bool array.
    pub fn bools<'py>(self, py: Python<'py>) -> Bound<'py, PyAny> {
        if self.single {
            return PyBool::new(py, self.store[0]).to_owned().into_any();
        }
        self.store.into_pyarray(py).into_any()
    }
}

impl Out<Vec<usize>> {
    /// An int or an (N,) unsigned integer array.
    pub fn counts<'py>(self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        if self.single {
            return Ok(self.store[0].into_pyobject(py)?.into_any());
        }
        Ok(self.store.into_pyarray(py).into_any())
    }
}

impl<T> Out<Vec<T>> {
    /// A float or an (N,) array of one number of each row's record.
    pub fn scalars_of<'py>(&self, py: Python<'py>, f: impl Fn(&T) -> f64) -> Bound<'py, PyAny> {
        Out {
            store: self.store.iter().map(f).collect::<Vec<f64>>(),
            single: self.single,
        }
        .scalars(py)
    }

    /// (K,) or (N, K) from `K` numbers of each row's record.
    pub fn arrays_of<'py, const K: usize>(
        &self,
        py: Python<'py>,
        f: impl Fn(&T) -> [f64; K],
    ) -> Bound<'py, PyAny> {
        Out {
            store: self.store.iter().map(f).collect::<Vec<[f64; K]>>(),
            single: self.single,
        }
        .arrays(py, &[K])
    }
}
