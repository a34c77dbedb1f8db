//! Settling into a balanced posture on whatever feet the robot stands on: the standing half
//! of a stop (from the landing's outputs and rates) and a standing robot's first posture
//! (from wherever it was switched on).
//!
//! Owns [`Settle`]: the target (a posture's hip height and torso angle on these feet, the hip
//! over the middle of the support polygon, [`balanced_on_feet`]) and the minimum-jerk
//! trajectory to it. Does not own the QP that tracks it ([`super::StandingController`]).

use super::posture::{POSTURE_OUTPUTS, Posture, PostureMotion, PostureReference, balanced_on_feet};
use super::trajectory::{MinimumJerk, posture_reference};
use crate::biped::{BipedModel, BipedState, Kinematics};

/// A trajectory from a state's posture to the balanced posture on its feet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settle {
    /// When it starts, s.
    start: f64,
    jerk: [MinimumJerk; POSTURE_OUTPUTS],
    target: Posture,
    duration: f64,
}

impl Settle {
    /// From the posture outputs and rates of `x` (both feet flat) at `t` s to `hold`'s hip
    /// height and torso angle with the hip over the middle of `x`'s feet, rest at the end,
    /// over `duration` s. If no balanced posture is found on these feet (Newton's method
    /// fails: a configuration the posture outputs cannot reach), the target is `x`'s hip
    /// with `hold`'s height and torso, and the caller's checks judge how it goes.
    #[must_use]
    pub fn new(model: &BipedModel, t: f64, x: &BipedState, hold: Posture, duration: f64) -> Self {
        let k = Kinematics::new(&x.q, &x.qd);
        let motion = PostureMotion::new(model, &k);
        let rate = motion.rate(&x.qd);
        let from = Posture {
            hip_ahead: motion.value.x,
            hip_height: hold.hip_height,
            torso: hold.torso,
        };
        let target = balanced_on_feet(model, from, &x.q).map_or(from, |b| b.posture);
        let outputs = target.outputs();
        Self {
            start: t,
            jerk: core::array::from_fn(|i| {
                MinimumJerk::new(motion.value[i], rate[i], outputs[i], duration)
            }),
            target,
            duration,
        }
    }

    /// The set-point at `t` s (held at the target from the end on).
    #[must_use]
    pub fn reference(&self, t: f64) -> PostureReference {
        posture_reference(&self.jerk, t - self.start)
    }

    /// The posture it ends in.
    #[must_use]
    pub fn target(&self) -> Posture {
        self.target
    }

    /// When it started, s.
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
