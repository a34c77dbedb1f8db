//! Eigenvalues of small symmetric matrices by cyclic Jacobi rotations.
//!
//! nalgebra's `SymmetricEigen` needs type-level dimensions that generic const sizes do not
//! provide, and the RES-CLF only needs λ_min and λ_max once at set-up, so a plain Jacobi
//! sweep (accurate to rounding, no allocation) is the simpler tool. Like the CARE it runs
//! on a column-major slice with the size passed at run time (one copy of the code for every
//! size, no indexing that could panic), in the order of operations of the nalgebra-indexed
//! loops it replaced, so its results are bit for bit theirs.

use nalgebra::SMatrix;

use crate::dense;

/// Smallest and largest eigenvalue of the symmetric matrix `m` (its upper triangle is
/// ignored only up to rounding: pass a symmetric matrix). `None` if `m` is not finite or
/// the sweeps do not converge.
pub(crate) fn symmetric_eigenvalue_range<const N: usize>(
    m: &SMatrix<f64, N, N>,
) -> Option<(f64, f64)> {
    let mut a = SMatrix::<f64, N, N>::zeros();
    let mut t = SMatrix::<f64, N, N>::zeros();
    eigenvalue_range(m.as_slice(), a.as_mut_slice(), t.as_mut_slice(), N)
}

/// The range on slices: `a` and `t` are n × n scratch.
#[inline(never)]
fn eigenvalue_range(m: &[f64], a: &mut [f64], t: &mut [f64], n: usize) -> Option<(f64, f64)> {
    if n == 0 || m.len() != n * n || !m.iter().all(|v| v.is_finite()) {
        return None;
    }
    // (m + mᵀ) · 0.5
    dense::transpose(t, m, n);
    dense::add(a, m, t);
    dense::scale_assign(a, 0.5);
    let scale = dense::norm(a, n).max(f64::MIN_POSITIVE);
    let at = |a: &[f64], r: usize, c: usize| a.get(c * n + r).copied().unwrap_or(0.0);
    for _sweep in 0..64 {
        let mut off = 0.0;
        for p in 0..n {
            for q in p + 1..n {
                off += at(a, p, q) * at(a, p, q);
            }
        }
        if fpu_sqrt::sqrt(off) <= 1e-15 * scale {
            let mut diagonal = (0..n).map(|i| at(a, i, i));
            let first = diagonal.next()?;
            let (lo, hi) = diagonal.fold((first, first), |(lo, hi), d| (lo.min(d), hi.max(d)));
            return Some((lo, hi));
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = at(a, p, q);
                if apq == 0.0 {
                    continue;
                }
                // Rotation angle that zeroes a[p][q] (Golub & Van Loan, alg. 8.4.1).
                let tau = (at(a, q, q) - at(a, p, p)) / (2.0 * apq);
                let t = libm::copysign(1.0, tau) / (tau.abs() + fpu_sqrt::sqrt(1.0 + tau * tau));
                let c = 1.0 / fpu_sqrt::sqrt(1.0 + t * t);
                let s = t * c;
                // Columns p and q (p < q): a[:, p], a[:, q].
                let (left, right) = a.split_at_mut_checked(q * n)?;
                let col_p = left.get_mut(p * n..p * n + n)?;
                let col_q = right.get_mut(..n)?;
                for (akp, akq) in col_p.iter_mut().zip(col_q.iter_mut()) {
                    let (x, y) = (*akp, *akq);
                    *akp = c * x - s * y;
                    *akq = s * x + c * y;
                }
                // Rows p and q, column by column.
                for col in a.chunks_exact_mut(n) {
                    let (x, y) = (col.get(p).copied()?, col.get(q).copied()?);
                    *col.get_mut(p)? = c * x - s * y;
                    *col.get_mut(q)? = s * x + c * y;
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    #[test]
    fn range_of_a_known_spectrum() {
        // Tridiagonal [2 -1 0; -1 2 -1; 0 -1 2]: eigenvalues 2 - √2, 2, 2 + √2.
        let m = Matrix3::new(2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 2.0);
        let (lo, hi) = symmetric_eigenvalue_range(&m).unwrap();
        let r2 = 2.0_f64.sqrt();
        assert!((lo - (2.0 - r2)).abs() < 1e-14);
        assert!((hi - (2.0 + r2)).abs() < 1e-14);
    }
}
