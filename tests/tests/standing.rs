//! The standing controller in the plant and against its oracles: its double-support model
//! against the plant's two-foot dynamics, its QPs against Clarabel, and standing for 2 s in
//! the plant at the walking control rate (1 kHz, 10 sub-steps), with and without a push and
//! a torque bound, every physical check on both feet held on every tick and sub-step.
//!
//! Each run prints what it measured (the worst centre-of-pressure margin on each sole, the
//! posture error, the QP's iterations, the agreement with Clarabel).

use controller::biped::{BipedModel, BipedParameters, BipedState, ContactWrench, Coordinates, DOF};
use controller::biped::{JOINTS, Kinematics, Torques};
use controller::standing::dynamics::StandingDynamics;
use controller::standing::posture::balanced_posture;
use controller::standing::{
    Posture, StandingController, StandingParameters, StandingReport, StandingStatus,
};
use controller::walking::WalkingParameters;
use plant::double_support::both_feet_dynamics;
use plant::{FootHold, HybridSimulator, Outcome, Push, SimulationSettings, Trajectory};
use qp_oracle::{self as oracle, OracleStatus};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use testkit::qp_fixtures::ProblemClass;
use testkit::tolerances::tolerances;

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

fn default_start(model: &BipedModel) -> BipedState {
    let balanced = balanced_posture(model, &WalkingParameters::refit().gait).unwrap();
    BipedState {
        q: balanced.q,
        qd: Coordinates::zeros(),
    }
}

/// The controller's double-support dynamics (the wrenches that hold both feet for given
/// torques, and q̈) are the plant's `both_feet_dynamics`, which solves the same equations
/// another way (a Schur complement on the joint rows), for random configurations near the
/// default posture, random rates and random torques.
#[test]
fn the_controllers_double_support_dynamics_are_the_plants() {
    let model = model();
    let start = default_start(&model);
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

/// What a standing run measured.
struct Measured {
    run: Trajectory,
    /// The smallest distance of each foot's centre of pressure from its sole's edges, over
    /// every tick, m: stance, held.
    cop_margin: [f64; 2],
    /// The largest |y − y_d| of each output over the run, over its second half, and at its
    /// end.
    posture_error_max: [f64; 3],
    posture_error_late: [f64; 3],
    posture_error_end: [f64; 3],
    /// V_ε of each tick.
    clf: Vec<f64>,
    max_iterations: u32,
    statuses: [usize; 3],
    /// qp-lite's x against Clarabel's, worst relative difference over every tick.
    clarabel_worst_x: f64,
    clarabel_compared: usize,
}

fn stand(parameters: StandingParameters, push: Option<Push>, duration: f64) -> Measured {
    let model = model();
    let mut controller = StandingController::new(model, parameters).unwrap();
    let mut settings = SimulationSettings::for_model(&model, duration);
    settings.push = push;
    let simulator = HybridSimulator::new(model, settings).unwrap();
    let mut reports: Vec<StandingReport> = Vec::new();
    let mut clarabel_worst_x = 0.0_f64;
    let mut clarabel_compared = 0;
    let tolerance = tolerances(ProblemClass::SemidefiniteWithEqualities);
    let run = simulator.run_standing_controlled(default_start(&model), |_, x, _, _, _| {
        let report = controller.update(x);
        if !matches!(report.status, StandingStatus::Held(_)) {
            let reference = oracle::solve(controller.last_problem(), oracle::reference_settings());
            assert_eq!(
                reference.status,
                OracleStatus::Solved,
                "{:?}",
                reference.raw_status
            );
            // x as qp-lite solved it: the torques, the QP's wrenches, δ.
            let mut x = vec![0.0; controller::standing::VARIABLES];
            x[..JOINTS].copy_from_slice(report.torques.as_slice());
            x[6..9].copy_from_slice(&report.stance_wrench.unwrap());
            x[9..12].copy_from_slice(&report.held_wrench.unwrap());
            x[12] = report.relaxation.unwrap();
            let difference = oracle::relative_difference(&x, &reference.x);
            assert!(
                difference < tolerance.x,
                "qp-lite against Clarabel: {difference:e}"
            );
            clarabel_worst_x = clarabel_worst_x.max(difference);
            clarabel_compared += 1;
        }
        reports.push(report);
        report.torques
    });
    let foot = model.parameters().foot;
    let margin = |w: &ContactWrench| {
        let cop = w.center_of_pressure(foot.ankle_height).unwrap_or(f64::NAN);
        (foot.toe - cop).min(cop + foot.heel)
    };
    let mut cop_margin = [f64::INFINITY; 2];
    for sample in &run.samples {
        cop_margin[0] = cop_margin[0].min(margin(&sample.wrench));
        let held = sample.held_foot_wrench.map_or(f64::NAN, |w| margin(&w));
        cop_margin[1] = cop_margin[1].min(held);
    }
    let worst_error = |reports: &[StandingReport]| {
        let mut worst = [0.0_f64; 3];
        for report in reports {
            for (w, e) in worst.iter_mut().zip(report.posture_error) {
                *w = w.max(e.abs());
            }
        }
        worst
    };
    let posture_error_max = worst_error(&reports);
    let posture_error_late = worst_error(&reports[reports.len() / 2..]);
    let posture_error_end = reports.last().unwrap().posture_error.map(f64::abs);
    let mut statuses = [0; 3];
    for report in &reports {
        statuses[match report.status {
            StandingStatus::Solved => 0,
            StandingStatus::SolvedWithoutTorqueBounds(_) => 1,
            _ => 2,
        }] += 1;
    }
    let max_iterations = reports.iter().map(|r| r.qp_iterations).max().unwrap_or(0);
    Measured {
        run,
        cop_margin,
        posture_error_max,
        posture_error_late,
        posture_error_end,
        clf: reports.iter().map(|r| r.clf_value).collect(),
        max_iterations,
        statuses,
        clarabel_worst_x,
        clarabel_compared,
    }
}

fn print(name: &str, m: &Measured) {
    println!(
        "{name}: outcome {:?}; worst CoP margin stance {:.4} m, held {:.4} m; posture error \
         (hip ahead, hip height, torso) largest {:.2e} m, {:.2e} m, {:.2e} rad, over the \
         second second {:.2e} m, {:.2e} m, {:.2e} rad, at the end {:.2e}, {:.2e}, {:.2e}; QP iterations at most {}; ticks solved / without \
         torque bounds / held {:?}; Clarabel: {} QPs, worst relative x difference {:.2e}",
        m.run.outcome,
        m.cop_margin[0],
        m.cop_margin[1],
        m.posture_error_max[0],
        m.posture_error_max[1],
        m.posture_error_max[2],
        m.posture_error_late[0],
        m.posture_error_late[1],
        m.posture_error_late[2],
        m.posture_error_end[0],
        m.posture_error_end[1],
        m.posture_error_end[2],
        m.max_iterations,
        m.statuses,
        m.clarabel_compared,
        m.clarabel_worst_x,
    );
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
    let m = stand(parameters, None, 2.0);
    print("standing 2 s", &m);
    assert_eq!(m.run.outcome, Outcome::Completed);
    assert_eq!(m.statuses, [2000, 0, 0]);
    let margin = parameters.contact.cop_margin;
    assert!(
        m.cop_margin.iter().all(|&c| c >= margin - 1e-9),
        "{:?}",
        m.cop_margin
    );
    assert!(
        m.posture_error_late.iter().all(|&e| e < 1e-3),
        "{:?}",
        m.posture_error_late
    );
    assert_eq!(m.clarabel_compared, 2000);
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
        for force in [40.0, -40.0] {
            let push = Push {
                start: 0.5,
                duration: 0.1,
                force,
            };
            let mut p = parameters;
            p.torque_limit = limit;
            let m = stand(p, Some(push), 2.0);
            print(
                &format!("push {force:+} N × 0.1 s, torque bound {limit:?}"),
                &m,
            );
            assert_eq!(m.run.outcome, Outcome::Completed);
            assert_eq!(m.statuses[2], 0);
            assert!(m.cop_margin.iter().all(|&c| c > 0.0), "{:?}", m.cop_margin);
            let peak = m.posture_error_max;
            assert!(peak[0] > 1e-2 || peak[2] > 1e-2, "{peak:?}");
            let (at, largest) = m
                .clf
                .iter()
                .copied()
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (i, v)| if v > best.1 { (i, v) } else { best },
                );
            let end = m.clf.len() - 1;
            let rate = 0.5
                * StandingController::new(model, p)
                    .unwrap()
                    .clf()
                    .decay_rate();
            let elapsed = (end - at) as f64 * 1e-3;
            let bound = largest * (-rate * elapsed).exp();
            println!(
                "V largest {largest:.3e} at tick {at}, at the end {:.3e} (bound {bound:.3e})",
                m.clf[end]
            );
            assert!(m.clf[end] <= bound, "{} > {bound}", m.clf[end]);
            if let Some(limit) = limit {
                let largest = m
                    .run
                    .samples
                    .iter()
                    .map(|s| s.torques.amax())
                    .fold(0.0, f64::max);
                assert!(largest <= limit * (1.0 + 1e-9), "{largest}");
            }
        }
    }
}

/// The posture's set-point 20 % off in the hip's horizontal place or the torso's angle:
/// the robot moves to it and stands there, every check held. (Off by 20 % in height —
/// 17 cm — it does not: see the note in `docs/standing.md`.)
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
            let m = stand(q, None, 2.0);
            print(&format!("{posture:?}"), &m);
            assert_eq!(m.run.outcome, Outcome::Completed);
            assert_eq!(m.statuses, [2000, 0, 0]);
            assert!(
                m.posture_error_end.iter().all(|&e| e < 1e-3),
                "{:?}",
                m.posture_error_end
            );
        }
    }
}
