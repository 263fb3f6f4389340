//! The hot path allocates nothing: after initialization, `fmi2SetReal`,
//! `fmi2DoStep` and `fmi2GetReal` make no heap allocation (docs/FMU.md §3).
//! A counting global allocator counts the allocations of the calling thread.

use fmi2_export::Table;
use std::ffi::CString;

use fmi2_export::guid::guid;
use fmi2_export::types::*;
use fmi2_testing::log_capture::LogCapture;
use Baseline::{vr, Baseline as Model};

use fmi2_testing::counting_allocator::allocations;

fmi2_testing::install_counting_allocator!();

#[test]
fn set_step_get_allocate_nothing_after_initialization() {
    let log = LogCapture::new();
    let callbacks = log.callbacks();
    let name = CString::new("hot").unwrap();
    let guid = CString::new(guid(Model::info())).unwrap();
    unsafe {
        let c = Baseline::fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(
            Baseline::fmi2SetupExperiment(c, 1, 1e-8, 0.0, 1, 20.0),
            fmi2Status::Ok
        );
        assert_eq!(Baseline::fmi2EnterInitializationMode(c), fmi2Status::Ok);
        assert_eq!(Baseline::fmi2ExitInitializationMode(c), fmi2Status::Ok);

        let vrs = [vr::X, vr::DER_X];
        let mut out = [0.0; 2];
        let steps = 20_000;
        let h = 1e-3;
        let before = allocations();
        for n in 0..steps {
            let t = f64::from(n) * h;
            let u = (t * 2.0).sin();
            let status = [
                Baseline::fmi2SetReal(c, &vr::U, 1, &u),
                Baseline::fmi2DoStep(c, t, h, 1),
                Baseline::fmi2GetReal(c, vrs.as_ptr(), 2, out.as_mut_ptr()),
            ];
            assert!(status.iter().all(|&s| s == fmi2Status::Ok));
        }
        let after = allocations();
        assert_eq!(
            after - before,
            0,
            "allocations in {steps} set/step/get rounds"
        );
        assert!(out[0].is_finite() && out[0] != 0.0);

        // The counter does see allocations: an error message allocates.
        let bad = f64::NAN;
        assert_eq!(Baseline::fmi2SetReal(c, &vr::U, 1, &bad), fmi2Status::Error);
        assert!(allocations() > after);
        Baseline::fmi2FreeInstance(c);
    }
}
