//! HSRI-NBS-III (report pp. 72-76, Appendix II): HSRI-NBS-II with parabolic pressure.
//!
//! | piece | choice |
//! |---|---|
//! | pressure | parabolic, `w qz = 6 (Fz/L)(xi/L)(1 - xi/L)`, eq. (83) |
//! | friction | static `mu0` up to the adhesion limit; dynamic `mu = mu0 (1 - As Vs)` beyond, eq. (30) |
//! | adhesion limit | eq. (118) (= Sakai eq. 105 = Goodyear eq. 85): `xi_a/L = max(0, 1 - sqrt((Cs sx)^2 + (Calpha sy)^2) / (3 mu0 Fz (1-sx)))` |
//! | transition limit | eq. (119): `xi_s/L = 1 - sqrt(sx^2 + sy^2) / (3 mu Fz (1-sx)(1/Cs + 1/Calpha))` |
//! | sliding stress | `mu qz` opposing the sliding velocity, eq. (51)-(52) with eq. (83) |
//! | transition | parabolic displacements, eq. (120)-(123) (lost; reconstructed): the parabola through `(u_a, v_a)` at `xi_a`, `(u_s, v_s)(xi_s)` at `xi_s` and `0` at the exit `L` |
//! | carcass | springs `Kx`, `Ky`; moment term `Fx Fy (1/Kx - 1/Ky)`, eq. (23)-(26) |
//!
//! The reconstructed transition stress is `q_t = q_s(xi) + (q_a e - q_s(xi_a)) w(xi)`,
//! `w = (xi_s - xi)(L - xi)/((xi_s - xi_a)(L - xi_a))`, with `q_s = mu qz (cos, sin)`
//! ([`ParabolicTransition`]). It is the only candidate considered that meets
//! all the report still says: stress parabolic like the pressure; with `xi_a = 0 < xi_s`
//! the forces are the full-sliding ones (eq. 124); free-rolling `Fy` equals Goodyear's
//! for `As = 0` (Figure 32); `Fyt` carries the factor `(3 - 2 xi_a/L - xi_s/L)/(1 - xi_a/L)`
//! (Appendix II). Complete adhesion only without slip; complete sliding (`xi_a = xi_s = 0`)
//! before lock. Derivation and the rejected candidates: `docs/derivations/05-hsri-nbs-3.md`.

use crate::contact::composition::Transition;
use crate::contact::pressure::Pressure;
use crate::contact::regions::transition::HsriContact;
use crate::contact::regions::{ParabolicTransition, SlidingStress};
use crate::models::model::contact_model;

contact_model! {
    /// The HSRI-NBS-III model: `HsriNbs3::new(tire)` (use
    /// [`TireParams::with_rigid_carcass`](crate::TireParams::with_rigid_carcass) for a
    /// rigid carcass). See the [module documentation](self).
    pub type HsriNbs3 = ClosedForm<Pieces>("hsri_nbs_3", Pressure::Parabolic);
    /// HSRI-NBS-II's pieces on the parabolic pressure, with the parabolic transition
    /// region of the reconstructed eq. (120-123).
    Composition { transition: Transition::Parabolic }
    /// Adhesion, transition and sliding regions of the HSRI three-region contact; the
    /// adhesion limit with the static coefficient `mu0`, eq. (118).
    fn contact(&self, at) {
        let c = HsriContact::of(at, Pieces::PRESSURE);
        // Reconstructed eq. (120)-(123): parabola through (u_a, v_a), (u_s, v_s)(xi_s)
        // and 0 at the exit.
        c.contact(ParabolicTransition {
            stress: SlidingStress::new(c.tire, c.pressure, c.fz, c.friction),
            q_start: c.limit_stress(),
            start: c.limit.fraction,
            end: c.transition_limit,
        })
    }
}
