//! The iteration matrix `I/(hγ) − J` of a Rosenbrock step, factorized and
//! solved in the reduced form that a mechanical system's structure allows.
//!
//! With `y = [q, v, w, e]`, where `q' = v` exactly (`k` coordinates and
//! their rates: [`StiffSystem::second_order_coordinates`]), `w` the other
//! states and `e` the `m` quadratures ([`StiffSystem::quadrature_states`]:
//! nothing depends on them, so their columns of `J` are zero), a system
//! `(I/(hγ) − J) u = b` splits. Writing `R` for the rows and columns of
//! `v` and `w` (`r = n − k − m` of them) and `D = 1/(hγ)`:
//!
//! ```text
//! q rows:  D u_q − u_v = b_q                       ⇒ u_q = hγ (b_q + u_v)
//! R rows:  (D I − J_RR − hγ J_Rq P) u_R = b_R + hγ J_Rq b_q
//! e rows:  D u_e − J_e· u = b_e                    ⇒ u_e = hγ (b_e + J_e· u)
//! ```
//!
//! with `P` the selection of `u_v` from `u_R`. Only the `r × r` matrix of
//! the `R` rows is factorized: for the landing plant (`n = 2k + 4`,
//! `r = k + 2`) a quarter of the full matrix's size and an eighth of its
//! LU's work, and each solve costs `r² + r k + m n` instead of `n²`. With
//! `k = m = 0` it is the full matrix.

use super::lu::{Lu, Singular};
use super::StiffSystem;
use crate::dense::dot;

/// The factorized iteration matrix and its system's structure.
#[derive(Clone, Debug)]
pub(crate) struct IterationMatrix {
    /// `n`, the states.
    n: usize,
    /// `k`: `y'[..k] = y[k..2k]`.
    coordinates: usize,
    /// `m`: the last `m` states are quadratures.
    quadratures: usize,
    /// `hγ` of the factorization.
    h_gamma: f64,
    /// `D I − J_RR − hγ J_Rq P`, factorized.
    lu: Lu,
    /// `b_R + hγ J_Rq b_q`, then `u_R`.
    reduced: Vec<f64>,
}

impl IterationMatrix {
    /// Room for a system of `n` states (no structure until
    /// [`IterationMatrix::adopt_structure`]).
    pub(crate) fn new(n: usize) -> Self {
        IterationMatrix {
            n,
            coordinates: 0,
            quadratures: 0,
            h_gamma: 1.0,
            lu: Lu::new(n),
            reduced: vec![0.0; n],
        }
    }

    /// Reads the system's structure (once per advance; no allocation).
    ///
    /// # Panics
    ///
    /// If the declared coordinates and quadratures do not fit in `n`
    /// (`2k + m > n`).
    pub(crate) fn adopt_structure<S: StiffSystem>(&mut self, system: &S) {
        let (k, m) = (
            system.second_order_coordinates(),
            system.quadrature_states(),
        );
        assert!(
            2 * k + m <= self.n,
            "{k} second-order coordinates and {m} quadratures do not fit in {} states",
            self.n
        );
        self.coordinates = k;
        self.quadratures = m;
        self.lu.set_size(self.n - k - m);
    }

    /// Factorizes `I/(hγ) − J` for the row-major `n × n` Jacobian `jacobian`.
    pub(crate) fn factorize(&mut self, jacobian: &[f64], h_gamma: f64) -> Result<(), Singular> {
        let (n, k) = (self.n, self.coordinates);
        let r = n - k - self.quadratures;
        self.h_gamma = h_gamma;
        let diagonal = 1.0 / h_gamma;
        let matrix = self.lu.matrix_mut();
        for i in 0..r {
            let row = &jacobian[(k + i) * n..(k + i + 1) * n];
            let out = &mut matrix[i * r..(i + 1) * r];
            for (o, j) in out.iter_mut().zip(&row[k..k + r]) {
                *o = -j;
            }
            for (o, j) in out[..k].iter_mut().zip(&row[..k]) {
                *o -= h_gamma * j;
            }
            out[i] += diagonal;
        }
        self.lu.factorize()
    }

    /// Overwrites `b` with `(I/(hγ) − J)⁻¹ b`, after a successful
    /// [`IterationMatrix::factorize`] with the same `jacobian`.
    pub(crate) fn solve(&mut self, jacobian: &[f64], b: &mut [f64]) {
        let (n, k, m) = (self.n, self.coordinates, self.quadratures);
        let r = n - k - m;
        let h_gamma = self.h_gamma;
        let reduced = &mut self.reduced[..r];
        for (i, w) in reduced.iter_mut().enumerate() {
            let row = &jacobian[(k + i) * n..(k + i) * n + k];
            *w = b[k + i] + h_gamma * dot(row, &b[..k]);
        }
        self.lu.solve(reduced);
        for i in 0..k {
            b[i] = h_gamma * (b[i] + reduced[i]);
        }
        b[k..k + r].copy_from_slice(reduced);
        for i in n - m..n {
            let row = &jacobian[i * n..i * n + (n - m)];
            b[i] = h_gamma * (b[i] + dot(row, &b[..n - m]));
        }
    }
}
