//! The FMU's continuous inputs and their extrapolation inside a
//! communication step.
//!
//! FMI 2.0 §4.2.1 (`fmi2SetRealInputDerivatives`): an importer may give the
//! time derivatives `u⁽ᵏ⁾` of an input at the communication point `t_c`; the
//! slave then uses the Taylor polynomial
//! `u(t) = u(t_c) + Σₖ u⁽ᵏ⁾ (t - t_c)ᵏ/k!` until the next point. With no
//! derivative given the input is held constant.
//!
//! Orders up to [`Signal::MAX_ORDER`] = 3 are kept. A master that samples a
//! slower model (a ship's motion every 10 ms, say) and hands the gear the
//! cubic Hermite interpolant of its values and rates then gives a signal whose
//! value and rate are continuous at the communication points: a first-order
//! ramp would jump by about `ü h²/2` at every point instead, and each jump
//! of the deck under a stiff contact restarts the integrator's step-size
//! control (measured on a rolling, heaving deck updated every 10 ms: 9361
//! integrator steps with ramps at 1 ms against 4994 with cubics at 10 ms, the
//! landing metrics equal to 3 digits).

use serde::{Deserialize, Serialize};

/// One input as a polynomial in time about `origin`:
/// `value + Σₖ derivatives[k-1] (t - origin)ᵏ/k!`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Signal {
    pub value: f64,
    /// `u⁽¹⁾ … u⁽³⁾` at `origin`.
    pub derivatives: [f64; Signal::MAX_ORDER],
    pub origin: f64,
}

impl Signal {
    /// The highest derivative order kept (a cubic: see the module docs).
    pub const MAX_ORDER: usize = 3;

    /// The line `value + slope · (t - origin)`.
    pub fn line(value: f64, slope: f64, origin: f64) -> Signal {
        Signal {
            value,
            derivatives: [slope, 0.0, 0.0],
            origin,
        }
    }

    /// The input at time `t` (Horner's scheme).
    pub fn at(&self, t: f64) -> f64 {
        let d = t - self.origin;
        let [d1, d2, d3] = self.derivatives;
        self.value + d * (d1 + d * (d2 / 2.0 + d * (d3 / 6.0)))
    }

    /// `u⁽¹⁾` at the origin.
    pub fn slope(&self) -> f64 {
        self.derivatives[0]
    }

    /// A new value at time `t`; the derivatives are reset (FMI 2.0: a set
    /// value without a new derivative means a constant input).
    pub fn set(&mut self, value: f64, t: f64) {
        *self = Signal {
            value,
            derivatives: [0.0; Signal::MAX_ORDER],
            origin: t,
        };
    }

    /// The `order`-th derivative (`1..=MAX_ORDER`; the FMI layer refuses
    /// others) given at the communication point `t`. The first derivative
    /// given at a new point re-bases the signal there: its value continues
    /// from the old polynomial and the old derivatives are dropped (they
    /// belonged to the previous step); further orders at the same point are
    /// added to it.
    pub fn continue_with_derivative(&mut self, t: f64, order: usize, value: f64) {
        debug_assert!((1..=Signal::MAX_ORDER).contains(&order));
        if self.origin != t {
            *self = Signal {
                value: self.at(t),
                derivatives: [0.0; Signal::MAX_ORDER],
                origin: t,
            };
        }
        if let Some(slot) = self.derivatives.get_mut(order.wrapping_sub(1)) {
            *slot = value;
        }
    }

    /// Whether the input is held: no derivative given.
    pub fn is_constant(&self) -> bool {
        self.derivatives.iter().all(|&d| d == 0.0)
    }

    /// Whether `self` and `other` are the same function of time: a
    /// constant's origin does not matter (an importer that sets an
    /// unchanged value again changes nothing).
    pub fn same_signal(&self, other: &Signal) -> bool {
        self.value == other.value
            && self.derivatives == other.derivatives
            && (self.is_constant() || self.origin == other.origin)
    }
}

/// The inputs of docs/MODEL.md §6 and docs/FMU.md §4.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// `deck.roll` \[rad\]: desired roll when `reference.source = deck`.
    pub deck_roll: Signal,
    /// `deck.rollRate` \[rad/s\].
    pub deck_roll_rate: Signal,
    /// `deck.rollAcceleration` \[rad/s²\].
    pub deck_roll_acceleration: Signal,
    /// `disturbance.torque` \[N·m\]: external torque on the fuselage.
    pub disturbance_torque: Signal,
}

#[cfg(test)]
mod tests {
    use super::Signal;

    /// Polynomial evaluation differs from the closed form by rounding only.
    const ROUNDING: f64 = 1e-15;

    #[test]
    fn derivatives_give_the_taylor_polynomial_and_a_new_point_rebases_it() {
        let mut u = Signal::default();
        u.set(1.0, 2.0);
        for (order, value) in [(1, 0.5), (2, -3.0), (3, 12.0)] {
            u.continue_with_derivative(2.0, order, value);
        }
        let cubic = |tau: f64| 1.0 + 0.5 * tau - 1.5 * tau * tau + 2.0 * tau.powi(3);
        for tau in [0.0, 0.1, 0.7] {
            assert!((u.at(2.0 + tau) - cubic(tau)).abs() < ROUNDING);
        }
        // A derivative given at the next point continues the value there and
        // drops the old derivatives.
        u.continue_with_derivative(2.5, 1, 4.0);
        assert!((u.at(2.5) - cubic(0.5)).abs() < ROUNDING);
        assert_eq!(u.derivatives, [4.0, 0.0, 0.0]);
        assert_eq!(u.origin, 2.5);
    }

    #[test]
    fn same_signal_compares_every_derivative_and_ignores_a_constants_origin() {
        let line = Signal::line(1.0, 0.5, 0.0);
        let mut curved = line;
        curved.continue_with_derivative(0.0, 3, 1.0);
        assert!(!line.same_signal(&curved));
        assert!(curved.same_signal(&curved));
        assert!(Signal::line(1.0, 0.0, 0.0).same_signal(&Signal::line(1.0, 0.0, 3.0)));
        assert!(!line.same_signal(&Signal::line(1.0, 0.5, 3.0)));
    }
}
