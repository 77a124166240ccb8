//! Goodyear model (Livingston & Brown 1970; report section "Goodyear model", Appendix II,
//! subroutine NMGDR).
//!
//! | piece | choice |
//! |---|---|
//! | pressure | parabolic, eq. (83) (default); uniform, eq. (44), as a variant ([`Goodyear::with_pressure`]) |
//! | friction | constant `mu0` everywhere (adhesion limit and sliding) |
//! | stress direction | everywhere opposing the slip-modulus vector `S = (Cs sx, Calpha sy)/(1-sx)`, eq. (81)-(82) |
//! | adhesion limit | eq. (85): `xi_a/L = max(0, 1 - |S|/(3 mu0 Fz))` (uniform: eq. 45 with `mu0`) |
//! | sliding region | `w q = mu0 (Fz/L) p(xi/L) e`, elastic displacements `u = qx/kx`, `v = qy/ky` (eq. 91-93) |
//! | transition | none |
//! | carcass | rigid: `1/Kx = 1/Ky = 0` in eq. (25), eq. (90); the tire's `Kx`, `Ky` are not used |
//!
//! Forces (eq. 87-89, parabolic): `F = -mu0 Fz (1 - a^3) e` with `a = xi_a/L`, so
//! `F = -mu0 Fz e` in full sliding, which "occurs before wheel lock"; with uniform pressure
//! the forces are those of HSRI-NBS-I with `As = 0` (report p. 51).
//!
//! Aligning moment: the integral of eq. (90) over the model's own stress and displacement
//! fields, in every mode, including full sliding and wheel lock, where the fields stay
//! defined (`e = unit(Cs, Calpha sy)` at lock). While an adhesion region exists it equals
//! the report's eq. (94), `Mz = L sy/(1-sx) [Calpha a^3/6 + (Calpha - Cs) sx/(1-sx)
//! (1 + 2a + 3a^2 + 4a^3)/15]`. In full sliding it is
//! `Mz = 0.6 mu0^2 Fz^2 L e_x e_y (1/Cs - 1/Calpha)`, bounded and set by the direction of
//! `S` only. Eq. (94) with `xi_a = 0` (what the report's program NMGDR evaluates) grows
//! without bound toward lock instead; it is the "unstable" Goodyear moment of the
//! report's Figure 35c. It is available as [`Goodyear::report_moment`].
//! Derivation: `docs/derivations/03-goodyear.md`.

use crate::contact::composition::{CarcassTerm, Composition, SlidingFriction, SlidingLaw};
use crate::contact::model::ContactModel;
use crate::contact::model::Given;
use crate::contact::pressure::Pressure;
use crate::contact::regions::{Adhesion, Contact, Regions, Sliding, SlidingStress};
use crate::models::model::{ClosedForm, TractionModel};
use crate::num::scalar::Scalar;
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::params::TireValues;
use crate::types::slip::Slip;

/// The pieces of the Goodyear model (the table above) with its one option, the pressure
/// distribution; [`Goodyear`] is the model for one tire.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pieces {
    pressure: Pressure,
}

impl Default for Pieces {
    /// The report's parabolic pressure (eq. 83).
    fn default() -> Self {
        Self {
            pressure: Goodyear::DEFAULT_PRESSURE,
        }
    }
}

impl ContactModel for Pieces {
    /// The option's default.
    const PRESSURE: Pressure = Goodyear::DEFAULT_PRESSURE;

    #[inline(always)]
    fn pressure(&self) -> Pressure {
        self.pressure
    }

    const NAME: &'static str = "goodyear";
    /// Constant friction `mu0` throughout; the sliding stress opposes the slip-modulus
    /// vector (eq. 82); a rigid carcass (`1/Kx = 1/Ky = 0`, eq. 90: the tire's `Kx`, `Ky`
    /// are not used).
    const COMPOSITION: Composition = Composition {
        friction: SlidingFriction::Static,
        sliding: SlidingLaw::SlipModulus,
        carcass: CarcassTerm::Rigid,
        ..Composition::GENERAL
    };

    /// The linear adhesion stress up to the limit of eq. (20) with the static `mu0`
    /// (parabolic: eq. 85), then `mu0 qz` along `-S` (eq. 82); the moment integrand of
    /// eq. (90) with `u = qx/kx`, `v = qy/ky` (eq. 92-93) in both regions. Constant
    /// friction: the speed does not enter.
    #[inline(always)]
    fn contact<T: Scalar, P: TireValues<T>>(
        &self,
        at: Given<'_, T, P>,
    ) -> Contact<impl Regions<T>, T> {
        let (tire, slip, pressure) = (at.tire, *at.slip, self.pressure);
        let limit = pressure.static_adhesion_limit(tire, at.fz, &slip);
        let sliding = Sliding {
            stress: SlidingStress::new(tire, pressure, at.fz, friction_of(tire, &slip)),
            start: limit.fraction,
        };
        Contact::without_transition((Adhesion { tire, slip, limit }, sliding), pressure, limit)
    }
}

/// [`Goodyear::friction_vector`] in any number type.
#[inline(always)]
fn friction_of<T: Scalar>(tire: &impl TireValues<T>, slip: &Slip<T>) -> (T, T) {
    let mu0 = tire.static_friction();
    let (ex, ey) = slip.stress_direction;
    (mu0 * ex, mu0 * ey)
}

/// The Goodyear model: `Goodyear::new(tire)` (parabolic pressure) or
/// [`Goodyear::with_pressure`]. See the [module documentation](self).
pub type Goodyear = ClosedForm<Pieces>;

impl Goodyear {
    /// The report's pressure distribution for this model (eq. 83).
    pub const DEFAULT_PRESSURE: Pressure = Pressure::Parabolic;

    /// The model with a chosen pressure distribution. `Pressure::Uniform` gives the
    /// variant the report compares with HSRI-NBS-I (p. 51).
    #[must_use]
    pub const fn with_pressure(tire: crate::TireParams, pressure: Pressure) -> Self {
        Self::with_pieces(tire, Pieces { pressure })
    }

    /// The pressure distribution in use.
    #[must_use]
    pub const fn pressure(&self) -> Pressure {
        self.pieces().pressure
    }

    /// Sliding friction vector `mu0 e`: the sliding stress opposes the slip-modulus
    /// vector (eq. 82), `e` = [`Slip::stress_direction`].
    #[must_use]
    pub fn friction_vector(&self, slip: &Slip) -> (f64, f64) {
        friction_of(self.tire(), slip)
    }

    /// The aligning moment as the report prints it, eq. (94) (parabolic pressure,
    /// "simplified with eq. 85"), with `xi_a` from eq. (85) clamped at 0 in full sliding,
    /// as the report's subroutine NMGDR evaluates it:
    ///
    /// `Mz = L sy/(1-sx) [Calpha a^3/6 + (Calpha - Cs) sx/(1-sx) (1 + 2a + 3a^2 + 4a^3)/15]`.
    ///
    /// Equal to the model's moment ([`TractionModel::evaluate`]) while an adhesion region
    /// exists (`a > 0`). In full sliding the simplification `mu0 Fz = |S|/(3(1-a))` no
    /// longer holds and this value exceeds the model's by the factor
    /// `(|S|/(3 mu0 Fz))^2`, diverging toward lock. Provided to reproduce the report's
    /// Figure 35c, not as a model output.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] outside the common domain, for uniform pressure (eq. 94 is
    /// the parabolic-pressure moment) and at wheel lock (`sx = 1`), where eq. (94) is
    /// infinite. `Fz = 0` gives 0.
    pub fn report_moment(&self, op: &OperatingPoint) -> Result<f64, Error> {
        op.check(Self::NAME)?;
        let undefined = |why| Error::OutOfDomain {
            model: Self::NAME,
            reason: DomainError::Undefined(why),
        };
        if self.pressure() != Pressure::Parabolic {
            return Err(undefined(
                "eq. (94) is the Goodyear moment for parabolic pressure only",
            ));
        }
        if op.fz == 0.0 {
            return Ok(0.0);
        }
        let slip = Slip::new(op, self.tire());
        if slip.is_locked() {
            return Err(undefined(
                "eq. (94) is infinite at wheel lock (sx/(1-sx) unbounded)",
            ));
        }
        let a = self.adhesion_limit(op, &slip).fraction;
        let tire = self.tire();
        let (cs, ca) = (tire.braking_stiffness(), tire.cornering_stiffness());
        let poly = 1.0 + a * (2.0 + a * (3.0 + 4.0 * a));
        Ok(tire.contact_length()
            * slip.sy_rolling
            * (ca * a * a * a / 6.0 + (ca - cs) * slip.sx_rolling * poly / 15.0))
    }
}
