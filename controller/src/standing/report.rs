//! What a tick of the standing controller reports: its status and the fault behind a held
//! tick, which foot a wrench violation is on, and the report itself (torques, both wrenches,
//! the relaxation, the CLF's value, the posture and its error, the QP's status and work).

use core::fmt;

use qp_lite::Status;

use super::layout::{VARIABLES, variable};
use crate::biped::{Coordinates, DynamicsError, Torques};
use crate::clf::ClfStateError;
use crate::walking::WrenchViolation;

/// Which of the two feet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WhichFoot {
    /// The stance foot of the coordinates (the base).
    Stance,
    /// The second foot, held flat.
    Held,
}

impl WhichFoot {
    /// A stable name, for logs and tables.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Stance => "stance",
            Self::Held => "held",
        }
    }
}

/// Why a tick could not produce fresh torques.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum StandingFault {
    /// q or q̇ holds NaN or infinity.
    NonFiniteState,
    /// The model's dynamics could not be evaluated.
    Dynamics(DynamicsError),
    /// The CLF could not be evaluated (a posture error is not finite).
    Clf(ClfStateError),
    /// Neither the QP nor its fallback (without torque bounds) was solved; the last status.
    Qp(Status),
    /// The solved QP asks of the ground, on `foot`, a wrench it cannot give.
    Wrench {
        /// The foot.
        foot: WhichFoot,
        /// How.
        violation: WrenchViolation,
    },
    /// The controller has not been set up.
    NotSetUp,
}

impl StandingFault {
    /// A stable name, for logs and tables.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::NonFiniteState => "non_finite_state",
            Self::Dynamics(_) => "dynamics",
            Self::Clf(_) => "clf",
            Self::Qp(_) => "qp_not_solved",
            Self::Wrench { .. } => "wrench",
            Self::NotSetUp => "not_set_up",
        }
    }
}

impl fmt::Display for StandingFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState => write!(f, "state is not finite"),
            Self::Dynamics(e) => write!(f, "dynamics: {e}"),
            Self::Clf(e) => write!(f, "CLF: {e}"),
            Self::Qp(status) => write!(f, "QP and its fallback not solved: {status}"),
            Self::Wrench { foot, violation } => write!(
                f,
                "the ground cannot give the QP's wrench on the {} foot: {violation}",
                foot.name()
            ),
            Self::NotSetUp => write!(f, "controller not set up"),
        }
    }
}

impl core::error::Error for StandingFault {}

/// How a tick's torques were obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum StandingStatus {
    /// The QP was solved.
    Solved,
    /// The QP was not solved (its status here); the same QP without the torque bounds was,
    /// and its torques are applied. The contact rows, which are physics, are never dropped.
    SolvedWithoutTorqueBounds(Status),
    /// No torques could be computed; the last ones are held (zero before the first).
    Held(StandingFault),
}

impl StandingStatus {
    /// A stable name, for logs and tables.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Solved => "solved",
            Self::SolvedWithoutTorqueBounds(_) => "solved_without_torque_bounds",
            Self::Held(_) => "held",
        }
    }
}

/// One tick of the standing controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandingReport {
    /// The torques to apply (never NaN).
    pub torques: Torques,
    /// How they were obtained.
    pub status: StandingStatus,
    /// The QP's stance-foot wrench (F^fx, F^fz, F^my), when it was solved.
    pub stance_wrench: Option<[f64; 3]>,
    /// The QP's held-foot wrench, when it was solved.
    pub held_wrench: Option<[f64; 3]>,
    /// The CLF's relaxation δ, when the QP was solved.
    pub relaxation: Option<f64>,
    /// V_ε of the posture's errors (NaN when the tick did not reach it).
    pub clf_value: f64,
    /// The posture outputs y (hip ahead, hip height, torso angle) (NaN when not reached).
    pub outputs: [f64; 3],
    /// y − y_d (NaN when not reached).
    pub posture_error: [f64; 3],
    /// The status of the last QP solved this tick.
    pub qp_status: Status,
    /// Active-set iterations of this tick's QP solves, summed.
    pub qp_iterations: u32,
    /// q̈ the model predicts for the returned torques (`None` when they are held).
    pub predicted_accelerations: Option<Coordinates>,
}

impl StandingReport {
    /// The QP's x in the layout's order as the report gives it (torques, stance wrench,
    /// relaxation; NaN for what it has none of, zero for the unused variables), to compare
    /// with another solver's answer to [`super::StandingController::last_problem`].
    #[must_use]
    pub fn qp_variables(&self) -> [f64; VARIABLES] {
        let mut x = [0.0; VARIABLES];
        for (v, u) in x[variable::TORQUES].iter_mut().zip(self.torques.iter()) {
            *v = *u;
        }
        let stance = self.stance_wrench.unwrap_or([f64::NAN; 3]);
        x[variable::STANCE_WRENCH].copy_from_slice(&stance);
        x[variable::RELAXATION] = self.relaxation.unwrap_or(f64::NAN);
        x
    }
}

/// Tick counts by status.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StandingCounters {
    /// Every tick.
    pub ticks: u64,
    /// [`StandingStatus::Solved`].
    pub solved: u64,
    /// [`StandingStatus::SolvedWithoutTorqueBounds`].
    pub without_torque_bounds: u64,
    /// [`StandingStatus::Held`].
    pub held: u64,
}
