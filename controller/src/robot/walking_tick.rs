//! The robot loop's walking tick: the step logic before the walking controller (rates,
//! kinematics, the swing foot, the touchdown with its impact map and relabelling), the
//! controller, and the supervisor, limits and diagnostics after it.

use super::*;

/// What the walking tick's step logic hands to the part after the controller.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepLogic {
    swing: SwingFoot,
    touchdown: Option<Touchdown>,
    hip_height: f64,
}

impl RobotLoop {
    /// A walking tick on a valid reading: the step logic, the walking controller, then the
    /// supervisor and the limits. The parts before and after the controller are out of
    /// line, so that while the controller runs, this frame holds little more than its
    /// report (the stack's deepest chain passes through here).
    pub(super) fn walk(
        &mut self,
        r: &Reading,
        elapsed: f64,
        observer: &mut dyn TickObserver,
    ) -> RobotOutput {
        let step = self.step_logic(r, elapsed);
        #[cfg(feature = "standing")]
        if step.touchdown.is_some() && self.command == RobotCommand::Stand {
            return self.stop_at_landing(r, step.touchdown);
        }
        self.walking_tick(r, &step, observer)
    }

    /// The walking controller's tick after the step logic. Out of line so that its frame
    /// (the controller's report) is not on the stack under a stopping landing's standing
    /// tick, which `walk` calls instead.
    #[cfg_attr(feature = "standing", inline(never))]
    fn walking_tick(
        &mut self,
        r: &Reading,
        step: &StepLogic,
        observer: &mut dyn TickObserver,
    ) -> RobotOutput {
        let context = self.step_context();
        // The estimator's d̂ (zero unless its model-error state is on, and from each
        // touchdown, where the estimator forgets it, until it has seen the new step), for
        // the controller's feedforward.
        #[cfg(feature = "model-error")]
        self.controller.set_model_error(
            Some(&crate::biped::Torques::from(to_joints(
                self.estimator.model_error(),
                self.stance,
            ))),
            context.step,
        );
        #[cfg(feature = "motor-lag")]
        self.tell_torque_interval();
        let report = self
            .controller
            .update_observed(&self.state, &context, observer);
        self.modelled_at = self.ticks;
        self.has_model = true;
        observer.enter(Part::Robot);
        self.after_controller(r, step, &report)
    }

    /// The walking tick's step logic before the controller: rates, kinematics, the swing
    /// foot, touchdown (the impact map, the relabelling), and the state the controller gets.
    #[inline(never)]
    fn step_logic(&mut self, r: &Reading, elapsed: f64) -> StepLogic {
        self.rates = self.rates_from(r, elapsed, true);
        let q = self.configuration(&self.angles_for(r));
        let qd = self.velocity(&self.rates);
        let k = Kinematics::new(&q, &qd);
        #[cfg(feature = "told-delay")]
        let swing_pitch;
        let (swing, swing_ankle) = {
            let model = self.controller.model();
            let gait = &self.controller.parameters().gait;
            let foot = model.swing_foot(&k);
            #[cfg(feature = "told-delay")]
            {
                swing_pitch = foot.pose.z;
            }
            let time = StateTime::new(
                self.controller.outputs(),
                gait,
                &q,
                &qd,
                &self.start_configuration,
            );
            let swing = SwingFoot {
                phase: time.tau / gait.step_time,
                height: foot.pose.y - q[index::PZ],
                rate: foot.jacobian.row(1).transpose().dot(&qd),
            };
            (swing, [foot.pose.x, foot.pose.y])
        };
        // The fall checks on the counts' own angles, unfiltered: the hip above the stance
        // sole with the stance foot flat, through the calf (φ = θ_sa) and the thigh
        // (φ = θ_sa + θ_sk).
        let hip_above_sole = {
            let p = self.controller.model().parameters();
            let [sa, sk, ..] = to_joints(&r.angles, self.stance);
            p.foot.ankle_height
                + p.calf.length * libm::cos(sa)
                + p.thigh.length * libm::cos(sa + sk)
        };
        let touchdown = self.contact.update(&r.contact, self.stance, &swing);
        let mut hip_height = hip_above_sole;
        if let Some(t) = &touchdown {
            // The new stance sole is the landing's height above the old.
            hip_height -= t.height;
            let impact = if r.measured_rates.is_none() {
                self.impact(&k, t.source)
            } else {
                None
            };
            // The landing foot's pitch becomes the stance foot's, as the impact map has it
            // (before `land`, whose q⁺ is built with it).
            #[cfg(feature = "told-delay")]
            if self.parameters.touchdown.carry_pitch {
                self.foot_pitch = swing_pitch;
            }
            self.land(t, swing_ankle, impact.as_ref(), r);
        }
        self.state = if touchdown.is_some() {
            BipedState {
                q: self.configuration(&self.angles_for(r)),
                qd: self.velocity(&self.rates),
            }
        } else {
            BipedState { q, qd }
        };
        StepLogic {
            swing,
            touchdown,
            hip_height,
        }
    }

    /// The walking tick after the controller: the supervisor, the limits, the diagnostics.
    #[inline(never)]
    fn after_controller(
        &mut self,
        r: &Reading,
        step: &StepLogic,
        report: &TickReport,
    ) -> RobotOutput {
        let StepLogic {
            swing,
            touchdown,
            hip_height,
        } = *step;
        let [sa, sk, sh, ..] = to_joints(&r.angles, self.stance);
        let chain = sa + sk + sh;
        let (pitch, roll) = match r.imu {
            Some(imu) => (imu.pitch, Some(imu.pitch - chain)),
            None => (chain, None),
        };
        let posture = Posture {
            pitch,
            hip_height,
            roll,
        };
        let tripped = self.supervisor.check(&posture, &report.status).is_some();
        let (torques, status, limits) = if tripped {
            let out = self.damp(None);
            (out.torques, out.status, out.diagnostics.limits)
        } else {
            let wanted = match report.status {
                // Held: the torques the motors have, whatever the controller last returned
                // (after a reset or a limit, those are not the same).
                TickStatus::Held(_) => self.last_output,
                _ => to_motors(&report.torques.into(), self.stance),
            };
            // Lagging motors told: the QP's torques are what the coming period is to
            // deliver, and the command is the lag's inverse (feature `motor-lag`).
            #[cfg(feature = "motor-lag")]
            let wanted = match (&self.lag, report.status) {
                (Some(lag), TickStatus::Solved | TickStatus::SolvedWithoutBarriers(_)) => {
                    lag.command_for(&wanted)
                }
                _ => wanted,
            };
            let (torques, limits) = self.limit(&wanted);
            // The prediction is for the torques the controller returned: it holds only
            // while the motors get exactly those.
            match report.predicted_accelerations {
                Some(a) if !limits.any() && !matches!(report.status, TickStatus::Held(_)) => {
                    self.prediction = to_motors(&a.into(), self.stance);
                    self.has_prediction = true;
                }
                _ => self.has_prediction = false,
            }
            #[cfg(feature = "told-delay")]
            self.delay_prediction();
            (torques, RobotStatus::Walking(report.status), limits)
        };
        let mut d = self.diagnostics(None);
        d.controller = ControllerReport::Walking(*report);
        d.touchdown = touchdown;
        d.tau = report.tau;
        d.torso_pitch = pitch;
        d.stance_foot_roll = roll;
        d.hip_height = hip_height;
        d.swing_height = swing.height;
        d.limits = limits;
        RobotOutput {
            torques,
            status,
            diagnostics: d,
        }
    }

    /// The impact map at the touchdown's kinematics `k` (the old stance's labelling). When
    /// the touchdown is a contact edge (sampled at the impact) and the last tick ran the
    /// walking controller on this step, its D⁻¹ is the one of a
    /// configuration a period's motion away, and the impact reuses it (one 9×9 by 9×3
    /// product instead of building D, its 9×9 Cholesky factor and a 9×3 solve); else the
    /// model's full impact map.
    #[inline(never)]
    fn impact(&self, k: &Kinematics, source: TouchdownSource) -> Option<Impact> {
        let model = self.controller.model();
        let previous = source == TouchdownSource::Contact
            && self.has_model
            && self.modelled_at == self.ticks.wrapping_sub(1);
        match self
            .controller
            .modelled_inverse_inertia(self.step)
            .filter(|_| previous)
        {
            Some(inverse) => model.impact_with_inverse_inertia(k, &inverse).ok(),
            None => model.impact(k).ok(),
        }
    }

    /// A touchdown of `t.leg` with the swing ankle at `swing_ankle` and the model's
    /// `impact` at the estimated pre-impact state (none with measured rates): odometry, the
    /// rate estimate's jump, the relabelling, q⁺ and the step count.
    fn land(&mut self, t: &Touchdown, swing_ankle: [f64; 2], impact: Option<&Impact>, r: &Reading) {
        self.ankle = swing_ankle;
        self.landing_height = t.height;
        self.landed = true;
        if let Some(impact) = impact {
            let mut joints = [0.0; JOINTS];
            for (slot, value) in joints
                .iter_mut()
                .zip(impact.qd.iter().skip(index::JOINT_START))
            {
                *slot = *value;
            }
            if joints.iter().all(|v| v.is_finite()) {
                self.rates = to_motors(&joints, t.leg);
                self.estimator.set_rates(&self.rates);
            }
        }
        self.stance = t.leg;
        self.step = self.step.wrapping_add(1);
        self.started_at = self.time();
        self.start_configuration = self.configuration(&self.angles_for(r));
        self.contact.landed(t.leg);
        // The prediction was for the old stance's torques.
        self.has_prediction = false;
        #[cfg(feature = "told-delay")]
        self.forget_delayed();
    }
}
