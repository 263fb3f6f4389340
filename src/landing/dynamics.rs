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
//! `M q̈ = Q` is solved by an in-place Cholesky factorization, on the
//! buffer allocated at construction. The legs share no bodies, so `M` is an
//! arrowhead of blocks: the fuselage's `F` (`x`, `y`, `θ`), each leg's
//! `D_l`, the couplings `B_l` between them, and nothing between the legs.
//! Eliminated legs first and the fuselage last, an order that creates no
//! fill (A. George and J. W. H. Liu, *Computer Solution of Large Sparse
//! Positive Definite Systems*, Prentice-Hall 1981), the factor keeps
//! that shape:
//!
//! ```text
//! D_l = L_l L_lᵀ,   W_l = L_l⁻¹ B_l,   F − Σ_l W_lᵀ W_l = L_F L_Fᵀ
//! L u = b:   u_l = L_l⁻¹ b_l,          u_F = L_F⁻¹ (b_F − Σ_l W_lᵀ u_l)
//! Lᵀ x = u:  x_F = L_F⁻ᵀ u_F,          x_l = L_l⁻ᵀ (u_l − W_l x_F)
//! ```
//!
//! and fits the lower triangle where `M` was (`L_l` in the legs' blocks,
//! `W_l` where `B_l` was, `L_F` in the fuselage's): `N³/3 + O(N²)`
//! multiplications against `(2N + 3)³/6` for the whole matrix, 14 % fewer
//! instructions on the uniform chain with N = 10 in 1-ms steps, 4 % fewer
//! per step at PRB 3R. With the fuselage held only the legs' blocks are
//! factored and solved.

use super::kinematics::{cross, Body, Kinematics, FUSELAGE_COORDINATES, RIGID_BODIES, ROLL, X, Y};
use crate::dense::{axpy, dot};
use nalgebra::Vector2;
use std::ops::Range;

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

    /// The in-place Cholesky factorization of `M` in the arrowhead order of
    /// the module documentation: each leg's block, its coupling `W_l`,
    /// then (fuselage free, `first` = 0) the fuselage's Schur complement;
    /// with the fuselage held (`first` = 3) the legs' blocks alone.
    fn factorize(&mut self, first: usize) -> Result<(), NotPositiveDefinite> {
        let free = fuselage_free(first);
        let n = self.n;
        for leg in 0..2 {
            let rows = self.leg_rows(leg);
            factorize_block(&mut self.mass_matrix, n, rows.clone())?;
            if free {
                couple(&mut self.mass_matrix, n, rows);
            }
        }
        if free {
            let a = &mut self.mass_matrix;
            let mut schur = [0.0; 6];
            for row in a[FUSELAGE_COORDINATES * n..].chunks_exact(n) {
                let w = &row[..FUSELAGE_COORDINATES];
                for (k, (i, j)) in FUSELAGE_LOWER.iter().enumerate() {
                    schur[k] += w[*i] * w[*j];
                }
            }
            for (k, (i, j)) in FUSELAGE_LOWER.iter().enumerate() {
                a[i * n + j] -= schur[k];
            }
            factorize_block(a, n, 0..FUSELAGE_COORDINATES)?;
        }
        Ok(())
    }

    /// The coordinates of leg `leg`'s joints, `3 + leg·N .. 3 + (leg + 1)·N`.
    fn leg_rows(&self, leg: usize) -> Range<usize> {
        let joints = (self.n - FUSELAGE_COORDINATES) / 2;
        let start = FUSELAGE_COORDINATES + leg * joints;
        start..start + joints
    }

    /// Solves `M x = b` for the coordinates `first..n` (0 or 3) with the
    /// factor of the last [`Dynamics::solve`] (`b[..first]` is set to 0):
    /// `L u = b`, then `Lᵀ x = u`, in the arrowhead order, O(n²). (One
    /// right-hand side, the solve of every evaluation: by dot products,
    /// 13 % faster on the default landing than
    /// [`Dynamics::solve_factored_rows`] with a width of 1.)
    pub fn solve_factored(&self, first: usize, b: &mut [f64]) {
        let free = fuselage_free(first);
        let (n, a) = (self.n, &self.mass_matrix);
        if !free {
            b[..FUSELAGE_COORDINATES].fill(0.0);
        }
        for leg in 0..2 {
            forward(a, n, self.leg_rows(leg), b);
        }
        if free {
            let (fuselage, joints) = b.split_at_mut(FUSELAGE_COORDINATES);
            for (row, u) in a[FUSELAGE_COORDINATES * n..].chunks_exact(n).zip(&*joints) {
                axpy(-u, &row[..FUSELAGE_COORDINATES], fuselage);
            }
            forward(a, n, 0..FUSELAGE_COORDINATES, b);
            backward(a, n, 0..FUSELAGE_COORDINATES, b);
            let (fuselage, joints) = b.split_at_mut(FUSELAGE_COORDINATES);
            for (row, u) in a[FUSELAGE_COORDINATES * n..].chunks_exact(n).zip(joints) {
                *u -= dot(&row[..FUSELAGE_COORDINATES], fuselage);
            }
        }
        for leg in 0..2 {
            backward(a, n, self.leg_rows(leg), b);
        }
    }

    /// Solves `M X = B` for `width` right-hand sides at once, as
    /// [`Dynamics::solve_factored`]: `B` is row-major `n × width` (row `i`
    /// at `i * width`), overwritten by `X`; rows `..first` are set to 0.
    /// Each substitution updates whole rows, which vectorizes over the
    /// right-hand sides.
    pub fn solve_factored_rows(&self, first: usize, b: &mut [f64], width: usize) {
        let free = fuselage_free(first);
        let (n, a) = (self.n, &self.mass_matrix);
        let fuselage_len = FUSELAGE_COORDINATES * width;
        if !free {
            b[..fuselage_len].fill(0.0);
        }
        for leg in 0..2 {
            forward_rows(a, n, self.leg_rows(leg), b, width);
        }
        if free {
            let (fuselage, joints) = b.split_at_mut(fuselage_len);
            let couplings = a[FUSELAGE_COORDINATES * n..].chunks_exact(n);
            for (row, u) in couplings.clone().zip(joints.chunks_exact(width)) {
                for (w, target) in row.iter().zip(fuselage.chunks_exact_mut(width)) {
                    axpy(-w, u, target);
                }
            }
            forward_rows(a, n, 0..FUSELAGE_COORDINATES, b, width);
            backward_rows(a, n, 0..FUSELAGE_COORDINATES, b, width);
            let (fuselage, joints) = b.split_at_mut(fuselage_len);
            for (row, u) in couplings.zip(joints.chunks_exact_mut(width)) {
                for (w, x) in row.iter().zip(fuselage.chunks_exact(width)) {
                    axpy(-w, x, u);
                }
            }
        }
        for leg in 0..2 {
            backward_rows(a, n, self.leg_rows(leg), b, width);
        }
    }
}

/// `(i, j)` of the fuselage block's lower triangle, `j ≤ i < 3`.
const FUSELAGE_LOWER: [(usize, usize); 6] = [(0, 0), (1, 0), (1, 1), (2, 0), (2, 1), (2, 2)];

/// Whether the solves' `first` (0, or 3 with the fuselage held) leaves the
/// fuselage free.
fn fuselage_free(first: usize) -> bool {
    debug_assert!(
        first == 0 || first == FUSELAGE_COORDINATES,
        "first free coordinate {first} is neither 0 nor {FUSELAGE_COORDINATES}"
    );
    first == 0
}

/// The in-place Cholesky factorization `A = L Lᵀ` of the diagonal block
/// `rows × rows` of the row-major `n × n` matrix `a`, `L` in its lower
/// triangle; each column divides by its pivot once and multiplies by the
/// reciprocal after.
fn factorize_block(a: &mut [f64], n: usize, rows: Range<usize>) -> Result<(), NotPositiveDefinite> {
    let start = rows.start;
    for j in rows.clone() {
        let row_j = &mut a[j * n..(j + 1) * n];
        let diagonal = row_j[j] - dot(&row_j[start..j], &row_j[start..j]);
        if diagonal <= 0.0 || !diagonal.is_finite() {
            return Err(NotPositiveDefinite);
        }
        let pivot = diagonal.sqrt();
        row_j[j] = pivot;
        let reciprocal = 1.0 / pivot;
        for i in j + 1..rows.end {
            let (upper, lower) = a.split_at_mut(i * n);
            let row_j = &upper[j * n..(j + 1) * n];
            let row_i = &mut lower[..n];
            row_i[j] = (row_i[j] - dot(&row_i[start..j], &row_j[start..j])) * reciprocal;
        }
    }
    Ok(())
}

/// `W = L⁻¹ B` in place, for a leg whose block `rows` holds its factor `L`
/// and whose rows' first three columns hold its coupling `B` to the
/// fuselage.
fn couple(a: &mut [f64], n: usize, rows: Range<usize>) {
    let start = rows.start;
    for i in rows {
        let (upper, lower) = a.split_at_mut(i * n);
        let row_i = &mut lower[..n];
        let mut w = [row_i[0], row_i[1], row_i[2]];
        for (k, l) in (start..i).zip(&row_i[start..i]) {
            axpy(-l, &upper[k * n..k * n + FUSELAGE_COORDINATES], &mut w);
        }
        let reciprocal = 1.0 / row_i[i];
        for (target, value) in row_i.iter_mut().zip(w) {
            *target = value * reciprocal;
        }
    }
}

/// `b[rows] ← L⁻¹ b[rows]` with the factor of the block `rows` of `a`.
fn forward(a: &[f64], n: usize, rows: Range<usize>, b: &mut [f64]) {
    let start = rows.start;
    for i in rows {
        let row = &a[i * n..(i + 1) * n];
        b[i] = (b[i] - dot(&row[start..i], &b[start..i])) / row[i];
    }
}

/// `b[rows] ← L⁻ᵀ b[rows]` with the factor of the block `rows` of `a`.
fn backward(a: &[f64], n: usize, rows: Range<usize>, b: &mut [f64]) {
    let end = rows.end;
    for i in rows.rev() {
        let mut value = b[i];
        for k in i + 1..end {
            value -= a[k * n + i] * b[k];
        }
        b[i] = value / a[i * n + i];
    }
}

/// [`forward`] on the rows `rows` of the row-major `n × width` `b`.
fn forward_rows(a: &[f64], n: usize, rows: Range<usize>, b: &mut [f64], width: usize) {
    let start = rows.start;
    for i in rows {
        let (done, rest) = b.split_at_mut(i * width);
        let row = &mut rest[..width];
        for k in start..i {
            axpy(-a[i * n + k], &done[k * width..(k + 1) * width], row);
        }
        let reciprocal = 1.0 / a[i * n + i];
        row.iter_mut().for_each(|x| *x *= reciprocal);
    }
}

/// [`backward`] on the rows `rows` of the row-major `n × width` `b`.
fn backward_rows(a: &[f64], n: usize, rows: Range<usize>, b: &mut [f64], width: usize) {
    let end = rows.end;
    for i in rows.rev() {
        let (head, done) = b.split_at_mut((i + 1) * width);
        let row = &mut head[i * width..];
        for k in i + 1..end {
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
