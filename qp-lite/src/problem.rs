//! The problem data qp-lite solves, in the dense fixed-size form the caller fills in.
//!
//! This module owns the data layout and its validation; it knows nothing of the algorithm.

use crate::kernels::dot;
use crate::status::{Field, InvalidInput};

/// A strictly convex quadratic program with `N` variables, `ME` equality rows and `MI`
/// inequality rows:
///
/// ```text
/// minimise    ½ xᵀ H x + fᵀ x
/// subject to  A_eq x  = b_eq      (ME rows)
///             A_in x ≤ b_in      (MI rows)
/// ```
///
/// `H` must be symmetric and positive definite on the null space of `A_eq` (it may be only
/// positive *semi*-definite on the whole space). Matrices are row-major: `ineq_matrix[i]` is
/// the i-th constraint row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Problem<const N: usize, const ME: usize, const MI: usize> {
    /// H, symmetric, row-major.
    pub hessian: [[f64; N]; N],
    /// f, the linear cost term.
    pub linear: [f64; N],
    /// A_eq, one row per equality.
    pub eq_matrix: [[f64; N]; ME],
    /// b_eq.
    pub eq_rhs: [f64; ME],
    /// A_in, one row per inequality.
    pub ineq_matrix: [[f64; N]; MI],
    /// b_in.
    pub ineq_rhs: [f64; MI],
}

impl<const N: usize, const ME: usize, const MI: usize> Default for Problem<N, ME, MI> {
    fn default() -> Self {
        Self::zeroed()
    }
}

impl<const N: usize, const ME: usize, const MI: usize> Problem<N, ME, MI> {
    /// All data zero: the caller overwrites what it needs (a zero Hessian is not solvable).
    #[must_use]
    pub const fn zeroed() -> Self {
        Self {
            hessian: [[0.0; N]; N],
            linear: [0.0; N],
            eq_matrix: [[0.0; N]; ME],
            eq_rhs: [0.0; ME],
            ineq_matrix: [[0.0; N]; MI],
            ineq_rhs: [0.0; MI],
        }
    }

    /// ½ xᵀ H x + fᵀ x.
    #[must_use]
    pub fn objective(&self, x: &[f64; N]) -> f64 {
        let mut value = 0.0;
        for ((h_row, f_i), x_i) in self.hessian.iter().zip(&self.linear).zip(x) {
            value += x_i * (0.5 * dot(h_row, x) + f_i);
        }
        value
    }

    /// Checks that every number is finite and that H is symmetric to `symmetry_tolerance`
    /// (relative). Returns the first offending entry.
    pub fn validate(&self, symmetry_tolerance: f64) -> Result<(), InvalidInput> {
        // Fast path: 0·v is NaN exactly when v is NaN or infinite, and the sum of those is
        // NaN when any is. Only then search for the entry to name.
        if !self.all_finite() {
            self.find_non_finite()?;
        }
        for row in 0..N {
            for col in (row + 1)..N {
                let upper = self.hessian[row][col];
                let lower = self.hessian[col][row];
                if !symmetric_within(upper, lower, symmetry_tolerance) {
                    return Err(InvalidInput::AsymmetricHessian { row, col });
                }
            }
        }
        Ok(())
    }

    fn all_finite(&self) -> bool {
        let rows = self
            .hessian
            .iter()
            .chain(&self.eq_matrix)
            .chain(&self.ineq_matrix);
        let mut sum = 0.0;
        for row in rows {
            sum += row.iter().map(|v| v * 0.0).sum::<f64>();
        }
        let vectors = self.linear.iter().chain(&self.eq_rhs).chain(&self.ineq_rhs);
        sum += vectors.map(|v| v * 0.0).sum::<f64>();
        sum == 0.0
    }

    fn find_non_finite(&self) -> Result<(), InvalidInput> {
        check_matrix(&self.hessian, Field::Hessian)?;
        check_vector(&self.linear, Field::Linear)?;
        check_matrix(&self.eq_matrix, Field::EqMatrix)?;
        check_vector(&self.eq_rhs, Field::EqRhs)?;
        check_matrix(&self.ineq_matrix, Field::IneqMatrix)?;
        check_vector(&self.ineq_rhs, Field::IneqRhs)
    }
}

fn check_vector<const M: usize>(values: &[f64; M], field: Field) -> Result<(), InvalidInput> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(row) => Err(InvalidInput::NonFinite { field, row, col: 0 }),
        None => Ok(()),
    }
}

fn check_matrix<const R: usize, const C: usize>(
    values: &[[f64; C]; R],
    field: Field,
) -> Result<(), InvalidInput> {
    for (row, entries) in values.iter().enumerate() {
        if let Some(col) = entries.iter().position(|v| !v.is_finite()) {
            return Err(InvalidInput::NonFinite { field, row, col });
        }
    }
    Ok(())
}

/// The symmetry rule for a pair `H[i][j]`, `H[j][i]`: equal to `tolerance` relative (false for
/// NaN). One definition for `validate` and for the solver's set-up, which must agree on it.
pub(crate) fn symmetric_within(upper: f64, lower: f64, tolerance: f64) -> bool {
    libm::fabs(upper - lower) <= tolerance * (libm::fabs(upper) + libm::fabs(lower))
}
