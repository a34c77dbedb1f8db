//! The layout of the AMBER2 CLF-CBF-QP (thesis (4.37)): which variable and which row is
//! where. Every piece of code that builds, reads or checks this QP (the controller's
//! assembly, the host's cross-check, the test fixtures, the benchmarks, the panic check)
//! indexes it through these constants, so the layout exists once.
//!
//! Variables x = (u, F, δ), 12 of them (the thesis labels the problem R¹¹, but its own
//! variables are 6 + 3 + 3):
//!
//! | slice | what |
//! |---|---|
//! | `x[0..6]` | joint torques u, θ_sa … θ_nsa |
//! | `x[6..9]` | stance-foot wrench F = (F^fx, F^fz, F^my), the order of h(q) = (p_x, p_z, θ_sf), so it enters the dynamics as J_hᵀF |
//! | `x[9..12]` | CLF relaxations δ₁, δ₂, δ₃ |
//!
//! Three equalities (the stance foot's constrained dynamics, one per component of h) and
//! 24 inequalities: 3 CLF rows, 6 upper and 6 lower torque bounds, 2 centre-of-pressure
//! rows, 2 friction rows and the 5 CBFs. A row that a mode switches off (torque bounds by
//! default, the CBFs in the CLF-QP) stays in place as the inert row 0 ≤ 1, so the shape and
//! every index are the same in every mode.
//!
//! With the host's feature `stale-rows`, 7 more after those (31 in all): the new stance
//! foot's contact just after an impact under this tick's torques (normal force, centre of
//! pressure behind the toe and ahead of the heel, friction both ways) and the landing's
//! impulse in its cone both ways, inert except in the last part of a step
//! (`walking::stale`). The first 24 keep their indices.

use qp_lite::{ActiveSet, Problem, Solution, Solver};
#[cfg(any(test, feature = "standing"))]
use qp_lite::{Settings, SettingsError};

#[cfg(any(test, feature = "standing"))]
use super::dynamics::InputDynamics;
#[cfg(any(test, feature = "standing"))]
use crate::biped::BipedModel;

/// Number of QP variables.
pub const VARIABLES: usize = 12;
/// Number of equality rows.
pub const EQUALITIES: usize = 3;
/// Number of inequality rows.
#[cfg(not(feature = "stale-rows"))]
pub const INEQUALITIES: usize = 24;
/// Number of inequality rows: the 24 of the CLF-CBF-QP and the 7 stale-torque rows.
#[cfg(feature = "stale-rows")]
pub const INEQUALITIES: usize = 31;

/// The CLF-CBF-QP of one control tick.
pub type WalkingQp = Problem<VARIABLES, EQUALITIES, INEQUALITIES>;
/// The solver sized for it.
pub type WalkingSolver = Solver<VARIABLES, EQUALITIES, INEQUALITIES>;
/// Its answer.
pub type WalkingSolution = Solution<VARIABLES, EQUALITIES, INEQUALITIES>;
/// A set of its inequality rows (the warm start).
pub type WalkingActiveSet = ActiveSet<INEQUALITIES>;

/// Solves `problem`, warm-started at `warm_start`: every solve of this shape goes through
/// here, walking and standing alike. `Solver::solve` is generic, so each crate that calls it
/// directly compiles its own copy: when the walking tick was generic over its observer (and
/// so compiled in the firmware crate) and the standing tick was not, the image held the
/// solver twice, 30 KB. The tick now takes its observer as a trait object, but the solve
/// stays one function out of line, compiled here once at this crate's optimisation level
/// whoever calls it (the firmware builds its own crate at "s").
#[inline(never)]
pub fn solve(
    solver: &mut WalkingSolver,
    problem: &WalkingQp,
    warm_start: Option<&WalkingActiveSet>,
) -> WalkingSolution {
    solver.solve(problem, warm_start)
}

/// What a standing tick is lent: the model it plans with, the storage of the tick's
/// q̈ = gain ū + drift, and the solver and the problem of this shape — scratch memory that
/// every tick rewrites whole (the solver keeps nothing from one solve to the next; a warm
/// start is passed in). In the robot loop the standing controller (`standing::StandingCore`)
/// is lent the walking controller's, so that the image holds one model, one set of tick
/// dynamics, one solver and one problem, ≈ 16 KB; on the host a standing controller owns its
/// model and a [`TickStorage`].
#[cfg(any(test, feature = "standing"))]
#[derive(Debug)]
pub struct TickWorkspace<'a> {
    pub(crate) model: &'a BipedModel,
    pub(crate) dynamics: &'a mut InputDynamics,
    pub(crate) solver: &'a mut WalkingSolver,
    pub(crate) problem: &'a mut WalkingQp,
}

/// Tick dynamics, a solver and a problem of this shape of one's own, lent with a model as
/// a [`TickWorkspace`].
#[cfg(any(test, feature = "standing"))]
#[derive(Clone, Debug)]
pub struct TickStorage {
    dynamics: InputDynamics,
    solver: WalkingSolver,
    problem: WalkingQp,
}

#[cfg(any(test, feature = "standing"))]
impl TickStorage {
    /// A solver with `settings`, zero dynamics and a zero problem.
    pub fn new(settings: Settings) -> Result<Self, SettingsError> {
        Ok(Self {
            dynamics: InputDynamics::ZERO,
            solver: WalkingSolver::new(settings)?,
            problem: WalkingQp::zeroed(),
        })
    }

    /// Lent for a tick on `model`.
    pub fn workspace<'a>(&'a mut self, model: &'a BipedModel) -> TickWorkspace<'a> {
        TickWorkspace {
            model,
            dynamics: &mut self.dynamics,
            solver: &mut self.solver,
            problem: &mut self.problem,
        }
    }

    /// The QP last assembled here (the last solve's, for cross-checking).
    #[must_use]
    pub fn problem(&self) -> &WalkingQp {
        &self.problem
    }
}

/// Where each variable is.
pub mod variable {
    use core::ops::Range;

    /// Joint torques u.
    pub const TORQUES: Range<usize> = 0..6;
    /// The stance-foot wrench (F^fx, F^fz, F^my).
    pub const WRENCH: Range<usize> = 6..9;
    /// F^fx, horizontal force.
    pub const FORCE_X: usize = 6;
    /// F^fz, vertical (normal) force.
    pub const FORCE_Z: usize = 7;
    /// F^my, moment about the ankle axis.
    pub const MOMENT: usize = 8;
    /// ū = (u, F), the variables the dynamics see.
    pub const INPUTS: Range<usize> = 0..9;
    /// The CLF relaxations δ₁ (hip velocity), δ₂ (the four joint outputs), δ₃ (the swing
    /// foot's angle).
    pub const RELAXATIONS: Range<usize> = 9..12;
}

/// Where each equality row is.
pub mod equality {
    use core::ops::Range;

    /// J_h q̈ = 0 for (p_x, p_z, θ_sf): the stance foot does not accelerate.
    pub const CONTACT: Range<usize> = 0..3;
}

/// Where each inequality row is.
pub mod row {
    use core::ops::Range;

    /// CLF1–CLF3: ψ_{i,0} + ψ_{i,1}ᵀ(Āū + L_f) ≤ δ_i.
    pub const CLF: Range<usize> = 0..3;
    /// u_j ≤ u_max, one per joint.
    pub const TORQUE_UPPER: Range<usize> = 3..9;
    /// −u_j ≤ u_max, one per joint.
    pub const TORQUE_LOWER: Range<usize> = 9..15;
    /// Centre of pressure behind the toe (with margin).
    pub const COP_TOE: usize = 15;
    /// Centre of pressure ahead of the heel (with margin).
    pub const COP_HEEL: usize = 16;
    /// F^fx ≤ μ F^fz.
    pub const FRICTION_FORWARD: usize = 17;
    /// −F^fx ≤ μ F^fz.
    pub const FRICTION_BACKWARD: usize = 18;
    /// CBF1–CBF5 (hip velocity, swing foot above f_l, below f_u, stance knee, swing slope).
    pub const CBF: Range<usize> = 19..24;
    /// The new stance foot just after an impact, its wrench F⁺(u) = a + Bu under this
    /// tick's torques relabelled, and the landing's impulse Λ(ū) (feature `stale-rows`): the
    /// rows below, in this order.
    #[cfg(feature = "stale-rows")]
    pub const STALE: Range<usize> = 24..31;
    /// −F⁺z ≤ −F_min: the new stance foot pressed on the ground.
    #[cfg(feature = "stale-rows")]
    pub const STALE_NORMAL: usize = 24;
    /// Its centre of pressure behind the toe (with margin).
    #[cfg(feature = "stale-rows")]
    pub const STALE_COP_TOE: usize = 25;
    /// Its centre of pressure ahead of the heel (with margin).
    #[cfg(feature = "stale-rows")]
    pub const STALE_COP_HEEL: usize = 26;
    /// F⁺x ≤ μ F⁺z.
    #[cfg(feature = "stale-rows")]
    pub const STALE_FRICTION_FORWARD: usize = 27;
    /// −F⁺x ≤ μ F⁺z.
    #[cfg(feature = "stale-rows")]
    pub const STALE_FRICTION_BACKWARD: usize = 28;
    /// Λx ≤ μ_i Λz: the landing's impulse, were this tick's accelerations to hold until it.
    #[cfg(feature = "stale-rows")]
    pub const STALE_IMPACT_FORWARD: usize = 29;
    /// −Λx ≤ μ_i Λz.
    #[cfg(feature = "stale-rows")]
    pub const STALE_IMPACT_BACKWARD: usize = 30;
}

/// The CBFs in row order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Barrier {
    /// CBF1: hip velocity below V_max.
    HipVelocity = 0,
    /// CBF2: swing foot above the lower boundary f_l.
    FootAboveLower = 1,
    /// CBF3: swing foot below the upper boundary f_u.
    FootBelowUpper = 2,
    /// CBF4: stance knee bent (θ_sk > 0).
    StanceKnee = 3,
    /// CBF5: swing-leg slope below its moving bound.
    SwingSlope = 4,
}

impl Barrier {
    /// Every barrier, in row order.
    pub const ALL: [Barrier; 5] = [
        Barrier::HipVelocity,
        Barrier::FootAboveLower,
        Barrier::FootBelowUpper,
        Barrier::StanceKnee,
        Barrier::SwingSlope,
    ];

    /// The barrier's inequality row.
    #[must_use]
    pub const fn row(self) -> usize {
        row::CBF.start + self as usize
    }

    /// A short name for tables and file headers.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Barrier::HipVelocity => "cbf1_hip_velocity",
            Barrier::FootAboveLower => "cbf2_foot_above_lower",
            Barrier::FootBelowUpper => "cbf3_foot_below_upper",
            Barrier::StanceKnee => "cbf4_stance_knee",
            Barrier::SwingSlope => "cbf5_swing_slope",
        }
    }
}

const _: () = {
    assert!(variable::RELAXATIONS.end == VARIABLES);
    assert!(equality::CONTACT.end == EQUALITIES);
    #[cfg(not(feature = "stale-rows"))]
    assert!(row::CBF.end == INEQUALITIES);
    #[cfg(feature = "stale-rows")]
    assert!(row::STALE.start == row::CBF.end && row::STALE.end == INEQUALITIES);
    #[cfg(feature = "stale-rows")]
    assert!(
        row::STALE_NORMAL == row::STALE.start
            && row::STALE_IMPACT_FORWARD == row::STALE_FRICTION_BACKWARD + 1
            && row::STALE_IMPACT_BACKWARD + 1 == row::STALE.end
    );
    assert!(row::TORQUE_UPPER.start == row::CLF.end);
    assert!(row::TORQUE_LOWER.start == row::TORQUE_UPPER.end);
    assert!(row::COP_TOE == row::TORQUE_LOWER.end);
    assert!(row::CBF.start == row::FRICTION_BACKWARD + 1);
};

/// Turns inequality `row` into the inert 0 ≤ 1, the form of a row that the current mode
/// switches off.
pub fn disable_row(problem: &mut WalkingQp, row: usize) {
    if let (Some(a), Some(b)) = (
        problem.ineq_matrix.get_mut(row),
        problem.ineq_rhs.get_mut(row),
    ) {
        *a = [0.0; VARIABLES];
        *b = 1.0;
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
