//! The robot loop's modes (issue 21, `controller::robot::modes`): the loop alone, on sensor
//! frames from our plant, stands, starts when told to walk, walks, stops at the landing after
//! it is told to stand, and stands again — every transition in the supervisor's state and
//! every tick physical in the plant. A loop without the standing controller refuses to stand.

use controller::biped::{BipedModel, BipedParameters, BipedState, Coordinates};
use controller::robot::RobotStatus;
use controller::robot::{
    CommandError, ModeParameters, MotorTorques, RobotCommand, RobotLoop, RobotOutput,
    RobotParameters, SensorFrame, SupervisorState,
};
use controller::standing::StandingStatus;
use controller::standing::posture::balanced_posture;
use controller::walking::{TickStatus, WalkingParameters};
use plant::{HybridSimulator, MotorController, Outcome, SensorModel, SimulationSettings, Wired};

/// The loop on the plant, commanded by `script` each tick (time, the last output), recording
/// each tick's time, supervisor state and output.
struct Scripted<S> {
    robot: Box<RobotLoop>,
    script: S,
    ticks: Vec<(f64, SupervisorState, RobotOutput)>,
}

impl<S: FnMut(f64, Option<&RobotOutput>) -> RobotCommand> MotorController for Scripted<S> {
    fn motor_torques(&mut self, t: f64, frame: &SensorFrame) -> MotorTorques {
        let command = (self.script)(t, self.ticks.last().map(|(_, _, o)| o));
        self.robot.command(command).unwrap();
        let output = self.robot.tick(Some(frame));
        self.ticks.push((t, self.robot.supervisor_state(), output));
        output.torques
    }
}

fn robot_loop(model: &BipedModel, walking: &WalkingParameters) -> Box<RobotLoop> {
    let mut robot = Box::new(RobotLoop::UNSET);
    robot
        .set_up(model.parameters(), walking, &RobotParameters::DEFAULT)
        .unwrap();
    let modes = ModeParameters::for_gait(model, &walking.gait).unwrap();
    robot.set_up_modes(&modes).unwrap();
    robot
}

/// The loop of `robot_loop` on `simulator` from `initial` (both feet down) on exact 4096-count
/// sensors, commanded by `script`: the plant's record and every tick's.
fn run_scripted<S: FnMut(f64, Option<&RobotOutput>) -> RobotCommand>(
    simulator: &HybridSimulator,
    robot: Box<RobotLoop>,
    initial: BipedState,
    script: S,
) -> (plant::Trajectory, Vec<(f64, SupervisorState, RobotOutput)>) {
    let controller = Scripted {
        robot,
        script,
        ticks: Vec::new(),
    };
    let sensors = SensorModel::exact(RobotParameters::DEFAULT.sensors);
    let wired = Wired::new(simulator, controller, sensors, controller::robot::Leg::Left);
    let (trajectory, wired) = wired.run_from_double_support(initial);
    (trajectory, wired.into_controller().ticks)
}

/// The states in the order the run went through them, each once per stretch.
fn sequence(ticks: &[(f64, SupervisorState, RobotOutput)]) -> Vec<(&'static str, f64)> {
    let mut out: Vec<(&'static str, f64)> = Vec::new();
    for (t, state, _) in ticks {
        if out.last().is_none_or(|(name, _)| *name != state.name()) {
            out.push((state.name(), *t));
        }
    }
    out
}

#[test]
fn the_loop_stands_starts_walks_stops_and_stands_again_on_sensor_frames() {
    let walking = WalkingParameters::refit();
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let steps = 3;
    let mut settings = SimulationSettings::for_model(&model, 8.0);
    settings.stop_at_landing = Some(steps);
    let simulator = HybridSimulator::new(model, settings).unwrap();
    let balanced = balanced_posture(&model, &walking.gait).unwrap();
    let initial = BipedState {
        q: balanced.q,
        qd: Coordinates::zeros(),
    };
    // Stand, walk from 1 s on, stand again once the loop has counted `steps − 1` landings
    // (the next one, the plant's `steps`-th, is the stopping landing).
    let script = |t: f64, last: Option<&RobotOutput>| {
        let stepped = last.map_or(0, |o| o.diagnostics.step);
        if t >= 1.0 && stepped + 1 < steps as u32 {
            RobotCommand::Walk
        } else {
            RobotCommand::Stand
        }
    };
    let (trajectory, ticks) =
        run_scripted(&simulator, robot_loop(&model, &walking), initial, script);
    let ticks = &ticks;
    assert_eq!(
        trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        sequence(ticks)
    );
    let modes = sequence(ticks);
    let names: Vec<_> = modes.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        [
            "settling",
            "standing",
            "initiating",
            "walking",
            "settling",
            "standing"
        ]
    );
    let at = |name: &str, from: usize| modes.iter().skip(from).find(|m| m.0 == name).unwrap().1;
    let dt = 1.0 / RobotParameters::DEFAULT.rate;
    // Settled after the settle's 0.5 s; the start at the command; the handover after the
    // ready posture's 0.5 s and the initiation's 0.7 s.
    assert!((at("standing", 0) - 0.5).abs() < 1.5 * dt, "{modes:?}");
    assert!((at("initiating", 0) - 1.0).abs() < 1.5 * dt, "{modes:?}");
    assert!((at("walking", 0) - 2.2).abs() < 1.5 * dt, "{modes:?}");
    // The stop at the plant's stopping landing, on the tick that sees it.
    let landing = trajectory.impacts[steps - 1].t;
    let stopped = at("settling", 2);
    assert!(
        stopped >= landing && stopped - landing < 1.5 * dt,
        "{stopped} {landing}"
    );
    assert!(
        (at("standing", 2) - stopped - 0.5).abs() < 1.5 * dt,
        "{modes:?}"
    );
    assert_eq!(trajectory.impacts.len(), steps);
    // Every tick's QP solved, standing or walking: no hold, no fallback, no damping.
    for (t, state, output) in ticks {
        let solved = matches!(
            output.status,
            RobotStatus::Walking(TickStatus::Solved)
                | RobotStatus::Standing(StandingStatus::Solved)
        );
        assert!(solved, "{t}: {} {}", state.name(), output.status);
    }
    // At rest at the end, to the encoders' resolution: over the last 0.5 s the hip moves
    // within 0.5 mm (a 4096-count encoder's quantum is 1.3 mm of hip motion through the
    // 0.86 m leg; the standing QP on the rates estimated from counts keeps the hip in a
    // limit cycle of about ±0.1 mm, peaks of 5–7 mm/s), and below 1 cm/s.
    let end = trajectory.end_time;
    let last: Vec<_> = trajectory
        .samples
        .iter()
        .filter(|s| s.t >= end - 0.5)
        .map(|s| {
            let k = controller::biped::Kinematics::new(&s.state.q, &s.state.qd);
            let hip = model.hip_motion(&k);
            (hip.position.x, (hip.jacobian * s.state.qd).norm())
        })
        .collect();
    let (low, high) = last
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (x, _)| {
            (l.min(*x), h.max(*x))
        });
    let fastest = last.iter().map(|(_, v)| *v).fold(0.0, f64::max);
    assert!(high - low < 5e-4, "{}", high - low);
    assert!(fastest < 1e-2, "{fastest}");
}

#[test]
fn told_to_stand_while_starting_the_loop_settles_back_and_stands() {
    let walking = WalkingParameters::refit();
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let simulator =
        HybridSimulator::new(model, SimulationSettings::for_model(&model, 3.0)).unwrap();
    let balanced = balanced_posture(&model, &walking.gait).unwrap();
    let initial = BipedState {
        q: balanced.q,
        qd: Coordinates::zeros(),
    };
    // Walk from 0.6 s; stand again at 1.4 s, 0.3 s into the initiation's unloading.
    let script = |t: f64, _: Option<&RobotOutput>| {
        if (0.6..1.4).contains(&t) {
            RobotCommand::Walk
        } else {
            RobotCommand::Stand
        }
    };
    let (trajectory, ticks) =
        run_scripted(&simulator, robot_loop(&model, &walking), initial, script);
    let ticks = &ticks;
    assert_eq!(trajectory.outcome, Outcome::Completed);
    assert!(trajectory.impacts.is_empty());
    let modes = sequence(ticks);
    let names: Vec<_> = modes.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        ["settling", "standing", "initiating", "settling", "standing"],
        "{modes:?}"
    );
    let dt = 1.0 / RobotParameters::DEFAULT.rate;
    assert!((modes[3].1 - 1.4).abs() < 1.5 * dt, "{modes:?}");
    // Back on both feet: the rear foot pressed again by the end.
    let (_, _, last) = ticks.last().unwrap();
    let held = last.diagnostics.standing().unwrap().held_wrench.unwrap();
    assert!(held[1] > 20.0, "{held:?}");
}

/// The refit gait's loop, set up without the standing controller.
fn walking_loop() -> (BipedModel, WalkingParameters, Box<RobotLoop>) {
    let walking = WalkingParameters::refit();
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let mut robot = Box::new(RobotLoop::UNSET);
    robot
        .set_up(model.parameters(), &walking, &RobotParameters::DEFAULT)
        .unwrap();
    (model, walking, robot)
}

#[test]
fn a_loop_without_the_standing_controller_refuses_to_stand() {
    let (_, _, mut robot) = walking_loop();
    assert_eq!(
        robot.command(RobotCommand::Stand),
        Err(CommandError::NoStandingController)
    );
    assert_eq!(robot.commanded(), RobotCommand::Walk);
}

/// The standing QP is solved by the walking controller's solver (one in the image): modes
/// whose standing QP asks other solver settings are refused by name, and the loop is left
/// without them (it still refuses to stand).
#[test]
fn modes_with_other_solver_settings_than_the_walks_are_refused() {
    let (model, walking, mut robot) = walking_loop();
    let mut modes = ModeParameters::for_gait(&model, &walking.gait).unwrap();
    modes.standing.qp.max_iterations += 1;
    let error = robot.set_up_modes(&modes).unwrap_err();
    assert!(error.to_string().contains("standing.qp"), "{error}");
    assert_eq!(
        robot.command(RobotCommand::Stand),
        Err(CommandError::NoStandingController)
    );
}

/// The modes are set up in place in the loop's storage: a second set-up that is refused
/// leaves the first one's modes, which still stand.
#[test]
fn refused_modes_leave_the_modes_set_up_before() {
    let (model, walking, mut robot) = walking_loop();
    let modes = ModeParameters::for_gait(&model, &walking.gait).unwrap();
    robot.set_up_modes(&modes).unwrap();
    let before = format!("{:?}", robot.standing_controller().unwrap());

    let mut refused = modes;
    refused.settling_deceleration = -1.0;
    assert!(robot.set_up_modes(&refused).is_err());
    let mut refused = modes;
    refused.standing.state_weight = f64::NAN;
    assert!(robot.set_up_modes(&refused).is_err());

    assert_eq!(
        format!("{:?}", robot.standing_controller().unwrap()),
        before
    );
    assert_eq!(robot.command(RobotCommand::Stand), Ok(()));
}
