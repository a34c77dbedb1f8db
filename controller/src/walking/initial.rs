//! The initial condition of thesis section 5: the configuration θ just before an impact
//! such that, after relabelling, the relative-degree-two outputs are at their desired values
//! at τ = 0, with the swing foot flat on the ground (h_R(θ) = 0, θ_nsf(θ) = 0); and the
//! velocity q̇₀ = Y⁻¹[v_hip; 0] that puts the hip at v_hip and every other output on its
//! desired rate.
//!
//! Owns that procedure (Newton's method on six equations in the six joint angles). It runs
//! at set-up, wherever the controller is built.

use core::fmt;

use nalgebra::{SMatrix, SVector};

use super::desired::Gait;
use crate::biped::{
    BipedModel, Coordinates, JOINTS, Kinematics, WalkingOutputs, index, output, relabel_joints,
};

/// Why no initial condition was found.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum InitialConditionError {
    /// Newton's method did not converge; its last residual.
    NotConverged {
        /// The largest equation residual at the last iterate.
        residual: f64,
    },
    /// A Jacobian was singular.
    Singular,
}

impl fmt::Display for InitialConditionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotConverged { residual } => {
                write!(
                    f,
                    "Newton's method did not converge (residual {residual:e})"
                )
            }
            Self::Singular => write!(f, "singular Jacobian"),
        }
    }
}

impl core::error::Error for InitialConditionError {}

/// The start of a step by the thesis's procedure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialCondition {
    /// q₀ = Δθ: the step's first configuration, stance foot flat at the origin with its ankle
    /// at the ankle height.
    pub q: Coordinates,
    /// q̇₀ = Y⁻¹[v_hip; 0] on the joints (the stance foot at rest).
    pub qd: Coordinates,
    /// θ, the configuration just before the impact that starts the step (old labelling,
    /// old stance foot at the origin).
    pub pre_impact: Coordinates,
    /// The largest residual of the six equations at θ.
    pub residual: f64,
    /// Newton iterations taken.
    pub iterations: u32,
}

/// Solves for the initial condition of `gait` on `model`, starting Newton from the thesis's
/// q0 (relabelled back to before its impact).
pub fn initial_condition(
    model: &BipedModel,
    gait: &Gait,
) -> Result<InitialCondition, InitialConditionError> {
    let outputs = WalkingOutputs::new(model);
    let ankle_height = model.parameters().foot.ankle_height;
    let thesis = crate::biped::thesis_initial_configuration(ankle_height);
    let mut theta = relabel_joints(&thesis);
    let desired = gait.desired(0.0);
    let residuals = |theta: &Coordinates| -> (SVector<f64, JOINTS>, SMatrix<f64, JOINTS, JOINTS>) {
        let after = relabel_joints(theta);
        let y_after = outputs.values(&after);
        let k = Kinematics::at_rest(theta);
        let height = model.swing_height(&k);
        let y = outputs.values(theta);
        let mut r = SVector::<f64, JOINTS>::zeros();
        let mut j = SMatrix::<f64, JOINTS, JOINTS>::zeros();
        let c = outputs.matrix();
        // Rows 0–3: the four joint outputs after relabelling. ∂(C Δθ)/∂θ = C Δ, and Δ only
        // permutes the joints, so column j of the result is column Δ(j) of C.
        // Zipped, and the rows taken at constant indices: inlined into the standing image's
        // set-up, the bounds checks of indices taken from an array were not all proved away
        // and linked a panic.
        let rows = [
            (y_after[output::STANCE_KNEE], c.row(output::STANCE_KNEE)),
            (y_after[output::SWING_KNEE], c.row(output::SWING_KNEE)),
            (y_after[output::SWING_SLOPE], c.row(output::SWING_SLOPE)),
            (y_after[output::TORSO], c.row(output::TORSO)),
        ];
        for (((residual, mut jacobian_row), (value, c_row)), wanted) in r
            .iter_mut()
            .zip(j.row_iter_mut())
            .zip(rows)
            .zip(desired.value.iter())
        {
            *residual = value - wanted;
            for (col, entry) in jacobian_row.iter_mut().enumerate() {
                let mut unit = Coordinates::zeros();
                if let Some(u) = unit.get_mut(index::JOINT_START + col) {
                    *u = 1.0;
                }
                *entry = c_row.dot(&relabel_joints(&unit).transpose());
            }
        }
        r[4] = height.value;
        r[5] = y[output::SWING_FOOT_ANGLE];
        let joints = index::JOINT_START..index::JOINT_START + JOINTS;
        for (col, coordinate) in joints.enumerate() {
            j[(4, col)] = height.jacobian.get(coordinate).copied().unwrap_or(0.0);
            j[(5, col)] = c
                .get((output::SWING_FOOT_ANGLE, coordinate))
                .copied()
                .unwrap_or(0.0);
        }
        (r, j)
    };
    let mut iterations = 0;
    let mut residual = f64::INFINITY;
    while iterations < 50 {
        let (r, j) = residuals(&theta);
        residual = r.amax();
        if residual < 1e-13 {
            break;
        }
        // The set-up's panic-free inverse (nalgebra's LU would link a panic into the
        // controller's set-up, which the link-time check forbids).
        let mut inverse = j;
        let mut work = [0.0; JOINTS * JOINTS];
        if !crate::dense::invert(inverse.as_mut_slice(), &mut work, JOINTS) {
            return Err(InitialConditionError::Singular);
        }
        let step = inverse * r;
        for (i, s) in step.iter().enumerate() {
            theta[index::JOINT_START + i] -= s;
        }
        iterations += 1;
    }
    // A NaN residual fails too.
    if residual.partial_cmp(&1e-10) != Some(core::cmp::Ordering::Less) {
        return Err(InitialConditionError::NotConverged { residual });
    }
    let mut q = relabel_joints(&theta);
    q[index::PX] = 0.0;
    q[index::PZ] = ankle_height;
    q[index::SF] = 0.0;
    let qd = gait_rates(&outputs, gait, 0.0).ok_or(InitialConditionError::Singular)?;
    Ok(InitialCondition {
        q,
        qd,
        pre_impact: theta,
        residual,
        iterations,
    })
}

/// The joint rates that put the hip at v_hip and every relative-degree-two output on its
/// desired rate at phase `tau`, the stance foot at rest: q̇ = Y⁻¹[v_hip; 0] with
/// Y = [c_hip; C₂ − y_d′(τ) c_hip / v] on the joints (thesis section 5). The rates of a
/// robot that is on its gait; `None` when Y is singular. Panic-free (the dense inverse), so
/// the robot loop can start its rate estimate from it.
#[must_use]
pub fn gait_rates(outputs: &WalkingOutputs, gait: &Gait, tau: f64) -> Option<Coordinates> {
    let desired = gait.desired(tau);
    let c = outputs.matrix();
    let v = gait.v_hip;
    let hip_row = c.fixed_view::<1, JOINTS>(output::HIP_POSITION, index::JOINT_START);
    let mut y_matrix = SMatrix::<f64, JOINTS, JOINTS>::zeros();
    y_matrix.set_row(0, &hip_row);
    for (row, rate) in output::RELATIVE_DEGREE_TWO.zip(desired.rate) {
        let joints = c.fixed_view::<1, JOINTS>(row, index::JOINT_START);
        y_matrix.set_row(row, &(joints - hip_row * (rate / v)));
    }
    let mut target = SVector::<f64, JOINTS>::zeros();
    target[0] = v;
    let mut y_inverse = y_matrix;
    let mut work = [0.0; JOINTS * JOINTS];
    if !crate::dense::invert(y_inverse.as_mut_slice(), &mut work, JOINTS) {
        return None;
    }
    let joint_rates = y_inverse * target;
    let mut qd = Coordinates::zeros();
    for (i, rate) in joint_rates.iter().enumerate() {
        qd[index::JOINT_START + i] = *rate;
    }
    Some(qd)
}
