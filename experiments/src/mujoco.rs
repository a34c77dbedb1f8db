//! The Rust side of the MuJoCo plant (`mujoco/`, Python): what the harness asks of the
//! project's own code, so that nothing it needs is written twice.
//!
//! - [`Queries`] answers one JSON request per line: the model's D(q) and H(q, q̇) at a state
//!   (the oracle of the model test), the encoder counts the configuration's encoders read at
//!   given joint angles (the harness's quantisation is tested against this one), and what a
//!   walk needs: the state `walk` starts from (which the harness maps into MuJoCo's
//!   coordinates), the control rate, the steps and the sensors' configuration.
//! - [`serve`] runs the firmware's frame server (`control_tick::Server`) with the host's build
//!   of the robot loop over a byte stream: the same COBS frames as the firmware's UART, so the
//!   harness that drives the host's loop over stdin and stdout could drive the firmware in QEMU
//!   over its serial port with no change.
//!
//! - [`serve_standing`] runs the stop's standing half (`host-sim stop`'s takeover, posture
//!   trajectory and standing CLF-QP, [`crate::runs::stop::Standing`]) on states the harness
//!   sends, one JSON line each: `mujoco/stop.py` hands MuJoCo's robot to it at the stopping
//!   landing.
//! - [`serve_start`] runs the start's double-support half (`host-sim start`'s standing, ready
//!   posture and initiation, [`crate::runs::start::Initiation`]) the same way, first telling
//!   the state to start from and then, on each state, whether it handed over: `mujoco/day.py`
//!   stands and starts MuJoCo's robot on it before the robot loop takes over.
//!
//! - [`figures`] draws the MuJoCo walk's figures from the files the harness writes (walk.csv,
//!   summary.json) with the project's plotting code.
//!
//! Does not own MuJoCo's model (the [`crate::mjcf`] writer), the map between MuJoCo's
//! coordinates and the controller's, or the MuJoCo walk's measurements (the harness's).

pub mod figures;

use std::io::{self, BufRead, Read, Write};

use control_tick::protocol::TickOutput;
use control_tick::{NoProbe, Probe, SensorFrame, Server, TickController};
use controller::biped::{BipedModel, BipedState, Coordinates, DOF, Kinematics};
use controller::robot::{
    CommandError, ContactSensing, Leg, MOTORS, Motor, RateSource, RobotCommand, RobotLoop,
    SensorConfig,
};

use crate::runs::walk::speed::{SpeedCommand, Switcher};
use serde_json::{Value, json};

/// What the queries answer from: the configuration's model, its encoders and the walk's
/// start.
pub struct Queries {
    /// The model.
    pub model: BipedModel,
    /// The encoders and contact sensing the plant reads (the configuration's `[sensors]`).
    pub sensors: SensorConfig,
    /// The walk's initial state, stance foot flat at the origin.
    pub initial: (Coordinates, Coordinates),
    /// The leg it stands on.
    pub initial_stance: Leg,
    /// Control ticks per second.
    pub control_rate: f64,
    /// Steps the configuration asks for.
    pub steps: usize,
    /// The gait's nominal step time, s.
    pub step_time: f64,
}

impl Queries {
    /// The answer to one request line: `{"dynamics": {"q": [9], "qd": [9]}}` →
    /// `{"mass_matrix": [[9] × 9], "bias_forces": [9]}`; `{"counts": [6]}` (joint angles,
    /// rad, per motor) → `{"counts": [6]}`; `{"walk": {}}` → what the harness needs to walk as
    /// `walk` does: `{"q": [9], "qd": [9], "stance": "left", "control_rate": Hz, "steps": n,
    /// "step_time": s, "counts_per_revolution": [6], "zero_offset": [6], "direction": [±1; 6],
    /// "contact": {"load_cells": {"threshold": N, "hysteresis": N}} or "switches", "rates":
    /// "estimated" or "measured"}`. A request that is not one of these, or holds a number that is
    /// not finite, is answered `{"error": "..."}` saying what is wrong.
    #[must_use]
    pub fn answer(&self, line: &str) -> Value {
        match self.try_answer(line) {
            Ok(v) => v,
            Err(e) => json!({ "error": e }),
        }
    }

    fn try_answer(&self, line: &str) -> Result<Value, String> {
        let request: Value =
            serde_json::from_str(line).map_err(|e| format!("not a JSON request: {e}"))?;
        let object = request
            .as_object()
            .filter(|o| o.len() == 1)
            .ok_or("a request is an object with one key: dynamics, counts or walk")?;
        let (key, body) = object.iter().next().ok_or("empty request")?;
        match key.as_str() {
            "dynamics" => {
                let q = finite_array::<DOF>(body.get("q"), "dynamics.q")?;
                let qd = finite_array::<DOF>(body.get("qd"), "dynamics.qd")?;
                let k = Kinematics::new(&Coordinates::from(q), &Coordinates::from(qd));
                let d = self.model.mass_matrix(&k);
                let h = self.model.bias_forces(&k);
                let rows: Vec<Vec<f64>> = (0..DOF)
                    .map(|r| (0..DOF).map(|c| d[(r, c)]).collect())
                    .collect();
                Ok(json!({ "mass_matrix": rows, "bias_forces": h.as_slice() }))
            }
            "counts" => {
                let angles = finite_array::<MOTORS>(Some(body), "counts")?;
                let counts: Vec<i32> = Motor::ALL
                    .iter()
                    .zip(angles)
                    .map(|(&m, a)| self.sensors.counts(m, a))
                    .collect();
                Ok(json!({ "counts": counts }))
            }
            "walk" => {
                let (q, qd) = &self.initial;
                let s = &self.sensors;
                let contact = match s.contact {
                    ContactSensing::LoadCells {
                        threshold,
                        hysteresis,
                    } => json!({"load_cells": {"threshold": threshold, "hysteresis": hysteresis}}),
                    ContactSensing::Switches => json!("switches"),
                };
                Ok(json!({
                    "q": q.as_slice(),
                    "qd": qd.as_slice(),
                    "stance": self.initial_stance.name(),
                    "control_rate": self.control_rate,
                    "steps": self.steps,
                    "step_time": self.step_time,
                    "counts_per_revolution": s.counts_per_revolution,
                    "zero_offset": s.zero_offset,
                    "direction": s.direction.map(|d| d.sign()),
                    "contact": contact,
                    "rates": match s.rates {
                        RateSource::Estimated => "estimated",
                        RateSource::Measured => "measured",
                    },
                }))
            }
            other => Err(format!(
                "unknown request {other:?}: dynamics, counts or walk"
            )),
        }
    }

    /// Answers every line of `input` on `output`, one line each, flushed, until `input`
    /// ends. Returns the number of requests answered with an error.
    pub fn run(&self, input: impl BufRead, mut output: impl Write) -> io::Result<usize> {
        let mut errors = 0;
        for line in input.lines() {
            let line = line?;
            if line.trim().is_empty() {
                continue;
            }
            let answer = self.answer(&line);
            errors += usize::from(answer.get("error").is_some());
            writeln!(output, "{answer}")?;
            output.flush()?;
        }
        Ok(errors)
    }
}

/// `n` finite numbers from `value`, or what is wrong with it, named `what`.
fn finite_array<const N: usize>(value: Option<&Value>, what: &str) -> Result<[f64; N], String> {
    let items = value
        .and_then(Value::as_array)
        .filter(|a| a.len() == N)
        .ok_or_else(|| format!("{what}: expected an array of {N} numbers"))?;
    let mut out = [0.0; N];
    for (i, (o, v)) in out.iter_mut().zip(items).enumerate() {
        *o = v
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{what}[{i}]: {v} is not a finite number"))?;
    }
    Ok(out)
}

/// The stop's standing half on the states of `input`, one JSON request per line,
/// `{"t": s, "q": [9], "qd": [9]}` (the controller's coordinates, the landing foot the stance
/// foot, as after the plant's stopping landing), each answered on `output` with one line,
/// `{"torques": [6], "status": name, "stance_wrench": [3] or null, "held_wrench": [3] or
/// null, "posture_error": [3]}`, flushed; a request that is not one is answered
/// `{"error": "..."}`. The first state is the takeover (the trajectory starts from it).
/// Returns the number of requests answered with an error.
pub fn serve_standing(
    input: impl BufRead,
    output: impl Write,
    model: &BipedModel,
    standing: &mut crate::runs::stop::Standing,
) -> io::Result<usize> {
    serve_states(input, output, |t, x| {
        let torques = standing.tick(model, t, x);
        let last = standing.last().map(|(_, report, _)| *report);
        json!({
            "torques": torques.as_slice(),
            "status": last.map_or("not_run", |r| r.status.name()),
            "stance_wrench": last.and_then(|r| r.stance_wrench),
            "held_wrench": last.and_then(|r| r.held_wrench),
            "posture_error": last.map(|r| r.posture_error),
        })
    })
}

/// Each state request of `input` (`{"t": s, "q": [9], "qd": [9]}`, one a line) answered on
/// `output` with `answer`'s line, flushed; a request that is not one answered
/// `{"error": "..."}`. Returns the number of those.
fn serve_states(
    input: impl BufRead,
    mut output: impl Write,
    mut answer: impl FnMut(f64, &BipedState) -> Value,
) -> io::Result<usize> {
    let mut errors = 0;
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let reply = match standing_request(&line) {
            Ok((t, x)) => answer(t, &x),
            Err(e) => {
                errors += 1;
                json!({ "error": e })
            }
        };
        // NaN (a tick that did not reach the posture) is not JSON: written as null.
        writeln!(output, "{reply}")?;
        output.flush()?;
    }
    Ok(errors)
}

/// `(t, state)` of one standing request line.
fn standing_request(line: &str) -> Result<(f64, BipedState), String> {
    let request: Value =
        serde_json::from_str(line).map_err(|e| format!("not a JSON request: {e}"))?;
    let t = request
        .get("t")
        .and_then(Value::as_f64)
        .filter(|t| t.is_finite())
        .ok_or("t: expected a finite number")?;
    let q = finite_array::<DOF>(request.get("q"), "q")?;
    let qd = finite_array::<DOF>(request.get("qd"), "qd")?;
    Ok((
        t,
        BipedState {
            q: Coordinates::from(q),
            qd: Coordinates::from(qd),
        },
    ))
}

/// The start's double-support half ([`crate::runs::start::Initiation`]: standing, the ready
/// posture, the initiation with the rear foot unloading) on the states of `input`, as
/// [`serve_standing`] serves the stop's: first, before reading, one line
/// `{"initial": {"q": [9], "qd": [9]}}`, the state to start from (at rest in the balanced
/// posture, both feet flat, the front foot the stance foot); then each request
/// `{"t": s, "q": [9], "qd": [9]}` (t from the start, the front foot the stance foot) is
/// answered `{"torques": [6], "status": name, "handover": bool, "stance_wrench",
/// "held_wrench"}`: `handover` true on the tick after which the walking controller takes over
/// (the robot loop, from the next control period). Returns the number of requests answered
/// with an error.
pub fn serve_start(
    input: impl BufRead,
    mut output: impl Write,
    initiation: &mut crate::runs::start::Initiation,
) -> io::Result<usize> {
    let x0 = initiation.initial_state();
    writeln!(
        output,
        "{}",
        json!({ "initial": { "q": x0.q.as_slice(), "qd": x0.qd.as_slice() } })
    )?;
    output.flush()?;
    serve_states(input, output, |t, x| {
        let torques = initiation.tick(t, x);
        let last = initiation.last_report();
        json!({
            "torques": torques.as_slice(),
            "status": last.map_or("not_run", |r| r.status.name()),
            "handover": initiation.handed_over(),
            "stance_wrench": last.and_then(|r| r.stance_wrench),
            "held_wrench": last.and_then(|r| r.held_wrench),
        })
    })
}

/// What a [`serve`] session did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Served {
    /// Replies written.
    pub replies: u64,
    /// Frames the server rejected.
    pub rejected: u32,
}

/// The firmware's frame server on `robot` (set up) over a byte stream: each byte of `input`
/// to [`Server::on_byte`], each reply frame written to `output` and flushed at once (the
/// peer waits for it), until `input` ends. With `speed`, the walking controller's gait
/// follows that command's plan over that many steps, switched one step ahead as
/// `host-sim walk --speed-schedule` does (the loop's step count from the walk's start).
pub fn serve(
    mut input: impl Read,
    mut output: impl Write,
    robot: &mut RobotLoop,
    speed: Option<(&SpeedCommand, usize)>,
) -> io::Result<Served> {
    let mut server = Server::new();
    let mut served = Served::default();
    let mut scheduled = Scheduled {
        switcher: speed.map(|(command, steps)| Switcher::new(command, steps)),
        robot,
    };
    let mut buffer = [0u8; 4096];
    loop {
        let n = match input.read(&mut buffer) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        let mut wrote = false;
        for &byte in buffer.get(..n).unwrap_or(&[]) {
            if let Some(frame) = server.on_byte(byte, &mut scheduled, &mut NoProbe) {
                output.write_all(&frame)?;
                served.replies += 1;
                wrote = true;
            }
        }
        if wrote {
            output.flush()?;
        }
    }
    served.rejected = server.rejected();
    Ok(served)
}

/// The loop with its gait switched after each tick as a speed command's plan says.
struct Scheduled<'a> {
    robot: &'a mut RobotLoop,
    switcher: Option<Switcher>,
}

impl TickController for Scheduled<'_> {
    fn tick<P: Probe>(&mut self, frame: Option<&SensorFrame>, probe: &mut P) -> TickOutput {
        let out = TickController::tick(&mut *self.robot, frame, probe);
        if let Some(switcher) = &mut self.switcher {
            switcher.after_tick(out.robot.step, self.robot.controller_mut());
        }
        out
    }

    fn reset(&mut self) {
        TickController::reset(&mut *self.robot);
    }

    fn command(&mut self, command: RobotCommand) -> Result<(), CommandError> {
        TickController::command(&mut *self.robot, command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use control_tick::protocol::{Answer, Decoder, Event, LoopStatus, Reply, encode};
    use control_tick::{Configuration, SensorFrame, TickController};
    use controller::biped::BipedParameters;
    use controller::walking::WalkingParameters;
    use controller::walking::initial::initial_condition;

    fn queries() -> Queries {
        let model = BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap();
        let ic = initial_condition(&model, &WalkingParameters::refit().gait).unwrap();
        Queries {
            model,
            sensors: SensorConfig::DEFAULT,
            initial: (ic.q, ic.qd),
            initial_stance: Leg::Left,
            control_rate: 1000.0,
            steps: 20,
            step_time: 0.57,
        }
    }

    #[test]
    fn dynamics_answers_the_models_own_matrices() {
        let q = queries();
        let state: Vec<f64> = (0..DOF).map(|i| 0.1 * i as f64 - 0.3).collect();
        let rates: Vec<f64> = (0..DOF).map(|i| 0.5 - 0.07 * i as f64).collect();
        let a = q.answer(&json!({"dynamics": {"q": state, "qd": rates}}).to_string());
        let k = Kinematics::new(
            &Coordinates::from_column_slice(&state),
            &Coordinates::from_column_slice(&rates),
        );
        let d = q.model.mass_matrix(&k);
        let h = q.model.bias_forces(&k);
        for r in 0..DOF {
            assert_eq!(a["bias_forces"][r].as_f64(), Some(h[r]));
            for c in 0..DOF {
                assert_eq!(a["mass_matrix"][r][c].as_f64(), Some(d[(r, c)]));
            }
        }
    }

    #[test]
    fn counts_are_the_encoders_and_bad_requests_say_what_is_wrong() {
        let q = queries();
        let a = q.answer(r#"{"counts": [0.0, 0.001, -0.001, 1.0, -3.0, 0.0007669903939428206]}"#);
        let expected: Vec<i32> = [0.0, 0.001, -0.001, 1.0, -3.0, 0.0007669903939428206]
            .iter()
            .zip(Motor::ALL)
            .map(|(&x, m)| SensorConfig::DEFAULT.counts(m, x))
            .collect();
        assert_eq!(a["counts"], json!(expected));
        for (bad, says) in [
            (r#"{"counts": [1, 2]}"#, "array of 6"),
            (r#"{"dynamics": {"q": [0,0,0,0,0,0,0,0,0]}}"#, "dynamics.qd"),
            (r#"{"counts": [0, 0, "x", 0, 0, 0]}"#, "counts[2]"),
            (r#"{"fly": {}}"#, "unknown request"),
            ("nan", "not a JSON request"),
        ] {
            let error = q.answer(bad)["error"].as_str().unwrap().to_owned();
            assert!(error.contains(says), "{bad}: {error}");
        }
        let walk = q.answer(r#"{"walk": {}}"#);
        assert_eq!(walk["stance"], "left");
        assert_eq!(walk["q"][1].as_f64(), Some(q.initial.0[1]));
        assert_eq!(
            walk["counts_per_revolution"],
            json!([4096, 4096, 4096, 4096, 4096, 4096])
        );
        assert_eq!(walk["contact"]["load_cells"]["threshold"], 20.0);
        assert_eq!(walk["rates"], "estimated");
    }

    #[test]
    fn serve_answers_each_frame_as_the_loop_does() {
        let configuration = Configuration::firmware();
        let mut served_loop = Box::new(RobotLoop::UNSET);
        let mut own_loop = Box::new(RobotLoop::UNSET);
        configuration.set_up(&mut served_loop).unwrap();
        configuration.set_up(&mut own_loop).unwrap();
        let frames: Vec<SensorFrame> = (1..=3)
            .map(|i| SensorFrame {
                sequence: i,
                time: f64::from(i) * 0.001,
                encoder_counts: [120, 400, -250, -180, 40, 30],
                contact: [
                    controller::robot::FootContact {
                        heel: 150.0,
                        toe: 120.0,
                    },
                    controller::robot::FootContact::default(),
                ],
                ..SensorFrame::default()
            })
            .collect();
        let mut input = Vec::new();
        for f in &frames {
            input.extend_from_slice(&encode(f.sequence, f));
        }
        input.extend_from_slice(&[0x11, 0x22, 0x00]); // garbage: a rejected frame
        let mut output = Vec::new();
        let served = serve(&input[..], &mut output, &mut served_loop, None).unwrap();
        assert_eq!(
            served,
            Served {
                replies: 4,
                rejected: 1
            }
        );
        let mut decoder = Decoder::<Reply>::new();
        let replies: Vec<Reply> = output
            .iter()
            .filter_map(|&b| match decoder.push(b) {
                Some(Event::Accepted { payload, .. }) => Some(payload),
                _ => None,
            })
            .collect();
        assert_eq!(replies.len(), 4);
        for (reply, frame) in replies.iter().zip(&frames) {
            let own = TickController::tick(&mut *own_loop, Some(frame), &mut NoProbe);
            assert_eq!(reply.answers, Answer::Frame);
            assert!(reply.output.bits_eq(&own), "{:?}", reply.output);
        }
        assert_eq!(replies[0].output.status, LoopStatus::Walking);
        assert_eq!(replies[3].answers, Answer::Rejected);
    }

    /// The stand and walk commands over the wire: a loop with its modes set up carries both
    /// out, and its next frame's reply is a standing tick (settling, the standing QP solved,
    /// the same output as the loop's own on that frame); a loop without them refuses to
    /// stand.
    #[test]
    fn serve_carries_out_the_stand_command_and_the_next_frame_stands() {
        use control_tick::protocol::{Command, ControlStatus};
        let configuration = Configuration::firmware();
        let model = BipedModel::new(configuration.model).unwrap();
        let modes =
            controller::robot::ModeParameters::for_gait(&model, &configuration.walking.gait)
                .unwrap();
        let mut served_loop = Box::new(RobotLoop::UNSET);
        let mut own_loop = Box::new(RobotLoop::UNSET);
        let mut without = Box::new(RobotLoop::UNSET);
        for robot in [&mut served_loop, &mut own_loop, &mut without] {
            configuration.set_up(robot).unwrap();
        }
        served_loop.set_up_modes(&modes).unwrap();
        own_loop.set_up_modes(&modes).unwrap();
        own_loop
            .command(controller::robot::RobotCommand::Stand)
            .unwrap();
        // Both feet flat at the gait's start, at rest, both loaded.
        let q = initial_condition(&model, &configuration.walking.gait)
            .unwrap()
            .q;
        let joints = controller::biped::Joint::ALL.map(|j| q[j.coordinate()]);
        let angles = controller::robot::to_motors(&joints, controller::robot::Leg::Left);
        let sensors = configuration.robot.sensors;
        let foot = controller::robot::FootContact {
            heel: 150.0,
            toe: 120.0,
        };
        let frame = SensorFrame {
            sequence: 2,
            time: 0.001,
            encoder_counts: core::array::from_fn(|i| {
                sensors.counts(controller::robot::Motor::ALL[i], angles[i])
            }),
            contact: [foot, foot],
            ..SensorFrame::default()
        };
        let mut input = encode(1, &Command::Stand).to_vec();
        input.extend_from_slice(&encode(frame.sequence, &frame));
        let mut output = Vec::new();
        serve(&input[..], &mut output, &mut served_loop, None).unwrap();
        let mut refused = Vec::new();
        serve(
            &encode(1, &Command::Stand)[..],
            &mut refused,
            &mut without,
            None,
        )
        .unwrap();
        let decode = |bytes: &[u8]| -> Vec<Reply> {
            let mut decoder = Decoder::<Reply>::new();
            bytes
                .iter()
                .filter_map(|&b| match decoder.push(b) {
                    Some(Event::Accepted { payload, .. }) => Some(payload),
                    _ => None,
                })
                .collect()
        };
        let replies = decode(&output);
        assert_eq!(replies.len(), 2);
        assert_eq!(replies[0].answers, Answer::Command);
        assert_eq!(replies[1].answers, Answer::Frame);
        let out = replies[1].output;
        assert_eq!(out.status, LoopStatus::Standing);
        assert_eq!(
            out.robot.supervisor,
            controller::robot::SupervisorState::Settling
        );
        assert_eq!(out.walking.tick, ControlStatus::Solved);
        let own = TickController::tick(&mut *own_loop, Some(&frame), &mut NoProbe);
        assert!(out.bits_eq(&own), "{out:?}");
        assert_eq!(decode(&refused)[0].answers, Answer::Refused);
    }

    /// `serve_standing`: a state answered with the standing half's torques (the same as its
    /// last report's) and its status, a request without `q` answered with an error naming it.
    #[test]
    fn serve_standing_answers_each_state_with_torques_and_names_a_bad_request() {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        let settings = crate::runs::stop::StopSettings::for_model(&model).unwrap();
        let mut standing = crate::runs::stop::Standing::new(&model, &settings).unwrap();
        // The walk's start: both feet flat on the ground, here at rest.
        let q = initial_condition(&model, &settings.walking.gait).unwrap().q;
        let state = json!({"t": 0.0, "q": q.as_slice(), "qd": vec![0.0; DOF]}).to_string();
        let input = format!("{state}\n{{\"t\": 0.001}}\n");
        let mut output = Vec::new();
        let errors = serve_standing(input.as_bytes(), &mut output, &model, &mut standing).unwrap();
        assert_eq!(errors, 1);
        let lines: Vec<Value> = String::from_utf8(output)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0]["status"], "solved", "{}", lines[0]);
        let torques = lines[0]["torques"].as_array().unwrap();
        assert_eq!(torques.len(), 6);
        let expected = standing.last().unwrap().1.torques;
        for (a, b) in torques.iter().zip(expected.iter()) {
            assert_eq!(a.as_f64().unwrap(), *b);
        }
        assert!(
            lines[1]["error"].as_str().unwrap().contains("q"),
            "{}",
            lines[1]
        );
    }

    /// `serve_start`: first the state to start from (the initiation's own), then each state
    /// answered with the start's torques and whether it handed over; fed its own trajectory at
    /// rest it holds on (no handover before the initiation's end), and a bad request is named.
    #[test]
    fn serve_start_gives_its_initial_state_and_answers_each_state() {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        let settings = crate::runs::start::StartSettings::for_model(&model).unwrap();
        let mut initiation = crate::runs::start::Initiation::new(&model, &settings).unwrap();
        let x0 = initiation.initial_state();
        let state = json!({"t": 0.0, "q": x0.q.as_slice(), "qd": x0.qd.as_slice()}).to_string();
        let input = format!("{state}\n{{\"t\": 0.001, \"q\": [0]}}\n");
        let mut output = Vec::new();
        let errors = serve_start(input.as_bytes(), &mut output, &mut initiation).unwrap();
        assert_eq!(errors, 1);
        let lines: Vec<Value> = String::from_utf8(output)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(lines.len(), 3);
        let q: Vec<f64> = lines[0]["initial"]["q"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(q.as_slice(), x0.q.as_slice());
        assert_eq!(lines[1]["status"], "solved", "{}", lines[1]);
        assert_eq!(lines[1]["handover"], false);
        let torques = lines[1]["torques"].as_array().unwrap();
        let expected = initiation.last_report().unwrap().torques;
        for (a, b) in torques.iter().zip(expected.iter()) {
            assert_eq!(a.as_f64().unwrap(), *b);
        }
        assert!(
            lines[2]["error"].as_str().unwrap().contains('q'),
            "{}",
            lines[2]
        );
    }
}
