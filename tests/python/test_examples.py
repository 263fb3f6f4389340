"""The fmpy example masters as a new user meets them (issue 11, "What a user touches first"):
`examples/deck_coupling.py` and `examples/deck_landing.py` run from the command line.

Each finding of the new-user trial is a test here that failed before the fix:

- any step and stop time: 0.07 to 10 ends at exactly 10 (it died in fmi2DoStep past the stop
  time), 0.3 to 1 ends at 1 (it stopped silently at 0.9), a step of 100 to 1 is one step of 1;
  a step or stop time <= 0 or not finite is refused the argparse way;
- a failing FMU ends the run with one line carrying the FMU's logged reason and exit status 1,
  no traceback (a chained traceback from fmi2Terminate before);
- the whole-run peak (the start-up transient) and the settled one are both reported, the settled
  one smaller (only the transient was reported);
- a CSV whose first row is the FMUs' variable names and second row their modelDescription
  units (there was no CSV);
- `--set NAME=VALUE` reaches the FMU that has NAME, typed by the variable (there was none), and
  an unknown name or a bad value is refused with a message naming the variable;
- plots written by matplotlib, PNG by default and SVG by the suffix (a hand-written SVG before).

The scripts run in a child process (`sys.executable`, the test environment's Python) with short
stop times; the parts that need no command line are called directly.
"""

from __future__ import annotations

import csv
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from fmu_harness import locate_fmu

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))

import deck_coupling  # noqa: E402
import deck_landing  # noqa: E402
from coupling import communication_points, grid_time_text  # noqa: E402
from deck_coupling import ParameterError, convert_value, model_description, route_parameters, run_master  # noqa: E402

# A child run of an example: importing fmpy and numpy, extracting two FMUs and a short run take
# a few seconds on this 2-core machine; far longer means it hangs.
CHILD_TIMEOUT = 120  # s
# The deck's motion is a pure function of time (docs/DECK.md): two runs that end at the same
# time report the same final roll to the rounding of the evaluation (the sum of a few hundred
# wave components of about a degree each).
SAME_TIME_DECK_ROLL = 1e-14  # rad
# argparse's exit status for a bad command line, and the masters' for a failed run.
USAGE_ERROR, RUN_FAILED = 2, 1
# The steady tracking error is the loop following the moving deck: after 8/lambda its initial
# error is down to e^-8 (docs of DEFAULT_SETTLING_TIME), so the settled peak must be far below
# the whole-run one. Measured at a 0.02 s step: 0.979 deg against 1.1e-3 deg; a factor of 100 is
# asserted, well clear of both a missing split (factor 1) and the measured 900.
STEADY_BELOW_TRANSIENT = 100.0


@pytest.fixture(scope="session")
def deck_path() -> Path:
    try:
        return locate_fmu("DeckMotion")
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


def run_example(script: str, *args: str, expect: int = 0) -> subprocess.CompletedProcess:
    """Run `examples/<script>` with `args`; its exit status must be `expect`."""
    child = subprocess.run(
        [sys.executable, str(EXAMPLES / script), *args], capture_output=True, text=True, timeout=CHILD_TIMEOUT
    )
    assert child.returncode == expect, f"exit status {child.returncode}\nstdout:\n{child.stdout}\nstderr:\n{child.stderr}"
    return child


def read_csv(path: Path) -> tuple[list[str], list[str], np.ndarray]:
    """The CSV's names row, units row and values (Reals, and Integers/Booleans as numbers)."""
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1], np.array([[float(v) for v in row] for row in rows[2:]])


def coupling_args(tmp_path: Path, flexgear_path: Path, deck_path: Path, *more: str) -> list[str]:
    return ["--flexgear", str(flexgear_path), "--deck", str(deck_path), "--csv", str(tmp_path / "run.csv"), "--no-plot", *more]


def landing_args(tmp_path: Path, landing_path: Path, deck_path: Path, *more: str) -> list[str]:
    return ["--landing", str(landing_path), "--deck", str(deck_path), "--csv", str(tmp_path / "run.csv"), "--no-plot", *more]


# ---- any step and stop time --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("stop", "step", "points"),
    [
        (10.0, 0.07, 144),  # 142 steps of 0.07 to 9.94, then one of 0.06
        (1.0, 0.3, 5),  # 0, 0.3, 0.6, 0.9, 1
        (1.0, 100.0, 2),  # one step of 1
        (10.0, 0.01, 1001),  # 10 / 0.01 = 1000.0000000000001 must not add a step of 1e-13
        (0.3, 0.1, 4),  # 3 · 0.1 = 0.30000000000000004 must not add a step either
    ],
)
def test_communication_points_end_exactly_on_the_stop_time(stop, step, points):
    time = communication_points(stop, step)
    assert len(time) == points
    assert time[0] == 0.0 and time[-1] == stop
    # Every point but the last is k·h exactly (not a running sum), and no step exceeds h by
    # more than the folded rounding.
    assert np.array_equal(time[:-1], step * np.arange(points - 1))
    assert np.all(np.diff(time) > 0) and np.all(np.diff(time) <= step * (1 + 1e-9))


@pytest.mark.parametrize(("stop", "step"), [(10.0, 0.07), (1.0, 0.3), (1.0, 100.0)])
def test_coupling_with_odd_steps_reaches_the_stop_time(tmp_path, flexgear_path, deck_path, stop, step):
    """The trial's commands: each runs to the end, and the FMUs really are at the stop time:
    DeckMotion's final roll is that of a run with a step that divides the stop time."""
    run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--stop", repr(stop), "--step", repr(step)))
    names, _, values = read_csv(tmp_path / "run.csv")
    time = values[:, names.index("time")]
    assert time[-1] == stop and len(time) == len(communication_points(stop, step))
    reference = run_master(flexgear_path, deck_path, stop_time=stop, step_size=stop / 4)
    assert abs(values[-1, names.index("roll")] - reference.series["roll"][-1]) <= SAME_TIME_DECK_ROLL


def test_landing_with_an_odd_step_reaches_the_stop_time(tmp_path, landing_path, deck_path):
    run_example("deck_landing.py", *landing_args(tmp_path, landing_path, deck_path, "--stop", "0.5", "--step", "0.07"))
    names, _, values = read_csv(tmp_path / "run.csv")
    time = values[:, names.index("time")]
    assert time[-1] == 0.5 and len(time) == 9  # 0, 0.07, ..., 0.49, 0.5
    # The time column is the grid as written (3 · 0.07 is 0.21000000000000002 in binary).
    with (tmp_path / "run.csv").open() as f:
        written = [row[0] for row in csv.reader(f)][2:]
    assert written == ["0.0", "0.07", "0.14", "0.21", "0.28", "0.35", "0.42", "0.49", "0.5"]


@pytest.mark.parametrize(
    ("t", "step", "stop", "text"),
    [
        (9 * 0.001, 0.001, 5.0, "0.009"),
        (1990 * 0.01, 0.01, 20.0, "19.9"),
        (3 * 0.07, 0.07, 0.5, "0.21"),
        (1.05, 0.3, 1.05, "1.05"),  # a shortened last step keeps the stop time's decimals
        (2 / 3, 1 / 3, 1.0, repr(2 / 3)),  # no short decimal form: unchanged
    ],
)
def test_grid_times_are_written_as_the_grid(t, step, stop, text):
    assert grid_time_text(t, step, stop) == text


@pytest.mark.parametrize("script", ["deck_coupling.py", "deck_landing.py"])
@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--step", "0"], "argument --step: must be > 0 s"),
        (["--step", "-0.01"], "argument --step: must be > 0 s"),
        (["--step", "nan"], "argument --step: 'nan' is not a finite number"),
        (["--stop", "-1"], "argument --stop: must be > 0 s"),
        (["--stop", "inf"], "argument --stop: 'inf' is not a finite number"),
    ],
)
def test_bad_step_or_stop_is_a_usage_error(script, args, message):
    child = run_example(script, *args, expect=USAGE_ERROR)
    assert child.stderr.startswith("usage:") and message in child.stderr
    assert "Traceback" not in child.stderr


# ---- failures ------------------------------------------------------------------------------------


def assert_one_error_line(child: subprocess.CompletedProcess, script: str, *fragments: str) -> None:
    """stderr is one line `<script>: error: ...` with every fragment, no traceback, no output file."""
    lines = child.stderr.strip().splitlines()
    assert len(lines) == 1, child.stderr
    assert lines[0].startswith(f"{script}: error: ")
    for fragment in fragments:
        assert fragment in lines[0]
    assert "wrote" not in child.stdout


def test_a_failed_step_is_one_message_with_the_fmus_reason(tmp_path, flexgear_path, deck_path):
    """A step the gear's integrator cannot take (an impossible largest internal step) returns
    fmi2Discard from fmi2DoStep: one line with FlexGear's logged reason, exit status 1."""
    args = coupling_args(tmp_path, flexgear_path, deck_path, "--stop", "0.1", "--set", "solver.maxStep=1e-300")
    child = run_example("deck_coupling.py", *args, expect=RUN_FAILED)
    assert_one_error_line(child, "deck_coupling.py", "FlexGear", "fmi2DoStep", "returned fmi2Discard", "too small")


def test_a_refused_parameter_is_one_message_with_the_fmus_reason(tmp_path, flexgear_path, deck_path):
    """fmi2SetReal returns fmi2Error for a negative leg length; the instance then may only be
    freed (not terminated): one line, FlexGear's reason naming the variable."""
    child = run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--set", "leg.length=-1"), expect=RUN_FAILED)
    assert_one_error_line(child, "deck_coupling.py", "fmi2SetReal", "leg.length must be >= 0, got -1")


def test_the_deck_fmus_reason_reaches_the_message(tmp_path, flexgear_path, deck_path):
    """DeckMotion is instantiated before the gear; fmpy's logger proxy keeps one Python logger
    per process, so a logger per instance would hand DeckMotion's messages to the gear's log
    and the message would have no reason."""
    child = run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--sea-state", "12"), expect=RUN_FAILED)
    assert_one_error_line(child, "deck_coupling.py", "DeckMotion: fmi2SetInteger", "seaState must be <= 8, got 12")


def test_a_refused_initialization_is_one_message_with_the_fmus_reason(tmp_path, landing_path, deck_path):
    """FlexGearLanding checks related parameters at fmi2ExitInitializationMode."""
    args = landing_args(tmp_path, landing_path, deck_path, "--stop", "0.1", "--set", "friction.coulomb=10")
    child = run_example("deck_landing.py", *args, expect=RUN_FAILED)
    assert_one_error_line(child, "deck_landing.py", "fmi2ExitInitializationMode", "friction.coulomb must be <= friction.static")


def test_an_error_in_a_step_frees_without_terminating(flexgear_path, deck_path):
    """The trial's crash: a step past the stop time returns fmi2Error, after which fmi2Terminate
    is not allowed. The master raises FmuCallFailed with the FMU's reason (no chained fmpy
    exception), terminates only the healthy deck and frees both: the gear logs nothing more."""
    with pytest.raises(deck_coupling.FmuCallFailed) as failure:
        with deck_coupling.gear_and_deck(flexgear_path, "FlexGear", deck_path, "test-examples-") as (gear, deck):
            transfer = deck_coupling.deck_transfer(gear, deck, deck_coupling.DECK_TO_GEAR, True)
            deck_coupling.initialize(gear, deck, 1.0, transfer, lambda: None, lambda: None)
            messages_before = len(gear.log)
            gear.call("doStep", 0.0, 2.0)
    error = failure.value
    assert error.__cause__ is None and error.__suppress_context__
    assert error.status == deck_coupling.FMI2_ERROR and "passes the stop time" in str(error)
    assert gear.log.since(messages_before, "gear") == error.messages, "the gear logged more after the failure"
    assert deck.status == 0


# ---- transient and steady state ------------------------------------------------------------------


def peak_rows(stdout: str) -> dict[str, tuple[float, str]]:
    """The printed peak table: label -> (whole run, settled text)."""
    lines = stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("largest magnitude"))
    rows = {}
    for line in lines[start + 1 :]:
        if "[" not in line or line.startswith("wrote"):
            break
        label, rest = line.split("]", 1)
        whole, settled = rest.split(None, 1)
        rows[label + "]"] = (float(whole), settled.strip())
    return rows


def test_coupling_reports_transient_and_steady_state_apart(tmp_path, flexgear_path, deck_path):
    child = run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--stop", "4", "--step", "0.02"))
    assert f"after settling (t >= {deck_coupling.DEFAULT_SETTLING_TIME:g} s)" in child.stdout
    rows = peak_rows(child.stdout)
    whole, settled = rows["tracking error control.error [deg]"]
    assert float(settled) * STEADY_BELOW_TRANSIENT < whole
    # The start-up error is the deck's initial roll (the gear starts level): about a degree.
    assert 0.5 < whole < 2.0
    whole, settled = rows["leg stress ratio [1]"]
    assert float(settled) < whole


def test_a_run_shorter_than_the_settling_time_says_so(tmp_path, flexgear_path, deck_path):
    child = run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--stop", "1", "--step", "0.05"))
    assert all(settled.startswith("n/a") for _, settled in peak_rows(child.stdout).values())


def test_landing_reports_the_touchdown_and_the_settled_gear_apart(tmp_path, landing_path, deck_path):
    child = run_example("deck_landing.py", *landing_args(tmp_path, landing_path, deck_path, "--stop", "1.5", "--step", "0.005"))
    rows = peak_rows(child.stdout)
    for label in ("foot normal force [N]", "leg stress ratio [1]"):
        whole, settled = rows[label]
        assert float(settled) < whole, label


# ---- CSV -----------------------------------------------------------------------------------------


def declared_units(fmu_path: Path) -> dict[str, str]:
    """Each variable's unit as the FMU's modelDescription.xml declares it (on the type element or
    on its declared type; "" for none), read with ElementTree, not with the example's code."""
    with zipfile.ZipFile(fmu_path) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    type_units = {t.get("name"): (t[0].get("unit") or "") for t in root.iter("SimpleType")}
    units = {}
    for variable in root.iter("ScalarVariable"):
        element = variable[0]
        units[variable.get("name")] = element.get("unit") or type_units.get(element.get("declaredType"), "") or ""
    return units


@pytest.mark.parametrize("example", ["coupling", "landing"])
def test_csv_headers_are_the_fmus_names_and_units(tmp_path, example, flexgear_path, landing_path, deck_path):
    if example == "coupling":
        gear_path = flexgear_path
        run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--stop", "0.5", "--step", "0.05"))
        recorded = ("time", *deck_coupling.DECK_RECORDED, *deck_coupling.GEAR_RECORDED)
    else:
        gear_path = landing_path
        run_example("deck_landing.py", *landing_args(tmp_path, landing_path, deck_path, "--stop", "0.3", "--step", "0.01"))
        recorded = ("time", *deck_landing.GEAR_RECORDED, *deck_landing.DECK_RECORDED)
    names, units, values = read_csv(tmp_path / "run.csv")
    assert tuple(names) == recorded
    gear_units, deck_units = declared_units(gear_path), declared_units(deck_path)
    expected = ["s"] + [gear_units[n] if n in gear_units else deck_units[n] for n in names[1:]]
    assert units == expected
    assert {"rad", "m"} <= set(units), "the units row must carry real units for this to prove anything"
    assert values.shape == (len(values), len(names)) and np.all(np.isfinite(values))


# ---- --set -----------------------------------------------------------------------------------------


def test_set_reaches_each_fmu_typed(tmp_path, flexgear_path, deck_path):
    """A Real and a Boolean of FlexGear and an Integer of DeckMotion: the gear held at a set
    initial roll for the whole run, and DeckMotion reports the Hs of the sea state set."""
    args = coupling_args(
        tmp_path, flexgear_path, deck_path, "--stop", "0.5", "--step", "0.05",
        "--set", "init.roll=0.01", "--set", "model.holdRoll=true", "--set", "seaState=3",
    )
    child = run_example("deck_coupling.py", *args)
    names, _, values = read_csv(tmp_path / "run.csv")
    assert np.all(values[:, names.index("fuselage.roll")] == 0.01)
    # The description line is read back from DeckMotion after initialization (sea state 6 has
    # Hs 5 m; docs/DECK.md's Bales table gives sea state 3 under 1.25 m).
    assert "sea state 3 (Hs " in child.stdout
    hs = float(child.stdout.split("sea state 3 (Hs ")[1].split(" m")[0])
    assert hs < 1.25


@pytest.mark.parametrize(
    ("assignment", "fragments"),
    [
        ("leg.lenght=0.3", ["leg.lenght is not a parameter of FlexGear or DeckMotion", "close matches: leg.length"]),
        ("leg.length=abc", ["FlexGear leg.length is a Real [m]: 'abc' is not a number"]),
        ("fuselage.roll=1", ["FlexGear fuselage.roll is an output variable, not a parameter"]),
        ("leg.length", ["expected NAME=VALUE, got 'leg.length'"]),
    ],
)
def test_set_refuses_unknown_names_and_bad_values(tmp_path, flexgear_path, deck_path, assignment, fragments):
    child = run_example("deck_coupling.py", *coupling_args(tmp_path, flexgear_path, deck_path, "--set", assignment), expect=USAGE_ERROR)
    assert "Traceback" not in child.stderr
    last = child.stderr.strip().splitlines()[-1]
    assert last.startswith("deck_coupling.py: error: argument --set: ")
    for fragment in fragments:
        assert fragment in last


@pytest.fixture(scope="module")
def descriptions(flexgear_path, deck_path):
    return {"gear": model_description(flexgear_path), "deck": model_description(deck_path)}


@pytest.mark.parametrize(
    ("name", "text", "role", "value"),
    [
        ("controller.lambda", "2.5", "gear", 2.5),  # Real
        ("reference.source", "1", "gear", 1),  # Integer
        ("model.nonlinear", "False", "gear", False),  # Boolean
        ("spectrum", "2", "deck", 2),  # an Integer code (JONSWAP), not an Enumeration
        ("DeckMotion.seed", "7", "deck", 7),  # a name qualified by the FMU's modelName
    ],
)
def test_values_are_routed_and_converted_by_the_variables_type(descriptions, name, text, role, value):
    routed = route_parameters([(name, text)], descriptions)
    (got,) = routed[role].values()
    assert got == value and type(got) is type(value)
    assert not routed["deck" if role == "gear" else "gear"]


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("reference.source", "1.5", "FlexGear reference.source is an Integer: '1.5' is not a whole number"),
        ("model.holdRoll", "maybe", "FlexGear model.holdRoll is a Boolean: 'maybe' is not true or false"),
        ("spectrum", "jonswap", "DeckMotion spectrum is an Integer: 'jonswap' is not a whole number"),
        ("gear.totalInertia", "1", "FlexGear gear.totalInertia is a calculatedParameter variable"),
    ],
)
def test_bad_values_are_refused_naming_the_variable(descriptions, name, text, message):
    with pytest.raises(ParameterError) as refused:
        route_parameters([(name, text)], descriptions)
    assert message in str(refused.value)


def test_an_enumeration_takes_an_item_name_or_its_value():
    """No shipped FMU declares an Enumeration (the OSP engines ignore them), but `--set` still
    converts one of another FMU: by item name or value, anything else refused with the items."""
    items = [SimpleNamespace(name="calm", value="1"), SimpleNamespace(name="rough", value="2")]
    variable = SimpleNamespace(type="Enumeration", name="sea", declaredType=SimpleNamespace(items=items))
    assert convert_value("Vessel", variable, "rough") == 2
    assert convert_value("Vessel", variable, "1") == 1
    with pytest.raises(ParameterError, match=r"Vessel sea is an Enumeration: '3' is none of calm \(1\), rough \(2\)"):
        convert_value("Vessel", variable, "3")


# ---- plots -------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def short_coupling(flexgear_path, deck_path):
    return run_master(flexgear_path, deck_path, stop_time=3.0, step_size=0.05)


@pytest.mark.parametrize(("file_name", "magic"), [("plot.png", b"\x89PNG"), ("plot.svg", b"<?xml"), ("plot.out", b"\x89PNG")])
def test_plot_format_follows_the_file_name(tmp_path, short_coupling, file_name, magic):
    """PNG unless the name says SVG (or PDF); an unknown suffix still gets a PNG."""
    path = deck_coupling.plot_coupling(short_coupling, tmp_path / file_name, deck_coupling.DEFAULT_SETTLING_TIME)
    assert path.read_bytes().startswith(magic)
    if file_name.endswith(".svg"):
        assert b"<svg" in path.read_bytes()[:2000] and b"matplotlib" in path.read_bytes()[:2000]


def test_plot_title_says_what_ran(short_coupling):
    """The title names the FMUs, the sea state, the step and the stop time."""
    for fragment in ("FlexGear.fmu on DeckMotion.fmu", "sea state 6", "step 0.05 s", "0 to 3 s", "60 steps"):
        assert fragment in short_coupling.description


def test_landing_plot_is_written(tmp_path, landing_path, deck_path):
    run = deck_landing.run_landing(landing_path, deck_path, stop_time=0.6, step_size=0.01)
    path = deck_landing.plot_landing(run, tmp_path / "landing.png", run.settled_from(deck_landing.DEFAULT_SETTLING_AFTER_TOUCHDOWN))
    assert path.read_bytes().startswith(b"\x89PNG")
