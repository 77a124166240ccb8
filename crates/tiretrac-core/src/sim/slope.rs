//! The exact slopes `d(Fx, Fy, Mz)/d(sx, alpha, V)` of a model, without any feature: the
//! model kernel run once with a three-component forward dual number
//! ([`Dual`](dual::Dual)), the same generic code the evaluation runs with `f64` (see
//! [`Scalar`]). The simulator's spin update ([`SpinWheel`](crate::sim::spin::SpinWheel))
//! needs only these, so it does not need the `derivatives` feature.
//!
//! The branches compare real parts, so at a mode boundary the slope is that of the
//! branch taken (the conventions of the `derivatives` module); at lock it is taken at
//! `sx = 1 - 2^-30` (the left-hand slope), at zero slip along `sx` (the direction in
//! which `sx` moves the slip away from zero).

use crate::contact::model::{Given, Kernel};
use crate::models::model::TractionModel;
use crate::num::dual;
use crate::num::scalar::Scalar;
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::params::{TireParams, TireValues};
use crate::types::slip::Slip;

/// Seeds of a [`Dual`]: `sx`, `alpha`, `V`.
const N: usize = 3;

/// The dual number of the slopes.
type Dual = dual::Dual<N>;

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
        // Against the derivatives module's input Jacobian: the same kernel and branches.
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
