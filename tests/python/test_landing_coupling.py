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

import dataclasses
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from ssp_engines import SSV, built_ssp, ecos_series, inline_parameter_set, libcosim_series, read_ssd

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

import landing_drawing  # noqa: E402
from deck_landing import run_landing, slide  # noqa: E402

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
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
    "footR.position.x",
    "footR.position.y",
    "footL.position.x",
    "footL.position.y",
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
# FlexGearLanding's default foot.radius (docs/LANDING.md §7); the SSP binds no other.
FOOT_RADIUS = 0.01  # m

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
# A foot is on the deck at the end when its disc is within this of the deck line. Held inputs
# (zero-order hold) move the deck in steps: at the end of the window it rises at about 1 m/s,
# i.e. 1 mm per 1 ms step, about twice the 0.5 mm a foot sinks in under its share of the weight,
# so right after a step the foot has just left the held deck and right after the transfer it is
# 1 mm into the new one: `footR.inContact` flickers with the reading moment (libcosim reads before
# the transfer, Ecos after). A bounce or a tip-over would lift a foot centimetres.
FOOT_ON_DECK = 2e-3  # m
# The engines and the master evaluate the same FMUs on the same inputs at the same points, but
# libcosim's time is integer nanoseconds and the master's t_k = k·h floating point, so the deck is
# evaluated at times a few ulps apart. The held deck makes the feet chatter (above), and the
# gear's adaptive integrator amplifies those ulps up to its tolerance (1e-6, the rates to ω₁
# times it): measured over the 5 s, the fuselage positions of libcosim, Ecos and two fmpy masters
# agree to 2.3e-7 m and the roll to 1.7e-7 rad (the chatter rocks the fuselage on its legs),
# touchdown to 3e-13 s, the peak foot force (a maximum over the chatter's spikes) to 1.1 N of
# 827 N (0.14 %), stress ratio and slide to 2.3e-6 relative. Allowed: the tolerance for the
# positions and the roll, about 50 times the rest, still far below the millimetre and per-cent
# scale the landing is judged on. The deck's heave, the same function evaluated at those times,
# agrees to 3e-13 m.
SAME_INPUTS_POSITION = 1e-7  # m (the deck's heave)
SAME_INPUTS_GEAR_POSITION = 1e-6  # m (the fuselage)
SAME_INPUTS_ROLL = 1e-6  # rad
SAME_INPUTS_TIME = 1e-9  # s
SAME_INPUTS_PEAK_FORCE = 1e-2  # relative
SAME_INPUTS_SMOOTH_METRIC = 5e-5  # relative (stress ratio, slide)


@pytest.fixture(scope="module")
def ssp_path() -> Path:
    return built_ssp("FlexGearLandingOnDeck.ssp")


@pytest.fixture(scope="module")
def ssd(ssp_path: Path) -> ET.Element:
    return read_ssd(ssp_path)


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
    return inline_parameter_set(ssd)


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
    return libcosim_series(ssp_path, STEP, steps, GEAR_REALS, GEAR_BOOLEANS, DECK_REALS)


@pytest.fixture(scope="module")
def ecos_run(ssp_path: Path, parameter_set: str, steps: int, stop_time: float) -> dict[str, np.ndarray]:
    """Series at t_1 .. t_N of Ecos' run of the SSP with its parameter set, read by `instance::name`."""
    return ecos_series(ssp_path, parameter_set, STEP, steps, stop_time, GEAR_REALS, GEAR_BOOLEANS, DECK_REALS)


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


def foot_gaps(run: dict[str, np.ndarray], k: int, foot_radius: float) -> list[float]:
    """Each foot disc's gap to the deck line at sample k (docs/LANDING.md §3, from the positions)."""
    phi = run["deck.roll"][k]
    normal = np.array([-math.sin(phi), math.cos(phi)])
    spot = np.array([run["deck.x"][k], run["deck.y"][k]])
    return [
        float((np.array([run[f"foot{s}.position.x"][k], run[f"foot{s}.position.y"][k]]) - spot) @ normal) - foot_radius
        for s in "RL"
    ]


def assert_landed(run: dict[str, np.ndarray]) -> None:
    """Touchdown set early, both feet on the deck at the end, no tip-over, the legs elastic."""
    touchdown = run["landing.touchdownTime"][-1]
    assert 0.0 < touchdown < TOUCHDOWN_WITHIN
    for gap in foot_gaps(run, -1, FOOT_RADIUS):
        assert abs(gap) <= FOOT_ON_DECK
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
    assert_landed(master_run.series)
    for name, tolerance in (
        ("fuselage.x", SAME_INPUTS_GEAR_POSITION),
        ("fuselage.y", SAME_INPUTS_GEAR_POSITION),
        ("fuselage.roll", SAME_INPUTS_ROLL),
    ):
        assert np.max(np.abs(master_run[name][1:] - run[name])) <= tolerance, name
    assert abs(master_run.final("landing.touchdownTime") - run["landing.touchdownTime"][-1]) <= SAME_INPUTS_TIME
    peak = master_run.final("landing.maxNormalForce")
    assert peak == pytest.approx(run["landing.maxNormalForce"][-1], rel=SAME_INPUTS_PEAK_FORCE)
    for name in ("landing.maxStressRatio", "landing.maxSlide"):
        assert master_run.final(name) == pytest.approx(run[name][-1], rel=SAME_INPUTS_SMOOTH_METRIC), name


@pytest.fixture(scope="module")
def smooth_run(stop_time: float, time_offset: float):
    """The example's default run: exact input derivatives, the deck extrapolated inside each step."""
    return run_landing(stop_time=stop_time, step_size=STEP, time_offset=time_offset)


def test_master_with_derivatives_lands_and_passes_the_signed_deck(smooth_run):
    """The example's default: exact input derivatives, inputs signed as documented (exactly, at
    every point), and the landing of docs/LANDING.md in the sea window, both feet in contact."""
    run = smooth_run
    for gear_input, (deck_output, sign) in list(DOCUMENTED_SIGNS.items())[:3]:
        assert np.max(np.abs(run[gear_input] - sign * run[deck_output])) <= SIGN_EXACT, gear_input
    assert_landed(run.series)
    assert run.final("footR.inContact") == 1.0 and run.final("footL.inContact") == 1.0
    assert run.final("landing.maxStressRatio") < YIELD


def test_master_refuses_a_bad_step():
    with pytest.raises(ValueError, match="step_size and stop_time must be > 0"):
        run_landing(step_size=0.0)


# ---- the example's derived quantities and drawings --------------------------------------------

# The drawing's legs start at roots computed from docs/MODEL.md §1 and the fuselage pose; the
# foot's offset normal to the clamp is then the FMU's `legR.tipDeflection` (the tip's displacement
# normal to e_i in the body frame) up to the rounding of a few products of metre-sized numbers.
GEOMETRY_ROUNDING = 1e-12  # m
# `landing.maxSlide` is the FMU's maximum over its internal steps from the instant both feet
# touched, `slide()` is sampled every 1 ms from the first sample with both feet down: the contact
# midpoint moves at up to about 1 m/s right after touchdown (one foot sliding outward at up to
# 2 m/s, the other sticking), so the reference may be off by up to 1 mm and the sampled maximum
# miss up to 0.5 mm. (Measured: 0.6 mm.)
SAMPLED_MAXIMUM = 2e-3  # m


def test_drawn_foot_offset_is_the_fmus_tip_deflection(smooth_run):
    """The drawing's root and clamp frame (landing_drawing.leg_frames) against the FMU: the foot's
    offset normal to the clamp is `leg<i>.tipDeflection` at every sample, both legs."""
    for side in "RL":
        deflection = smooth_run[f"leg{side}.tipDeflection"]
        assert np.max(np.abs(deflection)) > 0.01, "the legs must bend for this to prove anything"
        drawn = np.array([landing_drawing.leg_curve(smooth_run, k, side)[1] for k in range(len(smooth_run.time))])
        assert np.max(np.abs(drawn - deflection)) <= GEOMETRY_ROUNDING, side


def test_slide_from_the_feet_reaches_the_fmus_max_slide(smooth_run):
    """`deck_landing.slide` (from the feet's positions and the deck pose) against the FMU's
    `landing.maxSlide` (docs/LANDING.md §6): the largest magnitude is the same metric."""
    computed = slide(smooth_run)
    assert np.isnan(computed[0]), "no slide before both feet touched"
    assert abs(np.nanmax(np.abs(computed)) - smooth_run.final("landing.maxSlide")) <= SAMPLED_MAXIMUM


class _Pose:
    """A hand-made LandingRun stand-in: one sample, fuselage at `centre` rolled `theta`, each foot
    `deflection` off the straight leg's tip along the clamp normal, both feet in contact."""

    geometry = {"fuselage.radius": 0.15, "leg.length": 0.4, "leg.attachAngle": 0.1, "leg.splayAngle": 0.8, "foot.radius": 0.01}

    def __init__(self, centre, theta, deflection, slip=(0.0, 0.02)):
        r, psi, beta, length = 0.15, 0.1, 0.8, 0.4
        c, s = math.cos(theta), math.sin(theta)
        self.series = {"fuselage.x": [centre[0]], "fuselage.y": [centre[1]], "fuselage.roll": [theta]}
        for i, (side, m) in enumerate((("R", 1.0), ("L", -1.0))):
            # docs/MODEL.md §1 in the body frame, then rotated and moved.
            px, py = m * r * math.cos(psi), -r * math.sin(psi)
            ex, ey = m * math.cos(beta), -math.sin(beta)
            nx, ny = -ey, ex
            bx, by = px + length * ex + deflection * nx, py + length * ey + deflection * ny
            self.series[f"foot{side}.position.x"] = [centre[0] + c * bx - s * by]
            self.series[f"foot{side}.position.y"] = [centre[1] + s * bx + c * by]
            self.series[f"foot{side}.inContact"] = [1.0]
            self.series[f"foot{side}.slipVelocity"] = [slip[i]]
        self.series = {k: np.array(v) for k, v in self.series.items()}

    def __getitem__(self, name):
        return self.series[name]


def test_drawn_leg_leaves_the_clamp_and_ends_at_the_foot():
    pose = _Pose(centre=(0.3, 1.2), theta=math.radians(7.0), deflection=0.05)
    theta = math.radians(7.0)
    for side, m in (("R", 1.0), ("L", -1.0)):
        curve, d = landing_drawing.leg_curve(pose, 0, side)
        assert d == pytest.approx(0.05, abs=GEOMETRY_ROUNDING)
        # Root: C + A(θ) p_i with p_R = r (cos ψ, -sin ψ), mirrored for L.
        px, py = m * 0.15 * math.cos(0.1), -0.15 * math.sin(0.1)
        root = (0.3 + math.cos(theta) * px - math.sin(theta) * py, 1.2 + math.sin(theta) * px + math.cos(theta) * py)
        np.testing.assert_allclose(curve[0], root, atol=GEOMETRY_ROUNDING)
        foot = (pose[f"foot{side}.position.x"][0], pose[f"foot{side}.position.y"][0])
        np.testing.assert_allclose(curve[-1], foot, atol=GEOMETRY_ROUNDING)
        # The first segment leaves along the clamp A(θ) e_i: its angle to it is second order in
        # the segment length (the cubic has zero slope at the root), 3 d / (2 a²) · Δs.
        clamp = np.array([m * math.cos(0.8), -math.sin(0.8)])
        clamp = np.array([[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]]) @ clamp
        first = (curve[1] - curve[0]) / np.linalg.norm(curve[1] - curve[0])
        segment = 0.4 / (landing_drawing.LEG_POINTS - 1)
        assert math.acos(min(1.0, float(first @ clamp))) < 3 * 0.05 / (2 * 0.4**2) * segment


def test_feet_are_classified_by_contact_and_slip():
    pose = _Pose(centre=(0.0, 0.5), theta=0.0, deflection=0.0, slip=(0.001, -0.05))
    assert landing_drawing.foot_state(pose, 0, "R") == "stick"
    assert landing_drawing.foot_state(pose, 0, "L") == "slide"
    pose.series["footR.inContact"][0] = 0.0
    assert landing_drawing.foot_state(pose, 0, "R") == "air"


def test_still_picture_and_animation_are_written(smooth_run, tmp_path):
    """The drawings of a real landing: a PNG and a GIF with one frame per 1/(fps · slow motion) s."""
    pytest.importorskip("matplotlib", reason="matplotlib comes with the landing study's pins")
    from PIL import Image

    still = tmp_path / "still.png"
    landing_drawing.draw_still(smooth_run, landing_drawing.peak_stress_time(smooth_run), still)
    with Image.open(still) as image:
        assert image.format == "PNG" and min(image.size) > 400
    short = dataclasses.replace(smooth_run, time=smooth_run.time[:501], series={k: v[:501] for k, v in smooth_run.series.items()})
    gif = tmp_path / "landing.gif"
    frames = landing_drawing.animate(short, gif, fps=10.0, slow_motion=2.0)
    # 0.5 s at 20 frames per simulated second: frames at 0, 0.05, ..., 0.5 s.
    assert frames == 11
    with Image.open(gif) as image:
        assert image.format == "GIF" and image.n_frames == frames
