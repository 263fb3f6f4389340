//! `sin x` and `cos x` together, for the landing model's kinematics.
//!
//! The landing's right-hand side, its Jacobian passes and the metrics'
//! samples take about 90,000 sines and cosines in the default 5-s landing,
//! a tenth of its instructions through `f64::sin_cos` (the platform's libm:
//! exact reduction for any argument, about 110 instructions a call here).
//! The angles of a landing are a few radians, so this kernel keeps only
//! what they need, in about a third of that:
//!
//! 1. **Reduction** (Cody and Waite, *Software Manual for the Elementary
//!    Functions*, 1980, ch. 8): `x = k π/2 + r` with `k` the nearest
//!    integer to `2x/π` and `|r| ≲ π/4`, subtracting `k π/2` in three
//!    parts. The first two carry 33 significant bits each, so their
//!    products with `|k| < 2¹⁸` are exact and the first subtraction is
//!    exact (Sterbenz); the error of `r` is about one unit in its last
//!    place.
//! 2. **Kernels**: the Taylor series of `sin r` to `r¹⁷` and of `cos r` to
//!    `r¹⁶`. At `|r| = π/4` the first omitted terms, `r¹⁹/19!` and
//!    `r¹⁸/18!`, are below 1e-17 of the result: far under its last place.
//!    `cos r = 1 − r²/2 + …` carries the rounding of `1 − r²/2` along, so
//!    that the sum loses no digit where the terms nearly cancel.
//! 3. **Quadrant**: `(sin x, cos x)` is `(s, c)`, `(c, −s)`, `(−s, −c)`
//!    or `(−c, s)` for `k mod 4 = 0, 1, 2, 3`.
//!
//! Arguments of `2¹⁸` rad or more, infinities and NaN go to
//! `f64::sin_cos`. The results are within one unit in the last place of
//! glibc's (measured over ±40 rad and next to every multiple of π/4 up to
//! 3142 rad; `tests/trig.rs` allows two) and, being plain
//! IEEE-754 arithmetic, the same on every platform, where libm results
//! differ between implementations.

/// `2/π`.
const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
/// `π/2 = PIO2_HI + PIO2_MID + PIO2_LO`: the first two with 33 significant
/// bits (`0x1.921fb544p+0`, `0x1.0b4611a6p-34`), the last the rest
/// rounded to a double.
const PIO2_HI: f64 = 1.570_796_326_734_125_6;
const PIO2_MID: f64 = 6.077_100_506_303_966e-11;
const PIO2_LO: f64 = 2.022_266_248_795_950_6e-21;
/// `|x|` below which the three-part reduction is exact enough: `|k| < 2¹⁸`,
/// so `k PIO2_HI` and `k PIO2_MID` need at most 51 bits.
const REDUCTION_LIMIT: f64 = (1u64 << 18) as f64;
/// `|x|` below which `sin x` rounds to `x` and `cos x` to 1 (`x²/6` and
/// `x²/2` under half a unit in the last place); it keeps the sign of `-0`.
const TINY: f64 = 1.0 / (1u64 << 27) as f64;
/// `1.5 · 2⁵²`: adding and subtracting it rounds a double of magnitude
/// below `2⁵¹` to the nearest integer (ties to even), without a call.
const ROUNDING: f64 = 6_755_399_441_055_744.0;

/// `(−1)ᵏ/(2k+1)!`, `k = 1..8`: the series of `sin r` after `r`.
const SIN: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];
/// `(−1)ᵏ/(2k)!`, `k = 2..8`: the series of `cos r` after `1 − r²/2`.
const COS: [f64; 7] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// `Σ c_i zⁱ` by Horner's rule.
fn polynomial(z: f64, coefficients: &[f64]) -> f64 {
    coefficients.iter().rev().fold(0.0, |sum, c| sum * z + c)
}

/// `(sin x, cos x)`.
pub fn sin_cos(x: f64) -> (f64, f64) {
    // NaN, the infinities and large arguments.
    if x.is_nan() || x.abs() >= REDUCTION_LIMIT {
        return x.sin_cos();
    }
    if x.abs() < TINY {
        return (x, 1.0);
    }
    let k = (x * FRAC_2_PI + ROUNDING) - ROUNDING;
    let r = ((x - k * PIO2_HI) - k * PIO2_MID) - k * PIO2_LO;
    let z = r * r;
    let sin = r + r * z * polynomial(z, &SIN);
    let half = 0.5 * z;
    let leading = 1.0 - half;
    let cos = leading + (((1.0 - leading) - half) + z * z * polynomial(z, &COS));
    // `k` is an integer below 2¹⁸ in magnitude: exact as an i64.
    match (k as i64) & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}
