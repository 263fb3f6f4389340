"""What the example co-simulation masters share, without fmpy: where `build-fmu` writes the
FMUs, and how DeckMotion's outputs drive FlexGearLanding's inputs.

Imported by `deck_coupling.py`, `deck_landing.py` and `landing_study.py` (whose Dask workers
get this module's code by value, so they need no copy of it).
"""

from __future__ import annotations

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]

# DeckMotion output -> FlexGearLanding input and the sign between them (docs/DECK.md §1,
# docs/LANDING.md §2): deck.x = sway, deck.y = -heave, deck.roll = -roll, the same for the rates.
LANDING_DECK_TO_GEAR = (
    ("sway", "deck.x", 1.0),
    ("heave", "deck.y", -1.0),
    ("roll", "deck.roll", -1.0),
    ("swayRate", "deck.xRate", 1.0),
    ("heaveRate", "deck.yRate", -1.0),
    ("rollRate", "deck.rollRate", -1.0),
    ("rollAcceleration", "deck.rollAcceleration", -1.0),
)


def default_fmu_dir() -> Path:
    """Where `cargo run --release -p build-fmu` writes the FMUs: `<cargo target dir>/fmu`."""
    target = os.environ.get("CARGO_TARGET_DIR")
    return (Path(target) if target else REPO_ROOT / "target") / "fmu"
