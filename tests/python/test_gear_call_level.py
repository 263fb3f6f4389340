"""The call-level rules that hold alike for every gear FMU (FlexGear.fmu, FlexGearLanding.fmu):
the FMI 2.0 state machine before and during initialization, stepping and value references
(docs/FMU.md §3). The rules particular to each FMU are in test_call_level.py and
test_landing_call_level.py."""

import math

import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK

import landing_spec
import spec_tables
from fmu_harness import assert_error_logged, call_status

# Per FMU: the documented defaults, a Real read before initialization mode, an output (setting it
# is an error), and a tunable parameter with a value to change it to between steps.
DEFAULTS = {"FlexGear": spec_tables.DEFAULTS, "FlexGearLanding": landing_spec.DEFAULTS}
A_REAL = {"FlexGear": "leg.length", "FlexGearLanding": "fuselage.y"}
AN_OUTPUT = {"FlexGear": "fuselage.roll", "FlexGearLanding": "fuselage.y"}
A_TUNABLE = {"FlexGear": ("controller.kd", 7.0), "FlexGearLanding": ("controller.kp", 3000.0)}


def model(gear_fmu) -> str:
    return gear_fmu.description.modelName


def test_do_step_before_initialization_is_refused(gear_fmu):
    with gear_fmu.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep: not allowed in state instantiated")


def test_get_before_initialization_mode_is_refused(gear_fmu):
    """FMI 2.0 allows fmi2GetReal from initialization mode on, not in the instantiated state."""
    with gear_fmu.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.getReal, [gear_fmu.vr(A_REAL[model(gear_fmu)])]) == fmi2Error
        assert_error_logged(fmu.log, "fmi2GetReal: not allowed in state instantiated")


def test_exit_initialization_without_enter_is_refused(gear_fmu):
    with gear_fmu.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0)
        assert call_status(fmu.slave.exitInitializationMode) == fmi2Error
        assert_error_logged(fmu.log, "fmi2ExitInitializationMode: not allowed in state instantiated")


def test_do_step_in_initialization_mode_is_refused(gear_fmu):
    with gear_fmu.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        assert fmu.get("leg.length") == DEFAULTS[model(gear_fmu)]["leg.length"]  # getters are allowed here
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep: not allowed in state initializationMode")


def test_tunable_parameter_may_change_between_steps(gear_fmu):
    name, value = A_TUNABLE[model(gear_fmu)]
    with gear_fmu.instance() as fmu:
        fmu.step_to(1e-3)
        fmu.set(name, value)
        fmu.step_to(2e-3)
        assert fmu.get(name) == value
        assert fmu.log.errors() == []


def test_unknown_value_reference_is_named(gear_fmu):
    unknown = 1 + max(v.valueReference for v in gear_fmu.description.modelVariables)
    for function, args in (("getReal", ([unknown],)), ("setReal", ([unknown], [1.0]))):
        # A fresh instance each: after the first fmi2Error only getters are allowed.
        with gear_fmu.instance() as fmu:
            assert call_status(getattr(fmu.slave, function), *args) == fmi2Error
            assert_error_logged(fmu.log, str(unknown))


def test_communication_point_must_match_the_instance_time(gear_fmu):
    with gear_fmu.instance() as fmu:
        fmu.step_to(1e-3)
        assert call_status(fmu.slave.doStep, 5e-3, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep")


@pytest.mark.parametrize("step", [0.0, -1e-3, math.nan, math.inf])
def test_non_positive_or_non_finite_step_is_refused(gear_fmu, step):
    with gear_fmu.instance() as fmu:
        assert call_status(fmu.slave.doStep, 0.0, step) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep")


def test_after_an_error_do_step_is_refused_and_reset_recovers(gear_fmu):
    with gear_fmu.instance() as fmu:
        assert call_status(fmu.slave.setReal, [gear_fmu.vr(AN_OUTPUT[model(gear_fmu)])], [0.1]) == fmi2Error
        fmu.log.clear()
        assert call_status(fmu.slave.doStep, 0.0, 1e-3) == fmi2Error
        assert_error_logged(fmu.log, "fmi2DoStep: not allowed in state error")
        assert call_status(fmu.slave.reset) == fmi2OK
        fmu.initialize({})
        fmu.step_to(1e-3)


def test_after_an_error_reset_recovers(gear_fmu):
    with gear_fmu.instance() as fmu:
        assert call_status(fmu.slave.setReal, [gear_fmu.vr(AN_OUTPUT[model(gear_fmu)])], [0.1]) == fmi2Error
        assert call_status(fmu.slave.reset) == fmi2OK
        fmu.initialize({})
        fmu.step_to(1e-3)
