//! Wheel kinematics: from the motion of a wheel to the models' operating point, and the
//! forces back in the wheel frame, for every direction of travel and at standstill.
//!
//! The report's slips (eq. 5, 7) are `sx = Vcx / Vx` and `sy = Vcy / Vx` with
//! `Vcx = Vx - Omega Re`, `Vcy = Vy`: singular at `Vx = 0` and defined for forward travel
//! only. This module
//!
//! * takes the wheel-frame travel velocity `(vx, vy)`, the spin `Omega` and the effective
//!   rolling radius `Re` ([`WheelMotion`]);
//! * evaluates a reversing wheel (`vx < 0`) in the frame turned by 180 deg about the
//!   vertical axis, where it rolls forward (`x, y, Omega -> -x, -y, -Omega`; forces
//!   `Fx, Fy -> -Fx, -Fy`, `Mz` unchanged): [`Direction`];
//! * regularises the slip denominator below a speed `min_speed`
//!   ([`WheelMotion::operating_point`]) so that standstill is finite;
//! * evaluates body-frame slips near `vx = 0` as a continuous blend of the forward and the
//!   reversed evaluation ([`evaluate_wheel`]), so the force never jumps when the travel
//!   direction changes.
//!
//! Derivation, choices and references: `docs/derivations/08-simulator.md`.

use crate::models::model::TractionModel;
use crate::sim::saturation::{Clamped, MAX_SLIP_ANGLE};
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::operating::MAX_MAGNITUDE;
use crate::types::range::{camber_equivalent_slip_angle, with_offset_forces};
use crate::types::traction::Traction;

/// Name used in the errors of the kinematics (which know no model).
pub const KINEMATICS: &str = "wheel kinematics";

/// The motion of a wheel in its own frame (x forward in the wheel plane, y to the right,
/// z up: the report's tire axes, SAE sense).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelMotion {
    /// `vx` [length/time]: travel velocity of the wheel centre along the wheel plane
    /// (negative: reversing).
    pub vx: f64,
    /// `vy` [length/time]: lateral travel velocity (positive to the right: a positive
    /// slip angle when travelling forward).
    pub vy: f64,
    /// `Omega` [rad/time]: spin rate, positive when the wheel rolls forward.
    pub omega: f64,
    /// `Re` \[length\]: effective rolling radius (eq. 2: `Re = Vx / Omega` in free rolling).
    pub rolling_radius: f64,
    /// `gamma` \[rad\]: camber of the wheel, positive with its top leaning to the right
    /// (`+y`); 0 by default ([`WheelMotion::with_camber`]).
    pub camber: f64,
}

/// Direction of travel of a wheel: which frame the report's models are evaluated in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Direction {
    /// `vx >= 0`: the wheel frame is the report's frame.
    Forward,
    /// `vx < 0`: evaluated in the frame turned by 180 deg about z (the wheel rolls forward
    /// there); `Fx`, `Fy` change sign on the way back, `Mz` does not.
    Reverse,
}

impl Direction {
    /// `+1` forward, `-1` reverse: the factor between wheel-frame and model-frame
    /// slips and forces.
    #[inline]
    #[must_use]
    pub const fn sign(self) -> f64 {
        match self {
            Direction::Forward => 1.0,
            Direction::Reverse => -1.0,
        }
    }

    /// A model-frame result in the wheel frame: `Fx`, `Fy` times [`sign`](Self::sign),
    /// `Mz` unchanged (a rotation about z keeps moments about z).
    #[inline]
    #[must_use]
    pub fn to_wheel_frame(self, t: Traction) -> Traction {
        let s = self.sign();
        Traction {
            fx: s * t.fx,
            fy: s * t.fy,
            ..t
        }
    }
}

/// A kinematic operating point: the model-frame operating point, the direction it was
/// taken in and whether the saturating mode clamped it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPoint {
    /// The operating point in the model frame (the report's frame after the turn for a
    /// reversing wheel).
    pub op: OperatingPoint,
    /// Direction of travel: maps the model's forces back to the wheel frame.
    pub direction: Direction,
}

/// Body-frame slips: the report's `sx`, `sy` taken with the wheel frame's `+x` as forward
/// whatever the direction of travel (`sx > 0`: the contact is pulled backwards relative
/// to the wheel, as in forward braking). The model-frame slips are these times
/// [`Direction::sign`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodySlip {
    /// Longitudinal slip [-] (forward braking positive).
    pub sx: f64,
    /// Lateral slip `tan(alpha)` [-] (positive for travel to the right when moving forward).
    pub sy: f64,
}

/// `Ok(x)` if finite and at most [`MAX_MAGNITUDE`], else a kinematics error naming it.
fn finite(name: &'static str, x: f64) -> Result<f64, Error> {
    let reason = if !x.is_finite() {
        DomainError::NonFinite(name)
    } else if x.abs() > MAX_MAGNITUDE {
        DomainError::TooLarge(name, x)
    } else {
        return Ok(x);
    };
    Err(Error::OutOfDomain {
        model: KINEMATICS,
        reason,
    })
}

/// `Ok(x)` if finite and positive (and at most [`MAX_MAGNITUDE`]).
pub(crate) fn positive(name: &'static str, why: &'static str, x: f64) -> Result<f64, Error> {
    if finite(name, x)? > 0.0 {
        Ok(x)
    } else {
        Err(Error::OutOfDomain {
            model: KINEMATICS,
            reason: DomainError::Undefined(why),
        })
    }
}

impl WheelMotion {
    /// A wheel motion from its four components.
    #[must_use]
    pub const fn new(vx: f64, vy: f64, omega: f64, rolling_radius: f64) -> Self {
        Self {
            vx,
            vy,
            omega,
            rolling_radius,
            camber: 0.0,
        }
    }

    /// This motion with the camber `gamma` \[rad\].
    #[must_use]
    pub const fn with_camber(mut self, gamma: f64) -> Self {
        self.camber = gamma;
        self
    }

    /// Check that all four inputs are finite and the rolling radius positive.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] naming [`KINEMATICS`] and the offending input.
    pub fn check(&self) -> Result<(), Error> {
        // All valid (the common case) in one branch-free test; NaN fails every `<=`. The
        // checks one by one below only name what is wrong.
        let within = |x: f64| x.abs() <= MAX_MAGNITUDE;
        let r = self.rolling_radius;
        if within(self.vx)
            & within(self.vy)
            & within(self.omega)
            & within(self.camber)
            & (r > 0.0)
            & (r <= MAX_MAGNITUDE)
        {
            return Ok(());
        }
        finite("vx", self.vx)?;
        finite("vy", self.vy)?;
        finite("omega", self.omega)?;
        finite("camber", self.camber)?;
        positive(
            "rolling_radius",
            "the effective rolling radius must be positive",
            self.rolling_radius,
        )?;
        Ok(())
    }

    /// Travel speed `V = sqrt(vx^2 + vy^2)` [length/time] (no overflow: checked inputs
    /// are at most `MAX_MAGNITUDE = 1e100`).
    #[inline]
    #[must_use]
    pub fn speed(&self) -> f64 {
        libm::sqrt(self.vx * self.vx + self.vy * self.vy)
    }

    /// Slip velocities `(Vcx, Vcy) = (vx - Omega Re, vy)` in the wheel frame (eq. 4):
    /// the velocity of the contact relative to the road, positive `Vcx` when the wheel
    /// turns slower than it travels forward.
    #[inline]
    #[must_use]
    pub fn slip_velocity(&self) -> (f64, f64) {
        (self.vx - self.omega * self.rolling_radius, self.vy)
    }

    /// The direction of travel: [`Direction::Reverse`] when `vx < 0`.
    #[inline]
    #[must_use]
    pub fn direction(&self) -> Direction {
        if self.vx < 0.0 {
            Direction::Reverse
        } else {
            Direction::Forward
        }
    }

    /// Steady-state body-frame slips `(Vcx, Vcy) / max(|vx|, min_speed)`: the report's
    /// `sx`, `sy` (eq. 5, 7) above `min_speed`, and below it a slip that goes to zero with
    /// the slip velocity instead of to infinity.
    ///
    /// # Errors
    /// As [`check`](Self::check); also when `min_speed` is not finite and positive.
    pub fn body_slip(&self, min_speed: f64) -> Result<BodySlip, Error> {
        self.check()?;
        positive(
            "min_speed",
            "the regularising speed min_speed must be positive",
            min_speed,
        )?;
        let (vcx, vcy) = self.slip_velocity();
        let reference = self.vx.abs().max(min_speed);
        Ok(BodySlip {
            sx: vcx / reference,
            sy: vcy / reference,
        })
    }

    /// The steady-state operating point of this motion under load `fz`, in the model frame.
    ///
    /// Forward (`vx >= 0`): `sx = (vx - Omega Re) / vx`, `alpha = atan(vy / vx)`,
    /// `V = |(vx, vy)|` (eq. 2-7). Reversing: the same in the frame turned by 180 deg
    /// (`sx = (vx - Omega Re)/vx` again, `alpha = atan(vy/vx)`), with
    /// [`Direction::Reverse`] to map the forces back. Below `min_speed` the denominator
    /// `|vx|` is replaced by `min_speed` ([`body_slip`](Self::body_slip)), so standstill
    /// gives a finite point: a spinning wheel at rest has `sx = -Omega Re / min_speed`, a
    /// locked wheel at rest `sx = 0`.
    ///
    /// Driving gives `sx < 0` (a wheel spinning up from rest: large negative `sx`),
    /// braking `0 < sx < 1`, lock `sx = 1`; a wheel turning backwards while travelling
    /// forwards gives `sx > 1`, outside the report's models (the evaluation rejects it
    /// unless saturating: [`evaluate_saturating`](crate::sim::saturation::evaluate_saturating)).
    ///
    /// # Errors
    /// As [`body_slip`](Self::body_slip); `fz` must be finite (its sign is checked by the
    /// model).
    pub fn operating_point(&self, fz: f64, min_speed: f64) -> Result<WheelPoint, Error> {
        let slip = self.body_slip(min_speed)?;
        finite("fz", fz)?;
        let direction = self.direction();
        let s = direction.sign();
        Ok(WheelPoint {
            op: OperatingPoint::new(s * slip.sx, libm::atan(s * slip.sy), fz, self.speed())
                .with_camber(s * self.camber),
            direction,
        })
    }
}

/// One wheel-frame evaluation: forces in the wheel frame and what was clamped.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct WheelForces {
    /// Forces and moment in the wheel frame; limits and mode of the dominant direction.
    pub traction: Traction,
    /// The model-frame operating point of the dominant direction.
    pub op: OperatingPoint,
    /// The direction of travel whose evaluation dominates (weight >= 1/2).
    pub direction: Direction,
    /// Which inputs were clamped into the models' domain.
    pub clamped: Clamped,
}

/// What the wheel adds to the model's evaluation besides the slips: its camber and the
/// tyre's offsets ([`OperatingRange::offsets`](crate::types::range::OperatingRange::offsets)),
/// all in the wheel frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Offsets {
    /// `gamma` \[rad\]: camber (turned with the frame: `-gamma` reversing).
    pub camber: f64,
    /// `alpha_ps` \[rad\]: ply-steer angle, added to the model-frame slip angle (the same
    /// in both frames: it reverses with the rolling direction in the wheel frame).
    pub ply_steer: f64,
    /// `c` [-]: conicity, `Fy += c Fz xi_a/L` in the wheel frame (it does not reverse).
    pub conicity: f64,
    /// `f_r` [-]: rolling resistance, `Fx -= f_r Fz` in the model frame (it opposes the
    /// rolling, so it reverses with it, and the blend through `vx = 0` takes it to 0 at
    /// standstill).
    pub rolling_resistance: f64,
    /// `k_g L / (6 R)` [-]: the camber's equivalent lateral slip per unit `sin(gamma)`
    /// ([`OperatingRange::camber_slip`](crate::types::range::OperatingRange::camber_slip));
    /// with it the model is evaluated at the equivalent slip angle and zero camber
    /// ([`camber_equivalent_slip_angle`]); 0 (no laws): the model receives the camber.
    pub camber_slip: f64,
}

/// Model-frame point for body slips `slip` evaluated in direction `s` (= +-1), clamped to
/// `sx <= 1` and `|alpha| <= MAX_SLIP_ANGLE`.
#[inline]
pub(crate) fn model_point(
    slip: BodySlip,
    s: f64,
    fz: f64,
    v: f64,
    offsets: &Offsets,
    clamped: &mut Clamped,
) -> OperatingPoint {
    let mut sx = s * slip.sx;
    if sx > 1.0 {
        sx = 1.0;
        clamped.sx = true;
    }
    let mut alpha = libm::atan(s * slip.sy);
    if offsets.ply_steer != 0.0 {
        alpha += offsets.ply_steer;
    }
    let mut camber = s * offsets.camber;
    if camber != 0.0 && offsets.camber_slip != 0.0 {
        alpha = camber_equivalent_slip_angle(alpha, sx, camber, offsets.camber_slip);
        camber = 0.0;
    }
    if alpha.abs() > MAX_SLIP_ANGLE {
        alpha = MAX_SLIP_ANGLE.copysign(alpha);
        clamped.alpha = true;
    }
    OperatingPoint::new(sx, alpha, fz, v).with_camber(camber)
}

/// `model` at `op` in the model frame of direction `s`, with the conicity and
/// rolling-resistance forces.
#[inline(always)]
fn evaluate_in_frame<M: TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
    s: f64,
    offsets: &Offsets,
) -> Result<Traction, Error> {
    Ok(with_offset_forces(
        model.evaluate(op)?,
        op.fz,
        s * offsets.conicity,
        offsets.rolling_resistance,
    ))
}

/// Evaluate `model` at body-frame slips `slip` of a wheel travelling with longitudinal
/// velocity `vx` at speed `v` under load `fz`, and return the wheel-frame forces.
///
/// * `vx >= blend_speed`: the forward evaluation; `vx <= -blend_speed`: the reversed one
///   ([`Direction`]).
/// * `|vx| < blend_speed`: the blend `w F_forward + (1 - w) F_reverse` with
///   `w = (1 + vx / blend_speed) / 2`, so that the force is continuous through `vx = 0`.
///   Both evaluations need `|sx| <= 1` there, so `sx` is clamped into `[-1, 1]` in this
///   band (reported in [`Clamped::sx`]): at standstill the slip is a contact deflection
///   and `|sx| = 1` already is full sliding.
///
/// Inputs are clamped into the models' domain (`sx <= 1`, `|alpha| <= MAX_SLIP_ANGLE`) and
/// the clamping reported, as in the saturating mode. `blend_speed = 0` evaluates
/// `vx = 0` forwards.
///
/// # Errors
/// The model's errors (`fz < 0`, non-finite inputs, overflow).
pub fn evaluate_wheel<M: TractionModel + ?Sized>(
    model: &M,
    slip: BodySlip,
    fz: f64,
    v: f64,
    vx: f64,
    blend_speed: f64,
) -> Result<WheelForces, Error> {
    evaluate_wheel_with(model, slip, fz, v, vx, blend_speed, &Offsets::default())
}

/// [`evaluate_wheel`] with the wheel's camber and the tyre's offsets.
///
/// # Errors
/// As [`evaluate_wheel`]; a non-zero camber is refused by every model.
pub fn evaluate_wheel_with<M: TractionModel + ?Sized>(
    model: &M,
    slip: BodySlip,
    fz: f64,
    v: f64,
    vx: f64,
    blend_speed: f64,
    offsets: &Offsets,
) -> Result<WheelForces, Error> {
    let mut clamped = Clamped::default();
    let blend = blend_speed > 0.0 && vx.abs() < blend_speed;
    if !blend {
        let direction = if vx < 0.0 {
            Direction::Reverse
        } else {
            Direction::Forward
        };
        let s = direction.sign();
        let op = model_point(slip, s, fz, v, offsets, &mut clamped);
        let traction = direction.to_wheel_frame(evaluate_in_frame(model, &op, s, offsets)?);
        return Ok(WheelForces {
            traction,
            op,
            direction,
            clamped,
        });
    }
    let mut slip = slip;
    if slip.sx.abs() > 1.0 {
        slip.sx = slip.sx.clamp(-1.0, 1.0);
        clamped.sx = true;
    }
    let w = 0.5 * (1.0 + vx / blend_speed);
    let forward_op = model_point(slip, 1.0, fz, v, offsets, &mut clamped);
    let reverse_op = model_point(slip, -1.0, fz, v, offsets, &mut clamped);
    let f = evaluate_in_frame(model, &forward_op, 1.0, offsets)?;
    let r =
        Direction::Reverse.to_wheel_frame(evaluate_in_frame(model, &reverse_op, -1.0, offsets)?);
    let mix = |a: f64, b: f64| w * a + (1.0 - w) * b;
    let (dominant, op, direction) = if w >= 0.5 {
        (f, forward_op, Direction::Forward)
    } else {
        (r, reverse_op, Direction::Reverse)
    };
    let traction = Traction {
        fx: mix(f.fx, r.fx),
        fy: mix(f.fy, r.fy),
        mz: match (f.mz, r.mz) {
            (Some(a), Some(b)) => Some(mix(a, b)),
            _ => None,
        },
        ..dominant
    };
    Ok(WheelForces {
        traction,
        op,
        direction,
        clamped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AnyModel, TireParams, MODEL_NAMES};

    const RE: f64 = 0.3;

    #[test]
    fn forward_kinematics_is_the_reports() {
        for (vx, vy, omega) in [(30.0, 0.0, 90.0), (25.0, 2.0, 70.0), (10.0, -1.0, 40.0)] {
            let m = WheelMotion::new(vx, vy, omega, RE);
            let p = m.operating_point(1000.0, 0.1).unwrap();
            assert_eq!(p.direction, Direction::Forward);
            let sx = (vx - omega * RE) / vx;
            assert!((p.op.sx - sx).abs() < 1e-15);
            assert!((p.op.alpha - libm::atan2(vy, vx)).abs() < 1e-15);
            assert!((p.op.v - libm::hypot(vx, vy)).abs() < 1e-12);
            // Inverse of the report's relation (eq. 6): Vr = Vx (1 - sx).
            let vr = crate::types::operating::rolling_velocity(p.op.v, p.op.alpha, p.op.sx);
            assert!((vr - omega * RE).abs() < 1e-12);
        }
    }

    #[test]
    fn lock_driving_standstill_and_spin_up() {
        let lock = WheelMotion::new(20.0, 0.0, 0.0, RE);
        assert_eq!(lock.operating_point(1.0, 0.1).unwrap().op.sx, 1.0);
        // Spin-up at 1 mm/s: regularised, large negative, finite.
        let spin = WheelMotion::new(1e-3, 0.0, 10.0, RE);
        let sx = spin.operating_point(1.0, 0.5).unwrap().op.sx;
        assert!((sx - (1e-3 - 3.0) / 0.5).abs() < 1e-12);
        // Standstill: spinning wheel gives driving slip, a wheel at rest no slip.
        let rest = WheelMotion::new(0.0, 0.0, 0.0, RE);
        assert_eq!(rest.operating_point(1.0, 0.5).unwrap().op.sx, 0.0);
        let spin0 = WheelMotion::new(0.0, 0.0, 10.0, RE);
        assert!((spin0.operating_point(1.0, 0.5).unwrap().op.sx + 6.0).abs() < 1e-12);
        // Driving at speed.
        let drive = WheelMotion::new(20.0, 0.0, 80.0, RE);
        assert!((drive.operating_point(1.0, 0.1).unwrap().op.sx + 0.2).abs() < 1e-12);
    }

    #[test]
    fn reversing_is_forward_motion_turned_by_180_degrees() {
        let fwd = WheelMotion::new(12.0, 1.5, 35.0, RE);
        let rev = WheelMotion::new(-12.0, -1.5, -35.0, RE);
        let a = fwd.operating_point(3000.0, 0.1).unwrap();
        let b = rev.operating_point(3000.0, 0.1).unwrap();
        assert_eq!(b.direction, Direction::Reverse);
        assert_eq!(a.op, b.op);
        let tire = TireParams::fr70_14_si();
        for name in MODEL_NAMES {
            let m = AnyModel::from_name(name, tire).unwrap();
            let ta = a.direction.to_wheel_frame(m.evaluate(&a.op).unwrap());
            let tb = b.direction.to_wheel_frame(m.evaluate(&b.op).unwrap());
            assert_eq!(ta.fx, -tb.fx);
            assert_eq!(ta.fy, -tb.fy);
            assert_eq!(ta.mz, tb.mz);
            // Reverse braking pushes the wheel forwards (+x) in its own frame.
            assert!(tb.fx > 0.0, "{name}");
        }
    }

    #[test]
    fn bad_inputs_are_named_errors() {
        let cases = [
            (WheelMotion::new(f64::NAN, 0.0, 0.0, RE), 0.1),
            (WheelMotion::new(0.0, f64::INFINITY, 0.0, RE), 0.1),
            (WheelMotion::new(0.0, 0.0, 1e200, RE), 0.1),
            (WheelMotion::new(1.0, 0.0, 0.0, 0.0), 0.1),
            (WheelMotion::new(1.0, 0.0, 0.0, RE), 0.0),
        ];
        for (m, min_speed) in cases {
            let e = m.operating_point(1.0, min_speed).unwrap_err();
            assert!(
                matches!(
                    e,
                    Error::OutOfDomain {
                        model: KINEMATICS,
                        ..
                    }
                ),
                "{e}"
            );
        }
    }

    #[test]
    fn blend_is_continuous_through_standstill() {
        let tire = TireParams::fr70_14_si();
        for name in MODEL_NAMES {
            let m = AnyModel::from_name(name, tire).unwrap();
            for slip in [
                BodySlip { sx: 0.05, sy: 0.0 },
                BodySlip { sx: -0.3, sy: 0.1 },
                BodySlip { sx: 1.0, sy: -0.2 },
            ] {
                let at = |vx: f64| {
                    evaluate_wheel(&m, slip, 3000.0, vx.abs(), vx, 0.5)
                        .unwrap()
                        .traction
                };
                // Continuous at the band edges and at vx = 0.
                for vx in [-0.5, 0.0, 0.5] {
                    let (a, b) = (at(vx - 1e-9), at(vx + 1e-9));
                    assert!((a.fx - b.fx).abs() < 1e-3, "{name} {vx}: {a:?} {b:?}");
                    assert!((a.fy - b.fy).abs() < 1e-3, "{name} {vx}");
                }
                // Same force direction on both sides (no sign flip at standstill).
                assert_eq!(at(-1e-6).fx.signum(), at(1e-6).fx.signum(), "{name}");
            }
        }
    }
}
