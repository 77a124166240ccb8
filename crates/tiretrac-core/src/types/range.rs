//! The tyre over its operating range: the parameters of the models as functions of the
//! vertical load `Fz` and the inflation pressure `p` (off by default).
//!
//! The report characterises its tyre at one load and one pressure ("the data gathering
//! procedures must be performed with the actual tire at the inflation pressure for which
//! traction response simulation is desired", test chapter) and evaluates every model
//! with those constants. A simulator's loads and pressures vary. [`OperatingRange`] is the
//! one concept that gives the tyre at `(Fz, p)` from the tyre at its reference condition
//! `(Fz0, p0)`, in one of three forms:
//!
//! * [`RangeLaws`], laws with 15 parameters, each with a unit and a meaning
//!   ([`RangeLaws::PARAMETERS`]): the contact length from the tyre's deflection, the
//!   traction stiffnesses from the tread (brush theory) in series with a load-independent
//!   part that the pressure stiffens, the friction coefficients from the mean contact
//!   pressure (and a first-order pressure term), the carcass rates from the inflation
//!   pressure, the ply-steer, conicity and rolling-resistance offsets, and camber as its
//!   equivalent slip angle ([`RangeLaws::point`]);
//! * [`LoadScaling`], a power law `X(Fz) = X0 (Fz / Fz0)^n` for `L`, `Cs`, `Calpha`;
//! * [`LoadTable`], piecewise-linear interpolation in `Fz` of measured `L`, `Cs`, `Calpha`.
//!
//! [`OperatingRange::Off`], the default, uses the tyre as given: the report's models are
//! reproduced bit for bit. The laws are written once for any number type
//! ([`Scalar`]), so that a fit can treat the law parameters as fitted parameters and
//! take exact derivatives through them ([`RangeLaws::tire_data`]).
//!
//! Derivation, references and the FR70-14 worked example ([`RangeLaws::fr70_14`]):
//! `docs/derivations/10-operating-range.md`.

use crate::num::scalar::Scalar;
use crate::types::error::Error;
use crate::types::operating::{OperatingPoint, MAX_MAGNITUDE};
use crate::types::params::{TireData, TireParams, INCH_IN_M, LBF_IN_N};
use crate::types::traction::Traction;

/// One pound-force per square inch in pascals.
pub const PSI_IN_PA: f64 = LBF_IN_N / (INCH_IN_M * INCH_IN_M);

/// The operating-range laws of one tyre: 15 parameters, each with a unit and a physical
/// meaning (table in [`RangeLaws::PARAMETERS`]). The tyre's own [`TireParams`] are its
/// values at the reference condition `(Fz0, p0)`; [`RangeLaws::tire_data`] gives them at
/// any `(Fz, p)`.
///
/// The number type `T` is `f64` except where a fit differentiates through the laws (dual
/// numbers): every field is then a fitted parameter like the tyre's own.
///
/// Laws (with `P = p/p0`, `X0` the reference value of `X`):
///
/// ```text
/// kz   = kz0 (1 - e_z + e_z P)                          vertical stiffness
/// d    = Fz / kz,  d0 = Fz0 / kz0                       deflection (d <= R)
/// L    = L0 sqrt((2 R d - d^2) / (2 R d0 - d0^2))       chord of the deflected circle
/// K    = K0 (1 - e + e P)                               carcass rate vs pressure
/// C    = C0 r^2 k / ((1 - s) k + s r^2),  r = L / L0, k = K / K0
///                                         tread (~L^2) in series with the rest (~k)
/// mu   = mu_ref (1 + p_mu (P - 1)) / (1 - m + m q),  q = (Fz / Fz0) / r
///                                         mean contact pressure ratio, pressure slope
/// alpha_eff = alpha + ply_steer;  Fy += conicity Fz (xi_a / L);  Fx -= f_r Fz
/// tan(alpha_eq) = tan(alpha_eff) - (1 - sx) k_g L sin(gamma) / (6 R)   camber
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeLaws<T = f64> {
    /// `Fz0` \[force\]: reference load, the load at which the tyre's parameters hold.
    pub reference_load: T,
    /// `p0` \[pressure\]: nominal inflation pressure, at which the tyre's parameters hold
    /// (the pressure of an operating point that gives none).
    pub nominal_pressure: T,
    /// `R` \[length\]: unloaded outer radius of the tyre.
    pub radius: T,
    /// `kz0` [force/length]: vertical (radial) stiffness at the nominal pressure: the
    /// reference deflection is `Fz0 / kz0`.
    pub vertical_stiffness: T,
    /// `e_z` [-], `0..=1`: share of the vertical stiffness carried by the inflation
    /// pressure (1: a membrane, `kz ~ p`; 0: the structure alone).
    pub vertical_inflation_share: T,
    /// `s_x` [-], `0..=1`: share of the longitudinal slip compliance at the reference
    /// that lies outside the tread (carcass and belt). 0: pure brush, `Cs ~ L^2`;
    /// 1: `Cs` independent of the contact length.
    pub braking_compliance_share: T,
    /// `s_y` [-], `0..=1`: the same for the cornering stiffness `Calpha`.
    pub cornering_compliance_share: T,
    /// `m0` [-], `0..=1`: saturation of the static friction `mu0` with the mean contact
    /// pressure (0: Coulomb friction, independent of the load; 1: a constant limiting
    /// shear stress, `mu0 ~ 1/q`).
    pub static_friction_saturation: T,
    /// `ms` [-], `0..=1`: the same for the sliding friction `mu_x`, `mu_y` (the speed
    /// sensitivity `As` is kept).
    pub sliding_friction_saturation: T,
    /// `e_K` [-], `0..=1`: share of the carcass spring rates `Kx`, `Ky` carried by the
    /// inflation pressure (membrane tension); the report measures them independent of
    /// load (Figures 25-26).
    pub carcass_inflation_share: T,
    /// `alpha_ps` \[rad\]: ply-steer angle, added to the slip angle (the lateral force and
    /// aligning moment a tyre develops at zero slip angle from its belt's cord angles).
    pub ply_steer: T,
    /// `c` [-]: conicity, the lateral force at zero slip per unit load in complete
    /// adhesion (`Fy += c Fz xi_a/L`; it acts on the adhering tread only, a cone shape
    /// deforms no sliding element).
    pub conicity: T,
    /// `k_g` [-], `0..=10`: camber thrust over the thin-disc brush value
    /// `Calpha L sin(gamma) / (6 R)` (`docs/derivations/11-camber.md`): Pacejka's
    /// `1 - eps_gamma` where the belt takes out part of the camber curvature (below 1),
    /// above 1 for a wide tread with a rounded crown.
    pub camber_thrust_factor: T,
    /// `p_mu` [-], `-1..=1`: relative change of the friction coefficients per unit
    /// relative change of the pressure, `mu ~ 1 + p_mu (P - 1)` (at least a tenth of
    /// the value at `p0`): the first-order pressure term of the Magic Formula's peak
    /// friction (`p_Px3`, `p_Py3`), which no brush law gives.
    pub friction_pressure_slope: T,
    /// `f_r` [-], `-0.1..=0.1`: rolling resistance, a longitudinal force `-f_r Fz`
    /// opposing the rolling at every slip (the hysteresis of the deforming carcass and
    /// tread; 0.005-0.03 for car and racing tyres). A negative value is no physical
    /// rolling resistance: it is what a rig's zero offset of `Fx` fits to (the Magic
    /// Formula's `p_Vx1`).
    pub rolling_resistance: T,
}

/// The number of [`RangeLaws`] parameters.
pub const LAW_COUNT: usize = 15;

/// One parameter of [`RangeLaws`]: its field name, symbol, unit and meaning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawParameter {
    /// The field name, e.g. `"radius"`.
    pub name: &'static str,
    /// The symbol in the derivation, e.g. `"R"`.
    pub symbol: &'static str,
    /// The unit, in the core's unit-agnostic terms (`force`, `length`, `pressure`, ...).
    pub unit: &'static str,
    /// The physical meaning.
    pub meaning: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
}

const fn law(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    meaning: &'static str,
    min: f64,
    max: f64,
) -> LawParameter {
    LawParameter {
        name,
        symbol,
        unit,
        meaning,
        min,
        max,
    }
}

/// Smallest load ratio `Fz / Fz0` the laws are applied at (lower loads use this one).
pub const MIN_LOAD_RATIO: f64 = 1e-3;
/// Largest load ratio `Fz / Fz0` the laws are applied at (higher loads use this one):
/// beyond `1e-3..1e3` no law says anything about a tyre, and the limits keep every value
/// of a valid tyre within range.
pub const MAX_LOAD_RATIO: f64 = 1e3;

/// The smallest positive value of a scale parameter (`Fz0`, `p0`, `R`, `kz0`).
const TINY: f64 = 1.0 / MAX_MAGNITUDE;

impl<T: Copy> RangeLaws<T> {
    /// The parameters as an array, in the order of [`RangeLaws::PARAMETERS`].
    #[must_use]
    pub const fn to_array(&self) -> [T; LAW_COUNT] {
        [
            self.reference_load,
            self.nominal_pressure,
            self.radius,
            self.vertical_stiffness,
            self.vertical_inflation_share,
            self.braking_compliance_share,
            self.cornering_compliance_share,
            self.static_friction_saturation,
            self.sliding_friction_saturation,
            self.carcass_inflation_share,
            self.ply_steer,
            self.conicity,
            self.camber_thrust_factor,
            self.friction_pressure_slope,
            self.rolling_resistance,
        ]
    }

    /// The laws from an array in the order of [`RangeLaws::PARAMETERS`].
    #[must_use]
    pub const fn from_array(v: [T; LAW_COUNT]) -> Self {
        Self {
            reference_load: v[0],
            nominal_pressure: v[1],
            radius: v[2],
            vertical_stiffness: v[3],
            vertical_inflation_share: v[4],
            braking_compliance_share: v[5],
            cornering_compliance_share: v[6],
            static_friction_saturation: v[7],
            sliding_friction_saturation: v[8],
            carcass_inflation_share: v[9],
            ply_steer: v[10],
            conicity: v[11],
            camber_thrust_factor: v[12],
            friction_pressure_slope: v[13],
            rolling_resistance: v[14],
        }
    }
}

impl RangeLaws<f64> {
    /// The parameters: name, symbol, unit, meaning and range, in the order of
    /// [`to_array`](Self::to_array).
    pub const PARAMETERS: [LawParameter; LAW_COUNT] = [
        law("reference_load", "Fz0", "force", "load at which the tyre's parameters hold", TINY, MAX_MAGNITUDE),
        law("nominal_pressure", "p0", "pressure", "inflation pressure at which the tyre's parameters hold", TINY, MAX_MAGNITUDE),
        law("radius", "R", "length", "unloaded outer radius", TINY, MAX_MAGNITUDE),
        law("vertical_stiffness", "kz0", "force/length", "vertical stiffness at p0", TINY, MAX_MAGNITUDE),
        law("vertical_inflation_share", "e_z", "-", "share of the vertical stiffness carried by the inflation pressure", 0.0, 1.0),
        law("braking_compliance_share", "s_x", "-", "share of the longitudinal slip compliance outside the tread at the reference", 0.0, 1.0),
        law("cornering_compliance_share", "s_y", "-", "share of the lateral slip compliance outside the tread at the reference", 0.0, 1.0),
        law("static_friction_saturation", "m0", "-", "saturation of mu0 with the mean contact pressure (0 Coulomb, 1 constant shear strength)", 0.0, 1.0),
        law("sliding_friction_saturation", "ms", "-", "saturation of mu_x, mu_y with the mean contact pressure", 0.0, 1.0),
        law("carcass_inflation_share", "e_K", "-", "share of the carcass rates Kx, Ky carried by the inflation pressure", 0.0, 1.0),
        law("ply_steer", "alpha_ps", "rad", "slip-angle offset of the belt's cord angles", -0.1, 0.1),
        law("conicity", "c", "-", "lateral force per unit load at zero slip from the cone shape", -0.1, 0.1),
        law("camber_thrust_factor", "k_g", "-", "camber thrust over the thin-disc brush value Calpha L sin(gamma) / (6 R)", 0.0, 10.0),
        law("friction_pressure_slope", "p_mu", "-", "relative change of friction per relative change of pressure", -1.0, 1.0),
        law("rolling_resistance", "f_r", "-", "longitudinal force per unit load opposing the rolling at every slip", -0.1, 0.1),
    ];

    /// Validate `laws`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first field outside its range
    /// ([`RangeLaws::PARAMETERS`]), and `vertical_stiffness` if the reference deflection
    /// `Fz0 / kz0` is not below the radius.
    pub fn new(laws: RangeLaws) -> Result<Self, Error> {
        for (p, value) in Self::PARAMETERS.iter().zip(laws.to_array()) {
            if !(value.is_finite() && (p.min..=p.max).contains(&value)) {
                return Err(Error::InvalidParameter {
                    field: p.name,
                    value,
                    requirement: range_text(p),
                });
            }
        }
        let d0 = laws.reference_load / laws.vertical_stiffness;
        if d0 >= laws.radius {
            return Err(Error::InvalidParameter {
                field: "vertical_stiffness",
                value: laws.vertical_stiffness,
                requirement: "reference deflection Fz0/kz0 below the radius R",
            });
        }
        Ok(laws)
    }

    /// The laws that leave the tyre as it is at its reference condition for every
    /// `(Fz, p)` except through the contact length: every share 1 for the stiffnesses,
    /// 0 for friction and the carcass, no offsets, the thin-disc camber thrust. A starting
    /// point for a fit.
    ///
    /// # Errors
    /// As [`RangeLaws::new`].
    pub fn geometric(
        reference_load: f64,
        nominal_pressure: f64,
        radius: f64,
        vertical_stiffness: f64,
    ) -> Result<Self, Error> {
        Self::new(RangeLaws {
            reference_load,
            nominal_pressure,
            radius,
            vertical_stiffness,
            vertical_inflation_share: 0.0,
            braking_compliance_share: 1.0,
            cornering_compliance_share: 1.0,
            static_friction_saturation: 0.0,
            sliding_friction_saturation: 0.0,
            carcass_inflation_share: 0.0,
            // No offsets, the thin-disc camber thrust, no pressure term: as the FR70-14.
            ..Self::fr70_14()
        })
    }

    /// The report's FR70-14 at 24 psi, in report units (lb, in, psi), with
    /// [`TireParams::fr70_14`] as its reference (`Fz0 = 1000 lb`):
    ///
    /// * `R = 12.9 in` (14 in rim, 70 % aspect ratio of a ~8.4 in section) and
    ///   `kz0 = 1000 lb / 0.557 in`, the deflection whose chord is the report's 7.5 in at
    ///   1000 lb (Figure 23); `e_z = 0.85` (the structure of a radial passenger tyre
    ///   carries about 15 % of its vertical stiffness);
    /// * `s_x = s_y = 0.7`: the traction stiffnesses grow as `Fz^0.3` about the
    ///   reference, within the report's "nearly independent of tire load" over
    ///   700-1600 lb (Figures 27-28: ±12 %) and well below pure brush theory (`~Fz`);
    /// * `m0 = ms = 0.2`: friction falls as `q^-0.2`, i.e. about as `Fz^-0.1`, about the
    ///   reference (the load sensitivity typical of passenger tyres; the report's
    ///   friction law has no load term);
    /// * `e_K = 0.5` (the carcass rates, measured at 24 psi only, half membrane);
    /// * no ply steer, conicity or rolling resistance (the report's symmetric model
    ///   tyre); the thin-disc camber thrust (`k_g = 1`).
    ///
    /// These are estimates where the report's data were lost or never taken; the
    /// reasoning is in `docs/derivations/10-operating-range.md`.
    #[must_use]
    pub const fn fr70_14() -> Self {
        RangeLaws {
            reference_load: 1000.0,
            nominal_pressure: 24.0,
            radius: FR70_14_RADIUS,
            vertical_stiffness: 1000.0 / FR70_14_DEFLECTION,
            vertical_inflation_share: 0.85,
            braking_compliance_share: 0.7,
            cornering_compliance_share: 0.7,
            static_friction_saturation: 0.2,
            sliding_friction_saturation: 0.2,
            carcass_inflation_share: 0.5,
            ply_steer: 0.0,
            conicity: 0.0,
            camber_thrust_factor: 1.0,
            friction_pressure_slope: 0.0,
            rolling_resistance: 0.0,
        }
    }

    /// [`fr70_14`](Self::fr70_14) in SI units (N, m, Pa), for [`TireParams::fr70_14_si`].
    #[must_use]
    pub fn fr70_14_si() -> Self {
        let r = Self::fr70_14();
        RangeLaws {
            reference_load: r.reference_load * LBF_IN_N,
            nominal_pressure: r.nominal_pressure * PSI_IN_PA,
            radius: r.radius * INCH_IN_M,
            vertical_stiffness: r.vertical_stiffness * LBF_IN_N / INCH_IN_M,
            ..r
        }
    }

    /// The tyre at `(fz, pressure)`; `base` is the tyre at the reference condition.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if a value leaves the parameter range (only for base
    /// values within a few decades of `1e-100` or `1e100`).
    pub fn tire_at(&self, base: &TireParams, fz: f64, pressure: f64) -> Result<TireParams, Error> {
        TireParams::new(self.tire_data(base.data(), fz, pressure))
    }
}

/// One operating point seen through the laws: the tyre at its load and pressure, the
/// point the models evaluate there, and the conicity and rolling-resistance forces to
/// add to their result ([`RangeLaws::point`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangedPoint {
    /// The tyre at the point's load and pressure ([`RangeLaws::tire_at`]).
    pub tire: TireParams,
    /// The model-frame point: the ply steer added to the slip angle, the camber turned
    /// into its equivalent slip angle ([`camber_equivalent_slip_angle`]), camber 0.
    pub op: OperatingPoint,
    /// `c` [-]: the conicity of the laws, `Fy += c Fz xi_a/L` ([`finish`](Self::finish)).
    pub conicity: f64,
    /// `f_r` [-]: the rolling resistance of the laws, `Fx -= f_r Fz`
    /// ([`finish`](Self::finish)).
    pub rolling_resistance: f64,
}

impl RangedPoint {
    /// A model's traction at [`op`](Self::op) with the conicity and rolling-resistance
    /// forces added (neither changes the aligning moment, the adhesion limit or the
    /// mode).
    #[must_use]
    pub fn finish(&self, traction: Traction) -> Traction {
        with_offset_forces(traction, self.op.fz, self.conicity, self.rolling_resistance)
    }
}

/// `traction` (a model's, at load `fz`) with the conicity force `Fy += conicity Fz xi_a/L`
/// and the rolling resistance `Fx -= rolling_resistance Fz` added, in the model's frame.
#[inline(always)]
pub(crate) fn with_offset_forces(
    mut traction: Traction,
    fz: f64,
    conicity: f64,
    rolling_resistance: f64,
) -> Traction {
    if conicity != 0.0 {
        traction.fy += conicity * fz * traction.adhesion_limit;
    }
    if rolling_resistance != 0.0 {
        traction.fx -= rolling_resistance * fz;
    }
    traction
}

/// The slip angle \[rad\] with which a model at zero camber gives the camber thrust of
/// the brush at camber `gamma` \[rad\] (`docs/derivations/11-camber.md`, 11.5):
///
/// `tan(alpha_eq) = tan(alpha) - (1 - sx) sin(gamma) c`,  `c = k_g L / (6 R)`,
///
/// the lateral rolling slip `sy' = sy / (1 - sx)` lowered by a third of the camber
/// parabola's slope at the entry, `g L / 3` with `g = k_g sin(gamma) / (2 R)`;
/// `camber_slip` is `c` ([`RangeLaws::camber_slip`]). In complete adhesion the equivalent
/// slip gives the brush's camber thrust exactly (the adhesion field's `Fy` depends on the
/// displacement's mean only); the parabola's moment, which is zero at `sx = 0`, and its
/// effect on where the adhesion region ends are not carried.
#[must_use]
pub fn camber_equivalent_slip_angle(alpha: f64, sx: f64, gamma: f64, camber_slip: f64) -> f64 {
    libm::atan(libm::tan(alpha) - (1.0 - sx) * libm::sin(gamma) * camber_slip)
}

/// The partial derivatives of [`camber_equivalent_slip_angle`] `(alpha, sx, gamma, c)`
/// at a point whose equivalent slip angle is `alpha_eq`: with `w = 1 / (1 + tan^2
/// alpha_eq)`, `d/dalpha = (1 + tan^2 alpha) w`, `d/dsx = sin(gamma) c w`,
/// `d/dgamma = -(1 - sx) cos(gamma) c w`, `d/dc = -(1 - sx) sin(gamma) w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquivalentSlipSlopes {
    /// `d alpha_eq / d alpha` [-].
    pub alpha: f64,
    /// `d alpha_eq / d sx` \[rad\].
    pub sx: f64,
    /// `d alpha_eq / d gamma` [-].
    pub gamma: f64,
    /// `d alpha_eq / d c` \[rad\].
    pub camber_slip: f64,
}

impl EquivalentSlipSlopes {
    /// The slopes at `(alpha, sx, gamma, camber_slip)`, `alpha_eq` the equivalent slip
    /// angle there.
    #[must_use]
    pub fn at(alpha: f64, sx: f64, gamma: f64, camber_slip: f64, alpha_eq: f64) -> Self {
        let (t0, te) = (libm::tan(alpha), libm::tan(alpha_eq));
        let w = 1.0 / (1.0 + te * te);
        let (sg, cg) = libm::sincos(gamma);
        Self {
            alpha: (1.0 + t0 * t0) * w,
            sx: sg * camber_slip * w,
            gamma: -(1.0 - sx) * cg * camber_slip * w,
            camber_slip: -(1.0 - sx) * sg * w,
        }
    }
}

impl RangeLaws<f64> {
    /// `c = k_g L / (6 R)` [-]: the equivalent lateral slip per unit `sin(gamma)` of a
    /// tyre whose contact length is `contact_length` (in the unit of the radius)
    /// ([`camber_equivalent_slip_angle`]).
    #[must_use]
    pub fn camber_slip(&self, contact_length: f64) -> f64 {
        self.camber_thrust_factor * contact_length / (6.0 * self.radius)
    }
}

impl RangeLaws<f64> {
    /// `op` through the laws: the tyre at `(op.fz, op.pressure)` (nominal pressure when
    /// `None`), the slip angle with the ply steer and the camber's equivalent slip
    /// ([`camber_equivalent_slip_angle`], with the contact length at the point), the
    /// conicity and the rolling resistance. `base` is the tyre at the reference
    /// condition. A model evaluates [`RangedPoint::op`] with [`RangedPoint::tire`] and
    /// [`RangedPoint::finish`] adds the conicity and rolling-resistance forces; at zero camber, the reference load and the nominal pressure, with no
    /// offsets, that is the model's own result bit for bit.
    ///
    /// # Errors
    /// [`Error::OutOfDomain`] naming `model` for a camber or pressure outside the domain
    /// ([`OperatingPoint::check_camber_and_pressure`]); [`Error::InvalidParameter`] as
    /// [`OperatingRange::tire_at_pressure`]. The other inputs are checked by the model.
    pub fn point(
        &self,
        base: &TireParams,
        op: &OperatingPoint,
        model: &'static str,
    ) -> Result<RangedPoint, Error> {
        let gamma = op.camber;
        op.check_camber_and_pressure(model)?;
        let tire = OperatingRange::Laws(*self).tire_at_pressure(base, op.fz, op.pressure)?;
        let mut alpha = op.alpha + self.ply_steer;
        if gamma != 0.0 {
            let c = self.camber_slip(tire.contact_length());
            alpha = camber_equivalent_slip_angle(alpha, op.sx, gamma, c);
        }
        Ok(RangedPoint {
            tire,
            op: OperatingPoint {
                alpha,
                camber: 0.0,
                ..*op
            },
            conicity: self.conicity,
            rolling_resistance: self.rolling_resistance,
        })
    }
}

#[cfg(test)]
impl RangeLaws {
    /// The SI FR70-14 laws with every offset, a camber factor and a pressure slope (the
    /// tests of what the laws reach).
    pub(crate) fn fr70_14_si_with_every_term() -> Self {
        let mut laws = RangeLaws::fr70_14_si();
        laws.ply_steer = 0.003;
        laws.camber_thrust_factor = 1.7;
        laws.friction_pressure_slope = 0.2;
        laws.conicity = 0.01;
        laws.rolling_resistance = 0.012;
        laws
    }
}

/// `"within min..max"` for a parameter's range.
const fn range_text(p: &LawParameter) -> &'static str {
    if p.min == 0.0 && p.max == 10.0 {
        "finite, within 0..10"
    } else if p.min == 0.0 {
        "finite, within 0..1"
    } else if p.min == -1.0 {
        "finite, within -1..1"
    } else if p.min < 0.0 {
        "finite, within -0.1..0.1"
    } else {
        "finite and positive (within 1e-100..1e100)"
    }
}

impl<T: Scalar> RangeLaws<T> {
    /// `kz / kz0` at the pressure ratio `P = p/p0`: `1 - e_z + e_z P`.
    #[inline]
    fn pressure_factor(share: T, ratio: T) -> T {
        T::cst(1.0) - share + share * ratio
    }

    /// The contact-length ratio `r = L / L0` at `(fz, p)`: the chord of a circle of
    /// radius `R` deflected by `d = Fz/kz` over that at the reference deflection, `d`
    /// limited to `[1e-6 d0, R]` (a chord beyond the diameter is no tyre).
    #[inline]
    pub fn contact_length_ratio(&self, fz: T, pressure: T) -> T {
        let r = self.radius;
        let kz = self.vertical_stiffness
            * Self::pressure_factor(
                self.vertical_inflation_share,
                pressure / self.nominal_pressure,
            );
        let d0 = self.reference_load / self.vertical_stiffness;
        let d = fz / kz;
        let lo = d0 * 1e-6;
        let d = T::select(d.is_lt(lo), lo, d);
        let d = T::select(d.is_gt(r), r, d);
        let chord2 = |d: T| d * (r * 2.0 - d);
        (chord2(d) / chord2(d0)).sqrt()
    }

    /// The tyre data at `(fz, pressure)`; `base` holds the values at the reference
    /// condition `(Fz0, p0)`. At `(Fz0, p0)` the result equals `base` up to rounding
    /// (the laws are ratios that are 1 there); [`OperatingRange::tire_at`] returns `base`
    /// itself there. `fz > 0` (limited to `[MIN_LOAD_RATIO, MAX_LOAD_RATIO] Fz0`),
    /// `pressure > 0`.
    pub fn tire_data(&self, base: &TireData<T>, fz: T, pressure: T) -> TireData<T> {
        let one = T::cst(1.0);
        let (lo, hi) = (
            self.reference_load * MIN_LOAD_RATIO,
            self.reference_load * MAX_LOAD_RATIO,
        );
        let fz = T::select(fz.is_lt(lo), lo, fz);
        let fz = T::select(fz.is_gt(hi), hi, fz);
        let ratio = pressure / self.nominal_pressure;
        let r = self.contact_length_ratio(fz, pressure);
        let r2 = r * r;
        let carcass = Self::pressure_factor(self.carcass_inflation_share, ratio);
        // 1/C = (1 - s)/(C0 r^2) + s/(C0 K): the tread (~L^2) in series with the rest,
        // which the inflation stiffens as it does the carcass rates.
        let stiffness = |c0: T, s: T| c0 * r2 * carcass / ((one - s) * carcass + s * r2);
        let q = fz / self.reference_load / r;
        let slope = (one + self.friction_pressure_slope * (ratio - one)).max(T::cst(0.1));
        let friction = |mu: T, m: T| mu * slope / (one - m + m * q);
        TireData {
            contact_length: base.contact_length * r,
            carcass_stiffness_x: base.carcass_stiffness_x * carcass,
            carcass_stiffness_y: base.carcass_stiffness_y * carcass,
            braking_stiffness: stiffness(base.braking_stiffness, self.braking_compliance_share),
            cornering_stiffness: stiffness(
                base.cornering_stiffness,
                self.cornering_compliance_share,
            ),
            static_friction: friction(base.static_friction, self.static_friction_saturation),
            speed_sensitivity: base.speed_sensitivity,
            sliding_friction_x: friction(base.sliding_friction_x, self.sliding_friction_saturation),
            sliding_friction_y: friction(base.sliding_friction_y, self.sliding_friction_saturation),
        }
    }
}

/// Power-law scaling about a reference load: `X(Fz) = X0 (Fz / Fz0)^n` for the contact
/// length and the two traction stiffnesses, `X0` the base tire's value.
///
/// The load ratio is limited to `[MIN_RATIO, MAX_RATIO]` (`1e-3..1e3`): beyond that a power
/// law says nothing about a tyre, and `Fz -> 0` would make `L` vanish.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadScaling {
    reference_load: f64,
    contact_length_exponent: f64,
    braking_stiffness_exponent: f64,
    cornering_stiffness_exponent: f64,
}

impl LoadScaling {
    /// Smallest load ratio `Fz / Fz0` the law is applied at.
    pub const MIN_RATIO: f64 = 1e-3;
    /// Largest load ratio `Fz / Fz0` the law is applied at.
    pub const MAX_RATIO: f64 = 1e3;

    /// A power law about `reference_load` \[force\] with exponents for `L`, `Cs`, `Calpha`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `reference_load` is finite and positive and each
    /// exponent finite with `|n| <= 4` (which keeps every scaled value within range).
    pub fn new(
        reference_load: f64,
        contact_length_exponent: f64,
        braking_stiffness_exponent: f64,
        cornering_stiffness_exponent: f64,
    ) -> Result<Self, Error> {
        if !(reference_load.is_finite() && (TINY..=MAX_MAGNITUDE).contains(&reference_load)) {
            return Err(Error::InvalidParameter {
                field: "reference_load",
                value: reference_load,
                requirement: "finite and positive (within 1e-100..1e100)",
            });
        }
        for (field, value) in [
            ("contact_length_exponent", contact_length_exponent),
            ("braking_stiffness_exponent", braking_stiffness_exponent),
            ("cornering_stiffness_exponent", cornering_stiffness_exponent),
        ] {
            if !(value.is_finite() && value.abs() <= 4.0) {
                return Err(Error::InvalidParameter {
                    field,
                    value,
                    requirement: "finite, within -4..4",
                });
            }
        }
        Ok(Self {
            reference_load,
            contact_length_exponent,
            braking_stiffness_exponent,
            cornering_stiffness_exponent,
        })
    }

    /// `Fz0` \[force\].
    #[must_use]
    pub const fn reference_load(&self) -> f64 {
        self.reference_load
    }

    /// `(L, Cs, Calpha)` at `fz` for base values `(l0, cs0, ca0)` at `Fz0`.
    #[must_use]
    pub fn scale(&self, fz: f64, base: (f64, f64, f64)) -> (f64, f64, f64) {
        let ratio = (fz / self.reference_load).clamp(Self::MIN_RATIO, Self::MAX_RATIO);
        let f = |x: f64, n: f64| {
            if n == 0.0 {
                x
            } else {
                x * libm::pow(ratio, n)
            }
        };
        (
            f(base.0, self.contact_length_exponent),
            f(base.1, self.braking_stiffness_exponent),
            f(base.2, self.cornering_stiffness_exponent),
        )
    }
}

/// One row of a [`LoadTable`]: `L`, `Cs`, `Calpha` measured at `fz`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadPoint {
    /// `Fz` \[force\].
    pub fz: f64,
    /// `L` \[length\] at `fz`.
    pub contact_length: f64,
    /// `Cs` [force/unit slip] at `fz`.
    pub braking_stiffness: f64,
    /// `Calpha` [force/rad] at `fz`.
    pub cornering_stiffness: f64,
}

/// Measured `L`, `Cs`, `Calpha` against `Fz`, linearly interpolated, constant beyond the
/// first and last load. Fixed capacity (no allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadTable {
    points: [LoadPoint; LoadTable::CAPACITY],
    len: usize,
}

impl LoadTable {
    /// Largest number of rows.
    pub const CAPACITY: usize = 16;

    /// A table from rows with strictly increasing, positive loads and positive, finite
    /// values (within `1e-100..1e100`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first bad field (`"load_table"` for a wrong
    /// number of rows or loads out of order).
    pub fn new(rows: &[LoadPoint]) -> Result<Self, Error> {
        if rows.is_empty() || rows.len() > Self::CAPACITY {
            return Err(Error::InvalidParameter {
                field: "load_table",
                value: rows.len() as f64,
                requirement: "1 to 16 rows",
            });
        }
        let ok = |x: f64| x.is_finite() && (TINY..=MAX_MAGNITUDE).contains(&x);
        let mut points = [LoadPoint::default(); Self::CAPACITY];
        for (i, p) in rows.iter().enumerate() {
            for (field, value) in [
                ("fz", p.fz),
                ("contact_length", p.contact_length),
                ("braking_stiffness", p.braking_stiffness),
                ("cornering_stiffness", p.cornering_stiffness),
            ] {
                if !ok(value) {
                    return Err(Error::InvalidParameter {
                        field,
                        value,
                        requirement: "finite and positive (within 1e-100..1e100)",
                    });
                }
            }
            if i > 0 && p.fz <= rows[i - 1].fz {
                return Err(Error::InvalidParameter {
                    field: "load_table",
                    value: p.fz,
                    requirement: "loads strictly increasing",
                });
            }
            points[i] = *p;
        }
        Ok(Self {
            points,
            len: rows.len(),
        })
    }

    /// The rows.
    #[must_use]
    pub fn rows(&self) -> &[LoadPoint] {
        self.points.get(..self.len).unwrap_or(&[])
    }

    /// `(L, Cs, Calpha)` at `fz`: linear between rows, constant beyond the ends. Between
    /// two positive values the interpolant is positive, so the result is always valid.
    #[must_use]
    pub fn at(&self, fz: f64) -> (f64, f64, f64) {
        let rows = self.rows();
        let tuple = |p: &LoadPoint| (p.contact_length, p.braking_stiffness, p.cornering_stiffness);
        let (Some(first), Some(last)) = (rows.first(), rows.last()) else {
            return (1.0, 1.0, 1.0); // unreachable: `new` requires a row
        };
        if fz.is_nan() || fz <= first.fz {
            return tuple(first);
        }
        if fz >= last.fz {
            return tuple(last);
        }
        // First row with a load above fz (exists: fz < last.fz).
        let i = rows.partition_point(|p| p.fz <= fz);
        let (a, b) = (&rows[i - 1], &rows[i]);
        let t = (fz - a.fz) / (b.fz - a.fz);
        let lerp = |x: f64, y: f64| x + t * (y - x);
        (
            lerp(a.contact_length, b.contact_length),
            lerp(a.braking_stiffness, b.braking_stiffness),
            lerp(a.cornering_stiffness, b.cornering_stiffness),
        )
    }

    /// The report's FR70-14 (24 psi) in report units (lb, in) at the loads of Figures
    /// 25-26 (700, 900, 1000, 1100, 1600 lb): the values of [`RangeLaws::fr70_14`] at
    /// the nominal pressure, tabulated (the 1000 lb row is the reference tyre's
    /// `L = 7.5 in`, `Cs = 16000 lb`, `Calpha = 8000 lb/rad` exactly). The OCR lost
    /// Figure 24's data points; see `docs/derivations/10-operating-range.md`.
    #[must_use]
    pub fn fr70_14() -> Self {
        let laws = RangeLaws::fr70_14();
        let base = TireParams::fr70_14();
        let row = |fz: f64| {
            let t = laws.tire_data(base.data(), fz, laws.nominal_pressure);
            LoadPoint {
                fz,
                contact_length: t.contact_length,
                braking_stiffness: t.braking_stiffness,
                cornering_stiffness: t.cornering_stiffness,
            }
        };
        let mut points = [LoadPoint::default(); Self::CAPACITY];
        for (i, fz) in [700.0, 900.0, 1000.0, 1100.0, 1600.0]
            .into_iter()
            .enumerate()
        {
            points[i] = row(fz);
        }
        points[2] = LoadPoint {
            fz: 1000.0,
            contact_length: base.contact_length(),
            braking_stiffness: base.braking_stiffness(),
            cornering_stiffness: base.cornering_stiffness(),
        };
        Self { points, len: 5 }
    }

    /// [`fr70_14`](Self::fr70_14) in SI units (N, m), for [`TireParams::fr70_14_si`].
    #[must_use]
    pub fn fr70_14_si() -> Self {
        let mut t = Self::fr70_14();
        for p in t.points.iter_mut().take(t.len) {
            p.fz *= LBF_IN_N;
            p.contact_length *= INCH_IN_M;
            p.braking_stiffness *= LBF_IN_N;
            p.cornering_stiffness *= LBF_IN_N;
        }
        t
    }
}

/// FR70-14 outer radius \[in\] (14 in rim, 70 % aspect ratio of a ~8.4 in section).
const FR70_14_RADIUS: f64 = 12.9;

/// FR70-14 deflection at 1000 lb \[in\]: the one whose chord on a circle of
/// [`FR70_14_RADIUS`] is the report's 7.5 in, `R - sqrt(R^2 - 3.75^2)` (0.557 in).
const FR70_14_DEFLECTION: f64 = 0.557_087_053_697_575_4;

/// The tyre over its operating range: how its parameters depend on the load and the
/// inflation pressure. Off by default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
// The table is stored inline (no allocation in the core): 16 rows of 4 values.
#[allow(clippy::large_enum_variant)]
pub enum OperatingRange {
    /// The tire as given, at every load and pressure (the report's models).
    #[default]
    Off,
    /// The physical laws of [`RangeLaws`] (load and pressure; ply steer and conicity).
    Laws(RangeLaws),
    /// [`LoadScaling`] of the tire's `L`, `Cs`, `Calpha` (its values are those at the
    /// reference load); no pressure dependence.
    Scaling(LoadScaling),
    /// `L`, `Cs`, `Calpha` from a [`LoadTable`], the rest of the tire kept; no pressure
    /// dependence.
    Table(LoadTable),
}

impl OperatingRange {
    /// Whether this is [`OperatingRange::Off`].
    #[must_use]
    pub const fn is_off(&self) -> bool {
        matches!(self, OperatingRange::Off)
    }

    /// The nominal pressure of the laws; `None` for the forms without pressure.
    #[must_use]
    pub const fn nominal_pressure(&self) -> Option<f64> {
        match self {
            OperatingRange::Laws(l) => Some(l.nominal_pressure),
            _ => None,
        }
    }

    /// `(ply steer [rad], conicity [-], rolling resistance [-])`: the offsets of the laws
    /// (zero for the others).
    #[must_use]
    pub const fn offsets(&self) -> (f64, f64, f64) {
        match self {
            OperatingRange::Laws(l) => (l.ply_steer, l.conicity, l.rolling_resistance),
            _ => (0.0, 0.0, 0.0),
        }
    }

    /// The camber's equivalent lateral slip per unit `sin(gamma)` for `tire` (the tyre at
    /// the point, [`RangeLaws::camber_slip`]); 0 for the forms without laws, whose
    /// models then receive the camber itself (and refuse a non-zero one).
    #[must_use]
    pub fn camber_slip(&self, tire: &TireParams) -> f64 {
        match self {
            OperatingRange::Laws(l) => l.camber_slip(tire.contact_length()),
            _ => 0.0,
        }
    }

    /// `base` at the load `fz` \[force\] and the nominal pressure (see
    /// [`tire_at_pressure`](Self::tire_at_pressure)).
    ///
    /// # Errors
    /// As [`tire_at_pressure`](Self::tire_at_pressure).
    pub fn tire_at(&self, base: &TireParams, fz: f64) -> Result<TireParams, Error> {
        self.tire_at_pressure(base, fz, None)
    }

    /// `base` at the load `fz` \[force\] and the inflation pressure `pressure`
    /// \[pressure\] (`None`: the nominal one): `base` itself when off, when `fz` is not
    /// positive (a wheel off the ground evaluates nothing) and, bit for bit, at the
    /// reference condition of the laws.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if a scaled value leaves the parameter range (only for
    /// extreme base values near `1e-100` or `1e100`), or `"pressure"` if the pressure is
    /// not finite and positive; the tire is validated by [`TireParams::new`], so no
    /// invalid tire is ever produced.
    pub fn tire_at_pressure(
        &self,
        base: &TireParams,
        fz: f64,
        pressure: Option<f64>,
    ) -> Result<TireParams, Error> {
        let (l, cs, ca) = match self {
            OperatingRange::Off => return Ok(*base),
            _ if fz.is_nan() || fz <= 0.0 => return Ok(*base),
            OperatingRange::Laws(laws) => {
                let p = pressure.unwrap_or(laws.nominal_pressure);
                if !(p.is_finite() && (TINY..=MAX_MAGNITUDE).contains(&p)) {
                    return Err(Error::InvalidParameter {
                        field: "pressure",
                        value: p,
                        requirement: "finite and positive (within 1e-100..1e100)",
                    });
                }
                if fz == laws.reference_load && p == laws.nominal_pressure {
                    return Ok(*base);
                }
                return laws.tire_at(base, fz, p);
            }
            OperatingRange::Scaling(s) => s.scale(
                fz,
                (
                    base.contact_length(),
                    base.braking_stiffness(),
                    base.cornering_stiffness(),
                ),
            ),
            OperatingRange::Table(t) => t.at(fz),
        };
        TireParams::new(TireData {
            contact_length: l,
            braking_stiffness: cs,
            cornering_stiffness: ca,
            ..*base.data()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    #[test]
    fn off_and_reference_condition_give_the_tire_bit_for_bit() {
        let tire = TireParams::fr70_14();
        for fz in [0.0, 1.0, 1000.0, 8000.0] {
            assert_eq!(OperatingRange::Off.tire_at(&tire, fz).unwrap(), tire);
        }
        let law = LoadScaling::new(1000.0, 0.5, 1.0, 0.8).unwrap();
        let at_ref = OperatingRange::Scaling(law).tire_at(&tire, 1000.0).unwrap();
        assert_eq!(at_ref, tire);
        let table = OperatingRange::Table(LoadTable::fr70_14());
        assert_eq!(table.tire_at(&tire, 1000.0).unwrap(), tire);
        let laws = OperatingRange::Laws(RangeLaws::fr70_14());
        assert_eq!(laws.tire_at(&tire, 1000.0).unwrap(), tire);
        assert_eq!(
            laws.tire_at_pressure(&tire, 1000.0, Some(24.0)).unwrap(),
            tire
        );
        // The laws themselves are ratios equal to 1 there (to rounding).
        let t = RangeLaws::fr70_14().tire_data(tire.data(), 1000.0, 24.0);
        for p in crate::types::params::Param::ALL {
            assert!(rel(p.get(&t), p.get(tire.data())) < 1e-14, "{p}");
        }
    }

    #[test]
    fn the_fr70_14_contact_length_is_the_chord_of_the_deflected_circle() {
        // Independent: the chord of a circle of radius R cut at depth d = Fz/kz.
        let r = 12.9_f64;
        let d1000 = r - (r * r - 3.75 * 3.75).sqrt();
        assert!((d1000 - FR70_14_DEFLECTION).abs() < 1e-15);
        let laws = RangeLaws::fr70_14();
        let base = TireParams::fr70_14();
        for fz in [700.0, 900.0, 1100.0, 1600.0] {
            let d = d1000 * fz / 1000.0;
            let chord = 2.0 * (2.0 * r * d - d * d).sqrt();
            let t = laws.tire_at(&base, fz, 24.0).unwrap();
            assert!(rel(t.contact_length(), chord) < 1e-12, "{fz}");
        }
        // The worked example of the derivation (values computed there independently).
        let t = laws.tire_at(&base, 1600.0, 24.0).unwrap();
        assert!((t.cornering_stiffness() - 8989.0).abs() < 0.5);
        assert!((t.braking_stiffness() - 17_980.0).abs() < 5.0);
        assert!((t.static_friction() - 0.9482).abs() < 5e-5);
        let t = laws.tire_at(&base, 700.0, 28.0).unwrap();
        assert!((t.contact_length() - 5.898).abs() < 5e-4);
        assert!((t.cornering_stiffness() - 7071.5).abs() < 0.5);
        assert!((t.carcass_stiffness_x() - 1083.3).abs() < 0.05);
        // The table is the laws tabulated.
        let rows = LoadTable::fr70_14();
        let rows = rows.rows();
        assert_eq!(rows.len(), 5);
        assert!((rows[0].contact_length - 6.30).abs() < 0.01);
        assert!((rows[4].contact_length - 9.42).abs() < 0.01);
        // Chord ~ Fz^0.49 over 700..1600 lb.
        let n = (rows[4].contact_length / rows[0].contact_length).ln() / (1600.0_f64 / 700.0).ln();
        assert!((0.45..0.55).contains(&n), "{n}");
        let si = LoadTable::fr70_14_si();
        assert!((si.at(1000.0 * LBF_IN_N).0 - 0.1905).abs() < 1e-12);
    }

    #[test]
    fn stiffness_and_friction_laws_against_their_limits() {
        let base = TireParams::fr70_14();
        let mut laws = RangeLaws::fr70_14();
        let fz = 1600.0;
        let r = laws.contact_length_ratio(fz, 24.0);
        // Pure brush (s = 0): C ~ L^2; all compliance outside the tread (s = 1): constant.
        laws.cornering_compliance_share = 0.0;
        laws.braking_compliance_share = 1.0;
        let t = laws.tire_data(base.data(), fz, 24.0);
        assert!(rel(t.cornering_stiffness, 8000.0 * r * r) < 1e-14);
        assert_eq!(t.braking_stiffness, 16_000.0);
        // Series springs: 1/C = 1/C_tread + 1/C_rest with C_tread = C0 r^2/(1-s), C_rest = C0/s.
        laws.cornering_compliance_share = 0.3;
        let t = laws.tire_data(base.data(), fz, 24.0);
        let series = 1.0 / ((1.0 - 0.3) / (8000.0 * r * r) + 0.3 / 8000.0);
        assert!(rel(t.cornering_stiffness, series) < 1e-14);
        // Friction: m = 1 keeps mu0 Fz / L (the limiting shear stress) constant.
        laws.static_friction_saturation = 1.0;
        let t = laws.tire_data(base.data(), fz, 24.0);
        let stress = |mu: f64, fz: f64, l: f64| mu * fz / l;
        assert!(
            rel(
                stress(t.static_friction, fz, t.contact_length),
                stress(1.0, 1000.0, 7.5)
            ) < 1e-14
        );
        // The slope of ln mu against ln q at the reference is -m (central difference).
        let laws = RangeLaws::fr70_14();
        let h = 1e-4;
        let lnq = |fz: f64| (fz / 1000.0 / laws.contact_length_ratio(fz, 24.0)).ln();
        let lnmu = |fz: f64| laws.tire_data(base.data(), fz, 24.0).static_friction.ln();
        let (a, b) = (1000.0 * (1.0 - h), 1000.0 * (1.0 + h));
        let slope = (lnmu(b) - lnmu(a)) / (lnq(b) - lnq(a));
        assert!((slope + 0.2).abs() < 1e-6, "{slope}");
    }

    #[test]
    fn pressure_shortens_the_contact_and_stiffens_the_carcass() {
        let base = TireParams::fr70_14();
        let laws = RangeLaws::fr70_14();
        let low = laws.tire_at(&base, 1000.0, 20.0).unwrap();
        let high = laws.tire_at(&base, 1000.0, 30.0).unwrap();
        assert!(high.contact_length() < 7.5 && low.contact_length() > 7.5);
        // Independent: kz = kz0 (1 - e + e p/p0), L = chord(Fz/kz).
        let kz = 1000.0 / FR70_14_DEFLECTION * (0.15 + 0.85 * 30.0 / 24.0);
        let d = 1000.0 / kz;
        let chord = 2.0 * (2.0 * 12.9 * d - d * d).sqrt();
        assert!(rel(high.contact_length(), chord) < 1e-12);
        assert!(
            rel(
                high.carcass_stiffness_y(),
                500.0 * (0.5 + 0.5 * 30.0 / 24.0)
            ) < 1e-14
        );
        // Mean contact pressure higher: friction lower. The stiffness: the tread part
        // (~L^2) softer, the rest (~K) stiffer; independently, 1/C = 0.3/(C0 r^2) + 0.7/(C0 k).
        assert!(high.static_friction() < 1.0);
        let (r2, k) = ((chord / 7.5).powi(2), 0.5 + 0.5 * 30.0 / 24.0);
        let c = 1.0 / (0.3 / (8000.0 * r2) + 0.7 / (8000.0 * k));
        assert!(rel(high.cornering_stiffness(), c) < 1e-12);
        assert!(high.cornering_stiffness() > 8000.0 && low.cornering_stiffness() < 8000.0);
        // A rigid carcass stays rigid.
        let rigid = laws
            .tire_at(&base.with_rigid_carcass(), 1200.0, 30.0)
            .unwrap();
        assert_eq!(rigid.carcass_stiffness_x(), f64::INFINITY);
    }

    #[test]
    fn bad_laws_and_pressures_are_rejected() {
        let good = RangeLaws::fr70_14();
        assert!(RangeLaws::new(good).is_ok());
        assert!(RangeLaws::new(RangeLaws::fr70_14_si()).is_ok());
        for i in 0..14 {
            let mut v = good.to_array();
            v[i] = f64::NAN;
            let err = RangeLaws::new(RangeLaws::from_array(v)).unwrap_err();
            assert!(
                matches!(err, Error::InvalidParameter { field, .. } if field == RangeLaws::PARAMETERS[i].name)
            );
        }
        let mut v = good;
        v.cornering_compliance_share = 1.5;
        assert!(RangeLaws::new(v).is_err());
        let mut v = good;
        v.vertical_stiffness = 1.0; // deflection 1000 in > R
        assert!(RangeLaws::new(v).is_err());
        let laws = OperatingRange::Laws(good);
        let tire = TireParams::fr70_14();
        for p in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(laws.tire_at_pressure(&tire, 900.0, Some(p)).is_err(), "{p}");
        }
        // Extreme loads stay valid tyres (deflection limited to [1e-6 d0, R]).
        for fz in [1e-300, 1e-3, 1e6, 1e300] {
            assert!(laws.tire_at(&tire, fz).is_ok(), "{fz}");
        }
        assert!(OperatingRange::Off.nominal_pressure().is_none());
        assert_eq!(laws.nominal_pressure(), Some(24.0));
        assert_eq!(laws.offsets(), (0.0, 0.0, 0.0));
        let names: std::collections::BTreeSet<_> =
            RangeLaws::PARAMETERS.iter().map(|p| p.name).collect();
        assert_eq!(names.len(), LAW_COUNT);
        assert!(RangeLaws::PARAMETERS.len() <= 15);
    }

    #[test]
    fn power_law_and_its_limits() {
        let tire = TireParams::fr70_14();
        let law = LoadScaling::new(1000.0, 0.5, 1.0, 0.0).unwrap();
        let t = OperatingRange::Scaling(law).tire_at(&tire, 4000.0).unwrap();
        assert!((t.contact_length() - 15.0).abs() < 1e-12);
        assert!((t.braking_stiffness() - 64_000.0).abs() < 1e-9);
        assert_eq!(t.cornering_stiffness(), 8_000.0);
        assert_eq!(t.carcass_stiffness_x(), tire.carcass_stiffness_x());
        let tiny = OperatingRange::Scaling(law).tire_at(&tire, 1e-300).unwrap();
        assert!((tiny.contact_length() - 7.5 * libm::sqrt(1e-3)).abs() < 1e-12);
        assert!(OperatingRange::Scaling(law).tire_at(&tire, 1e300).is_ok());
        assert!(LoadScaling::new(0.0, 0.5, 0.0, 0.0).is_err());
        assert!(LoadScaling::new(1.0, f64::NAN, 0.0, 0.0).is_err());
        assert!(LoadScaling::new(1.0, 0.0, 5.0, 0.0).is_err());
    }

    #[test]
    fn table_interpolates_and_holds_its_ends() {
        let t = LoadTable::fr70_14();
        let rows = t.rows();
        assert_eq!(t.at(1000.0).0, 7.5);
        assert_eq!(t.at(100.0), t.at(700.0));
        assert_eq!(t.at(1e9), t.at(1600.0));
        let mid = t.at(1050.0).0;
        assert!((mid - 0.5 * (7.5 + rows[3].contact_length)).abs() < 1e-12);
        assert!(rows
            .windows(2)
            .all(|w| w[1].contact_length > w[0].contact_length));
    }

    #[test]
    fn bad_tables_are_rejected() {
        let p = |fz| LoadPoint {
            fz,
            contact_length: 1.0,
            braking_stiffness: 1.0,
            cornering_stiffness: 1.0,
        };
        assert!(LoadTable::new(&[]).is_err());
        assert!(LoadTable::new(&[p(2.0), p(1.0)]).is_err());
        assert!(LoadTable::new(&[p(1.0), p(1.0)]).is_err());
        assert!(LoadTable::new(&[p(f64::NAN)]).is_err());
        let mut bad = p(1.0);
        bad.braking_stiffness = -1.0;
        assert!(LoadTable::new(&[bad]).is_err());
        assert!(LoadTable::new(&[p(1.0); 17]).is_err());
        assert!(LoadTable::new(&[p(1.0), p(2.0)]).is_ok());
    }

    /// The laws in dual numbers: every law parameter, `Fz` and `p` seeded; the exact
    /// derivatives of every tyre value equal central differences of the `f64` laws.
    #[cfg(feature = "derivatives")]
    #[test]
    fn exact_derivatives_through_the_laws_match_central_differences() {
        use crate::num::dual::Dual;
        use crate::types::params::Param;
        const N: usize = LAW_COUNT + 2;
        let mut laws = RangeLaws::fr70_14();
        laws.ply_steer = 0.01;
        laws.friction_pressure_slope = 0.2;
        let base = TireParams::fr70_14();
        let (fz, p) = (1300.0, 27.0);
        let seed = |x: f64, k: usize| Dual::<N>::seeded(x, Some(k));
        let arr = laws.to_array();
        let mut dual = [Dual::<N>::seeded(0.0, None); LAW_COUNT];
        for k in 0..LAW_COUNT {
            dual[k] = seed(arr[k], k);
        }
        let dl = RangeLaws::from_array(dual);
        let b = base.data();
        let cst = |x: f64| Dual::<N>::seeded(x, None);
        let db = TireData {
            contact_length: cst(b.contact_length),
            carcass_stiffness_x: cst(b.carcass_stiffness_x),
            carcass_stiffness_y: cst(b.carcass_stiffness_y),
            braking_stiffness: cst(b.braking_stiffness),
            cornering_stiffness: cst(b.cornering_stiffness),
            static_friction: cst(b.static_friction),
            speed_sensitivity: cst(b.speed_sensitivity),
            sliding_friction_x: cst(b.sliding_friction_x),
            sliding_friction_y: cst(b.sliding_friction_y),
        };
        let out = dl.tire_data(&db, seed(fz, LAW_COUNT), seed(p, LAW_COUNT + 1));
        let eval =
            |v: [f64; LAW_COUNT], fz: f64, p: f64| RangeLaws::from_array(v).tire_data(b, fz, p);
        for k in 0..N {
            let x = if k < LAW_COUNT {
                arr[k]
            } else if k == LAW_COUNT {
                fz
            } else {
                p
            };
            let h = 1e-6 * x.abs().max(1e-3);
            let at = |x: f64| {
                let mut v = arr;
                let (mut f, mut q) = (fz, p);
                match k {
                    k if k == LAW_COUNT => f = x,
                    k if k == LAW_COUNT + 1 => q = x,
                    _ => v[k] = x,
                }
                eval(v, f, q)
            };
            let (hi, lo) = (at(x + h), at(x - h));
            for param in Param::ALL {
                let fd = (param.get(&hi) - param.get(&lo)) / (2.0 * h);
                let exact = param.get(&out).d[k];
                let scale = param.get(b).abs() / x.abs().max(1e-3);
                assert!(
                    (fd - exact).abs() <= 1e-6 * scale + 1e-9,
                    "{k} {param}: {fd} {exact}"
                );
            }
        }
    }
}

#[cfg(test)]
mod point_tests {
    use super::*;

    /// The slopes of the equivalent slip angle equal central differences of it.
    #[test]
    fn equivalent_slip_slopes_are_central_differences() {
        for (alpha, sx, gamma, c) in [
            (0.05, 0.1, 0.04, 0.02),
            (-0.2, -0.3, -0.07, 0.05),
            (0.0, 0.0, 0.0, 0.01),
        ] {
            let f = |x: [f64; 4]| camber_equivalent_slip_angle(x[0], x[1], x[2], x[3]);
            let x = [alpha, sx, gamma, c];
            let s = EquivalentSlipSlopes::at(alpha, sx, gamma, c, f(x));
            for (k, exact) in [s.alpha, s.sx, s.gamma, s.camber_slip]
                .into_iter()
                .enumerate()
            {
                let h = 1e-6;
                let (mut hi, mut lo) = (x, x);
                hi[k] += h;
                lo[k] -= h;
                let fd = (f(hi) - f(lo)) / (2.0 * h);
                assert!((fd - exact).abs() < 1e-8, "{x:?} {k}: {exact} {fd}");
            }
        }
    }
    use crate::models::{AnyModel, ModelName};
    use crate::TractionModel;

    /// At the reference condition, zero camber and no offsets every model's result
    /// through the laws is its own result bit for bit.
    #[test]
    fn the_reference_point_is_the_model_itself() {
        let laws = RangeLaws::fr70_14();
        let base = TireParams::fr70_14();
        let op = OperatingPoint::new(0.1, 0.05, 1000.0, 30.0);
        for &name in ModelName::ALL {
            let model = AnyModel::new(name, base);
            let p = laws.point(&base, &op, name.as_str()).unwrap();
            assert_eq!(p.tire, base);
            assert_eq!(p.op, op);
            let direct = model.evaluate(&op).unwrap();
            assert_eq!(
                p.finish(name.build(p.tire).evaluate(&p.op).unwrap()),
                direct
            );
        }
    }

    /// A small camber alone gives every model the thin-disc camber thrust
    /// `Calpha L sin(gamma) / (6 R)` toward the lean (report `+y` for `gamma > 0`),
    /// scaled by `k_g`; ply steer and conicity add their offsets.
    #[test]
    fn camber_gives_the_brush_camber_thrust_in_every_model() {
        let mut laws = RangeLaws::fr70_14();
        let base = TireParams::fr70_14();
        let (l, r, ca) = (
            base.contact_length(),
            laws.radius,
            base.cornering_stiffness(),
        );
        for k in [1.0, 3.0] {
            laws.camber_thrust_factor = k;
            for gamma in [0.01f64, -0.01] {
                let want = k * ca * l * gamma.sin() / (6.0 * r);
                let op = OperatingPoint::new(0.0, 0.0, 1000.0, 30.0).with_camber(gamma);
                for &name in ModelName::ALL {
                    let p = laws.point(&base, &op, name.as_str()).unwrap();
                    assert_eq!(p.op.camber, 0.0);
                    let fy = p.finish(name.build(p.tire).evaluate(&p.op).unwrap()).fy;
                    assert!(
                        (fy - want).abs() < 0.01 * want.abs(),
                        "{name:?} {gamma}: {fy} {want}"
                    );
                }
            }
        }
        // The bare models still refuse camber; the laws refuse what the domain does.
        let op = OperatingPoint::new(0.0, 0.0, 1000.0, 30.0).with_camber(0.02);
        assert!(AnyModel::new(ModelName::ALL[0], base)
            .evaluate(&op)
            .is_err());
        for bad in [f64::NAN, 1.6] {
            assert!(laws.point(&base, &op.with_camber(bad), "m").is_err());
        }
        assert!(laws
            .point(&base, &op.with_pressure(Some(-1.0)), "m")
            .is_err());
        // Conicity: Fy += c Fz xi_a/L.
        laws.conicity = 0.01;
        let op = OperatingPoint::new(0.0, 0.0, 1000.0, 30.0);
        let p = laws.point(&base, &op, "m").unwrap();
        let t = ModelName::ALL[0].build(p.tire).evaluate(&p.op).unwrap();
        assert_eq!(p.finish(t).fy, t.fy + 0.01 * 1000.0 * t.adhesion_limit);
    }
}
