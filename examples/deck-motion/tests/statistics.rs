//! Statistics of the synthesized sea and of the default ship's motion
//! against docs/DECK.md §2.

use std::f64::consts::{FRAC_PI_2, PI};

use DeckMotion::config::{DeckConfig, SeaKind};
use DeckMotion::motion::{DeckMotion as Motion, SpotMotion};
use DeckMotion::spectrum::{Spectrum, SpectrumKind};
use DeckMotion::waves::WaveComponent;

/// docs/DECK.md: `4·√m₀` of the synthesized elevation equals Hs within 3 % over
/// an hour (random-phase sums of fixed amplitudes: the hour's variance
/// differs from `m₀` by the cross terms of neighbouring components).
const HS_TOL: f64 = 0.03;
/// docs/DECK.md: a correct implementation reproduces the frequency-domain
/// significant amplitudes within about 15 % in a 30-minute run.
const SIGNIFICANT_TOL: f64 = 0.15;
/// docs/DECK.md gives its frequency-domain figures to two digits (±2 % at 2.4).
const DECK_MD_DIGITS_TOL: f64 = 0.03;

const HOUR: f64 = 3600.0;
const HALF_HOUR: f64 = 1800.0;
/// Sampling interval: at least 18 samples per period of the fastest
/// component (ωe ≈ 3.5 rad/s), so the sampled variance of each sinusoid is
/// its continuous one up to end effects of order 1/(samples).
const DT: f64 = 0.1;

/// 2·std of `channel` over `[0, duration]`: the significant amplitude.
fn significant(motion: &Motion, duration: f64, channel: impl Fn(&SpotMotion) -> f64) -> f64 {
    let n = (duration / DT) as usize;
    let samples: Vec<f64> = (0..=n)
        .map(|i| channel(&motion.at(i as f64 * DT)))
        .collect();
    let mean = samples.iter().sum::<f64>() / samples.len() as f64;
    let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / samples.len() as f64;
    2.0 * variance.sqrt()
}

fn config(kind: SpectrumKind, seed: u64) -> DeckConfig {
    DeckConfig {
        sea: SeaKind::Irregular(kind),
        seed,
        ..DeckConfig::default()
    }
}

#[test]
fn four_root_m0_of_the_synthesized_sea_is_hs() {
    for kind in [SpectrumKind::Bretschneider, SpectrumKind::Jonswap] {
        for seed in [1, 2] {
            let motion = config(kind, seed).build().unwrap();
            let hs = 2.0 * significant(&motion, HOUR, |m| m.elevation.value);
            assert!(
                (hs / 5.0 - 1.0).abs() < HS_TOL,
                "{kind:?}, seed {seed}: 4√m0 = {hs}"
            );
        }
    }
}

/// The four significant amplitudes docs/DECK.md §2 names, of a motion record:
/// roll [deg], pitch [deg], deck heave [m], deck vertical velocity [m/s].
fn deck_figures(motion: &Motion) -> [f64; 4] {
    let deg = 180.0 / PI;
    [
        significant(motion, HALF_HOUR, |m| m.roll.value) * deg,
        significant(motion, HALF_HOUR, |m| m.pitch.value) * deg,
        significant(motion, HALF_HOUR, |m| m.heave.value),
        significant(motion, HALF_HOUR, |m| m.heave.rate),
    ]
}

/// docs/DECK.md §2's frequency-domain significant amplitudes for the defaults.
const DECK_MD: [f64; 4] = [3.8, 2.6, 3.0, 2.4];
const NAMES: [&str; 4] = [
    "roll [deg]",
    "pitch [deg]",
    "deck heave [m]",
    "deck vertical velocity [m/s]",
];

/// Frequency bins of the independent frequency-domain estimate.
const GRID_FREQUENCIES: usize = 700;
/// Direction bins of the independent frequency-domain estimate.
const GRID_DIRECTIONS: usize = 180;

/// The defaults' significant amplitudes in the frequency domain, with no
/// random numbers: `2√m₀` of each channel, `m₀ = ∫∫ |H(ω, β)|² S(ω) D(β - β₀)
/// dω dβ` by the midpoint rule over `[ωp/2, 4ωp] × [β₀ - π/2, β₀ + π/2]`
/// (the same band as the synthesis), the transfer functions and lever arm
/// being the crate's.
fn frequency_domain_figures() -> [f64; 4] {
    let c = DeckConfig::default();
    let (hs, tp) = c.sea_parameters().unwrap();
    let spectrum = Spectrum::new(SpectrumKind::Bretschneider, hs, tp);
    let wp = spectrum.peak_frequency();
    let (dw, dmu) = (
        3.5 * wp / GRID_FREQUENCIES as f64,
        PI / GRID_DIRECTIONS as f64,
    );
    let mut grid = Vec::with_capacity(GRID_FREQUENCIES * GRID_DIRECTIONS);
    for i in 0..GRID_FREQUENCIES {
        let frequency = 0.5 * wp + (i as f64 + 0.5) * dw;
        for j in 0..GRID_DIRECTIONS {
            let mu = -FRAC_PI_2 + (j as f64 + 0.5) * dmu;
            let spreading = 2.0 / PI * mu.cos().powi(2);
            grid.push(WaveComponent {
                amplitude: (2.0 * spectrum.density(frequency) * dw * spreading * dmu).sqrt(),
                frequency,
                direction: c.heading + mu,
                phase: 0.0,
            });
        }
    }
    let v = Motion::new(&grid, &c.ship, c.speed, c.spot).variances();
    let deg = 180.0 / PI;
    [
        2.0 * v.roll.sqrt() * deg,
        2.0 * v.pitch.sqrt() * deg,
        2.0 * v.heave.sqrt(),
        2.0 * v.heave_rate.sqrt(),
    ]
}

#[test]
fn thirty_minutes_of_the_defaults_reproduce_the_frequency_domain_estimate() {
    let measured = deck_figures(&DeckConfig::default().build().unwrap());
    let expected = frequency_domain_figures();
    for i in 0..4 {
        eprintln!(
            "{}: 30 min {:.3}, frequency domain {:.3}, docs/DECK.md {}",
            NAMES[i], measured[i], expected[i], DECK_MD[i]
        );
    }
    for i in 0..4 {
        assert!(
            (measured[i] / expected[i] - 1.0).abs() < SIGNIFICANT_TOL,
            "{}: 30 min {} against the frequency-domain {}",
            NAMES[i],
            measured[i],
            expected[i]
        );
    }
}

#[test]
fn the_frequency_domain_estimate_of_the_defaults_is_deck_md() {
    let expected = frequency_domain_figures();
    for i in 0..4 {
        assert!(
            (expected[i] / DECK_MD[i] - 1.0).abs() < DECK_MD_DIGITS_TOL,
            "{}: frequency domain {} against docs/DECK.md's {}",
            NAMES[i],
            expected[i],
            DECK_MD[i]
        );
    }
}

/// docs/DECK.md's figures, which are those of the Jensen-Mansour-Olsen box of the
/// full beam (`ship.blockCoefficient` = 1, the default).
#[test]
fn thirty_minutes_of_the_defaults_reproduce_deck_md() {
    let measured = deck_figures(&DeckConfig::default().build().unwrap());
    for i in 0..4 {
        assert!(
            (measured[i] / DECK_MD[i] - 1.0).abs() < SIGNIFICANT_TOL,
            "{}: {} against docs/DECK.md's {}",
            NAMES[i],
            measured[i],
            DECK_MD[i]
        );
    }
}
