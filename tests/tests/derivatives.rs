//! The exact derivatives (`tiretrac_core::derivatives`, dual numbers) against central
//! differences of the `f64` evaluation, for every model in `MODEL_NAMES`, on a grid over
//! all traction modes and at random points (proptest), away from mode boundaries.
//!
//! Central differences `(f(x + h) - f(x - h)) / 2h` with `h = 1e-5` times the input's or
//! parameter's scale have a truncation error `h^2 f'''/6` (about `1e-10` relative for
//! these smooth closed forms) and a rounding error of about `eps |f| / h` (about `1e-11`
//! of the output's scale per unit of the input's scale). The comparison tolerance is
//! `TOL = 1e-6` of `|exact| + output scale / input scale` (output scales `Fz` for forces
//! and `Fz L` for the moment): four orders of magnitude above the difference error, far
//! below any error of a wrong derivative (a missing term is of order one). A point is
//! used only if the traction mode is the same at `x - 2h`, `x` and `x + 2h` for the
//! input or parameter varied, i.e. it is not within `2h` of a mode boundary, where the
//! difference quotient is not a derivative. The largest normalised discrepancy
//! measured is printed (`cargo test -- --nocapture`) and recorded in
//! `docs/derivations/09-derivatives.md`.

use proptest::prelude::*;
use tiretrac_core::derivatives::{Input, Param};
use tiretrac_core::{
    AnyModel, OperatingPoint, TireData, TireParams, Traction, TractionModel, MODEL_NAMES,
};

/// Relative step of the central differences.
const H: f64 = 1e-5;
/// Tolerance on the normalised discrepancy (see the module documentation).
const TOL: f64 = 1e-6;

fn models(tire: TireParams) -> Vec<AnyModel> {
    MODEL_NAMES
        .iter()
        .map(|n| AnyModel::from_name(n, tire).expect("registered"))
        .collect()
}

/// A second tire with distinct `mu_x`, `mu_y`, `Cs/Calpha` and carcass rates, so that no
/// term cancels by the FR70-14's symmetries.
fn other_tire() -> TireParams {
    let mut d = *TireParams::fr70_14().data();
    d.sliding_friction_x = 0.8;
    d.sliding_friction_y = 0.95;
    d.braking_stiffness = 11_000.0;
    d.cornering_stiffness = 9_500.0;
    d.carcass_stiffness_x = 1300.0;
    d.carcass_stiffness_y = 420.0;
    d.speed_sensitivity = 0.006;
    TireParams::new(d).expect("valid")
}

fn outputs(t: &Traction) -> [Option<f64>; 3] {
    [Some(t.fx), Some(t.fy), t.mz]
}

fn with_input(op: &OperatingPoint, i: Input, x: f64) -> OperatingPoint {
    let mut o = *op;
    match i {
        Input::Sx => o.sx = x,
        Input::Alpha => o.alpha = x,
        Input::Fz => o.fz = x,
        _ => o.v = x,
    }
    o
}

fn input_value(op: &OperatingPoint, i: Input) -> f64 {
    match i {
        Input::Sx => op.sx,
        Input::Alpha => op.alpha,
        Input::Fz => op.fz,
        _ => op.v,
    }
}

fn with_param(tire: &TireParams, p: Param, x: f64) -> Option<TireParams> {
    let mut d: TireData = *tire.data();
    match p {
        Param::ContactLength => d.contact_length = x,
        Param::CarcassStiffnessX => d.carcass_stiffness_x = x,
        Param::CarcassStiffnessY => d.carcass_stiffness_y = x,
        Param::BrakingStiffness => d.braking_stiffness = x,
        Param::CorneringStiffness => d.cornering_stiffness = x,
        Param::StaticFriction => d.static_friction = x,
        Param::SpeedSensitivity => d.speed_sensitivity = x,
        Param::SlidingFrictionX => d.sliding_friction_x = x,
        _ => d.sliding_friction_y = x,
    }
    TireParams::new(d).ok()
}

/// Central difference of the three outputs along a one-dimensional family `f(x)`, or
/// `None` when the mode changes within `2h` (or the family leaves the domain).
fn central<F: Fn(f64) -> Option<Traction>>(f: F, x: f64, h: f64) -> Option<[Option<f64>; 3]> {
    let t0 = f(x)?;
    for k in [-2.0, -1.0, 1.0, 2.0] {
        if f(x + k * h)?.mode != t0.mode {
            return None;
        }
    }
    let (p, m) = (outputs(&f(x + h)?), outputs(&f(x - h)?));
    let mut d = [None; 3];
    for o in 0..3 {
        if let (Some(a), Some(b)) = (p[o], m[o]) {
            d[o] = Some((a - b) / (2.0 * h));
        }
    }
    Some(d)
}

/// Worst normalised discrepancy seen, and the number of comparisons made.
#[derive(Debug, Default, Clone)]
struct Worst {
    value: f64,
    count: usize,
    at: String,
}

impl Worst {
    fn check(&mut self, what: &str, exact: f64, cd: f64, scale: f64) {
        let e = (exact - cd).abs() / (exact.abs() + scale);
        assert!(
            e <= TOL,
            "{what}: exact {exact:e}, central difference {cd:e} (normalised {e:e})"
        );
        if e > self.value {
            self.value = e;
            self.at = what.to_string();
        }
        self.count += 1;
    }
}

/// Compare every derivative of `model` at `op`; returns `(inputs, params)` worst cases.
fn compare(model: &AnyModel, op: &OperatingPoint, worst: &mut [Worst; 2], zero_slip: bool) {
    let (t, d) = model.evaluate_with_derivatives(op).expect("derivatives");
    assert_eq!(t, model.evaluate(op).expect("evaluation"), "{op:?}");
    let tire = *model.tire();
    let l = tire.contact_length();
    let out_scale = [op.fz, op.fz, op.fz * l];
    let name = model.name();
    let exact_in = [Some(d.inputs.fx), Some(d.inputs.fy), d.inputs.mz];
    for i in Input::ALL {
        let x = input_value(op, i);
        let in_scale = match i {
            Input::Sx => 1.0,
            Input::Alpha => 1.0,
            Input::Fz => op.fz,
            _ => op.v.max(1.0),
        };
        let f = |x: f64| model.evaluate(&with_input(op, i, x)).ok();
        // At zero slip the mode changes at once with sx and alpha (complete adhesion
        // holds only there for parabolic pressure), but the forces are differentiable:
        // compare without the mode condition. The forces there are `-C s + c s |s|`
        // (the `|s|` from the slip modulus), so the difference has an `O(h)` error
        // `c h`: a step of `1e-9` keeps it below `1e-8` relative (the values are `O(h)`
        // themselves, so rounding stays relative to them).
        let cd = if zero_slip && matches!(i, Input::Sx | Input::Alpha) {
            let h = 1e-9;
            let (p, m) = (f(x + h).map(|t| outputs(&t)), f(x - h).map(|t| outputs(&t)));
            p.zip(m).map(|(p, m)| {
                let mut d = [None; 3];
                for o in 0..3 {
                    d[o] = p[o].zip(m[o]).map(|(a, b)| (a - b) / (2.0 * h));
                }
                d
            })
        } else {
            let h = H * in_scale;
            central(f, x, h)
        };
        let Some(cd) = cd else { continue };
        for o in 0..3 {
            if let (Some(g), Some(c)) = (exact_in[o], cd[o]) {
                worst[0].check(
                    &format!("{name} {op:?} d{}/d{}", ["fx", "fy", "mz"][o], i.name()),
                    g[i],
                    c,
                    out_scale[o] / in_scale,
                );
            }
        }
    }
    let exact_p = [Some(d.params.fx), Some(d.params.fy), d.params.mz];
    for p in Param::ALL {
        let x = p.get(tire.data());
        let h = H * x.abs().max(1e-3);
        let f = |x: f64| {
            let t = with_param(&tire, p, x)?;
            AnyModel::new(model.model_name(), t).evaluate(op).ok()
        };
        let Some(cd) = central(f, x, h) else { continue };
        for o in 0..3 {
            if let (Some(g), Some(c)) = (exact_p[o], cd[o]) {
                worst[1].check(
                    &format!("{name} {op:?} d{}/d{}", ["fx", "fy", "mz"][o], p.name()),
                    g[p],
                    c,
                    out_scale[o] / x.abs().max(1e-3),
                );
            }
        }
    }
}

#[test]
fn derivatives_match_central_differences_on_a_grid_over_the_modes() {
    let sxs = [-0.6, -0.2, -0.05, 0.0, 0.01, 0.04, 0.1, 0.3, 0.7, 0.95];
    let alphas_deg = [-12.0, -3.0, 0.0, 0.4, 1.5, 5.0, 10.0, 25.0];
    let loads = [400.0, 1000.0, 1900.0];
    let speeds = [3.0, 25.0, 80.0];
    for tire in [TireParams::fr70_14(), other_tire()] {
        for model in models(tire) {
            let mut worst = [Worst::default(), Worst::default()];
            let mut modes = std::collections::BTreeSet::new();
            for &sx in &sxs {
                for &deg in &alphas_deg {
                    for &fz in &loads {
                        for &v in &speeds {
                            let op = OperatingPoint::new(sx, f64::to_radians(deg), fz, v);
                            modes.insert(model.evaluate(&op).expect("evaluation").mode.code());
                            compare(&model, &op, &mut worst, sx == 0.0 && deg == 0.0);
                        }
                    }
                }
            }
            println!(
                "{:12} modes {modes:?}: inputs worst {:.1e} ({} compared; {}), parameters worst {:.1e} ({} compared; {})",
                model.name(),
                worst[0].value,
                worst[0].count,
                worst[0].at,
                worst[1].value,
                worst[1].count,
                worst[1].at,
            );
            assert!(
                modes.len() >= 2,
                "{}: the grid covers one mode only",
                model.name()
            );
            assert!(worst[0].count > 1000 && worst[1].count > 1000);
        }
    }
}

#[test]
fn derivatives_at_zero_slip_are_the_stiffnesses() {
    // Free rolling: dFx/dsx = -Cs, dFy/dalpha = -Calpha (eq. 38-39, all models).
    for tire in [TireParams::fr70_14(), other_tire()] {
        for model in models(tire) {
            let op = OperatingPoint::new(0.0, 0.0, 1000.0, 25.0);
            let (_, d) = model
                .evaluate_with_input_derivatives(&op)
                .expect("derivatives");
            let (cs, ca) = (tire.braking_stiffness(), tire.cornering_stiffness());
            assert!(
                (d.fx.sx + cs).abs() <= 1e-9 * cs,
                "{}: {:?}",
                model.name(),
                d
            );
            assert!(
                (d.fy.alpha + ca).abs() <= 1e-9 * ca,
                "{}: {:?}",
                model.name(),
                d
            );
            assert_eq!(
                (d.fx.alpha, d.fy.sx, d.fx.fz, d.fy.fz),
                (0.0, 0.0, 0.0, 0.0)
            );
        }
    }
}

#[test]
fn input_derivatives_equal_the_full_ones() {
    let op = OperatingPoint::new(0.12, 0.07, 900.0, 20.0);
    for model in models(other_tire()) {
        let (t1, a) = model.evaluate_with_input_derivatives(&op).expect("inputs");
        let (t2, b) = model.evaluate_with_derivatives(&op).expect("all");
        assert_eq!(t1, t2);
        assert_eq!(a, b.inputs);
    }
}

/// The derivatives with respect to a chosen list of parameters (`param_jacobian_of`, dual
/// numbers of `N` components) are the full parameter derivatives' entries bit for bit,
/// on a grid over the modes with zero slip, lock, driving and the wheel off the ground,
/// for lists of 1, 4, 5 and 9 parameters in other orders, a repeated one included.
#[test]
fn selected_parameter_derivatives_equal_the_full_ones_bit_for_bit() {
    use Param::*;
    fn check<const N: usize>(model: &AnyModel, op: &OperatingPoint, params: [Param; N]) {
        let full = model.derivatives(op).expect("all").params;
        let some = model.param_jacobian_of(op, params).expect("selected");
        for (j, p) in params.iter().enumerate() {
            assert_eq!(
                some.fx[j].to_bits(),
                full.fx[*p].to_bits(),
                "{} fx {p} {op:?}",
                model.name()
            );
            assert_eq!(
                some.fy[j].to_bits(),
                full.fy[*p].to_bits(),
                "{} fy {p} {op:?}",
                model.name()
            );
            let (a, b) = (
                some.mz.map(|m| m[j].to_bits()),
                full.mz.map(|m| m[*p].to_bits()),
            );
            assert_eq!(a, b, "{} mz {p} {op:?}", model.name());
        }
    }
    for tire in [TireParams::fr70_14(), other_tire()] {
        for model in models(tire) {
            for &sx in &[-0.6, -0.05, 0.0, 0.04, 0.3, 1.0] {
                for &deg in &[-12.0, 0.0, 1.5, 10.0] {
                    for &fz in &[0.0, 400.0, 1900.0] {
                        let op = OperatingPoint::new(sx, f64::to_radians(deg), fz, 25.0);
                        check(&model, &op, [StaticFriction]);
                        check(
                            &model,
                            &op,
                            [
                                CorneringStiffness,
                                ContactLength,
                                BrakingStiffness,
                                SpeedSensitivity,
                            ],
                        );
                        check(
                            &model,
                            &op,
                            [
                                SlidingFrictionY,
                                CarcassStiffnessX,
                                StaticFriction,
                                SlidingFrictionX,
                                SlidingFrictionX,
                            ],
                        );
                        check(&model, &op, Param::ALL);
                    }
                }
            }
            let outside = OperatingPoint::new(1.5, 0.0, 1000.0, 25.0);
            assert_eq!(
                model.param_jacobian_of(&outside, [StaticFriction]).err(),
                model.derivatives(&outside).err()
            );
        }
    }
}

#[test]
fn domain_is_checked_like_evaluate() {
    for model in models(TireParams::fr70_14()) {
        for op in [
            OperatingPoint::new(1.5, 0.0, 1000.0, 25.0),
            OperatingPoint::new(0.1, 2.0, 1000.0, 25.0),
            OperatingPoint::new(0.1, 0.0, -1.0, 25.0),
            OperatingPoint::new(f64::NAN, 0.0, 1000.0, 25.0),
        ] {
            let want = model.evaluate(&op).expect_err("outside the domain");
            assert_eq!(
                model.evaluate_with_derivatives(&op).expect_err("error"),
                want
            );
            assert_eq!(
                model
                    .evaluate_with_input_derivatives(&op)
                    .expect_err("error"),
                want
            );
        }
    }
}

#[test]
fn off_the_ground_only_the_load_derivative_is_not_zero() {
    for model in models(other_tire()) {
        let op = OperatingPoint::new(0.2, 0.1, 0.0, 25.0);
        let (t, d) = model.evaluate_with_derivatives(&op).expect("derivatives");
        assert_eq!(t.mode, tiretrac_core::TractionMode::NoContact);
        // Right-hand derivative: F(Fz = h) / h.
        let h = 1e-6;
        let above = model
            .evaluate(&OperatingPoint { fz: h, ..op })
            .expect("eval");
        assert!(
            (d.inputs.fx.fz - above.fx / h).abs() <= 1e-6,
            "{}",
            model.name()
        );
        assert!(
            (d.inputs.fy.fz - above.fy / h).abs() <= 1e-6,
            "{}",
            model.name()
        );
        assert_eq!((d.inputs.fx.sx, d.inputs.fy.alpha), (0.0, 0.0));
        assert!(d.params.fx.to_array().iter().all(|&x| x == 0.0));
    }
}

#[test]
fn at_lock_the_sx_derivative_is_the_left_hand_one() {
    // One-sided differences from the left, (F(1) - F(1 - h)) / h with h = 1e-7: error
    // about h F''/2, so a tolerance of 1e-5 of the scale.
    let h = 1e-7;
    for tire in [TireParams::fr70_14(), other_tire()] {
        for model in models(tire) {
            for deg in [0.0, 3.0, -9.0] {
                let op = OperatingPoint::new(1.0, f64::to_radians(deg), 1000.0, 25.0);
                let (t, d) = model.evaluate_with_derivatives(&op).expect("derivatives");
                let before = model
                    .evaluate(&OperatingPoint { sx: 1.0 - h, ..op })
                    .expect("eval");
                let scale = op.fz;
                for (exact, left) in [
                    (d.inputs.fx.sx, (t.fx - before.fx) / h),
                    (d.inputs.fy.sx, (t.fy - before.fy) / h),
                ] {
                    assert!(
                        (exact - left).abs() <= 1e-5 * (exact.abs() + scale),
                        "{} at {deg} deg: {exact} vs {left}",
                        model.name()
                    );
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Random operating points of every model and the FR70-14 with random friction and
    /// stiffnesses: the derivatives agree with central differences wherever the mode is
    /// locally constant.
    #[test]
    fn derivatives_match_central_differences_at_random_points(
        sx in -1.5f64..0.98,
        deg in -40.0f64..40.0,
        fz in 100.0f64..3000.0,
        v in 0.5f64..60.0,
        mu0 in 0.5f64..1.3,
        mux in 0.4f64..1.2,
        muy in 0.4f64..1.2,
        cs in 4000.0f64..30000.0,
        ca in 3000.0f64..20000.0,
    ) {
        let mut d = *TireParams::fr70_14().data();
        d.static_friction = mu0;
        d.sliding_friction_x = mux;
        d.sliding_friction_y = muy;
        d.braking_stiffness = cs;
        d.cornering_stiffness = ca;
        let tire = TireParams::new(d).expect("valid");
        let op = OperatingPoint::new(sx, deg.to_radians(), fz, v);
        for model in models(tire) {
            let mut worst = [Worst::default(), Worst::default()];
            compare(&model, &op, &mut worst, false);
        }
    }
}
