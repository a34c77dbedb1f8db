//! A sweep's records: `runs.jsonl` read and appended, and the sweep's identity
//! (`sweep.json`: seed, steps, bound, configuration) by which another sweep's records are
//! refused, naming what differs.

use std::collections::BTreeMap;
use std::fs;
use std::io::BufRead;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::{IDENTITY_FILE, RUNS_FILE, RunRecord};
use crate::config::Config;
use crate::error::RunError;

/// What makes two sweeps' records comparable: the same seed, steps, torque bound and
/// configuration. A directory's `sweep.json`; records are resumed and merged only under one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepIdentity {
    /// The seed of every draw.
    pub seed: u64,
    /// Steps each run walks.
    pub steps: usize,
    /// The torque bounds compared, N·m (`None`: unbounded).
    pub torque_limits: Vec<Option<f64>>,
    /// The configuration every run starts from, as a configuration file writes it.
    pub configuration: Config,
    /// `sweep --step-transition` (left out of the file when 0, as every sweep before it).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub step_transition: f64,
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_zero(value: &f64) -> bool {
    *value == 0.0
}

impl SweepIdentity {
    /// Where `self` and `other` differ, by field (`seed`, `steps`, `torque_limits`, and each
    /// configuration field as `section.key`).
    #[must_use]
    pub fn differences(&self, other: &Self) -> Vec<String> {
        let mut fields = Vec::new();
        if self.seed != other.seed {
            fields.push(format!("seed ({} against {})", self.seed, other.seed));
        }
        if self.steps != other.steps {
            fields.push(format!("steps ({} against {})", self.steps, other.steps));
        }
        if self.torque_limits != other.torque_limits {
            fields.push(format!(
                "torque_limits ({:?} against {:?})",
                self.torque_limits, other.torque_limits
            ));
        }
        if self.step_transition.to_bits() != other.step_transition.to_bits() {
            fields.push(format!(
                "step_transition ({} against {})",
                self.step_transition, other.step_transition
            ));
        }
        fields.extend(
            self.configuration
                .differences(&other.configuration)
                .into_iter()
                .map(|d| format!("configuration {d}")),
        );
        fields
    }

    pub(super) fn read(dir: &Path) -> Result<Option<Self>, RunError> {
        let path = dir.join(IDENTITY_FILE);
        let text = match fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(RunError::Read { path, source }),
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|source| SweepError::UnreadableIdentity { path, source }.into())
    }
}

/// Why a sweep's records cannot be resumed or merged.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The directory's records were made by another sweep.
    #[error(
        "{dir} holds another sweep's records (its {IDENTITY_FILE} differs in {}); give another --out, or the same settings",
        fields.join(", ")
    )]
    Mismatch {
        /// The directory.
        dir: PathBuf,
        /// What differs.
        fields: Vec<String>,
    },
    /// Parts to merge were made by different sweeps.
    #[error("{part} is another sweep than {first} (differs in {}); merge only parts of one sweep", fields.join(", "))]
    PartsDiffer {
        /// The first part.
        first: PathBuf,
        /// The part that differs.
        part: PathBuf,
        /// What differs.
        fields: Vec<String>,
    },
    /// A directory has records but no identity (made by an older host-sim).
    #[error(
        "{dir} has {RUNS_FILE} but no {IDENTITY_FILE}, so its runs' seed, steps and configuration are unknown; start the sweep in a new directory"
    )]
    NoIdentity {
        /// The directory.
        dir: PathBuf,
    },
    /// A part to merge is not a sweep directory.
    #[error("{part}: not a sweep directory (no {RUNS_FILE})")]
    NotASweep {
        /// The path given.
        part: PathBuf,
    },
    /// `sweep.json` is not an identity.
    #[error("{path}: not a sweep identity: {source}")]
    UnreadableIdentity {
        /// The file.
        path: PathBuf,
        /// What serde said.
        source: serde_json::Error,
    },
    /// A parallel run panicked while holding the records' writer.
    #[error("a run panicked while writing its record")]
    WriterPoisoned,
}

impl SweepError {
    /// Whether it is about the directories given rather than the run (nothing was written).
    #[must_use]
    pub fn is_usage(&self) -> bool {
        !matches!(self, Self::WriterPoisoned)
    }
}

pub(super) fn encode(record: &RunRecord) -> Result<String, RunError> {
    serde_json::to_string(record).map_err(|source| RunError::Serialise {
        what: "a sweep record",
        source,
    })
}

/// The records of a `runs.jsonl`, keyed, and the lines that were not records.
#[derive(Clone, Debug, Default)]
pub struct Records {
    /// By [`super::Job::key`].
    pub by_key: BTreeMap<String, RunRecord>,
    /// 1-based numbers of the lines that did not parse (a run cut off mid-write, or a
    /// line that is not a record): skipped, and their jobs run again.
    pub skipped_lines: Vec<usize>,
}

/// The records in `path` (a `runs.jsonl`); a missing file is none.
pub fn read_records(path: &Path) -> Result<Records, RunError> {
    let mut records = Records::default();
    let file = match fs::File::open(path) {
        Ok(file) => file,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(records),
        Err(source) => {
            return Err(RunError::Read {
                path: path.to_owned(),
                source,
            });
        }
    };
    for (number, line) in std::io::BufReader::new(file).lines().enumerate() {
        let line = line.map_err(|source| RunError::Read {
            path: path.to_owned(),
            source,
        })?;
        if line.trim().is_empty() {
            continue;
        }
        match serde_json::from_str::<RunRecord>(&line) {
            Ok(record) => {
                records.by_key.insert(record.key.clone(), record);
            }
            Err(_) => records.skipped_lines.push(number + 1),
        }
    }
    Ok(records)
}
