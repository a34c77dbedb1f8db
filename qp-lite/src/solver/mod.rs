//! The Goldfarb–Idnani dual active-set method on fixed-size arrays.
//!
//! This module owns the algorithm and its scratch memory. The data layout lives in
//! [`problem`](crate::problem), the reported outcome in [`status`](crate::status).
//!
//! Its `mod.rs` holds the public [`Solver`] and [`Solution`], the layout of the scratch
//! memory, and [`Solver::solve`], which runs the stages below in order. Each stage names the
//! file of `src/solver/` that holds it, as a further `impl Solver` block.
//!
//! # How a solve goes
//!
//! 1. **Equilibrate** (`equilibrate.rs`). Variables are scaled by `D = diag(1/√H_jj)` and
//!    each constraint row by the inverse of its norm, so weights spanning 1e-5..1e10 become a
//!    unit diagonal.
//! 2. **Make the Hessian definite, exactly** (`hessian.rs`). H may be only semi-definite; it
//!    is the equalities that make the problem strictly convex. On the set `A_eq x = b_eq` the
//!    cost `½xᵀ(H + ρA_eqᵀA_eq)x + (f − ρA_eqᵀb_eq)ᵀx` differs from the original by a
//!    constant, so both have the same minimiser and the same multipliers, and
//!    `H + ρA_eqᵀA_eq` is positive definite exactly when H is positive definite on the null
//!    space of A_eq. This is an augmented Lagrangian, not a regularisation: the answer does
//!    not move. H̄ = LLᵀ is not factored by Cholesky: one Gaussian elimination on `[H̄ | I]`
//!    gives H̄ = L̂DL̂ᵀ and L̂⁻¹ together, so `L⁻ᵀ = L̂⁻ᵀD^{-1/2}` costs whole-row axpys and
//!    one division per pivot.
//! 3. **Goldfarb–Idnani** (`iterate.rs`, with the violation scan; the factor updates in
//!    `factors.rs`). The equalities are imposed first (as the block of step 4) and never
//!    dropped; then the most violated inequality is added, dropping active ones whose
//!    multiplier would turn negative. The factors `J = L⁻ᵀQ` and `R` are updated in O(N²)
//!    per change: one Householder reflection per addition (a single square root on the
//!    critical path), Givens rotations per removal. The dual objective rises strictly with
//!    every non-zero step, so the method terminates; the iteration cap makes the worst case
//!    explicit.
//! 4. **Warm start** (`warm_start.rs`). The equalities and the previous active set are
//!    imposed as one block: each independent row is appended to the factors, then x and the
//!    multipliers come from `t = Jᵀf̄` and two triangular solves (no violation scans, no
//!    intermediate steps, and no unconstrained minimiser for the answer to cancel against).
//!    Constraints whose multiplier came out negative are released one by one along the exact
//!    parametric path, and step 3 continues from there.
//! 5. **Refine and check** (`refine.rs`, with the answer in the caller's units). x and the
//!    multipliers are recomputed from the final active set against the unfactored data (one
//!    Newton step on its optimality conditions), then primal and dual feasibility are
//!    checked; a pass that fails the check continues. Primal feasibility is the caller's:
//!    `a·x − b ≤ τ(‖a‖ + |b|)` in unscaled units, read in the scaled ones through each row's
//!    scale (see `in_threshold`).
//!
//! The code is written for latency as much as for operation count: at N = 12 a solve is a
//! chain of short reductions, so dot products keep four partial sums and divisions on the
//! critical path are replaced by stored reciprocals. No index can fail: loops over the
//! active positions are bounded by `n_active.min(N)`, a bound the compiler can see, and
//! `.ci/panic-check` verifies on the linked Cortex-M7 code that no panic is left.

mod equilibrate;
mod factors;
mod hessian;
mod iterate;
mod refine;
mod warm_start;

use crate::active_set::ActiveSet;
use crate::problem::Problem;
use crate::settings::Settings;
use crate::status::{SettingsError, Status};
use hessian::Factorization;

/// The result of one solve, in the caller's units.
///
/// On any status other than [`Status::Solved`], `x` must not be applied without the caller's
/// own fallback. What it is then:
///
/// - [`Status::MaxIterations`]: the last dual-feasible iterate. With the multipliers returned
///   it satisfies stationarity (`Hx + f + A_eqᵀλ_eq + A_inᵀλ_in = 0`) and the equalities, with
///   `λ_in ≥ 0`; only inequalities may be violated. It minimises the cost subject to the
///   equalities, the rows of `active_set` at equality and, when the cap fell while an
///   inequality p was being added, p held at its current value: p's multiplier is then in
///   `ineq_multipliers` although p is not in `active_set`. A cap that falls while warm-start
///   rows are being imposed or released (points that are not dual feasible: an imposed row's
///   multiplier may be negative until it is released) gives the minimiser subject to the
///   equalities alone, with an empty `active_set`.
///
///   The cap is at least `ME` ([`Solver::new`] refuses less) and each equality counts once,
///   so the equalities are always in.
/// - [`Status::Infeasible`] and [`Status::NumericalError`]: the iterate at which the solve
///   stopped.
/// - [`Status::InvalidInput`] and [`Status::NotStrictlyConvex`]: zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution<const N: usize, const ME: usize, const MI: usize> {
    /// What happened.
    pub status: Status,
    /// The minimiser.
    pub x: [f64; N],
    /// Multipliers λ_eq of the equalities (zero for rows found redundant).
    pub eq_multipliers: [f64; ME],
    /// Multipliers λ_in ≥ 0 of the inequalities (zero for rows outside `active_set`, except
    /// the row being added when [`Status::MaxIterations`] stopped the solve).
    /// With them `Hx + f + A_eqᵀλ_eq + A_inᵀλ_in = 0`.
    pub ineq_multipliers: [f64; MI],
    /// The inequalities held at equality; pass it to the next solve to warm-start.
    pub active_set: ActiveSet<MI>,
    /// Active-set changes made (additions, removals and warm-start releases).
    pub iterations: u32,
    /// ½xᵀHx + fᵀx at `x`.
    pub objective: f64,
}

impl<const N: usize, const ME: usize, const MI: usize> Solution<N, ME, MI> {
    fn failed(status: Status) -> Self {
        Self {
            status,
            x: [0.0; N],
            eq_multipliers: [0.0; ME],
            ineq_multipliers: [0.0; MI],
            active_set: ActiveSet::empty(),
            iterations: 0,
            objective: 0.0,
        }
    }
}

/// Which constraint sits at a position of the active set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Row {
    Equality(usize),
    Inequality(usize),
}

/// Per variable, the ulps a computed nᵀx̃ may be off by (relative to ‖n‖‖x̃‖ + |c|).
const ROUND_OFF: f64 = 8.0 * f64::EPSILON;

/// The solver: settings plus every byte of scratch memory a solve needs, sized by the const
/// generics. Construct it once (outside the control loop) and call [`Solver::solve`] each tick.
#[derive(Clone, Debug)]
pub struct Solver<const N: usize, const ME: usize, const MI: usize> {
    settings: Settings,
    /// D: variable scaling, x = D x̃.
    col_scale: [f64; N],
    /// D⁻¹, and its largest entry: a scaled normal n = −e·(a∘D) gives back e‖a‖ = ‖n∘D⁻¹‖.
    col_unscale: [f64; N],
    unscale_max: f64,
    /// Row scaling of the equalities.
    eq_scale: [f64; ME],
    /// Row scaling of the inequalities.
    in_scale: [f64; MI],
    /// Scaled equality normals in Goldfarb–Idnani form `nᵀx̃ = c` (n = −E a D, c = −E b).
    eq_normal: [[f64; N]; ME],
    eq_bound: [f64; ME],
    /// Scaled inequality normals in Goldfarb–Idnani form `nᵀx̃ ≥ c`.
    in_normal: [[f64; N]; MI],
    in_bound: [f64; MI],
    /// The feasibility test of an inactive inequality, a·x − b ≤ τ(‖a‖ + |b|) in the caller's
    /// units, reads nᵀx̃ ≥ c − τ(e‖a‖ + |c|) here (nᵀx̃ − c = −e(a·x − b), e the row scale).
    /// e‖a‖ costs a pass over the row, so it is bracketed instead: `in_threshold` is
    /// c − τ|c| (above the true threshold) and `in_threshold_low` c − τ(s + |c|) with
    /// s ≥ e‖a‖ (below it); only a value between the two needs e‖a‖, which is then formed.
    in_threshold: [f64; MI],
    in_threshold_low: [f64; MI],
    /// The largest ‖n_i‖ of the scaled inequality normals (1 when equilibrated).
    in_norm_max: f64,
    /// From the last violation scan that found none: the smallest distance of an inactive
    /// slack to its violation threshold.
    scan_margin: f64,
    /// ‖Δx‖ of the last refinement step, and ‖x̃‖₁ (≥ ‖x̃‖₂, and free of overflow in
    /// squares) after it.
    refine_step: f64,
    refined_size: f64,
    /// H̄ = DHD + ρÃ_eqᵀÃ_eq (row-major, both triangles), then overwritten by its packed
    /// elimination (see `eliminate_in_place` in `hessian.rs`).
    elimination: [[f64; N]; N],
    /// f̄ = Df − ρÃ_eqᵀb̃_eq.
    lin: [f64; N],
    /// D^{-1/2} of H̄ = L̂DL̂ᵀ, left by the elimination.
    inverse_sqrt_pivot: [f64; N],
    /// J, stored by columns: `j[col][row]`.
    j: [[f64; N]; N],
    /// R, upper triangular, stored by columns: `r[col][row]`; what lies below its diagonal
    /// is unspecified and never read.
    r: [[f64; N]; N],
    /// 1/R[k][k], so the triangular solves on the critical path multiply instead of divide.
    r_inverse_diagonal: [f64; N],
    r_norm: f64,
    x: [f64; N],
    /// The augmented-Lagrangian weight ρ in use.
    rho: f64,
    /// Multipliers by active position.
    u: [f64; N],
    active: [Row; N],
    n_active: usize,
    n_active_eq: usize,
    in_active: [bool; MI],
    eq_redundant: [bool; ME],
    d: [f64; N],
    /// ‖d₁‖² and ‖d₂‖² of the current d (split at the active count), left by `project`.
    d_inside_squared: f64,
    d_outside_squared: f64,
    z: [f64; N],
    dual_step: [f64; N],
    iterations: u32,
    /// The inequality being added, and its multiplier so far, when the cap stopped the search
    /// in the middle of that addition (the iterate is dual feasible only with it).
    pending: Option<(usize, f64)>,
}

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// Validates `settings` (including, through [`Settings::validate_for`], that the iteration
    /// cap covers the `ME` equalities) and reserves the scratch memory.
    pub fn new(settings: Settings) -> Result<Self, SettingsError> {
        let mut solver = Self::zeroed();
        solver.set_up(settings)?;
        Ok(solver)
    }

    /// A solver's storage with every byte zero, settings included, to be set up in place by
    /// [`Solver::set_up`]. For a firmware: a `static` initialised with it lies in `.bss`
    /// (no flash), and setting it up in place puts no copy of its kilobytes on the stack, as
    /// [`Solver::new`]'s return value would. Its zero settings are not valid (a zero
    /// iteration cap), so before `set_up` a [`Solver::solve`] answers with a status, never a
    /// panic, but not a solution: set it up first.
    #[must_use]
    pub const fn zeroed() -> Self {
        Self {
            settings: Settings::ZEROED,
            col_scale: [0.0; N],
            col_unscale: [0.0; N],
            unscale_max: 0.0,
            eq_scale: [0.0; ME],
            in_scale: [0.0; MI],
            eq_normal: [[0.0; N]; ME],
            eq_bound: [0.0; ME],
            in_normal: [[0.0; N]; MI],
            in_bound: [0.0; MI],
            in_threshold: [0.0; MI],
            in_threshold_low: [0.0; MI],
            in_norm_max: 0.0,
            scan_margin: 0.0,
            refine_step: 0.0,
            refined_size: 0.0,
            elimination: [[0.0; N]; N],
            lin: [0.0; N],
            inverse_sqrt_pivot: [0.0; N],
            j: [[0.0; N]; N],
            r: [[0.0; N]; N],
            r_inverse_diagonal: [0.0; N],
            r_norm: 0.0,
            x: [0.0; N],
            rho: 0.0,
            u: [0.0; N],
            active: [Row::Equality(0); N],
            n_active: 0,
            n_active_eq: 0,
            in_active: [false; MI],
            eq_redundant: [false; ME],
            d: [0.0; N],
            d_inside_squared: 0.0,
            d_outside_squared: 0.0,
            z: [0.0; N],
            dual_step: [0.0; N],
            iterations: 0,
            pending: None,
        }
    }

    /// Validates `settings` (as [`Solver::new`] does) and sets the solver up in place,
    /// exactly as [`Solver::new`] builds one. On an error the solver is left as it was.
    pub fn set_up(&mut self, settings: Settings) -> Result<(), SettingsError> {
        settings.validate_for(ME)?;
        self.settings = settings;
        self.col_scale = [1.0; N];
        self.col_unscale = [1.0; N];
        self.unscale_max = 1.0;
        self.eq_scale = [1.0; ME];
        self.in_scale = [1.0; MI];
        self.eq_normal = [[0.0; N]; ME];
        self.eq_bound = [0.0; ME];
        self.in_normal = [[0.0; N]; MI];
        self.in_bound = [0.0; MI];
        self.in_threshold = [0.0; MI];
        self.in_threshold_low = [0.0; MI];
        self.in_norm_max = 0.0;
        self.scan_margin = 0.0;
        self.refine_step = f64::INFINITY;
        self.refined_size = 0.0;
        self.elimination = [[0.0; N]; N];
        self.lin = [0.0; N];
        self.inverse_sqrt_pivot = [0.0; N];
        self.j = [[0.0; N]; N];
        self.r = [[0.0; N]; N];
        self.r_inverse_diagonal = [0.0; N];
        self.r_norm = 1.0;
        self.x = [0.0; N];
        self.rho = 0.0;
        self.u = [0.0; N];
        self.active = [Row::Equality(0); N];
        self.n_active = 0;
        self.n_active_eq = 0;
        self.in_active = [false; MI];
        self.eq_redundant = [false; ME];
        self.d = [0.0; N];
        self.d_inside_squared = 0.0;
        self.d_outside_squared = 0.0;
        self.z = [0.0; N];
        self.dual_step = [0.0; N];
        self.iterations = 0;
        self.pending = None;
        Ok(())
    }

    /// The settings this solver was built with.
    #[must_use]
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Solves `problem`. With `warm_start`, those inequality rows are tried as the active set
    /// first (typically the previous control tick's [`Solution::active_set`]); the answer is
    /// the same either way, only the work differs.
    ///
    /// Never panics; every failure is a [`Status`].
    pub fn solve(
        &mut self,
        problem: &Problem<N, ME, MI>,
        warm_start: Option<&ActiveSet<MI>>,
    ) -> Solution<N, ME, MI> {
        // Validation rides on the set-up passes, which read every number anyway: a NaN or
        // infinity anywhere reaches a row norm, a bound, f̄ or H̄, and the symmetry of H is
        // compared where both triangles are loaded. Only when a probe trips is the problem
        // scanned, to name the entry.
        let rows_finite = self.load_scaled(problem);
        let factored = self.factor_augmented_hessian(problem);
        if !rows_finite || factored == Factorization::Suspicious {
            if let Err(why) = problem.validate(self.settings.symmetry_tolerance) {
                return Solution::failed(Status::InvalidInput(why));
            }
            // Valid data that tripped a probe overflowed in the scaling.
            return Solution::failed(Status::NumericalError(self.find_overflow(problem)));
        }
        if let Factorization::NotDefinite { pivot } = factored {
            return Solution::failed(Status::NotStrictlyConvex { pivot });
        }
        self.start_with_empty_active_set();

        let status = match self.run(problem, warm_start) {
            Ok(()) => Status::Solved,
            Err(status) => status,
        };
        self.unscaled_solution(problem, status)
    }

    /// The active count, which never exceeds N (`add_active` refuses the N+1-th row); the
    /// `min` says so to the compiler, which then drops every bounds check of the loops over
    /// the active positions (the panic check in `.ci/run` holds it to that).
    fn active_count(&self) -> usize {
        self.n_active.min(N)
    }

    /// The equalities' share of the active positions, which come first.
    fn equality_count(&self) -> usize {
        self.n_active_eq.min(self.active_count())
    }

    fn normal_ref(&self, row: Row) -> Option<(&[f64; N], f64)> {
        match row {
            Row::Equality(index) => self
                .eq_normal
                .get(index)
                .zip(self.eq_bound.get(index).copied()),
            Row::Inequality(index) => self
                .in_normal
                .get(index)
                .zip(self.in_bound.get(index).copied()),
        }
    }

    fn normal(&self, row: Row) -> ([f64; N], f64) {
        self.normal_ref(row)
            .map_or(([0.0; N], 0.0), |(normal, bound)| (*normal, bound))
    }
}
