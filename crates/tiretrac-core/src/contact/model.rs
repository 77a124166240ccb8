//! The trait a model author implements: a [`ContactModel`] names its model and builds
//! its contact from the slip state, written once for any number type, so that one
//! description serves evaluation (`f64`), many points at once (lanes) and exact
//! derivatives (dual numbers); its input ([`Given`]) and its result ([`Forces`]).

use crate::contact::composition::Composition;
use crate::contact::pressure::Pressure;
use crate::contact::regions::{Carcass, Contact, Regions};
use crate::num::scalar::Scalar;
use crate::types::params::{TireParams, TireValues};
use crate::types::slip::Slip;
use crate::types::traction::{Traction, TractionMode};

/// Forces, moment and region limits of one evaluation, in the kernels' number type `T`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces<T = f64> {
    /// `Fx` \[force\].
    pub fx: T,
    /// `Fy` \[force\].
    pub fy: T,
    /// `Mz` [force x length]; `None` for a model without an aligning moment.
    pub mz: Option<T>,
    /// `xi_a / L` [-].
    pub adhesion_limit: T,
    /// `xi_s / L` [-] (equal to `adhesion_limit` without a transition region).
    pub transition_limit: T,
}

impl Forces<f64> {
    /// The [`Traction`] of these forces, with the mode of the limits.
    #[inline(always)]
    #[must_use]
    pub fn traction(self) -> Traction {
        Traction {
            fx: self.fx,
            fy: self.fy,
            mz: self.mz,
            adhesion_limit: self.adhesion_limit,
            transition_limit: self.transition_limit,
            mode: TractionMode::from_limits(self.adhesion_limit, self.transition_limit),
        }
    }
}

/// What a kernel evaluates at, in its number type `T`: the tire values, the slip state
/// (from [`Slip::of`]`(sx, alpha, tire)`), the load `fz` \[force\] (`> 0`) and the
/// travel speed `v` [length/time].
#[derive(Debug)]
pub struct Given<'a, T = f64, P = TireParams> {
    /// The tire values (parameters, possibly carrying derivatives).
    pub tire: &'a P,
    /// The slip state.
    pub slip: &'a Slip<T>,
    /// `Fz` \[force\], `> 0`.
    pub fz: T,
    /// `V` [length/time].
    pub v: T,
}

impl<T: Copy, P> Clone for Given<'_, T, P> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Copy, P> Copy for Given<'_, T, P> {}

/// The pieces of a model built from contact regions: its name and its contact from the
/// slip state ([`Contact`]: regions with their fields and integrals, pressure, limits),
/// written once for any number type, and its carcass.
/// [`ClosedForm`](crate::ClosedForm)`<M>` is the model for one tire;
/// [`TractionModel`](crate::TractionModel) follows for it: the kernel sums the regions' integrals and adds the carcass term, the patch fields are the
/// field of the region that holds `xi`, and the checked, slice and SIMD evaluations are
/// provided on top. The five models of the report are contact models.
pub trait ContactModel: Copy {
    /// Registry name, e.g. `"hsri_nbs_1"`.
    const NAME: &'static str;
    /// What the model is composed of besides its pressure: friction laws, sliding and
    /// transition stresses, adhesion stress, moment displacements and carcass term.
    const COMPOSITION: Composition;
    /// Whether the model defines an aligning moment (that of its composition: without
    /// one, `Traction::mz` is `None` and there is no carcass term).
    const ALIGNING_MOMENT: bool = Self::COMPOSITION.has_aligning_moment();
    /// The model's pressure distribution along the contact length (by default).
    const PRESSURE: Pressure;

    /// The model's pressure distribution along the contact length:
    /// [`PRESSURE`](ContactModel::PRESSURE) unless an option chooses another.
    #[inline(always)]
    fn pressure(&self) -> Pressure {
        Self::PRESSURE
    }

    /// The model's carcass (eq. 23-26) for the tire values `tire`; by default that of
    /// its composition ([`Composition::carcass`]). Used only by a model with an aligning
    /// moment.
    #[inline(always)]
    fn carcass<T: Scalar>(&self, tire: &impl TireValues<T>) -> Carcass<T> {
        Self::COMPOSITION.carcass(tire)
    }

    /// The contact at `at`, unchecked (as [`TractionModel::evaluate_unchecked`](crate::TractionModel::evaluate_unchecked)).
    fn contact<T: Scalar, P: TireValues<T>>(
        &self,
        at: Given<'_, T, P>,
    ) -> Contact<impl Regions<T>, T>;
}

/// A model whose forces the crate's generic paths compute in any number type: the
/// lane kernels of the slice API (`Lanes<N>`) and the exact derivatives (dual numbers).
/// Implemented by the contact models ([`ClosedForm`](crate::ClosedForm)) and the
/// run-time choice among them ([`AnyModel`](crate::AnyModel)).
pub(crate) trait Kernel {
    /// Forces, limits and, with `MOMENT`, the moment at `at`.
    ///
    /// Without `MOMENT` only what the forces need is computed: no moment term of any
    /// region, no carcass term, and `mz` is `None`. The forces and limits are the same
    /// bits either way.
    fn forces_with<T: Scalar, P: TireValues<T>, const MOMENT: bool>(
        &self,
        at: Given<'_, T, P>,
    ) -> Forces<T>;

    /// The composition and pressure of the model's contact.
    fn contact_composition(&self) -> (Composition, Pressure);

    /// Forces, moment and limits at `at`: [`forces_with`](Kernel::forces_with) with the
    /// moment.
    #[cfg(any(test, feature = "derivatives"))]
    #[inline(always)]
    fn forces<T: Scalar, P: TireValues<T>>(&self, at: Given<'_, T, P>) -> Forces<T> {
        self.forces_with::<T, P, true>(at)
    }
}
