//! The transition region between adhesion and fully developed sliding (HSRI-NBS-II,
//! report pp. 28-36, Figures 10-12; HSRI-NBS-III, pp. 72-76), and the three-region
//! assembly both models share.
//!
//! In the transition region `xi_a < xi < xi_s` "a deformed tread element gradually
//! changes its length and orientation" (report p. 29) from the adhesion-limit
//! displacement `(u_a, v_a)` to the fully-sliding one `(u_s, v_s)`. The displacement is
//! prescribed and the stress follows elastically, `w q = (w kx u, w ky v)`, so every
//! function here takes the stress (line load) and derives `u = w qx/(w kx)`,
//! `v = w qy/(w ky)` from it. Fractions `t = xi/L`; `a = xi_a/L`, `s = xi_s/L`.
//!
//! Every closed form integrates the tread part of eq. (25). Wherever the displacement
//! is the elastic one, `u qy - v qx = qx qy (1/(w kx) - 1/(w ky))`, so
//!
//! `Mz = -int [(L/2 - xi - u) qy + v qx] dxi
//!     = -L^2 int (1/2 - t) qy dt + L (1/(w kx) - 1/(w ky)) int qx qy dt`.
//!
//! Derivation: `docs/derivations/02-hsri-nbs-2.md` and `05-hsri-nbs-3.md`.

use crate::contact::friction::tire_friction;
use crate::contact::model::Given;
use crate::contact::pressure::{AdhesionLimit, Pressure, PressureShape};
use crate::contact::regions::{
    tread_stiffness, Adhesion, Contact, RegionField, RegionForces, RegionValue, Sliding,
    SlidingStress, TreadPoint,
};
use crate::num::scalar::Scalar;
use crate::types::params::{TireParams, TireValues};
use crate::types::patch::Region;
use crate::types::slip::Slip;

/// What one operating point fixes in an HSRI three-region contact (HSRI-NBS-II, III):
/// the tire, pressure and load, the slip state, the adhesion limit with the static `mu0`
/// (eq. 60 / 118), the transition limit with the dynamic `mu = mu0 (1 - As Vs)` (eq. 30,
/// 59 / 119; `xi_s <= xi_a` means instantaneous transition and is reported as
/// `xi_s = xi_a`, report p. 33) and the sliding friction vector `mu (cos theta, sin theta)`
/// opposing the sliding velocity (eq. 52). The two models differ only in `pressure` and
/// in their transition field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HsriContact<'a, T = f64, P = TireParams> {
    /// The tire values.
    pub tire: &'a P,
    /// The pressure distribution.
    pub pressure: Pressure,
    /// `Fz` \[force\], `> 0`.
    pub fz: T,
    /// The slip state.
    pub slip: Slip<T>,
    /// Adhesion limit (static friction).
    pub limit: AdhesionLimit<T>,
    /// `xi_s / L`, at least `xi_a / L`.
    pub transition_limit: T,
    /// Sliding friction vector `mu (cos theta, sin theta)`.
    pub friction: (T, T),
}

impl<'a, T: Scalar, P: TireValues<T>> HsriContact<'a, T, P> {
    /// The contact at `at` with the pressure distribution `pressure`, in any number type.
    #[inline(always)]
    #[must_use]
    pub fn of(at: Given<'a, T, P>, pressure: Pressure) -> Self {
        let (tire, fz, slip) = (at.tire, at.fz, *at.slip);
        let limit = pressure.static_adhesion_limit(tire, fz, &slip);
        // eq. (30) at Vs from the slip state (no second evaluation of the trigonometry).
        let mu = tire_friction(tire, slip.sliding_speed(at.v));
        let s = transition_limit(pressure, mu, fz, tire, &slip);
        let (c, s_theta) = slip.sliding_direction;
        Self {
            tire,
            pressure,
            fz,
            slip,
            limit,
            transition_limit: s.max(limit.fraction),
            friction: (mu * c, mu * s_theta),
        }
    }

    /// The line load where the transition region starts: the adhesion-limit stress
    /// `q_a e` ([`adhesion_limit_stress`]).
    #[inline(always)]
    #[must_use]
    pub fn limit_stress(&self) -> (T, T) {
        adhesion_limit_stress(&self.slip, self.limit)
    }

    /// The three-region contact with the model's `transition` region between the
    /// adhesion region (up to `xi_a`) and the fully developed sliding region (from
    /// `xi_s`, stress `mu qz (cos theta, sin theta)`, eq. 51-52).
    #[inline(always)]
    #[must_use]
    #[allow(clippy::type_complexity)] // the region tuple spells out the three regions
    pub fn contact<R: RegionValue<T>>(
        &self,
        transition: R,
    ) -> Contact<(Adhesion<'a, T, P>, R, Sliding<'a, T, P>), T> {
        let (tire, pressure, s) = (self.tire, self.pressure, self.transition_limit);
        Contact {
            regions: (
                Adhesion {
                    tire,
                    slip: self.slip,
                    limit: self.limit,
                },
                transition,
                Sliding {
                    stress: SlidingStress::new(tire, pressure, self.fz, self.friction),
                    start: s,
                },
            ),
            pressure,
            adhesion_limit: self.limit,
            transition_limit: s,
        }
    }
}

/// Transition limit `xi_s / L` (eq. 59 for uniform, eq. 119 for parabolic pressure),
/// clamped to `0..=1`.
///
/// The triangle construction of Figure 11 gives `xi_s = Lambda xi_a` with
/// `Lambda = (kx u_a v_s - ky u_s v_a) / ((kx - ky) u_a v_a)` (eq. 54), which simplifies
/// (eq. 58-59) to `xi_s = mu w qz(xi_s) (1 - sx) (1/(w kx) + 1/(w ky)) / hypot(sx, sy)`;
/// the apparent singularity of `Lambda` at `kx = ky` cancels. With `w kx = 2 Cs/L^2`,
/// `w ky = 2 Calpha/L^2` and `r = mu Fz (1 - sx) (1/Cs + 1/Calpha)`:
///
/// - uniform: `xi_s/L = r / (2 hypot(sx, sy))`;
/// - parabolic (`w qz(xi_s)` evaluated at `xi_s`, non-trivial root):
///   `xi_s/L = 1 - hypot(sx, sy) / (3 r)`.
///
/// A value at or below the adhesion limit means an instantaneous transition (the caller
/// compares with `xi_a`); `1` means the transition runs to the contact exit (or there
/// is no slip). At lock (`sx = 1`) it is 0. `mu` is the dynamic coefficient of eq. (30).
#[inline(always)]
#[must_use]
pub fn transition_limit<T: Scalar>(
    pressure: Pressure,
    mu: T,
    fz: T,
    tire: &impl TireValues<T>,
    slip: &Slip<T>,
) -> T {
    let h = slip.slip_norm;
    let (zero, one) = (T::cst(0.0), T::cst(1.0));
    let one_minus = one - slip.sx;
    T::branch(
        h.is_le(zero),
        // No slip velocity: nothing slides anywhere.
        #[inline(always)]
        || one,
        #[inline(always)]
        || {
            T::branch(
                one_minus.is_le(zero),
                #[inline(always)]
                || zero,
                #[inline(always)]
                || {
                    let compliance =
                        one / tire.braking_stiffness() + one / tire.cornering_stiffness();
                    // Multiply the finite factors first: 0 * finite stays 0, an overflow
                    // gives +inf (no NaN).
                    let r = mu * fz * one_minus * compliance;
                    let s = match pressure {
                        Pressure::Uniform => r / (h * 2.0),
                        Pressure::Parabolic => one - h / (r * 3.0),
                    };
                    s.clamp(0.0, 1.0)
                },
            )
        },
    )
}

/// HSRI-NBS-II's transition region `start <= t <= end` as a value: displacements (and
/// so stresses) varying linearly from the line load `q_start` at `start` to `q_end` at
/// `end` (eq. 61-62, Figure 12), elastic displacements.
///
/// With `h = end - start`, arms `f_1 = 1/2 - start`, `f_2 = 1/2 - end` and
/// The tread moment of a region with elastic displacements (the module documentation):
/// `-L^2 arm + L (1/(w kx) - 1/(w ky)) int qx qy dt`, with `arm = int (1/2 - t) qy dt`
/// and the second term the sum of the `products` of `c = 1/(w kx) - 1/(w ky)`, summed
/// term by term (see `safe_sum_of_products`).
#[inline(always)]
fn elastic_moment<T: Scalar, const K: usize>(
    tire: &impl TireValues<T>,
    arm: T,
    products: impl FnOnce(T) -> [[T; K]; 4],
) -> T {
    let l = tire.contact_length();
    let (kx, ky) = tread_stiffness(tire);
    let one = T::cst(1.0);
    let c = one / kx - one / ky;
    -l * l * arm + T::sum_of_products(products(c))
}

/// `<f, g> = h (2 f_1 g_1 + f_1 g_2 + f_2 g_1 + 2 f_2 g_2)/6` (the exact integral of a
/// product of two linear functions):
///
/// - `Fxt = -L h (q_start,x + q_end,x)/2`, `Fyt = -L h (q_start,y + q_end,y)/2`,
/// - `Mzt = -L^2 <f, qy> + L (1/(w kx) - 1/(w ky)) <qx, qy>`.
///
/// Zero when `end <= start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTransition<'a, T = f64, P = TireParams> {
    /// The tire.
    pub tire: &'a P,
    /// `xi_a / L`.
    pub start: T,
    /// `xi_s / L`.
    pub end: T,
    /// Line load at the start \[force/length\].
    pub q_start: (T, T),
    /// Line load at the end \[force/length\].
    pub q_end: (T, T),
}

impl<T: Scalar, P: TireValues<T>> RegionValue<T> for LinearTransition<'_, T, P> {
    #[inline(always)]
    fn nonempty_integral<const MOMENT: bool>(&self) -> RegionForces<T> {
        let (start, end) = (self.start, self.end);
        let h = end - start;
        let l = self.tire.contact_length();
        let (x1, y1) = self.q_start;
        let (x2, y2) = self.q_end;
        RegionForces {
            fx: l * -0.5 * h * (x1 + x2),
            fy: l * -0.5 * h * (y1 + y2),
            mz: if MOMENT {
                let half = T::cst(0.5);
                let arm = linear_product(h, (half - start, half - end), (y1, y2));
                // The weights h 2/6, h 1/6, h 1/6, h 2/6 of `<qx, qy>`.
                let (w2, w1) = (h * 2.0 / 6.0, h / 6.0);
                elastic_moment(self.tire, arm, |c| {
                    [
                        [l, c, x1, y1, w2],
                        [l, c, x1, y2, w1],
                        [l, c, x2, y1, w1],
                        [l, c, x2, y2, w2],
                    ]
                })
            } else {
                T::cst(0.0)
            },
        }
    }

    #[inline(always)]
    fn is_empty(&self) -> T::Mask {
        self.end.is_le(self.start)
    }
}

impl<T: Scalar, P: TireValues<T>> RegionField<T> for LinearTransition<'_, T, P> {
    const REGION: Region = Region::Transition;

    fn field(&self, xi: T) -> TreadPoint<T> {
        let tau = (xi / self.tire.contact_length() - self.start) / (self.end - self.start);
        let (x1, y1) = self.q_start;
        let (x2, y2) = self.q_end;
        TreadPoint::elastic(
            (x1 + (x2 - x1) * tau, y1 + (y2 - y1) * tau),
            tread_stiffness(self.tire),
        )
    }
}

/// `<f, g> = h (2 f_1 g_1 + f_1 g_2 + f_2 g_1 + 2 f_2 g_2)/6`: the integral over a
/// region of length `h` of the product of two functions linear from `f_1`, `g_1` to
/// `f_2`, `g_2`.
#[inline(always)]
fn linear_product<T: Scalar>(h: T, f: (T, T), g: (T, T)) -> T {
    let ((f1, f2), (g1, g2)) = (f, g);
    h * (f1 * 2.0 * g1 + f1 * g2 + f2 * g1 + f2 * 2.0 * g2) / 6.0
}

/// HSRI-NBS-III's reconstructed transition region `start <= t <= end` as a value
/// (eq. 120-123 are lost; see `docs/derivations/05-hsri-nbs-3.md`): the parabola through
/// the adhesion-limit displacement at `xi_a`, the fully-sliding displacement at `xi_s`
/// and zero at the contact exit, where the pressure vanishes; elastic displacements.
///
/// With the sliding stress `q_s(t) = (Fz/L) p(t) m` (the [`SlidingStress`], as in
/// [`Sliding`]) and the mismatch `d = q_start - q_s(start)` at the adhesion limit, the
/// stress is `q(t) = q_s(t) + d w(t)` with `w` the pressure's
/// [`transition_weight`](PressureShape::transition_weight), equal to `q_start` at `start`
/// and to `q_s(end)` at `end`. For [`Pressure`] `w` is the [`exit_anchored_weight`]
/// (parabolic in `xi` for parabolic pressure); for the engine's distributions it is
/// `(start/t) (end - t)/(end - start) p(t)/p(start)`, the friction vector interpolated
/// between the adhesion-limit and the sliding one, equal to it for parabolic pressure.
///
/// The closed form ([`Pressure`]), with `P0, P1, Q` the pressure integrals over
/// `start..end` and `W0 = int w`, `W1 = int t w`, `W2 = int w^2`, `PW = int p w`:
///
/// - `Fxt = -(Fz m_x P0 + L d_x W0)`, `Fyt = -(Fz m_y P0 + L d_y W0)`,
/// - `Mzt = -L^2 [(Fz/L) m_y (P0/2 - P1) + d_y (W0/2 - W1)]
///   + L (1/(w kx) - 1/(w ky)) [(Fz/L)^2 m_x m_y Q + (Fz/L)(m_x d_y + m_y d_x) PW + d_x d_y W2]`,
///
/// `W0 = h (3b - h)/(6b)` (`h = end - start`, `b = 1 - start`; the factor
/// `3 - 2 xi_a/L - xi_s/L` of the report's Appendix II), `W1 = start W0 + h^2 (2b - h)/(12 b)`,
/// `W2 = h (10 b^2 - 5 b h + h^2)/(30 b^2)`, parabolic
/// `PW = h [5 start (6b^2 - 4bh + h^2) + h (10 b^2 - 10 b h + 3 h^2)]/(10 b)` (uniform:
/// `PW = W0`). Zero when `end <= start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParabolicTransition<'a, T = f64, P = TireParams, D = Pressure> {
    /// The sliding stress `q_s`.
    pub stress: SlidingStress<'a, T, P, D>,
    /// Line load at the start (the adhesion-limit stress) \[force/length\].
    pub q_start: (T, T),
    /// `xi_a / L`.
    pub start: T,
    /// `xi_s / L`.
    pub end: T,
}

impl<T: Scalar, P: TireValues<T>> RegionValue<T> for ParabolicTransition<'_, T, P> {
    #[inline(always)]
    fn nonempty_integral<const MOMENT: bool>(&self) -> RegionForces<T> {
        let (start, end, s) = (self.start, self.end, &self.stress);
        let (fz, l) = (s.fz, s.tire.contact_length());
        let (mx, my) = s.friction;
        let load = fz / l;
        let n_start = load * s.pressure.shape(start);
        let (dx, dy) = (self.q_start.0 - n_start * mx, self.q_start.1 - n_start * my);
        let (w0, w1, w2, pw) = exit_anchored_integrals(s.pressure, start, end);
        let (p0, p1, sq) = s.pressure_integrals(start, end);
        RegionForces {
            fx: -(fz * mx * p0 + l * dx * w0),
            fy: -(fz * my * p0 + l * dy * w0),
            mz: if MOMENT {
                let arm = load * my * (p0 * 0.5 - p1) + dy * (w0 * 0.5 - w1);
                let one = T::cst(1.0);
                elastic_moment(s.tire, arm, |c| {
                    [
                        [l, c, load, load, mx, my, sq],
                        [one, l, c, load, mx, dy, pw],
                        [one, l, c, load, my, dx, pw],
                        [one, one, l, c, dx, dy, w2],
                    ]
                })
            } else {
                T::cst(0.0)
            },
        }
    }

    #[inline(always)]
    fn is_empty(&self) -> T::Mask {
        self.end.is_le(self.start)
    }
}

impl<T: Scalar, P: TireValues<T>, D: PressureShape<T>> RegionField<T>
    for ParabolicTransition<'_, T, P, D>
{
    const REGION: Region = Region::Transition;

    fn field(&self, xi: T) -> TreadPoint<T> {
        let (s, l) = (&self.stress, self.stress.tire.contact_length());
        // The shape at `xi` and at the adhesion limit `xi_a = start L`.
        let (t, p) = (xi / l, s.pressure.shape(xi / l));
        let p_start = s.pressure.shape(self.start * l / l);
        let (sx, sy) = s.at_shape(p);
        let (sx0, sy0) = s.at_shape(p_start);
        let w = s
            .pressure
            .transition_weight(self.start, self.end, t, (p_start, p));
        let (qx, qy) = self.q_start;
        TreadPoint::elastic(
            (sx + (qx - sx0) * w, sy + (qy - sy0) * w),
            tread_stiffness(self.stress.tire),
        )
    }
}

/// Weight of the exit-anchored parabolic transition at `t`:
/// `w(t) = (end - t)(1 - t) / ((end - start)(1 - start))`, the parabola that is 1 at the
/// adhesion limit and vanishes at the transition limit and at the contact exit.
/// Requires `start < end <= 1`.
#[inline(always)]
#[must_use]
pub fn exit_anchored_weight<T: Scalar>(start: T, end: T, t: T) -> T {
    let one = T::cst(1.0);
    (end - t) * (one - t) / ((end - start) * (one - start))
}

/// `(int w, int t w, int w^2, int p w)` over `start..end` for the
/// [`exit_anchored_weight`] `w`, written in `h = end - start`, `b = 1 - start` (all
/// terms without cancellation, so short regions keep full relative accuracy).
#[inline(always)]
fn exit_anchored_integrals<T: Scalar>(pressure: Pressure, start: T, end: T) -> (T, T, T, T) {
    let a = start;
    let h = end - start;
    let b = T::cst(1.0) - start;
    let w0 = h * (b * 3.0 - h) / (b * 6.0);
    let w1 = a * w0 + h * h * (b * 2.0 - h) / (b * 12.0);
    let w2 = h * (b * 10.0 * b - b * 5.0 * h + h * h) / (b * 30.0 * b);
    let pw = match pressure {
        Pressure::Uniform => w0,
        Pressure::Parabolic => {
            h * (a * 5.0 * (b * 6.0 * b - b * 4.0 * h + h * h)
                + h * (b * 10.0 * b - b * 10.0 * h + h * 3.0 * h))
                / (b * 10.0)
        }
    };
    (w0, w1, w2, pw)
}

/// The three contact regions of HSRI-NBS-II/III at one operating point: limits and
/// each region's contribution (so that each can be checked on its own).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeRegions {
    /// The adhesion limit (fraction `xi_a/L` and stress there).
    pub adhesion_limit: AdhesionLimit,
    /// `xi_s / L`, in `xi_a/L ..= 1` (equal to `xi_a/L` without a transition region).
    pub transition_limit: f64,
    /// Adhesion region `0..xi_a`.
    pub adhesion: RegionForces,
    /// Transition region `xi_a..xi_s`.
    pub transition: RegionForces,
    /// Fully developed sliding region `xi_s..L`.
    pub sliding: RegionForces,
}

impl ThreeRegions {
    /// Sum of the three regions (tread part of the moment).
    #[must_use]
    pub fn total(&self) -> RegionForces {
        self.adhesion + self.transition + self.sliding
    }
}

/// The adhesion-limit stress line load as a vector, `q_a e` (finite at lock).
#[inline(always)]
#[must_use]
pub fn adhesion_limit_stress<T: Scalar>(slip: &Slip<T>, limit: AdhesionLimit<T>) -> (T, T) {
    let (ex, ey) = slip.stress_direction;
    (limit.stress * ex, limit.stress * ey)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::quadrature::integrate;
    use crate::types::operating::OperatingPoint;

    /// Closed forms vs adaptive quadrature of the same polynomial fields: both exact up
    /// to rounding, so the check is tight (scale Fz for forces, Fz L for the moment).
    const REL: f64 = 1e-11;

    fn field_integrals(
        l: f64,
        q: &dyn Fn(f64) -> (f64, f64),
        kx: f64,
        ky: f64,
        t1: f64,
        t2: f64,
    ) -> RegionForces {
        let dens = |xi: f64| {
            let (qx, qy) = q(xi / l);
            let (u, v) = (qx / kx, qy / ky);
            -((0.5 * l - xi - u) * qy + v * qx)
        };
        RegionForces {
            fx: -integrate(|xi| q(xi / l).0, t1 * l, t2 * l, &[], 1e-13),
            fy: -integrate(|xi| q(xi / l).1, t1 * l, t2 * l, &[], 1e-13),
            mz: integrate(dens, t1 * l, t2 * l, &[], 1e-13),
        }
    }

    fn assert_close(r: RegionForces, q: RegionForces, fz: f64, l: f64, what: &str) {
        assert!(
            (r.fx - q.fx).abs() <= REL * fz,
            "{what}: fx {} vs {}",
            r.fx,
            q.fx
        );
        assert!(
            (r.fy - q.fy).abs() <= REL * fz,
            "{what}: fy {} vs {}",
            r.fy,
            q.fy
        );
        assert!(
            (r.mz - q.mz).abs() <= REL * fz * l,
            "{what}: mz {} vs {}",
            r.mz,
            q.mz
        );
    }

    /// The FR70-14 tire, its contact length, its tread stiffness and the load 1000.
    fn fr70() -> (TireParams, f64, (f64, f64), f64) {
        let tire = TireParams::fr70_14();
        (tire, tire.contact_length(), tread_stiffness(&tire), 1000.0)
    }

    const SPANS: [(f64, f64); 6] = [
        (0.2, 0.7),
        (0.0, 0.4),
        (0.5, 1.0),
        (0.0, 1.0),
        (0.3, 0.3 + 1e-7),
        (0.9, 0.95),
    ];

    #[test]
    fn linear_transition_matches_quadrature() {
        let (tire, l, (kx, ky), fz) = fr70();
        for (t1, t2) in SPANS {
            for (q1, q2) in [
                ((90.0, 60.0), (120.0, 20.0)),
                ((-50.0, 10.0), (30.0, -80.0)),
            ] {
                let r = LinearTransition {
                    tire: &tire,
                    start: t1,
                    end: t2,
                    q_start: q1,
                    q_end: q2,
                }
                .integral();
                let q = |t: f64| {
                    let tau = (t - t1) / (t2 - t1);
                    (q1.0 + (q2.0 - q1.0) * tau, q1.1 + (q2.1 - q1.1) * tau)
                };
                let n = field_integrals(l, &q, kx, ky, t1, t2);
                assert_close(r, n, fz, l, &format!("linear {t1} {t2}"));
            }
        }
        let empty = LinearTransition {
            tire: &tire,
            start: 0.5,
            end: 0.5,
            q_start: (1.0, 1.0),
            q_end: (2.0, 2.0),
        };
        assert_eq!(empty.integral(), RegionForces::default());
    }

    #[test]
    fn parabolic_transition_matches_quadrature() {
        let (tire, l, (kx, ky), fz) = fr70();
        for p in [Pressure::Uniform, Pressure::Parabolic] {
            for (t1, t2) in SPANS {
                for (m, q1) in [((0.5, 0.8), (70.0, 90.0)), ((-0.9, 0.1), (-40.0, -5.0))] {
                    let r = ParabolicTransition {
                        stress: SlidingStress::new(&tire, p, fz, m),
                        q_start: q1,
                        start: t1,
                        end: t2,
                    }
                    .integral();
                    let q = |t: f64| {
                        let n = fz / l * p.shape(t);
                        let n1 = fz / l * p.shape(t1);
                        let w = (t2 - t) * (1.0 - t) / ((t2 - t1) * (1.0 - t1));
                        (
                            n * m.0 + (q1.0 - n1 * m.0) * w,
                            n * m.1 + (q1.1 - n1 * m.1) * w,
                        )
                    };
                    let n = field_integrals(l, &q, kx, ky, t1, t2);
                    assert_close(r, n, fz, l, &format!("{p:?} {t1} {t2}"));
                    // End values: q_start at the adhesion limit, sliding stress at the end.
                    let (qa, qe) = (q(t1), q(t2));
                    assert!((qa.0 - q1.0).abs() < 1e-12 && (qa.1 - q1.1).abs() < 1e-12);
                    let ne = fz / l * p.shape(t2);
                    assert!((qe.0 - ne * m.0).abs() < 1e-9 && (qe.1 - ne * m.1).abs() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn transition_limit_is_the_triangle_construction() {
        // eq. (54): Lambda from the displacements at the adhesion and transition limits,
        // and the transition limit xi_s = Lambda xi_a (eq. 55-57), uniform pressure.
        let (tire, l, (kx, ky), fz) = fr70();
        let (mu0, mu) = (1.0, 0.95);
        for (sx, deg) in [(0.05, 2.0), (0.1, 8.0), (-0.2, 5.0), (0.3, -12.0)] {
            let op = OperatingPoint::new(sx, f64::to_radians(deg), fz, 25.0);
            let slip = Slip::new(&op, &tire);
            let lim = Pressure::Uniform.adhesion_limit(mu0, fz, l, slip.slip_modulus);
            let xa = lim.fraction * l;
            assert!(lim.fraction < 1.0);
            let (ua, va) = (xa * slip.sx_rolling, xa * slip.sy_rolling);
            let (c, s) = slip.sliding_direction;
            let (us, vs) = (mu * fz / l * c / kx, mu * fz / l * s / ky);
            let lambda = (kx * ua * vs - ky * us * va) / ((kx - ky) * ua * va);
            // C' = D' - (us, vs) lies on the line of action of q_a through B (Fig. 11).
            let (cx, cy) = (lambda * ua - us, lambda * va - vs);
            let cross = (cx * ky * va - cy * kx * ua)
                / (libm::hypot(cx, cy) * libm::hypot(kx * ua, ky * va));
            assert!(cross.abs() < 1e-12, "{sx} {deg}: sin of angle {cross}");
            // t = (Lambda - 1)(va cot(alpha) - ua) = (Lambda - 1) xi_a (eq. 55).
            let cot = 1.0 / libm::tan(op.alpha);
            assert!(((va * cot - ua) - xa).abs() < 1e-12 * l);
            let s_frac = transition_limit(Pressure::Uniform, mu, fz, &tire, &slip);
            let raw = lambda * xa / l;
            if raw <= 1.0 {
                assert!(
                    (s_frac - raw).abs() < 1e-12,
                    "{sx} {deg}: {s_frac} vs {raw}"
                );
            } else {
                assert_eq!(s_frac, 1.0);
            }
        }
    }

    #[test]
    fn transition_limit_solves_eq_59_for_both_pressures() {
        // xi_s = mu w qz(xi_s) (1 - sx) (1/(w kx) + 1/(w ky)) / hypot(sx, sy), also with
        // kx = ky where Lambda is 0/0.
        let mut d = *TireParams::fr70_14().data();
        let mut checked = 0;
        for cs in [16_000.0, 8_000.0] {
            d.braking_stiffness = cs;
            let tire = TireParams::new(d).unwrap();
            let l = tire.contact_length();
            let (kx, ky) = tread_stiffness(&tire);
            let (mu, fz) = (0.9, 1000.0);
            for (sx, deg) in [(0.02, 1.0), (0.1, 4.0), (-0.3, 10.0), (0.05, -3.0)] {
                let op = OperatingPoint::new(sx, f64::to_radians(deg), fz, 25.0);
                let slip = Slip::new(&op, &tire);
                for p in [Pressure::Uniform, Pressure::Parabolic] {
                    let s = transition_limit(p, mu, fz, &tire, &slip);
                    if s > 0.0 && s < 1.0 {
                        let xs = s * l;
                        let rhs = mu * p.line_load(fz, l, xs) * (1.0 - sx) * (1.0 / kx + 1.0 / ky)
                            / slip.slip_norm;
                        assert!((xs - rhs).abs() < 1e-12 * l, "{p:?} {sx} {deg}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked >= 8, "only {checked} interior transition limits");
    }

    #[test]
    fn transition_limit_edges() {
        let tire = TireParams::fr70_14();
        let slip = |sx: f64, a: f64| Slip::new(&OperatingPoint::new(sx, a, 1000.0, 25.0), &tire);
        for p in [Pressure::Uniform, Pressure::Parabolic] {
            assert_eq!(
                transition_limit(p, 1.0, 1000.0, &tire, &slip(0.0, 0.0)),
                1.0
            );
            assert_eq!(
                transition_limit(p, 1.0, 1000.0, &tire, &slip(1.0, 0.3)),
                0.0
            );
            assert_eq!(
                transition_limit(p, 0.0, 1000.0, &tire, &slip(0.2, 0.1)),
                0.0
            );
            let huge = transition_limit(p, 1e100, 1e100, &tire, &slip(-1e100, 1.5));
            assert!((0.0..=1.0).contains(&huge));
        }
    }
}
