//! Bounded, weighted, multi-start least squares of one model on one data set.
//!
//! Residual of point `i`, channel `c`: `sqrt(w_i) (model_c(op_i) - measured_c,i) / scale_c`
//! with `scale_c` the channel's measured range (max - min) or a given scale, so channels
//! of different magnitude (forces, moment) count alike and the cost is unit-free.
//!
//! Bounds by transformation: each free parameter is `p = bound.at(t)` with
//! `t = 1 / (1 + exp(-u))` and the optimiser works on the unconstrained `u`
//! (logarithmic inside the box for positive parameters, linear for `As`, which may be 0).
//!
//! Global stage and multi-start: the box is sampled by a Halton sequence in `t`; the
//! best samples, the procedural start (slopes at the origin, peak friction) and the
//! given start are each refined by Levenberg-Marquardt (the `levenberg-marquardt`
//! crate, MINPACK's algorithm on nalgebra), in parallel on rayon's pool; the best
//! refined point is the result (the same for any number of threads).
//! Identifiability first: parameters with no influence on the fitted data, or only in a
//! combination with others, are fixed at their start value and reported.

use std::cell::{Cell, RefCell};
use std::sync::Arc;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use rayon::prelude::*;
use tiretrac_core::{TireParams, TractionModel};

use crate::data::{Channel, Dataset};
use crate::error::FitError;
use crate::jacobian::{Evaluation, ExactDerivatives, JacobianSource};
use crate::param::{with_values, Bound, Param};
use crate::procedures::{braking_stiffness, cornering_stiffness, LinearPartOptions};

/// How to fit.
#[derive(Debug, Clone)]
pub struct FitOptions {
    /// The model: registry name (see `tiretrac_core::MODEL_NAMES`), report name or alias.
    pub model: String,
    /// Channels to fit (default `fx`, `fy`).
    pub channels: Vec<Channel>,
    /// Start values and the values of every parameter not fitted.
    pub initial: TireParams,
    /// Parameters held at their value in [`initial`](Self::initial) (given by the user;
    /// reported as `fixed`).
    pub fixed: Vec<Param>,
    /// Parameters to fit; `None`: every parameter not in [`fixed`](Self::fixed).
    pub free: Option<Vec<Param>>,
    /// Bounds replacing the defaults of [`default_bound`].
    pub bounds: Vec<(Param, Bound)>,
    /// Residual scale per channel replacing the measured range.
    pub scales: Vec<(Channel, f64)>,
    /// Start `Cs`, `Calpha`, `mu0`, `mu_x`, `mu_y` (when free) from the data: the report's
    /// slopes at the origin and the peak force over the load (default `true`).
    pub start_from_data: bool,
    /// Samples of the global stage (default `None`: `32` per free parameter, at least 64).
    pub global_samples: Option<usize>,
    /// Levenberg-Marquardt runs from the best samples (default 6), besides the
    /// procedural and the given start.
    pub starts: usize,
    /// Residual evaluations allowed per run, per free parameter (default 200). A run
    /// stops earlier when its best cost fell by less than `1e-3` (relative) over its
    /// last `10 (n + 1)` evaluations (stalled), and a run
    /// from a sample of the global stage is given up earlier, after `10 (n + 1)`
    /// evaluations for `n` free parameters, when its cost is still above twice the best
    /// cost of the runs from the start values ([`FitResult::runs_abandoned`]); the start
    /// runs go on to convergence or this limit.
    pub patience: usize,
    /// Detect and fix parameters without influence (default `true`).
    pub identifiability: bool,
    /// Jacobian source (default [`ExactDerivatives`]).
    pub jacobian: Arc<dyn JacobianSource>,
    /// Called as `(what, done, total)` when an optimiser run (or a held-out fold of
    /// [`cross_validate`](crate::cross_validate)) finishes (default `None`).
    pub progress: Option<Progress>,
}

/// The function of a [`Progress`]: `(what, done, total)`.
pub type ProgressFn = dyn Fn(&str, usize, usize) + Send + Sync;

/// A progress callback, shared between threads.
#[derive(Clone)]
pub struct Progress(pub Arc<ProgressFn>);

impl core::fmt::Debug for Progress {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("Progress(..)")
    }
}

impl FitOptions {
    /// Defaults for `model` starting from `initial`.
    #[must_use]
    pub fn new(model: &str, initial: TireParams) -> Self {
        Self {
            model: model.to_string(),
            channels: vec![Channel::Fx, Channel::Fy],
            initial,
            fixed: Vec::new(),
            free: None,
            bounds: Vec::new(),
            scales: Vec::new(),
            start_from_data: true,
            global_samples: None,
            starts: 6,
            patience: 200,
            identifiability: true,
            jacobian: Arc::new(ExactDerivatives),
            progress: None,
        }
    }
}

/// A parameter fixed because the data do not determine it.
#[derive(Debug, Clone, PartialEq)]
pub struct Uninfluential {
    /// The parameter.
    pub param: Param,
    /// The value it was held at (its value in [`FitOptions::initial`]).
    pub value: f64,
    /// Why, e.g. `"no influence on fx, fy"` or `"only in combination with carcass_stiffness_x"`.
    pub reason: String,
}

/// A fitted parameter that ended at a bound of its box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtBound {
    /// The parameter.
    pub param: Param,
    /// Its value.
    pub value: f64,
    /// `true` at the upper bound, `false` at the lower.
    pub upper: bool,
    /// Change of chi-square, `2 (cost(t) - cost) / s^2` with `s^2 = 2 cost / dof`,
    /// when the parameter alone is moved from the bound a quarter of the way into its
    /// box (`t = 0.25` or `0.75`: a factor `100^(1/4) = 3.2` for the default stiffness
    /// boxes; the others held): how much the data notice the parameter. Infinite when
    /// the cost there is not finite.
    pub chi2_inward: f64,
    /// Whether the data do not determine the parameter: moving it a quarter of the way
    /// into its box changes chi-square by less than 1 (its one-sigma range reaches that
    /// far) or, for data the model fits exactly, the cost by less than `1e-9` of the
    /// residual count. Its value is then the bound, not a measurement.
    pub undetermined: bool,
}

/// Fit quality of one channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelFit {
    /// The channel.
    pub channel: Channel,
    /// Root mean square error (weighted by the row weights) \[channel unit\].
    pub rmse: f64,
    /// `rmse / range` (`None` when the measured channel is constant).
    pub nrmse: Option<f64>,
    /// Measured range `max - min`.
    pub range: f64,
    /// Residual scale used (the range unless given).
    pub scale: f64,
}

/// The result of a fit.
#[derive(Debug, Clone)]
pub struct FitResult {
    /// Registry name of the model.
    pub model: &'static str,
    /// Every parameter: fitted, fixed or held.
    pub params: TireParams,
    /// Fitted parameters.
    pub free: Vec<Param>,
    /// Parameters fixed by the user.
    pub fixed: Vec<Param>,
    /// Parameters fixed because the data do not determine them.
    pub uninfluential: Vec<Uninfluential>,
    /// Fitted parameters at a bound (no standard error is given for them).
    pub at_bound: Vec<AtBound>,
    /// Bound of each free parameter.
    pub bounds: Vec<Bound>,
    /// Standard error of each free parameter (`None` at a bound or when the
    /// information matrix is singular).
    pub stderr: Vec<Option<f64>>,
    /// Correlation matrix of the free parameters (`None` entries as for `stderr`).
    pub correlation: Vec<Vec<Option<f64>>>,
    /// Fit quality per fitted channel.
    pub channels: Vec<ChannelFit>,
    /// Final cost `0.5 * sum r^2` of the scaled residuals.
    pub cost: f64,
    /// Number of residuals.
    pub residuals: usize,
    /// Levenberg-Marquardt iterations (Jacobian evaluations) of the best run.
    pub iterations: usize,
    /// Residual evaluations of the best run.
    pub evaluations: usize,
    /// Whether the best run met a convergence criterion: the optimiser's own (`ftol`,
    /// `xtol`, `gtol`) or the stall criterion (the best cost fell by less than `1e-3`,
    /// relative, over the last `10 (n + 1)` residual evaluations).
    pub converged: bool,
    /// Why the best run stopped.
    pub termination: String,
    /// Runs of the optimiser.
    pub runs: usize,
    /// Runs that ended within 1e-6 (relative) of the best cost.
    pub runs_at_best: usize,
    /// Runs from global samples given up while still above twice the best cost of the
    /// start runs (see [`FitOptions::patience`]).
    pub runs_abandoned: usize,
    /// The Jacobian source used.
    pub jacobian: &'static str,
}

impl FitResult {
    /// `sqrt(mean nRMSE^2)` over the fitted channels: the ranking score of
    /// [`compare`](crate::compare()).
    #[must_use]
    pub fn score(&self) -> f64 {
        let v: Vec<f64> = self.channels.iter().filter_map(|c| c.nrmse).collect();
        if v.is_empty() {
            return f64::INFINITY;
        }
        (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
    }
}

/// Default box of `param` given its start `value` and the data: stiffnesses and `L`
/// within a factor 10 (`Kx`, `Ky`: 100) of the start, friction coefficients in
/// `0.05..3`, `As` in `0..1/Vs_max` (friction stays positive at every sliding speed of the
/// data; `Vs_max` the largest sliding speed).
#[must_use]
pub fn default_bound(param: Param, value: f64, max_sliding_speed: f64) -> Bound {
    let rel = |lo: f64, hi: f64| {
        let v = if value.is_finite() && value > 0.0 {
            value
        } else {
            1.0
        };
        Bound {
            lower: v * lo,
            upper: v * hi,
        }
    };
    match param {
        Param::ContactLength | Param::BrakingStiffness | Param::CorneringStiffness => {
            rel(0.1, 10.0)
        }
        Param::CarcassStiffnessX | Param::CarcassStiffnessY => rel(0.01, 100.0),
        Param::StaticFriction | Param::SlidingFrictionX | Param::SlidingFrictionY => Bound {
            lower: 0.05,
            upper: 3.0,
        },
        Param::SpeedSensitivity => Bound {
            lower: 0.0,
            upper: if max_sliding_speed > 0.0 {
                1.0 / max_sliding_speed
            } else {
                1.0
            },
        },
        // `Param` is non-exhaustive: a parameter the core adds later gets a decade
        // either side of its value until it has a bound of its own.
        _ => rel(0.1, 10.0),
    }
}

pub(crate) fn logistic(u: f64) -> f64 {
    1.0 / (1.0 + (-u).exp())
}

pub(crate) fn logit(t: f64) -> f64 {
    let t = t.clamp(1e-9, 1.0 - 1e-9);
    (t / (1.0 - t)).ln()
}

/// The fit problem with everything resolved: free parameters, bounds, scales.
#[derive(Debug)]
struct Problem<'a> {
    eval: Evaluation<'a>,
    base: TireParams,
    free: Vec<Param>,
    bounds: Vec<Bound>,
    measured: Vec<f64>,
    /// `sqrt(w_i) / scale_c` per residual.
    factor: Vec<f64>,
    jacobian: &'a dyn JacobianSource,
}

impl Problem<'_> {
    fn values(&self, t: &[f64]) -> Vec<f64> {
        self.bounds.iter().zip(t).map(|(b, t)| b.at(*t)).collect()
    }

    fn tire(&self, t: &[f64]) -> Result<TireParams, FitError> {
        with_values(&self.base, &self.free, &self.values(t))
    }

    fn magnitudes(&self, tire: &TireParams) -> Vec<f64> {
        self.free
            .iter()
            .zip(&self.bounds)
            .map(|(p, b)| {
                let v = p.get(tire.data()).abs();
                if v > 0.0 {
                    v
                } else {
                    b.upper - b.lower
                }
            })
            .collect()
    }

    /// Scaled residuals at tire `tire`.
    fn residuals_of(&self, tire: TireParams) -> Result<Vec<f64>, FitError> {
        let mut out = vec![0.0; self.eval.len()];
        self.eval.outputs(tire, &mut out)?;
        for (r, (m, f)) in out.iter_mut().zip(self.measured.iter().zip(&self.factor)) {
            *r = (*r - m) * f;
        }
        Ok(out)
    }

    fn cost(&self, t: &[f64]) -> f64 {
        match self.tire(t).and_then(|tire| self.residuals_of(tire)) {
            Ok(r) => 0.5 * r.iter().map(|x| x * x).sum::<f64>(),
            Err(_) => f64::INFINITY,
        }
    }

    /// Jacobian of the scaled residuals with respect to the physical free parameters.
    fn jacobian_p(&self, tire: &TireParams) -> Result<DMatrix<f64>, FitError> {
        let n = self.free.len();
        let m = self.eval.len();
        let mut jac = vec![0.0; m * n];
        self.jacobian.jacobian(
            &self.eval,
            tire,
            &self.free,
            &self.magnitudes(tire),
            &mut jac,
        )?;
        let mut j = DMatrix::from_row_slice(m, n, &jac);
        for (r, f) in self.factor.iter().enumerate() {
            for c in 0..n {
                j[(r, c)] *= f;
            }
        }
        Ok(j)
    }
}

/// The Levenberg-Marquardt view of a [`Problem`]: parameters `u` (unbounded).
struct Lm<'p, 'a> {
    problem: &'p Problem<'a>,
    u: DVector<f64>,
    jacobians: Cell<usize>,
    /// Residual evaluations so far.
    evaluations: Cell<usize>,
    /// Stop the run (residuals `None`) once it has made more than `.0` residual
    /// evaluations and its cost is still above `.1` (see [`Abandon`]).
    abandon: Option<Abandon>,
    /// Whether the run was stopped so.
    abandoned: Cell<bool>,
    /// Residual evaluations over which a run must improve its best cost by the
    /// relative [`STALL_REDUCTION`] to go on (`10 (n + 1)` for `n` parameters).
    stall_window: usize,
    /// Best cost after each residual evaluation so far.
    best_costs: RefCell<Vec<f64>>,
    /// The parameters of the best cost so far.
    best_u: RefCell<Option<DVector<f64>>>,
    /// Whether the run stopped because it stalled.
    stalled: Cell<bool>,
}

/// Relative reduction of the best cost that a run must reach within its stall window
/// (`10 (n + 1)` residual evaluations) to go on. A run that converges meets the
/// optimiser's own tolerances well before; one that creeps along a flat valley or
/// towards a bound (where the logistic transform flattens the cost) would otherwise run
/// to the evaluation limit, `patience (n + 1)` evaluations: on a moment-only fit such
/// runs took most of the fitting time, for a cost change below this fraction.
const STALL_REDUCTION: f64 = 1e-3;

/// `ftol` and `xtol` of the Levenberg-Marquardt runs: MINPACK's `lmder1` default,
/// `sqrt(f64::EPSILON)`.
const MINPACK_TOL: f64 = 1.490_116_119_384_765_6e-8;

/// When a run from a sample of the global stage is given up: after `after` residual
/// evaluations with its cost still above `cost`. A Levenberg-Marquardt run that is
/// still above twice the best cost of the start runs after `10 (n + 1)` evaluations
/// (at least ten Jacobians) is crawling along a flat valley towards the evaluation
/// limit; on a moment-only fit such runs were 85 % of the fitting time.
#[derive(Debug, Clone, Copy)]
struct Abandon {
    after: usize,
    cost: f64,
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Lm<'_, '_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, u: &DVector<f64>) {
        self.u.copy_from(u);
    }

    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let t: Vec<f64> = self.u.iter().map(|u| logistic(*u)).collect();
        let tire = self.problem.tire(&t).ok()?;
        let r = self.problem.residuals_of(tire).ok()?;
        let k = self.evaluations.get() + 1;
        self.evaluations.set(k);
        let cost = 0.5 * r.iter().map(|x| x * x).sum::<f64>();
        {
            let mut best = self.best_costs.borrow_mut();
            let previous = best.last().copied().unwrap_or(f64::INFINITY);
            if cost < previous {
                *self.best_u.borrow_mut() = Some(self.u.clone());
            }
            best.push(cost.min(previous));
            let w = self.stall_window;
            if k > 2 * w {
                let now = best[k - 1];
                let before = best[k - 1 - w];
                if before - now <= STALL_REDUCTION * now {
                    self.stalled.set(true);
                    return None;
                }
            }
        }
        if let Some(a) = self.abandon {
            if k > a.after && cost > a.cost {
                self.abandoned.set(true);
                return None;
            }
        }
        Some(DVector::from_vec(r))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobians.set(self.jacobians.get() + 1);
        let t: Vec<f64> = self.u.iter().map(|u| logistic(*u)).collect();
        let tire = self.problem.tire(&t).ok()?;
        let mut j = self.problem.jacobian_p(&tire).ok()?;
        for (c, (b, t)) in self.problem.bounds.iter().zip(&t).enumerate() {
            let d = b.slope(*t) * t * (1.0 - t);
            for r in 0..j.nrows() {
                j[(r, c)] *= d;
            }
        }
        Some(j)
    }
}

/// The `k`-th point of the Halton sequence in `dim` dimensions (primes 2, 3, 5, ...).
fn halton(k: usize, dim: usize) -> Vec<f64> {
    const PRIMES: [usize; 9] = [2, 3, 5, 7, 11, 13, 17, 19, 23];
    (0..dim)
        .map(|d| {
            let b = PRIMES[d % PRIMES.len()];
            let (mut f, mut r, mut i) = (1.0, 0.0, k + 1);
            while i > 0 {
                f /= b as f64;
                r += f * (i % b) as f64;
                i /= b;
            }
            r
        })
        .collect()
}

fn termination_text(t: &TerminationReason) -> String {
    match t {
        TerminationReason::User(why) => format!("model evaluation failed ({why})"),
        TerminationReason::Numerical(why) => format!("non-finite value ({why})"),
        TerminationReason::ResidualsZero => "residuals are zero".to_string(),
        TerminationReason::Orthogonal => "gradient criterion (gtol)".to_string(),
        TerminationReason::Converged { ftol, xtol } => match (ftol, xtol) {
            (true, true) => "relative reduction of cost and step (ftol, xtol)".to_string(),
            (true, false) => "relative reduction of the cost (ftol)".to_string(),
            _ => "relative step size (xtol)".to_string(),
        },
        TerminationReason::NoImprovementPossible(why) => {
            format!("no further improvement possible ({why})")
        }
        TerminationReason::LostPatience => "evaluation limit reached".to_string(),
        TerminationReason::NoParameters => "no parameters".to_string(),
        TerminationReason::NoResiduals => "no residuals".to_string(),
        TerminationReason::WrongDimensions(why) => format!("wrong dimensions ({why})"),
    }
}

/// Largest sliding speed of the data, `V cos(alpha) hypot(sx, tan alpha)`.
fn max_sliding_speed(data: &Dataset) -> f64 {
    data.ops()
        .iter()
        .fold(0.0f64, |m, op| m.max(op.sliding_speed()))
}

/// Start values from the data: the report's slopes at the origin for `Cs`, `Calpha`
/// (per load cluster, the median over the clusters: the traction stiffnesses grow with
/// the load, and a line through several loads at once is not a slope at the origin);
/// the peak `hypot(Fx, Fy) / Fz` for the friction coefficients.
fn data_start(data: &Dataset, free: &[Param], tire: &TireParams) -> TireParams {
    let mut d = *tire.data();
    let opts = LinearPartOptions::default();
    let (ids, _) = data.load_clusters(0.05);
    let parts = data.split(&ids).unwrap_or_default();
    let median = |mut v: Vec<f64>| -> Option<f64> {
        v.retain(|x| x.is_finite() && *x > 0.0);
        v.sort_by(f64::total_cmp);
        (!v.is_empty()).then(|| v[v.len() / 2])
    };
    if free.contains(&Param::BrakingStiffness) {
        let slopes = parts
            .iter()
            .filter_map(|(_, p)| braking_stiffness(p, 0.5f64.to_radians(), &opts).ok())
            .map(|s| s.stiffness)
            .collect();
        if let Some(v) = median(slopes) {
            d.braking_stiffness = v;
        }
    }
    if free.contains(&Param::CorneringStiffness) {
        let slopes = parts
            .iter()
            .filter_map(|(_, p)| cornering_stiffness(p, 0.005, &opts).ok())
            .map(|s| s.stiffness)
            .collect();
        if let Some(v) = median(slopes) {
            d.cornering_stiffness = v;
        }
    }
    let fx = data.channel(Channel::Fx);
    let fy = data.channel(Channel::Fy);
    let mut peak = 0.0f64;
    for (i, op) in data.ops().iter().enumerate() {
        let x = fx.map_or(0.0, |c| c[i]);
        let y = fy.map_or(0.0, |c| c[i]);
        peak = peak.max(x.hypot(y) / op.fz);
    }
    if peak > 0.05 && peak < 3.0 {
        for p in [
            Param::StaticFriction,
            Param::SlidingFrictionX,
            Param::SlidingFrictionY,
        ] {
            if free.contains(&p) {
                p.set(&mut d, peak);
            }
        }
    }
    TireParams::new(d).unwrap_or(*tire)
}

/// Identifiability: free parameters whose scaled Jacobian column vanishes at every test
/// point (no influence), then, while the column-normalised Jacobian is numerically
/// rank-deficient (singular value ratio below `1e-7`) at *every* test point, the
/// parameter carrying the largest share of the null direction (only a combination of it
/// and others matters, e.g. `1/Kx - 1/Ky`). Each point is judged alone: the null
/// direction of a combination moves with the parameter values, so stacking the points
/// would hide it.
fn identifiability(
    problem: &Problem<'_>,
    points: &[TireParams],
    channels: &[Channel],
) -> Result<Vec<(usize, String)>, FitError> {
    let n = problem.free.len();
    let mut blocks = Vec::new();
    for tire in points {
        let mut j = problem.jacobian_p(tire)?;
        let mags = problem.magnitudes(tire);
        for c in 0..n {
            for r in 0..j.nrows() {
                j[(r, c)] *= mags[c];
            }
        }
        blocks.push(j);
    }
    let norms: Vec<Vec<f64>> = blocks
        .iter()
        .map(|b| (0..n).map(|c| b.column(c).norm()).collect())
        .collect();
    let total: Vec<f64> = (0..n)
        .map(|c| norms.iter().map(|p| p[c] * p[c]).sum::<f64>().sqrt())
        .collect();
    let max = total.iter().fold(0.0f64, |m, v| m.max(*v));
    let names = channels
        .iter()
        .map(|c| c.name())
        .collect::<Vec<_>>()
        .join(", ");
    let mut out = Vec::new();
    let mut keep: Vec<usize> = Vec::new();
    for (c, norm) in total.iter().enumerate() {
        if norm.is_nan() || *norm <= 1e-9 * max || max == 0.0 {
            out.push((
                c,
                format!("no influence on {names} at these operating points"),
            ));
        } else {
            keep.push(c);
        }
    }
    while keep.len() >= 2 {
        // The least deficient point decides: (ratio, null vector).
        let mut worst: Option<(f64, Vec<f64>)> = None;
        for (b, nb) in blocks.iter().zip(&norms) {
            let mut sub = DMatrix::zeros(b.nrows(), keep.len());
            for (k, &c) in keep.iter().enumerate() {
                if nb[c] > 0.0 {
                    sub.set_column(k, &(b.column(c) / nb[c]));
                }
            }
            let svd = sub.svd(false, true);
            let Some(vt) = svd.v_t else { continue };
            let sv = &svd.singular_values;
            let (imin, smin) = sv
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |(i, s), (k, v)| if *v < s { (k, *v) } else { (i, s) },
                );
            let smax = sv.iter().fold(0.0f64, |m, v| m.max(*v));
            let ratio = if smax > 0.0 { smin / smax } else { 0.0 };
            if worst.as_ref().is_none_or(|(r, _)| ratio > *r) {
                worst = Some((ratio, vt.row(imin).iter().copied().collect()));
            }
        }
        let Some((ratio, v)) = worst else { break };
        if ratio > 1e-7 {
            break;
        }
        // The largest share of the null direction; on a tie the later parameter.
        let mut pick = 0;
        for k in 0..keep.len() {
            if v[k].abs() >= v[pick].abs() - 1e-9 {
                pick = k;
            }
        }
        let partners: Vec<&str> = (0..keep.len())
            .filter(|&k| k != pick && v[k].abs() > 0.05)
            .map(|k| problem.free[keep[k]].name())
            .collect();
        let reason = if partners.is_empty() {
            format!("no influence on {names} at these operating points")
        } else {
            format!(
                "{names} depend on it only in combination with {} (not separately identifiable)",
                partners.join(", ")
            )
        };
        out.push((keep[pick], reason));
        keep.remove(pick);
    }
    out.sort_by_key(|(c, _)| *c);
    Ok(out)
}

/// Fit `options.model` to `data`.
///
/// # Errors
/// [`FitError::UnknownModel`], [`FitError::MissingChannel`] (a fitted channel without
/// data), [`FitError::ChannelNotDefined`] (`Mz` of HSRI-NBS-I), [`FitError::ZeroRange`],
/// [`FitError::TooLittleData`] (fewer residuals than free parameters + 1),
/// [`FitError::InvalidBound`], [`FitError::OutsideBound`], [`FitError::NothingToFit`],
/// [`FitError::NoValidStart`].
pub fn fit(data: &Dataset, options: &FitOptions) -> Result<FitResult, FitError> {
    let model_name = resolve(&options.model)?;
    let probe = AnyModelProbe::new(model_name, options.initial)?;
    if options.channels.is_empty() {
        return Err(FitError::InvalidOption("no channel to fit".to_string()));
    }
    let mut channels = options.channels.clone();
    channels.sort();
    channels.dedup();
    for c in &channels {
        if *c == Channel::Mz && !probe.has_moment {
            return Err(FitError::ChannelNotDefined {
                model: model_name,
                channel: "mz",
            });
        }
        if data.channel(*c).is_none() {
            return Err(FitError::MissingChannel(c.name()));
        }
    }
    // Free parameters.
    let mut fixed = options.fixed.clone();
    fixed.sort();
    fixed.dedup();
    let mut free: Vec<Param> = match &options.free {
        Some(f) => f.iter().copied().filter(|p| !fixed.contains(p)).collect(),
        None => Param::ALL
            .iter()
            .copied()
            .filter(|p| !fixed.contains(p))
            .collect(),
    };
    free.sort();
    free.dedup();
    if free.is_empty() {
        return Err(FitError::NothingToFit);
    }
    if data.len() * channels.len() <= free.len() {
        return Err(FitError::TooLittleData {
            what: format!("fitting {} parameters", free.len()),
            have: data.len() * channels.len(),
            need: free.len() + 1,
        });
    }
    // Residual layout and scales.
    let nc = channels.len();
    let mut measured = vec![0.0; data.len() * nc];
    let mut factor = vec![0.0; data.len() * nc];
    let mut ranges = Vec::new();
    let mut scales = Vec::new();
    for (k, c) in channels.iter().enumerate() {
        let col = data.channel(*c).ok_or(FitError::MissingChannel(c.name()))?;
        let (lo, hi) = col
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        let range = if col.is_empty() { 0.0 } else { hi - lo };
        let scale = match options.scales.iter().find(|(ch, _)| ch == c) {
            Some((_, s)) if s.is_finite() && *s > 0.0 => *s,
            Some((_, s)) => {
                return Err(FitError::InvalidOption(format!(
                    "scale of {} must be finite and positive, not {s}",
                    c.name()
                )))
            }
            None if range > 0.0 => range,
            None if col.is_empty() => 1.0,
            None => return Err(FitError::ZeroRange(c.name())),
        };
        ranges.push(range);
        scales.push(scale);
        for (i, v) in col.iter().enumerate() {
            measured[i * nc + k] = *v;
            factor[i * nc + k] = data.weights()[i].sqrt() / scale;
        }
    }
    for p in &free {
        if !p.get(options.initial.data()).is_finite() {
            return Err(FitError::InvalidOption(format!(
                "{} is free but its start value is infinite (give a finite start or fix it)",
                p.name()
            )));
        }
    }
    let start = if options.start_from_data {
        data_start(data, &free, &options.initial)
    } else {
        options.initial
    };
    let vs = max_sliding_speed(data);
    let mut bounds = Vec::new();
    for p in &free {
        let b = match options.bounds.iter().find(|(q, _)| q == p) {
            Some((_, b)) => Bound::new(*p, b.lower, b.upper)?,
            None => default_bound(*p, p.get(start.data()), vs),
        };
        bounds.push(b);
    }
    // Clamp the start into the box (a given start outside a given bound is an error).
    let mut start_data = *start.data();
    for (p, b) in free.iter().zip(&bounds) {
        let v = p.get(&start_data);
        if v < b.lower || v > b.upper {
            if options.bounds.iter().any(|(q, _)| q == p) && p.get(options.initial.data()) == v {
                return Err(FitError::OutsideBound {
                    param: p.name(),
                    value: v,
                });
            }
            p.set(&mut start_data, v.clamp(b.lower, b.upper));
        }
    }
    let start = TireParams::new(start_data)?;
    let residual_count = data.len() * nc;
    let eval = Evaluation {
        model: model_name,
        ops: data.ops(),
        channels: &channels,
    };
    let jacobian = options.jacobian.as_ref();
    let mut problem = Problem {
        eval,
        base: start,
        free: free.clone(),
        bounds: bounds.clone(),
        measured,
        factor,
        jacobian,
    };
    // Global stage: Halton samples of the box.
    let samples = options.global_samples.unwrap_or((32 * free.len()).max(64));
    let mut sampled: Vec<(f64, Vec<f64>)> = (0..samples)
        .map(|k| {
            let t: Vec<f64> = halton(k, free.len())
                .iter()
                .map(|h| 0.02 + 0.96 * h)
                .collect();
            (problem.cost(&t), t)
        })
        .filter(|(c, _)| c.is_finite())
        .collect();
    sampled.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Identifiability at the start and the best samples.
    let mut uninfluential = Vec::new();
    if options.identifiability {
        let mut points = vec![start];
        for (_, t) in sampled.iter().take(2) {
            if let Ok(tire) = problem.tire(t) {
                points.push(tire);
            }
        }
        let dropped = identifiability(&problem, &points, &channels)?;
        if !dropped.is_empty() {
            let drop_idx: Vec<usize> = dropped.iter().map(|(c, _)| *c).collect();
            // Held at the given start value (not at a data-derived start, which the
            // data did not confirm).
            let mut held = *start.data();
            for (c, reason) in dropped {
                let p = free[c];
                let value = p.get(options.initial.data());
                p.set(&mut held, value);
                uninfluential.push(Uninfluential {
                    param: p,
                    value,
                    reason,
                });
            }
            problem.base = TireParams::new(held)?;
            let keep: Vec<usize> = (0..free.len()).filter(|c| !drop_idx.contains(c)).collect();
            free = keep.iter().map(|&c| free[c]).collect();
            bounds = keep.iter().map(|&c| bounds[c]).collect();
            problem.free = free.clone();
            problem.bounds = bounds.clone();
            sampled = sampled
                .into_iter()
                .map(|(_, t)| {
                    let t: Vec<f64> = keep.iter().map(|&c| t[c]).collect();
                    (problem.cost(&t), t)
                })
                .collect();
            sampled.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
    }
    if free.is_empty() {
        return Err(FitError::NothingToFit);
    }
    if residual_count <= free.len() {
        return Err(FitError::TooLittleData {
            what: format!("fitting {} parameters", free.len()),
            have: residual_count,
            need: free.len() + 1,
        });
    }
    // Start points: the start (procedural/given), the given initial, the best distinct samples.
    let unit = |tire: &TireParams| -> Vec<f64> {
        free.iter()
            .zip(&bounds)
            .map(|(p, b)| b.unit(p.get(tire.data())))
            .collect()
    };
    let mut starts: Vec<Vec<f64>> = vec![unit(&start)];
    let given = unit(&options.initial);
    if given != starts[0] {
        starts.push(given);
    }
    // The runs from the start values; the rest start from global samples.
    let start_runs = starts.len();
    for (_, t) in &sampled {
        if starts.len() >= options.starts + 2 {
            break;
        }
        let distinct = starts.iter().all(|s| {
            s.iter()
                .zip(t)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
                > 0.05
        });
        if distinct {
            starts.push(t.clone());
        }
    }
    let patience = options.patience.max(1);
    // The runs are independent: in parallel (rayon), collected in start order, so the
    // result does not depend on the number of threads. First the start runs (the
    // procedural or given start, and the given initial); then the runs from the global
    // samples, each given up when it is still above twice the best cost of the start
    // runs after `10 (n + 1)` residual evaluations ([`Abandon`]).
    let total = starts.len();
    // Counted and reported under one lock, so that the callback sees 1, 2, ... in order.
    let done = std::sync::Mutex::new(0usize);
    let first = start_runs;
    let run = |s: &Vec<f64>, abandon: Option<Abandon>| {
        let out = run_from(&problem, s, patience, abandon);
        if let Some(p) = &options.progress {
            let mut count = done
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            *count += 1;
            (p.0)("optimiser runs", *count, total);
        }
        out
    };
    let mut outcomes: Vec<Result<Run, String>> =
        starts[..first].par_iter().map(|s| run(s, None)).collect();
    let best_start = outcomes
        .iter()
        .filter_map(|o| o.as_ref().ok().map(|r| r.0))
        .fold(f64::INFINITY, f64::min);
    let abandon = best_start.is_finite().then_some(Abandon {
        after: 10 * (free.len() + 1),
        cost: 2.0 * best_start,
    });
    outcomes.extend(
        starts[first..]
            .par_iter()
            .map(|s| run(s, abandon))
            .collect::<Vec<_>>(),
    );
    let mut runs: Vec<Run> = Vec::new();
    let mut last_error = String::new();
    for o in outcomes {
        match o {
            Ok(r) => runs.push(r),
            Err(e) => last_error = e,
        }
    }
    let best_index = runs
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0))
        .map(|(i, _)| i)
        .ok_or(FitError::NoValidStart(last_error))?;
    let best_cost = runs[best_index].0;
    let runs_at_best = runs
        .iter()
        .filter(|r| r.0 <= best_cost + 1e-6 * best_cost.abs().max(1e-300))
        .count();
    let run_count = runs.len();
    let runs_abandoned = runs.iter().filter(|r| r.6).count();
    let (cost, t, iterations, evaluations, termination, converged, _) =
        runs.swap_remove(best_index);
    let tire = problem.tire(&t)?;
    // At-bound flags (with the parameter's influence), covariance of the interior
    // parameters.
    let n = free.len();
    let mut at_bound = Vec::new();
    let mut interior = Vec::new();
    let s2 = 2.0 * cost / residual_count.saturating_sub(n).max(1) as f64;
    for (k, p) in free.iter().enumerate() {
        let v = p.get(tire.data());
        if t[k] < 1e-4 || t[k] > 1.0 - 1e-4 {
            let mut inward = t.clone();
            inward[k] = if t[k] > 0.5 { 0.75 } else { 0.25 };
            let rise = problem.cost(&inward) - cost;
            let chi2_inward = if rise.is_finite() {
                if s2 > 0.0 {
                    2.0 * rise / s2
                } else if rise > 0.0 {
                    f64::INFINITY
                } else {
                    0.0
                }
            } else {
                f64::INFINITY
            };
            let undetermined = chi2_inward < 1.0 || rise <= 1e-9 * residual_count as f64;
            at_bound.push(AtBound {
                param: *p,
                value: v,
                upper: t[k] > 0.5,
                chi2_inward,
                undetermined,
            });
        } else {
            interior.push(k);
        }
    }
    let mut stderr = vec![None; n];
    let mut correlation = vec![vec![None; n]; n];
    let dof = residual_count.saturating_sub(interior.len());
    if !interior.is_empty() && dof > 0 {
        let j = problem.jacobian_p(&tire)?;
        let mut ji = DMatrix::zeros(j.nrows(), interior.len());
        for (k, &c) in interior.iter().enumerate() {
            ji.set_column(k, &j.column(c));
        }
        let info = ji.transpose() * &ji;
        let s2 = 2.0 * cost / dof as f64;
        if let Some(inv) = info.clone().try_inverse() {
            let cov = inv * s2;
            let sd: Vec<f64> = (0..interior.len())
                .map(|k| cov[(k, k)].max(0.0).sqrt())
                .collect();
            for (a, &ca) in interior.iter().enumerate() {
                if sd[a].is_finite() && cov[(a, a)] >= 0.0 {
                    stderr[ca] = Some(sd[a]);
                }
                for (b, &cb) in interior.iter().enumerate() {
                    let r = cov[(a, b)] / (sd[a] * sd[b]);
                    if r.is_finite() {
                        correlation[ca][cb] = Some(r.clamp(-1.0, 1.0));
                    }
                }
            }
        }
    }
    // Channel metrics.
    let mut out = vec![0.0; eval.len()];
    eval.outputs(tire, &mut out)?;
    let w = data.weights();
    let wsum: f64 = w.iter().sum();
    let channel_fits = channels
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let se: f64 = (0..data.len())
                .map(|i| {
                    let e = out[i * nc + k] - problem.measured[i * nc + k];
                    w[i] * e * e
                })
                .sum();
            let rmse = if wsum > 0.0 { (se / wsum).sqrt() } else { 0.0 };
            ChannelFit {
                channel: *c,
                rmse,
                nrmse: (ranges[k] > 0.0).then(|| rmse / ranges[k]),
                range: ranges[k],
                scale: scales[k],
            }
        })
        .collect();
    Ok(FitResult {
        model: model_name,
        params: tire,
        free,
        fixed,
        uninfluential,
        at_bound,
        bounds,
        stderr,
        correlation,
        channels: channel_fits,
        cost,
        residuals: residual_count,
        iterations,
        evaluations,
        converged,
        termination,
        runs: run_count,
        runs_at_best,
        runs_abandoned,
        jacobian: options.jacobian.name(),
    })
}

/// One Levenberg-Marquardt run: cost, end point `t`, Jacobian evaluations, residual
/// evaluations, why it stopped, whether that is convergence, whether it was given up
/// ([`Abandon`]).
type Run = (f64, Vec<f64>, usize, usize, String, bool, bool);

/// Levenberg-Marquardt from the unit-box point `s`.
fn run_from(
    problem: &Problem<'_>,
    s: &[f64],
    patience: usize,
    abandon: Option<Abandon>,
) -> Result<Run, String> {
    if !problem.cost(s).is_finite() {
        return Err("cost not finite at a start".to_string());
    }
    let lm = Lm {
        problem,
        u: DVector::from_iterator(s.len(), s.iter().map(|t| logit(*t))),
        jacobians: Cell::new(0),
        evaluations: Cell::new(0),
        abandon,
        abandoned: Cell::new(false),
        stall_window: 10 * (s.len() + 1),
        best_costs: RefCell::new(Vec::new()),
        best_u: RefCell::new(None),
        stalled: Cell::new(false),
    };
    // MINPACK's default tolerances (sqrt(eps) of the relative reduction of the cost and
    // of the relative step), not the crate's 30 eps: below sqrt(eps) the cost is at its
    // minimum to rounding, and the tighter tolerance made runs take up to five times
    // the iterations (the tail of a moment fit) for changes no statistic can see.
    let solver = LevenbergMarquardt::new()
        .with_ftol(MINPACK_TOL)
        .with_xtol(MINPACK_TOL)
        .with_patience(patience);
    let (lm, report) = solver.minimize(lm);
    let (stalled, abandoned) = (lm.stalled.get(), lm.abandoned.get());
    // A run stopped by us ends at a trial point: take its best point instead.
    let u = match lm.best_u.borrow().as_ref() {
        Some(best) if stalled || abandoned => best.clone(),
        _ => lm.u.clone(),
    };
    let t: Vec<f64> = u.iter().map(|u| logistic(*u)).collect();
    let cost = problem.cost(&t);
    let (termination, converged) = if stalled {
        (
            format!(
                "stalled: the cost fell by less than {STALL_REDUCTION:e} (relative) over the \
                 last {} evaluations",
                lm.stall_window
            ),
            true,
        )
    } else if abandoned {
        (
            "given up: above twice the best cost of the start runs".to_string(),
            false,
        )
    } else {
        (
            termination_text(&report.termination),
            report.termination.was_successful(),
        )
    };
    if cost.is_finite() {
        Ok((
            cost,
            t,
            lm.jacobians.get(),
            report.number_of_evaluations,
            termination,
            converged,
            abandoned,
        ))
    } else {
        Err(termination)
    }
}

/// What the fit needs to know about a model before fitting.
struct AnyModelProbe {
    has_moment: bool,
}

impl AnyModelProbe {
    fn new(name: &str, tire: TireParams) -> Result<Self, FitError> {
        let m = tiretrac_core::AnyModel::from_name(name, tire)
            .ok_or_else(|| FitError::UnknownModel(name.to_string()))?;
        Ok(Self {
            has_moment: m.has_aligning_moment(),
        })
    }
}

/// Model outputs of `channels` for `tire` at the points of `data` (row-major, point by
/// channel), e.g. to predict held-out data or plot a fit.
///
/// # Errors
/// As [`Evaluation::outputs`].
pub fn predict(
    model: &str,
    tire: TireParams,
    data: &Dataset,
    channels: &[Channel],
) -> Result<Vec<f64>, FitError> {
    let name = resolve(model)?;
    let eval = Evaluation {
        model: name,
        ops: data.ops(),
        channels,
    };
    let mut out = vec![0.0; eval.len()];
    eval.outputs(tire, &mut out)?;
    Ok(out)
}

/// The registry name of the model called `name` (registry name, report name or alias).
///
/// # Errors
/// [`FitError::UnknownModel`].
pub fn resolve(name: &str) -> Result<&'static str, FitError> {
    name.parse::<tiretrac_core::ModelName>()
        .map(tiretrac_core::ModelName::as_str)
        .map_err(|_| FitError::UnknownModel(name.to_string()))
}
