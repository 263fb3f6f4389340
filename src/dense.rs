//! The two vector kernels the crate's dense linear algebra is written in
//! (the Rosenbrock stages and reduced solves of `solver::stiff`, the
//! Cholesky solves of `landing::dynamics`): on slices of a length known
//! only at run time, which nalgebra's fixed-size types do not cover and
//! its dynamic ones would allocate for.

/// `a·b` of two equally long slices.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `y += alpha x`.
pub(crate) fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}
