//! The day (issue 21, docs/standing.md "The day"): stand, start, walk a speed schedule, stop
//! and stand, in one run of the plant. A short day — the start into 0.10 m/s, one step there,
//! the command 0.12 m/s from the second step, the third step's landing the stop — runs every
//! mode in order, each phase a stretch of the run with its own checks: the lift-off after the
//! initiation began, the switch on the second step, the stopping landing's old stance foot
//! pressing with its load over the impact, the hip at rest and standing for the asked time,
//! every tick solved, every centre of pressure on its sole and every friction ratio inside
//! the plant's μ, qp-lite and Clarabel agreeing on every status. Bad settings are refused by
//! name.

use std::path::{Path, PathBuf};

use controller::biped::BipedModel;
use experiments::config::{Config, Provenance};
use experiments::runs::day::{self, DayRun, DaySettings, LOOP_REST_SPEED, Mode};
use experiments::runs::stop::REST_SPEED;
use experiments::runs::walk::speed::{SHIPPED_SPEEDS, SpeedCommand, SpeedSchedule, gait_file_name};
use experiments::runs::walk::{RobotInterface, WalkSettings};
use plant::Outcome;

fn gait_file(speed: f64) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../gaits")
        .join(gait_file_name(speed))
}

/// The walk's settings for a shipped speed gait, as `host-sim day` loads them.
fn gait(speed: f64) -> WalkSettings {
    let config = Config::load(&gait_file(speed), &Config::default()).unwrap();
    WalkSettings::from_config(&config, Provenance::compiled_in()).unwrap()
}

/// A day of `steps` steps on `schedule` over the gaits 0.10 and 0.12 m/s, standing 0.5 s
/// before and after.
fn short_day(schedule: &str, steps: usize) -> (BipedModel, DaySettings) {
    let schedule = SpeedSchedule::parse(schedule, &SHIPPED_SPEEDS).unwrap();
    let gaits = [0.10, 0.12]
        .iter()
        .map(|&v| (v, gait(v).controller))
        .collect();
    let command = SpeedCommand::new(gaits, schedule, 1).unwrap();
    let first = gait(0.10);
    let model = BipedModel::new(first.model).unwrap();
    let walking = command.first_parameters(&first.controller);
    let mut settings = DaySettings::new(&model, command, walking, steps).unwrap();
    settings.stand_time = 0.5;
    settings.final_stand_time = 0.5;
    (model, settings)
}

#[test]
fn a_short_day_runs_every_mode_in_order_and_every_check_holds() {
    let (model, settings) = short_day("0.10@0,0.12@1", 3);
    let run = day::run(&model, &settings).unwrap();
    assert_eq!(run.summary.interface, None);
    every_mode_in_order_and_every_check_holds(&run, &settings, REST_SPEED);
}

/// The same day through the robot loop alone (`day::run_robot_loop`: 4096-count encoders,
/// load cells, told only "stand", "walk", "stand"): the same phases in the same order, every
/// check and tick as on the plant's state, at rest by the loop's rest speed. It stands the
/// day's own 2 s before the start (`host-sim day`'s): after 0.5 s its stopping landing tips
/// the old stance foot 0.5 mm past its toe (docs/standing.md, "The day through the robot
/// loop").
#[test]
fn the_short_day_through_the_robot_loop_alone_runs_the_same_modes_and_holds() {
    let (model, mut settings) = short_day("0.10@0,0.12@1", 3);
    settings.stand_time = 2.0;
    let robot = RobotInterface::default_at(&plant::ControlClock::DEFAULT);
    let run = day::run_robot_loop(&model, &settings, &robot).unwrap();
    assert_eq!(run.summary.interface.as_deref(), Some("robot loop"));
    every_mode_in_order_and_every_check_holds(&run, &settings, LOOP_REST_SPEED);
}

fn every_mode_in_order_and_every_check_holds(
    run: &DayRun,
    settings: &DaySettings,
    rest_speed: f64,
) {
    let s = &run.summary;
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        s.failure
    );
    assert_eq!(s.steps, [3, 3]);
    let modes: Vec<Mode> = s.phases.iter().map(|p| p.mode).collect();
    assert_eq!(
        modes,
        [
            Mode::Standing,
            Mode::Starting,
            Mode::Walking,
            Mode::Walking,
            Mode::Stopping,
            Mode::Standing
        ],
        "{:#?}",
        s.phases
    );
    // The phases tile the run.
    for pair in s.phases.windows(2) {
        assert_eq!(pair[0].to_s, pair[1].from_s, "{:#?}", s.phases);
    }
    assert_eq!(s.phases[0].from_s, 0.0);
    assert_eq!(s.phases.last().unwrap().to_s, run.trajectory.end_time);
    // The walk begins at the initiation's end, the walking controller's first torques
    // lifting the rear foot (the handover).
    let lift_off = s.walk_start_s.unwrap();
    let initiation = settings.stand_time + settings.ready_time;
    let end = initiation + settings.initiation_time;
    assert!(
        lift_off > end - 1e-3 && lift_off <= end + 2e-3,
        "{lift_off}"
    );
    // The first step on 0.10 m/s, the next two on 0.12 (switched at the first landing).
    let gaits: Vec<f64> = s.step_speeds.iter().map(|x| x.gait_mps).collect();
    assert_eq!(gaits, [0.10, 0.12, 0.12]);
    assert_eq!(s.phases[3].gait_reached_step, Some(1));
    // The stop: the old stance foot pressed through the landing with its load, then rest
    // and the asked standing time.
    let landing = s.stop_landing.unwrap();
    assert!(
        landing.trailing_with_load_ns.unwrap()[1] > 0.0,
        "{landing:?}"
    );
    let rest = s.at_rest_s.unwrap();
    assert!(rest > s.stop_landing_s.unwrap());
    assert!((run.trajectory.end_time - rest - settings.final_stand_time).abs() < 1e-9);
    assert!(s.hip_speed_after_rest_mps.unwrap() < rest_speed);
    // Every check's worst margin on the right side of its limit, every tick solved.
    let w = &s.worst;
    assert!(w.stance_cop_margin_m > 0.0, "{w:?}");
    assert!(w.other_cop_margin_m.unwrap() > 0.0, "{w:?}");
    assert!(w.stance_friction_ratio < s.ground_friction, "{w:?}");
    assert!(w.other_friction_ratio.unwrap() < s.ground_friction, "{w:?}");
    assert!(w.stance_min_normal_force_n > 0.0, "{w:?}");
    assert_eq!(w.landings, 2);
    assert!(w.landing_min_normal_impulse_ns.unwrap() > 0.0, "{w:?}");
    assert!(
        w.landing_friction_ratio.unwrap() < s.ground_friction,
        "{w:?}"
    );
    assert_eq!(w.ticks[1] + w.ticks[2], 0, "{w:?}");
    let ticks: usize = s
        .phases
        .iter()
        .map(|p| p.checks.ticks.iter().sum::<usize>())
        .sum();
    assert_eq!(ticks, run.ticks.len());
    assert_eq!(s.walking_clarabel.unwrap().status_disagreements, 0);
    assert_eq!(s.start_clarabel.unwrap().status_disagreements, 0);
    let stop = s.stop_clarabel.unwrap();
    assert_eq!(stop.status_disagreements, 0, "{stop:?}");
}

#[test]
fn bad_day_settings_are_refused_by_name() {
    let (model, mut settings) = short_day("0.10@0", 1);
    settings.steps = 0;
    let e = day::run(&model, &settings).err().unwrap().to_string();
    assert!(e.contains("steps"), "{e}");
    let (model, mut settings) = short_day("0.10@0", 1);
    settings.final_stand_time = 0.0;
    let e = day::run(&model, &settings).err().unwrap().to_string();
    assert!(e.contains("final_stand_time"), "{e}");
    let (model, mut settings) = short_day("0.10@0", 1);
    settings.initiation_time = f64::NAN;
    let e = day::run(&model, &settings).err().unwrap().to_string();
    assert!(e.contains("initiation_time"), "{e}");
}
