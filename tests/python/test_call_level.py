"""FMU2Slave call level: the FMI 2.0 state machine, argument checks and readable errors (docs/FMU.md §3)."""

import math

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error, fmi2OK

from fmu_harness import CapturedLog, call_status


def assert_error_logged(log: CapturedLog, *fragments: str):
    """An error-level message containing every fragment (case-insensitive) reached the logger."""
    wanted = [f.lower() for f in fragments]
    assert any(all(w in r.message.lower() for w in wanted) for r in log.errors()), (
        f"no error message containing {fragments!r}; log:\n{log.text()}"
    )


def test_wrong_guid_is_refused(flexgear):
    log = CapturedLog()
    slave = flexgear.slave(guid="{00000000-0000-0000-0000-000000000000}")
    try:
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave.instantiate(callbacks=log.callbacks)
    finally:
        slave.freeLibrary()
    assert_error_logged(log, "guid")


def test_do_step_before_initialization_is_refused(flexgear):
    with flexgear.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep", "not allowed")


def test_get_before_initialization_mode_is_refused(flexgear):
    """FMI 2.0 allows fmi2GetReal from initialization mode on, not in the instantiated state."""
    with flexgear.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.getReal, [flexgear.vr("leg.length")]) == fmi2Error
        assert_error_logged(fmu.log, "fmi2GetReal", "not allowed")


def test_exit_initialization_without_enter_is_refused(flexgear):
    with flexgear.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0)
        assert call_status(fmu.slave.exitInitializationMode) == fmi2Error
        assert_error_logged(fmu.log, "fmi2ExitInitializationMode", "not allowed")


def test_do_step_in_initialization_mode_is_refused(flexgear):
    with flexgear.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0)
        fmu.slave.enterInitializationMode()
        assert fmu.get("leg.length") == 0.25  # getters are allowed here
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep", "not allowed")


def test_setting_an_output_is_refused(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("fuselage.roll")], [0.1]) == fmi2Error
        assert_error_logged(fmu.log, "fuselage.roll")


def test_setting_a_fixed_parameter_after_initialization_is_refused(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("leg.length")], [0.3]) == fmi2Error
        assert_error_logged(fmu.log, "leg.length")
        assert fmu.get("leg.length") == 0.25


def test_tunable_parameter_may_change_between_steps(flexgear):
    with flexgear.instance() as fmu:
        fmu.step_to(1e-3)
        fmu.set("controller.kd", 7.0)
        fmu.step_to(2e-3)
        assert fmu.get("controller.kd") == 7.0
        assert fmu.log.errors() == []


def test_unknown_value_reference_is_refused_by_name(flexgear):
    unknown = 1 + max(v.valueReference for v in flexgear.description.modelVariables)
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.getReal, [unknown]) == fmi2Error
        assert_error_logged(fmu.log, str(unknown))


def test_communication_point_must_match_the_instance_time(flexgear):
    with flexgear.instance() as fmu:
        fmu.step_to(1e-3)
        assert call_status(fmu.slave.doStep, 5e-3, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep")


@pytest.mark.parametrize("step", [0.0, -1e-3, math.nan])
def test_non_positive_step_is_refused(flexgear, step):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.doStep, 0.0, step) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep")


def test_after_an_error_do_step_is_refused(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("fuselage.roll")], [0.1]) == fmi2Error
        fmu.log.clear()
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep")


def test_after_an_error_reset_recovers(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("fuselage.roll")], [0.1]) == fmi2Error
        assert call_status(fmu.slave.reset) == fmi2OK
        fmu.initialize({})
        fmu.step_to(1e-3)


# (variable, bad value): each a rule of docs/FMU.md §3.
BAD_VALUES = [
    ("leg.length", -0.25),
    ("leg.length", 0.0),
    ("leg.thickness", 0.0),
    ("fuselage.mass", -1.0),
    ("leg.youngsModulus", 0.0),
    ("leg.density", -4820.0),
    ("leg.links", 0),
    ("leg.safetyFactor", 0.0),
    ("leg.dampingRatio", -0.01),
    ("controller.kd", -5.0),
    ("controller.lambda", -1.0),
    ("controller.kd", math.nan),
    ("init.roll", math.inf),
    ("fuselage.radius", math.nan),
]


@pytest.mark.parametrize("name, value", BAD_VALUES, ids=[f"{n}={v}" for n, v in BAD_VALUES])
def test_bad_value_is_refused_with_a_message_naming_it(flexgear, name, value):
    """Refused when set, or at the latest by fmi2ExitInitializationMode; the message names the variable."""
    with flexgear.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0)
        fmu.slave.enterInitializationMode()
        try:
            fmu.set(name, value)
            status = call_status(fmu.slave.exitInitializationMode)
        except FMICallException as e:
            status = e.status
        assert status == fmi2Error
        assert_error_logged(fmu.log, name)


def test_debug_logging_accepts_exactly_the_declared_categories(flexgear):
    declared = [c.name for c in flexgear.description.logCategories]
    for required in ("logStatusError", "logStatusWarning", "logAll"):
        assert required in declared
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setDebugLogging, True, declared) == fmi2OK
        assert call_status(fmu.slave.setDebugLogging, True, ["noSuchCategory"]) == fmi2Error
        assert_error_logged(fmu.log, "noSuchCategory")
