#!/usr/bin/env python3
"""A UAV landing on a ship's deck: a fixed-step co-simulation master for FlexGearLanding.fmu and DeckMotion.fmu.

    python examples/deck_landing.py [--time-offset 100] [--stop 5] [--step 0.001] [--sea-state 6]
        [--set NAME=VALUE ...] [--settle 1] [--passive] [--no-derivatives] [--csv FILE]
        [--plot FILE | --no-plot] [--picture still.png] [--animate landing.gif] [--list-parameters]

Both FMUs are driven through fmpy's FMI 2.0 wrapper (`FMU2Slave`). Each communication step,
DeckMotion's landing-spot motion becomes FlexGearLanding's seven deck inputs with the signs of
docs/LANDING.md §2 (FlexGearLanding's plane is the ship's transverse plane seen from astern,
x starboard, y up, roll counter-clockwise; the ship's heave is down and its roll starboard down):

    deck.x = sway          deck.xRate = swayRate
    deck.y = -heave        deck.yRate = -heaveRate
    deck.roll = -roll      deck.rollRate = -rollRate      deck.rollAcceleration = -rollAcceleration

With input derivatives (the default) the gear also receives the exact time derivative of each
input (DeckMotion's `fmi2GetRealOutputDerivatives`, order 1) through `fmi2SetRealInputDerivatives`,
so it extrapolates the deck linearly inside a step. `--no-derivatives` holds the inputs over
the step (zero-order hold), as libcosim and Ecos do: that run is the one
`tests/python/test_landing_coupling.py` compares with `FlexGearLandingOnDeck.ssp` in both engines.

The deck inputs are set in initialization mode, before the gear's `fmi2ExitInitializationMode`,
where FlexGearLanding places the UAV `init.clearance` above the deck pose it reads (docs/LANDING.md
§5). `--time-offset` (DeckMotion's `timeOffset`) picks which window of the sea the landing sees.

The master is Jacobi-type: both FMUs step from t to t + h with inputs taken at t, at the points
k·h, the last step shortened to end exactly at the stop time. `--set NAME=VALUE` sets a parameter
of whichever FMU has it (SI units, converted by the variable's type). It prints the landing
metrics (`landing.*`), the largest foot force, stress ratio and roll error over the whole run
and once settled on the deck (`--settle` after touchdown), writes a CSV of every recorded
variable (a row of names, a row of units) and a time plot, and on request a drawing of the gear
on the deck at one instant (`--picture`, `--picture-time`) and an animated GIF (`--animate`).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from coupling import (  # noqa: E402
    LANDING_DECK_TO_GEAR,
    Column,
    FmuCallFailed,
    RecordedColumns,
    finish_axes,
    peak,
    print_peaks,
    run_command_line,
    save_figure,
    shade_transient,
    stacked_axes,
    write_csv,
)
from deck_coupling import (  # noqa: E402
    DECK_SEA,
    FixedSteps,
    Recorder,
    add_master_arguments,
    deck_transfer,
    fail,
    gear_and_deck,
    initialize,
    master_options,
    prepare_parameters,
    run_description,
    step_jacobi,
)

# DeckMotion's timeOffset [s] of the landing window in the default sea (sea state 6, seed 1):
# the same as FlexGearLandingOnDeck.ssp's binding (build-fmu/src/ssp.rs, LANDING_TIME_OFFSET).
DEFAULT_TIME_OFFSET = 100.0
# FlexGearLanding's `reference.source` (an Integer): 0 level (its default), 2 deck.
REFERENCE_SOURCE_LEVEL = 0
# The touchdown transient: the impact and the rebound of the feet, the legs' ringing and the
# levelling loop ramping in (controller.rampTime, 0.2 s by default) are over about 1 s after the
# first contact. Measured in the default window (touchdown at 0.143 s), the largest sampled foot
# force, stress ratio and roll error from 0.5 / 1 / 2 s after touchdown: 173 / 129 / 122 N,
# 0.267 / 0.262 / 0.258, 0.570 / 0.522 / 0.505 deg (at touchdown: 543 N, 0.526, 2.94 deg): from
# 1 s on the gear rests on the moving deck and the figures change by a few per cent only.
DEFAULT_SETTLING_AFTER_TOUCHDOWN = 1.0  # s

# Metrics printed at the end, with their units.
METRICS = (
    ("landing.touchdownTime", "s"),
    ("landing.maxNormalForce", "N"),
    ("landing.maxStressRatio", "1"),
    ("landing.maxSlide", "m"),
    ("landing.maxSpread", "m"),
    ("landing.maxRollError", "rad"),
)
# What the master records of the gear (Real, the metrics last, then the Booleans).
GEAR_RECORDED = (
    "deck.x",
    "deck.y",
    "deck.roll",
    "fuselage.x",
    "fuselage.y",
    "fuselage.roll",
    "fuselage.rollRelativeToDeck",
    "fuselage.deckClearance",
    "footR.position.x",
    "footR.position.y",
    "footL.position.x",
    "footL.position.y",
    "footR.normalForce",
    "footL.normalForce",
    "footR.frictionForce",
    "footL.frictionForce",
    "footR.slipVelocity",
    "footL.slipVelocity",
    "legR.stressRatio",
    "legL.stressRatio",
    "legR.tipDeflection",
    "legL.tipDeflection",
    "control.torque",
    "control.desiredRoll",
    "stability.margin",
    *(name for name, _ in METRICS),
    "footR.inContact",
    "footL.inContact",
    "landing.tippedOver",
)
# The gear's geometry, read once after initialization (for the drawings).
GEAR_GEOMETRY = (
    "fuselage.radius",
    "leg.length",
    "leg.attachAngle",
    "leg.splayAngle",
    "foot.radius",
)
DECK_RECORDED = ("sway", "heave", "roll")


@dataclasses.dataclass
class LandingRun(RecordedColumns):
    """The recorded landing: `time`, one array per recorded name (the gear's names, DeckMotion's
    `sway`, `heave`, `roll`, and the Booleans as 0/1 floats), the gear's geometry, the columns
    (units) and what ran."""

    time: np.ndarray
    series: dict[str, np.ndarray]
    geometry: dict[str, float]
    time_offset: float
    passive: bool
    columns: list[Column] = dataclasses.field(default_factory=list)
    description: str = ""

    def __getitem__(self, name: str) -> np.ndarray:
        return self.series[name]

    def final(self, name: str) -> float:
        return float(self.series[name][-1])

    def metrics(self) -> dict[str, float]:
        """The `landing.*` metrics at the end of the run, and whether it tipped over."""
        out = {name: self.final(name) for name, _ in METRICS}
        out["landing.tippedOver"] = self.final("landing.tippedOver")
        return out

    def settled_from(self, settling_after_touchdown: float) -> float:
        """When the touchdown transient is over: `settling_after_touchdown` after the first
        contact (infinite if the gear never touched)."""
        touchdown = self.final("landing.touchdownTime")
        return touchdown + settling_after_touchdown if touchdown >= 0 else math.inf

    def peaks(self, settling_after_touchdown: float) -> list:
        """Largest foot force, stress ratio and roll error, over the whole run (the touchdown
        impact included) and once settled on the deck."""
        since = self.settled_from(settling_after_touchdown)
        force = np.maximum(self["footR.normalForce"], self["footL.normalForce"])
        ratio = np.maximum(self["legR.stressRatio"], self["legL.stressRatio"])
        roll_error = self.display("fuselage.roll") - self.display("control.desiredRoll")
        roll_unit = self.column("fuselage.roll").display_unit
        return [
            peak("foot normal force", self.column("footR.normalForce").display_unit, self.time, force, since),
            peak("leg stress ratio", "1", self.time, ratio, since),
            peak("roll error fuselage.roll - control.desiredRoll", roll_unit, self.time, roll_error, since),
        ]


def run_landing(
    landing_fmu: str | os.PathLike | None = None,
    deck_fmu: str | os.PathLike | None = None,
    stop_time: float = 5.0,
    step_size: float = 0.001,
    time_offset: float = DEFAULT_TIME_OFFSET,
    sea_state: int | None = None,
    passive: bool = False,
    input_derivatives: bool = True,
    reference_source: int = REFERENCE_SOURCE_LEVEL,
    gear_parameters: dict[str, object] | None = None,
    deck_parameters: dict[str, object] | None = None,
) -> LandingRun:
    """Land FlexGearLanding on DeckMotion's spot from 0 to `stop_time`, communication step `step_size`.

    `time_offset` is DeckMotion's `timeOffset` (which window of the sea), `sea_state` its
    `seaState` (None: the FMU's default, 6), `passive` sets `controller.enabled = false`.
    `gear_parameters` / `deck_parameters` are further start values by name, set with the
    variable's type, and win over the arguments before them (e.g. `{"init.sinkRate": 1.0}`).
    Raises FmuCallFailed (the FMU's reason) if an FMU refuses a value or a step.
    """
    steps = FixedSteps(stop_time, step_size, input_derivatives)
    deck_start = {"timeOffset": float(time_offset)}
    if sea_state is not None:
        deck_start["seaState"] = int(sea_state)
    deck_start.update(deck_parameters or {})
    gear_start = {"reference.source": int(reference_source), "controller.enabled": not passive, **(gear_parameters or {})}
    with gear_and_deck(landing_fmu, "FlexGearLanding", deck_fmu, "deck-landing-") as (gear, deck):
        pass_deck_motion = deck_transfer(gear, deck, LANDING_DECK_TO_GEAR, steps.input_derivatives)
        # The deck's initial pose is passed in the gear's initialization mode, where the gear is placed.
        initialize(
            gear, deck, steps.stop_time, pass_deck_motion,
            lambda: deck.set_values(deck_start), lambda: gear.set_values(gear_start),
        )
        geometry = gear.get_values(GEAR_GEOMETRY)
        sea = deck.get_values(DECK_SEA)
        passive = not gear.get_values(["controller.enabled"])["controller.enabled"]
        time = steps.points()
        record = Recorder(len(time), [(gear, GEAR_RECORDED), (deck, DECK_RECORDED)])
        step_jacobi(gear, deck, time, pass_deck_motion, record)
    mode = "passive gear" if passive else "active gear (levelling)"
    return LandingRun(
        time=time,
        series=record.series(),
        geometry=geometry,
        time_offset=float(sea["timeOffset"]),
        passive=passive,
        columns=record.columns,
        description=f"{run_description('FlexGearLanding', sea, steps)}, {mode}",
    )


# ---- derived quantities -----------------------------------------------------------------------


def deck_frame(run: LandingRun) -> tuple[np.ndarray, np.ndarray]:
    """The deck tangent τ̂ = (cos φ, sin φ) and normal n̂ = (-sin φ, cos φ) over time (LANDING.md §2)."""
    phi = run["deck.roll"]
    tangent = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    normal = np.stack([-np.sin(phi), np.cos(phi)], axis=-1)
    return tangent, normal


def slide(run: LandingRun) -> np.ndarray:
    """The gear's slide along the deck, computed here from the feet's positions: the deck-fixed
    coordinate, along τ̂ from the landing spot, of the midpoint of the two contact points, minus its
    value when both feet first touched (NaN before). docs/LANDING.md §6 defines
    `landing.maxSlide` as the largest magnitude of this."""
    tangent, normal = deck_frame(run)
    spot = np.stack([run["deck.x"], run["deck.y"]], axis=-1)
    r_foot = run.geometry["foot.radius"]
    along = []
    for side in "RL":
        centre = np.stack([run[f"foot{side}.position.x"], run[f"foot{side}.position.y"]], axis=-1)
        contact_point = centre - r_foot * normal
        along.append(np.sum((contact_point - spot) * tangent, axis=-1))
    midpoint = 0.5 * (along[0] + along[1])
    both = (run["footR.inContact"] > 0.5) & (run["footL.inContact"] > 0.5)
    out = np.full_like(midpoint, np.nan)
    if both.any():
        first = int(np.argmax(both))
        out[first:] = midpoint[first:] - midpoint[first]
    return out


# ---- time plot --------------------------------------------------------------------------------


def plot_landing(run: LandingRun, path: str | os.PathLike, settled_from: float | None = None) -> Path:
    """Heights (deck spot, fuselage, feet), the fuselage's clearance above the deck, roll (deck,
    fuselage, relative), foot normal forces, leg stress ratios and the gear's slide along the deck
    over time, stacked, in display units, into a PNG (SVG/PDF by the suffix). `settled_from`
    greys the touchdown transient before it."""
    t = run.time
    touchdown = run.final("landing.touchdownTime")
    title = run.description + ("" if touchdown >= 0 else "\nno touchdown before the stop time")
    fig, axes = stacked_axes(6, title, panel_height=2.1)
    deg = run.column("deck.roll").display_unit

    ax = axes[0]
    ax.plot(t, run["deck.y"], color="tab:blue", lw=1.4, label="deck spot deck.y\n(= -DeckMotion heave)")
    ax.plot(t, run["fuselage.y"], color="tab:red", lw=1.4, label="fuselage centre fuselage.y")
    # The feet move together (within millimetres of each other): a wide pale band and a dark
    # dashed line on it keep both visible.
    ax.plot(t, run["footR.position.y"], color="tab:green", lw=4.0, alpha=0.35, label="right foot footR.position.y")
    ax.plot(t, run["footL.position.y"], color="black", lw=1.0, ls="--", label="left foot footL.position.y")
    ax.set_ylabel(f"height [{run.column('deck.y').display_unit}]")
    ax.set_title("Heights (inertial, y up)", fontsize=10, loc="left")

    ax = axes[1]
    ax.plot(t, run.display("fuselage.deckClearance"), color="tab:red", label="fuselage.deckClearance")
    ax.set_ylim(bottom=0.0)
    ax.set_ylabel(f"clearance [{run.column('fuselage.deckClearance').display_unit}]")
    ax.set_title("Fuselage's lowest point above the deck (0: it hits the deck)", fontsize=10, loc="left")

    ax = axes[2]
    ax.plot(t, run.display("deck.roll"), color="tab:blue", lw=1.4, label="deck roll deck.roll\n(= -DeckMotion roll)")
    ax.plot(t, run.display("fuselage.roll"), color="tab:red", lw=1.4, label="fuselage.roll")
    ax.plot(t, run.display("control.desiredRoll"), color="black", lw=0.9, ls=":", label="control.desiredRoll")
    ax.plot(t, run.display("fuselage.rollRelativeToDeck"), color="tab:purple", lw=1.0, ls="--", label="fuselage.rollRelativeToDeck")
    ax.set_ylabel(f"roll [{deg}]")
    ax.set_title("Roll (counter-clockwise seen from astern)", fontsize=10, loc="left")

    for ax, name, unit_name, what in (
        (axes[3], "normalForce", "normal force", "Deck normal force on the feet"),
        (axes[4], "stressRatio", "stress ratio", "Leg stress over allowable stress (1: yield)"),
    ):
        right, left = f"footR.{name}", f"footL.{name}"
        if name == "stressRatio":
            right, left = "legR.stressRatio", "legL.stressRatio"
        ax.plot(t, run.display(right), color="tab:green", lw=1.3, label=right)
        ax.plot(t, run.display(left), color="black", lw=1.0, ls="--", label=left)
        ax.set_ylim(bottom=0.0)
        ax.set_ylabel(f"{unit_name} [{run.column(right).display_unit or '1'}]")
        ax.set_title(what, fontsize=10, loc="left")

    ax = axes[5]
    mm = run.column("landing.maxSlide")
    ax.plot(t, mm.display(slide(run)), color="tab:brown", label="slide of the contact\nmidpoint along the deck")
    ax.axhline(float(mm.display(run.final("landing.maxSlide"))), color="tab:brown", lw=0.8, ls=":", label="landing.maxSlide (FMU)")
    ax.set_ylabel(f"slide [{mm.display_unit}]")
    ax.set_title("Gear slide along the deck since both feet touched", fontsize=10, loc="left")

    if settled_from is not None and math.isfinite(settled_from):
        shade_transient(axes, settled_from, t)
    if touchdown >= 0:
        for i, ax in enumerate(axes):
            ax.axvline(touchdown, color="grey", lw=0.9, ls="-.", label=f"touchdown {touchdown:.3f} s" if i == 0 else None)
    finish_axes(axes, t)
    return save_figure(fig, path)


def print_metrics(run: LandingRun, out=sys.stdout) -> None:
    """The FMU's landing metrics (held over the run), in display units."""
    for name, _ in METRICS:
        column = run.column(name)
        print(f"{name:<24} = {float(column.display(run.final(name))):.4g} {column.display_unit or '1'}", file=out)
    print(f"{'landing.tippedOver':<24} = {bool(run.final('landing.tippedOver'))}", file=out)
    both = bool(run.final("footR.inContact")) and bool(run.final("footL.inContact"))
    print(f"{'both feet on the deck':<24} = {both} (at {run.time[-1]:g} s)", file=out)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Output: the landing metrics, a table of the largest foot force, stress ratio and roll error "
        "over the whole run and once settled (--settle after touchdown), a CSV (row 1 variable names, row 2 "
        "units) and a plot. See README.md, 'Python examples'.",
    )
    parser.add_argument("--landing", help="FlexGearLanding.fmu (default: <target>/fmu/FlexGearLanding.fmu)")
    add_master_arguments(
        parser, "stop time", stop_time=5.0, step_size=0.001, time_offset=DEFAULT_TIME_OFFSET,
        settling_help="settling time after the touchdown: the settled figures are taken from then on",
        settling_time=DEFAULT_SETTLING_AFTER_TOUCHDOWN, output_name="deck_landing",
    )
    parser.add_argument("--passive", action="store_true", help="passive gear (controller.enabled = false)")
    parser.add_argument("--picture", help="drawing of the gear on the deck at --picture-time (PNG)")
    parser.add_argument("--picture-time", type=float, help="time of --picture [s] (default: the largest stress)")
    parser.add_argument("--animate", help="animated GIF of the landing")
    parser.add_argument("--fps", type=float, default=25.0, help="GIF frames per second (default 25)")
    parser.add_argument("--slow-motion", type=float, default=2.0, help="GIF time stretch (default 2: half speed)")
    args = parser.parse_args(argv)
    try:
        parameters = prepare_parameters(parser, args, args.landing, "FlexGearLanding")
        if parameters is None:
            return 0
        run = run_landing(
            args.landing,
            time_offset=args.time_offset,
            passive=args.passive,
            gear_parameters=parameters["gear"],
            deck_parameters=parameters["deck"],
            **master_options(args),
        )
    except (FmuCallFailed, FileNotFoundError) as e:
        return fail(parser, e)
    print(run.description)
    print_metrics(run)
    print("sampled at the communication points (the FMU's landing.* maxima are over its internal steps):")
    print_peaks(run.peaks(args.settle), sys.stdout)
    print(f"wrote {write_csv(args.csv, run.time, args.step, run.columns, run.series)}")
    if not args.no_plot:
        print(f"wrote {plot_landing(run, args.plot, run.settled_from(args.settle))}")
    if args.picture or args.animate:
        import landing_drawing

        if args.picture:
            at = args.picture_time if args.picture_time is not None else landing_drawing.peak_stress_time(run)
            landing_drawing.draw_still(run, at, args.picture)
            print(f"wrote {args.picture} (t = {at:.3f} s)")
        if args.animate:
            frames = landing_drawing.animate(run, args.animate, fps=args.fps, slow_motion=args.slow_motion)
            print(f"wrote {args.animate} ({frames} frames)")
    return 0


if __name__ == "__main__":
    run_command_line(main)
