//! Writing a System Structure and Parameterization package (SSP 1.0, Modelica
//! Association, 2019): `SystemStructure.ssd` at the root of a zip archive and
//! the FMUs it names under `resources/` (SSP 1.0 §4.1).
//!
//! The system is data ([`SystemStructure`]): components, connections with an
//! optional linear transformation (SSP 1.0 §5.3.3, `ssc:LinearTransformation`:
//! `end = factor · start + offset`), inline parameter sets (§5.3.4,
//! `ssv:ParameterSet`) and the default experiment. The workspace ships two:
//! [`FLEXGEAR_ON_DECK`], FlexGear on DeckMotion's landing spot with the roll
//! sign of docs/DECK.md §1, `FlexGear.deck.roll = -DeckMotion.roll`, and
//! [`FLEXGEAR_LANDING_ON_DECK`], the free UAV of docs/LANDING.md landing on
//! that spot, with the seven deck quantities of docs/LANDING.md §2
//! (`deck.x = sway`, `deck.y = -heave`, `deck.roll = -roll` and their rates).

use std::path::Path;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// SSP 1.0 namespace of the system structure description (`ssd:`).
pub const SSD_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// SSP 1.0 namespace of the common elements (`ssc:`).
pub const SSC_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// SSP 1.0 namespace of parameter values (`ssv:`).
pub const SSV_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The MIME type of an FMU component (SSP 1.0 §5.3.2).
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";
/// The archive entry of the system structure (SSP 1.0 §4.1).
pub const SSD_ENTRY: &str = "SystemStructure.ssd";

/// A whole system: one `ssd:System` and its default experiment.
pub struct SystemStructure {
    /// The `name` of the structure description and of its system.
    pub name: &'static str,
    pub components: &'static [Component],
    pub connections: &'static [Connection],
    /// The name of the inline parameter sets of all components. Ecos collects
    /// sets by name over the components and applies one only when
    /// `init(parameter_set = name)` asks for it; libcosim applies them all.
    pub parameter_set: &'static str,
    /// `(startTime, stopTime)` of `ssd:DefaultExperiment`, in s.
    pub default_experiment: (f64, f64),
}

/// One FMU instance of the system.
pub struct Component {
    /// The instance name (`ssd:Component name`).
    pub name: &'static str,
    /// The `modelIdentifier` of the FMU; it is packed as `resources/<fmu>.fmu`.
    pub fmu: &'static str,
    pub connectors: &'static [Connector],
    /// Start values, bound as one inline `ssv:ParameterSet` named
    /// [`SystemStructure::parameter_set`].
    pub parameters: &'static [Parameter],
}

/// A connector of a component: an FMU input or output, all Real here.
pub struct Connector {
    /// The FMU variable name.
    pub name: &'static str,
    pub kind: ConnectorKind,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
}

impl ConnectorKind {
    fn as_str(self) -> &'static str {
        match self {
            Self::Input => "input",
            Self::Output => "output",
        }
    }
}

/// A parameter value of an inline parameter set.
pub struct Parameter {
    /// The FMU variable name.
    pub name: &'static str,
    pub value: ParameterValue,
}

/// A typed `ssv:` value: the kinds the shipped systems need. Bind FMI 2.0
/// Integers, not Enumerations: libcosim 0.0.6 and Ecos 0.7.2 ignore
/// Enumerations (`tests/python/test_coupling.py` checks an Integer binding
/// in both).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParameterValue {
    Integer(i64),
    Real(f64),
}

/// `start.start_connector → end.end_connector`, `end = factor · start + offset`.
pub struct Connection {
    pub start: (&'static str, &'static str),
    pub end: (&'static str, &'static str),
    pub factor: f64,
    pub offset: f64,
}

/// `reference.source = deck` (FlexGear's Integer value 2).
const REFERENCE_SOURCE_DECK: i64 = 2;

const fn input(name: &'static str) -> Connector {
    Connector {
        name,
        kind: ConnectorKind::Input,
    }
}

const fn output(name: &'static str) -> Connector {
    Connector {
        name,
        kind: ConnectorKind::Output,
    }
}

/// docs/DECK.md §1: FlexGear's roll is counter-clockwise seen from astern, the
/// ship's roll starboard down, so every roll quantity changes sign. The same
/// holds for the ship's heave (down) and the landing model's height (up).
const fn sign_flipped(from: &'static str, to: &'static str) -> Connection {
    Connection {
        start: ("deck", from),
        end: ("gear", to),
        factor: -1.0,
        offset: 0.0,
    }
}

/// A deck quantity whose sign both FMUs share (sway and the model's x are
/// both to starboard).
const fn same_sign(from: &'static str, to: &'static str) -> Connection {
    Connection {
        factor: 1.0,
        ..sign_flipped(from, to)
    }
}

/// FlexGear driven by DeckMotion's roll at the landing spot, over a 60 s
/// landing window (docs/DECK.md §4).
pub const FLEXGEAR_ON_DECK: SystemStructure = SystemStructure {
    name: "FlexGearOnDeck",
    components: &[
        Component {
            name: "gear",
            fmu: "FlexGear",
            connectors: &[
                input("deck.roll"),
                input("deck.rollRate"),
                input("deck.rollAcceleration"),
                output("fuselage.roll"),
                output("reference.roll"),
                output("control.error"),
                output("legR.stressRatio"),
                output("legL.stressRatio"),
            ],
            parameters: &[Parameter {
                name: "reference.source",
                value: ParameterValue::Integer(REFERENCE_SOURCE_DECK),
            }],
        },
        Component {
            name: "deck",
            fmu: "DeckMotion",
            connectors: &[
                output("roll"),
                output("rollRate"),
                output("rollAcceleration"),
            ],
            parameters: &[],
        },
    ],
    connections: &[
        sign_flipped("roll", "deck.roll"),
        sign_flipped("rollRate", "deck.rollRate"),
        sign_flipped("rollAcceleration", "deck.rollAcceleration"),
    ],
    parameter_set: "initialValues",
    default_experiment: (0.0, 60.0),
};

/// `reference.source = level` (FlexGearLanding's Integer value 0, its
/// default): the belt keeps the fuselage level while the deck rolls
/// (docs/LANDING.md §4, §8). Bound explicitly so that a user sees the switch
/// (2 makes the fuselage follow the deck's roll instead).
const REFERENCE_SOURCE_LEVEL: i64 = 0;

/// DeckMotion's `timeOffset` of the landing window \[s\]: the 5 s from
/// this time of the default sea (sea state 6, seed 1) in which the landing
/// of `examples/deck_landing.py` and `tests/python/test_landing_coupling.py`
/// is measured (docs/COUPLING_LANDING.md).
pub const LANDING_TIME_OFFSET: f64 = 100.0;

/// The landing model's deck inputs and the DeckMotion outputs they come from,
/// with the sign of docs/LANDING.md §2.
const LANDING_DECK_CONNECTIONS: &[Connection] = &[
    same_sign("sway", "deck.x"),
    sign_flipped("heave", "deck.y"),
    sign_flipped("roll", "deck.roll"),
    same_sign("swayRate", "deck.xRate"),
    sign_flipped("heaveRate", "deck.yRate"),
    sign_flipped("rollRate", "deck.rollRate"),
    sign_flipped("rollAcceleration", "deck.rollAcceleration"),
];

/// FlexGearLanding (a free UAV on two compliant legs) touching down on
/// DeckMotion's landing spot in the default sea state: the default landing of
/// docs/LANDING.md (0.05 m above the deck, sinking at 0.5 m/s, placed on the
/// deck pose the engines pass in initialization mode) over its default 5 s.
pub const FLEXGEAR_LANDING_ON_DECK: SystemStructure = SystemStructure {
    name: "FlexGearLandingOnDeck",
    components: &[
        Component {
            name: "gear",
            fmu: "FlexGearLanding",
            connectors: &[
                input("deck.x"),
                input("deck.y"),
                input("deck.roll"),
                input("deck.xRate"),
                input("deck.yRate"),
                input("deck.rollRate"),
                input("deck.rollAcceleration"),
                output("fuselage.x"),
                output("fuselage.y"),
                output("fuselage.roll"),
                output("fuselage.rollRelativeToDeck"),
                output("fuselage.deckClearance"),
                output("footR.normalForce"),
                output("footL.normalForce"),
                output("legR.stressRatio"),
                output("legL.stressRatio"),
                output("landing.touchdownTime"),
                output("landing.maxStressRatio"),
                output("landing.maxSlide"),
            ],
            parameters: &[Parameter {
                name: "reference.source",
                value: ParameterValue::Integer(REFERENCE_SOURCE_LEVEL),
            }],
        },
        Component {
            name: "deck",
            fmu: "DeckMotion",
            connectors: &[
                output("sway"),
                output("heave"),
                output("roll"),
                output("swayRate"),
                output("heaveRate"),
                output("rollRate"),
                output("rollAcceleration"),
            ],
            parameters: &[Parameter {
                name: "timeOffset",
                value: ParameterValue::Real(LANDING_TIME_OFFSET),
            }],
        },
    ],
    connections: LANDING_DECK_CONNECTIONS,
    parameter_set: "initialValues",
    default_experiment: (0.0, 5.0),
};

/// Every system `build-fmu` writes, one `<name>.ssp` each.
pub const SYSTEMS: [&SystemStructure; 2] = [&FLEXGEAR_ON_DECK, &FLEXGEAR_LANDING_ON_DECK];

impl SystemStructure {
    /// The component named `name`.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Every connection joins an output to an input of declared connectors, and
    /// every number written is finite.
    fn check(&self) -> Result<(), String> {
        let connector = |(element, name): (&str, &str), kind: ConnectorKind| {
            let component = self.component(element).ok_or_else(|| {
                format!("{}: connection names no component `{element}`", self.name)
            })?;
            match component.connectors.iter().find(|c| c.name == name) {
                Some(c) if c.kind == kind => Ok(()),
                Some(c) => Err(format!(
                    "{}: connector `{element}.{name}` is an {}, a connection needs an {}",
                    self.name,
                    c.kind.as_str(),
                    kind.as_str()
                )),
                None => Err(format!(
                    "{}: component `{element}` declares no connector `{name}`",
                    self.name
                )),
            }
        };
        for component in self.components {
            for parameter in component.parameters {
                if let ParameterValue::Real(v) = parameter.value {
                    if !v.is_finite() {
                        return Err(format!(
                            "{}: parameter `{}.{}` needs a finite value, got {v}",
                            self.name, component.name, parameter.name
                        ));
                    }
                }
            }
        }
        for connection in self.connections {
            connector(connection.start, ConnectorKind::Output)?;
            connector(connection.end, ConnectorKind::Input)?;
            if !(connection.factor.is_finite() && connection.offset.is_finite()) {
                return Err(format!(
                    "{}: the transformation of `{}.{}` needs a finite factor and offset",
                    self.name, connection.end.0, connection.end.1
                ));
            }
        }
        Ok(())
    }

    /// `SystemStructure.ssd`: the same system gives the same bytes.
    pub fn write_ssd(&self) -> Result<String, String> {
        self.check()?;
        let mut xml = SsdWriter::new();
        xml.write_ssd(self)
            .map_err(|e| format!("{}: cannot write the SSD: {e}", self.name))?;
        String::from_utf8(xml.writer.into_inner())
            .map_err(|e| format!("{}: SSD is not UTF-8: {e}", self.name))
    }

    /// Writes the `.ssp` archive `path`: the SSD and, for every component, the
    /// FMU `fmus(modelIdentifier)` returns as `resources/<Id>.fmu`.
    pub fn write_ssp(
        &self,
        path: &Path,
        fmus: impl Fn(&str) -> Result<Vec<u8>, String>,
    ) -> Result<(), String> {
        let ssd = self.write_ssd()?;
        let mut bytes = Vec::new();
        for component in self.components {
            bytes.push((
                format!("resources/{}.fmu", component.fmu),
                fmus(component.fmu)?,
            ));
        }
        let mut entries = vec![(SSD_ENTRY.to_owned(), ssd.as_bytes())];
        entries.extend(bytes.iter().map(|(name, b)| (name.clone(), b.as_slice())));
        crate::package::write_archive(path, &entries)
    }
}

type XmlResult = std::io::Result<()>;

/// quick-xml with the SSD's nesting as methods.
struct SsdWriter {
    writer: Writer<Vec<u8>>,
}

impl SsdWriter {
    fn new() -> Self {
        Self {
            writer: Writer::new_with_indent(Vec::new(), b' ', 2),
        }
    }

    fn open(&mut self, name: &str, attributes: &[(&str, &str)]) -> XmlResult {
        let tag = BytesStart::new(name).with_attributes(attributes.iter().copied());
        self.writer.write_event(Event::Start(tag))
    }

    fn empty(&mut self, name: &str, attributes: &[(&str, &str)]) -> XmlResult {
        let tag = BytesStart::new(name).with_attributes(attributes.iter().copied());
        self.writer.write_event(Event::Empty(tag))
    }

    fn close(&mut self, name: &str) -> XmlResult {
        self.writer.write_event(Event::End(BytesEnd::new(name)))
    }

    fn write_ssd(&mut self, system: &SystemStructure) -> XmlResult {
        self.writer
            .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        self.open(
            "ssd:SystemStructureDescription",
            &[
                ("xmlns:ssd", SSD_NAMESPACE),
                ("xmlns:ssc", SSC_NAMESPACE),
                ("xmlns:ssv", SSV_NAMESPACE),
                ("version", "1.0"),
                ("name", system.name),
            ],
        )?;
        self.open("ssd:System", &[("name", system.name)])?;
        self.open("ssd:Elements", &[])?;
        for component in system.components {
            self.write_component(component, system)?;
        }
        self.close("ssd:Elements")?;
        self.open("ssd:Connections", &[])?;
        for connection in system.connections {
            self.write_connection(connection)?;
        }
        self.close("ssd:Connections")?;
        self.close("ssd:System")?;
        let (start, stop) = system.default_experiment;
        self.empty(
            "ssd:DefaultExperiment",
            &[
                ("startTime", &start.to_string()),
                ("stopTime", &stop.to_string()),
            ],
        )?;
        self.close("ssd:SystemStructureDescription")
    }

    fn write_component(&mut self, component: &Component, system: &SystemStructure) -> XmlResult {
        let source = format!("resources/{}.fmu", component.fmu);
        self.open(
            "ssd:Component",
            &[
                ("name", component.name),
                ("type", FMU_TYPE),
                ("source", &source),
            ],
        )?;
        self.open("ssd:Connectors", &[])?;
        for connector in component.connectors {
            self.open(
                "ssd:Connector",
                &[("name", connector.name), ("kind", connector.kind.as_str())],
            )?;
            self.empty("ssc:Real", &[])?;
            self.close("ssd:Connector")?;
        }
        self.close("ssd:Connectors")?;
        if !component.parameters.is_empty() {
            self.write_parameter_binding(component, system.parameter_set)?;
        }
        self.close("ssd:Component")
    }

    fn write_parameter_binding(&mut self, component: &Component, set_name: &str) -> XmlResult {
        self.open("ssd:ParameterBindings", &[])?;
        self.open("ssd:ParameterBinding", &[])?;
        self.open("ssd:ParameterValues", &[])?;
        self.open(
            "ssv:ParameterSet",
            &[
                ("version", "1.0"),
                ("name", set_name),
                ("xmlns:ssv", SSV_NAMESPACE),
            ],
        )?;
        self.open("ssv:Parameters", &[])?;
        for parameter in component.parameters {
            self.open("ssv:Parameter", &[("name", parameter.name)])?;
            match parameter.value {
                ParameterValue::Integer(v) => {
                    self.empty("ssv:Integer", &[("value", &v.to_string())])?
                }
                ParameterValue::Real(v) => self.empty("ssv:Real", &[("value", &v.to_string())])?,
            }
            self.close("ssv:Parameter")?;
        }
        self.close("ssv:Parameters")?;
        self.close("ssv:ParameterSet")?;
        self.close("ssd:ParameterValues")?;
        self.close("ssd:ParameterBinding")?;
        self.close("ssd:ParameterBindings")
    }

    fn write_connection(&mut self, connection: &Connection) -> XmlResult {
        self.open(
            "ssd:Connection",
            &[
                ("startElement", connection.start.0),
                ("startConnector", connection.start.1),
                ("endElement", connection.end.0),
                ("endConnector", connection.end.1),
            ],
        )?;
        self.empty(
            "ssc:LinearTransformation",
            &[
                ("factor", &connection.factor.to_string()),
                ("offset", &connection.offset.to_string()),
            ],
        )?;
        self.close("ssd:Connection")
    }
}

#[cfg(test)]
mod tests {
    use std::io::Read;

    use fmi2_describe::committed::model_description_path;
    use fmi_schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariableElement};
    use quick_xml::events::Event;
    use quick_xml::Reader;

    use super::*;

    /// An element of a parsed SSD: its name, its attributes and its depth.
    #[derive(Debug)]
    struct Element {
        name: String,
        attributes: Vec<(String, String)>,
        depth: usize,
    }

    impl Element {
        fn get(&self, attribute: &str) -> Option<&str> {
            let found = self.attributes.iter().find(|(k, _)| k == attribute);
            found.map(|(_, v)| v.as_str())
        }
    }

    /// Every element of `xml` in document order, read with quick-xml's reader.
    fn elements(xml: &str) -> Vec<Element> {
        let mut reader = Reader::from_str(xml);
        let (mut out, mut depth) = (Vec::new(), 0);
        loop {
            let (tag, opens) = match reader.read_event().unwrap() {
                Event::Start(tag) => (tag, true),
                Event::Empty(tag) => (tag, false),
                Event::End(_) => {
                    depth -= 1;
                    continue;
                }
                Event::Eof => return out,
                _ => continue,
            };
            let attributes = tag
                .attributes()
                .map(|a| {
                    let a = a.unwrap();
                    let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                    let value = a.normalized_value(quick_xml::XmlVersion::Implicit1_0);
                    (key, value.unwrap().into_owned())
                })
                .collect();
            let name = String::from_utf8(tag.name().as_ref().to_vec()).unwrap();
            out.push(Element {
                name,
                attributes,
                depth,
            });
            depth += usize::from(opens);
        }
    }

    fn named<'a>(all: &'a [Element], name: &str) -> Vec<&'a Element> {
        all.iter().filter(|e| e.name == name).collect()
    }

    fn temp_path(name: &str) -> std::path::PathBuf {
        std::env::temp_dir().join(format!("build-fmu-ssp-{}-{name}", std::process::id()))
    }

    #[test]
    fn ssd_declares_the_ssp_1_0_namespaces_components_and_experiment() {
        let all = elements(&FLEXGEAR_ON_DECK.write_ssd().unwrap());
        let root = &all[0];
        assert_eq!(root.name, "ssd:SystemStructureDescription");
        assert_eq!(root.get("version"), Some("1.0"));
        assert_eq!(root.get("xmlns:ssd"), Some(SSD_NAMESPACE));
        assert_eq!(root.get("xmlns:ssc"), Some(SSC_NAMESPACE));
        assert_eq!(root.get("xmlns:ssv"), Some(SSV_NAMESPACE));
        assert_components_experiment_and_connectors(&all, "resources/FlexGear.fmu", "60", 11);
    }

    /// The two components (the gear from `gear_source`, then DeckMotion), one
    /// default experiment from 0 to `stop_time` as a child of the root, and
    /// `connectors` connectors, each carrying its type: one ssc:Real each.
    fn assert_components_experiment_and_connectors(
        all: &[Element],
        gear_source: &str,
        stop_time: &str,
        connectors: usize,
    ) {
        let components: Vec<_> = named(all, "ssd:Component")
            .iter()
            .map(|c| (c.get("name"), c.get("source"), c.get("type")))
            .collect();
        let fmu = Some(FMU_TYPE);
        assert_eq!(
            components,
            [
                (Some("gear"), Some(gear_source), fmu),
                (Some("deck"), Some("resources/DeckMotion.fmu"), fmu)
            ]
        );
        let experiment = named(all, "ssd:DefaultExperiment");
        assert_eq!(experiment.len(), 1);
        assert_eq!(experiment[0].depth, 1, "a child of the root");
        assert_eq!(experiment[0].get("startTime"), Some("0"));
        assert_eq!(experiment[0].get("stopTime"), Some(stop_time));
        assert_eq!(named(all, "ssd:Connector").len(), connectors);
        assert_eq!(named(all, "ssc:Real").len(), connectors);
    }

    /// docs/DECK.md §1: the three roll quantities go from deck to gear with
    /// factor -1, offset 0; nothing else is connected.
    #[test]
    fn connections_carry_the_documented_roll_sign() {
        let all = elements(&FLEXGEAR_ON_DECK.write_ssd().unwrap());
        let connections: Vec<_> = named(&all, "ssd:Connection")
            .iter()
            .map(|c| {
                [
                    "startElement",
                    "startConnector",
                    "endElement",
                    "endConnector",
                ]
                .map(|a| c.get(a).unwrap().to_owned())
                .join(" ")
            })
            .collect();
        assert_eq!(
            connections,
            [
                "deck roll gear deck.roll",
                "deck rollRate gear deck.rollRate",
                "deck rollAcceleration gear deck.rollAcceleration"
            ]
        );
        let transformations = named(&all, "ssc:LinearTransformation");
        assert_eq!(transformations.len(), 3);
        for t in transformations {
            assert_eq!((t.get("factor"), t.get("offset")), (Some("-1"), Some("0")));
        }
    }

    #[test]
    fn gear_binds_reference_source_deck_inline() {
        let all = elements(&FLEXGEAR_ON_DECK.write_ssd().unwrap());
        let sets = named(&all, "ssv:ParameterSet");
        assert_eq!(sets.len(), 1);
        assert_eq!(sets[0].get("xmlns:ssv"), Some(SSV_NAMESPACE));
        assert_eq!(sets[0].get("name"), Some(FLEXGEAR_ON_DECK.parameter_set));
        let at = all.iter().position(|e| e.name == "ssv:Parameter").unwrap();
        assert_eq!(all[at].get("name"), Some("reference.source"));
        assert_eq!(all[at + 1].name, "ssv:Integer");
        // FlexGear's committed description documents the Integer's values.
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let xml = std::fs::read_to_string(model_description_path(root, "FlexGear")).unwrap();
        let description: Fmi2ModelDescription = fmi_schema::deserialize(&xml).unwrap();
        let source = description
            .model_variable_by_name("reference.source")
            .unwrap();
        let value = all[at + 1].get("value").unwrap();
        assert!(
            source
                .description
                .as_deref()
                .unwrap()
                .contains(&format!("{value} deck")),
            "{:?}",
            source.description
        );
        // The binding sits inside the gear component.
        let gear = all
            .iter()
            .position(|e| e.get("name") == Some("gear"))
            .unwrap();
        let deck_component = all
            .iter()
            .position(|e| e.get("name") == Some("deck"))
            .unwrap();
        assert!(gear < at && at < deck_component);
    }

    /// Connectors and parameters name real variables of the committed model
    /// descriptions, with the causality the SSD gives them.
    #[test]
    fn connectors_and_parameters_are_variables_of_their_fmus() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let components = SYSTEMS.iter().flat_map(|s| s.components.iter());
        for component in components {
            let path = model_description_path(root, component.fmu);
            let xml = std::fs::read_to_string(&path).unwrap();
            let description: Fmi2ModelDescription = fmi_schema::deserialize(&xml).unwrap();
            let variable = |name: &str| {
                let found = description
                    .model_variables
                    .variables
                    .iter()
                    .find(|v| v.name == name);
                found.unwrap_or_else(|| panic!("{}: no variable `{name}`", component.fmu))
            };
            for connector in component.connectors {
                let v = variable(connector.name);
                let causality = match connector.kind {
                    ConnectorKind::Input => Causality::Input,
                    ConnectorKind::Output => Causality::Output,
                };
                assert_eq!(v.causality, causality, "{}", connector.name);
                assert!(
                    matches!(v.elem, ScalarVariableElement::Real(_)),
                    "{}",
                    connector.name
                );
            }
            for parameter in component.parameters {
                let v = variable(parameter.name);
                assert_eq!(v.causality, Causality::Parameter, "{}", parameter.name);
                // An SSP binds FMI 2.0 Integers; the OSP engines ignore
                // Enumerations, so a bound parameter must be an Integer.
                let fits = matches!(
                    (parameter.value, &v.elem),
                    (
                        ParameterValue::Integer(_),
                        ScalarVariableElement::Integer(_)
                    ) | (ParameterValue::Real(_), ScalarVariableElement::Real(_))
                );
                assert!(fits, "{} = {:?}", parameter.name, parameter.value);
            }
        }
    }

    #[test]
    fn archive_reads_back_with_the_ssd_at_the_root_and_fmus_in_resources() {
        let fake_fmu = |id: &str| Ok(format!("zip of {id}").into_bytes());
        let (a, b) = (temp_path("a.ssp"), temp_path("b.ssp"));
        FLEXGEAR_ON_DECK.write_ssp(&a, fake_fmu).unwrap();
        FLEXGEAR_ON_DECK.write_ssp(&b, fake_fmu).unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());

        let mut archive = zip::ZipArchive::new(std::fs::File::open(&a).unwrap()).unwrap();
        let names: Vec<_> = archive.file_names().map(str::to_owned).collect();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/FlexGear.fmu",
                "resources/DeckMotion.fmu"
            ]
        );
        let mut read = |name: &str| {
            let mut bytes = Vec::new();
            archive
                .by_name(name)
                .unwrap()
                .read_to_end(&mut bytes)
                .unwrap();
            bytes
        };
        let ssd = FLEXGEAR_ON_DECK.write_ssd().unwrap();
        assert_eq!(read(SSD_ENTRY), ssd.as_bytes());
        assert_eq!(read("resources/DeckMotion.fmu"), b"zip of DeckMotion");
        std::fs::remove_file(&a).unwrap();
        std::fs::remove_file(&b).unwrap();
    }

    /// The connections of an SSD as `start.connector -> end.connector factor
    /// offset`, in document order.
    fn connection_lines(all: &[Element]) -> Vec<String> {
        let at = |i: usize| &all[i];
        all.iter()
            .enumerate()
            .filter(|(_, e)| e.name == "ssd:Connection")
            .map(|(i, c)| {
                let t = at(i + 1);
                assert_eq!(t.name, "ssc:LinearTransformation", "inside its connection");
                assert_eq!(t.depth, c.depth + 1);
                format!(
                    "{}.{} -> {}.{} {} {}",
                    c.get("startElement").unwrap(),
                    c.get("startConnector").unwrap(),
                    c.get("endElement").unwrap(),
                    c.get("endConnector").unwrap(),
                    t.get("factor").unwrap(),
                    t.get("offset").unwrap()
                )
            })
            .collect()
    }

    #[test]
    fn landing_ssd_has_both_fmus_and_the_five_second_experiment() {
        let all = elements(&FLEXGEAR_LANDING_ON_DECK.write_ssd().unwrap());
        assert_eq!(all[0].get("name"), Some("FlexGearLandingOnDeck"));
        assert_eq!(all[0].get("version"), Some("1.0"));
        // docs/LANDING.md §7: the landing model's default experiment is 0-5 s.
        assert_components_experiment_and_connectors(&all, "resources/FlexGearLanding.fmu", "5", 26);
    }

    /// docs/LANDING.md §2: `deck.x = sway`, `deck.y = -heave`, `deck.roll =
    /// -roll`, the same for the rates and the roll acceleration. The table is
    /// written out here, not taken from the system.
    #[test]
    fn landing_connections_carry_the_documented_signs() {
        let all = elements(&FLEXGEAR_LANDING_ON_DECK.write_ssd().unwrap());
        assert_eq!(
            connection_lines(&all),
            [
                "deck.sway -> gear.deck.x 1 0",
                "deck.heave -> gear.deck.y -1 0",
                "deck.roll -> gear.deck.roll -1 0",
                "deck.swayRate -> gear.deck.xRate 1 0",
                "deck.heaveRate -> gear.deck.yRate -1 0",
                "deck.rollRate -> gear.deck.rollRate -1 0",
                "deck.rollAcceleration -> gear.deck.rollAcceleration -1 0",
            ]
        );
    }

    /// Every input of the landing model's deck (`deck.*` in its committed
    /// description) is connected, each once.
    #[test]
    fn landing_connects_every_deck_input_of_the_gear_once() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let path = model_description_path(root, "FlexGearLanding");
        let xml = std::fs::read_to_string(path).unwrap();
        let description: Fmi2ModelDescription = fmi_schema::deserialize(&xml).unwrap();
        let mut inputs: Vec<_> = description
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.name.starts_with("deck."))
            .map(|v| v.name.as_str())
            .collect();
        let mut connected: Vec<_> = FLEXGEAR_LANDING_ON_DECK
            .connections
            .iter()
            .map(|c| c.end.1)
            .collect();
        inputs.sort_unstable();
        connected.sort_unstable();
        assert_eq!(connected, inputs);
    }

    #[test]
    fn landing_binds_the_level_reference_and_the_sea_window() {
        let all = elements(&FLEXGEAR_LANDING_ON_DECK.write_ssd().unwrap());
        let sets = named(&all, "ssv:ParameterSet");
        assert_eq!(sets.len(), 2, "one inline set per component");
        for set in &sets {
            assert_eq!(set.get("name"), Some("initialValues"));
            assert_eq!(set.get("xmlns:ssv"), Some(SSV_NAMESPACE));
        }
        let bound: Vec<_> = all
            .iter()
            .enumerate()
            .filter(|(_, e)| e.name == "ssv:Parameter")
            .map(|(i, p)| {
                let value = &all[i + 1];
                (
                    p.get("name").unwrap(),
                    value.name.as_str(),
                    value.get("value").unwrap(),
                )
            })
            .collect();
        let offset = LANDING_TIME_OFFSET.to_string();
        assert_eq!(
            bound,
            [
                ("reference.source", "ssv:Integer", "0"),
                ("timeOffset", "ssv:Real", offset.as_str())
            ]
        );
        // FlexGearLanding's committed description names 0 as the level source.
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let path = model_description_path(root, "FlexGearLanding");
        let xml = std::fs::read_to_string(path).unwrap();
        let description: Fmi2ModelDescription = fmi_schema::deserialize(&xml).unwrap();
        let source = description
            .model_variable_by_name("reference.source")
            .unwrap();
        assert!(
            source.description.as_deref().unwrap().contains("0 level"),
            "{:?}",
            source.description
        );
        // Each binding sits inside its component: gear's before deck's.
        let position = |name: &str| all.iter().position(|e| e.get("name") == Some(name));
        let (gear, deck) = (position("gear").unwrap(), position("deck").unwrap());
        let (source_at, offset_at) = (
            position("reference.source").unwrap(),
            position("timeOffset").unwrap(),
        );
        assert!(gear < source_at && source_at < deck && deck < offset_at);
    }

    #[test]
    fn landing_archive_holds_the_ssd_and_both_fmus() {
        let fake_fmu = |id: &str| Ok(format!("zip of {id}").into_bytes());
        let path = temp_path("landing.ssp");
        FLEXGEAR_LANDING_ON_DECK.write_ssp(&path, fake_fmu).unwrap();
        let mut archive = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let names: Vec<_> = archive.file_names().map(str::to_owned).collect();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/FlexGearLanding.fmu",
                "resources/DeckMotion.fmu"
            ]
        );
        let mut read = |name: &str| {
            let mut bytes = Vec::new();
            let mut entry = archive.by_name(name).unwrap();
            entry.read_to_end(&mut bytes).unwrap();
            bytes
        };
        let ssd = FLEXGEAR_LANDING_ON_DECK.write_ssd().unwrap();
        assert_eq!(read(SSD_ENTRY), ssd.as_bytes());
        assert_eq!(
            read("resources/FlexGearLanding.fmu"),
            b"zip of FlexGearLanding"
        );
        std::fs::remove_file(&path).unwrap();
    }

    #[test]
    fn systems_have_distinct_names() {
        let mut names: Vec<_> = SYSTEMS.iter().map(|s| s.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SYSTEMS.len());
    }

    #[test]
    fn a_parameter_that_is_not_finite_is_refused_by_name() {
        let deck = Component {
            parameters: Box::leak(Box::new([Parameter {
                name: "timeOffset",
                value: ParameterValue::Real(f64::INFINITY),
            }])),
            ..FLEXGEAR_LANDING_ON_DECK.components[1]
        };
        let gear = Component {
            ..FLEXGEAR_LANDING_ON_DECK.components[0]
        };
        let system = SystemStructure {
            components: Box::leak(Box::new([gear, deck])),
            ..FLEXGEAR_LANDING_ON_DECK
        };
        assert_eq!(
            system.write_ssd().unwrap_err(),
            "FlexGearLandingOnDeck: parameter `deck.timeOffset` needs a finite value, got inf"
        );
    }

    /// One bad connection each, as `'static` data like the shipped system.
    const BAD_CONNECTIONS: [(Connection, &str); 4] = [
        (
            sign_flipped("pitch", "deck.roll"),
            "component `deck` declares no connector `pitch`",
        ),
        (
            Connection {
                start: ("ship", "roll"),
                ..sign_flipped("roll", "deck.roll")
            },
            "connection names no component `ship`",
        ),
        (
            sign_flipped("roll", "fuselage.roll"),
            "connector `gear.fuselage.roll` is an output, a connection needs an input",
        ),
        (
            Connection {
                factor: f64::NAN,
                ..sign_flipped("roll", "deck.roll")
            },
            "the transformation of `gear.deck.roll` needs a finite factor and offset",
        ),
    ];

    #[test]
    fn bad_systems_are_refused_by_name() {
        for (connection, message) in BAD_CONNECTIONS {
            let system = SystemStructure {
                connections: Box::leak(Box::new([connection])),
                ..FLEXGEAR_ON_DECK
            };
            let e = system.write_ssd().unwrap_err();
            assert_eq!(e, format!("FlexGearOnDeck: {message}"));
        }
    }
}
