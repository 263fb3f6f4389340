//! The landing plant's right-hand side and outputs allocate nothing: a
//! counting global allocator around many evaluations (N = 20 joints per
//! leg, the size the scratch space is planned for, and the PRB 3R chain).
//!
//! The allocator counts per thread: the test harness's own threads
//! allocate now and then while a test runs (the process-wide count of
//! `tests/common/counting_allocator.rs` sees that as a few stray
//! allocations when the test runs on a thread of its own).

use flexgear::landing::params::ChainKind;
use flexgear::landing::{LandingParams, LandingPlant};
use flexgear::solver::stiff::StiffSystem;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// The system allocator, counting allocations of the calling thread.
struct PerThread;

fn count() {
    // `try_with`: a thread being torn down has no counter any more.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for PerThread {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: PerThread = PerThread;

/// Allocations of this thread so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

#[test]
fn rhs_and_outputs_allocate_nothing() {
    for (kind, joints) in [(ChainKind::Prb3R, 10), (ChainKind::Uniform, 20)] {
        let mut params = LandingParams::default();
        params.chain.kind = kind;
        params.chain.joints = joints;
        params.init.clearance = 0.0;
        let mut plant = LandingPlant::new(&params).unwrap();
        plant.engaged_at = Some(0.0);
        let mut y = plant.initial_state(0.0);
        y[1] -= 1e-3; // a foot in the deck: contact and friction run too
        let mut dy = vec![0.0; y.len()];
        let probe = allocations();
        drop(std::hint::black_box(vec![0u8; 16]));
        assert!(allocations() > probe, "the counter counts");
        let before = allocations();
        let mut checksum = 0.0;
        for k in 0..1000 {
            let t = k as f64 * 1e-4;
            plant.rhs(t, &y, &mut dy).unwrap();
            checksum += dy[1] + plant.outputs(t, &y).unwrap().energy_total;
            plant.accept(t, &y).unwrap();
        }
        let after = allocations();
        assert!(checksum.is_finite());
        assert_eq!(
            after - before,
            0,
            "{kind:?}: {} allocations",
            after - before
        );
    }
}
