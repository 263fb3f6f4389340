//! Plot tick labels, CSV column headers and CSV numbers.
//!
//! A tick label carries as many decimals as the tick step needs and no more,
//! and never reads `-0` (a tick at a rounding error below zero prints `0`).
//!
//! A CSV column is headed `name [unit]`: the FMU's variable name as
//! `modelDescription.xml` spells it and the FMU unit its values are in
//! ([`column_header`]), its values are shortest round-trip numbers
//! ([`csv_number`]), and its times are the grid's points as the grid's step
//! is written ([`grid_time`]: `0.009`, not the `0.009000000000000001` that
//! `9 × 0.001` is in binary).

/// Most ticks per axis: what the plots ask plotters for (`x_labels`,
/// `y_labels`), and what [`tick_label`] assumes when it bounds the step.
pub const MAX_TICKS: usize = 10;

/// Spans below this print in scientific notation: fixed decimals would need
/// more than five digits after the point.
const SMALLEST_PLAIN_SPAN: f64 = 1e-3;
/// Values from this magnitude on print in scientific notation, so a label
/// stays at most six characters wide before the point.
const LARGEST_PLAIN_VALUE: f64 = 1e5;

/// A tick closer to zero than this fraction of the axis span is zero: the
/// steps are at least `span/11`, so no true tick lies that close but 0, and
/// ticks summed from steps carry errors of a few ulps of the span.
const ZERO_TICK: f64 = 1e-9;

/// The smallest tick step plotters can choose on an axis of `span` with at
/// most [`MAX_TICKS`] ticks. Its steps are `{1, 2, 5} · 10^k` (plotters 0.3
/// `compute_f64_key_points`), and `n` ticks of step `h` rounded inwards
/// cover more than `span − 2h`, so `n ≤ MAX_TICKS` gives
/// `h > span / (MAX_TICKS + 1)`: the first such step of the 1-2-5 series.
fn smallest_step(span: f64) -> f64 {
    let bound = span / (MAX_TICKS + 1) as f64;
    let decade = 10f64.powf(bound.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .find(|step| *step > bound)
        .unwrap_or(10.0 * decade)
}

/// The label of tick `value` on an axis spanning `span`: the decimals the
/// smallest possible step needs (`0.5` steps print one, `20` steps none),
/// scientific notation for tiny spans or large values, never `-0`.
pub fn tick_label(value: f64, span: f64) -> String {
    // A tick this close to zero is zero plus the rounding of the sum of
    // steps that made it.
    let value = if value.abs() < ZERO_TICK * span {
        0.0
    } else {
        value
    };
    let text = if !(span.is_finite() && span > 0.0) {
        format!("{value}")
    } else if span < SMALLEST_PLAIN_SPAN || value.abs() >= LARGEST_PLAIN_VALUE {
        if value == 0.0 {
            "0".to_owned()
        } else {
            format!("{value:.2e}")
        }
    } else {
        let decimals = (-smallest_step(span).log10().floor()).max(0.0) as usize;
        format!("{value:.decimals$}")
    };
    without_negative_zero(text)
}

/// `text` without the sign when all its digits are zeros (`-0`, `-0.00`).
fn without_negative_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
        _ => text,
    }
}

/// The header of a CSV column: the FMU's variable name, a space and its FMU
/// unit in brackets (`fuselage.roll [rad]`, `legR.stressRatio [1]`), or the
/// bare name when the variable declares no unit. The format of every CSV of
/// the workspace (build-fmu's `*-default.csv`, `examples/default_scenario`):
/// a reader splits at the last ` [` to get the name `modelDescription.xml`
/// knows and the unit its values are in (pandas:
/// `df.columns.str.rsplit(" [", n=1)`).
pub fn column_header(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_owned()
    } else {
        format!("{name} [{unit}]")
    }
}

/// A CSV value: the shortest digits that read back to the same `f64`, in
/// the model description's format (plain for `1e-4 <= |x| < 1e16`,
/// scientific elsewhere); NaN and infinities as Rust prints them (`NaN`,
/// `inf`), which spreadsheet and pandas readers accept.
pub fn csv_number(x: f64) -> String {
    fmi2_describe::model_description::format_real(x).unwrap_or_else(|| x.to_string())
}

/// Most decimals [`grid_time`] rounds to: beyond them a step has no short
/// decimal form (`1/3 s`), and the time is written as it is.
const MOST_GRID_DECIMALS: i32 = 12;

/// A time `t = start + k·step` of a communication grid, as a CSV value:
/// rounded to the decimals `start` and `step` are written with (`0.01` has
/// two), so the row reads as the grid point the master meant. The binary
/// `k·step` differs from it by an ulp or so (`1990 × 0.01 =
/// 19.900000000000002`); rounding moves it by no more. A grid without a
/// short decimal form (a step of `1/3 s`) writes `t` unchanged
/// ([`csv_number`]).
pub fn grid_time(t: f64, start: f64, step: f64) -> String {
    let start_decimals = if start == 0.0 {
        Some(0)
    } else {
        decimals(start)
    };
    let rounded = decimals(step)
        .zip(start_decimals)
        .map(|(a, b)| a.max(b).max(0))
        .filter(|d| *d <= MOST_GRID_DECIMALS)
        .map_or(t, |d| {
            let scale = 10f64.powi(d);
            (t * scale).round() / scale
        });
    csv_number(rounded)
}

/// The digits after the decimal point of `x`'s shortest form (`0.025`: 3,
/// `10`: -1, so a whole-number grid rounds to whole numbers), or `None`
/// for a value without one (zero, NaN, infinities).
fn decimals(x: f64) -> Option<i32> {
    if !(x.is_finite() && x != 0.0) {
        return None;
    }
    let scientific = format!("{:e}", x.abs());
    let (mantissa, exponent) = scientific.split_once('e')?;
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
    Some(i32::try_from(fraction).ok()? - exponent.parse::<i32>().ok()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_times_read_as_the_grid_points() {
        assert_eq!((1990.0 * 0.01f64).to_string(), "19.900000000000002");
        assert_eq!(grid_time(1990.0 * 0.01, 0.0, 0.01), "19.9");
        assert_eq!(grid_time(9.0 * 0.001, 0.0, 0.001), "0.009");
        assert_eq!(grid_time(7.0 * 0.05, 0.0, 0.05), "0.35");
        assert_eq!(grid_time(3.0 * 0.025, 0.0, 0.025), "0.075");
        assert_eq!(grid_time(30.0, 0.0, 10.0), "30");
        assert_eq!(grid_time(0.0, 0.0, 0.001), "0");
        assert_eq!(grid_time(2.0 * 1e-7, 0.0, 1e-7), "2e-7");
        // A start with more decimals than the step keeps them.
        assert_eq!(grid_time(0.0005 + 3.0 * 0.001, 0.0005, 0.001), "0.0035");
    }

    /// A step without a short decimal form leaves the time as it is.
    #[test]
    fn grid_times_of_a_step_without_decimals_are_unchanged() {
        let third = 1.0 / 3.0;
        assert_eq!(grid_time(2.0 * third, 0.0, third), csv_number(2.0 * third));
        assert_eq!(grid_time(0.5, 0.0, f64::NAN), "0.5");
    }

    #[test]
    fn csv_numbers_round_trip_in_the_description_format() {
        for x in [0.1, 1e-8, -2.5e20, 123456.789, 1.483675632667908e-6] {
            assert_eq!(csv_number(x).parse::<f64>(), Ok(x));
        }
        assert_eq!(csv_number(1.483675632667908e-6), "1.483675632667908e-6");
        assert_eq!(csv_number(0.0528), "0.0528");
        assert_eq!(csv_number(f64::NAN), "NaN");
        assert_eq!(csv_number(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn columns_are_headed_name_and_unit() {
        assert_eq!(column_header("fuselage.roll", "rad"), "fuselage.roll [rad]");
        assert_eq!(column_header("x", ""), "x");
    }

    #[test]
    fn labels_carry_the_decimals_of_the_step() {
        assert_eq!(tick_label(500.0, 500.0), "500");
        assert_eq!(tick_label(20.0, 20.0), "20");
        assert_eq!(tick_label(2.0, 6.0), "2");
        assert_eq!(tick_label(0.5, 0.9), "0.5");
        assert_eq!(tick_label(0.25, 0.35), "0.25");
        assert_eq!(tick_label(450.0, 450.0), "450");
        assert_eq!(tick_label(0.0125, 0.02), "0.013");
        assert_eq!(tick_label(-7.5, 3.0), "-7.5");
        assert_eq!(tick_label(3e-16, 1e-15), "3.00e-16");
        assert_eq!(tick_label(1.14e11, 1e3), "1.14e11");
    }

    /// Plotters' ticks near zero come out of sums of steps, e.g.
    /// `-0.15 + 0.05 · 3 = -2.8e-17`; none of them may print `-0`.
    #[test]
    fn negative_zero_prints_as_zero() {
        assert_eq!(tick_label(-0.0, 0.35), "0.00");
        assert_eq!(tick_label(-2.8e-17, 0.35), "0.00");
        assert_eq!(tick_label(-1e-9, 20.0), "0");
        assert_eq!(tick_label(-0.0, 1e-4), "0");
        assert_eq!(tick_label(-0.001, 0.35), "0.00");
        assert_eq!(tick_label(-0.01, 0.35), "-0.01");
        assert_eq!(tick_label(-2.07e-25, 2e-9), "0");
    }

    /// Against plotters itself: on axes of many spans and offsets, the ticks
    /// it picks get labels that are all different (so no step is finer than
    /// the decimals shown) and none reads `-0`.
    #[test]
    fn plotters_ticks_get_distinct_labels() {
        use plotters::coord::ranged1d::Ranged;
        use plotters::coord::types::RangedCoordf64;
        for span in [
            0.0011, 0.02, 0.35, 0.9, 1.05, 6.0, 20.0, 30.0, 450.0, 500.0, 9_999.0,
        ] {
            for offset in [0.0, -0.5, -0.37, 0.123] {
                let (lo, hi) = (offset * span, (offset + 1.0) * span);
                let ticks = RangedCoordf64::from(lo..hi).key_points(MAX_TICKS);
                assert!(ticks.len() >= 2, "{span} {offset}: {ticks:?}");
                let labels: Vec<String> = ticks.iter().map(|&t| tick_label(t, hi - lo)).collect();
                let mut unique = labels.clone();
                unique.dedup();
                assert_eq!(unique, labels, "{span} {offset}: {ticks:?}");
                assert!(
                    labels
                        .iter()
                        .all(|l| !l.starts_with("-0")
                            || l.contains(|c: char| ('1'..='9').contains(&c))),
                    "{labels:?}"
                );
            }
        }
    }
}
