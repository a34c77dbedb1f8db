//! Solver settings: plain public fields, `Default`, and `validate()`.

use crate::status::SettingsError;

/// How [`Solver`](crate::Solver) works. Checked once by [`Solver::new`](crate::Solver::new).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Cap on the number of active-set changes (additions, removals, warm-start releases)
    /// in one solve, so the worst-case time is known. Reaching it gives
    /// [`Status::MaxIterations`](crate::Status::MaxIterations).
    pub max_iterations: u32,
    /// A constraint counts as violated when, after equilibration (unit-norm rows), it is
    /// violated by more than `feasibility_tolerance · (1 + |b_i|)`.
    pub feasibility_tolerance: f64,
    /// A new constraint normal counts as linearly dependent on the active ones when its
    /// component outside their span is below `dependency_tolerance` of its size.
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
        Self {
            max_iterations: 100,
            feasibility_tolerance: 1e-9,
            dependency_tolerance: 1e-10,
            symmetry_tolerance: 1e-9,
            equilibrate: true,
        }
    }
}

impl Settings {
    /// Every field zero: not valid (see [`Solver::zeroed`](crate::Solver::zeroed), whose
    /// storage holds it until set up).
    pub(crate) const ZEROED: Self = Self {
        max_iterations: 0,
        feasibility_tolerance: 0.0,
        dependency_tolerance: 0.0,
        symmetry_tolerance: 0.0,
        equilibrate: false,
    };

    /// Checks every field against its documented range.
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
                return Err(SettingsError::Tolerance { name });
            }
        }
        Ok(())
    }
}
