//! `flexgear-design`: the design calculator of a compliant robotic landing
//! gear (paper "MDO of Robotic Landing Gear Systems", Drones 2025, 9(6), 434,
//! §4.1 and §4.5-4.8; `docs/DESIGN.md`) as a table, or as JSON with `--json`.
//!
//! ```text
//! flexgear-design --material ti13 --length 0.2 --thickness 0.002 --width 0.02 --weight 50
//! ```
//!
//! Every option is checked here, before any calculation, against a rule
//! stated in the unit the user typed (metres, newtons, degrees); the library
//! checks its own inputs again in SI units.

use std::f64::consts::TAU;
use std::process::ExitCode;

use clap::{Parser, ValueEnum};
use flexgear::design::belt::{BeltDrive, PulleyStage};
use flexgear::design::flexure_hinge::HingeFormula;
use flexgear::design::materials::material;
use flexgear::design::report::{
    design_gear, gear_limits, GearDesignInput, GearDesignReport, GearLimits,
};
use flexgear::design::sfh_leg::{DESIGN_THICKNESS_RATIO_RANGE, MIN_STRESS_CONCENTRATION};
use flexgear::design::DesignError;

/// First line of `--help`: what the calculator is.
const ABOUT: &str = "Design calculator of a compliant robotic landing gear (Drones 2025, 9(6), 434, §4.1, §4.5-4.8): from a leg material and the size of its flexible links, the stress-limited tip slope, the maximum ground angle, the loads and allowable weight at a ground angle, the belt moments and the sizes of the three flexure hinges of an equivalent 3SFH leg.";

/// The rest of `--help`: what each block of the report comes from.
const LONG_ABOUT: &str = "\
Design calculator of a compliant robotic landing gear, after \"MDO of Robotic Landing Gear Systems\" (Drones 2025, 9(6), 434; the formulas and their checks are in docs/DESIGN.md). It computes, for one gear of two legs with n flexible links each:

  * the allowable stress, the stress-limited tip slope and the limit moment of a link under a pure end moment (paper §4.5, Eq. 23);
  * the maximum ground angle and the leg spread there (PRB 1R model with Howell's end-moment constants, paper §4.5-4.6, Eq. 25-28);
  * at an operating ground angle: the foot load, the net root moment of a link, its use of the limit moment and the allowable fuselage weight (paper §4.1, §4.6, re-derived in docs/DESIGN.md §5);
  * with --belt: the timing-belt moment amplification, the centre-gear moment and the belt tensions (paper §4.1, §4.6);
  * the three circular flexure hinges of a 3SFH leg as stiff as the link, sized with Su's PRB 3R constants and checked for stress at the link's limit moment (paper §4.7-4.8, Eq. 30-37; Paros & Weisbord 1965, Wu & Zhou 2002).

Inputs are in SI units (m, N) and degrees, as each option says; the table prints lengths in mm, angles in deg and stresses in MPa; --json prints the library's report in SI units with angles in rad. A value outside an option's rule is refused with the rule, on stderr, with exit code 2.";

/// After `--help`: how to call it.
const EXAMPLES: &str = "\
Examples:
  # Ti-13 link 200 x 2 x 20 mm (l/t = 100), two links per leg, 50 N fuselage, level ground
  flexgear-design --material ti13 --length 0.2 --thickness 0.002 --width 0.02 --weight 50

  # the same gear standing on a 15 deg slope, with a two-stage belt, as JSON
  flexgear-design --material ti13 --length 0.2 --thickness 0.002 --width 0.02 --weight 50 \\
      --ground-angle-deg 15 --belt 12:24,15:30 --json";

/// Smallest slenderness `l/t` accepted. The report is Euler-Bernoulli beam
/// theory (Eq. 23, the PRB 1R and 3R fits of Howell and Su are fitted to the
/// Euler-Bernoulli elastica), which neglects shear and the zone near the
/// clamped root where plane sections do not stay plane. Shear adds
/// `(E/(κ G)) (t/l)²/4 ≈ 0.78 (t/l)²` of the bending deflection of a
/// rectangular cantilever (Timoshenko & Gere, *Mechanics of Materials*, §9.11;
/// `κ = 5/6`, `ν = 0.3`): 0.8 % at `l/t = 10`, 9 % at 3, 78 % at 1. Below 10
/// the link is a short block, not a beam, and the numbers would be beam
/// theory's, not the part's.
const MIN_SLENDERNESS: f64 = 10.0;

/// Below this slenderness a warning is printed: the Saint-Venant zone at the
/// clamped root, about one thickness long, is more than 5 % of the link, so
/// root stresses are less certain than the formulas suggest.
const MARGINAL_SLENDERNESS: f64 = 20.0;

/// Largest stress-limited tip slope accepted \[rad\]: a full turn. A link
/// that can bend past it before yielding would curl through itself; every
/// model here (Eq. 23-28, the 3R chain) treats the link as a free planar
/// curve without self-contact, so a design that relies on more is outside
/// them. For Ti-13 at S.F. 1 this is `l/t ≤ π E/σ_y ≈ 306`.
const MAX_TIP_SLOPE: f64 = TAU;

/// Smallest safety factor on yield: below 1 the allowable stress would
/// exceed the yield strength, and the link would be designed to yield.
const MIN_SAFETY_FACTOR: f64 = 1.0;

/// Largest magnitude printed in plain decimals; larger values print as
/// `1.234e6` so a table cell never becomes a row of digits.
const LARGEST_PLAIN_VALUE: f64 = 1e6;

/// Report of a compliant robotic landing gear's design.
#[derive(Debug, Parser)]
#[command(
    name = "flexgear-design",
    version,
    about = ABOUT,
    long_about = LONG_ABOUT,
    after_help = EXAMPLES,
    allow_negative_numbers = true,
    args_override_self = true
)]
struct Args {
    /// Leg material: ti13, al7075, steel4140 or polypropylene.
    #[arg(long)]
    material: String,
    /// Flexible link length l, in m (> 0; l/t >= 10).
    #[arg(long)]
    length: f64,
    /// Link thickness t in the bending plane, in m (> 0).
    #[arg(long)]
    thickness: f64,
    /// Link width w, in m (> 0, at most the length l).
    #[arg(long)]
    width: f64,
    /// Flexible links per leg (>= 1).
    #[arg(long, default_value_t = 2)]
    links: u32,
    /// Rigid offset L0 from the fuselage centre to the link root, in m (> 0; default: the length l).
    #[arg(long)]
    rigid_offset: Option<f64>,
    /// Fuselage weight W, in N (> 0).
    #[arg(long)]
    weight: f64,
    /// Safety factor S.F. on yield (>= 1).
    #[arg(long, default_value_t = 1.0)]
    safety_factor: f64,
    /// Operating ground angle at which the loads are checked, in deg (from 0 to the design's maximum).
    #[arg(long, default_value_t = 0.0)]
    ground_angle_deg: f64,
    /// Hinge stiffness formula for the 3SFH sizing.
    #[arg(long, value_enum, default_value_t = HingeChoice::PwExact)]
    hinge_formula: HingeChoice,
    /// Hinge ratio t/R of neck thickness to notch radius (0.2 to 0.8).
    #[arg(long, default_value_t = 0.5)]
    hinge_t_over_r: f64,
    /// Notch stress-concentration factor K_t of the hinges (>= 1; 1 = nominal stress).
    #[arg(long, default_value_t = 1.0)]
    hinge_kt: f64,
    /// Belt stages from the centre gear to the tip, as driver:driven teeth, comma separated (e.g. 12:24,15:30).
    #[arg(long)]
    belt: Option<String>,
    /// Belt pitch, in m (> 0).
    #[arg(long, default_value_t = 0.002)]
    belt_pitch: f64,
    /// Print the report as JSON (SI units, angles in rad) instead of the table.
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

/// The refusal of option `--option`: the rule it breaks and the value given,
/// in the option's unit.
fn refusal(option: &str, rule: &str, value: f64, unit: &str) -> String {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    format!("--{option} must be {rule}, got {value}{unit}")
}

/// `value` must be finite and > 0.
fn require_positive(option: &str, value: f64, unit: &str) -> Result<(), String> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(refusal(
            option,
            &format!("a number > 0{}", spaced(unit)),
            value,
            unit,
        ))
    }
}

/// `value` must be finite and >= `min`.
fn require_at_least(
    option: &str,
    value: f64,
    min: f64,
    unit: &str,
    why: &str,
) -> Result<(), String> {
    if value.is_finite() && value >= min {
        Ok(())
    } else {
        Err(refusal(
            option,
            &format!(">= {min}{} ({why})", spaced(unit)),
            value,
            unit,
        ))
    }
}

/// ` unit`, or nothing for a pure number.
fn spaced(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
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
                    .ok()
                    .filter(|&n| n >= 1)
                    .ok_or_else(|| format!("--belt teeth must be whole numbers >= 1, got {s:?}"))
            };
            Ok(PulleyStage {
                driver_teeth: teeth(driver)?,
                driven_teeth: teeth(driven)?,
            })
        })
        .collect()
}

/// Checks every option's own rule (before anything is computed) and returns
/// the warnings of values that pass but deserve a word.
fn check_options(args: &Args) -> Result<Vec<String>, String> {
    require_positive("length", args.length, "m")?;
    require_positive("thickness", args.thickness, "m")?;
    require_positive("width", args.width, "m")?;
    if let Some(offset) = args.rigid_offset {
        require_positive("rigid-offset", offset, "m")?;
    }
    require_positive("weight", args.weight, "N")?;
    if args.links < 1 {
        return Err(refusal("links", ">= 1", f64::from(args.links), ""));
    }
    require_at_least(
        "safety-factor",
        args.safety_factor,
        MIN_SAFETY_FACTOR,
        "",
        "below 1 the allowable stress would exceed yield",
    )?;
    let (lo, hi) = DESIGN_THICKNESS_RATIO_RANGE;
    if !(lo..=hi).contains(&args.hinge_t_over_r) {
        return Err(refusal(
            "hinge-t-over-r",
            &format!("in [{lo}, {hi}] (the paper's design range of circular hinges, §4.7)"),
            args.hinge_t_over_r,
            "",
        ));
    }
    require_at_least(
        "hinge-kt",
        args.hinge_kt,
        MIN_STRESS_CONCENTRATION,
        "",
        "a notch never lowers the peak stress below the nominal",
    )?;
    if args.belt.is_some() {
        require_positive("belt-pitch", args.belt_pitch, "m")?;
    }
    if !args.ground_angle_deg.is_finite() || args.ground_angle_deg < 0.0 {
        return Err(refusal(
            "ground-angle-deg",
            ">= 0 deg (the gear is mirror-symmetric: for a slope falling the other way give its size)",
            args.ground_angle_deg,
            "deg",
        ));
    }
    let slenderness = args.length / args.thickness;
    if slenderness < MIN_SLENDERNESS {
        return Err(format!(
            "--length / --thickness must be >= {MIN_SLENDERNESS} (a slender beam: Euler-Bernoulli theory, on which every formula here rests, neglects shear and root effects that dominate stubbier links), got l/t = {} / {} = {}",
            args.length,
            args.thickness,
            self::slenderness(slenderness)
        ));
    }
    if args.width > args.length {
        return Err(format!(
            "--width must be <= --length {} m (a link wider than it is long bends as a plate, not as the beam the formulas model), got {} m",
            args.length, args.width
        ));
    }
    let mut warnings = Vec::new();
    if slenderness < MARGINAL_SLENDERNESS {
        warnings.push(format!(
            "l/t = {} is below {MARGINAL_SLENDERNESS}: the clamped root's end zone (about one thickness) is over 5 % of the link, so the root stresses are approximate",
            self::slenderness(slenderness)
        ));
    }
    Ok(warnings)
}

/// The library input of the checked options.
fn input_from(args: &Args) -> Result<GearDesignInput, String> {
    let material = *material(&args.material).map_err(|e| match e {
        DesignError::UnknownMaterial { value, known } => {
            format!("--material must be one of {known}, got {value:?}")
        }
        other => other.to_string(),
    })?;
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

/// Checks what depends on the material as well as the options: the tip
/// slope the link reaches and the operating ground angle against the
/// maximum, in degrees as typed.
fn check_limits(args: &Args, input: &GearDesignInput, limits: &GearLimits) -> Result<(), String> {
    if limits.max_tip_slope > MAX_TIP_SLOPE {
        let turn_limit = MAX_TIP_SLOPE / limits.max_tip_slope * args.length / args.thickness;
        return Err(format!(
            "--length / --thickness must let the link yield before it bends a full turn (the models treat it as a free curve that does not touch itself): {} at S.F. {} reaches a tip slope of {} deg at l/t = {}, so l/t must be <= {}",
            input.material.key,
            input.safety_factor,
            fixed(limits.max_tip_slope.to_degrees(), 1),
            slenderness(args.length / args.thickness),
            fixed(turn_limit, 1)
        ));
    }
    let max_deg = limits.max_ground_angle().to_degrees();
    if args.ground_angle_deg > max_deg {
        return Err(format!(
            "--ground-angle-deg must not exceed this design's maximum ground angle {} deg, got {} deg",
            fixed(max_deg, 2),
            args.ground_angle_deg
        ));
    }
    Ok(())
}

/// `x` with `decimals` decimals; magnitudes from [`LARGEST_PLAIN_VALUE`] on
/// in scientific notation; never `-0` (a value that rounds to zero prints
/// unsigned).
fn fixed(x: f64, decimals: usize) -> String {
    let text = if x.abs() >= LARGEST_PLAIN_VALUE {
        format!("{x:.3e}")
    } else {
        format!("{x:.decimals$}")
    };
    match text.strip_prefix('-') {
        Some(digits) if digits.chars().all(|c| c == '0' || c == '.') => digits.to_owned(),
        _ => text,
    }
}

/// A slenderness `l/t` in a message: three decimals below 10, one above.
fn slenderness(ratio: f64) -> String {
    fixed(ratio, if ratio < 10.0 { 3 } else { 1 })
}

/// Pass or fail of a use `demand/limit`.
fn verdict(utilisation: f64) -> &'static str {
    if utilisation <= 1.0 {
        "ok"
    } else {
        "OVER"
    }
}

/// One report line: label, value, unit (or a note).
struct Row {
    label: &'static str,
    value: String,
    unit: String,
}

fn row(label: &'static str, value: String, unit: impl Into<String>) -> Row {
    Row {
        label,
        value,
        unit: unit.into(),
    }
}

/// Prints `rows`: label, value right-aligned, unit.
fn print_rows(rows: &[Row]) {
    for Row { label, value, unit } in rows {
        println!("  {label:<44} {value:>12} {unit}");
    }
}

/// Millimetres of a length in metres.
fn mm(metres: f64) -> String {
    fixed(metres * 1e3, 3)
}

fn print_table(input: &GearDesignInput, report: &GearDesignReport) {
    println!(
        "FlexGear design report: {} ({}), safety factor {}",
        input.material.name, input.material.key, input.safety_factor
    );
    println!("Gear geometry and limits (paper §4.5-4.6, Eq. 23-28):");
    print_rows(&[
        row("flexible link length l", mm(input.length), "mm"),
        row("link thickness t", mm(input.thickness), "mm"),
        row("link width w", mm(input.width), "mm"),
        row(
            "slenderness l/t",
            slenderness(input.length / input.thickness),
            "(ratio)",
        ),
        row(
            "flexible links per leg n",
            input.links.to_string(),
            "(count)",
        ),
        row(
            "rigid offset L0 (centre to link root)",
            mm(input.rigid_offset),
            "mm",
        ),
        row(
            "allowable stress sigma_y/S.F.",
            fixed(report.allowable_stress / 1e6, 1),
            "MPa",
        ),
        row(
            "max tip slope theta0,max",
            fixed(report.max_tip_slope.to_degrees(), 2),
            format!("deg ({} rad)", fixed(report.max_tip_slope, 4)),
        ),
        row(
            "limit moment per link M_max",
            fixed(report.max_link_moment, 3),
            "N m",
        ),
        row(
            "max ground angle",
            fixed(report.max_ground_angle.to_degrees(), 2),
            "deg",
        ),
        row(
            "leg spread at the max ground angle",
            mm(report.spread_at_max_ground_angle),
            "mm",
        ),
    ]);
    println!(
        "Loads at ground angle {} deg, fuselage weight {} N (paper §4.1, §4.6):",
        fixed(report.ground_angle.to_degrees(), 2),
        fixed(input.weight, 2)
    );
    let mut loads = vec![
        row(
            "tip slope at this ground angle",
            fixed(report.tip_slope.to_degrees(), 2),
            "deg",
        ),
        row(
            "load on the more loaded foot",
            fixed(report.foot_load, 3),
            "N",
        ),
        row(
            "net root moment per link M_net",
            fixed(report.net_link_moment, 3),
            "N m",
        ),
        row(
            "link use M_net/M_max",
            fixed(report.link_utilisation, 3),
            format!("(ratio) {}", verdict(report.link_utilisation)),
        ),
        row(
            "belt tip moment per link M0 (note 1)",
            fixed(report.belt_tip_moment, 3),
            "N m",
        ),
        row(
            "allowable fuselage weight here",
            fixed(report.allowable_weight, 2),
            "N",
        ),
    ];
    if let Some(belt) = &report.belt {
        let tensions: Vec<String> = belt.stage_tensions.iter().map(|t| fixed(*t, 1)).collect();
        loads.extend([
            row(
                "belt moment amplification",
                fixed(belt.amplification, 3),
                "(ratio)",
            ),
            row(
                "centre gear moment",
                fixed(belt.centre_gear_moment, 3),
                "N m",
            ),
            row(
                "belt tension per stage, centre first",
                tensions.join(", "),
                "N",
            ),
        ]);
    }
    print_rows(&loads);
    println!(
        "3SFH hinges ({}, t/R {}, K_t {}), sized as stiff as the link, checked at M_max (paper §4.7-4.8):",
        report.hinge_model, input.hinge_thickness_ratio, input.hinge_stress_concentration
    );
    println!(
        "  {:<6} {:>10} {:>10} {:>10} {:>13} {:>10} {:>12} {:>10} {:>6}",
        "hinge",
        "t [mm]",
        "R [mm]",
        "w [mm]",
        "k [N m/rad]",
        "rot [deg]",
        "stress [MPa]",
        "use",
        "check"
    );
    for (i, h) in report.hinges.iter().enumerate() {
        println!(
            "  {:<6} {:>10} {:>10} {:>10} {:>13} {:>10} {:>12} {:>10} {:>6}",
            i + 1,
            fixed(h.hinge.thickness * 1e3, 4),
            fixed(h.hinge.radius * 1e3, 4),
            fixed(h.hinge.width * 1e3, 3),
            fixed(h.stiffness, 4),
            fixed(h.rotation.to_degrees(), 2),
            fixed(h.stress / 1e6, 1),
            fixed(h.utilisation, 2),
            verdict(h.utilisation)
        );
    }
    println!("Notes:");
    println!("  1. M0 > 0 bends the link further in the sense of its tip slope; M0 < 0 means the belt holds the tip back against the foot load (at 0 deg a guided cantilever needs M0 = -P l/2, P the load per link).");
    println!("  2. use = demand / limit (stress over allowable, M_net over M_max): ok up to 1.");
    if report.hinges.iter().any(|h| h.utilisation > 1.0) {
        println!("  3. Hinges as stiff as the link are much thinner than it, so at the link's limit moment they are overstressed (docs/DESIGN.md §8): widen them or design them for a lower moment.");
    }
}

fn run(args: &Args) -> Result<(), String> {
    let warnings = check_options(args)?;
    let input = input_from(args)?;
    let limits = gear_limits(&input).map_err(|e| e.to_string())?;
    check_limits(args, &input, &limits)?;
    let report = design_gear(&input).map_err(|e| e.to_string())?;
    for warning in &warnings {
        eprintln!("flexgear-design: warning: {warning}");
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_never_print_negative_zero_or_runs_of_digits() {
        assert_eq!(fixed(-0.0, 3), "0.000");
        assert_eq!(fixed(-1e-9, 2), "0.00");
        assert_eq!(fixed(-1.25, 3), "-1.250");
        assert_eq!(fixed(7.8e11, 3), "7.800e11");
        assert_eq!(fixed(2.05263, 4), "2.0526");
    }
}
