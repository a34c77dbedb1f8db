//! The human-inspired outputs' errors (thesis (4.9), (4.10)) and the three RES-CLFs that
//! drive them to zero (section 4.1, with the split of `docs/conventions.md`, reading 11).
//!
//! Owns y₁ = δṗ_hip − v_hip, y₂ = y_{a,2}(q) − y_{d,2}(τ(q)) and ẏ₂, the map from q̈ to
//! μ = (ẏ₁, ÿ₂) — whose τ̈ part is kept with q̈ (reading 9) — and the CLF rows
//! ψ_{i,0} + ψ_{i,1}ᵀ μ_i ≤ δ_i.

use nalgebra::{SMatrix, SVector};

use super::desired::{DesiredOutputs, Gait, OutputTransition, RELATIVE_DEGREE_TWO};
use crate::biped::{Coordinates, DOF, OUTPUTS, OutputVector, WalkingOutputs, output};
use crate::clf::{ClfCondition, ClfError, ClfStateError, ResClf, ResClfSettings, output_dynamics};

/// The state-based time τ(q) of (4.8) and its rate, with τ̈ = δp̈_hip/v_hip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateTime {
    /// τ = (δp_hip(q) − δp_hip(q⁺))/v_hip, s.
    pub tau: f64,
    /// τ̇ = δṗ_hip/v_hip.
    pub rate: f64,
}

impl StateTime {
    /// τ and τ̇ at (q, q̇) for the step that began at `start` (q⁺).
    #[must_use]
    pub fn new(
        outputs: &WalkingOutputs,
        gait: &Gait,
        q: &Coordinates,
        qd: &Coordinates,
        start: &Coordinates,
    ) -> Self {
        let hip = |x: &Coordinates| outputs.values(x)[output::HIP_POSITION];
        Self::from_hip(
            hip(q),
            outputs.rates(qd)[output::HIP_POSITION],
            hip(start),
            gait,
        )
    }

    /// From the hip's position and rate now and its position at q⁺.
    fn from_hip(hip: f64, hip_rate: f64, start_hip: f64, gait: &Gait) -> Self {
        Self {
            tau: (hip - start_hip) / gait.v_hip,
            rate: hip_rate / gait.v_hip,
        }
    }
}

/// The outputs at one state: actual and desired, their errors, and their accelerations as
/// an affine function of q̈.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputErrors {
    /// y = C q, every linear output.
    pub actual: OutputVector,
    /// ẏ = C q̇.
    pub actual_rate: OutputVector,
    /// The desired relative-degree-two outputs at τ.
    pub desired: DesiredOutputs,
    /// τ and τ̇.
    pub time: StateTime,
    /// y₁ = δṗ_hip − v_hip.
    pub y1: f64,
    /// y₂.
    pub y2: [f64; RELATIVE_DEGREE_TWO],
    /// ẏ₂ = C₂q̇ − y_d′(τ) τ̇.
    pub y2_rate: [f64; RELATIVE_DEGREE_TWO],
    /// μ = (ẏ₁, ÿ₂) = `acceleration_map` q̈ + `acceleration_drift`.
    pub acceleration_map: SMatrix<f64, OUTPUTS, DOF>,
    /// See `acceleration_map`: −y_d″(τ) τ̇² for the relative-degree-two rows.
    pub acceleration_drift: OutputVector,
}

impl OutputErrors {
    /// The errors at (q, q̇) for the step that began at `start` (q⁺).
    #[must_use]
    pub fn new(
        outputs: &WalkingOutputs,
        gait: &Gait,
        q: &Coordinates,
        qd: &Coordinates,
        start: &Coordinates,
    ) -> Self {
        Self::with_correction(
            outputs,
            gait,
            &OutputTransition::NONE,
            q,
            qd,
            start,
            |_, _| {},
        )
    }

    /// The errors with the desired outputs corrected by `transition` and then, at τ, by
    /// `correct` (the landing approach) before anything is computed from them.
    #[must_use]
    pub fn with_correction(
        outputs: &WalkingOutputs,
        gait: &Gait,
        transition: &OutputTransition,
        q: &Coordinates,
        qd: &Coordinates,
        start: &Coordinates,
        correct: impl FnOnce(f64, &mut DesiredOutputs),
    ) -> Self {
        let actual = outputs.values(q);
        let actual_rate = outputs.rates(qd);
        let v = gait.v_hip;
        let time = StateTime::from_hip(
            actual[output::HIP_POSITION],
            actual_rate[output::HIP_POSITION],
            outputs.values(start)[output::HIP_POSITION],
            gait,
        );
        let mut desired = gait.desired(time.tau);
        transition.apply(time.tau, &mut desired);
        correct(time.tau, &mut desired);
        let c = outputs.matrix();
        let hip_row = c.row(output::HIP_POSITION);
        let mut acceleration_map = *c;
        let mut acceleration_drift = OutputVector::zeros();
        let mut y2 = [0.0; RELATIVE_DEGREE_TWO];
        let mut y2_rate = [0.0; RELATIVE_DEGREE_TWO];
        for (i, row) in output::RELATIVE_DEGREE_TWO.enumerate() {
            let (yd, yd_rate, yd_acceleration) =
                (desired.value[i], desired.rate[i], desired.acceleration[i]);
            y2[i] = actual[row] - yd;
            y2_rate[i] = actual_rate[row] - yd_rate * time.rate;
            // ÿ = C q̈ − y_d″ τ̇² − y_d′ τ̈ with τ̈ = (hip row · q̈)/v.
            let corrected = c.row(row) - hip_row * (yd_rate / v);
            acceleration_map.set_row(row, &corrected);
            acceleration_drift[row] = -yd_acceleration * time.rate * time.rate;
        }
        // The hip's desired speed v_hip + c(τ): ẏ₁ = C_hip q̈ − c′(τ) τ̇.
        let mut hip_speed = v;
        if let Some((correction, correction_rate)) = transition.hip_speed(time.tau) {
            hip_speed += correction;
            acceleration_drift[output::HIP_POSITION] = -correction_rate * time.rate;
        }
        Self {
            actual,
            actual_rate,
            desired,
            time,
            y1: actual_rate[output::HIP_POSITION] - hip_speed,
            y2,
            y2_rate,
            acceleration_map,
            acceleration_drift,
        }
    }
}

/// The three CLF conditions at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClfConditions {
    /// CLF1 on y₁ (μ₀ = ẏ₁).
    pub hip: ClfCondition<1>,
    /// CLF2 on the four joint outputs (μ₁…μ₄).
    pub joints: ClfCondition<4>,
    /// CLF3 on θ_nsf (μ₅).
    pub swing_foot: ClfCondition<1>,
}

impl ClfConditions {
    /// V of each CLF, in order.
    #[must_use]
    pub fn values(&self) -> [f64; 3] {
        [self.hip.value, self.joints.value, self.swing_foot.value]
    }

    /// ψ_{i,0} and ψ_{i,1} spread over μ's six entries, one per CLF: the row reads
    /// ψ_{i,0} + ψ_{i,1}ᵀ μ ≤ δ_i.
    #[must_use]
    pub fn rows(&self) -> [(f64, SVector<f64, OUTPUTS>); 3] {
        let mut hip = SVector::<f64, OUTPUTS>::zeros();
        hip[output::HIP_POSITION] = self.hip.psi1[0];
        let mut joints = SVector::<f64, OUTPUTS>::zeros();
        for (k, value) in self.joints.psi1.iter().enumerate() {
            joints[output::STANCE_KNEE + k] = *value;
        }
        let mut foot = SVector::<f64, OUTPUTS>::zeros();
        foot[output::SWING_FOOT_ANGLE] = self.swing_foot.psi1[0];
        [
            (self.hip.psi0, hip),
            (self.joints.psi0, joints),
            (self.swing_foot.psi0, foot),
        ]
    }
}

/// The three RES-CLFs' CARE solutions ([`WalkingClfs::solved`]) as plain numbers, headed by
/// the settings and state weights they were solved for. The firmware's build solves them on
/// the host for the configuration it compiles in and the image sets its CLFs up from them
/// ([`WalkingController::set_up_solved`](super::WalkingController::set_up_solved)): the
/// same CLFs, bit for bit, without the CARE solver, its eigenvalue bounds and their
/// kernels in the image.
#[derive(Clone, Copy, Debug)]
pub struct SolvedClfs {
    words: [f64; SolvedClfs::WORDS],
}

/// Equal when every number is, bit for bit (the header's NaN for `None` included).
impl PartialEq for SolvedClfs {
    fn eq(&self, other: &Self) -> bool {
        crate::clf::same_bits(&self.words, &other.words)
    }
}

impl SolvedClfs {
    /// The header: ε, c₃ (NaN for `None`), the CARE's shift (NaN for `None`), tolerance
    /// and iteration cap, and the three state weights.
    const INPUT_WORDS: usize = 8;

    /// How many numbers the solutions take, header included.
    pub const WORDS: usize = Self::INPUT_WORDS
        + ResClf::<1, 1>::SOLUTION_WORDS
        + ResClf::<8, 4>::SOLUTION_WORDS
        + ResClf::<2, 1>::SOLUTION_WORDS;

    /// Solves the three CAREs for `settings` and `state_weight`.
    pub fn solve(settings: &ResClfSettings, state_weight: [f64; 3]) -> Result<Self, ClfError> {
        Ok(WalkingClfs::new(settings, state_weight)?.solved(settings, state_weight))
    }

    /// The solutions from the numbers [`SolvedClfs::words`] gave (a build script's output).
    #[must_use]
    pub const fn from_words(words: [f64; Self::WORDS]) -> Self {
        Self { words }
    }

    /// The solutions as numbers, header first.
    #[must_use]
    pub fn words(&self) -> &[f64; Self::WORDS] {
        &self.words
    }

    #[allow(clippy::cast_precision_loss)] // an iteration cap, far below 2⁵³
    fn inputs(settings: &ResClfSettings, state_weight: [f64; 3]) -> [f64; Self::INPUT_WORDS] {
        let [q1, q2, q3] = state_weight;
        [
            settings.epsilon,
            settings.rate.unwrap_or(f64::NAN),
            settings.care.shift.unwrap_or(f64::NAN),
            settings.care.tolerance,
            settings.care.max_iterations as f64,
            q1,
            q2,
            q3,
        ]
    }
}

/// The three RES-CLFs of the walking controller, built once from the CARE.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkingClfs {
    hip: ResClf<1, 1>,
    joints: ResClf<8, 4>,
    swing_foot: ResClf<2, 1>,
}

impl WalkingClfs {
    /// All zero: the storage of a controller not yet set up (`WalkingController::UNSET`).
    pub(crate) const UNSET: Self = Self {
        hip: ResClf::UNSET,
        joints: ResClf::UNSET,
        swing_foot: ResClf::UNSET,
    };

    /// Solves the three CAREs with Q = q_i I.
    pub fn new(settings: &ResClfSettings, state_weight: [f64; 3]) -> Result<Self, ClfError> {
        let mut clfs = Self::UNSET;
        clfs.set_up(settings, state_weight)?;
        Ok(clfs)
    }

    /// [`WalkingClfs::new`] where `self` lies (the controller's set-up in place: no stack
    /// copy of the three CLFs).
    pub(crate) fn set_up(
        &mut self,
        settings: &ResClfSettings,
        state_weight: [f64; 3],
    ) -> Result<(), ClfError> {
        let (f1, g1, p1) = output_dynamics::<1, 1>();
        let (f2, g2, p2) = output_dynamics::<8, 4>();
        let (f3, g3, p3) = output_dynamics::<2, 1>();
        let (q1, q2, q3) = (
            SMatrix::identity() * state_weight[0],
            SMatrix::identity() * state_weight[1],
            SMatrix::identity() * state_weight[2],
        );
        self.hip.set_up(&f1, &g1, &q1, p1, settings)?;
        self.joints.set_up(&f2, &g2, &q2, p2, settings)?;
        self.swing_foot.set_up(&f3, &g3, &q3, p3, settings)?;
        Ok(())
    }

    /// The CAREs' solutions of these CLFs, marked with the settings and state weights
    /// they were solved for.
    #[must_use]
    pub fn solved(&self, settings: &ResClfSettings, state_weight: [f64; 3]) -> SolvedClfs {
        let mut words = [0.0; SolvedClfs::WORDS];
        let (inputs, rest) = words.split_at_mut(SolvedClfs::INPUT_WORDS);
        inputs.copy_from_slice(&SolvedClfs::inputs(settings, state_weight));
        let (hip, rest) = rest.split_at_mut(ResClf::<1, 1>::SOLUTION_WORDS);
        let (joints, foot) = rest.split_at_mut(ResClf::<8, 4>::SOLUTION_WORDS);
        self.hip.write_solution(hip);
        self.joints.write_solution(joints);
        self.swing_foot.write_solution(foot);
        SolvedClfs { words }
    }

    /// [`WalkingClfs::set_up`] from solutions solved ahead of time (the firmware's, solved
    /// when its image was built, so that the CARE's code is not in it): the same CLFs, or
    /// [`ClfError::SolvedForOtherSettings`] if `solved` was not solved for `settings` and
    /// `state_weight`.
    pub(crate) fn install(
        &mut self,
        solved: &SolvedClfs,
        settings: &ResClfSettings,
        state_weight: [f64; 3],
    ) -> Result<(), ClfError> {
        let mismatch = ClfError::SolvedForOtherSettings;
        let (inputs, rest) = solved
            .words
            .split_at_checked(SolvedClfs::INPUT_WORDS)
            .ok_or(mismatch)?;
        let expected = SolvedClfs::inputs(settings, state_weight);
        if !inputs
            .iter()
            .zip(&expected)
            .all(|(a, b)| a.to_bits() == b.to_bits())
        {
            return Err(mismatch);
        }
        let (hip, rest) = rest
            .split_at_checked(ResClf::<1, 1>::SOLUTION_WORDS)
            .ok_or(mismatch)?;
        let (joints, foot) = rest
            .split_at_checked(ResClf::<8, 4>::SOLUTION_WORDS)
            .ok_or(mismatch)?;
        let (_, g1, _) = output_dynamics::<1, 1>();
        let (_, g2, _) = output_dynamics::<8, 4>();
        let (_, g3, _) = output_dynamics::<2, 1>();
        let read = self.hip.read_solution(&g1, hip)
            && self.joints.read_solution(&g2, joints)
            && self.swing_foot.read_solution(&g3, foot);
        if read { Ok(()) } else { Err(mismatch) }
    }

    /// V, ψ₀, ψ₁ of each CLF at the outputs' errors.
    pub fn conditions(&self, errors: &OutputErrors) -> Result<ClfConditions, ClfStateError> {
        let hip = self.hip.condition(&SVector::from([errors.y1]))?;
        let [e0, e1, e2, e3, _] = errors.y2;
        let [r0, r1, r2, r3, _] = errors.y2_rate;
        let joints = SVector::from([e0, e1, e2, e3, r0, r1, r2, r3]);
        let joints = self.joints.condition(&joints)?;
        let foot = self.swing_foot.condition(&SVector::from([
            errors.y2[RELATIVE_DEGREE_TWO - 1],
            errors.y2_rate[RELATIVE_DEGREE_TWO - 1],
        ]))?;
        Ok(ClfConditions {
            hip,
            joints,
            swing_foot: foot,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::walking::WalkingParameters;

    #[test]
    fn solved_clfs_install_the_clfs_they_were_solved_from() {
        let clf = WalkingParameters::refit().clf;
        let clfs = WalkingClfs::new(&clf.res_clf, clf.state_weight).unwrap();
        let solved = clfs.solved(&clf.res_clf, clf.state_weight);
        assert_eq!(
            solved,
            SolvedClfs::solve(&clf.res_clf, clf.state_weight).unwrap()
        );
        let mut installed = WalkingClfs::UNSET;
        installed
            .install(
                &SolvedClfs::from_words(*solved.words()),
                &clf.res_clf,
                clf.state_weight,
            )
            .unwrap();
        assert_eq!(installed, clfs);
    }

    #[test]
    fn solutions_for_other_settings_are_refused() {
        let clf = WalkingParameters::refit().clf;
        let solved = SolvedClfs::solve(&clf.res_clf, clf.state_weight).unwrap();
        let mut other_epsilon = clf.res_clf;
        other_epsilon.epsilon *= 2.0;
        let mut given_rate = clf.res_clf;
        given_rate.rate = Some(1.0);
        let mut other_cap = clf.res_clf;
        other_cap.care.max_iterations += 1;
        let heavier = [clf.state_weight[0], 2.0, clf.state_weight[2]];
        let cases = [
            (other_epsilon, clf.state_weight),
            (given_rate, clf.state_weight),
            (other_cap, clf.state_weight),
            (clf.res_clf, heavier),
        ];
        for (settings, weight) in cases {
            let mut clfs = WalkingClfs::UNSET;
            assert_eq!(
                clfs.install(&solved, &settings, weight),
                Err(ClfError::SolvedForOtherSettings)
            );
        }
    }
}
