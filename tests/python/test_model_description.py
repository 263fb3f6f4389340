"""modelDescription.xml: fmpy's validation and the interface contract of docs/FMU.md §1-§2, §4."""

import math

import pytest
from fmpy.validation import validate_fmu

from closed_forms import Parameters
from description_checks import assert_archive_layout, contract_violations, start_value_mismatches
from spec_tables import CALCULATED_PARAMETERS, DEFAULTS, FIXED_PARAMETERS, INPUTS, OUTPUTS, TUNABLE_PARAMETERS

# Start values are decimal literals in the XML, the defaults the same literals: only the float
# parsing of one literal could differ, and it does not.
START_REL_TOL = 1e-15
# Calculated parameters are closed forms (ω₁ an eigenvalue of a 2×2 problem): only rounding differs.
CLOSED_FORM_REL_TOL = 1e-9


def test_fmpy_validation_finds_no_problem(flexgear_path):
    assert validate_fmu(str(flexgear_path)) == []


def test_archive_layout(flexgear_path):
    assert_archive_layout(flexgear_path, "FlexGear")


def test_identity_and_capabilities(flexgear):
    md = flexgear.description
    assert md.fmiVersion == "2.0"
    assert md.modelName == "FlexGear"
    cs = md.coSimulation
    assert cs is not None and cs.modelIdentifier == "FlexGear"
    assert md.modelExchange is None
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert cs.canInterpolateInputs
    assert not cs.canBeInstantiatedOnlyOncePerProcess


def test_default_experiment(flexgear):
    experiment = flexgear.description.defaultExperiment
    fields = (experiment.startTime, experiment.stopTime, experiment.stepSize)
    assert tuple(float(f) for f in fields) == (0.0, 20.0, 0.001), fields


@pytest.mark.parametrize(
    "names, causality, variability",
    [
        (FIXED_PARAMETERS, "parameter", "fixed"),
        (TUNABLE_PARAMETERS, "parameter", "tunable"),
        (INPUTS, "input", "continuous"),
        (OUTPUTS, "output", "continuous"),
        (CALCULATED_PARAMETERS, "calculatedParameter", None),
    ],
    ids=["fixed-parameters", "tunable-parameters", "inputs", "outputs", "calculated-parameters"],
)
def test_contract_variables(flexgear, names, causality, variability):
    assert contract_violations(flexgear, names, causality, variability) == []


def test_outputs_of_model_structure_are_the_outputs(flexgear):
    md = flexgear.description
    structure = {u.variable.name for u in md.outputs}
    assert structure == set(flexgear.outputs())


def test_every_variable_has_a_description(flexgear):
    assert [v.name for v in flexgear.description.modelVariables if not (v.description or "").strip()] == []


def test_every_unit_is_defined(flexgear):
    md = flexgear.description
    defined = {u.name for u in md.unitDefinitions}
    used = {v.unit or (v.declaredType.unit if v.declaredType else None) for v in md.modelVariables}
    assert used - {None} <= defined


def test_reference_source_is_an_integer_with_its_values_documented(flexgear):
    """An Integer (libcosim and Ecos ignore FMI 2.0 Enumerations), 1 sinusoid or 2 deck."""
    v = flexgear.variable("reference.source")
    assert v.type == "Integer"
    assert (int(v.min), int(v.max), int(v.start)) == (1, 2, 1)
    assert "1 sinusoid" in v.description and "2 deck" in v.description


def test_start_values_are_the_model_defaults(flexgear):
    assert start_value_mismatches(flexgear, DEFAULTS, START_REL_TOL) == {}
    assert flexgear.variable("model.nonlinear").start in ("true", "1", True)


def test_calculated_parameters_match_closed_forms(flexgear):
    p = Parameters()
    expected = {
        "gear.totalInertia": p.controller_inertia,
        "leg.naturalFrequency": p.leg_frequencies[0] / (2 * math.pi),
        "leg.mass": p.leg_mass,
    }
    with flexgear.instance() as fmu:
        actual = {name: fmu.get(name) for name in expected}
    for name in expected:
        assert math.isclose(actual[name], expected[name], rel_tol=CLOSED_FORM_REL_TOL), (name, actual[name], expected[name])
    # docs/MODEL.md's derived figures, within half a unit of their last printed digit.
    assert abs(actual["gear.totalInertia"] - 0.24448083) <= 0.5e-8
    assert abs(actual["leg.naturalFrequency"] - 31.574) <= 0.5e-3
