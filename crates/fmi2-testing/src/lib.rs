//! # fmi2-testing
//!
//! Test and benchmark support for the FMUs built on [`fmi2_export`] and
//! their physics, used as a dev-dependency (and by `build-fmu`'s importer
//! for its log):
//!
//! - [`log_capture`]: an importer's logger that records every message;
//! - [`session`]: one instance behind the generic C entry points, in process;
//! - [`counting_allocator`]: a global allocator that counts allocations, for
//!   the tests that prove a hot path allocates nothing;
//! - [`cpu_time`]: process CPU time and the least disturbed of several runs,
//!   for the benchmarks of every crate.

pub mod counting_allocator;
pub mod cpu_time;
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub mod log_capture;
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub mod session;
