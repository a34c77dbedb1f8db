//! Every check by which the hybrid simulator decides that a run did not walk, each made to
//! fail by a run (or, for the impact's checks, a touchdown) built to break it, and named
//! with its numbers. The walking run's summary reports these names. The contact limits hold
//! inside ticks too (the thesis gait slips between two ticks), and the impact impulse acts
//! on the landing sole (the refit gait's does).

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, Kinematics, StepContext,
    TorqueController, Torques, index,
};
use controller::nalgebra::{SMatrix, Vector3};
use controller::walking::Gait;
use controller::walking::initial::initial_condition;
use experiments::config::{Config, Provenance};
use experiments::runs::walk::{self, Interface, WalkSettings};
use plant::double_support::both_feet_impact;
use plant::{FailureKind, FootHold, HybridSimulator, Knee, Outcome, SimulationSettings};
use testkit::controllers::{JointPd, Limp};
use testkit::postures::{joint_angles, one_legged_stance};

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

fn standing() -> BipedState {
    BipedState {
        q: one_legged_stance(&model(), 0.05),
        qd: Coordinates::zeros(),
    }
}

/// Runs `controller` from `start` with `settings` and returns the failure it must end in.
fn failure_of(
    controller: &mut impl TorqueController,
    start: BipedState,
    settings: SimulationSettings,
) -> FailureKind {
    let sim = HybridSimulator::new(model(), settings).unwrap();
    match sim.run(controller, start).outcome {
        Outcome::Failed(f) => {
            println!("{f}");
            f.kind
        }
        Outcome::Completed => panic!("the run was built to fail"),
    }
}

fn settings(duration: f64) -> SimulationSettings {
    SimulationSettings::for_model(&model(), duration)
}

/// A joint PD that drives one joint `delta` rad away from the standing posture, hard.
fn yank(joint: usize, delta: f64) -> JointPd {
    let mut target = joint_angles(&standing().q);
    target[joint] += delta;
    JointPd::new(model(), target, 3000.0, 5.5)
}

#[test]
fn folding_the_stance_knee_fast_drops_the_body_faster_than_gravity() {
    // The centre of mass accelerates down faster than g: the ground would have to pull.
    let kind = failure_of(&mut yank(1, 0.5), standing(), settings(1.0));
    assert!(
        matches!(kind, FailureKind::PullingContact { vertical } if vertical <= 0.0),
        "{kind}"
    );
}

#[test]
fn swinging_the_torso_hard_needs_more_friction_than_the_ground_has() {
    let kind = failure_of(&mut yank(2, 0.5), standing(), settings(1.0));
    match kind {
        FailureKind::Slipping {
            horizontal,
            vertical,
            friction,
        } => assert!(horizontal.abs() > friction * vertical),
        other => panic!("{other}"),
    }
}

#[test]
fn driving_the_stance_knee_backwards_leaves_its_range() {
    let mut target = joint_angles(&standing().q);
    target[1] = -0.4;
    let mut pd = JointPd::new(model(), target, 60.0, 10.0);
    // Friction and tipping are not what this run is about.
    let mut s = settings(2.0);
    s.friction = 100.0;
    let mut start = standing();
    start.q[index::SK] = -0.005;
    let kind = failure_of(&mut pd, start, s);
    assert!(
        matches!(kind, FailureKind::KneeOutOfRange { knee: Knee::Stance, angle, .. } if angle < -0.01),
        "{kind}"
    );
}

#[test]
fn a_limp_robot_sinks_below_the_hip_and_torso_limits() {
    let start = standing();
    let skeleton = model().skeleton(&Kinematics::at_rest(&start.q));
    let mut s = settings(2.0);
    s.min_hip_height = skeleton.hip.y - 1e-3;
    let kind = failure_of(&mut Limp, start, s);
    assert!(
        matches!(kind, FailureKind::HipTooLow { height } if height < skeleton.hip.y),
        "{kind}"
    );
    let mut s = settings(2.0);
    s.min_torso_height = skeleton.torso_com.y - 1e-3;
    let kind = failure_of(&mut Limp, start, s);
    assert!(matches!(kind, FailureKind::TorsoTooLow { .. }), "{kind}");
}

struct NotANumber;

impl TorqueController for NotANumber {
    fn torques(&mut self, _t: f64, _state: &BipedState, _step: &StepContext) -> Torques {
        Torques::from_element(f64::NAN)
    }
}

#[test]
fn non_finite_torques_and_states_are_named() {
    let kind = failure_of(&mut NotANumber, standing(), settings(1.0));
    assert_eq!(kind, FailureKind::NonFiniteTorque);
    let mut start = standing();
    start.qd[index::NSK] = f64::INFINITY;
    let kind = failure_of(&mut Limp, start, settings(1.0));
    assert!(matches!(kind, FailureKind::Dynamics(_)), "{kind}");
}

/// The human gait's pre-impact configuration (both feet flat on the ground) with joint
/// rates that give the swing foot the velocity (v_x, v_z, ω).
fn touchdown(v_x: f64, v_z: f64, omega: f64) -> BipedState {
    let model = model();
    let q = initial_condition(&model, &Gait::HUMAN).unwrap().pre_impact;
    let j: SMatrix<f64, 3, 6> = model
        .swing_foot(&Kinematics::at_rest(&q))
        .jacobian
        .fixed_view::<3, 6>(0, index::JOINT_START)
        .into_owned();
    let rates =
        j.transpose() * (j * j.transpose()).try_inverse().unwrap() * Vector3::new(v_x, v_z, omega);
    let mut qd = Coordinates::zeros();
    for (i, r) in rates.iter().enumerate() {
        qd[index::JOINT_START + i] = *r;
    }
    BipedState { q, qd }
}

fn land(state: &BipedState) -> Result<(), FailureKind> {
    let sim = HybridSimulator::new(model(), settings(1.0)).unwrap();
    sim.impact(state, 0.0, &StepContext::first(&state.q))
        .map(|_| ())
}

#[test]
fn a_plain_touchdown_lands() {
    // Coming down at 0.5 m/s, moving forward at 0.1 m/s.
    assert_eq!(land(&touchdown(0.1, -0.5, 0.0)), Ok(()));
}

#[test]
fn a_foot_sliding_back_fast_as_it_lands_needs_more_friction_than_the_ground_has() {
    // Sliding back at 2 m/s: the impulse is outside the cone, and its horizontal part, at
    // the ankle 5 cm above the sole, also puts its centre of pressure behind the heel; the
    // sole is checked first.
    assert!(matches!(
        land(&touchdown(-2.0, -0.3, 0.0)),
        Err(FailureKind::ImpactOffSole { center_of_pressure, .. }) if center_of_pressure < -0.0508
    ));
    // The same slide with the moment that keeps the centre of pressure mid-sole (0.05 m
    // ahead of the ankle): Λx = 6 N·s > μ Λz = 4 N·s.
    let ankle = model().parameters().foot.ankle_height;
    let slide = landing_with_impulse(Vector3::new(6.0, 5.0, 5.0 * 0.05 + ankle * 6.0));
    match land(&slide) {
        Err(FailureKind::ImpactSlips {
            horizontal_impulse,
            vertical_impulse,
            friction,
        }) => {
            assert!((horizontal_impulse - 6.0).abs() < 1e-9);
            assert!((vertical_impulse - 5.0).abs() < 1e-9);
            assert!(horizontal_impulse.abs() > friction * vertical_impulse);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_grazing_touchdown_with_a_fast_backward_foot_would_need_the_ground_to_pull() {
    // Stopping the horizontal motion through the leg's inertia pulls the foot down harder
    // than its slow descent pushes it: the normal impulse comes out negative.
    assert!(matches!(
        land(&touchdown(-2.0, -0.1, 0.0)),
        Err(FailureKind::ImpactPulls { vertical_impulse }) if vertical_impulse <= 0.0
    ));
}

#[test]
fn a_landing_that_drives_the_trailing_toe_into_the_ground_holds_it_there() {
    // Found by a seeded search over postures and rates near the pre-impact state: the
    // impulse turns the old stance foot heel-up, toe-down. The ground stops the toe (the
    // foot on its toe, double support) — and here the toe's impulse is outside the cone.
    let q = Coordinates::from([
        0.0,
        0.0508,
        0.0,
        -0.548671673297124,
        0.43891007874204924,
        -0.09906195417707281,
        -0.36216094127304066,
        0.014145604295808217,
        0.1268995978989707,
    ]);
    let qd = Coordinates::from([
        0.0,
        0.0,
        0.0,
        -4.7420748855548,
        -3.3964646957457383,
        -0.1459017511335654,
        1.6531012742977804,
        -1.9545411478437522,
        -1.1539543633773706,
    ]);
    let state = BipedState { q, qd };
    let model = model();
    let k = Kinematics::new(&state.q, &state.qd);
    let single = model.impact(&k).unwrap();
    let after = Kinematics::new(&single.q, &single.qd);
    let [heel, toe] = model
        .swing_heel_toe(&after)
        .map(|point| point.velocity(&single.qd).y);
    assert!(toe < -1e-3 && heel > 1e-3, "heel {heel}, toe {toe}");
    let held = both_feet_impact(&model, &k, FootHold::Toe).unwrap();
    let (horizontal, vertical) = (held.trailing.x, held.trailing.y);
    assert!(vertical > 0.0);
    match land(&state) {
        Err(FailureKind::TrailingFootSlipping {
            horizontal: reported_horizontal,
            vertical: reported_vertical,
            friction,
        }) => {
            assert_eq!(
                (reported_horizontal, reported_vertical),
                (horizontal, vertical)
            );
            assert!(horizontal.abs() > friction * vertical);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_swing_foot_behind_the_stance_foot_at_the_guard_is_scuffing() {
    // Relabelling the landing makes the old stance foot the swing foot: it is behind.
    let landed = touchdown(0.1, -0.5, 0.0);
    let behind = BipedState {
        q: controller::biped::relabel_joints(&landed.q),
        qd: Coordinates::zeros(),
    };
    assert!(
        matches!(land(&behind), Err(FailureKind::Scuffing { swing_foot_ahead, .. }) if swing_foot_ahead <= 0.0)
    );
}

/// The landing whose impulse on the swing foot is (Λx, Λz, Λφ) = `impulse`: the impulse is
/// linear in the foot's velocity (Λ = −(J D⁻¹ Jᵀ)⁻¹ J q̇ with `touchdown`'s J q̇ = v), so
/// three unit velocities give the map and its inverse the velocity.
fn landing_with_impulse(impulse: Vector3<f64>) -> BipedState {
    let model = model();
    let of = |v: [f64; 3]| {
        let state = touchdown(v[0], v[1], v[2]);
        model
            .impact(&Kinematics::new(&state.q, &state.qd))
            .unwrap()
            .impulse
    };
    let map = SMatrix::<f64, 3, 3>::from_columns(&[
        of([1.0, 0.0, 0.0]),
        of([0.0, 1.0, 0.0]),
        of([0.0, 0.0, 1.0]),
    ]);
    let v = map.try_inverse().unwrap() * impulse;
    touchdown(v.x, v.y, v.z)
}

#[test]
fn a_landing_whose_impulse_acts_off_the_sole_tips_the_landing_foot() {
    // A normal impulse of 5 N·s with no tangential part (inside any friction cone), its
    // moment about the ankle putting the centre of pressure ahead of the toe (0.1524 m) or
    // behind the heel (0.0508 m): the foot slapping down, rotating fast about its ankle.
    let foot = model().parameters().foot;
    for center in [0.25, -0.12] {
        let state = landing_with_impulse(Vector3::new(0.0, 5.0, 5.0 * center));
        let impulse = model()
            .impact(&Kinematics::new(&state.q, &state.qd))
            .unwrap()
            .impulse;
        assert!(impulse.x.abs() < 1e-9 && (impulse.y - 5.0).abs() < 1e-9);
        // The impulse the plant applies: the single-foot impact's, or, if that would drive
        // the trailing foot into the ground, the one that holds that foot down too.
        let k = Kinematics::new(&state.q, &state.qd);
        let single = model().impact(&k).unwrap();
        let after = Kinematics::new(&single.q, &single.qd);
        let trailing_down = model()
            .swing_heel_toe(&after)
            .iter()
            .any(|point| point.velocity(&single.qd).y < -1e-3);
        let applied = if trailing_down {
            both_feet_impact(&model(), &k, FootHold::Flat)
                .unwrap()
                .landing
        } else {
            impulse
        };
        let expected = (applied.z - foot.ankle_height * applied.x) / applied.y;
        let kind = land(&state).unwrap_err();
        println!("{kind} (trailing foot held: {trailing_down})");
        match kind {
            FailureKind::ImpactOffSole {
                center_of_pressure,
                sole,
            } => {
                assert_eq!(center_of_pressure, expected);
                if center > 0.0 {
                    assert!(center_of_pressure > foot.toe);
                } else {
                    assert!(center_of_pressure < -foot.heel);
                }
                if !trailing_down {
                    assert!((center_of_pressure - center).abs() < 1e-9);
                }
                assert_eq!(sole, [-foot.heel, foot.toe]);
                assert!(
                    kind.to_string()
                        .contains(&format!("{center_of_pressure:+.4} m")),
                    "{kind}"
                );
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(kind.name(), "impact_off_sole");
    }
}

/// The refit gait's (the main job's) first step, walked without the cross-check.
fn refit_first_step() -> walk::WalkRun {
    let mut settings = WalkSettings::main_job();
    // The plant under test, with the controller on its exact state (the oracle interface).
    settings.interface = Interface::Privileged;
    settings.cross_check = false;
    settings.steps = 1;
    walk::run(&settings).unwrap()
}

#[test]
fn the_refit_gait_lands_with_its_impulse_on_the_sole() {
    let run = refit_first_step();
    assert_eq!(run.trajectory.outcome, Outcome::Completed);
    let [impact] = run.trajectory.impacts.as_slice() else {
        panic!("{} impacts", run.trajectory.impacts.len());
    };
    let foot = run.model.parameters().foot;
    let [x, z, moment] = impact.impulse;
    let center = (moment - foot.ankle_height * x) / z;
    println!(
        "refit impulse {:?}: centre of pressure {center:+.4} m",
        impact.impulse
    );
    // Measured by an independent audit: +0.0375 m, between the heel and the toe.
    assert!(
        z > 0.0 && -foot.heel < center && center < foot.toe,
        "{center}"
    );
    assert!((center - 0.0375).abs() < 5e-4, "{center}");
}

#[test]
fn the_thesis_gait_slips_inside_a_tick_where_its_start_was_inside_the_cone() {
    // The controller holds the wrench on the cone (μ_k = μ = 0.8) at each tick's start; under
    // the held torque the ratio |F^fx|/F^fz drifts past μ by the tick's end from 0.934 s on.
    // The plant finds it at the end of a sub-step, not at a tick.
    let mut settings =
        WalkSettings::from_config(&Config::thesis(), Provenance::compiled_in()).unwrap();
    settings.interface = Interface::Privileged;
    settings.cross_check = false;
    let run = walk::run(&settings).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("the thesis gait walked");
    };
    println!("thesis gait: {failure}");
    match failure.kind {
        FailureKind::Slipping {
            horizontal,
            vertical,
            friction,
        } => {
            assert_eq!(friction, 0.8);
            assert!(vertical > 0.0 && horizontal.abs() / vertical > friction);
        }
        other => panic!("{other}"),
    }
    assert_eq!(failure.step, 0);
    assert!(failure.t > 0.934 && failure.t < 0.935, "{}", failure.t);
    let ticks = failure.t * settings.clock.rate;
    assert!(
        (ticks - ticks.round()).abs() > 1e-6,
        "at a tick: {}",
        failure.t
    );
    // The last tick's start passed the same check with the torques it then held.
    let last = run.trajectory.samples.last().unwrap();
    assert!(last.t < failure.t && failure.t - last.t < settings.clock.period());
    assert!(last.wrench.horizontal.abs() <= 0.8 * last.wrench.vertical * (1.0 + 1e-9));
}
