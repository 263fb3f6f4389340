//! The landing plant: the right-hand side `y' = f(t, y)` of LANDING.md §1-§4
//! for the stiff integrator ([`StiffSystem`]).
//!
//! State `y = [q, q̇, z_R, z_L, E_diss, E_in]` with
//! `q = [x, y, θ, α_R1..α_RN, α_L1..α_LN]` (`n = 3 + 2N`): the
//! `2(3 + 2N) + 2` states of LANDING.md §1 and two energy integrals,
//!
//! ```text
//! Ė_diss = Σ_ij c_j α̇_ij² + Σ_i [(F_n,i - k_c δ_i) δ̇_i - F_t,i v_t,i]
//! Ė_in   = T A(θ)ŷ·Ċ + F_lat ẋ + τ_v θ̇ + Σ_i M_i Σ_j α̇_ij + Σ_i F_i·v_D(P_i)
//! ```
//!
//! so that `E(t) - E(0) = E_in - E_diss` (LANDING.md §6) is checked against
//! the integrated values. The applied wrenches, per body:
//!
//! ```text
//! every body b:   -m_b g ŷ - m_b J̇_b q̇            (gravity, d'Alembert)
//! fuselage:       T A(θ) ŷ + F_lat x̂ at C,  couple τ_v - M_R - M_L
//! last segment i: couple M_i = -u/2                  (belt)
//! foot i:         F_n,i n̂ + F_t,i τ̂                  (contact, friction)
//! joints:         Q_α_ij -= k_j α_ij + c_j α̇_ij       (springs, dampers)
//! ```
//!
//! with `T = vehicle.thrustRatio · W + vehicle.thrust`. Inputs and the engage
//! time are set on the plant before each advance; everything the
//! right-hand side touches is allocated in [`LandingPlant::new`], so
//! [`StiffSystem::rhs`] allocates nothing.

use super::chain::Chain;
use super::contact::{Deck, FootContact};
use super::control::{gear_inertia, Controller, Levelling};
use super::dynamics::{Dynamics, NotPositiveDefinite};
use super::inputs::LandingInputs;
use super::kinematics::{FootMotion, Kinematics, Mount, FUSELAGE_COORDINATES, ROLL, X, Y};
use super::linearization::{Linearization, RATES};
use super::metrics::LandingMetrics;
use super::params::{Engage, LandingParams};
use crate::model::leg::{LegTerms, Section, Side};
use crate::model::params::ParamError;
use crate::solver::stiff::{AcceptedStep, StiffSystem};
use nalgebra::Vector2;
use std::fmt;

/// Why the plant could not be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum LandingError {
    /// A parameter broke a rule.
    Parameter(ParamError),
    /// `M(q)` lost positive definiteness at time `t` (a pose far outside
    /// the model, e.g. a leg folded through itself after a crash).
    MassNotPositiveDefinite { time: f64 },
    /// A saved state whose step ahead does not fit its state.
    MalformedSnapshot,
}

impl fmt::Display for LandingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LandingError::Parameter(e) => e.fmt(f),
            LandingError::MassNotPositiveDefinite { time } => {
                write!(f, "mass matrix not positive definite at t = {time} s")
            }
            LandingError::MalformedSnapshot => write!(
                f,
                "saved state malformed: its step ahead does not end at its state"
            ),
        }
    }
}

impl std::error::Error for LandingError {}

impl From<ParamError> for LandingError {
    fn from(e: ParamError) -> Self {
        LandingError::Parameter(e)
    }
}

/// Where each part of the state sits in `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// `n = 3 + 2N`.
    pub coordinates: usize,
}

impl Layout {
    /// `q`.
    pub fn q(&self) -> std::ops::Range<usize> {
        0..self.coordinates
    }
    /// `q̇`.
    pub fn qd(&self) -> std::ops::Range<usize> {
        self.coordinates..2 * self.coordinates
    }
    /// `z_i` of foot `leg`.
    pub fn bristle(&self, leg: usize) -> usize {
        2 * self.coordinates + leg
    }
    /// `E_diss` \[J\].
    pub fn dissipated(&self) -> usize {
        2 * self.coordinates + 2
    }
    /// `E_in` \[J\].
    pub fn input(&self) -> usize {
        2 * self.coordinates + 3
    }
    /// `2n + 4`.
    pub fn dimension(&self) -> usize {
        2 * self.coordinates + 4
    }
}

/// What one evaluation of the right-hand side found, besides `q̈`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluation {
    pub deck: Deck,
    /// Right, left.
    pub feet: [FootContact; 2],
    pub levelling: Levelling,
    /// `M_R = M_L = -u/2` \[N·m\].
    pub tip_moment: f64,
    /// `T` \[N\].
    pub thrust: f64,
    /// `T A(θ) ŷ` \[N\].
    pub thrust_force: Vector2<f64>,
    /// The lateral force input `F_x` \[N\].
    pub lateral_force: f64,
    /// The vehicle torque input \[N·m\].
    pub vehicle_torque: f64,
    /// `Ė_diss` \[W\].
    pub dissipation: f64,
    /// `Ė_in` \[W\].
    pub input_power: f64,
}

/// The plant: constants, the inputs and engage time in force, and scratch.
#[derive(Clone, Debug)]
pub struct LandingPlant {
    pub params: LandingParams,
    pub section: Section,
    pub chain: Chain,
    /// Right, left (`model::leg` geometry: `p_i`, `e_i`, `I0_i`).
    pub legs: [LegTerms; 2],
    pub controller: Controller,
    /// Total mass \[kg\]: fuselage, both legs, both feet.
    pub total_mass: f64,
    pub layout: Layout,
    /// The inputs in force (set before each advance).
    pub inputs: LandingInputs,
    /// `t_engage`, once the loop is engaged (a discrete state).
    pub engaged_at: Option<f64>,
    /// The landing metrics so far (a discrete state).
    pub metrics: LandingMetrics,
    /// Accepted steps that end after this time leave the discrete states
    /// alone (the simulation applies them once its reported time has
    /// passed them; `LandingSimulation::advance_interpolating`).
    pub(super) discrete_until: f64,
    mounts: [Mount; 2],
    pub(super) kinematics: Kinematics,
    pub(super) dynamics: Dynamics,
    evaluation: Evaluation,
    pub(super) linearization: Linearization,
    /// States interpolated inside a step, for the metrics' samples and the
    /// touchdown search (allocated once).
    scratch: Vec<f64>,
}

impl LandingPlant {
    /// Validates `params` and builds the plant (all buffers allocated here).
    pub fn new(params: &LandingParams) -> Result<Self, LandingError> {
        params.validate()?;
        let section = Section::new(&params.leg);
        let chain = Chain::new(&params.chain, &section, params.leg.damping_ratio);
        let radius = params.fuselage.radius;
        let legs =
            [Side::Right, Side::Left].map(|s| LegTerms::new(s, radius, &params.leg, &section));
        let kinematics = Kinematics::new(
            params.fuselage.mass,
            params.fuselage.inertia,
            &chain,
            params.foot.mass,
        );
        let dynamics = Dynamics::new(&kinematics);
        let layout = Layout {
            coordinates: dynamics.dimension(),
        };
        let controller = Controller {
            gains: params.controller,
            activation: params.activation,
            reference: params.reference,
            gear_inertia: gear_inertia(
                params.fuselage.inertia,
                &legs,
                params.foot.mass,
                section.length,
            ),
        };
        Ok(LandingPlant {
            params: *params,
            total_mass: params.fuselage.mass + 2.0 * (section.mass() + params.foot.mass),
            layout,
            linearization: Linearization::new(
                layout.coordinates,
                layout.dimension(),
                kinematics.bodies.len(),
            ),
            section,
            controller,
            inputs: LandingInputs::default(),
            engaged_at: None,
            metrics: LandingMetrics::default(),
            discrete_until: f64::INFINITY,
            mounts: [Mount::from(&legs[0]), Mount::from(&legs[1])],
            legs,
            chain,
            kinematics,
            dynamics,
            evaluation: Evaluation::default(),
            scratch: vec![0.0; layout.dimension()],
        })
    }

    /// The leg mounts (body frame).
    pub fn mounts(&self) -> &[Mount; 2] {
        &self.mounts
    }

    /// `W = m_total g` \[N\].
    pub fn weight(&self) -> f64 {
        self.total_mass * self.params.gravity
    }

    /// The first coordinate that moves: 0, or 3 with the fuselage held.
    pub(super) fn first_free(&self) -> usize {
        if self.params.hold_fuselage {
            FUSELAGE_COORDINATES
        } else {
            0
        }
    }

    /// The bodies' motion at the last [`LandingPlant::evaluate`] (or
    /// [`LandingPlant::update_kinematics`]).
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }

    /// What the last [`LandingPlant::evaluate`] found.
    pub fn evaluation(&self) -> &Evaluation {
        &self.evaluation
    }

    /// Moves the bodies to `q`, `q̇` of `y` with `q̈ = 0` (their
    /// accelerations are then the velocity-product terms `J̇ q̇`).
    pub fn update_kinematics(&mut self, y: &[f64]) {
        self.move_bodies(y, None);
    }

    /// The feet's positions (relative to `C`) and velocities at `y`
    /// ([`Kinematics::feet`]), leaving the bodies where they are.
    pub fn feet_at(&self, y: &[f64]) -> [FootMotion; 2] {
        let layout = self.layout;
        self.kinematics
            .feet(&self.mounts, &self.chain, &y[layout.q()], &y[layout.qd()])
    }

    /// Gives the bodies at `y` the true accelerations, from the `q̈` of the
    /// last [`LandingPlant::evaluate`] (which must have been at `y`).
    pub fn accelerate_bodies(&mut self, y: &[f64]) {
        let qdd = std::mem::take(&mut self.dynamics.generalized);
        self.move_bodies(y, Some(&qdd));
        self.dynamics.generalized = qdd;
    }

    /// The bodies at `q`, `q̇` of `y`, moving with `q̈ = accelerations`
    /// (`None`: 0).
    fn move_bodies(&mut self, y: &[f64], accelerations: Option<&[f64]>) {
        let layout = self.layout;
        self.kinematics.update(
            &self.mounts,
            &self.chain,
            &y[layout.q()],
            &y[layout.qd()],
            accelerations,
        );
    }

    /// `M(q)` at the state `y` (row-major `n × n`).
    pub fn mass_matrix(&mut self, y: &[f64]) -> &[f64] {
        self.linearization.forget();
        self.update_kinematics(y);
        self.dynamics.assemble_mass_matrix(&self.kinematics);
        self.dynamics.mirror_mass_matrix();
        &self.dynamics.mass_matrix
    }

    /// Evaluates everything at `(t, y)`: the kinematics, the contacts, the
    /// command, the wrenches, `M`, `Q` and `q̈`.
    pub fn evaluate(&mut self, t: f64, y: &[f64]) -> Result<(), LandingError> {
        self.assemble(t, y, None);
        let first = self.first_free();
        self.dynamics
            .solve(first)
            .map_err(|NotPositiveDefinite| LandingError::MassNotPositiveDefinite { time: t })?;
        let rates = self.rates();
        self.linearization
            .hold(t, y, &self.dynamics.generalized, rates);
        Ok(())
    }

    /// The generalized forces `Q(t, y)` (everything of
    /// [`LandingPlant::evaluate`] but the solve): what statics set to zero.
    pub fn generalized_forces(&mut self, t: f64, y: &[f64]) -> &[f64] {
        self.assemble(t, y, None);
        &self.dynamics.generalized
    }

    /// The residual `r = Q(t, y) - M(q) a` of the equations of motion for
    /// the accelerations `a` (the bodies' d'Alembert forces taken with
    /// `q̈ = a`; `M` is neither assembled nor touched) into
    /// `dynamics.generalized`, and `ż_R, ż_L, Ė_diss, Ė_in` at `(t, y)`.
    pub(super) fn residual(&mut self, t: f64, y: &[f64], a: &[f64]) -> [f64; RATES] {
        self.assemble(t, y, Some(a));
        self.rates()
    }

    /// `ż_R, ż_L, Ė_diss, Ė_in` of the last evaluation.
    fn rates(&self) -> [f64; RATES] {
        let e = &self.evaluation;
        [
            e.feet[0].bristle_rate,
            e.feet[1].bristle_rate,
            e.dissipation,
            e.input_power,
        ]
    }

    /// The contact of a foot centred at `centre` (absolute), moving at
    /// `velocity`, with bristle state `z`, on `deck`.
    pub(super) fn foot_contact(
        &self,
        deck: &Deck,
        centre: &Vector2<f64>,
        velocity: &Vector2<f64>,
        z: f64,
    ) -> FootContact {
        let p = &self.params;
        FootContact::new(
            &p.contact,
            &p.friction,
            p.foot.radius,
            deck,
            centre,
            velocity,
            z,
        )
    }

    /// The deck, contacts, command, thrust and powers at `(t, y)` for the
    /// bodies where the last [`LandingPlant::move_bodies`] left them.
    pub(super) fn loads(&self, t: f64, y: &[f64]) -> Evaluation {
        let layout = self.layout;
        let (q, qd) = (&y[layout.q()], &y[layout.qd()]);
        let p = &self.params;
        let centre = Vector2::new(q[X], q[Y]);
        let deck = self.inputs.deck(t);
        let feet = [0, 1].map(|leg| {
            let foot = self.kinematics.foot(leg).centre;
            self.foot_contact(
                &deck,
                &(centre + foot.position),
                &foot.velocity,
                y[layout.bristle(leg)],
            )
        });
        let levelling =
            self.controller
                .command(&self.inputs, self.engaged_at, t, q[ROLL], qd[ROLL]);
        let tip_moment = -levelling.torque / 2.0;
        let thrust = p.vehicle.thrust_ratio * self.weight() + self.inputs.thrust.at(t);
        let thrust_force = thrust * (self.kinematics.attitude() * Vector2::y());
        let lateral_force = self.inputs.lateral_force.at(t);
        let vehicle_torque = self.inputs.torque.at(t);
        let mut leg_dissipation = [0.0; 2];
        let mut leg_input_power = [0.0; 2];
        for leg in 0..2 {
            let mut belt_rate = 0.0;
            for j in 0..self.chain.joints() {
                let rate = qd[self.kinematics.coordinate(leg, j)];
                leg_dissipation[leg] += self.chain.damping[j] * rate * rate;
                belt_rate += rate;
            }
            leg_dissipation[leg] += feet[leg].dissipation;
            leg_input_power[leg] = tip_moment * belt_rate + feet[leg].deck_power;
        }
        let velocity = Vector2::new(qd[X], qd[Y]);
        Evaluation {
            deck,
            feet,
            levelling,
            tip_moment,
            thrust,
            thrust_force,
            lateral_force,
            vehicle_torque,
            dissipation: leg_dissipation[0] + leg_dissipation[1],
            input_power: thrust_force.dot(&velocity)
                + lateral_force * qd[X]
                + vehicle_torque * qd[ROLL]
                + leg_input_power[0]
                + leg_input_power[1],
        }
    }

    /// The kinematics, contacts, command, wrenches and `Q` at `(t, y)`, and
    /// `M` there. With `accelerations`, the bodies move with `q̈ = a`
    /// instead of `q̈ = 0` (their d'Alembert forces and couples then hold
    /// `-M a`) and `M` is left as it was.
    fn assemble(&mut self, t: f64, y: &[f64], accelerations: Option<&[f64]>) {
        let layout = self.layout;
        self.move_bodies(y, accelerations);
        self.evaluation = self.loads(t, y);
        let e = &self.evaluation;
        let q = &y[layout.q()];
        let qd = &y[layout.qd()];
        let gravity = self.params.gravity;
        let dynamics = &mut self.dynamics;
        for (b, body) in self.kinematics.bodies.iter().enumerate() {
            dynamics.forces[b] =
                -body.mass * (body.centre.acceleration + Vector2::new(0.0, gravity));
            dynamics.torques[b] = -body.inertia * body.angular_acceleration;
        }
        dynamics.forces[0] += e.thrust_force + Vector2::new(e.lateral_force, 0.0);
        dynamics.torques[0] += e.vehicle_torque - 2.0 * e.tip_moment;
        let n_joints = self.chain.joints();
        for (leg, foot) in e.feet.iter().enumerate() {
            dynamics.torques[self.kinematics.body(leg, n_joints - 1)] += e.tip_moment;
            dynamics.forces[self.kinematics.body(leg, n_joints)] += foot.force;
        }
        dynamics.assemble_generalized_forces(&self.kinematics);
        for leg in 0..2 {
            for j in 0..n_joints {
                let k = self.kinematics.coordinate(leg, j);
                dynamics.generalized[k] -=
                    self.chain.stiffness[j] * q[k] + self.chain.damping[j] * qd[k];
            }
        }
        if accelerations.is_none() {
            self.linearization.forget();
            dynamics.assemble_mass_matrix(&self.kinematics);
        }
    }
}

impl LandingPlant {
    /// Updates the discrete states at the start `(t, y)`: the landing
    /// metrics, and the engage time when a foot is already on the deck
    /// and `controller.engage = 1`.
    pub fn accept(&mut self, t: f64, y: &[f64]) {
        self.update_discrete(t, y, None);
    }

    /// The same at a point `(t, y)` inside or at the end of the accepted
    /// `step`. When that point is the first with a foot on the deck,
    /// `landing.touchdownTime` is the time the lowest foot reached the deck
    /// on the step's dense output (located to the resolution of time by
    /// [`AcceptedStep::first_crossing`]), not the point where it was found
    /// in contact, and a loop that engages at touchdown ramps from that time
    /// (the step that found it, microseconds long at a touchdown, was
    /// integrated without the loop).
    ///
    /// Before `(t, y)`, the metrics take as many of the step's
    /// [`AcceptedStep::sample_times`] after `since` (the last point they
    /// took: the step's start, or a communication point inside the step)
    /// as keep their samples at most a quarter step apart, on the dense
    /// output. So the held peaks are sampled at most `h/4` apart inside
    /// every step `h`, whatever the communication grid, and a peak is
    /// missed by at most about a sixteenth of what the steps' ends alone
    /// could miss; communication points closer than that (1 ms against the
    /// default landing's steps of 10 ms) take no extra samples.
    pub fn accept_in_step(&mut self, since: f64, t: f64, y: &[f64], step: &AcceptedStep<'_>) {
        self.update_discrete(t, y, Some((step, since)));
    }

    /// The metrics at [`AcceptedStep::samples_between`] `since` and `t`, in
    /// order.
    fn sample_inside(&mut self, step: &AcceptedStep<'_>, since: f64, t: f64) {
        let mut scratch = std::mem::take(&mut self.scratch);
        for time in step.samples_between(since, t) {
            step.interpolate(time, &mut scratch);
            let sample = self.sample(time, &scratch);
            self.metrics.update(&sample);
        }
        self.scratch = scratch;
    }

    /// Both take the metrics' samples ([`LandingPlant::sample`]); the last
    /// evaluation and the linearization stay as they were.
    fn update_discrete(&mut self, t: f64, y: &[f64], step: Option<(&AcceptedStep<'_>, f64)>) {
        let airborne = !self.metrics.touched_down();
        if let Some((step, since)) = step {
            self.sample_inside(step, since, t);
        }
        let sample = self.sample(t, y);
        self.metrics.update(&sample);
        if let Some((step, _)) = step.filter(|_| airborne && self.metrics.touched_down()) {
            let mut scratch = std::mem::take(&mut self.scratch);
            let touchdown = step.first_crossing(|t, y| self.lowest_gap(t, y), &mut scratch);
            self.scratch = scratch;
            if let Some(touchdown) = touchdown.filter(|&time| time <= t) {
                self.metrics.touchdown_time = touchdown;
            }
        }
        if self.engaged_at.is_none()
            && self.params.activation.engage == Engage::AtTouchdown
            && self.metrics.touched_down()
        {
            self.engaged_at = Some(self.metrics.touchdown_time);
        }
    }

    /// The gap of the lower foot to the deck at `(t, y)` \[m\] (negative
    /// in contact), as [`FootContact`] measures it.
    fn lowest_gap(&self, t: f64, y: &[f64]) -> f64 {
        let deck = self.inputs.deck(t);
        let centre = Vector2::new(y[X], y[Y]);
        self.feet_at(y)
            .map(|foot| deck.height(&(centre + foot.position)))
            .into_iter()
            .fold(f64::INFINITY, f64::min)
            - self.params.foot.radius
    }
}

/// `ω₁ · 1 s`: the tolerance factor of the rates. A rate error at the
/// (relaxed) tolerance moves the positions by at most their own tolerance
/// in motions at or above the leg's first frequency `ω₁` (123 rad/s by
/// default); the faster, lightly damped tip-joint vibrations, whose rates
/// exceed the tolerance while their positions are far below it, then no
/// longer set the step (the advice of `solver::stiff`'s documentation).
fn velocity_factor(chain: &Chain) -> f64 {
    chain.first_frequency
}

impl StiffSystem for LandingPlant {
    type Error = LandingError;

    fn dimension(&self) -> usize {
        self.layout.dimension()
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), LandingError> {
        self.evaluate(t, y)?;
        let layout = self.layout;
        dy[layout.q()].copy_from_slice(&y[layout.qd()]);
        dy[layout.qd()].copy_from_slice(&self.dynamics.generalized);
        dy[2 * layout.coordinates..].copy_from_slice(&self.rates());
        Ok(())
    }

    /// Analytic in its structure, differenced in its forces:
    /// `linearization.rs`.
    fn jacobian(&mut self, t: f64, y: &[f64], jacobian: &mut [f64]) -> Result<bool, LandingError> {
        self.linearize(t, y, jacobian)?;
        Ok(true)
    }

    fn time_derivative(
        &mut self,
        t: f64,
        y: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, LandingError> {
        self.linearize_in_time(t, y, dfdt)?;
        Ok(true)
    }

    /// `q̇ = v`: the iteration matrix is solved in reduced form.
    fn second_order_coordinates(&self) -> usize {
        self.layout.coordinates
    }

    /// `E_diss` and `E_in`.
    fn quadrature_states(&self) -> usize {
        2
    }

    /// The bristle states get `solver.absoluteTolerance` scaled to their
    /// size: `|z| ≤ μ_s/σ₀` (7e-5 m by default) is a displacement of the
    /// contact point, so it is measured against the contact's own length,
    /// the foot's diameter `2 r`, as the positions are measured in metres:
    /// the factor is `μ_s/(2 σ₀ r)` (at most 1). Measured on the default
    /// landing (`benches/landing.rs`, and the 1-ms points of
    /// `tests/landing_simulation.rs`), against the leg length `l` in its
    /// place (20 times tighter, with which the bristles set the step in
    /// seven steps of ten): 491 steps instead of 707, a third less CPU,
    /// the positions at every 1-ms point within 3.1e-7 m of a run at
    /// tolerance 1e-12 (2.2e-7 m before). Against the radius: 473 steps but
    /// 5.6e-7 m; looser still gains little (the tip joints' rates then set
    /// the step).
    ///
    /// The rates `q̇` get `velocity_factor`: the tolerances are
    /// stated for positions (m, rad), and a rate error `ε` in a motion of
    /// frequency `ω` moves the positions by about `ε/ω`.
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
        factors[self.layout.qd()].fill(velocity_factor(&self.chain));
        let f = &self.params.friction;
        let diameter = 2.0 * self.params.foot.radius;
        let scale = (f.static_coefficient / (f.sigma0 * diameter)).min(1.0);
        if f.is_on() {
            for leg in 0..2 {
                factors[self.layout.bristle(leg)] = scale;
            }
        }
    }

    /// The rates' relative tolerance is relaxed by the same
    /// `velocity_factor` as their absolute one.
    fn relative_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
        factors[self.layout.qd()].fill(velocity_factor(&self.chain));
    }

    /// The discrete states after each accepted step:
    /// [`LandingPlant::accept_in_step`] (not for a step that ends after
    /// `discrete_until`).
    fn accepted_step(&mut self, step: &AcceptedStep<'_>) -> Result<(), LandingError> {
        if step.t > self.discrete_until {
            return Ok(());
        }
        self.accept_in_step(step.t_start, step.t, step.y, step);
        Ok(())
    }
}
