//! FMI 2.0 model-description metadata: the types of the one variable table.
//!
//! Every FMU of this project describes its interface with one static
//! [`ModelInfo`]. From it come the value-reference dispatch checks, the
//! `modelDescription.xml`, the unit definitions and the GUID, so the binary and
//! the XML cannot drift apart. The attribute meanings follow the FMI 2.0.4
//! standard, §2.2 (`fmiModelDescription`), §2.2.2-2.2.3 (unit and type
//! definitions) and §2.2.7 (`ScalarVariable`).

/// An FMI value reference: stable, explicit, never derived from a position.
pub type ValueReference = u32;

/// `causality` of a `ScalarVariable` (FMI 2.0 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` of a `ScalarVariable` (FMI 2.0 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` of a `ScalarVariable` (FMI 2.0 §2.2.7); `None` in [`Variable`]
/// means the attribute is omitted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type element of a variable with its type-specific attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Real {
        /// Name of a [`UnitDefinition`] of the same [`ModelInfo`].
        unit: Option<&'static str>,
        /// Name of one of that unit's [`DisplayUnit`]s.
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        /// `derivative` attribute: value reference of the variable this one is the
        /// time derivative of.
        derivative_of: Option<ValueReference>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean,
    String,
    /// Values 1..=n of the named [`EnumerationType`].
    Enumeration {
        type_name: &'static str,
    },
}

impl Kind {
    /// A Real or Integer with this `min` (FMI 2.0 bounds are inclusive; a
    /// rule `> 0` is written `min = 0` here and refused at 0 by the model).
    pub const fn with_min(self, bound: f64) -> Kind {
        match self {
            Kind::Real {
                unit,
                display_unit,
                max,
                derivative_of,
                ..
            } => Kind::Real {
                unit,
                display_unit,
                min: Some(bound),
                max,
                derivative_of,
            },
            Kind::Integer { max, .. } => Kind::Integer {
                min: Some(bound as i32),
                max,
            },
            other => other,
        }
    }

    /// A Real or Integer with this `max`.
    pub const fn with_max(self, bound: f64) -> Kind {
        match self {
            Kind::Real {
                unit,
                display_unit,
                min,
                derivative_of,
                ..
            } => Kind::Real {
                unit,
                display_unit,
                min,
                max: Some(bound),
                derivative_of,
            },
            Kind::Integer { min, .. } => Kind::Integer {
                min,
                max: Some(bound as i32),
            },
            other => other,
        }
    }

    /// The `unit` and `displayUnit` of a Real; none for the other types.
    pub const fn units(self) -> (Option<&'static str>, Option<&'static str>) {
        match self {
            Kind::Real {
                unit, display_unit, ..
            } => (unit, display_unit),
            _ => (None, None),
        }
    }

    /// An Integer without bounds.
    pub const INTEGER: Kind = Kind::Integer {
        min: None,
        max: None,
    };

    /// A Real with a unit (and display unit), no bounds, no `derivative`.
    pub const fn real(unit: &'static str, display_unit: Option<&'static str>) -> Kind {
        Kind::Real {
            unit: Some(unit),
            display_unit,
            min: None,
            max: None,
            derivative_of: None,
        }
    }
}

/// A `start` value, of the variable's type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
    Enumeration(i32),
}

/// One row of the variable table: one `ScalarVariable`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub vr: ValueReference,
    pub name: &'static str,
    /// One line a user can act on.
    pub description: &'static str,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<Start>,
}

#[rustfmt::skip]
impl Variable {
    /// A parameter (`initial="exact"`) of the given variability and start.
    pub const fn parameter(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind, variability: Variability, start: Start) -> Variable {
        let row = Variable::row(vr, name, description, kind, Causality::Parameter, variability);
        Variable { initial: Some(Initial::Exact), start: Some(start), ..row }
    }

    /// A continuous Real input starting at 0.
    pub const fn real_input(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind) -> Variable {
        let row = Variable::row(vr, name, description, kind, Causality::Input, Variability::Continuous);
        Variable { start: Some(Start::Real(0.0)), ..row }
    }

    /// A continuous output (`initial` omitted, so calculated; no start).
    pub const fn output(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind) -> Variable {
        Variable::row(vr, name, description, kind, Causality::Output, Variability::Continuous)
    }

    /// A discrete output (a Boolean or Integer: FMI 2.0 §2.2.7 allows
    /// `continuous` for Reals only).
    pub const fn discrete_output(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind) -> Variable {
        Variable::row(vr, name, description, kind, Causality::Output, Variability::Discrete)
    }

    /// A fixed calculated parameter (`initial="calculated"`, no start).
    pub const fn calculated(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind) -> Variable {
        let row = Variable::row(vr, name, description, kind, Causality::CalculatedParameter, Variability::Fixed);
        Variable { initial: Some(Initial::Calculated), ..row }
    }

    /// A row without `initial` and `start`.
    const fn row(vr: ValueReference, name: &'static str, description: &'static str, kind: Kind, causality: Causality, variability: Variability) -> Variable {
        Variable { vr, name, description, kind, causality, variability, initial: None, start: None }
    }
}

/// Exponents of the SI base units plus `factor`/`offset` (FMI 2.0 §2.2.2):
/// `value_in_base = factor * value + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl BaseUnit {
    /// The dimensionless base unit (all exponents 0, factor 1, offset 0);
    /// start from it with struct-update syntax.
    pub const ONE: BaseUnit = BaseUnit {
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad: 0,
        factor: 1.0,
        offset: 0.0,
    };
}

/// A `DisplayUnit` (FMI 2.0 §2.2.2):
/// `value_in_display = factor * value_in_unit + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// A `Unit` of `UnitDefinitions`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    pub base: BaseUnit,
    pub display_units: &'static [DisplayUnit],
}

impl UnitDefinition {
    /// The unit `name` with its base-unit exponents and display units.
    pub const fn new(
        name: &'static str,
        base: BaseUnit,
        display_units: &'static [DisplayUnit],
    ) -> UnitDefinition {
        UnitDefinition {
            name,
            base,
            display_units,
        }
    }
}

impl DisplayUnit {
    /// A display unit `name` in degrees of a unit in radians (`deg`,
    /// `deg/s`, ...).
    pub const fn degrees(name: &'static str) -> DisplayUnit {
        DisplayUnit {
            name,
            factor: 180.0 / std::f64::consts::PI,
            offset: 0.0,
        }
    }
}

/// An `Item` of an enumeration type; items are numbered 1..=n in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationItem {
    pub name: &'static str,
    pub description: &'static str,
}

/// A `SimpleType` with an `Enumeration` element (FMI 2.0 §2.2.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumerationItem],
}

/// A `Category` of `LogCategories`: exactly what `fmi2SetDebugLogging` accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
}

/// `DefaultExperiment`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

/// The `CoSimulation` element's capability flags (FMI 2.0 §4.3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CoSimulationCapabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    /// The highest order `fmi2SetRealInputDerivatives` accepts. FMI 2.0 has
    /// no attribute for it (the standard lets the slave use what it can);
    /// this layer refuses higher orders with a message instead of ignoring
    /// them, and the FMUs' documentation pages state it.
    pub max_input_derivative_order: u32,
    pub max_output_derivative_order: u32,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
}

impl CoSimulationCapabilities {
    /// What every FMU of this layer offers: variable steps, FMU state get,
    /// set and serialize, several instances per process, inputs extrapolated
    /// with their derivatives up to the third (a cubic inside a step); no
    /// output derivatives, no directional derivatives.
    pub const STANDARD: CoSimulationCapabilities = CoSimulationCapabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_input_derivative_order: 3,
        max_output_derivative_order: 0,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
    };
}

impl ModelInfo {
    /// The units of [`ModelInfo::units`] that some Real variable uses, in
    /// their order: what `UnitDefinitions` lists (so several FMUs can share
    /// one catalogue such as [`crate::units::SI`]).
    pub fn used_units(&self) -> impl Iterator<Item = &'static UnitDefinition> + '_ {
        self.units.iter().filter(|unit| {
            self.variables
                .iter()
                .any(|v| matches!(v.kind, Kind::Real { unit: Some(u), .. } if u == unit.name))
        })
    }

    /// A model called `identifier` with only `variables`: no units,
    /// enumerations, log categories or descriptive text, the standard
    /// capabilities and a 1-s default experiment in 0.1-s steps. For test
    /// models of the layer, and a start for a real one (struct update).
    pub const fn minimal(identifier: &'static str, variables: &'static [Variable]) -> ModelInfo {
        ModelInfo {
            model_name: identifier,
            model_identifier: identifier,
            description: "",
            author: "",
            version: "",
            copyright: "",
            license: "",
            generation_tool: "",
            units: &[],
            enumerations: &[],
            log_categories: &[],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                tolerance: None,
            },
            capabilities: CoSimulationCapabilities::STANDARD,
            variables,
        }
    }
}

/// Everything `modelDescription.xml` says about one FMU.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub copyright: &'static str,
    pub license: &'static str,
    pub generation_tool: &'static str,
    pub units: &'static [UnitDefinition],
    pub enumerations: &'static [EnumerationType],
    pub log_categories: &'static [LogCategory],
    pub default_experiment: DefaultExperiment,
    pub capabilities: CoSimulationCapabilities,
    /// Sorted by value reference (checked by a test), so a lookup is a binary
    /// search that allocates nothing.
    pub variables: &'static [Variable],
}

impl Causality {
    /// The attribute value of FMI 2.0 §2.2.7.
    pub const fn xml_name(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

impl Variability {
    /// The attribute value of FMI 2.0 §2.2.7.
    pub const fn xml_name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The attribute value of FMI 2.0 §2.2.7.
    pub const fn xml_name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

impl Kind {
    /// The name of the type element (`Real`, `Integer`, ...).
    pub const fn xml_name(&self) -> &'static str {
        match self {
            Self::Real { .. } => "Real",
            Self::Integer { .. } => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
            Self::Enumeration { .. } => "Enumeration",
        }
    }
}

/// The `initial` an importer assumes when the attribute is omitted, from the
/// table of FMI 2.0 §2.2.7 (`None`: the combination has no `initial`, as for
/// inputs and the independent variable, or is illegal).
pub const fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Parameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(Initial::Calculated),
        _ => None,
    }
}

/// The variable's `initial`: the declared one, else the default of
/// [`default_initial`].
pub const fn effective_initial(variable: &Variable) -> Option<Initial> {
    match variable.initial {
        Some(initial) => Some(initial),
        None => default_initial(variable.causality, variable.variability),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_initial_follows_the_fmi2_table() {
        use Causality as C;
        use Variability as V;
        let cases = [
            (C::Parameter, V::Fixed, Some(Initial::Exact)),
            (C::Parameter, V::Tunable, Some(Initial::Exact)),
            (C::CalculatedParameter, V::Fixed, Some(Initial::Calculated)),
            (C::Local, V::Tunable, Some(Initial::Calculated)),
            (C::Output, V::Constant, Some(Initial::Exact)),
            (C::Output, V::Continuous, Some(Initial::Calculated)),
            (C::Local, V::Discrete, Some(Initial::Calculated)),
            (C::Input, V::Continuous, None),
            (C::Independent, V::Continuous, None),
        ];
        for (causality, variability, initial) in cases {
            assert_eq!(
                default_initial(causality, variability),
                initial,
                "{causality:?} {variability:?}"
            );
        }
    }
}
