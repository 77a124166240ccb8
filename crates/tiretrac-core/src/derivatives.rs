//! Exact first derivatives of `Fx`, `Fy` and `Mz` with respect to the operating point
//! (`sx`, `alpha`, `Fz`, `V`) and to every tire parameter (feature `derivatives`).
//!
//! ```
//! use tiretrac_core::derivatives::Param;
//! use tiretrac_core::{HsriNbs2, OperatingPoint, TireParams};
//!
//! let model = HsriNbs2::new(TireParams::fr70_14());
//! let op = OperatingPoint::new(0.1, 4f64.to_radians(), 1000.0, 25.0);
//! let (t, d) = model.evaluate_with_derivatives(&op)?;
//! let dfx_dsx = d.inputs.fx.sx; // [force/unit slip]
//! let dfy_dcalpha = d.params.fy[Param::CorneringStiffness]; // [force/(force/rad)]
//! assert!(t.fx < 0.0 && dfx_dsx.is_finite() && dfy_dcalpha.is_finite());
//! # Ok::<(), tiretrac_core::Error>(())
//! ```
//!
//! # Method
//! Forward-mode automatic differentiation: the model kernel (the contact model's forces, the same
//! code the evaluation runs with `f64`) is run once with dual numbers
//! (the fixed-size [`Dual<N>`](crate::num::dual::Dual)), each input and parameter seeded with its own unit
//! derivative. The derivatives are exact up to rounding (no step size, no truncation
//! error). The returned [`Traction`] is the plain `f64` evaluation's, bit for bit.
//!
//! # Where a derivative is one-sided
//! The forces are piecewise smooth: the traction mode (which regions the contact holds)
//! changes where a limit (`xi_a`, `xi_s`) reaches `0`, `L` or the other limit, and the
//! HSRI friction law is held at zero where `1 - As Vs <= 0`. Every branch compares real
//! parts, so at such a boundary the derivative is that of the branch the evaluation
//! takes there, which is the side given by the test written in the kernel:
//! - complete adhesion is taken while `2 |S| <= mu Fz` (uniform pressure): at the
//!   boundary, the derivative of complete adhesion (the side of smaller slip);
//! - with parabolic pressure full sliding is taken once `|S| >= 3 mu0 Fz`: at the
//!   boundary, the derivative of full sliding (the side of larger slip);
//! - a transition limit clamped to `0` or `1` is constant (derivative of the clamped
//!   side) only beyond the bound; at the bound itself it is the unclamped formula's;
//! - `xi_s <= xi_a` (no transition region): `xi_s = xi_a` is taken with the transition
//!   formula's derivative at equality;
//! - friction held at zero (`1 - As Vs <= 0`): derivative zero.
//!
//! Most models' forces are continuously differentiable across the adhesion-limit
//! boundaries (the region contributions vanish smoothly); the one-sided choice matters
//! where they are not (e.g. HSRI-NBS-I at `2 |S| = mu Fz`, the kink of the friction law).
//!
//! At zero slip (`sx = 0` and `alpha = 0`) the direction of the slip is undefined; the
//! derivatives with respect to `sx` and `alpha` are taken in two passes, each along the
//! direction in which that input moves the slip away from zero. The forces are
//! differentiable there, so these are the ordinary (two-sided) derivatives.
//!
//! With `Fz = 0` (wheel off the ground) the derivative with respect to `Fz` is the
//! right-hand one (`Fz -> 0+`); all others are zero.
//!
//! At wheel lock (`sx = 1`, the end of the domain) the derivative with respect to `sx`
//! is the left-hand one. The kernel's lock branch holds the slip modulus
//! `|S| = hypot(Cs sx, Calpha sy)/(1 - sx)` at `inf`, which carries no derivative, so
//! all derivatives at lock are the exact derivatives at `sx = 1 - LOCK_OFFSET`
//! (`2^-30`, about `9.3e-10`): the forces are smooth on the left of lock, so these
//! differ from the left-hand limit by about `1e-9` of the second derivative. The
//! returned `Traction` is the one at lock.
//!
//! Derivation and measured accuracy: `docs/derivations/09-derivatives.md`.

use core::ops::Index;

use crate::contact::model::{ContactModel, Forces, Given, Kernel};
use crate::models::model::{ClosedForm, TractionModel};
use crate::models::AnyModel;
use crate::num::dual::Dual;
use crate::types::error::{DomainError, Error};
use crate::types::operating::OperatingPoint;
pub use crate::types::params::Param;
use crate::types::params::TireData;
use crate::types::range::EquivalentSlipSlopes;
use crate::types::slip::Slip;
use crate::types::traction::Traction;

/// The operating-point inputs derivatives are taken with respect to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Input {
    /// `sx` [-].
    Sx,
    /// `alpha` \[rad\].
    Alpha,
    /// `Fz` \[force\].
    Fz,
    /// `V` [length/time].
    V,
}

impl Input {
    /// All inputs, in the order of [`OperatingPoint`]'s fields.
    pub const ALL: [Input; 4] = [Input::Sx, Input::Alpha, Input::Fz, Input::V];

    /// The [`OperatingPoint`] field name (`"sx"`, `"alpha"`, `"fz"`, `"v"`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Input::Sx => "sx",
            Input::Alpha => "alpha",
            Input::Fz => "fz",
            Input::V => "v",
        }
    }
}

/// The derivatives of one output with respect to the four operating-point inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputGradient {
    /// `d/dsx` [output/unit slip].
    pub sx: f64,
    /// `d/dalpha` [output/rad].
    pub alpha: f64,
    /// `d/dFz` [output/force].
    pub fz: f64,
    /// `d/dV` [output/(length/time)].
    pub v: f64,
}

impl Index<Input> for InputGradient {
    type Output = f64;
    fn index(&self, i: Input) -> &f64 {
        match i {
            Input::Sx => &self.sx,
            Input::Alpha => &self.alpha,
            Input::Fz => &self.fz,
            Input::V => &self.v,
        }
    }
}

/// `d(Fx, Fy, Mz)/d(sx, alpha, Fz, V)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputJacobian {
    /// Derivatives of `Fx`.
    pub fx: InputGradient,
    /// Derivatives of `Fy`.
    pub fy: InputGradient,
    /// Derivatives of `Mz`; `None` for a model without an aligning moment.
    pub mz: Option<InputGradient>,
}

/// The derivatives of one output with respect to the nine tire parameters, indexed by
/// [`Param`] (units: output per unit of the parameter).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ParamGradient([f64; 9]);

impl ParamGradient {
    /// The values in the order of [`Param::ALL`].
    #[must_use]
    pub const fn to_array(self) -> [f64; 9] {
        self.0
    }

    /// `(parameter, derivative)` pairs in the order of [`Param::ALL`].
    pub fn iter(&self) -> impl Iterator<Item = (Param, f64)> + '_ {
        Param::ALL.iter().map(|&p| (p, self.0[p.index()]))
    }
}

impl Index<Param> for ParamGradient {
    type Output = f64;
    fn index(&self, p: Param) -> &f64 {
        &self.0[p.index()]
    }
}

/// `d(Fx, Fy, Mz)/d(parameter)` for every tire parameter.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ParamJacobian {
    /// Derivatives of `Fx`.
    pub fx: ParamGradient,
    /// Derivatives of `Fy`.
    pub fy: ParamGradient,
    /// Derivatives of `Mz`; `None` for a model without an aligning moment.
    pub mz: Option<ParamGradient>,
}

/// `d(Fx, Fy, Mz)/d(parameter)` for `N` chosen tire parameters
/// ([`param_jacobian_of`](AnyModel::param_jacobian_of)): entry `j` of each array is the
/// derivative with respect to the `j`-th parameter of the list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelectedParamJacobian<const N: usize> {
    /// Derivatives of `Fx`.
    pub fx: [f64; N],
    /// Derivatives of `Fy`.
    pub fy: [f64; N],
    /// Derivatives of `Mz`; `None` for a model without an aligning moment.
    pub mz: Option<[f64; N]>,
}

/// All first derivatives of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Derivatives {
    /// With respect to the operating point.
    pub inputs: InputJacobian,
    /// With respect to the tire parameters.
    pub params: ParamJacobian,
}

/// The derivative methods of a model type with a generic kernel.
macro_rules! derivative_methods {
    () => {
        /// The evaluation ([`evaluate`](crate::TractionModel::evaluate), bit for bit) and
        /// the derivatives of `Fx`, `Fy`, `Mz` with respect to `sx`, `alpha`, `Fz`, `V`.
        ///
        /// # Errors
        /// As [`evaluate`](crate::TractionModel::evaluate) (the domain is checked the same
        /// way); [`DomainError::Undefined`] where a derivative is not finite.
        pub fn evaluate_with_input_derivatives(
            &self,
            op: &OperatingPoint,
        ) -> Result<(Traction, InputJacobian), Error> {
            Ok((self.evaluate(op)?, input_jacobian(self, op)?))
        }

        /// The evaluation and the derivatives with respect to the operating point and to
        /// every tire parameter.
        ///
        /// # Errors
        /// As [`evaluate_with_input_derivatives`](Self::evaluate_with_input_derivatives).
        pub fn evaluate_with_derivatives(
            &self,
            op: &OperatingPoint,
        ) -> Result<(Traction, Derivatives), Error> {
            Ok((self.evaluate(op)?, derivatives(self, op)?))
        }

        /// `d(Fx, Fy, Mz)/d(sx, alpha, Fz, V)` at `op` (checked like
        /// [`evaluate`](crate::TractionModel::evaluate)).
        ///
        /// # Errors
        /// As [`evaluate_with_input_derivatives`](Self::evaluate_with_input_derivatives).
        pub fn input_jacobian(&self, op: &OperatingPoint) -> Result<InputJacobian, Error> {
            input_jacobian(self, op)
        }

        /// All derivatives at `op`, with respect to the operating point and every tire
        /// parameter (checked like [`evaluate`](crate::TractionModel::evaluate)).
        ///
        /// # Errors
        /// As [`evaluate_with_input_derivatives`](Self::evaluate_with_input_derivatives).
        pub fn derivatives(&self, op: &OperatingPoint) -> Result<Derivatives, Error> {
            derivatives(self, op)
        }

        /// The derivatives of `Fx`, `Fy`, `Mz` with respect to the tire parameters
        /// `params` only (checked like [`evaluate`](crate::TractionModel::evaluate)): the
        /// dual numbers carry `N` derivatives instead of the 13 of
        /// [`derivatives`](Self::derivatives), whose parameter entries these equal bit
        /// for bit (each derivative component is computed on its own). A parameter
        /// listed twice gets the same entries twice.
        ///
        /// # Errors
        /// As [`evaluate_with_input_derivatives`](Self::evaluate_with_input_derivatives).
        pub fn param_jacobian_of<const N: usize>(
            &self,
            op: &OperatingPoint,
            params: [Param; N],
        ) -> Result<SelectedParamJacobian<N>, Error> {
            selected_param_jacobian(self, op, params)
        }
    };
}

impl<M: ContactModel> ClosedForm<M> {
    derivative_methods!();
}

impl AnyModel {
    derivative_methods!();
}

/// Where the derivatives at wheel lock are taken: `sx = 1 - LOCK_OFFSET` (see the
/// [module documentation](self)).
pub const LOCK_OFFSET: f64 = 1.0 / (1u64 << 30) as f64;

/// Number of inputs seeded.
const NI: usize = 4;
/// Inputs and parameters seeded.
const NA: usize = NI + 9;

/// `x` with the unit derivative `k` (none for `None`).
#[inline(always)]
fn seeded<const N: usize>(x: f64, k: Option<usize>) -> Dual<N> {
    Dual::seeded(x, k)
}

/// The tire of `model` in dual numbers, parameter `p` seeded at `offset + p.index()` (no
/// parameter seeded for `offset = None`).
fn dual_tire<const N: usize>(data: &TireData, offset: Option<usize>) -> TireData<Dual<N>> {
    let s = |p: Param| seeded(p.get(data), offset.map(|o| o + p.index()));
    TireData {
        contact_length: s(Param::ContactLength),
        carcass_stiffness_x: s(Param::CarcassStiffnessX),
        carcass_stiffness_y: s(Param::CarcassStiffnessY),
        braking_stiffness: s(Param::BrakingStiffness),
        cornering_stiffness: s(Param::CorneringStiffness),
        static_friction: s(Param::StaticFriction),
        speed_sensitivity: s(Param::SpeedSensitivity),
        sliding_friction_x: s(Param::SlidingFrictionX),
        sliding_friction_y: s(Param::SlidingFrictionY),
    }
}

/// The kernel at `op` with the inputs seeded as `seeds` (`[sx, alpha, fz, v]`).
fn run<M: Kernel + TractionModel + ?Sized, const N: usize>(
    model: &M,
    op: &OperatingPoint,
    tire: &TireData<Dual<N>>,
    seeds: [Option<usize>; NI],
) -> Forces<[f64; N]> {
    let sx = seeded(op.sx, seeds[0]);
    let alpha = seeded(op.alpha, seeds[1]);
    let fz = seeded(op.fz, seeds[2]);
    let v = seeded(op.v, seeds[3]);
    let slip = Slip::of(sx, alpha, tire);
    let f = model.forces(Given {
        tire,
        slip: &slip,
        fz,
        v,
    });
    let g = |x: Dual<N>| x.d;
    Forces {
        fx: g(f.fx),
        fy: g(f.fy),
        mz: f.mz.map(g),
        adhesion_limit: g(f.adhesion_limit),
        transition_limit: g(f.transition_limit),
    }
}

/// The gradients of the kernel at `op` (checked like
/// [`evaluate`](crate::TractionModel::evaluate)), inputs at `0..NI`, parameters (when
/// `params`) from `NI` on; at zero slip `alpha` in a second pass.
fn gradients<M: Kernel + TractionModel + ?Sized, const N: usize>(
    model: &M,
    op: &OperatingPoint,
    params: bool,
) -> Result<Forces<[f64; N]>, Error> {
    op.check(model.name())?;
    let data = model.tire().data();
    let tire = dual_tire::<N>(data, params.then_some(NI));
    let op = &short_of_lock(op);
    let mut f = if op.sx == 0.0 && op.alpha == 0.0 {
        // Zero slip: sx and alpha move the slip vector in different directions; one
        // pass each (see the module documentation).
        let mut f = run(model, op, &tire, [Some(0), None, Some(2), Some(3)]);
        let a = run::<M, 1>(
            model,
            op,
            &dual_tire(data, None),
            [None, Some(0), None, None],
        );
        f.fx[1] = a.fx[0];
        f.fy[1] = a.fy[0];
        f.adhesion_limit[1] = a.adhesion_limit[0];
        f.transition_limit[1] = a.transition_limit[0];
        if let (Some(m), Some(am)) = (f.mz.as_mut(), a.mz) {
            m[1] = am[0];
        }
        f
    } else {
        run(model, op, &tire, [Some(0), Some(1), Some(2), Some(3)])
    };
    if op.fz == 0.0 {
        // Off the ground: only d/dFz (right-hand) is not zero.
        for g in [Some(&mut f.fx), Some(&mut f.fy), f.mz.as_mut()]
            .into_iter()
            .flatten()
        {
            for (k, x) in g.iter_mut().enumerate() {
                if k != 2 {
                    *x = 0.0;
                }
            }
        }
    }
    finite_or_error(model.name(), f)
}

/// `op`, or at lock the point just short of it where the left-hand derivatives are
/// taken (see the module documentation).
#[inline]
fn short_of_lock(op: &OperatingPoint) -> OperatingPoint {
    if op.sx >= 1.0 {
        OperatingPoint {
            sx: 1.0 - LOCK_OFFSET,
            ..*op
        }
    } else {
        *op
    }
}

/// `f`, or the error naming `model` when a derivative of a force or the moment is not
/// finite.
fn finite_or_error<const N: usize>(
    model: &'static str,
    f: Forces<[f64; N]>,
) -> Result<Forces<[f64; N]>, Error> {
    let finite = |g: &[f64; N]| g.iter().all(|x| x.is_finite());
    if finite(&f.fx) && finite(&f.fy) && f.mz.as_ref().is_none_or(finite) {
        Ok(f)
    } else {
        Err(Error::OutOfDomain {
            model,
            reason: DomainError::Undefined("a derivative is not finite at this operating point"),
        })
    }
}

/// The derivatives with respect to the parameters `params` (seeded at `0..N`, no input
/// seeded), checked like [`evaluate`](crate::TractionModel::evaluate).
fn selected_param_jacobian<M: Kernel + TractionModel + ?Sized, const N: usize>(
    model: &M,
    op: &OperatingPoint,
    params: [Param; N],
) -> Result<SelectedParamJacobian<N>, Error> {
    op.check(model.name())?;
    let data = model.tire().data();
    let mut tire = dual_tire::<N>(data, None);
    for (j, p) in params.iter().enumerate() {
        // Every slot of a parameter listed more than once is seeded.
        let mut x = p.get(&tire);
        x.d[j] = 1.0;
        p.set(&mut tire, x);
    }
    let op = short_of_lock(op);
    let mut f = run(model, &op, &tire, [None; NI]);
    if op.fz == 0.0 {
        // Off the ground the forces are zero whatever the tyre.
        f.fx = [0.0; N];
        f.fy = [0.0; N];
        if let Some(m) = f.mz.as_mut() {
            *m = [0.0; N];
        }
    }
    let f = finite_or_error(model.name(), f)?;
    Ok(SelectedParamJacobian {
        fx: f.fx,
        fy: f.fy,
        mz: f.mz,
    })
}

fn input_gradient<const N: usize>(g: &[f64; N]) -> InputGradient {
    InputGradient {
        sx: g[0],
        alpha: g[1],
        fz: g[2],
        v: g[3],
    }
}

impl InputJacobian {
    /// The input part (`0..NI`) of the gradients `f`.
    fn of<const N: usize>(f: &Forces<[f64; N]>) -> Self {
        Self {
            fx: input_gradient(&f.fx),
            fy: input_gradient(&f.fy),
            mz: f.mz.as_ref().map(input_gradient),
        }
    }
}

fn param_gradient<const N: usize>(g: &[f64; N]) -> ParamGradient {
    let mut p = [0.0; 9];
    for (k, x) in p.iter_mut().enumerate() {
        *x = g[NI + k];
    }
    ParamGradient(p)
}

/// `d(Fx, Fy, Mz)/d(sx, alpha, Fz, V)` at `op` (checked like
/// [`evaluate`](crate::TractionModel::evaluate)).
///
/// # Errors
/// As [`AnyModel::evaluate_with_input_derivatives`].
pub(crate) fn input_jacobian<M: Kernel + TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
) -> Result<InputJacobian, Error> {
    Ok(InputJacobian::of(&gradients::<M, NI>(model, op, false)?))
}

/// All derivatives at `op` (checked like [`evaluate`](crate::TractionModel::evaluate)).
///
/// # Errors
/// As [`AnyModel::evaluate_with_input_derivatives`].
pub(crate) fn derivatives<M: Kernel + TractionModel + ?Sized>(
    model: &M,
    op: &OperatingPoint,
) -> Result<Derivatives, Error> {
    let f = gradients::<M, NA>(model, op, true)?;
    Ok(Derivatives {
        inputs: InputJacobian::of(&f),
        params: ParamJacobian {
            fx: param_gradient(&f.fx),
            fy: param_gradient(&f.fy),
            mz: f.mz.as_ref().map(param_gradient),
        },
    })
}

/// The derivatives of one output through the operating-range laws
/// ([`AnyModel::range_derivatives`]): with respect to the operating point's four inputs
/// (the load with the laws' load dependence), its camber and its inflation pressure.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RangeGradient {
    /// `d/dsx` [output/unit slip].
    pub sx: f64,
    /// `d/dalpha` [output/rad].
    pub alpha: f64,
    /// `d/dFz` [output/force]: the model's own and through the tyre the laws give at
    /// the load.
    pub fz: f64,
    /// `d/dV` [output/(length/time)].
    pub v: f64,
    /// `d/dgamma` [output/rad]: through the camber's equivalent slip angle.
    pub camber: f64,
    /// `d/dp` [output/pressure]: through the tyre the laws give at the pressure.
    pub pressure: f64,
}

/// `d(Fx, Fy, Mz)/d(sx, alpha, Fz, V, gamma, p)` through the operating-range laws.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RangeJacobian {
    /// Derivatives of `Fx`.
    pub fx: RangeGradient,
    /// Derivatives of `Fy`.
    pub fy: RangeGradient,
    /// Derivatives of `Mz`; `None` for a model without an aligning moment.
    pub mz: Option<RangeGradient>,
}

impl AnyModel {
    /// The model (its tyre the one at the laws' reference condition) evaluated at `op`
    /// through `laws` ([`RangeLaws::point`](crate::types::range::RangeLaws::point)) and
    /// the derivatives of `Fx`, `Fy`, `Mz` with respect to `sx`, `alpha`, `Fz`, `V`, the
    /// camber and the pressure, by the chain rule: the model's exact derivatives at the
    /// point (with respect to its inputs and the nine tyre parameters) times the exact
    /// derivatives of the laws' tyre with respect to `Fz` and `p` (dual numbers through
    /// [`RangeLaws::tire_data`](crate::types::range::RangeLaws::tire_data)) and of the
    /// equivalent slip angle with respect to `sx`, `alpha`, `gamma` and the contact
    /// length. The conicity force `c Fz xi_a/L` is differentiated with the adhesion
    /// limit's own dual-number derivatives, the rolling resistance `-f_r Fz` exactly.
    /// One-sided where the model's are (module
    /// documentation).
    ///
    /// # Errors
    /// As [`RangeLaws::point`](crate::types::range::RangeLaws::point) and
    /// [`derivatives`](Self::derivatives).
    pub fn range_derivatives(
        &self,
        laws: &crate::types::range::RangeLaws,
        op: &OperatingPoint,
    ) -> Result<(Traction, RangeJacobian), Error> {
        let name = self.name();
        let base = self.tire();
        let point = laws.point(base, op, name)?;
        let model = self.with_tire(point.tire);
        let t = model.evaluate(&point.op)?;
        let f = gradients::<AnyModel, NA>(&model, &point.op, true)?;
        // Fy gains c Fz a (a = xi_a / L): its gradient is c (a dFz + Fz da).
        let c = point.conicity;
        let mut fy = f.fy;
        for (k, g) in fy.iter_mut().enumerate() {
            *g += c * point.op.fz * f.adhesion_limit[k];
        }
        fy[2] += c * t.adhesion_limit;
        // Fx gains -f_r Fz.
        let mut fx = f.fx;
        fx[2] -= point.rolling_resistance;
        let d = Derivatives {
            inputs: InputJacobian {
                fx: input_gradient(&fx),
                fy: input_gradient(&fy),
                mz: f.mz.as_ref().map(input_gradient),
            },
            params: ParamJacobian {
                fx: param_gradient(&fx),
                fy: param_gradient(&fy),
                mz: f.mz.as_ref().map(param_gradient),
            },
        };
        // The laws' tyre against (Fz, p): dual numbers seeded in Fz (0) and p (1).
        let p0 = op.pressure.unwrap_or(laws.nominal_pressure);
        let dtire: [[f64; 2]; 9] = if op.fz > 0.0 {
            let cst = |x: f64| Dual::<2>::seeded(x, None);
            let dual_base = dual_tire::<2>(base.data(), None);
            let dual_laws = crate::types::range::RangeLaws::from_array(laws.to_array().map(cst));
            let at = dual_laws.tire_data(
                &dual_base,
                Dual::<2>::seeded(op.fz, Some(0)),
                Dual::<2>::seeded(p0, Some(1)),
            );
            Param::ALL.map(|q| q.get(&at).d)
        } else {
            [[0.0; 2]; 9]
        };
        // The equivalent slip angle tan(a) = tan(alpha + ps) - (1 - sx) sin(g) c,
        // c = k_g L / (6 R).
        let l = point.tire.contact_length();
        let c = laws.camber_slip(l);
        let slopes = EquivalentSlipSlopes::at(
            op.alpha + laws.ply_steer,
            op.sx,
            op.camber,
            c,
            point.op.alpha,
        );
        let (da_dalpha, da_dsx, da_dgamma) = (slopes.alpha, slopes.sx, slopes.gamma);
        // c is proportional to L.
        let da_dl = slopes.camber_slip * (c / l);
        let dl = dtire[Param::ContactLength.index()];
        let chain = |g: InputGradient, pg: ParamGradient| {
            let through = |k: usize| {
                Param::ALL
                    .iter()
                    .map(|q| pg[*q] * dtire[q.index()][k])
                    .sum::<f64>()
                    + g.alpha * da_dl * dl[k]
            };
            RangeGradient {
                sx: g.sx + g.alpha * da_dsx,
                alpha: g.alpha * da_dalpha,
                fz: g.fz + through(0),
                v: g.v,
                camber: g.alpha * da_dgamma,
                pressure: through(1),
            }
        };
        let jac = RangeJacobian {
            fx: chain(d.inputs.fx, d.params.fx),
            fy: chain(d.inputs.fy, d.params.fy),
            mz: d.inputs.mz.zip(d.params.mz).map(|(g, pg)| chain(g, pg)),
        };
        Ok((point.finish(t), jac))
    }
}

#[cfg(test)]
mod range_tests {
    use super::*;
    use crate::models::ModelName;
    use crate::types::params::TireParams;
    use crate::types::range::RangeLaws;

    /// Every derivative through the laws equals a central difference of the evaluation
    /// through the laws, for every model, at loads and pressures off the reference, with
    /// camber, ply steer, conicity, rolling resistance and load-dependent friction and
    /// stiffness.
    #[test]
    fn range_derivatives_are_central_differences() {
        let laws = RangeLaws::fr70_14_si_with_every_term();
        let base = TireParams::fr70_14_si();
        let p0 = laws.nominal_pressure;
        let points = [
            OperatingPoint::new(0.05, 0.03, 3000.0, 20.0)
                .with_camber(0.04)
                .with_pressure(Some(1.1 * p0)),
            OperatingPoint::new(-0.1, -0.06, 6000.0, 12.0)
                .with_camber(-0.03)
                .with_pressure(Some(0.9 * p0)),
            OperatingPoint::new(0.3, 0.1, 4448.0, 25.0).with_pressure(Some(p0)),
        ];
        for &name in ModelName::ALL {
            let model = AnyModel::new(name, base);
            for op in points {
                let eval = |op: OperatingPoint| {
                    let p = laws.point(&base, &op, name.as_str()).unwrap();
                    let t = p.finish(name.build(p.tire).evaluate(&p.op).unwrap());
                    [t.fx, t.fy, t.mz.unwrap_or(0.0)]
                };
                let (t, j) = model.range_derivatives(&laws, &op).unwrap();
                let direct = eval(op);
                assert_eq!([t.fx, t.fy, t.mz.unwrap_or(0.0)], direct);
                let grads = [Some(j.fx), Some(j.fy), j.mz];
                type Get = fn(&RangeGradient) -> f64;
                type Shift = fn(OperatingPoint, f64) -> OperatingPoint;
                let cases: [(f64, Get, Shift); 6] = [
                    (1e-6, |g| g.sx, |o, h| OperatingPoint { sx: o.sx + h, ..o }),
                    (
                        1e-6,
                        |g| g.alpha,
                        |o, h| OperatingPoint {
                            alpha: o.alpha + h,
                            ..o
                        },
                    ),
                    (1e-2, |g| g.fz, |o, h| OperatingPoint { fz: o.fz + h, ..o }),
                    (1e-5, |g| g.v, |o, h| OperatingPoint { v: o.v + h, ..o }),
                    (1e-6, |g| g.camber, |o, h| o.with_camber(o.camber + h)),
                    (
                        1.0,
                        |g| g.pressure,
                        |o, h| o.with_pressure(o.pressure.map(|p| p + h)),
                    ),
                ];
                for (k, (h, get, shift)) in cases.iter().enumerate() {
                    let (a, b) = (eval(shift(op, *h)), eval(shift(op, -*h)));
                    for out in 0..3 {
                        let Some(g) = grads[out] else { continue };
                        let fd = (a[out] - b[out]) / (2.0 * h);
                        let exact = get(&g);
                        let scale = (direct[out].abs() + 1.0) / [1.0, 1.0, op.fz, op.v, 1.0, p0][k];
                        assert!(
                            (fd - exact).abs() <= 1e-5 * scale.max(exact.abs()),
                            "{name:?} {op:?} input {k} output {out}: {exact} vs {fd}"
                        );
                    }
                }
            }
        }
    }
}
