//! FlexGear's hot path allocates nothing after initialization:
//! `fmi2SetReal` (inputs and tunables), `fmi2DoStep` and `fmi2GetReal`,
//! counted by a global allocator around the generic C entry points.

use fmi2_testing::session;

use fmi2_export::types::fmi2Status;
use FlexGear::variables::vr;
use FlexGear::FlexGearFmu;

use fmi2_testing::counting_allocator::allocations;

fmi2_testing::install_counting_allocator!();

#[test]
fn set_step_and_get_allocate_nothing() {
    let s = session::Session::<FlexGearFmu>::initialized();
    let outputs = [
        vr::ROLL,
        vr::CONTROL_ERROR,
        vr::LEG_R_STRESS_RATIO,
        vr::ENERGY_TOTAL,
    ];
    let mut values = [0.0; 4];
    let before = allocations();
    for k in 0..2000u32 {
        let t = f64::from(k) * 1e-3;
        assert_eq!(
            s.set_real(vr::DISTURBANCE_TORQUE, 0.01 * t.sin()),
            fmi2Status::Ok
        );
        assert_eq!(
            s.set_real(vr::CONTROLLER_KD, 5.0 + 1e-3 * t),
            fmi2Status::Ok
        );
        assert_eq!(s.step(t, 1e-3), fmi2Status::Ok);
        for (value, &r) in values.iter_mut().zip(&outputs) {
            let (status, x) = s.get_real(r);
            assert_eq!(status, fmi2Status::Ok);
            *value = x;
        }
    }
    let after = allocations();
    assert!(values.iter().all(|x| x.is_finite()));
    assert_eq!(
        after - before,
        0,
        "allocations in 2000 rounds of set/step/get"
    );
    // The counter does see allocations: an error message is one.
    assert_eq!(s.set_real(vr::LEG_LENGTH, 1.0), fmi2Status::Error);
    assert!(allocations() > after, "the counting allocator counts");
}
