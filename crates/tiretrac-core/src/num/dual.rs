//! A fixed-size forward dual number ([`Dual`]): the [`Scalar`] the kernels run with to
//! carry exact first derivatives (the `derivatives` module and the simulator's slopes).
//! `N` derivative components in an array: no allocation, no `std`, no test for absent
//! derivatives in every operation.
//!
//! Comparisons compare real parts, so a kernel branch differentiates the side it takes
//! (see [`scalar`](crate::num::scalar)). `sin_cos` and `unit` take the real parts of the
//! `f64` path ([`trig`](crate::num::trig)) and the derivatives by the chain rule; `unit`
//! of the zero vector takes the direction in which it leaves zero along the one seed that
//! moves it most.

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::num::scalar::{Scalar, Select};

/// A forward dual number `re + d . eps` (`eps_i eps_j = 0`): a value and its `N`
/// derivatives, fixed size, no allocation and no branch on absent derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<const N: usize> {
    /// The value.
    pub re: f64,
    /// The derivatives with respect to the `N` seeds.
    pub d: [f64; N],
}

/// `a x + b y` component by component.
#[inline(always)]
fn axpby<const N: usize>(a: f64, x: [f64; N], b: f64, y: [f64; N]) -> [f64; N] {
    core::array::from_fn(|k| a * x[k] + b * y[k])
}

impl<const N: usize> Dual<N> {
    /// The dual number with value `re` and derivatives `d`.
    #[inline(always)]
    #[must_use]
    pub const fn new(re: f64, d: [f64; N]) -> Self {
        Self { re, d }
    }

    /// `x` with the unit derivative `k` (none for `None`).
    #[inline(always)]
    #[must_use]
    pub fn seeded(x: f64, k: Option<usize>) -> Self {
        let mut d = [0.0; N];
        if let Some(k) = k {
            d[k] = 1.0;
        }
        Self::new(x, d)
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, axpby(1.0, self.d, 1.0, o.d))
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, axpby(1.0, self.d, -1.0, o.d))
    }
}
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, axpby(o.re, self.d, self.re, o.d))
    }
}
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let q = self.re * inv;
        Self::new(q, axpby(inv, self.d, -q * inv, o.d))
    }
}
impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.re, self.d.map(|x| -x))
    }
}
impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: f64) -> Self {
        Self::new(self.re + o, self.d)
    }
}
impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: f64) -> Self {
        Self::new(self.re - o, self.d)
    }
}
impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        Self::new(self.re * o, self.d.map(|x| x * o))
    }
}
impl<const N: usize> Div<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: f64) -> Self {
        Self::new(self.re / o, self.d.map(|x| x / o))
    }
}

impl<const N: usize> Scalar for Dual<N> {
    crate::num::scalar::bool_mask_methods!();
    #[inline(always)]
    fn cst(x: f64) -> Self {
        Self::new(x, [0.0; N])
    }
    #[inline(always)]
    fn is_lt(self, other: Self) -> bool {
        self.re < other.re
    }
    #[inline(always)]
    fn is_le(self, other: Self) -> bool {
        self.re <= other.re
    }
    #[inline(always)]
    fn is_gt(self, other: Self) -> bool {
        self.re > other.re
    }
    #[inline(always)]
    fn is_ge(self, other: Self) -> bool {
        self.re >= other.re
    }
    #[inline(always)]
    fn is_eq(self, other: Self) -> bool {
        self.re == other.re
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = libm::sqrt(self.re);
        Self::new(r, self.d.map(|x| 0.5 * x / r))
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        if self.re >= other.re {
            self
        } else {
            other
        }
    }
    #[inline(always)]
    fn clamp(self, lo: f64, hi: f64) -> Self {
        if self.re < lo {
            Self::cst(lo)
        } else if self.re > hi {
            Self::cst(hi)
        } else {
            self
        }
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = crate::num::trig::sin_cos(self.re);
        (
            Self::new(s, self.d.map(|x| x * c)),
            Self::new(c, self.d.map(|x| -x * s)),
        )
    }
    #[inline(always)]
    fn unit(x: Self, y: Self) -> ((Self, Self), Self) {
        let ((ex, ey), h) = crate::num::trig::unit(x.re, y.re);
        if h > 0.0 {
            let dh = axpby(ex, x.d, ey, y.d);
            let inv = 1.0 / h;
            return (
                (
                    Self::new(ex, axpby(inv, x.d, -ex * inv, dh)),
                    Self::new(ey, axpby(inv, y.d, -ey * inv, dh)),
                ),
                Self::new(h, dh),
            );
        }
        // The zero vector: the direction in which it leaves zero, along the one seed
        // that moves it (the caller seeds one slip at a time there).
        let mut best = (0.0, 0.0, 0.0);
        for k in 0..N {
            let n2 = x.d[k] * x.d[k] + y.d[k] * y.d[k];
            if n2 > best.2 {
                best = (x.d[k], y.d[k], n2);
            }
        }
        let z = Self::cst(0.0);
        if !(best.2 > 0.0 && best.2.is_finite()) {
            return ((z, z), z);
        }
        let n = libm::sqrt(best.2);
        let (ex, ey) = (best.0 / n, best.1 / n);
        (
            (Self::cst(ex), Self::cst(ey)),
            Self::new(0.0, axpby(ex, x.d, ey, y.d)),
        )
    }
    #[inline(always)]
    fn product<const K: usize>(factors: [Self; K]) -> Self {
        factors.iter().fold(Self::cst(1.0), |p, &f| p * f)
    }
}
