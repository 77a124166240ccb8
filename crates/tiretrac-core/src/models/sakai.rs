//! Sakai model (Sakai 1969, after Bergman; report section "Sakai model", Appendix II,
//! subroutine NMSK1).
//!
//! | piece | choice |
//! |---|---|
//! | pressure | parabolic, eq. (83), (102) |
//! | friction | static `mu0` for the adhesion limit; constant orthotropic `mu_x`, `mu_y` in sliding |
//! | adhesion stress | eq. (100)-(101), (110): `w qx = w kx u`, `w qy = w ky v + qx tan(alpha)`: the lateral component of the effective tractive effort `qt = qx sec(alpha)` acting along the tread deflected by the slip angle (Figure 18) |
//! | adhesion limit | eq. (105) = (85): `xi_a/L = max(0, 1 - |S|/(3 mu0 Fz))` (tractive-effort term and beam deflection neglected, footnote 9) |
//! | sliding stress | `w q = (Fz/L) p(xi/L) (mu_x cos(theta), mu_y sin(theta))` against the sliding velocity (exactly opposite when `mu_x = mu_y`), `(cos, sin) theta = unit(sx, sy)` (Figure 20, eq. 106) |
//! | transition | none: displacement and stress jump at `xi_a` ([`Sakai::discontinuity`], eq. 106-109) |
//! | moment displacements | Figure 21, eq. (114): `u = 0`; `v = xi tan(alpha)` in adhesion, decreasing linearly to 0 at the exit in sliding |
//! | carcass | rigid beam translating on `Ky`, `1/Kx = 0` (eq. 113): `-Fx Fy/Ky` |
//!
//! Forces (eq. 111-112), `a = xi_a/L`, `P = (1-a)^2 (1+2a)` (load carried by sliding):
//! `Fx = -Cs sx/(1-sx) a^2 - mu_x Fz cos(theta) P`,
//! `Fy = -(Calpha + Cs sx) sy/(1-sx) a^2 - mu_y Fz sin(theta) P`;
//! full sliding (before lock): `F = -Fz (mu_x cos(theta), mu_y sin(theta))`, independent
//! of `Cs`, `Calpha`.
//!
//! Moment (eq. 115-117): `Mz = M' + M'' - Fx Fy/Ky` with
//! `M' = -(L/6) sy/(1-sx) a^2 [3 (Calpha + Cs sx) - 4 Calpha a]` and
//! `M'' = (L/2) Fz a (1-a)^2 [3 mu_y sin(theta) a - mu_x cos(theta) tan(alpha) (1+3a)]`
//! (computed in the code as the two region integrals). [`TractionModel::field_unchecked`] returns the
//! stresses of eq. (110) (those of the forces) with the displacements of eq. (114)
//! (those of the moment), so that integrating it reproduces forces and moment.
//! Derivation: `docs/derivations/04-sakai.md`.

use crate::contact::composition::{AdhesionStress, CarcassTerm, Moment, SlidingFriction};
use crate::contact::model::ContactModel;
use crate::contact::pressure::Pressure;
use crate::contact::regions::prescribed::tractive_effort_gradient;
use crate::contact::regions::{
    tread_stiffness, Contact, LinearRegion, RelaxingSliding, SlidingStress,
};
use crate::models::model::{contact_model, TractionModel};
use crate::num::scalar::Scalar;
use crate::types::error::Error;
use crate::types::operating::OperatingPoint;
use crate::types::params::TireValues;
use crate::types::slip::Slip;

contact_model! {
    /// The Sakai model: `Sakai::new(tire)` (it uses `mu0`, `mu_x`, `mu_y`, `Cs`,
    /// `Calpha`, `L` and `Ky`). See the [module documentation](self).
    pub type Sakai = ClosedForm<Pieces>("sakai", Pressure::Parabolic);
    /// Orthotropic sliding friction `mu_x`, `mu_y` (Figure 20, eq. 106); the effective
    /// tractive effort raises the lateral adhesion stress (eq. 100-101); the moment uses
    /// the simplified displacements of Figure 21 (eq. 114) and a base translating
    /// laterally on `Ky` only: `1/Kx = 0`, so the carcass term is `-Fx Fy / Ky` (eq. 113,
    /// 117).
    Composition {
        friction: SlidingFriction::Orthotropic,
        adhesion: AdhesionStress::TractiveEffort,
        moment: Moment::Simplified,
        carcass: CarcassTerm::LateralSpring,
    }
    /// Adhesion up to the limit of eq. (103)-(105) (the elastic stress `(kx u, ky v)`
    /// reaches `mu0 qz`, "the last term of (101)" and the beam deflection neglected;
    /// identical to Goodyear's eq. 85): the stresses of eq. (110) with the moment
    /// displacements `u = 0`, `v = xi tan(alpha)` (eq. 114); sliding: orthotropic
    /// friction along the sliding velocity, `v` decreasing linearly from its
    /// adhesion-limit value to zero at the exit (Figure 21). Constant friction: the speed
    /// does not enter.
    fn contact(&self, at) {
        let (tire, slip) = (at.tire, at.slip);
        let limit = Pieces::PRESSURE.static_adhesion_limit(tire, at.fz, slip);
        let (a, l) = (limit.fraction, tire.contact_length());
        let adhesion = LinearRegion {
            tire,
            stress_gradient: tractive_effort_gradient(tire, slip),
            displacement_gradient: (T::cst(0.0), slip.sy),
            end: a,
        };
        let sliding = RelaxingSliding {
            stress: SlidingStress::new(tire, Pieces::PRESSURE, at.fz, friction_of(tire, slip)),
            start: a,
            start_displacement: (T::cst(0.0), a * l * slip.sy),
        };
        Contact::without_transition((adhesion, sliding), Pieces::PRESSURE, limit)
    }
}

/// [`Sakai::friction_vector`] in any number type.
#[inline(always)]
fn friction_of<T: Scalar>(tire: &impl TireValues<T>, slip: &Slip<T>) -> (T, T) {
    let (c, s) = slip.sliding_direction;
    (tire.sliding_friction_x() * c, tire.sliding_friction_y() * s)
}

/// The jumps of the Sakai fields at the adhesion limit `xi_a` (value just behind minus
/// value just ahead), eq. (106)-(110). All zero where no adhesion limit lies inside the
/// contact (`xi_a = 0` or `xi_a = L`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Discontinuity {
    /// `Delta u = u2 - u1` \[length\]: longitudinal tread displacement, eq. (106)-(107):
    /// `u1 = xi_a sx/(1-sx)` (eq. 98) and `u2 = qx(xi_a+)/kx` (elastic, under the sliding stress).
    pub du: f64,
    /// `Delta v = v2 - v1` \[length\]: lateral, eq. (108)-(109): `v1 = xi_a sy/(1-sx)`
    /// (eq. 99, beam deflection neglected) and `v2 = qy(xi_a+)/ky`.
    pub dv: f64,
    /// `Delta (w qx)` [force/length]: longitudinal stress line load, eq. (110).
    pub dqx: f64,
    /// `Delta (w qy)` [force/length]: lateral stress line load, eq. (110), including
    /// the tractive-effort term ahead of `xi_a`.
    pub dqy: f64,
}

impl Sakai {
    /// Orthotropic sliding friction vector `(mu_x cos(theta), mu_y sin(theta))`, with
    /// `theta` the slide angle of Figure 20 (`cos = sx/sqrt(sx^2+sy^2)`, eq. 106).
    #[must_use]
    pub fn friction_vector(&self, slip: &Slip) -> (f64, f64) {
        friction_of(self.tire(), slip)
    }

    /// The stress and displacement jumps at the adhesion limit (eq. 106-110), a
    /// diagnostic of the model's missing transition region (report p. 63).
    ///
    /// Closed forms with `D = hypot(Cs sx, Calpha sy)`, `s = hypot(sx, sy)`:
    /// `Delta u = xi_a sx/(1-sx) [(mu_x/mu0) D/(Cs s) - 1]`,
    /// `Delta v = xi_a sy/(1-sx) [(mu_y/mu0) D/(Calpha s) - 1]`; `Delta u = Delta v = 0`
    /// at `sy = 0` when `mu_x = mu0`. `Delta qx = kx Delta u` vanishes when `Cs = Calpha`
    /// and `mu_x = mu0`; `Delta qy = ky Delta v - tan(alpha) qx(xi_a-)` does not ("a
    /// permanent discontinuity").
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] outside the common domain.
    pub fn discontinuity(&self, op: &OperatingPoint) -> Result<Discontinuity, Error> {
        op.check(Self::NAME)?;
        if op.fz == 0.0 {
            return Ok(Discontinuity::default());
        }
        let slip = Slip::new(op, self.tire());
        let limit = self.adhesion_limit(op, &slip);
        let a = limit.fraction;
        if a <= 0.0 || a >= 1.0 {
            return Ok(Discontinuity::default());
        }
        let tire = self.tire();
        let l = tire.contact_length();
        let xa = a * l;
        let (kx, ky) = tread_stiffness(tire);
        let (gx, gy) = tractive_effort_gradient(tire, &slip);
        // Just ahead of xi_a: eq. (98)-(99) displacements, eq. (110) stresses.
        let (u1, v1) = (xa * slip.sx_rolling, xa * slip.sy_rolling);
        let (qx1, qy1) = (a * gx / l, a * gy / l);
        // Just behind: sliding stress (Figure 20), elastic displacements.
        let n = Pieces::PRESSURE.line_load(op.fz, l, xa);
        let (mx, my) = self.friction_vector(&slip);
        let (qx2, qy2) = (n * mx, n * my);
        Ok(Discontinuity {
            du: qx2 / kx - u1,
            dv: qy2 / ky - v1,
            dqx: qx2 - qx1,
            dqy: qy2 - qy1,
        })
    }
}
