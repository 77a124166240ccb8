//! The trait every traction model implements.

use crate::batch::{self, BatchSummary, Inputs, Isa, OnInvalid, Outputs, PointKernel};
use crate::contact::composition::Composition;
use crate::contact::model::{ContactModel, Forces, Given, Kernel};
use crate::contact::pressure::{AdhesionLimit, Pressure};
use crate::contact::regions::transition::ThreeRegions;
use crate::contact::regions::{Carcass, Contact, Regions};
use crate::num::scalar::Scalar;
use crate::num::trig::sin_cos_half_pi;
use crate::types::error::{overflow, BatchError, DomainError, Error};
use crate::types::operating::{in_domain_with_contact, OperatingPoint};
use crate::types::params::{TireParams, TireValues};
use crate::types::patch::{PatchPoint, Region};
use crate::types::range::RangeLaws;
use crate::types::slip::Slip;
use crate::types::traction::Traction;

/// A tire traction model: tire parameters in, forces, moment, limits and mode out.
///
/// A model implements its metadata and its kernel from the slip state:
/// [`evaluate_unchecked`](TractionModel::evaluate_unchecked) (forces, moment, limits)
/// and [`field_unchecked`](TractionModel::field_unchecked) (the contact-patch fields).
/// The provided [`evaluate`](TractionModel::evaluate) and
/// [`patch`](TractionModel::patch) check the domain, handle the wheel off the ground and
/// turn a result beyond the floating-point range into an error, so every model shares
/// one domain and one error behaviour. Many points at once: the slice API
/// ([`evaluate_slices`](TractionModel::evaluate_slices)), provided for every model.
pub trait TractionModel {
    /// Registry name, e.g. `"hsri_nbs_1"`.
    fn name(&self) -> &'static str;

    /// The tire parameters the model was built with.
    fn tire(&self) -> &TireParams;

    /// Whether the model defines an aligning moment (`Traction::mz` is `Some`).
    fn has_aligning_moment(&self) -> bool;

    /// The same model with the same options for another tire (e.g. parameters that
    /// depend on the load, rebuilt every simulation step).
    #[must_use]
    fn with_tire(&self, tire: TireParams) -> Self
    where
        Self: Sized;

    /// The kernel, **unchecked**: forces, moment, limits and mode at `op` with
    /// `slip = Slip::new(op, self.tire())` (possibly computed beforehand, e.g. four
    /// points at a time by a SIMD batch, whose trigonometry may differ from
    /// [`Slip::new`]'s by rounding).
    ///
    /// Requires `op` inside the common domain (see [`OperatingPoint::check`]) with
    /// `op.fz > 0`; elsewhere the result is unspecified (but no panic). Call
    /// [`evaluate`](TractionModel::evaluate) instead unless the point is known valid.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] where the model itself is undefined.
    fn evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error>;

    /// The contact-patch fields at `xi` \[length\], **unchecked**: requires what
    /// [`evaluate_unchecked`](TractionModel::evaluate_unchecked) requires and
    /// `0 <= xi <= L`. Integrating them over the contact length gives its forces and
    /// the tread part of its moment.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] where the model itself is undefined.
    fn field_unchecked(
        &self,
        op: &OperatingPoint,
        slip: &Slip,
        xi: f64,
    ) -> Result<PatchPoint, Error>;

    /// The model's carcass (eq. 23-26): by default the translating springs `Kx`, `Ky`
    /// of the tire; a model with another carcass (rigid, Sakai's rigid beam) says so
    /// here, and builds its contact with it.
    #[inline]
    fn carcass(&self) -> Carcass {
        Carcass::of_tire(self.tire())
    }

    /// The carcass-translation part of this model's aligning moment for the forces
    /// `fx`, `fy`: [`carcass`](TractionModel::carcass)'s
    /// [`moment`](Carcass::moment), `Fx Fy (1/Kx - 1/Ky)` for springs, 0 for a rigid
    /// carcass. The model's `Traction::mz` is the integral of
    /// [`field_unchecked`](TractionModel::field_unchecked)'s
    /// [`moment_density`](PatchPoint::moment_density) plus this term.
    #[inline]
    fn carcass_moment(&self, fx: f64, fy: f64) -> f64 {
        self.carcass().moment(fx, fy)
    }

    /// Forces, moment, limits and mode at `op`, checked.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] naming the model when `op` is outside the common domain
    /// (see [`OperatingPoint`]), where the model is undefined, or when a result is
    /// beyond the floating-point range ([`DomainError::Overflow`]).
    // Always inlined: the body is a few comparisons around the kernel, and inlining it
    // lets a caller's loop keep the result in registers.
    #[inline(always)]
    fn evaluate(&self, op: &OperatingPoint) -> Result<Traction, Error> {
        let (sx, alpha, fz, v) = (op.sx, op.alpha, op.fz, op.v);
        // One test for the common case, inside the domain and on the ground; the rest
        // (the wheel off the ground, every domain error) out of line.
        if !(in_domain_with_contact(sx, alpha, fz, v) & op.is_plain()) {
            return outside_or_off_ground(self, op);
        }
        // `Slip::new` without its test of the slip-angle range: the domain test has made
        // `|alpha| < 90 deg`, where `sin_cos` is `sin_cos_half_pi`.
        let (sin_alpha, cos_alpha) = sin_cos_half_pi(alpha);
        let slip = Slip::from_trig(sx, sin_alpha, cos_alpha, self.tire());
        let t = self.evaluate_unchecked(op, &slip)?;
        if t.is_finite() {
            Ok(t)
        } else {
            Err(overflow(self.name()))
        }
    }

    /// The contact-patch fields at `xi` \[length\], checked; outside `0..=L` (or with
    /// `Fz = 0`) the point is [`PatchPoint::outside`].
    ///
    /// # Errors
    /// As [`evaluate`](TractionModel::evaluate); also when `xi` is not finite.
    fn patch(&self, op: &OperatingPoint, xi: f64) -> Result<PatchPoint, Error> {
        op.check(self.name())?;
        if !xi.is_finite() {
            return Err(Error::OutOfDomain {
                model: self.name(),
                reason: DomainError::NonFinite("xi"),
            });
        }
        if op.fz == 0.0 || !(0.0..=self.tire().contact_length()).contains(&xi) {
            return Ok(PatchPoint::outside(xi));
        }
        let p = self.field_unchecked(op, &Slip::new(op, self.tire()), xi)?;
        if [p.pressure, p.qx, p.qy, p.u, p.v]
            .iter()
            .all(|x| x.is_finite())
        {
            Ok(p)
        } else {
            Err(overflow(self.name()))
        }
    }

    /// [`evaluate`](TractionModel::evaluate) every point of `ops` into `out` (same
    /// length), without allocating.
    ///
    /// # Errors
    /// [`BatchError::LengthMismatch`] when the lengths differ (nothing is written), or
    /// the first failing point as [`BatchError::Point`]; points before it are written.
    fn evaluate_into(
        &self,
        ops: &[OperatingPoint],
        out: &mut [Traction],
    ) -> Result<(), BatchError> {
        batch::length_check(ops.len(), out.len())?;
        for (index, (op, slot)) in ops.iter().zip(out.iter_mut()).enumerate() {
            *slot = self
                .evaluate(op)
                .map_err(|error| BatchError::Point { index, error })?;
        }
        Ok(())
    }

    /// Evaluate a batch of structure-of-arrays inputs into caller-provided output
    /// slices, without allocating; every point is evaluated as by
    /// [`evaluate`](TractionModel::evaluate) (bit-identical results), with the kernel
    /// [`Isa::detected`] chooses for this CPU (see the [`batch`] module).
    ///
    /// # Errors
    /// [`BatchError::LengthMismatch`] when a slice's length differs from the batch
    /// length ([`batch::check_lengths`]; nothing is written); under [`OnInvalid::Stop`] the first invalid point as
    /// [`BatchError::Point`] (points before it are written).
    #[inline]
    fn evaluate_slices(
        &self,
        inputs: &Inputs<'_>,
        out: &mut Outputs<'_>,
        on_invalid: OnInvalid,
    ) -> Result<BatchSummary, BatchError> {
        self.evaluate_slices_with(inputs, out, on_invalid, Isa::detected())
    }

    /// As [`evaluate_slices`](Self::evaluate_slices) with the kernel `isa`, or the
    /// widest available one narrower than it ([`Isa::or_narrower`]). Same values, bit
    /// for bit, and same errors whatever the kernel. By default the scalar block
    /// kernel; the contact models of the registry provide the data-parallel lane
    /// kernels.
    ///
    /// # Errors
    /// As [`evaluate_slices`](Self::evaluate_slices).
    fn evaluate_slices_with(
        &self,
        inputs: &Inputs<'_>,
        out: &mut Outputs<'_>,
        on_invalid: OnInvalid,
        isa: Isa,
    ) -> Result<BatchSummary, BatchError> {
        let _ = isa;
        batch::evaluate_slices_scalar(self, inputs, out, on_invalid)
    }

    /// This model (its tyre the one at the laws' reference condition) at every point of
    /// `ops` through the operating-range laws `laws`, into `out`: each slot the result of
    /// [`RangeLaws::point`], the model at that point's tyre and
    /// [`RangedPoint::finish`](crate::types::range::RangedPoint::finish),
    /// or that point's error. By default point by point; the contact models of the
    /// registry run the contact kernel on several points at a time, one tyre per lane
    /// (AVX2 where the CPU has it), with the same values bit for bit. No allocation.
    ///
    /// # Errors
    /// [`BatchError::LengthMismatch`] when `out` and `ops` differ in length (nothing is
    /// written).
    fn evaluate_ranged_into(
        &self,
        laws: &RangeLaws,
        ops: &[OperatingPoint],
        out: &mut [Result<Traction, Error>],
    ) -> Result<(), BatchError>
    where
        Self: Sized,
    {
        batch::length_check(ops.len(), out.len())?;
        for (op, slot) in ops.iter().zip(out.iter_mut()) {
            *slot = ranged_point(self, laws, op);
        }
        Ok(())
    }
}

/// `model` at `op` through `laws`, point by point (the reference of
/// [`TractionModel::evaluate_ranged_into`]).
pub(crate) fn ranged_point<M: TractionModel>(
    model: &M,
    laws: &RangeLaws,
    op: &OperatingPoint,
) -> Result<Traction, Error> {
    let p = laws.point(model.tire(), op, model.name())?;
    Ok(p.finish(model.with_tire(p.tire).evaluate(&p.op)?))
}

/// A [`ContactModel`] `M` for one tire: the tire parameters and the model's pieces
/// (a unit struct, or the model's options). The model types of the registry are
/// `ClosedForm`s, e.g. [`HsriNbs1`](crate::HsriNbs1)` = ClosedForm<hsri_nbs_1::Pieces>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedForm<M> {
    tire: TireParams,
    pieces: M,
}

impl<M: ContactModel> ClosedForm<M> {
    /// Registry name.
    pub const NAME: &'static str = M::NAME;

    /// The model for `tire`, with the default options.
    #[must_use]
    pub fn new(tire: TireParams) -> Self
    where
        M: Default,
    {
        Self::with_pieces(tire, M::default())
    }

    /// The model with the pieces (options) `pieces` for `tire`.
    #[must_use]
    pub const fn with_pieces(tire: TireParams, pieces: M) -> Self {
        Self { tire, pieces }
    }

    /// The model's pieces (its options).
    #[must_use]
    pub const fn pieces(&self) -> &M {
        &self.pieces
    }

    /// The kernel's input at `op` with `slip = Slip::new(op, self.tire())`.
    #[inline(always)]
    fn at<'a>(&'a self, op: &OperatingPoint, slip: &'a Slip) -> Given<'a> {
        Given {
            tire: &self.tire,
            slip,
            fz: op.fz,
            v: op.v,
        }
    }

    /// The contact at `op` (checked, `Fz > 0`) with `slip = Slip::new(op, self.tire())`.
    #[inline(always)]
    fn contact_at<'a>(&'a self, op: &OperatingPoint, slip: &'a Slip) -> Contact<impl Regions + 'a> {
        self.pieces.contact(self.at(op, slip))
    }

    /// The adhesion limit at `op` (checked, `Fz > 0`): `xi_a / L` and the stress there.
    #[must_use]
    pub fn adhesion_limit(&self, op: &OperatingPoint, slip: &Slip) -> AdhesionLimit {
        self.contact_at(op, slip).adhesion_limit
    }

    /// Limits and the contribution of each kind of region at `op` (checked, `Fz > 0`).
    #[must_use]
    pub fn regions(&self, op: &OperatingPoint) -> ThreeRegions {
        let slip = Slip::new(op, &self.tire);
        let c = self.contact_at(op, &slip);
        ThreeRegions {
            adhesion_limit: c.adhesion_limit,
            transition_limit: c.transition_limit,
            adhesion: c.regions.integral_of(Region::Adhesion),
            transition: c.regions.integral_of(Region::Transition),
            sliding: c.regions.integral_of(Region::Sliding),
        }
    }
}

/// Declares a contact model without options in its own file: the unit struct `Pieces`
/// of its choices, their [`ContactModel`] implementation and the model type
/// `ClosedForm<Pieces>`, from the model's name, pressure, composition (how it differs
/// from [`Composition::GENERAL`]) and contact:
///
/// ```text
/// contact_model! {
///     /// The model type's documentation.
///     pub type Model = ClosedForm<Pieces>("registry_name", Pressure::Uniform);
///     /// Why the model is composed so.
///     Composition { transition: Transition::Linear }
///     /// The contact's documentation.
///     fn contact(&self, at) { /* the contact from `at: Given<'_, T, P>` */ }
/// }
/// ```
///
/// `contact` is [`ContactModel::contact`] for any number type `T` and tire values `P`;
/// always inlined. A model with options (Goodyear's pressure) implements
/// [`ContactModel`] by hand.
macro_rules! contact_model {
    (
        $(#[$model_doc:meta])*
        pub type $model:ident = ClosedForm<$pieces:ident>($name:literal, $pressure:expr);
        $(#[$composition_doc:meta])*
        Composition { $($part:ident: $choice:expr),* $(,)? }
        $(#[$contact_doc:meta])*
        fn contact(&$self:ident, $at:ident) $contact:block
    ) => {
        #[doc = concat!(
            "The pieces of [`", stringify!($model), "`]: the choices of the table of the ",
            "[module documentation](self)."
        )]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
        pub struct $pieces;

        impl $crate::contact::model::ContactModel for $pieces {
            const NAME: &'static str = $name;
            $(#[$composition_doc])*
            const COMPOSITION: $crate::contact::composition::Composition =
                $crate::contact::composition::Composition {
                    $($part: $choice,)*
                    ..$crate::contact::composition::Composition::GENERAL
                };
            const PRESSURE: $crate::contact::pressure::Pressure = $pressure;

            $(#[$contact_doc])*
            #[inline(always)]
            fn contact<T: $crate::num::scalar::Scalar, P: $crate::types::params::TireValues<T>>(
                &$self,
                $at: $crate::contact::model::Given<'_, T, P>,
            ) -> $crate::contact::regions::Contact<impl $crate::contact::regions::Regions<T>, T>
            $contact
        }

        $(#[$model_doc])*
        pub type $model = $crate::models::model::ClosedForm<$pieces>;
    };
}
pub(crate) use contact_model;

impl<M: ContactModel> Kernel for ClosedForm<M> {
    /// The regions' integrals plus the carcass term (none without an aligning moment,
    /// or without `MOMENT`).
    #[inline(always)]
    fn forces_with<T: Scalar, P: TireValues<T>, const MOMENT: bool>(
        &self,
        at: Given<'_, T, P>,
    ) -> Forces<T> {
        let contact = self.pieces.contact(at);
        if M::ALIGNING_MOMENT {
            let carcass = MOMENT.then(|| self.pieces.carcass(at.tire));
            contact.forces_with::<MOMENT>(carcass)
        } else {
            // No moment to report: none of its terms is computed.
            contact.forces_with::<false>(None)
        }
    }

    #[inline]
    fn contact_composition(&self) -> (Composition, Pressure) {
        (M::COMPOSITION, self.pieces.pressure())
    }
}

impl<M: ContactModel> TractionModel for ClosedForm<M> {
    fn name(&self) -> &'static str {
        M::NAME
    }

    fn tire(&self) -> &TireParams {
        &self.tire
    }

    fn has_aligning_moment(&self) -> bool {
        M::ALIGNING_MOMENT
    }

    fn with_tire(&self, tire: TireParams) -> Self {
        Self { tire, ..*self }
    }

    /// The model's carcass; rigid for a model without an aligning moment.
    #[inline]
    fn carcass(&self) -> Carcass {
        if M::ALIGNING_MOMENT {
            self.pieces.carcass(&self.tire)
        } else {
            Carcass::Rigid
        }
    }

    // Always inlined into the batch loop (one call site per path).
    #[inline(always)]
    fn evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error> {
        let at = self.at(op, slip);
        // A model without an aligning moment computes none of its terms (the same
        // forces and limits, and `mz` is `None` either way).
        let forces = if M::ALIGNING_MOMENT {
            self.forces_with::<f64, TireParams, true>(at)
        } else {
            self.forces_with::<f64, TireParams, false>(at)
        };
        Ok(forces.traction())
    }

    #[inline]
    fn evaluate_slices_with(
        &self,
        inputs: &Inputs<'_>,
        out: &mut Outputs<'_>,
        on_invalid: OnInvalid,
        isa: Isa,
    ) -> Result<BatchSummary, BatchError> {
        batch::evaluate_slices_kernel(self, inputs, out, on_invalid, isa)
    }

    fn evaluate_ranged_into(
        &self,
        laws: &RangeLaws,
        ops: &[OperatingPoint],
        out: &mut [Result<Traction, Error>],
    ) -> Result<(), BatchError> {
        batch::length_check(ops.len(), out.len())?;
        batch::ranged::evaluate_ranged(self, laws, ops, out, |op| ranged_point(self, laws, op));
        Ok(())
    }

    fn field_unchecked(
        &self,
        op: &OperatingPoint,
        slip: &Slip,
        xi: f64,
    ) -> Result<PatchPoint, Error> {
        let l = self.tire.contact_length();
        Ok(self.contact_at(op, slip).patch_point(xi, op.fz, l))
    }
}

impl<M: TractionModel + ?Sized> PointKernel for M {
    #[inline(always)]
    fn point_name(&self) -> &'static str {
        self.name()
    }
    #[inline(always)]
    fn point_has_aligning_moment(&self) -> bool {
        self.has_aligning_moment()
    }
    #[inline(always)]
    fn point_tire(&self) -> &TireParams {
        self.tire()
    }
    #[inline(always)]
    fn point_evaluate(&self, op: &OperatingPoint) -> Result<Traction, Error> {
        self.evaluate(op)
    }
    #[inline(always)]
    fn point_evaluate_unchecked(
        &self,
        op: &OperatingPoint,
        slip: &Slip,
    ) -> Result<Traction, Error> {
        self.evaluate_unchecked(op, slip)
    }
}

/// [`TractionModel::evaluate`] at a point that is outside the common domain, off the
/// ground (`fz = 0`) or with a camber or a pressure given: the domain error of
/// [`OperatingPoint::check`] (a non-zero camber is refused), no contact off the ground,
/// else the evaluation of the point without its pressure (a model with given tyre data
/// holds at one pressure). Out of line and cold, so the evaluation of ordinary points
/// carries none of it.
#[cold]
#[inline(never)]
fn outside_or_off_ground<M: TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
) -> Result<Traction, Error> {
    op.check(model.name())?;
    if op.fz == 0.0 {
        return Ok(Traction::no_contact(model.has_aligning_moment()));
    }
    // Valid, on the ground, camber zero: only a pressure was given.
    model.evaluate(&OperatingPoint::new(op.sx, op.alpha, op.fz, op.v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AnyModel, MODEL_NAMES};

    #[test]
    fn evaluate_checks_the_domain() {
        for name in MODEL_NAMES {
            let m = AnyModel::from_name(name, TireParams::fr70_14()).unwrap();
            let reason = |op: OperatingPoint| match m.evaluate(&op) {
                Err(Error::OutOfDomain { model, reason }) => {
                    assert_eq!(model, *name);
                    reason
                }
                other => panic!("{name} {op:?}: {other:?}"),
            };
            let r = reason(OperatingPoint::new(0.1, 0.0, -4000.0, 20.0));
            assert_eq!(r, DomainError::NegativeLoad(-4000.0));
            let r = reason(OperatingPoint::new(f64::NAN, 0.0, 1000.0, 20.0));
            assert_eq!(r, DomainError::NonFinite("sx"));
            // Off the ground: no traction, without evaluating the kernel.
            let t = m
                .evaluate(&OperatingPoint::new(0.1, 0.0, 0.0, 20.0))
                .unwrap();
            assert_eq!(t, Traction::no_contact(m.has_aligning_moment()));
            // A pressure given: checked, then the same evaluation bit for bit (a model with
            // given tyre data holds at one pressure); a camber: refused, named.
            let op = OperatingPoint::new(0.1, 0.05, 1000.0, 20.0);
            let plain = m.evaluate(&op).unwrap();
            assert_eq!(m.evaluate(&op.with_pressure(Some(24.0))).unwrap(), plain);
            assert_eq!(m.evaluate(&op.with_camber(-0.0)).unwrap(), plain);
            let r = reason(op.with_pressure(Some(0.0)));
            assert_eq!(r, DomainError::NonPositivePressure(0.0));
            let r = reason(op.with_camber(0.01));
            assert_eq!(r.code(), "undefined");
            let r = reason(
                op.with_camber(0.01)
                    .with_pressure(Some(24.0))
                    .with_camber(2.0),
            );
            assert_eq!(r, DomainError::CamberTooLarge(2.0));
            let t = m.evaluate(&OperatingPoint::new(0.1, 0.0, 0.0, 20.0).with_pressure(Some(1.0)));
            assert_eq!(t.unwrap(), Traction::no_contact(m.has_aligning_moment()));
        }
    }

    #[test]
    fn with_tire_keeps_the_model_and_its_options() {
        let tire = TireParams::fr70_14();
        let mut d = *tire.data();
        d.static_friction = 0.5;
        let other = TireParams::new(d).unwrap();
        let g = crate::Goodyear::with_pressure(tire, crate::Pressure::Uniform);
        let h = TractionModel::with_tire(&g, other);
        assert_eq!(
            h,
            crate::Goodyear::with_pressure(other, crate::Pressure::Uniform)
        );
        for name in MODEL_NAMES {
            let m = AnyModel::from_name(name, tire).unwrap();
            assert_eq!(
                m.with_tire(other),
                AnyModel::from_name(name, other).unwrap()
            );
        }
    }
}
