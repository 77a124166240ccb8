//! A wheel that owns its spin ([`SpinWheel`], from the exact slopes of the model kernel)
//! and, with the feature `derivatives`, the Jacobian of one wheel step
//! (`Wheel::step_with_jacobian`).
//!
//! [`Wheel::step`] takes the spin rate `omega` as an input, so the caller integrates
//! `I domega/dt = T_drive - T_brake - Re Fx`. Explicitly that is stable only for
//! `dt Re dFx/domega / I < 2`, where `dFx/domega` through the transient slip and the
//! low-speed damping is large at low speed (about 15 at 20 ms on a car wheel); a naive
//! brake `-T sign(omega)` chatters. A [`SpinWheel`] integrates the spin itself: backward
//! Euler in `omega`,
//!
//! ```text
//! I (omega1 - omega0) = dt (T_drive - B - Re Fx(omega1)),   B in T_b Sign(omega1)
//! ```
//!
//! where `Fx(omega1)` is the force of the step with the transient slip advanced at
//! `omega1` (the relaxation is exact for inputs held over the step, so the slip is a
//! linear function of `omega1`), and the brake `B` is Coulomb friction with stiction: it
//! takes any value in `[-T_b, T_b]` that holds the wheel at rest, and `T_b` against the
//! spin otherwise, so it never reverses the wheel. The equation is solved by Newton's
//! method with the exact slope `dFx/domega` (dual numbers through the kernel, chained
//! with the derivative of the relaxed slip), the brake's stiction decided in each
//! linearised solve. The force returned is that of the last linearisation at the new
//! spin, so the angular momentum balance holds exactly with it.
//!
//! ```
//! use tiretrac_core::sim::spin::{SpinWheel, Torques};
//! use tiretrac_core::sim::transient::{LowSpeed, Relaxation};
//! use tiretrac_core::{AnyModel, TireParams, Wheel};
//!
//! let model = AnyModel::from_name("goodyear", TireParams::fr70_14_si()).unwrap();
//! let wheel = Wheel::new(model, Relaxation::FromTire, LowSpeed::new(0.5, 0.05)?);
//! let mut spin = SpinWheel::new(wheel, 1.2, 0.3, 30.0 / 0.3)?; // I [kg m^2], Re [m]
//! let (mass, fz, dt) = (400.0, 3924.0, 0.02); // a quarter car at 20 ms steps
//! let mut v = 30.0;
//! for _ in 0..500 {
//!     let s = spin.step(dt, v, 0.0, fz, Torques::new(0.0, 3000.0)?)?; // 3000 N m brake
//!     v += dt * s.step.traction.fx / mass;
//! }
//! assert!(v.abs() < 1e-3 && spin.omega() == 0.0); // at rest, wheel held
//! # Ok::<(), tiretrac_core::Error>(())
//! ```
//!
//! Derivation, stability argument and tests: `docs/derivations/08-simulator.md`.

use crate::contact::model::{ContactModel, Kernel};
#[cfg(feature = "derivatives")]
use crate::derivatives::input_jacobian;
use crate::models::model::{ClosedForm, TractionModel};
use crate::models::AnyModel;
use crate::sim::saturation::Clamped;
use crate::sim::slope::slopes;
use crate::sim::transient::{check_step, Advanced, LowSpeed, Wheel, WheelStep};
use crate::sim::wheel::{
    evaluate_wheel_with, model_point, positive, BodySlip, Offsets, WheelForces, WheelMotion,
    KINEMATICS,
};
use crate::types::error::{DomainError, Error};
use crate::types::operating::{OperatingPoint, MAX_MAGNITUDE};
use crate::types::range::EquivalentSlipSlopes;
use crate::types::traction::Traction;

/// The derivatives of one output of a wheel step with respect to its inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepGradient {
    /// `d/dvx` [output/(length/time)].
    pub vx: f64,
    /// `d/dvy` [output/(length/time)].
    pub vy: f64,
    /// `d/domega` [output/(rad/time)] (the rolling radius held).
    pub omega: f64,
    /// `d/dFz` [output/force].
    pub fz: f64,
}

/// `d(Fx, Fy, Mz)/d(vx, vy, omega, Fz)` of one [`Wheel::step`], wheel frame, with the
/// transient state before the step held (the state after it is a function of the
/// inputs, included).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepJacobian {
    /// Derivatives of `Fx`.
    pub fx: StepGradient,
    /// Derivatives of `Fy`.
    pub fy: StepGradient,
    /// Derivatives of `Mz`; `None` for a model without an aligning moment.
    pub mz: Option<StepGradient>,
}

/// The torques on a [`SpinWheel`] during one step \[force x length\].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Torques {
    drive: f64,
    brake: f64,
}

impl Torques {
    /// `drive` (positive: spins the wheel forwards) and the brake's capacity `brake`
    /// (`>= 0`: the largest friction torque the brake can exert).
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] unless both are finite (within `1e100`) and `brake >= 0`.
    pub fn new(drive: f64, brake: f64) -> Result<Self, Error> {
        let bad = |reason| Error::OutOfDomain {
            model: KINEMATICS,
            reason,
        };
        for (name, x) in [("drive_torque", drive), ("brake_torque", brake)] {
            if !x.is_finite() {
                return Err(bad(DomainError::NonFinite(name)));
            }
            if x.abs() > MAX_MAGNITUDE {
                return Err(bad(DomainError::TooLarge(name, x)));
            }
        }
        if brake < 0.0 {
            return Err(bad(DomainError::Undefined(
                "the brake torque capacity must be >= 0",
            )));
        }
        Ok(Self { drive, brake })
    }

    /// The drive torque.
    #[must_use]
    pub const fn drive(&self) -> f64 {
        self.drive
    }

    /// The brake torque capacity.
    #[must_use]
    pub const fn brake(&self) -> f64 {
        self.brake
    }
}

/// The result of one [`SpinWheel::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SpinStep {
    /// The wheel step at the new spin: forces of the backward-Euler solution (those that
    /// turned the wheel: `I (omega1 - omega0) = dt (T_drive - brake_torque - Re Fx)`),
    /// the evaluated operating point and the transient slips after the step.
    pub step: WheelStep,
    /// The spin rate after the step [rad/time].
    pub omega: f64,
    /// The torque the brake exerted, positive against forward spin (subtracted from the
    /// drive torque); at most the capacity in magnitude.
    pub brake_torque: f64,
    /// Whether the brake held the wheel at rest (`omega = 0` after the step).
    pub held: bool,
    /// Newton iterations taken (each one evaluation with the slopes).
    pub iterations: u32,
    /// `dFx/dvx` of the step [force/(length/time)] with the spin solved (held if the
    /// brake holds): the slope a vehicle integrator needs to treat the tyre force
    /// implicitly (`m (v1 - v0) = dt (Fx + dFx/dvx (v1 - v0))`); 0 for `dt = 0`.
    pub dfx_dvx: f64,
}

/// The most Newton iterations of one [`SpinWheel::step`].
pub const MAX_SPIN_ITERATIONS: u32 = 8;

/// A [`Wheel`] that owns its spin rate: [`step`](SpinWheel::step) takes the torques and
/// advances `omega` with the transient slip (backward Euler in `omega`, see the
/// [module documentation](self)). Stable for every `dt`; the brake holds the wheel at
/// rest and never reverses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinWheel<M> {
    wheel: Wheel<M>,
    inertia: f64,
    radius: f64,
    omega: f64,
}

impl<M: TractionModel> SpinWheel<M> {
    /// `wheel` with spin inertia `inertia` \[mass x length^2\], effective rolling radius
    /// `radius` \[length\] and the spin rate `omega` [rad/time] to start from.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] unless `inertia` and `radius` are finite and positive and
    /// `omega` finite.
    pub fn new(wheel: Wheel<M>, inertia: f64, radius: f64, omega: f64) -> Result<Self, Error> {
        positive("inertia", "the wheel inertia must be positive", inertia)?;
        WheelMotion::new(0.0, 0.0, omega, radius).check()?;
        Ok(Self {
            wheel,
            inertia,
            radius,
            omega,
        })
    }

    /// The spin rate [rad/time].
    #[must_use]
    pub const fn omega(&self) -> f64 {
        self.omega
    }

    /// Set the spin rate (checked by the next step).
    pub fn set_omega(&mut self, omega: f64) {
        self.omega = omega;
    }

    /// The wheel (model, transient state).
    #[must_use]
    pub const fn wheel(&self) -> &Wheel<M> {
        &self.wheel
    }

    /// The wheel, to set its transient state.
    pub fn wheel_mut(&mut self) -> &mut Wheel<M> {
        &mut self.wheel
    }

    /// The spin inertia.
    #[must_use]
    pub const fn inertia(&self) -> f64 {
        self.inertia
    }

    /// The effective rolling radius.
    #[must_use]
    pub const fn radius(&self) -> f64 {
        self.radius
    }
}

/// The public methods of the model types with a kernel (the registry's closed forms and
/// `AnyModel`).
macro_rules! spin_methods {
    () => {
        /// Advance the spin and the transient slip over `dt` \[time\] with the
        /// wheel-centre velocity `(vx, vy)` [length/time], the load `fz` and the torques
        /// held (see the [module documentation](self)). The state (spin and transient
        /// slip) changes only when the step succeeds.
        ///
        /// # Errors
        /// As [`Wheel::step`]; a derivative that is not finite.
        pub fn step(
            &mut self,
            dt: f64,
            vx: f64,
            vy: f64,
            fz: f64,
            torques: Torques,
        ) -> Result<SpinStep, Error> {
            spin_step(self, dt, vx, vy, fz, torques)
        }
    };
}

impl<M: ContactModel> SpinWheel<ClosedForm<M>> {
    spin_methods!();
}

impl SpinWheel<AnyModel> {
    spin_methods!();
}

/// The step Jacobian of the model types with a kernel (feature `derivatives`).
#[cfg(feature = "derivatives")]
macro_rules! jacobian_methods {
    () => {
        /// [`step`](Wheel::step) (the same result, bit for bit) and its Jacobian
        /// `d(Fx, Fy, Mz)/d(vx, vy, omega, Fz)` ([`StepJacobian`]). At `vx = 0` the
        /// derivatives with respect to `vx` are the right-hand ones (`|vx|` enters the
        /// relaxation); where a slip is clamped (lock, 90 deg) its derivative is zero.
        ///
        /// # Errors
        /// As [`step`](Wheel::step); with load dependence on
        /// ([`with_load`](Wheel::with_load)) [`DomainError::Undefined`] (the tire's
        /// change with `Fz` is not differentiated), nothing changed.
        pub fn step_with_jacobian(
            &mut self,
            dt: f64,
            motion: &WheelMotion,
            fz: f64,
        ) -> Result<(WheelStep, StepJacobian), Error> {
            step_with_jacobian(self, dt, motion, fz)
        }
    };
}

#[cfg(feature = "derivatives")]
impl<M: ContactModel> Wheel<ClosedForm<M>> {
    jacobian_methods!();
}

#[cfg(feature = "derivatives")]
impl Wheel<AnyModel> {
    jacobian_methods!();
}

/// One step of [`relax`](crate::sim::transient::relax) from the deflection `rho` with
/// the length `sigma`: `(d s1/d vc, d s1/d speed)`, the second right-hand at
/// `speed = 0`.
fn relax_partials(rho: f64, vc: f64, speed: f64, sigma: f64, dt: f64) -> (f64, f64) {
    let inv = 1.0 / sigma;
    let s = rho * inv;
    let h = dt * inv;
    let z = speed * h;
    if z > 0.0 {
        // s1 = s e^-z + (vc / speed)(1 - e^-z); with em1 = e^-z - 1:
        // d/dvc = -em1 / speed, d/dspeed = -h s e^-z + vc h^2 g(z),
        // g(z) = (e^-z (1 + z) - 1) / z^2 (series below 1e-3: no cancellation).
        let em1 = libm::expm1(-z);
        let g = if z < 1e-3 {
            -0.5 + z * (1.0 / 3.0 - z * (1.0 / 8.0 - z / 30.0))
        } else {
            (em1 + z * (1.0 + em1)) / (z * z)
        };
        (-em1 / speed, -h * s * (1.0 + em1) + vc * h * h * g)
    } else {
        (h, -h * s - 0.5 * vc * h * h)
    }
}

/// `(d/dvc, d/d|vx|)` of the low-speed damping slip
/// ([`LowSpeed::damping_slip`]).
fn damping_partials(low: &LowSpeed, vx: f64, vc: f64) -> (f64, f64) {
    let (vl, d) = (low.speed(), low.damping());
    if vx.abs() >= vl || d == 0.0 {
        return (0.0, 0.0);
    }
    let r = core::f64::consts::PI * vx.abs() / vl;
    let fade = 0.5 * (1.0 + libm::cos(r));
    (
        d * fade / vl,
        -d * vc / vl * 0.5 * core::f64::consts::PI * libm::sin(r) / vl,
    )
}

/// The derivatives of the evaluated body slips with respect to the motion (the spin
/// update reads only `sx_omega`, the step Jacobian all).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(not(feature = "derivatives"), allow(dead_code))]
struct SlipPartials {
    sx_vx: f64,
    sx_omega: f64,
    sy_vx: f64,
    sy_vy: f64,
}

fn slip_partials<M: TractionModel>(
    wheel: &Wheel<M>,
    a: &Advanced,
    dt: f64,
    motion: &WheelMotion,
) -> SlipPartials {
    let (vcx, vcy) = motion.slip_velocity();
    let speed = motion.vx.abs();
    // d|vx|/dvx, right-hand at 0.
    let sign = if motion.vx < 0.0 { -1.0 } else { 1.0 };
    let rho = wheel.deflection();
    let (sx_vc, sx_speed) = if a.clamped.sx {
        (0.0, 0.0)
    } else {
        relax_partials(rho.0, vcx, speed, a.sigma.0, dt)
    };
    let (sy_vc, sy_speed) = relax_partials(rho.1, vcy, speed, a.sigma.1, dt);
    let low = wheel.low_speed();
    let (dx_vc, dx_speed) = damping_partials(low, motion.vx, vcx);
    let (dy_vc, dy_speed) = damping_partials(low, motion.vx, vcy);
    SlipPartials {
        sx_vx: sx_vc + dx_vc + sign * (sx_speed + dx_speed),
        sx_omega: -motion.rolling_radius * (sx_vc + dx_vc),
        sy_vx: sign * (sy_speed + dy_speed),
        sy_vy: sy_vc + dy_vc,
    }
}

/// Wheel-frame derivatives of one output with respect to the body slips `(sx, sy)`, the
/// load, the speed and `vx` through the direction blend's weight.
#[derive(Debug, Clone, Copy, Default)]
#[cfg_attr(not(feature = "derivatives"), allow(dead_code))]
struct ForceGradient {
    sx: f64,
    sy: f64,
    fz: f64,
    v: f64,
    vx: f64,
}

/// The model-frame derivatives of `(Fx, Fy, Mz)` with respect to `(sx, alpha, Fz, V)`
/// at an operating point (`None` for the moment of a model without one).
type PointDerivatives = [Option<[f64; 4]>; 3];

/// The derivatives of [`evaluate_wheel_with`]'s forces (`f` its result at `slip` with
/// `offsets`) from the model-frame ones `derivatives` gives at each direction's operating
/// point (the ply steer and the camber included); with `full = false` the blend weight's
/// derivative (with respect to `vx`) is left out. The conicity force `c Fz xi_a/L` enters
/// the values but not the slopes (the models give no derivative of `xi_a/L`).
#[allow(clippy::too_many_arguments)]
fn wheel_force_gradients<M: TractionModel>(
    model: &M,
    slip: BodySlip,
    f: &WheelForces,
    offsets: &Offsets,
    vx: f64,
    blend_speed: f64,
    full: bool,
    derivatives: impl Fn(&OperatingPoint) -> Result<PointDerivatives, Error>,
) -> Result<[Option<ForceGradient>; 3], Error> {
    let blend = blend_speed > 0.0 && vx.abs() < blend_speed;
    let mut slip = slip;
    let mut sx_free = true;
    if blend && slip.sx.abs() > 1.0 {
        slip.sx = slip.sx.clamp(-1.0, 1.0);
        sx_free = false;
    }
    // One direction `s`: the derivatives of `s F(op(s slip))` (`Mz` not turned).
    let direction = |s: f64| -> Result<[Option<ForceGradient>; 3], Error> {
        // The point the evaluation took, clamped as there (ply steer and camber included).
        let mut clamped = Clamped::default();
        let op = model_point(slip, s, f.op.fz, f.op.v, offsets, &mut clamped);
        let cx = !sx_free || clamped.sx;
        let mut dalpha = if clamped.alpha {
            0.0
        } else {
            1.0 / (1.0 + slip.sy * slip.sy)
        };
        // With the camber's equivalent slip angle of a0 = atan(s sy) + ply steer, op.sx =
        // s sx and camber s g: d alpha/d sy gains its d/d a0, and alpha depends on sx
        // (frame factors s s = 1 as for the slips).
        let mut dalpha_dsx = 0.0;
        if offsets.camber != 0.0 && offsets.camber_slip != 0.0 && !clamped.alpha {
            let a0 = libm::atan(s * slip.sy) + offsets.ply_steer;
            let slopes = EquivalentSlipSlopes::at(
                a0,
                op.sx,
                s * offsets.camber,
                offsets.camber_slip,
                op.alpha,
            );
            dalpha *= slopes.alpha;
            if !cx {
                dalpha_dsx = slopes.sx;
            }
        }
        let dsx = if cx { 0.0 } else { 1.0 };
        let g = |d: Option<[f64; 4]>, moment: bool| {
            let d = d.unwrap_or_default();
            // Forces turn with the frame (factor s), the moment does not; op.sx = s sx
            // and alpha = atan(s sy) add a factor s each.
            let k = if moment { s } else { 1.0 };
            ForceGradient {
                sx: k * (d[0] * dsx + d[1] * dalpha_dsx),
                sy: k * d[1] * dalpha,
                fz: k * s * d[2],
                v: k * s * d[3],
                vx: 0.0,
            }
        };
        let [mut fx, fy, mz] = derivatives(&op)?;
        // The rolling resistance -f_r Fz (model frame).
        if let Some(d) = fx.as_mut() {
            d[2] -= offsets.rolling_resistance;
        }
        Ok([
            Some(g(fx, false)),
            Some(g(fy, false)),
            mz.map(|m| g(Some(m), true)),
        ])
    };
    if !blend {
        return direction(if vx < 0.0 { -1.0 } else { 1.0 });
    }
    let w = 0.5 * (1.0 + vx / blend_speed);
    let (fw, rw) = (direction(1.0)?, direction(-1.0)?);
    // The two evaluations again for d/dw (the result holds only their blend).
    let mut values = [None; 3];
    if full {
        let (fz, v) = (f.op.fz, f.op.v);
        let forward = evaluate_wheel_with(model, slip, fz, v, 1e300, 0.0, offsets)?;
        let reverse = evaluate_wheel_with(model, slip, fz, v, -1e300, 0.0, offsets)?;
        let (a, b) = (forward.traction, reverse.traction);
        values = [
            Some(a.fx - b.fx),
            Some(a.fy - b.fy),
            a.mz.zip(b.mz).map(|(x, y)| x - y),
        ];
    }
    let mut out = [None; 3];
    for k in 0..3 {
        if let (Some(a), Some(b)) = (fw[k], rw[k]) {
            let mix = |x: f64, y: f64| w * x + (1.0 - w) * y;
            out[k] = Some(ForceGradient {
                sx: mix(a.sx, b.sx),
                sy: mix(a.sy, b.sy),
                fz: mix(a.fz, b.fz),
                v: mix(a.v, b.v),
                vx: values[k].map_or(0.0, |d| 0.5 * d / blend_speed),
            });
        }
    }
    Ok(out)
}

#[cfg(feature = "derivatives")]
fn step_with_jacobian<M: Kernel + TractionModel>(
    wheel: &mut Wheel<M>,
    dt: f64,
    motion: &WheelMotion,
    fz: f64,
) -> Result<(WheelStep, StepJacobian), Error> {
    check_step(dt, motion)?;
    if !wheel.load().is_off() {
        return Err(Error::OutOfDomain {
            model: wheel.model().name(),
            reason: DomainError::Undefined(
                "the step Jacobian needs load dependence off (the tire's change with Fz is not differentiated)",
            ),
        });
    }
    let v_low = wheel.low_speed().speed();
    let model = wheel.model();
    let sigma = wheel.lengths();
    let a = wheel.advance(model.tire(), sigma, dt, motion);
    let v = motion.speed();
    let offsets = wheel.offsets(motion, model.tire());
    let f = evaluate_wheel_with(model, a.slip, fz, v, motion.vx, v_low, &offsets)?;
    let g = wheel_force_gradients(model, a.slip, &f, &offsets, motion.vx, v_low, true, |op| {
        let j = input_jacobian(model, op)?;
        let a = |x: crate::derivatives::InputGradient| [x.sx, x.alpha, x.fz, x.v];
        Ok([Some(a(j.fx)), Some(a(j.fy)), j.mz.map(a)])
    })?;
    let p = slip_partials(wheel, &a, dt, motion);
    let (dv_dvx, dv_dvy) = if v > 0.0 {
        (motion.vx / v, motion.vy / v)
    } else {
        (0.0, 0.0)
    };
    let chain = |d: ForceGradient| StepGradient {
        vx: d.sx * p.sx_vx + d.sy * p.sy_vx + d.v * dv_dvx + d.vx,
        vy: d.sy * p.sy_vy + d.v * dv_dvy,
        omega: d.sx * p.sx_omega,
        fz: d.fz,
    };
    let jacobian = StepJacobian {
        fx: g[0].map(chain).unwrap_or_default(),
        fy: g[1].map(chain).unwrap_or_default(),
        mz: g[2].map(chain),
    };
    Ok((wheel.commit(fz, &a, &f), jacobian))
}

fn spin_step<M: Kernel + TractionModel>(
    spin: &mut SpinWheel<M>,
    dt: f64,
    vx: f64,
    vy: f64,
    fz: f64,
    torques: Torques,
) -> Result<SpinStep, Error> {
    let (inertia, radius, omega0) = (spin.inertia, spin.radius, spin.omega);
    check_step(dt, &WheelMotion::new(vx, vy, omega0, radius))?;
    let wheel = &spin.wheel;
    let v_low = wheel.low_speed().speed();
    let (drive, capacity) = (torques.drive, torques.brake);
    let (a, f, omega, brake, held, iterations, dfx_dvx) =
        wheel.with_model(fz, |model, sigma| {
            let mut omega = omega0;
            let mut iterations = 0;
            loop {
                let motion = WheelMotion::new(vx, vy, omega, radius);
                let a = wheel.advance(model.tire(), sigma, dt, &motion);
                let offsets = wheel.offsets(&motion, model.tire());
                let f =
                    evaluate_wheel_with(model, a.slip, fz, motion.speed(), vx, v_low, &offsets)?;
                iterations += 1;
                if dt == 0.0 {
                    // No time passes: the spin stays, the brake holds a wheel at rest.
                    return Ok((a, f, omega, 0.0, omega == 0.0, iterations, 0.0));
                }
                let g =
                    wheel_force_gradients(model, a.slip, &f, &offsets, vx, v_low, true, |op| {
                        let d = slopes(model, op)?;
                        // (sx, alpha, V) -> (sx, alpha, Fz, V); Fz is held.
                        Ok(d.map(|d| d.map(|[sx, alpha, v]| [sx, alpha, 0.0, v])))
                    })?;
                let p = slip_partials(wheel, &a, dt, &motion);
                let slope = |k: usize| g[k].map(|d| d.sx * p.sx_omega);
                // The falling part of the force curve (dFx/domega < 0) is left explicit:
                // its growth is the wheel's own (locking) instability, not the scheme's.
                let k_fx = slope(0).unwrap_or(0.0).max(0.0);
                // Linearised: (I/dt + Re k) omega1 = I omega0/dt + Re k omega + T - Re Fx - B.
                let stiffness = inertia / dt + radius * k_fx;
                let free =
                    inertia * omega0 / dt + radius * k_fx * omega + drive - radius * f.traction.fx;
                let (next, brake, held) = if free.abs() <= capacity {
                    (0.0, free, true)
                } else {
                    let b = capacity.copysign(free);
                    ((free - b) / stiffness, b, false)
                };
                let scale = next.abs().max(omega.abs()) + v_low / radius;
                if (next - omega).abs() <= 1e-12 * scale || iterations >= MAX_SPIN_ITERATIONS {
                    // The forces of this linearisation at `next`, and the state there.
                    let dw = next - omega;
                    let lin = |x: f64, k: Option<f64>| x + k.unwrap_or(0.0) * dw;
                    let t = f.traction;
                    let traction = Traction {
                        fx: t.fx + k_fx * dw,
                        fy: lin(t.fy, slope(1)),
                        mz: t.mz.map(|m| lin(m, slope(2))),
                        ..t
                    };
                    // dFx/dvx with the spin held, then with the spin solved (unless held):
                    // domega1/dvx = -Re (dFx/dvx) / stiffness.
                    let speed = motion.speed();
                    let dv_dvx = if speed > 0.0 { vx / speed } else { 0.0 };
                    let dfx_dvx = g[0].map_or(0.0, |d| {
                        let partial = d.sx * p.sx_vx + d.sy * p.sy_vx + d.v * dv_dvx + d.vx;
                        if held {
                            partial
                        } else {
                            partial * (inertia / dt) / stiffness
                        }
                    });
                    let motion = WheelMotion::new(vx, vy, next, radius);
                    let a = wheel.advance(model.tire(), sigma, dt, &motion);
                    let f = WheelForces { traction, ..f };
                    return Ok((a, f, next, brake, held, iterations, dfx_dvx));
                }
                omega = next;
            }
        })?;
    let step = spin.wheel.commit(fz, &a, &f);
    spin.omega = omega;
    Ok(SpinStep {
        step,
        omega,
        brake_torque: brake,
        held,
        iterations,
        dfx_dvx,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::transient::Relaxation;
    use crate::{TireParams, MODEL_NAMES};

    const R: f64 = 0.3;
    const FZ: f64 = 3924.0;
    /// The low-speed damping gain of the quarter car.
    const DAMPING: f64 = 0.05;

    fn wheel(name: &str, damping: f64) -> Wheel<AnyModel> {
        let model = AnyModel::from_name(name, TireParams::fr70_14_si()).unwrap();
        Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, damping).unwrap(),
        )
    }

    /// A quarter car (400 kg) braking from `v0` with the capacity `brake`, at steps `dt`:
    /// the speed and spin every `dt` up to `t_end`.
    fn quarter_car(
        name: &str,
        dt: f64,
        v0: f64,
        torques: Torques,
        t_end: f64,
    ) -> Vec<(f64, f64, f64)> {
        let mut spin = SpinWheel::new(wheel(name, DAMPING), 1.2, R, v0 / R).unwrap();
        let mut v = v0;
        let mut out = Vec::new();
        let n = (t_end / dt).round() as usize;
        for _ in 0..n {
            let s = spin.step(dt, v, 0.0, FZ, torques).unwrap();
            // The brake opposes the spin it leaves, or holds the wheel at rest.
            assert!(
                if s.held {
                    s.omega == 0.0 && s.brake_torque.abs() <= torques.brake()
                } else {
                    s.brake_torque * s.omega >= 0.0 && s.brake_torque.abs() == torques.brake()
                },
                "{name} {dt}: {s:?}"
            );
            v += dt * s.step.traction.fx / 400.0;
            out.push((v, s.omega, s.step.traction.fx));
        }
        out
    }

    /// With the camber's equivalent slip angle (the laws' `camber_slip`), the slip slopes
    /// of the wheel's forces equal central differences of the wheel evaluation, forward,
    /// reversed and in the blend through `vx = 0`.
    #[cfg(feature = "derivatives")]
    #[test]
    fn camber_slopes_are_central_differences() {
        let offsets = Offsets {
            camber: 0.04,
            ply_steer: 0.003,
            conicity: 0.0,
            rolling_resistance: 0.012,
            camber_slip: 0.02,
        };
        for name in MODEL_NAMES {
            let model = AnyModel::from_name(name, TireParams::fr70_14_si()).unwrap();
            for (sx, sy, vx) in [
                (0.03, 0.02, 20.0f64),
                (-0.05, -0.04, 15.0),
                (0.02, 0.03, -10.0),
                (0.01, 0.01, 0.2),
            ] {
                let slip = BodySlip { sx, sy };
                let eval = |slip: BodySlip| {
                    let t = evaluate_wheel_with(&model, slip, FZ, vx.abs(), vx, 0.5, &offsets)
                        .unwrap()
                        .traction;
                    [t.fx, t.fy, t.mz.unwrap_or(0.0)]
                };
                let f = evaluate_wheel_with(&model, slip, FZ, vx.abs(), vx, 0.5, &offsets).unwrap();
                let g = wheel_force_gradients(&model, slip, &f, &offsets, vx, 0.5, false, |op| {
                    let j = input_jacobian(&model, op)?;
                    let a = |x: crate::derivatives::InputGradient| [x.sx, x.alpha, x.fz, x.v];
                    Ok([Some(a(j.fx)), Some(a(j.fy)), j.mz.map(a)])
                })
                .unwrap();
                let h = 1e-7;
                for (k, shift) in [(0, (h, 0.0)), (1, (0.0, h))] {
                    let plus = eval(BodySlip {
                        sx: sx + shift.0,
                        sy: sy + shift.1,
                    });
                    let minus = eval(BodySlip {
                        sx: sx - shift.0,
                        sy: sy - shift.1,
                    });
                    for out in 0..3 {
                        let Some(grad) = g[out] else { continue };
                        let exact = if k == 0 { grad.sx } else { grad.sy };
                        let fd = (plus[out] - minus[out]) / (2.0 * h);
                        assert!(
                            (fd - exact).abs() <= 1e-5 * (1.0 + exact.abs()),
                            "{name} {sx} {sy} {vx} slip {k} output {out}: {exact} vs {fd}"
                        );
                    }
                }
            }
        }
    }

    #[cfg(feature = "derivatives")]
    #[test]
    fn the_step_jacobian_is_central_differences() {
        let motions = [
            WheelMotion::new(20.0, 0.7, 20.0 * 0.95 / R, R),
            WheelMotion::new(12.0, -1.0, 12.0 * 1.1 / R, R),
            WheelMotion::new(0.3, 0.05, 0.2 / R, R),
            WheelMotion::new(-6.0, 0.4, -6.0 * 0.9 / R, R),
        ];
        for name in MODEL_NAMES {
            for m in motions {
                let mut w = wheel(name, 0.05);
                for _ in 0..20 {
                    w.step(2e-3, &m, FZ).unwrap();
                }
                let (step, j) = w.clone().step_with_jacobian(2e-3, &m, FZ).unwrap();
                assert_eq!(step, w.clone().step(2e-3, &m, FZ).unwrap(), "{name}");
                let f = |m: WheelMotion, fz: f64| {
                    let t = w.clone().step(2e-3, &m, fz).unwrap().traction;
                    [t.fx, t.fy, t.mz.unwrap_or(0.0)]
                };
                type Get = fn(&StepGradient) -> f64;
                let cases: [(f64, Get); 4] = [
                    (1e-6, |g| g.vx),
                    (1e-6, |g| g.vy),
                    (1e-5, |g| g.omega),
                    (1e-3, |g| g.fz),
                ];
                for (k, (h, get)) in cases.iter().enumerate() {
                    let shift = |d: f64| {
                        let mut p = m;
                        let mut fz = FZ;
                        match k {
                            0 => p.vx += d,
                            1 => p.vy += d,
                            2 => p.omega += d,
                            _ => fz += d,
                        }
                        f(p, fz)
                    };
                    let (a, b) = (shift(*h), shift(-*h));
                    let grads = [Some(j.fx), Some(j.fy), j.mz];
                    for out in 0..3 {
                        let Some(g) = grads[out] else { continue };
                        let fd = (a[out] - b[out]) / (2.0 * h);
                        let exact = get(&g);
                        assert!(
                            (fd - exact).abs() <= 1e-5 * (1.0 + exact.abs()),
                            "{name} {m:?} input {k} output {out}: {exact} vs {fd}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn large_steps_follow_a_small_step_reference() {
        // Braking from 20 m/s with 800 N m: speed after 2 s at 20, 10 and 5 ms against
        // 0.1 ms steps.
        let brake = Torques::new(0.0, 800.0).unwrap();
        for name in MODEL_NAMES {
            let reference = quarter_car(name, 1e-4, 20.0, brake, 2.0);
            let (v_ref, _, _) = *reference.last().unwrap();
            for dt in [0.005, 0.01, 0.02] {
                let run = quarter_car(name, dt, 20.0, brake, 2.0);
                let (v, _, _) = *run.last().unwrap();
                assert!(
                    (v - v_ref).abs() < 0.05 * v_ref.abs(),
                    "{name} {dt}: {v} vs {v_ref}"
                );
            }
        }
    }

    #[test]
    fn every_step_up_to_20_ms_comes_to_rest_and_the_brake_never_reverses() {
        for name in MODEL_NAMES {
            for dt in [0.005, 0.01, 0.02] {
                for (v0, torque) in [
                    (30.0, 1000.0),
                    (30.0, 3000.0),
                    (20.0, 600.0),
                    (20.0, 3000.0),
                ] {
                    let brake = Torques::new(0.0, torque).unwrap();
                    let run = quarter_car(name, dt, v0, brake, 9.0);
                    // At rest for the last second, wheel held.
                    let tail = &run[run.len() - (1.0 / dt) as usize..];
                    for &(v, w, fx) in tail {
                        assert!(
                            v.abs() < 1e-3 && w == 0.0,
                            "{name} {dt} {v0} {torque}: {v} {w} {fx}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn drive_off_pushes_forwards_and_the_brake_holds_a_weaker_drive() {
        for name in MODEL_NAMES {
            let run = quarter_car(name, 0.02, 0.0, Torques::new(300.0, 0.0).unwrap(), 3.0);
            assert!(run.iter().all(|&(_, _, fx)| fx >= 0.0), "{name}");
            assert!(run.last().unwrap().0 > 5.0, "{name}");
            // Stiction: 300 N m of drive against 400 N m of brake capacity, at rest.
            let held = quarter_car(name, 0.02, 0.0, Torques::new(300.0, 400.0).unwrap(), 1.0);
            assert!(held.iter().all(|&(v, w, _)| w == 0.0 && v == 0.0), "{name}");
        }
    }

    #[test]
    fn the_vehicle_slope_is_central_differences() {
        for name in MODEL_NAMES {
            for (v, omega, brake) in [
                (20.0, 20.0 * 0.97 / R, 200.0),
                (10.0, 0.0, 3000.0),
                (0.2, 0.5, 0.0),
            ] {
                let mut spin = SpinWheel::new(wheel(name, 0.2), 1.2, R, omega).unwrap();
                let t = Torques::new(0.0, brake).unwrap();
                for _ in 0..3 {
                    spin.step(0.01, v, 0.0, FZ, t).unwrap();
                    spin.set_omega(omega);
                }
                let s = spin.clone().step(0.01, v, 0.0, FZ, t).unwrap();
                let h = 1e-6;
                let fx = |v: f64| {
                    spin.clone()
                        .step(0.01, v, 0.0, FZ, t)
                        .unwrap()
                        .step
                        .traction
                        .fx
                };
                let fd = (fx(v + h) - fx(v - h)) / (2.0 * h);
                assert!(
                    (fd - s.dfx_dvx).abs() <= 1e-4 * (1.0 + fd.abs()),
                    "{name} {v}: {} vs {fd}",
                    s.dfx_dvx
                );
            }
        }
    }

    #[test]
    fn the_operating_range_laws_and_offsets_reach_the_spin_step() {
        use crate::types::range::{OperatingRange, RangeLaws};
        let mut laws = RangeLaws::fr70_14_si();
        laws.ply_steer = 0.002;
        laws.conicity = 0.01;
        let fz = 1.3 * laws.reference_load;
        let ranged = |name: &str| wheel(name, DAMPING).with_load(OperatingRange::Laws(laws));
        for name in MODEL_NAMES {
            // Free rolling at 15 m/s: the SpinWheel settles its spin, then a Wheel held at
            // that spin settles to the same forces (the laws' tyre at this load, the ply
            // steer and the conicity: a lateral force without a slip angle).
            let mut spin = SpinWheel::new(ranged(name), 1.2, R, 15.0 / R).unwrap();
            let mut s = spin.step(1e-3, 15.0, 0.0, fz, Torques::default()).unwrap();
            for _ in 0..3000 {
                s = spin.step(1e-3, 15.0, 0.0, fz, Torques::default()).unwrap();
            }
            let mut plain = ranged(name);
            let m = WheelMotion::new(15.0, 0.0, s.omega, R);
            let mut w = plain.step(1e-3, &m, fz).unwrap();
            for _ in 0..3000 {
                w = plain.step(1e-3, &m, fz).unwrap();
            }
            let (a, b) = (s.step.traction, w.traction);
            assert!(a.fy.abs() > 1e-3 * fz, "{name}: {a:?}");
            assert!((a.fy - b.fy).abs() <= 1e-9 * fz, "{name}: {a:?} vs {b:?}");
            assert!((a.fx - b.fx).abs() <= 1e-9 * fz, "{name}: {a:?} vs {b:?}");
            // Without the offsets the same wheel rolls straight.
            let mut off = SpinWheel::new(wheel(name, DAMPING), 1.2, R, 15.0 / R).unwrap();
            let o = off.step(1e-3, 15.0, 0.0, fz, Torques::default()).unwrap();
            assert!(o.step.traction.fy.abs() < 1e-9 * fz, "{name}: {o:?}");
        }
    }

    #[test]
    fn bad_inputs_are_errors_and_change_nothing() {
        assert!(Torques::new(0.0, -1.0).is_err());
        assert!(Torques::new(f64::NAN, 1.0).is_err());
        assert!(SpinWheel::new(wheel("goodyear", 0.05), 0.0, R, 0.0).is_err());
        assert!(SpinWheel::new(wheel("goodyear", 0.05), 1.0, -R, 0.0).is_err());
        let mut s = SpinWheel::new(wheel("goodyear", 0.05), 1.2, R, 10.0).unwrap();
        let before = s;
        assert!(s.step(f64::NAN, 3.0, 0.0, FZ, Torques::default()).is_err());
        assert!(s.step(0.01, 3.0, 0.0, -1.0, Torques::default()).is_err());
        assert_eq!(s, before);
    }
}
