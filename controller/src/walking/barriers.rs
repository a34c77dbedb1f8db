//! CBF1–CBF5 of thesis section 4.2, each as the constrained signal w = h − k with its
//! derivatives, handed to the backstepping CBF of [`crate::barrier`] and turned into one
//! affine row in ū.
//!
//! | barrier | w = h − k | relative degree |
//! |---|---|---|
//! | CBF1 hip velocity | V_max − δṗ_hip | 1 |
//! | CBF2 swing foot above f_l | h_R − f_l(x_foot) | 2 |
//! | CBF3 swing foot below f_u | f_u(x_foot) − h_R | 2 |
//! | CBF4 stance knee | θ_sk | 2 |
//! | CBF5 swing slope | 1/(1 + c_nsl τ) + k_nsl + y_H(τ, α_nsl) − δm_nsl | 2 |
//!
//! With the stabilising functions of the thesis (ξ = k̇ for the foot, ξ = 0 for the knee,
//! ξ = the bound's rate for the slope) each barrier is exactly the backstepping CBF of w.
//! The second derivative of w keeps every q̈-dependent term — ẍ_foot inside f(x_foot)'s
//! second derivative, τ̈ inside y_H(τ)'s — in the row (`docs/conventions.md`, reading 9).

use super::boundary::BoundaryFunctions;
use super::desired::Gait;
use super::dynamics::{Affine, InputDynamics};
use super::layout::Barrier;
use super::parameters::BarrierParameters;
use super::tracking::OutputErrors;
use crate::ParameterError;
use crate::barrier::{BacksteppingCbf, BarrierCondition, BarrierError};
use crate::biped::{BipedModel, Coordinates, Kinematics, OutputMotion, WalkingOutputs, output};

/// A constrained signal w at one state: its value, its rate (for relative degree two) and
/// its highest derivative as g·q̈ + b.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstrainedSignal {
    /// w = h − k: the margin to the boundary of the safe set.
    pub margin: f64,
    /// ẇ (unused at relative degree one).
    pub rate: f64,
    /// g of the highest derivative g·q̈ + b.
    pub acceleration_gain: Coordinates,
    /// b of the highest derivative.
    pub acceleration_bias: f64,
}

/// One barrier's row: `row`ᵀū ≤ `bound`, with the condition it came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierRow {
    /// Coefficients on ū.
    pub row: super::dynamics::InputRow,
    /// Right-hand side.
    pub bound: f64,
    /// B, the barrier's value.
    pub value: f64,
}

/// The five barriers with their gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkingBarriers {
    parameters: BarrierParameters,
    boundaries: BoundaryFunctions,
    hip: BacksteppingCbf<1>,
    second_order: [BacksteppingCbf<2>; 4],
}

impl WalkingBarriers {
    /// All zero: the storage of a controller not yet set up (`WalkingController::UNSET`).
    pub(crate) const UNSET: Self = Self {
        parameters: BarrierParameters {
            v_max: 0.0,
            gamma: [0.0; 5],
            c_nsl: 0.0,
            k_nsl: 0.0,
        },
        boundaries: BoundaryFunctions {
            lower: [0.0; 4],
            upper: [0.0; 3],
        },
        hip: BacksteppingCbf::UNSET,
        second_order: [BacksteppingCbf::UNSET; 4],
    };

    /// Validates the γ and builds the barriers.
    pub fn new(
        parameters: &BarrierParameters,
        boundaries: &BoundaryFunctions,
    ) -> Result<Self, ParameterError> {
        let [g1, g2, g3, g4, g5] = parameters.gamma;
        Ok(Self {
            parameters: *parameters,
            boundaries: *boundaries,
            hip: BacksteppingCbf::new(g1)?,
            second_order: [
                BacksteppingCbf::new(g2)?,
                BacksteppingCbf::new(g3)?,
                BacksteppingCbf::new(g4)?,
                BacksteppingCbf::new(g5)?,
            ],
        })
    }

    /// The five constrained signals at the tick's state, in row order.
    #[must_use]
    pub fn signals(
        &self,
        model: &BipedModel,
        outputs: &WalkingOutputs,
        gait: &Gait,
        k: &Kinematics,
        errors: &OutputErrors,
    ) -> [ConstrainedSignal; 5] {
        let c = outputs.matrix();
        let hip_row: Coordinates = c.row(output::HIP_POSITION).transpose();
        let height = model.swing_height(k);
        let ahead = model.swing_foot_ahead(k);
        let qd = k.qd();
        let second = |motion: &OutputMotion| (motion.rate(qd), motion.bias);
        let (x, (x_rate, x_bias)) = (ahead.value, second(&ahead));
        let (h_rate, h_bias) = second(&height);

        let hip = ConstrainedSignal {
            margin: self.parameters.v_max - errors.actual_rate[output::HIP_POSITION],
            rate: 0.0,
            acceleration_gain: -hip_row,
            acceleration_bias: 0.0,
        };
        let [fl, fl1, fl2] = self.boundaries.lower(x);
        let above_lower = ConstrainedSignal {
            margin: height.value - fl,
            rate: h_rate - fl1 * x_rate,
            acceleration_gain: height.jacobian - ahead.jacobian * fl1,
            acceleration_bias: h_bias - fl1 * x_bias - fl2 * x_rate * x_rate,
        };
        let [fu, fu1, fu2] = self.boundaries.upper(x);
        let below_upper = ConstrainedSignal {
            margin: fu - height.value,
            rate: fu1 * x_rate - h_rate,
            acceleration_gain: ahead.jacobian * fu1 - height.jacobian,
            acceleration_bias: fu1 * x_bias + fu2 * x_rate * x_rate - h_bias,
        };
        let knee_row: Coordinates = c.row(output::STANCE_KNEE).transpose();
        let knee = ConstrainedSignal {
            margin: errors.actual[output::STANCE_KNEE],
            rate: errors.actual_rate[output::STANCE_KNEE],
            acceleration_gain: knee_row,
            acceleration_bias: 0.0,
        };
        // 1/s with s = 1 + c τ, and y_H(τ): d²/dt² of each splits into a τ̇² part and a
        // τ̈ = (hip row · q̈)/v part.
        let (cn, time) = (self.parameters.c_nsl, errors.time);
        let s = 1.0 + cn * time.tau;
        let slope_index = output::SWING_SLOPE - output::STANCE_KNEE;
        // y_H of the slope as the CLFs track it (the gait's, with any transition's correction).
        let desired = &errors.desired;
        let (yh, yh1, yh2) = (
            desired.value[slope_index],
            desired.rate[slope_index],
            desired.acceleration[slope_index],
        );
        let slope_row: Coordinates = c.row(output::SWING_SLOPE).transpose();
        let tau_acceleration_coefficient = yh1 - cn / (s * s);
        let slope = ConstrainedSignal {
            margin: 1.0 / s + self.parameters.k_nsl + yh - errors.actual[output::SWING_SLOPE],
            rate: tau_acceleration_coefficient * time.rate
                - errors.actual_rate[output::SWING_SLOPE],
            acceleration_gain: hip_row * (tau_acceleration_coefficient / gait.v_hip) - slope_row,
            acceleration_bias: (2.0 * cn * cn / (s * s * s) + yh2) * time.rate * time.rate,
        };
        [hip, above_lower, below_upper, knee, slope]
    }

    /// The barrier condition of `barrier` on its signal, as a row in ū.
    pub fn row(
        &self,
        barrier: Barrier,
        signal: &ConstrainedSignal,
        dynamics: &InputDynamics,
    ) -> Result<BarrierRow, BarrierError> {
        let condition: (f64, f64, f64) = match barrier {
            Barrier::HipVelocity => unpack(self.hip.condition(&[signal.margin])?),
            Barrier::FootAboveLower => unpack(self.second_order[0].condition(&chain(signal))?),
            Barrier::FootBelowUpper => unpack(self.second_order[1].condition(&chain(signal))?),
            Barrier::StanceKnee => unpack(self.second_order[2].condition(&chain(signal))?),
            Barrier::SwingSlope => unpack(self.second_order[3].condition(&chain(signal))?),
        };
        let (value, gain, bound) = condition;
        let Affine { row, constant } =
            dynamics.affine(&signal.acceleration_gain, signal.acceleration_bias);
        Ok(BarrierRow {
            row: row * gain,
            bound: bound - gain * constant,
            value,
        })
    }
}

fn chain(signal: &ConstrainedSignal) -> [f64; 2] {
    [signal.margin, signal.rate]
}

/// (B, gain, bound) of a condition `gain · w⁽ⁿ⁾ ≤ bound`.
fn unpack<const N: usize>(condition: BarrierCondition<N>) -> (f64, f64, f64) {
    (condition.value, condition.gain, condition.bound)
}
