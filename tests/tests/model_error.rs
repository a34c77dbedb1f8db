//! The model error fed forward (`WalkingController::set_model_error_feedforward`, feature
//! `model-error`; `docs/robustness.md`, "Model error and the 1 cm steps"), on the
//! sweep's first unbounded ±10 % mass run: its plant's swing ankle accelerates, by finite
//! differences of the plant's own rates, away from what the controller's nominal model
//! predicts, by a bias the fed-forward estimate carries; without it the swing foot lands
//! pitched on its heel and the landing slides, with it the foot lands flat and the walk
//! walks on.

use controller::biped::{BipedModel, Kinematics};
use experiments::runs::sweep::{self, Job};
use experiments::runs::walk::{self, Interface, WalkRun, WalkSettings};
use plant::{FailureKind, Outcome};

/// The run (`walk --sweep-run KEY`).
const KEY: &str = "mass_inertia_pm10pct|clf-cbf-qp|none|0";
/// The swing ankle's index among the six joints (sa, sk, sh, nsh, nsk, nsa).
const SWING_ANKLE: usize = 5;

/// The run's settings, 3 steps: when `on`, with the estimator's error state σ_j = 10 rad/s³
/// and its d̂ fed forward on the swing leg through a filter of β = 0.02 (the searched
/// setting `10,1,0,0.02` of scripts/model-error-search); otherwise the committed controller.
fn settings(on: bool) -> WalkSettings {
    let mut base = WalkSettings::main_job();
    base.cross_check = false;
    let mut settings = sweep::replay(&base, &Job::from_key(KEY).unwrap(), 1);
    settings.steps = 3;
    if on {
        if let Interface::Robot(robot) = &mut settings.interface {
            robot.parameters.estimator.model_error_drift = 10.0;
        }
        settings.model_error_feedforward = [0.0, 1.0];
        settings.model_error_smoothing = 0.02;
    }
    settings
}

/// The swing foot's pitch (rad, toe up positive) on the plant's model in the last plant
/// sample of the first step.
fn first_landing_pitch(settings: &WalkSettings, run: &WalkRun) -> f64 {
    let plant = BipedModel::new(settings.perturbation.plant_model.unwrap()).unwrap();
    let last = run
        .trajectory
        .samples
        .iter()
        .rfind(|s| s.step == 0)
        .unwrap();
    plant
        .swing_foot(&Kinematics::new(&last.state.q, &last.state.qd))
        .pose
        .z
}

#[test]
fn without_the_feedforward_the_swing_foot_lands_pitched_and_slides() {
    let settings = settings(false);
    let run = walk::run(&settings).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("walked: {:?}", run.trajectory.outcome);
    };
    assert_eq!(failure.step, 0, "{failure:?}");
    assert!(
        matches!(
            failure.kind,
            FailureKind::ImpactSlips { .. } | FailureKind::LandingCornerSlipping { .. }
        ),
        "{failure:?}"
    );
    let pitch = first_landing_pitch(&settings, &run);
    println!("without: pitch {pitch} rad at the first landing, {failure:?}");
    assert!(pitch > 0.015, "pitch {pitch} rad at the landing");
}

#[test]
fn with_it_the_foot_lands_flat_and_the_walk_walks_on() {
    let settings = settings(true);
    let run = walk::run(&settings).unwrap();
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        run.trajectory.outcome
    );
    let pitch = first_landing_pitch(&settings, &run);
    println!("with: pitch {pitch} rad at the first landing");
    assert!(pitch.abs() < 0.005, "pitch {pitch} rad at the landing");
    for impact in &run.trajectory.impacts {
        assert!(impact.strike.is_none(), "a corner strike: {impact:?}");
        let ratio = impact.impulse[0].abs() / impact.impulse[1];
        assert!(ratio < 0.8, "|Λx|/Λz {ratio} at impact {}", impact.step);
    }
}

/// The plant's swing-ankle acceleration by finite differences of its rates at successive
/// ticks, against the controller's nominal prediction for the torques it returned: over the
/// second half of the first step the model is wrong by a bias, and the fed-forward estimate
/// (what the QP added to the model's acceleration) is that bias to within a third of it.
#[test]
fn the_fed_forward_error_is_the_plants_acceleration_beyond_the_model() {
    let settings = settings(true);
    let run = walk::run(&settings).unwrap();
    let period = 1.0 / settings.clock.rate;
    let samples = &run.trajectory.samples;
    let (mut bias, mut fed, mut n) = (0.0, 0.0, 0.0);
    for tick in run
        .ticks
        .iter()
        .filter(|t| t.step == 0 && t.t > 0.4 && t.t < 0.75)
    {
        let Some(report) = &tick.report else { continue };
        let Some(predicted) = report.predicted_accelerations else {
            continue;
        };
        let Some(i) = samples.iter().position(|s| (s.t - tick.t).abs() < 1e-9) else {
            continue;
        };
        let (Some(now), Some(next)) = (samples.get(i), samples.get(i + 1)) else {
            continue;
        };
        if next.step != 0 || (next.t - now.t - period).abs() > 1e-9 {
            continue;
        }
        let j = controller::biped::index::JOINT_START + SWING_ANKLE;
        let measured = (next.state.qd[j] - now.state.qd[j]) / period;
        bias += measured - predicted[SWING_ANKLE];
        fed += report.model_error[SWING_ANKLE];
        n += 1.0;
    }
    assert!(n > 300.0, "{n} ticks compared");
    let (bias, fed) = (bias / n, fed / n);
    println!("swing ankle over {n} ticks: plant beyond the model {bias} rad/s², fed forward {fed}");
    // The model error is there (a mass error of several per cent on a 1 kg foot)...
    assert!(bias.abs() > 1.0, "bias {bias} rad/s²");
    // ... and the feedforward carries it.
    assert!(
        (fed - bias).abs() < bias.abs() / 3.0,
        "fed forward {fed} rad/s² against the plant's bias {bias} rad/s²"
    );
}
