//! `host-sim fit-gait`: refit the human-inspired gait (v_hip and the α of the four fitted
//! outputs) to the model, and choose the controller's parameters that go with it, so that
//! the CLF-CBF-QP walks (the README, "Why the thesis's gait does not walk here").
//!
//! # The problem
//!
//! Minimise the least-squares distance to the human output curves (the human-fit α of
//! docs/conventions.md sampled over the nominal step, phase-normalised; [`constraints`]
//! states J) over
//! x = (v_hip, α_sk, α_nsk, α_nsl, α_tor, τ_g, p*) ∈ R²³, subject to, on the
//! perfect-tracking step from start hip position p* whose path ends at τ_g ([`motion`]):
//!
//! - periodic through the impact: the swing foot on the ground at both ends, the outputs
//!   after the impact and relabelling within tolerance bands of their desired values and
//!   rates (partial hybrid zero dynamics), the hip velocity after the impact within
//!   [0.85, 1.02] v_hip (consistent with the transient the step's timing assumes), and the
//!   next step starting where this one did;
//! - the step-to-step map contracting, |dP/dp| ≤ 0.5, and a definite touchdown,
//!   ḣ_R ≤ −0.1 m/s at the guard (`--touchdown-rate`);
//! - the centre of pressure on the sole, 2 cm from the heel and 1 cm from the toe, all
//!   along the step; friction |F^fx| ≤ 0.6 F^fz (the plant's μ is 0.8) in single support,
//!   |Λx| ≤ 0.55 Λz for the impact impulse (`--impact-friction`), whose normal part
//!   Λz ≥ 0.1 N·s; the impulsive centre of pressure on the sole; the old stance foot
//!   lifting after the impact, also after a tick of the pre-impact torques (what the
//!   motors apply with a tick of delay; as loose as the first fit allowed: see
//!   docs/robust_refit.md);
//! - the swing heel and toe above the ground (an envelope rising from lift-off, 2 cm
//!   mid-step (`--clearance`), falling to the guard) until the guard; the knees in
//!   [0.02, 2.38] rad; hip and torso heights;
//! - |u_j| ≤ the torque bound, 30 N·m (the stand-in's published bound), reached by
//!   continuation from 70 N·m, then the robustness thresholds reached by continuation
//!   from the first fit's (`--robust-path`).
//!
//! The robustness thresholds' defaults were chosen by the search of docs/robust_refit.md
//! (`scripts/robust-refit-search`), against the robustness sweep.
//!
//! # A commanded speed (`--speed V`)
//!
//! With `--speed V` the fit also holds the step's mean forward speed, step length L over
//! step duration T, within ±1 mm/s of V ([`Limits::speed`], one more constraint group
//! after the step length's, 1 mm/s units, with the safety margin like the others). Without
//! it (the default) that group is not there and every other value is unchanged, bit for
//! bit: every fit made before the option is the same fit.
//!
//! Why L/T and not v_hip: L/T is how far the robot gets per second, what a command to
//! walk at a speed asks for, what `walk`'s summary reports for each step (`speed_mps`) and
//! what the gait file's header already calls "speed". v_hip is a parameter of the desired
//! hip velocity: after each impact the hip is slower (the fit allows 0.85–1.02 v_hip) and
//! returns to v_hip at CLF1's rate, so the step's mean speed is below v_hip by an amount
//! that depends on the gait (0.1372 m/s against v_hip 0.1434 m/s for `gaits/refit.toml`);
//! asking v_hip would leave the speed walked to the fit. The cost's 0.01 (v_hip − 0.9337)²
//! term stays as it is (with the speed held, it only trades v_hip against the post-impact
//! transient). With `--speed` the draws of the first stage's starts 1… take v_hip from
//! [V, 1.1 V] instead of [0.14, 0.2] m/s, and the configuration's name is the output
//! file's stem (`speed-0.10` for `speed-0.10.toml`); the header says the speed asked.
//!
//! Every value is evaluated on the controller's model (`controller::biped`), outputs
//! (`WalkingOutputs`), desired outputs (`CanonicalWalkingFunction`) and initial-condition
//! procedure; nothing of the dynamics is copied here. The search is SLSQP from the crate
//! `slsqp` ([`optimise`] says why).
//!
//! # What else the output file chooses, by rule
//!
//! - f_l and f_u from the nominal swing-foot path ([`boundary`]);
//! - γ of each CBF twice the largest B·Ḃ along the nominal step, so the barriers are slack
//!   on it; V_max = 1.5 v_hip; ε = 1/30 and p = (1e6, 1e6, 1e10) ([`tuning`]).
//!
//! The command then walks the configuration with the CLF-CBF-QP and the CLF-QP and says
//! whether each walked. [`report`] has the table, the RMS distances and the figure.

pub mod boundary;
pub mod constraints;
pub mod motion;
pub mod optimise;
pub mod report;
pub mod tuning;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant as Clock;

use controller::ParameterError;
use controller::biped::BipedModel;
use controller::walking::{CanonicalWalkingFunction, Gait};

use crate::config::{Config, Provenance};
use crate::error::RunError;
use crate::output;
use crate::runs::walk::{self, WalkSettings};
use boundary::{BoundaryChoice, BoundaryRule};
use constraints::{Evaluation, Limits, Variables, evaluate_at, evaluate_gait};
use motion::Motion;
use optimise::{SearchResult, SearchSettings};
use tuning::{Tuned, TuningRule};

/// The fit's default starting point (the investigation's `gaits/template.gait.toml`): a
/// hand-made small asymmetric step at 0.18 m/s, the hip moving from about −0.02 to
/// +0.09 m over the sole, the stance knee 0.30 → 0.19, the swing knee 0.19 → bump → 0.30
/// so both legs have equal heights at both double-support instants, the torso upright. It
/// is not a human fit; the fit pulls it to the human curves.
pub const TEMPLATE: Gait = Gait {
    v_hip: 0.18,
    step_time: 0.6,
    outputs: [
        CanonicalWalkingFunction {
            alpha: [0.055, 5.236, 0.05, 0.0, 0.245],
        },
        CanonicalWalkingFunction {
            alpha: [-0.25, 10.472, 0.1, 0.97, 0.44],
        },
        CanonicalWalkingFunction {
            alpha: [0.0678, 5.236, 0.0, 0.0, 0.0488],
        },
        CanonicalWalkingFunction {
            alpha: [0.0, 10.0, 0.0, 0.0, 0.0],
        },
        CanonicalWalkingFunction::ZERO,
    ],
};

/// Everything `fit-gait` runs with.
#[derive(Clone, Debug)]
pub struct FitGaitSettings {
    /// The configuration whose gait starts the fit and whose model, contact rows,
    /// simulation and c_nsl, k_nsl, Q the output keeps.
    pub base: Config,
    /// Name of the output configuration.
    pub name: String,
    /// The fit's limits (the torque bound is the search's last stage's).
    pub limits: Limits,
    /// The search.
    pub search: SearchSettings,
    /// f_l, f_u.
    pub boundary: BoundaryRule,
    /// γ, V_max, ε, p.
    pub tuning: TuningRule,
    /// Samples of the nominal step solved afresh for the final margins, the boundaries
    /// and the γ.
    pub check_samples: usize,
    /// Walk the result (CLF-CBF-QP and CLF-QP) to verify it.
    pub walk: bool,
    /// The command line that made it, for the output's header.
    pub command: String,
}

impl FitGaitSettings {
    /// The defaults over `base` (the compiled-in configuration with [`TEMPLATE`] as its
    /// gait, unless a file is given), the fit's hip-velocity transient that of the CLF1 the
    /// output will have ([`tuning::hip_rate`]).
    #[must_use]
    pub fn new(base: Config) -> Self {
        let tuning = TuningRule::default();
        let mut limits = Limits::default();
        if let Some(rate) = base
            .walking_parameters()
            .ok()
            .and_then(|p| tuning::hip_rate(&tuning, &p.clf).ok())
        {
            limits.k_hip = rate;
        }
        Self {
            base,
            name: "refit".into(),
            limits,
            search: SearchSettings::default(),
            boundary: BoundaryRule::default(),
            tuning,
            check_samples: 1000,
            walk: true,
            command: String::new(),
        }
    }

    /// The thesis's configuration with the template gait: the default base (the thesis's,
    /// not the compiled default, which is this command's own output).
    #[must_use]
    pub fn default_base() -> Config {
        let mut base = Config::thesis();
        let p = base.walking_parameters().ok();
        if let Some(mut p) = p {
            p.gait = TEMPLATE;
            p.barriers.v_max = 1.5 * TEMPLATE.v_hip;
            base = Config::from_parts(
                "template",
                &p,
                &base.biped_parameters(),
                base.simulation.steps,
                &base.clock(),
            );
        }
        base
    }

    /// Checks every setting; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.base.validate()?;
        self.limits.validate()?;
        self.search.validate()?;
        self.tuning.validate()?;
        ParameterError::require(
            "check_samples",
            self.check_samples as f64,
            (10..=100_000).contains(&self.check_samples),
            "in 10..=100000",
        )
    }

    /// The command line that runs these settings (every option of the CLI written out), for
    /// the header.
    #[must_use]
    pub fn command_line(&self, out: &Path, base: Option<&Path>) -> String {
        let path: Vec<String> = self
            .search
            .torque_path
            .iter()
            .map(ToString::to_string)
            .collect();
        let robust: Vec<String> = self
            .search
            .robust_path
            .iter()
            .map(ToString::to_string)
            .collect();
        let l = &self.limits;
        format!(
            "cargo run --release -p host-sim -- fit-gait --out {}{}{} --seed {} --starts {} --max-evals {} --spread {} --torque-path {} --robust-path {} --touchdown-rate {} --early-window {} --landing-band {}{} --liftoff-rate {} --stale-time {} --stale-liftoff-rate {} --stale-cop-margin {} --stale-friction {}{} --min-normal-impulse {} --impact-friction {} --cop-margin-heel {} --cop-margin-toe {} --clearance {} --clearance-lift {} --clearance-accel {} --clearance-rate {}",
            out.display(),
            base.map(|b| format!(" --base {}", b.display()))
                .unwrap_or_default(),
            self.limits
                .speed
                .map(|v| format!(" --speed {v}"))
                .unwrap_or_default(),
            self.search.seed,
            self.search.starts,
            self.search.max_evals,
            self.search.spread,
            path.join(","),
            robust.join(","),
            l.touchdown_rate,
            l.early_window,
            l.landing_band,
            if l.band_after_early_landing {
                " --band-after-early-landing"
            } else {
                ""
            },
            l.liftoff_rate,
            l.stale_time,
            l.stale_liftoff_rate,
            l.stale_cop_margin,
            l.stale_friction,
            if l.unload_window > 0.0 {
                format!(
                    " --unload-window {} --unload-ankle {}",
                    l.unload_window, l.unload_torque
                )
            } else {
                String::new()
            },
            l.min_normal_impulse,
            l.impact_friction,
            l.cop_margin_heel,
            l.cop_margin_toe,
            l.clearance,
            l.clearance_lift,
            l.clearance_accel,
            l.clearance_rate
        )
    }

    /// The limits of the last stage: the fit's own torque bound, thresholds, samples and
    /// safety.
    #[must_use]
    pub fn final_limits(&self) -> Limits {
        self.search
            .stage_limits(&self.limits, self.search.stages().saturating_sub(1))
    }
}

/// One verification walk.
#[derive(Clone, Debug, PartialEq)]
pub struct WalkCheck {
    /// "CLF-CBF-QP" or "CLF-QP".
    pub controller: &'static str,
    /// Impacts reached.
    pub steps_completed: usize,
    /// Steps asked for.
    pub steps_requested: usize,
    /// Simulated time, s.
    pub duration_s: f64,
    /// What failed, if anything.
    pub failure: Option<String>,
    /// Largest |u| over the walk, N·m.
    pub peak_torque: f64,
}

impl WalkCheck {
    /// Every step walked with every physical check held.
    #[must_use]
    pub fn walked(&self) -> bool {
        self.failure.is_none() && self.steps_completed == self.steps_requested
    }
}

/// A finished fit.
#[derive(Clone, Debug)]
pub struct FitGaitRun {
    /// The settings.
    pub settings: FitGaitSettings,
    /// The search's record.
    pub search: SearchResult,
    /// The optimiser's best point.
    pub variables: Variables,
    /// The fit's constraints at that point (the optimiser's view: its p*, τ_g and
    /// samples, without the safety margin).
    pub at_optimum: Evaluation,
    /// The fitted gait's step solved afresh: start by the initial-condition procedure, end
    /// by the guard search, `check_samples` samples (the controller's view; the final
    /// margins).
    pub nominal: Evaluation,
    /// f_l and f_u.
    pub boundaries: BoundaryChoice,
    /// γ, V_max, ε, p.
    pub tuned: Tuned,
    /// The output configuration.
    pub config: Config,
    /// The verification walks (empty when not asked for).
    pub walks: Vec<WalkCheck>,
    /// Wall time of the whole run, s.
    pub seconds: f64,
}

/// Why the fit found no gait, or why what it found does not verify.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// The model's outputs cannot be solved for the joints.
    #[error("the outputs' joint block is singular")]
    SingularOutputs,
    /// The optimiser's gait has no step to analyse.
    #[error("the fitted gait (the optimiser's x = {variables:?}) has no step{}", cause.map_or_else(String::new, |e| format!(": {e}")))]
    NoStep {
        /// The optimiser's variables.
        variables: Vec<f64>,
        /// Why, when the step analysis says.
        cause: Option<motion::StepError>,
    },
    /// f_l and f_u could not be chosen for the step.
    #[error(transparent)]
    Boundary(#[from] boundary::BoundaryError),
    /// The barriers could not be tuned along the nominal step.
    #[error("barriers along the nominal step: {0}")]
    Barriers(#[from] controller::barrier::BarrierError),
    /// The fit ran but its result fails a margin or its verifying walk; it was written
    /// beside the target, which was left as it was.
    #[error("the fit does not verify (see the header of {written}); {target} was not replaced")]
    NotVerified {
        /// The file the target would have been.
        target: PathBuf,
        /// Where the failed fit was written instead.
        written: PathBuf,
    },
}

/// Runs the fit, chooses the parameters, and (if asked) walks the result.
pub fn run(settings: &FitGaitSettings) -> Result<FitGaitRun, RunError> {
    let started = Clock::now();
    settings.validate()?;
    let base = settings.base.walking_parameters()?;
    let model_parameters = settings.base.biped_parameters();
    let motion =
        Motion::new(BipedModel::new(model_parameters)?).ok_or(FitError::SingularOutputs)?;
    let search = optimise::search(&motion, &settings.limits, &settings.search, &base.gait);
    let limits = settings.final_limits();
    let variables = search.best.variables();
    let at_optimum = evaluate_at(&motion, &variables.to_vector(), &limits);
    let dense = Limits {
        samples: settings.check_samples,
        ..limits
    };
    let nominal = evaluate_gait(&motion, &variables.gait, &dense);
    let Some(step) = &nominal.step else {
        let cause = motion
            .step(&variables.gait, dense.samples, dense.horizon, dense.k_hip)
            .err();
        return Err(FitError::NoStep {
            variables: variables.to_vector().to_vec(),
            cause,
        }
        .into());
    };
    let gait = Gait {
        step_time: step.tau_duration,
        ..variables.gait
    };
    let boundaries = boundary::choose(step, &settings.boundary).map_err(FitError::Boundary)?;
    let tuned = tuning::choose(
        &motion,
        &gait,
        &boundaries.functions,
        step,
        &base.barriers,
        &base.clf,
        &settings.tuning,
    )
    .map_err(FitError::Barriers)?;
    let mut walking = base;
    walking.gait = gait;
    walking.boundaries = boundaries.functions;
    walking.barriers = tuned.barriers;
    walking.clf = tuned.clf;
    let config = Config::from_parts(
        &settings.name,
        &walking,
        &model_parameters,
        settings.base.simulation.steps,
        &settings.base.clock(),
    );
    let mut walks = Vec::new();
    if settings.walk {
        let with_cbf = WalkSettings::from_config(&config, Provenance::compiled_in())?;
        for s in [with_cbf.clone(), with_cbf.without_barriers()] {
            let s = WalkSettings {
                cross_check: false,
                ..s
            };
            let w = walk::run(&s)?;
            let summary = &w.summary;
            walks.push(WalkCheck {
                controller: summary.controller,
                steps_completed: summary.steps_completed,
                steps_requested: summary.steps_requested,
                duration_s: summary.duration_s,
                failure: summary.failure.as_ref().map(|f| f.description.clone()),
                peak_torque: summary
                    .steps
                    .iter()
                    .flat_map(|s| s.peak_torque_nm.values())
                    .fold(0.0, f64::max),
            });
        }
    }
    Ok(FitGaitRun {
        settings: settings.clone(),
        search,
        variables,
        at_optimum,
        nominal,
        boundaries,
        tuned,
        config,
        walks,
        seconds: started.elapsed().as_secs_f64(),
    })
}

impl FitGaitRun {
    /// Whether the gait meets every limit on its step solved afresh and (if walked) the
    /// CLF-CBF-QP walked every step.
    #[must_use]
    pub fn verified(&self) -> bool {
        self.nominal.constraints.feasible() && self.walks.first().is_none_or(|w| w.walked())
    }

    /// The nominal step (solved afresh).
    #[must_use]
    pub fn step(&self) -> Option<&motion::StepAnalysis> {
        self.nominal.step.as_ref()
    }

    /// The output file's header: the command and seed, the run time, the result, the
    /// final margins, the rules and their inputs, and the verification.
    #[must_use]
    pub fn header(&self) -> String {
        let s = &self.settings;
        let limits = s.final_limits();
        let mut h = String::new();
        let _ = writeln!(
            h,
            "Gait refit to the AMBER2 stand-in (AMBER3 flat-foot data) and the controller's parameters chosen for it."
        );
        let _ = writeln!(h, "Written by: {}", s.command);
        let _ = writeln!(
            h,
            "Seed {}; run time {:.0} s on this machine (search {:.0} s, {} evaluations of a perfect-tracking step).",
            s.search.seed, self.seconds, self.search.seconds, self.search.evaluations
        );
        let _ = writeln!(
            h,
            "Search: SLSQP (crate slsqp) from {} seeded starts around the base gait ({}), at most {} objective evaluations a run, each run polished by a second; then continuation in the torque bound {:?} N·m and in the robustness thresholds {:?} of the way from the first fit's to these.",
            s.search.starts,
            s.base.name,
            s.search.max_evals,
            s.search.torque_path,
            s.search.robust_path
        );
        let _ = writeln!(
            h,
            "Perfect-tracking step: the outputs on their desired curves, the hip velocity returning to v_hip at {} 1/s after each impact (partial zero dynamics); the optimiser saw {} samples and asked every constraint but the two ground bands to exceed {} units. Friction is asked <= {} of the normal force (the plant's mu is 0.8).",
            limits.k_hip, limits.samples, limits.safety, limits.friction
        );
        let _ = writeln!(
            h,
            "Cost: mean squared distance to the human output curves (the human-fit α of docs/conventions.md, phase-normalised) + {} (v_hip - 0.9337)^2 = {:.6e}.",
            limits.w_speed, self.nominal.cost
        );
        if let Some(v) = limits.speed {
            let _ = writeln!(
                h,
                "Speed asked: {v} m/s, the step's mean forward speed (step length / step duration), held within {} m/s.",
                limits.speed_tol
            );
        }
        if let Some(step) = self.step() {
            let rms = report::rms_distance(&self.config_gait(), step.tau_duration, 200);
            let _ = writeln!(
                h,
                "Result: v_hip {:.4} m/s, path length tau_g {:.4} s, step duration {:.4} s, step length {:.4} m, speed {:.4} m/s; dP/dp {:+.3}.",
                self.variables.gait.v_hip,
                step.tau_duration,
                step.duration,
                step.length,
                step.length / step.duration,
                step.slope
            );
            let _ = writeln!(
                h,
                "RMS distance to the human curves: sk {:.4}, nsk {:.4}, nsl {:.4}, tor {:.4} rad.",
                rms[0], rms[1], rms[2], rms[3]
            );
            let peak = step
                .samples
                .iter()
                .flat_map(|x| x.torques.iter().map(|u| u.abs()))
                .fold(0.0, f64::max);
            let _ = writeln!(
                h,
                "Torque bound {} N·m: reached (nominal peak |u| {:.2} N·m).",
                limits.torque, peak
            );
        }
        let _ = writeln!(
            h,
            "Final margins: the gait's step solved afresh (start by the thesis's initial-condition procedure, end by the guard search, {} samples), each constraint's smallest value; units scaled as stated, then physical; >= 0 holds{}:",
            s.check_samples,
            if self.nominal.constraints.feasible() {
                " (every one holds)"
            } else {
                " (SOME VIOLATED)"
            }
        );
        for line in self.nominal.constraints.describe().lines() {
            let _ = writeln!(h, "{line}");
        }
        let b = &self.boundaries;
        let _ = writeln!(
            h,
            "Boundaries (rule of fit_gait::boundary: f_u peaks {} m above the highest h_R, roots {} m past touchdown and behind the most backward x; f_l the highest peak on its grid; {} m from h_R): swing foot x at lift-off {:+.4} m, at touchdown {:+.4} m, most backward {:+.4} m, h_R peaks at {:.4} m.",
            s.boundary.extra,
            s.boundary.du,
            s.boundary.margin,
            b.lift_off_x,
            b.touchdown_x,
            b.most_backward_x,
            b.peak_height
        );
        let _ = writeln!(
            h,
            "  f_l: from {:+.4} to {:+.4} m, peak {:.4} m at fraction {:.2}; f_u: from {:+.4} to {:+.4} m, peak {:.4} m. Margins along the nominal step: h_R - f_l >= {:.4} m, f_u - h_R >= {:.4} m.",
            b.lower.start,
            b.lower.end,
            b.lower.peak_height,
            b.lower.peak_at,
            b.upper.start,
            b.upper.end,
            b.upper.peak_height,
            b.lower_margin,
            b.upper_margin
        );
        let t = &self.tuned;
        let _ = writeln!(
            h,
            "Barriers: V_max = {} v_hip; max B*dB/dt along the nominal step (CBF1-CBF5) {:.4?}; gamma = max({} x that, {}) = {:.4?}.",
            s.tuning.v_max_factor,
            t.load.max_b_rate,
            s.tuning.gamma_factor,
            s.tuning.gamma_floor,
            t.barriers.gamma
        );
        let _ = writeln!(
            h,
            "CLFs: epsilon = 1/{} (the output-tracking bandwidth the investigation validated with this kind of gait), p = {:?}, Q as the base.",
            s.tuning.omega, s.tuning.relaxation_weight
        );
        if self.walks.is_empty() {
            let _ = writeln!(h, "Not walked.");
        }
        for w in &self.walks {
            let _ = writeln!(
                h,
                "Walk ({}, from the thesis's initial condition, no Clarabel): {} of {} steps in {:.3} s, {}; peak |u| {:.2} N·m.",
                w.controller,
                w.steps_completed,
                w.steps_requested,
                w.duration_s,
                w.failure
                    .as_deref()
                    .unwrap_or("no failure: every physical check held"),
                w.peak_torque
            );
        }
        h
    }

    /// The fitted gait with `step_time` = τ_g, as written.
    #[must_use]
    pub fn config_gait(&self) -> Gait {
        self.config
            .walking_parameters()
            .map(|p| p.gait)
            .unwrap_or(self.variables.gait)
    }

    /// The output file: the configuration as commented TOML under [`Self::header`].
    #[must_use]
    pub fn file(&self) -> String {
        self.config.to_commented_toml(&self.header())
    }

    /// What the command prints at the end.
    #[must_use]
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "fit: {} evaluations in {:.1} s; optimiser's best {} (cost {:.6e}, violation {:.3e})",
            self.search.evaluations,
            self.search.seconds,
            self.search.best.label,
            self.search.best.cost,
            self.search.best.violation
        );
        let _ = writeln!(
            s,
            "\nconstraints at the optimiser's point (its p*, tau_g, {} samples):",
            self.settings.final_limits().samples
        );
        s.push_str(&self.at_optimum.constraints.describe());
        let _ = writeln!(s, "\nfinal margins (the header's):");
        s.push_str(&self.nominal.constraints.describe());
        if let Some(step) = self.step() {
            let _ = writeln!(
                s,
                "\n{}",
                report::comparison_table(&self.config_gait(), step)
            );
        }
        s.push_str(&self.header());
        s
    }
}

/// Runs the fit for `out`: checks first that `out` could be written, runs, and writes the
/// configuration there when it verifies. A fit that does not verify is written beside `out`
/// as `out.failed` (to examine) and `out` is left as it was: a bad option never replaces a
/// working gait. Returns the fit and the path written.
pub fn fit_into(settings: &FitGaitSettings, out: &Path) -> Result<(FitGaitRun, PathBuf), RunError> {
    output::check_file(out)?;
    let fit = run(settings)?;
    let path = if fit.verified() {
        out.to_owned()
    } else {
        let mut failed = out.as_os_str().to_owned();
        failed.push(".failed");
        PathBuf::from(failed)
    };
    output::write_file(&path, fit.file().as_bytes())?;
    Ok((fit, path))
}
