//! A controller told its actuation delay plans across the impacts that fall within it: at
//! the touchdown it computes the torques of the state just after the impact (the same
//! torques a controller without a delay computes there, in the labelling before it), and
//! with that the main walk survives two ticks of delay it cannot survive unknown.

use controller::biped::{BipedModel, StepContext, relabel_torques};
use controller::walking::{TickStatus, WalkingController, WalkingParameters};
use experiments::runs::walk::{self, Interface, WalkSettings};
use plant::{FailureKind, Outcome, Sensing};

/// The main job's first step, walked without a delay.
fn first_step() -> (WalkSettings, walk::WalkRun) {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.steps = 1;
    let run = walk::run(&settings).unwrap();
    assert_eq!(
        run.trajectory.impacts.len(),
        1,
        "{:?}",
        run.trajectory.outcome
    );
    (settings, run)
}

fn controller(settings: &WalkSettings, actuation_delay: f64) -> WalkingController {
    let parameters = WalkingParameters {
        actuation_delay,
        ..settings.controller
    };
    WalkingController::new(BipedModel::new(settings.model).unwrap(), parameters).unwrap()
}

#[test]
fn at_touchdown_a_controller_told_its_delay_plans_for_the_state_after_the_impact() {
    let (settings, run) = first_step();
    let samples = &run.trajectory.samples;
    let impact = &run.trajectory.impacts[0];
    let step = StepContext::first(&samples[0].state.q);
    let mid_step = &samples[samples.len() / 2].state;
    let delay = 2.0 / settings.clock.rate;

    let mut delayed = controller(&settings, delay);
    let mut undelayed = controller(&settings, 0.0);
    // Mid-step the foot is far from the ground: both plan for the state they are given.
    let [a, b] = [&mut delayed, &mut undelayed].map(|c| c.update(mid_step, &step));
    assert_eq!(a.torques, b.torques);
    assert_eq!(delayed.counters().after_impact, 0);

    // At the guard, only the controller with a delay plans past the impact.
    let at_guard = delayed.update(&impact.before, &step);
    assert_eq!(delayed.counters().after_impact, 1);
    assert_eq!(at_guard.status, TickStatus::Solved);
    undelayed.update(&impact.before, &step);
    assert_eq!(undelayed.counters().after_impact, 0);

    // What it planned is what a controller without a delay computes just after the impact
    // (the simulator's impact is the model's), given back in the labelling before it.
    let next = StepContext {
        step: 1,
        started_at: impact.t,
        start_configuration: impact.after.q,
    };
    let after = controller(&settings, 0.0).update(&impact.after, &next);
    assert_eq!(after.status, TickStatus::Solved);
    let expected = relabel_torques(&after.torques);
    let scale = expected.amax();
    assert!(
        (at_guard.torques - expected).amax() < 1e-8 * scale,
        "planned {:?}, after the impact {:?}",
        at_guard.torques,
        expected
    );
    println!(
        "|u| {scale:.3} N·m, planned − after the impact {:.2e}",
        (at_guard.torques - expected).amax()
    );
}

#[test]
fn two_ticks_of_delay_slip_at_the_first_impact_unknown_and_walk_known() {
    let mut settings = WalkSettings::main_job();
    // The controller's own prediction, on the plant's state: the oracle interface.
    settings.interface = Interface::Privileged;
    settings.cross_check = false;
    settings.steps = 3;
    settings.perturbation.sensing = Sensing {
        delay_ticks: 2,
        ..Sensing::PERFECT
    };
    let unknown = walk::run(&settings).unwrap().trajectory;
    match &unknown.outcome {
        Outcome::Failed(failure) => {
            assert_eq!(failure.step, 1, "{failure}");
            assert!(
                matches!(failure.kind, FailureKind::Slipping { .. }),
                "{failure}"
            );
        }
        Outcome::Completed => panic!("the unknown delay was expected to fail"),
    }
    settings.controller.actuation_delay = 2.0 / settings.clock.rate;
    let known = walk::run(&settings).unwrap();
    assert_eq!(known.trajectory.outcome, Outcome::Completed);
    assert_eq!(known.trajectory.impacts.len(), 3);
    // Every touchdown a physical one.
    for impact in &known.trajectory.impacts {
        let [x, z, _] = impact.impulse;
        assert!(
            z > 0.0 && x.abs() <= 0.8 * z,
            "impulse {:?}",
            impact.impulse
        );
    }
}

/// Through the robot loop (encoder counts and load cells in), told one tick of delay: the
/// walk's fate rides on the touchdown prediction, the swing sole's height over the ground at
/// its rate of descent, to a fraction of a period (0.1 mm at 0.1 m/s is a period). The model's
/// impact map, and so the plant, leaves each landing foot at the pitch it landed with (within
/// the sole's give), and those pitches add up step by step; a loop that takes its stance
/// foot flat measures the swing sole from a tilted ground, about the pitch times the step's
/// length too high (0.9 mrad after nine steps of the 4096-count walk: 0.1 mm). Fine
/// encoders, so that the kinematics' own error is a few µm: with the stance foot taken
/// flat the walk slides within a few steps, with the landing pitch carried
/// (`touchdown.carry_pitch`) it walks every step (the rate estimator predicting, in both,
/// with the torques in force: `estimator.delayed_prediction`).
#[test]
fn through_the_loop_the_told_delay_walks_once_the_landing_pitch_is_carried() {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.perturbation.sensing = Sensing {
        encoder_counts: Some(65_536),
        delay_ticks: 1,
        ..Sensing::PERFECT
    };
    settings.controller.actuation_delay = 1.0 / settings.clock.rate;
    let Interface::Robot(robot) = &mut settings.interface else {
        panic!("the main job runs through the robot loop");
    };
    assert!(!robot.parameters.touchdown.carry_pitch, "off by default");
    // The estimator predicting with the torques in force (the last tick's), in both walks.
    robot.parameters.estimator.delayed_prediction = true;
    let flat = walk::run(&settings).unwrap();
    match &flat.trajectory.outcome {
        Outcome::Failed(failure) => assert!(failure.step < 10, "{failure}"),
        Outcome::Completed => panic!("the stance foot taken flat was expected to fail"),
    }

    if let Interface::Robot(robot) = &mut settings.interface {
        robot.parameters.touchdown.carry_pitch = true;
    }
    let carried = walk::run(&settings).unwrap();
    assert_eq!(
        carried.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        carried.trajectory.outcome
    );
    assert_eq!(carried.trajectory.impacts.len(), settings.steps);
    println!(
        "flat: {} steps; carried: {} steps",
        flat.summary.steps_completed, carried.summary.steps_completed
    );
}
