//! No heap allocation in core evaluation: a counting global allocator (per thread, so
//! the test harness's own threads do not disturb the count) around `traction()`,
//! `traction_into()`, the slice API (all policies, broadcasting, invalid points,
//! chunking) and the SIMD slice API, for every model.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

use tiretrac_benches::{cycle, grid, Generic};
use tiretrac_core::batch::{Column, Inputs, OnInvalid, Outputs};
use tiretrac_core::{
    batch::Isa, AnyModel, OperatingPoint, TireParams, Traction, TractionModel, MODEL_NAMES,
};

#[test]
fn core_evaluation_does_not_allocate() {
    let n = 1000;
    // Everything the test needs is allocated up front.
    let mut ops = cycle(&grid(), n);
    ops[7].sx = 2.0; // invalid points, to exercise the error paths
    ops[500].alpha = f64::NAN;
    let sx: Vec<f64> = ops.iter().map(|p| p.sx).collect();
    let alpha: Vec<f64> = ops.iter().map(|p| p.alpha).collect();
    let (mut fx, mut fy, mut mz, mut a, mut s) = (
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
    );
    let mut mode = vec![0u8; n];
    let mut aos = vec![Traction::no_contact(false); n];
    // Through the operating-range laws: with camber and pressures, some points invalid.
    let laws = tiretrac_core::types::range::RangeLaws::fr70_14();
    let ranged_ops: Vec<OperatingPoint> = ops
        .iter()
        .enumerate()
        .map(|(i, op)| {
            op.with_camber(0.001 * (i % 40) as f64)
                .with_pressure(Some(20.0 + (i % 9) as f64))
        })
        .collect();
    let mut ranged = vec![Ok(Traction::no_contact(false)); n];
    let models: Vec<AnyModel> = MODEL_NAMES
        .iter()
        .filter_map(|name| AnyModel::from_name(name, TireParams::fr70_14()))
        .collect();
    assert!(!models.is_empty());

    let before = allocations();
    let mut sink = 0.0;
    for m in &models {
        for op in &ops {
            if let Ok(t) = m.evaluate(op) {
                sink += t.fx;
            }
        }
        let _ = m.evaluate_into(&ops, &mut aos);
        let _ = m.evaluate_ranged_into(&laws, &ranged_ops, &mut ranged);
        let _ = Generic(*m).evaluate_ranged_into(&laws, &ranged_ops, &mut ranged);
        let inputs = Inputs {
            sx: Column::Slice(&sx),
            alpha: Column::Slice(&alpha),
            fz: Column::Scalar(1000.0),
            v: Column::Scalar(25.0),
        };
        for policy in [OnInvalid::Fill, OnInvalid::Stop] {
            macro_rules! out {
                () => {
                    Outputs {
                        fx: Some(&mut fx[..]),
                        fy: Some(&mut fy[..]),
                        mz: Some(&mut mz[..]),
                        adhesion_limit: Some(&mut a[..]),
                        transition_limit: Some(&mut s[..]),
                        mode: Some(&mut mode[..]),
                        reason: None,
                    }
                };
            }
            let _ = m.evaluate_slices(&inputs, &mut out!(), policy);
            // Every kernel this CPU runs, on the model and on the generic path.
            for isa in Isa::available() {
                let _ = m.evaluate_slices_with(&inputs, &mut out!(), policy, isa);
                let _ = Generic(*m).evaluate_slices_with(&inputs, &mut out!(), policy, isa);
            }
            for (start, mut chunk) in out!().chunks(300) {
                if let Some(sub) = inputs.range(start..start + chunk.len()) {
                    let _ = m.evaluate_slices(&sub, &mut chunk, policy);
                }
            }
        }
        let _ = m.evaluate(&OperatingPoint::new(0.1, 0.1, 0.0, 25.0));
    }
    let after = allocations();
    assert_eq!(after - before, 0, "core evaluation allocated");
    // The counter works: an allocation is seen.
    let v = std::hint::black_box(vec![sink; 3]);
    assert!(allocations() > after);
    drop(v);
}
