//! The exact slopes `d(Fx, Fy, Mz)/d(sx, alpha, V)` of a model, without `std`: the model
//! kernel run once with a three-component forward dual number ([`Dual`]), the same generic code the
//! evaluation runs with `f64` (see [`Scalar`]). The simulator's spin update
//! ([`SpinWheel`](crate::sim::spin::SpinWheel)) needs only these; the full
//! derivatives (feature `derivatives`) use num-dual, which needs `std`.
//!
//! The branches compare real parts, so at a mode boundary the slope is that of the
//! branch taken (the conventions of the `derivatives` module); at lock it is taken at
//! `sx = 1 - 2^-30` (the left-hand slope), at zero slip along `sx` (the direction in
//! which `sx` moves the slip away from zero).

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::contact::model::{Given, Kernel};
use crate::models::model::TractionModel;
use crate::num::scalar::{Scalar, Select};
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::params::{TireParams, TireValues};
use crate::types::slip::Slip;

/// Seeds of a [`Dual`]: `sx`, `alpha`, `V`.
const N: usize = 3;

/// A forward dual number `re + d . eps` (`eps_i eps_j = 0`): the value and its
/// derivatives with respect to `sx`, `alpha` and `V`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual {
    re: f64,
    d: [f64; N],
}

/// `a x + b y` component by component.
#[inline(always)]
fn axpby(a: f64, x: [f64; N], b: f64, y: [f64; N]) -> [f64; N] {
    core::array::from_fn(|k| a * x[k] + b * y[k])
}

impl Dual {
    const fn new(re: f64, d: [f64; N]) -> Self {
        Self { re, d }
    }
}

impl Add for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, axpby(1.0, self.d, 1.0, o.d))
    }
}
impl Sub for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, axpby(1.0, self.d, -1.0, o.d))
    }
}
impl Mul for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, axpby(o.re, self.d, self.re, o.d))
    }
}
impl Div for Dual {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let q = self.re * inv;
        Self::new(q, axpby(inv, self.d, -q * inv, o.d))
    }
}
impl Neg for Dual {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.re, self.d.map(|x| -x))
    }
}
impl Add<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: f64) -> Self {
        Self::new(self.re + o, self.d)
    }
}
impl Sub<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: f64) -> Self {
        Self::new(self.re - o, self.d)
    }
}
impl Mul<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        Self::new(self.re * o, self.d.map(|x| x * o))
    }
}
impl Div<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: f64) -> Self {
        Self::new(self.re / o, self.d.map(|x| x / o))
    }
}

impl Scalar for Dual {
    type Mask = bool;

    #[inline(always)]
    fn all(mask: bool) -> bool {
        mask
    }
    #[inline(always)]
    fn any(mask: bool) -> bool {
        mask
    }
    #[inline(always)]
    fn cst(x: f64) -> Self {
        Self::new(x, [0.0; N])
    }
    #[inline(always)]
    fn is_lt(self, other: Self) -> bool {
        self.re < other.re
    }
    #[inline(always)]
    fn is_le(self, other: Self) -> bool {
        self.re <= other.re
    }
    #[inline(always)]
    fn is_gt(self, other: Self) -> bool {
        self.re > other.re
    }
    #[inline(always)]
    fn is_ge(self, other: Self) -> bool {
        self.re >= other.re
    }
    #[inline(always)]
    fn is_eq(self, other: Self) -> bool {
        self.re == other.re
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn branch<R: Select<Self>>(
        mask: bool,
        then: impl FnOnce() -> R,
        otherwise: impl FnOnce() -> R,
    ) -> R {
        if mask {
            then()
        } else {
            otherwise()
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = libm::sqrt(self.re);
        Self::new(r, self.d.map(|x| 0.5 * x / r))
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        if self.re >= other.re {
            self
        } else {
            other
        }
    }
    #[inline(always)]
    fn clamp(self, lo: f64, hi: f64) -> Self {
        if self.re < lo {
            Self::cst(lo)
        } else if self.re > hi {
            Self::cst(hi)
        } else {
            self
        }
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = crate::num::trig::sin_cos(self.re);
        (
            Self::new(s, self.d.map(|x| x * c)),
            Self::new(c, self.d.map(|x| -x * s)),
        )
    }
    #[inline(always)]
    fn unit(x: Self, y: Self) -> ((Self, Self), Self) {
        let ((ex, ey), h) = crate::num::trig::unit(x.re, y.re);
        if h > 0.0 {
            let dh = axpby(ex, x.d, ey, y.d);
            let inv = 1.0 / h;
            return (
                (
                    Self::new(ex, axpby(inv, x.d, -ex * inv, dh)),
                    Self::new(ey, axpby(inv, y.d, -ey * inv, dh)),
                ),
                Self::new(h, dh),
            );
        }
        // The zero vector: the direction in which it leaves zero, along the one seed
        // that moves it (the caller seeds one slip at a time there).
        let mut best = (0.0, 0.0, 0.0);
        for k in 0..N {
            let n2 = x.d[k] * x.d[k] + y.d[k] * y.d[k];
            if n2 > best.2 {
                best = (x.d[k], y.d[k], n2);
            }
        }
        let z = Self::cst(0.0);
        if !(best.2 > 0.0 && best.2.is_finite()) {
            return ((z, z), z);
        }
        let n = libm::sqrt(best.2);
        let (ex, ey) = (best.0 / n, best.1 / n);
        (
            (Self::cst(ex), Self::cst(ey)),
            Self::new(0.0, axpby(ex, x.d, ey, y.d)),
        )
    }
    #[inline(always)]
    fn product<const K: usize>(factors: [Self; K]) -> Self {
        factors.iter().fold(Self::cst(1.0), |p, &f| p * f)
    }
}

/// A tire's parameters as constants of [`Dual`].
struct Constant<'a>(&'a TireParams);

macro_rules! constant_values {
    ($($field:ident)*) => {
        impl TireValues<Dual> for Constant<'_> {
            $(
                #[inline(always)]
                fn $field(&self) -> Dual {
                    Dual::cst(self.0.$field())
                }
            )*
        }
    };
}
constant_values!(
    contact_length carcass_stiffness_x carcass_stiffness_y braking_stiffness
    cornering_stiffness static_friction speed_sensitivity sliding_friction_x
    sliding_friction_y
);

/// Where the slope at lock is taken: `sx = 1 - 2^-30` (the left-hand slope).
const LOCK_OFFSET: f64 = 1.0 / (1u64 << 30) as f64;

/// The derivatives of `(Fx, Fy, Mz)` with respect to `(sx, alpha, V)` (model frame).
pub(crate) type Slopes = [Option<[f64; N]>; 3];

/// `d(Fx, Fy, Mz)/d(sx, alpha, V)` of `model` at `op` (model frame; checked like
/// [`evaluate`](TractionModel::evaluate)); zero with `Fz = 0`. At zero slip `sx` and
/// `alpha` are taken in two passes (each along the direction in which it moves the slip
/// away from zero).
///
/// # Errors
/// As [`evaluate`](TractionModel::evaluate); [`DomainError::Undefined`] where a slope
/// is not finite.
pub(crate) fn slopes<M: Kernel + TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
) -> Result<Slopes, Error> {
    op.check(model.name())?;
    if op.fz == 0.0 {
        let zero = Some([0.0; N]);
        return Ok([zero, zero, model.has_aligning_moment().then_some([0.0; N])]);
    }
    let sx = if op.sx >= 1.0 {
        1.0 - LOCK_OFFSET
    } else {
        op.sx
    };
    let tire = Constant(model.tire());
    let run = |seed_sx: bool, seed_alpha: bool, seed_v: bool| {
        let seed = |on: bool, k: usize| {
            let mut d = [0.0; N];
            if on {
                d[k] = 1.0;
            }
            d
        };
        let slip = Slip::of(
            Dual::new(sx, seed(seed_sx, 0)),
            Dual::new(op.alpha, seed(seed_alpha, 1)),
            &tire,
        );
        model.forces_with::<Dual, Constant<'_>, true>(Given {
            tire: &tire,
            slip: &slip,
            fz: Dual::cst(op.fz),
            v: Dual::new(op.v, seed(seed_v, 2)),
        })
    };
    let mut out = if sx == 0.0 && op.alpha == 0.0 {
        let (a, b) = (run(true, false, true), run(false, true, false));
        let join = |x: Dual, y: Dual| [x.d[0], y.d[1], x.d[2]];
        [
            Some(join(a.fx, b.fx)),
            Some(join(a.fy, b.fy)),
            a.mz.zip(b.mz).map(|(x, y)| join(x, y)),
        ]
    } else {
        let f = run(true, true, true);
        [Some(f.fx.d), Some(f.fy.d), f.mz.map(|m| m.d)]
    };
    let finite = |d: &[f64; N]| d.iter().all(|x| x.is_finite());
    if out.iter().flatten().all(finite) {
        // No aligning moment: nothing to differentiate.
        if !model.has_aligning_moment() {
            out[2] = None;
        }
        Ok(out)
    } else {
        Err(Error::OutOfDomain {
            model: model.name(),
            reason: DomainError::Undefined(
                "a slope of the forces is not finite at this operating point",
            ),
        })
    }
}

#[cfg(all(test, feature = "derivatives"))]
mod tests {
    use super::*;
    use crate::{AnyModel, MODEL_NAMES};

    #[test]
    fn the_slope_is_the_derivatives_modules() {
        // Against num-dual's input Jacobian: the same kernel, the same branches.
        for name in MODEL_NAMES {
            let m = AnyModel::from_name(name, TireParams::fr70_14()).unwrap();
            for (sx, alpha) in [
                (0.0, 0.0),
                (0.05, 0.02),
                (-0.3, -0.1),
                (0.4, 0.15),
                (1.0, 0.05),
                (1.0, 0.0),
                (0.0, 0.1),
            ] {
                let op = OperatingPoint::new(sx, alpha, 1000.0, 25.0);
                let j = m.input_jacobian(&op).unwrap();
                let [fx, fy, mz] = slopes(&m, &op).unwrap();
                let close = |a: [f64; 3], b: crate::derivatives::InputGradient| {
                    [(a[0], b.sx), (a[1], b.alpha), (a[2], b.v)]
                        .iter()
                        .all(|(x, y)| (x - y).abs() <= 1e-12 * (1.0 + y.abs()))
                };
                assert!(close(fx.unwrap(), j.fx), "{name} {op:?}: {fx:?} {:?}", j.fx);
                assert!(close(fy.unwrap(), j.fy), "{name} {op:?}");
                assert_eq!(mz.is_some(), j.mz.is_some());
                if let (Some(a), Some(b)) = (mz, j.mz) {
                    assert!(close(a, b), "{name} {op:?}");
                }
            }
        }
    }
}
