//! The robot loop's safety supervisor, transition by transition: scripted frames of a robot
//! standing on its left foot, in postures and with frames (or none) each test chooses, so
//! every fall check, the sustained hold, the watchdog, the damping ramp, the limits and the
//! reset are driven exactly where they trip.

mod common;

use common::{model, walking};
use controller::biped::index;
use controller::robot::{
    FootContact, FrameError, FrameField, FrameProblem, Imu, Leg, Motor, RobotLoop, RobotOutput,
    RobotParameters, RobotStatus, SafetyCause, SensorFrame, SupervisorState, TorqueLimits,
    to_motors,
};
use controller::walking::initial::initial_condition;
use controller::walking::{Fault, Gait, TickStatus};

/// Frames of a robot standing on its left foot in postures the test chooses (the joints in
/// the left-stance labelling), for the supervisor's transitions.
struct Script {
    robot_loop: RobotLoop,
    robot: RobotParameters,
    sequence: u32,
    /// The refit gait's first posture.
    q0: [f64; 6],
}

impl Script {
    fn new(robot: RobotParameters) -> Self {
        let model = model();
        let ic = initial_condition(&model, &Gait::REFIT).unwrap();
        Self {
            robot_loop: RobotLoop::new(model.parameters(), &walking(), &robot).unwrap(),
            robot,
            sequence: 0,
            q0: core::array::from_fn(|j| ic.q[index::JOINT_START + j]),
        }
    }

    /// The torso's pitch in `joints` with the stance foot flat.
    fn pitch(joints: &[f64; 6]) -> f64 {
        joints[0] + joints[1] + joints[2]
    }

    fn frame(&mut self, joints: &[f64; 6], pitch: Option<f64>) -> SensorFrame {
        self.sequence += 1;
        let angles = to_motors(joints, Leg::Left);
        SensorFrame {
            sequence: self.sequence,
            time: f64::from(self.sequence) * 1e-3,
            encoder_counts: core::array::from_fn(|i| {
                self.robot.sensors.counts(Motor::ALL[i], angles[i])
            }),
            joint_rates: None,
            contact: [
                FootContact {
                    heel: 140.0,
                    toe: 140.0,
                },
                FootContact::default(),
            ],
            imu: pitch.map(|pitch| Imu {
                pitch,
                pitch_rate: 0.0,
            }),
        }
    }

    fn tick(&mut self, joints: &[f64; 6], pitch: Option<f64>) -> RobotOutput {
        let frame = self.frame(joints, pitch);
        self.robot_loop.tick(Some(&frame))
    }

    /// A few ticks standing in the first posture: walking.
    fn stand(&mut self, pitch: bool) -> RobotOutput {
        let q0 = self.q0;
        let imu = pitch.then(|| Self::pitch(&q0));
        let mut out = self.tick(&q0, imu);
        for _ in 0..4 {
            out = self.tick(&q0, imu);
            assert!(
                matches!(out.status, RobotStatus::Walking(_)),
                "{:?}",
                out.status
            );
        }
        out
    }
}

/// Walking → SafeDamping on the IMU's pitch; the damping −K_d q̇ ramps linearly to zero
/// over `ramp_time` (1000 ticks); then MotorsOff, which stays until `reset`, after which
/// the next valid frame walks again from step 0.
#[test]
fn a_fall_by_pitch_damps_over_the_ramp_then_turns_the_motors_off_until_reset() {
    let mut s = Script::new(RobotParameters::default());
    let q0 = s.q0;
    let upright = Script::pitch(&q0);
    s.stand(true);
    let trip = s.tick(&q0, Some(0.8));
    let cause = SafetyCause::TorsoPitch { pitch: 0.8 };
    assert_eq!(trip.status, RobotStatus::SafeDamping(cause));
    assert_eq!(
        trip.diagnostics.supervisor,
        SupervisorState::SafeDamping { cause }
    );
    // The joints keep moving at 1 rad/s: the damping opposes the estimated rates.
    let ramp = 1000;
    let mut largest: f64 = 0.0;
    for i in 1..ramp {
        let moving = q0.map(|q| q + 1e-3 * f64::from(i));
        let out = s.tick(&moving, Some(upright));
        assert_eq!(out.status, RobotStatus::SafeDamping(cause), "tick {i}");
        let scale = 1.0 - f64::from(i) / f64::from(ramp);
        for (u, rate) in out.torques.iter().zip(out.diagnostics.rates) {
            assert!(
                (u - -2.0 * rate * scale).abs() < 1e-9,
                "tick {i}: {u} vs {rate}"
            );
            largest = largest.max(u.abs());
        }
    }
    assert!(largest > 1.5, "the damping did something: {largest}");
    let off = s.tick(&q0, Some(upright));
    assert_eq!(off.status, RobotStatus::MotorsOff(cause));
    assert_eq!(off.torques, [0.0; 6]);
    for _ in 0..5 {
        let out = s.tick(&q0, Some(upright));
        assert_eq!(out.status, RobotStatus::MotorsOff(cause));
        assert_eq!(out.torques, [0.0; 6]);
    }
    s.robot_loop.reset();
    assert_eq!(s.robot_loop.supervisor_state(), SupervisorState::Starting);
    // After a reset the sensors may count from the start again.
    s.sequence = 0;
    let again = s.tick(&q0, Some(upright));
    assert!(
        matches!(again.status, RobotStatus::Walking(_)),
        "{:?}",
        again.status
    );
    assert_eq!(again.diagnostics.step, 0);
    assert_eq!(again.diagnostics.supervisor, SupervisorState::Walking);
    assert!(again.diagnostics.tau.abs() < 1e-12);
}

/// Each fall check on its own: the pitch from the joints (no IMU), the hip's height (a
/// crouch the IMU agrees with), the stance foot's roll (the IMU disagreeing with the
/// joints).
#[test]
fn each_fall_check_stops_the_walk_with_its_cause() {
    let mut s = Script::new(RobotParameters::default());
    s.stand(false);
    let mut leaning = s.q0;
    leaning[2] += 0.6;
    let out = s.tick(&leaning, None);
    match out.status {
        RobotStatus::SafeDamping(SafetyCause::TorsoPitch { pitch }) => {
            assert!((pitch - Script::pitch(&leaning)).abs() < 2e-3, "{pitch}");
        }
        other => panic!("{other:?}"),
    }

    let mut s = Script::new(RobotParameters::default());
    s.stand(true);
    let crouch = [0.27, 1.5, 0.07 - 1.77, s.q0[3], s.q0[4], s.q0[5]];
    let out = s.tick(&crouch, Some(0.07));
    match out.status {
        RobotStatus::SafeDamping(SafetyCause::HipHeight { height }) => {
            // 0.0508 + 0.4064 (cos 0.27 + cos 1.77) m.
            assert!((height - 0.362).abs() < 2e-3, "{height}");
        }
        other => panic!("{other:?}"),
    }

    let mut s = Script::new(RobotParameters::default());
    s.stand(true);
    let q0 = s.q0;
    let out = s.tick(&q0, Some(Script::pitch(&q0) + 0.3));
    match out.status {
        RobotStatus::SafeDamping(SafetyCause::FootRoll { roll }) => {
            assert!((roll - 0.3).abs() < 2e-3, "{roll}");
        }
        other => panic!("{other:?}"),
    }
}

/// A state the controller holds on (the swing knee folded past its range) for 49 ticks
/// holds the last torques; the 50th stops the walk.
#[test]
fn fifty_ticks_of_held_torques_stop_the_walk() {
    let mut s = Script::new(RobotParameters::default());
    let good = s.stand(false);
    assert_eq!(good.status, RobotStatus::Walking(TickStatus::Solved));
    let mut folded = s.q0;
    folded[4] = 2.6;
    for n in 1..50 {
        let out = s.tick(&folded, None);
        assert!(
            matches!(
                out.status,
                RobotStatus::Walking(TickStatus::Held(Fault::OutsideDomain(_)))
            ),
            "{:?}",
            out.status
        );
        assert_eq!(out.torques, good.torques);
        assert_eq!(out.diagnostics.hold_run, n);
    }
    let out = s.tick(&folded, None);
    assert_eq!(
        out.status,
        RobotStatus::SafeDamping(SafetyCause::SustainedHold { ticks: 50 })
    );
}

/// No valid frame for 20 ticks (missing or rejected alike) turns the motors off; before
/// the first frame there is nothing to watch.
#[test]
fn the_watchdog_turns_the_motors_off_after_twenty_ticks_without_a_valid_frame() {
    let mut s = Script::new(RobotParameters::default());
    for _ in 0..100 {
        let out = s.robot_loop.tick(None);
        assert_eq!(out.status, RobotStatus::Waiting);
        assert_eq!(out.torques, [0.0; 6]);
    }
    let last = s.stand(false);
    for n in 1..20 {
        let out = s.robot_loop.tick(None);
        assert_eq!(out.status, RobotStatus::Held(FrameProblem::Missing));
        assert_eq!(out.torques, last.torques);
        assert_eq!(out.diagnostics.ticks_without_frame, n);
    }
    let off = s.robot_loop.tick(None);
    let cause = SafetyCause::Watchdog { ticks: 20 };
    assert_eq!(off.status, RobotStatus::MotorsOff(cause));
    assert_eq!(off.torques, [0.0; 6]);
    let q0 = s.q0;
    assert_eq!(s.tick(&q0, None).status, RobotStatus::MotorsOff(cause));
    s.robot_loop.reset();
    assert!(matches!(s.tick(&q0, None).status, RobotStatus::Walking(_)));

    let mut s = Script::new(RobotParameters::default());
    s.stand(false);
    for n in 1..=20 {
        let out = if n % 2 == 0 {
            s.robot_loop.tick(None)
        } else {
            let mut frame = s.frame(&q0, None);
            frame.contact[0].toe = f64::NAN;
            s.robot_loop.tick(Some(&frame))
        };
        let expected = if n < 20 {
            RobotStatus::Held(if n % 2 == 0 {
                FrameProblem::Missing
            } else {
                FrameProblem::Rejected(FrameError::NonFinite {
                    field: FrameField::ToeLoad(Leg::Left),
                })
            })
        } else {
            RobotStatus::MotorsOff(cause)
        };
        assert_eq!(out.status, expected, "tick {n}");
    }
}

/// Saturation and the rate limit on every torque that leaves the loop, each reported per
/// motor: at most 5 N·m, moving at most 1 N·m a tick, from zero.
#[test]
fn torques_are_saturated_and_rate_limited_and_the_limits_say_so() {
    let robot = RobotParameters {
        limits: TorqueLimits {
            max_torque: [5.0; 6],
            max_rate: [1000.0; 6],
        },
        ..RobotParameters::default()
    };
    let mut s = Script::new(robot);
    let q0 = s.q0;
    let mut last = [0.0; 6];
    let (mut saturated, mut slowed) = (0, 0);
    for k in 0..30 {
        let out = s.tick(&q0, None);
        let report = out.diagnostics.walking().copied().unwrap();
        let wanted = match report.status {
            TickStatus::Held(_) => last,
            _ => to_motors(&report.torques.into(), Leg::Left),
        };
        let limits = out.diagnostics.limits;
        for m in 0..6 {
            let (u, w, bit) = (out.torques[m], wanted[m], 1 << m);
            assert!(
                u.abs() <= 5.0 && (u - last[m]).abs() <= 1.0 + 1e-9,
                "tick {k}"
            );
            let clamped = w.clamp(-5.0, 5.0);
            assert_eq!(
                limits.saturated & bit != 0,
                clamped != w,
                "tick {k} motor {m}"
            );
            let step = (clamped - last[m]).abs() > 1.0 + 1e-12;
            assert_eq!(limits.rate_limited & bit != 0, step, "tick {k} motor {m}");
            saturated += usize::from(clamped != w);
            slowed += usize::from(step);
        }
        last = out.torques;
    }
    println!("{saturated} motor-ticks saturated, {slowed} slowed");
    assert!(saturated > 30 && slowed > 10, "{saturated} {slowed}");
}

/// The firmware's way to build the loop (all-zero storage set up where it lies) gives the
/// loop `new` returns, tick for tick; storage never set up, or whose set-up failed, gives
/// zero torques and says so.
#[test]
fn a_loop_set_up_in_place_is_the_loop_new_builds() {
    let mut s = Script::new(RobotParameters::default());
    let model = model();
    let mut in_place = RobotLoop::UNSET;
    let q0 = s.q0;
    let frame = s.frame(&q0, None);
    let unset = in_place.tick(Some(&frame));
    assert_eq!(unset.status, RobotStatus::NotSetUp);
    assert_eq!(unset.torques, [0.0; 6]);
    let robot = RobotParameters::default();
    in_place
        .set_up(model.parameters(), &walking(), &robot)
        .unwrap();
    let mut built = RobotLoop::new(model.parameters(), &walking(), &robot).unwrap();
    for k in 0..300 {
        let joints = q0.map(|q| q + 2e-4 * f64::from(k));
        let frame = s.frame(&joints, Some(Script::pitch(&joints)));
        let (a, b) = (in_place.tick(Some(&frame)), built.tick(Some(&frame)));
        // Debug prints every f64 in its shortest round-trip form: equal text, equal bits.
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "tick {k}");
    }
    let mut bad = robot;
    bad.rate = 0.0;
    let error = in_place
        .set_up(model.parameters(), &walking(), &bad)
        .unwrap_err();
    assert!(error.to_string().contains("`rate`"), "{error}");
    assert_eq!(in_place.tick(Some(&frame)).status, RobotStatus::NotSetUp);
    for (change, name) in [
        (
            (|r: &mut RobotParameters| r.supervisor.hold_time = -1.0) as fn(&mut RobotParameters),
            "supervisor.hold_time",
        ),
        (|r| r.touchdown.phase_gate = 0.0, "touchdown.phase_gate"),
        (
            |r| r.estimator.acceleration_noise = 0.0,
            "estimator.acceleration_noise",
        ),
        (|r| r.limits.max_torque[2] = 0.0, "limits.max_torque"),
        (
            |r| r.sensors.counts_per_revolution[0] = 0,
            "sensors.counts_per_revolution",
        ),
    ] {
        let mut bad = robot;
        change(&mut bad);
        let error = RobotLoop::new(model.parameters(), &walking(), &bad).unwrap_err();
        assert!(error.to_string().contains(name), "{error}");
    }
}
