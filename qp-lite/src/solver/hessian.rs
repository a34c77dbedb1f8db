//! Stage 2 of a solve: H̄ = DHD + ρÃ_eqᵀÃ_eq with the smallest weight ρ on the ladder that
//! makes it definite, eliminated once into H̄ = L̂DL̂ᵀ with L̂⁻¹ alongside (the module doc of
//! `solver` says why the augmentation leaves the answer where it is).
//!
//! Owns the weight ladder, H̄ and f̄, the elimination and its pivot tolerance, and the probes
//! for non-finite or asymmetric H. Does not own the scaled rows it augments with
//! (`equilibrate.rs`) nor J = L⁻ᵀ, which `factors.rs` builds from the elimination.

use super::Solver;
use crate::kernels::axpy;
use crate::problem::{Problem, symmetric_within};

/// What [`Solver::factor_augmented_hessian`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Factorization {
    Definite,
    /// The elimination at the last weight tried met a pivot that is not clearly positive.
    NotDefinite {
        pivot: usize,
    },
    /// Non-finite or asymmetric data: validate the problem to say which.
    Suspicious,
}

/// Augmented-Lagrangian weights ρ tried after ρ = 1, as multiples of s = max(1, max|H̃ᵢⱼ|)
/// (H̃ = DHD, equilibrated).
///
/// For a positive semi-definite H, ρ = 1 works in exact arithmetic. An indefinite H that is
/// definite on null(A_eq) needs ρ > ρ₀ for some ρ₀ (Finsler's lemma), and with the
/// unit-norm rows Ñ of the equalities, ρ₀ ≤ (‖H̃‖ + ‖H̃‖²/μ)/σ², μ the least eigenvalue of
/// H̃ on null(Ñ) and σ the least singular value of Ñ. The ladder reaches 1e7·s, and
/// ‖H̃‖₂ ≤ N·s, so it covers every problem with N + N²s/μ < 1e7σ² (H = diag(1, −1e7) with
/// x₁ fixed, equilibrated to diag(1, −1): ρ₀ = 1, solved at 10s). A problem beyond that is
/// within about 1e-7 (relative) of not being strictly convex and is refused as
/// [`Status::NotStrictlyConvex`](crate::status::Status::NotStrictlyConvex); so is one whose
/// μ falls below the elimination's pivot tolerance, `PIVOT_TOLERANCE` times H̄'s largest
/// diagonal entry (about ρ).
const AUGMENTATION_LADDER: [f64; 4] = [10.0, 1e3, 1e5, 1e7];

/// An elimination pivot below this fraction of the largest diagonal entry counts as zero.
const PIVOT_TOLERANCE: f64 = 1e-13;

impl<const N: usize, const ME: usize, const MI: usize> Solver<N, ME, MI> {
    /// Forms H̄ = DHD + ρÃ_eqᵀÃ_eq for increasing ρ until its elimination succeeds. On the
    /// first pass it also probes H and f̄ for non-finite values and H for asymmetry.
    pub(super) fn factor_augmented_hessian(
        &mut self,
        problem: &Problem<N, ME, MI>,
    ) -> Factorization {
        let sound = self.augment_with(problem, 1.0);
        // NaN compares false, so a NaN-tainted symmetry test also trips this.
        if !sound {
            return Factorization::Suspicious;
        }
        match eliminate_in_place(&mut self.elimination, &mut self.inverse_sqrt_pivot) {
            Ok(()) => {
                self.rho = 1.0;
                Factorization::Definite
            }
            Err(pivot) if ME == 0 => Factorization::NotDefinite { pivot },
            Err(pivot) => self.factor_with_larger_weights(problem, pivot),
        }
    }

    /// The rest of [`AUGMENTATION_LADDER`], for an H that is not positive semi-definite.
    #[cold]
    #[inline(never)]
    fn factor_with_larger_weights(
        &mut self,
        problem: &Problem<N, ME, MI>,
        mut pivot: usize,
    ) -> Factorization {
        let mut largest = 1.0_f64;
        for (h_row, s_row) in problem.hessian.iter().zip(&self.col_scale) {
            for (h, s_col) in h_row.iter().zip(&self.col_scale) {
                largest = largest.max(libm::fabs(h * (s_row * s_col)));
            }
        }
        for factor in AUGMENTATION_LADDER {
            let rho = largest * factor;
            if !rho.is_finite() {
                break;
            }
            self.augment_with(problem, rho);
            match eliminate_in_place(&mut self.elimination, &mut self.inverse_sqrt_pivot) {
                Ok(()) => {
                    self.rho = rho;
                    return Factorization::Definite;
                }
                Err(failed) => pivot = failed,
            }
        }
        Factorization::NotDefinite { pivot }
    }

    /// [`augment`] on this solver's data with weight `rho`.
    fn augment_with(&mut self, problem: &Problem<N, ME, MI>, rho: f64) -> bool {
        augment(
            problem,
            &self.col_scale,
            &self.eq_normal,
            &self.eq_bound,
            rho,
            self.settings.symmetry_tolerance,
            &mut self.elimination,
            &mut self.lin,
        )
    }
}

/// H̄ = DHD + ρÑ_eqᵀÑ_eq and f̄ = Df − ρÑ_eqᵀb̃_eq (Ñ, b̃ the scaled equalities). False if
/// H or f̄ holds NaN or infinity, or H is not symmetric to `tolerance`.
// Out of line (as is `eliminate_in_place`): inlined into `solve`, both made the whole solve
// 1.5–2.5 % slower in interleaved runs, from register pressure in the larger function.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn augment<const N: usize, const ME: usize, const MI: usize>(
    problem: &Problem<N, ME, MI>,
    scale: &[f64; N],
    eq_normal: &[[f64; N]; ME],
    eq_bound: &[f64; ME],
    rho: f64,
    tolerance: f64,
    hbar: &mut [[f64; N]; N],
    lin_out: &mut [f64; N],
) -> bool {
    // √ρ·ñ, so that ρñ_rñ_c is one product of two factors whichever triangle it
    // lands in: H̄ comes out exactly symmetric, which the elimination relies on.
    let root = fpu_sqrt::sqrt(rho);
    let mut weighted = [[0.0; N]; ME];
    for (w, normal) in weighted.iter_mut().zip(eq_normal) {
        for (w_k, n_k) in w.iter_mut().zip(normal) {
            *w_k = root * n_k;
        }
    }
    // DHD + Σ (√ρñ_e)(√ρñ_e)ᵀ by whole rows, probed for NaN and infinity on the way
    // (0·v is NaN exactly when v is). Each entry is the same products in the same
    // order as its mirror image, so a symmetric H gives a bitwise symmetric H̄.
    let mut probe_rows = [0.0; N];
    for ((row, h_row), s_row) in hbar.iter_mut().zip(&problem.hessian).zip(scale) {
        for ((value, h), s_col) in row.iter_mut().zip(h_row).zip(scale) {
            *value = h * (s_row * s_col);
        }
    }
    for (r, row) in hbar.iter_mut().enumerate() {
        for w in &weighted {
            axpy(row, w[r], w);
        }
        for (p, value) in probe_rows.iter_mut().zip(row.iter()) {
            *p += value * 0.0;
        }
    }
    let mut probe = probe_rows.iter().sum::<f64>();
    // The elimination needs H̄ exactly symmetric. A symmetric H (the usual case) only
    // needs confirming; otherwise H must be symmetric to tolerance, and H̄ is
    // replaced by its symmetric part.
    let mut mirrored = true;
    for r in 0..N {
        for c in 0..r {
            mirrored &= problem.hessian[r][c] == problem.hessian[c][r];
        }
    }
    let mut symmetric = true;
    if !mirrored {
        for r in 0..N {
            for c in 0..r {
                let (lower, upper) = (problem.hessian[r][c], problem.hessian[c][r]);
                symmetric &= symmetric_within(upper, lower, tolerance);
                let value = 0.5 * (hbar[r][c] + hbar[c][r]);
                hbar[r][c] = value;
                hbar[c][r] = value;
            }
        }
    }
    let mut lin = [0.0; N];
    for ((l, f), s) in lin.iter_mut().zip(&problem.linear).zip(scale) {
        *l = f * s;
    }
    for (w, bound) in weighted.iter().zip(eq_bound) {
        axpy(&mut lin, -root * bound, w);
    }
    for l in &lin {
        probe += l * 0.0;
    }
    *lin_out = lin;
    symmetric && probe == 0.0
}

/// Gaussian elimination of the symmetric positive definite `a` (row-major, both triangles),
/// carried out on `[a | I]` in one array: step k subtracts multiples of row k from the rows
/// below it, and the identity's half of each row is kept in the columns the elimination has
/// just zeroed. It leaves row c of L̂⁻¹ left of the diagonal of row c (a = L̂DL̂ᵀ, L̂ unit
/// lower triangular), D_c on it, and D^{-1/2} in `inverse_sqrt_pivot`. Fails with the index
/// of the first pivot that is not clearly positive.
///
/// Every update is a whole-row axpy, and each step waits for one division: no square root
/// and no short reductions on the critical path, which is what a 12×12 Cholesky factor and
/// a separate triangular inverse spend their time on.
#[inline(never)]
fn eliminate_in_place<const N: usize>(
    a: &mut [[f64; N]; N],
    inverse_sqrt_pivot: &mut [f64; N],
) -> Result<(), usize> {
    let mut largest = 0.0_f64;
    for (k, row) in a.iter().enumerate() {
        largest = largest.max(libm::fabs(row[k]));
    }
    if largest == 0.0 && N > 0 {
        return Err(0);
    }
    for k in 0..N {
        let pivot = a[k][k];
        if pivot.is_nan() || pivot <= PIVOT_TOLERANCE * largest {
            return Err(k);
        }
        let inverse = 1.0 / pivot;
        inverse_sqrt_pivot[k] = 1.0 / fpu_sqrt::sqrt(pivot);
        let pivot_row = a[k];
        for row in a.iter_mut().skip(k + 1) {
            let multiplier = row[k] * inverse;
            axpy(row, -multiplier, &pivot_row);
            // The identity's half: e_i − m·(row k of L̂⁻¹), whose entry k is −m.
            row[k] = -multiplier;
        }
    }
    Ok(())
}
