//! The walk's figures: the thesis's Fig. 5.1 (outputs), 5.2 (torques) and 5.3 (the outputs
//! inside their CBF boundaries), the centre of pressure against the sole with the
//! relaxations, and the robot's own figures from [`super::robot`].

use controller::biped::{Kinematics, output};

use super::WalkRun;
use controller::walking::TickReport;
use plant::Sample;

use super::record::TickLog;
use super::robot::{self, Drawing};
use crate::plot::{Panel, PlotError, Series, colors, line_plot, panel_grid};

impl WalkRun {
    pub(super) fn figures(&self) -> Result<Vec<(String, String)>, PlotError> {
        let tag = format!(
            "{} ({}, {} of {} steps)",
            self.summary.name,
            self.summary.controller,
            self.summary.steps_completed,
            self.summary.steps_requested
        );
        // At most ~600 points per curve: as fine as a 600-pixel panel, and the SVGs stay
        // small enough to commit.
        let stride = self.ticks.len().div_ceil(600).max(1);
        let ticks: Vec<&TickLog> = self.ticks.iter().step_by(stride).collect();
        let series = |f: &dyn Fn(&TickLog) -> f64| -> Vec<(f64, f64)> {
            ticks.iter().map(|t| (t.t, f(t))).collect()
        };
        // The controller's view where only it has one (desired outputs, τ); NaN on a tick it
        // did not run.
        let report =
            |t: &TickLog, f: &dyn Fn(&TickReport) -> f64| t.report.as_ref().map_or(f64::NAN, f);
        // The plant's own state, what the robot did, at the same ticks.
        let samples: Vec<&Sample> = self.trajectory.samples.iter().step_by(stride).collect();
        let plant = |f: &dyn Fn(&Sample) -> f64| -> Vec<(f64, f64)> {
            samples.iter().map(|s| (s.t, f(s))).collect()
        };
        let outputs = controller::biped::WalkingOutputs::new(&self.model);
        let mut figures = Vec::new();

        // Fig. 5.1: desired (dashed) and actual outputs.
        let names = ["θ_sk", "θ_nsk", "δm_nsl", "θ_tor", "θ_nsf"];
        let actual: Vec<Vec<(f64, f64)>> = (0..5)
            .map(|i| plant(&|s| outputs.values(&s.state.q)[output::STANCE_KNEE + i]))
            .collect();
        let desired: Vec<Vec<(f64, f64)>> = (0..5)
            .map(|i| series(&|t| report(t, &|r| r.desired[i])))
            .collect();
        let hip_velocity = plant(&|s| outputs.rates(&s.state.qd)[output::HIP_POSITION]);
        let v_hip = self.settings.controller.gait.v_hip;
        let v_line = series(&|_| v_hip);
        let mut panels = vec![Panel {
            title: "hip velocity δṗ_hip (m/s)".into(),
            x_label: "t (s)",
            y_label: "m/s",
            series: vec![
                Series::solid("actual", &hip_velocity, colors::ACTUAL),
                Series::dashed("v_hip", &v_line, colors::DESIRED),
            ],
        }];
        for i in 0..5 {
            panels.push(Panel {
                title: format!("{} (rad)", names[i]),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("actual", &actual[i], colors::ACTUAL),
                    Series::dashed("desired", &desired[i], colors::DESIRED),
                ],
            });
        }
        figures.push((
            "walk_outputs.svg".into(),
            panel_grid(
                &format!("Fig. 5.1: desired and actual outputs — {tag}"),
                &panels,
                2,
            )?,
        ));

        // Fig. 5.2: torques.
        let joints = ["sa", "sk", "sh", "nsh", "nsk", "nsa"];
        let torques: Vec<Vec<(f64, f64)>> = (0..6).map(|j| plant(&|s| s.torques[j])).collect();
        let torque_series: Vec<Series> = torques
            .iter()
            .zip(joints)
            .zip(colors::CYCLE)
            .map(|((points, name), color)| Series::solid(name, points, color))
            .collect();
        figures.push((
            "walk_torques.svg".into(),
            line_plot(
                &format!("Fig. 5.2: joint torques — {tag}"),
                "t (s)",
                "N·m",
                &torque_series,
            )?,
        ));

        // Fig. 5.3: the constrained outputs inside their boundaries.
        let boundaries = self.settings.controller.boundaries;
        let barrier = &self.settings.controller.barriers;
        let foot_path: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| {
                let k = Kinematics::at_rest(&s.state.q);
                (
                    self.model.swing_foot_ahead(&k).value,
                    self.model.swing_height(&k).value,
                )
            })
            .collect();
        let x_range = foot_path
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.0), hi.max(p.0))
            });
        let xs: Vec<f64> = (0..=200)
            .map(|i| x_range.0 + (x_range.1 - x_range.0) * f64::from(i) / 200.0)
            .collect();
        let lower: Vec<(f64, f64)> = xs.iter().map(|&x| (x, boundaries.lower(x)[0])).collect();
        let upper: Vec<(f64, f64)> = xs.iter().map(|&x| (x, boundaries.upper(x)[0])).collect();
        let knee = plant(&|s| outputs.values(&s.state.q)[output::STANCE_KNEE]);
        let zero = series(&|_| 0.0);
        let slope = plant(&|s| outputs.values(&s.state.q)[output::SWING_SLOPE]);
        let slope_bound = series(&|t| {
            report(t, &|r| {
                1.0 / (1.0 + barrier.c_nsl * r.tau) + barrier.k_nsl + r.desired[2]
            })
        });
        let v_max = series(&|_| barrier.v_max);
        let panels = vec![
            Panel {
                title: "CBF2, CBF3: swing sole height h_R against f_l, f_u".into(),
                x_label: "x_foot (m)",
                y_label: "m",
                series: vec![
                    Series::solid("h_R", &foot_path, colors::ACTUAL),
                    Series::dashed("f_l", &lower, colors::BOUND),
                    Series::dashed("f_u", &upper, colors::DESIRED),
                ],
            },
            Panel {
                title: "CBF1: hip velocity ≤ V_max".into(),
                x_label: "t (s)",
                y_label: "m/s",
                series: vec![
                    Series::solid("δṗ_hip", &hip_velocity, colors::ACTUAL),
                    Series::dashed("V_max", &v_max, colors::BOUND),
                ],
            },
            Panel {
                title: "CBF4: stance knee θ_sk ≥ 0".into(),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("θ_sk", &knee, colors::ACTUAL),
                    Series::dashed("0", &zero, colors::BOUND),
                ],
            },
            Panel {
                title: "CBF5: swing slope below its bound".into(),
                x_label: "t (s)",
                y_label: "rad",
                series: vec![
                    Series::solid("δm_nsl", &slope, colors::ACTUAL),
                    Series::dashed("bound", &slope_bound, colors::BOUND),
                ],
            },
        ];
        figures.push((
            "walk_barriers.svg".into(),
            panel_grid(
                &format!("Fig. 5.3: outputs inside their CBF boundaries — {tag}"),
                &panels,
                2,
            )?,
        ));

        // Centre of pressure against the sole, and the relaxations.
        let foot = self.model.parameters().foot;
        let cop: Vec<(f64, f64)> = self
            .trajectory
            .samples
            .iter()
            .step_by(stride)
            .map(|s| {
                (
                    s.t,
                    s.wrench
                        .center_of_pressure(foot.ankle_height)
                        .unwrap_or(f64::NAN),
                )
            })
            .collect();
        let toe = series(&|_| foot.toe);
        let heel = series(&|_| -foot.heel);
        let delta: Vec<Vec<(f64, f64)>> = (0..3)
            .map(|i| {
                series(&|t| {
                    t.report
                        .and_then(|r| r.relaxations)
                        .map_or(f64::NAN, |d| (d[i].abs() + 1e-12).log10())
                })
            })
            .collect();
        let panels = vec![
            Panel {
                title: "centre of pressure (plant), m ahead of the ankle".into(),
                x_label: "t (s)",
                y_label: "m",
                series: vec![
                    Series::solid("CoP", &cop, colors::ACTUAL),
                    Series::dashed("toe", &toe, colors::BOUND),
                    Series::dashed("heel", &heel, colors::SECOND),
                ],
            },
            Panel {
                title: "CLF relaxations log10(|δ| + 1e-12)".into(),
                x_label: "t (s)",
                y_label: "log10",
                series: vec![
                    Series::solid("δ1", &delta[0], colors::CYCLE[0]),
                    Series::solid("δ2", &delta[1], colors::CYCLE[1]),
                    Series::solid("δ3", &delta[2], colors::CYCLE[2]),
                ],
            },
        ];
        let drawing = Drawing {
            model: &self.model,
            samples: &self.trajectory.samples,
            name: &self.summary.name,
            steps_completed: self.summary.steps_completed,
        };
        figures.push((
            "walk_phase_portraits.svg".into(),
            robot::phase_portraits(&drawing)?,
        ));
        if self.summary.steps_completed > 0 {
            figures.push((
                "walk_gait_tiles.svg".into(),
                robot::gait_tiles(&drawing, None, 9)?,
            ));
        }
        figures.push((
            "walk_animation.svg".into(),
            robot::animation(&drawing, &self.settings.controller.boundaries, 20.0)?,
        ));
        figures.push((
            "walk_contact.svg".into(),
            panel_grid(
                &format!("Centre of pressure and relaxations — {tag}"),
                &panels,
                1,
            )?,
        ));
        Ok(figures)
    }
}
