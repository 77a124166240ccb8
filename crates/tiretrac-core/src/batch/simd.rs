//! Data-parallel (SIMD) batch kernels behind the slice API (feature `simd`), and the
//! run-time choice of instruction set ([`Isa`]).
//!
//! [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices) runs the
//! kernel of [`Isa::detected`]: with `std` on x86-64 the batch loop of every model of
//! the registry is compiled three times, for the target's baseline ([`Isa::Simd`]), for
//! AVX2/FMA ([`Isa::Avx2`]) and for AVX-512 ([`Isa::Avx512`]), inside functions with
//! those target features (pulp's tokens, safe code), and the CPU's features pick one per
//! call; without `std` the target's static features do.
//!
//! The kernel is the lane kernel of the model's one generic physics
//! ([`lanes`](crate::num::lanes)), sixteen points at a time, without the moment when no
//! `mz` output is asked for; on the baseline a model composed as HSRI-NBS-I is runs instead a hand-written
//! four-lane closed form on [`wide`]'s `f64x4` (the slip state of four points, with
//! the branch-free trigonometry of the scalar path), measured cheaper there. A model
//! type outside the registry (one without a generic contact) runs the
//! scalar block kernel.
//!
//! # Stack
//! In an unoptimised build every temporary of an always-inlined function keeps a stack
//! slot of its own in the function it is inlined into. So each lane loop is a function
//! of its own per model, instruction set and moment choice (not one function holding
//! every model's loops): the deepest slice call stays within
//! [`STACK_BUDGET`](crate::batch::STACK_BUDGET) in a debug build (tested on a thread
//! with that stack, for every model and kernel).
//!
//! # Accuracy
//! Every operation is the scalar path's, in the same order (IEEE division and square
//! root, no fused multiply-add, also in the AVX2/FMA build: the compiler forms none),
//! and the trigonometry is the scalar
//! [`slip::sin_cos_half_pi`](crate::num::trig::sin_cos_half_pi) lane by lane, so the
//! results are bit-identical to [`TractionModel::evaluate`](crate::TractionModel::evaluate)
//! (tested for every kernel the CPU runs).

use wide::f64x4;

use crate::batch::lanes::LaneBlocks;
use crate::batch::PointKernel;
use crate::batch::{
    drive_block, BatchSummary, Block, Inputs, Isa, OnInvalid, Outputs, Staged, StagedOut, BLOCK,
};
use crate::contact::composition::{
    AdhesionStress, CarcassTerm, Composition, LimitFriction, Moment, SlidingFriction, SlidingLaw,
    Transition,
};
use crate::contact::model::Kernel;
use crate::contact::pressure::Pressure;
use crate::num::trig::{DP1, DP2, DP3, P_COS, P_SIN, SAFE_MAX, SAFE_MIN};
use crate::types::error::overflow;
use crate::types::error::BatchError;
use crate::types::operating::MAX_MAGNITUDE;
use crate::types::params::TireParams;
use crate::types::slip::Slip;
use crate::types::traction::TractionMode;

/// Points per vector of the lane kernel, in every build (baseline, AVX2, AVX-512).
pub(crate) const WIDTH: usize = 16;

/// Lanes per vector of the four-lane HSRI-NBS-I kernel (`f64x4`).
pub(crate) const LANES: usize = 4;

/// Whether the CPU runs [`Isa::Avx2`] (run-time detection with `std` on x86-64; the
/// target's static features otherwise).
#[inline]
#[must_use]
pub(crate) fn has_avx2() -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        pulp::x86::V3::is_available()
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    {
        cfg!(all(
            target_feature = "avx2",
            target_feature = "fma",
            target_feature = "bmi1",
            target_feature = "bmi2",
            target_feature = "lzcnt",
            target_feature = "popcnt"
        ))
    }
}

/// Whether the CPU runs [`Isa::Avx512`] (as [`has_avx2`]).
#[inline]
#[must_use]
pub(crate) fn has_avx512() -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        pulp::x86::V4::is_available()
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    {
        has_avx2()
            && cfg!(all(
                target_feature = "avx512f",
                target_feature = "avx512vl",
                target_feature = "avx512bw",
                target_feature = "avx512dq",
                target_feature = "avx512cd"
            ))
    }
}

/// One slice call: its inputs, its outputs and its policy.
pub(crate) struct Call<'a, 'i, 'o> {
    pub(crate) inputs: &'a Inputs<'i>,
    pub(crate) out: &'a mut Outputs<'o>,
    pub(crate) on_invalid: OnInvalid,
}

impl Call<'_, '_, '_> {
    /// The call through the lane kernel of `model`, [`WIDTH`] points at a time, with
    /// or without the moment (always inlined: compiled for the instruction set of the
    /// function it runs in).
    #[inline(always)]
    fn lanes<M: Kernel + PointKernel + ?Sized, const MOMENT: bool>(
        self,
        model: &M,
    ) -> Result<BatchSummary, BatchError> {
        let blocks = LaneBlocks::<M, WIDTH, MOMENT>(model);
        drive_block(self.inputs, self.out, self.on_invalid, blocks)
    }
}

/// The data-parallel slice API of `model` with the kernel `isa` (one of the SIMD ones,
/// available: see [`Isa::or_narrower`]): the lane kernel of a model of the registry,
/// with the moment only when an `mz` output is asked for, in a function compiled for
/// `isa` (with `std` on x86-64; the target's own features otherwise); HSRI-NBS-I on the
/// baseline: its four-lane closed form. Any other model type: the scalar block kernel.
#[inline]
pub(crate) fn evaluate_slices_simd<M: Kernel + PointKernel>(
    model: &M,
    call: Call<'_, '_, '_>,
    isa: Isa,
) -> Result<BatchSummary, BatchError> {
    if isa == Isa::Simd && model.contact_composition() == FROZEN_UNIFORM {
        // Baseline: the four-lane closed form of this composition, fewer instructions
        // per point than the lane kernel (docs/performance.md).
        return drive_block(call.inputs, call.out, call.on_invalid, FrozenUniform(model));
    }
    if call.out.mz.is_some() {
        with_isa::<M, true>(model, call, isa)
    } else {
        with_isa::<M, false>(model, call, isa)
    }
}

/// The composition with a closed form of its own on four lanes ([`frozen_uniform_x4`]):
/// uniform pressure, the speed-dependent friction `mu = mu0 (1 - As Vs)` bounding the
/// adhesion region and in sliding, the sliding displacement frozen at its adhesion-limit
/// value, no transition region, no aligning moment, rigid carcass (report pp. 21-26).
const FROZEN_UNIFORM: (Composition, Pressure) = (
    Composition {
        limit_friction: LimitFriction::SpeedDependent,
        friction: SlidingFriction::SpeedDependent,
        sliding: SlidingLaw::FrozenDisplacement,
        transition: Transition::None,
        adhesion: AdhesionStress::Elastic,
        moment: Moment::None,
        carcass: CarcassTerm::Rigid,
    },
    Pressure::Uniform,
);

/// `call` through the lane kernel of `model`, compiled for `isa` (with `std` on x86-64:
/// the function pulp's token `vectorize` runs; the target's own features otherwise).
/// A function of its own per model and moment choice, and so is each instruction
/// set's loop (see the [module documentation](self) on the stack).
#[inline(never)]
fn with_isa<M: Kernel + PointKernel, const MOMENT: bool>(
    model: &M,
    call: Call<'_, '_, '_>,
    isa: Isa,
) -> Result<BatchSummary, BatchError> {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    match isa {
        Isa::Avx512 => {
            if let Some(token) = pulp::x86::V4::try_new() {
                return token.vectorize(Run::<M, MOMENT> { model, call });
            }
        }
        Isa::Avx2 => {
            if let Some(token) = pulp::x86::V3::try_new() {
                return token.vectorize(Run::<M, MOMENT> { model, call });
            }
        }
        _ => {}
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    let _ = isa;
    baseline::<M, MOMENT>(model, call)
}

/// The lane loop compiled for the target's own features.
#[inline(never)]
fn baseline<M: Kernel + PointKernel, const MOMENT: bool>(
    model: &M,
    call: Call<'_, '_, '_>,
) -> Result<BatchSummary, BatchError> {
    call.lanes::<M, MOMENT>(model)
}

/// One lane loop as the operation of pulp's `vectorize`: a type whose `call` is always
/// inlined into the `#[target_feature]` function (a closure's body could stay a
/// function of its own, compiled without those features).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
struct Run<'a, 'i, 'o, M, const MOMENT: bool> {
    model: &'a M,
    call: Call<'a, 'i, 'o>,
}

#[cfg(all(feature = "std", target_arch = "x86_64"))]
impl<M: Kernel + PointKernel, const MOMENT: bool> pulp::NullaryFnOnce
    for Run<'_, '_, '_, M, MOMENT>
{
    type Output = Result<BatchSummary, BatchError>;

    #[inline(always)]
    fn call(self) -> Self::Output {
        self.call.lanes::<M, MOMENT>(self.model)
    }
}

/// `(sin x, cos x)` for `|x| <= pi/2`, four lanes.
///
/// `wide`'s general `f64x4::sin_cos` reduces by any multiple of `pi/2` and needs 64-bit
/// integer lane operations (rounding to integer, integer compares) that SSE2 lacks and
/// `wide` emulates lane by lane; on the slip-angle domain the quadrant is 0 or 1, so
/// this selects it with one compare and keeps `wide`'s (Agner Fog's VCL, Cephes)
/// reduction constants and polynomials. Accuracy: within 2 ulp of `libm` (tested).
/// Lanes outside the domain give unspecified values (the domain check rejects them).
/// The constants and the operations are those of the scalar
/// [`slip::sin_cos_half_pi`](crate::num::trig::sin_cos_half_pi), so the lanes equal it bit
/// for bit (tested).
#[inline(always)]
#[must_use]
pub(crate) fn sin_cos_half_pi(x: f64x4) -> (f64x4, f64x4) {
    let s = f64x4::splat;
    let poly = |z: f64x4, p: &[f64; 6]| {
        let mut r = s(p[5]);
        for &c in p[..5].iter().rev() {
            r = r * z + s(c);
        }
        r
    };
    let xa = x.abs();
    let upper = xa.simd_gt(s(core::f64::consts::FRAC_PI_4));
    let y = upper.select(f64x4::ONE, f64x4::ZERO);
    let r = ((xa - y * s(DP1)) - y * s(DP2)) - y * s(DP3);
    let r2 = r * r;
    let sin_r = r + r * r2 * poly(r2, &P_SIN);
    let cos_r = (f64x4::ONE - s(0.5) * r2) + r2 * r2 * poly(r2, &P_COS);
    // Upper quadrant: |x| = r + pi/2, so sin|x| = cos r and cos x = -sin r (both >= 0).
    let sin_abs = upper.select(cos_r, sin_r);
    let cos = upper.select(-sin_r, cos_r);
    // sin is odd: give sin|x| (>= 0) the sign bit of x (also for -0).
    (sin_abs | (x & s(-0.0)), cos)
}

/// Unit vector and length of `(x, y)`, lane by lane exactly as the scalar `Slip` does:
/// directly where `x^2 + y^2` lies in `(SAFE_MIN, SAFE_MAX)`, scaled elsewhere (only
/// when some lane needs it).
#[inline(always)]
fn unit4(x: f64x4, y: f64x4) -> ((f64x4, f64x4), f64x4) {
    let r2 = x * x + y * y;
    let fast = r2.simd_gt(f64x4::splat(SAFE_MIN)) & r2.simd_lt(f64x4::splat(SAFE_MAX));
    let h = r2.sqrt();
    let inv = f64x4::ONE / h;
    let direct = ((x * inv, y * inv), h);
    if fast.all() {
        return direct;
    }
    let ((sx, sy), sh) = unit4_scaled(x, y);
    let ((dx, dy), dh) = direct;
    (
        (fast.select(dx, sx), fast.select(dy, sy)),
        fast.select(dh, sh),
    )
}

/// The scaled branch of [`unit4`] (the scalar `unit_scaled`), all lanes.
#[inline(never)]
fn unit4_scaled(x: f64x4, y: f64x4) -> ((f64x4, f64x4), f64x4) {
    let (ax, ay) = (x.abs(), y.abs());
    let m = ax.simd_gt(ay).select(ax, ay);
    let zero = m.simd_eq(f64x4::ZERO);
    let (xs, ys) = (x / m, y / m);
    let h = (xs * xs + ys * ys).sqrt();
    (
        (
            zero.select(f64x4::ZERO, xs / h),
            zero.select(f64x4::ZERO, ys / h),
        ),
        zero.select(f64x4::ZERO, h * m),
    )
}

/// The [`Slip`] state of four points, lane by lane. (The four-lane closed form reads
/// four of the fields; the tests compare all of them with the scalar `Slip` of each lane.)
pub(crate) type SlipX4 = Slip<f64x4>;

impl Slip<f64x4> {
    /// Slip state of four points `(sx, alpha)` for `tire`, with vectorised
    /// trigonometry ([`sin_cos_half_pi`]).
    #[inline(always)]
    #[must_use]
    pub(crate) fn new_x4(sx: f64x4, alpha: f64x4, tire: &TireParams) -> Self {
        let (s, c) = sin_cos_half_pi(alpha);
        Self::from_trig_x4(sx, s, c, tire)
    }

    /// As [`Slip::from_trig`], four lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn from_trig_x4(
        sx: f64x4,
        sin_alpha: f64x4,
        cos_alpha: f64x4,
        tire: &TireParams,
    ) -> Self {
        let sy = sin_alpha / cos_alpha;
        let one = f64x4::ONE;
        let inf = f64x4::splat(f64::INFINITY);
        let one_minus = one - sx;
        let cs = f64x4::splat(tire.braking_stiffness());
        let ca = f64x4::splat(tire.cornering_stiffness());
        let (stress_direction, d) = unit4(cs * sx, ca * sy);
        let (sliding_direction, slip_norm) = unit4(sx, sy);
        let rolling = one_minus.simd_gt(f64x4::ZERO);
        let inv = one / one_minus;
        let lateral = sy
            .simd_eq(f64x4::ZERO)
            .select(f64x4::ZERO, sy.simd_lt(f64x4::ZERO).select(-inf, inf));
        Self {
            sx,
            sy,
            sin_alpha,
            cos_alpha,
            sx_rolling: rolling.select(sx * inv, inf),
            sy_rolling: rolling.select(sy * inv, lateral),
            slip_modulus: rolling.select(d * inv, inf),
            stress_direction,
            slip_norm,
            sliding_direction,
        }
    }

    /// The scalar [`Slip`] of lane `i` (`i < 4`).
    #[cfg(test)]
    #[inline(always)]
    #[must_use]
    pub(crate) fn lane(&self, i: usize) -> Slip {
        let i = i % LANES;
        let at = |x: f64x4| x.as_array()[i];
        Slip {
            sx: at(self.sx),
            sy: at(self.sy),
            sin_alpha: at(self.sin_alpha),
            cos_alpha: at(self.cos_alpha),
            sx_rolling: at(self.sx_rolling),
            sy_rolling: at(self.sy_rolling),
            slip_modulus: at(self.slip_modulus),
            stress_direction: (at(self.stress_direction.0), at(self.stress_direction.1)),
            slip_norm: at(self.slip_norm),
            sliding_direction: (at(self.sliding_direction.0), at(self.sliding_direction.1)),
        }
    }

    /// [`Slip::sliding_speed`], four lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn sliding_speed_x4(&self, v: f64x4) -> f64x4 {
        v * self.cos_alpha * self.slip_norm
    }
}

/// Results of four lanes (the model's own order of operations; `valid` lanes only).
struct Lanes4 {
    fx: f64x4,
    fy: f64x4,
    mz: f64x4,
    adhesion_limit: f64x4,
    transition_limit: f64x4,
    mode: [u8; LANES],
    /// Bit `i` set: lane `i` is inside the common domain and was evaluated.
    valid: u32,
}

/// Lanes inside the common domain (the vector form of [`OperatingPoint::check`](crate::OperatingPoint::check)'s fast
/// path; the error of an invalid lane comes from the scalar check).
#[inline(always)]
fn domain_mask(sx: f64x4, alpha: f64x4, fz: f64x4, v: f64x4) -> u32 {
    let max = f64x4::splat(MAX_MAGNITUDE);
    let zero = f64x4::ZERO;
    let ok = sx.simd_ge(-max)
        & sx.simd_le(f64x4::ONE)
        & alpha
            .abs()
            .simd_lt(f64x4::splat(core::f64::consts::FRAC_PI_2))
        & fz.simd_ge(zero)
        & fz.simd_le(max)
        & v.simd_ge(zero)
        & v.simd_le(max);
    ok.to_bitmask()
}

/// One block, four lanes at a time through `kernel`: a lane the kernel leaves invalid
/// (outside the common domain, or failing inside the model) is evaluated again by the
/// scalar [`evaluate`](crate::TractionModel::evaluate), which gives its error (or, for a lane
/// the vector domain mask rejects too eagerly, its value); a valid lane with a
/// non-finite result becomes [`DomainError::Overflow`](crate::DomainError::Overflow).
#[inline(always)]
fn simd_block<M, K>(model: &M, staged: &Staged, m: usize, results: &mut StagedOut, kernel: K)
where
    M: PointKernel + ?Sized,
    // The kernel: the model and the staged inputs of four lanes.
    K: Fn(&M, f64x4, f64x4, f64x4, f64x4) -> Lanes4,
{
    let m = m.min(BLOCK);
    let has_moment = model.point_has_aligning_moment();
    for q in 0..BLOCK / LANES {
        let j = q * LANES;
        if j >= m {
            break;
        }
        let load = |a: &[f64; BLOCK]| {
            let mut x = [0.0; LANES];
            x.copy_from_slice(&a[j..j + LANES]);
            f64x4::new(x)
        };
        let (sx, al, fz, v) = (
            load(&staged.sx),
            load(&staged.alpha),
            load(&staged.fz),
            load(&staged.v),
        );
        let r = kernel(model, sx, al, fz, v);
        let put = |dst: &mut [f64; BLOCK], x: f64x4| {
            dst[j..j + LANES].copy_from_slice(x.as_array());
        };
        put(&mut results.fx, r.fx);
        put(&mut results.fy, r.fy);
        put(&mut results.mz, r.mz);
        put(&mut results.adhesion_limit, r.adhesion_limit);
        put(&mut results.transition_limit, r.transition_limit);
        results.mode[j..j + LANES].copy_from_slice(&r.mode);
        let lanes = LANES.min(m - j);
        for i in 0..lanes {
            let k = j + i;
            if r.valid & (1 << i) == 0 {
                // The scalar path names the error.
                match model.point_evaluate(&staged.point(k)) {
                    Ok(t) => results.set(k, &t),
                    Err(e) => results.fail(k, e),
                }
                continue;
            }
            // Beyond the floating-point range: the typed error, as `evaluate` gives.
            let (fx, fy, mz) = (results.fx[k], results.fy[k], results.mz[k]);
            if !(fx.is_finite() && fy.is_finite() && (mz.is_finite() || !has_moment)) {
                results.fail(k, overflow(model.point_name()));
            }
        }
    }
}

/// The [`FROZEN_UNIFORM`] composition on four lanes: eq. (30), (45), (42)-(43), (46)
/// exactly as the scalar `evaluate` of a contact model with that composition computes
/// them (same operations in the same order).
#[inline(always)]
fn frozen_uniform_x4<M: PointKernel + ?Sized>(
    model: &M,
    sx: f64x4,
    alpha: f64x4,
    fz: f64x4,
    v: f64x4,
) -> Lanes4 {
    frozen_uniform_lanes(
        model.point_tire(),
        sx,
        alpha,
        fz,
        v,
        SlipX4::new_x4(sx, alpha, model.point_tire()),
    )
}

#[inline(always)]
fn frozen_uniform_lanes(
    tire: &TireParams,
    sx: f64x4,
    alpha: f64x4,
    fz: f64x4,
    v: f64x4,
    slip: SlipX4,
) -> Lanes4 {
    let zero = f64x4::ZERO;
    let one = f64x4::ONE;
    let valid = domain_mask(sx, alpha, fz, v);
    let l = f64x4::splat(tire.contact_length());
    // eq. (30): mu = mu0 (1 - As Vs), held at zero beyond 1/As (friction.rs).
    let factor = one - f64x4::splat(tire.speed_sensitivity()) * slip.sliding_speed_x4(v);
    let mu = factor
        .simd_gt(zero)
        .select(f64x4::splat(tire.static_friction()) * factor, zero);
    // eq. (45): uniform pressure adhesion limit (Pressure::adhesion_limit).
    let grip = mu * fz;
    let two_s = f64x4::splat(2.0) * slip.slip_modulus;
    let complete = two_s.simd_le(grip);
    let a = complete.select(one, grip / two_s);
    let qa = complete.select(two_s / l, grip / l);
    // Adhesion region 0..a (regions::Adhesion), then the frozen sliding region.
    let (ex, ey) = slip.stress_direction;
    let f = f64x4::splat(-0.5) * l * qa * a;
    let has_adhesion = a.simd_gt(zero);
    let (fxa, fya) = (
        has_adhesion.select(f * ex, zero),
        has_adhesion.select(f * ey, zero),
    );
    let len = l * (one - a);
    let has_sliding = a.simd_lt(one);
    let (fxs, fys) = (
        has_sliding.select(-qa * ex * len, zero),
        has_sliding.select(-qa * ey * len, zero),
    );
    let contact = fz.simd_ne(zero);
    let fx = contact.select(fxa + fxs, zero);
    let fy = contact.select(fya + fys, zero);
    let a = contact.select(a, zero);
    // TractionMode::from_limits(a, a) (no transition region), or no contact.
    let code = |m: TractionMode| f64x4::splat(f64::from(m.code()));
    let mode = contact.select(
        a.simd_ge(one).select(
            code(TractionMode::CompleteAdhesion),
            a.simd_le(zero).select(
                code(TractionMode::CompleteSliding),
                code(TractionMode::AdhesionSliding),
            ),
        ),
        code(TractionMode::NoContact),
    );
    let mode = mode.to_array().map(|m| m as u8);
    Lanes4 {
        fx,
        fy,
        mz: f64x4::splat(f64::NAN),
        adhesion_limit: a,
        transition_limit: a,
        mode,
        valid,
    }
}

/// The block kernel of the [`FROZEN_UNIFORM`] composition's four-lane closed form.
struct FrozenUniform<'m, M>(&'m M);

impl<M: PointKernel> Block for FrozenUniform<'_, M> {
    #[inline(always)]
    fn block(&mut self, staged: &Staged, m: usize, results: &mut StagedOut) {
        simd_block(self.0, staged, m, results, frozen_uniform_x4);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::{Column, InvalidPoint};
    use crate::types::traction::Traction;
    use crate::{AnyModel, OperatingPoint, TireParams};
    use crate::{Goodyear, HsriNbs1, HsriNbs2, HsriNbs3, Sakai, TractionModel};
    use core::f64::consts::FRAC_PI_2;
    use proptest::prelude::*;

    type Bufs = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<u8>);

    fn bufs(n: usize) -> Bufs {
        (
            vec![7.0; n],
            vec![7.0; n],
            vec![7.0; n],
            vec![7.0; n],
            vec![7.0; n],
            vec![7; n],
        )
    }

    fn outputs(b: &mut Bufs) -> Outputs<'_> {
        Outputs {
            fx: Some(&mut b.0),
            fy: Some(&mut b.1),
            mz: Some(&mut b.2),
            adhesion_limit: Some(&mut b.3),
            transition_limit: Some(&mut b.4),
            mode: Some(&mut b.5),
            reason: None,
        }
    }

    fn value(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        prop_oneof![
            12 => lo..hi,
            1 => Just(lo),
            1 => Just(0.0),
            1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(hi + 1.0)],
        ]
    }

    fn points() -> impl Strategy<Value = Vec<(f64, f64, f64, f64)>> {
        proptest::collection::vec(
            (
                prop_oneof![4 => value(-3.0, 1.0), 1 => Just(1.0), 1 => -1e6f64..-1.0],
                value(-FRAC_PI_2 + 1e-9, FRAC_PI_2 - 1e-9),
                value(0.0, 5000.0),
                value(0.0, 300.0),
            ),
            0..200,
        )
    }

    /// Every kernel vs the scalar one for `model`, on `pts`, checking the documented
    /// tolerances.
    fn compare<M: TractionModel + 'static>(model: &M, pts: &[(f64, f64, f64, f64)]) {
        let col = |f: fn(&(f64, f64, f64, f64)) -> f64| pts.iter().map(f).collect::<Vec<_>>();
        let (sx, al, fz, v) = (col(|p| p.0), col(|p| p.1), col(|p| p.2), col(|p| p.3));
        let inputs = Inputs {
            sx: Column::Slice(&sx),
            alpha: Column::Slice(&al),
            fz: Column::Slice(&fz),
            v: Column::Slice(&v),
        };
        for isa in Isa::available() {
            compare_with(model, pts, &inputs, isa);
        }
    }

    /// The kernel `isa` against the scalar block kernel.
    fn compare_with<M: TractionModel + 'static>(
        model: &M,
        pts: &[(f64, f64, f64, f64)],
        inputs: &Inputs<'_>,
        isa: Isa,
    ) {
        let n = pts.len();
        let mut b1 = bufs(n);
        let simd = model
            .evaluate_slices_with(inputs, &mut outputs(&mut b1), OnInvalid::Fill, isa)
            .unwrap();
        let mut b2 = bufs(n);
        let scalar = model
            .evaluate_slices_with(inputs, &mut outputs(&mut b2), OnInvalid::Fill, Isa::Scalar)
            .unwrap();
        let (fx, fy, mz, a, s, mode) = b1;
        let (fx2, fy2, mz2, a2, s2, mode2) = b2;
        assert_eq!(simd, scalar);
        for i in 0..n {
            if mode2[i] == crate::batch::INVALID_MODE {
                assert_eq!(mode[i], mode2[i]);
                assert!(fx[i].is_nan() && fy[i].is_nan() && a[i].is_nan());
                continue;
            }
            // Bit-identical today (same operations, same trigonometry).
            assert_eq!(fx[i].to_bits(), fx2[i].to_bits(), "{:?}", pts[i]);
            assert_eq!(fy[i].to_bits(), fy2[i].to_bits(), "{:?}", pts[i]);
            assert_eq!(a[i].to_bits(), a2[i].to_bits(), "{:?}", pts[i]);
            assert_eq!(mode[i], mode2[i], "{:?}", pts[i]);
            if mz2[i].is_nan() {
                assert!(mz[i].is_nan());
            } else {
                assert_eq!(mz[i].to_bits(), mz2[i].to_bits(), "{:?}", pts[i]);
            }
            assert_eq!(s[i].to_bits(), s2[i].to_bits(), "{:?}", pts[i]);
        }
    }

    fn model() -> HsriNbs1 {
        HsriNbs1::new(TireParams::fr70_14())
    }

    /// HSRI-NBS-I that fails inside the kernel for `sx > 0.5` (a typed error) and
    /// returns a non-finite force for `sx < -0.5` (an overflow), on points that pass
    /// the domain check.
    struct FailsInside(HsriNbs1);
    impl TractionModel for FailsInside {
        fn name(&self) -> &'static str {
            "fails_inside"
        }
        fn tire(&self) -> &TireParams {
            self.0.tire()
        }
        fn has_aligning_moment(&self) -> bool {
            false
        }
        fn with_tire(&self, tire: TireParams) -> Self {
            Self(self.0.with_tire(tire))
        }
        fn evaluate_unchecked(
            &self,
            op: &OperatingPoint,
            slip: &Slip,
        ) -> Result<Traction, crate::Error> {
            if op.sx > 0.5 {
                return Err(crate::Error::OutOfDomain {
                    model: self.name(),
                    reason: crate::DomainError::Undefined("sx > 0.5"),
                });
            }
            let t = self.0.evaluate_unchecked(op, slip)?;
            Ok(Traction {
                fx: if op.sx < -0.5 { f64::INFINITY } else { t.fx },
                ..t
            })
        }
        fn field_unchecked(
            &self,
            op: &OperatingPoint,
            slip: &Slip,
            xi: f64,
        ) -> Result<crate::types::patch::PatchPoint, crate::Error> {
            self.0.field_unchecked(op, slip, xi)
        }
    }

    #[test]
    fn errors_inside_the_model_are_reported_by_every_path() {
        let m = FailsInside(model());
        for (bad, reason) in [(0.7, "undefined"), (-0.7, "overflow")] {
            for at in [0, 1, 2, 3, 5, 63, 64, 66] {
                let n = 70;
                let mut sx = vec![0.1; n];
                sx[at] = bad;
                sx[n - 1] = bad;
                let inputs = Inputs {
                    sx: Column::Slice(&sx),
                    alpha: Column::Scalar(0.05),
                    fz: Column::Scalar(1000.0),
                    v: Column::Scalar(25.0),
                };
                let scalar = m
                    .evaluate(&OperatingPoint::new(bad, 0.05, 1000.0, 25.0))
                    .unwrap_err();
                let crate::Error::OutOfDomain { model, reason: r } = scalar else {
                    panic!("{scalar:?}");
                };
                assert_eq!((model, r.code()), ("fails_inside", reason));
                let expected = BatchError::Point {
                    index: at,
                    error: scalar,
                };
                for policy in [OnInvalid::Stop, OnInvalid::Fill] {
                    let (mut fx, mut fy) = (vec![7.0; n], vec![7.0; n]);
                    for isa in Isa::available() {
                        let mut out = Outputs::new(&mut fx, &mut fy);
                        let r = m.evaluate_slices_with(&inputs, &mut out, policy, isa);
                        match policy {
                            OnInvalid::Stop => {
                                assert_eq!(r, Err(expected), "{isa}: {bad} at {at}");
                            }
                            OnInvalid::Fill => {
                                let summary = BatchSummary {
                                    invalid: 2,
                                    first_invalid: Some(InvalidPoint {
                                        index: at,
                                        error: scalar,
                                    }),
                                };
                                assert_eq!(r, Ok(summary), "{isa}: {bad} at {at}");
                                assert!(fx[at].is_nan() && fx[n - 1].is_nan());
                                assert!(fx[..at].iter().all(|x| x.is_finite()));
                            }
                        }
                    }
                }
            }
        }
    }

    proptest! {
        #[test]
        fn hsri_nbs_1_kernel_matches_scalar(pts in points()) {
            compare(&model(), &pts);
        }

        #[test]
        fn every_model_matches_scalar(pts in points()) {
            // The registry through `AnyModel` (dispatched to the concrete types).
            let tire = TireParams::fr70_14();
            compare(&AnyModel::HsriNbs1(model()), &pts);
            compare(&AnyModel::HsriNbs2(HsriNbs2::new(tire)), &pts);
            compare(&AnyModel::HsriNbs3(HsriNbs3::new(tire)), &pts);
            compare(&AnyModel::Goodyear(Goodyear::new(tire)), &pts);
            compare(&AnyModel::Sakai(Sakai::new(tire)), &pts);
        }

        #[test]
        fn vector_trig_equals_scalar(alpha in -FRAC_PI_2..FRAC_PI_2) {
            let (s, c) = sin_cos_half_pi(f64x4::new([alpha, -alpha, 0.5 * alpha, 1e-3 * alpha]));
            for (k, x) in [alpha, -alpha, 0.5 * alpha, 1e-3 * alpha].into_iter().enumerate() {
                let (s0, c0) = crate::num::trig::sin_cos_half_pi(x);
                prop_assert_eq!(s.as_array()[k].to_bits(), s0.to_bits());
                prop_assert_eq!(c.as_array()[k].to_bits(), c0.to_bits());
            }
        }

        #[test]
        fn vector_trig_is_close_to_libm(alpha in -FRAC_PI_2..FRAC_PI_2) {
            let (s, c) = sin_cos_half_pi(f64x4::splat(alpha));
            let (s0, c0) = libm::sincos(alpha);
            prop_assert!((s.as_array()[0] - s0).abs() <= 2.0 * f64::EPSILON * s0.abs().max(f64::MIN_POSITIVE));
            prop_assert!((c.as_array()[0] - c0).abs() <= 2.0 * f64::EPSILON * c0.max(1e-17));
        }
    }

    #[test]
    fn with_scalar_trig_fed_in_the_kernel_is_bit_identical() {
        let m = model();
        let tire = m.tire();
        let mut checked = 0;
        for i in -100..=100 {
            let sx0 = 0.011 * f64::from(i);
            let sxs = [sx0.min(1.0), 1.0, -5.0 + sx0, 0.0];
            for d in [-80.0, -12.0, -3.0, 0.0, 0.5, 4.0, 16.0, 88.5] {
                let alpha = f64::to_radians(d + 0.01 * f64::from(i));
                let al = [alpha, -alpha, 0.5 * alpha, 0.0];
                let sc: [(f64, f64); 4] =
                    core::array::from_fn(|k| crate::num::trig::sin_cos(al[k]));
                let slip = SlipX4::from_trig_x4(
                    f64x4::new(sxs),
                    f64x4::new(core::array::from_fn(|k| sc[k].0)),
                    f64x4::new(core::array::from_fn(|k| sc[k].1)),
                    tire,
                );
                let fz = [1000.0, 0.0, 3000.0, 10.0];
                let v = [25.0, 25.0, 0.0, 200.0];
                let r = frozen_uniform_lanes(
                    tire,
                    f64x4::new(sxs),
                    f64x4::new(al),
                    f64x4::new(fz),
                    f64x4::new(v),
                    slip,
                );
                for k in 0..4 {
                    let op = OperatingPoint::new(sxs[k], al[k], fz[k], v[k]);
                    let t = m.evaluate(&op).unwrap();
                    assert_eq!(slip.lane(k), Slip::new(&op, tire), "{op:?}");
                    assert_eq!(r.fx.as_array()[k].to_bits(), t.fx.to_bits(), "{op:?}");
                    assert_eq!(r.fy.as_array()[k].to_bits(), t.fy.to_bits(), "{op:?}");
                    assert_eq!(
                        r.adhesion_limit.as_array()[k].to_bits(),
                        t.adhesion_limit.to_bits()
                    );
                    assert_eq!(r.mode[k], t.mode.code());
                    checked += 1;
                }
            }
        }
        assert!(checked > 6000);
    }
}
