//! # tiretrac-fit
//!
//! From measured tire data to fitted parameters of the five traction models of
//! `tiretrac-core`, with a judgement of the fit:
//!
//! - [`procedures`]: the report's identification procedures (chapter "Tire testing for
//!   model input data"): `Cs`, `Calpha` as slopes at the origin, `Kx`, `Ky` from
//!   load-deflection records, the over-the-road reduction;
//! - [`import`]: data in SAE J670 / ISO 8855 signs and other units to the report's frame;
//!   [`data`]: validated data sets (non-finite rows reported and excluded), load
//!   clusters, sweep segments;
//! - [`fit()`]: bounded, weighted, multi-start Levenberg-Marquardt of any subset of the
//!   nine parameters, with an identifiability report, standard errors, correlations and
//!   RMSE / nRMSE per channel; [`compare()`] ranks the models; [`cross_validate`] gives
//!   held-out metrics by whole sweep segments;
//! - [`range`]: one tyre over its operating range ([`fit_range`]): the tyre at its
//!   reference condition and the operating-range laws fitted together on every row (all
//!   loads, pressures and cambers);
//! - [`jacobian`]: where the derivatives come from ([`JacobianSource`]): by default
//!   [`ExactDerivatives`], the core's exact parameter derivatives (dual numbers);
//!   [`CentralDifferences`] as a numerical alternative.
//!
//! ```
//! use tiretrac_core::{AnyModel, OperatingPoint, TireParams, TractionModel};
//! use tiretrac_fit::{fit, Channel, Columns, Dataset, FitOptions, Param};
//!
//! // Synthetic data from HSRI-NBS-I on the report's tyre, then fitted back.
//! let truth = TireParams::fr70_14();
//! let model = AnyModel::from_name("hsri_nbs_1", truth).ok_or("unknown model")?;
//! let mut c = Columns::default();
//! for a in [0.0f64, 4.0, 8.0] {
//!     for i in 0..=20 {
//!         let op = OperatingPoint::new(0.05 * f64::from(i), a.to_radians(), 1000.0, 25.0);
//!         let t = model.evaluate(&op)?;
//!         c.sx.push(op.sx); c.alpha.push(op.alpha); c.fz.push(op.fz); c.v.push(op.v);
//!         c.channels[0].get_or_insert_with(Vec::new).push(t.fx);
//!         c.channels[1].get_or_insert_with(Vec::new).push(t.fy);
//!     }
//! }
//! let (data, excluded) = Dataset::new(c)?;
//! assert!(excluded.is_empty());
//! let mut options = FitOptions::new("hsri_nbs_1", TireParams::fr70_14());
//! options.free = Some(vec![Param::BrakingStiffness, Param::CorneringStiffness, Param::StaticFriction]);
//! let result = fit(&data, &options)?;
//! assert!((result.params.braking_stiffness() - 16_000.0).abs() < 1.0);
//! assert!(result.channels.iter().all(|c| c.nrmse.is_some_and(|e| e < 1e-6)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod compare;
pub mod data;
pub mod error;
pub mod fit;
pub mod import;
pub mod jacobian;
pub mod param;
pub mod procedures;
pub mod range;
pub mod synthetic;

pub use compare::{compare, cross_validate, HeldOut, HeldOutChannel, Ranked};
pub use data::{level_clusters, load_clusters, Channel, Columns, Dataset, ExcludedRow, Levels};
pub use error::FitError;
pub use fit::{
    fit, predict, resolve, AtBound, ChannelFit, FitOptions, FitResult, Progress, Uninfluential,
};
pub use jacobian::{CentralDifferences, Evaluation, ExactDerivatives, JacobianSource};
pub use param::{parse_param, Bound, Param};
pub use range::{fit_range, RangeFitOptions, RangeFitResult, RangeParam};
