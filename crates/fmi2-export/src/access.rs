//! Which variable a value reference names, and whether a call may read or
//! write it now: the per-variable rules of FMI 2.0.4 §4.2.4 (Co-Simulation
//! call table, notes on `fmi2SetXXX`), checked from the variable table alone
//! before the model sees the call.

use super::state::State;
use super::variable::{Causality, Kind, ModelInfo, ValueReference, Variability, Variable};

/// The type of an `fmi2Get/SetXXX` function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    /// Integer and Enumeration variables (FMI 2.0 accesses both as `fmi2Integer`).
    Integer,
    Boolean,
    String,
}

impl ValueType {
    fn of(kind: &Kind) -> ValueType {
        match kind {
            Kind::Real { .. } => ValueType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => ValueType::Integer,
            Kind::Boolean => ValueType::Boolean,
            Kind::String => ValueType::String,
        }
    }
}

/// The precondition of [`lookup`]: value references strictly increasing
/// (sorted and unique), checked once per `fmi2Instantiate`.
pub fn check_sorted(info: &ModelInfo) -> Result<(), String> {
    match info.variables.windows(2).find(|w| w[0].vr >= w[1].vr) {
        None => Ok(()),
        Some(w) => Err(format!(
            "variable table of {} is not strictly sorted by value reference: '{}' (vr {}) before '{}' (vr {})",
            info.model_identifier, w[0].name, w[0].vr, w[1].name, w[1].vr
        )),
    }
}

/// The variable `vr` names, checked to be of type `expected`; a binary
/// search over the sorted table, allocating only for the error message.
pub fn lookup(
    info: &'static ModelInfo,
    vr: ValueReference,
    expected: ValueType,
) -> Result<&'static Variable, String> {
    let variable = info
        .variables
        .binary_search_by_key(&vr, |v| v.vr)
        .map(|index| &info.variables[index])
        .map_err(|_| format!("unknown value reference {vr}"))?;
    let actual = ValueType::of(&variable.kind);
    if actual == expected {
        Ok(variable)
    } else {
        Err(format!(
            "variable '{}' (vr {vr}) is of type {actual:?}, not {expected:?}",
            variable.name
        ))
    }
}

/// Whether `variable` may be set in `state`: parameters with variability
/// `fixed` in `instantiated` and `initializationMode`, `tunable` parameters
/// and inputs also in `stepComplete`; constants, calculated parameters,
/// outputs, locals and the independent variable never (this layer does not
/// take iteration start values for `initial="approx"` unknowns).
pub fn check_settable(variable: &Variable, state: State) -> Result<(), String> {
    let name = variable.name;
    let vr = variable.vr;
    let stepping = state == State::StepComplete;
    match (variable.causality, variable.variability) {
        (_, Variability::Constant) => Err(format!("variable '{name}' (vr {vr}) is a constant")),
        (Causality::Parameter, Variability::Fixed) if stepping => Err(format!(
            "parameter '{name}' (vr {vr}) is fixed: it can be set only before fmi2ExitInitializationMode (state is {state})"
        )),
        (Causality::Parameter, _) | (Causality::Input, _) => Ok(()),
        (causality, _) => Err(format!(
            "variable '{name}' (vr {vr}) has causality {causality:?} and cannot be set"
        )),
    }
}

/// The layer's value rules for a Real: finite and within `min`/`max`.
pub fn check_real(variable: &Variable, value: f64) -> Result<(), String> {
    let name = variable.name;
    if !value.is_finite() {
        return Err(format!("{name} must be finite, got {value}"));
    }
    if let Kind::Real { min, max, .. } = variable.kind {
        check_bounds(name, value, min, max)?;
    }
    Ok(())
}

/// The layer's value rules for an Integer (within `min`/`max`) or an
/// Enumeration (one of its items, numbered 1..=n).
pub fn check_integer(info: &ModelInfo, variable: &Variable, value: i32) -> Result<(), String> {
    let name = variable.name;
    match variable.kind {
        Kind::Integer { min, max } => check_bounds(name, value, min, max),
        Kind::Enumeration { type_name } => {
            let items = info
                .enumerations
                .iter()
                .find(|e| e.name == type_name)
                .map_or(0, |e| e.items.len());
            if (1..=items).contains(&usize::try_from(value).unwrap_or(0)) {
                Ok(())
            } else {
                Err(format!(
                    "{name} must be an item of enumeration {type_name} (1..={items}), got {value}"
                ))
            }
        }
        _ => Ok(()),
    }
}

fn check_bounds<T: PartialOrd + std::fmt::Display>(
    name: &str,
    value: T,
    min: Option<T>,
    max: Option<T>,
) -> Result<(), String> {
    if let Some(min) = min.filter(|min| value < *min) {
        return Err(format!("{name} must be >= {min}, got {value}"));
    }
    if let Some(max) = max.filter(|max| value > *max) {
        return Err(format!("{name} must be <= {max}, got {value}"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variable::{Causality, Kind, Variability, Variable};

    const fn boolean(vr: ValueReference, name: &'static str) -> Variable {
        Variable {
            vr,
            name,
            description: "",
            kind: Kind::Boolean,
            causality: Causality::Input,
            variability: Variability::Discrete,
            initial: None,
            start: None,
        }
    }

    fn info(variables: &'static [Variable]) -> ModelInfo {
        ModelInfo::minimal("Empty", variables)
    }

    #[test]
    fn unsorted_or_duplicate_value_references_are_found() {
        static SORTED: [Variable; 2] = [boolean(1, "a"), boolean(2, "b")];
        static SWAPPED: [Variable; 2] = [boolean(2, "b"), boolean(1, "a")];
        static TWICE: [Variable; 2] = [boolean(1, "a"), boolean(1, "b")];
        assert_eq!(check_sorted(&info(&SORTED)), Ok(()));
        assert_eq!(
            check_sorted(&info(&SWAPPED)),
            Err("variable table of Empty is not strictly sorted by value reference: 'b' (vr 2) before 'a' (vr 1)".to_owned())
        );
        assert!(check_sorted(&info(&TWICE)).is_err());
    }
}
