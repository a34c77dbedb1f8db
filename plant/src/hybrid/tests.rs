//! The hybrid simulator's own tests: the landing's choice between lifting the trailing foot
//! and holding it, and double support's lift-off.

use controller::biped::{BipedParameters, relabel_joints, thesis_initial_configuration};
use controller::nalgebra::{SMatrix, Vector2, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::double_support::both_feet_impact;

fn simulator() -> HybridSimulator {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let settings = SimulationSettings::for_model(&model, 1.0);
    HybridSimulator::new(model, settings).unwrap()
}

/// The thesis's configuration with the other foot's knee and ankle moved (Newton) until
/// that foot lies flat on the ground.
fn both_feet_down(simulator: &HybridSimulator) -> Coordinates {
    let model = simulator.model();
    let mut q = thesis_initial_configuration(model.parameters().foot.ankle_height);
    let ankle_height = model.parameters().foot.ankle_height;
    for _ in 0..20 {
        let foot = model.swing_foot(&Kinematics::at_rest(&q));
        let error = Vector2::new(foot.pose.y - ankle_height, foot.pose.z);
        let columns = [index::JOINT_START + 4, index::JOINT_START + 5];
        let jacobian = SMatrix::<f64, 2, 2>::from_fn(|r, c| foot.jacobian[(r + 1, columns[c])]);
        let step = jacobian.try_inverse().unwrap() * error;
        q[columns[0]] -= step.x;
        q[columns[1]] -= step.y;
    }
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
        let both = both_feet_impact(&model, &k).unwrap();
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
    assert!(lifted >= 20, "{lifted}");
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
        support: Support::Double(TrailingHold::Flat),
        guard_armed: false,
        context: StepContext::first(&state.q),
        impacts: Vec::new(),
        end_time: 0.0,
        evaluated: Cell::new(None),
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
        lift_off: None,
    });
    let clock = simulator.settings().clock;
    let mut borne = Vec::new();
    let result = run_fixed_rate(&mut walker, &clock, 8, &mut state, |walker, tick, _, x| {
        let u = hold(load(tick));
        let contact = simulator
            .contact(x, &u, None, walker.support)
            .map_err(|e| Halt::failed(0.0, e))?;
        borne.push(contact.trailing.map(|w| w.vertical));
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
