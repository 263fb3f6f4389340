"""FlexGearLanding on DeckMotion: `FlexGearLandingOnDeck.ssp` as is in DNV's libcosim (libcosimpy)
and in Ecos (ecospy), and the fmpy master of `examples/deck_landing.py` against both.

Both engines are Jacobi-type fixed-step masters with zero-order hold and no input derivatives:
after each step from t_k to t_(k+1) they transfer the deck's outputs at t_(k+1), times the SSP's
`LinearTransformation` factor, into the gear. Before the first step they transfer them in
initialization mode, where FlexGearLanding places the UAV on the deck pose it reads
(docs/LANDING.md §5). The master run without derivatives (`run_landing(input_derivatives=False)`)
takes exactly the same inputs at the same points.

The sea window is the SSP's own binding (DeckMotion's `timeOffset`, read from the SSD here), the
sea state DeckMotion's default (6), the landing FlexGearLanding's default (0.05 m clearance,
0.5 m/s sink rate, level reference), over the SSP's default experiment of 5 s at the landing
model's default step of 1 ms.
"""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

from fmu_harness import BUILD_COMMAND, fmu_dir

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

import landing_drawing  # noqa: E402
from deck_landing import run_landing, slide  # noqa: E402

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
NANOSECONDS_PER_SECOND = 1_000_000_000
# FlexGearLanding's default communication step (its DefaultExperiment stepSize): the contact
# (2e5 N/m on a 20 kg vehicle, about 16 Hz per foot, and the legs' modes) is resolved inside
# the FMU; 1 ms keeps the zero-order hold of the deck's motion (at most 3 m/s) below 3 mm.
STEP = 0.001

# docs/LANDING.md §2, written out here: gear input <- sign × DeckMotion output.
DOCUMENTED_SIGNS = {
    "deck.x": ("sway", 1.0),
    "deck.y": ("heave", -1.0),
    "deck.roll": ("roll", -1.0),
    "deck.xRate": ("swayRate", 1.0),
    "deck.yRate": ("heaveRate", -1.0),
    "deck.rollRate": ("rollRate", -1.0),
    "deck.rollAcceleration": ("rollAcceleration", -1.0),
}
GEAR_REALS = tuple(DOCUMENTED_SIGNS) + (
    "fuselage.x",
    "fuselage.y",
    "fuselage.roll",
    "fuselage.deckClearance",
    "landing.touchdownTime",
    "landing.maxStressRatio",
    "landing.maxNormalForce",
    "landing.maxSlide",
)
GEAR_BOOLEANS = ("footR.inContact", "footL.inContact", "landing.tippedOver")
DECK_REALS = tuple(deck for deck, _ in DOCUMENTED_SIGNS.values())

# Multiplying by ±1 is exact in floating point: the gear sees the signed deck values bit for bit.
SIGN_EXACT = 0.0
# The window must move the deck, or the sign checks prove little: docs/DECK.md's sea state 6
# heaves the spot metres and rolls it degrees over a 5 s window.
MEANINGFUL_HEAVE_RANGE = 0.5  # m
MEANINGFUL_ROLL = math.radians(1.0)
# Landing in the window: the first contact within the first second (0.05 m clearance, a 0.5 m/s
# sink rate and a deck heaving at up to about 2.5 m/s close the gap in well under a second;
# a gear placed somewhere else than on the initial deck pose would miss this).
TOUCHDOWN_WITHIN = 1.0  # s
# The legs must stay elastic: a stress ratio of 1 is yield (legR.stressRatio's definition).
YIELD = 1.0
# The engines and the master evaluate the same FMUs on the same inputs at the same points, but
# libcosim's time is integer nanoseconds and the master's t_k = k·h is floating point, so the deck
# is evaluated at times a few ulps apart, and the gear's adaptive integrator (relative tolerance
# 1e-6) may take other internal steps. Measured: the end states agree to about 1e-12 m and
# touchdown to 1e-12 s; allowed is 1e-9 m, a thousand times that and a micrometre-scale slack
# far below the millimetre scale the landing is judged on.
SAME_INPUTS_POSITION = 1e-9  # m
SAME_INPUTS_ROLL = 1e-9  # rad
SAME_INPUTS_TIME = 1e-9  # s
# The metrics are maxima held over the run; the same slack relative to their size.
SAME_INPUTS_RELATIVE = 1e-9


@pytest.fixture(scope="module")
def ssp_path() -> Path:
    path = fmu_dir() / "FlexGearLandingOnDeck.ssp"
    if not path.is_file():
        pytest.fail(f"{path} does not exist. Build it first, from the repository root: {BUILD_COMMAND}", pytrace=False)
    return path


@pytest.fixture(scope="module")
def ssd(ssp_path: Path) -> ET.Element:
    with zipfile.ZipFile(ssp_path) as archive:
        return ET.fromstring(archive.read("SystemStructure.ssd"))


@pytest.fixture(scope="module")
def stop_time(ssd: ET.Element) -> float:
    """The SSP's default experiment: 0 to 5 s."""
    (experiment,) = ssd.iter(f"{SSD}DefaultExperiment")
    assert float(experiment.get("startTime")) == 0.0
    return float(experiment.get("stopTime"))


@pytest.fixture(scope="module")
def steps(stop_time: float) -> int:
    return round(stop_time / STEP)


@pytest.fixture(scope="module")
def time_offset(ssd: ET.Element) -> float:
    """DeckMotion's `timeOffset` as the SSP binds it (the master runs the same window)."""
    values = [
        p.find(f"{SSV}Real").get("value")
        for p in ssd.iter(f"{SSV}Parameter")
        if p.get("name") == "timeOffset"
    ]
    (value,) = values
    return float(value)


@pytest.fixture(scope="module")
def parameter_set(ssd: ET.Element) -> str:
    """The name of the SSD's inline parameter set: Ecos applies a set only when `init` names it."""
    (name,) = {s.get("name") for s in ssd.iter(f"{SSV}ParameterSet")}
    return name


def test_ssd_connects_the_documented_signs(ssd: ET.Element):
    """The SSD as shipped (not the Rust table that wrote it) against docs/LANDING.md §2."""
    found = {}
    for connection in ssd.iter(f"{SSD}Connection"):
        transformation = connection.find(f"{SSC}LinearTransformation")
        assert (connection.get("startElement"), connection.get("endElement")) == ("deck", "gear")
        assert float(transformation.get("offset")) == 0.0
        found[connection.get("endConnector")] = (connection.get("startConnector"), float(transformation.get("factor")))
    assert found == DOCUMENTED_SIGNS


@pytest.fixture(scope="module")
def libcosim_run(ssp_path: Path, steps: int) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of libcosim's run of the SSP (libcosim applies every parameter set)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(STEP * NANOSECONDS_PER_SECOND)
    execution = CosimExecution.from_ssp_file(str(ssp_path), step_size=step_ns)
    assert execution.num_slaves() == 2
    gear = execution.slave_index_from_instance_name("gear")
    deck = execution.slave_index_from_instance_name("deck")
    gear_vr = {v.name.decode(): v.reference for v in execution.slave_variables(gear)}
    deck_vr = {v.name.decode(): v.reference for v in execution.slave_variables(deck)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    rows = []
    for _ in range(steps):
        assert execution.step(step_count=1), execution.status()
        rows.append(
            [
                *observer.last_real_values(gear, [gear_vr[n] for n in GEAR_REALS]),
                *observer.last_boolean_values(gear, [gear_vr[n] for n in GEAR_BOOLEANS]),
                *observer.last_real_values(deck, [deck_vr[n] for n in DECK_REALS]),
            ]
        )
    assert execution.status().current_time == steps * step_ns
    names = GEAR_REALS + GEAR_BOOLEANS + tuple(f"deck::{n}" for n in DECK_REALS)
    return dict(zip(names, np.array(rows, dtype=float).T))


@pytest.fixture(scope="module")
def ecos_run(ssp_path: Path, parameter_set: str, steps: int, stop_time: float) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of Ecos' run of the SSP with its parameter set, read by `instance::name`."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("err")
    rows = []
    with EcosSimulation(ssp_path=str(ssp_path), step_size=STEP) as simulation:
        assert simulation.init(parameter_set=parameter_set), EcosLib.get_last_error()
        for _ in range(steps):
            simulation.step(1)
            rows.append(
                [simulation.get_real(f"gear::{n}") for n in GEAR_REALS]
                + [float(simulation.get_bool(f"gear::{n}")) for n in GEAR_BOOLEANS]
                + [simulation.get_real(f"deck::{n}") for n in DECK_REALS]
            )
        end_time = simulation.get_time()
        simulation.terminate()
    assert end_time == pytest.approx(stop_time, rel=1e-12)
    names = GEAR_REALS + GEAR_BOOLEANS + tuple(f"deck::{n}" for n in DECK_REALS)
    return dict(zip(names, np.array(rows, dtype=float).T))


@pytest.fixture(scope="module")
def master_run(stop_time: float, time_offset: float):
    """The example's master on the same window, holding the inputs over each step as the engines do."""
    return run_landing(stop_time=stop_time, step_size=STEP, time_offset=time_offset, input_derivatives=False)


def assert_signed_inputs(run: dict[str, np.ndarray], lag: int) -> None:
    """gear.<input>(t_k) = sign · deck.<output>(t_(k - lag)), exactly, for all seven."""
    assert np.ptp(run["deck::heave"]) > MEANINGFUL_HEAVE_RANGE
    assert np.max(np.abs(run["deck::roll"])) > MEANINGFUL_ROLL
    for gear_input, (deck_output, sign) in DOCUMENTED_SIGNS.items():
        received, sent = run[gear_input][lag:], run[f"deck::{deck_output}"][: len(run[gear_input]) - lag]
        assert np.max(np.abs(received - sign * sent)) <= SIGN_EXACT, gear_input


def assert_landed(run: dict[str, np.ndarray]) -> None:
    touchdown = run["landing.touchdownTime"][-1]
    assert 0.0 < touchdown < TOUCHDOWN_WITHIN
    assert run["footR.inContact"][-1] == 1.0 and run["footL.inContact"][-1] == 1.0
    assert not run["landing.tippedOver"].any()
    assert np.min(run["fuselage.deckClearance"]) > 0.0
    assert run["landing.maxStressRatio"][-1] < YIELD


def test_libcosim_gear_receives_the_signed_deck_motion(libcosim_run):
    """libcosim's observer reports an input as the value the gear stepped with, set by the
    previous transfer: gear.deck.y(t_k) = -deck.heave(t_(k-1)) and so on."""
    assert_signed_inputs(libcosim_run, lag=1)


def test_ecos_gear_receives_the_signed_deck_motion(ecos_run):
    """Ecos reports the input as just transferred: gear.deck.y(t_k) = -deck.heave(t_k)."""
    assert_signed_inputs(ecos_run, lag=0)


def test_libcosim_lands_the_uav(libcosim_run):
    assert_landed(libcosim_run)


def test_ecos_lands_the_uav(ecos_run):
    assert_landed(ecos_run)


def test_ecos_applies_the_sea_window_only_when_asked(ssp_path: Path, ecos_run, time_offset: float):
    """The `timeOffset` binding reaches DeckMotion: without the parameter set Ecos runs the sea
    from t = 0, whose heave differs; with it, the deck is libcosim's (which applies all sets)."""
    from ecospy import EcosLib, EcosSimulation

    assert time_offset != 0.0
    with EcosSimulation(ssp_path=str(ssp_path), step_size=STEP) as simulation:
        assert simulation.init(), EcosLib.get_last_error()
        simulation.step(1)
        unbound = simulation.get_real("deck::heave")
        simulation.terminate()
    assert abs(unbound - ecos_run["deck::heave"][0]) > MEANINGFUL_HEAVE_RANGE / 100


def test_engines_drive_the_same_deck(libcosim_run, ecos_run, master_run):
    """All three masters run the same window of the same sea (heave at t_1 .. t_N)."""
    master_heave = master_run["heave"][1:]
    for run in (libcosim_run, ecos_run):
        assert np.max(np.abs(run["deck::heave"] - master_heave)) <= SAME_INPUTS_POSITION


@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_fmpy_master_matches_the_engine(engine, libcosim_run, ecos_run, master_run):
    """The same landing stepped by the example's master (inputs held over each step)."""
    run = {"libcosim": libcosim_run, "ecos": ecos_run}[engine]
    assert_landed({**{n: master_run[n][1:] for n in GEAR_REALS + GEAR_BOOLEANS}})
    for name, tolerance in (
        ("fuselage.x", SAME_INPUTS_POSITION),
        ("fuselage.y", SAME_INPUTS_POSITION),
        ("fuselage.roll", SAME_INPUTS_ROLL),
    ):
        assert np.max(np.abs(master_run[name][1:] - run[name])) <= tolerance, name
    assert abs(master_run.final("landing.touchdownTime") - run["landing.touchdownTime"][-1]) <= SAME_INPUTS_TIME
    for name in ("landing.maxStressRatio", "landing.maxNormalForce", "landing.maxSlide"):
        assert master_run.final(name) == pytest.approx(run[name][-1], rel=SAME_INPUTS_RELATIVE), name
    np.testing.assert_array_equal(master_run["footR.inContact"][1:], run["footR.inContact"])
    np.testing.assert_array_equal(master_run["footL.inContact"][1:], run["footL.inContact"])
