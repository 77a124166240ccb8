//! The general contact-patch engine: a traction model composed of the report's
//! pieces, for any pressure distribution.
//!
//! The report describes every model as a combination of a few assumptions: the pressure
//! distribution ("approximated analytically or taken graphically from traction test
//! results", p. 44), the friction law, the direction of the sliding stress, the
//! transition between adhesion and sliding and the carcass. [`ContactPatchModel`] makes
//! that composition explicit ([`Composition`]) and evaluates it for any
//! [`PressureDistribution`], including one tabulated from a measured footprint:
//!
//! - the adhesion limit, eq. (20), and the transition limit, eq. (59), are found by a
//!   bracketed root finder ("In the case of arbitrary contact pressures, iteration of
//!   Equation (20) will be necessary", p. 19), to [`LIMIT_TOLERANCE`];
//! - the forces (eq. 21-22) and the aligning moment (eq. 25) are integrals of the
//!   region fields, in closed form for every pressure that is a polynomial on its
//!   pieces (uniform, parabolic, trapezoid, tables of any length: the fields are
//!   polynomials in `xi` times the pressure, and the pressure's integrals are exact sums
//!   over its linear pieces, kept as running sums in a table), and by adaptive
//!   Gauss-Kronrod quadrature on sub-intervals bisected until the error estimate is
//!   below [`QUADRATURE_TOLERANCE`] for the power law (and as the reference of the
//!   tests, [`ContactPatchModel::quadrature_traction`]);
//! - the five models are presets ([`ContactPatchModel::preset`]); with their own
//!   pressure they reproduce the closed forms to rounding (tested to `1e-9`), which stay
//!   the fast path.
//!
//! Derivation, accuracy and cost: `docs/derivations/07-contact-patch-engine.md`.
//!
//! ```
//! use tiretrac_core::engine::{ContactPatchModel, PressureDistribution, Tabulated};
//! use tiretrac_core::{ModelName, OperatingPoint, TireParams, TractionModel};
//!
//! // A measured-looking footprint, peak shifted toward the leading edge.
//! let xi = [0.0, 0.1, 0.25, 0.4, 0.6, 0.8, 1.0];
//! let q = [0.0, 40.0, 62.0, 60.0, 48.0, 30.0, 0.0];
//! let pressure = PressureDistribution::Tabulated(Tabulated::new(&xi, &q)?);
//! // The report's name of the model, or its registry name "hsri_nbs_3".
//! let name: ModelName = "HSRI-NBS-III".parse()?;
//! let model = ContactPatchModel::preset(name, TireParams::fr70_14())
//!     .ok_or("no preset")?
//!     .with_pressure(pressure);
//! let t = model.evaluate(&OperatingPoint::new(0.1, 4f64.to_radians(), 1000.0, 25.0))?;
//! assert!(t.fx < 0.0 && t.fy < 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod closed;
mod numerics;

pub use crate::contact::pressure::table::{
    PowerLaw, PressureDistribution, PressureError, Tabulated, Trapezoidal, TABLE_CAPACITY,
};
pub use numerics::{LIMIT_TOLERANCE, QUADRATURE_TOLERANCE};

use crate::contact::composition::{
    AdhesionStress, Composition, LimitFriction, Moment, SlidingFriction, SlidingLaw, Transition,
};
use crate::contact::friction::tire_friction;
use crate::contact::model::{ContactModel, Kernel};
use crate::contact::pressure::AdhesionLimit;
use crate::contact::regions::prescribed::{elastic_gradient, tractive_effort_gradient};
use crate::contact::regions::transition::adhesion_limit_stress;
use crate::contact::regions::{
    region_at, Adhesion, Carcass, FrozenSliding, LinearRegion, LinearTransition,
    ParabolicTransition, RegionField, RelaxingSliding, Sliding, SlidingStress as Stress,
    TreadPoint,
};
use crate::models::model::{ClosedForm, TractionModel};
use crate::models::ModelName;
use crate::num::quadrature::integrate_components;
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
use crate::types::params::TireParams;
use crate::types::patch::{PatchPoint, Region};
use crate::types::slip::Slip;
use crate::types::traction::{Traction, TractionMode};
use numerics::{first_crossing, region_tolerance};

/// A traction model composed of [`Composition`] and a [`PressureDistribution`], evaluated
/// by root finding and quadrature. See the [module documentation](self).
///
/// Two models are equal when tire, pressure and pieces are (whether built by
/// [`preset`](Self::preset) or from the pieces; only the name differs).
#[derive(Debug, Clone)]
pub struct ContactPatchModel {
    tire: TireParams,
    pressure: PressureDistribution,
    pieces: Composition,
    /// The model of the preset it was built from, and the preset's name.
    preset: Option<(ModelName, &'static str)>,
}

impl PartialEq for ContactPatchModel {
    fn eq(&self, other: &Self) -> bool {
        self.tire == other.tire && self.pressure == other.pressure && self.pieces == other.pieces
    }
}

/// The engine's pressure as the region values hold it.
type Shape<'a> = &'a PressureDistribution;

/// One region of the engine's contact: a region value of the closed forms, with the
/// engine's pressure. Its field is the region value's own; the engine integrates it in
/// closed form (`closed`) or by quadrature.
#[derive(Debug, Clone, Copy)]
enum Piece<'a> {
    /// Elastic adhesion stress, kinematic displacements (eq. 13-16).
    Adhesion(Adhesion<'a>),
    /// Adhesion with Sakai's tractive effort or simplified displacements (eq. 110, 114).
    Linear(LinearRegion<'a>),
    /// HSRI-NBS-II's linear transition (eq. 61-62).
    LinearTransition(LinearTransition<'a>),
    /// The parabolic transition (HSRI-NBS-III; for any pressure, the friction vector
    /// interpolated).
    ParabolicTransition(ParabolicTransition<'a, f64, TireParams, Shape<'a>>),
    /// HSRI-NBS-I's frozen sliding displacement (eq. 28-29), with uniform pressure.
    Frozen(FrozenSliding<'a>),
    /// Sliding stress proportional to the pressure, elastic displacements.
    Sliding(Sliding<'a, f64, TireParams, Shape<'a>>),
    /// Sliding stress proportional to the pressure, Sakai's relaxing displacements.
    Relaxing(Relaxing<'a>),
}

/// Sakai's sliding region with the engine's pressure.
type Relaxing<'a> = RelaxingSliding<'a, f64, TireParams, Shape<'a>>;

impl Piece<'_> {
    /// The region value's field at `xi` \[length\].
    fn field(&self, xi: f64) -> TreadPoint {
        match self {
            Piece::Adhesion(r) => r.field(xi),
            Piece::Linear(r) => r.field(xi),
            Piece::LinearTransition(r) => r.field(xi),
            Piece::ParabolicTransition(r) => r.field(xi),
            Piece::Frozen(r) => r.field(xi),
            Piece::Sliding(r) => r.field(xi),
            Piece::Relaxing(r) => r.field(xi),
        }
    }
}

/// What one operating point fixes: the limits and the regions.
struct Contact<'a> {
    l: f64,
    /// `Fz` \[force\].
    fz: f64,
    /// Adhesion limit `xi_a / L`.
    a: f64,
    /// Transition limit `xi_s / L` (`>= a`).
    s: f64,
    /// The adhesion, transition and sliding regions.
    regions: [Piece<'a>; 3],
    /// Sakai's simplified displacements behind the adhesion limit (eq. 114: `u = 0`,
    /// `v` linear from its adhesion-limit value to 0 at the exit), for the regions whose
    /// own displacements are others when the moment uses them.
    relaxed: [Option<Relaxing<'a>>; 3],
    /// The pressure.
    pressure: Shape<'a>,
}

impl Contact<'_> {
    /// The field at `xi` \[length\] of the region `region`: its own, with Sakai's
    /// simplified displacements where the moment uses them.
    fn field(&self, region: Region, xi: f64) -> TreadPoint {
        let k = match region {
            Region::Adhesion => 0,
            Region::Transition => 1,
            _ => 2,
        };
        let mut p = self.regions[k].field(xi);
        if let Some(r) = &self.relaxed[k] {
            let d = r.field(xi);
            (p.u, p.v) = (d.u, d.v);
        }
        p
    }

    /// The fields at `xi` \[length\] of the region `region`: its [`field`](Self::field)
    /// and the pressure.
    fn point(&self, region: Region, xi: f64) -> PatchPoint {
        let p = self.field(region, xi);
        PatchPoint {
            xi,
            pressure: self.pressure.line_load(self.fz, self.l, xi),
            qx: p.qx,
            qy: p.qy,
            u: p.u,
            v: p.v,
            region,
        }
    }
}

/// The preset name of the contact model `M`, `"contact_patch:<registry name>"`, formed
/// at compile time.
fn preset_name_of<M: ContactModel>(_: &ClosedForm<M>) -> &'static str {
    PresetName::<M>::NAME
}

/// Longest preset name, in bytes.
const PRESET_NAME_CAPACITY: usize = 64;

/// `prefix` followed by `name`, in a fixed array (a longer name fails to compile).
const fn joined(prefix: &str, name: &str) -> [u8; PRESET_NAME_CAPACITY] {
    let (a, b) = (prefix.as_bytes(), name.as_bytes());
    let mut out = [0u8; PRESET_NAME_CAPACITY];
    let mut i = 0;
    while i < a.len() {
        out[i] = a[i];
        i += 1;
    }
    let mut j = 0;
    while j < b.len() {
        out[a.len() + j] = b[j];
        j += 1;
    }
    out
}

/// The preset name of `M` as a constant.
struct PresetName<M>(core::marker::PhantomData<M>);

impl<M: ContactModel> PresetName<M> {
    const PREFIX: &'static str = "contact_patch:";
    const LEN: usize = Self::PREFIX.len() + M::NAME.len();
    const BYTES: [u8; PRESET_NAME_CAPACITY] = joined(Self::PREFIX, M::NAME);
    const NAME: &'static str = match core::str::from_utf8(Self::BYTES.split_at(Self::LEN).0) {
        Ok(s) => s,
        Err(_) => ContactPatchModel::NAME,
    };
}

impl ContactPatchModel {
    /// Name of a contact-patch model built from the pieces, in errors and results (a
    /// preset's is `"contact_patch:<registry name>"`).
    pub const NAME: &'static str = "contact_patch";

    /// The model of `pieces` with `pressure` for `tire`.
    #[must_use]
    pub const fn new(
        tire: TireParams,
        pressure: PressureDistribution,
        pieces: Composition,
    ) -> Self {
        Self {
            tire,
            pressure,
            pieces,
            preset: None,
        }
    }

    /// The engine form of the registered model `name` with its own pressure (for a
    /// name given as text, `"HSRI-NBS-I".parse::<ModelName>()`: registry names, the
    /// report's names and aliases), or `None` for a model without a preset.
    #[must_use]
    pub fn preset(name: ModelName, tire: TireParams) -> Option<Self> {
        let model = name.build(tire);
        let (pieces, pressure) = model.contact_composition();
        let preset_name = {
            use crate::models::AnyModel;
            crate::models::dispatch!(&model, m => preset_name_of(m))
        };
        Some(Self {
            tire,
            pressure: PressureDistribution::from(pressure),
            pieces,
            preset: Some((name, preset_name)),
        })
    }

    /// The same model with another pressure distribution.
    #[must_use]
    pub fn with_pressure(mut self, pressure: PressureDistribution) -> Self {
        self.pressure = pressure;
        self
    }

    /// The pressure distribution.
    #[must_use]
    pub const fn pressure(&self) -> &PressureDistribution {
        &self.pressure
    }

    /// The pieces.
    #[must_use]
    pub const fn pieces(&self) -> &Composition {
        &self.pieces
    }

    /// The model of the preset this one was built from, if any (its pressure may have
    /// been replaced since).
    #[must_use]
    pub const fn preset_name(&self) -> Option<ModelName> {
        match self.preset {
            Some((name, _)) => Some(name),
            None => None,
        }
    }

    /// Limits, stresses and friction at a checked `op` with `Fz > 0`.
    fn contact<'a>(&'a self, op: &OperatingPoint, slip: &Slip) -> Contact<'a> {
        let tire = &self.tire;
        let slip = *slip;
        let l = tire.contact_length();
        let mu0 = tire.static_friction();
        // eq. (30) at Vs = Vc from the slip state.
        let mu = tire_friction(tire, slip.sliding_speed(op.v));
        let mu_lim = match self.pieces.limit_friction {
            LimitFriction::Static => mu0,
            LimitFriction::SpeedDependent => mu,
        };
        // eq. (20): (2/L) |S| a = mu Fz p(a), first crossing.
        let grip = mu_lim * op.fz;
        let a = first_crossing(&self.pressure, grip, 2.0 * slip.slip_modulus);
        let qa = if a >= 1.0 {
            // Complete adhesion: the stress at the exit, below the limit.
            2.0 * slip.slip_modulus / l
        } else {
            grip / l * self.pressure.shape(a)
        };
        let (mux, muy) = match self.pieces.friction {
            SlidingFriction::Static => (mu0, mu0),
            SlidingFriction::SpeedDependent => (mu, mu),
            SlidingFriction::Orthotropic => (tire.sliding_friction_x(), tire.sliding_friction_y()),
        };
        let (dx, dy) = match self.pieces.sliding {
            SlidingLaw::SlipModulus | SlidingLaw::FrozenDisplacement => slip.stress_direction,
            SlidingLaw::SlidingVelocity => slip.sliding_direction,
        };
        let m = (mux * dx, muy * dy);
        let s = match self.pieces.transition {
            Transition::None => a,
            Transition::Linear | Transition::Parabolic => {
                // eq. (59): xi_s = mu wqz(xi_s)(1 - sx)(1/(w kx) + 1/(w ky))/hypot(sx, sy),
                // with the sliding friction's magnitude; at lock 0, without slip 1.
                let one_minus = 1.0 - slip.sx;
                let s = if slip.slip_norm <= 0.0 {
                    1.0
                } else if one_minus <= 0.0 {
                    0.0
                } else {
                    let compliance =
                        1.0 / tire.braking_stiffness() + 1.0 / tire.cornering_stiffness();
                    let r = libm::hypot(m.0, m.1) * op.fz * one_minus * compliance;
                    first_crossing(&self.pressure, r, 2.0 * slip.slip_norm)
                };
                s.max(a)
            }
        };
        let fz = op.fz;
        let limit = AdhesionLimit {
            fraction: a,
            stress: qa,
        };
        let stress = Stress::new(tire, &self.pressure, fz, m);
        let simplified = self.pieces.moment == Moment::Simplified;
        // eq. (114) behind the adhesion limit: Sakai's sliding region.
        let relaxing = RelaxingSliding {
            stress,
            start: a,
            start_displacement: (0.0, a * l * slip.sy),
        };
        let adhesion = match (self.pieces.adhesion, simplified) {
            (AdhesionStress::Elastic, false) => Piece::Adhesion(Adhesion { tire, slip, limit }),
            (kind, _) => Piece::Linear(LinearRegion {
                tire,
                stress_gradient: match kind {
                    AdhesionStress::Elastic => elastic_gradient(tire, &slip),
                    AdhesionStress::TractiveEffort => tractive_effort_gradient(tire, &slip),
                },
                // eq. (114): u = 0, v = xi tan(alpha); else the kinematic displacements.
                displacement_gradient: if simplified {
                    (0.0, slip.sy)
                } else {
                    (slip.sx_rolling, slip.sy_rolling)
                },
                end: a,
            }),
        };
        let frozen = self.pieces.sliding == SlidingLaw::FrozenDisplacement;
        let sliding = if frozen && matches!(self.pressure, PressureDistribution::Uniform) {
            // The report's frozen displacement (eq. 28-29): the stress q_a e, which for
            // uniform pressure is the local friction stress mu qz.
            Piece::Frozen(FrozenSliding {
                adhesion: Adhesion { tire, slip, limit },
            })
        } else if frozen {
            // Any other pressure: the frozen displacement's direction e with the local
            // friction stress mu qz (document 7, section 7.8): bounded by friction, mu Fz
            // at lock, continuous with the adhesion stress at the limit.
            Piece::Sliding(Sliding { stress, start: s })
        } else if simplified {
            Piece::Relaxing(relaxing)
        } else {
            Piece::Sliding(Sliding { stress, start: s })
        };
        let q_start = adhesion_limit_stress(&slip, limit);
        let transition = if self.pieces.transition == Transition::Parabolic && !frozen {
            Piece::ParabolicTransition(ParabolicTransition {
                stress,
                q_start,
                start: a,
                end: s,
            })
        } else {
            // Linear to the sliding stress at `s` (a frozen sliding stress is `q_a e`
            // throughout, so its transition is constant); empty without a transition
            // (`s = a`).
            let q = sliding.field(s * l);
            Piece::LinearTransition(LinearTransition {
                tire,
                start: a,
                end: s,
                q_start,
                q_end: (q.qx, q.qy),
            })
        };
        let relax = |piece: &Piece| {
            (simplified && !matches!(piece, Piece::Relaxing(_))).then_some(relaxing)
        };
        Contact {
            l,
            fz,
            a,
            s,
            relaxed: [None, relax(&transition), relax(&sliding)],
            regions: [adhesion, transition, sliding],
            pressure: &self.pressure,
        }
    }

    /// Forces, moment, limits and mode at a checked `op` with `Fz > 0`.
    fn solve(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error> {
        let c = self.contact(op, slip);
        let l = c.l;
        let spans = [
            (Region::Adhesion, 0.0, c.a.min(1.0)),
            (Region::Transition, c.a, c.s),
            (Region::Sliding, c.s, 1.0),
        ];
        let mut sum = [0.0; 3];
        if closed::has_closed_form(&self.pressure) {
            for (region, lo, hi) in spans {
                let part =
                    closed::region_integral(&c, region, lo, hi).ok_or(Error::OutOfDomain {
                        model: self.name(),
                        reason: DomainError::Undefined("the pressure has no closed-form integrals"),
                    })?;
                for (acc, x) in sum.iter_mut().zip(part) {
                    *acc += x;
                }
            }
        } else {
            sum = self.quadrature(&c, op, spans)?;
        }
        // eq. (21)-(22): F = -w int q dxi; eq. (25): the tread part of Mz.
        let (fx, fy) = (-l * sum[0], -l * sum[1]);
        let tread = l * sum[2];
        let mz = match self.pieces.moment {
            Moment::None => None,
            _ => Some(tread + TractionModel::carcass_moment(self, fx, fy)),
        };
        Ok(Traction {
            fx,
            fy,
            mz,
            adhesion_limit: c.a,
            transition_limit: c.s,
            mode: TractionMode::from_limits(c.a, c.s),
        })
    }
    /// `[int w qx, int w qy, int m]` over the contact by adaptive quadrature of each
    /// region's own field (the power law, whose integrals have no closed form).
    fn quadrature(
        &self,
        c: &Contact<'_>,
        op: &OperatingPoint,
        spans: [(Region, f64, f64); 3],
    ) -> Result<[f64; 3], Error> {
        let l = c.l;
        let breaks = self.pressure.breakpoints();
        let tolerance = region_tolerance([op.fz / l, op.fz / l, op.fz]);
        let not_converged = |_| Error::OutOfDomain {
            model: self.name(),
            reason: DomainError::Undefined(
                "the contact-patch quadrature did not reach its tolerance",
            ),
        };
        let mut sum = [0.0; 3];
        for (region, lo, hi) in spans {
            // Each region's own field over its span, at t = xi / L.
            let integrand = |t: f64| {
                let xi = t * l;
                let p = c.field(region, xi);
                [p.qx, p.qy, p.moment_density(xi, l)]
            };
            let part = integrate_components(&integrand, lo, hi, &breaks, &tolerance)
                .map_err(not_converged)?;
            for (acc, x) in sum.iter_mut().zip(part) {
                *acc += x;
            }
        }
        Ok(sum)
    }

    /// `[int w qx, int w qy, int m]` over the contact at `op` by adaptive quadrature of
    /// the region fields, whatever the pressure: the reference against which the closed
    /// forms are tested (`tests/tests/engine.rs`).
    ///
    /// # Errors
    /// As [`evaluate`](TractionModel::evaluate), and `OutOfDomain` if the quadrature
    /// does not reach [`QUADRATURE_TOLERANCE`].
    pub fn quadrature_traction(&self, op: &OperatingPoint) -> Result<Traction, Error> {
        let closed = self.evaluate(op)?;
        if op.fz <= 0.0 {
            return Ok(closed);
        }
        let slip = Slip::new(op, &self.tire);
        let c = self.contact(op, &slip);
        let spans = [
            (Region::Adhesion, 0.0, c.a.min(1.0)),
            (Region::Transition, c.a, c.s),
            (Region::Sliding, c.s, 1.0),
        ];
        let sum = self.quadrature(&c, op, spans)?;
        let (fx, fy) = (-c.l * sum[0], -c.l * sum[1]);
        let mz = closed
            .mz
            .map(|_| c.l * sum[2] + TractionModel::carcass_moment(self, fx, fy));
        Ok(Traction {
            fx,
            fy,
            mz,
            ..closed
        })
    }
}

impl TractionModel for ContactPatchModel {
    fn name(&self) -> &'static str {
        match self.preset {
            Some((_, name)) => name,
            None => Self::NAME,
        }
    }

    fn tire(&self) -> &TireParams {
        &self.tire
    }

    fn has_aligning_moment(&self) -> bool {
        self.pieces.has_aligning_moment()
    }

    /// The composition's carcass ([`Composition::carcass`]).
    fn carcass(&self) -> Carcass {
        self.pieces.carcass(&self.tire)
    }

    fn with_tire(&self, tire: TireParams) -> Self {
        Self {
            tire,
            ..self.clone()
        }
    }

    fn evaluate_unchecked(&self, op: &OperatingPoint, slip: &Slip) -> Result<Traction, Error> {
        self.solve(op, slip)
    }

    fn field_unchecked(
        &self,
        op: &OperatingPoint,
        slip: &Slip,
        xi: f64,
    ) -> Result<PatchPoint, Error> {
        let c = self.contact(op, slip);
        Ok(c.point(region_at(c.a, c.s, xi, c.l), xi))
    }
}
