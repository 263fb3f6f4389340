"""FlexGearLanding.fmu: the landing does not depend on the communication grid
(canHandleVariableCommunicationStepSize), and deck inputs given with first-order derivatives are
extrapolated inside a step (canInterpolateInputs; docs/FMU.md §2-§3, docs/LANDING.md §2)."""

import numpy as np
import pytest

import landing_spec as spec
from fmu_harness import grid

STOP = 5.0
# The integrator settings of these runs, set by the test: the local error of a state is kept below
# ABSOLUTE + RELATIVE·|y|, per state unit (m, rad, m/s, rad/s).
RELATIVE, ABSOLUTE = 1e-6, 1e-6
SOLVER = {"solver.relativeTolerance": RELATIVE, "solver.absoluteTolerance": ABSOLUTE}
# The states' magnitudes in the default landing: height 0.35 m, sink rate 0.5 m/s, joint angles
# below 0.3 rad. The local error bound of a state is then at most:
STATE_ERROR = ABSOLUTE + RELATIVE * 0.5
# Different communication points restart the integrator at different times, so two runs differ by
# their global errors, a few local errors over this damped landing. Measured over the grids below:
# at most 0.36 of the bounds computed with a factor 1 (maxStressRatio), 0.11 (maxNormalForce),
# 0.03 (fuselage.y, deckClearance, maxSpread), below 0.01 for the other lengths, angles, rates and
# the touchdown time; a grid-dependent bug (an input held, a time drift, a metric sampled at
# communication points only) is far above (the held deck below: 60 bounds of peak force, 1800
# bounds of slide).
GLOBAL_ERROR_FACTOR = 3.0

D = spec.DEFAULTS
EI = D["leg.youngsModulus"] * D["leg.links"] * D["leg.width"] * D["leg.thickness"] ** 3 / 12
# Stress ratio per radian of a joint angle: the stiffest joint of Su's PRB 3R chain (docs/LANDING.md
# §1, k = 3.51 EI/l) over the section modulus n w t²/6 and the allowable stress σ_y/S.F.
STRESS_RATIO_PER_RAD = (6 * 3.51 * EI / D["leg.length"]) / (
    D["leg.links"] * D["leg.width"] * D["leg.thickness"] ** 2 * D["leg.yieldStrength"] / D["leg.safetyFactor"]
)
# How an error of STATE_ERROR in the states shows in each compared output:
SENSITIVITY = {
    "landing.touchdownTime": 1 / D["init.sinkRate"],  # a height error crossed at the sink rate [s/m]
    "landing.maxStressRatio": STRESS_RATIO_PER_RAD,  # [1/rad]
    "landing.maxNormalForce": D["contact.stiffness"],  # k_c δ [N/m]
    "landing.maxSlide": 1.0,  # lengths [m/m]
    "landing.maxSpread": 1.0,
    "landing.maxRollError": 1.0,  # angles [rad/rad]
    "fuselage.x": 1.0,
    "fuselage.y": 1.0,
    "fuselage.roll": 1.0,
    "fuselage.deckClearance": 1.0,
    "fuselage.xRate": 1.0,  # rates [(m/s)/(m/s)]
    "fuselage.yRate": 1.0,
}
COMPARED = list(SENSITIVITY)
BOUND = {name: GLOBAL_ERROR_FACTOR * STATE_ERROR * s for name, s in SENSITIVITY.items()}


def final_values(landing, points, start=None, deck=None) -> dict:
    """The compared outputs at the last point; `deck(fmu)` is called before every step."""
    with landing.instance({**SOLVER, **(start or {})}) as fmu:
        for t_next in points:
            if deck is not None:
                deck(fmu)
            fmu.step_to(float(t_next))
        assert fmu.log.errors() == []
        return dict(zip(COMPARED, fmu.get_reals(COMPARED), strict=True)) | {"time": fmu.time}


def deviations(actual: dict, expected: dict) -> dict:
    """|actual - expected| over each output's bound, for those above 1, with the values."""
    ratios = {n: abs(actual[n] - expected[n]) / BOUND[n] for n in COMPARED}
    return {n: (f"{r:.2g} x bound", actual[n], expected[n]) for n, r in ratios.items() if r > 1}


@pytest.fixture(scope="module")
def one_ms(landing):
    return final_values(landing, grid(0.0, STOP, 1e-3))


def irregular_points(seed: int) -> np.ndarray:
    """Steps drawn between 0.1 ms and 20 ms, ending on STOP."""
    rng = np.random.default_rng(seed)
    points = np.cumsum(rng.uniform(1e-4, 2e-2, size=1000))
    return np.append(points[points < STOP - 1e-4], STOP)


def test_the_default_landing_really_lands(one_ms):
    """Guards the comparison: the run contains the touchdown, the impact and the settling."""
    assert 0.0 < one_ms["landing.touchdownTime"] < 0.2
    assert one_ms["landing.maxNormalForce"] > 100.0
    assert one_ms["landing.maxStressRatio"] > 0.1


@pytest.mark.parametrize("interval", [1e-2, 0.1, 0.5])
def test_coarser_fixed_steps_give_the_same_landing(landing, one_ms, interval):
    assert deviations(final_values(landing, grid(0.0, STOP, interval)), one_ms) == {}


@pytest.mark.parametrize("seed", [434, 2025])
def test_irregular_steps_give_the_same_landing(landing, one_ms, seed):
    assert deviations(final_values(landing, irregular_points(seed)), one_ms) == {}


# ---- a deck in uniform motion: input derivatives --------------------------------------------------

DECK_STOP = 2.0  # the impact and the first settling (touchdown at about 62 ms)
DECK_STEP = 1e-2  # 10 ms: a held input lags the deck by up to DECK_STEP·v
DECK_START = (0.3, -0.1)  # landing spot at the start [m]
DECK_VELOCITY = (1.0, -0.2)  # sway 1 m/s, the deck sinking at 0.2 m/s
RELATIVE_SINK = D["init.sinkRate"]
# In the deck's frame, a translation at constant velocity, the physics is the still-deck landing
# (Galilean invariance: gravity and the deck's normal are the same), provided the start velocity
# relative to the deck is the still case's: inertial (vx, vy - 0.5 m/s).
MOVING_START = {
    "deck.x": DECK_START[0], "deck.y": DECK_START[1],
    "deck.xRate": DECK_VELOCITY[0], "deck.yRate": DECK_VELOCITY[1],
    "init.lateralVelocity": DECK_VELOCITY[0], "init.sinkRate": RELATIVE_SINK - DECK_VELOCITY[1],
}  # fmt: skip
# Holding the deck's position over a 10 ms step instead moves the landing spot in jumps of 10 mm
# sideways and 2 mm down: measured +53 N of peak foot force (+12 %) and 8 mm of spurious slide,
# where the extrapolated deck agrees with the still one to the bounds above.
HOLD_EFFECT_MIN = {"landing.maxNormalForce": 10.0, "landing.maxSlide": 1e-3}


def moving_deck(hold: bool):
    names = ["deck.x", "deck.y", "deck.xRate", "deck.yRate"]

    def feed(fmu):
        t = fmu.time
        vrs = [fmu.fmu.vr(n) for n in names]
        x, y = (DECK_START[i] + DECK_VELOCITY[i] * t for i in range(2))
        fmu.slave.setReal(vrs, [x, y, *DECK_VELOCITY])
        if not hold:
            fmu.slave.setRealInputDerivatives(vrs[:2], [1, 1], list(DECK_VELOCITY))

    return feed


def in_deck_frame(values: dict) -> dict:
    t = values["time"]
    moved = dict(values)
    moved["fuselage.x"] -= DECK_START[0] + DECK_VELOCITY[0] * t
    moved["fuselage.y"] -= DECK_START[1] + DECK_VELOCITY[1] * t
    moved["fuselage.xRate"] -= DECK_VELOCITY[0]
    moved["fuselage.yRate"] -= DECK_VELOCITY[1]
    return moved


@pytest.fixture(scope="module")
def still_deck(landing):
    return final_values(landing, grid(0.0, DECK_STOP, DECK_STEP))


def test_a_deck_in_uniform_motion_lands_the_gear_as_a_still_one(landing, still_deck):
    moving = final_values(landing, grid(0.0, DECK_STOP, DECK_STEP), MOVING_START, moving_deck(hold=False))
    assert deviations(in_deck_frame(moving), still_deck) == {}


def test_holding_the_deck_inputs_gives_a_worse_landing(landing, still_deck):
    held = in_deck_frame(final_values(landing, grid(0.0, DECK_STOP, DECK_STEP), MOVING_START, moving_deck(hold=True)))
    worse = {n: held[n] - still_deck[n] for n in HOLD_EFFECT_MIN}
    assert all(worse[n] >= HOLD_EFFECT_MIN[n] for n in HOLD_EFFECT_MIN), worse
