//! The continuous algebraic Riccati equation (4.15), FᵀP + PF − PGGᵀP + Q = 0, solved by the
//! structure-preserving doubling algorithm (SDA) of Chu, Fan and Lin (2005).
//!
//! Owns the solver and its residual check; [`crate::clf`] turns the solution into a RES-CLF.
//!
//! # Why SDA, and where it runs
//!
//! SDA works on N×N matrices only (a Cayley transform of the Hamiltonian followed by
//! doubling), needs no stabilising initial gain (Newton–Kleinman does, and the output
//! dynamics (4.14) are chains of integrators with no stable start), and converges
//! quadratically: ten or so iterations of a few N×N inversions. It is `no_std` and
//! allocation-free, so it runs wherever the controller is constructed — once at set-up, on
//! the host for simulation and on the microcontroller at boot — and a retuned Q never needs
//! a host-generated table. It is not called per control tick.

use core::fmt;

use nalgebra::SMatrix;

use crate::ParameterError;
use crate::dense::fixed::{
    add, identity, inverse, is_positive_definite, mul, norm, scale, sub, transpose,
};

/// Settings of the doubling iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CareSettings {
    /// Cayley shift r > 0; F − rI must be invertible. `None` picks r = 1 + ‖F‖_F, which
    /// keeps every eigenvalue of F away from r.
    pub shift: Option<f64>,
    /// Stop when successive iterates differ by at most this, relative to ‖P‖.
    pub tolerance: f64,
    /// Iteration cap; doubling converges quadratically, so 60 is generous.
    pub max_iterations: usize,
}

impl Default for CareSettings {
    fn default() -> Self {
        Self {
            shift: None,
            tolerance: 1e-14,
            max_iterations: 60,
        }
    }
}

impl CareSettings {
    /// Checks every field: the shift (if given) and the tolerance finite and positive, at
    /// least one iteration.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if let Some(shift) = self.shift {
            ParameterError::require_positive("care.shift", shift)?;
        }
        ParameterError::require_positive("care.tolerance", self.tolerance)?;
        ParameterError::require(
            "care.max_iterations",
            self.max_iterations as f64,
            self.max_iterations >= 1,
            ">= 1",
        )
    }
}

/// Why the CARE could not be solved.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CareError {
    /// F, G or Q holds NaN or infinity.
    InvalidInput,
    /// A setting is out of range.
    Settings(ParameterError),
    /// Q is not symmetric.
    AsymmetricWeight,
    /// F − rI or a Cayley-transform matrix is singular: choose another shift.
    SingularShift {
        /// The shift r that was used.
        shift: f64,
    },
    /// I + GₖHₖ became singular at this doubling step (the pair (F, G) is probably not
    /// stabilisable, or Q is not positive semi-definite).
    SingularIteration {
        /// The doubling step.
        iteration: usize,
    },
    /// The iteration cap was reached.
    NotConverged {
        /// Steps taken.
        iterations: usize,
        /// Relative change in the last step.
        change: f64,
    },
    /// The limit is not symmetric positive definite, so it is not a Lyapunov matrix.
    NotPositiveDefinite,
}

impl fmt::Display for CareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput => write!(f, "F, G or Q is not finite"),
            Self::Settings(e) => write!(f, "{e}"),
            Self::AsymmetricWeight => write!(f, "Q is not symmetric"),
            Self::SingularShift { shift } => {
                write!(f, "F - rI is singular for the shift r = {shift}")
            }
            Self::SingularIteration { iteration } => {
                write!(f, "I + G_k H_k is singular at doubling step {iteration}")
            }
            Self::NotConverged { iterations, change } => write!(
                f,
                "no convergence in {iterations} doubling steps (last relative change {change:e})"
            ),
            Self::NotPositiveDefinite => write!(f, "the limit is not positive definite"),
        }
    }
}

impl core::error::Error for CareError {}

/// The stabilising solution P of the CARE and how well it satisfies it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CareSolution<const N: usize> {
    /// P = Pᵀ > 0.
    pub p: SMatrix<f64, N, N>,
    /// ‖FᵀP + PF − PGGᵀP + Q‖_F divided by the sum of the Frobenius norms of its terms.
    pub relative_residual: f64,
    /// Doubling steps taken.
    pub iterations: usize,
}

/// Solves FᵀP + PF − PGGᵀP + Q = 0 for the stabilising P (F − GGᵀP Hurwitz).
pub fn solve_care<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    g: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    settings: &CareSettings,
) -> Result<CareSolution<N>, CareError> {
    let finite = |values: &[f64]| values.iter().all(|v| v.is_finite());
    if !finite(f.as_slice()) || !finite(g.as_slice()) || !finite(q.as_slice()) {
        return Err(CareError::InvalidInput);
    }
    settings.validate().map_err(CareError::Settings)?;
    if norm(&sub(q, &transpose(q))) > 1e-12 * norm(q).max(1.0) {
        return Err(CareError::AsymmetricWeight);
    }
    let shift = settings.shift.unwrap_or(1.0 + norm(f));
    let gram = mul(g, &transpose(g));
    let (mut p, mut iterations) = doubling(f, &gram, q, shift, settings)?;
    let mut residual = care_relative_residual(f, g, q, &p);
    // Defect correction: P + X solves the CARE iff X solves the CARE of the closed loop
    // F − GGᵀP with the (tiny, indefinite) residual as weight. One or two passes recover
    // the digits ill-conditioned problems (large P) lose in the first.
    for _pass in 0..2 {
        let closed_loop = sub(f, &mul(&gram, &p));
        let defect = residual_matrix(f, g, q, &p);
        let defect = scale(&add(&defect, &transpose(&defect)), 0.5);
        let Ok((correction, steps)) = doubling(&closed_loop, &gram, &defect, shift, settings)
        else {
            break;
        };
        let candidate = add(&p, &correction);
        let candidate_residual = care_relative_residual(f, g, q, &candidate);
        // A NaN residual fails this comparison too.
        if candidate_residual.partial_cmp(&residual) != Some(core::cmp::Ordering::Less) {
            break;
        }
        p = candidate;
        residual = candidate_residual;
        iterations += steps;
    }
    if !is_positive_definite(&p) {
        return Err(CareError::NotPositiveDefinite);
    }
    Ok(CareSolution {
        p,
        relative_residual: residual,
        iterations,
    })
}

/// The doubling iteration proper on (F, GGᵀ, Q): the symmetric limit of Hₖ and the steps
/// taken.
///
/// Every product is written in the order the nalgebra expression it replaced associated it
/// (left to right), so the iterates are bit for bit those of that expression.
fn doubling<const N: usize>(
    f: &SMatrix<f64, N, N>,
    gram: &SMatrix<f64, N, N>,
    q: &SMatrix<f64, N, N>,
    shift: f64,
    settings: &CareSettings,
) -> Result<(SMatrix<f64, N, N>, usize), CareError> {
    let identity = identity::<N>();

    // Cayley transform of the Hamiltonian [F, −GGᵀ; −Q, −Fᵀ] with shift r.
    let f_shifted = sub(f, &scale(&identity, shift));
    let singular = CareError::SingularShift { shift };
    let f_shifted_inv = inverse(&f_shifted).ok_or(singular)?;
    // W = (F_rᵀ + Q F_r⁻¹ GGᵀ)⁻¹, V = (F_r + GGᵀ F_r⁻ᵀ Q)⁻¹.
    let w = inverse(&add(
        &transpose(&f_shifted),
        &mul(&mul(q, &f_shifted_inv), gram),
    ))
    .ok_or(singular)?;
    let v = inverse(&add(
        &f_shifted,
        &mul(&mul(gram, &transpose(&f_shifted_inv)), q),
    ))
    .ok_or(singular)?;
    let two_r = 2.0 * shift;
    let mut a_k = add(&identity, &scale(&v, two_r));
    let mut g_k = scale(&mul(&mul(&f_shifted_inv, gram), &w), two_r);
    let mut h_k = scale(&mul(&mul(&w, q), &f_shifted_inv), two_r);

    let mut iterations = 0;
    let mut change = f64::INFINITY;
    while change > settings.tolerance {
        if iterations == settings.max_iterations {
            return Err(CareError::NotConverged { iterations, change });
        }
        iterations += 1;
        let inner =
            inverse(&add(&identity, &mul(&g_k, &h_k))).ok_or(CareError::SingularIteration {
                iteration: iterations,
            })?;
        // A_{k+1} = A (I + GH)⁻¹ A; G_{k+1} = G + A (I + GH)⁻¹ G Aᵀ;
        // H_{k+1} = H + Aᵀ H (I + GH)⁻¹ A.
        let a_inner = mul(&a_k, &inner);
        let a_t = transpose(&a_k);
        let a_next = mul(&a_inner, &a_k);
        let g_next = add(&g_k, &mul(&mul(&a_inner, &g_k), &a_t));
        let h_next = add(&h_k, &mul(&mul(&mul(&a_t, &h_k), &inner), &a_k));
        change = norm(&sub(&h_next, &h_k)) / norm(&h_next).max(f64::MIN_POSITIVE);
        if !change.is_finite() {
            return Err(CareError::SingularIteration {
                iteration: iterations,
            });
        }
        a_k = a_next;
        g_k = g_next;
        h_k = h_next;
    }

    Ok((scale(&add(&h_k, &transpose(&h_k)), 0.5), iterations))
}

/// FᵀP + PF − PGGᵀP + Q, summed left to right.
fn residual_matrix<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    g: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    p: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    let quadratic = mul(&mul(&mul(p, g), &transpose(g)), p);
    let linear = add(&mul(&transpose(f), p), &mul(p, f));
    add(&sub(&linear, &quadratic), q)
}

/// ‖FᵀP + PF − PGGᵀP + Q‖_F / (‖FᵀP‖_F + ‖PF‖_F + ‖PGGᵀP‖_F + ‖Q‖_F).
#[must_use]
pub fn care_relative_residual<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    g: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    p: &SMatrix<f64, N, N>,
) -> f64 {
    let ft_p = mul(&transpose(f), p);
    let p_f = mul(p, f);
    let pg = mul(p, g);
    let quadratic = mul(&pg, &transpose(&pg));
    let residual = add(&sub(&add(&ft_p, &p_f), &quadratic), q);
    let scale = norm(&ft_p) + norm(&p_f) + norm(&quadratic) + norm(q);
    norm(&residual) / scale.max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    /// The double integrator with Q = I has the closed-form solution
    /// P = [[√3, 1], [1, √3]].
    #[test]
    fn double_integrator_matches_closed_form() {
        let f = Matrix2::new(0.0, 1.0, 0.0, 0.0);
        let g = Vector2::new(0.0, 1.0);
        let q = Matrix2::identity();
        let solution = solve_care(&f, &g, &q, &CareSettings::default()).unwrap();
        let s3 = 3.0_f64.sqrt();
        let expected = Matrix2::new(s3, 1.0, 1.0, s3);
        assert!((solution.p - expected).norm() < 1e-13, "{}", solution.p);
        assert!(solution.relative_residual < 1e-14);
    }

    #[test]
    fn non_finite_and_asymmetric_inputs_are_rejected() {
        let f = Matrix2::new(0.0, 1.0, 0.0, 0.0);
        let g = Vector2::new(0.0, 1.0);
        let mut q = Matrix2::identity();
        q[(0, 1)] = 0.5;
        assert_eq!(
            solve_care(&f, &g, &q, &CareSettings::default()),
            Err(CareError::AsymmetricWeight)
        );
        q[(0, 1)] = f64::NAN;
        assert_eq!(
            solve_care(&f, &g, &q, &CareSettings::default()),
            Err(CareError::InvalidInput)
        );
    }

    /// An unstabilisable pair (an unstable mode the input cannot reach) has no stabilising
    /// solution; the solver must say so rather than return garbage.
    #[test]
    fn unstabilisable_pair_is_reported() {
        let f = Matrix2::new(1.0, 0.0, 0.0, -1.0);
        let g = Vector2::new(0.0, 1.0);
        let q = Matrix2::identity();
        assert!(solve_care(&f, &g, &q, &CareSettings::default()).is_err());
    }
}
