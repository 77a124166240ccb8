//! The cost of the core in a downstream crate (`cargo bench` in `benches/downstream`).
//!
//! For every model of `MODEL_NAMES`, through `AnyModel`:
//! - `<model>/evaluate`: one checked evaluation at a braking and cornering point (SI
//!   FR70-14, `Fz = 4000 N`, 10 m/s, `sx = 0.1`, 4 deg), the steady point of the wheel
//!   below;
//! - `<model>/step`: one `Wheel::step` at that motion, in steady state (transient state,
//!   low-speed treatment off at 10 m/s, one evaluation);
//! - `<model>/spin_step`: one `SpinWheel::step` (spin integrated with the exact slope, a
//!   brake holding nothing) at the same motion;
//! - `<model>/grid_evaluate`, `grid_inputs`, `grid_all`: 512 points spread over every
//!   traction mode (driving, braking and lock, `-10..10 deg`, `Fz = 1000 lb`,
//!   `V = 25 ft/s`, report tire), plain, with the input derivatives and with all
//!   derivatives.
//!
//! Ratios of medians: `step / evaluate`, `grid_inputs / grid_evaluate`,
//! `grid_all / grid_evaluate` (docs/performance.md).
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tiretrac_core::sim::spin::{SpinWheel, Torques};
use tiretrac_core::sim::transient::{LowSpeed, Relaxation};
use tiretrac_core::{
    AnyModel, OperatingPoint, TireParams, TractionModel, Wheel, WheelMotion, MODEL_NAMES,
};

const RADIUS: f64 = 0.3;
const FZ: f64 = 4000.0;
const DT: f64 = 1e-3;

/// 512 points: 32 longitudinal slips in `-0.5..=1` times 16 slip angles in `-10..10 deg`.
fn grid() -> Vec<OperatingPoint> {
    let mut ops = Vec::with_capacity(512);
    for i in 0..32 {
        let sx = -0.5 + 1.5 * f64::from(i) / 31.0;
        for j in 0..16 {
            let alpha = (-10.0 + 20.0 * f64::from(j) / 15.0_f64).to_radians();
            ops.push(OperatingPoint::new(sx, alpha, 1000.0, 25.0));
        }
    }
    ops
}

fn downstream(c: &mut Criterion) {
    let Ok(low_speed) = LowSpeed::new(0.5, 0.05) else {
        return;
    };
    let ops = grid();
    for name in MODEL_NAMES {
        let (Some(model), Some(report)) = (
            AnyModel::from_name(name, TireParams::fr70_14_si()),
            AnyModel::from_name(name, TireParams::fr70_14()),
        ) else {
            continue;
        };
        let alpha = 4f64.to_radians();
        let (vx, vy) = (10.0 * alpha.cos(), 10.0 * alpha.sin());
        let m = WheelMotion::new(vx, vy, vx * 0.9 / RADIUS, RADIUS);
        let Ok(point) = m.operating_point(FZ, 0.5) else {
            continue;
        };
        let mut g = c.benchmark_group(*name);
        g.bench_function("evaluate", |b| {
            b.iter(|| model.evaluate(black_box(&point.op)))
        });
        let mut w = Wheel::new(model, Relaxation::FromTire, low_speed);
        for _ in 0..10_000 {
            let _ = w.step(DT, &m, FZ);
        }
        g.bench_function("step", |b| b.iter(|| w.step(DT, black_box(&m), FZ)));
        let wheel = Wheel::new(model, Relaxation::FromTire, low_speed);
        let (Ok(mut spin), Ok(t)) = (
            SpinWheel::new(wheel, 1.2, RADIUS, m.omega),
            model.evaluate(&point.op),
        ) else {
            continue;
        };
        // The drive torque that holds this slip.
        let Ok(drive) = Torques::new(t.fx * RADIUS, 0.0) else {
            continue;
        };
        g.bench_function("spin_step", |b| {
            b.iter(|| {
                let s = spin.step(DT, black_box(vx), black_box(vy), FZ, drive);
                spin.set_omega(m.omega);
                s
            })
        });
        g.bench_function("grid_evaluate", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for op in black_box(&ops) {
                    if let Ok(t) = report.evaluate(op) {
                        s += t.fx + t.fy;
                    }
                }
                s
            })
        });
        g.bench_function("grid_inputs", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for op in black_box(&ops) {
                    if let Ok((t, d)) = report.evaluate_with_input_derivatives(op) {
                        s += t.fx + d.fx.sx + d.fy.alpha;
                    }
                }
                s
            })
        });
        g.bench_function("grid_all", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for op in black_box(&ops) {
                    if let Ok((t, d)) = report.evaluate_with_derivatives(op) {
                        s += t.fx + d.inputs.fx.sx + d.params.fy.to_array()[4];
                    }
                }
                s
            })
        });
        g.finish();
    }
}

criterion_group!(benches, downstream);
criterion_main!(benches);
