//! The whole parameter set of a deck-motion run, its defaults (docs/DECK.md §2:
//! sea state 6 on an F124-like frigate), its validation and the
//! [`DeckMotion`] it builds.
//!
//! Error messages name the parameters as the FMU does (`speed`,
//! `ship.length`, `spot.x`, ...), with the rule and the value.

use std::f64::consts::PI;
use std::fmt;

use crate::motion::{DeckMotion, Spot};
use crate::sea_state::{bales, FIRST_SEA_STATE, LAST_SEA_STATE};
use crate::ship::Ship;
use crate::spectrum::{Spectrum, SpectrumKind};
use crate::spreading::Spreading;
use crate::waves::{irregular_sea, regular_sea};

/// One knot \[m/s\] (1852 m per hour).
pub const KNOT: f64 = 1852.0 / 3600.0;
/// The fewest wave components of an irregular sea.
pub const MIN_COMPONENTS: i32 = 150;
/// The most wave components of an irregular sea.
pub const MAX_COMPONENTS: i32 = 300;
/// `|heading|` must not exceed this \[rad\]: one full turn, `2π`. A heading
/// is a direction, so every value is reached inside `[-2π, 2π]` in both
/// the `0..360°` and the `-180..180°` conventions; beyond it the same
/// direction is counted again or, far more likely, the value is in degrees
/// (`heading = 400`).
pub const HEADING_LIMIT: f64 = 2.0 * PI;

/// Irregular sea from a spectrum, or one regular wave.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeaKind {
    Irregular(SpectrumKind),
    /// One wave of height Hs and period Tp travelling along `heading`.
    Regular,
}

/// A parameter set that cannot make a sea or a ship.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigError(pub String);

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ConfigError {}

/// `spectrum`'s Integer codes (the FMU's Integer parameter, not an FMI
/// Enumeration: DNV's libcosim and Ecos ignore Enumerations, so an SSP could
/// not set one).
const SPECTRUM_CODES: &str = "1 (Bretschneider/ITTC), 2 (JONSWAP) or 3 (regular wave)";

/// `spreading`'s Integer codes.
const SPREADING_CODES: &str = "1 (long-crested) or 2 (cos^2 short-crested)";

impl SeaKind {
    /// The sea of `spectrum` code `code`: 1 Bretschneider/ITTC, 2 JONSWAP,
    /// 3 one regular wave; any other code is refused naming `spectrum`,
    /// the codes and the value.
    pub fn from_code(code: i32) -> Result<SeaKind, ConfigError> {
        match code {
            1 => Ok(SeaKind::Irregular(SpectrumKind::Bretschneider)),
            2 => Ok(SeaKind::Irregular(SpectrumKind::Jonswap)),
            3 => Ok(SeaKind::Regular),
            _ => Err(ConfigError(format!(
                "spectrum = {code} must be {SPECTRUM_CODES}"
            ))),
        }
    }

    /// The Integer code of `spectrum`.
    pub fn code(self) -> i32 {
        match self {
            SeaKind::Irregular(SpectrumKind::Bretschneider) => 1,
            SeaKind::Irregular(SpectrumKind::Jonswap) => 2,
            SeaKind::Regular => 3,
        }
    }
}

impl Spreading {
    /// The spreading of `spreading` code `code`: 1 long-crested, 2 cos²
    /// short-crested; any other code is refused naming `spreading`, the
    /// codes and the value.
    pub fn from_code(code: i32) -> Result<Spreading, ConfigError> {
        match code {
            1 => Ok(Spreading::LongCrested),
            2 => Ok(Spreading::CosineSquared),
            _ => Err(ConfigError(format!(
                "spreading = {code} must be {SPREADING_CODES}"
            ))),
        }
    }

    /// The Integer code of `spreading`.
    pub fn code(self) -> i32 {
        match self {
            Spreading::LongCrested => 1,
            Spreading::CosineSquared => 2,
        }
    }
}

/// Every parameter of a deck-motion run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeckConfig {
    /// Seed of the ChaCha8 generator of phases, frequencies and directions.
    pub seed: u64,
    /// Sea state (Bales 1983, 2..=8) giving Hs and Tp where they are 0.
    pub sea_state: i32,
    /// Significant wave height \[m\]; 0 = from `sea_state`.
    pub significant_wave_height: f64,
    /// Peak period \[s\]; 0 = from `sea_state`.
    pub peak_period: f64,
    pub sea: SeaKind,
    pub spreading: Spreading,
    /// Number of wave components of an irregular sea.
    pub components: i32,
    /// Added to the time before the sea is evaluated \[s\] (picks a window).
    pub time_offset: f64,
    /// Main wave direction relative to the bow \[rad\]; π = head seas;
    /// within `±HEADING_LIMIT` (2π).
    pub heading: f64,
    /// Ship speed \[m/s\], >= 0.
    pub speed: f64,
    pub ship: Ship,
    /// The landing spot in body axes from the reference point \[m\].
    pub spot: Spot,
}

impl Default for DeckConfig {
    fn default() -> Self {
        DeckConfig {
            seed: 1,
            sea_state: 6,
            significant_wave_height: 0.0,
            peak_period: 0.0,
            sea: SeaKind::Irregular(SpectrumKind::Bretschneider),
            spreading: Spreading::CosineSquared,
            components: 200,
            time_offset: 0.0,
            heading: 150.0 * PI / 180.0,
            speed: 15.0 * KNOT,
            ship: Ship {
                length: 132.0,
                beam: 17.4,
                draft: 5.0,
                metacentric_height: 1.2,
                // docs/DECK.md gives no block coefficient: its figures are those of
                // the Jensen-Mansour-Olsen box of the full beam (Cb = 1). The
                // F124's own, 5 800 t/(1.025·132·17.4·5.0 m³) = 0.49, narrows
                // the box, lowers its damping and raises pitch at 15 kn by
                // about 30 % (see the crate's documentation).
                block_coefficient: 1.0,
                roll_damping_ratio: 0.08,
                effective_slope_coefficient: 0.75,
            },
            spot: Spot {
                x: -55.0,
                y: 0.0,
                z: -5.0,
            },
        }
    }
}

fn rule(ok: bool, message: impl FnOnce() -> String) -> Result<(), ConfigError> {
    if ok {
        Ok(())
    } else {
        Err(ConfigError(message()))
    }
}

fn positive(name: &str, value: f64) -> Result<(), ConfigError> {
    rule(value > 0.0, || format!("{name} = {value} must be > 0"))
}

fn non_negative(name: &str, value: f64, zero_means: &str) -> Result<(), ConfigError> {
    rule(value >= 0.0, || {
        format!("{name} = {value} must be >= 0{zero_means}")
    })
}

impl DeckConfig {
    /// The significant wave height and peak period in use \[m, s\]: the
    /// explicit ones, or the sea state's where they are 0.
    pub fn sea_parameters(&self) -> Result<(f64, f64), ConfigError> {
        let from_sea_state = "; 0 takes it from seaState";
        non_negative(
            "significantWaveHeight",
            self.significant_wave_height,
            from_sea_state,
        )?;
        non_negative("peakPeriod", self.peak_period, from_sea_state)?;
        let needs_table = self.significant_wave_height == 0.0 || self.peak_period == 0.0;
        let table = bales(self.sea_state);
        rule(!needs_table || table.is_some(), || {
            format!(
                "seaState = {} must be in {FIRST_SEA_STATE}..={LAST_SEA_STATE} (Bales 1983) \
                 when significantWaveHeight or peakPeriod is 0",
                self.sea_state
            )
        })?;
        let pick = |explicit: f64, tabled: fn(&crate::sea_state::SeaState) -> f64| {
            if explicit > 0.0 {
                explicit
            } else {
                table.as_ref().map(tabled).unwrap_or(explicit)
            }
        };
        Ok((
            pick(self.significant_wave_height, |s| s.significant_wave_height),
            pick(self.peak_period, |s| s.peak_period),
        ))
    }

    /// Checks every rule; the first broken one is the error.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.sea_parameters()?;
        rule(
            (MIN_COMPONENTS..=MAX_COMPONENTS).contains(&self.components),
            || {
                format!(
                    "waveComponents = {} must be in {MIN_COMPONENTS}..={MAX_COMPONENTS}",
                    self.components
                )
            },
        )?;
        rule(self.heading.abs() <= HEADING_LIMIT, || {
            format!(
                "heading = {} rad must be in [-2 pi, 2 pi] = [{}, {HEADING_LIMIT}] rad \
                 (one turn either way; a heading in degrees must be converted to radians)",
                self.heading, -HEADING_LIMIT
            )
        })?;
        non_negative("speed", self.speed, "")?;
        let ship = &self.ship;
        positive("ship.length", ship.length)?;
        positive("ship.beam", ship.beam)?;
        positive("ship.draft", ship.draft)?;
        positive("ship.metacentricHeight", ship.metacentric_height)?;
        rule(
            ship.block_coefficient > 0.0 && ship.block_coefficient <= 1.0,
            || {
                format!(
                    "ship.blockCoefficient = {} must be in (0, 1]",
                    ship.block_coefficient
                )
            },
        )?;
        rule(
            ship.roll_damping_ratio > 0.0 && ship.roll_damping_ratio < 1.0,
            || {
                format!(
                    "ship.rollDampingRatio = {} must be in (0, 1)",
                    ship.roll_damping_ratio
                )
            },
        )?;
        non_negative(
            "ship.effectiveSlopeCoefficient",
            ship.effective_slope_coefficient,
            "",
        )?;
        rule(ship.roll_period_coefficient() > 0.0, || {
            format!(
                "the IMO roll coefficient C = 0.373 + 0.023 B/T - 0.043 L/100 = {} of \
                 ship.beam = {}, ship.draft = {}, ship.length = {} must be > 0",
                ship.roll_period_coefficient(),
                ship.beam,
                ship.draft,
                ship.length
            )
        })?;
        let (x, y) = (self.spot.x, self.spot.y);
        rule(x.abs() <= 0.5 * ship.length, || {
            format!(
                "spot.x = {x} m is outside the ship: |spot.x| must be <= ship.length/2 = {} m",
                0.5 * ship.length
            )
        })?;
        rule(y.abs() <= 0.5 * ship.beam, || {
            format!(
                "spot.y = {y} m is outside the ship: |spot.y| must be <= ship.beam/2 = {} m",
                0.5 * ship.beam
            )
        })
    }

    /// The deck motion of this parameter set (time offset not applied).
    pub fn build(&self) -> Result<DeckMotion, ConfigError> {
        self.validate()?;
        let (hs, tp) = self.sea_parameters()?;
        let waves = match self.sea {
            SeaKind::Regular => regular_sea(hs, tp, self.heading),
            SeaKind::Irregular(kind) => irregular_sea(
                &Spectrum::new(kind, hs, tp),
                self.spreading,
                self.heading,
                self.components as usize,
                self.seed,
            ),
        };
        Ok(DeckMotion::new(&waves, &self.ship, self.speed, self.spot))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A change to the defaults and the start of the message refusing it.
    type Case = (fn(&mut DeckConfig), &'static str);

    fn refused(change: impl FnOnce(&mut DeckConfig)) -> String {
        let mut c = DeckConfig::default();
        change(&mut c);
        c.validate().unwrap_err().0
    }

    #[test]
    fn defaults_take_sea_state_6() {
        assert_eq!(DeckConfig::default().sea_parameters(), Ok((5.0, 12.4)));
        let explicit = DeckConfig {
            significant_wave_height: 2.0,
            ..DeckConfig::default()
        };
        assert_eq!(explicit.sea_parameters(), Ok((2.0, 12.4)));
    }

    #[test]
    fn spectrum_and_spreading_codes_round_trip_and_others_are_refused() {
        for code in 1..=3 {
            assert_eq!(SeaKind::from_code(code).map(SeaKind::code), Ok(code));
        }
        for code in 1..=2 {
            assert_eq!(Spreading::from_code(code).map(Spreading::code), Ok(code));
        }
        assert_eq!(
            SeaKind::from_code(4).unwrap_err().0,
            "spectrum = 4 must be 1 (Bretschneider/ITTC), 2 (JONSWAP) or 3 (regular wave)"
        );
        assert_eq!(
            Spreading::from_code(0).unwrap_err().0,
            "spreading = 0 must be 1 (long-crested) or 2 (cos^2 short-crested)"
        );
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        let cases: [Case; 10] = [
            (
                |c| c.heading = 400.0,
                "heading = 400 rad must be in [-2 pi, 2 pi]",
            ),
            (
                |c| c.heading = -7.0,
                "heading = -7 rad must be in [-2 pi, 2 pi]",
            ),
            (
                |c| c.significant_wave_height = -1.0,
                "significantWaveHeight = -1",
            ),
            (|c| c.peak_period = -2.0, "peakPeriod = -2"),
            (|c| c.speed = -3.0, "speed = -3"),
            (|c| c.spot.x = 70.0, "spot.x = 70 m is outside the ship"),
            (|c| c.spot.y = -9.0, "spot.y = -9 m is outside the ship"),
            (|c| c.sea_state = 12, "seaState = 12"),
            (|c| c.ship.length = 0.0, "ship.length = 0 must be > 0"),
            (|c| c.components = 10, "waveComponents = 10"),
        ];
        for (change, expected) in cases {
            let message = refused(change);
            assert!(message.starts_with(expected), "{message}");
        }
    }
}
