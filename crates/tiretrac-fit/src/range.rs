//! One tyre over its operating range, fitted on every row of a test programme: the tyre
//! at its reference condition and the operating-range laws ([`RangeLaws`], with camber
//! as its equivalent slip angle) as one parameter set, fitted over all loads, pressures
//! and cambers at once.
//!
//! How ([`fit_range`]):
//!
//! 1. **Reference start.** The group of rows nearest the reference condition (camber
//!    nearest 0, then load and pressure nearest `Fz0`, `p0`) is fitted alone with
//!    [`fit()`](crate::fit()) (multi-start, the report's slopes as start values): that
//!    gives the tyre's parameters at `(Fz0, p0)`.
//! 2. **Global stage.** From there, one bounded Levenberg-Marquardt run over every row (or
//!    an even subsample of at most [`RangeFitOptions::max_rows`], reported) fits the free
//!    tyre and law parameters together. Each row evaluates the model with the tyre of the
//!    laws at its load and pressure ([`RangeLaws::point`]). The Jacobian is taken by
//!    central differences of that whole chain (laws, camber, model), in parallel over
//!    the rows: the laws' clamps and the camber's slip shift make the chain piecewise,
//!    and a difference quotient sees it as it is. Each residual is scaled by its group's
//!    range of the channel, so the cost is the groups' squared nRMSE summed over their
//!    rows ([`RangeFitOptions::group_scaling`]).
//! 3. **Report.** Metrics per group (a load x pressure x camber cluster, given by the
//!    caller) and pooled over every row, standard errors and correlations from the
//!    Gauss-Newton information matrix, parameters held for want of influence, parameters
//!    at a bound, and pairs correlated beyond `0.999`.
//!
//! At most [`MAX_FREE`] parameters are free: the default set is chosen from the data (a
//! pressure law only with several pressures, camber only with a non-zero camber, `As`
//! only with a spread of speeds) and trimmed of parameters without influence.

use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use rayon::prelude::*;
use tiretrac_core::types::params::Param;
use tiretrac_core::types::range::RangeLaws;
use tiretrac_core::{ModelName, OperatingPoint, TireParams, TractionModel};

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};

use crate::data::{Channel, Dataset};
use crate::error::FitError;
use crate::fit::{default_bound, fit, logistic, logit, resolve, ChannelFit, FitOptions};
use crate::param::{parse_param, Bound};

/// Most free parameters of an operating-range fit.
pub const MAX_FREE: usize = 15;

/// Correlation beyond which two fitted parameters are reported as not separately
/// determined.
pub const CORRELATION_LIMIT: f64 = 0.999;

/// A parameter of an operating-range fit: one of the tyre's nine or one of the laws'.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RangeParam {
    /// A tyre parameter at the reference condition.
    Tire(Param),
    /// A law parameter, by its index in `RangeLaws::PARAMETERS`.
    Law(usize),
}

impl RangeParam {
    /// The field name (`"cornering_stiffness"`, `"camber_thrust_factor"`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            RangeParam::Tire(p) => p.name(),
            RangeParam::Law(k) => RangeLaws::PARAMETERS.get(k).map_or("?", |p| p.name),
        }
    }

    /// The parameter called `name` (a tyre parameter's name or symbol, or a law
    /// parameter's name).
    ///
    /// # Errors
    /// [`FitError::UnknownParameter`].
    pub fn parse(name: &str) -> Result<Self, FitError> {
        if let Some(k) = RangeLaws::PARAMETERS.iter().position(|p| p.name == name) {
            return Ok(RangeParam::Law(k));
        }
        parse_param(name).map(RangeParam::Tire)
    }

    fn law(name: &str) -> Self {
        RangeParam::Law(
            RangeLaws::PARAMETERS
                .iter()
                .position(|p| p.name == name)
                .unwrap_or(usize::MAX),
        )
    }

    fn get(self, tire: &TireParams, laws: &RangeLaws) -> f64 {
        match self {
            RangeParam::Tire(p) => p.get(tire.data()),
            RangeParam::Law(k) => laws.to_array().get(k).copied().unwrap_or(f64::NAN),
        }
    }
}

/// `tire` and `laws` with `free[j]` set to `values[j]`, validated.
///
/// # Errors
/// [`FitError::Core`] for a value outside a parameter's range.
pub fn with_range_values(
    tire: &TireParams,
    laws: &RangeLaws,
    free: &[RangeParam],
    values: &[f64],
) -> Result<(TireParams, RangeLaws), FitError> {
    let mut data = *tire.data();
    let mut law = laws.to_array();
    for (p, v) in free.iter().zip(values) {
        match p {
            RangeParam::Tire(q) => q.set(&mut data, *v),
            RangeParam::Law(k) => {
                if let Some(slot) = law.get_mut(*k) {
                    *slot = *v;
                }
            }
        }
    }
    let tire = TireParams::new(data).map_err(FitError::Core)?;
    let laws = RangeLaws::new(RangeLaws::from_array(law)).map_err(FitError::Core)?;
    Ok((tire, laws))
}

/// How to fit one tyre over its operating range.
#[derive(Debug, Clone)]
pub struct RangeFitOptions {
    /// The model: registry name, report name or alias.
    pub model: String,
    /// Channels to fit (default `fx`, `fy`).
    pub channels: Vec<Channel>,
    /// Start values of the tyre at the reference condition, and the values of its
    /// parameters not fitted.
    pub initial: TireParams,
    /// Start values of the laws (their `reference_load` and `nominal_pressure` define
    /// the reference condition and are not fitted by default).
    pub laws: RangeLaws,
    /// Parameters to fit; `None`: the default set (module documentation).
    pub free: Option<Vec<RangeParam>>,
    /// Parameters held at their start value.
    pub fixed: Vec<RangeParam>,
    /// Camber \[rad\] of each row of the columns the data set was built from
    /// (`Dataset::rows` indexes it); `None`: 0.
    pub camber: Option<Vec<f64>>,
    /// Inflation pressure of each row of the columns; `None`: the nominal one.
    pub pressure: Option<Vec<f64>>,
    /// Group (load x pressure x camber cluster) of each row of the columns, for the
    /// metrics per group, the residual scale and the reference start; `usize::MAX`: in
    /// no group (fitted, without metrics of its own); `None`: one group.
    pub groups: Option<Vec<usize>>,
    /// Rows used by the optimiser at most (an even subsample of the rows; default
    /// 50 000; 0: all). The metrics use every row.
    pub max_rows: usize,
    /// Levenberg-Marquardt evaluations allowed per free parameter (default 100).
    pub patience: usize,
    /// Fit the reference group alone first (default `true`); otherwise start from
    /// [`initial`](Self::initial).
    pub start_from_reference: bool,
    /// Scale each residual by its group's range of the channel (default `true`), so the
    /// fit minimises the groups' nRMSE; `false`: by the range over all rows.
    pub group_scaling: bool,
}

impl RangeFitOptions {
    /// Defaults for `model`, starting from `initial` and `laws`.
    #[must_use]
    pub fn new(model: &str, initial: TireParams, laws: RangeLaws) -> Self {
        Self {
            model: model.to_string(),
            channels: vec![Channel::Fx, Channel::Fy],
            initial,
            laws,
            free: None,
            fixed: Vec::new(),
            camber: None,
            pressure: None,
            groups: None,
            max_rows: 50_000,
            patience: 100,
            start_from_reference: true,
            group_scaling: true,
        }
    }
}

/// Centre and fit quality of one group.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupFit {
    /// The group id given in [`RangeFitOptions::groups`].
    pub group: usize,
    /// Rows of the group.
    pub rows: usize,
    /// Mean load \[force\].
    pub load: f64,
    /// Mean pressure (`None` without a pressure column).
    pub pressure: Option<f64>,
    /// Mean camber \[rad\].
    pub camber: f64,
    /// Fit quality per channel (`nrmse` relative to the group's own range).
    pub channels: Vec<ChannelFit>,
}

/// A parameter not separately determined by the data, with the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Held {
    /// The parameter.
    pub param: RangeParam,
    /// Its value.
    pub value: f64,
    /// Why, e.g. `"no influence on fx, fy at these operating points"`.
    pub reason: String,
}

/// The result of an operating-range fit.
#[derive(Debug, Clone)]
pub struct RangeFitResult {
    /// Registry name of the model.
    pub model: &'static str,
    /// The tyre at the reference condition.
    pub params: TireParams,
    /// The laws.
    pub laws: RangeLaws,
    /// Fitted parameters.
    pub free: Vec<RangeParam>,
    /// Values of the fitted parameters.
    pub values: Vec<f64>,
    /// Bounds of the fitted parameters.
    pub bounds: Vec<Bound>,
    /// Parameters held at their start value because the data do not determine them.
    pub held: Vec<Held>,
    /// Fitted parameters whose value is not a measurement: at a bound, or correlated
    /// beyond [`CORRELATION_LIMIT`] with another.
    pub undetermined: Vec<Held>,
    /// Standard error of each fitted parameter (`None` at a bound or when the
    /// information matrix is singular).
    pub stderr: Vec<Option<f64>>,
    /// Correlation matrix of the fitted parameters.
    pub correlation: Vec<Vec<Option<f64>>>,
    /// Fit quality per channel over every row (`nrmse` relative to the whole range).
    pub channels: Vec<ChannelFit>,
    /// Mean over the groups of the per-group `nrmse`, per channel.
    pub mean_group_nrmse: Vec<(Channel, Option<f64>)>,
    /// Fit quality per group, by group id.
    pub groups: Vec<GroupFit>,
    /// The reference group's id.
    pub reference_group: usize,
    /// Final cost `0.5 sum r^2` of the scaled residuals on the fitted rows.
    pub cost: f64,
    /// Rows of the data.
    pub rows: usize,
    /// Rows the optimiser used (fewer than [`rows`](Self::rows) when subsampled).
    pub rows_fitted: usize,
    /// Residual evaluations of the global stage.
    pub evaluations: usize,
    /// Jacobian evaluations of the global stage.
    pub iterations: usize,
    /// Whether the global stage met a convergence criterion.
    pub converged: bool,
    /// Why the global stage stopped.
    pub termination: String,
}

/// The rows as the model sees them: the operating point with camber and pressure.
fn range_points(
    data: &Dataset,
    options: &RangeFitOptions,
) -> Result<Vec<OperatingPoint>, FitError> {
    let rows = data.rows();
    let pick = |col: &Option<Vec<f64>>, name: &'static str| -> Result<(), FitError> {
        match col {
            Some(c) if rows.iter().any(|&r| r >= c.len()) => Err(FitError::ColumnLength {
                column: name,
                len: c.len(),
                expected: rows.iter().max().map_or(0, |m| m + 1),
            }),
            _ => Ok(()),
        }
    };
    pick(&options.camber, "camber")?;
    pick(&options.pressure, "pressure")?;
    Ok(data
        .ops()
        .iter()
        .zip(rows)
        .map(|(op, &r)| {
            let mut op = *op;
            if let Some(c) = &options.camber {
                op.camber = c[r];
            }
            if let Some(p) = &options.pressure {
                op.pressure = Some(p[r]);
            }
            op
        })
        .collect())
}

/// Model outputs of `channels` at `ops` for the tyre `tire` at the reference condition
/// and the laws `laws`, row-major (point by channel), computed in parallel.
///
/// # Errors
/// The first point's error (model domain, laws), [`FitError::ChannelNotDefined`],
/// [`FitError::ColumnLength`] when `out` is not `ops.len() * channels.len()` long.
pub fn evaluate_range(
    model: ModelName,
    tire: &TireParams,
    laws: &RangeLaws,
    ops: &[OperatingPoint],
    channels: &[Channel],
    out: &mut [f64],
) -> Result<(), FitError> {
    let nc = channels.len();
    if out.len() != ops.len() * nc {
        return Err(FitError::ColumnLength {
            column: "out",
            len: out.len(),
            expected: ops.len() * nc,
        });
    }
    if nc == 0 {
        return Ok(());
    }
    // Points per parallel task (their results on the stack).
    const CHUNK: usize = 256;
    let reference = model.build(*tire);
    out.par_chunks_mut(nc * CHUNK)
        .zip(ops.par_chunks(CHUNK))
        .try_for_each(|(out, ops)| {
            // The core's batch through the laws: the contact kernel on several points
            // at a time, each point its own tyre (it writes every slot).
            let mut results = [Err(tiretrac_core::Error::OutOfDomain {
                model: model.as_str(),
                reason: tiretrac_core::DomainError::NonFinite("sx"),
            }); CHUNK];
            let results = &mut results[..ops.len()];
            reference
                .evaluate_ranged_into(laws, ops, results)
                .map_err(|e| FitError::InvalidOption(e.to_string()))?;
            for (o, r) in out.chunks_mut(nc).zip(results.iter()) {
                let t = (*r)?;
                for (slot, ch) in o.iter_mut().zip(channels) {
                    *slot = ch.of(&t).ok_or(FitError::ChannelNotDefined {
                        model: model.as_str(),
                        channel: ch.name(),
                    })?;
                }
            }
            Ok(())
        })
}

struct Problem<'a> {
    model: ModelName,
    ops: &'a [OperatingPoint],
    channels: &'a [Channel],
    tire: TireParams,
    laws: RangeLaws,
    free: Vec<RangeParam>,
    bounds: Vec<Bound>,
    measured: Vec<f64>,
    factor: Vec<f64>,
}

impl Problem<'_> {
    fn values(&self, t: &[f64]) -> Vec<f64> {
        self.bounds.iter().zip(t).map(|(b, t)| b.at(*t)).collect()
    }

    fn at(&self, values: &[f64]) -> Result<(TireParams, RangeLaws), FitError> {
        with_range_values(&self.tire, &self.laws, &self.free, values)
    }

    fn residuals(&self, values: &[f64]) -> Result<Vec<f64>, FitError> {
        let (tire, laws) = self.at(values)?;
        let mut out = vec![0.0; self.measured.len()];
        evaluate_range(self.model, &tire, &laws, self.ops, self.channels, &mut out)?;
        for (r, (m, f)) in out.iter_mut().zip(self.measured.iter().zip(&self.factor)) {
            *r = (*r - m) * f;
        }
        Ok(out)
    }

    /// Jacobian of the scaled residuals in the physical parameters, central
    /// differences with a relative step `1e-6` of the box width (one-sided at a bound).
    fn jacobian(&self, values: &[f64]) -> Result<DMatrix<f64>, FitError> {
        let m = self.measured.len();
        let n = self.free.len();
        let mut j = DMatrix::zeros(m, n);
        for c in 0..n {
            let b = self.bounds[c];
            let h = 1e-6 * values[c].abs().max(1e-3 * (b.upper - b.lower));
            let lo = (values[c] - h).max(b.lower);
            let hi = (values[c] + h).min(b.upper);
            let mut v = values.to_vec();
            v[c] = hi;
            let plus = self.residuals(&v)?;
            v[c] = lo;
            let minus = self.residuals(&v)?;
            let inv = 1.0 / (hi - lo);
            for r in 0..m {
                j[(r, c)] = (plus[r] - minus[r]) * inv;
            }
        }
        Ok(j)
    }
}

struct Lm<'p, 'a> {
    problem: &'p Problem<'a>,
    u: DVector<f64>,
    evaluations: core::cell::Cell<usize>,
    jacobians: core::cell::Cell<usize>,
}

impl Lm<'_, '_> {
    fn t(&self) -> Vec<f64> {
        self.u.iter().map(|u| logistic(*u)).collect()
    }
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
        self.evaluations.set(self.evaluations.get() + 1);
        let values = self.problem.values(&self.t());
        self.problem.residuals(&values).ok().map(DVector::from_vec)
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobians.set(self.jacobians.get() + 1);
        let t = self.t();
        let values = self.problem.values(&t);
        let mut j = self.problem.jacobian(&values).ok()?;
        for (c, (b, t)) in self.problem.bounds.iter().zip(&t).enumerate() {
            let d = b.slope(*t) * t * (1.0 - t);
            j.column_mut(c).scale_mut(d);
        }
        Some(j)
    }
}

/// Box of a law parameter: its range, `kz0` and `R` within a factor 10 and 2 of the start.
fn law_bound(k: usize, value: f64) -> Bound {
    let p = &RangeLaws::PARAMETERS[k];
    match p.name {
        "vertical_stiffness" | "reference_load" | "nominal_pressure" => Bound {
            lower: value * 0.1,
            upper: value * 10.0,
        },
        "radius" => Bound {
            lower: value * 0.5,
            upper: value * 2.0,
        },
        _ => Bound {
            lower: p.min,
            upper: p.max,
        },
    }
}

/// Per-channel metrics over `rows` of `model` against `measured` (both row-major).
fn metrics(
    channels: &[Channel],
    model: &[f64],
    measured: &[f64],
    weights: &[f64],
    rows: &[usize],
) -> Vec<ChannelFit> {
    let nc = channels.len();
    channels
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            let (mut lo, mut hi, mut se, mut sw) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
            for &i in rows {
                let (m, y, w) = (measured[i * nc + c], model[i * nc + c], weights[i]);
                lo = lo.min(m);
                hi = hi.max(m);
                se += w * (y - m) * (y - m);
                sw += w;
            }
            let rmse = if sw > 0.0 { (se / sw).sqrt() } else { 0.0 };
            let range = if hi >= lo { hi - lo } else { 0.0 };
            ChannelFit {
                channel: *ch,
                rmse,
                nrmse: (range > 0.0).then(|| rmse / range),
                range,
                scale: range,
            }
        })
        .collect()
}

/// The default free parameters for `model` on these rows (module documentation).
fn default_free(channels: &[Channel], ops: &[OperatingPoint]) -> Vec<RangeParam> {
    let spread = |f: &dyn Fn(&OperatingPoint) -> Option<f64>| {
        let (lo, hi) = ops
            .iter()
            .filter_map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(x), h.max(x))
            });
        (lo, hi)
    };
    let (vlo, vhi) = spread(&|o| Some(o.v));
    let (plo, phi) = spread(&|o| o.pressure);
    let (glo, ghi) = spread(&|o| Some(o.camber));
    let has = |c: Channel| channels.contains(&c);
    let mut free: Vec<RangeParam> = Param::ALL
        .iter()
        .filter(|p| match p {
            Param::ContactLength => has(Channel::Mz),
            Param::SpeedSensitivity => vhi > 1.25 * vlo.max(0.0) && vhi > 0.0,
            _ => true,
        })
        .map(|p| RangeParam::Tire(*p))
        .collect();
    let mut laws = vec!["static_friction_saturation", "sliding_friction_saturation"];
    if has(Channel::Fx) {
        laws.push("braking_compliance_share");
        laws.push("rolling_resistance");
    }
    if has(Channel::Fy) || has(Channel::Mz) {
        laws.push("cornering_compliance_share");
        laws.push("ply_steer");
        laws.push("conicity");
        if glo.is_finite() && (ghi - glo > 1e-3 || glo.abs() > 1e-3) {
            laws.push("camber_thrust_factor");
        }
    }
    if plo.is_finite() && phi > 1.05 * plo {
        laws.push("vertical_inflation_share");
        laws.push("carcass_inflation_share");
        laws.push("friction_pressure_slope");
    }
    free.extend(laws.into_iter().map(RangeParam::law));
    free
}

/// Fit one tyre over its operating range (module documentation).
///
/// # Errors
/// [`FitError::UnknownModel`], [`FitError::MissingChannel`],
/// [`FitError::ChannelNotDefined`], [`FitError::ZeroRange`], [`FitError::TooLittleData`],
/// [`FitError::InvalidOption`] (more than [`MAX_FREE`] free parameters, a camber or
/// pressure column of the wrong length), [`FitError::NoValidStart`], and the errors of the
/// reference fit.
#[allow(clippy::too_many_lines)]
pub fn fit_range(data: &Dataset, options: &RangeFitOptions) -> Result<RangeFitResult, FitError> {
    let name = resolve(&options.model)?;
    let model: ModelName = name
        .parse()
        .map_err(|_| FitError::UnknownModel(options.model.clone()))?;
    let mut channels = options.channels.clone();
    channels.sort();
    channels.dedup();
    if channels.is_empty() {
        return Err(FitError::InvalidOption("no channel to fit".to_string()));
    }
    let has_moment = model.build(options.initial).has_aligning_moment();
    for c in &channels {
        if *c == Channel::Mz && !has_moment {
            return Err(FitError::ChannelNotDefined {
                model: name,
                channel: "mz",
            });
        }
        if data.channel(*c).is_none() {
            return Err(FitError::MissingChannel(c.name()));
        }
    }
    let known = |p: &RangeParam| match p {
        RangeParam::Law(k) => *k < RangeLaws::PARAMETERS.len(),
        RangeParam::Tire(_) => true,
    };
    if let Some(p) = options
        .free
        .iter()
        .flatten()
        .chain(&options.fixed)
        .find(|p| !known(p))
    {
        return Err(FitError::UnknownParameter(format!("{p:?}")));
    }
    let ops = range_points(data, options)?;
    let n_rows = ops.len();
    let nc = channels.len();
    let mut measured = vec![0.0; n_rows * nc];
    for (c, ch) in channels.iter().enumerate() {
        let col = data
            .channel(*ch)
            .ok_or(FitError::MissingChannel(ch.name()))?;
        for (i, y) in col.iter().enumerate() {
            measured[i * nc + c] = *y;
        }
    }
    let all: Vec<usize> = (0..n_rows).collect();
    let weights = data.weights();
    let ranges: Vec<f64> = metrics(&channels, &measured, &measured, weights, &all)
        .iter()
        .map(|m| m.range)
        .collect();
    for (ch, r) in channels.iter().zip(&ranges) {
        if r.is_nan() || *r <= 0.0 {
            return Err(FitError::ZeroRange(ch.name()));
        }
    }

    // Groups and the reference group.
    let group_of: Vec<usize> = match &options.groups {
        Some(g) => data
            .rows()
            .iter()
            .map(|&r| g.get(r).copied())
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| FitError::InvalidOption("a group column of the wrong length".into()))?,
        None => vec![0; n_rows],
    };
    // Rows in no group (`usize::MAX`: transition samples between held points) are fitted
    // but have no metrics of their own.
    let mut ids: Vec<usize> = group_of
        .iter()
        .copied()
        .filter(|&g| g != usize::MAX)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    if ids.is_empty() {
        return Err(FitError::InvalidOption(
            "no row is in a group (every group id is usize::MAX)".to_string(),
        ));
    }
    let members: Vec<Vec<usize>> = ids
        .iter()
        .map(|g| (0..n_rows).filter(|&i| group_of[i] == *g).collect())
        .collect();
    let mean = |rows: &[usize], f: &dyn Fn(&OperatingPoint) -> f64| {
        rows.iter().map(|&i| f(&ops[i])).sum::<f64>() / rows.len().max(1) as f64
    };
    let (fz0, p0) = (options.laws.reference_load, options.laws.nominal_pressure);
    let distance = |rows: &[usize]| {
        let g = mean(rows, &|o| o.camber).abs();
        let fz = (mean(rows, &|o| o.fz) / fz0 - 1.0).abs();
        let p = if options.pressure.is_some() {
            (mean(rows, &|o| o.pressure.unwrap_or(p0)) / p0 - 1.0).abs()
        } else {
            0.0
        };
        // Camber first (a degree outweighs any load or pressure step), then load and
        // pressure.
        g * 100.0 + fz + p
    };
    let reference = (0..ids.len())
        .min_by(|a, b| distance(&members[*a]).total_cmp(&distance(&members[*b])))
        .unwrap_or(0);

    // Stage 1: the tyre at the reference condition from the reference group alone.
    let mut tire = options.initial;
    if options.start_from_reference {
        let sub = data.subset(&members[reference]);
        let mut o = FitOptions::new(name, options.initial);
        o.channels = channels.clone();
        let tire_free: Option<Vec<Param>> = options.free.as_ref().map(|f| {
            f.iter()
                .filter_map(|p| match p {
                    RangeParam::Tire(q) => Some(*q),
                    RangeParam::Law(_) => None,
                })
                .collect()
        });
        o.free = tire_free;
        o.fixed = options
            .fixed
            .iter()
            .filter_map(|p| match p {
                RangeParam::Tire(q) => Some(*q),
                RangeParam::Law(_) => None,
            })
            .collect();
        if o.free.as_ref().is_none_or(|f| !f.is_empty()) {
            tire = fit(&sub, &o)?.params;
        }
    }

    // Free parameters, with the ones without influence held.
    let mut free = options
        .free
        .clone()
        .unwrap_or_else(|| default_free(&channels, &ops));
    free.retain(|p| !options.fixed.contains(p));
    free.sort();
    free.dedup();
    if free.len() > MAX_FREE && options.free.is_some() {
        return Err(FitError::InvalidOption(format!(
            "{} free parameters; an operating-range fit takes at most {MAX_FREE}",
            free.len()
        )));
    }
    let max_sliding = ops.iter().fold(0.0f64, |m, o| m.max(o.sliding_speed()));
    let bounds_of = |free: &[RangeParam], tire: &TireParams| -> Vec<Bound> {
        free.iter()
            .map(|p| match p {
                RangeParam::Tire(q) => default_bound(*q, q.get(tire.data()), max_sliding),
                RangeParam::Law(k) => law_bound(*k, options.laws.to_array()[*k]),
            })
            .collect()
    };
    // Subsample: every k-th row, so every group keeps its share.
    let stride = if options.max_rows > 0 && n_rows > options.max_rows {
        n_rows.div_ceil(options.max_rows)
    } else {
        1
    };
    let fitted: Vec<usize> = (0..n_rows).step_by(stride).collect();
    let fit_ops: Vec<OperatingPoint> = fitted.iter().map(|&i| ops[i]).collect();
    // Each residual scaled by its group's range of the channel (the whole range for rows
    // in no group, or a group whose channel is constant): the cost is then the sum of
    // the groups' squared nRMSE times their rows, the figure the fit is judged by, and a
    // light load's small forces weigh as much as a heavy load's.
    let mut scale_of: Vec<Vec<f64>> = vec![ranges.clone(); n_rows];
    if options.group_scaling {
        for rows in &members {
            let r = metrics(&channels, &measured, &measured, weights, rows);
            for &i in rows {
                for (c, m) in r.iter().enumerate() {
                    if m.range > 0.0 {
                        scale_of[i][c] = m.range;
                    }
                }
            }
        }
    }
    let mut fit_measured = Vec::with_capacity(fitted.len() * nc);
    let mut factor = Vec::with_capacity(fitted.len() * nc);
    for &i in &fitted {
        for c in 0..nc {
            fit_measured.push(measured[i * nc + c]);
            factor.push(weights[i].sqrt() / scale_of[i][c]);
        }
    }
    if fit_measured.len() <= free.len() {
        return Err(FitError::TooLittleData {
            what: "an operating-range fit".to_string(),
            have: fit_measured.len(),
            need: free.len() + 1,
        });
    }
    let laws0 = options.laws;
    let make = |free: Vec<RangeParam>| {
        let bounds = bounds_of(&free, &tire);
        Problem {
            model,
            ops: &fit_ops,
            channels: &channels,
            tire,
            laws: laws0,
            free,
            bounds,
            measured: fit_measured.clone(),
            factor: factor.clone(),
        }
    };
    let mut held = Vec::new();
    {
        let probe = make(free.clone());
        let start: Vec<f64> = probe.free.iter().map(|p| p.get(&tire, &laws0)).collect();
        let j = probe.jacobian(&start)?;
        let widths: Vec<f64> = probe.bounds.iter().map(|b| b.upper - b.lower).collect();
        let norms: Vec<f64> = (0..free.len())
            .map(|c| j.column(c).norm() * widths[c])
            .collect();
        let max = norms.iter().fold(0.0f64, |m, v| m.max(*v));
        let names = channels
            .iter()
            .map(|c| c.name())
            .collect::<Vec<_>>()
            .join(", ");
        let mut keep = Vec::new();
        for (c, p) in free.iter().enumerate() {
            if norms[c].is_nan() || norms[c] <= 1e-9 * max {
                held.push(Held {
                    param: *p,
                    value: start[c],
                    reason: format!("no influence on {names} at these operating points"),
                });
            } else {
                keep.push((*p, norms[c]));
            }
        }
        // Beyond MAX_FREE, the least influential are held.
        if keep.len() > MAX_FREE {
            keep.sort_by(|a, b| b.1.total_cmp(&a.1));
            for (p, _) in keep.split_off(MAX_FREE) {
                held.push(Held {
                    param: p,
                    value: p.get(&tire, &laws0),
                    reason: format!("least influence: at most {MAX_FREE} free parameters"),
                });
            }
        }
        free = keep.into_iter().map(|(p, _)| p).collect();
        free.sort();
    }
    if free.is_empty() {
        return Err(FitError::NoValidStart(
            "no free parameter has influence".into(),
        ));
    }

    // Stage 2: the global run.
    let problem = make(free.clone());
    let start: Vec<f64> = free.iter().map(|p| p.get(&tire, &laws0)).collect();
    let t0: Vec<f64> = problem
        .bounds
        .iter()
        .zip(&start)
        .map(|(b, v)| b.unit(*v).clamp(1e-6, 1.0 - 1e-6))
        .collect();
    if problem.residuals(&problem.values(&t0)).is_err() {
        return Err(FitError::NoValidStart(
            "the model fails at the start values on some row".into(),
        ));
    }
    let lm = Lm {
        problem: &problem,
        u: DVector::from_iterator(t0.len(), t0.iter().map(|t| logit(*t))),
        evaluations: core::cell::Cell::new(0),
        jacobians: core::cell::Cell::new(0),
    };
    let solver = LevenbergMarquardt::new()
        .with_ftol(1.490_116_119_384_765_6e-8)
        .with_xtol(1.490_116_119_384_765_6e-8)
        .with_patience(options.patience.max(1));
    let (lm, report) = solver.minimize(lm);
    let t = lm.t();
    let values = problem.values(&t);
    let (tire, laws) = problem.at(&values)?;
    let r = problem.residuals(&values)?;
    let cost = 0.5 * r.iter().map(|x| x * x).sum::<f64>();

    // Statistics on the fitted rows.
    let n = free.len();
    let j = problem.jacobian(&values)?;
    let dof = (r.len() - n).max(1) as f64;
    let s2 = 2.0 * cost / dof;
    let at_bound: Vec<bool> = t.iter().map(|t| *t < 1e-6 || *t > 1.0 - 1e-6).collect();
    let info = j.transpose() * &j;
    let cov = info.clone().try_inverse().map(|c| c * s2);
    let stderr: Vec<Option<f64>> = (0..n)
        .map(|c| {
            let v = cov.as_ref()?[(c, c)];
            (v.is_finite() && v >= 0.0 && !at_bound[c]).then(|| v.sqrt())
        })
        .collect();
    let correlation: Vec<Vec<Option<f64>>> = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    let c = cov.as_ref()?;
                    let d = (c[(a, a)] * c[(b, b)]).sqrt();
                    (d > 0.0 && d.is_finite() && stderr[a].is_some() && stderr[b].is_some())
                        .then(|| c[(a, b)] / d)
                })
                .collect()
        })
        .collect();
    let mut undetermined = Vec::new();
    for c in 0..n {
        let reason = if at_bound[c] {
            Some(format!(
                "at its {} bound",
                if t[c] > 0.5 { "upper" } else { "lower" }
            ))
        } else if cov.is_none() {
            Some("the information matrix is singular".to_string())
        } else {
            (0..n).filter(|&b| b != c).find_map(|b| {
                let r = correlation[c][b]?;
                (r.abs() > CORRELATION_LIMIT)
                    .then(|| format!("correlated with {} (r = {r:.4})", free[b].name()))
            })
        };
        if let Some(reason) = reason {
            undetermined.push(Held {
                param: free[c],
                value: values[c],
                reason,
            });
        }
    }

    // Metrics on every row.
    let mut out = vec![0.0; n_rows * nc];
    evaluate_range(model, &tire, &laws, &ops, &channels, &mut out)?;
    let pooled = metrics(&channels, &out, &measured, weights, &all);
    let groups: Vec<GroupFit> = ids
        .iter()
        .zip(&members)
        .map(|(g, rows)| GroupFit {
            group: *g,
            rows: rows.len(),
            load: mean(rows, &|o| o.fz),
            pressure: options
                .pressure
                .as_ref()
                .map(|_| mean(rows, &|o| o.pressure.unwrap_or(f64::NAN))),
            camber: mean(rows, &|o| o.camber),
            channels: metrics(&channels, &out, &measured, weights, rows),
        })
        .collect();
    let mean_group_nrmse = channels
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            let v: Vec<f64> = groups.iter().filter_map(|g| g.channels[c].nrmse).collect();
            (
                *ch,
                (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64),
            )
        })
        .collect();
    Ok(RangeFitResult {
        model: name,
        params: tire,
        laws,
        bounds: problem.bounds.clone(),
        free,
        values,
        held,
        undetermined,
        stderr,
        correlation,
        channels: pooled,
        mean_group_nrmse,
        groups,
        reference_group: ids.get(reference).copied().unwrap_or(0),
        cost,
        rows: n_rows,
        rows_fitted: fitted.len(),
        evaluations: lm.evaluations.get(),
        iterations: lm.jacobians.get(),
        converged: report.termination.was_successful(),
        termination: format!("{:?}", report.termination),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::Columns;

    /// A test programme of the model itself through known laws: 4 loads x 3 pressures x
    /// 3 cambers, a cornering sweep and a brake/drive sweep each.
    fn programme(
        model: ModelName,
        tire: &TireParams,
        laws: &RangeLaws,
    ) -> (Dataset, Vec<f64>, Vec<f64>, Vec<usize>) {
        let mut c = Columns::default();
        let (mut camber, mut pressure, mut groups) = (Vec::new(), Vec::new(), Vec::new());
        let mut g = 0;
        for fz in [1500.0, 3000.0, 4500.0, 6000.0] {
            for p in [1.5e5, 1.8e5, 2.1e5] {
                for gamma in [0.0f64, 0.035, 0.07] {
                    let sweep = (0..25)
                        .map(|i| (0.0, (-12.0 + f64::from(i)).to_radians()))
                        .chain((0..21).map(|i| (-0.2 + 0.02 * f64::from(i), 0.0)));
                    for (sx, alpha) in sweep {
                        let op = OperatingPoint::new(sx, alpha, fz, 15.0)
                            .with_camber(gamma)
                            .with_pressure(Some(p));
                        let mut out = [0.0; 2];
                        evaluate_range(
                            model,
                            tire,
                            laws,
                            &[op],
                            &[Channel::Fx, Channel::Fy],
                            &mut out,
                        )
                        .unwrap();
                        c.sx.push(sx);
                        c.alpha.push(alpha);
                        c.fz.push(fz);
                        c.v.push(15.0);
                        c.channels[0].get_or_insert_with(Vec::new).push(out[0]);
                        c.channels[1].get_or_insert_with(Vec::new).push(out[1]);
                        camber.push(gamma);
                        pressure.push(p);
                        groups.push(g);
                    }
                    g += 1;
                }
            }
        }
        let (data, excluded) = Dataset::new(c).unwrap();
        assert!(excluded.is_empty());
        (data, camber, pressure, groups)
    }

    #[test]
    fn a_whole_programme_of_the_model_is_fitted_back() {
        let model = ModelName::ALL[2];
        let truth_tire = TireParams::fr70_14_si();
        let mut truth = RangeLaws::fr70_14_si();
        truth.reference_load = 3000.0;
        truth.nominal_pressure = 1.8e5;
        truth.cornering_compliance_share = 0.5;
        truth.static_friction_saturation = 0.35;
        truth.camber_thrust_factor = 2.0;
        truth.ply_steer = 0.004;
        let (data, camber, pressure, groups) = programme(model, &truth_tire, &truth);
        let mut start = truth;
        start.cornering_compliance_share = 0.7;
        start.static_friction_saturation = 0.2;
        start.camber_thrust_factor = 1.0;
        start.ply_steer = 0.0;
        let mut o = RangeFitOptions::new(model.as_str(), TireParams::fr70_14_si(), start);
        o.camber = Some(camber);
        o.pressure = Some(pressure);
        o.groups = Some(groups);
        let r = fit_range(&data, &o).unwrap();
        assert!(r.free.len() <= MAX_FREE);
        eprintln!(
            "free {:?}\nheld {:?}\nundet {:?}\nit {} ev {} {}",
            r.free.iter().map(|p| p.name()).collect::<Vec<_>>(),
            r.held,
            r.undetermined,
            r.iterations,
            r.evaluations,
            r.termination
        );
        assert_eq!(r.groups.len(), 36);
        for (ch, e) in &r.mean_group_nrmse {
            assert!(e.is_some_and(|e| e < 1e-4), "{ch}: {e:?} {r:#?}");
        }
        assert!((r.laws.camber_thrust_factor - 2.0).abs() < 1e-3, "{r:#?}");
        assert!((r.laws.ply_steer - 0.004).abs() < 1e-5);
        assert!(
            (r.params.cornering_stiffness() / truth_tire.cornering_stiffness() - 1.0).abs() < 1e-3
        );
        // Scaled by the whole range instead of each group's: the same truth.
        let mut whole = o.clone();
        whole.group_scaling = false;
        let w = fit_range(&data, &whole).unwrap();
        assert!((w.laws.camber_thrust_factor - 2.0).abs() < 1e-3, "{w:#?}");
        // Wrong inputs are refused.
        let mut bad = o.clone();
        bad.camber = Some(vec![0.0; 3]);
        assert!(fit_range(&data, &bad).is_err());
        let mut bad = o.clone();
        bad.groups = Some(vec![usize::MAX; data.len()]);
        assert!(matches!(
            fit_range(&data, &bad),
            Err(FitError::InvalidOption(_))
        ));
        let mut bad = o.clone();
        bad.groups = Some(vec![0; 2]);
        assert!(fit_range(&data, &bad).is_err());
        let mut short = [0.0; 3];
        let ch = [Channel::Fx, Channel::Fy];
        let laws = RangeLaws::fr70_14_si();
        let e = evaluate_range(model, &truth_tire, &laws, &data.ops()[..2], &ch, &mut short);
        assert!(matches!(e, Err(FitError::ColumnLength { .. })));
        let mut bad = o.clone();
        bad.free = Some(vec![RangeParam::Law(99)]);
        assert!(matches!(
            fit_range(&data, &bad),
            Err(FitError::UnknownParameter(_))
        ));
        let mut bad = o.clone();
        bad.free = Some(
            RangeLaws::PARAMETERS
                .iter()
                .map(|p| RangeParam::parse(p.name).unwrap())
                .chain(Param::ALL.iter().map(|p| RangeParam::Tire(*p)))
                .collect(),
        );
        assert!(matches!(
            fit_range(&data, &bad),
            Err(FitError::InvalidOption(_))
        ));
    }
}
