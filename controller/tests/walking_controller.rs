//! The walking controller's pieces against independent oracles: every acceleration the QP
//! is built from (q̈ in ū, the outputs' μ = Āū + L_f, the barriers' second derivatives) by
//! finite differences of the quantities themselves along the constrained motion; the
//! initial condition by its defining equations; and the tick's QP by its own rows at the
//! answer.

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, DomainViolation, Kinematics, Knee,
    StepContext, Torques, WalkingOutputs, index, output, relabel_torques,
};
use controller::walking::assemble::OutputDynamics;
use controller::walking::barriers::WalkingBarriers;
use controller::walking::dynamics::{INPUTS, InputDynamics, InputRow};
use controller::walking::initial::initial_condition;
use controller::walking::layout::variable;
use controller::walking::tracking::OutputErrors;
use controller::walking::{
    ControlMode, Fault, Gait, Part, TickObserver, TickStatus, WalkingController, WalkingParameters,
    WalkingQp, WalkingSolution, WrenchViolation,
};
use qp_lite::Status;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

/// A walking-like state near the thesis's posture, with the stance foot at rest.
fn random_state(rng: &mut ChaCha8Rng) -> BipedState {
    let base = controller::biped::thesis_initial_configuration(0.0508);
    let q = Coordinates::from_fn(|i, _| {
        if i < 3 {
            base[i]
        } else {
            base[i] + rng.random_range(-0.15..0.15)
        }
    });
    let qd = Coordinates::from_fn(|i, _| {
        if i < 3 {
            0.0
        } else {
            rng.random_range(-1.5..1.5)
        }
    });
    BipedState { q, qd }
}

/// A step start behind `state` (τ between 0 and about 0.35 s for the human gait).
fn start_behind(state: &BipedState, rng: &mut ChaCha8Rng) -> Coordinates {
    let mut start = state.q;
    start[index::SA] += rng.random_range(0.0..0.4);
    start
}

/// ū = (u, F) for random torques, with F the wrench the held stance foot needs; and q̈.
fn random_input(
    model: &BipedModel,
    k: &Kinematics,
    rng: &mut ChaCha8Rng,
) -> (InputRow, Coordinates) {
    let u = Torques::from_fn(|_, _| rng.random_range(-40.0..40.0));
    let c = model.constrained_dynamics(k, &u).unwrap();
    let mut input = InputRow::zeros();
    for (j, column) in variable::TORQUES.enumerate() {
        input[column] = u[j];
    }
    for (i, column) in variable::WRENCH.enumerate() {
        input[column] = c.wrench.constraint_order()[i];
    }
    (input, c.acceleration)
}

/// d/dt f(q(t), q̇(t)) at t = 0 along q̇, q̈ (fourth-order central difference; the path
/// q + q̇t + ½q̈t², q̇ + q̈t matches the motion to second order, enough for a first derivative).
fn rate_along<F: Fn(&Coordinates, &Coordinates) -> f64>(
    f: F,
    state: &BipedState,
    qdd: &Coordinates,
) -> f64 {
    let at = |t: f64| {
        let q = state.q + state.qd * t + qdd * (0.5 * t * t);
        let qd = state.qd + qdd * t;
        f(&q, &qd)
    };
    let h = 1e-4;
    (at(-2.0 * h) - 8.0 * at(-h) + 8.0 * at(h) - at(2.0 * h)) / (12.0 * h)
}

#[test]
fn accelerations_in_the_inputs_match_the_model() {
    let model = model();
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    for _ in 0..50 {
        let state = random_state(&mut rng);
        let k = Kinematics::new(&state.q, &state.qd);
        let dynamics = InputDynamics::new(&model, &k).unwrap();
        let (input, qdd) = random_input(&model, &k, &mut rng);
        let predicted = dynamics.gain * input + dynamics.drift;
        assert!(
            (predicted - qdd).amax() < 1e-9 * (1.0 + qdd.amax()),
            "{predicted} vs {qdd}"
        );
        // The stance foot rows are exactly the QP's equalities.
        for i in 0..3 {
            assert!(predicted[i].abs() < 1e-9);
        }
        assert_eq!(INPUTS, 9);
    }
}

#[test]
fn output_accelerations_match_finite_differences_of_the_output_rates() {
    let model = model();
    let outputs = WalkingOutputs::new(&model);
    let gait = Gait::HUMAN;
    let mut rng = ChaCha8Rng::seed_from_u64(32);
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let state = random_state(&mut rng);
        let start = start_behind(&state, &mut rng);
        let k = Kinematics::new(&state.q, &state.qd);
        let dynamics = InputDynamics::new(&model, &k).unwrap();
        let (input, qdd) = random_input(&model, &k, &mut rng);
        let errors = OutputErrors::new(&outputs, &gait, &state.q, &state.qd, &start);
        let mu = OutputDynamics::new(&errors, &dynamics);
        let predicted = mu.gain * input + mu.drift;
        // μ₀ = d/dt y₁, μ_i = d/dt ẏ₂ᵢ.
        let fd_hip = rate_along(
            |q, qd| OutputErrors::new(&outputs, &gait, q, qd, &start).y1,
            &state,
            &qdd,
        );
        let mut check = |analytic: f64, fd: f64| {
            let e = (analytic - fd).abs() / (1.0 + fd.abs());
            worst = worst.max(e);
            assert!(e < 1e-6, "{analytic} vs {fd}");
        };
        check(predicted[output::HIP_POSITION], fd_hip);
        for i in 0..5 {
            let fd = rate_along(
                |q, qd| OutputErrors::new(&outputs, &gait, q, qd, &start).y2_rate[i],
                &state,
                &qdd,
            );
            check(predicted[output::STANCE_KNEE + i], fd);
            // And ẏ₂ itself is the rate of y₂.
            let fd_rate = rate_along(
                |q, qd| OutputErrors::new(&outputs, &gait, q, qd, &start).y2[i],
                &state,
                &qdd,
            );
            check(errors.y2_rate[i], fd_rate);
        }
    }
    println!("worst relative error of μ = Āū + L_f vs finite differences: {worst:e}");
}

#[test]
fn barrier_signals_match_finite_differences() {
    let model = model();
    let outputs = WalkingOutputs::new(&model);
    let parameters = WalkingParameters::thesis();
    let gait = parameters.gait;
    let barriers = WalkingBarriers::new(&parameters.barriers, &parameters.boundaries).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(33);
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let state = random_state(&mut rng);
        let start = start_behind(&state, &mut rng);
        let k = Kinematics::new(&state.q, &state.qd);
        let (_, qdd) = random_input(&model, &k, &mut rng);
        let signals_at = |q: &Coordinates, qd: &Coordinates| {
            let k = Kinematics::new(q, qd);
            let errors = OutputErrors::new(&outputs, &gait, q, qd, &start);
            barriers.signals(&model, &outputs, &gait, &k, &errors)
        };
        let signals = signals_at(&state.q, &state.qd);
        for (b, signal) in signals.iter().enumerate() {
            let mut check = |analytic: f64, fd: f64| {
                let e = (analytic - fd).abs() / (1.0 + fd.abs());
                worst = worst.max(e);
                assert!(e < 1e-6, "barrier {b}: {analytic} vs {fd}");
            };
            let highest = signal.acceleration_gain.dot(&qdd) + signal.acceleration_bias;
            if b == 0 {
                // CBF1 has relative degree one: its derivative is the highest.
                let fd = rate_along(|q, qd| signals_at(q, qd)[0].margin, &state, &qdd);
                check(highest, fd);
            } else {
                let fd_rate = rate_along(|q, qd| signals_at(q, qd)[b].margin, &state, &qdd);
                check(signal.rate, fd_rate);
                let fd_second = rate_along(|q, qd| signals_at(q, qd)[b].rate, &state, &qdd);
                check(highest, fd_second);
            }
        }
    }
    println!("worst relative error of the barrier signals vs finite differences: {worst:e}");
}

#[test]
fn initial_condition_meets_its_equations() {
    let model = model();
    let gait = Gait::HUMAN;
    let ic = initial_condition(&model, &gait).unwrap();
    let outputs = WalkingOutputs::new(&model);
    let pre = Kinematics::at_rest(&ic.pre_impact);
    assert!(model.swing_height(&pre).value.abs() < 1e-10);
    let y0 = outputs.values(&ic.q);
    let desired = gait.desired(0.0);
    for (i, row) in output::RELATIVE_DEGREE_TWO.enumerate() {
        assert!((y0[row] - desired.value[i]).abs() < 1e-10, "output {row}");
    }
    // q̇₀: the hip at v_hip, every relative-degree-two output on its desired rate.
    let errors = OutputErrors::new(&outputs, &gait, &ic.q, &ic.qd, &ic.q);
    assert!(errors.y1.abs() < 1e-10);
    for r in errors.y2_rate {
        assert!(r.abs() < 1e-10, "{r}");
    }
    assert_eq!(ic.qd.fixed_rows::<3>(0).norm(), 0.0);
    let joints: Vec<f64> = ic.q.iter().skip(index::JOINT_START).copied().collect();
    println!("q0 = {joints:.4?}, iterations {}", ic.iterations);
}

#[test]
fn a_tick_returns_finite_torques_that_meet_its_own_constraints() {
    let model = model();
    let mut controller = WalkingController::new(model, WalkingParameters::thesis()).unwrap();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let state = BipedState { q: ic.q, qd: ic.qd };
    let report = controller.update(&state, &StepContext::first(&ic.q));
    assert!(report.torques.iter().all(|u| u.is_finite()));
    assert!(
        matches!(
            report.status,
            TickStatus::Solved | TickStatus::SolvedWithoutBarriers(_)
        ),
        "{:?}",
        report.status
    );
    // The QP's wrench is the one the plant produces with those torques.
    let k = Kinematics::new(&state.q, &state.qd);
    let plant = model.constrained_dynamics(&k, &report.torques).unwrap();
    let wrench = report.wrench.unwrap();
    let expected = plant.wrench.constraint_order();
    for i in 0..3 {
        assert!((wrench[i] - expected[i]).abs() < 1e-6 * (1.0 + expected[i].abs()));
    }
    println!("{report:?}");
}

/// Writes down what it is told.
#[derive(Default)]
struct Recorder {
    parts: Vec<Part>,
    solves: usize,
}

impl TickObserver for Recorder {
    fn enter(&mut self, part: Part) {
        self.parts.push(part);
    }

    fn qp_solved(&mut self, _: &WalkingQp, _: &WalkingSolution) {
        self.solves += 1;
    }
}

#[test]
fn an_observer_is_told_each_part_as_it_begins_and_a_held_tick_stops_in_its_part() {
    let model = model();
    let mut controller = WalkingController::new(model, WalkingParameters::thesis()).unwrap();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let good = BipedState { q: ic.q, qd: ic.qd };
    let step = StepContext::first(&ic.q);
    let mut seen = Recorder::default();
    let report = controller.update_observed(&good, &step, &mut seen);
    assert_eq!(report.status, TickStatus::Solved);
    assert_eq!(seen.parts, Part::WALKING);
    assert_eq!(seen.solves, 1);
    let mut bad = good;
    bad.q[index::SK] = f64::NAN;
    let mut seen = Recorder::default();
    let report = controller.update_observed(&bad, &step, &mut seen);
    assert_eq!(report.status, TickStatus::Held(Fault::NonFiniteState));
    assert_eq!(seen.parts, [Part::Model]);
    assert_eq!(seen.solves, 0);
}

#[test]
fn a_state_that_is_not_finite_holds_the_last_torques_and_the_next_good_tick_recovers() {
    let model = model();
    let mut controller = WalkingController::new(model, WalkingParameters::thesis()).unwrap();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let good = BipedState { q: ic.q, qd: ic.qd };
    let step = StepContext::first(&ic.q);
    let first = controller.update(&good, &step);
    assert_eq!(first.status, TickStatus::Solved);
    let mut bad = good;
    bad.qd[index::SK] = f64::NAN;
    let held = controller.update(&bad, &step);
    assert!(
        matches!(held.status, TickStatus::Held(_)),
        "{:?}",
        held.status
    );
    assert_eq!(held.torques, first.torques);
    assert!(held.torques.iter().all(|u| u.is_finite()));
    let again = controller.update(&good, &step);
    assert_eq!(again.status, TickStatus::Solved);
    assert_eq!(controller.counters().held, 1);
}

/// The firmware's way to build a controller (zeroed storage set up where it lies) gives the
/// controller `new` returns, tick for tick, and so does setting one up again with other
/// parameters; storage never set up, or whose set-up failed, holds zero torques.
#[test]
fn a_controller_set_up_in_place_is_the_controller_new_builds() {
    let model = model();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let states: Vec<(BipedState, StepContext)> = (0..30)
        .map(|_| {
            let state = random_state(&mut rng);
            let step = StepContext {
                step: 0,
                started_at: 0.0,
                start_configuration: start_behind(&state, &mut rng),
            };
            (state, step)
        })
        .collect();
    let mut in_place = WalkingController::UNSET;
    let unset = in_place.update(&states[0].0, &states[0].1);
    assert_eq!(unset.status, TickStatus::Held(Fault::NotSetUp));
    assert_eq!(unset.torques, Torques::zeros());
    let mut clf_qp = WalkingParameters::thesis();
    clf_qp.mode = ControlMode::ClfQp;
    clf_qp.clf.state_weight = [2.0, 0.5, 3.0];
    for parameters in [WalkingParameters::thesis(), clf_qp] {
        in_place.set_up(model.parameters(), &parameters).unwrap();
        let mut built = WalkingController::new(model, parameters).unwrap();
        for (state, step) in &states {
            let (a, b) = (in_place.update(state, step), built.update(state, step));
            // Debug prints every f64 in its shortest round-trip form: equal text, equal bits.
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
        }
        assert_eq!(in_place.counters(), built.counters());
    }
    let mut bad = WalkingParameters::thesis();
    bad.clf.res_clf.epsilon = 2.0;
    assert!(in_place.set_up(model.parameters(), &bad).is_err());
    let held = in_place.update(&states[0].0, &states[0].1);
    assert_eq!(held.status, TickStatus::Held(Fault::NotSetUp));
}

#[test]
fn impossible_parameters_are_rejected_by_name() {
    let model = model();
    let mut p = WalkingParameters::thesis();
    p.barriers.gamma[2] = 0.0;
    assert!(
        WalkingController::new(model, p)
            .unwrap_err()
            .to_string()
            .contains("barriers.gamma")
    );
    let mut p = WalkingParameters::thesis();
    p.barriers.v_max = 0.5;
    assert!(
        WalkingController::new(model, p)
            .unwrap_err()
            .to_string()
            .contains("barriers.v_max")
    );
    let mut p = WalkingParameters::thesis();
    p.clf.relaxation_weight[1] = -1.0;
    assert!(
        WalkingController::new(model, p)
            .unwrap_err()
            .to_string()
            .contains("clf.relaxation_weight")
    );
    let mut negative_mass = BipedParameters::default();
    negative_mass.torso.mass = -1.0;
    assert!(
        BipedModel::new(negative_mass)
            .unwrap_err()
            .to_string()
            .contains("torso.mass")
    );
    let mut zero_length = BipedParameters::default();
    zero_length.thigh.length = 0.0;
    assert!(
        BipedModel::new(zero_length)
            .unwrap_err()
            .to_string()
            .contains("thigh.length")
    );
    let mut p = WalkingParameters::thesis();
    p.contact.min_normal_force = 0.0;
    assert!(
        WalkingController::new(model, p)
            .unwrap_err()
            .to_string()
            .contains("contact.min_normal_force")
    );
    let mut p = WalkingParameters::thesis();
    p.boundaries.upper = [0.2, 0.0, 0.1];
    assert!(
        WalkingController::new(model, p)
            .unwrap_err()
            .to_string()
            .contains("boundary.upper")
    );
    for delay in [-1e-3, 0.2, f64::NAN, f64::INFINITY] {
        let mut p = WalkingParameters::thesis();
        p.actuation_delay = delay;
        let message = WalkingController::new(model, p).unwrap_err().to_string();
        assert!(
            message.contains("actuation_delay") && message.contains("[0, 0.1] s"),
            "{delay}: {message}"
        );
    }
}

/// The thesis's controller at its initial condition, after one solved tick.
fn solved_once(
    parameters: WalkingParameters,
) -> (WalkingController, BipedState, StepContext, Torques) {
    let model = model();
    let mut controller = WalkingController::new(model, parameters).unwrap();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let good = BipedState { q: ic.q, qd: ic.qd };
    let step = StepContext::first(&ic.q);
    let first = controller.update(&good, &step);
    assert_eq!(first.status, TickStatus::Solved);
    (controller, good, step, first.torques)
}

#[test]
fn a_state_outside_the_domain_holds_the_last_torques_and_the_next_good_tick_recovers() {
    let (mut controller, good, step, first) = solved_once(WalkingParameters::thesis());
    // The swing knee straightened: the heel goes 4.8 cm below the stance sole, more than
    // the 2 cm of unseen ground the controller allows.
    let mut straightened = good;
    straightened.q[index::NSK] = 0.0;
    let held = controller.update(&straightened, &step);
    match held.status {
        TickStatus::Held(Fault::OutsideDomain(DomainViolation::SwingSoleBelowGround {
            heel_height,
            ..
        })) => assert!(heel_height < -0.04, "{heel_height}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(held.torques, first);
    // Lowering the whole robot moves the stance sole with it: still inside the domain.
    let mut sunk = good;
    sunk.q[index::PZ] -= 0.01;
    let sunk = controller.update(&sunk, &step);
    assert!(
        !matches!(sunk.status, TickStatus::Held(_)),
        "{:?}",
        sunk.status
    );
    let last = sunk.torques;
    let mut folded = good;
    folded.q[index::NSK] = 2.6;
    let held = controller.update(&folded, &step);
    assert!(
        matches!(
            held.status,
            TickStatus::Held(Fault::OutsideDomain(DomainViolation::KneeOutOfRange {
                knee: Knee::Swing,
                ..
            }))
        ),
        "{:?}",
        held.status
    );
    assert_eq!(held.torques, last);
    assert_eq!(controller.update(&good, &step).status, TickStatus::Solved);
    assert_eq!(controller.counters().held, 2);
}

/// Held torques stay on their motors: after an impact swaps the legs (an odd change of the
/// step count) they are the last torques relabelled; after two more, relabelled still;
/// after an odd number more, back in the first labelling.
#[test]
fn held_torques_follow_their_motors_across_an_impact() {
    let (mut controller, good, step, first) = solved_once(WalkingParameters::thesis());
    assert_ne!(relabel_torques(&first), first, "the case this test is for");
    let mut bad = good;
    bad.q[index::SH] = f64::INFINITY;
    let mut next = step;
    for (count, expected) in [
        (0, first),
        (1, relabel_torques(&first)),
        (3, relabel_torques(&first)),
        (4, first),
    ] {
        next.step = count;
        let held = controller.update(&bad, &next);
        assert!(
            matches!(held.status, TickStatus::Held(_)),
            "{:?}",
            held.status
        );
        assert_eq!(held.torques, expected, "step {count}");
    }
}

#[test]
fn a_step_latch_from_another_step_holds_the_last_torques_and_the_next_good_tick_recovers() {
    let (mut controller, good, step, first) = solved_once(WalkingParameters::thesis());
    // q⁺ two metres of hip travel away: τ is far outside any step.
    let mut stale = step;
    stale.start_configuration[index::SA] += 2.0;
    let held = controller.update(&good, &stale);
    assert!(
        matches!(held.status, TickStatus::Held(Fault::PhaseOutOfRange { .. })),
        "{:?}",
        held.status
    );
    assert_eq!(held.torques, first);
    assert_eq!(controller.update(&good, &step).status, TickStatus::Solved);
}

#[test]
fn a_wrench_the_ground_cannot_give_holds_the_last_torques_and_the_next_good_tick_recovers() {
    let (mut controller, good, step, first) = solved_once(WalkingParameters::thesis());
    // Four times the initial speeds: tracking them would need the ground to pull the stance
    // foot down, so the QP's best is F^fz = 0, the foot lifting off.
    let fast = BipedState {
        q: good.q,
        qd: good.qd * 4.0,
    };
    let held = controller.update(&fast, &step);
    match held.status {
        TickStatus::Held(Fault::Wrench(WrenchViolation::NormalForce { vertical })) => {
            assert!(vertical < 1.0, "{vertical}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(held.torques, first);
    // The report keeps what the QP asked for.
    assert!(held.wrench.is_some() && held.relaxations.is_some());
    assert_eq!(controller.update(&good, &step).status, TickStatus::Solved);
}

#[test]
fn an_infeasible_qp_falls_back_to_the_qp_without_barriers_and_the_next_good_tick_recovers() {
    let mut parameters = WalkingParameters::thesis();
    // Just above the 59.6 N·m that holding q0 needs at the stance ankle.
    parameters.torque_limit = Some(60.0);
    let (mut controller, good, step, _) = solved_once(parameters);
    let mut swinging = good;
    swinging.qd[index::SA] += 4.0;
    let fallback = controller.update(&swinging, &step);
    assert!(
        matches!(
            fallback.status,
            TickStatus::SolvedWithoutBarriers(Status::Infeasible(_))
        ),
        "{:?}",
        fallback.status
    );
    assert!(fallback.torques.iter().all(|u| u.is_finite()));
    assert!(fallback.barriers.iter().all(|b| !b.enforced));
    assert_eq!(controller.update(&good, &step).status, TickStatus::Solved);
    assert_eq!(controller.counters().without_barriers, 1);
}

#[test]
fn the_iteration_cap_falls_back_or_holds_and_a_capped_solve_continues_next_tick() {
    let model = model();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let good = BipedState { q: ic.q, qd: ic.qd };
    let step = StepContext::first(&ic.q);
    // A cold solve of this QP takes 7 active-set changes, the QP without barriers 4.
    let capped = |cap| {
        let mut parameters = WalkingParameters::thesis();
        parameters.qp.max_iterations = cap;
        WalkingController::new(model, parameters).unwrap()
    };
    let mut tight = capped(3);
    let held = tight.update(&good, &step);
    assert_eq!(
        held.status,
        TickStatus::Held(Fault::Qp(Status::MaxIterations))
    );
    assert_eq!(held.torques, Torques::zeros(), "nothing to hold yet: zero");
    let mut short = capped(6);
    let first = short.update(&good, &step);
    assert_eq!(
        first.status,
        TickStatus::SolvedWithoutBarriers(Status::MaxIterations)
    );
    assert!(first.torques.iter().all(|u| u.is_finite()));
    // The next tick starts from where the capped solve stopped and finishes under the cap.
    let second = short.update(&good, &step);
    assert_eq!(second.status, TickStatus::Solved);
    assert!(second.qp_iterations <= 6);
}

#[test]
fn a_torque_limit_that_cannot_hold_the_first_posture_is_rejected_at_set_up() {
    let mut parameters = WalkingParameters::thesis();
    parameters.torque_limit = Some(40.0);
    let message = WalkingController::new(model(), parameters)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("torque_limit") && message.contains("59.6"),
        "{message}"
    );
}

/// The tick's predicted joint accelerations are the stance-foot-held dynamics' for the
/// torques it returns (the QP's wrench is the one that holds the foot), and there are none
/// when the torques are held.
#[test]
fn predicted_accelerations_are_the_models_for_the_returned_torques() {
    let model = model();
    let mut controller = WalkingController::new(model, WalkingParameters::thesis()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    let mut compared = 0;
    for _ in 0..40 {
        let state = random_state(&mut rng);
        let step = StepContext {
            step: 0,
            started_at: 0.0,
            start_configuration: start_behind(&state, &mut rng),
        };
        let report = controller.update(&state, &step);
        match (report.status, report.predicted_accelerations) {
            (TickStatus::Held(_), predicted) => assert_eq!(predicted, None),
            (_, Some(predicted)) => {
                let k = Kinematics::new(&state.q, &state.qd);
                let plant = model.constrained_dynamics(&k, &report.torques).unwrap();
                let expected = plant.acceleration.fixed_rows::<6>(index::JOINT_START);
                let scale = 1.0 + expected.amax();
                assert!(
                    (predicted - expected).amax() < 1e-8 * scale,
                    "{predicted} vs {expected}"
                );
                compared += 1;
            }
            (status, None) => panic!("{status:?} without predicted accelerations"),
        }
    }
    assert!(compared > 10, "only {compared} ticks solved");
    let mut bad = random_state(&mut rng);
    bad.qd[index::SK] = f64::NAN;
    let held = controller.update(&bad, &StepContext::first(&bad.q));
    assert!(matches!(held.status, TickStatus::Held(_)));
    assert_eq!(held.predicted_accelerations, None);
}

/// A gait switch's transition: on the switch step's first tick the desired outputs are the
/// outputs the step began with (no error for the CLFs to see), without one they are the new
/// gait's own; a transition that is negative or not finite is refused by name.
#[cfg(feature = "gait-switch")]
#[test]
fn a_switch_with_a_transition_starts_its_step_on_the_outputs() {
    let model = model();
    let parameters = WalkingParameters::thesis();
    let ic = initial_condition(&model, &Gait::HUMAN).unwrap();
    let state = BipedState { q: ic.q, qd: ic.qd };
    let new_gait = Gait::REFIT;
    let (b, c) = (parameters.boundaries, parameters.barriers);
    let first_tick_error = |transition: f64| {
        let mut controller = WalkingController::new(model, parameters).unwrap();
        controller.update(&state, &StepContext::first(&ic.q));
        controller
            .switch_gait_at(1, &new_gait, &b, &c, transition)
            .unwrap();
        let mut step = StepContext::first(&ic.q);
        step.step = 1;
        let report = controller.update(&state, &step);
        assert!(
            matches!(
                report.status,
                TickStatus::Solved | TickStatus::SolvedWithoutBarriers(_)
            ),
            "{:?}",
            report.status
        );
        let plain = new_gait.desired(report.tau).value;
        let errors: Vec<(f64, f64)> = (0..5)
            .map(|i| {
                let y = report.outputs[output::STANCE_KNEE + i];
                (y - report.desired[i], y - plain[i])
            })
            .collect();
        errors
    };
    let jumped = first_tick_error(0.0);
    assert!(jumped.iter().all(|(e, plain)| e == plain));
    assert!(
        jumped.iter().any(|(e, _)| e.abs() > 0.05),
        "the case this test is for: the gaits differ at τ = 0"
    );
    let blended = first_tick_error(0.5);
    for ((e, plain), (_, jumped_plain)) in blended.iter().zip(&jumped) {
        assert!(e.abs() < 1e-12, "{e}");
        assert_eq!(plain, jumped_plain);
    }
    let mut controller = WalkingController::new(model, parameters).unwrap();
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let error = controller
            .switch_gait_at(1, &new_gait, &b, &c, bad)
            .unwrap_err();
        assert!(error.to_string().contains("switch.transition"), "{error}");
        assert_eq!(controller.pending_switch(), None);
    }
}
