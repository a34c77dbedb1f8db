//! The CARE solver and the RES-CLF against independent checks: the Riccati residual on
//! random stabilisable systems and on the AMBER2 output chains of the three CLFs (`docs/conventions.md`, reading 11), the CLF rows
//! against finite differences of V_ε along the flow, and the exponential decay the min-norm
//! controller (4.22) achieves in closed loop.

use controller::care::{CareSettings, care_relative_residual, solve_care};
use controller::clf::{ClfStateError, ResClf, ResClfSettings, output_dynamics};
use controller::integrate::rk4_step;
use nalgebra::{SMatrix, SVector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::convert::Infallible;

fn random_matrix<const R: usize, const C: usize>(rng: &mut ChaCha8Rng) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|_, _| rng.random_range(-1.0..1.0))
}

fn random_weight<const N: usize>(rng: &mut ChaCha8Rng) -> SMatrix<f64, N, N> {
    let m: SMatrix<f64, N, N> = random_matrix(rng);
    m * m.transpose() + SMatrix::identity() * 0.1
}

fn random_systems<const N: usize, const M: usize>(seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        // Random (F, G) are controllable with probability one; scale F up to make some
        // strongly unstable.
        let f = random_matrix::<N, N>(&mut rng) * rng.random_range(0.1..4.0);
        let g = random_matrix::<N, M>(&mut rng);
        let q = random_weight::<N>(&mut rng);
        let solution = solve_care(&f, &g, &q, &CareSettings::default()).unwrap();
        let residual = care_relative_residual(&f, &g, &q, &solution.p);
        assert!(residual < 1e-10, "N={N} M={M}: residual {residual:e}");
        // Stabilising: the closed loop F − GGᵀP has its eigenvalues in the left half plane,
        // i.e. the Lyapunov function decreases: (F−GGᵀP)ᵀP + P(F−GGᵀP) = −Q − PGGᵀP < 0.
        let closed = f - g * g.transpose() * solution.p;
        let lyapunov = closed.transpose() * solution.p + solution.p * closed;
        assert!((-lyapunov).cholesky().is_some(), "not stabilising");
        worst = worst.max(residual);
    }
    worst
}

#[test]
fn care_residual_is_below_1e10_on_random_stabilisable_systems() {
    let worst = [
        random_systems::<2, 1>(1),
        random_systems::<4, 2>(2),
        random_systems::<6, 3>(3),
        random_systems::<8, 4>(4),
        random_systems::<11, 6>(5),
    ];
    println!("worst relative CARE residual, N = 2, 4, 6, 8, 11: {worst:?}");
}

fn output_chain_residual<const N: usize, const M: usize>(q_scale: f64) -> f64 {
    let (f, g, positions) = output_dynamics::<N, M>();
    let q = SMatrix::<f64, N, N>::identity() * q_scale;
    let clf = ResClf::new(f, g, q, positions, &ResClfSettings::default()).unwrap();
    assert!(clf.care_residual() < 1e-10, "{}", clf.care_residual());
    clf.care_residual()
}

/// The three CLFs (`docs/conventions.md`, reading 11): y₁ (one relative-degree-one output), the four other
/// relative-degree-two outputs, θ_nsf alone.
#[test]
fn care_residual_on_the_amber2_output_chains() {
    for q_scale in [1e-2, 1.0, 1e2, 1e4] {
        let residuals = [
            output_chain_residual::<1, 1>(q_scale),
            output_chain_residual::<8, 4>(q_scale),
            output_chain_residual::<2, 1>(q_scale),
        ];
        println!("Q = {q_scale:e} I: residuals {residuals:?}");
    }
}

#[test]
fn clf_rows_match_finite_differences_of_v() {
    let (f, g, positions) = output_dynamics::<8, 4>();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let q = random_weight::<8>(&mut rng);
    let settings = ResClfSettings {
        epsilon: 0.2,
        ..ResClfSettings::default()
    };
    let clf = ResClf::new(f, g, q, positions, &settings).unwrap();
    for _ in 0..100 {
        let eta: SVector<f64, 8> = random_matrix(&mut rng);
        let mu: SVector<f64, 4> = random_matrix(&mut rng);
        let c = clf.condition(&eta).unwrap();
        let value = |e: &SVector<f64, 8>| clf.condition(e).unwrap().value;
        let flow = f * eta + g * mu;
        let h = 1e-6;
        let fd = (value(&(eta + flow * h)) - value(&(eta - flow * h))) / (2.0 * h);
        let predicted = c.psi0 - clf.decay_rate() * c.value + c.psi1.dot(&mu);
        assert!(
            (fd - predicted).abs() < 1e-7 * predicted.abs().max(1.0),
            "{fd} vs {predicted}"
        );
    }
    assert_eq!(
        clf.condition(&SVector::from_element(f64::NAN)),
        Err(ClfStateError::NonFinite { index: 0 })
    );
}

/// The min-norm controller (4.22) applied to the output dynamics: V_ε must decay at least
/// as fast as exp(−(c₃/ε)t) (integrated exactly enough by RK4 at 1 ms).
#[test]
fn min_norm_controller_decays_at_the_promised_rate() {
    let (f, g, positions) = output_dynamics::<2, 1>();
    let q = SMatrix::<f64, 2, 2>::identity();
    let settings = ResClfSettings {
        epsilon: 0.1,
        ..ResClfSettings::default()
    };
    let clf = ResClf::new(f, g, q, positions, &settings).unwrap();
    let control = |eta: &SVector<f64, 2>| {
        let c = clf.condition(eta).unwrap();
        if c.psi0 > 0.0 {
            -c.psi1 * (c.psi0 / c.psi1.dot(&c.psi1))
        } else {
            SVector::<f64, 1>::zeros()
        }
    };
    let flow = |eta: &SVector<f64, 2>| f * eta + g * control(eta);
    let mut eta = SVector::<f64, 2>::new(0.3, -0.5);
    let v0 = clf.condition(&eta).unwrap().value;
    let h = 1e-4;
    for step in 1..=10_000 {
        eta = rk4_step(&eta, h, |e| Ok::<_, Infallible>(flow(e))).unwrap();
        let t = step as f64 * h;
        let v = clf.condition(&eta).unwrap().value;
        let envelope = v0 * (-clf.decay_rate() * t).exp();
        assert!(
            v <= envelope * (1.0 + 1e-6) + 1e-300,
            "t={t}: V={v:e} > {envelope:e}"
        );
    }
}

#[test]
fn epsilon_outside_the_unit_interval_is_rejected() {
    let (f, g, positions) = output_dynamics::<2, 1>();
    let q = SMatrix::<f64, 2, 2>::identity();
    for epsilon in [0.0, 1.0, -0.5, f64::NAN] {
        let settings = ResClfSettings {
            epsilon,
            ..ResClfSettings::default()
        };
        assert!(
            ResClf::new(f, g, q, positions, &settings).is_err(),
            "{epsilon}"
        );
    }
}
