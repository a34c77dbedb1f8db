//! What `feasibility_tolerance` means: a row is met when, in the caller's units,
//! `a·x − b ≤ τ·(‖a‖₂ + |b|)`, whatever the equilibration and whatever the row's scale.

use qp_lite::{Problem, Settings, Solver, Status};

const TAU: f64 = 1e-9;

fn settings(equilibrate: bool) -> Settings {
    Settings {
        feasibility_tolerance: TAU,
        equilibrate,
        ..Settings::default()
    }
}

/// min 1e-5·(x₀ − 1)² + (x₁ − 1)² (the cheap x₀ is what equilibration stretches by
/// 1/√(2e-5) ≈ 224) subject to the one row `scale·(460 x₀ + x₁) ≤ scale·(461 − violation)`,
/// which the unconstrained minimiser (1, 1) violates by `scale·violation`.
fn problem(violation: f64, scale: f64) -> Problem<2, 0, 1> {
    let mut problem = Problem::<2, 0, 1>::zeroed();
    problem.hessian = [[2e-5, 0.0], [0.0, 2.0]];
    problem.linear = [-2e-5, -2.0];
    problem.ineq_matrix = [[460.0 * scale, scale]];
    problem.ineq_rhs = [(461.0 - violation) * scale];
    problem
}

fn violation_at(problem: &Problem<2, 0, 1>, x: &[f64; 2]) -> f64 {
    let row = problem.ineq_matrix[0];
    row[0] * x[0] + row[1] * x[1] - problem.ineq_rhs[0]
}

/// τ·(‖a‖₂ + |b|) for the unscaled row.
fn allowance() -> f64 {
    let p = problem(0.0, 1.0);
    let norm = p.ineq_matrix[0].iter().map(|a| a * a).sum::<f64>().sqrt();
    TAU * (norm + p.ineq_rhs[0].abs())
}

/// The reported case: a violation of 3.1e-5 on a row of norm 460 was accepted, because the
/// tolerance applied to the equilibrated row (norm ≈ 1e5 in the caller's units). It is 34
/// times what τ allows in the caller's units, so the row must now be imposed.
#[test]
fn a_violation_beyond_tau_in_the_callers_units_is_corrected() {
    assert!(3.1e-5 > 30.0 * allowance());
    for equilibrate in [true, false] {
        let p = problem(3.1e-5, 1.0);
        let solution = Solver::new(settings(equilibrate))
            .expect("valid")
            .solve(&p, None);
        assert_eq!(solution.status, Status::Solved);
        assert!(solution.active_set.contains(0), "equilibrate {equilibrate}");
        let left = violation_at(&p, &solution.x);
        assert!(
            left <= allowance(),
            "equilibrate {equilibrate}: violation {left:e} left, τ(‖a‖ + |b|) = {:e}",
            allowance()
        );
    }
}

/// Either side of the boundary, at every row scale and with equilibration on or off: half the
/// allowance is accepted (the row stays inactive, x stays at (1, 1)), twice it is not.
#[test]
fn the_boundary_is_tau_times_row_norm_plus_bound_at_any_row_scale() {
    for scale in [1e-6, 1.0, 1e6] {
        for equilibrate in [true, false] {
            let context = format!("scale {scale:e}, equilibrate {equilibrate}");
            let mut solver = Solver::new(settings(equilibrate)).expect("valid");
            let inside = solver.solve(&problem(0.5 * allowance(), scale), None);
            assert_eq!(inside.status, Status::Solved, "{context}");
            assert!(inside.active_set.is_empty(), "{context}: {inside:?}");
            for x in inside.x {
                assert!((x - 1.0).abs() < 1e-12, "{context}: {:?}", inside.x);
            }
            let beyond = solver.solve(&problem(2.0 * allowance(), scale), None);
            assert_eq!(beyond.status, Status::Solved, "{context}");
            assert!(beyond.active_set.contains(0), "{context}: {beyond:?}");
        }
    }
}

/// A dependent equality is consistent when its residual at the other equalities' solution is
/// within τ(‖a‖ + |b|) in the caller's units, the same rule.
#[test]
fn a_dependent_equality_is_judged_by_the_same_rule() {
    // x₀ + x₁ = 1 twice, the copy scaled by 1e6 and off by a fraction of its allowance or by
    // several times it.
    let copy_norm = 1e6 * 2.0_f64.sqrt();
    let allowance = TAU * (copy_norm + 1e6);
    for (offset, consistent) in [(0.5 * allowance, true), (4.0 * allowance, false)] {
        let mut p = Problem::<2, 2, 0>::zeroed();
        p.hessian = [[2e-5, 0.0], [0.0, 2.0]];
        p.eq_matrix = [[1.0, 1.0], [1e6, 1e6]];
        p.eq_rhs = [1.0, 1e6 + offset];
        for equilibrate in [true, false] {
            let status = Solver::new(settings(equilibrate))
                .expect("valid")
                .solve(&p, None)
                .status;
            assert_eq!(
                status.is_solved(),
                consistent,
                "offset {offset:e}, equilibrate {equilibrate}: {status}"
            );
        }
    }
}
