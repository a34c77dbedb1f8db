//! Motors told to the robot loop as first-order lags (feature `motor-lag`,
//! `RobotLoop::set_motor_time_constant`): the loop's lag arithmetic against the plant's
//! `MotorLag` (the reachable interval is what the plant's motors deliver under the extreme
//! commands, the inverse delivers what was asked), and along a walk on lagging motors the
//! torques the QP chose are the ones the plant's motors delivered.

use controller::robot::lag::MotorLagModel;
use controller::robot::{MOTORS, RobotStatus, to_motors};
use controller::walking::TickStatus;
use experiments::runs::walk::{self, WalkSettings};
use plant::MotorLag;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TAU: f64 = 0.005;
const PERIOD: f64 = 0.001;

/// Along a random sequence of commands at ticks of a period and at an impact's earlier
/// resamples, the loop's model and the plant's lag agree: what a command delivers, the
/// interval's ends (the plant under the extreme commands), and the inverse.
#[test]
fn the_reachable_interval_is_what_the_plants_lag_delivers() {
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    let mut model = MotorLagModel::new(TAU, PERIOD).unwrap();
    let mut plant = MotorLag::new(TAU, PERIOD);
    let bound = 30.0;
    let mut t = 0.0;
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        model.advance(t);
        let command: [f64; MOTORS] = core::array::from_fn(|_| rng.random_range(-bound..bound));
        // The interval's ends: the plant (a copy of it, at this instant) under ±bound.
        let [lower, upper] = model.reachable(&[-bound; MOTORS], &[bound; MOTORS]);
        let plant_lower = {
            let mut p = plant;
            p.follow(t, &[-bound; MOTORS])
        };
        let plant_upper = {
            let mut p = plant;
            p.follow(t, &[bound; MOTORS])
        };
        // The inverse: the command that delivers a torque inside the interval.
        let wanted: [f64; MOTORS] =
            core::array::from_fn(|i| lower[i] + rng.random::<f64>() * (upper[i] - lower[i]));
        let inverse = model.command_for(&wanted);
        let plant_inverse = {
            let mut p = plant;
            p.follow(t, &inverse)
        };
        let delivered = model.delivered(&command);
        let plant_delivered = plant.follow(t, &command);
        model.commanded(&command);
        for i in 0..MOTORS {
            for (ours, theirs) in [
                (delivered[i], plant_delivered[i]),
                (lower[i], plant_lower[i]),
                (upper[i], plant_upper[i]),
                (wanted[i], plant_inverse[i]),
            ] {
                worst = worst.max((ours - theirs).abs());
                assert!(
                    (ours - theirs).abs() < 1e-9,
                    "{k}, motor {i}: {ours} vs {theirs}"
                );
            }
            assert!(
                inverse[i].abs() <= bound * (1.0 + 1e-12),
                "{k}: {inverse:?}"
            );
        }
        // Mostly whole periods, sometimes an impact's resample inside one.
        t += if rng.random::<f64>() < 0.1 {
            rng.random::<f64>() * PERIOD
        } else {
            PERIOD
        };
    }
    // The interval is narrow: at the 30 N·m bound a period moves the delivered torque by
    // at most (1 − m)·30 N·m from m·u.
    let m = model.period_mean();
    assert!((m - TAU / PERIOD * (1.0 - (-PERIOD / TAU).exp())).abs() < 1e-15);
    println!(
        "m = {m:.4}: the interval m·u ± {:.3} N·m; largest difference from the plant {worst:.1e}",
        (1.0 - m) * bound
    );
}

#[test]
fn an_impossible_time_constant_is_refused() {
    let settings = WalkSettings::main_job();
    for tau in [-0.005, f64::NAN, f64::INFINITY] {
        let mut robot_loop = Box::new(controller::robot::RobotLoop::UNSET);
        let walk::Interface::Robot(robot) = settings.interface else {
            panic!("the main job walks through the robot loop");
        };
        robot_loop
            .set_up(&settings.model, &settings.controller, &robot.parameters)
            .unwrap();
        let e = robot_loop.set_motor_time_constant(tau).unwrap_err();
        assert!(
            e.to_string().contains("controller.motor_time_constant"),
            "{tau}: {e}"
        );
        let mut config = settings.config();
        config.controller.motor_time_constant = tau;
        let e = config.validate().unwrap_err();
        assert_eq!(e.name, "controller.motor_time_constant", "{tau}");
    }
}

/// The first step of the main walk on motors lagging with τ = 5 ms, the loop told: on every
/// tick the QP solved and the limits left alone, the torques the plant's motors delivered
/// over the period (the plant's `MotorLag` on the loop's commands) are the QP's.
#[test]
fn told_its_lag_the_loop_has_the_qps_torques_delivered() {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.steps = 1;
    settings.perturbation.motor_time_constant = TAU;
    settings.motor_time_constant = TAU;
    let run = walk::run(&settings).unwrap();
    let mut plant = MotorLag::new(TAU, settings.clock.period());
    let (mut checked, mut worst) = (0, 0.0_f64);
    for tick in &run.ticks {
        let Some(robot) = &tick.robot else { continue };
        let delivered = plant.follow(robot.frame.time, &robot.output.torques);
        let d = &robot.output.diagnostics;
        let (RobotStatus::Walking(TickStatus::Solved), Some(report)) =
            (robot.output.status, d.walking())
        else {
            continue;
        };
        if d.limits.any() {
            continue;
        }
        let asked = to_motors(&report.torques.into(), d.stance);
        for (a, b) in asked.iter().zip(&delivered) {
            worst = worst.max((a - b).abs());
        }
        checked += 1;
    }
    println!("{checked} ticks checked, largest |delivered − QP| {worst:.2e} N·m");
    assert!(checked > 500, "{checked}");
    assert!(worst < 1e-9, "{worst}");
}
