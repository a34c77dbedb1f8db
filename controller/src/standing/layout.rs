//! The layout of the standing CLF-QP: which variable and which row is where. The
//! controller's assembly, its report and the cross-checks index the QP through these
//! constants only, so the layout exists once.
//!
//! Variables x = (u, F_s, F_w, δ), 13 of them:
//!
//! | slice | what |
//! |---|---|
//! | `x[0..6]` | joint torques u, θ_sa … θ_nsa |
//! | `x[6..9]` | the stance foot's wrench F_s = (F^fx, F^fz, F^my) at its ankle, conjugate to (p_x, p_z, θ_sf) |
//! | `x[9..12]` | the held foot's wrench F_w = (F^fx, F^fz, F^my) at its ankle, conjugate to its pose (x, z, φ) ([`BipedModel::swing_foot`](crate::biped::BipedModel::swing_foot)) |
//! | `x[12]` | the posture CLF's relaxation δ |
//!
//! Six equalities (each foot's pose does not accelerate: J_s q̈ = 0, J_w q̈ + J̇_w q̇ = 0) and
//! 23 inequalities: the CLF row, 6 upper and 6 lower torque bounds, and five rows per foot
//! (centre of pressure behind the toe and ahead of the heel, the two sides of the friction
//! pyramid, the least normal force). Torque bounds that are off stay in place as the inert
//! row 0 ≤ 1, so the shape and every index are the same with and without them.

use core::ops::Range;

use qp_lite::{ActiveSet, Problem, Solution, Solver};

/// Number of QP variables.
pub const VARIABLES: usize = 13;
/// Number of equality rows.
pub const EQUALITIES: usize = 6;
/// Number of inequality rows.
pub const INEQUALITIES: usize = 23;

/// The standing QP of one control tick.
pub type StandingQp = Problem<VARIABLES, EQUALITIES, INEQUALITIES>;
/// The solver sized for it.
pub type StandingSolver = Solver<VARIABLES, EQUALITIES, INEQUALITIES>;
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
    /// The held foot's wrench F_w.
    pub const HELD_WRENCH: Range<usize> = 9..12;
    /// ū = (u, F_s, F_w), the variables the dynamics see.
    pub const INPUTS: Range<usize> = 0..12;
    /// The CLF's relaxation δ.
    pub const RELAXATION: usize = 12;
}

/// Where each equality row is.
pub mod equality {
    use core::ops::Range;

    /// J_s q̈ = 0: the stance foot (p_x, p_z, θ_sf) does not accelerate.
    pub const STANCE: Range<usize> = 0..3;
    /// J_w q̈ + J̇_w q̇ = 0: nor does the held foot's pose.
    pub const HELD: Range<usize> = 3..6;
}

/// The five contact rows of one foot, and where its wrench is among the variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FootRows {
    /// The column of the foot's F^fx in x; F^fz and F^my follow it.
    pub wrench: usize,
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

    /// The column of wrench component `i` (0 = F^fx, 1 = F^fz, 2 = F^my).
    #[must_use]
    pub const fn column(&self, i: usize) -> usize {
        self.wrench + i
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
    /// The stance foot's contact rows.
    pub const STANCE_FOOT: FootRows = FootRows {
        wrench: super::variable::STANCE_WRENCH.start,
        first: 13,
    };
    /// The held foot's contact rows.
    pub const HELD_FOOT: FootRows = FootRows {
        wrench: super::variable::HELD_WRENCH.start,
        first: 18,
    };
}

const _: () = {
    assert!(variable::RELAXATION + 1 == VARIABLES);
    assert!(variable::INPUTS.end == variable::RELAXATION);
    assert!(equality::HELD.end == EQUALITIES);
    assert!(row::TORQUE_UPPER.start == row::CLF + 1);
    assert!(row::TORQUE_LOWER.start == row::TORQUE_UPPER.end);
    assert!(row::STANCE_FOOT.first == row::TORQUE_LOWER.end);
    assert!(row::HELD_FOOT.first == row::STANCE_FOOT.first + FootRows::COUNT);
    assert!(row::HELD_FOOT.first + FootRows::COUNT == INEQUALITIES);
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
