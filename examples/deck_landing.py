#!/usr/bin/env python3
"""A UAV landing on a ship's deck: a fixed-step co-simulation master for FlexGearLanding.fmu and DeckMotion.fmu.

    python examples/deck_landing.py [--time-offset 100] [--stop 5] [--step 0.001] [--sea-state 6]
        [--passive] [--no-derivatives] [--plot landing.png] [--picture still.png] [--animate landing.gif]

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

The master is Jacobi-type: both FMUs step from t to t + h with inputs taken at t. It prints the
landing metrics (`landing.*`) and, on request, writes a time plot (`--plot`), a drawing of the
gear on the deck at one instant (`--picture`, `--picture-time`) and an animated GIF (`--animate`).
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

from coupling import LANDING_DECK_TO_GEAR  # noqa: E402
from deck_coupling import (  # noqa: E402
    FixedSteps,
    _Slave,
    add_master_arguments,
    deck_transfer,
    gear_and_deck,
    initialize,
    master_options,
    step_jacobi,
)

# DeckMotion's timeOffset [s] of the landing window in the default sea (sea state 6, seed 1):
# the same as FlexGearLandingOnDeck.ssp's binding (build-fmu/src/ssp.rs, LANDING_TIME_OFFSET).
DEFAULT_TIME_OFFSET = 100.0
# FlexGearLanding's `reference.source` (an Integer): 0 level (its default), 2 deck.
REFERENCE_SOURCE_LEVEL = 0

# Metrics printed at the end, with their units.
METRICS = (
    ("landing.touchdownTime", "s"),
    ("landing.maxNormalForce", "N"),
    ("landing.maxStressRatio", "1"),
    ("landing.maxSlide", "m"),
    ("landing.maxSpread", "m"),
    ("landing.maxRollError", "rad"),
)
# What the master records of the gear (Real, the metrics last), besides the Booleans below.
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
)
GEAR_BOOLEANS = ("footR.inContact", "footL.inContact", "landing.tippedOver")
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
class LandingRun:
    """The recorded landing: `time`, one array per recorded name (the gear's names, DeckMotion's
    `sway`, `heave`, `roll`, and the Booleans as 0/1 floats), and the gear's geometry."""

    time: np.ndarray
    series: dict[str, np.ndarray]
    geometry: dict[str, float]
    time_offset: float
    passive: bool

    def __getitem__(self, name: str) -> np.ndarray:
        return self.series[name]

    def final(self, name: str) -> float:
        return float(self.series[name][-1])

    def metrics(self) -> dict[str, float]:
        """The `landing.*` metrics at the end of the run, and whether it tipped over."""
        out = {name: self.final(name) for name, _ in METRICS}
        out["landing.tippedOver"] = self.final("landing.tippedOver")
        return out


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
    gear_parameters: dict[str, float] | None = None,
    deck_parameters: dict[str, float] | None = None,
) -> LandingRun:
    """Land FlexGearLanding on DeckMotion's spot from 0 to `stop_time`, communication step `step_size`.

    `time_offset` is DeckMotion's `timeOffset` (which window of the sea), `sea_state` its
    `seaState` (None: the FMU's default, 6), `passive` sets `controller.enabled = false`.
    `gear_parameters` / `deck_parameters` are further Real start values (e.g.
    `{"init.sinkRate": 1.0}`).
    """
    steps = FixedSteps(stop_time, step_size, input_derivatives)
    with gear_and_deck(landing_fmu, "FlexGearLanding", deck_fmu, "deck-landing-") as (gear, deck):
        deck_start = {"timeOffset": float(time_offset), **(deck_parameters or {})}
        return _co_simulate(
            gear, deck, steps, deck_start, sea_state, passive, reference_source, gear_parameters or {}, time_offset
        )


def _co_simulate(
    gear: _Slave,
    deck: _Slave,
    steps: FixedSteps,
    deck_parameters: dict[str, float],
    sea_state: int | None,
    passive: bool,
    reference_source: int,
    gear_parameters: dict[str, float],
    time_offset: float,
) -> LandingRun:
    recorded = gear.vr(GEAR_RECORDED)
    booleans = gear.vr(GEAR_BOOLEANS)
    deck_recorded = deck.vr(DECK_RECORDED)
    pass_deck_motion = deck_transfer(gear, deck, LANDING_DECK_TO_GEAR, steps.input_derivatives)

    def set_deck() -> None:
        deck.set_reals(deck_parameters)
        if sea_state is not None:
            deck.slave.setInteger(deck.vr(["seaState"]), [int(sea_state)])

    def set_gear() -> None:
        gear.slave.setInteger(gear.vr(["reference.source"]), [int(reference_source)])
        gear.slave.setBoolean(gear.vr(["controller.enabled"]), [not passive])
        gear.set_reals(gear_parameters)

    # The deck's initial pose is passed in the gear's initialization mode, where the gear is placed.
    initialize(gear, deck, steps.stop_time, pass_deck_motion, set_deck, set_gear)
    geometry = dict(zip(GEAR_GEOMETRY, gear.slave.getReal(gear.vr(GEAR_GEOMETRY))))

    time = steps.points()
    n_real, n_bool = len(recorded), len(booleans)
    rows = np.empty((len(time), n_real + n_bool + len(deck_recorded)))

    def record(k: int) -> None:
        rows[k, :n_real] = gear.slave.getReal(recorded)
        rows[k, n_real : n_real + n_bool] = gear.slave.getBoolean(booleans)
        rows[k, n_real + n_bool :] = deck.slave.getReal(deck_recorded)

    step_jacobi(gear, deck, time, pass_deck_motion, record)
    names = GEAR_RECORDED + GEAR_BOOLEANS + DECK_RECORDED
    series = {n: rows[:, i] for i, n in enumerate(names)}
    return LandingRun(time=time, series=series, geometry=geometry, time_offset=time_offset, passive=passive)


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


def plot_landing(run: LandingRun, path: str | os.PathLike) -> None:
    """Heights (deck spot, fuselage, feet), the fuselage's clearance above the deck, roll (deck,
    fuselage, relative), foot normal forces, leg stress ratios and the gear's slide along the deck
    over time, stacked, into a PNG/SVG/PDF."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    deg = 180.0 / math.pi
    t = run.time
    touchdown = run.final("landing.touchdownTime")
    fig, axes = plt.subplots(6, 1, figsize=(9, 14.5), sharex=True, constrained_layout=True)
    mode = "passive gear" if run.passive else "active gear (levelling)"
    fig.suptitle(f"FlexGearLanding on DeckMotion: {mode}, sea window timeOffset = {run.time_offset:g} s", fontsize=12)

    ax = axes[0]
    ax.plot(t, run["deck.y"], color="tab:blue", label="deck spot deck.y (= -heave)")
    ax.plot(t, run["fuselage.y"], color="tab:red", label="fuselage centre fuselage.y")
    ax.plot(t, run["footR.position.y"], color="tab:green", lw=0.9, label="right foot")
    ax.plot(t, run["footL.position.y"], color="tab:olive", lw=0.9, ls="--", label="left foot")
    ax.set_ylabel("height [m]")
    ax.set_title("Heights (inertial, y up)", fontsize=10, loc="left")

    ax = axes[1]
    ax.plot(t, 1e3 * run["fuselage.deckClearance"], color="tab:red", label="fuselage.deckClearance")
    ax.set_ylim(bottom=0.0)
    ax.set_ylabel("clearance [mm]")
    ax.set_title("Fuselage's lowest point above the deck (0: it hits the deck)", fontsize=10, loc="left")

    ax = axes[2]
    ax.plot(t, deg * run["deck.roll"], color="tab:blue", label="deck roll deck.roll (= -roll)")
    ax.plot(t, deg * run["fuselage.roll"], color="tab:red", label="fuselage roll")
    ax.plot(t, deg * run["fuselage.rollRelativeToDeck"], color="tab:purple", label="fuselage relative to deck")
    ax.set_ylabel("roll [deg]")
    ax.set_title("Roll (counter-clockwise seen from astern)", fontsize=10, loc="left")

    ax = axes[3]
    ax.plot(t, run["footR.normalForce"], color="tab:green", label="right foot")
    ax.plot(t, run["footL.normalForce"], color="tab:olive", ls="--", label="left foot")
    ax.set_ylabel("normal force [N]")
    ax.set_title("Deck normal force on the feet", fontsize=10, loc="left")

    ax = axes[4]
    ax.plot(t, run["legR.stressRatio"], color="tab:green", label="right leg")
    ax.plot(t, run["legL.stressRatio"], color="tab:olive", ls="--", label="left leg")
    ax.axhline(1.0, color="black", lw=0.8, ls=":", label="yield (ratio 1)")
    ax.set_ylim(bottom=0.0)
    ax.set_ylabel("stress ratio [1]")
    ax.set_title("Leg stress over allowable stress", fontsize=10, loc="left")

    ax = axes[5]
    ax.plot(t, 1e3 * slide(run), color="tab:brown", label="slide of the contact midpoint along the deck")
    ax.axhline(1e3 * run.final("landing.maxSlide"), color="tab:brown", lw=0.8, ls=":", label="landing.maxSlide (FMU)")
    ax.set_ylabel("slide [mm]")
    ax.set_xlabel("time [s]")
    ax.set_title("Gear slide along the deck since both feet touched", fontsize=10, loc="left")

    for ax in axes:
        if touchdown >= 0:
            ax.axvline(touchdown, color="grey", lw=0.8, ls="-.")
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.legend(fontsize=8, loc="best")
    if touchdown >= 0:
        axes[0].annotate(
            f" touchdown {touchdown:.3f} s", xy=(touchdown, 0.02), xycoords=("data", "axes fraction"), fontsize=8, color="grey"
        )
    axes[-1].set_xlim(t[0], t[-1])
    fig.savefig(path, dpi=110)
    plt.close(fig)


def print_metrics(run: LandingRun, out=sys.stdout) -> None:
    for name, unit in METRICS:
        value = run.final(name)
        shown = f"{math.degrees(value):.3f} deg" if unit == "rad" else f"{value:.4g} {unit}"
        print(f"{name:<24} = {shown}", file=out)
    print(f"{'landing.tippedOver':<24} = {bool(run.final('landing.tippedOver'))}", file=out)
    both = bool(run.final("footR.inContact")) and bool(run.final("footL.inContact"))
    print(f"{'both feet on the deck':<24} = {both} (at {run.time[-1]:g} s)", file=out)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--landing", help="FlexGearLanding.fmu (default: <target>/fmu/FlexGearLanding.fmu)")
    add_master_arguments(parser, "stop time", stop_time=5.0, step_size=0.001)
    parser.add_argument(
        "--time-offset", type=float, default=DEFAULT_TIME_OFFSET,
        help=f"DeckMotion's timeOffset: which window of the sea [s] (default {DEFAULT_TIME_OFFSET:g})",
    )
    parser.add_argument("--sea-state", type=int, help="DeckMotion's seaState, 2..8 (default: the FMU's, 6)")
    parser.add_argument("--passive", action="store_true", help="passive gear (controller.enabled = false)")
    parser.add_argument("--plot", help="time plot to write (PNG, SVG or PDF)")
    parser.add_argument("--picture", help="drawing of the gear on the deck at --picture-time (PNG)")
    parser.add_argument("--picture-time", type=float, help="time of --picture [s] (default: the largest stress)")
    parser.add_argument("--animate", help="animated GIF of the landing")
    parser.add_argument("--fps", type=float, default=25.0, help="GIF frames per second (default 25)")
    parser.add_argument("--slow-motion", type=float, default=2.0, help="GIF time stretch (default 2: half speed)")
    args = parser.parse_args(argv)
    try:
        run = run_landing(
            args.landing,
            time_offset=args.time_offset,
            sea_state=args.sea_state,
            passive=args.passive,
            **master_options(args),
        )
    except (ValueError, FileNotFoundError, KeyError) as e:
        print(f"deck_landing: error: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # an FMI call that failed: fmpy raises its own exception type
        print(f"deck_landing: the co-simulation failed: {e}", file=sys.stderr)
        return 1
    print_metrics(run)
    if args.plot:
        plot_landing(run, args.plot)
        print(f"wrote {args.plot}")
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
    sys.exit(main())
