//! The smoke run's plot: stacked panels of recorded variables over time, as
//! SVG. Text is laid out with DejaVu Sans (Debian's `fonts-dejavu-core`, part
//! of the machine image; `FLEXGEAR_FONT` names another TrueType file).

use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use crate::experiment::Recording;
use crate::registry::Panel;

const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 260;
/// Points per series drawn; longer series are reduced to the minimum and
/// maximum of each bucket, which keeps peaks that plain striding would skip.
const MAX_POINTS: usize = 4000;

/// Where the sans-serif font is read from unless `FLEXGEAR_FONT` is set.
const DEFAULT_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Registers the TrueType font plotters measures `sans-serif` text with.
fn register_sans_serif() -> Result<(), String> {
    let path = std::env::var("FLEXGEAR_FONT").unwrap_or_else(|_| DEFAULT_FONT.to_owned());
    let bytes = std::fs::read(&path).map_err(|e| {
        format!("font {path}: {e} (install fonts-dejavu-core or set FLEXGEAR_FONT)")
    })?;
    register_font(
        "sans-serif",
        FontStyle::Normal,
        Box::leak(bytes.into_boxed_slice()),
    )
    .map_err(|_| format!("font {path} is not a TrueType font"))
}

/// The SVG of `panels`, top to bottom, from `recording`.
/// `until` ends the time axis there (the recording may go on).
pub fn plot_svg(
    title: &str,
    recording: &Recording,
    panels: &[Panel],
    until: Option<f64>,
) -> Result<String, String> {
    register_sans_serif()?;
    let mut svg = String::new();
    {
        let height = PANEL_HEIGHT * panels.len() as u32 + 40;
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        let fail = |e: &dyn std::fmt::Display| format!("plotting {title}: {e}");
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let root = root
            .titled(title, ("sans-serif", 22))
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
                    recording
                        .column(name)
                        .map(|c| (*name, decimate(time, &c[..shown])))
                        .ok_or_else(|| fail(&format!("`{name}` was not recorded")))
                })
                .collect::<Result<Vec<_>, _>>()?;
            let (lo, hi) = y_range(
                series
                    .iter()
                    .flat_map(|(_, points)| points.iter().map(|p| p.1)),
            );
            let mut chart = ChartBuilder::on(area)
                .caption(panel.title, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(70)
                .build_cartesian_2d(t0..t1, lo..hi)
                .map_err(|e| fail(&e))?;
            let span = hi - lo;
            chart
                .configure_mesh()
                .x_desc("time [s]")
                .y_desc(panel.y_label)
                .y_label_formatter(&|y| tick(*y, span))
                .draw()
                .map_err(|e| fail(&e))?;
            for (i, (name, points)) in series.into_iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                chart
                    .draw_series(LineSeries::new(points, color.stroke_width(1)))
                    .map_err(|e| fail(&e))?
                    .label(name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| fail(&e))?;
        }
        root.present().map_err(|e| fail(&e))?;
    }
    Ok(svg)
}

/// A y tick label with as many decimals as the axis `span` needs to tell
/// its ticks apart; scientific notation for tiny spans or large values.
fn tick(y: f64, span: f64) -> String {
    const SMALLEST_PLAIN_SPAN: f64 = 1e-3;
    const LARGEST_PLAIN_VALUE: f64 = 1e5;
    if span < SMALLEST_PLAIN_SPAN || y.abs() >= LARGEST_PLAIN_VALUE {
        format!("{y:.2e}")
    } else {
        let decimals = (1.0 - span.log10().floor()).max(0.0) as usize;
        format!("{y:.decimals$}")
    }
}

/// The y range of the finite values, widened by 5 % (and around a constant).
fn y_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    const MARGIN: f64 = 0.05;
    let (lo, hi) = values
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
    if lo > hi {
        return (-1.0, 1.0);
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
    fn ticks_carry_the_decimals_their_span_needs() {
        assert_eq!(tick(0.25, 0.35), "0.25");
        assert_eq!(tick(450.0, 450.0), "450");
        assert_eq!(tick(0.0125, 0.02), "0.013");
        assert_eq!(tick(3e-16, 1e-15), "3.00e-16");
        assert_eq!(tick(1.14e11, 1e3), "1.14e11");
    }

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

    #[test]
    fn svg_has_a_panel_title_and_a_line_per_series() {
        let recording = Recording {
            names: vec!["x".into(), "y".into()],
            time: vec![0.0, 1.0, 2.0],
            values: vec![vec![0.0, 1.0], vec![1.0, 1.0], vec![0.5, 1.0]],
        };
        let panels = [
            Panel {
                title: "Both",
                y_label: "m",
                series: &["x", "y"],
            },
            Panel {
                title: "Only y",
                y_label: "m",
                series: &["y"],
            },
        ];
        let svg = plot_svg("Test run", &recording, &panels, None).unwrap();
        assert!(svg.starts_with("<svg"));
        for text in ["Test run", "Both", "Only y", "time [s]"] {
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
            y_label: "m",
            series: &["z"],
        }];
        let e = plot_svg("Test run", &recording, &missing, None).unwrap_err();
        assert!(e.contains("`z` was not recorded"), "{e}");
    }
}
