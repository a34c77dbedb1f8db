//! Inputs on which the fuzz target (`fuzz/`, `cargo +nightly fuzz run solve`) found a bug,
//! written out as data, with the behaviour the fix gives.

use qp_lite::{Field, Infeasibility, NumericalFault, Problem, Settings, Solver, Status};

fn solve<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
) -> qp_lite::Solution<N, ME, MI> {
    Solver::new(Settings::default())
        .expect("default settings are valid")
        .solve(problem, None)
}

/// A subnormal Hessian (1.26e-321) scales its column by 1/√H₀₀ ≈ 2.8e160, so the rows'
/// scaled squared norms overflow. The row scales came out 0, the rows vanished, and x = 0
/// was reported Solved although it violates 712500·x ≤ −0.0625. Finite data that overflow in
/// the scaling are now a numerical error naming the row.
#[test]
fn rows_that_overflow_once_scaled_are_a_numerical_error_not_an_answer() {
    let mut problem = Problem::<1, 0, 2>::zeroed();
    problem.hessian = [[1.26e-321]];
    problem.ineq_matrix = [[712500.0], [712500.0]];
    problem.ineq_rhs = [-0.0625, -0.0625];
    let solution = solve(&problem);
    assert_eq!(
        solution.status,
        Status::NumericalError(NumericalFault::Overflow {
            field: Field::IneqMatrix,
            row: 0
        })
    );
    assert_eq!(solution.x, [0.0]);
}

/// The same failure in the Hessian (found next to the one above): tiny diagonals scale the
/// columns by 1e150, so the scaled off-diagonal entry 1e10 overflows. The data are finite and
/// symmetric, so this is not invalid input; nor is it a verdict on convexity.
#[test]
fn a_hessian_that_overflows_once_scaled_is_a_numerical_error() {
    let mut problem = Problem::<2, 0, 1>::zeroed();
    problem.hessian = [[1e-300, 1e10], [1e10, 1e-300]];
    problem.ineq_matrix = [[1.0, 1.0]];
    problem.ineq_rhs = [1.0];
    assert_eq!(
        solve(&problem).status,
        Status::NumericalError(NumericalFault::Overflow {
            field: Field::Hessian,
            row: 0
        })
    );
}

/// f = (−1.6875e150, −1.6875e150) equals the equality row, so on x₀ + x₁ = −3.375 the linear
/// term is constant, but in floating point its projection onto the equality's null space is
/// round-off of 1e150: x came out near (7e122, −1.6e121), violating the equality by 100 %
/// and row 0 by 6e271, and was reported Solved. Now refinement sees that it cannot settle.
#[test]
fn an_answer_that_refinement_cannot_settle_is_not_reported_solved() {
    let mut problem = Problem::<2, 1, 3>::zeroed();
    problem.hessian = [[19140.62501, 0.0], [0.0, 1e-5]];
    problem.linear = [-1.6875e150, -1.6875e150];
    problem.eq_matrix = [[-1.6875e150, -1.6875e150]];
    problem.eq_rhs = [5.6953125000000005e150];
    problem.ineq_matrix = [[-1.25e142, -4.1249999999999996e150], [0.0, 0.0], [0.0, 0.0]];
    problem.ineq_rhs = [6.960937521093748e150, 0.0, 0.0];
    let settings = Settings {
        symmetry_tolerance: 0.5,
        ..Settings::default()
    };
    let solution = Solver::new(settings).expect("valid").solve(&problem, None);
    assert_eq!(
        solution.status,
        Status::NumericalError(NumericalFault::Inaccurate),
        "{solution:?}"
    );
}

/// Without equilibration, the unconstrained minimiser −f/H ≈ −1.55e149 is pulled back to
/// x ≥ 0 (row 1) with round-off of 1e133, which the first refinement step removes and a
/// second confirms. The final check skipped its scan because only the second, zero, step was
/// weighed against the margin of the last scan, and x = 0 was reported Solved although it
/// violates x ≥ 1 (row 0). Both steps now count.
#[test]
fn the_final_check_weighs_every_refinement_step_since_the_last_scan() {
    let mut problem = Problem::<1, 0, 2>::zeroed();
    problem.hessian = [[22.97265625]];
    problem.linear = [3.5625e150];
    problem.ineq_matrix = [[-6.2499999999999995e-6], [-5e13]];
    problem.ineq_rhs = [-6.2499999999999995e-6, 0.0];
    for equilibrate in [false, true] {
        let settings = Settings {
            feasibility_tolerance: 1e-15,
            equilibrate,
            ..Settings::default()
        };
        let solution = Solver::new(settings).expect("valid").solve(&problem, None);
        match solution.status {
            // Equilibrated, the rows are alike and x = 1 is found.
            Status::Solved => assert!((solution.x[0] - 1.0).abs() < 1e-12, "{solution:?}"),
            // Unequilibrated, the rows' norms differ by 1e19 and the factor update of row 0
            // degenerates: an honest refusal.
            Status::NumericalError(_) if !equilibrate => {}
            _ => panic!("equilibrate {equilibrate}: {solution:?}"),
        }
    }
}

/// Unequilibrated, three copies of an equality of norm 6568 make ρÑᵀÑ about 1e8 beside a
/// Hessian of order 1. Refinement formed the augmentation as ρÑᵀÑx and −ρÑᵀc apart, whose
/// cancellation left round-off of about 3e-8 in its residual: x₀, x₁, x₂ (equal by symmetry)
/// came out differing by 1.6e-8 (stationarity 4.3e-9). It is now formed as ρÑᵀ(Ñx − c), and
/// x agrees with the equilibrated solve to round-off.
#[test]
fn refinement_forms_the_augmentation_from_the_equality_residual() {
    let mut problem = Problem::<5, 3, 6>::zeroed();
    problem.hessian = [
        [1.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 42.44140625, 41.44140625],
        [0.0, 0.0, 0.0, 41.44140625, 42.44140625],
    ];
    problem.linear = [6.4375, 6.4375, 6.4375, -2.9375, -2.9375];
    problem.eq_matrix = [[-2937.5; 5]; 3];
    problem.eq_rhs = [43144.53125; 3];
    problem.ineq_matrix = [[-2937.5; 5]; 6];
    problem.ineq_matrix[4] = [-0.0029375; 5];
    problem.ineq_rhs = [43147.46875; 6];
    problem.ineq_rhs[4] = 0.04314746875;
    let solve = |equilibrate| {
        let settings = Settings {
            max_iterations: 10,
            feasibility_tolerance: 1e-12,
            dependency_tolerance: 1e-12,
            symmetry_tolerance: 1e-12,
            equilibrate,
        };
        Solver::new(settings).expect("valid").solve(&problem, None)
    };
    let (plain, equilibrated) = (solve(false), solve(true));
    assert_eq!(plain.status, Status::Solved);
    assert_eq!(equilibrated.status, Status::Solved);
    for (p, e) in plain.x.iter().zip(&equilibrated.x) {
        assert!(
            (p - e).abs() <= 1e-13 * (1.0 + e.abs()),
            "{plain:?}\n{equilibrated:?}"
        );
    }
}

/// f₁ = f64::MAX and a row of norm 9e-9 (its row scale ≈ 1e8 times the column scale): the
/// answer is finite in the solver's units, but that row's multiplier overflows once
/// unscaled, and the solve reported Solved with an infinite multiplier. Solved now promises
/// finite numbers.
#[test]
fn an_answer_that_overflows_once_unscaled_is_not_reported_solved() {
    let mut problem = Problem::<2, 1, 3>::zeroed();
    problem.hessian = [
        [1225000000000025.5, 172812524.37890625],
        [172812524.37890625, 49.7578125],
    ];
    problem.linear = [-6.25e148, f64::MAX];
    problem.eq_matrix = [[4.9375, -62500.0]];
    problem.eq_rhs = [-308593.7499997562];
    problem.ineq_matrix = [
        [4.9375, 4.9375],
        [-6.25e-9, -6.25e-9],
        [-687500000.0, 0.0625],
    ];
    problem.ineq_rhs = [29.316406493789064, 0.6874999691406247, -33.63671875];
    let settings = Settings {
        max_iterations: 30,
        ..Settings::default()
    };
    let mut solver = Solver::new(settings).expect("valid");
    let mut every_row = qp_lite::ActiveSet::<3>::empty();
    for row in 0..3 {
        every_row.insert(row).expect("in range");
    }
    for warm in [None, Some(&every_row)] {
        let solution = solver.solve(&problem, warm);
        let finite = solution
            .x
            .iter()
            .chain(&solution.eq_multipliers)
            .chain(&solution.ineq_multipliers)
            .all(|v| v.is_finite());
        assert!(
            finite || solution.status == Status::NumericalError(NumericalFault::AnswerOverflow),
            "warm {}: {solution:?}",
            warm.is_some()
        );
        assert!(!solution.status.is_solved() || finite, "{solution:?}");
    }
}

/// f = (2.5e150, −1.6875e150) and the bound x₀ ≥ 2.625 (row 0, of norm 6e151): the bound is
/// active, so x₀ = 2.625 whatever f. Refinement wrote its step as −JJᵀg + J₁w, subtracting
/// and adding back g's share along the active directions; with g one ulp of 1.8e148 that
/// cancellation swallowed the bound's 363 (scaled), and x₀ = 0 was reported Solved. The step
/// is now J₁α − J₂t₂ with α from the active rows' residuals alone. The one-variable core
/// of it too.
#[test]
fn refinement_keeps_an_active_bound_beside_a_huge_linear_term() {
    let mut problem = Problem::<2, 1, 3>::zeroed();
    problem.hessian = [[19140.62501, 0.0], [0.0, 1e-5]];
    problem.linear = [2.5e150, -1.6875e150];
    problem.eq_matrix = [[0.0, -1.6875e150]];
    problem.eq_rhs = [2.8476562500000002e150];
    problem.ineq_matrix = [[-6.25e151, 0.0], [0.0, 0.0], [0.0, 0.0]];
    problem.ineq_rhs = [-1.640625e152, 0.0, 0.0];
    let settings = Settings {
        symmetry_tolerance: 0.5,
        ..Settings::default()
    };
    let solution = Solver::new(settings).expect("valid").solve(&problem, None);
    assert_eq!(solution.status, Status::Solved);
    assert!((solution.x[0] - 2.625).abs() < 1e-12, "{solution:?}");
    assert!((solution.x[1] + 1.6875).abs() < 1e-12, "{solution:?}");

    let mut core = Problem::<1, 0, 1>::zeroed();
    core.hessian = [[19140.62501]];
    core.linear = [2.5e150];
    core.ineq_matrix = [[-6.25e151]];
    core.ineq_rhs = [-1.640625e152];
    let solution = solve(&core);
    assert_eq!(solution.status, Status::Solved);
    assert_eq!(solution.x, [2.625], "{solution:?}");
}

/// With τ = 1e-300 (valid: positive and below 1), the exact copy 8.5·x₀ = 0 of 4.25·x₀ = 0
/// was called inconsistent because the other equalities' solution had x₀ = −7e-18, round-off.
/// Clarabel solves it; the consistency test now allows the solve's round-off beside τ.
#[test]
fn an_exact_copy_of_an_equality_is_consistent_whatever_the_tolerance() {
    let mut problem = Problem::<2, 3, 3>::zeroed();
    problem.hessian = [[63.015625, 62.015625], [62.015625, 63.015625]];
    problem.linear = [7.875, 7.875];
    problem.eq_matrix = [[4.25, 0.0], [0.0, 0.0], [8.5, 0.0]];
    problem.ineq_matrix = [[0.0, 0.0], [-5.5625, -5.5625], [0.0, 0.0]];
    problem.ineq_rhs = [0.0, -5.5625, 0.0];
    for tolerance in [1e-300, 1e-15, 1e-9] {
        let settings = Settings {
            feasibility_tolerance: tolerance,
            ..Settings::default()
        };
        let solution = Solver::new(settings).expect("valid").solve(&problem, None);
        assert_eq!(solution.status, Status::Solved, "τ = {tolerance:e}");
        // x₀ = 0 and the bound x₀ + x₁ ≥ 1 active: x = (0, 1).
        assert!(solution.x[0].abs() < 1e-12 && (solution.x[1] - 1.0).abs() < 1e-12);
    }
}

/// With dependency_tolerance = 1e-300, the second and third copies of x₀ + x₁ = 1 kept a
/// round-off component outside the first's span, were imposed as independent, and broke the
/// factor (NumericalError on a well-posed problem). Tolerances below 1e-14 now act as 1e-14.
#[test]
fn a_dependency_tolerance_below_round_off_still_finds_exact_copies() {
    let mut problem = Problem::<2, 3, 3>::zeroed();
    problem.hessian = [[63.015625, 20.1796875], [20.1796875, 7.56640625]];
    problem.linear = [7.875, 7.875];
    problem.eq_matrix = [[7.875, 7.875]; 3];
    problem.eq_rhs = [7.875; 3];
    problem.ineq_matrix = [[4.6875, 4.6875], [4.6875, 7.875], [-1.0, 0.0]];
    problem.ineq_rhs = [6.0, 0.0, 7.875];
    let settings = Settings {
        feasibility_tolerance: 1e-15,
        dependency_tolerance: 1e-300,
        ..Settings::default()
    };
    let mut solver = Solver::new(settings).expect("valid");
    let reference = solve(&problem);
    assert_eq!(reference.status, Status::Solved);
    for warm in [None, Some(&qp_lite::ActiveSet::<3>::empty())] {
        let solution = solver.solve(&problem, warm);
        assert_eq!(solution.status, Status::Solved, "{solution:?}");
        for (x, r) in solution.x.iter().zip(&reference.x) {
            assert!((x - r).abs() < 1e-12, "{solution:?}\n{reference:?}");
        }
    }
}

/// Row 0, −6.25e-9·x ≤ −1e300, has row scale 1.6e12 once the column is scaled by 1e-4, so
/// its scaled bound overflows although b is finite. The probe looked at b, the threshold came
/// out NaN, the row never counted as violated, and x = 6e-17 was reported Solved. The probe
/// now looks at the scaled bound.
#[test]
fn a_bound_that_overflows_once_scaled_is_a_numerical_error() {
    let mut problem = Problem::<1, 0, 2>::zeroed();
    problem.hessian = [[1e8]];
    problem.linear = [-6.25e-9];
    problem.ineq_matrix = [[-6.25e-9], [-6.25e-9]];
    problem.ineq_rhs = [-1e300, 6.2500000390625e-9];
    assert_eq!(
        solve(&problem).status,
        Status::NumericalError(NumericalFault::Overflow {
            field: Field::IneqRhs,
            row: 0
        })
    );
}

/// Three cases of one failure, found in the 35-minute run: x is large beside the data (up to
/// 3e10, from cheap variables and a strong linear term), so the active rows hold only to
/// the round-off of nᵀx̃ at that size, and an inactive row parallel to them (a copy of the
/// equality as an inequality, or a multiple of a row) read as violated by that round-off.
/// Added, it was dependent on the active rows with no multiplier to trade, and the problem
/// was called infeasible; Clarabel solves all three. A violation within the round-off of
/// nᵀx̃ no longer counts.
#[test]
fn a_row_violated_only_by_round_off_does_not_make_the_problem_infeasible() {
    let settings = |max_iterations, tolerance| Settings {
        max_iterations,
        feasibility_tolerance: tolerance,
        dependency_tolerance: 1e-12,
        symmetry_tolerance: 1e-12,
        equilibrate: true,
    };
    let mut first = Problem::<2, 1, 3>::zeroed();
    first.hessian = [[0.001, 0.0], [0.0, 0.001]];
    first.linear = [-500000.0, 5.5625];
    first.eq_matrix = [[5.5625, 5.5625]];
    first.eq_rhs = [61.8828125];
    first.ineq_matrix = [[5.5625, 5.5625], [5.5625, 5.5625], [0.0, 0.0]];
    first.ineq_rhs = [67.4453125, 61.8828125, 0.0];
    let solution = Solver::new(settings(2, 1e-12))
        .expect("valid")
        .solve(&first, None);
    assert_eq!(solution.status, Status::Solved, "{solution:?}");
    assert!((solution.x[0] + solution.x[1] - 11.125).abs() < 1e-6);

    let mut second = Problem::<2, 1, 3>::zeroed();
    second.hessian = [[1e-5, 0.0], [0.0, 1e-5]];
    second.linear = [0.0, -625000.0];
    second.eq_matrix = [[-0.625, -0.625]];
    second.eq_rhs = [-0.625];
    second.ineq_matrix = [[7.875, 7.875]; 3];
    second.ineq_rhs = [7.875; 3];
    let mut every_row = qp_lite::ActiveSet::<3>::empty();
    for row in 0..3 {
        every_row.insert(row).expect("in range");
    }
    let mut solver = Solver::new(Settings {
        max_iterations: 10_000,
        ..Settings::default()
    })
    .expect("valid");
    for warm in [None, Some(&every_row)] {
        let solution = solver.solve(&second, warm);
        assert_eq!(solution.status, Status::Solved, "{solution:?}");
        assert!((solution.x[0] + solution.x[1] - 1.0).abs() < 1e-4);
    }

    let mut third = Problem::<5, 3, 6>::zeroed();
    third.hessian = [
        [0.001, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.001, 0.0, 0.0, 0.0],
        [0.0, 0.0, 309.41506250000003, 3.094140625, 3.094140625],
        [0.0, 0.0, 3.094140625, 0.03194140625, 0.03094140625],
        [0.0, 0.0, 3.094140625, 0.03094140625, 0.03194140625],
    ];
    third.linear = [5.875; 5];
    third.eq_matrix = [
        [4.8125, 6.0625, 625.0, 0.0, 0.0],
        [9.625, 12.125, 1250.0, 0.0, 0.0],
        [9.625, 12.125, 1250.0, 0.0, 0.0],
    ];
    third.eq_rhs = [-3.875, -7.75, -7.75];
    third.ineq_matrix = [
        [-2.9375, -2937.5, 2812.5, -2937.5, 7187.5],
        [
            8.62890625,
            8628.90625,
            -8261.71875,
            8628.90625,
            -21113.28125,
        ],
        [6062.5, -62.5, 0.0, 4687.5, 4687.5],
        [62.5, 6312.5, 7312.5, 0.0, 0.0],
        [0.0, 62.5, 0.0, 2562.5, 5875.0],
        [0.0, 125.0, 0.0, 5125.0, 11750.0],
    ];
    third.ineq_rhs = [7250.0, -21296.875, 4687.5, 0.0, 5875.0, 11750.000005875];
    let mut solver = Solver::new(settings(3, 1e-15)).expect("valid");
    let all = {
        let mut set = qp_lite::ActiveSet::<6>::empty();
        for row in 0..6 {
            set.insert(row).expect("in range");
        }
        set
    };
    // As the fuzz target ran it: cold, from every row, from the cold answer's set.
    let cold = solver.solve(&third, None);
    let from_all = solver.solve(&third, Some(&all));
    let again = solver.solve(&third, Some(&cold.active_set));
    for solution in [cold, from_all, again] {
        assert!(
            !matches!(solution.status, Status::Infeasible(_)),
            "{solution:?}"
        );
    }
}

/// A hang, found by the 35-minute run (libFuzzer's 10 s timeout) on the code before the
/// round-off rule above: f₁ = f64::MAX without equilibration; the solve sat in its outer
/// loop, each pass failing the final check without changing the active set, so without
/// counting an iteration. The round-off rule ends this input (NumericalError); the general
/// mechanism (the final check failing on something no change addresses, such as NaN
/// multipliers: NaN is neither ≥ −tol nor < 0) is now bounded too: two passes in a row that
/// change nothing end the solve with NumericalError(Inaccurate). On regression this test
/// hangs rather than fails.
#[test]
fn a_pass_that_changes_nothing_twice_ends_the_solve() {
    let mut problem = Problem::<2, 1, 3>::zeroed();
    problem.hessian = [[1000.0, 0.0], [0.0, 1000.0]];
    problem.linear = [-6.25e-9, f64::MAX];
    problem.eq_matrix = [[-6.25e-9, -6.25e-9]];
    problem.eq_rhs = [7.812499999999999e-17];
    problem.ineq_matrix = [[-6.25e-9, -6.25e-9], [-6.25e-9, 0.0], [4.25, 2.5625]];
    problem.ineq_rhs = [
        6.250000078125e-9,
        6.2500000390625e-9,
        -4.2578124999999996e-8,
    ];
    let settings = Settings {
        equilibrate: false,
        ..Settings::default()
    };
    let mut solver = Solver::new(settings).expect("valid");
    let cold = solver.solve(&problem, None);
    let warm = solver.solve(&problem, Some(&cold.active_set));
    // What this pins is that the solve ends within the cap and does not claim an answer.
    // (It ends Infeasible, which is wrong: x₀ ∈ [−1, −6e-9] is feasible. The path runs
    // through iterates near 1e289, where the dual step's verdict is round-off; open.)
    for solution in [cold, warm] {
        assert!(solution.iterations <= 100);
        assert!(!solution.status.is_solved(), "{solution:?}");
    }
}

/// f₀ = −1e300 beside H ≈ 6e-5 puts the unconstrained minimiser near 1.6e304. The round-off
/// yardsticks (‖x̃‖ for the scan's round-off rule, ‖x̃‖² for "refinement settled") were
/// formed from squares, which overflowed: every violation counted as round-off, every step as
/// settled, and x = (8e303, −8e303), violating row 0 (x₀ ≲ −26) by 100 % and the equality, was
/// reported Solved. Both yardsticks are now √N·max|x̃ₖ|. Found by the 35-minute run
/// (eleven inputs of this kind, x from 1e238 to 1e304).
#[test]
fn round_off_yardsticks_do_not_overflow_for_huge_iterates() {
    let mut problem = Problem::<2, 1, 3>::zeroed();
    problem.hessian = [
        [6.25e-5, -6.250000000000001e-13],
        [-6.250000000000001e-13, 6.25e-5],
    ];
    problem.linear = [-1e300, -6.25e-5];
    problem.eq_matrix = [[-4.875e-8, -4.875e-8]];
    problem.eq_rhs = [-4.875e-8];
    problem.ineq_matrix = [
        [1.8750000000000002e-9, -4.8750000000000003e-17],
        [-4.875e-8, -4.875e-8],
        [-6.249999999999999e-17, -6.249999999999999e-17],
    ];
    problem.ineq_rhs = [-4.875e-8, 0.0, 0.0];
    for equilibrate in [false, true] {
        let settings = Settings {
            feasibility_tolerance: 1e-12,
            dependency_tolerance: 1e-12,
            symmetry_tolerance: 1e-12,
            equilibrate,
            ..Settings::default()
        };
        let solution = Solver::new(settings).expect("valid").solve(&problem, None);
        // The optimum, x ≈ (−26, 27), has a multiplier near 1e308: not reportable either way.
        assert!(
            matches!(solution.status, Status::NumericalError(_)),
            "equilibrate {equilibrate}: {solution:?}"
        );
    }
}

/// Found in the 35-minute run: the copy `1000·x₁ = −937.500006125` of `1000·x₁ = −937.5` is
/// off by 3.2e-9 of ‖a‖ + |b|, beyond τ = 1e-12, yet was accepted as consistent because the
/// round-off allowed beside τ, 8Nε‖n‖‖x̃‖, was generous at ‖x̃‖ = 1e6 (N = 12) in
/// components the row does not touch; the answer missed the copy by that much (KKT equality
/// residual 6.5e-9). The allowance is now 8Nε(Σ|nₖx̃ₖ| + |c|) + 2ε‖n‖‖x̃‖: the copy is
/// inconsistent at τ = 1e-12, redundant at τ = 1e-8, and an exact copy still passes at
/// τ = 1e-300 (the test above).
#[test]
fn a_nudged_copy_of_an_equality_is_not_passed_as_round_off() {
    let mut p: Problem<12, 3, 24> = Problem::zeroed();
    p.hessian = [
        [
            0.11842578125,
            0.07614453125000001,
            -0.0273671875,
            0.07614453125000001,
            0.07614453125000001,
            0.01081640625,
            0.026265625,
            0.026265625,
            0.0661640625,
            0.026265625,
            0.026265625,
            0.026265625,
        ],
        [
            0.07614453125000001,
            0.07714453125,
            0.0,
            0.07614453125000001,
            0.07614453125000001,
            0.01081640625,
            0.026265625,
            0.026265625,
            0.0661640625,
            0.026265625,
            0.026265625,
            0.026265625,
        ],
        [
            -0.0273671875,
            0.0,
            0.05087890625,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            0.07614453125000001,
            0.07614453125000001,
            0.0,
            0.07714453125,
            0.07614453125000001,
            0.01081640625,
            0.026265625,
            0.026265625,
            0.0661640625,
            0.026265625,
            0.026265625,
            0.026265625,
        ],
        [
            0.07614453125000001,
            0.07614453125000001,
            0.0,
            0.07614453125000001,
            0.10341015625,
            0.03708203125,
            0.05253125,
            0.05253125,
            0.0924296875,
            0.05253125,
            0.05253125,
            0.05253125,
        ],
        [
            0.01081640625,
            0.01081640625,
            0.0,
            0.01081640625,
            0.03708203125,
            0.1081953125,
            0.10241015625000001,
            0.09932031250000001,
            0.043613281250000004,
            0.00706640625,
            0.05253125,
            0.05253125,
        ],
        [
            0.026265625,
            0.026265625,
            0.0,
            0.026265625,
            0.05253125,
            0.10241015625000001,
            0.10341015625,
            0.09932031250000001,
            0.05755859375,
            0.00706640625,
            0.05253125,
            0.05253125,
        ],
        [
            0.026265625,
            0.026265625,
            0.0,
            0.026265625,
            0.05253125,
            0.09932031250000001,
            0.09932031250000001,
            0.097421875,
            0.0569296875,
            0.009882812500000001,
            0.05253125,
            0.05253125,
        ],
        [
            0.0661640625,
            0.0661640625,
            0.0,
            0.0661640625,
            0.0924296875,
            0.043613281250000004,
            0.05755859375,
            0.0569296875,
            0.08698828125000001,
            0.03815234375,
            0.047406250000000004,
            0.047406250000000004,
        ],
        [
            0.026265625,
            0.026265625,
            0.0,
            0.026265625,
            0.05253125,
            0.00706640625,
            0.00706640625,
            0.009882812500000001,
            0.03815234375,
            0.09497265625,
            0.05253125,
            0.05253125,
        ],
        [
            0.026265625,
            0.026265625,
            0.0,
            0.026265625,
            0.05253125,
            0.05253125,
            0.05253125,
            0.05253125,
            0.047406250000000004,
            0.05253125,
            0.05353125,
            0.05253125,
        ],
        [
            0.026265625,
            0.026265625,
            0.0,
            0.026265625,
            0.05253125,
            0.05253125,
            0.05253125,
            0.05253125,
            0.047406250000000004,
            0.05253125,
            0.05253125,
            0.05353125,
        ],
    ];
    p.linear = [
        -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, 2.875, -9375.0,
        -0.9375,
    ];
    p.eq_matrix = [
        [
            0.0, 1000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ],
        [
            0.0, 1000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ],
        [
            0.0, 1000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ],
    ];
    p.eq_rhs = [-937.5, -937.5, -937.500006125];
    p.ineq_matrix = [
        [
            -6.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, -5.125, 3.875,
            0.0,
        ],
        [
            -12.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, 7.75,
            0.0,
        ],
        [
            -18.375, -15.375, -15.375, -15.375, -15.375, -15.375, -15.375, -15.375, -15.375,
            -15.375, 11.625, 0.0,
        ],
        [
            -12.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, 7.75,
            0.0,
        ],
        [
            -24.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, 15.5, 0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -24.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, 15.5, 0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -24.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, 15.5, 0.0,
        ],
        [
            -12.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, -10.25, 7.75,
            0.0,
        ],
        [
            -30.625, -25.625, -25.625, -25.625, -25.625, -25.625, -25.625, -25.625, -25.625,
            -25.625, 19.375, 0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -98.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, 62.0, 0.0,
        ],
        [
            -42.875, -35.875, -35.875, -35.875, -35.875, -35.875, -35.875, -35.875, -35.875,
            -35.875, 27.125, 0.0,
        ],
        [
            -36.75, -30.75, -30.75, -30.75, -30.75, -30.75, -30.75, -30.75, -30.75, -30.75, 23.25,
            0.0,
        ],
        [
            -85.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, 54.25,
            0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -98.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, -82.0, 62.0, 0.0,
        ],
        [
            -24.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, -20.5, 15.5, 0.0,
        ],
        [
            -85.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, -71.75, 54.25,
            0.0,
        ],
        [
            -49.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, -41.0, 31.0, 0.0,
        ],
        [
            -104.125, -87.125, -87.125, -87.125, -87.125, -87.125, -87.125, -87.125, -87.125,
            -87.125, 65.875, 0.0,
        ],
        [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    ];
    p.ineq_rhs = [
        46.421875, 92.84375, 139.265625, 92.84375, 185.6875, 371.375, 185.6875, 371.375, 371.375,
        185.6875, 92.84375, 232.109375, 371.375, 742.75, 324.953125, 278.53125, 649.90625, 371.375,
        742.75, 185.6875, 649.90625, 371.375, 789.171875, 0.0,
    ];
    let settings = |tau| Settings {
        max_iterations: 30,
        feasibility_tolerance: tau,
        dependency_tolerance: 1e-10,
        symmetry_tolerance: 1e-12,
        equilibrate: true,
    };
    let strict = Solver::new(settings(1e-12)).expect("valid").solve(&p, None);
    assert_eq!(
        strict.status,
        Status::Infeasible(Infeasibility::InconsistentEqualities { row: 2 }),
        "{strict:?}"
    );
    let loose = Solver::new(settings(1e-8)).expect("valid").solve(&p, None);
    assert_eq!(loose.status, Status::Solved, "{loose:?}");
}

/// Found when the final code replayed the corpus (for coverage): without equilibration the
/// rows' norms run from 6e-9 to 5.5e6, and the round-off rule above took the largest for
/// every row, so row 0 (norm 6e-9) violated by 4.8e-7 at x₀ = −77 counted as round-off and
/// x was reported Solved. A row within that bound is now held to its own norm.
#[test]
fn a_short_row_is_held_to_its_own_round_off() {
    let mut problem = Problem::<5, 3, 6>::zeroed();
    for k in 0..5 {
        problem.hessian[k][k] = 6.75;
    }
    problem.linear = [6.75; 5];
    problem.ineq_matrix = [
        [-6.25e-9, -6.25e-14, 0.0, 0.0, 0.0],
        [-6.25e-9, -5000000.0, -6.25e-9, -2375000.0, -2.375],
        [0.0625, 0.0, 6.6875, 6.6875, 0.0],
        [-2.375, 0.0, -2375000.0, -2.375, -2.375],
        [-2.375, -2.375, -2.375, -2.375, -2.375],
        [-6.25e-9, 3687500.0, -4.9375, 10000.0, 2.5],
    ];
    problem.ineq_rhs = [0.0, -2.375, -4.8125, -2.375, -2.375, 2.5];
    let settings = Settings {
        feasibility_tolerance: 1e-12,
        equilibrate: false,
        ..Settings::default()
    };
    let solution = Solver::new(settings).expect("valid").solve(&problem, None);
    if solution.status == Status::Solved {
        let row = problem.ineq_matrix[0];
        let value: f64 = row.iter().zip(&solution.x).map(|(a, x)| a * x).sum();
        assert!(value <= 1e-18, "row 0 at {value:e}: {solution:?}");
    }
    assert!(
        !matches!(solution.status, Status::Infeasible(_)),
        "{solution:?}"
    );
}
