"""FlexGearLanding.fmu's modelDescription.xml: fmpy's validation and the contract of docs/FMU.md §1-§2
and docs/LANDING.md §4-§7."""

import math
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy.validation import validate_fmu

import landing_spec as spec
from description_checks import assert_archive_layout, contract_violations, start_value_mismatches

# Start values are decimal literals in the XML; the doc's figures are the same literals, so only the
# float parsing of one literal can differ: none.
START_REL_TOL = 1e-15
# Display-unit factors (180/π, 1e-6, 1e3) are printed with 16-17 significant digits.
DISPLAY_FACTOR_REL_TOL = 1e-15
BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def test_fmpy_validation_finds_no_problem(landing_path):
    assert validate_fmu(str(landing_path)) == []


def test_boolean_outputs_are_the_documented_ones(landing):
    booleans = sorted(v.name for v in landing.description.modelVariables if v.causality == "output" and v.type == "Boolean")
    assert booleans == sorted(spec.BOOLEAN_OUTPUTS)


def test_archive_layout(landing_path):
    assert_archive_layout(landing_path, spec.MODEL_IDENTIFIER)


def test_identity_and_capabilities(landing):
    md = landing.description
    assert md.fmiVersion == "2.0"
    assert md.modelName == spec.MODEL_IDENTIFIER
    assert md.modelExchange is None
    cs = md.coSimulation
    assert cs is not None and cs.modelIdentifier == spec.MODEL_IDENTIFIER
    assert {flag: bool(getattr(cs, flag)) for flag in spec.CAPABILITIES} == spec.CAPABILITIES


def test_default_experiment(landing):
    experiment = landing.description.defaultExperiment
    fields = (experiment.startTime, experiment.stopTime, experiment.stepSize)
    assert tuple(float(f) for f in fields) == spec.DEFAULT_EXPERIMENT, fields


@pytest.mark.parametrize(
    "names, causality, variability",
    [
        (spec.FIXED_PARAMETERS, "parameter", "fixed"),
        (spec.TUNABLE_PARAMETERS, "parameter", "tunable"),
        (spec.INPUTS, "input", "continuous"),
        (spec.REAL_OUTPUTS, "output", "continuous"),
        (spec.BOOLEAN_OUTPUTS, "output", None),
    ],
    ids=["fixed-parameters", "tunable-parameters", "inputs", "real-outputs", "boolean-outputs"],
)
def test_contract_variables(landing, names, causality, variability):
    assert contract_violations(landing, names, causality, variability) == []


def test_inputs_start_at_zero(landing):
    assert {name: float(landing.variable(name).start) for name in spec.INPUTS} == dict.fromkeys(spec.INPUTS, 0.0)


def test_outputs_of_model_structure_are_the_outputs(landing):
    structure = [u.variable.name for u in landing.description.outputs]
    assert len(structure) == len(set(structure))
    assert set(structure) == set(landing.outputs())


def test_initial_unknowns_are_the_calculated_outputs_and_parameters(landing):
    """FMI 2.0 §2.2.8: outputs with initial = approx or calculated (the default for a continuous or
    discrete output without a start) and every calculated parameter; no empty <Derivatives/>."""
    md = landing.description
    expected = {
        v.name
        for v in md.modelVariables
        if v.causality == "calculatedParameter" or (v.causality == "output" and v.initial in (None, "approx", "calculated"))
    }
    assert {u.variable.name for u in md.initialUnknowns} == expected
    with zipfile.ZipFile(landing.path) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    derivatives = root.find("ModelStructure/Derivatives")
    assert derivatives is None or len(derivatives) > 0


def test_every_variable_has_a_description(landing):
    assert [v.name for v in landing.description.modelVariables if not (v.description or "").strip()] == []


def test_every_unit_is_defined_with_its_si_exponents(landing):
    md = landing.description
    defined = {u.name: u for u in md.unitDefinitions}
    used = {v.unit or (v.declaredType.unit if v.declaredType else None) for v in md.modelVariables} - {None}
    assert used <= set(defined), f"undefined: {sorted(used - set(defined))}"
    wrong = {}
    for name in used:
        base = defined[name].baseUnit
        actual = {b: getattr(base, b) for b in BASE_UNITS if base is not None and getattr(base, b)}
        if name not in spec.SI_UNITS:
            wrong[name] = (actual, "no SI table entry in landing_spec.py")
        elif actual != spec.SI_UNITS[name]:
            wrong[name] = (actual, spec.SI_UNITS[name])
    assert wrong == {}


def test_display_units(landing):
    defined = {u.name: u for u in landing.description.unitDefinitions}
    for unit, (display, factor) in spec.DISPLAY_UNITS.items():
        shown = {d.name: d.factor for d in defined[unit].displayUnits}
        assert display in shown, (unit, shown)
        assert math.isclose(shown[display], factor, rel_tol=DISPLAY_FACTOR_REL_TOL), (unit, shown[display], factor)
    angles = [v.name for v in landing.description.modelVariables if v.unit == "rad" and v.displayUnit != "deg"]
    assert angles == [], "angles are shown in degrees (docs/FMU.md §2)"


@pytest.mark.parametrize("name", sorted(spec.INTEGER_CODES))
def test_coded_parameters_are_integers_with_their_values_documented(landing, name):
    """Integers, not Enumerations (libcosim and Ecos ignore FMI 2.0 Enumerations; docs/FMU.md §2)."""
    v = landing.variable(name)
    codes = spec.INTEGER_CODES[name]
    assert v.type == "Integer"
    assert (int(v.min), int(v.max)) == (min(codes), max(codes))
    missing = [f"{code} {meaning}" for code, meaning in codes.items() if f"{code} {meaning}" not in v.description]
    assert missing == [], v.description


def test_start_values_are_the_documented_defaults(landing):
    assert start_value_mismatches(landing, spec.DEFAULTS, START_REL_TOL) == {}


def test_integer_parameters_are_integers(landing):
    for name in ("leg.links", "leg.chain", "leg.joints", "reference.source", "controller.engage"):
        assert landing.variable(name).type == "Integer", name
    for name in ("controller.enabled", "model.holdFuselage"):
        assert landing.variable(name).type == "Boolean", name


def test_gravity_is_flexgears(landing):
    assert float(landing.variable("environment.gravity").start) == spec.SHARED_DEFAULTS["environment.gravity"]


def test_shared_reference_defaults_are_flexgears(landing):
    actual = {name: float(landing.variable(name).start) for name in ("reference.amplitude", "reference.frequency")}
    expected = {name: spec.SHARED_DEFAULTS[name] for name in actual}
    assert all(math.isclose(actual[n], expected[n], rel_tol=START_REL_TOL) for n in actual), (actual, expected)


def test_log_categories_are_the_accepted_ones(landing):
    declared = [c.name for c in landing.description.logCategories]
    for required in ("logStatusError", "logStatusWarning", "logAll"):
        assert required in declared
    # Exactly these are accepted (docs/FMU.md §2); the refusal of others is in test_landing_call_level.
    with landing.instance() as fmu:
        fmu.slave.setDebugLogging(True, declared)
        assert fmu.log.errors() == []
