"""Running a packaged SSP in DNV's libcosim (libcosimpy) and in Ecos (ecospy) for the coupling
tests of both gear FMUs: the SSP and its SSD, and the series each engine reports at the
communication points t_1 .. t_N."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

from fmu_harness import BUILD_COMMAND, fmu_dir

SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
NANOSECONDS_PER_SECOND = 1_000_000_000
# Ecos' time is the sum of its floating-point steps: after N steps of h it is N·h to rounding.
ECOS_END_TIME_REL = 1e-12


def built_ssp(file_name: str) -> Path:
    """The SSP that build-fmu writes next to the FMUs; a missing one fails with the build command."""
    path = fmu_dir() / file_name
    if not path.is_file():
        pytest.fail(f"{path} does not exist. Build it first, from the repository root: {BUILD_COMMAND}", pytrace=False)
    return path


def read_ssd(ssp_path: Path) -> ET.Element:
    with zipfile.ZipFile(ssp_path) as archive:
        return ET.fromstring(archive.read("SystemStructure.ssd"))


def inline_parameter_set(ssd: ET.Element) -> str:
    """The name of the SSD's inline parameter set: Ecos applies a set only when `init` names it."""
    (name,) = {s.get("name") for s in ssd.iter(f"{SSV}ParameterSet")}
    return name


def series_names(gear_reals, gear_booleans, deck_reals) -> tuple[str, ...]:
    """The keys of an engine run: the gear's names as they are, the deck's as `deck::name`."""
    return tuple(gear_reals) + tuple(gear_booleans) + tuple(f"deck::{n}" for n in deck_reals)


def libcosim_series(ssp_path: Path, step: float, steps: int, gear_reals, gear_booleans, deck_reals) -> dict[str, np.ndarray]:
    """libcosim's run of the SSP (it applies every parameter set), read by its last-value observer
    after each step; Booleans as 0.0 and 1.0."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(step * NANOSECONDS_PER_SECOND)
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
        booleans = observer.last_boolean_values(gear, [gear_vr[n] for n in gear_booleans]) if gear_booleans else []
        rows.append(
            [
                *observer.last_real_values(gear, [gear_vr[n] for n in gear_reals]),
                *booleans,
                *observer.last_real_values(deck, [deck_vr[n] for n in deck_reals]),
            ]
        )
    assert execution.status().current_time == steps * step_ns
    return dict(zip(series_names(gear_reals, gear_booleans, deck_reals), np.array(rows, dtype=float).T))


def ecos_series(
    ssp_path: Path, parameter_set: str, step: float, steps: int, stop_time: float, gear_reals, gear_booleans, deck_reals
) -> dict[str, np.ndarray]:
    """Ecos' run of the SSP with `parameter_set`, read by `instance::name` after each step."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("err")
    rows = []
    with EcosSimulation(ssp_path=str(ssp_path), step_size=step) as simulation:
        assert simulation.init(parameter_set=parameter_set), EcosLib.get_last_error()
        for _ in range(steps):
            simulation.step(1)
            rows.append(
                [simulation.get_real(f"gear::{n}") for n in gear_reals]
                + [float(simulation.get_bool(f"gear::{n}")) for n in gear_booleans]
                + [simulation.get_real(f"deck::{n}") for n in deck_reals]
            )
        end_time = simulation.get_time()
        simulation.terminate()
    assert end_time == pytest.approx(stop_time, rel=ECOS_END_TIME_REL)
    return dict(zip(series_names(gear_reals, gear_booleans, deck_reals), np.array(rows, dtype=float).T))
