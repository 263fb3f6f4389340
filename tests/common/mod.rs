//! Shared scenario builders for the physics tests.

use flexgear::model::params::ControllerParams;
use flexgear::model::Params;

/// The defaults with no control torque at all: zero gains, zero reference
/// amplitude and zero torque limit, so `u ≡ 0` whatever the state.
#[allow(dead_code)] // each test binary uses what it needs
pub fn uncontrolled() -> Params {
    let mut p = Params {
        controller: ControllerParams {
            lambda: 0.0,
            kd: 0.0,
            kp: 0.0,
            torque_limit: 0.0,
        },
        ..Params::default()
    };
    p.reference.amplitude = 0.0;
    p
}
