//! When does `model.nonlinear` matter? The 20-s default scenario run with
//! the full FFRF model (`model.nonlinear = true`) and the paper's linear
//! model (`false`), over a sweep of the two amplitudes that drive it:
//!
//! * the reference roll amplitude `reference.amplitude` (initial leg
//!   deflection at its default, 5 mm at the tips);
//! * the initial leg deflection (the default shape `init.legR/legL.q`
//!   scaled; reference amplitude at its default, 10°).
//!
//! For each run it takes the largest roll difference
//! `max_t |θ_nonlinear(t) − θ_linear(t)|` (sampled every 5 ms) and the
//! largest tip-deflection difference, prints them as CSV and draws
//! `docs/nonlinear_effect.png` (log-log). Run
//!
//! ```text
//! cargo run --release --example nonlinear_effect [output.png]
//! ```
//!
//! Text is drawn with DejaVu Sans, as in `examples/design_plots.rs`
//! (`/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf` or `FLEXGEAR_FONT`).

use std::error::Error;

use flexgear::model::Params;
use flexgear::simulation::Simulation;
use plot_style::register_sans_serif;
use plotters::prelude::*;

const STOP_TIME: f64 = 20.0;
const SAMPLE: f64 = 0.005;
const DEFAULT_OUTPUT: &str = "docs/nonlinear_effect.png";
/// The Ritz range of FlexGear.fmu's warning (`validity.rs`): tip deflection
/// over leg length.
const RITZ_RANGE: f64 = 0.1;

/// The largest roll and tip-deflection differences of one parameter set
/// run in both variants \[rad, m\], and the largest roll \[rad\].
struct Difference {
    roll: f64,
    tip: f64,
    largest_roll: f64,
}

impl Difference {
    /// The CSV row on stdout: sweep, amplitude, unit, then the differences.
    fn print(&self, sweep: &str, amplitude: &str, unit: &str) {
        println!(
            "{sweep},{amplitude},{unit},{:.4e},{:.4e},{:.4e}",
            self.roll,
            self.roll / self.largest_roll,
            self.tip
        );
    }
}

fn difference(params: Params) -> Result<Difference, Box<dyn Error>> {
    let mut full = Simulation::new(
        Params {
            nonlinear: true,
            ..params
        },
        0.0,
    )?;
    let mut linear = Simulation::new(
        Params {
            nonlinear: false,
            ..params
        },
        0.0,
    )?;
    let steps = (STOP_TIME / SAMPLE).round() as u32;
    let mut d = Difference {
        roll: 0.0,
        tip: 0.0,
        largest_roll: 0.0,
    };
    for k in 1..=steps {
        let t = f64::from(k) * SAMPLE;
        full.advance_to(t)?;
        linear.advance_to(t)?;
        let (a, b) = (full.outputs()?, linear.outputs()?);
        d.roll = d.roll.max((a.roll - b.roll).abs());
        d.largest_roll = d.largest_roll.max(a.roll.abs());
        for leg in 0..2 {
            d.tip = d
                .tip
                .max((a.legs[leg].tip_deflection - b.legs[leg].tip_deflection).abs());
        }
    }
    Ok(d)
}

/// `n + 1` points from `from` to `to`, evenly spaced in the logarithm.
fn log_sweep(from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| from * (to / from).powf(i as f64 / n as f64))
        .collect()
}

/// One panel: the roll difference (and the tip difference) against `x`.
#[allow(clippy::too_many_arguments)]
fn panel(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    points: &[(f64, Difference)],
    default_x: f64,
    marker: Option<(f64, &str)>,
) -> Result<(), Box<dyn Error>> {
    let (x0, x1) = (points[0].0, points[points.len() - 1].0);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(75)
        .build_cartesian_2d((x0..x1).log_scale(), (1e-11..1e-3).log_scale())?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("largest difference, nonlinear − linear")
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()?;
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    let roll: Vec<(f64, f64)> = points.iter().map(|(x, d)| (*x, d.roll)).collect();
    let relative: Vec<(f64, f64)> = points
        .iter()
        .map(|(x, d)| (*x, d.roll / d.largest_roll))
        .collect();
    let tip: Vec<(f64, f64)> = points.iter().map(|(x, d)| (*x, d.tip)).collect();
    for (series, label, color) in [
        (roll, "roll |Δθ| [rad]", blue),
        (relative, "roll |Δθ| / max|θ| [-]", BLACK),
        (tip, "tip deflection |Δδ| [m]", red),
    ] {
        let style = color.stroke_width(2);
        chart
            .draw_series(LineSeries::new(series.clone(), style))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        chart.draw_series(
            series
                .into_iter()
                .map(|p| Circle::new(p, 3, color.filled())),
        )?;
    }
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(default_x, 1e-11), (default_x, 1e-3)],
        BLACK.mix(0.5).stroke_width(1),
    )))?;
    chart.draw_series(std::iter::once(Text::new(
        "default",
        (default_x * 1.08, 2e-11),
        ("sans-serif", 15),
    )))?;
    if let Some((x, text)) = marker {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x, 1e-11), (x, 1e-3)],
            red.mix(0.6).stroke_width(2),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            text.to_owned(),
            (x * 0.45, 5e-11),
            ("sans-serif", 15).into_font().color(&red),
        )))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn Error>> {
    let output = std::env::args()
        .nth(1)
        .unwrap_or_else(|| DEFAULT_OUTPUT.to_owned());
    let defaults = Params::default();
    let length = defaults.leg.length;
    let default_tip = defaults.init.leg_r[0] + defaults.init.leg_r[1];

    println!("sweep,amplitude,unit,roll_difference_rad,relative_roll_difference,tip_difference_m");
    let mut amplitude_points = Vec::new();
    for degrees in log_sweep(0.5, 60.0, 14) {
        let mut p = defaults;
        p.reference.amplitude = degrees.to_radians();
        let d = difference(p)?;
        d.print("reference.amplitude", &format!("{degrees:.4}"), "deg");
        amplitude_points.push((degrees, d));
    }
    let mut deflection_points = Vec::new();
    // Up to the Ritz range's edge 0.1 (a grid point), and once beyond it.
    let ratios = log_sweep(1e-4, RITZ_RANGE, 12).into_iter().chain([0.2]);
    for ratio in ratios {
        let scale = ratio * length / default_tip;
        let mut p = defaults;
        p.init.leg_r = defaults.init.leg_r.map(|q| q * scale);
        p.init.leg_l = defaults.init.leg_l.map(|q| q * scale);
        let d = difference(p)?;
        d.print("initial tip deflection", &format!("{ratio:.4e}"), "l");
        deflection_points.push((ratio, d));
    }
    difference(defaults)?.print("default", "", "");

    register_sans_serif()?;
    let root = BitMapBackend::new(&output, (1500, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(750);
    panel(
        &left,
        "model.nonlinear: effect of the roll amplitude",
        "reference.amplitude [deg] (initial tip deflection 5 mm)",
        &amplitude_points,
        defaults.reference.amplitude.to_degrees(),
        None,
    )?;
    panel(
        &right,
        "model.nonlinear: effect of the leg deflection",
        "initial tip deflection / leg.length (reference.amplitude 10°)",
        &deflection_points,
        default_tip / length,
        Some((RITZ_RANGE, "Ritz range 0.1")),
    )?;
    root.present()?;
    eprintln!("wrote {output}");
    Ok(())
}
