//! Camber in the brush frame: the adhesion region of a cambered tyre and its adhesion
//! limit under parabolic pressure (derivation: `docs/derivations/11-camber.md`).
//!
//! A wheel rolling at camber `gamma` (top leaning to the right, `+y`) touches the road
//! along the wheel's own circle seen obliquely: the tread base at distance `x` from the
//! contact centre lies `x^2 sin(gamma) / (2 R)` to the right of the centre line. A tread
//! tip that sticks to the road keeps the lateral position it had at the entry, so the
//! tip lies to the right of its base by `e(xi) = g xi (L - xi)`, with the camber
//! curvature `g = (1 - eps) sin(gamma) / (2 R)` (`R` the unloaded radius, `eps` the
//! share of the curvature the belt's bending stiffness takes out: Pacejka's camber
//! reduction factor). In the report's field (`v` along `-y`) the adhesion displacement
//! is `v = xi sy' - g xi (L - xi)`, parabolic in `xi` and zero at both ends.
//!
//! What this module gives: the adhesion region with camber as a region value
//! ([`CamberedAdhesion`]: field and closed-form integrals) and the adhesion limit with
//! camber for parabolic pressure in closed form ([`parabolic_adhesion_limit`]). The
//! models do not use them yet: their sliding and transition regions have no camber term
//! (the sliding velocity varies along a cambered contact), so every model refuses a
//! non-zero camber.

use crate::contact::regions::{tread_stiffness, RegionField, RegionForces, RegionValue};
use crate::num::scalar::Scalar;
use crate::types::params::TireValues;
use crate::types::patch::{Region, TreadPoint};

/// The camber curvature `g = (1 - eps) sin(gamma) / (2 R)` [1/length] of a wheel at
/// camber `gamma` \[rad\] with unloaded radius `radius` \[length\] and camber reduction
/// `reduction` (`eps`, 0..1).
#[must_use]
pub fn camber_curvature(gamma: f64, radius: f64, reduction: f64) -> f64 {
    (1.0 - reduction) * libm::sin(gamma) / (2.0 * radius)
}

/// The adhesion region `0 <= xi <= a L` of a cambered tyre with a rigid base:
/// `u = xi sx'`, `v = xi sy' - g xi (L - xi)`, `q = (w kx u, w ky v)` with
/// `sx' = sx/(1-sx)`, `sy' = sy/(1-sx)` and `w k = 2 C / L^2`. Closed forms, with
/// `X = a L`, `A = sy' - g L`, `B = g`:
///
/// - `Fx = -w kx sx' X^2 / 2`, `Fy = -w ky (A X^2/2 + B X^3/3)`;
/// - `Mz = -[w ky (L/2 A X^2/2 + (L/2 B - (1 + sx') A) X^3/3 - (1 + sx') B X^4/4)
///   + w kx sx' (A X^3/3 + B X^4/4)]`.
///
/// In complete adhesion (`a = 1`) the camber adds `Fy = Calpha g L / 3` (camber thrust
/// toward the lean, `Calpha L sin(gamma) / (6 R)` without reduction) and no moment at
/// zero longitudinal slip (the parabola is symmetric about the contact centre).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CamberedAdhesion<'a, T: Copy, P> {
    /// The tire values.
    pub tire: &'a P,
    /// `sx' = sx/(1-sx)` [-].
    pub sx_rolling: T,
    /// `sy' = sy/(1-sx)` [-].
    pub sy_rolling: T,
    /// `g` [1/length]: camber curvature ([`camber_curvature`]).
    pub curvature: T,
    /// `a = xi_a / L` [-]: where the region ends.
    pub end: T,
}

impl<T: Scalar, P: TireValues<T>> RegionField<T> for CamberedAdhesion<'_, T, P> {
    const REGION: Region = Region::Adhesion;

    fn field(&self, xi: T) -> TreadPoint<T> {
        let (kx, ky) = tread_stiffness(self.tire);
        let l = self.tire.contact_length();
        let u = xi * self.sx_rolling;
        let v = xi * self.sy_rolling - self.curvature * xi * (l - xi);
        TreadPoint {
            qx: kx * u,
            qy: ky * v,
            u,
            v,
        }
    }
}

impl<T: Scalar, P: TireValues<T>> RegionValue<T> for CamberedAdhesion<'_, T, P> {
    fn is_empty(&self) -> T::Mask {
        self.end.is_le(T::cst(0.0))
    }

    fn nonempty_integral<const MOMENT: bool>(&self) -> RegionForces<T> {
        let (kx, ky) = tread_stiffness(self.tire);
        let l = self.tire.contact_length();
        let x = self.end * l;
        let (x2, x3) = (x * x, x * x * x);
        let x4 = x2 * x2;
        let (sxp, g) = (self.sx_rolling, self.curvature);
        let a = self.sy_rolling - g * l;
        let fx = -(kx * sxp * x2 * 0.5);
        let fy = -(ky * (a * x2 * 0.5 + g * x3 / 3.0));
        let half = l * 0.5;
        let c1 = -(sxp + 1.0);
        let mz = -(ky
            * (half * a * x2 * 0.5 + (half * g + c1 * a) * x3 / 3.0 + c1 * g * x4 * 0.25)
            + kx * sxp * (a * x3 / 3.0 + g * x4 * 0.25));
        RegionForces { fx, fy, mz }
    }
}

/// The adhesion limit `xi_a / L` of a cambered tyre under parabolic pressure
/// `w qz = 6 Fz xi (L - xi) / L^3` with static friction `mu0`: the first `xi` where the
/// elastic stress of [`CamberedAdhesion`] reaches `mu0 qz`.
///
/// With `t = L / (L - xi)` (1 at the entry) the condition is
/// `|S t + (0, -Calpha g L)| = 3 mu0 Fz`, `S = (Cs sx', Calpha sy')` the slip-modulus
/// vector: the norm of an affine function of `t`, convex, so the adhering set is an
/// interval and the limit is its upper root
/// `t_a = (-b + sqrt(b^2 - |S|^2 (|G|^2 - (3 mu0 Fz)^2))) / |S|^2`, `b = S . G`,
/// `G = (0, -Calpha g L)`; `xi_a / L = 1 - 1/t_a`. Without camber it is eq. (85),
/// `1 - |S| / (3 mu0 Fz)`. Returns 0 (sliding from the entry) when the camber alone
/// exceeds friction (`|G| > 3 mu0 Fz`), 1 for `S = 0` within friction.
#[must_use]
pub fn parabolic_adhesion_limit(
    slip_modulus: (f64, f64),
    camber_stress: f64,
    mu0: f64,
    fz: f64,
) -> f64 {
    let (sx, sy) = slip_modulus;
    let c = 3.0 * mu0 * fz;
    let gy = -camber_stress;
    if gy.abs() > c {
        return 0.0;
    }
    let s2 = sx * sx + sy * sy;
    if s2 == 0.0 {
        return 1.0;
    }
    let b = sy * gy;
    let disc = b * b - s2 * (gy * gy - c * c);
    let t = (-b + libm::sqrt(disc.max(0.0))) / s2;
    if t <= 1.0 {
        0.0
    } else {
        1.0 - 1.0 / t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::quadrature::integrate;
    use crate::types::params::TireParams;

    fn region(
        tire: &TireParams,
        sx: f64,
        sy: f64,
        g: f64,
        end: f64,
    ) -> CamberedAdhesion<'_, f64, TireParams> {
        CamberedAdhesion {
            tire,
            sx_rolling: sx / (1.0 - sx),
            sy_rolling: sy / (1.0 - sx),
            curvature: g,
            end,
        }
    }

    #[test]
    fn closed_forms_equal_quadrature_of_the_field() {
        let tire = TireParams::fr70_14();
        let l = tire.contact_length();
        let g = camber_curvature(0.05, 12.9, 0.0);
        for (sx, sy, end) in [
            (0.0, 0.0, 1.0),
            (0.1, 0.07, 0.6),
            (-0.2, -0.03, 0.85),
            (0.3, 0.0, 0.4),
        ] {
            for gg in [g, -2.0 * g, 0.0] {
                let r = region(&tire, sx, sy, gg, end);
                let x = end * l;
                let fx = -integrate(|xi| r.field(xi).qx, 0.0, x, &[], 1e-13);
                let fy = -integrate(|xi| r.field(xi).qy, 0.0, x, &[], 1e-13);
                let mz = integrate(|xi| r.field(xi).moment_density(xi, l), 0.0, x, &[], 1e-13);
                let c = r.integral();
                let scale = 1.0 + fx.abs() + fy.abs();
                assert!((c.fx - fx).abs() < 1e-10 * scale, "{sx} {sy} {gg}");
                assert!((c.fy - fy).abs() < 1e-10 * scale, "{sx} {sy} {gg}");
                assert!(
                    (c.mz - mz).abs() < 1e-10 * scale * l,
                    "{sx} {sy} {gg}: {} {mz}",
                    c.mz
                );
            }
        }
    }

    #[test]
    fn camber_thrust_leans_with_the_wheel_and_has_no_moment() {
        let tire = TireParams::fr70_14();
        let (l, r) = (tire.contact_length(), 12.9);
        let gamma = 0.05;
        let g = camber_curvature(gamma, r, 0.0);
        let c = region(&tire, 0.0, 0.0, g, 1.0).integral();
        // Fy = Calpha L sin(gamma) / (6 R), to the right (report +y) for the top leaning right.
        let want = tire.cornering_stiffness() * l * libm::sin(gamma) / (6.0 * r);
        assert!((c.fy - want).abs() < 1e-9 * want && c.fy > 0.0);
        assert!(c.mz.abs() < 1e-9 * want * l);
        // Superposition with a slip angle in complete adhesion (linear field).
        let with_slip = region(&tire, 0.0, 0.01, g, 1.0).integral();
        let slip_only = region(&tire, 0.0, 0.01, 0.0, 1.0).integral();
        assert!((with_slip.fy - slip_only.fy - c.fy).abs() < 1e-9 * want);
        // The reduction factor scales it.
        let half = region(&tire, 0.0, 0.0, camber_curvature(gamma, r, 0.5), 1.0).integral();
        assert!((half.fy - 0.5 * c.fy).abs() < 1e-12 * want);
    }

    /// The equivalent slip angle of the operating-range laws gives the cambered field's
    /// lateral force in complete adhesion, for braking, driving and both camber signs;
    /// the moment it gives instead of the parabola's is `Fy_camber L / 6` (a linear
    /// displacement's centroid a sixth of the length ahead of the centre).
    #[test]
    fn equivalent_slip_angle_gives_the_cambered_adhesion_force() {
        use crate::types::range::camber_equivalent_slip_angle;
        let tire = TireParams::fr70_14();
        let (l, r) = (tire.contact_length(), 12.9);
        for (sx, sy) in [(0.0, 0.0), (0.02, 0.01), (-0.05, -0.02), (0.1, 0.0)] {
            for (gamma, k) in [(0.05, 1.0), (-0.03, 1.0), (0.04, 0.4), (0.02, 2.5)] {
                let cambered = region(&tire, sx, sy, camber_curvature(gamma, r, 1.0 - k), 1.0);
                let alpha =
                    camber_equivalent_slip_angle(libm::atan(sy), sx, gamma, k * l / (6.0 * r));
                let equivalent = region(&tire, sx, libm::tan(alpha), 0.0, 1.0);
                let (c, e) = (cambered.integral(), equivalent.integral());
                let scale = 1.0 + c.fy.abs();
                assert!((c.fy - e.fy).abs() < 1e-10 * scale, "{sx} {sy} {gamma}");
                assert!((c.fx - e.fx).abs() < 1e-10 * scale, "{sx} {sy} {gamma}");
                if sx == 0.0 {
                    let plain = region(&tire, sx, sy, 0.0, 1.0).integral();
                    let thrust = c.fy - plain.fy;
                    let extra = (e.mz - plain.mz).abs();
                    assert!((extra - thrust.abs() * l / 6.0).abs() < 1e-9 * scale * l);
                    assert!((c.mz - plain.mz).abs() < 1e-9 * scale * l);
                }
            }
        }
    }

    #[test]
    fn the_parabolic_limit_is_where_the_stress_meets_friction() {
        let tire = TireParams::fr70_14();
        let (l, fz, mu0) = (tire.contact_length(), 1000.0, 1.0);
        let (cs, ca) = (tire.braking_stiffness(), tire.cornering_stiffness());
        for (sx, sy, gamma) in [
            (0.02, 0.01, 0.03),
            (0.0, 0.03, -0.05),
            (0.05, -0.02, 0.1),
            (0.0, 0.0, 0.02),
        ] {
            let g = camber_curvature(gamma, 12.9, 0.0);
            let r = region(&tire, sx, sy, g, 1.0);
            let s = (cs * r.sx_rolling, ca * r.sy_rolling);
            let a = parabolic_adhesion_limit(s, ca * g * l, mu0, fz);
            // Independent: bisection on |w k e(xi)| = mu0 w qz(xi) from the entry.
            let excess = |xi: f64| {
                let p = r.field(xi);
                let q = 6.0 * fz * xi * (l - xi) / (l * l * l);
                libm::hypot(p.qx, p.qy) - mu0 * q
            };
            let probe = |t: f64| excess(t * l) / (t * (1.0 - t));
            let want =
                if (0..=1000).all(|i| probe(1e-6 + (1.0 - 2e-6) * f64::from(i) / 1000.0) <= 0.0) {
                    1.0
                } else {
                    let (mut lo, mut hi) = (1e-9, 1.0 - 1e-9);
                    for _ in 0..200 {
                        let mid = 0.5 * (lo + hi);
                        if probe(mid) > 0.0 {
                            hi = mid;
                        } else {
                            lo = mid;
                        }
                    }
                    lo
                };
            assert!((a - want).abs() < 1e-9, "{sx} {sy} {gamma}: {a} vs {want}");
        }
        // Without camber: eq. (85).
        let s = (cs * 0.05, ca * 0.02);
        let eq85 = 1.0 - libm::hypot(s.0, s.1) / (3.0 * mu0 * fz);
        assert!((parabolic_adhesion_limit(s, 0.0, mu0, fz) - eq85).abs() < 1e-14);
        // Pure camber: all or nothing (stress and pressure both parabolic).
        assert_eq!(parabolic_adhesion_limit((0.0, 0.0), 2999.0, mu0, fz), 1.0);
        assert_eq!(parabolic_adhesion_limit((0.0, 0.0), 3001.0, mu0, fz), 0.0);
    }
}
