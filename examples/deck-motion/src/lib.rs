//! # DeckMotion: a ship's helideck in a seaway
//!
//! The motion of a landing spot on a frigate-like ship in an irregular
//! (Bretschneider or JONSWAP, long- or short-crested) or regular sea, as a
//! pure function of time with exact rates and accelerations, and the FMI 2.0
//! Co-Simulation FMU `DeckMotion.fmu` around it (docs/DECK.md).
//!
//! Frames and signs (docs/DECK.md §1): ship body axes x forward, y starboard, z
//! down; roll > 0 starboard down, pitch > 0 bow up, heave > 0 down; SI units
//! and radians. FlexGear's roll is the opposite:
//! `FlexGear.deck.roll = -DeckMotion.roll`.
//!
//! The physics, without FMI: [`spectrum`] → [`waves`] (with [`spreading`]
//! and [`sea_state`]) → [`ship`] transfer functions → [`motion`] at the
//! spot; [`config`] holds a whole parameter set. The FMU: [`variables`] (the
//! one table) and [`fmu`].
#![allow(non_snake_case)] // the library is named `DeckMotion` so the binary is `libDeckMotion.so`

pub mod config;
pub mod fmu;
pub mod motion;
pub mod sea_state;
pub mod ship;
pub mod spectrum;
pub mod spreading;
pub mod variables;
pub mod waves;

fmi2_export::export_fmi2!(fmu::DeckMotionFmu);
