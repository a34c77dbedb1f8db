//! Where a configuration came from: the compiled-in defaults, the files read over them, a
//! URDF, and which of them last set each field (what `summary.json`'s `sources` and
//! `changed_from_thesis` name).

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::Config;

/// Where a configuration came from: the compiled-in defaults, the files read over them in
/// order (`--gait`, then `--config`), and a URDF that replaced the model.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Provenance {
    /// The files read over the compiled-in configuration, in order.
    pub files: Vec<PathBuf>,
    /// The URDF the model was read from, if any.
    pub urdf: Option<PathBuf>,
    /// The file (or URDF) that last changed each field, by `section.key`; a field not here
    /// has its compiled-in value.
    #[serde(skip)]
    pub set_by: std::collections::BTreeMap<String, PathBuf>,
}

impl Provenance {
    /// The compiled-in configuration, nothing over it.
    #[must_use]
    pub fn compiled_in() -> Self {
        Self::default()
    }

    /// Records that `file` turned `before` into `after`: each field it changed is now its.
    pub fn layer(&mut self, file: &Path, before: &Config, after: &Config) {
        for (key, _, _) in before.field_differences(after) {
            self.set_by.insert(key, file.to_owned());
        }
    }

    /// Where the value of `key` came from: the file that set it, or the compiled-in
    /// configuration (the refit).
    #[must_use]
    pub fn source_of(&self, key: &str) -> String {
        match self.set_by.get(key) {
            Some(file) if Some(file) == self.urdf.as_ref() => format!("URDF {}", file.display()),
            Some(file) => format!("file {}", file.display()),
            None if key.starts_with("model.") => {
                "compiled-in AMBER3 flat-foot data (BipedParameters::amber3_flat_foot)".into()
            }
            None if key.starts_with("simulation.") => "compiled-in default".into(),
            None => "compiled-in refit (gaits/refit.toml)".into(),
        }
    }

    /// Where the model came from, in words: the URDF, the files, or the compiled-in data.
    #[must_use]
    pub fn model_source(&self, config: &Config) -> String {
        if let Some(urdf) = &self.urdf {
            return format!("URDF {}", urdf.display());
        }
        let compiled = Config::default();
        if config.model == compiled.model {
            "compiled-in: AMBER3 flat-foot data (KennethChao/Amber3_FlatFeet), a stand-in for AMBER2".into()
        } else {
            format!(
                "compiled-in AMBER3 flat-foot data as modified by {}",
                self.describe_files()
            )
        }
    }

    /// Where values that are not the compiled-in ones came from, in words.
    #[must_use]
    pub fn describe_files(&self) -> String {
        if self.files.is_empty() {
            return "no file".into();
        }
        let names: Vec<String> = self.files.iter().map(|f| f.display().to_string()).collect();
        names.join(" then ")
    }
}
