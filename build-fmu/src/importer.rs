//! A small FMI 2.0 Co-Simulation importer for the smoke run: it loads a
//! `.fmu` as an importer does (FMI 2.0.4 §2.3: unzip the archive, read
//! `modelDescription.xml`, `dlopen` `binaries/linux64/<modelIdentifier>.so`)
//! and calls the `fmi2*` functions of §2.1 and §4 the default experiment
//! needs.
//!
//! Why not the `fmi` crate: its `fmi-sys` runs bindgen at build time, which
//! needs libclang, and a fresh machine (Rust toolchain and python3 only) has
//! none, so `cargo run -p build-fmu` would not build there. This is only the
//! part of an importer the smoke run needs (the description fields it reads,
//! the eight functions it calls), on `zip`, `fmi-schema` and `libloading`;
//! the `fmi` crate stays the independent importer of the tests, which check
//! that both record the same run.

use std::ffi::{c_int, CString};
use std::fs::File;
use std::path::{Path, PathBuf};

use fmi_schema::fmi2::{Fmi2ModelDescription, ScalarVariableElement};
use libloading::Library;

use fmi2_export::types::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2Real, fmi2Status, fmi2String,
    fmi2ValueReference, FMI2_FALSE, FMI2_TRUE,
};
use fmi2_testing::log_capture::{LogCapture, LogRecord};

/// The type element of a `ScalarVariable` (FMI 2.0.4 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// A `ScalarVariable`: what the smoke run needs of it.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: fmi2ValueReference,
    pub kind: VariableType,
    /// The `unit` attribute of its `<Real>` (FMI 2.0.4 §2.2.7), if any.
    pub unit: Option<String>,
}

/// A `DisplayUnit` of a `Unit` (FMI 2.0.4 §2.2.2): a value in `unit` shows
/// as `factor · value + offset` in `name`.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    /// The `Unit` it belongs to.
    pub unit: String,
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `DefaultExperiment` (FMI 2.0.4 §2.2.5); absent attributes are `None`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    pub tolerance: Option<f64>,
}

/// What the smoke run reads of `modelDescription.xml`.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub guid: String,
    /// `modelIdentifier` of the `CoSimulation` element.
    pub model_identifier: String,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
    /// Every `DisplayUnit` of the `UnitDefinitions`.
    pub display_units: Vec<DisplayUnit>,
}

impl ModelDescription {
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// `(variable name, unit)` of each Real variable that declares a unit.
type VariableUnits = Vec<(String, String)>;

/// The attributes fmi-schema 0.8 does not read (its `Real` has no `unit`,
/// though the XSD's `RealAttributes` do): each Real variable's `unit`, by
/// variable name, and the `DisplayUnit`s of `UnitDefinitions`.
fn units_of(xml: &str) -> Result<(VariableUnits, Vec<DisplayUnit>), String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut variable_units, mut display_units) = (Vec::new(), Vec::new());
    let (mut variable, mut unit): (Option<String>, Option<String>) = (None, None);
    loop {
        let tag = match reader.read_event() {
            Ok(Event::Start(tag)) | Ok(Event::Empty(tag)) => tag,
            Ok(Event::Eof) => return Ok((variable_units, display_units)),
            Ok(_) => continue,
            Err(e) => return Err(format!("not a valid FMI 2.0 model description: {e}")),
        };
        let attribute = |key: &str| -> Option<String> {
            tag.attributes()
                .flatten()
                .find(|a| a.key.as_ref() == key.as_bytes())
                .and_then(|a| {
                    a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .ok()
                        .map(|v| v.into_owned())
                })
        };
        let number = |key: &str, default: f64| -> Result<f64, String> {
            attribute(key).map_or(Ok(default), |text| {
                text.parse().map_err(|_| {
                    format!("not a valid FMI 2.0 model description: DisplayUnit {key}={text:?}")
                })
            })
        };
        match tag.name().as_ref() {
            b"ScalarVariable" => variable = attribute("name"),
            b"Real" => {
                if let (Some(name), Some(u)) = (&variable, attribute("unit")) {
                    variable_units.push((name.clone(), u));
                }
            }
            b"Unit" => unit = attribute("name"),
            b"DisplayUnit" => {
                if let (Some(unit), Some(name)) = (&unit, attribute("name")) {
                    display_units.push(DisplayUnit {
                        unit: unit.clone(),
                        name,
                        factor: number("factor", 1.0)?,
                        offset: number("offset", 0.0)?,
                    });
                }
            }
            _ => {}
        }
    }
}

/// Parses what [`ModelDescription`] holds from the text of
/// `modelDescription.xml`, with `fmi-schema` (the FMI 2.0 XSD as Rust types).
pub fn parse_model_description(xml: &str) -> Result<ModelDescription, String> {
    let parsed: Fmi2ModelDescription = fmi_schema::deserialize(xml)
        .map_err(|e| format!("not a valid FMI 2.0 model description: {e}"))?;
    let model_identifier = parsed
        .co_simulation
        .as_ref()
        .map(|cs| cs.model_identifier.clone())
        .ok_or("no <CoSimulation modelIdentifier=...>: not a Co-Simulation FMU")?;
    let (variable_units, display_units) = units_of(xml)?;
    let unit_of = |name: &str| {
        variable_units
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, u)| u.clone())
    };
    let variables = parsed
        .model_variables
        .variables
        .iter()
        .map(|v| ScalarVariable {
            name: v.name.clone(),
            value_reference: v.value_reference,
            unit: unit_of(&v.name),
            kind: match v.elem {
                ScalarVariableElement::Real(_) => VariableType::Real,
                ScalarVariableElement::Integer(_) => VariableType::Integer,
                ScalarVariableElement::Boolean(_) => VariableType::Boolean,
                ScalarVariableElement::String => VariableType::String,
                ScalarVariableElement::Enumeration => VariableType::Enumeration,
            },
        })
        .collect();
    Ok(ModelDescription {
        guid: parsed.guid,
        model_identifier,
        default_experiment: parsed.default_experiment.map(|e| DefaultExperiment {
            start_time: e.start_time,
            stop_time: e.stop_time,
            step_size: e.step_size,
            tolerance: e.tolerance,
        }),
        variables,
        display_units,
    })
}

// The function types of `fmi2FunctionTypes.h` (FMI 2.0.4 §2.1.5, §4.2.1,
// §4.2.2) this importer calls. Statuses are read as `c_int`: an
// out-of-range value in a Rust enum would be undefined behaviour.
type Instantiate = unsafe extern "C" fn(
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type SetupExperiment = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> c_int;
type ComponentCall = unsafe extern "C" fn(fmi2Component) -> c_int;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> c_int;
type GetReal =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> c_int;
type FreeInstance = unsafe extern "C" fn(fmi2Component);

/// `fmi2CoSimulation` of `fmi2Type`.
const FMI2_CO_SIMULATION: c_int = 1;

/// The resolved functions; valid while the [`Library`] they came from is loaded.
struct Functions {
    instantiate: Instantiate,
    setup_experiment: SetupExperiment,
    enter_initialization_mode: ComponentCall,
    exit_initialization_mode: ComponentCall,
    do_step: DoStep,
    get_real: GetReal,
    terminate: ComponentCall,
    free_instance: FreeInstance,
}

/// A loaded FMU: its description and its shared object.
pub struct Fmu {
    pub description: ModelDescription,
    /// The archive, for messages.
    path: PathBuf,
    functions: Functions,
    // Dropped in this order: the library is unloaded, then its file removed.
    _library: Library,
    unpacked: tempfile::TempDir,
}

impl Fmu {
    /// Unpacks the FMU at `path` into a temporary directory, parses its model
    /// description and loads its `binaries/linux64/<modelIdentifier>.so`.
    /// Errors name the archive and what failed.
    pub fn open(path: &Path) -> Result<Fmu, String> {
        let context = |what: String| format!("{}: {what}", path.display());
        let file = File::open(path).map_err(|e| context(format!("cannot open: {e}")))?;
        let mut archive =
            zip::ZipArchive::new(file).map_err(|e| context(format!("not a zip archive: {e}")))?;
        let xml = std::io::read_to_string(
            archive
                .by_name("modelDescription.xml")
                .map_err(|e| context(format!("modelDescription.xml: {e}")))?,
        )
        .map_err(|e| context(format!("cannot read modelDescription.xml: {e}")))?;
        let description = parse_model_description(&xml)
            .map_err(|e| context(format!("modelDescription.xml: {e}")))?;

        let unpacked = tempfile::Builder::new()
            .prefix("build-fmu-")
            .tempdir()
            .map_err(|e| context(format!("cannot create a temporary directory: {e}")))?;
        archive.extract(unpacked.path()).map_err(|e| {
            context(format!(
                "cannot unpack into {}: {e}",
                unpacked.path().display()
            ))
        })?;
        let binary = format!("binaries/linux64/{}.so", description.model_identifier);
        // SAFETY: loading runs the library's initializers; an FMU's shared
        // object is trusted code, as with every importer.
        let library = unsafe { Library::new(unpacked.path().join(&binary)) }
            .map_err(|e| context(format!("cannot load {binary}: {e}")))?;
        let functions = resolve(&library).map_err(|e| context(format!("{binary}: {e}")))?;
        Ok(Fmu {
            description,
            path: path.to_owned(),
            functions,
            _library: library,
            unpacked,
        })
    }

    /// `fmi2Instantiate` as Co-Simulation, not visible, logging on; the
    /// FMU's messages are recorded (see [`Instance::take_log`]).
    pub fn instantiate(&self, instance_name: &str) -> Result<Instance<'_>, String> {
        let context =
            |what: String| format!("{}: fmi2Instantiate failed: {what}", self.path.display());
        let name = CString::new(instance_name).map_err(|e| context(e.to_string()))?;
        let guid =
            CString::new(self.description.guid.as_str()).map_err(|e| context(e.to_string()))?;
        let resources = CString::new(file_uri(&self.unpacked.path().join("resources")))
            .map_err(|e| context(e.to_string()))?;
        let log = Box::new(LogCapture::new());
        // Boxed: the FMU may keep the pointer until fmi2FreeInstance (§2.1.5).
        let callbacks = Box::new(log.callbacks());
        // SAFETY: the strings and callbacks outlive the call; the callbacks
        // and their LogCapture live in the Instance, freed after the instance.
        let component = unsafe {
            (self.functions.instantiate)(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                FMI2_TRUE,
            )
        };
        let records = log.take();
        if component.is_null() {
            return Err(context(format!("it returned NULL{}", messages(&records))));
        }
        let mut instance = Instance {
            fmu: self,
            component,
            log: Vec::new(),
            capture: log,
            _callbacks: callbacks,
        };
        instance.keep(records);
        Ok(instance)
    }
}

/// Looks up the `fmi2*` functions the smoke run calls.
fn resolve(library: &Library) -> Result<Functions, String> {
    /// # Safety
    /// `T` must be the C type of the symbol `name`.
    unsafe fn symbol<T: Copy>(library: &Library, name: &str) -> Result<T, String> {
        // SAFETY: the caller names the symbol's type (fmi2FunctionTypes.h).
        unsafe { library.get::<T>(name.as_bytes()) }
            .map(|s| *s)
            .map_err(|e| format!("no function {name}: {e}"))
    }
    // SAFETY: each type transcribes the function's C prototype.
    unsafe {
        Ok(Functions {
            instantiate: symbol(library, "fmi2Instantiate")?,
            setup_experiment: symbol(library, "fmi2SetupExperiment")?,
            enter_initialization_mode: symbol(library, "fmi2EnterInitializationMode")?,
            exit_initialization_mode: symbol(library, "fmi2ExitInitializationMode")?,
            do_step: symbol(library, "fmi2DoStep")?,
            get_real: symbol(library, "fmi2GetReal")?,
            terminate: symbol(library, "fmi2Terminate")?,
            free_instance: symbol(library, "fmi2FreeInstance")?,
        })
    }
}

/// `file://` + the absolute path, bytes outside RFC 3986's unreserved set
/// and `/` percent-encoded.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &byte in path.as_os_str().as_encoded_bytes() {
        if byte.is_ascii_alphanumeric() || b"-._~/".contains(&byte) {
            uri.push(byte as char);
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

/// The name of a status the FMU returned.
fn status_name(raw: c_int) -> String {
    const NAMES: [&str; 6] = [
        "fmi2OK",
        "fmi2Warning",
        "fmi2Discard",
        "fmi2Error",
        "fmi2Fatal",
        "fmi2Pending",
    ];
    usize::try_from(raw)
        .ok()
        .and_then(|i| NAMES.get(i))
        .map_or_else(|| format!("the invalid status {raw}"), |s| s.to_string())
}

/// Warnings and worse; `fmi2OK` messages are dropped.
fn worth_reporting(record: &LogRecord) -> bool {
    record.status >= fmi2Status::Warning
}

/// The messages of the FMU's warnings and errors among `records`, as
/// `" (FMU: a; b)"`, or `""` if there are none.
fn messages(records: &[LogRecord]) -> String {
    let messages: Vec<&str> = records
        .iter()
        .filter(|r| worth_reporting(r))
        .map(|r| r.message.as_str())
        .collect();
    if messages.is_empty() {
        String::new()
    } else {
        format!(" (FMU: {})", messages.join("; "))
    }
}

/// An instantiated FMU; `Drop` calls `fmi2FreeInstance` (the borrow of
/// [`Fmu`] keeps the library loaded until then).
pub struct Instance<'a> {
    fmu: &'a Fmu,
    component: fmi2Component,
    /// The FMU's warnings and worse so far.
    log: Vec<LogRecord>,
    capture: Box<LogCapture>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Instance<'_> {
    /// Keeps the warnings and errors among `records`.
    fn keep(&mut self, records: Vec<LogRecord>) {
        self.log.extend(records.into_iter().filter(worth_reporting));
    }

    /// `Ok` for `fmi2OK` and `fmi2Warning`; otherwise an error naming the
    /// archive, `function`, the time `t`, the status and the FMU's messages.
    fn check(&mut self, function: &str, t: f64, status: c_int) -> Result<(), String> {
        let records = self.capture.take();
        let messages = messages(&records);
        self.keep(records);
        if status == fmi2Status::Ok as c_int || status == fmi2Status::Warning as c_int {
            return Ok(());
        }
        Err(format!(
            "{}: {function} at t = {t} returned {}{messages}",
            self.fmu.path.display(),
            status_name(status)
        ))
    }

    /// `fmi2SetupExperiment(tolerance, start, stop)`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), String> {
        let flag = |defined: bool| if defined { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: `component` is a live instance of these functions' library.
        let status = unsafe {
            (self.fmu.functions.setup_experiment)(
                self.component,
                flag(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                flag(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", start, status)
    }

    pub fn enter_initialization_mode(&mut self, t: f64) -> Result<(), String> {
        // SAFETY: as in `setup_experiment`.
        let status = unsafe { (self.fmu.functions.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", t, status)
    }

    pub fn exit_initialization_mode(&mut self, t: f64) -> Result<(), String> {
        // SAFETY: as in `setup_experiment`.
        let status = unsafe { (self.fmu.functions.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", t, status)
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: as in `setup_experiment`.
        let status = unsafe { (self.fmu.functions.do_step)(self.component, t, h, FMI2_TRUE) };
        self.check("fmi2DoStep", t, status)
    }

    /// `fmi2GetReal` of `vrs` into `values` (of the same length) at time `t`.
    pub fn get_real(
        &mut self,
        t: f64,
        vrs: &[fmi2ValueReference],
        values: &mut [f64],
    ) -> Result<(), String> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "fmi2GetReal: one value per reference"
        );
        // SAFETY: as in `setup_experiment`; both arrays hold `vrs.len()` items.
        let status = unsafe {
            (self.fmu.functions.get_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", t, status)
    }

    pub fn terminate(&mut self, t: f64) -> Result<(), String> {
        // SAFETY: as in `setup_experiment`.
        let status = unsafe { (self.fmu.functions.terminate)(self.component) };
        self.check("fmi2Terminate", t, status)
    }

    /// The FMU's warnings and errors logged so far, and forgets them.
    pub fn take_log(&mut self) -> Vec<LogRecord> {
        let records = self.capture.take();
        self.keep(records);
        std::mem::take(&mut self.log)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: `component` came from fmi2Instantiate and is freed once;
        // the callbacks and their LogCapture are dropped after this.
        unsafe { (self.fmu.functions.free_instance)(self.component) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{abc}">
  <CoSimulation modelIdentifier="Model" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="Real"/><Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit></UnitDefinitions>
  <DefaultExperiment startTime="0.5" stopTime="2" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="x &amp; y" valueReference="7" causality="output"><Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="1"><Integer start="3"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="2"><Boolean/></ScalarVariable>
    <ScalarVariable name="s" valueReference="3"><String start="a"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="4"><Enumeration declaredType="E"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_identifier_guid_experiment_and_variables() {
        let d = parse_model_description(XML).unwrap();
        assert_eq!(d.guid, "{abc}");
        assert_eq!(d.model_identifier, "Model");
        assert_eq!(
            d.default_experiment,
            Some(DefaultExperiment {
                start_time: Some(0.5),
                stop_time: Some(2.0),
                step_size: Some(1e-3),
                tolerance: None,
            })
        );
        let kinds: Vec<_> = d
            .variables
            .iter()
            .map(|v| (v.name.as_str(), v.value_reference, v.kind))
            .collect();
        assert_eq!(
            kinds,
            [
                ("x & y", 7, VariableType::Real),
                ("n", 1, VariableType::Integer),
                ("b", 2, VariableType::Boolean),
                ("s", 3, VariableType::String),
                ("e", 4, VariableType::Enumeration),
            ]
        );
        assert_eq!(d.variable("n").map(|v| v.value_reference), Some(1));
        assert_eq!(d.variable("m"), None);
        assert_eq!(d.variable("x & y").unwrap().unit.as_deref(), Some("rad"));
        assert_eq!(d.variable("n").unwrap().unit, None);
        assert_eq!(
            d.display_units,
            [DisplayUnit {
                unit: "rad".into(),
                name: "deg".into(),
                factor: 57.29577951308232,
                offset: 0.0
            }]
        );
    }

    #[test]
    fn bad_descriptions_are_refused_with_the_reason() {
        let refused =
            |from: &str, to: &str| parse_model_description(&XML.replace(from, to)).unwrap_err();
        let model_exchange_only = XML.replace(
            r#"<CoSimulation modelIdentifier="Model" canHandleVariableCommunicationStepSize="true"/>"#,
            "",
        );
        assert!(parse_model_description(&model_exchange_only)
            .unwrap_err()
            .contains("not a Co-Simulation FMU"));
        for (from, to) in [
            (r#"guid="{abc}""#, ""),
            (r#"valueReference="7""#, r#"valueReference="-7""#),
            (r#"stopTime="2""#, r#"stopTime="two""#),
            ("</ModelVariables>", ""),
        ] {
            assert!(
                refused(from, to).starts_with("not a valid FMI 2.0 model description: "),
                "{from} -> {to}"
            );
        }
    }

    #[test]
    fn file_uris_are_percent_encoded() {
        assert_eq!(
            file_uri(Path::new("/tmp/a b/ü_r-1.~")),
            "file:///tmp/a%20b/%C3%BC_r-1.~"
        );
    }

    #[test]
    fn statuses_are_named() {
        assert_eq!(status_name(fmi2Status::Discard as c_int), "fmi2Discard");
        assert_eq!(status_name(fmi2Status::Pending as c_int), "fmi2Pending");
        assert_eq!(status_name(-1), "the invalid status -1");
        assert_eq!(status_name(6), "the invalid status 6");
    }
}
