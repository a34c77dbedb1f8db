//! Optimality residuals of a candidate answer, computed from the problem data alone.
//!
//! Independent of how the answer was found, so it serves as an oracle in tests and as a
//! cheap health check on the target. Each residual is *relative*: divided by the size of the
//! terms it is made of, so that a problem whose cost is 1e16 and one whose cost is 1 are
//! judged alike.

use crate::problem::Problem;

/// The Karush–Kuhn–Tucker conditions as five worst-case relative residuals: stationarity,
/// primal feasibility (split into the equalities and the inequalities), dual feasibility and
/// complementarity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KktResiduals {
    /// ‖Hx + f + A_eqᵀλ_eq + A_inᵀλ_in‖∞ over max(1, ‖Hx‖∞, ‖f‖∞, ‖A_eqᵀλ_eq‖∞, ‖A_inᵀλ_in‖∞).
    pub stationarity: f64,
    /// max_i |a_i x − b_i| / (1 + max(|b_i|, Σ_k |a_ik x_k|)) over the equalities.
    pub equality: f64,
    /// max_i max(0, a_i x − b_i) / (1 + max(|b_i|, Σ_k |a_ik x_k|)) over the inequalities.
    pub inequality: f64,
    /// max(0, −min_i λ_in,i) / (1 + ‖λ_in‖∞).
    pub dual: f64,
    /// max_i |λ_i (a_i x − b_i)| / (1 + |λ_i| (1 + max(|b_i|, Σ_k |a_ik x_k|))).
    pub complementarity: f64,
}

impl KktResiduals {
    /// The largest of the five residuals.
    #[must_use]
    pub fn worst(&self) -> f64 {
        self.stationarity
            .max(self.equality)
            .max(self.inequality)
            .max(self.dual)
            .max(self.complementarity)
    }

    /// Evaluates the residuals of `(x, λ_eq, λ_in)` for `problem`.
    #[must_use]
    pub fn evaluate<const N: usize, const ME: usize, const MI: usize>(
        problem: &Problem<N, ME, MI>,
        x: &[f64; N],
        eq_multipliers: &[f64; ME],
        ineq_multipliers: &[f64; MI],
    ) -> Self {
        let mut gradient = [0.0; N];
        let mut hx_norm = 0.0_f64;
        for (g, (h_row, f)) in gradient
            .iter_mut()
            .zip(problem.hessian.iter().zip(&problem.linear))
        {
            let hx: f64 = h_row.iter().zip(x).map(|(h, xj)| h * xj).sum();
            hx_norm = hx_norm.max(libm::fabs(hx));
            *g = f + hx;
        }
        let f_norm = problem
            .linear
            .iter()
            .fold(0.0_f64, |acc, f| acc.max(libm::fabs(*f)));
        let mut residuals = Self::default();
        let mut eq_term = [0.0; N];
        for ((row, b), lambda) in problem
            .eq_matrix
            .iter()
            .zip(&problem.eq_rhs)
            .zip(eq_multipliers)
        {
            let (value, size) = row_value(row, x, *b);
            residuals.equality = residuals.equality.max(libm::fabs(value - b) / (1.0 + size));
            for (t, a) in eq_term.iter_mut().zip(row) {
                *t += a * lambda;
            }
        }
        let mut in_term = [0.0; N];
        let lambda_norm = ineq_multipliers
            .iter()
            .fold(0.0_f64, |acc, l| acc.max(libm::fabs(*l)));
        for ((row, b), lambda) in problem
            .ineq_matrix
            .iter()
            .zip(&problem.ineq_rhs)
            .zip(ineq_multipliers)
        {
            let (value, size) = row_value(row, x, *b);
            let slack = value - b;
            residuals.inequality = residuals.inequality.max(slack / (1.0 + size));
            residuals.dual = residuals.dual.max(-lambda / (1.0 + lambda_norm));
            let complementarity =
                libm::fabs(lambda * slack) / (1.0 + libm::fabs(*lambda) * (1.0 + size));
            residuals.complementarity = residuals.complementarity.max(complementarity);
            for (t, a) in in_term.iter_mut().zip(row) {
                *t += a * lambda;
            }
        }
        let mut scale = 1.0_f64.max(hx_norm).max(f_norm);
        let mut worst = 0.0_f64;
        for ((g, e), i) in gradient.iter().zip(&eq_term).zip(&in_term) {
            scale = scale.max(libm::fabs(*e)).max(libm::fabs(*i));
            worst = worst.max(libm::fabs(g + e + i));
        }
        residuals.stationarity = worst / scale;
        residuals
    }
}

/// a·x and the size it is judged against: max(|b|, Σ|a_k x_k|).
fn row_value<const N: usize>(row: &[f64; N], x: &[f64; N], b: f64) -> (f64, f64) {
    let mut value = 0.0;
    let mut size = 0.0;
    for (a, xk) in row.iter().zip(x) {
        value += a * xk;
        size += libm::fabs(a * xk);
    }
    (value, libm::fabs(b).max(size))
}
