//! Parameters of the landing model, their defaults (LANDING.md §7) and their
//! validation.
//!
//! The parameters shared with `FlexGear.fmu` keep its structs and names
//! ([`FuselageParams`], [`LegParams`], [`ControllerParams`],
//! [`SolverParams`]) and their validation; every error names the FMI
//! variable, the rule and the value (`leg.length must be > 0, got -1`).

use crate::model::params::{
    check, ControllerParams, FuselageParams, LegParams, ParamError, Rule, SolverParams,
};
use serde::{Deserialize, Serialize};

/// The pseudo-rigid-body chain of each leg (`leg.chain`, LANDING.md §1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ChainKind {
    /// 1: Su's PRB 3R model (three joints).
    Prb3R,
    /// 2: a uniform Hencky chain of `leg.joints` joints.
    Uniform,
}

/// Where the desired roll `θ_d(t)` comes from (`reference.source`,
/// LANDING.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LandingReference {
    /// 0: `θ_d = 0`.
    Level,
    /// 1: `θ_d = a sin(2π f t)` (as FlexGear).
    Sinusoid,
    /// 2: `θ_d = deck.roll` with `deck.rollRate`, `deck.rollAcceleration`.
    Deck,
    /// 3: `reference.roll`, `reference.rollRate`, `reference.rollAcceleration`.
    Input,
}

/// When the levelling loop switches on (`controller.engage`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Engage {
    /// 0: at the start time.
    AtStart,
    /// 1: at the first touchdown (weight on wheels).
    AtTouchdown,
}

/// Generates the Integer code conversions of one enumeration.
macro_rules! integer_codes {
    ($type:ty, $name:literal, $codes:literal, [$(($code:literal, $variant:path)),+]) => {
        impl $type {
            #[doc = concat!("The value of `", $name, "` code `code`: ", $codes, ".")]
            pub fn from_code(code: i32) -> Result<Self, ParamError> {
                match code {
                    $($code => Ok($variant),)+
                    _ => Err(ParamError {
                        name: $name,
                        rule: Rule::OneOf($codes),
                        value: f64::from(code),
                    }),
                }
            }

            #[doc = concat!("The Integer code of `", $name, "`.")]
            pub fn code(self) -> i32 {
                match self {
                    $($variant => $code,)+
                }
            }
        }
    };
}

integer_codes!(
    ChainKind,
    "leg.chain",
    "1 (prb3r) or 2 (uniform)",
    [(1, ChainKind::Prb3R), (2, ChainKind::Uniform)]
);
integer_codes!(
    LandingReference,
    "reference.source",
    "0 (level), 1 (sinusoid), 2 (deck) or 3 (input)",
    [
        (0, LandingReference::Level),
        (1, LandingReference::Sinusoid),
        (2, LandingReference::Deck),
        (3, LandingReference::Input)
    ]
);
integer_codes!(
    Engage,
    "controller.engage",
    "0 (at start) or 1 (at touchdown)",
    [(0, Engage::AtStart), (1, Engage::AtTouchdown)]
);

/// `leg.chain` and `leg.joints`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChainParams {
    /// `leg.chain`.
    pub kind: ChainKind,
    /// `leg.joints` `N` (used by [`ChainKind::Uniform`]).
    pub joints: i32,
}

/// The foot at each leg's tip.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FootParams {
    /// `foot.mass` `m_foot` \[kg\].
    pub mass: f64,
    /// `foot.radius` `r_foot` \[m\]: contact disc centred at the tip.
    pub radius: f64,
}

/// Penalty contact of LANDING.md §3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// `contact.stiffness` `k_c` \[N/m\].
    pub stiffness: f64,
    /// `contact.damping` `d_c` \[N·s/m\].
    pub damping: f64,
    /// `contact.transitionDepth` `δ_t` \[m\]: the damping is blended in over it.
    pub transition_depth: f64,
}

/// LuGre friction of LANDING.md §3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrictionParams {
    /// `friction.static` `μ_s` \[-\].
    pub static_coefficient: f64,
    /// `friction.coulomb` `μ_c` \[-\].
    pub coulomb: f64,
    /// `friction.stribeckVelocity` `v_s` \[m/s\].
    pub stribeck_velocity: f64,
    /// `friction.sigma0` `σ₀` \[1/m\]: bristle stiffness per unit normal force.
    pub sigma0: f64,
    /// `friction.sigma1` `σ₁` \[s/m\]: bristle damping per unit normal force.
    pub sigma1: f64,
    /// `friction.sigma2` `σ₂` \[N·s/m\]: viscous friction.
    pub sigma2: f64,
}

impl FrictionParams {
    /// `μ_s = μ_c = 0` switches friction off.
    pub fn is_on(&self) -> bool {
        !(self.static_coefficient == 0.0 && self.coulomb == 0.0)
    }
}

/// The rotors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// `vehicle.thrustRatio` \[-\]: embedded thrust as a fraction of the total
    /// weight.
    pub thrust_ratio: f64,
}

/// Switching the levelling loop on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ActivationParams {
    /// `controller.enabled`: `false` is the passive gear (`u = 0`).
    pub enabled: bool,
    /// `controller.engage`.
    pub engage: Engage,
    /// `controller.rampTime` \[s\]: `u` is scaled by
    /// `min(1, (t - t_engage)/rampTime)`; 0 means no ramp.
    pub ramp_time: f64,
}

/// The desired roll.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferenceParams {
    /// `reference.source`.
    pub source: LandingReference,
    /// `reference.amplitude` `a` \[rad\] (sinusoid).
    pub amplitude: f64,
    /// `reference.frequency` `f` \[Hz\] (sinusoid).
    pub frequency: f64,
}

/// The start of LANDING.md §5.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialParams {
    /// `init.clearance` \[m\]: gap of the lowest foot to the deck.
    pub clearance: f64,
    /// `init.sinkRate` \[m/s\]: downward speed (inertial).
    pub sink_rate: f64,
    /// `init.lateralVelocity` \[m/s\]: inertial x speed.
    pub lateral_velocity: f64,
    /// `init.offset` \[m\]: along the deck from the landing spot.
    pub offset: f64,
    /// `init.roll` \[rad\].
    pub roll: f64,
    /// `init.rollRate` \[rad/s\].
    pub roll_rate: f64,
}

/// Every parameter of `FlexGearLanding`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingParams {
    pub fuselage: FuselageParams,
    pub leg: LegParams,
    pub chain: ChainParams,
    pub foot: FootParams,
    pub contact: ContactParams,
    pub friction: FrictionParams,
    pub vehicle: VehicleParams,
    pub controller: ControllerParams,
    pub activation: ActivationParams,
    pub reference: ReferenceParams,
    pub init: InitialParams,
    /// `environment.gravity` `g` \[m/s²\].
    pub gravity: f64,
    /// `model.holdFuselage`: test rig, `x, y, θ` locked at their start values.
    pub hold_fuselage: bool,
    pub solver: SolverParams,
}

impl Default for LandingParams {
    /// LANDING.md §7: a 20 kg UAV on Ti-13 legs (l/t = 100, 2 links), PRB 3R
    /// chains, and the controller gains chosen in [`crate::landing::gains`].
    fn default() -> Self {
        LandingParams {
            fuselage: FuselageParams {
                mass: 20.0,
                radius: 0.15,
                inertia: 0.225,
            },
            leg: LegParams {
                length: 0.40,
                thickness: 0.004,
                width: 0.03,
                links: 2,
                youngs_modulus: 114e9,
                density: 4820.0,
                yield_strength: 1170e6,
                safety_factor: 1.0,
                damping_ratio: 0.02,
                attach_angle: 0.0,
                splay_angle: 0.8,
            },
            chain: ChainParams {
                kind: ChainKind::Prb3R,
                joints: 10,
            },
            foot: FootParams {
                mass: 0.05,
                radius: 0.01,
            },
            contact: ContactParams {
                stiffness: 2e5,
                damping: 500.0,
                transition_depth: 1e-3,
            },
            friction: FrictionParams {
                static_coefficient: 0.7,
                coulomb: 0.6,
                stribeck_velocity: 0.01,
                sigma0: 1e4,
                sigma1: 4.0,
                sigma2: 0.0,
            },
            vehicle: VehicleParams { thrust_ratio: 0.0 },
            controller: crate::landing::gains::DEFAULT_GAINS,
            activation: ActivationParams {
                enabled: true,
                engage: Engage::AtTouchdown,
                ramp_time: 0.2,
            },
            reference: ReferenceParams {
                source: LandingReference::Level,
                // FlexGear.fmu's defaults for the parameters it shares.
                amplitude: 10f64.to_radians(),
                frequency: 0.2,
            },
            init: InitialParams {
                clearance: 0.05,
                sink_rate: 0.5,
                lateral_velocity: 0.0,
                offset: 0.0,
                roll: 0.0,
                roll_rate: 0.0,
            },
            gravity: 9.81,
            hold_fuselage: false,
            // Positions to 1 µm (the rates relaxed by ω₁·1 s and the
            // bristles scaled to their size, `LandingPlant`'s tolerance
            // factors): the default landing's figures agree with a run at
            // atol 1e-8 to four digits. The step limit only caps the steps
            // of a gear at rest, where the error control would take longer
            // ones: contact cannot be stepped over (the deck is a
            // half-plane, so a step that ends below it is rejected, and a
            // step through a bounce would end deep in penetration), and the
            // peaks of the landing come in short steps. On the default
            // landing in 1-ms communication steps, 0.05 / 0.1 / 0.2 / 0.5 s
            // take 498 / 466 / 450 / 442 steps, with the positions at every
            // point within 4.2 / 3.3 / 3.3 / 4.5e-7 m of a run at tolerance
            // 1e-12 and the held peaks equal to 5 digits; the uniform chain
            // with N = 10 takes 459 / 416 / 396 / 405 (more rejections
            // above 0.2 s). Landings sliding sideways or onto a rolled
            // fuselage gain 6-7 % at 0.2 s.
            solver: SolverParams {
                relative_tolerance: 1e-6,
                absolute_tolerance: 1e-6,
                max_step: 0.2,
            },
        }
    }
}

/// The friction switch-off condition, as the error messages state it.
const FRICTION_OFF: &str = "friction.static = friction.coulomb = 0 (friction off)";

impl ChainParams {
    /// `leg.joints >= 1` (checked for both kinds, so a later switch to
    /// `uniform` cannot fail).
    pub fn validate(&self) -> Result<(), ParamError> {
        check("leg.joints", f64::from(self.joints), Rule::AtLeastOne)
    }
}

impl FrictionParams {
    /// Each value on its own: `μ_s, μ_c >= 0`; `v_s, σ₀ > 0`; `σ₁, σ₂ >= 0`.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use Rule::*;
        check("friction.static", self.static_coefficient, NonNegative)?;
        check("friction.coulomb", self.coulomb, NonNegative)?;
        check(
            "friction.stribeckVelocity",
            self.stribeck_velocity,
            Positive,
        )?;
        check("friction.sigma0", self.sigma0, Positive)?;
        check("friction.sigma1", self.sigma1, NonNegative)?;
        check("friction.sigma2", self.sigma2, NonNegative)
    }

    /// The two coefficients together: `0 < μ_c <= μ_s` unless both are 0.
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        if self.coulomb > self.static_coefficient {
            return Err(ParamError {
                name: "friction.coulomb",
                rule: Rule::AtMost("friction.static"),
                value: self.coulomb,
            });
        }
        if self.is_on() && self.coulomb == 0.0 {
            return Err(ParamError {
                name: "friction.coulomb",
                rule: Rule::PositiveUnless(FRICTION_OFF),
                value: self.coulomb,
            });
        }
        Ok(())
    }

    /// [`Self::validate_values`], then [`Self::validate_relations`].
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }
}

impl LandingParams {
    /// Checks every rule; the first broken one is returned: first every
    /// value on its own ([`Self::validate_values`]), then the rules that
    /// relate two parameters ([`Self::validate_relations`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// The rules that relate two parameters (the friction coefficients):
    /// an FMU checks them when initialization ends, so that parameters can
    /// be set in any order.
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        self.friction.validate_relations()
    }

    /// Every rule of a single value.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use Rule::*;
        self.fuselage.validate()?;
        self.leg.validate()?;
        self.chain.validate()?;
        check("foot.mass", self.foot.mass, Positive)?;
        check("foot.radius", self.foot.radius, Positive)?;
        let c = &self.contact;
        check("contact.stiffness", c.stiffness, Positive)?;
        check("contact.damping", c.damping, NonNegative)?;
        check("contact.transitionDepth", c.transition_depth, Positive)?;
        self.friction.validate_values()?;
        check(
            "vehicle.thrustRatio",
            self.vehicle.thrust_ratio,
            NonNegative,
        )?;
        self.controller.validate()?;
        check(
            "controller.rampTime",
            self.activation.ramp_time,
            NonNegative,
        )?;
        check("reference.amplitude", self.reference.amplitude, Finite)?;
        check("reference.frequency", self.reference.frequency, NonNegative)?;
        let i = &self.init;
        check("init.clearance", i.clearance, NonNegative)?;
        check("init.sinkRate", i.sink_rate, Finite)?;
        check("init.lateralVelocity", i.lateral_velocity, Finite)?;
        check("init.offset", i.offset, Finite)?;
        check("init.roll", i.roll, Finite)?;
        check("init.rollRate", i.roll_rate, Finite)?;
        check("environment.gravity", self.gravity, Finite)?;
        self.solver.validate()
    }
}
