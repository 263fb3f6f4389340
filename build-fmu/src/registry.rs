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
    /// What the default experiment is, for the plot's title.
    pub what: &'static str,
    /// Real variables recorded after `time`, in CSV column order.
    pub recorded: &'static [&'static str],
    /// The stacked panels of the plot, top to bottom.
    pub panels: &'static [Panel],
    /// The figures printed at the end of the run.
    pub summaries: &'static [Summary],
    /// Where the plot's time axis ends (`None`: at the end of the run).
    pub plot_until: Option<f64>,
}

/// One panel of the plot: a few recorded variables over time, drawn in one
/// unit.
pub struct Panel {
    pub title: &'static str,
    /// What the y axis shows, without the unit (`roll angle`).
    pub quantity: &'static str,
    /// The unit the series are drawn in: the FMU unit of every series, or a
    /// `DisplayUnit` of it in the FMU's `UnitDefinitions` (`deg` for `rad`,
    /// `mm` for `m`), which gives the conversion. `1` is a pure number.
    pub unit: &'static str,
    pub series: &'static [&'static str],
    /// Smallest span of the y axis, in `unit` (0: the data's): so a
    /// quantity that stays at rounding noise about a constant is drawn flat.
    pub min_span: f64,
}

/// A figure printed after the run: `measure` over `variables` for
/// `time >= from_time`.
pub struct Summary {
    pub label: &'static str,
    pub variables: &'static [&'static str],
    pub from_time: f64,
    pub measure: Measure,
}

impl Panel {
    /// The panel `title` of `series`: `quantity` in `unit`.
    const fn new(
        title: &'static str,
        quantity: &'static str,
        unit: &'static str,
        series: &'static [&'static str],
    ) -> Panel {
        Panel {
            title,
            quantity,
            unit,
            series,
            min_span: 0.0,
        }
    }

    /// The same with a y axis spanning at least `min_span`.
    const fn spanning_at_least(self, min_span: f64) -> Panel {
        Panel { min_span, ..self }
    }
}

impl Summary {
    /// `measure` over `variables` for the whole run.
    const fn new(
        label: &'static str,
        measure: Measure,
        variables: &'static [&'static str],
    ) -> Summary {
        Summary {
            label,
            variables,
            from_time: 0.0,
            measure,
        }
    }

    /// The same for `time >= from_time` only.
    const fn after(self, from_time: f64) -> Summary {
        Summary { from_time, ..self }
    }
}

/// How a [`Summary`] reduces its samples to one number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    Min,
    Max,
    MaxAbs,
}

use Measure::{Max, MaxAbs, Min};

/// FlexGear's smoke run (docs/FMU.md §4 names): roll against reference, tracking
/// error, tip deflections and stress ratios of both legs.
#[rustfmt::skip]
pub const FLEXGEAR_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    what: "roll tracking of a sinusoid, legs released deflected",
    recorded: &[
        "fuselage.roll", "fuselage.rollRate", "reference.roll", "control.error", "control.torque",
        "legR.tipDeflection", "legL.tipDeflection", "legR.stressRatio", "legL.stressRatio",
    ],
    panels: &[
        Panel::new("Roll of the fuselage and its reference (counter-clockwise positive)", "roll angle", "deg", &["fuselage.roll", "reference.roll"]),
        Panel::new("Tracking error: fuselage roll minus reference", "tracking error", "deg", &["control.error"]),
        Panel::new("Tip deflection along each leg's normal", "tip deflection", "mm", &["legR.tipDeflection", "legL.tipDeflection"]),
        Panel::new("Root stress over the allowable stress (1 = yield)", "stress ratio σ/σ_allow", "1", &["legR.stressRatio", "legL.stressRatio"]),
    ],
    summaries: &[
        Summary::new("maximum |tracking error| after the first second [rad]", MaxAbs, &["control.error"]).after(1.0),
        Summary::new("maximum stress ratio [1]", Max, &["legR.stressRatio", "legL.stressRatio"]),
    ],
    plot_until: None,
};

/// The Baseline smoke run: the exact decay of `x` from `x0`.
#[rustfmt::skip]
const BASELINE_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    what: "exact decay of x from x0 = 1 at rate k = 1",
    recorded: &["x", "der(x)"],
    panels: &[
        Panel::new("State x", "x", "1", &["x"]),
        Panel::new("Its derivative der(x) = -k x + u", "der(x)", "1/s", &["der(x)"]),
    ],
    summaries: &[Summary::new("maximum |der(x)| [1/s]", MaxAbs, &["der(x)"])],
    plot_until: None,
};

/// The DeckMotion smoke run: ten minutes of the default sea state 6 at the
/// helideck.
#[rustfmt::skip]
const DECK_MOTION_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    what: "ten minutes of the default sea state at the helideck",
    recorded: &["roll", "rollRate", "pitch", "heave", "heaveRate", "sway"],
    panels: &[
        Panel::new("Roll (> 0 starboard down) and pitch (> 0 bow up)", "angle", "deg", &["roll", "pitch"]),
        Panel::new("Landing-spot heave (> 0 down)", "heave", "m", &["heave"]),
        Panel::new("Landing-spot vertical velocity (> 0 down)", "heave rate", "m/s", &["heaveRate"]),
    ],
    summaries: &[
        Summary::new("maximum |roll| [rad]", MaxAbs, &["roll"]),
        Summary::new("maximum |heave| at the landing spot [m]", MaxAbs, &["heave"]),
    ],
    plot_until: None,
};

/// The FlexGearLanding smoke run: the default 0.5 m/s touchdown on a still
/// deck (heights, roll, foot forces, stress ratios, slide).
#[rustfmt::skip]
const FLEXGEAR_LANDING_EXPERIMENT: ExperimentPlan = ExperimentPlan {
    what: "touchdown on a still deck (first second)",
    recorded: &[
        "fuselage.y", "fuselage.deckClearance", "footR.position.y", "footL.position.y",
        "fuselage.roll", "fuselage.rollRelativeToDeck", "footR.normalForce", "footL.normalForce",
        "legR.stressRatio", "legL.stressRatio", "landing.maxSlide", "landing.maxSpread",
        "control.torque",
    ],
    panels: &[
        Panel::new("Heights: fuselage centre, its clearance above the deck, feet", "height", "mm", &["fuselage.y", "fuselage.deckClearance", "footR.position.y", "footL.position.y"]),
        // The default touchdown is symmetric: its roll is rounding noise.
        Panel::new("Roll: inertial and relative to the deck", "roll angle", "deg", &["fuselage.roll", "fuselage.rollRelativeToDeck"]).spanning_at_least(1.0),
        Panel::new("Normal force on each foot", "normal force", "N", &["footR.normalForce", "footL.normalForce"]),
        Panel::new("Root stress of each leg over the allowable stress (1 = yield)", "stress ratio σ/σ_allow", "1", &["legR.stressRatio", "legL.stressRatio"]),
        Panel::new("Slide of the gear and spread of the feet along the deck (largest so far)", "distance", "mm", &["landing.maxSlide", "landing.maxSpread"]),
    ],
    summaries: &[
        Summary::new("lowest fuselage clearance above the deck [m]", Min, &["fuselage.deckClearance"]),
        Summary::new("peak normal force on a foot [N]", Max, &["footR.normalForce", "footL.normalForce"]),
        Summary::new("maximum stress ratio [1]", Max, &["legR.stressRatio", "legL.stressRatio"]),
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
