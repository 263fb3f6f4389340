"""FlexGearLanding.fmu's physics through fmpy: the default landing's figures of docs/LANDING.md §8,
the weight carried at rest, the energy balance of §6 and active against passive levelling on a
rolling deck (§4, §8)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

import landing_spec as spec
from fmu_harness import grid

D = spec.DEFAULTS
# The total mass from docs/LANDING.md §1 and §7: fuselage, two legs of n links (μ = ρ n w t over the
# length l) and two feet.
LEG_MASS = D["leg.density"] * D["leg.links"] * D["leg.width"] * D["leg.thickness"] * D["leg.length"]
TOTAL_MASS = D["fuselage.mass"] + 2 * LEG_MASS + 2 * D["foot.mass"]
WEIGHT = TOTAL_MASS * spec.SHARED_DEFAULTS["environment.gravity"]
# Closed forms of the parameters: only rounding differs.
CLOSED_FORM_REL_TOL = 1e-12

# docs/LANDING.md §8, the prototype's figures as the page rounds them: "about 7 cm" at the lowest
# (to the centimetre: ±5 mm), "about 0.3" (to the first decimal: ±0.05), "about 4 times the weight"
# for both feet together (to the unit: ±0.5).
LOWEST_CLEARANCE, LOWEST_CLEARANCE_TOL = 0.07, 0.005
STRESS_RATIO, STRESS_RATIO_TOL = 0.3, 0.05
BOTH_FEET_IN_WEIGHTS, BOTH_FEET_IN_WEIGHTS_TOL = 4.0, 0.5
# "A peak foot force near 430 N": the prototype's own integrator and sampling. On the 1 ms grid the
# sampled peak (431 N) is 1.2 % below the held one of landing.maxNormalForce (436.5 N): 3 % allows
# for that and the page's rounding to two digits, and refuses a landing 10 % harder or softer.
PEAK_FOOT_FORCE, PEAK_FOOT_FORCE_REL_TOL = 430.0, 0.03
# The held peak lies between two 1 ms samples: measured 1.2 % above the largest sample. 2 % allows
# for where the samples fall on the peak (½(ω·0.5 ms)² at ω = 400 rad/s), and refuses a held value
# that is not the force's peak (the sum of both feet would be 100 % above).
HELD_ABOVE_SAMPLES_REL = 0.02
# The first contact against the free fall's closed form: landing.touchdownTime is the end of the
# first accepted integrator step that ends with a foot on the deck, so it is late by at most that
# step (about 1e-5 s at first contact, where the contact stiffness sets it; measured 1.1e-6 s).
TOUCHDOWN_ABS_TOL = 1e-5
# The held metrics are the largest of every state the integrator reached, samples included: a
# sample above its held value would be a metric that misses a state; only rounding is allowed.
HELD_ROUNDING_REL = 1e-12
# At rest the feet carry the weight. The bounce has decayed by 5 s (measured: |ẏ| < 1e-13 m/s over
# the last second, |ΣF_n - W| < 3e-10 N); 1e-4 of W (0.02 N) leaves room for the solver's settling
# at other tolerances and is 50 times below the weight of the two feet (0.98 N), the smallest mass
# a wrong total would miss.
WEIGHT_REL_TOL = 1e-4
REST_WINDOW = 1.0  # s, the end of the 5 s default run
# energy.total(t) - energy.total(0) = energy.input - energy.dissipated "to the solver tolerance"
# (§6): the two integrals are integrated with the state at relative tolerance 1e-6; the residual is
# measured at 1e-6 of the energy that flows (dissipated plus |input|). 1e-4 of it is 1.6 mJ, below
# the smallest term the balance holds (the deck's work on the passive gear, 0.18 J).
ENERGY_BALANCE_REL_TOL = 1e-4


@pytest.fixture(scope="module")
def default_run(landing_path, landing):
    """The default experiment (0-5 s, 1 ms communication steps, passed explicitly: simulate_fmu would
    double the default experiment's step until at most 1000 intervals remain)."""
    step = float(landing.description.defaultExperiment.stepSize)
    names = [
        "footR.normalForce", "footL.normalForce", "footR.penetration", "footL.penetration",
        "footR.inContact", "footL.inContact", "fuselage.deckClearance", "fuselage.yRate",
        "legR.stressRatio", "legL.stressRatio", "stability.margin",
        "energy.total", "energy.input", "energy.dissipated", *spec.LANDING_METRICS,
    ]  # fmt: skip
    return simulate_fmu(str(landing_path), output_interval=step, output=names)


def test_default_run_is_the_default_experiment(default_run):
    assert default_run["time"][0] == 0.0 and default_run["time"][-1] == pytest.approx(5.0, abs=1e-12)
    assert len(default_run) == 5001


def test_calculated_parameters_are_their_closed_forms(landing):
    """docs/LANDING.md §1: masses; ω₁ = 3.5160 √(EI/(μ l⁴)); J about C of the fuselage, the straight
    legs (uniform rods from the root p = r·x̂ along e = (cos β, -sin β), ψ = 0) and the point feet."""
    r, l, beta = D["fuselage.radius"], D["leg.length"], D["leg.splayAngle"]
    mu = LEG_MASS / l
    ei = D["leg.youngsModulus"] * D["leg.links"] * D["leg.width"] * D["leg.thickness"] ** 3 / 12
    rod = mu * (r * r * l + r * l * l * math.cos(beta) + l**3 / 3)  # μ ∫₀ˡ |p + s e|² ds
    foot = D["foot.mass"] * (r * r + 2 * r * l * math.cos(beta) + l * l)  # m_foot |p + l e|²
    expected = {
        "gear.totalMass": TOTAL_MASS,
        "leg.mass": LEG_MASS,
        "leg.naturalFrequency": 3.5160 * math.sqrt(ei / (mu * l**4)) / (2 * math.pi),
        "gear.totalInertia": D["fuselage.inertia"] + 2 * rod + 2 * foot,
    }
    with landing.instance() as fmu:
        actual = {name: fmu.get(name) for name in expected}
    wrong = {n: (actual[n], expected[n]) for n in expected if not math.isclose(actual[n], expected[n], rel_tol=CLOSED_FORM_REL_TOL)}
    assert wrong == {}


def test_fuselage_stays_clear_of_the_deck_about_7_cm_at_the_lowest(default_run):
    clearance = default_run["fuselage.deckClearance"]
    assert np.all(clearance > 0)
    assert abs(clearance.min() - LOWEST_CLEARANCE) <= LOWEST_CLEARANCE_TOL, clearance.min()
    assert not default_run["landing.tippedOver"].any()


def test_stress_ratio_about_0_3(default_run):
    held = default_run["landing.maxStressRatio"][-1]
    assert abs(held - STRESS_RATIO) <= STRESS_RATIO_TOL, held


def test_peak_foot_force_near_430_N_both_feet_about_4_weights(default_run):
    held = default_run["landing.maxNormalForce"][-1]
    assert abs(held / PEAK_FOOT_FORCE - 1) <= PEAK_FOOT_FORCE_REL_TOL, held
    both = np.max(default_run["footR.normalForce"] + default_run["footL.normalForce"])
    assert abs(both / WEIGHT - BOTH_FEET_IN_WEIGHTS) <= BOTH_FEET_IN_WEIGHTS_TOL, both / WEIGHT


def test_held_metrics_bound_every_sample(default_run):
    r = default_run
    pairs = [
        ("landing.maxNormalForce", np.maximum(r["footR.normalForce"], r["footL.normalForce"])),
        ("landing.maxStressRatio", np.maximum(r["legR.stressRatio"], r["legL.stressRatio"])),
    ]
    for name, samples in pairs:
        held = r[name]
        assert np.all(np.diff(held) >= 0), f"{name} must never decrease"
        running = np.maximum.accumulate(samples)
        assert np.all(held >= running * (1 - HELD_ROUNDING_REL)), name
        assert held[-1] <= samples.max() * (1 + HELD_ABOVE_SAMPLES_REL), (name, held[-1], samples.max())


def test_touchdown_time_is_the_first_contact(default_run):
    r = default_run
    t = r["time"]
    touching = (r["footR.penetration"] > 0) | (r["footL.penetration"] > 0)
    first = int(np.argmax(touching))
    assert first > 0 and np.array_equal(touching, r["footR.inContact"] | r["footL.inContact"])
    held = r["landing.touchdownTime"]
    assert np.all(held[:first] == -1.0)
    assert t[first - 1] < held[-1] <= t[first]
    assert np.all(held[first:] == held[-1])
    # Free fall over the 5 cm clearance from 0.5 m/s: 0.05 = 0.5 t + g t²/2 (the legs are straight
    # and at rest in the air, so the feet fall with the fuselage).
    g, v0, gap = spec.SHARED_DEFAULTS["environment.gravity"], D["init.sinkRate"], D["init.clearance"]
    t_fall = (-v0 + math.sqrt(v0 * v0 + 2 * g * gap)) / g
    assert abs(held[-1] - t_fall) <= TOUCHDOWN_ABS_TOL, (held[-1], t_fall)


def test_the_feet_carry_the_weight_at_rest(default_run):
    r = default_run
    rest = r["time"] >= r["time"][-1] - REST_WINDOW
    carried = r["footR.normalForce"][rest] + r["footL.normalForce"][rest]
    assert np.max(np.abs(carried - WEIGHT)) <= WEIGHT_REL_TOL * WEIGHT, (carried.min(), carried.max(), WEIGHT)
    # Symmetric landing: each foot carries half.
    assert np.max(np.abs(r["footR.normalForce"][rest] - r["footL.normalForce"][rest])) <= WEIGHT_REL_TOL * WEIGHT
    assert r["stability.margin"][-1] > 0


def assert_energy_balance(r):
    residual = (r["energy.total"] - r["energy.total"][0]) - (r["energy.input"] - r["energy.dissipated"])
    flow = r["energy.dissipated"][-1] + np.max(np.abs(r["energy.input"]))
    assert flow > 1.0, "the balance must be tested on a run where energy flows"
    assert np.max(np.abs(residual)) <= ENERGY_BALANCE_REL_TOL * flow, (np.max(np.abs(residual)), flow)


def test_energy_balance_of_the_default_landing(default_run):
    assert_energy_balance(default_run)


# ---- a rolling deck: ±5° at 0.1 Hz through deck.roll, .rollRate, .rollAcceleration --------------

ROLL_AMPLITUDE, ROLL_FREQUENCY = math.radians(5.0), 0.1
ROLL_STOP, ROLL_STEP = 8.0, 1e-2
# Measured from 2 s (the landing settled) to 8 s: both deck peaks, at 2.5 s and 7.5 s.
ROLL_WINDOW = 2.0
# docs/LANDING.md §4: the default gains "level to within 20 % of a ±5° deck roll at 0.1 Hz with the
# stress ratio below 1" (measured 11 %, as the prototype's).
ACTIVE_ROLL_FRACTION = 0.20
# The passive gear "follows the deck" (§8): its roll reaches the deck's peaks but for the legs'
# bending under the lateral load (measured: 98.5 % of the amplitude, 2.4 % relative to the deck).
PASSIVE_ROLL_FRACTION_MIN = 0.9
PASSIVE_RELATIVE_FRACTION_MAX = 0.1
ROLLING_RECORDED = [
    "fuselage.roll", "fuselage.rollRelativeToDeck", "landing.maxStressRatio",
    "energy.total", "energy.input", "energy.dissipated",
]  # fmt: skip


def rolling_deck_run(landing, enabled: bool):
    """The default landing onto the rolling deck, the deck's roll and its derivatives given at each
    10 ms point with their first derivatives (so the roll is extrapolated inside a step)."""
    w = 2 * math.pi * ROLL_FREQUENCY
    names = ["deck.roll", "deck.rollRate", "deck.rollAcceleration"]
    with landing.instance({"controller.enabled": enabled}) as fmu:
        vrs = [landing.vr(n) for n in names]
        rows = []
        for t_next in grid(0.0, ROLL_STOP, ROLL_STEP):
            t = fmu.time
            s, c = math.sin(w * t), math.cos(w * t)
            values = [ROLL_AMPLITUDE * s, ROLL_AMPLITUDE * w * c, -ROLL_AMPLITUDE * w * w * s]
            fmu.slave.setReal(vrs, values)
            fmu.slave.setRealInputDerivatives(vrs, [1, 1, 1], [values[1], values[2], -ROLL_AMPLITUDE * w**3 * c])
            fmu.step_to(float(t_next))
            rows.append([fmu.time, *fmu.get_reals(ROLLING_RECORDED)])
        assert fmu.log.errors() == []
        assert not fmu.get("landing.tippedOver")
    rows = np.array(rows)
    return {"time": rows[:, 0], **{n: rows[:, 1 + i] for i, n in enumerate(ROLLING_RECORDED)}}


@pytest.fixture(scope="module")
def rolling(landing):
    return {mode: rolling_deck_run(landing, enabled=mode == "active") for mode in ("active", "passive")}


def window_peak(run, name):
    return np.max(np.abs(run[name][run["time"] >= ROLL_WINDOW]))


def test_active_gear_keeps_the_fuselage_level_on_a_rolling_deck(rolling):
    active = rolling["active"]
    assert window_peak(active, "fuselage.roll") <= ACTIVE_ROLL_FRACTION * ROLL_AMPLITUDE
    assert active["landing.maxStressRatio"][-1] < 1.0
    # It levels by rolling against the deck: the relative roll is most of the deck's.
    assert window_peak(active, "fuselage.rollRelativeToDeck") >= (1 - ACTIVE_ROLL_FRACTION) * ROLL_AMPLITUDE


def test_passive_gear_follows_the_rolling_deck(rolling):
    passive = rolling["passive"]
    assert window_peak(passive, "fuselage.roll") >= PASSIVE_ROLL_FRACTION_MIN * ROLL_AMPLITUDE
    assert window_peak(passive, "fuselage.rollRelativeToDeck") <= PASSIVE_RELATIVE_FRACTION_MAX * ROLL_AMPLITUDE


@pytest.mark.parametrize("mode", ["active", "passive"])
def test_energy_balance_on_the_rolling_deck(rolling, mode):
    """Here energy flows in too: the deck's work on the feet and, when active, the belt's."""
    run = rolling[mode]
    assert abs(run["energy.input"][-1]) > 0.1
    assert_energy_balance(run)


# ---- the energy balance with every source of input power (docs/LANDING.md §6) ----------------------

BALANCE_CASES = {
    "embedded-thrust": {"vehicle.thrustRatio": 0.5},
    "vehicle-inputs": {"vehicle.thrust": 30.0, "vehicle.lateralForce": 5.0, "vehicle.torque": 0.5},
    "heaving-swaying-deck": {"deck.xRate": 0.2, "deck.yRate": 0.3},
    "sinusoid-reference": {"reference.source": 1, "reference.amplitude": 0.1, "reference.frequency": 0.5},
}
BALANCE_STOP = 2.0
# §8: with no damping (ζ = d_c = σ₁ = σ₂ = 0), no friction, no control and no thrust the energy is
# conserved through the bounces. Its drift is the solver's (relative tolerance 1e-6): measured
# 1.6e-8 of energy.total(0) over 1 s (3e-7 over 2 s); 1e-5 is ten local tolerances, a missing or wrong force term in
# the equations of motion breaks the balance by far more (the damping terms alone are 16 J here).
CONSERVATION_REL_TOL = 1e-5
UNDAMPED_STOP = 1.0  # s: several bounces; the undamped contact makes the integrator's steps short
UNDAMPED = {
    "leg.dampingRatio": 0.0, "contact.damping": 0.0, "friction.sigma1": 0.0, "friction.sigma2": 0.0,
    "friction.static": 0.0, "friction.coulomb": 0.0, "controller.enabled": False,
}  # fmt: skip


def balance_run(landing, start: dict, stop: float = BALANCE_STOP):
    with landing.instance(start) as fmu:
        # A deck moving at constant velocity: its position extrapolated with the rates.
        ramps = [(f"deck.{axis}", start[f"deck.{axis}Rate"]) for axis in ("x", "y") if f"deck.{axis}Rate" in start]
        if ramps:
            fmu.slave.setRealInputDerivatives([landing.vr(n) for n, _ in ramps], [1] * len(ramps), [v for _, v in ramps])
        names = ["energy.total", "energy.input", "energy.dissipated", "footR.penetration"]
        rows = fmu.run(grid(0.0, stop, 1e-3), names)
        assert fmu.log.errors() == []
    return {"time": rows[:, 0], **{n: rows[:, 1 + i] for i, n in enumerate(names)}}


@pytest.mark.parametrize("case", list(BALANCE_CASES))
def test_energy_balance_with_input_power(landing, case):
    run = balance_run(landing, BALANCE_CASES[case])
    assert abs(run["energy.input"][-1]) > 0.1, "the case must feed power in"
    assert_energy_balance(run)


def test_undamped_landing_conserves_energy(landing):
    run = balance_run(landing, UNDAMPED, stop=UNDAMPED_STOP)
    assert np.all(run["energy.input"] == 0.0) and np.all(run["energy.dissipated"] == 0.0)
    touching = run["footR.penetration"] > 0
    assert np.count_nonzero(touching[1:] & ~touching[:-1]) >= 2, "repeated bounces"
    drift = np.max(np.abs(run["energy.total"] - run["energy.total"][0]))
    assert drift <= CONSERVATION_REL_TOL * run["energy.total"][0], drift


# §8: with g = 0 and no contact, linear and angular momentum are conserved; the belt is internal
# (its moment on the legs' last segments reacts on the fuselage), so with the controller engaged at
# the start and saturating they still are. Drift measured: 3e-10 of each quantity's scale over 1 s,
# with the belt at its limit; 1e-6 is the solver's relative tolerance, and a belt that is not
# internal (100 N·m over 1 s) would change the angular momentum by 100 kg·m²/s.
MOMENTUM_REL_TOL = 1e-6
FREE_FLIGHT = {
    "environment.gravity": 0.0, "init.clearance": 1.0, "init.sinkRate": -0.2, "init.lateralVelocity": 0.3,
    "init.rollRate": 2.0, "init.roll": 0.1, "controller.engage": 0,
}  # fmt: skip


@pytest.mark.parametrize("enabled", [False, True], ids=["passive", "belt-engaged"])
def test_free_flight_without_gravity_conserves_momentum(landing, enabled):
    names = ["momentum.x", "momentum.y", "angularMomentum", "legR.tipDeflection", "control.torque", "landing.touchdownTime"]
    with landing.instance({**FREE_FLIGHT, "controller.enabled": enabled}) as fmu:
        rows = fmu.run(grid(0.0, 1.0, 1e-3), names)
    assert np.all(rows[:, 6] == -1.0), "no contact"
    assert np.ptp(rows[:, 4]) > 1e-4, "the legs must swing (bend) for the test to mean something"
    if enabled:
        assert np.max(np.abs(rows[:, 5])) > 10.0, "the belt must act"
    scale = np.max(np.abs(rows[:, 1:4]))
    drift = np.max(np.abs(rows[:, 1:4] - rows[0, 1:4]), axis=0)
    assert np.all(drift <= MOMENTUM_REL_TOL * scale), (drift, scale)
