"""FlexGearLanding.fmu: the controller's switches and sources (docs/LANDING.md §4), the test-rig hold,
and the experiment setup, discard and rollback of docs/FMU.md §3."""

import math

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2OK

import landing_spec as spec
from fmu_harness import call_status, grid

# u is a product and a quotient of the parameters (u_max·(t - t_engage)/rampTime) while it saturates:
# only rounding differs, of numbers up to 100 N·m.
TORQUE_ABS_TOL = 1e-9
# With init.roll = 0.05 rad the levelling law asks for K_P·e alone at 200 N·m, beyond any torque
# limit below 100 N·m: u saturates for the first tens of ms, so u = -u_max·ramp(t) exactly there.
INIT_ROLL = 0.05
TORQUE_LIMIT = 60.0
RAMP_TIME = spec.DEFAULTS["controller.rampTime"]
SATURATED_WINDOW = 0.01  # s after engaging, checked to saturate below
# The desired roll is a closed form of the parameters, the inputs and t (a sine): only rounding.
REFERENCE_ABS_TOL = 1e-12
# FMI 2.0 §4.2.3 status kinds.
FMI2_LAST_SUCCESSFUL_TIME = 2
FMI2_TERMINATED = 3


def torque_run(landing, start: dict, stop: float = 0.12):
    with landing.instance({"init.roll": INIT_ROLL, "controller.torqueLimit": TORQUE_LIMIT, **start}) as fmu:
        rows = fmu.run(grid(0.0, stop, 1e-3), ["control.torque", "landing.touchdownTime", "fuselage.roll"])
        return rows


def test_controller_engages_at_the_first_touchdown_by_default(landing):
    rows = torque_run(landing, {})
    t, u, touchdown = rows[:, 0], rows[:, 1], rows[-1, 2]
    assert 0.0 < touchdown < t[-1] - SATURATED_WINDOW
    assert np.all(u[t <= touchdown] == 0.0), "no torque in the air (weight on wheels)"
    after = (t > touchdown) & (t <= touchdown + SATURATED_WINDOW)
    assert after.sum() >= 5
    expected = -TORQUE_LIMIT * (t[after] - touchdown) / RAMP_TIME
    assert np.max(np.abs(u[after] - expected)) <= TORQUE_ABS_TOL, (u[after], expected)


def test_controller_engaged_at_the_start_ramps_from_it(landing):
    rows = torque_run(landing, {"controller.engage": 0})
    t, u = rows[:, 0], rows[:, 1]
    early = t <= SATURATED_WINDOW
    expected = -TORQUE_LIMIT * t[early] / RAMP_TIME
    assert np.max(np.abs(u[early] - expected)) <= TORQUE_ABS_TOL, (u[early], expected)


def test_no_ramp_time_means_the_full_torque_at_once(landing):
    rows = torque_run(landing, {"controller.engage": 0, "controller.rampTime": 0.0})
    t, u = rows[:, 0], rows[:, 1]
    assert np.max(np.abs(u[(t > 0) & (t <= SATURATED_WINDOW)] + TORQUE_LIMIT)) <= TORQUE_ABS_TOL


def test_passive_gear_has_no_torque(landing):
    rows = torque_run(landing, {"controller.enabled": False, "controller.engage": 0}, stop=0.5)
    assert np.all(rows[:, 1] == 0.0)
    # and it lands: the comparison is not vacuous.
    assert rows[-1, 2] > 0


@pytest.mark.parametrize("source", [0, 1, 2, 3], ids=["level", "sinusoid", "deck", "input"])
def test_reference_source_selects_the_desired_roll(landing, source):
    """The desired roll of each source (docs/LANDING.md §4): 0; a·sin(2πft); deck.roll; reference.roll,
    the two inputs given as ramps with their derivatives, so their value at t is known in closed form."""
    a, f = 0.07, 0.3
    deck0, deck_rate = 0.02, 0.05
    ref0, ref_rate = -0.03, 0.08
    start = {"reference.source": source, "reference.amplitude": a, "reference.frequency": f,
             "deck.roll": deck0, "deck.rollRate": deck_rate, "reference.roll": ref0, "reference.rollRate": ref_rate}  # fmt: skip
    with landing.instance(start) as fmu:
        fmu.slave.setRealInputDerivatives([landing.vr("deck.roll"), landing.vr("reference.roll")], [1, 1], [deck_rate, ref_rate])
        rows = fmu.run(grid(0.0, 0.3, 1e-2), ["control.desiredRoll"])
    t, desired = rows[:, 0], rows[:, 1]
    expected = {
        0: np.zeros_like(t),
        1: a * np.sin(2 * math.pi * f * t),
        2: deck0 + deck_rate * t,
        3: ref0 + ref_rate * t,
    }[source]
    assert np.max(np.abs(desired - expected)) <= REFERENCE_ABS_TOL, (desired, expected)


def test_held_fuselage_stays_put_while_the_legs_move(landing):
    with landing.instance({"model.holdFuselage": True, "init.roll": 0.1}) as fmu:
        rows = fmu.run(grid(0.0, 0.3, 1e-3), ["fuselage.x", "fuselage.y", "fuselage.roll", "legR.tipDeflection"])
    assert np.all(rows[:, 1:4] == rows[0, 1:4])
    assert rows[0, 3] == 0.1
    assert np.ptp(rows[:, 4]) > 1e-5, "the legs must still bend under gravity"


# ---- experiment setup, discard, rollback -------------------------------------------------------------


def test_setup_experiment_tolerance_sets_the_solver_tolerance(landing):
    with landing.instance(tolerance=3e-7) as fmu:
        assert fmu.get("solver.relativeTolerance") == 3e-7
    with landing.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.setupExperiment, 1.0, 0.0) == fmi2Error
        assert any("solver.relativeTolerance" in r.message for r in fmu.log.errors()), fmu.log.text()


def test_a_defined_stop_time_is_respected(landing):
    with landing.instance(initialize=False) as fmu:
        fmu.slave.setupExperiment(startTime=0.0, stopTime=0.01)
        fmu.slave.enterInitializationMode()
        fmu.slave.exitInitializationMode()
        assert call_status(fmu.slave.doStep, 0.0, 0.01) == fmi2OK
        assert call_status(fmu.slave.doStep, 0.01, 0.01) == fmi2Error
        assert any("stop time" in r.message for r in fmu.log.errors()), fmu.log.text()


def test_a_failed_integration_is_discarded_and_rolled_back(landing):
    with landing.instance({"init.rollRate": 1e200}) as fmu:
        state = fmu.slave.getFMUstate()
        assert call_status(fmu.slave.doStep, 0.0, 0.1) == fmi2Discard
        last = fmu.slave.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
        assert 0.0 <= last < 0.1
        assert fmu.slave.getBooleanStatus(FMI2_TERMINATED)
        assert any("discarded" in r.message for r in fmu.log.records), fmu.log.text()
        assert call_status(fmu.slave.doStep, last, 0.1) == fmi2Error
        fmu.slave.setFMUstate(state)
        assert fmu.get("fuselage.rollRate") == 1e200
        fmu.slave.freeFMUstate(state)


def test_set_state_recovers_from_an_error(landing):
    with landing.instance() as fmu:
        fmu.step_to(0.05)
        state = fmu.slave.getFMUstate()
        expected = fmu.run(grid(0.05, 0.1, 1e-3), ["fuselage.y", "footR.normalForce"])
        assert call_status(fmu.slave.setReal, [landing.vr("fuselage.y")], [1.0]) == fmi2Error
        assert call_status(fmu.slave.setFMUstate, state) == fmi2OK
        fmu.time = 0.05
        again = fmu.run(grid(0.05, 0.1, 1e-3), ["fuselage.y", "footR.normalForce"])
        fmu.slave.freeFMUstate(state)
    assert np.array_equal(expected, again)


# ---- input derivatives at the call level -----------------------------------------------------------


def test_a_new_input_value_without_a_derivative_holds_it(landing):
    """FMI 2.0 §4.2.1: a value set without a new derivative is a constant input (docs/FMU.md §3)."""
    with landing.instance({"reference.source": 3}) as fmu:
        vr = landing.vr("reference.roll")
        fmu.slave.setReal([vr], [0.01])
        fmu.slave.setRealInputDerivatives([vr], [1], [0.2])
        fmu.step_to(0.1)
        assert abs(fmu.get("control.desiredRoll") - (0.01 + 0.2 * 0.1)) <= REFERENCE_ABS_TOL
        fmu.slave.setReal([vr], [0.05])
        fmu.step_to(0.2)
        assert fmu.get("control.desiredRoll") == 0.05


def test_input_derivatives_up_to_the_third_give_the_taylor_cubic(landing):
    """Orders 1-3 at a communication point: after it the input is the Taylor cubic
    u + u1 tau + u2 tau^2/2 + u3 tau^3/6 (a master hands over its cubic interpolant; docs/FMU.md
    section 3)."""
    with landing.instance({"reference.source": 3}) as fmu:
        vr = landing.vr("reference.roll")
        fmu.step_to(0.1)
        fmu.slave.setReal([vr], [0.01])
        fmu.slave.setRealInputDerivatives([vr] * 3, [1, 2, 3], [0.2, -4.0, 30.0])
        fmu.step_to(0.15)
        tau = 0.05
        cubic = 0.01 + 0.2 * tau - 4.0 * tau**2 / 2 + 30.0 * tau**3 / 6
        assert abs(fmu.get("control.desiredRoll") - cubic) <= REFERENCE_ABS_TOL


@pytest.mark.parametrize(
    "name, order",
    [("deck.roll", 4), ("deck.roll", 0), ("fuselage.y", 1), ("controller.kp", 1)],
    ids=["fourth-order", "zeroth-order", "an-output", "a-parameter"],
)
def test_input_derivatives_only_of_orders_one_to_three_and_of_inputs(landing, name, order):
    with landing.instance() as fmu:
        assert call_status(fmu.slave.setRealInputDerivatives, [landing.vr(name)], [order], [1.0]) == fmi2Error
        assert fmu.log.errors(), "refused without a logged reason"
