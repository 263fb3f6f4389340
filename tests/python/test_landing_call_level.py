"""FlexGearLanding.fmu at the C boundary: instantiation, the FMI 2.0 state machine, the per-variable
set rules and every value rule of docs/LANDING.md with its message (docs/FMU.md §3). The rules it
shares with FlexGear.fmu are in test_gear_call_level.py."""

import math
from ctypes import byref

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2CoSimulation, fmi2Error, fmi2ModelExchange, fmi2OK

import landing_spec as spec
from fmu_harness import CapturedLog, assert_error_logged, call_status

INSTANTIATE_CYCLES = 200


def raw_instantiate(landing, log: CapturedLog, name: bytes, kind: int, guid: str):
    """fmi2Instantiate with exactly these arguments (fmpy's wrapper fixes the kind by its class)."""
    slave = landing.slave()
    resources = f"file://{landing.unzipdir}/resources".encode()
    component = slave.fmi2Instantiate(name, kind, guid.encode(), resources, byref(log.callbacks), False, False)
    return slave, component


# ---- instantiation ------------------------------------------------------------------------------


def test_many_instantiate_free_cycles_in_one_load(landing):
    log = CapturedLog()
    slave = landing.slave()
    try:
        for k in range(INSTANTIATE_CYCLES):
            slave.instanceName = f"gear{k}"
            slave.instantiate(callbacks=log.callbacks)
            slave.fmi2FreeInstance(slave.component)
    finally:
        slave.freeLibrary()
    assert log.errors() == []


def test_wrong_guid_is_refused(landing):
    log = CapturedLog()
    slave, component = raw_instantiate(landing, log, b"gear", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}")
    slave.freeLibrary()
    assert component is None
    assert_error_logged(log, "fmi2Instantiate", "guid")


def test_model_exchange_is_refused(landing):
    log = CapturedLog()
    slave, component = raw_instantiate(landing, log, b"gear", fmi2ModelExchange, landing.description.guid)
    slave.freeLibrary()
    assert component is None
    assert_error_logged(log, "fmi2Instantiate", "ModelExchange")


@pytest.mark.parametrize("name", [b"", b" ", b"  \t "], ids=["empty", "blank", "blanks-and-tab"])
def test_empty_or_blank_instance_name_is_refused(landing, name):
    log = CapturedLog()
    slave, component = raw_instantiate(landing, log, name, fmi2CoSimulation, landing.description.guid)
    slave.freeLibrary()
    assert component is None
    assert_error_logged(log, "fmi2Instantiate", "instanceName")


# ---- state machine ------------------------------------------------------------------------------


@pytest.mark.parametrize("call", ["setupExperiment", "enterInitializationMode"])
def test_initialization_calls_after_initialization_are_refused(landing, call):
    args = {"setupExperiment": (None, 0.0), "enterInitializationMode": ()}[call]
    with landing.instance() as fmu:
        assert call_status(getattr(fmu.slave, call), *args) == fmi2Error
        assert_error_logged(fmu.log, f"fmi2{call[0].upper()}{call[1:]}: not allowed in state stepComplete")


def test_do_step_after_terminate_is_refused(landing):
    with landing.instance() as fmu:
        fmu.step_to(1e-3)
        fmu.slave.terminate()
        assert call_status(fmu.slave.doStep, 1e-3, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep: not allowed in state terminated")


def test_unsupported_functions_name_themselves(landing):
    with landing.instance() as fmu:
        fmu.step_to(1e-3)
        assert call_status(fmu.slave.getRealOutputDerivatives, [landing.vr("fuselage.y")], [1]) == fmi2Error
        assert_error_logged(fmu.log, "fmi2GetRealOutputDerivatives")


def test_debug_logging_refuses_an_unknown_category(landing):
    with landing.instance() as fmu:
        assert call_status(fmu.slave.setDebugLogging, True, ["noSuchCategory"]) == fmi2Error
        assert_error_logged(fmu.log, "noSuchCategory")


# ---- per-variable set rules ---------------------------------------------------------------------


@pytest.mark.parametrize("name", ["fuselage.y", "landing.maxNormalForce", "energy.total", "footR.normalForce"])
def test_outputs_are_never_settable(landing, name):
    with landing.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.setReal, [landing.vr(name)], [0.1]) == fmi2Error
        assert_error_logged(fmu.log, name)
    with landing.instance() as fmu:
        assert call_status(fmu.slave.setReal, [landing.vr(name)], [0.1]) == fmi2Error
        assert_error_logged(fmu.log, name)


def test_boolean_outputs_are_never_settable(landing):
    with landing.instance() as fmu:
        assert call_status(fmu.slave.setBoolean, [landing.vr("landing.tippedOver")], [True]) == fmi2Error
        assert_error_logged(fmu.log, "landing.tippedOver")


def test_calculated_parameters_are_never_settable(landing):
    with landing.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.setReal, [landing.vr("gear.totalMass")], [1.0]) == fmi2Error
        assert_error_logged(fmu.log, "gear.totalMass")


@pytest.mark.parametrize(
    "name, value",
    [("leg.length", 0.3), ("init.sinkRate", 1.0), ("leg.chain", 2), ("controller.enabled", False), ("reference.source", 2)],
)
def test_fixed_parameters_are_refused_after_initialization(landing, name, value):
    with landing.instance() as fmu:
        before = fmu.get(name)
        try:
            fmu.set(name, value)
            status = fmi2OK
        except FMICallException as e:
            status = e.status
        assert status == fmi2Error
        assert_error_logged(fmu.log, name, "fixed")
        assert fmu.get(name) == before


def test_zero_value_references_are_valid(landing):
    with landing.instance() as fmu:
        assert call_status(fmu.slave.setReal, [], []) == fmi2OK
        assert list(fmu.slave.getReal([])) == []


# ---- value rules: refused when set, with a message naming the variable, the rule and the value ----

# (variable, bad value, rule as docs/LANDING.md and docs/FMU.md §3 state it). Sizes, masses,
# stiffnesses and the friction curve's scales must be positive; damping, friction coefficients and
# the clearance non-negative; counts at least 1; codes from their list; reals finite.
BAD_VALUES = [
    ("fuselage.mass", 0.0, "> 0"),
    ("fuselage.mass", -20.0, ">= 0"),
    ("fuselage.radius", 0.0, "> 0"),
    ("fuselage.inertia", 0.0, "> 0"),
    ("leg.length", 0.0, "> 0"),
    ("leg.thickness", 0.0, "> 0"),
    ("leg.width", 0.0, "> 0"),
    ("leg.links", 0, ">= 1"),
    ("leg.youngsModulus", 0.0, "> 0"),
    ("leg.density", 0.0, "> 0"),
    ("leg.yieldStrength", 0.0, "> 0"),
    ("leg.safetyFactor", 0.0, "> 0"),
    ("leg.dampingRatio", -0.02, ">= 0"),
    ("leg.chain", 0, ">= 1"),
    ("leg.chain", 3, "<= 2"),
    ("leg.joints", 0, ">= 1"),
    ("foot.mass", 0.0, "> 0"),
    ("foot.radius", 0.0, "> 0"),
    ("contact.stiffness", 0.0, "> 0"),
    ("contact.damping", -500.0, ">= 0"),
    ("contact.transitionDepth", 0.0, "> 0"),
    ("friction.static", -0.7, ">= 0"),
    ("friction.coulomb", -0.6, ">= 0"),
    ("friction.stribeckVelocity", 0.0, "> 0"),
    ("friction.sigma0", 0.0, "> 0"),
    ("friction.sigma1", -4.0, ">= 0"),
    ("friction.sigma2", -1.0, ">= 0"),
    ("vehicle.thrustRatio", -0.5, ">= 0"),
    ("init.clearance", -0.01, ">= 0"),
    ("controller.kp", -1.0, ">= 0"),
    ("controller.kd", -1.0, ">= 0"),
    ("controller.rampTime", -0.2, ">= 0"),
    ("reference.source", -1, ">= 0"),
    ("reference.source", 4, "<= 3"),
    ("controller.engage", 2, "<= 1"),
    ("solver.relativeTolerance", 0.0, "> 0"),
    ("solver.maxStep", 0.0, "> 0"),
    ("init.roll", math.nan, "finite"),
    ("init.sinkRate", math.inf, "finite"),
    ("environment.gravity", -math.inf, "finite"),
    ("contact.stiffness", math.nan, "finite"),
    ("deck.roll", math.nan, "finite"),
    ("vehicle.thrust", math.inf, "finite"),
]


def value_text(value) -> str:
    """How the message prints the value: 0 for 0.0, -0.02, NaN, inf, -inf."""
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


@pytest.mark.parametrize("name, value, rule", BAD_VALUES, ids=[f"{n}={v}" for n, v, _ in BAD_VALUES])
def test_bad_value_is_refused_at_set_with_its_rule(landing, name, value, rule):
    with landing.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        with pytest.raises(FMICallException) as refused:
            fmu.set(name, value)
        assert refused.value.status == fmi2Error
        assert_error_logged(fmu.log, name, rule, value_text(value))
        # The refused value never reached the model (getters answer in the error state).
        assert fmu.get(name) == float(landing.variable(name).start)


def test_bad_value_is_refused_in_the_instantiated_state_too(landing):
    with landing.instance(initialize=False) as fmu:
        with pytest.raises(FMICallException):
            fmu.set("leg.joints", 0)
        assert_error_logged(fmu.log, "leg.joints", ">= 1", "0")


@pytest.mark.parametrize("name, value", [("controller.kp", -1.0), ("solver.maxStep", 0.0), ("deck.y", math.nan)])
def test_bad_tunable_or_input_is_refused_while_stepping(landing, name, value):
    with landing.instance() as fmu:
        fmu.step_to(1e-3)
        with pytest.raises(FMICallException):
            fmu.set(name, value)
        assert_error_logged(fmu.log, name)


# ---- the rules that relate two parameters: checked at fmi2ExitInitializationMode ------------------


def exit_status(landing, values: dict) -> tuple[int, CapturedLog]:
    """Set `values` in order in initialization mode (each must be accepted), then exit it."""
    with landing.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        for name, value in values.items():
            fmu.set(name, value)  # raises if refused at set time
        status = call_status(fmu.slave.exitInitializationMode)
        if status == fmi2OK:
            fmu.step_to(1e-3)
            assert [fmu.get(n) for n in values] == list(values.values())
        return status, fmu.log


@pytest.mark.parametrize(
    "values, rule",
    [
        ({"friction.coulomb": 0.8}, "friction.coulomb must be <= friction.static, got 0.8"),
        ({"friction.static": 0.5}, "friction.coulomb must be <= friction.static, got 0.6"),
        ({"friction.coulomb": 0.0}, "friction.coulomb must be > 0 unless friction.static = friction.coulomb = 0"),
    ],
    ids=["coulomb-above-static", "static-below-coulomb", "friction-on-without-coulomb"],
)
def test_inconsistent_friction_is_refused_at_exit_of_initialization(landing, values, rule):
    status, log = exit_status(landing, values)
    assert status == fmi2Error
    assert_error_logged(log, "fmi2ExitInitializationMode", rule)


@pytest.mark.parametrize(
    "values",
    [
        {"friction.static": 0.5, "friction.coulomb": 0.4},
        {"friction.coulomb": 0.4, "friction.static": 0.5},
        {"friction.coulomb": 0.9, "friction.static": 1.0},
        {"friction.static": 1.0, "friction.coulomb": 0.9},
        {"friction.static": 0.0, "friction.coulomb": 0.0},
        {"friction.coulomb": 0.0, "friction.static": 0.0},
    ],
    ids=["lower-static-first", "lower-coulomb-first", "higher-coulomb-first", "higher-static-first",
         "off-static-first", "off-coulomb-first"],  # fmt: skip
)
def test_consistent_friction_is_accepted_in_either_order(landing, values):
    status, log = exit_status(landing, values)
    assert status == fmi2OK, log.text()
    assert log.errors() == []


def test_single_value_rule_is_refused_while_a_two_parameter_rule_is_pending(landing):
    with landing.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        fmu.set("friction.coulomb", 0.8)
        with pytest.raises(FMICallException):
            fmu.set("friction.sigma0", 0.0)
        assert_error_logged(fmu.log, "friction.sigma0", "> 0", "0")
