"""Inputs: first-order input derivatives extrapolate inside a step (canInterpolateInputs), and the
deck reference source follows its inputs (docs/MODEL.md §6)."""

import math

import numpy as np

from fmu_harness import grid

RAMP = 0.4  # N·m/s: disturbance.torque(t) = RAMP·t
STOP = 2.0
COARSE, FINE = 2e-2, 1e-3
# A ramp is extrapolated exactly by its first derivative, so coarse and fine steps agree up to the
# integrator's restarts (relative tolerance 1e-8 of the 0.2 rad roll scale); holding the input
# instead lags the ramp by h/2 and moves the roll by ≫ 1e-6 rad (asserted below).
RAMP_ABS_TOL = 1e-8
HOLD_EFFECT_MIN = 1e-6


def ramp_run(flexgear, step: float, with_derivative: bool) -> float:
    torque = flexgear.vr("disturbance.torque")
    with flexgear.instance() as fmu:
        for t_next in grid(0.0, STOP, step):
            fmu.slave.setReal([torque], [RAMP * fmu.time])
            if with_derivative:
                fmu.slave.setRealInputDerivatives([torque], [1], [RAMP])
            fmu.step_to(float(t_next))
        return fmu.get("fuselage.roll")


def test_input_derivative_extrapolates_a_ramp_exactly(flexgear):
    fine = ramp_run(flexgear, FINE, with_derivative=True)
    coarse = ramp_run(flexgear, COARSE, with_derivative=True)
    held = ramp_run(flexgear, COARSE, with_derivative=False)
    assert abs(coarse - fine) <= RAMP_ABS_TOL, (coarse, fine)
    assert abs(held - fine) >= HOLD_EFFECT_MIN, (held, fine)


# The deck source fed with the default sinusoid's values and first derivatives, every 1 ms, must
# reproduce the sinusoid source. Linear extrapolation over a step misses ½·θ̈_d·h² ≤ 1.4e-7 rad
# of the reference (and θ̇_d, θ̈_d likewise); the closed loop passes it on undamped at most.
# (Measured: 4.6e-8 rad; holding the inputs instead of extrapolating them gives 8.9e-5 rad.)
DECK_ABS_TOL = 5e-7


def test_deck_source_follows_its_inputs(flexgear):
    deck = 2  # reference.source: 1 sinusoid, 2 deck (its description, checked in test_model_description)
    amplitude, frequency = 0.17453292519943295, 0.2
    w = 2 * math.pi * frequency
    names = ["deck.roll", "deck.rollRate", "deck.rollAcceleration"]
    vrs = [flexgear.vr(n) for n in names]
    with flexgear.instance() as sinusoid:
        expected = sinusoid.run(grid(0.0, STOP, FINE), ["fuselage.roll", "control.torque"])
    with flexgear.instance({"reference.source": deck}) as fmu:
        rows = []
        for t_next in grid(0.0, STOP, FINE):
            t = fmu.time
            values = [amplitude * math.sin(w * t), amplitude * w * math.cos(w * t), -amplitude * w * w * math.sin(w * t)]
            rates = [values[1], values[2], -amplitude * w**3 * math.cos(w * t)]
            fmu.slave.setReal(vrs, values)
            fmu.slave.setRealInputDerivatives(vrs, [1, 1, 1], rates)
            fmu.step_to(float(t_next))
            rows.append(fmu.get_reals(["fuselage.roll", "control.torque"]))
    actual = np.array(rows)
    assert np.max(np.abs(actual[:, 0] - expected[1:, 1])) <= DECK_ABS_TOL
    # The deck source is really in use: with the deck inputs left at 0 the roll stays near 0,
    # where the sinusoid source would swing it by 0.17 rad.
    with flexgear.instance({"reference.source": deck}) as idle:
        idle_roll = idle.run(grid(0.0, STOP, FINE), ["fuselage.roll"])[:, 1]
    assert np.max(np.abs(idle_roll)) < 1e-3 < np.max(np.abs(actual[:, 0]))
