//! The backstepping CBF of Theorem 4 against independent checks: its time derivative
//! against central finite differences of B_n along the flow, and forward invariance of the
//! safe set in closed loop on chains of integrators of order 2, 3 and 4.

use std::convert::Infallible;

use controller::barrier::{BacksteppingCbf, BarrierCondition};
use controller::integrate::rk4_step;
use qp_lite::{Problem, Settings, Solver, Status};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Chain of integrators x⁽ⁿ⁾ = u with the safe set x₁ ≥ 0, so w = x₁ and the chain of
/// w's derivatives is the state itself.
fn chain_flow<const N: usize>(x: &[f64; N], u: f64) -> [f64; N] {
    let mut dx = [0.0; N];
    dx[..N - 1].copy_from_slice(&x[1..]);
    dx[N - 1] = u;
    dx
}

fn condition<const N: usize>(cbf: &BacksteppingCbf<N>, x: &[f64; N]) -> BarrierCondition<N> {
    cbf.condition(x).expect("state inside the safe set")
}

fn derivative_matches_finite_differences<const N: usize>(rng: &mut ChaCha8Rng) -> f64 {
    let cbf = BacksteppingCbf::<N>::new(1.0).unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let mut x = [0.0; N];
        x[0] = rng.random_range(0.05..2.0);
        for v in &mut x[1..] {
            *v = rng.random_range(-1.5..1.5);
        }
        let u = rng.random_range(-3.0..3.0);
        let c = condition(&cbf, &x);
        let predicted = c.rate(u);
        let flow = chain_flow(&x, u);
        let h = 1e-6;
        let shifted = |sign: f64| {
            let mut y = x;
            for (yi, fi) in y.iter_mut().zip(&flow) {
                *yi += sign * h * fi;
            }
            condition(&cbf, &y).value
        };
        let fd = (shifted(1.0) - shifted(-1.0)) / (2.0 * h);
        let error = (fd - predicted).abs() / predicted.abs().max(1.0);
        assert!(error < 1e-6, "N={N} x={x:?} u={u}: fd {fd} vs {predicted}");
        worst = worst.max(error);
    }
    worst
}

#[test]
fn barrier_rate_matches_finite_differences_for_relative_degree_1_to_5() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let worst = [
        derivative_matches_finite_differences::<1>(&mut rng),
        derivative_matches_finite_differences::<2>(&mut rng),
        derivative_matches_finite_differences::<3>(&mut rng),
        derivative_matches_finite_differences::<4>(&mut rng),
        derivative_matches_finite_differences::<5>(&mut rng),
    ];
    println!("worst relative FD error per relative degree 1..5: {worst:?}");
}

/// One RK4 step of the chain under a held input.
fn rk4<const N: usize>(x: &[f64; N], u: f64, h: f64) -> [f64; N] {
    match rk4_step(x, h, |x| Ok::<_, Infallible>(chain_flow(x, u))) {
        Ok(next) => next,
        Err(never) => match never {},
    }
}

/// A nominal controller that drives x₁ to −1, well outside the safe set: pole placement at
/// s = −2 (coefficients of (s + 2)ⁿ).
fn unsafe_nominal<const N: usize>(x: &[f64; N]) -> f64 {
    let mut coefficients = [0.0; N];
    let mut binomial = 1.0;
    for k in 0..N {
        // Coefficient of sᵏ in (s + 2)ᴺ.
        coefficients[k] = binomial * 2f64.powi((N - k) as i32);
        binomial = binomial * (N - k) as f64 / (k + 1) as f64;
    }
    let target = -1.0;
    -(0..N)
        .map(|k| coefficients[k] * (x[k] - if k == 0 { target } else { 0.0 }))
        .sum::<f64>()
}

/// Closed loop with the CBF-QP min (u − u_nom)² s.t. Ḃ ≤ γ/B at 1 kHz (zero-order hold),
/// the plant integrated by RK4 at 0.1 ms. Returns the smallest x₁ seen at any sub-step.
fn closed_loop_minimum<const N: usize>(x0: [f64; N], gamma: f64, seconds: f64) -> f64 {
    let cbf = BacksteppingCbf::<N>::new(gamma).unwrap();
    let mut solver = Solver::<1, 0, 1>::new(Settings::default()).unwrap();
    let mut x = x0;
    let mut smallest = x[0];
    let ticks = (seconds * 1000.0) as usize;
    for _ in 0..ticks {
        let c = condition(&cbf, &x);
        let u_nominal = unsafe_nominal(&x);
        let mut qp = Problem::<1, 0, 1>::zeroed();
        qp.hessian = [[2.0]];
        qp.linear = [-2.0 * u_nominal];
        qp.ineq_matrix = [[c.gain]];
        qp.ineq_rhs = [c.bound];
        let solution = solver.solve(&qp, None);
        assert_eq!(solution.status, Status::Solved, "x={x:?}");
        let u = solution.x[0];
        for _ in 0..10 {
            x = rk4(&x, u, 1e-4);
            smallest = smallest.min(x[0]);
        }
    }
    smallest
}

fn forward_invariance<const N: usize>(seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut smallest = f64::INFINITY;
    for _ in 0..20 {
        let mut x0 = [0.0; N];
        x0[0] = rng.random_range(0.05..1.5);
        for v in &mut x0[1..] {
            *v = rng.random_range(-1.0..1.0);
        }
        let minimum = closed_loop_minimum(x0, 1.0, 10.0);
        assert!(
            minimum > 0.0,
            "order {N}, x0 = {x0:?}: x1 reached {minimum}"
        );
        smallest = smallest.min(minimum);
    }
    smallest
}

#[test]
fn safe_set_is_forward_invariant_for_integrator_chains_of_order_2_3_4() {
    let margins = [
        forward_invariance::<2>(2),
        forward_invariance::<3>(3),
        forward_invariance::<4>(4),
    ];
    println!("smallest x1 over 20 runs of 10 s, orders 2/3/4: {margins:?}");
}

/// Without the barrier the nominal controller does leave the set, so the test above is
/// not passing by accident.
#[test]
fn nominal_controller_alone_leaves_the_safe_set() {
    let mut x = [0.5, 0.0, 0.0];
    let mut smallest = x[0];
    for _ in 0..10_000 {
        let u = unsafe_nominal(&x);
        for _ in 0..10 {
            x = rk4(&x, u, 1e-4);
            smallest = smallest.min(x[0]);
        }
    }
    assert!(smallest < -0.9, "{smallest}");
}
