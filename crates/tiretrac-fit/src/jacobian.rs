//! Model outputs on a data set and their derivatives with respect to tire parameters.
//!
//! The optimiser takes its Jacobian from a [`JacobianSource`]. The default is
//! [`ExactDerivatives`]: the core's exact parameter derivatives
//! (`tiretrac_core::derivatives`, forward-mode dual numbers; one-sided at a change of
//! traction mode). [`CentralDifferences`] is a numerical alternative (truncation error
//! of order `h^2` in the relative step `h`, rounding error of order `eps / h`, a secant
//! across a change of traction mode), kept for comparison; either is chosen through
//! [`FitOptions::jacobian`](crate::FitOptions::jacobian).

use tiretrac_core::{AnyModel, OperatingPoint, TireParams, TractionModel};

use crate::data::Channel;
use crate::error::FitError;
use crate::param::{with_values, Param};

/// One model evaluated on fixed operating points for a set of channels: the unweighted,
/// unscaled model outputs, row `i * channels.len() + c` for point `i` and channel `c`.
#[derive(Debug, Clone, Copy)]
pub struct Evaluation<'a> {
    /// Registry name of the model.
    pub model: &'static str,
    /// Operating points (report frame, validated).
    pub ops: &'a [OperatingPoint],
    /// Channels, in output order.
    pub channels: &'a [Channel],
}

impl Evaluation<'_> {
    /// Number of outputs (`ops.len() * channels.len()`).
    #[must_use]
    pub fn len(&self) -> usize {
        self.ops.len() * self.channels.len()
    }

    /// Whether there are no outputs.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The model built for `tire`.
    ///
    /// # Errors
    /// [`FitError::UnknownModel`].
    pub fn model(&self, tire: TireParams) -> Result<AnyModel, FitError> {
        AnyModel::from_name(self.model, tire)
            .ok_or_else(|| FitError::UnknownModel(self.model.to_string()))
    }

    /// Model outputs for `tire` into `out` (length [`len`](Self::len)).
    ///
    /// # Errors
    /// The model's error at the first failing point; [`FitError::ChannelNotDefined`] for
    /// a moment from a model without one.
    pub fn outputs(&self, tire: TireParams, out: &mut [f64]) -> Result<(), FitError> {
        let model = self.model(tire)?;
        let nc = self.channels.len();
        for (i, op) in self.ops.iter().enumerate() {
            let t = model.evaluate(op)?;
            for (c, ch) in self.channels.iter().enumerate() {
                out[i * nc + c] = ch.of(&t).ok_or(FitError::ChannelNotDefined {
                    model: model.name(),
                    channel: ch.name(),
                })?;
            }
        }
        Ok(())
    }
}

/// Derivatives of the model outputs of an [`Evaluation`] with respect to tire
/// parameters.
pub trait JacobianSource: Send + Sync + core::fmt::Debug {
    /// Name shown in fit results (e.g. `"central-differences"`), so that a result says
    /// how its Jacobian (and so its standard errors) was computed.
    fn name(&self) -> &'static str;

    /// `jac[row][j] = d output[row] / d params[j]` at `tire`, row-major into `jac`
    /// (`eval.len() * params.len()` values, row `r` at `r * params.len()`).
    /// `magnitudes[j]` is a typical magnitude of `params[j]` (positive), for sources
    /// that need a step size.
    ///
    /// # Errors
    /// A model error at some point.
    fn jacobian(
        &self,
        eval: &Evaluation<'_>,
        tire: &TireParams,
        params: &[Param],
        magnitudes: &[f64],
        jac: &mut [f64],
    ) -> Result<(), FitError>;
}

/// Exact Jacobian: the derivatives of the model outputs with respect to the tire
/// parameters from the core (`AnyModel::param_jacobian_of`, dual numbers seeded with the
/// free parameters only: 4, 5, 6 or 9 components, the list padded with its first
/// parameter; bit for bit the entries of `AnyModel::derivatives`), one evaluation per
/// operating point for all parameters at once. `magnitudes` are not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExactDerivatives;

impl JacobianSource for ExactDerivatives {
    fn name(&self) -> &'static str {
        "exact"
    }

    fn jacobian(
        &self,
        eval: &Evaluation<'_>,
        tire: &TireParams,
        params: &[Param],
        magnitudes: &[f64],
        jac: &mut [f64],
    ) -> Result<(), FitError> {
        let _ = magnitudes;
        let model = eval.model(*tire)?;
        match params.len() {
            0 => Ok(()),
            1..=4 => selected::<4>(&model, eval, params, jac),
            5 => selected::<5>(&model, eval, params, jac),
            6 => selected::<6>(&model, eval, params, jac),
            _ => selected::<9>(&model, eval, params, jac),
        }
    }
}

/// [`ExactDerivatives`] with `N`-component dual numbers (`params.len() <= N`, at least 1).
fn selected<const N: usize>(
    model: &AnyModel,
    eval: &Evaluation<'_>,
    params: &[Param],
    jac: &mut [f64],
) -> Result<(), FitError> {
    let n = params.len();
    if n > N {
        return Err(FitError::InvalidOption(format!(
            "{n} parameters; the exact Jacobian takes at most {N}"
        )));
    }
    let mut list = [params[0]; N];
    list[..n].copy_from_slice(params);
    let nc = eval.channels.len();
    for (i, op) in eval.ops.iter().enumerate() {
        let d = model.param_jacobian_of(op, list)?;
        for (c, ch) in eval.channels.iter().enumerate() {
            let g = match ch {
                Channel::Fx => Some(d.fx),
                Channel::Fy => Some(d.fy),
                Channel::Mz => d.mz,
            }
            .ok_or(FitError::ChannelNotDefined {
                model: model.name(),
                channel: ch.name(),
            })?;
            let row = (i * nc + c) * n;
            jac[row..row + n].copy_from_slice(&g[..n]);
        }
    }
    Ok(())
}

/// Numerical Jacobian: central differences with a relative step,
/// `(f(p + h) - f(p - h)) / 2h` with `h = relative_step * max(|p|, magnitude)`; a forward
/// difference where `p - h` would leave the parameter's range (`As` near 0).
///
/// Not exact (see the [module documentation](self)); the default is [`ExactDerivatives`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentralDifferences {
    /// Relative step (default `1e-6`: truncation `~1e-12`, rounding `~1e-10` relative).
    pub relative_step: f64,
}

impl Default for CentralDifferences {
    fn default() -> Self {
        Self {
            relative_step: 1e-6,
        }
    }
}

impl JacobianSource for CentralDifferences {
    fn name(&self) -> &'static str {
        "central-differences"
    }

    fn jacobian(
        &self,
        eval: &Evaluation<'_>,
        tire: &TireParams,
        params: &[Param],
        magnitudes: &[f64],
        jac: &mut [f64],
    ) -> Result<(), FitError> {
        let n = params.len();
        let m = eval.len();
        let mut plus = vec![0.0; m];
        let mut minus = vec![0.0; m];
        for (j, (p, mag)) in params.iter().zip(magnitudes).enumerate() {
            let v = p.get(tire.data());
            let h = self.relative_step * v.abs().max(*mag);
            let lower_ok = v - h > 0.0 || (p.may_be_zero() && v - h >= 0.0);
            let (lo, hi) = if lower_ok { (v - h, v + h) } else { (v, v + h) };
            eval.outputs(with_values(tire, &[*p], &[hi])?, &mut plus)?;
            eval.outputs(with_values(tire, &[*p], &[lo])?, &mut minus)?;
            let inv = 1.0 / (hi - lo);
            for r in 0..m {
                jac[r * n + j] = (plus[r] - minus[r]) * inv;
            }
        }
        Ok(())
    }
}
