//! The two vector kernels the crate's dense linear algebra is written in
//! (the Rosenbrock stages and reduced solves of `solver::stiff`, the
//! Cholesky solves of `landing::dynamics`): on slices of a length known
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
