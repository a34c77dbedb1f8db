//! The walking controller's construction: validating its parameters, building its model,
//! its CLFs (their CAREs solved here or read from a build's solution) and its solver, by
//! value or where the controller lies (the robot loop's static).

use super::*;

impl WalkingController {
    /// Validates `parameters`, solves the three CAREs and builds the solver. (The model is
    /// rebuilt from its parameters, of which `BipedModel::new` is a function.)
    ///
    /// With a torque bound, it also checks that the bound can hold the gait's first posture
    /// against gravity (which needs the gait's initial condition, a Newton solve: the
    /// firmware, whose compiled-in parameters have no bound, sets up with
    /// [`WalkingController::set_up`] and does not carry that code).
    pub fn new(model: BipedModel, parameters: WalkingParameters) -> Result<Self, SetupError> {
        if let Some(limit) = parameters.torque_limit {
            parameters.validate()?;
            parameters::check_torque_limit(&model, &parameters.gait, limit)?;
        }
        let mut controller = Self::UNSET;
        controller.set_up(model.parameters(), &parameters)?;
        Ok(controller)
    }

    /// Builds the controller for the model of `model` and for `parameters` where `self`
    /// lies, whatever it held before: the controller [`WalkingController::new`] returns
    /// (warm start, torques and counters reset). Every field is built in place, the model
    /// and the CLFs in calls of their own, so the stack holds the largest one part's work
    /// (the CAREs', about 6 KiB) and never a copy of the controller. On an error `self` is
    /// left not set up: every tick holds until a `set_up` succeeds.
    pub fn set_up(
        &mut self,
        model: &BipedParameters,
        parameters: &WalkingParameters,
    ) -> Result<(), SetupError> {
        self.ready = false;
        parameters.validate()?;
        self.clfs
            .set_up(&parameters.clf.res_clf, parameters.clf.state_weight)?;
        self.set_up_around_clfs(model, parameters)
    }

    /// [`WalkingController::set_up`] with the CAREs solved ahead of time: the same
    /// controller, bit for bit, if `solved` is [`SolvedClfs::solve`] of `parameters.clf`
    /// (else [`ClfError::SolvedForOtherSettings`](crate::clf::ClfError)). The firmware's
    /// build solves them for the configuration it compiles in, so that the image carries no
    /// CARE solver.
    pub fn set_up_solved(
        &mut self,
        model: &BipedParameters,
        parameters: &WalkingParameters,
        solved: &SolvedClfs,
    ) -> Result<(), SetupError> {
        self.ready = false;
        parameters.validate()?;
        let clf = &parameters.clf;
        self.clfs.install(solved, &clf.res_clf, clf.state_weight)?;
        self.set_up_around_clfs(model, parameters)
    }

    /// Everything of the set-up but the CLFs.
    fn set_up_around_clfs(
        &mut self,
        model: &BipedParameters,
        parameters: &WalkingParameters,
    ) -> Result<(), SetupError> {
        self.barriers = WalkingBarriers::new(&parameters.barriers, &parameters.boundaries)?;
        self.solver.set_up(parameters.qp)?;
        self.set_up_model(model)?;
        self.parameters = *parameters;
        self.problem = WalkingQp::zeroed();
        self.warm_start = WalkingActiveSet::empty();
        self.warm = false;
        self.last_torques = Torques::zeros();
        self.last_step = 0;
        self.counters = TickCounters::default();
        self.inertia.valid = false;
        #[cfg(feature = "gait-switch")]
        {
            self.switch = None;
            self.transition = SwitchTransition::NONE;
            self.step_transition = 0.0;
        }
        #[cfg(feature = "stale-rows")]
        {
            self.stale = StaleRows::OFF;
            self.stale_after = None;
            self.stale_counters = StaleCounters::default();
        }
        #[cfg(feature = "model-error")]
        {
            self.model_error = ModelErrorFeedforward::OFF;
        }
        #[cfg(feature = "landing-approach")]
        {
            self.approach = LandingApproach::OFF;
            self.approach_reached = false;
            self.anchor = approach::PhaseAnchor::NONE;
            self.soles = approach::Soles::NONE;
        }
        #[cfg(feature = "motor-lag")]
        {
            self.torque_interval = None;
            self.lag_horizon = 0.0;
            self.lag_change_weight = 0.0;
        }
        self.ready = true;
        Ok(())
    }

    /// The model and its outputs, in a call of its own so that the model's temporary
    /// (3 KiB) is off the stack while the CAREs are solved.
    #[inline(never)]
    fn set_up_model(&mut self, model: &BipedParameters) -> Result<(), SetupError> {
        self.model = BipedModel::new(*model)?;
        self.outputs = WalkingOutputs::new(&self.model);
        Ok(())
    }
}
