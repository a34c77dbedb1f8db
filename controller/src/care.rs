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
use crate::dense;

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
        Self::DEFAULT
    }
}

impl CareSettings {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        shift: None,
        tolerance: 1e-14,
        max_iterations: 60,
    };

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

/// n × n buffers of scratch a solve uses: the doubling's eight, which the defect
/// correction also builds its inputs in.
const SCRATCH: usize = 8;

/// Solves FᵀP + PF − PGGᵀP + Q = 0 for the stabilising P (F − GGᵀP Hurwitz).
///
/// Generic only at its edges: the work is done by one copy of the code for every size, on
/// column-major slices of a workspace on the stack (eight N × N buffers and two N × M,
/// 4.5 KiB at N = 8, M = 4), every intermediate written into a buffer that is then reused.
/// So the set-up path needs neither a copy of the solver per size in flash nor a stack slot
/// per temporary. Every product, sum and inverse is formed in the order the nalgebra
/// expression it replaced associated it (left to right; the comments give each), so the
/// results are bit for bit those of that expression.
// Out of line, so that each size's workspace is on the stack only while that size is solved.
#[inline(never)]
pub fn solve_care<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    g: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    settings: &CareSettings,
) -> Result<CareSolution<N>, CareError> {
    let mut square = [[[0.0; N]; N]; SCRATCH];
    let mut wide = [[[0.0; N]; M]; 2];
    let mut p = SMatrix::<f64, N, N>::zeros();
    let (relative_residual, iterations) = solve(
        Shape { n: N, m: M },
        f.as_slice(),
        g.as_slice(),
        q.as_slice(),
        settings,
        p.as_mut_slice(),
        square.as_flattened_mut().as_flattened_mut(),
        wide.as_flattened_mut().as_flattened_mut(),
    )?;
    Ok(CareSolution {
        p,
        relative_residual,
        iterations,
    })
}

/// ‖FᵀP + PF − PGGᵀP + Q‖_F / (‖FᵀP‖_F + ‖PF‖_F + ‖PGGᵀP‖_F + ‖Q‖_F).
#[must_use]
pub fn care_relative_residual<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    g: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    p: &SMatrix<f64, N, N>,
) -> f64 {
    let mut square = [[[0.0; N]; N]; 2];
    let mut wide = [[[0.0; N]; M]; 2];
    relative_residual(
        Shape { n: N, m: M },
        f.as_slice(),
        g.as_slice(),
        q.as_slice(),
        p.as_slice(),
        square.as_flattened_mut().as_flattened_mut(),
        wide.as_flattened_mut().as_flattened_mut(),
    )
    .unwrap_or(f64::NAN)
}

/// The problem's sizes: F is n × n, G is n × m.
#[derive(Clone, Copy)]
struct Shape {
    n: usize,
    m: usize,
}

/// `$name`s: disjoint n × n buffers from the front of `$work`; a workspace too small
/// returns `$error` (never: the callers size it).
macro_rules! buffers {
    ($work:expr, $n:expr, $error:expr, [$($name:ident),+]) => {
        let mut chunks = $work.chunks_exact_mut(($n * $n).max(1));
        $(let Some($name) = chunks.next() else { return Err($error) };)+
    };
}

/// The solve on slices: `p` receives the solution; returns its relative residual and the
/// doubling steps taken. `work` holds [`SCRATCH`] n × n buffers, `wide` two n × m.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn solve(
    shape: Shape,
    f: &[f64],
    g: &[f64],
    q: &[f64],
    settings: &CareSettings,
    p: &mut [f64],
    work: &mut [f64],
    wide: &mut [f64],
) -> Result<(f64, usize), CareError> {
    let n = shape.n;
    let invalid = CareError::InvalidInput;
    let finite = |values: &[f64]| values.iter().all(|v| v.is_finite());
    if !finite(f) || !finite(g) || !finite(q) {
        return Err(invalid);
    }
    settings.validate().map_err(CareError::Settings)?;
    {
        buffers!(work, n, invalid, [b0, b1, b2]);
        // (Q − Qᵀ).norm() > 1e-12 · Q.norm().max(1)
        dense::transpose(b0, q, n);
        dense::sub(b1, q, b0);
        if dense::norm(b1, n) > 1e-12 * dense::norm(q, n).max(1.0) {
            return Err(CareError::AsymmetricWeight);
        }
        // The doubling's inputs: F, G · Gᵀ, Q.
        dense::copy(b0, f);
        gram(shape, g, b1, wide)?;
        dense::copy(b2, q);
    }
    let shift = settings.shift.unwrap_or(1.0 + dense::norm(f, n));
    let mut iterations = doubling(n, shift, settings, work)?;
    {
        buffers!(work, n, invalid, [limit]);
        dense::copy(p, limit);
    }
    let mut residual = relative_residual(shape, f, g, q, p, work, wide)?;
    // Defect correction: P + X solves the CARE iff X solves the CARE of the closed loop
    // F − GGᵀP with the (tiny, indefinite) residual as weight. One or two passes recover the
    // digits ill-conditioned problems (large P) lose in the first.
    for _pass in 0..2 {
        {
            buffers!(work, n, invalid, [b0, b1, b2, b3, b4, b5]);
            // The doubling's inputs: F − (GGᵀ · P), G · Gᵀ, and (D + Dᵀ) · 0.5 with
            // D = FᵀP + PF − PGGᵀP + Q.
            gram(shape, g, b1, wide)?;
            dense::mul(b3, b1, p, n, n);
            dense::sub(b0, f, b3);
            residual_matrix(shape, f, g, q, p, b4, b3, b5, wide)?;
            dense::transpose(b3, b4, n);
            dense::add(b5, b4, b3);
            dense::scale(b2, b5, 0.5);
        }
        let Ok(steps) = doubling(n, shift, settings, work) else {
            break;
        };
        let Some((candidate, rest)) = work.split_at_mut_checked(n * n) else {
            return Err(invalid);
        };
        // P + X
        dense::add_assign(candidate, p);
        let candidate_residual = relative_residual(shape, f, g, q, candidate, rest, wide)?;
        // A NaN residual fails this comparison too.
        if candidate_residual.partial_cmp(&residual) != Some(core::cmp::Ordering::Less) {
            break;
        }
        dense::copy(p, candidate);
        residual = candidate_residual;
        iterations += steps;
    }
    buffers!(work, n, invalid, [scratch]);
    if !dense::is_positive_definite(p, scratch, n) {
        return Err(CareError::NotPositiveDefinite);
    }
    Ok((residual, iterations))
}

/// G · Gᵀ into `out` (Gᵀ in `wide`'s second n × m).
fn gram(shape: Shape, g: &[f64], out: &mut [f64], wide: &mut [f64]) -> Result<(), CareError> {
    let Shape { n, m } = shape;
    let Some((_, gt)) = wide.split_at_mut_checked(n * m) else {
        return Err(CareError::InvalidInput);
    };
    dense::transpose(gt, g, n);
    dense::mul(out, g, gt, n, m);
    Ok(())
}

/// The doubling iteration proper. On entry the first three n × n buffers of `work` hold F,
/// GGᵀ and Q (they are consumed); on return the first holds the symmetric limit of Hₖ.
/// Returns the steps taken. `work` holds [`SCRATCH`] n × n buffers.
#[inline(never)]
fn doubling(
    n: usize,
    shift: f64,
    settings: &CareSettings,
    work: &mut [f64],
) -> Result<usize, CareError> {
    let singular = CareError::SingularShift { shift };
    buffers!(
        work,
        n,
        CareError::InvalidInput,
        [b0, b1, b2, b3, b4, b5, b6, b7]
    );
    let (f, gram, q) = (b0, b1, b2);
    // Cayley transform of the Hamiltonian [F, −GGᵀ; −Q, −Fᵀ] with shift r.
    // F_r = F − I·r (b4), F_r⁻¹ (b5)
    dense::identity(b3, n);
    dense::scale_assign(b3, shift);
    dense::sub(b4, f, b3);
    dense::copy(b5, b4);
    if !dense::invert(b5, b3, n) {
        return Err(singular);
    }
    // W = (F_rᵀ + (Q · F_r⁻¹) · GGᵀ)⁻¹ (in F's buffer, b0)
    dense::mul(b3, q, b5, n, n);
    dense::mul(b6, b3, gram, n, n);
    dense::transpose(b3, b4, n);
    let w = f;
    dense::add(w, b3, b6);
    if !dense::invert(w, b3, n) {
        return Err(singular);
    }
    // V = (F_r + (GGᵀ · F_r⁻ᵀ) · Q)⁻¹ (b7)
    dense::transpose(b3, b5, n);
    dense::mul(b6, gram, b3, n, n);
    dense::mul(b3, b6, q, n, n);
    dense::add(b7, b4, b3);
    if !dense::invert(b7, b3, n) {
        return Err(singular);
    }
    let two_r = 2.0 * shift;
    // A = I + V · 2r (b6)
    dense::scale(b3, b7, two_r);
    dense::identity(b4, n);
    dense::add(b6, b4, b3);
    // G = ((F_r⁻¹ · GGᵀ) · W) · 2r (b7)
    dense::mul(b3, b5, gram, n, n);
    dense::mul(b4, b3, w, n, n);
    dense::scale(b7, b4, two_r);
    // H = ((W · Q) · F_r⁻¹) · 2r (in GGᵀ's buffer, b1)
    dense::mul(b3, w, q, n, n);
    dense::mul(b4, b3, b5, n, n);
    let h = gram;
    dense::scale(h, b4, two_r);
    let (a, g) = (b6, b7);
    // Free from here: b0 (W), b2 (Q), b3, b4, b5 (F_r⁻¹).
    let (b0, b2) = (w, q);

    let mut iterations = 0;
    let mut change = f64::INFINITY;
    while change > settings.tolerance {
        if iterations == settings.max_iterations {
            return Err(CareError::NotConverged { iterations, change });
        }
        iterations += 1;
        let not_regular = CareError::SingularIteration {
            iteration: iterations,
        };
        // (I + G · H)⁻¹ (b3)
        dense::mul(b0, g, h, n, n);
        dense::identity(b2, n);
        dense::add(b3, b2, b0);
        if !dense::invert(b3, b0, n) {
            return Err(not_regular);
        }
        // A · (I + GH)⁻¹ (b0), Aᵀ (b2)
        dense::mul(b0, a, b3, n, n);
        dense::transpose(b2, a, n);
        // G ← G + ((A(I + GH)⁻¹) · G) · Aᵀ
        dense::mul(b4, b0, g, n, n);
        dense::mul(b5, b4, b2, n, n);
        dense::add_assign(g, b5);
        // H_next = H + ((Aᵀ · H) · (I + GH)⁻¹) · A (b5)
        dense::mul(b4, b2, h, n, n);
        dense::mul(b5, b4, b3, n, n);
        dense::mul(b4, b5, a, n, n);
        dense::add(b5, h, b4);
        // ‖H_next − H‖ / max(‖H_next‖, MIN_POSITIVE)
        dense::sub(b4, b5, h);
        change = dense::norm(b4, n) / dense::norm(b5, n).max(f64::MIN_POSITIVE);
        if !change.is_finite() {
            return Err(not_regular);
        }
        dense::copy(h, b5);
        // A ← (A(I + GH)⁻¹) · A
        dense::mul(b4, b0, a, n, n);
        dense::copy(a, b4);
    }
    // (H + Hᵀ) · 0.5 into the first buffer (b0).
    dense::transpose(b2, h, n);
    dense::add(b3, h, b2);
    dense::scale(b0, b3, 0.5);
    Ok(iterations)
}

/// FᵀP + PF − PGGᵀP + Q into `out`, summed left to right; `t`, `u` and `wide` are scratch.
#[allow(clippy::too_many_arguments)]
fn residual_matrix(
    shape: Shape,
    f: &[f64],
    g: &[f64],
    q: &[f64],
    p: &[f64],
    out: &mut [f64],
    t: &mut [f64],
    u: &mut [f64],
    wide: &mut [f64],
) -> Result<(), CareError> {
    let Shape { n, m } = shape;
    let Some((pg, gt)) = wide.split_at_mut_checked(n * m) else {
        return Err(CareError::InvalidInput);
    };
    // ((P · G) · Gᵀ) · P (u)
    dense::mul(pg, p, g, n, n);
    dense::transpose(gt, g, n);
    dense::mul(t, pg, gt, n, m);
    dense::mul(u, t, p, n, n);
    // ((Fᵀ · P + P · F) − PGGᵀP) + Q
    dense::transpose(t, f, n);
    dense::mul(out, t, p, n, n);
    dense::mul(t, p, f, n, n);
    dense::add_assign(out, t);
    dense::sub_assign(out, u);
    dense::add_assign(out, q);
    Ok(())
}

/// The relative residual of P on slices; `square` holds two n × n buffers, `wide` two
/// n × m.
#[inline(never)]
fn relative_residual(
    shape: Shape,
    f: &[f64],
    g: &[f64],
    q: &[f64],
    p: &[f64],
    square: &mut [f64],
    wide: &mut [f64],
) -> Result<f64, CareError> {
    let Shape { n, m } = shape;
    buffers!(square, n, CareError::InvalidInput, [linear, t]);
    let Some((pg, pgt)) = wide.split_at_mut_checked(n * m) else {
        return Err(CareError::InvalidInput);
    };
    // Fᵀ · P, its norm, then + P · F
    dense::transpose(t, f, n);
    dense::mul(linear, t, p, n, n);
    let ft_p = dense::norm(linear, n);
    dense::mul(t, p, f, n, n);
    let p_f = dense::norm(t, n);
    dense::add_assign(linear, t);
    // (P · G) · (P · G)ᵀ
    dense::mul(pg, p, g, n, n);
    dense::transpose(pgt, pg, n);
    dense::mul(t, pg, pgt, n, m);
    let quadratic = dense::norm(t, n);
    // ((FᵀP + PF) − PGGᵀP) + Q
    dense::sub_assign(linear, t);
    dense::add_assign(linear, q);
    let scale = ft_p + p_f + quadratic + dense::norm(q, n);
    Ok(dense::norm(linear, n) / scale.max(f64::MIN_POSITIVE))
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
