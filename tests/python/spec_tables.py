"""The variable names and defaults that docs/FMU.md §4 and docs/MODEL.md §8 make a contract.

Typed from the specification, not read from the FMU: the tests check the FMU against them.
"""

FIXED_PARAMETERS = [
    "fuselage.mass", "fuselage.radius", "fuselage.inertia",
    "leg.length", "leg.thickness", "leg.width", "leg.links", "leg.youngsModulus",
    "leg.density", "leg.yieldStrength", "leg.safetyFactor", "leg.dampingRatio",
    "leg.attachAngle", "leg.splayAngle", "environment.gravity", "model.nonlinear",
    "init.roll", "init.rollRate", "init.legR.q1", "init.legR.q2", "init.legL.q1",
    "init.legL.q2", "reference.source",
]  # fmt: skip

TUNABLE_PARAMETERS = [
    "controller.lambda", "controller.kd", "controller.kp", "controller.torqueLimit",
    "reference.amplitude", "reference.frequency",
    "solver.relativeTolerance", "solver.absoluteTolerance", "solver.maxStep",
]  # fmt: skip

INPUTS = ["deck.roll", "deck.rollRate", "deck.rollAcceleration", "disturbance.torque"]

LEG_OUTPUTS = [
    "q1", "q2", "q1Rate", "q2Rate", "tipDeflection", "tipSlope", "rootMoment", "rootStress", "stressRatio",
]  # fmt: skip

OUTPUTS = [
    "fuselage.roll", "fuselage.rollRate", "fuselage.rollAcceleration",
    "reference.roll", "reference.rollRate", "control.torque", "control.error",
    *[f"{leg}.{name}" for leg in ("legR", "legL") for name in LEG_OUTPUTS],
    "energy.kinetic", "energy.potential", "energy.total", "angularMomentum",
]  # fmt: skip

CALCULATED_PARAMETERS = [
    "gear.totalInertia", "leg.naturalFrequency", "leg.mass", "leg.maxTipSlope", "gear.maxGroundAngle",
]  # fmt: skip

# docs/MODEL.md §8; reference.source (an Integer) is checked in test_model_description.
DEFAULTS = {
    "fuselage.mass": 20.0,
    "fuselage.radius": 0.15,
    "fuselage.inertia": 0.225,
    "leg.length": 0.25,
    "leg.thickness": 0.0025,
    "leg.width": 0.02,
    "leg.links": 2,
    "leg.youngsModulus": 114e9,
    "leg.density": 4820.0,
    "leg.yieldStrength": 1170e6,
    "leg.safetyFactor": 1.0,
    "leg.dampingRatio": 0.01,
    "leg.attachAngle": 0.0,
    "leg.splayAngle": 0.0,
    "environment.gravity": 9.81,
    "controller.lambda": 4.0,
    "controller.kd": 5.0,
    "controller.kp": 0.0,
    "controller.torqueLimit": 100.0,
    "reference.amplitude": 0.17453292519943295,
    "reference.frequency": 0.2,
    "init.roll": 0.0,
    "init.rollRate": 0.0,
    "init.legR.q1": 7.5e-3,
    "init.legR.q2": -2.5e-3,
    "init.legL.q1": -7.5e-3,
    "init.legL.q2": 2.5e-3,
    "solver.relativeTolerance": 1e-8,
}

# The 34 common and Co-Simulation functions of FMI 2.0 (fmi2Functions.h).
FMI2_CS_FUNCTIONS = frozenset(
    """
    fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
    fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
    fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate
    fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
    fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
    fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
    fmi2GetBooleanStatus fmi2GetStringStatus
    """.split()
)
assert len(FMI2_CS_FUNCTIONS) == 34
