//! The biped's rigid-body model against independent oracles: a second, hand-written
//! forward kinematics straight from SPEC section 3's table; the Euler–Lagrange equations of
//! the kinetic and potential energy computed from positions alone by finite differences;
//! energy conservation of the unactuated model, flying and with the stance foot held; the
//! impact's defining properties; and the thesis's initial condition.

use controller::biped::{
    BipedModel, BipedParameters, Coordinates, DOF, Link, Torques, WalkingOutputs, actuation_matrix,
    index, relabel_joints, stance_constraint_jacobian, thesis_initial_configuration,
};
use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Positions and angles of the seven bodies written out from the SPEC table, sharing no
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
        let s = model.skeleton(&q);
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
        let d = model.mass_matrix(&q);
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
        let h = model.bias_forces(&q, &qd);
        let error = (h - expected).norm() / expected.norm();
        worst = worst.max(error);
    }
    println!("worst relative error of H vs Euler–Lagrange by finite differences: {worst:e}");
    assert!(worst < 1e-6);
}

fn rk4_step<F>(f: &F, x: &(Coordinates, Coordinates), h: f64) -> (Coordinates, Coordinates)
where
    F: Fn(&Coordinates, &Coordinates) -> Coordinates,
{
    let (q, qd) = x;
    let k1 = (*qd, f(q, qd));
    let s2 = (q + k1.0 * (h / 2.0), qd + k1.1 * (h / 2.0));
    let k2 = (s2.1, f(&s2.0, &s2.1));
    let s3 = (q + k2.0 * (h / 2.0), qd + k2.1 * (h / 2.0));
    let k3 = (s3.1, f(&s3.0, &s3.1));
    let s4 = (q + k3.0 * h, qd + k3.1 * h);
    let k4 = (s4.1, f(&s4.0, &s4.1));
    (
        q + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0),
        qd + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0),
    )
}

/// Largest |E(t) − E(0)| over 2 s of RK4 at 0.1 ms, relative to the largest kinetic energy
/// seen (the energy that is actually exchanged).
fn energy_drift<F>(model: &BipedModel, f: F, q0: Coordinates, qd0: Coordinates) -> f64
where
    F: Fn(&Coordinates, &Coordinates) -> Coordinates,
{
    let energy = |x: &(Coordinates, Coordinates)| {
        (
            model.kinetic_energy(&x.0, &x.1),
            model.potential_energy(&x.0),
        )
    };
    let mut x = (q0, qd0);
    let (t0, v0) = energy(&x);
    let (mut drift, mut largest_kinetic): (f64, f64) = (0.0, t0);
    for _ in 0..20_000 {
        x = rk4_step(&f, &x, 1e-4);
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
        let free = |q: &Coordinates, qd: &Coordinates| model.free_dynamics(q, qd, &zero).unwrap();
        worst_free = worst_free.max(energy_drift(&model, free, q, qd));
        let mut qd_joints = qd;
        qd_joints.fixed_rows_mut::<3>(0).fill(0.0);
        let pinned = |q: &Coordinates, qd: &Coordinates| {
            model
                .constrained_dynamics(q, qd, &zero)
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
        let c = model.constrained_dynamics(&q, &qd, &u).unwrap();
        let wrench =
            nalgebra::Vector3::new(c.wrench.horizontal, c.wrench.vertical, c.wrench.moment);
        let generalized =
            actuation_matrix() * u + stance_constraint_jacobian().transpose() * wrench;
        // J_h q̈ + J̇_h q̇ = 0 with J̇_h = 0.
        assert_eq!((stance_constraint_jacobian() * c.acceleration).norm(), 0.0);
        let residual =
            model.mass_matrix(&q) * c.acceleration + model.bias_forces(&q, &qd) - generalized;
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
        let foot = model.swing_foot(&q, &qd);
        let hip = model.hip_motion(&q, &qd);
        let height = model.swing_height(&q, &qd);
        let ahead = model.swing_foot_ahead(&q, &qd);
        let [heel, toe] = model.swing_heel_toe(&q, &qd);
        for j in 0..DOF {
            let e = unit(j);
            let dpose = directional(|x| model.swing_foot(x, &qd).pose, &q, &e, 1e-4);
            for r in 0..3 {
                check(foot.jacobian[(r, j)], dpose[r]);
            }
            let dhip = directional(|x| reference(&p, x).hip, &q, &e, 1e-4);
            check(hip.jacobian[(0, j)], dhip.x);
            check(hip.jacobian[(1, j)], dhip.y);
            check(
                height.jacobian[j],
                directional(|x| model.swing_height(x, &qd).value, &q, &e, 1e-4),
            );
            check(
                ahead.jacobian[j],
                directional(|x| model.swing_foot_ahead(x, &qd).value, &q, &e, 1e-4),
            );
            let dheel = directional(|x| model.skeleton(x).swing_foot.heel, &q, &e, 1e-4);
            let dtoe = directional(|x| model.skeleton(x).swing_foot.toe, &q, &e, 1e-4);
            check(heel.jacobian[(1, j)], dheel.y);
            check(toe.jacobian[(0, j)], dtoe.x);
        }
        // J̇q̇ = d/dt(J) q̇ along the motion.
        let jdot = directional(|x| model.swing_foot(x, &qd).jacobian, &q, &qd, 1e-4) * qd;
        for r in 0..3 {
            check(foot.bias[r], jdot[r]);
        }
        let hdot = directional(|x| model.swing_height(x, &qd).jacobian, &q, &qd, 1e-4).dot(&qd);
        check(height.bias, hdot);
        let hip_dot = directional(|x| model.hip_motion(x, &qd).jacobian, &q, &qd, 1e-4) * qd;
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
        let impact = model.impact(&q, &qd).unwrap();
        let foot = model.swing_foot(&q, &impact.velocity_after);
        let foot_velocity = foot.jacobian * impact.velocity_after;
        assert!(foot_velocity.norm() < 1e-10 * qd.norm(), "{foot_velocity}");
        // D(q̇⁺ − q̇⁻) must lie in range(Jᵀ): its least-squares residual is zero.
        let jump = model.mass_matrix(&q) * (impact.velocity_after - qd);
        let j = foot.jacobian;
        let fit = (j * j.transpose()).cholesky().unwrap().solve(&(j * jump));
        let outside = jump - j.transpose() * fit;
        assert!(outside.norm() < 1e-10 * jump.norm().max(1.0), "{outside}");
        let before = model.kinetic_energy(&q, &qd);
        let after = model.kinetic_energy(&q, &impact.velocity_after);
        assert!(after <= before * (1.0 + 1e-12), "{after} > {before}");
        // The relabelled state has the new stance foot where the old swing foot was, at rest.
        let s = model.skeleton(&q);
        assert!((impact.q[index::PX] - s.swing_foot.ankle.x).abs() < 1e-15);
        assert!(impact.qd.fixed_rows::<3>(0).norm() < 1e-10 * qd.norm());
        // Absolute angles are unchanged by relabelling (same bodies, new names).
        let s_new = model.skeleton(&impact.q);
        assert!((s_new.hip - s.hip).norm() < 1e-12);
        assert!((s_new.swing_foot.ankle - s.stance_foot.ankle).norm() < 1e-12);
        let torso = |x: &Coordinates| model.link_angle(Link::Torso, x);
        assert!((torso(&impact.q) - torso(&q)).abs() < 1e-15);
    }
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
    let zero = Coordinates::zeros();
    let foot_angle = outputs.swing_foot_angle.value(&q0);
    let height = model.swing_height(&q0, &zero).value;
    let s = model.skeleton(&q0);
    println!(
        "q0: theta_nsf = {foot_angle:e}, h_R = {height:.6} m, hip x = {:.4}, swing ankle x = {:.4}",
        s.hip.x, s.swing_foot.ankle.x
    );
    assert!(foot_angle.abs() < 1e-4);
    // Start of a step: hip behind the stance ankle, swing foot behind the hip.
    assert!(s.hip.x < 0.0 && s.swing_foot.ankle.x < s.hip.x);
    // With L_c = L_t the swing foot is a few millimetres under the ground (SPEC 5).
    assert!(height < -0.002 && height > -0.006, "{height}");
    // The same conventions put it exactly on the ground for L_c/L_t ≈ 1.150 (SPEC 3):
    // bisect the ratio at fixed leg length.
    let leg = p.calf.length + p.thigh.length;
    let height_for = |ratio: f64| {
        let mut p = p;
        p.calf.length = leg * ratio / (1.0 + ratio);
        p.thigh.length = leg / (1.0 + ratio);
        BipedModel::new(p).unwrap().swing_height(&q0, &zero).value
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
        let s = model.skeleton(&q);
        assert!((outputs.hip_position.value(&q) - s.hip.x).abs() < 1e-5);
        let slope = (s.hip.x - s.swing_foot.ankle.x) / (lc + lt);
        assert!((outputs.swing_leg_slope.value(&q) - slope).abs() < 1e-5);
    }
}
