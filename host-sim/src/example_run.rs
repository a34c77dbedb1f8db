//! The thesis's section 2.5 example run as a user runs it: the [`ExampleController`] at a
//! fixed control rate with a zero-order hold, the plant integrated between ticks, every QP
//! also solved by Clarabel, and the run written out as CSV, SVG plots and a summary.
//!
//! # Integrator
//!
//! Between ticks u is constant, so the plant ẋ₁ = x₁² + x₂, ẋ₂ = x₁x₂ + x₁ + (1 + x₁²)u is
//! a smooth polynomial vector field on each interval: classical RK4 at a fixed sub-step
//! (default 10 per tick, 0.1 ms) has local error O(h⁵) with no discontinuity inside a step
//! to resolve, and the fixed grid keeps the control ticks exactly on the step boundaries.
//! The test `sub_step_halving_changes_nothing_measurable` checks the choice by halving h.

use std::fmt;
use std::io::Write;
use std::path::Path;

use controller::example::{ExampleController, ExampleParameters, plant_derivative};

use crate::plot::{Series, colors, line_plot};
use crate::qp_oracle::{self, OracleStatus};

/// How to run the example.
#[derive(Clone, Copy, Debug)]
pub struct ExampleRunSettings {
    /// Simulated time, s.
    pub duration: f64,
    /// Control ticks per second.
    pub control_rate: f64,
    /// RK4 sub-steps per tick.
    pub substeps: usize,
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
            control_rate: 1000.0,
            substeps: 10,
            initial_state: [0.0, 0.0],
            cross_check: true,
            parameters: ExampleParameters::default(),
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
    /// Clarabel's u for the same QP (NaN when not cross-checked).
    pub u_clarabel: f64,
    /// qp-lite's active-set changes.
    pub iterations: u32,
    /// Whether the controller reported a fault (and held its input).
    pub fault: bool,
}

/// The figures a user checks after a run.
#[derive(Clone, Copy, Debug)]
pub struct ExampleSummary {
    /// Barriers on or off.
    pub barriers: bool,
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
    /// max |u_qp-lite − u_Clarabel| over the ticks (NaN if not cross-checked).
    pub largest_clarabel_difference: f64,
    /// Ticks where Clarabel did not report Solved.
    pub clarabel_failures: usize,
    /// Ticks where the controller held its input.
    pub faults: usize,
    /// Mean qp-lite active-set changes per tick.
    pub mean_iterations: f64,
}

impl fmt::Display for ExampleSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mode = if self.barriers {
            "CLF-CBF-QP"
        } else {
            "CLF-QP (no barriers)"
        };
        writeln!(f, "section 2.5 example, {mode}, {} ticks", self.ticks)?;
        writeln!(f, "  max x1                   {:+.6}", self.x1_max)?;
        writeln!(f, "  min x1                   {:+.6}", self.x1_min)?;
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
            "  RMS x1 - y_d             {:.6e}",
            self.rms_tracking_error
        )?;
        writeln!(
            f,
            "  RMS x1 - y_d after 5 s   {:.6e}",
            self.rms_tracking_error_after_5s
        )?;
        writeln!(f, "  largest |u|              {:.6}", self.largest_input)?;
        writeln!(
            f,
            "  largest |u - u_Clarabel| {:.3e} ({} Clarabel failures)",
            self.largest_clarabel_difference, self.clarabel_failures
        )?;
        writeln!(f, "  controller faults        {}", self.faults)?;
        write!(f, "  mean qp-lite iterations  {:.3}", self.mean_iterations)
    }
}

/// A finished run.
pub struct ExampleRun {
    /// One record per tick.
    pub records: Vec<TickRecord>,
    /// The summary figures.
    pub summary: ExampleSummary,
}

fn rk4(x: [f64; 2], u: f64, h: f64) -> [f64; 2] {
    let shifted = |k: [f64; 2], s: f64| [x[0] + s * k[0], x[1] + s * k[1]];
    let k1 = plant_derivative(x, u);
    let k2 = plant_derivative(shifted(k1, h / 2.0), u);
    let k3 = plant_derivative(shifted(k2, h / 2.0), u);
    let k4 = plant_derivative(shifted(k3, h), u);
    [
        x[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
        x[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
    ]
}

/// Runs the example. Errors only on invalid settings.
pub fn run(settings: &ExampleRunSettings) -> Result<ExampleRun, String> {
    let mut controller = ExampleController::new(settings.parameters).map_err(|e| e.to_string())?;
    if !(settings.duration > 0.0 && settings.control_rate > 0.0 && settings.substeps > 0) {
        return Err("duration, control rate and sub-steps must be positive".into());
    }
    let dt = 1.0 / settings.control_rate;
    let h = dt / settings.substeps as f64;
    let ticks = (settings.duration * settings.control_rate).round() as usize;
    let bound = settings.parameters.bound;

    let mut x = settings.initial_state;
    let mut records = Vec::with_capacity(ticks);
    let (mut x1_max, mut x1_min) = (x[0], x[0]);
    let mut clarabel_failures = 0;
    for k in 0..ticks {
        let t = k as f64 * dt;
        let out = controller.update(t, x);
        let mut u_clarabel = f64::NAN;
        if let (true, Some(tick)) = (settings.cross_check, out.tick) {
            let oracle = qp_oracle::solve(&tick.problem, qp_oracle::reference_settings());
            if oracle.status == OracleStatus::Solved {
                u_clarabel = oracle.x[0];
            } else {
                clarabel_failures += 1;
            }
        }
        records.push(TickRecord {
            t,
            x,
            u: out.u,
            delta: out.delta,
            desired: settings.parameters.desired(t)[0],
            barriers: out.tick.map_or([f64::NAN; 2], |tick| tick.barrier_values),
            clf_value: out.tick.map_or(f64::NAN, |tick| tick.clf_value),
            u_clarabel,
            iterations: out.iterations,
            fault: out.fault.is_some(),
        });
        for _ in 0..settings.substeps {
            x = rk4(x, out.u, h);
            x1_max = x1_max.max(x[0]);
            x1_min = x1_min.min(x[0]);
        }
    }

    let rms = |from: f64| {
        let errors: Vec<f64> = records
            .iter()
            .filter(|r| r.t >= from)
            .map(|r| r.x[0] - r.desired)
            .collect();
        (errors.iter().map(|e| e * e).sum::<f64>() / errors.len().max(1) as f64).sqrt()
    };
    let largest_clarabel_difference = if settings.cross_check {
        records
            .iter()
            .filter(|r| !r.fault)
            .map(|r| (r.u - r.u_clarabel).abs())
            .fold(0.0, |a: f64, d| if d.is_nan() { a } else { a.max(d) })
    } else {
        f64::NAN
    };
    let summary = ExampleSummary {
        barriers: settings.parameters.barriers,
        ticks,
        x1_max,
        x1_min,
        smallest_margin: (bound - x1_max).min(x1_min + bound),
        rms_tracking_error: rms(0.0),
        rms_tracking_error_after_5s: rms(5.0),
        largest_input: records.iter().map(|r| r.u.abs()).fold(0.0, f64::max),
        largest_clarabel_difference,
        clarabel_failures,
        faults: records.iter().filter(|r| r.fault).count(),
        mean_iterations: records.iter().map(|r| f64::from(r.iterations)).sum::<f64>()
            / ticks.max(1) as f64,
    };
    Ok(ExampleRun { records, summary })
}

impl ExampleRun {
    /// Writes `example.csv` (one row per tick) into `dir`.
    pub fn write_csv(&self, dir: &Path, name: &str) -> std::io::Result<()> {
        let mut out = std::io::BufWriter::new(std::fs::File::create(dir.join(name))?);
        writeln!(
            out,
            "t,x1,x2,u,delta,y_d,b_lower,b_upper,v_clf,u_clarabel,qp_iterations,fault"
        )?;
        for r in &self.records {
            writeln!(
                out,
                "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{}",
                r.t,
                r.x[0],
                r.x[1],
                r.u,
                r.delta,
                r.desired,
                r.barriers[0],
                r.barriers[1],
                r.clf_value,
                r.u_clarabel,
                r.iterations,
                u8::from(r.fault)
            )?;
        }
        out.flush()
    }

    /// Writes the three panels of the thesis's Fig. 2.1 as SVG files into `dir`, with
    /// `prefix` before each name: (a) x₁ and y_d with the bounds, (b) u, (c) the barriers.
    pub fn write_plots(
        &self,
        dir: &Path,
        prefix: &str,
        bound: f64,
    ) -> Result<(), Box<dyn std::error::Error>> {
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
        let x1 = series(&|r| r.x[0]);
        let desired = series(&|r| r.desired);
        let t_end = self.records.last().map_or(0.0, |r| r.t);
        let upper = [(0.0, bound), (t_end, bound)];
        let lower = [(0.0, -bound), (t_end, -bound)];
        line_plot(
            &dir.join(format!("{prefix}outputs.svg")),
            "(a) output x1 and desired y_d = 0.5 sin t",
            "t (s)",
            "x1",
            &[
                Series {
                    label: "x1",
                    points: &x1,
                    color: colors::ACTUAL,
                    dashed: false,
                },
                Series {
                    label: "y_d",
                    points: &desired,
                    color: colors::DESIRED,
                    dashed: true,
                },
                Series {
                    label: "±0.4",
                    points: &upper,
                    color: colors::BOUND,
                    dashed: true,
                },
                Series {
                    label: "",
                    points: &lower,
                    color: colors::BOUND,
                    dashed: true,
                },
            ],
        )?;
        let u = series(&|r| r.u);
        line_plot(
            &dir.join(format!("{prefix}input.svg")),
            "(b) input u",
            "t (s)",
            "u",
            &[Series {
                label: "u",
                points: &u,
                color: colors::ACTUAL,
                dashed: false,
            }],
        )?;
        if self.summary.barriers {
            let b_lower = series(&|r| r.barriers[0]);
            let b_upper = series(&|r| r.barriers[1]);
            line_plot(
                &dir.join(format!("{prefix}barriers.svg")),
                "(c) barriers B_l (x1 >= -0.4) and B_u (x1 <= 0.4)",
                "t (s)",
                "B",
                &[
                    Series {
                        label: "B_l",
                        points: &b_lower,
                        color: colors::ACTUAL,
                        dashed: false,
                    },
                    Series {
                        label: "B_u",
                        points: &b_upper,
                        color: colors::SECOND,
                        dashed: false,
                    },
                ],
            )?;
        }
        Ok(())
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
                substeps,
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
