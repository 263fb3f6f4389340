"""The packaged shared object is self-contained and exports the FMI 2.0 functions only (docs/FMU.md §1),
for each gear FMU (FlexGear.fmu, FlexGearLanding.fmu)."""

import re
import subprocess
import zipfile

import pytest

from spec_tables import FMI2_CS_FUNCTIONS

# What `ldd -r` may resolve: the C runtime and the kernel's vDSO (docs/FMU.md §1).
ALLOWED_LIBRARIES = ("linux-vdso.so", "libc.so", "libm.so", "libgcc_s.so", "libpthread.so", "libdl.so", "ld-linux")
# Defined dynamic symbols beyond the fmi2* functions that the linker may add. A Rust cdylib's
# version script exports only `#[no_mangle] pub extern` items; a minimal cdylib built with this
# toolchain (panic = unwind, fat LTO) exports nothing else, so none are allowed.
ALLOWED_LINKER_SYMBOLS: frozenset[str] = frozenset()


@pytest.fixture(scope="module")
def shared_object(gear_fmu_path, tmp_path_factory):
    directory = tmp_path_factory.mktemp("so")
    # The binary is named after the model identifier, which is the file's stem (docs/FMU.md §1).
    with zipfile.ZipFile(gear_fmu_path) as archive:
        return archive.extract(f"binaries/linux64/{gear_fmu_path.stem}.so", directory)


def test_depends_on_the_c_runtime_only(shared_object):
    result = subprocess.run(["ldd", "-r", shared_object], capture_output=True, text=True, check=True)
    lines = [line.strip() for line in (result.stdout + result.stderr).splitlines() if line.strip()]
    assert lines, "ldd printed nothing"
    # Each line names a library first ("libc.so.6 => /lib/...", "/lib64/ld-linux-x86-64.so.2 (...)");
    # anything else ("undefined symbol: ...", "not found") is a failure too.
    foreign = [line for line in lines if not line.split()[0].rsplit("/", 1)[-1].startswith(ALLOWED_LIBRARIES)]
    assert foreign == [], "\n".join(foreign)


def test_exports_exactly_the_fmi2_functions(shared_object):
    result = subprocess.run(["nm", "-D", "--defined-only", shared_object], capture_output=True, text=True, check=True)
    symbols = {line.split()[-1] for line in result.stdout.splitlines() if line.strip()}
    fmi2 = {s for s in symbols if s.startswith("fmi2")}
    assert fmi2 == FMI2_CS_FUNCTIONS, f"missing {sorted(FMI2_CS_FUNCTIONS - fmi2)}, extra {sorted(fmi2 - FMI2_CS_FUNCTIONS)}"
    assert symbols - fmi2 - ALLOWED_LINKER_SYMBOLS == set()
    functions = {line.split()[-1] for line in result.stdout.splitlines() if re.match(r"^\S+\s+T\s", line)}
    assert FMI2_CS_FUNCTIONS <= functions, "every fmi2* symbol must be a function in .text"
