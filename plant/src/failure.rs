//! The failure taxonomy of the hybrid simulator: every way the physics can say that the
//! robot did not walk, each with the numbers that show it.
//!
//! A run counts as a walk only if none of these happened on any tick, sub-step or impact.
//! The simulator decides; the controller never sees these (it has its own statuses).

use std::fmt;

use controller::biped::DynamicsError;
pub use controller::biped::Knee;

/// Why a run ended before its duration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum FailureKind {
    /// The stance foot would need the ground to pull it down (F^fz ≤ 0, or within
    /// round-off of it: the contact is lost).
    PullingContact {
        /// F^fz, N.
        vertical: f64,
    },
    /// The centre of pressure left the sole: the foot would tip about heel or toe.
    Tipping {
        /// Centre of pressure ahead of the ankle, m.
        center_of_pressure: f64,
        /// Sole extent behind (negative) and ahead of the ankle, m.
        sole: [f64; 2],
    },
    /// |F^fx| > μ F^fz: the stance foot would slip.
    Slipping {
        /// F^fx, N.
        horizontal: f64,
        /// F^fz, N.
        vertical: f64,
        /// μ used.
        friction: f64,
    },
    /// Heel or toe of the swing foot under the ground away from the guard, or the guard
    /// reached with the swing foot behind the stance foot.
    Scuffing {
        /// Heel height, m.
        heel_height: f64,
        /// Toe height, m.
        toe_height: f64,
        /// Swing ankle ahead of the stance ankle, m.
        swing_foot_ahead: f64,
    },
    /// The hip fell below its limit.
    HipTooLow {
        /// Hip height, m.
        height: f64,
    },
    /// The torso's centre of mass fell below its limit.
    TorsoTooLow {
        /// Height, m.
        height: f64,
    },
    /// A knee left its joint range: bent backwards (below the lower limit) or folded past
    /// the upper one.
    KneeOutOfRange {
        /// Which knee.
        knee: Knee,
        /// Its angle, rad.
        angle: f64,
        /// The joint range [lower, upper], rad.
        range: [f64; 2],
    },
    /// The impact would need the ground to pull the landing foot (normal impulse ≤ 0).
    ImpactPulls {
        /// Vertical impulse, N·s.
        vertical_impulse: f64,
    },
    /// The impact impulse's centre of pressure on the landing foot, (Λφ − a Λx)/Λz for the
    /// impulse (Λx, Λz, Λφ) at its ankle a above the sole, lies off that sole: the foot
    /// would land rotating about its heel or toe, not flat.
    ImpactOffSole {
        /// Centre of pressure of the impulse ahead of the landing ankle, m.
        center_of_pressure: f64,
        /// Sole extent behind (negative) and ahead of the ankle, m.
        sole: [f64; 2],
    },
    /// The impact impulse lies outside the friction cone: the landing foot would slide.
    ImpactSlips {
        /// Horizontal impulse, N·s.
        horizontal_impulse: f64,
        /// Vertical impulse, N·s.
        vertical_impulse: f64,
        /// μ used.
        friction: f64,
    },
    /// The impact sends the old stance foot (now the trailing foot) into the ground, and
    /// holding it there too would need the ground to pull it: neither a lift-off nor double
    /// support is consistent.
    TrailingFootIntoGround {
        /// Vertical velocity of its heel and toe just after the impact, m/s.
        heel_toe_velocity: [f64; 2],
    },
    /// In double support, the ground's wrench on the flat trailing foot has its centre of
    /// pressure behind that foot's heel: it would roll back on its heel, which this model
    /// does not have (a centre of pressure reaching the toe rolls the foot onto its toe).
    TrailingFootTipping {
        /// Centre of pressure ahead of the trailing ankle, m.
        center_of_pressure: f64,
        /// Sole extent behind (negative) and ahead of the ankle, m.
        sole: [f64; 2],
    },
    /// In double support, the ground's wrench (or impulse) on the trailing foot lies outside
    /// the friction cone: the trailing foot would slide.
    TrailingFootSlipping {
        /// Horizontal force (or impulse), N (N·s).
        horizontal: f64,
        /// Vertical force (or impulse), N (N·s).
        vertical: f64,
        /// μ used.
        friction: f64,
    },
    /// A landing foot turning about the corner it struck would need more than friction from
    /// that corner: it would slide.
    LandingCornerSlipping {
        /// Horizontal force, N.
        horizontal: f64,
        /// Vertical force, N.
        vertical: f64,
        /// μ used.
        friction: f64,
    },
    /// Standing ([`HybridSimulator::run_standing`](crate::HybridSimulator::run_standing)),
    /// the ground no longer holds the second foot flat: its normal force fell to zero (it
    /// lifts off) or its centre of pressure reached its toe (it begins to roll onto it).
    /// A standing robot does neither, whatever it could do next.
    StandingFootLeftFlat {
        /// It lifted off (otherwise it rolled onto its toe).
        lifted_off: bool,
    },
    /// The stopping landing ([`SimulationSettings::stop_at_landing`](crate::SimulationSettings::stop_at_landing)),
    /// both feet held by the impact (six constraints), would need the ground to pull the old
    /// stance foot down by more than the load it carries gives over the impact's duration
    /// ([`SimulationSettings::impact_duration`](crate::SimulationSettings::impact_duration)):
    /// Λ_z + F_z·t_impact < 0, so that foot would lift instead and the robot does not come
    /// down in double support.
    StopTrailingFootLifts {
        /// The six-constraint impact's normal impulse on the old stance foot, N·s.
        vertical_impulse: f64,
        /// What its load gives over the impact's duration, F_z·t_impact, N·s (less than
        /// −`vertical_impulse`).
        load_impulse: f64,
        /// How fast the landing alone (the walking impact, the old stance foot free) sends
        /// its heel and toe up, m/s.
        heel_toe_velocity: [f64; 2],
    },
    /// The controller returned NaN or infinite torques.
    NonFiniteTorque,
    /// The dynamics could not be evaluated.
    Dynamics(DynamicsError),
}

impl FailureKind {
    /// A stable snake_case name, for summaries and tables.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::PullingContact { .. } => "pulling_contact",
            Self::Tipping { .. } => "tipping",
            Self::Slipping { .. } => "slipping",
            Self::Scuffing { .. } => "scuffing",
            Self::HipTooLow { .. } => "hip_too_low",
            Self::TorsoTooLow { .. } => "torso_too_low",
            Self::KneeOutOfRange { .. } => "knee_out_of_range",
            Self::ImpactPulls { .. } => "impact_pulls",
            Self::ImpactOffSole { .. } => "impact_off_sole",
            Self::ImpactSlips { .. } => "impact_slips",
            Self::TrailingFootIntoGround { .. } => "trailing_foot_into_ground",
            Self::TrailingFootTipping { .. } => "trailing_foot_tipping",
            Self::TrailingFootSlipping { .. } => "trailing_foot_slipping",
            Self::LandingCornerSlipping { .. } => "landing_corner_slipping",
            Self::StandingFootLeftFlat { .. } => "standing_foot_left_flat",
            Self::StopTrailingFootLifts { .. } => "stop_trailing_foot_lifts",
            Self::NonFiniteTorque => "non_finite_torque",
            Self::Dynamics(_) => "dynamics",
        }
    }
}

impl fmt::Display for FailureKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::PullingContact { vertical } => {
                write!(f, "stance foot pulled: F^fz = {vertical:.2} N <= 0")
            }
            Self::Tipping {
                center_of_pressure,
                sole,
            } => write!(
                f,
                "tipping: centre of pressure {center_of_pressure:+.4} m outside the sole [{:+.4}, {:+.4}] m",
                sole[0], sole[1]
            ),
            Self::Slipping {
                horizontal,
                vertical,
                friction,
            } => write!(
                f,
                "slipping: |F^fx| = {:.2} N > μ F^fz = {:.2} N (μ = {friction})",
                horizontal.abs(),
                friction * vertical
            ),
            Self::Scuffing {
                heel_height,
                toe_height,
                swing_foot_ahead,
            } => write!(
                f,
                "scuffing: swing heel {heel_height:+.4} m, toe {toe_height:+.4} m, {swing_foot_ahead:+.4} m ahead of the stance foot"
            ),
            Self::HipTooLow { height } => write!(f, "hip too low: {height:.4} m"),
            Self::TorsoTooLow { height } => write!(f, "torso too low: {height:.4} m"),
            Self::KneeOutOfRange { knee, angle, range } => write!(
                f,
                "{knee} out of its range: {angle:+.4} rad outside [{:+.3}, {:+.3}]",
                range[0], range[1]
            ),
            Self::ImpactPulls { vertical_impulse } => write!(
                f,
                "impact would pull the landing foot: vertical impulse {vertical_impulse:.4} N·s"
            ),
            Self::ImpactOffSole {
                center_of_pressure,
                sole,
            } => write!(
                f,
                "impact off the sole: the impulse's centre of pressure {center_of_pressure:+.4} m outside the sole [{:+.4}, {:+.4}] m",
                sole[0], sole[1]
            ),
            Self::ImpactSlips {
                horizontal_impulse,
                vertical_impulse,
                friction,
            } => write!(
                f,
                "impact outside the friction cone: |Λx| = {:.4} N·s > μ Λz = {:.4} N·s (μ = {friction})",
                horizontal_impulse.abs(),
                friction * vertical_impulse
            ),
            Self::TrailingFootIntoGround { heel_toe_velocity } => write!(
                f,
                "after the impact the trailing foot moves into the ground: heel {:+.4} m/s, toe {:+.4} m/s",
                heel_toe_velocity[0], heel_toe_velocity[1]
            ),
            Self::TrailingFootTipping {
                center_of_pressure,
                sole,
            } => write!(
                f,
                "trailing foot tipping in double support: centre of pressure {center_of_pressure:+.4} m outside the sole [{:+.4}, {:+.4}] m",
                sole[0], sole[1]
            ),
            Self::TrailingFootSlipping {
                horizontal,
                vertical,
                friction,
            } => write!(
                f,
                "trailing foot slipping in double support: |F^x| = {:.4} > μ F^z = {:.4} (μ = {friction})",
                horizontal.abs(),
                friction * vertical
            ),
            Self::LandingCornerSlipping {
                horizontal,
                vertical,
                friction,
            } => write!(
                f,
                "landing foot slipping on the corner it struck: |F^x| = {:.4} N > μ F^z = {:.4} N (μ = {friction})",
                horizontal.abs(),
                friction * vertical
            ),
            Self::StandingFootLeftFlat { lifted_off } => write!(
                f,
                "standing, the second foot {}",
                if lifted_off {
                    "lifted off (its normal force reached zero)"
                } else {
                    "rolled onto its toe (its centre of pressure reached it)"
                }
            ),
            Self::StopTrailingFootLifts {
                vertical_impulse,
                load_impulse,
                heel_toe_velocity,
            } => write!(
                f,
                "the stopping landing would pull the old stance foot down: its normal impulse \
                 with both feet held is {vertical_impulse:+.4} N·s, its load over the impact \
                 gives {load_impulse:+.4} N·s (the landing alone lifts its heel at {:+.4} m/s, \
                 its toe at {:+.4} m/s)",
                heel_toe_velocity[0], heel_toe_velocity[1]
            ),
            Self::NonFiniteTorque => write!(f, "controller returned non-finite torques"),
            Self::Dynamics(e) => write!(f, "dynamics: {e}"),
        }
    }
}

impl From<DynamicsError> for FailureKind {
    fn from(e: DynamicsError) -> Self {
        Self::Dynamics(e)
    }
}

/// A failure: what, when, during which step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Failure {
    /// Time, s.
    pub t: f64,
    /// Steps completed before it.
    pub step: usize,
    /// What happened, with the numbers.
    pub kind: FailureKind,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t = {:.4} s, step {}: {}", self.t, self.step, self.kind)
    }
}

impl std::error::Error for Failure {}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The full duration (or step count) was simulated.
    Completed,
    /// The physics said the robot did not walk.
    Failed(Failure),
}
