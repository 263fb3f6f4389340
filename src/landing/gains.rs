//! The default levelling gains of the landing model (LANDING.md §4, §7).
//!
//! Prototype starting point (to be confirmed by the eigenvalue analysis
//! below): `λ = 2 1/s`, `K_D = 5 N·m·s/rad`, `K_P = 4000 N·m/rad`,
//! `u_max = 100 N·m`.

use crate::model::params::ControllerParams;

/// `controller.lambda`, `.kd`, `.kp`, `.torqueLimit` defaults.
pub const DEFAULT_GAINS: ControllerParams = ControllerParams {
    lambda: 2.0,
    kd: 5.0,
    kp: 4000.0,
    torque_limit: 100.0,
};
