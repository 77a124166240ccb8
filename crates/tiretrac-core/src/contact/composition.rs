//! What a contact model is composed of besides its pressure distribution: the friction
//! bounding the adhesion region and acting in sliding, the sliding and transition stresses, the
//! adhesion stress, the displacements of the aligning moment and the carcass term. Each
//! model states its composition once, in its own file
//! ([`ContactModel::COMPOSITION`](crate::ContactModel::COMPOSITION)); the contact-patch
//! engine evaluates any composition for any pressure, and its presets are the
//! registry's compositions.

use crate::contact::regions::Carcass;
use crate::num::scalar::Scalar;
use crate::types::params::TireValues;

/// The friction coefficient that bounds the adhesion region, eq. (20).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum LimitFriction {
    /// The static coefficient `mu0` (HSRI-NBS-II/III, Goodyear, Sakai).
    Static,
    /// The dynamic `mu = mu0 (1 - As Vs)` at the full-sliding speed, eq. (30)
    /// (HSRI-NBS-I, "instead of `mu0`", p. 22).
    SpeedDependent,
}

/// The friction coefficients of the sliding region.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SlidingFriction {
    /// `mu0` throughout (Goodyear, "constant friction").
    Static,
    /// `mu = mu0 (1 - As Vs)`, eq. (30), at `Vs = Vc` (HSRI models).
    SpeedDependent,
    /// Constant orthotropic `mu_x`, `mu_y` of the tire (Sakai, Figure 20).
    Orthotropic,
}

/// The shear stress of the sliding region.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SlidingLaw {
    /// The tread displacement stays at its adhesion-limit value, so the stress stays
    /// `q_a e` (HSRI-NBS-I, eq. 28-29). Equals `mu qz` only for uniform pressure.
    FrozenDisplacement,
    /// `w q = (Fz/L) p(t) (mu_x cos theta, mu_y sin theta)`, opposing the sliding
    /// velocity (HSRI-NBS-II/III eq. 51-52; Sakai eq. 106).
    SlidingVelocity,
    /// `w q = (Fz/L) p(t) (mu_x e_x, mu_y e_y)` along the adhesion stress, opposing the
    /// slip-modulus vector (Goodyear eq. 82).
    SlipModulus,
}

/// The transition region between the adhesion limit `a` and the transition limit
/// `s` (eq. 59 for this pressure), where the stress turns from the adhesion-limit
/// stress `q_a e` to the sliding stress `q_s`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Transition {
    /// Instantaneous transition at `a` (HSRI-NBS-I, Goodyear, Sakai).
    None,
    /// Displacements (and stresses) linear in `xi` from `q_a e` at `a` to `q_s(s)` at
    /// `s` (HSRI-NBS-II, eq. 61-62).
    Linear,
    /// The local friction vector turns from the limit friction along `e` at `a` to the
    /// sliding stress at `s`: `w q = (1 - g) q_s(t) + g mu_lim (Fz/L) p(t) e` with
    /// `g = (a/t)(s - t)/(s - a)`. For parabolic pressure this is the parabola through
    /// the displacements at `a`, `s` and zero at the exit (HSRI-NBS-III, the
    /// reconstructed eq. 120-123); for any pressure it keeps `|q| <= mu0 qz`.
    Parabolic,
}

/// The adhesion-region stress.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum AdhesionStress {
    /// Elastic, `w q = (w kx u, w ky v)` with `u = xi sx/(1-sx)`, `v = xi sy/(1-sx)`
    /// (eq. 13-16).
    Elastic,
    /// Elastic plus Sakai's effective tractive effort, `w qy += w qx tan(alpha)`
    /// (eq. 100-101; not part of the adhesion limit, footnote 9).
    TractiveEffort,
}

/// Which displacements enter the aligning moment, eq. (25).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Moment {
    /// No aligning moment is derived (HSRI-NBS-I, p. 26): `Traction::mz` is `None`.
    None,
    /// The tread's own displacements: kinematic in adhesion, elastic (`q / k`)
    /// elsewhere (HSRI-NBS-II/III, Goodyear).
    Tread,
    /// Sakai's simplified displacements (eq. 114, Figure 21): `u = 0`,
    /// `v = xi tan(alpha)` up to `a`, then linear to 0 at the exit.
    Simplified,
}

/// The carcass term of the aligning moment (eq. 23-26).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum CarcassTerm {
    /// No translation (Goodyear eq. 90; HSRI-NBS-I).
    Rigid,
    /// Springs `Kx`, `Ky` translate the base: `Fx Fy (1/Kx - 1/Ky)` (HSRI-NBS-II/III).
    Springs,
    /// A base translating laterally on `Ky` only: `-Fx Fy / Ky` (Sakai eq. 113).
    LateralSpring,
}

/// The assumptions a contact model is composed of: what each model file states about its
/// model (its row of the report's comparison), and what the contact-patch engine
/// ([`ContactPatchModel`](crate::ContactPatchModel)) evaluates for any pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Composition {
    /// Friction bounding the adhesion region.
    pub limit_friction: LimitFriction,
    /// Friction of the sliding region.
    pub friction: SlidingFriction,
    /// Sliding-region stress.
    pub sliding: SlidingLaw,
    /// Transition region.
    pub transition: Transition,
    /// Adhesion-region stress.
    pub adhesion: AdhesionStress,
    /// Displacements of the aligning moment.
    pub moment: Moment,
    /// Carcass term of the aligning moment.
    pub carcass: CarcassTerm,
}

impl Composition {
    /// The report's general brush model (pp. 9-20: eq. 17-27, with the friction of
    /// eq. 30) before each model makes its own choices: the adhesion region bounded by
    /// the static `mu0`, an elastic adhesion stress, the speed-dependent friction
    /// opposing the sliding velocity in sliding, no transition region, the tread's own
    /// displacements in the aligning moment and the carcass springs `Kx`, `Ky`. A model
    /// states how it differs: `Composition { transition: Transition::Linear,
    /// ..Composition::GENERAL }`.
    pub const GENERAL: Composition = Composition {
        limit_friction: LimitFriction::Static,
        friction: SlidingFriction::SpeedDependent,
        sliding: SlidingLaw::SlidingVelocity,
        transition: Transition::None,
        adhesion: AdhesionStress::Elastic,
        moment: Moment::Tread,
        carcass: CarcassTerm::Springs,
    };

    /// Whether the composition has an aligning moment (every [`Moment`] but
    /// [`Moment::None`]).
    #[must_use]
    pub const fn has_aligning_moment(&self) -> bool {
        !matches!(self.moment, Moment::None)
    }

    /// The carcass of the [`CarcassTerm`] for the tire values `tire` (eq. 23-26): the
    /// tire's springs `Kx`, `Ky`; a base on `Ky` alone (`1/Kx = 0`, Sakai eq. 113); rigid,
    /// and rigid too without an aligning moment.
    #[inline(always)]
    #[must_use]
    pub fn carcass<T: Scalar>(&self, tire: &impl TireValues<T>) -> Carcass<T> {
        match (self.has_aligning_moment(), self.carcass) {
            (false, _) | (_, CarcassTerm::Rigid) => Carcass::Rigid,
            (true, CarcassTerm::Springs) => Carcass::of(tire),
            (true, CarcassTerm::LateralSpring) => Carcass::Springs {
                kx: T::cst(f64::INFINITY),
                ky: tire.carcass_stiffness_y(),
            },
        }
    }
}
