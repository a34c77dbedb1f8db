//! The standing controller in the plant and against its oracles: its double-support model
//! against the plant's two-foot dynamics, its QPs against Clarabel, and standing for 2 s in
//! the plant at the walking control rate (1 kHz, 10 sub-steps), with and without a push and
//! a torque bound, every physical check on both feet held on every tick and sub-step.
//!
//! Each run prints what it measured (the worst centre-of-pressure margin on each sole, the
//! posture error, the QP's iterations, the agreement with Clarabel).

use controller::biped::{BipedModel, BipedParameters, ContactWrench, Coordinates, DOF};
use controller::biped::{Kinematics, Torques};
use controller::standing::dynamics::StandingDynamics;
use controller::standing::posture::balanced_posture;
use controller::standing::{Posture, StandingController, StandingParameters};
use controller::walking::WalkingParameters;
use experiments::runs::stand::{self, PostureValues, StandRun, StandSettings};
use plant::double_support::both_feet_dynamics;
use plant::{FootHold, Outcome, Push};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use testkit::qp_fixtures::ProblemClass;
use testkit::tolerances::tolerances;

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

/// The controller's double-support dynamics (the wrenches that hold both feet for given
/// torques, and q̈) are the plant's `both_feet_dynamics`, which solves the same equations
/// another way (a Schur complement on the joint rows), for random configurations near the
/// default posture, random rates and random torques.
#[test]
fn the_controllers_double_support_dynamics_are_the_plants() {
    let model = model();
    let start = balanced_posture(&model, &WalkingParameters::refit().gait).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut worst = 0.0_f64;
    for _ in 0..200 {
        let mut q = start.q;
        let mut qd = Coordinates::zeros();
        for i in 3..DOF {
            q[i] += 0.2 * (rng.random::<f64>() - 0.5);
            qd[i] = 2.0 * (rng.random::<f64>() - 0.5);
        }
        let k = Kinematics::new(&q, &qd);
        let u = Torques::from_fn(|_, _| 40.0 * (rng.random::<f64>() - 0.5));
        let plant = both_feet_dynamics(&model, &k, &u, None, FootHold::Flat).unwrap();
        let ours = StandingDynamics::new(&model, &k)
            .unwrap()
            .with_torques(&u)
            .unwrap();
        let relative = |a: &[f64], b: &[f64]| {
            let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            a.iter()
                .zip(b)
                .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
                / scale.max(1.0)
        };
        let wrench = |w: &ContactWrench| [w.horizontal, w.vertical, w.moment];
        let differences = [
            relative(ours.acceleration.as_slice(), plant.acceleration.as_slice()),
            relative(&wrench(&ours.stance), &wrench(&plant.stance)),
            relative(&wrench(&ours.held), &wrench(&plant.held)),
        ];
        for d in differences {
            assert!(d < 1e-9, "{differences:?}");
            worst = worst.max(d);
        }
    }
    println!("worst relative difference (q̈, F_s, F_w): {worst:.2e}");
}

/// Stands the default model with `parameters` (and `push`) for 2 s through the host's
/// standing run ([`stand::run`]: the plant's standing checks, every QP also solved by
/// Clarabel), prints what it measured and checks the Clarabel agreement against the
/// tolerance table (the QP's Hessian is zero on the wrenches, strictly convex through the
/// equalities: that class's entry).
fn stand_for(parameters: StandingParameters, push: Option<Push>) -> StandRun {
    let model = model();
    let settings = StandSettings {
        duration: 2.0,
        push,
        parameters,
        cross_check: true,
    };
    let run = stand::run(&model, &settings).unwrap();
    println!("{}", serde_json::to_string(&run.summary).unwrap());
    let clarabel = run.summary.clarabel.unwrap();
    assert_eq!(clarabel.status_disagreements + clarabel.no_verdict, 0);
    assert_eq!(
        clarabel.compared,
        run.summary.qp.solved + run.summary.qp.without_torque_bounds
    );
    let tolerance = tolerances(ProblemClass::SemidefiniteWithEqualities).x;
    assert!(clarabel.worst_x < tolerance, "{:e}", clarabel.worst_x);
    run
}

fn errors(p: &PostureValues) -> [f64; 3] {
    [p.hip_ahead_m, p.hip_height_m, p.torso_rad]
}

/// Two seconds standing from the default posture at rest: every tick solved and every
/// check on both feet held (the run completes), both centres of pressure at least the
/// QP's margin inside their soles on every tick (without a push the plant's wrenches are
/// the QP's: the same torques on the same model), the posture held within a millimetre and
/// a milliradian over the second second, and every QP qp-lite's to Clarabel's tolerance.
#[test]
fn standing_two_seconds_holds_the_posture_on_both_soles() {
    let model = model();
    let parameters = StandingParameters::for_model(&model).unwrap();
    let run = stand_for(parameters, None);
    let s = &run.summary;
    assert_eq!(run.trajectory.outcome, Outcome::Completed);
    assert_eq!(
        (s.qp.solved, s.qp.without_torque_bounds, s.qp.held),
        (2000, 0, 0)
    );
    let margin = parameters.contact.cop_margin;
    let cop = [s.worst_cop_margin_m.stance, s.worst_cop_margin_m.held];
    assert!(cop.iter().all(|&c| c >= margin - 1e-9), "{cop:?}");
    let late = errors(&s.posture_error_second_half);
    assert!(late.iter().all(|&e| e < 1e-3), "{late:?}");
}

/// A 4 N·s horizontal push on the torso (40 N over 0.1 s, the sweep's push, at 0.5 s),
/// forward and backward, with and without the 30 N·m torque bound: still standing, every
/// check on both feet held on every tick and sub-step; the push moved the posture (by more
/// than a centimetre of hip or a centiradian of torso, so the test is not of nothing), and
/// from its largest V_ε after the push the CLF's value falls to the end at least at half the
/// rate c₃/ε it demands of every tick (half: the torques are held between ticks); with the
/// bound, no torque beyond it.
#[test]
fn a_four_newton_second_push_at_the_torso_leaves_it_standing() {
    let model = model();
    let parameters = StandingParameters::for_model(&model).unwrap();
    for limit in [None, Some(30.0)] {
        for impulse in [4.0, -4.0] {
            let mut p = parameters;
            p.torque_limit = limit;
            let settings = StandSettings::for_model(&model).unwrap().with_push(impulse);
            let run = stand_for(p, settings.push);
            let s = &run.summary;
            assert_eq!(run.trajectory.outcome, Outcome::Completed);
            assert_eq!(s.qp.held, 0);
            let cop = [s.worst_cop_margin_m.stance, s.worst_cop_margin_m.held];
            assert!(cop.iter().all(|&c| c > 0.0), "{cop:?}");
            let peak = errors(&s.posture_error_max);
            assert!(peak[0] > 1e-2 || peak[2] > 1e-2, "{peak:?}");
            let (at, largest) =
                run.clf
                    .iter()
                    .copied()
                    .enumerate()
                    .fold(
                        (0, 0.0),
                        |best, (i, v)| if v > best.1 { (i, v) } else { best },
                    );
            let end = run.clf.len() - 1;
            let controller = StandingController::new(model, p).unwrap();
            let rate = 0.5 * controller.clf().decay_rate();
            let elapsed = (end - at) as f64 * 1e-3;
            let bound = largest * (-rate * elapsed).exp();
            println!(
                "V largest {largest:.3e} at tick {at}, at the end {:.3e} (bound {bound:.3e})",
                run.clf[end]
            );
            assert!(run.clf[end] <= bound, "{} > {bound}", run.clf[end]);
            if let Some(limit) = limit {
                assert!(
                    s.max_torque_nm <= limit * (1.0 + 1e-9),
                    "{}",
                    s.max_torque_nm
                );
            }
        }
    }
}

/// The posture's set-point 20 % off in the hip's horizontal place or the torso's angle:
/// the robot moves to it and stands there, every check held. (Off by 20 % in height —
/// 17 cm — it does not: see `docs/standing.md`.)
#[test]
fn a_set_point_twenty_percent_off_in_place_or_lean_is_reached_standing() {
    let model = model();
    let parameters = StandingParameters::for_model(&model).unwrap();
    let p = parameters.posture;
    for scale in [0.8, 1.2] {
        for posture in [
            Posture {
                hip_ahead: scale * p.hip_ahead,
                ..p
            },
            Posture {
                torso: scale * p.torso,
                ..p
            },
        ] {
            let mut q = parameters;
            q.posture = posture;
            let run = stand_for(q, None);
            let s = &run.summary;
            assert_eq!(run.trajectory.outcome, Outcome::Completed);
            assert_eq!(s.qp.solved, 2000);
            let end = errors(&s.posture_error_end);
            assert!(end.iter().all(|&e| e < 1e-3), "{end:?}");
        }
    }
}
