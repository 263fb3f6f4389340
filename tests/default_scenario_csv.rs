//! The CSV of `examples/default_scenario.rs` speaks FlexGear.fmu's language:
//! each column is headed with an FMU variable's name and that variable's
//! unit, as the committed `modelDescription/FlexGear/modelDescription.xml`
//! (written from `crates/flexgear-fmu/src/variables.rs` and checked against
//! it by that crate's `tests/model_description.rs`) declares them.

#[path = "../examples/default_scenario.rs"]
#[allow(dead_code)]
mod default_scenario;

/// The FMU's model description, as committed.
const MODEL_DESCRIPTION: &str = include_str!("../modelDescription/FlexGear/modelDescription.xml");

/// The `unit` of the `<Real>` of variable `name`, if the description has it.
fn unit_of(name: &str) -> Option<&'static str> {
    let start = MODEL_DESCRIPTION.find(&format!("<ScalarVariable name=\"{name}\""))?;
    let element = &MODEL_DESCRIPTION[start..];
    let element = &element[..element.find("</ScalarVariable>")?];
    let real = &element[element.find("<Real")?..];
    let unit = &real[real.find("unit=\"")? + "unit=\"".len()..];
    Some(&unit[..unit.find('"')?])
}

#[test]
fn columns_are_fmu_variables_with_their_units() {
    for (name, unit, _) in default_scenario::COLUMNS {
        assert_eq!(
            unit_of(name),
            Some(unit),
            "`{name}` [{unit}] is not a FlexGear.fmu variable in that unit"
        );
    }
}

#[test]
fn header_is_time_then_name_and_unit_per_column() {
    let header = default_scenario::header();
    let columns: Vec<&str> = header.split(',').collect();
    assert_eq!(columns[0], "time [s]");
    assert_eq!(columns[1], "fuselage.roll [rad]");
    assert_eq!(columns.len(), default_scenario::COLUMNS.len() + 1);
    for (column, (name, unit, _)) in columns[1..].iter().zip(default_scenario::COLUMNS) {
        let (n, u) = column.rsplit_once(" [").unwrap();
        assert_eq!((n, u), (name, &*format!("{unit}]")));
    }
}

/// The lookup itself finds what is there and nothing else.
#[test]
fn the_description_lookup_reads_units() {
    assert_eq!(unit_of("leg.length"), Some("m"));
    assert_eq!(unit_of("legR.stressRatio"), Some("1"));
    assert_eq!(unit_of("roll"), None);
}
