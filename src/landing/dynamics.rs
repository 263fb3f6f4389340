//! Mass matrix and generalized forces of the floating two-chain system, and
//! the solve for `q̈` (LANDING.md §1), exact and in O(n²).
//!
//! Every coordinate moves a set of bodies rigidly: `x` and `y` translate all
//! of them; `θ` turns all of them about `C`; joint `j` of leg `i` turns the
//! bodies beyond it (segments `j..N` and the foot, set `B_ij`) about its
//! pivot `P_ij`. With positions `ρ_b` relative to `C`, the Jacobian columns
//! are `x̂`, `ŷ` and `Ĩ (ρ_b - P_c)` (with `P_θ = 0`), and the angle
//! Jacobians are 1 for the rotations that move a body. So
//! `M = Σ_b (m_b J_bᵀ J_b + I_b j_bᵀ j_b)` has the entries, for rotations
//! `c`, `d` with `B_d ⊆ B_c` (the sets are nested along a leg; different legs
//! share no bodies, so their block is zero),
//!
//! ```text
//! M_cd = Σ_{b∈B_d} m_b (ρ_b - P_c)·(ρ_b - P_d) + I_b
//!      = S2_d - S1_d·(P_c + P_d) + S0_d P_c·P_d
//! M_xc = -(S1_c - S0_c P_c)_y,   M_yc = (S1_c - S0_c P_c)_x
//! M_xx = M_yy = S0_θ,            M_xy = 0
//! ```
//!
//! with the moments of each set `S0 = Σ m_b`, `S1 = Σ m_b ρ_b`,
//! `S2 = Σ (m_b |ρ_b|² + I_b)`: suffix sums along each chain, O(N), then O(1)
//! per entry. The generalized forces follow the same way from the wrench
//! `(F_b, τ_b)` on each body (applied force at its centre of mass and
//! couple), with `F̄ = Σ_{b∈B} F_b` and `M̄ = Σ_{b∈B} (τ_b + ρ_b × F_b)`:
//!
//! ```text
//! Q_x = F̄_x,   Q_y = F̄_y,   Q_c = M̄_c - P_c × F̄_c
//! ```
//!
//! The velocity-quadratic terms enter as the d'Alembert force
//! `-m_b (J̇_b q̇)` of each body (`J̇_b q̇` from `Kinematics::update` with
//! `q̈ = 0`; the angle Jacobians are constant, so the rotations add no such
//! term): `Σ_b J_bᵀ m_b (J_b q̈ + J̇_b q̇) = Σ_b J_bᵀ F_b` is Lagrange's
//! equations of this system (Kane's form: T. R. Kane and D. A. Levinson,
//! *Dynamics: Theory and Applications*, McGraw-Hill 1985, ch. 6).
//!
//! `M q̈ = Q` is solved by an in-place Cholesky factorization (n³/6
//! multiplications, on the buffer allocated at construction). With the
//! fuselage held only the joint block is factored and solved.

use super::kinematics::{cross, Body, Kinematics, FUSELAGE_COORDINATES, RIGID_BODIES, ROLL, X, Y};
use crate::dense::{axpy, dot};
use nalgebra::Vector2;

/// `S0`, `S1`, `S2` of a set of bodies about `C`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct MassMoments {
    mass: f64,
    first: Vector2<f64>,
    second: f64,
}

/// `F̄` and `M̄` (about `C`) of a set of bodies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    pub force: Vector2<f64>,
    pub moment: f64,
}

/// `M` was not positive definite (a pose far outside the model).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NotPositiveDefinite;

/// Buffers of the mass matrix and the generalized forces.
#[derive(Clone, Debug, PartialEq)]
pub struct Dynamics {
    /// `n = 3 + 2N`.
    n: usize,
    /// Per leg, the moments of `B_ij` for each joint.
    moments: [Vec<MassMoments>; 2],
    /// Per leg, the wrench on `B_ij` for each joint.
    wrenches: [Vec<Wrench>; 2],
    /// Per leg, the wrench on all its bodies (segments and foot): its
    /// share of the fuselage rows `Q_x`, `Q_y`, `Q_θ`.
    pub leg_wrenches: [Wrench; 2],
    /// Applied force on each body at its centre of mass \[N\] (set by the caller).
    pub forces: Vec<Vector2<f64>>,
    /// Applied couple on each body \[N·m\] (set by the caller).
    pub torques: Vec<f64>,
    /// `M` row-major `n × n`, its lower triangle (overwritten by the
    /// solve's factor).
    pub mass_matrix: Vec<f64>,
    /// `Q`; after [`Dynamics::solve`], `q̈`.
    pub generalized: Vec<f64>,
}

impl Dynamics {
    /// Buffers for `kinematics`' bodies.
    pub fn new(kinematics: &Kinematics) -> Self {
        let joints = kinematics.joint_count();
        let n = FUSELAGE_COORDINATES + 2 * joints;
        let bodies = kinematics.bodies.len();
        Dynamics {
            n,
            moments: [
                vec![MassMoments::default(); joints],
                vec![MassMoments::default(); joints],
            ],
            wrenches: [
                vec![Wrench::default(); joints],
                vec![Wrench::default(); joints],
            ],
            leg_wrenches: [Wrench::default(); 2],
            forces: vec![Vector2::zeros(); bodies],
            torques: vec![0.0; bodies],
            mass_matrix: vec![0.0; n * n],
            generalized: vec![0.0; n],
        }
    }

    /// `n`.
    pub fn dimension(&self) -> usize {
        self.n
    }

    /// Fills the lower triangle (with the diagonal) of
    /// [`Dynamics::mass_matrix`] at `kinematics`' pose, all the Cholesky
    /// factorization reads; the upper triangle is left zero
    /// ([`Dynamics::mirror_mass_matrix`] completes `M`).
    pub fn assemble_mass_matrix(&mut self, kinematics: &Kinematics) {
        let n = self.n;
        let mut total = MassMoments::default();
        for body in &kinematics.bodies[..RIGID_BODIES] {
            add_body(&mut total, body);
        }
        for leg in 0..2 {
            let mut set = MassMoments::default();
            add_body(&mut set, kinematics.foot(leg));
            for joint in (0..kinematics.joint_count()).rev() {
                add_body(&mut set, &kinematics.bodies[kinematics.body(leg, joint)]);
                self.moments[leg][joint] = set;
            }
            total.mass += set.mass;
            total.first += set.first;
            total.second += set.second;
        }
        let m = &mut self.mass_matrix;
        m.fill(0.0);
        m[X * n + X] = total.mass;
        m[Y * n + Y] = total.mass;
        m[ROLL * n + X] = -total.first.y;
        m[ROLL * n + Y] = total.first.x;
        m[ROLL * n + ROLL] = total.second;
        for leg in 0..2 {
            let pivots = &kinematics.joints[leg];
            for (j, set) in self.moments[leg].iter().enumerate() {
                let c = kinematics.coordinate(leg, j);
                let pivot = pivots[j].position;
                let lever = set.first - set.mass * pivot;
                m[c * n + X] = -lever.y;
                m[c * n + Y] = lever.x;
                m[c * n + ROLL] = set.second - set.first.dot(&pivot);
                for (k, deeper) in self.moments[leg].iter().enumerate().skip(j) {
                    let d = kinematics.coordinate(leg, k);
                    let other = pivots[k].position;
                    m[d * n + c] = deeper.second - deeper.first.dot(&(pivot + other))
                        + deeper.mass * pivot.dot(&other);
                }
            }
        }
    }

    /// Copies the lower triangle of [`Dynamics::mass_matrix`] into its
    /// upper one: the whole symmetric `M` after
    /// [`Dynamics::assemble_mass_matrix`], which writes only what the
    /// factorization reads.
    pub fn mirror_mass_matrix(&mut self) {
        let n = self.n;
        let m = &mut self.mass_matrix;
        for row in 0..n {
            for col in 0..row {
                m[col * n + row] = m[row * n + col];
            }
        }
    }

    /// Fills [`Dynamics::generalized`] with `Q` from the body wrenches
    /// [`Dynamics::forces`] and [`Dynamics::torques`].
    pub fn assemble_generalized_forces(&mut self, kinematics: &Kinematics) {
        let (forces, torques, bodies) = (&self.forces, &self.torques, &kinematics.bodies);
        let wrench_of = |b: usize| Wrench {
            force: forces[b],
            moment: torques[b] + cross(&bodies[b].centre.position, &forces[b]),
        };
        let mut total = (0..RIGID_BODIES)
            .map(wrench_of)
            .fold(Wrench::default(), sum);
        // Each leg's bodies (segments 1..N, then the foot) are contiguous:
        // the sets `B_ij` are their suffix sums, from the foot in.
        let joints = kinematics.joint_count();
        for (leg, wrenches) in self.wrenches.iter_mut().enumerate() {
            let first = kinematics.body(leg, 0);
            let wrenches = &mut wrenches[..joints];
            let mut set = wrench_of(first + joints);
            for (joint, wrench) in wrenches.iter_mut().enumerate().rev() {
                set = sum(set, wrench_of(first + joint));
                *wrench = set;
            }
            self.leg_wrenches[leg] = set;
            total = sum(total, set);
        }
        let q = &mut self.generalized;
        q[X] = total.force.x;
        q[Y] = total.force.y;
        q[ROLL] = total.moment;
        for (leg, wrenches) in self.wrenches.iter().enumerate() {
            let rows = &mut q[kinematics.coordinate(leg, 0)..][..joints];
            for ((row, set), pivot) in rows.iter_mut().zip(wrenches).zip(&kinematics.joints[leg]) {
                *row = set.moment - cross(&pivot.position, &set.force);
            }
        }
    }

    /// Solves `M q̈ = Q` for the coordinates `first..n` (the others are
    /// locked: their `q̈` is set to 0), leaving `q̈` in
    /// [`Dynamics::generalized`] and the Cholesky factor of `M` in the lower
    /// triangle of [`Dynamics::mass_matrix`] (for [`Dynamics::solve_factored`]).
    pub fn solve(&mut self, first: usize) -> Result<(), NotPositiveDefinite> {
        self.factorize(first)?;
        let mut b = std::mem::take(&mut self.generalized);
        self.solve_factored(first, &mut b);
        self.generalized = b;
        Ok(())
    }

    /// The in-place Cholesky factorization `M = L Lᵀ` of the block
    /// `first..n`, `L` in the lower triangle (row-major); each column
    /// divides by its pivot once and multiplies by the reciprocal after.
    fn factorize(&mut self, first: usize) -> Result<(), NotPositiveDefinite> {
        let n = self.n;
        let a = &mut self.mass_matrix;
        for j in first..n {
            let row_j = &mut a[j * n..(j + 1) * n];
            let diagonal = row_j[j] - dot(&row_j[first..j], &row_j[first..j]);
            if diagonal <= 0.0 || !diagonal.is_finite() {
                return Err(NotPositiveDefinite);
            }
            let pivot = diagonal.sqrt();
            row_j[j] = pivot;
            let reciprocal = 1.0 / pivot;
            for i in j + 1..n {
                let (upper, lower) = a.split_at_mut(i * n);
                let row_j = &upper[j * n..(j + 1) * n];
                let row_i = &mut lower[..n];
                row_i[j] = (row_i[j] - dot(&row_i[first..j], &row_j[first..j])) * reciprocal;
            }
        }
        Ok(())
    }

    /// Solves `M x = b` for the coordinates `first..n` with the factor of
    /// the last [`Dynamics::solve`] (`b[..first]` is set to 0): `L w = b`,
    /// then `Lᵀ x = w`, O(n²). (One right-hand side, the solve of every
    /// evaluation: by dot products, 13 % faster on the default landing than
    /// [`Dynamics::solve_factored_rows`] with a width of 1.)
    pub fn solve_factored(&self, first: usize, b: &mut [f64]) {
        let n = self.n;
        let a = &self.mass_matrix;
        b[..first].fill(0.0);
        for i in first..n {
            let row = &a[i * n..(i + 1) * n];
            b[i] = (b[i] - dot(&row[first..i], &b[first..i])) / row[i];
        }
        for i in (first..n).rev() {
            let mut value = b[i];
            for k in i + 1..n {
                value -= a[k * n + i] * b[k];
            }
            b[i] = value / a[i * n + i];
        }
    }

    /// Solves `M X = B` for `width` right-hand sides at once: `B` is
    /// row-major `n × width` (row `i` at `i * width`), overwritten by `X`;
    /// rows `..first` are set to 0. Each substitution updates whole rows,
    /// which vectorizes over the right-hand sides.
    pub fn solve_factored_rows(&self, first: usize, b: &mut [f64], width: usize) {
        let n = self.n;
        let a = &self.mass_matrix;
        b[..first * width].fill(0.0);
        for i in first..n {
            let (done, rest) = b.split_at_mut(i * width);
            let row = &mut rest[..width];
            for k in first..i {
                axpy(-a[i * n + k], &done[k * width..(k + 1) * width], row);
            }
            let reciprocal = 1.0 / a[i * n + i];
            row.iter_mut().for_each(|x| *x *= reciprocal);
        }
        for i in (first..n).rev() {
            let (head, done) = b.split_at_mut((i + 1) * width);
            let row = &mut head[i * width..];
            for k in i + 1..n {
                axpy(
                    -a[k * n + i],
                    &done[(k - i - 1) * width..(k - i) * width],
                    row,
                );
            }
            let reciprocal = 1.0 / a[i * n + i];
            row.iter_mut().for_each(|x| *x *= reciprocal);
        }
    }
}

fn add_body(set: &mut MassMoments, body: &Body) {
    let position = &body.centre.position;
    set.mass += body.mass;
    set.first += body.mass * position;
    set.second += body.mass * position.norm_squared() + body.inertia;
}

fn sum(a: Wrench, b: Wrench) -> Wrench {
    Wrench {
        force: a.force + b.force,
        moment: a.moment + b.moment,
    }
}
