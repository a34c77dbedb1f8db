//! The MCU's side of the link, target-independent so the host can test it: received bytes in,
//! one reply frame out for every frame that ends (accepted or rejected), and one for every
//! deadline that passes without a frame.
//!
//! Owns the reply policy:
//!
//! | event | the loop | the reply |
//! |---|---|---|
//! | an accepted sensor frame | ticks on it | [`Answer::Frame`], the tick's output and cost |
//! | a frame the wire rejects (corrupt, short, oversized, another version or kind, out of order) | ticks without a frame: it did not arrive (the loop holds, and its watchdog counts the tick) | [`Answer::Rejected`], the rejection count and reason, that tick's output and cost |
//! | no frame before the board's deadline ([`Server::on_missing`]) | ticks without a frame | [`Answer::Missing`], that tick's output and cost |
//! | the reset command | [`TickController::reset`], no tick | [`Answer::Command`], the last tick's output (the command in force until the next tick), no cost |
//! | the stand or walk command | [`TickController::command`], no tick | [`Answer::Command`] if carried out, [`Answer::Refused`] if not (to stand, without the standing controller); the last tick's output, no cost |
//!
//! Nothing in a rejected frame is acted on, and the plant stays in lockstep and is told.
//! Does not own the bytes' transport or the deadline's clock (the firmware's board).

use crate::protocol::{
    Answer, Command, Decoder, Event, Reply, TickCost, TickOutput, Uplink, WireFrame, encode,
};

use crate::{Probe, RobotCommand, TickController};

/// Decoder, reply sequence counter and the last tick's output.
pub struct Server {
    decoder: Decoder<Uplink>,
    sequence: u32,
    last: TickOutput,
}

impl Default for Server {
    fn default() -> Self {
        Self::new()
    }
}

impl Server {
    /// A server that has received nothing: until a tick runs, the command in force is zero
    /// torque ([`TickOutput::not_run`]).
    #[must_use]
    pub const fn new() -> Self {
        Self {
            decoder: Decoder::new(),
            sequence: 0,
            last: TickOutput::not_run(),
        }
    }

    /// Frames rejected so far.
    #[must_use]
    pub fn rejected(&self) -> u32 {
        self.decoder.rejected()
    }

    /// Takes one received byte; when it ends a frame, the reply to send. `probe` sees the
    /// loop's parts, then [`Probe::enter_framing`] for the reply's encoding (a probe that
    /// starts before this call counts the decoding in its initial part); the reply carries
    /// the tick's parts' [`Probe::cost`].
    pub fn on_byte<C: TickController, P: Probe>(
        &mut self,
        byte: u8,
        controller: &mut C,
        probe: &mut P,
    ) -> Option<WireFrame> {
        let (answers, cost) = match self.decoder.push(byte)? {
            Event::Accepted {
                payload: Uplink::Sensor(frame),
                ..
            } => {
                self.last = controller.tick(Some(&frame), probe);
                probe.enter_framing();
                (Answer::Frame, probe.cost())
            }
            Event::Accepted {
                payload: Uplink::Command(command),
                ..
            } => {
                let carried_out = match command {
                    Command::Reset => {
                        controller.reset();
                        true
                    }
                    Command::Stand => controller.command(RobotCommand::Stand).is_ok(),
                    Command::Walk => controller.command(RobotCommand::Walk).is_ok(),
                };
                let answer = if carried_out {
                    Answer::Command
                } else {
                    Answer::Refused
                };
                (answer, TickCost::NONE)
            }
            Event::Rejected(_) => {
                self.last = controller.tick(None, probe);
                probe.enter_framing();
                (Answer::Rejected, probe.cost())
            }
        };
        Some(self.reply(answers, cost))
    }

    /// The board's deadline passed without a frame: the loop ticks without one (its
    /// watchdog counts it) and the reply says so. `probe` as for [`Server::on_byte`].
    pub fn on_missing<C: TickController, P: Probe>(
        &mut self,
        controller: &mut C,
        probe: &mut P,
    ) -> WireFrame {
        self.last = controller.tick(None, probe);
        probe.enter_framing();
        let cost = probe.cost();
        self.reply(Answer::Missing, cost)
    }

    fn reply(&mut self, answers: Answer, cost: TickCost) -> WireFrame {
        let reply = Reply {
            echo: self.decoder.last_sequence().unwrap_or(0),
            answers,
            output: self.last,
            rejected: self.decoder.rejected(),
            last_rejection: self.decoder.last_rejection(),
            cost,
        };
        self.sequence = self.sequence.wrapping_add(1);
        encode(self.sequence, &reply)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{LoopStatus, Rejection, encode};
    use crate::{NoProbe, Part, SensorFrame, TickObserver};

    /// Counts its ticks and resets and answers with the frame's time as every torque (NaN
    /// without a frame).
    #[derive(Default)]
    struct Echo {
        ticks: u32,
        missing: u32,
        resets: u32,
    }

    impl TickController for Echo {
        fn tick<P: Probe>(&mut self, frame: Option<&SensorFrame>, _: &mut P) -> TickOutput {
            self.ticks += 1;
            if frame.is_none() {
                self.missing += 1;
            }
            TickOutput {
                torques: [frame.map_or(f64::NAN, |f| f.time); 6],
                status: if frame.is_some() {
                    LoopStatus::Walking
                } else {
                    LoopStatus::Held
                },
                ..TickOutput::not_run()
            }
        }

        fn reset(&mut self) {
            self.resets += 1;
        }
    }

    fn decode(frame: &[u8]) -> Reply {
        let mut d = Decoder::<Reply>::new();
        let mut out = None;
        for &r in frame {
            if let Some(Event::Accepted { payload, .. }) = d.push(r) {
                out = Some(payload);
            }
        }
        out.unwrap()
    }

    fn send(server: &mut Server, c: &mut Echo, bytes: &[u8]) -> std::vec::Vec<Reply> {
        let mut replies = std::vec::Vec::new();
        for &b in bytes {
            if let Some(frame) = server.on_byte(b, c, &mut NoProbe) {
                replies.push(decode(&frame));
            }
        }
        replies
    }

    fn frame(sequence: u32, time: f64) -> SensorFrame {
        SensorFrame {
            sequence,
            time,
            ..SensorFrame::default()
        }
    }

    /// Counts the parts it is told about, the frame codec's last; its cost says how often
    /// each of the controller's parts was entered.
    struct Counting([u32; Part::COUNT + 1]);

    impl TickObserver for Counting {
        fn enter(&mut self, part: Part) {
            if let Some(c) = self.0.get_mut(part as usize) {
                *c += 1;
            }
        }
    }

    impl Probe for Counting {
        fn enter_framing(&mut self) {
            self.0[Part::COUNT] += 1;
        }

        fn cost(&self) -> TickCost {
            let mut cost = TickCost::NONE;
            for (c, n) in cost.counts.iter_mut().zip(self.0) {
                *c = 10 + n;
            }
            cost
        }
    }

    #[test]
    fn a_tick_reply_carries_the_probes_cost_and_a_command_reply_none() {
        let (mut server, mut c) = (Server::new(), Echo::default());
        let mut probe = Counting([0; Part::COUNT + 1]);
        let mut replies = std::vec::Vec::new();
        let mut bad = encode(2, &frame(2, 9.0)).to_vec();
        bad[12] ^= 0x10;
        for bytes in [
            encode(1, &frame(1, 0.5)).to_vec(),
            bad,
            encode(3, &Command::Reset).to_vec(),
        ] {
            for &b in &bytes {
                if let Some(reply) = server.on_byte(b, &mut c, &mut probe) {
                    replies.push(decode(&reply));
                }
            }
        }
        // Echo enters no part; the server enters framing once per tick, before the cost.
        assert_eq!(replies[0].cost.counts, [10; Part::COUNT]);
        assert_eq!(replies[1].answers, Answer::Rejected);
        assert_eq!(
            replies[1].cost.counts,
            [10; Part::COUNT],
            "a rejection ticks"
        );
        assert_eq!(probe.0[Part::COUNT], 2, "framing, once for each tick");
        assert_eq!(replies[2].answers, Answer::Command);
        assert_eq!(replies[2].cost, TickCost::NONE);
    }

    #[test]
    fn frames_tick_rejections_tick_without_a_frame_and_the_reset_does_not_tick() {
        let (mut server, mut c) = (Server::new(), Echo::default());
        let r = send(&mut server, &mut c, &encode(1, &frame(1, 0.5)));
        assert_eq!(
            (r[0].echo, r[0].answers, r[0].output.torques[0]),
            (1, Answer::Frame, 0.5)
        );
        let mut bad = encode(2, &frame(2, 9.0)).to_vec();
        bad[12] ^= 0x10;
        let r = send(&mut server, &mut c, &bad);
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].answers, Answer::Rejected);
        assert_eq!(r[0].output.status, LoopStatus::Held);
        assert!(
            r[0].output.torques[0].is_nan(),
            "the loop ticked without it"
        );
        assert_eq!(r[0].echo, 1, "the last accepted frame");
        assert_eq!(
            (r[0].rejected, r[0].last_rejection),
            (1, Some(Rejection::Crc))
        );
        let r = send(&mut server, &mut c, &encode(1, &frame(1, 7.0)));
        assert_eq!(
            (r[0].answers, r[0].last_rejection),
            (Answer::Rejected, Some(Rejection::OutOfOrder))
        );
        let r = send(&mut server, &mut c, &encode(3, &frame(3, 0.75)));
        assert_eq!(
            (r[0].echo, r[0].output.torques[0], r[0].rejected),
            (3, 0.75, 2)
        );
        // The reset: carried out, answered with the last tick's output, not a tick.
        let r = send(&mut server, &mut c, &encode(4, &Command::Reset));
        assert_eq!((r[0].echo, r[0].answers), (4, Answer::Command));
        assert_eq!(r[0].output.torques[0], 0.75, "the command in force");
        assert_eq!((c.ticks, c.missing, c.resets), (4, 2, 1));
        // Walk is what a controller without modes does; stand it refuses. Neither ticks.
        let r = send(&mut server, &mut c, &encode(5, &Command::Walk));
        assert_eq!(r[0].answers, Answer::Command);
        let r = send(&mut server, &mut c, &encode(6, &Command::Stand));
        assert_eq!(r[0].answers, Answer::Refused);
        assert_eq!(r[0].output.torques[0], 0.75, "the command in force");
        assert_eq!((c.ticks, c.resets), (4, 1));
    }

    #[test]
    fn a_missed_deadline_ticks_without_a_frame_and_says_so() {
        let (mut server, mut c) = (Server::new(), Echo::default());
        send(&mut server, &mut c, &encode(5, &frame(5, 0.25)));
        let reply = decode(&server.on_missing(&mut c, &mut NoProbe));
        assert_eq!(reply.answers, Answer::Missing);
        assert_eq!(reply.echo, 5);
        assert_eq!(reply.output.status, LoopStatus::Held);
        assert_eq!(reply.rejected, 0);
        assert_eq!((c.ticks, c.missing), (2, 1));
        // Replies are numbered in order, whatever they answer.
        let mut d = Decoder::<Reply>::new();
        for frame in [
            server.on_missing(&mut c, &mut NoProbe),
            server.on_missing(&mut c, &mut NoProbe),
        ] {
            for &b in frame.iter() {
                if let Some(e) = d.push(b) {
                    assert!(matches!(e, Event::Accepted { .. }), "{e:?}");
                }
            }
        }
        assert_eq!(d.last_sequence(), Some(4));
    }

    #[test]
    fn a_command_before_any_tick_answers_zero_torque_not_set_up() {
        let (mut server, mut c) = (Server::new(), Echo::default());
        let r = send(&mut server, &mut c, &encode(1, &Command::Reset));
        assert_eq!(r[0].output.status, LoopStatus::NotSetUp);
        assert_eq!(r[0].output.torques, [0.0; 6]);
    }
}
