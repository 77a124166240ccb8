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

use crate::contact::composition::{CarcassTerm, LimitFriction, Moment, SlidingLaw};
use crate::contact::friction::tire_friction;
use crate::contact::model::{ContactModel, Given};
use crate::contact::pressure::{AdhesionLimit, Pressure};
use crate::contact::regions::{Adhesion, Contact, FrozenSliding};
use crate::models::model::contact_model;
use crate::num::scalar::Scalar;
use crate::types::params::TireValues;

contact_model! {
    /// The HSRI-NBS-I model: `HsriNbs1::new(tire)`. See the [module documentation](self).
    pub type HsriNbs1 = ClosedForm<Pieces>("hsri_nbs_1", Pressure::Uniform);
    /// Dugoff's friction `mu = mu0 (1 - As Vs)` (eq. 30) "instead of `mu0`" also bounds
    /// the adhesion region (p. 22); the sliding region keeps the displacement frozen at its
    /// adhesion-limit value (eq. 28-29); no aligning moment is derived (p. 26), so no
    /// carcass term: a rigid wheel.
    Composition {
        limit_friction: LimitFriction::SpeedDependent,
        sliding: SlidingLaw::FrozenDisplacement,
        moment: Moment::None,
        carcass: CarcassTerm::Rigid,
    }
    /// Adhesion up to the limit, then the sliding region with the displacement frozen at
    /// its adhesion-limit value (eq. 28-29). (Inlined into the batch loop, the unused
    /// moment terms of the shared region functions vanish.)
    fn contact(&self, at) {
        let limit = adhesion_limit(at);
        let adhesion = Adhesion { tire: at.tire, slip: *at.slip, limit };
        Contact::without_transition((adhesion, FrozenSliding { adhesion }), Pieces::PRESSURE, limit)
    }
}

/// Adhesion limit, eq. (45), with the dynamic coefficient `mu` "instead of `mu0`"
/// (report p. 22): eq. (30) at `Vs` from the slip state.
#[inline(always)]
fn adhesion_limit<T: Scalar, P: TireValues<T>>(at: Given<'_, T, P>) -> AdhesionLimit<T> {
    let mu = tire_friction(at.tire, at.slip.sliding_speed(at.v));
    let l = at.tire.contact_length();
    Pieces::PRESSURE.adhesion_limit(mu, at.fz, l, at.slip.slip_modulus)
}
