//! The outputs the thesis controls and constrains, as plain functions of q with their
//! Jacobians (sections 3.3 and 4; SPEC E1).
//!
//! Owns their definitions in extended coordinates. The thesis writes them for a flat
//! stance foot; here every angle is the absolute one (SPEC section 3), so they stay exact
//! when θ_sf ≠ 0 and reduce to (4.3)–(4.7) when θ_sf = 0:
//!
//! - δp_hip = −L_c φ_sc − L_t φ_st (4.3), the linearised hip position ahead of the ankle;
//! - δm_nsl = −φ_nst + L_c/(L_c + L_t) θ_nsk (4.5 with E1), the linearised slope of the
//!   non-stance leg;
//! - θ_tor = φ_tor (4.6), θ_nsf = φ_nsf (4.7 with E1);
//! - h_R = z of the swing ankle − ankle height: the height of the swing sole under the
//!   ankle above the ground z = 0 (exact when the foot is flat; heel and toe are in
//!   [`super::model::BipedModel::swing_heel_toe`]);
//! - x_foot = x of the swing ankle − p_x, the swing foot ahead of the stance foot.

use nalgebra::SVector;

use super::model::{BipedModel, Coordinates, DOF, Link, angle_map, index};

/// An output that is linear in q: y = cᵀq.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearOutput {
    /// c, which is also the Jacobian ∂y/∂q.
    pub coefficients: SVector<f64, DOF>,
}

impl LinearOutput {
    fn from_row(row: [f64; DOF]) -> Self {
        Self {
            coefficients: SVector::from_row_slice(&row),
        }
    }

    /// y(q).
    #[must_use]
    pub fn value(&self, q: &Coordinates) -> f64 {
        self.coefficients.dot(q)
    }

    /// ẏ = cᵀq̇.
    #[must_use]
    pub fn rate(&self, qd: &Coordinates) -> f64 {
        self.coefficients.dot(qd)
    }
}

/// An output with its value, Jacobian and J̇q̇ at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputMotion {
    /// y.
    pub value: f64,
    /// ∂y/∂q (as a column).
    pub jacobian: SVector<f64, DOF>,
    /// d/dt(∂y/∂q) q̇, so ÿ = jacobianᵀq̈ + bias.
    pub bias: f64,
}

/// The thesis's linear outputs for one model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkingOutputs {
    /// δp_hip.
    pub hip_position: LinearOutput,
    /// δm_nsl.
    pub swing_leg_slope: LinearOutput,
    /// θ_sk.
    pub stance_knee: LinearOutput,
    /// θ_nsk.
    pub swing_knee: LinearOutput,
    /// θ_tor.
    pub torso: LinearOutput,
    /// θ_nsf.
    pub swing_foot_angle: LinearOutput,
}

impl WalkingOutputs {
    /// The outputs for `model`'s leg lengths.
    #[must_use]
    pub fn new(model: &BipedModel) -> Self {
        let p = model.parameters();
        let (lc, lt) = (p.calf.length, p.thigh.length);
        let combine = |terms: &[(f64, [f64; DOF])]| {
            let mut row = [0.0; DOF];
            for (weight, r) in terms {
                for (o, v) in row.iter_mut().zip(r) {
                    *o += weight * v;
                }
            }
            LinearOutput::from_row(row)
        };
        let unit = |i: usize| {
            let mut row = [0.0; DOF];
            row[i] = 1.0;
            row
        };
        Self {
            hip_position: combine(&[
                (-lc, angle_map(Link::StanceCalf)),
                (-lt, angle_map(Link::StanceThigh)),
            ]),
            swing_leg_slope: combine(&[
                (-1.0, angle_map(Link::SwingThigh)),
                (lc / (lc + lt), unit(index::NSK)),
            ]),
            stance_knee: combine(&[(1.0, unit(index::SK))]),
            swing_knee: combine(&[(1.0, unit(index::NSK))]),
            torso: combine(&[(1.0, angle_map(Link::Torso))]),
            swing_foot_angle: combine(&[(1.0, angle_map(Link::SwingFoot))]),
        }
    }
}

impl BipedModel {
    /// h_R: swing sole height under the ankle (swing ankle z − ankle height), with its
    /// Jacobian and J̇q̇.
    #[must_use]
    pub fn swing_height(&self, q: &Coordinates, qd: &Coordinates) -> OutputMotion {
        let foot = self.swing_foot(q, qd);
        OutputMotion {
            value: foot.pose.y - self.parameters().foot.ankle_height,
            jacobian: foot.jacobian.row(1).transpose(),
            bias: foot.bias.y,
        }
    }

    /// x_foot: swing ankle x − stance ankle x, with its Jacobian and J̇q̇.
    #[must_use]
    pub fn swing_foot_ahead(&self, q: &Coordinates, qd: &Coordinates) -> OutputMotion {
        let foot = self.swing_foot(q, qd);
        let mut jacobian = foot.jacobian.row(0).transpose();
        jacobian[index::PX] -= 1.0;
        OutputMotion {
            value: foot.pose.x - q[index::PX],
            jacobian,
            bias: foot.bias.x,
        }
    }
}
