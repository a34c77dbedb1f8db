//! The robot's six motors in their fixed labelling, and the one copy of the map between
//! them and the coordinates' stance/swing labelling.
//!
//! Owns [`Leg`], [`Motor`], [`MotorTorques`] and the permutation that takes per-motor values
//! (angles, rates, accelerations, torques) to the joints θ_sa … θ_nsa and back, given which
//! leg is the stance leg. Does not own which leg that is (the step logic,
//! [`super::contact`]) nor any unit conversion (the encoders' counts are
//! [`super::sensors`]'s).
//!
//! # Why a permutation is enough
//!
//! With the absolute angles of `docs/conventions.md` (φ counter-clockwise from the upward
//! vertical), the coordinates are, for the stance leg,
//! θ_sh = φ_tor − φ_st, θ_sk = φ_st − φ_sc, θ_sa = φ_sc − φ_sf, and for the other leg
//! θ_nsh = φ_tor − φ_nst, θ_nsk = φ_nst − φ_nsc, θ_nsa = φ_nsc − φ_nsf. Both legs' joints
//! are measured the same way (hip = torso − thigh, knee = thigh − calf, ankle = calf −
//! foot), so each motor's physical angle *is* one coordinate, with no sign change, whichever
//! leg stands: stance leg (ankle, knee, hip) → (θ_sa, θ_sk, θ_sh), the other leg (hip, knee,
//! ankle) → (θ_nsh, θ_nsk, θ_nsa). With B = [0₃ₓ₆; I₆] the generalised force on a joint
//! coordinate is its motor's torque, so torques map the same way.
//!
//! A motor's torque is the motor's whatever the labelling: relabelling at an impact moves
//! the torque of one motor from one joint index to another (see
//! [`crate::biped::relabel_torques`]), and [`to_joints`] with the other stance leg is exactly
//! that move.

use core::fmt;

use crate::biped::{JOINTS, Joint};

/// Number of motors.
pub const MOTORS: usize = 6;

/// One value per motor, in [`Motor::ALL`]'s order (torques in N·m, angles in rad, rates in
/// rad/s, as the name of each use says).
pub type MotorTorques = [f64; MOTORS];

/// A leg of the robot, by its fixed name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[repr(u8)]
pub enum Leg {
    /// The left leg (its motors first in [`Motor::ALL`]).
    #[default]
    Left = 0,
    /// The right leg.
    Right = 1,
}

impl Leg {
    /// Both, in the order of per-foot arrays.
    pub const ALL: [Self; 2] = [Self::Left, Self::Right];

    /// The other leg.
    #[must_use]
    pub const fn other(self) -> Self {
        match self {
            Self::Left => Self::Right,
            Self::Right => Self::Left,
        }
    }

    /// The position in per-foot arrays: 0 or 1.
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// A stable name: `left` or `right`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }
}

impl fmt::Display for Leg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Which joint of a leg a motor drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LegJoint {
    /// Torso–thigh.
    Hip,
    /// Thigh–calf.
    Knee,
    /// Calf–foot.
    Ankle,
}

/// A motor, by its fixed place on the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Motor {
    /// Left hip.
    LeftHip = 0,
    /// Left knee.
    LeftKnee = 1,
    /// Left ankle.
    LeftAnkle = 2,
    /// Right hip.
    RightHip = 3,
    /// Right knee.
    RightKnee = 4,
    /// Right ankle.
    RightAnkle = 5,
}

impl Motor {
    /// The six, in the order of every per-motor array ([`MotorTorques`], encoder counts).
    pub const ALL: [Self; MOTORS] = [
        Self::LeftHip,
        Self::LeftKnee,
        Self::LeftAnkle,
        Self::RightHip,
        Self::RightKnee,
        Self::RightAnkle,
    ];

    /// The position in per-motor arrays.
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The motor of `joint` on `leg`.
    #[must_use]
    pub const fn of(leg: Leg, joint: LegJoint) -> Self {
        match (leg, joint) {
            (Leg::Left, LegJoint::Hip) => Self::LeftHip,
            (Leg::Left, LegJoint::Knee) => Self::LeftKnee,
            (Leg::Left, LegJoint::Ankle) => Self::LeftAnkle,
            (Leg::Right, LegJoint::Hip) => Self::RightHip,
            (Leg::Right, LegJoint::Knee) => Self::RightKnee,
            (Leg::Right, LegJoint::Ankle) => Self::RightAnkle,
        }
    }

    /// The leg it is on.
    #[must_use]
    pub const fn leg(self) -> Leg {
        match self {
            Self::LeftHip | Self::LeftKnee | Self::LeftAnkle => Leg::Left,
            Self::RightHip | Self::RightKnee | Self::RightAnkle => Leg::Right,
        }
    }

    /// The joint of its leg it drives.
    #[must_use]
    pub const fn joint(self) -> LegJoint {
        match self {
            Self::LeftHip | Self::RightHip => LegJoint::Hip,
            Self::LeftKnee | Self::RightKnee => LegJoint::Knee,
            Self::LeftAnkle | Self::RightAnkle => LegJoint::Ankle,
        }
    }

    /// The coordinate this motor's angle is when `stance` is the stance leg.
    #[must_use]
    pub const fn coordinate(self, stance: Leg) -> Joint {
        let on_stance = self.leg() as u8 == stance as u8;
        match (on_stance, self.joint()) {
            (true, LegJoint::Ankle) => Joint::StanceAnkle,
            (true, LegJoint::Knee) => Joint::StanceKnee,
            (true, LegJoint::Hip) => Joint::StanceHip,
            (false, LegJoint::Hip) => Joint::SwingHip,
            (false, LegJoint::Knee) => Joint::SwingKnee,
            (false, LegJoint::Ankle) => Joint::SwingAnkle,
        }
    }

    /// The motor whose angle is coordinate `joint` when `stance` is the stance leg: the
    /// inverse of [`Motor::coordinate`].
    #[must_use]
    pub const fn for_coordinate(joint: Joint, stance: Leg) -> Self {
        match joint {
            Joint::StanceAnkle => Self::of(stance, LegJoint::Ankle),
            Joint::StanceKnee => Self::of(stance, LegJoint::Knee),
            Joint::StanceHip => Self::of(stance, LegJoint::Hip),
            Joint::SwingHip => Self::of(stance.other(), LegJoint::Hip),
            Joint::SwingKnee => Self::of(stance.other(), LegJoint::Knee),
            Joint::SwingAnkle => Self::of(stance.other(), LegJoint::Ankle),
        }
    }

    /// A stable name: `left_hip` … `right_ankle`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::LeftHip => "left_hip",
            Self::LeftKnee => "left_knee",
            Self::LeftAnkle => "left_ankle",
            Self::RightHip => "right_hip",
            Self::RightKnee => "right_knee",
            Self::RightAnkle => "right_ankle",
        }
    }
}

impl fmt::Display for Motor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Per-motor values (angles, rates, accelerations or torques) as the six joint values
/// θ_sa … θ_nsa when `stance` is the stance leg.
#[must_use]
pub fn to_joints(motors: &MotorTorques, stance: Leg) -> [f64; JOINTS] {
    let [
        left_hip,
        left_knee,
        left_ankle,
        right_hip,
        right_knee,
        right_ankle,
    ] = *motors;
    match stance {
        Leg::Left => [
            left_ankle,
            left_knee,
            left_hip,
            right_hip,
            right_knee,
            right_ankle,
        ],
        Leg::Right => [
            right_ankle,
            right_knee,
            right_hip,
            left_hip,
            left_knee,
            left_ankle,
        ],
    }
}

/// The six joint values θ_sa … θ_nsa as per-motor values when `stance` is the stance leg:
/// the inverse of [`to_joints`].
#[must_use]
pub fn to_motors(joints: &[f64; JOINTS], stance: Leg) -> MotorTorques {
    let [sa, sk, sh, nsh, nsk, nsa] = *joints;
    match stance {
        Leg::Left => [sh, sk, sa, nsh, nsk, nsa],
        Leg::Right => [nsh, nsk, nsa, sh, sk, sa],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biped::{Torques, relabel_torques};

    #[test]
    fn the_functions_and_the_per_motor_map_agree() {
        for stance in Leg::ALL {
            let motors: MotorTorques = core::array::from_fn(|i| 10.0 + i as f64);
            let joints = to_joints(&motors, stance);
            for motor in Motor::ALL {
                let joint = motor.coordinate(stance);
                assert_eq!(joints[joint as usize], motors[motor.index()], "{motor}");
                assert_eq!(Motor::for_coordinate(joint, stance), motor);
                assert_eq!(Motor::of(motor.leg(), motor.joint()), motor);
            }
            assert_eq!(to_motors(&joints, stance), motors);
        }
    }

    #[test]
    fn the_stance_legs_motors_are_the_stance_coordinates() {
        let j = to_joints(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], Leg::Left);
        // Left ankle, knee, hip; right hip, knee, ankle.
        assert_eq!(j, [3.0, 2.0, 1.0, 4.0, 5.0, 6.0]);
        let j = to_joints(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], Leg::Right);
        assert_eq!(j, [6.0, 5.0, 4.0, 1.0, 2.0, 3.0]);
    }

    /// The same motors in the other stance are the coordinates' relabelling: a swing-hip
    /// torque before a step is the stance-hip torque of the same motor after it.
    #[test]
    fn changing_the_stance_leg_is_the_impact_relabelling() {
        let motors = [1.5, -2.0, 3.25, -4.0, 5.5, -6.75];
        for stance in Leg::ALL {
            let before = Torques::from(to_joints(&motors, stance));
            let after = Torques::from(to_joints(&motors, stance.other()));
            assert_eq!(relabel_torques(&before), after);
            let swing_hip = Motor::for_coordinate(Joint::SwingHip, stance);
            assert_eq!(
                Motor::for_coordinate(Joint::StanceHip, stance.other()),
                swing_hip
            );
            assert_eq!(
                before[Joint::SwingHip as usize],
                after[Joint::StanceHip as usize]
            );
        }
    }
}
