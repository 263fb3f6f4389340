//! The smoke run's plot: stacked panels of recorded variables over time, as
//! SVG. Text is laid out with DejaVu Sans (Debian's `fonts-dejavu-core`, part
//! of the machine image; `FLEXGEAR_FONT` names another TrueType file).
//!
//! What a reader can rely on:
//!
//! * each panel draws its series in one unit, the panel's, converted from the
//!   FMU's unit with the FMU's own `DisplayUnit` factor (rad as deg, m as
//!   mm); the y axis says the quantity and that unit, `[–]` for a ratio;
//! * tick labels carry the decimals their step needs and never read `-0`
//!   ([`plot_style::labels`]), and the margins leave room for the last one;
//! * curves that may lie on top of each other stay apart: the first of a
//!   panel is a wide pale line, the next ones narrower, darker and marked
//!   with their own marker shape, drawn over it;
//! * the legend has a strip of its own right of the chart, so it never
//!   covers data.

use plotters::prelude::*;

use crate::experiment::Recording;
use crate::importer::DisplayUnit;
use crate::registry::Panel;
use plot_style::labels::{tick_label, MAX_TICKS};
use plot_style::register_sans_serif;

const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 260;
/// Height of the figure's title band above the panels.
const TITLE_HEIGHT: u32 = 40;
/// Width of the legend strip right of each chart: the longest variable name
/// of the registry (`fuselage.rollRelativeToDeck`, 27 characters) at the
/// legend's 13 px font is about 190 px, plus the line sample.
const LEGEND_WIDTH: u32 = 250;
/// Space between the chart's right end and the legend strip: the last x tick
/// label is centred on the axis end, and half of a four-character label at
/// 12 px is about 14 px.
const CHART_RIGHT_MARGIN: u32 = 24;
/// Markers per marked series: enough to follow a curve, few enough not to
/// hide the one under it.
const MARKERS_PER_SERIES: usize = 16;
/// Points per series drawn; longer series are reduced to the minimum and
/// maximum of each bucket, which keeps peaks that plain striding would skip.
const MAX_POINTS: usize = 4000;

/// Line colours, in series order: Okabe & Ito's colour-blind-safe palette
/// (blue, vermillion, bluish green, reddish purple).
const COLORS: [RGBColor; 4] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
];

/// The marker of a series after the first of its panel.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Marker {
    Circle,
    Triangle,
    Square,
}

/// How series `index` of a panel is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LineStyle {
    color: RGBColor,
    /// The first series is wide and pale so the narrower ones drawn over it
    /// leave it visible on both sides.
    width: u32,
    opacity: f64,
    marker: Option<Marker>,
}

/// The style of series `index` of a panel of `count` series.
fn line_style(index: usize, count: usize) -> LineStyle {
    let color = COLORS[index % COLORS.len()];
    match index {
        0 if count == 1 => LineStyle {
            color,
            width: 2,
            opacity: 1.0,
            marker: None,
        },
        0 => LineStyle {
            color,
            width: 4,
            opacity: 0.45,
            marker: None,
        },
        _ => LineStyle {
            color,
            width: 1,
            opacity: 1.0,
            marker: Some([Marker::Circle, Marker::Triangle, Marker::Square][(index - 1) % 3]),
        },
    }
}

impl LineStyle {
    fn stroke(&self) -> ShapeStyle {
        self.color.mix(self.opacity).stroke_width(self.width)
    }
}

/// `(factor, offset)` that shows a value in FMU unit `from` in `to`: the
/// identity when they are the same, else the FMU's `DisplayUnit` `to` of
/// `from`.
fn conversion(from: &str, to: &str, display_units: &[DisplayUnit]) -> Option<(f64, f64)> {
    if from == to {
        return Some((1.0, 0.0));
    }
    display_units
        .iter()
        .find(|d| d.unit == from && d.name == to)
        .map(|d| (d.factor, d.offset))
}

/// The unit as an axis label shows it: `–` for the pure number `1`, FMI's
/// `N.m` as `N m`.
fn shown_unit(unit: &str) -> String {
    if unit == "1" {
        "–".to_owned()
    } else {
        unit.replace('.', " ")
    }
}

/// The SVG of `panels`, top to bottom, from `recording`, with
/// `display_units` (the FMU's) converting series to each panel's unit.
/// `until` ends the time axis there (the recording may go on).
pub fn plot_svg(
    title: &str,
    recording: &Recording,
    display_units: &[DisplayUnit],
    panels: &[Panel],
    until: Option<f64>,
) -> Result<String, String> {
    register_sans_serif()?;
    let mut svg = String::new();
    {
        let height = PANEL_HEIGHT * panels.len() as u32 + TITLE_HEIGHT;
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        let fail = |e: &dyn std::fmt::Display| format!("plotting {title}: {e}");
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let root = root
            .titled(title, ("sans-serif", 18))
            .map_err(|e| fail(&e))?;
        let areas = root.split_evenly((panels.len(), 1));
        let shown = recording
            .time
            .iter()
            .take_while(|&&t| until.is_none_or(|end| t <= end))
            .count();
        let time = &recording.time[..shown];
        let (t0, t1) = match (time.first(), time.last()) {
            (Some(&a), Some(&b)) if b > a => (a, b),
            _ => return Err(fail(&"the recording spans no time")),
        };
        for (area, panel) in areas.iter().zip(panels) {
            let series = panel
                .series
                .iter()
                .map(|name| {
                    let column = recording
                        .column(name)
                        .ok_or_else(|| fail(&format!("`{name}` was not recorded")))?;
                    let unit = recording.unit(name).unwrap_or("");
                    let (factor, offset) =
                        conversion(unit, panel.unit, display_units).ok_or_else(|| {
                            fail(&format!(
                                "`{name}` is in `{unit}`, which the FMU does not display in `{}`",
                                panel.unit
                            ))
                        })?;
                    let shown: Vec<f64> = column[..shown]
                        .iter()
                        .map(|x| factor * x + offset)
                        .collect();
                    Ok((*name, decimate(time, &shown)))
                })
                .collect::<Result<Vec<_>, String>>()?;
            let (lo, hi) = y_range(
                series
                    .iter()
                    .flat_map(|(_, points)| points.iter().map(|p| p.1)),
                panel.min_span,
            );
            let (chart_area, legend_area) = area.split_horizontally(WIDTH - LEGEND_WIDTH);
            let mut chart = ChartBuilder::on(&chart_area)
                .caption(panel.title, ("sans-serif", 15))
                .margin(8)
                .margin_right(CHART_RIGHT_MARGIN)
                .x_label_area_size(36)
                .y_label_area_size(76)
                .build_cartesian_2d(t0..t1, lo..hi)
                .map_err(|e| fail(&e))?;
            let (t_span, y_span) = (t1 - t0, hi - lo);
            chart
                .configure_mesh()
                .x_labels(MAX_TICKS)
                .y_labels(MAX_TICKS)
                .x_desc("time [s]")
                .y_desc(format!("{} [{}]", panel.quantity, shown_unit(panel.unit)))
                .x_label_formatter(&|t| tick_label(*t, t_span))
                .y_label_formatter(&|y| tick_label(*y, y_span))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .bold_line_style(BLACK.mix(0.18))
                .light_line_style(BLACK.mix(0.05))
                .draw()
                .map_err(|e| fail(&e))?;
            for (i, (_, points)) in series.iter().enumerate() {
                let style = line_style(i, series.len());
                chart
                    .draw_series(LineSeries::new(points.iter().copied(), style.stroke()))
                    .map_err(|e| fail(&e))?;
                if let Some(marker) = style.marker {
                    let marks = marker_points(points, i, series.len());
                    draw_markers(&mut chart, marks, marker, style.color).map_err(|e| fail(&e))?;
                }
            }
            let chart_top = chart.plotting_area().get_pixel_range().1.start;
            let legend_top = chart_top - legend_area.get_base_pixel().1;
            draw_legend(&legend_area, &series, legend_top).map_err(|e| fail(&e))?;
        }
        root.present().map_err(|e| fail(&e))?;
    }
    Ok(svg)
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws `marker` at each of `points`.
fn draw_markers(
    chart: &mut Chart<'_, '_>,
    points: Vec<(f64, f64)>,
    marker: Marker,
    color: RGBColor,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    const SIZE: i32 = 4;
    let area = chart.plotting_area();
    for p in points {
        match marker {
            Marker::Circle => area.draw(&Circle::new(p, SIZE, color.stroke_width(1)))?,
            Marker::Triangle => area.draw(&TriangleMarker::new(p, SIZE + 1, color.filled()))?,
            Marker::Square => area.draw(
                &(EmptyElement::at(p)
                    + Rectangle::new([(-SIZE, -SIZE), (SIZE, SIZE)], color.stroke_width(1))),
            )?,
        }
    }
    Ok(())
}

/// Where series `index` of `count` puts its markers: evenly in time, each
/// series shifted by a fraction of the spacing so markers of overlapping
/// series do not sit on each other.
fn marker_points(points: &[(f64, f64)], index: usize, count: usize) -> Vec<(f64, f64)> {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Vec::new();
    };
    let spacing = (last.0 - first.0) / MARKERS_PER_SERIES as f64;
    let shift = index as f64 / (count + 1) as f64;
    let mut marks: Vec<(f64, f64)> = (0..MARKERS_PER_SERIES)
        .map(|k| first.0 + (k as f64 + shift) * spacing)
        .map(|t| points[points.partition_point(|p| p.0 < t).min(points.len() - 1)])
        .collect();
    marks.dedup();
    marks
}

/// The legend in its own strip: a line sample (with the marker) and the
/// variable name per series, from `top` (the chart's top, in the strip's
/// pixels) down.
fn draw_legend(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    series: &[(&str, Vec<(f64, f64)>)],
    top: i32,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    const ROW: i32 = 22;
    for (i, (name, _)) in series.iter().enumerate() {
        let style = line_style(i, series.len());
        let y = top + 10 + ROW * i as i32;
        area.draw(&PathElement::new(vec![(4, y), (40, y)], style.stroke()))?;
        if let Some(marker) = style.marker {
            let at = (22, y);
            match marker {
                Marker::Circle => area.draw(&Circle::new(at, 4, style.color.stroke_width(1)))?,
                Marker::Triangle => area.draw(&TriangleMarker::new(at, 5, style.color.filled()))?,
                Marker::Square => area.draw(
                    &(EmptyElement::at(at)
                        + Rectangle::new([(-4, -4), (4, 4)], style.color.stroke_width(1))),
                )?,
            }
        }
        area.draw(&Text::new(
            name.to_string(),
            (48, y - 7),
            ("sans-serif", 13).into_font(),
        ))?;
    }
    Ok(())
}

/// The y range of the finite values, widened by 5 % (and around a
/// constant), and to at least `min_span` about its middle.
fn y_range(values: impl Iterator<Item = f64>, min_span: f64) -> (f64, f64) {
    const MARGIN: f64 = 0.05;
    let (lo, hi) = values
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
    if lo > hi {
        return (-1.0, 1.0);
    }
    if hi - lo < min_span {
        let middle = 0.5 * (lo + hi);
        return (middle - 0.5 * min_span, middle + 0.5 * min_span);
    }
    let pad = if hi > lo {
        MARGIN * (hi - lo)
    } else {
        MARGIN * lo.abs().max(1e-12)
    };
    (lo - pad, hi + pad)
}

/// At most about [`MAX_POINTS`] points: the extremes of each bucket, in time order.
fn decimate(time: &[f64], values: &[f64]) -> Vec<(f64, f64)> {
    let points: Vec<(f64, f64)> = time.iter().copied().zip(values.iter().copied()).collect();
    if points.len() <= MAX_POINTS {
        return points;
    }
    let bucket = points.len().div_ceil(MAX_POINTS / 2);
    points
        .chunks(bucket)
        .flat_map(|chunk| {
            let by_value = |a: &&(f64, f64), b: &&(f64, f64)| a.1.total_cmp(&b.1);
            let lo = chunk.iter().min_by(by_value).copied();
            let hi = chunk.iter().max_by(by_value).copied();
            let (mut first, mut second) = (lo, hi);
            if let (Some(a), Some(b)) = (first, second) {
                if a.0 > b.0 {
                    std::mem::swap(&mut first, &mut second);
                }
            }
            first.into_iter().chain(second)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_extremes_in_time_order() {
        let n = 100_000;
        let time: Vec<f64> = (0..n).map(|k| k as f64).collect();
        let mut values = vec![0.0; n];
        values[31_337] = 5.0;
        values[77_777] = -4.0;
        let points = decimate(&time, &values);
        assert!(points.len() <= MAX_POINTS, "{}", points.len());
        assert!(points.contains(&(31_337.0, 5.0)));
        assert!(points.contains(&(77_777.0, -4.0)));
        assert!(points.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    fn recording() -> Recording {
        Recording {
            names: vec!["x".into(), "y".into()],
            units: vec!["m".into(), "m".into()],
            time: vec![0.0, 1.0, 2.0],
            values: vec![vec![0.0, 1.0], vec![1.0, 1.0], vec![0.5, 1.0]],
        }
    }

    fn millimetres() -> Vec<DisplayUnit> {
        vec![DisplayUnit {
            unit: "m".into(),
            name: "mm".into(),
            factor: 1000.0,
            offset: 0.0,
        }]
    }

    #[test]
    fn svg_has_a_panel_title_and_a_line_per_series() {
        let panels = [
            Panel {
                title: "Both",
                quantity: "position",
                unit: "m",
                series: &["x", "y"],
                min_span: 0.0,
            },
            Panel {
                title: "Only y",
                quantity: "position",
                unit: "m",
                series: &["y"],
                min_span: 0.0,
            },
        ];
        let svg = plot_svg("Test run", &recording(), &[], &panels, None).unwrap();
        assert!(svg.starts_with("<svg"));
        for text in ["Test run", "Both", "Only y", "time [s]", "position [m]"] {
            assert!(svg.contains(text), "{text}");
        }
        // Grid lines and legend marks have two points; each series has three.
        let three_point_lines = svg
            .split("<polyline")
            .skip(1)
            .filter(|element| {
                let points = element.split("points=\"").nth(1).unwrap_or("");
                let points = &points[..points.find('"').unwrap_or(0)];
                points.split_whitespace().count() == 3
            })
            .count();
        assert_eq!(
            three_point_lines, 3,
            "x and y in the first panel, y in the second"
        );
        let missing = [Panel {
            title: "Missing",
            quantity: "position",
            unit: "m",
            series: &["z"],
            min_span: 0.0,
        }];
        let e = plot_svg("Test run", &recording(), &[], &missing, None).unwrap_err();
        assert!(e.contains("`z` was not recorded"), "{e}");
    }

    /// A panel in mm draws metres times the FMU's factor 1000 (the tick
    /// labels say so), and a unit the FMU has no display unit for is refused.
    #[test]
    fn series_are_converted_to_the_panel_unit_by_the_fmu_factor() {
        let panel = |unit| Panel {
            title: "Converted",
            quantity: "position",
            unit,
            series: &["x"],
            min_span: 0.0,
        };
        let svg = plot_svg("Test", &recording(), &millimetres(), &[panel("mm")], None).unwrap();
        assert!(svg.contains("position [mm]"));
        assert!(svg.contains(">\n1000\n</text>"), "a tick at 1000 mm");
        let e = plot_svg("Test", &recording(), &millimetres(), &[panel("km")], None).unwrap_err();
        assert!(
            e.contains("`x` is in `m`, which the FMU does not display in `km`"),
            "{e}"
        );
    }

    /// Numerical noise about a constant is drawn flat on the panel's
    /// smallest span, not blown up to fill the panel.
    #[test]
    fn a_minimum_span_keeps_noise_flat() {
        let noise = [1e-11, -2e-11, 3e-11];
        assert_eq!(y_range(noise.into_iter(), 2.0), (-1.0 + 5e-12, 1.0 + 5e-12));
        let (lo, hi) = y_range([0.0, 10.0].into_iter(), 2.0);
        assert_eq!((lo, hi), (-0.5, 10.5));
    }

    #[test]
    fn ratios_and_fmi_units_read_as_people_write_them() {
        assert_eq!(shown_unit("1"), "–");
        assert_eq!(shown_unit("N.m"), "N m");
        assert_eq!(shown_unit("deg"), "deg");
        assert_eq!(conversion("rad", "rad", &[]), Some((1.0, 0.0)));
        assert_eq!(conversion("m", "mm", &millimetres()), Some((1000.0, 0.0)));
        assert_eq!(conversion("rad", "mm", &millimetres()), None);
    }

    /// Every series after the first of a panel is marked with its own shape,
    /// its markers shifted against the other series' so they do not coincide.
    #[test]
    fn overlapping_series_get_distinct_styles_and_staggered_markers() {
        let styles: Vec<LineStyle> = (0..4).map(|i| line_style(i, 4)).collect();
        assert_eq!(styles[0].marker, None);
        assert!(
            styles[0].width > styles[1].width,
            "the first is drawn under"
        );
        assert_eq!(line_style(0, 1).opacity, 1.0, "alone, it is not pale");
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[i + 1..] {
                assert!(a.color != b.color && a.marker != b.marker, "{a:?} {b:?}");
            }
        }
        let points: Vec<(f64, f64)> = (0..=1000).map(|k| (k as f64 / 100.0, 1.0)).collect();
        let first = marker_points(&points, 1, 3);
        let second = marker_points(&points, 2, 3);
        assert_eq!(first.len(), MARKERS_PER_SERIES);
        assert!(first.iter().all(|p| !second.contains(p)));
    }
}
