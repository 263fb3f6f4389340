"""FlexGear on DeckMotion: `FlexGearOnDeck.ssp` as is in DNV's libcosim (libcosimpy) and in Ecos
(ecospy), and the fmpy master of `examples/deck_coupling.py` against libcosim.

Both engines are Jacobi-type fixed-step masters with zero-order hold and no input derivatives:
after each step from t_k to t_(k+1) they transfer the deck's outputs at t_(k+1), times the SSP's
`LinearTransformation factor="-1"`, into the gear. So at every communication point the gear
computed its step with `deck.roll = -roll(t_k)`, and the master run without derivatives
(`run_master(input_derivatives=False)`) takes exactly the same inputs.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from ssp_engines import built_ssp, ecos_series, inline_parameter_set, libcosim_series, read_ssd

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

from deck_coupling import run_master  # noqa: E402

STEP = 0.01
STOP = 20.0
STEPS = round(STOP / STEP)

# Multiplying by -1 is exact in floating point: the gear sees minus the deck's roll bit for bit.
SIGN_EXACT = 0.0
# The deck must actually roll over the window, or the sign check proves nothing (docs/DECK.md's
# sea state 6 gives a few degrees of roll at the spot).
MEANINGFUL_ROLL = math.radians(1.0)
# `reference.roll` is the current `deck.roll` input when the reference source is the deck;
# allowed: a few ulps of the arithmetic that copies it.
REFERENCE_HOLD = 1e-15
# libcosim's time is integer nanoseconds, the master's t_k = k·h in floating point: the deck is
# evaluated at times a few ulps apart, so its roll differs by ulps of the roll.
TIME_GRID_ROUNDING = 1e-15  # rad
# Same FMUs, same inputs at the same points, same calls: only the order of a few setReal/doStep
# calls differs between the masters, so the end states agree to rounding of the integrator.
SAME_INPUTS_FUSELAGE_ROLL = 1e-12  # rad

GEAR_NAMES = ("deck.roll", "reference.roll", "fuselage.roll")


@pytest.fixture(scope="module")
def ssp_path() -> Path:
    return built_ssp("FlexGearOnDeck.ssp")


@pytest.fixture(scope="module")
def ecos_parameter_set(ssp_path: Path) -> str:
    return inline_parameter_set(read_ssd(ssp_path))


def assert_reference(run: dict[str, np.ndarray]) -> None:
    """With the SSP's `reference.source = 2` (deck) binding applied, the desired roll is the
    gear's current `deck.roll` input. `reference.source` is an Integer because libcosim (0.0.6)
    and Ecos (0.7.2) ignore FMI 2.0 Enumerations: this asserts that the binding reaches the gear."""
    assert np.max(np.abs(run["reference.roll"] - run["deck.roll"])) <= REFERENCE_HOLD


def engine_times() -> np.ndarray:
    """The communication points t_1 .. t_N at which the engine series are sampled."""
    return STEP * np.arange(1, STEPS + 1)


@pytest.fixture(scope="module")
def libcosim_run(ssp_path: Path) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of libcosim's run of the SSP: gear's GEAR_NAMES and deck's `roll`."""
    return libcosim_series(ssp_path, STEP, STEPS, GEAR_NAMES, (), ("roll",))


@pytest.fixture(scope="module")
def ecos_run(ssp_path: Path, ecos_parameter_set: str) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of Ecos' run of the SSP, read by `instance::name` after each step."""
    return ecos_series(ssp_path, ecos_parameter_set, STEP, STEPS, STOP, GEAR_NAMES, (), ("roll",))


def test_libcosim_gear_receives_minus_the_deck_roll(libcosim_run):
    """libcosim's observer reports an input as the value the gear stepped with, set by the
    previous transfer: gear.deck.roll(t_k) = -deck.roll(t_(k-1))."""
    roll, gear_roll = libcosim_run["deck::roll"], libcosim_run["deck.roll"]
    assert np.max(np.abs(roll)) > MEANINGFUL_ROLL
    assert np.max(np.abs(gear_roll[1:] + roll[:-1])) <= SIGN_EXACT


def test_ecos_gear_receives_minus_the_deck_roll(ecos_run):
    """Ecos reports the input as just transferred: gear.deck.roll(t_k) = -deck.roll(t_k)."""
    roll, gear_roll = ecos_run["deck::roll"], ecos_run["deck.roll"]
    assert np.max(np.abs(roll)) > MEANINGFUL_ROLL
    assert np.max(np.abs(gear_roll + roll)) <= SIGN_EXACT


def test_libcosim_reference(libcosim_run):
    assert_reference(libcosim_run)


def test_ecos_reference(ecos_run):
    assert_reference(ecos_run)


def test_fmpy_master_matches_libcosim_and_ecos(libcosim_run, ecos_run):
    """The same system stepped by the fmpy master, tracking the deck as the engines do."""
    master = run_master(stop_time=STOP, step_size=STEP, input_derivatives=False, reference_source=2)
    assert len(master.time) == STEPS + 1 and master.time[-1] == pytest.approx(STOP)
    # The master drives the same deck: its roll series is libcosim's.
    assert np.max(np.abs(master.series["roll"][1:] - libcosim_run["deck::roll"])) <= TIME_GRID_ROUNDING
    end = master.series["fuselage.roll"][-1]
    assert abs(end - libcosim_run["fuselage.roll"][-1]) <= SAME_INPUTS_FUSELAGE_ROLL
    assert abs(end - ecos_run["fuselage.roll"][-1]) <= SAME_INPUTS_FUSELAGE_ROLL


def test_master_passes_minus_the_deck_roll_and_tracks_it():
    """The master's own sign, and `reference.source = deck` selected (the paper's sinusoid
    would not follow the deck)."""
    run = run_master(stop_time=STOP, step_size=STEP, input_derivatives=True)
    assert np.max(np.abs(run.series["roll"])) > MEANINGFUL_ROLL
    assert np.max(np.abs(run.series["deck.roll"] + run.series["roll"])) <= SIGN_EXACT
    assert np.max(np.abs(run.series["reference.roll"] - run.series["deck.roll"])) <= REFERENCE_HOLD


def test_master_refuses_a_bad_step():
    with pytest.raises(ValueError, match="step_size and stop_time must be > 0"):
        run_master(step_size=0.0)
