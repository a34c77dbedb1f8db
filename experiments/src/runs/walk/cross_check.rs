//! The walk's cross-check: every QP the controller solves, solved again by Clarabel (an
//! interior-point method that shares no code with qp-lite), and the comparison kept per
//! tick, with the whole problem and both answers when the two disagree.
//!
//! Owns the observer that the tick calls at each solve and what one comparison records.
//! Does not own the Clarabel translation (`qp-oracle`) or what a summary makes of it.

use controller::walking::layout::{EQUALITIES, VARIABLES, row, variable};
use controller::walking::{TickObserver, WalkingQp, WalkingSolution};
use qp_lite::Problem;
use qp_oracle::{self as oracle, OracleSolution, OracleStatus, relative_difference};

/// The Clarabel comparison of one QP solve.
#[derive(Clone, Debug, PartialEq)]
pub struct OracleCheck {
    /// ‖ū_qp-lite − ū_Clarabel‖∞/(1 + ‖ū_Clarabel‖∞) when both solved.
    pub deviation: Option<f64>,
    /// Whether both reported the same verdict (solved, or infeasible); `None` when Clarabel
    /// reached no verdict at either tolerance (e.g. `InsufficientProgress`), so there is
    /// nothing to agree with.
    pub statuses_agree: Option<bool>,
    /// Clarabel at its 1e-13 reference tolerances did not certify, and the comparison is
    /// with its default 1e-8 tolerances.
    pub reference_failed: bool,
    /// The QP and both answers, kept when the two disagree (in status, or by more than
    /// [`AGREEMENT`] in ū) so that each exception can be examined.
    pub exception: Option<Box<QpException>>,
}

/// How closely qp-lite's ū must agree with Clarabel's (relative, ∞-norm).
pub const AGREEMENT: f64 = 1e-6;

/// A QP on which qp-lite and Clarabel disagree, with what each said.
#[derive(Clone, Debug, PartialEq)]
pub struct QpException {
    /// The problem.
    pub problem: WalkingQp,
    /// qp-lite's status and x.
    pub qp_lite: (qp_lite::Status, Vec<f64>),
    /// qp-lite's worst relative KKT residual at its x.
    pub qp_lite_kkt: f64,
    /// qp-lite's objective.
    pub qp_lite_objective: f64,
    /// Clarabel's status and x.
    pub clarabel: (String, Vec<f64>),
    /// Clarabel's objective.
    pub clarabel_objective: f64,
}

/// Solves every QP the controller solves with Clarabel too, and keeps them if asked.
#[derive(Default)]
pub(super) struct ClarabelObserver {
    pub(super) cross_check: bool,
    pub(super) checks: Vec<OracleCheck>,
    pub(super) recorded: Option<Vec<WalkingQp>>,
}

impl TickObserver for ClarabelObserver {
    fn qp_solved(&mut self, problem: &WalkingQp, solution: &WalkingSolution) {
        if let Some(recorded) = &mut self.recorded {
            recorded.push(*problem);
        }
        if !self.cross_check {
            return;
        }
        let mut reference = solve_reference(problem, true);
        let mut reference_failed = false;
        if reference.status == OracleStatus::Failed {
            reference_failed = true;
            reference = solve_reference(problem, false);
        }
        let ours_solved = solution.status.is_solved();
        let deviation = (ours_solved && reference.status == OracleStatus::Solved).then(|| {
            let inputs = variable::INPUTS;
            relative_difference(&solution.x[inputs.clone()], &reference.x[inputs])
        });
        let statuses_agree = match reference.status {
            OracleStatus::Solved => Some(ours_solved),
            OracleStatus::Infeasible => {
                Some(matches!(solution.status, qp_lite::Status::Infeasible(_)))
            }
            OracleStatus::Failed => None,
        };
        let exception = (statuses_agree != Some(true) || deviation.is_some_and(|d| d > AGREEMENT))
            .then(|| {
                let kkt = qp_lite::KktResiduals::evaluate(
                    problem,
                    &solution.x,
                    &solution.eq_multipliers,
                    &solution.ineq_multipliers,
                );
                Box::new(QpException {
                    problem: *problem,
                    qp_lite: (solution.status, solution.x.to_vec()),
                    qp_lite_kkt: kkt.worst(),
                    qp_lite_objective: solution.objective,
                    clarabel: (format!("{:?}", reference.raw_status), reference.x.clone()),
                    clarabel_objective: reference.objective,
                })
            });
        self.checks.push(OracleCheck {
            deviation,
            statuses_agree,
            reference_failed,
            exception,
        });
    }
}

/// The rows before the stale-torque rows.
const BEFORE_STALE: usize = row::STALE.start;

/// Clarabel's answer to `problem` at its reference tolerances (`tight`) or its defaults;
/// with the stale-torque rows inert (0 ≤ 1, as whenever they
/// are off), Clarabel's of the problem without them, their multipliers zero: rows that change
/// nothing in the solution still move an interior-point method's iterates by round-off, and
/// the cross-check of a walk without the rows is then the one it was before they existed.
pub(crate) fn solve_reference(problem: &WalkingQp, tight: bool) -> OracleSolution {
    let settings = || {
        if tight {
            oracle::reference_settings()
        } else {
            oracle::default_settings()
        }
    };
    let inert = row::STALE
        .clone()
        .all(|r| problem.ineq_matrix[r].iter().all(|a| *a == 0.0) && problem.ineq_rhs[r] == 1.0);
    if !inert {
        return oracle::solve(problem, settings());
    }
    let mut before = Problem::<VARIABLES, EQUALITIES, BEFORE_STALE>::zeroed();
    before.hessian = problem.hessian;
    before.linear = problem.linear;
    before.eq_matrix = problem.eq_matrix;
    before.eq_rhs = problem.eq_rhs;
    before
        .ineq_matrix
        .copy_from_slice(&problem.ineq_matrix[..BEFORE_STALE]);
    before
        .ineq_rhs
        .copy_from_slice(&problem.ineq_rhs[..BEFORE_STALE]);
    let mut solution = oracle::solve(&before, settings());
    solution.ineq_multipliers.resize(row::STALE.end, 0.0);
    solution
}
