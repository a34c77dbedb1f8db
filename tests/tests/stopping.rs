//! Stopping: from walking to standing in double support, in the plant.
//!
//! - The plant's stopping landing (both feet held by the impact, six constraints) against an
//!   independent computation: the plastic impact solved as one KKT system by nalgebra's LU,
//!   from D and the six-row Jacobian, at the shipped gait's touchdown and at random states;
//!   kinetic energy is never gained.
//! - On a rigid ground (t_impact = 0) the shipped gait's own landing cannot be the stop: the
//!   plant names the failure (the old stance foot's impulse is negative) and the oracle
//!   agrees on that impulse; the landings whose impulses alone would hold both feet at that
//!   configuration form a thin wedge of touchdown velocities (the toe slapping down about a
//!   heel that barely descends), which the gait's touchdown, at any speed, is not in.
//! - On the default ground (t_impact = `plant::IMPACT_DURATION`, MuJoCo's measured landing
//!   transient) the load the old stance foot carries covers that impulse over the impact:
//!   `host-sim stop` completes and stands; 1 % short of the duration at which the load just
//!   covers the deficit the old failure returns, 1 % over it the foot no longer lifts.
//! - Nor can a closing step's impulse alone hold: the rear foot brought just ahead of the
//!   front foot and set down slowly, straight down, the plant's six-constraint impact pulls
//!   the old stance foot at any speed (the impulse scales with it), and at those
//!   configurations no touchdown direction holds both feet inside the cone μ = 0.6
//!   (`scripts/closing-step-landings` measures the whole grid).
//! - A touchdown in that wedge is a stopping landing that holds. From the state the shipped
//!   landing would leave if it held, the standing half of `host-sim stop` brings the hip to
//!   rest within its settling time and stands, every check holding.

use controller::biped::{
    BipedModel, BipedParameters, BipedState, ContactWrench, Coordinates, DOF, JOINTS, Kinematics,
    StepContext, index,
};
use controller::nalgebra::{SMatrix, SVector, Vector3};
use controller::standing::StandingParameters;
use controller::standing::posture::{Posture, configuration};
use experiments::runs::stop::{self, REST_SPEED, StandingPhase, StopSettings};
use plant::double_support::both_feet_impact;
use plant::{FailureKind, FootHold, HybridSimulator, Outcome, SimulationSettings};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use testkit::qp_fixtures::ProblemClass;
use testkit::tolerances::tolerances;

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

/// The six rows of both feet held: the swing foot's pose, then the stance foot's.
fn six_rows(model: &BipedModel, q: &Coordinates) -> SMatrix<f64, 6, DOF> {
    let foot = model.swing_foot(&Kinematics::at_rest(q));
    let mut j = SMatrix::<f64, 6, DOF>::zeros();
    j.fixed_rows_mut::<3>(0).copy_from(&foot.jacobian);
    for (r, c) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
        j[(3 + r, c)] = 1.0;
    }
    j
}

/// The plastic impact as one linear system, [D −Jᵀ; J 0] (q̇⁺, Λ) = (D q̇⁻, 0), solved by LU:
/// q̇⁺ and the six impulses (landing foot, then the old stance foot).
fn kkt_impact(model: &BipedModel, x: &BipedState) -> (SVector<f64, DOF>, SVector<f64, 6>) {
    let d = model.mass_matrix(&Kinematics::at_rest(&x.q));
    let j = six_rows(model, &x.q);
    let mut a = SMatrix::<f64, { DOF + 6 }, { DOF + 6 }>::zeros();
    let mut b = SVector::<f64, { DOF + 6 }>::zeros();
    for r in 0..DOF {
        for c in 0..DOF {
            a[(r, c)] = d[(r, c)];
        }
        for c in 0..6 {
            a[(r, DOF + c)] = -j[(c, r)];
        }
    }
    for r in 0..6 {
        for c in 0..DOF {
            a[(DOF + r, c)] = j[(r, c)];
        }
    }
    let momentum = d * x.qd;
    for r in 0..DOF {
        b[r] = momentum[r];
    }
    let solution = a.lu().solve(&b).expect("the KKT matrix is regular");
    (
        solution.fixed_rows::<DOF>(0).into_owned(),
        solution.fixed_rows::<6>(DOF).into_owned(),
    )
}

/// The default settings of a stop, without the Clarabel cross-check where a test does not
/// need it.
fn settings(cross_check: bool) -> StopSettings {
    StopSettings {
        cross_check,
        ..StopSettings::for_model(&model()).unwrap()
    }
}

/// An old stance foot that carries no load into the landing: the rigid impulse alone decides
/// (the closing-step and wedge tests measure the plastic impact itself).
const UNLOADED: ContactWrench = ContactWrench {
    horizontal: 0.0,
    vertical: 0.0,
    moment: 0.0,
};

/// The shipped gait's touchdown that would be the stop (the third landing).
fn shipped_touchdown() -> BipedState {
    let model = model();
    let s = settings(false);
    let mut plant = SimulationSettings::for_model(&model, 10.0);
    plant.max_steps = Some(s.steps);
    let simulator = HybridSimulator::new(model, plant).unwrap();
    let mut walking = controller::walking::WalkingController::new(model, s.walking).unwrap();
    let start = controller::walking::initial::initial_condition(&model, &s.walking.gait).unwrap();
    let run = simulator.run_controlled(
        BipedState {
            q: start.q,
            qd: start.qd,
        },
        |_, x, context, _, _| walking.update(x, context).torques,
    );
    assert_eq!(run.outcome, Outcome::Completed, "{:?}", run.outcome);
    run.impacts[s.steps - 1].before
}

#[test]
fn a_double_support_impact_is_the_kkt_solution_and_gains_no_energy() {
    let model = model();
    let touchdown = shipped_touchdown();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut states = vec![touchdown];
    for _ in 0..100 {
        let mut x = touchdown;
        for i in index::JOINT_START..DOF {
            x.q[i] += 0.1 * (rng.random::<f64>() - 0.5);
            x.qd[i] = 2.0 * (rng.random::<f64>() - 0.5);
        }
        states.push(x);
    }
    let mut worst = 0.0_f64;
    for x in &states {
        let k = Kinematics::new(&x.q, &x.qd);
        let plant = both_feet_impact(&model, &k, FootHold::Flat).unwrap();
        let (velocity, impulse) = kkt_impact(&model, x);
        let scale = 1.0 + impulse.amax();
        let ours = [
            plant.landing.x,
            plant.landing.y,
            plant.landing.z,
            plant.trailing.x,
            plant.trailing.y,
            plant.trailing.z,
        ];
        for (a, b) in ours.iter().zip(impulse.iter()) {
            worst = worst.max((a - b).abs() / scale);
        }
        for (a, b) in plant.velocity_after.iter().zip(velocity.iter()) {
            worst = worst.max((a - b).abs() / (1.0 + velocity.amax()));
        }
        // Both feet at rest after, and kinetic energy lost, never gained.
        let j = six_rows(&model, &x.q);
        assert!((j * plant.velocity_after).amax() < 1e-12);
        let before = model.kinetic_energy(&k);
        let after = model.kinetic_energy(&Kinematics::new(&x.q, &plant.velocity_after));
        assert!(after <= before + 1e-12, "{before} -> {after}");
    }
    println!("plant against the KKT solve, worst relative difference {worst:.2e}");
    assert!(worst < 1e-10, "{worst}");
}

/// The shipped walk's third landing made the stop on a rigid ground (t_impact = 0, the
/// plastic impact's limit, the load over the impact dropped): the plant names the failure,
/// at that landing, with the old stance foot's impulse that the KKT solve computes too; the
/// same landing in the walk lifts that foot.
#[test]
fn in_the_rigid_limit_the_shipped_gaits_own_landing_cannot_be_the_stop() {
    let model = model();
    let rigid = StopSettings {
        impact_duration: 0.0,
        ..settings(false)
    };
    let run = stop::run(&model, &rigid).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("the stop landed: {:?}", run.summary);
    };
    println!("{failure}");
    let FailureKind::StopTrailingFootLifts {
        vertical_impulse,
        load_impulse,
        heel_toe_velocity,
    } = failure.kind
    else {
        panic!("{failure}");
    };
    assert_eq!(failure.step, 2);
    assert_eq!(load_impulse, 0.0);
    let touchdown = shipped_touchdown();
    let (_, impulse) = kkt_impact(&model, &touchdown);
    assert!((impulse[4] - vertical_impulse).abs() < 1e-10, "{impulse}");
    assert!(vertical_impulse < 0.0);
    assert!(heel_toe_velocity.iter().all(|v| *v > 0.0));
    // The record of the landing that would have held both feet says the same.
    let (record, _) = run.summary.if_the_landing_held.as_ref().unwrap();
    assert_eq!(record.trailing_impulse_ns[1], vertical_impulse);
}

/// On the default ground (t_impact = [`plant::IMPACT_DURATION`], MuJoCo's measured landing
/// transient) the same landing holds: the old stance foot's impulse still pulls
/// (Λ_z < 0, the KKT solve's), the 280 N it carries into the landing covers it over the
/// impact, Λ + F·t_impact presses, on its sole and inside the cone, and `host-sim stop`
/// completes: the standing half at rest within its settling time and standing, every check
/// and QP holding. The criterion is Λ_z + F_z·t ≥ 0 exactly: 1 % below the duration
/// −Λ_z/F_z that record gives, the old failure returns, with both impulses; 1 % above, the
/// foot no longer lifts and the centre of pressure of Λ + F·t (barely pressing) is what
/// fails.
#[test]
fn with_the_measured_impact_duration_the_shipped_gait_stops_and_stands() {
    let model = model();
    let s = settings(true);
    assert_eq!(s.impact_duration, plant::IMPACT_DURATION);
    let run = stop::run(&model, &s).unwrap();
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        run.summary.failure
    );
    let record = run.summary.stop_landing.as_ref().unwrap();
    println!("{record:#?}");
    let (_, impulse) = kkt_impact(&model, &shipped_touchdown());
    assert!((impulse[4] - record.trailing_impulse_ns[1]).abs() < 1e-10);
    assert!(record.trailing_impulse_ns[1] < 0.0);
    let load = record.trailing_load.unwrap();
    let with_load = record.trailing_with_load_ns.unwrap();
    for i in 0..3 {
        let expected = record.trailing_impulse_ns[i] + load[i] * s.impact_duration;
        assert!((with_load[i] - expected).abs() < 1e-12);
    }
    assert!(with_load[1] > 0.0);
    let foot = model.parameters().foot;
    let cop = record.trailing_with_load_cop_m.unwrap();
    assert!(-foot.heel < cop && cop < foot.toe, "{cop}");
    assert!(record.trailing_with_load_friction_ratio.unwrap() < 0.8);
    assert!(run.summary.if_the_landing_held.is_none());
    check_standing_half(run.summary.standing.as_ref().unwrap(), &s);

    // The criterion's edge: the duration at which the load just covers the deficit.
    let edge = -record.trailing_impulse_ns[1] / load[1];
    println!("the load covers the deficit from t_impact = {edge:.3e} s");
    let short = stop::run(
        &model,
        &StopSettings {
            impact_duration: 0.99 * edge,
            ..settings(false)
        },
    )
    .unwrap();
    let Outcome::Failed(failure) = short.trajectory.outcome else {
        panic!("held at 0.99 of the edge: {:?}", short.summary);
    };
    let FailureKind::StopTrailingFootLifts {
        vertical_impulse,
        load_impulse,
        ..
    } = failure.kind
    else {
        panic!("{failure}");
    };
    assert_eq!(failure.step, 2);
    assert_eq!(vertical_impulse, record.trailing_impulse_ns[1]);
    assert!((load_impulse - 0.99 * edge * load[1]).abs() < 1e-12);
    // 1 % over it the foot no longer lifts; Λ + F·t then barely presses, its centre of
    // pressure far off the sole: the sole's check on the covered impulse is what fails.
    let over = stop::run(
        &model,
        &StopSettings {
            impact_duration: 1.01 * edge,
            ..settings(false)
        },
    )
    .unwrap();
    let Outcome::Failed(failure) = over.trajectory.outcome else {
        panic!("held at 1.01 of the edge: {:?}", over.summary);
    };
    assert_eq!(failure.step, 2);
    assert!(
        matches!(failure.kind, FailureKind::TrailingFootTipping { .. }),
        "{failure}"
    );
}

/// The touchdown velocities (ẋ, ż, φ̇) of the landing foot (the old stance foot at rest) at
/// configuration `q` that a stopping landing can have: the sole flat and coming down (neither
/// heel nor toe rising), and both impulses of the six-constraint impact pressing, inside the
/// cone μ and on their soles. Sampled on the unit sphere of (ẋ, ż, ℓφ̇), ℓ = 0.1 m.
fn admissible_touchdowns(model: &BipedModel, q: &Coordinates, mu: f64) -> Vec<Vector3<f64>> {
    let k = Kinematics::at_rest(q);
    let j = six_rows(model, q);
    let d = model.mass_matrix(&k);
    let s = j * d.try_inverse().unwrap() * j.transpose();
    let s_inv = s.try_inverse().unwrap();
    let foot = model.parameters().foot;
    let n = 400;
    let mut found = Vec::new();
    for a in 0..n {
        for b in 0..n {
            let polar = std::f64::consts::PI * (a as f64 + 0.5) / n as f64;
            let azimuth = std::f64::consts::TAU * b as f64 / n as f64;
            let v = Vector3::new(
                polar.sin() * azimuth.cos(),
                polar.cos(),
                polar.sin() * azimuth.sin() / 0.1,
            );
            let heel = v.y - v.z * foot.heel;
            let toe = v.y + v.z * foot.toe;
            if heel > 0.0 || toe > 0.0 {
                continue;
            }
            let velocity = SMatrix::<f64, 6, 1>::from_fn(|r, _| if r < 3 { v[r] } else { 0.0 });
            let impulse = -(s_inv * velocity);
            let holds = [0, 3].into_iter().all(|first| {
                let w = ContactWrench::from_constraint_order(&Vector3::new(
                    impulse[first],
                    impulse[first + 1],
                    impulse[first + 2],
                ));
                w.vertical > 0.0
                    && w.horizontal.abs() <= mu * w.vertical
                    && w.center_of_pressure(foot.ankle_height)
                        .is_some_and(|c| c >= -foot.heel && c <= foot.toe)
            });
            if holds {
                found.push(v);
            }
        }
    }
    found
}

/// Why the shipped landing cannot stop: at its configuration, the touchdowns that hold both
/// feet are a thin wedge in which the toe slaps down (the foot turning toe-down many times
/// faster than it descends, the heel barely descending); the gait's own touchdown, whose
/// direction no change of speed alters, is far outside it. A touchdown in the wedge is a
/// stopping landing the plant accepts (its impulses press both feet, energy is lost).
#[test]
fn the_landings_that_hold_both_feet_are_a_toe_slap() {
    let model = model();
    let touchdown = shipped_touchdown();
    let k = Kinematics::new(&touchdown.q, &touchdown.qd);
    let gait = model.swing_foot(&k).jacobian * touchdown.qd;
    let wedge = admissible_touchdowns(&model, &touchdown.q, 0.8);
    let more_friction = admissible_touchdowns(&model, &touchdown.q, 1.2);
    println!(
        "the gait's touchdown (ẋ, ż, φ̇) = {:.4} m/s, {:.4} m/s, {:.4} rad/s; admissible \
         directions of 400 × 400: {} at μ = 0.8, {} at μ = 1.2",
        gait.x,
        gait.y,
        gait.z,
        wedge.len(),
        more_friction.len()
    );
    assert!(!wedge.is_empty() && wedge.len() < more_friction.len());
    for v in &wedge {
        // ℓφ̇ against ż: the toe slapping down.
        assert!(v.z * 0.1 / v.y > 1.5, "{v}");
    }
    let shipped = Vector3::new(gait.x, gait.y, gait.z * 0.1).normalize();
    let nearest = wedge
        .iter()
        .map(|v| (Vector3::new(v.x, v.y, 0.1 * v.z).normalize() - shipped).norm())
        .fold(f64::INFINITY, f64::min);
    println!("the nearest admissible direction is {nearest:.3} away (unit vectors)");
    assert!(nearest > 0.3);

    // The middle of the wedge, at the gait's descent speed: the joints' rates changed by the
    // least that gives the landing foot that velocity.
    let middle = wedge.iter().sum::<Vector3<f64>>() / wedge.len() as f64;
    let target = Vector3::new(middle.x, middle.y, middle.z) * (gait.y / middle.y);
    let foot = model.swing_foot(&k);
    let jj = foot
        .jacobian
        .fixed_columns::<JOINTS>(index::JOINT_START)
        .into_owned();
    let change = jj.transpose() * (jj * jj.transpose()).try_inverse().unwrap() * (target - gait);
    let mut slap = touchdown;
    for i in 0..JOINTS {
        slap.qd[index::JOINT_START + i] += change[i];
    }
    let simulator =
        HybridSimulator::new(model, SimulationSettings::for_model(&model, 3.5)).unwrap();
    let event = simulator
        .stop_impact(&slap, 0.0, &StepContext::first(&slap.q), &UNLOADED)
        .unwrap();
    let trailing = event.trailing_impulse.unwrap();
    println!(
        "toe-slap landing: impulses {:?} and {trailing:?} N·s, kinetic energy {:?} J",
        event.impulse, event.kinetic_energy
    );
    assert!(trailing[1] > 0.0 && event.impulse[1] > 0.0);
    assert!(event.kinetic_energy[1] < event.kinetic_energy[0]);
}

/// A closing step's landing: in single support on the front foot, the rear foot brought
/// forward to land just ahead of it (the plant's landing must be ahead of the stance foot)
/// and set down straight, slowly. At each of these configurations (the default posture's hip
/// height and lean, the hip over the feet) the plant's stopping landing pulls the old stance
/// foot, at 1 cm/s and at 1 mm/s alike, its impulse ten times smaller at the slower
/// touchdown (linear in the velocity: no speed changes its sign), and no sampled touchdown
/// direction holds both feet inside the cone μ = 0.6.
#[test]
fn a_closing_steps_slow_landing_cannot_be_the_stop() {
    let model = model();
    let default = StandingParameters::for_model(&model).unwrap().posture;
    let start = controller::walking::initial::initial_condition(
        &model,
        &controller::walking::WalkingParameters::refit().gait,
    )
    .unwrap();
    let held_z = model.swing_foot(&Kinematics::at_rest(&start.q)).pose.y;
    let simulator =
        HybridSimulator::new(model, SimulationSettings::for_model(&model, 3.5)).unwrap();
    // (landing ankle ahead of the stance ankle, hip ahead of the stance ankle), m.
    for (ahead, hip) in [(0.02, 0.0), (0.02, 0.03), (0.05, 0.03)] {
        let posture = Posture {
            hip_ahead: hip - 0.5 * ahead,
            ..default
        };
        let held = Vector3::new(start.q[index::PX] + ahead, held_z, 0.0);
        let q = configuration(&model, &posture, &held, &start.q).unwrap();
        let foot = model.swing_foot(&Kinematics::at_rest(&q));
        let jj = foot
            .jacobian
            .fixed_columns::<JOINTS>(index::JOINT_START)
            .into_owned();
        let pinv = jj.transpose() * (jj * jj.transpose()).try_inverse().unwrap();
        let mut impulses = Vec::new();
        for speed in [0.01, 0.001] {
            let rates = pinv * Vector3::new(0.0, -speed, 0.0);
            let mut x = BipedState {
                q,
                qd: Coordinates::zeros(),
            };
            for i in 0..JOINTS {
                x.qd[index::JOINT_START + i] = rates[i];
            }
            let touchdown = model.swing_foot(&Kinematics::new(&x.q, &x.qd)).jacobian * x.qd;
            assert!((touchdown - Vector3::new(0.0, -speed, 0.0)).amax() < 1e-12);
            let verdict = simulator.stop_impact(&x, 0.0, &StepContext::first(&x.q), &UNLOADED);
            let Err(FailureKind::StopTrailingFootLifts {
                vertical_impulse, ..
            }) = verdict
            else {
                panic!("{ahead} {hip} {speed}: {verdict:?}");
            };
            impulses.push(vertical_impulse);
        }
        let admissible = admissible_touchdowns(&model, &q, 0.6);
        println!(
            "feet {ahead} m apart, hip {hip} m: old stance foot's impulse {impulses:?} N·s; \
             directions holding both feet of 400 × 400: {} at μ = 0.8, {} at μ = 0.6, {} at \
             μ = 1.2",
            admissible_touchdowns(&model, &q, 0.8).len(),
            admissible.len(),
            admissible_touchdowns(&model, &q, 1.2).len(),
        );
        assert!(impulses[0] < 0.0);
        assert!(
            (impulses[1] / impulses[0] - 0.1).abs() < 1e-9,
            "{impulses:?}"
        );
        assert!(admissible.is_empty(), "{ahead} {hip}: {admissible:?}");
    }
}

/// Checks one standing half of a stop: standing to the end, at rest (< 1 mm/s) within the
/// settling time and for the standing time after it, both centres of pressure at least the
/// QP's margin inside their soles (up to the tracking), every friction ratio inside μ_k,
/// every tick solved, and qp-lite within the tolerance table of Clarabel.
fn check_standing_half(phase: &StandingPhase, s: &StopSettings) {
    println!("{phase:#?}");
    assert_eq!(phase.outcome, "completed", "{:?}", phase.failure);
    let rest = phase.time_to_rest_s.expect("the hip comes to rest");
    assert!(rest <= s.settling_time, "{rest}");
    assert!(phase.stood_at_rest_s.unwrap() >= s.stand_time);
    assert!(phase.hip_speed_after_rest_mps.unwrap() < REST_SPEED);
    let margin = s.standing.contact.cop_margin;
    assert!(phase.worst_cop_margin_m.stance > 0.9 * margin);
    assert!(phase.worst_cop_margin_m.held > 0.9 * margin);
    assert!(phase.max_friction_ratio.stance <= s.standing.contact.friction);
    assert!(phase.max_friction_ratio.held <= s.standing.contact.friction);
    assert_eq!(phase.qp.held + phase.qp.without_torque_bounds, 0);
    if let Some(c) = phase.clarabel {
        assert_eq!(c.status_disagreements + c.no_verdict, 0);
        assert!(c.compared > 0);
        let tolerance = tolerances(ProblemClass::SemidefiniteWithEqualities).x;
        assert!(c.worst_x < tolerance, "{}", c.worst_x);
    }
}

/// `host-sim stop`'s standing half on a rigid ground from the state the shipped landing would
/// leave if both feet held: at rest and standing, every check holding, every QP agreeing with
/// Clarabel.
#[test]
fn from_the_held_landings_state_the_standing_controller_comes_to_rest() {
    let s = StopSettings {
        impact_duration: 0.0,
        ..settings(true)
    };
    let run = stop::run(&model(), &s).unwrap();
    let (record, phase) = run.summary.if_the_landing_held.as_ref().unwrap();
    println!("{record:#?}");
    assert!(record.kinetic_energy_j[1] < record.kinetic_energy_j[0]);
    check_standing_half(phase, &s);
}
