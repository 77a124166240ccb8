//! Array evaluation through the core's slice API
//! ([`TractionModel::evaluate_slices`](tiretrac_core::TractionModel::evaluate_slices)), run without the GIL and, for large arrays,
//! split into chunks over a rayon thread pool.
//!
//! Every point is evaluated by the same core function whatever the chunking (the slice
//! API is bit-identical to `traction()` point by point), so the results do not depend
//! on the thread count; only the work is divided. Outputs are preallocated numpy arrays
//! whose buffers the chunks write in place.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use numpy::ndarray::ArrayViewD;
use pyo3::exceptions::{PyDeprecationWarning, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};
use rayon::prelude::*;
use tiretrac_core::batch::{BatchSummary, Column, Inputs, Isa, OnInvalid, Outputs, BLOCK};
use tiretrac_core::BatchError;

use crate::engine::Formulation;
use crate::error::IsaError;

/// The names of the instruction sets this CPU and build run, from the narrowest to the
/// widest ([`Isa::available`]).
fn available_names() -> Vec<&'static str> {
    Isa::available().map(Isa::name).collect()
}

/// The `isa=` keyword (or its deprecated name `kernel=`, which warns): `None` for the
/// default instruction set of this CPU ([`Isa::detected`]), or the name of an
/// available one ([`Isa::name`]).
///
/// # Errors
/// `TypeError` for anything but `None` or a string, or for both keywords given;
/// `IsaError` (a `ValueError`) naming an unknown instruction set or one this CPU or
/// build cannot run; the `DeprecationWarning` of `kernel=` when warnings are errors.
pub fn parse_isa(
    isa: Option<&Bound<'_, PyAny>>,
    kernel: Option<&Bound<'_, PyAny>>,
) -> PyResult<Isa> {
    let given = |ob: Option<&Bound<'_, PyAny>>| ob.is_some_and(|ob| !ob.is_none());
    let isa = match (isa, kernel) {
        (_, Some(k)) if given(kernel) => {
            if given(isa) {
                return Err(PyTypeError::new_err(
                    "give the instruction set as isa= only (kernel= is its deprecated name)",
                ));
            }
            PyErr::warn(
                k.py(),
                &k.py().get_type::<PyDeprecationWarning>(),
                c"kernel= is deprecated: the option is named isa= (the instruction set)",
                1,
            )?;
            Some(k)
        }
        (isa, _) => isa,
    };
    let Some(ob) = isa.filter(|ob| !ob.is_none()) else {
        return Ok(Isa::detected());
    };
    let name = ob.cast::<PyString>().map_err(|_| {
        PyTypeError::new_err(format!(
            "isa must be None (the detected instruction set) or an instruction set's name \
             (str), not {}",
            ob.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let name = name.to_cow()?;
    let available = available_names().join(", ");
    match Isa::from_name(&name) {
        Some(isa) if isa.is_available() => Ok(isa),
        Some(_) => Err(IsaError::named(
            ob.py(),
            &name,
            format!(
                "instruction set '{name}' is not available on this CPU or build; it runs \
                 {available} (tiretrac.ISAS)"
            ),
        )),
        None => {
            let all: Vec<&str> = Isa::ALL.iter().map(|i| i.name()).collect();
            Err(IsaError::named(
                ob.py(),
                &name,
                format!(
                    "unknown instruction set '{name}'; they are {}, of which this CPU runs \
                     {available} (tiretrac.ISAS)",
                    all.join(", ")
                ),
            ))
        }
    }
}

/// Add `ISAS` (the available instruction sets' names, narrowest first) and
/// `DEFAULT_ISA` (the detected one) to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ISAS", PyTuple::new(py, available_names())?)?;
    m.add("DEFAULT_ISA", Isa::detected().name())?;
    Ok(())
}

/// Arrays smaller than this run on the calling thread only. Measured on the 2-core
/// development machine (docs/performance.md): two threads gain nothing at 8192 points
/// (waking the pool and splitting cost about as much as the second half of the work,
/// ~0.15 ms of HSRI-NBS-I), lose at 16384 for HSRI-NBS-I and gain 1.2-1.4x from 32768.
pub const PARALLEL_MIN_POINTS: usize = 32_768;

/// Chunks per thread: the traction modes differ in cost (lock is cheaper than partial
/// sliding), so several chunks per thread let work stealing even out the threads.
/// Measured on the 1e6-point grid of `benches/python/bench.py` (one-thread time of each
/// chunk, `out=`): the chunks' costs differ by up to 1.29x (max / mean), which bounds
/// the two-thread speedup of in-order scheduling at 1.92-1.97x with 4 chunks per thread
/// and 1.98-2.00x with 16 (chunks of about 31000 points, far above rayon's per-task
/// cost of a few microseconds).
const CHUNKS_PER_THREAD: usize = 16;

/// How many threads an array evaluation may use (the `threads=` keyword).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Threads {
    /// `None`: rayon's global pool, one thread per core (or `RAYON_NUM_THREADS`).
    All,
    /// An explicit count (1 = the calling thread only).
    Count(usize),
}

impl Threads {
    /// Parse the `threads=` keyword: `None` or a positive int.
    ///
    /// # Errors
    /// `ValueError` for zero or a negative count.
    pub fn parse(threads: Option<i64>) -> PyResult<Self> {
        match threads {
            None => Ok(Threads::All),
            Some(n) if n >= 1 => Ok(Threads::Count(usize::try_from(n).unwrap_or(usize::MAX))),
            Some(n) => Err(PyValueError::new_err(format!(
                "threads must be None (all cores) or a positive int, not {n}"
            ))),
        }
    }
}

/// The pool for `threads`: `None` for the global pool. Pools of explicit sizes are built
/// once and kept (building one spawns its threads, far too slow to do per call).
fn pool(threads: usize) -> PyResult<Arc<rayon::ThreadPool>> {
    /// The pools built so far, with their sizes.
    type Pools = Vec<(usize, Arc<rayon::ThreadPool>)>;
    static POOLS: Mutex<Pools> = Mutex::new(Vec::new());
    let mut pools = POOLS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return Ok(Arc::clone(p));
    }
    let p = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("tiretrac-{i}"))
        .build()
        .map(Arc::new)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start {threads} threads: {e}")))?;
    pools.push((threads, Arc::clone(&p)));
    Ok(p)
}

/// Where the evaluation runs, resolved before the GIL is released.
pub enum Executor {
    /// The calling thread only.
    Serial,
    /// Rayon's global pool.
    Global,
    /// A pool of an explicit size.
    Pool(Arc<rayon::ThreadPool>),
}

impl Executor {
    /// The executor for `threads` and a batch of `n` points.
    ///
    /// # Errors
    /// `RuntimeError` when a thread pool cannot be started.
    pub fn new(threads: Threads, n: usize) -> PyResult<Self> {
        if n < PARALLEL_MIN_POINTS {
            return Ok(Executor::Serial);
        }
        match threads {
            Threads::Count(1) => Ok(Executor::Serial),
            Threads::All if rayon::current_num_threads() <= 1 => Ok(Executor::Serial),
            Threads::All => Ok(Executor::Global),
            Threads::Count(k) => Ok(Executor::Pool(pool(k)?)),
        }
    }
}

/// The elements of `view` in C order, copied row by row (along the last axis): the
/// element iterator of a dynamic-dimension view steps a heap-held multi-index per
/// element, about 45 ns, against a few for a row's one-dimensional loop. Measured: two
/// broadcast 1000 x 1000 inputs (`sx[:, None]`, `alpha[None, :]`) made HSRI-NBS-I's
/// evaluation take 143 ms against 54 ms for contiguous ones before.
fn c_order_copy(view: &ArrayViewD<'_, f64>) -> Vec<f64> {
    let mut out = Vec::with_capacity(view.len());
    if view.ndim() == 0 {
        out.extend(view.iter().copied());
        return out;
    }
    for row in view.rows() {
        match row.as_slice() {
            Some(s) => out.extend_from_slice(s),
            None => out.extend(row.iter().copied()),
        }
    }
    out
}

/// One input column: a broadcast scalar, a borrowed C-contiguous slice, or a C-order
/// copy of any other layout (strided, reversed, broadcast along some axes); each value
/// multiplied by `scale` as the core reads it (1 for an input given in its own unit,
/// `PI / 180` for degrees: the product `x * (PI / 180)` that `f64::to_radians` and
/// `numpy.deg2rad` compute).
pub struct ColumnData<'a> {
    values: Values<'a>,
    scale: f64,
}

/// Where the values of a [`ColumnData`] are.
enum Values<'a> {
    /// Every point has this value.
    Scalar(f64),
    /// The array's own buffer.
    Slice(&'a [f64]),
    /// A copy in C order.
    Owned(Vec<f64>),
}

impl<'a> ColumnData<'a> {
    /// The column of `view`, already broadcast to the evaluation shape, scaled by
    /// `scale`.
    pub fn new(view: &'a ArrayViewD<'a, f64>, scale: f64) -> Self {
        // Broadcast from a single element: stride 0 along every axis longer than 1.
        let constant = view
            .shape()
            .iter()
            .zip(view.strides())
            .all(|(&d, &s)| d <= 1 || s == 0);
        let values = match view.iter().next() {
            Some(&x) if constant => Values::Scalar(x),
            _ => match view.as_slice() {
                Some(slice) => Values::Slice(slice),
                None => Values::Owned(c_order_copy(view)),
            },
        };
        Self { values, scale }
    }

    /// The core's view of the column.
    pub fn column(&self) -> Column<'_> {
        let scale = self.scale;
        let slice = |values| {
            if scale == 1.0 {
                Column::Slice(values)
            } else {
                Column::Scaled { values, scale }
            }
        };
        match &self.values {
            Values::Scalar(x) if scale == 1.0 => Column::Scalar(*x),
            Values::Scalar(x) => Column::Scalar(x * scale),
            Values::Slice(s) => slice(s),
            Values::Owned(v) => slice(v),
        }
    }
}

/// One chunk through the core's slice API with the kernel `isa`:
/// [`TractionModel::evaluate_slices_with`](tiretrac_core::TractionModel::evaluate_slices_with)
/// (by default [`Isa::detected`]: AVX2/FMA where the CPU has it, else the widest it
/// has; every kernel's results are bit-identical to `evaluate()`).
#[inline]
fn slices(
    model: &Formulation,
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
    isa: Isa,
) -> Result<BatchSummary, BatchError> {
    tiretrac_core::TractionModel::evaluate_slices_with(model, inputs, out, on_invalid, isa)
}

/// The outputs of points `start..start + len` for consecutive parts of `size` points
/// (the last shorter) of a batch of `n` points: `(start, len, outputs)`.
///
/// # Errors
/// [`BatchError::LengthMismatch`] when a present output is shorter than `n`.
fn parts(
    out: Outputs<'_>,
    n: usize,
    size: usize,
) -> Result<Vec<(usize, usize, Outputs<'_>)>, BatchError> {
    let size = size.max(1);
    let mut parts = Vec::with_capacity(n.div_ceil(size));
    let mut rest = out;
    let mut start = 0;
    while start < n {
        let len = size.min(n - start);
        let (head, tail) = rest.split_at(len).ok_or(BatchError::LengthMismatch {
            inputs: n,
            outputs: start + len,
        })?;
        parts.push((start, len, head));
        start += len;
        rest = tail;
    }
    Ok(parts)
}

/// Evaluate `inputs` into `out` with the kernel `isa` on `executor` (call without the
/// GIL).
///
/// # Errors
/// As [`TractionModel::evaluate_slices`](tiretrac_core::TractionModel::evaluate_slices) on the whole batch: under
/// [`OnInvalid::Stop`] the first invalid point (lowest index) and its error.
pub fn evaluate(
    model: &Formulation,
    inputs: &Inputs<'_>,
    mut out: Outputs<'_>,
    on_invalid: OnInvalid,
    isa: Isa,
    executor: &Executor,
) -> Result<BatchSummary, BatchError> {
    let threads = rayon::current_num_threads;
    match executor {
        Executor::Serial => slices(model, inputs, &mut out, on_invalid, isa),
        Executor::Global => parallel(model, inputs, out, on_invalid, isa, threads()),
        Executor::Pool(p) => p.install(|| parallel(model, inputs, out, on_invalid, isa, threads())),
    }
}

/// Chunks of the batch over the current rayon pool of `threads` threads.
fn parallel(
    model: &Formulation,
    inputs: &Inputs<'_>,
    out: Outputs<'_>,
    on_invalid: OnInvalid,
    isa: Isa,
    threads: usize,
) -> Result<BatchSummary, BatchError> {
    let n = tiretrac_core::batch::check_lengths(inputs, &out)?;
    let chunk = n
        .div_ceil(threads.max(1) * CHUNKS_PER_THREAD)
        .next_multiple_of(BLOCK);
    // Under `Stop`, the lowest failing index seen so far: chunks that start after it
    // have nothing to contribute (the batch fails at that point) and are skipped.
    let first_error = AtomicUsize::new(usize::MAX);
    let results: Vec<Result<BatchSummary, BatchError>> = parts(out, n, chunk)?
        .into_par_iter()
        .map(|(start, len, mut part)| {
            if start > first_error.load(Ordering::Relaxed) {
                return Ok(BatchSummary::default());
            }
            let sub = inputs
                .range(start..start + len)
                .ok_or(BatchError::LengthMismatch {
                    inputs: n,
                    outputs: start + len,
                })?;
            slices(model, &sub, &mut part, on_invalid, isa)
                .map(|s| s.offset(start))
                .map_err(|e| {
                    let e = e.offset(start);
                    if let Some(i) = e.index() {
                        first_error.fetch_min(i, Ordering::Relaxed);
                    }
                    e
                })
        })
        .collect();
    // In chunk order: the first error met is the batch's first invalid point.
    let mut summary = BatchSummary::default();
    for r in results {
        summary = summary.merge(r?);
    }
    Ok(summary)
}
