"""FMU2Slave call level: the FMI 2.0 state machine, argument checks and readable errors (docs/FMU.md §3).
The rules FlexGear.fmu shares with FlexGearLanding.fmu are in test_gear_call_level.py."""

import math

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error, fmi2OK

from fmu_harness import CapturedLog, assert_error_logged, call_status


def test_wrong_guid_is_refused(flexgear):
    log = CapturedLog()
    slave = flexgear.slave(guid="{00000000-0000-0000-0000-000000000000}")
    try:
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave.instantiate(callbacks=log.callbacks)
    finally:
        slave.freeLibrary()
    assert_error_logged(log, "guid")


def test_setting_an_output_is_refused(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("fuselage.roll")], [0.1]) == fmi2Error
        assert_error_logged(fmu.log, "fuselage.roll")


def test_setting_a_fixed_parameter_after_initialization_is_refused(flexgear):
    with flexgear.instance() as fmu:
        assert call_status(fmu.slave.setReal, [flexgear.vr("leg.length")], [0.3]) == fmi2Error
        assert_error_logged(fmu.log, "leg.length")
        assert fmu.get("leg.length") == 0.25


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
        fmu.enter_initialization_mode()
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
