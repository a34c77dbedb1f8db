//! The tick's dynamics as the QP sees them: the joint accelerations as an affine function
//! of the QP's inputs ū = (u, F), from D q̈ + H = B u + J_hᵀF (thesis (4.31)).
//!
//! Owns that map and its use: any quantity whose second derivative is g·q̈ + b becomes an
//! affine function of ū through [`InputDynamics::affine`], which is how every CLF and CBF
//! row and the contact equalities are built.

use nalgebra::{ArrayStorage, Cholesky, SMatrix, SVector};

use super::layout::variable;
use crate::biped::{BipedModel, Coordinates, DOF, DynamicsError, Kinematics, index};

/// Number of the QP's inputs ū = (u, F).
pub const INPUTS: usize = 9;

/// Coefficients of an affine function of ū.
pub type InputRow = SVector<f64, INPUTS>;

/// q̈ = gain · ū + drift, with gain = D⁻¹B̄ and drift = −D⁻¹H.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputDynamics {
    /// ∂q̈/∂ū: column j is the acceleration per unit of ū_j.
    pub gain: SMatrix<f64, DOF, INPUTS>,
    /// q̈ at ū = 0.
    pub drift: Coordinates,
}

/// g·q̈ + b written in ū: rowᵀū + constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine {
    /// Coefficients on ū.
    pub row: InputRow,
    /// The part that does not depend on ū.
    pub constant: f64,
}

impl InputDynamics {
    /// All zero (not a model's): a placeholder, for a `const` of a struct that holds one.
    pub const ZERO: Self = Self {
        gain: SMatrix::from_array_storage(ArrayStorage([[0.0; DOF]; INPUTS])),
        drift: Coordinates::from_array_storage(ArrayStorage([[0.0; DOF]; 1])),
    };

    /// From the model at the tick's kinematics. B̄ = [B J_hᵀ] only places u on the joint
    /// rows and F on the stance-foot rows, so D⁻¹B̄ is D⁻¹ with its columns reordered.
    pub fn new(model: &BipedModel, k: &Kinematics) -> Result<Self, DynamicsError> {
        let mut dynamics = Self::ZERO;
        dynamics.update(model, k)?;
        Ok(dynamics)
    }

    /// [`Self::new`] where `self` lies (the walking controller keeps its tick's in its
    /// state, off the stack); on an error `self` is unchanged.
    pub fn update(&mut self, model: &BipedModel, k: &Kinematics) -> Result<(), DynamicsError> {
        if !k.is_finite() {
            return Err(DynamicsError::NonFinite);
        }
        let eom = model.equations_of_motion(k);
        let cholesky = positive_definite_cholesky(eom.mass_matrix)?;
        let mut inverse = SMatrix::<f64, DOF, DOF>::identity();
        cholesky.solve_mut(&mut inverse);
        for (j, column) in variable::TORQUES.enumerate() {
            self.gain
                .set_column(column, &inverse.column(index::JOINT_START + j));
        }
        for (i, column) in variable::WRENCH.enumerate() {
            self.gain.set_column(column, &inverse.column(i));
        }
        self.drift = -(inverse * eom.bias_forces);
        Ok(())
    }

    /// Writes D⁻¹ into `inverse`: the gain's columns put back in the coordinates' order
    /// (each column the same bits as the inverse the gain was built from).
    pub fn write_inverse_inertia(&self, inverse: &mut SMatrix<f64, DOF, DOF>) {
        for (j, column) in variable::TORQUES.enumerate() {
            inverse.set_column(index::JOINT_START + j, &self.gain.column(column));
        }
        for (i, column) in variable::WRENCH.enumerate() {
            inverse.set_column(i, &self.gain.column(column));
        }
    }

    /// g·q̈ + b as an affine function of ū.
    #[must_use]
    pub fn affine(&self, g: &Coordinates, b: f64) -> Affine {
        Affine {
            row: self.gain.tr_mul(g),
            constant: g.dot(&self.drift) + b,
        }
    }
}

/// nalgebra's `Cholesky::new(d)` without the `Option` it returns, whose moves kept three
/// more 9 × 9 copies on the tick's stack: `new_unchecked` does the same arithmetic, and where
/// `new` would return `None` (a pivot zero, negative or NaN) it leaves that pivot's square
/// root not above zero, which is how it is found here.
fn positive_definite_cholesky(
    d: SMatrix<f64, DOF, DOF>,
) -> Result<Cholesky<f64, nalgebra::Const<DOF>>, DynamicsError> {
    let cholesky = Cholesky::new_unchecked(d);
    match cholesky
        .l_dirty()
        .diagonal()
        .iter()
        .all(|&pivot| pivot > 0.0)
    {
        true => Ok(cholesky),
        false => Err(DynamicsError::SingularInertia),
    }
}
