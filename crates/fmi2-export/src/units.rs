//! A catalogue of SI units with their base-unit exponents (FMI 2.0.4
//! §2.2.2) and the display units people read them in: one list several FMUs
//! share as their [`ModelInfo::units`](crate::variable::ModelInfo); the
//! model description lists only those its variables use
//! ([`ModelInfo::used_units`](crate::variable::ModelInfo::used_units)).

use crate::variable::{BaseUnit, DisplayUnit, UnitDefinition};

const ONE: BaseUnit = BaseUnit::ONE;

/// SI units in ASCII order of their names (the order they are listed in).
#[rustfmt::skip]
pub static SI: &[UnitDefinition] = &[
    UnitDefinition::new("1", ONE, &[]),
    UnitDefinition::new("1/m", BaseUnit { m: -1, ..ONE }, &[]),
    UnitDefinition::new("1/s", BaseUnit { s: -1, ..ONE }, &[]),
    UnitDefinition::new("Hz", BaseUnit { s: -1, ..ONE }, &[]),
    UnitDefinition::new("J", BaseUnit { kg: 1, m: 2, s: -2, ..ONE }, &[]),
    UnitDefinition::new("N", BaseUnit { kg: 1, m: 1, s: -2, ..ONE }, &[]),
    UnitDefinition::new("N.m", BaseUnit { kg: 1, m: 2, s: -2, ..ONE }, &[]),
    UnitDefinition::new("N.m.s/rad", BaseUnit { kg: 1, m: 2, s: -1, rad: -1, ..ONE }, &[]),
    UnitDefinition::new("N.m/rad", BaseUnit { kg: 1, m: 2, s: -2, rad: -1, ..ONE }, &[]),
    UnitDefinition::new("N.s/m", BaseUnit { kg: 1, s: -1, ..ONE }, &[]),
    UnitDefinition::new("N/m", BaseUnit { kg: 1, s: -2, ..ONE }, &[]),
    UnitDefinition::new("Pa", BaseUnit { kg: 1, m: -1, s: -2, ..ONE }, &[DisplayUnit { name: "MPa", factor: 1e-6, offset: 0.0 }, DisplayUnit { name: "GPa", factor: 1e-9, offset: 0.0 }]),
    UnitDefinition::new("W", BaseUnit { kg: 1, m: 2, s: -3, ..ONE }, &[]),
    UnitDefinition::new("kg", BaseUnit { kg: 1, ..ONE }, &[]),
    UnitDefinition::new("kg.m/s", BaseUnit { kg: 1, m: 1, s: -1, ..ONE }, &[]),
    UnitDefinition::new("kg.m2", BaseUnit { kg: 1, m: 2, ..ONE }, &[]),
    UnitDefinition::new("kg.m2/s", BaseUnit { kg: 1, m: 2, s: -1, ..ONE }, &[]),
    UnitDefinition::new("kg/m3", BaseUnit { kg: 1, m: -3, ..ONE }, &[]),
    UnitDefinition::new("m", BaseUnit { m: 1, ..ONE }, &[DisplayUnit { name: "mm", factor: 1e3, offset: 0.0 }]),
    UnitDefinition::new("m/s", BaseUnit { m: 1, s: -1, ..ONE }, &[]),
    UnitDefinition::new("m/s2", BaseUnit { m: 1, s: -2, ..ONE }, &[]),
    UnitDefinition::new("rad", BaseUnit { rad: 1, ..ONE }, &[DisplayUnit::degrees("deg")]),
    UnitDefinition::new("rad/s", BaseUnit { rad: 1, s: -1, ..ONE }, &[DisplayUnit::degrees("deg/s")]),
    UnitDefinition::new("rad/s2", BaseUnit { rad: 1, s: -2, ..ONE }, &[]),
    UnitDefinition::new("s", BaseUnit { s: 1, ..ONE }, &[]),
    UnitDefinition::new("s/m", BaseUnit { m: -1, s: 1, ..ONE }, &[]),
];
