//! Positions, velocities and accelerations of every body, computed
//! recursively along each leg (LANDING.md §1).
//!
//! Coordinates `q = [x, y, θ, α_R1..α_RN, α_L1..α_LN]`. Positions are kept
//! relative to the fuselage centre `C = (x, y)` (so nothing loses digits to a
//! far-away deck); velocities and accelerations are absolute. Leg `i` leaves
//! the fuselage at `p_i` along `e_i` (body frame, `model::leg::LegTerms`);
//! with `u(φ) = (cos φ, sin φ)`, `a_i = angle(e_i)` and `Ĩ` the rotation by
//! +90°, a point `r` of a body turning at `Ω`, `Ω̇`, reached from a point `P`
//! of the same body by `d = r - P`, moves as
//!
//! ```text
//! r = P + d,   ṙ = Ṗ + Ω Ĩ d,   r̈ = P̈ + Ω̇ Ĩ d - Ω² d
//! ```
//!
//! and the chain is walked from the fuselage out:
//!
//! ```text
//! root    = A(θ) p_i                     on the fuselage (Ω = θ̇)
//! P_1     = root + s_1 u(θ + a_i)        end of the welded stub
//! φ_j     = θ + a_i + Σ_{k≤j} α_ik,      Ω_j = θ̇ + Σ_{k≤j} α̇_ik
//! G_j     = P_j + (L_j/2) u(φ_j)         centroid of segment j
//! P_{j+1} = P_j + L_j u(φ_j),            P_{N+1} = the foot
//! ```
//!
//! Called with `q̈ = 0` the accelerations are the velocity-product terms
//! `J̇ q̇` that the dynamics need; with the true `q̈` they are the bodies'
//! accelerations. One pass costs O(N).

use super::chain::Chain;
use crate::model::leg::{rotate_quarter, LegTerms};
use nalgebra::Vector2;

/// Index of `x` in `q`.
pub const X: usize = 0;
/// Index of `y` in `q`.
pub const Y: usize = 1;
/// Index of `θ` in `q`.
pub const ROLL: usize = 2;
/// Coordinates of the fuselage (`x, y, θ`); the joints follow.
pub const FUSELAGE_COORDINATES: usize = 3;
/// Bodies that move rigidly with the fuselage: itself and the two stubs.
pub const RIGID_BODIES: usize = 3;

/// `u(φ) = (cos φ, sin φ)`.
pub fn unit(angle: f64) -> Vector2<f64> {
    let (s, c) = crate::trig::sin_cos(angle);
    Vector2::new(c, s)
}

/// `A(θ)`: the rotation by `θ`.
fn rotation(angle: f64) -> nalgebra::Rotation2<f64> {
    let u = unit(angle);
    nalgebra::Rotation2::from_matrix_unchecked(nalgebra::Matrix2::new(u.x, -u.y, u.y, u.x))
}

/// Planar cross product `a × b` (the z component).
pub fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Position (relative to `C`), absolute velocity and acceleration of a point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point {
    pub position: Vector2<f64>,
    pub velocity: Vector2<f64>,
    pub acceleration: Vector2<f64>,
}

impl Point {
    /// The point `d` further along a body turning at `rate`, `acceleration`.
    fn carried(&self, d: Vector2<f64>, rate: f64, acceleration: f64) -> Point {
        Point {
            position: self.position + d,
            velocity: self.velocity + rate * rotate_quarter(d),
            acceleration: self.acceleration + acceleration * rotate_quarter(d) - rate * rate * d,
        }
    }
}

/// Position (relative to `C`) and absolute velocity of a foot.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootMotion {
    pub position: Vector2<f64>,
    pub velocity: Vector2<f64>,
}

/// One rigid body: its constants and its motion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body {
    /// `m_b` \[kg\].
    pub mass: f64,
    /// `I_b` \[kg·m²\]: about the centre of mass.
    pub inertia: f64,
    /// Centre of mass.
    pub centre: Point,
    /// Absolute angle \[rad\], rate \[rad/s\] and angular acceleration \[rad/s²\].
    pub angle: f64,
    pub rate: f64,
    pub angular_acceleration: f64,
}

/// Where each leg sits on the fuselage (body frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mount {
    /// `p_i` \[m\].
    pub root: Vector2<f64>,
    /// `e_i`.
    pub axis: Vector2<f64>,
    /// `a_i = angle(e_i)` \[rad\].
    pub axis_angle: f64,
}

impl From<&LegTerms> for Mount {
    fn from(leg: &LegTerms) -> Self {
        Mount {
            root: leg.root,
            axis: leg.axis,
            axis_angle: leg.axis.y.atan2(leg.axis.x),
        }
    }
}

/// The motion of all bodies and joints at one instant.
///
/// Bodies in order: fuselage, stub R, stub L, then for each leg its
/// segments `1..N` and its foot, so that the bodies beyond joint `j` of leg
/// `i` are the contiguous range [`Kinematics::beyond`].
#[derive(Clone, Debug, PartialEq)]
pub struct Kinematics {
    pub bodies: Vec<Body>,
    /// Per leg, the joints `P_1..P_N` and the foot `P_{N+1}`.
    pub joints: [Vec<Point>; 2],
    joint_count: usize,
    /// The orientations at the angles `orientation_angles`.
    orientations: Orientations,
    /// The angles `q[ROLL..]` the orientations belong to (NaN before the
    /// first update): `x` and `y` turn nothing.
    orientation_angles: Vec<f64>,
}

/// The unit vectors of every body at one `q`: what the sines and cosines
/// of an update are. A Jacobian differences `x`, `y`, the rates, the
/// bristles and time at the same angles, so most updates find them
/// unchanged.
#[derive(Clone, Debug, PartialEq)]
struct Orientations {
    /// `A(θ)`.
    attitude: nalgebra::Rotation2<f64>,
    /// Per leg, `u(θ + a_i)` of the stub and `u(φ_j)` of the segments.
    units: [Vec<Vector2<f64>>; 2],
}

impl Kinematics {
    /// Bodies with their masses and inertias; the motion is set by
    /// [`Kinematics::update`].
    pub fn new(fuselage_mass: f64, fuselage_inertia: f64, chain: &Chain, foot_mass: f64) -> Self {
        let n = chain.joints();
        let body = |mass, inertia| Body {
            mass,
            inertia,
            ..Body::default()
        };
        let mut bodies = vec![body(fuselage_mass, fuselage_inertia)];
        bodies.extend([body(chain.stub_mass, chain.stub_inertia); 2]);
        for _ in 0..2 {
            bodies.extend(
                chain
                    .segment_masses
                    .iter()
                    .zip(&chain.segment_inertias)
                    .map(|(&m, &i)| body(m, i)),
            );
            bodies.push(body(foot_mass, 0.0));
        }
        Kinematics {
            bodies,
            joints: [vec![Point::default(); n + 1], vec![Point::default(); n + 1]],
            joint_count: n,
            orientations: Orientations {
                attitude: nalgebra::Rotation2::identity(),
                units: [vec![Vector2::zeros(); n + 1], vec![Vector2::zeros(); n + 1]],
            },
            orientation_angles: vec![f64::NAN; FUSELAGE_COORDINATES - ROLL + 2 * n],
        }
    }

    /// `A(θ)` at the last update.
    pub fn attitude(&self) -> &nalgebra::Rotation2<f64> {
        &self.orientations.attitude
    }

    /// `N`, joints per leg.
    pub fn joint_count(&self) -> usize {
        self.joint_count
    }

    /// Index of `q` of joint `j` (0-based) of leg `leg`.
    pub fn coordinate(&self, leg: usize, joint: usize) -> usize {
        FUSELAGE_COORDINATES + leg * self.joint_count + joint
    }

    /// Body index of segment `j` (0-based; `j = N` is the foot) of leg `leg`.
    pub fn body(&self, leg: usize, segment: usize) -> usize {
        RIGID_BODIES + leg * (self.joint_count + 1) + segment
    }

    /// The bodies moved by joint `j` of leg `leg`: segments `j..N` and the foot.
    pub fn beyond(&self, leg: usize, joint: usize) -> std::ops::Range<usize> {
        self.body(leg, joint)..self.body(leg, self.joint_count + 1)
    }

    /// The foot of leg `leg`.
    pub fn foot(&self, leg: usize) -> &Body {
        &self.bodies[self.body(leg, self.joint_count)]
    }

    /// Fills in the motion at `q`, `q̇` and `q̈` (`None`: `q̈ = 0`, which gives
    /// the velocity-product accelerations `J̇ q̇`).
    pub fn update(
        &mut self,
        mounts: &[Mount; 2],
        chain: &Chain,
        q: &[f64],
        qd: &[f64],
        qdd: Option<&[f64]>,
    ) {
        let acc = |k: usize| qdd.map_or(0.0, |a| a[k]);
        let (theta, rate, angular_acceleration) = (q[ROLL], qd[ROLL], acc(ROLL));
        let centre = Point {
            position: Vector2::zeros(),
            velocity: Vector2::new(qd[X], qd[Y]),
            acceleration: Vector2::new(acc(X), acc(Y)),
        };
        self.bodies[0] = Body {
            centre,
            angle: theta,
            rate,
            angular_acceleration,
            ..self.bodies[0]
        };
        if self.orientation_angles != q[ROLL..] {
            self.orient(mounts, q);
        }
        let attitude = self.orientations.attitude;
        for (leg, mount) in mounts.iter().enumerate() {
            let units = &self.orientations.units[leg];
            let root = centre.carried(attitude * mount.root, rate, angular_acceleration);
            let angle = theta + mount.axis_angle;
            let stub = units[0] * chain.stub_length;
            let stub_body = &mut self.bodies[1 + leg];
            *stub_body = Body {
                centre: root.carried(stub / 2.0, rate, angular_acceleration),
                angle,
                rate,
                angular_acceleration,
                ..*stub_body
            };
            let mut joint = root.carried(stub, rate, angular_acceleration);
            let (mut angle, mut omega, mut omega_dot) = (angle, rate, angular_acceleration);
            for j in 0..self.joint_count {
                let k = self.coordinate(leg, j);
                angle += q[k];
                omega += qd[k];
                omega_dot += acc(k);
                self.joints[leg][j] = joint;
                let half = units[1 + j] * (chain.segment_lengths[j] / 2.0);
                let index = self.body(leg, j);
                let segment = &mut self.bodies[index];
                *segment = Body {
                    centre: joint.carried(half, omega, omega_dot),
                    angle,
                    rate: omega,
                    angular_acceleration: omega_dot,
                    ..*segment
                };
                joint = joint.carried(2.0 * half, omega, omega_dot);
            }
            self.joints[leg][self.joint_count] = joint;
            let index = self.body(leg, self.joint_count);
            let foot = &mut self.bodies[index];
            *foot = Body {
                centre: joint,
                angle,
                rate: omega,
                angular_acceleration: omega_dot,
                ..*foot
            };
        }
    }

    /// The feet's positions and velocities at `q`, `q̇`: the walk of
    /// [`Kinematics::update`] to the foot alone, in the same operations (so
    /// bit for bit the same values), without the bodies' centres, the
    /// accelerations or the stored orientations, which it leaves as they
    /// were: what the landing metrics' samples read, at half an update's
    /// cost.
    pub fn feet(
        &self,
        mounts: &[Mount; 2],
        chain: &Chain,
        q: &[f64],
        qd: &[f64],
    ) -> [FootMotion; 2] {
        let attitude = rotation(q[ROLL]);
        let rate = qd[ROLL];
        let centre = Vector2::new(qd[X], qd[Y]);
        [0, 1].map(|leg| {
            let mount = &mounts[leg];
            let root = attitude * mount.root;
            let stub = (attitude * mount.axis) * chain.stub_length;
            let mut foot = FootMotion {
                position: root + stub,
                velocity: centre + rate * rotate_quarter(root) + rate * rotate_quarter(stub),
            };
            let (mut angle, mut omega) = (q[ROLL] + mount.axis_angle, rate);
            for j in 0..self.joint_count {
                let k = self.coordinate(leg, j);
                angle += q[k];
                omega += qd[k];
                let link = unit(angle) * (chain.segment_lengths[j] / 2.0) * 2.0;
                foot.position += link;
                foot.velocity += omega * rotate_quarter(link);
            }
            foot
        })
    }

    /// The sines and cosines of `q`: [`Orientations`].
    fn orient(&mut self, mounts: &[Mount; 2], q: &[f64]) {
        self.orientations.attitude = rotation(q[ROLL]);
        let joints = self.joint_count;
        for (leg, mount) in mounts.iter().enumerate() {
            let mut angle = q[ROLL] + mount.axis_angle;
            let units = &mut self.orientations.units[leg];
            // `A(θ) e_i`: the stub's direction without a sine of its own.
            units[0] = self.orientations.attitude * mount.axis;
            for (j, u) in units[1..].iter_mut().enumerate() {
                angle += q[FUSELAGE_COORDINATES + leg * joints + j];
                *u = unit(angle);
            }
        }
        self.orientation_angles.copy_from_slice(&q[ROLL..]);
    }
}
