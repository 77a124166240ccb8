//! Many operating points through the operating-range laws ([`RangeLaws`]): each point's
//! tyre (its load and pressure), slip angle (ply steer, camber's equivalent slip) and
//! offset forces from [`RangeLaws::point`], point by point, and the contact kernel on
//! [`WIDTH`] points at a time with one tyre per lane (`TireData<Lanes<WIDTH>>`).
//!
//! Every result equals the point's scalar evaluation through the laws
//! ([`RangeLaws::point`], the model at [`RangedPoint::op`] with [`RangedPoint::tire`],
//! [`RangedPoint::finish`]) bit for bit, errors included: the lanes run the scalar
//! kernel's operations in the same order (as the slice API's lane kernel does), and a
//! point outside the kernel's fast domain (off the ground, out of range) is evaluated
//! by the scalar path itself. With `std` on x86-64 and the `simd` feature the loop is
//! compiled for AVX2 where the CPU has it.

use crate::batch::PointKernel;
use crate::contact::model::{Forces, Given, Kernel};
use crate::num::lanes::Lanes;
use crate::types::error::{overflow, Error};
use crate::types::operating::{in_domain_with_contact, OperatingPoint};
use crate::types::params::TireData;
use crate::types::range::{RangeLaws, RangedPoint};
use crate::types::slip::Slip;
use crate::types::traction::Traction;

/// Points per vector, one tyre per lane.
pub(crate) const WIDTH: usize = 8;

/// `ops` through `laws` with `model` (its tyre the one at the laws' reference
/// condition) into `out` (`out.len() == ops.len()`, checked by the caller): the
/// [module documentation](self). `point_by_point` is the scalar path through the laws
/// (`TractionModel::evaluate_ranged_into`'s default), for the points outside the
/// kernel's fast domain.
pub(crate) fn evaluate_ranged<M, F>(
    model: &M,
    laws: &RangeLaws,
    ops: &[OperatingPoint],
    out: &mut [Result<Traction, Error>],
    point_by_point: F,
) where
    M: Kernel + PointKernel,
    F: Fn(&OperatingPoint) -> Result<Traction, Error>,
{
    #[cfg(all(feature = "std", feature = "simd", target_arch = "x86_64"))]
    if let Some(token) = pulp::x86::V3::try_new() {
        return token.vectorize(Run {
            model,
            laws,
            ops,
            out,
            point_by_point,
        });
    }
    chunks(model, laws, ops, out, &point_by_point);
}

/// The loop over chunks of [`WIDTH`] points (always inlined: compiled for the
/// instruction set of the function it runs in).
#[inline(always)]
fn chunks<M: Kernel + PointKernel, F: Fn(&OperatingPoint) -> Result<Traction, Error>>(
    model: &M,
    laws: &RangeLaws,
    ops: &[OperatingPoint],
    out: &mut [Result<Traction, Error>],
    point_by_point: &F,
) {
    for (ops, out) in ops.chunks(WIDTH).zip(out.chunks_mut(WIDTH)) {
        chunk::<M, F, WIDTH>(model, laws, ops, out, point_by_point);
    }
}

/// The loop as the operation of pulp's `vectorize` (a type whose `call` is always
/// inlined into the `#[target_feature]` function).
#[cfg(all(feature = "std", feature = "simd", target_arch = "x86_64"))]
struct Run<'a, M, F> {
    model: &'a M,
    laws: &'a RangeLaws,
    ops: &'a [OperatingPoint],
    out: &'a mut [Result<Traction, Error>],
    point_by_point: F,
}

#[cfg(all(feature = "std", feature = "simd", target_arch = "x86_64"))]
impl<M, F> pulp::NullaryFnOnce for Run<'_, M, F>
where
    M: Kernel + PointKernel,
    F: Fn(&OperatingPoint) -> Result<Traction, Error>,
{
    type Output = ();

    #[inline(always)]
    fn call(self) {
        chunks(
            self.model,
            self.laws,
            self.ops,
            self.out,
            &self.point_by_point,
        );
    }
}

/// At most `N` points: the laws point by point, the kernel on `N` lanes.
#[inline(always)]
fn chunk<M, F, const N: usize>(
    model: &M,
    laws: &RangeLaws,
    ops: &[OperatingPoint],
    out: &mut [Result<Traction, Error>],
    point_by_point: &F,
) where
    M: Kernel + PointKernel,
    F: Fn(&OperatingPoint) -> Result<Traction, Error>,
{
    let (base, name) = (model.point_tire(), model.point_name());
    let mut lanes: [Option<RangedPoint>; N] = [None; N];
    for ((op, slot), lane) in ops.iter().zip(out.iter_mut()).zip(lanes.iter_mut()) {
        match laws.point(base, op, name) {
            Err(e) => *slot = Err(e),
            Ok(p) if in_domain_with_contact(p.op.sx, p.op.alpha, p.op.fz, p.op.v) => {
                *lane = Some(p);
            }
            // Off the ground or outside the domain: the scalar path's result or error.
            Ok(_) => *slot = point_by_point(op),
        }
    }
    // A lane in the kernel's domain stands in for the others.
    let Some(stand_in) = lanes.iter().flatten().next().copied() else {
        return;
    };
    let zero = Lanes::<N>([0.0; N]);
    let mut tire = TireData {
        contact_length: zero,
        carcass_stiffness_x: zero,
        carcass_stiffness_y: zero,
        braking_stiffness: zero,
        cornering_stiffness: zero,
        static_friction: zero,
        speed_sensitivity: zero,
        sliding_friction_x: zero,
        sliding_friction_y: zero,
    };
    let (mut sx, mut alpha, mut fz, mut v) = (zero, zero, zero, zero);
    for (i, lane) in lanes.iter().enumerate() {
        let p = lane.as_ref().unwrap_or(&stand_in);
        let d = p.tire.data();
        tire.contact_length.0[i] = d.contact_length;
        tire.carcass_stiffness_x.0[i] = d.carcass_stiffness_x;
        tire.carcass_stiffness_y.0[i] = d.carcass_stiffness_y;
        tire.braking_stiffness.0[i] = d.braking_stiffness;
        tire.cornering_stiffness.0[i] = d.cornering_stiffness;
        tire.static_friction.0[i] = d.static_friction;
        tire.speed_sensitivity.0[i] = d.speed_sensitivity;
        tire.sliding_friction_x.0[i] = d.sliding_friction_x;
        tire.sliding_friction_y.0[i] = d.sliding_friction_y;
        sx.0[i] = p.op.sx;
        alpha.0[i] = p.op.alpha;
        fz.0[i] = p.op.fz;
        v.0[i] = p.op.v;
    }
    let slip = Slip::of(sx, alpha, &tire);
    let at = Given {
        tire: &tire,
        slip: &slip,
        fz,
        v,
    };
    // As the scalar kernel: a model without an aligning moment computes none.
    let f = if model.point_has_aligning_moment() {
        model.forces_with::<Lanes<N>, TireData<Lanes<N>>, true>(at)
    } else {
        model.forces_with::<Lanes<N>, TireData<Lanes<N>>, false>(at)
    };
    for (i, (lane, slot)) in lanes.iter().zip(out.iter_mut()).enumerate() {
        if let Some(p) = lane {
            let t = Forces {
                fx: f.fx.0[i],
                fy: f.fy.0[i],
                mz: f.mz.map(|m| m.0[i]),
                adhesion_limit: f.adhesion_limit.0[i],
                transition_limit: f.transition_limit.0[i],
            }
            .traction();
            *slot = if t.is_finite() {
                Ok(p.finish(t))
            } else {
                Err(overflow(name))
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::types::params::TireParams;
    use crate::types::range::RangeLaws;
    use crate::{
        AnyModel, BatchError, Error, OperatingPoint, Traction, TractionModel, MODEL_NAMES,
    };

    /// The scalar path through the laws: what every slot must equal.
    fn reference(
        model: &AnyModel,
        laws: &RangeLaws,
        op: &OperatingPoint,
    ) -> Result<Traction, Error> {
        crate::models::model::ranged_point(model, laws, op)
    }

    fn bits(r: &Result<Traction, Error>) -> Result<[u64; 6], Error> {
        r.map(|t| {
            [
                t.fx.to_bits(),
                t.fy.to_bits(),
                t.mz.map_or(1, f64::to_bits),
                t.adhesion_limit.to_bits(),
                t.transition_limit.to_bits(),
                u64::from(t.mode.code()),
            ]
        })
    }

    /// Every model, laws with every offset and the camber and pressure terms, on a grid
    /// with lock, driving, zero slip, the wheel off the ground, camber, pressures and
    /// invalid points of each input in one batch: bit for bit the scalar path, errors
    /// included, for batch lengths that are not multiples of the lane width.
    #[test]
    fn every_point_equals_the_scalar_path_through_the_laws() {
        let laws = RangeLaws::fr70_14_si_with_every_term();
        let p0 = laws.nominal_pressure;
        let mut ops = Vec::new();
        for &sx in &[-0.6, -0.05, 0.0, 0.03, 0.2, 1.0, 1.5] {
            for &deg in &[-12.0f64, 0.0, 2.0, 25.0, 95.0] {
                for &fz in &[0.0, 900.0, 4448.0, 9000.0, -5.0] {
                    for (camber, pressure) in [
                        (0.0, None),
                        (0.05, Some(1.2 * p0)),
                        (-0.03, Some(0.8 * p0)),
                        (2.0, None),
                        (0.0, Some(-1.0)),
                    ] {
                        ops.push(
                            OperatingPoint::new(sx, deg.to_radians(), fz, 20.0)
                                .with_camber(camber)
                                .with_pressure(pressure),
                        );
                    }
                }
            }
        }
        let mut compared = [0usize; 2];
        for name in MODEL_NAMES {
            let model = AnyModel::from_name(name, TireParams::fr70_14_si()).unwrap();
            for n in [ops.len(), ops.len() - 3, 5] {
                let ops = &ops[..n];
                let mut out = vec![reference(&model, &laws, &ops[0]); n];
                out.iter_mut().for_each(|o| {
                    *o = Err(Error::InvalidParameter {
                        field: "unset",
                        value: 0.0,
                        requirement: "",
                    })
                });
                model.evaluate_ranged_into(&laws, ops, &mut out).unwrap();
                for (op, got) in ops.iter().zip(&out) {
                    let want = reference(&model, &laws, op);
                    assert_eq!(bits(got), bits(&want), "{name} {op:?}");
                    compared[usize::from(want.is_ok())] += 1;
                }
            }
        }
        assert!(compared[0] > 1000 && compared[1] > 1000, "{compared:?}");
        let model = AnyModel::from_name("sakai", TireParams::fr70_14_si()).unwrap();
        let mut short = vec![reference(&model, &laws, &ops[0]); 2];
        assert_eq!(
            model.evaluate_ranged_into(&laws, &ops[..3], &mut short),
            Err(BatchError::LengthMismatch {
                inputs: 3,
                outputs: 2
            })
        );
    }
}
