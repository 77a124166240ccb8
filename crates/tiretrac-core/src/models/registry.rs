//! The machinery behind the model registry: [`model_registry!`](crate::model_registry)
//! turns the registry lines of [`for_each_model!`](crate::for_each_model) into
//! [`ModelName`](crate::ModelName), [`AnyModel`](crate::AnyModel) and
//! [`MODEL_NAMES`](crate::MODEL_NAMES), and [`name_matches`] is how names are compared.
//!
//! A registry line reads
//!
//! ```text
//! /// Doc comment: the model in one paragraph (rustdoc of the variants, Python docstring).
//! Variant(path::to::Model [, option: OptionType = default]*) "Report name" [| "alias"]*
//!     = |tire| <expression building the model from `tire` and the options>;
//! ```
//!
//! `Variant` names the variant of `AnyModel` and `ModelName` and the Python class; the
//! model type's `NAME` const is its registry name. The report name and the aliases are
//! accepted by `ModelName::from_str` besides the registry name. Each `option` is a
//! constructor argument after the tire (the Python class takes it as a keyword);
//! construction by name uses its `default`.
//!
//! The macros are exported so that code outside the core can expand the same lines: the
//! Python bindings derive their classes from [`for_each_model!`](crate::for_each_model),
//! and a crate may expand [`model_registry!`](crate::model_registry) with the core's lines
//! plus lines of its own models to get an `AnyModel` of its own (see
//! `docs/adding-a-model.md`).

use core::fmt;

/// Whether `given` names `name`: equal up to ASCII case, with `-`, `_` and spaces
/// counted as the same separator, so `"HSRI-NBS-I"`, `"hsri_nbs_i"` and `"hsri nbs i"`
/// all name the alias `"HSRI-NBS-I"`.
#[must_use]
pub fn name_matches(given: &str, name: &str) -> bool {
    fn norm(b: u8) -> u8 {
        match b {
            b'-' | b' ' => b'_',
            _ => b.to_ascii_lowercase(),
        }
    }
    given.len() == name.len()
        && given
            .bytes()
            .zip(name.bytes())
            .all(|(a, b)| norm(a) == norm(b))
}

/// The error of parsing a model name that names no registered model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnknownModel {
    known: &'static [&'static str],
}

impl UnknownModel {
    /// The error for a registry whose names are `known`.
    #[must_use]
    pub const fn new(known: &'static [&'static str]) -> Self {
        Self { known }
    }

    /// The registry names that would have been accepted (aliases aside).
    #[must_use]
    pub const fn known(&self) -> &'static [&'static str] {
        self.known
    }
}

impl fmt::Display for UnknownModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown model; known models: ")?;
        for (i, name) in self.known.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(name)?;
        }
        Ok(())
    }
}

#[cfg(feature = "std")]
impl std::error::Error for UnknownModel {}

#[cfg(feature = "std")]
extern crate std;

/// Expands registry lines (see the [module documentation](crate::models::registry)) into
/// the registry types, in the module where it is invoked:
///
/// - `ModelName`: one fieldless variant per line, with `ALL`, `as_str` (the registry
///   name), `report_name`, `aliases`, `build`, `Display` and `FromStr` (registry name,
///   report name or alias, compared by [`name_matches`](crate::models::registry::name_matches));
/// - `AnyModel`: one variant per line holding the model, `From` each model type,
///   `new(ModelName, tire)`, `from_name`, `model_name`, and `TractionModel` by dispatch
///   to the model (once per call, so hot paths are monomorphised);
/// - `MODEL_NAMES`: the registry names in line order.
///
/// The core invokes it once with its own lines through
/// [`for_each_model!`](crate::for_each_model); another crate can do the same with extra
/// lines appended:
///
/// ```
/// mod dummy {
///     use tiretrac_core::{Error, OperatingPoint, types::patch::PatchPoint, types::slip::Slip, TireParams};
///     use tiretrac_core::{HsriNbs2, Traction, TractionModel};
///
///     /// HSRI-NBS-II under another name.
///     #[derive(Debug, Clone, Copy, PartialEq)]
///     pub struct Dummy(pub HsriNbs2);
///
///     impl Dummy {
///         /// Registry name.
///         pub const NAME: &'static str = "dummy";
///     }
///
///     impl TractionModel for Dummy {
///         fn name(&self) -> &'static str { Self::NAME }
///         fn tire(&self) -> &TireParams { self.0.tire() }
///         fn has_aligning_moment(&self) -> bool { true }
///         fn with_tire(&self, tire: TireParams) -> Self { Self(self.0.with_tire(tire)) }
///         fn evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error> {
///             self.0.evaluate_unchecked(op, slip)
///         }
///         fn field_unchecked(
///             &self,
///             op: &OperatingPoint,
///             slip: &Slip,
///             xi: f64,
///         ) -> Result<PatchPoint, Error> {
///             self.0.field_unchecked(op, slip, xi)
///         }
///     }
/// }
///
/// macro_rules! with_dummy {
///     ($($core_lines:tt)*) => {
///         tiretrac_core::model_registry! {
///             $($core_lines)*
///             /// The dummy model.
///             Dummy(dummy::Dummy) "Dummy model" = |tire| dummy::Dummy(tiretrac_core::HsriNbs2::new(tire));
///         }
///     };
/// }
/// tiretrac_core::for_each_model!(with_dummy);
///
/// assert_eq!(MODEL_NAMES.last(), Some(&"dummy"));
/// let m = AnyModel::from_name("DUMMY MODEL", tiretrac_core::TireParams::fr70_14());
/// assert_eq!(m.map(|m| m.model_name()), Some(ModelName::Dummy));
/// assert_eq!("hsri-nbs-ii".parse(), Ok(ModelName::HsriNbs2));
/// ```
#[macro_export]
macro_rules! model_registry {
    // `AnyModel` dispatch inside the core: `match any { AnyModel::V(m) => expr, ... }`.
    (@dispatch ($any:expr, $m:ident => $e:expr)
        $(
            $(#[$attr:meta])*
            $variant:ident($model:path $(, $opt:ident : $opt_ty:ty = $default:expr)* $(,)?)
                $report:literal $(| $alias:literal)*
                = |$tire:ident| $build:expr;
        )*
    ) => {
        match $any {
            $(AnyModel::$variant($m) => $e,)*
        }
    };
    // The model types, re-exported where invoked.
    (@reexport
        $(
            $(#[$attr:meta])*
            $variant:ident($model:path $(, $opt:ident : $opt_ty:ty = $default:expr)* $(,)?)
                $report:literal $(| $alias:literal)*
                = |$tire:ident| $build:expr;
        )*
    ) => {
        $(pub use $model;)*
    };
    (
        $(
            $(#[$attr:meta])*
            $variant:ident($model:path $(, $opt:ident : $opt_ty:ty = $default:expr)* $(,)?)
                $report:literal $(| $alias:literal)*
                = |$tire:ident| $build:expr;
        )*
    ) => {
        /// Registry names of all models (each model type's `NAME`), in registry order.
        pub const MODEL_NAMES: &[&str] = &[$(<$model>::NAME),*];

        /// The name of a registered model, without parameters. Parsed (`FromStr`) from
        /// its registry name, its report name or an alias, ignoring ASCII case and
        /// treating `-`, `_` and spaces alike; displayed as its registry name.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[non_exhaustive]
        pub enum ModelName {
            $(
                $(#[$attr])*
                $variant,
            )*
        }

        impl ModelName {
            /// Every registered model, in registry order (the order of `MODEL_NAMES`).
            pub const ALL: &'static [ModelName] = &[$(ModelName::$variant),*];

            /// Registry name, e.g. `"hsri_nbs_1"` (the model type's `NAME`).
            #[must_use]
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(ModelName::$variant => <$model>::NAME,)*
                }
            }

            /// The model's name in the report, e.g. `"HSRI-NBS-I"`.
            #[must_use]
            pub const fn report_name(self) -> &'static str {
                match self {
                    $(ModelName::$variant => $report,)*
                }
            }

            /// Further names accepted by `FromStr` (besides the registry and report
            /// names).
            #[must_use]
            pub const fn aliases(self) -> &'static [&'static str] {
                match self {
                    $(ModelName::$variant => &[$($alias),*],)*
                }
            }

            /// Whether `name` names this model (registry name, report name or alias).
            #[must_use]
            pub fn is_named(self, name: &str) -> bool {
                use $crate::models::registry::name_matches;
                name_matches(name, self.as_str())
                    || name_matches(name, self.report_name())
                    || self.aliases().iter().any(|a| name_matches(name, a))
            }

            /// The model for `tire`, with every constructor option at its default.
            #[must_use]
            pub fn build(self, tire: $crate::TireParams) -> AnyModel {
                match self {
                    $(ModelName::$variant => {
                        let $tire = tire;
                        $(let $opt: $opt_ty = $default;)*
                        AnyModel::$variant($build)
                    })*
                }
            }
        }

        impl ::core::fmt::Display for ModelName {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl ::core::str::FromStr for ModelName {
            type Err = $crate::models::registry::UnknownModel;

            fn from_str(s: &str) -> ::core::result::Result<Self, Self::Err> {
                ModelName::ALL
                    .iter()
                    .copied()
                    .find(|m| m.is_named(s))
                    .ok_or($crate::models::registry::UnknownModel::new(MODEL_NAMES))
            }
        }

        /// Any one of the registered models, for code that picks a model at run time
        /// (CLI, Python, comparisons). Built by name with [`AnyModel::from_name`] or
        /// [`ModelName::build`], or from a model with `From`.
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[non_exhaustive]
        // An explicit tag byte: the dispatch of every call reads it and jumps (without
        // it the tag hides in a niche of a model's option and is decoded on each call).
        #[repr(u8)]
        pub enum AnyModel {
            $(
                $(#[$attr])*
                $variant($model),
            )*
        }

        $(
            impl ::core::convert::From<$model> for AnyModel {
                fn from(m: $model) -> Self {
                    AnyModel::$variant(m)
                }
            }
        )*

        impl AnyModel {
            /// The model `name` for `tire`, with every constructor option at its default.
            #[must_use]
            pub fn new(name: ModelName, tire: $crate::TireParams) -> Self {
                name.build(tire)
            }

            /// The model named `name` (registry name, report name or alias, see
            /// [`ModelName`]) for `tire`, or `None` when no model has that name.
            #[must_use]
            pub fn from_name(name: &str, tire: $crate::TireParams) -> ::core::option::Option<Self> {
                name.parse::<ModelName>().ok().map(|n| n.build(tire))
            }

            /// Which model this is.
            #[must_use]
            pub const fn model_name(&self) -> ModelName {
                match self {
                    $(AnyModel::$variant(_) => ModelName::$variant,)*
                }
            }
        }

        impl $crate::TractionModel for AnyModel {
            fn name(&self) -> &'static str {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::name(m),)* }
            }
            fn tire(&self) -> &$crate::TireParams {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::tire(m),)* }
            }
            fn has_aligning_moment(&self) -> bool {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::has_aligning_moment(m),)* }
            }
            fn with_tire(&self, tire: $crate::TireParams) -> Self {
                match self {
                    $(AnyModel::$variant(m) => AnyModel::$variant($crate::TractionModel::with_tire(m, tire)),)*
                }
            }
            fn evaluate_slices_with(
                &self,
                inputs: &$crate::batch::Inputs<'_>,
                out: &mut $crate::batch::Outputs<'_>,
                on_invalid: $crate::batch::OnInvalid,
                isa: $crate::batch::Isa,
            ) -> ::core::result::Result<$crate::batch::BatchSummary, $crate::types::error::BatchError> {
                // A run-time choice of model dispatches once per batch, then runs the
                // concrete model's monomorphised loop.
                match self {
                    $(AnyModel::$variant(m) => $crate::TractionModel::evaluate_slices_with(m, inputs, out, on_invalid, isa),)*
                }
            }
            fn evaluate_ranged_into(
                &self,
                laws: &$crate::types::range::RangeLaws,
                ops: &[$crate::OperatingPoint],
                out: &mut [::core::result::Result<$crate::Traction, $crate::Error>],
            ) -> ::core::result::Result<(), $crate::BatchError> {
                match self {
                    $(AnyModel::$variant(m) => $crate::TractionModel::evaluate_ranged_into(m, laws, ops, out),)*
                }
            }
            fn evaluate_unchecked(
                &self,
                op: &$crate::OperatingPoint,
                slip: &$crate::types::slip::Slip,
            ) -> ::core::result::Result<$crate::Traction, $crate::Error> {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::evaluate_unchecked(m, op, slip),)* }
            }
            fn field_unchecked(
                &self,
                op: &$crate::OperatingPoint,
                slip: &$crate::types::slip::Slip,
                xi: f64,
            ) -> ::core::result::Result<$crate::types::patch::PatchPoint, $crate::Error> {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::field_unchecked(m, op, slip, xi),)* }
            }
            fn carcass(&self) -> $crate::contact::regions::Carcass {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::carcass(m),)* }
            }
            // Hot path: dispatch once, then the concrete model's checked evaluation, one
            // function per model (so each saves only the registers its own kernel
            // uses, and the dispatch itself is small enough to inline into a caller).
            #[inline]
            fn evaluate(
                &self,
                op: &$crate::OperatingPoint,
            ) -> ::core::result::Result<$crate::Traction, $crate::Error> {
                #[inline(never)]
                fn checked<M: $crate::TractionModel>(
                    m: &M,
                    op: &$crate::OperatingPoint,
                ) -> ::core::result::Result<$crate::Traction, $crate::Error> {
                    $crate::TractionModel::evaluate(m, op)
                }
                match self { $(AnyModel::$variant(m) => checked(m, op),)* }
            }
            // Many points: dispatch once, then the concrete model's loop.
            fn evaluate_into(
                &self,
                ops: &[$crate::OperatingPoint],
                out: &mut [$crate::Traction],
            ) -> ::core::result::Result<(), $crate::BatchError> {
                match self { $(AnyModel::$variant(m) => $crate::TractionModel::evaluate_into(m, ops, out),)* }
            }
        }
    };
}
