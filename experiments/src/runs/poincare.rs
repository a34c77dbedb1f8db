//! The walk as a limit cycle: the step-to-step (Poincaré) map of the closed loop that `walk`
//! runs, its fixed point by Newton's method, and its linearisation's eigenvalues, which the
//! thesis reports as stability evidence ("the maximum value of eigenvalue is 0.4432").
//!
//! Owns the section, the map, the fixed-point iteration, the finite-difference study and
//! the description of the periodic gait. The closed loop is the project's: the walking
//! controller on the hybrid simulator, one step per map evaluation.
//!
//! # The section and the map
//!
//! The section is the instant just after an impact, in the reduced coordinates of a step's
//! start: x = (θ_sf, θ_sa … θ_nsa, θ̇_sa … θ̇_nsa) ∈ R¹³ (the new stance foot at rest at the
//! origin, its ankle at the ankle height; θ_sf is the angle the foot landed at, nearly 0).
//! P(x) starts a step at x with the controller sampled at once (as the walk does at every
//! touchdown), simulates to the next impact and returns the state after it. A fixed point
//! x* = P(x*) is a periodic gait; the eigenvalues of ∂P/∂x at x* decide its stability.

use std::fmt::Write as _;

use controller::biped::{BipedModel, BipedState, Coordinates, JOINTS, Kinematics, index};
use controller::nalgebra::{SMatrix, SVector};
use controller::walking::WalkingController;
use serde::Serialize;
use serde_json::{Value, json};

use super::walk::WalkSettings;
use crate::error::RunError;
use plant::{Failure, HybridSimulator, Outcome, SimulationSettings, Trajectory};

/// Dimension of the section's coordinates.
pub const SECTION: usize = 1 + 2 * JOINTS;

/// A point of the section.
pub type SectionPoint = SVector<f64, SECTION>;

/// The thesis's largest eigenvalue modulus (section 5).
pub const THESIS_MAX_EIGENVALUE: f64 = 0.4432;

/// Names of the section's coordinates, in order.
pub const NAMES: [&str; SECTION] = [
    "theta_sf",
    "theta_sa",
    "theta_sk",
    "theta_sh",
    "theta_nsh",
    "theta_nsk",
    "theta_nsa",
    "dtheta_sa",
    "dtheta_sk",
    "dtheta_sh",
    "dtheta_nsh",
    "dtheta_nsk",
    "dtheta_nsa",
];

/// Why the analysis could not be done.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PoincareError {
    /// A step from a section point failed before its impact.
    #[error("no step from the section point: {0}")]
    StepFailed(Failure),
    /// A step from a section point ran its whole time without an impact.
    #[error("no step from the section point: no impact")]
    NoImpact,
    /// Newton's method did not reach the tolerance.
    #[error(
        "no fixed point: Newton stopped at residual {residual:e} after {iterations} iterations"
    )]
    NotConverged {
        /// ‖P(x) − x‖∞ at the last iterate.
        residual: f64,
        /// Iterations taken.
        iterations: usize,
    },
}

/// The state a step starts in, at the section point `x`.
#[must_use]
pub fn state_at(x: &SectionPoint, ankle_height: f64) -> BipedState {
    let mut q = Coordinates::zeros();
    let mut qd = Coordinates::zeros();
    q[index::PZ] = ankle_height;
    q[index::SF] = x[0];
    for j in 0..JOINTS {
        q[index::JOINT_START + j] = x[1 + j];
        qd[index::JOINT_START + j] = x[1 + JOINTS + j];
    }
    BipedState { q, qd }
}

/// The section point of a post-impact state.
#[must_use]
pub fn section_point(state: &BipedState) -> SectionPoint {
    SectionPoint::from_fn(|i, _| match i {
        0 => state.q[index::SF],
        i if i <= JOINTS => state.q[index::JOINT_START + i - 1],
        i => state.qd[index::JOINT_START + i - 1 - JOINTS],
    })
}

/// The closed loop of a walk configuration, as a map on the section.
pub struct StepMap {
    settings: WalkSettings,
    model: BipedModel,
    simulator: HybridSimulator,
}

impl StepMap {
    /// The map of `settings`' controller and plant.
    pub fn new(settings: &WalkSettings) -> Result<Self, RunError> {
        let model = BipedModel::new(settings.model)?;
        let mut simulation =
            SimulationSettings::for_model(&model, 3.0 * settings.controller.gait.step_time + 1.0);
        simulation.clock = settings.clock;
        simulation.max_steps = Some(1);
        simulation.resample_at_impact = settings.resample_at_impact;
        Ok(Self {
            settings: settings.clone(),
            model,
            simulator: HybridSimulator::new(model, simulation)?,
        })
    }

    /// One step from `x`: the plant's record of it.
    pub fn step(&self, x: &SectionPoint) -> Result<Trajectory, RunError> {
        let mut controller = WalkingController::new(self.model, self.settings.controller)?;
        let start = state_at(x, self.model.parameters().foot.ankle_height);
        let run = self.simulator.run(&mut controller, start);
        match (&run.outcome, run.impacts.first()) {
            (Outcome::Completed, Some(_)) => Ok(run),
            (Outcome::Failed(f), _) => Err(PoincareError::StepFailed(*f).into()),
            (Outcome::Completed, None) => Err(PoincareError::NoImpact.into()),
        }
    }

    /// P(x).
    pub fn apply(&self, x: &SectionPoint) -> Result<SectionPoint, RunError> {
        let run = self.step(x)?;
        let impact = run.impacts.first().ok_or(PoincareError::NoImpact)?;
        Ok(section_point(&impact.after))
    }

    /// ∂P/∂x at x by central differences with step `h` in every coordinate.
    pub fn jacobian(
        &self,
        x: &SectionPoint,
        h: f64,
    ) -> Result<SMatrix<f64, SECTION, SECTION>, RunError> {
        let mut j = SMatrix::<f64, SECTION, SECTION>::zeros();
        for c in 0..SECTION {
            let mut plus = *x;
            let mut minus = *x;
            plus[c] += h;
            minus[c] -= h;
            let column = (self.apply(&plus)? - self.apply(&minus)?) / (2.0 * h);
            j.set_column(c, &column);
        }
        Ok(j)
    }

    /// The model.
    #[must_use]
    pub fn model(&self) -> &BipedModel {
        &self.model
    }
}

/// One Newton iteration's record.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct NewtonStep {
    /// Iteration (0: the starting point).
    pub iteration: usize,
    /// ‖P(x) − x‖∞ there.
    pub residual: f64,
}

/// The eigenvalues of ∂P/∂x at one finite-difference step.
#[derive(Clone, Debug, Serialize)]
pub struct StepStudy {
    /// The step h.
    pub h: f64,
    /// Largest eigenvalue modulus.
    pub max_abs_eigenvalue: f64,
    /// How much the largest modulus moved from the previous (twice larger) step.
    pub change_from_previous: Option<f64>,
}

/// The periodic gait at the fixed point.
#[derive(Clone, Debug, Serialize)]
pub struct GaitDescription {
    /// Step length, m.
    pub step_length_m: f64,
    /// Step period, s.
    pub period_s: f64,
    /// Forward speed, m/s.
    pub speed_mps: f64,
    /// Centre of pressure range over the step, m ahead of the ankle.
    pub cop_range_m: [f64; 2],
    /// Peak |u_j| per joint, N·m.
    pub peak_torque_nm: [f64; JOINTS],
    /// Mechanical cost of transport Σ|u·q̇|dt / (m g d).
    pub cost_of_transport: f64,
}

/// The result of the analysis.
#[derive(Clone, Debug, Serialize)]
pub struct PoincareSummary {
    /// The configuration's name.
    pub name: String,
    /// Largest |λ| of ∂P/∂x at the fixed point.
    pub poincare_max_abs_eigenvalue: f64,
    /// The thesis's 0.4432, for comparison.
    pub thesis_max_abs_eigenvalue: f64,
    /// Every eigenvalue as (re, im), largest modulus first.
    pub eigenvalues: Vec<[f64; 2]>,
    /// x* by coordinate name.
    pub fixed_point: Value,
    /// ‖P(x*) − x*‖∞.
    pub fixed_point_residual: f64,
    /// Newton's path.
    pub newton: Vec<NewtonStep>,
    /// The finite-difference step used for the eigenvalues.
    pub finite_difference_step: f64,
    /// The halving study that chose it.
    pub step_study: Vec<StepStudy>,
    /// The gait at the fixed point.
    pub gait: GaitDescription,
}

/// Eigenvalues of a square matrix as (re, im), largest modulus first.
#[must_use]
pub fn eigenvalues(m: &SMatrix<f64, SECTION, SECTION>) -> Vec<[f64; 2]> {
    let mut values: Vec<[f64; 2]> = m
        .complex_eigenvalues()
        .iter()
        .map(|c| [c.re, c.im])
        .collect();
    values.sort_by(|a, b| b[0].hypot(b[1]).total_cmp(&a[0].hypot(a[1])));
    values
}

fn describe(map: &StepMap, x: &SectionPoint) -> Result<GaitDescription, RunError> {
    let run = map.step(x)?;
    let model = map.model();
    let p = model.parameters();
    let impact = run.impacts.first().ok_or(PoincareError::NoImpact)?;
    let length = model
        .swing_foot_ahead(&Kinematics::new(&impact.before.q, &impact.before.qd))
        .value;
    let cops: Vec<f64> = run
        .samples
        .iter()
        .filter_map(|s| s.wrench.center_of_pressure(p.foot.ankle_height))
        .collect();
    // Mechanical work: Σ|u_j θ̇_j| over the step, each tick's torque held to the next.
    let mut work = 0.0;
    for pair in run.samples.windows(2) {
        let dt = pair[1].t - pair[0].t;
        let s = &pair[0];
        for j in 0..JOINTS {
            work += (s.torques[j] * s.state.qd[index::JOINT_START + j]).abs() * dt;
        }
    }
    Ok(GaitDescription {
        step_length_m: length,
        period_s: impact.t,
        speed_mps: length / impact.t,
        cop_range_m: [
            cops.iter().copied().fold(f64::INFINITY, f64::min),
            cops.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ],
        peak_torque_nm: core::array::from_fn(|j| {
            run.samples
                .iter()
                .map(|s| s.torques[j].abs())
                .fold(0.0, f64::max)
        }),
        cost_of_transport: work / (p.total_mass() * p.gravity * length),
    })
}

/// Finds the fixed point from `start` by Newton's method on P(x) − x (finite-difference
/// Jacobian, step `h`), to ‖P(x) − x‖∞ ≤ `tolerance`.
pub fn fixed_point(
    map: &StepMap,
    start: &SectionPoint,
    h: f64,
    tolerance: f64,
    max_iterations: usize,
) -> Result<(SectionPoint, Vec<NewtonStep>), RunError> {
    let mut x = *start;
    let mut path = Vec::new();
    for iteration in 0..=max_iterations {
        let residual_vector = map.apply(&x)? - x;
        let residual = residual_vector.amax();
        path.push(NewtonStep {
            iteration,
            residual,
        });
        if residual <= tolerance {
            return Ok((x, path));
        }
        if iteration == max_iterations {
            break;
        }
        let jacobian = map.jacobian(&x, h)? - SMatrix::<f64, SECTION, SECTION>::identity();
        let Some(step) = jacobian.lu().solve(&residual_vector) else {
            return Err(PoincareError::NotConverged {
                residual,
                iterations: iteration,
            }
            .into());
        };
        x -= step;
    }
    Err(PoincareError::NotConverged {
        residual: path.last().map_or(f64::NAN, |s| s.residual),
        iterations: max_iterations,
    }
    .into())
}

/// The whole analysis: walk `settings.steps` steps to approach the orbit, Newton to the
/// fixed point, then the eigenvalues at finite-difference steps halved from `h0` until the
/// largest modulus moves by less than 1e-4 (or five halvings).
pub fn analyse(settings: &WalkSettings, h0: f64) -> Result<PoincareSummary, RunError> {
    let mut walk = settings.clone();
    walk.cross_check = false;
    walk.progress = false;
    let run = super::walk::run(&walk)?;
    let last = run
        .trajectory
        .impacts
        .last()
        .ok_or(PoincareError::NoImpact)?;
    let map = StepMap::new(settings)?;
    let (x, newton) = fixed_point(&map, &section_point(&last.after), h0, 1e-10, 8)?;
    let mut study: Vec<StepStudy> = Vec::new();
    let mut chosen = None;
    let mut h = h0;
    for _ in 0..6 {
        let values = eigenvalues(&map.jacobian(&x, h)?);
        let largest = values.first().map_or(f64::NAN, |v| v[0].hypot(v[1]));
        let change = study.last().map(|s| (largest - s.max_abs_eigenvalue).abs());
        study.push(StepStudy {
            h,
            max_abs_eigenvalue: largest,
            change_from_previous: change,
        });
        chosen = Some((h, values));
        if change.is_some_and(|c| c < 1e-4) {
            break;
        }
        h /= 2.0;
    }
    let (h, values) = chosen.unwrap_or((h0, Vec::new()));
    let residual = (map.apply(&x)? - x).amax();
    let mut point = serde_json::Map::new();
    for (name, value) in NAMES.iter().zip(x.iter()) {
        point.insert((*name).into(), json!(value));
    }
    Ok(PoincareSummary {
        name: settings.name.clone(),
        poincare_max_abs_eigenvalue: values.first().map_or(f64::NAN, |v| v[0].hypot(v[1])),
        thesis_max_abs_eigenvalue: THESIS_MAX_EIGENVALUE,
        eigenvalues: values,
        fixed_point: Value::Object(point),
        fixed_point_residual: residual,
        newton,
        finite_difference_step: h,
        step_study: study,
        gait: describe(&map, &x)?,
    })
}

impl PoincareSummary {
    /// A short human-readable report.
    #[must_use]
    pub fn report(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "Poincaré analysis of {}", self.name);
        for step in &self.newton {
            let _ = writeln!(
                out,
                "  Newton {}: ‖P(x) − x‖∞ = {:.3e}",
                step.iteration, step.residual
            );
        }
        for s in &self.step_study {
            let _ = writeln!(
                out,
                "  h = {:.2e}: max |λ| = {:.6}",
                s.h, s.max_abs_eigenvalue
            );
        }
        let _ = writeln!(
            out,
            "  max |λ| = {:.4} (thesis: {THESIS_MAX_EIGENVALUE}); fixed-point residual {:.2e}",
            self.poincare_max_abs_eigenvalue, self.fixed_point_residual
        );
        let _ = write!(out, "  eigenvalues:");
        for [re, im] in &self.eigenvalues {
            let _ = write!(out, " {re:+.4}{im:+.4}i");
        }
        let g = &self.gait;
        let _ = writeln!(
            out,
            "\n  gait: step {:.4} m, period {:.4} s, speed {:.4} m/s, CoP [{:+.4}, {:+.4}] m, cost of transport {:.3}",
            g.step_length_m,
            g.period_s,
            g.speed_mps,
            g.cop_range_m[0],
            g.cop_range_m[1],
            g.cost_of_transport
        );
        out
    }
}
