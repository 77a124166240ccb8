//! Slip paths, model comparisons, loss-of-adhesion points and contact-patch sampling:
//! the numbers behind the report's driver programs (Appendix IV) and its comparison
//! chapter (Figures 29-37).
//!
//! | report | here |
//! |---|---|
//! | NMDGT1, `ISW1 = 2`: subroutine PATH2, `sx` swept (`SX11`, `DSX`, `N`) at the fixed slip angles `ALF1` | [`SlipLine::sx`] + [`Grid`] + [`sweep`] |
//! | NMDGT1, `ISW1 = 1`: subroutine PATH1, `alpha` swept (`ALFA1`, `DALFA`, `M`) at the fixed `SX1` | [`SlipLine::alpha`] + [`Grid`] + [`sweep`] |
//! | NMDGT2, `ISW1 = 1`: all five models straight ahead (`alpha = 0`, Fx over `sx`; Figure 30) | [`SlipLine::straight_ahead`] + [`compare`] |
//! | NMDGT2, `ISW1 = 2`: all five models free rolling (`sx = 0`, Fy and Mz over `alpha`; Figures 32, 36) | [`SlipLine::free_rolling`] + [`compare`] |
//! | Fx-Fy interaction at fixed slip angles (Figures 33-34), Mz-Fx (Figure 37) | an `sx` path per slip angle, plotted as `(Fy, Fx)` or `(Fx, Mz)` |
//! | dashed lines through the loss-of-adhesion points (Figures 29, 31, 35) | [`Switch::points`]: [`Switch::Adhesion`] (`xi_a` reaches 0), [`Switch::CompleteAdhesion`] (the mode leaves complete adhesion), both by [`bisect`] |
//! | contact-patch pictures (Figures 8-12, 14, 21) | [`patch_grid`], [`patch_at`], [`patch_breaks`]; [`integrate_patch`] closes the loop to the forces |
//!
//! Every function is generic over [`TractionModel`] (also `dyn TractionModel` and
//! [`AnyModel`](crate::AnyModel)), writes into caller-given slices and never allocates.
//! A path's value `i` is [`Grid::value`], so a sweep equals the point-wise
//! [`TractionModel::evaluate`] at [`SlipPath::point`] bit for bit.

use core::cell::Cell;

use crate::batch::length_check;
use crate::contact::regions::RegionForces;
use crate::models::model::TractionModel;
use crate::num::quadrature::integrate;
use crate::types::error::{BatchError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::patch::PatchPoint;
use crate::types::traction::{Traction, TractionMode};

/// Evenly spaced values `start, start + step, ..., stop` (`count` of them), like the
/// report's input triples (`SX11`, `DSX`, `N`) or `numpy.linspace`.
///
/// Value `i` is `start + i step`, except that the last one is exactly `stop`, so a path
/// built with [`Grid::linspace`] that ends at wheel lock ends at `sx = 1` and not one
/// rounding error beyond it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    start: f64,
    step: f64,
    stop: f64,
    count: usize,
}

impl Grid {
    const fn from_parts(start: f64, step: f64, stop: f64, count: usize) -> Self {
        Self {
            start,
            step,
            stop,
            count,
        }
    }

    /// `count` values from `start` in steps of `step` (the report's form).
    #[must_use]
    pub fn stepped(start: f64, step: f64, count: usize) -> Self {
        match count {
            0 => Self::from_parts(start, step, start, 0),
            _ => Self::from_parts(start, step, start + step * (count - 1) as f64, count),
        }
    }

    /// `count` values from `start` to `stop`, both included (one value: `start`).
    #[must_use]
    pub fn linspace(start: f64, stop: f64, count: usize) -> Self {
        match count {
            0 | 1 => Self::from_parts(start, 0.0, start, count),
            _ => Self::from_parts(start, (stop - start) / (count - 1) as f64, stop, count),
        }
    }

    /// Number of values.
    #[must_use]
    pub const fn len(&self) -> usize {
        self.count
    }

    /// Whether the grid has no value.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// First value.
    #[must_use]
    pub const fn start(&self) -> f64 {
        self.start
    }

    /// Step between consecutive values.
    #[must_use]
    pub const fn step(&self) -> f64 {
        self.step
    }

    /// Last value (equal to `start` for fewer than two values).
    #[must_use]
    pub const fn stop(&self) -> f64 {
        self.stop
    }

    /// Value `i` (`i < len()`; beyond it the arithmetic continues).
    #[inline]
    #[must_use]
    pub fn value(&self, i: usize) -> f64 {
        if i + 1 == self.count {
            self.stop
        } else {
            self.start + self.step * i as f64
        }
    }
}

/// Which slip variable a path sweeps (NMDGT1's `ISW1`), with the other one held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swept {
    /// `sx` swept at the slip angle `alpha` \[rad\] (subroutine PATH2).
    Sx {
        /// The fixed slip angle \[rad\].
        alpha: f64,
    },
    /// The slip angle \[rad\] swept at the longitudinal slip `sx` (subroutine PATH1).
    Alpha {
        /// The fixed longitudinal slip [-].
        sx: f64,
    },
}

/// A line through the slip plane at a fixed load and speed: every operating point
/// with one slip variable free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipLine {
    /// The swept variable and the fixed value of the other one.
    pub swept: Swept,
    /// `Fz` \[force\].
    pub fz: f64,
    /// `V` [length/time].
    pub v: f64,
}

impl SlipLine {
    /// `sx` swept at slip angle `alpha` \[rad\].
    #[must_use]
    pub const fn sx(alpha: f64, fz: f64, v: f64) -> Self {
        Self {
            swept: Swept::Sx { alpha },
            fz,
            v,
        }
    }

    /// The slip angle \[rad\] swept at longitudinal slip `sx`.
    #[must_use]
    pub const fn alpha(sx: f64, fz: f64, v: f64) -> Self {
        Self {
            swept: Swept::Alpha { sx },
            fz,
            v,
        }
    }

    /// Straight ahead (`alpha = 0`, `sx` swept): NMDGT2 with `ISW1 = 1`, Figure 30.
    #[must_use]
    pub const fn straight_ahead(fz: f64, v: f64) -> Self {
        Self::sx(0.0, fz, v)
    }

    /// Free rolling (`sx = 0`, slip angle swept): NMDGT2 with `ISW1 = 2`, Figures 32, 36.
    #[must_use]
    pub const fn free_rolling(fz: f64, v: f64) -> Self {
        Self::alpha(0.0, fz, v)
    }

    /// The operating point where the swept variable is `x` (`sx` [-] or `alpha` \[rad\]).
    #[inline]
    #[must_use]
    pub const fn at(&self, x: f64) -> OperatingPoint {
        match self.swept {
            Swept::Sx { alpha } => OperatingPoint::new(x, alpha, self.fz, self.v),
            Swept::Alpha { sx } => OperatingPoint::new(sx, x, self.fz, self.v),
        }
    }

    /// This line sampled at `values` of the swept variable.
    #[must_use]
    pub const fn path(self, values: Grid) -> SlipPath {
        SlipPath { line: self, values }
    }
}

/// A slip path: a [`SlipLine`] sampled on a [`Grid`] of the swept variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipPath {
    /// The line.
    pub line: SlipLine,
    /// The values of the swept variable (`sx` [-] or `alpha` \[rad\]).
    pub values: Grid,
}

impl SlipPath {
    /// Number of points.
    #[must_use]
    pub const fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the path has no point.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Operating point `i`.
    #[inline]
    #[must_use]
    pub fn point(&self, i: usize) -> OperatingPoint {
        self.line.at(self.values.value(i))
    }
}

/// Evaluate `model` along `path` into `out` (`out.len() == path.len()`).
///
/// # Errors
/// [`BatchError::LengthMismatch`] (nothing written) when the lengths differ; else
/// the first point's error with its index (points before it are written).
pub fn sweep<M: TractionModel + ?Sized>(
    model: &M,
    path: &SlipPath,
    out: &mut [Traction],
) -> Result<(), BatchError> {
    length_check(path.len(), out.len())?;
    for (i, slot) in out.iter_mut().enumerate() {
        *slot = model
            .evaluate(&path.point(i))
            .map_err(|error| BatchError::Point { index: i, error })?;
    }
    Ok(())
}

/// The same path for several models (NMDGT2): `out` holds `models.len()` consecutive
/// blocks of `path.len()` results, block `k` for `models[k]`.
///
/// # Errors
/// [`BatchError::LengthMismatch`] when `out.len() != models.len() * path.len()`; else the
/// first error with its flat index into `out`.
pub fn compare<M: TractionModel>(
    models: &[M],
    path: &SlipPath,
    out: &mut [Traction],
) -> Result<(), BatchError> {
    let n = path.len();
    length_check(models.len().saturating_mul(n), out.len())?;
    if n == 0 {
        return Ok(());
    }
    for (k, (model, block)) in models.iter().zip(out.chunks_mut(n)).enumerate() {
        sweep(model, path, block).map_err(|e| e.offset(k * n))?;
    }
    Ok(())
}

/// Iteration cap of [`bisect`]: 2^-200 of any bracket is below every tolerance.
const MAX_BISECTIONS: u32 = 200;

/// Where a property of the traction switches along `line` between the values `lo` and
/// `hi` of the swept variable, by bisection.
///
/// `inside(t)` is the property (e.g. "an adhesion region exists"). When it has the same
/// value at both ends, the result is `None`. Otherwise the bracket is halved until it is
/// no wider than `tol` (absolute, in the swept variable; with `tol <= 0` until the ends
/// are adjacent floating-point numbers), at most 200 times, and the end with the same
/// property value as `lo` is returned. With several switches between `lo` and `hi`, one of them is found; use
/// [`Switch::points`] to scan a path first.
///
/// # Errors
/// The first evaluation error.
pub fn bisect<M, F>(
    model: &M,
    line: &SlipLine,
    lo: f64,
    hi: f64,
    tol: f64,
    inside: F,
) -> Result<Option<f64>, Error>
where
    M: TractionModel + ?Sized,
    F: Fn(&Traction) -> bool,
{
    let state = |x: f64| model.evaluate(&line.at(x)).map(|t| inside(&t));
    let at_lo = state(lo)?;
    if at_lo == state(hi)? {
        return Ok(None);
    }
    let (mut a, mut b) = (lo, hi);
    for _ in 0..MAX_BISECTIONS {
        if (b - a).abs() <= tol {
            break;
        }
        let mid = a + 0.5 * (b - a);
        if mid == a || mid == b {
            break;
        }
        if state(mid)? == at_lo {
            a = mid;
        } else {
            b = mid;
        }
    }
    Ok(Some(a))
}

/// Default bisection tolerance of [`Switch::points`] in the swept variable (`sx` [-] or
/// `alpha` \[rad\]): far below anything a plot or a table resolves.
pub const BOUNDARY_TOL: f64 = 1e-12;

/// Every switch of `inside` along `line` sampled at the `count` values `value(i)` (an
/// evenly spaced [`Grid`]'s [`value`](Grid::value), or any slice): the values are scanned in
/// order and each pair of neighbours with different property values is bisected
/// ([`bisect`] with tolerance `tol`); the switch values (on the side of the earlier
/// value) are written to `out` in order. Returns how many were written; the scan stops
/// when `out` is full. Switches closer together than the spacing of `values` may be
/// missed.
///
/// # Errors
/// The first evaluation error with the index of the value (or of the earlier value of
/// the bisected pair).
pub fn switches<M, F, V>(
    model: &M,
    line: &SlipLine,
    (count, value): (usize, V),
    tol: f64,
    inside: F,
    out: &mut [f64],
) -> Result<usize, BatchError>
where
    M: TractionModel + ?Sized,
    F: Fn(&Traction) -> bool,
    V: Fn(usize) -> f64,
{
    let mut found = 0;
    if count == 0 || out.is_empty() {
        return Ok(0);
    }
    let state = |i: usize| {
        model
            .evaluate(&line.at(value(i)))
            .map(|t| inside(&t))
            .map_err(|error| BatchError::Point { index: i, error })
    };
    let mut previous = state(0)?;
    for i in 1..count {
        if found == out.len() {
            break;
        }
        let now = state(i)?;
        if now != previous {
            let (lo, hi) = (value(i - 1), value(i));
            if let Some(x) =
                bisect(model, line, lo, hi, tol, &inside).map_err(|error| BatchError::Point {
                    index: i - 1,
                    error,
                })?
            {
                out[found] = x;
                found += 1;
            }
        }
        previous = now;
    }
    Ok(found)
}

/// The property a switch search looks for along a path (the report's dashed lines and
/// the limits of complete adhesion); [`Switch::points`] finds its switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Switch {
    /// An adhesion region exists (`xi_a / L > 0`). Its switches are the loss-of-adhesion
    /// points, where the adhesion region vanishes or reappears, the points the report's
    /// dashed lines connect in the Goodyear and Sakai plots (report p. 92). With uniform
    /// pressure (HSRI-NBS-I, II) this happens only at lock or 90 deg (Appendix III); with
    /// parabolic pressure at the bounds of eq. (III-14)-(III-17).
    Adhesion,
    /// The whole contact adheres ([`TractionMode::CompleteAdhesion`], `xi_a` reaches
    /// `L`). With parabolic pressure complete adhesion exists only without slip
    /// (statement 5), so the switch is at zero slip.
    CompleteAdhesion,
}

impl Switch {
    /// Whether `t` has the property.
    #[must_use]
    pub fn holds(self, t: &Traction) -> bool {
        match self {
            Switch::Adhesion => t.adhesion_limit > 0.0,
            Switch::CompleteAdhesion => t.mode == TractionMode::CompleteAdhesion,
        }
    }

    /// Where the property switches along `path` for `model`: [`switches`] of
    /// [`holds`](Self::holds) on the path's grid with [`BOUNDARY_TOL`] (see there for
    /// `out` and the result).
    ///
    /// # Errors
    /// As [`switches`].
    pub fn points<M: TractionModel + ?Sized>(
        self,
        model: &M,
        path: &SlipPath,
        out: &mut [f64],
    ) -> Result<usize, BatchError> {
        let inside = |t: &Traction| self.holds(t);
        let values = &path.values;
        switches(
            model,
            &path.line,
            (values.len(), |i| values.value(i)),
            BOUNDARY_TOL,
            inside,
            out,
        )
    }
}

/// The contact-patch fields of `model` at `op` on `out.len()` evenly spaced points
/// `xi = 0 .. L` (both ends included, the last exactly `L`; one point: the centre).
///
/// # Errors
/// As [`TractionModel::patch`].
pub fn patch_grid<M: TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
    out: &mut [PatchPoint],
) -> Result<(), Error> {
    let l = model.tire().contact_length();
    let grid = if out.len() == 1 {
        Grid::linspace(0.5 * l, 0.5 * l, 1)
    } else {
        Grid::linspace(0.0, l, out.len())
    };
    for (i, slot) in out.iter_mut().enumerate() {
        *slot = model.patch(op, grid.value(i))?;
    }
    Ok(())
}

/// The contact-patch fields of `model` at `op` at the given `xi` \[length\] (any order;
/// points outside `0..L` are [`PatchPoint::outside`]).
///
/// # Errors
/// [`BatchError::LengthMismatch`] when `xi.len() != out.len()`; else the first error with its
/// index.
pub fn patch_at<M: TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
    xi: &[f64],
    out: &mut [PatchPoint],
) -> Result<(), BatchError> {
    length_check(xi.len(), out.len())?;
    for (i, (&x, slot)) in xi.iter().zip(out.iter_mut()).enumerate() {
        *slot = model
            .patch(op, x)
            .map_err(|error| BatchError::Point { index: i, error })?;
    }
    Ok(())
}

/// The region limits of a [`Traction`] as positions along the contact \[length\]:
/// `[xi_a, xi_s]` (equal when the model has no transition region). Fields may have
/// kinks or jumps there (the Sakai displacement discontinuity, eq. 106-109), so plots
/// sample both sides and quadrature splits there.
#[must_use]
pub fn patch_breaks(traction: &Traction, contact_length: f64) -> [f64; 2] {
    [
        traction.adhesion_limit * contact_length,
        traction.transition_limit * contact_length,
    ]
}

/// Integrals of the model's own contact-patch fields at `op` (eq. 21, 22, 25):
/// `Fx = -int w qx dxi`, `Fy = -int w qy dxi` and the tread part of the moment,
/// `int moment_density dxi` ([`PatchPoint::moment_density`]), by adaptive quadrature
/// split at the region limits with absolute tolerance `tol` (scale it with `Fz`; the
/// moment uses `tol L`). The model's moment is this tread part plus
/// [`TractionModel::carcass_moment`] of the forces.
///
/// # Errors
/// The evaluation error at `op`, or the first error of the field.
pub fn integrate_patch<M: TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
    tol: f64,
) -> Result<RegionForces, Error> {
    let t = model.evaluate(op)?;
    let l = model.tire().contact_length();
    let breaks = patch_breaks(&t, l);
    // The quadrature takes infallible integrands: remember the first field error.
    let failure: Cell<Option<Error>> = Cell::new(None);
    let field = |xi: f64| match model.patch(op, xi) {
        Ok(p) => p,
        Err(e) => {
            if failure.get().is_none() {
                failure.set(Some(e));
            }
            PatchPoint::outside(xi)
        }
    };
    let forces = RegionForces {
        fx: -integrate(|x| field(x).qx, 0.0, l, &breaks, tol),
        fy: -integrate(|x| field(x).qy, 0.0, l, &breaks, tol),
        mz: integrate(|x| field(x).moment_density(l), 0.0, l, &breaks, tol * l),
    };
    match failure.get() {
        Some(e) => Err(e),
        None => Ok(forces),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::pressure::Pressure;
    use crate::models::{AnyModel, HsriNbs1, MODEL_NAMES};
    use crate::types::params::TireParams;

    fn models() -> impl Iterator<Item = AnyModel> {
        MODEL_NAMES
            .iter()
            .map(|n| AnyModel::from_name(n, TireParams::fr70_14()).expect("registered name builds"))
    }

    #[test]
    fn grids_hit_their_ends() {
        let g = Grid::linspace(-0.5, 1.0, 31);
        assert_eq!((g.len(), g.value(0), g.value(30)), (31, -0.5, 1.0));
        assert!((g.step() - 0.05).abs() < 1e-15);
        // An awkward step whose accumulated product would overshoot 1.
        let g = Grid::linspace(0.0, 1.0, 49);
        assert_eq!(g.value(48), 1.0);
        assert!((0..49).all(|i| g.value(i) <= 1.0));
        let s = Grid::stepped(0.0, 0.1, 11);
        assert!((s.stop() - 1.0).abs() < 1e-15 && s.value(3) == 0.1 * 3.0);
        assert_eq!(Grid::linspace(2.0, 5.0, 1).value(0), 2.0);
        assert!(Grid::stepped(1.0, 1.0, 0).is_empty());
    }

    #[test]
    fn sweeps_equal_pointwise_evaluation() {
        let (fz, v) = (1000.0, 25.0);
        let sx = Grid::linspace(-0.9, 1.0, 39);
        let alpha = Grid::linspace(-30f64.to_radians(), 30f64.to_radians(), 25);
        let mut out = [Traction::no_contact(false); 39];
        let mut out_a = [Traction::no_contact(false); 25];
        for m in models() {
            for deg in [-16.0, 0.0, 4.0, 8.0, 12.0, 16.0] {
                let path = SlipLine::sx(f64::to_radians(deg), fz, v).path(sx);
                sweep(&m, &path, &mut out).unwrap();
                for (i, t) in out.iter().enumerate() {
                    let op = OperatingPoint::new(sx.value(i), f64::to_radians(deg), fz, v);
                    assert_eq!(*t, m.evaluate(&op).unwrap(), "{} {op:?}", m.name());
                }
            }
            for s in [-0.3, 0.0, 0.1, 1.0] {
                let path = SlipLine::alpha(s, fz, v).path(alpha);
                sweep(&m, &path, &mut out_a).unwrap();
                for (i, t) in out_a.iter().enumerate() {
                    let op = OperatingPoint::new(s, alpha.value(i), fz, v);
                    assert_eq!(*t, m.evaluate(&op).unwrap(), "{} {op:?}", m.name());
                }
            }
        }
    }

    #[test]
    fn comparison_blocks_follow_the_models() {
        let all: [AnyModel; 0] = [];
        let path = SlipLine::straight_ahead(1000.0, 25.0).path(Grid::linspace(0.0, 1.0, 11));
        assert_eq!(compare(&all, &path, &mut []), Ok(()));
        let ms: [AnyModel; 2] = [models().next().unwrap(), models().last().unwrap()];
        let mut out = [Traction::no_contact(false); 22];
        compare(&ms, &path, &mut out).unwrap();
        for (k, m) in ms.iter().enumerate() {
            for i in 0..11 {
                assert_eq!(out[k * 11 + i], m.evaluate(&path.point(i)).unwrap());
            }
        }
        assert!(matches!(
            compare(&ms, &path, &mut out[..21]),
            Err(BatchError::LengthMismatch {
                inputs: 22,
                outputs: 21
            })
        ));
        let free = SlipLine::free_rolling(1000.0, 25.0).at(0.1);
        assert_eq!((free.sx, free.alpha), (0.0, 0.1));
    }

    #[test]
    fn errors_carry_the_index() {
        let m = HsriNbs1::new(TireParams::fr70_14());
        // sx runs past lock from index 5 on.
        let path = SlipLine::sx(0.0, 1000.0, 25.0).path(Grid::stepped(0.5, 0.1, 8));
        let mut out = [Traction::no_contact(false); 8];
        let r = sweep(&m, &path, &mut out);
        assert!(
            matches!(
                r,
                Err(BatchError::Point {
                    index: 6,
                    error: Error::OutOfDomain { .. }
                })
            ),
            "{r:?}"
        );
        assert_eq!(out[5], m.evaluate(&path.point(5)).unwrap());
        assert!(matches!(
            sweep(&m, &path, &mut out[..3]),
            Err(BatchError::LengthMismatch { .. })
        ));
    }

    /// HSRI-NBS-I: complete adhesion ends where `2 |S| = mu Fz` (eq. 45), i.e. straight
    /// ahead at `Cs sx/(1-sx) = mu Fz/2`, `sx = mu Fz/(2 Cs + mu Fz)`; the adhesion
    /// region vanishes only at lock.
    #[test]
    fn bisection_finds_the_uniform_pressure_limits() {
        let tire = TireParams::fr70_14();
        let m = HsriNbs1::new(tire);
        let path = SlipLine::straight_ahead(1000.0, 25.0).path(Grid::linspace(-0.5, 1.0, 31));
        let mut found = [0.0; 4];
        let n = Switch::CompleteAdhesion
            .points(&m, &path, &mut found)
            .unwrap();
        assert_eq!(n, 2, "{found:?}");
        // Driving side: the same balance with |sx|; mu depends on the sliding speed
        // V |sx|, so solve mu(sx) Fz (1-sx) = 2 Cs |sx| by a fixed-point iteration.
        let solve = |sign: f64| {
            let mut s = 0.0;
            for _ in 0..200 {
                let mu = 1.0 - 0.0035 * 25.0 * s;
                s = mu * 1000.0 / (2.0 * 16_000.0 + sign * mu * 1000.0);
            }
            s
        };
        let (driving, braking) = (-solve(-1.0), solve(1.0));
        assert!((found[0] - driving).abs() < 1e-10, "{found:?} {driving}");
        assert!((found[1] - braking).abs() < 1e-10, "{found:?} {braking}");
        let n = Switch::Adhesion.points(&m, &path, &mut found).unwrap();
        assert_eq!(n, 1);
        assert!(1.0 - found[0] <= 2.0 * BOUNDARY_TOL && found[0] < 1.0);
        // Nothing switches on a path without a switch; a full `out` stops the scan.
        let short = SlipLine::straight_ahead(1000.0, 25.0).path(Grid::linspace(0.0, 0.01, 5));
        assert_eq!(Switch::Adhesion.points(&m, &short, &mut found), Ok(0));
        assert_eq!(
            Switch::CompleteAdhesion.points(&m, &path, &mut found[..1]),
            Ok(1)
        );
        let line = SlipLine::straight_ahead(1000.0, 25.0);
        assert_eq!(
            bisect(&m, &line, 0.0, 0.01, 0.0, |t| t.fx < 0.0),
            Ok(Some(0.0))
        );
        assert_eq!(bisect(&m, &line, 0.1, 0.2, 0.0, |t| t.fx < 0.0), Ok(None));
    }

    /// Parabolic pressure: the adhesion region vanishes at `|S| = 3 mu0 Fz` (eq. 85),
    /// straight ahead at `sx = 3 mu0 Fz/(Cs + 3 mu0 Fz)` (eq. III-14) and on the driving
    /// side at `-3 mu0 Fz/(Cs - 3 mu0 Fz)`; free rolling at `tan(alpha) = 3 mu0 Fz/Calpha`
    /// (eq. III-17). Checked on every parabolic model registered.
    #[test]
    fn bisection_finds_the_parabolic_bounds() {
        let (fz, v) = (1000.0, 25.0);
        let mut n_models = 0;
        for m in models().filter(|m| {
            // A model with parabolic pressure: zero pressure at the contact entry.
            let p = m.patch(&OperatingPoint::new(0.1, 0.0, fz, v), 0.0).unwrap();
            p.pressure == 0.0
        }) {
            n_models += 1;
            let mut found = [0.0; 4];
            let path = SlipLine::straight_ahead(fz, v).path(Grid::linspace(-0.5, 1.0, 31));
            let n = Switch::Adhesion.points(&m, &path, &mut found).unwrap();
            assert_eq!(n, 2, "{}: {found:?}", m.name());
            assert!((found[0] + 3000.0 / 13_000.0).abs() < 1e-11, "{found:?}");
            assert!((found[1] - 3000.0 / 19_000.0).abs() < 1e-11, "{found:?}");
            let deg = Grid::linspace(0.0, 30f64.to_radians(), 16);
            let path = SlipLine::free_rolling(fz, v).path(deg);
            assert_eq!(Switch::Adhesion.points(&m, &path, &mut found), Ok(1));
            assert!((libm::tan(found[0]) - 0.375).abs() < 1e-11, "{found:?}");
        }
        assert!(n_models >= 1);
        assert_eq!(Pressure::Parabolic.shape(0.0), 0.0);
    }

    #[test]
    fn patch_sampling_and_breaks() {
        let op = OperatingPoint::new(0.2, 0.1, 1000.0, 25.0);
        for m in models() {
            let l = m.tire().contact_length();
            let mut pts = [PatchPoint::outside(0.0); 11];
            patch_grid(&m, &op, &mut pts).unwrap();
            assert_eq!((pts[0].xi, pts[10].xi), (0.0, l));
            for p in &pts {
                assert_eq!(*p, m.patch(&op, p.xi).unwrap());
            }
            let mut one = [PatchPoint::outside(0.0); 1];
            patch_grid(&m, &op, &mut one).unwrap();
            assert_eq!(one[0].xi, 0.5 * l);
            let xi = [-1.0, 0.3 * l, 2.0 * l];
            let mut at = [PatchPoint::outside(0.0); 3];
            patch_at(&m, &op, &xi, &mut at).unwrap();
            assert_eq!(at[0], PatchPoint::outside(-1.0));
            assert_eq!(at[1], m.patch(&op, 0.3 * l).unwrap());
            assert!(patch_at(&m, &op, &xi, &mut at[..2]).is_err());
            let bad = [0.0, f64::NAN];
            assert!(matches!(
                patch_at(&m, &op, &bad, &mut at[..2]),
                Err(BatchError::Point { index: 1, .. })
            ));
            let t = m.evaluate(&op).unwrap();
            let [xa, xs] = patch_breaks(&t, l);
            assert!(0.0 <= xa && xa <= xs && xs <= l, "{}", m.name());
        }
    }

    #[test]
    fn integrals_of_no_contact_vanish() {
        for m in models() {
            let f = integrate_patch(&m, &OperatingPoint::new(0.3, 0.2, 0.0, 25.0), 1e-10);
            assert_eq!(f, Ok(RegionForces::default()));
            let bad = OperatingPoint::new(1.5, 0.0, 1000.0, 25.0);
            assert!(integrate_patch(&m, &bad, 1e-10).is_err());
        }
    }
}
