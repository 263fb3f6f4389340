#!/usr/bin/env python3
"""FlexGear on a rolling deck: a fixed-step co-simulation master for FlexGear.fmu and DeckMotion.fmu.

    python examples/deck_coupling.py [--stop 60] [--step 0.01] [--time-offset 0] [--sea-state 6]
        [--set NAME=VALUE ...] [--settle 2] [--no-derivatives] [--csv FILE] [--plot FILE | --no-plot]
        [--list-parameters]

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

The master is Jacobi-type: both FMUs step from t to t + h with inputs taken at t. The
communication points are k·h, the last step shortened to end exactly at the stop time.
`--set NAME=VALUE` sets a parameter of whichever FMU has it (SI units, converted by the
variable's type). The run prints the largest tracking error and stress over the whole run and
after the start-up transient (`--settle`), and writes a CSV of every recorded variable (a row
of names, a row of units) and a plot.

This module also holds what `deck_landing.py` shares: the FMU wrapper, the stepping, the
parameter routing, the recorder and the command line's common options.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import difflib
import functools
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

from coupling import (  # noqa: E402
    FMI2_ERROR,
    FMI2_FATAL,
    Column,
    FmuCallFailed,
    FmuLog,
    RecordedColumns,
    communication_points,
    default_fmu_dir,
    default_output_dir,
    finish_axes,
    peak,
    print_peaks,
    run_command_line,
    save_figure,
    shade_transient,
    stacked_axes,
    write_csv,
)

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
# What the master records of FlexGear (the CSV's columns after DeckMotion's).
GEAR_RECORDED = (
    "deck.roll",
    "reference.roll",
    "fuselage.roll",
    "fuselage.rollRate",
    "control.error",
    "control.torque",
    "legR.tipDeflection",
    "legL.tipDeflection",
    "legR.rootStress",
    "legL.rootStress",
    "legR.stressRatio",
    "legL.stressRatio",
)
# What it records of DeckMotion (ship frame: roll starboard down).
DECK_RECORDED = ("roll", "rollRate", "rollAcceleration")
# What describes the sea in a title: DeckMotion's sea state and the Hs and Tp in use.
DECK_SEA = ("seaState", "sea.significantWaveHeight", "sea.peakPeriod", "timeOffset")
# The start-up transient: FlexGear starts level with its legs bent (init.legR.q1) while the deck
# is already rolled, and the reference-velocity loop closes the error like exp(-lambda t) with
# controller.lambda = 4 1/s by default: after 2 s = 8/lambda the initial error is down to
# e^-8 = 3.4e-4 of itself and what remains is the steady tracking of the moving deck (measured,
# default sea: 0.98 deg at t = 0, 3.8e-4 deg at 2 s, 7e-5 deg after 3 s).
DEFAULT_SETTLING_TIME = 2.0  # s


# ---- the FMU wrapper ---------------------------------------------------------------------------


@functools.lru_cache(maxsize=None)
def _description(path: str, mtime: float):
    return read_model_description(path)


def model_description(fmu_path: str | os.PathLike):
    """fmpy's model description of the FMU, read once per file version."""
    path = os.fspath(fmu_path)
    return _description(path, os.path.getmtime(path))


class _Slave:
    """One extracted, instantiated FMU with name-based access. Every FMI call goes through
    `call`, which turns a failed status into `FmuCallFailed` carrying the FMU's logged reason
    and remembers the worst status, so that `close` calls only what the standard still allows."""

    def __init__(self, fmu_path: Path, instance_name: str, workdir: str) -> None:
        self.description = model_description(fmu_path)
        self.model = self.description.modelName
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.vrs = {name: v.valueReference for name, v in self.variables.items()}
        unzipdir = extract(os.fspath(fmu_path), unzipdir=os.path.join(workdir, instance_name))
        self.instance_name = instance_name
        self.log = FmuLog.shared()
        # The current communication point (for messages), the worst status returned so far, and
        # whether the instance left initialization mode (only then is fmi2Terminate allowed).
        self.time: float | None = None
        self.status = 0
        self.initialized = False
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        mark = len(self.log)
        try:
            self.slave.instantiate(callbacks=self.log.callbacks)
        except Exception:  # fmpy raises a bare Exception when fmi2Instantiate returns NULL
            self.status = FMI2_FATAL
            raise FmuCallFailed(self.model, "fmi2Instantiate", FMI2_ERROR, None, self.log.since(mark, instance_name)) from None

    def call(self, function: str, *args):
        """`self.slave.<function>(*args)`; a status of fmi2Discard or worse raises FmuCallFailed
        with the messages the FMU logged during the call (no chained fmpy traceback)."""
        mark = len(self.log)
        try:
            return getattr(self.slave, function)(*args)
        except FMICallException as e:
            self.status = max(self.status, e.status)
            raise FmuCallFailed(self.model, e.function, e.status, self.time, self.log.since(mark, self.instance_name)) from None

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{name!r} is not a variable of {self.model}") from None

    def vr(self, names: Sequence[str]) -> list[int]:
        return [self.variable(n).valueReference for n in names]

    def set_values(self, values: dict[str, object]) -> None:
        """Set variables by name, each with the fmi2Set function of its type."""
        for name, value in values.items():
            variable = self.variable(name)
            vr = [variable.valueReference]
            kind = variable.type
            if kind == "Real":
                self.call("setReal", vr, [float(value)])
            elif kind in ("Integer", "Enumeration"):
                self.call("setInteger", vr, [int(value)])
            elif kind == "Boolean":
                self.call("setBoolean", vr, [bool(value)])
            elif kind == "String":
                self.call("setString", vr, [str(value)])
            else:
                raise TypeError(f"{self.model}.{name} has the unsupported type {kind}")

    def get_values(self, names: Sequence[str]) -> dict[str, object]:
        """Read variables by name, each with the fmi2Get function of its type."""
        getters = {**Recorder.GETTERS, "String": "getString"}
        return {n: self.call(getters[self.variable(n).type], [self.variable(n).valueReference])[0] for n in names}

    def column(self, name: str) -> Column:
        """The CSV/plot column of a variable: its unit and display unit from the modelDescription."""
        variable = self.variable(name)
        declared = variable.declaredType
        unit = variable.unit or (declared.unit if declared is not None else None) or ""
        display = variable.displayUnit or (declared.displayUnit if declared is not None else None) or unit
        factor, offset = 1.0, 0.0
        if display != unit:
            (definition,) = [u for u in self.description.unitDefinitions if u.name == unit]
            (chosen,) = [d for d in definition.displayUnits if d.name == display]
            factor, offset = float(chosen.factor), float(chosen.offset)
        return Column(name, self.model, variable.type, unit, display, factor, offset)

    def exit_initialization(self) -> None:
        self.call("exitInitializationMode")
        self.initialized = True

    def close(self) -> None:
        """fmi2Terminate where allowed (initialized, no fmi2Error: after fmi2Discard the standard
        still allows it), then fmi2FreeInstance (not after fmi2Fatal, after which no function may
        be called). Failures here are not reported: they must not mask the one being raised."""
        if self.status >= FMI2_FATAL:
            return
        if self.initialized and self.status < FMI2_ERROR:
            with contextlib.suppress(FMICallException):
                self.slave.terminate()
        with contextlib.suppress(Exception):
            self.slave.freeInstance()


@contextlib.contextmanager
def gear_and_deck(
    gear_fmu: str | os.PathLike | None, gear_model: str, deck_fmu: str | os.PathLike | None, workdir_prefix: str
) -> Iterator[tuple[_Slave, _Slave]]:
    """The gear (instance `gear`) and DeckMotion (instance `deck`) instantiated from FMUs extracted
    into a temporary directory; both terminated and freed (as far as allowed), the directory
    removed, afterwards. An FMU not given is `<gear_model>.fmu` or `DeckMotion.fmu` where
    build-fmu writes them."""
    gear_fmu, deck_fmu = fmu_paths(gear_fmu, gear_model, deck_fmu)
    workdir = tempfile.mkdtemp(prefix=workdir_prefix)
    slaves: list[_Slave] = []
    try:
        slaves.append(_Slave(deck_fmu, "deck", workdir))
        slaves.append(_Slave(gear_fmu, "gear", workdir))
        deck, gear = slaves
        yield gear, deck
    finally:
        for fmu in reversed(slaves):
            fmu.close()
        shutil.rmtree(workdir, ignore_errors=True)


def fmu_paths(
    gear_fmu: str | os.PathLike | None, gear_model: str, deck_fmu: str | os.PathLike | None
) -> tuple[Path, Path]:
    """The gear's and the deck's FMU files (the build-fmu defaults for those not given);
    FileNotFoundError naming the build command for a missing one."""
    fmu_dir = default_fmu_dir()
    paths = Path(gear_fmu or fmu_dir / f"{gear_model}.fmu"), Path(deck_fmu or fmu_dir / "DeckMotion.fmu")
    for path in paths:
        if not path.is_file():
            raise FileNotFoundError(f"{path} does not exist: build it with `cargo run --release -p build-fmu`")
    return paths


# ---- stepping ----------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class FixedSteps:
    """How a master steps: from 0 to `stop_time` in communication steps of `step_size` (the last
    one shortened to end on `stop_time`), the gear's inputs extrapolated with their derivatives
    (`input_derivatives`) or held over each step."""

    stop_time: float
    step_size: float
    input_derivatives: bool

    def __post_init__(self) -> None:
        self.points()  # refuses a step or stop time that is not finite and > 0

    def points(self) -> np.ndarray:
        """The communication points t_k = k·h before `stop_time`, then `stop_time` itself."""
        return communication_points(self.stop_time, self.step_size)


def deck_transfer(
    gear: _Slave, deck: _Slave, connections: Sequence[tuple[str, str, float]], input_derivatives: bool
) -> Callable[[], None]:
    """The transfer of DeckMotion's outputs into the gear's inputs along `connections`, (deck
    output, gear input, sign) each; with `input_derivatives`, their exact first derivatives too.
    Multiplying by ±1 is exact: the gear gets the deck's values bit for bit, signed."""
    deck_out = deck.vr([d for d, _, _ in connections])
    gear_in = gear.vr([g for _, g, _ in connections])
    signs = [s for _, _, s in connections]
    orders = [1] * len(gear_in)

    def pass_deck_motion() -> None:
        gear.call("setReal", gear_in, [sign * v for sign, v in zip(signs, deck.call("getReal", deck_out))])
        if input_derivatives:
            rates = deck.call("getRealOutputDerivatives", deck_out, orders)
            gear.call("setRealInputDerivatives", gear_in, orders, [sign * v for sign, v in zip(signs, rates)])

    return pass_deck_motion


def initialize(
    gear: _Slave, deck: _Slave, stop_time: float, pass_deck_motion, set_deck: Callable[[], None], set_gear: Callable[[], None]
) -> None:
    """Initialization as libcosim does it: both FMUs set up from 0 to `stop_time` and in
    initialization mode; `set_deck` sets the deck's parameters and the deck (no inputs) leaves
    initialization mode first; then `set_gear` sets the gear's, the deck's initial motion is passed
    and the gear leaves it (the landing gear is placed from that motion)."""
    for fmu in (deck, gear):
        fmu.time = 0.0
        fmu.call("setupExperiment", None, 0.0, stop_time)
        fmu.call("enterInitializationMode")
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
        t, h = float(time[k]), float(time[k + 1] - time[k])
        for fmu in (gear, deck):
            fmu.time = t
            fmu.call("doStep", t, h)
            fmu.time = float(time[k + 1])
        pass_deck_motion()
        record(k + 1)


class Recorder:
    """The recorded variables of several FMUs, read at each communication point into one table
    (Booleans and Integers as floats), with their columns (units, display units)."""

    GETTERS = {"Real": "getReal", "Integer": "getInteger", "Enumeration": "getInteger", "Boolean": "getBoolean"}

    def __init__(self, points: int, groups: Sequence[tuple[_Slave, Sequence[str]]]) -> None:
        self.columns: list[Column] = []
        self._reads: list[tuple[_Slave, str, list[int], list[int]]] = []
        for fmu, names in groups:
            by_type: dict[str, tuple[list[int], list[int]]] = {}
            for name in names:
                variable = fmu.variable(name)
                vrs, positions = by_type.setdefault(self.GETTERS[variable.type], ([], []))
                vrs.append(variable.valueReference)
                positions.append(len(self.columns))
                self.columns.append(fmu.column(name))
            self._reads += [(fmu, getter, vrs, positions) for getter, (vrs, positions) in by_type.items()]
        names = [c.name for c in self.columns]
        if len(set(names)) != len(names):
            raise ValueError(f"recorded names must be unique across the FMUs: {names}")
        self.rows = np.empty((points, len(self.columns)))

    def __call__(self, k: int) -> None:
        row = self.rows[k]
        for fmu, getter, vrs, positions in self._reads:
            row[positions] = fmu.call(getter, vrs)

    def series(self) -> dict[str, np.ndarray]:
        return {c.name: self.rows[:, i] for i, c in enumerate(self.columns)}


# ---- parameters from the command line ----------------------------------------------------------


class ParameterError(ValueError):
    """A `--set NAME=VALUE` that names no parameter or a value its type cannot take."""


BOOLEAN_WORDS = {"true": True, "1": True, "yes": True, "on": True, "false": False, "0": False, "no": False, "off": False}


def assignment(text: str) -> tuple[str, str]:
    """argparse type of `--set`: `NAME=VALUE` split at the first `=`."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name.strip(), value.strip()


def convert_value(model: str, variable, text: str):
    """The value `text` as the variable's type takes it: Real (a float), Integer, Boolean
    (true/false, 1/0, yes/no, on/off), String (as is), Enumeration (an item's name or value)."""
    kind = variable.type
    name = f"{model} {variable.name}"
    if kind == "Real":
        try:
            return float(text)
        except ValueError:
            raise ParameterError(f"{name} is a Real [{variable.unit or '1'}]: {text!r} is not a number") from None
    if kind == "Integer":
        try:
            return int(text, 10)
        except ValueError:
            raise ParameterError(f"{name} is an Integer: {text!r} is not a whole number") from None
    if kind == "Boolean":
        try:
            return BOOLEAN_WORDS[text.lower()]
        except KeyError:
            raise ParameterError(f"{name} is a Boolean: {text!r} is not true or false") from None
    if kind == "String":
        return text
    if kind == "Enumeration":
        items = {item.name: int(item.value) for item in variable.declaredType.items}
        if text in items:
            return items[text]
        with contextlib.suppress(ValueError):
            if int(text, 10) in items.values():
                return int(text, 10)
        choices = ", ".join(f"{n} ({v})" for n, v in items.items())
        raise ParameterError(f"{name} is an Enumeration: {text!r} is none of {choices}")
    raise ParameterError(f"{name} has the unsupported type {kind}")


def route_parameters(assignments: Sequence[tuple[str, str]], descriptions: dict[str, object]) -> dict[str, dict[str, object]]:
    """Route each (NAME, VALUE) to the FMU that has a parameter NAME, converted by its type.

    `descriptions` maps a role (`gear`, `deck`) to a model description. A name both FMUs have
    must be written `<modelName>.NAME`. An unknown name, a variable that is not a parameter or a
    value its type refuses raises ParameterError naming the variable (with close matches)."""
    routed: dict[str, dict[str, object]] = {role: {} for role in descriptions}
    parameters = {
        role: {v.name: v for v in d.modelVariables if v.causality == "parameter"} for role, d in descriptions.items()
    }
    everything = {role: {v.name: v for v in d.modelVariables} for role, d in descriptions.items()}
    models = {role: d.modelName for role, d in descriptions.items()}
    for name, text in assignments:
        owners = [role for role in descriptions if name in everything[role]]
        for role, model in models.items():
            if name.startswith(model + ".") and name[len(model) + 1 :] in everything[role]:
                owners, name = [role], name[len(model) + 1 :]
        if len(owners) > 1:
            raise ParameterError(f"{name} is a variable of {' and '.join(models[r] for r in owners)}: write <modelName>.{name}")
        if not owners:
            known = [n for role in descriptions for n in parameters[role]]
            close = difflib.get_close_matches(name, known, n=6, cutoff=0.6)
            hint = f"; close matches: {', '.join(close)}" if close else "; --list-parameters lists them"
            raise ParameterError(f"{name} is not a parameter of {' or '.join(models.values())}{hint}")
        (role,) = owners
        variable = everything[role][name]
        if variable.causality != "parameter":
            article = "an" if variable.causality[0] in "aeiou" else "a"
            raise ParameterError(
                f"{models[role]} {name} is {article} {variable.causality} variable, not a parameter: it cannot be set"
            )
        routed[role][name] = convert_value(models[role], variable, text)
    return routed


def list_parameters(descriptions: dict[str, object], out=sys.stdout) -> None:
    """Print every parameter of each FMU: name, type, unit, start value, description."""
    for description in descriptions.values():
        print(f"{description.modelName} parameters (SI units):", file=out)
        for v in description.modelVariables:
            if v.causality == "parameter":
                unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None) or ""
                print(f"  {v.name:<28} {v.type:<11} {unit:<10} start {v.start!s:<10} {v.description or ''}", file=out)


# ---- the command line both masters share -------------------------------------------------------


def finite_float(text: str) -> float:
    """argparse type: a finite number."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def positive_time(text: str) -> float:
    """argparse type of --step and --stop: a finite time > 0 [s] (the runs start at 0 s)."""
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0 s (the run starts at t = 0 s), got {text}")
    return value


def add_master_arguments(
    parser: argparse.ArgumentParser,
    stop_help: str,
    stop_time: float,
    step_size: float,
    time_offset: float,
    settling_help: str,
    settling_time: float,
    output_name: str,
) -> None:
    """The options of both masters' command lines; `master_options` maps the run's to the run
    function's arguments, `prepare_parameters` routes `--set`."""
    out = default_output_dir()
    parser.add_argument("--deck", help="DeckMotion.fmu (default: <target>/fmu/DeckMotion.fmu)")
    parser.add_argument("--stop", type=positive_time, default=stop_time, help=f"{stop_help} [s] (default {stop_time:g})")
    parser.add_argument(
        "--step", type=positive_time, default=step_size,
        help=f"communication step [s] (default {step_size:g}); the last step is shortened to end at --stop",
    )
    parser.add_argument("--no-derivatives", action="store_true", help="hold the inputs over each step")
    parser.add_argument(
        "--time-offset", type=finite_float, default=time_offset,
        help=f"DeckMotion's timeOffset: which window of the sea [s] (default {time_offset:g})",
    )
    parser.add_argument("--sea-state", type=int, help="DeckMotion's seaState, 2..8 (default: the FMU's, 6)")
    parser.add_argument(
        "--set", action="append", type=assignment, default=[], metavar="NAME=VALUE",
        help="set a parameter of the gear or of DeckMotion (found by name; SI units; repeatable), "
        "e.g. --set controller.lambda=2 --set seed=7 --set spectrum=2 (JONSWAP)",
    )
    parser.add_argument("--list-parameters", action="store_true", help="list both FMUs' parameters and exit")
    parser.add_argument("--settle", type=finite_float, default=settling_time, help=f"{settling_help} [s] (default {settling_time:g})")
    parser.add_argument("--csv", default=out / f"{output_name}.csv", type=Path, help=f"CSV to write (default {out / output_name}.csv)")
    parser.add_argument(
        "--plot", default=out / f"{output_name}.png", type=Path,
        help=f"plot to write: PNG, or SVG/PDF by the suffix (default {out / output_name}.png)",
    )
    parser.add_argument("--no-plot", action="store_true", help="write no plot (faster)")


def master_options(args: argparse.Namespace) -> dict:
    """The values of `add_master_arguments`'s run options, by the run functions' names."""
    return {
        "deck_fmu": args.deck,
        "stop_time": args.stop,
        "step_size": args.step,
        "input_derivatives": not args.no_derivatives,
    }


def prepare_parameters(
    parser: argparse.ArgumentParser, args: argparse.Namespace, gear_fmu: str | None, gear_model: str
) -> dict[str, dict[str, object]] | None:
    """`--time-offset`, `--sea-state` and then `--set` (which wins) routed to `gear` and `deck`
    start values; `--list-parameters` prints the parameters and gives None. A bad name or value
    ends the program as argparse does (usage, the message, exit status 2); a missing FMU raises
    FileNotFoundError."""
    gear_path, deck_path = fmu_paths(gear_fmu, gear_model, args.deck)
    descriptions = {"gear": model_description(gear_path), "deck": model_description(deck_path)}
    if args.list_parameters:
        list_parameters(descriptions)
        return None
    shortcuts = [("timeOffset", repr(args.time_offset))]
    if args.sea_state is not None:
        shortcuts.append(("seaState", str(args.sea_state)))
    try:
        return route_parameters(shortcuts + list(args.set), descriptions)
    except ParameterError as e:
        parser.error(f"argument --set: {e}")


def fail(parser: argparse.ArgumentParser, error: Exception) -> int:
    """Report an error as one line on stderr, `<prog>: error: <message>`; the exit status 1."""
    print(f"{parser.prog}: error: {error}", file=sys.stderr)
    return 1


def run_description(gear_model: str, sea: dict[str, object], steps: FixedSteps) -> str:
    """What ran, for titles: the FMUs, the sea, the step and the stop time."""
    points = steps.points()
    last = points[-1] - points[-2]
    shortened = "" if math.isclose(last, steps.step_size, rel_tol=1e-9) else f", last step {last:.6g} s"
    inputs = "input derivatives" if steps.input_derivatives else "inputs held"
    return (
        f"{gear_model}.fmu on DeckMotion.fmu, sea state {sea['seaState']} (Hs {sea['sea.significantWaveHeight']:.3g} m, "
        f"Tp {sea['sea.peakPeriod']:.3g} s, timeOffset {sea['timeOffset']:g} s)\n"
        f"step {steps.step_size:g} s, 0 to {steps.stop_time:g} s ({len(points) - 1} steps{shortened}), {inputs}"
    )


# ---- FlexGear on the deck ----------------------------------------------------------------------


@dataclasses.dataclass
class CouplingRun(RecordedColumns):
    """The recorded run: `time`, one array per recorded name (DeckMotion's `roll`, `rollRate`,
    `rollAcceleration`, then FlexGear's), their columns (units) and what ran."""

    time: np.ndarray
    series: dict[str, np.ndarray]
    columns: list[Column] = dataclasses.field(default_factory=list)
    description: str = ""

    def max_abs(self, name: str) -> float:
        return float(np.max(np.abs(self.series[name])))

    def max_stress_ratio(self) -> float:
        return max(float(np.max(self.series[n])) for n in ("legR.stressRatio", "legL.stressRatio"))

    def peaks(self, settled_from: float) -> list:
        """Largest |deck roll|, |tracking error|, |root stress| and stress ratio, whole run and settled."""
        out = []
        for label, names in (
            ("deck roll", ("roll",)),
            ("tracking error control.error", ("control.error",)),
            ("leg root stress", ("legR.rootStress", "legL.rootStress")),
            ("leg stress ratio", ("legR.stressRatio", "legL.stressRatio")),
        ):
            values = np.max(np.abs([self.display(n) for n in names]), axis=0)
            out.append(peak(label, self.column(names[0]).display_unit or "1", self.time, values, settled_from))
        return out


def run_master(
    flexgear_fmu: str | os.PathLike | None = None,
    deck_fmu: str | os.PathLike | None = None,
    stop_time: float = 60.0,
    step_size: float = 0.01,
    input_derivatives: bool = True,
    deck_parameters: dict[str, object] | None = None,
    reference_source: int = REFERENCE_SOURCE_DECK,
    gear_parameters: dict[str, object] | None = None,
) -> CouplingRun:
    """Co-simulate FlexGear on DeckMotion from 0 to `stop_time` with communication step `step_size`.

    `reference_source` is FlexGear's `reference.source` (2 deck, the point of the coupling; 1 the
    paper's sinusoid, with the deck inputs connected but unused); a `reference.source` in
    `gear_parameters` wins. `gear_parameters` / `deck_parameters` are start values by name, set
    with the variable's type (e.g. `{"timeOffset": 600.0}`, `{"controller.lambda": 2.0}`).
    Raises FmuCallFailed (the FMU's reason) if an FMU refuses a value or a step.
    """
    steps = FixedSteps(stop_time, step_size, input_derivatives)
    gear_start = {"reference.source": reference_source, **(gear_parameters or {})}
    with gear_and_deck(flexgear_fmu, "FlexGear", deck_fmu, "deck-coupling-") as (gear, deck):
        pass_deck_motion = deck_transfer(gear, deck, DECK_TO_GEAR, steps.input_derivatives)
        initialize(
            gear, deck, steps.stop_time, pass_deck_motion,
            lambda: deck.set_values(deck_parameters or {}), lambda: gear.set_values(gear_start),
        )
        time = steps.points()
        record = Recorder(len(time), [(deck, DECK_RECORDED), (gear, GEAR_RECORDED)])
        step_jacobi(gear, deck, time, pass_deck_motion, record)
        return CouplingRun(time, record.series(), record.columns, run_description("FlexGear", deck.get_values(DECK_SEA), steps))


def plot_coupling(run: CouplingRun, path: str | os.PathLike, settled_from: float) -> Path:
    """Roll (reference and fuselage), the tracking error over the whole run and after settling,
    the legs' tip deflections and root stresses, stacked over time, in display units."""
    fig, axes = stacked_axes(5, run.description)
    t = run.time

    ax = axes[0]
    unit = run.column("reference.roll").display_unit
    # The fuselage follows the reference within a thousandth of a degree: a wide pale band for the
    # reference and a dark dashed line on it keep both visible.
    ax.plot(
        t, run.display("reference.roll"), color="tab:blue", lw=4.0, alpha=0.35,
        label="reference.roll\n(= deck.roll = -DeckMotion roll)",
    )
    ax.plot(t, run.display("fuselage.roll"), color="black", lw=1.1, ls="--", label="fuselage.roll")
    ax.set_ylabel(f"roll [{unit}]")
    ax.set_title("Roll in the gear's frame (counter-clockwise seen from astern)", fontsize=10, loc="left")

    ax = axes[1]
    ax.plot(t, run.display("control.error"), color="tab:red", lw=1.0, label="control.error")
    ax.set_ylabel(f"error [{unit}]")
    ax.set_title("Tracking error fuselage.roll - reference.roll, whole run", fontsize=10, loc="left")

    ax = axes[2]
    late = t >= settled_from
    if late.any():
        ax.plot(t[late], run.display("control.error")[late], color="tab:red", lw=1.0, label="control.error")
    else:
        ax.text(0.5, 0.5, f"the run ends before the settling time {settled_from:g} s", transform=ax.transAxes, ha="center")
    ax.set_ylabel(f"error [{unit}]")
    ax.set_title(f"Tracking error after settling (t >= {settled_from:g} s), zoomed", fontsize=10, loc="left")

    ax = axes[3]
    ax.plot(t, run.display("legR.tipDeflection"), color="tab:green", lw=1.2, label="legR.tipDeflection")
    ax.plot(t, run.display("legL.tipDeflection"), color="tab:purple", lw=1.0, ls="--", label="legL.tipDeflection")
    ax.set_ylabel(f"deflection [{run.column('legR.tipDeflection').display_unit}]")
    ax.set_title("Leg tip deflection along each leg's normal (up for the right leg, down for the left)", fontsize=10, loc="left")

    ax = axes[4]
    # The two roots carry the same stress to within a fraction of a per cent: band and dashes.
    ax.plot(t, run.display("legR.rootStress"), color="tab:green", lw=4.0, alpha=0.4, label="legR.rootStress")
    ax.plot(t, run.display("legL.rootStress"), color="black", lw=1.0, ls="--", label="legL.rootStress")
    ax.set_ylabel(f"stress [{run.column('legR.rootStress').display_unit}]")
    ax.set_title("Leg root bending stress (each link)", fontsize=10, loc="left")

    shade_transient(axes, settled_from, t)
    finish_axes(axes, t)
    return save_figure(fig, path)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Output: a table of the largest tracking error and stress over the whole run and after "
        "--settle, a CSV (row 1 variable names, row 2 units) and a plot. See README.md, 'Python examples'.",
    )
    parser.add_argument("--flexgear", help="FlexGear.fmu (default: <target>/fmu/FlexGear.fmu)")
    add_master_arguments(
        parser, "stop time", stop_time=60.0, step_size=0.01, time_offset=0.0,
        settling_help="settling time: the steady-state figures are taken from here on",
        settling_time=DEFAULT_SETTLING_TIME, output_name="deck_coupling",
    )
    args = parser.parse_args(argv)
    try:
        parameters = prepare_parameters(parser, args, args.flexgear, "FlexGear")
        if parameters is None:
            return 0
        run = run_master(
            args.flexgear, deck_parameters=parameters["deck"], gear_parameters=parameters["gear"], **master_options(args)
        )
    except (FmuCallFailed, FileNotFoundError) as e:
        return fail(parser, e)
    print(run.description)
    print_peaks(run.peaks(args.settle), sys.stdout)
    print(f"wrote {write_csv(args.csv, run.time, args.step, run.columns, run.series)}")
    if not args.no_plot:
        print(f"wrote {plot_coupling(run, args.plot, args.settle)}")
    return 0


if __name__ == "__main__":
    run_command_line(main)
