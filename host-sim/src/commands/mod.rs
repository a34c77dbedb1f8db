//! One file per command: its arguments (a clap `Args` struct), its `run`, and what it
//! prints. The runs themselves are the `experiments` library's.

use clap::Subcommand;
use controller::biped::{BipedModel, BipedParameters};
use controller::walking::WalkingParameters;
use experiments::error::RunError;
use experiments::runs::walk::WalkSettings;

use crate::args::ConfigArgs;
use crate::error::{CliError, UsageError};

pub mod config;
pub mod day;
pub mod estimators;
pub mod example;
pub mod figures;
pub mod fit_gait;
pub mod hil;
pub mod initial_condition;
pub mod model;
pub mod mujoco_figures;
pub mod poincare;
pub mod serve;
pub mod serve_standing;
pub mod serve_start;
pub mod stand;
pub mod start;
pub mod stop;
pub mod sweep;
pub mod tune;
pub mod walk;

/// The commands.
#[derive(Subcommand)]
pub enum Command {
    /// Simulate the thesis's section 2.5 example (CLF tracking 0.5 sin t, CBFs keeping
    /// |x1| <= 0.4) at a fixed control rate; write the CSV, the panels of Fig. 2.1 as SVG
    /// and a summary into DIR. Every QP is also solved by Clarabel.
    Example(example::ExampleArgs),
    /// Stand: the standing CLF-QP (both feet's wrenches, the posture's RES-CLF) holds the
    /// default posture (the gait's double support, the centre of mass over the middle of the
    /// feet) in the plant from rest, optionally pushed on the torso; every QP is also solved
    /// by Clarabel. Writes summary.json and standing_cop.svg into DIR. Exit code 3 when the
    /// robot does not stand (a foot lifts off, rolls, tips or slips; the files are written).
    Stand(stand::StandArgs),
    /// Stop: walk N steps of the shipped gait on the plant's state, land the last in double
    /// support (the plant's six-constraint landing, both impulses checked), hand over to the
    /// standing CLF-QP tracking a minimum-jerk posture trajectory to the balanced posture on
    /// those feet, and stand. Every QP is also solved by Clarabel. Writes summary.json,
    /// stop_cop.svg and stop_hip.svg into DIR. Exit code 3 when a check fails (the files are
    /// written; if the landing is the failure, the summary also measures the standing half
    /// from the state that landing would leave).
    Stop(stop::StopArgs),
    /// Start: gait initiation. Stand at rest in the default posture, then move the posture
    /// along a minimum-jerk trajectory to the gait's first configuration and rates while the
    /// rear foot is unloaded to zero; once the plant lets it lift off, the walking CLF-CBF-QP
    /// walks N steps. Every QP is also solved by Clarabel. Writes summary.json,
    /// start_cop.svg and start_steps.svg into DIR. Exit code 3 when a check fails (the files
    /// are written).
    Start(start::StartArgs),
    /// Day: a walking robot's day on the plant's state — stand 2 s, start (into the first
    /// gait of the schedule), walk the speed schedule (by default 10 steps at 0.10 m/s, 10 at
    /// 0.32, 10 at 0.08, switching one neighbouring gait a step), stop in double support,
    /// stand 2 s. Every QP is also solved by Clarabel. Writes summary.json (each phase's
    /// duration, speed and worst margins), day_speed.svg, day_cop.svg, day_modes.svg and
    /// day_animation.svg into DIR. Exit code 3 when a check fails (the files are written).
    Day(day::DayArgs),
    /// Walk the AMBER2 stand-in with the CLF-CBF-QP (4.37) from the gait's initial
    /// condition: write summary.json, walk.csv and the figures into DIR. Every QP is also
    /// solved by Clarabel. Exit code 3 when the robot falls (the files are written).
    Walk(walk::WalkArgs),
    /// The walk as a limit cycle: the fixed point of the step-to-step map of the closed loop
    /// `walk` runs (Newton's method on a finite-difference Jacobian), its eigenvalues (with
    /// the halving study that chose the difference step) beside the thesis's 0.4432, and the
    /// periodic gait's figures; writes DIR/summary.json.
    Poincare(poincare::PoincareArgs),
    /// The model for other tools: `--export-urdf FILE` writes the configuration's biped as
    /// URDF (stance foot as the base link; Pinocchio, RViz), `--export-mjcf FILE` as MJCF
    /// for MuJoCo (torso as the root), and `--query` answers the MuJoCo harness's JSON
    /// requests (D and H at a state, encoder counts, the walk's start) line by line.
    Model(model::ModelArgs),
    /// The robot loop behind the firmware's frame server on standard input and output: the
    /// same COBS sensor frames in and reply frames out as the firmware's UART, computed by
    /// the host's build of the same code (mujoco/walk.py drives MuJoCo's robot through it).
    /// Ends when standard input does.
    Serve(serve::ServeArgs),
    /// The stop's standing half (`stop`'s takeover, minimum-jerk posture trajectory and
    /// standing CLF-QP) on states read from standard input, one JSON line each
    /// (`{"t", "q", "qd"}`, the landing foot the stance foot), each answered with the torques
    /// on one line: mujoco/stop.py hands MuJoCo's robot to it at the stopping landing. Ends
    /// when standard input does.
    /// The start's double-support half (`start`'s standing, ready posture and initiation with
    /// the rear foot unloading, to the handover) on states read from standard input, one JSON
    /// line each (`{"t": s, "q": [9], "qd": [9]}`, the front foot the stance foot), after a
    /// first line giving the state to start from (`{"initial": {"q", "qd"}}`); each answered
    /// on one line (`{"torques": [6], "status", "handover", "stance_wrench", "held_wrench"}`,
    /// `handover` true on the tick after which the walking controller takes over): what
    /// mujoco/day.py runs MuJoCo's robot on before handing it to the robot loop.
    ServeStart(serve_start::ServeStartArgs),
    ServeStanding(serve_standing::ServeStandingArgs),
    /// The MuJoCo walk's figures from the directory `mujoco/walk.py` wrote (its walk.csv and
    /// summary.json), written beside them: the joint angles, the motor torques, the contact
    /// (each sole's normal force, the centre of pressure against the sole's ends, the ground's
    /// force beside the QP's) and the steps (swing clearance, foot slip, double support per
    /// landing). walk.py runs it at the end of every run.
    MujocoFigures(mujoco_figures::MujocoFiguresArgs),
    /// The walk with the firmware in the loop: the host integrates the plant, the firmware in
    /// QEMU (mps2-an500, Cortex-M7, -icount shift=0) computes every tick's torques over the
    /// serial link, and the host's own controller runs beside it on the same states. Writes
    /// what `walk` writes, plus the comparison and the firmware's instructions per part;
    /// exit code 1 if any torque differs from the host's by more than 1e-9 N·m. Needs
    /// qemu-system-arm and the firmware ELF, built first from the repository root with
    /// (cd firmware && scripts/cargo build --release). The firmware runs its compiled-in
    /// configuration, so --gait/--config/--urdf may change only the simulation.
    Hil(hil::HilArgs),
    /// Rung 2 of the walk: keep a configuration's gait and search its barrier parameters and
    /// boundary functions (seeded random search, parallel over the cores, each trial a full
    /// walk); write DIR/best.toml (runnable with `walk --config`) and DIR/trials.csv.
    Tune(tune::TuneArgs),
    /// The robustness sweep: seeded Monte Carlo walks under model error, encoder
    /// quantisation and noise, delay (unknown to the controller, and told to it), pushes on
    /// the torso and ground steps, each with and without a torque bound, with the CLF-CBF-QP
    /// and the CLF-QP on the same draws; parallel over the cores, appended to DIR/runs.jsonl
    /// as runs finish (run it again with the same settings to resume), shardable; writes
    /// DIR/table.csv and DIR/table.svg. `sweep merge` combines shards.
    #[command(args_conflicts_with_subcommands = true)]
    Sweep(sweep::SweepArgs),
    /// Refit the gait (v_hip and the α of the four fitted outputs) to the model near the
    /// human curves (SLSQP: periodic, centre of pressure, friction, clearance, knees, torque
    /// bound), choose f_l, f_u, the CBF gains, V_max, ε and p for it, walk it with and
    /// without CBFs, and write the configuration to FILE (its header says how it was made
    /// and every final margin). A fit that does not verify is written to FILE.failed and
    /// FILE is left as it was (exit code 1).
    FitGait(fit_gait::FitGaitArgs),
    /// The initial condition by the thesis's procedure (section 5): q0 with the
    /// relative-degree-two outputs at their desired values at τ = 0 after the impact, the
    /// swing foot flat on the ground, and q̇0 = Y⁻¹[v_hip; 0]; printed beside the thesis's.
    InitialCondition(initial_condition::InitialConditionArgs),
    /// Print the compiled-in configuration as a commented TOML file to edit and pass back
    /// with `walk --config`.
    Config(config::ConfigCommandArgs),
    /// The robot loop's rate estimators (finite difference, α–β, model-based) on the main
    /// job's walk with 1024-, 4096- and 16384-count encoders and 0 or 1 mrad of angle noise:
    /// each walk's rate error against the plant and its outcome, into DIR/table.csv.
    Estimators(estimators::EstimatorsArgs),
    /// Regenerate every figure committed under docs/figures (the section 2.5 runs with
    /// γ = 1, without barriers, and with γ = 10; the walks of the refit gait, of the
    /// thesis's configuration and of rung 2, each with and without CBFs; the standing runs,
    /// at rest and pushed ±4 N·s, with and without a 30 N·m bound), summaries included, into
    /// DIR.
    Figures(figures::FiguresArgs),
}

impl Command {
    /// The command's name as typed.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Example(_) => "example",
            Self::Walk(_) => "walk",
            Self::Stand(_) => "stand",
            Self::Stop(_) => "stop",
            Self::Start(_) => "start",
            Self::Day(_) => "day",
            Self::Poincare(_) => "poincare",
            Self::Model(_) => "model",
            Self::Serve(_) => "serve",
            Self::ServeStanding(_) => "serve-standing",
            Self::ServeStart(_) => "serve-start",
            Self::MujocoFigures(_) => "mujoco-figures",
            Self::Hil(_) => "hil",
            Self::Tune(_) => "tune",
            Self::Sweep(_) => "sweep",
            Self::FitGait(_) => "fit-gait",
            Self::InitialCondition(_) => "initial-condition",
            Self::Config(_) => "config",
            Self::Estimators(_) => "estimators",
            Self::Figures(_) => "figures",
        }
    }

    /// Runs it.
    pub fn run(self) -> Result<(), CliError> {
        match self {
            Self::Example(args) => example::run(&args),
            Self::Walk(args) => walk::run(&args),
            Self::Stand(args) => stand::run(&args),
            Self::Stop(args) => stop::run(&args),
            Self::Start(args) => start::run(&args),
            Self::Day(args) => day::run(&args),
            Self::Poincare(args) => poincare::run(&args),
            Self::Model(args) => model::run(&args),
            Self::Serve(args) => serve::run(&args),
            Self::ServeStanding(args) => serve_standing::run(&args),
            Self::ServeStart(args) => serve_start::run(&args),
            Self::MujocoFigures(args) => mujoco_figures::run(&args),
            Self::Hil(args) => hil::run(&args),
            Self::Tune(args) => tune::run(&args),
            Self::Sweep(args) => sweep::run(&args),
            Self::FitGait(args) => fit_gait::run(&args),
            Self::InitialCondition(args) => initial_condition::run(&args),
            Self::Config(args) => config::run(&args),
            Self::Estimators(args) => estimators::run(&args),
            Self::Figures(args) => figures::run(&args),
        }
    }
}

/// The walk `files` describe, checked: a configuration the controller cannot be built for
/// is a usage error, found before anything runs.
pub fn walk_settings(files: &ConfigArgs) -> Result<WalkSettings, CliError> {
    let (config, provenance) = files.load()?;
    let settings = WalkSettings::from_config(&config, provenance).map_err(RunError::from)?;
    settings.check().map_err(|e| {
        CliError::Usage(UsageError::Option {
            option: "--gait/--config/--urdf",
            source: e,
        })
    })?;
    Ok(settings)
}

/// The model and walking controller of a gait file for the runs that walk one gait (`start`,
/// `stop`): the file's, or the default model and `None` (the run's own default, the shipped
/// gait) without one.
pub fn gait_model(
    gait: Option<&std::path::Path>,
) -> Result<(BipedModel, Option<WalkingParameters>), CliError> {
    let Some(path) = gait else {
        let model = BipedModel::new(BipedParameters::default()).map_err(RunError::from)?;
        return Ok((model, None));
    };
    let files = ConfigArgs {
        gait: Some(path.to_owned()),
        config: None,
        urdf: None,
    };
    let walk = walk_settings(&files)?;
    let model = BipedModel::new(walk.model).map_err(RunError::from)?;
    Ok((model, Some(walk.controller)))
}

/// "wrote a, b, c in DIR".
pub fn wrote(files: &[String], dir: &std::path::Path) {
    println!("wrote {} in {}", files.join(", "), dir.display());
}

/// `n thing` or `n things`.
#[must_use]
pub fn plural(n: usize, thing: &str) -> String {
    if n == 1 {
        format!("{n} {thing}")
    } else {
        format!("{n} {thing}s")
    }
}
