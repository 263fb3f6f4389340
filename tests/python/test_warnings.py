"""The validity warnings of the gear FMUs and the angle ranges, seen by fmpy (README "Validity
warnings and the nonlinear switch"; crates/fmi2-export/src/warning.rs, each FMU's src/validity.rs).

Each cause is logged once per instance with status fmi2Warning in category logStatusWarning,
with debug logging off (fmpy's default); the call that sent it returns fmi2Warning, every other
step fmi2OK; fmi2Reset re-arms it. The default runs warn of nothing.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2Error, fmi2OK, fmi2True, fmi2Warning

from fmu_harness import CapturedLog, Fmu, assert_error_logged, call_status, fresh_extraction, grid, locate_fmu

WARNING_CATEGORY = "logStatusWarning"
# The trial's finding: a 0.2 m initial deflection of the default 0.25 m leg.
LARGE_DEFLECTION = {"init.legR.q1": 0.2, "init.legR.q2": 0.0}
STRAIGHT_LEGS = {"init.legR.q1": 0.0, "init.legR.q2": 0.0, "init.legL.q1": 0.0, "init.legL.q2": 0.0}


def warnings(log: CapturedLog) -> list:
    """The fmi2Warning messages logged so far, each checked to be in logStatusWarning."""
    found = [r for r in log.records if r.status == fmi2Warning]
    for r in found:
        assert r.category == WARNING_CATEGORY, r
    return found


def cause(message: str) -> str:
    """The leg and kind a warning names, after the layer's prefix and without the time of a state
    inside the step ("legR yields")."""
    return message.split(": ")[1].split(" at t = ")[0]


def do_step(fmu, t_next: float) -> int:
    """One fmi2DoStep to `t_next`, returning its status (fmpy's `doStep` drops it)."""
    status = call_status(fmu.slave.fmi2DoStep, fmu.slave.component, fmu.time, t_next - fmu.time, fmi2True)
    fmu.time = t_next
    return status


def step_statuses(fmu, stop: float, step: float) -> list[int]:
    """Steps from the current point to `stop`; the status of every fmi2DoStep."""
    return [do_step(fmu, float(t_next)) for t_next in grid(fmu.time, stop, step)]


@pytest.fixture(scope="module")
def deck():
    path = locate_fmu("DeckMotion")
    unzipdir = fresh_extraction(path)
    yield Fmu(path, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.mark.parametrize("nonlinear", [True, False])
def test_the_default_flexgear_run_warns_of_nothing(flexgear, nonlinear):
    with flexgear.instance({"model.nonlinear": nonlinear}) as fmu:
        statuses = step_statuses(fmu, 20.0, 0.01)
        assert set(statuses) == {fmi2OK}
        assert warnings(fmu.log) == []


def test_the_default_landing_warns_of_nothing(landing):
    with landing.instance() as fmu:
        statuses = step_statuses(fmu, 5.0, 0.001)
        assert set(statuses) == {fmi2OK}
        assert warnings(fmu.log) == []


def test_a_large_initial_deflection_is_warned_once_and_the_run_goes_on(flexgear):
    with flexgear.instance(initialize=False) as fmu:
        fmu.enter_initialization_mode()
        for name, value in LARGE_DEFLECTION.items():
            fmu.set(name, value)
        assert call_status(fmu.slave.exitInitializationMode) == fmi2Warning
        (initial,) = warnings(fmu.log)
        assert initial.message.startswith("fmi2ExitInitializationMode at t = 0 s: legR leaves the range")
        assert "legR.tipDeflection = 200.0 mm is 0.800 of leg.length = 250.0 mm" in initial.message
        assert "beyond 0.1" in initial.message
        fmu.log.clear()
        out_of_range = 0
        statuses = []
        for t_next in grid(0.0, 1.0, 0.001):
            statuses.append(do_step(fmu, float(t_next)))
            out_of_range += abs(fmu.get("legR.tipDeflection")) / 0.25 > 0.1
        assert out_of_range > 100, "the deflection stays out of range for many steps"
        later = warnings(fmu.log)
        causes = [cause(r.message) for r in later]
        assert not any(c.startswith("legR leaves") for c in causes), "the initial cause is not repeated"
        assert "legR yields" in causes, "the released leg swings past yield (the trial's 1.88)"
        assert len(set(causes)) == len(causes), f"each cause once: {causes}"
        assert statuses.count(fmi2Warning) == len(later)
        assert statuses.count(fmi2OK) == len(statuses) - len(later)


def yield_strength_for_peak_ratio_2(gear, start_values: dict, stop: float, step: float, names) -> float:
    """Half the largest stress of a first run: the yield strength that makes it peak at ratio 2."""
    with gear.instance(start_values) as fmu:
        rows = fmu.run(grid(0.0, stop, step), names)
    return 0.5 * float(np.max(rows[:, 1:]))


@pytest.mark.parametrize(
    "model, start_values, stop, stress",
    [
        ("FlexGear", STRAIGHT_LEGS, 3.0, ["legR.rootStress", "legL.rootStress"]),
        ("FlexGearLanding", {}, 5.0, ["legR.maxStress", "legL.maxStress"]),
    ],
)
def test_a_yielding_leg_is_warned_once_per_leg_and_reset_rearms_it(flexgear, landing, model, start_values, stop, stress):
    gear = {"FlexGear": flexgear, "FlexGearLanding": landing}[model]
    weak = dict(start_values)
    weak["leg.yieldStrength"] = yield_strength_for_peak_ratio_2(gear, start_values, stop, 0.001, stress)
    with gear.instance(weak) as fmu:
        rows = fmu.run(grid(0.0, stop, 0.001), ["legR.stressRatio", "legL.stressRatio"])
        past = (rows[:, 1:] > 1.0).sum(axis=0)
        assert (past > 10).all(), f"both legs past yield at many steps: {past}"
        first = warnings(fmu.log)
        assert sorted(cause(r.message) for r in first) == ["legL yields", "legR yields"]
        for r in first:
            assert r.message.startswith("fmi2DoStep at t = ")
            assert "stressRatio = 1." in r.message and "> 1" in r.message
            assert "model no longer holds" in r.message
        # fmi2Reset re-arms both causes (the start values are set again after it).
        fmu.slave.reset()
        fmu.log.clear()
        fmu.initialize(weak)
        fmu.run(grid(0.0, stop, 0.001), ["legR.stressRatio"])
        assert [r.message for r in warnings(fmu.log)] == [r.message for r in first]


def test_simulate_fmu_reports_the_trial_case_once(flexgear_path):
    """fmpy's one-call path, debug logging off, a logger callback: the two causes of the trial's
    large initial deflection each reach the user once over 2 s of 1 ms steps."""
    received = []

    def logger(_component, _instance, status, category, message):
        received.append((status, category.decode(), message.decode()))

    result = simulate_fmu(
        str(flexgear_path),
        stop_time=2.0,
        output_interval=0.001,
        start_values=LARGE_DEFLECTION,
        logger=logger,
        output=["legR.tipDeflection"],
    )
    assert len(result) > 1000, "the run completed"
    warned = [(c, m) for s, c, m in received if s == fmi2Warning]
    assert all(c == WARNING_CATEGORY for c, _ in warned)
    causes = [cause(m) for _, m in warned]
    assert causes.count("legR leaves the range of the Ritz beam model") == 1
    assert causes.count("legR yields") == 1
    assert len(set(causes)) == len(causes), causes


@pytest.mark.parametrize("heading", [400.0, -7.0])
def test_a_heading_beyond_one_turn_is_refused_with_its_rule_and_value(deck, heading):
    with deck.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.setReal, [deck.vr("heading")], [heading]) == fmi2Error
        bound = "<= 6.283185307179586" if heading > 0 else ">= -6.283185307179586"
        assert_error_logged(fmu.log, "heading", bound, f"got {heading:g}")
    variable = deck.variable("heading")
    assert (float(variable.min), float(variable.max)) == (-2 * np.pi, 2 * np.pi)
    assert "[-2 pi, 2 pi]" in variable.description


@pytest.mark.parametrize("name", ["init.roll", "leg.attachAngle", "leg.splayAngle", "reference.amplitude"])
def test_gear_angles_beyond_half_a_turn_are_refused(gear_fmu, name):
    variable = gear_fmu.variable(name)
    assert (float(variable.min), float(variable.max)) == (-np.pi, np.pi)
    assert "[-pi, pi]" in variable.description
    with gear_fmu.instance(initialize=False) as fmu:
        assert call_status(fmu.slave.setReal, [variable.valueReference], [10.0]) == fmi2Error
        assert_error_logged(fmu.log, name, "<= 3.141592653589793", "got 10")
