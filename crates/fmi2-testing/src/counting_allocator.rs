//! A global allocator that counts allocations, for the tests that prove a
//! hot path allocates nothing.
//!
//! A test binary opts in with [`install_counting_allocator!`](crate::install_counting_allocator) at its root.
//! Each thread has its own count, so the test harness's other threads (its
//! output capture, other tests) cannot disturb a measurement.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting every allocation and reallocation of
/// each thread.
pub struct Counting;

thread_local! {
    // Const-initialized and without a destructor: touching it from inside
    // the allocator never allocates.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: a thread being torn down has no counter any more.
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: every call is forwarded unchanged to the system allocator.
unsafe impl GlobalAlloc for Counting {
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

/// Allocations (and reallocations) so far by the calling thread;
/// meaningful only where [`install_counting_allocator!`](crate::install_counting_allocator) installed
/// [`Counting`].
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Makes [`Counting`] the global allocator of the test binary it is invoked
/// in.
#[macro_export]
macro_rules! install_counting_allocator {
    () => {
        #[global_allocator]
        static COUNTING_ALLOCATOR: $crate::counting_allocator::Counting =
            $crate::counting_allocator::Counting;
    };
}
