"""Helpers shared by the FMU state tests of both gear FMUs (docs/FMU.md §3): saving and
restoring serialized states, the bit-for-bit comparison, corrupted bytes, and a state
serialized by another process."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy.fmi2 import fmi2Error

from fmu_harness import call_status

# The child imports a test module by name, runs its `serialized_state` on a fresh Fmu of the same
# file and writes the bytes to stdout.
SERIALIZE_IN_CHILD = """
import sys
sys.path.insert(0, {here!r})
from fmu_harness import Fmu
import {module}
data, _ = {module}.serialized_state(Fmu({fmu!r}, validate={validate!r}))
sys.stdout.buffer.write(data)
"""


def serialize_current_state(slave) -> bytes:
    """fmi2GetFMUstate, fmi2SerializeFMUstate, fmi2FreeFMUstate: the instance's state as bytes."""
    state = slave.getFMUstate()
    data = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    return data


def restore_serialized_state(slave, data: bytes) -> None:
    """fmi2DeSerializeFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate."""
    state = slave.deSerializeFMUstate(data)
    slave.setFMUstate(state)
    slave.freeFMUstate(state)


def assert_rows_bitwise_equal(a: np.ndarray, b: np.ndarray) -> None:
    assert a.shape == b.shape
    differing = np.flatnonzero(np.any(a.view(np.uint64) != b.view(np.uint64), axis=1))
    assert differing.size == 0, f"first differing row {differing[:1]}: {a[differing[:1]]} vs {b[differing[:1]]}"


def corruptions(data: bytes, flipped_bytes):
    """(label, bytes) pairs: cut, lengthened, and one bit flipped at each of `flipped_bytes`."""
    yield "empty", b""
    yield "truncated by one byte", data[:-1]
    yield "half", data[: len(data) // 2]
    yield "one byte longer", data + b"\0"
    for where in flipped_bytes:
        flipped = bytearray(data)
        flipped[where] ^= 0x01
        yield f"bit flipped at byte {where}", bytes(flipped)


def serialized_in_another_process(module: str, fmu) -> bytes:
    """The bytes `module.serialized_state(Fmu(fmu.path))` gives in a child Python process."""
    here = str(Path(__file__).resolve().parent)
    script = SERIALIZE_IN_CHILD.format(here=here, module=module, fmu=fmu.path, validate=fmu.validate)
    child = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=120)
    assert child.returncode == 0, child.stderr.decode(errors="replace")
    return child.stdout


def check_state_from_another_process(module: str, fmu, serialized_state, restored_continuation, assert_equal) -> None:
    """The bytes a child process serializes are this process's, and continue the same run here."""
    from_child = serialized_in_another_process(module, fmu)
    data, original = serialized_state(fmu)
    assert from_child == data
    assert_equal(original, restored_continuation(fmu, from_child))


def check_corruptions_refused(fmu, data: bytes, flipped_bytes, logged_reason: bool) -> None:
    """Each corruption of `data` is refused with fmi2Error (and a logged error if `logged_reason`),
    and the instance still deserializes the intact bytes afterwards."""
    with fmu.instance() as instance:
        for label, bad in corruptions(data, flipped_bytes):
            assert call_status(instance.slave.deSerializeFMUstate, bad) == fmi2Error, label
            if logged_reason:
                assert instance.log.errors(), f"{label}: refused without a logged reason"
            instance.log.clear()
        # The instance is still usable after refusing them.
        restored = instance.slave.deSerializeFMUstate(data)
        instance.slave.freeFMUstate(restored)


def continuations_around_set_state(fmu, continuation, meddle=None):
    """Save the state (fmi2GetFMUstate), continue, restore it (fmi2SetFMUstate) and continue again:
    the two continuations. `meddle(fmu, state)`, if given, runs right after the restore (it may
    change the instance and restore `state` again) and before the second continuation."""
    state = fmu.slave.getFMUstate()
    first = continuation(fmu)
    fmu.slave.setFMUstate(state)
    if meddle is not None:
        meddle(fmu, state)
    second = continuation(fmu)
    fmu.slave.freeFMUstate(state)
    return first, second
