//! What a tick of the walking controller reports and who watches it: its status and the
//! fault behind a held tick, the wrench check's violations, the report itself (torques,
//! wrench, relaxations, CLF values, every barrier's reading), the parts of a tick and the
//! observer told of each, and the counts of each status.

use core::fmt;

use qp_lite::Status;

use super::desired::RELATIVE_DEGREE_TWO;
use super::layout::{WalkingQp, WalkingSolution};
use super::parameters::ContactParameters;
use crate::biped::{DomainViolation, DynamicsError, Foot, OutputVector, Torques};
use crate::clf::ClfStateError;

/// Why a tick could not produce fresh torques.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Fault {
    /// q or q̇ holds NaN or infinity.
    NonFiniteState,
    /// The model's dynamics could not be evaluated.
    Dynamics(DynamicsError),
    /// A CLF could not be evaluated (an output error is not finite).
    Clf(ClfStateError),
    /// Neither the QP nor its fallback was solved; the fallback's status.
    Qp(Status),
    /// The state is outside the model's domain (swing sole in the ground, a knee past its
    /// range): the model does not describe the robot there.
    OutsideDomain(DomainViolation),
    /// The solved QP asks of the ground a wrench it cannot give.
    Wrench(WrenchViolation),
    /// The state-based time τ is outside [−1, 3] nominal steps: the step latch q⁺ does not
    /// belong to this step (stale or corrupt), and the desired outputs would be evaluated
    /// far from where they were fitted.
    PhaseOutOfRange {
        /// τ, s.
        tau: f64,
    },
    /// The controller has not been set up ([`WalkingController::UNSET`](super::WalkingController::UNSET) before a successful
    /// [`WalkingController::set_up`](super::WalkingController::set_up)).
    NotSetUp,
}

/// The range of τ a step may reach, in nominal step times: a hip that rolls back after an
/// impact makes τ briefly negative, and a slow step can last a few nominal ones.
pub const PHASE_RANGE: [f64; 2] = [-1.0, 3.0];

/// How a QP's stance-foot wrench fails the ground the controller was told of (μ_k, the
/// sole, the least normal force). The QP's rows enforce the first two, but qp-lite's
/// tolerance is per unit row norm after equilibration, and F^fz = 0 satisfies them all.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WrenchViolation {
    /// F^fz below `contact.min_normal_force` (or not finite).
    NormalForce {
        /// F^fz, N.
        vertical: f64,
    },
    /// |F^fx| > μ_k F^fz.
    Friction {
        /// F^fx, N.
        horizontal: f64,
        /// F^fz, N.
        vertical: f64,
    },
    /// The centre of pressure off the sole.
    CenterOfPressure {
        /// Ahead of the ankle, m.
        center_of_pressure: f64,
    },
}

impl fmt::Display for WrenchViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NormalForce { vertical } => write!(f, "normal force {vertical} N too small"),
            Self::Friction {
                horizontal,
                vertical,
            } => write!(f, "|F^fx| = {} N beyond μ_k·{vertical} N", horizontal.abs()),
            Self::CenterOfPressure { center_of_pressure } => {
                write!(f, "centre of pressure {center_of_pressure} m off the sole")
            }
        }
    }
}

/// Relative slack of the wrench check: the QP's rows hold to qp-lite's feasibility
/// tolerance (1e-9 per unit row norm in its scaled units); 1e-6 of the normal force is
/// far above that and far below anything a foot feels.
const WRENCH_SLACK: f64 = 1e-6;

impl WrenchViolation {
    /// Checks `wrench` = (F^fx, F^fz, F^my) against `contact` and `foot`.
    pub(crate) fn check(
        wrench: [f64; 3],
        contact: &ContactParameters,
        foot: &Foot,
    ) -> Result<(), Self> {
        let [horizontal, vertical, moment] = wrench;
        // Written so that NaN fails each test.
        let pressed = vertical >= contact.min_normal_force;
        if !pressed {
            return Err(Self::NormalForce { vertical });
        }
        let slack = WRENCH_SLACK * vertical;
        let within_cone = horizontal.abs() <= contact.friction * vertical + slack;
        if !within_cone {
            return Err(Self::Friction {
                horizontal,
                vertical,
            });
        }
        // Moment form of heel ≤ x_cop ≤ toe, as the QP's rows state it.
        let moment_about_sole = moment - foot.ankle_height * horizontal;
        let on_sole = moment_about_sole <= foot.toe * vertical + slack * foot.toe
            && -moment_about_sole <= foot.heel * vertical + slack * foot.heel;
        if !on_sole {
            return Err(Self::CenterOfPressure {
                center_of_pressure: moment_about_sole / vertical,
            });
        }
        Ok(())
    }
}

impl Fault {
    /// A stable name, for logs and tables.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::NonFiniteState => "non_finite_state",
            Self::Dynamics(_) => "dynamics",
            Self::Clf(_) => "clf",
            Self::Qp(_) => "qp_not_solved",
            Self::OutsideDomain(_) => "outside_domain",
            Self::Wrench(_) => "wrench",
            Self::PhaseOutOfRange { .. } => "phase_out_of_range",
            Self::NotSetUp => "not_set_up",
        }
    }
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState => write!(f, "state is not finite"),
            Self::Dynamics(e) => write!(f, "dynamics: {e}"),
            Self::Clf(e) => write!(f, "CLF: {e}"),
            Self::Qp(status) => write!(f, "QP and its fallback not solved: {status}"),
            Self::OutsideDomain(v) => write!(f, "outside the model's domain: {v}"),
            Self::Wrench(v) => write!(f, "the ground cannot give the QP's wrench: {v}"),
            Self::PhaseOutOfRange { tau } => write!(
                f,
                "τ = {tau} s is outside [{}, {}] nominal steps: the step latch is not this step's",
                PHASE_RANGE[0], PHASE_RANGE[1]
            ),
            Self::NotSetUp => write!(f, "controller not set up"),
        }
    }
}

impl core::error::Error for Fault {}

/// How a tick's torques were obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TickStatus {
    /// The QP of the controller's mode was solved.
    Solved,
    /// That QP was not solved (its status here); the same QP without the barriers and the
    /// torque bounds was, and its torques are applied.
    SolvedWithoutBarriers(Status),
    /// No torques could be computed; the last ones are held.
    Held(Fault),
}

impl TickStatus {
    /// A stable name, for logs and tables.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Solved => "solved",
            Self::SolvedWithoutBarriers(_) => "solved_without_barriers",
            Self::Held(_) => "held",
        }
    }
}

/// One barrier at one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierReading {
    /// h − k, the distance to the boundary of the safe set (negative: outside).
    pub margin: f64,
    /// B, when the barrier could be evaluated (inside its safe set).
    pub value: Option<f64>,
    /// Whether its row was in the QP that produced the torques.
    pub enforced: bool,
    /// Whether its row was binding there (in the solution's active set): the barrier, not
    /// the walking objective, decided the torques.
    pub binding: bool,
}

/// What one tick produced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickReport {
    /// The torques to apply until the next tick (θ_sa … θ_nsa). Always finite.
    pub torques: Torques,
    /// How they were obtained.
    pub status: TickStatus,
    /// The QP's stance-foot wrench (F^fx, F^fz, F^my), when a QP was solved.
    pub wrench: Option<[f64; 3]>,
    /// The CLF relaxations (δ₁, δ₂, δ₃), when a QP was solved.
    pub relaxations: Option<[f64; 3]>,
    /// V of CLF1–CLF3 (NaN when the outputs could not be evaluated).
    pub clf_values: [f64; 3],
    /// CBF1–CBF5.
    pub barriers: [BarrierReading; 5],
    /// The state-based time τ.
    pub tau: f64,
    /// The linear outputs y = C q.
    pub outputs: OutputVector,
    /// The desired relative-degree-two outputs y_{d,2}(τ).
    pub desired: [f64; RELATIVE_DEGREE_TWO],
    /// Status of the last QP solved this tick (the fallback's, if it ran).
    pub qp_status: Status,
    /// Active-set changes of the QP solves this tick, together.
    pub qp_iterations: u32,
    /// The joint accelerations (θ̈_sa … θ̈_nsa, rad/s²) the tick's model predicts for the
    /// torques it returns with the QP's wrench, `None` when the torques are held. After a
    /// predicted impact ([`WalkingParameters::actuation_delay`](super::WalkingParameters::actuation_delay)) they are the post-impact
    /// state's, in the torques' labelling.
    pub predicted_accelerations: Option<Torques>,
    /// The stale-torque rows, on a tick that had them (feature `stale-rows`).
    #[cfg(feature = "stale-rows")]
    pub stale: Option<super::stale::StaleReading>,
    /// What the model-error feedforward added to the joint accelerations this tick, rad/s²
    /// (zero when off; feature `model-error`): `predicted_accelerations` plus it is what the
    /// QP planned.
    #[cfg(feature = "model-error")]
    pub model_error: Torques,
}

/// The parts of a tick, the walking controller's in the order it runs them (thesis (4.37)'s
/// pipeline), then the robot loop's around them: the one vocabulary of the tick's split. The
/// controller (and the robot loop) tell their [`TickObserver`] as each begins; the
/// firmware's probe counts instructions by them, and the serial reply's cost carries one
/// count per part, in this order (the discriminant is the index).
///
/// A tick that holds early (a state that is not finite or outside the domain, an output
/// error that is not finite) never enters the later parts: its work stays in the part it
/// stopped in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Part {
    /// From the tick's start: the step latch, the impact prediction, the kinematics
    /// snapshot and the domain check, D, H and q̈ in ū.
    Model = 0,
    /// Output errors and their accelerations.
    Outputs = 1,
    /// The three CLF conditions.
    Clfs = 2,
    /// The five barrier signals and rows.
    Cbfs = 3,
    /// The QP's cost and rows: contact equalities, CLF, torque, ZMP, friction, barriers.
    QpAssembly = 4,
    /// qp-lite's solve, and the fallback's if it ran.
    QpSolve = 5,
    /// What follows the solve: the wrench check and the report.
    Finish = 6,
    /// The robot loop's own work around the walking controller
    /// ([`crate::robot::RobotLoop::tick_observed`]): before it, the frame's checks, the
    /// angles, the rate estimate, the kinematics, the touchdown logic and, at a touchdown,
    /// the impact map; after it, the supervisor, the torque limits and the diagnostics. A
    /// walking controller on its own never enters it.
    Robot = 7,
}

impl Part {
    /// Number of parts.
    pub const COUNT: usize = 8;
    /// Every part, in discriminant order: the walking controller's in tick order, then the
    /// robot loop's.
    pub const ALL: [Part; Part::COUNT] = [
        Part::Model,
        Part::Outputs,
        Part::Clfs,
        Part::Cbfs,
        Part::QpAssembly,
        Part::QpSolve,
        Part::Finish,
        Part::Robot,
    ];
    /// The walking controller's parts, in the order a tick of it runs them.
    pub const WALKING: [Part; 7] = [
        Part::Model,
        Part::Outputs,
        Part::Clfs,
        Part::Cbfs,
        Part::QpAssembly,
        Part::QpSolve,
        Part::Finish,
    ];

    /// A short name for reports: the key the firmware's measurement prints and the host's
    /// cost report uses.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Part::Model => "model",
            Part::Outputs => "outputs",
            Part::Clfs => "clfs",
            Part::Cbfs => "cbfs",
            Part::QpAssembly => "qp_assembly",
            Part::QpSolve => "qp_solve",
            Part::Finish => "finish",
            Part::Robot => "robot",
        }
    }
}

// Every part's discriminant is its index in `Part::ALL`: the probe's slot, the wire's place.
const _: () = {
    let mut i = 0;
    while i < Part::COUNT {
        assert!(Part::ALL[i] as usize == i);
        i += 1;
    }
};

/// Watches a tick from inside: told as each [`Part`] begins and shown every QP solved (the
/// main one and the fallback). The firmware counts instructions per part with it; the host
/// cross-checks every QP against Clarabel with it. Both methods default to nothing.
///
/// The tick takes it as `&mut dyn TickObserver`: a tick generic over its observer is
/// compiled in the crate that names the observer's type (the firmware's probe), with that
/// crate's optimisation level; taken as a trait object, the tick is compiled once, here,
/// for every caller, at the cost of a few indirect calls a tick.
pub trait TickObserver {
    /// The tick's work from here on, until the next `enter` or the tick's end, belongs to
    /// `part`.
    fn enter(&mut self, part: Part) {
        let _ = part;
    }

    /// qp-lite has just solved `problem` (or failed to: see `solution.status`).
    fn qp_solved(&mut self, problem: &WalkingQp, solution: &WalkingSolution) {
        let _ = (problem, solution);
    }
}

/// The observer that watches nothing.
impl TickObserver for () {}

/// Counts of each tick status since construction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TickCounters {
    /// Ticks run.
    pub ticks: u64,
    /// Ticks whose QP was solved.
    pub solved: u64,
    /// Ticks that fell back to the QP without barriers.
    pub without_barriers: u64,
    /// Ticks that held the last torques.
    pub held: u64,
    /// Ticks that planned for the state after an impact predicted within the actuation
    /// delay (counted also by how they ended, above).
    pub after_impact: u64,
}
