//! The rate estimator's choice, measured: each estimator of the robot loop (finite
//! difference, the α–β filter, the model-based filter) on the main job's walk through the
//! robot loop, with encoders of 1024, 4096 and 16384 counts per revolution and an angle
//! noise of 0 or 1 mrad (seeded): the rate error against the plant's true rates, and whether
//! the walk walks.
//!
//! Owns the grid and its table; each cell is one [`walk::run`].

use std::fmt::Write as _;

use controller::robot::{EstimatorKind, MOTORS};
use plant::Outcome;
use rayon::prelude::*;
use serde::Serialize;

use super::walk::{self, Interface, WalkSettings};
use crate::error::RunError;

/// Encoder resolutions of the grid, counts per revolution.
pub const COUNTS: [u32; 3] = [1024, 4096, 16384];

/// Angle noises of the grid, rad.
pub const ANGLE_NOISE: [f64; 2] = [0.0, 1e-3];

/// One cell: an estimator on one encoder and noise.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EstimatorRow {
    /// `finite_difference`, `alpha_beta` or `model_based`.
    pub estimator: &'static str,
    /// Counts per revolution.
    pub counts: u32,
    /// σ of the angle noise, rad.
    pub angle_noise: f64,
    /// Steps asked for.
    pub steps_requested: usize,
    /// Steps walked.
    pub steps_completed: usize,
    /// The failure's kind, if it fell.
    pub failure: Option<&'static str>,
    /// Ticks the rate error was compared on (the loop walking): few when it fell early.
    pub ticks_compared: usize,
    /// Root-mean-square rate error over every motor and tick the loop walked, rad/s.
    pub rate_rms: f64,
    /// The same leaving out each impact's first 20 ms, rad/s.
    pub rate_rms_between_impacts: f64,
    /// The largest rate error, rad/s.
    pub rate_max: f64,
}

/// Every cell of the grid on `base` (the main job's settings; its interface must be the
/// robot loop), in parallel.
pub fn run(base: &WalkSettings) -> Result<Vec<EstimatorRow>, RunError> {
    let Interface::Robot(robot) = base.interface else {
        return Ok(Vec::new());
    };
    let mut cells = Vec::new();
    for kind in EstimatorKind::ALL {
        for counts in COUNTS {
            for noise in ANGLE_NOISE {
                cells.push((kind, counts, noise));
            }
        }
    }
    cells
        .par_iter()
        .map(|&(kind, counts, noise)| {
            let mut interface = robot;
            interface.parameters.estimator.kind = kind;
            interface.parameters.estimator.angle_noise = noise;
            interface.parameters.sensors.counts_per_revolution = [counts; MOTORS];
            interface.sensors.config = interface.parameters.sensors;
            interface.sensors.angle_noise = noise;
            interface.sensors.seed = 1;
            let settings = WalkSettings {
                interface: Interface::Robot(interface),
                cross_check: false,
                progress: false,
                record_qps: false,
                ..base.clone()
            };
            let run = walk::run(&settings)?;
            let errors = run
                .summary
                .robot
                .as_ref()
                .map(|r| r.rate_error)
                .unwrap_or_default();
            Ok(EstimatorRow {
                estimator: kind.name(),
                counts,
                angle_noise: noise,
                steps_requested: settings.steps,
                steps_completed: run.summary.steps_completed,
                failure: match run.trajectory.outcome {
                    Outcome::Failed(f) => Some(f.kind.name()),
                    Outcome::Completed => None,
                },
                ticks_compared: errors.ticks_compared,
                rate_rms: errors.rms_all_rad_per_s,
                rate_rms_between_impacts: errors.rms_between_impacts_rad_per_s,
                rate_max: errors.max_all_rad_per_s,
            })
        })
        .collect()
}

/// The table as CSV, one row per cell.
#[must_use]
pub fn csv(rows: &[EstimatorRow]) -> String {
    let mut out = String::from(
        "estimator,counts,angle_noise_rad,steps_requested,steps_completed,failure,ticks_compared,rate_rms_radps,rate_rms_between_impacts_radps,rate_max_radps\n",
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{:.6},{:.6},{:.6}",
            r.estimator,
            r.counts,
            r.angle_noise,
            r.steps_requested,
            r.steps_completed,
            r.failure.unwrap_or(""),
            r.ticks_compared,
            r.rate_rms,
            r.rate_rms_between_impacts,
            r.rate_max
        );
    }
    out
}
