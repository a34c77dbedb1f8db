//! Stacks the tick's pieces into the standing QP on the layout of [`super::layout`]. Each
//! function fills its own rows and nothing else, so the assembler is only the list of them.
//!
//! The cost |Az + L_f|² + w|u|² + pδ² (up to a constant): the smallest posture acceleration
//! μ = ÿ that meets the CLF condition (the min-norm controller, as the walking QP's), with
//! the least torque choosing among the internal forces μ does not see; as ½xᵀHx + fᵀx,
//! H = 2 blkdiag(AᵀA + w I₆ on u, p, ½ I₂ on the unused), f = (2AᵀL_f, 0).

use nalgebra::{SMatrix, Vector3};

use super::dynamics::{HeldWrench, INPUTS, constraint_rows};
use super::layout::{self, FootRows, StandingQp, equality, row, variable};
use super::posture::{POSTURE_OUTPUTS, PostureMotion};
use crate::biped::Foot;
use crate::clf::ClfCondition;
use crate::walking::ContactParameters;
use crate::walking::assemble::{sole_rows, write_gram};
use crate::walking::dynamics::InputDynamics;

/// μ = Az + L_f: the posture outputs' accelerations in z = (u, F_s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PostureDynamics {
    /// A = J_y · ∂q̈/∂z.
    pub gain: SMatrix<f64, POSTURE_OUTPUTS, INPUTS>,
    /// L_f = J_y q̈(0) + J̇_y q̇.
    pub drift: Vector3<f64>,
}

impl PostureDynamics {
    /// From the outputs' motion and the dynamics at the same state.
    #[must_use]
    pub fn new(posture: &PostureMotion, motion: &InputDynamics) -> Self {
        Self {
            gain: posture.jacobian * motion.gain,
            drift: posture.jacobian * motion.drift + posture.bias,
        }
    }
}

/// H = 2 blkdiag(AᵀA + w I on u, p, ½ I₂) and f = (2AᵀL_f, 0). The unused variables' unit
/// weight, with no row on them, keeps H̄ definite and puts them at zero.
pub fn cost(
    problem: &mut StandingQp,
    outputs: &PostureDynamics,
    torque_weight: f64,
    relaxation_weight: f64,
) {
    write_gram(problem, &outputs.gain);
    let linear = outputs.gain.tr_mul(&outputs.drift) * 2.0;
    for u in variable::TORQUES {
        if let Some(entry) = problem.hessian.get_mut(u).and_then(|r| r.get_mut(u)) {
            *entry += 2.0 * torque_weight;
        }
    }
    let d = variable::RELAXATION;
    if let Some(entry) = problem.hessian.get_mut(d).and_then(|r| r.get_mut(d)) {
        *entry = 2.0 * relaxation_weight;
    }
    for v in variable::UNUSED {
        if let Some(entry) = problem.hessian.get_mut(v).and_then(|r| r.get_mut(v)) {
            *entry = 1.0;
        }
    }
    for (i, f) in problem.linear.iter_mut().enumerate() {
        *f = if i < INPUTS { linear[i] } else { 0.0 };
    }
}

/// J_s q̈ = 0 with the held foot held: the stance foot does not accelerate.
pub fn contact_equalities(problem: &mut StandingQp, motion: &InputDynamics) {
    let (rows, rhs) = constraint_rows(motion);
    for (e, (a, b)) in problem
        .eq_matrix
        .iter_mut()
        .zip(problem.eq_rhs.iter_mut())
        .enumerate()
        .take(equality::STANCE.end)
    {
        a.fill(0.0);
        for (j, entry) in a.iter_mut().take(INPUTS).enumerate() {
            *entry = rows[(e, j)];
        }
        *b = rhs[e];
    }
}

/// ψ₀ + ψ₁ᵀ(Az + L_f) ≤ δ.
pub fn clf_row(problem: &mut StandingQp, condition: &ClfCondition<3>, outputs: &PostureDynamics) {
    let coefficients = outputs.gain.tr_mul(&condition.psi1);
    let rhs = -condition.psi0 - condition.psi1.dot(&outputs.drift);
    if let (Some(a), Some(b)) = (
        problem.ineq_matrix.get_mut(row::CLF),
        problem.ineq_rhs.get_mut(row::CLF),
    ) {
        a.fill(0.0);
        for (entry, c) in a.iter_mut().zip(coefficients.iter()) {
            *entry = *c;
        }
        if let Some(entry) = a.get_mut(variable::RELAXATION) {
            *entry = -1.0;
        }
        *b = rhs;
    }
}

/// |u_j| ≤ u_max, or the inert rows 0 ≤ 1 when there is no bound.
pub fn torque_rows(problem: &mut StandingQp, limit: Option<f64>) {
    for (r, joint, sign) in layout::torque_bound_rows() {
        match limit {
            Some(u_max) => layout::set_row(problem, r, &[(joint, sign)], u_max),
            None => layout::set_row(problem, r, &[], 1.0),
        }
    }
}

/// Where a foot's wrench (F^fx, F^fz, F^my) is in the QP's variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WrenchIn<'a> {
    /// The variables from this column on (the stance foot's F_s).
    Columns(usize),
    /// F_w = G z + g, an affine function of z (the held foot's, [`HeldWrench`]).
    Affine(&'a HeldWrench),
}

/// Writes inequality `r` as c·F ≤ `bound` for the foot's wrench F where `wrench` says:
/// on the variables themselves, or (c G) z ≤ bound − c·g.
fn wrench_row(problem: &mut StandingQp, r: usize, c: [f64; 3], bound: f64, wrench: WrenchIn) {
    match wrench {
        WrenchIn::Columns(first) => {
            let entries = [(first, c[0]), (first + 1, c[1]), (first + 2, c[2])];
            layout::set_row(problem, r, &entries, bound);
        }
        WrenchIn::Affine(held) => {
            if let (Some(a), Some(b)) =
                (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r))
            {
                a.fill(0.0);
                for (j, entry) in a.iter_mut().take(INPUTS).enumerate() {
                    *entry = c[0] * held.gain[(0, j)]
                        + c[1] * held.gain[(1, j)]
                        + c[2] * held.gain[(2, j)];
                }
                let offset = &held.offset;
                *b = bound - (c[0] * offset.x + c[1] * offset.y + c[2] * offset.z);
            }
        }
    }
}

/// One foot's rows: its centre of pressure inside the sole with the margin and its force
/// inside the friction pyramid (the walking QP's rows, `walking::assemble::sole_rows`),
/// and F^fz ≥ F_min.
pub fn foot_rows(
    problem: &mut StandingQp,
    rows: &FootRows,
    wrench: WrenchIn,
    contact: &ContactParameters,
    foot: &Foot,
) {
    let sole = sole_rows(
        contact,
        foot,
        [
            rows.first + FootRows::COP_TOE,
            rows.first + FootRows::COP_HEEL,
            rows.first + FootRows::FRICTION_FORWARD,
            rows.first + FootRows::FRICTION_BACKWARD,
        ],
        [0, 1, 2],
    );
    for (r, entries) in sole {
        let mut c = [0.0; 3];
        for (component, value) in entries {
            if let Some(entry) = c.get_mut(component) {
                *entry = value;
            }
        }
        wrench_row(problem, r, c, 0.0, wrench);
    }
    wrench_row(
        problem,
        rows.first + FootRows::NORMAL,
        [0.0, -1.0, 0.0],
        -contact.min_normal_force,
        wrench,
    );
}

/// The held foot being unloaded: its normal-force row F^fz ≥ F_min becomes F^fz ≤ `limit`
/// (its friction rows keep F^fz ≥ 0).
pub fn held_load_limit(problem: &mut StandingQp, held: &HeldWrench, limit: f64) {
    wrench_row(
        problem,
        row::HELD_FOOT.first + FootRows::NORMAL,
        [0.0, 1.0, 0.0],
        limit,
        WrenchIn::Affine(held),
    );
}

/// The walking shape's rows the standing QP does not use: 0 ≤ 1.
pub fn inert_rows(problem: &mut StandingQp) {
    for r in row::INERT {
        layout::set_row(problem, r, &[], 1.0);
    }
}
