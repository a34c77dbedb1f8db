//! `fit-gait`: refit the gait to this model; its options, each range-checked as it is
//! parsed (the search takes minutes), turned into the library's [`FitGaitSettings`].

use std::path::PathBuf;

use experiments::config::Config;
use experiments::error::RunError;
use experiments::runs::fit_gait::FitGaitSettings;
use experiments::runs::fit_gait::constraints::Limits;
use experiments::runs::fit_gait::optimise::SearchSettings;
use experiments::runs::fit_gait::{self, FitError};

use crate::args::{self, number_in, number_within};
use crate::error::{CliError, UsageError};

/// The `fit-gait` subcommand's options (every value checked by its parser or by
/// [`FitGaitSettings::validate`] before anything runs).
#[derive(Clone, Debug, clap::Args)]
pub struct FitGaitArgs {
    /// The configuration file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Seed of the multistart, in 0..=18446744073709551615.
    #[arg(long, default_value_t = 7, value_parser = args::seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// A configuration whose gait starts the fit and whose model, contact rows and
    /// simulation are kept (default: the compiled-in one with the fit's template gait).
    #[arg(long, value_name = "FILE")]
    pub base: Option<PathBuf>,
    /// Starts of the first stage, in 1..=1000 (start 0 is the base gait itself).
    #[arg(long, value_name = "COUNT", default_value_t = 4, value_parser = |v: &str| args::count(v, 1000))]
    pub starts: usize,
    /// Most objective evaluations of one SLSQP run, in 1..=1000000.
    #[arg(long, value_name = "COUNT", default_value_t = 800, value_parser = |v: &str| args::count(v, 1_000_000))]
    pub max_evals: usize,
    /// Perturbation of starts 1…, in units of each variable's scale, in [0, 10].
    #[arg(long, default_value_t = 0.5, value_parser = |v: &str| number_within(v, 0.0, 10.0, ""), allow_negative_numbers = true)]
    pub spread: f64,
    /// Torque bound of each continuation stage, N·m, each in (0, 1000] (the last is the fit's).
    #[arg(long, value_name = "N·m,…", value_delimiter = ',', default_values_t = [70.0, 60.0, 50.0, 42.0, 36.0, 32.0, 30.0], value_parser = args::torque)]
    pub torque_path: Vec<f64>,
    /// Each stage's robustness thresholds, as a fraction of the way from the first fit's
    /// (0) to the ones below (1); stages continue the shorter of this and --torque-path
    /// with its last value, and the last stage has the thresholds below. Each in [0, 1].
    #[arg(long, value_name = "F,…", value_delimiter = ',', default_values_t = SearchSettings::default().robust_path, value_parser = args::fraction)]
    pub robust_path: Vec<f64>,
    /// A definite touchdown: ḣ_R ≤ −this at the guard, m/s, in [0, 5].
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.touchdown_rate, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 5.0, " m/s"))]
    pub touchdown_rate: f64,
    /// The touchdown limits hold for a touchdown up to this long before the guard, s, in
    /// [0, 0.2].
    #[arg(long, value_name = "S", default_value_t = Limits::DEFAULT.early_window, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.2, " s"))]
    pub early_window: f64,
    /// The touchdown limits hold for a landing anywhere within this height above or below
    /// the nominal ground (the sole descending through it, or carrying on past the guard
    /// with the stance foot's limits holding), m, in [0, 0.05].
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.landing_band, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.05, " m"))]
    pub landing_band: f64,
    /// With --landing-band: check the step up's edge also where the step after the
    /// earliest landing puts it (that step shorter, the trailing toe nearer the edge).
    #[arg(long)]
    pub band_after_early_landing: bool,
    /// The old stance heel and toe rise at least this fast just after the impact, m/s, in
    /// [−5, 5].
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.liftoff_rate, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, -5.0, 5.0, " m/s"))]
    pub liftoff_rate: f64,
    /// How long the pre-impact torques (relabelled) act after the impact, s, in [0, 0.05].
    #[arg(long, value_name = "S", default_value_t = Limits::DEFAULT.stale_time, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.05, " s"))]
    pub stale_time: f64,
    /// The old stance heel and toe still rise at least this fast after --stale-time of the
    /// pre-impact torques, m/s, in [−5, 5].
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.stale_liftoff_rate, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, -5.0, 5.0, " m/s"))]
    pub stale_liftoff_rate: f64,
    /// Centre of pressure of the new stance foot under the pre-impact torques just after
    /// the impact at least this far from heel and toe, m, in [−0.2, 0.1] (negative: it may
    /// leave the sole by that much).
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.stale_cop_margin, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, -0.2, 0.1, " m"))]
    pub stale_cop_margin: f64,
    /// … and its |F^fx| ≤ this · F^fz, in [0, 10].
    #[arg(long, value_name = "RATIO", default_value_t = Limits::DEFAULT.stale_friction, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 10.0, ""))]
    pub stale_friction: f64,
    /// The stance ankle's |u| ≤ --unload-ankle over this last part of the step before the
    /// guard, s, in [0, 0.2] (0: not asked). With a tick of delay or motors that lag, the
    /// pre-impact ankle torque acts on the trailing foot after the impact.
    #[arg(long, value_name = "S", default_value_t = Limits::DEFAULT.unload_window, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.2, " s"))]
    pub unload_window: f64,
    /// See --unload-window, N·m, in [0, 1000].
    #[arg(long, value_name = "N·M", default_value_t = Limits::DEFAULT.unload_torque, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 1000.0, " N·m"))]
    pub unload_ankle: f64,
    /// Smallest normal impulse of the impact, N·s, in [0, 100].
    #[arg(long, value_name = "N·S", default_value_t = Limits::DEFAULT.min_normal_impulse, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 100.0, " N·s"))]
    pub min_normal_impulse: f64,
    /// |Λx| ≤ this · Λz for the impact impulse (the plant's μ is 0.8), in (0, 2].
    #[arg(long, value_name = "RATIO", default_value_t = Limits::DEFAULT.impact_friction, allow_negative_numbers = true, value_parser = |v: &str| number_in(v, 0.0, 2.0, ""))]
    pub impact_friction: f64,
    /// Centre of pressure at least this far from the heel, m, in [0, 0.1] (with
    /// --cop-margin-toe, less than the sole's length).
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.cop_margin_heel, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.1, " m"))]
    pub cop_margin_heel: f64,
    /// Centre of pressure at least this far from the toe, m, in [0, 0.1].
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.cop_margin_toe, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.1, " m"))]
    pub cop_margin_toe: f64,
    /// Swing clearance envelope min(c, v t + a t², r (T − t)): the mid-step c, m, in
    /// [0, 0.2].
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.clearance, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 0.2, " m"))]
    pub clearance: f64,
    /// The envelope's v, m/s, in [0, 5].
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.clearance_lift, allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.0, 5.0, " m/s"))]
    pub clearance_lift: f64,
    /// The envelope's a, m/s², in (0, 100].
    #[arg(long, value_name = "M/S²", default_value_t = Limits::DEFAULT.clearance_accel, allow_negative_numbers = true, value_parser = |v: &str| number_in(v, 0.0, 100.0, " m/s²"))]
    pub clearance_accel: f64,
    /// The envelope's r, m/s, in (0, 5].
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.clearance_rate, allow_negative_numbers = true, value_parser = |v: &str| number_in(v, 0.0, 5.0, " m/s"))]
    pub clearance_rate: f64,
    /// Hold the step's mean forward speed (step length / step duration) within 1 mm/s of
    /// this, m/s, in [0.05, 0.5] (default: no speed asked). The gait is named after the
    /// output file's stem.
    #[arg(long, value_name = "M/S", allow_negative_numbers = true, value_parser = |v: &str| number_within(v, 0.05, 0.5, " m/s"))]
    pub speed: Option<f64>,
}

impl FitGaitArgs {
    /// The settings these options describe, validated (a bad base file or value is an
    /// error that names it), with the full command line recorded for the header.
    pub fn settings(&self) -> Result<FitGaitSettings, CliError> {
        let base = match &self.base {
            Some(path) => {
                Config::load(path, &FitGaitSettings::default_base()).map_err(UsageError::Config)?
            }
            None => FitGaitSettings::default_base(),
        };
        let mut settings = FitGaitSettings::new(base);
        settings.search.seed = self.seed;
        settings.search.starts = self.starts;
        settings.search.max_evals = self.max_evals;
        settings.search.spread = self.spread;
        settings.search.torque_path.clone_from(&self.torque_path);
        settings.search.robust_path.clone_from(&self.robust_path);
        let l = &mut settings.limits;
        l.touchdown_rate = self.touchdown_rate;
        l.early_window = self.early_window;
        l.landing_band = self.landing_band;
        l.band_after_early_landing = self.band_after_early_landing;
        l.liftoff_rate = self.liftoff_rate;
        l.stale_time = self.stale_time;
        l.stale_liftoff_rate = self.stale_liftoff_rate;
        l.stale_cop_margin = self.stale_cop_margin;
        l.stale_friction = self.stale_friction;
        l.unload_window = self.unload_window;
        l.unload_torque = self.unload_ankle;
        l.min_normal_impulse = self.min_normal_impulse;
        l.impact_friction = self.impact_friction;
        l.cop_margin_heel = self.cop_margin_heel;
        l.cop_margin_toe = self.cop_margin_toe;
        l.clearance = self.clearance;
        l.clearance_lift = self.clearance_lift;
        l.clearance_accel = self.clearance_accel;
        l.clearance_rate = self.clearance_rate;
        if let Some(v) = self.speed {
            l.speed = Some(v);
            settings.search.speed = [v, 1.1 * v];
            if let Some(stem) = self.out.file_stem() {
                settings.name = stem.to_string_lossy().into_owned();
            }
        }
        settings.validate().map_err(RunError::from)?;
        settings.command = settings.command_line(&self.out, self.base.as_deref());
        Ok(settings)
    }
}

/// Runs the fit.
pub fn run(args: &FitGaitArgs) -> Result<(), CliError> {
    let settings = args.settings()?;
    let (fit, written) = fit_gait::fit_into(&settings, &args.out)?;
    println!("{}", fit.summary());
    println!("wrote {}", written.display());
    if fit.verified() {
        Ok(())
    } else {
        Err(RunError::from(FitError::NotVerified {
            target: args.out.clone(),
            written,
        })
        .into())
    }
}
