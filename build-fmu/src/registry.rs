//! The FMUs of the workspace, as data: which crate builds each and what its
//! smoke run records, plots and reports.
//!
//! Adding an FMU is: a workspace crate with `crate-type = ["cdylib", "rlib"]`
//! whose root invokes `fmi2_export::export_fmi2!` for its model, its prose in
//! `<crate>/doc/` and the one-line `tests/model_description.rs`
//! (`fmi2_describe::committed_files_test!`) that writes its committed
//! `modelDescription/<Id>/` files; then one [`FmuSource`] line in [`FMUS`].
//! build-fmu links none of the FMU crates (their `fmi2*` symbols would
//! clash): it packs the committed files with the freshly built binary.

/// One FMU built by `build-fmu`.
pub struct FmuSource {
    /// `modelIdentifier`: the name of `<Id>.fmu`, `binaries/linux64/<Id>.so`
    /// and of its folder `modelDescription/<Id>/`.
    pub id: &'static str,
    /// The cargo package whose cdylib is the FMU binary.
    pub package: &'static str,
    /// The package's library target name (`lib<name>.so` is what cargo builds).
    pub lib_name: &'static str,
    /// The smoke run of the default experiment, if any.
    pub experiment: Option<&'static ExperimentPlan>,
}

/// What the smoke run of the default experiment records, plots and reports.
pub struct ExperimentPlan {
    /// Real variables recorded after `time`, in CSV column order.
    pub recorded: &'static [&'static str],
    /// The stacked panels of the plot, top to bottom.
    pub panels: &'static [Panel],
    /// The figures printed at the end of the run.
    pub summaries: &'static [Summary],
    /// Where the plot's time axis ends (`None`: at the end of the run).
    pub plot_until: Option<f64>,
}

/// One panel of the plot: a few recorded variables over time.
pub struct Panel {
    pub title: &'static str,
    pub y_label: &'static str,
    pub series: &'static [&'static str],
}

/// A figure printed after the run: `measure` over `variables` for
/// `time >= from_time`.
pub struct Summary {
    pub label: &'static str,
    pub variables: &'static [&'static str],
    pub from_time: f64,
    pub measure: Measure,
}

/// How a [`Summary`] reduces its samples to one number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    Min,
    Max,
    MaxAbs,
}

/// FlexGear's smoke run (docs/FMU.md §4 names): roll against reference, tracking
/// error, tip deflections and stress ratios of both legs.
pub const FLEXGEAR_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    recorded: &[
        "fuselage.roll",
        "fuselage.rollRate",
        "reference.roll",
        "control.error",
        "control.torque",
        "legR.tipDeflection",
        "legL.tipDeflection",
        "legR.stressRatio",
        "legL.stressRatio",
    ],
    panels: &[
        Panel {
            title: "Roll",
            y_label: "rad",
            series: &["fuselage.roll", "reference.roll"],
        },
        Panel {
            title: "Tracking error",
            y_label: "rad",
            series: &["control.error"],
        },
        Panel {
            title: "Tip deflection",
            y_label: "m",
            series: &["legR.tipDeflection", "legL.tipDeflection"],
        },
        Panel {
            title: "Stress ratio",
            y_label: "1",
            series: &["legR.stressRatio", "legL.stressRatio"],
        },
    ],
    summaries: &[
        Summary {
            label: "maximum |tracking error| after the first second [rad]",
            variables: &["control.error"],
            from_time: 1.0,
            measure: Measure::MaxAbs,
        },
        Summary {
            label: "maximum stress ratio [1]",
            variables: &["legR.stressRatio", "legL.stressRatio"],
            from_time: 0.0,
            measure: Measure::Max,
        },
    ],
    plot_until: None,
};

/// The Baseline smoke run: the exact decay of `x` from `x0`.
const BASELINE_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    recorded: &["x", "der(x)"],
    panels: &[Panel {
        title: "State and derivative",
        y_label: "1, 1/s",
        series: &["x", "der(x)"],
    }],
    summaries: &[Summary {
        label: "maximum |der(x)| [1/s]",
        variables: &["der(x)"],
        from_time: 0.0,
        measure: Measure::MaxAbs,
    }],
    plot_until: None,
};

/// The DeckMotion smoke run: ten minutes of the default sea state 6 at the
/// helideck.
const DECK_MOTION_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    recorded: &["roll", "rollRate", "pitch", "heave", "heaveRate", "sway"],
    panels: &[
        Panel {
            title: "Roll (> 0 starboard down) and pitch (> 0 bow up)",
            y_label: "rad",
            series: &["roll", "pitch"],
        },
        Panel {
            title: "Landing-spot heave (> 0 down)",
            y_label: "m",
            series: &["heave"],
        },
        Panel {
            title: "Landing-spot vertical velocity",
            y_label: "m/s",
            series: &["heaveRate"],
        },
    ],
    summaries: &[
        Summary {
            label: "maximum |roll| [rad]",
            variables: &["roll"],
            from_time: 0.0,
            measure: Measure::MaxAbs,
        },
        Summary {
            label: "maximum |heave| at the landing spot [m]",
            variables: &["heave"],
            from_time: 0.0,
            measure: Measure::MaxAbs,
        },
    ],
    plot_until: None,
};

/// The FlexGearLanding smoke run: the default 0.5 m/s touchdown on a still
/// deck (heights, roll, foot forces, stress ratios, slide).
const FLEXGEAR_LANDING_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    recorded: &[
        "fuselage.y",
        "fuselage.deckClearance",
        "footR.position.y",
        "footL.position.y",
        "fuselage.roll",
        "fuselage.rollRelativeToDeck",
        "footR.normalForce",
        "footL.normalForce",
        "legR.stressRatio",
        "legL.stressRatio",
        "landing.maxSlide",
        "landing.maxSpread",
        "control.torque",
    ],
    panels: &[
        Panel {
            title: "Heights: fuselage centre, its clearance above the deck, feet",
            y_label: "m",
            series: &[
                "fuselage.y",
                "fuselage.deckClearance",
                "footR.position.y",
                "footL.position.y",
            ],
        },
        Panel {
            title: "Roll: inertial and relative to the deck",
            y_label: "rad",
            series: &["fuselage.roll", "fuselage.rollRelativeToDeck"],
        },
        Panel {
            title: "Normal force on each foot",
            y_label: "N",
            series: &["footR.normalForce", "footL.normalForce"],
        },
        Panel {
            title: "Stress ratio of each leg (1 = yield)",
            y_label: "1",
            series: &["legR.stressRatio", "legL.stressRatio"],
        },
        Panel {
            title: "Slide of the gear and spread of the feet along the deck (largest so far)",
            y_label: "m",
            series: &["landing.maxSlide", "landing.maxSpread"],
        },
    ],
    summaries: &[
        Summary {
            label: "lowest fuselage clearance above the deck [m]",
            variables: &["fuselage.deckClearance"],
            from_time: 0.0,
            measure: Measure::Min,
        },
        Summary {
            label: "peak normal force on a foot [N]",
            variables: &["footR.normalForce", "footL.normalForce"],
            from_time: 0.0,
            measure: Measure::Max,
        },
        Summary {
            label: "maximum stress ratio [1]",
            variables: &["legR.stressRatio", "legL.stressRatio"],
            from_time: 0.0,
            measure: Measure::Max,
        },
    ],
    // The touchdown and its transients are over within a second.
    plot_until: Some(1.0),
};

/// Every FMU of the workspace, built in this order.
#[rustfmt::skip]
pub const FMUS: &[FmuSource] = &[
    FmuSource { id: "FlexGear", package: "flexgear-fmu", lib_name: "FlexGear", experiment: Some(&FLEXGEAR_EXPERIMENT) },
    FmuSource { id: "Baseline", package: "baseline-fmu", lib_name: "Baseline", experiment: Some(&BASELINE_EXPERIMENT) },
    FmuSource { id: "DeckMotion", package: "deck-motion", lib_name: "DeckMotion", experiment: Some(&DECK_MOTION_EXPERIMENT) },
    FmuSource { id: "FlexGearLanding", package: "flexgear-landing-fmu", lib_name: "FlexGearLanding", experiment: Some(&FLEXGEAR_LANDING_EXPERIMENT) },
];

/// The FMU with identifier `id`.
pub fn find(id: &str) -> Result<&'static FmuSource, String> {
    FMUS.iter().find(|f| f.id == id).ok_or_else(|| {
        let known: Vec<_> = FMUS.iter().map(|f| f.id).collect();
        format!("no FMU `{id}` in the registry; known: {}", known.join(", "))
    })
}
