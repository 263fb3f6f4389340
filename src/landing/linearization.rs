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
//!   `-I_b j_b a₀`): one O(N) pass over the chains (`Kinematics::update`
//!   with `a₀`), with neither `M` nor its factorization. Each column `x`
//!   of `∂r/∂x` is a forward difference of `r`; all columns are then
//!   solved at once with the Cholesky factor of `M(q)` that the point's
//!   own evaluation left (O(n²) each, row by row over the columns).
//! - `ż` and `Ė` do not depend on `a`: their rows are forward differences
//!   of the same passes.
//! - A state of one leg (a joint angle, its rate, the foot's bristle)
//!   moves only that leg's bodies: the other leg's rows of `r` and its
//!   foot's `ż` do not change, and the rows both legs share (the
//!   fuselage's `r_x`, `r_y`, `r_θ`, `Ė_diss`, `Ė_in`) are sums of one
//!   share per leg (the wrench on the leg's bodies, its dampers' and
//!   foot's powers). So one pass shifts the same state of both legs and
//!   gives both columns, each from its own leg's rows and shares: `2N + 7`
//!   passes instead of `4N + 8`.
//!
//! A plain forward-difference Jacobian evaluates the whole right-hand side
//! (kinematics, `M`, its factorization, `Q`) once per column: O(n⁴) a
//! Jacobian for `n = 3 + 2N` coordinates, against O(n³) here, and
//! `2n + 2` evaluations against `2n + 2` residual passes that skip the
//! O(n²) assembly and O(n³) factorization. The increments are in
//! `LandingPlant::increment`.

use super::dynamics::Dynamics;
use super::kinematics::FUSELAGE_COORDINATES;
use super::plant::{LandingError, LandingPlant, Layout};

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
    /// there (unless it was the last one) and `r` at it.
    fn linearize_at(&mut self, t: f64, y: &[f64]) -> Result<(), LandingError> {
        if !self.linearization.is_at(t, y) {
            self.evaluate(t, y)?;
        }
        if !self.linearization.residual_known {
            let mut point = std::mem::take(&mut self.linearization);
            self.residual(t, y, &point.acceleration);
            point.residual.copy_from_slice(&self.dynamics.generalized);
            point.shares = LegShares::of(self);
            point.residual_known = true;
            self.linearization = point;
        }
        Ok(())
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
        self.linearize_at(t, y)?;
        let layout = self.layout;
        let (n, d) = (layout.coordinates, layout.dimension());
        let first = self.first_free();
        jacobian.fill(0.0);
        for i in 0..n {
            jacobian[i * d + n + i] = 1.0;
        }
        let mut point = std::mem::take(&mut self.linearization);
        point.argument.copy_from_slice(y);
        // The fuselage's coordinates and rates move everything: one pass a
        // column.
        for j in (0..FUSELAGE_COORDINATES).chain(n..n + FUSELAGE_COORDINATES) {
            let yj = y[j];
            point.argument[j] = yj + self.increment(j, yj);
            let delta = point.argument[j] - yj;
            let rates = self.residual(t, &point.argument, &point.acceleration);
            let slopes = point.difference(&self.dynamics, delta, rates);
            for (i, c) in point.column.iter().enumerate() {
                jacobian[(n + i) * d + j] = *c;
            }
            for (r, s) in slopes.iter().enumerate() {
                jacobian[(2 * n + r) * d + j] = *s;
            }
            point.argument[j] = yj;
        }
        // A leg's coordinates, rates and bristle state move only that leg
        // (and the shared rows through its shares): the same state of both
        // legs in one pass. The energy integrals (the last two states) are
        // quadratures.
        let joints = (n - FUSELAGE_COORDINATES) / 2;
        let pairs = (0..joints)
            .map(|j| FUSELAGE_COORDINATES + j)
            .chain((0..joints).map(|j| n + FUSELAGE_COORDINATES + j))
            .map(|right| [right, right + joints])
            .chain(std::iter::once([layout.bristle(0), layout.bristle(1)]));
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
