//! Numerical quadrature: the contact-patch engine's region integrals, the check of every
//! closed form against the stress and displacement distributions it integrates, and
//! user-defined fields.
//!
//! One rule: adaptive Gauss-Kronrod, the 15-point Kronrod value (exact for polynomials of
//! degree 22) kept, its difference to the embedded 7-point Gauss rule (exact for degree
//! 13) the error estimate of a panel, over `K` components at once. Each piece between the break points is bisected
//! depth-first over a fixed stack until every panel's estimate meets its tolerance: no
//! allocation, no recursion, at most 40 bisections deep and a bounded number of panels per
//! call, so it cannot hang. Integrands with kinks or jumps converge by
//! bisection; passing the break points makes it faster, and exact for piecewise
//! polynomials of degree <= 13.

/// Deepest bisection of a piece (a panel of `2^-40` of its width).
pub(crate) const MAX_DEPTH: u32 = 40;

/// An error estimate below this many units of rounding of `int |f|` over the panel is
/// rounding noise of the rule itself, which refinement cannot reduce.
const ROUNDING_ULPS: f64 = 64.0;

/// The panel bound of [`integrate`]: room for the bisection toward some ten thousand kinks
/// or jumps not passed as break points (about 80 panels each), and a few million
/// evaluations of the integrand at most.
const SCALAR_MAX_PANELS: usize = 1 << 20;

/// Absolute error floor: an estimate below it is accepted whatever the scale (values this
/// small are rounding noise of subnormal integrands).
const ABSOLUTE_FLOOR: f64 = 1e-290;

/// Kronrod nodes on `[0, 1]` (positive half of the symmetric 15-point rule; the odd
/// ones and the centre are the 7-point Gauss rule's).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for the odd-indexed Kronrod nodes (1, 3, 5) and the centre.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// When a panel is accepted: for every component `k`, its error estimate
/// `e_k = |K15_k - G7_k|` (panel width `w`, Kronrod value `I_k`, Kronrod value of `|f_k|`
/// `A_k`) satisfies one of
/// - `e_k <= per_width * (w * scale[k])` (an error budget spread over the interval),
/// - `e_k <= relative * |I_k|`,
/// - `e_k <= absolute[k]` (slivers),
/// - `e_k <= 64 eps A_k` or `e_k <= 1e-290` (the rounding level of the rule).
///
/// A NaN estimate meets none of them and is bisected until the bounds stop it:
/// [`MAX_DEPTH`], and `max_panels` panels (both rules evaluated once) per integral.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Tolerance<const K: usize> {
    /// Error allowed per unit width of a panel and unit of `scale`.
    pub per_width: f64,
    /// The scale of each component's integrand.
    pub scale: [f64; K],
    /// Error allowed relative to the panel's value.
    pub relative: f64,
    /// Error allowed on any panel, per component.
    pub absolute: [f64; K],
    /// At most this many panels per integral; those beyond are not bisected further.
    pub max_panels: usize,
}

impl<const K: usize> Tolerance<K> {
    /// Whether the estimates of a panel of `width` meet the tolerance (see the type).
    #[inline]
    fn accepts(&self, width: f64, value: &[f64; K], lower: &[f64; K], abs: &[f64; K]) -> bool {
        (0..K).all(|k| {
            let err = (value[k] - lower[k]).abs();
            let noise = ROUNDING_ULPS * f64::EPSILON * abs[k];
            err <= self.per_width * (width * self.scale[k])
                || err <= self.relative * value[k].abs()
                || err <= self.absolute[k]
                || err <= noise.max(ABSOLUTE_FLOOR)
        })
    }
}

/// The refinement stopped at [`MAX_DEPTH`] or at [`Tolerance::max_panels`] before every panel met the
/// tolerance; `estimate` is the integral from the panels reached (the deepest where the
/// depth stopped it, one panel for each interval left where the panel count did).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NotConverged<const K: usize> {
    /// The integral over the whole interval from the panels evaluated.
    pub estimate: [f64; K],
}

/// `int_lo^hi f dt` for the `K` components of `f` at once, split first at the `breaks`
/// inside `(lo, hi)` (need not be sorted), every panel refined until it meets `tol`, the
/// Kronrod values summed from left to right. Zero if `hi <= lo`.
///
/// # Errors
/// [`NotConverged`], with the estimate, if a bound stopped the refinement first.
pub(crate) fn integrate_components<const K: usize>(
    f: &impl Fn(f64) -> [f64; K],
    lo: f64,
    hi: f64,
    breaks: &[f64],
    tol: &Tolerance<K>,
) -> Result<[f64; K], NotConverged<K>> {
    let mut total = [0.0; K];
    if hi <= lo {
        return Ok(total);
    }
    let mut panels = 0;
    let mut converged = true;
    let mut left = lo;
    for right in piece_ends(breaks, lo, hi) {
        let part = adaptive(f, left, right, tol, &mut panels, &mut converged);
        for (acc, x) in total.iter_mut().zip(part) {
            *acc += x;
        }
        left = right;
    }
    if converged {
        Ok(total)
    } else {
        Err(NotConverged { estimate: total })
    }
}

/// `int_a^b f(x) dx` to absolute tolerance about `tol`, splitting first at `breaks`
/// (points outside `(a, b)` are ignored; they need not be sorted).
///
/// The adaptive Gauss-Kronrod (7/15) rule of this module with one component: every
/// panel of width `w` refined until its error estimate is below `tol w / |b - a|` (or at
/// the rounding level of the rule), at most 40 bisections deep and `2^20` panels. Where the bounds stop the refinement (a jump or a
/// singularity without a break point, a NaN), the estimate from the panels reached.
#[must_use]
pub fn integrate<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, breaks: &[f64], tol: f64) -> f64 {
    let (lo, hi, sign) = if b < a { (b, a, -1.0) } else { (a, b, 1.0) };
    let tolerance = Tolerance {
        per_width: tol / (hi - lo),
        scale: [1.0],
        relative: 0.0,
        absolute: [0.0],
        max_panels: SCALAR_MAX_PANELS,
    };
    let [value] = integrate_components(&|x| [f(x)], lo, hi, breaks, &tolerance)
        .unwrap_or_else(|e| e.estimate);
    sign * value
}

/// The right ends of the pieces of `(lo, hi)` split at the `breaks` inside it, in
/// increasing order, the last one `hi`; sorted breaks are walked once, others searched for
/// the next one each time (no allocation either way).
fn piece_ends(breaks: &[f64], lo: f64, hi: f64) -> impl Iterator<Item = f64> + '_ {
    let sorted = breaks.windows(2).all(|w| w[0] <= w[1]);
    let mut next_index = 0;
    let mut left = Some(lo);
    core::iter::from_fn(move || {
        let l = left?;
        let right = if sorted {
            while next_index < breaks.len() && breaks[next_index] <= l {
                next_index += 1;
            }
            breaks.get(next_index).copied().filter(|&p| p < hi)
        } else {
            breaks
                .iter()
                .copied()
                .filter(|&p| p > l && p < hi)
                .reduce(f64::min)
        };
        left = right;
        Some(right.unwrap_or(hi))
    })
}

/// The 15-point Kronrod rule of the components of `f` on `[l, r]`, the 7-point Gauss
/// rule, and the Kronrod rule of their absolute values (the rounding level).
#[inline]
fn gauss_kronrod<const K: usize>(
    f: &impl Fn(f64) -> [f64; K],
    l: f64,
    r: f64,
) -> ([f64; K], [f64; K], [f64; K]) {
    let (mid, half) = (0.5 * (l + r), 0.5 * (r - l));
    let centre = f(mid);
    let mut kronrod = [0.0; K];
    let mut gauss = [0.0; K];
    let mut abs = [0.0; K];
    for k in 0..K {
        kronrod[k] = WGK[7] * centre[k];
        gauss[k] = WG[3] * centre[k];
        abs[k] = WGK[7] * centre[k].abs();
    }
    for i in 0..7 {
        let dx = half * XGK[i];
        let (lo, hi) = (f(mid - dx), f(mid + dx));
        for k in 0..K {
            let sum = lo[k] + hi[k];
            kronrod[k] += WGK[i] * sum;
            abs[k] += WGK[i] * (lo[k].abs() + hi[k].abs());
            if i % 2 == 1 {
                gauss[k] += WG[i / 2] * sum;
            }
        }
    }
    (
        kronrod.map(|x| x * half),
        gauss.map(|x| x * half),
        abs.map(|x| x * half),
    )
}

/// One piece of [`integrate_components`]: depth-first bisection over a fixed stack. A
/// panel that fails the tolerance at [`MAX_DEPTH`], or any panel beyond
/// [`Tolerance::max_panels`] (which is not bisected further), is kept and clears
/// `converged`.
fn adaptive<const K: usize>(
    f: &impl Fn(f64) -> [f64; K],
    lo: f64,
    hi: f64,
    tol: &Tolerance<K>,
    panels: &mut usize,
    converged: &mut bool,
) -> [f64; K] {
    // (left, right, depth); depth-first, so at most MAX_DEPTH + 1 entries are pending.
    let mut stack = [(0.0, 0.0, 0u32); MAX_DEPTH as usize + 2];
    stack[0] = (lo, hi, 0);
    let mut top = 1;
    let mut total = [0.0; K];
    while top > 0 {
        top -= 1;
        let (l, r, depth) = stack[top];
        *panels += 1;
        let spent = *panels > tol.max_panels;
        *converged &= !spent;
        let (value, lower, abs) = gauss_kronrod(f, l, r);
        let m = 0.5 * (l + r);
        // An interval too short to halve in floating point is accepted as it is.
        if tol.accepts(r - l, &value, &lower, &abs) || m <= l || m >= r {
            for k in 0..K {
                total[k] += value[k];
            }
        } else if spent || depth >= MAX_DEPTH {
            *converged = false;
            for k in 0..K {
                total[k] += value[k];
            }
        } else {
            stack[top] = (m, r, depth + 1);
            stack[top + 1] = (l, m, depth + 1);
            top += 2;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomials_and_jumps() {
        let p = |x: f64| 3.0 * x * x - 2.0 * x + 1.0;
        assert!((integrate(p, 0.0, 2.0, &[], 1e-14) - 6.0).abs() < 1e-13);
        assert!((integrate(p, 2.0, 0.0, &[], 1e-14) + 6.0).abs() < 1e-13);
        // A jump at 0.3 without a break point still converges.
        let step = |x: f64| if x < 0.3 { 1.0 } else { 2.0 };
        assert!((integrate(step, 0.0, 1.0, &[], 1e-13) - 1.7).abs() < 1e-11);
        assert!((integrate(step, 0.0, 1.0, &[0.3, 5.0, -1.0], 1e-14) - 1.7).abs() < 1e-14);
        let s = |x: f64| libm::sin(x);
        assert!((integrate(s, 0.0, core::f64::consts::PI, &[], 1e-14) - 2.0).abs() < 1e-13);
        // A NaN integrand stops at the bounds instead of bisecting forever.
        assert!(integrate(|_| f64::NAN, 0.0, 1.0, &[], 1e-14).is_nan());
    }

    #[test]
    fn exact_for_degree_thirteen_and_adapts_to_kinks() {
        // |t - 0.3|^1.1: the power-law pressure's behaviour at its centre for n = 1.1.
        let f = |t: f64| [t.powi(13), 1.0, (t - 0.3).abs().powf(1.1)];
        let tol = Tolerance {
            per_width: 1e-12,
            scale: [1.0; 3],
            relative: 1e-12,
            absolute: [1e-15; 3],
            max_panels: 4096,
        };
        let r = integrate_components(&f, 0.0, 1.0, &[0.3], &tol).unwrap();
        assert!((r[0] - 1.0 / 14.0).abs() < 1e-15);
        assert!((r[1] - 1.0).abs() < 1e-15);
        let exact = (0.3f64.powf(2.1) + 0.7f64.powf(2.1)) / 2.1;
        assert!((r[2] - exact).abs() < 1e-12, "{}", r[2] - exact);
        // A jump not passed as a break point is bisected toward until the depth bound,
        // which leaves the estimate within the deepest panel's width of the value.
        let jump = |t: f64| [if t < 1.0 / 3.0 { 0.0 } else { 1.0 }, 0.0, 0.0];
        let e = integrate_components(&jump, 0.0, 1.0, &[], &tol).unwrap_err();
        assert!((e.estimate[0] - 2.0 / 3.0).abs() < 2f64.powi(-40), "{e:?}");
        // A NaN is bisected everywhere until the panel bound.
        let nan = |_t: f64| [f64::NAN, 0.0, 0.0];
        let e = integrate_components(&nan, 0.0, 1.0, &[], &tol).unwrap_err();
        assert!(e.estimate[0].is_nan());
    }

    #[test]
    fn pieces_follow_the_breaks_in_increasing_order() {
        let ends = |b: &[f64]| {
            let mut v = [0.0; 6];
            let mut n = 0;
            for (slot, e) in v.iter_mut().zip(piece_ends(b, 0.0, 1.0)) {
                *slot = e;
                n += 1;
            }
            (v, n)
        };
        let want = ([0.25, 0.5, 1.0, 0.0, 0.0, 0.0], 3);
        assert_eq!(ends(&[0.0, 0.25, 0.5, 1.0]), want);
        assert_eq!(ends(&[0.5, 2.0, f64::NAN, 0.25, -1.0, 0.5]), want);
        assert_eq!(ends(&[]), ([1.0, 0.0, 0.0, 0.0, 0.0, 0.0], 1));
        // A NaN upper end ends the walk at once.
        assert_eq!(piece_ends(&[0.5], 0.0, f64::NAN).count(), 1);
    }
}
