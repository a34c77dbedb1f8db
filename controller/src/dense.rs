//! Dense matrix kernels for the set-up code (the CARE of [`crate::care`], the RES-CLF
//! construction of [`crate::clf`]): column-major slices with the dimensions passed at run
//! time, so one out-of-line copy of each kernel serves every matrix size, and written without
//! indexing, so no kernel can panic.
//!
//! Owns only arithmetic; what is computed with it belongs to the callers.
//!
//! # Why not nalgebra's operators, and why the same results
//!
//! nalgebra's fixed-size operators are generic over the dimensions, so every product, inverse
//! and norm of the CARE is unrolled separately for each of the walking controller's three
//! sizes (1, 2 and 8): tens of kilobytes of flash for code that runs once at boot. Its LU
//! inverse also keeps indexing panics the optimiser cannot remove (the pivot row comes from a
//! search over the column). These kernels replace them for set-up only — the control tick
//! keeps nalgebra — and each performs nalgebra 0.34's floating-point operations in nalgebra's
//! order (a product's terms summed from the first, a norm's squares in its 8-way unrolled
//! order, the LU's reciprocal pivot and its row swaps), so the CARE solutions, and so every
//! tick computed from them, are bit for bit what the nalgebra expressions gave. The tests
//! compare each kernel with nalgebra bit for bit.
//!
//! A slice whose length does not match its dimensions is a caller's bug; the kernels then
//! compute on the overlap (zip stops at the shorter) instead of panicking. Sums are written
//! `y += a·b` where nalgebra writes `a·b + y`: IEEE addition is commutative, bit for bit.

/// `out = a·b` for `a` (rows × inner) and `b` (inner × cols), `out` (rows × cols).
///
/// nalgebra's gemm: each column of `out` starts as the first column of `a` times its
/// coefficient, and the other columns are added in order, `a_k·b_kj + out`.
#[inline(never)]
pub(crate) fn mul(out: &mut [f64], a: &[f64], b: &[f64], rows: usize, inner: usize) {
    if rows == 0 || inner == 0 {
        out.fill(0.0);
        return;
    }
    for (out_col, b_col) in out.chunks_exact_mut(rows).zip(b.chunks_exact(inner)) {
        for (k, (a_col, &coefficient)) in a.chunks_exact(rows).zip(b_col).enumerate() {
            for (o, &x) in out_col.iter_mut().zip(a_col) {
                *o = if k == 0 {
                    x * coefficient
                } else {
                    x * coefficient + *o
                };
            }
        }
    }
}

/// `out = aᵀ` for `a` (rows × cols), `out` (cols × rows).
#[inline(never)]
pub(crate) fn transpose(out: &mut [f64], a: &[f64], rows: usize) {
    let cols = a.len() / rows.max(1);
    if rows == 0 || cols == 0 {
        return;
    }
    // Column i of `out` is row i of `a`: every rows-th entry of `a`, starting at i.
    for (i, out_col) in out.chunks_exact_mut(cols).enumerate() {
        for (o, &x) in out_col.iter_mut().zip(a.iter().skip(i).step_by(rows)) {
            *o = x;
        }
    }
}

/// `out = a + b`, element by element.
#[inline(never)]
pub(crate) fn add(out: &mut [f64], a: &[f64], b: &[f64]) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x + y;
    }
}

/// `out = a − b`, element by element.
#[inline(never)]
pub(crate) fn sub(out: &mut [f64], a: &[f64], b: &[f64]) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x - y;
    }
}

/// `out += a`, element by element (`out + a`: IEEE addition is commutative).
#[inline(never)]
pub(crate) fn add_assign(out: &mut [f64], a: &[f64]) {
    for (o, &x) in out.iter_mut().zip(a) {
        *o += x;
    }
}

/// `out −= a`, element by element.
#[inline(never)]
pub(crate) fn sub_assign(out: &mut [f64], a: &[f64]) {
    for (o, &x) in out.iter_mut().zip(a) {
        *o -= x;
    }
}

/// `out *= s`, element by element.
#[inline(never)]
pub(crate) fn scale_assign(out: &mut [f64], s: f64) {
    for o in out.iter_mut() {
        *o *= s;
    }
}

/// `out = a` (on the overlap: no length check that could panic).
#[inline(never)]
pub(crate) fn copy(out: &mut [f64], a: &[f64]) {
    for (o, &x) in out.iter_mut().zip(a) {
        *o = x;
    }
}

/// `out = a·s`, element by element.
#[inline(never)]
pub(crate) fn scale(out: &mut [f64], a: &[f64], s: f64) {
    for (o, &x) in out.iter_mut().zip(a) {
        *o = x * s;
    }
}

/// The identity (n × n) into `out`.
#[inline(never)]
pub(crate) fn identity(out: &mut [f64], n: usize) {
    for (j, col) in out.chunks_exact_mut(n.max(1)).enumerate() {
        for (i, o) in col.iter_mut().enumerate() {
            *o = if i == j { 1.0 } else { 0.0 };
        }
    }
}

/// The Frobenius norm of `a` (rows × cols), as nalgebra's `norm()`: the squared norms of
/// the columns summed in order, each column's by nalgebra's dot product (closed forms for 2,
/// 3 and 4 rows; otherwise eight partial sums over blocks of eight, then the tail).
#[inline(never)]
pub(crate) fn norm(a: &[f64], rows: usize) -> f64 {
    let mut total = 0.0;
    if rows == 0 {
        return total;
    }
    for col in a.chunks_exact(rows) {
        total += column_squared_norm(col);
    }
    fpu_sqrt::sqrt(total)
}

fn column_squared_norm(col: &[f64]) -> f64 {
    match *col {
        [a, b] => a * a + b * b,
        [a, b, c] => a * a + b * b + c * c,
        [a, b, c, d] => {
            let (mut x, mut y) = (a * a, b * b);
            x += c * c;
            y += d * d;
            x + y
        }
        _ => {
            let mut res = 0.0;
            let mut blocks = col.chunks_exact(8);
            let mut acc = [0.0; 8];
            for block in &mut blocks {
                for (s, &v) in acc.iter_mut().zip(block) {
                    *s += v * v;
                }
            }
            let [a0, a1, a2, a3, a4, a5, a6, a7] = acc;
            res += a0 + a4;
            res += a1 + a5;
            res += a2 + a6;
            res += a3 + a7;
            for &v in blocks.remainder() {
                res += v * v;
            }
            res
        }
    }
}

/// Inverts the n × n matrix `a` in place, as nalgebra's `try_inverse_mut`; `false` if it
/// is singular (`a` is then unspecified). `work` holds n² values of scratch.
///
/// n = 1 and 2 by nalgebra's closed forms; n ≥ 3 by nalgebra's LU with partial pivoting
/// (for n = 3 and 4 nalgebra itself uses closed forms instead, so there the answers agree to
/// rounding, not bit for bit: the walking controller never inverts at those sizes).
#[inline(never)]
pub(crate) fn invert(a: &mut [f64], work: &mut [f64], n: usize) -> bool {
    match a {
        [] => true,
        [m] => {
            let determinant = *m;
            if determinant == 0.0 {
                return false;
            }
            *m = 1.0 / determinant;
            true
        }
        [m11, m21, m12, m22] => {
            // Column-major: (0,0), (1,0), (0,1), (1,1).
            let (a11, a21, a12, a22) = (*m11, *m21, *m12, *m22);
            let determinant = a11 * a22 - a21 * a12;
            if determinant == 0.0 {
                return false;
            }
            *m11 = a22 / determinant;
            *m12 = -a12 / determinant;
            *m21 = -a21 / determinant;
            *m22 = a11 / determinant;
            true
        }
        _ => lu_invert(a, work, n),
    }
}

/// nalgebra's `lu::try_invert_to`: `work` ← a is eliminated with partial pivoting while the
/// same row swaps are applied to `a` ← I, then the unit-lower and upper triangular solves.
fn lu_invert(a: &mut [f64], work: &mut [f64], n: usize) -> bool {
    if n == 0 || a.len() != n * n || work.len() != n * n {
        return false;
    }
    work.copy_from_slice(a);
    identity(a, n);
    for i in 0..n {
        // The first entry of largest magnitude on or below the diagonal (strict >, as
        // nalgebra's icamax).
        let column = work.chunks_exact(n.max(1)).nth(i).unwrap_or(&[]);
        let mut pivot = i;
        let mut largest = column.get(i).map_or(0.0, |v| v.abs());
        for (r, v) in column.iter().enumerate().skip(i + 1) {
            if v.abs() > largest {
                largest = v.abs();
                pivot = r;
            }
        }
        let diag = column.get(pivot).copied().unwrap_or(0.0);
        if diag == 0.0 {
            return false;
        }
        if pivot != i {
            swap_rows(a, n, i, pivot, n);
            swap_rows(work, n, i, pivot, i);
        }
        gauss_step(work, n, i, pivot, diag);
    }
    // L y = b with L's unit diagonal, column by column of the right-hand side.
    for b in a.chunks_exact_mut(n.max(1)) {
        for (i, l_col) in work.chunks_exact(n.max(1)).enumerate().take(n - 1) {
            let coefficient = b.get(i).copied().unwrap_or(0.0);
            for (y, &l) in b.iter_mut().zip(l_col).skip(i + 1) {
                *y += -coefficient * l;
            }
        }
    }
    // U x = y, from the last row up.
    for b in a.chunks_exact_mut(n.max(1)) {
        for (i, u_col) in work.chunks_exact(n.max(1)).enumerate().rev() {
            let diag = u_col.get(i).copied().unwrap_or(0.0);
            if diag == 0.0 {
                return false;
            }
            let Some(entry) = b.get_mut(i) else {
                return false;
            };
            let coefficient = *entry / diag;
            *entry = coefficient;
            for (y, &u) in b.iter_mut().zip(u_col).take(i) {
                *y += -coefficient * u;
            }
        }
    }
    true
}

/// Swaps rows `r1` and `r2` of the n-row column-major `m` in its first `cols` columns.
fn swap_rows(m: &mut [f64], n: usize, r1: usize, r2: usize, cols: usize) {
    for col in m.chunks_exact_mut(n.max(1)).take(cols) {
        swap(col, r1, r2);
    }
}

/// Swaps two entries if both exist.
fn swap(v: &mut [f64], i: usize, j: usize) {
    if i < v.len() && j < v.len() {
        v.swap(i, j);
    }
}

/// One step of nalgebra's `gauss_step` / `gauss_step_swap` on column `i` with the pivot
/// `diag` from row `pivot` (the rows of the columns left of `i` are already swapped).
fn gauss_step(m: &mut [f64], n: usize, i: usize, pivot: usize, diag: f64) {
    let inverse_diag = 1.0 / diag;
    let mut cols = m.chunks_exact_mut(n.max(1)).skip(i);
    let Some(coefficients) = cols.next() else {
        return;
    };
    swap(coefficients, i, pivot);
    for c in coefficients.iter_mut().skip(i + 1) {
        *c *= inverse_diag;
    }
    for col in cols {
        swap(col, i, pivot);
        let p = col.get(i).copied().unwrap_or(0.0);
        for (y, &c) in col.iter_mut().zip(coefficients.iter()).skip(i + 1) {
            *y += -p * c;
        }
    }
}

/// Whether the symmetric n × n matrix `a` is positive definite: nalgebra's Cholesky
/// factorisation (column by column, `col_j −= L_jk col_k`, a pivot that is zero, negative or
/// not a number fails) run on `work` (n² values).
#[inline(never)]
pub(crate) fn is_positive_definite(a: &[f64], work: &mut [f64], n: usize) -> bool {
    if a.len() != n * n || work.len() != n * n {
        return false;
    }
    work.copy_from_slice(a);
    for j in 0..n {
        let Some((left, right)) = work.split_at_mut_checked(j * n) else {
            return false;
        };
        let Some(col_j) = right.get_mut(..n) else {
            return false;
        };
        for col_k in left.chunks_exact(n.max(1)) {
            let factor = -col_k.get(j).copied().unwrap_or(0.0);
            for (y, &x) in col_j.iter_mut().zip(col_k).skip(j) {
                *y += factor * x;
            }
        }
        let diag = col_j.get(j).copied().unwrap_or(f64::NAN);
        // Zero, negative or NaN: nalgebra's `is_zero` and `try_sqrt` refuse each.
        if diag.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
            return false;
        }
        let denominator = fpu_sqrt::sqrt(diag);
        if let Some(d) = col_j.get_mut(j) {
            *d = denominator;
        }
        for y in col_j.iter_mut().skip(j + 1) {
            *y /= denominator;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    //! Every kernel against the nalgebra operation it stands for, bit for bit, on seeded
    //! random matrices of the sizes the set-up code uses and more.
    use super::*;
    use nalgebra::SMatrix;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random<const R: usize, const C: usize>(rng: &mut ChaCha8Rng) -> SMatrix<f64, R, C> {
        // Mixed magnitudes and signs, so that summation order would show.
        SMatrix::from_fn(|_, _| {
            let m: f64 = rng.random_range(-1.0..1.0);
            m * 10f64.powi(rng.random_range(-3..4))
        })
    }

    fn bits(m: &[f64]) -> Vec<u64> {
        m.iter().map(|v| v.to_bits()).collect()
    }

    fn check_products<const R: usize, const K: usize, const C: usize>(rng: &mut ChaCha8Rng) {
        for _ in 0..50 {
            let a: SMatrix<f64, R, K> = random(rng);
            let b: SMatrix<f64, K, C> = random(rng);
            let mut out = SMatrix::<f64, R, C>::zeros();
            mul(out.as_mut_slice(), a.as_slice(), b.as_slice(), R, K);
            assert_eq!(
                bits(out.as_slice()),
                bits((a * b).as_slice()),
                "{R}x{K}x{C}"
            );
            let mut t = SMatrix::<f64, K, R>::zeros();
            transpose(t.as_mut_slice(), a.as_slice(), R);
            assert_eq!(bits(t.as_slice()), bits(a.transpose().as_slice()));
            assert_eq!(
                norm(a.as_slice(), R).to_bits(),
                a.norm().to_bits(),
                "norm {R}x{K}"
            );
        }
    }

    #[test]
    fn products_transposes_and_norms_are_nalgebras_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        check_products::<1, 1, 1>(&mut rng);
        check_products::<2, 2, 2>(&mut rng);
        check_products::<2, 1, 2>(&mut rng);
        check_products::<3, 3, 3>(&mut rng);
        check_products::<4, 4, 4>(&mut rng);
        check_products::<8, 8, 8>(&mut rng);
        check_products::<8, 4, 8>(&mut rng);
        check_products::<4, 8, 8>(&mut rng);
        check_products::<11, 11, 11>(&mut rng);
        check_products::<17, 9, 3>(&mut rng);
    }

    fn check_inverse<const N: usize>(rng: &mut ChaCha8Rng, bitwise: bool) {
        for _ in 0..100 {
            let m: SMatrix<f64, N, N> = random(rng);
            let mut ours = m;
            let mut work = [0.0; 256];
            let Some(work) = work.get_mut(..N * N) else {
                unreachable!("N <= 16")
            };
            let ok = invert(ours.as_mut_slice(), work, N);
            let theirs = m.try_inverse();
            assert_eq!(ok, theirs.is_some(), "{N}x{N} {m}");
            let Some(theirs) = theirs else { continue };
            if bitwise {
                assert_eq!(bits(ours.as_slice()), bits(theirs.as_slice()), "{N}x{N}");
            } else {
                let residual = (m * ours - SMatrix::<f64, N, N>::identity()).norm();
                let scale = m.norm() * theirs.norm();
                assert!(residual <= 1e-12 * scale, "{N}x{N}: {residual:e}");
            }
        }
    }

    #[test]
    fn inverses_are_nalgebras_bit_for_bit_except_its_closed_forms_for_3_and_4() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        check_inverse::<1>(&mut rng, true);
        check_inverse::<2>(&mut rng, true);
        check_inverse::<3>(&mut rng, false);
        check_inverse::<4>(&mut rng, false);
        check_inverse::<5>(&mut rng, true);
        check_inverse::<8>(&mut rng, true);
        check_inverse::<11>(&mut rng, true);
        check_inverse::<16>(&mut rng, true);
    }

    #[test]
    fn pivoting_follows_nalgebra_on_ties_and_singular_matrices_are_refused() {
        // Equal magnitudes in the pivot column (nalgebra keeps the first), a zero leading
        // entry (a swap is forced), and a matrix with two equal rows.
        let mut tie = SMatrix::<f64, 5, 5>::from_fn(|i, j| ((i * 5 + j) % 7) as f64 - 3.0);
        tie[(0, 0)] = 0.0;
        tie[(3, 0)] = -tie[(1, 0)];
        let mut work = [0.0; 25];
        let mut ours = tie;
        let ok = invert(ours.as_mut_slice(), &mut work, 5);
        match tie.try_inverse() {
            Some(theirs) => {
                assert!(ok);
                assert_eq!(bits(ours.as_slice()), bits(theirs.as_slice()));
            }
            None => assert!(!ok),
        }
        let mut singular = SMatrix::<f64, 6, 6>::from_fn(|i, j| (i + 2 * j) as f64);
        let row = singular.row(1).into_owned();
        singular.set_row(4, &row);
        let mut work = [0.0; 36];
        assert!(!invert(singular.as_mut_slice(), &mut work, 6));
        let mut zero = [0.0; 4];
        assert!(!invert(&mut zero, &mut [0.0; 4], 2));
        assert!(!invert(&mut [0.0], &mut [0.0], 1));
    }

    #[test]
    fn positive_definiteness_agrees_with_nalgebras_cholesky() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut definite = 0;
        for _ in 0..200 {
            let b: SMatrix<f64, 8, 8> = random(&mut rng);
            // Symmetric, definite or not depending on the shift.
            let shift: f64 = rng.random_range(-5.0..5.0);
            let m = b * b.transpose() * 1e-3 + SMatrix::identity() * shift;
            let mut work = [0.0; 64];
            let ours = is_positive_definite(m.as_slice(), &mut work, 8);
            assert_eq!(ours, m.cholesky().is_some(), "{m}");
            definite += usize::from(ours);
        }
        assert!(
            definite > 20 && definite < 180,
            "both outcomes exercised: {definite}"
        );
        let mut nan = SMatrix::<f64, 2, 2>::identity();
        nan[(1, 1)] = f64::NAN;
        assert!(!is_positive_definite(nan.as_slice(), &mut [0.0; 4], 2));
    }

    #[test]
    fn elementwise_kernels_and_identity() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let a: SMatrix<f64, 8, 8> = random(&mut rng);
        let b: SMatrix<f64, 8, 8> = random(&mut rng);
        let mut out = SMatrix::<f64, 8, 8>::zeros();
        add(out.as_mut_slice(), a.as_slice(), b.as_slice());
        assert_eq!(out, a + b);
        sub(out.as_mut_slice(), a.as_slice(), b.as_slice());
        assert_eq!(out, a - b);
        scale(out.as_mut_slice(), a.as_slice(), 0.5);
        assert_eq!(out, a * 0.5);
        identity(out.as_mut_slice(), 8);
        assert_eq!(out, SMatrix::<f64, 8, 8>::identity());
    }
}
