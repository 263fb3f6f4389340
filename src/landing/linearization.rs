//! `∂f/∂y` and `∂f/∂t` of the landing plant for the stiff integrator, from
//! the equations of motion in residual form, at a fraction of the cost of
//! differencing the whole right-hand side.
//!
//! With `y = [q, v, z, E_diss, E_in]` and `f = [v, a, ż, Ė_diss, Ė_in]`,
//! where `M(q) a = Q(t, q, v, z)`:
//!
//! - `∂q̇/∂y = [0, I, 0, 0, 0]` exactly;
//! - the energy integrals are quadratures: their columns are zero;
//! - the acceleration rows follow from differentiating `M a = Q` at the
//!   point's `a₀`: `M ∂a/∂x + (∂M/∂x) a₀ = ∂Q/∂x`, so
//!
//!   ```text
//!   ∂a/∂x = M(q)⁻¹ ∂r/∂x,     r(t, y) = Q(t, y) - M(q) a₀
//!   ```
//!
//!   `r` is the generalized force with the d'Alembert forces of the
//!   bodies moving with `q̈ = a₀` (`-m_b (J_b a₀ + J̇_b q̇)` and
//!   `-I_b j_b a₀`), with neither `M` nor its factorization. All columns
//!   of `∂r/∂x` are solved at once with the Cholesky factor of `M(q)` that
//!   the point's own evaluation left (O(n²) each, row by row over the
//!   columns).
//! - `ż` and `Ė` do not depend on `a`: their rows come with the same
//!   columns.
//!
//! The columns of `∂r/∂x` come in two kinds:
//!
//! - **Assembled** (`x`, `y`, every rate, both bristle states:
//!   [`LandingPlant::write_assembled_columns`]). What such a state moves
//!   is known in closed form: `x` and `y` move only the feet against the
//!   deck; a bristle state only its foot's friction; a rate the feet's
//!   velocities, the velocity products `J̇_b q̇` (whose slope is
//!   `2 Ĩ (v_b - v_pivot)` on each body the rate turns), its joint's
//!   damper and, for `θ̇`, the loop. Each column's body loads are
//!   projected as `Q` is, O(N); only the contacts (five evaluations a
//!   foot) and the loop are differenced, alone.
//! - **Differenced** (`θ` and the joint angles, which turn the bodies and
//!   with them `M`, the d'Alembert forces and every load): a forward
//!   difference of `r`, one O(N) pass over the chains
//!   (`Kinematics::update` with `a₀`) each. A joint angle of one leg moves
//!   only that leg's bodies: the other leg's rows of `r` and its foot's
//!   `ż` do not change, and the rows both legs share (the fuselage's
//!   `r_x`, `r_y`, `r_θ`, `Ė_diss`, `Ė_in`) are sums of one share per leg
//!   (the wrench on the leg's bodies, its dampers' and foot's powers). So
//!   one pass shifts the same joint of both legs and gives both columns,
//!   each from its own leg's rows and shares.
//!
//! So a Jacobian takes `N + 2` residual passes (the point's, `θ`'s, one per
//! joint pair: 5 for PRB 3R), where differencing every column took
//! `2N + 7` (13) and the assembled columns cost about a fifth of a pass
//! each: on the default landing's 1-ms loop, 4.5 % fewer instructions in
//! all. A plain forward-difference Jacobian evaluates the whole right-hand
//! side (kinematics, `M`, its factorization, `Q`) once per column: O(n⁴) a
//! Jacobian for `n = 3 + 2N` coordinates, against O(n³) here. The
//! increments are in `LandingPlant::increment`.

use super::contact::{ContactSlope, ContactSlopes, Deck};
use super::dynamics::Dynamics;
use super::kinematics::{Point, FUSELAGE_COORDINATES, ROLL, X, Y};
use super::plant::{Evaluation, LandingError, LandingPlant, Layout};
use crate::model::leg::rotate_quarter;
use nalgebra::Vector2;

/// `√ε = 2⁻²⁶`: the relative increment of the forward differences.
const ROOT_EPSILON: f64 = 1.0 / (1u64 << 26) as f64;

/// `ż_R, ż_L, Ė_diss, Ė_in`: the states after `q` and `v`, in order.
pub(super) const RATES: usize = 4;

/// What one leg contributes to the rows that both legs share: the
/// fuselage rows of `r` (the wrench on the leg's bodies), its foot's
/// bristle rate, and its shares of `Ė_diss` and `Ė_in`. A coordinate of
/// one leg changes nothing of the other leg's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LegShares {
    /// `F̄_x`, `F̄_y`, `M̄` of the leg's bodies.
    wrench: [f64; FUSELAGE_COORDINATES],
    /// `ż`, `Ė_diss` share, `Ė_in` share.
    bristle_rate: f64,
    dissipation: f64,
    input_power: f64,
}

impl LegShares {
    /// Both legs' shares in the last pass of `plant`.
    fn of(plant: &LandingPlant) -> [LegShares; 2] {
        let e = plant.evaluation();
        [0, 1].map(|leg| {
            let w = plant.dynamics.leg_wrenches[leg];
            LegShares {
                wrench: [w.force.x, w.force.y, w.moment],
                bristle_rate: e.feet[leg].bristle_rate,
                dissipation: e.leg_dissipation[leg],
                input_power: e.leg_input_power[leg],
            }
        })
    }
}

/// The plant's point of linearization: where its last full evaluation
/// was, with what the differences start from. Allocated once, in
/// [`Linearization::new`].
#[derive(Clone, Debug, Default)]
pub(super) struct Linearization {
    /// `t` of the point while `M`'s factor and `a₀` are those of
    /// `(t, y)`; `None` once anything has overwritten them.
    time: Option<f64>,
    /// `y` of the point.
    state: Vec<f64>,
    /// `a₀ = q̈` at the point.
    acceleration: Vec<f64>,
    /// `ż_R, ż_L, Ė_diss, Ė_in` at the point.
    rates: [f64; RATES],
    /// `r` at the point (`Q - M a₀`: zero but for rounding), once known,
    /// with each leg's shares of it.
    residual: Vec<f64>,
    shares: [LegShares; 2],
    residual_known: bool,
    /// `y + δ_j e_j`.
    argument: Vec<f64>,
    /// One column of `∂r/∂x`, then of `∂a/∂x`.
    column: Vec<f64>,
}

impl Linearization {
    /// Buffers for `coordinates` coordinates and `dimension` states.
    pub(super) fn new(coordinates: usize, dimension: usize) -> Self {
        Linearization {
            time: None,
            state: vec![0.0; dimension],
            acceleration: vec![0.0; coordinates],
            rates: [0.0; RATES],
            residual: vec![0.0; coordinates],
            shares: [LegShares::default(); 2],
            residual_known: false,
            argument: vec![0.0; dimension],
            column: vec![0.0; coordinates],
        }
    }

    /// The factor of `M` or `a₀` no longer belong to the point.
    pub(super) fn forget(&mut self) {
        self.time = None;
    }

    /// The full evaluation at `(t, y)` found `a₀` and `rates`, and left the
    /// factor of `M(q)` in the dynamics.
    pub(super) fn hold(&mut self, t: f64, y: &[f64], acceleration: &[f64], rates: [f64; RATES]) {
        self.time = Some(t);
        self.state.copy_from_slice(y);
        self.acceleration.copy_from_slice(acceleration);
        self.rates = rates;
        self.residual_known = false;
    }

    /// Whether the point is `(t, y)`, bit for bit.
    fn is_at(&self, t: f64, y: &[f64]) -> bool {
        self.time == Some(t) && self.state == y
    }

    /// `(r(x + δ) - r(x))/δ` (of the residual left in `dynamics`) into
    /// `column`, and the slopes `∂ż/∂x`, `∂Ė/∂x` from the `rates` of the
    /// shifted pass.
    fn difference(&mut self, dynamics: &Dynamics, delta: f64, rates: [f64; RATES]) -> [f64; RATES] {
        for ((c, r), r0) in self
            .column
            .iter_mut()
            .zip(&dynamics.generalized)
            .zip(&self.residual)
        {
            *c = (r - r0) / delta;
        }
        let mut slopes = [0.0; RATES];
        for ((s, rate), base) in slopes.iter_mut().zip(rates).zip(self.rates) {
            *s = (rate - base) / delta;
        }
        slopes
    }
}

impl Linearization {
    /// Column `j` (a state of leg `leg`, shifted by `delta` in the last
    /// pass, with the other leg's like state) of `∂r/∂x` and of the rate
    /// rows: the leg's own rows of `r` from the pass, the fuselage rows and
    /// the shared rates from the leg's shares, the other leg's rows zero.
    #[allow(clippy::too_many_arguments)]
    fn write_leg_column(
        &self,
        jacobian: &mut [f64],
        layout: Layout,
        dynamics: &Dynamics,
        shares: &[LegShares; 2],
        leg: usize,
        j: usize,
        delta: f64,
    ) {
        let (n, d) = (layout.coordinates, layout.dimension());
        let joints = (n - FUSELAGE_COORDINATES) / 2;
        let (now, base) = (&shares[leg], &self.shares[leg]);
        let slope = |a: f64, b: f64| (a - b) / delta;
        for i in 0..FUSELAGE_COORDINATES {
            jacobian[(n + i) * d + j] = slope(now.wrench[i], base.wrench[i]);
        }
        let own = FUSELAGE_COORDINATES + leg * joints..FUSELAGE_COORDINATES + (leg + 1) * joints;
        for i in own {
            jacobian[(n + i) * d + j] = slope(dynamics.generalized[i], self.residual[i]);
        }
        jacobian[layout.bristle(leg) * d + j] = slope(now.bristle_rate, base.bristle_rate);
        jacobian[layout.dissipated() * d + j] = slope(now.dissipation, base.dissipation);
        jacobian[layout.input() * d + j] = slope(now.input_power, base.input_power);
    }
}

impl LandingPlant {
    /// Makes `(t, y)` the point of linearization: the full evaluation
    /// there (unless it was the last one) and `r` at it. Whether `r` was
    /// computed now: then the bodies are at `y` and the last evaluation's
    /// loads are those of `(t, y)`.
    fn linearize_at(&mut self, t: f64, y: &[f64]) -> Result<bool, LandingError> {
        if !self.linearization.is_at(t, y) {
            self.evaluate(t, y)?;
        }
        let computed = !self.linearization.residual_known;
        if computed {
            let mut point = std::mem::take(&mut self.linearization);
            self.residual(t, y, &point.acceleration);
            point.residual.copy_from_slice(&self.dynamics.generalized);
            point.shares = LegShares::of(self);
            point.residual_known = true;
            self.linearization = point;
        }
        Ok(computed)
    }

    /// The forward-difference increment of state `j` at the value `yj`.
    /// The plant is affine in the bristle states (LuGre's `ż` and `F_t`
    /// are linear in `z` at fixed `q`, `v`), so their columns are exact
    /// for any increment: they take `μ_s/σ₀`, the largest sticking
    /// deflection, far above the rounding of `r` (whose terms `M a₀` reach
    /// 1e6 in violent poses). The coordinates and rates take
    /// `√ε max(|y_j|, 1)`.
    fn increment(&self, j: usize, yj: f64) -> f64 {
        let friction = &self.params.friction;
        if j >= 2 * self.layout.coordinates && friction.is_on() {
            friction.static_coefficient / friction.sigma0
        } else {
            ROOT_EPSILON * yj.abs().max(1.0)
        }
    }

    /// `∂f/∂y` at `(t, y)` into `jacobian` (row-major `d × d`).
    pub(super) fn linearize(
        &mut self,
        t: f64,
        y: &[f64],
        jacobian: &mut [f64],
    ) -> Result<(), LandingError> {
        let at_point = self.linearize_at(t, y)?;
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        let first = self.first_free();
        jacobian.fill(0.0);
        for i in 0..n {
            jacobian[i * d + n + i] = 1.0;
        }
        self.write_assembled_columns(t, y, at_point, jacobian);
        let mut point = std::mem::take(&mut self.linearization);
        point.argument.copy_from_slice(y);
        // The roll moves everything: one pass, its whole column.
        let roll = y[ROLL];
        point.argument[ROLL] = roll + self.increment(ROLL, roll);
        let delta = point.argument[ROLL] - roll;
        let rates = self.residual(t, &point.argument, &point.acceleration);
        let slopes = point.difference(&self.dynamics, delta, rates);
        for (i, c) in point.column.iter().enumerate() {
            jacobian[(n + i) * d + ROLL] = *c;
        }
        for (r, s) in slopes.iter().enumerate() {
            jacobian[(2 * n + r) * d + ROLL] = *s;
        }
        point.argument[ROLL] = roll;
        // A leg's joint angles move only that leg (and the shared rows
        // through its shares): the same joint of both legs in one pass.
        let joints = (n - FUSELAGE_COORDINATES) / 2;
        let pairs = (0..joints)
            .map(|j| FUSELAGE_COORDINATES + j)
            .map(|right| [right, right + joints]);
        for columns in pairs {
            let deltas = columns.map(|j| {
                point.argument[j] = y[j] + self.increment(j, y[j]);
                point.argument[j] - y[j]
            });
            self.residual(t, &point.argument, &point.acceleration);
            let shares = LegShares::of(self);
            for (leg, (&j, delta)) in columns.iter().zip(deltas).enumerate() {
                point.write_leg_column(jacobian, layout, &self.dynamics, &shares, leg, j, delta);
                point.argument[j] = y[j];
            }
        }
        self.linearization = point;
        // ∂a/∂x = M⁻¹ ∂r/∂x: the acceleration rows are an n × d block.
        self.dynamics
            .solve_factored_rows(first, &mut jacobian[n * d..2 * n * d], d);
        Ok(())
    }

    /// `∂f/∂t` at `(t, y)` into `dfdt`: the inputs' ramps, the deck's
    /// motion and the reference's change. Zero, without a pass, when
    /// nothing depends on `t` itself: every input held, and the loop's
    /// command constant in time
    /// ([`Controller::varies_in_time`](super::control::Controller::varies_in_time)): a still
    /// deck, as in the default landing after the loop's ramp.
    pub(super) fn linearize_in_time(
        &mut self,
        t: f64,
        y: &[f64],
        dfdt: &mut [f64],
    ) -> Result<(), LandingError> {
        if self.inputs.are_constant() && !self.controller.varies_in_time(self.engaged_at, t) {
            dfdt.fill(0.0);
            return Ok(());
        }
        self.linearize_at(t, y)?;
        let n = self.layout.coordinates;
        let first = self.first_free();
        let shifted = t + ROOT_EPSILON * t.abs().max(1.0);
        let delta = shifted - t;
        let mut point = std::mem::take(&mut self.linearization);
        let rates = self.residual(shifted, y, &point.acceleration);
        let slopes = point.difference(&self.dynamics, delta, rates);
        self.dynamics.solve_factored(first, &mut point.column);
        self.linearization = point;
        dfdt[..n].fill(0.0);
        dfdt[n..2 * n].copy_from_slice(&self.linearization.column);
        dfdt[2 * n..].copy_from_slice(&slopes);
        Ok(())
    }
}

/// What a rate `q̇_c` moves: everything along a direction (`x`, `y`), or
/// the bodies `bodies` about `pivot` (`θ`: all, about `C`; a joint: those
/// beyond it on leg `leg`).
enum RateMotion {
    Translation(Vector2<f64>),
    Rotation {
        pivot: Point,
        bodies: std::ops::Range<usize>,
        leg: Option<usize>,
    },
}

impl RateMotion {
    /// The velocity per unit rate of foot `leg`, at `foot` (relative to `C`).
    fn foot_velocity(&self, leg: usize, foot: Vector2<f64>) -> Vector2<f64> {
        match self {
            RateMotion::Translation(direction) => *direction,
            RateMotion::Rotation {
                leg: Some(turned), ..
            } if *turned != leg => Vector2::zeros(),
            RateMotion::Rotation { pivot, .. } => rotate_quarter(foot - pivot.position),
        }
    }
}

/// The rate rows of an assembled column `x`: `∂ż_R/∂x`, `∂ż_L/∂x`,
/// `∂Ė_diss/∂x`, `∂Ė_in/∂x` (its loads on the bodies are in
/// `Dynamics::forces` and `torques`).
struct ColumnRates {
    bristle_rates: [f64; 2],
    dissipation: f64,
    input_power: f64,
}

impl LandingPlant {
    /// The slopes of foot `leg`'s contact at `y` on `deck` (bodies at `y`):
    /// forward differences of [`FootContact`](super::contact::FootContact)
    /// alone along its centre, its velocity (increments `√ε max(|·|, 1)`,
    /// as the coordinates') and its bristle state ([`Self::increment`]).
    fn contact_slopes(&self, deck: &Deck, y: &[f64], leg: usize) -> ContactSlopes {
        let foot = self.kinematics.foot(leg).centre;
        let centre = Vector2::new(y[X], y[Y]) + foot.position;
        let velocity = foot.velocity;
        let z_index = self.layout.bristle(leg);
        let z = y[z_index];
        let base = self.foot_contact(deck, &centre, &velocity, z);
        let along = |vector: Vector2<f64>, axis: usize, contact: &dyn Fn(Vector2<f64>) -> _| {
            let mut moved = vector;
            moved[axis] += ROOT_EPSILON * vector[axis].abs().max(1.0);
            ContactSlope::between(&base, &contact(moved), moved[axis] - vector[axis])
        };
        let at_centre = |c: Vector2<f64>| self.foot_contact(deck, &c, &velocity, z);
        let at_velocity = |v: Vector2<f64>| self.foot_contact(deck, &centre, &v, z);
        let shifted = z + self.increment(z_index, z);
        ContactSlopes {
            position: [0, 1].map(|axis| along(centre, axis, &at_centre)),
            velocity: [0, 1].map(|axis| along(velocity, axis, &at_velocity)),
            bristle: ContactSlope::between(
                &base,
                &self.foot_contact(deck, &centre, &velocity, shifted),
                shifted - z,
            ),
        }
    }

    /// The columns of `x`, `y`, every rate and both bristle states, from
    /// what each moves: assembled, not differenced.
    ///
    /// - **`x`, `y`** move the feet against the deck and nothing else
    ///   (gravity, thrust, `M` and the loop do not see them): `∂F_i/∂x` of
    ///   each foot's contact.
    /// - **A bristle state** changes its foot's friction only.
    /// - **A rate `q̇_c`** moves the feet's velocities by `J_foot,c` (the
    ///   contacts' slopes), the d'Alembert forces through the
    ///   velocity products, the joint's damper, and, for `θ̇`, the loop's
    ///   command. Each body `b` moved by rotation `c` about its pivot `P_c`
    ///   (`C` for `θ`) carries `J̇_b q̇ = -Σ_k Ω_k² d_k` over the links `k`
    ///   from the pivot, whose rates `Ω_k` all contain `q̇_c` once, so
    ///
    ///   ```text
    ///   ∂(J̇_b q̇)/∂q̇_c = -2 Σ_k Ω_k d_k = 2 Ĩ (v_b - v_{P_c})
    ///   ```
    ///
    ///   (`v_b - v_{P_c} = Σ_k Ω_k Ĩ d_k`, `Ĩ² = -1`): the d'Alembert force
    ///   `-m_b J̇_b q̇` changes by `-2 m_b Ĩ (v_b - v_{P_c})`, from the
    ///   velocities the kinematics already hold. `x` and `y` rates turn
    ///   nothing.
    ///
    /// Each column's body loads are projected by the same
    /// [`Dynamics::assemble_generalized_forces`] as `Q`: O(N) a column,
    /// against a residual pass each (the contact's exponential, the
    /// loop, the chains' walk). The contacts and the loop are differenced
    /// alone, 5 contact evaluations a foot.
    ///
    /// With `at_point` the bodies are at `y` and the last evaluation's
    /// loads are those of `(t, y)` (the residual pass at the point was the
    /// last), so neither is computed again.
    fn write_assembled_columns(&mut self, t: f64, y: &[f64], at_point: bool, jacobian: &mut [f64]) {
        let layout = self.layout;
        let n = layout.coordinates;
        let joints = self.chain.joints();
        let e = if at_point {
            *self.evaluation()
        } else {
            self.update_kinematics(y);
            self.loads(t, y)
        };
        let slopes = [0, 1].map(|leg| self.contact_slopes(&e.deck, y, leg));
        let tip_slope = self.tip_moment_slope(t, y, &e);
        // Both belts' rates: every joint rate, right leg then left.
        let belt_rates: f64 = y[n + FUSELAGE_COORDINATES..2 * n].iter().sum();
        for column in [X, Y] {
            let feet = [0, 1].map(|leg| slopes[leg].position[column]);
            let rates = self.load_feet(&feet);
            self.write_assembled_column(jacobian, column, rates);
        }
        for leg in 0..2 {
            let mut feet = [ContactSlope::default(); 2];
            feet[leg] = slopes[leg].bristle;
            let rates = self.load_feet(&feet);
            self.write_assembled_column(jacobian, layout.bristle(leg), rates);
        }
        for c in 0..n {
            let motion = self.rate_motion(c, y);
            let feet = [0, 1].map(|leg| {
                let foot_rate =
                    motion.foot_velocity(leg, self.kinematics.foot(leg).centre.position);
                ContactSlope::along(&foot_rate, &slopes[leg].velocity)
            });
            let mut rates = self.load_feet(&feet);
            if let RateMotion::Rotation { pivot, bodies, .. } = motion {
                for b in bodies {
                    let body = &self.kinematics.bodies[b];
                    self.dynamics.forces[b] -=
                        2.0 * body.mass * rotate_quarter(body.centre.velocity - pivot.velocity);
                }
            }
            match c {
                X => rates.input_power += e.thrust_force.x + e.lateral_force,
                Y => rates.input_power += e.thrust_force.y,
                ROLL => {
                    self.dynamics.torques[0] -= 2.0 * tip_slope;
                    for leg in 0..2 {
                        self.dynamics.torques[self.kinematics.body(leg, joints - 1)] += tip_slope;
                    }
                    rates.input_power += e.vehicle_torque + tip_slope * belt_rates;
                }
                _ => {
                    rates.dissipation += 2.0 * self.chain.damping[self.joint_of(c)] * y[n + c];
                    rates.input_power += e.tip_moment;
                }
            }
            self.write_assembled_column(jacobian, n + c, rates);
            if c >= FUSELAGE_COORDINATES {
                jacobian[(n + c) * layout.dimension() + n + c] -=
                    self.chain.damping[self.joint_of(c)];
            }
        }
    }

    /// What `q̇_c` moves at `y` (bodies at `y`).
    fn rate_motion(&self, c: usize, y: &[f64]) -> RateMotion {
        let n = self.layout.coordinates;
        match c {
            X => RateMotion::Translation(Vector2::x()),
            Y => RateMotion::Translation(Vector2::y()),
            ROLL => RateMotion::Rotation {
                pivot: Point {
                    velocity: Vector2::new(y[n + X], y[n + Y]),
                    ..Point::default()
                },
                bodies: 0..self.kinematics.bodies.len(),
                leg: None,
            },
            _ => {
                let joints = self.chain.joints();
                let (leg, j) = ((c - FUSELAGE_COORDINATES) / joints, self.joint_of(c));
                RateMotion::Rotation {
                    pivot: self.kinematics.joints[leg][j],
                    bodies: self.kinematics.beyond(leg, j),
                    leg: Some(leg),
                }
            }
        }
    }

    /// The joint (`0..N`) of coordinate `c` of either leg.
    fn joint_of(&self, c: usize) -> usize {
        (c - FUSELAGE_COORDINATES) % self.chain.joints()
    }

    /// `∂M_i/∂θ̇` of the tip moments `M_i = -u/2`: the loop differenced
    /// alone, increment `√ε max(|θ̇|, 1)` (zero while it is not engaged).
    fn tip_moment_slope(&self, t: f64, y: &[f64], e: &Evaluation) -> f64 {
        let n = self.layout.coordinates;
        let rate = y[n + ROLL];
        let shifted = rate + ROOT_EPSILON * rate.abs().max(1.0);
        let command = self
            .controller
            .command(&self.inputs, self.engaged_at, t, y[ROLL], shifted);
        -(command.torque - e.levelling.torque) / (shifted - rate) / 2.0
    }

    /// Clears the body loads and applies the feet's slopes `feet` to the
    /// feet: the loads and the rates' slopes of a column, before the
    /// column's own terms.
    fn load_feet(&mut self, feet: &[ContactSlope; 2]) -> ColumnRates {
        self.dynamics.forces.fill(Vector2::zeros());
        self.dynamics.torques.fill(0.0);
        let joints = self.chain.joints();
        for (leg, slope) in feet.iter().enumerate() {
            self.dynamics.forces[self.kinematics.body(leg, joints)] = slope.force;
        }
        ColumnRates {
            bristle_rates: feet.map(|f| f.bristle_rate),
            dissipation: feet[0].dissipation + feet[1].dissipation,
            input_power: feet[0].deck_power + feet[1].deck_power,
        }
    }

    /// Projects the body loads onto the coordinates (the rows of `∂r/∂x`)
    /// and writes them, with the rates' slopes, as column `j`.
    fn write_assembled_column(&mut self, jacobian: &mut [f64], j: usize, rates: ColumnRates) {
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        self.dynamics.assemble_generalized_forces(&self.kinematics);
        for (i, value) in self.dynamics.generalized.iter().enumerate() {
            jacobian[(n + i) * d + j] = *value;
        }
        for leg in 0..2 {
            jacobian[layout.bristle(leg) * d + j] = rates.bristle_rates[leg];
        }
        jacobian[layout.dissipated() * d + j] = rates.dissipation;
        jacobian[layout.input() * d + j] = rates.input_power;
    }
}
