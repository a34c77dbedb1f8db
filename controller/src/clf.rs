//! Rapidly exponentially stabilising control Lyapunov functions (RES-CLF, Definition 1 and
//! section 4.1) for linear output dynamics η̇ = Fη + Gμ.
//!
//! Owns V_ε(η) = ηᵀP_εη built from the CARE solution P ([`crate::care`]) and the CLF row
//! ψ₀ + ψ₁ᵀμ ≤ δ of (2.8)–(2.9) / (4.21). It does not know how μ depends on the torques;
//! the caller substitutes μ = L_f + A ū (4.11) into the row.
//!
//! # ε-scaling
//!
//! P_ε = I_ε P I_ε with I_ε = diag(1/ε on position entries, 1 on rate entries), as in Ames
//! et al. (RES-CLF, 2014): for a relative-degree-two output the position gets weight 1/ε²,
//! the rate 1, so the bounds (2.2) hold with c₂/ε and the condition V̇ ≤ −(c₃/ε)V is
//! achievable for every 0 < ε < 1. The default c₃ is λ_min(Q)/λ_max(P).

use core::fmt;

use nalgebra::{ArrayStorage, SMatrix, SVector};

use crate::ParameterError;
use crate::care::{CareError, CareSettings, solve_care};
use crate::dense;
use crate::spectrum::symmetric_eigenvalue_range;

/// Why a RES-CLF could not be built.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ClfError {
    /// A parameter is out of range.
    Parameter(ParameterError),
    /// The CARE has no usable solution.
    Care(CareError),
    /// The solutions handed to the set-up ([`SolvedClfs`](crate::walking::tracking::SolvedClfs))
    /// were solved for other settings than the controller's.
    SolvedForOtherSettings,
}

impl fmt::Display for ClfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Parameter(e) => write!(f, "{e}"),
            Self::Care(e) => write!(f, "CARE: {e}"),
            Self::SolvedForOtherSettings => {
                write!(f, "the CAREs were solved for other settings than these")
            }
        }
    }
}

impl core::error::Error for ClfError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::Parameter(e) => Some(e),
            Self::Care(e) => Some(e),
            Self::SolvedForOtherSettings => None,
        }
    }
}

/// Why a CLF condition has no value at a state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ClfStateError {
    /// Entry `index` of η is NaN or infinite.
    NonFinite {
        /// Position in η.
        index: usize,
    },
}

impl fmt::Display for ClfStateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { index } => write!(f, "output error η[{index}] is not finite"),
        }
    }
}

impl core::error::Error for ClfStateError {}

impl From<ParameterError> for ClfError {
    fn from(e: ParameterError) -> Self {
        Self::Parameter(e)
    }
}

impl From<CareError> for ClfError {
    fn from(e: CareError) -> Self {
        Self::Care(e)
    }
}

/// The output dynamics of (4.14) for M outputs of one relative degree: with N = M the
/// outputs have relative degree one (η = y, F = 0, G = I); with N = 2M relative degree
/// two (η = (y, ẏ), ÿ = μ). Returns F, G and which entries of η are positions (scaled by
/// 1/ε). Any other N does not compile.
#[must_use]
pub fn output_dynamics<const N: usize, const M: usize>()
-> (SMatrix<f64, N, N>, SMatrix<f64, N, M>, [bool; N]) {
    const { assert!(N == M || N == 2 * M, "N must be M or 2M") };
    let mut f = SMatrix::<f64, N, N>::zeros();
    let mut g = SMatrix::<f64, N, M>::zeros();
    let mut positions = [false; N];
    if N == M {
        for i in 0..M {
            g[(i, i)] = 1.0;
            positions[i] = true;
        }
    } else {
        for i in 0..M {
            f[(i, M + i)] = 1.0;
            g[(M + i, i)] = 1.0;
            positions[i] = true;
        }
    }
    (f, g, positions)
}

/// Tuning of a RES-CLF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResClfSettings {
    /// ε in (0, 1): smaller is faster convergence.
    pub epsilon: f64,
    /// c₃ in V̇ ≤ −(c₃/ε)V; `None` uses λ_min(Q)/λ_max(P).
    pub rate: Option<f64>,
    /// How the CARE is solved.
    pub care: CareSettings,
}

impl ResClfSettings {
    /// Checks every field: ε in (0, 1), the rate (if given) finite and positive, and the
    /// CARE's settings.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "epsilon",
            self.epsilon,
            self.epsilon > 0.0 && self.epsilon < 1.0,
            "in (0, 1)",
        )?;
        if let Some(rate) = self.rate {
            ParameterError::require_positive("rate", rate)?;
        }
        self.care.validate()
    }
}

impl Default for ResClfSettings {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl ResClfSettings {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        epsilon: 0.1,
        rate: None,
        care: CareSettings::DEFAULT,
    };
}

/// The CLF condition at one state: ψ₀ + ψ₁ᵀμ ≤ δ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClfCondition<const M: usize> {
    /// V_ε(η).
    pub value: f64,
    /// ψ₀ = L_fV_ε + (c₃/ε)V_ε.
    pub psi0: f64,
    /// ψ₁ = (L_gV_ε)ᵀ = 2GᵀP_εη.
    pub psi1: SVector<f64, M>,
}

/// A RES-CLF V_ε(η) = ηᵀP_εη for η̇ = Fη + Gμ, with η ∈ R^N and μ ∈ R^M. F enters only
/// through FᵀP_ε + P_εF, computed at set-up, so it is not kept (N × N words of RAM each in
/// the robot loop's static).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResClf<const N: usize, const M: usize> {
    g: SMatrix<f64, N, M>,
    p: SMatrix<f64, N, N>,
    p_epsilon: SMatrix<f64, N, N>,
    drift_form: SMatrix<f64, N, N>,
    decay: f64,
    care_residual: f64,
}

impl<const N: usize, const M: usize> ResClf<N, M> {
    /// All zero: the storage of a controller that is not set up yet, never evaluated.
    pub(crate) const UNSET: Self = Self {
        g: SMatrix::from_array_storage(ArrayStorage([[0.0; N]; M])),
        p: SMatrix::from_array_storage(ArrayStorage([[0.0; N]; N])),
        p_epsilon: SMatrix::from_array_storage(ArrayStorage([[0.0; N]; N])),
        drift_form: SMatrix::from_array_storage(ArrayStorage([[0.0; N]; N])),
        decay: 0.0,
        care_residual: 0.0,
    };

    /// Solves the CARE for (F, G, Q) and scales P by ε on the entries marked in
    /// `positions`.
    pub fn new(
        f: SMatrix<f64, N, N>,
        g: SMatrix<f64, N, M>,
        q: SMatrix<f64, N, N>,
        positions: [bool; N],
        settings: &ResClfSettings,
    ) -> Result<Self, ClfError> {
        let mut clf = Self::UNSET;
        clf.set_up(&f, &g, &q, positions, settings)?;
        Ok(clf)
    }

    /// [`ResClf::new`] where `self` lies (the walking controller's set-up in place): the same
    /// CLF, with the stack holding the CARE's workspace and two N × N buffers, not a copy of
    /// the CLF. On an error `self` is partly overwritten.
    // Out of line: set-up code, whose temporaries should leave the stack when it returns.
    #[inline(never)]
    pub(crate) fn set_up(
        &mut self,
        f: &SMatrix<f64, N, N>,
        g: &SMatrix<f64, N, M>,
        q: &SMatrix<f64, N, N>,
        positions: [bool; N],
        settings: &ResClfSettings,
    ) -> Result<(), ClfError> {
        settings.validate()?;
        let epsilon = settings.epsilon;
        let care = solve_care(f, g, q, &settings.care)?;
        let c3 = match settings.rate {
            Some(rate) => rate,
            None => {
                let not_finite = ClfError::Care(CareError::InvalidInput);
                let (q_min, _) = symmetric_eigenvalue_range(q).ok_or(not_finite)?;
                let (_, p_max) = symmetric_eigenvalue_range(&care.p).ok_or(not_finite)?;
                ParameterError::require_positive("lambda_min(Q)", q_min)?;
                q_min / p_max
            }
        };
        let scaling =
            SVector::<f64, N>::from_fn(|i, _| if positions[i] { 1.0 / epsilon } else { 1.0 });
        let mut s = SMatrix::<f64, N, N>::from_diagonal(&scaling);
        let mut t = SMatrix::<f64, N, N>::zeros();
        // Through the out-of-line kernels, in the order of the expressions they replace
        // (bit for bit): P_ε = (S · P) · S, then FᵀP_ε + P_εF with Fᵀ put in S's buffer.
        dense::mul(t.as_mut_slice(), s.as_slice(), care.p.as_slice(), N, N);
        dense::mul(
            self.p_epsilon.as_mut_slice(),
            t.as_slice(),
            s.as_slice(),
            N,
            N,
        );
        let p_epsilon = self.p_epsilon.as_slice();
        dense::transpose(s.as_mut_slice(), f.as_slice(), N);
        dense::mul(t.as_mut_slice(), s.as_slice(), p_epsilon, N, N);
        dense::mul(s.as_mut_slice(), p_epsilon, f.as_slice(), N, N);
        dense::add(self.drift_form.as_mut_slice(), t.as_slice(), s.as_slice());
        self.g = *g;
        self.p = care.p;
        self.decay = c3 / epsilon;
        self.care_residual = care.relative_residual;
        Ok(())
    }

    /// How many numbers a solution takes (`ResClf::write_solution`): P, P_ε and
    /// FᵀP_ε + P_εF (N × N each, column-major), c₃/ε and the CARE's relative residual.
    pub const SOLUTION_WORDS: usize = 3 * N * N + 2;

    /// Writes what [`ResClf::set_up`] solved into the first [`Self::SOLUTION_WORDS`] of
    /// `out`; false, writing nothing, if `out` is shorter.
    pub(crate) fn write_solution(&self, out: &mut [f64]) -> bool {
        let Some(out) = out.get_mut(..Self::SOLUTION_WORDS) else {
            return false;
        };
        let matrices = [&self.p, &self.p_epsilon, &self.drift_form];
        let words = matrices.iter().flat_map(|m| m.as_slice().iter().copied());
        let scalars = [self.decay, self.care_residual];
        for (o, w) in out.iter_mut().zip(words.chain(scalars)) {
            *o = w;
        }
        true
    }

    /// The CLF for (F, G) from a solution [`ResClf::write_solution`] wrote (the firmware's,
    /// solved when its image was built, F in its FᵀP_ε + P_εF) where `self` lies: none of
    /// the CARE's work. False, leaving `self` not usable, if `words` is shorter than
    /// [`Self::SOLUTION_WORDS`].
    pub(crate) fn read_solution(&mut self, g: &SMatrix<f64, N, M>, words: &[f64]) -> bool {
        let Some(words) = words.get(..Self::SOLUTION_WORDS) else {
            return false;
        };
        let Some((matrices, scalars)) = words.split_at_checked(3 * N * N) else {
            return false;
        };
        let targets = [&mut self.p, &mut self.p_epsilon, &mut self.drift_form];
        let entries = targets
            .into_iter()
            .flat_map(|m| m.as_mut_slice().iter_mut());
        for (o, w) in entries.zip(matrices) {
            *o = *w;
        }
        if let [decay, residual] = scalars {
            self.decay = *decay;
            self.care_residual = *residual;
        }
        self.g = *g;
        true
    }

    /// The CARE solution P (before ε-scaling).
    #[must_use]
    pub fn care_solution(&self) -> &SMatrix<f64, N, N> {
        &self.p
    }

    /// The relative CARE residual of [`Self::care_solution`].
    #[must_use]
    pub fn care_residual(&self) -> f64 {
        self.care_residual
    }

    /// P_ε = I_ε P I_ε.
    #[must_use]
    pub fn scaled_solution(&self) -> &SMatrix<f64, N, N> {
        &self.p_epsilon
    }

    /// The decay rate c₃/ε demanded of V.
    #[must_use]
    pub fn decay_rate(&self) -> f64 {
        self.decay
    }

    /// V_ε, ψ₀ and ψ₁ at η.
    pub fn condition(&self, eta: &SVector<f64, N>) -> Result<ClfCondition<M>, ClfStateError> {
        if let Some(index) = eta.iter().position(|v| !v.is_finite()) {
            return Err(ClfStateError::NonFinite { index });
        }
        let p_eta = self.p_epsilon * eta;
        let value = eta.dot(&p_eta);
        let lf_v = eta.dot(&(self.drift_form * eta));
        Ok(ClfCondition {
            value,
            psi0: lf_v + self.decay * value,
            psi1: self.g.transpose() * p_eta * 2.0,
        })
    }
}

/// Whether two runs of CARE-solution words are the same bit for bit (a NaN header word, a
/// setting's `None`, equal to itself): how the solved CLFs compare.
pub(crate) fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}
