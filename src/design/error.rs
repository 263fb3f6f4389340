//! The one error type of the design calculations.
//!
//! Every variant names the quantity (or solver), the rule it broke and the
//! offending value, so a user reading the message knows what to change.

use thiserror::Error;

/// Result alias of the design module.
pub type DesignResult<T> = Result<T, DesignError>;

/// What can go wrong in a design calculation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// A quantity that must be a finite number greater than zero was not.
    #[error("{quantity} must be finite and > 0, got {value}")]
    NotPositive {
        /// Name of the quantity, with its unit.
        quantity: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be a finite number at least `min` was not.
    #[error("{quantity} must be finite and >= {min}, got {value}")]
    TooSmall {
        /// Name of the quantity, with its unit.
        quantity: &'static str,
        /// The value given.
        value: f64,
        /// Smallest value accepted.
        min: f64,
    },
    /// A quantity that must be finite (any sign) was NaN or infinite.
    #[error("{quantity} must be finite, got {value}")]
    NotFinite {
        /// Name of the quantity, with its unit.
        quantity: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity lies outside the range in which the formula holds.
    #[error("{quantity} must lie in [{min}, {max}], got {value}")]
    OutOfRange {
        /// Name of the quantity, with its unit.
        quantity: &'static str,
        /// The value given.
        value: f64,
        /// Smallest value accepted.
        min: f64,
        /// Largest value accepted.
        max: f64,
    },
    /// A material key that is not in the built-in table.
    #[error("material must be one of {known}, got {value:?}")]
    UnknownMaterial {
        /// The key given.
        value: String,
        /// The keys that exist, comma separated.
        known: &'static str,
    },
    /// An iterative solver did not reach its tolerance.
    #[error("{solver} must converge to a residual below {tolerance:e} within {iterations} iterations, but stopped at residual {residual:e}")]
    NoConvergence {
        /// Which solver.
        solver: &'static str,
        /// Iterations spent.
        iterations: usize,
        /// Residual norm reached.
        residual: f64,
        /// Residual norm required.
        tolerance: f64,
    },
    /// The solver found an equilibrium that is not stable (the load is past
    /// buckling), so it is not a configuration the leg can reach.
    #[error("{solver} equilibrium must be stable (positive-definite stiffness), but the smallest stiffness eigenvalue is {min_eigenvalue}")]
    Unstable {
        /// Which solver.
        solver: &'static str,
        /// Smallest eigenvalue of the tangent stiffness (nondimensional).
        min_eigenvalue: f64,
    },
    /// A requested target exceeds what the design can reach.
    #[error("{quantity} must not exceed the reachable maximum {limit}, got {value}")]
    Unreachable {
        /// Name of the quantity, with its unit.
        quantity: &'static str,
        /// The value requested.
        value: f64,
        /// The largest reachable value.
        limit: f64,
    },
}

/// Checks that `value` is finite and strictly positive.
pub fn positive(quantity: &'static str, value: f64) -> DesignResult<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DesignError::NotPositive { quantity, value })
    }
}

/// Checks that `value` is finite.
pub fn finite(quantity: &'static str, value: f64) -> DesignResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DesignError::NotFinite { quantity, value })
    }
}

/// Checks that `value` is finite and at least `min` (a bound with no upper
/// end: its message states only the lower one).
pub fn at_least(quantity: &'static str, value: f64, min: f64) -> DesignResult<f64> {
    if value.is_finite() && value >= min {
        Ok(value)
    } else {
        Err(DesignError::TooSmall {
            quantity,
            value,
            min,
        })
    }
}

/// Checks that `value` lies in `[min, max]` (NaN is rejected).
pub fn in_range(quantity: &'static str, value: f64, min: f64, max: f64) -> DesignResult<f64> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(DesignError::OutOfRange {
            quantity,
            value,
            min,
            max,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_quantity_rule_and_value() {
        let message = positive("link length l [m]", -0.1).unwrap_err().to_string();
        assert_eq!(
            message,
            "link length l [m] must be finite and > 0, got -0.1"
        );
        let message = in_range("t/R", 0.9, 0.2, 0.8).unwrap_err().to_string();
        assert_eq!(message, "t/R must lie in [0.2, 0.8], got 0.9");
        assert!(in_range("t/R", f64::NAN, 0.2, 0.8).is_err());
        assert!(finite("angle", f64::INFINITY).is_err());
        let message = at_least("K_t [-]", 0.0, 1.0).unwrap_err().to_string();
        assert_eq!(message, "K_t [-] must be finite and >= 1, got 0");
        assert!(at_least("K_t [-]", f64::INFINITY, 1.0).is_err());
        assert_eq!(at_least("K_t [-]", 1.0, 1.0), Ok(1.0));
    }
}
