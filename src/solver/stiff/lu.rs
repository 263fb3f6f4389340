//! A dense LU factorization with partial pivoting, in place on a buffer
//! allocated once.
//!
//! Why not nalgebra: `DMatrix::lu()` takes the matrix by value and returns a
//! new `LU` holding a new permutation sequence, so each factorization of a
//! dynamically sized matrix allocates (a step of the integrator factorizes
//! once, or again after a rejection). The integrator must not allocate
//! while stepping, and the matrices are small (22 to 90 rows), where a
//! plain row-major Doolittle loop is as fast as anything.
//!
//! Algorithm: Gaussian elimination with row interchanges (G. H. Golub and
//! C. F. Van Loan, *Matrix Computations*, 4th ed., §3.4, partial pivoting):
//! `P A = L U`, `L` unit lower triangular stored below the diagonal, `U` on
//! and above it, the interchange of step `k` in `pivots[k]`.

/// `P A = L U` of an `n × n` matrix, row-major, in a buffer with room for
/// up to `capacity × capacity`.
#[derive(Clone, Debug)]
pub(crate) struct Lu {
    /// The size of the matrix factorized now.
    n: usize,
    capacity: usize,
    /// `L` (strictly lower part, unit diagonal implied) and `U`.
    factors: Vec<f64>,
    /// Row `k` was interchanged with row `pivots[k] ≥ k` at step `k`.
    pivots: Vec<usize>,
}

/// An exactly zero pivot: the matrix is singular in floating point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Singular;

impl Lu {
    /// Room for an `n × n` factorization.
    pub(crate) fn new(n: usize) -> Self {
        Lu {
            n,
            capacity: n,
            factors: vec![0.0; n * n],
            pivots: vec![0; n],
        }
    }

    /// Factorizes `n × n` matrices from now on (`n` at most the capacity
    /// of [`Lu::new`]; nothing is allocated).
    ///
    /// # Panics
    ///
    /// If `n` exceeds the capacity.
    pub(crate) fn set_size(&mut self, n: usize) {
        assert!(
            n <= self.capacity,
            "LU of size {n} in room for {}",
            self.capacity
        );
        self.n = n;
    }

    /// The buffer the matrix to factorize is written into (row-major).
    pub(crate) fn matrix_mut(&mut self) -> &mut [f64] {
        &mut self.factors[..self.n * self.n]
    }

    /// Factorizes the matrix in [`Lu::matrix_mut`] in place.
    pub(crate) fn factorize(&mut self) -> Result<(), Singular> {
        let n = self.n;
        let a = &mut self.factors;
        for k in 0..n {
            let mut pivot_row = k;
            let mut largest = a[k * n + k].abs();
            for i in k + 1..n {
                let v = a[i * n + k].abs();
                if v > largest {
                    largest = v;
                    pivot_row = i;
                }
            }
            // A non-finite matrix cannot be factorized either.
            if largest == 0.0 || !largest.is_finite() {
                return Err(Singular);
            }
            self.pivots[k] = pivot_row;
            if pivot_row != k {
                let (upper, lower) = a[..n * n].split_at_mut(pivot_row * n);
                upper[k * n..(k + 1) * n].swap_with_slice(&mut lower[..n]);
            }
            let (upper, lower) = a[..n * n].split_at_mut((k + 1) * n);
            let row_k = &upper[k * n..];
            let inverse_pivot = 1.0 / row_k[k];
            for row_i in lower.chunks_exact_mut(n) {
                let factor = row_i[k] * inverse_pivot;
                row_i[k] = factor;
                if factor != 0.0 {
                    for (x, u) in row_i[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                        *x -= factor * u;
                    }
                }
            }
        }
        Ok(())
    }

    /// Overwrites `b` with `A⁻¹ b` (after a successful [`Lu::factorize`]).
    pub(crate) fn solve(&self, b: &mut [f64]) {
        let n = self.n;
        let a = &self.factors;
        let b = &mut b[..n];
        for (k, &p) in self.pivots[..n].iter().enumerate() {
            b.swap(k, p);
        }
        for (i, row) in a[..n * n].chunks_exact(n).enumerate() {
            let (done, rest) = b.split_at_mut(i);
            rest[0] -= row[..i].iter().zip(&*done).map(|(l, x)| l * x).sum::<f64>();
        }
        for (i, row) in a[..n * n].chunks_exact(n).enumerate().rev() {
            let (head, done) = b.split_at_mut(i + 1);
            let upper = &row[i + 1..];
            head[i] =
                (head[i] - upper.iter().zip(&*done).map(|(u, x)| u * x).sum::<f64>()) / row[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A well-conditioned 4 × 4 system solved in double precision: the
    /// residual is a few ulps of the entries (size about 10).
    const RESIDUAL_TOLERANCE: f64 = 1e-13;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // Zero in the (0, 0) corner: fails without row interchanges.
        let a = [
            0.0, 2.0, 1.0, -1.0, //
            3.0, 1.0, 0.0, 2.0, //
            1.0, -1.0, 4.0, 0.5, //
            2.0, 0.0, 1.0, 5.0,
        ];
        let b = [1.0, -2.0, 3.0, 0.25];
        let mut lu = Lu::new(4);
        lu.matrix_mut().copy_from_slice(&a);
        lu.factorize().unwrap();
        let mut x = b;
        lu.solve(&mut x);
        for i in 0..4 {
            let ax: f64 = (0..4).map(|j| a[i * 4 + j] * x[j]).sum();
            assert!(
                (ax - b[i]).abs() < RESIDUAL_TOLERANCE,
                "row {i}: {ax} vs {}",
                b[i]
            );
        }
    }

    #[test]
    fn reports_a_singular_matrix() {
        let mut lu = Lu::new(2);
        lu.matrix_mut().copy_from_slice(&[1.0, 2.0, 2.0, 4.0]);
        assert_eq!(lu.factorize(), Err(Singular));
    }
}
