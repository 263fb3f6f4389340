//! The coefficients of RODAS4 (E. Hairer and G. Wanner, *Solving Ordinary
//! Differential Equations II*, 2nd ed., Springer 1996: the method RODAS
//! constructed in §VI.4, in the implementation form of §IV.7, Eq. 7.4'; the
//! digits are those the authors publish with their code `rodas.f`,
//! coefficient set 1).
//!
//! A Rosenbrock method with `s` stages in the form without matrix-vector
//! products (HW II, §IV.7, Eq. 7.4'), for `y' = f(t, y)`, `J = ∂f/∂y(t₀, y₀)`,
//! `f_t = ∂f/∂t(t₀, y₀)`:
//!
//! ```text
//! (I/(hγ) − J) u_i = f(t₀ + α_i h, y₀ + Σ_{j<i} a_ij u_j) + Σ_{j<i} (c_ij/h) u_j + γ_i h f_t
//! y₁ = y₀ + Σ_i m_i u_i
//! ```
//!
//! It is the classical form `(I − hγJ) k_i = h f(…) + hJ Σ γ_ij k_j` after the
//! change of variables `u_i = Σ_j γ_ij k_j` (Γ = (γ_ij) lower triangular with
//! γ on the diagonal): `(a_ij) = (α_ij) Γ⁻¹`, `(c_ij) = diag(1/γ) − Γ⁻¹`,
//! `(m_i) = (b_i) Γ⁻¹`, `α_i = Σ_j α_ij`, `γ_i = Σ_j γ_ij`.
//!
//! RODAS4 has `s = 6`, `γ = 1/4`, order 4, and is L-stable and stiffly
//! accurate: stages 5 and 6 are evaluated at `t₀ + h`, stage 6's argument is
//! `y₀ + Σ_{j≤4} a_5j u_j + u₅`, an order-3 solution `ŷ₁`, and
//! `y₁ = ŷ₁ + u₆`, so `m = (a₅₁, a₅₂, a₅₃, a₅₄, 1, 1)` and the error
//! estimate is `y₁ − ŷ₁ = u₆`. The unit test below checks the order
//! conditions of HW II Table IV.7.1 (order 4 for `m`, order 3 for the
//! embedded `m̂`) and `R(∞) = 0` from these digits to 1e-12, so a digit
//! mistyped among the first eleven or so significant figures fails it.
//!
//! Dense output (HW II §VI.4, the continuous extension of RODAS, order 3):
//! with `s = (t − t₀)/h`,
//!
//! ```text
//! y(t₀ + s h) = (1 − s) y₀ + s (y₁ + (1 − s)(w₁ + s w₂)),
//! w₁ = Σ_{j≤5} d_1j u_j,  w₂ = Σ_{j≤5} d_2j u_j.
//! ```

/// Number of stages.
pub(crate) const STAGES: usize = 6;

/// The diagonal `γ` of Γ.
pub(crate) const GAMMA: f64 = 0.25;

/// `α_i`: stage `i` is evaluated at `t₀ + α_i h`.
pub(crate) const ALPHA: [f64; STAGES] = [0.0, 0.386, 0.21, 0.63, 1.0, 1.0];

/// `γ_i = Σ_j γ_ij`: the coefficient of `h f_t` in stage `i`.
pub(crate) const GAMMA_SUM: [f64; STAGES] = [0.25, -0.1043, 0.1035, -0.0362, 0.0, 0.0];

/// `a_ij` (row `i`, `j < i`): stage `i`'s argument is `y₀ + Σ a_ij u_j`.
/// Row 6 is row 5 with `a_65 = 1` (stiff accuracy).
pub(crate) const A: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [1.544, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        0.946_678_528_081_582_6,
        0.255_701_169_898_328_4,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.314_825_187_068_521,
        2.896_124_015_972_201,
        0.998_641_913_997_781_7,
        0.0,
        0.0,
        0.0,
    ],
    [A5[0], A5[1], A5[2], A5[3], 0.0, 0.0],
    [A5[0], A5[1], A5[2], A5[3], 1.0, 0.0],
];

/// `a_51..a_54`, shared by stages 5 and 6 and the weights `m`.
const A5: [f64; 4] = [
    1.221_224_509_226_641,
    6.019_134_481_288_629,
    12.537_083_329_320_87,
    -0.687_886_036_105_895,
];

/// `c_ij` (row `i`, `j < i`): stage `i`'s right-hand side gets `Σ (c_ij/h) u_j`.
pub(crate) const C: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [-5.6688, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        -2.430_093_356_833_875,
        -0.206_359_915_709_191_5,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -0.107_352_905_815_137_5,
        -9.594_562_251_023_355,
        -20.470_286_148_096_16,
        0.0,
        0.0,
        0.0,
    ],
    [
        7.496_443_313_967_647,
        -10.246_804_314_643_52,
        -33.999_903_528_199_05,
        11.708_908_932_061_6,
        0.0,
        0.0,
    ],
    [
        8.083_246_795_921_522,
        -7.981_132_988_064_893,
        -31.521_594_328_743_71,
        16.319_305_431_231_36,
        -6.058_818_238_834_054,
        0.0,
    ],
];

/// `m_i`: `y₁ = y₀ + Σ m_i u_i` (row 6 of `A` plus `u₆`).
pub(crate) const M: [f64; STAGES] = [A5[0], A5[1], A5[2], A5[3], 1.0, 1.0];

/// `d_1j`, `d_2j` of the dense output (`u₆` does not enter it).
pub(crate) const DENSE: [[f64; STAGES - 1]; 2] = [
    [
        10.126_235_083_445_86,
        -7.487_995_877_610_167,
        -34.800_918_615_557_55,
        -7.992_771_707_568_823,
        1.025_137_723_295_662,
    ],
    [
        -0.676_280_339_280_125_3,
        6.087_714_651_680_015,
        16.430_843_208_924_78,
        24.767_225_114_183_86,
        -6.594_389_125_716_872,
    ],
];

#[cfg(test)]
mod tests {
    // Index notation, as in the formulas of HW II.
    #![allow(clippy::needless_range_loop)]

    use super::*;

    /// The digits are published to 16 significant figures and the
    /// conditions combine coefficients up to about 40 in size, so they hold
    /// to some hundred ulps, not exactly.
    const ORDER_CONDITION_TOLERANCE: f64 = 1e-12;

    type Matrix = [[f64; STAGES]; STAGES];

    /// Γ from the transformed coefficients: `Γ⁻¹ = diag(1/γ) − C`, inverted
    /// by forward substitution (lower triangular).
    fn gamma_matrix() -> Matrix {
        let mut inverse = [[0.0; STAGES]; STAGES];
        for i in 0..STAGES {
            for j in 0..STAGES {
                inverse[i][j] = if i == j { 1.0 / GAMMA } else { -C[i][j] };
            }
        }
        let mut gamma = [[0.0; STAGES]; STAGES];
        for col in 0..STAGES {
            for i in 0..STAGES {
                let unit = if i == col { 1.0 } else { 0.0 };
                let sum: f64 = (0..i).map(|k| inverse[i][k] * gamma[k][col]).sum();
                gamma[i][col] = (unit - sum) / inverse[i][i];
            }
        }
        gamma
    }

    fn times(a: &Matrix, b: &Matrix) -> Matrix {
        let mut out = [[0.0; STAGES]; STAGES];
        for i in 0..STAGES {
            for j in 0..STAGES {
                out[i][j] = (0..STAGES).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        out
    }

    fn row_times(v: &[f64; STAGES], a: &Matrix) -> [f64; STAGES] {
        std::array::from_fn(|j| (0..STAGES).map(|k| v[k] * a[k][j]).sum())
    }

    fn matrix_times(a: &Matrix, v: &[f64; STAGES]) -> [f64; STAGES] {
        std::array::from_fn(|i| (0..STAGES).map(|k| a[i][k] * v[k]).sum())
    }

    fn dot(a: &[f64; STAGES], b: &[f64; STAGES]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// The residuals of the order conditions of HW II Table IV.7.1 up to
    /// `order` for weights `b`, with `β_ij = α_ij + γ_ij` (`j < i`) and
    /// `β'_i = Σ_{j<i} β_ij`.
    fn residuals(weights: &[f64; STAGES], order: usize) -> Vec<f64> {
        let gamma = gamma_matrix();
        let alpha = times(&A, &gamma);
        let b = row_times(weights, &gamma);
        let mut beta = [[0.0; STAGES]; STAGES];
        for i in 0..STAGES {
            for j in 0..i {
                beta[i][j] = alpha[i][j] + gamma[i][j];
            }
        }
        let ones = [1.0; STAGES];
        let a: [f64; STAGES] = matrix_times(&alpha, &ones);
        let beta1 = matrix_times(&beta, &ones);
        let a2 = std::array::from_fn(|i| a[i] * a[i]);
        let a3 = std::array::from_fn(|i| a[i] * a[i] * a[i]);
        let g = GAMMA;
        let mut out = vec![dot(&b, &ones) - 1.0, dot(&b, &beta1) - (0.5 - g)];
        if order >= 3 {
            out.push(dot(&b, &a2) - 1.0 / 3.0);
            out.push(dot(&b, &matrix_times(&beta, &beta1)) - (1.0 / 6.0 - g + g * g));
        }
        if order >= 4 {
            let a_alpha_beta1 = matrix_times(&alpha, &beta1);
            let bent = std::array::from_fn(|i| a[i] * a_alpha_beta1[i]);
            let beta_beta1 = matrix_times(&beta, &beta1);
            out.push(dot(&b, &a3) - 0.25);
            out.push(dot(&b, &bent) - (0.125 - g / 3.0));
            out.push(dot(&b, &matrix_times(&beta, &a2)) - (1.0 / 12.0 - g / 3.0));
            out.push(
                dot(&b, &matrix_times(&beta, &beta_beta1))
                    - (1.0 / 24.0 - 0.5 * g + 1.5 * g * g - g * g * g),
            );
        }
        // The tabulated α_i and γ_i must be the row sums of (α_ij) and Γ.
        let gamma_rows = matrix_times(&gamma, &ones);
        for i in 0..STAGES {
            out.push(a[i] - ALPHA[i]);
            out.push(gamma_rows[i] - GAMMA_SUM[i]);
        }
        out
    }

    #[test]
    fn rodas4_has_order_four_with_an_embedded_order_three() {
        for (weights, order) in [(M, 4), (A[STAGES - 1], 3)] {
            for (k, r) in residuals(&weights, order).iter().enumerate() {
                assert!(
                    r.abs() < ORDER_CONDITION_TOLERANCE,
                    "order {order}: condition {k} off by {r:e}"
                );
            }
        }
    }

    /// `R(∞) = 1 − bᵀ B⁻¹ 𝟙` with `B = (α_ij + γ_ij)` (HW II, Eq. IV.7.14
    /// at `z → −∞`); zero for an L-stable method.
    #[test]
    fn rodas4_stability_function_vanishes_at_infinity() {
        let gamma = gamma_matrix();
        let alpha = times(&A, &gamma);
        let b = row_times(&M, &gamma);
        let mut full = [[0.0; STAGES]; STAGES];
        for i in 0..STAGES {
            for j in 0..=i {
                full[i][j] = alpha[i][j] + gamma[i][j];
            }
        }
        let mut x = [0.0; STAGES];
        for i in 0..STAGES {
            let sum: f64 = (0..i).map(|k| full[i][k] * x[k]).sum();
            x[i] = (1.0 - sum) / full[i][i];
        }
        let r_infinity = 1.0 - dot(&b, &x);
        assert!(
            r_infinity.abs() < ORDER_CONDITION_TOLERANCE,
            "R(∞) = {r_infinity:e}"
        );
    }
}
