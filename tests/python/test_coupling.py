"""FlexGear on DeckMotion: `FlexGearOnDeck.ssp` as is in DNV's libcosim (libcosimpy) and in Ecos
(ecospy), and the fmpy master of `examples/deck_coupling.py` against libcosim; and a copy of the
SSP that also binds DeckMotion's Integer `spectrum` to the regular wave, run in both engines.

Both engines are Jacobi-type fixed-step masters with zero-order hold and no input derivatives:
after each step from t_k to t_(k+1) they transfer the deck's outputs at t_(k+1), times the SSP's
`LinearTransformation factor="-1"`, into the gear. So at every communication point the gear
computed its step with `deck.roll = -roll(t_k)`, and the master run without derivatives
(`run_master(input_derivatives=False)`) takes exactly the same inputs.
"""

from __future__ import annotations

import copy
import math
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

from ssp_engines import SSV, built_ssp, ecos_series, inline_parameter_set, libcosim_series, read_ssd

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

from deck_coupling import run_master  # noqa: E402

SSD_URI = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_URI = "http://ssp-standard.org/SSP1/SystemStructureCommon"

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
DECK_NAMES = ("roll", "rollAcceleration")

# DeckMotion's `spectrum` code of one regular wave of height Hs and period Tp along `heading`
# (its description: 1 Bretschneider/ITTC, 2 JONSWAP, 3 regular wave). An Integer, not an
# Enumeration, so that an SSP binding reaches the FMU in libcosim and Ecos.
REGULAR_WAVE = 3
# More than half the regular wave's encounter period (2 pi / w_e = 9.2 s): the roll swings through
# zero and a peak.
REGULAR_STOP = 5.0
REGULAR_STEPS = round(REGULAR_STOP / STEP)
# docs/DECK.md §2: the regular wave of DeckMotion's defaults (sea state 6: Tp = 12.4 s; 15 kn;
# heading 150 deg) is met at w_e = w - (w^2/g) U cos(beta).
_WAVE_FREQUENCY = 2 * math.pi / 12.4  # rad/s
_SPEED = 15 * 1852 / 3600  # m/s
_GRAVITY = 9.80665  # m/s^2
ENCOUNTER_FREQUENCY = _WAVE_FREQUENCY - _WAVE_FREQUENCY**2 / _GRAVITY * _SPEED * math.cos(math.radians(150))
# One sinusoid at w_e: rollAcceleration = -w_e^2 roll, to the rounding of two evaluations of the
# same complex amplitude and of w_e, relative to the peak acceleration (measured: 0 in both engines).
ONE_SINUSOID = 1e-12
# The default irregular sea (200 components) is far from one sinusoid at w_e: measured 0.59 of the
# peak acceleration in both engines over the 20 s window, and as much with the binding when
# DeckMotion declared `spectrum` an Enumeration (the engines ignored it); asserted: 0.05.
IRREGULAR_SEA = 0.05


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
    return libcosim_series(ssp_path, STEP, STEPS, GEAR_NAMES, (), DECK_NAMES)


@pytest.fixture(scope="module")
def ecos_run(ssp_path: Path, ecos_parameter_set: str) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of Ecos' run of the SSP, read by `instance::name` after each step."""
    return ecos_series(ssp_path, ecos_parameter_set, STEP, STEPS, STOP, GEAR_NAMES, (), DECK_NAMES)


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


def with_deck_spectrum(ssp_path: Path, out: Path, code: int) -> Path:
    """A copy of the SSP whose `deck` component also binds `spectrum = code` (an `ssv:Integer`
    in a copy of the gear's inline parameter set, so the set keeps its one name)."""
    with zipfile.ZipFile(ssp_path) as archive:
        entries = {info: archive.read(info) for info in archive.infolist()}
    ssd = read_ssd(ssp_path)
    for prefix, uri in (("ssd", SSD_URI), ("ssc", SSC_URI), ("ssv", SSV[1:-1])):
        ET.register_namespace(prefix, uri)
    components = {c.get("name"): c for c in ssd.iter(f"{{{SSD_URI}}}Component")}
    bindings = copy.deepcopy(components["gear"].find(f"{{{SSD_URI}}}ParameterBindings"))
    (parameter,) = bindings.iter(f"{SSV}Parameter")
    parameter.set("name", "spectrum")
    parameter.find(f"{SSV}Integer").set("value", str(code))
    components["deck"].append(bindings)
    with zipfile.ZipFile(out, "w") as archive:
        for info, data in entries.items():
            if info.filename == "SystemStructure.ssd":
                data = ET.tostring(ssd, encoding="UTF-8", xml_declaration=True)
            archive.writestr(info, data)
    return out


@pytest.fixture(scope="module")
def regular_ssp_path(ssp_path: Path, tmp_path_factory) -> Path:
    return with_deck_spectrum(ssp_path, tmp_path_factory.mktemp("ssp") / "FlexGearOnRegularSea.ssp", REGULAR_WAVE)


def one_sinusoid_residual(run: dict[str, np.ndarray]) -> float:
    """max |rollAcceleration + w_e^2 roll| of the deck, relative to its peak acceleration: 0 to
    rounding for one regular wave met at w_e, of order 1 for an irregular sea."""
    roll, acceleration = run["deck::roll"], run["deck::rollAcceleration"]
    assert np.max(np.abs(roll)) > MEANINGFUL_ROLL
    return float(np.max(np.abs(acceleration + ENCOUNTER_FREQUENCY**2 * roll)) / np.max(np.abs(acceleration)))


def test_the_default_sea_is_not_one_sinusoid(libcosim_run, ecos_run):
    """Without the binding both engines run DeckMotion's default irregular sea, which the
    one-sinusoid check below tells apart."""
    assert one_sinusoid_residual(libcosim_run) > IRREGULAR_SEA
    assert one_sinusoid_residual(ecos_run) > IRREGULAR_SEA


@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_an_ssp_binding_of_spectrum_gives_the_regular_wave(regular_ssp_path, engine):
    """`spectrum = 3` bound in the SSP reaches DeckMotion in libcosim and in Ecos: the deck rolls
    as one sinusoid at the regular wave's encounter frequency. An engine that ignored the value
    (as both ignore an Enumeration) would run the default irregular sea and fail."""
    if engine == "libcosim":
        run = libcosim_series(regular_ssp_path, STEP, REGULAR_STEPS, GEAR_NAMES, (), DECK_NAMES)
    else:
        parameter_set = inline_parameter_set(read_ssd(regular_ssp_path))
        run = ecos_series(regular_ssp_path, parameter_set, STEP, REGULAR_STEPS, REGULAR_STOP, GEAR_NAMES, (), DECK_NAMES)
    assert one_sinusoid_residual(run) <= ONE_SINUSOID
    # The gear's own binding (reference.source = 2) still applies next to the deck's.
    assert_reference(run)


def test_master_refuses_a_bad_step():
    with pytest.raises(ValueError, match="step_size and stop_time must be > 0"):
        run_master(step_size=0.0)
