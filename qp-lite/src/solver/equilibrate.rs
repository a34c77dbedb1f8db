//! Stage 1 of a solve: the problem copied into Goldfarb–Idnani form `nᵀx̃ ≥ c`, with the
//! variables scaled by D = diag(1/√H_jj), each row scaled to unit norm, and the inequalities'
//! feasibility thresholds carried into the scaled units.
//!
//! Owns the column and row scales, the scaled normals and bounds, the thresholds, and naming
//! the scaled datum that overflowed when a set-up probe trips. Does not own the Hessian (its
//! augmentation and elimination are in `hessian.rs`) nor the way back to the caller's units
//! (`refine.rs`).

use super::Solver;
use crate::kernels::dot;
use crate::problem::Problem;
use crate::status::{Field, NumericalFault};

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// Copies the data into Goldfarb–Idnani form, with equilibration. False if a row norm or
    /// bound came out non-finite (so the data holds NaN or infinity).
    pub(super) fn load_scaled(&mut self, problem: &Problem<N, ME, MI>) -> bool {
        let equilibrate = self.settings.equilibrate;
        // Branch-free over the columns (so it vectorises and the scales are stored as
        // vectors, which the row scaling then loads without a forwarding stall); columns
        // whose Hessian diagonal is not positive are fixed up afterwards.
        let mut scale = [1.0; N];
        let mut unscale = [1.0; N];
        let mut all_positive = true;
        if equilibrate {
            for (col, (s, u)) in scale.iter_mut().zip(&mut unscale).enumerate() {
                let diagonal = problem.hessian[col][col];
                all_positive &= diagonal > 0.0;
                *u = fpu_sqrt::sqrt(diagonal);
                *s = 1.0 / *u;
            }
        }
        if equilibrate && !all_positive {
            for (col, (s, u)) in scale.iter_mut().zip(&mut unscale).enumerate() {
                let diagonal = problem.hessian[col][col];
                if diagonal > 0.0 {
                    continue;
                }
                // A negative diagonal scales to −1, as a positive one to 1: left unscaled,
                // strong negative curvature would dwarf the rest of H̃ and push the weight
                // the augmentation needs beyond what the elimination resolves.
                if diagonal < 0.0 {
                    *u = fpu_sqrt::sqrt(-diagonal);
                    *s = 1.0 / *u;
                    continue;
                }
                let largest = column_max_abs(&problem.eq_matrix, col)
                    .max(column_max_abs(&problem.ineq_matrix, col));
                (*s, *u) = if largest > 0.0 {
                    (1.0 / largest, largest)
                } else {
                    (1.0, 1.0)
                };
            }
        }
        self.col_scale = scale;
        self.col_unscale = unscale;
        self.unscale_max = unscale.iter().fold(0.0, |m: f64, u| m.max(*u));
        let (_, eq_finite) = scale_rows(
            &problem.eq_matrix,
            &problem.eq_rhs,
            &self.col_scale,
            equilibrate,
            &mut self.eq_normal,
            &mut self.eq_bound,
            &mut self.eq_scale,
        );
        let (in_norm_max, in_finite) = scale_rows(
            &problem.ineq_matrix,
            &problem.ineq_rhs,
            &self.col_scale,
            equilibrate,
            &mut self.in_normal,
            &mut self.in_bound,
            &mut self.in_scale,
        );
        self.in_norm_max = in_norm_max;
        // e‖a‖ = ‖n∘D⁻¹‖ ≤ ‖n‖·max D⁻¹, and ‖n‖ ≤ `in_norm_max` (1 when equilibrated).
        let tolerance = self.settings.feasibility_tolerance;
        let widening = tolerance * in_norm_max * self.unscale_max;
        for ((upper, lower), bound) in self
            .in_threshold
            .iter_mut()
            .zip(&mut self.in_threshold_low)
            .zip(&self.in_bound)
        {
            *upper = bound - tolerance * libm::fabs(*bound);
            *lower = *upper - widening;
        }
        eq_finite && in_finite
    }

    /// Which scaled data overflowed, for finite data whose probes tripped: the first row of
    /// A_eq or A_in whose scaled squared norm is infinite, else the first scaled bound that
    /// is, else the first non-finite row of H̄ (as left by the first augmentation) or entry
    /// of f̄.
    #[cold]
    #[inline(never)]
    pub(super) fn find_overflow(&self, problem: &Problem<N, ME, MI>) -> NumericalFault {
        let overflows = |row: &[f64; N]| {
            let mut scaled = [0.0; N];
            for ((s, a), d) in scaled.iter_mut().zip(row).zip(&self.col_scale) {
                *s = a * d;
            }
            !dot(&scaled, &scaled).is_finite()
        };
        let first = |rows: &[[f64; N]]| rows.iter().position(overflows);
        if let Some(row) = first(&problem.eq_matrix) {
            return NumericalFault::Overflow {
                field: Field::EqMatrix,
                row,
            };
        }
        if let Some(row) = first(&problem.ineq_matrix) {
            return NumericalFault::Overflow {
                field: Field::IneqMatrix,
                row,
            };
        }
        if let Some(row) = self.eq_bound.iter().position(|c| !c.is_finite()) {
            return NumericalFault::Overflow {
                field: Field::EqRhs,
                row,
            };
        }
        if let Some(row) = self.in_bound.iter().position(|c| !c.is_finite()) {
            return NumericalFault::Overflow {
                field: Field::IneqRhs,
                row,
            };
        }
        let finite = |row: &[f64; N]| row.iter().all(|v| v.is_finite());
        if let Some(row) = self.elimination.iter().position(|row| !finite(row)) {
            return NumericalFault::Overflow {
                field: Field::Hessian,
                row,
            };
        }
        let row = self.lin.iter().position(|v| !v.is_finite()).unwrap_or(0);
        NumericalFault::Overflow {
            field: Field::Linear,
            row,
        }
    }
}

/// Scales rows to unit norm (after the column scaling) and stores them negated, in the
/// `nᵀx ≥ c` form Goldfarb–Idnani works with. Returns the largest scaled norm and whether
/// every row norm and scaled bound is finite (a NaN or infinite entry makes its row's norm
/// or bound so, and so does an overflow in the scaling).
fn scale_rows<const N: usize, const M: usize>(
    matrix: &[[f64; N]; M],
    rhs: &[f64; M],
    col_scale: &[f64; N],
    equilibrate: bool,
    normal: &mut [[f64; N]; M],
    bound: &mut [f64; M],
    row_scale: &mut [f64; M],
) -> (f64, bool) {
    // Three passes, so the M square roots and divisions are independent of one another and
    // pipeline, instead of each row waiting for its own. The scaled row is formed twice
    // (for its norm, then to store it) rather than stored and read back three times.
    let mut squared = [0.0; M];
    for (row, sq) in matrix.iter().zip(squared.iter_mut()) {
        let mut scaled = [0.0; N];
        for ((n_k, a_k), d_k) in scaled.iter_mut().zip(row).zip(col_scale) {
            *n_k = a_k * d_k;
        }
        *sq = dot(&scaled, &scaled);
    }
    for (e, sq) in row_scale.iter_mut().zip(&squared) {
        *e = if equilibrate && *sq > 0.0 {
            1.0 / fpu_sqrt::sqrt(*sq)
        } else {
            1.0
        };
    }
    let mut largest: f64 = 0.0;
    let mut finite = true;
    for ((((n, row), c), (e, b)), sq) in normal
        .iter_mut()
        .zip(matrix)
        .zip(bound.iter_mut())
        .zip(row_scale.iter().zip(rhs))
        .zip(&squared)
    {
        for ((n_k, a_k), d_k) in n.iter_mut().zip(row).zip(col_scale) {
            *n_k = a_k * d_k * -*e;
        }
        *c = -*e * b;
        largest = largest.max(sq * e * e);
        // The scaled bound, not b: a finite b times a large row scale can overflow.
        finite &= sq.is_finite() && c.is_finite();
    }
    (fpu_sqrt::sqrt(largest), finite)
}

fn column_max_abs<const N: usize, const M: usize>(matrix: &[[f64; N]; M], col: usize) -> f64 {
    matrix
        .iter()
        .filter_map(|row| row.get(col))
        .fold(0.0, |acc: f64, v| acc.max(libm::fabs(*v)))
}
