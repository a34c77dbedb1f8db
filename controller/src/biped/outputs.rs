//! The outputs the thesis controls and constrains, as functions of q with their Jacobians
//! (sections 3.3 and 4; `docs/conventions.md`, reading 1).
//!
//! Owns their definitions in extended coordinates. The thesis writes them for a flat
//! stance foot; here every angle is the absolute one (`docs/conventions.md`), so they stay exact
//! when θ_sf ≠ 0 and reduce to (4.3)–(4.7) when θ_sf = 0. The six linear outputs form one
//! vector y = C q in the order of [`output`], so that the relative-degree-one output and
//! the two groups of relative-degree-two outputs the CLFs own are contiguous slices:
//!
//! - δp_hip = −L_c φ_sc − L_t φ_st (4.3), the linearised hip position ahead of the ankle;
//! - θ_sk, θ_nsk, the knees;
//! - δm_nsl = −φ_nst + L_c/(L_c + L_t) θ_nsk (4.5 with E1), the linearised slope of the
//!   non-stance leg;
//! - θ_tor = φ_tor (4.6), θ_nsf = φ_nsf (4.7 with E1).
//!
//! Two nonlinear outputs complete the set: h_R, the height of the swing sole under the
//! ankle above the ground z = 0 (exact when the foot is flat; heel and toe are in
//! [`BipedModel::swing_heel_toe`]), and x_foot, the swing ankle ahead of the stance ankle.

use nalgebra::{SMatrix, SVector};

use super::model::{BipedModel, Coordinates, DOF, Kinematics, Link, index};

/// Number of linear outputs.
pub const OUTPUTS: usize = 6;

/// Positions of the linear outputs in [`OutputVector`], in the order of thesis (4.4).
pub mod output {
    /// δp_hip, whose rate is the relative-degree-one output y₁ (4.2).
    pub const HIP_POSITION: usize = 0;
    /// θ_sk.
    pub const STANCE_KNEE: usize = 1;
    /// θ_nsk.
    pub const SWING_KNEE: usize = 2;
    /// δm_nsl.
    pub const SWING_SLOPE: usize = 3;
    /// θ_tor.
    pub const TORSO: usize = 4;
    /// θ_nsf.
    pub const SWING_FOOT_ANGLE: usize = 5;
    /// The relative-degree-two outputs y₂ of (4.4): `RELATIVE_DEGREE_TWO.start..end`.
    pub const RELATIVE_DEGREE_TWO: core::ops::Range<usize> = 1..6;
}

/// The six linear outputs, in the order of [`output`].
pub type OutputVector = SVector<f64, OUTPUTS>;

/// The thesis's linear outputs y = C q for one model's leg lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkingOutputs {
    matrix: SMatrix<f64, OUTPUTS, DOF>,
}

impl WalkingOutputs {
    /// All zero: the storage of a controller not yet set up, never evaluated.
    pub(crate) const UNSET: Self = Self {
        matrix: SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; OUTPUTS]; DOF])),
    };

    /// The outputs for `model`'s leg lengths.
    #[must_use]
    pub fn new(model: &BipedModel) -> Self {
        let p = model.parameters();
        let (lc, lt) = (p.calf.length, p.thigh.length);
        let unit = |i: usize| {
            let mut row = [0.0; DOF];
            if let Some(entry) = row.get_mut(i) {
                *entry = 1.0;
            }
            row
        };
        let combine = |terms: &[(f64, [f64; DOF])]| {
            let mut row = [0.0; DOF];
            for (weight, r) in terms {
                for (o, v) in row.iter_mut().zip(r) {
                    *o += weight * v;
                }
            }
            row
        };
        let mut rows = [[0.0; DOF]; OUTPUTS];
        rows[output::HIP_POSITION] = combine(&[
            (-lc, Link::StanceCalf.angle_map()),
            (-lt, Link::StanceThigh.angle_map()),
        ]);
        rows[output::STANCE_KNEE] = unit(index::SK);
        rows[output::SWING_KNEE] = unit(index::NSK);
        rows[output::SWING_SLOPE] = combine(&[
            (-1.0, Link::SwingThigh.angle_map()),
            (lc / (lc + lt), unit(index::NSK)),
        ]);
        rows[output::TORSO] = Link::Torso.angle_map();
        rows[output::SWING_FOOT_ANGLE] = Link::SwingFoot.angle_map();
        Self {
            matrix: SMatrix::from_fn(|r, c| rows[r][c]),
        }
    }

    /// C, which is also the Jacobian ∂y/∂q (and ÿ = C q̈: the outputs are linear).
    #[must_use]
    pub fn matrix(&self) -> &SMatrix<f64, OUTPUTS, DOF> {
        &self.matrix
    }

    /// y(q) = C q.
    #[must_use]
    pub fn values(&self, q: &Coordinates) -> OutputVector {
        self.matrix * q
    }

    /// ẏ = C q̇.
    #[must_use]
    pub fn rates(&self, qd: &Coordinates) -> OutputVector {
        self.matrix * qd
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

impl OutputMotion {
    /// ẏ = (∂y/∂q) q̇.
    #[must_use]
    pub fn rate(&self, qd: &Coordinates) -> f64 {
        self.jacobian.dot(qd)
    }
}

impl BipedModel {
    /// h_R: swing sole height under the ankle (swing ankle z − ankle height), with its
    /// Jacobian and J̇q̇.
    #[must_use]
    pub fn swing_height(&self, k: &Kinematics) -> OutputMotion {
        let foot = self.swing_foot(k);
        OutputMotion {
            value: foot.pose.y - self.parameters().foot.ankle_height,
            jacobian: foot.jacobian.row(1).transpose(),
            bias: foot.bias.y,
        }
    }

    /// x_foot: swing ankle x − stance ankle x, with its Jacobian and J̇q̇.
    #[must_use]
    pub fn swing_foot_ahead(&self, k: &Kinematics) -> OutputMotion {
        let foot = self.swing_foot(k);
        let mut jacobian = foot.jacobian.row(0).transpose();
        jacobian[index::PX] -= 1.0;
        OutputMotion {
            value: foot.pose.x - k.q()[index::PX],
            jacobian,
            bias: foot.bias.x,
        }
    }
}
