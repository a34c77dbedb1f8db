//! Solver settings: plain public fields, `Default`, and `validate()`.

use crate::status::SettingsError;

/// How [`Solver`](crate::Solver) works. Checked once by [`Solver::new`](crate::Solver::new).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Cap on the number of active-set changes in one solve, so the worst-case time is known.
    /// Every change counts: each equality imposed, each warm-start row imposed or released,
    /// each inequality added or dropped by the search. Reaching it gives
    /// [`Status::MaxIterations`](crate::Status::MaxIterations).
    ///
    /// It must be at least `ME`, the number of equalities (checked by
    /// [`Solver::new`](crate::Solver::new) through [`Settings::validate_for`]): the equalities
    /// are imposed first, so a smaller cap could never solve, and with `ME` or more every
    /// answer the cap stops satisfies the equalities.
    pub max_iterations: u32,
    /// τ: an inequality row a·x ≤ b counts as met when, in the caller's units,
    /// `a·x − b ≤ τ·(‖a‖₂ + |b|)`. The test is relative to the row's size, so scaling a row
    /// (a and b together) does not change it, and it is the same with equilibration on or
    /// off. A [`Status::Solved`](crate::Status::Solved) answer meets every row so, or to
    /// round-off where that is larger: a few ulps of ‖a∘D‖·‖D⁻¹x‖ + |b| (D the variable
    /// scaling), which a large x can make exceed τ(‖a‖ + |b|). Active rows hold at equality
    /// to round-off. A linearly dependent equality is redundant when `|a·x − b| ≤
    /// τ·(‖a‖₂ + |b|)` at the other equalities' solution, plus the round-off of that solution
    /// (a few ulps of Σ|aₖxₖ| + |b| and about one of ‖a‖‖x‖, in the equilibrated units, so
    /// that a τ below round-off does not make an exact copy inconsistent), and contradicts
    /// them otherwise.
    ///
    /// Keep τ at 1e-12 or above: the round-off allowed is that of the final x, and where the
    /// solve reached it by cancelling much larger terms (a linear term far larger than the
    /// answer) x carries more; a smaller τ can then read a copy of an active row as violated
    /// and call a feasible problem infeasible (the fuzz target found such cases at 1e-15).
    pub feasibility_tolerance: f64,
    /// A new constraint normal counts as linearly dependent on the active ones when its
    /// component outside their span is below `dependency_tolerance` of its size. Values below
    /// 1e-14 act as 1e-14: round-off leaves an exact copy of an active normal about that far
    /// outside their span, and a smaller tolerance would impose the copy as independent.
    pub dependency_tolerance: f64,
    /// Relative tolerance on |H\[i\]\[j\] − H\[j\]\[i\]|; larger asymmetry is
    /// [`InvalidInput`](crate::InvalidInput).
    pub symmetry_tolerance: f64,
    /// Scale variables to a unit Hessian diagonal and constraint rows to unit norm before
    /// solving (answers are returned in the caller's units). Leave on: weights that span
    /// 1e-5 to 1e10 are hopeless without it.
    pub equilibrate: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl Settings {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        max_iterations: 100,
        feasibility_tolerance: 1e-9,
        dependency_tolerance: 1e-10,
        symmetry_tolerance: 1e-9,
        equilibrate: true,
    };

    /// Every field zero: not valid (see [`Solver::zeroed`](crate::Solver::zeroed), whose
    /// storage holds it until set up).
    pub(crate) const ZEROED: Self = Self {
        max_iterations: 0,
        feasibility_tolerance: 0.0,
        dependency_tolerance: 0.0,
        symmetry_tolerance: 0.0,
        equilibrate: false,
    };

    /// Checks every field against its documented range, as far as it is independent of the
    /// problem's size (see [`Settings::validate_for`] for the rest).
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.max_iterations == 0 {
            return Err(SettingsError::ZeroIterationCap);
        }
        let tolerances = [
            ("feasibility_tolerance", self.feasibility_tolerance),
            ("dependency_tolerance", self.dependency_tolerance),
            ("symmetry_tolerance", self.symmetry_tolerance),
        ];
        for (name, value) in tolerances {
            if !(value.is_finite() && value > 0.0 && value < 1.0) {
                return Err(SettingsError::Tolerance { name, value });
            }
        }
        Ok(())
    }

    /// [`Settings::validate`], and the iteration cap against the number of equalities of the
    /// solver these settings are for (what [`Solver::new`](crate::Solver::new) checks).
    pub fn validate_for(&self, equalities: usize) -> Result<(), SettingsError> {
        self.validate()?;
        // A cap beyond usize (16-bit targets) exceeds any equality count.
        let cap = usize::try_from(self.max_iterations).unwrap_or(usize::MAX);
        if cap < equalities {
            return Err(SettingsError::IterationCapBelowEqualities {
                max_iterations: self.max_iterations,
                equalities,
            });
        }
        Ok(())
    }
}
