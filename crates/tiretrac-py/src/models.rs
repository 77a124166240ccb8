//! The model classes, one per line of the core's model registry
//! ([`tiretrac_core::for_each_model!`]): nothing here names a model.
//!
//! Every class is a subclass of [`PyModel`] (`tiretrac.Model`), which implements
//! everything (evaluation, patch fields, repr, equality, pickling) on the core's
//! [`AnyModel`]; a model class only constructs it. From a registry line
//!
//! ```text
//! /// Doc comment.
//! Variant(core::path::Model [, option: OptionType = default]*) "Report name" = |tire| build;
//! ```
//!
//! come the class `Variant` (docstring: the doc comment; `Variant.NAME`: the model's
//! `NAME`, also its key in `tiretrac.MODELS`, which keeps the registry order;
//! `Variant.REPORT_NAME`: the report name) and its
//! constructor `Variant(tire, option=default, ...)`. An option's type is converted from
//! and to Python by [`Opt`] (implemented here for each option type in use: the core's
//! [`Pressure`] as `"parabolic"` or `"uniform"`); its value is kept for `repr` and
//! pickling.
//!
//! On the Python side a new class also needs a stub class in
//! `python/tiretrac/_tiretrac.pyi` (a test checks the stubs against the registry); the
//! package re-exports every class of the extension module.

use std::convert::Infallible;

use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use tiretrac_core::{AnyModel, ModelName, Pressure, TireParams};

use crate::model::PyModel;
use crate::tire::PyTireParams;

/// A model constructor option of core type `T` as a Python value (`FromPyObject` and
/// `IntoPyObject` are implemented for each option type the registry uses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Opt<T>(pub T);

impl Opt<Pressure> {
    /// The Python spelling of the distribution.
    pub fn as_str(self) -> &'static str {
        match self.0 {
            Pressure::Uniform => "uniform",
            _ => "parabolic",
        }
    }
}

/// `pressure=`: `"parabolic"` or `"uniform"`, or the `tiretrac.Pressure` of either.
impl<'a, 'py> FromPyObject<'a, 'py> for Opt<Pressure> {
    type Error = PyErr;

    fn extract(ob: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if let Ok(p) = ob.cast::<crate::engine::PyPressure>() {
            return p.get().inner.as_closed_form().map(Opt).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "the closed form takes Pressure.uniform() or Pressure.parabolic(), not \
                     Pressure.{}(...); use ContactPatchModel.preset(name, tire, pressure=...) \
                     for any distribution",
                    p.get().inner.kind()
                ))
            });
        }
        let Ok(name) = ob.extract::<String>() else {
            return Err(PyTypeError::new_err(
                "pressure must be 'parabolic' or 'uniform' (or Pressure.parabolic(), Pressure.uniform())",
            ));
        };
        match name.as_str() {
            "parabolic" => Ok(Opt(Pressure::Parabolic)),
            "uniform" => Ok(Opt(Pressure::Uniform)),
            other => Err(PyValueError::new_err(format!(
                "pressure must be 'parabolic' or 'uniform', not '{other}'"
            ))),
        }
    }
}

impl<'py> IntoPyObject<'py> for Opt<Pressure> {
    type Target = PyString;
    type Output = Bound<'py, PyString>;
    type Error = Infallible;

    fn into_pyobject(self, py: Python<'py>) -> Result<Self::Output, Self::Error> {
        Ok(PyString::new(py, self.as_str()))
    }
}

/// The registry name (the key of ``MODELS``) of the model called ``name``: its registry
/// name, its name in the report (e.g. ``"HSRI-NBS-I"``) or an alias, ignoring ASCII case
/// and treating ``-``, ``_`` and spaces alike. Raises ``KeyError`` listing the known
/// names when no model has that name.
#[pyfunction]
pub fn registry_name(name: &str) -> PyResult<&'static str> {
    model_name(name).map(ModelName::as_str)
}

/// The registered model `name` (registry name, report name or alias), or `KeyError`.
pub fn model_name(name: &str) -> PyResult<ModelName> {
    name.parse::<ModelName>().map_err(|e| {
        let known = e.known().join(", ");
        PyKeyError::new_err(format!("unknown model '{name}'; known models: {known}"))
    })
}

/// Declares one pyclass per registry line (see the module documentation) and
/// `register`.
macro_rules! py_models {
    ($(
        $(#[$attr:meta])*
        $class:ident($model:path $(, $opt:ident : $opt_ty:ty = $default:expr)* $(,)?)
            $report:literal $(| $alias:literal)*
            = |$tire:ident| $build:expr;
    )*) => {
        $(
            $(#[$attr])*
            #[pyclass(module = "tiretrac", extends = PyModel, frozen)]
            pub struct $class;

            #[pymethods]
            impl $class {
                #[new]
                #[pyo3(signature = (tire $(, $opt = Opt($default))*))]
                fn new(
                    py: Python<'_>,
                    tire: &Bound<'_, PyTireParams>,
                    $($opt: Opt<$opt_ty>,)*
                ) -> PyResult<PyClassInitializer<Self>> {
                    let _ = py;
                    let options: Vec<(&'static str, Py<PyAny>)> = vec![$(
                        (stringify!($opt), $opt.into_pyobject(py)?.into_any().unbind()),
                    )*];
                    let $tire: TireParams = tire.get().inner;
                    $(let $opt: $opt_ty = $opt.0;)*
                    let model = AnyModel::$class($build);
                    Ok(PyClassInitializer::from(PyModel::new(model, options)).add_subclass($class))
                }

                /// Registry name of the model (the key of ``tiretrac.MODELS``).
                #[classattr]
                const NAME: &'static str = <$model>::NAME;

                /// The model's name in the report (accepted by ``tiretrac.model``).
                #[classattr]
                const REPORT_NAME: &'static str = $report;
            }
        )*

        /// Add the model classes and the dict `MODELS` (registry name -> class, in
        /// registry order) to `m`.
        pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
            let py = m.py();
            let registry = PyDict::new(py);
            $(
                m.add_class::<$class>()?;
                registry.set_item(<$model>::NAME, py.get_type::<$class>())?;
            )*
            m.add("MODELS", registry)?;
            m.add_function(wrap_pyfunction!(registry_name, m)?)?;
            Ok(())
        }

        /// Set `m.__all__` to the model classes' names, in registry order: what
        /// `from tiretrac._tiretrac import *` (in the package's `__init__`) re-exports.
        /// Call it last, after every other `add` (each appends to `__all__`).
        pub fn set_star_exports(m: &Bound<'_, PyModule>) -> PyResult<()> {
            m.setattr("__all__", [$(stringify!($class)),*])
        }
    };
}

tiretrac_core::for_each_model!(py_models);
