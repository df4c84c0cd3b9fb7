//! Temporary files left by killed writers.
//!
//! Every table, plot and cache unit is written to `.NAME.tmp-PID-N` beside its final path, then
//! renamed into place ([`rockfrag_outputs::write_atomic`]); a writer killed between the two
//! (node failure, Slurm time limit, `scancel`, Ctrl-C) leaves the temporary file behind. Such a
//! file is never read as a unit or a table (only final names are), so it is harmless but takes
//! space. A plain run removes those older than [`ORPHAN_AGE`] before it starts — a live writer
//! holds its temporary file for milliseconds (serialise, write, fsync, rename), so an hour-old
//! one belongs to no live writer on any node of a shared filesystem — and `rockfrag status`
//! counts them. Age is used only here, never in a cache key.
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// Age beyond which a temporary file is an orphan.
pub const ORPHAN_AGE: Duration = Duration::from_secs(3600);

/// Whether `name` is a temporary name of [`rockfrag_outputs::write_atomic`].
pub fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.contains(".tmp-")
}

/// Temporary files under `out` (tables, plots, the cache, the shards' folders), each with its
/// age (`None` when the filesystem gives no modification time), in path order.
pub fn temporary_files(out: &Path) -> Vec<(PathBuf, Option<Duration>)> {
    fn walk(dir: &Path, now: SystemTime, found: &mut Vec<(PathBuf, Option<Duration>)>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for e in entries.flatten() {
            let path = e.path();
            let Ok(kind) = e.file_type() else { continue };
            if kind.is_dir() {
                walk(&path, now, found);
            } else if kind.is_file() && is_temporary(&e.file_name().to_string_lossy()) {
                let age = e.metadata().ok().and_then(|m| m.modified().ok()).and_then(|t| now.duration_since(t).ok());
                found.push((path, age));
            }
        }
    }
    let mut found = Vec::new();
    walk(out, SystemTime::now(), &mut found);
    found.sort();
    found
}

/// Whether a temporary file of age `age` (`None`: unknown) is an orphan at threshold `threshold`.
pub fn is_orphan(age: Option<Duration>, threshold: Duration) -> bool {
    age.is_some_and(|a| a >= threshold)
}

/// Remove the temporary files under `out` older than `age`; returns how many were removed.
/// A file that vanished meanwhile (another process removed or renamed it) is not an error.
pub fn remove_orphans(out: &Path, age: Duration) -> anyhow::Result<usize> {
    let mut removed = 0;
    for (path, file_age) in temporary_files(out) {
        if is_orphan(file_age, age) {
            match std::fs::remove_file(&path) {
                Ok(()) => removed += 1,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(anyhow::Error::new(e).context(format!("removing the orphaned temporary file {}", path.display()))),
            }
        }
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the files created here, with modification times set explicitly (exact).
    #[test]
    fn only_old_temporary_files_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let unit = dir.path().join(".rockfrag/cache/ims/ab");
        std::fs::create_dir_all(&unit).unwrap();
        let old = unit.join(".abcd.json.tmp-77-0");
        let young = dir.path().join(".spectra.parquet.tmp-88-1");
        let final_unit = unit.join("abcd.json");
        for f in [&old, &young, &final_unit] {
            std::fs::write(f, b"x").unwrap();
        }
        let two_hours_ago = SystemTime::now() - Duration::from_secs(7200);
        std::fs::File::options().write(true).open(&old).unwrap().set_modified(two_hours_ago).unwrap();
        std::fs::File::options().write(true).open(&final_unit).unwrap().set_modified(two_hours_ago).unwrap();
        assert_eq!(temporary_files(dir.path()).len(), 2);
        assert_eq!(remove_orphans(dir.path(), ORPHAN_AGE).unwrap(), 1);
        assert!(!old.exists() && young.exists() && final_unit.exists());
    }
}
