//! The standing controller on its own: the default posture's procedure, the outputs that
//! fix the posture, the QP's solution against its own equalities, and every fault's status.

use nalgebra::Vector3;
use qp_lite::Status;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::posture::{balanced_posture, configuration, support_middle};
use super::*;
use crate::biped::{BipedParameters, Coordinates, DOF, index};
use crate::clf::ResClfSettings;
use crate::walking::WalkingParameters;
use crate::walking::initial::initial_condition;

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

fn balanced(model: &BipedModel) -> BalancedPosture {
    balanced_posture(model, &WalkingParameters::refit().gait).unwrap()
}

fn at_rest(q: Coordinates) -> BipedState {
    BipedState {
        q,
        qd: Coordinates::zeros(),
    }
}

/// The default posture keeps the gait's q₀ feet (both flat on the ground), hip height and
/// torso angle, and puts the centre of mass over the middle of the support polygon.
#[test]
fn the_default_posture_centres_the_mass_over_the_gaits_double_support() {
    let model = model();
    let gait = WalkingParameters::refit().gait;
    let q0 = initial_condition(&model, &gait).unwrap().q;
    let b = balanced(&model);
    let k = Kinematics::at_rest(&b.q);
    let held = model.swing_foot(&k).pose;
    let held0 = model.swing_foot(&Kinematics::at_rest(&q0)).pose;
    assert!((held - held0).amax() < 1e-10, "{held} {held0}");
    let ankle_height = model.parameters().foot.ankle_height;
    assert!((held.y - ankle_height).abs() < 1e-10 && held.z.abs() < 1e-10);
    for i in [index::PX, index::PZ, index::SF] {
        assert_eq!(b.q[i], q0[i]);
    }
    let com = model.center_of_mass(&k).x;
    assert!((com - support_middle(&model, &b.q)).abs() < 1e-9, "{com}");
    let y = PostureMotion::new(&model, &k).value;
    let y0 = PostureMotion::new(&model, &Kinematics::at_rest(&q0)).value;
    assert!((y - Vector3::from(b.posture.outputs())).amax() < 1e-10);
    assert!((y.y - y0.y).abs() < 1e-12 && (y.z - y0.z).abs() < 1e-12);
    // The centre of mass moved: q₀'s is not over the middle.
    let com0 = model.center_of_mass(&Kinematics::at_rest(&q0)).x;
    assert!((com0 - com).abs() > 1e-3, "{com0} {com}");
}

/// The three outputs fix the configuration: from guesses around it, Newton on the posture
/// and the held foot's pose finds the same joint angles, and the 6 × 6 Jacobian it inverts
/// (outputs and held-foot pose on the joints) is well conditioned there.
#[test]
fn the_three_outputs_determine_the_double_support_configuration() {
    let model = model();
    let b = balanced(&model);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for _ in 0..20 {
        let mut guess = b.q;
        for i in index::JOINT_START..DOF {
            guess[i] += 0.1 * (rng.random::<f64>() - 0.5);
        }
        let held = model.swing_foot(&Kinematics::at_rest(&b.q)).pose;
        let q = configuration(&model, &b.posture, &held, &guess).unwrap();
        assert!((q - b.q).amax() < 1e-10, "{}", (q - b.q).amax());
        let k = Kinematics::at_rest(&guess);
        let y = PostureMotion::new(&model, &k);
        // The posture Jacobian restricted to motions that keep both feet still has full rank
        // 3: its smallest singular value on that null space is far from zero.
        let foot = model.swing_foot(&k);
        let mut constraints = nalgebra::SMatrix::<f64, 3, 6>::zeros();
        let mut outputs = nalgebra::SMatrix::<f64, 3, 6>::zeros();
        for r in 0..3 {
            for c in 0..6 {
                constraints[(r, c)] = foot.jacobian[(r, index::JOINT_START + c)];
                outputs[(r, c)] = y.jacobian[(r, index::JOINT_START + c)];
            }
        }
        let stacked = nalgebra::SMatrix::<f64, 6, 6>::from_fn(|r, c| {
            if r < 3 {
                outputs[(r, c)]
            } else {
                constraints[(r - 3, c)]
            }
        });
        let singular = stacked.singular_values();
        assert!(singular.min() > 1e-2 * singular.max(), "{singular}");
    }
}

/// Rows 0–5 of the equalities hold at the solution, and the q̈ it predicts keeps both feet
/// still (J_s q̈ = 0, J_w q̈ + J̇_w q̇ = 0), at random states near the posture.
#[test]
fn the_qp_solution_satisfies_its_own_double_support_dynamics() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for _ in 0..50 {
        let mut q = b.q;
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..DOF {
            q[i] += 0.02 * (rng.random::<f64>() - 0.5);
            qd[i] = 0.2 * (rng.random::<f64>() - 0.5);
        }
        let report = controller.update(&BipedState { q, qd });
        assert_eq!(report.status, StandingStatus::Solved);
        let qdd = report.predicted_accelerations.unwrap();
        let foot = model.swing_foot(&Kinematics::new(&q, &qd));
        let held = foot.jacobian * qdd + foot.bias;
        let scale = 1.0 + qdd.amax();
        assert!(held.amax() < 1e-9 * scale, "{held}");
        for i in [index::PX, index::PZ, index::SF] {
            assert!(qdd[i].abs() < 1e-9 * scale, "{qdd}");
        }
        let problem = controller.last_problem();
        let x = report.qp_variables();
        for (a, b) in problem.eq_matrix.iter().zip(&problem.eq_rhs) {
            let lhs: f64 = a.iter().zip(&x).map(|(a, x)| a * x).sum();
            assert!((lhs - b).abs() < 1e-9 * (1.0 + b.abs()), "{lhs} {b}");
        }
    }
}

/// Every fault has its status and a finite, safe output: a NaN state holds the last
/// torques; torque bounds the contact rows cannot live with are dropped (the contact rows
/// kept); a QP stopped by the iteration cap, with no bound to drop, holds.
#[test]
fn each_fault_returns_its_status_and_the_last_torques() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let good = controller.update(&at_rest(b.q));
    assert_eq!(good.status, StandingStatus::Solved);
    let mut q = b.q;
    q[index::SK] = f64::NAN;
    let report = controller.update(&at_rest(q));
    assert_eq!(
        report.status,
        StandingStatus::Held(StandingFault::NonFiniteState)
    );
    assert_eq!(report.torques, good.torques);

    // Torques of at most 1 mN·m cannot put both centres of pressure within 1 mm of their
    // soles' middles (a bound alone cannot: the QP may let the robot fall, its CLF relaxed,
    // wherever the zero-torque wrenches are on the soles).
    let foot = model.parameters().foot;
    let mut bounded = parameters;
    bounded.torque_limit = Some(1e-3);
    bounded.contact.cop_margin = 0.5 * (foot.heel + foot.toe) - 1e-3;
    let mut controller = StandingController::new(model, bounded).unwrap();
    let report = controller.update(&at_rest(b.q));
    assert!(
        matches!(
            report.status,
            StandingStatus::SolvedWithoutTorqueBounds(Status::Infeasible(_))
        ),
        "{:?}",
        report.status
    );
    let unbounded = StandingController::new(
        model,
        StandingParameters {
            torque_limit: None,
            ..bounded
        },
    )
    .unwrap()
    .update(&at_rest(b.q));
    assert_eq!(unbounded.status, StandingStatus::Solved);
    assert!((report.torques - unbounded.torques).amax() < 1e-9);

    // With every change of active set capped at the six equalities, a tick whose CLF row
    // must enter (a set-point away from the state) cannot be solved: without a torque bound
    // there is no fallback, and the tick holds.
    let mut capped = parameters;
    capped.qp.max_iterations = EQUALITIES as u32;
    capped.posture.hip_height -= 0.01;
    let mut controller = StandingController::new(model, capped).unwrap();
    let report = controller.update(&at_rest(b.q));
    assert_eq!(
        report.status,
        StandingStatus::Held(StandingFault::Qp(Status::MaxIterations))
    );
    assert_eq!(report.torques, Torques::zeros());
    assert_eq!(controller.counters().held, 1);
}

/// A posture set-point 20 % off in any output, or in all three, still gives a solved QP
/// at the default posture (the CLF's relaxation keeps it feasible while the contact rows
/// hold).
#[test]
fn a_set_point_twenty_percent_off_still_solves() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let p = parameters.posture;
    let mut cases = Vec::new();
    for scale in [0.8, 1.2] {
        cases.push(Posture {
            hip_ahead: scale * p.hip_ahead,
            ..p
        });
        cases.push(Posture {
            hip_height: scale * p.hip_height,
            ..p
        });
        cases.push(Posture {
            torso: scale * p.torso,
            ..p
        });
        cases.push(Posture {
            hip_ahead: scale * p.hip_ahead,
            hip_height: scale * p.hip_height,
            torso: scale * p.torso,
        });
    }
    for posture in cases {
        let mut controller = StandingController::new(model, parameters).unwrap();
        controller.set_posture(posture).unwrap();
        let report = controller.update(&at_rest(b.q));
        assert_eq!(report.status, StandingStatus::Solved, "{posture:?}");
        assert!(report.clf_value > 0.0);
    }
}

/// Each parameter out of its range is refused with its name.
#[test]
fn parameters_out_of_range_are_named() {
    let model = model();
    let parameters = StandingParameters::for_model(&model).unwrap();
    type Spoil = fn(&mut StandingParameters);
    let cases: [(&str, Spoil); 8] = [
        ("posture.hip_height", |p| p.posture.hip_height = -0.1),
        ("posture.hip_ahead", |p| p.posture.hip_ahead = f64::NAN),
        ("posture.torso", |p| p.posture.torso = 2.0),
        ("epsilon", |p| p.res_clf.epsilon = 1.5),
        ("torque_weight", |p| p.torque_weight = 0.0),
        ("contact.cop_margin", |p| p.contact.cop_margin = 0.2),
        ("contact.min_normal_force", |p| {
            p.contact.min_normal_force = 0.0
        }),
        ("torque_limit", |p| p.torque_limit = Some(-1.0)),
    ];
    for (name, spoil) in cases {
        let mut p = parameters;
        spoil(&mut p);
        match StandingController::new(model, p) {
            Err(SetupError::Parameter(e)) => assert_eq!(e.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(StandingController::new(model, parameters).is_ok());
}

/// The balanced posture on other feet: from the default posture's own configuration it is
/// the default posture; from a configuration whose hip is 3 cm off, the same feet, height
/// and lean, the centre of mass back over the middle.
#[test]
fn a_posture_balanced_on_given_feet_centres_the_mass_over_them() {
    let model = model();
    let b = balanced(&model);
    let same = super::posture::balanced_on_feet(&model, b.posture, &b.q).unwrap();
    assert!((same.posture.hip_ahead - b.posture.hip_ahead).abs() < 1e-9);
    let held = model.swing_foot(&Kinematics::at_rest(&b.q)).pose;
    let off = Posture {
        hip_ahead: b.posture.hip_ahead + 0.03,
        ..b.posture
    };
    let q_off = configuration(&model, &off, &held, &b.q).unwrap();
    let again = super::posture::balanced_on_feet(&model, off, &q_off).unwrap();
    let com = model.center_of_mass(&Kinematics::at_rest(&again.q)).x;
    assert!((com - support_middle(&model, &again.q)).abs() < 1e-9);
    assert!((again.posture.hip_ahead - b.posture.hip_ahead).abs() < 1e-9);
    assert_eq!(again.posture.hip_height, off.hip_height);
}

/// The centre of mass's Jacobian is its position's central difference, coordinate by
/// coordinate, at a configuration away from the default posture.
#[test]
fn the_centre_of_mass_jacobian_is_its_finite_difference() {
    let model = model();
    let mut q = balanced(&model).q;
    for i in index::JOINT_START..DOF {
        q[i] += 0.05 * (i as f64 - 5.0);
    }
    let motion = model.center_of_mass_motion(&Kinematics::at_rest(&q));
    let at = |q: &Coordinates| model.center_of_mass(&Kinematics::at_rest(q));
    assert!((motion.position - at(&q)).amax() < 1e-15);
    let h = 1e-6;
    for c in 0..DOF {
        let (mut plus, mut minus) = (q, q);
        plus[c] += h;
        minus[c] -= h;
        let difference = (at(&plus) - at(&minus)) / (2.0 * h);
        for r in 0..2 {
            let e = (motion.jacobian[(r, c)] - difference[r]).abs();
            assert!(e < 1e-8, "∂com_{r}/∂q_{c}: {e:e}");
        }
    }
}

/// A settle from a moving state away from balance (the hip 3 cm ahead of it, 2 cm low,
/// moving at 0.1 m/s): on its first tick the target is provisional (the hip where it is) and
/// no search step runs; a step a tick finds the balanced posture within six ticks, the exact
/// procedure's; the trajectory planned again then is continuous in value and rate, and the
/// settle ends when it was to end, at rest on that posture.
#[test]
fn a_settle_finds_its_balanced_target_a_newton_step_a_tick() {
    let model = model();
    let b = balanced(&model);
    let held = model.swing_foot(&Kinematics::at_rest(&b.q)).pose;
    let landing = Posture {
        hip_ahead: b.posture.hip_ahead + 0.03,
        hip_height: b.posture.hip_height - 0.02,
        torso: b.posture.torso,
    };
    let q = configuration(&model, &landing, &held, &b.q).unwrap();
    let mut qd = Coordinates::zeros();
    qd[index::JOINT_START] = 0.3;
    let x = BipedState { q, qd };
    let (t0, period, duration) = (1.0, 1e-3, 0.5);
    let mut settle = Settle::new(&model, t0, &x, b.posture, duration, 0.5);
    settle.refine(&model, t0);
    assert!(settle.searching());
    let provisional = settle.target();
    assert!((provisional.hip_ahead - landing.hip_ahead).abs() < 1e-9);
    let exact = super::posture::balanced_on_feet(&model, b.posture, &q).unwrap();
    let mut found_at = None;
    for tick in 1..=6 {
        let t = t0 + f64::from(tick) * period;
        let before = settle.reference(t);
        settle.refine(&model, t);
        if !settle.searching() {
            let after = settle.reference(t);
            for i in 0..3 {
                assert!((after.value.outputs()[i] - before.value.outputs()[i]).abs() < 1e-12);
                assert!((after.rate[i] - before.rate[i]).abs() < 1e-12);
            }
            found_at = Some(tick);
            break;
        }
    }
    println!("the balanced target found on tick {found_at:?} after the settle's first");
    assert!(found_at.is_some());
    assert!((settle.target().hip_ahead - exact.posture.hip_ahead).abs() < 1e-9);
    assert!(!settle.ended(t0 + duration - period) && settle.ended(t0 + duration));
    let end = settle.reference(t0 + duration);
    assert!((end.value.hip_ahead - exact.posture.hip_ahead).abs() < 1e-12);
    assert!(end.rate.iter().all(|r| r.abs() < 1e-12));
}

/// Held as measured for one tick: away from the set-point and moving, the CLF sees no
/// error on that tick (V = 0, the posture error zero) and the QP is solved; the tick after,
/// the set-point is the one set before (V > 0 again).
#[test]
fn a_tick_held_as_measured_sees_no_error_and_only_that_tick() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let mut q = b.q;
    q[index::JOINT_START + 1] += 0.01;
    let mut qd = Coordinates::zeros();
    qd[index::JOINT_START] = 0.2;
    let x = BipedState { q, qd };
    controller.hold_as_measured();
    assert!(controller.holds_as_measured());
    let held = controller.update(&x);
    assert_eq!(held.status, StandingStatus::Solved);
    assert!(held.clf_value.abs() < 1e-15, "{}", held.clf_value);
    assert!(held.posture_error.iter().all(|e| *e == 0.0));
    assert!(!controller.holds_as_measured());
    let next = controller.update(&x);
    assert!(next.clf_value > 1e-6, "{}", next.clf_value);
}

/// A moving set-point: the CLF acts on the rate error. At the default posture at rest, a
/// reference at that posture moving at 5 cm/s gives V > 0 and asks for an acceleration, the
/// same reference at rest V = 0; a reference that is not finite is refused and the last one
/// kept; `set_posture` brings the reference to rest again.
#[test]
fn a_moving_set_point_is_tracked_in_its_rate_and_acceleration() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let still = controller.update(&at_rest(b.q));
    assert!(still.clf_value < 1e-12, "{}", still.clf_value);
    let moving = PostureReference {
        value: b.posture,
        rate: [0.05, 0.0, 0.0],
        acceleration: [0.0; 3],
    };
    controller.set_reference(&moving).unwrap();
    let behind = controller.update(&at_rest(b.q));
    assert!(behind.clf_value > 1e-6, "{}", behind.clf_value);
    assert_eq!(behind.status, StandingStatus::Solved);
    let bad = PostureReference {
        rate: [f64::NAN, 0.0, 0.0],
        ..moving
    };
    assert!(controller.set_reference(&bad).is_err());
    let again = controller.update(&at_rest(b.q));
    assert!((again.clf_value - behind.clf_value).abs() < 1e-9 * behind.clf_value);
    controller.set_posture(b.posture).unwrap();
    assert!(controller.update(&at_rest(b.q)).clf_value < 1e-12);
}

/// Unloading the held foot: at the default posture at rest, a limit of 20 N and then of 0 N
/// keeps the held foot's normal force at most the limit (the stance foot bearing the rest,
/// its centre of pressure on its sole), the tick solved; no limit presses it again; a limit
/// below zero is refused.
#[test]
fn the_held_foot_is_unloaded_to_its_limit() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let free = controller.update(&at_rest(b.q)).held_wrench.unwrap()[1];
    assert!(free > 20.0, "{free}");
    for limit in [20.0, 0.0] {
        controller.set_held_foot_limit(Some(limit)).unwrap();
        let report = controller.update(&at_rest(b.q));
        assert_eq!(report.status, StandingStatus::Solved, "{limit}");
        let held = report.held_wrench.unwrap()[1];
        assert!(held <= limit + 1e-9 && held >= -1e-9, "{limit}: {held}");
        let stance = report.stance_wrench.unwrap();
        let weight = model.parameters().total_mass() * model.parameters().gravity;
        // The weight, up to the small vertical acceleration the torque weight trades.
        assert!((stance[1] + held - weight).abs() < 1e-3 * weight);
    }
    controller.set_held_foot_limit(None).unwrap();
    let pressed = controller.update(&at_rest(b.q)).held_wrench.unwrap()[1];
    assert!((pressed - free).abs() < 1e-6 * free, "{pressed} {free}");
    assert!(controller.set_held_foot_limit(Some(-1.0)).is_err());
}

/// Set up from its CARE solved beforehand (the firmware's way), the controller is the one
/// `new` builds: the same CLF bit for bit and the same reports tick by tick; a solution
/// solved for another CLF setting or state weight is refused.
#[test]
fn a_controller_from_its_solved_clf_is_the_one_new_builds() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let solved = SolvedStandingClf::solve(&parameters).unwrap();
    assert_eq!(SolvedStandingClf::from_words(*solved.words()), solved);
    let mut fresh = StandingController::new(model, parameters).unwrap();
    let mut from_solved = StandingController::new_solved(model, parameters, &solved).unwrap();
    assert_eq!(fresh.clf(), from_solved.clf());
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for _ in 0..20 {
        let mut q = b.q;
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..DOF {
            q[i] += 0.02 * (rng.random::<f64>() - 0.5);
            qd[i] = 0.2 * (rng.random::<f64>() - 0.5);
        }
        let state = BipedState { q, qd };
        let (a, b) = (fresh.update(&state), from_solved.update(&state));
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }
    for other in [
        StandingParameters {
            state_weight: 2.0,
            ..parameters
        },
        StandingParameters {
            res_clf: ResClfSettings {
                epsilon: 0.2,
                ..parameters.res_clf
            },
            ..parameters
        },
    ] {
        assert_eq!(
            StandingController::new_solved(model, other, &solved).err(),
            Some(SetupError::Clf(ClfError::SolvedForOtherSettings))
        );
    }
}

/// The robot loop sets its standing controller up in place: over a used controller, the
/// result is the freshly built one, field for field; refused parameters write nothing.
#[cfg(feature = "standing")]
#[test]
fn a_controller_set_up_in_place_is_the_one_built() {
    let model = model();
    let b = balanced(&model);
    let parameters = StandingParameters::for_model(&model).unwrap();
    let built = StandingCore::new(&model, parameters).unwrap();

    let mut core = StandingCore::UNSET;
    core.set_up(&model, &parameters, None).unwrap();
    assert_eq!(format!("{core:?}"), format!("{built:?}"));

    let mut qp = TickStorage::new(parameters.qp).unwrap();
    core.set_held_foot_limit(Some(5.0)).unwrap();
    assert_eq!(
        core.update(qp.workspace(&model), &at_rest(b.q)).status,
        StandingStatus::Solved
    );
    let used = format!("{core:?}");
    assert_ne!(used, format!("{built:?}"));

    let mut refused = parameters;
    refused.state_weight = f64::NAN;
    assert!(core.set_up(&model, &refused, None).is_err());
    assert_eq!(format!("{core:?}"), used);

    core.set_up(&model, &parameters, None).unwrap();
    assert_eq!(format!("{core:?}"), format!("{built:?}"));
}
