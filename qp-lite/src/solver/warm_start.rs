//! Stage 4 of a solve: the equalities and the warm-start rows imposed as one block, x and the
//! multipliers of an active set from the factors alone, and the release, one at a time along
//! the exact path, of rows whose multiplier came out negative.
//!
//! Owns the equalities' redundancy and consistency tests, the warm-start dependency
//! tolerance, and the fall-back to the equalities alone when the cap stops the solve before
//! it is dual feasible. Does not own the factor updates (`factors.rs`) nor the choice of the
//! rows added afterwards (`iterate.rs`).

use super::{ROUND_OFF, Row, Solver};
use crate::active_set::ActiveSet;
use crate::kernels::{axpy, dot};
use crate::status::{Infeasibility, Status};

use super::factors::project_onto;

/// A warm-start row whose normal is this close to the span of the rows already imposed is
/// skipped: imposing it would be badly conditioned, and skipping a guess is always safe.
const WARM_START_DEPENDENCY_TOLERANCE: f64 = 1e-4;

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// Imposes the equalities and then the warm-start rows at equality in one block: each
    /// independent row is appended to the factors (d = Jᵀn and one reflection), and only then
    /// are x and the multipliers found, by [`Self::solve_on_active_set`] — the same point as
    /// imposing them one at a time, without the intermediate steps. A dependent equality is
    /// redundant when the accepted equalities satisfy it and infeasible otherwise; a
    /// dependent warm-start row is skipped.
    pub(super) fn impose_block(
        &mut self,
        warm_start: Option<&ActiveSet<MI>>,
    ) -> Result<(), Status> {
        let mut dependent = [false; ME];
        for row in 0..ME {
            if !self
                .append_if_independent(Row::Equality(row), self.settings.dependency_tolerance)?
            {
                dependent[row] = true;
            }
        }
        if dependent.iter().any(|d| *d) {
            self.solve_on_active_set();
            let tolerance = self.settings.feasibility_tolerance;
            for (row, is_dependent) in dependent.iter().enumerate() {
                if *is_dependent {
                    let (normal, bound) = self.normal(Row::Equality(row));
                    let slack = dot(&normal, &self.x) - bound;
                    // |a·x − b| ≤ τ(‖a‖ + |b|) in the caller's units, as for inequalities,
                    // plus the round-off the solve leaves in nᵀx̃: a consistent copy misses
                    // by that much, and a τ below it must not call the copy inconsistent.
                    let size = self.caller_norm(&normal);
                    // The round-off of the sum nᵀx̃ − c, a few ulps of Σ|nₖx̃ₖ| + |c|, and
                    // the solve's error along n, about an ulp of ‖n‖‖x̃‖ (two allowed). A
                    // looser 8Nε‖n‖‖x̃‖ passed a copy nudged by 3e-9 of its size at
                    // ‖x̃‖ = 1e6, in components the row does not touch.
                    let touched = normal
                        .iter()
                        .zip(&self.x)
                        .fold(0.0, |sum, (n, x)| sum + libm::fabs(n * x));
                    let spread = fpu_sqrt::sqrt(dot(&normal, &normal) * dot(&self.x, &self.x));
                    let round_off = ROUND_OFF * (N as f64) * (touched + libm::fabs(bound))
                        + 2.0 * f64::EPSILON * spread;
                    if libm::fabs(slack) > tolerance * (size + libm::fabs(bound)) + round_off {
                        return Err(Status::Infeasible(Infeasibility::InconsistentEqualities {
                            row,
                        }));
                    }
                    self.eq_redundant[row] = true;
                }
            }
        }
        if let Some(warm) = warm_start {
            for row in warm.iter() {
                if row < MI && !self.in_active[row] {
                    self.append_if_independent(
                        Row::Inequality(row),
                        WARM_START_DEPENDENCY_TOLERANCE,
                    )?;
                }
            }
        }
        self.solve_on_active_set();
        Ok(())
    }

    /// x and u of the equality-constrained problem on the active set, from the factors alone:
    /// with x = J₁α + J₂β and t = Jᵀf̄, the active rows give Rᵀα = c and stationarity gives
    /// β = −t₂, u = R⁻¹(α + t₁). (Written from the unconstrained minimiser x₀ = −JJᵀf̄ instead,
    /// x = x₀ + J₁w would cancel most of x₀ when x₀ is large beside x, and leave the active
    /// rows' residual at round-off times ‖x₀‖.)
    fn solve_on_active_set(&mut self) {
        let q = self.active_count();
        let mut t = [0.0; N];
        for (t_c, column) in t.iter_mut().zip(&self.j) {
            *t_c = dot(column, &self.lin);
        }
        let mut alpha = [0.0; N];
        for position in 0..q {
            let bound = self
                .normal_ref(self.active[position])
                .map_or(0.0, |(_, c)| c);
            let mut value = bound;
            for earlier in 0..position {
                value -= self.r[position][earlier] * alpha[earlier];
            }
            alpha[position] = value * self.r_inverse_diagonal[position];
        }
        let mut x = [0.0; N];
        for (position, column) in self.j.iter().enumerate() {
            let weight = if position < q {
                alpha[position]
            } else {
                -t[position]
            };
            axpy(&mut x, weight, column);
        }
        self.x = x;
        for position in (0..q).rev() {
            let mut value = alpha[position] + t[position];
            for later in (position + 1)..q {
                value -= self.r[later][position] * self.u[later];
            }
            self.u[position] = value * self.r_inverse_diagonal[position];
        }
    }

    /// Appends `row` to the factors unless its normal lies in the span of the active ones.
    fn append_if_independent(
        &mut self,
        row: Row,
        dependency_tolerance: f64,
    ) -> Result<bool, Status> {
        let normal = match row {
            Row::Equality(index) => self.eq_normal.get(index),
            Row::Inequality(index) => self.in_normal.get(index),
        };
        let Some(normal) = normal else {
            return Ok(false);
        };
        (self.d_inside_squared, self.d_outside_squared) =
            project_onto(self.j.as_flattened(), N, normal, self.n_active, &mut self.d);
        if self.is_dependent(dependency_tolerance) {
            return Ok(false);
        }
        self.count_iteration()?;
        self.add_active(row, 0.0, false)?;
        Ok(true)
    }

    /// After a warm start, releases (one at a time, the most negative first) inequalities
    /// whose multiplier is negative, moving x along the exact path on which that multiplier
    /// rises to zero.
    pub(super) fn release_negative_multipliers(&mut self) -> Result<(), Status> {
        loop {
            let mut worst: Option<(usize, f64)> = None;
            for position in self.equality_count()..self.active_count() {
                let multiplier = self.u[position];
                if multiplier < 0.0 && worst.is_none_or(|(_, w)| multiplier < w) {
                    worst = Some((position, multiplier));
                }
            }
            let Some((position, multiplier)) = worst else {
                return Ok(());
            };
            let Some(&row) = self.active.get(position) else {
                return Ok(());
            };
            self.count_iteration()?;
            self.drop_inequality(position);
            let (normal, _) = self.normal(row);
            self.directions(&normal);
            let step = -multiplier;
            axpy(&mut self.x, step, &self.z);
            for active in 0..self.active_count() {
                self.u[active] -= step * self.dual_step[active];
            }
        }
    }

    /// Passes `status` on; when it is the cap, first replaces the iterate (which is not dual
    /// feasible) by x and u of the equalities alone, the first dual-feasible point of every
    /// solve.
    #[cold]
    #[inline(never)]
    pub(super) fn settle_if_capped(&mut self, status: Status) -> Status {
        if status != Status::MaxIterations {
            return status;
        }
        // The equalities hold the first positions, and no later addition or removal touches
        // their columns of R or J, so truncating the active set leaves exactly the factors of
        // the equalities alone. The cap is at least ME (`Solver::new`), so all of them are in.
        self.n_active = self.equality_count();
        self.in_active = [false; MI];
        self.pending = None;
        self.solve_on_active_set();
        status
    }
}
