//! HSRI-NBS-II (Fancher et al. 1972; report pp. 26-41, Appendix II).
//!
//! | piece | choice |
//! |---|---|
//! | pressure | uniform, `w qz = Fz/L`, eq. (44) |
//! | friction | static `mu0` up to the adhesion limit; dynamic `mu = mu0 (1 - As Vs)` beyond, eq. (30) |
//! | adhesion limit | eq. (50)/(60): `xi_a/L = min(1, mu0 Fz (1-sx) / (2 sqrt((Cs sx)^2 + (Calpha sy)^2)))` |
//! | transition limit | eq. (53)-(59), the triangle of Figure 11: `xi_s/L = mu Fz (1-sx)(1/Cs + 1/Calpha) / (2 sqrt(sx^2 + sy^2))` |
//! | sliding stress | `mu qz` opposing the sliding velocity, `(cos theta, sin theta) = (sx, sy)/sqrt(sx^2 + sy^2)`, eq. (51)-(52) |
//! | transition | displacements linear from `(u_a, v_a)` at `xi_a` to `(u_s, v_s)` at `xi_s`, eq. (61)-(62) |
//! | carcass | springs `Kx`, `Ky` translate the tread base; moment term `Fx Fy (1/Kx - 1/Ky)`, eq. (23)-(26) |
//!
//! Region cases (report p. 33): `xi_s <= xi_a` instantaneous transition (no transition
//! region); `xi_a >= L` complete adhesion (= HSRI-NBS-I); `xi_s >= L` the transition runs
//! to the exit (set `xi_s = L`); all three regions for `xi_a < xi_s < L`; lock
//! `xi_a = xi_s = 0`, complete sliding. Forces (eq. 64-67), uniform pressure:
//!
//! - `Fxa = -Cs sx/(1-sx) (xi_a/L)^2`, `Fya = -Calpha sy/(1-sx) (xi_a/L)^2`;
//! - `Fxt = -(Fz/2)(xi_s - xi_a)/L (mu0 e_x + mu cos theta)`, likewise `y`, with
//!   `e = (Cs sx, Calpha sy)/|.|`;
//! - `Fxs = -mu Fz cos theta (1 - xi_s/L)`, `Fys = -mu Fz sin theta (1 - xi_s/L)`.
//!
//! Moment: the region terms of [`Adhesion`](crate::contact::regions::Adhesion),
//! [`LinearTransition`],
//! [`Sliding`](crate::contact::regions::Sliding) plus [`carcass_moment`](crate::contact::regions::carcass_moment).
//! Derivation: `docs/derivations/02-hsri-nbs-2.md`.

use crate::contact::composition::Transition;
use crate::contact::pressure::Pressure;
use crate::contact::regions::transition::HsriContact;
use crate::contact::regions::LinearTransition;
use crate::models::model::contact_model;

contact_model! {
    /// The HSRI-NBS-II model: `HsriNbs2::new(tire)` (use
    /// [`TireParams::with_rigid_carcass`](crate::TireParams::with_rigid_carcass) for the
    /// rigid carcass of Figure 37). See the [module documentation](self).
    pub type HsriNbs2 = ClosedForm<Pieces>("hsri_nbs_2", Pressure::Uniform);
    /// The general brush model with a linear transition region between the adhesion
    /// limit (static `mu0`, eq. 60) and full sliding at the dynamic `mu` of eq. (30), the
    /// triangle construction of Figures 9-12 (eq. 59-62).
    Composition { transition: Transition::Linear }
    /// Adhesion, transition and sliding regions of the HSRI three-region contact; the
    /// adhesion limit with the static coefficient `mu0`, eq. (60).
    fn contact(&self, at) {
        let c = HsriContact::of(at, Pieces::PRESSURE);
        let (a, s, l) = (c.limit.fraction, c.transition_limit, at.tire.contact_length());
        // eq. (62): stresses follow the linear displacements, from q_a e to mu qz (cos, sin).
        let q_end = c.pressure.line_load(c.fz, l, s * l);
        c.contact(LinearTransition {
            tire: c.tire,
            start: a,
            end: s,
            q_start: c.limit_stress(),
            q_end: (q_end * c.friction.0, q_end * c.friction.1),
        })
    }
}
