//! The walk's per-tick CSV: one row per control tick, the state, torques, wrenches,
//! barriers, relaxations and statuses, for plotting elsewhere.

use std::fmt::Write as _;

use controller::walking::layout::Barrier;

use super::WalkRun;

impl WalkRun {
    /// The per-tick CSV: a comment header naming the configuration, then one row per tick.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "# host-sim walk, configuration {}", self.summary.name);
        let _ = writeln!(
            out,
            "# parameters: {}",
            serde_json::to_string(&self.summary.parameters).unwrap_or_default()
        );
        let mut header = vec!["t".to_owned(), "step".to_owned()];
        let names = ["px", "pz", "sf", "sa", "sk", "sh", "nsh", "nsk", "nsa"];
        header.extend(names.iter().map(|n| format!("q_{n}")));
        header.extend(names.iter().map(|n| format!("qd_{n}")));
        header.extend(names[3..].iter().map(|n| format!("u_{n}")));
        header.extend(["f_x", "f_z", "m_y"].map(String::from));
        header.extend(["plant_f_x", "plant_f_z", "plant_m_y", "cop"].map(String::from));
        for b in Barrier::ALL {
            header.push(format!("{}_h", b.name()));
            header.push(format!("{}_b", b.name()));
        }
        header.extend(["delta1", "delta2", "delta3", "v1", "v2", "v3", "tau"].map(String::from));
        header.extend(
            ["status", "qp_status", "qp_iterations", "clarabel_deviation"].map(String::from),
        );
        let _ = writeln!(out, "{}", header.join(","));
        let foot = self.model.parameters().foot;
        for (i, tick) in self.ticks.iter().enumerate() {
            let r = &tick.report;
            let mut row: Vec<String> = vec![format!("{}", tick.t), tick.step.to_string()];
            row.extend(tick.state.q.iter().map(|v| format!("{v:e}")));
            row.extend(tick.state.qd.iter().map(|v| format!("{v:e}")));
            row.extend(r.torques.iter().map(|v| format!("{v:e}")));
            let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
            let wrench = r.wrench.map_or([None; 3], |w| w.map(Some));
            row.extend(wrench.map(opt));
            match self.trajectory.samples.get(i) {
                Some(s) => {
                    row.extend(s.wrench.constraint_order().iter().map(|v| format!("{v:e}")));
                    row.push(opt(s.wrench.center_of_pressure(foot.ankle_height)));
                }
                None => row.extend(std::iter::repeat_n(String::new(), 4)),
            }
            for b in &r.barriers {
                row.push(format!("{:e}", b.margin));
                row.push(opt(b.value));
            }
            let relaxations = r.relaxations.map_or([None; 3], |d| d.map(Some));
            row.extend(relaxations.map(opt));
            row.extend(r.clf_values.iter().map(|v| format!("{v:e}")));
            row.push(format!("{:e}", r.tau));
            row.push(r.status.name().to_owned());
            row.push(format!("{:?}", r.qp_status).replace(',', ";"));
            row.push(r.qp_iterations.to_string());
            row.push(opt(tick
                .checks
                .iter()
                .filter_map(|c| c.deviation)
                .reduce(f64::max)));
            let _ = writeln!(out, "{}", row.join(","));
        }
        out
    }
}
