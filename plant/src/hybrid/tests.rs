//! The hybrid simulator's own tests: the landing's choice between lifting the trailing foot
//! and holding it, and double support's lift-off.

use controller::biped::{BipedParameters, relabel_joints, thesis_initial_configuration};
use controller::nalgebra::{SMatrix, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::double_support::both_feet_impact;
use crate::world::Ground;

fn simulator() -> HybridSimulator {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let settings = SimulationSettings::for_model(&model, 1.0);
    HybridSimulator::new(model, settings).unwrap()
}

/// The thesis's configuration with the other foot's hip, knee and ankle moved (Newton)
/// until that foot lies flat on the ground 0.15 m behind the stance foot.
fn both_feet_down(simulator: &HybridSimulator) -> Coordinates {
    both_feet_down_at(simulator, 0.15)
}

/// The same with the other foot `behind` m behind the stance foot.
fn both_feet_down_at(simulator: &HybridSimulator, behind: f64) -> Coordinates {
    let model = simulator.model();
    let ankle_height = model.parameters().foot.ankle_height;
    let mut q = thesis_initial_configuration(ankle_height);
    let columns = [index::NSH, index::NSK, index::NSA];
    for _ in 0..30 {
        let foot = model.swing_foot(&Kinematics::at_rest(&q));
        let error = foot.pose - Vector3::new(-behind, ankle_height, 0.0);
        let jacobian = SMatrix::<f64, 3, 3>::from_fn(|r, c| foot.jacobian[(r, columns[c])]);
        let step = jacobian.try_inverse().unwrap() * error;
        for (c, &i) in columns.iter().enumerate() {
            q[i] -= step[c];
        }
    }
    let foot = model.swing_foot(&Kinematics::at_rest(&q)).pose;
    assert!(
        (foot - Vector3::new(-behind, ankle_height, 0.0)).amax() < 1e-12,
        "{foot}"
    );
    q
}

/// The landing's two candidate impacts are complementary: when the single-foot impact
/// lifts the trailing foot, holding that foot down too would need the ground to pull it.
#[test]
fn a_landing_lifts_the_trailing_foot_only_where_holding_it_would_pull() {
    let simulator = simulator();
    let model = *simulator.model();
    let q = relabel_joints(&both_feet_down(&simulator));
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let context = StepContext::first(&q);
    let mut lifted = 0;
    for _ in 0..200 {
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..controller::biped::DOF {
            qd[i] = rng.random::<f64>() - 0.5;
        }
        let x = BipedState { q, qd };
        let k = Kinematics::new(&x.q, &x.qd);
        let single = model.impact(&k).unwrap();
        let after = Kinematics::new(&single.q, &single.qd);
        let up = model
            .swing_heel_toe(&after)
            .iter()
            .all(|point| point.velocity(&single.qd).y >= 0.0);
        let both = both_feet_impact(&model, &k, FootHold::Flat).unwrap();
        if up {
            lifted += 1;
            assert!(both.trailing.y <= 1e-12, "{}", both.trailing);
        }
        if let Ok(event) = simulator.impact(&x, 0.0, &context) {
            assert_eq!(
                event.trailing_impulse.is_none(),
                event.lift_off == Some(0.0)
            );
        }
    }
    assert!(lifted >= 10, "{lifted}");
}

/// Double support at rest, the torques holding a static posture in which the other foot
/// bears a load that falls tick by tick: the plant's force on that foot is that load, and
/// the foot lifts off at the tick where it reaches zero.
#[test]
fn double_support_bears_the_static_load_and_ends_where_it_reaches_zero() {
    let simulator = simulator();
    let model = *simulator.model();
    // Standing straight, the feet side by side, so that the centre of mass stays over
    // the stance sole as the other foot unloads.
    let mut q = Coordinates::zeros();
    q[index::PZ] = model.parameters().foot.ankle_height;
    q[index::SK] = 0.05;
    q[index::NSK] = 0.05;
    let mut state = BipedState {
        q,
        qd: Coordinates::zeros(),
    };
    let at_rest = Kinematics::at_rest(&q);
    let gravity = model.bias_forces(&at_rest);
    let foot = model.swing_foot(&at_rest);
    // Half the weight on each foot (the feet side by side share it as the torques say).
    let p = model.parameters();
    let weight = p.total_mass() * p.gravity;
    let share = 0.5 * weight;
    let load = |tick: usize| share * (1.0 - tick as f64 / 5.0);
    let hold = |load: f64| {
        let f = Vector3::new(0.0, load, 0.0);
        let generalised = gravity - foot.jacobian.transpose() * f;
        Torques::from_fn(|i, _| generalised[index::JOINT_START + i])
    };
    let mut walker = Walker {
        simulator: &simulator,
        support: Support::Double(FootHold::Flat),
        strike: None,
        guard_armed: false,
        context: StepContext::first(&state.q),
        impacts: Vec::new(),
        end_time: 0.0,
        evaluated: Cell::new(None),
        standing: false,
    };
    walker.impacts.push(ImpactEvent {
        t: 0.0,
        step: 0,
        before: state,
        after: state,
        impulse: [0.0; 3],
        height_rate: 0.0,
        kinetic_energy: [0.0; 2],
        trailing_foot_velocity: [0.0; 2],
        trailing_impulse: Some([0.0; 3]),
        trailing_hold: Some(FootHold::Flat),
        trailing_load: None,
        lift_off: None,
        strike: None,
    });
    let clock = simulator.settings().clock;
    let mut borne = Vec::new();
    let result = run_fixed_rate(&mut walker, &clock, 8, &mut state, |walker, tick, _, x| {
        let u = hold(load(tick));
        let contact = simulator
            .contact(x, &u, None, walker.support)
            .map_err(|e| Halt::failed(0.0, e))?;
        borne.push(contact.held.map(|w| w.vertical));
        Ok(u)
    });
    if let Err(Stopped {
        t,
        reason: Halt::Failed { kind, .. },
    }) = &result
    {
        panic!("stopped at {t}: {kind}; {borne:?}");
    }
    // At rest the plant's force is the posture's load.
    assert!(
        (borne[0].unwrap() - share).abs() < 1e-9 * weight,
        "{:?}",
        borne[0]
    );
    for (tick, force) in borne.iter().enumerate().take(5).skip(1) {
        let force = force.expect("still pressed");
        assert!(
            (force - load(tick)).abs() < 1e-3 * weight,
            "{tick}: {force}"
        );
    }
    assert!(borne[5..].iter().all(Option::is_none), "{borne:?}");
    assert_eq!(walker.impacts[0].lift_off, Some(0.005));
}

/// Standing, the same unloading of the other foot is a failure, not a lift-off: the run
/// stops with [`FailureKind::StandingFootLeftFlat`] at the tick where its load reaches
/// zero, and while it is loaded both feet's wrenches are recorded, the stance foot's
/// bearing the rest of the weight.
#[test]
fn standing_fails_where_the_other_foot_lifts_off() {
    let simulator = simulator();
    let model = *simulator.model();
    let mut q = Coordinates::zeros();
    q[index::PZ] = model.parameters().foot.ankle_height;
    q[index::SK] = 0.05;
    q[index::NSK] = 0.05;
    let at_rest = Kinematics::at_rest(&q);
    let gravity = model.bias_forces(&at_rest);
    let foot = model.swing_foot(&at_rest);
    let p = model.parameters();
    let weight = p.total_mass() * p.gravity;
    let share = 0.5 * weight;
    let load = |t: f64| share * (1.0 - t / 0.005);
    let run = simulator.run_standing_controlled(
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
        |t, _, _, _, _| {
            let f = Vector3::new(0.0, load(t), 0.0);
            let generalised = gravity - foot.jacobian.transpose() * f;
            Torques::from_fn(|i, _| generalised[index::JOINT_START + i])
        },
    );
    let Outcome::Failed(failure) = run.outcome else {
        panic!("standing went on: {:?}", run.outcome);
    };
    assert_eq!(
        failure.kind,
        FailureKind::StandingFootLeftFlat { lifted_off: true },
        "{failure}"
    );
    assert!((failure.t - 0.005).abs() < 1e-9, "{failure}");
    let first = run.samples[0];
    let held = first.held_foot_wrench.expect("both feet held");
    assert!((held.vertical - share).abs() < 1e-9 * weight);
    assert!((first.wrench.vertical + held.vertical - weight).abs() < 1e-6 * weight);
    assert!(run.impacts.is_empty());
}

/// The thesis's start seen from its rear foot (the same configuration with that foot as
/// the stance foot): the front foot flat on the ground ahead, then turned toe-up by `pitch`
/// (rad) and lifted (its knee bent) until its heel is `heel` (m) up.
fn landing_foot(simulator: &HybridSimulator, pitch: f64, heel: f64) -> Coordinates {
    let model = simulator.model();
    let start = both_feet_down(simulator);
    let rear = model.swing_foot(&Kinematics::at_rest(&start)).pose;
    let mut q = relabel_joints(&start);
    q[index::PX] = rear.x;
    q[index::PZ] = rear.y;
    q[index::SF] = rear.z;
    // Newton on the swing knee and ankle for the heel's and the toe's heights.
    let foot = model.parameters().foot;
    let toe = heel + (foot.heel + foot.toe) * pitch.sin();
    let columns = [index::NSK, index::NSA];
    for _ in 0..30 {
        let [heel_point, toe_point] = model.swing_heel_toe(&Kinematics::at_rest(&q));
        let error = controller::nalgebra::Vector2::new(
            heel_point.position.y - heel,
            toe_point.position.y - toe,
        );
        let jacobian = SMatrix::<f64, 2, 2>::from_fn(|r, c| {
            [heel_point, toe_point][r].jacobian[(1, columns[c])]
        });
        let step = jacobian.try_inverse().unwrap() * error;
        q[columns[0]] -= step.x;
        q[columns[1]] -= step.y;
    }
    q
}

/// The landing event is the flat sole's guard for a foot that comes down flat, and a
/// pitched foot's lower corner once it is the scuffing depth under the ground: the heel of
/// a toe-up foot. The strike stops the heel with a pressing impulse and leaves the foot
/// free to turn about it; once the toe is down too, the foot has come down flat.
#[test]
fn a_pitched_landing_strikes_its_lower_corner_first() {
    let simulator = simulator();
    let model = *simulator.model();
    let ground = SwingGround {
        behind: 0.0,
        ahead: 0.0,
    };
    let depth = simulator.settings().domain.penetration_tolerance;
    let flat = BipedState {
        q: landing_foot(&simulator, 0.0, 0.002),
        qd: Coordinates::zeros(),
    };
    assert_eq!(
        simulator.landing(&flat, &ground),
        simulator.guard(&flat, &ground)
    );
    assert_eq!(simulator.struck_corner(&flat, &ground), None);

    // Toe-up by 0.05 rad, the heel at the depth, coming down at 0.1 m/s.
    let q = landing_foot(&simulator, 0.05, -depth);
    let k = Kinematics::at_rest(&q);
    let [heel, toe] = model.swing_heel_toe(&k);
    assert!(toe.position.y > heel.position.y + 0.005);
    let joints = model
        .swing_foot(&k)
        .jacobian
        .fixed_columns::<6>(index::JOINT_START)
        .into_owned();
    let rates = joints.pseudo_inverse(1e-12).unwrap() * Vector3::new(0.0, -0.1, 0.0);
    let mut qd = Coordinates::zeros();
    qd.fixed_rows_mut::<6>(index::JOINT_START).copy_from(&rates);
    let pitched = BipedState { q, qd };
    assert!(simulator.landing(&pitched, &ground).abs() < 1e-12);
    assert!(simulator.guard(&pitched, &ground) > 0.001);
    assert_eq!(simulator.struck_corner(&pitched, &ground), Some(false));

    let (after, strike) = simulator.corner_strike(&pitched, false, 0.5, true).unwrap();
    assert!(!strike.toe && strike.impulse[1] > 0.0);
    assert!((strike.pitch.abs() - 0.05).abs() < 0.02, "{}", strike.pitch);
    let [heel, _] = model.swing_heel_toe(&Kinematics::new(&after.q, &after.qd));
    assert!(heel.velocity(&after.qd).amax() < 1e-12);
    let hold = FootHold::Heel;
    assert!(simulator.is_landing(&after));
    assert!(simulator.flat_gap(&after, hold) > 0.005);
    assert!(!simulator.comes_down_flat(&after, hold));
    // Turned back flat about the heel: down.
    let turned = BipedState {
        q: landing_foot(&simulator, 0.0, -depth),
        qd: Coordinates::zeros(),
    };
    assert!(simulator.flat_gap(&turned, hold).abs() < 1e-12);
    assert!(simulator.comes_down_flat(&turned, hold));
}

/// After a step shorter than half a foot the trailing toe begins the next step past the
/// middle of the stance sole, on the tile it stands on: with a step up ahead, that toe is
/// not inside the step (the lane's edge is at the toe), while the same foot at the same
/// place, had the step begun with it farther back, would be over the step and scuffing.
#[test]
fn a_lanes_edge_stays_ahead_of_the_toe_that_stood_behind_it() {
    let base = simulator();
    let mut settings = base.settings;
    // Step 0 lands on the new height, so during step 1 the swing foot lifts from tile 0 at
    // the old height and lands 1 cm up.
    settings.ground = Some(Ground::Step {
        step: 0,
        height: 0.01,
    });
    let simulator = HybridSimulator::new(*base.model(), settings).unwrap();
    let short = both_feet_down_at(&simulator, 0.09);
    let [_, toe] = simulator
        .model()
        .swing_heel_toe(&Kinematics::at_rest(&short));
    assert!(
        toe.position.x > 0.06,
        "the toe past the stance sole's middle: {toe:?}"
    );
    let x = BipedState {
        q: short,
        qd: Coordinates::zeros(),
    };
    let began_here = StepContext {
        step: 1,
        started_at: 0.0,
        start_configuration: short,
    };
    assert_eq!(
        simulator.check_posture(&x, &began_here, Support::Single),
        Ok(())
    );
    let began_behind = StepContext {
        start_configuration: both_feet_down(&simulator),
        ..began_here
    };
    assert!(matches!(
        simulator.check_posture(&x, &began_behind, Support::Single),
        Err(FailureKind::Scuffing { .. })
    ));
}

/// The stopping landing holds both feet with the six-constraint impact: where that impact
/// would pull the old stance foot (the landing alone lifts it), the stop fails, named, with
/// that impulse; where it presses (on a ground with enough friction), the event holds both
/// feet flat and at rest, its impulses are the impact's, and kinetic energy is not gained.
#[test]
fn a_stopping_landing_holds_both_feet_or_names_the_foot_that_would_lift() {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let q = relabel_joints(&both_feet_down(&simulator()));
    let context = StepContext::first(&q);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut lifted, mut held) = (0, 0);
    for (n, friction) in [0.8, 5.0].into_iter().cycle().take(400).enumerate() {
        let mut settings = SimulationSettings::for_model(&model, 1.0);
        settings.friction = friction;
        let simulator = HybridSimulator::new(model, settings).unwrap();
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..controller::biped::DOF {
            qd[i] = rng.random::<f64>() - 0.5;
        }
        let x = BipedState { q, qd };
        let k = Kinematics::new(&x.q, &x.qd);
        let both = both_feet_impact(&model, &k, FootHold::Flat).unwrap();
        let landing = ContactWrench::from_constraint_order(&both.landing);
        let landing_holds = simulator.contact_limits(&landing, 0.0).is_ok();
        // An unloaded old stance foot: the rigid impulse alone decides.
        match simulator.stop_impact(&x, 0.25, &context, &UNLOADED) {
            Err(FailureKind::StopTrailingFootLifts {
                vertical_impulse, ..
            }) => {
                assert!(landing_holds, "{n}");
                assert_eq!(vertical_impulse, both.trailing.y);
                assert!(vertical_impulse < 0.0);
                lifted += 1;
            }
            Err(other) => {
                // Only the landing foot's own checks, or the old stance foot's cone and
                // centre of pressure once it presses, come before.
                assert!(!landing_holds || both.trailing.y >= 0.0, "{n}: {other}");
            }
            Ok(event) => {
                held += 1;
                assert!(landing_holds && both.trailing.y >= 0.0);
                assert_eq!(event.trailing_hold, Some(FootHold::Flat));
                assert_eq!(
                    event.trailing_impulse,
                    Some([both.trailing.x, both.trailing.y, both.trailing.z])
                );
                assert_eq!(
                    event.impulse,
                    [both.landing.x, both.landing.y, both.landing.z]
                );
                assert_eq!(event.lift_off, None);
                let after = Kinematics::new(&event.after.q, &event.after.qd);
                assert!((model.swing_foot(&after).jacobian * event.after.qd).amax() < 1e-12);
                let [before, after] = event.kinetic_energy;
                assert!(after <= before + 1e-12, "{before} -> {after}");
            }
        }
    }
    println!("{lifted} stops would lift the old stance foot, {held} held both feet");
    assert!(lifted > 0 && held > 0, "{lifted} {held}");
}

/// A foot that carries nothing into the landing.
const UNLOADED: ContactWrench = ContactWrench {
    horizontal: 0.0,
    vertical: 0.0,
    moment: 0.0,
};

/// The stopping landing's criterion with a loaded old stance foot: where the six-constraint
/// impact would pull that foot (Λ_z < 0), a load F at its ankle covers the deficit over the
/// impact's duration t exactly when Λ_z + F_z·t ≥ 0. With a load whose horizontal force and
/// moment cancel the impulse's over t (so that only the normal component decides), F_z 0.1 %
/// short of −Λ_z/t fails with `StopTrailingFootLifts` naming both impulses, 0.1 % over holds
/// both feet with the load in the record; the cone is checked on Λ + F·t (a horizontal load
/// that puts Λ + F·t outside it slips); with t = 0 (the rigid limit) any load fails again.
#[test]
fn a_stopping_landings_deficit_is_covered_by_the_load_over_the_impact_or_the_foot_lifts() {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let q = relabel_joints(&both_feet_down(&simulator()));
    let context = StepContext::first(&q);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let t = IMPACT_DURATION;
    let ankle_height = model.parameters().foot.ankle_height;
    let mut settings = SimulationSettings::for_model(&model, 1.0);
    let simulator = HybridSimulator::new(model, settings).unwrap();
    settings.impact_duration = 0.0;
    let rigid = HybridSimulator::new(model, settings).unwrap();
    let mut checked = 0;
    for n in 0..400 {
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..controller::biped::DOF {
            qd[i] = rng.random::<f64>() - 0.5;
        }
        let x = BipedState { q, qd };
        let both = both_feet_impact(&model, &Kinematics::new(&x.q, &x.qd), FootHold::Flat).unwrap();
        let landing = ContactWrench::from_constraint_order(&both.landing);
        if both.trailing.y >= 0.0 || simulator.contact_limits(&landing, 0.0).is_err() {
            continue;
        }
        let deficit = -both.trailing.y;
        // Λ + F·t = (h·t, (factor − 1)·deficit, a·h·t): its centre of pressure at the ankle.
        let load = |factor: f64, h: f64| ContactWrench {
            horizontal: -both.trailing.x / t + h,
            vertical: factor * deficit / t,
            moment: -both.trailing.z / t + ankle_height * h,
        };
        match simulator.stop_impact(&x, 0.25, &context, &load(0.999, 0.0)) {
            Err(FailureKind::StopTrailingFootLifts {
                vertical_impulse,
                load_impulse,
                ..
            }) => {
                assert_eq!(vertical_impulse, both.trailing.y, "{n}");
                assert!((load_impulse - 0.999 * deficit).abs() < 1e-12, "{n}");
            }
            other => panic!("{n}: a load 0.1 % short of the deficit: {other:?}"),
        }
        let covered = load(1.001, 0.0);
        match simulator.stop_impact(&x, 0.25, &context, &covered) {
            Ok(event) => {
                assert_eq!(event.trailing_hold, Some(FootHold::Flat));
                assert_eq!(
                    event.trailing_load,
                    Some([covered.horizontal, covered.vertical, covered.moment])
                );
                // The impulse recorded is the impact's own, not the load's.
                assert_eq!(
                    event.trailing_impulse,
                    Some([both.trailing.x, both.trailing.y, both.trailing.z])
                );
            }
            Err(other) => panic!("{n}: a load 0.1 % over the deficit: {other}"),
        }
        // Covered twice over, Λ + F·t = (h·t, deficit, a·h·t) with h·t = 1.6·deficit: twice
        // the cone's μ = 0.8.
        let sliding = load(2.0, 1.6 * deficit / t);
        assert!(
            matches!(
                simulator.stop_impact(&x, 0.25, &context, &sliding),
                Err(FailureKind::TrailingFootSlipping { .. })
            ),
            "{n}"
        );
        assert!(
            matches!(
                rigid.stop_impact(&x, 0.25, &context, &load(1000.0, 0.0)),
                Err(FailureKind::StopTrailingFootLifts { load_impulse, .. }) if load_impulse == 0.0
            ),
            "{n}"
        );
        checked += 1;
    }
    println!("{checked} pulling landings checked");
    assert!(checked > 50, "{checked}");
}

/// Gait initiation, the same unloading of the other foot from rest: the plant holds it while
/// it is loaded and lets it lift off at the tick its load reaches zero, the run going on in
/// single support instead of failing.
#[test]
fn from_double_support_the_other_foot_lifts_off_when_unloaded() {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let settings = SimulationSettings::for_model(&model, 0.02);
    let simulator = HybridSimulator::new(model, settings).unwrap();
    let mut q = Coordinates::zeros();
    q[index::PZ] = model.parameters().foot.ankle_height;
    q[index::SK] = 0.05;
    q[index::NSK] = 0.05;
    let at_rest = Kinematics::at_rest(&q);
    let gravity = model.bias_forces(&at_rest);
    let foot = model.swing_foot(&at_rest);
    let p = model.parameters();
    let weight = p.total_mass() * p.gravity;
    let share = 0.5 * weight;
    let load = |t: f64| share * (1.0 - t / 0.005).max(0.0);
    let run = simulator.run_from_double_support_controlled(
        BipedState {
            q,
            qd: Coordinates::zeros(),
        },
        |t, _, _, _, _| {
            let f = Vector3::new(0.0, load(t), 0.0);
            let generalised = gravity - foot.jacobian.transpose() * f;
            Torques::from_fn(|i, _| generalised[index::JOINT_START + i])
        },
    );
    // The feet set apart at zero width balance only while both bear weight: after the
    // lift-off the robot may tip, but not before, and not by a standing failure.
    if let Outcome::Failed(failure) = run.outcome {
        assert!(failure.t > 0.005, "{failure}");
        assert!(!matches!(
            failure.kind,
            FailureKind::StandingFootLeftFlat { .. }
        ));
    }
    let borne: Vec<_> = run.samples.iter().map(|s| s.held_foot_wrench).collect();
    assert!(borne[..5].iter().all(Option::is_some), "{borne:?}");
    assert!(borne[5..].iter().all(Option::is_none), "{borne:?}");
    let held = borne[0].unwrap();
    assert!((held.vertical - share).abs() < 1e-9 * weight);
}
