//! The search: SLSQP (crate `slsqp`, a translation of NLopt 2.7.1's SLSQP) on the problem of
//! [`super::constraints`], from a seeded multistart, then by continuation in the torque
//! bound.
//!
//! Owns the driver (variable scaling, a cache so that each point is evaluated once however
//! many constraint callbacks ask for it, forward-difference gradients evaluated in
//! parallel, the best feasible point seen), the multistart and the continuation. It does
//! not write an optimiser.
//!
//! Why SLSQP: the problem has 23 variables and about 2000 smooth inequality constraints
//! (1981 at 80 samples: every sample of every path constraint is one), several of them
//! narrow bands standing for equalities. SLSQP takes each constraint's gradient and solves
//! a least-squares QP per iteration, so it follows such bands. The derivative-free COBYLA
//! (crate `cobyla`, the same maintainer and NLopt translation) builds linear models from
//! n + 1 points and had to see each group as its minimum, which is not smooth: in the
//! investigation it ran 20000 evaluations without reaching a feasible point; SLSQP
//! reached one after about 6400 (`h-gait/runs/pipeline30.log`, first start). argmin has
//! no solver for general nonlinear constraints.
//!
//! Reproducible: every draw comes from ChaCha8 seeded by the given seed, the gradient's
//! evaluations are independent and collected in order, and nothing depends on time.

use std::cell::RefCell;
use std::time::Instant as Clock;

use controller::walking::Gait;
use indicatif::{ProgressBar, ProgressStyle};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::constraints::{
    Constraints, FEASIBLE, Limits, VARIABLES, Variables, bounds, evaluate_at, scales,
};
use super::motion::Motion;

/// How the search runs.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSettings {
    /// Seed of the multistart's draws.
    pub seed: u64,
    /// Starts of the first stage (start 0 is the base gait itself).
    pub starts: usize,
    /// Most objective evaluations of one SLSQP run (slsqp's `maxeval`).
    pub max_evals: usize,
    /// Perturbation of starts 1…: every variable moves by a uniform draw in ±`spread`
    /// times its scale.
    pub spread: f64,
    /// v_hip of starts 1… is drawn uniformly from this range, m/s.
    pub speed: [f64; 2],
    /// Torque bound of each stage, N·m; the last is the fit's bound.
    pub torque_path: Vec<f64>,
    /// How far each stage's robustness thresholds are from [`Limits::LENIENT`] (0) to the
    /// fit's (1) ([`Limits::blend`]). There are as many stages as the longer of this and
    /// `torque_path`; the shorter is continued with its last value, and the last stage
    /// has the fit's own thresholds whatever this says.
    pub robust_path: Vec<f64>,
    /// Samples of the first stage (fewer: it only has to find the basin).
    pub first_samples: usize,
    /// Safety margin of the first stage.
    pub first_safety: f64,
    /// Show a progress line on stderr and print each run's result on stdout.
    pub progress: bool,
}

impl Default for SearchSettings {
    /// The investigation's pipeline (`h-gait/runs/pipeline30.log`).
    fn default() -> Self {
        Self {
            seed: 7,
            starts: 4,
            max_evals: 800,
            spread: 0.5,
            speed: [0.14, 0.2],
            torque_path: vec![70.0, 60.0, 50.0, 42.0, 36.0, 32.0, 30.0],
            robust_path: vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25, 0.5, 0.75, 1.0],
            first_samples: 40,
            first_safety: 0.0,
            progress: true,
        }
    }
}

impl SearchSettings {
    /// Number of stages.
    #[must_use]
    pub fn stages(&self) -> usize {
        self.torque_path.len().max(self.robust_path.len())
    }

    /// Stage `i`'s torque bound, N·m.
    #[must_use]
    pub fn stage_torque(&self, i: usize) -> Option<f64> {
        self.torque_path.get(i).or(self.torque_path.last()).copied()
    }

    /// The limits of stage `i`: `limits` with that stage's torque bound and robustness
    /// thresholds (the fit's own at the last stage), and the first stage's samples and
    /// safety for stage 0.
    #[must_use]
    pub fn stage_limits(&self, limits: &Limits, i: usize) -> Limits {
        let f = if i + 1 >= self.stages() {
            1.0
        } else {
            self.robust_path
                .get(i)
                .or(self.robust_path.last())
                .copied()
                .unwrap_or(1.0)
        };
        let mut l = Limits {
            torque: self.stage_torque(i).unwrap_or(limits.torque),
            ..Limits::LENIENT.blend(limits, f)
        };
        if i == 0 {
            l.samples = self.first_samples;
            l.safety = self.first_safety;
        }
        l
    }

    /// Checks every setting; the error names the field.
    pub fn validate(&self) -> Result<(), controller::ParameterError> {
        use controller::ParameterError;
        ParameterError::require(
            "starts",
            self.starts as f64,
            (1..=1000).contains(&self.starts),
            "in 1..=1000",
        )?;
        ParameterError::require(
            "max_evals",
            self.max_evals as f64,
            (1..=1_000_000).contains(&self.max_evals),
            "in 1..=1000000",
        )?;
        ParameterError::require_non_negative("spread", self.spread)?;
        ParameterError::require(
            "speed",
            self.speed[0],
            self.speed[0] > 0.0 && self.speed[0] < self.speed[1] && self.speed[1].is_finite(),
            "finite with 0 < lower < upper",
        )?;
        ParameterError::require(
            "torque_path",
            self.torque_path.len() as f64,
            !self.torque_path.is_empty()
                && self.torque_path.iter().all(|u| u.is_finite() && *u > 0.0),
            "at least one bound, each finite and > 0",
        )?;
        ParameterError::require(
            "robust_path",
            self.robust_path.len() as f64,
            self.robust_path
                .iter()
                .all(|f| f.is_finite() && (0.0..=1.0).contains(f)),
            "each fraction in [0, 1]",
        )?;
        ParameterError::require(
            "first_samples",
            self.first_samples as f64,
            (2..=100_000).contains(&self.first_samples),
            "in 2..=100000",
        )?;
        ParameterError::require_non_negative("first_safety", self.first_safety)
    }
}

/// The result of one SLSQP run (or of a stage: its best run).
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    /// Label, e.g. "stage 2 (50 N·m) start 0b".
    pub label: String,
    /// The best point: the feasible one of least cost, else the least violating.
    pub x: [f64; VARIABLES],
    /// Its cost.
    pub cost: f64,
    /// Its largest violation (0 if feasible), with the run's safety margin.
    pub violation: f64,
    /// Evaluations (each one perfect-tracking step).
    pub evaluations: usize,
    /// Wall time, s.
    pub seconds: f64,
    /// slsqp's status.
    pub status: String,
}

impl RunResult {
    /// The order of results: feasible first, then by cost.
    fn key(&self) -> (f64, f64) {
        let v = if self.violation <= FEASIBLE {
            0.0
        } else {
            self.violation
        };
        (v, self.cost)
    }

    /// Whether `self` is at least as good as `other`.
    fn at_least_as_good_as(&self, other: &Self) -> bool {
        self.key()
            .partial_cmp(&other.key())
            .is_some_and(|o| o != std::cmp::Ordering::Greater)
    }

    /// The gait, τ_g and p*.
    #[must_use]
    pub fn variables(&self) -> Variables {
        Variables::from_vector(&self.x)
    }
}

/// One stage of the continuation.
#[derive(Clone, Debug, PartialEq)]
pub struct Stage {
    /// Its torque bound, N·m.
    pub torque: f64,
    /// Every run, in order.
    pub runs: Vec<RunResult>,
    /// The best.
    pub best: RunResult,
}

/// The whole search.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchResult {
    /// Every stage, in order.
    pub stages: Vec<Stage>,
    /// The last stage's best.
    pub best: RunResult,
    /// Evaluations over every run.
    pub evaluations: usize,
    /// Wall time, s.
    pub seconds: f64,
}

/// The scaled constraint values the optimiser sees: every group that carries the safety
/// margin must exceed it.
fn with_safety(c: &Constraints, safety: f64) -> Vec<f64> {
    c.groups
        .iter()
        .flat_map(|g| {
            let shift = if g.safety { safety } else { 0.0 };
            g.values.iter().map(move |v| v - shift)
        })
        .collect()
}

/// Cost, the optimiser's constraint values and the largest violation at x.
fn evaluate_scaled(motion: &Motion, limits: &Limits, x: &[f64]) -> (f64, Vec<f64>, f64) {
    let e = evaluate_at(motion, x, limits);
    let values = with_safety(&e.constraints, limits.safety);
    let violation = values.iter().fold(0.0f64, |m, &v| m.max(-v));
    (e.cost, values, violation)
}

/// The value and gradient cache of one run, and the best points seen.
struct Tracker {
    evaluations: usize,
    points: usize,
    value_at: Vec<f64>,
    cost: f64,
    values: Vec<f64>,
    gradient_at: Vec<f64>,
    cost_gradient: Vec<f64>,
    /// Row k: the gradient of constraint k, VARIABLES entries.
    jacobian: Vec<f64>,
    best_feasible: Option<(f64, [f64; VARIABLES])>,
    least_violating: Option<(f64, f64, [f64; VARIABLES])>,
}

/// The problem of one run in scaled variables z = (x − x₀)/scale.
struct Problem<'a> {
    motion: &'a Motion,
    limits: &'a Limits,
    x0: [f64; VARIABLES],
    scale: [f64; VARIABLES],
    tracker: RefCell<Tracker>,
    progress: Option<&'a ProgressBar>,
    label: &'a str,
    started: Clock,
}

/// A constraint as slsqp calls it: value at z, gradient if asked.
type Callback<'a> = dyn Fn(&[f64], Option<&mut [f64]>, &mut ()) -> f64 + 'a;

/// Forward-difference step in z.
const STEP: f64 = 1e-5;

impl Problem<'_> {
    fn x(&self, z: &[f64]) -> [f64; VARIABLES] {
        core::array::from_fn(|i| self.x0[i] + self.scale[i] * z.get(i).copied().unwrap_or(0.0))
    }

    fn evaluate(&self, z: &[f64]) -> (f64, Vec<f64>, f64) {
        evaluate_scaled(self.motion, self.limits, &self.x(z))
    }

    /// Evaluates at z unless it is the cached point, and records it.
    fn ensure_value(&self, z: &[f64]) {
        if self.tracker.borrow().value_at.as_slice() == z {
            return;
        }
        let (cost, values, violation) = self.evaluate(z);
        let x = self.x(z);
        let mut t = self.tracker.borrow_mut();
        t.evaluations += 1;
        t.points += 1;
        if violation <= FEASIBLE && t.best_feasible.is_none_or(|(f, _)| cost < f) {
            t.best_feasible = Some((cost, x));
        }
        if t.least_violating
            .is_none_or(|(v, f, _)| violation < v || (violation == v && cost < f))
        {
            t.least_violating = Some((violation, cost, x));
        }
        if let Some(bar) = self.progress {
            let best = t.best_feasible.map_or(f64::NAN, |b| b.0);
            bar.set_message(format!(
                "{}: point {} ({} evaluations, {:.0} s), cost {cost:.5e}, violation {violation:.2e}, best feasible {best:.5e}, v_hip {:.4}",
                self.label,
                t.points,
                t.evaluations,
                self.started.elapsed().as_secs_f64(),
                x[0]
            ));
        }
        t.value_at = z.to_vec();
        t.cost = cost;
        t.values = values;
    }

    /// Forward-difference gradients of the cost and every constraint at z (the
    /// VARIABLES evaluations in parallel), unless z is the cached point.
    fn ensure_gradient(&self, z: &[f64]) {
        if self.tracker.borrow().gradient_at.as_slice() == z {
            return;
        }
        self.ensure_value(z);
        let (motion, limits, x) = (self.motion, self.limits, self.x(z));
        let scale = self.scale;
        let shifted: Vec<(f64, Vec<f64>, f64)> = (0..VARIABLES)
            .into_par_iter()
            .map(|i| {
                let mut xp = x;
                xp[i] += STEP * scale[i];
                evaluate_scaled(motion, limits, &xp)
            })
            .collect();
        let mut t = self.tracker.borrow_mut();
        t.evaluations += VARIABLES;
        let m = t.values.len();
        let mut jacobian = vec![0.0; m * VARIABLES];
        let mut cost_gradient = vec![0.0; VARIABLES];
        for (i, (cost, values, _)) in shifted.iter().enumerate() {
            cost_gradient[i] = (cost - t.cost) / STEP;
            for (k, (v, v0)) in values.iter().zip(&t.values).enumerate() {
                jacobian[k * VARIABLES + i] = (v - v0) / STEP;
            }
        }
        t.gradient_at = z.to_vec();
        t.cost_gradient = cost_gradient;
        t.jacobian = jacobian;
    }
}

/// One SLSQP run from `x0`, at most `max_evals` objective evaluations.
#[must_use]
pub fn run(
    motion: &Motion,
    limits: &Limits,
    x0: &[f64; VARIABLES],
    max_evals: usize,
    label: &str,
    progress: Option<&ProgressBar>,
) -> RunResult {
    let scale = scales();
    let problem = Problem {
        motion,
        limits,
        x0: *x0,
        scale,
        tracker: RefCell::new(Tracker {
            evaluations: 0,
            points: 0,
            value_at: Vec::new(),
            cost: f64::NAN,
            values: Vec::new(),
            gradient_at: Vec::new(),
            cost_gradient: Vec::new(),
            jacobian: Vec::new(),
            best_feasible: None,
            least_violating: None,
        }),
        progress,
        label,
        started: Clock::now(),
    };
    let z0 = vec![0.0; VARIABLES];
    problem.ensure_value(&z0);
    let constraints = problem.tracker.borrow().values.len();
    let zb: Vec<(f64, f64)> = bounds(limits)
        .iter()
        .enumerate()
        .map(|(i, b)| ((b.0 - x0[i]) / scale[i], (b.1 - x0[i]) / scale[i]))
        .collect();
    let p = &problem;
    let objective = |z: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
        p.ensure_value(z);
        if let Some(g) = g {
            p.ensure_gradient(z);
            g.copy_from_slice(&p.tracker.borrow().cost_gradient);
        }
        p.tracker.borrow().cost
    };
    // slsqp wants c(z) ≤ 0; ours are ≥ 0.
    let callbacks: Vec<Box<Callback<'_>>> = (0..constraints)
        .map(|k| {
            Box::new(move |z: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
                p.ensure_value(z);
                if let Some(g) = g {
                    p.ensure_gradient(z);
                    let t = p.tracker.borrow();
                    let row = t.jacobian.get(k * VARIABLES..(k + 1) * VARIABLES);
                    for (gi, v) in g.iter_mut().zip(row.unwrap_or(&[])) {
                        *gi = -v;
                    }
                }
                -p.tracker
                    .borrow()
                    .values
                    .get(k)
                    .copied()
                    .unwrap_or(f64::NAN)
            }) as Box<Callback<'_>>
        })
        .collect();
    let refs: Vec<&Callback<'_>> = callbacks.iter().map(AsRef::as_ref).collect();
    let tolerances = slsqp::StopTols {
        ftol_rel: 1e-10,
        xtol_abs: vec![1e-7; VARIABLES],
        ..slsqp::StopTols::default()
    };
    let status = match slsqp::minimize(objective, &z0, &zb, &refs, (), max_evals, Some(tolerances))
    {
        Ok((s, _, _)) => format!("{s:?}"),
        Err((e, _, _)) => format!("{e:?}"),
    };
    let t = problem.tracker.borrow();
    let (x, cost, violation) = match (t.best_feasible, t.least_violating) {
        (Some((f, x)), _) => (x, f, 0.0),
        (None, Some((v, f, x))) => (x, f, v),
        (None, None) => (*x0, f64::NAN, f64::INFINITY),
    };
    RunResult {
        label: label.to_owned(),
        x,
        cost,
        violation,
        evaluations: t.evaluations,
        seconds: problem.started.elapsed().as_secs_f64(),
        status,
    }
}

/// The start of a run from a gait: its τ_g and p* from the initial-condition procedure and
/// the guard search (0.6 s and −0.02 m if it has none).
fn start_of(motion: &Motion, gait: &Gait, limits: &Limits) -> [f64; VARIABLES] {
    let (tau_end, start) = match motion.step(gait, 4, limits.horizon, 0.0) {
        Ok(s) => (s.tau_duration, s.start),
        Err(_) => (0.6, -0.02),
    };
    Variables {
        gait: *gait,
        tau_end,
        start,
    }
    .to_vector()
}

/// A stage: `starts` starts around `base` (start 0 is `base` itself; the others perturbed by
/// `rng`), each an SLSQP run polished by a second run from its best point.
#[allow(clippy::too_many_arguments)]
fn stage(
    motion: &Motion,
    limits: &Limits,
    settings: &SearchSettings,
    base: &Gait,
    starts: usize,
    rng: &mut ChaCha8Rng,
    name: &str,
    progress: Option<&ProgressBar>,
) -> Vec<RunResult> {
    let scale = scales();
    let b = bounds(limits);
    let mut results = Vec::new();
    for k in 0..starts {
        let mut x = Variables {
            gait: *base,
            tau_end: base.step_time,
            start: 0.0,
        }
        .to_vector();
        // Always draw, so start k's perturbation does not depend on `starts`.
        let draws: [f64; 21] = core::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let v: f64 = rng.random_range(settings.speed[0]..settings.speed[1]);
        if k > 0 {
            for (i, r) in draws.iter().enumerate() {
                x[i] += settings.spread * scale[i] * r;
            }
            x[0] = v;
        }
        for i in 0..21 {
            x[i] = x[i].clamp(b[i].0, b[i].1);
        }
        let gait = Variables::from_vector(&x).gait;
        let x0 = start_of(motion, &gait, limits);
        let first = run(
            motion,
            limits,
            &x0,
            settings.max_evals,
            &format!("{name} start {k}a"),
            progress,
        );
        report(&first, settings.progress, progress);
        let second = run(
            motion,
            limits,
            &first.x,
            settings.max_evals,
            &format!("{name} start {k}b"),
            progress,
        );
        report(&second, settings.progress, progress);
        results.push(first);
        results.push(second);
    }
    results
}

fn report(r: &RunResult, on: bool, progress: Option<&ProgressBar>) {
    if !on {
        return;
    }
    let line = format!(
        "  {}: {} after {} evaluations, {:.1} s: cost {:.6e}, violation {:.3e}, v_hip {:.4}",
        r.label, r.status, r.evaluations, r.seconds, r.cost, r.violation, r.x[0]
    );
    say(&line, progress);
}

/// Prints a line on stdout above the progress line (which stays on stderr).
fn say(line: &str, progress: Option<&ProgressBar>) {
    match progress {
        Some(bar) => bar.suspend(|| println!("{line}")),
        None => println!("{line}"),
    }
}

/// The whole search from `base`: the multistart under the first torque bound, then one
/// stage per further bound, each from the previous stage's best gait.
#[must_use]
pub fn search(
    motion: &Motion,
    limits: &Limits,
    settings: &SearchSettings,
    base: &Gait,
) -> SearchResult {
    let started = Clock::now();
    let progress = settings.progress.then(|| {
        let bar = ProgressBar::new_spinner();
        bar.set_style(
            ProgressStyle::with_template("{spinner} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar.enable_steady_tick(std::time::Duration::from_millis(250));
        bar
    });
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let mut stages: Vec<Stage> = Vec::new();
    let mut gait = *base;
    for i in 0..settings.stages() {
        let l = settings.stage_limits(limits, i);
        let torque = l.torque;
        let name = format!(
            "stage {i} ({torque} N·m, ḣ_R ≤ −{:.3} m/s)",
            l.touchdown_rate
        );
        let starts = if i == 0 { settings.starts } else { 1 };
        let runs = stage(
            motion,
            &l,
            settings,
            &gait,
            starts,
            &mut rng,
            &name,
            progress.as_ref(),
        );
        let Some(first) = runs.first() else {
            continue;
        };
        let best = runs.iter().fold(first.clone(), |b, r| {
            if r.at_least_as_good_as(&b) && r.key() != b.key() {
                r.clone()
            } else {
                b
            }
        });
        gait = best.variables().gait;
        if settings.progress {
            // The most violated group, named, when the stage ended infeasible.
            let worst = if best.violation > FEASIBLE {
                let c = evaluate_at(motion, &best.x, &l).constraints;
                c.groups
                    .iter()
                    .map(|g| (g.margin(), g.name.as_str()))
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .map_or_else(String::new, |(m, n)| format!(" (worst: {n}, {m:+.3})"))
            } else {
                String::new()
            };
            let line = format!(
                "{name}: best {} cost {:.6e}, violation {:.3e}{worst}, v_hip {:.5}; {:.1} s so far",
                best.label,
                best.cost,
                best.violation,
                best.x[0],
                started.elapsed().as_secs_f64()
            );
            say(&line, progress.as_ref());
        }
        stages.push(Stage { torque, runs, best });
    }
    if let Some(bar) = &progress {
        bar.finish_and_clear();
    }
    let evaluations = stages
        .iter()
        .flat_map(|s| s.runs.iter())
        .map(|r| r.evaluations)
        .sum();
    let best = stages.last().map_or_else(
        || RunResult {
            label: "no stage".into(),
            x: Variables {
                gait: *base,
                tau_end: base.step_time,
                start: 0.0,
            }
            .to_vector(),
            cost: f64::NAN,
            violation: f64::INFINITY,
            evaluations: 0,
            seconds: 0.0,
            status: "no stage".into(),
        },
        |s| s.best.clone(),
    );
    SearchResult {
        stages,
        best,
        evaluations,
        seconds: started.elapsed().as_secs_f64(),
    }
}
