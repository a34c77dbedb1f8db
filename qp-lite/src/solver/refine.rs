//! Stage 5 of a solve: one Newton step on the optimality conditions of the final active set
//! against the unfactored data, the optimality check, and the answer in the caller's units.
//!
//! Owns the refinement and dual tolerances and the unscaling, with its overflow check of a
//! `Solved` answer. Does not own the violation scan the check falls back on, nor what a pass
//! does when the check fails (both in `iterate.rs`).

use super::{Row, Solution, Solver};
use crate::kernels::{abs_sum, axpy, dot};
use crate::problem::Problem;
use crate::status::{NumericalFault, Status};

/// An active multiplier above −DUAL_TOLERANCE·(1 + max|u|) counts as non-negative.
const DUAL_TOLERANCE: f64 = 1e-12;

/// A refinement step larger than this fraction of 1 + ‖x̃‖ means the iterate was wrong by
/// that much; two in a row, that the factors cannot resolve the problem.
const REFINEMENT_TOLERANCE: f64 = 1e-6;

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// Recomputes x and the multipliers from the final active set alone, against the
    /// unfactored data: one Newton step on the (linear) optimality conditions of the
    /// equality-constrained problem on that set. It discards the round-off accumulated along
    /// the path (long warm-start detours in particular) and refines the rest.
    ///
    /// With g = H̄x + f̄ − Nu and p = Nᵀx − c, the correction solves H̄Δx − NΔu = −g,
    /// NᵀΔx = −p; with JᵀN = [R; 0], H̄⁻¹ = JJᵀ and t = Jᵀg that is Δx = J₁α − J₂t₂,
    /// Δu = R⁻¹(α + t₁) where Rᵀα = −p, as in [`Self::solve_on_active_set`]. (Written as
    /// Δx = −JJᵀg + J₁w instead, the active directions get −J₁t₁ and then +J₁t₁ back
    /// inside J₁w: when g is round-off of a large f̄, that cancellation swallows p.)
    pub(super) fn refine_on_active_set(&mut self, problem: &Problem<N, ME, MI>) {
        let q = self.active_count();
        // g = H̄x̃ + f̄ − Nu, with the augmentation as ρÑᵀ(Ñx̃ − c̃): formed as ρÑᵀÑx̃ and
        // −ρÑᵀc̃ apart (inside H̄ and f̄), the two cancel on the equalities and leave
        // round-off of ρ‖Ñ‖²‖x̃‖, which is all a refinement could then resolve.
        let mut residual = [0.0; N];
        for ((r, f), d) in residual
            .iter_mut()
            .zip(&problem.linear)
            .zip(&self.col_scale)
        {
            *r = f * d;
        }
        let mut unscaled_x = [0.0; N];
        for ((u, x), d) in unscaled_x.iter_mut().zip(&self.x).zip(&self.col_scale) {
            *u = x * d;
        }
        for (row, (h_row, scale)) in problem.hessian.iter().zip(&self.col_scale).enumerate() {
            residual[row] += scale * dot(h_row, &unscaled_x);
        }
        for (normal, bound) in self.eq_normal.iter().zip(&self.eq_bound) {
            let weight = self.rho * (dot(normal, &self.x) - bound);
            axpy(&mut residual, weight, normal);
        }
        for position in 0..q {
            if let Some((normal, _)) = self.normal_ref(self.active[position]) {
                axpy(&mut residual, -self.u[position], normal);
            }
        }
        // t = Jᵀg and the active rows' residuals c − nᵀx̃ are independent of one another;
        // only the triangular solves are chains.
        let mut t = [0.0; N];
        for (t_c, column) in t.iter_mut().zip(&self.j) {
            *t_c = dot(column, &residual);
        }
        let mut alpha = [0.0; N];
        for position in 0..q {
            if let Some((normal, bound)) = self.normal_ref(self.active[position]) {
                alpha[position] = bound - dot(normal, &self.x);
            }
        }
        for position in 0..q {
            let mut value = alpha[position];
            for earlier in 0..position {
                value -= self.r[position][earlier] * alpha[earlier];
            }
            alpha[position] = value * self.r_inverse_diagonal[position];
        }
        // The weights of J's columns: α on the active ones, −t₂ on the rest.
        let mut weight = [0.0; N];
        for (position, (w, t_c)) in weight.iter_mut().zip(&t).enumerate() {
            *w = if position < q { alpha[position] } else { -t_c };
        }
        let mut dx = [0.0; N];
        for (w, column) in weight.iter().zip(&self.j) {
            axpy(&mut dx, *w, column);
        }
        for position in (0..q).rev() {
            let mut value = alpha[position] + t[position];
            for later in (position + 1)..q {
                value -= self.r[later][position] * self.dual_step[later];
            }
            self.dual_step[position] = value * self.r_inverse_diagonal[position];
        }
        for k in 0..N {
            self.x[k] += dx[k];
        }
        self.refine_step = fpu_sqrt::sqrt(dot(&dx, &dx));
        self.refined_size = abs_sum(&self.x);
        for position in 0..q {
            self.u[position] += self.dual_step[position];
        }
    }

    /// Whether the last refinement step was small beside x̃: at most `REFINEMENT_TOLERANCE`
    /// of 1 + ‖x̃‖₁ (it is round-off, about 1e-15 of it, on any problem the factors resolve).
    /// An overflowed step (∞, NaN) is not settled.
    pub(super) fn refinement_settled(&self) -> bool {
        self.refine_step <= REFINEMENT_TOLERANCE * (1.0 + self.refined_size)
    }

    /// Dual feasibility (active inequality multipliers non-negative, to round-off) and primal
    /// feasibility (no inactive inequality violated beyond tolerance).
    pub(super) fn is_optimal(&self) -> bool {
        let (first, q) = (self.equality_count(), self.active_count());
        let largest = self.u[..q]
            .iter()
            .fold(0.0_f64, |m, u| m.max(libm::fabs(*u)));
        let dual_ok = self.u[first..q]
            .iter()
            .all(|u| *u >= -DUAL_TOLERANCE * (1.0 + largest));
        if !dual_ok {
            return false;
        }
        // The last scan found every inactive slack at least `scan_margin` clear of its
        // threshold, and refinement moved each slack by at most ‖n_i‖‖Δx‖: when that is
        // well inside the margin no row can have become violated, and the scan is skipped.
        if self.in_norm_max * self.refine_step < 0.5 * self.scan_margin {
            return true;
        }
        self.most_violated().is_none()
    }

    pub(super) fn unscaled_solution(
        &self,
        problem: &Problem<N, ME, MI>,
        status: Status,
    ) -> Solution<N, ME, MI> {
        let mut solution = Solution::failed(status);
        for ((x, scaled), scale) in solution.x.iter_mut().zip(&self.x).zip(&self.col_scale) {
            *x = scaled * scale;
        }
        for (position, row) in self.active.iter().take(self.active_count()).enumerate() {
            let multiplier = self.u[position];
            match *row {
                Row::Equality(index) => {
                    if let (Some(out), Some(scale)) = (
                        solution.eq_multipliers.get_mut(index),
                        self.eq_scale.get(index),
                    ) {
                        *out = multiplier * scale;
                    }
                }
                Row::Inequality(index) => {
                    if let (Some(out), Some(scale)) = (
                        solution.ineq_multipliers.get_mut(index),
                        self.in_scale.get(index),
                    ) {
                        *out = multiplier * scale;
                    }
                    // Cannot fail: index < MI by construction.
                    let _ = solution.active_set.insert(index);
                }
            }
        }
        // Out of line, as is the stop that sets it: the solve compiles to one large function,
        // whose hot loops lost instructions to register pressure when these were inline.
        if self.pending.is_some() {
            self.report_pending(&mut solution.ineq_multipliers);
        }
        solution.iterations = self.iterations;
        // An answer finite in the scaled units can overflow in the caller's (a multiplier
        // times a huge row scale, say); `Solved` promises finite numbers. 0·v is NaN exactly
        // when v is not finite.
        if status == Status::Solved {
            let values = solution
                .x
                .iter()
                .chain(&solution.eq_multipliers)
                .chain(&solution.ineq_multipliers);
            if values.fold(0.0, |probe, v| probe + v * 0.0) != 0.0 {
                solution.status = Status::NumericalError(NumericalFault::AnswerOverflow);
            }
        }
        solution.objective = problem.objective(&solution.x);
        solution
    }

    /// Writes the pending row's multiplier (in the caller's units) into `out`.
    #[cold]
    #[inline(never)]
    fn report_pending(&self, out: &mut [f64; MI]) {
        if let Some((row, multiplier)) = self.pending {
            if let (Some(out), Some(scale)) = (out.get_mut(row), self.in_scale.get(row)) {
                *out = multiplier * scale;
            }
        }
    }
}
