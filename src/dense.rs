//! The vector kernels the crate's dense linear algebra is written in
//! (the Rosenbrock stages and reduced solves of `solver::stiff`, the
//! Cholesky solves of `landing::dynamics`, the integrator's checks for
//! non-finite values): on slices of a length known
//! only at run time, which nalgebra's fixed-size types do not cover and
//! its dynamic ones would allocate for.

/// `a·b` of two equally long slices, in two interleaved partial sums: the
/// products of the crate's short rows (3 to 20 entries) then come two a
/// loop turn and the adds form two chains instead of one (2.4 % fewer
/// instructions on the default landing's 1-ms loop than one sum).
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    debug_assert_eq!(a.len(), b.len(), "dot of slices of different lengths");
    let (a_pairs, b_pairs) = (a.chunks_exact(2), b.chunks_exact(2));
    let tail: f64 = a_pairs
        .remainder()
        .iter()
        .zip(b_pairs.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut sums = [0.0; 2];
    for (x, y) in a_pairs.zip(b_pairs) {
        sums[0] += x[0] * y[0];
        sums[1] += x[1] * y[1];
    }
    sums[0] + sums[1] + tail
}

/// `y += alpha x`.
pub(crate) fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// Whether every entry of `x` is finite. `0 v` is ±0 for a finite `v`
/// and NaN for an infinite or NaN one; summed in four lanes without an
/// early exit, the check vectorizes (the vectors checked are finite unless
/// a step failed): 1.3 % fewer instructions on the default landing's 1-ms
/// loop than `x.iter().all(|v| v.is_finite())`.
pub(crate) fn all_finite(x: &[f64]) -> bool {
    let chunks = x.chunks_exact(4);
    let tail = chunks.remainder().iter().fold(0.0, |sum, v| sum + v * 0.0);
    let mut lanes = [0.0; 4];
    for chunk in chunks {
        for (lane, v) in lanes.iter_mut().zip(chunk) {
            *lane += v * 0.0;
        }
    }
    lanes.iter().sum::<f64>() + tail == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_infinity_or_nan_anywhere_is_found() {
        for length in 0..11 {
            let finite: Vec<f64> = (0..length).map(|i| (i as f64 - 4.5) * 1e300).collect();
            assert!(all_finite(&finite), "length {length}");
            for at in 0..length {
                for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                    let mut x = finite.clone();
                    x[at] = bad;
                    assert!(!all_finite(&x), "{bad} at {at} of {length}");
                }
            }
        }
    }

    #[test]
    fn dot_products_of_every_short_length_are_exact_on_integers() {
        // Integer-valued entries: every partial sum is exact, so the two
        // interleaved sums must give the plain sum exactly.
        for length in 0..11 {
            let a: Vec<f64> = (0..length).map(|i| i as f64 + 1.0).collect();
            let b: Vec<f64> = (0..length).map(|i| 2.0 * i as f64 - 3.0).collect();
            let expected: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            assert_eq!(dot(&a, &b), expected, "length {length}");
        }
    }
}
