//! Stacks the tick's pieces into the CLF-CBF-QP (4.37) on the layout of [`super::layout`].
//! Each function fills its own rows and nothing else, so the assembler is only the list
//! of them.
//!
//! The cost δᵀpδ + ūᵀĀᵀĀū + 2L_fᵀĀū is |Āū + L_f|² + δᵀpδ up to a constant: the smallest
//! output acceleration μ that meets the CLF conditions (the min-norm controller of (4.24)),
//! written as ½xᵀHx + fᵀx with H = 2 blkdiag(ĀᵀĀ, p), f = (2ĀᵀL_f, 0).

use nalgebra::SMatrix;

use super::barriers::BarrierRow;
use super::dynamics::{INPUTS, InputDynamics};
use super::layout::{self, WalkingQp, equality, row, variable};
use super::parameters::ContactParameters;
use super::tracking::{ClfConditions, OutputErrors};
use crate::biped::{Foot, OUTPUTS, OutputVector};

/// μ = Āū + L_f: the outputs' accelerations (ẏ₁, ÿ₂) in ū.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputDynamics {
    /// Ā.
    pub gain: SMatrix<f64, OUTPUTS, INPUTS>,
    /// L_f.
    pub drift: OutputVector,
}

impl OutputDynamics {
    /// Ā = (∂μ/∂q̈)(∂q̈/∂ū), L_f = (∂μ/∂q̈)q̈(0) + the τ̇² terms.
    #[must_use]
    pub fn new(errors: &OutputErrors, dynamics: &InputDynamics) -> Self {
        Self {
            gain: errors.acceleration_map * dynamics.gain,
            drift: errors.acceleration_map * dynamics.drift + errors.acceleration_drift,
        }
    }
}

/// H = 2 blkdiag(ĀᵀĀ, p) and f = (2ĀᵀL_f, 0).
pub fn cost(problem: &mut WalkingQp, outputs: &OutputDynamics, relaxation_weight: &[f64; 3]) {
    write_gram(problem, &outputs.gain);
    let linear = outputs.gain.tr_mul(&outputs.drift) * 2.0;
    for (i, f) in problem.linear.iter_mut().enumerate() {
        *f = if i < INPUTS { linear[i] } else { 0.0 };
    }
    for (k, weight) in variable::RELAXATIONS.zip(relaxation_weight) {
        if let Some(entry) = problem.hessian.get_mut(k).and_then(|r| r.get_mut(k)) {
            *entry = 2.0 * weight;
        }
    }
}

/// H = 2AᵀA on the inputs' rows and columns and zero elsewhere (both QPs' cost; the
/// standing one's `A` has the posture outputs' rows). Each entry is 2 (column i · column j),
/// bit for bit nalgebra's `a.tr_mul(&a) * 2.0` (whose product takes those dot products), and
/// no 9 × 9 product is on the tick's stack.
pub(crate) fn write_gram<const R: usize>(problem: &mut WalkingQp, a: &SMatrix<f64, R, INPUTS>) {
    for (i, h_row) in problem.hessian.iter_mut().enumerate() {
        h_row.fill(0.0);
        if i < INPUTS {
            let column = a.column(i);
            for (j, entry) in h_row.iter_mut().take(INPUTS).enumerate() {
                *entry = column.dot(&a.column(j)) * 2.0;
            }
        }
    }
}

/// J_h q̈ = 0: the stance foot (p_x, p_z, θ_sf) does not accelerate (J̇_h = 0).
pub fn contact_equalities(problem: &mut WalkingQp, dynamics: &InputDynamics) {
    for (e, (a, b)) in problem
        .eq_matrix
        .iter_mut()
        .zip(problem.eq_rhs.iter_mut())
        .enumerate()
        .take(equality::CONTACT.end)
    {
        a.fill(0.0);
        for (j, entry) in a.iter_mut().take(INPUTS).enumerate() {
            *entry = dynamics.gain[(e, j)];
        }
        *b = -dynamics.drift[e];
    }
}

/// CLF_i: ψ_{i,0} + ψ_{i,1}ᵀ(Āū + L_f) ≤ δ_i.
pub fn clf_rows(problem: &mut WalkingQp, conditions: &ClfConditions, outputs: &OutputDynamics) {
    for ((r, (psi0, psi1)), relaxation) in
        row::CLF.zip(conditions.rows()).zip(variable::RELAXATIONS)
    {
        let coefficients = outputs.gain.tr_mul(&psi1);
        let rhs = -psi0 - psi1.dot(&outputs.drift);
        if let (Some(a), Some(b)) = (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r)) {
            a.fill(0.0);
            for (entry, c) in a.iter_mut().zip(coefficients.iter()) {
                *entry = *c;
            }
            if let Some(entry) = a.get_mut(relaxation) {
                *entry = -1.0;
            }
            *b = rhs;
        }
    }
}

/// |u_j| ≤ u_max, or the inert rows when there is no bound.
pub fn torque_rows(problem: &mut WalkingQp, limit: Option<f64>) {
    for (r, joint, sign) in layout::torque_bound_rows() {
        match limit {
            Some(u_max) => {
                if let (Some(a), Some(b)) =
                    (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r))
                {
                    a.fill(0.0);
                    if let Some(entry) = a.get_mut(joint) {
                        *entry = sign;
                    }
                    *b = u_max;
                }
            }
            None => layout::disable_row(problem, r),
        }
    }
}

/// The centre of pressure x_cop = (F^my − a F^fx)/F^fz inside [−l_h + m, l_t − m], and
/// |F^fx| ≤ μ_k F^fz (thesis (4.29), (4.30), with the exact centre of pressure of
/// `docs/conventions.md`).
pub fn contact_rows(problem: &mut WalkingQp, contact: &ContactParameters, foot: &Foot) {
    let rows = sole_rows(
        contact,
        foot,
        [
            row::COP_TOE,
            row::COP_HEEL,
            row::FRICTION_FORWARD,
            row::FRICTION_BACKWARD,
        ],
        [variable::FORCE_X, variable::FORCE_Z, variable::MOMENT],
    );
    for (r, entries) in rows {
        if let (Some(coefficients), Some(b)) =
            (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r))
        {
            coefficients.fill(0.0);
            for (column, value) in entries {
                if let Some(entry) = coefficients.get_mut(column) {
                    *entry = value;
                }
            }
            *b = 0.0;
        }
    }
}

/// One flat foot's centre-of-pressure and friction rows, each Σ value · x_column ≤ 0:
/// the moment form of −l_h + m ≤ (F^my − a F^fx)/F^fz ≤ l_t − m, and ±F^fx ≤ μ_k F^fz, in
/// `rows` (toe, heel, friction forward, friction backward) of a QP whose foot wrench
/// (F^fx, F^fz, F^my) is in `columns`. The walking QP's stance foot and the standing QP's
/// two feet take their rows from here.
// Always inlined: the walking tick's rows are then the constants they were before this
// function existed, and the firmware's image is unchanged.
#[inline(always)]
#[must_use]
pub(crate) fn sole_rows(
    contact: &ContactParameters,
    foot: &Foot,
    rows: [usize; 4],
    columns: [usize; 3],
) -> [(usize, [(usize, f64); 3]); 4] {
    let [fx, fz, my] = columns;
    let [toe_row, heel_row, forward_row, backward_row] = rows;
    let a = foot.ankle_height;
    let toe = foot.toe - contact.cop_margin;
    let heel = foot.heel - contact.cop_margin;
    let mu = contact.friction;
    [
        (toe_row, [(my, 1.0), (fx, -a), (fz, -toe)]),
        (heel_row, [(my, -1.0), (fx, a), (fz, -heel)]),
        (forward_row, [(fx, 1.0), (fz, -mu), (my, 0.0)]),
        (backward_row, [(fx, -1.0), (fz, -mu), (my, 0.0)]),
    ]
}

/// CBF1–CBF5 in their rows; a barrier without a row (`None`: off in this mode, or outside
/// its safe set) gets the inert row.
pub fn barrier_rows(problem: &mut WalkingQp, rows: &[Option<BarrierRow>; 5]) {
    for (r, barrier) in row::CBF.zip(rows) {
        match barrier {
            Some(barrier) => {
                if let (Some(a), Some(b)) =
                    (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r))
                {
                    a.fill(0.0);
                    for (entry, c) in a.iter_mut().zip(barrier.row.iter()) {
                        *entry = *c;
                    }
                    *b = barrier.bound;
                }
            }
            None => layout::disable_row(problem, r),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cost's H is, entry for entry and bit for bit, nalgebra's `a.tr_mul(&a) * 2.0` on
    /// the inputs' block, zero elsewhere.
    #[test]
    fn the_gram_written_in_place_is_nalgebras_bit_for_bit() {
        let a = SMatrix::<f64, OUTPUTS, INPUTS>::from_fn(|i, j| {
            ((i * 5 + j * 11) as f64 * 0.37).sin() * 10f64.powi((i + j) as i32 % 5 - 2)
        });
        let mut problem = WalkingQp::zeroed();
        problem.hessian = [[f64::NAN; layout::VARIABLES]; layout::VARIABLES];
        write_gram(&mut problem, &a);
        let expected = a.tr_mul(&a) * 2.0;
        for (i, row) in problem.hessian.iter().enumerate() {
            for (j, entry) in row.iter().enumerate() {
                let want = if i < INPUTS && j < INPUTS {
                    expected[(i, j)]
                } else {
                    0.0
                };
                assert_eq!(entry.to_bits(), want.to_bits(), "({i}, {j})");
            }
        }
    }
}
