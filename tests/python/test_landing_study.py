"""The landing study of issue 10 (`examples/landing_study.py`).

Two groups:

- the parts that need no landing model: the Sobol design, the deck half of the master against
  DeckMotion.fmu (signs, Hermite interpolation against DeckMotion sampled every step, a
  refused sea state recorded), the result directory (manifest check, atomic chunks, resume
  bookkeeping), the success rule, the summary and the figures from a synthetic table, and the
  command line's errors;
- small studies with FlexGearLanding.fmu on a two-worker local Dask cluster: rows and
  metrics, active against passive, the same table from 1 and 2 workers and other chunk sizes,
  a forced failure, resume after an interruption, a worker killed mid-study.

The second group skips only while build-fmu does not know FlexGearLanding yet (issue 9); once
it is registered, a missing FMU fails like every other FMU of this suite.
"""

from __future__ import annotations

import json
import math
import os
import signal
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT / "examples"))

import landing_study as ls  # noqa: E402
from fmu_harness import fresh_extraction, locate_fmu  # noqa: E402

# ---- tolerances and thresholds, each with its reason ------------------------------------------

# Hermite interpolation of DeckMotion's 10 ms record onto the 1 ms gear points, relative to the
# range of each signal. Measured: values within 5e-8 and derivatives within 5e-6 in sea states
# 4-6 (the error is O(h^4) for values, O(h^3) for their derivatives); the bounds leave 20x.
INTERPOLATION_VALUE_TOLERANCE = 1e-6
INTERPOLATION_RATE_TOLERANCE = 1e-4
# At the deck's own points the interpolant is the FMU's value: only rounding differs.
NODE_TOLERANCE = 1e-12
# The Taylor form of a Hermite cubic against its basis form: the same polynomial, rounding of
# the coefficients (divided by H and H^2 with H = 10 ms) relative to each signal's range.
CUBIC_ROUNDING = 1e-9
# Gear points of the deck-interpolation checks (10 per deck step).
FINE_STEP = 1e-3
# The design's columns are Sobol points: each sea state of three must get close to a third of
# 64 samples (a scrambled Sobol sequence puts exactly 1/3 +- one point per 2^m in each level
# cut from one coordinate; 4 points of slack).
LEVEL_SLACK = 4
# Plausible metrics of a 20 kg UAV landing at 0.2-1 m/s on its compliant gear (LANDING.md §8:
# the default 0.5 m/s landing peaks at about 430 N and a stress ratio of about 0.3).
PLAUSIBLE_FORCE = (20.0, 20000.0)  # N: above a tenth of the weight, below 100 g of impact
PLAUSIBLE_STRESS = (0.01, 5.0)
# The belt controller levels the fuselage to about 11 % of a ±5° deck roll (LANDING.md §4); the
# active gear must at least halve the passive gear's median largest roll error.
ACTIVE_ROLL_GAIN = 0.5
# And be better on most individual landings (same sample, same deck).
ACTIVE_BETTER_FRACTION = 0.75
# landing.maxRollError includes the touchdown, where both gears still have the initial roll;
# the belt's first push may overshoot it a little (a tenth of a degree allowed).
ROLL_TRANSIENT_MARGIN = math.radians(0.1)

# A small study: 24 runs of 5 s, about 15-25 s of CPU (0.6-1 s a run on a moving deck).
SMALL_LANDINGS = 12
SMALL_CHUNK = 3
# The bookkeeping tests (workers, chunks, resume, killed worker) compare whole tables, not
# physics: 8 landings of 3 s (2 s of settling and 1 s measured) keep them cheap.
SHORT = dict(landings=8, seed=5, stop_time=3.0)
SHORT_CHUNK = 2


def _gear_registered() -> bool:
    registry = REPO_ROOT / "build-fmu" / "src" / "registry.rs"
    return registry.exists() and "FlexGearLanding" in registry.read_text()


needs_gear = pytest.mark.skipif(
    not _gear_registered(),
    reason="FlexGearLanding.fmu does not exist yet: build-fmu does not register it (issue 9)",
)


@pytest.fixture(scope="module")
def deck_dir():
    path = fresh_extraction(locate_fmu("DeckMotion"))
    yield path
    import shutil

    shutil.rmtree(path, ignore_errors=True)


@pytest.fixture(scope="module")
def deck_only(deck_dir):
    """The deck half of the master at the study's deck step (10 ms), with gear points every
    FINE_STEP so that the interpolation between deck points is seen."""
    master = ls.Master(None, deck_dir, ls.Settings(step=FINE_STEP))
    yield master
    master.close()


# ---- design ----------------------------------------------------------------------------------


def test_design_covers_the_issue_ranges_and_is_seeded():
    frame = ls.design(64, seed=7)
    assert list(frame.columns) == list(ls.DESIGN_COLUMNS)
    assert frame["landing"].tolist() == list(range(64))
    assert set(frame["sea_state"]) == {4, 5, 6}
    for state in (4, 5, 6):
        assert abs((frame["sea_state"] == state).sum() - 64 / 3) <= LEVEL_SLACK
    assert frame["sea_seed"].between(1, ls.SEA_SEEDS).all()
    assert frame["time_offset"].between(0.0, ls.RECORD_LENGTH - ls.STOP_TIME).all()
    assert frame["sink_rate"].between(0.2, 1.0).all()
    assert frame["lateral_velocity"].between(-0.3, 0.3).all()
    assert frame["initial_roll"].between(-math.radians(5), math.radians(5)).all()
    # Spread over the ranges, not clustered: every quarter of each continuous range is hit.
    for column, (lo, hi) in (("sink_rate", ls.SINK_RATE), ("lateral_velocity", ls.LATERAL_VELOCITY)):
        quarters = np.floor(4 * (frame[column] - lo) / (hi - lo)).clip(0, 3)
        assert set(quarters) == {0, 1, 2, 3}
    pd.testing.assert_frame_equal(frame, ls.design(64, seed=7))
    assert not ls.design(64, seed=8)[["sink_rate", "time_offset"]].equals(frame[["sink_rate", "time_offset"]])


def test_a_longer_study_extends_a_shorter_one():
    """Row i depends on the seed and i only (the study's tables are keyed by the sample index)."""
    pd.testing.assert_frame_equal(ls.design(10, 3), ls.design(1000, 3).iloc[:10])


# ---- the deck half of the master ---------------------------------------------------------------


def test_deck_inputs_carry_the_frame_signs(deck_only):
    """At the deck's own points the gear inputs are DeckMotion's outputs with DECK.md §1's signs."""
    deck_only.record_deck(6, 2, 300.0)
    every = round(deck_only.settings.deck_step / deck_only.settings.step)
    at_nodes = deck_only.gear_values[::every]
    names = [d for d, _, _ in ls.DECK_TO_GEAR]
    raw = deck_only.deck_values
    assert np.abs(raw).max() > 0  # a moving deck
    expected = {"deck.x": raw[:, names.index("sway")], "deck.y": -raw[:, names.index("heave")],
                "deck.roll": -raw[:, names.index("roll")], "deck.rollRate": -raw[:, names.index("rollRate")]}
    gear_names = [g for _, g, _ in ls.DECK_TO_GEAR]
    for name, values in expected.items():
        np.testing.assert_allclose(at_nodes[:, gear_names.index(name)], values, rtol=0, atol=NODE_TOLERANCE)
    # The derivative of deck.roll is deck.rollRate (DeckMotion's exact output derivatives).
    np.testing.assert_allclose(deck_only.gear_rates[::every, gear_names.index("deck.roll")],
                               at_nodes[:, gear_names.index("deck.rollRate")], rtol=0, atol=NODE_TOLERANCE)


def test_the_gear_receives_the_interpolating_cubic_itself(deck_only):
    """The Taylor cubics handed to the gear at the deck points (values and derivatives of orders
    1-3) are the Hermite interpolants: evaluated at every fine point, they give the master's
    interpolated deck, value and rate."""
    deck_only.record_deck(5, 3, 600.0)
    n, every = deck_only.n_in, deck_only.every
    tau = np.asarray(deck_only.times[:-1]) - np.repeat(deck_only.deck_times[:-1], every)
    knot = np.arange(len(tau)) // every
    d1, d2, d3 = (deck_only.knot_derivatives[knot, k * n:(k + 1) * n] for k in range(ls.CUBIC_ORDERS))
    tau = tau[:, None]
    value = deck_only.knot_values[knot] + tau * (d1 + tau * (d2 / 2 + tau * d3 / 6))
    rate = d1 + tau * (d2 + tau * d3 / 2)
    span = np.abs(deck_only.gear_values).max(axis=0)
    rate_span = np.abs(deck_only.gear_rates).max(axis=0)
    assert (np.abs(value - deck_only.gear_values[:-1]).max(axis=0) <= CUBIC_ROUNDING * span).all()
    assert (np.abs(rate - deck_only.gear_rates[:-1]).max(axis=0) <= CUBIC_ROUNDING * rate_span).all()


@pytest.mark.parametrize("sea_state", [4, 6])
def test_interpolated_deck_matches_deckmotion_every_step(deck_dir, deck_only, sea_state):
    direct = ls.Master(None, deck_dir, ls.Settings(step=FINE_STEP, deck_step=FINE_STEP))
    try:
        for master in (direct, deck_only):
            master.record_deck(sea_state, 5, 1234.5)
        span = np.abs(direct.gear_values).max(axis=0)
        rate_span = np.abs(direct.gear_rates).max(axis=0)
        assert (np.abs(deck_only.gear_values - direct.gear_values).max(axis=0) <= INTERPOLATION_VALUE_TOLERANCE * span).all()
        assert (np.abs(deck_only.gear_rates - direct.gear_rates).max(axis=0) <= INTERPOLATION_RATE_TOLERANCE * rate_span).all()
    finally:
        direct.close()


def test_deck_window_depends_on_the_sample_only(deck_dir, deck_only):
    """The record of a sample is the same from a reused instance and from a new one."""
    deck_only.record_deck(5, 9, 42.0)
    deck_only.record_deck(4, 1, 900.0)
    reused = deck_only.knot_values.copy(), deck_only.knot_derivatives.copy()
    fresh = ls.Master(None, deck_dir, deck_only.settings)
    try:
        fresh.record_deck(4, 1, 900.0)
        np.testing.assert_array_equal(fresh.knot_values, reused[0])
        np.testing.assert_array_equal(fresh.knot_derivatives, reused[1])
    finally:
        fresh.close()


def test_refused_sea_state_is_reported_with_the_fmu_message(deck_dir):
    master = ls.Master(None, deck_dir, ls.Settings())
    try:
        with pytest.raises(ls.coupling.FmuCallFailed) as failure:
            master.record_deck(9, 1, 0.0)
        assert failure.value.status >= ls.FMI2_DISCARD
        assert "DeckMotion" in str(failure.value) and "seaState" in str(failure.value)
        master.deck.recover(failure.value.status)
        master.record_deck(5, 1, 0.0)  # the study goes on with a fresh instance
        assert np.abs(master.gear_values).max() > 0
    finally:
        master.close()


@needs_gear
def test_each_instance_reports_its_own_messages(deck_dir):
    """fmpy keeps one Python logger per process: with the gear instantiated after the deck (as
    in every worker), the deck's refusal still carries the deck's message, and the gear's
    refusal its own."""
    gear_dir = fresh_extraction(locate_fmu(ls.GEAR_MODEL))
    master = ls.Master(gear_dir, deck_dir, ls.Settings())
    try:
        with pytest.raises(ls.coupling.FmuCallFailed) as deck_failure:
            master.record_deck(9, 1, 0.0)
        assert "seaState" in str(deck_failure.value)
        master.deck.recover(deck_failure.value.status)
        master.record_deck(5, 1, 0.0)
        row = master.fly(True, {"sink_rate": 0.5, "lateral_velocity": 0.0, "initial_roll": 0.0},
                         {"friction.coulomb": 10.0})
        assert row["status"] != "ok" and "friction" in row["message"], row
        assert "seaState" not in row["message"]
    finally:
        master.close()
        import shutil

        shutil.rmtree(gear_dir, ignore_errors=True)


# ---- result directory ---------------------------------------------------------------------------


def test_directory_refuses_other_settings(tmp_path):
    settings = ls.Settings(landings=10, seed=1, chunk=3)
    ls.prepare_directory(tmp_path, ls.manifest(settings, "abc"))
    ls.prepare_directory(tmp_path, ls.manifest(settings, "abc"))  # the same study: fine
    with pytest.raises(ls.StudyError, match=r"different settings \(seed: 1 there, 2 now\)"):
        ls.prepare_directory(tmp_path, ls.manifest(ls.Settings(landings=10, seed=2, chunk=3), "abc"))
    with pytest.raises(ls.StudyError, match="fmus"):
        ls.prepare_directory(tmp_path, ls.manifest(settings, "other FMUs"))
    with_extras = tmp_path / "with-extras"
    ls.prepare_directory(with_extras, {**ls.manifest(settings, "abc"), "extras": {"2": {"fuselage.mass": -1.0}}})
    with pytest.raises(ls.StudyError, match="extras"):  # a key the new settings lack counts too
        ls.prepare_directory(with_extras, ls.manifest(settings, "abc"))
    assert json.loads((tmp_path / "study.json").read_text())["seed"] == 1


def _synthetic_table(settings: ls.Settings, seed: int = 0) -> pd.DataFrame:
    """A result table shaped like the study's (random metrics, for the bookkeeping and plots)."""
    rng = np.random.default_rng(seed)
    rows = []
    for sample in ls.design(settings.landings, settings.seed).to_dict("records"):
        for active in (True, False):
            scale = 0.2 if active else 1.0
            rows.append({**sample, "active": active, "status": "ok", "message": "",
                         "touchdown_time": rng.uniform(0.05, 1.0),
                         "max_stress_ratio": rng.uniform(0.2, 1.2) * (0.6 + 0.5 * sample["sink_rate"]),
                         "max_normal_force": rng.uniform(200, 900),
                         "max_slide": rng.exponential(0.03) * (sample["sea_state"] - 3),
                         "max_roll_error": scale * rng.uniform(0.01, 0.1),
                         "tipped_over": bool(rng.uniform() < 0.02)})
    rows[3].update(status="error", message="FlexGearLanding: fmi2DoStep at t = 1.000 s returned fmi2Error",
                   touchdown_time=math.nan, max_stress_ratio=math.nan, max_normal_force=math.nan,
                   max_slide=math.nan, max_roll_error=math.nan, tipped_over=False)
    return ls.result_frame(rows)


def test_chunks_are_found_complete_or_redone(tmp_path):
    settings = ls.Settings(landings=10, chunk=4)  # chunks of 4, 4, 2 landings
    (tmp_path / "chunks").mkdir()
    table = _synthetic_table(settings)
    for index in (0, 2):
        ls.write_chunk(tmp_path, index, table[table["landing"].isin(list(settings.chunk_range(index)))])
    assert ls.finished_chunks(tmp_path, settings) == {0, 2}
    assert not list((tmp_path / "chunks").glob(".*"))  # no temporary left behind
    # A damaged file and one with missing rows are redone.
    ls.chunk_path(tmp_path, 0).write_bytes(b"not parquet")
    ls.write_chunk(tmp_path, 1, table[table["landing"] == 4])
    assert ls.finished_chunks(tmp_path, settings) == {2}


def test_success_needs_every_criterion():
    base = {"status": "ok", "touchdown_time": 0.1, "tipped_over": False, "max_stress_ratio": 0.5, "max_slide": 0.01}
    cases = [
        (base, True),
        ({**base, "status": "discard"}, False),
        ({**base, "touchdown_time": -1.0}, False),
        ({**base, "tipped_over": True}, False),
        ({**base, "max_stress_ratio": 1.0}, False),
        ({**base, "max_slide": 0.1}, False),
        ({**base, "max_slide": 0.099}, True),
    ]
    frame = pd.DataFrame([c for c, _ in cases])
    assert ls.success(frame, max_slide=0.1).tolist() == [expected for _, expected in cases]


def test_summary_and_figures_from_a_synthetic_table(tmp_path):
    settings = ls.Settings(landings=60)
    table = _synthetic_table(settings)
    table["success"] = ls.success(table, 0.1)
    frame = ls.summary(table, 0.1)
    assert set(frame["gear"]) == {"active", "passive"}
    overall = frame[(frame["sea_state"] == "all") & (frame["gear"] == "active")].iloc[0]
    active = table[table["active"]]
    assert overall["runs"] == 60 and overall["failed_runs"] == int((active["status"] != "ok").sum())
    assert overall["success_rate"] == pytest.approx(active["success"].mean())
    assert overall["roll_error_median_deg"] == pytest.approx(math.degrees(active["max_roll_error"].median()))
    for state in (4, 5, 6):
        row = frame[(frame["sea_state"] == state) & (frame["gear"] == "passive")].iloc[0]
        assert row["runs"] == ((table["sea_state"] == state) & ~table["active"]).sum()
    ls.plot_success(table, tmp_path / "success.png", 0.1)
    ls.plot_distributions(table, tmp_path / "distributions.png", 0.1)
    t = np.linspace(0, 5, 51)
    record = {"time": t, "deck.roll": 0.05 * np.sin(t)}
    for active in (True, False):
        record[active] = {"fuselage.roll": 0.01 * np.sin(t), "legR.stressRatio": 0.3 + 0 * t, "legL.stressRatio": 0.2 + 0 * t,
                          "footR.normalForce": 100 + 0 * t, "footL.normalForce": 90 + 0 * t, "landing.maxSlide": 0.001 * t,
                          "fuselage.deckClearance": 0.1 + 0 * t}
    ls.plot_history(record, ls.design(1, 1).iloc[0].to_dict(), tmp_path / "history.png")
    for name in ("success.png", "distributions.png", "history.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ---- command line -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--landings", "0"], "--landings: must be >= 1"),
        (["--chunk", "many"], "--chunk: must be a whole number"),
        (["--seed", "-3"], "--seed: must be >= 0"),
        (["--max-slide", "-0.1"], "--max-slide: must be > 0"),
        (["--deck-step", "0.0015"], "deck step must be a whole number of steps"),
        (["--scheduler", "tcp://127.0.0.1:8786", "--workers", "2"], "with --scheduler the cluster's own workers"),
    ],
)
def test_bad_arguments_give_a_clear_error(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_:
        ls.parse_args(argv)
    assert exit_.value.code == 2
    assert message in capsys.readouterr().err


def test_defaults_of_the_issue():
    args = ls.parse_args([])
    assert (args.landings, args.seed, args.workers, args.chunk, args.max_slide) == (1000, 1, None, ls.DEFAULT_CHUNK, 0.1)
    assert args.out == REPO_ROOT / "target" / "study"


# ---- studies with FlexGearLanding.fmu -----------------------------------------------------------


@pytest.fixture(scope="module")
def fmus():
    return {model: locate_fmu(model).read_bytes() for model in (ls.GEAR_MODEL, ls.DECK_MODEL)}


def _cluster(workers: int):
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0")
    return cluster, Client(cluster)


@pytest.fixture(scope="module")
def two_workers():
    cluster, client = _cluster(2)
    yield client
    client.close()
    cluster.close()


@pytest.fixture(scope="module")
def small_study(tmp_path_factory, two_workers, fmus):
    settings = ls.Settings(landings=SMALL_LANDINGS, seed=11, chunk=SMALL_CHUNK)
    return ls.run_study(settings, tmp_path_factory.mktemp("small"), client=two_workers, fmus=fmus, progress=False)


@needs_gear
def test_small_study_rows_columns_and_metrics(small_study):
    table = small_study.table
    assert list(table.columns) == list(ls.RESULT_COLUMNS)
    assert len(table) == 2 * SMALL_LANDINGS
    assert table.groupby("landing")["active"].apply(sorted).tolist() == [[False, True]] * SMALL_LANDINGS
    assert (table["status"] == "ok").all(), table[table["status"] != "ok"][["landing", "message"]]
    landed = table[table["touchdown_time"] >= 0]
    assert len(landed) >= SMALL_LANDINGS  # most runs touch down within 5 s
    assert landed["touchdown_time"].between(0.0, ls.STOP_TIME).all()
    assert landed["max_normal_force"].between(*PLAUSIBLE_FORCE).all()
    assert landed["max_stress_ratio"].between(*PLAUSIBLE_STRESS).all()
    assert (landed["max_slide"] >= 0).all() and (landed["max_roll_error"] >= 0).all()
    assert (table["success"] == ls.success(table, ls.DEFAULT_MAX_SLIDE)).all()
    # Every design column is the sample's.
    pd.testing.assert_frame_equal(
        table[~table["active"]][list(ls.DESIGN_COLUMNS)].reset_index(drop=True), ls.design(SMALL_LANDINGS, 11)
    )


@needs_gear
def test_active_gear_beats_passive_on_roll_error(small_study):
    table = small_study.table
    ok = table[table["status"] == "ok"]
    active = ok[ok["active"]].set_index("landing")
    passive = ok[~ok["active"]].set_index("landing").reindex(active.index)
    # Settled on the deck, the controller holds the fuselage level; the passive gear follows the deck.
    assert active["settled_roll_error"].median() < ACTIVE_ROLL_GAIN * passive["settled_roll_error"].median()
    assert (active["settled_roll_error"] < passive["settled_roll_error"]).mean() >= ACTIVE_BETTER_FRACTION
    # From touchdown on, the largest error starts at the initial roll for both gears: the
    # active gear is never worse by more than its first transient allows.
    assert (active["max_roll_error"] <= passive["max_roll_error"] + ROLL_TRANSIENT_MARGIN).all()
    assert active["max_roll_error"].mean() < passive["max_roll_error"].mean()


@pytest.fixture(scope="module")
def short_study(tmp_path_factory, two_workers, fmus):
    settings = ls.Settings(chunk=SHORT_CHUNK, **SHORT)
    return ls.run_study(settings, tmp_path_factory.mktemp("short"), client=two_workers, fmus=fmus, progress=False)


@needs_gear
def test_same_table_whatever_workers_and_chunks(tmp_path, short_study, two_workers, fmus):
    assert (short_study.table["status"] == "ok").all()
    cluster, one_worker = _cluster(1)
    try:
        single = ls.run_study(ls.Settings(chunk=3, **SHORT), tmp_path / "one", client=one_worker, fmus=fmus, progress=False)
    finally:
        one_worker.close()
        cluster.close()
    pd.testing.assert_frame_equal(single.table, short_study.table)
    bigger = ls.run_study(ls.Settings(chunk=5, **SHORT), tmp_path / "two", client=two_workers, fmus=fmus, progress=False)
    pd.testing.assert_frame_equal(bigger.table, short_study.table)


@needs_gear
def test_forced_failures_are_recorded_not_lost(tmp_path, two_workers, fmus):
    """An invalid gear parameter and a sea state DeckMotion refuses: their rows say why, and
    the landings after them (same instances, reset or made anew) run normally."""
    settings = ls.Settings(landings=6, seed=3, chunk=6)
    extras = {2: {"fuselage.mass": -1.0}, 4: {"sea_state": 9}}
    table = ls.run_study(settings, tmp_path, client=two_workers, fmus=fmus, progress=False, extras=extras).table
    assert len(table) == 12
    gear_failure = table[table["landing"] == 2]
    assert (gear_failure["status"] == "error").all()
    assert gear_failure["message"].str.contains("FlexGearLanding").all()
    deck_failure = table[table["landing"] == 4]
    assert (deck_failure["status"] == "error").all() and (deck_failure["sea_state"] == 9).all()
    assert deck_failure["message"].str.contains("DeckMotion").all()
    failed = table["landing"].isin([2, 4])
    assert not table[failed]["success"].any() and table[failed]["max_stress_ratio"].isna().all()
    assert (table[~failed]["status"] == "ok").all()


class _Interrupt(Exception):
    pass


@needs_gear
def test_resume_after_interruption_gives_the_same_table(tmp_path, short_study, two_workers, fmus):
    settings = ls.Settings(chunk=SHORT_CHUNK, **SHORT)
    seen = []

    def stop_after_one(index):
        seen.append(index)
        raise _Interrupt

    with pytest.raises(_Interrupt):
        ls.run_study(settings, tmp_path, client=two_workers, fmus=fmus, progress=False, on_chunk=stop_after_one)
    assert ls.finished_chunks(tmp_path, settings) == set(seen)
    assert not (tmp_path / "landings.parquet").exists()
    resumed = ls.run_study(settings, tmp_path, client=two_workers, fmus=fmus, progress=False)
    assert resumed.skipped_landings == SHORT_CHUNK
    pd.testing.assert_frame_equal(resumed.table, short_study.table)
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "landings.parquet"), short_study.table)
    with pytest.raises(ls.StudyError, match="different settings"):
        ls.run_study(ls.Settings(chunk=SHORT_CHUNK, **{**SHORT, "seed": 6}), tmp_path, client=two_workers, fmus=fmus,
                     progress=False)


@needs_gear
def test_killed_worker_costs_only_its_chunk(tmp_path, short_study, two_workers, fmus):
    """SIGKILL to a busy worker: Dask reruns its chunk (the nanny restarts the worker, which
    gets the FMUs again from the plugin) and the table is complete and the same."""
    client = two_workers
    settings = ls.Settings(chunk=SHORT_CHUNK, **SHORT)
    killed = []

    def kill_one(_index):
        if not killed:
            busy = client.processing()
            pid_of = client.run(os.getpid)
            victims = [pid_of[w] for w, tasks in busy.items() if tasks] or list(pid_of.values())
            os.kill(victims[0], signal.SIGKILL)
            killed.append(victims[0])

    result = ls.run_study(settings, tmp_path, client=client, fmus=fmus, progress=False, on_chunk=kill_one)
    assert killed
    assert killed[0] not in client.run(os.getpid).values()  # that process is gone
    pd.testing.assert_frame_equal(result.table, short_study.table)


def test_the_worst_landing_is_recorded_at_1_ms_where_the_deck_step_allows():
    assert ls.recording_settings(ls.Settings()).step == ls.RECORD_STEP
    assert ls.recording_settings(ls.Settings()).deck_step == ls.DECK_STEP
    odd = ls.Settings(step=0.0015, deck_step=0.0015)
    assert ls.recording_settings(odd) == odd
