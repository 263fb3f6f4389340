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
//! Every column of `∂r/∂x` is assembled from what its state moves
//! ([`LandingPlant::write_assembled_columns`]), from the one residual pass
//! at the point, with only the contacts (five evaluations a foot) and the
//! loop's command differenced, alone:
//!
//! - **`x`, `y`** move only the feet against the deck; **a bristle state**
//!   only its foot's friction.
//! - **A rate** moves the feet's velocities, the velocity products
//!   `J̇_b q̇` (whose slope is `2 Ĩ (v_b − v_pivot)` on each body the rate
//!   turns), its joint's damper and, for `θ̇`, the loop.
//! - **A rotation** (`θ`, or a joint angle) turns the bodies beyond its
//!   pivot `P` rigidly: their positions, velocities and accelerations
//!   relative to `P` turn with it, `∂u_b/∂q_c = Ĩ (u_b − u_P)` for each of
//!   them (the links' rates and accelerations are sums that do not depend
//!   on `q`). So the feet move against the deck along `Ĩ (ρ_foot − P)` and
//!   `Ĩ (v_foot − v_P)`, each d'Alembert force `−m_b A_b` changes by
//!   `−m_b Ĩ (A_b − A_P)` (this is `(∂M/∂q) a₀` and the slope of the
//!   velocity products together), `θ` turns the thrust (`Ĩ F_T`) and
//!   steers the loop, and a joint's spring adds `−k_j`. The loads'
//!   projections turn too: with `D_k = Σ_{b∈B_k} (ρ_b − P_k)·F_b` over the
//!   bodies `B_k` that rotation `k` turns (the point's forces `F_b`),
//!
//!   ```text
//!   ∂Q_c'/∂q_c |_F = Σ_{b∈B_c'} ∂ρ_b × F_b − ∂P_c' × F̄_c' = −D_k,
//!   ```
//!
//!   `k` the more distal of `c` and `c'` on one chain (`θ` is proximal to
//!   every joint; zero between the legs; `Ĩu × F = −u·F`): a symmetric
//!   geometric stiffness, O(N) sums and O(N²) entries.
//!
//! The columns' body loads are projected as `Q` is, all `4N + 8` of them in
//! one pass row by row over the columns ([`ColumnLoads`]). So a Jacobian
//! takes one residual pass (the point's) and one projection, where
//! differencing `θ` and the joint angles took `N + 2` passes (5 for
//! PRB 3R) and differencing every column `2N + 7` (13): on the default
//! landing's 1-ms loop, assembling the rotations cut 7 % of the
//! instructions and projecting the columns together 5.5 % more. A plain
//! forward-difference Jacobian evaluates the whole right-hand side
//! (kinematics, `M`, its factorization, `Q`) once per column: O(n⁴) a
//! Jacobian for `n = 3 + 2N` coordinates, against O(n³) here.

use super::contact::{ContactSlope, ContactSlopes, Deck};
use super::dynamics::Dynamics;
use super::kinematics::{Kinematics, Point, FUSELAGE_COORDINATES, RIGID_BODIES, ROLL, X, Y};
use super::plant::{Evaluation, LandingError, LandingPlant};
use crate::model::leg::rotate_quarter;
use nalgebra::Vector2;

/// `√ε = 2⁻²⁶`: the relative increment of the forward differences.
const ROOT_EPSILON: f64 = 1.0 / (1u64 << 26) as f64;

/// `ż_R, ż_L, Ė_diss, Ė_in`: the states after `q` and `v`, in order.
pub(super) const RATES: usize = 4;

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
    /// `r` at the point (`Q - M a₀`: zero but for rounding), once known.
    residual: Vec<f64>,
    residual_known: bool,
    /// `D_k` of each leg's joints (module documentation), at the point.
    dot_moments: [Vec<f64>; 2],
    /// The columns' body loads.
    loads: ColumnLoads,
    /// The column of `∂r/∂t`, then of `∂a/∂t`.
    column: Vec<f64>,
}

impl Linearization {
    /// Buffers for `coordinates` coordinates, `dimension` states and
    /// `bodies` bodies.
    pub(super) fn new(coordinates: usize, dimension: usize, bodies: usize) -> Self {
        let joints = (coordinates - FUSELAGE_COORDINATES) / 2;
        Linearization {
            time: None,
            state: vec![0.0; dimension],
            acceleration: vec![0.0; coordinates],
            rates: [0.0; RATES],
            residual: vec![0.0; coordinates],
            residual_known: false,
            dot_moments: [0, 1].map(|_| vec![0.0; joints]),
            loads: ColumnLoads::new(bodies, dimension),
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
            point.residual_known = true;
            self.linearization = point;
        }
        Ok(computed)
    }

    /// The forward-difference increment of a bristle state at the value
    /// `z`. The plant is affine in the bristle states (LuGre's `ż` and
    /// `F_t` are linear in `z` at fixed `q`, `v`), so their columns are
    /// exact for any increment: they take `μ_s/σ₀`, the largest sticking
    /// deflection, far above the rounding of the contact's force; with
    /// friction off, `√ε max(|z|, 1)` (nothing depends on `z` then).
    fn bristle_increment(&self, z: f64) -> f64 {
        let friction = &self.params.friction;
        if friction.is_on() {
            friction.static_coefficient / friction.sigma0
        } else {
            ROOT_EPSILON * z.abs().max(1.0)
        }
    }

    /// `∂f/∂y` at `(t, y)` into `jacobian` (row-major `d × d`).
    pub(super) fn linearize(
        &mut self,
        t: f64,
        y: &[f64],
        jacobian: &mut [f64],
    ) -> Result<(), LandingError> {
        if !self.linearize_at(t, y)? {
            // `r` was known from an earlier pass; the bodies and loads may
            // have moved since. The point's pass again, bit for bit.
            let point = std::mem::take(&mut self.linearization);
            self.residual(t, y, &point.acceleration);
            self.linearization = point;
        }
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        jacobian.fill(0.0);
        for i in 0..n {
            jacobian[i * d + n + i] = 1.0;
        }
        self.write_assembled_columns(t, y, jacobian);
        // ∂a/∂x = M⁻¹ ∂r/∂x: the acceleration rows are an n × d block.
        self.dynamics
            .solve_factored_rows(self.first_free(), &mut jacobian[n * d..2 * n * d], d);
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

/// What a coordinate `q_c` or its rate moves: everything along a
/// direction (`x`, `y`), or the bodies `bodies` about `pivot` (`θ`: all,
/// about `C`; a joint: those beyond it on leg `leg`).
enum Motion {
    Translation(Vector2<f64>),
    Rotation {
        pivot: Point,
        bodies: std::ops::Range<usize>,
        leg: Option<usize>,
    },
}

impl Motion {
    /// The pivot of a rotation that turns foot `leg`.
    fn pivot_turning(&self, leg: usize) -> Option<&Point> {
        match self {
            Motion::Rotation {
                leg: Some(turned), ..
            } if *turned != leg => None,
            Motion::Rotation { pivot, .. } => Some(pivot),
            Motion::Translation(_) => None,
        }
    }

    /// The velocity per unit rate of foot `leg`, at `foot` (relative to
    /// `C`); for a rotation, also the foot's displacement per unit angle.
    fn foot_velocity(&self, leg: usize, foot: Vector2<f64>) -> Vector2<f64> {
        match self {
            Motion::Translation(direction) => *direction,
            Motion::Rotation { .. } => self
                .pivot_turning(leg)
                .map_or_else(Vector2::zeros, |pivot| {
                    rotate_quarter(foot - pivot.position)
                }),
        }
    }
}

/// What a rotation column needs beyond the point: the coordinate, the
/// feet's contact slopes, the tip moments' slope in `θ` and both belts'
/// rates.
struct RotationColumn<'a> {
    c: usize,
    slopes: &'a [ContactSlopes; 2],
    tip_slope: f64,
    belt_rates: f64,
}

/// The rate rows of an assembled column `x`: `∂ż_R/∂x`, `∂ż_L/∂x`,
/// `∂Ė_diss/∂x`, `∂Ė_in/∂x` (its loads on the bodies are in
/// [`ColumnLoads`]).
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
        let shifted = z + self.bristle_increment(z);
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

    /// Every column of `∂r/∂x` and of the rate rows, from what each state
    /// moves (the module documentation), with the bodies, loads and forces
    /// of the residual pass at `(t, y)` in place.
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
    /// - **A rotation `q_c`** turns what is beyond its pivot
    ///   ([`LandingPlant::load_rotation_column`]).
    ///
    /// Each column's body loads go into [`ColumnLoads`], projected onto
    /// the coordinates for all columns at once, O(N) a column, against a
    /// residual pass each (the contact's exponential, the loop, the
    /// chains' walk); the springs, dampers and the projections' own turn
    /// follow. The contacts and the loop are differenced alone, 5 contact
    /// evaluations a foot.
    fn write_assembled_columns(&mut self, t: f64, y: &[f64], jacobian: &mut [f64]) {
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        let e = *self.evaluation();
        let roll_dot_moment = self.hold_dot_moments();
        let slopes = [0, 1].map(|leg| self.contact_slopes(&e.deck, y, leg));
        let [roll_slope, rate_slope] = self.tip_moment_slopes(t, y, &e);
        // Both belts' rates: every joint rate, right leg then left.
        let belt_rates: f64 = y[n + FUSELAGE_COORDINATES..2 * n].iter().sum();
        let mut loads = std::mem::take(&mut self.linearization.loads);
        loads.clear();
        for column in [X, Y] {
            let feet = [0, 1].map(|leg| slopes[leg].position[column]);
            let rates = self.load_feet(&mut loads, column, &feet);
            self.write_column_rates(jacobian, column, rates);
        }
        for leg in 0..2 {
            let mut feet = [ContactSlope::default(); 2];
            feet[leg] = slopes[leg].bristle;
            let column = layout.bristle(leg);
            let rates = self.load_feet(&mut loads, column, &feet);
            self.write_column_rates(jacobian, column, rates);
        }
        for c in ROLL..n {
            let turn = RotationColumn {
                c,
                slopes: &slopes,
                tip_slope: roll_slope,
                belt_rates,
            };
            self.load_rotation_column(&mut loads, jacobian, &e, turn);
        }
        for c in 0..n {
            let motion = self.motion(c);
            let feet = [0, 1].map(|leg| {
                let foot_rate =
                    motion.foot_velocity(leg, self.kinematics.foot(leg).centre.position);
                ContactSlope::along(&foot_rate, &slopes[leg].velocity)
            });
            let column = n + c;
            let mut rates = self.load_feet(&mut loads, column, &feet);
            if let Motion::Rotation { pivot, bodies, .. } = motion {
                for b in bodies {
                    let body = &self.kinematics.bodies[b];
                    let slope =
                        -2.0 * body.mass * rotate_quarter(body.centre.velocity - pivot.velocity);
                    loads.add_force(b, column, slope);
                }
            }
            match c {
                X => rates.input_power += e.thrust_force.x + e.lateral_force,
                Y => rates.input_power += e.thrust_force.y,
                ROLL => {
                    self.load_tip_moments(&mut loads, column, rate_slope);
                    rates.input_power += e.vehicle_torque + rate_slope * belt_rates;
                }
                _ => {
                    rates.dissipation += 2.0 * self.chain.damping[self.joint_of(c)] * y[n + c];
                    rates.input_power += e.tip_moment;
                }
            }
            self.write_column_rates(jacobian, column, rates);
        }
        loads.project(&self.kinematics, &mut jacobian[n * d..2 * n * d]);
        self.linearization.loads = loads;
        self.add_springs_and_dampers(jacobian);
        self.add_geometric_stiffness(jacobian, roll_dot_moment);
    }

    /// The loads and rate rows of column `turn.c` (`θ` or a joint angle).
    /// The rotation turns the bodies beyond its pivot `P` rigidly, so each
    /// of their positions, velocities and accelerations relative to `P`
    /// turns, `∂u_b/∂q_c = Ĩ (u_b − u_P)`:
    ///
    /// - the feet it turns move against the deck along `Ĩ (ρ_foot − P)`
    ///   and `Ĩ (v_foot − v_P)` (their contacts' slopes);
    /// - each d'Alembert force `−m_b A_b` changes by `−m_b Ĩ (A_b − A_P)`;
    /// - `θ` turns the thrust, `∂F_T/∂θ = Ĩ F_T` (with its power
    ///   `Ĩ F_T · v_C`), and steers the loop (`turn.tip_slope`, with the
    ///   belts' power).
    ///
    /// The projections' own turn and the springs come after the
    /// projection ([`Self::add_geometric_stiffness`],
    /// [`Self::add_springs_and_dampers`]).
    fn load_rotation_column(
        &self,
        loads: &mut ColumnLoads,
        jacobian: &mut [f64],
        e: &Evaluation,
        turn: RotationColumn,
    ) {
        let c = turn.c;
        let motion = self.motion(c);
        let feet = [0, 1].map(|foot_leg| match motion.pivot_turning(foot_leg) {
            None => ContactSlope::default(),
            Some(pivot) => {
                let foot = self.kinematics.foot(foot_leg).centre;
                let slopes = &turn.slopes[foot_leg];
                let moved = rotate_quarter(foot.position - pivot.position);
                let sped = rotate_quarter(foot.velocity - pivot.velocity);
                ContactSlope::along(&moved, &slopes.position)
                    + ContactSlope::along(&sped, &slopes.velocity)
            }
        });
        let Motion::Rotation { pivot, bodies, .. } = motion else {
            unreachable!("coordinate {c} is a rotation");
        };
        let mut rates = self.load_feet(loads, c, &feet);
        for b in bodies {
            let body = &self.kinematics.bodies[b];
            let slope = -body.mass * rotate_quarter(body.centre.acceleration - pivot.acceleration);
            loads.add_force(b, c, slope);
        }
        if c == ROLL {
            let turned_thrust = rotate_quarter(e.thrust_force);
            loads.add_force(0, c, turned_thrust);
            self.load_tip_moments(loads, c, turn.tip_slope);
            rates.input_power +=
                turned_thrust.dot(&pivot.velocity) + turn.tip_slope * turn.belt_rates;
        }
        self.write_column_rates(jacobian, c, rates);
    }

    /// The turn of the loads' projections (module documentation): in
    /// column `c` (`θ` or a joint angle) and row `c'`, `−D_k` with `k` the
    /// more distal of the two on one chain (`θ` is proximal to every
    /// joint), zero between the legs; `roll_dot_moment` is `D_θ`.
    fn add_geometric_stiffness(&self, jacobian: &mut [f64], roll_dot_moment: f64) {
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        let joints = self.chain.joints();
        let at = |row: usize, column: usize| (n + row) * d + column;
        jacobian[at(ROLL, ROLL)] -= roll_dot_moment;
        for (leg, moments) in self.linearization.dot_moments.iter().enumerate() {
            for (j, moment) in moments.iter().enumerate() {
                let c = self.kinematics.coordinate(leg, j);
                jacobian[at(c, ROLL)] -= moment;
                jacobian[at(ROLL, c)] -= moment;
                for k in 0..joints {
                    jacobian[at(self.kinematics.coordinate(leg, k), c)] -= moments[j.max(k)];
                }
            }
        }
    }

    /// The joints' springs `−k_j` in the angle columns and dampers `−d_j`
    /// in the rate columns, each on its own row (`Q_c` holds
    /// `−k_j q_c − d_j q̇_c`).
    fn add_springs_and_dampers(&self, jacobian: &mut [f64]) {
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        for c in FUSELAGE_COORDINATES..n {
            let j = self.joint_of(c);
            jacobian[(n + c) * d + c] -= self.chain.stiffness[j];
            jacobian[(n + c) * d + n + c] -= self.chain.damping[j];
        }
    }

    /// `D_k = Σ_{b∈B_k} (ρ_b − P_k)·F_b` of every joint into the
    /// linearization, from the body forces of the point's pass (suffix
    /// sums from each foot in); returns `D_θ = Σ_b ρ_b·F_b`.
    fn hold_dot_moments(&mut self) -> f64 {
        let (bodies, forces) = (&self.kinematics.bodies, &self.dynamics.forces);
        let dot_moment = |b: usize| bodies[b].centre.position.dot(&forces[b]);
        let joints = self.chain.joints();
        let mut total: f64 = (0..RIGID_BODIES).map(dot_moment).sum();
        for (leg, moments) in self.linearization.dot_moments.iter_mut().enumerate() {
            let first = self.kinematics.body(leg, 0);
            let mut sum = dot_moment(first + joints);
            let mut force = forces[first + joints];
            for j in (0..joints).rev() {
                sum += dot_moment(first + j);
                force += forces[first + j];
                moments[j] = sum - self.kinematics.joints[leg][j].position.dot(&force);
            }
            total += sum;
        }
        total
    }

    /// What `q_c` and `q̇_c` move (bodies at the point).
    fn motion(&self, c: usize) -> Motion {
        match c {
            X => Motion::Translation(Vector2::x()),
            Y => Motion::Translation(Vector2::y()),
            ROLL => Motion::Rotation {
                pivot: self.kinematics.bodies[0].centre,
                bodies: 0..self.kinematics.bodies.len(),
                leg: None,
            },
            _ => {
                let joints = self.chain.joints();
                let (leg, j) = ((c - FUSELAGE_COORDINATES) / joints, self.joint_of(c));
                Motion::Rotation {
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

    /// `∂M_i/∂θ` and `∂M_i/∂θ̇` of the tip moments `M_i = -u/2`: the loop
    /// differenced alone in each, increments `√ε max(|·|, 1)` (zero while
    /// it is not engaged).
    fn tip_moment_slopes(&self, t: f64, y: &[f64], e: &Evaluation) -> [f64; 2] {
        let n = self.layout.coordinates;
        let (roll, rate) = (y[ROLL], y[n + ROLL]);
        let slope = |roll: f64, rate: f64, delta: f64| {
            let command = self
                .controller
                .command(&self.inputs, self.engaged_at, t, roll, rate);
            -(command.torque - e.levelling.torque) / delta / 2.0
        };
        let shifted_roll = roll + ROOT_EPSILON * roll.abs().max(1.0);
        let shifted_rate = rate + ROOT_EPSILON * rate.abs().max(1.0);
        [
            slope(shifted_roll, rate, shifted_roll - roll),
            slope(roll, shifted_rate, shifted_rate - rate),
        ]
    }

    /// Adds tip moments `moment` on both legs' tips, against the fuselage,
    /// to column `column`.
    fn load_tip_moments(&self, loads: &mut ColumnLoads, column: usize, moment: f64) {
        let joints = self.chain.joints();
        loads.add_torque(0, column, -2.0 * moment);
        for leg in 0..2 {
            loads.add_torque(self.kinematics.body(leg, joints - 1), column, moment);
        }
    }

    /// Applies the feet's slopes `feet` to the feet in column `column`:
    /// the column's loads and rates' slopes, before its own terms.
    fn load_feet(
        &self,
        loads: &mut ColumnLoads,
        column: usize,
        feet: &[ContactSlope; 2],
    ) -> ColumnRates {
        let joints = self.chain.joints();
        for (leg, slope) in feet.iter().enumerate() {
            loads.add_force(self.kinematics.body(leg, joints), column, slope.force);
        }
        ColumnRates {
            bristle_rates: feet.map(|f| f.bristle_rate),
            dissipation: feet[0].dissipation + feet[1].dissipation,
            input_power: feet[0].deck_power + feet[1].deck_power,
        }
    }

    /// Writes the rates' slopes of column `j` (the rows of `ż`, `Ė`).
    fn write_column_rates(&self, jacobian: &mut [f64], j: usize, rates: ColumnRates) {
        let layout = self.layout;
        let d = layout.dimension();
        for leg in 0..2 {
            jacobian[layout.bristle(leg) * d + j] = rates.bristle_rates[leg];
        }
        jacobian[layout.dissipated() * d + j] = rates.dissipation;
        jacobian[layout.input() * d + j] = rates.input_power;
    }
}

/// The body loads of every column of `∂r/∂x` at once, body-major (`width`
/// columns a body, forces split by axis), projected onto the coordinates
/// in one pass as [`Dynamics::assemble_generalized_forces`] projects one
/// set: `Q_x = Σ F_x`, `Q_y = Σ F_y`, `Q_θ = Σ (τ + ρ × F)`, and for each
/// joint the set beyond it, `M̄ − P × F̄`. Row by row over the columns,
/// the projection of all `2n + 2` columns costs about what a few
/// single-column projections did (5.5 % of the default landing's
/// instructions saved), and the columns need no clearing of their own.
#[derive(Clone, Debug, Default)]
pub(super) struct ColumnLoads {
    width: usize,
    force_x: Vec<f64>,
    force_y: Vec<f64>,
    torque: Vec<f64>,
    /// `F̄_x`, `F̄_y`, `M̄` of a leg's set, a row each.
    set: [Vec<f64>; 3],
}

impl ColumnLoads {
    /// Room for `bodies` bodies and `width` columns.
    pub(super) fn new(bodies: usize, width: usize) -> Self {
        ColumnLoads {
            width,
            force_x: vec![0.0; bodies * width],
            force_y: vec![0.0; bodies * width],
            torque: vec![0.0; bodies * width],
            set: [0, 1, 2].map(|_| vec![0.0; width]),
        }
    }

    fn clear(&mut self) {
        self.force_x.fill(0.0);
        self.force_y.fill(0.0);
        self.torque.fill(0.0);
    }

    fn add_force(&mut self, body: usize, column: usize, force: Vector2<f64>) {
        let k = body * self.width + column;
        self.force_x[k] += force.x;
        self.force_y[k] += force.y;
    }

    fn add_torque(&mut self, body: usize, column: usize, torque: f64) {
        self.torque[body * self.width + column] += torque;
    }

    /// `Q` of every column into `rows` (the `n` acceleration rows of the
    /// Jacobian, `width` wide), from the bodies of `kinematics`.
    fn project(&mut self, kinematics: &Kinematics, rows: &mut [f64]) {
        let w = self.width;
        let joints = kinematics.joint_count();
        debug_assert_eq!(self.force_x.len(), kinematics.bodies.len() * w);
        let (fuselage_rows, joint_rows) = rows.split_at_mut(FUSELAGE_COORDINATES * w);
        fuselage_rows.fill(0.0);
        let (row_x, rest) = fuselage_rows.split_at_mut(w);
        let (row_y, row_roll) = rest.split_at_mut(w);
        let (force_x, force_y, torque) = (&self.force_x, &self.force_y, &self.torque);
        // Adds body `b`'s loads to a set's force and moment (about `C`).
        let add = |b: usize, sx: &mut [f64], sy: &mut [f64], sm: &mut [f64]| {
            let rho = kinematics.bodies[b].centre.position;
            let span = b * w..(b + 1) * w;
            let loads = force_x[span.clone()]
                .iter()
                .zip(&force_y[span.clone()])
                .zip(&torque[span]);
            for ((((fx, fy), tau), (x, y)), m) in
                loads.zip(sx.iter_mut().zip(sy.iter_mut())).zip(sm)
            {
                *x += fx;
                *y += fy;
                *m += tau + rho.x * fy - rho.y * fx;
            }
        };
        for b in 0..RIGID_BODIES {
            add(b, row_x, row_y, row_roll);
        }
        let [set_x, set_y, set_m] = &mut self.set;
        for leg in 0..2 {
            set_x.fill(0.0);
            set_y.fill(0.0);
            set_m.fill(0.0);
            let first = kinematics.body(leg, 0);
            add(first + joints, set_x, set_y, set_m);
            for j in (0..joints).rev() {
                add(first + j, set_x, set_y, set_m);
                let pivot = kinematics.joints[leg][j].position;
                let row = &mut joint_rows[(leg * joints + j) * w..][..w];
                for (((q, x), y), m) in row.iter_mut().zip(&*set_x).zip(&*set_y).zip(&*set_m) {
                    *q = m - (pivot.x * y - pivot.y * x);
                }
            }
            for (total, set) in [
                (&mut *row_x, &*set_x),
                (&mut *row_y, &*set_y),
                (&mut *row_roll, &*set_m),
            ] {
                for (t, s) in total.iter_mut().zip(set) {
                    *t += s;
                }
            }
        }
    }
}
