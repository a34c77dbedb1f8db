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
        match first_asymmetry(self.hessian.as_flattened(), N, symmetry_tolerance) {
            Some((row, col)) => Err(InvalidInput::AsymmetricHessian { row, col }),
            None => Ok(()),
        }
    }

    fn all_finite(&self) -> bool {
        let sum = zero_weighted_sum(self.hessian.as_flattened())
            + zero_weighted_sum(self.eq_matrix.as_flattened())
            + zero_weighted_sum(self.ineq_matrix.as_flattened())
            + zero_weighted_sum(&self.linear)
            + zero_weighted_sum(&self.eq_rhs)
            + zero_weighted_sum(&self.ineq_rhs);
        sum == 0.0
    }

    fn find_non_finite(&self) -> Result<(), InvalidInput> {
        check(self.hessian.as_flattened(), N, Field::Hessian)?;
        check(&self.linear, 1, Field::Linear)?;
        check(self.eq_matrix.as_flattened(), N, Field::EqMatrix)?;
        check(&self.eq_rhs, 1, Field::EqRhs)?;
        check(self.ineq_matrix.as_flattened(), N, Field::IneqMatrix)?;
        check(&self.ineq_rhs, 1, Field::IneqRhs)
    }
}

// The checks below run over the data as flat slices, out of line: the same loops for every
// problem size, and, on the firmware, loops rather than the ~300 unrolled comparisons the
// fixed-size arrays invite (7 KiB of flash for a check that runs once a tick).

/// Σ 0·v: 0 for finite entries, NaN if any entry is NaN or infinite.
#[inline(never)]
fn zero_weighted_sum(values: &[f64]) -> f64 {
    values.iter().map(|v| v * 0.0).sum()
}

/// The first non-finite entry of a row-major `values` with `columns` entries a row, by row
/// and column.
#[inline(never)]
fn check(values: &[f64], columns: usize, field: Field) -> Result<(), InvalidInput> {
    let Some(index) = values.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    let (row, col) = (
        index.checked_div(columns).unwrap_or(0),
        index.checked_rem(columns).unwrap_or(0),
    );
    Err(InvalidInput::NonFinite { field, row, col })
}

/// The first pair above the diagonal of the row-major `n × n` `hessian` that is not
/// symmetric to `tolerance`, by row and column.
#[inline(never)]
fn first_asymmetry(hessian: &[f64], n: usize, tolerance: f64) -> Option<(usize, usize)> {
    for row in 0..n {
        for col in (row + 1)..n {
            let upper = hessian.get(row * n + col)?;
            let lower = hessian.get(col * n + row)?;
            if !symmetric_within(*upper, *lower, tolerance) {
                return Some((row, col));
            }
        }
    }
    None
}

/// The symmetry rule for a pair `H[i][j]`, `H[j][i]`: equal to `tolerance` relative (false for
/// NaN). One definition for `validate` and for the solver's set-up, which must agree on it.
pub(crate) fn symmetric_within(upper: f64, lower: f64, tolerance: f64) -> bool {
    libm::fabs(upper - lower) <= tolerance * (libm::fabs(upper) + libm::fabs(lower))
}
