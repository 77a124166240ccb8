//! The traction models, one file each, and their registry ([`for_each_model!`](crate::for_each_model)),
//! from which [`AnyModel`], [`ModelName`] and [`MODEL_NAMES`] are generated.

pub mod goodyear;
pub mod hsri_nbs_1;
pub mod hsri_nbs_2;
pub mod hsri_nbs_3;
pub mod sakai;

pub mod model;
pub mod registry;

pub use registry::{name_matches, UnknownModel};

use crate::batch::lanes;

/// The model registry: one line per model, in the report's order of presentation.
///
/// `for_each_model!(callback)` expands to `callback! { <the registry lines> }`, and
/// `for_each_model!(callback, tokens...)` to `callback! { tokens... <the lines> }`.
/// [`model_registry!`](crate::model_registry) turns the lines into [`AnyModel`],
/// [`ModelName`] and [`MODEL_NAMES`] (its documentation gives the line syntax); the
/// Python bindings turn them into the model classes and `tiretrac.MODELS`; the tests
/// and benchmarks iterate [`MODEL_NAMES`]. Adding a model is its file, its `pub mod`
/// line above and one line here (`docs/adding-a-model.md`).
#[macro_export]
macro_rules! for_each_model {
    ($($callback:tt)::+ $(, $($prefix:tt)*)?) => {
        $($callback)::+! {
            $($($prefix)*)?
            /// HSRI-NBS-I (Dugoff, Fancher & Segel 1970; report pp. 21-26): uniform pressure,
            /// one friction coefficient ``mu = mu0 (1 - As Vs)``, sliding-region displacement
            /// frozen at its adhesion-limit value, no transition region, rigid wheel. It
            /// defines no aligning moment (``mz`` is ``None``).
            HsriNbs1($crate::models::hsri_nbs_1::HsriNbs1) "HSRI-NBS-I"
                = |tire| $crate::models::hsri_nbs_1::HsriNbs1::new(tire);
            /// HSRI-NBS-II (report pp. 26-43): uniform pressure, static ``mu0`` up to the
            /// adhesion limit and dynamic ``mu = mu0 (1 - As Vs)`` in sliding (opposing the
            /// sliding velocity), a linear transition region between them (the triangle
            /// construction of Figures 9-12), carcass springs ``Kx``, ``Ky`` in the aligning
            /// moment.
            HsriNbs2($crate::models::hsri_nbs_2::HsriNbs2) "HSRI-NBS-II"
                = |tire| $crate::models::hsri_nbs_2::HsriNbs2::new(tire);
            /// Goodyear (Livingston & Brown 1970; report pp. 44-54): shear stress everywhere
            /// opposing the slip-modulus vector, constant friction ``mu0``, parabolic pressure
            /// (``pressure="parabolic"``, the default) or uniform (``pressure="uniform"``, then
            /// equal to HSRI-NBS-I with ``As = 0``), rigid carcass. ``mz`` is the integral of
            /// the model's own fields in every mode (the report's printed eq. 94 is only valid
            /// while an adhesion region exists).
            Goodyear(
                $crate::models::goodyear::Goodyear,
                pressure: $crate::Pressure = $crate::models::goodyear::Goodyear::DEFAULT_PRESSURE,
            ) "Goodyear"
                = |tire| $crate::models::goodyear::Goodyear::with_pressure(tire, pressure);
            /// Sakai (1969; report pp. 55-68): effective tractive effort ``qt = qx sec(alpha)``
            /// raising the lateral adhesion stress, parabolic pressure, orthotropic sliding
            /// friction ``mu_x``, ``mu_y`` opposing the sliding velocity, rigid tread base on
            /// ``Ky``; the moment uses the simplified displacements of Figure 21.
            Sakai($crate::models::sakai::Sakai) "Sakai"
                = |tire| $crate::models::sakai::Sakai::new(tire);
            /// HSRI-NBS-III (report pp. 69-76): HSRI-NBS-II with the parabolic pressure
            /// distribution and a parabolic transition region (the lost eq. 120-123
            /// reconstructed, see ``docs/derivations/05-hsri-nbs-3.md``).
            HsriNbs3($crate::models::hsri_nbs_3::HsriNbs3) "HSRI-NBS-III"
                = |tire| $crate::models::hsri_nbs_3::HsriNbs3::new(tire);
        }
    };
}

crate::for_each_model!(crate::model_registry);

/// The model types of the registry, re-exported at the crate root.
pub mod types {
    crate::for_each_model!(crate::model_registry, @reexport);
}
pub use types::*;

/// `dispatch!(any_model, m => expr)`: evaluates `expr` with `m` bound to the concrete
/// model, so that hot paths are monomorphised. One arm per registered model. (Used by
/// the `simd` feature.)
#[allow(unused_macros)]
macro_rules! dispatch {
    ($any:expr, $m:ident => $e:expr) => {
        $crate::for_each_model!($crate::model_registry, @dispatch ($any, $m => $e))
    };
}
#[allow(unused_imports)]
pub(crate) use dispatch;

impl AnyModel {
    /// The slice API through the model's lane kernel at width `N` (for measuring lane
    /// widths), compiled for the caller's target features: the same inputs, outputs,
    /// policy, errors and bit-identical results as
    /// [`evaluate_slices`](crate::TractionModel::evaluate_slices), except that without an
    /// `mz` output no moment is computed.
    ///
    /// # Errors
    /// As [`TractionModel::evaluate_slices`](crate::TractionModel::evaluate_slices).
    #[inline(always)]
    pub fn evaluate_slices_lanes<const N: usize>(
        &self,
        inputs: &crate::batch::Inputs<'_>,
        out: &mut crate::batch::Outputs<'_>,
        on_invalid: crate::batch::OnInvalid,
    ) -> Result<crate::batch::BatchSummary, crate::types::error::BatchError> {
        dispatch!(self, m => lanes::evaluate_slices_lanes::<_, N>(m, inputs, out, on_invalid))
    }
}

impl crate::contact::model::Kernel for AnyModel {
    #[inline]
    fn forces_with<
        T: crate::num::scalar::Scalar,
        P: crate::types::params::TireValues<T>,
        const MOMENT: bool,
    >(
        &self,
        at: crate::contact::model::Given<'_, T, P>,
    ) -> crate::contact::model::Forces<T> {
        dispatch!(self, m => m.forces_with::<T, P, MOMENT>(at))
    }

    #[inline]
    fn contact_composition(
        &self,
    ) -> (
        crate::contact::composition::Composition,
        crate::contact::pressure::Pressure,
    ) {
        dispatch!(self, m => m.contact_composition())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Pressure, TireParams, TractionModel};

    #[test]
    fn names_come_from_the_model_types_in_registry_order() {
        // The report's five, in its order, first (models added later follow them).
        assert_eq!(
            MODEL_NAMES[..5],
            [
                "hsri_nbs_1",
                "hsri_nbs_2",
                "goodyear",
                "sakai",
                "hsri_nbs_3"
            ]
        );
        assert_eq!(ModelName::ALL.len(), MODEL_NAMES.len());
        for (n, name) in ModelName::ALL.iter().zip(MODEL_NAMES) {
            assert_eq!(n.as_str(), *name);
            assert_eq!(n.to_string(), *name);
            let m = n.build(TireParams::fr70_14());
            assert_eq!(m.name(), *name);
            assert_eq!(m.model_name(), *n);
            assert_eq!(AnyModel::new(*n, TireParams::fr70_14()), m);
        }
    }

    #[test]
    fn report_names_and_spellings_parse() {
        let cases = [
            ("HSRI-NBS-I", ModelName::HsriNbs1),
            ("hsri_nbs_1", ModelName::HsriNbs1),
            ("HSRI-NBS-1", ModelName::HsriNbs1),
            ("hsri nbs i", ModelName::HsriNbs1),
            ("HSRI-NBS-II", ModelName::HsriNbs2),
            ("Goodyear", ModelName::Goodyear),
            ("GOODYEAR", ModelName::Goodyear),
            ("Sakai", ModelName::Sakai),
            ("HSRI-NBS-III", ModelName::HsriNbs3),
            ("hsri_nbs_3", ModelName::HsriNbs3),
        ];
        for (s, want) in cases {
            assert_eq!(s.parse::<ModelName>(), Ok(want), "{s}");
            let m = AnyModel::from_name(s, TireParams::fr70_14()).map(|m| m.model_name());
            assert_eq!(m, Some(want), "{s}");
        }
        for s in [
            "",
            "hsri_nbs",
            "hsri_nbs_4",
            "HSRI-NBS-IV",
            "goodyear ",
            "sakai2",
        ] {
            let e = s.parse::<ModelName>().unwrap_err();
            assert_eq!(e.known(), MODEL_NAMES);
            let known = MODEL_NAMES.join(", ");
            assert_eq!(
                e.to_string(),
                format!("unknown model; known models: {known}")
            );
            assert!(known.starts_with("hsri_nbs_1, hsri_nbs_2, goodyear, sakai, hsri_nbs_3"));
            assert!(AnyModel::from_name(s, TireParams::fr70_14()).is_none());
        }
    }

    #[test]
    fn no_two_models_share_a_name() {
        let names = |m: ModelName| {
            [m.as_str(), m.report_name()]
                .into_iter()
                .chain(m.aliases().iter().copied())
        };
        for a in ModelName::ALL {
            assert!(a
                .as_str()
                .bytes()
                .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_'));
            for b in ModelName::ALL.iter().filter(|b| *b != a) {
                for x in names(*a) {
                    assert!(!b.is_named(x), "{x} names both {a} and {b}");
                }
            }
        }
    }

    #[test]
    fn build_by_name_uses_the_option_defaults() {
        let tire = TireParams::fr70_14();
        assert_eq!(
            ModelName::Goodyear.build(tire),
            AnyModel::Goodyear(Goodyear::with_pressure(tire, Pressure::Parabolic))
        );
        assert_eq!(
            AnyModel::from(Sakai::new(tire)),
            AnyModel::new(ModelName::Sakai, tire)
        );
    }

    #[test]
    fn name_matching() {
        assert!(name_matches("A-b c_d", "a_B-c d"));
        assert!(!name_matches("ab", "abc"));
        assert!(!name_matches("a.b", "a_b"));
    }
}
