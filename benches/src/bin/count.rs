//! Instruction counter: evaluates `N` points of one scenario with one implementation, for
//! `valgrind --tool=callgrind` (see `benches/callgrind.sh`). Run `empty` for the baseline
//! (setup only) and subtract it.
//!
//! Usage: `count <impl> <model> <scenario> <n>`; `impl` is one of `empty`, `floor`,
//! `floor_sin_cos`, `floor_half_pi`, `traction` (concrete type, per point),
//! `traction_any` (through `AnyModel`), `traction_into`, `slices` (the slice API on the
//! concrete type, the kernel it detects), `slices_any` (the same through `AnyModel`),
//! `scalar`, `simd`, `avx2`, `avx512` (the slice API through `AnyModel` with that
//! kernel; fails when the CPU, as valgrind emulates it, lacks it: valgrind 3.19 has no
//! AVX-512), `scalar_mz`, `simd_mz`, `avx2_mz`, `avx512_mz` (the same with an `mz`
//! output) and `generic` (a model type with no kernel of its own, detected kernel).
use std::hint::black_box;
use std::process::ExitCode;
use tiretrac_benches::{cycle, scenario_points, Floor, Generic, Soa, SCENARIOS};
use tiretrac_core::batch::Isa;
use tiretrac_core::batch::{Column, Inputs, OnInvalid, Outputs};
use tiretrac_core::{AnyModel, HsriNbs1, OperatingPoint, TireParams, Traction, TractionModel};

/// The implementations this binary can count.
const IMPLS: &[&str] = &[
    "empty",
    "floor",
    "floor_sin_cos",
    "floor_half_pi",
    "traction",
    "traction_any",
    "traction_into",
    "slices",
    "slices_any",
    "scalar",
    "simd",
    "avx2",
    "avx512",
    "scalar_mz",
    "simd_mz",
    "avx2_mz",
    "avx512_mz",
    "generic",
    "lanes4",
    "lanes8",
    "lanes16",
    "lanes32",
    "lanes16_mz",
    "lanes4_mz",
    "lanes8_mz",
    "ranged",
    "ranged_points",
];

/// Whether `imp` is wired for `model` (the floor and the concrete type exist for
/// HSRI-NBS-I only).
fn supports(imp: &str, model: &str) -> bool {
    match imp {
        "floor" | "floor_sin_cos" | "floor_half_pi" | "traction" | "slices" => {
            model == HsriNbs1::NAME
        }
        _ => IMPLS.contains(&imp),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("list") => {
            let names: Vec<&str> = match args.get(2).map(String::as_str) {
                Some("models") => tiretrac_core::MODEL_NAMES.to_vec(),
                Some("scenarios") => SCENARIOS.iter().map(|s| s.name).collect(),
                _ => IMPLS.to_vec(),
            };
            println!("{}", names.join(" "));
            return ExitCode::SUCCESS;
        }
        Some("supports") => {
            let (i, m) = (
                args.get(2).map_or("", String::as_str),
                args.get(3).map_or("", String::as_str),
            );
            return if supports(i, m) {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            };
        }
        _ => {}
    }
    let [_, what, model_name, scenario, n] = args.as_slice() else {
        eprintln!("usage: count <impl> <model> <scenario> <n>");
        return ExitCode::FAILURE;
    };
    let Ok(n) = n.parse::<usize>() else {
        eprintln!("bad n");
        return ExitCode::FAILURE;
    };
    let tire = TireParams::fr70_14();
    let Some(any) = AnyModel::from_name(model_name, tire) else {
        eprintln!("unknown model {model_name}");
        return ExitCode::FAILURE;
    };
    let Some(sc) = SCENARIOS.iter().find(|s| s.name == scenario) else {
        eprintln!("unknown scenario {scenario}");
        return ExitCode::FAILURE;
    };
    let pts = scenario_points(&any, sc);
    if pts.is_empty() {
        eprintln!("{model_name} has no {scenario} points");
        return ExitCode::FAILURE;
    }
    let ops = cycle(&pts, n);
    let soa = Soa::from_points(&ops);
    let mut fx = vec![0.0; n];
    let mut fy = vec![0.0; n];
    let mut al = vec![0.0; n];
    let mut out = vec![Traction::no_contact(false); n];
    let ops: &[OperatingPoint] = black_box(&ops);
    match what.as_str() {
        "empty" => {}
        "floor" => Floor::new(&tire).run(
            &soa.sx, &soa.alpha, &soa.fz, &soa.v, &mut fx, &mut fy, &mut al,
        ),
        "traction" => {
            let m = HsriNbs1::new(tire);
            if model_name != HsriNbs1::NAME {
                eprintln!("traction (concrete) is only wired for hsri_nbs_1");
                return ExitCode::FAILURE;
            }
            for (op, o) in ops.iter().zip(out.iter_mut()) {
                if let Ok(t) = m.evaluate(op) {
                    *o = t;
                }
            }
        }
        "traction_any" => {
            for (op, o) in ops.iter().zip(out.iter_mut()) {
                if let Ok(t) = any.evaluate(op) {
                    *o = t;
                }
            }
        }
        "traction_into" => {
            let _ = any.evaluate_into(ops, &mut out);
        }
        // Through the FR70-14's operating-range laws at 0.02 rad camber and 26 psi:
        // the lane kernel with one tyre per lane, and the point-by-point default of a
        // model type outside the registry (both include the mapping of the points).
        "ranged" | "ranged_points" => {
            let laws = tiretrac_core::types::range::RangeLaws::fr70_14();
            let ranged: Vec<OperatingPoint> = ops
                .iter()
                .map(|op| op.with_camber(0.02).with_pressure(Some(26.0)))
                .collect();
            let mut results = vec![Ok(Traction::no_contact(false)); n];
            let _ = if what == "ranged" {
                any.evaluate_ranged_into(&laws, &ranged, &mut results)
            } else {
                Generic(any).evaluate_ranged_into(&laws, &ranged, &mut results)
            };
            black_box(&results);
        }
        "floor_sin_cos" => Floor::new(&tire).run_sin_cos(
            &soa.sx, &soa.alpha, &soa.fz, &soa.v, &mut fx, &mut fy, &mut al,
        ),
        "floor_half_pi" => Floor::new(&tire).run_half_pi(
            &soa.sx, &soa.alpha, &soa.fz, &soa.v, &mut fx, &mut fy, &mut al,
        ),
        "slices" => slices(
            &HsriNbs1::new(tire),
            &soa,
            &mut fx,
            &mut fy,
            &mut al,
            None,
            false,
        ),
        "slices_any" => slices(&any, &soa, &mut fx, &mut fy, &mut al, None, false),
        "generic" => slices(&Generic(any), &soa, &mut fx, &mut fy, &mut al, None, false),
        "lanes4" => lanes::<4>(&any, &soa, &mut fx, &mut fy, &mut al, false),
        "lanes8" => lanes::<8>(&any, &soa, &mut fx, &mut fy, &mut al, false),
        "lanes16" => lanes::<16>(&any, &soa, &mut fx, &mut fy, &mut al, false),
        "lanes32" => lanes::<32>(&any, &soa, &mut fx, &mut fy, &mut al, false),
        "lanes16_mz" => lanes::<16>(&any, &soa, &mut fx, &mut fy, &mut al, true),
        "lanes4_mz" => lanes::<4>(&any, &soa, &mut fx, &mut fy, &mut al, true),
        "lanes8_mz" => lanes::<8>(&any, &soa, &mut fx, &mut fy, &mut al, true),
        name if Isa::from_name(name.trim_end_matches("_mz")).is_some() => {
            let isa = Isa::from_name(name.trim_end_matches("_mz")).unwrap_or(Isa::Scalar);
            if !isa.is_available() {
                eprintln!("this CPU (or valgrind's) cannot run the {isa} kernel");
                return ExitCode::FAILURE;
            }
            let moment = name.ends_with("_mz");
            slices(&any, &soa, &mut fx, &mut fy, &mut al, Some(isa), moment);
        }
        _ => {
            eprintln!("unknown impl {what}");
            return ExitCode::FAILURE;
        }
    }
    let sum: f64 =
        fx.iter().chain(&fy).chain(&al).sum::<f64>() + out.iter().map(|t| t.fx + t.fy).sum::<f64>();
    black_box(sum);
    ExitCode::SUCCESS
}

/// The slice API with the outputs the floor writes plus the mode codes (and `mz` with
/// `moment`), with the kernel `isa` (`None`: the one `evaluate_slices` detects).
#[inline(never)]
fn slices<M: TractionModel + 'static>(
    m: &M,
    soa: &Soa,
    fx: &mut [f64],
    fy: &mut [f64],
    al: &mut [f64],
    isa: Option<Isa>,
    moment: bool,
) {
    let inputs = Inputs {
        sx: Column::Slice(&soa.sx),
        alpha: Column::Slice(&soa.alpha),
        fz: Column::Slice(&soa.fz),
        v: Column::Slice(&soa.v),
    };
    let mut mode = vec![0u8; fx.len()];
    let mut mz = vec![0.0; fx.len()];
    let mut out = Outputs::new(fx, fy);
    out.adhesion_limit = Some(al);
    out.mode = Some(&mut mode);
    if moment {
        out.mz = Some(&mut mz);
    }
    let r = match isa {
        None => m.evaluate_slices(&inputs, &mut out, OnInvalid::Fill),
        Some(isa) => m.evaluate_slices_with(&inputs, &mut out, OnInvalid::Fill, isa),
    };
    let _ = black_box(r);
    black_box((&mode, &mz));
}

/// The lane kernel at width `N` (compiled for this binary's target features) for the
/// concrete model of `any` (dispatched once), with the outputs of [`slices`], plus
/// `mz` with `moment` (without it the moment is not computed).
#[inline(never)]
fn lanes<const N: usize>(
    any: &AnyModel,
    soa: &Soa,
    fx: &mut [f64],
    fy: &mut [f64],
    al: &mut [f64],
    moment: bool,
) {
    let inputs = Inputs {
        sx: Column::Slice(&soa.sx),
        alpha: Column::Slice(&soa.alpha),
        fz: Column::Slice(&soa.fz),
        v: Column::Slice(&soa.v),
    };
    let mut mode = vec![0u8; fx.len()];
    let mut mz = vec![0.0; fx.len()];
    let mut out = Outputs::new(fx, fy);
    out.adhesion_limit = Some(al);
    out.mode = Some(&mut mode);
    if moment {
        out.mz = Some(&mut mz);
    }
    // Dispatched once to the concrete model's lane kernel.
    let _ = black_box(any.evaluate_slices_lanes::<N>(&inputs, &mut out, OnInvalid::Fill));
    black_box((&mode, &mz));
}
