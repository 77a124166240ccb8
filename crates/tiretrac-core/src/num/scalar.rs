//! The number type of the model kernels.
//!
//! The closed forms of [`slip`](crate::types::slip), [`pressure`](crate::contact::pressure),
//! [`friction`](crate::contact::friction), [`regions`](crate::contact::regions) and the models are written
//! once, generic over a [`Scalar`]. The evaluation path instantiates them with `f64`,
//! where every operation is the plain floating-point one (the generic code compiles to
//! exactly the non-generic code: same operations, same order, same results). With the
//! `derivatives` feature they are also instantiated with forward-mode dual numbers
//! ([`Dual<N>`](crate::num::dual::Dual)), which carry the exact first derivatives with respect to
//! up to `N` seeded inputs and parameters alongside the value
//! (the `derivatives` module). The data-parallel batch kernels instantiate them with
//! [`Lanes<N>`](crate::num::lanes::Lanes), `N` operating points at once.
//!
//! # Branches as masks
//! Every branch of the kernels (mode and region limits, clamps, the wheel-lock case) is
//! a comparison giving a [`Scalar::Mask`] and a [`Scalar::branch`] on it:
//!
//! - `f64`: the mask is a `bool` and `branch(m, then, otherwise)` is exactly
//!   `if m { then() } else { otherwise() }` (only the side taken is computed);
//! - dual numbers: the comparisons compare real parts, so the derivative is that of the
//!   branch taken, and at a boundary between two branches it is one-sided;
//! - lanes: the mask holds one `bool` per lane; where all lanes agree only that side is
//!   computed, otherwise both are and the results are blended lane by lane
//!   ([`Select`]). Each lane gets what the `f64` branch gives for its own point.
//!
//! A branch may return any [`Select`] type: a number, a tuple of them, or one of the
//! kernels' small result structs (region forces, an adhesion limit, a tread point).

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// A real number, a real number carrying derivatives, or several independent real
/// numbers, as the model kernels compute with it. Implemented for `f64` (the evaluation
/// path), [`Lanes<N>`](crate::num::lanes::Lanes) (`N` points at once) and
/// [`Dual<N>`](crate::num::dual::Dual) (exact derivatives).
///
/// The arithmetic operators and the methods are the plain IEEE operations for `f64` (lane
/// by lane for lanes); the few helpers where the `f64` path uses a hand-written fast or
/// overflow-safe form ([`sin_cos`](Scalar::sin_cos), [`unit`](Scalar::unit),
/// [`product`](Scalar::product)) keep that form for `f64` and lanes and have the
/// straightforward differentiable equivalent for dual numbers. Every branch of a kernel
/// is a comparison ([`is_lt`](Scalar::is_lt), ...) and a [`branch`](Scalar::branch)
/// (see the [module documentation](self)).
pub trait Scalar:
    Copy
    + core::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// The outcome of a comparison: `bool` for `f64` and dual numbers, one `bool` per
    /// lane for [`Lanes`](crate::num::lanes::Lanes).
    type Mask: Copy
        + core::fmt::Debug
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;

    /// Whether `mask` holds everywhere (the `bool` itself; every lane).
    fn all(mask: Self::Mask) -> bool;
    /// Whether `mask` holds anywhere (the `bool` itself; some lane).
    fn any(mask: Self::Mask) -> bool;

    /// The constant `x` (no derivative).
    fn cst(x: f64) -> Self;

    /// `self < other` (by real part for dual numbers, lane by lane for lanes).
    fn is_lt(self, other: Self) -> Self::Mask;
    /// `self <= other` (see [`is_lt`](Scalar::is_lt)).
    fn is_le(self, other: Self) -> Self::Mask;
    /// `self > other` (see [`is_lt`](Scalar::is_lt)).
    fn is_gt(self, other: Self) -> Self::Mask;
    /// `self >= other` (see [`is_lt`](Scalar::is_lt)).
    fn is_ge(self, other: Self) -> Self::Mask;
    /// `self == other` (see [`is_lt`](Scalar::is_lt)).
    fn is_eq(self, other: Self) -> Self::Mask;

    /// `a` where `mask` holds, else `b` (both already computed).
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;

    /// The branch `if mask { then() } else { otherwise() }` of the kernels, for any
    /// [`Select`] result: exactly that `if` for `f64` and dual numbers; for lanes only
    /// the side all lanes take when they agree, otherwise both sides blended lane by
    /// lane (each lane's value is that of its own side).
    #[inline(always)]
    fn branch<R: Select<Self>>(
        mask: Self::Mask,
        then: impl FnOnce() -> R,
        otherwise: impl FnOnce() -> R,
    ) -> R {
        if Self::all(mask) {
            then()
        } else if !Self::any(mask) {
            otherwise()
        } else {
            R::select(mask, then(), otherwise())
        }
    }

    /// Square root.
    fn sqrt(self) -> Self;

    /// The larger of `self` and `other` (by real part for dual numbers); for `f64`
    /// exactly [`f64::max`], for lanes `f64::max` lane by lane.
    fn max(self, other: Self) -> Self;

    /// `self` clamped to `lo..=hi` (by real part for dual numbers, where a clamped
    /// value is the constant bound); for `f64` exactly [`f64::clamp`], for lanes
    /// `f64::clamp` lane by lane.
    fn clamp(self, lo: f64, hi: f64) -> Self;

    /// `(sin x, cos x)` on the slip-angle domain: [`slip::sin_cos`](crate::num::trig::sin_cos)
    /// for `f64`.
    fn sin_cos(self) -> (Self, Self);

    /// Unit vector along `(x, y)` and the length `hypot(x, y)`; `((0, 0), 0)` for the
    /// zero vector. For `f64` the fast, overflow-safe form of slip state.
    ///
    /// The zero vector is where the direction is undefined. A dual number whose real
    /// parts are zero but whose derivative parts are not (at zero slip, with the slip
    /// seeded) takes the direction in which the vector leaves zero: the derivative of
    /// `(x, y)` with respect to the one seed that moves it (the caller seeds at most one
    /// such input at a time there); the length then has that directional derivative.
    fn unit(x: Self, y: Self) -> ((Self, Self), Self);

    /// The product of `factors`; for `f64` the overflow-safe
    /// [`regions::safe_product`](crate::num::products::safe_product).
    fn product<const K: usize>(factors: [Self; K]) -> Self;

    /// The sum of the [`product`](Scalar::product)s of `rows`, in row order (0 without
    /// rows); for `f64` [`regions::safe_sum_of_products`](crate::num::products::safe_sum_of_products):
    /// the same bits with one overflow test for all rows.
    #[inline(always)]
    fn sum_of_products<const K: usize, const N: usize>(rows: [[Self; K]; N]) -> Self {
        rows.iter()
            .map(|r| Self::product(*r))
            .reduce(|s, p| s + p)
            .unwrap_or(Self::cst(0.0))
    }
}

/// A value a kernel branch ([`Scalar::branch`]) returns: blended by a mask of the
/// number type `T`, component by component.
pub trait Select<T: Scalar>: Sized {
    /// `a` where `mask` holds, else `b`.
    fn select(mask: T::Mask, a: Self, b: Self) -> Self;
}

impl<T: Scalar> Select<T> for T {
    #[inline(always)]
    fn select(mask: T::Mask, a: Self, b: Self) -> Self {
        T::select(mask, a, b)
    }
}

impl<T: Scalar, A: Select<T>, B: Select<T>> Select<T> for (A, B) {
    #[inline(always)]
    fn select(mask: T::Mask, a: Self, b: Self) -> Self {
        (A::select(mask, a.0, b.0), B::select(mask, a.1, b.1))
    }
}

impl<T: Scalar, A: Select<T>, B: Select<T>, C: Select<T>> Select<T> for (A, B, C) {
    #[inline(always)]
    fn select(mask: T::Mask, a: Self, b: Self) -> Self {
        (
            A::select(mask, a.0, b.0),
            B::select(mask, a.1, b.1),
            C::select(mask, a.2, b.2),
        )
    }
}

/// [`Select`] for a struct whose fields are all of the number type `T`:
/// `select_fields!(RegionForces { fx, fy, mz })`.
macro_rules! select_fields {
    ($ty:ident { $($field:ident),* }) => {
        impl<T: $crate::num::scalar::Scalar> $crate::num::scalar::Select<T> for $ty<T> {
            #[inline(always)]
            fn select(mask: T::Mask, a: Self, b: Self) -> Self {
                Self {
                    $($field: T::select(mask, a.$field, b.$field)),*
                }
            }
        }
    };
}
pub(crate) use select_fields;

/// The mask type, `all`, `any`, `select` and `branch` of a [`Scalar`] whose mask is a
/// plain `bool` (one point: `f64` and the dual numbers): an `if` on the mask, inlined so
/// that the `f64` path compiles to the branch it replaces.
macro_rules! bool_mask_methods {
    () => {
        type Mask = bool;

        #[inline(always)]
        fn all(mask: bool) -> bool {
            mask
        }
        #[inline(always)]
        fn any(mask: bool) -> bool {
            mask
        }
        #[inline(always)]
        fn select(mask: bool, a: Self, b: Self) -> Self {
            if mask {
                a
            } else {
                b
            }
        }
        #[inline(always)]
        fn branch<R: Select<Self>>(
            mask: bool,
            then: impl FnOnce() -> R,
            otherwise: impl FnOnce() -> R,
        ) -> R {
            if mask {
                then()
            } else {
                otherwise()
            }
        }
    };
}
pub(crate) use bool_mask_methods;

impl Scalar for f64 {
    bool_mask_methods!();

    #[inline(always)]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn is_lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn is_le(self, other: Self) -> bool {
        self <= other
    }
    #[inline(always)]
    fn is_gt(self, other: Self) -> bool {
        self > other
    }
    #[inline(always)]
    fn is_ge(self, other: Self) -> bool {
        self >= other
    }
    #[inline(always)]
    fn is_eq(self, other: Self) -> bool {
        self == other
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline(always)]
    fn clamp(self, lo: f64, hi: f64) -> Self {
        f64::clamp(self, lo, hi)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        crate::num::trig::sin_cos(self)
    }
    #[inline(always)]
    fn unit(x: Self, y: Self) -> ((Self, Self), Self) {
        crate::num::trig::unit(x, y)
    }
    #[inline(always)]
    fn product<const K: usize>(factors: [Self; K]) -> Self {
        crate::num::products::safe_product(factors)
    }
    #[inline(always)]
    fn sum_of_products<const K: usize, const N: usize>(rows: [[Self; K]; N]) -> Self {
        crate::num::products::safe_sum_of_products(rows)
    }
}
