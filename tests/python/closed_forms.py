"""Independent closed forms of docs/MODEL.md §1-§7 (FFRF hub model), evaluated with numpy.

The tests compare the FMU against these at states where the closed forms are exact
(the initial state, calculated parameters) and use them to evaluate the
structural dissipation for the energy balance. They restate the specification's
formulas; they are not derived from the FMU's code.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

ROTATE_90 = np.array([[0.0, -1.0], [1.0, 0.0]])  # Ĩ, docs/MODEL.md §1


@dataclasses.dataclass(frozen=True)
class Parameters:
    """The plant parameters; the defaults are docs/MODEL.md §8 (this project's assumptions)."""

    fuselage_mass: float = 20.0
    fuselage_radius: float = 0.15
    fuselage_inertia: float = 0.225
    leg_length: float = 0.25
    leg_thickness: float = 0.0025
    leg_width: float = 0.02
    leg_links: int = 2
    youngs_modulus: float = 114e9
    density: float = 4820.0
    yield_strength: float = 1170e6
    safety_factor: float = 1.0
    damping_ratio: float = 0.01
    attach_angle: float = 0.0
    splay_angle: float = 0.0
    gravity: float = 9.81

    # ---- composite beam (docs/MODEL.md §1) ----
    @property
    def second_moment(self) -> float:
        """I_c = n·w·t³/12."""
        return self.leg_links * self.leg_width * self.leg_thickness**3 / 12.0

    @property
    def mass_per_length(self) -> float:
        """μ = ρ·n·w·t."""
        return self.density * self.leg_links * self.leg_width * self.leg_thickness

    # ---- leg geometry (docs/MODEL.md §1) ----
    def attachment(self, leg: str) -> np.ndarray:
        psi, r = self.attach_angle, self.fuselage_radius
        return r * np.array([math.cos(psi) if leg == "R" else -math.cos(psi), -math.sin(psi)])

    def direction(self, leg: str) -> np.ndarray:
        beta = self.splay_angle
        return np.array([math.cos(beta) if leg == "R" else -math.cos(beta), -math.sin(beta)])

    def normal(self, leg: str) -> np.ndarray:
        return ROTATE_90 @ self.direction(leg)

    # ---- shape integrals (docs/MODEL.md §3) ----
    @property
    def s(self) -> np.ndarray:
        return self.mass_per_length * self.leg_length * np.array([1 / 3, 1 / 4])

    @property
    def m(self) -> np.ndarray:
        return self.mass_per_length * self.leg_length * np.array([[1 / 5, 1 / 6], [1 / 6, 1 / 7]])

    def c(self, leg: str) -> np.ndarray:
        pe, l = self.attachment(leg) @ self.direction(leg), self.leg_length
        return self.mass_per_length * l * np.array([pe / 3 + l / 4, pe / 4 + l / 5])

    def i0(self, leg: str) -> float:
        p, pe, l = self.attachment(leg), self.attachment(leg) @ self.direction(leg), self.leg_length
        return self.mass_per_length * (p @ p * l + l**3 / 3 + l**2 * pe)

    def h(self, leg: str) -> float:
        return float(self.attachment(leg) @ self.normal(leg))

    @property
    def k(self) -> np.ndarray:
        return self.youngs_modulus * self.second_moment / self.leg_length**3 * np.array([[4.0, 6.0], [6.0, 12.0]])

    def first_moment(self, leg: str, q: np.ndarray) -> np.ndarray:
        """S̄_i(q_i), body frame."""
        l, mu = self.leg_length, self.mass_per_length
        return mu * (self.attachment(leg) * l + self.direction(leg) * l**2 / 2) + self.normal(leg) * (self.s @ q)

    # ---- derived figures ----
    @property
    def leg_frequencies(self) -> np.ndarray:
        """ω₁, ω₂ [rad/s]: roots of det(K − ω² m) = 0."""
        eigenvalues = np.linalg.eigvals(np.linalg.solve(self.m, self.k))
        return np.sqrt(np.sort(eigenvalues.real))

    @property
    def damping(self) -> np.ndarray:
        """D = (2ζ/ω₁) K."""
        return 2.0 * self.damping_ratio / self.leg_frequencies[0] * self.k

    @property
    def controller_inertia(self) -> float:
        """J = J_f + Σ I0_i (docs/MODEL.md §6)."""
        return self.fuselage_inertia + self.i0("R") + self.i0("L")

    @property
    def leg_mass(self) -> float:
        return self.mass_per_length * self.leg_length


@dataclasses.dataclass(frozen=True)
class State:
    """Generalized coordinates and rates, q = [θ, q_R, q_L] (docs/MODEL.md §2)."""

    roll: float
    roll_rate: float
    q: dict[str, np.ndarray]
    q_rate: dict[str, np.ndarray]


def rotation(theta: float) -> np.ndarray:
    return np.array([[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]])


def mass_theta_theta(p: Parameters, x: State, nonlinear: bool = True) -> float:
    """M_θθ (docs/MODEL.md §5)."""
    total = p.fuselage_inertia
    for leg in ("R", "L"):
        total += p.i0(leg)
        if nonlinear:
            q = x.q[leg]
            total += 2 * p.h(leg) * (p.s @ q) + q @ p.m @ q
    return total


def kinetic_energy(p: Parameters, x: State) -> float:
    """T (docs/MODEL.md §4, full variant)."""
    total = 0.5 * p.fuselage_inertia * x.roll_rate**2
    for leg in ("R", "L"):
        q, qd = x.q[leg], x.q_rate[leg]
        total += 0.5 * (
            x.roll_rate**2 * (p.i0(leg) + 2 * p.h(leg) * (p.s @ q) + q @ p.m @ q)
            + 2 * x.roll_rate * (p.c(leg) @ qd)
            + qd @ p.m @ qd
        )
    return total


def potential_energy(p: Parameters, x: State) -> float:
    """V = Σ ½ qᵀKq + g ŷ·(A(θ) S̄_i) (docs/MODEL.md §4)."""
    total = 0.0
    for leg in ("R", "L"):
        q = x.q[leg]
        total += 0.5 * q @ p.k @ q + p.gravity * (rotation(x.roll) @ p.first_moment(leg, q))[1]
    return total


def angular_momentum(p: Parameters, x: State) -> float:
    """H = M_θθ θ̇ + Σ c_i·q̇_i (docs/MODEL.md §5)."""
    return mass_theta_theta(p, x) * x.roll_rate + sum(p.c(leg) @ x.q_rate[leg] for leg in ("R", "L"))


def root_stress(p: Parameters, q: np.ndarray) -> float:
    """σ = 6|M|/(n w t²), M = 2 E I_c q1 / l² (docs/MODEL.md §7)."""
    moment = 2 * p.youngs_modulus * p.second_moment * q[0] / p.leg_length**2
    return 6 * abs(moment) / (p.leg_links * p.leg_width * p.leg_thickness**2)


def dissipated_power(p: Parameters, q_rate: dict[str, np.ndarray]) -> np.ndarray | float:
    """Σ_i q̇_iᵀ D q̇_i; q_rate[leg] may be an (N, 2) array of samples."""
    return sum(np.einsum("...i,ij,...j->...", q_rate[leg], p.damping, q_rate[leg]) for leg in ("R", "L"))
