"""FlexGearLanding.fmu's FMU state: get/set and serialize/deserialize continue bit for bit from the
middle of a landing (also across processes and into an instance of other parameters), corrupted
bytes are refused, fmi2Reset reproduces a fresh run (docs/FMU.md §3)."""

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Error

import landing_spec as spec
from fmu_harness import call_status, grid
from state_checks import (
    assert_rows_bitwise_equal,
    check_corruptions_refused,
    check_state_from_another_process,
    continuations_around_set_state,
    restore_serialized_state,
    serialize_current_state,
)

# A landing that exercises what a state must carry: fixed and tunable parameters off their
# defaults, an input with a slope, the integrator's step memory and the held landing metrics.
# The split is just after the first touchdown (about 62 ms with these values: 5 cm at 0.5-0.6 m/s),
# when the contact forces and the controller's engagement ramp are live.
SETUP = {"init.sinkRate": 0.6, "contact.stiffness": 2.5e5, "controller.kp": 3500.0}
SPLIT, STOP = 0.09, 0.4
STEP = 1e-3


def prepare(fmu):
    fmu.run(grid(0.0, SPLIT, STEP), ["fuselage.y"])
    assert 0.0 < fmu.get("landing.touchdownTime") < SPLIT, "the split must be after the touchdown"
    fmu.set("vehicle.lateralForce", 2.0)
    fmu.slave.setRealInputDerivatives([fmu.fmu.vr("vehicle.lateralForce")], [1], [-5.0])


def continuation(fmu, start: float = SPLIT) -> tuple[np.ndarray, list]:
    """Rows [t, *REAL_OUTPUTS] from `start` to STOP, and the Boolean outputs at STOP."""
    fmu.time = start
    rows = fmu.run(grid(start, STOP, STEP), spec.REAL_OUTPUTS)
    booleans = [fmu.get(n) for n in spec.BOOLEAN_OUTPUTS]
    return rows, booleans


def assert_bitwise_equal(a, b):
    (ra, ba), (rb, bb) = a, b
    assert_rows_bitwise_equal(ra, rb)
    assert ba == bb


def test_get_set_state_continues_bit_for_bit_mid_landing(landing):
    with landing.instance(SETUP) as fmu:
        prepare(fmu)
        first, second = continuations_around_set_state(fmu, continuation)
    assert_bitwise_equal(first, second)
    rows = first[0]
    force = rows[:, 1 + spec.REAL_OUTPUTS.index("footR.normalForce")]
    assert np.ptp(force) > 100.0, "the compared interval must contain the impact"


def test_set_state_restores_a_tunable_changed_since(landing):
    """The saved state carries the parameters: a gain changed after fmi2GetFMUstate is undone."""

    def change_gains_and_restore_again(fmu, state):
        fmu.set("controller.kp", 500.0)
        fmu.set("controller.lambda", 0.5)
        fmu.slave.setFMUstate(state)
        assert fmu.get("controller.kp") == SETUP["controller.kp"]

    with landing.instance(SETUP) as fmu:
        prepare(fmu)
        first, second = continuations_around_set_state(fmu, continuation, change_gains_and_restore_again)
    assert_bitwise_equal(first, second)


def serialized_state(landing, setup=SETUP) -> tuple[bytes, tuple[np.ndarray, list]]:
    with landing.instance(setup) as fmu:
        prepare(fmu)
        data = serialize_current_state(fmu.slave)
        return data, continuation(fmu)


def restored_continuation(landing, data: bytes):
    """Restored into an instance initialized with the default parameters."""
    with landing.instance() as fmu:
        restore_serialized_state(fmu.slave, data)
        for name, value in SETUP.items():
            assert fmu.get(name) == value, name
        return continuation(fmu)


def test_serialized_state_continues_bit_for_bit_in_a_default_instance(landing):
    data, original = serialized_state(landing)
    assert_bitwise_equal(original, restored_continuation(landing, data))


def test_serialized_state_of_another_chain_restores_its_size(landing):
    """A uniform chain of 4 joints has 2(3 + 8) + 2 = 24 states, the default prb3r one 20
    (docs/LANDING.md §1): the bytes bring their own parameters, the state size with them."""
    setup = {**SETUP, "leg.chain": 2, "leg.joints": 4}
    data, original = serialized_state(landing, setup)
    with landing.instance() as fmu:
        restore_serialized_state(fmu.slave, data)
        assert (fmu.get("leg.chain"), fmu.get("leg.joints")) == (2, 4)
        restored = continuation(fmu)
    assert_bitwise_equal(original, restored)


def test_serialized_state_from_another_process(landing):
    check_state_from_another_process(
        "test_landing_state", landing, serialized_state, restored_continuation, assert_bitwise_equal
    )


def test_corrupted_serialized_state_is_refused(landing):
    data, _ = serialized_state(landing)
    flipped_bytes = (0, 8, len(data) // 2, len(data) - 5, len(data) - 1)
    check_corruptions_refused(landing, data, flipped_bytes, logged_reason=True)


def test_state_of_another_fmu_is_refused(landing, flexgear):
    with flexgear.instance() as other:
        foreign = serialize_current_state(other.slave)
    with landing.instance() as fmu:
        assert call_status(fmu.slave.deSerializeFMUstate, foreign) == fmi2Error
        assert fmu.log.errors()


def fresh_run(landing):
    with landing.instance() as fmu:
        return continuation(fmu, start=0.0)


@pytest.mark.parametrize("stop_in", ["stepping", "initialization"])
def test_reset_reproduces_a_fresh_run(landing, stop_in):
    expected = fresh_run(landing)
    with landing.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        fmu.set("leg.length", 0.3)  # fixed parameters, back to their start values after the reset
        fmu.set("leg.chain", 2)
        fmu.set("deck.y", 0.2)  # an input, back to 0: the gear is placed from it
        if stop_in == "stepping":
            fmu.slave.exitInitializationMode()
            fmu.set("controller.kp", 900.0)
            fmu.set("vehicle.thrust", 50.0)
            fmu.run(grid(0.0, 0.2, STEP), ["fuselage.y"])
        fmu.slave.reset()
        fmu.initialize({})
        assert fmu.get("leg.length") == spec.DEFAULTS["leg.length"]
        assert fmu.get("leg.chain") == spec.DEFAULTS["leg.chain"]
        after_reset = continuation(fmu, start=0.0)
    assert_bitwise_equal(expected, after_reset)


def initialization_mode_state(landing, values: dict) -> bytes:
    """The serialized state of an instance in initialization mode with `values` set in order."""
    with landing.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        for name, value in values.items():
            fmu.set(name, value)
        return serialize_current_state(fmu.slave)


def restore_and_finish_initialization(landing, data: bytes, then: dict):
    """Restore `data` into a fresh instance, set `then`, exit initialization mode, take a step."""
    with landing.instance(initialize=False) as fmu:
        restore_serialized_state(fmu.slave, data)
        for name, value in then.items():
            fmu.set(name, value)
        fmu.slave.exitInitializationMode()
        fmu.step_to(1e-3)
        return {name: fmu.get(name) for name in ("friction.static", "friction.coulomb", "init.clearance")}


def test_state_saved_in_initialization_mode_restores(landing):
    data = initialization_mode_state(landing, {"init.clearance": 0.08, "friction.static": 0.9})
    restored = restore_and_finish_initialization(landing, data, {"friction.coulomb": 0.5})
    assert restored == {"friction.static": 0.9, "friction.coulomb": 0.5, "init.clearance": 0.08}


def test_state_saved_with_a_pending_two_parameter_rule_restores(landing):
    data = initialization_mode_state(landing, {"friction.coulomb": 0.8})
    restored = restore_and_finish_initialization(landing, data, {"friction.static": 0.9})
    assert restored["friction.coulomb"] == 0.8 and restored["friction.static"] == 0.9
