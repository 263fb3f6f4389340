//! The landing metrics of LANDING.md §6, held over the run (a discrete
//! state, saved with the simulation): updated at every reported time, at
//! every accepted integrator step's end, and inside each step at most a
//! quarter step apart (`LandingPlant::accept_in_step`).
//!
//! ```text
//! landing.touchdownTime   first t with a foot in contact (-1 before)
//! landing.maxStressRatio  max over t and legs of legR.stressRatio
//! landing.maxNormalForce  max over t and feet of F_n
//! landing.maxSlide        max |m(t) - m(t₂)|,  m = (s_R + s_L)/2
//! landing.maxSpread       max |d(t) - d(t₂)|,  d = s_R - s_L
//! landing.maxRollError    max |θ - θ_d| from touchdown on
//! landing.tippedOver      latched: |θ - φ| > 60° or fuselage.deckClearance < 0
//! ```
//!
//! `s_i = (P_i - D)·τ̂` are the contact points in deck-fixed coordinates and
//! `t₂` the first time both feet were in contact: the midpoint moving is
//! the gear sliding, the distance changing is the compliant legs spreading
//! (or closing) under load.

use serde::{Deserialize, Serialize};

/// `|θ - φ|` beyond which the gear counts as tipped over \[rad\] (60°).
pub const TIP_OVER_ROLL: f64 = std::f64::consts::FRAC_PI_3;

/// What the metrics read at the end of a step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub time: f64,
    /// Right, left: `footR.inContact`.
    pub in_contact: [bool; 2],
    /// Right, left: `s_i` \[m\].
    pub deck_coordinates: [f64; 2],
    /// Right, left: `F_n` \[N\].
    pub normal_forces: [f64; 2],
    /// Right, left: `legR.stressRatio`.
    pub stress_ratios: [f64; 2],
    /// `θ - θ_d` \[rad\].
    pub roll_error: f64,
    /// `θ - φ` \[rad\].
    pub roll_relative_to_deck: f64,
    /// `fuselage.deckClearance` \[m\].
    pub deck_clearance: f64,
}

/// `landing.*`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingMetrics {
    /// `landing.touchdownTime` \[s\].
    pub touchdown_time: f64,
    /// `landing.maxStressRatio` \[-\].
    pub max_stress_ratio: f64,
    /// `landing.maxNormalForce` \[N\].
    pub max_normal_force: f64,
    /// `landing.maxSlide` \[m\].
    pub max_slide: f64,
    /// `landing.maxSpread` \[m\].
    pub max_spread: f64,
    /// `landing.maxRollError` \[rad\].
    pub max_roll_error: f64,
    /// `landing.tippedOver`.
    pub tipped_over: bool,
    /// `[m(t₂), d(t₂)]` once both feet have touched \[m\].
    pub both_down: Option<[f64; 2]>,
}

impl Default for LandingMetrics {
    fn default() -> Self {
        LandingMetrics {
            touchdown_time: -1.0,
            max_stress_ratio: 0.0,
            max_normal_force: 0.0,
            max_slide: 0.0,
            max_spread: 0.0,
            max_roll_error: 0.0,
            tipped_over: false,
            both_down: None,
        }
    }
}

impl LandingMetrics {
    /// Whether a foot has touched.
    pub fn touched_down(&self) -> bool {
        self.touchdown_time >= 0.0
    }

    /// Takes in the state at the end of an accepted step.
    pub fn update(&mut self, s: &Sample) {
        if !self.touched_down() && s.in_contact.iter().any(|&c| c) {
            self.touchdown_time = s.time;
        }
        let [right, left] = s.deck_coordinates;
        let (middle, distance) = ((right + left) / 2.0, right - left);
        if self.both_down.is_none() && s.in_contact.iter().all(|&c| c) {
            self.both_down = Some([middle, distance]);
        }
        if let Some([middle0, distance0]) = self.both_down {
            self.max_slide = self.max_slide.max((middle - middle0).abs());
            self.max_spread = self.max_spread.max((distance - distance0).abs());
        }
        if self.touched_down() {
            self.max_roll_error = self.max_roll_error.max(s.roll_error.abs());
        }
        self.max_stress_ratio = s
            .stress_ratios
            .iter()
            .fold(self.max_stress_ratio, |m, &r| m.max(r));
        self.max_normal_force = s
            .normal_forces
            .iter()
            .fold(self.max_normal_force, |m, &f| m.max(f));
        self.tipped_over |= s.roll_relative_to_deck.abs() > TIP_OVER_ROLL || s.deck_clearance < 0.0;
    }
}
