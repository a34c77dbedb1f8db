//! The landing approach (`WalkingController::set_landing_approach`, feature
//! `landing-approach`; `docs/robustness.md`, "Stepping down until contact"), on a sweep run
//! of the ground 1 cm lower from a random step, with the 30 N·m bound: without it the
//! gait's phase ends with the swing foot above the lower tile, the loop declares a resting
//! foot landed in the air and the robot tips; with it the foot keeps coming down, nearly
//! vertically, until its load cells see the lower tile, the landing's impulse well inside
//! the friction cone, and the walk walks all its steps.

use controller::robot::TouchdownSource;
use controller::walking::LandingApproach;
use experiments::runs::sweep::{self, Job};
use experiments::runs::walk::{self, WalkRun, WalkSettings};
use plant::{FailureKind, Outcome};

/// The run (`walk --sweep-run KEY`): its ground drops 1 cm under the landing of step 14.
const KEY: &str = "ground_-10mm|clf-cbf-qp|30Nm|1";

/// The run's settings: when `on`, with the searched approach of scripts/landing-approach-search
/// (`1.01,1,1,0.1,0.3,1,1,1`: from 1.01 of the nominal step, the swing knee extending at
/// 1 rad/s, the swing ankle held in place, a blend of 0.1 s of τ; the step after such a
/// landing begun on the outputs it left over 0.3 of a step, its phase anchored; CBF2 and
/// CBF3 from the stance sole, CBF2 from the higher of it and the last step's).
fn settings(on: bool) -> WalkSettings {
    let mut base = WalkSettings::main_job();
    base.cross_check = false;
    let mut settings = sweep::replay(&base, &Job::from_key(KEY).unwrap(), 1);
    if on {
        settings.landing_approach = LandingApproach {
            start: 1.01,
            blend: 0.1,
            knee_rate: 1.0,
            stop: 1.0,
            transition: 0.3,
            anchor: true,
            sole_level: true,
            ledge: true,
            ..LandingApproach::OFF
        };
    }
    settings
}

/// The touchdowns the robot loop declared: (step it ended, source, landing height in m).
fn touchdowns(run: &WalkRun) -> Vec<(u32, TouchdownSource, f64)> {
    run.ticks
        .iter()
        .filter_map(|t| {
            let robot = t.robot.as_ref()?;
            let d = &robot.output.diagnostics;
            d.touchdown.map(|td| (t.step, td.source, td.height))
        })
        .collect()
}

#[test]
fn without_the_approach_the_step_down_lands_in_the_air_and_the_robot_tips() {
    let run = walk::run(&settings(false)).unwrap();
    let Outcome::Failed(failure) = run.trajectory.outcome else {
        panic!("walked: {:?}", run.trajectory.outcome);
    };
    println!("without: {failure:?}");
    assert!(
        matches!(failure.kind, FailureKind::Tipping { .. }),
        "{failure:?}"
    );
    // The last touchdown the loop declared is not from the foot's contact: the resting
    // rule, with the sole above the lower tile.
    let last = *touchdowns(&run).last().unwrap();
    println!("without: last touchdown {last:?}");
    assert_eq!(last.1, TouchdownSource::Kinematic, "{last:?}");
    assert!(last.2 > -0.006, "declared at {} m", last.2);
}

#[test]
fn with_it_the_foot_comes_down_to_the_lower_tile_and_the_walk_walks_on() {
    let settings = settings(true);
    let run = walk::run(&settings).unwrap();
    assert_eq!(
        run.trajectory.outcome,
        Outcome::Completed,
        "{:?}",
        run.trajectory.outcome
    );
    // Every touchdown from the load cells; one of them on the tile 1 cm lower.
    let downs = touchdowns(&run);
    assert!(downs.len() + 1 >= settings.steps, "{downs:?}");
    for d in &downs {
        assert_eq!(d.1, TouchdownSource::Contact, "{d:?}");
    }
    let step_down: Vec<_> = downs.iter().filter(|d| d.2 < -0.008).collect();
    println!("with: the step down {step_down:?}");
    assert_eq!(step_down.len(), 1, "{downs:?}");
    // That landing: the foot nearly still horizontally, the impulse inside the cone.
    let (step, ..) = *step_down[0];
    let impact = run
        .trajectory
        .impacts
        .iter()
        .find(|i| i.step as u32 + 1 == step)
        .unwrap();
    let ratio = impact.impulse[0].abs() / impact.impulse[1];
    println!("with: the step-down landing's |Λx|/Λz {ratio}");
    assert!(impact.strike.is_none(), "{impact:?}");
    assert!(ratio < 0.5, "|Λx|/Λz {ratio}");
}
