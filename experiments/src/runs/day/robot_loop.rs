//! The day through the robot loop alone ([`run_robot_loop`]): the same day as [`super::run`],
//! the controllers fed the plant's sensors instead of its state, the loop told only "stand",
//! "walk" and "stand" again. Owns the loop's side of the day (its commands by time and step
//! count, the gait plan's switches, each tick's mode and status, the standing QPs'
//! cross-check); the summary, the cut at rest and the files are the day's own.

use super::*;

/// The day of `settings` through the robot loop alone, on our plant: the loop reads `robot`'s
/// sensors (encoder counts, heel and toe loads) and is told only "stand" (from its first frame
/// on), "walk" (at `stand_time`) and "stand" again (once it has counted `steps − 1` landings):
/// its own modes settle, stand, start, walk the speed schedule (its walking controller's gait
/// switched as [`run`]'s), stop at the next landing and stand
/// ([`controller::robot::modes`]). The plant's stopping landing is that one, as in [`run`]; the
/// phases are the loop's supervisor's (settling and standing before the walk are the day's
/// standing, initiating its start, after the walk its stop), the rest speed
/// [`LOOP_REST_SPEED`]; every QP, walking and standing, cross-checked by Clarabel if asked.
pub fn run_robot_loop(
    model: &BipedModel,
    settings: &DaySettings,
    robot: &RobotInterface,
) -> Result<DayRun, RunError> {
    run_robot_loop_with(model, settings, robot, |tick| tick.output.torques)
}

/// One tick of the day through the robot loop: what the loop was told and read, and what it
/// answered.
#[derive(Clone, Copy, Debug)]
pub struct LoopTick<'a> {
    /// The command in force for this tick (given before it).
    pub command: RobotCommand,
    /// The frame it read.
    pub frame: &'a SensorFrame,
    /// What it answered.
    pub output: &'a RobotOutput,
}

/// [`run_robot_loop`] with the motors' torques `apply`'s for each tick (the loop's own, or
/// the firmware's in the host-in-the-loop day, which `apply` tells the same commands and
/// frames).
pub fn run_robot_loop_with(
    model: &BipedModel,
    settings: &DaySettings,
    robot: &RobotInterface,
    apply: impl FnMut(&LoopTick) -> MotorTorques,
) -> Result<DayRun, RunError> {
    settings.validate()?;
    let settings = &DaySettings {
        rest_speed: LOOP_REST_SPEED,
        ..settings.clone()
    };
    let plan = settings.command.plan(settings.steps);
    let mut plant_settings = SimulationSettings::for_model(model, day_duration(settings, &plan));
    plant_settings.stop_at_landing = Some(settings.steps);
    plant_settings.impact_duration = settings.impact_duration;
    let simulator = HybridSimulator::new(*model, plant_settings)?;
    let mut robot_loop = Box::new(RobotLoop::UNSET);
    robot_loop.set_up(model.parameters(), &settings.walking, &robot.parameters)?;
    robot_loop.set_up_modes(&ModeParameters {
        standing: settings.start_standing,
        initiation: InitiationSettings {
            ready_time: settings.ready_time,
            initiation_time: settings.initiation_time,
            handover_load: settings.handover_load,
            lift_off_load: None,
        },
        settling_time: settings.settling_time,
        settling_deceleration: settings.settling_deceleration,
    })?;
    let initial = Initiation::new(model, &settings.start_settings())?.initial_state();
    let day = LoopDay {
        robot: robot_loop,
        switcher: Switcher::new(&settings.command, settings.steps),
        oracle: WalkingOracle {
            enabled: settings.cross_check,
            ..WalkingOracle::default()
        },
        start: ClarabelAgreement::default(),
        stop: Vec::new(),
        cross_check: settings.cross_check,
        walk_at: settings.stand_time,
        steps: settings.steps as u32,
        walked: false,
        ticks: Vec::new(),
        apply,
    };
    let wired = Wired::new(&simulator, day, robot.sensors, INITIAL_STANCE);
    let (trajectory, wired) = wired.run_from_double_support(BipedState {
        q: initial.q,
        qd: initial.qd,
    });
    let day = wired.into_controller();
    let (walking, start, stop) = (day.oracle.agreement, day.start, day.stop);
    finish(
        model,
        settings,
        &plan,
        trajectory,
        day.ticks,
        |end| {
            let mut agreement = ClarabelAgreement::default();
            for (_, verdict) in stop.iter().filter(|(t, _)| *t <= end) {
                agreement.count(verdict);
            }
            Agreements {
                walking,
                start,
                stop: agreement,
            }
        },
        Some("robot loop".into()),
    )
}

/// The robot loop through the day: commanded by time and its own step count, its gait
/// switched by the plan, every tick's mode and status recorded.
struct LoopDay<A> {
    robot: Box<RobotLoop>,
    switcher: Switcher,
    oracle: WalkingOracle,
    start: ClarabelAgreement,
    /// The stop's standing QPs' verdicts, with their times (the day is cut at its end).
    stop: Vec<(f64, Verdict)>,
    cross_check: bool,
    walk_at: f64,
    steps: u32,
    /// Whether the loop has walked (the double-support modes after it are the stop).
    walked: bool,
    ticks: Vec<(f64, Mode, u8)>,
    apply: A,
}

impl<A: FnMut(&LoopTick) -> MotorTorques> MotorController for LoopDay<A> {
    fn motor_torques(&mut self, t: f64, frame: &SensorFrame) -> MotorTorques {
        let step = self.robot.step_context().step;
        let command = if t >= self.walk_at && !(self.walked && step + 1 >= self.steps) {
            RobotCommand::Walk
        } else {
            RobotCommand::Stand
        };
        // The loop has its modes set up: neither command is refused.
        let _ = self.robot.command(command);
        let output = self.robot.tick_observed(Some(frame), &mut self.oracle);
        let d = &output.diagnostics;
        self.switcher
            .after_tick(d.step, self.robot.controller_mut());
        let state = self.robot.supervisor_state();
        self.walked |= state == SupervisorState::Walking;
        let mode = match state {
            SupervisorState::Initiating => Mode::Starting,
            SupervisorState::Settling | SupervisorState::Standing if self.walked => Mode::Stopping,
            SupervisorState::Settling | SupervisorState::Standing => Mode::Standing,
            _ => Mode::Walking,
        };
        let status = match output.status {
            RobotStatus::Walking(s) => walking_status_index(s),
            RobotStatus::Standing(s) => standing_status_index(s),
            _ => 2,
        };
        if let (true, Some(report)) = (self.cross_check, d.standing().copied())
            && !matches!(report.status, controller::standing::StandingStatus::Held(_))
        {
            // The standing QP was solved in the walking controller's storage.
            let problem = self.robot.controller().last_problem();
            if mode == Mode::Stopping {
                let verdict = ClarabelAgreement::default().check(problem, &report);
                self.stop.push((t, verdict));
            } else {
                self.start.check(problem, &report);
            }
        }
        self.ticks.push((t, mode, status as u8));
        (self.apply)(&LoopTick {
            command,
            frame,
            output: &output,
        })
    }
}
