//! Seeded generators of quadratic programs for the solver cross-checks and benchmarks.
//!
//! Each generator builds a problem whose character is known by construction (feasible or
//! not, degenerate or not, how badly scaled), so a test can say what it expects before any
//! solver runs. Nothing here solves anything.

use controller::walking::layout::{self, WalkingQp, equality, row, variable};
use qp_lite::Problem;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The kinds of problem the cross-check covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ProblemClass {
    /// Positive definite H, unit-scale data, feasible.
    WellScaled,
    /// As `WellScaled`, then variables scaled by 10^±4 and rows by 10^±3.
    BadlyScaled,
    /// H only semi-definite (rank N − ME), made strictly convex by the equalities.
    SemidefiniteWithEqualities,
    /// Duplicated, scaled-duplicate and redundant rows, zero rows, dependent equalities, and
    /// more constraints through the optimum than variables.
    Degenerate,
    /// Infeasible by a Farkas certificate among the inequalities.
    InfeasibleInequalities,
    /// Equalities that contradict each other.
    InfeasibleEqualities,
    /// The shape and conditioning of the AMBER2 CLF-CBF-QP (4.37).
    Amber2Shape,
}

impl ProblemClass {
    /// Every class, in a fixed order.
    pub const ALL: [ProblemClass; 7] = [
        ProblemClass::WellScaled,
        ProblemClass::BadlyScaled,
        ProblemClass::SemidefiniteWithEqualities,
        ProblemClass::Degenerate,
        ProblemClass::InfeasibleInequalities,
        ProblemClass::InfeasibleEqualities,
        ProblemClass::Amber2Shape,
    ];

    /// Whether the class can be built at these sizes: contradicting equalities need an
    /// equality, the AMBER2 shape exists only at 12/3/24.
    #[must_use]
    pub fn applies_to(self, n: usize, me: usize, mi: usize) -> bool {
        match self {
            ProblemClass::InfeasibleEqualities => me >= 1,
            ProblemClass::InfeasibleInequalities => mi >= 1,
            ProblemClass::Amber2Shape => {
                (n, me, mi) == (layout::VARIABLES, layout::EQUALITIES, AMBER2_INEQUALITIES)
            }
            _ => true,
        }
    }

    /// Whether problems of this class are feasible by construction.
    #[must_use]
    pub fn is_feasible(self) -> bool {
        !matches!(
            self,
            ProblemClass::InfeasibleInequalities | ProblemClass::InfeasibleEqualities
        )
    }

    /// Whether the multipliers are unique (the active normals are independent), so that two
    /// solvers' multipliers can be compared.
    #[must_use]
    pub fn has_unique_multipliers(self) -> bool {
        !matches!(self, ProblemClass::Degenerate)
    }

    /// A short name for tables.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ProblemClass::WellScaled => "well-scaled",
            ProblemClass::BadlyScaled => "badly-scaled",
            ProblemClass::SemidefiniteWithEqualities => "psd+equalities",
            ProblemClass::Degenerate => "degenerate",
            ProblemClass::InfeasibleInequalities => "infeasible-ineq",
            ProblemClass::InfeasibleEqualities => "infeasible-eq",
            ProblemClass::Amber2Shape => "amber2-shape",
        }
    }
}

/// A seeded source of problems.
pub struct ProblemGenerator {
    rng: ChaCha8Rng,
}

impl ProblemGenerator {
    /// A generator whose output depends only on `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.rng.random_range(low..high)
    }

    /// A standard normal sample (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u1: f64 = self.rng.random_range(f64::EPSILON..1.0);
        let u2: f64 = self.rng.random_range(0.0..1.0);
        (-2.0 * u1.ln()).sqrt() * (2.0 * core::f64::consts::PI * u2).cos()
    }

    fn index(&mut self, below: usize) -> usize {
        self.rng.random_range(0..below)
    }

    fn vector<const K: usize>(&mut self) -> [f64; K] {
        core::array::from_fn(|_| self.normal())
    }

    /// `MᵀM` for an `rank × N` Gaussian M, plus `shift · I`.
    fn gram<const N: usize>(&mut self, rank: usize, shift: f64) -> [[f64; N]; N] {
        let rows: Vec<[f64; N]> = (0..rank).map(|_| self.vector::<N>()).collect();
        let mut h = [[0.0; N]; N];
        for (i, h_row) in h.iter_mut().enumerate() {
            for (j, h_ij) in h_row.iter_mut().enumerate() {
                *h_ij = rows.iter().map(|m| m[i] * m[j]).sum::<f64>()
                    + if i == j { shift } else { 0.0 };
            }
        }
        h
    }

    /// Fills constraint right-hand sides so that `point` is feasible: equalities exact,
    /// inequalities with a random positive slack.
    fn feasible_rhs<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
        problem: &mut Problem<N, ME, MI>,
        point: &[f64; N],
    ) {
        for (row, rhs) in problem.eq_matrix.iter().zip(problem.eq_rhs.iter_mut()) {
            *rhs = dot(row, point);
        }
        for i in 0..MI {
            // Strictly positive slack: generic problems, with unique multipliers. The
            // degenerate class builds its rows through one point on purpose.
            let slack = self.uniform(0.05, 1.0);
            problem.ineq_rhs[i] = dot(&problem.ineq_matrix[i], point) + slack;
        }
    }

    /// One problem of `class` with the given sizes. Classes that need rows the sizes do not
    /// have degrade gracefully (an infeasible-equalities problem with `ME < 2` makes its one
    /// contradiction out of a zero row).
    pub fn problem<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
        class: ProblemClass,
    ) -> Problem<N, ME, MI> {
        match class {
            ProblemClass::WellScaled => self.well_scaled(),
            ProblemClass::BadlyScaled => {
                let mut problem = self.well_scaled();
                let col: [f64; N] = core::array::from_fn(|_| 10f64.powf(self.uniform(-4.0, 4.0)));
                let eq_rows: [f64; ME] =
                    core::array::from_fn(|_| 10f64.powf(self.uniform(-3.0, 3.0)));
                let in_rows: [f64; MI] =
                    core::array::from_fn(|_| 10f64.powf(self.uniform(-3.0, 3.0)));
                rescale(&mut problem, &col, &eq_rows, &in_rows);
                problem
            }
            ProblemClass::SemidefiniteWithEqualities => {
                let mut problem = self.well_scaled::<N, ME, MI>();
                problem.hessian = self.gram(N.saturating_sub(ME).max(1), 0.0);
                problem
            }
            ProblemClass::Degenerate => self.degenerate(),
            ProblemClass::InfeasibleInequalities => self.infeasible_inequalities(),
            ProblemClass::InfeasibleEqualities => self.infeasible_equalities(),
            ProblemClass::Amber2Shape => self.amber2_shape(),
        }
    }

    fn well_scaled<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
    ) -> Problem<N, ME, MI> {
        let mut problem = Problem::zeroed();
        problem.hessian = self.gram(N, 0.1);
        problem.linear = self.vector();
        for row in problem.eq_matrix.iter_mut() {
            *row = self.vector();
        }
        for row in problem.ineq_matrix.iter_mut() {
            *row = self.vector();
        }
        let point: [f64; N] = self.vector();
        self.feasible_rhs(&mut problem, &point);
        // Pull the unconstrained minimiser away from the feasible point so constraints bind.
        let push: [f64; N] = self.vector();
        for (f, p) in problem.linear.iter_mut().zip(push) {
            *f += 3.0 * p;
        }
        problem
    }

    fn degenerate<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
    ) -> Problem<N, ME, MI> {
        let mut problem = self.well_scaled::<N, ME, MI>();
        let point: [f64; N] = self.vector();
        // Dependent equalities: later rows are multiples or sums of earlier ones.
        for e in 1..ME {
            let source = self.index(e);
            let factor = self.uniform(-2.0, 2.0);
            problem.eq_matrix[e] = problem.eq_matrix[source].map(|v| v * factor);
            if e >= 2 && self.index(2) == 0 {
                let other = self.index(e);
                for k in 0..N {
                    problem.eq_matrix[e][k] += problem.eq_matrix[other][k];
                }
            }
        }
        // Inequalities: a block through `point` (more rows than variables can be active
        // there), then duplicates, scaled duplicates, looser redundant rows and zero rows.
        let through = MI.min(N + 2).max(MI / 2);
        for i in 0..MI {
            let kind = if i < through { 0 } else { self.index(4) };
            match kind {
                1 if i > 0 => {
                    let source = self.index(i);
                    problem.ineq_matrix[i] = problem.ineq_matrix[source];
                }
                2 if i > 0 => {
                    let source = self.index(i);
                    let factor = self.uniform(0.1, 10.0);
                    problem.ineq_matrix[i] = problem.ineq_matrix[source].map(|v| v * factor);
                }
                3 => problem.ineq_matrix[i] = [0.0; N],
                _ => {}
            }
        }
        for (row, rhs) in problem.eq_matrix.iter().zip(problem.eq_rhs.iter_mut()) {
            *rhs = dot(row, &point);
        }
        for i in 0..MI {
            let slack = if i < through {
                0.0
            } else {
                self.uniform(0.0, 0.5)
            };
            problem.ineq_rhs[i] = dot(&problem.ineq_matrix[i], &point) + slack;
        }
        // Push the unconstrained minimiser outwards through the block of rows at `point`.
        let mut outward = [0.0; N];
        for row in problem.ineq_matrix.iter().take(through) {
            for k in 0..N {
                outward[k] += row[k];
            }
        }
        let h_point = mat_vec(&problem.hessian, &point);
        for k in 0..N {
            problem.linear[k] = -h_point[k] - 2.0 * outward[k];
        }
        problem
    }

    fn infeasible_inequalities<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
    ) -> Problem<N, ME, MI> {
        let mut problem = self.well_scaled::<N, ME, MI>();
        if MI == 0 {
            return problem;
        }
        // Farkas: the last row is minus a non-negative combination of some others, with a
        // right-hand side below minus the same combination of theirs.
        let last = MI - 1;
        let mut row = [0.0; N];
        let mut rhs = 0.0;
        let used = (last).clamp(0, N + 1);
        for i in 0..used {
            let weight = self.uniform(0.1, 1.0);
            for k in 0..N {
                row[k] -= weight * problem.ineq_matrix[i][k];
            }
            rhs -= weight * problem.ineq_rhs[i];
        }
        if used == 0 {
            // A single zero row with a negative bound: 0 ≤ −1.
            problem.ineq_matrix[last] = [0.0; N];
            problem.ineq_rhs[last] = -1.0;
            return problem;
        }
        problem.ineq_matrix[last] = row;
        problem.ineq_rhs[last] = rhs - self.uniform(0.1, 1.0);
        problem
    }

    fn infeasible_equalities<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
    ) -> Problem<N, ME, MI> {
        let mut problem = self.well_scaled::<N, ME, MI>();
        match ME {
            0 => {}
            1 => {
                problem.eq_matrix[0] = [0.0; N];
                problem.eq_rhs[0] = 1.0;
            }
            _ => {
                let factor = self.uniform(0.5, 2.0);
                problem.eq_matrix[ME - 1] = problem.eq_matrix[0].map(|v| v * factor);
                problem.eq_rhs[ME - 1] = problem.eq_rhs[0] * factor + self.uniform(0.5, 1.0);
            }
        }
        problem
    }

    /// The structure of (4.37) on the controller's layout
    /// ([`controller::walking::layout`]): variables ū = (u ∈ R⁶, F ∈ R³) and δ ∈ R³, cost
    /// ūᵀĀᵀĀū + 2L_fᵀĀū + δᵀpδ with Ā of rank 6 and p = diag(1, 1e-5, 1e10); three
    /// contact equalities; 3 CLF rows, 12 torque bounds, 2 ZMP, 2 friction and 5 CBF rows.
    /// Needs `N = 12, ME = 3, MI = 24`; other sizes get a well-scaled problem.
    fn amber2_shape<const N: usize, const ME: usize, const MI: usize>(
        &mut self,
    ) -> Problem<N, ME, MI> {
        if (N, ME, MI) != (layout::VARIABLES, layout::EQUALITIES, AMBER2_INEQUALITIES) {
            return self.well_scaled();
        }
        let data = self.amber2_data();
        let mut problem = Problem::<N, ME, MI>::zeroed();
        for i in 0..N {
            for j in 0..N {
                problem.hessian[i][j] = data.hessian[i][j];
            }
            problem.linear[i] = data.linear[i];
        }
        for e in 0..ME {
            for k in 0..N {
                problem.eq_matrix[e][k] = data.eq_matrix[e][k];
            }
            problem.eq_rhs[e] = data.eq_rhs[e];
        }
        for i in 0..MI {
            for k in 0..N {
                problem.ineq_matrix[i][k] = data.ineq_matrix[i][k];
            }
            problem.ineq_rhs[i] = data.ineq_rhs[i];
        }
        problem
    }

    /// A random AMBER2-shaped problem at its native sizes.
    pub fn amber2_data(&mut self) -> WalkingQp {
        let state = Amber2Shape::random(self);
        state.problem()
    }

    /// A slowly varying sequence of AMBER2-shaped problems, as successive control ticks
    /// would produce: the data drift smoothly from one problem to the next.
    pub fn amber2_sequence(&mut self, length: usize) -> Vec<WalkingQp> {
        let start = Amber2Shape::random(self);
        let end = Amber2Shape::random(self);
        (0..length)
            .map(|k| {
                let phase = k as f64 / length.max(1) as f64;
                // A smooth, non-monotone path between two operating points.
                let blend = 0.5 - 0.5 * (core::f64::consts::PI * phase).cos();
                start
                    .blend(
                        &end,
                        blend,
                        0.05 * (6.0 * core::f64::consts::PI * phase).sin(),
                    )
                    .problem()
            })
            .collect()
    }
}

/// The ingredients of an AMBER2-shaped problem, kept so that sequences can interpolate them.
#[derive(Clone)]
struct Amber2Shape {
    /// Ā: output second derivatives per unit of (u, F).
    a_bar: [[f64; 9]; 6],
    l_f: [f64; 6],
    /// Contact rows on (u, F).
    contact: [[f64; 9]; 3],
    /// CLF gradients ψ_{i,1} restricted to the outputs each CLF owns.
    psi1: [[f64; 6]; 3],
    /// CLF residuals ψ_{i,0} + ψ_{i,1}ᵀ(Āū + L_f) at the operating point.
    clf_residual: [f64; 3],
    /// CBF rows on ū and their slack at the operating point.
    cbf: [[f64; 9]; 5],
    cbf_slack: [f64; 5],
    /// A feasible ū: every right-hand side is derived from it, so blends stay feasible.
    point: [f64; 9],
}

/// Torque bound (N·m) and the contact-model constants of (4.37).
/// The AMBER2 shape's inequality rows: the CLF-CBF-QP's 24, through the CBFs (the walking
/// layout has more only with the host's feature `stale-rows`, and the shape is the same).
pub const AMBER2_INEQUALITIES: usize = row::CBF.end;

const U_MAX: f64 = 30.0;
const MU_FRICTION: f64 = 1000.0;
const TOE: f64 = 0.1524;
const HEEL: f64 = 0.0508;
const CLF_WEIGHTS: [f64; 3] = [1.0, 1e-5, 1e10];

impl Amber2Shape {
    fn random(g: &mut ProblemGenerator) -> Self {
        // Columns: torques act through an inverse inertia of order 1..10, contact forces
        // (hundreds of newtons) through one of order 0.01..0.1.
        let mut a_bar = [[0.0; 9]; 6];
        for row in a_bar.iter_mut() {
            for (k, entry) in row.iter_mut().enumerate() {
                let scale = if k < 6 { 3.0 } else { 0.03 };
                *entry = scale * g.normal();
            }
        }
        let mut contact = [[0.0; 9]; 3];
        for row in contact.iter_mut() {
            for (k, entry) in row.iter_mut().enumerate() {
                let scale = if k < 6 { 0.5 } else { 0.01 };
                *entry = scale * g.normal();
            }
        }
        // A physically sensible operating point: torques inside the bounds, the stance foot
        // pressed down (F_z ≈ 280 N, the robot's weight) with the CoP inside the foot.
        let fz = 276.0 * (1.0 + 0.2 * g.normal());
        let mut point = [0.0; 9];
        for u in &mut point[variable::TORQUES] {
            *u = g.uniform(-0.5, 0.5) * U_MAX;
        }
        point[variable::FORCE_X] = 0.2 * fz * g.uniform(-1.0, 1.0);
        point[variable::FORCE_Z] = fz;
        point[variable::MOMENT] = fz * g.uniform(-0.8 * HEEL, 0.8 * TOE);
        let l_f = core::array::from_fn(|_| 40.0 * g.normal());
        let mut psi1 = [[0.0; 6]; 3];
        for (i, row) in psi1.iter_mut().enumerate() {
            let owned: &[usize] = match i {
                0 => &[0],
                1 => &[1, 2, 3, 4],
                _ => &[5],
            };
            for &k in owned {
                row[k] = 100.0 * g.normal();
            }
        }
        // CLF1 and CLF2 (cheap relaxations) may need δ > 0 at the operating point; CLF3 (the
        // foot-flat output, weighted 1e10) is met there with at most a small violation, as in
        // a real gait.
        let clf_residual = [
            g.uniform(-50.0, 50.0),
            g.uniform(-50.0, 50.0),
            g.uniform(-50.0, 1.0),
        ];
        let mut cbf = [[0.0; 9]; 5];
        for row in cbf.iter_mut() {
            // A CBF row is z·(output second derivative): a multiple of one of Ā's rows.
            let output = g.index(6);
            let gain = 5.0 * g.normal();
            for k in 0..9 {
                row[k] = gain * a_bar[output][k];
            }
        }
        let cbf_slack = core::array::from_fn(|_| g.uniform(0.0, 50.0));
        Self {
            a_bar,
            l_f,
            contact,
            psi1,
            clf_residual,
            cbf,
            cbf_slack,
            point,
        }
    }

    fn blend(&self, other: &Self, t: f64, wobble: f64) -> Self {
        let mix = |a: f64, b: f64| (a + t * (b - a)) * (1.0 + wobble);
        fn mix_all<const K: usize>(
            a: &[f64; K],
            b: &[f64; K],
            mix: &impl Fn(f64, f64) -> f64,
        ) -> [f64; K] {
            core::array::from_fn(|k| mix(a[k], b[k]))
        }
        Self {
            a_bar: core::array::from_fn(|i| mix_all(&self.a_bar[i], &other.a_bar[i], &mix)),
            l_f: mix_all(&self.l_f, &other.l_f, &mix),
            contact: core::array::from_fn(|i| mix_all(&self.contact[i], &other.contact[i], &mix)),
            psi1: core::array::from_fn(|i| mix_all(&self.psi1[i], &other.psi1[i], &mix)),
            clf_residual: mix_all(&self.clf_residual, &other.clf_residual, &mix),
            cbf: core::array::from_fn(|i| mix_all(&self.cbf[i], &other.cbf[i], &mix)),
            // Slacks and the operating point blend without the wobble: the point must stay
            // inside the torque, friction and ZMP bounds.
            cbf_slack: mix_all(&self.cbf_slack, &other.cbf_slack, &|a, b| a + t * (b - a)),
            point: mix_all(&self.point, &other.point, &|a, b| a + t * (b - a)),
        }
    }

    fn problem(&self) -> WalkingQp {
        let mut problem = WalkingQp::zeroed();
        let inputs = variable::INPUTS;
        let relaxations = variable::RELAXATIONS;
        // Cost: 2·(½ ūᵀ ĀᵀĀ ū) + 2 L_fᵀĀū + δᵀpδ  →  H = 2·blkdiag(ĀᵀĀ, p), f = (2ĀᵀL_f, 0).
        for i in 0..9 {
            for j in 0..9 {
                problem.hessian[inputs.start + i][inputs.start + j] = 2.0
                    * (0..6)
                        .map(|k| self.a_bar[k][i] * self.a_bar[k][j])
                        .sum::<f64>();
            }
            problem.linear[inputs.start + i] =
                2.0 * (0..6).map(|k| self.a_bar[k][i] * self.l_f[k]).sum::<f64>();
        }
        for (i, p) in CLF_WEIGHTS.iter().enumerate() {
            problem.hessian[relaxations.start + i][relaxations.start + i] = 2.0 * p;
        }
        for (e, contact) in equality::CONTACT.zip(&self.contact) {
            problem.eq_matrix[e][inputs.clone()].copy_from_slice(contact);
            problem.eq_rhs[e] = dot(contact, &self.point);
        }
        let mut output_accel = self.l_f;
        for (o, acc) in output_accel.iter_mut().enumerate() {
            *acc += dot(&self.a_bar[o], &self.point);
        }
        // CLF_i: ψ_{i,0} + ψ_{i,1}ᵀ(Āū + L_f) ≤ δ_i.
        for (i, r) in row::CLF.enumerate() {
            for k in 0..9 {
                problem.ineq_matrix[r][inputs.start + k] =
                    (0..6).map(|o| self.psi1[i][o] * self.a_bar[o][k]).sum();
            }
            problem.ineq_matrix[r][relaxations.start + i] = -1.0;
            // ψ_{i,0} is what makes the residual at the operating point clf_residual[i].
            let psi0 = self.clf_residual[i] - dot(&self.psi1[i], &output_accel);
            problem.ineq_rhs[r] = -psi0 - dot(&self.psi1[i], &self.l_f);
        }
        for (r, joint, sign) in layout::torque_bound_rows() {
            problem.ineq_matrix[r][joint] = sign;
            problem.ineq_rhs[r] = U_MAX;
        }
        // Centre of pressure −l_h F_z ≤ F_my ≤ l_t F_z; friction |F_x| ≤ μ F_z.
        let (fx, fz, my) = (variable::FORCE_X, variable::FORCE_Z, variable::MOMENT);
        problem.ineq_matrix[row::COP_TOE][my] = 1.0;
        problem.ineq_matrix[row::COP_TOE][fz] = -TOE;
        problem.ineq_matrix[row::COP_HEEL][my] = -1.0;
        problem.ineq_matrix[row::COP_HEEL][fz] = -HEEL;
        problem.ineq_matrix[row::FRICTION_FORWARD][fx] = 1.0;
        problem.ineq_matrix[row::FRICTION_FORWARD][fz] = -MU_FRICTION;
        problem.ineq_matrix[row::FRICTION_BACKWARD][fx] = -1.0;
        problem.ineq_matrix[row::FRICTION_BACKWARD][fz] = -MU_FRICTION;
        for ((r, cbf), slack) in row::CBF.zip(&self.cbf).zip(self.cbf_slack) {
            problem.ineq_matrix[r][inputs.clone()].copy_from_slice(cbf);
            problem.ineq_rhs[r] = dot(cbf, &self.point) + slack;
        }
        // Rows after the CBFs (the host's stale-torque rows, feature `stale-rows`) as the
        // controller leaves them off their window: inert.
        for r in AMBER2_INEQUALITIES..layout::INEQUALITIES {
            layout::disable_row(&mut problem, r);
        }
        problem
    }
}

fn rescale<const N: usize, const ME: usize, const MI: usize>(
    problem: &mut Problem<N, ME, MI>,
    col: &[f64; N],
    eq_rows: &[f64; ME],
    in_rows: &[f64; MI],
) {
    // x = S y: H → SHS, f → Sf, A → R A S, b → R b.
    for i in 0..N {
        for j in 0..N {
            problem.hessian[i][j] *= col[i] * col[j];
        }
        problem.linear[i] *= col[i];
    }
    for (e, scale) in eq_rows.iter().enumerate() {
        for k in 0..N {
            problem.eq_matrix[e][k] *= scale * col[k];
        }
        problem.eq_rhs[e] *= scale;
    }
    for (i, scale) in in_rows.iter().enumerate() {
        for k in 0..N {
            problem.ineq_matrix[i][k] *= scale * col[k];
        }
        problem.ineq_rhs[i] *= scale;
    }
}

fn dot<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn mat_vec<const N: usize>(m: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| dot(&m[i], v))
}
