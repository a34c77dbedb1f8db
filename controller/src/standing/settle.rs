//! Settling into a balanced posture on whatever feet the robot stands on: the standing half
//! of a stop (from the landing's outputs and rates) and a standing robot's first posture
//! (from wherever it was switched on).
//!
//! Owns [`Settle`]: the target (a posture's hip height and torso angle on these feet, the
//! centre of mass over the middle of the support polygon, [`BalanceSearch`]) and the
//! minimum-jerk trajectory to it. The target's Newton search runs one step a tick
//! ([`Settle::refine`]) rather than all at once: the tick that starts a settle (a stopping
//! landing's, with its impact map and the first standing QP) has no room for it, and the
//! feet, hence the target, do not move while the robot settles. Until it ends the trajectory
//! goes to a provisional target (the hip where it is, the posture's height and torso); then
//! it is planned again from its set-point of that tick to the balanced target, ending when
//! the settle was to end. Does not own the QP that tracks it ([`super::StandingController`]).

use super::posture::{BalanceSearch, POSTURE_OUTPUTS, Posture, PostureMotion, PostureReference};
use super::trajectory::{MinimumJerk, posture_reference};
use crate::biped::{BipedModel, BipedState, Kinematics};

/// A trajectory from a state's posture to the balanced posture on its feet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settle {
    /// When the settle began, s: its search starts on the tick after (the first tick holds
    /// a stopping landing's impact map, or a first frame's start, and the first QP).
    began: f64,
    /// When the trajectory starts, s (the settle's start, or the tick it was planned again).
    start: f64,
    jerk: [MinimumJerk; POSTURE_OUTPUTS],
    target: Posture,
    duration: f64,
    /// The balanced target's search, while `searching`.
    search: BalanceSearch,
    searching: bool,
}

impl Settle {
    /// From the posture outputs and rates of `x` (both feet flat) at `t` s toward `hold`'s
    /// hip height and torso angle, rest at the end, over `duration` s, or longer if the hip
    /// is fast: at least its rate over `deceleration` (m/s², the largest mean deceleration
    /// the settle plans, so that a stop from a fast gait does not brake harder than the soles'
    /// centres of pressure allow): first to the
    /// provisional target (`x`'s hip), then, once [`Self::refine`] has found it, to the
    /// balanced posture on `x`'s feet. If none is found (a straight knee), the provisional
    /// target stays, and the caller's checks judge how it goes.
    #[must_use]
    #[inline(never)]
    pub fn new(
        model: &BipedModel,
        t: f64,
        x: &BipedState,
        hold: Posture,
        duration: f64,
        deceleration: f64,
    ) -> Self {
        let k = Kinematics::new(&x.q, &x.qd);
        let motion = PostureMotion::new(model, &k);
        let rate = motion.rate(&x.qd);
        let target = Posture {
            hip_ahead: motion.value.x,
            hip_height: hold.hip_height,
            torso: hold.torso,
        };
        let outputs = target.outputs();
        let duration = duration.max(libm::fabs(rate.x) / deceleration);
        Self {
            began: t,
            start: t,
            jerk: core::array::from_fn(|i| {
                MinimumJerk::new(motion.value[i], rate[i], outputs[i], duration)
            }),
            target,
            duration,
            search: BalanceSearch::new(target, &x.q),
            searching: true,
        }
    }

    /// One step of the balanced target's search, at `t` s (once a tick, before
    /// [`Self::reference`]): when it finds the target, the trajectory is planned again from
    /// its set-point at `t` (value and rate) to it, to end when the settle was to end.
    /// Nothing on the settle's own first tick (`t` its start) and once the search has ended.
    // Out of line: its kinematics take the stack beside the standing tick's, not under it.
    #[inline(never)]
    pub fn refine(&mut self, model: &BipedModel, t: f64) {
        if !self.searching || t <= self.began {
            return;
        }
        match self.search.step(model) {
            Ok(None) => {}
            Ok(Some(balanced)) => {
                self.searching = false;
                let now = self.reference(t);
                let from = now.value.outputs();
                let to = balanced.posture.outputs();
                let remaining = (self.start + self.duration - t).max(0.0);
                self.jerk = core::array::from_fn(|i| {
                    MinimumJerk::new(from[i], now.rate[i], to[i], remaining)
                });
                self.start = t;
                self.duration = remaining;
                self.target = balanced.posture;
            }
            Err(_) => self.searching = false,
        }
    }

    /// Whether the balanced target is still being searched for (the trajectory goes to the
    /// provisional one).
    #[must_use]
    pub fn searching(&self) -> bool {
        self.searching
    }

    /// The set-point at `t` s (held at the target from the end on).
    #[must_use]
    pub fn reference(&self, t: f64) -> PostureReference {
        posture_reference(&self.jerk, t - self.start)
    }

    /// The posture it ends in (the provisional one while [`Self::searching`]).
    #[must_use]
    pub fn target(&self) -> Posture {
        self.target
    }

    /// When its trajectory started, s (the settle's start, or the tick it was planned again
    /// to the balanced target).
    #[must_use]
    pub fn start(&self) -> f64 {
        self.start
    }

    /// Whether the set-point is at rest at `t` s (the trajectory's end passed).
    #[must_use]
    pub fn ended(&self, t: f64) -> bool {
        t - self.start >= self.duration
    }
}
