//! Clarabel as an independent oracle for qp-lite: the same problem, solved by an
//! interior-point method that shares no code or algorithm with the active-set solver.
//!
//! Owns the translation of a [`qp_lite::Problem`] into Clarabel's conic form
//! `min ½xᵀPx + qᵀx s.t. Ax + s = b, s ∈ {0}^ME × R₊^MI`, whose dual `z` has the same sign
//! convention as qp-lite's multipliers (`Px + q + Aᵀz = 0`).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use qp_lite::Problem;

/// Clarabel's own status, which [`OracleSolution::raw_status`] reports.
pub use clarabel::solver::SolverStatus as ClarabelStatus;

/// Clarabel's verdict, reduced to what the cross-check compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OracleStatus {
    /// Solved (or almost solved, to reduced accuracy).
    Solved,
    /// A primal infeasibility certificate was found.
    Infeasible,
    /// Anything else (iteration limit, numerical trouble, dual infeasibility).
    Failed,
}

/// Clarabel's answer in qp-lite's conventions.
#[derive(Clone, Debug)]
pub struct OracleSolution {
    /// The verdict.
    pub status: OracleStatus,
    /// The raw Clarabel status, for reports.
    pub raw_status: SolverStatus,
    /// The minimiser.
    pub x: Vec<f64>,
    /// Multipliers of the equalities.
    pub eq_multipliers: Vec<f64>,
    /// Multipliers of the inequalities (≥ 0).
    pub ineq_multipliers: Vec<f64>,
    /// ½xᵀHx + fᵀx at `x`.
    pub objective: f64,
}

/// Settings tight enough for Clarabel to serve as the reference answer: gap and
/// feasibility at 1e-13, and a static regularisation of 1e-12 (not 1e-8) refined away, since
/// the AMBER2-shaped problems weight their relaxations from 1e-5 to 1e10. With Clarabel's
/// defaults about one answer in five misses its own KKT conditions by more than 1e-8 there.
#[must_use]
pub fn reference_settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: 500,
        tol_gap_abs: 1e-13,
        tol_gap_rel: 1e-13,
        tol_feas: 1e-13,
        tol_ktratio: 1e-12,
        static_regularization_constant: 1e-12,
        iterative_refinement_max_iter: 50,
        iterative_refinement_reltol: 1e-15,
        iterative_refinement_abstol: 1e-15,
        ..DefaultSettings::default()
    }
}

/// Clarabel's own defaults (1e-8 tolerances, verbose off): the second opinion when the
/// reference settings do not converge on a nearly degenerate problem.
#[must_use]
pub fn default_settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    }
}

/// Settings for timing Clarabel as a peer: default accuracy, no presolve, so its data-update
/// path is allowed.
#[must_use]
pub fn benchmark_settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        ..DefaultSettings::default()
    }
}

/// The CSC matrices and vectors of `problem` in Clarabel's form, with every entry of the
/// dense pattern stored (zeros included) so that later data updates always fit.
pub struct ConicData {
    /// Upper triangle of H.
    pub p: CscMatrix<f64>,
    /// f.
    pub q: Vec<f64>,
    /// [A_eq; A_in].
    pub a: CscMatrix<f64>,
    /// [b_eq; b_in].
    pub b: Vec<f64>,
    /// {0}^ME × R₊^MI.
    pub cones: Vec<SupportedConeT<f64>>,
}

impl ConicData {
    /// Translates `problem`.
    #[must_use]
    pub fn new<const N: usize, const ME: usize, const MI: usize>(
        problem: &Problem<N, ME, MI>,
    ) -> Self {
        let mut cones = Vec::new();
        if ME > 0 {
            cones.push(SupportedConeT::ZeroConeT(ME));
        }
        if MI > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(MI));
        }
        let mut data = Self {
            p: dense_upper_pattern(N),
            q: problem.linear.to_vec(),
            a: dense_pattern(ME + MI, N),
            b: problem
                .eq_rhs
                .iter()
                .chain(&problem.ineq_rhs)
                .copied()
                .collect(),
            cones,
        };
        data.p.nzval = hessian_values(problem);
        data.a.nzval = constraint_values(problem);
        data
    }
}

/// The non-zero values of H's upper triangle column by column (the dense upper-triangular pattern of [`ConicData::p`]).
#[must_use]
pub fn hessian_values<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
) -> Vec<f64> {
    let mut values = Vec::with_capacity(N * (N + 1) / 2);
    for col in 0..N {
        for row in 0..=col {
            values.push(problem.hessian[row][col]);
        }
    }
    values
}

/// The values of [A_eq; A_in] in column-major order (the dense pattern of [`ConicData::a`]).
#[must_use]
pub fn constraint_values<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
) -> Vec<f64> {
    let mut values = Vec::with_capacity((ME + MI) * N);
    for col in 0..N {
        values.extend(problem.eq_matrix.iter().map(|row| row[col]));
        values.extend(problem.ineq_matrix.iter().map(|row| row[col]));
    }
    values
}

fn dense_pattern(rows: usize, cols: usize) -> CscMatrix<f64> {
    let colptr = (0..=cols).map(|c| c * rows).collect();
    let rowval = (0..cols).flat_map(|_| 0..rows).collect();
    CscMatrix::new(rows, cols, colptr, rowval, vec![0.0; rows * cols])
}

fn dense_upper_pattern(n: usize) -> CscMatrix<f64> {
    let mut colptr = vec![0];
    let mut rowval = Vec::new();
    for col in 0..n {
        rowval.extend(0..=col);
        colptr.push(rowval.len());
    }
    let count = rowval.len();
    CscMatrix::new(n, n, colptr, rowval, vec![0.0; count])
}

/// Solves `problem` with Clarabel under `settings`.
#[must_use]
pub fn solve<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    settings: DefaultSettings<f64>,
) -> OracleSolution {
    let data = ConicData::new(problem);
    let failed = |raw_status| OracleSolution {
        status: OracleStatus::Failed,
        raw_status,
        x: vec![0.0; N],
        eq_multipliers: vec![0.0; ME],
        ineq_multipliers: vec![0.0; MI],
        objective: f64::NAN,
    };
    let Ok(mut solver) =
        DefaultSolver::new(&data.p, &data.q, &data.a, &data.b, &data.cones, settings)
    else {
        return failed(SolverStatus::Unsolved);
    };
    solver.solve();
    let raw_status = solver.solution.status;
    let status = match raw_status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => OracleStatus::Solved,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            OracleStatus::Infeasible
        }
        _ => OracleStatus::Failed,
    };
    let x: Vec<f64> = solver.solution.x.clone();
    let z = &solver.solution.z;
    let mut x_array = [0.0; N];
    x_array.copy_from_slice(&x);
    OracleSolution {
        status,
        raw_status,
        objective: problem.objective(&x_array),
        eq_multipliers: z[..ME].to_vec(),
        ineq_multipliers: z[ME..].to_vec(),
        x,
    }
}

/// ‖a − b‖∞ / (1 + ‖b‖∞): how far `a` is from the reference `b`.
#[must_use]
pub fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / (1.0 + scale)
}
