"""Call-level helpers shared by the FlexGear pytest suite and the fmpy benchmark.

Everything here drives an FMU through fmpy's FMI 2.0 wrapper (`fmpy.fmi2.FMU2Slave`);
nothing re-implements FMI. The helpers only add what fmpy leaves to the caller:
a logger that records the FMU's messages, name-based get/set that dispatches on
the variable's type, and a fixed-step stepping loop that records outputs.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
    fmi2OK,
)
from fmpy.logging import addLoggerProxy
from fmpy import calloc, free
from ctypes import byref

STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

REPO_ROOT = Path(__file__).resolve().parents[2]
BUILD_COMMAND = "cargo run --release -p build-fmu"


def fmu_dir() -> Path:
    """Where `build-fmu` writes the FMUs: `<cargo target dir>/fmu`."""
    target = os.environ.get("CARGO_TARGET_DIR")
    return (Path(target) if target else REPO_ROOT / "target") / "fmu"


def locate_fmu(model_name: str) -> Path:
    """The path of `<model_name>.fmu`; a clear error naming the build command if it is missing."""
    path = fmu_dir() / f"{model_name}.fmu"
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} does not exist. Build the FMUs first, from the repository root: {BUILD_COMMAND}"
        )
    return path


@dataclasses.dataclass(frozen=True)
class LogRecord:
    """One message the FMU sent through the importer's logger callback."""

    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        return f"[{STATUS_NAMES[self.status]}|{self.category}] {self.instance}: {self.message}"


class CapturedLog:
    """An fmi2CallbackFunctions struct whose logger appends to `records`.

    fmpy's native logger proxy (`addLoggerProxy`) formats the printf-style
    message and its variadic arguments in C before the Python callback runs,
    exactly as a C importer's logger would.
    """

    def __init__(self) -> None:
        self.records: list[LogRecord] = []
        self.callbacks = fmi2CallbackFunctions()
        # Keep the ctypes thunks alive as long as the struct (the FMU keeps the pointer).
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, _env, instance, status, category, message) -> None:
        self.records.append(
            LogRecord(
                instance=(instance or b"").decode("utf-8", "replace"),
                status=status,
                category=(category or b"").decode("utf-8", "replace"),
                message=(message or b"").decode("utf-8", "replace"),
            )
        )

    def errors(self) -> list[LogRecord]:
        """Messages sent with status fmi2Error or worse."""
        return [r for r in self.records if r.status >= fmi2Error]

    def text(self) -> str:
        """All messages, one a line, for assertion failure output."""
        return "\n".join(str(r) for r in self.records) or "(no log messages)"

    def clear(self) -> None:
        self.records.clear()


def assert_error_logged(log: CapturedLog, *fragments: str):
    """An error-level message containing every fragment (case-insensitive) reached the logger."""
    wanted = [f.lower() for f in fragments]
    assert any(all(w in r.message.lower() for w in wanted) for r in log.errors()), (
        f"no error message containing {fragments!r}; log:\n{log.text()}"
    )


def call_status(function, *args) -> int:
    """Call an fmpy FMU method and return the FMI status instead of raising."""
    try:
        result = function(*args)
    except FMICallException as e:
        return e.status
    return result if isinstance(result, int) else fmi2OK


class Fmu:
    """An extracted FMU plus its model description: the factory for instances."""

    def __init__(self, fmu_path: str | os.PathLike, unzipdir: str | None = None, validate: bool = True) -> None:
        """`validate=False` reads a description that fmpy's checks refuse (the test of the model
        description reports those problems; the other tests can still drive the binary)."""
        self.path = os.fspath(fmu_path)
        self.validate = validate
        self.description = read_model_description(self.path, validate=validate)
        self.unzipdir = os.fspath(unzipdir or extract(self.path))
        self.variables = {v.name: v for v in self.description.modelVariables}

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{name!r} is not a variable of {self.description.modelName}") from None

    def vr(self, name: str) -> int:
        return self.variable(name).valueReference

    def outputs(self) -> list[str]:
        return [v.name for v in self.description.modelVariables if v.causality == "output"]

    def slave(self, instance_name: str = "instance", guid: str | None = None) -> FMU2Slave:
        """Load the shared object (dlopen) and wrap it; not yet instantiated."""
        return FMU2Slave(
            guid=self.description.guid if guid is None else guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )

    @contextlib.contextmanager
    def instance(
        self,
        start_values: dict[str, float | int | bool] | None = None,
        log: CapturedLog | None = None,
        instance_name: str = "instance",
        tolerance: float | None = None,
        initialize: bool = True,
    ) -> Iterator["Instance"]:
        """An instantiated FMU, initialized (unless told not to), freed on exit."""
        log = log or CapturedLog()
        slave = self.slave(instance_name)
        slave.instantiate(callbacks=log.callbacks)
        inst = Instance(self, slave, log)
        try:
            if initialize:
                inst.initialize(start_values or {}, tolerance=tolerance)
            yield inst
        finally:
            slave.freeInstance()


class Instance:
    """One instantiated FMU: name-based get/set and a recording stepper."""

    def __init__(self, fmu: Fmu, slave: FMU2Slave, log: CapturedLog) -> None:
        self.fmu = fmu
        self.slave = slave
        self.log = log
        self.time = 0.0

    def enter_initialization_mode(self, tolerance=None) -> None:
        """fmi2SetupExperiment from t = 0, then fmi2EnterInitializationMode."""
        self.slave.setupExperiment(tolerance=tolerance, startTime=0.0)
        self.slave.enterInitializationMode()

    def initialize(self, start_values: dict[str, float | int | bool], tolerance=None) -> None:
        self.enter_initialization_mode(tolerance)
        for name, value in start_values.items():
            self.set(name, value)
        self.slave.exitInitializationMode()
        self.time = 0.0

    def set(self, name: str, value) -> None:
        variable = self.fmu.variable(name)
        vr = [variable.valueReference]
        if variable.type == "Real":
            self.slave.setReal(vr, [float(value)])
        elif variable.type in ("Integer", "Enumeration"):
            self.slave.setInteger(vr, [int(value)])
        elif variable.type == "Boolean":
            self.slave.setBoolean(vr, [bool(value)])
        else:
            raise TypeError(f"{name}: unsupported type {variable.type}")

    def get(self, name: str):
        variable = self.fmu.variable(name)
        vr = [variable.valueReference]
        if variable.type == "Real":
            return self.slave.getReal(vr)[0]
        if variable.type in ("Integer", "Enumeration"):
            return self.slave.getInteger(vr)[0]
        if variable.type == "Boolean":
            return self.slave.getBoolean(vr)[0]
        raise TypeError(f"{name}: unsupported type {variable.type}")

    def get_reals(self, names: Sequence[str]) -> list[float]:
        return list(self.slave.getReal([self.fmu.vr(n) for n in names]))

    def step_to(self, t_next: float) -> None:
        """One communication step from the current point to `t_next`."""
        self.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=t_next - self.time)
        self.time = t_next

    def run(self, points: Sequence[float] | np.ndarray, names: Sequence[str]) -> np.ndarray:
        """Step through the communication points; rows [t, *names] at the current point and each of them.

        Like fmpy's `simulate_fmu`, the points are computed (start + k·h) rather
        than accumulated, and each step is the difference of two points.
        """
        vrs = [self.fmu.vr(n) for n in names]
        rows = np.empty((len(points) + 1, len(names) + 1))
        rows[0, 0] = self.time
        rows[0, 1:] = self.slave.getReal(vrs)
        for k, t_next in enumerate(points, start=1):
            self.step_to(float(t_next))
            rows[k, 0] = self.time
            rows[k, 1:] = self.slave.getReal(vrs)
        return rows


def grid(start: float, stop: float, step: float) -> np.ndarray:
    """The communication points start + k·step, k = 1 .. round((stop - start) / step)."""
    n = int(round((stop - start) / step))
    return start + step * np.arange(1, n + 1)


def fresh_extraction(fmu_path: str | os.PathLike) -> str:
    """Extract the FMU into a new temporary directory (the caller removes it)."""
    return os.fspath(extract(os.fspath(fmu_path), unzipdir=tempfile.mkdtemp(prefix="flexgear-fmu-")))
