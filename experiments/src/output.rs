//! Where a run's files go, and how they are written: into a directory that is created only
//! when there is something to write, each file written to a temporary name beside its
//! destination and renamed into place, so a failed or interrupted run never leaves a
//! half-written file or destroys one from an earlier run.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::RunError;

/// An output directory, checked before a run starts and created on first write.
#[derive(Clone, Debug)]
pub struct OutputDir {
    path: PathBuf,
}

impl OutputDir {
    /// Checks that `path` can hold a run's files: it is a directory or does not exist yet.
    /// Nothing is created.
    pub fn check(path: &Path) -> Result<Self, RunError> {
        if path.exists() && !path.is_dir() {
            return Err(RunError::NotADirectory {
                path: path.to_owned(),
            });
        }
        Ok(Self {
            path: path.to_owned(),
        })
    }

    /// The directory.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes `contents` to `name` inside the directory (creating it if needed): first to a
    /// temporary file in the same directory, then renamed over `name`.
    pub fn write(&self, name: &str, contents: &[u8]) -> Result<PathBuf, RunError> {
        let failed = |path: &Path| {
            let path = path.to_owned();
            move |source| RunError::Write { path, source }
        };
        fs::create_dir_all(&self.path).map_err(failed(&self.path))?;
        let destination = self.path.join(name);
        let temporary = self
            .path
            .join(format!(".{name}.{}.partial", std::process::id()));
        let written = fs::File::create(&temporary)
            .and_then(|mut file| {
                file.write_all(contents)?;
                file.sync_all()
            })
            .map_err(failed(&temporary));
        if let Err(e) = written {
            let _ = fs::remove_file(&temporary);
            return Err(e);
        }
        fs::rename(&temporary, &destination).map_err(|source| {
            let _ = fs::remove_file(&temporary);
            RunError::Write {
                path: destination.clone(),
                source,
            }
        })?;
        Ok(destination)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_not_a_directory_and_nothing_is_created_by_checking() {
        let base = std::env::temp_dir().join(format!("host-sim-output-{}", std::process::id()));
        let _ = fs::remove_dir_all(&base);
        let dir = OutputDir::check(&base.join("run")).unwrap();
        assert!(!base.exists(), "check must not create anything");
        dir.write("a.txt", b"first").unwrap();
        dir.write("a.txt", b"second").unwrap();
        assert_eq!(fs::read(base.join("run/a.txt")).unwrap(), b"second");
        let leftovers: Vec<_> = fs::read_dir(base.join("run"))
            .unwrap()
            .filter_map(Result::ok)
            .filter(|e| e.file_name().to_string_lossy().ends_with(".partial"))
            .collect();
        assert!(leftovers.is_empty());
        assert!(matches!(
            OutputDir::check(&base.join("run/a.txt")),
            Err(RunError::NotADirectory { .. })
        ));
        fs::remove_dir_all(&base).unwrap();
    }
}
