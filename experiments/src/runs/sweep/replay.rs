//! One run of the sweep alone, for a closer look than its record gives: its settings drawn
//! as the whole sweep draws them (`walk --sweep-run`, the replay examples), and what a
//! replayed walk's summary records of the run it repeats.

use serde::Serialize;

use super::{Draws, Job, SweepSettings};
use crate::runs::walk::{self, WalkSettings};

/// Which sweep run a walk repeats, as its summary records it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepRun {
    /// [`Job::key`].
    pub key: String,
    /// The sweep's seed.
    pub seed: u64,
    /// [`Condition::description`](super::Condition::description).
    pub condition: String,
    /// What the run drew.
    pub draws: Draws,
}

/// The replay examples' start (`experiments/examples/*_replay.rs`): the sweep run recorded
/// under `key` (`condition|controller|bound|run`), seed 1, on the configuration at `config`
/// (`None` or `-`: the compiled-in one), without the Clarabel cross-check — its settings and
/// its walk.
pub fn replay_key(
    key: &str,
    config: Option<&str>,
) -> Result<(WalkSettings, walk::WalkRun), Box<dyn std::error::Error>> {
    use crate::config::{Config, Provenance};
    let config = match config {
        Some("-") | None => Config::default(),
        Some(path) => Config::load(std::path::Path::new(path), &Config::default())?,
    };
    let mut base = WalkSettings::from_config(&config, Provenance::compiled_in())?;
    base.cross_check = false;
    let settings = replay(&base, &Job::from_key(key)?, 1);
    let run = walk::run(&settings)?;
    Ok((settings, run))
}

/// One run of the sweep over `base` from `seed`, alone, for a closer look than its record
/// gives: the world and the controller that run met (drawn as the whole sweep draws them,
/// so its record's key names it), with `base`'s own Clarabel cross-check, progress bar and
/// QP recording, and the run named in [`WalkSettings::sweep_run`].
#[must_use]
pub fn replay(base: &WalkSettings, job: &Job, seed: u64) -> WalkSettings {
    let sweep = SweepSettings {
        base: base.clone(),
        conditions: vec![job.condition],
        runs: job.run + 1,
        torque_limits: vec![job.torque_limit],
        controllers: vec![job.mode],
        seed,
        shard: (0, 1),
    };
    let (mut settings, draws) = sweep.walk_settings(job);
    settings.cross_check = base.cross_check;
    settings.progress = base.progress;
    settings.record_qps = base.record_qps;
    settings.name = format!("{}, sweep run {} (seed {seed})", settings.name, job.key());
    settings.sweep_run = Some(SweepRun {
        key: job.key(),
        seed,
        condition: job.condition.description(),
        draws,
    });
    settings
}
