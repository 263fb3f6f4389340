//! The Baseline FMU through its exported `fmi2*` functions, in-process:
//! closed-form solutions, input extrapolation, FMU state, reset, threads and
//! instantiate/free cycles.

use fmi2_export::Table;
use std::ffi::{CStr, CString};

use fmi2_export::guid::guid;
use fmi2_export::types::*;
use fmi2_testing::log_capture::LogCapture;
use Baseline::{vr, Baseline as Model};

/// 1000 steps of a few roundings each (ε ≈ 1.1e-16 per operation), with
/// margin: the exact step map loses at most this much relative accuracy.
const EXACT_REL_TOL: f64 = 1e-12;

struct Fmu {
    log: Box<LogCapture>,
    c: fmi2Component,
}

impl Fmu {
    fn new() -> Fmu {
        let log = Box::new(LogCapture::new());
        let callbacks = log.callbacks();
        let name = CString::new("baseline").unwrap();
        let guid = CString::new(guid(Model::info())).unwrap();
        let c = unsafe {
            Baseline::fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{:?}", log.messages());
        Fmu { log, c }
    }

    /// Instantiated with `k` and `x0`, initialized at t = 0.
    fn started(k: f64, x0: f64) -> Fmu {
        let f = Fmu::new();
        f.start(k, x0);
        f
    }

    /// Sets `k` and `x0`, then sets up from 0 and initializes.
    fn start(&self, k: f64, x0: f64) {
        assert_eq!(self.set(vr::K, k), fmi2Status::Ok);
        assert_eq!(self.set(vr::X0, x0), fmi2Status::Ok);
        assert_eq!(
            unsafe { Baseline::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi2Status::Ok
        );
        assert_eq!(
            unsafe { Baseline::fmi2EnterInitializationMode(self.c) },
            fmi2Status::Ok
        );
        assert_eq!(
            unsafe { Baseline::fmi2ExitInitializationMode(self.c) },
            fmi2Status::Ok
        );
    }

    fn set(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { Baseline::fmi2SetReal(self.c, &vr, 1, &x) }
    }

    fn get(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(
            unsafe { Baseline::fmi2GetReal(self.c, &vr, 1, &mut x) },
            fmi2Status::Ok
        );
        x
    }

    fn step(&self, t: f64, h: f64) {
        assert_eq!(
            unsafe { Baseline::fmi2DoStep(self.c, t, h, 0) },
            fmi2Status::Ok,
            "{:?}",
            self.log.messages()
        );
    }

    /// `n` steps of `h` from `t0` (t = t0 + i·h, no accumulated drift).
    fn run(&self, t0: f64, h: f64, n: u32) -> Vec<u64> {
        (0..n)
            .map(|i| {
                self.step(t0 + f64::from(i) * h, h);
                self.get(vr::X).to_bits()
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { Baseline::fmi2FreeInstance(self.c) }
    }
}

fn assert_close(actual: f64, exact: f64) {
    let error = (actual - exact).abs() / exact.abs();
    assert!(
        error <= EXACT_REL_TOL,
        "{actual} vs exact {exact}: relative error {error:e}"
    );
}

#[test]
fn version_and_platform() {
    let version = unsafe { CStr::from_ptr(Baseline::fmi2GetVersion()) };
    let platform = unsafe { CStr::from_ptr(Baseline::fmi2GetTypesPlatform()) };
    assert_eq!(
        (version.to_str(), platform.to_str()),
        (Ok("2.0"), Ok("default"))
    );
}

/// `x' = -k·x`: `x(t) = x0·exp(-k·t)`.
#[test]
fn free_decay_matches_the_exponential() {
    let f = Fmu::started(2.0, 1.5);
    f.run(0.0, 1e-3, 1000);
    assert_close(f.get(vr::X), 1.5 * (-2.0f64).exp());
    assert_close(f.get(vr::DER_X), -2.0 * 1.5 * (-2.0f64).exp());
}

/// Variable communication steps reach the same exact solution.
#[test]
fn variable_steps_match_the_exponential() {
    let f = Fmu::started(1.0, 1.0);
    let sizes: [f64; 5] = [1e-3, 0.013, 0.1, 0.0371, 0.25];
    let mut t: f64 = 0.0;
    let mut i = 0;
    while t < 2.0 {
        let h = sizes[i % sizes.len()].min(2.0 - t);
        f.step(t, h);
        t += h;
        i += 1;
    }
    assert_close(f.get(vr::X), (-t).exp());
}

/// With `u(t) = u0 + u̇·t` (one `fmi2SetRealInputDerivatives` at t = 0) the
/// exact solution is `x = a + b·t + (x0 - a)·exp(-k·t)`, `b = u̇/k`,
/// `a = (u0 - b)/k`.
#[test]
fn input_derivatives_extrapolate_the_input_exactly() {
    let (k, x0, u0, du) = (0.5, 1.0, 2.0, 0.25);
    let f = Fmu::started(k, x0);
    assert_eq!(f.set(vr::U, u0), fmi2Status::Ok);
    assert_eq!(
        unsafe { Baseline::fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &du) },
        fmi2Status::Ok
    );
    f.run(0.0, 0.1, 30);
    let t = 3.0;
    let b = du / k;
    let a = (u0 - b) / k;
    assert_close(f.get(vr::X), a + b * t + (x0 - a) * (-k * t).exp());
    let mut derivative = 0.0;
    assert_eq!(
        unsafe { Baseline::fmi2GetRealOutputDerivatives(f.c, &vr::X, 1, &1, &mut derivative) },
        fmi2Status::Ok
    );
    assert_close(derivative, b - k * (x0 - a) * (-k * t).exp());
}

#[test]
fn non_positive_decay_rates_are_refused() {
    let f = Fmu::new();
    assert_eq!(f.set(vr::K, 0.0), fmi2Status::Error);
    assert_eq!(f.log.messages(), ["fmi2SetReal: k must be > 0, got 0"]);
    let f = Fmu::new();
    assert_eq!(f.set(vr::K, -1.0), fmi2Status::Error);
    assert_eq!(f.log.messages(), ["fmi2SetReal: k must be >= 0, got -1"]);
}

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    let f = Fmu::started(0.7, 2.0);
    assert_eq!(f.set(vr::U, 0.3), fmi2Status::Ok);
    f.run(0.0, 0.01, 50);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { Baseline::fmi2GetFMUstate(f.c, &mut state) },
        fmi2Status::Ok
    );
    let mut size = 0;
    assert_eq!(
        unsafe { Baseline::fmi2SerializedFMUstateSize(f.c, state, &mut size) },
        fmi2Status::Ok
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { Baseline::fmi2SerializeFMUstate(f.c, state, bytes.as_mut_ptr().cast(), size) },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe { Baseline::fmi2FreeFMUstate(f.c, &mut state) },
        fmi2Status::Ok
    );
    let original = f.run(0.5, 0.01, 50);

    let g = Fmu::new();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe {
            Baseline::fmi2DeSerializeFMUstate(g.c, bytes.as_ptr().cast(), size, &mut restored)
        },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe { Baseline::fmi2SetFMUstate(g.c, restored) },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe { Baseline::fmi2FreeFMUstate(g.c, &mut restored) },
        fmi2Status::Ok
    );
    assert_eq!(g.run(0.5, 0.01, 50), original);

    bytes[size / 2] ^= 0x10;
    let mut refused: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe {
            Baseline::fmi2DeSerializeFMUstate(g.c, bytes.as_ptr().cast(), size, &mut refused)
        },
        fmi2Status::Error
    );
    assert!(refused.is_null());
}

#[test]
fn reset_reproduces_a_fresh_run() {
    let f = Fmu::started(1.3, 0.4);
    let first = f.run(0.0, 0.02, 40);
    assert_eq!(unsafe { Baseline::fmi2Reset(f.c) }, fmi2Status::Ok);
    f.start(1.3, 0.4);
    assert_eq!(f.run(0.0, 0.02, 40), first);
}

#[test]
fn eight_threads_equal_a_serial_run() {
    fn run(k: u32) -> Vec<u64> {
        let f = Fmu::started(0.5 + f64::from(k), 1.0);
        f.run(0.0, 1e-3, 2000)
    }
    let serial: Vec<_> = (0..8).map(run).collect();
    let handles: Vec<_> = (0..8).map(|k| std::thread::spawn(move || run(k))).collect();
    let parallel: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(serial, parallel);
}

#[test]
fn a_thousand_instantiate_free_cycles() {
    for _ in 0..1000 {
        let f = Fmu::started(1.0, 1.0);
        f.step(0.0, 0.1);
    }
}
