//! The `fit-gait` command's options, turned into the library's [`FitGaitSettings`].

use std::path::PathBuf;

use experiments::config::Config;
use experiments::runs::fit_gait::FitGaitSettings;
use experiments::runs::fit_gait::constraints::Limits;
use experiments::runs::fit_gait::optimise::SearchSettings;

use crate::cli;

/// The `fit-gait` subcommand's options (every value checked by [`crate::cli`]'s parsers or
/// [`FitGaitSettings::validate`] before anything runs).
#[derive(Clone, Debug, clap::Args)]
pub struct FitGaitArgs {
    /// The configuration file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Seed of the multistart.
    #[arg(long, default_value_t = 7)]
    pub seed: u64,
    /// A configuration whose gait starts the fit and whose model, contact rows and
    /// simulation are kept (default: the compiled-in one with the fit's template gait).
    #[arg(long, value_name = "FILE")]
    pub base: Option<PathBuf>,
    /// Starts of the first stage, in 1..=1000 (start 0 is the base gait itself).
    #[arg(long, value_name = "COUNT", default_value_t = 4, value_parser = |v: &str| cli::count(v, 1000))]
    pub starts: usize,
    /// Most objective evaluations of one SLSQP run, in 1..=1000000.
    #[arg(long, value_name = "COUNT", default_value_t = 800, value_parser = |v: &str| cli::count(v, 1_000_000))]
    pub max_evals: usize,
    /// Perturbation of starts 1…, in units of each variable's scale.
    #[arg(long, default_value_t = 0.5)]
    pub spread: f64,
    /// Torque bound of each continuation stage, N·m (the last is the fit's).
    #[arg(long, value_name = "N·m,…", value_delimiter = ',', default_values_t = [70.0, 60.0, 50.0, 42.0, 36.0, 32.0, 30.0])]
    pub torque_path: Vec<f64>,
    /// Each stage's robustness thresholds, as a fraction of the way from the first fit's
    /// (0) to the ones below (1); stages continue the shorter of this and --torque-path
    /// with its last value, and the last stage has the thresholds below.
    #[arg(long, value_name = "F,…", value_delimiter = ',', default_values_t = SearchSettings::default().robust_path)]
    pub robust_path: Vec<f64>,
    /// A definite touchdown: ḣ_R ≤ −this at the guard, m/s.
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.touchdown_rate, allow_negative_numbers = true)]
    pub touchdown_rate: f64,
    /// The touchdown limits hold for a touchdown up to this long before the guard, s.
    #[arg(long, value_name = "S", default_value_t = Limits::DEFAULT.early_window)]
    pub early_window: f64,
    /// The old stance heel and toe rise at least this fast just after the impact, m/s.
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.liftoff_rate, allow_negative_numbers = true)]
    pub liftoff_rate: f64,
    /// How long the pre-impact torques (relabelled) act after the impact, s.
    #[arg(long, value_name = "S", default_value_t = Limits::DEFAULT.stale_time)]
    pub stale_time: f64,
    /// The old stance heel and toe still rise at least this fast after --stale-time of the
    /// pre-impact torques, m/s.
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.stale_liftoff_rate, allow_negative_numbers = true)]
    pub stale_liftoff_rate: f64,
    /// Centre of pressure of the new stance foot under the pre-impact torques just after
    /// the impact at least this far from heel and toe, m.
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.stale_cop_margin, allow_negative_numbers = true)]
    pub stale_cop_margin: f64,
    /// … and its |F^fx| ≤ this · F^fz.
    #[arg(long, value_name = "RATIO", default_value_t = Limits::DEFAULT.stale_friction)]
    pub stale_friction: f64,
    /// Smallest normal impulse of the impact, N·s.
    #[arg(long, value_name = "N·S", default_value_t = Limits::DEFAULT.min_normal_impulse)]
    pub min_normal_impulse: f64,
    /// |Λx| ≤ this · Λz for the impact impulse (the plant's μ is 0.8).
    #[arg(long, value_name = "RATIO", default_value_t = Limits::DEFAULT.impact_friction)]
    pub impact_friction: f64,
    /// Centre of pressure at least this far from the heel, m.
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.cop_margin_heel)]
    pub cop_margin_heel: f64,
    /// Centre of pressure at least this far from the toe, m.
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.cop_margin_toe)]
    pub cop_margin_toe: f64,
    /// Swing clearance envelope min(c, v t + a t², r (T − t)): the mid-step c, m.
    #[arg(long, value_name = "M", default_value_t = Limits::DEFAULT.clearance)]
    pub clearance: f64,
    /// The envelope's v, m/s.
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.clearance_lift)]
    pub clearance_lift: f64,
    /// The envelope's a, m/s².
    #[arg(long, value_name = "M/S²", default_value_t = Limits::DEFAULT.clearance_accel)]
    pub clearance_accel: f64,
    /// The envelope's r, m/s.
    #[arg(long, value_name = "M/S", default_value_t = Limits::DEFAULT.clearance_rate)]
    pub clearance_rate: f64,
}

impl FitGaitArgs {
    /// The settings these options describe, validated (a bad base file or value is an
    /// error that names it), with the full command line recorded for the header.
    pub fn settings(&self) -> Result<FitGaitSettings, Box<dyn std::error::Error>> {
        let base = match &self.base {
            Some(path) => Config::load(path, &FitGaitSettings::default_base())?,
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
        l.liftoff_rate = self.liftoff_rate;
        l.stale_time = self.stale_time;
        l.stale_liftoff_rate = self.stale_liftoff_rate;
        l.stale_cop_margin = self.stale_cop_margin;
        l.stale_friction = self.stale_friction;
        l.min_normal_impulse = self.min_normal_impulse;
        l.impact_friction = self.impact_friction;
        l.cop_margin_heel = self.cop_margin_heel;
        l.cop_margin_toe = self.cop_margin_toe;
        l.clearance = self.clearance;
        l.clearance_lift = self.clearance_lift;
        l.clearance_accel = self.clearance_accel;
        l.clearance_rate = self.clearance_rate;
        settings.validate()?;
        settings.command = settings.command_line(&self.out, self.base.as_deref());
        Ok(settings)
    }
}
