//! Checks every FMU's variable table should pass, written independently of
//! the generic layer (FMI 2.0.4 §2.2.7): one call per FMU crate,
//! [`check_table`].

use std::collections::HashSet;

use fmi2_export::variable::{Causality, Initial, Kind, ModelInfo, Variability};

/// The first value reference of each causality's block, in increasing
/// order: `[(0, Parameter), (100, Input), ...]`; empty for a table without
/// blocks.
pub type Blocks<'a> = &'a [(u32, Causality)];

/// FMI 2.0 §2.2.7, the table of legal combinations of causality and
/// variability.
fn legal(c: Causality, v: Variability) -> bool {
    use Causality::*;
    use Variability::*;
    matches!(
        (c, v),
        (Parameter, Fixed | Tunable)
            | (CalculatedParameter, Fixed | Tunable)
            | (Input, Discrete | Continuous)
            | (Output, Constant | Discrete | Continuous)
            | (Local, _)
            | (Independent, Continuous)
    )
}

/// Every problem of `info`'s table, one line each (empty: none):
/// value references strictly increasing and in the block of their
/// causality, unique names, legal causality/variability, `initial` and
/// `start` as FMI 2.0 wants them for parameters, inputs and computed
/// variables, a description for each, and every unit and display unit
/// defined.
pub fn table_problems(info: &ModelInfo, blocks: Blocks<'_>) -> Vec<String> {
    let mut problems = Vec::new();
    let variables = info.variables;
    let names: HashSet<_> = variables.iter().map(|v| v.name).collect();
    if names.len() != variables.len() {
        problems.push("duplicate names".to_owned());
    }
    if let Some(w) = variables.windows(2).find(|w| w[0].vr >= w[1].vr) {
        problems.push(format!(
            "{} (vr {}) before {} (vr {})",
            w[0].name, w[0].vr, w[1].name, w[1].vr
        ));
    }
    for v in variables {
        let block = blocks
            .iter()
            .rev()
            .find(|(first, _)| v.vr >= *first)
            .map(|(_, c)| *c);
        if block != Some(v.causality) {
            problems.push(format!(
                "{} (vr {}) is {:?} outside its block",
                v.name, v.vr, v.causality
            ));
        }
        if !legal(v.causality, v.variability) {
            problems.push(format!(
                "{}: {:?}/{:?} is illegal",
                v.name, v.causality, v.variability
            ));
        }
        let ok = match v.causality {
            Causality::Parameter => v.initial == Some(Initial::Exact) && v.start.is_some(),
            Causality::Input => v.start.is_some() && v.initial.is_none(),
            Causality::CalculatedParameter | Causality::Output => {
                matches!(v.initial, None | Some(Initial::Calculated)) && v.start.is_none()
            }
            _ => true,
        };
        if !ok {
            problems.push(format!(
                "{}: initial {:?} / start {:?} wrong for {:?}",
                v.name, v.initial, v.start, v.causality
            ));
        }
        if v.description.is_empty() {
            problems.push(format!("{} has no description", v.name));
        }
        if let Kind::Real {
            unit, display_unit, ..
        } = v.kind
        {
            match unit.and_then(|u| info.units.iter().find(|d| d.name == u)) {
                None => problems.push(format!("{}: unit {unit:?} undefined", v.name)),
                Some(def) => {
                    if let Some(d) =
                        display_unit.filter(|d| !def.display_units.iter().any(|x| x.name == *d))
                    {
                        problems.push(format!(
                            "{}: display unit {d} not under {}",
                            v.name, def.name
                        ));
                    }
                }
            }
        }
        if let Kind::Enumeration { type_name } = v.kind {
            if !info.enumerations.iter().any(|t| t.name == type_name) {
                problems.push(format!("{}: enumeration {type_name} undefined", v.name));
            }
        }
    }
    problems
}

/// Panics with every problem [`table_problems`] finds.
pub fn check_table(info: &ModelInfo, blocks: Blocks<'_>) {
    let problems = table_problems(info, blocks);
    assert!(
        problems.is_empty(),
        "{}:\n  {}",
        info.model_identifier,
        problems.join("\n  ")
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::variable::{Start, Variable};

    fn info(variables: &'static [Variable]) -> ModelInfo {
        ModelInfo::minimal("T", variables)
    }

    #[test]
    fn each_broken_rule_is_named() {
        static GOOD: [Variable; 2] = [
            Variable::parameter(
                1,
                "p",
                "a parameter",
                Kind::Boolean,
                Variability::Fixed,
                Start::Boolean(true),
            ),
            Variable::output(100, "o", "an output", Kind::Boolean),
        ];
        let blocks: Blocks<'_> = &[(0, Causality::Parameter), (100, Causality::Output)];
        assert_eq!(table_problems(&info(&GOOD), blocks), Vec::<String>::new());
        static BAD: [Variable; 3] = [
            Variable::output(1, "o", "", Kind::real("m", None)),
            Variable::parameter(
                1,
                "o",
                "twice",
                Kind::Boolean,
                Variability::Fixed,
                Start::Boolean(true),
            ),
            Variable::parameter(
                100,
                "p",
                "late",
                Kind::Boolean,
                Variability::Fixed,
                Start::Boolean(true),
            ),
        ];
        let problems = table_problems(&info(&BAD), blocks).join("\n");
        for expected in [
            "duplicate names",
            "o (vr 1) before o (vr 1)",
            "o (vr 1) is Output outside its block",
            "o has no description",
            "o: unit Some(\"m\") undefined",
            "p (vr 100) is Parameter outside its block",
        ] {
            assert!(problems.contains(expected), "{expected} not in\n{problems}");
        }
    }
}
