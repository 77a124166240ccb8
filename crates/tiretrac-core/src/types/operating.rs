//! Operating point and the report's kinematics (eq. 1-9).
//!
//! Wheel-plane velocity `Vx = V cos(alpha)`, rolling velocity `Vr = Omega Re`,
//! slip velocities `Vcx = Vx - Vr`, `Vcy = V sin(alpha)`; slip parameters
//! `sx = Vcx / Vx` (eq. 5: 0 free rolling, `0 < sx < 1` braking, 1 locked wheel,
//! `sx < 0` driving) and `sy = Vcy / Vx = tan(alpha)` (eq. 7).

/// Largest magnitude accepted for any parameter or operating input (and the reciprocal
/// of the smallest positive parameter). Keeps every closed form far from overflow;
/// no physical tire comes near it.
pub const MAX_MAGNITUDE: f64 = 1e100;

use crate::types::error::{DomainError, Error};

/// One operating point of a tire.
///
/// The domain common to all models: `sx <= 1`, `|alpha| < 90 deg`, `fz >= 0`, `v >= 0`,
/// `|camber| < 90 deg`, a pressure (if given) positive, everything finite and of
/// magnitude at most [`MAX_MAGNITUDE`]. Models check it on evaluation and return
/// [`Error::OutOfDomain`] naming themselves.
///
/// Camber and inflation pressure default to `0` and the tyre's nominal pressure
/// ([`OperatingPoint::new`]); at those values every model is what it is without them.
/// The pressure acts through the tyre's operating-range laws
/// ([`OperatingRange`](crate::types::range::OperatingRange)): a model with given
/// [`TireParams`](crate::TireParams) holds at one pressure and does not read it. The
/// contact regions do not model camber: a non-zero camber is
/// [`DomainError::Undefined`] for every model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OperatingPoint {
    /// `sx` [-]: longitudinal slip parameter, eq. (5).
    pub sx: f64,
    /// `alpha` \[rad\]: slip angle, SAE sense (positive: travel to the right of the wheel plane).
    pub alpha: f64,
    /// `Fz` \[force\]: vertical tire load (positive; 0 = wheel off the ground).
    pub fz: f64,
    /// `V` [length/time]: travel speed (magnitude of the travel velocity).
    pub v: f64,
    /// `gamma` \[rad\]: camber (inclination) angle, SAE sense as the slip angle: positive
    /// when the top of the wheel leans to the right (`+y`) seen from behind, looking in
    /// the direction of travel. Default 0.
    pub camber: f64,
    /// `p` \[pressure\]: inflation pressure; `None` (the default) is the tyre's nominal
    /// pressure.
    pub pressure: Option<f64>,
}

/// The reason a model alone refuses a non-zero camber: camber reaches the models as its
/// equivalent slip angle through the operating-range laws, which know the tyre's radius.
pub const CAMBER_NOT_MODELLED: &str =
    "camber needs the operating-range laws (the tyre radius); the models alone take camber = 0";

impl OperatingPoint {
    /// An operating point from its four components, at zero camber and the nominal
    /// pressure.
    #[must_use]
    pub const fn new(sx: f64, alpha: f64, fz: f64, v: f64) -> Self {
        Self {
            sx,
            alpha,
            fz,
            v,
            camber: 0.0,
            pressure: None,
        }
    }

    /// This point at the camber `gamma` \[rad\].
    #[must_use]
    pub const fn with_camber(mut self, gamma: f64) -> Self {
        self.camber = gamma;
        self
    }

    /// This point at the inflation pressure `p` \[pressure\] (`None`: nominal).
    #[must_use]
    pub const fn with_pressure(mut self, p: Option<f64>) -> Self {
        self.pressure = p;
        self
    }

    /// Whether camber is `0` (either sign) and no pressure is given: the common case,
    /// tested on the fast path of the checked evaluation in a few instructions (a point
    /// with a pressure given takes the out-of-line check, then evaluates as usual).
    #[inline(always)]
    #[must_use]
    pub fn is_plain(&self) -> bool {
        ((self.camber.to_bits() << 1) | u64::from(self.pressure.is_some())) == 0
    }

    /// Whether camber and pressure are those every model evaluates: camber `0` and a
    /// nominal or valid pressure.
    #[inline(always)]
    #[must_use]
    pub fn camber_and_pressure_ok(&self) -> bool {
        let p_ok = match self.pressure {
            None => true,
            Some(p) => (1.0 / MAX_MAGNITUDE..=MAX_MAGNITUDE).contains(&p),
        };
        (self.camber == 0.0) & p_ok
    }

    /// Lateral slip parameter `sy = tan(alpha)`, eq. (7).
    #[inline]
    #[must_use]
    pub fn sy(&self) -> f64 {
        libm::tan(self.alpha)
    }

    /// Check the common domain; `model` names the model in the error.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] with the first violated condition.
    #[inline]
    pub fn check(&self, model: &'static str) -> Result<(), Error> {
        let (sx, alpha, fz, v) = (self.sx, self.alpha, self.fz, self.v);
        if in_domain(sx, alpha, fz, v) & self.camber_and_pressure_ok() {
            return Ok(());
        }
        Self::reason(sx, alpha, fz, v, model)?;
        self.camber_and_pressure_reason(model)
    }

    /// Which condition on camber and pressure fails (out of line).
    #[cold]
    #[inline(never)]
    fn camber_and_pressure_reason(&self, model: &'static str) -> Result<(), Error> {
        self.check_camber_and_pressure(model)?;
        if self.camber != 0.0 {
            return Err(Error::OutOfDomain {
                model,
                reason: DomainError::Undefined(CAMBER_NOT_MODELLED),
            });
        }
        Ok(())
    }

    /// Check the camber (finite, below 90 deg) and the pressure (finite and positive)
    /// without refusing a non-zero camber: what the operating-range laws take
    /// ([`RangeLaws::point`](crate::types::range::RangeLaws::point)).
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] naming `model` with the first violated condition.
    pub fn check_camber_and_pressure(&self, model: &'static str) -> Result<(), Error> {
        let fail = |reason| Err(Error::OutOfDomain { model, reason });
        let gamma = self.camber;
        if !gamma.is_finite() {
            return fail(DomainError::NonFinite("camber"));
        }
        if gamma.abs() >= core::f64::consts::FRAC_PI_2 {
            return fail(DomainError::CamberTooLarge(gamma));
        }
        if let Some(p) = self.pressure {
            if !p.is_finite() {
                return fail(DomainError::NonFinite("pressure"));
            }
            if p.abs() > MAX_MAGNITUDE {
                return fail(DomainError::TooLarge("pressure", p));
            }
            if p < 1.0 / MAX_MAGNITUDE {
                return fail(DomainError::NonPositivePressure(p));
            }
        }
        Ok(())
    }

    /// Which condition of [`check`](Self::check) fails (out of line: never on the hot path).
    #[cold]
    #[inline(never)]
    // The inputs by value (in registers), so the hot path need not store the point.
    fn reason(sx: f64, alpha: f64, fz: f64, v: f64, model: &'static str) -> Result<(), Error> {
        let fail = |reason| Err(Error::OutOfDomain { model, reason });
        for (name, x) in [("sx", sx), ("alpha", alpha), ("fz", fz), ("v", v)] {
            if !x.is_finite() {
                return fail(DomainError::NonFinite(name));
            }
            if x.abs() > MAX_MAGNITUDE {
                return fail(DomainError::TooLarge(name, x));
            }
        }
        if sx > 1.0 {
            return fail(DomainError::SlipBeyondLock(sx));
        }
        if alpha.abs() >= core::f64::consts::FRAC_PI_2 {
            return fail(DomainError::SlipAngleTooLarge(alpha));
        }
        if fz < 0.0 {
            return fail(DomainError::NegativeLoad(fz));
        }
        if v < 0.0 {
            return fail(DomainError::NegativeSpeed(v));
        }
        Ok(())
    }

    /// Sliding speed of fully developed sliding, `Vs = Vc = V cos(alpha) sqrt(sx^2 + sy^2)`
    /// (eq. 9 with `Vs = Vc`, the speed entering the friction law eq. 30).
    #[inline]
    #[must_use]
    pub fn sliding_speed(&self) -> f64 {
        sliding_speed(self.v, self.alpha, self.sx)
    }
}

/// Whether `(sx, alpha, fz, v)` lies in the common domain of [`OperatingPoint`]: the
/// fast path of [`OperatingPoint::check`], equivalent to all its conditions (each
/// comparison fails for NaN; the bounds exclude infinities and magnitudes beyond
/// [`MAX_MAGNITUDE`]). Branch-free (`&`, not `&&`), so a loop over many points
/// vectorises.
#[inline(always)]
#[must_use]
pub fn in_domain(sx: f64, alpha: f64, fz: f64, v: f64) -> bool {
    (-MAX_MAGNITUDE..=1.0).contains(&sx)
        & (alpha.abs() < core::f64::consts::FRAC_PI_2)
        & (0.0..=MAX_MAGNITUDE).contains(&fz)
        & (0.0..=MAX_MAGNITUDE).contains(&v)
}

/// Whether `(sx, alpha, fz, v)` lies in the common domain with the wheel on the ground
/// (`fz > 0`): [`in_domain`] and `fz != 0` in one test (`0 < fz` instead of
/// `0 <= fz` and `fz != 0`), the common case of the checked evaluation.
#[inline(always)]
#[must_use]
pub(crate) fn in_domain_with_contact(sx: f64, alpha: f64, fz: f64, v: f64) -> bool {
    (-MAX_MAGNITUDE..=1.0).contains(&sx)
        & (alpha.abs() < core::f64::consts::FRAC_PI_2)
        & (0.0 < fz)
        & (fz <= MAX_MAGNITUDE)
        & (0.0..=MAX_MAGNITUDE).contains(&v)
}

/// Sliding speed `Vs = V cos(alpha) sqrt(sx^2 + tan(alpha)^2)` [length/time].
///
/// Written as `V hypot(sx cos(alpha), sin(alpha))` so it stays finite near 90 deg.
#[inline]
#[must_use]
pub fn sliding_speed(v: f64, alpha: f64, sx: f64) -> f64 {
    let (s, c) = libm::sincos(alpha);
    v * libm::hypot(sx * c, s)
}

/// Rolling velocity `Vr = Vx (1 - sx) = V cos(alpha) (1 - sx)` (eq. 4-5).
#[inline]
#[must_use]
pub fn rolling_velocity(v: f64, alpha: f64, sx: f64) -> f64 {
    v * libm::cos(alpha) * (1.0 - sx)
}

/// Longitudinal slip from the wheel spin: `sx = 1 - Omega Re / (V cos(alpha))` (eq. 2, 5).
///
/// `omega` [rad/time] is the wheel spin, `re` \[length\] the effective rolling radius
/// (eq. 2: `Re = Vx / Omega` in free rolling). Braking gives `0 < sx <= 1`
/// (`omega = 0`: lock), driving gives `sx < 0`. Returns `None` when `V cos(alpha)` is
/// zero or the result is not finite (the slip parameter is then undefined).
///
/// This is the report's definition only (forward travel, `V cos(alpha) > 0`). For a
/// simulator, [`WheelMotion`](crate::sim::wheel::WheelMotion) takes the wheel-frame velocity
/// and spin and handles reversing and standstill; [`Wheel`](crate::sim::transient::Wheel) adds
/// the transient slip that a time-stepping integrator needs at low speed.
#[must_use]
pub fn longitudinal_slip(v: f64, alpha: f64, omega: f64, re: f64) -> Option<f64> {
    let vx = v * libm::cos(alpha);
    let sx = 1.0 - omega * re / vx;
    (vx > 0.0 && sx.is_finite()).then_some(sx)
}

/// Lateral slip parameter `sy = tan(alpha)` (eq. 7).
#[inline]
#[must_use]
pub fn lateral_slip(alpha: f64) -> f64 {
    libm::tan(alpha)
}

/// Wheel spin that produces slip `sx`: `Omega = V cos(alpha) (1 - sx) / Re` (inverse of
/// [`longitudinal_slip`]).
#[must_use]
pub fn wheel_spin(v: f64, alpha: f64, sx: f64, re: f64) -> f64 {
    rolling_velocity(v, alpha, sx) / re
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_edges() {
        let ok = OperatingPoint::new(1.0, 1.5, 0.0, 0.0);
        assert!(ok.check("m").is_ok());
        let cases = [
            OperatingPoint::new(1.0 + 1e-12, 0.0, 1.0, 1.0),
            OperatingPoint::new(0.0, core::f64::consts::FRAC_PI_2, 1.0, 1.0),
            OperatingPoint::new(0.0, -core::f64::consts::FRAC_PI_2, 1.0, 1.0),
            OperatingPoint::new(0.0, 0.0, -1e-300, 1.0),
            OperatingPoint::new(0.0, 0.0, 1.0, -1.0),
            OperatingPoint::new(f64::NAN, 0.0, 1.0, 1.0),
            OperatingPoint::new(0.0, 0.0, f64::INFINITY, 1.0),
            OperatingPoint::new(-1e101, 0.0, 1.0, 1.0),
        ];
        for op in cases {
            assert!(
                matches!(op.check("m"), Err(Error::OutOfDomain { model: "m", .. })),
                "{op:?}"
            );
        }
    }

    #[test]
    fn camber_and_pressure_are_checked_and_named() {
        let op = OperatingPoint::new(0.1, 0.05, 1000.0, 25.0);
        assert!(op.check("m").is_ok());
        assert!(op.with_pressure(Some(2.4e5)).check("m").is_ok());
        let reason = |op: OperatingPoint| match op.check("m") {
            Err(Error::OutOfDomain { model: "m", reason }) => reason.code(),
            other => panic!("{other:?}"),
        };
        assert_eq!(reason(op.with_camber(f64::NAN)), "non_finite");
        assert_eq!(reason(op.with_camber(2.0)), "camber_too_large");
        assert_eq!(reason(op.with_camber(0.02)), "undefined");
        assert_eq!(reason(op.with_pressure(Some(0.0))), "non_positive_pressure");
        assert_eq!(
            reason(op.with_pressure(Some(-1.0))),
            "non_positive_pressure"
        );
        assert_eq!(reason(op.with_pressure(Some(f64::INFINITY))), "non_finite");
        assert_eq!(reason(op.with_pressure(Some(1e101))), "too_large");
        // The common conditions are reported first.
        assert_eq!(
            reason(op.with_camber(0.02).with_pressure(Some(0.0))),
            "non_positive_pressure"
        );
        let bad = OperatingPoint::new(2.0, 0.0, 1.0, 1.0).with_camber(0.1);
        assert_eq!(reason(bad), "slip_beyond_lock");
        // Defaults: zero camber, nominal pressure.
        assert_eq!(OperatingPoint::default().camber, 0.0);
        assert_eq!(OperatingPoint::new(0.0, 0.0, 1.0, 1.0).pressure, None);
        assert!(op.camber_and_pressure_ok());
        assert!(!op.with_camber(-0.0001).camber_and_pressure_ok());
        assert!(op.is_plain() && op.with_camber(-0.0).is_plain());
        assert!(!op.with_camber(1e-300).is_plain());
        assert!(!op.with_camber(f64::NAN).is_plain());
        assert!(!op.with_pressure(Some(1.0)).is_plain());
    }

    #[test]
    fn the_fused_test_is_the_domain_on_the_ground() {
        let half_pi = core::f64::consts::FRAC_PI_2;
        let values = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            MAX_MAGNITUDE,
            -MAX_MAGNITUDE,
            MAX_MAGNITUDE * (1.0 + f64::EPSILON),
            -MAX_MAGNITUDE * (1.0 + f64::EPSILON),
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            1.0,
            1.0 + f64::EPSILON,
            half_pi,
            -half_pi,
            half_pi * (1.0 - f64::EPSILON),
            -5.0,
            25.0,
        ];
        for &sx in &values {
            for &alpha in &values {
                for &fz in &values {
                    for &v in &values {
                        let op = OperatingPoint::new(sx, alpha, fz, v);
                        let want = op.check("m").is_ok() && fz != 0.0;
                        assert_eq!(in_domain_with_contact(sx, alpha, fz, v), want, "{op:?}");
                        assert_eq!(in_domain(sx, alpha, fz, v), op.check("m").is_ok());
                    }
                }
            }
        }
    }

    #[test]
    fn kinematics_round_trip_and_lock() {
        let (v, alpha, re) = (25.0, 0.1, 1.1);
        for sx in [-2.0, -0.3, 0.0, 0.2, 0.999, 1.0] {
            let omega = wheel_spin(v, alpha, sx, re);
            let back = longitudinal_slip(v, alpha, omega, re).unwrap();
            assert!((back - sx).abs() < 1e-12, "{sx} -> {back}");
        }
        assert_eq!(longitudinal_slip(v, alpha, 0.0, re), Some(1.0));
        assert_eq!(longitudinal_slip(0.0, alpha, 1.0, re), None);
        // At lock the sliding speed is the travel speed (report p. 10, eq. after 9).
        assert!((sliding_speed(v, alpha, 1.0) - v).abs() < 1e-12);
        // sliding speed = V cos(alpha) sqrt(sx^2 + tan^2 alpha)
        let direct = v * libm::cos(alpha) * libm::sqrt(0.04 + libm::tan(alpha).powi(2));
        assert!((sliding_speed(v, alpha, 0.2) - direct).abs() < 1e-12);
    }
}
