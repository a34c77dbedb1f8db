//! The double-support dynamics as the standing QP sees them: both feet flat and held,
//! D q̈ + H = B u + J_sᵀF_s + J_wᵀF_w with J_s q̈ = 0 and J_w q̈ + J̇_w q̇ = 0 (the plant's
//! `double_support` module writes the same equations).
//!
//! Owns the held foot's elimination. For given torques and stance wrench z = (u, F_s) the
//! held foot's wrench is the one that keeps it still,
//!
//! ```text
//! F_w = G z + g,   (J_w D⁻¹J_wᵀ) F_w = −J̇_w q̇ − J_w (D⁻¹[B J_sᵀ] z − D⁻¹H),
//! ```
//!
//! so q̈ is an affine function of z alone and only the stance foot's three constraints are
//! left to the QP as equalities: the walking QP's shape (u, F and three equalities), which
//! lets one solver serve both controllers ([`super::layout`]). The single-support part
//! D⁻¹[B J_sᵀ] is the walking controller's [`InputDynamics`]: one factorisation of D serves
//! both, and D⁻¹J_wᵀ is D⁻¹ times the held foot's Jacobian.

use nalgebra::{ArrayStorage, Cholesky, SMatrix, SVector, Vector3};

use super::layout::variable;
use crate::biped::{
    BipedModel, ContactWrench, Coordinates, DOF, DynamicsError, Kinematics, SwingFootMotion,
    Torques, index,
};
use crate::walking::dynamics::InputDynamics;

/// Number of the QP's inputs z = (u, F_s): the walking QP's ū.
pub const INPUTS: usize = 9;

/// Coefficients of an affine function of z.
pub type InputRow = SVector<f64, INPUTS>;

/// The stance foot's constraints J_s q̈ = 0, the QP's equalities.
pub const CONSTRAINTS: usize = 3;

/// The held foot's wrench as the affine function of z that keeps the foot still.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldWrench {
    /// G = ∂F_w/∂z, rows (F^fx, F^fz, F^my).
    pub gain: SMatrix<f64, 3, INPUTS>,
    /// g: F_w at z = 0.
    pub offset: Vector3<f64>,
}

impl HeldWrench {
    /// F_w at `z`.
    #[must_use]
    pub fn at(&self, z: &InputRow) -> Vector3<f64> {
        self.gain * z + self.offset
    }
}

/// q̈ = gain · z + drift with the held foot held, the held foot's wrench, and its pose rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandingDynamics {
    /// q̈ = gain z + drift, the held foot's wrench following z (the gain's column j the
    /// acceleration per unit of z_j).
    pub motion: InputDynamics,
    /// The held foot's wrench and pose.
    pub held: HeldFoot,
}

/// The held foot's part of the double-support dynamics: its wrench as the affine function
/// of z that keeps it still, and its pose rows. Computed beside the q̈ = gain z + drift it
/// changes ([`Self::update`]), whose storage is the caller's (in the robot loop, the walking
/// controller's, lent for a standing tick).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldFoot {
    /// F_w = G z + g.
    pub wrench: HeldWrench,
    /// The held (swing) foot's pose, J_w and J̇_w q̇.
    pub pose: SwingFootMotion,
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
        let mut dynamics = Self {
            motion: InputDynamics::ZERO,
            held: HeldFoot::ZERO,
        };
        dynamics.held.update(&mut dynamics.motion, model, k)?;
        Ok(dynamics)
    }

    /// What the held feet do with `torques`: the stance wrench that keeps the stance foot
    /// still (the 3 × 3 system of [`constraint_rows`] for given u), the held foot's that
    /// keeps it still, and q̈.
    pub fn with_torques(&self, torques: &Torques) -> Result<HeldFeet, DynamicsError> {
        if !torques.iter().all(|u| u.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        let (rows, rhs) = constraint_rows(&self.motion);
        let torque_part = rows.fixed_columns::<6>(variable::TORQUES.start) * torques;
        let wrench_part = rows
            .fixed_columns::<CONSTRAINTS>(variable::STANCE_WRENCH.start)
            .into_owned();
        let schur = Cholesky::new(wrench_part).ok_or(DynamicsError::SingularInertia)?;
        let stance = schur.solve(&(rhs - torque_part));
        let mut z = InputRow::zeros();
        z.fixed_rows_mut::<6>(0).copy_from(torques);
        z.fixed_rows_mut::<CONSTRAINTS>(6).copy_from(&stance);
        Ok(HeldFeet {
            acceleration: self.motion.gain * z + self.motion.drift,
            stance: ContactWrench::from_constraint_order(&stance),
            held: ContactWrench::from_constraint_order(&self.held.wrench.at(&z)),
        })
    }
}

impl HeldFoot {
    /// All zero (not a model's): storage for [`Self::update`].
    pub const ZERO: Self = Self {
        wrench: HeldWrench {
            gain: SMatrix::from_array_storage(ArrayStorage([[0.0; 3]; INPUTS])),
            offset: Vector3::new(0.0, 0.0, 0.0),
        },
        pose: SwingFootMotion {
            pose: Vector3::new(0.0, 0.0, 0.0),
            jacobian: SMatrix::from_array_storage(ArrayStorage([[0.0; 3]; DOF])),
            bias: Vector3::new(0.0, 0.0, 0.0),
        },
    };

    /// The model at the tick's kinematics, in place: `motion` becomes q̈ = gain z + drift
    /// with the held foot held (its single-support part, D⁻¹[B J_sᵀ] and −D⁻¹H, computed
    /// there first) and `self` the held foot's wrench and pose. Out of line: the
    /// factorisations' temporaries take the stack only while it runs, not for the whole of
    /// the standing tick that calls it. On an error both are left partly written (the
    /// caller holds its torques).
    #[inline(never)]
    pub fn update(
        &mut self,
        motion: &mut InputDynamics,
        model: &BipedModel,
        k: &Kinematics,
    ) -> Result<(), DynamicsError> {
        motion.update(model, k)?;
        self.pose = model.swing_foot(k);
        let jacobian = &self.pose.jacobian;
        // D⁻¹J_wᵀ a column at a time (nalgebra's product is one), without D⁻¹ written out.
        let mut toward_held = SMatrix::<f64, DOF, 3>::zeros();
        for (mut column, row) in toward_held.column_iter_mut().zip(jacobian.row_iter()) {
            column.copy_from(&motion.inverse_inertia_times(&row.transpose()));
        }
        let schur = Cholesky::new(jacobian * toward_held).ok_or(DynamicsError::SingularInertia)?;
        // G = −(J_w D⁻¹J_wᵀ)⁻¹J_w·gain and g likewise, solved and negated where they lie
        // (`solve` is a copy solved in place, `-` a negation of each entry).
        self.wrench.gain = jacobian * motion.gain;
        schur.solve_mut(&mut self.wrench.gain);
        self.wrench.gain.neg_mut();
        self.wrench.offset = jacobian * motion.drift + self.pose.bias;
        schur.solve_mut(&mut self.wrench.offset);
        self.wrench.offset.neg_mut();
        // Plus D⁻¹J_wᵀ·(G, g), summed into place a column at a time (the same sums as
        // `a + b`, and nalgebra's product is a column at a time).
        for (mut column, g) in motion
            .gain
            .column_iter_mut()
            .zip(self.wrench.gain.column_iter())
        {
            column += toward_held * g;
        }
        motion.drift += toward_held * self.wrench.offset;
        Ok(())
    }
}

/// The equality rows in z: J_s q̈ = 0 is (gain z + drift) = 0 on the stance foot's
/// coordinates (p_x, p_z, θ_sf) of `motion` (the held foot held), one row per constraint.
#[must_use]
pub fn constraint_rows(
    motion: &InputDynamics,
) -> (SMatrix<f64, CONSTRAINTS, INPUTS>, SVector<f64, CONSTRAINTS>) {
    let mut rows = SMatrix::<f64, CONSTRAINTS, INPUTS>::zeros();
    let mut rhs = SVector::<f64, CONSTRAINTS>::zeros();
    for (r, coordinate) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
        rows.set_row(r, &motion.gain.row(coordinate));
        rhs[r] = -motion.drift[coordinate];
    }
    (rows, rhs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biped::BipedParameters;

    /// The dynamics computed in place are, bit for bit, the nalgebra expressions they
    /// replace: D⁻¹ written out, D⁻¹J_wᵀ, the held wrench, and gain + D⁻¹J_wᵀG.
    #[test]
    fn the_dynamics_computed_in_place_are_the_nalgebra_expressions_bit_for_bit() {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        for seed in 0..20u32 {
            let value =
                |i: usize, scale: f64| scale * (f64::from(seed) * 3.17 + i as f64 * 0.83).sin();
            let q = Coordinates::from_fn(|i, _| value(i, 0.5));
            let qd = Coordinates::from_fn(|i, _| value(i + 9, 1.5));
            let k = Kinematics::new(&q, &qd);
            let ours = StandingDynamics::new(&model, &k).unwrap();

            let single = InputDynamics::new(&model, &k).unwrap();
            let mut inverse = SMatrix::<f64, DOF, DOF>::zeros();
            single.write_inverse_inertia(&mut inverse);
            let held_foot = model.swing_foot(&k);
            let toward_held = inverse * held_foot.jacobian.transpose();
            let schur = Cholesky::new(held_foot.jacobian * toward_held).unwrap();
            let gain = -schur.solve(&(held_foot.jacobian * single.gain));
            let offset = -schur.solve(&(held_foot.jacobian * single.drift + held_foot.bias));
            let motion_gain = single.gain + toward_held * gain;
            let motion_drift = single.drift + toward_held * offset;
            let expected = [
                (ours.held.wrench.gain.as_slice(), gain.as_slice()),
                (ours.held.wrench.offset.as_slice(), offset.as_slice()),
                (ours.motion.gain.as_slice(), motion_gain.as_slice()),
                (ours.motion.drift.as_slice(), motion_drift.as_slice()),
            ];
            for (a, b) in expected {
                for (x, y) in a.iter().zip(b) {
                    assert_eq!(x.to_bits(), y.to_bits(), "seed {seed}");
                }
            }
        }
    }
}
