//! Test problems of the stiff integrator, shared by its tests and its bench
//! (modules of this test binary): systems with closed-form solutions, and the
//! landing model's two hard ingredients in one degree of freedom each,
//! penalty contact and LuGre friction.
// Each including binary uses only some of the problems.
#![allow(dead_code)]

use flexgear::solver::stiff::StiffSystem;
use std::convert::Infallible;

/// Gravity \[m/s²\].
pub const G: f64 = 9.81;

/// `y₁' = cos(t) y₁`, `y₂' = −2t y₂²`: nonlinear and non-autonomous, with
/// `y₁ = exp(sin t)`, `y₂ = 1/(1 + t²)` from `y(0) = (1, 1)`.
pub struct Smooth;

impl Smooth {
    pub fn exact(t: f64) -> [f64; 2] {
        [t.sin().exp(), 1.0 / (1.0 + t * t)]
    }
}

impl StiffSystem for Smooth {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        dy[0] = t.cos() * y[0];
        dy[1] = -2.0 * t * y[1] * y[1];
        Ok(())
    }
}

/// Prothero-Robinson: `y' = λ (y − g(t)) + g'(t)`, `g = sin t`, solution
/// `y = g` from `y(0) = 0`. With λ = −10⁶ a method that is not stiffly
/// accurate loses order or needs steps of order `1/|λ|`.
pub struct ProtheroRobinson {
    pub lambda: f64,
}

impl StiffSystem for ProtheroRobinson {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        dy[0] = self.lambda * (y[0] - t.sin()) + t.cos();
        Ok(())
    }
}

/// Two masses on springs, ground–`k₁`–`m₁`–`k₂`–`m₂`, with stiffness-proportional
/// damping `C = β K`: a slow lightly damped mode and a fast overdamped one, as
/// the legs' chain modes. State `(x₁, x₂, v₁, v₂)`.
#[derive(Clone, Copy, Debug)]
pub struct TwoMass {
    pub m1: f64,
    pub m2: f64,
    pub k1: f64,
    pub k2: f64,
    pub beta: f64,
}

impl TwoMass {
    /// `m₂ = 0.01 kg` on `k₂ = 10⁴ N/m` (≈ 1000 rad/s) above `m₁ = 1 kg` on
    /// `k₁ = 100 N/m` (≈ 10 rad/s), `β = 2ζ/ω₁` with `ζ = 0.02` as the legs
    /// (`LANDING.md` §1): the fast mode gets ζ ≈ 2, the slow one 0.02.
    /// `beta = 0` gives the undamped system.
    pub fn landing_like(beta: f64) -> Self {
        TwoMass {
            m1: 1.0,
            m2: 0.01,
            k1: 100.0,
            k2: 1e4,
            beta,
        }
    }

    /// The β of [`TwoMass::landing_like`]'s damped case.
    pub const BETA: f64 = 0.004;

    /// The state at rest in the slow mode's shape, `x₁ = amplitude`: `x₂/x₁`
    /// from the second row of `(K − ω₁² M) φ = 0`, `ω₁²` the smaller root of
    /// `det(K − ω² M) = 0`.
    pub fn slow_mode(&self, amplitude: f64) -> [f64; 4] {
        let k = self.stiffness();
        let a = self.m1 * self.m2;
        let b = -(k[0][0] * self.m2 + k[1][1] * self.m1);
        let c = k[0][0] * k[1][1] - k[0][1] * k[1][0];
        let omega1_squared = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        let shape = -k[1][0] / (k[1][1] - omega1_squared * self.m2);
        [amplitude, amplitude * shape, 0.0, 0.0]
    }

    /// Kinetic plus spring energy \[J\].
    pub fn energy(&self, y: &[f64]) -> f64 {
        let k = self.stiffness();
        let spring: f64 = (0..2)
            .map(|i| (0..2).map(|j| y[i] * k[i][j] * y[j]).sum::<f64>())
            .sum();
        0.5 * (self.m1 * y[2] * y[2] + self.m2 * y[3] * y[3] + spring)
    }

    /// The power the dampers dissipate, `vᵀ C v = β vᵀ K v` \[W\].
    pub fn dissipation(&self, y: &[f64]) -> f64 {
        let k = self.stiffness();
        let v = [y[2], y[3]];
        self.beta
            * (0..2)
                .map(|i| (0..2).map(|j| v[i] * k[i][j] * v[j]).sum::<f64>())
                .sum::<f64>()
    }

    fn stiffness(&self) -> [[f64; 2]; 2] {
        [[self.k1 + self.k2, -self.k2], [-self.k2, self.k2]]
    }

    /// The exact state at `t` from `y0`, by modal decomposition: with
    /// `S = M^{-1/2} K M^{-1/2} = Φ diag(ω²) Φᵀ` and `x = M^{-1/2} Φ η`,
    /// each `η̈ + βω² η̇ + ω² η = 0` is solved in closed form.
    pub fn exact(&self, y0: &[f64; 4], t: f64) -> [f64; 4] {
        let k = self.stiffness();
        let r = [1.0 / self.m1.sqrt(), 1.0 / self.m2.sqrt()];
        let (a, b, c) = (
            k[0][0] * r[0] * r[0],
            k[0][1] * r[0] * r[1],
            k[1][1] * r[1] * r[1],
        );
        let mean = 0.5 * (a + c);
        let radius = (0.25 * (a - c) * (a - c) + b * b).sqrt();
        let mut x = [0.0; 2];
        let mut v = [0.0; 2];
        for lambda in [mean - radius, mean + radius] {
            // Unit eigenvector of [[a, b], [b, c]] for λ.
            let (p, q) = if (a - lambda).abs() > (c - lambda).abs() {
                (-b, a - lambda)
            } else {
                (c - lambda, -b)
            };
            let norm = p.hypot(q);
            let phi = [p / norm, q / norm];
            // Modal initial values: η = Φᵀ M^{1/2} x.
            let eta0 = phi[0] * y0[0] / r[0] + phi[1] * y0[1] / r[1];
            let rate0 = phi[0] * y0[2] / r[0] + phi[1] * y0[3] / r[1];
            let (eta, rate) = damped_oscillator(lambda, self.beta * lambda, eta0, rate0, t);
            for i in 0..2 {
                x[i] += r[i] * phi[i] * eta;
                v[i] += r[i] * phi[i] * rate;
            }
        }
        [x[0], x[1], v[0], v[1]]
    }
}

/// `η̈ + c η̇ + ω² η = 0` from `(η₀, η̇₀)`: `(η(t), η̇(t))`, under-, over- or
/// critically damped.
fn damped_oscillator(omega2: f64, c: f64, eta0: f64, rate0: f64, t: f64) -> (f64, f64) {
    let half = 0.5 * c;
    let disc = half * half - omega2;
    if disc < 0.0 {
        let wd = (-disc).sqrt();
        let b = (rate0 + half * eta0) / wd;
        let (s, co) = (wd * t).sin_cos();
        let e = (-half * t).exp();
        let eta = e * (eta0 * co + b * s);
        let rate = e * (-half * (eta0 * co + b * s) + wd * (-eta0 * s + b * co));
        (eta, rate)
    } else if disc > 0.0 {
        let root = disc.sqrt();
        let (r1, r2) = (-half + root, -half - root);
        let a2 = (rate0 - r1 * eta0) / (r2 - r1);
        let a1 = eta0 - a2;
        let (e1, e2) = ((r1 * t).exp(), (r2 * t).exp());
        (a1 * e1 + a2 * e2, a1 * r1 * e1 + a2 * r2 * e2)
    } else {
        let a = eta0;
        let b = rate0 + half * eta0;
        let e = (-half * t).exp();
        (e * (a + b * t), e * (b - half * (a + b * t)))
    }
}

impl StiffSystem for TwoMass {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        4
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        let k = self.stiffness();
        let m = [self.m1, self.m2];
        dy[0] = y[2];
        dy[1] = y[3];
        for i in 0..2 {
            let spring = k[i][0] * y[0] + k[i][1] * y[1];
            let damper = self.beta * (k[i][0] * y[2] + k[i][1] * y[3]);
            dy[2 + i] = -(spring + damper) / m[i];
        }
        Ok(())
    }
}

/// A point mass dropped onto a penalty spring: `ÿ = −g + (k/m) max(0, −y)`,
/// no damping (`f` has a kink at `y = 0`). State `(y, v)`.
pub struct Bouncer {
    /// `k/m` \[1/s²\]: the landing's foot, `2e5 N/m / 0.05 kg` (2000 rad/s).
    pub stiffness_per_mass: f64,
}

impl Bouncer {
    pub const FOOT: Bouncer = Bouncer {
        stiffness_per_mass: 2e5 / 0.05,
    };

    /// Energy per unit mass: kinetic, gravity and spring \[J/kg\].
    pub fn energy(&self, y: &[f64]) -> f64 {
        let penetration = (-y[0]).max(0.0);
        0.5 * y[1] * y[1] + G * y[0] + 0.5 * self.stiffness_per_mass * penetration * penetration
    }
}

impl StiffSystem for Bouncer {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        dy[0] = y[1];
        dy[1] = -G + self.stiffness_per_mass * (-y[0]).max(0.0);
        Ok(())
    }
}

/// A foot pressed onto the deck with a constant normal force and dragged by
/// a spring whose end moves at constant speed, with the landing's LuGre
/// friction (`LANDING.md` §3): `m ẍ = k (v_p t − x) + F_t`,
/// `ż = v − σ₀ |v| z / μ(v)`, `F_t = −F_n (σ₀ z + σ₁ ż)`,
/// `μ(v) = μ_c + (μ_s − μ_c) exp(−(v/v_s)²)`. State `(x, v, z)`.
/// It sticks (`z` loads up, the foot creeps at nanometres), breaks away at
/// about `μ_s F_n`, slides, and sticks again: stick-slip.
#[derive(Clone, Copy, Debug)]
pub struct StickSlip {
    pub mass: f64,
    pub normal_force: f64,
    pub spring: f64,
    pub pull_speed: f64,
    pub sigma0: f64,
    pub sigma1: f64,
    pub mu_static: f64,
    pub mu_coulomb: f64,
    pub stribeck_velocity: f64,
}

impl StickSlip {
    /// The landing's foot (0.05 kg) and friction defaults under 100 N,
    /// pulled at 0.05 m/s through a 2000 N/m spring.
    pub const FOOT: StickSlip = StickSlip {
        mass: 0.05,
        normal_force: 100.0,
        spring: 2000.0,
        pull_speed: 0.05,
        sigma0: 1e4,
        sigma1: 4.0,
        mu_static: 0.7,
        mu_coulomb: 0.6,
        stribeck_velocity: 0.01,
    };

    fn mu(&self, v: f64) -> f64 {
        let r = v / self.stribeck_velocity;
        self.mu_coulomb + (self.mu_static - self.mu_coulomb) * (-r * r).exp()
    }

    /// `ż`.
    pub fn bristle_rate(&self, v: f64, z: f64) -> f64 {
        v - self.sigma0 * v.abs() * z / self.mu(v)
    }

    /// The spring's pull on the foot \[N\].
    pub fn spring_force(&self, t: f64, y: &[f64]) -> f64 {
        self.spring * (self.pull_speed * t - y[0])
    }
}

impl StiffSystem for StickSlip {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        3
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        let (v, z) = (y[1], y[2]);
        let zdot = self.bristle_rate(v, z);
        let friction = -self.normal_force * (self.sigma0 * z + self.sigma1 * zdot);
        dy[0] = v;
        dy[1] = (self.spring_force(t, y) + friction) / self.mass;
        dy[2] = zdot;
        Ok(())
    }

    /// `z` stays below `μ_s/σ₀ = 7e-5 m`: its absolute tolerance is scaled
    /// to that size.
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
        factors[2] = self.mu_static / self.sigma0;
    }
}

/// `y' = A y` with `A = −Q D Qᵀ + W`: `D` log-spaced from 1 to 10⁴ 1/s, `Q`
/// a product of Householder reflections of pseudo-random vectors, and `W` a
/// small skew-symmetric part (some oscillation). Provides its Jacobian.
pub struct StiffLinear {
    n: usize,
    matrix: Vec<f64>,
    analytic_jacobian: bool,
}

impl StiffLinear {
    pub fn new(n: usize, analytic_jacobian: bool) -> Self {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut random = move || {
            // xorshift64: deterministic pseudo-random numbers in [-1, 1).
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        };
        let mut q = vec![0.0; n * n];
        for i in 0..n {
            q[i * n + i] = 1.0;
        }
        for _ in 0..3 {
            let v: Vec<f64> = (0..n).map(|_| random()).collect();
            let vv: f64 = v.iter().map(|x| x * x).sum();
            // Q ← Q (I − 2 v vᵀ / vᵀv)
            for row in 0..n {
                let qv: f64 = (0..n).map(|k| q[row * n + k] * v[k]).sum();
                for col in 0..n {
                    q[row * n + col] -= 2.0 * qv * v[col] / vv;
                }
            }
        }
        let rates: Vec<f64> = (0..n)
            .map(|k| 10f64.powf(4.0 * k as f64 / (n - 1).max(1) as f64))
            .collect();
        let mut matrix = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let qdq: f64 = (0..n).map(|k| q[i * n + k] * rates[k] * q[j * n + k]).sum();
                matrix[i * n + j] = -qdq;
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                let w = 2.0 * random();
                matrix[i * n + j] += w;
                matrix[j * n + i] -= w;
            }
        }
        StiffLinear {
            n,
            matrix,
            analytic_jacobian,
        }
    }
}

impl StiffSystem for StiffLinear {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        self.n
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        for (row, d) in self.matrix.chunks_exact(self.n).zip(dy.iter_mut()) {
            *d = row.iter().zip(y).map(|(a, x)| a * x).sum();
        }
        Ok(())
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], jacobian: &mut [f64]) -> Result<bool, Infallible> {
        if self.analytic_jacobian {
            jacobian.copy_from_slice(&self.matrix);
        }
        Ok(self.analytic_jacobian)
    }
    fn time_derivative(
        &mut self,
        _t: f64,
        _y: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, Infallible> {
        dfdt.fill(0.0);
        Ok(true)
    }
}

/// A landing in miniature, for step counts and the no-stall check on the
/// real mix of switching: a 20 kg body (point mass, no roll) on two splayed
/// legs, each foot (0.05 kg) joined to the body by a leg spring that is
/// stiff along the leg (10⁶ N/m, 4500 rad/s on the foot, standing in for the
/// chain's fast modes) and compliant across it (the clamped leg's
/// `3EI/l³` = 1710 N/m, 185 rad/s on the foot, about the legs' first
/// mode), with stiffness-proportional damping of ζ = 0.02 at 185 rad/s; the
/// feet hit the deck `y = 0` with `LANDING.md` §3's penalty contact and
/// LuGre friction at the §7 defaults. State `(X, Y, x_R, y_R, x_L, y_L)`,
/// their rates, `(z_R, z_L)`: n = 14. Dropped at 0.5 m/s with 5 cm
/// clearance; it bounces, the feet spread and stick, and it settles.
#[derive(Clone, Copy, Debug)]
pub struct Lander {
    pub body_mass: f64,
    pub foot_mass: f64,
    pub axial_stiffness: f64,
    pub bending_stiffness: f64,
    /// `c = β k` for both leg springs \[s\].
    pub beta: f64,
    pub contact_stiffness: f64,
    pub contact_damping: f64,
    pub transition_depth: f64,
    pub foot_radius: f64,
    pub friction: StickSlip,
}

impl Lander {
    pub const DEFAULT: Lander = Lander {
        body_mass: 20.0,
        foot_mass: 0.05,
        axial_stiffness: 1e6,
        bending_stiffness: 1710.0,
        beta: 2.0 * 0.02 / 185.0,
        contact_stiffness: 2e5,
        contact_damping: 500.0,
        transition_depth: 1e-3,
        foot_radius: 0.01,
        friction: StickSlip::FOOT,
    };

    /// Half the hip spacing \[m\], leg length \[m\] and splay angle \[rad\].
    const HIP: f64 = 0.15;
    const LEG: f64 = 0.4;
    const SPLAY: f64 = 0.8;

    /// `(hip offset, unit vector along the leg)` of foot `i` (0: right).
    fn leg(i: usize) -> ([f64; 2], [f64; 2]) {
        let side = if i == 0 { 1.0 } else { -1.0 };
        let (s, c) = Self::SPLAY.sin_cos();
        ([side * Self::HIP, 0.0], [side * s, -c])
    }

    /// At rest, legs unloaded, the feet `clearance` above the deck, falling
    /// at `sink_rate`.
    pub fn initial_state(&self, clearance: f64, sink_rate: f64) -> [f64; 14] {
        let (_, axis) = Self::leg(0);
        let body_y = clearance + self.foot_radius - Self::LEG * axis[1];
        let mut y = [0.0; 14];
        y[1] = body_y;
        for i in 0..2 {
            let (hip, axis) = Self::leg(i);
            y[2 + 2 * i] = hip[0] + Self::LEG * axis[0];
            y[3 + 2 * i] = body_y + hip[1] + Self::LEG * axis[1];
        }
        for k in 0..3 {
            y[7 + 2 * k] = -sink_rate;
        }
        y
    }

    /// Normal force of foot `i` \[N\] (`LANDING.md` §3).
    pub fn normal_force(&self, i: usize, y: &[f64]) -> f64 {
        let penetration = self.foot_radius - y[3 + 2 * i];
        if penetration <= 0.0 {
            return 0.0;
        }
        let rate = -y[9 + 2 * i];
        let ramp = (penetration / self.transition_depth).min(1.0);
        (self.contact_stiffness * penetration + self.contact_damping * ramp * rate).max(0.0)
    }

    /// Total weight \[N\].
    pub fn weight(&self) -> f64 {
        (self.body_mass + 2.0 * self.foot_mass) * G
    }
}

impl StiffSystem for Lander {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        14
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        let f = &self.friction;
        dy[..6].copy_from_slice(&y[6..12]);
        let mut body_force = [0.0, -self.body_mass * G];
        for i in 0..2 {
            let (hip, axis) = Self::leg(i);
            let normal = [-axis[1], axis[0]];
            let (p, v) = (2 + 2 * i, 8 + 2 * i);
            // Deflection and its rate from the unloaded foot position.
            let u = [
                y[p] - y[0] - hip[0] - Self::LEG * axis[0],
                y[p + 1] - y[1] - hip[1] - Self::LEG * axis[1],
            ];
            let du = [y[v] - y[6], y[v + 1] - y[7]];
            let along = |w: [f64; 2], e: [f64; 2]| w[0] * e[0] + w[1] * e[1];
            let axial = self.axial_stiffness * (along(u, axis) + self.beta * along(du, axis));
            let bending =
                self.bending_stiffness * (along(u, normal) + self.beta * along(du, normal));
            let leg = [
                -(axial * axis[0] + bending * normal[0]),
                -(axial * axis[1] + bending * normal[1]),
            ];
            let normal_force = self.normal_force(i, y);
            let slip = y[v];
            let z = y[12 + i];
            let zdot = f.bristle_rate(slip, z);
            let tangential = -normal_force * (f.sigma0 * z + f.sigma1 * zdot);
            dy[v] = (leg[0] + tangential) / self.foot_mass;
            dy[v + 1] = (leg[1] + normal_force) / self.foot_mass - G;
            dy[12 + i] = zdot;
            body_force[0] -= leg[0];
            body_force[1] -= leg[1];
        }
        dy[6] = body_force[0] / self.body_mass;
        dy[7] = body_force[1] / self.body_mass;
        Ok(())
    }

    /// The bristle deflections stay below `μ_s/σ₀`.
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
        let bristle = self.friction.mu_static / self.friction.sigma0;
        factors[12] = bristle;
        factors[13] = bristle;
    }
}
