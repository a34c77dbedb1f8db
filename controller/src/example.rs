//! The thesis's section 2.5 example as a reusable controller: the plant
//! ẋ₁ = x₁² + x₂, ẋ₂ = x₁x₂ + x₁ + (1 + x₁²)u, a backstepping CLF that makes x₁ track
//! y_d = 0.5 sin t, and two backstepping CBFs that keep |x₁| ≤ 0.4, unified in one QP in
//! (u, δ) solved by qp-lite.
//!
//! Owns the QP assembly and the per-tick control law for this system. The plant's vector
//! field is here too ([`plant_derivative`]) because the tests and the host simulator must
//! agree on it; integrating it is the host's business.
//!
//! # The QP (section 2.5.3, read as `docs/conventions.md` readings 3 and 4 say)
//!
//! minimise uᵀu + p δ² over (u, δ) subject to
//! - CLF (2.38): V̇* ≤ −ε_c V* + δ, with V* = ½z₁² + ½z₂²;
//! - CBF (2.39), (2.40): Ḃ ≤ γ/B for the lower (x₁ ≥ −0.4) and upper (x₁ ≤ 0.4) barriers,
//!   built by [`BacksteppingCbf<2>`] from w = x₁ + 0.4 and w = 0.4 − x₁.
//!
//! The cost is p δ² rather than the printed p δ (E3), b_CLF uses −ε_c V (E3), and the CBF
//! rows are Ḃ ≤ γ/B exactly as (2.39)–(2.40) state: the printed b_CBF multiplies γ/B by
//! z₂, which would make the bound vanish with z₂ instead of growing as B shrinks.

use core::fmt;

use qp_lite::{ActiveSet, Problem, Settings, Solver, Status};

use crate::barrier::{BacksteppingCbf, BarrierError};
use crate::{ParameterError, SetupError};

/// QP variables: u and the CLF relaxation δ.
pub const VARIABLES: usize = 2;
/// QP inequalities: the CLF row, the lower barrier, the upper barrier.
pub const INEQUALITIES: usize = 3;
/// The QP of one control tick.
pub type ExampleProblem = Problem<VARIABLES, 0, INEQUALITIES>;

/// Row of the CLF condition in [`ExampleProblem::ineq_matrix`].
pub const CLF_ROW: usize = 0;
/// Row of the lower barrier (x₁ ≥ −bound).
pub const LOWER_BARRIER_ROW: usize = 1;
/// Row of the upper barrier (x₁ ≤ bound).
pub const UPPER_BARRIER_ROW: usize = 2;

/// The example's parameters. `Default` is thesis Table 2.1 and the text of section 2.5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExampleParameters {
    /// Weight p_CLF of δ² in the cost.
    pub p_clf: f64,
    /// Backstepping gain k_c of the CLF.
    pub k_c: f64,
    /// Decay rate ε_c of the CLF condition V̇* ≤ −ε_c V* + δ.
    pub epsilon_c: f64,
    /// γ_l of the lower barrier.
    pub gamma_lower: f64,
    /// γ_u of the upper barrier.
    pub gamma_upper: f64,
    /// The constraint |x₁| ≤ bound.
    pub bound: f64,
    /// Amplitude of y_d = amplitude · sin(frequency · t).
    pub amplitude: f64,
    /// Angular frequency of y_d, rad/s.
    pub frequency: f64,
    /// Whether the two CBF rows are in the QP (false: the CLF alone, for comparison).
    pub barriers: bool,
}

impl Default for ExampleParameters {
    fn default() -> Self {
        Self {
            p_clf: 1e5,
            k_c: 10.0,
            epsilon_c: 2.0,
            gamma_lower: 1.0,
            gamma_upper: 1.0,
            bound: 0.4,
            amplitude: 0.5,
            frequency: 1.0,
            barriers: true,
        }
    }
}

impl ExampleParameters {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive("p_clf", self.p_clf)?;
        ParameterError::require_positive("k_c", self.k_c)?;
        ParameterError::require_positive("epsilon_c", self.epsilon_c)?;
        ParameterError::require_positive("gamma_lower", self.gamma_lower)?;
        ParameterError::require_positive("gamma_upper", self.gamma_upper)?;
        ParameterError::require_positive("bound", self.bound)?;
        ParameterError::require_finite("amplitude", self.amplitude)?;
        ParameterError::require_finite("frequency", self.frequency)?;
        Ok(())
    }

    /// y_d and its first two derivatives at time t.
    #[must_use]
    pub fn desired(&self, t: f64) -> [f64; 3] {
        let (s, c) = (libm::sin(self.frequency * t), libm::cos(self.frequency * t));
        let (a, w) = (self.amplitude, self.frequency);
        [a * s, a * w * c, -a * w * w * s]
    }
}

/// ẋ for state `x` and input `u`.
#[must_use]
pub fn plant_derivative(x: [f64; 2], u: f64) -> [f64; 2] {
    let [x1, x2] = x;
    [x1 * x1 + x2, x1 * x2 + x1 + (1.0 + x1 * x1) * u]
}

/// Why a tick could not produce a fresh input.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ExampleFault {
    /// The state or time is NaN or infinite.
    NonFiniteState,
    /// A barrier cannot be evaluated: x₁ is on or beyond a bound.
    Barrier(BarrierError),
    /// qp-lite did not return `Solved`.
    Qp(Status),
}

impl core::error::Error for ExampleFault {}

impl fmt::Display for ExampleFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState => write!(f, "state or time is not finite"),
            Self::Barrier(e) => write!(f, "barrier: {e}"),
            Self::Qp(status) => write!(f, "QP: {status}"),
        }
    }
}

/// One tick's QP with the quantities it was built from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExampleTick {
    /// The QP in (u, δ).
    pub problem: ExampleProblem,
    /// V* = ½z₁² + ½z₂².
    pub clf_value: f64,
    /// B_l and B_u (NaN when the barriers are off).
    pub barrier_values: [f64; 2],
    /// x₁ + bound and bound − x₁.
    pub margins: [f64; 2],
}

/// What a tick returns: always an input, and whether it is fresh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExampleOutput {
    /// The input to apply: the QP's u, or on a fault the last good one (0 before any).
    pub u: f64,
    /// The CLF relaxation δ (NaN on a fault).
    pub delta: f64,
    /// `Ok` or why `u` is a held value.
    pub fault: Option<ExampleFault>,
    /// The tick's QP, when it could be built.
    pub tick: Option<ExampleTick>,
    /// qp-lite's active-set changes this tick.
    pub iterations: u32,
}

/// The section 2.5 CLF-CBF-QP controller.
#[derive(Clone, Debug)]
pub struct ExampleController {
    parameters: ExampleParameters,
    lower: BacksteppingCbf<2>,
    upper: BacksteppingCbf<2>,
    solver: Solver<VARIABLES, 0, INEQUALITIES>,
    previous_active_set: Option<ActiveSet<INEQUALITIES>>,
    last_good_input: f64,
}

impl ExampleController {
    /// Validates `parameters` and builds the controller.
    pub fn new(parameters: ExampleParameters) -> Result<Self, SetupError> {
        parameters.validate()?;
        let solver = Solver::new(Settings::default())?;
        Ok(Self {
            lower: BacksteppingCbf::new(parameters.gamma_lower)?,
            upper: BacksteppingCbf::new(parameters.gamma_upper)?,
            parameters,
            solver,
            previous_active_set: None,
            last_good_input: 0.0,
        })
    }

    /// The parameters in use.
    #[must_use]
    pub fn parameters(&self) -> &ExampleParameters {
        &self.parameters
    }

    /// Builds the QP for state `x` at time `t`.
    pub fn assemble(&self, t: f64, x: [f64; 2]) -> Result<ExampleTick, ExampleFault> {
        if !(t.is_finite() && x.iter().all(|v| v.is_finite())) {
            return Err(ExampleFault::NonFiniteState);
        }
        let p = &self.parameters;
        let [x1, x2] = x;
        let [y, y_rate, y_accel] = p.desired(t);
        let x1_rate = x1 * x1 + x2;
        // ẍ₁ = drift + input_gain · u.
        let drift = 2.0 * x1 * x1_rate + x1 * x2 + x1;
        let input_gain = 1.0 + x1 * x1;

        let mut problem = ExampleProblem::zeroed();
        problem.hessian = [[2.0, 0.0], [0.0, 2.0 * p.p_clf]];

        // Backstepping CLF, section 2.5.1.
        let z1 = x1 - y;
        let xi = -x1 * x1 + y_rate - p.k_c * z1;
        let z2 = x2 - xi;
        let xi_rate = -2.0 * x1 * x1_rate + y_accel - p.k_c * (x1_rate - y_rate);
        let clf_value = 0.5 * (z1 * z1 + z2 * z2);
        problem.ineq_matrix[CLF_ROW] = [z2 * input_gain, -1.0];
        problem.ineq_rhs[CLF_ROW] =
            -p.epsilon_c * clf_value + p.k_c * z1 * z1 - z1 * z2 - z2 * (x1 * x2 + x1 - xi_rate);

        let margins = [x1 + p.bound, p.bound - x1];
        let mut barrier_values = [f64::NAN; 2];
        if p.barriers {
            // w = x₁ + bound: ẇ = ẋ₁, ẅ = ẍ₁. w = bound − x₁: every derivative flips sign.
            let rows = [
                (LOWER_BARRIER_ROW, &self.lower, 1.0),
                (UPPER_BARRIER_ROW, &self.upper, -1.0),
            ];
            for (k, (row, barrier, sign)) in rows.into_iter().enumerate() {
                let condition = barrier
                    .condition(&[margins[k], sign * x1_rate])
                    .map_err(ExampleFault::Barrier)?;
                barrier_values[k] = condition.value;
                problem.ineq_matrix[row] = [condition.gain * sign * input_gain, 0.0];
                problem.ineq_rhs[row] = condition.bound - condition.gain * sign * drift;
            }
        } else {
            // Inert rows 0 ≤ 1 keep the problem's shape.
            problem.ineq_rhs[LOWER_BARRIER_ROW] = 1.0;
            problem.ineq_rhs[UPPER_BARRIER_ROW] = 1.0;
        }
        Ok(ExampleTick {
            problem,
            clf_value,
            barrier_values,
            margins,
        })
    }

    /// One control tick: assemble, solve warm from the previous tick's active set, and
    /// return the input. Never panics; on any fault the last good input is held.
    pub fn update(&mut self, t: f64, x: [f64; 2]) -> ExampleOutput {
        let held = |fault, tick| ExampleOutput {
            u: self.last_good_input,
            delta: f64::NAN,
            fault: Some(fault),
            tick,
            iterations: 0,
        };
        let tick = match self.assemble(t, x) {
            Ok(tick) => tick,
            Err(fault) => return held(fault, None),
        };
        let solution = self
            .solver
            .solve(&tick.problem, self.previous_active_set.as_ref());
        if solution.status != Status::Solved {
            self.previous_active_set = None;
            return held(ExampleFault::Qp(solution.status), Some(tick));
        }
        self.previous_active_set = Some(solution.active_set);
        let [u, delta] = solution.x;
        self.last_good_input = u;
        ExampleOutput {
            u,
            delta,
            fault: None,
            tick: Some(tick),
            iterations: solution.iterations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Compares the CBF rows with (2.39) written out by hand from section 2.5.2.
    #[test]
    fn barrier_rows_match_the_thesis_derivation() {
        let controller = ExampleController::new(ExampleParameters::default()).unwrap();
        let (x1, x2) = (0.31, -0.27);
        let tick = controller.assemble(0.7, [x1, x2]).unwrap();
        let g = 1.0 + x1 * x1;
        let drift = 2.0 * x1 * (x1 * x1 + x2) + x1 * x2 + x1;
        for (row, z1, z2) in [
            (LOWER_BARRIER_ROW, x1 + 0.4, x2 + x1 * x1),
            (UPPER_BARRIER_ROW, 0.4 - x1, x2 + x1 * x1),
        ] {
            let b = -libm::log(z1 / (1.0 + z1)) + 0.5 * z2 * z2;
            // Ḃ = ∓ z₂/(z₁ + z₁²) + z₂(ẍ₁) with the sign of ż₁ = ±z₂.
            let cross = if row == LOWER_BARRIER_ROW {
                -z2 / (z1 + z1 * z1)
            } else {
                z2 / (z1 + z1 * z1)
            };
            let a = z2 * g;
            let rhs = 1.0 / b - cross - z2 * drift;
            let scale = a.abs().max(1.0);
            assert!((tick.problem.ineq_matrix[row][0] - a).abs() < 1e-13 * scale);
            assert!((tick.problem.ineq_rhs[row] - rhs).abs() < 1e-12 * rhs.abs().max(1.0));
        }
    }

    #[test]
    fn non_finite_state_holds_the_last_input() {
        let mut controller = ExampleController::new(ExampleParameters::default()).unwrap();
        let first = controller.update(0.0, [0.0, 0.0]);
        assert_eq!(first.fault, None);
        let bad = controller.update(0.001, [f64::NAN, 0.0]);
        assert_eq!(bad.fault, Some(ExampleFault::NonFiniteState));
        assert_eq!(bad.u, first.u);
    }

    #[test]
    fn state_outside_the_bounds_is_a_barrier_fault() {
        let mut controller = ExampleController::new(ExampleParameters::default()).unwrap();
        let out = controller.update(0.0, [0.45, 0.0]);
        assert!(matches!(
            out.fault,
            Some(ExampleFault::Barrier(BarrierError::OutsideSafeSet { .. }))
        ));
        assert_eq!(out.u, 0.0);
    }

    #[test]
    fn impossible_parameters_are_rejected_by_name() {
        let parameters = ExampleParameters {
            k_c: -1.0,
            ..ExampleParameters::default()
        };
        let error = ExampleController::new(parameters).unwrap_err();
        assert!(
            matches!(
                error,
                SetupError::Parameter(ParameterError { name: "k_c", .. })
            ),
            "{error}"
        );
    }
}
