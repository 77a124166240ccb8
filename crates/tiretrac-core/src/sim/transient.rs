//! Transient slip: first-order relaxation of the slips, a low-speed treatment, and a
//! stateful wheel stepped by a simulator ([`Wheel::step`]).
//!
//! The state is the pair of transient body-frame slips `(sx', sy')` ([`TransientSlip`]),
//! the contact deflections divided by the relaxation lengths. Over a travel distance
//! `ds = |vx| dt` they follow the kinematic slips with the lag of a first-order system
//! (Pacejka's single-contact-point transient model, in the report's slip variables):
//!
//! ```text
//! sigma_x dsx'/dt + |vx| sx' = Vcx,     sigma_y dsy'/dt + |vx| sy' = Vcy
//! ```
//!
//! which is regular at `vx = 0` (the slips then integrate the slip velocity: the tyre
//! acts as a spring at standstill). [`relax`] updates it exactly for inputs held over the
//! step, so it is stable for every `dt`. The relaxation lengths come from the tire's
//! own stiffnesses ([`Relaxation::FromTire`]: `sigma = L/2 + C/K`) or are given, and are
//! scaled with the secant stiffness of the force curve so that the deflection stays
//! proportional to the force once the contact slides. Below a speed `v_low`
//! ([`LowSpeed`]) a damping slip fading out with a half cosine is added and the two
//! travel directions are blended ([`evaluate_wheel`](crate::sim::wheel::evaluate_wheel)), so that a wheel and a vehicle
//! come to rest without limit cycle or sign chatter.
//!
//! A quarter car braking (the README's example):
//!
//! ```
//! use tiretrac_core::{HsriNbs3, sim::transient::LowSpeed, sim::transient::Relaxation, TireParams, Wheel, WheelMotion};
//!
//! let model = HsriNbs3::new(TireParams::fr70_14_si());
//! let mut wheel = Wheel::new(model, Relaxation::FromTire, LowSpeed::new(0.5, 0.05)?);
//! let (mass, inertia, radius, fz, dt) = (400.0, 1.2, 0.3, 3924.0, 1e-3);
//! let (mut v, mut omega) = (30.0, 100.0);
//! for _ in 0..1000 {
//!     let step = wheel.step(dt, &WheelMotion::new(v, 0.0, omega, radius), fz)?;
//!     v += dt * step.traction.fx / mass;                   // wheel-frame force on the tyre
//!     omega -= dt * (step.traction.fx * radius + 800.0) / inertia; // 800 N m brake
//! }
//! # Ok::<(), tiretrac_core::Error>(())
//! ```
//!
//! Derivation and references: `docs/derivations/08-simulator.md`.

use crate::models::model::TractionModel;
use crate::sim::saturation::Clamped;
use crate::sim::wheel::{
    evaluate_wheel_with, BodySlip, Direction, Offsets, WheelForces, WheelMotion, KINEMATICS,
};
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::params::TireParams;
use crate::types::range::OperatingRange;
use crate::types::traction::Traction;

/// Relaxation lengths `(sigma_x, sigma_y)` \[length\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationLengths {
    /// `sigma_x` \[length\]: longitudinal relaxation length.
    pub longitudinal: f64,
    /// `sigma_y` \[length\]: lateral relaxation length.
    pub lateral: f64,
}

impl RelaxationLengths {
    /// Validated relaxation lengths.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless both are finite and positive
    /// (within `1e-100..1e100`).
    pub fn new(longitudinal: f64, lateral: f64) -> Result<Self, Error> {
        for (field, value) in [
            ("relaxation_length_x", longitudinal),
            ("relaxation_length_y", lateral),
        ] {
            if !(value.is_finite()
                && (1.0 / crate::types::operating::MAX_MAGNITUDE
                    ..=crate::types::operating::MAX_MAGNITUDE)
                    .contains(&value))
            {
                return Err(Error::InvalidParameter {
                    field,
                    value,
                    requirement: "finite and positive (within 1e-100..1e100)",
                });
            }
        }
        Ok(Self {
            longitudinal,
            lateral,
        })
    }

    /// The relaxation lengths of brush theory with elastic carcass:
    /// `sigma_x = L/2 + Cs/Kx`, `sigma_y = L/2 + Calpha/Ky` (rigid carcass: `L/2`).
    ///
    /// `L/2` is the tread's own lag (the force of a brush contact with a rigid base builds
    /// up over the contact length; a first-order lag with the same initial slope has
    /// `sigma = L/2`); `C/K` is the carcass spring in series with the tread, whose slip
    /// stiffness is `C`. Derivation: `docs/derivations/08-simulator.md`.
    #[must_use]
    pub fn from_tire(tire: &TireParams) -> Self {
        let half = 0.5 * tire.contact_length();
        Self {
            longitudinal: half + tire.braking_stiffness() / tire.carcass_stiffness_x(),
            lateral: half + tire.cornering_stiffness() / tire.carcass_stiffness_y(),
        }
    }
}

/// Where a [`Wheel`] takes its relaxation lengths from.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Relaxation {
    /// [`RelaxationLengths::from_tire`] of the tire in use (follows the load when load
    /// dependence is on).
    FromTire,
    /// Given lengths.
    Given(RelaxationLengths),
}

impl Relaxation {
    /// The lengths for `tire`.
    #[must_use]
    pub fn lengths(&self, tire: &TireParams) -> RelaxationLengths {
        match self {
            Relaxation::FromTire => RelaxationLengths::from_tire(tire),
            Relaxation::Given(l) => *l,
        }
    }
}

/// The low-speed treatment of a [`Wheel`].
///
/// Below `speed` (`v_low` [length/time]) the wheel
/// * adds a damping slip `damping * fade(|vx|) * (Vcx, Vcy) / v_low` to the transient
///   slips, with `fade = (1 + cos(pi |vx| / v_low)) / 2` (1 at rest, 0 from `v_low` on;
///   the form of MF-Tyre's low-speed damping), which damps the tyre spring at standstill;
/// * blends the forward and the reversed evaluation ([`evaluate_wheel`](crate::sim::wheel::evaluate_wheel)), so the force is
///   continuous through `vx = 0`.
///
/// Above `v_low` nothing changes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowSpeed {
    speed: f64,
    damping: f64,
}

impl LowSpeed {
    /// A low-speed treatment below `speed` [length/time] with damping gain `damping` [-]
    /// (the slip added at standstill by a slip velocity of `speed`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `speed` is finite and positive and `damping`
    /// finite and non-negative.
    pub fn new(speed: f64, damping: f64) -> Result<Self, Error> {
        if !(speed.is_finite() && speed > 0.0 && speed <= crate::types::operating::MAX_MAGNITUDE) {
            return Err(Error::InvalidParameter {
                field: "low_speed",
                value: speed,
                requirement: "finite and positive",
            });
        }
        if !(damping.is_finite()
            && (0.0..=crate::types::operating::MAX_MAGNITUDE).contains(&damping))
        {
            return Err(Error::InvalidParameter {
                field: "low_speed_damping",
                value: damping,
                requirement: "finite and non-negative",
            });
        }
        Ok(Self { speed, damping })
    }

    /// `v_low` [length/time].
    #[must_use]
    pub const fn speed(&self) -> f64 {
        self.speed
    }

    /// The damping gain [-].
    #[must_use]
    pub const fn damping(&self) -> f64 {
        self.damping
    }

    /// The damping slip added at wheel-frame longitudinal velocity `vx` for the slip
    /// velocity `vc` [length/time]: `damping fade(|vx|) vc / v_low`.
    #[inline]
    #[must_use]
    pub fn damping_slip(&self, vx: f64, vc: f64) -> f64 {
        if vx.abs() >= self.speed || self.damping == 0.0 {
            return 0.0;
        }
        let r = vx.abs() / self.speed;
        let fade = 0.5 * (1.0 + libm::cos(core::f64::consts::PI * r));
        self.damping * fade * vc / self.speed
    }
}

/// The transient body-frame slips `(sx', sy')` [-]: the state of a [`Wheel`].
/// In steady state they equal the kinematic slips `(Vcx, Vcy) / |vx|`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TransientSlip {
    /// `sx'` [-]: transient longitudinal slip (forward braking positive).
    pub sx: f64,
    /// `sy'` [-]: transient lateral slip (`tan alpha'`).
    pub sy: f64,
}

/// One exact step of `sigma ds/dt + speed s = vc` over `dt` with `vc`, `speed` held:
/// `s e^(-z) + (vc dt / sigma) (1 - e^(-z)) / z`, `z = speed dt / sigma`
/// (`z = 0`: `s + vc dt / sigma`). The factor `e^(-z)` lies in `[0, 1]` for every `dt`,
/// so the update never diverges; for large `z` it reaches the steady state `vc / speed`.
#[inline]
#[must_use]
pub fn relax(s: f64, vc: f64, speed: f64, sigma: f64, dt: f64) -> f64 {
    let z = speed * dt / sigma;
    let drive = vc * dt / sigma;
    if z > 0.0 {
        let em1 = libm::expm1(-z); // e^(-z) - 1, accurate for small z
        s * (1.0 + em1) - drive * em1 / z
    } else {
        s + drive
    }
}

/// [`relax`] in terms of the deflection `rho = sigma s`: returns the new slip and
/// `1 / sigma` (one division instead of four).
#[inline]
fn relax_deflection(rho: f64, vc: f64, speed: f64, sigma: f64, dt: f64) -> (f64, f64) {
    let inv = 1.0 / sigma;
    if rho == 0.0 && vc == 0.0 {
        // No deflection and nothing to deflect it (e.g. the lateral state in straight-line
        // braking): the result is exactly 0, without the exponential.
        return (0.0, inv);
    }
    let z = speed * dt * inv;
    let s = rho * inv;
    let drive = vc * dt * inv;
    if z > 0.0 {
        let em1 = libm::expm1(-z);
        // `vc dt / sigma (1 - e^-z) / z = -vc em1 / speed` (z > 0: speed > 0).
        (s + s * em1 - vc * em1 / speed, inv)
    } else {
        (s + drive, inv)
    }
}

/// The smallest factor the secant scaling applies to the relaxation lengths.
pub const MIN_RELAXATION_SCALE: f64 = 1e-3;

/// The result of one [`Wheel::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct WheelStep {
    /// Forces and moment in the wheel frame (see [`WheelForces`]).
    pub traction: Traction,
    /// The model-frame operating point evaluated (the dominant direction's).
    pub op: OperatingPoint,
    /// Direction of travel whose evaluation dominates.
    pub direction: Direction,
    /// What was clamped into the models' domain (state at lock, low-speed band, 90 deg).
    pub clamped: Clamped,
    /// The transient slips after the step.
    pub state: TransientSlip,
}

/// A wheel with transient slip, for a time-stepping simulator: [`step`](Wheel::step)
/// advances the state and evaluates the model. `Copy`, no allocation.
///
/// **Units.** The relaxation mixes speeds and lengths (`|vx| dt / sigma`), so the wheel's
/// velocities must be in the tire's length unit per time unit, with the tire's `As` in
/// the matching time/length. [`TireParams::fr70_14_si`] is consistent (m, m/s, s/m);
/// the report preset [`TireParams::fr70_14`] is not (lengths in inches, `As` in s/ft):
/// use it in a wheel only with speeds in in/s and `As` converted to s/in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel<M> {
    model: M,
    relaxation: Relaxation,
    /// The relaxation lengths of `relaxation` for the model's tire.
    lengths: RelaxationLengths,
    low_speed: LowSpeed,
    /// Load dependence of the tire (off by default).
    load: OperatingRange,
    /// Inflation pressure for the operating-range laws (`None`: nominal).
    pressure: Option<f64>,
    /// Transient slips after the last step.
    state: TransientSlip,
    /// Contact deflections `(rho_x, rho_y)` \[length\]: `rho = sigma_eff s'`.
    deflection: (f64, f64),
    /// Secant scale of the relaxation lengths for the next step, `|F| / (C |s'|)`.
    scale: (f64, f64),
}

impl<M: TractionModel + Sized> Wheel<M> {
    /// A wheel at rest (zero transient slip).
    #[must_use]
    pub fn new(model: M, relaxation: Relaxation, low_speed: LowSpeed) -> Self {
        let lengths = relaxation.lengths(model.tire());
        Self {
            model,
            relaxation,
            lengths,
            low_speed,
            load: OperatingRange::Off,
            pressure: None,
            state: TransientSlip { sx: 0.0, sy: 0.0 },
            deflection: (0.0, 0.0),
            scale: (1.0, 1.0),
        }
    }

    /// This wheel with load dependence `load`: every step evaluates the model with the
    /// tire at the step's `fz` ([`OperatingRange::tire_at`], [`TractionModel::with_tire`]),
    /// and [`Relaxation::FromTire`] follows that tire. Off by default.
    #[must_use]
    pub fn with_load(mut self, load: OperatingRange) -> Self {
        self.load = load;
        self
    }

    /// The load dependence.
    pub const fn load(&self) -> &OperatingRange {
        &self.load
    }

    /// This wheel at the inflation pressure `pressure` \[pressure\] (`None`: the
    /// nominal one of the laws): the tyre of every step follows it through
    /// [`OperatingRange::tire_at_pressure`]. Only [`OperatingRange::Laws`] depend on it.
    #[must_use]
    pub const fn with_pressure(mut self, pressure: Option<f64>) -> Self {
        self.pressure = pressure;
        self
    }

    /// The model.
    pub const fn model(&self) -> &M {
        &self.model
    }

    /// The transient slips.
    pub const fn state(&self) -> TransientSlip {
        self.state
    }

    /// Set the transient slips (e.g. to the steady state of the initial motion:
    /// [`WheelMotion::body_slip`]). They are stored as deflections at the relaxation
    /// lengths of the model's own tire (with load dependence, the next step reads them
    /// at the lengths of the tire at its load).
    pub fn set_state(&mut self, state: TransientSlip) {
        let sigma = self.lengths;
        self.state = state;
        self.deflection = (state.sx * sigma.longitudinal, state.sy * sigma.lateral);
        self.scale = (1.0, 1.0);
    }

    /// Advance the transient slips over `dt` \[time\] with `motion` and the load `fz`
    /// held, then evaluate the model at the new state. The state changes only when the
    /// step succeeds.
    ///
    /// 1. Relaxation ([`relax`]) with the lengths of [`Relaxation`] scaled by the secant
    ///    stiffness of the last step, `|F| / (C |s'|)` in `[MIN_RELAXATION_SCALE, 1]`.
    /// 2. The longitudinal state is held within lock: `sx' <= 1` travelling forward,
    ///    `sx' >= -1` reversing, both in the low-speed band (reported in `clamped.sx`).
    /// 3. Low-speed damping slip and direction blend ([`LowSpeed`], [`evaluate_wheel`](crate::sim::wheel::evaluate_wheel)).
    ///
    /// `fz = 0` (off the ground) resets the state: no contact, no deflection.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] for a non-finite or negative `dt`, bad `motion`
    /// ([`WheelMotion::check`]), or the model's errors (`fz < 0`, overflow).
    pub fn step(&mut self, dt: f64, motion: &WheelMotion, fz: f64) -> Result<WheelStep, Error> {
        check_step(dt, motion)?;
        let v_low = self.low_speed.speed;
        let (advanced, f) = self.with_model(fz, |model, sigma| {
            let a = self.advance(model.tire(), sigma, dt, motion);
            let offsets = self.offsets(motion, model.tire());
            let f = evaluate_wheel_with(
                model,
                a.slip,
                fz,
                motion.speed(),
                motion.vx,
                v_low,
                &offsets,
            )?;
            Ok((a, f))
        })?;
        Ok(self.commit(fz, &advanced, &f))
    }

    /// The wheel's camber in `motion` and the tyre's offsets (ply steer, conicity, rolling
    /// resistance and
    /// the camber's equivalent slip of the operating range, for `tire`, the tyre at the
    /// wheel's load), as [`evaluate_wheel_with`] takes them.
    #[inline(always)]
    pub(crate) fn offsets(&self, motion: &WheelMotion, tire: &TireParams) -> Offsets {
        let (ply_steer, conicity, rolling_resistance) = self.load.offsets();
        Offsets {
            camber: motion.camber,
            ply_steer,
            conicity,
            rolling_resistance,
            camber_slip: self.load.camber_slip(tire),
        }
    }

    /// Call `f` with the model at the load `fz` (the model itself when load dependence
    /// is off) and its relaxation lengths.
    #[inline(always)]
    pub(crate) fn with_model<R>(
        &self,
        fz: f64,
        f: impl FnOnce(&M, RelaxationLengths) -> Result<R, Error>,
    ) -> Result<R, Error> {
        if self.load.is_off() {
            return f(&self.model, self.lengths);
        }
        let scaled = self.model.with_tire(self.load.tire_at_pressure(
            self.model.tire(),
            fz,
            self.pressure,
        )?);
        let sigma = match self.relaxation {
            Relaxation::FromTire => RelaxationLengths::from_tire(scaled.tire()),
            Relaxation::Given(l) => l,
        };
        f(&scaled, sigma)
    }

    /// Steps 1-3 of [`step`](Self::step) up to the evaluation: the relaxed transient
    /// slips for `tire` (the model's at this load) with the lengths `sigma`, clamped, and
    /// the body slips evaluated (with the low-speed damping slip). Changes nothing.
    #[inline(always)]
    pub(crate) fn advance(
        &self,
        tire: &TireParams,
        sigma: RelaxationLengths,
        dt: f64,
        motion: &WheelMotion,
    ) -> Advanced {
        let (vcx, vcy) = motion.slip_velocity();
        // Loading (the slip velocity drives the deflection further): the secant-scaled
        // length; unloading (it drives the deflection back): the elastic one, so that
        // the force falls with the deflection at once (elasto-plastic contact; with the
        // scaled length the force would stay saturated until the deflection is nearly
        // gone and the tyre would return twice the energy it stored).
        let scaled = |length: f64, scale: f64, rho: f64, vc: f64| {
            if rho * vc < 0.0 {
                length
            } else {
                length * scale
            }
        };
        let (sigma_x, sigma_y) = (
            scaled(sigma.longitudinal, self.scale.0, self.deflection.0, vcx),
            scaled(sigma.lateral, self.scale.1, self.deflection.1, vcy),
        );
        let speed_x = motion.vx.abs();
        // The deflection carries over between steps; the slip it stands for is
        // `rho / sigma_eff` with this step's scaled length.
        let (mut sx, sx_per_rho) = relax_deflection(self.deflection.0, vcx, speed_x, sigma_x, dt);
        let (sy, sy_per_rho) = relax_deflection(self.deflection.1, vcy, speed_x, sigma_y, dt);
        let v_low = self.low_speed.speed;
        let mut clamped = Clamped::default();
        if motion.vx > -v_low && sx > 1.0 {
            sx = 1.0;
            clamped.sx = true;
        }
        if motion.vx < v_low && sx < -1.0 {
            sx = -1.0;
            clamped.sx = true;
        }
        let slip = BodySlip {
            sx: sx + self.low_speed.damping_slip(motion.vx, vcx),
            sy: sy + self.low_speed.damping_slip(motion.vx, vcy),
        };
        Advanced {
            state: TransientSlip { sx, sy },
            per_rho: (sx_per_rho, sy_per_rho),
            sigma: (sigma_x, sigma_y),
            clamped,
            slip,
            stiffness: (tire.braking_stiffness(), tire.cornering_stiffness()),
        }
    }

    /// Store the state `advanced` after an evaluation `f` at its slips, and the step's
    /// result.
    #[inline(always)]
    pub(crate) fn commit(&mut self, fz: f64, advanced: &Advanced, f: &WheelForces) -> WheelStep {
        if fz == 0.0 {
            self.state = TransientSlip::default();
            self.deflection = (0.0, 0.0);
            self.scale = (1.0, 1.0);
        } else {
            let (sx, sy) = (advanced.state.sx, advanced.state.sy);
            self.state = advanced.state;
            self.deflection = (sx / advanced.per_rho.0, sy / advanced.per_rho.1);
            self.scale = (
                secant_scale(f.traction.fx, advanced.stiffness.0, advanced.slip.sx),
                secant_scale(f.traction.fy, advanced.stiffness.1, advanced.slip.sy),
            );
        }
        let mut clamped = advanced.clamped;
        clamped.sx |= f.clamped.sx;
        clamped.alpha |= f.clamped.alpha;
        WheelStep {
            traction: f.traction,
            op: f.op,
            direction: f.direction,
            clamped,
            state: self.state,
        }
    }

    /// The deflections `(rho_x, rho_y)` the next step starts from \[length\].
    pub(crate) const fn deflection(&self) -> (f64, f64) {
        self.deflection
    }

    /// The relaxation lengths of the model's own tire (before the secant scaling).
    #[cfg(feature = "derivatives")]
    pub(crate) const fn lengths(&self) -> RelaxationLengths {
        self.lengths
    }

    /// The low-speed treatment.
    pub const fn low_speed(&self) -> &LowSpeed {
        &self.low_speed
    }
}

/// The checks of [`Wheel::step`]'s inputs other than the load.
///
/// # Errors
/// [`Error::OutOfDomain`] for a non-finite or negative `dt` or bad `motion`.
#[inline]
pub(crate) fn check_step(dt: f64, motion: &WheelMotion) -> Result<(), Error> {
    if !(dt.is_finite() && dt >= 0.0) {
        return Err(Error::OutOfDomain {
            model: KINEMATICS,
            reason: DomainError::Undefined("the time step dt must be finite and >= 0"),
        });
    }
    motion.check()
}

/// The transient slips of one step before the evaluation ([`Wheel::advance`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Advanced {
    /// The relaxed transient slips, clamped within lock.
    pub(crate) state: TransientSlip,
    /// `1 / sigma_eff` of both directions: the slip per unit deflection.
    pub(crate) per_rho: (f64, f64),
    /// The effective (secant-scaled) relaxation lengths of the step.
    pub(crate) sigma: (f64, f64),
    /// Whether the state was held within lock.
    pub(crate) clamped: Clamped,
    /// The body slips evaluated: the state plus the low-speed damping slip.
    pub(crate) slip: BodySlip,
    /// `(Cs, Calpha)` of the tire at this load.
    pub(crate) stiffness: (f64, f64),
}

/// `|F| / (C |s|)` clamped to `[MIN_RELAXATION_SCALE, 1]`; 1 at `s = 0`.
#[inline]
fn secant_scale(force: f64, stiffness: f64, s: f64) -> f64 {
    let linear = stiffness * s.abs();
    if linear > 0.0 {
        (force.abs() / linear).clamp(MIN_RELAXATION_SCALE, 1.0)
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AnyModel, HsriNbs1, MODEL_NAMES};

    #[test]
    fn relax_is_exact_for_held_inputs() {
        let (s0, vc, v, sigma) = (0.02, 1.5, 20.0, 0.4);
        let target = vc / v;
        for dt in [1e-6, 1e-3, 0.02, 1.0, 1e6] {
            let exact = target + (s0 - target) * libm::exp(-v * dt / sigma);
            let got = relax(s0, vc, v, sigma, dt);
            assert!((got - exact).abs() < 1e-14, "{dt}: {got} vs {exact}");
        }
        // Two half steps equal one step (the flow of a linear ODE).
        let one = relax(s0, vc, v, sigma, 0.01);
        let two = relax(relax(s0, vc, v, sigma, 0.005), vc, v, sigma, 0.005);
        assert!((one - two).abs() < 1e-15);
        // Standstill: the slip integrates the slip velocity.
        assert_eq!(relax(0.0, 0.2, 0.0, 0.5, 0.01), 0.2 * 0.01 / 0.5);
        // Tiny speed: no overflow, continuous with standstill.
        let tiny = relax(0.0, 0.2, 1e-300, 0.5, 0.01);
        assert!((tiny - 0.004).abs() < 1e-15);
    }

    #[test]
    fn relaxation_lengths_from_the_tire() {
        let t = TireParams::fr70_14();
        let l = RelaxationLengths::from_tire(&t);
        assert_eq!(l.longitudinal, 3.75 + 16.0);
        assert_eq!(l.lateral, 3.75 + 16.0);
        let rigid = RelaxationLengths::from_tire(&t.with_rigid_carcass());
        assert_eq!((rigid.longitudinal, rigid.lateral), (3.75, 3.75));
        assert!(RelaxationLengths::new(0.0, 1.0).is_err());
        assert!(RelaxationLengths::new(1.0, f64::NAN).is_err());
        assert!(LowSpeed::new(0.0, 0.1).is_err());
        assert!(LowSpeed::new(1.0, -0.1).is_err());
    }

    fn wheel(name: &str) -> Wheel<AnyModel> {
        let model = AnyModel::from_name(name, TireParams::fr70_14_si()).unwrap();
        Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, 0.05).unwrap(),
        )
    }

    #[test]
    fn converges_to_the_steady_state_above_low_speed() {
        for name in MODEL_NAMES {
            let mut w = wheel(name);
            let motion = WheelMotion::new(20.0, 0.7, 20.0 * 0.95 / 0.3, 0.3);
            let mut last = None;
            for _ in 0..2000 {
                last = Some(w.step(1e-3, &motion, 3000.0).unwrap());
            }
            let step = last.unwrap();
            let steady = motion.operating_point(3000.0, 0.5).unwrap();
            let t = w.model().evaluate(&steady.op).unwrap();
            assert!((step.op.sx - steady.op.sx).abs() < 1e-9, "{name}");
            assert!((step.op.alpha - steady.op.alpha).abs() < 1e-9, "{name}");
            assert!(
                (step.traction.fx - t.fx).abs() < 1e-4 * t.fx.abs(),
                "{name}"
            );
            assert!(
                (step.traction.fy - t.fy).abs() < 1e-4 * t.fy.abs(),
                "{name}"
            );
        }
    }

    #[test]
    fn any_step_is_stable_and_a_huge_step_reaches_steady_state() {
        let mut w = wheel("hsri_nbs_2");
        let motion = WheelMotion::new(15.0, -1.0, 15.0 * 0.9 / 0.3, 0.3);
        let s = w.step(1e9, &motion, 3000.0).unwrap();
        assert!((s.state.sx - 0.1).abs() < 1e-12);
        assert!((s.state.sy + 1.0 / 15.0).abs() < 1e-12);
        for dt in [0.0, 1e-9, 0.1, 10.0] {
            assert!(w.step(dt, &motion, 3000.0).unwrap().traction.is_finite());
        }
        for dt in [-1.0, f64::NAN, f64::INFINITY] {
            let before = w.state();
            assert!(w.step(dt, &motion, 3000.0).is_err());
            assert_eq!(w.state(), before);
        }
    }

    #[test]
    fn locked_wheel_beyond_lock_and_counter_rotation_stay_finite() {
        for name in MODEL_NAMES {
            let mut w = wheel(name);
            // A wheel turning backwards while the vehicle moves forwards: beyond lock,
            // evaluated as lock (the state is held at sx' = 1) and reported.
            let m = WheelMotion::new(10.0, 0.0, -5.0, 0.3);
            let mut s = w.step(1e-3, &m, 3000.0).unwrap();
            for _ in 0..500 {
                s = w.step(1e-3, &m, 3000.0).unwrap();
            }
            assert_eq!(s.state.sx, 1.0, "{name}");
            assert!(s.clamped.sx);
            let lock = w
                .model()
                .evaluate(&OperatingPoint::new(1.0, 0.0, 3000.0, 10.0))
                .unwrap();
            assert_eq!(s.traction.fx, lock.fx, "{name}");
        }
    }

    #[test]
    fn off_the_ground_resets_and_reports_no_contact() {
        let mut w = wheel("goodyear");
        let m = WheelMotion::new(10.0, 1.0, 30.0, 0.3);
        w.step(0.01, &m, 3000.0).unwrap();
        assert_ne!(w.state(), TransientSlip::default());
        let s = w.step(0.01, &m, 0.0).unwrap();
        assert_eq!(s.traction.mode, crate::TractionMode::NoContact);
        assert_eq!(w.state(), TransientSlip::default());
        assert!(w.step(0.01, &m, -1.0).is_err());
    }

    #[test]
    fn load_dependence_off_reproduces_the_models_bit_for_bit() {
        use crate::types::range::{LoadScaling, LoadTable};
        for name in MODEL_NAMES {
            let mut plain = wheel(name);
            let mut off = wheel(name).with_load(OperatingRange::Off);
            let m = WheelMotion::new(12.0, 0.8, 12.0 * 0.93 / 0.3, 0.3);
            for _ in 0..50 {
                let a = plain.step(1e-3, &m, 3000.0).unwrap();
                let b = off.step(1e-3, &m, 3000.0).unwrap();
                assert_eq!(a, b, "{name}");
                // What the wheel evaluates is the report's model at that point, bit for bit.
                assert_eq!(a.traction, plain.model().evaluate(&a.op).unwrap(), "{name}");
            }
            // A law at its reference load and the table at its 1000 lb row: the same.
            let tire = TireParams::fr70_14();
            let model = AnyModel::from_name(name, tire).unwrap();
            let law = LoadScaling::new(1000.0, 0.5, 1.0, 1.0).unwrap();
            for load in [
                OperatingRange::Off,
                OperatingRange::Scaling(law),
                OperatingRange::Table(LoadTable::fr70_14()),
            ] {
                let scaled = model.with_tire(load.tire_at(&tire, 1000.0).unwrap());
                let op = OperatingPoint::new(0.1, 0.07, 1000.0, 25.0);
                assert_eq!(scaled.evaluate(&op), model.evaluate(&op), "{name}");
            }
        }
    }

    #[test]
    fn load_dependence_changes_the_cornering_stiffness_with_load() {
        use crate::types::range::LoadScaling;
        let law = LoadScaling::new(3000.0, 0.5, 1.0, 1.0).unwrap();
        for name in MODEL_NAMES {
            let ratio = |fz: f64, load: OperatingRange| {
                let mut w = wheel(name).with_load(load);
                let vy = 10.0 * libm::tan(0.02f64.to_radians());
                let m = WheelMotion::new(10.0, vy, 10.0 / 0.3, 0.3);
                let mut s = w.step(1e-3, &m, fz).unwrap();
                for _ in 0..3000 {
                    s = w.step(1e-3, &m, fz).unwrap();
                }
                -s.traction.fy / 0.02f64.to_radians()
            };
            let off = (
                ratio(1000.0, OperatingRange::Off),
                ratio(8000.0, OperatingRange::Off),
            );
            assert!((off.0 - off.1).abs() < 1e-2 * off.0, "{name}: {off:?}");
            let on = (
                ratio(1000.0, OperatingRange::Scaling(law)),
                ratio(8000.0, OperatingRange::Scaling(law)),
            );
            // Calpha ~ Fz: eight times the stiffness at eight times the load (small slip).
            assert!((on.1 / on.0 - 8.0).abs() < 0.05 * 8.0, "{name}: {on:?}");
        }
    }

    #[test]
    fn secant_scale_is_one_in_the_linear_range() {
        let model = HsriNbs1::new(TireParams::fr70_14_si());
        let mut w = Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, 0.0).unwrap(),
        );
        let m = WheelMotion::new(20.0, 0.0, 20.0 * (1.0 - 1e-4) / 0.3, 0.3);
        for _ in 0..100 {
            w.step(1e-3, &m, 3000.0).unwrap();
        }
        assert!((w.scale.0 - 1.0).abs() < 1e-3, "{:?}", w.scale);
    }
}

#[cfg(test)]
mod range_tests {
    //! The wheel with the operating-range laws: load, pressure, offsets and camber.
    use super::*;
    use crate::types::range::RangeLaws;
    use crate::{AnyModel, MODEL_NAMES};

    fn laws_wheel(name: &str, laws: RangeLaws) -> Wheel<AnyModel> {
        let model = AnyModel::from_name(name, TireParams::fr70_14_si()).unwrap();
        Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, 0.05).unwrap(),
        )
        .with_load(OperatingRange::Laws(laws))
    }

    /// Steady lateral force of a wheel at a small slip angle after many steps.
    fn steady_fy(w: &mut Wheel<AnyModel>, fz: f64) -> (f64, OperatingPoint) {
        let m = WheelMotion::new(20.0, 20.0 * 0.003, 20.0 / 0.3, 0.3);
        let mut s = w.step(1e-3, &m, fz).unwrap();
        for _ in 0..3000 {
            s = w.step(1e-3, &m, fz).unwrap();
        }
        (s.traction.fy, s.op)
    }

    #[test]
    fn the_wheel_evaluates_the_tyre_of_the_laws_at_its_load_and_pressure() {
        let laws = RangeLaws::fr70_14_si();
        let base = TireParams::fr70_14_si();
        for name in MODEL_NAMES {
            for (fz, p) in [(3000.0, None), (6000.0, Some(2.0e5))] {
                let mut w = laws_wheel(name, laws).with_pressure(p);
                let (fy, op) = steady_fy(&mut w, fz);
                let tire = laws
                    .tire_at(&base, fz, p.unwrap_or(laws.nominal_pressure))
                    .unwrap();
                let want = w.model().with_tire(tire).evaluate(&op).unwrap().fy;
                assert_eq!(fy, want, "{name} {fz}");
            }
        }
        // At the reference condition the laws change nothing, bit for bit.
        let fz0 = laws.reference_load;
        let mut a = laws_wheel("hsri_nbs_3", laws);
        let model = AnyModel::from_name("hsri_nbs_3", base).unwrap();
        let mut b = Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, 0.05).unwrap(),
        );
        assert_eq!(steady_fy(&mut a, fz0), steady_fy(&mut b, fz0));
    }

    #[test]
    fn load_transfer_changes_the_cornering_stiffness_and_pressure_the_contact() {
        let laws = RangeLaws::fr70_14_si();
        let fz0 = laws.reference_load;
        let per_load = |fz: f64, p: Option<f64>| {
            let mut w = laws_wheel("hsri_nbs_1", laws).with_pressure(p);
            -steady_fy(&mut w, fz).0 / fz
        };
        // Calpha ~ Fz^0.28: the force per unit load at a small slip angle falls with load
        // as Fz^-0.72 (complete adhesion).
        let ratio = per_load(2.0 * fz0, None) / per_load(fz0, None);
        let want = libm::pow(2.0, 0.28 - 1.0);
        assert!((ratio / want - 1.0).abs() < 0.05, "{ratio} vs {want}");
        // Higher pressure: a shorter contact and a stiffer carcass; with the FR70-14's
        // share outside the tread (0.7) the carcass wins (Calpha 8000 -> 8099 lb/rad at
        // 28 psi, docs/derivations/10-operating-range.md); a pure brush softens.
        let p_hi = Some(1.25 * laws.nominal_pressure);
        assert!(per_load(fz0, p_hi) > per_load(fz0, None));
        let mut brush = laws;
        brush.cornering_compliance_share = 0.0;
        let brush_fy = |p: Option<f64>| {
            let mut w = laws_wheel("hsri_nbs_1", brush).with_pressure(p);
            -steady_fy(&mut w, fz0).0
        };
        assert!(brush_fy(p_hi) < brush_fy(None));
    }

    /// The traction of wheel `w` rolling freely at `v` (spin `v / R`, no slip angle) under
    /// `fz`, settled over 3 s of 1 ms steps.
    fn settled(w: &mut Wheel<AnyModel>, v: f64, fz: f64) -> Traction {
        let m = WheelMotion::new(v, 0.0, v / 0.3, 0.3);
        let mut s = w.step(1e-3, &m, fz).unwrap();
        for _ in 0..3000 {
            s = w.step(1e-3, &m, fz).unwrap();
        }
        s.traction
    }

    /// Ply steer reverses with the rolling direction, conicity does not, and the rolling
    /// resistance `-f_r Fz` opposes the rolling: backwards travelling forwards, forwards
    /// reversing, and none at standstill (the blend through `vx = 0`).
    #[test]
    fn offsets_in_both_rolling_directions() {
        let mut laws = RangeLaws::fr70_14_si();
        laws.ply_steer = 0.002;
        let fz = laws.reference_load;
        let free = |w: &mut Wheel<AnyModel>, v: f64| settled(w, v, fz);
        let mut w = laws_wheel("hsri_nbs_2", laws);
        let (fwd, rev) = (free(&mut w, 15.0).fy, free(&mut w, -15.0).fy);
        assert!(fwd < 0.0, "{fwd}"); // like a positive slip angle
        assert!((fwd + rev).abs() < 1e-9 * fwd.abs(), "{fwd} {rev}");
        laws.ply_steer = 0.0;
        laws.conicity = 0.01;
        let mut w = laws_wheel("hsri_nbs_2", laws);
        let (fwd, rev) = (free(&mut w, 15.0).fy, free(&mut w, -15.0).fy);
        // Complete adhesion at zero slip: Fy = c Fz in both directions.
        assert!((fwd - 0.01 * fz).abs() < 1e-9 * fz, "{fwd}");
        assert!((rev - 0.01 * fz).abs() < 1e-9 * fz, "{rev}");
        laws.conicity = 0.0;
        laws.rolling_resistance = 0.012;
        for name in crate::MODEL_NAMES {
            let mut w = laws_wheel(name, laws);
            let (fwd, rev) = (free(&mut w, 15.0).fx, free(&mut w, -15.0).fx);
            let rest = free(&mut w, 0.0).fx;
            assert!((fwd + 0.012 * fz).abs() < 1e-9 * fz, "{name} {fwd}");
            assert!((rev - 0.012 * fz).abs() < 1e-9 * fz, "{name} {rev}");
            assert!(rest.abs() < 1e-9 * fz, "{name} {rest}");
        }
    }

    /// With the laws camber reaches the model as its equivalent slip angle: a free-rolling
    /// wheel leaning right is pushed right (report `+y`) by the force `RangeLaws::point`
    /// gives; without laws the model refuses the camber.
    #[test]
    fn camber_reaches_the_model_through_the_laws() {
        let laws = RangeLaws::fr70_14_si();
        let mut w = laws_wheel("goodyear", laws);
        let fz = 3000.0;
        let m = WheelMotion::new(15.0, 0.0, 50.0, 0.3).with_camber(0.02);
        let mut last = None;
        for _ in 0..2000 {
            last = Some(w.step(1e-3, &m, fz).unwrap());
        }
        let step = last.unwrap();
        let base = TireParams::fr70_14_si();
        let op = OperatingPoint::new(step.op.sx, 0.0, fz, m.speed()).with_camber(0.02);
        let p = laws.point(&base, &op, "goodyear").unwrap();
        let want = p.finish(
            AnyModel::from_name("goodyear", p.tire)
                .unwrap()
                .evaluate(&p.op)
                .unwrap(),
        );
        assert!(want.fy > 0.0);
        assert!(
            (step.traction.fy - want.fy).abs() < 1e-6 * want.fy,
            "{} {}",
            step.traction.fy,
            want.fy
        );
        let model = AnyModel::from_name("goodyear", base).unwrap();
        let mut off = Wheel::new(
            model,
            Relaxation::FromTire,
            LowSpeed::new(0.5, 0.05).unwrap(),
        );
        let err = off.step(1e-3, &m, fz).unwrap_err();
        assert!(
            matches!(
                err,
                Error::OutOfDomain {
                    model: "goodyear",
                    reason: DomainError::Undefined(_)
                }
            ),
            "{err:?}"
        );
        assert!(w.step(1e-3, &m.with_camber(f64::NAN), 3000.0).is_err());
        let bad = w.with_pressure(Some(-1.0)).step(1e-3, &m, 3000.0);
        assert!(bad.is_err());
    }
}
