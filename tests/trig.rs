//! `flexgear::trig::sin_cos` against the platform's `f64::sin_cos`.

use flexgear::trig::sin_cos;

/// Units in the last place the kernel may differ from the libm by: the
/// reduction's rounding (about one unit of `r`) and Horner's (under one),
/// against a libm that is itself within one unit of the exact value.
const ULPS: f64 = 2.0;

/// One unit in the last place of `reference` (of the smallest normal
/// double for zero and subnormal results).
fn ulp(reference: f64) -> f64 {
    let magnitude = reference.abs().max(f64::MIN_POSITIVE);
    f64::from_bits(magnitude.to_bits() + 1) - magnitude
}

/// The largest difference in units of the reference's last place over `xs`.
fn worst(xs: impl Iterator<Item = f64>) -> (f64, f64) {
    let mut worst = (0.0, f64::NAN);
    for x in xs {
        let (s, c) = sin_cos(x);
        let (rs, rc) = x.sin_cos();
        let error = ((s - rs).abs() / ulp(rs)).max((c - rc).abs() / ulp(rc));
        if error > worst.0 {
            worst = (error, x);
        }
    }
    worst
}

#[test]
fn agrees_with_the_libm_over_the_angles_of_a_landing() {
    // 2 million points over ±40 rad, at an irrational spacing.
    let spacing = 80.0 / 2.0e6 * std::f64::consts::SQRT_2 / 1.5;
    let (error, at) = worst((0..2_000_000).map(|i| -40.0 + i as f64 * spacing));
    assert!(error <= ULPS, "{error} ulp at x = {at:e}");
}

#[test]
fn agrees_with_the_libm_next_to_the_quadrant_boundaries_and_zeros() {
    // x = k π/4 (the reduction's ties and the zeros of sin and cos), and a
    // few ulps and 1e-9 either side, for |k| ≤ 4000 (|x| up to 3142 rad).
    let near = (-4000..=4000).flat_map(|k| {
        let centre = k as f64 * std::f64::consts::FRAC_PI_4;
        [-1e-9, -4.0 * ulp(centre), 0.0, 4.0 * ulp(centre), 1e-9].map(move |d| centre + d)
    });
    let (error, at) = worst(near);
    assert!(error <= ULPS, "{error} ulp at x = {at:e}");
}

#[test]
fn small_arguments_keep_their_digits() {
    for x in [0.0, -0.0, 1e-300, -1e-300, 1e-8, -3e-9, f64::MIN_POSITIVE] {
        let (s, c) = sin_cos(x);
        assert_eq!(s, x, "sin({x:e})");
        assert_eq!(
            s.is_sign_negative(),
            x.is_sign_negative(),
            "sign of sin({x:e})"
        );
        assert_eq!(c, 1.0, "cos({x:e})");
    }
}

#[test]
fn large_and_non_finite_arguments_are_the_libms() {
    for x in [
        2.0f64.powi(18),
        -1e6,
        1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let (s, c) = sin_cos(x);
        let (rs, rc) = x.sin_cos();
        assert_eq!(
            (s.to_bits(), c.to_bits()),
            (rs.to_bits(), rc.to_bits()),
            "x = {x:e}"
        );
    }
    let (s, c) = sin_cos(f64::NAN);
    assert!(s.is_nan() && c.is_nan());
}
