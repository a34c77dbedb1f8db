//! `figures`: every figure committed under docs/figures, each from the command a user would
//! type for it.

use std::path::{Path, PathBuf};

use clap::Args;
use controller::biped::{BipedModel, BipedParameters, BipedState, index};
use controller::example::ExampleParameters;
use controller::standing::StandingParameters;
use controller::walking::Gait;
use controller::walking::initial::initial_condition;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::fit_gait::report::output_figure;
use experiments::runs::section_2_5::ExampleRunSettings;
use experiments::runs::stand::StandSettings;
use experiments::runs::start::StartSettings;
use experiments::runs::stop::StopSettings;
use experiments::runs::sweep::{self, Job};
use experiments::runs::walk::{self, WalkSettings};

use crate::args::{self, ConfigArgs};
use crate::commands::{day, example, stand, start, stop, walk_settings, wrote};
use crate::error::{CliError, UsageError};

/// The sweep's rows whose first run (CLF-CBF-QP, 30 N·m bound) `figures` replays into
/// DIR/replays/CONDITION.
const REPLAYED_CONDITIONS: [&str; 7] = [
    "ground_+20mm",
    "ground_-20mm",
    "uneven_ground_pm10mm",
    "delay_2_tick_told_1",
    "lengths_com_pm5pct",
    "floor_mu_0.5",
    "motor_lag_5ms",
];

/// Where the figures go.
#[derive(Args)]
pub struct FiguresArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "docs/figures", value_parser = args::output_dir)]
    out: PathBuf,
}

/// Writes every committed figure into `args.out`.
pub fn run(args: &FiguresArgs) -> Result<(), CliError> {
    let out = &args.out;
    // `example`, `example --no-cbf` (both into DIR), `example --gamma 10` (into gamma10/).
    let base = ExampleRunSettings::default();
    let no_cbf = ExampleRunSettings {
        parameters: ExampleParameters {
            barriers: false,
            ..base.parameters
        },
        ..base
    };
    let gamma10 = ExampleRunSettings {
        parameters: ExampleParameters {
            gamma_lower: 10.0,
            gamma_upper: 10.0,
            ..base.parameters
        },
        ..base
    };
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let mut files = dir.open().map_err(RunError::from)?;
    example::write_into(&base, &mut files, false)?;
    example::write_into(&no_cbf, &mut files, false)?;
    wrote(&files.finish().map_err(RunError::from)?, dir.path());
    example::write(&gamma10, &out.join("gamma10"), false)?;
    // The walks, each from the command a user would type (`walk --config FILE [--no-cbf]`);
    // the sensing variants of the main job only with their barriers.
    let walks: [(&str, Option<&str>, &[bool]); 8] = [
        ("refit", None, &[true, false]),
        (
            "refit, 1024-count encoders",
            Some("configs/encoders_1024.toml"),
            &[true],
        ),
        (
            "refit, the left heel's sensor dead",
            Some("configs/dead_heel.toml"),
            &[true],
        ),
        (
            "refit, the left foot's sensors dead",
            Some("configs/dead_foot.toml"),
            &[true],
        ),
        (
            "refit, the plant's own state",
            Some("configs/privileged.toml"),
            &[true],
        ),
        ("thesis", Some("gaits/thesis.toml"), &[true, false]),
        (
            "thesis_retuned",
            Some("configs/thesis_retuned.toml"),
            &[true, false],
        ),
        (
            "thesis_geometry_retuned",
            Some("configs/thesis_geometry_retuned.toml"),
            &[true, false],
        ),
    ];
    for (name, file, barrier_settings) in walks {
        let files = ConfigArgs {
            config: file.map(PathBuf::from),
            ..ConfigArgs::default()
        };
        for &barriers in barrier_settings {
            let mut settings = walk_settings(&files)?;
            if !barriers {
                settings = settings.without_barriers();
            }
            let dir = out.join("walk").join(&settings.name);
            print!("{name}: ");
            write_walk(&settings, &dir)?;
        }
    }
    // Fig. 5.4 wants a walk that starts away from the limit cycle: the main job's with the
    // stance knee's initial rate 0.1 rad/s off (the limit-cycle test's perturbation).
    let mut off_cycle = walk_settings(&ConfigArgs::default())?;
    off_cycle.name = "refit-off-cycle".into();
    let model = BipedModel::new(off_cycle.model).map_err(RunError::from)?;
    let start = initial_condition(&model, &off_cycle.controller.gait).map_err(RunError::from)?;
    let mut qd = start.qd;
    qd[index::SK] += 0.1;
    off_cycle.start = Some(BipedState { q: start.q, qd });
    print!("refit, off the cycle: ");
    write_walk(&off_cycle, &out.join("walk").join(&off_cycle.name))?;
    // One run of each robustness row the sweep added for the robustness issue, replayed as
    // `walk --sweep-run 'CONDITION|clf-cbf-qp|30Nm|0'` (seed 1): how each one fails.
    for condition in REPLAYED_CONDITIONS {
        let key = format!("{condition}|clf-cbf-qp|30Nm|0");
        let job = Job::from_key(&key).map_err(|e| UsageError::Combination {
            options: format!("figures' replay {key}"),
            reason: e.to_string(),
        })?;
        let settings = sweep::replay(&walk_settings(&ConfigArgs::default())?, &job, 1);
        print!("sweep run {key}: ");
        write_walk(&settings, &out.join("replays").join(condition))?;
    }
    // The refit's outputs beside the human curves it was fitted to.
    let gait = Gait::REFIT;
    let figure = output_figure(&gait, gait.step_time).map_err(RunError::from)?;
    let dir = OutputDir::check(&out.join("fit")).map_err(RunError::from)?;
    let mut files = dir.open().map_err(RunError::from)?;
    files
        .write("outputs_human_vs_refit.svg", figure.as_bytes())
        .map_err(RunError::from)?;
    wrote(&files.finish().map_err(RunError::from)?, dir.path());
    // Standing (`stand`, `stand --push ±4 [--torque-limit 30]`) into stand/NAME.
    let model = BipedModel::new(BipedParameters::default()).map_err(RunError::from)?;
    let standing = StandSettings::for_model(&model)?;
    let bounded = StandSettings {
        parameters: StandingParameters {
            torque_limit: Some(30.0),
            ..standing.parameters
        },
        ..standing
    };
    let stands = [
        ("nominal", standing),
        ("push_forward_4Ns", standing.with_push(4.0)),
        ("push_backward_4Ns", standing.with_push(-4.0)),
        ("push_forward_4Ns_30Nm", bounded.with_push(4.0)),
        ("push_backward_4Ns_30Nm", bounded.with_push(-4.0)),
    ];
    for (name, settings) in stands {
        print!("standing, {name}: ");
        stand::write(&model, &settings, &out.join("stand").join(name))?;
    }
    // Stopping (`stop`: three steps, the stop, 2 s standing) into stop/, written whether or
    // not the stop is physical (its summary says which).
    let stopping = StopSettings::for_model(&model)?;
    print!("stopping: ");
    stop::write(&model, &stopping, &out.join("stop"))?;
    // Gait initiation (`start`: standing, the start, six steps) into start/.
    let starting = StartSettings::for_model(&model)?;
    print!("starting: ");
    start::write(&model, &starting, &out.join("start"))?;
    // The day (`day`: stand, start, the speed schedule, stop, stand) into day/.
    let schedule = day::schedule(day::DAY_SCHEDULE).map_err(|e| {
        CliError::Usage(UsageError::Combination {
            options: "the day's schedule".into(),
            reason: e.to_string(),
        })
    })?;
    let (model, settings, _) = day::settings(
        &ConfigArgs::default(),
        &schedule,
        day::DAY_STEPS,
        Path::new("gaits"),
    )?;
    print!("the day: ");
    day::write(&model, &settings, None, &out.join("day"))?;
    Ok(())
}

/// A walk's summary and figures (no CSV) into `out`.
fn write_walk(settings: &WalkSettings, out: &Path) -> Result<(), CliError> {
    let dir = OutputDir::check(out).map_err(RunError::from)?;
    let run = walk::run(settings)?;
    let mut files = dir.open().map_err(RunError::from)?;
    run.write(&mut files, false)?;
    println!(
        "{} of {} steps",
        run.summary.steps_completed, run.summary.steps_requested
    );
    wrote(&files.finish().map_err(RunError::from)?, dir.path());
    Ok(())
}
