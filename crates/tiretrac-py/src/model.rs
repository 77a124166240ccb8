//! `tiretrac.Model`: the one base class of every model class. It holds the core's
//! [`AnyModel`] and implements evaluation, contact-patch fields, `repr`, equality and
//! pickling once for all models; the model classes themselves (see [`crate::models`])
//! only construct it.

use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::basic::CompareOp;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyString, PyTuple};
use tiretrac_core::batch::{Inputs, OnInvalid, Outputs};
use tiretrac_core::{OperatingPoint, TractionModel};

use crate::engine::Formulation;

use crate::batch::{parse_isa, ColumnData, Executor, Threads};
use crate::error::CoreError;
use crate::inputs::{python_number, shape_str, ArrayInputs, Source};
use crate::results::{PyPatch, PyTraction, PyTractionArray};
use crate::tire::PyTireParams;

/// Number of points of the default ``xi`` grid of :meth:`Model.patch`.
const PATCH_POINTS: usize = 201;

/// The `on_invalid=` keyword: `"raise"` (the default, also when omitted) stops at the
/// first invalid point and raises `ValueError` naming its index; `"nan"` writes NaN
/// (mode code 255) there and goes on.
fn parse_on_invalid(on_invalid: Option<&Bound<'_, PyString>>) -> PyResult<OnInvalid> {
    let Some(s) = on_invalid else {
        return Ok(OnInvalid::Stop);
    };
    // String literals in Python code are interned: an identity test usually decides,
    // without decoding the string.
    let py = s.py();
    if s.is(pyo3::intern!(py, "raise")) {
        return Ok(OnInvalid::Stop);
    }
    if s.is(pyo3::intern!(py, "nan")) {
        return Ok(OnInvalid::Fill);
    }
    match &*s.to_cow()? {
        "raise" => Ok(OnInvalid::Stop),
        "nan" => Ok(OnInvalid::Fill),
        other => Err(PyValueError::new_err(format!(
            "on_invalid must be 'raise' or 'nan', not '{other}'"
        ))),
    }
}

/// A fresh zero-filled C-contiguous array of `shape`: `numpy.zeros`, called through
/// Python so that an impossible size raises `MemoryError` (rust-numpy's constructor
/// panics instead).
fn zeros<'py, T: numpy::Element>(
    py: Python<'py>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    static ZEROS: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let f = ZEROS.import(py, "numpy", "zeros")?;
    let shape = PyTuple::new(py, shape)?;
    Ok(f.call1((shape, numpy::dtype::<T>(py)))?
        .cast_into::<PyArrayDyn<T>>()?)
}

/// A fresh C-contiguous array of `shape` whose every element the caller overwrites:
/// `numpy.empty` (no zero fill: a zeroed 8 MB output costs a page-fault or `memset`
/// pass of its own, a quarter of the evaluation of HSRI-NBS-I; see
/// docs/performance.md). Called through Python because the Rust constructor of an
/// uninitialised array is `unsafe`, which the workspace forbids.
fn empty<'py, T: numpy::Element>(
    py: Python<'py>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    static EMPTY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let f = EMPTY.import(py, "numpy", "empty")?;
    let shape = PyTuple::new(py, shape)?;
    Ok(f.call1((shape, numpy::dtype::<T>(py)))?
        .cast_into::<PyArrayDyn<T>>()?)
}

/// The arrays an array evaluation can return, in the order of [`Wanted`]: float64
/// `fx`, `fy`, `mz`, `adhesion_limit`, `transition_limit`, then uint8 `mode`.
pub const OUTPUT_NAMES: [&str; 6] = [
    "fx",
    "fy",
    "mz",
    "adhesion_limit",
    "transition_limit",
    "mode",
];

/// Index of `mode` in [`OUTPUT_NAMES`] (the one uint8 output).
const MODE: usize = 5;

/// Which of [`OUTPUT_NAMES`] the caller asked for.
type Wanted = [bool; 6];

fn output_index(name: &str) -> PyResult<usize> {
    OUTPUT_NAMES.iter().position(|n| *n == name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown output '{name}'; the outputs are {}",
            OUTPUT_NAMES.join(", ")
        ))
    })
}

/// The `outputs=` keyword: `None` (every output), one name, or an iterable of names.
///
/// # Errors
/// `TypeError` for anything but names; `ValueError` for an unknown name or no name.
fn parse_outputs(outputs: Option<&Bound<'_, PyAny>>) -> PyResult<Wanted> {
    let Some(ob) = outputs.filter(|ob| !ob.is_none()) else {
        return Ok([true; 6]);
    };
    let mut wanted = [false; 6];
    if let Ok(name) = ob.cast::<PyString>() {
        wanted[output_index(&name.to_cow()?)?] = true;
        return Ok(wanted);
    }
    let not_names = || {
        PyTypeError::new_err(format!(
            "outputs must be None, an output name or a sequence of them (e.g. (\"fx\", \"fy\")), not {}",
            ob.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    };
    for item in ob.try_iter().map_err(|_| not_names())? {
        let item = item?;
        let name = item.cast::<PyString>().map_err(|_| not_names())?;
        wanted[output_index(&name.to_cow()?)?] = true;
    }
    if !wanted.contains(&true) {
        return Err(PyValueError::new_err(format!(
            "outputs names no output; give at least one of {}",
            OUTPUT_NAMES.join(", ")
        )));
    }
    Ok(wanted)
}

/// The `out=` keyword: a dict of output name -> array, each name one of `wanted`.
///
/// # Errors
/// `TypeError` when `out` is not a dict or a key not a string; `ValueError` for an
/// unknown name, a name not requested in `outputs`, or `mz` of a model without moment.
fn parse_out<'py>(
    out: Option<&Bound<'py, PyAny>>,
    wanted: &Wanted,
    model: &str,
    has_moment: bool,
) -> PyResult<[Option<Bound<'py, PyAny>>; 6]> {
    let mut given: [Option<Bound<'py, PyAny>>; 6] = Default::default();
    let Some(ob) = out.filter(|ob| !ob.is_none()) else {
        return Ok(given);
    };
    let dict = ob.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "out must be a dict of output name -> numpy array (e.g. {{\"fx\": fx, \"fy\": fy}}), not {}",
            ob.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })?;
    for (key, value) in dict.iter() {
        let name = key.cast::<PyString>().map_err(|_| {
            PyTypeError::new_err(format!(
                "out: keys must be output names (str), not {}",
                key.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        let name = name.to_cow()?;
        let k = output_index(&name)?;
        if !wanted[k] {
            return Err(PyValueError::new_err(format!(
                "out['{name}'] given, but '{name}' is not among the requested outputs"
            )));
        }
        if k == 2 && !has_moment {
            return Err(PyValueError::new_err(format!(
                "out['mz'] given, but {model} has no aligning moment (mz is None)"
            )));
        }
        given[k] = Some(value);
    }
    Ok(given)
}

/// `outputs=` and `out=` for one point: the names are checked (a :class:`Traction` has
/// every output); `out=` is refused.
///
/// # Errors
/// As [`parse_outputs`]; `TypeError` when `out` is given.
#[inline]
fn one_point(outputs: Option<&Bound<'_, PyAny>>, out: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
    if outputs.is_some() {
        parse_outputs(outputs)?;
    }
    match out {
        Some(ob) if !ob.is_none() => Err(PyTypeError::new_err(
            "out= is for array inputs; one point gives a Traction (pass arrays, e.g. numpy.atleast_1d(sx))",
        )),
        _ => Ok(()),
    }
}

/// A caller's `out=` array for output `name`, checked: a numpy array of dtype `T`, of
/// the evaluation's `shape`, C-contiguous, aligned and writeable.
///
/// # Errors
/// `TypeError` for a non-array or another dtype; `ValueError` for another shape, a
/// non-contiguous, misaligned or read-only array.
fn given_array<'py, T: numpy::Element>(
    name: &str,
    ob: &Bound<'py, PyAny>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let py = ob.py();
    let dtype = numpy::dtype::<T>(py).str()?.to_string();
    let Ok(untyped) = ob.cast::<PyUntypedArray>() else {
        return Err(PyTypeError::new_err(format!(
            "out['{name}'] must be a numpy array of dtype {dtype}, not {}",
            ob.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        )));
    };
    let array = ob.cast::<PyArrayDyn<T>>().map_err(|_| {
        PyTypeError::new_err(format!(
            "out['{name}'] must have dtype {dtype}, not {}",
            untyped
                .dtype()
                .str()
                .map(|s| s.to_string())
                .unwrap_or_default()
        ))
    })?;
    if array.shape() != shape {
        return Err(PyValueError::new_err(format!(
            "out['{name}'] has shape {}, the evaluation {}",
            shape_str(array.shape()),
            shape_str(shape)
        )));
    }
    if !array.is_c_contiguous() {
        return Err(PyValueError::new_err(format!(
            "out['{name}'] must be C-contiguous (numpy.ascontiguousarray, or a fresh numpy.empty)"
        )));
    }
    if !array.is_aligned() {
        return Err(PyValueError::new_err(format!(
            "out['{name}'] is not aligned"
        )));
    }
    Ok(array.clone())
}

/// A writable borrow of output `name` for the evaluation.
///
/// # Errors
/// `ValueError` for a read-only array or one that shares memory with an input or
/// another output.
fn write<'py, T: numpy::Element>(
    name: &str,
    array: &Bound<'py, PyArrayDyn<T>>,
) -> PyResult<numpy::PyReadwriteArrayDyn<'py, T>> {
    array.try_readwrite().map_err(|e| match e {
        numpy::BorrowError::NotWriteable => {
            PyValueError::new_err(format!("out['{name}'] is read-only"))
        }
        _ => PyValueError::new_err(format!(
            "out['{name}'] shares memory with an input or another output array"
        )),
    })
}

/// Base class of every traction model (not constructible itself: use a model class
/// such as :class:`HsriNbs1`, or ``MODELS[name](tire)``). Models are immutable and
/// safe to share between threads.
#[pyclass(name = "Model", module = "tiretrac", subclass, frozen)]
pub struct PyModel {
    model: Formulation,
    /// Constructor options beyond the tire (name, value), for `repr` and pickling.
    options: Vec<(&'static str, Py<PyAny>)>,
}

impl PyModel {
    /// The base part of a model object.
    pub fn new(model: impl Into<Formulation>, options: Vec<(&'static str, Py<PyAny>)>) -> Self {
        Self {
            model: model.into(),
            options,
        }
    }

    /// The core's model.
    pub fn core(&self) -> &Formulation {
        &self.model
    }

    /// The value of the constructor option `name`, if the model has one.
    pub fn option(&self, name: &str) -> Option<&Py<PyAny>> {
        self.options
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
    }

    /// One point, with the GIL held (cheap).
    fn point(&self, op: OperatingPoint, policy: OnInvalid) -> PyResult<PyTraction> {
        match self.model.evaluate(&op) {
            Ok(t) => Ok(PyTraction::from_core(&op, &t)),
            Err(e) if policy == OnInvalid::Stop => Err(CoreError::from(e).into()),
            Err(e) => Ok(PyTraction::invalid(
                &op,
                self.model.has_aligning_moment(),
                &e,
            )),
        }
    }
}

/// A keyword that has a default only so that ``alpha`` may be left out: `TypeError`
/// when it is missing.
#[inline(always)]
fn required<'a, 'py>(
    method: &str,
    name: &str,
    ob: Option<&'a Bound<'py, PyAny>>,
) -> PyResult<&'a Bound<'py, PyAny>> {
    ob.ok_or_else(|| {
        PyTypeError::new_err(format!(
            "{name} must be a real number or an array of real numbers, not None ({method}() takes sx, alpha or alpha_deg, fz and v)"
        ))
    })
}

/// Radians per degree: the factor of `f64::to_radians` and `numpy.deg2rad`.
const RAD_PER_DEG: f64 = core::f64::consts::PI / 180.0;

/// The slip angle from exactly one of ``alpha`` [rad] and ``alpha_deg`` [deg]: the
/// input's name, the object given, and the factor to radians (1 or [`RAD_PER_DEG`]).
///
/// # Errors
/// `TypeError` when both or neither are given.
#[inline(always)]
fn slip_angle<'a, 'py>(
    method: &str,
    alpha: Option<&'a Bound<'py, PyAny>>,
    alpha_deg: Option<&'a Bound<'py, PyAny>>,
) -> PyResult<(&'static str, &'a Bound<'py, PyAny>, f64)> {
    match (alpha, alpha_deg) {
        (Some(a), None) => Ok(("alpha", a, 1.0)),
        (None, Some(d)) => Ok(("alpha_deg", d, RAD_PER_DEG)),
        (Some(_), Some(_)) => Err(PyTypeError::new_err(format!(
            "{method}() takes the slip angle as alpha [rad] or alpha_deg [deg], not both"
        ))),
        (None, None) => Err(PyTypeError::new_err(format!(
            "{method}() missing the slip angle: alpha [rad] or alpha_deg [deg]"
        ))),
    }
}

/// `x` [unit] times `scale`, exactly as the core scales a column (no product for 1).
#[inline(always)]
fn scaled(x: f64, scale: f64) -> f64 {
    if scale == 1.0 {
        x
    } else {
        x * scale
    }
}

/// A scalar argument (a number, a numpy scalar or a 0-d array).
fn scalar_arg(name: &str, ob: &Bound<'_, PyAny>) -> PyResult<f64> {
    if let Some(x) = python_number(ob) {
        return Ok(x);
    }
    let input = ArrayInputs::new([(name, ob)])?;
    match input.point() {
        Some([x]) => Ok(x),
        None => Err(PyTypeError::new_err(format!(
            "{name} must be a real number (patch() takes one operating point), got an array of shape {}",
            shape_str(input.shape())
        ))),
    }
}

#[pymethods]
impl PyModel {
    /// Registry name, e.g. ``"hsri_nbs_1"`` (the key of :data:`MODELS`).
    #[getter]
    fn name(&self) -> &'static str {
        self.model.name()
    }

    /// The :class:`TireParams` the model was built with.
    #[getter]
    fn tire(&self) -> PyTireParams {
        (*self.model.tire()).into()
    }

    /// Whether the model defines an aligning moment (``mz`` is not ``None``).
    #[getter]
    fn has_aligning_moment(&self) -> bool {
        self.model.has_aligning_moment()
    }

    /// The carcass-translation part of this model's aligning moment for forces ``fx``,
    /// ``fy`` (eq. 23-26): ``fx fy (1/Kx - 1/Ky)`` for the HSRI-NBS-II/III springs,
    /// ``-fx fy / Ky`` for Sakai's rigid beam, 0 for a rigid carcass. ``mz`` is the
    /// integral of the patch's ``moment_density`` plus this term.
    fn carcass_moment(&self, fx: f64, fy: f64) -> f64 {
        self.model.carcass_moment(fx, fy)
    }

    /// Exact first derivatives of ``fx``, ``fy`` and ``mz`` (by forward-mode dual numbers in
    /// the core, no finite differences) with respect to ``sx``, ``alpha`` [rad], ``fz``,
    /// ``v`` and every tire parameter, at one operating point or broadcast arrays of them
    /// (as :meth:`evaluate`; ``alpha`` in radians), on all cores for large arrays (the
    /// GIL released; ``threads=`` as in :meth:`evaluate`).
    ///
    /// Returns a :class:`~tiretrac.derivatives.Derivatives`: the dict
    /// ``{output: {name: float64 array}}`` (outputs ``"fx"``, ``"fy"`` and ``"mz"``,
    /// absent for a model without aligning moment; names ``"sx"``, ``"alpha"``,
    /// ``"fz"``, ``"v"`` and, with ``wrt="all"``, the :class:`TireParams` keywords, e.g.
    /// ``"braking_stiffness"``; each array of the broadcast shape, 0-d for scalars),
    /// also as one array ``.array`` of shape ``(output, wrt, *shape)``, ``.to_xarray()``
    /// and ``.to_pandas()``. ``d["fy"]["alpha"]`` is ``dFy/dalpha`` [force/rad].
    /// ``wrt="inputs"`` differentiates by the four inputs only, at about a third of the
    /// cost. At a change of traction mode the derivative is one-sided, at wheel lock the
    /// left-hand one, with ``fz = 0`` the right-hand one in ``fz``
    /// (docs/derivations/09-derivatives.md). The domain is checked as by
    /// :meth:`evaluate`: the first invalid point raises :class:`DomainError`; the
    /// contact-patch engine raises ``TypeError``.
    #[pyo3(signature = (sx, alpha, fz, v, *, wrt = "all", threads = None))]
    #[allow(clippy::too_many_arguments)]
    fn derivatives<'py>(
        &self,
        py: Python<'py>,
        sx: &Bound<'py, PyAny>,
        alpha: &Bound<'py, PyAny>,
        fz: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        wrt: &str,
        threads: Option<i64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::derivatives::derivatives(
            &self.model,
            py,
            [("sx", sx), ("alpha", alpha), ("fz", fz), ("v", v)],
            crate::derivatives::Wrt::parse(wrt)?,
            crate::batch::Threads::parse(threads)?,
        )
    }

    /// Forces, moment, limits and mode at one operating point or an array of them.
    ///
    /// ``sx`` [-] longitudinal slip (``<= 1``; 1 = lock, < 0 driving), ``alpha`` [rad]
    /// slip angle (``|alpha| < pi/2``) or instead ``alpha_deg`` [deg], ``fz`` [force]
    /// load (``>= 0``), ``v`` [length/time] travel speed (``>= 0``), in the units of the
    /// tire.
    ///
    /// Four Python numbers (or numpy scalars) give a :class:`Traction`. Anything else
    /// numpy converts to float64 (arrays of any shape and layout, lists) gives a
    /// :class:`TractionArray` of the broadcast shape, computed in Rust without the GIL.
    /// Both keep the inputs (``r.sx``, ``r.alpha``, ...; ``alpha`` in radians also when
    /// ``alpha_deg`` was given).
    ///
    /// ``threads``: how many threads an array evaluation may use. ``None`` (default):
    /// all cores (rayon's global pool; the environment variable ``RAYON_NUM_THREADS``
    /// caps it); an int ``n >= 1``: at most ``n`` (1 = the calling thread only).
    /// Arrays of fewer than 32768 points always run on the calling thread. The results
    /// are bit-identical whatever the thread count. Ignored for one point.
    ///
    /// ``outputs``: the arrays to return, by name (``"fx"``, ``"fy"``, ``"mz"``,
    /// ``"adhesion_limit"``, ``"transition_limit"``, ``"mode"``; one name or a sequence,
    /// e.g. ``outputs=("fx", "fy")``); ``None`` (default): all. The others are not
    /// allocated and not stored, and are ``None`` in the :class:`TractionArray` (``mz`` is
    /// ``None`` anyway for a model without moment). The values returned are
    /// bit-identical to those of the full evaluation (the moment is computed only when
    /// ``mz`` is requested). Checked but ignored for one point (a :class:`Traction` has
    /// every output).
    ///
    /// ``out``: preallocated arrays to write into, a dict of output name -> numpy array
    /// (each name among ``outputs``), e.g. ``out={"fx": fx, "fy": fy}``: ``float64``
    /// (``uint8`` for ``mode``), of the broadcast shape, C-contiguous, writeable, sharing
    /// no memory with an input or another output. The result holds these very arrays;
    /// requested outputs not in ``out`` are allocated. A wrong type or dtype raises
    /// ``TypeError``, a wrong shape, layout, a read-only or overlapping array
    /// ``ValueError``; on an invalid point (``on_invalid="raise"``) the given arrays
    /// may be partly written. Not for one point (``TypeError``).
    ///
    /// ``isa``: the instruction set of an array evaluation's batch kernel, by name: one
    /// of :data:`ISAS` (``"scalar"``, ``"simd"``, ``"avx2"``, ``"avx512"``, those this
    /// CPU runs); ``None`` (default): :data:`DEFAULT_ISA`. Every instruction set gives
    /// bit-identical results and the same errors; the choice is for benchmarks and
    /// checks. An unknown or unavailable name raises :class:`IsaError` (a
    /// ``ValueError``), a non-string ``TypeError``. Checked but ignored for one point.
    /// ``kernel`` is its deprecated name (a ``DeprecationWarning``; removed in the next
    /// release).
    ///
    /// Invalid points raise :class:`DomainError` (a ``ValueError``) with the core's
    /// message, prefixed for arrays with the first offending flat (C-order) index
    /// (``"index 3: ..."``), and the attributes ``index``, ``reason``, ``model``. With
    /// ``on_invalid="nan"`` (or ``OnInvalid.NAN``) they give NaN (mode
    /// ``TractionMode.INVALID`` = 255) instead, and ``reasons=True`` adds the array
    /// ``reason`` of :class:`DomainReason` codes (0 where valid; written by the core in
    /// the same pass). ``bool``, string and
    /// masked inputs (with masked elements), ``None`` and inputs numpy cannot convert
    /// raise ``TypeError``, as does giving both or neither of ``alpha`` and
    /// ``alpha_deg``; shapes that do not broadcast raise ``ValueError``, as does
    /// ``threads`` < 1.
    #[pyo3(
        signature = (sx, alpha = None, fz = None, v = None, *, alpha_deg = None, on_invalid = None, threads = None, reasons = false, outputs = None, out = None, isa = None, kernel = None),
        text_signature = "(self, sx, alpha=None, fz=None, v=None, *, alpha_deg=None, on_invalid='raise', threads=None, reasons=False, outputs=None, out=None, isa=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        sx: &Bound<'py, PyAny>,
        alpha: Option<&Bound<'py, PyAny>>,
        fz: Option<&Bound<'py, PyAny>>,
        v: Option<&Bound<'py, PyAny>>,
        alpha_deg: Option<&Bound<'py, PyAny>>,
        on_invalid: Option<&Bound<'py, PyString>>,
        threads: Option<i64>,
        reasons: bool,
        outputs: Option<&Bound<'py, PyAny>>,
        out: Option<&Bound<'py, PyAny>>,
        isa: Option<&Bound<'py, PyAny>>,
        kernel: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let policy = parse_on_invalid(on_invalid)?;
        let threads = Threads::parse(threads)?;
        let isa = parse_isa(isa, kernel)?;
        let (fz, v) = (
            required("evaluate", "fz", fz)?,
            required("evaluate", "v", v)?,
        );
        let (alpha_name, alpha, alpha_scale) = slip_angle("evaluate", alpha, alpha_deg)?;
        // The inputs in the order of `OperatingPoint`: name, object, factor to the unit
        // of the core (applied as the core stages each block: no converted copy).
        let given = [
            ("sx", sx, 1.0),
            (alpha_name, alpha, alpha_scale),
            ("fz", fz, 1.0),
            ("v", v, 1.0),
        ];
        let scales = given.map(|(_, _, scale)| scale);
        let point = |x: [f64; 4]| {
            let [sx, alpha, fz, v] = core::array::from_fn(|k| scaled(x[k], scales[k]));
            OperatingPoint::new(sx, alpha, fz, v)
        };

        // Four Python numbers: no numpy at all (the hot path of scalar calls).
        if let [Some(sx), Some(alpha), Some(fz), Some(v)] =
            given.map(|(_, ob, _)| python_number(ob))
        {
            one_point(outputs, out)?;
            return Ok(Bound::new(py, self.point(point([sx, alpha, fz, v]), policy)?)?.into_any());
        }

        let inputs = ArrayInputs::new(given.map(|(name, ob, _)| (name, ob)))?;
        let any_array = given
            .iter()
            .any(|(_, ob, _)| ob.is_instance_of::<PyUntypedArray>());
        if let (false, Some(x)) = (any_array, inputs.point()) {
            // numpy scalars (e.g. numpy.float32): one point.
            one_point(outputs, out)?;
            return Ok(Bound::new(py, self.point(point(x), policy)?)?.into_any());
        }
        let shape = inputs.shape().to_vec();
        let executor = Executor::new(threads, shape.iter().product())?;
        let mut wanted = parse_outputs(outputs)?;
        let given = parse_out(
            out,
            &wanted,
            self.model.name(),
            self.model.has_aligning_moment(),
        )?;

        // The caller's `out=` arrays, else fresh uninitialised ones: every element is
        // written below (under `on_invalid="raise"` fresh arrays are dropped on error,
        // never returned half written; given ones may be partly written).
        wanted[2] &= self.model.has_aligning_moment();
        let mut floats: [Option<Bound<'py, PyArrayDyn<f64>>>; 5] = Default::default();
        for (k, slot) in floats.iter_mut().enumerate() {
            *slot = match (&given[k], wanted[k]) {
                (Some(ob), _) => Some(given_array::<f64>(OUTPUT_NAMES[k], ob, &shape)?),
                (None, true) => Some(empty::<f64>(py, &shape)?),
                (None, false) => None,
            };
        }
        let mode = match (&given[MODE], wanted[MODE]) {
            (Some(ob), _) => Some(given_array::<u8>("mode", ob, &shape)?),
            (None, true) => Some(empty::<u8>(py, &shape)?),
            (None, false) => None,
        };
        // The reason codes: 0 for a valid point (written for every point by the core).
        let reason = match reasons {
            true => Some(empty::<u8>(py, &shape)?),
            false => None,
        };
        {
            let mut float_w = Vec::with_capacity(5);
            for (k, a) in floats.iter().enumerate() {
                float_w.push(match a {
                    Some(a) => Some(write(OUTPUT_NAMES[k], a)?),
                    None => None,
                });
            }
            let mut mode_w = mode.as_ref().map(|a| write("mode", a)).transpose()?;
            let mut reason_w = reason.as_ref().map(|a| write("reason", a)).transpose()?;
            let mut slices: Vec<Option<&mut [f64]>> = Vec::with_capacity(5);
            for w in float_w.iter_mut() {
                slices.push(w.as_mut().map(|w| w.as_slice_mut()).transpose()?);
            }
            let [fx, fy, mz, adhesion_limit, transition_limit]: [Option<&mut [f64]>; 5] = slices
                .try_into()
                .map_err(|_| PyValueError::new_err("expected 5 float outputs"))?;
            let out = Outputs {
                fx,
                fy,
                mz,
                adhesion_limit,
                transition_limit,
                mode: mode_w.as_mut().map(|w| w.as_slice_mut()).transpose()?,
                reason: reason_w.as_mut().map(|w| w.as_slice_mut()).transpose()?,
            };
            let model = self.model.clone();
            inputs.with_views(|b| {
                py.detach(move || {
                    // Contiguous inputs are used in place, other layouts copied in C order;
                    // each scaled to the core's unit as the core reads it.
                    let [sx, alpha, fz, v] =
                        core::array::from_fn(|k| ColumnData::new(&b[k], scales[k]));
                    let columns = Inputs {
                        sx: sx.column(),
                        alpha: alpha.column(),
                        fz: fz.column(),
                        v: v.column(),
                    };
                    crate::batch::evaluate(&model, &columns, out, policy, isa, &executor)
                        .map(|_| ())
                        .map_err(crate::error::batch_error)
                })
            })??;
        }
        // The result keeps `alpha` in radians.
        let mut arrays = inputs.arrays().each_ref().map(|a| a.clone().into_any());
        for (a, &scale) in arrays.iter_mut().zip(&scales) {
            if scale != 1.0 {
                *a = a.call_method1(pyo3::intern!(py, "__mul__"), (scale,))?;
            }
        }
        let [a0, a1, a2, a3] = arrays.map(Bound::unbind);
        let [fx, fy, mz, adhesion_limit, transition_limit] = floats.map(|a| a.map(Bound::unbind));
        let result = PyTractionArray {
            inputs: [a0, a1, a2, a3],
            shape,
            reason: reason.map(Bound::unbind),
            convention: tiretrac_core::types::conventions::Convention::Report,
            fx,
            fy,
            mz,
            adhesion_limit,
            transition_limit,
            mode: mode.map(Bound::unbind),
        };
        Ok(Bound::new(py, result)?.into_any())
    }

    /// The contact-patch fields at one operating point (scalars ``sx``, ``alpha``,
    /// ``fz``, ``v`` as in :meth:`evaluate`) along the contact length: pressure, shear
    /// line loads ``qx``, ``qy``, tread displacements ``u``, ``v``, moment density and
    /// region at each ``xi`` [length] (any array shape; default
    /// ``numpy.linspace(0, L, 201)``). Computed in Rust without the GIL.
    ///
    /// Raises ``ValueError`` for an invalid operating point or a non-finite ``xi``
    /// (naming its flat index), ``TypeError`` for array operating inputs.
    #[pyo3(signature = (sx, alpha = None, fz = None, v = None, xi = None, *, alpha_deg = None))]
    #[allow(clippy::too_many_arguments)]
    fn patch<'py>(
        &self,
        py: Python<'py>,
        sx: &Bound<'py, PyAny>,
        alpha: Option<&Bound<'py, PyAny>>,
        fz: Option<&Bound<'py, PyAny>>,
        v: Option<&Bound<'py, PyAny>>,
        xi: Option<&Bound<'py, PyAny>>,
        alpha_deg: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<PyPatch> {
        let (fz, v) = (required("patch", "fz", fz)?, required("patch", "v", v)?);
        let (alpha_name, alpha, alpha_scale) = slip_angle("patch", alpha, alpha_deg)?;
        let op = OperatingPoint::new(
            scalar_arg("sx", sx)?,
            scaled(scalar_arg(alpha_name, alpha)?, alpha_scale),
            scalar_arg("fz", fz)?,
            scalar_arg("v", v)?,
        );
        let traction = self.model.evaluate(&op).map_err(CoreError::from)?;
        let l = self.model.tire().contact_length();

        let xi_in = match xi {
            Some(ob) if !ob.is_none() => ob.clone(),
            _ => {
                // numpy.linspace(0, L, n): i * (L / (n - 1)), last point exactly L.
                let step = l / (PATCH_POINTS - 1) as f64;
                let mut grid: Vec<f64> = (0..PATCH_POINTS).map(|i| i as f64 * step).collect();
                if let Some(last) = grid.last_mut() {
                    *last = l;
                }
                numpy::PyArray1::from_vec(py, grid).into_any()
            }
        };
        let xi_in = ArrayInputs::new([("xi", &xi_in)])?;
        let shape = xi_in.shape().to_vec();
        // Fallible allocation (numpy raises MemoryError); rust-numpy's `zeros` panics on
        // an impossible size.
        let fields = [
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
            zeros::<f64>(py, &shape)?,
        ];
        let region = zeros::<u8>(py, &shape)?;
        {
            let mut w = Vec::with_capacity(7);
            for a in &fields {
                w.push(a.try_readwrite()?);
            }
            let mut slices = Vec::with_capacity(7);
            for g in w.iter_mut() {
                slices.push(g.as_slice_mut()?);
            }
            let mut region_w = region.try_readwrite()?;
            let region_out = region_w.as_slice_mut()?;
            let model = self.model.clone();
            xi_in.with_views(|[view]| {
                py.detach(move || -> Result<(), CoreError> {
                    let mut it = Source::new(view);
                    for i in 0..region_out.len() {
                        let x = it.next().unwrap_or(f64::NAN);
                        let p = model.patch(&op, x).map_err(|e| CoreError::at(i, e))?;
                        let values = [p.xi, p.pressure, p.qx, p.qy, p.u, p.v, p.moment_density(l)];
                        for (slice, value) in slices.iter_mut().zip(values) {
                            slice[i] = value;
                        }
                        region_out[i] = p.region as u8;
                    }
                    Ok(())
                })
            })??;
        }
        let [xi, pressure, qx, qy, u, v, moment_density] = fields.map(Bound::unbind);
        Ok(PyPatch {
            xi,
            pressure,
            qx,
            qy,
            u,
            v,
            moment_density,
            region: region.unbind(),
            traction: Py::new(py, PyTraction::from_core(&op, &traction))?,
            contact_length: l,
        })
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let py = slf.py();
        let this = slf.get();
        let mut parts = vec![PyTireParams::from(*this.model.tire()).repr(py)?];
        for (name, value) in &this.options {
            parts.push(format!("{name}={}", value.bind(py).repr()?));
        }
        Ok(format!("{}({})", slf.get_type().name()?, parts.join(", ")))
    }

    fn __richcmp__(
        slf: &Bound<'_, Self>,
        other: &Bound<'_, PyAny>,
        op: CompareOp,
    ) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let Ok(other) = other.cast::<PyModel>() else {
            return Ok(py.NotImplemented());
        };
        let equal = slf.get_type().is(other.get_type()) && slf.get().model == other.get().model;
        let result = match op {
            CompareOp::Eq => equal,
            CompareOp::Ne => !equal,
            _ => return Ok(py.NotImplemented()),
        };
        Ok(result.into_pyobject(py)?.to_owned().into_any().unbind())
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        // Equal contact-patch models may differ in name (preset or built from pieces).
        match &self.model {
            Formulation::ContactPatch(_) => tiretrac_core::ContactPatchModel::NAME.hash(&mut h),
            Formulation::Closed(m) => m.name().hash(&mut h),
        }
        PyTireParams::from(*self.model.tire())
            .hash_value()
            .hash(&mut h);
        h.finish()
    }

    /// Pickle support: the constructor's arguments.
    fn __getnewargs_ex__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Bound<'py, PyDict>)> {
        let tire = Bound::new(py, PyTireParams::from(*self.model.tire()))?;
        let kwargs = PyDict::new(py);
        for (name, value) in &self.options {
            kwargs.set_item(*name, value)?;
        }
        Ok((PyTuple::new(py, [tire])?, kwargs))
    }
}
