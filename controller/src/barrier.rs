//! Control barrier functions (thesis sections 2.2 and 2.4): the reciprocal barrier
//! B(z) = −log(z/(1+z)) and the backstepping CBF of Theorem 4 for any relative degree n.
//!
//! Owns the barrier values and the CBF condition Ḃ ≤ γ/B written as one affine inequality
//! in the n-th time derivative of the constrained signal. It does not know the plant: the
//! caller supplies the signal w = h − k and its derivatives w, ẇ, …, w⁽ⁿ⁻¹⁾, and turns the
//! returned row `gain · w⁽ⁿ⁾ ≤ bound` into a row in its own QP variables by substituting
//! w⁽ⁿ⁾ = L_f ⁿw + L_g L_f ⁿ⁻¹w · u.
//!
//! # The construction
//!
//! With z₁ = w, the stabilising functions of (2.36) (ξ₁ = k̇, ξ₂ = −B₁′(z₁) + ξ̇₁,
//! ξᵢ = −zᵢ₋₁ + ξ̇ᵢ₋₁) give, in terms of w alone,
//!
//! z₂ = ẇ,  z₃ = ż₂ + B₁′(z₁),  zᵢ₊₁ = żᵢ + zᵢ₋₁ (i ≥ 3),
//!
//! and B_n = B₁(z₁) + ½ Σᵢ₌₂ⁿ zᵢ². Its derivative telescopes to
//! Ḃ_n = c·z_n + z_n ż_n with c = zₙ₋₁ for n ≥ 3 (eq. 2.37) and c = B₁′(z₁) for n = 2
//! (eq. 2.33; (2.37) read literally would say z₁z₂ there). Because z_n = w⁽ⁿ⁻¹⁾ + (terms in
//! lower derivatives), ż_n = w⁽ⁿ⁾ + (drift), so the condition is affine in w⁽ⁿ⁾ with gain z_n.
//! The derivatives of B₁′ along the trajectory are computed exactly with truncated Taylor
//! series (the private `jet` module), so no symbolic derivative has to be written per n.

use core::fmt;

use crate::ParameterError;
use crate::jet::{JET_LEN, Jet};

/// Why a barrier could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum BarrierError {
    /// Derivative `order` of the constrained signal is NaN or infinite.
    NonFinite {
        /// 0 for w itself, 1 for ẇ, …
        order: usize,
    },
    /// The state is on or outside the boundary of the safe set (z₁ = h − k ≤ 0), where the
    /// barrier is infinite.
    OutsideSafeSet {
        /// z₁ = h − k.
        margin: f64,
    },
}

impl fmt::Display for BarrierError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { order } => {
                write!(
                    f,
                    "derivative {order} of the constrained signal is not finite"
                )
            }
            Self::OutsideSafeSet { margin } => {
                write!(f, "outside the safe set: h - k = {margin:e} <= 0")
            }
        }
    }
}

impl core::error::Error for BarrierError {}

/// B(z) = −log(z/(1+z)) = log(1 + 1/z), the reciprocal-type barrier of (2.24): positive on
/// z > 0, infinite at the boundary z = 0, tending to 0 far inside.
pub fn reciprocal_barrier(z: f64) -> Result<f64, BarrierError> {
    check_margin(z)?;
    Ok(libm::log1p(1.0 / z))
}

/// dB/dz = −1/(z(1+z)).
pub fn reciprocal_barrier_slope(z: f64) -> Result<f64, BarrierError> {
    check_margin(z)?;
    Ok(-1.0 / (z * (1.0 + z)))
}

fn check_margin(z: f64) -> Result<(), BarrierError> {
    if !z.is_finite() {
        return Err(BarrierError::NonFinite { order: 0 });
    }
    // Written so that z = 0 fails too.
    if z > 0.0 {
        Ok(())
    } else {
        Err(BarrierError::OutsideSafeSet { margin: z })
    }
}

/// The CBF condition Ḃ ≤ γ/B at one state, as the affine row `gain · w⁽ⁿ⁾ ≤ bound`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierCondition<const N: usize> {
    /// The barrier value B_n (B₁ for n = 1).
    pub value: f64,
    /// Coefficient of w⁽ⁿ⁾ in Ḃ_n: B₁′(z₁) for n = 1, z_n otherwise.
    pub gain: f64,
    /// The part of Ḃ_n that does not depend on w⁽ⁿ⁾.
    pub drift_rate: f64,
    /// γ/B_n − drift_rate.
    pub bound: f64,
    /// The backstepping errors z₁ … z_n (z₁ = h − k is the margin to the boundary).
    pub errors: [f64; N],
}

impl<const N: usize> BarrierCondition<N> {
    /// Ḃ_n for a given n-th derivative of the constrained signal.
    #[must_use]
    pub fn rate(&self, highest_derivative: f64) -> f64 {
        self.gain * highest_derivative + self.drift_rate
    }

    /// The distance h − k to the boundary of the safe set.
    #[must_use]
    pub fn margin(&self) -> f64 {
        self.errors[0]
    }
}

/// The backstepping CBF B_n = B₁(z₁) + ½ Σ zᵢ² of Theorem 4 for a constrained signal of
/// relative degree `N` (1 to 7); `N = 1` is the plain reciprocal CBF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BacksteppingCbf<const N: usize> {
    gamma: f64,
}

impl<const N: usize> BacksteppingCbf<N> {
    /// γ = 0: the storage of a controller that is not set up yet, never evaluated.
    pub(crate) const UNSET: Self = Self { gamma: 0.0 };

    /// A barrier with class-K gain γ in Ḃ ≤ γ/B. Relative degrees outside 1..=7 do not
    /// compile.
    pub fn new(gamma: f64) -> Result<Self, ParameterError> {
        const {
            assert!(
                N >= 1 && N < JET_LEN,
                "relative degree must be between 1 and 7"
            )
        };
        ParameterError::require_positive("gamma", gamma)?;
        Ok(Self { gamma })
    }

    /// γ in Ḃ ≤ γ/B.
    #[must_use]
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The barrier and its condition at the state where the constrained signal w = h − k
    /// has derivatives `chain = [w, ẇ, …, w⁽ⁿ⁻¹⁾]`.
    pub fn condition(&self, chain: &[f64; N]) -> Result<BarrierCondition<N>, BarrierError> {
        if let Some(order) = chain.iter().position(|d| !d.is_finite()) {
            return Err(BarrierError::NonFinite { order });
        }
        let margin = chain[0];
        let b1 = reciprocal_barrier(margin)?;
        let slope = reciprocal_barrier_slope(margin)?;

        let mut errors = [0.0; N];
        errors[0] = margin;
        if N == 1 {
            let value = b1;
            return Ok(BarrierCondition {
                value,
                gain: slope,
                drift_rate: 0.0,
                bound: self.gamma / value,
                errors,
            });
        }

        // w's jet carries the known derivatives; w⁽ⁿ⁾ is left at zero, so every jet below
        // holds the drift part only, which is what the row's right-hand side needs.
        let w = Jet::from_derivatives(chain);
        // B₁′(w) = 1/(1+w) − 1/w along the trajectory.
        let slope_jet = w.add(&Jet::constant(1.0)).recip().sub(&w.recip());
        let mut previous = w;
        let mut current = w.derivative();
        errors[1] = current.value();
        for i in 2..N {
            let next = if i == 2 {
                current.derivative().add(&slope_jet)
            } else {
                current.derivative().add(&previous)
            };
            previous = current;
            current = next;
            errors[i] = current.value();
        }
        let z_n = current.value();
        let cross = if N == 2 { slope } else { previous.value() };
        let drift_rate = cross * z_n + z_n * current.rate();
        let value = b1 + 0.5 * errors[1..].iter().map(|z| z * z).sum::<f64>();
        Ok(BarrierCondition {
            value,
            gain: z_n,
            drift_rate,
            bound: self.gamma / value - drift_rate,
            errors,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reciprocal_barrier_is_infinite_at_the_boundary_and_vanishes_far_inside() {
        assert!(reciprocal_barrier(1e-12).unwrap() > 27.0);
        assert!(reciprocal_barrier(1e9).unwrap() < 1e-8);
        assert_eq!(
            reciprocal_barrier(0.0),
            Err(BarrierError::OutsideSafeSet { margin: 0.0 })
        );
        assert_eq!(
            reciprocal_barrier(f64::NAN),
            Err(BarrierError::NonFinite { order: 0 })
        );
    }

    #[test]
    fn reciprocal_slope_matches_central_difference() {
        for &z in &[1e-3, 0.1, 0.4, 1.0, 7.5] {
            let h = 1e-6 * z;
            let fd = (reciprocal_barrier(z + h).unwrap() - reciprocal_barrier(z - h).unwrap())
                / (2.0 * h);
            let slope = reciprocal_barrier_slope(z).unwrap();
            assert!(
                (fd - slope).abs() <= 1e-7 * slope.abs(),
                "z={z}: {fd} vs {slope}"
            );
        }
    }

    #[test]
    fn non_positive_gamma_is_rejected() {
        assert!(BacksteppingCbf::<2>::new(0.0).is_err());
        assert!(BacksteppingCbf::<2>::new(f64::NAN).is_err());
        assert!(BacksteppingCbf::<2>::new(1.0).is_ok());
    }

    #[test]
    fn non_finite_chain_names_the_order() {
        let cbf = BacksteppingCbf::<3>::new(1.0).unwrap();
        assert_eq!(
            cbf.condition(&[0.5, f64::INFINITY, 0.0]),
            Err(BarrierError::NonFinite { order: 1 })
        );
    }

    /// Relative degree 2 written out by hand, as in (2.33): Ḃ₂ = B₁′z₂ + z₂ẅ.
    #[test]
    fn relative_degree_two_matches_the_closed_form() {
        let cbf = BacksteppingCbf::<2>::new(1.0).unwrap();
        let (w, wd) = (0.3, -0.7);
        let c = cbf.condition(&[w, wd]).unwrap();
        let b1 = reciprocal_barrier(w).unwrap();
        assert!((c.value - (b1 + 0.5 * wd * wd)).abs() < 1e-15);
        assert_eq!(c.gain, wd);
        let slope = reciprocal_barrier_slope(w).unwrap();
        assert!((c.drift_rate - slope * wd).abs() < 1e-15);
    }
}
