//! The iteration cap's contract: `Solver::new` refuses a cap that could stop the solve before
//! the equalities are imposed, and a solve stopped by the cap returns a dual-feasible point
//! whose multipliers and active set describe that point.

use qp_lite::{
    ActiveSet, KktResiduals, Problem, Settings, SettingsError, Solution, Solver, Status,
};

/// Hock–Schittkowski 51: five variables, three equalities, H singular (only the equalities
/// make it strictly convex). Optimum x = (1, 1, 1, 1, 1).
fn hs51() -> Problem<5, 3, 0> {
    let mut problem = Problem::<5, 3, 0>::zeroed();
    problem.hessian = [
        [2.0, -2.0, 0.0, 0.0, 0.0],
        [-2.0, 4.0, 2.0, 0.0, 0.0],
        [0.0, 2.0, 2.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 2.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 2.0],
    ];
    problem.linear = [0.0, -4.0, -4.0, -2.0, -2.0];
    problem.eq_matrix = [
        [1.0, 3.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 1.0, -2.0],
        [0.0, 1.0, 0.0, 0.0, -1.0],
    ];
    problem.eq_rhs = [4.0, 0.0, 0.0];
    problem
}

/// Hock–Schittkowski 76: four variables, three general inequalities and x ≥ 0 (rows 3..7).
/// Optimum x = (3/11, 23/11, 0, 6/11) with rows 0 and 5 (x₂ ≥ 0) active.
fn hs76() -> Problem<4, 0, 7> {
    let mut problem = Problem::<4, 0, 7>::zeroed();
    problem.hessian = [
        [2.0, 0.0, -1.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-1.0, 0.0, 2.0, 1.0],
        [0.0, 0.0, 1.0, 1.0],
    ];
    problem.linear = [-1.0, -3.0, 1.0, -1.0];
    problem.ineq_matrix[0] = [1.0, 2.0, 1.0, 1.0];
    problem.ineq_matrix[1] = [3.0, 1.0, 2.0, -1.0];
    problem.ineq_matrix[2] = [0.0, -1.0, -4.0, 0.0];
    problem.ineq_rhs[..3].copy_from_slice(&[5.0, 4.0, -1.5]);
    for k in 0..4 {
        problem.ineq_matrix[3 + k][k] = -1.0;
    }
    problem
}

fn capped(max_iterations: u32) -> Settings {
    Settings {
        max_iterations,
        ..Settings::default()
    }
}

fn set<const MI: usize>(rows: &[usize]) -> ActiveSet<MI> {
    let mut set = ActiveSet::empty();
    for row in rows {
        set.insert(*row).expect("row in range");
    }
    set
}

/// What the docs promise of a `MaxIterations` answer: a dual-feasible point. Stationarity,
/// the equalities and λ_in ≥ 0 hold (to round-off); every inequality carrying a multiplier is
/// in the active set, except at most one (the row being added when the cap struck).
fn assert_dual_feasible<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    solution: &Solution<N, ME, MI>,
    context: &str,
) {
    let residuals = KktResiduals::evaluate(
        problem,
        &solution.x,
        &solution.eq_multipliers,
        &solution.ineq_multipliers,
    );
    assert!(
        residuals.stationarity < 1e-12 && residuals.equality < 1e-12 && residuals.dual < 1e-12,
        "{context}: not dual feasible, {residuals:?}"
    );
    let outside = (0..MI)
        .filter(|row| !solution.active_set.contains(*row) && solution.ineq_multipliers[*row] != 0.0)
        .count();
    assert!(
        outside <= 1,
        "{context}: {outside} rows outside the active set carry a multiplier"
    );
    for row in solution.active_set.iter() {
        let slack: f64 = problem.ineq_matrix[row]
            .iter()
            .zip(&solution.x)
            .map(|(a, x)| a * x)
            .sum::<f64>()
            - problem.ineq_rhs[row];
        assert!(
            slack.abs() < 1e-12,
            "{context}: active row {row} is not at equality (slack {slack:e})"
        );
    }
}

#[test]
fn a_cap_below_the_equality_count_is_refused_by_new() {
    for cap in 1..3 {
        assert_eq!(
            Solver::<5, 3, 0>::new(capped(cap)).err(),
            Some(SettingsError::IterationCapBelowEqualities {
                max_iterations: cap,
                equalities: 3
            })
        );
    }
    // The size-independent check cannot know ME and accepts it.
    assert_eq!(capped(1).validate(), Ok(()));
    assert_eq!(
        capped(1).validate_for(3),
        Err(SettingsError::IterationCapBelowEqualities {
            max_iterations: 1,
            equalities: 3
        })
    );
}

/// HS51 with the smallest cap `new` accepts: the three equality additions, then done.
#[test]
fn hs51_solves_with_a_cap_equal_to_its_equality_count() {
    let mut solver = Solver::<5, 3, 0>::new(capped(3)).expect("cap = ME is accepted");
    let problem = hs51();
    let solution = solver.solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_eq!(solution.iterations, 3);
    for x in solution.x {
        assert!((x - 1.0).abs() < 1e-12, "x = {:?}", solution.x);
    }
}

/// HS76 warm-started from its optimal set {0, 5} with a cap of one: the cap falls between the
/// two imposed rows, where no dual-feasible point has been formed. The answer is the last
/// one that was: the unconstrained minimiser H⁻¹(−f) = (−1, 3, −3, 4), with no row active.
#[test]
fn hs76_warm_start_stopped_inside_the_block_returns_the_unconstrained_minimiser() {
    let problem = hs76();
    let mut solver = Solver::<4, 0, 7>::new(capped(1)).expect("valid");
    let solution = solver.solve(&problem, Some(&set(&[0, 5])));
    assert_eq!(solution.status, Status::MaxIterations);
    assert_eq!(solution.iterations, 1);
    assert!(solution.active_set.is_empty());
    assert_eq!(solution.ineq_multipliers, [0.0; 7]);
    for (x, expected) in solution.x.iter().zip([-1.0, 3.0, -3.0, 4.0]) {
        assert!((x - expected).abs() < 1e-12, "x = {:?}", solution.x);
    }
    assert_dual_feasible(&problem, &solution, "HS76 warm {0, 5}, cap 1");
}

/// With the cap high enough the same warm start imposes both rows and is done.
#[test]
fn hs76_warm_start_from_its_optimal_set_needs_two_iterations() {
    let problem = hs76();
    let mut solver = Solver::<4, 0, 7>::new(capped(2)).expect("valid");
    let solution = solver.solve(&problem, Some(&set(&[0, 5])));
    assert_eq!(solution.status, Status::Solved);
    assert_eq!(solution.iterations, 2);
    let expected = [3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0];
    for (x, e) in solution.x.iter().zip(expected) {
        assert!((x - e).abs() < 1e-12, "x = {:?}", solution.x);
    }
}

/// Every cap from 1 up to what the full solve needs, cold and from several warm starts (right,
/// wrong, partly right): each stop is dual feasible, never beyond the cap, and the cap that
/// suffices gives the optimum.
#[test]
fn every_stop_by_the_cap_is_dual_feasible() {
    let problem = hs76();
    let warm_starts: [Option<ActiveSet<7>>; 5] = [
        None,
        Some(set(&[0, 5])),
        Some(set(&[1, 2, 3, 4, 6])),
        Some(set(&[0, 1, 2])),
        Some(set(&[5, 6])),
    ];
    for warm in &warm_starts {
        let full = Solver::<4, 0, 7>::new(Settings::default())
            .expect("valid")
            .solve(&problem, warm.as_ref());
        assert_eq!(full.status, Status::Solved);
        for cap in 1..=full.iterations + 1 {
            let mut solver = Solver::<4, 0, 7>::new(capped(cap)).expect("valid");
            let solution = solver.solve(&problem, warm.as_ref());
            let context = format!("warm {warm:?}, cap {cap}");
            assert!(solution.iterations <= cap, "{context}");
            if cap >= full.iterations {
                assert_eq!(solution.status, Status::Solved, "{context}");
            } else {
                assert_eq!(solution.status, Status::MaxIterations, "{context}");
                assert_dual_feasible(&problem, &solution, &context);
            }
        }
    }
}

/// The same on HS51 with an inequality added that cuts off its optimum (x₀ ≤ 0.5), so the
/// cap can also fall in the search after the equalities.
#[test]
fn a_stop_after_the_equalities_keeps_them_satisfied() {
    let base = hs51();
    let mut problem = Problem::<5, 3, 2>::zeroed();
    problem.hessian = base.hessian;
    problem.linear = base.linear;
    problem.eq_matrix = base.eq_matrix;
    problem.eq_rhs = base.eq_rhs;
    problem.ineq_matrix = [[1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 1.0]];
    problem.ineq_rhs = [0.5, 1.5];
    let full = Solver::<5, 3, 2>::new(Settings::default())
        .expect("valid")
        .solve(&problem, None);
    assert_eq!(full.status, Status::Solved);
    assert!(
        full.iterations > 4,
        "the search must need more than one step"
    );
    for cap in 3..full.iterations {
        let solution = Solver::<5, 3, 2>::new(capped(cap))
            .expect("valid")
            .solve(&problem, None);
        assert_eq!(solution.status, Status::MaxIterations);
        assert_dual_feasible(&problem, &solution, &format!("cap {cap}"));
    }
}

/// A cold solve whose third change is a partial step: adding row 1 drops row 2 first. Stopped
/// there, x is the Goldfarb–Idnani iterate on the way to row 1, which satisfies stationarity
/// only with row 1's partial multiplier (reported, though row 1 is not yet at equality).
/// (Found by a search over small random problems: before the fix its stationarity residual
/// was 0.93.)
#[test]
fn a_stop_inside_a_partial_step_reports_the_multiplier_of_the_row_being_added() {
    let mut problem = Problem::<2, 0, 3>::zeroed();
    problem.hessian = [[2.5, -1.0], [-1.0, 1.0]];
    problem.linear = [2.0, -1.0];
    problem.ineq_matrix = [[0.5, -1.0], [-0.5, 1.5], [1.0, 0.0]];
    problem.ineq_rhs = [-1.0, 0.0, -1.5];
    let full = Solver::<2, 0, 3>::new(Settings::default())
        .expect("valid")
        .solve(&problem, None);
    assert_eq!(full.status, Status::Solved);
    assert_eq!(full.iterations, 4);
    let stopped = Solver::<2, 0, 3>::new(capped(3))
        .expect("valid")
        .solve(&problem, None);
    assert_eq!(stopped.status, Status::MaxIterations);
    assert_eq!(stopped.iterations, 3);
    // Rows 2 then 0 were added; adding row 1 has just dropped row 2, whose multiplier hit zero.
    assert_eq!(stopped.active_set.iter().collect::<Vec<_>>(), vec![0]);
    assert_eq!(stopped.ineq_multipliers[2], 0.0);
    assert!(stopped.ineq_multipliers[1] > 0.0, "{stopped:?}");
    assert_dual_feasible(&problem, &stopped, "partial step, cap 3");
}
