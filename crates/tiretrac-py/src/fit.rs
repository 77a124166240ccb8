//! Fitting (`tiretrac-fit`) for the Python module `tiretrac.fitting`: import with unit
//! and sign conversion, load clusters, the report's procedures, and the fit itself
//! (run without the GIL). The Python module builds its data and result classes on
//! these functions; nothing here is public API of the package by itself.

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use tiretrac_core::types::range::{RangeLaws, LAW_COUNT};
use tiretrac_fit::procedures::{self, LinearPart, LinearPartOptions};
use tiretrac_fit::range::{evaluate_range, Held};
use tiretrac_fit::{
    compare::HeldOut, cross_validate, fit, fit_range, import, parse_param, Bound as ParamBound,
    Channel, Columns, Dataset, FitError, FitOptions, FitResult, Param, RangeFitOptions,
    RangeFitResult, RangeParam,
};

use crate::error::CoreError;
use crate::tire::PyTireParams;

/// The Python exception class (its own module: the name `FitError` is the crate's).
mod exception {
    use pyo3::exceptions::PyValueError;

    pyo3::create_exception!(
        tiretrac,
        FitError,
        PyValueError,
        "A fitting or import error (a ``ValueError``): unknown model, parameter, channel, unit \
     or convention; too little data; a constant channel without a given scale; an invalid \
     bound or option. ``str(error)`` is the message of the Rust crate ``tiretrac-fit``."
    );
}
use exception::FitError as PyFitError;

/// A `tiretrac-fit` error as a Python exception (core errors keep their own classes).
fn to_py(e: FitError) -> PyErr {
    match e {
        FitError::Core(core) => CoreError::from(core).into(),
        other => PyFitError::new_err(other.to_string()),
    }
}

fn array(a: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let arr: PyReadonlyArray1<'_, f64> = a.extract()?;
    Ok(arr.as_array().to_vec())
}

fn opt_array(d: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<Vec<f64>>> {
    match d.get_item(key)? {
        Some(v) if !v.is_none() => Ok(Some(array(&v)?)),
        _ => Ok(None),
    }
}

/// Columns from a dict of float64 arrays `sx, alpha, fz, v` and optional `fx, fy, mz,
/// weight, segment` (segment: non-negative integers as float64).
fn columns(d: &Bound<'_, PyDict>) -> PyResult<Columns> {
    let need = |k: &str| -> PyResult<Vec<f64>> {
        opt_array(d, k)?.ok_or_else(|| PyFitError::new_err(format!("the data have no {k} column")))
    };
    let segment = match opt_array(d, "segment")? {
        Some(s) => {
            let mut out = Vec::with_capacity(s.len());
            for v in s {
                if !(v.is_finite() && v >= 0.0 && v.fract() == 0.0) {
                    return Err(PyFitError::new_err(format!(
                        "segment ids must be non-negative integers, not {v}"
                    )));
                }
                // Checked above: a non-negative integer-valued float.
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                out.push(v as usize);
            }
            Some(out)
        }
        None => None,
    };
    Ok(Columns {
        sx: need("sx")?,
        alpha: need("alpha")?,
        fz: need("fz")?,
        v: need("v")?,
        channels: [
            opt_array(d, "fx")?,
            opt_array(d, "fy")?,
            opt_array(d, "mz")?,
        ],
        weight: opt_array(d, "weight")?,
        segment,
    })
}

fn columns_dict<'py>(py: Python<'py>, c: &Columns) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("sx", PyArray1::from_slice(py, &c.sx))?;
    d.set_item("alpha", PyArray1::from_slice(py, &c.alpha))?;
    d.set_item("fz", PyArray1::from_slice(py, &c.fz))?;
    d.set_item("v", PyArray1::from_slice(py, &c.v))?;
    for ch in Channel::ALL {
        if let Some(col) = &c.channels[ch.index()] {
            d.set_item(ch.name(), PyArray1::from_slice(py, col))?;
        }
    }
    if let Some(w) = &c.weight {
        d.set_item("weight", PyArray1::from_slice(py, w))?;
    }
    Ok(d)
}

fn dataset_dict<'py>(py: Python<'py>, data: &Dataset) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let ops = data.ops();
    d.set_item("sx", PyArray1::from_iter(py, ops.iter().map(|o| o.sx)))?;
    d.set_item(
        "alpha",
        PyArray1::from_iter(py, ops.iter().map(|o| o.alpha)),
    )?;
    d.set_item("fz", PyArray1::from_iter(py, ops.iter().map(|o| o.fz)))?;
    d.set_item("v", PyArray1::from_iter(py, ops.iter().map(|o| o.v)))?;
    for ch in Channel::ALL {
        if let Some(col) = data.channel(ch) {
            d.set_item(ch.name(), PyArray1::from_slice(py, col))?;
        }
    }
    d.set_item("weight", PyArray1::from_slice(py, data.weights()))?;
    d.set_item(
        "segment",
        PyArray1::from_iter(py, data.segments().iter().map(|s| *s as i64)),
    )?;
    d.set_item(
        "row",
        PyArray1::from_iter(py, data.rows().iter().map(|s| *s as i64)),
    )?;
    Ok(d)
}

/// Convert measured columns (dict of float64 arrays) from ``convention`` and the given
/// units to the report's frame in ``units`` (``"si"`` or ``"report"``) and validate
/// them: returns the kept columns (plus ``weight``, ``segment``, ``row``: the input row
/// of each kept row) and ``excluded``, a list of ``(row, reason)``.
#[pyfunction]
#[pyo3(signature = (columns_in, *, convention, slip_unit, angle_unit, speed_unit, force_unit, moment_unit, units))]
#[allow(clippy::too_many_arguments)]
pub fn fit_import<'py>(
    py: Python<'py>,
    columns_in: &Bound<'py, PyDict>,
    convention: &str,
    slip_unit: &str,
    angle_unit: &str,
    speed_unit: &str,
    force_unit: &str,
    moment_unit: &str,
    units: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let raw = columns(columns_in)?;
    let options = import_options(
        convention,
        slip_unit,
        angle_unit,
        speed_unit,
        force_unit,
        moment_unit,
        units,
    )?;
    let (data, excluded) = import::import(&raw, &options).map_err(to_py)?;
    let d = dataset_dict(py, &data)?;
    let ex = PyList::empty(py);
    for e in excluded {
        ex.append((e.row, e.reason))?;
    }
    d.set_item("excluded", ex)?;
    Ok(d)
}

fn import_options(
    convention: &str,
    slip_unit: &str,
    angle_unit: &str,
    speed_unit: &str,
    force_unit: &str,
    moment_unit: &str,
    units: &str,
) -> PyResult<import::ImportOptions> {
    Ok(import::ImportOptions {
        convention: import::convention(convention).map_err(to_py)?,
        slip: import::slip_unit(slip_unit).map_err(to_py)?,
        angle: import::angle_unit(angle_unit).map_err(to_py)?,
        speed: import::speed_unit(speed_unit).map_err(to_py)?,
        force: import::force_unit(force_unit).map_err(to_py)?,
        moment: import::moment_unit(moment_unit).map_err(to_py)?,
        target: import::UnitSystem::from_name(units).map_err(to_py)?,
    })
}

/// The inverse unit and sign conversion of :func:`fit_import` (no validation): report
/// frame columns in ``units`` back to ``convention`` and the given units.
#[pyfunction]
#[pyo3(signature = (columns_in, *, convention, slip_unit, angle_unit, speed_unit, force_unit, moment_unit, units))]
#[allow(clippy::too_many_arguments)]
pub fn fit_export<'py>(
    py: Python<'py>,
    columns_in: &Bound<'py, PyDict>,
    convention: &str,
    slip_unit: &str,
    angle_unit: &str,
    speed_unit: &str,
    force_unit: &str,
    moment_unit: &str,
    units: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let report = columns(columns_in)?;
    let options = import_options(
        convention,
        slip_unit,
        angle_unit,
        speed_unit,
        force_unit,
        moment_unit,
        units,
    )?;
    columns_dict(py, &import::from_report_columns(&report, &options))
}

/// Load clusters: ``(ids, centres)``, the cluster of each load (ordered by load) and the
/// centre of each cluster (``level_clusters`` with a minimum separation of
/// ``relative_gap`` times the largest load).
#[pyfunction]
pub fn fit_load_clusters<'py>(
    py: Python<'py>,
    fz: PyReadonlyArray1<'py, f64>,
    relative_gap: f64,
) -> PyResult<(Bound<'py, PyArray1<i64>>, Vec<f64>)> {
    let (ids, means) = tiretrac_fit::load_clusters(fz.as_slice()?, relative_gap);
    Ok((
        PyArray1::from_iter(py, ids.iter().map(|i| *i as i64)),
        means,
    ))
}

/// `(ids, centres, counts)` of [`fit_level_clusters`].
type LevelsTuple<'py> = (Bound<'py, PyArray1<i64>>, Vec<f64>, Vec<usize>);

/// Levels of a held variable by density clustering (``tiretrac_fit::level_clusters``):
/// ``(ids, centres, counts)``; levels closer than ``min_separation`` are one.
#[pyfunction]
pub fn fit_level_clusters<'py>(
    py: Python<'py>,
    values: PyReadonlyArray1<'py, f64>,
    min_separation: f64,
) -> PyResult<LevelsTuple<'py>> {
    let levels = tiretrac_fit::level_clusters(values.as_slice()?, min_separation);
    Ok((
        PyArray1::from_iter(py, levels.ids.iter().map(|i| *i as i64)),
        levels.centres,
        levels.counts,
    ))
}

/// Factor of the inflation pressure unit ``name`` (``Pa``, ``kPa``, ``bar``, ``psi``)
/// to the pressure unit of the unit system ``units`` (Pa for ``"si"``, psi for
/// ``"report"``).
#[pyfunction]
pub fn fit_pressure_factor(name: &str, units: &str) -> PyResult<f64> {
    let to_pa = import::pressure_unit(name).map_err(to_py)?;
    let target = import::UnitSystem::from_name(units).map_err(to_py)?;
    Ok(to_pa / target.pressure())
}

fn linear_dict<'py>(py: Python<'py>, p: &LinearPart) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("slope", p.slope)?;
    d.set_item("slope_stderr", p.slope_stderr)?;
    d.set_item("intercept", p.intercept)?;
    d.set_item("x_min", p.x_min)?;
    d.set_item("x_max", p.x_max)?;
    d.set_item("points", p.points)?;
    d.set_item("total_points", p.total_points)?;
    d.set_item("noise", p.noise)?;
    d.set_item("linear", p.linear)?;
    Ok(d)
}

fn linear_options(
    min_points: usize,
    through_origin: bool,
    tolerance_sigmas: f64,
) -> LinearPartOptions {
    LinearPartOptions {
        min_points,
        through_origin,
        tolerance_sigmas,
    }
}

/// The linear part of ``y(x)`` around ``x = 0`` (``tiretrac_fit::procedures::linear_part``).
#[pyfunction]
#[pyo3(signature = (x, y, *, min_points = 5, through_origin = false, tolerance_sigmas = 3.0))]
pub fn fit_linear_part<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    min_points: usize,
    through_origin: bool,
    tolerance_sigmas: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let p = procedures::linear_part(
        x.as_slice()?,
        y.as_slice()?,
        &linear_options(min_points, through_origin, tolerance_sigmas),
    )
    .map_err(to_py)?;
    linear_dict(py, &p)
}

/// A carcass spring rate from a load-deflection record: ``stiffness``, ``sliding_force``
/// and the ``linear`` part used.
#[pyfunction]
#[pyo3(signature = (deflection, force, *, min_points = 5, tolerance_sigmas = 3.0))]
pub fn fit_carcass_stiffness<'py>(
    py: Python<'py>,
    deflection: PyReadonlyArray1<'py, f64>,
    force: PyReadonlyArray1<'py, f64>,
    min_points: usize,
    tolerance_sigmas: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let k = procedures::carcass_stiffness(
        deflection.as_slice()?,
        force.as_slice()?,
        &linear_options(min_points, false, tolerance_sigmas),
    )
    .map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("stiffness", k.stiffness)?;
    d.set_item("sliding_force", k.sliding_force)?;
    d.set_item("linear", linear_dict(py, &k.linear)?)?;
    Ok(d)
}

/// ``Cs`` (``which="braking"``: rows with ``|alpha| <= tolerance``) or ``Calpha``
/// (``which="cornering"``: rows with ``|sx| <= tolerance``) of report-frame data as a
/// slope at the origin: ``stiffness`` and the ``linear`` part used.
#[pyfunction]
#[pyo3(signature = (which, data, *, tolerance, min_points = 5, through_origin = false, tolerance_sigmas = 3.0))]
pub fn fit_traction_stiffness<'py>(
    py: Python<'py>,
    which: &str,
    data: &Bound<'py, PyDict>,
    tolerance: f64,
    min_points: usize,
    through_origin: bool,
    tolerance_sigmas: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let (ds, _) = Dataset::new(columns(data)?).map_err(to_py)?;
    let o = linear_options(min_points, through_origin, tolerance_sigmas);
    let s = match which {
        "braking" => procedures::braking_stiffness(&ds, tolerance, &o),
        "cornering" => procedures::cornering_stiffness(&ds, tolerance, &o),
        other => {
            return Err(PyFitError::new_err(format!(
                "which must be 'braking' or 'cornering', not '{other}'"
            )))
        }
    }
    .map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("stiffness", s.stiffness)?;
    d.set_item("linear", linear_dict(py, &s.linear)?)?;
    Ok(d)
}

/// ``flat_bed * (1 - reduction)``, the report's over-the-road stiffness (0.2 in the report).
#[pyfunction]
pub fn fit_over_the_road(flat_bed: f64, reduction: f64) -> PyResult<f64> {
    procedures::over_the_road(flat_bed, reduction).map_err(to_py)
}

fn params_of(list: Option<Vec<String>>) -> PyResult<Option<Vec<Param>>> {
    list.map(|l| l.iter().map(|n| parse_param(n).map_err(to_py)).collect())
        .transpose()
}

fn options_from(model: &str, o: &Bound<'_, PyDict>) -> PyResult<(FitOptions, usize)> {
    let initial = o
        .get_item("initial")?
        .ok_or_else(|| PyFitError::new_err("options need 'initial'"))?;
    let initial = initial.cast::<PyTireParams>()?.get().inner;
    let mut f = FitOptions::new(model, initial);
    let get = |k: &str| o.get_item(k).map(|v| v.filter(|v| !v.is_none()));
    if let Some(c) = get("channels")? {
        let names: Vec<String> = c.extract()?;
        f.channels = names
            .iter()
            .map(|n| Channel::from_name(n).map_err(to_py))
            .collect::<PyResult<_>>()?;
    }
    if let Some(x) = get("fixed")? {
        f.fixed = params_of(Some(x.extract()?))?.unwrap_or_default();
    }
    if let Some(x) = get("free")? {
        f.free = params_of(Some(x.extract()?))?;
    }
    if let Some(x) = get("bounds")? {
        let b: Vec<(String, (f64, f64))> = x.extract()?;
        for (name, (lo, hi)) in b {
            let p = parse_param(&name).map_err(to_py)?;
            f.bounds
                .push((p, ParamBound::new(p, lo, hi).map_err(to_py)?));
        }
    }
    if let Some(x) = get("scales")? {
        let s: Vec<(String, f64)> = x.extract()?;
        for (name, v) in s {
            f.scales
                .push((Channel::from_name(&name).map_err(to_py)?, v));
        }
    }
    if let Some(x) = get("starts")? {
        f.starts = x.extract()?;
    }
    if let Some(x) = get("global_samples")? {
        f.global_samples = Some(x.extract()?);
    }
    if let Some(x) = get("patience")? {
        f.patience = x.extract()?;
    }
    if let Some(x) = get("identifiability")? {
        f.identifiability = x.extract()?;
    }
    if let Some(x) = get("start_from_data")? {
        f.start_from_data = x.extract()?;
    }
    if let Some(cb) = get("progress")? {
        let cb: Py<PyAny> = cb.unbind();
        f.progress = Some(tiretrac_fit::Progress(std::sync::Arc::new(
            move |what: &str, done: usize, total: usize| {
                // A failing callback must not stop the fit; its error is dropped.
                Python::attach(|py| {
                    let _ = cb.call1(py, (what, done, total));
                });
            },
        )));
    }
    let kfold = match get("kfold")? {
        Some(x) => x.extract()?,
        None => 0,
    };
    Ok((f, kfold))
}

fn opt_float(x: Option<f64>) -> Option<f64> {
    x.filter(|v| v.is_finite())
}

fn result_dict<'py>(
    py: Python<'py>,
    r: &FitResult,
    held: Option<Result<HeldOut, FitError>>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("model", r.model)?;
    d.set_item("params", PyTireParams::from(r.params))?;
    let names = |ps: &[Param]| ps.iter().map(|p| p.name()).collect::<Vec<_>>();
    d.set_item("free", names(&r.free))?;
    d.set_item("fixed", names(&r.fixed))?;
    let un = PyList::empty(py);
    for u in &r.uninfluential {
        let e = PyDict::new(py);
        e.set_item("name", u.param.name())?;
        e.set_item("value", u.value)?;
        e.set_item("reason", &u.reason)?;
        un.append(e)?;
    }
    d.set_item("uninfluential", un)?;
    let ab = PyList::empty(py);
    for a in &r.at_bound {
        let e = PyDict::new(py);
        e.set_item("name", a.param.name())?;
        e.set_item("value", a.value)?;
        e.set_item("bound", if a.upper { "upper" } else { "lower" })?;
        e.set_item("chi2_inward", a.chi2_inward)?;
        e.set_item("undetermined", a.undetermined)?;
        ab.append(e)?;
    }
    d.set_item("at_bound", ab)?;
    let bounds = PyDict::new(py);
    let stderr = PyDict::new(py);
    for (k, p) in r.free.iter().enumerate() {
        bounds.set_item(p.name(), (r.bounds[k].lower, r.bounds[k].upper))?;
        stderr.set_item(p.name(), opt_float(r.stderr[k]))?;
    }
    d.set_item("bounds", bounds)?;
    d.set_item("stderr", stderr)?;
    let corr: Vec<Vec<Option<f64>>> = r
        .correlation
        .iter()
        .map(|row| row.iter().map(|v| opt_float(*v)).collect())
        .collect();
    d.set_item("correlation", corr)?;
    let rmse = PyDict::new(py);
    let nrmse = PyDict::new(py);
    let range = PyDict::new(py);
    let scale = PyDict::new(py);
    for c in &r.channels {
        rmse.set_item(c.channel.name(), c.rmse)?;
        nrmse.set_item(c.channel.name(), opt_float(c.nrmse))?;
        range.set_item(c.channel.name(), c.range)?;
        scale.set_item(c.channel.name(), c.scale)?;
    }
    d.set_item("rmse", rmse)?;
    d.set_item("nrmse", nrmse)?;
    d.set_item("range", range)?;
    d.set_item("scale", scale)?;
    d.set_item("score", opt_float(Some(r.score())))?;
    d.set_item("cost", r.cost)?;
    d.set_item("residuals", r.residuals)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("evaluations", r.evaluations)?;
    d.set_item("converged", r.converged)?;
    d.set_item("termination", &r.termination)?;
    d.set_item("runs", r.runs)?;
    d.set_item("runs_at_best", r.runs_at_best)?;
    d.set_item("runs_abandoned", r.runs_abandoned)?;
    d.set_item("jacobian", r.jacobian)?;
    match held {
        None => d.set_item("held_out", py.None())?,
        Some(Ok(h)) => {
            let e = PyDict::new(py);
            e.set_item("folds", h.folds)?;
            e.set_item("segments", h.segments)?;
            let rm = PyDict::new(py);
            let nr = PyDict::new(py);
            for c in &h.channels {
                rm.set_item(c.channel.name(), c.rmse)?;
                nr.set_item(c.channel.name(), opt_float(c.nrmse))?;
            }
            e.set_item("rmse", rm)?;
            e.set_item("nrmse", nr)?;
            d.set_item("held_out", e)?;
        }
        Some(Err(err)) => {
            let e = PyDict::new(py);
            e.set_item("error", err.to_string())?;
            d.set_item("held_out", e)?;
        }
    }
    Ok(d)
}

/// The data set of report-frame columns; a row the import would have excluded is an
/// error (the Python import reports and excludes such rows before).
fn dataset(data: &Bound<'_, PyDict>) -> PyResult<Dataset> {
    let (ds, excluded) = Dataset::new(columns(data)?).map_err(to_py)?;
    if let Some(e) = excluded.first() {
        return Err(PyFitError::new_err(format!(
            "row {}: {} (import the data with fit_import, which reports and excludes such rows)",
            e.row, e.reason
        )));
    }
    Ok(ds)
}

/// Fit ``model`` to report-frame ``data`` (dict of arrays as returned by
/// :func:`fit_import`) with ``options`` (dict: ``initial`` TireParams, ``channels``,
/// ``fixed``, ``free``, ``bounds`` as ``[(name, (lo, hi))]``, ``scales`` as
/// ``[(channel, scale)]``, ``starts``, ``global_samples``, ``patience``,
/// ``identifiability``, ``start_from_data``, ``kfold``, ``progress``: a callable
/// ``(what, done, total)`` called as optimiser runs and held-out folds finish, from
/// worker threads). The GIL is released while fitting. Returns a dict (see
/// ``tiretrac.fitting.FitResult``).
#[pyfunction]
pub fn fit_run<'py>(
    py: Python<'py>,
    model: &str,
    data: &Bound<'py, PyDict>,
    options: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    let ds = dataset(data)?;
    let (opts, kfold) = options_from(model, options)?;
    let (result, held) = py.detach(move || {
        let result = fit(&ds, &opts);
        let held = (kfold >= 2 && result.is_ok()).then(|| cross_validate(&ds, &opts, kfold));
        (result, held)
    });
    let result = result.map_err(to_py)?;
    result_dict(py, &result, held)
}

/// The laws from a dict of their parameters (every key of `RangeLaws::PARAMETERS`
/// required).
pub(crate) fn laws_from(d: &Bound<'_, PyDict>) -> PyResult<RangeLaws> {
    let mut v = [0.0; LAW_COUNT];
    for (slot, p) in v.iter_mut().zip(RangeLaws::PARAMETERS.iter()) {
        *slot = d
            .get_item(p.name)?
            .ok_or_else(|| PyFitError::new_err(format!("the laws have no '{}'", p.name)))?
            .extract()?;
    }
    RangeLaws::new(RangeLaws::from_array(v)).map_err(|e| CoreError::from(e).into())
}

fn laws_dict<'py>(py: Python<'py>, laws: &RangeLaws) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (p, v) in RangeLaws::PARAMETERS.iter().zip(laws.to_array()) {
        d.set_item(p.name, v)?;
    }
    Ok(d)
}

fn range_params(x: Option<Bound<'_, PyAny>>) -> PyResult<Option<Vec<RangeParam>>> {
    x.map(|x| {
        let names: Vec<String> = x.extract()?;
        names
            .iter()
            .map(|n| RangeParam::parse(n).map_err(to_py))
            .collect()
    })
    .transpose()
}

fn range_options(model: &str, o: &Bound<'_, PyDict>) -> PyResult<RangeFitOptions> {
    let get = |k: &str| o.get_item(k).map(|v| v.filter(|v| !v.is_none()));
    let initial = get("initial")?
        .ok_or_else(|| PyFitError::new_err("options need 'initial'"))?
        .cast::<PyTireParams>()?
        .get()
        .inner;
    let laws = laws_from(
        get("laws")?
            .ok_or_else(|| PyFitError::new_err("options need 'laws'"))?
            .cast::<PyDict>()?,
    )?;
    let mut f = RangeFitOptions::new(model, initial, laws);
    if let Some(c) = get("channels")? {
        let names: Vec<String> = c.extract()?;
        f.channels = names
            .iter()
            .map(|n| Channel::from_name(n).map_err(to_py))
            .collect::<PyResult<_>>()?;
    }
    f.free = range_params(get("free")?)?;
    f.fixed = range_params(get("fixed")?)?.unwrap_or_default();
    f.camber = get("camber")?.map(|a| array(&a)).transpose()?;
    f.pressure = get("pressure")?.map(|a| array(&a)).transpose()?;
    if let Some(g) = get("groups")? {
        let g: Vec<i64> = g.extract()?;
        f.groups = Some(
            g.into_iter()
                .map(|x| usize::try_from(x).unwrap_or(usize::MAX))
                .collect(),
        );
    }
    if let Some(x) = get("max_rows")? {
        f.max_rows = x.extract()?;
    }
    if let Some(x) = get("patience")? {
        f.patience = x.extract()?;
    }
    if let Some(x) = get("start_from_reference")? {
        f.start_from_reference = x.extract()?;
    }
    if let Some(x) = get("group_scaling")? {
        f.group_scaling = x.extract()?;
    }
    Ok(f)
}

fn held_list<'py>(py: Python<'py>, held: &[Held]) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for h in held {
        let e = PyDict::new(py);
        e.set_item("name", h.param.name())?;
        e.set_item("value", h.value)?;
        e.set_item("reason", &h.reason)?;
        out.append(e)?;
    }
    Ok(out)
}

fn channel_dicts<'py>(
    py: Python<'py>,
    channels: &[tiretrac_fit::ChannelFit],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for c in channels {
        let e = PyDict::new(py);
        e.set_item("rmse", c.rmse)?;
        e.set_item("nrmse", opt_float(c.nrmse))?;
        e.set_item("range", c.range)?;
        d.set_item(c.channel.name(), e)?;
    }
    Ok(d)
}

fn range_result_dict<'py>(py: Python<'py>, r: &RangeFitResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("model", r.model)?;
    d.set_item("params", PyTireParams::from(r.params))?;
    d.set_item("laws", laws_dict(py, &r.laws)?)?;
    d.set_item("free", r.free.iter().map(|p| p.name()).collect::<Vec<_>>())?;
    let (values, stderr, bounds) = (PyDict::new(py), PyDict::new(py), PyDict::new(py));
    for (k, p) in r.free.iter().enumerate() {
        values.set_item(p.name(), r.values[k])?;
        stderr.set_item(p.name(), opt_float(r.stderr[k]))?;
        bounds.set_item(p.name(), (r.bounds[k].lower, r.bounds[k].upper))?;
    }
    d.set_item("values", values)?;
    d.set_item("stderr", stderr)?;
    d.set_item("bounds", bounds)?;
    let corr: Vec<Vec<Option<f64>>> = r
        .correlation
        .iter()
        .map(|row| row.iter().map(|v| opt_float(*v)).collect())
        .collect();
    d.set_item("correlation", corr)?;
    d.set_item("held", held_list(py, &r.held)?)?;
    d.set_item("undetermined", held_list(py, &r.undetermined)?)?;
    d.set_item("pooled", channel_dicts(py, &r.channels)?)?;
    let mean = PyDict::new(py);
    for (c, v) in &r.mean_group_nrmse {
        mean.set_item(c.name(), opt_float(*v))?;
    }
    d.set_item("mean_group_nrmse", mean)?;
    let groups = PyList::empty(py);
    for g in &r.groups {
        let e = PyDict::new(py);
        e.set_item("group", g.group)?;
        e.set_item("rows", g.rows)?;
        e.set_item("load", g.load)?;
        e.set_item("pressure", g.pressure)?;
        e.set_item("camber", g.camber)?;
        e.set_item("channels", channel_dicts(py, &g.channels)?)?;
        groups.append(e)?;
    }
    d.set_item("groups", groups)?;
    d.set_item("reference_group", r.reference_group)?;
    d.set_item("cost", r.cost)?;
    d.set_item("rows", r.rows)?;
    d.set_item("rows_fitted", r.rows_fitted)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("evaluations", r.evaluations)?;
    d.set_item("converged", r.converged)?;
    d.set_item("termination", &r.termination)?;
    Ok(d)
}

/// Fit ``model`` over its operating range to report-frame ``data`` (dict of arrays as
/// for :func:`fit_run`) with ``options`` (dict: ``initial`` TireParams at the reference
/// condition, ``laws`` dict of the 15 law parameters (start values; the reference load
/// and the nominal pressure), ``channels``, ``free``, ``fixed`` (tyre or law parameter
/// names), ``camber``, ``pressure`` arrays (one per row), ``groups`` (int per row, -1: no
/// group), ``max_rows``, ``patience``, ``start_from_reference``). The GIL is released
/// while fitting. Returns a dict (see ``tiretrac.fitting.RangeFit``).
#[pyfunction]
pub fn fit_range_run<'py>(
    py: Python<'py>,
    model: &str,
    data: &Bound<'py, PyDict>,
    options: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    let ds = dataset(data)?;
    let opts = range_options(model, options)?;
    let result = py.detach(move || fit_range(&ds, &opts)).map_err(to_py)?;
    range_result_dict(py, &result)
}

/// ``model`` with the tyre ``tire`` at the reference condition and the laws ``laws``
/// (dict) at the report-frame rows of ``data`` (``sx, alpha, fz, v`` and optional
/// ``camber``, ``pressure``): a dict ``fx, fy`` (and ``mz`` where the model has one) of
/// arrays. The GIL is released; rows are evaluated in parallel.
#[pyfunction]
pub fn fit_range_evaluate<'py>(
    py: Python<'py>,
    model: &str,
    tire: &Bound<'py, PyTireParams>,
    laws: &Bound<'py, PyDict>,
    data: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    let name = model_name(model)?;
    let tire = tire.get().inner;
    let laws = laws_from(laws)?;
    let ops = range_ops(data)?;
    let n = ops.len();
    let has_moment = tiretrac_core::TractionModel::has_aligning_moment(&name.build(tire));
    let channels: Vec<Channel> = if has_moment {
        vec![Channel::Fx, Channel::Fy, Channel::Mz]
    } else {
        vec![Channel::Fx, Channel::Fy]
    };
    let nc = channels.len();
    let mut out = vec![0.0; n * nc];
    py.detach(|| evaluate_range(name, &tire, &laws, &ops, &channels, &mut out))
        .map_err(to_py)?;
    let d = PyDict::new(py);
    for (c, ch) in channels.iter().enumerate() {
        let col: Vec<f64> = out.iter().skip(c).step_by(nc).copied().collect();
        d.set_item(ch.name(), PyArray1::from_vec(py, col))?;
    }
    Ok(d)
}

/// The operating points of report-frame columns ``sx, alpha, fz, v`` and optional
/// ``camber``, ``pressure`` (one per row).
fn range_ops(data: &Bound<'_, PyDict>) -> PyResult<Vec<tiretrac_core::OperatingPoint>> {
    let need = |k: &str| -> PyResult<Vec<f64>> {
        opt_array(data, k)?
            .ok_or_else(|| PyFitError::new_err(format!("the data have no {k} column")))
    };
    let (sx, alpha, fz, v) = (need("sx")?, need("alpha")?, need("fz")?, need("v")?);
    let n = sx.len();
    let camber = opt_array(data, "camber")?;
    let pressure = opt_array(data, "pressure")?;
    for (k, len) in [
        ("alpha", alpha.len()),
        ("fz", fz.len()),
        ("v", v.len()),
        ("camber", camber.as_ref().map_or(n, Vec::len)),
        ("pressure", pressure.as_ref().map_or(n, Vec::len)),
    ] {
        if len != n {
            return Err(PyFitError::new_err(format!(
                "{k} has {len} rows, sx has {n}"
            )));
        }
    }
    Ok((0..n)
        .map(|i| {
            tiretrac_core::OperatingPoint::new(sx[i], alpha[i], fz[i], v[i])
                .with_camber(camber.as_ref().map_or(0.0, |c| c[i]))
                .with_pressure(pressure.as_ref().map(|p| p[i]))
        })
        .collect())
}

/// The registry model called `model`.
fn model_name(model: &str) -> PyResult<tiretrac_core::ModelName> {
    tiretrac_fit::resolve(model)
        .map_err(to_py)?
        .parse()
        .map_err(|_| PyFitError::new_err(format!("unknown model '{model}'")))
}

/// The derivatives of ``model`` (tyre ``tire`` at the reference condition) through the
/// operating-range ``laws`` at the report-frame rows of ``data`` (as for
/// :func:`fit_range_evaluate`): a dict ``output -> input -> array`` for the outputs
/// ``fx, fy`` (and ``mz``) and the inputs ``sx, alpha, fz, v, camber, pressure``
/// (``AnyModel::range_derivatives``). GIL released; rows in parallel.
#[pyfunction]
pub fn fit_range_derivatives<'py>(
    py: Python<'py>,
    model: &str,
    tire: &Bound<'py, PyTireParams>,
    laws: &Bound<'py, PyDict>,
    data: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    use rayon::prelude::*;
    use tiretrac_core::derivatives::RangeGradient;
    let name = model_name(model)?;
    let m = name.build(tire.get().inner);
    let laws = laws_from(laws)?;
    let ops = range_ops(data)?;
    let has_moment = tiretrac_core::TractionModel::has_aligning_moment(&m);
    let n_out = if has_moment { 3 } else { 2 };
    let rows: Result<Vec<[RangeGradient; 3]>, tiretrac_core::Error> = py.detach(|| {
        ops.par_iter()
            .map(|op| {
                let (_, j) = m.range_derivatives(&laws, op)?;
                Ok([j.fx, j.fy, j.mz.unwrap_or_default()])
            })
            .collect()
    });
    let rows = rows.map_err(CoreError::from)?;
    type Get = fn(&RangeGradient) -> f64;
    let inputs: [(&str, Get); 6] = [
        ("sx", |g| g.sx),
        ("alpha", |g| g.alpha),
        ("fz", |g| g.fz),
        ("v", |g| g.v),
        ("camber", |g| g.camber),
        ("pressure", |g| g.pressure),
    ];
    let out = PyDict::new(py);
    for (k, output) in ["fx", "fy", "mz"].iter().enumerate().take(n_out) {
        let d = PyDict::new(py);
        for (input, get) in inputs {
            let col: Vec<f64> = rows.iter().map(|r| get(&r[k])).collect();
            d.set_item(input, PyArray1::from_vec(py, col))?;
        }
        out.set_item(*output, d)?;
    }
    Ok(out)
}

/// The operating-range laws of the dict ``laws`` (every one of the 15 parameters),
/// validated by the core (``RangeLaws::new``: each within its range, the reference
/// deflection below the radius), as a dict. Raises ``FitError`` for a missing key and
/// the core's ``ParameterError`` for a value out of range.
#[pyfunction]
pub fn range_laws<'py>(py: Python<'py>, laws: &Bound<'py, PyDict>) -> PyResult<Bound<'py, PyDict>> {
    laws_dict(py, &laws_from(laws)?)
}

/// Add the functions and the exception to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("FitError", m.py().get_type::<PyFitError>())?;
    let names = RangeLaws::PARAMETERS.iter().map(|p| p.name);
    m.add("LAW_PARAMETERS", PyTuple::new(m.py(), names)?)?;
    m.add_function(wrap_pyfunction!(fit_import, m)?)?;
    m.add_function(wrap_pyfunction!(fit_export, m)?)?;
    m.add_function(wrap_pyfunction!(fit_load_clusters, m)?)?;
    m.add_function(wrap_pyfunction!(fit_level_clusters, m)?)?;
    m.add_function(wrap_pyfunction!(fit_pressure_factor, m)?)?;
    m.add_function(wrap_pyfunction!(fit_linear_part, m)?)?;
    m.add_function(wrap_pyfunction!(fit_carcass_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(fit_traction_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(fit_over_the_road, m)?)?;
    m.add_function(wrap_pyfunction!(fit_run, m)?)?;
    m.add_function(wrap_pyfunction!(fit_range_run, m)?)?;
    m.add_function(wrap_pyfunction!(fit_range_evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(fit_range_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(range_laws, m)?)?;
    Ok(())
}
