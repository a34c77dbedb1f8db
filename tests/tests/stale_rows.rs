//! The stale-torque rows (`WalkingController::set_stale_rows`) in a walk with one tick of
//! delay the controller is not told of: the wrench they predict for the new stance foot
//! under a tick's torques is the one the plant's ground gives just after the impact, when
//! those torques are the ones in force; and with them the walk that the delay throws at its
//! first impact walks on.

use controller::biped::{BipedModel, relabel_torques};
use controller::walking::StaleRows;
use controller::walking::stale::PostImpactContact;
use experiments::runs::walk::{self, WalkSettings};
use plant::{FailureKind, Outcome, Sensing};

fn delayed(rows: StaleRows) -> WalkSettings {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.steps = 3;
    settings.perturbation.sensing = Sensing {
        delay_ticks: 1,
        ..Sensing::PERFECT
    };
    settings.stale_rows = rows;
    settings
}

const ROWS: StaleRows = StaleRows {
    horizon: 0.005,
    min_normal_force: 1.0,
    friction: 0.6,
    impact_friction: 0.0,
};

#[test]
fn the_stale_rows_predict_the_wrench_the_plant_gives_just_after_the_impact() {
    let settings = delayed(ROWS);
    let run = walk::run(&settings).unwrap();
    let model = BipedModel::new(settings.model).unwrap();
    let impact = run.trajectory.impacts.first().expect("a first impact");
    // The plant's first sample after the impact: the torques in force (the last pre-impact
    // tick's, a tick late) and the ground's wrench on the new stance foot under them.
    let after = run
        .trajectory
        .samples
        .iter()
        .find(|s| s.t >= impact.t && s.step == impact.step + 1)
        .expect("a sample after the impact");
    let plant = after.wrench.constraint_order();
    // The map at the plant's own post-impact state is the plant's single-support wrench.
    let at_plant = PostImpactContact::new(&model, &impact.after)
        .unwrap()
        .wrench(&relabel_torques(&after.torques));
    assert!(
        (at_plant - plant).abs().max() < 1e-6 * (1.0 + plant.abs().max()),
        "{at_plant} against the plant's {plant}"
    );
    // The tick whose torques those are predicted it from its own (pre-impact) state.
    let tick = run
        .ticks
        .iter()
        .rev()
        .filter(|t| t.t < impact.t && t.step == impact.step as u32)
        .find(|t| {
            t.report
                .as_ref()
                .is_some_and(|r| relabel_torques(&r.torques) == after.torques)
        })
        .expect("the tick whose torques are in force after the impact");
    let predicted = tick.report.as_ref().and_then(|r| r.stale).expect("rows on");
    for (p, g) in predicted.wrench.iter().zip(plant.iter()) {
        assert!(
            (p - g).abs() < 0.5,
            "predicted {:?} at {} s against the plant's {plant}",
            predicted.wrench,
            tick.t
        );
    }
    // And that contact is physical: pressed, its centre of pressure on the sole, inside μ.
    let foot = settings.model.foot;
    let cop = after.wrench.center_of_pressure(foot.ankle_height).unwrap();
    assert!(
        plant.y > 0.0 && cop >= -foot.heel && cop <= foot.toe,
        "{plant}"
    );
    assert!(plant.x.abs() <= 0.8 * plant.y, "{plant}");
}

#[test]
fn with_the_stale_rows_one_tick_of_unknown_delay_walks_on_past_its_first_impact() {
    let without = walk::run(&delayed(StaleRows::OFF)).unwrap();
    match without.trajectory.outcome {
        Outcome::Failed(failure) => {
            // Just after the first impact, under the torques computed before it.
            let impacts = &without.trajectory.impacts;
            assert_eq!(impacts.len(), 1, "{failure}");
            assert!(failure.t - impacts[0].t < 0.005, "{failure}");
            assert!(
                matches!(failure.kind, FailureKind::Slipping { .. }),
                "{failure}"
            );
        }
        Outcome::Completed => panic!("the unknown delay was expected to fail"),
    }
    let with = walk::run(&delayed(ROWS)).unwrap();
    assert_eq!(with.trajectory.outcome, Outcome::Completed);
    assert_eq!(with.trajectory.impacts.len(), 3);
    let counts = with.summary.stale_rows.expect("rows on");
    assert!(counts.on > 0 && counts.binding > 0, "{counts:?}");
    assert_eq!(counts.dropped, 0);
}
