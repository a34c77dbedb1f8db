//! `host-sim`: the command line of the host simulation. Every value is checked by
//! [`cli`]'s parsers before anything runs; a bad one is a usage error (exit
//! code 2) and nothing is written. A run that fails afterwards exits with 1 and names what
//! failed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};

use controller::example::ExampleParameters;
use experiments::config::Config;
use experiments::error::RunError;
use experiments::output::OutputDir;
use experiments::runs::fit_gait;
use experiments::runs::hil::{self, HilConfig, link};
use experiments::runs::section_2_5::{self, ExampleRunSettings};
use experiments::runs::walk::{self, WalkSettings};
use experiments::runs::{poincare, sweep, tune};
use plant::ControlClock;

mod cli;
mod fit_gait_args;

/// `walk --steps` when not given: the configuration's own count is used then.
const DEFAULT_STEPS: usize = 20;

#[derive(Parser)]
#[command(
    name = "host-sim",
    about = "Host-side tools for the AMBER2 CLF-CBF-QP controller"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate the thesis's section 2.5 example (CLF tracking 0.5 sin t, CBFs keeping
    /// |x1| <= 0.4) at a fixed control rate; write the CSV, the panels of Fig. 2.1 as SVG
    /// and a summary into DIR. Every QP is also solved by Clarabel.
    Example {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/example", value_parser = cli::output_dir)]
        out: PathBuf,
        /// Simulated time, s, in (0, 3600].
        #[arg(long, value_name = "SECONDS", default_value_t = 20.0, value_parser = cli::duration, allow_negative_numbers = true)]
        duration: f64,
        /// Control rate, Hz, in (0, 100000] (zero-order hold between ticks); duration × rate
        /// is at most 2e7 ticks.
        #[arg(long, value_name = "HZ", default_value_t = 1000.0, value_parser = cli::rate, allow_negative_numbers = true)]
        rate: f64,
        /// γ of both barriers, in (0, 1e6] (thesis Table 2.1: 1).
        #[arg(long, value_name = "GAMMA", default_value_t = 1.0, value_parser = cli::gamma, allow_negative_numbers = true)]
        gamma: f64,
        /// Run the same CLF without the two barriers, for comparison.
        #[arg(long)]
        no_cbf: bool,
        /// Skip the per-tick Clarabel cross-check.
        #[arg(long)]
        no_clarabel: bool,
    },
    /// Walk the AMBER2 stand-in with the CLF-CBF-QP (4.37) from the thesis's initial
    /// condition: write summary.json, walk.csv and the figures (Fig. 5.1–5.3, centre of
    /// pressure, relaxations) into DIR. Every QP is also solved by Clarabel.
    Walk {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/walk", value_parser = cli::output_dir)]
        out: PathBuf,
        /// Steps to walk, in 1..=1000 (default: the configuration's, 20).
        #[arg(long, value_name = "COUNT", default_value_t = DEFAULT_STEPS, value_parser = |v: &str| cli::count(v, 1000))]
        steps: usize,
        /// Run the CLF-QP (4.33) without CBF1–CBF5 from the same start.
        #[arg(long)]
        no_cbf: bool,
        /// Skip the per-QP Clarabel cross-check.
        #[arg(long)]
        no_clarabel: bool,
        /// A gait file (TOML, as `config --print-default` writes; e.g. gaits/thesis.toml)
        /// over the compiled-in defaults.
        #[arg(long, value_name = "FILE")]
        gait: Option<PathBuf>,
        /// A configuration file (same format) over the gait: any value of the controller,
        /// the model or the simulation.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// The robot from a URDF (a 7-link planar biped, as `model --export-urdf` writes),
        /// replacing the configuration's model.
        #[arg(long, value_name = "FILE")]
        urdf: Option<PathBuf>,
        /// Walk one run of the robustness sweep instead, named by its key in runs.jsonl
        /// (`condition|controller|bound|run`, e.g. `push_4Ns|clf-cbf-qp|30Nm|7`): the same
        /// draws, plant and controller as `sweep` with the same seed and configuration, with
        /// every figure and the per-tick CSV; summary.json records the key and the draws.
        #[arg(long, value_name = "KEY", value_parser = cli::sweep_run, conflicts_with = "no_cbf")]
        sweep_run: Option<sweep::Job>,
        /// The sweep's seed, for --sweep-run.
        #[arg(long, default_value_t = 1, requires = "sweep_run")]
        seed: u64,
    },
    /// The walk as a limit cycle: the fixed point of the step-to-step map of the closed loop
    /// `walk` runs (Newton's method on a finite-difference Jacobian), its eigenvalues (with
    /// the halving study that chose the difference step) beside the thesis's 0.4432, and the
    /// periodic gait's figures; writes DIR/summary.json.
    Poincare {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/poincare", value_parser = cli::output_dir)]
        out: PathBuf,
        /// A gait file over the compiled-in defaults.
        #[arg(long, value_name = "FILE")]
        gait: Option<PathBuf>,
        /// A configuration file over the gait.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// The first finite-difference step, halved until the eigenvalues settle.
        #[arg(long, value_name = "H", default_value_t = 1e-4, value_parser = cli::fd_step)]
        step: f64,
    },
    /// The model as URDF: `--export-urdf FILE` writes the configuration's biped (stance foot
    /// as the base link) for other tools (Pinocchio, RViz) to load and check.
    Model {
        /// Where to write the URDF.
        #[arg(long, value_name = "FILE")]
        export_urdf: PathBuf,
        /// A configuration file whose model is written (default: the compiled-in one).
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// Read the model from this URDF first (a round trip through this program).
        #[arg(long, value_name = "FILE")]
        urdf: Option<PathBuf>,
    },
    /// The walk with the firmware in the loop: the host integrates the plant, the firmware in
    /// QEMU (mps2-an500, Cortex-M7, -icount shift=0) computes every tick's torques over the
    /// serial link, and the host's own controller runs beside it on the same states. Writes
    /// the walk's summary.json (plus max_torque_deviation_vs_host, frames_rejected and the
    /// firmware's instructions per part), walk.csv and the figures into DIR; fails if any
    /// torque differs from the host's by more than 1e-9 N·m. Needs qemu-system-arm and the
    /// firmware ELF built first, from the repository root:
    /// (cd firmware && scripts/cargo build --release). The firmware runs its compiled-in
    /// configuration, so --gait/--config may change only the simulation.
    Hil {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/hil", value_parser = cli::output_dir)]
        out: PathBuf,
        /// Steps to walk, in 1..=1000 (default: the configuration's).
        #[arg(long, value_name = "COUNT", value_parser = |v: &str| cli::count(v, 1000))]
        steps: Option<usize>,
        /// Skip the per-QP Clarabel cross-check of the host's controller.
        #[arg(long)]
        no_clarabel: bool,
        /// A gait file over the compiled-in defaults (as for walk).
        #[arg(long, value_name = "FILE")]
        gait: Option<PathBuf>,
        /// A configuration file over the gait (as for walk).
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// The firmware ELF (default: this checkout's firmware/target/thumbv7em-none-eabihf/release/firmware).
        #[arg(long, value_name = "FILE")]
        elf: Option<PathBuf>,
        /// The QEMU binary.
        #[arg(long, value_name = "FILE", default_value = "qemu-system-arm")]
        qemu: PathBuf,
    },
    /// Rung 2 of the walk: keep a configuration's gait and search its barrier parameters and
    /// boundary functions (seeded random search, parallel over the cores, each trial a full
    /// walk); write DIR/best.toml (runnable with `walk --config`) and DIR/trials.csv.
    Tune {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/tune", value_parser = cli::output_dir)]
        out: PathBuf,
        /// The configuration whose gait is kept (default: the thesis's).
        #[arg(long, value_name = "FILE")]
        base: Option<PathBuf>,
        /// Number of trials, in 1..=100000.
        #[arg(long, value_name = "COUNT", default_value_t = 200, value_parser = |v: &str| cli::count(v, 100_000))]
        trials: usize,
        /// Steps each trial walks at most, in 1..=1000.
        #[arg(long, value_name = "COUNT", default_value_t = 20, value_parser = |v: &str| cli::count(v, 1000))]
        steps: usize,
        /// Seed of the search.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write only trial INDEX's configuration (a row of trials.csv) to
        /// DIR/trial_INDEX.toml, without searching.
        #[arg(long, value_name = "INDEX")]
        write_trial: Option<usize>,
    },
    /// The robustness sweep: seeded Monte Carlo walks under model error (plant masses and
    /// inertias ±10/20 %), encoder quantisation and noise, 1–2 ticks of delay (unknown to
    /// the controller, and told to it), pushes on the torso and ±1 cm ground steps, each
    /// with and without a torque bound, with the CLF-CBF-QP and the CLF-QP on the same draws; parallel over the cores, appended to
    /// DIR/runs.jsonl as runs finish (run it again to resume), shardable; writes
    /// DIR/table.csv and DIR/table.svg. `sweep merge` combines shards.
    #[command(args_conflicts_with_subcommands = true)]
    Sweep {
        #[command(subcommand)]
        action: Option<SweepAction>,
        /// Output directory (created if missing; its runs.jsonl is resumed).
        #[arg(long, value_name = "DIR", default_value = "out/sweep", value_parser = cli::output_dir)]
        out: PathBuf,
        /// A gait file over the compiled-in defaults.
        #[arg(long, value_name = "FILE")]
        gait: Option<PathBuf>,
        /// A configuration file over the gait.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// Runs per condition, controller and bound, in 1..=100000.
        #[arg(long, value_name = "COUNT", default_value_t = 20, value_parser = |v: &str| cli::count(v, 100_000))]
        runs: usize,
        /// Steps each run walks, in 1..=1000 (default: the configuration's).
        #[arg(long, value_name = "COUNT", value_parser = |v: &str| cli::count(v, 1000))]
        steps: Option<usize>,
        /// Seed of every draw.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Run only this part of the sweep: jobs whose index is i modulo n.
        #[arg(long, value_name = "I/N", default_value = "0/1", value_parser = cli::shard)]
        shard: (usize, usize),
        /// The torque bound compared with none, N·m, in (0, 1000].
        #[arg(long, value_name = "NM", default_value_t = 30.0, value_parser = cli::torque)]
        torque_limit: f64,
        /// Only these conditions, by their table names (default: all of them).
        #[arg(long, value_name = "NAME,…", value_delimiter = ',', value_parser = cli::condition)]
        conditions: Vec<sweep::Condition>,
        /// Only these controllers: clf-cbf-qp, clf-qp (default: both).
        #[arg(long, value_name = "NAME,…", value_delimiter = ',', value_parser = cli::controller)]
        controllers: Vec<controller::walking::ControlMode>,
        /// Only without the torque bound.
        #[arg(long)]
        unbounded_only: bool,
    },
    /// Refit the gait (v_hip and the α of the four fitted outputs) to the model near the
    /// human curves (SLSQP: periodic, centre of pressure, friction, clearance, knees, torque
    /// bound), choose f_l, f_u, the CBF gains, V_max, ε and p for it, walk it with and
    /// without CBFs, and write the configuration to FILE (its header says how it was made
    /// and every final margin).
    FitGait(fit_gait_args::FitGaitArgs),
    /// The initial condition by the thesis's procedure (section 5): q0 with the
    /// relative-degree-two outputs at their desired values at τ = 0 after the impact, the
    /// swing foot flat on the ground, and q̇0 = Y⁻¹[v_hip; 0]; printed beside the thesis's.
    InitialCondition {
        /// Print {"q0": [...], "qdot0": [...]} (six joint values each, θ_sa … θ_nsa) only.
        #[arg(long)]
        json: bool,
        /// A gait file over the compiled-in defaults.
        #[arg(long, value_name = "FILE")]
        gait: Option<PathBuf>,
        /// A configuration file over the gait.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
    },
    /// Print the compiled-in configuration as a commented TOML file to edit and pass back
    /// with `walk --config`.
    Config {
        /// Print the defaults (the only thing this command does; the flag says so).
        #[arg(long, required = true)]
        print_default: bool,
    },
    /// Regenerate every figure committed under docs/figures (the section 2.5 runs with
    /// γ = 1, without barriers, and with γ = 10; the walks of the refit gait, of the
    /// thesis's configuration and of rung 2, each with and without CBFs), summaries
    /// included, into DIR.
    Figures {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "docs/figures", value_parser = cli::output_dir)]
        out: PathBuf,
    },
}

#[derive(Subcommand)]
enum SweepAction {
    /// Combine sweep directories (shards, or pieces of a resumed sweep) into DIR: one
    /// runs.jsonl without duplicates, and its table.csv and table.svg.
    Merge {
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", value_parser = cli::output_dir)]
        out: PathBuf,
        /// The sweep directories to combine.
        #[arg(required = true, value_name = "PART")]
        parts: Vec<PathBuf>,
    },
}

/// A usage error found after parsing (a combination of values): printed like clap's own,
/// exit code 2.
fn usage_error(message: impl std::fmt::Display) -> ! {
    Cli::command()
        .error(ErrorKind::ValueValidation, message)
        .exit()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match cli.command {
        Command::Example {
            out,
            duration,
            rate,
            gamma,
            no_cbf,
            no_clarabel,
        } => {
            let settings = ExampleRunSettings {
                duration,
                clock: ControlClock {
                    rate,
                    ..ControlClock::DEFAULT
                },
                cross_check: !no_clarabel,
                parameters: ExampleParameters {
                    barriers: !no_cbf,
                    gamma_lower: gamma,
                    gamma_upper: gamma,
                    ..ExampleParameters::default()
                },
                ..ExampleRunSettings::default()
            };
            if let Err(e) = settings.validate() {
                usage_error(format!(
                    "--duration {duration} at --rate {rate} Hz: {}",
                    e.requirement
                ));
            }
            ("example", run_example(&settings, &out, true))
        }
        Command::Walk {
            out,
            steps,
            no_cbf,
            no_clarabel,
            gait,
            config,
            urdf,
            sweep_run,
            seed,
        } => {
            let file = with_urdf(load_configs(gait, config), urdf.as_deref());
            let mut settings = match WalkSettings::from_config(&file) {
                Ok(settings) => settings,
                Err(e) => usage_error(e),
            };
            if no_cbf {
                settings = settings.without_barriers();
            }
            if steps != DEFAULT_STEPS {
                settings.steps = steps;
            }
            settings.cross_check = !no_clarabel;
            settings.progress = true;
            let mut extra = serde_json::Map::new();
            if let Some(job) = sweep_run {
                let draws;
                (settings, draws) = sweep::replay(&settings, &job, seed);
                extra.insert(
                    "sweep_run".into(),
                    serde_json::json!({
                        "key": job.key(),
                        "seed": seed,
                        "condition": job.condition.description(),
                        "draws": draws,
                    }),
                );
            }
            ("walk", run_walk(&settings, extra, &out))
        }
        Command::Hil {
            out,
            steps,
            no_clarabel,
            gait,
            config,
            elf,
            qemu,
        } => {
            let file = load_configs(gait, config);
            let mut walk = match WalkSettings::from_config(&file) {
                Ok(settings) => settings,
                Err(e) => usage_error(e),
            };
            if let Some(steps) = steps {
                walk.steps = steps;
            }
            walk.cross_check = !no_clarabel;
            walk.progress = true;
            if let Err(e) = hil::check_configuration(&walk) {
                usage_error(e);
            }
            let mut link = HilConfig::new(elf.unwrap_or_else(hil::default_elf));
            link.qemu = qemu;
            ("hil", run_hil(&hil::HilSettings { walk, link }, &out))
        }
        Command::InitialCondition { json, gait, config } => {
            let file = load_configs(gait, config);
            return match print_initial_condition(&file, json) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("host-sim initial-condition: {e}");
                    ExitCode::FAILURE
                }
            };
        }
        Command::Poincare {
            out,
            gait,
            config,
            step,
        } => {
            let file = load_configs(gait, config);
            let settings = match WalkSettings::from_config(&file) {
                Ok(settings) => settings,
                Err(e) => usage_error(e),
            };
            ("poincare", run_poincare(&settings, step, &out))
        }
        Command::Model {
            export_urdf,
            config,
            urdf,
        } => {
            let file = with_urdf(load_configs(None, config), urdf.as_deref());
            let text = experiments::urdf::to_urdf(&file.biped_parameters(), &file.name);
            ("model", write_file(&export_urdf, &text))
        }
        Command::Config { print_default: _ } => {
            print!(
                "{}",
                Config::default().to_commented_toml(
                    "host-sim's compiled-in configuration (host-sim config --print-default).\n\
                     Every field is optional: a file passed to `walk --config` keeps these\n\
                     values for whatever it leaves out."
                )
            );
            return ExitCode::SUCCESS;
        }
        Command::Tune {
            out,
            base,
            trials,
            steps,
            seed,
            write_trial,
        } => {
            let base_config = match &base {
                Some(path) => match Config::load(path, &Config::thesis()) {
                    Ok(c) => c,
                    Err(e) => usage_error(e),
                },
                None => Config::thesis(),
            };
            let command = format!(
                "host-sim tune{} --trials {trials} --steps {steps} --seed {seed}",
                base.as_ref()
                    .map(|p| format!(" --base {}", p.display()))
                    .unwrap_or_default()
            );
            match write_trial {
                Some(index) => (
                    "tune",
                    write_tune_trial(&base_config, steps, seed, index, &command, &out),
                ),
                None => (
                    "tune",
                    run_tune(&base_config, trials, steps, seed, &command, &out),
                ),
            }
        }
        Command::Sweep {
            action: Some(SweepAction::Merge { out, parts }),
            ..
        } => ("sweep merge", run_sweep_merge(&parts, &out)),
        Command::Sweep {
            action: None,
            out,
            gait,
            config,
            runs,
            steps,
            seed,
            shard,
            torque_limit,
            conditions,
            controllers,
            unbounded_only,
        } => {
            let file = load_configs(gait, config);
            let mut base = match WalkSettings::from_config(&file) {
                Ok(settings) => settings,
                Err(e) => usage_error(e),
            };
            if let Some(steps) = steps {
                base.steps = steps;
            }
            let settings = sweep::SweepSettings {
                base,
                conditions: if conditions.is_empty() {
                    sweep::Condition::standard()
                } else {
                    conditions
                },
                runs,
                torque_limits: if unbounded_only {
                    vec![None]
                } else {
                    vec![None, Some(torque_limit)]
                },
                controllers: if controllers.is_empty() {
                    controller::walking::ControlMode::ALL.to_vec()
                } else {
                    controllers
                },
                seed,
                shard,
            };
            ("sweep", run_sweep(&settings, &out))
        }
        Command::Figures { out } => ("figures", figures(&out)),
        Command::FitGait(args) => {
            let settings = args.settings().unwrap_or_else(|e| usage_error(e));
            (
                "fit-gait",
                fit_gait::command(&settings, &args.out).map(|_| ()),
            )
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("host-sim {name}: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run_example(settings: &ExampleRunSettings, out: &Path, with_csv: bool) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let run = section_2_5::run(settings)?;
    let written = run.write(&dir, with_csv)?;
    println!("{}", run.summary);
    println!("wrote {} in {}", written.join(", "), dir.path().display());
    Ok(())
}

fn run_poincare(settings: &WalkSettings, step: f64, out: &Path) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let started = std::time::Instant::now();
    let summary = poincare::analyse(settings, step).map_err(|e| RunError::Analysis {
        what: "poincare",
        message: e.to_string(),
    })?;
    print!("{}", summary.report());
    println!("({:.1} s)", started.elapsed().as_secs_f64());
    let json = serde_json::to_string_pretty(&summary).unwrap_or_default();
    dir.write("summary.json", format!("{json}\n").as_bytes())?;
    println!("wrote summary.json in {}", dir.path().display());
    Ok(())
}

/// The compiled-in configuration with `gait`, then `config`, read over it; a bad file is a
/// usage error.
fn load_configs(gait: Option<PathBuf>, config: Option<PathBuf>) -> Config {
    let mut file = Config::default();
    for path in [gait, config].into_iter().flatten() {
        file = match Config::load(&path, &file) {
            Ok(loaded) => loaded,
            Err(e) => usage_error(e),
        };
    }
    file
}

/// `config` with its model and name replaced by the URDF's at `path`; a bad file is a usage error.
fn with_urdf(mut config: Config, path: Option<&Path>) -> Config {
    let Some(path) = path else { return config };
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) => usage_error(format!("--urdf {}: {e}", path.display())),
    };
    match experiments::urdf::from_urdf(&text, config.model.gravity) {
        Ok(robot) => {
            config.model = (&robot.parameters).into();
            config.name = robot.name;
            config
        }
        Err(e) => usage_error(format!("--urdf {}: {e}", path.display())),
    }
}

/// Writes one file atomically (its directory created if needed).
fn write_file(path: &Path, text: &str) -> Result<(), RunError> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let written = OutputDir::check(dir)?.write(&name, text.as_bytes())?;
    println!("wrote {}", written.display());
    Ok(())
}

fn print_initial_condition(file: &Config, json: bool) -> Result<(), RunError> {
    let (controller, model, _) = file.build()?;
    let model = controller::biped::BipedModel::new(model)?;
    let ic =
        controller::walking::initial::initial_condition(&model, &controller.gait).map_err(|e| {
            RunError::Parameter(controller::ParameterError {
                name: "gait",
                value: f64::NAN,
                requirement: if matches!(
                    e,
                    controller::walking::initial::InitialConditionError::Singular
                ) {
                    "a gait whose initial-condition equations are not singular"
                } else {
                    "a gait whose initial-condition equations have a solution near the thesis's q0"
                },
            })
        })?;
    let joints =
        |v: &controller::biped::Coordinates| -> Vec<f64> { v.iter().skip(3).copied().collect() };
    let (q0, qd0) = (joints(&ic.q), joints(&ic.qd));
    if json {
        println!("{}", serde_json::json!({ "q0": q0, "qdot0": qd0 }));
        return Ok(());
    }
    let thesis_q0 = [0.2707, 0.1569, -0.3525, 0.2056, 0.3370, -0.4675];
    let thesis_qd0 = [-0.7807, -0.1932, 0.2514, -0.2094, 0.2446, -1.3356];
    println!(
        "initial condition of {} by the thesis's procedure (section 5)",
        file.name
    );
    println!(
        "  Newton iterations {}, residual {:.1e}",
        ic.iterations, ic.residual
    );
    println!("  joint        q0 (this model)   q0 (thesis)   qdot0 (this model)   qdot0 (thesis)");
    let names = [
        "theta_sa",
        "theta_sk",
        "theta_sh",
        "theta_nsh",
        "theta_nsk",
        "theta_nsa",
    ];
    for i in 0..6 {
        println!(
            "  {:<10} {:>+15.4} {:>+13.4} {:>+20.4} {:>+16.4}",
            names[i], q0[i], thesis_q0[i], qd0[i], thesis_qd0[i]
        );
    }
    Ok(())
}

/// Walks `settings` into `out`, with `extra` added to its summary.
fn run_walk(
    settings: &WalkSettings,
    extra: serde_json::Map<String, serde_json::Value>,
    out: &Path,
) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let started = std::time::Instant::now();
    let mut run = walk::run(settings)?;
    run.summary.extra.extend(extra);
    let elapsed = started.elapsed().as_secs_f64();
    let written = run.write(&dir, true)?;
    let s = &run.summary;
    println!(
        "{} ({}): {} of {} steps in {:.3} s simulated ({elapsed:.1} s wall)",
        s.name, s.controller, s.steps_completed, s.steps_requested, s.duration_s
    );
    match &s.failure {
        Some(f) => println!("failure: {}", f["description"].as_str().unwrap_or("?")),
        None => println!("no failure: every physical check held on every tick and impact"),
    }
    println!("wrote {} in {}", written.join(", "), dir.path().display());
    Ok(())
}

fn run_hil(settings: &hil::HilSettings, out: &Path) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    link::install_interrupt_handler().map_err(|e| RunError::Hil(e.to_string()))?;
    let started = std::time::Instant::now();
    let run = hil::run(settings)?;
    let elapsed = started.elapsed().as_secs_f64();
    let written = run.walk.write(&dir, true)?;
    let (s, c) = (&run.walk.summary, &run.comparison);
    println!(
        "{} ({}) with the firmware in the loop: {} of {} steps in {:.3} s simulated ({elapsed:.1} s wall)",
        s.name, s.controller, s.steps_completed, s.steps_requested, s.duration_s
    );
    match &s.failure {
        Some(f) => println!("failure: {}", f["description"].as_str().unwrap_or("?")),
        None => println!("no failure: every physical check held on every tick and impact"),
    }
    println!(
        "{} ticks computed by the firmware, {} bit-identical to the host's; largest |u_firmware - u_host| = {:e} N·m; frames rejected by the firmware {}, replies rejected by the host {}",
        c.ticks,
        c.bit_identical_ticks,
        c.max_torque_deviation,
        c.frames_rejected,
        c.replies_rejected
    );
    print!("{}", hil::cost_table(c));
    println!("wrote {} in {}", written.join(", "), dir.path().display());
    if c.max_torque_deviation > hil::TORQUE_AGREEMENT || !c.max_torque_deviation.is_finite() {
        return Err(RunError::Hil(format!(
            "the firmware's torques differ from the host's by {:e} N·m (limit {:e})",
            c.max_torque_deviation,
            hil::TORQUE_AGREEMENT
        )));
    }
    Ok(())
}

fn write_tune_trial(
    base: &Config,
    steps: usize,
    seed: u64,
    index: usize,
    command: &str,
    out: &Path,
) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let config = tune::trial_config(base, &tune::SearchSpace::default(), steps, seed, index)?;
    let header = format!("Trial {index} of: {command}");
    let name = format!("trial_{index}.toml");
    dir.write(&name, config.to_commented_toml(&header).as_bytes())?;
    println!("wrote {name} in {}", dir.path().display());
    Ok(())
}

fn run_tune(
    base: &Config,
    trials: usize,
    steps: usize,
    seed: u64,
    command: &str,
    out: &Path,
) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let started = std::time::Instant::now();
    let search = tune::run(
        base,
        &tune::SearchSpace::default(),
        trials,
        steps,
        seed,
        true,
    )?;
    let elapsed = started.elapsed().as_secs_f64();
    dir.write("trials.csv", search.csv().as_bytes())?;
    for t in search.trials.iter().take(5) {
        println!(
            "trial {:>5}: {:>3} steps, {:7.3} s, {}",
            t.index, t.steps, t.time, t.failure
        );
    }
    if let Some(best) = search.trials.first() {
        let mut config = best.config.clone();
        config.name = format!("{}-retuned", base.name);
        config.simulation.steps = base.simulation.steps;
        let header = format!(
            "Rung 2: {}'s gait with its barrier parameters and boundary functions retuned.\n\
             Written by: {command}\n\
             Best of {trials} trials (trial {}): {} of {steps} steps, {:.3} s, failure: {}.\n\
             Search time {elapsed:.0} s on this machine.",
            base.name, best.index, best.steps, best.time, best.failure
        );
        dir.write("best.toml", config.to_commented_toml(&header).as_bytes())?;
    }
    println!(
        "{trials} trials in {elapsed:.1} s; wrote best.toml, trials.csv in {}",
        dir.path().display()
    );
    Ok(())
}

fn run_sweep(settings: &sweep::SweepSettings, out: &Path) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let started = std::time::Instant::now();
    let (ran, total) = sweep::run(settings, &dir, true)?;
    println!(
        "{ran} runs now ({} already done) of this shard's {total} in {:.1} s; wrote {}, table.csv, table.svg in {}",
        total - ran,
        started.elapsed().as_secs_f64(),
        sweep::RUNS_FILE,
        dir.path().display()
    );
    Ok(())
}

fn run_sweep_merge(parts: &[PathBuf], out: &Path) -> Result<(), RunError> {
    let dir = OutputDir::check(out)?;
    let runs = sweep::merge(parts, &dir)?;
    println!(
        "{runs} runs from {} parts; wrote {}, table.csv, table.svg in {}",
        parts.len(),
        sweep::RUNS_FILE,
        dir.path().display()
    );
    Ok(())
}

/// The committed figures, each from the command a user would type: `example`,
/// `example --no-cbf`, `example --gamma 10` (into `gamma10/`).
fn figures(out: &Path) -> Result<(), RunError> {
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
    run_example(&base, out, false)?;
    run_example(&no_cbf, out, false)?;
    run_example(&gamma10, &out.join("gamma10"), false)?;
    // The walks, each from the command a user would type (`walk --config FILE [--no-cbf]`).
    let walks: [(&str, Option<&str>); 4] = [
        ("refit", None),
        ("thesis", Some("gaits/thesis.toml")),
        ("thesis_retuned", Some("configs/thesis_retuned.toml")),
        (
            "thesis_geometry_retuned",
            Some("configs/thesis_geometry_retuned.toml"),
        ),
    ];
    for (name, file) in walks {
        let config = load_configs(None, file.map(PathBuf::from));
        for barriers in [true, false] {
            let mut settings = WalkSettings::from_config(&config)?;
            if !barriers {
                settings = settings.without_barriers();
            }
            let dir = out.join("walk").join(&settings.name);
            let dir = OutputDir::check(&dir)?;
            let run = walk::run(&settings)?;
            let written = run.write(&dir, false)?;
            println!(
                "{name}: {} of {} steps; wrote {} in {}",
                run.summary.steps_completed,
                run.summary.steps_requested,
                written.join(", "),
                dir.path().display()
            );
        }
    }
    // Fig. 5.4 wants a walk that starts away from the limit cycle: the main job's with the
    // stance knee's initial rate 0.1 rad/s off (the limit-cycle test's perturbation).
    let mut off_cycle = WalkSettings::main_job();
    off_cycle.name = "refit-off-cycle".into();
    let model = controller::biped::BipedModel::new(off_cycle.model)?;
    let start = controller::walking::initial::initial_condition(&model, &off_cycle.controller.gait)
        .map_err(|e| RunError::Analysis {
            what: "initial condition",
            message: e.to_string(),
        })?;
    let mut qd = start.qd;
    qd[controller::biped::index::SK] += 0.1;
    off_cycle.start = Some(controller::biped::BipedState { q: start.q, qd });
    let dir = OutputDir::check(&out.join("walk").join(&off_cycle.name))?;
    let run = walk::run(&off_cycle)?;
    let written = run.write(&dir, false)?;
    println!(
        "refit, off the cycle: {} of {} steps; wrote {} in {}",
        run.summary.steps_completed,
        run.summary.steps_requested,
        written.join(", "),
        dir.path().display()
    );
    // The refit's outputs beside the human curves it was fitted to.
    let gait = controller::walking::Gait::REFIT;
    let figure = experiments::runs::fit_gait::report::output_figure(&gait, gait.step_time)?;
    let dir = OutputDir::check(&out.join("fit"))?;
    dir.write("outputs_human_vs_refit.svg", figure.as_bytes())?;
    println!(
        "wrote outputs_human_vs_refit.svg in {}",
        dir.path().display()
    );
    Ok(())
}
