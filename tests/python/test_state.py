"""FMU state: get/set, serialize/deserialize (also across processes), reset (docs/FMU.md §3)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error

from fmu_harness import call_status, grid
from spec_tables import OUTPUTS

# A run that exercises everything a state must carry: a tunable parameter changed, an input
# set, integrator step-size memory built up over a second of 1 ms steps.
SETUP = {"controller.kd": 6.5, "reference.amplitude": 0.1}
SPLIT, STOP = 1.0, 1.5


def prepare(fmu):
    fmu.run(grid(0.0, SPLIT, 1e-3), ["fuselage.roll"])
    fmu.set("disturbance.torque", 0.05)


def continuation(fmu) -> np.ndarray:
    return fmu.run(grid(SPLIT, STOP, 1e-3), OUTPUTS)


def assert_bitwise_equal(a: np.ndarray, b: np.ndarray):
    assert a.shape == b.shape
    differing = np.flatnonzero(np.any(a.view(np.uint64) != b.view(np.uint64), axis=1))
    assert differing.size == 0, f"first differing row {differing[:1]}: {a[differing[:1]]} vs {b[differing[:1]]}"


def test_get_set_state_continues_bit_for_bit(flexgear):
    with flexgear.instance(SETUP) as fmu:
        prepare(fmu)
        state = fmu.slave.getFMUstate()
        first = continuation(fmu)
        fmu.slave.setFMUstate(state)
        fmu.time = SPLIT
        second = continuation(fmu)
        fmu.slave.freeFMUstate(state)
    assert_bitwise_equal(first, second)
    assert np.ptp(first[:, 1]) > 0  # the roll moves over the compared interval


def serialized_state(flexgear) -> tuple[bytes, np.ndarray]:
    with flexgear.instance(SETUP) as fmu:
        prepare(fmu)
        state = fmu.slave.getFMUstate()
        data = fmu.slave.serializeFMUstate(state)
        fmu.slave.freeFMUstate(state)
        return data, continuation(fmu)


def restored_continuation(flexgear, data: bytes) -> np.ndarray:
    with flexgear.instance() as fmu:
        state = fmu.slave.deSerializeFMUstate(data)
        fmu.slave.setFMUstate(state)
        fmu.slave.freeFMUstate(state)
        fmu.time = SPLIT
        return continuation(fmu)


def test_serialized_state_continues_bit_for_bit_in_a_fresh_instance(flexgear):
    data, original = serialized_state(flexgear)
    assert_bitwise_equal(original, restored_continuation(flexgear, data))


SERIALIZE_IN_CHILD = """
import sys
sys.path.insert(0, {here!r})
from fmu_harness import Fmu
import test_state
data, _ = test_state.serialized_state(Fmu({fmu!r}))
sys.stdout.buffer.write(data)
"""


def test_serialized_state_from_another_process(flexgear):
    here = str(Path(__file__).resolve().parent)
    child = subprocess.run(
        [sys.executable, "-c", SERIALIZE_IN_CHILD.format(here=here, fmu=flexgear.path)],
        capture_output=True,
        timeout=120,
    )
    assert child.returncode == 0, child.stderr.decode(errors="replace")
    data, original = serialized_state(flexgear)
    assert child.stdout == data
    assert_bitwise_equal(original, restored_continuation(flexgear, child.stdout))


def corruptions(data: bytes):
    yield "empty", b""
    yield "truncated by one byte", data[:-1]
    yield "half", data[: len(data) // 2]
    yield "one byte longer", data + b"\0"
    for where in (0, len(data) // 2, len(data) - 1):
        flipped = bytearray(data)
        flipped[where] ^= 0x01
        yield f"bit flipped at byte {where}", bytes(flipped)


def test_corrupted_serialized_state_is_refused(flexgear):
    data, _ = serialized_state(flexgear)
    with flexgear.instance() as fmu:
        for label, bad in corruptions(data):
            assert call_status(fmu.slave.deSerializeFMUstate, bad) == fmi2Error, label
            fmu.log.clear()
        # The instance is still usable after refusing them.
        restored = fmu.slave.deSerializeFMUstate(data)
        fmu.slave.freeFMUstate(restored)


def fresh_run(flexgear) -> np.ndarray:
    with flexgear.instance() as fmu:
        return fmu.run(grid(0.0, 0.5, 1e-3), OUTPUTS)


@pytest.mark.parametrize("stop_in", ["stepping", "initialization"])
def test_reset_reproduces_a_fresh_run(flexgear, stop_in):
    expected = fresh_run(flexgear)
    with flexgear.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0)
        fmu.slave.enterInitializationMode()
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
    assert_bitwise_equal(expected, after_reset)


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
