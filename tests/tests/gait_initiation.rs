//! Gait initiation in the plant: from standing at rest in the default posture, the standing
//! controller moves the posture to the gait's start while unloading the rear foot; the plant
//! lets that foot lift off once it bears nothing, the walking controller walks, and within
//! three steps the robot is on the shipped gait's limit cycle. Every tick and impact is
//! checked by the plant (both feet in double support, the stance foot, every landing), every
//! QP solved by Clarabel too.

use controller::biped::{BipedModel, BipedParameters};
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

/// With the standing QP's μ_k at the plant's μ, the QP keeps the rear foot on its friction
/// pyramid's edge as its load falls and the plant finds it slipping: the start fails, named,
/// before the lift-off (why the start's QP uses a smaller μ_k).
#[test]
fn with_the_qps_friction_at_the_grounds_the_rear_foot_slips() {
    let model = model();
    let mut settings = StartSettings::for_model(&model).unwrap();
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
