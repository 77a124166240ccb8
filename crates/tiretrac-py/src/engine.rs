//! The contact-patch engine in Python: `tiretrac.Pressure` (the core's
//! [`PressureDistribution`]), `tiretrac.ContactPatchModel` (a [`PyModel`] subclass on
//! the core's [`ContactPatchModel`]) and `tiretrac.PressureError`; and [`Formulation`], what
//! every `tiretrac.Model` holds: a closed-form model or a contact-patch model.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyString, PyTuple};
use tiretrac_core::contact::composition::{
    AdhesionStress, CarcassTerm, Composition, LimitFriction, Moment, SlidingFriction, SlidingLaw,
    Transition,
};
use tiretrac_core::engine::{
    ContactPatchModel, PowerLaw, PressureDistribution, PressureError as CorePressureError,
    Tabulated, Trapezoidal, TABLE_CAPACITY,
};
use tiretrac_core::{
    types::patch::PatchPoint, types::slip::Slip, AnyModel, Error, ModelName, OperatingPoint,
    TireParams, Traction, TractionModel,
};

use tiretrac_core::batch::{BatchSummary, Inputs, Isa, OnInvalid, Outputs};
use tiretrac_core::BatchError;

use crate::inputs::python_number;
use crate::model::PyModel;
use crate::tire::PyTireParams;

pyo3::create_exception!(
    tiretrac,
    PressureError,
    PyValueError,
    "An invalid pressure distribution (a ``ValueError``), raised when a \
     :class:`Pressure` is built: the message names the problem (too few or too many \
     points, a value not finite, a negative pressure, ``xi/L`` not increasing from 0 \
     to 1, no load, a family parameter out of range)."
);

fn pressure_error(e: CorePressureError) -> PyErr {
    PressureError::new_err(e.to_string())
}

/// The model a `tiretrac.Model` holds: one of the registry's closed forms (the fast
/// path) or a contact-patch model. Dispatches every trait method once.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // held inline, cloned once per batch (a table is shared)
pub enum Formulation {
    /// A closed-form model of the registry.
    Closed(AnyModel),
    /// The general engine.
    ContactPatch(ContactPatchModel),
}

impl From<AnyModel> for Formulation {
    fn from(m: AnyModel) -> Self {
        Formulation::Closed(m)
    }
}

macro_rules! on_kernel {
    ($k:expr, $m:ident => $e:expr) => {
        match $k {
            Formulation::Closed($m) => $e,
            Formulation::ContactPatch($m) => $e,
        }
    };
}

impl TractionModel for Formulation {
    fn name(&self) -> &'static str {
        on_kernel!(self, m => m.name())
    }
    fn tire(&self) -> &TireParams {
        on_kernel!(self, m => m.tire())
    }
    fn has_aligning_moment(&self) -> bool {
        on_kernel!(self, m => m.has_aligning_moment())
    }
    fn with_tire(&self, tire: TireParams) -> Self {
        match self {
            Formulation::Closed(m) => Formulation::Closed(m.with_tire(tire)),
            Formulation::ContactPatch(m) => Formulation::ContactPatch(m.with_tire(tire)),
        }
    }
    fn evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error> {
        on_kernel!(self, m => m.evaluate_unchecked(op, slip))
    }
    fn field_unchecked(
        &self,
        op: &OperatingPoint,
        slip: &Slip,
        xi: f64,
    ) -> Result<PatchPoint, Error> {
        on_kernel!(self, m => m.field_unchecked(op, slip, xi))
    }
    fn carcass_moment(&self, fx: f64, fy: f64) -> f64 {
        on_kernel!(self, m => m.carcass_moment(fx, fy))
    }
    // The closed forms' own (monomorphised) checked entry points.
    #[inline]
    fn evaluate(&self, op: &OperatingPoint) -> Result<Traction, Error> {
        on_kernel!(self, m => m.evaluate(op))
    }
    fn patch(&self, op: &OperatingPoint, xi: f64) -> Result<PatchPoint, Error> {
        on_kernel!(self, m => m.patch(op, xi))
    }
    // The closed forms' lane kernels.
    #[inline]
    fn evaluate_slices_with(
        &self,
        inputs: &Inputs<'_>,
        out: &mut Outputs<'_>,
        on_invalid: OnInvalid,
        isa: Isa,
    ) -> Result<BatchSummary, BatchError> {
        on_kernel!(self, m => m.evaluate_slices_with(inputs, out, on_invalid, isa))
    }
}

/// A float sequence argument (list, tuple, numpy array) as a vector.
fn floats(name: &str, ob: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if python_number(ob).is_some() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a sequence of real numbers, not a number"
        )));
    }
    let mut out = Vec::new();
    for item in ob
        .try_iter()
        .map_err(|_| PyTypeError::new_err(format!("{name} must be a sequence of real numbers")))?
    {
        let item = item?;
        out.push(
            python_number(&item)
                .map_or_else(|| item.extract::<f64>(), Ok)
                .map_err(|_| {
                    PyTypeError::new_err(format!("{name} must contain real numbers only"))
                })?,
        );
    }
    Ok(out)
}

/// A contact pressure distribution for :class:`ContactPatchModel`: a shape ``p(t)`` over
/// ``t = xi / L`` carrying the load ``Fz`` (``int_0^1 p dt = 1``, line load
/// ``(Fz / L) p``). Build one with :meth:`uniform`, :meth:`parabolic`,
/// :meth:`power_law`, :meth:`trapezoidal` or :meth:`tabulated` (from measured data).
/// Immutable; compares by value.
#[pyclass(name = "Pressure", module = "tiretrac", frozen)]
#[derive(Clone)]
pub struct PyPressure {
    /// The core's distribution.
    pub inner: PressureDistribution,
    /// The constructor's arguments (for `repr` and pickling).
    args: Vec<Vec<f64>>,
}

impl PyPressure {
    fn new(inner: PressureDistribution, args: Vec<Vec<f64>>) -> Self {
        Self { inner, args }
    }
}

#[pymethods]
impl PyPressure {
    /// Most points a tabulated distribution can hold: no limit (``2**64 - 1``; the
    /// table is shared on the heap, and its integrals cost O(log n) per evaluation).
    #[classattr]
    const CAPACITY: usize = TABLE_CAPACITY;

    /// Uniform pressure, ``p = 1`` (eq. 44: HSRI-NBS-I, HSRI-NBS-II).
    #[staticmethod]
    fn uniform() -> Self {
        Self::new(PressureDistribution::Uniform, vec![])
    }

    /// Parabolic pressure, ``p = 6 t (1 - t)`` (eq. 83: Goodyear, Sakai, HSRI-NBS-III).
    #[staticmethod]
    fn parabolic() -> Self {
        Self::new(PressureDistribution::Parabolic, vec![])
    }

    /// The power-law family ``p = (n+1)/n (1 - |1 - 2t|^n)``, ``1 <= n <= 1e6``:
    /// ``n = 1`` triangle, ``n = 2`` parabola, large ``n`` nearly uniform. Raises
    /// :class:`PressureError` for ``n`` out of range.
    #[staticmethod]
    fn power_law(exponent: f64) -> PyResult<Self> {
        let d = PowerLaw::new(exponent).map_err(pressure_error)?;
        Ok(Self::new(
            PressureDistribution::PowerLaw(d),
            vec![vec![exponent]],
        ))
    }

    /// The trapezoid: linear rise over the fraction ``entry`` of the contact length,
    /// flat, linear fall over the last fraction ``exit`` (``entry, exit >= 0``,
    /// ``entry + exit <= 1``; both 0 is uniform). Raises :class:`PressureError` otherwise.
    #[staticmethod]
    fn trapezoidal(entry: f64, exit: f64) -> PyResult<Self> {
        let d = Trapezoidal::new(entry, exit).map_err(pressure_error)?;
        Ok(Self::new(
            PressureDistribution::Trapezoidal(d),
            vec![vec![entry], vec![exit]],
        ))
    }

    /// A distribution tabulated from measured data: piecewise linear through
    /// ``(xi_over_l[i], q[i])``, ``q`` in any unit (normalised to carry ``Fz``).
    /// Requires at least 3 points (any number beyond), finite values, ``q >= 0`` (not
    /// all zero), ``xi_over_l`` strictly increasing from 0 to 1 (ends within ``1e-9``);
    /// raises :class:`PressureError` naming the problem otherwise. The engine integrates
    /// the linear pieces in closed form, so a 401-point footprint costs about as much
    /// as a 41-point one.
    #[staticmethod]
    fn tabulated(xi_over_l: &Bound<'_, PyAny>, q: &Bound<'_, PyAny>) -> PyResult<Self> {
        let xs = floats("xi_over_l", xi_over_l)?;
        let qs = floats("q", q)?;
        let d = Tabulated::new(&xs, &qs).map_err(pressure_error)?;
        Ok(Self::new(PressureDistribution::Tabulated(d), vec![xs, qs]))
    }

    /// ``"uniform"``, ``"parabolic"``, ``"power_law"``, ``"trapezoidal"`` or
    /// ``"tabulated"``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind()
    }

    /// The normalised shape ``p(t)`` at ``t = xi / L`` (a number or a sequence; 0
    /// outside ``0..1``).
    fn shape(&self, py: Python<'_>, t: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        if let Some(x) = python_number(t) {
            return Ok(self.inner.shape(x).into_pyobject(py)?.into_any().unbind());
        }
        let values: Vec<f64> = floats("t", t)?
            .into_iter()
            .map(|x| self.inner.shape(x))
            .collect();
        let np = py.import("numpy")?;
        Ok(np.call_method1("asarray", (values,))?.unbind())
    }

    /// The points ``(xi_over_l, p)`` of a tabulated distribution (``p`` normalised),
    /// ``None`` for the others.
    #[getter]
    fn table(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        match &self.inner {
            PressureDistribution::Tabulated(t) => {
                Some((t.xi_over_l().to_vec(), t.shape_values().to_vec()))
            }
            _ => None,
        }
    }

    fn __repr__(&self) -> String {
        let args: Vec<String> = self
            .args
            .iter()
            .map(|a| match a.as_slice() {
                [x] if self.inner.kind() != "tabulated" => format!("{x:?}"),
                v => format!("{v:?}"),
            })
            .collect();
        format!("Pressure.{}({})", self.inner.kind(), args.join(", "))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyPressure>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.inner.kind().hash(&mut h);
        for a in &self.args {
            for x in a {
                x.to_bits().hash(&mut h);
            }
        }
        h.finish()
    }

    /// Pickle support: the constructor and its arguments.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let this = slf.get();
        let ctor = slf.get_type().getattr(this.inner.kind())?;
        let mut args: Vec<Py<PyAny>> = Vec::new();
        for v in &this.args {
            args.push(match this.inner {
                PressureDistribution::Tabulated(_) => PyList::new(py, v)?.into_any().unbind(),
                _ => PyFloat::new(py, v.first().copied().unwrap_or(f64::NAN))
                    .into_any()
                    .unbind(),
            });
        }
        Ok((ctor, PyTuple::new(py, args)?))
    }
}

/// The Python spellings of the pieces (one table per piece, the first entry of each is
/// the default of the constructor: HSRI-NBS-III's pieces).
const LIMIT_FRICTION: [(&str, LimitFriction); 2] = [
    ("static", LimitFriction::Static),
    ("speed_dependent", LimitFriction::SpeedDependent),
];
const FRICTION: [(&str, SlidingFriction); 3] = [
    ("speed_dependent", SlidingFriction::SpeedDependent),
    ("static", SlidingFriction::Static),
    ("orthotropic", SlidingFriction::Orthotropic),
];
const SLIDING: [(&str, SlidingLaw); 3] = [
    ("sliding_velocity", SlidingLaw::SlidingVelocity),
    ("slip_modulus", SlidingLaw::SlipModulus),
    ("frozen", SlidingLaw::FrozenDisplacement),
];
const TRANSITION: [(&str, Transition); 3] = [
    ("parabolic", Transition::Parabolic),
    ("linear", Transition::Linear),
    ("none", Transition::None),
];
const ADHESION: [(&str, AdhesionStress); 2] = [
    ("elastic", AdhesionStress::Elastic),
    ("tractive_effort", AdhesionStress::TractiveEffort),
];
const MOMENT: [(&str, Moment); 3] = [
    ("tread", Moment::Tread),
    ("simplified", Moment::Simplified),
    ("none", Moment::None),
];
const CARCASS: [(&str, CarcassTerm); 3] = [
    ("springs", CarcassTerm::Springs),
    ("rigid", CarcassTerm::Rigid),
    ("lateral_spring", CarcassTerm::LateralSpring),
];

fn parse<T: Copy>(what: &str, table: &[(&str, T)], value: &str) -> PyResult<T> {
    table
        .iter()
        .find(|(n, _)| *n == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let known: Vec<String> = table.iter().map(|(n, _)| format!("'{n}'")).collect();
            PyValueError::new_err(format!(
                "{what} must be one of {}, not '{value}'",
                known.join(", ")
            ))
        })
}

fn spell<T: PartialEq>(table: &[(&'static str, T)], value: &T) -> &'static str {
    table
        .iter()
        .find(|(_, v)| v == value)
        .map_or("?", |(n, _)| n)
}

/// The pieces' keyword names and spellings of `p`, in constructor order.
fn piece_options(p: &Composition) -> [(&'static str, &'static str); 7] {
    [
        ("limit_friction", spell(&LIMIT_FRICTION, &p.limit_friction)),
        ("friction", spell(&FRICTION, &p.friction)),
        ("sliding", spell(&SLIDING, &p.sliding)),
        ("transition", spell(&TRANSITION, &p.transition)),
        ("adhesion", spell(&ADHESION, &p.adhesion)),
        ("moment", spell(&MOMENT, &p.moment)),
        ("carcass", spell(&CARCASS, &p.carcass)),
    ]
}

/// The base object of a contact-patch model and its `repr`/pickle options.
fn initializer(
    py: Python<'_>,
    model: ContactPatchModel,
    pressure: PyPressure,
) -> PyResult<PyClassInitializer<PyContactPatchModel>> {
    let mut options: Vec<(&'static str, Py<PyAny>)> =
        vec![("pressure", Py::new(py, pressure)?.into_any())];
    for (name, value) in piece_options(model.pieces()) {
        options.push((name, value.into_pyobject(py)?.into_any().unbind()));
    }
    Ok(
        PyClassInitializer::from(PyModel::new(Formulation::ContactPatch(model), options))
            .add_subclass(PyContactPatchModel),
    )
}

/// The general contact-patch engine: a traction model composed of the report's pieces
/// for any :class:`Pressure` distribution, evaluated by root finding (adhesion and
/// transition limits, relative tolerance 1e-15) and adaptive Gauss-Legendre quadrature
/// (forces and moment, tolerance 1e-12 of ``Fz``, ``Fz L``). A subclass of
/// :class:`Model`: ``evaluate``, ``patch`` and arrays work as for the closed forms.
///
/// ``ContactPatchModel.preset(name, tire, pressure=None)`` is the engine form of the
/// model ``name`` (a key of :data:`MODELS` or a report name): equal to ``MODELS[name]``
/// to rounding with the model's own pressure, and the same model's assumptions on
/// another pressure when one is given. The constructor takes the pieces directly
/// (defaults: HSRI-NBS-III's)::
///
///     ContactPatchModel(tire, pressure=Pressure.parabolic(),
///                       limit_friction="static",      # or "speed_dependent"
///                       friction="speed_dependent",   # or "static", "orthotropic"
///                       sliding="sliding_velocity",   # or "slip_modulus", "frozen"
///                       transition="parabolic",       # or "linear", "none"
///                       adhesion="elastic",           # or "tractive_effort"
///                       moment="tread",               # or "simplified", "none"
///                       carcass="springs")            # or "rigid", "lateral_spring"
///
/// See ``docs/derivations/07-contact-patch-engine.md`` for what each piece means.
#[pyclass(name = "ContactPatchModel", module = "tiretrac", extends = PyModel, frozen)]
pub struct PyContactPatchModel;

#[pymethods]
impl PyContactPatchModel {
    #[new]
    #[pyo3(signature = (tire, pressure = None, limit_friction = "static", friction = "speed_dependent", sliding = "sliding_velocity", transition = "parabolic", adhesion = "elastic", moment = "tread", carcass = "springs"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        tire: &Bound<'_, PyTireParams>,
        pressure: Option<Bound<'_, PyPressure>>,
        limit_friction: &str,
        friction: &str,
        sliding: &str,
        transition: &str,
        adhesion: &str,
        moment: &str,
        carcass: &str,
    ) -> PyResult<PyClassInitializer<Self>> {
        let pieces = Composition {
            limit_friction: parse("limit_friction", &LIMIT_FRICTION, limit_friction)?,
            friction: parse("friction", &FRICTION, friction)?,
            sliding: parse("sliding", &SLIDING, sliding)?,
            transition: parse("transition", &TRANSITION, transition)?,
            adhesion: parse("adhesion", &ADHESION, adhesion)?,
            moment: parse("moment", &MOMENT, moment)?,
            carcass: parse("carcass", &CARCASS, carcass)?,
        };
        let pressure = pressure.map_or_else(PyPressure::parabolic, |p| p.get().clone());
        let model = ContactPatchModel::new(tire.get().inner, pressure.inner.clone(), pieces);
        initializer(py, model, pressure)
    }

    /// The engine form of the model ``name`` (registry or report name) for ``tire``,
    /// with ``pressure`` (a :class:`Pressure`) replacing the model's own when given.
    /// Raises ``KeyError`` for an unknown name.
    #[staticmethod]
    #[pyo3(signature = (name, tire, pressure = None))]
    fn preset(
        py: Python<'_>,
        name: &str,
        tire: &Bound<'_, PyTireParams>,
        pressure: Option<Bound<'_, PyPressure>>,
    ) -> PyResult<Py<PyContactPatchModel>> {
        let model_name = crate::models::model_name(name)?;
        let model = ContactPatchModel::preset(model_name, tire.get().inner).ok_or_else(|| {
            PyValueError::new_err(format!("no contact-patch preset for '{model_name}'"))
        })?;
        let (model, pressure) = match pressure {
            Some(p) => {
                let p = p.get().clone();
                (model.with_pressure(p.inner.clone()), p)
            }
            None => {
                let own = match model.pressure() {
                    PressureDistribution::Uniform => PyPressure::uniform(),
                    _ => PyPressure::parabolic(),
                };
                (model, own)
            }
        };
        Py::new(py, initializer(py, model, pressure)?)
    }

    /// ``Model.name`` of a model built from the pieces (a preset's is
    /// ``"contact_patch:<registry name>"``).
    #[classattr]
    const NAME: &'static str = ContactPatchModel::NAME;

    /// The pieces, as the constructor's keywords: ``{"limit_friction": "static", ...}``.
    #[getter]
    fn pieces<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let d = PyDict::new(py);
        if let Formulation::ContactPatch(m) = slf.as_super().get().core() {
            for (name, value) in piece_options(m.pieces()) {
                d.set_item(name, value)?;
            }
        }
        Ok(d)
    }

    /// The :class:`Pressure` distribution.
    #[getter]
    fn pressure(slf: &Bound<'_, Self>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        slf.as_super()
            .get()
            .option("pressure")
            .map(|p| p.clone_ref(py))
            .ok_or_else(|| PyValueError::new_err("no pressure"))
    }

    /// Pickle support: a preset through :meth:`preset` (keeping its name), any other
    /// model through the constructor.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let base = slf.as_super().get();
        let tire = Bound::new(py, PyTireParams::from(*base.core().tire()))?.into_any();
        let pressure = base
            .option("pressure")
            .map(|p| p.clone_ref(py).into_bound(py))
            .ok_or_else(|| PyValueError::new_err("no pressure"))?;
        let cls = slf.get_type().into_any();
        if let Formulation::ContactPatch(m) = base.core() {
            if let Some(name) = m.preset_name() {
                let name = PyString::new(py, name.as_str()).into_any();
                let args = PyTuple::new(py, [name, tire, pressure])?;
                return Ok((cls.getattr("preset")?, args));
            }
            let mut args = vec![tire, pressure];
            for (_, value) in piece_options(m.pieces()) {
                args.push(PyString::new(py, value).into_any());
            }
            return Ok((cls, PyTuple::new(py, args)?));
        }
        Err(PyValueError::new_err("not a contact-patch model"))
    }

    /// The model this one was built from by :meth:`preset` (registry name), else ``None``.
    #[getter]
    fn preset_name(slf: &Bound<'_, Self>) -> Option<&'static str> {
        match slf.as_super().get().core() {
            Formulation::ContactPatch(m) => m.preset_name().map(ModelName::as_str),
            Formulation::Closed(_) => None,
        }
    }
}

/// Add `Pressure`, `ContactPatchModel` and `PressureError` to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPressure>()?;
    m.add_class::<PyContactPatchModel>()?;
    m.add("PressureError", m.py().get_type::<PressureError>())?;
    Ok(())
}
