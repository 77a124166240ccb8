//! The engine's numerical tools: a bracketed root finder for the region limits, and the
//! tolerance of the region integrals, which the crate's one quadrature
//! ([`crate::num::quadrature`], adaptive Gauss-Kronrod) computes. Both are bounded loops
//! over fixed-size state (no allocation, no recursion), so neither can hang.

use crate::contact::pressure::table::PressureDistribution;
use crate::num::quadrature::Tolerance;

/// Relative tolerance on a region limit `xi / L` found by the engine's root finder: the
/// bracket `[lo, hi]` is narrowed until `hi - lo <= LIMIT_TOLERANCE hi`.
pub const LIMIT_TOLERANCE: f64 = 1e-15;

/// At most this many root-finder iterations per limit (each at least halves the
/// bracket every second step, so 100 is far more than the 53 a double can need).
const MAX_ITERATIONS: usize = 100;

/// Relative tolerance of the region integrals: the error estimate of every
/// sub-interval `[t0, t1]` must be below `QUADRATURE_TOLERANCE (t1 - t0)` times the
/// scale of its integrand (`Fz/L` for the stresses, `Fz` for the moment density), or
/// below `QUADRATURE_TOLERANCE / 1024` times that scale (for slivers, e.g. a transition
/// region a few ulps long), so that the whole contact's estimate is below
/// `5e-12 Fz` for the forces and `5e-12 Fz L` for the moment (at most 4096 panels per
/// region). Relative and rounding-level criteria cover integrals
/// far above those scales.
pub const QUADRATURE_TOLERANCE: f64 = 1e-12;

/// At most this many panels (sub-intervals with both rules evaluated) per region integral.
const MAX_PANELS: usize = 4096;

/// The tolerance of a region integral `int [w qx, w qy, m] dt` whose components have the
/// scales `scale`: for every component `k` and sub-interval `[t0, t1]` with Kronrod
/// value `I_k`, an error estimate below `QUADRATURE_TOLERANCE max((t1 - t0) scale_k,
/// |I_k|)` (the relative term covers moments dominated by the tread compliance, far
/// above `Fz L` for extreme loads) or below `QUADRATURE_TOLERANCE / 1024 scale_k`, or at
/// the rounding level of the rule; at most [`MAX_PANELS`] panels.
pub(crate) fn region_tolerance(scale: [f64; 3]) -> Tolerance<3> {
    Tolerance {
        per_width: QUADRATURE_TOLERANCE,
        scale,
        relative: QUADRATURE_TOLERANCE,
        absolute: scale.map(|s| QUADRATURE_TOLERANCE / 1024.0 * s),
        max_panels: MAX_PANELS,
    }
}

/// The limit where `c p(t) - k t` first turns negative, `t` in `0..=1` (eq. 20 and
/// eq. 59 have this form): `1` if it never does, `0` if it is negative right after the
/// entry.
///
/// For the adhesion limit `c = mu Fz` (friction times load) and `k = 2 |S|` (the
/// elastic stress `(2/L^2) |S| xi` times `L`); for the transition limit
/// `c = mu Fz (1 - sx)(1/Cs + 1/Calpha)` and `k = 2 hypot(sx, sy)`.
///
/// Every distribution is concave on each of its pieces, so on a piece whose left end
/// is non-negative the function has at most one sign change: the scan takes the first
/// piece whose right end is negative (for a table by bisection of the running minimum
/// of `p_i / t_i`, O(log n)) and brackets the root there. The root finder is
/// the Illinois variant of regula falsi with bisection whenever an update leaves the
/// bracket, stopped when the bracket is narrower than [`LIMIT_TOLERANCE`] relative to
/// its upper end, the function vanishes (exact in one step for linear pieces: uniform
/// and tabulated distributions) or after 100 iterations. It returns the end on the
/// adhesion side (`c p - k t >= 0`), so the stress up to the limit never exceeds the
/// friction limit.
pub(crate) fn first_crossing(d: &PressureDistribution, c: f64, k: f64) -> f64 {
    if k <= 0.0 {
        // No elastic stress (no slip): nothing ever reaches the limit.
        return 1.0;
    }
    if c <= 0.0 || k == f64::INFINITY {
        return 0.0;
    }
    let g = |t: f64| c * d.shape(t) - k * t;
    let p0 = d.shape(0.0);
    if p0 <= 0.0 && c * d.entry_slope() - k <= 0.0 {
        // Zero pressure at the entry, growing more slowly than the elastic stress.
        return 0.0;
    }
    if let PressureDistribution::Tabulated(table) = d {
        // The first knot below the line by bisection; its segment brackets the root.
        let Some(j) = table.first_negative_knot(c, k) else {
            return 1.0;
        };
        let [lo, hi, p0, p1] = table.segment_knots(j);
        let glo = c * p0 - k * lo;
        if glo < 0.0 {
            // A knot within rounding of the line: the limit is there.
            return lo;
        }
        // g is linear on the segment: its root directly, moved to the adhesion side
        // (g >= 0) by at most a few ulps.
        let ghi = c * p1 - k * hi;
        let mut t = lo + glo * ((hi - lo) / (glo - ghi));
        if !(t >= lo && t < hi) {
            return bracketed_root(&g, lo, hi, glo, ghi);
        }
        for _ in 0..4 {
            if t <= lo || g(t) >= 0.0 {
                return t;
            }
            t = f64::from_bits(t.to_bits() - 1);
        }
        return bracketed_root(&g, lo, hi, glo, ghi);
    }
    let breaks = d.breakpoints();
    let (mut lo, mut glo) = (0.0, c * p0);
    for &hi in &breaks[1..] {
        let ghi = g(hi);
        if ghi >= 0.0 {
            (lo, glo) = (hi, ghi);
            continue;
        }
        return bracketed_root(&g, lo, hi, glo, ghi);
    }
    1.0
}

/// A root of `g` in `(lo, hi)` with `g(lo) >= 0 > g(hi)` and one sign change between.
fn bracketed_root(g: &impl Fn(f64) -> f64, lo: f64, hi: f64, glo: f64, ghi: f64) -> f64 {
    let (mut lo, mut hi, mut glo, mut ghi) = (lo, hi, glo, ghi);
    // Which end the last step replaced (+1 hi, -1 lo): Illinois halves the value kept twice.
    let mut last = 0i8;
    for _ in 0..MAX_ITERATIONS {
        if hi - lo <= LIMIT_TOLERANCE * hi {
            break;
        }
        let mut t = lo + glo * ((hi - lo) / (glo - ghi));
        if !(t > lo && t < hi) {
            t = 0.5 * (lo + hi);
        }
        let gt = g(t);
        if gt == 0.0 {
            return t;
        }
        if gt > 0.0 {
            (lo, glo) = (t, gt);
            if last == -1 {
                ghi *= 0.5;
            }
            last = -1;
        } else {
            (hi, ghi) = (t, gt);
            if last == 1 {
                glo *= 0.5;
            }
            last = 1;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::pressure::table::{PowerLaw, Tabulated};

    #[test]
    fn roots_of_the_closed_form_limits() {
        // Uniform: c - k t; parabolic: t (6 c (1 - t) - k).
        for (c, k) in [
            (900.0, 100.0),
            (900.0, 1800.0),
            (900.0, 5000.0),
            (1.0, 5.99),
        ] {
            let u = first_crossing(&PressureDistribution::Uniform, c, k);
            assert!(
                (u - (c / k).min(1.0)).abs() <= LIMIT_TOLERANCE,
                "{c} {k}: {u}"
            );
            let p = first_crossing(&PressureDistribution::Parabolic, c, k);
            let expect = (1.0 - k / (6.0 * c)).max(0.0);
            assert!((p - expect).abs() <= 2.0 * LIMIT_TOLERANCE, "{c} {k}: {p}");
        }
        assert_eq!(
            first_crossing(&PressureDistribution::Parabolic, 1.0, 6.0),
            0.0
        );
        assert_eq!(
            first_crossing(&PressureDistribution::Uniform, 1.0, 0.0),
            1.0
        );
        assert_eq!(
            first_crossing(&PressureDistribution::Uniform, 1.0, f64::INFINITY),
            0.0
        );
        assert_eq!(
            first_crossing(&PressureDistribution::Uniform, 0.0, 1.0),
            0.0
        );
        // Power law, n = 3: root of (4/3)(1 - |1-2t|^3) c = k t, checked by residual,
        // on the first piece (k = 3) and on the second (k = 2).
        let d = PressureDistribution::PowerLaw(PowerLaw::new(3.0).unwrap());
        let t = first_crossing(&d, 1.0, 3.0);
        assert!(t > 0.0 && t < 0.5, "{t}");
        assert!((d.shape(t) - 3.0 * t).abs() < 1e-14, "{t}");
        let t = first_crossing(&d, 1.0, 2.0);
        assert!(t > 0.5 && t < 1.0, "{t}");
        assert!((d.shape(t) - 2.0 * t).abs() < 1e-14, "{t}");
    }

    #[test]
    fn the_first_crossing_of_a_two_peaked_table() {
        // Peaks at 0.2 and 0.8, a dip to 0.1 between: c p(t) - k t turns negative in
        // the dip first, although it is positive again near the second peak.
        let d = PressureDistribution::Tabulated(
            Tabulated::new(&[0.0, 0.2, 0.5, 0.8, 1.0], &[0.5, 2.0, 0.1, 2.0, 0.5]).unwrap(),
        );
        let t = first_crossing(&d, 1.0, 1.0);
        assert!(t > 0.2 && t < 0.5, "{t}");
        assert!((d.shape(t) - t).abs() < 1e-15);
    }
}
