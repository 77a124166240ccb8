//! Slice API: many operating points in, caller-provided output slices out, no allocation.
//!
//! Inputs are structure-of-arrays [`Column`]s, each either a full-length slice or one
//! value broadcast to every point ([`Inputs`]); outputs are slices of the same length
//! ([`Outputs`]). [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices), provided for every
//! [`TractionModel`](crate::TractionModel), evaluates every point exactly as [`TractionModel::evaluate`](crate::TractionModel::evaluate) would
//! (the results are bit-identical) and writes:
//! any of `fx`, `fy`, `mz` (NaN for a model without an aligning moment),
//! `adhesion_limit`, `transition_limit`, the [`TractionMode::code`](crate::TractionMode::code)
//! and the reason number ([`Error::reason_number`]) of each point; an output left `None`
//! is not stored.
//!
//! Invalid points are handled by an [`OnInvalid`] policy without allocating: stop at
//! the first one and return its index and error ([`BatchError::Point`]), or fill its outputs with NaN and mode
//! code [`INVALID_MODE`] (and its reason number) and go on, counting them ([`BatchSummary`]).
//!
//! Parallel callers split the work with [`Inputs::range`] and [`Outputs::split_at`] /
//! [`Outputs::chunks`] (all the types are `Send`; the inputs and the models `Sync`), run
//! each chunk on its own thread and combine the summaries with [`BatchSummary::merge`]
//! after [`BatchSummary::offset`]:
//!
//! ```
//! use tiretrac_core::batch::{Column, Inputs, OnInvalid, Outputs};
//! use tiretrac_core::{HsriNbs1, TireParams, TractionModel};
//!
//! let model = HsriNbs1::new(TireParams::fr70_14());
//! let sx = [0.0, 0.1, 0.5, 1.0];
//! let inputs = Inputs {
//!     sx: Column::Slice(&sx),
//!     alpha: Column::Scalar(0.05),
//!     fz: Column::Scalar(1000.0),
//!     v: Column::Scalar(25.0),
//! };
//! let (mut fx, mut fy) = ([0.0; 4], [0.0; 4]);
//! let mut mode = [0u8; 4];
//! let mut out = Outputs::new(&mut fx, &mut fy);
//! out.mode = Some(&mut mode);
//! let summary = model.evaluate_slices(&inputs, &mut out, OnInvalid::Stop)?;
//! assert_eq!(summary.invalid, 0);
//! assert!(fx[3] < fx[0]); // braking force grows toward lock
//! # Ok::<(), tiretrac_core::BatchError>(())
//! ```
//!
//! Implementation: the points are processed in blocks of [`BLOCK`]; each block's inputs
//! are first copied into stack arrays (a broadcast column becomes a fill), so that the
//! per-point loop indexes only arrays of one known length: no per-point branch on the
//! column kind and no bounds checks in the loop. One block driver serves every path:
//! the scalar block kernel here (the slip angles' trigonometry for the whole block,
//! then each point's kernel) and the data-parallel kernels of the `simd` module
//! (feature `simd`, on by default), compiled for several instruction sets of which
//! the CPU's fastest measured one runs ([`Isa::detected`]). A model implements none of this: the slice API is
//! provided for every [`TractionModel`](crate::TractionModel).

pub mod lanes;
pub(crate) mod ranged;
#[cfg(feature = "simd")]
pub mod simd;

use core::ops::Range;

use crate::contact::model::Kernel;
use crate::types::error::finite_or_overflow;
use crate::types::error::{BatchError, Error};
use crate::types::operating::{in_domain, OperatingPoint};
use crate::types::params::TireParams;
use crate::types::slip::Slip;
use crate::types::traction::Traction;

/// Mode code written for an invalid point under [`OnInvalid::Fill`].
pub const INVALID_MODE: u8 = 255;

/// Number of points staged and evaluated per block (a multiple of every SIMD width used).
pub const BLOCK: usize = 64;

/// Stack, in bytes, that one slice call ([`TractionModel::evaluate_slices_with`](crate::TractionModel::evaluate_slices_with), any
/// model of the registry, any kernel, with or without `mz`, valid and invalid points)
/// needs at most in an unoptimised (debug) build: 1 MiB, half the default stack of a
/// spawned thread (tested on a thread with exactly this stack; measured: more than
/// 512 KiB, at most 640 KiB). An optimised build needs a small fraction of it. The
/// deepest frame is the sixteen-lane loop of HSRI-NBS-III with the moment: without
/// optimisation every temporary of its always-inlined arithmetic keeps a stack slot of
/// its own (about 540 KB).
pub const STACK_BUDGET: usize = 1 << 20;

/// One input quantity for all the points of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Column<'a> {
    /// The same value for every point (broadcast).
    Scalar(f64),
    /// One value per point.
    Slice(&'a [f64]),
    /// One value per point, each multiplied by `scale` as it is read (e.g. degrees
    /// with `scale = PI / 180`): the value of point `i` is `values[i] * scale`, the
    /// one IEEE product, without a converted copy of the slice.
    Scaled {
        /// The values as given.
        values: &'a [f64],
        /// The factor each value is multiplied by.
        scale: f64,
    },
}

impl<'a> Column<'a> {
    /// The slice length, or `None` for a broadcast scalar.
    #[inline]
    #[must_use]
    pub fn slice_len(&self) -> Option<usize> {
        match self {
            Column::Scalar(_) => None,
            Column::Slice(s) | Column::Scaled { values: s, .. } => Some(s.len()),
        }
    }

    /// The value at point `i` (`None` when `i` is out of bounds of a slice).
    #[inline]
    #[must_use]
    pub fn get(&self, i: usize) -> Option<f64> {
        match self {
            Column::Scalar(x) => Some(*x),
            Column::Slice(s) => s.get(i).copied(),
            Column::Scaled { values, scale } => values.get(i).map(|x| x * scale),
        }
    }

    /// The column restricted to the points `range` (a scalar stays a scalar); `None`
    /// when `range` is out of bounds of a slice.
    #[inline]
    #[must_use]
    pub fn range(&self, range: Range<usize>) -> Option<Column<'a>> {
        match self {
            Column::Scalar(x) => Some(Column::Scalar(*x)),
            Column::Slice(s) => s.get(range).map(Column::Slice),
            Column::Scaled { values, scale } => values.get(range).map(|values| Column::Scaled {
                values,
                scale: *scale,
            }),
        }
    }

    /// Copy the values of points `start..start + dst.len()` into `dst`, scaled for a
    /// [`Scaled`](Column::Scaled) column (lengths checked by the caller).
    #[inline(always)]
    fn stage(&self, start: usize, dst: &mut [f64]) {
        match self {
            Column::Scalar(x) => dst.fill(*x),
            Column::Slice(s) => {
                if let Some(src) = s.get(start..start + dst.len()) {
                    dst.copy_from_slice(src);
                }
            }
            Column::Scaled { values, scale } => {
                if let Some(src) = values.get(start..start + dst.len()) {
                    for (d, x) in dst.iter_mut().zip(src) {
                        *d = x * scale;
                    }
                }
            }
        }
    }
}

impl From<f64> for Column<'_> {
    fn from(x: f64) -> Self {
        Column::Scalar(x)
    }
}

impl<'a> From<&'a [f64]> for Column<'a> {
    fn from(s: &'a [f64]) -> Self {
        Column::Slice(s)
    }
}

/// The operating points of a batch, as structure-of-arrays columns (see
/// [`OperatingPoint`] for the meaning and domain of each).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs<'a> {
    /// `sx` \[-\].
    pub sx: Column<'a>,
    /// `alpha` \[rad\].
    pub alpha: Column<'a>,
    /// `Fz` \[force\].
    pub fz: Column<'a>,
    /// `V` \[length/time\].
    pub v: Column<'a>,
}

impl<'a> Inputs<'a> {
    /// The columns in the order `sx, alpha, fz, v`.
    #[inline]
    #[must_use]
    pub fn columns(&self) -> [Column<'a>; 4] {
        [self.sx, self.alpha, self.fz, self.v]
    }

    /// Whether the inputs fit a batch of `n` points: every slice column has length `n`.
    #[inline]
    #[must_use]
    pub fn fits(&self, n: usize) -> bool {
        self.columns()
            .iter()
            .all(|c| c.slice_len().is_none_or(|l| l == n))
    }

    /// Operating point `i` (`None` when `i` is out of bounds of a slice column).
    #[inline]
    #[must_use]
    pub fn point(&self, i: usize) -> Option<OperatingPoint> {
        Some(OperatingPoint::new(
            self.sx.get(i)?,
            self.alpha.get(i)?,
            self.fz.get(i)?,
            self.v.get(i)?,
        ))
    }

    /// The inputs of the points `range` (for chunked or parallel evaluation); `None` when
    /// `range` is out of bounds of a slice column.
    #[inline]
    #[must_use]
    pub fn range(&self, range: Range<usize>) -> Option<Inputs<'a>> {
        Some(Inputs {
            sx: self.sx.range(range.clone())?,
            alpha: self.alpha.range(range.clone())?,
            fz: self.fz.range(range.clone())?,
            v: self.v.range(range)?,
        })
    }
}

/// Caller-provided output slices, all of the batch length; each is skipped when `None`
/// (its values are not stored).
#[derive(Debug, Default)]
pub struct Outputs<'a> {
    /// `Fx` \[force\].
    pub fx: Option<&'a mut [f64]>,
    /// `Fy` \[force\].
    pub fy: Option<&'a mut [f64]>,
    /// `Mz` \[force x length\]; NaN for a model without an aligning moment.
    pub mz: Option<&'a mut [f64]>,
    /// `xi_a / L` \[-\].
    pub adhesion_limit: Option<&'a mut [f64]>,
    /// `xi_s / L` \[-\].
    pub transition_limit: Option<&'a mut [f64]>,
    /// [`TractionMode::code`](crate::TractionMode::code); [`INVALID_MODE`] for an invalid
    /// point under [`OnInvalid::Fill`].
    pub mode: Option<&'a mut [u8]>,
    /// Why each point is invalid: [`Error::reason_number`] (1 and up, the position of
    /// the reason in [`DomainError::CODES`](crate::types::error::DomainError::CODES)
    /// plus one), [`VALID_REASON`] (0) for a valid point.
    pub reason: Option<&'a mut [u8]>,
}

/// Reason number written for a valid point ([`Outputs::reason`]).
pub const VALID_REASON: u8 = 0;

/// Both halves of an optional output slice.
type SplitOpt<'a, T> = (Option<&'a mut [T]>, Option<&'a mut [T]>);

fn split_opt<T>(s: Option<&mut [T]>, mid: usize) -> Option<SplitOpt<'_, T>> {
    match s {
        None => Some((None, None)),
        Some(s) => s.split_at_mut_checked(mid).map(|(a, b)| (Some(a), Some(b))),
    }
}

impl<'a> Outputs<'a> {
    /// Outputs for the forces only (add the other slices by assigning the fields).
    #[must_use]
    pub fn new(fx: &'a mut [f64], fy: &'a mut [f64]) -> Self {
        Self {
            fx: Some(fx),
            fy: Some(fy),
            ..Self::default()
        }
    }

    /// The lengths of the present slices, in field order (`None` for an absent one).
    fn lens(&self) -> [Option<usize>; 7] {
        fn l<T>(s: &Option<&mut [T]>) -> Option<usize> {
            s.as_ref().map(|s| s.len())
        }
        [
            l(&self.fx),
            l(&self.fy),
            l(&self.mz),
            l(&self.adhesion_limit),
            l(&self.transition_limit),
            l(&self.mode),
            l(&self.reason),
        ]
    }

    /// The batch length: the length of the first present slice (in field order), 0
    /// when none is (see [`check_lengths`] for a batch without outputs).
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.lens().into_iter().flatten().next().unwrap_or(0)
    }

    /// Whether the batch is empty ([`len`](Self::len) 0).
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether every present slice has the same length.
    #[inline]
    #[must_use]
    pub fn is_consistent(&self) -> bool {
        let n = self.len();
        self.lens().into_iter().flatten().all(|l| l == n)
    }

    /// Split into the outputs of points `..mid` and `mid..` (`None` when a present slice
    /// is shorter than `mid`).
    #[must_use]
    pub fn split_at(self, mid: usize) -> Option<(Outputs<'a>, Outputs<'a>)> {
        let (fx0, fx1) = split_opt(self.fx, mid)?;
        let (fy0, fy1) = split_opt(self.fy, mid)?;
        let (mz0, mz1) = split_opt(self.mz, mid)?;
        let (a0, a1) = split_opt(self.adhesion_limit, mid)?;
        let (s0, s1) = split_opt(self.transition_limit, mid)?;
        let (m0, m1) = split_opt(self.mode, mid)?;
        let (r0, r1) = split_opt(self.reason, mid)?;
        Some((
            Outputs {
                fx: fx0,
                fy: fy0,
                mz: mz0,
                adhesion_limit: a0,
                transition_limit: s0,
                mode: m0,
                reason: r0,
            },
            Outputs {
                fx: fx1,
                fy: fy1,
                mz: mz1,
                adhesion_limit: a1,
                transition_limit: s1,
                mode: m1,
                reason: r1,
            },
        ))
    }

    /// Consecutive chunks of at most `size` points (at least 1), each with the index of
    /// its first point, e.g. to hand to threads together with
    /// `inputs.range(start..start + chunk.len())`. Stops early if the outputs are not
    /// [consistent](Self::is_consistent); yields nothing without any output slice.
    pub fn chunks(self, size: usize) -> impl Iterator<Item = (usize, Outputs<'a>)> {
        let size = size.max(1);
        let mut rest = Some(self);
        let mut start = 0;
        core::iter::from_fn(move || {
            let r = rest.take()?;
            if r.is_empty() {
                return None;
            }
            let mid = size.min(r.len());
            let (head, tail) = r.split_at(mid)?;
            let at = start;
            start += mid;
            rest = Some(tail);
            Some((at, head))
        })
    }
}

/// What to do with a point outside the model's domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum OnInvalid {
    /// Return the first invalid point's index and error; the points before it are
    /// written, that point and the ones after it are left untouched.
    #[default]
    Stop,
    /// Write NaN to the point's float outputs and [`INVALID_MODE`] to its mode, and go on.
    Fill,
}

/// An invalid point of a batch: its index and its error (the error
/// [`TractionModel::evaluate`](crate::TractionModel::evaluate) gives for it). The shape of [`BatchError::Point`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InvalidPoint {
    /// Index of the point in the batch.
    pub index: usize,
    /// Why the point is invalid.
    pub error: Error,
}

impl From<InvalidPoint> for BatchError {
    fn from(p: InvalidPoint) -> Self {
        BatchError::Point {
            index: p.index,
            error: p.error,
        }
    }
}

/// Outcome of a batch that ran to its end.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BatchSummary {
    /// Number of invalid points (filled under [`OnInvalid::Fill`]; always 0 under
    /// [`OnInvalid::Stop`]).
    pub invalid: usize,
    /// The first invalid point.
    pub first_invalid: Option<InvalidPoint>,
}

impl BatchSummary {
    /// The summary of a chunk that starts at point `start` of the whole batch.
    #[must_use]
    pub fn offset(self, start: usize) -> Self {
        Self {
            invalid: self.invalid,
            first_invalid: self.first_invalid.map(|p| InvalidPoint {
                index: p.index + start,
                error: p.error,
            }),
        }
    }

    /// Combine with the summary of a later chunk (indices already offset).
    #[must_use]
    pub fn merge(self, later: Self) -> Self {
        Self {
            invalid: self.invalid + later.invalid,
            first_invalid: self.first_invalid.or(later.first_invalid),
        }
    }
}

/// Check the lengths: every output slice and every input slice column has the batch
/// length, that of the first present output slice ([`Outputs::len`]) or, without any
/// output, of the first slice column (0 when every column is a scalar). Returns it.
///
/// # Errors
/// [`BatchError::LengthMismatch`] naming the first mismatching input length (or the
/// mismatching output length).
pub fn check_lengths(inputs: &Inputs<'_>, out: &Outputs<'_>) -> Result<usize, BatchError> {
    let lens = out.lens();
    let first_slice = || inputs.columns().iter().find_map(Column::slice_len);
    let n = lens
        .iter()
        .flatten()
        .next()
        .copied()
        .or_else(first_slice)
        .unwrap_or(0);
    let mismatch = |inputs| Err(BatchError::LengthMismatch { inputs, outputs: n });
    // An odd output length is reported as the "inputs" side: the batch length is the
    // first output's.
    if let Some(bad) = lens.into_iter().flatten().find(|&l| l != n) {
        return mismatch(bad);
    }
    for c in inputs.columns() {
        if let Some(l) = c.slice_len().filter(|&l| l != n) {
            return mismatch(l);
        }
    }
    Ok(n)
}

/// One block of staged inputs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Staged {
    pub(crate) sx: [f64; BLOCK],
    pub(crate) alpha: [f64; BLOCK],
    pub(crate) fz: [f64; BLOCK],
    pub(crate) v: [f64; BLOCK],
}

impl Staged {
    pub(crate) const fn new() -> Self {
        Self {
            sx: [0.0; BLOCK],
            alpha: [0.0; BLOCK],
            fz: [0.0; BLOCK],
            v: [0.0; BLOCK],
        }
    }

    /// Copy the inputs of points `start..start + m` (`m <= BLOCK`, lengths checked).
    #[inline(always)]
    pub(crate) fn load(&mut self, inputs: &Inputs<'_>, start: usize, m: usize) {
        let m = m.min(BLOCK);
        inputs.sx.stage(start, &mut self.sx[..m]);
        inputs.alpha.stage(start, &mut self.alpha[..m]);
        inputs.fz.stage(start, &mut self.fz[..m]);
        inputs.v.stage(start, &mut self.v[..m]);
    }

    /// Whether all the first `m` points are inside the common domain with `fz > 0`, so
    /// that each would pass [`OperatingPoint::check`] and touch the ground: the block
    /// can skip those per-point tests. Branch-free over the block (vectorised).
    #[inline(always)]
    pub(crate) fn clean(&self, m: usize) -> bool {
        let m = m.min(BLOCK);
        let mut ok = true;
        for (((&sx, &alpha), &fz), &v) in self.sx[..m]
            .iter()
            .zip(&self.alpha[..m])
            .zip(&self.fz[..m])
            .zip(&self.v[..m])
        {
            ok &= in_domain(sx, alpha, fz, v) & (fz != 0.0);
        }
        ok
    }

    /// Operating point `j` of the block.
    #[inline(always)]
    pub(crate) fn point(&self, j: usize) -> OperatingPoint {
        let j = j % BLOCK;
        OperatingPoint::new(self.sx[j], self.alpha[j], self.fz[j], self.v[j])
    }
}

/// The results of one block, staged on the stack and copied to the [`Outputs`] once per
/// block, so that the per-point loop stores to arrays of a known length: no per-point
/// bounds check and no per-point test of which optional outputs are present.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StagedOut {
    pub(crate) fx: [f64; BLOCK],
    pub(crate) fy: [f64; BLOCK],
    pub(crate) mz: [f64; BLOCK],
    pub(crate) adhesion_limit: [f64; BLOCK],
    pub(crate) transition_limit: [f64; BLOCK],
    pub(crate) mode: [u8; BLOCK],
    /// [`Error::reason_number`] of the failing points, [`VALID_REASON`] elsewhere (set
    /// only by [`fail`](Self::fail), cleared by [`start_block`](Self::start_block)).
    pub(crate) reason: [u8; BLOCK],
    /// Number of failing points of the block ([`fail`](Self::fail)).
    pub(crate) failed: usize,
    /// The block's first failing point (slot and error).
    pub(crate) first_failed: Option<(usize, Error)>,
}

fn flush_one<T: Copy>(dst: Option<&mut [T]>, src: &[T], start: usize, m: usize) {
    if let (Some(d), Some(s)) = (dst.and_then(|d| d.get_mut(start..start + m)), src.get(..m)) {
        d.copy_from_slice(s);
    }
}

impl StagedOut {
    pub(crate) const fn new() -> Self {
        Self {
            fx: [0.0; BLOCK],
            fy: [0.0; BLOCK],
            mz: [0.0; BLOCK],
            adhesion_limit: [0.0; BLOCK],
            transition_limit: [0.0; BLOCK],
            mode: [0; BLOCK],
            reason: [VALID_REASON; BLOCK],
            failed: 0,
            first_failed: None,
        }
    }

    /// Record slot `j` as failing with `error`: NaN and [`INVALID_MODE`] in its
    /// outputs, counted, and kept as the block's first error if it is.
    #[cold]
    pub(crate) fn fail(&mut self, j: usize, error: Error) {
        self.set_invalid(j);
        self.reason[j % BLOCK] = error.reason_number();
        self.failed += 1;
        if self.first_failed.is_none() {
            self.first_failed = Some((j, error));
        }
    }

    /// Stage point `j`'s result (`mz` NaN for a model without an aligning moment).
    #[inline(always)]
    pub(crate) fn set(&mut self, j: usize, t: &Traction) {
        let j = j % BLOCK;
        self.fx[j] = t.fx;
        self.fy[j] = t.fy;
        self.mz[j] = t.mz.unwrap_or(f64::NAN);
        self.adhesion_limit[j] = t.adhesion_limit;
        self.transition_limit[j] = t.transition_limit;
        self.mode[j] = t.mode.code();
    }

    /// Stage point `j` as invalid: NaN and [`INVALID_MODE`].
    #[inline]
    fn set_invalid(&mut self, j: usize) {
        let j = j % BLOCK;
        self.fx[j] = f64::NAN;
        self.fy[j] = f64::NAN;
        self.mz[j] = f64::NAN;
        self.adhesion_limit[j] = f64::NAN;
        self.transition_limit[j] = f64::NAN;
        self.mode[j] = INVALID_MODE;
    }

    /// Forget the previous block's failures (its reasons only where there were any).
    #[inline(always)]
    pub(crate) fn start_block(&mut self) {
        if self.failed > 0 {
            self.reason.fill(VALID_REASON);
        }
        self.failed = 0;
        self.first_failed = None;
    }

    /// Copy the first `m` staged results to the present outputs of points
    /// `start..start + m` (lengths checked by the caller).
    #[inline]
    pub(crate) fn flush(&self, out: &mut Outputs<'_>, start: usize, m: usize) {
        flush_one(out.fx.as_deref_mut(), &self.fx, start, m);
        flush_one(out.fy.as_deref_mut(), &self.fy, start, m);
        flush_one(out.mz.as_deref_mut(), &self.mz, start, m);
        flush_one(
            out.adhesion_limit.as_deref_mut(),
            &self.adhesion_limit,
            start,
            m,
        );
        flush_one(
            out.transition_limit.as_deref_mut(),
            &self.transition_limit,
            start,
            m,
        );
        flush_one(out.mode.as_deref_mut(), &self.mode, start, m);
        flush_one(out.reason.as_deref_mut(), &self.reason, start, m);
    }
}

/// A block kernel of the [`drive`]r: fills the results of the first `m` staged points
/// (and records the failing ones with [`StagedOut::fail`]).
///
/// A trait with an always-inlined method rather than a closure: the data-parallel
/// kernels run inside a function compiled for a wider instruction set (see
/// `simd`), and only code inlined into it is compiled for that set; a closure's body
/// is a function of its own that the compiler may keep out of line.
pub(crate) trait Block {
    /// The results of the first `m` points of `staged` into `results`.
    fn block(&mut self, staged: &Staged, m: usize, results: &mut StagedOut);
}

/// A closure as a block kernel (see [`drive`]).
struct BlockFn<F>(F);

impl<F: FnMut(&Staged, usize, &mut StagedOut)> Block for BlockFn<F> {
    #[inline(always)]
    fn block(&mut self, staged: &Staged, m: usize, results: &mut StagedOut) {
        (self.0)(staged, m, results);
    }
}

/// [`drive_block`] with a closure as the block kernel, for paths compiled for the
/// target's own features (the closure's body may stay a function of its own).
#[inline(always)]
pub(crate) fn drive<K>(
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
    kernel: K,
) -> Result<BatchSummary, BatchError>
where
    // The staged inputs, the number of points of the block, the block's results.
    K: FnMut(&Staged, usize, &mut StagedOut),
{
    drive_block(inputs, out, on_invalid, BlockFn(kernel))
}

/// The one block driver of every batch path (scalar slices, SIMD): checks the lengths,
/// stages each block of [`BLOCK`] inputs, lets `kernel` fill the block's results (and
/// record its failing points with [`StagedOut::fail`]), applies the [`OnInvalid`]
/// policy and copies the results to the outputs.
#[inline(always)]
pub(crate) fn drive_block<K: Block>(
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
    mut kernel: K,
) -> Result<BatchSummary, BatchError> {
    let n = check_lengths(inputs, out)?;
    let mut summary = BatchSummary::default();
    let mut staged = Staged::new();
    let mut results = StagedOut::new();
    let mut start = 0;
    while start < n {
        let m = BLOCK.min(n - start);
        staged.load(inputs, start, m);
        results.start_block();
        kernel.block(&staged, m, &mut results);
        if let Some((j, error)) = results.first_failed {
            match on_invalid {
                OnInvalid::Stop => {
                    results.flush(out, start, j);
                    return Err(BatchError::Point {
                        index: start + j,
                        error,
                    });
                }
                OnInvalid::Fill => {
                    summary.invalid += results.failed;
                    summary.first_invalid.get_or_insert(InvalidPoint {
                        index: start + j,
                        error,
                    });
                }
            }
        }
        results.flush(out, start, m);
        start += m;
    }
    Ok(summary)
}

/// The scalar block kernel: first the sine and cosine of every slip angle of the block
/// ([`sin_cos_half_pi`](crate::num::trig::sin_cos_half_pi), a loop the compiler vectorises,
/// into `sin`, `cos`), then each point from [`Slip::from_trig`] and the model's
/// [`evaluate_unchecked`](crate::TractionModel::evaluate_unchecked), in a loop of its own that
/// keeps the tire's constants and the point in registers.
///
/// The results are bit-identical to [`evaluate`](crate::TractionModel::evaluate) point by
/// point (the trigonometry of [`Slip::new`] on the domain, same [`Slip::from_trig`],
/// same kernel); the domain check and the wheel off the ground are handled exactly as
/// there.
// Not inlined into the driver's closure: as a function of its own its reference
// arguments are known not to alias, so the tire's constants stay in registers while
// the results are stored (inlined, they are reached through the closure's captures and
// reloaded after every store).
#[inline(never)]
pub(crate) fn scalar_block<M: PointKernel + ?Sized>(
    model: &M,
    staged: &Staged,
    m: usize,
    results: &mut StagedOut,
    sin: &mut [f64; BLOCK],
    cos: &mut [f64; BLOCK],
) {
    let m = m.min(BLOCK);
    let tire = model.point_tire();
    for ((alpha, s), c) in staged.alpha[..m]
        .iter()
        .zip(sin.iter_mut())
        .zip(cos.iter_mut())
    {
        // `Slip::new`'s trigonometry on the domain (unspecified but finite outside
        // it, where the point is rejected before its value is used); branch-free,
        // so this loop vectorises.
        (*s, *c) = crate::num::trig::sin_cos_half_pi(*alpha);
    }
    let clean = staged.clean(m);
    for j in 0..m {
        let op = staged.point(j);
        let slip = |j: usize| Slip::from_trig(op.sx, sin[j % BLOCK], cos[j % BLOCK], tire);
        let r = if clean {
            // In the domain with contact (see `Staged::clean`): `evaluate` is the kernel.
            model
                .point_evaluate_unchecked(&op, &slip(j))
                .and_then(|t| finite_or_overflow(model.point_name(), t))
        } else {
            // `TractionModel::evaluate` with the slip state from the first pass.
            match op.check(model.point_name()) {
                Ok(()) if op.fz == 0.0 => {
                    Ok(Traction::no_contact(model.point_has_aligning_moment()))
                }
                Ok(()) => model
                    .point_evaluate_unchecked(&op, &slip(j))
                    .and_then(|t| finite_or_overflow(model.point_name(), t)),
                Err(e) => Err(e),
            }
        };
        match r {
            Ok(t) => results.set(j, &t),
            Err(e) => results.fail(j, e),
        }
    }
}

/// The scalar slice API of `model`: [`drive`] with [`scalar_block`].
#[inline]
pub(crate) fn evaluate_slices_scalar<M: PointKernel + ?Sized>(
    model: &M,
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
) -> Result<BatchSummary, BatchError> {
    let (mut sin, mut cos) = ([0.0; BLOCK], [0.0; BLOCK]);
    drive(inputs, out, on_invalid, |staged, m, results| {
        scalar_block(model, staged, m, results, &mut sin, &mut cos);
    })
}

/// Which batch kernel evaluates a slice call, and for which instruction set.
///
/// [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices) runs [`Isa::detected`] (AVX2 where the CPU has
/// it, else the widest one it runs); [`TractionModel::evaluate_slices_with`](crate::TractionModel::evaluate_slices_with) runs a chosen one (tests and
/// benchmarks run every one [`Isa::available`] lists). Every kernel gives the same
/// values, bit for bit, as [`TractionModel::evaluate`](crate::TractionModel::evaluate), and the same errors.
///
/// The data-parallel kernels need the cargo feature `simd` (on by default). With `std`
/// on x86-64 each is compiled for [`Avx2`](Isa::Avx2) and [`Avx512`](Isa::Avx512) next
/// to the target's baseline, and the CPU's features are detected at run time (the
/// standard library caches the detection); without `std` only the features the target
/// enables at compile time (`-C target-feature`, `-C target-cpu`) count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Isa {
    /// The scalar block kernel: one point at a time (the slip angles' trigonometry of a
    /// block vectorised by the compiler), compiled for the target's static features.
    /// Always available.
    Scalar,
    /// The data-parallel kernel compiled for the target's static features (SSE2 on
    /// baseline x86-64). Feature `simd`.
    Simd,
    /// The data-parallel kernel compiled for x86-64-v3: AVX2, FMA, BMI1/2, LZCNT, MOVBE
    /// (no fused multiply-add is formed: the results are those of the other kernels).
    /// Feature `simd`, x86-64, an AVX2 CPU.
    Avx2,
    /// The data-parallel kernel compiled for x86-64-v4: AVX-512 F, VL, BW, DQ, CD on top
    /// of [`Avx2`](Isa::Avx2). Feature `simd`, x86-64, an AVX-512 CPU.
    Avx512,
}

impl Isa {
    /// Every kernel, from the narrowest to the widest.
    pub const ALL: [Isa; 4] = [Isa::Scalar, Isa::Simd, Isa::Avx2, Isa::Avx512];

    /// Name: `"scalar"`, `"simd"`, `"avx2"`, `"avx512"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Isa::Scalar => "scalar",
            Isa::Simd => "simd",
            Isa::Avx2 => "avx2",
            Isa::Avx512 => "avx512",
        }
    }

    /// The kernel of [`name`](Self::name) `name`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Isa> {
        Isa::ALL.into_iter().find(|i| i.name() == name)
    }

    /// Whether this build and this CPU can run the kernel.
    #[must_use]
    pub fn is_available(self) -> bool {
        match self {
            Isa::Scalar => true,
            #[cfg(feature = "simd")]
            Isa::Simd => true,
            #[cfg(feature = "simd")]
            Isa::Avx2 => crate::batch::simd::has_avx2(),
            #[cfg(feature = "simd")]
            Isa::Avx512 => crate::batch::simd::has_avx512(),
            #[cfg(not(feature = "simd"))]
            _ => false,
        }
    }

    /// The kernel [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices) runs: [`Avx2`](Isa::Avx2) where
    /// the CPU has it, else the widest available one. [`Avx512`](Isa::Avx512) runs only
    /// when asked for by name ([`TractionModel::evaluate_slices_with`](crate::TractionModel::evaluate_slices_with)): on the
    /// AVX-512 Xeon it was measured on it is no faster than AVX2 for any model
    /// (criterion, 1000 mixed points, six paired runs, median of avx512 / avx2 time:
    /// HSRI-NBS-I 1.11, HSRI-NBS-II 1.12, Goodyear 1.01, Sakai 1.03, HSRI-NBS-III 1.04).
    #[must_use]
    pub fn detected() -> Isa {
        Isa::ALL
            .into_iter()
            .rev()
            .find(|&i| i != Isa::Avx512 && i.is_available())
            .unwrap_or(Isa::Scalar)
    }

    /// The available kernels, from the narrowest to the widest.
    pub fn available() -> impl Iterator<Item = Isa> {
        Isa::ALL.into_iter().filter(|i| i.is_available())
    }

    /// This kernel if it is available, else the widest available one narrower than it.
    #[must_use]
    pub fn or_narrower(self) -> Isa {
        Isa::ALL
            .into_iter()
            .rev()
            .find(|&i| i <= self && i.is_available())
            .unwrap_or(Isa::Scalar)
    }
}

impl core::fmt::Display for Isa {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// What the slice kernels evaluate, point by point: a model's name, its tire, and its
/// checked and unchecked evaluation. Provided for every
/// [`TractionModel`](crate::TractionModel) (in `models`), so that this layer needs
/// nothing above it.
pub(crate) trait PointKernel {
    /// [`TractionModel::name`](crate::TractionModel::name).
    fn point_name(&self) -> &'static str;
    /// [`TractionModel::has_aligning_moment`](crate::TractionModel::has_aligning_moment).
    fn point_has_aligning_moment(&self) -> bool;
    /// [`TractionModel::tire`](crate::TractionModel::tire).
    fn point_tire(&self) -> &TireParams;
    /// [`TractionModel::evaluate`](crate::TractionModel::evaluate).
    fn point_evaluate(&self, op: &OperatingPoint) -> Result<Traction, Error>;
    /// [`TractionModel::evaluate_unchecked`](crate::TractionModel::evaluate_unchecked).
    fn point_evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip)
        -> Result<Traction, Error>;
}

/// [`BatchError::LengthMismatch`] unless a batch of `inputs` points has `outputs` slots:
/// the check of every call that fills a caller-given slice of results.
pub(crate) fn length_check(inputs: usize, outputs: usize) -> Result<(), BatchError> {
    if inputs == outputs {
        Ok(())
    } else {
        Err(BatchError::LengthMismatch { inputs, outputs })
    }
}

/// The slice API of a model with a generic kernel (every contact model): the kernel
/// `isa`, or the widest available one narrower than it ([`Isa::or_narrower`]); the
/// data-parallel lane kernels with the `simd` feature, else the scalar block kernel.
#[inline]
pub(crate) fn evaluate_slices_kernel<M: Kernel + PointKernel>(
    model: &M,
    inputs: &Inputs<'_>,
    out: &mut Outputs<'_>,
    on_invalid: OnInvalid,
    isa: Isa,
) -> Result<BatchSummary, BatchError> {
    match isa.or_narrower() {
        #[cfg(feature = "simd")]
        isa @ (Isa::Simd | Isa::Avx2 | Isa::Avx512) => {
            let call = simd::Call {
                inputs,
                out,
                on_invalid,
            };
            simd::evaluate_slices_simd(model, call, isa)
        }
        _ => evaluate_slices_scalar(model, inputs, out, on_invalid),
    }
}

/// Owned output buffers for the slice-API tests, every slot pre-filled with 7 so
/// that a slot the evaluation leaves unwritten shows.
#[cfg(test)]
pub(crate) struct Bufs {
    pub(crate) fx: Vec<f64>,
    pub(crate) fy: Vec<f64>,
    pub(crate) mz: Vec<f64>,
    pub(crate) a: Vec<f64>,
    pub(crate) s: Vec<f64>,
    pub(crate) mode: Vec<u8>,
    pub(crate) reason: Vec<u8>,
}

#[cfg(test)]
impl Bufs {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            fx: vec![7.0; n],
            fy: vec![7.0; n],
            mz: vec![7.0; n],
            a: vec![7.0; n],
            s: vec![7.0; n],
            mode: vec![7; n],
            reason: vec![7; n],
        }
    }
    /// All output columns; the moment column only when `moment`.
    pub(crate) fn outputs(&mut self, moment: bool) -> Outputs<'_> {
        Outputs {
            fx: Some(&mut self.fx),
            fy: Some(&mut self.fy),
            mz: moment.then_some(&mut self.mz[..]),
            adhesion_limit: Some(&mut self.a),
            transition_limit: Some(&mut self.s),
            mode: Some(&mut self.mode),
            reason: Some(&mut self.reason),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::error::DomainError;
    use crate::{HsriNbs1, TireParams, TractionMode, TractionModel};
    use proptest::prelude::*;

    fn model() -> HsriNbs1 {
        HsriNbs1::new(TireParams::fr70_14())
    }

    impl Bufs {
        /// Bit-exact comparison of slot `i` with `t` (NaN where `t` has no moment).
        fn assert_eq_at(&self, i: usize, t: &Traction) {
            assert_eq!(self.fx[i].to_bits(), t.fx.to_bits(), "fx at {i}");
            assert_eq!(self.fy[i].to_bits(), t.fy.to_bits(), "fy at {i}");
            match t.mz {
                Some(mz) => assert_eq!(self.mz[i].to_bits(), mz.to_bits()),
                None => assert!(self.mz[i].is_nan()),
            }
            assert_eq!(self.a[i].to_bits(), t.adhesion_limit.to_bits());
            assert_eq!(self.s[i].to_bits(), t.transition_limit.to_bits());
            assert_eq!(self.mode[i], t.mode.code());
            assert_eq!(self.reason[i], VALID_REASON);
        }
        fn assert_invalid_at(&self, i: usize) {
            assert!(self.fx[i].is_nan() && self.fy[i].is_nan() && self.mz[i].is_nan());
            assert!(self.a[i].is_nan() && self.s[i].is_nan());
            assert_eq!(self.mode[i], INVALID_MODE);
        }
    }

    fn inputs<'a>(sx: &'a [f64], alpha: &'a [f64], fz: &'a [f64], v: &'a [f64]) -> Inputs<'a> {
        Inputs {
            sx: Column::Slice(sx),
            alpha: Column::Slice(alpha),
            fz: Column::Slice(fz),
            v: Column::Slice(v),
        }
    }

    /// Any value of the common domain and some outside it.
    fn value(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => lo..hi,
            1 => Just(lo),
            1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(hi + 1.0), Just(1e101)],
        ]
    }

    fn column(n: usize, lo: f64, hi: f64) -> impl Strategy<Value = Vec<f64>> {
        // Length 1 (broadcast) or n.
        prop_oneof![
            1 => proptest::collection::vec(value(lo, hi), 1),
            3 => proptest::collection::vec(value(lo, hi), n),
        ]
    }

    fn as_column(v: &[f64], n: usize) -> Column<'_> {
        if v.len() == 1 && n != 1 {
            Column::Scalar(v[0])
        } else {
            Column::Slice(v)
        }
    }

    fn batch() -> impl Strategy<Value = (usize, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>)> {
        (0usize..300).prop_flat_map(|n| {
            (
                Just(n),
                column(n, -3.0, 1.0),
                column(n, -1.5, 1.5),
                column(n, 0.0, 5000.0),
                column(n, 0.0, 60.0),
            )
        })
    }

    /// Every output and the summary of `m` on `inp` (`n` points) with the kernel `isa`
    /// against `evaluate` point by point, under both policies and in chunks.
    fn check_against_evaluate<M: TractionModel + 'static>(
        m: &M,
        isa: Isa,
        inp: &Inputs<'_>,
        n: usize,
    ) -> Result<(), TestCaseError> {
        let mut b = Bufs::new(n);
        let summary = m
            .evaluate_slices_with(inp, &mut b.outputs(true), OnInvalid::Fill, isa)
            .unwrap();
        let mut invalid = 0;
        let mut first = None;
        for i in 0..n {
            let op = inp.point(i).unwrap();
            match m.evaluate(&op) {
                Ok(t) => b.assert_eq_at(i, &t),
                Err(error) => {
                    b.assert_invalid_at(i);
                    prop_assert_eq!(b.reason[i], error.reason_number());
                    prop_assert!(b.reason[i] != VALID_REASON);
                    invalid += 1;
                    first.get_or_insert(InvalidPoint { index: i, error });
                }
            }
        }
        prop_assert_eq!(
            summary,
            BatchSummary {
                invalid,
                first_invalid: first
            },
            "{}",
            isa
        );

        // Stop: same as Fill up to the first invalid point, nothing written after.
        let mut c = Bufs::new(n);
        let r = m.evaluate_slices_with(inp, &mut c.outputs(true), OnInvalid::Stop, isa);
        match first {
            None => prop_assert_eq!(r, Ok(BatchSummary::default())),
            Some(p) => {
                let i0 = p.index;
                prop_assert_eq!(r, Err(BatchError::from(p)), "{}", isa);
                for (x, y) in c.fx[..i0].iter().zip(&b.fx[..i0]) {
                    prop_assert_eq!(x.to_bits(), y.to_bits());
                }
                prop_assert!(c.fx[i0..].iter().all(|&x| x == 7.0));
                prop_assert!(c.mode[i0..].iter().all(|&x| x == 7));
            }
        }

        // Chunked evaluation gives the same outputs and the same merged summary.
        let mut d = Bufs::new(n);
        let mut merged = BatchSummary::default();
        for (start, mut chunk) in d.outputs(true).chunks(37) {
            let sub = inp.range(start..start + chunk.len()).unwrap();
            let s = m
                .evaluate_slices_with(&sub, &mut chunk, OnInvalid::Fill, isa)
                .unwrap();
            merged = merged.merge(s.offset(start));
        }
        prop_assert_eq!(merged, summary);
        for (x, y) in d.fx.iter().zip(&b.fx) {
            prop_assert_eq!(x.to_bits(), y.to_bits());
        }
        prop_assert_eq!(&d.mode, &b.mode);
        prop_assert_eq!(&d.reason, &b.reason);

        // One output alone (which one varies with the batch): the same values as with
        // every output, nothing else written.
        {
            let k = (n + isa as usize) % 7;
            let mut e = Bufs::new(n);
            let mut out = Outputs::default();
            match k {
                0 => out.fx = Some(&mut e.fx),
                1 => out.fy = Some(&mut e.fy),
                2 => out.mz = Some(&mut e.mz),
                3 => out.adhesion_limit = Some(&mut e.a),
                4 => out.transition_limit = Some(&mut e.s),
                5 => out.mode = Some(&mut e.mode),
                _ => out.reason = Some(&mut e.reason),
            }
            let s = m
                .evaluate_slices_with(inp, &mut out, OnInvalid::Fill, isa)
                .unwrap();
            prop_assert_eq!(s, summary);
            let floats = [
                (&e.fx, &b.fx),
                (&e.fy, &b.fy),
                (&e.mz, &b.mz),
                (&e.a, &b.a),
                (&e.s, &b.s),
            ];
            for (j, (got, want)) in floats.into_iter().enumerate() {
                for (x, y) in got.iter().zip(want) {
                    if j == k {
                        prop_assert_eq!(x.to_bits(), y.to_bits(), "output {} {}", k, isa);
                    } else {
                        prop_assert_eq!(*x, 7.0);
                    }
                }
            }
            let mode_ok = if k == 5 {
                e.mode == b.mode
            } else {
                e.mode.iter().all(|&c| c == 7)
            };
            let reason_ok = if k == 6 {
                e.reason == b.reason
            } else {
                e.reason.iter().all(|&c| c == 7)
            };
            prop_assert!(mode_ok && reason_ok, "output {} {}", k, isa);
        }
        Ok(())
    }

    proptest! {
        #[test]
        fn slices_equal_pointwise_traction((n, sx, al, fz, v) in batch()) {
            let inp = Inputs {
                sx: as_column(&sx, n),
                alpha: as_column(&al, n),
                fz: as_column(&fz, n),
                v: as_column(&v, n),
            };
            let tire = TireParams::fr70_14();
            for isa in Isa::available() {
                check_against_evaluate(&model(), isa, &inp, n)?;
                for name in crate::MODEL_NAMES {
                    let m = crate::AnyModel::from_name(name, tire).unwrap();
                    check_against_evaluate(&m, isa, &inp, n)?;
                }
            }
        }
    }

    /// Points inside the domain with contact (so that whole blocks take the fast
    /// path of `Staged::clean`), with an occasional invalid or no-contact point.
    fn clean_batch() -> impl Strategy<Value = Vec<(f64, f64, f64, f64)>> {
        let point = (
            prop_oneof![6 => -3.0..1.0f64, 1 => Just(1.0), 1 => Just(0.0), 1 => -1e6..-3.0f64],
            prop_oneof![6 => -1.5..1.5f64, 1 => Just(0.0)],
            0.1..5000.0f64,
            0.0..300.0f64,
        );
        let odd = prop_oneof![
            Just((0.1, 0.1, 0.0, 25.0)),
            Just((1.5, 0.1, 1000.0, 25.0)),
            Just((0.1, f64::NAN, 1000.0, 25.0)),
        ];
        proptest::collection::vec(prop_oneof![200 => point, 1 => odd], 0..400)
    }

    proptest! {
        #[test]
        fn clean_blocks_equal_pointwise_traction(pts in clean_batch()) {
            let n = pts.len();
            let col = |f: fn(&(f64, f64, f64, f64)) -> f64| pts.iter().map(f).collect::<Vec<_>>();
            let (sx, al, fz, v) = (col(|p| p.0), col(|p| p.1), col(|p| p.2), col(|p| p.3));
            let inp = inputs(&sx, &al, &fz, &v);
            let tire = TireParams::fr70_14();
            for isa in Isa::available() {
                for name in crate::MODEL_NAMES {
                    let m = crate::AnyModel::from_name(name, tire).unwrap();
                    check_against_evaluate(&m, isa, &inp, n)?;
                }
            }
        }
    }

    #[test]
    fn broadcast_all_scalars_and_optional_outputs() {
        let m = model();
        let inp = Inputs {
            sx: 0.2.into(),
            alpha: 0.05.into(),
            fz: 1000.0.into(),
            v: 25.0.into(),
        };
        let t = m.evaluate(&inp.point(0).unwrap()).unwrap();
        let (mut fx, mut fy) = ([0.0; 130], [0.0; 130]);
        let s = m
            .evaluate_slices(&inp, &mut Outputs::new(&mut fx, &mut fy), OnInvalid::Stop)
            .unwrap();
        assert_eq!(s, BatchSummary::default());
        assert!(fx.iter().all(|&x| x == t.fx) && fy.iter().all(|&y| y == t.fy));
        // Empty batch.
        let s = m
            .evaluate_slices(&inp, &mut Outputs::new(&mut [], &mut []), OnInvalid::Stop)
            .unwrap();
        assert_eq!(s.invalid, 0);
    }

    #[test]
    fn scaled_columns_equal_converted_slices() {
        let m = model();
        let deg = [
            -89.0,
            -20.0,
            -0.5,
            0.0,
            3.0,
            7.25,
            45.0,
            90.0,
            f64::NAN,
            1e300,
        ];
        let scale = core::f64::consts::PI / 180.0;
        let rad: Vec<f64> = deg.iter().map(|d| d * scale).collect();
        let sx: Vec<f64> = (0..deg.len()).map(|i| 0.1 * i as f64 - 0.3).collect();
        let scaled = Column::Scaled {
            values: &deg,
            scale,
        };
        assert_eq!(scaled.get(4), Some(3.0 * scale));
        assert_eq!(scaled.slice_len(), Some(deg.len()));
        assert_eq!(
            scaled.range(2..4),
            Some(Column::Scaled {
                values: &deg[2..4],
                scale
            })
        );
        for isa in Isa::available() {
            let mut want = Bufs::new(deg.len());
            let mut got = Bufs::new(deg.len());
            let inp = Inputs {
                sx: Column::Slice(&sx),
                alpha: Column::Slice(&rad),
                fz: 1000.0.into(),
                v: 25.0.into(),
            };
            let s0 = m
                .evaluate_slices_with(&inp, &mut want.outputs(true), OnInvalid::Fill, isa)
                .unwrap();
            let inp = Inputs {
                alpha: scaled,
                ..inp
            };
            let s1 = m
                .evaluate_slices_with(&inp, &mut got.outputs(true), OnInvalid::Fill, isa)
                .unwrap();
            assert_eq!(s0, s1);
            // NaN and 1e300 deg are rejected (and 90 deg, if it rounds to pi/2).
            assert!(s0.invalid >= 2, "{isa}");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got.fx), bits(&want.fx), "{isa}");
            assert_eq!(bits(&got.fy), bits(&want.fy), "{isa}");
            assert_eq!(bits(&got.a), bits(&want.a), "{isa}");
            assert_eq!(got.mode, want.mode);
            assert_eq!(got.reason, want.reason);
        }
    }

    #[test]
    fn without_outputs_the_inputs_give_the_length() {
        let m = model();
        let sx = [0.1, 0.2, 1.5];
        let inp = Inputs {
            sx: Column::Slice(&sx),
            alpha: 0.0.into(),
            fz: 1000.0.into(),
            v: 25.0.into(),
        };
        let mut none = Outputs::default();
        assert_eq!(check_lengths(&inp, &none), Ok(3));
        let r = m.evaluate_slices(&inp, &mut none, OnInvalid::Stop);
        assert_eq!(r.map_err(|e| e.index()), Err(Some(2)));
        let s = m.evaluate_slices(&inp, &mut none, OnInvalid::Fill).unwrap();
        assert_eq!(s.invalid, 1);
        // Reasons: 0 where valid, the reason number where not.
        let mut reason = [7u8; 3];
        let mut out = Outputs {
            reason: Some(&mut reason),
            ..Outputs::default()
        };
        m.evaluate_slices(&inp, &mut out, OnInvalid::Fill).unwrap();
        assert_eq!(reason, [0, 0, DomainError::SlipBeyondLock(1.5).number()]);
        assert_eq!(
            DomainError::CODES[usize::from(reason[2]) - 1],
            "slip_beyond_lock"
        );
    }

    #[test]
    fn length_mismatches_write_nothing() {
        let m = model();
        let sx = [0.1; 5];
        let al = [0.0; 4];
        let one = [1000.0; 5];
        let inp = inputs(&sx, &al, &one, &one);
        let mut b = Bufs::new(5);
        let r = m.evaluate_slices(&inp, &mut b.outputs(true), OnInvalid::Fill);
        assert_eq!(
            r,
            Err(BatchError::LengthMismatch {
                inputs: 4,
                outputs: 5
            })
        );
        assert!(b.fx.iter().all(|&x| x == 7.0));
        let inp = inputs(&sx, &sx, &one, &one);
        let (mut fx, mut fy, mut mode) = ([0.0; 5], [0.0; 5], [0u8; 3]);
        let mut out = Outputs::new(&mut fx, &mut fy);
        out.mode = Some(&mut mode);
        let r = m.evaluate_slices(&inp, &mut out, OnInvalid::Fill);
        assert!(matches!(
            r,
            Err(BatchError::LengthMismatch {
                inputs: 3,
                outputs: 5
            })
        ));
        assert_eq!(fx, [0.0; 5]);
    }

    #[test]
    fn invalid_point_policies() {
        let m = model();
        let sx = [0.1, 1.5, 0.2, f64::NAN, 0.3];
        let rest = [0.0, 0.0, 0.0, 0.0, 0.0];
        let fz = [1000.0; 5];
        let v = [25.0; 5];
        let inp = inputs(&sx, &rest, &fz, &v);
        let mut b = Bufs::new(5);
        let s = m
            .evaluate_slices(&inp, &mut b.outputs(true), OnInvalid::Fill)
            .unwrap();
        assert_eq!(s.invalid, 2);
        let first = s.first_invalid.unwrap();
        assert_eq!(first.index, 1);
        assert!(matches!(
            first.error,
            Error::OutOfDomain {
                model: "hsri_nbs_1",
                ..
            }
        ));
        b.assert_invalid_at(1);
        b.assert_invalid_at(3);
        assert_eq!(b.mode[4], TractionMode::AdhesionSliding.code());
        let mut c = Bufs::new(5);
        let r = m.evaluate_slices(&inp, &mut c.outputs(true), OnInvalid::Stop);
        assert_eq!(r.map_err(|e| e.index()), Err(Some(1)));
        assert_eq!(c.fx[0], b.fx[0]);
        assert_eq!(&c.fx[1..], &[7.0; 4]);
    }

    #[test]
    fn kernel_choice() {
        assert!(Isa::Scalar.is_available());
        assert!(Isa::detected().is_available());
        let widest_but_avx512 = Isa::available().filter(|&i| i != Isa::Avx512).last();
        assert_eq!(widest_but_avx512, Some(Isa::detected()));
        for isa in Isa::ALL {
            assert_eq!(Isa::from_name(isa.name()), Some(isa));
            assert!(isa.or_narrower() <= isa && isa.or_narrower().is_available());
        }
        assert_eq!(Isa::from_name("sse9"), None);
        assert_eq!(Isa::Simd.is_available(), cfg!(feature = "simd"));
        #[cfg(all(feature = "simd", target_arch = "x86_64"))]
        {
            let avx2 = ["avx2", "fma", "bmi1", "bmi2", "lzcnt", "popcnt"];
            let has = |f: &str| match f {
                "avx2" => std::is_x86_feature_detected!("avx2"),
                "fma" => std::is_x86_feature_detected!("fma"),
                "bmi1" => std::is_x86_feature_detected!("bmi1"),
                "bmi2" => std::is_x86_feature_detected!("bmi2"),
                "lzcnt" => std::is_x86_feature_detected!("lzcnt"),
                "popcnt" => std::is_x86_feature_detected!("popcnt"),
                "avx512f" => std::is_x86_feature_detected!("avx512f"),
                "avx512vl" => std::is_x86_feature_detected!("avx512vl"),
                "avx512bw" => std::is_x86_feature_detected!("avx512bw"),
                "avx512dq" => std::is_x86_feature_detected!("avx512dq"),
                "avx512cd" => std::is_x86_feature_detected!("avx512cd"),
                _ => false,
            };
            let v3 = avx2.iter().all(|f| has(f));
            let v4 = ["avx512f", "avx512vl", "avx512bw", "avx512dq", "avx512cd"];
            assert_eq!(Isa::Avx2.is_available(), v3);
            assert_eq!(Isa::Avx512.is_available(), v3 && v4.iter().all(|f| has(f)));
        }
    }

    #[test]
    fn ranges_and_splits_check_bounds() {
        let x = [1.0, 2.0, 3.0];
        let c = Column::Slice(&x);
        assert_eq!(c.range(1..3), Some(Column::Slice(&x[1..])));
        assert_eq!(c.range(2..4), None);
        assert_eq!(Column::Scalar(2.0).range(5..9), Some(Column::Scalar(2.0)));
        let (mut fx, mut fy) = ([0.0; 3], [0.0; 2]);
        assert!(Outputs::new(&mut fx, &mut fy).split_at(3).is_none());
        let (mut fx, mut fy) = ([0.0; 10], [0.0; 10]);
        let sizes: Vec<(usize, usize)> = Outputs::new(&mut fx, &mut fy)
            .chunks(4)
            .map(|(s, o)| (s, o.len()))
            .collect();
        assert_eq!(sizes, [(0, 4), (4, 4), (8, 2)]);
    }

    #[test]
    fn batch_types_are_send_and_sync() {
        fn send<T: Send>() {}
        fn sync<T: Sync>() {}
        send::<Outputs<'_>>();
        send::<Inputs<'_>>();
        sync::<Inputs<'_>>();
        send::<BatchSummary>();
        sync::<HsriNbs1>();
        sync::<crate::AnyModel>();
    }
}
