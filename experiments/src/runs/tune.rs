//! The reproducible search of the walk's rung 2: the thesis's outputs (its α and v_hip)
//! kept, and the barrier parameters and boundary functions retuned for this model's step,
//! as the thesis did for AMBER2 ("with the proper choice of parameters of the barrier
//! functions"). Seeded random search, in parallel over the cores; every trial is a full
//! walk (without the Clarabel cross-check), scored by steps completed, then time survived.
//!
//! Owns the search space, the scoring and the report; a trial is [`super::walk::run`].

use std::fmt::Write as _;

use controller::biped::{BipedModel, Kinematics};
use controller::walking::initial::initial_condition;
use controller::walking::{BoundaryFunctions, BoundaryShape};
use indicatif::{ProgressBar, ProgressStyle};
use plant::Outcome;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::walk::{self, WalkSettings};
use crate::config::{Config, Provenance};
use crate::error::RunError;

/// What the search varies, each drawn uniformly (log-uniformly for the scale-free ones)
/// from its range.
#[derive(Clone, Copy, Debug)]
pub struct SearchSpace {
    /// γ of each CBF, log-uniform.
    pub gamma: (f64, f64),
    /// V_max as a multiple of v_hip.
    pub v_max_factor: (f64, f64),
    /// ε of the RES-CLFs, log-uniform.
    pub epsilon: (f64, f64),
    /// p₂ (the joint outputs' relaxation weight), log-uniform.
    pub p2: (f64, f64),
    /// c_nsl of CBF5, log-uniform.
    pub c_nsl: (f64, f64),
    /// k_nsl of CBF5.
    pub k_nsl: (f64, f64),
    /// f_l's rise from the ground, m ahead of the swing foot's start x.
    pub lower_start_after_lift_off: (f64, f64),
    /// f_l's return to the ground (x_foot), m.
    pub lower_end: (f64, f64),
    /// f_l's peak height, m.
    pub lower_peak: (f64, f64),
    /// Where f_l peaks, as a fraction of its positive stretch.
    pub lower_peak_at: (f64, f64),
    /// f_u's first root, m behind the swing foot's start x.
    pub upper_start_before_lift_off: (f64, f64),
    /// f_u's second root (x_foot), m.
    pub upper_end: (f64, f64),
    /// f_u's peak height, m.
    pub upper_peak: (f64, f64),
}

impl Default for SearchSpace {
    fn default() -> Self {
        Self {
            gamma: (0.3, 100.0),
            v_max_factor: (1.1, 2.0),
            epsilon: (0.02, 0.3),
            p2: (1e-5, 1e2),
            c_nsl: (5.0, 100.0),
            k_nsl: (0.02, 0.3),
            lower_start_after_lift_off: (0.01, 0.15),
            lower_end: (0.0, 0.3),
            lower_peak: (0.01, 0.08),
            lower_peak_at: (0.2, 0.8),
            upper_start_before_lift_off: (0.01, 0.2),
            upper_end: (0.1, 0.5),
            upper_peak: (0.05, 0.3),
        }
    }
}

/// One trial: its configuration and how far it walked.
#[derive(Clone, Debug)]
pub struct Trial {
    /// Its index (the trial's seed is the search seed plus it).
    pub index: usize,
    /// The configuration walked.
    pub config: Config,
    /// Steps completed.
    pub steps: usize,
    /// Simulated time reached, s.
    pub time: f64,
    /// The failure, if any.
    pub failure: String,
}

fn uniform(rng: &mut ChaCha8Rng, (low, high): (f64, f64)) -> f64 {
    rng.random_range(low..=high)
}

fn log_uniform(rng: &mut ChaCha8Rng, (low, high): (f64, f64)) -> f64 {
    (uniform(rng, (low.ln(), high.ln()))).exp()
}

/// The trial configuration drawn from `seed` around `base`, for a swing foot starting at
/// `start_x`.
fn draw(base: &Config, space: &SearchSpace, start_x: f64, seed: u64) -> Config {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut config = base.clone();
    let b = &mut config.barriers;
    b.gamma_vmax = log_uniform(&mut rng, space.gamma);
    b.gamma_fl = log_uniform(&mut rng, space.gamma);
    b.gamma_fu = log_uniform(&mut rng, space.gamma);
    b.gamma_sk = log_uniform(&mut rng, space.gamma);
    b.gamma_nsl = log_uniform(&mut rng, space.gamma);
    b.v_max = config.gait.v_hip * uniform(&mut rng, space.v_max_factor);
    b.c_nsl = log_uniform(&mut rng, space.c_nsl);
    b.k_nsl = uniform(&mut rng, space.k_nsl);
    config.clf.epsilon = log_uniform(&mut rng, space.epsilon);
    config.clf.p2 = log_uniform(&mut rng, space.p2);
    config.controller.mu_k = if rng.random_range(0..2) == 0 {
        0.8
    } else {
        1000.0
    };
    let lower = BoundaryShape {
        start: start_x + uniform(&mut rng, space.lower_start_after_lift_off),
        end: uniform(&mut rng, space.lower_end),
        peak_height: uniform(&mut rng, space.lower_peak),
        peak_at: uniform(&mut rng, space.lower_peak_at),
    };
    let upper = BoundaryShape {
        start: start_x - uniform(&mut rng, space.upper_start_before_lift_off),
        end: uniform(&mut rng, space.upper_end),
        peak_height: uniform(&mut rng, space.upper_peak),
        peak_at: 0.5,
    };
    if let Ok(f) = BoundaryFunctions::from_shapes(&lower, &upper) {
        let [a_l, b_l, c_l, d_l] = f.lower;
        let [a_u, b_u, c_u] = f.upper;
        config.boundaries = crate::config::BoundarySection {
            a_l,
            b_l,
            c_l,
            d_l,
            a_u,
            b_u,
            c_u,
        };
    }
    config
}

/// The result of a search.
pub struct Search {
    /// Every trial, best first.
    pub trials: Vec<Trial>,
    /// The seed.
    pub seed: u64,
}

/// The swing foot's x at the step's start, which the boundary functions are placed from.
fn start_x(base: &Config) -> Result<f64, RunError> {
    let (controller, model, _) = base.build()?;
    let model = BipedModel::new(model)?;
    Ok(initial_condition(&model, &controller.gait)
        .map(|ic| model.swing_foot_ahead(&Kinematics::at_rest(&ic.q)).value)
        .unwrap_or(-0.3))
}

/// Trial `index` of the search from `seed`, as a configuration of `steps` steps: what the
/// search walked, so any row of `trials.csv` can be walked again.
pub fn trial_config(
    base: &Config,
    space: &SearchSpace,
    steps: usize,
    seed: u64,
    index: usize,
) -> Result<Config, RunError> {
    let mut config = draw(base, space, start_x(base)?, seed.wrapping_add(index as u64));
    config.name = format!("{}-tune-{seed}-{index}", base.name);
    config.simulation.steps = steps;
    Ok(config)
}

/// Runs `trials` walks of `steps` steps around `base` from `seed`.
pub fn run(
    base: &Config,
    space: &SearchSpace,
    trials: usize,
    steps: usize,
    seed: u64,
    progress: bool,
) -> Result<Search, RunError> {
    let start_x = start_x(base)?;
    let bar = progress.then(|| {
        let bar = ProgressBar::new(trials as u64);
        bar.set_style(
            ProgressStyle::with_template(
                "tune [{bar:30}] {pos}/{len} trials ({elapsed}, eta {eta})",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    });
    let mut results: Vec<Trial> = (0..trials)
        .into_par_iter()
        .map(|index| {
            let mut config = draw(base, space, start_x, seed.wrapping_add(index as u64));
            config.name = format!("{}-tune-{seed}-{index}", base.name);
            config.simulation.steps = steps;
            let trial = match WalkSettings::from_config(&config, Provenance::compiled_in()) {
                Ok(mut settings) => {
                    settings.cross_check = false;
                    match walk::run(&settings) {
                        Ok(run) => Trial {
                            index,
                            steps: run.summary.steps_completed,
                            time: run.summary.duration_s,
                            failure: match run.trajectory.outcome {
                                Outcome::Failed(f) => f.kind.name().to_owned(),
                                Outcome::Completed => "none".to_owned(),
                            },
                            config,
                        },
                        Err(e) => Trial {
                            index,
                            steps: 0,
                            time: 0.0,
                            failure: format!("not run: {e}"),
                            config,
                        },
                    }
                }
                Err(e) => Trial {
                    index,
                    steps: 0,
                    time: 0.0,
                    failure: format!("invalid: {e}"),
                    config,
                },
            };
            if let Some(bar) = &bar {
                bar.inc(1);
            }
            trial
        })
        .collect();
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    results.sort_by(|a, b| {
        b.steps
            .cmp(&a.steps)
            .then(b.time.total_cmp(&a.time))
            .then(a.index.cmp(&b.index))
    });
    Ok(Search {
        trials: results,
        seed,
    })
}

impl Search {
    /// One line per trial, best first: index, steps, time, failure, and the searched values.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "trial,steps,time_s,failure,gamma_vmax,gamma_fl,gamma_fu,gamma_sk,gamma_nsl,v_max,c_nsl,k_nsl,epsilon,p2,mu_k,a_l,b_l,c_l,d_l,a_u,b_u,c_u\n",
        );
        for t in &self.trials {
            let c = &t.config;
            let (b, f) = (&c.barriers, &c.boundaries);
            let _ = writeln!(
                out,
                "{},{},{:.3},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                t.index,
                t.steps,
                t.time,
                t.failure,
                b.gamma_vmax,
                b.gamma_fl,
                b.gamma_fu,
                b.gamma_sk,
                b.gamma_nsl,
                b.v_max,
                b.c_nsl,
                b.k_nsl,
                c.clf.epsilon,
                c.clf.p2,
                c.controller.mu_k,
                f.a_l,
                f.b_l,
                f.c_l,
                f.d_l,
                f.a_u,
                f.b_u,
                f.c_u
            );
        }
        out
    }
}
