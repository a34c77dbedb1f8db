//! The vector kernels every pass of a solve is made of, written for N ≈ 12: vectors that
//! short make latency, not bandwidth, the limit, so the reduction keeps four partial sums.

/// a·b with four partial sums in an array, a shape LLVM turns into packed SSE2/NEON
/// multiply-adds (two 2-wide accumulators) without a horizontal add per element.
/// The fixed size is known where it is inlined, so the slice's loops unroll as an array's.
#[inline(always)]
pub(crate) fn dot<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    dot_slice(a, b)
}

/// y ← y + αx.
#[inline(always)]
pub(crate) fn axpy<const N: usize>(y: &mut [f64; N], alpha: f64, x: &[f64; N]) {
    for (yk, xk) in y.iter_mut().zip(x) {
        *yk += alpha * xk;
    }
}

/// ‖v‖₁ with four partial sums, as in [`dot`] (a running maximum, with its NaN rules, would
/// not vectorise).
#[inline(always)]
pub(crate) fn abs_sum<const N: usize>(v: &[f64; N]) -> f64 {
    let mut partial = [0.0; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for i in 0..4 {
            partial[i] += libm::fabs(c[i]);
        }
    }
    let mut tail = 0.0;
    for x in rest {
        tail += libm::fabs(*x);
    }
    (partial[0] + partial[2]) + (partial[1] + partial[3]) + tail
}

/// [`dot`] over slices, for the size-free core (read to the shorter slice's end); the same
/// arithmetic in the same order.
#[inline(always)]
pub(crate) fn dot_slice(a: &[f64], b: &[f64]) -> f64 {
    let mut partial = [0.0; 4];
    let (a_chunks, b_chunks) = (a.chunks_exact(4), b.chunks_exact(4));
    let (a_rest, b_rest) = (a_chunks.remainder(), b_chunks.remainder());
    for (ca, cb) in a_chunks.zip(b_chunks) {
        for i in 0..4 {
            partial[i] += ca[i] * cb[i];
        }
    }
    let mut tail = 0.0;
    for (x, y) in a_rest.iter().zip(b_rest) {
        tail += x * y;
    }
    (partial[0] + partial[2]) + (partial[1] + partial[3]) + tail
}
