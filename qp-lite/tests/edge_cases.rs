//! Hand-made problems, each named for what it tests, with answers worked out by hand.

use qp_lite::{
    ActiveSet, Field, Infeasibility, InvalidInput, KktResiduals, Problem, Settings, SettingsError,
    Solver, Status,
};

const TIGHT: f64 = 1e-12;

fn solver<const N: usize, const ME: usize, const MI: usize>() -> Solver<N, ME, MI> {
    Solver::new(Settings::default()).expect("default settings are valid")
}

fn assert_close<const N: usize>(actual: &[f64; N], expected: &[f64; N], tolerance: f64) {
    for (k, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (a - e).abs() <= tolerance * (1.0 + e.abs()),
            "x[{k}] = {a}, expected {e}"
        );
    }
}

fn assert_kkt<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    solution: &qp_lite::Solution<N, ME, MI>,
) {
    let residuals = KktResiduals::evaluate(
        problem,
        &solution.x,
        &solution.eq_multipliers,
        &solution.ineq_multipliers,
    );
    assert!(residuals.worst() < 1e-12, "KKT residuals {residuals:?}");
}

/// min ½‖x − c‖² with nothing else: x = c.
#[test]
fn unconstrained_problem_returns_the_newton_step() {
    let mut problem = Problem::<3, 0, 0>::zeroed();
    problem.hessian = [[2.0, 0.0, 0.0], [0.0, 4.0, 1.0], [0.0, 1.0, 3.0]];
    problem.linear = [-2.0, -5.0, -4.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    // H x = −f: x0 = 1; [4 1; 1 3][x1 x2] = [5 4] → x1 = 1, x2 = 1.
    assert_close(&solution.x, &[1.0, 1.0, 1.0], TIGHT);
    assert_eq!(solution.iterations, 0);
    assert_kkt(&problem, &solution);
}

/// min x0² + x1² s.t. x0 + x1 = 2: x = (1, 1), λ = −2.
#[test]
fn equality_only_problem_matches_its_kkt_system() {
    let mut problem = Problem::<2, 1, 0>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.eq_matrix = [[1.0, 1.0]];
    problem.eq_rhs = [2.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[1.0, 1.0], TIGHT);
    assert!((solution.eq_multipliers[0] + 2.0).abs() < TIGHT);
}

/// The (4.37) structure in miniature: cost only on x0, x1 fixed by an equality. H is
/// singular; the problem is strictly convex; no regularisation may move the answer.
#[test]
fn semidefinite_hessian_made_strictly_convex_by_equalities_is_solved_exactly() {
    let mut problem = Problem::<2, 1, 1>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 0.0]];
    problem.linear = [-6.0, 0.0];
    problem.eq_matrix = [[1.0, 1.0]];
    problem.eq_rhs = [5.0];
    problem.ineq_matrix = [[1.0, 0.0]];
    problem.ineq_rhs = [2.5];
    // Unconstrained in x0 it would be 3; the bound holds it at 2.5; x1 = 2.5 from the equality.
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[2.5, 2.5], TIGHT);
    // Stationarity: 2·2.5 − 6 + λ_eq + λ_in = 0 and 0 + λ_eq = 0 → λ_in = 1.
    assert!(solution.eq_multipliers[0].abs() < TIGHT);
    assert!((solution.ineq_multipliers[0] - 1.0).abs() < TIGHT);
    assert_kkt(&problem, &solution);
}

#[test]
fn semidefinite_hessian_without_equalities_is_not_strictly_convex() {
    let mut problem = Problem::<2, 0, 1>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, 0.0]];
    problem.ineq_matrix = [[0.0, 1.0]];
    problem.ineq_rhs = [1.0];
    let solution = solver().solve(&problem, None);
    // Variable 1 has no curvature and no equality to supply it.
    assert_eq!(solution.status, Status::NotStrictlyConvex { pivot: 1 });
    assert_eq!(solution.x, [0.0, 0.0]);
}

#[test]
fn indefinite_hessian_is_not_strictly_convex() {
    let mut problem = Problem::<2, 0, 0>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, -1.0]];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::NotStrictlyConvex { pivot: 1 }
    );
}

/// H = diag(1, −1) is indefinite but positive definite on {x1 = x0·0}: the null space of
/// the equality x1 = 1 is the x0 axis. Needs a larger augmentation weight than the first.
#[test]
fn indefinite_hessian_definite_on_the_equality_null_space_is_solved() {
    let mut problem = Problem::<2, 1, 0>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, -1.0]];
    problem.linear = [-1.0, 0.0];
    problem.eq_matrix = [[0.0, 1.0]];
    problem.eq_rhs = [1.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[1.0, 1.0], TIGHT);
    // Stationarity in x1: −1·1 + λ = 0.
    assert!((solution.eq_multipliers[0] - 1.0).abs() < 1e-9);
}

/// The reported case: H = diag(1, −1e7) is definite on the null space of x₁ = 0.5 (the x₀
/// axis) but needs an augmentation weight above 1e7, beyond the old fixed ladder's 1e6.
/// Optimum (1, 0.5); stationarity in x₁: −1e7·0.5 + λ = 0. The same at other curvatures,
/// up to 1e20.
#[test]
fn strong_negative_curvature_across_the_equalities_is_solved() {
    for curvature in [1e2, 1e6, 1e7, 1e10, 1e14, 1e20] {
        let mut problem = Problem::<2, 1, 0>::zeroed();
        problem.hessian = [[1.0, 0.0], [0.0, -curvature]];
        problem.linear = [-1.0, 0.0];
        problem.eq_matrix = [[0.0, 1.0]];
        problem.eq_rhs = [0.5];
        let solution = solver().solve(&problem, None);
        assert_eq!(solution.status, Status::Solved, "curvature {curvature:e}");
        assert_close(&solution.x, &[1.0, 0.5], TIGHT);
        let lambda = 0.5 * curvature;
        assert!(
            (solution.eq_multipliers[0] - lambda).abs() <= 1e-9 * lambda,
            "curvature {curvature:e}: λ = {:e}",
            solution.eq_multipliers[0]
        );
        assert_kkt(&problem, &solution);
    }
}

/// The documented limit of the weight ladder (1e7 times the largest equilibrated Hessian
/// entry, here 1e8): H = [[1, 1e8], [1e8, −1]] is definite on the x₀ axis, the null space
/// of x₁ = 0.5, but only H + ρe₁e₁ᵀ with ρ > 1 + 1e16 is definite. Refused, as documented.
#[test]
fn a_weight_beyond_the_ladder_is_refused_as_not_strictly_convex() {
    let mut problem = Problem::<2, 1, 0>::zeroed();
    problem.hessian = [[1.0, 1e8], [1e8, -1.0]];
    problem.eq_matrix = [[0.0, 1.0]];
    problem.eq_rhs = [0.5];
    assert!(matches!(
        solver().solve(&problem, None).status,
        Status::NotStrictlyConvex { .. }
    ));
}

#[test]
fn nan_in_the_hessian_is_invalid_input_naming_the_entry() {
    let mut problem = Problem::<2, 0, 0>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, f64::NAN]];
    let solution = solver().solve(&problem, None);
    assert_eq!(
        solution.status,
        Status::InvalidInput(InvalidInput::NonFinite {
            field: Field::Hessian,
            row: 1,
            col: 1
        })
    );
    assert_eq!(solution.x, [0.0, 0.0]);
}

#[test]
fn infinity_in_a_right_hand_side_is_invalid_input() {
    let mut problem = Problem::<1, 0, 2>::zeroed();
    problem.hessian = [[1.0]];
    problem.ineq_matrix = [[1.0], [-1.0]];
    problem.ineq_rhs = [1.0, f64::INFINITY];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::InvalidInput(InvalidInput::NonFinite {
            field: Field::IneqRhs,
            row: 1,
            col: 0
        })
    );
}

#[test]
fn asymmetric_hessian_is_invalid_input() {
    let mut problem = Problem::<2, 0, 0>::zeroed();
    problem.hessian = [[1.0, 0.5], [0.4, 1.0]];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::InvalidInput(InvalidInput::AsymmetricHessian { row: 0, col: 1 })
    );
}

/// x0 + x1 = 1 stated three times (once doubled): the copies are redundant.
#[test]
fn consistent_linearly_dependent_equalities_are_redundant() {
    let mut problem = Problem::<2, 3, 0>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.eq_matrix = [[1.0, 1.0], [2.0, 2.0], [1.0, 1.0]];
    problem.eq_rhs = [1.0, 2.0, 1.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[0.5, 0.5], TIGHT);
    assert_kkt(&problem, &solution);
}

#[test]
fn inconsistent_linearly_dependent_equalities_are_infeasible() {
    let mut problem = Problem::<2, 2, 0>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.eq_matrix = [[1.0, 1.0], [2.0, 2.0]];
    problem.eq_rhs = [1.0, 3.0];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::Infeasible(Infeasibility::InconsistentEqualities { row: 1 })
    );
}

#[test]
fn zero_equality_row_with_zero_rhs_is_ignored_and_with_nonzero_rhs_is_infeasible() {
    let mut problem = Problem::<2, 1, 0>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.linear = [-2.0, -2.0];
    assert_close(&solver().solve(&problem, None).x, &[1.0, 1.0], TIGHT);
    problem.eq_rhs = [1e-3];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::Infeasible(Infeasibility::InconsistentEqualities { row: 0 })
    );
}

#[test]
fn zero_inequality_row_is_met_when_its_bound_is_non_negative_and_infeasible_otherwise() {
    let mut problem = Problem::<2, 0, 2>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.linear = [-2.0, -2.0];
    problem.ineq_matrix = [[0.0, 0.0], [1.0, 0.0]];
    problem.ineq_rhs = [0.0, 0.5];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[0.5, 1.0], TIGHT);
    problem.ineq_rhs = [-1e-3, 0.5];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::Infeasible(Infeasibility::Inequality { row: 0 })
    );
}

/// The same bound four times, twice scaled: the multiplier is shared, the answer unchanged.
#[test]
fn duplicated_and_scaled_duplicate_inequalities_give_the_single_row_answer() {
    let mut problem = Problem::<2, 0, 4>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.linear = [-4.0, -4.0];
    problem.ineq_matrix = [[1.0, 0.0], [1.0, 0.0], [3.0, 0.0], [0.5, 0.0]];
    problem.ineq_rhs = [1.0, 1.0, 3.0, 0.5];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[1.0, 2.0], TIGHT);
    // Total force on x0: Σ λ_i a_i0 = 2 (from 2·1 − 4 + Σ = 0).
    let total: f64 = solution
        .ineq_multipliers
        .iter()
        .zip(&problem.ineq_matrix)
        .map(|(l, a)| l * a[0])
        .sum();
    assert!((total - 2.0).abs() < TIGHT);
    assert_kkt(&problem, &solution);
}

/// Five lines through (1, 1) in the plane, the unconstrained minimiser beyond all of them.
#[test]
fn more_constraints_active_than_variables() {
    let mut problem = Problem::<2, 0, 5>::zeroed();
    problem.hessian = [[2.0, 0.0], [0.0, 2.0]];
    problem.linear = [-6.0, -6.0];
    problem.ineq_matrix = [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [2.0, 1.0], [1.0, 2.0]];
    problem.ineq_rhs = [1.0, 1.0, 2.0, 3.0, 3.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[1.0, 1.0], 1e-12);
    assert!(
        solution.active_set.len() <= 2,
        "at most N rows can be held independently"
    );
    assert_kkt(&problem, &solution);
}

#[test]
fn parallel_contradicting_inequalities_are_infeasible() {
    let mut problem = Problem::<2, 0, 2>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, 1.0]];
    problem.ineq_matrix = [[1.0, 0.0], [-1.0, 0.0]];
    problem.ineq_rhs = [-1.0, 0.0]; // x0 ≤ −1 and x0 ≥ 0
    assert!(matches!(
        solver().solve(&problem, None).status,
        Status::Infeasible(Infeasibility::Inequality { .. })
    ));
}

#[test]
fn inequalities_contradicting_the_equalities_are_infeasible() {
    let mut problem = Problem::<2, 1, 1>::zeroed();
    problem.hessian = [[1.0, 0.0], [0.0, 1.0]];
    problem.eq_matrix = [[1.0, 1.0]];
    problem.eq_rhs = [1.0];
    problem.ineq_matrix = [[1.0, 1.0]];
    problem.ineq_rhs = [0.5];
    assert_eq!(
        solver().solve(&problem, None).status,
        Status::Infeasible(Infeasibility::Inequality { row: 0 })
    );
}

/// Cost weights 1e-5 and 1e10 on two relaxations of one constraint, as in Table 5.1:
/// min 1e-5·a² + 1e10·b² s.t. a + b ≥ 1 → a = 1e10/(1e10 + 1e-5), b = 1e-5/(1e10 + 1e-5).
#[test]
fn weights_spanning_fifteen_decades_are_solved_to_full_precision() {
    let (p_small, p_large) = (1e-5, 1e10);
    let mut problem = Problem::<2, 0, 1>::zeroed();
    problem.hessian = [[2.0 * p_small, 0.0], [0.0, 2.0 * p_large]];
    problem.ineq_matrix = [[-1.0, -1.0]];
    problem.ineq_rhs = [-1.0];
    let solution = solver().solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    let a = p_large / (p_large + p_small);
    let b = p_small / (p_large + p_small);
    assert!((solution.x[0] - a).abs() < 1e-15);
    assert!(
        (solution.x[1] - b).abs() < 1e-25,
        "b = {:e}, expected {b:e}",
        solution.x[1]
    );
    assert_kkt(&problem, &solution);
}

fn box_problem() -> Problem<3, 0, 6> {
    // min ½‖x − (2, −2, 0.5)‖² in the unit box: x = (1, −1, 0.5).
    let mut problem = Problem::<3, 0, 6>::zeroed();
    problem.hessian = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    problem.linear = [-2.0, 2.0, -0.5];
    for k in 0..3 {
        problem.ineq_matrix[2 * k][k] = 1.0;
        problem.ineq_rhs[2 * k] = 1.0;
        problem.ineq_matrix[2 * k + 1][k] = -1.0;
        problem.ineq_rhs[2 * k + 1] = 1.0;
    }
    problem
}

#[test]
fn iteration_cap_is_reported_as_max_iterations() {
    let settings = Settings {
        max_iterations: 1,
        ..Settings::default()
    };
    let mut capped = Solver::<3, 0, 6>::new(settings).expect("valid");
    let solution = capped.solve(&box_problem(), None);
    assert_eq!(solution.status, Status::MaxIterations);
    assert_eq!(solution.iterations, 1);
}

#[test]
fn warm_start_from_the_right_set_skips_the_search() {
    let problem = box_problem();
    let mut solver = solver::<3, 0, 6>();
    let cold = solver.solve(&problem, None);
    assert_eq!(cold.status, Status::Solved);
    assert_close(&cold.x, &[1.0, -1.0, 0.5], TIGHT);
    assert_eq!(cold.active_set.iter().collect::<Vec<_>>(), vec![0, 3]);
    let warm = solver.solve(&problem, Some(&cold.active_set));
    assert_eq!(warm.status, Status::Solved);
    assert_close(&warm.x, &cold.x, TIGHT);
    assert_eq!(warm.iterations, 2, "two imposed rows and no search");
}

#[test]
fn warm_start_from_a_wrong_set_still_finds_the_optimum() {
    let problem = box_problem();
    let mut solver = solver::<3, 0, 6>();
    let mut wrong = ActiveSet::<6>::empty();
    for row in [1, 2, 4, 5] {
        wrong.insert(row).expect("in range");
    }
    let warm = solver.solve(&problem, Some(&wrong));
    assert_eq!(warm.status, Status::Solved);
    assert_close(&warm.x, &[1.0, -1.0, 0.5], TIGHT);
    assert_eq!(warm.active_set.iter().collect::<Vec<_>>(), vec![0, 3]);
}

#[test]
fn active_set_rejects_rows_out_of_range() {
    let mut set = ActiveSet::<3>::empty();
    assert_eq!(set.insert(3), Err(3));
    assert!(set.is_empty());
    assert!(!set.contains(7));
}

#[test]
fn settings_outside_their_range_are_rejected_by_new() {
    let zero_cap = Settings {
        max_iterations: 0,
        ..Settings::default()
    };
    assert_eq!(
        Solver::<1, 0, 0>::new(zero_cap).err(),
        Some(SettingsError::ZeroIterationCap)
    );
    let nan = Settings {
        feasibility_tolerance: f64::NAN,
        ..Settings::default()
    };
    assert!(matches!(
        Solver::<1, 0, 0>::new(nan).err(),
        Some(SettingsError::Tolerance {
            name: "feasibility_tolerance",
            value
        }) if value.is_nan()
    ));
    for (settings, name, value) in [
        (
            Settings {
                dependency_tolerance: 0.0,
                ..Settings::default()
            },
            "dependency_tolerance",
            0.0,
        ),
        (
            Settings {
                symmetry_tolerance: 1.0,
                ..Settings::default()
            },
            "symmetry_tolerance",
            1.0,
        ),
        (
            Settings {
                feasibility_tolerance: f64::INFINITY,
                ..Settings::default()
            },
            "feasibility_tolerance",
            f64::INFINITY,
        ),
    ] {
        assert_eq!(
            settings.validate(),
            Err(SettingsError::Tolerance { name, value })
        );
    }
}

#[test]
fn without_equilibration_a_well_scaled_problem_gives_the_same_answer() {
    let settings = Settings {
        equilibrate: false,
        ..Settings::default()
    };
    let mut plain = Solver::<3, 0, 6>::new(settings).expect("valid");
    let solution = plain.solve(&box_problem(), None);
    assert_eq!(solution.status, Status::Solved);
    assert_close(&solution.x, &[1.0, -1.0, 0.5], TIGHT);
}

#[test]
fn status_messages_name_the_problem() {
    let status = Status::InvalidInput(InvalidInput::NonFinite {
        field: Field::EqMatrix,
        row: 2,
        col: 5,
    });
    assert_eq!(
        status.to_string(),
        "invalid input: non-finite value in the equality matrix at (2, 5)"
    );
    let status = Status::Infeasible(Infeasibility::Inequality { row: 4 });
    assert_eq!(
        status.to_string(),
        "infeasible: inequality 4 cannot be met with the active constraints"
    );
    assert_eq!(
        Status::NotStrictlyConvex { pivot: 3 }.to_string(),
        "hessian is not positive definite on the null space of the equalities \
         (pivot 3 of the augmented hessian)"
    );
    assert_eq!(
        SettingsError::Tolerance {
            name: "dependency_tolerance",
            value: -1.0
        }
        .to_string(),
        "dependency_tolerance must be finite, positive and below 1, not -1e0"
    );
    assert_eq!(
        SettingsError::IterationCapBelowEqualities {
            max_iterations: 2,
            equalities: 3
        }
        .to_string(),
        "max_iterations 2 is below the 3 equalities it must impose"
    );
}

/// Every error and status type is a `core::error::Error`, so callers can box or `?` them.
#[test]
fn every_error_type_is_an_error() {
    fn boxed(error: impl std::error::Error + 'static) -> Box<dyn std::error::Error> {
        Box::new(error)
    }
    let errors = [
        boxed(Status::MaxIterations),
        boxed(Infeasibility::InconsistentEqualities { row: 1 }),
        boxed(qp_lite::NumericalFault::DegenerateAdd {
            row: 2,
            equality: false,
        }),
        boxed(InvalidInput::AsymmetricHessian { row: 0, col: 1 }),
        boxed(SettingsError::ZeroIterationCap),
    ];
    let messages: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    assert_eq!(
        messages,
        [
            "iteration cap reached",
            "equality 1 contradicts the equalities before it",
            "adding inequality 2 made the triangular factor singular",
            "hessian is not symmetric at (0, 1)",
            "max_iterations must be at least 1",
        ]
    );
}

/// A solver set up in place from zeroed storage (the firmware's way, no stack copy) solves
/// exactly as one from `new`, cold and warm; a bad setting is refused and changes nothing;
/// and zeroed storage that was never set up answers with a status instead of panicking.
#[test]
fn a_solver_set_up_in_place_is_the_solver_new_builds() {
    // min ½‖x − (2, 2)‖² subject to x0 + x1 = 1 + x2, x0 ≤ 0.2, x2 ≥ 0.
    let mut problem = Problem::<3, 1, 2>::zeroed();
    problem.hessian = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    problem.linear = [-2.0, -2.0, 0.0];
    problem.eq_matrix = [[1.0, 1.0, -1.0]];
    problem.eq_rhs = [1.0];
    problem.ineq_matrix = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];
    problem.ineq_rhs = [0.2, 0.0];
    let mut built = solver::<3, 1, 2>();
    let mut in_place = Solver::<3, 1, 2>::zeroed();
    assert_eq!(
        in_place.solve(&problem, None).status,
        Status::MaxIterations,
        "never set up: a status, no solution"
    );
    in_place.set_up(Settings::default()).unwrap();
    let cold = built.solve(&problem, None);
    assert_eq!(cold.status, Status::Solved);
    let bits = |s: &qp_lite::Solution<3, 1, 2>| {
        let mut v: Vec<u64> = s.x.iter().map(|x| x.to_bits()).collect();
        v.extend(s.ineq_multipliers.iter().map(|x| x.to_bits()));
        v.extend(s.eq_multipliers.iter().map(|x| x.to_bits()));
        v
    };
    assert_eq!(bits(&in_place.solve(&problem, None)), bits(&cold));
    let warm = built.solve(&problem, Some(&cold.active_set));
    assert_eq!(
        bits(&in_place.solve(&problem, Some(&cold.active_set))),
        bits(&warm)
    );
    let bad = Settings {
        max_iterations: 0,
        ..Settings::default()
    };
    assert_eq!(in_place.set_up(bad), Err(SettingsError::ZeroIterationCap));
    assert_eq!(in_place.settings(), &Settings::default(), "left as it was");
    assert_eq!(bits(&in_place.solve(&problem, None)), bits(&cold));
}
