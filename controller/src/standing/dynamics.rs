//! The double-support dynamics as the standing QP sees them: both feet flat and held,
//! D q̈ + H = B u + J_sᵀF_s + J_wᵀF_w with J_s q̈ = 0 and J_w q̈ + J̇_w q̇ = 0 (the plant's
//! `double_support` module writes the same equations), q̈ an affine function of
//! ū = (u, F_s, F_w).
//!
//! Owns that map, the six constraint rows, and the solve of the constraints for given
//! torques (what the plant would do with them, which the tests compare with the plant's own
//! two-foot dynamics). The single-support part D⁻¹[B J_sᵀ] is the walking controller's
//! [`InputDynamics`]: one factorisation of D serves both, and D⁻¹J_wᵀ is D⁻¹ times the held
//! foot's Jacobian.

use nalgebra::{Cholesky, SMatrix, SVector, Vector3};

use super::layout::variable;
use crate::biped::{
    BipedModel, ContactWrench, Coordinates, DOF, DynamicsError, Kinematics, SwingFootMotion,
    Torques, index,
};
use crate::walking::dynamics::InputDynamics;

/// Number of the QP's inputs ū = (u, F_s, F_w).
pub const INPUTS: usize = 12;

/// Coefficients of an affine function of ū.
pub type InputRow = SVector<f64, INPUTS>;

/// The six constraints C q̈ + c = 0 of both feet held flat: C = [J_s; J_w], c = [0; J̇_w q̇].
pub const CONSTRAINTS: usize = 6;

/// q̈ = gain · ū + drift, with gain = D⁻¹[B J_sᵀ J_wᵀ] and drift = −D⁻¹H, and the held
/// foot's pose rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandingDynamics {
    /// ∂q̈/∂ū: column j is the acceleration per unit of ū_j.
    pub gain: SMatrix<f64, DOF, INPUTS>,
    /// q̈ at ū = 0.
    pub drift: Coordinates,
    /// The held (swing) foot's pose, J_w and J̇_w q̇.
    pub held_foot: SwingFootMotion,
}

/// q̈ and both feet's wrenches for given torques, both feet held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldFeet {
    /// q̈ (zero on the stance foot's rows, to round-off).
    pub acceleration: Coordinates,
    /// The ground's wrench on the stance foot, at its ankle.
    pub stance: ContactWrench,
    /// The ground's wrench on the held foot, at its ankle.
    pub held: ContactWrench,
}

impl StandingDynamics {
    /// From the model at the tick's kinematics.
    pub fn new(model: &BipedModel, k: &Kinematics) -> Result<Self, DynamicsError> {
        let single = InputDynamics::new(model, k)?;
        let mut inverse = SMatrix::<f64, DOF, DOF>::zeros();
        single.write_inverse_inertia(&mut inverse);
        let held_foot = model.swing_foot(k);
        let mut gain = SMatrix::<f64, DOF, INPUTS>::zeros();
        gain.fixed_columns_mut::<9>(0).copy_from(&single.gain);
        gain.fixed_columns_mut::<3>(variable::HELD_WRENCH.start)
            .copy_from(&(inverse * held_foot.jacobian.transpose()));
        Ok(Self {
            gain,
            drift: single.drift,
            held_foot,
        })
    }

    /// C = [J_s; J_w] and c = [0; J̇_w q̇] of C q̈ + c = 0.
    #[must_use]
    pub fn constraints(&self) -> (SMatrix<f64, CONSTRAINTS, DOF>, SVector<f64, CONSTRAINTS>) {
        let mut c = SMatrix::<f64, CONSTRAINTS, DOF>::zeros();
        for (row, coordinate) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
            c[(row, coordinate)] = 1.0;
        }
        c.fixed_rows_mut::<3>(3).copy_from(&self.held_foot.jacobian);
        let mut bias = SVector::<f64, CONSTRAINTS>::zeros();
        bias.fixed_rows_mut::<3>(3).copy_from(&self.held_foot.bias);
        (c, bias)
    }

    /// The constraint rows in ū: (C·gain) ū = −(C·drift + c), one row per constraint.
    #[must_use]
    pub fn constraint_rows(
        &self,
    ) -> (SMatrix<f64, CONSTRAINTS, INPUTS>, SVector<f64, CONSTRAINTS>) {
        let (c, bias) = self.constraints();
        (c * self.gain, -(c * self.drift + bias))
    }

    /// What the held feet do with `torques`: the wrenches (F_s, F_w) that keep both feet
    /// still, from the 6 × 6 system C D⁻¹Cᵀ F = −c − C(D⁻¹Bu − D⁻¹H), and q̈.
    pub fn with_torques(&self, torques: &Torques) -> Result<HeldFeet, DynamicsError> {
        if !torques.iter().all(|u| u.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        let (rows, rhs) = self.constraint_rows();
        let torque_part = rows.fixed_columns::<6>(variable::TORQUES.start) * torques;
        let wrench_part = rows
            .fixed_columns::<CONSTRAINTS>(variable::STANCE_WRENCH.start)
            .into_owned();
        let schur = Cholesky::new(wrench_part).ok_or(DynamicsError::SingularInertia)?;
        let wrenches = schur.solve(&(rhs - torque_part));
        let mut inputs = InputRow::zeros();
        inputs.fixed_rows_mut::<6>(0).copy_from(torques);
        inputs.fixed_rows_mut::<CONSTRAINTS>(6).copy_from(&wrenches);
        let wrench = |i: usize| {
            ContactWrench::from_constraint_order(&Vector3::from_fn(|r, _| wrenches[i + r]))
        };
        Ok(HeldFeet {
            acceleration: self.gain * inputs + self.drift,
            stance: wrench(0),
            held: wrench(3),
        })
    }
}
