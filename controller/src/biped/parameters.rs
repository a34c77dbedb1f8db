//! Physical parameters of a 7-link planar biped with flat feet, validated at construction.
//!
//! Owns the numbers and their ranges; [`super::model`] turns them into kinematics and
//! dynamics. The default is the published flat-foot data of AMBER3 (same lab, same joint
//! layout as AMBER2; `docs/conventions.md`), because AMBER2's own masses and lengths are not
//! published. Real AMBER2 numbers drop in by filling [`BipedParameters`] directly.

use crate::ParameterError;

/// A calf or thigh: a rigid link between two revolute joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegLink {
    /// Mass, kg.
    pub mass: f64,
    /// Joint-to-joint length, m.
    pub length: f64,
    /// Distance of the centre of mass from the link's lower joint (ankle for a calf,
    /// knee for a thigh), m.
    pub com_from_lower_joint: f64,
    /// Moment of inertia about the centre of mass, kg·m².
    pub inertia: f64,
}

/// A flat foot. Distances are in the foot's frame: forward along the sole, up from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Foot {
    /// Mass, kg.
    pub mass: f64,
    /// Toe distance ahead of the ankle, m (l_t of (4.29)).
    pub toe: f64,
    /// Heel distance behind the ankle, m (l_h of (4.29)).
    pub heel: f64,
    /// Height of the ankle axis above the sole, m.
    pub ankle_height: f64,
    /// Centre of mass ahead of the ankle, m.
    pub com_forward: f64,
    /// Centre of mass below the ankle, m.
    pub com_below_ankle: f64,
    /// Moment of inertia about the centre of mass, kg·m².
    pub inertia: f64,
}

/// The torso, hinged at the hip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torso {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass above the hip, m.
    pub com_above_hip: f64,
    /// Moment of inertia about the centre of mass, kg·m².
    pub inertia: f64,
}

/// Everything the model needs. Both legs are identical (the relabelling at impact swaps
/// them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BipedParameters {
    /// Each foot.
    pub foot: Foot,
    /// Each calf (shank).
    pub calf: LegLink,
    /// Each thigh.
    pub thigh: LegLink,
    /// The torso.
    pub torso: Torso,
    /// Gravitational acceleration, m/s² (positive; gravity points along −z).
    pub gravity: f64,
}

impl BipedParameters {
    /// AMBER3's published flat-foot data (KennethChao/Amber3_FlatFeet,
    /// dynamics_embedding/body_struct.yaml), the default stand-in for AMBER2. Total mass
    /// 28.181 kg, L_c = L_t = 0.4064 m.
    #[must_use]
    pub const fn amber3_flat_foot() -> Self {
        let leg_link = LegLink {
            mass: 3.86506,
            length: 0.4064,
            com_from_lower_joint: 0.21968,
            inertia: 0.0284252,
        };
        Self {
            foot: Foot {
                mass: 1.151,
                toe: 0.1524,
                heel: 0.0508,
                ankle_height: 0.0508,
                com_forward: 0.11451,
                com_below_ankle: 0.04393,
                inertia: 0.0089827,
            },
            calf: leg_link,
            thigh: leg_link,
            torso: Torso {
                mass: 10.41876,
                com_above_hip: 0.2511,
                inertia: 0.1475426,
            },
            gravity: 9.81,
        }
    }

    /// Total mass, kg.
    #[must_use]
    pub fn total_mass(&self) -> f64 {
        2.0 * (self.foot.mass + self.calf.mass + self.thigh.mass) + self.torso.mass
    }

    /// Checks every value: masses, lengths, inertias and gravity positive; offsets finite
    /// and non-negative; toe and heel not both zero.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let positive = ParameterError::require_positive;
        let non_negative = ParameterError::require_non_negative;
        positive("foot.mass", self.foot.mass)?;
        positive("foot.inertia", self.foot.inertia)?;
        positive("foot.toe", self.foot.toe)?;
        non_negative("foot.heel", self.foot.heel)?;
        non_negative("foot.ankle_height", self.foot.ankle_height)?;
        ParameterError::require_finite("foot.com_forward", self.foot.com_forward)?;
        ParameterError::require_finite("foot.com_below_ankle", self.foot.com_below_ankle)?;
        let links = [
            (
                &self.calf,
                [
                    "calf.mass",
                    "calf.length",
                    "calf.inertia",
                    "calf.com_from_lower_joint",
                ],
            ),
            (
                &self.thigh,
                [
                    "thigh.mass",
                    "thigh.length",
                    "thigh.inertia",
                    "thigh.com_from_lower_joint",
                ],
            ),
        ];
        for (link, [mass, length, inertia, com]) in links {
            positive(mass, link.mass)?;
            positive(length, link.length)?;
            positive(inertia, link.inertia)?;
            ParameterError::require_finite(com, link.com_from_lower_joint)?;
        }
        positive("torso.mass", self.torso.mass)?;
        positive("torso.inertia", self.torso.inertia)?;
        ParameterError::require_finite("torso.com_above_hip", self.torso.com_above_hip)?;
        positive("gravity", self.gravity)?;
        Ok(())
    }
}

impl Default for BipedParameters {
    fn default() -> Self {
        Self::amber3_flat_foot()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_model_is_valid_and_weighs_28_181_kg() {
        let p = BipedParameters::default();
        assert_eq!(p.validate(), Ok(()));
        assert!((p.total_mass() - 28.181).abs() < 1e-3, "{}", p.total_mass());
    }

    #[test]
    fn negative_mass_and_zero_length_are_named() {
        let mut p = BipedParameters::default();
        p.thigh.mass = -1.0;
        assert_eq!(p.validate().unwrap_err().name, "thigh.mass");
        let mut p = BipedParameters::default();
        p.calf.length = 0.0;
        assert_eq!(p.validate().unwrap_err().name, "calf.length");
        let p = BipedParameters {
            gravity: f64::NAN,
            ..BipedParameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "gravity");
    }
}
