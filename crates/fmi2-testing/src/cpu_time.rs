//! CPU time for the benchmarks: figures on a shared machine are taken as
//! the least disturbed of several runs.

/// CPU time of this process \[s\] (`CLOCK_PROCESS_CPUTIME_ID`, POSIX).
pub fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// The smallest CPU time of `repeats` runs of `f` (the least disturbed one
/// on a shared machine) and the last run's value.
pub fn min_cpu<T>(repeats: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::MAX;
    let mut last = None;
    for _ in 0..repeats {
        let start = cpu_seconds();
        let value = f();
        best = best.min(cpu_seconds() - start);
        last = Some(value);
    }
    (best, last.expect("at least one repeat"))
}
