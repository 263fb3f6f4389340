"""FMU state: get/set, serialize/deserialize (also across processes), reset (docs/FMU.md §3)."""

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error

from fmu_harness import call_status, grid
from spec_tables import OUTPUTS
from state_checks import (
    assert_rows_bitwise_equal,
    check_corruptions_refused,
    check_state_from_another_process,
    continuations_around_set_state,
    restore_serialized_state,
    serialize_current_state,
)

# A run that exercises everything a state must carry: a tunable parameter changed, an input
# set, integrator step-size memory built up over a second of 1 ms steps.
SETUP = {"controller.kd": 6.5, "reference.amplitude": 0.1}
SPLIT, STOP = 1.0, 1.5


def prepare(fmu):
    fmu.run(grid(0.0, SPLIT, 1e-3), ["fuselage.roll"])
    fmu.set("disturbance.torque", 0.05)


def continuation(fmu) -> np.ndarray:
    fmu.time = SPLIT
    return fmu.run(grid(SPLIT, STOP, 1e-3), OUTPUTS)


def test_get_set_state_continues_bit_for_bit(flexgear):
    with flexgear.instance(SETUP) as fmu:
        prepare(fmu)
        first, second = continuations_around_set_state(fmu, continuation)
    assert_rows_bitwise_equal(first, second)
    assert np.ptp(first[:, 1]) > 0  # the roll moves over the compared interval


def serialized_state(flexgear) -> tuple[bytes, np.ndarray]:
    with flexgear.instance(SETUP) as fmu:
        prepare(fmu)
        data = serialize_current_state(fmu.slave)
        return data, continuation(fmu)


def restored_continuation(flexgear, data: bytes) -> np.ndarray:
    with flexgear.instance() as fmu:
        restore_serialized_state(fmu.slave, data)
        return continuation(fmu)


def test_serialized_state_continues_bit_for_bit_in_a_fresh_instance(flexgear):
    data, original = serialized_state(flexgear)
    assert_rows_bitwise_equal(original, restored_continuation(flexgear, data))


def test_serialized_state_from_another_process(flexgear):
    check_state_from_another_process(
        "test_state", flexgear, serialized_state, restored_continuation, assert_rows_bitwise_equal
    )


def test_corrupted_serialized_state_is_refused(flexgear):
    data, _ = serialized_state(flexgear)
    check_corruptions_refused(flexgear, data, (0, len(data) // 2, len(data) - 1), logged_reason=False)


def fresh_run(flexgear) -> np.ndarray:
    with flexgear.instance() as fmu:
        return fmu.run(grid(0.0, 0.5, 1e-3), OUTPUTS)


@pytest.mark.parametrize("stop_in", ["stepping", "initialization"])
def test_reset_reproduces_a_fresh_run(flexgear, stop_in):
    expected = fresh_run(flexgear)
    with flexgear.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        fmu.set("leg.length", 0.3)  # a fixed parameter, back to its start value after the reset
        fmu.set("init.roll", 0.05)
        if stop_in == "stepping":
            fmu.slave.exitInitializationMode()
            fmu.set("controller.kd", 9.0)
            fmu.set("disturbance.torque", 0.2)
            fmu.run(grid(0.0, 0.3, 1e-3), ["fuselage.roll"])
        fmu.slave.reset()
        fmu.initialize({})
        assert fmu.get("leg.length") == 0.25
        after_reset = fmu.run(grid(0.0, 0.5, 1e-3), OUTPUTS)
    assert_rows_bitwise_equal(expected, after_reset)


# fmi2StatusKind values (FMI 2.0 §4.2.3).
FMI2_LAST_SUCCESSFUL_TIME = 2
FMI2_TERMINATED = 3


def test_a_failed_integration_is_discarded_and_rolled_back(flexgear):
    """A roll rate of 1e200 rad/s makes the state non-finite at once: fmi2DoStep answers
    fmi2Discard, the status functions say where and that the slave terminated, a further step is
    refused, and fmi2SetFMUstate brings the instance back (docs/FMU.md §3)."""
    from fmpy.fmi2 import fmi2Discard

    with flexgear.instance(start_values={"init.rollRate": 1e200}) as fmu:
        state = fmu.slave.getFMUstate()
        assert call_status(fmu.slave.doStep, 0.0, 0.1) == fmi2Discard
        last = fmu.slave.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
        assert 0.0 <= last < 0.1
        assert fmu.slave.getBooleanStatus(FMI2_TERMINATED)
        assert "discarded" in fmu.log.text(), fmu.log.text()
        assert call_status(fmu.slave.doStep, last, 0.1) == fmi2Error
        fmu.slave.setFMUstate(state)
        assert fmu.get("fuselage.rollRate") == 1e200
        fmu.slave.freeFMUstate(state)
