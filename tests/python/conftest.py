"""Fixtures of the FlexGear FMU test suite.

The FMU under test is the packaged `target/fmu/FlexGear.fmu` that
`cargo run --release -p build-fmu` writes; a missing FMU fails every test that
needs it with that command in the message (it is never skipped).
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmu_harness import Fmu, fresh_extraction, locate_fmu  # noqa: E402


def _required_fmu(model_name: str) -> Path:
    try:
        return locate_fmu(model_name)
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


def _extracted(fmu_path: Path, validate: bool = True):
    """The fixture body of every FMU: extracted once for the session, removed after it."""
    unzipdir = fresh_extraction(fmu_path)
    yield Fmu(fmu_path, unzipdir, validate=validate)
    shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.fixture(scope="session")
def flexgear_path() -> Path:
    """The packaged FlexGear.fmu."""
    return _required_fmu("FlexGear")


@pytest.fixture(scope="session")
def flexgear(flexgear_path: Path):
    """FlexGear.fmu, extracted once for the session, with its model description."""
    yield from _extracted(flexgear_path)




@pytest.fixture(scope="session")
def landing_path() -> Path:
    """The packaged FlexGearLanding.fmu."""
    return _required_fmu("FlexGearLanding")


@pytest.fixture(scope="session")
def landing(landing_path: Path):
    """FlexGearLanding.fmu, extracted once for the session, with its model description."""
    yield from _extracted(landing_path, validate=True)


# The gear FMUs for the tests that hold for every FMU of the project (docs/FMU.md §1-§3) and are
# parametrized over them: (model name, fmpy validation on read).
GEAR_FMUS = [("FlexGear", True), ("FlexGearLanding", True)]


@pytest.fixture(scope="session", params=[name for name, _ in GEAR_FMUS])
def gear_fmu_path(request) -> Path:
    """Each packaged gear FMU in turn."""
    return _required_fmu(request.param)


@pytest.fixture(scope="session")
def gear_fmu_validates(gear_fmu_path: Path) -> bool:
    return dict(GEAR_FMUS)[gear_fmu_path.stem]


@pytest.fixture(scope="session")
def gear_fmu(gear_fmu_path: Path, gear_fmu_validates: bool):
    """Each gear FMU in turn, extracted once for the session."""
    yield from _extracted(gear_fmu_path, validate=gear_fmu_validates)
