//! HSRI-NBS-I (Dugoff, Fancher & Segel 1970; report pp. 21-26, Appendix II).
//!
//! | piece | choice |
//! |---|---|
//! | pressure | uniform, eq. (44) |
//! | friction | one coefficient `mu = mu0 (1 - As Vs)`, eq. (30), also for the adhesion limit |
//! | adhesion limit | eq. (45): `xi_a/L = mu Fz (1 - sx) / (2 sqrt((Cs sx)^2 + (Calpha sy)^2))` |
//! | sliding region | displacement frozen at its adhesion-limit value, eq. (28)-(29) |
//! | transition | none |
//! | carcass | rigid wheel; no aligning moment is derived (report p. 26) |
//!
//! Forces (eq. 42-43): `Fx = -Cs sx/(1-sx) f`, `Fy = -Calpha sy/(1-sx) f` with
//! `f = 1` in complete adhesion and `f = a (2 - a)` otherwise; at lock (eq. 46)
//! `F = -mu Fz (Cs sx, Calpha sy) / sqrt((Cs sx)^2 + (Calpha sy)^2)`.

use crate::friction::tire_friction;
use crate::kernel::{Forces, Kernel};
use crate::model::ContactModel;
use crate::operating::OperatingPoint;
use crate::params::{TireParams, TireValues};
use crate::pressure::{AdhesionLimit, Pressure};
use crate::regions::{Adhesion, Carcass, Contact, FrozenSliding};
use crate::scalar::Scalar;
use crate::slip::Slip;

/// The HSRI-NBS-I model. See the [module documentation](self).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HsriNbs1 {
    tire: TireParams,
}

impl HsriNbs1 {
    /// Registry name.
    pub const NAME: &'static str = "hsri_nbs_1";
    /// Pressure distribution of this model.
    pub const PRESSURE: Pressure = Pressure::Uniform;

    /// The model for `tire`.
    #[must_use]
    pub const fn new(tire: TireParams) -> Self {
        Self { tire }
    }

    /// Friction coefficient at `op`: eq. (30) at the full-sliding speed.
    #[must_use]
    pub fn friction(&self, op: &OperatingPoint) -> f64 {
        tire_friction(&self.tire, op.sliding_speed())
    }

    /// Adhesion limit, eq. (45), with the dynamic coefficient `mu` "instead of `mu0`"
    /// (report p. 22).
    #[must_use]
    pub fn adhesion_limit(&self, op: &OperatingPoint, slip: &Slip) -> AdhesionLimit {
        Self::limit(&self.tire, slip, op.fz, op.v)
    }

    /// [`adhesion_limit`](Self::adhesion_limit) in any number type.
    #[inline(always)]
    fn limit<T: Scalar>(
        tire: &impl TireValues<T>,
        slip: &Slip<T>,
        fz: T,
        v: T,
    ) -> AdhesionLimit<T> {
        // eq. (30) at Vs from the slip state (no second evaluation of the trigonometry).
        let mu = tire_friction(tire, slip.sliding_speed(v));
        Self::PRESSURE.adhesion_limit(mu, fz, tire.contact_length(), slip.slip_modulus)
    }

    /// [`contact`](Self::contact) in any number type, for the tire values `tire`, load
    /// `fz` and speed `v`.
    #[inline(always)]
    #[must_use]
    #[allow(clippy::type_complexity)] // the region tuple spells out the model's regions
    pub fn contact_of<'a, T: Scalar, P: TireValues<T>>(
        &self,
        tire: &'a P,
        slip: &Slip<T>,
        fz: T,
        v: T,
    ) -> Contact<(Adhesion<'a, T, P>, FrozenSliding<'a, T, P>), T> {
        let limit = Self::limit(tire, slip, fz, v);
        let slip = *slip;
        Contact {
            regions: (
                Adhesion { tire, slip, limit },
                FrozenSliding { tire, slip, limit },
            ),
            carcass: None,
            pressure: Self::PRESSURE,
            fz,
            contact_length: tire.contact_length(),
            adhesion_limit: limit.fraction,
            transition_limit: limit.fraction,
        }
    }
}

impl Kernel for HsriNbs1 {
    #[inline(always)]
    fn forces_with<T: Scalar, const MOMENT: bool>(
        &self,
        tire: &impl TireValues<T>,
        slip: &Slip<T>,
        fz: T,
        v: T,
    ) -> Forces<T> {
        self.contact_of(tire, slip, fz, v).forces_with::<MOMENT>()
    }
}

impl ContactModel for HsriNbs1 {
    const NAME: &'static str = Self::NAME;
    const ALIGNING_MOMENT: bool = false;
    type Regions<'a> = (Adhesion<'a>, FrozenSliding<'a>);

    fn tire(&self) -> &TireParams {
        &self.tire
    }

    fn with_tire(&self, tire: TireParams) -> Self {
        Self { tire }
    }

    /// Rigid wheel.
    fn carcass(&self) -> Carcass {
        Carcass::Rigid
    }

    /// The contact at `op` (checked, `Fz > 0`): adhesion up to the limit, then the
    /// sliding region with the displacement frozen at its adhesion-limit value
    /// (eq. 28-29); no aligning moment is derived (report p. 26).
    // Always inlined: a few dozen operations, and inlined into the batch loop the
    // unused moment terms of the shared region functions vanish.
    #[inline(always)]
    fn contact(&self, op: &OperatingPoint, slip: &Slip) -> Contact<Self::Regions<'_>> {
        self.contact_of(&self.tire, slip, op.fz, op.v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::TractionModel;
    use crate::traction::Traction;
    use crate::traction::TractionMode;

    #[test]
    fn complete_adhesion_is_linear_and_lock_is_full_sliding() {
        let m = HsriNbs1::new(TireParams::fr70_14());
        let small = m
            .evaluate(&OperatingPoint::new(0.01, 0.01, 1000.0, 25.0))
            .unwrap();
        assert_eq!(small.mode, TractionMode::CompleteAdhesion);
        assert!((small.fx + 16_000.0 * 0.01 / 0.99).abs() < 1e-9);
        assert!((small.fy + 8_000.0 * libm::tan(0.01) / 0.99).abs() < 1e-9);
        assert_eq!(small.mz, None);
        // eq. (47)-(48): straight-ahead lock, Fx = -mu0 (1 - As V) Fz.
        let lock = m
            .evaluate(&OperatingPoint::new(1.0, 0.0, 1000.0, 25.0))
            .unwrap();
        assert_eq!(lock.mode, TractionMode::CompleteSliding);
        assert!((lock.fx + 1000.0 * (1.0 - 0.0035 * 25.0)).abs() < 1e-9);
        assert_eq!(lock.fy, 0.0);
    }

    #[test]
    fn no_contact_and_zero_slip() {
        let m = HsriNbs1::new(TireParams::fr70_14());
        let off = m
            .evaluate(&OperatingPoint::new(0.5, 0.1, 0.0, 25.0))
            .unwrap();
        assert_eq!(off, Traction::no_contact(false));
        let free = m
            .evaluate(&OperatingPoint::new(0.0, 0.0, 1000.0, 25.0))
            .unwrap();
        assert_eq!(
            (free.fx, free.fy, free.mode),
            (0.0, 0.0, TractionMode::CompleteAdhesion)
        );
    }
}
