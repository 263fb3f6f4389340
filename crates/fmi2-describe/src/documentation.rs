//! `documentation/index.html` of an FMU (FMI 2.0.4 §2.2.1, "documentation"):
//! the model's own prose (what it is, its equations, its assumptions) around
//! tables generated from the same [`ModelInfo`] as `modelDescription.xml`, so
//! the documented variables, units and defaults are the ones in the binary.

use quick_xml::events::{BytesText, Event};

use super::model_description::{base_exponents, format_real, Attributes, DescriptionError, XmlOut};
use fmi2_export::variable::{Kind, ModelInfo, Start, UnitDefinition, Variable};

/// The prose a model supplies, as HTML fragments written as they are (they
/// come from the model's source, not from users).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelDocumentation {
    /// What the model is and what it is for.
    pub overview_html: &'static str,
    /// Its equations in brief.
    pub equations_html: &'static str,
    /// The assumptions and limits of validity.
    pub assumptions_html: &'static str,
}

/// Minimal styling, inline so the page has no other file to load.
const STYLE: &str = "body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em}\
table{border-collapse:collapse;margin:1em 0}\
th,td{border:1px solid #bbb;padding:0.2em 0.5em;text-align:left;vertical-align:top}\
th{background:#eee}code{font-size:95%}";

/// Writes the HTML page of the FMU described by `info` (with its `guid`).
pub fn write_documentation(
    info: &ModelInfo,
    guid: &str,
    prose: &ModelDocumentation,
) -> Result<String, DescriptionError> {
    let mut out = XmlOut::new();
    out.raw(Event::DocType(BytesText::from_escaped("html")))?;
    let mut html = Attributes::new("html");
    html.text("lang", "en");
    out.open("html", &html)?;
    out.open("head", &none())?;
    let mut meta = Attributes::new("meta");
    meta.text("charset", "utf-8");
    out.empty("meta", &meta)?;
    out.text_element("title", &none(), info.model_name)?;
    out.text_element("style", &none(), STYLE)?;
    out.close("head")?;
    out.open("body", &none())?;
    out.text_element("h1", &none(), info.model_name)?;
    out.text_element("p", &none(), info.description)?;
    write_table(&mut out, &["", ""], &about_rows(info, guid))?;
    section(&mut out, "Overview", prose.overview_html)?;
    section(&mut out, "Equations", prose.equations_html)?;
    out.text_element("h2", &none(), "Variables")?;
    write_table(
        &mut out,
        &[
            "Name",
            "Value reference",
            "Causality",
            "Variability",
            "Type",
            "Start",
            "Unit",
            "Min",
            "Max",
            "Description",
        ],
        &info
            .variables
            .iter()
            .map(|v| variable_row(info, v))
            .collect::<Vec<_>>(),
    )?;
    out.text_element("h2", &none(), "Units")?;
    write_table(
        &mut out,
        &["Unit", "In SI base units", "Display units"],
        &info.used_units().map(unit_row).collect::<Vec<_>>(),
    )?;
    if !info.enumerations.is_empty() {
        out.text_element("h2", &none(), "Enumeration types")?;
        let rows: Vec<_> = info
            .enumerations
            .iter()
            .flat_map(|e| {
                (1..).zip(e.items).map(move |(value, item)| {
                    vec![
                        e.name.to_owned(),
                        value.to_string(),
                        item.name.to_owned(),
                        item.description.to_owned(),
                    ]
                })
            })
            .collect();
        write_table(&mut out, &["Type", "Value", "Item", "Meaning"], &rows)?;
    }
    out.text_element("h2", &none(), "Default experiment and logging")?;
    write_table(&mut out, &["", ""], &experiment_rows(info))?;
    section(&mut out, "Assumptions", prose.assumptions_html)?;
    out.close("body")?;
    out.close("html")?;
    Ok(out.finish()?)
}

fn none() -> Attributes {
    Attributes::new("html")
}

/// `<h2>title</h2>` followed by the model's HTML fragment.
fn section(out: &mut XmlOut, title: &str, html: &str) -> Result<(), DescriptionError> {
    out.text_element("h2", &none(), title)?;
    out.raw(Event::Text(BytesText::from_escaped(html)))?;
    Ok(())
}

/// A table whose cells are text (escaped); a header of empty strings is left out.
fn write_table(
    out: &mut XmlOut,
    header: &[&str],
    rows: &[Vec<String>],
) -> Result<(), DescriptionError> {
    out.open("table", &none())?;
    if header.iter().any(|h| !h.is_empty()) {
        out.open("tr", &none())?;
        for h in header {
            out.text_element("th", &none(), h)?;
        }
        out.close("tr")?;
    }
    for row in rows {
        out.open("tr", &none())?;
        for cell in row {
            out.text_element("td", &none(), cell)?;
        }
        out.close("tr")?;
    }
    out.close("table")?;
    Ok(())
}

fn about_rows(info: &ModelInfo, guid: &str) -> Vec<Vec<String>> {
    [
        ("Interface", "FMI 2.0 Co-Simulation".to_owned()),
        ("Model identifier", info.model_identifier.to_owned()),
        ("Version", info.version.to_owned()),
        ("Author", info.author.to_owned()),
        ("License", info.license.to_owned()),
        ("Copyright", info.copyright.to_owned()),
        ("GUID", guid.to_owned()),
        ("Generated by", info.generation_tool.to_owned()),
    ]
    .into_iter()
    .filter(|(_, value)| !value.is_empty())
    .map(|(key, value)| vec![key.to_owned(), value])
    .collect()
}

fn experiment_rows(info: &ModelInfo) -> Vec<Vec<String>> {
    let e = &info.default_experiment;
    let mut rows = vec![
        vec!["Start time [s]".to_owned(), real(e.start_time)],
        vec!["Stop time [s]".to_owned(), real(e.stop_time)],
        vec!["Communication step [s]".to_owned(), real(e.step_size)],
    ];
    if let Some(tolerance) = e.tolerance {
        rows.push(vec!["Relative tolerance".to_owned(), real(tolerance)]);
    }
    let categories: Vec<_> = info.log_categories.iter().map(|c| c.name).collect();
    rows.push(vec![
        "Log categories (fmi2SetDebugLogging)".to_owned(),
        categories.join(", "),
    ]);
    rows
}

/// A real for reading; non-finite values cannot reach a valid model
/// description, but the page still shows them as they are.
fn real(x: f64) -> String {
    format_real(x).unwrap_or_else(|| x.to_string())
}

fn optional_real(x: Option<f64>) -> String {
    x.map(real).unwrap_or_default()
}

fn optional_integer(x: Option<i32>) -> String {
    x.map(|i| i.to_string()).unwrap_or_default()
}

fn variable_row(info: &ModelInfo, v: &Variable) -> Vec<String> {
    let (type_name, unit, min, max) = match v.kind {
        Kind::Real { min, max, .. } => {
            let unit = match v.kind.units() {
                (Some(u), Some(d)) => format!("{u} (shown in {d})"),
                (Some(u), None) => u.to_owned(),
                (None, _) => String::new(),
            };
            (
                "Real".to_owned(),
                unit,
                optional_real(min),
                optional_real(max),
            )
        }
        Kind::Integer { min, max } => (
            "Integer".to_owned(),
            String::new(),
            optional_integer(min),
            optional_integer(max),
        ),
        Kind::Enumeration { type_name } => {
            (type_name.to_owned(), String::new(), "".into(), "".into())
        }
        Kind::Boolean | Kind::String => (
            v.kind.xml_name().to_owned(),
            String::new(),
            String::new(),
            String::new(),
        ),
    };
    vec![
        v.name.to_owned(),
        v.vr.to_string(),
        v.causality.xml_name().to_owned(),
        v.variability.xml_name().to_owned(),
        type_name,
        v.start.map(|s| start_text(info, v, s)).unwrap_or_default(),
        unit,
        min,
        max,
        v.description.to_owned(),
    ]
}

/// A start value as a reader wants it: enumeration values with their item name.
fn start_text(info: &ModelInfo, v: &Variable, start: Start) -> String {
    match start {
        Start::Real(x) => real(x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => format!("\"{s}\""),
        Start::Enumeration(i) => {
            let item = match v.kind {
                Kind::Enumeration { type_name } => info
                    .enumerations
                    .iter()
                    .find(|e| e.name == type_name)
                    .and_then(|e| usize::try_from(i - 1).ok().and_then(|k| e.items.get(k))),
                _ => None,
            };
            match item {
                Some(item) => format!("{i} ({})", item.name),
                None => i.to_string(),
            }
        }
    }
}

/// `kg m^2 s^-2`-style base-unit expression, then the display units as
/// `deg: value in deg = 57.29... * value in rad`.
fn unit_row(unit: &UnitDefinition) -> Vec<String> {
    let b = &unit.base;
    let powers: Vec<String> = base_exponents(b)
        .into_iter()
        .filter(|&(_, exponent)| exponent != 0)
        .map(|(name, exponent)| match exponent {
            1 => name.to_owned(),
            _ => format!("{name}^{exponent}"),
        })
        .collect();
    let mut base = if powers.is_empty() {
        "1".to_owned()
    } else {
        powers.join(" ")
    };
    if b.factor != 1.0 || b.offset != 0.0 {
        base = format!(
            "{base}; value in {base} = {} * value in {} + {}",
            real(b.factor),
            unit.name,
            real(b.offset)
        );
    }
    let display: Vec<String> = unit
        .display_units
        .iter()
        .map(|d| {
            let mut text = format!(
                "{}: value in {} = {} * value in {}",
                d.name,
                d.name,
                real(d.factor),
                unit.name
            );
            if d.offset != 0.0 {
                text.push_str(&format!(" + {}", real(d.offset)));
            }
            text
        })
        .collect();
    vec![unit.name.to_owned(), base, display.join("; ")]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::tests::{parse, SAMPLE, SAMPLE_VARIABLES};

    const PROSE: ModelDocumentation = ModelDocumentation {
        overview_html: "<p>A body on a <em>drive</em>.</p>",
        equations_html: "<p><code>m a = F</code></p>",
        assumptions_html: "<ul><li>No friction.</li></ul>",
    };

    fn page() -> String {
        write_documentation(&SAMPLE, "{guid}", &PROSE).expect("sample is valid")
    }

    /// The text of every `<td>` of each table row, in order.
    fn rows(html: &str) -> Vec<Vec<String>> {
        let mut reader = quick_xml::Reader::from_str(html);
        let (mut rows, mut in_cell) = (Vec::new(), false);
        loop {
            match reader.read_event().expect("well-formed page") {
                Event::Start(s) if s.name().as_ref() == b"tr" => rows.push(Vec::new()),
                Event::Start(s) if s.name().as_ref() == b"td" => {
                    in_cell = true;
                    rows.last_mut().unwrap().push(String::new());
                }
                Event::End(e) if e.name().as_ref() == b"td" => in_cell = false,
                Event::Text(t) if in_cell => {
                    let cell = rows.last_mut().unwrap().last_mut().unwrap();
                    cell.push_str(&t.decode().unwrap());
                }
                Event::GeneralRef(r) if in_cell => {
                    let entity = String::from_utf8(r.to_vec()).unwrap();
                    let text = quick_xml::escape::resolve_predefined_entity(&entity).unwrap();
                    rows.last_mut().unwrap().last_mut().unwrap().push_str(text);
                }
                Event::Eof => break,
                _ => {}
            }
        }
        rows
    }

    #[test]
    fn page_is_well_formed_html_with_the_prose_in_order() {
        let html = page();
        assert!(html.starts_with("<!DOCTYPE html>\n<html lang=\"en\">"));
        let elements = parse(&html);
        assert_eq!(elements[0].path, "html");
        let overview = html.find(PROSE.overview_html).expect("overview verbatim");
        let equations = html.find(PROSE.equations_html).expect("equations verbatim");
        let variables = html.find("<h2>Variables</h2>").unwrap();
        let assumptions = html
            .find(PROSE.assumptions_html)
            .expect("assumptions verbatim");
        assert!(overview < equations && equations < variables && variables < assumptions);
    }

    #[test]
    fn variable_table_has_one_row_per_variable_with_its_metadata() {
        let rows = rows(&page());
        let variable_rows: Vec<_> = rows
            .iter()
            .filter(|r| r.len() == 10 && SAMPLE_VARIABLES.iter().any(|v| v.name == r[0]))
            .collect();
        assert_eq!(variable_rows.len(), SAMPLE_VARIABLES.len());
        assert_eq!(
            variable_rows[0],
            &[
                "body.position",
                "10",
                "local",
                "continuous",
                "Real",
                "0.5",
                "m (shown in mm)",
                "-1e-8",
                "2.5",
                "Position of the body"
            ]
        );
        assert_eq!(variable_rows[6][4..6], ["DriveMode", "2 (push)"]);
        assert_eq!(variable_rows[9][5], "\"a<b & 'c'\"");
        assert_eq!(variable_rows[9][9], "A label with <markup> & \"quotes\"");
    }

    #[test]
    fn unit_table_states_si_exponents_and_conversions() {
        let rows = rows(&page());
        let unit = |name: &str| rows.iter().find(|r| r.len() == 3 && r[0] == name).unwrap();
        assert_eq!(unit("m")[1..], ["m", "mm: value in mm = 1000 * value in m"]);
        assert_eq!(unit("N")[1], "kg m s^-2");
        assert_eq!(
            unit("degC")[1],
            "K; value in K = 1 * value in degC + 273.15"
        );
        assert_eq!(unit("1")[1], "1");
    }

    #[test]
    fn about_and_experiment_tables_come_from_the_model_info() {
        let rows = rows(&page());
        let row = |key: &str| rows.iter().find(|r| r.first().is_some_and(|k| k == key));
        let value = |key: &str| &row(key).unwrap()[1];
        assert_eq!(value("GUID"), "{guid}");
        assert_eq!(value("Model identifier"), "SampleId");
        assert_eq!(value("Stop time [s]"), "20");
        assert_eq!(value("Communication step [s]"), "0.001");
        assert_eq!(
            value("Log categories (fmi2SetDebugLogging)"),
            "logStatusError, logAll"
        );
        assert!(row("Copyright").is_none(), "empty copyright left out");
    }

    #[test]
    fn same_input_gives_identical_page() {
        assert_eq!(page(), page());
    }
}
