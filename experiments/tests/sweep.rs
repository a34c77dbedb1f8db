//! The sweep's bookkeeping: a finished sweep resumed runs nothing again, a cut-off record
//! line is run again, shards merged give exactly the records of the whole sweep, and
//! records of different sweeps are never resumed or merged together.

use std::path::PathBuf;

use controller::walking::ControlMode;
use experiments::output::OutputDir;
use experiments::runs::sweep::{self, Condition, RUNS_FILE, SweepSettings, read_records};
use experiments::runs::walk::WalkSettings;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("host-sim-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn settings(shard: (usize, usize)) -> SweepSettings {
    SweepSettings {
        base: WalkSettings {
            steps: 1,
            ..WalkSettings::thesis()
        },
        conditions: vec![Condition::Nominal, Condition::Push { impulse: 1.0 }],
        runs: 2,
        torque_limits: vec![None],
        controllers: ControlMode::ALL.to_vec(),
        seed: 5,
        shard,
    }
}

#[test]
fn a_sweep_resumes_where_it_stopped_and_shards_merge_to_the_whole() {
    let whole = scratch("whole");
    let dir = OutputDir::check(&whole).unwrap();
    let ran = |s: &SweepSettings, dir: &OutputDir| {
        let report = sweep::run(s, dir, false).unwrap();
        (report.ran, report.total)
    };
    assert_eq!(ran(&settings((0, 1)), &dir), (8, 8));
    assert_eq!(ran(&settings((0, 1)), &dir), (0, 8));
    let records = read_records(&whole.join(RUNS_FILE)).unwrap().by_key;
    assert_eq!(records.len(), 8);
    assert!(whole.join("table.csv").exists() && whole.join("table.svg").exists());

    // A line cut off by an interruption is not a record: that job runs again.
    let path = whole.join(RUNS_FILE);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    let last = lines.pop().unwrap();
    let cut = format!("{}\n{}", lines.join("\n"), &last[..last.len() / 2]);
    std::fs::write(&path, cut).unwrap();
    let report = sweep::run(&settings((0, 1)), &dir, false).unwrap();
    assert_eq!((report.ran, report.total), (1, 8));
    assert_eq!(report.skipped_lines, vec![8], "the cut line is named");
    assert_eq!(read_records(&path).unwrap().by_key, records);

    let parts: Vec<PathBuf> = (0..3).map(|i| scratch(&format!("part{i}"))).collect();
    for (i, part) in parts.iter().enumerate() {
        let part_dir = OutputDir::check(part).unwrap();
        let (ran, total) = ran(&settings((i, 3)), &part_dir);
        assert_eq!(ran, total);
    }
    let merged = scratch("merged");
    assert_eq!(
        sweep::merge(&parts, &OutputDir::check(&merged).unwrap())
            .unwrap()
            .runs,
        8
    );
    assert_eq!(
        read_records(&merged.join(RUNS_FILE)).unwrap().by_key,
        records
    );
    for dir in parts.iter().chain([&whole, &merged]) {
        let _ = std::fs::remove_dir_all(dir);
    }
}

/// A sweep of some standard conditions, one controller and one bound draws for each run
/// what the whole sweep draws for it, so its table rows are the whole sweep's.
#[test]
fn a_reduced_sweep_draws_what_the_whole_sweep_draws() {
    let whole = SweepSettings {
        conditions: Condition::standard(),
        runs: 3,
        torque_limits: vec![None, Some(30.0)],
        ..settings((0, 1))
    };
    let reduced = SweepSettings {
        conditions: vec![
            Condition::Delay {
                ticks: 2,
                known: true,
            },
            Condition::ModelError { spread: 0.1 },
        ],
        torque_limits: vec![Some(30.0)],
        controllers: vec![ControlMode::ClfQp],
        ..whole.clone()
    };
    let jobs = reduced.jobs();
    assert_eq!(jobs.len(), 6);
    for job in &jobs {
        let twin = whole
            .jobs()
            .into_iter()
            .find(|j| {
                j.condition == job.condition
                    && j.mode == job.mode
                    && j.torque_limit == job.torque_limit
                    && j.run == job.run
            })
            .unwrap();
        let (_, drawn) = reduced.walk_settings(job);
        let (_, expected) = whole.walk_settings(&twin);
        assert_eq!(drawn, expected, "{}", job.key());
    }
    // The model error's factors are drawn, and differ between runs.
    let factors: Vec<_> = jobs
        .iter()
        .filter(|j| j.condition == Condition::ModelError { spread: 0.1 })
        .map(|j| reduced.walk_settings(j).1.mass_inertia_factors)
        .collect();
    assert!(
        factors[0].is_some() && factors[0] != factors[1],
        "{factors:?}"
    );
}

/// `walk --sweep-run KEY` walks the run the sweep recorded under KEY: its key parses back to
/// the job, and the replay meets the same draws (model error, seeded sensor noise) and ends
/// the same way, at the same time, with the same smallest barrier margins.
#[test]
fn a_replayed_run_is_the_run_the_sweep_recorded() {
    let base = WalkSettings {
        steps: 3,
        cross_check: false,
        ..WalkSettings::main_job()
    };
    let seed = 11;
    let settings = SweepSettings {
        base: base.clone(),
        conditions: vec![
            Condition::ModelError { spread: 0.2 },
            Condition::Sensing {
                counts: 1024,
                angle_noise: 1e-3,
                rate_noise: 0.05,
            },
        ],
        runs: 2,
        torque_limits: vec![Some(30.0)],
        controllers: ControlMode::ALL.to_vec(),
        seed,
        shard: (0, 1),
    };
    let out = scratch("replay");
    let dir = OutputDir::check(&out).unwrap();
    assert_eq!(sweep::run(&settings, &dir, false).unwrap().ran, 8);
    let records = read_records(&out.join(RUNS_FILE)).unwrap().by_key;
    let mut failures = 0;
    for (key, record) in &records {
        let job = sweep::Job::from_key(key).unwrap();
        assert_eq!(&job.key(), key);
        let walk_settings = sweep::replay(&base, &job, seed);
        let replayed = walk_settings.sweep_run.as_ref().unwrap();
        assert_eq!(replayed.draws, record.draws, "{key}");
        let run = experiments::runs::walk::run(&walk_settings).unwrap();
        assert_eq!(run.summary.steps_completed, record.steps_completed, "{key}");
        match &run.trajectory.outcome {
            plant::Outcome::Failed(failure) => {
                failures += 1;
                assert_eq!(
                    record.failure.as_deref(),
                    Some(failure.kind.name()),
                    "{key}"
                );
                assert_eq!(record.failure_time, Some(failure.t), "{key}");
            }
            plant::Outcome::Completed => assert_eq!(record.failure, None, "{key}"),
        }
        for (barrier, replayed) in run.summary.min_cbf_margin.by_barrier() {
            let margin = record.min_cbf_margin[barrier.name()];
            let replayed = replayed.unwrap_or(f64::NAN);
            assert!(
                replayed.to_bits() == margin.to_bits() || (replayed.is_nan() && margin.is_nan()),
                "{key}: {}",
                barrier.name()
            );
        }
    }
    assert!(
        failures > 0,
        "the case this test is for: runs that fail, at a time"
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// A directory of one sweep's records is not resumed by another (a different seed, steps or
/// configuration): refused before anything runs, naming what differs; nor are parts of
/// different sweeps merged; and a part that is not a sweep is named.
#[test]
fn records_of_different_sweeps_are_never_mixed() {
    let first = scratch("identity-a");
    let dir = OutputDir::check(&first).unwrap();
    let one = SweepSettings {
        conditions: vec![Condition::Nominal],
        runs: 1,
        controllers: vec![ControlMode::ClfQp],
        ..settings((0, 1))
    };
    assert_eq!(sweep::run(&one, &dir, false).unwrap().ran, 1);
    let before = std::fs::read(first.join(RUNS_FILE)).unwrap();
    let mut other_steps = one.clone();
    other_steps.base.steps = 2;
    let mut other_seed = one.clone();
    other_seed.seed = 6;
    let mut other_config = one.clone();
    other_config.base.controller.contact.friction = 0.5;
    for (changed, named) in [
        (&other_steps, "steps (1 against 2)"),
        (&other_seed, "seed (5 against 6)"),
        (&other_config, "configuration controller.mu_k"),
    ] {
        let error = sweep::run(changed, &dir, false).unwrap_err();
        let message = error.to_string();
        assert!(error.is_usage(), "{message}");
        assert!(message.contains(named), "{named}: {message}");
    }
    assert_eq!(
        std::fs::read(first.join(RUNS_FILE)).unwrap(),
        before,
        "nothing appended"
    );

    let second = scratch("identity-b");
    sweep::run(&other_seed, &OutputDir::check(&second).unwrap(), false).unwrap();
    let merged = scratch("identity-merged");
    let error = sweep::merge(
        &[first.clone(), second.clone()],
        &OutputDir::check(&merged).unwrap(),
    )
    .unwrap_err();
    assert!(error.to_string().contains("seed (5 against 6)"), "{error}");
    assert!(!merged.exists(), "nothing written");
    let error = sweep::merge(
        &[first.join("does-not-exist")],
        &OutputDir::check(&merged).unwrap(),
    )
    .unwrap_err();
    assert!(
        error.is_usage() && error.to_string().contains("does-not-exist"),
        "{error}"
    );
    assert!(!merged.exists(), "nothing written");
    for dir in [&first, &second] {
        let _ = std::fs::remove_dir_all(dir);
    }
}

/// A condition, controller or bound listed twice is one set of jobs.
#[test]
fn a_condition_listed_twice_runs_once() {
    let doubled = SweepSettings {
        conditions: vec![Condition::Nominal, Condition::Nominal],
        controllers: vec![ControlMode::ClfQp, ControlMode::ClfQp],
        torque_limits: vec![None, None],
        runs: 1,
        ..settings((0, 1))
    };
    let jobs = doubled.jobs();
    assert_eq!(jobs.len(), 1, "{jobs:?}");
}

/// The robustness issue's rows: each named condition parses back from its name and sets
/// up the world its description says (the plant's geometry within its spread with the soles
/// kept, rough ground from the third landing, the floor's μ, the motors' lag, the delay the
/// controller is told).
#[test]
fn the_new_conditions_perturb_what_they_name() {
    use plant::Ground;
    let base = WalkSettings::main_job();
    let conditions = vec![
        Condition::Ground { height: 0.02 },
        Condition::UnevenGround { amplitude: 0.01 },
        Condition::MisjudgedDelay { ticks: 2, told: 1 },
        Condition::Geometry { spread: 0.05 },
        Condition::Friction { coefficient: 0.5 },
        Condition::MotorLag {
            time_constant: 0.005,
            known: false,
        },
        Condition::MotorLag {
            time_constant: 0.005,
            known: true,
        },
    ];
    for c in &conditions {
        assert_eq!(Condition::from_name(&c.name()), Some(*c), "{}", c.name());
    }
    let sweep = SweepSettings {
        base: base.clone(),
        conditions,
        runs: 2,
        torque_limits: vec![Some(30.0)],
        controllers: vec![ControlMode::ClfCbfQp],
        seed: 1,
        shard: (0, 1),
    };
    let nominal = base.model;
    for job in sweep.jobs() {
        let (walk, draws) = sweep.walk_settings(&job);
        let p = &walk.perturbation;
        match job.condition {
            Condition::Ground { height } => {
                assert!(
                    matches!(p.ground, Some(Ground::Step { height: h, step }) if h == height && (2..18).contains(&step))
                );
            }
            Condition::UnevenGround { amplitude } => {
                let Some(ground) = p.ground else {
                    panic!("no ground")
                };
                assert_eq!(ground.tile(3 - 1), 0.0, "the first two landings are flat");
                let heights: Vec<f64> = (3..23).map(|j| ground.tile(j)).collect();
                assert!(heights.iter().all(|h| h.abs() <= amplitude && *h != 0.0));
            }
            Condition::MisjudgedDelay { ticks, told } => {
                assert_eq!(p.sensing.delay_ticks, ticks);
                assert_eq!(
                    walk.controller.actuation_delay,
                    told as f64 / walk.clock.rate
                );
            }
            Condition::Geometry { spread } => {
                let plant = p.plant_model.unwrap();
                let factors = draws.geometry_factors.unwrap();
                assert!(factors.iter().all(|f| (f - 1.0).abs() <= spread));
                assert_eq!(plant.calf.length, nominal.calf.length * factors[0]);
                assert_eq!(plant.thigh.length, nominal.thigh.length * factors[1]);
                assert_eq!(
                    plant.torso.com_above_hip,
                    nominal.torso.com_above_hip * factors[4]
                );
                assert_eq!(plant.calf.mass, nominal.calf.mass);
                assert_eq!(
                    (plant.foot.heel, plant.foot.toe, plant.foot.ankle_height),
                    (
                        nominal.foot.heel,
                        nominal.foot.toe,
                        nominal.foot.ankle_height
                    )
                );
            }
            Condition::Friction { coefficient } => {
                assert_eq!(p.ground_friction, Some(coefficient));
                assert_eq!(
                    walk.controller.contact.friction,
                    base.controller.contact.friction
                );
            }
            Condition::MotorLag {
                time_constant,
                known,
            } => {
                assert_eq!(p.motor_time_constant, time_constant);
                let told = if known { time_constant } else { 0.0 };
                assert_eq!(walk.motor_time_constant, told);
            }
            other => panic!("{other:?}"),
        }
    }
}
