//! Stage 3 of a solve: the Goldfarb–Idnani dual iterations, and the violation scan that picks
//! the row to add, inside the loop of passes (`run`) that ends every solve.
//!
//! Owns the order of a solve after set-up (block, releases, iterations, refinement, check),
//! the iteration cap, the full and partial steps, and the feasibility test of an inactive row
//! in the caller's units. Does not own the factor updates (`factors.rs`), the warm-start block
//! and its releases (`warm_start.rs`), nor the refinement and the optimality check
//! (`refine.rs`).

use super::{ROUND_OFF, Row, Solver};
use crate::active_set::ActiveSet;
use crate::kernels::{abs_sum, axpy, dot};
use crate::problem::Problem;
use crate::status::{Infeasibility, NumericalFault, Status};

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    pub(super) fn run(
        &mut self,
        problem: &Problem<N, ME, MI>,
        warm_start: Option<&ActiveSet<MI>>,
    ) -> Result<(), Status> {
        // From the block to the end of the releases, x has multipliers that may be
        // negative: stopped there by the cap, the solve falls back to the last dual-feasible
        // point.
        if let Err(status) = self.impose_block(warm_start) {
            return Err(self.settle_if_capped(status));
        }
        // Each pass ends with x and u recomputed from the active set alone, then checked
        // against every condition; a pass can only be wrong after round-off misled it (a
        // badly conditioned warm-start guess), and the next pass starts from the exact point.
        // A pass that changes nothing cannot make the next one differ but by refinement, so
        // two in a row end the solve: the cap bounds the changes, and this bounds the rest.
        let mut idle_passes = 0;
        loop {
            let changes_before = self.iterations;
            if let Err(status) = self.release_negative_multipliers() {
                return Err(self.settle_if_capped(status));
            }
            self.dual_iterations()?;
            self.refine_on_active_set(problem);
            if !self.refinement_settled() {
                // One more Newton step from the refined point: it settles unless round-off
                // dominates the residual itself, and then no answer here can be trusted.
                let first = self.refine_step;
                self.refine_on_active_set(problem);
                if !self.refinement_settled() {
                    return Err(Status::NumericalError(NumericalFault::Inaccurate));
                }
                // `is_optimal` bounds how far the slacks moved since the last scan by the
                // refinement's movement: both steps.
                self.refine_step += first;
            }
            if self.is_optimal() {
                return Ok(());
            }
            if self.iterations == changes_before {
                idle_passes += 1;
                if idle_passes >= 2 {
                    // Optimality fails on something no active-set change addresses (a NaN
                    // from overflow in the multipliers, say).
                    return Err(Status::NumericalError(NumericalFault::Inaccurate));
                }
            } else {
                idle_passes = 0;
            }
        }
    }

    /// The Goldfarb–Idnani iterations proper: add the most violated inequality, taking
    /// partial steps (and dropping a constraint) whenever a multiplier would go negative.
    fn dual_iterations(&mut self) -> Result<(), Status> {
        loop {
            let (found, margin) = self.scan();
            self.scan_margin = margin;
            let Some(row) = found else {
                return Ok(());
            };
            let (normal, bound) = self.normal(Row::Inequality(row));
            let mut added_multiplier = 0.0;
            loop {
                // `count_iteration` written out, so that the stop can record the row.
                if self.iterations >= self.settings.max_iterations {
                    return Err(self.stop_while_adding(row, added_multiplier));
                }
                self.iterations += 1;
                self.directions(&normal);
                let slack = dot(&normal, &self.x) - bound;

                // Partial (dual) step: the first active inequality whose multiplier hits zero.
                let mut partial: Option<(usize, f64)> = None;
                for position in self.equality_count()..self.active_count() {
                    let rate = self.dual_step[position];
                    if rate > 0.0 {
                        let length = self.u[position] / rate;
                        if partial.is_none_or(|(_, best)| length < best) {
                            partial = Some((position, length));
                        }
                    }
                }
                let full = if self.is_dependent(self.settings.dependency_tolerance) {
                    None
                } else {
                    Some(-slack / dot(&self.z, &normal))
                };

                match (full, partial) {
                    (None, None) => {
                        return Err(Status::Infeasible(Infeasibility::Inequality { row }));
                    }
                    (None, Some((position, length))) => {
                        // The new normal is a combination of active ones: move in the dual only.
                        self.shift_multipliers(length);
                        added_multiplier += length;
                        self.drop_inequality(position);
                    }
                    (Some(full), partial) => {
                        let take_full = partial.is_none_or(|(_, length)| full <= length);
                        let length = match partial {
                            Some((_, partial_length)) if !take_full => partial_length,
                            _ => full,
                        };
                        axpy(&mut self.x, length, &self.z);
                        self.shift_multipliers(length);
                        added_multiplier += length;
                        if take_full {
                            self.add_active(Row::Inequality(row), added_multiplier, true)?;
                            break;
                        }
                        if let Some((position, _)) = partial {
                            self.drop_inequality(position);
                        }
                    }
                }
            }
        }
    }

    /// The cap fell while `row` was being added: the iterate is dual feasible as it stands,
    /// with `row` carrying the multiplier gathered so far.
    #[cold]
    #[inline(never)]
    fn stop_while_adding(&mut self, row: usize, multiplier: f64) -> Status {
        self.pending = Some((row, multiplier));
        Status::MaxIterations
    }

    fn shift_multipliers(&mut self, length: f64) {
        for position in 0..self.active_count() {
            self.u[position] -= length * self.dual_step[position];
        }
    }

    pub(super) fn drop_inequality(&mut self, position: usize) {
        if let Some(Row::Inequality(row)) = self.active.get(position).copied() {
            if let Some(flag) = self.in_active.get_mut(row) {
                *flag = false;
            }
        }
        self.remove_active(position);
    }

    pub(super) fn count_iteration(&mut self) -> Result<(), Status> {
        if self.iterations >= self.settings.max_iterations {
            return Err(Status::MaxIterations);
        }
        self.iterations += 1;
        Ok(())
    }

    /// The inactive inequality violated the most (beyond tolerance), if any, and the
    /// smallest margin nᵀx̃ − `in_threshold` over the inactive rows (never more than the
    /// margin to the true threshold, which lies below `in_threshold`).
    fn scan(&self) -> (Option<usize>, f64) {
        let mut worst_row = MI;
        let mut worst_slack = f64::INFINITY;
        let mut margin = f64::INFINITY;
        let thresholds = self.in_threshold.iter().zip(&self.in_threshold_low);
        let rows = self
            .in_normal
            .iter()
            .zip(self.in_bound.iter().zip(thresholds))
            .zip(&self.in_active);
        for (row, ((normal, (bound, (upper, lower))), active)) in rows.enumerate() {
            if *active {
                continue;
            }
            let value = dot(normal, &self.x);
            let distance = value - upper;
            if distance < margin {
                margin = distance;
            }
            if distance < 0.0 && (value < *lower || self.beyond_tolerance(normal, value, *bound)) {
                let slack = value - bound;
                if slack < worst_slack {
                    worst_slack = slack;
                    worst_row = row;
                }
            }
        }
        let Some(bound) = self.in_bound.get(worst_row) else {
            return (None, margin);
        };
        // A violation within the round-off of nᵀx̃ is none: large x̃ (cancellation along the
        // path) can leave a row that the active ones imply, or an exact copy of one, that
        // far outside, and adding it would find it dependent and call the problem
        // infeasible. If the worst slack is within it, every other is too.
        // ‖x̃‖₁ ≥ ‖x̃‖₂, without the squares that overflow for x̃ beyond 1e154.
        let size = abs_sum(&self.x);
        let noise = ROUND_OFF * (N as f64) * (self.in_norm_max * size + libm::fabs(*bound));
        if worst_slack >= -noise {
            // The bound took the largest row norm; without equilibration a short row's own
            // round-off is far smaller, and its violation may still count.
            return (self.scan_past_own_round_off(size), margin);
        }
        (Some(worst_row), margin)
    }

    /// The scan again, each violated row held to its own round-off 8Nε(‖n‖‖x̃‖₁ + |c|):
    /// for when the worst slack was within the bound that used the largest ‖n‖.
    #[cold]
    #[inline(never)]
    fn scan_past_own_round_off(&self, size: f64) -> Option<usize> {
        let mut worst: Option<(usize, f64)> = None;
        let rows = self
            .in_normal
            .iter()
            .zip(self.in_bound.iter().zip(&self.in_threshold))
            .zip(&self.in_active);
        for (row, ((normal, (bound, threshold)), active)) in rows.enumerate() {
            if *active {
                continue;
            }
            let value = dot(normal, &self.x);
            if !(value < *threshold && self.beyond_tolerance(normal, value, *bound)) {
                continue;
            }
            let slack = value - bound;
            let own = fpu_sqrt::sqrt(dot(normal, normal));
            let noise = ROUND_OFF * (N as f64) * (own * size + libm::fabs(*bound));
            if slack < -noise && worst.is_none_or(|(_, w)| slack < w) {
                worst = Some((row, slack));
            }
        }
        worst.map(|(row, _)| row)
    }

    /// The exact feasibility test of a row at `nᵀx̃ = value`: nᵀx̃ < c − τ(e‖a‖ + |c|).
    /// Out of line: it runs only for a value between the row's two thresholds.
    #[inline(never)]
    fn beyond_tolerance(&self, normal: &[f64; N], value: f64, bound: f64) -> bool {
        let size = self.caller_norm(normal);
        value < bound - self.settings.feasibility_tolerance * (size + libm::fabs(bound))
    }

    /// e‖a‖₂ of the row whose scaled normal is `normal` (‖a‖ in the caller's units, e its row
    /// scale): the size the feasibility tolerance is relative to, in the scaled row's units.
    pub(super) fn caller_norm(&self, normal: &[f64; N]) -> f64 {
        let mut unscaled = [0.0; N];
        for ((v, n), u) in unscaled.iter_mut().zip(normal).zip(&self.col_unscale) {
            *v = n * u;
        }
        fpu_sqrt::sqrt(dot(&unscaled, &unscaled))
    }

    /// The inactive inequality violated the most (beyond tolerance), if any.
    pub(super) fn most_violated(&self) -> Option<usize> {
        self.scan().0
    }
}
