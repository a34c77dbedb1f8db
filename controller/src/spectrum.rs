//! Eigenvalues of small symmetric matrices by cyclic Jacobi rotations.
//!
//! nalgebra's `SymmetricEigen` needs type-level dimensions that generic const sizes do not
//! provide, and the RES-CLF only needs λ_min and λ_max once at set-up, so a plain Jacobi
//! sweep (accurate to rounding, no allocation) is the simpler tool.

use nalgebra::SMatrix;

/// Smallest and largest eigenvalue of the symmetric matrix `m` (its upper triangle is
/// ignored only up to rounding: pass a symmetric matrix). `None` if `m` is not finite or
/// the sweeps do not converge.
pub(crate) fn symmetric_eigenvalue_range<const N: usize>(
    m: &SMatrix<f64, N, N>,
) -> Option<(f64, f64)> {
    if N == 0 || !m.iter().all(|v| v.is_finite()) {
        return None;
    }
    let mut a = (m + m.transpose()) * 0.5;
    let scale = a.norm().max(f64::MIN_POSITIVE);
    for _sweep in 0..64 {
        let mut off = 0.0;
        for p in 0..N {
            for q in p + 1..N {
                off += a[(p, q)] * a[(p, q)];
            }
        }
        if libm::sqrt(off) <= 1e-15 * scale {
            let diagonal = a.diagonal();
            return Some((diagonal.min(), diagonal.max()));
        }
        for p in 0..N {
            for q in p + 1..N {
                let apq = a[(p, q)];
                if apq == 0.0 {
                    continue;
                }
                // Rotation angle that zeroes a[p][q] (Golub & Van Loan, alg. 8.4.1).
                let tau = (a[(q, q)] - a[(p, p)]) / (2.0 * apq);
                let t = libm::copysign(1.0, tau) / (tau.abs() + libm::sqrt(1.0 + tau * tau));
                let c = 1.0 / libm::sqrt(1.0 + t * t);
                let s = t * c;
                for k in 0..N {
                    let (akp, akq) = (a[(k, p)], a[(k, q)]);
                    a[(k, p)] = c * akp - s * akq;
                    a[(k, q)] = s * akp + c * akq;
                }
                for k in 0..N {
                    let (apk, aqk) = (a[(p, k)], a[(q, k)]);
                    a[(p, k)] = c * apk - s * aqk;
                    a[(q, k)] = s * apk + c * aqk;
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
