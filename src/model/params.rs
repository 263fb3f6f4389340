//! Model parameters, their defaults (spec `docs/MODEL.md` §8) and their validation.
//!
//! Every parameter carries the name of its FMI variable (`leg.length`, ...) in
//! the error it produces, so the same message reaches a Rust caller and an FMI
//! importer. Validation runs once, when a [`crate::model::Plant`] is built,
//! never in the integration loop.

use crate::design::DesignResult;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Where the controller's desired roll `θ_d(t)` comes from (docs/MODEL.md §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ReferenceSource {
    /// `θ_d = a sin(2π f t)` with its exact derivatives (the paper's case).
    Sinusoid,
    /// `θ_d, θ̇_d, θ̈_d` are the inputs `deck.roll`, `deck.rollRate`,
    /// `deck.rollAcceleration`.
    Deck,
}

impl ReferenceSource {
    /// All sources, in the order of their FMI enumeration values 1, 2, ...
    pub const ALL: [ReferenceSource; 2] = [ReferenceSource::Sinusoid, ReferenceSource::Deck];

    /// The source with FMI enumeration value `index` (1-based).
    pub fn from_index(index: i32) -> Result<Self, ParamError> {
        usize::try_from(index)
            .ok()
            .and_then(|i| i.checked_sub(1))
            .and_then(|i| Self::ALL.get(i).copied())
            .ok_or(ParamError {
                name: "reference.source",
                rule: Rule::KnownEnumeration,
                value: f64::from(index),
            })
    }

    /// The FMI enumeration value (1-based) of this source.
    pub fn index(self) -> i32 {
        match self {
            ReferenceSource::Sinusoid => 1,
            ReferenceSource::Deck => 2,
        }
    }
}

/// The rigid fuselage (a cylinder rolling about its fixed centre).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FuselageParams {
    /// `m_f` \[kg\]: only informative in the hub model (the centre is fixed).
    pub mass: f64,
    /// `r` \[m\]: radius, the distance from the centre to the leg roots.
    pub radius: f64,
    /// `J_f` \[kg·m²\]: moment of inertia about the centre.
    pub inertia: f64,
}

/// One leg: `links` identical parallel flexible links merged into one
/// composite Euler-Bernoulli beam (paper §4.3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegParams {
    /// `l` \[m\].
    pub length: f64,
    /// `t` \[m\]: link thickness (in the bending plane).
    pub thickness: f64,
    /// `w` \[m\]: link width.
    pub width: f64,
    /// `n` \[-\]: parallel links per leg.
    pub links: i32,
    /// `E` \[Pa\].
    pub youngs_modulus: f64,
    /// `ρ` \[kg/m³\].
    pub density: f64,
    /// `σ_y` \[Pa\].
    pub yield_strength: f64,
    /// `S.F.` \[-\].
    pub safety_factor: f64,
    /// `ζ` \[-\]: damping ratio of the first leg mode (stiffness-proportional).
    pub damping_ratio: f64,
    /// `ψ` \[rad\]: attachment angle below the body x-axis.
    pub attach_angle: f64,
    /// `β` \[rad\]: splay angle of the leg direction below the body x-axis.
    pub splay_angle: f64,
}

/// The reference-velocity PD roll controller (docs/MODEL.md §6). Tunable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerParams {
    /// `λ` \[1/s\].
    pub lambda: f64,
    /// `K_D` \[N·m·s/rad\].
    pub kd: f64,
    /// `K_P` \[N·m/rad\].
    pub kp: f64,
    /// `u_max` \[N·m\]: symmetric saturation of the control torque.
    pub torque_limit: f64,
}

/// The desired roll trajectory. Amplitude and frequency are tunable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferenceParams {
    pub source: ReferenceSource,
    /// `a` \[rad\].
    pub amplitude: f64,
    /// `f` \[Hz\].
    pub frequency: f64,
}

/// Initial generalized coordinates and roll rate; leg rates start at zero.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialParams {
    /// `θ(0)` \[rad\].
    pub roll: f64,
    /// `θ̇(0)` \[rad/s\].
    pub roll_rate: f64,
    /// `q_R(0)` \[m\].
    pub leg_r: [f64; 2],
    /// `q_L(0)` \[m\].
    pub leg_l: [f64; 2],
}

/// Error control of the integrator. Tunable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Relative tolerance of the local error.
    pub relative_tolerance: f64,
    /// Absolute tolerance of the local error, in the units of each state
    /// (rad, m, rad/s, m/s).
    pub absolute_tolerance: f64,
    /// Largest internal step \[s\].
    pub max_step: f64,
}

/// Every parameter of the plant, the controller and the integrator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub fuselage: FuselageParams,
    pub leg: LegParams,
    /// `g` \[m/s²\].
    pub gravity: f64,
    pub controller: ControllerParams,
    pub reference: ReferenceParams,
    pub init: InitialParams,
    /// `true`: the full FFRF model; `false`: the paper's linear model (§4.4).
    pub nonlinear: bool,
    /// Test-rig mode: the roll is locked at `init.roll` (the fuselage is
    /// clamped) and only the legs move. The invariants of docs/MODEL.md §5 that
    /// say "with θ held fixed" are measured this way.
    pub hold_roll: bool,
    pub solver: SolverParams,
}

impl Default for Params {
    /// The defaults of docs/MODEL.md §8: a 20 kg class VTOL UAV with Ti-13 legs,
    /// `l/t = 100`, two links per leg (this project's assumptions; the paper's
    /// numbers are not available).
    fn default() -> Self {
        Params {
            fuselage: FuselageParams {
                mass: 20.0,
                radius: 0.15,
                // ½ m_f r², written as docs/MODEL.md §8 states it (the product
                // rounds to 0.22499999999999998).
                inertia: 0.225,
            },
            leg: LegParams {
                length: 0.25,
                thickness: 0.0025,
                width: 0.02,
                links: 2,
                youngs_modulus: 114e9,
                density: 4820.0,
                yield_strength: 1170e6,
                safety_factor: 1.0,
                damping_ratio: 0.01,
                attach_angle: 0.0,
                splay_angle: 0.0,
            },
            gravity: 9.81,
            controller: ControllerParams {
                lambda: 4.0,
                kd: 5.0,
                kp: 0.0,
                torque_limit: 100.0,
            },
            reference: ReferenceParams {
                source: ReferenceSource::Sinusoid,
                amplitude: 10f64.to_radians(),
                frequency: 0.2,
            },
            init: InitialParams {
                roll: 0.0,
                roll_rate: 0.0,
                leg_r: [7.5e-3, -2.5e-3],
                leg_l: [-7.5e-3, 2.5e-3],
            },
            nonlinear: true,
            hold_roll: false,
            solver: SolverParams {
                relative_tolerance: 1e-8,
                absolute_tolerance: 1e-8,
                max_step: 0.1,
            },
        }
    }
}

/// The rule a parameter value broke.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    Finite,
    Positive,
    NonNegative,
    AtLeastOne,
    KnownEnumeration,
    BelowOne,
    /// One of the listed Integer codes, e.g. `"1 (prb3r) or 2 (uniform)"`.
    OneOf(&'static str),
    /// Not above the named parameter's value, e.g. `"friction.static"`.
    AtMost(&'static str),
    /// Positive unless the named switch-off condition holds, e.g.
    /// `"friction.static = friction.coulomb = 0"`.
    PositiveUnless(&'static str),
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rule::Finite => f.write_str("must be finite"),
            Rule::Positive => f.write_str("must be > 0"),
            Rule::NonNegative => f.write_str("must be >= 0"),
            Rule::AtLeastOne => f.write_str("must be >= 1"),
            Rule::KnownEnumeration => f.write_str("must be 1 (sinusoid) or 2 (deck)"),
            Rule::BelowOne => f.write_str("must be < 1"),
            Rule::OneOf(codes) => write!(f, "must be {codes}"),
            Rule::AtMost(other) => write!(f, "must be <= {other}"),
            Rule::PositiveUnless(off) => write!(f, "must be > 0 unless {off}"),
        }
    }
}

/// A parameter that broke a rule: names the FMI variable, the rule and the value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub rule: Rule,
    pub value: f64,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}, got {}", self.name, self.rule, self.value)
    }
}

impl std::error::Error for ParamError {}

/// `Ok` when `value` is finite and obeys `rule`; otherwise the error names
/// `name`, the rule (`Finite` for a non-finite value) and the value. The
/// relational rules (`OneOf`, `AtMost`, `PositiveUnless`) need a second value
/// and are decided by the caller; here they only require finiteness.
pub(crate) fn check(name: &'static str, value: f64, rule: Rule) -> Result<(), ParamError> {
    let ok = value.is_finite()
        && match rule {
            Rule::Finite => true,
            Rule::Positive => value > 0.0,
            Rule::NonNegative => value >= 0.0,
            Rule::AtLeastOne => value >= 1.0,
            Rule::BelowOne => value < 1.0,
            Rule::KnownEnumeration | Rule::OneOf(_) | Rule::AtMost(_) | Rule::PositiveUnless(_) => {
                true
            }
        };
    if ok {
        Ok(())
    } else {
        let rule = if value.is_finite() {
            rule
        } else {
            Rule::Finite
        };
        Err(ParamError { name, rule, value })
    }
}

/// [`check`] of each `(name, value, rule)` in turn: the first broken rule.
pub(crate) fn check_all(checks: &[(&'static str, f64, Rule)]) -> Result<(), ParamError> {
    checks
        .iter()
        .try_for_each(|&(name, value, rule)| check(name, value, rule))
}

impl FuselageParams {
    /// Mass, radius and inertia finite and positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Rule::*;
        check_all(&[
            ("fuselage.mass", self.mass, Positive),
            ("fuselage.radius", self.radius, Positive),
            ("fuselage.inertia", self.inertia, Positive),
        ])
    }
}

impl LegParams {
    /// Sizes and material positive, at least one link, damping ratio
    /// non-negative, angles finite.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Rule::*;
        check_all(&[
            ("leg.length", self.length, Positive),
            ("leg.thickness", self.thickness, Positive),
            ("leg.width", self.width, Positive),
            ("leg.links", f64::from(self.links), AtLeastOne),
            ("leg.youngsModulus", self.youngs_modulus, Positive),
            ("leg.density", self.density, Positive),
            ("leg.yieldStrength", self.yield_strength, Positive),
            ("leg.safetyFactor", self.safety_factor, Positive),
            ("leg.dampingRatio", self.damping_ratio, NonNegative),
            ("leg.attachAngle", self.attach_angle, Finite),
            ("leg.splayAngle", self.splay_angle, Finite),
        ])
    }

    /// The stress-limited tip slope of one link of this leg under a pure end
    /// moment, `θ₀,max = 2 (l/t) (σ_y/S.F.)/E` \[rad\] (paper Eq. 23;
    /// [`crate::design::max_tip_slope`]).
    pub fn max_tip_slope(&self) -> DesignResult<f64> {
        crate::design::max_tip_slope(
            self.youngs_modulus,
            self.yield_strength,
            self.safety_factor,
            self.length,
            self.thickness,
        )
    }

    /// The largest ground angle the gear reaches with both legs at
    /// [`Self::max_tip_slope`] (PRB 1R; [`crate::design::max_ground_angle`],
    /// whose `rigid_offset` this passes on, `None` = the leg length).
    pub fn max_ground_angle(&self, rigid_offset: Option<f64>) -> DesignResult<f64> {
        crate::design::max_ground_angle(
            self.youngs_modulus,
            self.yield_strength,
            self.safety_factor,
            self.length,
            self.thickness,
            rigid_offset,
        )
    }
}

impl ControllerParams {
    /// Gains and torque limit must be finite and non-negative.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Rule::*;
        check_all(&[
            ("controller.lambda", self.lambda, NonNegative),
            ("controller.kd", self.kd, NonNegative),
            ("controller.kp", self.kp, NonNegative),
            ("controller.torqueLimit", self.torque_limit, NonNegative),
        ])
    }
}

impl ReferenceParams {
    /// Amplitude finite (any sign), frequency finite and non-negative.
    pub fn validate(&self) -> Result<(), ParamError> {
        check("reference.amplitude", self.amplitude, Rule::Finite)?;
        check("reference.frequency", self.frequency, Rule::NonNegative)
    }
}

impl SolverParams {
    /// Tolerances in (0, 1), maximum step positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Rule::*;
        check_all(&[
            (
                "solver.relativeTolerance",
                self.relative_tolerance,
                Positive,
            ),
            (
                "solver.relativeTolerance",
                self.relative_tolerance,
                BelowOne,
            ),
            (
                "solver.absoluteTolerance",
                self.absolute_tolerance,
                Positive,
            ),
            ("solver.maxStep", self.max_step, Positive),
        ])
    }

    /// These settings with `relative_tolerance` replaced by `tolerance` (the
    /// tolerance of `fmi2SetupExperiment`, FMI 2.0 §4.2.4), checked by
    /// [`Self::validate`].
    pub fn with_relative_tolerance(mut self, tolerance: f64) -> Result<Self, ParamError> {
        self.relative_tolerance = tolerance;
        self.validate()?;
        Ok(self)
    }
}

impl Params {
    /// Checks every rule of docs/MODEL.md / docs/FMU.md §3; the first broken one is
    /// returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        use Rule::*;
        self.fuselage.validate()?;
        self.leg.validate()?;
        let i = &self.init;
        check_all(&[
            ("environment.gravity", self.gravity, Finite),
            ("init.roll", i.roll, Finite),
            ("init.rollRate", i.roll_rate, Finite),
            ("init.legR.q1", i.leg_r[0], Finite),
            ("init.legR.q2", i.leg_r[1], Finite),
            ("init.legL.q1", i.leg_l[0], Finite),
            ("init.legL.q2", i.leg_l[1], Finite),
        ])?;
        self.controller.validate()?;
        self.reference.validate()?;
        self.solver.validate()
    }
}
