//! The standing controller: both feet flat on the ground, a posture held against gravity
//! and pushes by a CLF-QP on the double-support dynamics (torques and both feet's ground
//! wrenches), solved by qp-lite once per control tick, warm-started from the previous
//! tick's active set.
//!
//! One call per tick, [`StandingController::update`]: measured state in (the coordinates'
//! stance foot is one foot, their swing foot the other, both flat on the ground); torques,
//! a status and the tick's diagnostics out. It never panics and never returns a non-finite
//! torque:
//!
//! | fault | status | output |
//! |---|---|---|
//! | — | [`StandingStatus::Solved`] | the QP's torques |
//! | the QP not solved with torque bounds (infeasible, iteration cap, numerical) | [`StandingStatus::SolvedWithoutTorqueBounds`] | the torques of the same QP without them: the contact rows, which are physics, outrank the motors' bound |
//! | that not solved either (or no bound to drop), a state that is not finite, dynamics that cannot be evaluated, a wrench the ground cannot give | [`StandingStatus::Held`] | the last torques applied (zero before the first) |
//!
//! # The QP
//!
//! Variables z = (u, F_s) and one relaxation δ on the walking QP's shape ([`layout`]: 12
//! variables, 3 equalities, so one solver's code serves both controllers): the held foot's
//! wrench is the affine function of z that keeps it still ([`dynamics`]), the stance foot's
//! constrained dynamics are the equalities, and 23 inequalities are the CLF, the torque
//! bounds, and per foot the centre of pressure inside the sole with a margin, the friction
//! pyramid and a least normal force. The outputs are the hip's position
//! relative to the feet and the torso's angle ([`posture`]), on one RES-CLF (the crate's
//! [`ResClf`], its CARE solved at set-up) of their errors and rates.
//!
//! No barrier: what standing must keep safe is each foot's contact, and its conditions
//! (centre of pressure, friction, normal force) are already linear in the QP's variables:
//! relative degree zero, rows of their own, with nothing a CBF's look-ahead would add. The
//! push the QP cannot see is the plant's to judge.
//!
//! Modules: [`layout`], [`dynamics`], [`posture`] (outputs, the configuration of a posture,
//! the default posture's procedure), [`assemble`], [`parameters`], [`report`]; the set-points
//! a stand, a start and a stop move along: [`trajectory`] (minimum-jerk quintics),
//! [`settle`] (to the balanced posture on the feet it stands on), [`initiation`] (from
//! standing to the gait's start, the rear foot unloading).

pub mod assemble;
pub mod dynamics;
pub mod initiation;
pub mod layout;
pub mod parameters;
pub mod posture;
pub mod report;
pub mod settle;
pub mod trajectory;

use nalgebra::{SMatrix, SVector, Vector3};
use qp_lite::Status;

use crate::SetupError;
use crate::biped::{
    BipedModel, BipedState, JOINTS, Kinematics, StepContext, TorqueController, Torques,
};
use crate::clf::{ClfError, ResClf, output_dynamics};
use crate::walking::{ContactParameters, WrenchViolation};
use crate::walking::{TickStorage, TickWorkspace};
use assemble::{PostureDynamics, WrenchIn};
use dynamics::{HeldFoot, InputRow};
use layout::{StandingActiveSet, StandingQp, row, variable};

pub use initiation::{GaitStart, Initiation, InitiationSettings, InitiationTick};
pub use layout::{EQUALITIES, INEQUALITIES, VARIABLES};
pub use parameters::StandingParameters;
pub use posture::{BalancedPosture, Posture, PostureError, PostureMotion, PostureReference};
pub use report::{StandingCounters, StandingFault, StandingReport, StandingStatus, WhichFoot};
pub use settle::Settle;
pub use trajectory::{MinimumJerk, posture_reference};

/// The standing controller: its [`StandingCore`], and the model and the solver and problem
/// storage of its QP, its own (the host's runs and tests). The robot loop keeps only the
/// core and lends it the walking controller's.
#[derive(Clone, Debug)]
pub struct StandingController {
    model: BipedModel,
    core: StandingCore,
    qp: TickStorage,
}

/// The standing controller without its model and its QP's storage: the posture's CLF, and
/// what it carries between ticks (warm start, last torques, counters, the set-point). Each
/// tick is lent a [`TickWorkspace`] (a model and the walking QP's shape, [`layout`]): in the
/// robot loop, the walking controller's, so the image holds one model, one solver and one
/// problem for both, ≈ 15 KB of RAM.
#[derive(Clone, Debug)]
pub struct StandingCore {
    parameters: StandingParameters,
    clf: ResClf<6, 3>,
    /// The last solved tick's active set, when `warm` (a flag beside it rather than an
    /// `Option`, whose `None` would not be zero bytes: see [`Self::UNSET`]).
    warm_start: StandingActiveSet,
    warm: bool,
    last_torques: Torques,
    counters: StandingCounters,
    /// The set-point's rate and acceleration ([`Self::set_reference`]); zero for a fixed
    /// posture.
    reference_motion: [Vector3<f64>; 2],
    /// The held foot's most normal force, when it is being unloaded
    /// ([`Self::set_held_foot_limit`]).
    held_load_limit: Option<f64>,
    /// The next tick holds the posture as measured ([`Self::hold_as_measured`]).
    hold_measured: bool,
}

impl StandingController {
    /// Validates `parameters`, solves the CLF's CARE and builds the solver.
    pub fn new(model: BipedModel, parameters: StandingParameters) -> Result<Self, SetupError> {
        let core = StandingCore::new(&model, parameters)?;
        Self::with_core(model, core)
    }

    /// [`Self::new`] with the CLF's CARE already solved ([`StandingCore::new_solved`]).
    pub fn new_solved(
        model: BipedModel,
        parameters: StandingParameters,
        solved: &SolvedStandingClf,
    ) -> Result<Self, SetupError> {
        let core = StandingCore::new_solved(&model, parameters, solved)?;
        Self::with_core(model, core)
    }

    fn with_core(model: BipedModel, core: StandingCore) -> Result<Self, SetupError> {
        let qp = TickStorage::new(core.parameters.qp)?;
        Ok(Self { model, core, qp })
    }

    /// One control tick ([`StandingCore::update`] on the controller's own model and QP
    /// storage).
    pub fn update(&mut self, state: &BipedState) -> StandingReport {
        self.core.update(self.qp.workspace(&self.model), state)
    }

    /// The core, and the model and QP storage it is lent (gait initiation's tick takes
    /// both).
    pub fn parts_mut(&mut self) -> (&mut StandingCore, TickWorkspace<'_>) {
        (&mut self.core, self.qp.workspace(&self.model))
    }

    /// The core: the parameters, the CLF, the counters.
    #[must_use]
    pub fn core(&self) -> &StandingCore {
        &self.core
    }

    /// The QP of the last tick (the fallback's, if it ran), for cross-checking.
    #[must_use]
    pub fn last_problem(&self) -> &StandingQp {
        self.qp.problem()
    }

    /// The parameters in use.
    #[must_use]
    pub fn parameters(&self) -> &StandingParameters {
        self.core.parameters()
    }

    /// The model the controller plans with.
    #[must_use]
    pub fn model(&self) -> &BipedModel {
        &self.model
    }

    /// The posture's RES-CLF.
    #[must_use]
    pub fn clf(&self) -> &ResClf<6, 3> {
        self.core.clf()
    }

    /// Tick counts by status.
    #[must_use]
    pub fn counters(&self) -> &StandingCounters {
        self.core.counters()
    }

    /// [`StandingCore::set_posture`].
    pub fn set_posture(&mut self, posture: Posture) -> Result<(), SetupError> {
        self.core.set_posture(posture)
    }

    /// [`StandingCore::set_reference`].
    pub fn set_reference(&mut self, reference: &PostureReference) -> Result<(), SetupError> {
        self.core.set_reference(reference)
    }

    /// [`StandingCore::set_held_foot_limit`].
    pub fn set_held_foot_limit(&mut self, limit: Option<f64>) -> Result<(), SetupError> {
        self.core.set_held_foot_limit(limit)
    }

    /// [`StandingCore::hold_as_measured`].
    pub fn hold_as_measured(&mut self) {
        self.core.hold_as_measured();
    }

    /// [`StandingCore::holds_as_measured`].
    #[must_use]
    pub fn holds_as_measured(&self) -> bool {
        self.core.holds_as_measured()
    }
}

impl StandingCore {
    /// Not set up: every field zero, every byte of it zero, so the robot loop's `static`
    /// holding one still lies in `.bss` (no flash for its initial value). Its
    /// [`Self::update`] before a set-up holds zero torques (the workspace's solver, zero
    /// too, answers with a status).
    #[cfg(feature = "standing")]
    pub(crate) const UNSET: Self = Self {
        parameters: StandingParameters::UNSET,
        clf: ResClf::UNSET,
        warm_start: StandingActiveSet::empty(),
        warm: false,
        last_torques: Torques::from_array_storage(nalgebra::ArrayStorage([[0.0; JOINTS]; 1])),
        counters: StandingCounters {
            ticks: 0,
            solved: 0,
            without_torque_bounds: 0,
            held: 0,
        },
        reference_motion: [Vector3::new(0.0, 0.0, 0.0); 2],
        held_load_limit: None,
        hold_measured: false,
    };

    /// Validates `parameters` and solves the CLF's CARE (the solver's settings,
    /// `parameters.qp`, are the workspace's the caller lends).
    pub fn new(model: &BipedModel, parameters: StandingParameters) -> Result<Self, SetupError> {
        parameters.validate(model)?;
        Ok(Self::with_clf(parameters, posture_clf(&parameters)?))
    }

    /// [`Self::new`] with the CLF's CARE already solved ([`SolvedStandingClf::solve`], for
    /// these parameters): the same controller bit for bit, without the CARE solver, its
    /// eigenvalue bounds and their kernels in the image (the firmware's build solves it on
    /// the host). Refused ([`ClfError::SolvedForOtherSettings`](crate::clf::ClfError)) if
    /// `solved` was solved for another CLF setting or state weight.
    pub fn new_solved(
        model: &BipedModel,
        parameters: StandingParameters,
        solved: &SolvedStandingClf,
    ) -> Result<Self, SetupError> {
        parameters.validate(model)?;
        Ok(Self::with_clf(
            parameters,
            read_solved_clf(&parameters, solved)?,
        ))
    }

    /// [`Self::new`] (`solved` `None`) or [`Self::new_solved`] in place, as the robot loop
    /// sets up its static: built and moved in, the controller was a 4.6 KB temporary on the
    /// boot's stack, twice. Everything that can fail is checked first, so on an error
    /// nothing is written.
    #[cfg(feature = "standing")]
    #[inline(never)]
    pub(crate) fn set_up(
        &mut self,
        model: &BipedModel,
        parameters: &StandingParameters,
        solved: Option<&SolvedStandingClf>,
    ) -> Result<(), SetupError> {
        parameters.validate(model)?;
        let clf = match solved {
            Some(solved) => read_solved_clf(parameters, solved)?,
            None => posture_clf(parameters)?,
        };
        self.parameters = *parameters;
        self.clf = clf;
        self.restart();
        Ok(())
    }

    fn with_clf(parameters: StandingParameters, clf: ResClf<6, 3>) -> Self {
        Self {
            parameters,
            clf,
            warm_start: StandingActiveSet::empty(),
            warm: false,
            last_torques: Torques::zeros(),
            counters: StandingCounters::default(),
            reference_motion: [Vector3::zeros(); 2],
            held_load_limit: None,
            hold_measured: false,
        }
    }

    /// What a controller carries between ticks, as [`Self::with_clf`] sets it: no warm start,
    /// zero torques and counters, a fixed set-point, no load limit.
    #[cfg(feature = "standing")]
    fn restart(&mut self) {
        self.warm_start = StandingActiveSet::empty();
        self.warm = false;
        self.last_torques = Torques::zeros();
        self.counters = StandingCounters::default();
        self.reference_motion = [Vector3::zeros(); 2];
        self.held_load_limit = None;
        self.hold_measured = false;
    }

    /// The parameters in use.
    #[must_use]
    pub fn parameters(&self) -> &StandingParameters {
        &self.parameters
    }

    /// The posture's RES-CLF.
    #[must_use]
    pub fn clf(&self) -> &ResClf<6, 3> {
        &self.clf
    }

    /// Tick counts by status.
    #[must_use]
    pub fn counters(&self) -> &StandingCounters {
        &self.counters
    }

    /// Changes the posture to hold from the next tick on (the CLF's CARE does not depend on
    /// it).
    pub fn set_posture(&mut self, posture: Posture) -> Result<(), SetupError> {
        posture.validate()?;
        self.parameters.posture = posture;
        self.reference_motion = [Vector3::zeros(); 2];
        Ok(())
    }

    /// Tracks a moving set-point from the next tick on: the posture `reference.value` with
    /// its rate and acceleration, so that the CLF acts on (y − y_d, ẏ − ẏ_d) and the QP's
    /// output accelerations are ÿ − ÿ_d (a fixed posture is the reference at rest,
    /// [`Self::set_posture`]).
    pub fn set_reference(&mut self, reference: &PostureReference) -> Result<(), SetupError> {
        for (name, values) in [
            ("reference.rate", reference.rate),
            ("reference.acceleration", reference.acceleration),
        ] {
            for v in values {
                crate::ParameterError::require_finite(name, v)?;
            }
        }
        self.set_posture(reference.value)?;
        self.reference_motion = [
            Vector3::from(reference.rate),
            Vector3::from(reference.acceleration),
        ];
        Ok(())
    }

    /// Unloads the held foot from the next tick on: with `Some(limit)` its normal force may be
    /// at most `limit` N (≥ 0) instead of at least the least normal force (its friction rows
    /// keep it at least zero), so that a falling limit moves the weight onto the stance foot
    /// until the held foot bears nothing and can lift off (gait initiation); `None` holds it
    /// pressed again.
    pub fn set_held_foot_limit(&mut self, limit: Option<f64>) -> Result<(), SetupError> {
        if let Some(limit) = limit {
            crate::ParameterError::require(
                "held_foot_limit",
                limit,
                limit.is_finite() && limit >= 0.0,
                "finite and >= 0 N",
            )?;
        }
        self.held_load_limit = limit;
        Ok(())
    }

    /// For the next tick only, the set-point is the posture as measured, at its measured
    /// rate, with no acceleration: the CLF sees no error, and the QP asks for the least
    /// output acceleration that the contacts allow. For the tick a settle is asked on (a
    /// stopping landing's, which also holds the impact map), so that its trajectory can be
    /// planned on the next (`robot::modes`); the set-point set before is kept for the ticks
    /// after.
    pub fn hold_as_measured(&mut self) {
        self.hold_measured = true;
    }

    /// Whether the next tick holds the posture as measured ([`Self::hold_as_measured`]).
    #[must_use]
    pub fn holds_as_measured(&self) -> bool {
        self.hold_measured
    }

    /// One control tick, its QP assembled and solved in `qp`.
    pub fn update(&mut self, mut qp: TickWorkspace<'_>, state: &BipedState) -> StandingReport {
        self.counters.ticks += 1;
        let report = self.compute(&mut qp, state);
        self.hold_measured = false;
        match report.status {
            StandingStatus::Solved => self.counters.solved += 1,
            StandingStatus::SolvedWithoutTorqueBounds(_) => {
                self.counters.without_torque_bounds += 1;
            }
            StandingStatus::Held(_) => self.counters.held += 1,
        }
        self.last_torques = report.torques;
        report
    }

    fn held(&self, fault: StandingFault) -> StandingReport {
        StandingReport {
            torques: self.last_torques,
            status: StandingStatus::Held(fault),
            stance_wrench: None,
            held_wrench: None,
            relaxation: None,
            clf_value: f64::NAN,
            outputs: [f64::NAN; 3],
            posture_error: [f64::NAN; 3],
            qp_status: match fault {
                StandingFault::Qp(status) => status,
                _ => Status::Solved,
            },
            qp_iterations: 0,
            predicted_accelerations: None,
        }
    }

    fn compute(&mut self, qp: &mut TickWorkspace<'_>, state: &BipedState) -> StandingReport {
        if !state.is_finite() {
            return self.held(StandingFault::NonFiniteState);
        }
        let k = Kinematics::new(&state.q, &state.qd);
        let model = qp.model;
        // q̈ in the lent storage (the walking controller's, in the robot loop).
        let motion = &mut *qp.dynamics;
        let mut held_foot = HeldFoot::ZERO;
        if let Err(e) = held_foot.update(motion, model, &k) {
            return self.held(StandingFault::Dynamics(e));
        }
        let motion = &*motion;
        let posture = PostureMotion::new(model, &k);
        let measured_rate = posture.rate(&state.qd);
        let (desired, [desired_rate, desired_acceleration]) = if self.hold_measured {
            (posture.value, [measured_rate, Vector3::zeros()])
        } else {
            (
                Vector3::from(self.parameters.posture.outputs()),
                self.reference_motion,
            )
        };
        let error = posture.value - desired;
        let rate = measured_rate - desired_rate;
        let eta = SVector::<f64, 6>::from([error.x, error.y, error.z, rate.x, rate.y, rate.z]);
        let condition = match self.clf.condition(&eta) {
            Ok(c) => c,
            Err(e) => return self.held(StandingFault::Clf(e)),
        };
        let mut outputs = PostureDynamics::new(&posture, motion);
        // The CLF's input is the error's acceleration ÿ − ÿ_d.
        outputs.drift -= desired_acceleration;

        let p = &self.parameters;
        let foot = model.parameters().foot;
        let problem = &mut *qp.problem;
        assemble::cost(problem, &outputs, p.torque_weight, p.relaxation_weight);
        assemble::contact_equalities(problem, motion);
        assemble::clf_row(problem, &condition, &outputs);
        assemble::torque_rows(problem, p.torque_limit);
        let stance_wrench = WrenchIn::Columns(variable::STANCE_WRENCH.start);
        let held_wrench = WrenchIn::Affine(&held_foot.wrench);
        assemble::foot_rows(problem, &row::STANCE_FOOT, stance_wrench, &p.contact, &foot);
        assemble::foot_rows(problem, &row::HELD_FOOT, held_wrench, &p.contact, &foot);
        if let Some(limit) = self.held_load_limit {
            assemble::held_load_limit(problem, &held_foot.wrench, limit);
        }
        assemble::inert_rows(problem);

        let warm_start = self.warm.then_some(&self.warm_start);
        let mut solution = crate::walking::layout::solve(qp.solver, qp.problem, warm_start);
        let mut iterations = solution.iterations;
        let mut status = StandingStatus::Solved;
        if !solution.status.is_solved() && p.torque_limit.is_some() {
            status = StandingStatus::SolvedWithoutTorqueBounds(solution.status);
            assemble::torque_rows(qp.problem, None);
            solution = crate::walking::layout::solve(qp.solver, qp.problem, None);
            iterations = iterations.saturating_add(solution.iterations);
        }
        if !solution.status.is_solved() {
            self.warm = false;
            let mut report = self.held(StandingFault::Qp(solution.status));
            report.qp_iterations = iterations;
            return report;
        }
        self.warm_start = solution.active_set;
        self.warm = true;

        let x = &solution.x;
        let pick = |i: usize| x.get(i).copied().unwrap_or(f64::NAN);
        let torques = Torques::from_fn(|j, _| pick(variable::TORQUES.start + j));
        let inputs = InputRow::from_fn(|i, _| pick(i));
        let first = variable::STANCE_WRENCH.start;
        let stance = [first, first + 1, first + 2].map(pick);
        let held: [f64; 3] = held_foot.wrench.at(&inputs).into();
        // An unloaded held foot may bear nothing.
        let held_contact = ContactParameters {
            min_normal_force: if self.held_load_limit.is_some() {
                0.0
            } else {
                p.contact.min_normal_force
            },
            ..p.contact
        };
        let checked = [
            (WhichFoot::Stance, stance, &p.contact),
            (WhichFoot::Held, held, &held_contact),
        ]
        .into_iter()
        .find_map(|(foot_name, w, contact)| {
            // A held foot unloaded to nothing bears nothing (its wrench zero to round-off,
            // 1 nN), which no sign test should judge.
            if self.held_load_limit.is_some()
                && foot_name == WhichFoot::Held
                && w.iter().all(|c| c.abs() <= UNLOADED)
            {
                return None;
            }
            WrenchViolation::check(w, contact, &foot)
                .err()
                .map(|violation| StandingFault::Wrench {
                    foot: foot_name,
                    violation,
                })
        });
        let (torques, status) = match checked {
            _ if !torques.iter().all(|u| u.is_finite()) => (
                self.last_torques,
                StandingStatus::Held(StandingFault::Qp(solution.status)),
            ),
            // A wrench the ground cannot give keeps the whole report (what the QP asked for
            // is the diagnosis) but holds the last torques.
            Some(fault) => (self.last_torques, StandingStatus::Held(fault)),
            None => (torques, status),
        };
        let predicted_accelerations = match status {
            StandingStatus::Held(_) => None,
            _ => Some(motion.gain * inputs + motion.drift),
        };
        StandingReport {
            torques,
            status,
            stance_wrench: Some(stance),
            held_wrench: Some(held),
            relaxation: Some(pick(variable::RELAXATION)),
            clf_value: condition.value,
            outputs: posture.value.into(),
            posture_error: error.into(),
            qp_status: solution.status,
            qp_iterations: iterations,
            predicted_accelerations,
        }
    }
}

/// The posture's RES-CLF for `parameters` (its CARE solved here).
fn posture_clf(parameters: &StandingParameters) -> Result<ResClf<6, 3>, ClfError> {
    let (f, g, positions) = output_dynamics::<6, 3>();
    let q = SMatrix::identity() * parameters.state_weight;
    ResClf::new(f, g, q, positions, &parameters.res_clf)
}

/// The posture CLF from `solved`, if it was solved for these parameters' CLF settings and
/// state weights.
fn read_solved_clf(
    parameters: &StandingParameters,
    solved: &SolvedStandingClf,
) -> Result<ResClf<6, 3>, SetupError> {
    let (header, words) = solved.words.split_at(SolvedStandingClf::INPUT_WORDS);
    let inputs = SolvedStandingClf::inputs(parameters);
    let other = || SetupError::from(ClfError::SolvedForOtherSettings);
    if header
        .iter()
        .map(|w| w.to_bits())
        .ne(inputs.map(f64::to_bits))
    {
        return Err(other());
    }
    let (_, g, _) = output_dynamics::<6, 3>();
    let mut clf = ResClf::UNSET;
    if !clf.read_solution(&g, words) {
        return Err(other());
    }
    Ok(clf)
}

/// The standing CLF's CARE solution as plain numbers, headed by the CLF settings and state
/// weight it was solved for (as the walking controller's
/// [`SolvedClfs`](crate::walking::SolvedClfs)): the firmware's build solves it on the host
/// and the image sets the controller up from it ([`StandingController::new_solved`]).
#[derive(Clone, Copy, Debug)]
pub struct SolvedStandingClf {
    words: [f64; SolvedStandingClf::WORDS],
}

/// Equal when every number is, bit for bit (the header's NaN for `None` included).
impl PartialEq for SolvedStandingClf {
    fn eq(&self, other: &Self) -> bool {
        crate::clf::same_bits(&self.words, &other.words)
    }
}

impl SolvedStandingClf {
    /// The header: ε, c₃ (NaN for `None`), the CARE's shift (NaN for `None`), tolerance and
    /// iteration cap, and the state weight.
    const INPUT_WORDS: usize = 6;

    /// How many numbers the solution takes, header included.
    pub const WORDS: usize = Self::INPUT_WORDS + ResClf::<6, 3>::SOLUTION_WORDS;

    /// Solves the posture CLF's CARE for `parameters` (its CLF settings and state weight).
    pub fn solve(parameters: &StandingParameters) -> Result<Self, ClfError> {
        let clf = posture_clf(parameters)?;
        let mut words = [0.0; Self::WORDS];
        let (header, solution) = words.split_at_mut(Self::INPUT_WORDS);
        for (w, input) in header.iter_mut().zip(Self::inputs(parameters)) {
            *w = input;
        }
        clf.write_solution(solution);
        Ok(Self { words })
    }

    /// The solution from the numbers [`SolvedStandingClf::words`] gave (a build script's
    /// output).
    #[must_use]
    pub const fn from_words(words: [f64; Self::WORDS]) -> Self {
        Self { words }
    }

    /// The solution as numbers, header first.
    #[must_use]
    pub fn words(&self) -> &[f64; Self::WORDS] {
        &self.words
    }

    #[allow(clippy::cast_precision_loss)] // an iteration cap, far below 2⁵³
    fn inputs(parameters: &StandingParameters) -> [f64; Self::INPUT_WORDS] {
        let settings = &parameters.res_clf;
        [
            settings.epsilon,
            settings.rate.unwrap_or(f64::NAN),
            settings.care.shift.unwrap_or(f64::NAN),
            settings.care.tolerance,
            settings.care.max_iterations as f64,
            parameters.state_weight,
        ]
    }
}

impl TorqueController for StandingController {
    fn torques(&mut self, _t: f64, state: &BipedState, _step: &StepContext) -> Torques {
        self.update(state).torques
    }
}

const _: () = assert!(variable::TORQUES.end == JOINTS);

/// A wrench component of an unloaded held foot this small (N, N·m) is zero.
const UNLOADED: f64 = 1e-9;

#[cfg(test)]
mod tests;
