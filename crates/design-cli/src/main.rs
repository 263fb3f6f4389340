//! `flexgear-design`: the design report of a compliant landing gear (paper
//! §4.1, §4.5-4.8) as a table, or as JSON with `--json`.
//!
//! ```text
//! flexgear-design --material ti13 --length 0.2 --thickness 0.002 --width 0.02 --weight 50
//! ```

use std::process::ExitCode;

use clap::{Parser, ValueEnum};
use flexgear::design::belt::{BeltDrive, PulleyStage};
use flexgear::design::flexure_hinge::HingeFormula;
use flexgear::design::materials::material;
use flexgear::design::report::{design_gear, GearDesignInput, GearDesignReport};
use flexgear::design::DesignError;

/// Design report of a compliant robotic landing gear: stress-limited tip
/// slope, maximum ground angle, allowable weight and 3SFH hinge sizes.
#[derive(Debug, Parser)]
#[command(
    version,
    about,
    allow_negative_numbers = true,
    args_override_self = true
)]
struct Args {
    /// Leg material: ti13, al7075, steel4140 or polypropylene.
    #[arg(long)]
    material: String,
    /// Flexible link length l \[m\].
    #[arg(long)]
    length: f64,
    /// Link thickness t \[m\].
    #[arg(long)]
    thickness: f64,
    /// Link width w \[m\].
    #[arg(long)]
    width: f64,
    /// Flexible links per leg.
    #[arg(long, default_value_t = 2)]
    links: u32,
    /// Rigid offset L0 from the fuselage centre to the link root \[m\] (default: l).
    #[arg(long)]
    rigid_offset: Option<f64>,
    /// Fuselage weight W \[N\].
    #[arg(long)]
    weight: f64,
    /// Safety factor on yield.
    #[arg(long, default_value_t = 1.0)]
    safety_factor: f64,
    /// Operating ground angle at which the loads are checked \[deg\].
    #[arg(long, default_value_t = 0.0)]
    ground_angle_deg: f64,
    /// Hinge stiffness formula for the 3SFH sizing.
    #[arg(long, value_enum, default_value_t = HingeChoice::PwExact)]
    hinge_formula: HingeChoice,
    /// Hinge ratio t/R (0.2 to 0.8).
    #[arg(long, default_value_t = 0.5)]
    hinge_t_over_r: f64,
    /// Notch stress-concentration factor K_t of the hinges (1 = nominal stress).
    #[arg(long, default_value_t = 1.0)]
    hinge_kt: f64,
    /// Belt stages from the centre gear to the tip, as driver:driven teeth, comma separated (e.g. 12:24,15:30).
    #[arg(long)]
    belt: Option<String>,
    /// Belt pitch \[m\].
    #[arg(long, default_value_t = 0.002)]
    belt_pitch: f64,
    /// Print JSON instead of the table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum HingeChoice {
    /// Paros & Weisbord 1965, exact.
    PwExact,
    /// Paros & Weisbord 1965, simplified (thin neck).
    PwSimplified,
    /// Wu & Zhou 2002.
    WuZhou,
}

impl From<HingeChoice> for HingeFormula {
    fn from(choice: HingeChoice) -> Self {
        match choice {
            HingeChoice::PwExact => HingeFormula::ParosWeisbordExact,
            HingeChoice::PwSimplified => HingeFormula::ParosWeisbordSimplified,
            HingeChoice::WuZhou => HingeFormula::WuZhou,
        }
    }
}

/// Parses `12:24,15:30` into belt stages.
fn parse_belt(text: &str) -> Result<Vec<PulleyStage>, String> {
    text.split(',')
        .map(|stage| {
            let (driver, driven) = stage.split_once(':').ok_or_else(|| {
                format!("--belt stage must be driver:driven teeth, got {stage:?}")
            })?;
            let teeth = |s: &str| {
                s.trim()
                    .parse::<u32>()
                    .map_err(|_| format!("--belt teeth must be whole numbers, got {s:?}"))
            };
            Ok(PulleyStage {
                driver_teeth: teeth(driver)?,
                driven_teeth: teeth(driven)?,
            })
        })
        .collect()
}

fn input_from(args: &Args) -> Result<GearDesignInput, String> {
    let material = *material(&args.material).map_err(|e| e.to_string())?;
    let belt = match &args.belt {
        Some(text) => {
            Some(BeltDrive::new(parse_belt(text)?, args.belt_pitch).map_err(|e| e.to_string())?)
        }
        None => None,
    };
    Ok(GearDesignInput {
        material,
        safety_factor: args.safety_factor,
        length: args.length,
        thickness: args.thickness,
        width: args.width,
        links: args.links,
        rigid_offset: args.rigid_offset.unwrap_or(args.length),
        weight: args.weight,
        ground_angle: args.ground_angle_deg.to_radians(),
        hinge_formula: args.hinge_formula.into(),
        hinge_thickness_ratio: args.hinge_t_over_r,
        hinge_stress_concentration: args.hinge_kt,
        belt,
    })
}

fn verdict(utilisation: f64) -> &'static str {
    if utilisation <= 1.0 {
        "ok"
    } else {
        "OVER"
    }
}

/// Prints `rows` of the report table: name, value, unit (or verdict).
fn print_rows(rows: &[(&str, String, &str)]) {
    for (name, value, unit) in rows {
        println!("  {name:<38} {value:>12} {unit}");
    }
}

fn print_table(input: &GearDesignInput, report: &GearDesignReport) {
    println!(
        "FlexGear design report: {} (S.F. {})",
        input.material.name, input.safety_factor
    );
    let tip_slope_unit = format!("rad ({:.1} deg)", report.max_tip_slope.to_degrees());
    #[rustfmt::skip] // a table: one row a line
    let geometry = [
        ("link l x t x w", format!("{} x {} x {}", input.length, input.thickness, input.width), "m"),
        ("links per leg, rigid offset L0", format!("{}, {}", input.links, input.rigid_offset), "-, m"),
        ("allowable stress", format!("{:.1}", report.allowable_stress / 1e6), "MPa"),
        ("max tip slope", format!("{:.4}", report.max_tip_slope), &tip_slope_unit),
        ("max link moment M_max", format!("{:.3}", report.max_link_moment), "N m"),
        ("max ground angle", format!("{:.2}", report.max_ground_angle.to_degrees()), "deg"),
        ("leg spread at max ground angle", format!("{:.4}", report.spread_at_max_ground_angle), "m"),
    ];
    print_rows(&geometry);
    println!(
        "At ground angle {:.2} deg (tip slope {:.4} rad), weight {} N:",
        report.ground_angle.to_degrees(),
        report.tip_slope,
        input.weight
    );
    #[rustfmt::skip]
    let loads = [
        ("load on the more loaded foot", format!("{:.3}", report.foot_load), "N"),
        ("net root moment per link", format!("{:.3}", report.net_link_moment), "N m"),
        ("link utilisation M_net/M_max", format!("{:.3}", report.link_utilisation), verdict(report.link_utilisation)),
        ("belt tip moment per link", format!("{:.3}", report.belt_tip_moment), "N m"),
        ("allowable weight", format!("{:.2}", report.allowable_weight), "N"),
    ];
    print_rows(&loads);
    if let Some(belt) = &report.belt {
        let tensions: Vec<String> = belt
            .stage_tensions
            .iter()
            .map(|t| format!("{t:.1}"))
            .collect();
        #[rustfmt::skip]
        let belt_rows = [
            ("belt amplification", format!("{:.3}", belt.amplification), "-"),
            ("centre gear moment", format!("{:.3}", belt.centre_gear_moment), "N m"),
            ("belt tension per stage", tensions.join(", "), "N"),
        ];
        print_rows(&belt_rows);
    }
    println!(
        "3SFH hinges ({}, t/R {}, K_t {}), sized for M_max:",
        report.hinge_model, input.hinge_thickness_ratio, input.hinge_stress_concentration
    );
    println!(
        "  {:<6} {:>10} {:>10} {:>10} {:>12} {:>10} {:>10} {:>8}",
        "hinge", "t [mm]", "R [mm]", "w [mm]", "k [N m/rad]", "rot [deg]", "sig [MPa]", "check"
    );
    for (i, h) in report.hinges.iter().enumerate() {
        println!(
            "  {:<6} {:>10.4} {:>10.4} {:>10.3} {:>12.4} {:>10.2} {:>10.1} {:>8}",
            i + 1,
            h.hinge.thickness * 1e3,
            h.hinge.radius * 1e3,
            h.hinge.width * 1e3,
            h.stiffness,
            h.rotation.to_degrees(),
            h.stress / 1e6,
            verdict(h.utilisation)
        );
    }
}

fn run(args: &Args) -> Result<(), String> {
    let input = input_from(args)?;
    let report = design_gear(&input).map_err(|e: DesignError| e.to_string())?;
    if args.json {
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| format!("JSON output failed: {e}"))?;
        println!("{text}");
    } else {
        print_table(&input, &report);
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("flexgear-design: error: {message}");
            ExitCode::from(2)
        }
    }
}
