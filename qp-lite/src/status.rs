//! What a solve reports: the status enum and the facts each failure carries.
//!
//! Every variant is small and `Copy` so the control loop can log it without allocating.

use core::fmt;

/// The outcome of [`Solver::solve`](crate::Solver::solve).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Status {
    /// x is the optimum to the solver's tolerances; multipliers and active set are valid.
    Solved,
    /// No x satisfies the constraints.
    Infeasible(Infeasibility),
    /// The iteration cap of [`Settings::max_iterations`](crate::Settings) was reached
    /// (the count is [`Solution::iterations`](crate::Solution)); x is the last
    /// dual-feasible, possibly primal-infeasible, iterate (see
    /// [`Solution`](crate::Solution) for exactly what holds).
    MaxIterations,
    /// H is not positive definite on the null space of A_eq: the minimiser is not unique
    /// (or does not exist), which this solver does not handle.
    ///
    /// Also reported for an indefinite H that is definite on that null space only barely.
    /// Such an H is made definite by the exact augmented Lagrangian H + ρA_eqᵀA_eq, with ρ
    /// tried up to 1e7·s (s = max(1, largest entry of the equilibrated H)); that suffices
    /// whenever N + N²s/μ < 1e7σ², μ the least eigenvalue of the equilibrated H on the null
    /// space and σ the least singular value of the unit-norm equality rows.
    NotStrictlyConvex {
        /// The variable at which the elimination of H + ρA_eqᵀA_eq (equilibrated, at the
        /// largest ρ tried) met a pivot that is not clearly positive: the Hessian restricted
        /// to variables 0..=pivot is where definiteness fails.
        pivot: usize,
    },
    /// Round-off broke an invariant (a degenerate factor update).
    NumericalError(NumericalFault),
    /// The data contain NaN/Inf or an asymmetric Hessian; nothing was solved.
    InvalidInput(InvalidInput),
}

impl Status {
    /// True only for [`Status::Solved`].
    #[must_use]
    pub const fn is_solved(&self) -> bool {
        matches!(self, Status::Solved)
    }

    /// A stable snake_case name of the variant, for logs and tables (the facts are in
    /// [`fmt::Display`]).
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Status::Solved => "solved",
            Status::Infeasible(_) => "infeasible",
            Status::MaxIterations => "max_iterations",
            Status::NotStrictlyConvex { .. } => "not_strictly_convex",
            Status::NumericalError(_) => "numerical_error",
            Status::InvalidInput(_) => "invalid_input",
        }
    }
}

/// Why a problem is infeasible.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Infeasibility {
    /// Equality `row` contradicts the equalities before it.
    InconsistentEqualities {
        /// The equality row that could not be met.
        row: usize,
    },
    /// Inequality `row` cannot be met together with the constraints active at the time:
    /// the dual problem is unbounded along its direction.
    Inequality {
        /// The inequality row that could not be met.
        row: usize,
    },
}

/// Which invariant round-off broke, or which finite data overflowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum NumericalFault {
    /// Finite data overflowed once scaled: equilibration (a column scaled by 1/√H_jj for a
    /// tiny H_jj, say) or the augmented Lagrangian made an entry or a row's squared norm
    /// infinite. Nothing was solved; the data's magnitudes, or their ratios, are near the
    /// limits of f64.
    Overflow {
        /// The field whose scaled form overflowed ([`Field::Hessian`] for H̄,
        /// [`Field::Linear`] for f̄, which also carries b_eq).
        field: Field,
        /// Its row (the index, for vectors).
        row: usize,
    },
    /// The answer, finite in the solver's equilibrated units, overflows in the caller's: an
    /// entry of x or a multiplier is beyond f64's range once unscaled. The values are
    /// returned as they came out.
    AnswerOverflow,
    /// Round-off dominates the optimality conditions on the final active set (data whose
    /// cancellation leaves fewer digits than f64 holds, such as a linear term of 1e150 that
    /// the equalities cancel exactly): two refinement steps in a row each moved x by more
    /// than 1e-6 of its size, or two passes in a row changed nothing and still failed the
    /// optimality check. The answer found is not reported as solved.
    Inaccurate,
    /// Adding constraint `row` left a zero on the diagonal of the triangular factor R.
    DegenerateAdd {
        /// The constraint being added (equalities first, then inequalities, 0-based in each).
        row: usize,
        /// Whether `row` counts equalities.
        equality: bool,
    },
}

/// The data field an [`InvalidInput`] refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Field {
    /// H.
    Hessian,
    /// f.
    Linear,
    /// A_eq.
    EqMatrix,
    /// b_eq.
    EqRhs,
    /// A_in.
    IneqMatrix,
    /// b_in.
    IneqRhs,
}

/// What is wrong with the problem data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum InvalidInput {
    /// A NaN or infinite entry.
    NonFinite {
        /// The field it is in.
        field: Field,
        /// Its row (the index, for vectors).
        row: usize,
        /// Its column (0 for vectors).
        col: usize,
    },
    /// H\[row\]\[col\] and H\[col\]\[row\] differ by more than the symmetry tolerance.
    AsymmetricHessian {
        /// Row of the upper-triangle entry.
        row: usize,
        /// Column of the upper-triangle entry.
        col: usize,
    },
}

/// A [`Settings`](crate::Settings) value outside its documented range.
// Not `Eq`: it carries the offending f64.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SettingsError {
    /// `max_iterations` is zero.
    ZeroIterationCap,
    /// `max_iterations` is below the number of equalities, each of which counts as one
    /// active-set change, so no solve could finish imposing them.
    IterationCapBelowEqualities {
        /// The cap asked for.
        max_iterations: u32,
        /// The solver's `ME`.
        equalities: usize,
    },
    /// A tolerance is not finite and positive, or is not below one.
    Tolerance {
        /// The name of the offending setting.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Field::Hessian => "hessian",
            Field::Linear => "linear cost",
            Field::EqMatrix => "equality matrix",
            Field::EqRhs => "equality right-hand side",
            Field::IneqMatrix => "inequality matrix",
            Field::IneqRhs => "inequality right-hand side",
        })
    }
}

impl fmt::Display for InvalidInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InvalidInput::NonFinite { field, row, col } => {
                write!(f, "non-finite value in the {field} at ({row}, {col})")
            }
            InvalidInput::AsymmetricHessian { row, col } => {
                write!(f, "hessian is not symmetric at ({row}, {col})")
            }
        }
    }
}

impl fmt::Display for Infeasibility {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Infeasibility::InconsistentEqualities { row } => {
                write!(f, "equality {row} contradicts the equalities before it")
            }
            Infeasibility::Inequality { row } => {
                write!(
                    f,
                    "inequality {row} cannot be met with the active constraints"
                )
            }
        }
    }
}

impl fmt::Display for NumericalFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumericalFault::AnswerOverflow => {
                f.write_str("the answer overflows once unscaled to the caller's units")
            }
            NumericalFault::Inaccurate => {
                f.write_str("round-off dominates the optimality conditions; no answer is reliable")
            }
            NumericalFault::Overflow { field, row } => {
                write!(f, "the {field} overflowed at row {row} once scaled")
            }
            NumericalFault::DegenerateAdd { row, equality } => {
                let kind = if *equality { "equality" } else { "inequality" };
                write!(f, "adding {kind} {row} made the triangular factor singular")
            }
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Status::Solved => f.write_str("solved"),
            Status::Infeasible(why) => write!(f, "infeasible: {why}"),
            Status::MaxIterations => f.write_str("iteration cap reached"),
            Status::NotStrictlyConvex { pivot } => write!(
                f,
                "hessian is not positive definite on the null space of the equalities \
                 (pivot {pivot} of the augmented hessian)"
            ),
            Status::NumericalError(why) => write!(f, "numerical error: {why}"),
            Status::InvalidInput(why) => write!(f, "invalid input: {why}"),
        }
    }
}

impl fmt::Display for SettingsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SettingsError::ZeroIterationCap => f.write_str("max_iterations must be at least 1"),
            SettingsError::IterationCapBelowEqualities {
                max_iterations,
                equalities,
            } => write!(
                f,
                "max_iterations {max_iterations} is below the {equalities} equalities it must impose"
            ),
            SettingsError::Tolerance { name, value } => {
                write!(
                    f,
                    "{name} must be finite, positive and below 1, not {value:e}"
                )
            }
        }
    }
}

// Each Display already names the inner cause, so none reports a `source`.
impl core::error::Error for SettingsError {}
impl core::error::Error for InvalidInput {}
impl core::error::Error for Infeasibility {}
impl core::error::Error for NumericalFault {}
/// So a caller that treats anything but [`Status::Solved`] as failure can return it with `?`.
impl core::error::Error for Status {}
