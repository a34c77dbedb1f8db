//! The tick's dynamics as the QP sees them: the joint accelerations as an affine function
//! of the QP's inputs ū = (u, F), from D q̈ + H = B u + J_hᵀF (thesis (4.31)).
//!
//! Owns that map and its use: any quantity whose second derivative is g·q̈ + b becomes an
//! affine function of ū through [`InputDynamics::affine`], which is how every CLF and CBF
//! row and the contact equalities are built.

use nalgebra::{ArrayStorage, SMatrix, SVector, SimdComplexField};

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
        let mut eom = model.equations_of_motion(k);
        let factor = &mut eom.mass_matrix;
        if !factor_in_place(factor) {
            return Err(DynamicsError::SingularInertia);
        }
        // D⁻¹ with its columns reordered is D⁻¹ times the identity with its columns
        // reordered: solved in place, column by column as nalgebra's inverse is, so each
        // column has the inverse's bits, and no 9 × 9 inverse on the tick's stack.
        self.gain.fill(0.0);
        for (column, coordinate) in input_coordinates() {
            if let Some(entry) = self.gain.get_mut((coordinate, column)) {
                *entry = 1.0;
            }
        }
        // nalgebra's `Cholesky::solve_mut`: L then Lᴴ, on the factor's lower triangle.
        factor.solve_lower_triangular_unchecked_mut(&mut self.gain);
        factor.ad_solve_lower_triangular_unchecked_mut(&mut self.gain);
        self.drift = -self.inverse_inertia_times(&eom.bias_forces);
        Ok(())
    }

    /// D⁻¹v, bit for bit nalgebra's `inverse * v` (which takes D⁻¹'s columns in the
    /// coordinates' order: the first times its coefficient, then each next one added), from
    /// the gain's columns, so that no 9 × 9 inverse need be written out.
    #[must_use]
    pub fn inverse_inertia_times(&self, v: &Coordinates) -> Coordinates {
        // Entry by entry (a column view times a scalar would go through nalgebra's
        // iterator-built matrix, whose length check is a panic the image must not link).
        let mut product = Coordinates::zeros();
        for (coordinate, &coefficient) in v.iter().enumerate() {
            let column = self.gain.column(input_of(coordinate));
            for (p, g) in product.iter_mut().zip(column.iter()) {
                *p = match coordinate {
                    0 => g * coefficient,
                    _ => *p + g * coefficient,
                };
            }
        }
        product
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

/// (input, coordinate) pairs: the input ū_input acts on the coordinate's row of D q̈
/// (B̄ places u on the joints' rows and F on the stance foot's).
fn input_coordinates() -> impl Iterator<Item = (usize, usize)> {
    variable::TORQUES
        .zip(index::JOINT_START..DOF)
        .chain(variable::WRENCH.zip(0..index::JOINT_START))
}

/// The input acting on `coordinate`'s row ([`input_coordinates`]).
fn input_of(coordinate: usize) -> usize {
    match coordinate {
        c if c < index::JOINT_START => variable::WRENCH.start + c,
        c => variable::TORQUES.start + (c - index::JOINT_START),
    }
}

/// Factors `d` where it lies into its Cholesky factor L (the lower triangle; the upper is
/// left as it was), the operations of nalgebra's `Cholesky::new_unchecked` in its order, so
/// the factor has the bits nalgebra's would; `false` where `Cholesky::new` would return
/// `None` (a pivot zero, negative or NaN leaves its square root not above zero). In place,
/// because nalgebra's factorisation takes the matrix by value, and its moves kept three more
/// 9 × 9 copies on the tick's stack.
fn factor_in_place(d: &mut SMatrix<f64, DOF, DOF>) -> bool {
    for j in 0..DOF {
        for k in 0..j {
            let factor = -d.get((j, k)).copied().unwrap_or(f64::NAN);
            let (mut col_j, col_k) = d.columns_range_pair_mut(j, k);
            let mut col_j = col_j.rows_range_mut(j..);
            let col_k = col_k.rows_range(j..);
            col_j.axpy(factor, &col_k, 1.0);
        }
        let Some(pivot) = d.get_mut((j, j)) else {
            return false;
        };
        let denominator = pivot.simd_sqrt();
        *pivot = denominator;
        let mut column = d.view_range_mut(j + 1.., j);
        column /= denominator;
    }
    d.diagonal().iter().all(|&pivot| pivot > 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biped::{BipedParameters, Coordinates};
    use nalgebra::Cholesky;

    /// The gain and drift solved in place are, bit for bit, D⁻¹ (nalgebra's inverse) with
    /// its columns reordered and −(D⁻¹H) (nalgebra's product), as the tick computed them.
    #[test]
    fn the_dynamics_solved_in_place_are_nalgebras_bit_for_bit() {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        for seed in 0..20u32 {
            let value = |i: usize, scale: f64| {
                let x = (f64::from(seed) * 7.31 + i as f64 * 1.97).sin();
                x * scale
            };
            let q = Coordinates::from_fn(|i, _| value(i, 0.6));
            let qd = Coordinates::from_fn(|i, _| value(i + 9, 2.0));
            let k = Kinematics::new(&q, &qd);
            let ours = InputDynamics::new(&model, &k).unwrap();

            let eom = model.equations_of_motion(&k);
            let inverse = Cholesky::new(eom.mass_matrix).unwrap().inverse();
            let mut from_inverse = SMatrix::<f64, DOF, DOF>::zeros();
            ours.write_inverse_inertia(&mut from_inverse);
            let drift = -(inverse * eom.bias_forces);
            for (a, b) in from_inverse.iter().zip(inverse.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "seed {seed}");
            }
            for (a, b) in ours.drift.iter().zip(drift.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "seed {seed}");
            }
        }
    }

    /// The factor in place is nalgebra's, bit for bit, and it refuses what nalgebra
    /// refuses: a zero, negative or NaN pivot, first or later.
    #[test]
    fn the_factor_in_place_is_nalgebras_and_refuses_what_it_refuses() {
        let a = SMatrix::<f64, DOF, DOF>::from_fn(|i, j| ((i * 7 + j * 3) as f64).sin());
        let spd = a * a.transpose() + SMatrix::identity() * 0.1;
        let mut ours = spd;
        assert!(factor_in_place(&mut ours));
        let theirs = Cholesky::new(spd).unwrap();
        for (x, y) in ours.lower_triangle().iter().zip(theirs.l().iter()) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
        for (pivot, value) in [(0, -1.0), (4, 0.0), (8, f64::NAN), (8, -1e-3)] {
            let mut bad = SMatrix::<f64, DOF, DOF>::identity();
            bad[(pivot, pivot)] = value;
            assert!(Cholesky::new(bad).is_none());
            assert!(!factor_in_place(&mut bad), "pivot {pivot} = {value}");
        }
    }
}
