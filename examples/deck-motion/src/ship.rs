//! The ship's linear response to one regular wave: transfer functions of
//! roll, pitch, heave and sway at the ship's reference point.
//!
//! Body axes: x forward, y starboard, z down, origin amidships at the
//! waterline; roll φ > 0 starboard down, pitch θ > 0 bow up, heave > 0 down.
//! A motion answers a wave `ζ = Re(a e^{i(ωe t + ε)})` (at the origin) with
//! `Re(H a e^{i(ωe t + ε)})`; [`Ship::transfer`] gives the four `H`.
//!
//! - Roll: a linear oscillator driven by the effective wave slope,
//!   `φ'' + 2ζφ ωφ φ' + ωφ² φ = ωφ² r (-∂ζ/∂y)` (the quasi-static roll lets
//!   the deck follow the fraction `r` of the wave surface's slope; the surface
//!   rising to starboard lifts the starboard side, φ < 0). The natural period
//!   is the IMO weather criterion's `Tφ = 2 C B / √GM`,
//!   `C = 0.373 + 0.023 B/T - 0.043 L/100` (IMO, International Code on Intact
//!   Stability 2008, Part A §2.3.4; dimensional: metres and seconds).
//! - Heave and pitch: the closed-form frequency response functions of J. J.
//!   Jensen, A. E. Mansour, A. S. Olsen, "Estimation of ship motions using
//!   closed-form expressions", Ocean Engineering 31 (2004) 61-85, §2, for a
//!   homogeneously loaded box of length L, breadth `Cb·B` and draught T:
//!
//!   ```text
//!   Fn = U/√(gL),  α = 1 - Fn √(kL) cos β  (= ωe/ω),  kx = k cos β,  u = kx L/2
//!   A  = 2 sin(k Cb B α²/2) exp(-k T α²)
//!   f  = √((1 - kT)² + (A²/(k Cb B α³))²),   κ = exp(-|kx| T)
//!   F  = κ f sin(u)/u
//!   G  = κ f (24/((kx L)² L)) (sin u - u cos u)
//!   η  = 1/√((1 - 2kTα²)² + (A²/(k Cb B α²))²)
//!   heave amplitude / a = η F,   pitch amplitude / a = η G
//!   ```
//!
//!   The paper gives amplitudes. The phases here: heave (up) in phase with
//!   the wave at the origin and pitch in phase with the slope `∂ζ/∂x` (their
//!   long-wave limits, F → 1 and G → kx), lagged by the argument of the
//!   second-order denominator `(1 - 2kTα²) + i sgn(α) A²/(k Cb B α²)` whose
//!   modulus is `1/η` (the heave equation of motion the paper's η comes
//!   from). `G` is kept with its sign (it is odd in `kx`), so pitch turns
//!   with the wave direction.
//! - Sway (not in the paper; a simple closed form of this crate): the
//!   ship follows the horizontal wave-particle motion across it, taken at half
//!   draught (`exp(-kT/2)`) and averaged over the length like the heave
//!   excitation (`sin u/u`): `y = Re(-i a sin β e^{-kT/2} sin(u)/u e^{iψ})`.
//!   Deep-water particles at the surface move `a` along the direction of
//!   travel, a quarter period ahead of the elevation.

use num_complex::Complex64;

use crate::waves::{WaveComponent, GRAVITY};

/// The ship's main particulars and roll characteristics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ship {
    /// Length L \[m\].
    pub length: f64,
    /// Beam B \[m\].
    pub beam: f64,
    /// Draught T \[m\].
    pub draft: f64,
    /// Metacentric height GM \[m\].
    pub metacentric_height: f64,
    /// Block coefficient Cb \[1\].
    pub block_coefficient: f64,
    /// Roll damping ratio ζφ \[1\].
    pub roll_damping_ratio: f64,
    /// Effective wave slope coefficient r \[1\].
    pub effective_slope_coefficient: f64,
}

/// The transfer functions of the ship's motions at its reference point for
/// one wave component, per metre of wave amplitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transfer {
    /// Roll \[rad/m\].
    pub roll: Complex64,
    /// Pitch \[rad/m\].
    pub pitch: Complex64,
    /// Heave, positive down \[m/m\].
    pub heave: Complex64,
    /// Sway, positive to starboard \[m/m\].
    pub sway: Complex64,
}

/// `sin x / x`, 1 at 0 (the series below 1e-4, where it is exact to f64).
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// `(sin u - u cos u)/u²`, odd, `u/3 - u³/30 + ...` near 0 (the series below
/// 1e-3, where its next term u⁵/840 is below 1e-18).
fn pitch_shape(u: f64) -> f64 {
    if u.abs() < 1e-3 {
        u / 3.0 - u.powi(3) / 30.0
    } else {
        (u.sin() - u * u.cos()) / (u * u)
    }
}

impl Ship {
    /// `C = 0.373 + 0.023 B/T - 0.043 L/100` of the IMO roll period formula.
    pub fn roll_period_coefficient(&self) -> f64 {
        0.373 + 0.023 * self.beam / self.draft - 0.043 * self.length / 100.0
    }

    /// `Tφ = 2 C B / √GM` \[s\] (IMO, dimensional).
    pub fn roll_natural_period(&self) -> f64 {
        2.0 * self.roll_period_coefficient() * self.beam / self.metacentric_height.sqrt()
    }

    /// `ωφ = 2π/Tφ` \[rad/s\].
    pub fn roll_natural_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.roll_natural_period()
    }

    /// Roll's frequency response to its quasi-static value,
    /// `ωφ² / (ωφ² - ωe² + 2i ζφ ωφ ωe)`.
    pub fn roll_amplification(&self, encounter_frequency: f64) -> Complex64 {
        let wn = self.roll_natural_frequency();
        let we = encounter_frequency;
        let denominator =
            Complex64::new(wn * wn - we * we, 2.0 * self.roll_damping_ratio * wn * we);
        Complex64::from(wn * wn) / denominator
    }

    /// The transfer functions for `wave` at ship speed `speed` \[m/s\].
    pub fn transfer(&self, wave: &WaveComponent, speed: f64) -> Transfer {
        let i = Complex64::i();
        let k = wave.wave_number();
        let (sin_b, cos_b) = wave.direction.sin_cos();

        // Roll on the effective slope: -∂ζ/∂y = Re(i k sin β a e^{iψ}).
        let roll_quasi_static = i * (self.effective_slope_coefficient * k * sin_b);
        let roll = self.roll_amplification(wave.encounter_frequency(speed)) * roll_quasi_static;

        // Jensen, Mansour & Olsen (2004), with sin(x)/x written out so that
        // A/(k Cb B α²) stays finite at α = 0.
        let (l, t) = (self.length, self.draft);
        let b = self.block_coefficient * self.beam;
        let froude = speed / (GRAVITY * l).sqrt();
        let alpha = 1.0 - froude * (k * l).sqrt() * cos_b;
        let a2 = alpha * alpha;
        let damping_shape = sinc(0.5 * k * b * a2) * (-k * t * a2).exp(); // A/(k B α²)
        let f = (1.0 - k * t).hypot(k * b * alpha * damping_shape.powi(2));
        let kx = k * cos_b;
        let u = 0.5 * kx * l;
        let kappa = (-kx.abs() * t).exp();
        let heave_excitation = kappa * f * sinc(u);
        let pitch_excitation = kappa * f * 6.0 / l * pitch_shape(u);
        let dynamic = Complex64::new(
            1.0 - 2.0 * k * t * a2,
            alpha.signum() * k * b * a2 * damping_shape.powi(2),
        )
        .inv();
        // Heave up in phase with ζ; z is down. Pitch with ∂ζ/∂x = Re(-i kx a e^{iψ}).
        let heave = -dynamic * heave_excitation;
        let pitch = -i * dynamic * pitch_excitation;

        let sway = -i * (sin_b * (-0.5 * k * t).exp() * sinc(u));
        Transfer {
            roll,
            pitch,
            heave,
            sway,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The docs/DECK.md frigate.
    const FRIGATE: Ship = Ship {
        length: 132.0,
        beam: 17.4,
        draft: 5.0,
        metacentric_height: 1.2,
        block_coefficient: 0.49,
        roll_damping_ratio: 0.08,
        effective_slope_coefficient: 0.75,
    };

    /// Hand arithmetic on the IMO formula to 4 digits.
    const HAND_TOL: f64 = 1e-3;
    /// Series cut-offs of `sinc` and `pitch_shape`: next terms below 1e-15.
    const SERIES_TOL: f64 = 1e-15;
    /// `sin u - u cos u` at u = 1e-3 cancels to u³/3: ε·u absolute error,
    /// 1e-13 after the division by u².
    const CANCELLATION_TOL: f64 = 1e-12;

    #[test]
    fn imo_roll_period_of_the_frigate() {
        // C = 0.373 + 0.023·3.48 - 0.043·1.32 = 0.39628;
        // Tφ = 2·0.39628·17.4/√1.2 = 12.589 s.
        assert!((FRIGATE.roll_period_coefficient() - 0.39628).abs() < SERIES_TOL);
        assert!((FRIGATE.roll_natural_period() / 12.589 - 1.0).abs() < HAND_TOL);
    }

    #[test]
    fn series_branches_join_the_closed_forms() {
        for x in [1e-4f64, -1e-4] {
            assert!((sinc(x) - x.sin() / x).abs() < SERIES_TOL);
        }
        for u in [1e-3f64, -1e-3] {
            let exact = (u.sin() - u * u.cos()) / (u * u);
            assert!((pitch_shape(u) - exact).abs() < CANCELLATION_TOL, "{u}");
        }
    }

    #[test]
    fn pitch_turns_sign_with_the_wave_direction() {
        let wave = |direction| WaveComponent {
            amplitude: 1.0,
            frequency: 0.6,
            direction,
            phase: 0.0,
        };
        let head = FRIGATE.transfer(&wave(std::f64::consts::PI), 0.0);
        let following = FRIGATE.transfer(&wave(0.0), 0.0);
        assert!((head.pitch + following.pitch).norm() < SERIES_TOL);
        assert!((head.heave - following.heave).norm() < SERIES_TOL);
    }
}
