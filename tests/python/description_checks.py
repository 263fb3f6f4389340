"""Model-description checks shared by the tests of both gear FMUs (docs/FMU.md §1-§2)."""

from __future__ import annotations

import math
import zipfile


def assert_archive_layout(fmu_path, model_identifier: str) -> None:
    """The files an importer needs, forward-slash paths, every file deflated."""
    with zipfile.ZipFile(fmu_path) as archive:
        names = set(archive.namelist())
        methods = {info.filename: info.compress_type for info in archive.infolist()}
    for required in ("modelDescription.xml", f"binaries/linux64/{model_identifier}.so", "documentation/index.html"):
        assert required in names, f"{required} missing from the archive: {sorted(names)}"
    assert not any("\\" in n for n in names), "archive paths must use forward slashes"
    assert all(m == zipfile.ZIP_DEFLATED for n, m in methods.items() if not n.endswith("/")), methods


def contract_violations(fmu, names, causality: str, variability: str | None) -> list[str]:
    """The `names` missing from `fmu` or not of that causality (and variability, unless None)."""
    wrong = []
    for name in names:
        v = fmu.variables.get(name)
        if v is None:
            wrong.append(f"{name}: missing")
        elif v.causality != causality or (variability and v.variability != variability):
            wrong.append(f"{name}: {v.causality}/{v.variability}, expected {causality}/{variability}")
    return wrong


def start_value_mismatches(fmu, defaults: dict[str, float], rel_tol: float) -> dict:
    """{name: (start, expected)} where a start value is missing or not within `rel_tol`."""
    wrong = {}
    for name, expected in defaults.items():
        start = fmu.variable(name).start
        if start is None or not math.isclose(float(start), expected, rel_tol=rel_tol, abs_tol=0.0):
            wrong[name] = (start, expected)
    return wrong
