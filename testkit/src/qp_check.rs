//! The `qp-check` tool: qp-lite against Clarabel on a sequence of AMBER2-shaped problems,
//! as the controller would meet them tick after tick.

use core::fmt;

use qp_lite::{KktResiduals, Settings};

use controller::walking::{WalkingActiveSet, WalkingSolver};
use qp_oracle::{self as oracle, OracleStatus, relative_difference};

use crate::qp_fixtures::ProblemGenerator;

/// qp-lite and Clarabel agree when x differs by at most this (relative, ∞-norm).
pub const AGREEMENT: f64 = 1e-5;

/// What the run found.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// Problems solved.
    pub problems: usize,
    /// Problems qp-lite did not report as solved.
    pub qp_lite_failures: usize,
    /// Problems Clarabel did not report as solved.
    pub clarabel_failures: usize,
    /// Worst ‖x_qp-lite − x_Clarabel‖∞ / (1 + ‖x_Clarabel‖∞).
    pub worst_x_difference: f64,
    /// Worst qp-lite KKT residual (relative), cold or warm.
    pub worst_kkt: f64,
    /// Worst difference between the cold and the warm-started answer.
    pub worst_warm_difference: f64,
    /// Mean and largest active-set changes, cold.
    pub cold_iterations: (f64, u32),
    /// Mean and largest active-set changes, warm-started from the previous problem.
    pub warm_iterations: (f64, u32),
}

impl Summary {
    /// Every problem solved by both, within [`AGREEMENT`].
    #[must_use]
    pub fn all_agree(&self) -> bool {
        self.qp_lite_failures == 0
            && self.worst_x_difference <= AGREEMENT
            && self.worst_warm_difference <= AGREEMENT
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "AMBER2-shaped QPs (12 variables, 3 equalities, 24 inequalities): {}",
            self.problems
        )?;
        writeln!(
            f,
            "  qp-lite not solved:            {}",
            self.qp_lite_failures
        )?;
        writeln!(
            f,
            "  Clarabel not solved:           {}",
            self.clarabel_failures
        )?;
        writeln!(
            f,
            "  worst x difference vs Clarabel: {:.2e}",
            self.worst_x_difference
        )?;
        writeln!(
            f,
            "  worst qp-lite KKT residual:     {:.2e}",
            self.worst_kkt
        )?;
        writeln!(
            f,
            "  worst cold/warm x difference:   {:.2e}",
            self.worst_warm_difference
        )?;
        writeln!(
            f,
            "  active-set changes, cold:       mean {:.2}, max {}",
            self.cold_iterations.0, self.cold_iterations.1
        )?;
        write!(
            f,
            "  active-set changes, warm:       mean {:.2}, max {}",
            self.warm_iterations.0, self.warm_iterations.1
        )
    }
}

/// Runs the check on `problems` problems from `seed`.
#[must_use]
pub fn run(problems: usize, seed: u64) -> Summary {
    let sequence = ProblemGenerator::new(seed).amber2_sequence(problems);
    let Ok(mut solver) = WalkingSolver::new(Settings::default()) else {
        return Summary {
            qp_lite_failures: problems,
            ..Summary::default()
        };
    };
    let mut summary = Summary {
        problems,
        ..Summary::default()
    };
    let mut previous = WalkingActiveSet::empty();
    let (mut cold_total, mut warm_total) = (0u64, 0u64);
    for problem in &sequence {
        let cold = solver.solve(problem, None);
        let warm = solver.solve(problem, Some(&previous));
        previous = warm.active_set;
        if !cold.status.is_solved() || !warm.status.is_solved() {
            summary.qp_lite_failures += 1;
            continue;
        }
        cold_total += u64::from(cold.iterations);
        warm_total += u64::from(warm.iterations);
        summary.cold_iterations.1 = summary.cold_iterations.1.max(cold.iterations);
        summary.warm_iterations.1 = summary.warm_iterations.1.max(warm.iterations);
        for answer in [&cold, &warm] {
            let kkt = KktResiduals::evaluate(
                problem,
                &answer.x,
                &answer.eq_multipliers,
                &answer.ineq_multipliers,
            );
            summary.worst_kkt = summary.worst_kkt.max(kkt.worst());
        }
        summary.worst_warm_difference = summary
            .worst_warm_difference
            .max(relative_difference(&warm.x, &cold.x));
        let reference = oracle::solve(problem, oracle::reference_settings());
        if reference.status == OracleStatus::Solved {
            summary.worst_x_difference = summary
                .worst_x_difference
                .max(relative_difference(&cold.x, &reference.x));
        } else {
            summary.clarabel_failures += 1;
        }
    }
    let solved = (problems - summary.qp_lite_failures).max(1) as f64;
    summary.cold_iterations.0 = cold_total as f64 / solved;
    summary.warm_iterations.0 = warm_total as f64 / solved;
    summary
}
