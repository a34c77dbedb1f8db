//! Where a run's files go, and how they are written.
//!
//! Owns three promises. A file is written to a temporary name beside its destination and
//! renamed into place, so a failed or interrupted run never leaves a half-written file or
//! destroys one from an earlier run; a destination that exists must be a regular file (a
//! device, a FIFO or a directory is refused by name) and a symbolic link is written through,
//! to its target. A run holds its directory's lock while it writes ([`RunFiles`]), so two
//! runs cannot interleave their files in one directory. And a finished run's directory holds
//! only that run's files: what an earlier run wrote there and this one did not is removed
//! (each run lists its files in `.host-sim-files`); a file no run wrote is never touched.
//!
//! Does not own what the files say.

use std::fs::{self, File, TryLockError};
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::RunError;

/// The list of the files the last finished run wrote into a directory.
pub const MANIFEST: &str = ".host-sim-files";

/// The file a run locks while it writes into a directory.
pub const LOCK: &str = ".host-sim.lock";

/// Why files could not be written where a run was told to write them.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// The output directory exists and is not a directory.
    #[error("output directory {path}: it exists and is not a directory")]
    NotADirectory {
        /// The path given.
        path: PathBuf,
    },
    /// The destination exists and is not a regular file (a device, a FIFO, a directory, a
    /// dangling link): it is never replaced.
    #[error("{path}: it exists and is not a regular file ({kind}); give a file path")]
    NotARegularFile {
        /// The path given.
        path: PathBuf,
        /// What it is.
        kind: &'static str,
    },
    /// Not a file name (empty, `.`, `..`, or an existing directory).
    #[error("{path}: not a file name")]
    NotAFileName {
        /// The path given.
        path: PathBuf,
    },
    /// Another run holds the directory's lock.
    #[error(
        "{path}: another host-sim run is writing into this directory; wait for it, or give another --out"
    )]
    Busy {
        /// The directory.
        path: PathBuf,
    },
    /// A file or directory could not be created or written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file or directory the user named (never a temporary name).
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
}

impl OutputError {
    /// Whether the path given cannot take the files at all (a usage error), as against a
    /// write that failed on the way.
    #[must_use]
    pub fn is_usage(&self) -> bool {
        matches!(
            self,
            Self::NotADirectory { .. } | Self::NotARegularFile { .. } | Self::NotAFileName { .. }
        )
    }
}

/// An output directory, checked before a run starts and created on first write.
#[derive(Clone, Debug)]
pub struct OutputDir {
    path: PathBuf,
}

impl OutputDir {
    /// Checks that `path` can hold a run's files: it is a directory or does not exist yet.
    /// Nothing is created.
    pub fn check(path: &Path) -> Result<Self, OutputError> {
        if path.exists() && !path.is_dir() {
            return Err(OutputError::NotADirectory {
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

    /// Creates the directory if needed and takes its lock, for one run's files. The lock is
    /// an advisory lock the system releases when the process ends, so a run that is killed
    /// never leaves the directory locked.
    pub fn open(&self) -> Result<RunFiles, OutputError> {
        let failed = |source| OutputError::Write {
            path: self.path.clone(),
            source,
        };
        fs::create_dir_all(&self.path).map_err(failed)?;
        let lock_path = self.path.join(LOCK);
        let lock = File::options()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(|source| OutputError::Write {
                path: lock_path,
                source,
            })?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                return Err(OutputError::Busy {
                    path: self.path.clone(),
                });
            }
            Err(TryLockError::Error(source)) => return Err(failed(source)),
        }
        Ok(RunFiles {
            dir: self.path.clone(),
            _lock: lock,
            written: Vec::new(),
        })
    }
}

/// One run's files in its locked directory.
#[derive(Debug)]
pub struct RunFiles {
    dir: PathBuf,
    // Held for the lock it carries, released on drop.
    _lock: File,
    written: Vec<String>,
}

impl RunFiles {
    /// The directory.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Writes `contents` to `name` in the directory, atomically (see the module).
    pub fn write(&mut self, name: &str, contents: &[u8]) -> Result<PathBuf, OutputError> {
        let destination = self.dir.join(name);
        write_file(&destination, contents)?;
        self.note(name);
        Ok(destination)
    }

    /// Writes each (name, text) of `files` as [`Self::write`] does, in order; returns the
    /// names.
    pub fn write_texts(
        &mut self,
        files: impl IntoIterator<Item = (String, String)>,
    ) -> Result<Vec<String>, OutputError> {
        let mut written = Vec::new();
        for (name, text) in files {
            self.write(&name, text.as_bytes())?;
            written.push(name);
        }
        Ok(written)
    }

    /// Records that the run wrote `name` in some other way (a file it appends to).
    pub fn note(&mut self, name: &str) {
        if !self.written.iter().any(|w| w == name) {
            self.written.push(name.to_owned());
        }
    }

    /// The files written so far, in order.
    #[must_use]
    pub fn written(&self) -> &[String] {
        &self.written
    }

    /// Ends the run: removes what the previous run listed and this one did not write, then
    /// lists this run's files. Returns their names.
    pub fn finish(self) -> Result<Vec<String>, OutputError> {
        let manifest = self.dir.join(MANIFEST);
        if let Ok(previous) = fs::read_to_string(&manifest) {
            for stale in previous.lines().filter(|n| is_plain_name(n)) {
                if self.written.iter().all(|w| w != stale) {
                    let path = self.dir.join(stale);
                    if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
                        fs::remove_file(&path)
                            .map_err(|source| OutputError::Write { path, source })?;
                    }
                }
            }
        }
        let mut list = self.written.join("\n");
        list.push('\n');
        write_file(&manifest, list.as_bytes())?;
        Ok(self.written)
    }
}

/// `value` as pretty-printed JSON with a final newline, the form of every JSON file a run
/// writes; `what` names it in the error.
pub fn pretty_json<T: serde::Serialize>(what: &'static str, value: &T) -> Result<String, RunError> {
    serde_json::to_string_pretty(value)
        .map(|text| format!("{text}\n"))
        .map_err(|source| RunError::Serialise { what, source })
}

/// A name inside the directory: no separators, not `.` or `..`.
fn is_plain_name(name: &str) -> bool {
    !name.is_empty() && name != "." && name != ".." && !name.contains(['/', '\\'])
}

/// Checks, before a run that ends by writing `path`, that it could: a file name whose
/// destination is absent, a regular file or a link to one, in a directory that exists and
/// takes a new file (tried with the temporary name the write will use, removed at once).
pub fn check_file(path: &Path) -> Result<(), OutputError> {
    let destination = resolve(path)?;
    let directory = parent_of(&destination);
    if !directory.is_dir() {
        // Created by the write; nothing to try yet.
        return Ok(());
    }
    let probe = temporary_name(&destination)?;
    File::create_new(&probe)
        .and_then(|_| fs::remove_file(&probe))
        .map_err(|source| OutputError::Write {
            path: path.to_owned(),
            source,
        })
}

/// Writes `contents` to `path` atomically: to a temporary file beside the destination (a
/// link's target), renamed over it. The directory is created if needed.
pub fn write_file(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    let failed = |source| OutputError::Write {
        path: path.to_owned(),
        source,
    };
    let destination = resolve(path)?;
    fs::create_dir_all(parent_of(&destination)).map_err(failed)?;
    let temporary = temporary_name(&destination)?;
    let written = File::create(&temporary).and_then(|mut file| {
        file.write_all(contents)?;
        file.sync_all()
    });
    if let Err(source) = written {
        let _ = fs::remove_file(&temporary);
        return Err(failed(source));
    }
    fs::rename(&temporary, &destination).map_err(|source| {
        let _ = fs::remove_file(&temporary);
        failed(source)
    })
}

/// Where a write to `path` lands: `path` itself, or the final target of a link; refused
/// when that exists and is not a regular file.
fn resolve(path: &Path) -> Result<PathBuf, OutputError> {
    if path.file_name().is_none() {
        return Err(OutputError::NotAFileName {
            path: path.to_owned(),
        });
    }
    let not_regular = |kind| OutputError::NotARegularFile {
        path: path.to_owned(),
        kind,
    };
    let destination = match fs::symlink_metadata(path) {
        Err(_) => return Ok(path.to_owned()),
        Ok(meta) if meta.file_type().is_symlink() => {
            fs::canonicalize(path).map_err(|_| not_regular("a link to nothing"))?
        }
        Ok(_) => path.to_owned(),
    };
    let meta = fs::metadata(&destination).map_err(|_| not_regular("unreadable"))?;
    if meta.is_file() {
        Ok(destination)
    } else if meta.is_dir() {
        Err(OutputError::NotAFileName {
            path: path.to_owned(),
        })
    } else {
        Err(not_regular(special_kind(&meta)))
    }
}

#[cfg(unix)]
fn special_kind(meta: &fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let kind = meta.file_type();
    if kind.is_char_device() || kind.is_block_device() {
        "a device"
    } else if kind.is_fifo() {
        "a FIFO"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "not a file"
    }
}

#[cfg(not(unix))]
fn special_kind(_: &fs::Metadata) -> &'static str {
    "not a file"
}

fn parent_of(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

fn temporary_name(destination: &Path) -> Result<PathBuf, OutputError> {
    let name = destination
        .file_name()
        .ok_or_else(|| OutputError::NotAFileName {
            path: destination.to_owned(),
        })?;
    Ok(parent_of(destination).join(format!(
        ".{}.{}.partial",
        name.to_string_lossy(),
        std::process::id()
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let base =
            std::env::temp_dir().join(format!("experiments-output-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&base);
        base
    }

    #[test]
    fn a_file_is_not_a_directory_and_nothing_is_created_by_checking() {
        let base = scratch("check");
        let dir = OutputDir::check(&base.join("run")).unwrap();
        assert!(!base.exists(), "check must not create anything");
        let mut files = dir.open().unwrap();
        files.write("a.txt", b"first").unwrap();
        files.write("a.txt", b"second").unwrap();
        assert_eq!(fs::read(base.join("run/a.txt")).unwrap(), b"second");
        let leftovers: Vec<_> = fs::read_dir(base.join("run"))
            .unwrap()
            .filter_map(Result::ok)
            .filter(|e| e.file_name().to_string_lossy().ends_with(".partial"))
            .collect();
        assert!(leftovers.is_empty());
        assert!(matches!(
            OutputDir::check(&base.join("run/a.txt")),
            Err(OutputError::NotADirectory { .. })
        ));
        drop(files);
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn a_second_run_cannot_write_into_a_locked_directory() {
        let base = scratch("lock");
        let dir = OutputDir::check(&base).unwrap();
        let first = dir.open().unwrap();
        assert!(matches!(dir.open(), Err(OutputError::Busy { .. })));
        drop(first);
        assert!(dir.open().is_ok(), "the lock goes with the run");
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn a_finished_run_leaves_only_its_own_files_and_never_a_users() {
        let base = scratch("stale");
        let dir = OutputDir::check(&base).unwrap();
        let mut first = dir.open().unwrap();
        first.write("a.svg", b"a").unwrap();
        first.write("b.svg", b"b").unwrap();
        first.finish().unwrap();
        fs::write(base.join("notes.txt"), "mine").unwrap();
        let mut second = dir.open().unwrap();
        second.write("a.svg", b"a2").unwrap();
        assert_eq!(second.finish().unwrap(), vec!["a.svg".to_owned()]);
        assert!(
            !base.join("b.svg").exists(),
            "the earlier run's file stays behind"
        );
        assert_eq!(fs::read_to_string(base.join("notes.txt")).unwrap(), "mine");
        fs::remove_dir_all(&base).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn devices_and_fifos_are_refused_and_links_are_written_through() {
        let base = scratch("special");
        fs::create_dir_all(&base).unwrap();
        for device in ["/dev/null", "/dev/full"] {
            let error = write_file(Path::new(device), b"x").unwrap_err();
            assert!(
                matches!(
                    error,
                    OutputError::NotARegularFile {
                        kind: "a device",
                        ..
                    }
                ),
                "{device}: {error}"
            );
            assert!(check_file(Path::new(device)).is_err());
        }
        let target = base.join("target.txt");
        fs::write(&target, "old").unwrap();
        let link = base.join("link.txt");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write_file(&link, b"new").unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        let dangling = base.join("dangling.txt");
        std::os::unix::fs::symlink(base.join("nowhere"), &dangling).unwrap();
        assert!(matches!(
            write_file(&dangling, b"x"),
            Err(OutputError::NotARegularFile { .. })
        ));
        assert!(matches!(
            write_file(&base, b"x"),
            Err(OutputError::NotAFileName { .. })
        ));
        fs::remove_dir_all(&base).unwrap();
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn an_unwritable_destination_is_named_not_its_temporary() {
        let error = check_file(Path::new("/proc/version")).unwrap_err();
        let message = error.to_string();
        assert!(message.contains("/proc/version"), "{message}");
        assert!(!message.contains(".partial"), "{message}");
    }
}
