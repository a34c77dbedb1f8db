//! The MCU's side of the link, target-independent so the host can test it: received bytes in,
//! one reply frame out for every frame that ends (accepted or rejected).
//!
//! Owns the reply policy: an accepted state is ticked and answered with its torques; a
//! rejected frame is answered at once with [`ControlStatus::Rejected`], the rejection count
//! and reason, and the last accepted tick's torques and diagnostics (the command still in
//! force), so the plant stays in lockstep and is told. Does not own the bytes' transport.

use crate::protocol::{Decoder, Event, Reply, WireFrame, encode};

use crate::{ControlStatus, Diagnostics, JOINTS, Probe, State, TickController, TickCost};

/// Decoder, reply sequence counter and the last accepted reply.
pub struct Server {
    decoder: Decoder<State>,
    sequence: u32,
    last: Reply,
}

impl Default for Server {
    fn default() -> Self {
        Self::new()
    }
}

impl Server {
    /// A server that has received nothing: until a state is accepted, the command in force
    /// is zero torque.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            decoder: Decoder::new(),
            sequence: 0,
            last: Reply {
                echo: 0,
                torques: [0.0; JOINTS],
                status: ControlStatus::Rejected,
                diagnostics: Diagnostics::empty(),
                rejected: 0,
                last_rejection: None,
                cost: TickCost::NONE,
            },
        }
    }

    /// Frames rejected so far.
    #[must_use]
    pub fn rejected(&self) -> u32 {
        self.decoder.rejected()
    }

    /// Takes one received byte; when it ends a frame, the reply to send. `probe` sees the
    /// controller's parts, then [`Probe::enter_framing`] for the reply's encoding (a probe
    /// that starts before this call counts the decoding in its initial part); the reply
    /// carries the controller's parts' [`Probe::cost`].
    pub fn on_byte<C: TickController, P: Probe>(
        &mut self,
        byte: u8,
        controller: &mut C,
        probe: &mut P,
    ) -> Option<WireFrame> {
        let reply = match self.decoder.push(byte)? {
            Event::Accepted { sequence, payload } => {
                let out = controller.tick(&payload, probe);
                probe.enter_framing();
                self.last = Reply {
                    echo: sequence,
                    torques: out.torques,
                    status: out.status,
                    diagnostics: out.diagnostics,
                    rejected: self.decoder.rejected(),
                    last_rejection: self.decoder.last_rejection(),
                    cost: probe.cost(),
                };
                self.last
            }
            Event::Rejected(_) => Reply {
                status: ControlStatus::Rejected,
                rejected: self.decoder.rejected(),
                last_rejection: self.decoder.last_rejection(),
                // Nothing was computed for this frame.
                cost: TickCost::NONE,
                ..self.last
            },
        };
        self.sequence = self.sequence.wrapping_add(1);
        Some(encode(self.sequence, &reply))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{Rejection, encode};
    use crate::{NoProbe, Part, TickObserver, TickOutput};

    /// Counts its ticks and answers with the state's time as every torque.
    struct Echo(u32);

    impl TickController for Echo {
        fn tick<P: Probe>(&mut self, state: &State, _: &mut P) -> TickOutput {
            self.0 += 1;
            TickOutput {
                torques: [state.time; 6],
                status: ControlStatus::Solved,
                diagnostics: Diagnostics::empty(),
            }
        }
    }

    fn send(server: &mut Server, c: &mut Echo, bytes: &[u8]) -> std::vec::Vec<Reply> {
        let mut replies = std::vec::Vec::new();
        for &b in bytes {
            if let Some(frame) = server.on_byte(b, c, &mut NoProbe) {
                let mut d = Decoder::<Reply>::new();
                for &r in frame.iter() {
                    if let Some(Event::Accepted { payload, .. }) = d.push(r) {
                        replies.push(payload);
                    }
                }
            }
        }
        replies
    }

    fn state(time: f64) -> State {
        State {
            time,
            ..State::zeroed()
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
    fn an_accepted_reply_carries_the_probes_cost_and_a_rejection_none() {
        let (mut server, mut c) = (Server::new(), Echo(0));
        let mut probe = Counting([0; Part::COUNT + 1]);
        let mut replies = std::vec::Vec::new();
        let mut bad = encode(2, &state(9.0)).to_vec();
        bad[12] ^= 0x10;
        for frame in [encode(1, &state(0.5)).to_vec(), bad] {
            for &b in &frame {
                if let Some(reply) = server.on_byte(b, &mut c, &mut probe) {
                    let mut d = Decoder::<Reply>::new();
                    for &r in reply.iter() {
                        if let Some(Event::Accepted { payload, .. }) = d.push(r) {
                            replies.push(payload);
                        }
                    }
                }
            }
        }
        // Echo enters no part; the server enters framing once, before asking for the cost.
        assert_eq!(replies[0].cost.counts, [10; Part::COUNT]);
        assert_eq!(
            probe.0[Part::COUNT],
            1,
            "framing, for the accepted frame only"
        );
        assert_eq!(replies[1].status, ControlStatus::Rejected);
        assert_eq!(replies[1].cost, TickCost::NONE);
    }

    #[test]
    fn accepted_states_are_ticked_and_rejected_frames_answered_without_a_tick() {
        let (mut server, mut c) = (Server::new(), Echo(0));
        let r = send(&mut server, &mut c, &encode(1, &state(0.5)));
        assert_eq!(
            (r[0].echo, r[0].torques[0], r[0].status),
            (1, 0.5, ControlStatus::Solved)
        );
        let mut bad = encode(2, &state(9.0)).to_vec();
        bad[12] ^= 0x10;
        let r = send(&mut server, &mut c, &bad);
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].status, ControlStatus::Rejected);
        assert_eq!(
            (r[0].echo, r[0].torques[0]),
            (1, 0.5),
            "the command in force"
        );
        assert_eq!(
            (r[0].rejected, r[0].last_rejection),
            (1, Some(Rejection::Crc))
        );
        let r = send(&mut server, &mut c, &encode(1, &state(7.0)));
        assert_eq!(
            (r[0].status, r[0].last_rejection),
            (ControlStatus::Rejected, Some(Rejection::OutOfOrder))
        );
        let r = send(&mut server, &mut c, &encode(3, &state(0.75)));
        assert_eq!((r[0].echo, r[0].torques[0], r[0].rejected), (3, 0.75, 2));
        assert_eq!(c.0, 2, "only the two accepted states were ticked");
    }
}
