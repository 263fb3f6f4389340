//! The `modelDescription.xml` writer: one [`ModelInfo`] in, the canonical
//! FMI 2.0 Co-Simulation model description out.
//!
//! Follows the FMI 2.0.4 standard, §2.2 (`fmiModelDescription` and its
//! elements, in the order of the XSD sequence), §2.2.7 (`ScalarVariable`, the
//! default of `initial`), §2.2.8 (`ModelStructure`) and §4.3.1 (the
//! `CoSimulation` capability flags). The output is deterministic: the same table
//! gives the same bytes (no `generationDateAndTime`, a fixed attribute order,
//! shortest round-trip numbers), so the committed copy can be compared
//! byte-for-byte with a fresh one ([`crate::committed`]).

use std::fmt;
use std::io;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

use fmi2_export::variable::{
    effective_initial, Causality, DefaultExperiment, Initial, Kind, ModelInfo, Start,
    UnitDefinition, ValueReference, Variable,
};

/// Why a [`ModelInfo`] cannot be written as a model description.
#[derive(Debug)]
pub enum DescriptionError {
    /// A real attribute is NaN or infinite; FMI values must be finite numbers.
    NonFiniteReal {
        element: String,
        attribute: &'static str,
        value: f64,
    },
    /// A `derivative_of` names a value reference that no variable has.
    UnknownDerivativeTarget {
        variable: &'static str,
        vr: ValueReference,
    },
    /// The `start` value is not of the variable's type.
    StartTypeMismatch {
        variable: &'static str,
        start: Start,
    },
    /// Two variables have the same name.
    DuplicateName { variable: &'static str },
    /// A variable's `unit` is not among the unit definitions.
    UndefinedUnit {
        variable: &'static str,
        unit: &'static str,
    },
    /// A variable's `displayUnit` is not a display unit of its unit.
    UndefinedDisplayUnit {
        variable: &'static str,
        unit: Option<&'static str>,
        display_unit: &'static str,
    },
    /// A variable's enumeration type is not among the type definitions.
    UndefinedEnumeration {
        variable: &'static str,
        type_name: &'static str,
    },
    /// An enumeration start value is not one of the type's items (1..=n).
    EnumerationStartOutOfRange {
        variable: &'static str,
        start: i32,
        items: usize,
    },
    /// The XML writer failed (writing to memory, so only on a quick-xml bug).
    Write(io::Error),
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteReal {
                element,
                attribute,
                value,
            } => write!(
                f,
                "{element}: attribute `{attribute}` must be a finite number, got {value}"
            ),
            Self::UnknownDerivativeTarget { variable, vr } => write!(
                f,
                "variable `{variable}`: `derivative_of` names value reference {vr}, which no variable has"
            ),
            Self::StartTypeMismatch { variable, start } => write!(
                f,
                "variable `{variable}`: start value {start:?} is not of the variable's type"
            ),
            Self::DuplicateName { variable } => {
                write!(f, "variable `{variable}`: the name is used twice")
            }
            Self::UndefinedUnit { variable, unit } => write!(
                f,
                "variable `{variable}`: unit `{unit}` is not among the unit definitions"
            ),
            Self::UndefinedDisplayUnit {
                variable,
                unit,
                display_unit,
            } => match unit {
                Some(unit) => write!(
                    f,
                    "variable `{variable}`: display unit `{display_unit}` is not a display unit of `{unit}`"
                ),
                None => write!(
                    f,
                    "variable `{variable}`: display unit `{display_unit}` needs a unit"
                ),
            },
            Self::UndefinedEnumeration {
                variable,
                type_name,
            } => write!(
                f,
                "variable `{variable}`: enumeration type `{type_name}` is not among the type definitions"
            ),
            Self::EnumerationStartOutOfRange {
                variable,
                start,
                items,
            } => write!(
                f,
                "variable `{variable}`: enumeration start {start} is not an item value 1..={items}"
            ),
            Self::Write(e) => write!(f, "writing modelDescription.xml: {e}"),
        }
    }
}

impl std::error::Error for DescriptionError {}

impl From<io::Error> for DescriptionError {
    fn from(e: io::Error) -> Self {
        Self::Write(e)
    }
}

/// Formats a real as an `xs:double` that parses back to the same bits.
///
/// Rust's `{}` and `{:e}` both print the shortest digit string that round-trips;
/// plain notation is used where it stays short (1e-4 <= |x| < 1e16), scientific
/// (`1e-8`, valid `xs:double`) elsewhere. `None` for NaN and infinities.
pub fn format_real(x: f64) -> Option<String> {
    const PLAIN_MIN: f64 = 1e-4;
    const PLAIN_MAX: f64 = 1e16;
    if !x.is_finite() {
        None
    } else if x == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&x.abs()) {
        Some(format!("{x}"))
    } else {
        Some(format!("{x:e}"))
    }
}

/// The attributes of one element, in writing order, with the element named
/// for error messages.
pub(crate) struct Attributes {
    element: String,
    list: Vec<(&'static str, String)>,
}

impl Attributes {
    pub(crate) fn new(element: impl Into<String>) -> Self {
        Self {
            element: element.into(),
            list: Vec::new(),
        }
    }

    pub(crate) fn text(&mut self, name: &'static str, value: impl fmt::Display) -> &mut Self {
        self.list.push((name, value.to_string()));
        self
    }

    /// Adds the attribute unless `value` is empty (an omitted optional string).
    fn text_if_any(&mut self, name: &'static str, value: &str) -> &mut Self {
        if !value.is_empty() {
            self.text(name, value);
        }
        self
    }

    fn boolean(&mut self, name: &'static str, value: bool) -> &mut Self {
        self.text(name, if value { "true" } else { "false" })
    }

    fn real(&mut self, name: &'static str, value: f64) -> Result<&mut Self, DescriptionError> {
        let text = format_real(value).ok_or_else(|| DescriptionError::NonFiniteReal {
            element: self.element.clone(),
            attribute: name,
            value,
        })?;
        Ok(self.text(name, text))
    }

    fn real_if_any(
        &mut self,
        name: &'static str,
        value: Option<f64>,
    ) -> Result<&mut Self, DescriptionError> {
        match value {
            Some(x) => self.real(name, x),
            None => Ok(self),
        }
    }

    /// Adds `name="value"` unless `value` equals the attribute's default.
    fn real_unless(
        &mut self,
        name: &'static str,
        value: f64,
        default: f64,
    ) -> Result<&mut Self, DescriptionError> {
        if value == default {
            Ok(self)
        } else {
            self.real(name, value)
        }
    }

    fn tag<'a>(&'a self, name: &'a str) -> BytesStart<'a> {
        BytesStart::new(name).with_attributes(self.list.iter().map(|(k, v)| (*k, v.as_str())))
    }
}

/// An indented XML document being written into memory.
pub(crate) struct XmlOut {
    writer: Writer<Vec<u8>>,
}

impl XmlOut {
    const INDENT: usize = 2;

    pub(crate) fn new() -> Self {
        Self {
            writer: Writer::new_with_indent(Vec::new(), b' ', Self::INDENT),
        }
    }

    pub(crate) fn declaration(&mut self) -> io::Result<()> {
        self.writer
            .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
    }

    pub(crate) fn raw(&mut self, event: Event<'_>) -> io::Result<()> {
        self.writer.write_event(event)
    }

    pub(crate) fn empty(&mut self, name: &str, attributes: &Attributes) -> io::Result<()> {
        self.writer.write_event(Event::Empty(attributes.tag(name)))
    }

    pub(crate) fn open(&mut self, name: &str, attributes: &Attributes) -> io::Result<()> {
        self.writer.write_event(Event::Start(attributes.tag(name)))
    }

    pub(crate) fn close(&mut self, name: &str) -> io::Result<()> {
        self.writer.write_event(Event::End(BytesEnd::new(name)))
    }

    /// `<name>text</name>` on one line, `text` escaped.
    pub(crate) fn text_element(
        &mut self,
        name: &str,
        attributes: &Attributes,
        text: &str,
    ) -> io::Result<()> {
        let element = self.writer.create_element(name).with_attributes(
            attributes
                .list
                .iter()
                .map(|(k, v)| (*k, v.as_str()))
                .collect::<Vec<_>>(),
        );
        element.write_text_content(BytesText::new(text))?;
        Ok(())
    }

    /// The document, ending with a newline.
    pub(crate) fn finish(self) -> io::Result<String> {
        let mut bytes = self.writer.into_inner();
        bytes.push(b'\n');
        String::from_utf8(bytes).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
    }
}

/// The `ModelStructure` lists as 1-based `ScalarVariable` indices (FMI 2.0
/// §2.2.8), each ascending.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelStructure {
    /// Every variable with `causality="output"`.
    pub outputs: Vec<usize>,
    /// Every variable with a `derivative` attribute (the exposed state
    /// derivatives; a Co-Simulation FMU need not expose any).
    pub derivatives: Vec<usize>,
    /// (1) outputs with `initial` approx or calculated, (2) calculated
    /// parameters, (3) the exposed states and state derivatives with `initial`
    /// approx or calculated; no duplicates.
    pub initial_unknowns: Vec<usize>,
}

impl ModelStructure {
    /// Derives the lists from the variables (in `ModelVariables` order).
    pub fn of(variables: &[Variable]) -> Result<Self, DescriptionError> {
        let outputs = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(position, _)| position + 1)
            .collect();
        let mut derivatives = Vec::new();
        let mut states = Vec::new();
        for (position, v) in variables.iter().enumerate() {
            if let Some(state) = derivative_index(variables, v)? {
                derivatives.push(position + 1);
                states.push(state);
            }
        }
        let is_unknown_at_start = |v: &Variable| {
            matches!(
                effective_initial(v),
                Some(Initial::Approx | Initial::Calculated)
            )
        };
        let initial_unknowns = variables
            .iter()
            .enumerate()
            .filter(|&(position, v)| {
                let index = position + 1;
                let listed_output = v.causality == Causality::Output && is_unknown_at_start(v);
                let calculated_parameter = v.causality == Causality::CalculatedParameter;
                let state_or_derivative = (derivatives.contains(&index) || states.contains(&index))
                    && is_unknown_at_start(v);
                listed_output || calculated_parameter || state_or_derivative
            })
            .map(|(position, _)| position + 1)
            .collect();
        Ok(Self {
            outputs,
            derivatives,
            initial_unknowns,
        })
    }
}

/// The 1-based index of the variable `v` is the derivative of, if any.
fn derivative_index(
    variables: &[Variable],
    v: &Variable,
) -> Result<Option<usize>, DescriptionError> {
    let Kind::Real {
        derivative_of: Some(target),
        ..
    } = v.kind
    else {
        return Ok(None);
    };
    variables
        .iter()
        .position(|w| w.vr == target)
        .map(|position| Some(position + 1))
        .ok_or(DescriptionError::UnknownDerivativeTarget {
            variable: v.name,
            vr: target,
        })
}

/// Writes the canonical `modelDescription.xml` of `info` with `guid`.
pub fn write_model_description(info: &ModelInfo, guid: &str) -> Result<String, DescriptionError> {
    check_references(info)?;
    let mut out = XmlOut::new();
    out.declaration()?;
    out.open("fmiModelDescription", &root_attributes(info, guid))?;
    out.empty("CoSimulation", &co_simulation_attributes(info))?;
    write_unit_definitions(&mut out, &info.used_units().collect::<Vec<_>>())?;
    write_type_definitions(&mut out, info)?;
    write_log_categories(&mut out, info)?;
    out.empty(
        "DefaultExperiment",
        &default_experiment_attributes(&info.default_experiment)?,
    )?;
    write_model_variables(&mut out, info.variables)?;
    write_model_structure(&mut out, &ModelStructure::of(info.variables)?)?;
    out.close("fmiModelDescription")?;
    Ok(out.finish()?)
}

/// Checks what the XML refers to by name: unique variable names, units and
/// display units defined (FMI 2.0 §2.2.2), enumeration types defined and
/// their start values among the items (§2.2.3). A table that passes cannot
/// produce a model description with a dangling reference.
fn check_references(info: &ModelInfo) -> Result<(), DescriptionError> {
    for (position, v) in info.variables.iter().enumerate() {
        if info.variables[..position].iter().any(|w| w.name == v.name) {
            return Err(DescriptionError::DuplicateName { variable: v.name });
        }
        match v.kind {
            Kind::Real {
                unit, display_unit, ..
            } => {
                let definition = match unit {
                    Some(unit) => Some(info.units.iter().find(|u| u.name == unit).ok_or(
                        DescriptionError::UndefinedUnit {
                            variable: v.name,
                            unit,
                        },
                    )?),
                    None => None,
                };
                if let Some(display_unit) = display_unit {
                    let defined = definition
                        .is_some_and(|u| u.display_units.iter().any(|d| d.name == display_unit));
                    if !defined {
                        return Err(DescriptionError::UndefinedDisplayUnit {
                            variable: v.name,
                            unit,
                            display_unit,
                        });
                    }
                }
            }
            Kind::Enumeration { type_name } => {
                let enumeration = info
                    .enumerations
                    .iter()
                    .find(|e| e.name == type_name)
                    .ok_or(DescriptionError::UndefinedEnumeration {
                        variable: v.name,
                        type_name,
                    })?;
                if let Some(Start::Enumeration(start)) = v.start {
                    let items = enumeration.items.len();
                    if !(1..=items).contains(&usize::try_from(start).unwrap_or(0)) {
                        return Err(DescriptionError::EnumerationStartOutOfRange {
                            variable: v.name,
                            start,
                            items,
                        });
                    }
                }
            }
            Kind::Integer { .. } | Kind::Boolean | Kind::String => {}
        }
    }
    Ok(())
}

fn root_attributes(info: &ModelInfo, guid: &str) -> Attributes {
    let mut a = Attributes::new("fmiModelDescription");
    a.text("fmiVersion", "2.0")
        .text("modelName", info.model_name)
        .text("guid", guid)
        .text_if_any("description", info.description)
        .text_if_any("author", info.author)
        .text_if_any("version", info.version)
        .text_if_any("copyright", info.copyright)
        .text_if_any("license", info.license)
        .text_if_any("generationTool", info.generation_tool)
        .text("variableNamingConvention", "structured")
        .text("numberOfEventIndicators", 0);
    a
}

fn co_simulation_attributes(info: &ModelInfo) -> Attributes {
    let c = &info.capabilities;
    let mut a = Attributes::new("CoSimulation");
    a.text("modelIdentifier", info.model_identifier)
        .boolean("needsExecutionTool", false)
        .boolean(
            "canHandleVariableCommunicationStepSize",
            c.can_handle_variable_communication_step_size,
        )
        .boolean("canInterpolateInputs", c.can_interpolate_inputs)
        .text("maxOutputDerivativeOrder", c.max_output_derivative_order)
        // The standard's own spelling.
        .boolean("canRunAsynchronuously", false)
        .boolean(
            "canBeInstantiatedOnlyOncePerProcess",
            c.can_be_instantiated_only_once_per_process,
        )
        .boolean(
            "canNotUseMemoryManagementFunctions",
            c.can_not_use_memory_management_functions,
        )
        .boolean("canGetAndSetFMUstate", c.can_get_and_set_fmu_state)
        .boolean("canSerializeFMUstate", c.can_serialize_fmu_state)
        .boolean(
            "providesDirectionalDerivative",
            c.provides_directional_derivative,
        );
    a
}

/// `<Unit>` with its `<BaseUnit>` (only the non-zero exponents; factor and
/// offset only where not 1 and 0) and `<DisplayUnit>`s (FMI 2.0 §2.2.2).
fn write_unit_definitions(
    out: &mut XmlOut,
    units: &[&UnitDefinition],
) -> Result<(), DescriptionError> {
    if units.is_empty() {
        return Ok(());
    }
    out.open("UnitDefinitions", &Attributes::new("UnitDefinitions"))?;
    for unit in units {
        let context = format!("unit `{}`", unit.name);
        let mut attributes = Attributes::new(context.clone());
        attributes.text("name", unit.name);
        out.open("Unit", &attributes)?;
        let b = &unit.base;
        let mut base = Attributes::new(context.clone());
        for (name, exponent) in base_exponents(b) {
            if exponent != 0 {
                base.text(name, exponent);
            }
        }
        base.real_unless("factor", b.factor, 1.0)?
            .real_unless("offset", b.offset, 0.0)?;
        out.empty("BaseUnit", &base)?;
        for display in unit.display_units {
            let mut d = Attributes::new(format!("{context}, display unit `{}`", display.name));
            d.text("name", display.name)
                .real_unless("factor", display.factor, 1.0)?
                .real_unless("offset", display.offset, 0.0)?;
            out.empty("DisplayUnit", &d)?;
        }
        out.close("Unit")?;
    }
    out.close("UnitDefinitions")?;
    Ok(())
}

/// The SI base-unit exponents under their `BaseUnit` attribute names.
pub fn base_exponents(b: &fmi2_export::variable::BaseUnit) -> [(&'static str, i32); 8] {
    [
        ("kg", b.kg),
        ("m", b.m),
        ("s", b.s),
        ("A", b.a),
        ("K", b.k),
        ("mol", b.mol),
        ("cd", b.cd),
        ("rad", b.rad),
    ]
}

/// One `<SimpleType>` with an `<Enumeration>` per enumeration type; items
/// numbered 1..=n in order (FMI 2.0 §2.2.3).
fn write_type_definitions(out: &mut XmlOut, info: &ModelInfo) -> Result<(), DescriptionError> {
    if info.enumerations.is_empty() {
        return Ok(());
    }
    out.open("TypeDefinitions", &Attributes::new("TypeDefinitions"))?;
    for e in info.enumerations {
        let mut simple = Attributes::new(format!("type `{}`", e.name));
        simple
            .text("name", e.name)
            .text_if_any("description", e.description);
        out.open("SimpleType", &simple)?;
        out.open("Enumeration", &Attributes::new("Enumeration"))?;
        for (value, item) in (1..).zip(e.items) {
            let mut a = Attributes::new("Item");
            a.text("name", item.name)
                .text("value", value)
                .text_if_any("description", item.description);
            out.empty("Item", &a)?;
        }
        out.close("Enumeration")?;
        out.close("SimpleType")?;
    }
    out.close("TypeDefinitions")?;
    Ok(())
}

fn write_log_categories(out: &mut XmlOut, info: &ModelInfo) -> Result<(), DescriptionError> {
    if info.log_categories.is_empty() {
        return Ok(());
    }
    out.open("LogCategories", &Attributes::new("LogCategories"))?;
    for c in info.log_categories {
        let mut a = Attributes::new("Category");
        a.text("name", c.name)
            .text_if_any("description", c.description);
        out.empty("Category", &a)?;
    }
    out.close("LogCategories")?;
    Ok(())
}

fn default_experiment_attributes(e: &DefaultExperiment) -> Result<Attributes, DescriptionError> {
    let mut a = Attributes::new("DefaultExperiment");
    a.real("startTime", e.start_time)?
        .real("stopTime", e.stop_time)?
        .real_if_any("tolerance", e.tolerance)?
        .real("stepSize", e.step_size)?;
    Ok(a)
}

fn write_model_variables(out: &mut XmlOut, variables: &[Variable]) -> Result<(), DescriptionError> {
    out.open("ModelVariables", &Attributes::new("ModelVariables"))?;
    for v in variables {
        let mut scalar = Attributes::new(format!("variable `{}`", v.name));
        scalar
            .text("name", v.name)
            .text("valueReference", v.vr)
            .text_if_any("description", v.description)
            .text("causality", v.causality.xml_name())
            .text("variability", v.variability.xml_name());
        if let Some(initial) = v.initial {
            scalar.text("initial", initial.xml_name());
        }
        out.open("ScalarVariable", &scalar)?;
        out.empty(v.kind.xml_name(), &type_attributes(variables, v)?)?;
        out.close("ScalarVariable")?;
    }
    out.close("ModelVariables")?;
    Ok(())
}

/// The attributes of the type element valid for the variable's type
/// (FMI 2.0 §2.2.7): Real `unit displayUnit min max start derivative`,
/// Integer `min max start`, Enumeration `declaredType start`, Boolean and
/// String `start`.
fn type_attributes(variables: &[Variable], v: &Variable) -> Result<Attributes, DescriptionError> {
    let mut a = Attributes::new(format!("variable `{}`", v.name));
    match v.kind {
        Kind::Real { min, max, .. } => {
            let (unit, display_unit) = v.kind.units();
            if let Some(unit) = unit {
                a.text("unit", unit);
            }
            if let Some(display_unit) = display_unit {
                a.text("displayUnit", display_unit);
            }
            a.real_if_any("min", min)?.real_if_any("max", max)?;
        }
        Kind::Integer { min, max } => {
            if let Some(min) = min {
                a.text("min", min);
            }
            if let Some(max) = max {
                a.text("max", max);
            }
        }
        Kind::Enumeration { type_name } => {
            a.text("declaredType", type_name);
        }
        Kind::Boolean | Kind::String => {}
    }
    match (v.kind, v.start) {
        (_, None) => {}
        (Kind::Real { .. }, Some(Start::Real(x))) => {
            a.real("start", x)?;
        }
        (Kind::Integer { .. }, Some(Start::Integer(i)))
        | (Kind::Enumeration { .. }, Some(Start::Enumeration(i))) => {
            a.text("start", i);
        }
        (Kind::Boolean, Some(Start::Boolean(b))) => {
            a.boolean("start", b);
        }
        (Kind::String, Some(Start::String(s))) => {
            a.text("start", s);
        }
        (_, Some(start)) => {
            return Err(DescriptionError::StartTypeMismatch {
                variable: v.name,
                start,
            })
        }
    }
    if let Some(state) = derivative_index(variables, v)? {
        a.text("derivative", state);
    }
    Ok(a)
}

fn write_model_structure(
    out: &mut XmlOut,
    structure: &ModelStructure,
) -> Result<(), DescriptionError> {
    out.open("ModelStructure", &Attributes::new("ModelStructure"))?;
    for (element, indices) in [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("InitialUnknowns", &structure.initial_unknowns),
    ] {
        // The XSD wants at least one Unknown in each list that is present.
        if indices.is_empty() {
            continue;
        }
        out.open(element, &Attributes::new(element))?;
        for index in indices {
            let mut a = Attributes::new("Unknown");
            a.text("index", index);
            out.empty("Unknown", &a)?;
        }
        out.close(element)?;
    }
    out.close("ModelStructure")?;
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use std::collections::BTreeMap;

    use quick_xml::events::Event;
    use quick_xml::Reader;

    use super::*;
    use fmi2_export::variable::{
        BaseUnit, CoSimulationCapabilities, DisplayUnit, EnumerationItem, EnumerationType,
        LogCategory, Variability,
    };

    const METRE: UnitDefinition = UnitDefinition {
        name: "m",
        base: BaseUnit {
            m: 1,
            ..BaseUnit::ONE
        },
        display_units: &[DisplayUnit {
            name: "mm",
            factor: 1000.0,
            offset: 0.0,
        }],
    };
    const NEWTON: UnitDefinition = UnitDefinition {
        name: "N",
        base: BaseUnit {
            kg: 1,
            m: 1,
            s: -2,
            ..BaseUnit::ONE
        },
        display_units: &[],
    };
    const CELSIUS: UnitDefinition = UnitDefinition {
        name: "degC",
        base: BaseUnit {
            k: 1,
            offset: 273.15,
            ..BaseUnit::ONE
        },
        display_units: &[],
    };
    const RATIO: UnitDefinition = UnitDefinition {
        name: "1",
        base: BaseUnit::ONE,
        display_units: &[],
    };

    const fn real(
        unit: Option<&'static str>,
        min: Option<f64>,
        derivative_of: Option<ValueReference>,
    ) -> Kind {
        Kind::Real {
            unit,
            display_unit: None,
            min,
            max: None,
            derivative_of,
        }
    }

    /// A small plant with value references that differ from the indices, so a
    /// writer that confuses the two fails. The numbers in comments are the
    /// 1-based `ScalarVariable` indices.
    pub(crate) const SAMPLE_VARIABLES: &[Variable] = &[
        // 1: a local continuous state, initial approx
        Variable {
            vr: 10,
            name: "body.position",
            description: "Position of the body",
            kind: Kind::Real {
                unit: Some("m"),
                display_unit: Some("mm"),
                min: Some(-1e-8),
                max: Some(2.5),
                derivative_of: None,
            },
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Approx),
            start: Some(Start::Real(0.5)),
        },
        // 2: output, exact, derivative of 1
        Variable {
            vr: 20,
            name: "body.velocity",
            description: "Velocity of the body",
            kind: real(None, None, Some(10)),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Exact),
            start: Some(Start::Real(0.0)),
        },
        // 3: output, initial omitted (so calculated), derivative of 2
        Variable {
            vr: 30,
            name: "body.acceleration",
            description: "Acceleration of the body",
            kind: real(None, None, Some(20)),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: None,
            start: None,
        },
        // 4
        Variable {
            vr: 40,
            name: "body.mass",
            description: "Mass of the body",
            kind: real(None, Some(0.0), None),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(Start::Real(2.0)),
        },
        // 5
        Variable {
            vr: 41,
            name: "body.weight",
            description: "Weight of the body",
            kind: real(Some("N"), None, None),
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Calculated),
            start: None,
        },
        // 6
        Variable {
            vr: 50,
            name: "drive.force",
            description: "Force on the body",
            kind: real(Some("N"), None, None),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            start: Some(Start::Real(0.0)),
        },
        // 7
        Variable {
            vr: 51,
            name: "drive.mode",
            description: "How the drive acts",
            kind: Kind::Enumeration {
                type_name: "DriveMode",
            },
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(Start::Enumeration(2)),
        },
        // 8
        Variable {
            vr: 52,
            name: "drive.enabled",
            description: "Whether the drive acts",
            kind: Kind::Boolean,
            causality: Causality::Parameter,
            variability: Variability::Tunable,
            initial: Some(Initial::Exact),
            start: Some(Start::Boolean(true)),
        },
        // 9
        Variable {
            vr: 53,
            name: "drive.steps",
            description: "Number of drive steps",
            kind: Kind::Integer {
                min: Some(1),
                max: Some(100),
            },
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(Start::Integer(10)),
        },
        // 10
        Variable {
            vr: 54,
            name: "drive.label",
            description: "A label with <markup> & \"quotes\"",
            kind: Kind::String,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(Start::String("a<b & 'c'")),
        },
        // 11: a discrete output, initial omitted (so calculated)
        Variable {
            vr: 60,
            name: "monitor.count",
            description: "Number of reversals",
            kind: Kind::Integer {
                min: None,
                max: None,
            },
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: None,
            start: None,
        },
        // 12
        Variable {
            vr: 61,
            name: "monitor.temperature",
            description: "Temperature of the drive",
            kind: real(Some("degC"), None, None),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
        },
        // 13
        Variable {
            vr: 62,
            name: "monitor.ratio",
            description: "Load ratio",
            kind: real(Some("1"), None, None),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
        },
    ];

    pub(crate) const SAMPLE: ModelInfo = ModelInfo {
        model_name: "Sample",
        model_identifier: "SampleId",
        description: "A body pushed by a drive",
        author: "FlexGear developers",
        version: "0.1.0",
        copyright: "",
        license: "MIT OR Apache-2.0",
        generation_tool: "flexgear tests",
        units: &[METRE, NEWTON, CELSIUS, RATIO],
        enumerations: &[EnumerationType {
            name: "DriveMode",
            description: "How the drive acts",
            items: &[
                EnumerationItem {
                    name: "off",
                    description: "No force",
                },
                EnumerationItem {
                    name: "push",
                    description: "Constant force",
                },
                EnumerationItem {
                    name: "pull",
                    description: "Opposite force",
                },
            ],
        }],
        log_categories: &[
            LogCategory {
                name: "logStatusError",
                description: "Errors",
            },
            LogCategory {
                name: "logAll",
                description: "Everything",
            },
        ],
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 0.001,
            tolerance: Some(1e-8),
        },
        capabilities: CoSimulationCapabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_input_derivative_order: 0,
            max_output_derivative_order: 1,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: false,
            provides_directional_derivative: false,
            can_be_instantiated_only_once_per_process: true,
            can_not_use_memory_management_functions: false,
        },
        variables: SAMPLE_VARIABLES,
    };

    const GUID: &str = "{01234567-89ab-cdef-0123-456789abcdef}";

    /// An element of the parsed document: its path from the root
    /// (`a/b/c`) and its attributes.
    #[derive(Debug)]
    pub(crate) struct Element {
        pub(crate) path: String,
        pub(crate) attributes: BTreeMap<String, String>,
    }

    /// Parses `xml` with quick-xml's reader (which checks that end tags match)
    /// into the list of its elements in document order.
    pub(crate) fn parse(xml: &str) -> Vec<Element> {
        let mut reader = Reader::from_str(xml);
        let mut stack: Vec<String> = Vec::new();
        let mut elements = Vec::new();
        loop {
            let event = reader.read_event().expect("well-formed XML");
            let (start, is_empty) = match &event {
                Event::Start(s) => (s, false),
                Event::Empty(s) => (s, true),
                Event::End(_) => {
                    stack.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = String::from_utf8(start.name().as_ref().to_vec()).unwrap();
            let attributes = start
                .attributes()
                .map(|a| {
                    let a = a.expect("well-formed attribute");
                    let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                    let value = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .expect("valid escapes")
                        .into_owned();
                    (key, value)
                })
                .collect();
            stack.push(name);
            elements.push(Element {
                path: stack.join("/"),
                attributes,
            });
            if is_empty {
                stack.pop();
            }
        }
        assert!(stack.is_empty(), "unclosed elements {stack:?}");
        elements
    }

    fn sample_xml() -> String {
        write_model_description(&SAMPLE, GUID).expect("the sample table is valid")
    }

    fn only<'a>(elements: &'a [Element], path: &str) -> &'a BTreeMap<String, String> {
        let found: Vec<_> = elements.iter().filter(|e| e.path == path).collect();
        assert_eq!(found.len(), 1, "exactly one {path}");
        &found[0].attributes
    }

    fn attrs(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    fn unknown_indices(elements: &[Element], list: &str) -> Vec<String> {
        let path = format!("fmiModelDescription/ModelStructure/{list}/Unknown");
        elements
            .iter()
            .filter(|e| e.path == path)
            .map(|e| e.attributes["index"].clone())
            .collect()
    }

    #[test]
    fn root_element_has_the_standard_attributes_and_no_date() {
        let xml = sample_xml();
        assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
        let elements = parse(&xml);
        assert_eq!(elements[0].path, "fmiModelDescription");
        assert_eq!(
            elements[0].attributes,
            attrs(&[
                ("fmiVersion", "2.0"),
                ("modelName", "Sample"),
                ("guid", GUID),
                ("description", "A body pushed by a drive"),
                ("author", "FlexGear developers"),
                ("version", "0.1.0"),
                ("license", "MIT OR Apache-2.0"),
                ("generationTool", "flexgear tests"),
                ("variableNamingConvention", "structured"),
                ("numberOfEventIndicators", "0"),
            ])
        );
    }

    #[test]
    fn children_follow_the_xsd_sequence() {
        let elements = parse(&sample_xml());
        let children: Vec<_> = elements
            .iter()
            .filter(|e| e.path.matches('/').count() == 1)
            .map(|e| e.path.trim_start_matches("fmiModelDescription/"))
            .collect();
        assert_eq!(
            children,
            [
                "CoSimulation",
                "UnitDefinitions",
                "TypeDefinitions",
                "LogCategories",
                "DefaultExperiment",
                "ModelVariables",
                "ModelStructure"
            ]
        );
    }

    #[test]
    fn co_simulation_element_carries_every_capability_flag() {
        let elements = parse(&sample_xml());
        assert_eq!(
            only(&elements, "fmiModelDescription/CoSimulation"),
            &attrs(&[
                ("modelIdentifier", "SampleId"),
                ("needsExecutionTool", "false"),
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canInterpolateInputs", "false"),
                ("maxOutputDerivativeOrder", "1"),
                ("canRunAsynchronuously", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "true"),
                ("canNotUseMemoryManagementFunctions", "false"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "false"),
                ("providesDirectionalDerivative", "false"),
            ])
        );
    }

    #[test]
    fn base_units_list_only_nonzero_exponents_and_nondefault_factor_offset() {
        let elements = parse(&sample_xml());
        let base: Vec<_> = elements
            .iter()
            .filter(|e| e.path == "fmiModelDescription/UnitDefinitions/Unit/BaseUnit")
            .map(|e| e.attributes.clone())
            .collect();
        assert_eq!(
            base,
            [
                attrs(&[("m", "1")]),
                attrs(&[("kg", "1"), ("m", "1"), ("s", "-2")]),
                attrs(&[("K", "1"), ("offset", "273.15")]),
                attrs(&[]),
            ]
        );
        assert_eq!(
            only(
                &elements,
                "fmiModelDescription/UnitDefinitions/Unit/DisplayUnit"
            ),
            &attrs(&[("name", "mm"), ("factor", "1000")])
        );
    }

    #[test]
    fn enumeration_items_are_numbered_from_one() {
        let elements = parse(&sample_xml());
        let items: Vec<_> = elements
            .iter()
            .filter(|e| e.path.ends_with("SimpleType/Enumeration/Item"))
            .map(|e| {
                (
                    e.attributes["name"].as_str(),
                    e.attributes["value"].as_str(),
                )
            })
            .collect();
        assert_eq!(items, [("off", "1"), ("push", "2"), ("pull", "3")]);
    }

    #[test]
    fn default_experiment_and_log_categories() {
        let elements = parse(&sample_xml());
        assert_eq!(
            only(&elements, "fmiModelDescription/DefaultExperiment"),
            &attrs(&[
                ("startTime", "0"),
                ("stopTime", "20"),
                ("tolerance", "1e-8"),
                ("stepSize", "0.001"),
            ])
        );
        let categories: Vec<_> = elements
            .iter()
            .filter(|e| e.path == "fmiModelDescription/LogCategories/Category")
            .map(|e| e.attributes["name"].as_str())
            .collect();
        assert_eq!(categories, ["logStatusError", "logAll"]);
    }

    #[test]
    fn each_type_element_gets_its_valid_attributes() {
        let elements = parse(&sample_xml());
        let types: Vec<_> = elements
            .iter()
            .filter(|e| {
                e.path
                    .starts_with("fmiModelDescription/ModelVariables/ScalarVariable/")
            })
            .map(|e| (e.path.rsplit('/').next().unwrap(), e.attributes.clone()))
            .collect();
        let expected = [
            (
                "Real",
                attrs(&[
                    ("unit", "m"),
                    ("displayUnit", "mm"),
                    ("min", "-1e-8"),
                    ("max", "2.5"),
                    ("start", "0.5"),
                ]),
            ),
            ("Real", attrs(&[("start", "0"), ("derivative", "1")])),
            ("Real", attrs(&[("derivative", "2")])),
            ("Real", attrs(&[("min", "0"), ("start", "2")])),
            ("Real", attrs(&[("unit", "N")])),
            ("Real", attrs(&[("unit", "N"), ("start", "0")])),
            (
                "Enumeration",
                attrs(&[("declaredType", "DriveMode"), ("start", "2")]),
            ),
            ("Boolean", attrs(&[("start", "true")])),
            (
                "Integer",
                attrs(&[("min", "1"), ("max", "100"), ("start", "10")]),
            ),
            ("String", attrs(&[("start", "a<b & 'c'")])),
            ("Integer", attrs(&[])),
            ("Real", attrs(&[("unit", "degC")])),
            ("Real", attrs(&[("unit", "1")])),
        ];
        assert_eq!(types.len(), expected.len());
        for (i, (got, want)) in types.iter().zip(&expected).enumerate() {
            assert_eq!(
                (got.0, &got.1),
                (want.0, &want.1),
                "variable {}",
                SAMPLE_VARIABLES[i].name
            );
        }
    }

    #[test]
    fn scalar_variables_state_causality_variability_and_declared_initial() {
        let elements = parse(&sample_xml());
        let scalars: Vec<_> = elements
            .iter()
            .filter(|e| e.path == "fmiModelDescription/ModelVariables/ScalarVariable")
            .collect();
        assert_eq!(
            scalars[2].attributes,
            attrs(&[
                ("name", "body.acceleration"),
                ("valueReference", "30"),
                ("description", "Acceleration of the body"),
                ("causality", "output"),
                ("variability", "continuous"),
            ])
        );
        assert_eq!(scalars[0].attributes["initial"], "approx");
        assert_eq!(
            scalars[9].attributes["description"],
            "A label with <markup> & \"quotes\""
        );
        let vrs: Vec<_> = scalars
            .iter()
            .map(|s| s.attributes["valueReference"].parse::<u32>().unwrap())
            .collect();
        let table: Vec<_> = SAMPLE_VARIABLES.iter().map(|v| v.vr).collect();
        assert_eq!(vrs, table, "ModelVariables in table order");
    }

    /// The lists worked out by hand from FMI 2.0 §2.2.8 for the sample (see
    /// the index comments on `SAMPLE_VARIABLES`).
    #[test]
    fn model_structure_follows_the_standard() {
        let elements = parse(&sample_xml());
        assert_eq!(unknown_indices(&elements, "Outputs"), ["2", "3", "11"]);
        assert_eq!(unknown_indices(&elements, "Derivatives"), ["2", "3"]);
        // 1: local state with initial approx; 3: calculated output and derivative;
        // 5: calculated parameter; 11: calculated discrete output. Not 2 (exact).
        assert_eq!(
            unknown_indices(&elements, "InitialUnknowns"),
            ["1", "3", "5", "11"]
        );
    }

    #[test]
    fn no_derivative_attribute_means_no_derivatives_element() {
        let variables: Vec<Variable> = SAMPLE_VARIABLES
            .iter()
            .map(|v| match v.kind {
                Kind::Real {
                    unit,
                    display_unit,
                    min,
                    max,
                    ..
                } => Variable {
                    kind: Kind::Real {
                        unit,
                        display_unit,
                        min,
                        max,
                        derivative_of: None,
                    },
                    ..*v
                },
                _ => *v,
            })
            .collect();
        let info = ModelInfo {
            variables: Vec::leak(variables),
            ..SAMPLE
        };
        let xml = write_model_description(&info, GUID).unwrap();
        assert!(!xml.contains("Derivatives"), "{xml}");
        // Without exposed states, the local approx variable 1 drops out.
        assert_eq!(
            unknown_indices(&parse(&xml), "InitialUnknowns"),
            ["3", "5", "11"]
        );
    }

    #[test]
    fn same_table_gives_identical_bytes_and_a_change_shows() {
        assert_eq!(sample_xml(), sample_xml());
        let mut variables = SAMPLE_VARIABLES.to_vec();
        variables[3].start = Some(Start::Real(2.5));
        let changed = ModelInfo {
            variables: Vec::leak(variables),
            ..SAMPLE
        };
        assert_ne!(
            write_model_description(&changed, GUID).unwrap(),
            sample_xml()
        );
    }

    #[test]
    fn bad_tables_are_refused_naming_the_variable() {
        assert_eq!(
            refusal(&sample_with(2, |v| v.kind = real(None, None, Some(999)))),
            "variable `body.acceleration`: `derivative_of` names value reference 999, which no variable has"
        );
        assert_eq!(
            refusal(&sample_with(3, |v| v.start = Some(Start::Real(f64::NAN)))),
            "variable `body.mass`: attribute `start` must be a finite number, got NaN"
        );
        let e = refusal(&sample_with(7, |v| v.start = Some(Start::Integer(1))));
        assert!(
            e.starts_with("variable `drive.enabled`: start value Integer(1)"),
            "{e}"
        );
    }

    /// The sample with one variable changed by `change`.
    fn sample_with(index: usize, change: impl FnOnce(&mut Variable)) -> ModelInfo {
        let mut variables = SAMPLE_VARIABLES.to_vec();
        change(&mut variables[index]);
        ModelInfo {
            variables: Vec::leak(variables),
            ..SAMPLE
        }
    }

    fn refusal(info: &ModelInfo) -> String {
        write_model_description(info, GUID).unwrap_err().to_string()
    }

    #[test]
    fn dangling_names_are_refused() {
        assert_eq!(
            refusal(&sample_with(1, |v| v.name = "body.position")),
            "variable `body.position`: the name is used twice"
        );
        assert_eq!(
            refusal(&sample_with(4, |v| v.kind = real(Some("kN"), None, None))),
            "variable `body.weight`: unit `kN` is not among the unit definitions"
        );
        let display = |unit, display_unit| Kind::Real {
            unit,
            display_unit: Some(display_unit),
            min: None,
            max: None,
            derivative_of: None,
        };
        assert_eq!(
            refusal(&sample_with(4, |v| v.kind = display(Some("N"), "mm"))),
            "variable `body.weight`: display unit `mm` is not a display unit of `N`"
        );
        assert_eq!(
            refusal(&sample_with(4, |v| v.kind = display(None, "mm"))),
            "variable `body.weight`: display unit `mm` needs a unit"
        );
        assert_eq!(
            refusal(&sample_with(6, |v| v.kind = Kind::Enumeration { type_name: "Gear" })),
            "variable `drive.mode`: enumeration type `Gear` is not among the type definitions"
        );
        for start in [0, 4, -1] {
            assert_eq!(
                refusal(&sample_with(6, |v| v.start = Some(Start::Enumeration(start)))),
                format!(
                    "variable `drive.mode`: enumeration start {start} is not an item value 1..=3"
                )
            );
        }
    }

    #[test]
    fn reals_round_trip_exactly_and_are_valid_xs_double() {
        let values = [
            0.0,
            -0.0,
            0.1,
            1e-8,
            -2.5e-5,
            1e-4,
            2.1e11,
            9.999999999999998e15,
            1e16,
            std::f64::consts::PI,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
        ];
        for x in values {
            let text = format_real(x).unwrap();
            let back: f64 = text.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x} written as {text}");
            // xs:double lexical space, finite part: sign, digits, '.', exponent.
            assert!(
                text.chars()
                    .all(|c| c.is_ascii_digit() || matches!(c, '-' | '.' | 'e')),
                "{text}"
            );
        }
        assert_eq!(format_real(1e-8).unwrap(), "1e-8");
        assert_eq!(format_real(0.001).unwrap(), "0.001");
        assert_eq!(format_real(f64::INFINITY), None);
        assert_eq!(format_real(f64::NAN), None);
    }
}
