#!/usr/bin/env python3
"""Landing study: thousands of deck landings of FlexGearLanding.fmu on DeckMotion.fmu, on Dask.

    .venv/bin/python examples/landing_study.py --landings 1000 --seed 1 --workers 2 --chunk 20 \\
        --out target/study [--scheduler tcp://HOST:8786] [--max-slide 0.1]

Issue 10. A seeded scrambled Sobol design (`scipy.stats.qmc.Sobol`) draws N landings over the
sea state (4-6), the sea record (DeckMotion `seed`), the deck window (DeckMotion `timeOffset`
in a 30-minute record), the sink rate (0.2-1.0 m/s), the lateral velocity (±0.3 m/s) and the
initial roll (±5°). Each landing is flown twice from the same sample, with the belt controller
on (`controller.enabled = true`, the active gear) and off (the passive gear), 5 s each with
fixed communication steps (`--step`, 10 ms by default) through fmpy's low-level `FMU2Slave`.

The master, per landing (docs/STUDY.md has the reasons):

- DeckMotion has no inputs, so it is stepped once per landing over the 5 s window, at its own
  communication step (`--deck-step`, 10 ms by default), recording its outputs and their exact
  time derivatives (`fmi2GetRealOutputDerivatives`). Between those points the master
  interpolates each deck signal with the cubic Hermite polynomial of its values and exact
  derivatives (measured against DeckMotion sampled every 1 ms: the deck pose within 1e-7 and
  its time derivatives within 1e-5 of their ranges in sea states 4-6). The landing model
  receives that cubic itself: at every deck point the deck pose, rates and roll acceleration
  (`fmi2SetReal`) and the cubic's derivatives of orders 1 to 3 (`fmi2SetRealInputDerivatives`),
  with the signs of docs/DECK.md §1 and docs/LANDING.md §2: deck.x = sway, deck.y = -heave,
  deck.roll = -roll. Its inputs are then continuous in value and rate, and between deck
  points its integrator takes the steps its error control wants, running past communication
  points (first-order ramps at every 1 ms step jumped at each point and cost 2.1 times the
  CPU time, docs/STUDY.md).
- The communication step only sets where `control.error` is read for `settled_roll_error`
  (the FMU holds the `landing.*` metrics over every internal step). Measured on 40 landings:
  10 ms against 1 ms changes no success or tip-over, `settled_roll_error` by at most 2.2 %
  (sampling its maximum) and every held metric by at most 0.3 %, for 1.27 times the speed.
- The active and passive runs share that deck record. The gear's landing metrics
  (`landing.*`, held over the run by the FMU) are read once, at the end.
- The hot loop calls the FMU's C functions directly (ctypes, argument types set once, value
  arrays prepared once per worker): one fmi2DoStep per step (and one fmi2GetReal from the
  settling time on), two setting calls per deck point, and no Python arithmetic.

Dask: tasks are chunks of landings (`--chunk`). The FMUs travel from the client to every
worker as bytes inside a worker plugin (no shared file system), are unpacked and loaded once
per worker process, and each worker thread keeps one instance of each FMU, reset with
`fmi2Reset` between landings (a fresh instance after an fmi2Error). Every finished chunk is
written atomically to `DIR/chunks/chunk-XXXXX.parquet`; a restarted study with the same
settings skips those. The results do not depend on the number of workers or the chunk size:
everything of a landing comes from its sample index.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import dataclasses
import hashlib
import io
import json
import math
import os
import shutil
import sys
import tempfile
import threading
import time
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))

import coupling  # noqa: E402
from coupling import REPO_ROOT, default_fmu_dir  # noqa: E402

# ---- the design (issue 10) ----------------------------------------------------------------
SEA_STATES = (4, 5, 6)
# Sea records per sea state: DeckMotion seeds 1..SEA_SEEDS. Each seed is a different 30-minute
# realisation of the same spectrum; ten of them spread the study over more than one sea
# without making every landing its own record.
SEA_SEEDS = 10
# The deck window is picked with DeckMotion's timeOffset inside a 30-minute record.
RECORD_LENGTH = 1800.0  # s
SINK_RATE = (0.2, 1.0)  # m/s
LATERAL_VELOCITY = (-0.3, 0.3)  # m/s
INITIAL_ROLL = (math.radians(-5.0), math.radians(5.0))  # rad
DESIGN_COLUMNS = ("landing", "sea_state", "sea_seed", "time_offset", "sink_rate", "lateral_velocity", "initial_roll")
# Bumped whenever the mapping from the Sobol points to a design changes (a resumed directory
# written by another mapping is refused).
DESIGN_VERSION = 1

# ---- the runs -------------------------------------------------------------------------------
STOP_TIME = 5.0  # s, each landing (issue 10)
DECK_STEP = 1e-2  # s, default communication step of DeckMotion (interpolated in between)
STEP = DECK_STEP  # s, the gear's communication step (where control.error is sampled)
# The deck reaches the gear as the cubic Hermite interpolant of each deck interval, handed over
# exactly as its derivatives of orders 1 to 3 (FlexGearLanding takes up to the third).
CUBIC_ORDERS = 3
# The communication step of the worst landing's recorded re-run [s] (a whole fraction of the
# deck step).
RECORD_STEP = 1e-3
DEFAULT_LANDINGS = 1000
DEFAULT_SEED = 1
DEFAULT_CHUNK = 20
DEFAULT_MAX_SLIDE = 0.1  # m
DEFAULT_OUT = REPO_ROOT / "target" / "study"
# Dask's retries of a chunk whose task raised (a killed worker is rescheduled by the scheduler
# on its own, up to distributed.scheduler.allowed-failures times).
TASK_RETRIES = 3
# Stress ratio at or above which a leg yields (LANDING.md §6: stress / (yield / safety factor)).
STRESS_LIMIT = 1.0

GEAR_MODEL = "FlexGearLanding"
DECK_MODEL = "DeckMotion"

# DeckMotion output -> FlexGearLanding input and the sign between them (DECK.md §1, LANDING.md §2).
DECK_TO_GEAR = coupling.LANDING_DECK_TO_GEAR
# The landing metrics of LANDING.md §6 (Real), in the order of the result columns.
METRICS = (
    ("landing.touchdownTime", "touchdown_time"),
    ("landing.maxStressRatio", "max_stress_ratio"),
    ("landing.maxNormalForce", "max_normal_force"),
    ("landing.maxSlide", "max_slide"),
    ("landing.maxRollError", "max_roll_error"),
)
TIPPED_OVER = "landing.tippedOver"
# landing.maxRollError counts from the first touchdown, when the roll is still the initial
# roll (up to 5 degrees) for either gear. What levelling buys shows once the gear has settled
# on the deck: `settled_roll_error` is the largest |control.error| = |theta - theta_d| after
# SETTLE_TIME (the landing model's own rolling-deck test measures from 2 s on too).
ROLL_ERROR = "control.error"
SETTLE_TIME = 2.0  # s
RESULT_COLUMNS = (
    "landing",
    "active",
    *DESIGN_COLUMNS[1:],
    "status",
    "message",
    *(column for _, column in METRICS),
    "settled_roll_error",
    "tipped_over",
    "success",
)
# What the worst landing's re-run records (those the FMU has), besides the deck roll.
RECORDED = (
    "fuselage.roll",
    "fuselage.rollRelativeToDeck",
    "control.error",
    "control.torque",
    "legR.stressRatio",
    "legL.stressRatio",
    "footR.normalForce",
    "footL.normalForce",
    "fuselage.deckClearance",
    "landing.maxSlide",
)

STATUS_NAMES = {0: "ok", 1: "warning", 2: "discard", 3: "error", 4: "fatal", 5: "pending"}
FMI2_DISCARD = 2
FMI2_ERROR = 3
FMI2_FATAL = 4
# The FMU's last log messages kept with a failed run.
MESSAGES_KEPT = 3


# ---- settings and design ---------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Settings:
    """Everything the result table depends on (the number of workers and the cluster do not)."""

    landings: int = DEFAULT_LANDINGS
    seed: int = DEFAULT_SEED
    chunk: int = DEFAULT_CHUNK
    stop_time: float = STOP_TIME
    step: float = STEP
    deck_step: float = DECK_STEP

    def validate(self) -> None:
        if self.landings < 1:
            raise ValueError(f"landings must be >= 1, got {self.landings}")
        if self.seed < 0:
            raise ValueError(f"seed must be >= 0, got {self.seed}")
        if self.chunk < 1:
            raise ValueError(f"chunk must be >= 1, got {self.chunk}")
        if not (self.step > 0 and self.stop_time > 0 and self.deck_step > 0):
            raise ValueError("stop time, step and deck step must be > 0")
        for name, value in (("stop time", self.stop_time), ("deck step", self.deck_step)):
            ratio = value / self.step
            if abs(ratio - round(ratio)) > 1e-9 * ratio:
                raise ValueError(f"{name} must be a whole number of steps of {self.step} s, got {value}")
        ratio = self.stop_time / self.deck_step
        if abs(ratio - round(ratio)) > 1e-9 * ratio:
            raise ValueError(f"stop time must be a whole number of deck steps of {self.deck_step} s")

    @property
    def steps(self) -> int:
        return int(round(self.stop_time / self.step))

    @property
    def deck_steps(self) -> int:
        return int(round(self.stop_time / self.deck_step))

    @property
    def chunks(self) -> int:
        return -(-self.landings // self.chunk)

    def chunk_range(self, index: int) -> range:
        return range(index * self.chunk, min((index + 1) * self.chunk, self.landings))


def design(landings: int, seed: int) -> pd.DataFrame:
    """The landings' samples: the first `landings` points of a scrambled Sobol sequence.

    Row i depends only on `seed` and i (the sequence is drawn as the first 2^m points, m the
    smallest with 2^m >= landings, of the same seeded sequence), so a longer study extends a
    shorter one.
    """
    from scipy.stats import qmc

    if landings < 1:
        raise ValueError(f"landings must be >= 1, got {landings}")
    sampler = qmc.Sobol(d=6, scramble=True, seed=np.random.default_rng(seed))
    u = sampler.random_base2(max(0, math.ceil(math.log2(landings))))[:landings]

    def scale(column: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
        return bounds[0] + (bounds[1] - bounds[0]) * column

    def level(column: np.ndarray, count: int) -> np.ndarray:
        return np.minimum((column * count).astype(np.int64), count - 1)

    return pd.DataFrame(
        {
            "landing": np.arange(landings, dtype=np.int64),
            "sea_state": np.asarray(SEA_STATES, dtype=np.int64)[level(u[:, 0], len(SEA_STATES))],
            "sea_seed": 1 + level(u[:, 1], SEA_SEEDS),
            "time_offset": scale(u[:, 2], (0.0, RECORD_LENGTH - STOP_TIME)),
            "sink_rate": scale(u[:, 3], SINK_RATE),
            "lateral_velocity": scale(u[:, 4], LATERAL_VELOCITY),
            "initial_roll": scale(u[:, 5], INITIAL_ROLL),
        }
    )


# ---- the master on a worker -----------------------------------------------------------------


# A failed call raises coupling.FmuCallFailed with the FMU's last MESSAGES_KEPT messages from
# coupling.FmuLog: fmpy keeps one Python logger per process, so every instance of a worker
# process logs into that one shared log and its messages are told apart by instance name.


class _Instance:
    """One FMU instance through fmpy, with name-based value references and raw C calls."""

    def __init__(self, unzipdir: str, name: str) -> None:
        from fmpy import read_model_description

        self.unzipdir = unzipdir
        self.name = name
        self.description = read_model_description(unzipdir)
        self.model = self.description.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.slave = None
        self.log = coupling.FmuLog.shared()
        self.mark = len(self.log)
        self.fresh()

    def vr(self, names: Sequence[str]) -> list[int]:
        try:
            return [self.variables[n].valueReference for n in names]
        except KeyError as e:
            raise KeyError(f"{e.args[0]!r} is not a variable of {self.model}") from None

    def fresh(self) -> None:
        """A new instance (after an error, or the first)."""
        from fmpy.fmi2 import FMU2Slave

        if self.slave is not None:
            with contextlib.suppress(Exception):
                self.slave.freeInstance()
        self.log.register()
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.model,
            instanceName=self.name,
        )
        self.slave.instantiate(callbacks=self.log.callbacks)
        self.component = self.slave.component
        # The hot functions, called directly with their C types (fmpy's wrappers build ctypes
        # arrays and check the status in Python on every call).
        dll = ctypes.CDLL(self.slave.dll._name)
        real_p = ctypes.POINTER(ctypes.c_double)
        vr_p = ctypes.POINTER(ctypes.c_uint)
        int_p = ctypes.POINTER(ctypes.c_int)
        self.c_set_real = self._bind(dll, "fmi2SetReal", [ctypes.c_void_p, vr_p, ctypes.c_size_t, real_p])
        self.c_get_real = self._bind(dll, "fmi2GetReal", [ctypes.c_void_p, vr_p, ctypes.c_size_t, real_p])
        self.c_set_derivatives = self._bind(
            dll, "fmi2SetRealInputDerivatives", [ctypes.c_void_p, vr_p, ctypes.c_size_t, int_p, real_p]
        )
        self.c_get_derivatives = self._bind(
            dll, "fmi2GetRealOutputDerivatives", [ctypes.c_void_p, vr_p, ctypes.c_size_t, int_p, real_p]
        )
        self.c_do_step = self._bind(dll, "fmi2DoStep", [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int])

    @staticmethod
    def _bind(dll, name: str, argtypes: list) -> Callable[..., int]:
        function = getattr(dll, name)
        function.argtypes = argtypes
        function.restype = ctypes.c_int
        return function

    def call(self, function: str, *args, time: float | None = None):
        """An fmpy call; fmi2Discard or worse raises coupling.FmuCallFailed with the FMU's messages."""
        from fmpy.fmi1 import FMICallException

        try:
            return getattr(self.slave, function)(*args)
        except FMICallException as e:
            raise coupling.FmuCallFailed(self.model, e.function if hasattr(e, "function") else function, e.status, time,
                                self.messages()) from None

    def check(self, function: str, status: int, time: float | None = None) -> None:
        if status >= FMI2_DISCARD:
            raise coupling.FmuCallFailed(self.model, function, status, time, self.messages())

    def messages(self) -> list[str]:
        """This instance's last MESSAGES_KEPT messages since its run started."""
        return self.log.since(self.mark, self.name)[-MESSAGES_KEPT:]

    def start(self, stop_time: float) -> None:
        """fmi2Reset (a fresh instance if that fails), fmi2SetupExperiment, init mode."""
        self.mark = len(self.log)
        try:
            self.call("reset")
        except coupling.FmuCallFailed:
            self.fresh()
        self.call("setupExperiment", None, 0.0, stop_time)
        self.call("enterInitializationMode")

    def set_start_values(self, values: dict[str, float | int | bool]) -> None:
        """Set Real, Integer and Boolean variables by name (their type from the description)."""
        for name, value in values.items():
            variable = self.variables.get(name)
            if variable is None:
                raise KeyError(f"{name!r} is not a variable of {self.model}")
            kind = variable.type
            if kind == "Real":
                self.call("setReal", [variable.valueReference], [float(value)])
            elif kind in ("Integer", "Enumeration"):
                self.call("setInteger", [variable.valueReference], [int(value)])
            elif kind == "Boolean":
                self.call("setBoolean", [variable.valueReference], [bool(value)])
            else:
                raise TypeError(f"{self.model}.{name} is a {kind}")

    def recover(self, status: int) -> None:
        """After a failed run: a fresh instance unless fmi2Reset may bring this one back."""
        if status >= FMI2_ERROR:
            self.fresh()


def _real_array(n: int):
    return (ctypes.c_double * n)()


class Master:
    """One worker thread's pair of FMU instances and the buffers of one landing.

    Everything a landing computes comes from its sample and the settings: the instances are
    reset (or made anew) before each run and every buffer is overwritten.
    """

    def __init__(self, gear_dir: str | None, deck_dir: str, settings: Settings, instance_tag: str = "") -> None:
        """`gear_dir` None gives the deck half alone (`record_deck`), for checking the deck coupling."""
        self.settings = settings
        self.deck = _Instance(deck_dir, f"deck{instance_tag}")
        n_in = len(DECK_TO_GEAR)
        self.n_in = n_in
        self.deck_out = (ctypes.c_uint * n_in)(*self.deck.vr([d for d, _, _ in DECK_TO_GEAR]))
        # The deck signals reach the gear as cubics: orders 1, 2, 3 of every input in one call.
        self.order = (ctypes.c_int * (CUBIC_ORDERS * n_in))(*[k for k in range(1, CUBIC_ORDERS + 1) for _ in range(n_in)])
        self.signs = np.array([s for _, _, s in DECK_TO_GEAR])
        self.gear = None
        if gear_dir is not None:
            self.gear = _Instance(gear_dir, f"gear{instance_tag}")
            inputs = self.gear.vr([g for _, g, _ in DECK_TO_GEAR])
            self.gear_in = (ctypes.c_uint * n_in)(*inputs)
            self.gear_in_cubic = (ctypes.c_uint * (CUBIC_ORDERS * n_in))(*(inputs * CUBIC_ORDERS))
            self.metric_vrs = self.gear.vr([m for m, _ in METRICS])
            self.tipped_vr = self.gear.vr([TIPPED_OVER])
            self.gear.vr(["controller.enabled", "init.sinkRate", "init.lateralVelocity", "init.roll"])
            self.error_vr = (ctypes.c_uint * 1)(*self.gear.vr([ROLL_ERROR]))

        steps, deck_steps = settings.steps, settings.deck_steps
        # Communication points t_k = k h (no accumulated rounding) and the steps between them.
        self.times = [settings.step * k for k in range(steps + 1)]
        self.step_sizes = [self.times[k + 1] - self.times[k] for k in range(steps)]
        self.deck_times = [settings.deck_step * j for j in range(deck_steps + 1)]
        self.deck_step_sizes = [self.deck_times[j + 1] - self.deck_times[j] for j in range(deck_steps)]
        # DeckMotion's record: outputs and their derivatives at the deck points.
        self.deck_values = np.zeros((deck_steps + 1, n_in))
        self.deck_rates = np.zeros((deck_steps + 1, n_in))
        real_p = ctypes.POINTER(ctypes.c_double)
        self.deck_value_rows = [row.ctypes.data_as(real_p) for row in self.deck_values]
        self.deck_rate_rows = [row.ctypes.data_as(real_p) for row in self.deck_rates]
        # The gear's inputs and their rates at every communication point, with the signs (the
        # interpolated deck, for checks and plots).
        self.gear_values = np.zeros((steps + 1, n_in))
        self.gear_rates = np.zeros((steps + 1, n_in))
        self._hermite_weights()
        # What the gear receives, at the deck points only: the values and orders 1-3 of each
        # interval's cubic (the last deck point starts no interval: its row repeats the one before).
        self.every = int(round(settings.deck_step / settings.step))
        self.knot_values = np.zeros((deck_steps, n_in))
        self.knot_derivatives = np.zeros((deck_steps, CUBIC_ORDERS * n_in))
        self.knot_value_rows = [row.ctypes.data_as(real_p) for row in self.knot_values]
        self.knot_derivative_rows = [row.ctypes.data_as(real_p) for row in self.knot_derivatives]
        # control.error after every step from the settling time on (settled_roll_error).
        self.settle_index = min(steps, int(round(SETTLE_TIME / settings.step)))
        self.errors = np.zeros(steps + 1)
        self.error_rows = [self.errors[k:].ctypes.data_as(real_p) for k in range(steps + 1)]
        self.timing = dict.fromkeys(("deck", "gear_setup", "gear_steps", "gear_metrics"), 0.0)
        self.profile = False
        self.step_time = self.set_time = 0.0
        self.clock_reads = 0

    def _hermite_weights(self) -> None:
        """Cubic Hermite basis of every gear point in its deck interval (fixed grids)."""
        t = np.asarray(self.times)
        big_h = self.settings.deck_step
        j = np.minimum((t / big_h + 1e-9).astype(np.int64), self.settings.deck_steps - 1)
        s = (t - j * big_h) / big_h
        s = np.clip(s, 0.0, 1.0)
        self.h_index = j
        s2, s3 = s * s, s * s * s
        self.h_value = np.stack([2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * big_h, -2 * s3 + 3 * s2, (s3 - s2) * big_h])
        self.h_rate = np.stack([(6 * s2 - 6 * s) / big_h, 3 * s2 - 4 * s + 1, (-6 * s2 + 6 * s) / big_h, 3 * s2 - 2 * s])

    # -- the deck ---------------------------------------------------------------------------------

    def record_deck(self, sea_state: int, sea_seed: int, time_offset: float) -> None:
        """Step DeckMotion over the window and fill the gear's inputs (raises coupling.FmuCallFailed)."""
        started = time.thread_time()
        deck = self.deck
        deck.start(self.settings.stop_time)
        deck.set_start_values({"seaState": int(sea_state), "seed": int(sea_seed), "timeOffset": float(time_offset)})
        deck.call("exitInitializationMode")
        c, n, vrs, order = deck.component, self.n_in, self.deck_out, self.order
        get, get_rates, do_step = deck.c_get_real, deck.c_get_derivatives, deck.c_do_step
        values, rates = self.deck_value_rows, self.deck_rate_rows
        deck.check("fmi2GetReal", get(c, vrs, n, values[0]), 0.0)
        deck.check("fmi2GetRealOutputDerivatives", get_rates(c, vrs, n, order, rates[0]), 0.0)
        times, sizes = self.deck_times, self.deck_step_sizes
        for j in range(len(sizes)):
            status = do_step(c, times[j], sizes[j], 1)
            if status:
                deck.check("fmi2DoStep", status, times[j])
            status = get(c, vrs, n, values[j + 1]) | get_rates(c, vrs, n, order, rates[j + 1])
            if status:
                deck.check("fmi2GetReal/fmi2GetRealOutputDerivatives", max(status, FMI2_DISCARD), times[j + 1])
        deck.call("terminate")
        # Hermite interpolation onto the gear's points, then the signs of DECK.md §1.
        y0, y1 = self.deck_values[self.h_index], self.deck_values[self.h_index + 1]
        d0, d1 = self.deck_rates[self.h_index], self.deck_rates[self.h_index + 1]
        w, r = self.h_value, self.h_rate
        self.gear_values[:] = (w[0][:, None] * y0 + w[1][:, None] * d0 + w[2][:, None] * y1 + w[3][:, None] * d1) * self.signs
        self.gear_rates[:] = (r[0][:, None] * y0 + r[1][:, None] * d0 + r[2][:, None] * y1 + r[3][:, None] * d1) * self.signs
        # The same cubic of each interval as a Taylor polynomial about its start t_j:
        # p(τ) = y₀ + d₀ τ + c₂ τ² + c₃ τ³ with c₂ = (3 Δ/H - 2 d₀ - d₁)/H, c₃ = (d₀ + d₁ - 2 Δ/H)/H²,
        # Δ = y₁ - y₀; the gear gets p', p'' = 2 c₂, p''' = 6 c₃ (fmi2SetRealInputDerivatives).
        big_h = self.settings.deck_step
        y0, y1 = self.deck_values[:-1], self.deck_values[1:]
        d0, d1 = self.deck_rates[:-1], self.deck_rates[1:]
        secant = (y1 - y0) / big_h
        c2 = (3 * secant - 2 * d0 - d1) / big_h
        c3 = (d0 + d1 - 2 * secant) / big_h**2
        self.knot_values[:] = y0 * self.signs
        self.knot_derivatives[:] = np.concatenate([d0, 2 * c2, 6 * c3], axis=1) * np.tile(self.signs, CUBIC_ORDERS)
        self.timing["deck"] += time.thread_time() - started

    # -- the gear ---------------------------------------------------------------------------------

    def start_gear(self, active: bool, sample: dict, extra: dict | None = None) -> None:
        gear = self.gear
        gear.start(self.settings.stop_time)
        values = {
            "controller.enabled": bool(active),
            "init.sinkRate": float(sample["sink_rate"]),
            "init.lateralVelocity": float(sample["lateral_velocity"]),
            "init.roll": float(sample["initial_roll"]),
        }
        values.update(extra or {})
        gear.set_start_values(values)
        self._set_deck(0, 0.0)
        gear.call("exitInitializationMode")

    def _set_deck(self, j: int, t: float) -> None:
        """The deck's cubic from deck point `j` (at time `t`) into the gear."""
        gear = self.gear
        c, n = gear.component, self.n_in
        if gear.c_set_real(c, self.gear_in, n, self.knot_value_rows[j]) or gear.c_set_derivatives(
            c, self.gear_in_cubic, CUBIC_ORDERS * n, self.order, self.knot_derivative_rows[j]
        ):
            gear.check("fmi2SetReal/fmi2SetRealInputDerivatives", FMI2_ERROR, t)

    def step_gear(self, first: int, last: int) -> None:
        """Communication steps first..last-1 (inputs at t_k, then fmi2DoStep to t_k+1); from
        the settling time on, `control.error` is read after every step."""
        settle = self.settle_index
        if first < settle:
            self._steps(first, min(last, settle), read=False)
        if last > settle:
            self._steps(max(first, settle), last, read=True)

    def _steps(self, first: int, last: int, read: bool) -> None:
        if self.profile:
            self._profiled_steps(first, last, read)
            return
        gear = self.gear
        c, do_step, get_real, set_deck = gear.component, gear.c_do_step, gear.c_get_real, self._set_deck
        times, sizes, every = self.times, self.step_sizes, self.every
        error_vr, errors = self.error_vr, self.error_rows
        for k in range(first, last):
            # Step 0's inputs were set in initialization mode; the deck's next cubic starts at
            # every deck point.
            if k and not k % every:
                set_deck(k // every, times[k])
            status = do_step(c, times[k], sizes[k], 1)
            if status:
                gear.check("fmi2DoStep", status, times[k])
            if read and get_real(c, error_vr, 1, errors[k + 1]):
                gear.check("fmi2GetReal", FMI2_ERROR, times[k + 1])

    def _profiled_steps(self, first: int, last: int, read: bool) -> None:
        """The same loop with the CPU time inside the FMU's functions measured (--profile)."""
        gear = self.gear
        c, do_step, get_real, set_deck = gear.component, gear.c_do_step, gear.c_get_real, self._set_deck
        times, sizes, every = self.times, self.step_sizes, self.every
        error_vr, errors = self.error_vr, self.error_rows
        clock = time.thread_time
        for k in range(first, last):
            t0 = clock()
            if k and not k % every:
                set_deck(k // every, times[k])
            t1 = clock()
            status = do_step(c, times[k], sizes[k], 1)
            t2 = clock()
            if status:
                gear.check("fmi2DoStep", status, times[k])
            if read and get_real(c, error_vr, 1, errors[k + 1]):
                gear.check("fmi2GetReal", FMI2_ERROR, times[k + 1])
            self.set_time += t1 - t0
            self.step_time += t2 - t1
            self.clock_reads += 3

    def metrics(self) -> dict:
        values = self.gear.call("getReal", self.metric_vrs)
        row = {column: float(v) for (_, column), v in zip(METRICS, values)}
        row["settled_roll_error"] = float(np.max(np.abs(self.errors[self.settle_index:])))
        row["tipped_over"] = bool(self.gear.call("getBoolean", self.tipped_vr)[0])
        return row

    def fly(self, active: bool, sample: dict, extra: dict | None = None) -> dict:
        """One run on the recorded deck: the metrics, or the failure's status and message."""
        clock = time.thread_time
        t0 = clock()
        try:
            self.start_gear(active, sample, extra)
            t1 = clock()
            self.step_gear(0, self.settings.steps)
            t2 = clock()
            row = self.metrics()
            self.gear.call("terminate")
            self.timing["gear_setup"] += t1 - t0
            self.timing["gear_steps"] += t2 - t1
            self.timing["gear_metrics"] += clock() - t2
            return {"status": "ok", "message": "", **row}
        except coupling.FmuCallFailed as e:
            self.gear.recover(e.status)
            return failed_run(STATUS_NAMES.get(e.status, str(e.status)), str(e))

    def land(self, sample: dict, extra: dict | None = None) -> list[dict]:
        """Both runs of one landing (active first), as result rows."""
        base = {column: sample[column] for column in DESIGN_COLUMNS}
        try:
            self.record_deck(sample["sea_state"], sample["sea_seed"], sample["time_offset"])
        except coupling.FmuCallFailed as e:
            self.deck.recover(e.status)
            outcome = failed_run(STATUS_NAMES.get(e.status, str(e.status)), str(e))
            return [{**base, "active": active, **outcome} for active in (True, False)]
        return [{**base, "active": active, **self.fly(active, sample, extra)} for active in (True, False)]

    def close(self) -> None:
        for instance in (self.gear, self.deck):
            if instance is None:
                continue
            with contextlib.suppress(Exception):
                instance.slave.freeInstance()


def failed_run(status: str, message: str) -> dict:
    row = {column: math.nan for _, column in METRICS}
    row["settled_roll_error"] = math.nan
    return {"status": status, "message": message, **row, "tipped_over": False}


# ---- the worker side of Dask --------------------------------------------------------------------


def _worker_plugin_base():
    from distributed.diagnostics.plugin import WorkerPlugin

    return WorkerPlugin


class FmuPlugin(_worker_plugin_base()):
    """Carries the FMUs' bytes to each worker; unpacks them once per worker process.

    Registered with `Client.register_plugin`, so workers that join (or restart after a crash)
    get it too. Each worker thread then keeps one `Master` (one instance of each FMU).
    """

    name = "landing-study-fmus"

    def __init__(self, fmus: dict[str, bytes], settings: Settings) -> None:
        self.fmus = fmus
        self.settings = settings
        self.digest = fmu_digest(fmus)
        self.name = f"landing-study-fmus-{self.digest[:16]}"

    def setup(self, worker=None) -> None:
        self.workdir = tempfile.mkdtemp(prefix="landing-study-")
        self.dirs = {}
        for model, data in self.fmus.items():
            target = os.path.join(self.workdir, model)
            with zipfile.ZipFile(io.BytesIO(data)) as archive:
                archive.extractall(target)
            self.dirs[model] = target
        self.local = threading.local()

    def teardown(self, worker=None) -> None:
        shutil.rmtree(getattr(self, "workdir", ""), ignore_errors=True)

    def master(self, settings: Settings) -> Master:
        master = getattr(self.local, "master", None)
        if master is None or dataclasses.astuple(master.settings) != dataclasses.astuple(settings):
            if master is not None:
                master.close()
            tag = f"-{os.getpid()}-{threading.get_ident()}"
            master = Master(self.dirs[GEAR_MODEL], self.dirs[DECK_MODEL], settings, tag)
            self.local.master = master
        return master


def fmu_digest(fmus: dict[str, bytes]) -> str:
    h = hashlib.sha256()
    for model in sorted(fmus):
        h.update(model.encode())
        h.update(hashlib.sha256(fmus[model]).digest())
    return h.hexdigest()


def run_chunk(
    index: int,
    samples: list[dict],
    settings: Settings,
    plugin_name: str,
    extras: dict[int, dict] | None = None,
    profile: bool = False,
) -> tuple[int, pd.DataFrame, dict]:
    """A Dask task: the landings of one chunk, both runs each. Returns (index, rows, timing)."""
    from distributed import get_worker

    plugin = get_worker().plugins[plugin_name]
    return _run_samples(plugin.master(settings), index, samples, extras, profile)


def _run_samples(master: Master, index: int, samples: list[dict], extras, profile: bool):
    wall, cpu = time.perf_counter(), time.thread_time()
    for key in master.timing:
        master.timing[key] = 0.0
    master.profile, master.step_time, master.set_time, master.clock_reads = profile, 0.0, 0.0, 0
    rows = []
    for sample in samples:
        extra = dict((extras or {}).get(int(sample["landing"]), {}))
        # Design columns in `extras` replace the sample's; the rest are gear start values.
        sample = {**sample, **{k: extra.pop(k) for k in DESIGN_COLUMNS[1:] if k in extra}}
        rows += master.land(sample, extra)
    timing = dict(master.timing)
    timing["gear_do_step"] = master.step_time
    timing["gear_set_inputs"] = master.set_time
    timing["clock_cost"] = master.clock_reads * _clock_read_cost() if profile else 0.0
    timing["task_wall"] = time.perf_counter() - wall
    timing["task_cpu"] = time.thread_time() - cpu
    timing["pid"] = os.getpid()
    return index, result_frame(rows), timing


_CLOCK_COST: list[float] = []


def _clock_read_cost() -> float:
    """CPU seconds of one time.thread_time() call (what --profile's own clock reads cost)."""
    if not _CLOCK_COST:
        reads = 20000
        start = time.thread_time()
        for _ in range(reads):
            time.thread_time()
        _CLOCK_COST.append((time.thread_time() - start) / reads)
    return _CLOCK_COST[0]


def result_frame(rows: list[dict]) -> pd.DataFrame:
    frame = pd.DataFrame(rows, columns=[c for c in RESULT_COLUMNS if c != "success"])
    return frame.astype(
        {
            "landing": "int64",
            "active": "bool",
            "sea_state": "int64",
            "sea_seed": "int64",
            "status": "string",
            "message": "string",
            "tipped_over": "bool",
            **{column: "float64" for column in ("time_offset", "sink_rate", "lateral_velocity", "initial_roll")},
            **{column: "float64" for _, column in METRICS},
            "settled_roll_error": "float64",
        }
    )


# ---- the client side ----------------------------------------------------------------------------


def success(frame: pd.DataFrame, max_slide: float) -> pd.Series:
    """A safe landing: the run ended normally, the gear touched down, did not tip over, no leg
    reached the stress limit and the gear slid less than `max_slide` along the deck."""
    return (
        (frame["status"] == "ok")
        & (frame["touchdown_time"] >= 0)
        & ~frame["tipped_over"]
        & (frame["max_stress_ratio"] < STRESS_LIMIT)
        & (frame["max_slide"] < max_slide)
    ).astype(bool)


def manifest(settings: Settings, digest: str) -> dict:
    return {
        "study": "FlexGear landing study (issue 10)",
        "design_version": DESIGN_VERSION,
        **dataclasses.asdict(settings),
        "sea_states": list(SEA_STATES),
        "sea_seeds": SEA_SEEDS,
        "record_length": RECORD_LENGTH,
        "sink_rate": list(SINK_RATE),
        "lateral_velocity": list(LATERAL_VELOCITY),
        "initial_roll": list(INITIAL_ROLL),
        "fmus": digest,
    }


class StudyError(Exception):
    """A study that cannot start (e.g. a directory written with other settings)."""


def prepare_directory(out: Path, wanted: dict) -> None:
    """Create `out` with its manifest, or check that the study there has the same settings."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "chunks").mkdir(exist_ok=True)
    path = out / "study.json"
    if path.exists():
        try:
            found = json.loads(path.read_text())
        except (OSError, ValueError) as e:
            raise StudyError(f"{path} is not a study manifest ({e}); use another --out or remove it") from None
        differences = [
            f"{key}: {found.get(key)!r} there, {wanted.get(key)!r} now"
            for key in [*wanted, *(k for k in found if k not in wanted)]
            if found.get(key) != wanted.get(key)
        ]
        if differences:
            raise StudyError(
                f"{out} holds a study with different settings ({'; '.join(differences)}); "
                "resume it with its own settings, or use another --out"
            )
    else:
        write_atomically(path, (json.dumps(wanted, indent=2) + "\n").encode())


def write_atomically(path: Path, data: bytes) -> None:
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    temporary.write_bytes(data)
    os.replace(temporary, path)


def chunk_path(out: Path, index: int) -> Path:
    return out / "chunks" / f"chunk-{index:05d}.parquet"


def write_chunk(out: Path, index: int, frame: pd.DataFrame) -> None:
    buffer = io.BytesIO()
    frame.to_parquet(buffer, index=False)
    write_atomically(chunk_path(out, index), buffer.getvalue())


def finished_chunks(out: Path, settings: Settings) -> set[int]:
    """The chunks already written with every row they should have."""
    done = set()
    for index in range(settings.chunks):
        path = chunk_path(out, index)
        if not path.exists():
            continue
        try:
            frame = pd.read_parquet(path, columns=["landing", "active"])
        except Exception:  # a damaged file is redone
            continue
        expected = sorted(2 * list(settings.chunk_range(index)))
        if sorted(frame["landing"].tolist()) == expected:
            done.add(index)
    return done


@dataclasses.dataclass
class StudyResult:
    table: pd.DataFrame
    wall_time: float
    timings: list[dict]
    skipped_landings: int
    workers: int


def read_fmus(fmu_dir: Path | None = None) -> dict[str, bytes]:
    directory = Path(fmu_dir) if fmu_dir else default_fmu_dir()
    fmus = {}
    for model in (GEAR_MODEL, DECK_MODEL):
        path = directory / f"{model}.fmu"
        if not path.is_file():
            raise FileNotFoundError(
                f"{path} does not exist: build it with `cargo run --release -p build-fmu -- --only {model}`"
            )
        fmus[model] = path.read_bytes()
    return fmus


def run_study(
    settings: Settings,
    out: Path,
    client=None,
    fmus: dict[str, bytes] | None = None,
    max_slide: float = DEFAULT_MAX_SLIDE,
    progress: bool = True,
    extras: dict[int, dict] | None = None,
    on_chunk: Callable[[int], None] | None = None,
    profile: bool = False,
) -> StudyResult:
    """Run (or resume) the study in `out` on the Dask `client` (None: a local cluster with one
    worker per core, for this call); returns the sorted table.

    `extras` maps a landing index to changes of that landing: design columns (e.g.
    `sea_state`) replace the sample's, other names are additional start values of the gear.
    Tests use it to force failures; it is part of the samples (and of the manifest), never of
    the worker.
    """
    settings.validate()
    out = Path(out)
    fmus = fmus if fmus is not None else read_fmus()
    plugin = FmuPlugin(fmus, settings)
    wanted = manifest(settings, plugin.digest)
    if extras:
        wanted["extras"] = {str(k): v for k, v in sorted(extras.items())}
    prepare_directory(out, wanted)
    samples = design(settings.landings, settings.seed)
    done = finished_chunks(out, settings)
    todo = [i for i in range(settings.chunks) if i not in done]
    started = time.perf_counter()
    timings: list[dict] = []
    own_cluster = None
    if todo and client is None:
        own_cluster, client = _local_client(os.cpu_count() or 1)
    try:
        if todo:
            _run_chunks(client, plugin, settings, samples, todo, done, out, extras, profile, progress, on_chunk, timings)
        workers = len(client.scheduler_info()["workers"]) if client is not None else 0
    finally:
        if own_cluster is not None:
            client.close()
            own_cluster.close()
    wall = time.perf_counter() - started
    table = assemble(out, settings, max_slide)
    write_atomically(out / "landings.parquet", _parquet_bytes(table))
    return StudyResult(table=table, wall_time=wall, timings=timings,
                       skipped_landings=sum(len(settings.chunk_range(i)) for i in done), workers=workers)


def _run_chunks(client, plugin, settings, samples, todo, done, out, extras, profile, progress, on_chunk, timings):
    """Submit the chunks still to do; write each as it arrives."""
    from distributed import as_completed

    import cloudpickle

    bar = None
    # The workers need neither the examples' files nor a shared file system: the code of the
    # shared module goes by value, and so does this module's when it is imported (tests, or a
    # user's script; as the main script it goes by value anyway).
    cloudpickle.register_pickle_by_value(coupling)
    if __name__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    client.register_plugin(plugin, name=plugin.name)
    records = samples.to_dict("records")
    futures = [
        client.submit(
            run_chunk,
            index,
            [records[i] for i in settings.chunk_range(index)],
            settings,
            plugin.name,
            extras,
            profile,
            key=f"landing-chunk-{plugin.digest[:8]}-{settings.seed}-{index:05d}-{time.time_ns()}",
            retries=TASK_RETRIES,
            pure=False,
        )
        for index in todo
    ]
    if progress:
        from tqdm import tqdm

        already = sum(len(settings.chunk_range(i)) for i in done)
        bar = tqdm(total=settings.landings, initial=already, unit="landing", dynamic_ncols=True, smoothing=0.1)
    try:
        for future in as_completed(futures):
            index, frame, timing = future.result()
            write_chunk(out, index, frame)
            timings.append(timing)
            future.release()
            if bar is not None:
                bar.update(len(settings.chunk_range(index)))
            if on_chunk is not None:
                on_chunk(index)
    except BaseException:
        # Interrupted (Ctrl-C, a failed chunk): stop the rest; the written chunks stay.
        client.cancel(futures)
        raise
    finally:
        if bar is not None:
            bar.close()


def _parquet_bytes(frame: pd.DataFrame) -> bytes:
    buffer = io.BytesIO()
    frame.to_parquet(buffer, index=False)
    return buffer.getvalue()


def assemble(out: Path, settings: Settings, max_slide: float) -> pd.DataFrame:
    """All chunks, one row per run, sorted by landing then passive before active."""
    frames = [pd.read_parquet(chunk_path(out, i)) for i in range(settings.chunks)]
    table = pd.concat(frames, ignore_index=True).sort_values(["landing", "active"], kind="stable").reset_index(drop=True)
    table["success"] = success(table, max_slide)
    return table[list(RESULT_COLUMNS)]


# ---- summary and plots ----------------------------------------------------------------------------


def summary(table: pd.DataFrame, max_slide: float) -> pd.DataFrame:
    """Per sea state and gear (and all sea states): rates and the metrics' median and 95th percentile."""
    deg = 180.0 / math.pi
    rows = []
    for (state, active), group in list(table.groupby(["sea_state", "active"])) + [
        (("all", a), g) for a, g in table.groupby("active")
    ]:
        ok = group[group["status"] == "ok"]
        rows.append(
            {
                "sea_state": state,
                "gear": "active" if active else "passive",
                "runs": len(group),
                "failed_runs": int((group["status"] != "ok").sum()),
                "touched_down": float((ok["touchdown_time"] >= 0).mean()) if len(ok) else math.nan,
                "success_rate": float(group["success"].mean()),
                "tipped_over": float(ok["tipped_over"].mean()) if len(ok) else math.nan,
                "overstressed": float((ok["max_stress_ratio"] >= STRESS_LIMIT).mean()) if len(ok) else math.nan,
                "slid": float((ok["max_slide"] >= max_slide).mean()) if len(ok) else math.nan,
                "roll_error_median_deg": deg * ok["max_roll_error"].median(),
                "roll_error_p95_deg": deg * ok["max_roll_error"].quantile(0.95),
                "settled_roll_error_median_deg": deg * ok["settled_roll_error"].median(),
                "settled_roll_error_p95_deg": deg * ok["settled_roll_error"].quantile(0.95),
                "stress_ratio_median": ok["max_stress_ratio"].median(),
                "stress_ratio_p95": ok["max_stress_ratio"].quantile(0.95),
                "slide_p95_mm": 1e3 * ok["max_slide"].quantile(0.95),
                "normal_force_p95_N": ok["max_normal_force"].quantile(0.95),
            }
        )
    return pd.DataFrame(rows)


GEAR_STYLE = {True: ("active (belt controller)", "-", "o"), False: ("passive", "--", "s")}
SEA_COLOURS = {4: "#1f77b4", 5: "#ff7f0e", 6: "#d62728"}


def plot_success(table: pd.DataFrame, path: Path, max_slide: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8), gridspec_kw={"width_ratios": [3, 2]})
    edges = np.linspace(SINK_RATE[0], SINK_RATE[1], 9)
    centres = 0.5 * (edges[1:] + edges[:-1])
    bins = np.clip(np.digitize(table["sink_rate"], edges) - 1, 0, len(centres) - 1)
    for state in SEA_STATES:
        for active in (True, False):
            label, style, marker = GEAR_STYLE[active]
            mask = (table["sea_state"] == state) & (table["active"] == active)
            rates = [table["success"][mask & (bins == b)].mean() if (mask & (bins == b)).any() else np.nan for b in range(len(centres))]
            left.plot(centres, 100 * np.asarray(rates), style, marker=marker, color=SEA_COLOURS[state],
                      label=f"sea state {state}, {label.split(' ')[0]}")
    left.set_xlabel("sink rate [m/s]")
    left.set_ylabel("safe landings [%]")
    left.set_ylim(-3, 103)
    left.set_title("Success rate against sink rate")
    left.grid(alpha=0.3)
    left.legend(fontsize=8, ncol=2, loc="best")
    width = 0.38
    for offset, active in ((-width / 2, True), (width / 2, False)):
        label, _, _ = GEAR_STYLE[active]
        rates = [100 * table["success"][(table["sea_state"] == s) & (table["active"] == active)].mean() for s in SEA_STATES]
        bars = right.bar(np.arange(len(SEA_STATES)) + offset, rates, width, label=label,
                         color="#2ca02c" if active else "#7f7f7f")
        right.bar_label(bars, fmt="%.0f", fontsize=8)
    right.set_xticks(np.arange(len(SEA_STATES)), [f"sea state {s}" for s in SEA_STATES])
    right.set_ylabel("safe landings [%]")
    right.set_ylim(0, 110)
    right.set_title("Success rate by sea state")
    right.legend(fontsize=8, loc="upper right")
    fig.suptitle(f"{table['landing'].nunique()} landings, each active and passive; safe = no tip-over, "
                 f"stress ratio < 1, slide < {1e3 * max_slide:.0f} mm", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_distributions(table: pd.DataFrame, path: Path, max_slide: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = table[table["status"] == "ok"]
    panels = (
        ("max_roll_error", 180.0 / math.pi, "largest roll error after touchdown [deg]", None),
        ("settled_roll_error", 180.0 / math.pi, f"largest roll error after {SETTLE_TIME:g} s [deg]", None),
        ("max_stress_ratio", 1.0, "largest leg stress ratio [-]", STRESS_LIMIT),
        ("max_slide", 1e3, "largest slide along the deck [mm]", 1e3 * max_slide),
    )
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    for ax, (column, factor, xlabel, limit) in zip(axes.flat, panels):
        values = {a: factor * ok[column][ok["active"] == a].dropna() for a in (True, False)}
        joined = pd.concat(values.values())
        if joined.empty:
            continue
        bins = np.linspace(joined.min(), joined.quantile(0.995) if len(joined) > 20 else joined.max(), 40)
        if bins[0] == bins[-1]:
            bins = np.linspace(bins[0] - 0.5, bins[0] + 0.5, 10)
        for active in (True, False):
            label, _, _ = GEAR_STYLE[active]
            v = values[active]
            ax.hist(v.clip(upper=bins[-1]), bins=bins, histtype="step", linewidth=1.8,
                    color="#2ca02c" if active else "#7f7f7f", label=f"{label}: median {v.median():.3g}")
        if limit is not None and limit <= bins[-1] * 1.5:
            ax.axvline(limit, color="k", linestyle=":", label="limit")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("runs")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Active against passive gear, same landings (the last bin holds the tail above the 99.5th percentile)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def worst_landing(table: pd.DataFrame, max_slide: float) -> int | None:
    """The landing whose active run came worst out of it (tip-over, then the largest of stress
    ratio and slide relative to their limits)."""
    active = table[(table["active"]) & (table["status"] == "ok")]
    if active.empty:
        return None
    badness = np.maximum(active["max_stress_ratio"] / STRESS_LIMIT, active["max_slide"] / max_slide)
    badness = badness + 10.0 * active["tipped_over"].astype(float)
    return int(active["landing"].iloc[int(np.argmax(badness.to_numpy()))])


def recording_settings(settings: Settings) -> Settings:
    """The worst landing's re-run at RECORD_STEP, so that its plot resolves the impacts (the
    held metrics of its title are the table's), when that divides the deck step; else as run."""
    ratio = settings.deck_step / RECORD_STEP
    if RECORD_STEP < settings.step and abs(ratio - round(ratio)) <= 1e-9 * ratio:
        return dataclasses.replace(settings, step=RECORD_STEP)
    return settings


def record_landing(sample: dict, fmus: dict[str, bytes], settings: Settings, every: int = 1) -> dict:
    """Re-run one landing (both gears) on this machine, recording every `every`-th step."""
    workdir = tempfile.mkdtemp(prefix="landing-record-")
    try:
        dirs = {}
        for model, data in fmus.items():
            with zipfile.ZipFile(io.BytesIO(data)) as archive:
                archive.extractall(os.path.join(workdir, model))
            dirs[model] = os.path.join(workdir, model)
        master = Master(dirs[GEAR_MODEL], dirs[DECK_MODEL], settings)
        try:
            master.record_deck(sample["sea_state"], sample["sea_seed"], sample["time_offset"])
            names = [n for n in RECORDED if n in master.gear.variables]
            vrs = master.gear.vr(names)
            out = {"time": np.asarray(master.times[::every]), "deck.roll": master.gear_values[::every, 2].copy()}
            for active in (True, False):
                master.start_gear(active, sample)
                rows = [master.gear.call("getReal", vrs)]
                for first in range(0, settings.steps, every):
                    master.step_gear(first, min(first + every, settings.steps))
                    rows.append(master.gear.call("getReal", vrs))
                data = np.asarray(rows)
                out[active] = {n: data[:, i] for i, n in enumerate(names)}
                master.gear.call("terminate")
            return out
        finally:
            master.close()
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def outcome_text(table: pd.DataFrame, landing: int) -> str:
    """One line per gear: what the table says of that landing."""
    parts = []
    for _, row in table[table["landing"] == landing].sort_values("active", ascending=False).iterrows():
        gear = "active" if row["active"] else "passive"
        if row["status"] != "ok":
            parts.append(f"{gear}: {row['status']}")
            continue
        parts.append(
            f"{gear}: {'TIPPED OVER (latched: roll > 60° or fuselage on the deck), ' if row['tipped_over'] else ''}stress ratio {row['max_stress_ratio']:.2f}, "
            f"slide {1e3 * row['max_slide']:.0f} mm, settled roll error {math.degrees(row['settled_roll_error']):.2f}°"
        )
    return "\n".join(parts)


def plot_history(record: dict, sample: dict, path: Path, outcome: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    deg = 180.0 / math.pi
    t = record["time"]
    n = min(len(t), len(record[True][next(iter(record[True]))]))
    t = t[:n]
    panels = [
        ("roll [deg]", [("deck.roll", None)] + [("fuselage.roll", a) for a in (True, False)], deg),
        ("leg stress ratio [-]", [("legR.stressRatio", a) for a in (True, False)] + [("legL.stressRatio", a) for a in (True, False)], 1.0),
        ("foot normal force [N]", [("footR.normalForce", a) for a in (True, False)] + [("footL.normalForce", a) for a in (True, False)], 1.0),
        ("slide so far [mm]", [("landing.maxSlide", a) for a in (True, False)], 1e3),
        ("fuselage clearance [mm]", [("fuselage.deckClearance", a) for a in (True, False)], 1e3),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 12), sharex=True)
    for ax, (ylabel, curves, factor) in zip(axes, panels):
        for name, active in curves:
            if active is None:
                ax.plot(t, factor * record[name][:n], color="k", linewidth=1.0, label="deck (FlexGear frame)")
                continue
            if name not in record[active]:
                continue
            label, style, _ = GEAR_STYLE[active]
            colour = ("#2ca02c" if active else "#7f7f7f") if "L." not in name else ("#17becf" if active else "#bcbd22")
            ax.plot(t, factor * record[active][name][:n], style, color=colour, linewidth=1.2,
                    label=f"{name}, {label.split(' ')[0]}")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(
        f"Worst landing #{int(sample['landing'])}: sea state {int(sample['sea_state'])}, seed {int(sample['sea_seed'])}, "
        f"window at {sample['time_offset']:.0f} s, sink {sample['sink_rate']:.2f} m/s, "
        f"drift {sample['lateral_velocity']:+.2f} m/s, roll {deg * sample['initial_roll']:+.1f}°"
        + (f"\n{outcome}" if outcome else ""),
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def timing_report(result: StudyResult, settings: Settings) -> str:
    """Landings per second and where the time went (CPU time of the task threads, which a
    machine shared with other work does not inflate, and wall time)."""
    if not result.timings:
        return "timing: every chunk was already written (nothing run)"
    landings = settings.landings - result.skipped_landings
    total = {key: sum(t[key] for t in result.timings) for key in
             ("task_wall", "task_cpu", "deck", "gear_setup", "gear_metrics", "gear_steps", "gear_do_step",
              "gear_set_inputs", "clock_cost")}
    cpu = total["task_cpu"]
    workers = max(result.workers, 1)

    def share(seconds: float) -> str:
        return f"{seconds:.1f} s ({100 * seconds / cpu:.1f} %)"

    lines = [
        f"timing: {landings} landings ({2 * landings} runs) in {result.wall_time:.1f} s wall on {workers} worker{'s' if workers > 1 else ''}: "
        f"{landings / result.wall_time:.3f} landings/s; {landings / cpu:.3f} landings per CPU-second of the tasks",
        f"  tasks: {cpu:.1f} s CPU, {total['task_wall']:.1f} s wall; workers x study wall - task wall "
        f"(Dask, client, idle workers, other load): {workers * result.wall_time - total['task_wall']:.1f} s",
        f"  CPU: deck (DeckMotion steps, interpolation) {share(total['deck'])}; gear setup, reset and metrics "
        f"{share(total['gear_setup'] + total['gear_metrics'])}; gear stepping loop {share(total['gear_steps'])}",
    ]
    if total["gear_do_step"] > 0:
        python = total["gear_steps"] - total["gear_do_step"] - total["gear_set_inputs"] - total["clock_cost"]
        lines.append(
            f"    of the stepping loop: fmi2DoStep {share(total['gear_do_step'])}; fmi2SetReal and "
            f"fmi2SetRealInputDerivatives {share(total['gear_set_inputs'])}; Python and ctypes (the loop, the calls, "
            f"control.error reads) {share(python)}; --profile's clock reads {share(total['clock_cost'])}"
        )
    runs = 2 * landings
    lines.append(f"  per run {1e3 * cpu / runs:.0f} ms CPU; per {settings.step * 1e3:g} ms communication step of the gear {1e6 * total['gear_steps'] / (runs * settings.steps):.1f} µs CPU")
    return "\n".join(lines)


# ---- command line ---------------------------------------------------------------------------------


def _checked(convert: Callable[[str], float], kind: str, rule: str, holds: Callable[[float], bool]):
    """An argparse `type`: the text as `convert` reads it (`kind` names what it must be), refused
    unless the value `holds` (`rule` says how)."""

    def parse(text: str):
        try:
            value = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {kind}, got {text!r}") from None
        if not holds(value):
            raise argparse.ArgumentTypeError(f"must be {rule}, got {text}")
        return value

    return parse


_positive_int = _checked(int, "a whole number", ">= 1", lambda value: value >= 1)
_seed = _checked(int, "a whole number", ">= 0", lambda value: value >= 0)
_positive_float = _checked(float, "a number", "> 0", lambda value: value > 0 and math.isfinite(value))


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog="landing_study.py",
        description="Landing study (issue 10): active against passive FlexGear on a moving deck, on Dask.",
    )
    parser.add_argument("--landings", type=_positive_int, default=DEFAULT_LANDINGS, help="landings to sample (default %(default)s); each runs active and passive")
    parser.add_argument("--seed", type=_seed, default=DEFAULT_SEED, help="seed of the Sobol design (default %(default)s)")
    parser.add_argument("--workers", type=_positive_int, default=None, help="local Dask workers, one thread each (default: one per core)")
    parser.add_argument("--chunk", type=_positive_int, default=DEFAULT_CHUNK, help="landings per Dask task (default %(default)s)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (default target/study)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="address of a running Dask scheduler, e.g. tcp://HOST:8786, instead of a local cluster")
    parser.add_argument("--max-slide", type=_positive_float, default=DEFAULT_MAX_SLIDE, help="largest slide of a safe landing [m] (default %(default)s)")
    parser.add_argument("--step", type=_positive_float, default=STEP, help="the landing model's communication step [s], where control.error is sampled; the deck step must be a whole number of them (default %(default)s)")
    parser.add_argument("--deck-step", type=_positive_float, default=DECK_STEP, help="DeckMotion's communication step [s]; the gear receives each interval's cubic interpolant (default %(default)s)")
    parser.add_argument("--fmu-dir", type=Path, default=None, help="directory of FlexGearLanding.fmu and DeckMotion.fmu (default target/fmu)")
    parser.add_argument("--profile", action="store_true", help="also time every fmi2DoStep of the gear (FMU against Python time)")
    parser.add_argument("--bench", action="store_true", help="benchmark: run the study on 1 worker and on --workers in temporary directories and print landings/s, the speed-up and the time split")
    parser.add_argument("--no-plots", action="store_true", help="skip the figures and the worst landing's re-run")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.bench and args.scheduler:
        parser.error("--bench measures local clusters; it does not take --scheduler")
    if args.scheduler and args.workers is not None:
        parser.error("--workers sizes the local cluster; with --scheduler the cluster's own workers are used")
    try:
        Settings(landings=args.landings, seed=args.seed, chunk=args.chunk, step=args.step, deck_step=args.deck_step).validate()
    except ValueError as e:
        parser.error(str(e))
    return args


def _local_client(workers: int):
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0")
    return cluster, Client(cluster)


def bench(args: argparse.Namespace, settings: Settings, fmus: dict[str, bytes]) -> int:
    """The same study on 1 worker and on `--workers` (default: one per core), in temporary
    directories: landings per second, the speed-up and the time split. Figures only."""
    workers = args.workers or os.cpu_count() or 1
    figures = {}
    for count in sorted({1, workers}):
        out = Path(tempfile.mkdtemp(prefix=f"landing-bench-{count}-"))
        cluster, client = _local_client(count)
        try:
            client.wait_for_workers(count)
            result = run_study(settings, out, client=client, fmus=fmus, max_slide=args.max_slide,
                               progress=not args.no_progress, profile=args.profile)
        finally:
            client.close()
            cluster.close()
            shutil.rmtree(out, ignore_errors=True)
        figures[count] = result.wall_time
        print(f"--- {count} worker{'s' if count > 1 else ''}")
        print(timing_report(result, settings))
    if workers > 1:
        print(f"speed-up from 1 to {workers} workers: {figures[1] / figures[workers]:.2f}x "
              f"({settings.landings / figures[1]:.2f} -> {settings.landings / figures[workers]:.2f} landings/s)")
    per_landing = figures[workers] / settings.landings
    print(f"10,000 landings at this rate on {workers} workers: {10000 * per_landing / 60:.1f} min "
          f"(extrapolated from {settings.landings})")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    settings = Settings(landings=args.landings, seed=args.seed, chunk=args.chunk, step=args.step, deck_step=args.deck_step)
    try:
        fmus = read_fmus(args.fmu_dir)
    except FileNotFoundError as e:
        print(f"landing_study: error: {e}", file=sys.stderr)
        return 1
    if args.bench:
        return bench(args, settings, fmus)
    from distributed import Client

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster, client = _local_client(args.workers or os.cpu_count() or 1)
    try:
        result = run_study(settings, args.out, client=client, fmus=fmus, max_slide=args.max_slide,
                           progress=not args.no_progress, profile=args.profile)
    except StudyError as e:
        print(f"landing_study: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        done = len(finished_chunks(args.out, settings))
        print(f"\nlanding_study: interrupted; {done} of {settings.chunks} chunks are written in {args.out / 'chunks'}: "
              "the same command resumes from them", file=sys.stderr)
        return 130
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    table = result.table
    table_summary = summary(table, args.max_slide)
    table_summary.to_csv(args.out / "summary.csv", index=False, float_format="%.4g")
    with pd.option_context("display.width", 250, "display.max_columns", 30, "display.float_format", "{:.3g}".format):
        print(table_summary.to_string(index=False))
    print(f"wrote {args.out / 'landings.parquet'} ({len(table)} runs) and {args.out / 'summary.csv'}")
    print(timing_report(result, settings))
    if not args.no_plots:
        plot_success(table, args.out / "success_rate.png", args.max_slide)
        plot_distributions(table, args.out / "active_vs_passive.png", args.max_slide)
        written = ["success_rate.png", "active_vs_passive.png"]
        worst = worst_landing(table, args.max_slide)
        if worst is not None:
            sample = design(settings.landings, settings.seed).iloc[worst].to_dict()
            record = record_landing(sample, fmus, recording_settings(settings))
            plot_history(record, sample, args.out / "worst_landing.png", outcome_text(table, worst))
            written.append("worst_landing.png")
        print(f"wrote {', '.join(str(args.out / name) for name in written)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
