"""The interface of FlexGearLanding.fmu that docs/LANDING.md and docs/FMU.md make a contract.

Typed from the documents, not read from the FMU: the tests check the FMU against them.
"""

import math

MODEL_IDENTIFIER = "FlexGearLanding"

# docs/LANDING.md §7, row by row (the controller gains are the implementation's choice under the
# requirement of §4 and are not in the table; the physics tests check that requirement instead).
DEFAULTS = {
    "fuselage.mass": 20.0,
    "fuselage.radius": 0.15,
    "fuselage.inertia": 0.225,
    "leg.length": 0.40,
    "leg.thickness": 0.004,
    "leg.width": 0.03,
    "leg.links": 2,
    "leg.youngsModulus": 114e9,
    "leg.density": 4820.0,
    "leg.yieldStrength": 1170e6,
    "leg.safetyFactor": 1.0,
    "leg.dampingRatio": 0.02,
    "leg.attachAngle": 0.0,
    "leg.splayAngle": 0.8,
    "leg.chain": 1,  # prb3r
    "leg.joints": 10,
    "foot.mass": 0.05,
    "foot.radius": 0.01,
    "contact.stiffness": 2e5,
    "contact.damping": 500.0,
    "contact.transitionDepth": 1e-3,
    "friction.static": 0.7,
    "friction.coulomb": 0.6,
    "friction.stribeckVelocity": 0.01,
    "friction.sigma0": 1e4,
    "friction.sigma1": 4.0,
    "friction.sigma2": 0.0,
    "vehicle.thrustRatio": 0.0,
    "reference.source": 0,  # level
    "controller.engage": 1,  # at the first touchdown
    "controller.rampTime": 0.2,
    "init.clearance": 0.05,
    "init.sinkRate": 0.5,
    "init.lateralVelocity": 0.0,
    "init.offset": 0.0,
    "init.roll": 0.0,
    "init.rollRate": 0.0,
}

# docs/LANDING.md, implementation notes, "Defaults not listed in §7": FlexGear's defaults for the
# shared parameters where §7 is silent.
SHARED_DEFAULTS = {
    "environment.gravity": 9.81,
    "reference.amplitude": math.radians(10.0),
    "reference.frequency": 0.2,
}

# docs/LANDING.md §7: "default experiment 0 to 5 s, step 1 ms".
DEFAULT_EXPERIMENT = (0.0, 5.0, 0.001)

# docs/LANDING.md §2-§4 and the list of names in §6; start 0 (implementation notes).
INPUTS = [
    "deck.x", "deck.y", "deck.roll", "deck.xRate", "deck.yRate", "deck.rollRate", "deck.rollAcceleration",
    "vehicle.thrust", "vehicle.lateralForce", "vehicle.torque",
    "reference.roll", "reference.rollRate", "reference.rollAcceleration",
]  # fmt: skip

FOOT_OUTPUTS = ["normalForce", "frictionForce", "penetration", "slipVelocity", "inContact", "position.x", "position.y"]
LEG_OUTPUTS = ["rootMoment", "maxStress", "stressRatio", "tipDeflection"]
LANDING_METRICS = [
    "landing.touchdownTime", "landing.maxStressRatio", "landing.maxNormalForce", "landing.maxSlide",
    "landing.maxSpread", "landing.maxRollError", "landing.tippedOver",
]  # fmt: skip

# docs/LANDING.md §6.
OUTPUTS = [
    "fuselage.x", "fuselage.y", "fuselage.roll", "fuselage.xRate", "fuselage.yRate", "fuselage.rollRate",
    *[f"{foot}.{name}" for foot in ("footR", "footL") for name in FOOT_OUTPUTS],
    *[f"{leg}.{name}" for leg in ("legR", "legL") for name in LEG_OUTPUTS],
    "fuselage.rollRelativeToDeck", "fuselage.deckClearance", "stability.margin",
    "gear.force.x", "gear.force.y", "gear.torque", "actuator.tipMoment", "control.torque", "control.error",
    "energy.kinetic", "energy.potential", "energy.total", "energy.dissipated", "power.input", "energy.input",
    "momentum.x", "momentum.y", "angularMomentum",
    *LANDING_METRICS,
]  # fmt: skip

BOOLEAN_OUTPUTS = ["footR.inContact", "footL.inContact", "landing.tippedOver"]
REAL_OUTPUTS = [name for name in OUTPUTS if name not in BOOLEAN_OUTPUTS]

# docs/LANDING.md §6 "Names" and §7, plus the shared FlexGear names (docs/FMU.md §4): fixed until
# the end of initialization.
FIXED_PARAMETERS = [*DEFAULTS, "environment.gravity", "controller.enabled", "model.holdFuselage"]
# docs/FMU.md §4: the gains, the reference's shape and the integrator settings may change between steps.
TUNABLE_PARAMETERS = [
    "controller.lambda", "controller.kd", "controller.kp", "controller.torqueLimit",
    "reference.amplitude", "reference.frequency",
    "solver.relativeTolerance", "solver.absoluteTolerance", "solver.maxStep",
]  # fmt: skip

# The Integer parameters and their documented codes (docs/LANDING.md §1, §4).
INTEGER_CODES = {
    "reference.source": {0: "level", 1: "sinusoid", 2: "deck", 3: "input"},
    "leg.chain": {1: "prb3r", 2: "uniform"},
}

# docs/FMU.md §2: the Co-Simulation capability flags.
CAPABILITIES = {
    "canHandleVariableCommunicationStepSize": True,
    "canGetAndSetFMUstate": True,
    "canSerializeFMUstate": True,
    "canInterpolateInputs": True,
    "canBeInstantiatedOnlyOncePerProcess": False,
}

# SI base-unit exponents of every unit a landing variable can carry (FMI 2.0 §2.2.2), by physics:
# N = kg·m/s², J = N·m, W = J/s, Pa = N/m², Hz = 1/s; angles carry rad.
SI_UNITS = {
    "1": {},
    "1/m": {"m": -1},
    "1/s": {"s": -1},
    "Hz": {"s": -1},
    "J": {"kg": 1, "m": 2, "s": -2},
    "N": {"kg": 1, "m": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N.s/m": {"kg": 1, "s": -1},
    "N/m": {"kg": 1, "s": -2},
    "Pa": {"kg": 1, "m": -1, "s": -2},
    "W": {"kg": 1, "m": 2, "s": -3},
    "kg": {"kg": 1},
    "kg.m/s": {"kg": 1, "m": 1, "s": -1},
    "kg.m2": {"kg": 1, "m": 2},
    "kg.m2/s": {"kg": 1, "m": 2, "s": -1},
    "kg/m3": {"kg": 1, "m": -3},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "m/s2": {"m": 1, "s": -2},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "s": {"s": 1},
    "s/m": {"m": -1, "s": 1},
}

# docs/FMU.md §2: display units where people think in them (unit -> display unit, factor).
DISPLAY_UNITS = {
    "rad": ("deg", 180.0 / math.pi),
    "rad/s": ("deg/s", 180.0 / math.pi),
    "Pa": ("MPa", 1e-6),
    "m": ("mm", 1e3),
}
