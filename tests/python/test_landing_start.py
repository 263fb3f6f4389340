"""FlexGearLanding.fmu's start (docs/LANDING.md §5): the gear is placed from the deck inputs in
force at fmi2ExitInitializationMode, whatever they were before, with its lowest foot at
init.clearance from the deck."""

import math

import pytest

import landing_spec as spec

# The start pose is a closed form of the parameters and inputs (a few products and sums of
# numbers of order 1 m): only rounding differs.
GEOMETRY_ABS_TOL = 1e-12

DECK = {"deck.x": 0.3, "deck.y": -0.12, "deck.roll": 0.08}
INIT = {"init.offset": 0.02, "init.roll": 0.05, "init.clearance": 0.03, "init.sinkRate": 0.4, "init.lateralVelocity": 0.1}


def deck_frame(deck: dict):
    phi = deck["deck.roll"]
    return (deck["deck.x"], deck["deck.y"]), (math.cos(phi), math.sin(phi)), (-math.sin(phi), math.cos(phi))


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def start_pose(fmu) -> dict:
    names = [
        "fuselage.x", "fuselage.y", "fuselage.roll", "fuselage.xRate", "fuselage.yRate",
        "footR.position.x", "footR.position.y", "footL.position.x", "footL.position.y",
        "fuselage.deckClearance", "fuselage.rollRelativeToDeck",
    ]  # fmt: skip
    return dict(zip(names, fmu.get_reals(names), strict=True))


def assert_placed_on(pose: dict, deck: dict, init: dict):
    d, tau, n = deck_frame(deck)
    c = (pose["fuselage.x"] - d[0], pose["fuselage.y"] - d[1])
    assert abs(dot(c, tau) - init["init.offset"]) <= GEOMETRY_ABS_TOL
    gaps = [
        dot((pose[f"{foot}.position.x"] - d[0], pose[f"{foot}.position.y"] - d[1]), n) - spec.DEFAULTS["foot.radius"]
        for foot in ("footR", "footL")
    ]
    assert abs(min(gaps) - init["init.clearance"]) <= GEOMETRY_ABS_TOL, gaps
    assert abs(pose["fuselage.deckClearance"] - (dot(c, n) - spec.DEFAULTS["fuselage.radius"])) <= GEOMETRY_ABS_TOL
    assert abs(pose["fuselage.roll"] - init["init.roll"]) <= GEOMETRY_ABS_TOL
    assert abs(pose["fuselage.rollRelativeToDeck"] - (init["init.roll"] - deck["deck.roll"])) <= GEOMETRY_ABS_TOL
    assert (pose["fuselage.xRate"], pose["fuselage.yRate"]) == (init["init.lateralVelocity"], -init["init.sinkRate"])


@pytest.mark.parametrize("order", ["parameters-first", "deck-first"])
def test_gear_is_placed_from_the_deck_inputs_at_exit_of_initialization(landing, order):
    with landing.instance(initialize=False) as fmu:
        # Earlier deck values, in the instantiated state: superseded below.
        for name in DECK:
            fmu.set(name, 0.5)
        fmu.enter_initialization_mode()
        first, second = (INIT, DECK) if order == "parameters-first" else (DECK, INIT)
        for name, value in {**first, **second}.items():
            fmu.set(name, value)
        fmu.slave.exitInitializationMode()
        assert_placed_on(start_pose(fmu), DECK, INIT)
        assert fmu.log.errors() == []


def test_default_start_on_the_level_deck(landing):
    init = {name: spec.DEFAULTS[name] for name in INIT}
    level = dict.fromkeys(DECK, 0.0)
    with landing.instance() as fmu:
        pose = start_pose(fmu)
        assert_placed_on(pose, level, init)
        # Symmetric: the feet mirror each other about the fuselage's axis.
        assert abs(pose["footR.position.x"] + pose["footL.position.x"] - 2 * pose["fuselage.x"]) <= GEOMETRY_ABS_TOL
        assert abs(pose["footR.position.y"] - pose["footL.position.y"]) <= GEOMETRY_ABS_TOL
        # Straight legs at the splay angle below the body x-axis: the foot's centre is at the
        # radius plus the leg length along that direction (docs/LANDING.md §1, MODEL.md §1).
        r, l, beta = spec.DEFAULTS["fuselage.radius"], spec.DEFAULTS["leg.length"], spec.DEFAULTS["leg.splayAngle"]
        height = pose["fuselage.y"] - pose["footR.position.y"]
        assert abs(height - l * math.sin(beta)) <= GEOMETRY_ABS_TOL, height
        assert abs(abs(pose["footR.position.x"] - pose["fuselage.x"]) - (r + l * math.cos(beta))) <= GEOMETRY_ABS_TOL
