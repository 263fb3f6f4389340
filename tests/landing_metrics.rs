//! The landing metrics' bookkeeping (LANDING.md §6) on hand-made samples.

use flexgear::landing::metrics::{LandingMetrics, Sample, TIP_OVER_ROLL};

fn sample(time: f64, in_contact: [bool; 2], deck_coordinates: [f64; 2]) -> Sample {
    Sample {
        time,
        in_contact,
        deck_coordinates,
        normal_forces: [0.0; 2],
        stress_ratios: [0.0; 2],
        roll_error: 0.0,
        roll_relative_to_deck: 0.0,
        deck_clearance: 0.1,
    }
}

#[test]
fn touchdown_slide_spread_and_roll_error_count_from_contact() {
    let mut m = LandingMetrics::default();
    assert_eq!(m.touchdown_time, -1.0);
    // In the air: a roll error does not count yet.
    m.update(&Sample {
        roll_error: 0.3,
        ..sample(0.0, [false, false], [0.4, -0.4])
    });
    assert_eq!(m.max_roll_error, 0.0);
    // The right foot touches first: touchdown, but no slide reference yet.
    m.update(&Sample {
        roll_error: -0.05,
        normal_forces: [120.0, 0.0],
        stress_ratios: [0.2, 0.1],
        ..sample(0.1, [true, false], [0.45, -0.4])
    });
    assert_eq!(m.touchdown_time, 0.1);
    assert_eq!(m.max_roll_error, 0.05);
    assert_eq!((m.max_normal_force, m.max_stress_ratio), (120.0, 0.2));
    assert_eq!(m.both_down, None);
    // Both down: midpoint 0.0, distance 0.9 are the references.
    m.update(&sample(0.2, [true, true], [0.45, -0.45]));
    assert_eq!(m.both_down, Some([0.0, 0.9]));
    // Both feet move outward by 1 cm (spread) and the pair 3 cm down the
    // deck (slide): the two are told apart.
    m.update(&sample(0.3, [true, true], [0.46 - 0.03, -0.46 - 0.03]));
    assert!((m.max_slide - 0.03).abs() < 1e-15);
    assert!((m.max_spread - 0.02).abs() < 1e-15);
    // A later lift-off keeps the maxima and the touchdown time.
    m.update(&sample(0.4, [false, false], [0.45, -0.45]));
    assert_eq!(m.touchdown_time, 0.1);
    assert!((m.max_slide - 0.03).abs() < 1e-15);
}

#[test]
fn tipped_over_latches_on_roll_or_clearance() {
    let mut m = LandingMetrics::default();
    m.update(&Sample {
        roll_relative_to_deck: 0.99 * TIP_OVER_ROLL,
        ..sample(0.0, [true, true], [0.4, -0.4])
    });
    assert!(!m.tipped_over);
    m.update(&Sample {
        roll_relative_to_deck: -1.01 * TIP_OVER_ROLL,
        ..sample(0.1, [true, true], [0.4, -0.4])
    });
    assert!(m.tipped_over);
    m.update(&sample(0.2, [true, true], [0.4, -0.4]));
    assert!(m.tipped_over, "latched");
    let mut m = LandingMetrics::default();
    m.update(&Sample {
        deck_clearance: -1e-3,
        ..sample(0.0, [true, true], [0.4, -0.4])
    });
    assert!(m.tipped_over);
}
