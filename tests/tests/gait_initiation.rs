//! Gait initiation in the plant: from standing at rest in the default posture, the standing
//! controller moves the posture to the gait's start while unloading the rear foot; the plant
//! lets that foot lift off once it bears nothing, the walking controller walks, and within
//! three steps the robot is on the shipped gait's limit cycle. Every tick and impact is
//! checked by the plant (both feet in double support, the stance foot, every landing), every
//! QP solved by Clarabel too.

use std::path::Path;

use controller::biped::{BipedModel, BipedParameters};
use controller::walking::WalkingParameters;
use experiments::config::Config;
use experiments::runs::start::{self, StartSettings};
use plant::{FailureKind, Outcome};

fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

/// The start at its defaults: every step walked; the rear foot lifts off once, at the end of
/// the unloading; the hip then at the gait's speed within 1 %; the third step's landing
/// closer to the limit cycle than the shipped walk's own first landing (from the gait's
/// initial condition), in angles and in rates; both feet's centres of pressure at least the
/// QP's margin (to 1e-9 m) inside their soles while both are down; every friction ratio
/// inside the plant's μ; every tick solved; Clarabel's statuses agreeing everywhere.
#[test]
fn from_standing_the_robot_enters_the_gait_within_three_steps() {
    let model = model();
    let settings = StartSettings::for_model(&model).unwrap();
    let run = start::run(&model, &settings).unwrap();
    let s = &run.summary;
    println!("{s:#?}");
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        s.failure
    );
    assert_eq!(s.steps.len(), settings.steps);
    let lift_off = s.lift_off_s.unwrap();
    let started = settings.stand_time + settings.ready_time;
    let unloaded = started + settings.initiation_time;
    assert!(
        lift_off > started && lift_off <= unloaded + 2e-3,
        "{lift_off}"
    );
    let [at_lift_off, gait] = s.hip_speed_mps;
    assert!(
        (at_lift_off - gait).abs() < 0.01 * gait,
        "{at_lift_off} {gait}"
    );
    let third = &s.steps[2];
    let shipped = s.shipped_walk_errors[0];
    assert!(third.joint_error_rad < shipped[0], "{third:?} {shipped:?}");
    assert!(third.rate_error_radps < shipped[1], "{third:?} {shipped:?}");
    let d = &s.double_support;
    let margin = settings.standing.contact.cop_margin;
    assert!(d.worst_cop_margin_m.stance >= margin - 1e-9, "{d:?}");
    assert!(d.worst_cop_margin_m.held >= margin - 1e-9, "{d:?}");
    assert!(d.max_friction_ratio.stance <= settings.standing.contact.friction + 1e-9);
    assert!(d.max_friction_ratio.held <= settings.standing.contact.friction + 1e-9);
    assert_eq!(d.ticks[1] + d.ticks[2], 0);
    assert_eq!(s.walking_ticks[1] + s.walking_ticks[2], 0);
    for step in &s.steps {
        assert!(step.worst_cop_margin_m > 0.0 && step.impact_cop_margin_m > 0.0);
        assert!(step.max_friction_ratio < 0.8 && step.impact_friction_ratio < 0.8);
    }
    let standing = d.clarabel.unwrap();
    assert_eq!(standing.status_disagreements + standing.no_verdict, 0);
    let walking = s.walking_clarabel.unwrap();
    assert_eq!(walking.status_disagreements + walking.no_verdict, 0);
    println!(
        "qp-lite against Clarabel: standing worst {:.1e}, walking worst {:.1e} ({} over 1e-6)",
        standing.worst_x, walking.worst_x, walking.over_agreement_threshold
    );
}

/// With the standing QP's μ_k at the plant's μ and the rear foot unloaded to zero (the old
/// handover: the plant's lift-off), the QP keeps the rear foot on its friction pyramid's
/// edge as its load falls and the plant finds it slipping: the start fails, named, before
/// the lift-off (why the start's QP uses a smaller μ_k, and why the handover now comes with
/// the rear foot still bearing `handover_load`).
#[test]
fn with_the_qps_friction_at_the_grounds_the_rear_foot_slips() {
    let model = model();
    let mut settings = StartSettings::for_model(&model).unwrap();
    settings.handover_load = None;
    settings.standing.contact.friction = 0.8;
    settings.cross_check = false;
    let run = start::run(&model, &settings).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("it started: {:?}", run.summary);
    };
    println!("{failure}");
    assert!(
        matches!(failure.kind, FailureKind::TrailingFootSlipping { .. }),
        "{failure}"
    );
    assert!(run.summary.lift_off_s.is_none());
}

/// A shipped speed gait's model and walking controller.
fn speed_gait(speed: &str) -> (BipedModel, WalkingParameters) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../gaits/speed-{speed}.toml"));
    let config = Config::load(&path, &Config::default()).unwrap();
    (
        BipedModel::new(config.biped_parameters()).unwrap(),
        config.walking_parameters().unwrap(),
    )
}

/// Into the slow gaits (docs/start/handover-search.txt): 0.10 and 0.12 m/s from their own q0,
/// 0.08 with the first step on 0.10's gait (switching at the first landing); each walks three
/// steps with every check of the plant, the walking torques pulling the resting rear foot off
/// at the handover, every tick solved, Clarabel disagreeing with no status.
#[test]
fn into_the_slow_gaits() {
    for (speed, first) in [("0.08", Some("0.10")), ("0.10", None), ("0.12", None)] {
        let (model, walking) = speed_gait(speed);
        let mut settings = StartSettings::for_model(&model).unwrap();
        settings.walking = walking;
        settings.first_gait = first.map(|f| speed_gait(f).1);
        settings.steps = 3;
        let run = start::run(&model, &settings).unwrap();
        let s = &run.summary;
        assert_eq!(
            run.trajectory.outcome,
            Outcome::Completed,
            "{speed}: {:?}",
            s.failure
        );
        assert_eq!(s.steps.len(), 3, "{speed}");
        let handover = s.handover.unwrap();
        assert!(
            handover.walking_rear_wrench[1] < 0.0,
            "{speed}: {handover:?}"
        );
        assert_eq!(
            s.double_support.ticks[1] + s.double_support.ticks[2],
            0,
            "{speed}"
        );
        assert_eq!(s.walking_ticks[1] + s.walking_ticks[2], 0, "{speed}");
        assert!(s.double_support.rear_friction_slack_n > 0.0, "{speed}");
        for step in &s.steps {
            assert!(step.worst_cop_margin_m > 0.0 && step.impact_cop_margin_m > 0.0);
            assert!(step.max_friction_ratio < 0.8 && step.impact_friction_ratio < 0.8);
        }
        let standing = s.double_support.clarabel.unwrap();
        assert_eq!(standing.status_disagreements + standing.no_verdict, 0);
        let walking = s.walking_clarabel.unwrap();
        assert_eq!(walking.status_disagreements, 0, "{speed}");
        // Clarabel stops without a verdict (insufficient progress at both tolerances) on a
        // few of these QPs (1 of 3,065 into 0.12; 6 of 2,955 into 0.08, about the 0.10 -> 0.08 switch,
        // which the walk's speed command `--speed-schedule 0.10@0,0.08@1` shows too: 8 of
        // 3,905); it disagrees with qp-lite's status on none.
        println!(
            "{speed}: Clarabel no verdict on {} of {}, {} over 1e-6, worst {:.1e}",
            walking.no_verdict, walking.compared, walking.over_agreement_threshold, walking.worst_x
        );
    }
}

/// 0.08 m/s's own walking torques at its q0 press a resting rear foot (its lift-off comes
/// from the impact's upward rate, which a start from rest does not have): handed over there,
/// the foot tips in double support on the first walking tick.
#[test]
fn the_slowest_gaits_own_torques_do_not_lift_a_resting_foot() {
    let (model, walking) = speed_gait("0.08");
    let mut settings = StartSettings::for_model(&model).unwrap();
    settings.walking = walking;
    settings.steps = 3;
    settings.cross_check = false;
    let run = start::run(&model, &settings).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("it started: {:?}", run.summary);
    };
    assert!(
        matches!(failure.kind, FailureKind::TrailingFootTipping { .. }),
        "{failure}"
    );
    assert!(run.summary.handover.unwrap().walking_rear_wrench[1] > 0.0);
}
