//! The biped's rigid-body model against independent oracles: a second, hand-written
//! forward kinematics straight from the table of `docs/conventions.md`; the Euler–Lagrange equations of
//! the kinetic and potential energy computed from positions alone by finite differences;
//! energy conservation of the unactuated model, flying and with the stance foot held; the
//! impact's defining properties; and the thesis's initial condition.

use std::convert::Infallible;

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, DOF, Kinematics, Link, Torques,
    WalkingOutputs, actuation_matrix, index, output, relabel_joints, stance_constraint_jacobian,
    thesis_initial_configuration,
};
use controller::integrate::rk4_step;
use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Positions and angles of the seven bodies written out from the table in `docs/conventions.md`, sharing no
/// code with the model.
struct ReferenceKinematics {
    com: [Vector2<f64>; 7],
    angle: [f64; 7],
    swing_ankle: Vector2<f64>,
    hip: Vector2<f64>,
}

fn reference(p: &BipedParameters, q: &Coordinates) -> ReferenceKinematics {
    let up = |l: f64, phi: f64| Vector2::new(-l * phi.sin(), l * phi.cos());
    let down = |l: f64, phi: f64| Vector2::new(l * phi.sin(), -l * phi.cos());
    let in_foot = |fwd: f64, upv: f64, phi: f64| {
        Vector2::new(
            fwd * phi.cos() - upv * phi.sin(),
            fwd * phi.sin() + upv * phi.cos(),
        )
    };
    let sf = q[2];
    let sc = sf + q[3];
    let st = sc + q[4];
    let tor = st + q[5];
    let nst = tor - q[6];
    let nsc = nst - q[7];
    let nsf = nsc - q[8];
    let (lc, lt) = (p.calf.length, p.thigh.length);
    let ankle = Vector2::new(q[0], q[1]);
    let knee = ankle + up(lc, sc);
    let hip = knee + up(lt, st);
    let swing_knee = hip + down(lt, nst);
    let swing_ankle = swing_knee + down(lc, nsc);
    let foot_com =
        |a: Vector2<f64>, phi| a + in_foot(p.foot.com_forward, -p.foot.com_below_ankle, phi);
    ReferenceKinematics {
        com: [
            foot_com(ankle, sf),
            ankle + up(p.calf.com_from_lower_joint, sc),
            knee + up(p.thigh.com_from_lower_joint, st),
            hip + up(p.torso.com_above_hip, tor),
            swing_knee + up(p.thigh.com_from_lower_joint, nst),
            swing_ankle + up(p.calf.com_from_lower_joint, nsc),
            foot_com(swing_ankle, nsf),
        ],
        angle: [sf, sc, st, tor, nst, nsc, nsf],
        swing_ankle,
        hip,
    }
}

fn masses_inertias(p: &BipedParameters) -> [(f64, f64); 7] {
    let (f, c, t) = (p.foot, p.calf, p.thigh);
    [
        (f.mass, f.inertia),
        (c.mass, c.inertia),
        (t.mass, t.inertia),
        (p.torso.mass, p.torso.inertia),
        (t.mass, t.inertia),
        (c.mass, c.inertia),
        (f.mass, f.inertia),
    ]
}

/// Fourth-order central difference of f along direction d: (f(−2h) − 8f(−h) + 8f(h) −
/// f(2h)) / 12h.
fn directional<T, F>(f: F, x: &Coordinates, d: &Coordinates, h: f64) -> T
where
    F: Fn(&Coordinates) -> T,
    T: std::ops::Sub<Output = T> + std::ops::Add<Output = T> + std::ops::Mul<f64, Output = T>,
{
    let at = |s: f64| f(&(x + d * s));
    (at(-2.0 * h) - at(-h) * 8.0 + at(h) * 8.0 - at(2.0 * h)) * (1.0 / (12.0 * h))
}

/// Kinetic energy from positions only: each body's COM velocity and angular rate by
/// finite differences of the reference kinematics along q̇.
fn kinetic_energy_from_positions(p: &BipedParameters, q: &Coordinates, qd: &Coordinates) -> f64 {
    let bodies = masses_inertias(p);
    let mut energy = 0.0;
    for k in 0..7 {
        let v = directional(|x| reference(p, x).com[k], q, qd, 1e-3);
        let w = directional(|x| reference(p, x).angle[k], q, qd, 1e-3);
        energy += 0.5 * bodies[k].0 * v.norm_squared() + 0.5 * bodies[k].1 * w * w;
    }
    energy
}

fn potential_from_positions(p: &BipedParameters, q: &Coordinates) -> f64 {
    let bodies = masses_inertias(p);
    let r = reference(p, q);
    (0..7).map(|k| bodies[k].0 * p.gravity * r.com[k].y).sum()
}

fn random_state(rng: &mut ChaCha8Rng) -> (Coordinates, Coordinates) {
    let q = Coordinates::from_fn(|i, _| match i {
        0 | 1 => rng.random_range(-0.5..0.5),
        _ => rng.random_range(-1.2..1.2),
    });
    let qd = Coordinates::from_fn(|_, _| rng.random_range(-2.0..2.0));
    (q, qd)
}

fn unit(i: usize) -> Coordinates {
    let mut e = Coordinates::zeros();
    e[i] = 1.0;
    e
}

fn model() -> (BipedModel, BipedParameters) {
    let p = BipedParameters::default();
    (BipedModel::new(p).unwrap(), p)
}

#[test]
fn kinematics_match_the_reference_written_from_the_spec_table() {
    let (model, p) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let (q, _) = random_state(&mut rng);
        let r = reference(&p, &q);
        let s = model.skeleton(&Kinematics::at_rest(&q));
        assert!((s.hip - r.hip).norm() < 1e-14);
        assert!((s.swing_foot.ankle - r.swing_ankle).norm() < 1e-14);
        assert!((s.torso_com - r.com[3]).norm() < 1e-14);
        let total: f64 = masses_inertias(&p).iter().map(|b| b.0).sum();
        let com = (0..7).fold(Vector2::zeros(), |acc, k| {
            acc + r.com[k] * masses_inertias(&p)[k].0
        }) / total;
        assert!((s.center_of_mass - com).norm() < 1e-14);
        assert!((s.swing_foot.angle - r.angle[6]).abs() < 1e-15);
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_matches_the_energy() {
    let (model, p) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let (q, qd) = random_state(&mut rng);
        let d = model.mass_matrix(&Kinematics::at_rest(&q));
        assert!((d - d.transpose()).norm() < 1e-14 * d.norm());
        assert!(d.cholesky().is_some());
        let from_positions = kinetic_energy_from_positions(&p, &q, &qd);
        let from_d = 0.5 * qd.dot(&(d * qd));
        let error = (from_d - from_positions).abs() / from_positions;
        worst = worst.max(error);
    }
    println!("worst relative error of ½q̇ᵀDq̇ vs kinetic energy from positions: {worst:e}");
    assert!(worst < 1e-6);
}

/// H(q, q̇) = d/dt(∂L/∂q̇) − ∂L/∂q at q̈ = 0, with L = T − V from positions alone. T is
/// quadratic in q̇, so ∂T/∂q̇ by a central difference with unit step is exact.
#[test]
fn bias_forces_match_euler_lagrange_by_finite_differences() {
    let (model, p) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let (q, qd) = random_state(&mut rng);
        let momentum = |x: &Coordinates| {
            Coordinates::from_fn(|k, _| {
                let e = unit(k);
                0.5 * (kinetic_energy_from_positions(&p, x, &(qd + e))
                    - kinetic_energy_from_positions(&p, x, &(qd - e)))
            })
        };
        let momentum_rate = directional(momentum, &q, &qd, 1e-3);
        let lagrangian = |x: &Coordinates| {
            kinetic_energy_from_positions(&p, x, &qd) - potential_from_positions(&p, x)
        };
        let dl_dq = Coordinates::from_fn(|k, _| directional(lagrangian, &q, &unit(k), 1e-3));
        let expected = momentum_rate - dl_dq;
        let h = model.bias_forces(&Kinematics::new(&q, &qd));
        let error = (h - expected).norm() / expected.norm();
        worst = worst.max(error);
    }
    println!("worst relative error of H vs Euler–Lagrange by finite differences: {worst:e}");
    assert!(worst < 1e-6);
}

/// Largest |E(t) − E(0)| over 2 s of RK4 at 0.1 ms, relative to the largest kinetic energy
/// seen (the energy that is actually exchanged).
fn energy_drift<F>(model: &BipedModel, f: F, q0: Coordinates, qd0: Coordinates) -> f64
where
    F: Fn(&Coordinates, &Coordinates) -> Coordinates,
{
    let energy = |x: &BipedState| {
        let k = Kinematics::new(&x.q, &x.qd);
        (model.kinetic_energy(&k), model.potential_energy(&k))
    };
    let rate = |x: &BipedState| {
        Ok::<_, Infallible>(BipedState {
            q: x.qd,
            qd: f(&x.q, &x.qd),
        })
    };
    let mut x = BipedState { q: q0, qd: qd0 };
    let (t0, v0) = energy(&x);
    let (mut drift, mut largest_kinetic): (f64, f64) = (0.0, t0);
    for _ in 0..20_000 {
        x = rk4_step(&x, 1e-4, rate).unwrap();
        let (t, v) = energy(&x);
        drift = drift.max((t + v - t0 - v0).abs());
        largest_kinetic = largest_kinetic.max(t);
    }
    drift / largest_kinetic
}

#[test]
fn unactuated_model_conserves_energy_flying_and_with_the_foot_held() {
    let (model, _) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let zero = Torques::zeros();
    let (mut worst_free, mut worst_pinned): (f64, f64) = (0.0, 0.0);
    for _ in 0..3 {
        let (q, qd) = random_state(&mut rng);
        let free = |q: &Coordinates, qd: &Coordinates| {
            model.free_dynamics(&Kinematics::new(q, qd), &zero).unwrap()
        };
        worst_free = worst_free.max(energy_drift(&model, free, q, qd));
        let mut qd_joints = qd;
        qd_joints.fixed_rows_mut::<3>(0).fill(0.0);
        let pinned = |q: &Coordinates, qd: &Coordinates| {
            model
                .constrained_dynamics(&Kinematics::new(q, qd), &zero)
                .unwrap()
                .acceleration
        };
        worst_pinned = worst_pinned.max(energy_drift(&model, pinned, q, qd_joints));
    }
    println!("relative energy drift over 2 s: flying {worst_free:e}, foot held {worst_pinned:e}");
    assert!(worst_free < 1e-8 && worst_pinned < 1e-8);
}

#[test]
fn constrained_dynamics_satisfy_the_full_equations_of_motion() {
    let (model, _) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..100 {
        let (q, mut qd) = random_state(&mut rng);
        qd.fixed_rows_mut::<3>(0).fill(0.0);
        let u = Torques::from_fn(|_, _| rng.random_range(-30.0..30.0));
        let k = Kinematics::new(&q, &qd);
        let c = model.constrained_dynamics(&k, &u).unwrap();
        let wrench = c.wrench.constraint_order();
        let generalized =
            actuation_matrix() * u + stance_constraint_jacobian().transpose() * wrench;
        // J_h q̈ + J̇_h q̇ = 0 with J̇_h = 0.
        assert_eq!((stance_constraint_jacobian() * c.acceleration).norm(), 0.0);
        let residual = model.mass_matrix(&k) * c.acceleration + model.bias_forces(&k) - generalized;
        assert!(
            residual.norm() < 1e-10 * generalized.norm().max(1.0),
            "{residual}"
        );
        assert_eq!(c.acceleration.fixed_rows::<3>(0).norm(), 0.0);
    }
}

#[test]
fn jacobians_and_bias_terms_match_finite_differences() {
    let (model, p) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let mut worst: f64 = 0.0;
    let mut check = |analytic: f64, fd: f64| {
        let e = (analytic - fd).abs() / fd.abs().max(1.0);
        worst = worst.max(e);
        assert!(e < 1e-8, "{analytic} vs {fd}");
    };
    for _ in 0..100 {
        let (q, qd) = random_state(&mut rng);
        let at = |x: &Coordinates| Kinematics::new(x, &qd);
        let k = at(&q);
        let foot = model.swing_foot(&k);
        let hip = model.hip_motion(&k);
        let height = model.swing_height(&k);
        let ahead = model.swing_foot_ahead(&k);
        let [heel, toe] = model.swing_heel_toe(&k);
        for j in 0..DOF {
            let e = unit(j);
            let dpose = directional(|x| model.swing_foot(&at(x)).pose, &q, &e, 1e-4);
            for r in 0..3 {
                check(foot.jacobian[(r, j)], dpose[r]);
            }
            let dhip = directional(|x| reference(&p, x).hip, &q, &e, 1e-4);
            check(hip.jacobian[(0, j)], dhip.x);
            check(hip.jacobian[(1, j)], dhip.y);
            check(
                height.jacobian[j],
                directional(|x| model.swing_height(&at(x)).value, &q, &e, 1e-4),
            );
            check(
                ahead.jacobian[j],
                directional(|x| model.swing_foot_ahead(&at(x)).value, &q, &e, 1e-4),
            );
            let dheel = directional(|x| model.skeleton(&at(x)).swing_foot.heel, &q, &e, 1e-4);
            let dtoe = directional(|x| model.skeleton(&at(x)).swing_foot.toe, &q, &e, 1e-4);
            check(heel.jacobian[(1, j)], dheel.y);
            check(toe.jacobian[(0, j)], dtoe.x);
        }
        // J̇q̇ = d/dt(J) q̇ along the motion.
        let jdot = directional(|x| model.swing_foot(&at(x)).jacobian, &q, &qd, 1e-4) * qd;
        for r in 0..3 {
            check(foot.bias[r], jdot[r]);
        }
        let hdot = directional(|x| model.swing_height(&at(x)).jacobian, &q, &qd, 1e-4).dot(&qd);
        check(height.bias, hdot);
        let hip_dot = directional(|x| model.hip_motion(&at(x)).jacobian, &q, &qd, 1e-4) * qd;
        check(hip.bias.x, hip_dot.x);
    }
    println!("worst relative Jacobian / J̇q̇ error vs finite differences: {worst:e}");
}

#[test]
fn impact_stops_the_swing_foot_without_creating_energy() {
    let (model, _) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..200 {
        let (q, qd) = random_state(&mut rng);
        let k = Kinematics::new(&q, &qd);
        let impact = model.impact(&k).unwrap();
        let landed = Kinematics::new(&q, &impact.velocity_after);
        let foot = model.swing_foot(&landed);
        let foot_velocity = foot.jacobian * impact.velocity_after;
        assert!(foot_velocity.norm() < 1e-10 * qd.norm(), "{foot_velocity}");
        // D(q̇⁺ − q̇⁻) must lie in range(Jᵀ): its least-squares residual is zero.
        let jump = model.mass_matrix(&k) * (impact.velocity_after - qd);
        let j = foot.jacobian;
        let fit = (j * j.transpose()).cholesky().unwrap().solve(&(j * jump));
        let outside = jump - j.transpose() * fit;
        assert!(outside.norm() < 1e-10 * jump.norm().max(1.0), "{outside}");
        let before = model.kinetic_energy(&k);
        let after = model.kinetic_energy(&landed);
        assert!(after <= before * (1.0 + 1e-12), "{after} > {before}");
        // The relabelled state has the new stance foot where the old swing foot was, at rest.
        let s = model.skeleton(&k);
        assert!((impact.q[index::PX] - s.swing_foot.ankle.x).abs() < 1e-15);
        assert!(impact.qd.fixed_rows::<3>(0).norm() < 1e-10 * qd.norm());
        // Absolute angles are unchanged by relabelling (same bodies, new names).
        let relabelled = Kinematics::at_rest(&impact.q);
        let s_new = model.skeleton(&relabelled);
        assert!((s_new.hip - s.hip).norm() < 1e-12);
        assert!((s_new.swing_foot.ankle - s.stance_foot.ankle).norm() < 1e-12);
        assert!((relabelled.link_angle(Link::Torso) - k.link_angle(Link::Torso)).abs() < 1e-15);
    }
}

#[test]
fn impact_with_the_inverse_inertia_given_is_the_impact_map() {
    let (model, _) = model();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..200 {
        let (q, qd) = random_state(&mut rng);
        let k = Kinematics::new(&q, &qd);
        let full = model.impact(&k).unwrap();
        let inverse = model.mass_matrix(&k).try_inverse().unwrap();
        let given = model.impact_with_inverse_inertia(&k, &inverse).unwrap();
        let scale = qd.norm().max(1.0);
        assert!((given.velocity_after - full.velocity_after).norm() < 1e-9 * scale);
        assert!((given.qd - full.qd).norm() < 1e-9 * scale);
        assert_eq!(given.q, full.q);
        // The landing foot still: the map is a projection whichever way D⁻¹ came.
        let foot = model.swing_foot(&k);
        assert!((foot.jacobian * given.velocity_after).norm() < 1e-10 * scale);
    }
    let mut bad = model.mass_matrix(&Kinematics::new(
        &Coordinates::zeros(),
        &Coordinates::zeros(),
    ));
    bad[(0, 0)] = f64::NAN;
    let k = Kinematics::new(&Coordinates::zeros(), &Coordinates::zeros());
    assert!(model.impact_with_inverse_inertia(&k, &bad).is_err());
}

#[test]
fn relabelling_twice_returns_the_joint_angles() {
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let (q, _) = random_state(&mut rng);
    assert_eq!(relabel_joints(&relabel_joints(&q)), q);
    assert_ne!(relabel_joints(&q), q);
}

#[test]
fn thesis_initial_condition_with_the_default_model() {
    let (model, p) = model();
    let q0 = thesis_initial_configuration(p.foot.ankle_height);
    let outputs = WalkingOutputs::new(&model);
    let k0 = Kinematics::at_rest(&q0);
    let foot_angle = outputs.values(&q0)[output::SWING_FOOT_ANGLE];
    let height = model.swing_height(&k0).value;
    let s = model.skeleton(&k0);
    println!(
        "q0: theta_nsf = {foot_angle:e}, h_R = {height:.6} m, hip x = {:.4}, swing ankle x = {:.4}",
        s.hip.x, s.swing_foot.ankle.x
    );
    assert!(foot_angle.abs() < 1e-4);
    // Start of a step: hip behind the stance ankle, swing foot behind the hip.
    assert!(s.hip.x < 0.0 && s.swing_foot.ankle.x < s.hip.x);
    // With L_c = L_t the swing foot is a few millimetres under the ground.
    assert!(height < -0.002 && height > -0.006, "{height}");
    // The same conventions put it exactly on the ground for L_c/L_t ≈ 1.150:
    // bisect the ratio at fixed leg length.
    let leg = p.calf.length + p.thigh.length;
    let height_for = |ratio: f64| {
        let mut p = p;
        p.calf.length = leg * ratio / (1.0 + ratio);
        p.thigh.length = leg / (1.0 + ratio);
        BipedModel::new(p).unwrap().swing_height(&k0).value
    };
    let (mut lo, mut hi) = (0.8, 1.5);
    assert!(height_for(lo).signum() != height_for(hi).signum());
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if height_for(mid).signum() == height_for(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    println!("h_R(q0) = 0 at L_c/L_t = {lo:.4}");
    assert!((lo - 1.150).abs() < 0.01, "{lo}");
}

#[test]
fn linear_outputs_are_the_linearisations_of_the_geometry() {
    let (model, p) = model();
    let outputs = WalkingOutputs::new(&model);
    let (lc, lt) = (p.calf.length, p.thigh.length);
    // Small angles: δp_hip ≈ hip x − p_x and δm_nsl ≈ (hip x − swing ankle x)/(L_c + L_t),
    // to second order.
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..50 {
        let q = Coordinates::from_fn(|i, _| {
            if i < 2 {
                0.0
            } else {
                rng.random_range(-1e-3..1e-3)
            }
        });
        let s = model.skeleton(&Kinematics::at_rest(&q));
        let y = outputs.values(&q);
        assert!((y[output::HIP_POSITION] - s.hip.x).abs() < 1e-5);
        let slope = (s.hip.x - s.swing_foot.ankle.x) / (lc + lt);
        assert!((y[output::SWING_SLOPE] - slope).abs() < 1e-5);
    }
}
