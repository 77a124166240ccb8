//! The lane block kernel: one block of staged points, `N` at a time, through the model's
//! generic physics (the contact model's forces in any number type) in [`Lanes<N>`].
//!
//! Per vector of `N` points: the domain test of every lane ([`in_domain`], the fast path
//! of [`OperatingPoint::check`](crate::OperatingPoint::check)); lanes outside it, off
//! the ground (`Fz = 0`) or past the block's end are replaced by a lane that is in
//! contact (so they cannot send the others down a rare branch) and get their result
//! apart: an invalid point the error of the scalar
//! [`evaluate`](crate::TractionModel::evaluate) (so the batch reports the same
//! `BatchError::Point { index, error }` under both `OnInvalid` policies), a point off
//! the ground [`Traction::no_contact`]. Then [`Slip::of`] and the model's forces in
//! lanes, the overflow test per lane (the scalar path's
//! [`DomainError::Overflow`](crate::DomainError::Overflow)), the mode from the limits
//! and the stores.

use crate::batch::PointKernel;
use crate::batch::{
    drive_block, BatchSummary, Block, Inputs, OnInvalid, Outputs, Staged, StagedOut, BLOCK,
};
use crate::contact::model::{Given, Kernel};
use crate::types::error::overflow;
use crate::types::error::BatchError;
use crate::types::operating::in_domain;
use crate::types::slip::Slip;
use crate::types::traction::{Traction, TractionMode};

use crate::num::lanes::{LaneMask, Lanes};
use crate::num::scalar::Scalar;
use crate::types::params::{TireParams, TireValues};

/// One block of staged points (`m <= BLOCK` of them) through the lane kernel of `model`,
/// `N` points at a time, into `results` (failing points recorded with
/// [`StagedOut::fail`]). With `MOMENT` the moment is computed (for a model that has
/// one), without it `mz` is not computed and its staged values are NaN.
///
/// Every staged value equals the scalar [`evaluate`](crate::TractionModel::evaluate)'s for that
/// point, bit for bit, and every failing point has its error; without `MOMENT` a point
/// whose moment alone would be beyond the floating-point range is not an error (its
/// moment is not computed).
///
/// Always inlined: inside a function compiled with wider vector instructions (AVX2,
/// AVX-512 target features) the lane loops are vectorised at that width.
#[inline(always)]
pub(crate) fn lane_block<M: Kernel + PointKernel + ?Sized, const N: usize, const MOMENT: bool>(
    model: &M,
    staged: &Staged,
    m: usize,
    results: &mut StagedOut,
) {
    let m = m.min(BLOCK);
    let tire = LaneTire(model.point_tire());
    let has_moment = model.point_has_aligning_moment();
    let mut j = 0;
    while j < m {
        let lanes = N.min(m - j);
        let load = |a: &[f64; BLOCK]| -> Lanes<N> {
            match a.get(j..j + N) {
                Some(x) => Lanes(core::array::from_fn(|i| x[i % N])),
                // A width that does not divide the block: the last vector wraps.
                None => Lanes(core::array::from_fn(|i| a[(j + i) % BLOCK])),
            }
        };
        let (sx, alpha, fz, v) = (
            load(&staged.sx),
            load(&staged.alpha),
            load(&staged.fz),
            load(&staged.v),
        );
        let in_block = LaneMask(core::array::from_fn(|i| i < lanes));
        let valid = domain(sx, alpha, fz, v) & in_block;
        let contact = valid & !fz.is_eq(Lanes::splat(0.0));
        let all = contact.all();
        let (sx, alpha, fz, v) = if all {
            (sx, alpha, fz, v)
        } else {
            // A lane in contact stands in for the others (if there is none, no lane is
            // computed), so that they cannot send the vector down a rare branch.
            let Some(k) = contact.0.iter().position(|&c| c) else {
                for i in 0..lanes {
                    finish_apart(model, staged, results, j + i, valid.0[i], has_moment);
                }
                j += N;
                continue;
            };
            let stand_in = |x: Lanes<N>| Lanes::select(contact, x, Lanes::splat(x.0[k]));
            (stand_in(sx), stand_in(alpha), stand_in(fz), stand_in(v))
        };
        let slip = Slip::of(sx, alpha, &tire);
        let at = Given {
            tire: &tire,
            slip: &slip,
            fz,
            v,
        };
        let f = model.forces_with::<Lanes<N>, LaneTire<'_>, MOMENT>(at);
        let mz = f.mz.unwrap_or(Lanes::splat(f64::NAN));
        let (a, s) = (f.adhesion_limit, f.transition_limit);
        let mode = mode_codes(a, s);
        let finite = LaneMask::<N>(core::array::from_fn(|i| {
            (f.fx.0[i] * 0.0 == 0.0)
                & (f.fy.0[i] * 0.0 == 0.0)
                & ((mz.0[i] * 0.0 == 0.0) | !(MOMENT & has_moment))
        }));
        if all & finite.all() & (j + N <= BLOCK) {
            // Every lane in contact with a finite result: whole-vector stores.
            let put = |dst: &mut [f64; BLOCK], x: Lanes<N>| {
                if let Some(d) = dst.get_mut(j..j + N) {
                    d.copy_from_slice(&x.0);
                }
            };
            put(&mut results.fx, f.fx);
            put(&mut results.fy, f.fy);
            put(&mut results.mz, mz);
            put(&mut results.adhesion_limit, a);
            put(&mut results.transition_limit, s);
            if let Some(d) = results.mode.get_mut(j..j + N) {
                d.copy_from_slice(&mode);
            }
        } else {
            // Lane by lane (the same lane of several vectors).
            #[allow(clippy::needless_range_loop)]
            for i in 0..lanes {
                let k = (j + i) % BLOCK;
                if !contact.0[i] {
                    finish_apart(model, staged, results, k, valid.0[i], has_moment);
                } else if !finite.0[i] {
                    // Beyond the floating-point range: the typed error, as `evaluate` gives.
                    results.fail(k, overflow(model.point_name()));
                } else {
                    results.fx[k] = f.fx.0[i];
                    results.fy[k] = f.fy.0[i];
                    results.mz[k] = mz.0[i];
                    results.adhesion_limit[k] = a.0[i];
                    results.transition_limit[k] = s.0[i];
                    results.mode[k] = mode[i];
                }
            }
        }
        j += N;
    }
}

/// The lanes inside the common domain: [`in_domain`] lane by lane.
#[inline(always)]
fn domain<const N: usize>(sx: Lanes<N>, alpha: Lanes<N>, fz: Lanes<N>, v: Lanes<N>) -> LaneMask<N> {
    LaneMask(core::array::from_fn(|i| {
        in_domain(sx.0[i], alpha.0[i], fz.0[i], v.0[i])
    }))
}

/// [`TractionMode::from_limits`]'s code lane by lane, as selects (branch-free): its
/// tests from the last to the first, each lane keeping the mode of the first that holds.
#[inline(always)]
fn mode_codes<const N: usize>(a: Lanes<N>, s: Lanes<N>) -> [u8; N] {
    let (zero, one) = (Lanes::splat(0.0), Lanes::splat(1.0));
    let code = |m: TractionMode| Lanes::splat(f64::from(m.code()));
    let sel = |test: LaneMask<N>, m: TractionMode, otherwise: Lanes<N>| {
        Lanes::select(test, code(m), otherwise)
    };
    let no_adhesion = sel(
        s.is_le(zero),
        TractionMode::CompleteSliding,
        code(TractionMode::TransitionSliding),
    );
    let mut c = code(TractionMode::AdhesionTransitionSliding);
    c = sel(s.is_ge(one), TractionMode::AdhesionTransition, c);
    c = sel(s.is_le(a), TractionMode::AdhesionSliding, c);
    c = Lanes::select(a.is_le(zero), no_adhesion, c);
    c = sel(a.is_ge(one), TractionMode::CompleteAdhesion, c);
    // The codes are small whole numbers: exact conversions.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    c.0.map(|x| x as u8)
}

/// Point `k` of the block outside the lane computation: off the ground (valid, `Fz = 0`)
/// [`Traction::no_contact`]; otherwise the scalar [`evaluate`](crate::TractionModel::evaluate)
/// names its error.
#[inline(never)]
fn finish_apart<M: PointKernel + ?Sized>(
    model: &M,
    staged: &Staged,
    results: &mut StagedOut,
    k: usize,
    valid: bool,
    has_moment: bool,
) {
    if valid {
        results.set(k, &Traction::no_contact(has_moment));
        return;
    }
    match model.point_evaluate(&staged.point(k)) {
        Ok(t) => results.set(k, &t),
        Err(e) => results.fail(k, e),
    }
}

/// The slice API through the lane kernel at width `N`, compiled for the caller's target
/// features: the same inputs, outputs, [`OnInvalid`] policy, errors and (bit-identical)
/// results as [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices),
/// except that without an `mz` output no moment is computed (so a point whose moment
/// alone would overflow is not an error there).
///
/// Always inlined, so that called inside a function with wider target features (e.g.
/// pulp's `vectorize`) the whole loop is compiled for them.
///
/// # Errors
/// As [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices).
#[inline(always)]
pub(crate) fn evaluate_slices_lanes<M: Kernel + PointKernel + ?Sized, const N: usize>(
    model: &M,
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
) -> Result<BatchSummary, BatchError> {
    if out.mz.is_some() {
        drive_block(inputs, out, on_invalid, LaneBlocks::<M, N, true>(model))
    } else {
        drive_block(inputs, out, on_invalid, LaneBlocks::<M, N, false>(model))
    }
}

/// The [`Block`] kernel of the driver: [`lane_block`] of a model at width `N`, always
/// inlined (so inside a function with wider target features, e.g. pulp's
/// `vectorize`, the lanes are compiled at that width).
pub(crate) struct LaneBlocks<'m, M: ?Sized, const N: usize, const MOMENT: bool>(pub &'m M);

impl<M: Kernel + PointKernel + ?Sized, const N: usize, const MOMENT: bool> Block
    for LaneBlocks<'_, M, N, MOMENT>
{
    #[inline(always)]
    fn block(&mut self, staged: &Staged, m: usize, results: &mut StagedOut) {
        lane_block::<M, N, MOMENT>(self.0, staged, m, results);
    }
}

/// A tire's values in every lane.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LaneTire<'a>(pub &'a TireParams);

/// [`LaneTire`]'s values: the tire's, splat.
macro_rules! lane_tire_values {
    ($($field:ident)*) => {
        impl<const N: usize> TireValues<Lanes<N>> for LaneTire<'_> {
            $(
                #[inline(always)]
                fn $field(&self) -> Lanes<N> {
                    Lanes::splat(TireValues::<f64>::$field(self.0))
                }
            )*
        }
    };
}
lane_tire_values!(
    contact_length carcass_stiffness_x carcass_stiffness_y braking_stiffness
    cornering_stiffness static_friction speed_sensitivity sliding_friction_x
    sliding_friction_y
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::{Bufs, Column, InvalidPoint, INVALID_MODE};
    use crate::contact::model::Forces;
    use crate::{
        AnyModel, Error, OperatingPoint, Pressure, TireParams, TractionModel, MODEL_NAMES,
    };
    use core::f64::consts::FRAC_PI_2;
    use proptest::prelude::*;

    /// Every model of the registry (Goodyear with both pressures) for `tire`.
    fn models(tire: TireParams) -> Vec<AnyModel> {
        let mut v: Vec<AnyModel> = MODEL_NAMES
            .iter()
            .filter_map(|n| AnyModel::from_name(n, tire))
            .collect();
        v.push(AnyModel::Goodyear(crate::Goodyear::with_pressure(
            tire,
            Pressure::Uniform,
        )));
        v
    }

    /// Tires: the report's, its SI twin, a rigid carcass, and the extreme tire of the
    /// regions' overflow tests (compliance terms beyond `f64`, rescaled products).
    fn tires() -> Vec<TireParams> {
        let fr = TireParams::fr70_14();
        let mut d = *fr.data();
        d.contact_length = 8.400_305_275_475_292e82;
        d.cornering_stiffness = 6.012_778_649_486_623e-100;
        let extreme = TireParams::new(d).unwrap();
        let mut d = *fr.data();
        d.braking_stiffness = 1e100;
        d.contact_length = 1e-100;
        let stiff = TireParams::new(d).unwrap();
        vec![
            fr,
            TireParams::fr70_14_si(),
            fr.with_rigid_carcass(),
            extreme,
            stiff,
        ]
    }

    /// Points of every mode, the lock, zero slip, `Fz = 0`, points outside the domain
    /// and near-overflow loads; in grid order and scrambled (so that the lanes of one
    /// vector take different branches).
    fn grid() -> Vec<OperatingPoint> {
        let mut pts = Vec::new();
        for i in 0..=16 {
            let sx = -3.0 + 4.0 * f64::from(i) / 16.0;
            for sx in [sx, sx * 1e-3, 1.0 - 1e-12 * f64::from(i)] {
                for j in -6..=6 {
                    let alpha = f64::from(j) * 85f64.to_radians() / 6.0;
                    for alpha in [alpha, alpha * 1e-4] {
                        for fz in [0.0, 300.0, 2500.0] {
                            for v in [0.0, 40.0, 400.0] {
                                pts.push(OperatingPoint::new(sx, alpha, fz, v));
                            }
                        }
                    }
                }
            }
        }
        for op in [
            (f64::NAN, 0.1, 1000.0, 10.0),
            (1.5, 0.1, 1000.0, 10.0),
            (0.1, FRAC_PI_2, 1000.0, 10.0),
            (0.1, -2.0, 1000.0, 10.0),
            (0.1, 0.1, -1.0, 10.0),
            (0.1, 0.1, 1000.0, -1.0),
            (0.1, 0.1, 1e101, 10.0),
            (0.1, 0.1, f64::INFINITY, 10.0),
            (-1e100, 0.3, 1e100, 1e100),
            (0.5, 1.5, 1e100, 1e100),
            (1.0, 1.5, 1e100, 0.0),
            (-1e100, 1e-300, 1e100, 0.0),
            (0.0, 0.0, 1e100, 1e100),
            (1e-300, -1e-300, 1e100, 1.0),
        ] {
            pts.push(OperatingPoint::new(op.0, op.1, op.2, op.3));
        }
        // Scrambled copy: a fixed permutation (multiplicative step coprime to the length).
        let n = pts.len();
        let step = (0..)
            .map(|k| 7919 + 2 * k)
            .find(|s| gcd(*s, n) == 1)
            .unwrap_or(1);
        let scrambled: Vec<_> = (0..n).map(|i| pts[(i * step) % n]).collect();
        pts.extend(scrambled);
        pts
    }

    fn gcd(a: usize, b: usize) -> usize {
        if b == 0 {
            a
        } else {
            gcd(b, a % b)
        }
    }

    /// The scalar reference of point `op` without the moment: `evaluate`, except that
    /// an overflow of the moment alone is no error.
    fn reference(model: &AnyModel, op: &OperatingPoint, moment: bool) -> Result<Traction, Error> {
        let r = model.evaluate(op);
        if moment {
            return r;
        }
        match r {
            Ok(t) => Ok(Traction { mz: None, ..t }),
            Err(e) if e == overflow(model.name()) => {
                let tire = model.tire();
                let slip = Slip::new(op, tire);
                let at = Given {
                    tire,
                    slip: &slip,
                    fz: op.fz,
                    v: op.v,
                };
                let f: Forces = model.forces(at);
                let t = f.traction();
                if t.fx.is_finite() && t.fy.is_finite() {
                    Ok(Traction { mz: None, ..t })
                } else {
                    Err(e)
                }
            }
            Err(e) => Err(e),
        }
    }

    /// The lane kernel at width `N` against the scalar `evaluate`, point by point, bit
    /// for bit, with the same errors under both policies.
    fn compare<const N: usize>(model: &AnyModel, pts: &[OperatingPoint]) -> usize {
        let n = pts.len();
        let col = |f: fn(&OperatingPoint) -> f64| pts.iter().map(f).collect::<Vec<_>>();
        let (sx, al, fz, v) = (col(|p| p.sx), col(|p| p.alpha), col(|p| p.fz), col(|p| p.v));
        let inputs = Inputs {
            sx: Column::Slice(&sx),
            alpha: Column::Slice(&al),
            fz: Column::Slice(&fz),
            v: Column::Slice(&v),
        };
        let mut checked = 0;
        for moment in [true, false] {
            let run = |b: &mut Bufs, policy| {
                evaluate_slices_lanes::<_, N>(model, &inputs, &mut b.outputs(moment), policy)
            };
            let mut b = Bufs::new(n);
            let summary = run(&mut b, OnInvalid::Fill).unwrap();
            let mut expected = BatchSummary::default();
            for (i, op) in pts.iter().enumerate() {
                let what = || format!("{} N={N} moment={moment} {op:?}", model.name());
                match reference(model, op, moment) {
                    Ok(t) => {
                        assert_eq!(b.fx[i].to_bits(), t.fx.to_bits(), "fx {}", what());
                        assert_eq!(b.fy[i].to_bits(), t.fy.to_bits(), "fy {}", what());
                        assert_eq!(b.a[i].to_bits(), t.adhesion_limit.to_bits(), "a {}", what());
                        assert_eq!(
                            b.s[i].to_bits(),
                            t.transition_limit.to_bits(),
                            "s {}",
                            what()
                        );
                        assert_eq!(b.mode[i], t.mode.code(), "mode {}", what());
                        match t.mz {
                            Some(mz) => {
                                assert_eq!(b.mz[i].to_bits(), mz.to_bits(), "mz {}", what())
                            }
                            None if moment => assert!(b.mz[i].is_nan(), "mz {}", what()),
                            None => assert_eq!(b.mz[i], 7.0, "mz written {}", what()),
                        }
                        checked += 1;
                    }
                    Err(e) => {
                        assert!(
                            b.fx[i].is_nan() && b.fy[i].is_nan() && b.a[i].is_nan(),
                            "{}",
                            what()
                        );
                        assert_eq!(b.mode[i], INVALID_MODE, "{}", what());
                        expected.invalid += 1;
                        expected
                            .first_invalid
                            .get_or_insert(InvalidPoint { index: i, error: e });
                    }
                }
            }
            assert_eq!(summary, expected, "{}", model.name());
            // Stop: the first invalid point, as the scalar slice API reports it.
            let stop = run(&mut Bufs::new(n), OnInvalid::Stop);
            match expected.first_invalid {
                Some(InvalidPoint { index, error }) => {
                    assert_eq!(stop, Err(BatchError::Point { index, error }));
                }
                None => assert_eq!(stop, Ok(BatchSummary::default())),
            }
        }
        checked
    }

    #[test]
    fn every_model_bit_identical_to_evaluate_on_the_grid() {
        let pts = grid();
        let mut checked = 0;
        for tire in tires() {
            for m in models(tire) {
                checked += compare::<4>(&m, &pts);
                checked += compare::<8>(&m, &pts);
                checked += compare::<16>(&m, &pts);
            }
        }
        assert!(checked > 500_000, "{checked}");
    }

    #[test]
    fn other_widths_and_partial_vectors() {
        // Widths that do not divide the block, and batches ending inside a vector.
        let pts = grid();
        for m in models(TireParams::fr70_14()) {
            for len in [0, 1, 3, 5, 63, 64, 65, 130] {
                compare::<1>(&m, &pts[..len]);
                compare::<3>(&m, &pts[..len]);
                compare::<8>(&m, &pts[pts.len() - len..]);
            }
        }
    }

    #[test]
    fn every_mode_and_the_special_points_occur_in_the_grid() {
        let pts = grid();
        for m in models(TireParams::fr70_14()) {
            let mut seen = [false; 7];
            for op in &pts {
                if let Ok(t) = m.evaluate(op) {
                    seen[usize::from(t.mode.code())] = true;
                }
            }
            let want: &[u8] = match m.name() {
                "hsri_nbs_2" => &[0, 1, 2, 3, 5, 6],
                // Parabolic pressure: the transition never reaches the exit with slip.
                "hsri_nbs_3" => &[0, 1, 3, 4, 5, 6],
                _ => &[0, 1, 5, 6],
            };
            for &k in want {
                assert!(seen[usize::from(k)], "{} mode {k}", m.name());
            }
        }
        // Near-overflow: some point of the grid overflows on the extreme tire.
        let extreme = tires()[3];
        let overflowing = models(extreme)
            .iter()
            .flat_map(|m| pts.iter().map(move |op| m.evaluate(op)))
            .filter(|r| {
                matches!(
                    r,
                    Err(Error::OutOfDomain {
                        reason: crate::DomainError::Overflow,
                        ..
                    })
                )
            })
            .count();
        assert!(overflowing > 0);
    }

    fn value(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        prop_oneof![
            12 => lo..hi,
            1 => Just(lo),
            1 => Just(hi),
            1 => Just(0.0),
            1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(hi + 1.0), Just(1e101)],
        ]
    }

    fn points() -> impl Strategy<Value = Vec<OperatingPoint>> {
        proptest::collection::vec(
            (
                prop_oneof![4 => value(-3.0, 1.0), 1 => Just(1.0), 1 => -1e6f64..-1.0],
                value(-FRAC_PI_2 + 1e-9, FRAC_PI_2 - 1e-9),
                prop_oneof![4 => value(0.0, 5000.0), 1 => 1e90f64..1e100],
                value(0.0, 300.0),
            )
                .prop_map(|(sx, alpha, fz, v)| OperatingPoint::new(sx, alpha, fz, v)),
            0..150,
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn random_points_bit_identical(pts in points(), t in 0usize..5) {
            for m in models(tires()[t]) {
                compare::<4>(&m, &pts);
                compare::<8>(&m, &pts);
                compare::<16>(&m, &pts);
            }
        }
    }
}
