"""What the example co-simulation masters share, without importing fmpy at module level: where
`build-fmu` writes the FMUs, how DeckMotion's outputs drive FlexGearLanding's inputs, the
communication grid, the FMU logger and its error, the CSV writer, the transient/steady-state
split of a series, and the matplotlib styling of the plots.

Imported by `deck_coupling.py`, `deck_landing.py` and `landing_study.py` (whose Dask workers
get this module's code by value, so they need no copy of it; that is why fmpy, matplotlib and
ctypes structures are imported inside the functions that need them).
"""

from __future__ import annotations

import collections
import csv
import dataclasses
import decimal
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parents[1]

# DeckMotion output -> FlexGearLanding input and the sign between them (docs/DECK.md §1,
# docs/LANDING.md §2): deck.x = sway, deck.y = -heave, deck.roll = -roll, the same for the rates.
LANDING_DECK_TO_GEAR = (
    ("sway", "deck.x", 1.0),
    ("heave", "deck.y", -1.0),
    ("roll", "deck.roll", -1.0),
    ("swayRate", "deck.xRate", 1.0),
    ("heaveRate", "deck.yRate", -1.0),
    ("rollRate", "deck.rollRate", -1.0),
    ("rollAcceleration", "deck.rollAcceleration", -1.0),
)


def default_fmu_dir() -> Path:
    """Where `cargo run --release -p build-fmu` writes the FMUs: `<cargo target dir>/fmu`."""
    target = os.environ.get("CARGO_TARGET_DIR")
    return (Path(target) if target else REPO_ROOT / "target") / "fmu"


def default_output_dir() -> Path:
    """Where the examples write their CSV and plots unless told otherwise: `<cargo target
    dir>/examples` (inside the ignored target directory, so a run never dirties the work tree)."""
    return default_fmu_dir().parent / "examples"


def run_command_line(main) -> None:
    """`sys.exit(main())`, without a traceback when the reader of stdout goes away early
    (`script.py | head`): Python's recommended handling of SIGPIPE's BrokenPipeError."""
    try:
        status = main()
        sys.stdout.flush()
    except BrokenPipeError:
        # The interpreter flushes stdout again at exit: point it at /dev/null first.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        status = 1
    sys.exit(status)


# ---- the communication grid --------------------------------------------------------------------

# A remainder of the stop time shorter than this fraction of a step is folded into the previous
# step instead of becoming a step of its own: it is rounding of stop/step (e.g. 10 / 0.01 =
# 1000.0000000000001), not a step the user asked for. The stretched last step is longer than
# `step` by at most this fraction, far inside what an FMU's `close_to` check of the stop time
# and its own error control accept.
REMAINDER_ROUNDING = 1e-9


def communication_points(stop_time: float, step_size: float, start_time: float = 0.0) -> np.ndarray:
    """The communication points t_k = start + k·h for every k with t_k before `stop_time`, then
    `stop_time` itself: each point computed from k (no accumulated rounding) and the last step
    shortened to land exactly on the stop time (0.3 to 1: 0, 0.3, 0.6, 0.9, 1; a step of 100 to
    1: 0, 1). Raises ValueError for a step that is not finite and > 0 or a stop time that is
    not finite and after the start."""
    if not (math.isfinite(step_size) and step_size > 0):
        raise ValueError(f"step_size and stop_time must be > 0 and finite (got step_size = {step_size})")
    if not (math.isfinite(stop_time) and stop_time > start_time):
        raise ValueError(
            f"step_size and stop_time must be > 0 and finite, stop_time after the start time {start_time:g} s"
            f" (got stop_time = {stop_time})"
        )
    steps = max(1, math.ceil((stop_time - start_time) / step_size - REMAINDER_ROUNDING))
    points = start_time + step_size * np.arange(steps + 1, dtype=float)
    points[-1] = stop_time
    return points


# ---- the FMU's logger and the error a failed call raises ---------------------------------------

STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")
# Messages a process keeps (FmuLog): far more than one failed call logs.
LOG_KEPT = 1000
FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = 2, 3, 4


class FmuCallFailed(Exception):
    """An FMI function of one FMU returned fmi2Discard or worse; the message carries what the FMU
    logged during that call (its reason), so it is the one line a user needs."""

    def __init__(self, model: str, function: str, status: int, time: float | None, messages: Sequence[str]) -> None:
        self.model, self.function, self.status, self.time = model, function, status, time
        self.messages = list(messages)
        status_name = STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else str(status)
        where = f" at t = {time:.6g} s" if time is not None else ""
        text = f"{model}: {function}{where} returned fmi2{status_name}"
        text += ": " + " | ".join(self.messages) if self.messages else " (the FMU logged no reason)"
        super().__init__(text)


class FmuLog:
    """The fmi2CallbackFunctions whose logger keeps every FMU's messages, by instance name.

    fmpy's native proxy (`addLoggerProxy`) formats the printf-style message in C before the
    Python callback runs, but it keeps ONE Python logger for the whole process (a static in
    fmpy's logging library): whichever struct was registered last receives the messages of
    every instance. So there is one shared log (`FmuLog.shared()`), registered again before
    each instantiation (in case other code registered its own since), and messages are told
    apart by the instance name the FMU passes. `since(mark, instance)` gives an instance's
    messages logged after `len(log)` was `mark`. Only the last `LOG_KEPT` messages of the
    process are kept, so a long study's worker does not grow with every warning."""

    @classmethod
    def shared(cls) -> FmuLog:
        """The process's log, registered. It is kept on fmpy's logging module, one per process
        like the proxy it serves: not on this class, which travels by value (ctypes callbacks
        and all) when the landing study ships this module to its Dask workers."""
        import fmpy.logging

        log = getattr(fmpy.logging, "_flexgear_shared_log", None)
        if log is None:
            log = cls()
            fmpy.logging._flexgear_shared_log = log
        log.register()
        return log

    def __init__(self) -> None:
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )

        # (number, instance name, status, text); `logged` counts every message ever received.
        self.messages: collections.deque[tuple[int, str, int, str]] = collections.deque(maxlen=LOG_KEPT)
        self.logged = 0
        self.callbacks = fmi2CallbackFunctions()
        # The thunks live as long as this object: the FMU keeps the struct's pointer.
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def register(self) -> None:
        """Make this log fmpy's proxy target: the proxy takes the struct's logger as its target
        and puts itself in its place, so the Python logger is put back first (registering the
        proxy as its own target would recurse)."""
        from ctypes import byref

        from fmpy.logging import addLoggerProxy

        self.callbacks.logger = self._logger
        addLoggerProxy(byref(self.callbacks))

    def _log(self, _env, instance, status, _category, message) -> None:
        name = (instance or b"").decode("utf-8", "replace")
        self.messages.append((self.logged, name, status, (message or b"").decode("utf-8", "replace")))
        self.logged += 1

    def __len__(self) -> int:
        return self.logged

    def since(self, mark: int, instance: str) -> list[str]:
        return [text for number, name, _, text in self.messages if number >= mark and name == instance]


# ---- CSV ---------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Column:
    """One recorded variable: its name in its FMU, the FMU's modelName, its FMI type, its unit
    as the modelDescription declares it ("" for none) and its display unit (name, factor, offset:
    display = factor · value + offset; the unit itself with factor 1 when none is declared)."""

    name: str
    model: str
    type: str
    unit: str
    display_unit: str
    display_factor: float = 1.0
    display_offset: float = 0.0

    def display(self, values: np.ndarray) -> np.ndarray:
        return self.display_factor * np.asarray(values) + self.display_offset

    def label(self) -> str:
        """`name [display unit]`, for plot axes and legends."""
        return f"{self.name} [{self.display_unit or '1'}]"


TIME_COLUMN = Column(name="time", model="", type="Real", unit="s", display_unit="s")


class RecordedColumns:
    """What a recorded run (a dataclass with `series` and `columns`) gives its plots: a
    variable's column, and its series in the column's display unit."""

    series: dict[str, np.ndarray]
    columns: list[Column]

    def column(self, name: str) -> Column:
        (column,) = [c for c in self.columns if c.name == name]
        return column

    def display(self, name: str) -> np.ndarray:
        """The series in its display unit (deg, mm, MPa, ...)."""
        return self.column(name).display(self.series[name])


#: Most decimals a grid time is rounded to: a step with more has no short decimal form (1/3 s).
MOST_GRID_DECIMALS = 12


def _decimals(x: float) -> int:
    """The digits after the decimal point of x's shortest text (0.025: 3, 1e-07: 7, 10.0: 1)."""
    return max(0, -decimal.Decimal(repr(float(x))).as_tuple().exponent)


def grid_time_text(t: float, step_size: float, stop_time: float) -> str:
    """A communication point k·h (or the stop time) as CSV text: rounded to the decimals the step
    and the stop time are written with, so that 9 × 0.001 reads 0.009, not the binary
    0.009000000000000001; rounding moves it by an ulp or so. A step without a short decimal form
    leaves the time as it is."""
    digits = max(_decimals(step_size), _decimals(stop_time))
    return repr(round(float(t), digits) if digits <= MOST_GRID_DECIMALS else float(t))


def write_csv(
    path: str | os.PathLike, time: np.ndarray, step_size: float, columns: Sequence[Column], series: dict[str, np.ndarray]
) -> Path:
    """Write the run as CSV: a header row of variable names (`time`, then each FMU's names as
    they are in its modelDescription), a second row of their units (SI, from the
    modelDescription; empty for Integers, Booleans and dimensionless variables without a unit),
    then one row per communication point of the grid of `step_size` (`grid_time_text`). Reals are
    written in full precision (the shortest text that reads back to the same float), Integers and
    Booleans as integers."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    as_int = [c.type != "Real" for c in columns]
    data = [series[c.name] for c in columns]
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([TIME_COLUMN.name, *(c.name for c in columns)])
        writer.writerow([TIME_COLUMN.unit, *(c.unit for c in columns)])
        for k, t in enumerate(time):
            values = (int(d[k]) if i else repr(float(d[k])) for d, i in zip(data, as_int))
            writer.writerow([grid_time_text(t, step_size, time[-1]), *values])
    return path


# ---- transient and steady state ----------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Peak:
    """The largest magnitude of one series over the whole run and after `settled_from` (None
    when the run ends before it), in display units."""

    label: str
    unit: str
    whole_run: float
    settled: float | None
    settled_from: float


def peak(label: str, unit: str, time: np.ndarray, values: np.ndarray, settled_from: float) -> Peak:
    """`Peak` of |values| (already in display units) over the run and over t >= settled_from."""
    magnitude = np.abs(np.asarray(values, dtype=float))
    late = magnitude[time >= settled_from]
    settled = float(np.nanmax(late)) if late.size and not np.all(np.isnan(late)) else None
    return Peak(label, unit, float(np.nanmax(magnitude)), settled, settled_from)


def print_peaks(peaks: Sequence[Peak], out) -> None:
    """A table of the peaks: the whole run (start-up transient included) and the settled part."""
    settled_from = peaks[0].settled_from
    width = max(len(p.label) + len(p.unit) + 3 for p in peaks)
    head = f"after settling (t >= {settled_from:.4g} s)" if math.isfinite(settled_from) else "after settling (never: no touchdown)"
    print(f"{'largest magnitude':<{width}}  {'whole run':>12}  {head}", file=out)
    for p in peaks:
        settled = f"{p.settled:.4g}" if p.settled is not None else "n/a: not settled before the stop time"
        print(f"{p.label + ' [' + p.unit + ']':<{width}}  {p.whole_run:>12.4g}  {settled}", file=out)


# ---- plots -------------------------------------------------------------------------------------

# Legend text size and the figure's width per panel; the legends sit right of the panels.
LEGEND_FONT_SIZE = 8
FIGURE_WIDTH = 11.0  # inches
# A run of at most this many communication points gets a marker at each: with coarse steps the
# straight segments between them are the plot's interpolation, not the model's motion.
MARKED_POINTS = 120


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def stacked_axes(rows: int, title: str, panel_height: float = 2.3):
    """A figure of `rows` panels sharing the time axis, with `title` on top."""
    plt = pyplot()
    fig, axes = plt.subplots(rows, 1, figsize=(FIGURE_WIDTH, 1.0 + panel_height * rows), sharex=True, layout="constrained")
    fig.suptitle(title, fontsize=11)
    return fig, list(np.atleast_1d(axes))


def finish_axes(axes, time: np.ndarray) -> None:
    """Readable ticks (at most ~8 round values per axis), a grid, the legend outside on the right,
    the time axis labelled on the last panel with ticks on every panel; markers at the samples of
    a coarse run."""
    from matplotlib.ticker import AutoMinorLocator, MaxNLocator

    for ax in axes:
        if len(time) <= MARKED_POINTS:
            for line in ax.get_lines():
                if len(line.get_xdata()) == len(time):
                    line.set_marker(".")
                    line.set_markersize(6 if line.get_linewidth() > 2 else 4)
        if ax.get_yscale() == "linear":
            ax.yaxis.set_major_locator(MaxNLocator(nbins=6, steps=[1, 2, 2.5, 5, 10]))
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=True)
        ax.xaxis.set_major_locator(MaxNLocator(nbins=10, steps=[1, 2, 2.5, 5, 10]))
        ax.xaxis.set_minor_locator(AutoMinorLocator())
        ax.tick_params(labelbottom=True)
        ax.grid(True, which="major", lw=0.5, alpha=0.7)
        ax.grid(True, which="minor", axis="x", lw=0.3, alpha=0.4)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=LEGEND_FONT_SIZE, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    axes[-1].set_xlim(float(time[0]), float(time[-1]))
    axes[-1].set_xlabel("time [s]")


def save_figure(fig, path: str | os.PathLike) -> Path:
    """Save as SVG, PDF or PNG by the file's suffix (PNG for any other suffix), then close."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    suffix = path.suffix.lower().lstrip(".")
    fmt = suffix if suffix in ("svg", "pdf", "png") else "png"
    fig.savefig(path, format=fmt, dpi=110)
    pyplot().close(fig)
    return path


def shade_transient(axes, settled_from: float, time: np.ndarray) -> None:
    """Grey the start-up transient (t < settled_from) on every panel, labelled once."""
    if settled_from <= time[0]:
        return
    end = min(settled_from, float(time[-1]))
    for i, ax in enumerate(axes):
        label = f"settling (t < {settled_from:.4g} s)" if i == 0 else None
        ax.axvspan(float(time[0]), end, color="0.85", alpha=0.5, lw=0, label=label)
