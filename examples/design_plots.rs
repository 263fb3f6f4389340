//! Design plots of the paper's §4.5-4.8 as PNG files:
//!
//! * `tip_slope_vs_slenderness.png` — achievable tip slope against l/t per
//!   material (paper Fig. 22a);
//! * `prb1r_path_vs_arc.png` — the PRB 1R tip path against the exact arc
//!   (paper Fig. 19);
//! * `prb_models_tip_force.png` — PRB 1R against PRB 3R against the elastica
//!   under a vertical tip force (paper Fig. 22b);
//! * `ground_angle_vs_slenderness.png` — maximum ground angle against l/t.
//!
//! Run `cargo run --example design_plots [output dir]` (default
//! `target/plots`). Text is drawn with the DejaVu Sans font of Debian's
//! `fonts-dejavu-core` package, read at run time from
//! `/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf` or from the path in
//! `FLEXGEAR_FONT`.

use std::error::Error;
use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

use flexgear::design::elastica::solve_elastica;
use flexgear::design::materials::MATERIALS;
use flexgear::design::prb1r::{END_MOMENT, END_MOMENT_TIP_SLOPE_LIMIT, VERTICAL_FORCE};
use flexgear::design::prb3r::SU_2009;
use flexgear::design::tip::{TipLoad, TipPose};
use flexgear::design::{max_ground_angle, max_tip_slope};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
// Tick labels and font shared with build-fmu's plots: the decimals of the step, never `-0`.
use plot_style::labels::{tick_label, MAX_TICKS};
use plot_style::register_sans_serif;

type PlotResult = Result<(), Box<dyn Error>>;
type Plot = fn(&Path) -> PlotResult;

/// One model's tip poses over a load sweep, with its line style.
struct Curve {
    name: &'static str,
    tips: Vec<TipPose>,
    color: RGBColor,
    width: u32,
    /// Markers for curves drawn over another (the PRB models over the
    /// elastica they approximate), so both stay visible.
    marker: Option<Marker>,
}

#[derive(Clone, Copy)]
enum Marker {
    Triangle,
    Circle,
}

impl Marker {
    /// Which of `count` samples carry this marker: [`MARKERS`] of them,
    /// evenly spaced, each marker kind shifted by half a spacing so two
    /// marked curves do not put their markers on the same load.
    fn indices(self, count: usize) -> impl Iterator<Item = usize> {
        let spacing = count as f64 / MARKERS as f64;
        let shift = match self {
            Marker::Triangle => 0.25,
            Marker::Circle => 0.75,
        };
        (0..MARKERS).map(move |k| ((k as f64 + shift) * spacing) as usize)
    }
}
type Chart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

const SIZE: (u32, u32) = (900, 600);
const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];
/// Link length of the slenderness sweeps [m]; the results depend on l/t only.
const LENGTH: f64 = 0.2;
/// Space right of the plotting area: the last x tick label is centred on the
/// axis end, and half of a five-character label at 16 px is about 20 px.
const RIGHT_MARGIN: u32 = 35;
/// Markers per marked curve: enough to tell overlapping curves apart, few
/// enough not to hide the curve under them.
const MARKERS: usize = 12;

fn sweep(from: f64, to: f64, samples: usize) -> impl Iterator<Item = f64> + Clone {
    (0..=samples).map(move |i| from + (to - from) * i as f64 / samples as f64)
}

fn chart<'a, 'b>(
    root: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    title: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    labels: (&str, &str),
) -> Result<Chart<'a, 'b>, Box<dyn Error>> {
    root.fill(&WHITE)?;
    let (x_span, y_span) = (x.end - x.start, y.end - y.start);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .margin_right(RIGHT_MARGIN)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_labels(MAX_TICKS)
        .y_labels(MAX_TICKS)
        .x_label_formatter(&|v| tick_label(*v, x_span))
        .y_label_formatter(&|v| tick_label(*v, y_span))
        .x_desc(labels.0)
        .y_desc(labels.1)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .bold_line_style(BLACK.mix(0.2))
        .light_line_style(BLACK.mix(0.06))
        .draw()?;
    Ok(chart)
}

fn finish_legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    position: SeriesLabelPosition,
) -> PlotResult {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()?;
    Ok(())
}

/// Draws a labelled line.
fn draw_line<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    points: impl IntoIterator<Item = (f64, f64)>,
    label: &str,
    style: ShapeStyle,
) -> PlotResult {
    chart
        .draw_series(LineSeries::new(points, style))?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    Ok(())
}

/// The legend entry of a line with its `marker`: a line sample (short for
/// a dashed line, like one dash), with the marker on it.
fn with_marker_legend<'a, 'b: 'a>(
    series: &mut plotters::chart::SeriesAnno<'a, BitMapBackend<'b>>,
    marker: Option<Marker>,
    style: ShapeStyle,
    dashed: bool,
) {
    let length = if dashed { 8 } else { 20 };
    match marker {
        None => series.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + length, y)], style)),
        Some(Marker::Triangle) => series.legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (length, 0)], style)
                + TriangleMarker::new((14, 0), 6, style.color.filled())
        }),
        Some(Marker::Circle) => series.legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (length, 0)], style)
                + Circle::new((14, 0), 5, style.color.stroke_width(2))
        }),
    };
}

/// Marks the paper's published values.
fn draw_paper_points<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    points: [(f64, f64); 2],
    label: &str,
) -> PlotResult {
    chart
        .draw_series(points.map(|p| Circle::new(p, 6, BLACK.filled())))?
        .label(label)
        .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.filled()));
    Ok(())
}

/// Top of the tip-slope plot [deg]: a full turn.
const MAX_SLOPE_SHOWN: f64 = 360.0;

/// Paper Fig. 22a: θ₀,max = 2 (l/t) σ_y/E, S.F. = 1, with the paper's points
/// at l/t = 100, in degrees.
fn tip_slope_vs_slenderness(path: &Path) -> PlotResult {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let mut chart = chart(
        &root,
        "Stress-limited tip slope (pure end moment, S.F. = 1)",
        0.0..500.0,
        0.0..MAX_SLOPE_SHOWN,
        ("slenderness l/t [–]", "max tip slope θ₀,max [deg]"),
    )?;
    for (material, color) in MATERIALS.iter().zip(COLORS) {
        let points = sweep(1.0, 500.0, 200)
            .map(|ratio| {
                Ok((
                    ratio,
                    max_tip_slope(
                        material.youngs_modulus,
                        material.yield_strength,
                        1.0,
                        LENGTH,
                        LENGTH / ratio,
                    )?
                    .to_degrees(),
                ))
            })
            .collect::<Result<Vec<_>, flexgear::design::DesignError>>()?;
        let visible = points.into_iter().filter(|p| p.1 <= MAX_SLOPE_SHOWN);
        draw_line(&mut chart, visible, material.name, color.stroke_width(2))?;
    }
    draw_paper_points(
        &mut chart,
        [(100.0, 2.05f64.to_degrees()), (100.0, 1.40f64.to_degrees())],
        "paper, l/t = 100: 2.05 rad (117°), 1.40 rad (80°)",
    )?;
    // Below the lines, which all rise from the origin.
    finish_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

/// Paper Fig. 19: PRB 1R (end-moment constants, Θ = θ₀/c_θ) against the exact arc.
fn prb1r_path_vs_arc(path: &Path) -> PlotResult {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let mut chart = chart(
        &root,
        "Tip path under an end moment: PRB 1R vs exact arc",
        0.0..1.05,
        0.0..0.8,
        (
            "tip position a/l along the undeformed link [–]",
            "tip deflection b/l [–]",
        ),
    )?;
    let slopes = sweep(1e-6, END_MOMENT_TIP_SLOPE_LIMIT, 200);
    let arc = slopes.clone().map(|s| (s.sin() / s, (1.0 - s.cos()) / s));
    let arc_label = "exact arc: a/l = sin θ₀/θ₀, b/l = (1 − cos θ₀)/θ₀";
    // Wide and pale under the PRB path, so both show where they coincide.
    draw_line(&mut chart, arc, arc_label, BLACK.mix(0.3).stroke_width(7))?;
    let prb = slopes
        .map(|s| END_MOMENT.tip_at_tip_slope(s))
        .map(|t| (t.x, t.y));
    draw_line(
        &mut chart,
        prb,
        "PRB 1R: γ = 0.7346, c_θ = 1.5164",
        COLORS[1].stroke_width(2),
    )?;
    let marks: Vec<f64> = (1..=8).map(|k| (15.0 * k as f64).to_radians()).collect();
    chart
        .draw_series(
            marks
                .iter()
                .map(|&s| Circle::new((s.sin() / s, (1.0 - s.cos()) / s), 4, BLACK.filled())),
        )?
        .label("exact arc every 15° of θ₀")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, BLACK.filled()));
    chart
        .draw_series(marks.iter().map(|&s| {
            let t = END_MOMENT.tip_at_tip_slope(s);
            TriangleMarker::new((t.x, t.y), 6, COLORS[1].filled())
        }))?
        .label("PRB 1R every 15° of θ₀ (to 120°)")
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, COLORS[1].filled()));
    finish_legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
    root.present()?;
    Ok(())
}

/// Paper Fig. 22b: vertical tip force, deflections against the force index.
fn prb_models_tip_force(path: &Path) -> PlotResult {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let mut chart = chart(
        &root,
        "Vertical tip force: elastica vs PRB 1R vs PRB 3R",
        0.0..10.0,
        0.0..0.9,
        (
            "force index α² = F l²/(E I) [–]",
            "tip displacement / l [–]",
        ),
    )?;
    let loads: Vec<TipLoad> = sweep(0.0, 10.0, 100)
        .map(|a| TipLoad::force(a, FRAC_PI_2))
        .collect();
    let exact = loads
        .iter()
        .map(|l| solve_elastica(l).map(|s| s.tip))
        .collect::<Result<Vec<_>, _>>()?;
    let one = loads
        .iter()
        .map(|l| VERTICAL_FORCE.tip_under_force(l))
        .collect::<Result<Vec<_>, _>>()?;
    let three = loads
        .iter()
        .map(|l| SU_2009.solve(l).map(|s| s.tip))
        .collect::<Result<Vec<_>, _>>()?;
    let curves = [
        Curve {
            name: "elastica (exact)",
            tips: exact,
            color: BLACK,
            width: 4,
            marker: None,
        },
        Curve {
            name: "PRB 1R (Howell)",
            tips: one,
            color: COLORS[1],
            width: 2,
            marker: Some(Marker::Triangle),
        },
        Curve {
            name: "PRB 3R (Su 2009)",
            tips: three,
            color: COLORS[0],
            width: 2,
            marker: Some(Marker::Circle),
        },
    ];
    for curve in curves {
        let Curve {
            name,
            color,
            width,
            marker,
            ..
        } = curve;
        let against_load = |f: fn(&TipPose) -> f64| -> Vec<(f64, f64)> {
            loads
                .iter()
                .zip(&curve.tips)
                .map(|(l, t)| (l.force_index, f(t)))
                .collect()
        };
        let (vertical, horizontal) = (against_load(|t| t.y), against_load(|t| 1.0 - t.x));
        let style = color.stroke_width(width);
        let solid = chart
            .draw_series(LineSeries::new(vertical.iter().copied(), style))?
            .label(format!("{name}: b/l"));
        with_marker_legend(solid, marker, style, false);
        let dashed = chart
            .draw_series(DashedLineSeries::new(
                horizontal.iter().copied(),
                8,
                5,
                style,
            ))?
            .label(format!("{name}: 1 − a/l"));
        with_marker_legend(dashed, marker, style, true);
        if let Some(marker) = marker {
            for points in [&vertical, &horizontal] {
                let marked = marker.indices(points.len()).map(|i| points[i]);
                match marker {
                    Marker::Triangle => chart
                        .draw_series(marked.map(|p| TriangleMarker::new(p, 6, color.filled())))?,
                    Marker::Circle => chart
                        .draw_series(marked.map(|p| Circle::new(p, 5, color.stroke_width(2))))?,
                };
            }
        }
    }
    let linear = sweep(0.0, 2.4, 20).map(|a| (a, a / 3.0));
    draw_line(
        &mut chart,
        linear,
        "linear: P l³/(3 E I)",
        COLORS[2].stroke_width(1),
    )?;
    finish_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

/// Max ground angle (Eq. 27-28, L₀ = l, S.F. = 1) against l/t, drawn where
/// θ₀,max stays within Howell's 1R limit of 124.4°.
fn ground_angle_vs_slenderness(path: &Path) -> PlotResult {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let mut chart = chart(
        &root,
        "Maximum ground angle (L₀ = l, S.F. = 1, θ₀,max ≤ 124.4°)",
        0.0..200.0,
        0.0..30.0,
        ("slenderness l/t [–]", "max ground angle γ_g,max [deg]"),
    )?;
    for (material, color) in MATERIALS.iter().zip(COLORS) {
        let mut points = Vec::new();
        for ratio in sweep(1.0, 200.0, 200) {
            let thickness = LENGTH / ratio;
            if max_tip_slope(
                material.youngs_modulus,
                material.yield_strength,
                1.0,
                LENGTH,
                thickness,
            )? > END_MOMENT_TIP_SLOPE_LIMIT
            {
                break;
            }
            let angle = max_ground_angle(
                material.youngs_modulus,
                material.yield_strength,
                1.0,
                LENGTH,
                thickness,
                None,
            )?;
            points.push((ratio, angle.to_degrees()));
        }
        draw_line(&mut chart, points, material.name, color.stroke_width(2))?;
    }
    draw_paper_points(
        &mut chart,
        [(100.0, 26.57), (100.0, 19.0)],
        "paper, l/t = 100: 26.57° and 19°",
    )?;
    finish_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

fn main() -> PlotResult {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target/plots"));
    std::fs::create_dir_all(&dir)?;
    register_sans_serif()?;
    let plots: [(&str, Plot); 4] = [
        ("tip_slope_vs_slenderness.png", tip_slope_vs_slenderness),
        ("prb1r_path_vs_arc.png", prb1r_path_vs_arc),
        ("prb_models_tip_force.png", prb_models_tip_force),
        (
            "ground_angle_vs_slenderness.png",
            ground_angle_vs_slenderness,
        ),
    ];
    for (name, draw) in plots {
        let path = dir.join(name);
        draw(&path)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
