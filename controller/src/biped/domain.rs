//! The model's domain: the configurations the single-support model describes. Outside it
//! the swing sole is in the ground or a knee is past its stop, so the model's dynamics,
//! and any torque computed from them, describe a robot that is not there.
//!
//! Owns the one check both sides use, each with its own limits and its own ground: the
//! controller holds its torques on a state outside the domain (a sensor glitch, or a robot
//! already falling), measuring the swing sole from the stance sole because it cannot see the
//! ground ahead; the host's plant ends a run there (scuffing, a knee out of range), measuring
//! from the terrain it simulates.

use core::fmt;

use nalgebra::Vector2;

use super::{Coordinates, index};
use crate::ParameterError;

/// Which knee.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Knee {
    /// Stance knee θ_sk.
    Stance,
    /// Non-stance knee θ_nsk.
    Swing,
}

impl fmt::Display for Knee {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Stance => "stance knee",
            Self::Swing => "swing knee",
        })
    }
}

/// How a configuration left the domain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DomainViolation {
    /// The swing heel or toe is deeper under the ground than the tolerance.
    SwingSoleBelowGround {
        /// Heel height above the ground under it, m.
        heel_height: f64,
        /// Toe height above the ground under it, m.
        toe_height: f64,
    },
    /// A knee is outside its range.
    KneeOutOfRange {
        /// Which one.
        knee: Knee,
        /// Its angle, rad.
        angle: f64,
        /// The range, rad.
        range: [f64; 2],
    },
}

impl fmt::Display for DomainViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SwingSoleBelowGround {
                heel_height,
                toe_height,
            } => write!(
                f,
                "swing sole under the ground (heel {heel_height:.4} m, toe {toe_height:.4} m)"
            ),
            Self::KneeOutOfRange { knee, angle, range } => write!(
                f,
                "{knee} at {angle:.4} rad, outside [{}, {}] rad",
                range[0], range[1]
            ),
        }
    }
}

impl core::error::Error for DomainViolation {}

/// The limits of the domain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Domain {
    /// How far the swing heel or toe may be under the ground, m: the round-off of a
    /// touchdown found by event location, and the give of a real sole.
    pub penetration_tolerance: f64,
    /// Knee range [lower, upper], rad (negative bends the knee backwards).
    pub knee_range: [f64; 2],
}

impl Domain {
    /// The plant's: a sole 1 mm in the ground is scuffing; knees in [−0.01, 2.4] rad
    /// (straight, with round-off, to nearly folded).
    pub const PHYSICAL: Self = Self {
        penetration_tolerance: 1e-3,
        knee_range: [-0.01, 2.4],
    };

    /// The controller's: the swing sole up to 2 cm below the stance sole (ground it cannot
    /// see may be that much lower: a step down), the knees as the plant's.
    pub const CONTROLLER: Self = Self {
        penetration_tolerance: 0.02,
        knee_range: [-0.01, 2.4],
    };

    /// The tolerance positive, the knee range finite and ordered.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive(
            "domain.penetration_tolerance",
            self.penetration_tolerance,
        )?;
        let [lower, upper] = self.knee_range;
        ParameterError::require(
            "domain.knee_range",
            upper,
            lower.is_finite() && upper.is_finite() && lower < upper,
            "finite with lower < upper",
        )
    }

    /// Whether `q`, with its swing sole's heel and toe at `swing_sole`, is inside the domain
    /// over the ground whose height at x is `ground(x)`. NaN counts as outside.
    pub fn check(
        &self,
        q: &Coordinates,
        swing_sole: &[Vector2<f64>; 2],
        ground: impl Fn(f64) -> f64,
    ) -> Result<(), DomainViolation> {
        let [lower, upper] = self.knee_range;
        for (knee, i) in [(Knee::Stance, index::SK), (Knee::Swing, index::NSK)] {
            let angle = q.get(i).copied().unwrap_or(f64::NAN);
            if !(angle >= lower && angle <= upper) {
                return Err(DomainViolation::KneeOutOfRange {
                    knee,
                    angle,
                    range: self.knee_range,
                });
            }
        }
        let [heel, toe] = swing_sole.map(|p| p.y - ground(p.x));
        let depth = -self.penetration_tolerance;
        if !(heel >= depth && toe >= depth) {
            return Err(DomainViolation::SwingSoleBelowGround {
                heel_height: heel,
                toe_height: toe,
            });
        }
        Ok(())
    }
}
