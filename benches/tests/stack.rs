//! Every kernel of the slice API runs within [`STACK_BUDGET`]: every model of the
//! registry (Goodyear with both pressures), every kernel this CPU runs, with and without
//! the moment, under both policies, on points of every kind (valid, off the ground,
//! outside the domain, beyond the floating-point range), on a thread whose stack is
//! exactly the budget. Meaningful in the unoptimised build `cargo test` makes, where the
//! frames are largest; a stack overflow aborts the test binary.

use tiretrac_benches::overflowing_tire;
use tiretrac_core::batch::{Column, Inputs, OnInvalid, Outputs, STACK_BUDGET};
use tiretrac_core::{
    batch::Isa, AnyModel, Goodyear, OperatingPoint, Pressure, TireParams, TractionModel,
    MODEL_NAMES,
};

/// Every model of the registry on `tire`, Goodyear also with uniform pressure.
fn models(tire: TireParams) -> Vec<AnyModel> {
    let mut v: Vec<AnyModel> = MODEL_NAMES
        .iter()
        .filter_map(|n| AnyModel::from_name(n, tire))
        .collect();
    v.push(AnyModel::Goodyear(Goodyear::with_pressure(
        tire,
        Pressure::Uniform,
    )));
    v
}

fn every_call() -> usize {
    let n = 200;
    let sx: Vec<f64> = (0..n).map(|i| -2.0 + 3.0 * i as f64 / n as f64).collect();
    let mut alpha: Vec<f64> = (0..n)
        .map(|i| 1.4 * ((i * 37) % n) as f64 / n as f64 - 0.7)
        .collect();
    let mut fz: Vec<f64> = (0..n).map(|i| 500.0 + 10.0 * i as f64).collect();
    (fz[3], fz[70], fz[140]) = (0.0, 0.0, 1e100);
    (alpha[5], alpha[99]) = (f64::NAN, 2.0);
    let inputs = Inputs {
        sx: Column::Slice(&sx),
        alpha: Column::Slice(&alpha),
        fz: Column::Slice(&fz),
        v: Column::Scalar(20.0),
    };
    let mut calls = 0;
    for tire in [TireParams::fr70_14(), overflowing_tire()] {
        for m in models(tire) {
            for isa in Isa::available() {
                for moment in [false, true] {
                    for policy in [OnInvalid::Fill, OnInvalid::Stop] {
                        let (mut fx, mut fy, mut mz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                        let (mut a, mut s, mut mode) = (vec![0.0; n], vec![0.0; n], vec![0; n]);
                        let mut out = Outputs {
                            fx: Some(&mut fx),
                            fy: Some(&mut fy),
                            mz: moment.then_some(&mut mz[..]),
                            adhesion_limit: Some(&mut a),
                            transition_limit: Some(&mut s),
                            mode: Some(&mut mode),
                            reason: None,
                        };
                        let r = m.evaluate_slices_with(&inputs, &mut out, policy, isa);
                        assert_eq!(r.is_ok(), policy == OnInvalid::Fill);
                        calls += 1;
                    }
                }
            }
            // Through the operating-range laws (one tyre per lane), camber and pressure.
            let laws = tiretrac_core::types::range::RangeLaws::fr70_14();
            let ops: Vec<OperatingPoint> = (0..n)
                .map(|i| {
                    OperatingPoint::new(sx[i], alpha[i], fz[i], 20.0)
                        .with_camber(0.03)
                        .with_pressure(Some(26.0))
                })
                .collect();
            let mut ranged = vec![
                Err(tiretrac_core::Error::InvalidParameter {
                    field: "unset",
                    value: 0.0,
                    requirement: "",
                });
                n
            ];
            assert!(m.evaluate_ranged_into(&laws, &ops, &mut ranged).is_ok());
            assert!(ranged.iter().any(Result::is_err));
            assert!(tire != TireParams::fr70_14() || ranged.iter().any(Result::is_ok));
            calls += 1;
        }
    }
    calls
}

#[test]
fn every_kernel_runs_within_the_stack_budget() {
    let calls = std::thread::Builder::new()
        .stack_size(
            std::env::var("STACK_PROBE")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(STACK_BUDGET),
        )
        .spawn(every_call)
        .unwrap()
        .join()
        .unwrap();
    assert!(calls >= 2 * 6 * 2 * 2 * Isa::available().count());
}
