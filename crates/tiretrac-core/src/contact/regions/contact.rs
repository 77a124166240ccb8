//! A contact as one value: its regions (each with its pointwise field and its closed-form
//! integral, [`RegionValue`]), its pressure and its limits. A model builds it from
//! the slip state; [`Contact::forces`] sums the integrals and adds the model's carcass term,
//! [`Contact::patch_point`] evaluates the field of the region that holds `xi`. So the
//! forces, the moment and the patch pictures come from one description.

use super::{carcass_moment, RegionForces};
use crate::contact::model::Forces;
use crate::contact::pressure::{AdhesionLimit, Pressure};
use crate::num::scalar::Scalar;
use crate::types::params::{TireParams, TireValues};
use crate::types::patch::{PatchPoint, Region, TreadPoint};

/// One region of the contact length as a value: its kind and its field, for any
/// pressure distribution ([`PressureShape`](crate::contact::pressure::PressureShape)). Where it
/// lies follows from its kind and the contact's limits `a = xi_a/L`, `s = xi_s/L`:
/// adhesion `0..a`, transition `a..s`, sliding `s..1` ([`region_at`]). `T` is the
/// kernels' number type ([`Scalar`]).
pub trait RegionField<T: Scalar = f64> {
    /// Which kind of region it is (where it lies, and the patch pictures).
    const REGION: Region;

    /// The field at `xi` \[length\] (meaningful inside the region).
    fn field(&self, xi: T) -> TreadPoint<T>;
}

/// A region value with the closed form of its field's integrals (`Fx = -int w qx`,
/// `Fy = -int w qy`, the tread part of eq. 25): every region with the core's
/// closed-form [`Pressure`]. Every implementation is tested against quadrature of its
/// own field.
pub trait RegionValue<T: Scalar = f64>: RegionField<T> {
    /// Whether the region is empty (ends where it starts, or before).
    fn is_empty(&self) -> T::Mask;

    /// The closed-form integrals over the region, which is not empty, and without
    /// `MOMENT` only its forces: the moment is then not computed and left zero (a region
    /// whose moment is plain arithmetic may compute it anyway; the compiler drops it when
    /// unused).
    fn nonempty_integral<const MOMENT: bool>(&self) -> RegionForces<T>;

    /// The closed-form integrals over the region, zero for an empty one:
    /// [`nonempty_integral`](RegionValue::nonempty_integral) unless
    /// [`is_empty`](RegionValue::is_empty).
    #[inline(always)]
    fn integral_with<const MOMENT: bool>(&self) -> RegionForces<T> {
        T::branch(
            self.is_empty(),
            RegionForces::zero,
            #[inline(always)]
            || self.nonempty_integral::<MOMENT>(),
        )
    }

    /// The closed-form integrals over the region:
    /// [`integral_with`](RegionValue::integral_with) with the moment.
    #[inline(always)]
    fn integral(&self) -> RegionForces<T> {
        self.integral_with::<true>()
    }
}

/// The regions of a contact, in order from the contact entry: a tuple of
/// [`RegionValue`]s.
pub trait Regions<T: Scalar = f64> {
    /// The sum of the regions' integrals.
    fn total(&self) -> RegionForces<T> {
        self.total_with::<true>()
    }

    /// The sum of the regions' [`integral_with`](RegionValue::integral_with) (without
    /// `MOMENT`: the forces only, the moment left zero).
    fn total_with<const MOMENT: bool>(&self) -> RegionForces<T>;

    /// The sum of the integrals of the regions of kind `kind` (zero without one).
    fn integral_of(&self, kind: Region) -> RegionForces<T>;

    /// The field at `xi` of the (first) region of kind `kind`, else of the last region.
    fn field_of(&self, kind: Region, xi: T) -> TreadPoint<T>;
}

/// `region`'s integral if it is of kind `kind`, else zero.
fn integral_if<T: Scalar, R: RegionValue<T>>(region: &R, kind: Region) -> RegionForces<T> {
    if R::REGION == kind {
        region.integral()
    } else {
        RegionForces::zero()
    }
}

impl<T: Scalar, A: RegionValue<T>, B: RegionValue<T>> Regions<T> for (A, B) {
    #[inline(always)]
    fn total_with<const MOMENT: bool>(&self) -> RegionForces<T> {
        self.0.integral_with::<MOMENT>() + self.1.integral_with::<MOMENT>()
    }

    fn integral_of(&self, kind: Region) -> RegionForces<T> {
        integral_if(&self.0, kind) + integral_if(&self.1, kind)
    }

    fn field_of(&self, kind: Region, xi: T) -> TreadPoint<T> {
        if A::REGION == kind {
            self.0.field(xi)
        } else {
            self.1.field(xi)
        }
    }
}

impl<T: Scalar, A: RegionValue<T>, B: RegionValue<T>, C: RegionValue<T>> Regions<T> for (A, B, C) {
    #[inline(always)]
    fn total_with<const MOMENT: bool>(&self) -> RegionForces<T> {
        self.0.integral_with::<MOMENT>()
            + self.1.integral_with::<MOMENT>()
            + self.2.integral_with::<MOMENT>()
    }

    fn integral_of(&self, kind: Region) -> RegionForces<T> {
        integral_if(&self.0, kind) + integral_if(&self.1, kind) + integral_if(&self.2, kind)
    }

    fn field_of(&self, kind: Region, xi: T) -> TreadPoint<T> {
        if A::REGION == kind {
            self.0.field(xi)
        } else if B::REGION == kind {
            self.1.field(xi)
        } else {
            self.2.field(xi)
        }
    }
}

/// The carcass of a model: how the tread base moves with the forces (eq. 23-26).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Carcass<T = f64> {
    /// The base does not move (HSRI-NBS-I's rigid wheel, Goodyear's eq. 90): no
    /// carcass term.
    Rigid,
    /// The base translates on springs of rates `kx`, `ky` \[force/length\] (infinite:
    /// rigid in that direction): `Mz += Fx Fy (1/Kx - 1/Ky)`
    /// ([`carcass_moment`]).
    Springs {
        /// Longitudinal rate `Kx`.
        kx: T,
        /// Lateral rate `Ky`.
        ky: T,
    },
}

impl Carcass {
    /// The tire's own carcass springs `Kx`, `Ky` (HSRI-NBS-II/III).
    #[inline]
    #[must_use]
    pub const fn of_tire(tire: &TireParams) -> Self {
        Carcass::Springs {
            kx: tire.carcass_stiffness_x(),
            ky: tire.carcass_stiffness_y(),
        }
    }
}

impl<T: Scalar> Carcass<T> {
    /// The tire's own carcass springs `Kx`, `Ky`, in any number type.
    #[inline(always)]
    #[must_use]
    pub fn of(tire: &impl TireValues<T>) -> Self {
        Carcass::Springs {
            kx: tire.carcass_stiffness_x(),
            ky: tire.carcass_stiffness_y(),
        }
    }

    /// The carcass part of the aligning moment for the forces `fx`, `fy`.
    #[inline(always)]
    #[must_use]
    pub fn moment(self, fx: T, fy: T) -> T {
        match self {
            Carcass::Rigid => T::cst(0.0),
            Carcass::Springs { kx, ky } => carcass_moment(fx, fy, kx, ky),
        }
    }
}

/// A model's contact at one operating point: its regions, its pressure distribution and
/// its limits. The carcass is the model's own ([`ContactModel::carcass`](crate::ContactModel::carcass)),
/// added by [`forces`](Contact::forces). `T` is the kernels' number type ([`Scalar`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact<R, T = f64> {
    /// The regions, from the contact entry to the exit.
    pub regions: R,
    /// The pressure distribution.
    pub pressure: Pressure,
    /// The adhesion limit: `xi_a / L` and the stress there.
    pub adhesion_limit: AdhesionLimit<T>,
    /// `xi_s / L` (equal to `xi_a / L` without a transition region).
    pub transition_limit: T,
}

impl<R, T: Copy> Contact<R, T> {
    /// The contact of a model without a transition region: the regions, the pressure and
    /// the adhesion limit, where sliding begins (`xi_s = xi_a`).
    #[inline(always)]
    #[must_use]
    pub fn without_transition(regions: R, pressure: Pressure, limit: AdhesionLimit<T>) -> Self {
        Contact {
            regions,
            pressure,
            adhesion_limit: limit,
            transition_limit: limit.fraction,
        }
    }
}

impl<T: Scalar, R: Regions<T>> Contact<R, T> {
    /// Forces, moment (tread part plus the `carcass` term; `None` for a model that
    /// defines no aligning moment) and limits: the sum of the regions' integrals, in any
    /// number type.
    #[inline(always)]
    #[must_use]
    pub fn forces(&self, carcass: Option<Carcass<T>>) -> Forces<T> {
        self.forces_with::<true>(carcass)
    }

    /// [`forces`](Contact::forces), and without `MOMENT` only the forces and limits:
    /// no moment term is computed (the carcass is not used) and `mz` is `None`.
    #[inline(always)]
    #[must_use]
    pub fn forces_with<const MOMENT: bool>(&self, carcass: Option<Carcass<T>>) -> Forces<T> {
        let f = self.regions.total_with::<MOMENT>();
        Forces {
            fx: f.fx,
            fy: f.fy,
            mz: if MOMENT {
                carcass.map(|c| f.mz + c.moment(f.fx, f.fy))
            } else {
                None
            },
            adhesion_limit: self.adhesion_limit.fraction,
            transition_limit: self.transition_limit,
        }
    }
}

impl<R> Contact<R> {
    /// The kind of region that holds `xi` on a contact of length `l` ([`region_at`]).
    #[must_use]
    pub fn region_at(&self, xi: f64, l: f64) -> Region {
        region_at(self.adhesion_limit.fraction, self.transition_limit, xi, l)
    }
}

/// The kind of region that holds `xi` on a contact of length `l` with the adhesion limit
/// `a = xi_a/L` and the transition limit `s = xi_s/L`: the first non-empty one of
/// adhesion `0..a`, transition `a..s` and sliding `s..1` that ends after `xi`, else (at
/// the exit) the last non-empty one.
#[must_use]
pub fn region_at(a: f64, s: f64, xi: f64, l: f64) -> Region {
    let (transition, sliding) = (a < s, s < 1.0);
    if (0.0 < a && xi < a * l) || !(transition || sliding) {
        Region::Adhesion
    } else if (transition && xi < s * l) || !sliding {
        Region::Transition
    } else {
        Region::Sliding
    }
}

impl<R: Regions> Contact<R> {
    /// The fields at `xi` \[length\], `0 <= xi <= L`, at load `fz` on a contact of length
    /// `l`: the pressure and the field of the region that holds `xi`.
    #[must_use]
    pub fn patch_point(&self, xi: f64, fz: f64, l: f64) -> PatchPoint {
        let region = self.region_at(xi, l);
        let p = self.regions.field_of(region, xi);
        PatchPoint {
            xi,
            pressure: self.pressure.line_load(fz, l, xi),
            qx: p.qx,
            qy: p.qy,
            u: p.u,
            v: p.v,
            region,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::regions::{
        Adhesion, FrozenSliding, LinearRegion, LinearTransition, ParabolicTransition,
        RelaxingSliding, Sliding, SlidingStress,
    };
    use crate::num::quadrature::integrate;
    use crate::types::operating::OperatingPoint;
    use crate::types::slip::Slip;

    /// Quadrature of a region value's own field over its span equals its closed-form
    /// integral (the same identity the pure region functions are tested for, here for
    /// the values the models build).
    fn field_equals_integral<R: RegionValue>(
        r: &R,
        (t0, t1): (f64, f64),
        tire: &TireParams,
        fz: f64,
        what: &str,
    ) {
        let l = tire.contact_length();
        let (x0, x1) = (t0 * l, t1 * l);
        let tol = 1e-13 * fz;
        let fx = -integrate(|x| r.field(x).qx, x0, x1, &[], tol);
        let fy = -integrate(|x| r.field(x).qy, x0, x1, &[], tol);
        let density = |x: f64| {
            let p = r.field(x);
            -((0.5 * l - x - p.u) * p.qy + p.v * p.qx)
        };
        let mz = integrate(density, x0, x1, &[], tol * l);
        let f = r.integral();
        let rel = 1e-10;
        assert!((f.fx - fx).abs() <= rel * fz, "{what}: fx {} vs {fx}", f.fx);
        assert!((f.fy - fy).abs() <= rel * fz, "{what}: fy {} vs {fy}", f.fy);
        assert!(
            (f.mz - mz).abs() <= rel * fz * l,
            "{what}: mz {} vs {mz}",
            f.mz
        );
    }

    #[test]
    fn every_region_value_integrates_its_own_field() {
        let tire = TireParams::fr70_14();
        let fz = 1000.0;
        for (sx, deg) in [(0.05, 4.0), (0.3, 12.0), (-0.4, -8.0), (0.02, 1.0)] {
            let op = OperatingPoint::new(sx, f64::to_radians(deg), fz, 25.0);
            let slip = Slip::new(&op, &tire);
            for p in [Pressure::Uniform, Pressure::Parabolic] {
                let limit = p.adhesion_limit(0.9, fz, tire.contact_length(), slip.slip_modulus);
                let what = |r: &str| format!("{r} {p:?} {sx} {deg}");
                let tire = &tire;
                let a0 = limit.fraction;
                let adhesion = Adhesion { tire, slip, limit };
                field_equals_integral(&adhesion, (0.0, a0), tire, fz, &what("adh"));
                field_equals_integral(
                    &FrozenSliding { adhesion },
                    (a0, 1.0),
                    tire,
                    fz,
                    &what("frozen"),
                );
                let m = (
                    0.8 * slip.sliding_direction.0,
                    0.8 * slip.sliding_direction.1,
                );
                let stress = SlidingStress::new(tire, p, fz, m);
                let (a, s) = (limit.fraction.min(0.6), 0.8);
                let sliding = Sliding { stress, start: s };
                field_equals_integral(&sliding, (s, 1.0), tire, fz, &what("sliding"));
                let q_start = (limit.stress * 0.7, limit.stress * 0.3);
                let linear = LinearTransition {
                    tire,
                    start: a,
                    end: s,
                    q_start,
                    q_end: (40.0, -20.0),
                };
                field_equals_integral(&linear, (a, s), tire, fz, &what("linear transition"));
                let parabolic = ParabolicTransition {
                    stress,
                    q_start,
                    start: a,
                    end: s,
                };
                let name = what("parabolic transition");
                field_equals_integral(&parabolic, (a, s), tire, fz, &name);
                let prescribed = LinearRegion {
                    tire,
                    stress_gradient: (2.0 * 16_000.0 * slip.sx_rolling, 900.0),
                    displacement_gradient: (0.0, slip.sy),
                    end: a,
                };
                field_equals_integral(&prescribed, (0.0, a), tire, fz, &what("linear region"));
                let relaxing = RelaxingSliding {
                    stress,
                    start: a,
                    start_displacement: (0.01, 0.05),
                };
                let name = what("relaxing sliding");
                field_equals_integral(&relaxing, (a, 1.0), tire, fz, &name);
            }
        }
    }

    #[test]
    fn the_region_that_holds_xi() {
        let tire = TireParams::fr70_14();
        let l = tire.contact_length();
        let contact = |a: f64, s: f64| Contact {
            regions: (),
            pressure: Pressure::Uniform,
            adhesion_limit: AdhesionLimit {
                fraction: a,
                stress: 1.0,
            },
            transition_limit: s,
        };
        // No adhesion, transition to 0.3, then sliding.
        let c = contact(0.0, 0.3);
        assert_eq!(c.region_at(0.1 * l, l), Region::Transition);
        assert_eq!(c.region_at(0.5 * l, l), Region::Sliding);
        assert_eq!(c.region_at(l, l), Region::Sliding);
        // A region running to the exit holds the exit.
        assert_eq!(contact(0.0, 1.0).region_at(l, l), Region::Transition);
        assert_eq!(contact(1.0, 1.0).region_at(l, l), Region::Adhesion);
        assert_eq!(contact(0.4, 0.4).region_at(0.4 * l, l), Region::Sliding);
        assert_eq!(Carcass::Rigid.moment(1e200, 1e200), 0.0);
    }
}
