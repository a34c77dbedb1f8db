//! The layout of the standing CLF-QP: which variable and which row is where. The
//! controller's assembly, its report and the cross-checks index the QP through these
//! constants only, so the layout exists once.
//!
//! Variables x = (u, F_s, δ) and two unused, 12 of them: the walking QP's shape
//! ([`crate::walking::layout`]), so the image's one qp-lite solver, monomorphised once,
//! solves both (a second size would be a second copy of the solver's code). The held foot's
//! wrench is not a variable: with both feet held it is the affine function F_w = G z + g of
//! z = (u, F_s) that keeps the held foot still ([`super::dynamics`]), the same minimiser as
//! the QP over (u, F_s, F_w) with the held foot's three equalities.
//!
//! | slice | what |
//! |---|---|
//! | `x[0..6]` | joint torques u, θ_sa … θ_nsa |
//! | `x[6..9]` | the stance foot's wrench F_s = (F^fx, F^fz, F^my) at its ankle, conjugate to (p_x, p_z, θ_sf) |
//! | `x[9]` | the posture CLF's relaxation δ |
//! | `x[10..12]` | unused: a unit weight and no row, so zero at the optimum |
//!
//! Three equalities (the stance foot's pose does not accelerate, J_s q̈ = 0, with the held
//! foot held) and 23 inequalities: the CLF row, 6 upper and 6 lower torque bounds, and five
//! rows per foot (centre of pressure behind the toe and ahead of the heel, the two sides of
//! the friction pyramid, the least normal force), the held foot's written in z through
//! F_w = G z + g. Torque bounds that are off, and the walking shape's rows past the 23, stay
//! in place as the inert row 0 ≤ 1, so the shape and every index are the same in every mode.

use core::ops::Range;

use qp_lite::{ActiveSet, Solution};

use crate::walking::layout as walking;

/// Number of QP variables: the walking QP's.
pub const VARIABLES: usize = walking::VARIABLES;
/// Number of equality rows: the walking QP's.
pub const EQUALITIES: usize = walking::EQUALITIES;
/// Number of inequality rows: the walking QP's; the standing rows are the first
/// [`row::USED`].
pub const INEQUALITIES: usize = walking::INEQUALITIES;

/// The standing QP of one control tick: the walking QP's type.
pub type StandingQp = walking::WalkingQp;
/// The solver sized for it: the walking one.
pub type StandingSolver = walking::WalkingSolver;
/// Its answer.
pub type StandingSolution = Solution<VARIABLES, EQUALITIES, INEQUALITIES>;
/// A set of its inequality rows (the warm start).
pub type StandingActiveSet = ActiveSet<INEQUALITIES>;

/// Where each variable is.
pub mod variable {
    use core::ops::Range;

    /// Joint torques u.
    pub const TORQUES: Range<usize> = 0..6;
    /// The stance foot's wrench F_s.
    pub const STANCE_WRENCH: Range<usize> = 6..9;
    /// z = (u, F_s), the variables the dynamics see.
    pub const INPUTS: Range<usize> = 0..9;
    /// The CLF's relaxation δ.
    pub const RELAXATION: usize = 9;
    /// Variables of the shape the standing QP does not use.
    pub const UNUSED: Range<usize> = 10..12;
}

/// Where each equality row is.
pub mod equality {
    use core::ops::Range;

    /// J_s q̈ = 0: the stance foot (p_x, p_z, θ_sf) does not accelerate.
    pub const STANCE: Range<usize> = 0..3;
}

/// The five contact rows of one foot (its wrench is where [`super::assemble::WrenchIn`]
/// says).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FootRows {
    /// Its first row; the rows are, in order, [`FootRows::COP_TOE`] … [`FootRows::NORMAL`]
    /// after it.
    pub first: usize,
}

impl FootRows {
    /// Offset of the row x_cop ≤ l_t − margin.
    pub const COP_TOE: usize = 0;
    /// Offset of the row −x_cop ≤ l_h − margin.
    pub const COP_HEEL: usize = 1;
    /// Offset of the row F^fx ≤ μ F^fz.
    pub const FRICTION_FORWARD: usize = 2;
    /// Offset of the row −F^fx ≤ μ F^fz.
    pub const FRICTION_BACKWARD: usize = 3;
    /// Offset of the row −F^fz ≤ −F_min.
    pub const NORMAL: usize = 4;
    /// Rows per foot.
    pub const COUNT: usize = 5;

    /// The foot's rows.
    #[must_use]
    pub const fn rows(&self) -> Range<usize> {
        self.first..self.first + Self::COUNT
    }
}

/// Where each inequality row is.
pub mod row {
    use core::ops::Range;

    use super::FootRows;

    /// The posture CLF: ψ₀ + ψ₁ᵀ(Aū + L_f) ≤ δ.
    pub const CLF: usize = 0;
    /// u_j ≤ u_max, one per joint.
    pub const TORQUE_UPPER: Range<usize> = 1..7;
    /// −u_j ≤ u_max, one per joint.
    pub const TORQUE_LOWER: Range<usize> = 7..13;
    /// The stance foot's contact rows, on F_s.
    pub const STANCE_FOOT: FootRows = FootRows { first: 13 };
    /// The held foot's contact rows, on F_w = G z + g.
    pub const HELD_FOOT: FootRows = FootRows { first: 18 };
    /// The rows the standing QP uses; the shape's others are inert.
    pub const USED: usize = 23;
    /// The inert rows 0 ≤ 1 past the standing rows.
    pub const INERT: Range<usize> = USED..super::INEQUALITIES;
}

const _: () = {
    assert!(variable::INPUTS.end == variable::RELAXATION);
    assert!(variable::UNUSED.start == variable::RELAXATION + 1);
    assert!(variable::UNUSED.end == VARIABLES);
    assert!(equality::STANCE.end == EQUALITIES);
    assert!(row::TORQUE_UPPER.start == row::CLF + 1);
    assert!(row::TORQUE_LOWER.start == row::TORQUE_UPPER.end);
    assert!(row::STANCE_FOOT.first == row::TORQUE_LOWER.end);
    assert!(row::HELD_FOOT.first == row::STANCE_FOOT.first + FootRows::COUNT);
    assert!(row::HELD_FOOT.first + FootRows::COUNT == row::USED);
    assert!(row::USED <= INEQUALITIES);
};

/// Writes inequality `row` as Σ value·x_column ≤ `bound` (every other coefficient zero).
pub(super) fn set_row(problem: &mut StandingQp, row: usize, entries: &[(usize, f64)], bound: f64) {
    if let (Some(a), Some(b)) = (
        problem.ineq_matrix.get_mut(row),
        problem.ineq_rhs.get_mut(row),
    ) {
        a.fill(0.0);
        for &(column, value) in entries {
            if let Some(entry) = a.get_mut(column) {
                *entry = value;
            }
        }
        *b = bound;
    }
}

/// The torque-bound rows as (row, joint, sign): sign · u_joint ≤ u_max.
pub fn torque_bound_rows() -> impl Iterator<Item = (usize, usize, f64)> {
    let upper = row::TORQUE_UPPER
        .zip(variable::TORQUES)
        .map(|(r, j)| (r, j, 1.0));
    let lower = row::TORQUE_LOWER
        .zip(variable::TORQUES)
        .map(|(r, j)| (r, j, -1.0));
    upper.chain(lower)
}
