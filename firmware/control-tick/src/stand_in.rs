//! The stand-in controller, until `controller::walking::WalkingController` lands: joint PD
//! plus gravity compensation toward the step's latched joint angles q⁺, passed through one
//! qp-lite solve of a problem with the shape of the thesis's (4.37) — 12 variables, 3
//! contact equalities, 24 inequalities — built from the measured state every tick.
//!
//! Owns the stand-in's problem and its fallback. It is not a walking controller: its rows
//! have the right structure and real data (the inertia matrix, the contact constraint,
//! sliding-surface CLFs, second-order joint-limit CBFs) so that the tick costs about what a
//! real one will, and so that the HIL test exercises a full solve on the target.
//!
//! # The problem
//!
//! Variables x = (u ∈ R⁶, F = (F^fx, F^fz, F^my), δ ∈ R³). With the stance foot held,
//! q̈ = D⁻¹(Bu + J_hᵀF − H) is affine in x. Minimise w‖u − u_ref‖² + Σ p_g δ_g², where
//! u_ref = G_joints − k_p(θ − θ⁺) − k_d θ̇, subject to
//! - J_h q̈ = 0 (3 equalities: the stance foot does not accelerate);
//! - 3 CLF rows V̇_g ≤ −λV_g + δ_g, V_g = Σ_{j∈g} (θ̇_j + c e_j)², groups (θ_sa, θ_sk),
//!   (θ_sh, θ_nsh, θ_nsk), (θ_nsa);
//! - 12 torque bounds |u_i| ≤ u_max; 2 centre-of-pressure rows (heel to toe); 2 friction
//!   rows |F^fx| ≤ μF^fz;
//! - 5 CBF rows ḧ + k₁ḣ + k₀h ≥ 0 for h = θ_sk, θ_nsk, θ_max − θ_sk, θ_max − θ_nsk and
//!   φ_max − φ_torso.

use controller::ParameterError;
use controller::biped::{BipedModel, BipedParameters, Coordinates, index};
use controller::nalgebra::{Cholesky, SMatrix};
use qp_lite::{ActiveSet, Problem, Settings, SettingsError, Solver, Status};

use crate::{ControlStatus, Diagnostics, Part, Probe, QpStatus, State, TickController, TickOutput};

const N: usize = 12;
const ME: usize = 3;
const MI: usize = 24;
const JOINTS: usize = 6;
/// Column of F^fx in x; F^fz and F^my follow.
const WRENCH: usize = 6;
/// Column of δ₁ in x.
const RELAXATION: usize = 9;
/// Inequality rows, in the order of the README's (4.37) count.
const CLF_ROWS: usize = 0;
const TORQUE_ROWS: usize = 3;
const COP_ROWS: usize = 15;
const FRICTION_ROWS: usize = 17;
const CBF_ROWS: usize = 19;
/// The CLF each joint's error belongs to.
const CLF_GROUP: [usize; JOINTS] = [0, 0, 1, 1, 1, 2];

/// The stand-in's QP.
pub type StandInProblem = Problem<N, ME, MI>;

/// Gains and limits of the stand-in. `Default` is what the firmware runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandInSettings {
    /// Proportional gain, N·m/rad.
    pub kp: f64,
    /// Derivative gain, N·m·s/rad.
    pub kd: f64,
    /// Weight w of ‖u − u_ref‖².
    pub torque_weight: f64,
    /// |u_i| ≤ this, N·m.
    pub torque_limit: f64,
    /// Friction coefficient μ.
    pub friction: f64,
    /// Sliding-surface slope c of the CLFs, 1/s.
    pub clf_slope: f64,
    /// Decay rate λ of the CLF condition, 1/s.
    pub clf_decay: f64,
    /// Weights p of δ² (thesis Table 5.1).
    pub relaxation_weights: [f64; 3],
    /// k₀ of the CBF condition, 1/s².
    pub barrier_k0: f64,
    /// k₁ of the CBF condition, 1/s.
    pub barrier_k1: f64,
    /// Largest knee angle, rad.
    pub knee_max: f64,
    /// Largest torso angle φ_torso, rad.
    pub torso_max: f64,
    /// Solver settings.
    pub qp: Settings,
}

impl Default for StandInSettings {
    fn default() -> Self {
        Self {
            kp: 300.0,
            kd: 30.0,
            torque_weight: 1.0,
            torque_limit: 71.5,
            friction: 0.8,
            clf_slope: 10.0,
            clf_decay: 10.0,
            relaxation_weights: [1.0, 1e-5, 1e10],
            barrier_k0: 100.0,
            barrier_k1: 20.0,
            knee_max: 2.5,
            torso_max: 0.5,
            qp: Settings::default(),
        }
    }
}

impl StandInSettings {
    /// Checks every gain and limit is finite and positive.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let positive = [
            ("kp", self.kp),
            ("kd", self.kd),
            ("torque_weight", self.torque_weight),
            ("torque_limit", self.torque_limit),
            ("friction", self.friction),
            ("clf_slope", self.clf_slope),
            ("clf_decay", self.clf_decay),
            ("relaxation_weights[0]", self.relaxation_weights[0]),
            ("relaxation_weights[1]", self.relaxation_weights[1]),
            ("relaxation_weights[2]", self.relaxation_weights[2]),
            ("barrier_k0", self.barrier_k0),
            ("barrier_k1", self.barrier_k1),
            ("knee_max", self.knee_max),
            ("torso_max", self.torso_max),
        ];
        for (name, value) in positive {
            ParameterError::require_positive(name, value)?;
        }
        Ok(())
    }
}

/// Why a [`StandIn`] could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum StandInError {
    /// A model parameter or gain is out of range.
    Parameter(ParameterError),
    /// The solver settings are out of range.
    Solver(SettingsError),
}

impl core::fmt::Display for StandInError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Parameter(e) => write!(f, "stand-in controller: {e}"),
            Self::Solver(e) => write!(f, "stand-in controller's solver: {e}"),
        }
    }
}

/// Joint PD + gravity compensation through one 12/3/24 QP solve per tick (module docs).
#[derive(Clone, Debug)]
pub struct StandIn {
    model: BipedModel,
    settings: StandInSettings,
    solver: Solver<N, ME, MI>,
    problem: StandInProblem,
    warm: ActiveSet<MI>,
    /// The last torques returned: what a non-finite state gets.
    held: [f64; JOINTS],
}

impl StandIn {
    /// Validates the model parameters and settings and reserves the solver's memory.
    pub fn new(
        parameters: BipedParameters,
        settings: StandInSettings,
    ) -> Result<Self, StandInError> {
        let model = BipedModel::new(parameters).map_err(StandInError::Parameter)?;
        settings.validate().map_err(StandInError::Parameter)?;
        let solver = Solver::new(settings.qp).map_err(StandInError::Solver)?;
        Ok(Self {
            model,
            settings,
            solver,
            problem: StandInProblem::zeroed(),
            warm: ActiveSet::empty(),
            held: [0.0; JOINTS],
        })
    }

    /// Builds the controller directly in `slot` (a static's, on the MCU) and returns it.
    ///
    /// For the MCU's RAM budget: `new` returns the whole ~15 KiB controller by value, and
    /// the compiler does not build it in place when that value is then moved into a static,
    /// so boot needs a 15 KiB stack temporary; filling the slot field by field leaves only
    /// the solver (qp-lite's `Solver::new` returns it by value) as a temporary.
    pub fn new_in(
        slot: &mut Option<Self>,
        parameters: BipedParameters,
        settings: StandInSettings,
    ) -> Result<&mut Self, StandInError> {
        let model = BipedModel::new(parameters).map_err(StandInError::Parameter)?;
        settings.validate().map_err(StandInError::Parameter)?;
        let solver = Solver::new(settings.qp).map_err(StandInError::Solver)?;
        Ok(slot.insert(Self {
            model,
            settings,
            solver,
            problem: StandInProblem::zeroed(),
            warm: ActiveSet::empty(),
            held: [0.0; JOINTS],
        }))
    }

    /// The problem of the last tick that got as far as building one.
    #[must_use]
    pub fn problem(&self) -> &StandInProblem {
        &self.problem
    }

    fn fallback(&mut self, u_ref: &[f64; JOINTS], why: QpStatus, x: &[f64; N]) -> TickOutput {
        let limit = self.settings.torque_limit;
        // max/min rather than clamp: clamp panics when its bounds are out of order, and the
        // compiler cannot see that `limit` was validated positive.
        let torques = u_ref.map(|u| u.max(-limit).min(limit));
        self.held = torques;
        self.warm = ActiveSet::empty();
        TickOutput {
            torques,
            status: ControlStatus::Fallback,
            diagnostics: Diagnostics {
                qp_status: why,
                ..diagnostics_of(x, &[0.0; 5], 0)
            },
        }
    }
}

fn diagnostics_of(x: &[f64; N], barriers: &[f64; 5], iterations: u32) -> Diagnostics {
    Diagnostics {
        wrench: [x[WRENCH], x[WRENCH + 1], x[WRENCH + 2]],
        barriers: *barriers,
        clf_relaxations: [x[RELAXATION], x[RELAXATION + 1], x[RELAXATION + 2]],
        qp_iterations: iterations,
        qp_status: QpStatus::NotRun,
    }
}

fn clear<const R: usize>(rows: &mut [[f64; N]; R]) {
    for row in rows.iter_mut() {
        row.fill(0.0);
    }
}

fn finite(state: &State) -> bool {
    state.time.is_finite()
        && state
            .q
            .iter()
            .chain(&state.qd)
            .chain(&state.q_plus)
            .all(|v| v.is_finite())
}

impl TickController for StandIn {
    fn tick<P: Probe>(&mut self, state: &State, probe: &mut P) -> TickOutput {
        probe.enter(Part::Model);
        if !finite(state) {
            probe.enter(Part::Finish);
            return TickOutput {
                torques: self.held,
                status: ControlStatus::InvalidState,
                diagnostics: Diagnostics::empty(),
            };
        }
        let s = self.settings;
        let q = Coordinates::from(state.q);
        let qd = Coordinates::from(state.qd);
        let gravity = self.model.bias_forces(&q, &Coordinates::zeros());
        let bias = self.model.bias_forces(&q, &qd);
        let mut u_ref = [0.0; JOINTS];
        for (i, u) in u_ref.iter_mut().enumerate() {
            let j = index::JOINT_START + i;
            *u = gravity[j] - s.kp * (state.q[j] - state.q_plus[j]) - s.kd * state.qd[j];
        }
        let Some(cholesky) = Cholesky::new(self.model.mass_matrix(&q)) else {
            probe.enter(Part::Finish);
            return self.fallback(&u_ref, QpStatus::NotRun, &[0.0; N]);
        };
        let d_inv: SMatrix<f64, 9, 9> = cholesky.inverse();
        let drift = d_inv * bias;
        // q̈_r = accel[r]·x − drift_r: torques enter through B (columns 3..9 of D⁻¹), the
        // wrench through J_hᵀ (columns 0..3).
        let mut accel = [[0.0; N]; 9];
        for (r, row) in accel.iter_mut().enumerate() {
            for k in 0..JOINTS {
                row[k] = d_inv[(r, index::JOINT_START + k)];
            }
            for k in 0..3 {
                row[WRENCH + k] = d_inv[(r, k)];
            }
        }

        probe.enter(Part::QpAssembly);
        let p = &mut self.problem;
        // Cleared field by field: `*p = Problem::zeroed()` builds a 4 KiB temporary on the
        // stack first.
        clear(&mut p.hessian);
        p.linear.fill(0.0);
        clear(&mut p.eq_matrix);
        p.eq_rhs.fill(0.0);
        clear(&mut p.ineq_matrix);
        p.ineq_rhs.fill(0.0);
        for i in 0..JOINTS {
            p.hessian[i][i] = 2.0 * s.torque_weight;
            p.linear[i] = -2.0 * s.torque_weight * u_ref[i];
        }
        for g in 0..3 {
            p.hessian[RELAXATION + g][RELAXATION + g] = 2.0 * s.relaxation_weights[g];
        }
        for r in 0..ME {
            p.eq_matrix[r] = accel[r];
            p.eq_rhs[r] = drift[r];
        }
        for i in 0..JOINTS {
            p.ineq_matrix[TORQUE_ROWS + 2 * i][i] = 1.0;
            p.ineq_rhs[TORQUE_ROWS + 2 * i] = s.torque_limit;
            p.ineq_matrix[TORQUE_ROWS + 2 * i + 1][i] = -1.0;
            p.ineq_rhs[TORQUE_ROWS + 2 * i + 1] = s.torque_limit;
        }
        // Centre of pressure (F^my − aF^fx)/F^fz within [−heel, toe].
        let foot = self.model.parameters().foot;
        let (fx, fz, my) = (WRENCH, WRENCH + 1, WRENCH + 2);
        p.ineq_matrix[COP_ROWS][my] = 1.0;
        p.ineq_matrix[COP_ROWS][fx] = -foot.ankle_height;
        p.ineq_matrix[COP_ROWS][fz] = -foot.toe;
        p.ineq_matrix[COP_ROWS + 1][my] = -1.0;
        p.ineq_matrix[COP_ROWS + 1][fx] = foot.ankle_height;
        p.ineq_matrix[COP_ROWS + 1][fz] = -foot.heel;
        p.ineq_matrix[FRICTION_ROWS][fx] = 1.0;
        p.ineq_matrix[FRICTION_ROWS][fz] = -s.friction;
        p.ineq_matrix[FRICTION_ROWS + 1][fx] = -1.0;
        p.ineq_matrix[FRICTION_ROWS + 1][fz] = -s.friction;

        probe.enter(Part::Clfs);
        // V_g = Σ η_j², η_j = θ̇_j + c e_j; V̇_g = Σ 2η_j(θ̈_j + c θ̇_j).
        let mut rate_terms = [0.0; 3];
        let mut values = [0.0; 3];
        for (i, &g) in CLF_GROUP.iter().enumerate() {
            let j = index::JOINT_START + i;
            let e = state.q[j] - state.q_plus[j];
            let eta = state.qd[j] + s.clf_slope * e;
            // `g` comes from a table, so the compiler cannot see it is below 3: `get` keeps
            // a bounds-check panic out of the image (the firmware's panic check).
            let (Some(v), Some(r), Some(row)) = (
                values.get_mut(g),
                rate_terms.get_mut(g),
                p.ineq_matrix.get_mut(CLF_ROWS + g),
            ) else {
                continue;
            };
            *v += eta * eta;
            *r += 2.0 * eta * (s.clf_slope * state.qd[j] - drift[j]);
            for (a, &c) in row.iter_mut().zip(&accel[j]) {
                *a += 2.0 * eta * c;
            }
        }
        for g in 0..3 {
            p.ineq_matrix[CLF_ROWS + g][RELAXATION + g] = -1.0;
            p.ineq_rhs[CLF_ROWS + g] = -s.clf_decay * values[g] - rate_terms[g];
        }

        probe.enter(Part::Cbfs);
        // h = aᵀq + b; ḧ + k₁ḣ + k₀h ≥ 0 ⇔ −aᵀ(accel·x) ≤ k₁ḣ + k₀h − aᵀdrift. Each a is a
        // full coefficient vector so that every sum is a zip over fixed arrays (no index that
        // could be out of bounds, as the firmware's panic check requires).
        let unit = |c: usize, sign: f64| {
            let mut a = [0.0; 9];
            if let Some(v) = a.get_mut(c) {
                *v = sign;
            }
            a
        };
        let mut torso = [0.0; 9];
        for c in [index::SF, index::SA, index::SK, index::SH] {
            if let Some(v) = torso.get_mut(c) {
                *v = -1.0;
            }
        }
        let barriers: [([f64; 9], f64); 5] = [
            (unit(index::SK, 1.0), 0.0),
            (unit(index::NSK, 1.0), 0.0),
            (unit(index::SK, -1.0), s.knee_max),
            (unit(index::NSK, -1.0), s.knee_max),
            (torso, s.torso_max),
        ];
        let mut barrier_values = [0.0; 5];
        let cbf_rows = p
            .ineq_matrix
            .iter_mut()
            .zip(p.ineq_rhs.iter_mut())
            .skip(CBF_ROWS);
        for ((a, offset), ((row, rhs), value)) in
            barriers.iter().zip(cbf_rows.zip(barrier_values.iter_mut()))
        {
            let dot = |v: &[f64]| a.iter().zip(v).map(|(a, v)| a * v).sum::<f64>();
            let h = offset + dot(&state.q);
            let hd = dot(&state.qd);
            let drift_term = dot(drift.as_slice());
            for (&coefficient, accel_row) in a.iter().zip(&accel) {
                for (entry, &m) in row.iter_mut().zip(accel_row) {
                    *entry -= coefficient * m;
                }
            }
            *value = h;
            *rhs = s.barrier_k1 * hd + s.barrier_k0 * h - drift_term;
        }

        probe.enter(Part::QpSolve);
        let solution = self.solver.solve(&self.problem, Some(&self.warm));

        probe.enter(Part::Finish);
        if solution.status != Status::Solved {
            return self.fallback(&u_ref, solution.status.into(), &solution.x);
        }
        self.warm = solution.active_set;
        let x = &solution.x;
        let torques = [x[0], x[1], x[2], x[3], x[4], x[5]];
        self.held = torques;
        TickOutput {
            torques,
            status: ControlStatus::Solved,
            diagnostics: Diagnostics {
                qp_status: QpStatus::Solved,
                ..diagnostics_of(x, &barrier_values, solution.iterations)
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NoProbe;
    use controller::biped::thesis_initial_configuration;

    fn stand_in() -> StandIn {
        StandIn::new(
            BipedParameters::amber3_flat_foot(),
            StandInSettings::default(),
        )
        .unwrap()
    }

    fn standing_state() -> State {
        let q = thesis_initial_configuration(0.0508);
        let q: [f64; 9] = q.into();
        State {
            time: 0.0,
            q,
            qd: [0.0; 9],
            step: 0,
            q_plus: q,
        }
    }

    #[test]
    fn the_qp_wrench_is_the_held_foot_dynamics_of_its_torques() {
        let mut c = stand_in();
        let state = standing_state();
        let out = c.tick(&state, &mut NoProbe);
        assert_eq!(out.status, ControlStatus::Solved, "{out:?}");
        // The equalities say the stance foot does not accelerate, so the wrench the QP chose
        // must be the one the model's held-foot dynamics produce for the QP's torques.
        let model = BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap();
        let held = model
            .constrained_dynamics(
                &Coordinates::from(state.q),
                &Coordinates::from(state.qd),
                &out.torques.into(),
            )
            .unwrap();
        let w = out.diagnostics.wrench;
        let expect = [
            held.wrench.horizontal,
            held.wrench.vertical,
            held.wrench.moment,
        ];
        for k in 0..3 {
            assert!(
                (w[k] - expect[k]).abs() < 1e-6 * (1.0 + expect[k].abs()),
                "{w:?} {expect:?}"
            );
        }
        // And the solution meets every inequality it was given.
        let x: std::vec::Vec<f64> = out
            .torques
            .iter()
            .chain(&w)
            .chain(&out.diagnostics.clf_relaxations)
            .copied()
            .collect();
        for (row, b) in c.problem().ineq_matrix.iter().zip(&c.problem().ineq_rhs) {
            let ax: f64 = row.iter().zip(&x).map(|(a, x)| a * x).sum();
            assert!(ax <= b + 1e-6 * (1.0 + b.abs()), "{ax} > {b}");
        }
    }

    #[test]
    fn builds_the_documented_problem_shape() {
        let mut c = stand_in();
        let _ = c.tick(&standing_state(), &mut NoProbe);
        let p = c.problem();
        assert!(p.validate(1e-12).is_ok());
        // Every inequality row has a nonzero normal: all 24 are real constraints.
        for (i, row) in p.ineq_matrix.iter().enumerate() {
            assert!(row.iter().any(|&a| a != 0.0), "row {i} is empty");
        }
        for row in &p.eq_matrix {
            assert!(row[..9].iter().any(|&a| a != 0.0));
        }
    }

    #[test]
    fn a_non_finite_state_returns_the_held_torques() {
        let mut c = stand_in();
        let good = c.tick(&standing_state(), &mut NoProbe);
        let mut bad = standing_state();
        bad.qd[4] = f64::NAN;
        let out = c.tick(&bad, &mut NoProbe);
        assert_eq!(out.status, ControlStatus::InvalidState);
        assert_eq!(out.torques, good.torques);
        assert_eq!(out.diagnostics.qp_status, QpStatus::NotRun);
    }

    #[test]
    fn an_infeasible_tick_falls_back_to_clamped_pd() {
        // A hyperextended stance knee moving the wrong way fast: its barrier row needs far
        // more knee acceleration than 1e-3 N·m of torque can give, so the QP is infeasible.
        let settings = StandInSettings {
            torque_limit: 1e-3,
            ..StandInSettings::default()
        };
        let mut c = StandIn::new(BipedParameters::amber3_flat_foot(), settings).unwrap();
        let mut state = standing_state();
        state.q[index::SK] = -0.2;
        state.qd[index::SK] = -5.0;
        let out = c.tick(&state, &mut NoProbe);
        assert_eq!(out.status, ControlStatus::Fallback, "{out:?}");
        assert!(out.torques.iter().all(|t| t.abs() <= 1e-3));
        assert_ne!(out.diagnostics.qp_status, QpStatus::Solved);
    }

    #[test]
    fn settings_are_validated() {
        let settings = StandInSettings {
            kd: -1.0,
            ..StandInSettings::default()
        };
        assert!(matches!(
            StandIn::new(BipedParameters::amber3_flat_foot(), settings),
            Err(StandInError::Parameter(ParameterError { name: "kd", .. }))
        ));
    }
}
