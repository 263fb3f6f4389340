#!/usr/bin/env python3
"""FlexGear on a rolling deck: a fixed-step co-simulation master for FlexGear.fmu and DeckMotion.fmu.

    python examples/deck_coupling.py [--stop 60] [--step 0.01] [--no-derivatives] [--plot deck_coupling.svg]

Both FMUs are driven through fmpy's FMI 2.0 wrapper (`FMU2Slave`). Each communication
step, DeckMotion's roll, roll rate and roll acceleration at the landing spot become
FlexGear's `deck.roll`, `deck.rollRate`, `deck.rollAcceleration` with the sign of docs/DECK.md §1
(ship roll is starboard down, FlexGear's counter-clockwise seen from astern):

    FlexGear.deck.x = -DeckMotion.x

With input derivatives (the default) FlexGear also receives, through
`fmi2SetRealInputDerivatives` (FMI 2.0.4 §4.2.1, order 1), the time derivative of each
input, which DeckMotion gives exactly through `fmi2GetRealOutputDerivatives`
(d roll/dt = rollRate, d rollRate/dt = rollAcceleration, d rollAcceleration/dt = jerk), so
FlexGear extrapolates its reference linearly inside the step instead of holding it.
`--no-derivatives` holds the inputs over the step (zero-order hold), as libcosim and Ecos do:
that run is the one `tests/python/test_coupling.py` compares with the SSP in libcosim.

The master is Jacobi-type: both FMUs step from t to t + h with inputs taken at t. It writes
an SVG plot (deck roll, fuselage roll, tracking error, leg stress ratios) and prints the
largest tracking error and stress ratio.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import os
import shutil
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(Path(__file__).resolve().parent))

from coupling import default_fmu_dir  # noqa: E402

# docs/DECK.md §1: FlexGear's roll = -(the ship's roll); the same for its rate and acceleration.
ROLL_SIGN = -1.0
# DeckMotion output -> FlexGear input and the sign between them, in this order.
DECK_TO_GEAR = (
    ("roll", "deck.roll", ROLL_SIGN),
    ("rollRate", "deck.rollRate", ROLL_SIGN),
    ("rollAcceleration", "deck.rollAcceleration", ROLL_SIGN),
)
# FlexGear's `reference.source` value `deck` (an Integer: 1 sinusoid, 2 deck).
REFERENCE_SOURCE_DECK = 2
# What the master records of FlexGear, after the deck's roll (ship frame).
GEAR_RECORDED = (
    "deck.roll",
    "reference.roll",
    "fuselage.roll",
    "control.error",
    "legR.stressRatio",
    "legL.stressRatio",
)


@dataclasses.dataclass
class CouplingRun:
    """The recorded run: `time` and one array per recorded name (ship `roll` first, then FlexGear's)."""

    time: np.ndarray
    series: dict[str, np.ndarray]

    def max_abs(self, name: str) -> float:
        return float(np.max(np.abs(self.series[name])))

    def max_stress_ratio(self) -> float:
        return max(float(np.max(self.series[n])) for n in ("legR.stressRatio", "legL.stressRatio"))


class _Slave:
    """One extracted, instantiated FMU with name-based value references."""

    def __init__(self, fmu_path: Path, instance_name: str, workdir: str) -> None:
        self.description = read_model_description(os.fspath(fmu_path))
        unzipdir = extract(os.fspath(fmu_path), unzipdir=os.path.join(workdir, instance_name))
        self.vrs = {v.name: v.valueReference for v in self.description.modelVariables}
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.slave.instantiate()
        # Set once the instance has left initialization mode: only then is fmi2Terminate allowed.
        self.initialized = False

    def exit_initialization(self) -> None:
        self.slave.exitInitializationMode()
        self.initialized = True

    def vr(self, names: Sequence[str]) -> list[int]:
        try:
            return [self.vrs[n] for n in names]
        except KeyError as e:
            raise KeyError(f"{e.args[0]!r} is not a variable of {self.description.modelName}") from None

    def set_reals(self, values: dict[str, float]) -> None:
        """fmi2SetReal of `values`, by name (no call for none)."""
        if values:
            self.slave.setReal(self.vr(list(values)), [float(v) for v in values.values()])


def run_master(
    flexgear_fmu: str | os.PathLike | None = None,
    deck_fmu: str | os.PathLike | None = None,
    stop_time: float = 60.0,
    step_size: float = 0.01,
    input_derivatives: bool = True,
    deck_parameters: dict[str, float] | None = None,
    reference_source: int = REFERENCE_SOURCE_DECK,
) -> CouplingRun:
    """Co-simulate FlexGear on DeckMotion from 0 to `stop_time` with communication step `step_size`.

    `reference_source` is FlexGear's `reference.source` (2 deck, the point of the coupling; 1 the
    paper's sinusoid, with the deck inputs connected but unused).

    `deck_parameters` are Real start values of DeckMotion (e.g. `{"timeOffset": 600.0}`).
    """
    steps = FixedSteps(stop_time, step_size, input_derivatives)
    with gear_and_deck(flexgear_fmu, "FlexGear", deck_fmu, "deck-coupling-") as (gear, deck):
        return _co_simulate(gear, deck, steps, deck_parameters or {}, reference_source)


@dataclasses.dataclass(frozen=True)
class FixedSteps:
    """How a master steps: from 0 to `stop_time` in communication steps of `step_size`, the gear's
    inputs extrapolated with their derivatives (`input_derivatives`) or held over each step."""

    stop_time: float
    step_size: float
    input_derivatives: bool

    def __post_init__(self) -> None:
        if not (self.step_size > 0 and self.stop_time > 0):
            raise ValueError(f"step_size and stop_time must be > 0 (got {self.step_size}, {self.stop_time})")

    def points(self) -> np.ndarray:
        """The communication points t_k = k·h from 0 to `stop_time` (no accumulated rounding)."""
        return self.step_size * np.arange(int(round(self.stop_time / self.step_size)) + 1)


@contextlib.contextmanager
def gear_and_deck(
    gear_fmu: str | os.PathLike | None, gear_model: str, deck_fmu: str | os.PathLike | None, workdir_prefix: str
) -> Iterator[tuple[_Slave, _Slave]]:
    """The gear (instance `gear`) and DeckMotion (instance `deck`) instantiated from FMUs extracted
    into a temporary directory; both terminated and freed, the directory removed, afterwards. An FMU
    not given is `<gear_model>.fmu` or `DeckMotion.fmu` where build-fmu writes them."""
    fmu_dir = default_fmu_dir()
    gear_fmu = Path(gear_fmu or fmu_dir / f"{gear_model}.fmu")
    deck_fmu = Path(deck_fmu or fmu_dir / "DeckMotion.fmu")
    for path in (gear_fmu, deck_fmu):
        if not path.is_file():
            raise FileNotFoundError(f"{path} does not exist: build it with `cargo run --release -p build-fmu`")
    workdir = tempfile.mkdtemp(prefix=workdir_prefix)
    try:
        deck = _Slave(deck_fmu, "deck", workdir)
        gear = _Slave(gear_fmu, "gear", workdir)
        try:
            yield gear, deck
        finally:
            for fmu in (gear, deck):
                # fmi2Terminate is allowed only once initialized; after a refused parameter
                # the instance is still in initialization mode, where the standard allows only
                # freeing it. A failed terminate (an instance in error) must not mask the
                # failure that propagates.
                if fmu.initialized:
                    try:
                        fmu.slave.terminate()
                    except FMICallException:
                        pass
                fmu.slave.freeInstance()
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def deck_transfer(
    gear: _Slave, deck: _Slave, connections: Sequence[tuple[str, str, float]], input_derivatives: bool
) -> Callable[[], None]:
    """The transfer of DeckMotion's outputs into the gear's inputs along `connections`, (deck
    output, gear input, sign) each; with `input_derivatives`, their exact first derivatives too.
    Multiplying by ±1 is exact: the gear gets the deck's values bit for bit, signed."""
    deck_out = deck.vr([d for d, _, _ in connections])
    gear_in = gear.vr([g for _, g, _ in connections])
    signs = [s for _, _, s in connections]

    def pass_deck_motion() -> None:
        gear.slave.setReal(gear_in, [sign * v for sign, v in zip(signs, deck.slave.getReal(deck_out))])
        if input_derivatives:
            rates = deck.slave.getRealOutputDerivatives(deck_out, [1] * len(deck_out))
            gear.slave.setRealInputDerivatives(gear_in, [1] * len(gear_in), [sign * v for sign, v in zip(signs, rates)])

    return pass_deck_motion


def initialize(
    gear: _Slave, deck: _Slave, stop_time: float, pass_deck_motion, set_deck: Callable[[], None], set_gear: Callable[[], None]
) -> None:
    """Initialization as libcosim does it: both FMUs set up from 0 to `stop_time` and in
    initialization mode; `set_deck` sets the deck's parameters and the deck (no inputs) leaves
    initialization mode first; then `set_gear` sets the gear's, the deck's initial motion is passed
    and the gear leaves it (the landing gear is placed from that motion)."""
    for fmu in (deck, gear):
        fmu.slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        fmu.slave.enterInitializationMode()
    set_deck()
    deck.exit_initialization()
    set_gear()
    pass_deck_motion()
    gear.exit_initialization()


def step_jacobi(gear: _Slave, deck: _Slave, time: np.ndarray, pass_deck_motion, record) -> None:
    """Record the initial point, then step both FMUs over the points `time`, pass the deck's motion
    and record after each step."""
    record(0)
    for k in range(len(time) - 1):
        t, h = time[k], time[k + 1] - time[k]
        for fmu in (gear, deck):
            fmu.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        pass_deck_motion()
        record(k + 1)


def _co_simulate(
    gear: _Slave, deck: _Slave, steps: FixedSteps, deck_parameters: dict[str, float], reference_source: int
) -> CouplingRun:
    deck_roll = deck.vr(["roll"])
    recorded = gear.vr(GEAR_RECORDED)
    pass_deck_motion = deck_transfer(gear, deck, DECK_TO_GEAR, steps.input_derivatives)

    def set_gear() -> None:
        gear.slave.setInteger(gear.vr(["reference.source"]), [reference_source])

    initialize(gear, deck, steps.stop_time, pass_deck_motion, lambda: deck.set_reals(deck_parameters), set_gear)
    time = steps.points()
    rows = np.empty((len(time), 1 + len(recorded)))

    def record(k: int) -> None:
        rows[k, 0] = deck.slave.getReal(deck_roll)[0]
        rows[k, 1:] = gear.slave.getReal(recorded)

    step_jacobi(gear, deck, time, pass_deck_motion, record)
    names = ("roll",) + GEAR_RECORDED
    return CouplingRun(time=time, series={n: rows[:, i] for i, n in enumerate(names)})


# ---- plot -------------------------------------------------------------------------------------
# A hand-written SVG: matplotlib is not in the pinned test environment, and four panels of
# polylines with axes and labels are a few dozen lines of text.

PANEL_WIDTH, PANEL_HEIGHT, MARGIN_LEFT, MARGIN_TOP, GAP = 720.0, 150.0, 70.0, 30.0, 45.0
COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")


def _panel(time: np.ndarray, title: str, unit: str, curves: dict[str, np.ndarray], top: float) -> list[str]:
    lo = min(float(np.min(v)) for v in curves.values())
    hi = max(float(np.max(v)) for v in curves.values())
    if hi - lo < 1e-12:
        lo, hi = lo - 1.0, hi + 1.0
    pad = 0.05 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    t0, t1 = float(time[0]), float(time[-1])

    def x(t: float) -> float:
        return MARGIN_LEFT + PANEL_WIDTH * (t - t0) / (t1 - t0)

    def y(v: float) -> float:
        return top + PANEL_HEIGHT * (hi - v) / (hi - lo)

    out = [
        f'<rect x="{MARGIN_LEFT}" y="{top}" width="{PANEL_WIDTH}" height="{PANEL_HEIGHT}" fill="none" stroke="#444"/>',
        f'<text x="{MARGIN_LEFT}" y="{top - 8}" font-size="13">{title} [{unit}]</text>',
    ]
    for value in (lo + pad, 0.5 * (lo + hi), hi - pad):
        out.append(f'<text x="{MARGIN_LEFT - 6}" y="{y(value) + 4:.1f}" font-size="10" text-anchor="end">{value:.3g}</text>')
    if lo < 0 < hi:
        out.append(f'<line x1="{x(t0)}" y1="{y(0):.1f}" x2="{x(t1)}" y2="{y(0):.1f}" stroke="#bbb"/>')
    for i, (label, values) in enumerate(curves.items()):
        stride = max(1, len(time) // 2000)
        points = " ".join(f"{x(t):.1f},{y(v):.1f}" for t, v in zip(time[::stride], values[::stride]))
        colour = COLOURS[i % len(COLOURS)]
        out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="1.2"/>')
        lx = MARGIN_LEFT + PANEL_WIDTH - 160
        out.append(f'<text x="{lx}" y="{top + 14 + 13 * i}" font-size="11" fill="{colour}">{label}</text>')
    return out


def plot_svg(run: CouplingRun, path: str | os.PathLike) -> None:
    """Deck roll, fuselage roll, tracking error and leg stress ratios over time, stacked."""
    deg = 180.0 / math.pi
    s = run.series
    panels = [
        ("Roll (FlexGear frame, counter-clockwise from astern)", "deg", {
            "-DeckMotion.roll": -deg * s["roll"],
            "reference.roll": deg * s["reference.roll"],
            "fuselage.roll": deg * s["fuselage.roll"],
        }),
        ("Tracking error control.error", "deg", {"control.error": deg * s["control.error"]}),
        ("Leg root stress ratio", "1", {"legR.stressRatio": s["legR.stressRatio"], "legL.stressRatio": s["legL.stressRatio"]}),
    ]
    height = MARGIN_TOP + len(panels) * (PANEL_HEIGHT + GAP) + 10
    width = MARGIN_LEFT + PANEL_WIDTH + 20
    body = []
    for i, (title, unit, curves) in enumerate(panels):
        body += _panel(run.time, title, unit, curves, MARGIN_TOP + i * (PANEL_HEIGHT + GAP))
    last = MARGIN_TOP + (len(panels) - 1) * (PANEL_HEIGHT + GAP) + PANEL_HEIGHT
    body.append(f'<text x="{MARGIN_LEFT}" y="{last + 15}" font-size="10">{run.time[0]:g} s</text>')
    body.append(f'<text x="{MARGIN_LEFT + PANEL_WIDTH}" y="{last + 15}" font-size="10" text-anchor="end">{run.time[-1]:g} s</text>')
    svg = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height:.0f}" font-family="DejaVu Sans, sans-serif">',
        '<rect width="100%" height="100%" fill="white"/>',
        *body,
        "</svg>",
    ]
    Path(path).write_text("\n".join(svg) + "\n")


def add_master_arguments(parser: argparse.ArgumentParser, stop_help: str, stop_time: float, step_size: float) -> None:
    """The options of both masters' command lines: DeckMotion.fmu, stop time, communication step,
    held inputs; `master_options` maps them to the run function's arguments."""
    parser.add_argument("--deck", help="DeckMotion.fmu (default: <target>/fmu/DeckMotion.fmu)")
    parser.add_argument("--stop", type=float, default=stop_time, help=f"{stop_help} [s] (default {stop_time:g})")
    parser.add_argument("--step", type=float, default=step_size, help=f"communication step [s] (default {step_size:g})")
    parser.add_argument("--no-derivatives", action="store_true", help="hold the inputs over each step")


def master_options(args: argparse.Namespace) -> dict:
    """The values of `add_master_arguments`'s options, by the run functions' names."""
    return {
        "deck_fmu": args.deck,
        "stop_time": args.stop,
        "step_size": args.step,
        "input_derivatives": not args.no_derivatives,
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--flexgear", help="FlexGear.fmu (default: <target>/fmu/FlexGear.fmu)")
    add_master_arguments(parser, "landing window length", stop_time=60.0, step_size=0.01)
    parser.add_argument("--time-offset", type=float, default=0.0, help="DeckMotion's timeOffset: which window of the sea [s]")
    parser.add_argument("--plot", default="deck_coupling.svg", help="SVG file to write (default deck_coupling.svg)")
    args = parser.parse_args(argv)
    try:
        deck_parameters = {"timeOffset": args.time_offset} if args.time_offset else None
        run = run_master(args.flexgear, deck_parameters=deck_parameters, **master_options(args))
    except (ValueError, FileNotFoundError, KeyError) as e:
        print(f"deck_coupling: error: {e}", file=sys.stderr)
        return 1
    plot_svg(run, args.plot)
    deg = 180.0 / math.pi
    print(f"wrote {args.plot}")
    print(f"max |deck roll|       = {deg * run.max_abs('roll'):.3f} deg")
    print(f"max |tracking error|  = {deg * run.max_abs('control.error'):.4f} deg")
    print(f"max stress ratio      = {run.max_stress_ratio():.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
