//! The sweep's table: its runs grouped by condition, controller and bound (`table.csv`) and
//! the bar chart of what fraction walked every step (`table.svg`).

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use plotters::style::RGBColor;
use serde::Serialize;

use super::{Condition, RunRecord};
use crate::error::RunError;
use crate::output::RunFiles;
use crate::plot::{BarGroup, PlotError, bar_chart};

/// One row of the table: a condition, a controller, a bound.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct TableRow {
    /// Condition name.
    pub condition: String,
    /// "clf-cbf-qp" or "clf-qp".
    pub controller: String,
    /// Torque bound.
    pub torque_bound: String,
    /// Runs.
    pub runs: usize,
    /// Runs that walked every step.
    pub completed: usize,
    /// Failures by kind.
    pub failures: BTreeMap<String, usize>,
    /// Smallest margin of each CBF over all runs.
    pub min_cbf_margin: BTreeMap<String, f64>,
    /// Runs in which each CBF's row was binding on at least one tick.
    pub binding_runs: BTreeMap<String, usize>,
    /// Mean infeasible ticks per run.
    pub mean_infeasible_ticks: f64,
    /// Most infeasible ticks in one run.
    pub max_infeasible_ticks: usize,
}

/// Groups `records` into table rows, in the order of `order` (then any other condition).
#[must_use]
pub fn table(records: &BTreeMap<String, RunRecord>, order: &[Condition]) -> Vec<TableRow> {
    let mut rows: BTreeMap<(usize, String, String, String), TableRow> = BTreeMap::new();
    let rank = |name: &str| {
        order
            .iter()
            .position(|c| c.name() == name)
            .unwrap_or(order.len())
    };
    for r in records.values() {
        let key = (
            rank(&r.condition),
            r.condition.clone(),
            r.torque_bound.clone(),
            // CLF-CBF-QP first.
            if r.controller == "clf-cbf-qp" {
                "0".into()
            } else {
                "1".into()
            },
        );
        let row = rows.entry(key).or_insert_with(|| TableRow {
            condition: r.condition.clone(),
            controller: r.controller.clone(),
            torque_bound: r.torque_bound.clone(),
            ..TableRow::default()
        });
        row.runs += 1;
        if r.completed() {
            row.completed += 1;
        } else {
            let kind = r
                .failure
                .clone()
                .unwrap_or_else(|| "steps_not_reached".into());
            let kind = kind.split(':').next().unwrap_or("").to_owned();
            *row.failures.entry(kind).or_insert(0) += 1;
        }
        for (name, &margin) in &r.min_cbf_margin {
            if margin.is_finite() {
                let entry = row.min_cbf_margin.entry(name.clone()).or_insert(margin);
                *entry = entry.min(margin);
            }
        }
        for (name, &ticks) in &r.cbf_binding_ticks {
            *row.binding_runs.entry(name.clone()).or_insert(0) += usize::from(ticks > 0);
        }
        row.mean_infeasible_ticks += r.infeasible_ticks as f64;
        row.max_infeasible_ticks = row.max_infeasible_ticks.max(r.infeasible_ticks);
    }
    rows.into_values()
        .map(|mut row| {
            row.mean_infeasible_ticks /= row.runs.max(1) as f64;
            row
        })
        .collect()
}

pub(super) fn write_table(
    files: &mut RunFiles,
    records: &BTreeMap<String, RunRecord>,
    order: &[Condition],
) -> Result<(), RunError> {
    let rows = table(records, order);
    let barriers: BTreeSet<String> = rows
        .iter()
        .flat_map(|r| r.min_cbf_margin.keys().cloned())
        .collect();
    let mut csv = String::from(
        "condition,controller,torque_bound,runs,completed,completed_fraction,failures,mean_infeasible_ticks,max_infeasible_ticks",
    );
    for b in &barriers {
        let _ = write!(csv, ",min_margin_{b}");
    }
    for b in &barriers {
        let _ = write!(csv, ",binding_runs_{b}");
    }
    csv.push('\n');
    for row in &rows {
        let failures: Vec<String> = row
            .failures
            .iter()
            .map(|(kind, n)| format!("{kind}:{n}"))
            .collect();
        let _ = write!(
            csv,
            "{},{},{},{},{},{:.3},{},{:.2},{}",
            row.condition,
            row.controller,
            row.torque_bound,
            row.runs,
            row.completed,
            row.completed as f64 / row.runs.max(1) as f64,
            failures.join(";"),
            row.mean_infeasible_ticks,
            row.max_infeasible_ticks
        );
        for b in &barriers {
            match row.min_cbf_margin.get(b) {
                Some(m) => {
                    let _ = write!(csv, ",{m:.6}");
                }
                None => csv.push(','),
            }
        }
        for b in &barriers {
            let _ = write!(csv, ",{}", row.binding_runs.get(b).copied().unwrap_or(0));
        }
        csv.push('\n');
    }
    files.write("table.csv", csv.as_bytes())?;
    files.write("table.svg", figure(&rows)?.as_bytes())?;
    Ok(())
}

/// Completion fraction per condition: one row per condition (named by its description),
/// one bar per controller and torque bound.
fn figure(rows: &[TableRow]) -> Result<String, PlotError> {
    let mut conditions: Vec<&str> = Vec::new();
    for row in rows {
        if !conditions.contains(&row.condition.as_str()) {
            conditions.push(&row.condition);
        }
    }
    let labels: Vec<String> = conditions
        .iter()
        .map(|name| {
            Condition::standard()
                .iter()
                .find(|c| c.name() == *name)
                .map_or_else(|| (*name).to_owned(), Condition::description)
        })
        .collect();
    let bounds: BTreeSet<&str> = rows.iter().map(|r| r.torque_bound.as_str()).collect();
    let mut groups: Vec<(String, Vec<f64>, RGBColor, bool)> = Vec::new();
    for (controller, name, color) in [
        ("clf-cbf-qp", "CLF-CBF-QP", RGBColor(31, 78, 156)),
        ("clf-qp", "CLF-QP", RGBColor(176, 65, 62)),
    ] {
        for bound in &bounds {
            let values = conditions
                .iter()
                .map(|condition| {
                    rows.iter()
                        .find(|r| {
                            r.condition == *condition
                                && r.controller == controller
                                && r.torque_bound == *bound
                        })
                        .map_or(f64::NAN, |r| r.completed as f64 / r.runs.max(1) as f64)
                })
                .collect();
            let limited = *bound != "none";
            let label = if limited {
                format!("{name}, |u| ≤ {bound}")
            } else {
                format!("{name}, no torque bound")
            };
            groups.push((label, values, color, limited));
        }
    }
    let runs = rows.iter().map(|r| r.runs).max().unwrap_or(0);
    let bars: Vec<BarGroup<'_>> = groups
        .iter()
        .map(|(label, values, color, outline)| BarGroup {
            label,
            values,
            color: *color,
            outline: *outline,
        })
        .collect();
    bar_chart(
        &format!(
            "Robustness sweep: fraction of {runs} {} per bar that walk every step",
            if runs == 1 { "run" } else { "runs" }
        ),
        "fraction of runs walking every step",
        &labels,
        &bars,
        1.0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runs::sweep::Draws;

    fn record(run: usize, completed: bool, binding: &[(&str, usize)]) -> RunRecord {
        RunRecord {
            key: format!("nominal|clf-cbf-qp|none|{run}"),
            condition: "nominal".into(),
            controller: "clf-cbf-qp".into(),
            torque_bound: "none".into(),
            run,
            steps_requested: 20,
            steps_completed: if completed { 20 } else { 3 },
            failure: (!completed).then(|| "tipping".into()),
            failure_time: None,
            min_cbf_margin: BTreeMap::from([("cbf2_foot_above_lower".into(), 0.004)]),
            cbf_binding_ticks: binding.iter().map(|&(b, n)| (b.into(), n)).collect(),
            infeasible_ticks: 0,
            held_ticks: 0,
            stale_rows: None,
            draws: Draws::default(),
        }
    }

    #[test]
    fn a_cell_counts_the_runs_in_which_each_barrier_bound() {
        let records: BTreeMap<String, RunRecord> = [
            record(
                0,
                true,
                &[("cbf2_foot_above_lower", 12), ("cbf4_stance_knee", 0)],
            ),
            record(
                1,
                false,
                &[("cbf2_foot_above_lower", 1), ("cbf4_stance_knee", 3)],
            ),
            record(
                2,
                true,
                &[("cbf2_foot_above_lower", 0), ("cbf4_stance_knee", 0)],
            ),
            // A record from before the count: none.
            record(3, true, &[]),
        ]
        .into_iter()
        .map(|r| (r.key.clone(), r))
        .collect();
        let rows = table(&records, &[Condition::Nominal]);
        assert_eq!(rows.len(), 1);
        let row = &rows[0];
        assert_eq!((row.runs, row.completed), (4, 3));
        assert_eq!(row.binding_runs["cbf2_foot_above_lower"], 2);
        assert_eq!(row.binding_runs["cbf4_stance_knee"], 1);
    }
}
