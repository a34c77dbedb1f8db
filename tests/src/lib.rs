//! Shared pieces of the cross-crate tests: the comparison of qp-lite against Clarabel that
//! applies the tolerance table of [`testkit::tolerances`].

use qp_lite::{ActiveSet, KktResiduals, Problem, Settings, Solver, Status};
use qp_oracle::{self as oracle, OracleStatus};
use testkit::qp_fixtures::{ProblemClass, ProblemGenerator};
use testkit::tolerances::{ORACLE_KKT_LIMIT, tolerances};

fn oracle_residuals<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    answer: &oracle::OracleSolution,
) -> f64 {
    let (mut x, mut eq, mut ineq) = ([0.0; N], [0.0; ME], [0.0; MI]);
    x.copy_from_slice(&answer.x);
    eq.copy_from_slice(&answer.eq_multipliers);
    ineq.copy_from_slice(&answer.ineq_multipliers);
    KktResiduals::evaluate(problem, &x, &eq, &ineq).worst()
}

pub use qp_oracle::relative_difference;

/// What one class at one size gave.
#[derive(Clone, Debug, Default)]
pub struct ClassReport {
    /// Problems solved by both and compared.
    pub compared: usize,
    /// Problems both found infeasible.
    pub both_infeasible: usize,
    /// Problems where Clarabel gave no verdict (qp-lite agreeing with the construction).
    pub oracle_failures: usize,
    /// Problems where Clarabel's answer missed its own KKT conditions by more than
    /// [`ORACLE_KKT_LIMIT`]; qp-lite's objective was then checked to be no worse.
    pub oracle_inexact: usize,
    /// Worst relative x difference.
    pub worst_x: f64,
    /// Worst relative objective difference.
    pub worst_objective: f64,
    /// Worst relative multiplier difference (classes with unique multipliers).
    pub worst_multipliers: f64,
    /// Worst qp-lite KKT residual.
    pub worst_kkt: f64,
    /// Worst difference between cold and warm-started answers.
    pub worst_warm: f64,
    /// Most active-set changes in one cold solve.
    pub max_iterations: u32,
}

/// Solves `count` problems of `class` with qp-lite (cold, warm from Clarabel's active set and
/// warm from a wrong set) and with Clarabel, and asserts every entry of the tolerance table.
pub fn cross_check<const N: usize, const ME: usize, const MI: usize>(
    generator: &mut ProblemGenerator,
    class: ProblemClass,
    count: usize,
) -> ClassReport {
    let tolerance = tolerances(class);
    let mut solver =
        Solver::<N, ME, MI>::new(Settings::default()).expect("default settings are valid");
    let mut report = ClassReport::default();
    for index in 0..count {
        let problem: Problem<N, ME, MI> = generator.problem(class);
        let context = format!("{} N={N} ME={ME} MI={MI} #{index}", class.name());
        let ours = solver.solve(&problem, None);
        let theirs = oracle::solve(&problem, oracle::reference_settings());

        if !class.is_feasible() {
            assert!(
                matches!(ours.status, Status::Infeasible(_)),
                "{context}: qp-lite says {}",
                ours.status
            );
            match theirs.status {
                OracleStatus::Infeasible => report.both_infeasible += 1,
                OracleStatus::Failed => report.oracle_failures += 1,
                OracleStatus::Solved => {
                    panic!("{context}: Clarabel solved an infeasible-by-construction problem")
                }
            }
            continue;
        }
        assert_eq!(
            ours.status,
            Status::Solved,
            "{context}: qp-lite failed on a feasible problem"
        );
        let residuals = KktResiduals::evaluate(
            &problem,
            &ours.x,
            &ours.eq_multipliers,
            &ours.ineq_multipliers,
        );
        assert!(
            residuals.worst() <= tolerance.kkt,
            "{context}: KKT {residuals:?}"
        );
        report.worst_kkt = report.worst_kkt.max(residuals.worst());
        report.max_iterations = report.max_iterations.max(ours.iterations);

        // Warm starts change the path, never the answer.
        let mut wrong = ActiveSet::<MI>::empty();
        for row in (0..MI).filter(|row| (row + index) % 3 == 0) {
            wrong.insert(row).expect("in range");
        }
        for warm_set in [ours.active_set, wrong] {
            let warm = solver.solve(&problem, Some(&warm_set));
            assert_eq!(warm.status, Status::Solved, "{context}: warm start failed");
            let residuals = KktResiduals::evaluate(
                &problem,
                &warm.x,
                &warm.eq_multipliers,
                &warm.ineq_multipliers,
            );
            assert!(
                residuals.worst() <= tolerance.kkt,
                "{context}: warm-start KKT {residuals:?}"
            );
            let difference = relative_difference(&warm.x, &ours.x);
            assert!(
                difference <= 1e-8,
                "{context}: warm start moved x by {difference:e}"
            );
            report.worst_warm = report.worst_warm.max(difference);
        }

        if theirs.status != OracleStatus::Solved {
            report.oracle_failures += 1;
            continue;
        }
        let dobj = (ours.objective - theirs.objective).abs() / (1.0 + theirs.objective.abs());
        let oracle_kkt = oracle_residuals(&problem, &theirs);
        if oracle_kkt > ORACLE_KKT_LIMIT {
            // Clarabel stopped short ("almost solved"): it is no reference for x or λ, but its
            // point is feasible, so qp-lite's optimum can be no worse.
            assert!(
                ours.objective
                    <= theirs.objective + tolerance.objective * (1.0 + theirs.objective.abs()),
                "{context}: Clarabel's inexact point is better than qp-lite's optimum"
            );
            report.oracle_inexact += 1;
            continue;
        }
        report.compared += 1;
        let dx = relative_difference(&ours.x, &theirs.x);
        assert!(dx <= tolerance.x, "{context}: x differs by {dx:e}");
        assert!(
            dobj <= tolerance.objective,
            "{context}: objective differs by {dobj:e}"
        );
        report.worst_x = report.worst_x.max(dx);
        report.worst_objective = report.worst_objective.max(dobj);
        if class.has_unique_multipliers() {
            let ours_all: Vec<f64> = ours
                .eq_multipliers
                .iter()
                .chain(&ours.ineq_multipliers)
                .copied()
                .collect();
            let theirs_all: Vec<f64> = theirs
                .eq_multipliers
                .iter()
                .chain(&theirs.ineq_multipliers)
                .copied()
                .collect();
            let dl = relative_difference(&ours_all, &theirs_all);
            assert!(
                dl <= tolerance.multipliers,
                "{context}: multipliers differ by {dl:e}"
            );
            report.worst_multipliers = report.worst_multipliers.max(dl);
        }
    }
    // Clarabel is the reference, not the judge of feasibility (the construction is): it may
    // stall now and then, but not often enough to leave a class unchecked.
    let failures_allowed = count / 20;
    assert!(
        report.oracle_failures + report.oracle_inexact <= failures_allowed,
        "{} N={N}: Clarabel gave no usable answer on {} of {count} problems",
        class.name(),
        report.oracle_failures + report.oracle_inexact
    );
    println!(
        "{:>16} N={N:>2} ME={ME} MI={MI:>2}: {:>4} compared, {:>3} infeasible, {} oracle failures, {} oracle inexact | x {:.1e} obj {:.1e} λ {:.1e} kkt {:.1e} warm {:.1e} | ≤{} iterations",
        class.name(),
        report.compared,
        report.both_infeasible,
        report.oracle_failures,
        report.oracle_inexact,
        report.worst_x,
        report.worst_objective,
        report.worst_multipliers,
        report.worst_kkt,
        report.worst_warm,
        report.max_iterations
    );
    report
}

/// Runs every class at one size and returns how many problems it checked.
pub fn cross_check_all_classes<const N: usize, const ME: usize, const MI: usize>(
    seed: u64,
    per_class: usize,
) -> usize {
    let mut generator = ProblemGenerator::new(seed);
    let mut checked = 0;
    for class in ProblemClass::ALL
        .into_iter()
        .filter(|class| class.applies_to(N, ME, MI))
    {
        let report = cross_check::<N, ME, MI>(&mut generator, class, per_class);
        checked += report.compared
            + report.both_infeasible
            + report.oracle_failures
            + report.oracle_inexact;
    }
    checked
}
