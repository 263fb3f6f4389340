"""The default experiment and the invariants of docs/MODEL.md §5, run through fmpy's simulate_fmu."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

import closed_forms as cf
from spec_tables import DEFAULTS, OUTPUTS

P = cf.Parameters()
A, F = DEFAULTS["reference.amplitude"], DEFAULTS["reference.frequency"]
LAMBDA, KD = DEFAULTS["controller.lambda"], DEFAULTS["controller.kd"]
Q0 = {
    "R": np.array([DEFAULTS["init.legR.q1"], DEFAULTS["init.legR.q2"]]),
    "L": np.array([DEFAULTS["init.legL.q1"], DEFAULTS["init.legL.q2"]]),
}
ZERO_RATES = {"R": np.zeros(2), "L": np.zeros(2)}

# Outputs at t = 0 are closed forms of the start values: only rounding differs.
INITIAL_REL_TOL = 1e-12
# After the initial reference-rate mismatch (peak 7.2 mrad) the rigid error dynamics decay at
# λ = 4/s (< 5 µrad left at 2 s); the legs' gravity torque (< 0.8 mN·m) adds at most
# e = τ/(K_D λ) < 40 µrad. An independent RK4 integration of docs/MODEL.md §5-§6 gives 6.9 µrad.
TRACKING_ERROR_AFTER_2S = 1e-4
# The rigid closed form of the start-up error omits the legs' coupling and gravity torques; in an
# independent RK4 integration of docs/MODEL.md §5-§6 they change the peak by 0.03 %.
PEAK_ERROR_REL_TOL = 0.01
# The reference is evaluated in closed form: a sin(2πft) up to rounding of t.
REFERENCE_ABS_TOL = 1e-12
# The energy balance is integrated from the 1 kHz output samples by the trapezoid rule, from
# BALANCE_START on: the second leg mode (311 Hz, 3 samples a period, beyond any quadrature of the
# samples) is damped with ζ₂ = ζ·ω₂/ω₁ ≈ 0.1 (e-folding 5 ms) and gone by then. After it, the
# quadrature error on an independent RK4 integration of docs/MODEL.md is 1.4e-4 of ∫|P| dt.
BALANCE_START = 0.1
ENERGY_BALANCE_REL_TOL = 1e-3
# Conserved quantities over 2 s (≈ 63 leg periods): bounded by the solver's relative tolerance
# (solver.relativeTolerance = 1e-8); the measured drift is 6e-12, a wrong term in the equations of
# motion drifts by more than 1e-4.
CONSERVATION_REL_TOL = 1e-8

STRESS_RATIO_REL_TOL = 1e-12  # stressRatio is rootStress/(σ_y/S.F.): one division.


@pytest.fixture(scope="module")
def default_run(flexgear_path, flexgear):
    """The default experiment (0-20 s, 1 ms communication steps), all contract outputs.

    The step is passed explicitly: simulate_fmu would double the default experiment's stepSize
    until at most 1000 intervals remain.
    """
    step = float(flexgear.description.defaultExperiment.stepSize)
    return simulate_fmu(str(flexgear_path), output_interval=step, output=OUTPUTS)


def leg_rates(run, leg: str) -> np.ndarray:
    return np.column_stack([run[f"leg{leg}.q1Rate"], run[f"leg{leg}.q2Rate"]])


def test_default_experiment_covers_20_s_at_1_ms(default_run):
    t = default_run["time"]
    assert len(t) == 20001
    assert t[0] == 0.0 and math.isclose(t[-1], 20.0, rel_tol=1e-12)


def test_initial_outputs_match_closed_forms(default_run):
    x0 = cf.State(roll=0.0, roll_rate=0.0, q=Q0, q_rate=ZERO_RATES)
    first = default_run[0]
    expected = {
        "legR.q1": Q0["R"][0],
        "legL.q2": Q0["L"][1],
        "legR.tipDeflection": Q0["R"].sum(),
        "legL.tipDeflection": Q0["L"].sum(),
        "legR.tipSlope": (2 * Q0["R"][0] + 3 * Q0["R"][1]) / P.leg_length,
        "legR.rootMoment": 2 * P.youngs_modulus * P.second_moment * Q0["R"][0] / P.leg_length**2,
        "legR.rootStress": cf.root_stress(P, Q0["R"]),
        "legL.rootStress": cf.root_stress(P, Q0["L"]),
        "energy.kinetic": 0.0,
        "energy.potential": cf.potential_energy(P, x0),
        "energy.total": cf.kinetic_energy(P, x0) + cf.potential_energy(P, x0),
        "angularMomentum": 0.0,
    }
    wrong = {
        name: (float(first[name]), value)
        for name, value in expected.items()
        if not math.isclose(first[name], value, rel_tol=INITIAL_REL_TOL, abs_tol=1e-15)
    }
    assert wrong == {}
    # docs/MODEL.md §8 states the figures: 34.2 MPa root stress, stress ratio 0.0292.
    assert math.isclose(first["legR.rootStress"], 34.2e6, rel_tol=1e-3)
    assert math.isclose(first["legR.stressRatio"], 0.0292, rel_tol=2e-3)


def test_reference_is_the_sinusoid(default_run):
    t = default_run["time"]
    w = 2 * math.pi * F
    assert np.max(np.abs(default_run["reference.roll"] - A * np.sin(w * t))) < REFERENCE_ABS_TOL
    assert np.max(np.abs(default_run["reference.rollRate"] - A * w * np.cos(w * t))) < REFERENCE_ABS_TOL
    error = default_run["fuselage.roll"] - default_run["reference.roll"]
    assert np.max(np.abs(default_run["control.error"] - error)) < REFERENCE_ABS_TOL


def test_tracking_error_settles(default_run):
    after = default_run["time"] >= 2.0
    worst = np.max(np.abs(default_run["control.error"][after]))
    assert worst < TRACKING_ERROR_AFTER_2S


def test_start_up_error_matches_rigid_closed_form(default_run):
    """e(t) = s0 (e^{-λt} − e^{-kt})/(k − λ), k = K_D/J, s0 = −a·2πf (rigid hub, docs/MODEL.md §6)."""
    t = default_run["time"]
    early = t <= 1.0
    k = KD / P.controller_inertia
    s0 = -A * 2 * math.pi * F
    rigid = s0 * (np.exp(-LAMBDA * t[early]) - np.exp(-k * t[early])) / (k - LAMBDA)
    peak_expected = np.max(np.abs(rigid))
    peak = np.max(np.abs(default_run["control.error"][early]))
    assert math.isclose(peak, peak_expected, rel_tol=PEAK_ERROR_REL_TOL), (peak, peak_expected)


def test_control_torque_respects_the_limit(default_run):
    assert np.max(np.abs(default_run["control.torque"])) <= DEFAULTS["controller.torqueLimit"]


def test_energy_balance(default_run):
    """E(t) − E(t0) = ∫ (u θ̇ − Σ q̇ᵀ D q̇) dt: the controller's work less structural dissipation."""
    run = default_run[default_run["time"] >= BALANCE_START - 1e-9]
    t = run["time"]
    control_power = run["control.torque"] * run["fuselage.rollRate"]
    dissipation = cf.dissipated_power(P, {"R": leg_rates(run, "R"), "L": leg_rates(run, "L")})
    power = control_power - dissipation
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])  # trapezoid
    scale = np.sum(0.5 * (np.abs(power[1:]) + np.abs(power[:-1])) * np.diff(t))
    imbalance = np.max(np.abs(run["energy.total"] - run["energy.total"][0] - work))
    assert imbalance <= ENERGY_BALANCE_REL_TOL * scale, (imbalance, scale)
    # Not trivially balanced: the legs dissipate a good part of their initial elastic energy.
    elastic = sum(0.5 * q @ P.k @ q for q in Q0.values())
    assert np.sum(dissipation[1:] * np.diff(t)) > 0.25 * elastic


def test_energy_total_is_kinetic_plus_potential(default_run):
    total = default_run["energy.kinetic"] + default_run["energy.potential"]
    assert np.max(np.abs(default_run["energy.total"] - total)) <= 1e-12 * np.max(np.abs(total))


def test_stresses_within_the_allowable(default_run):
    allowable = P.yield_strength / P.safety_factor
    for leg in ("legR", "legL"):
        ratio = default_run[f"{leg}.stressRatio"]
        assert np.max(ratio) < 1.0
        np.testing.assert_allclose(ratio, default_run[f"{leg}.rootStress"] / allowable, rtol=STRESS_RATIO_REL_TOL)


# With the controller's gains and the reference amplitude zero, u = J θ̈_d = 0 (docs/MODEL.md §6).
NO_CONTROL = {"controller.lambda": 0.0, "controller.kd": 0.0, "controller.kp": 0.0, "reference.amplitude": 0.0}
# An asymmetric start (both legs bent the same way, hub rolling) so that hub and legs exchange
# energy and momentum: the invariants are then not trivially constant.
ASYMMETRIC_START = {
    "init.rollRate": 0.3,
    "init.legR.q1": 7.5e-3,
    "init.legR.q2": -2.5e-3,
    "init.legL.q1": 7.5e-3,
    "init.legL.q2": -2.5e-3,
}
ASYMMETRIC_Q0 = {"R": np.array([7.5e-3, -2.5e-3]), "L": np.array([7.5e-3, -2.5e-3])}


def free_run(flexgear_path, **start_values):
    values = {**NO_CONTROL, "environment.gravity": 0.0, **ASYMMETRIC_START, **start_values}
    return simulate_fmu(str(flexgear_path), stop_time=2.0, output_interval=1e-3, start_values=values, output=OUTPUTS)


@pytest.mark.parametrize("nonlinear", [True, False], ids=["full", "linear"])
def test_energy_conserved_without_control_gravity_damping(flexgear_path, nonlinear):
    run = free_run(flexgear_path, **{"leg.dampingRatio": 0.0, "model.nonlinear": nonlinear})
    energy = run["energy.total"]
    drift = np.max(np.abs(energy - energy[0]))
    assert drift <= CONSERVATION_REL_TOL * abs(energy[0]), (drift, energy[0])
    assert np.max(np.abs(run["control.torque"])) == 0.0
    # Not trivially constant: kinetic and elastic energy trade places.
    swing = np.ptp(run["energy.kinetic"])
    assert swing > 1e3 * CONSERVATION_REL_TOL * abs(energy[0]), swing
    if nonlinear:
        x0 = cf.State(0.0, 0.3, ASYMMETRIC_Q0, ZERO_RATES)
        p = cf.Parameters(gravity=0.0, damping_ratio=0.0)
        expected = cf.kinetic_energy(p, x0) + cf.potential_energy(p, x0)
        assert math.isclose(energy[0], expected, rel_tol=INITIAL_REL_TOL)


def test_angular_momentum_conserved_without_control_and_gravity(flexgear_path):
    run = free_run(flexgear_path)  # the default damping ratio stays: damping is internal
    momentum = run["angularMomentum"]
    x0 = cf.State(0.0, 0.3, ASYMMETRIC_Q0, ZERO_RATES)
    expected = cf.angular_momentum(cf.Parameters(gravity=0.0), x0)
    assert math.isclose(momentum[0], expected, rel_tol=INITIAL_REL_TOL), (momentum[0], expected)
    drift = np.max(np.abs(momentum - momentum[0]))
    assert drift <= CONSERVATION_REL_TOL * abs(momentum[0]), drift
    # Not trivially constant: the hub's rate changes as the legs swing.
    assert np.ptp(run["fuselage.rollRate"]) > 1e3 * CONSERVATION_REL_TOL * 0.3
