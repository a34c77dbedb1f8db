//! Truncated Taylor series in time ("jets"): the arithmetic behind the backstepping CBF.
//!
//! Owns the representation of a scalar signal by its first few time derivatives and the
//! exact rules (Leibniz, reciprocal recurrence) for combining them. Knows nothing about
//! barriers; [`crate::barrier`] builds the stabilising functions ξᵢ from these pieces.
//!
//! Coefficients are normalised, `c[k] = f⁽ᵏ⁾(t)/k!`, so a product is a plain Cauchy product.

/// Number of coefficients carried: orders 0 to 7. The backstepping CBF of relative degree n
/// needs n + 1 of them.
pub(crate) const JET_LEN: usize = 8;

/// A signal's value and derivatives up to order `JET_LEN - 1`, as Taylor coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Jet {
    coefficients: [f64; JET_LEN],
}

impl Jet {
    /// The jet whose derivatives are `derivatives` (value first); higher orders are zero.
    pub(crate) fn from_derivatives(derivatives: &[f64]) -> Self {
        let mut coefficients = [0.0; JET_LEN];
        let mut factorial = 1.0;
        for (k, (c, d)) in coefficients.iter_mut().zip(derivatives).enumerate() {
            if k > 0 {
                factorial *= k as f64;
            }
            *c = d / factorial;
        }
        Self { coefficients }
    }

    /// The constant signal `value`.
    pub(crate) fn constant(value: f64) -> Self {
        let mut coefficients = [0.0; JET_LEN];
        coefficients[0] = value;
        Self { coefficients }
    }

    /// The value f(t).
    pub(crate) fn value(&self) -> f64 {
        self.coefficients[0]
    }

    /// The first derivative f′(t).
    pub(crate) fn rate(&self) -> f64 {
        self.coefficients[1]
    }

    /// The time derivative, one order shorter (the top coefficient becomes zero).
    pub(crate) fn derivative(&self) -> Self {
        let mut coefficients = [0.0; JET_LEN];
        for k in 0..JET_LEN - 1 {
            coefficients[k] = (k + 1) as f64 * self.coefficients[k + 1];
        }
        Self { coefficients }
    }

    /// f + g.
    pub(crate) fn add(&self, other: &Self) -> Self {
        let mut coefficients = self.coefficients;
        for (c, o) in coefficients.iter_mut().zip(&other.coefficients) {
            *c += o;
        }
        Self { coefficients }
    }

    /// f − g.
    pub(crate) fn sub(&self, other: &Self) -> Self {
        let mut coefficients = self.coefficients;
        for (c, o) in coefficients.iter_mut().zip(&other.coefficients) {
            *c -= o;
        }
        Self { coefficients }
    }

    /// f·g (Leibniz rule on normalised coefficients); the tests build known signals with it.
    #[cfg(test)]
    pub(crate) fn mul(&self, other: &Self) -> Self {
        let mut coefficients = [0.0; JET_LEN];
        for k in 0..JET_LEN {
            coefficients[k] = (0..=k)
                .map(|j| self.coefficients[j] * other.coefficients[k - j])
                .sum();
        }
        Self { coefficients }
    }

    /// 1/f, from r·f = 1 order by order. The caller guarantees f(t) ≠ 0.
    pub(crate) fn recip(&self) -> Self {
        let mut coefficients = [0.0; JET_LEN];
        let inverse_value = 1.0 / self.coefficients[0];
        coefficients[0] = inverse_value;
        for k in 1..JET_LEN {
            let convolution: f64 = (1..=k)
                .map(|j| self.coefficients[j] * coefficients[k - j])
                .sum();
            coefficients[k] = -convolution * inverse_value;
        }
        Self { coefficients }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f(t) = eᵗ at t = 0 has every derivative 1; its reciprocal e⁻ᵗ alternates.
    #[test]
    fn reciprocal_of_exponential_is_exponential_decay() {
        let ones = [1.0; JET_LEN];
        let r = Jet::from_derivatives(&ones).recip();
        let expected = Jet::from_derivatives(&[1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0]);
        for k in 0..JET_LEN {
            assert!((r.coefficients[k] - expected.coefficients[k]).abs() < 1e-15);
        }
    }

    /// (t²)·(t³) = t⁵ at t = 1: derivatives of t⁵ are 1, 5, 20, 60, 120, 120, 0, 0.
    #[test]
    fn product_follows_leibniz() {
        let square = Jet::from_derivatives(&[1.0, 2.0, 2.0]);
        let cube = Jet::from_derivatives(&[1.0, 3.0, 6.0, 6.0]);
        let fifth = square.mul(&cube);
        let expected = Jet::from_derivatives(&[1.0, 5.0, 20.0, 60.0, 120.0, 120.0]);
        assert_eq!(fifth, expected);
        assert_eq!(fifth.derivative().value(), 5.0);
    }
}
