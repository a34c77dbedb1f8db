//! The commanded speed (issue 21, docs/speed_gaits.md "Commanded speed"): a walk told a
//! speed schedule switches the walking controller's gait at an impact, one neighbouring
//! shipped gait at a time. A switch between two neighbours that walks (0.10 → 0.12 m/s, from
//! `scripts/speed-switch-pairs`) walks every step with every physical check holding, through
//! the robot loop with every QP cross-checked by Clarabel, and its step speeds are within
//! [`SETTLED`] of the new command from the switch's step on. A switch whose post-impact state
//! is far from the new gait's outputs (0.12 → 0.14 m/s) tips when the desired outputs jump and
//! walks with the default transition. The plan moves one neighbour per `steps_per_change`
//! steps; a bad schedule is a clear error.

use std::path::{Path, PathBuf};

use experiments::config::{Config, Provenance};
use experiments::runs::walk::speed::{
    DEFAULT_TRANSITION, SETTLED, SHIPPED_SPEEDS, ScheduleError, SpeedCommand, SpeedSchedule,
    gait_file_name,
};
use experiments::runs::walk::{self, WalkSettings};
use plant::Outcome;

fn gait_file(speed: f64) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../gaits")
        .join(gait_file_name(speed))
}

/// The walk's settings for a shipped speed gait, as `host-sim walk --gait` makes them.
fn settings(speed: f64) -> WalkSettings {
    let path = gait_file(speed);
    let config = Config::load(&path, &Config::default()).unwrap();
    WalkSettings::from_config(&config, Provenance::compiled_in()).unwrap()
}

/// `schedule` over the shipped gaits `speeds`, on the first one's settings, `steps` steps.
fn commanded(schedule: &str, speeds: &[f64], per: u32, steps: usize) -> WalkSettings {
    let schedule = SpeedSchedule::parse(schedule, &SHIPPED_SPEEDS).unwrap();
    let gaits = speeds
        .iter()
        .map(|&v| (v, settings(v).controller))
        .collect();
    let command = SpeedCommand::new(gaits, schedule, per).unwrap();
    let first = command.schedule.changes[0].speed;
    let mut s = settings(first);
    s.controller = command.first_parameters(&s.controller);
    s.steps = steps;
    s.speed_command = Some(command);
    s
}

/// `run` walked all `steps` with every physical check, no tick held and no status
/// disagreement with Clarabel.
fn walked_every_step(run: &walk::WalkRun, steps: usize) {
    let s = &run.summary;
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        s.failure
    );
    assert_eq!(s.steps_completed, steps);
    assert_eq!(s.clarabel.status_disagreements, 0);
    assert_eq!(s.tick_statuses.held, 0);
}

/// The steps a neighbouring change is claimed to take: the step speeds are within
/// `SETTLED` of the new command from the `CLAIMED`-th step on the new gait.
const CLAIMED: usize = 2;

#[test]
fn a_switch_between_neighbouring_gaits_walks_and_its_speed_converges() {
    let switch_at = 3;
    let steps = 8;
    let settings = commanded(&format!("0.10@0,0.12@{switch_at}"), &[0.10, 0.12], 1, steps);
    assert!(settings.cross_check);
    assert!(matches!(settings.interface, walk::Interface::Robot(_)));
    let run = walk::run(&settings).unwrap();
    walked_every_step(&run, steps);
    let c = run.command_summary().unwrap();
    // One switch, at the step the schedule says.
    assert_eq!(c.switches.len(), 1);
    assert_eq!(c.switches[0].step, switch_at);
    // Before the switch the speed is the old gait's, after it the new one's within CLAIMED.
    for step in &c.steps {
        if step.step < switch_at {
            assert!((step.speed_mps - 0.10).abs() <= SETTLED, "{step:?}");
        } else if step.step + 1 >= switch_at + CLAIMED {
            assert!((step.speed_mps - 0.12).abs() <= SETTLED, "{step:?}");
        }
    }
    let change = &c.changes[0];
    assert_eq!(change.gait_reached_step, Some(switch_at));
    assert!(
        change.steps_taken.is_some_and(|n| n <= CLAIMED),
        "{change:?}"
    );
}

#[test]
fn a_switch_that_tips_when_the_outputs_jump_walks_with_the_transition() {
    let (switch_at, steps) = (3, 8);
    let walk_with = |transition: f64| {
        let mut s = commanded(&format!("0.12@0,0.14@{switch_at}"), &[0.12, 0.14], 1, steps);
        if let Some(command) = s.speed_command.as_mut() {
            command.transition = transition;
        }
        walk::run(&s).unwrap()
    };
    let jumped = walk_with(0.0);
    assert_ne!(jumped.trajectory.outcome, Outcome::Completed);
    assert_eq!(
        jumped.summary.steps_completed, switch_at,
        "it fails in the switch's step"
    );
    let blended = walk_with(DEFAULT_TRANSITION);
    walked_every_step(&blended, steps);
    let c = blended.command_summary().unwrap();
    assert_eq!(c.transition, DEFAULT_TRANSITION);
    // The case the transition is for: the new gait's own outputs are far from the state.
    assert!(c.switches[0].output_error_rad > 0.04, "{:?}", c.switches[0]);
    // With it, the switch's first tick starts on the outputs.
    let first = &c.steps[switch_at];
    assert!(first.output_error_first_tick_rad < 1e-9, "{first:?}");
    for step in c.steps.iter().skip(switch_at + CLAIMED - 1) {
        assert!((step.speed_mps - 0.14).abs() <= SETTLED, "{step:?}");
    }
}

#[test]
fn the_plan_moves_one_neighbour_per_change() {
    let speeds = [0.10, 0.12, 0.14, 0.16];
    let plan = |per| {
        let schedule = SpeedSchedule::parse("0.10@0,0.16@2,0.12@9", &SHIPPED_SPEEDS).unwrap();
        let gaits = speeds
            .iter()
            .map(|&v| (v, settings(v).controller))
            .collect();
        let command = SpeedCommand::new(gaits, schedule, per).unwrap();
        command
            .plan(13)
            .iter()
            .map(|&i| command.speeds[i])
            .collect::<Vec<f64>>()
    };
    assert_eq!(
        plan(1),
        [
            0.10, 0.10, 0.12, 0.14, 0.16, 0.16, 0.16, 0.16, 0.16, 0.14, 0.12, 0.12, 0.12
        ]
    );
    assert_eq!(
        plan(2),
        [
            0.10, 0.10, 0.12, 0.12, 0.14, 0.14, 0.16, 0.16, 0.16, 0.14, 0.14, 0.12, 0.12
        ]
    );
}

#[test]
fn a_bad_schedule_is_a_clear_error() {
    let parse = |t: &str| SpeedSchedule::parse(t, &SHIPPED_SPEEDS).unwrap_err();
    let unknown = parse("0.10@0,0.11@4");
    assert!(matches!(unknown, ScheduleError::UnknownSpeed { speed, .. } if speed == 0.11));
    assert!(unknown.to_string().contains("no gait for 0.11 m/s"));
    let not_increasing = parse("0.10@0,0.12@6,0.14@4");
    assert_eq!(
        not_increasing,
        ScheduleError::NotIncreasing {
            previous: 6,
            step: 4
        }
    );
    assert!(
        not_increasing
            .to_string()
            .contains("must increase strictly")
    );
    assert!(matches!(
        parse("0.10@0,0.12@0"),
        ScheduleError::NotIncreasing { .. }
    ));
    for nan in ["NaN@0", "0.10@0,nan@3", "inf@0"] {
        let e = parse(nan);
        assert!(matches!(e, ScheduleError::Speed { .. }), "{nan}: {e:?}");
        assert!(e.to_string().contains("not a finite number"));
    }
    assert!(matches!(
        parse("0.12@2"),
        ScheduleError::FirstNotAtZero { step: 2 }
    ));
    assert!(matches!(parse("0.12@x"), ScheduleError::Step { .. }));
    assert!(matches!(parse("0.12@-1"), ScheduleError::Step { .. }));
    assert!(matches!(parse("0.12"), ScheduleError::Entry { .. }));
    assert!(matches!(parse(""), ScheduleError::Empty));
    // The gaits: none per change, a gait that differs in more than a switch changes.
    let schedule = SpeedSchedule::parse("0.10@0,0.12@3", &SHIPPED_SPEEDS).unwrap();
    let gaits = || {
        vec![
            (0.10, settings(0.10).controller),
            (0.12, settings(0.12).controller),
        ]
    };
    assert_eq!(
        SpeedCommand::new(gaits(), schedule.clone(), 0).unwrap_err(),
        ScheduleError::StepsPerChange
    );
    let mut other = gaits();
    other[1].1.clf.relaxation_weight[0] *= 2.0;
    assert!(matches!(
        SpeedCommand::new(other, schedule.clone(), 1).unwrap_err(),
        ScheduleError::GaitDiffers { what: "CLFs", .. }
    ));
    let missing = vec![(0.10, settings(0.10).controller)];
    assert!(matches!(
        SpeedCommand::new(missing, schedule, 1).unwrap_err(),
        ScheduleError::UnknownSpeed { .. }
    ));
}
