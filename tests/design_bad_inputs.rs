//! Bad inputs give an error naming the quantity, not a number.

mod design_support;

use std::f64::consts::PI;

use flexgear::design::prb3r::{SolverSettings, SU_2009};
use flexgear::design::tip::TipLoad;
use flexgear::design::{max_ground_angle, max_tip_slope, DesignError};

#[test]
fn negative_or_nan_geometry_is_rejected() {
    let err = max_tip_slope(114e9, 1170e6, 1.0, -0.2, 0.002).unwrap_err();
    assert_eq!(
        err.to_string(),
        "link length l [m] must be finite and > 0, got -0.2"
    );
    assert!(max_tip_slope(114e9, 1170e6, 1.0, 0.2, f64::NAN).is_err());
    assert!(max_tip_slope(114e9, 1170e6, 0.0, 0.2, 0.002).is_err());
    let err = max_ground_angle(114e9, 1170e6, 1.0, 0.2, 0.002, Some(-0.1)).unwrap_err();
    assert!(err.to_string().contains("rigid offset L0"), "{err}");
}

/// An axial compression past the 3R chain's buckling load: the straight
/// chain is an equilibrium, but an unstable one.
#[test]
fn compression_past_buckling_is_unreachable() {
    let err = SU_2009.solve(&TipLoad::force(10.0, PI)).unwrap_err();
    assert!(
        matches!(err, DesignError::Unstable { min_eigenvalue, .. } if min_eigenvalue < 0.0),
        "{err}"
    );
}

/// A load the Newton iteration cannot reach within its budget.
#[test]
fn exhausted_newton_budget_is_an_error() {
    let settings = SolverSettings {
        max_iterations: 1,
        max_load_step: 100.0,
        ..SolverSettings::default()
    };
    let err = SU_2009
        .solve_with(&TipLoad::force(8.0, PI / 2.0), &settings)
        .unwrap_err();
    assert!(
        matches!(err, DesignError::NoConvergence { iterations: 1, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("PRB 3R statics"));
}

#[test]
fn non_finite_loads_are_rejected() {
    assert!(SU_2009.solve(&TipLoad::moment(f64::INFINITY)).is_err());
    assert!(SU_2009.solve(&TipLoad::force(-1.0, 0.0)).is_err());
}

/// Loads past the solvers' range are refused at once, not ground through.
#[test]
fn huge_loads_are_refused() {
    use flexgear::design::elastica::solve_elastica;
    for load in [TipLoad::force(1e6, PI), TipLoad::moment(-1e3)] {
        assert!(matches!(
            SU_2009.solve(&load),
            Err(DesignError::OutOfRange { .. })
        ));
        assert!(matches!(
            solve_elastica(&load),
            Err(DesignError::OutOfRange { .. })
        ));
    }
}

/// The whole-gear report refuses a negative weight (the foot loads take its
/// size, so -5 N used to pass as 5 N) and states the K_t rule without an
/// upper bound of `f64::MAX` written out in 309 digits.
#[test]
fn gear_report_refuses_negative_weight_and_states_the_kt_rule() {
    use flexgear::design::report::{design_gear, GearDesignInput};
    let input = design_support::paper_gear("ti13");
    assert!(design_gear(&input).is_ok());
    let err = design_gear(&GearDesignInput {
        weight: -5.0,
        ..input.clone()
    })
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "fuselage weight W [N] must be finite and > 0, got -5"
    );
    let err = design_gear(&GearDesignInput {
        hinge_stress_concentration: 0.0,
        ..input.clone()
    })
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "stress concentration K_t [-] must be finite and >= 1, got 0"
    );
    let err = design_gear(&GearDesignInput {
        ground_angle: -0.1,
        ..input
    })
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "ground angle gamma_g [rad] must be finite and >= 0, got -0.1"
    );
}
