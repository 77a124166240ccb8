//! `Model.derivatives`: the core's exact derivatives (`tiretrac_core::derivatives`,
//! dual numbers) of `fx`, `fy`, `mz` with respect to the operating point and every tire
//! parameter, over broadcast arrays of operating points, in chunks over the rayon pool
//! without the GIL (as `Model.evaluate`), returned as a `tiretrac.derivatives.Derivatives`
//! (the nested dict, and one labelled array).

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use tiretrac_core::batch::Inputs;
use tiretrac_core::derivatives::{Input, Param};
use tiretrac_core::{AnyModel, Error, OperatingPoint, TractionModel};

use crate::batch::{ColumnData, Executor, Threads};
use crate::engine::Formulation;
use crate::error::CoreError;
use crate::inputs::ArrayInputs;

/// What `wrt=` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wrt {
    /// The four inputs only (the dual numbers carry 4 derivatives, not 13).
    Inputs,
    /// The inputs and the nine tire parameters.
    All,
}

impl Wrt {
    /// Parse the `wrt=` keyword.
    ///
    /// # Errors
    /// `ValueError` for anything but `"all"` and `"inputs"`.
    pub fn parse(wrt: &str) -> PyResult<Self> {
        match wrt {
            "all" => Ok(Wrt::All),
            "inputs" => Ok(Wrt::Inputs),
            other => Err(PyValueError::new_err(format!(
                "wrt must be \"all\" or \"inputs\", not {other:?}"
            ))),
        }
    }

    /// The names differentiated by, in the order of the result's `wrt` axis.
    fn names(self) -> Vec<&'static str> {
        let inputs = Input::ALL.iter().map(|i| i.name());
        match self {
            Wrt::Inputs => inputs.collect(),
            Wrt::All => inputs.chain(Param::ALL.iter().map(|p| p.name())).collect(),
        }
    }
}

/// A derivative point costs this many plain evaluations or more (measured: 13-25 for all
/// parameters, about 5 for the inputs), so the batch is split over threads from this
/// many times fewer points than an evaluation (`batch::PARALLEL_MIN_POINTS`).
const COST_IN_EVALUATIONS: usize = 16;

/// Chunks per thread (work stealing evens out the traction modes' costs).
const CHUNKS_PER_THREAD: usize = 16;

/// The rows (`output x wrt`) of one point's derivatives, written at `i` of `rows`.
fn point(
    m: &AnyModel,
    wrt: Wrt,
    outputs: usize,
    op: &OperatingPoint,
    rows: &mut [&mut [f64]],
    i: usize,
) -> Result<(), Error> {
    let ni = Input::ALL.len();
    let columns = rows.len() / outputs;
    match wrt {
        Wrt::Inputs => {
            let d = m.input_jacobian(op)?;
            for (o, g) in [Some(d.fx), Some(d.fy), d.mz]
                .iter()
                .take(outputs)
                .enumerate()
            {
                if let Some(g) = g {
                    for (k, input) in Input::ALL.iter().enumerate() {
                        rows[o * columns + k][i] = g[*input];
                    }
                }
            }
        }
        Wrt::All => {
            let d = m.derivatives(op)?;
            let grads = [
                Some((d.inputs.fx, d.params.fx)),
                Some((d.inputs.fy, d.params.fy)),
                d.inputs.mz.zip(d.params.mz),
            ];
            for (o, g) in grads.iter().take(outputs).enumerate() {
                if let Some((gi, gp)) = g {
                    for (k, input) in Input::ALL.iter().enumerate() {
                        rows[o * columns + k][i] = gi[*input];
                    }
                    for (k, p) in Param::ALL.iter().enumerate() {
                        rows[o * columns + ni + k][i] = gp[*p];
                    }
                }
            }
        }
    }
    Ok(())
}

/// The points `start..start + len` into `rows` (each `len` long).
fn chunk(
    m: &AnyModel,
    wrt: Wrt,
    outputs: usize,
    inputs: &Inputs<'_>,
    start: usize,
    rows: &mut [&mut [f64]],
) -> Result<(), (usize, Error)> {
    let len = rows.first().map_or(0, |r| r.len());
    for i in 0..len {
        let at = |c: &tiretrac_core::batch::Column<'_>| c.get(start + i).unwrap_or(f64::NAN);
        let op = OperatingPoint::new(
            at(&inputs.sx),
            at(&inputs.alpha),
            at(&inputs.fz),
            at(&inputs.v),
        );
        point(m, wrt, outputs, &op, rows, i).map_err(|e| (start + i, e))?;
    }
    Ok(())
}

/// All points into `values` (`rows` rows of `n`), on `executor`; the first invalid point
/// (lowest index) and its error otherwise. Call without the GIL.
fn run(
    m: &AnyModel,
    wrt: Wrt,
    outputs: usize,
    inputs: &Inputs<'_>,
    values: &mut [f64],
    n: usize,
    executor: &Executor,
) -> Result<(), (usize, Error)> {
    if n == 0 {
        return Ok(());
    }
    let serial = |values: &mut [f64]| {
        let mut rows: Vec<&mut [f64]> = values.chunks_mut(n).collect();
        chunk(m, wrt, outputs, inputs, 0, &mut rows)
    };
    let parallel = |values: &mut [f64]| {
        let size = n.div_ceil(rayon::current_num_threads().max(1) * CHUNKS_PER_THREAD);
        // Chunk c holds the points c*size.. of every row.
        let mut parts: Vec<(usize, Vec<&mut [f64]>)> = (0..n.div_ceil(size))
            .map(|c| (c * size, Vec::new()))
            .collect();
        for row in values.chunks_mut(n) {
            for (part, piece) in parts.iter_mut().zip(row.chunks_mut(size)) {
                part.1.push(piece);
            }
        }
        let errors: Vec<(usize, Error)> = parts
            .into_par_iter()
            .filter_map(|(start, mut rows)| chunk(m, wrt, outputs, inputs, start, &mut rows).err())
            .collect();
        errors
            .into_iter()
            .min_by_key(|(i, _)| *i)
            .map_or(Ok(()), Err)
    };
    match executor {
        Executor::Serial => serial(values),
        Executor::Global => parallel(values),
        Executor::Pool(p) => p.install(|| parallel(values)),
    }
}

/// The derivatives of `model` at the broadcast operating points, with respect to `wrt`,
/// on `threads`: a `tiretrac.derivatives.Derivatives` (a dict
/// `{output: {input or parameter: float64 array of the broadcast shape}}` with the whole
/// result as one array of shape `(output, wrt, *shape)`).
///
/// # Errors
/// `TypeError` for the contact-patch engine (no closed form to differentiate) and for
/// inputs that are not numbers; the core's domain error (a `ValueError` subclass naming
/// the model and the flat index) at the first invalid point.
pub fn derivatives<'py>(
    model: &Formulation,
    py: Python<'py>,
    args: [(&str, &Bound<'py, PyAny>); 4],
    wrt: Wrt,
    threads: Threads,
) -> PyResult<Bound<'py, PyAny>> {
    let Formulation::Closed(m) = model else {
        return Err(PyTypeError::new_err(
            "derivatives are defined for the closed-form models of the registry, not for \
             the contact-patch engine",
        ));
    };
    let m = *m;
    let inputs = ArrayInputs::new(args)?;
    let n = inputs.len();
    let outputs: &[&str] = if m.has_aligning_moment() {
        &["fx", "fy", "mz"]
    } else {
        &["fx", "fy"]
    };
    let names = wrt.names();
    let rows = outputs.len() * names.len();
    let executor = Executor::new(threads, n.saturating_mul(COST_IN_EVALUATIONS))?;
    let mut values = vec![0.0; rows * n];
    inputs.with_views(|b| {
        py.detach(|| {
            let [sx, alpha, fz, v] = b.each_ref().map(|v| ColumnData::new(v, 1.0));
            let columns = Inputs {
                sx: sx.column(),
                alpha: alpha.column(),
                fz: fz.column(),
                v: v.column(),
            };
            run(&m, wrt, outputs.len(), &columns, &mut values, n, &executor)
        })
        .map_err(|(i, e)| PyErr::from(CoreError::at(i, e)))
    })??;
    let mut shape = vec![outputs.len(), names.len()];
    shape.extend_from_slice(inputs.shape());
    let array = PyArray1::from_vec(py, values).reshape(shape)?;
    py.import("tiretrac.derivatives")?
        .getattr("Derivatives")?
        .call1((outputs.to_vec(), names, array))
}
