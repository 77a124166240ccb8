//! # tiretrac-core
//!
//! The five physical tire traction models compared by Tielking & Mital, *A Comparative
//! Evaluation of Five Tire Traction Models*, HSRI report UM-HSRI-PF-74-2 (1974):
//! HSRI-NBS-I, HSRI-NBS-II, Goodyear, Sakai and HSRI-NBS-III.
//!
//! `no_std`, allocation-free, panic-free. Each model is one file in [`models`] that picks
//! its pieces: a [`Pressure`] distribution, a friction law ([`friction`]), the region
//! contributions of [`regions`] and a carcass term. Every model implements
//! [`TractionModel`].
//!
//! ```
//! use tiretrac_core::{HsriNbs1, OperatingPoint, TireParams, TractionModel};
//!
//! let model = HsriNbs1::new(TireParams::fr70_14()); // report units: lb, in, ft/s
//! let op = OperatingPoint::new(0.1, 4f64.to_radians(), 1000.0, 25.0);
//! let t = model.evaluate(&op)?;
//! assert!(t.fx < 0.0 && t.fy < 0.0); // braking at a positive slip angle
//! # Ok::<(), tiretrac_core::Error>(())
//! ```
//!
//! Derivations: `docs/derivations/` in the repository.
#![cfg_attr(not(test), no_std)]

pub mod batch;
pub mod bounds;
pub mod conventions;
#[cfg(feature = "derivatives")]
pub mod derivatives;
pub mod engine;
pub mod error;
pub mod friction;
pub mod kernel;
pub mod lanes;
pub mod load;
pub mod model;
pub mod models;
pub mod operating;
pub mod params;
pub mod patch;
pub mod pressure;
pub mod quadrature;
pub mod regions;
pub mod saturation;
pub mod scalar;
#[cfg(feature = "simd")]
pub mod simd;
pub mod slip;
pub mod sweep;
pub mod traction;
pub mod transient;
pub mod wheel;

pub use batch::{EvaluateSlices, Isa};
pub use conventions::Convention;
pub use engine::{ContactPatchModel, PressureDistribution};
pub use error::{BatchError, DomainError, Error};
pub use kernel::{Forces, Given, Kernel};
pub use load::{LoadDependence, LoadPoint, LoadScaling, LoadTable};
pub use model::{ClosedForm, ContactModel, SpeedDependentFriction, TractionModel};
pub use models::types::*;
pub use models::{AnyModel, ModelName, UnknownModel, MODEL_NAMES};
pub use operating::OperatingPoint;
pub use params::{Param, TireData, TireParams, TireValues};
pub use patch::{PatchPoint, Region};
pub use pressure::{AdhesionLimit, Pressure};
pub use saturation::{evaluate_saturating, Clamped};
pub use scalar::Scalar;
pub use slip::Slip;
pub use traction::{Traction, TractionMode};
pub use transient::{LowSpeed, Relaxation, RelaxationLengths, TransientSlip, Wheel, WheelStep};
pub use wheel::{BodySlip, Direction, WheelMotion, WheelPoint};

/// Largest magnitude accepted for any parameter or operating input (and the reciprocal
/// of the smallest positive parameter). Keeps every closed form far from overflow;
/// no physical tire comes near it.
pub const MAX_MAGNITUDE: f64 = 1e100;
