//! Runs one kind of call `N` times, for instruction counts under callgrind
//! (`benches/downstream/count.sh`): `count KIND MODEL N` with `KIND` one of `empty`
//! (set-up only), `evaluate`, `step`, `spin_step` (the single-point calls of the criterion
//! bench) and `grid_evaluate`, `grid_inputs`, `grid_all` (one point of the 512-point grid
//! per call, cycling).
use std::hint::black_box;
use std::process::ExitCode;
use tiretrac_core::sim::spin::{SpinWheel, Torques};
use tiretrac_core::sim::transient::{LowSpeed, Relaxation};
use tiretrac_core::{AnyModel, OperatingPoint, TireParams, TractionModel, Wheel, WheelMotion};

fn main() -> ExitCode {
    let a: Vec<String> = std::env::args().collect();
    if a.get(1).map(String::as_str) == Some("list") {
        println!("{}", tiretrac_core::MODEL_NAMES.join("\n"));
        return ExitCode::SUCCESS;
    }
    let (Some(kind), Some(name), Some(n)) = (
        a.get(1),
        a.get(2),
        a.get(3).and_then(|n| n.parse::<usize>().ok()),
    ) else {
        eprintln!("usage: count KIND MODEL N");
        return ExitCode::FAILURE;
    };
    let (Some(model), Some(report), Ok(low)) = (
        AnyModel::from_name(name, TireParams::fr70_14_si()),
        AnyModel::from_name(name, TireParams::fr70_14()),
        LowSpeed::new(0.5, 0.05),
    ) else {
        return ExitCode::FAILURE;
    };
    let mut grid = Vec::new();
    for i in 0..32 {
        let sx = -0.5 + 1.5 * f64::from(i) / 31.0;
        for j in 0..16 {
            let alpha = (-10.0 + 20.0 * f64::from(j) / 15.0_f64).to_radians();
            grid.push(OperatingPoint::new(sx, alpha, 1000.0, 25.0));
        }
    }
    let alpha = 4f64.to_radians();
    let (vx, vy) = (10.0 * alpha.cos(), 10.0 * alpha.sin());
    let m = WheelMotion::new(vx, vy, vx * 0.9 / 0.3, 0.3);
    let Ok(point) = m.operating_point(4000.0, 0.5) else {
        return ExitCode::FAILURE;
    };
    let mut w = Wheel::new(model, Relaxation::FromTire, low);
    for _ in 0..1000 {
        let _ = w.step(1e-3, &m, 4000.0);
    }
    let (Ok(mut spin), Ok(t)) = (
        SpinWheel::new(
            Wheel::new(model, Relaxation::FromTire, low),
            1.2,
            0.3,
            m.omega,
        ),
        model.evaluate(&point.op),
    ) else {
        return ExitCode::FAILURE;
    };
    let Ok(drive) = Torques::new(t.fx * 0.3, 0.0) else {
        return ExitCode::FAILURE;
    };
    let mut s = 0.0;
    for k in 0..n {
        let op = &grid[k % grid.len()];
        s += match kind.as_str() {
            "empty" => black_box(op.sx),
            "evaluate" => model.evaluate(black_box(&point.op)).map_or(0.0, |t| t.fx),
            "step" => w
                .step(1e-3, black_box(&m), 4000.0)
                .map_or(0.0, |t| t.traction.fx),
            "spin_step" => {
                let r = spin.step(1e-3, black_box(vx), vy, 4000.0, drive);
                spin.set_omega(m.omega);
                r.map_or(0.0, |t| t.step.traction.fx)
            }
            "grid_evaluate" => report.evaluate(black_box(op)).map_or(0.0, |t| t.fx),
            "grid_inputs" => report
                .evaluate_with_input_derivatives(black_box(op))
                .map_or(0.0, |(t, d)| t.fx + d.fx.sx),
            "grid_all" => report
                .evaluate_with_derivatives(black_box(op))
                .map_or(0.0, |(t, d)| t.fx + d.inputs.fx.sx),
            _ => return ExitCode::FAILURE,
        };
    }
    println!("{s}");
    ExitCode::SUCCESS
}
