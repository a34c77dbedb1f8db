//! The MuJoCo walk's figures, drawn from the files `mujoco/walk.py` writes into its run's
//! directory (`walk.csv`, one row per frame; `summary.json`, one entry per step) with the
//! same plotting code as `walk`'s ([`crate::plot`]).
//!
//! Owns reading those two files strictly (a missing column or key, or a value that is not a
//! number, is an error naming it and the line; nothing panics) and the four figures:
//! `mujoco_joints.svg` (the hip's height, the torso's pitch and the six joint angles),
//! `mujoco_torques.svg` (the six motors' torques), `mujoco_contact.svg` (each sole's normal
//! force from its heel and toe load cells, the stance sole's centre of pressure against the
//! sole's ends, MuJoCo's contact force on it, and its F_z beside the QP's) and `mujoco_steps.svg` (the
//! swing sole's height, and per step or landing the swing clearance, the stance sole's slip
//! and the double support). Does not own what the numbers are (the harness measures them:
//! docs/mujoco.md) or the run.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use controller::biped::parameters::Foot;
use serde_json::Value;

use crate::plot::{Panel, PlotError, Series, colors, line_plot, panel_grid};

/// The six motors, in walk.csv's order (mujoco/plant.py's `MOTORS`).
pub const MOTORS: [&str; 6] = [
    "left_hip",
    "left_knee",
    "left_ankle",
    "right_hip",
    "right_knee",
    "right_ankle",
];

/// The columns of walk.csv the figures read (every one must be there).
pub const COLUMNS: [&str; 24] = [
    "t_s",
    "qpos_z_hip",
    "qpos_pitch",
    "qpos_left_hip",
    "qpos_left_knee",
    "qpos_left_ankle",
    "qpos_right_hip",
    "qpos_right_knee",
    "qpos_right_ankle",
    "torque_left_hip",
    "torque_left_knee",
    "torque_left_ankle",
    "torque_right_hip",
    "torque_right_knee",
    "torque_right_ankle",
    "load_left_heel_n",
    "load_left_toe_n",
    "load_right_heel_n",
    "load_right_toe_n",
    "stance_fx_n",
    "stance_fz_n",
    "stance_cop_m",
    "swing_sole_z_m",
    "qp_fz_n",
];

/// Why a MuJoCo run's files could not be read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunFilesError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// walk.csv's header lacks a column the figures need.
    #[error("{path}: no column \"{column}\" in its header (walk.csv as mujoco/walk.py writes it)")]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The column.
        column: &'static str,
    },
    /// A row whose field count is not the header's.
    #[error("{path}, line {line}: {found} fields, the header has {expected}")]
    RowLength {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// Fields on it.
        found: usize,
        /// Fields in the header.
        expected: usize,
    },
    /// A field that is not a number.
    #[error("{path}, line {line}, column \"{column}\": {value:?} is not a number")]
    NotANumber {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The column.
        column: &'static str,
        /// What is there.
        value: String,
    },
    /// walk.csv has a header and no frame.
    #[error("{path}: no rows under the header")]
    NoRows {
        /// The file.
        path: PathBuf,
    },
    /// summary.json is not JSON, or lacks a key, or holds the wrong type there.
    #[error("{path}: {reason}")]
    Summary {
        /// The file.
        path: PathBuf,
        /// What is wrong, naming the key.
        reason: String,
    },
}

/// walk.csv's text column the figures read: the controller's tick status ("solved" on a tick
/// whose QP it solved).
pub const TICK_STATUS: &str = "tick_status";

/// walk.csv's columns the figures read, one vector per column.
pub struct Frames {
    columns: HashMap<&'static str, Vec<f64>>,
    /// Per frame: the controller solved its QP (its wrench means something).
    solved: Vec<bool>,
}

impl Frames {
    /// Parses walk.csv's text (`path` names it in errors).
    pub fn parse(path: &Path, text: &str) -> Result<Self, RunFilesError> {
        let mut lines = text.lines().enumerate();
        let header: Vec<&str> = lines
            .next()
            .map(|(_, h)| h.split(',').collect())
            .unwrap_or_default();
        let find = |column: &'static str| {
            header
                .iter()
                .position(|h| h.trim() == column)
                .ok_or_else(|| RunFilesError::MissingColumn {
                    path: path.to_owned(),
                    column,
                })
        };
        let mut at = Vec::with_capacity(COLUMNS.len());
        for column in COLUMNS {
            at.push((column, find(column)?));
        }
        let status_at = find(TICK_STATUS)?;
        let mut solved = Vec::new();
        let mut columns: HashMap<&'static str, Vec<f64>> =
            COLUMNS.iter().map(|&c| (c, Vec::new())).collect();
        for (n, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let fields: Vec<&str> = line.split(',').collect();
            if fields.len() != header.len() {
                return Err(RunFilesError::RowLength {
                    path: path.to_owned(),
                    line: n + 1,
                    found: fields.len(),
                    expected: header.len(),
                });
            }
            for &(column, i) in &at {
                let field = fields.get(i).copied().unwrap_or_default().trim();
                let value = field
                    .parse::<f64>()
                    .map_err(|_| RunFilesError::NotANumber {
                        path: path.to_owned(),
                        line: n + 1,
                        column,
                        value: field.to_owned(),
                    })?;
                if let Some(v) = columns.get_mut(column) {
                    v.push(value);
                }
            }
            solved.push(fields.get(status_at).is_some_and(|f| f.trim() == "solved"));
        }
        if columns.get("t_s").is_none_or(Vec::is_empty) {
            return Err(RunFilesError::NoRows {
                path: path.to_owned(),
            });
        }
        Ok(Self { columns, solved })
    }

    /// How many frames.
    #[must_use]
    pub fn len(&self) -> usize {
        self.column("t_s").len()
    }

    /// No frames (never, once parsed).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn column(&self, name: &str) -> &[f64] {
        self.columns.get(name).map_or(&[], Vec::as_slice)
    }
}

/// One step's figures from summary.json (NaN where the harness wrote null: a step without
/// that measurement).
#[derive(Clone, Copy, Debug)]
pub struct StepFigures {
    /// The landing's double support, s.
    pub double_support_s: f64,
    /// The loaded stance sole end's largest slip, m.
    pub slip_m: f64,
    /// The swing sole's lowest end between 10 % and 90 % of the step, m.
    pub clearance_m: f64,
}

/// What the figures take from summary.json.
pub struct Summary {
    /// "MuJoCo 3.3.7, solref 0.002 1, 3 of 3 steps": the figures' titles end with it.
    pub tag: String,
    /// Per step.
    pub steps: Vec<StepFigures>,
}

impl Summary {
    /// Parses summary.json's text (`path` names it in errors).
    pub fn parse(path: &Path, text: &str) -> Result<Self, RunFilesError> {
        let bad = |reason: String| RunFilesError::Summary {
            path: path.to_owned(),
            reason,
        };
        let json: Value = serde_json::from_str(text).map_err(|e| bad(format!("not JSON: {e}")))?;
        let count = |key: &str| {
            json.get(key)
                .and_then(Value::as_u64)
                .ok_or_else(|| bad(format!("no \"{key}\" (a count)")))
        };
        let (completed, requested) = (count("steps_completed")?, count("steps_requested")?);
        let version = json
            .get("mujoco_version")
            .and_then(Value::as_str)
            .ok_or_else(|| bad("no \"mujoco_version\" (a string)".into()))?;
        let solref = json
            .pointer("/options/solref")
            .and_then(Value::as_array)
            .map(|v| {
                v.iter()
                    .filter_map(Value::as_f64)
                    .map(|x| format!("{x}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .ok_or_else(|| bad("no \"options.solref\" (an array)".into()))?;
        let steps = json
            .get("steps")
            .and_then(Value::as_array)
            .ok_or_else(|| bad("no \"steps\" (an array)".into()))?;
        let mut figures = Vec::with_capacity(steps.len());
        for (j, step) in steps.iter().enumerate() {
            let value = |key: &str| match step.get(key) {
                Some(Value::Null) => Ok(f64::NAN),
                Some(v) => v
                    .as_f64()
                    .ok_or_else(|| bad(format!("steps[{j}].{key}: not a number or null"))),
                None => Err(bad(format!("steps[{j}]: no \"{key}\""))),
            };
            figures.push(StepFigures {
                double_support_s: value("double_support_s")?,
                slip_m: value("stance_foot_slip_m")?,
                clearance_m: value("min_swing_clearance_m")?,
            });
        }
        Ok(Self {
            tag: format!("MuJoCo {version}, solref {solref}, {completed} of {requested} steps"),
            steps: figures,
        })
    }
}

/// A run directory's walk.csv and summary.json, read and parsed.
pub fn read_run(dir: &Path) -> Result<(Frames, Summary), RunFilesError> {
    let read = |name: &str| {
        let path = dir.join(name);
        std::fs::read_to_string(&path)
            .map(|text| (path.clone(), text))
            .map_err(|source| RunFilesError::Read { path, source })
    };
    let (csv_path, csv) = read("walk.csv")?;
    let (json_path, json) = read("summary.json")?;
    Ok((
        Frames::parse(&csv_path, &csv)?,
        Summary::parse(&json_path, &json)?,
    ))
}

/// The four figures as (file name, SVG text). `foot` is the sole the run walked on (its
/// ends bound the centre of pressure).
pub fn figures(
    frames: &Frames,
    summary: &Summary,
    foot: &Foot,
) -> Result<Vec<(String, String)>, PlotError> {
    let tag = &summary.tag;
    // At most ~1000 points per curve: finer than the panels, and the SVGs stay small.
    let stride = frames.len().div_ceil(1000).max(1);
    let t: Vec<f64> = frames
        .column("t_s")
        .iter()
        .copied()
        .step_by(stride)
        .collect();
    let over_time = |values: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        (0..frames.len())
            .step_by(stride)
            .zip(&t)
            .map(|(i, &t)| (t, values(i)))
            .collect()
    };
    let col = |name: &str, scale: f64| {
        let c = frames.column(name);
        over_time(&|i| c.get(i).map_or(f64::NAN, |v| v * scale))
    };
    let mut out = Vec::new();

    // The hip's height, the torso's pitch and the six joint angles.
    let z = col("qpos_z_hip", 1.0);
    let pitch = col("qpos_pitch", 1.0);
    let joints: Vec<Vec<(f64, f64)>> = MOTORS
        .iter()
        .map(|m| col(&format!("qpos_{m}"), 1.0))
        .collect();
    let mut panels = vec![
        Panel {
            title: "hip height z_hip (m)".into(),
            x_label: "t (s)",
            y_label: "m",
            series: vec![Series::solid("z_hip", &z, colors::ACTUAL)],
        },
        Panel {
            title: "torso pitch φ_tor (rad)".into(),
            x_label: "t (s)",
            y_label: "rad",
            series: vec![Series::solid("φ_tor", &pitch, colors::ACTUAL)],
        },
    ];
    for (points, (name, color)) in joints.iter().zip(MOTORS.iter().zip(colors::CYCLE)) {
        panels.push(Panel {
            title: format!("{} (rad)", name.replace('_', " ")),
            x_label: "t (s)",
            y_label: "rad",
            series: vec![Series::solid(name, points, color)],
        });
    }
    out.push((
        "mujoco_joints.svg".into(),
        panel_grid(&format!("Joint angles — {tag}"), &panels, 2)?,
    ));

    // The six motors' torques.
    let torques: Vec<Vec<(f64, f64)>> = MOTORS
        .iter()
        .map(|m| col(&format!("torque_{m}"), 1.0))
        .collect();
    let series: Vec<Series> = torques
        .iter()
        .zip(MOTORS.iter().zip(colors::CYCLE))
        .map(|(points, (name, color))| Series::solid(name, points, color))
        .collect();
    out.push((
        "mujoco_torques.svg".into(),
        line_plot(&format!("Motor torques — {tag}"), "t (s)", "N·m", &series)?,
    ));

    // Contact: each sole's normal force, the centre of pressure, the wrench.
    let sum = |a: &str, b: &str| {
        let (a, b) = (frames.column(a), frames.column(b));
        over_time(&|i| match (a.get(i), b.get(i)) {
            (Some(x), Some(y)) => x + y,
            _ => f64::NAN,
        })
    };
    let left = sum("load_left_heel_n", "load_left_toe_n");
    let right = sum("load_right_heel_n", "load_right_toe_n");
    let cop = col("stance_cop_m", 1.0);
    let toe = over_time(&|_| foot.toe);
    let heel = over_time(&|_| -foot.heel);
    let fx = col("stance_fx_n", 1.0);
    let fz = col("stance_fz_n", 1.0);
    // The QP's force only where the controller solved it (a tick it did not solve holds a
    // wrench that means nothing).
    let qp_fz = {
        let c = frames.column("qp_fz_n");
        over_time(&|i| match (c.get(i), frames.solved.get(i)) {
            (Some(&v), Some(true)) => v,
            _ => f64::NAN,
        })
    };
    let panels = vec![
        Panel {
            title: "normal force on each sole, heel + toe load cells (N)".into(),
            x_label: "t (s)",
            y_label: "N",
            series: vec![
                Series::solid("left", &left, colors::CYCLE[0]),
                Series::solid("right", &right, colors::CYCLE[1]),
            ],
        },
        Panel {
            title: "stance sole's centre of pressure (MuJoCo's contacts), m ahead of the ankle"
                .into(),
            x_label: "t (s)",
            y_label: "m",
            series: vec![
                Series::solid("CoP", &cop, colors::ACTUAL),
                Series::dashed("toe", &toe, colors::BOUND),
                Series::dashed("heel", &heel, colors::SECOND),
            ],
        },
        Panel {
            title: "ground's force on the stance sole, MuJoCo's contacts (N)".into(),
            x_label: "t (s)",
            y_label: "N",
            series: vec![
                Series::solid("F_z", &fz, colors::ACTUAL),
                Series::solid("F_x", &fx, colors::SECOND),
            ],
        },
        // Apart, so that a falling run's QP wrench (tens of kN) leaves MuJoCo's readable.
        Panel {
            title: "the QP's F_z on ticks it solved, beside MuJoCo's (N)".into(),
            x_label: "t (s)",
            y_label: "N",
            series: vec![
                Series::solid("MuJoCo F_z", &fz, colors::ACTUAL),
                Series::dashed("QP F_z", &qp_fz, colors::DESIRED),
            ],
        },
    ];
    out.push((
        "mujoco_contact.svg".into(),
        panel_grid(&format!("Contact — {tag}"), &panels, 1)?,
    ));

    // Steps: the swing sole's height, and per step its clearance, the slip, the double
    // support.
    let sole = col("swing_sole_z_m", 1e3);
    let ground = over_time(&|_| 0.0);
    let per_step = |f: &dyn Fn(&StepFigures) -> f64| -> Vec<(f64, f64)> {
        summary
            .steps
            .iter()
            .enumerate()
            .map(|(j, s)| (j as f64, f(s)))
            .collect()
    };
    let clearance = per_step(&|s| s.clearance_m * 1e3);
    let slip = per_step(&|s| s.slip_m * 1e3);
    let double_support = per_step(&|s| s.double_support_s * 1e3);
    // Each per-step panel from zero, with half a step of room either side.
    let last = summary.steps.len().saturating_sub(1) as f64;
    let zero = [(-0.5, 0.0), (last + 0.5, 0.0)];
    let panels = vec![
        Panel {
            title: "swing sole's lowest end above the ground (mm)".into(),
            x_label: "t (s)",
            y_label: "mm",
            series: vec![
                Series::solid("swing sole", &sole, colors::ACTUAL),
                Series::dashed("ground", &ground, colors::BOUND),
            ],
        },
        Panel {
            title: "swing clearance, 10–90 % of each step (mm)".into(),
            x_label: "step",
            y_label: "mm",
            series: vec![
                Series::points("clearance", &clearance, colors::ACTUAL),
                Series::dashed("", &zero, colors::BOUND),
            ],
        },
        Panel {
            title: "largest slip of the loaded stance sole end per step (mm)".into(),
            x_label: "step",
            y_label: "mm",
            series: vec![
                Series::points("slip", &slip, colors::DESIRED),
                Series::dashed("", &zero, colors::BOUND),
            ],
        },
        Panel {
            title: "double support at the landing that ends each step (ms)".into(),
            x_label: "step",
            y_label: "ms",
            series: vec![
                Series::points("double support", &double_support, colors::SECOND),
                Series::dashed("", &zero, colors::BOUND),
            ],
        },
    ];
    out.push((
        "mujoco_steps.svg".into(),
        panel_grid(&format!("Steps — {tag}"), &panels, 2)?,
    ));
    Ok(out)
}
