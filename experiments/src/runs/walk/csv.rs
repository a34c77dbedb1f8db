//! The walk's per-tick CSV (`walk.csv`, its columns in `docs/walk_csv.md`): one row per
//! control tick with the state, torques, wrenches, barriers, relaxations and statuses, for
//! plotting elsewhere. A plain CSV: one header row whose names carry their units, no
//! comment lines; the run that made it is its directory's `summary.json`.

use controller::biped::{COORDINATE_KEYS, Joint};
use controller::walking::layout::Barrier;

use super::WalkRun;

/// The unit of a barrier's margin h − k, for its column's name.
fn margin_unit(barrier: Barrier) -> &'static str {
    match barrier {
        Barrier::HipVelocity => "mps",
        Barrier::FootAboveLower | Barrier::FootBelowUpper => "m",
        Barrier::StanceKnee | Barrier::SwingSlope => "rad",
    }
}

/// The unit of coordinate `i` of q, and of q̇.
fn coordinate_units(i: usize) -> (&'static str, &'static str) {
    if i < 2 {
        ("m", "mps")
    } else {
        ("rad", "radps")
    }
}

/// A value as the CSV writes it: shortest round-trip exponent form, empty when absent.
fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v:e}"))
}

impl WalkRun {
    /// The per-tick CSV.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut header = vec!["t_s".to_owned(), "step".to_owned()];
        for (i, key) in COORDINATE_KEYS.iter().enumerate() {
            header.push(format!("q_{key}_{}", coordinate_units(i).0));
        }
        for (i, key) in COORDINATE_KEYS.iter().enumerate() {
            header.push(format!("qd_{key}_{}", coordinate_units(i).1));
        }
        header.extend(Joint::ALL.map(|j| format!("u_{}_nm", j.key())));
        header.extend(["qp_f_x_n", "qp_f_z_n", "qp_m_y_nm"].map(String::from));
        header.extend(
            ["plant_f_x_n", "plant_f_z_n", "plant_m_y_nm", "plant_cop_m"].map(String::from),
        );
        for b in Barrier::ALL {
            header.push(format!("{}_margin_{}", b.name(), margin_unit(b)));
            header.push(format!("{}_b", b.name()));
        }
        header.extend(["clf1_delta", "clf2_delta", "clf3_delta"].map(String::from));
        header.extend(["clf1_v", "clf2_v", "clf3_v", "tau_s"].map(String::from));
        header.extend(
            [
                "status",
                "qp_status",
                "qp_iterations",
                "clarabel_relative_difference",
            ]
            .map(String::from),
        );
        header.extend(Joint::ALL.map(|j| format!("plant_qd_{}_radps", j.key())));
        header.extend(
            [
                "robot_status",
                "supervisor",
                "stance_leg",
                "touchdown",
                "landing_height_m",
            ]
            .map(String::from),
        );
        let mut out = header.join(",");
        out.push('\n');
        let foot = self.model.parameters().foot;
        for (i, tick) in self.ticks.iter().enumerate() {
            let sample = self.trajectory.samples.get(i);
            let mut row: Vec<String> = vec![format!("{}", tick.t), tick.step.to_string()];
            row.extend(tick.state.q.iter().map(|v| format!("{v:e}")));
            row.extend(tick.state.qd.iter().map(|v| format!("{v:e}")));
            match tick.torques() {
                Some(u) => row.extend(u.iter().map(|v| format!("{v:e}"))),
                None => row.extend(std::iter::repeat_n(String::new(), 6)),
            }
            let r = tick.report.as_ref();
            let wrench = r.and_then(|r| r.wrench).map_or([None; 3], |w| w.map(Some));
            row.extend(wrench.map(cell));
            match sample {
                Some(s) => {
                    row.extend(s.wrench.constraint_order().iter().map(|v| format!("{v:e}")));
                    row.push(cell(s.wrench.center_of_pressure(foot.ankle_height)));
                }
                None => row.extend(std::iter::repeat_n(String::new(), 4)),
            }
            for b in 0..5 {
                let reading = r.map(|r| r.barriers[b]);
                row.push(cell(reading.map(|b| b.margin)));
                row.push(cell(reading.and_then(|b| b.value)));
            }
            let relaxations = r
                .and_then(|r| r.relaxations)
                .map_or([None; 3], |d| d.map(Some));
            row.extend(relaxations.map(cell));
            match r {
                Some(r) => {
                    row.extend(r.clf_values.iter().map(|v| format!("{v:e}")));
                    row.push(format!("{:e}", r.tau));
                    row.push(r.status.name().to_owned());
                    row.push(r.qp_status.name().to_owned());
                    row.push(r.qp_iterations.to_string());
                }
                None => row.extend(std::iter::repeat_n(String::new(), 7)),
            }
            row.push(cell(
                tick.checks
                    .iter()
                    .filter_map(|c| c.deviation)
                    .reduce(f64::max),
            ));
            match sample {
                Some(s) => {
                    row.extend(Joint::ALL.map(|j| format!("{:e}", s.state.qd[j.coordinate()])))
                }
                None => row.extend(std::iter::repeat_n(String::new(), 6)),
            }
            match &tick.robot {
                Some(robot) => {
                    let d = &robot.output.diagnostics;
                    row.push(robot.output.status.name().to_owned());
                    row.push(d.supervisor.name().to_owned());
                    row.push(d.stance.name().to_owned());
                    row.push(d.touchdown.map_or(String::new(), |t| {
                        super::robot_summary::source_name(t.source).to_owned()
                    }));
                    row.push(cell(d.touchdown.map(|t| t.height)));
                }
                None => row.extend(std::iter::repeat_n(String::new(), 5)),
            }
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}
