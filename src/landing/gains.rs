//! The default levelling gains of the landing model (LANDING.md §4, §7),
//! and how they were chosen.
//!
//! The belt drives the leg tips, the loop measures the fuselage's roll:
//! with the feet held by the deck the rate feedback is non-collocated, and
//! too much of it pumps a leg bending mode. The choice comes from the
//! eigenvalues of the closed loop linearized (central differences of the
//! right-hand side, all `2n + 4` states) at rest on a level still deck
//! (weight on the feet, legs bent, bristles relaxed, loop engaged and
//! ramped in) and in flight (`g = 0`, the free-fall equivalent), with the
//! defaults otherwise (PRB 3R legs, `tests/landing_gains.rs`):
//!
//! ```text
//! gear       λ    K_D   K_P     slowest modes on the deck (1/s)          largest Re
//! passive    -    -     -       -0.39 ± 48.0i (7.6 Hz rocking), -7.1 ± 117i   -0.39
//! default    2    5     4000    -7.1 ± 117i, -7.3 ± 118i, -51.6 ± 259i,
//!                               -24.1 ± 555i (88 Hz leg mode)                 -7.1
//!            2    9.5   4000    the 88 Hz mode: +0.94                          unstable
//!            2    10    4000    +3.5 ± 568i (90 Hz)                            unstable
//!            2    5     8000    +4.7                                           unstable
//!            4    5     8000    +9.8 ± 507i                                    unstable
//! in flight (default): -1.7 ± 101i, -28.5 ± 221i (the loop's roll mode), ...,
//!                      and the zero eigenvalues of free translation and of
//!                      the energy and bristle integrals
//! ```
//!
//! So on the deck the rate gain `J λ + K_D` (J = 0.36 kg·m²) must stay
//! below about 9.9 N·m·s/rad (`K_D` ≈ 9.2 at λ = 2) and `K_P` below about
//! 7500 N·m/rad: the defaults keep a factor of about 1.7 on the rate gain
//! and 1.9 on `K_P`, and the loop's slowest closed-loop mode is then the
//! passive leg mode at 18.6 Hz (-7.1 1/s), which the loop leaves alone.
//! The levelling stiffness against the legs' bending comes from `K_P`:
//! on a ±5° deck roll at 0.1 Hz these gains hold the fuselage to 11.2 % of
//! the deck's roll (the passive gear follows it to 98.4 %), with the
//! stress ratio at 0.27 and `|u|` below 40 N·m (`tests/landing_simulation.rs`).
//! `u_max = 100 N·m` bounds the tip moments to 50 N·m (a quarter of the
//! legs' yield moment).
//! The same figures were found by an independent prototype (λ = 2 1/s,
//! K_D = 5 N·m·s/rad, K_P = 4000 N·m/rad, u_max = 100 N·m, LANDING.md §4).

use crate::model::params::ControllerParams;

/// `controller.lambda`, `.kd`, `.kp`, `.torqueLimit` defaults.
pub const DEFAULT_GAINS: ControllerParams = ControllerParams {
    lambda: 2.0,
    kd: 5.0,
    kp: 4000.0,
    torque_limit: 100.0,
};
