//! The one integrator of the project: a classical fourth-order Runge–Kutta step over any
//! state that can be advanced along a rate. The host's plant simulation, the section 2.5
//! run and the tests all step their ODEs with it.
//!
//! It is here, in the `no_std` crate beside the model, rather than in the host simulator,
//! because the model's own tests (energy conservation, forward invariance) need the same
//! step and must not depend on the host's command line.

use nalgebra::SVector;

/// A state of an ODE ẋ = f(x): anything that can take a step `x + h·ẋ`, where the rate ẋ
/// has the same type as the state.
pub trait OdeState: Copy {
    /// `self + h · rate`.
    #[must_use]
    fn advanced(&self, rate: &Self, h: f64) -> Self;
}

impl<const N: usize> OdeState for [f64; N] {
    fn advanced(&self, rate: &Self, h: f64) -> Self {
        core::array::from_fn(|i| self[i] + h * rate[i])
    }
}

impl<const N: usize> OdeState for SVector<f64, N> {
    fn advanced(&self, rate: &Self, h: f64) -> Self {
        self + rate * h
    }
}

/// One RK4 step of length `h` from `x`, with `rate(x) = ẋ`. A failed rate evaluation ends
/// the step with its error.
pub fn rk4_step<S: OdeState, E>(
    x: &S,
    h: f64,
    mut rate: impl FnMut(&S) -> Result<S, E>,
) -> Result<S, E> {
    let k1 = rate(x)?;
    let k2 = rate(&x.advanced(&k1, h / 2.0))?;
    let k3 = rate(&x.advanced(&k2, h / 2.0))?;
    let k4 = rate(&x.advanced(&k3, h))?;
    Ok(x.advanced(&k1, h / 6.0)
        .advanced(&k2, h / 3.0)
        .advanced(&k3, h / 3.0)
        .advanced(&k4, h / 6.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ẋ = x from 1 for 1 s in ten steps: RK4's global error is about 2e-6 (fourth order).
    #[test]
    fn exponential_growth_to_fourth_order() {
        let mut x = [1.0];
        for _ in 0..10 {
            x = rk4_step(&x, 0.1, |x: &[f64; 1]| Ok::<_, ()>(*x)).unwrap();
        }
        let error = (x[0] - core::f64::consts::E).abs();
        assert!(error < 3e-6 && error > 1e-7, "{error:e}");
    }

    #[test]
    fn a_failed_rate_ends_the_step() {
        let result = rk4_step(&[0.0], 0.1, |_: &[f64; 1]| Err::<[f64; 1], _>("no rate"));
        assert_eq!(result, Err("no rate"));
    }
}
