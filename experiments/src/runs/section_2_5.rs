//! The thesis's section 2.5 example run as a user runs it: the [`ExampleController`] on the
//! fixed-rate control loop with a zero-order hold, the plant integrated between ticks by
//! the project's RK4, every QP also solved by Clarabel, and the run written out as CSV,
//! SVG plots and a summary, each recording the parameters that made it.
//!
//! Between ticks u is constant, so the plant ẋ₁ = x₁² + x₂, ẋ₂ = x₁x₂ + x₁ + (1 + x₁²)u is a
//! smooth polynomial vector field on each interval: RK4 at a fixed sub-step (default 10 per
//! tick, 0.1 ms) has local error O(h⁵) with nothing inside a step to resolve. The test
//! `sub_step_halving_changes_nothing_measurable` checks the choice by halving h.

use std::convert::Infallible;
use std::fmt;
use std::fmt::Write as _;

use controller::ParameterError;
use controller::example::{ExampleController, ExampleParameters, plant_derivative};
use controller::integrate::rk4_step;

use crate::error::RunError;
use crate::output::RunFiles;
use crate::plot::{Series, colors, line_plot};
use plant::control_loop::{Advance, ControlClock, Plant, run_fixed_rate};
use qp_oracle::{self as oracle, OracleStatus};

/// How to run the example.
#[derive(Clone, Copy, Debug)]
pub struct ExampleRunSettings {
    /// Simulated time, s.
    pub duration: f64,
    /// Control rate and RK4 sub-steps per tick.
    pub clock: ControlClock,
    /// Initial state (x₁, x₂).
    pub initial_state: [f64; 2],
    /// Solve every QP with Clarabel too.
    pub cross_check: bool,
    /// The controller's parameters.
    pub parameters: ExampleParameters,
}

impl Default for ExampleRunSettings {
    fn default() -> Self {
        Self {
            duration: 20.0,
            clock: ControlClock::DEFAULT,
            initial_state: [0.0, 0.0],
            cross_check: true,
            parameters: ExampleParameters::default(),
        }
    }
}

impl ExampleRunSettings {
    /// Checks the run's own settings (the controller checks its parameters).
    pub fn validate(&self) -> Result<usize, ParameterError> {
        self.clock.validate()?;
        for x in self.initial_state {
            ParameterError::require_finite("initial_state", x)?;
        }
        self.clock.ticks_in(self.duration)
    }

    /// Every value the run used, one `name = value` per line: the summary's header and the
    /// CSV's comment, so that two runs' files can always be told apart.
    #[must_use]
    pub fn describe(&self) -> String {
        let p = &self.parameters;
        let mut text = String::new();
        let mut line = |name: &str, value: String| {
            let _ = writeln!(text, "{name} = {value}");
        };
        line(
            "mode",
            if p.barriers {
                "CLF-CBF-QP"
            } else {
                "CLF-QP (no barriers)"
            }
            .into(),
        );
        line("duration_s", self.duration.to_string());
        line("control_rate_hz", self.clock.rate.to_string());
        line("rk4_substeps", self.clock.substeps.to_string());
        line(
            "initial_state",
            format!("[{}, {}]", self.initial_state[0], self.initial_state[1]),
        );
        line("p_clf", p.p_clf.to_string());
        line("k_c", p.k_c.to_string());
        line("epsilon_c", p.epsilon_c.to_string());
        line("gamma_lower", p.gamma_lower.to_string());
        line("gamma_upper", p.gamma_upper.to_string());
        line("bound", p.bound.to_string());
        line(
            "reference",
            format!("{} sin({} t)", p.amplitude, p.frequency),
        );
        line("clarabel_cross_check", self.cross_check.to_string());
        text
    }

    /// A short tag of what differs between the figures users compare (mode and γ), for
    /// titles.
    #[must_use]
    pub fn title_tag(&self) -> String {
        let p = &self.parameters;
        if p.barriers {
            if p.gamma_lower == p.gamma_upper {
                format!("CLF-CBF-QP, γ = {}", p.gamma_lower)
            } else {
                format!(
                    "CLF-CBF-QP, γ_l = {}, γ_u = {}",
                    p.gamma_lower, p.gamma_upper
                )
            }
        } else {
            "CLF-QP, no barriers".into()
        }
    }
}

/// One control tick of the run.
#[derive(Clone, Copy, Debug)]
pub struct TickRecord {
    /// Time of the tick, s.
    pub t: f64,
    /// State at the tick.
    pub x: [f64; 2],
    /// Input applied until the next tick.
    pub u: f64,
    /// CLF relaxation.
    pub delta: f64,
    /// y_d(t).
    pub desired: f64,
    /// B_l and B_u (NaN without barriers).
    pub barriers: [f64; 2],
    /// V* of the CLF.
    pub clf_value: f64,
    /// Clarabel's u for the same QP (`None` when not cross-checked or not solved).
    pub u_clarabel: Option<f64>,
    /// qp-lite's active-set changes.
    pub iterations: u32,
    /// Whether the controller reported a fault (and held its input).
    pub fault: bool,
}

/// What the Clarabel cross-check found, when it ran.
#[derive(Clone, Copy, Debug)]
pub struct CrossCheck {
    /// max |u_qp-lite − u_Clarabel| over the ticks Clarabel solved.
    pub largest_difference: f64,
    /// Ticks where Clarabel, at its 1e-13 reference tolerances, did not report a solution.
    pub clarabel_failures: usize,
    /// The first of them: its time and Clarabel's status.
    pub first_failure: Option<(f64, qp_oracle::ClarabelStatus)>,
    /// On those ticks, Clarabel again at its own default tolerances (1e-8): how many it
    /// solved, and the largest |u_qp-lite − u_Clarabel| there.
    pub fallback: (usize, f64),
}

/// The figures a user checks after a run.
#[derive(Clone, Debug)]
pub struct ExampleSummary {
    /// The settings, as [`ExampleRunSettings::describe`] gives them.
    pub parameters: String,
    /// Ticks simulated.
    pub ticks: usize,
    /// Largest and smallest x₁ over every sub-step.
    pub x1_max: f64,
    /// See `x1_max`.
    pub x1_min: f64,
    /// bound − |x₁| at its smallest over every sub-step (negative: the bound was left).
    pub smallest_margin: f64,
    /// RMS of x₁ − y_d over the whole run and after 5 s.
    pub rms_tracking_error: f64,
    /// See `rms_tracking_error`.
    pub rms_tracking_error_after_5s: f64,
    /// max |u|.
    pub largest_input: f64,
    /// The Clarabel comparison, `None` with `--no-clarabel`.
    pub cross_check: Option<CrossCheck>,
    /// Ticks where the controller held its input.
    pub faults: usize,
    /// Mean qp-lite active-set changes per tick.
    pub mean_iterations: f64,
}

impl fmt::Display for ExampleSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "section 2.5 example, {} ticks", self.ticks)?;
        for line in self.parameters.lines() {
            writeln!(f, "  {line}")?;
        }
        writeln!(f, "results")?;
        writeln!(f, "  max x1                    {:+.6}", self.x1_max)?;
        writeln!(f, "  min x1                    {:+.6}", self.x1_min)?;
        writeln!(
            f,
            "  smallest margin to ±bound {:+.6e}{}",
            self.smallest_margin,
            if self.smallest_margin < 0.0 {
                "  (bound left)"
            } else {
                ""
            }
        )?;
        writeln!(
            f,
            "  RMS x1 - y_d              {:.6e}",
            self.rms_tracking_error
        )?;
        writeln!(
            f,
            "  RMS x1 - y_d after 5 s    {:.6e}",
            self.rms_tracking_error_after_5s
        )?;
        writeln!(f, "  largest |u|               {:.6}", self.largest_input)?;
        match &self.cross_check {
            Some(check) => {
                writeln!(
                    f,
                    "  largest |u - u_Clarabel|  {:.3e} over the ticks Clarabel solved",
                    check.largest_difference
                )?;
                write!(f, "  Clarabel unsolved ticks   {}", check.clarabel_failures)?;
                match check.first_failure {
                    Some((t, status)) => writeln!(
                        f,
                        " at 1e-13 (first at t = {t:.3} s: {status:?}); at Clarabel's default \
                         1e-8 it solved {} of them, |u - u_Clarabel| <= {:.3e}",
                        check.fallback.0, check.fallback.1
                    )?,
                    None => writeln!(f)?,
                }
            }
            None => writeln!(f, "  largest |u - u_Clarabel|  not checked (--no-clarabel)")?,
        }
        writeln!(f, "  controller faults         {}", self.faults)?;
        write!(f, "  mean qp-lite iterations   {:.3}", self.mean_iterations)
    }
}

/// A finished run.
pub struct ExampleRun {
    /// The settings it ran with.
    pub settings: ExampleRunSettings,
    /// One record per tick.
    pub records: Vec<TickRecord>,
    /// The summary figures.
    pub summary: ExampleSummary,
}

/// The example's plant, tracking the extremes of x₁ over every sub-step.
struct ExamplePlant {
    x1_range: [f64; 2],
}

impl Plant for ExamplePlant {
    type State = [f64; 2];
    type Input = f64;
    type Stop = Infallible;

    fn advance(
        &mut self,
        _t: f64,
        x: &mut [f64; 2],
        u: &mut f64,
        h: f64,
    ) -> Result<Advance, Infallible> {
        *x = rk4_step(x, h, |x| Ok::<_, Infallible>(plant_derivative(*x, *u)))?;
        self.x1_range = [self.x1_range[0].min(x[0]), self.x1_range[1].max(x[0])];
        Ok(Advance::full(h))
    }
}

/// Runs the example. Errors only on invalid settings or parameters.
pub fn run(settings: &ExampleRunSettings) -> Result<ExampleRun, RunError> {
    let ticks = settings.validate()?;
    let mut controller = ExampleController::new(settings.parameters)?;
    let bound = settings.parameters.bound;
    let mut x = settings.initial_state;
    let mut plant = ExamplePlant {
        x1_range: [x[0], x[0]],
    };
    let mut records = Vec::with_capacity(ticks);
    let mut clarabel_failures = 0;
    let mut first_failure = None;
    let mut fallback = (0, 0.0_f64);
    let finished = run_fixed_rate(&mut plant, &settings.clock, ticks, &mut x, |_, _, t, x| {
        let out = controller.update(t, *x);
        let mut u_clarabel = None;
        if let (true, Some(tick)) = (settings.cross_check, out.tick) {
            let oracle = oracle::solve(&tick.problem, oracle::reference_settings());
            if oracle.status == OracleStatus::Solved {
                u_clarabel = oracle.x.first().copied();
            } else {
                clarabel_failures += 1;
                first_failure.get_or_insert((t, oracle.raw_status));
                let again = oracle::solve(&tick.problem, oracle::default_settings());
                if let (OracleStatus::Solved, Some(u)) = (again.status, again.x.first()) {
                    fallback = (fallback.0 + 1, fallback.1.max((out.u - u).abs()));
                }
            }
        }
        records.push(TickRecord {
            t,
            x: *x,
            u: out.u,
            delta: out.delta,
            desired: settings.parameters.desired(t)[0],
            barriers: out.tick.map_or([f64::NAN; 2], |tick| tick.barrier_values),
            clf_value: out.tick.map_or(f64::NAN, |tick| tick.clf_value),
            u_clarabel,
            iterations: out.iterations,
            fault: out.fault.is_some(),
        });
        Ok(out.u)
    });
    if let Err(stopped) = finished {
        match stopped.reason {}
    }

    let rms = |from: f64| {
        let errors: Vec<f64> = records
            .iter()
            .filter(|r| r.t >= from)
            .map(|r| r.x[0] - r.desired)
            .collect();
        (errors.iter().map(|e| e * e).sum::<f64>() / errors.len().max(1) as f64).sqrt()
    };
    let cross_check = settings.cross_check.then(|| CrossCheck {
        largest_difference: records
            .iter()
            .filter(|r| !r.fault)
            .filter_map(|r| r.u_clarabel.map(|u| (r.u - u).abs()))
            .fold(0.0, f64::max),
        clarabel_failures,
        first_failure,
        fallback,
    });
    let [x1_min, x1_max] = plant.x1_range;
    let summary = ExampleSummary {
        parameters: settings.describe(),
        ticks,
        x1_max,
        x1_min,
        smallest_margin: (bound - x1_max).min(x1_min + bound),
        rms_tracking_error: rms(0.0),
        rms_tracking_error_after_5s: rms(5.0),
        largest_input: records.iter().map(|r| r.u.abs()).fold(0.0, f64::max),
        cross_check,
        faults: records.iter().filter(|r| r.fault).count(),
        mean_iterations: records.iter().map(|r| f64::from(r.iterations)).sum::<f64>()
            / ticks.max(1) as f64,
    };
    Ok(ExampleRun {
        settings: *settings,
        records,
        summary,
    })
}

impl ExampleRun {
    /// The CSV text: a comment header with every parameter, then one row per tick.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::new();
        for line in self.settings.describe().lines() {
            let _ = writeln!(out, "# {line}");
        }
        let _ = writeln!(
            out,
            "t,x1,x2,u,delta,y_d,b_lower,b_upper,v_clf,u_clarabel,qp_iterations,fault"
        );
        for r in &self.records {
            let clarabel = r.u_clarabel.map_or(String::new(), |u| format!("{u:e}"));
            let _ = writeln!(
                out,
                "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{clarabel},{},{}",
                r.t,
                r.x[0],
                r.x[1],
                r.u,
                r.delta,
                r.desired,
                r.barriers[0],
                r.barriers[1],
                r.clf_value,
                r.iterations,
                u8::from(r.fault)
            );
        }
        out
    }

    /// The stem of this run's file names: `example`, or `example_no_cbf` without barriers.
    #[must_use]
    pub fn stem(&self) -> &'static str {
        if self.settings.parameters.barriers {
            "example"
        } else {
            "example_no_cbf"
        }
    }

    /// Writes `{stem}_summary.txt`, the panels of the thesis's Fig. 2.1 as SVG — (a) x₁
    /// and y_d with the bounds, (b) u, (c) the barriers (with barriers only) — and, if
    /// `with_csv`, `{stem}.csv` into `files`. Returns the names written. Every file is made
    /// before the first is written.
    pub fn write(&self, files: &mut RunFiles, with_csv: bool) -> Result<Vec<String>, RunError> {
        let stem = self.stem();
        let name = |suffix: &str| format!("{stem}{suffix}");
        let mut out = Vec::new();
        if with_csv {
            out.push((name(".csv"), self.csv()));
        }
        out.push((name("_summary.txt"), format!("{}\n", self.summary)));
        // At most ~2,000 points per curve: finer than the figure's pixels, and the SVG stays
        // small enough to commit.
        let stride = (self.records.len() / 2000).max(1);
        let series = |f: &dyn Fn(&TickRecord) -> f64| -> Vec<(f64, f64)> {
            self.records
                .iter()
                .step_by(stride)
                .map(|r| (r.t, f(r)))
                .collect()
        };
        let tag = self.settings.title_tag();
        let bound = self.settings.parameters.bound;
        let x1 = series(&|r| r.x[0]);
        let desired = series(&|r| r.desired);
        let t_end = self.records.last().map_or(0.0, |r| r.t);
        let upper = [(0.0, bound), (t_end, bound)];
        let lower = [(0.0, -bound), (t_end, -bound)];
        let bound_label = format!("±{bound}");
        let svg = line_plot(
            &format!("(a) x1 and y_d = 0.5 sin t ({tag})"),
            "t (s)",
            "x1",
            &[
                Series::solid("x1", &x1, colors::ACTUAL),
                Series::dashed("y_d", &desired, colors::DESIRED),
                Series::dashed(&bound_label, &upper, colors::BOUND),
                Series::dashed("", &lower, colors::BOUND),
            ],
        )?;
        out.push((name("_outputs.svg"), svg));
        let u = series(&|r| r.u);
        let svg = line_plot(
            &format!("(b) input u ({tag})"),
            "t (s)",
            "u",
            &[Series::solid("u", &u, colors::ACTUAL)],
        )?;
        out.push((name("_input.svg"), svg));
        if self.settings.parameters.barriers {
            let b_lower = series(&|r| r.barriers[0]);
            let b_upper = series(&|r| r.barriers[1]);
            let svg = line_plot(
                &format!("(c) barriers B_l (x1 >= -{bound}) and B_u (x1 <= {bound}) ({tag})"),
                "t (s)",
                "B",
                &[
                    Series::solid("B_l", &b_lower, colors::ACTUAL),
                    Series::solid("B_u", &b_upper, colors::SECOND),
                ],
            )?;
            out.push((name("_barriers.svg"), svg));
        }
        Ok(files.write_texts(out)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Halving the RK4 sub-step changes the closed-loop state by far less than anything the
    /// summary reports, so the integrator is not what the figures measure.
    #[test]
    fn sub_step_halving_changes_nothing_measurable() {
        let short = |substeps| {
            let settings = ExampleRunSettings {
                duration: 3.0,
                clock: ControlClock {
                    rate: 1000.0,
                    substeps,
                },
                cross_check: false,
                ..ExampleRunSettings::default()
            };
            run(&settings).unwrap().records.last().unwrap().x
        };
        let (coarse, fine) = (short(10), short(20));
        let difference = (coarse[0] - fine[0]).abs().max((coarse[1] - fine[1]).abs());
        assert!(difference < 1e-10, "{difference:e}");
    }
}
