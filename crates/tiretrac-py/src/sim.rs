//! The simulator layer of the core in Python: `Wheel` (transient slip, low speed, stepped
//! by a time loop), `SpinWheel` (a wheel that owns its spin), `WheelStep`, the steady wheel kinematics, the saturating evaluation,
//! relaxation lengths from the tire and load dependence. Every function calls the core
//! (`tiretrac_core::{wheel, transient, saturation, load}`); nothing is re-implemented.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tiretrac_core::{
    sim::load::LoadPoint, sim::load::LoadScaling, sim::load::LoadTable,
    sim::saturation::evaluate_saturating, sim::spin::SpinWheel, sim::spin::Torques,
    sim::transient::LowSpeed, sim::transient::Relaxation, sim::transient::RelaxationLengths,
    sim::transient::WheelStep, sim::wheel::Direction, types::range::OperatingRange, AnyModel,
    OperatingPoint, TireParams, TractionModel, Wheel, WheelMotion,
};

use crate::error::CoreError;
use crate::model::PyModel;
use crate::results::PyTraction;
use crate::tire::PyTireParams;

fn core<T>(r: Result<T, tiretrac_core::Error>) -> PyResult<T> {
    r.map_err(|e| CoreError::from(e).into())
}

/// The operating range from the `laws=` keyword (a dict of the 15 law parameters) or
/// the `load_scaling=` / `load_table=` keywords (at most one of the three).
fn operating_range(
    scaling: Option<(f64, f64, f64, f64)>,
    table: Option<Vec<(f64, f64, f64, f64)>>,
    laws: Option<&Bound<'_, PyDict>>,
) -> PyResult<OperatingRange> {
    if let Some(d) = laws {
        if scaling.is_some() || table.is_some() {
            return Err(PyValueError::new_err(
                "give laws, load_scaling or load_table, not more than one",
            ));
        }
        return Ok(OperatingRange::Laws(crate::fit::laws_from(d)?));
    }
    load_dependence(scaling, table)
}

/// The load dependence from the `load_scaling=` / `load_table=` keywords (at most one).
fn load_dependence(
    scaling: Option<(f64, f64, f64, f64)>,
    table: Option<Vec<(f64, f64, f64, f64)>>,
) -> PyResult<OperatingRange> {
    match (scaling, table) {
        (None, None) => Ok(OperatingRange::Off),
        (Some((fz0, nl, ncs, nca)), None) => Ok(OperatingRange::Scaling(core(LoadScaling::new(
            fz0, nl, ncs, nca,
        ))?)),
        (None, Some(rows)) => {
            let rows: Vec<LoadPoint> = rows
                .into_iter()
                .map(|(fz, l, cs, ca)| LoadPoint {
                    fz,
                    contact_length: l,
                    braking_stiffness: cs,
                    cornering_stiffness: ca,
                })
                .collect();
            Ok(OperatingRange::Table(core(LoadTable::new(&rows))?))
        }
        (Some(_), Some(_)) => Err(PyValueError::new_err(
            "give load_scaling or load_table, not both",
        )),
    }
}

/// The operating-range keywords of `Wheel` and `SpinWheel`.
struct Range<'a, 'py> {
    load_scaling: Option<(f64, f64, f64, f64)>,
    load_table: Option<Vec<(f64, f64, f64, f64)>>,
    laws: Option<&'a Bound<'py, PyDict>>,
    pressure: Option<f64>,
}

/// The core's wheel for `model` from the keywords of `Wheel` and `SpinWheel`.
fn wheel<M: TractionModel>(
    model: M,
    low_speed: f64,
    low_speed_damping: f64,
    relaxation_lengths: Option<(f64, f64)>,
    range: Range<'_, '_>,
) -> PyResult<Wheel<M>> {
    let load = operating_range(range.load_scaling, range.load_table, range.laws)?;
    let relaxation = match relaxation_lengths {
        None => Relaxation::FromTire,
        Some((x, y)) => Relaxation::Given(core(RelaxationLengths::new(x, y))?),
    };
    let low_speed = core(LowSpeed::new(low_speed, low_speed_damping))?;
    Ok(Wheel::new(model, relaxation, low_speed)
        .with_load(load)
        .with_pressure(range.pressure))
}

/// The result of one :meth:`Wheel.step`: wheel-frame forces and what was evaluated.
#[pyclass(name = "WheelStep", module = "tiretrac", frozen)]
#[derive(Debug)]
pub struct PyWheelStep {
    /// Forces and moment in the wheel frame (``fx`` along the wheel's ``+x`` whatever the
    /// direction of travel), limits and mode of the dominant direction; its inputs are
    /// the evaluated model-frame operating point.
    #[pyo3(get)]
    traction: Py<PyTraction>,
    /// ``Fx`` [force] in the wheel frame.
    #[pyo3(get)]
    fx: f64,
    /// ``Fy`` [force] in the wheel frame.
    #[pyo3(get)]
    fy: f64,
    /// ``Mz`` [force x length] (``None`` for HSRI-NBS-I).
    #[pyo3(get)]
    mz: Option<f64>,
    /// ``sx`` [-] of the evaluated model-frame operating point.
    #[pyo3(get)]
    sx: f64,
    /// ``alpha`` [rad] of the evaluated model-frame operating point.
    #[pyo3(get)]
    alpha: f64,
    /// Whether the dominant evaluation was the reversed one (``vx < 0``).
    #[pyo3(get)]
    reversed: bool,
    /// Whether ``sx`` was clamped (state held at lock, low-speed band).
    #[pyo3(get)]
    clamped_sx: bool,
    /// Whether ``alpha`` was clamped below 90 deg.
    #[pyo3(get)]
    clamped_alpha: bool,
    /// Transient longitudinal slip ``sx'`` after the step (wheel frame).
    #[pyo3(get)]
    transient_sx: f64,
    /// Transient lateral slip ``sy' = tan(alpha')`` after the step (wheel frame).
    #[pyo3(get)]
    transient_sy: f64,
}

#[pymethods]
impl PyWheelStep {
    fn __repr__(&self) -> String {
        let b = |x: bool| if x { "True" } else { "False" };
        let mz = self
            .mz
            .map_or_else(|| "None".to_owned(), |m| format!("{m:?}"));
        format!(
            "WheelStep(fx={:?}, fy={:?}, mz={mz}, sx={:?}, alpha={:?}, reversed={}, clamped_sx={}, clamped_alpha={})",
            self.fx,
            self.fy,
            self.sx,
            self.alpha,
            b(self.reversed),
            b(self.clamped_sx),
            b(self.clamped_alpha),
        )
    }
}

impl PyWheelStep {
    /// The Python form of a core wheel step.
    fn new(py: Python<'_>, s: &WheelStep) -> PyResult<Self> {
        Ok(PyWheelStep {
            traction: Py::new(py, PyTraction::from_core(&s.op, &s.traction))?,
            fx: s.traction.fx,
            fy: s.traction.fy,
            mz: s.traction.mz,
            sx: s.op.sx,
            alpha: s.op.alpha,
            reversed: s.direction == Direction::Reverse,
            clamped_sx: s.clamped.sx,
            clamped_alpha: s.clamped.alpha,
            transient_sx: s.state.sx,
            transient_sy: s.state.sy,
        })
    }
}

/// A wheel with transient slip for a time-stepping simulator (the core's ``Wheel``).
///
/// ``model``: any model object; ``low_speed`` [length/time]: the low-speed band
/// ``v_low``; ``low_speed_damping`` [-]: the damping gain there;
/// ``relaxation_lengths``: ``(sigma_x, sigma_y)`` [length], default from the tire
/// (``L/2 + C/K``); ``load_scaling`` / ``load_table``: load dependence as in
/// :func:`tire_at_load`, or ``laws``: the operating-range laws (a dict of the 15 law
/// parameters, e.g. ``RangeFit.laws``; the model's tyre is the one at their reference
/// condition), at most one of the three (default: off); ``pressure``: the inflation
/// pressure for the laws (default: their nominal one). Raises ``ValueError`` for invalid
/// parameters.
#[pyclass(name = "Wheel", module = "tiretrac")]
pub struct PyWheel {
    wheel: Wheel<crate::engine::Formulation>,
}

#[pymethods]
impl PyWheel {
    #[new]
    #[pyo3(signature = (
        model, *, low_speed = 0.5, low_speed_damping = 0.05, relaxation_lengths = None,
        load_scaling = None, load_table = None, laws = None, pressure = None
    ))]
    // The Python signature: keywords.
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: PyRef<'_, PyModel>,
        low_speed: f64,
        low_speed_damping: f64,
        relaxation_lengths: Option<(f64, f64)>,
        load_scaling: Option<(f64, f64, f64, f64)>,
        load_table: Option<Vec<(f64, f64, f64, f64)>>,
        laws: Option<Bound<'_, PyDict>>,
        pressure: Option<f64>,
    ) -> PyResult<Self> {
        let range = Range {
            load_scaling,
            load_table,
            laws: laws.as_ref(),
            pressure,
        };
        Ok(Self {
            wheel: wheel(
                model.core().clone(),
                low_speed,
                low_speed_damping,
                relaxation_lengths,
                range,
            )?,
        })
    }

    /// Advance the transient slips over ``dt`` [time] with the wheel motion held
    /// (``vx``, ``vy`` [length/time] wheel-frame travel velocity, ``omega`` [rad/time]
    /// spin, ``rolling_radius`` [length], ``camber`` [rad], SAE sense: the top leaning
    /// to ``+y``) and the load ``fz``, then evaluate. Exact for any ``dt >= 0``. A
    /// non-zero camber needs ``laws`` (it reaches the model as its equivalent slip
    /// angle). The state changes only when the step succeeds; errors raise
    /// ``ValueError``.
    #[pyo3(signature = (dt, vx, vy, omega, rolling_radius, fz, camber = 0.0))]
    // The Python signature: the motion's components as keywords, not a struct.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        py: Python<'_>,
        dt: f64,
        vx: f64,
        vy: f64,
        omega: f64,
        rolling_radius: f64,
        fz: f64,
        camber: f64,
    ) -> PyResult<PyWheelStep> {
        let motion = WheelMotion::new(vx, vy, omega, rolling_radius).with_camber(camber);
        let s = core(self.wheel.step(dt, &motion, fz))?;
        PyWheelStep::new(py, &s)
    }

    /// The transient slips ``(sx', sy')``.
    #[getter]
    fn state(&self) -> (f64, f64) {
        let s = self.wheel.state();
        (s.sx, s.sy)
    }

    /// Set the transient slips (e.g. to the steady state of the initial motion).
    fn set_state(&mut self, sx: f64, sy: f64) {
        self.wheel
            .set_state(tiretrac_core::sim::transient::TransientSlip { sx, sy });
    }
}

/// A wheel that owns its spin (the core's ``SpinWheel``): each :meth:`step` advances
/// the spin rate with the transient slip, backward Euler in the spin with the exact
/// slope, the brake Coulomb friction with stiction (holds the wheel at rest, never
/// reverses it). Stable for every ``dt``.
///
/// ``model``: a closed-form model (not a contact-patch model); ``inertia`` [mass x
/// length^2]; ``rolling_radius`` [length]; ``omega`` [rad/time]: the spin to start
/// from; the other keywords as :class:`Wheel`. Raises ``ValueError`` for invalid
/// parameters.
#[pyclass(name = "SpinWheel", module = "tiretrac")]
pub struct PySpinWheel {
    wheel: SpinWheel<AnyModel>,
}

#[pymethods]
impl PySpinWheel {
    #[new]
    #[pyo3(signature = (
        model, *, inertia, rolling_radius, omega = 0.0, low_speed = 0.5,
        low_speed_damping = 0.05, relaxation_lengths = None, load_scaling = None,
        load_table = None, laws = None, pressure = None
    ))]
    // The Python signature: keywords, as `Wheel`'s plus the spin's.
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: PyRef<'_, PyModel>,
        inertia: f64,
        rolling_radius: f64,
        omega: f64,
        low_speed: f64,
        low_speed_damping: f64,
        relaxation_lengths: Option<(f64, f64)>,
        load_scaling: Option<(f64, f64, f64, f64)>,
        load_table: Option<Vec<(f64, f64, f64, f64)>>,
        laws: Option<Bound<'_, PyDict>>,
        pressure: Option<f64>,
    ) -> PyResult<Self> {
        let range = Range {
            load_scaling,
            load_table,
            laws: laws.as_ref(),
            pressure,
        };
        let crate::engine::Formulation::Closed(closed) = *model.core() else {
            return Err(PyValueError::new_err(
                "SpinWheel needs a closed-form model (its slope comes from the model kernel)",
            ));
        };
        let wheel = wheel(
            closed,
            low_speed,
            low_speed_damping,
            relaxation_lengths,
            range,
        )?;
        Ok(Self {
            wheel: core(SpinWheel::new(wheel, inertia, rolling_radius, omega))?,
        })
    }

    /// Advance the spin and the transient slip over ``dt`` [time] with the wheel-centre
    /// velocity ``vx``, ``vy`` [length/time], the load ``fz``, the drive torque and the
    /// brake's torque capacity (``>= 0``) held. Returns ``(step, omega, brake_torque,
    /// held, dfx_dvx)``: the :class:`WheelStep` (forces that turned the wheel), the spin
    /// after the step, the brake torque exerted (positive against forward spin), whether
    /// the brake held the wheel at rest, and ``dFx/dvx`` of the step with the spin
    /// solved. The state changes only when the step succeeds; errors raise
    /// ``ValueError``.
    #[pyo3(signature = (dt, vx, vy, fz, *, drive_torque = 0.0, brake_torque = 0.0))]
    // The Python signature: the inputs and the torques as keywords, not a struct.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        py: Python<'_>,
        dt: f64,
        vx: f64,
        vy: f64,
        fz: f64,
        drive_torque: f64,
        brake_torque: f64,
    ) -> PyResult<(PyWheelStep, f64, f64, bool, f64)> {
        let torques = core(Torques::new(drive_torque, brake_torque))?;
        let s = core(self.wheel.step(dt, vx, vy, fz, torques))?;
        Ok((
            PyWheelStep::new(py, &s.step)?,
            s.omega,
            s.brake_torque,
            s.held,
            s.dfx_dvx,
        ))
    }

    /// The spin rate [rad/time].
    #[getter]
    fn omega(&self) -> f64 {
        self.wheel.omega()
    }

    /// The transient slips ``(sx', sy')``.
    #[getter]
    fn state(&self) -> (f64, f64) {
        let s = self.wheel.wheel().state();
        (s.sx, s.sy)
    }
}

/// The steady-state operating point of a wheel motion: ``(sx, alpha, fz, v, reversed)``
/// in the model frame (a reversing wheel is evaluated turned by 180 deg: negate ``fx``
/// and ``fy`` of its result). Below ``min_speed`` the slip denominator is ``min_speed``.
#[pyfunction]
#[pyo3(signature = (vx, vy, omega, rolling_radius, fz, min_speed))]
fn wheel_operating_point(
    vx: f64,
    vy: f64,
    omega: f64,
    rolling_radius: f64,
    fz: f64,
    min_speed: f64,
) -> PyResult<(f64, f64, f64, f64, bool)> {
    let p = core(WheelMotion::new(vx, vy, omega, rolling_radius).operating_point(fz, min_speed))?;
    Ok((
        p.op.sx,
        p.op.alpha,
        p.op.fz,
        p.op.v,
        p.direction == Direction::Reverse,
    ))
}

/// Saturating evaluation: ``sx`` clamped to ``<= 1`` and ``|alpha|`` below 90 deg instead
/// of an error. Returns ``(traction, clamped_sx, clamped_alpha)``.
#[pyfunction]
fn evaluate_saturating_point(
    model: PyRef<'_, PyModel>,
    sx: f64,
    alpha: f64,
    fz: f64,
    v: f64,
) -> PyResult<(PyTraction, bool, bool)> {
    let op = OperatingPoint::new(sx, alpha, fz, v);
    let (t, c) = core(evaluate_saturating(model.core(), &op))?;
    Ok((PyTraction::from_core(&op.saturated().0, &t), c.sx, c.alpha))
}

/// Relaxation lengths ``(sigma_x, sigma_y)`` [length] of brush theory:
/// ``L/2 + Cs/Kx``, ``L/2 + Calpha/Ky``.
#[pyfunction]
fn relaxation_lengths(tire: PyRef<'_, PyTireParams>) -> (f64, f64) {
    let l = RelaxationLengths::from_tire(&tire.inner);
    (l.longitudinal, l.lateral)
}

/// ``tire`` at the load ``fz``: with ``load_scaling=(fz0, n_L, n_Cs, n_Calpha)`` a power
/// law about ``fz0``; with ``load_table=[(fz, L, Cs, Calpha), ...]`` linear interpolation
/// (constant beyond the ends); with neither, ``tire`` itself.
#[pyfunction]
#[pyo3(signature = (tire, fz, *, load_scaling = None, load_table = None))]
fn tire_at_load(
    tire: PyRef<'_, PyTireParams>,
    fz: f64,
    load_scaling: Option<(f64, f64, f64, f64)>,
    load_table: Option<Vec<(f64, f64, f64, f64)>>,
) -> PyResult<PyTireParams> {
    let load = load_dependence(load_scaling, load_table)?;
    let t: TireParams = core(load.tire_at(&tire.inner, fz))?;
    Ok(t.into())
}

/// The FR70-14 load table (rows ``(fz, L, Cs, Calpha)``; report units, or SI with
/// ``si=True``): the core's operating-range laws of the FR70-14 at 24 psi tabulated
/// (contact length from the deflected chord, stiffnesses ~ Fz^0.28; the 1000 lb row
/// is the report's tyre).
#[pyfunction]
#[pyo3(signature = (*, si = false))]
fn fr70_14_load_table(si: bool) -> Vec<(f64, f64, f64, f64)> {
    let t = if si {
        LoadTable::fr70_14_si()
    } else {
        LoadTable::fr70_14()
    };
    t.rows()
        .iter()
        .map(|p| {
            (
                p.fz,
                p.contact_length,
                p.braking_stiffness,
                p.cornering_stiffness,
            )
        })
        .collect()
}

/// Register the classes and functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyWheel>()?;
    m.add_class::<PyWheelStep>()?;
    m.add_class::<PySpinWheel>()?;
    m.add_function(wrap_pyfunction!(wheel_operating_point, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_saturating_point, m)?)?;
    m.add_function(wrap_pyfunction!(relaxation_lengths, m)?)?;
    m.add_function(wrap_pyfunction!(tire_at_load, m)?)?;
    m.add_function(wrap_pyfunction!(fr70_14_load_table, m)?)?;
    Ok(())
}
