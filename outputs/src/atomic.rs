//! Atomic file replacement: write to a sibling temporary file, flush, then rename over the target.
//!
//! A reader (or a rerun after a crash) sees either the complete old file or the complete new one,
//! never a partial write. The temporary name carries the process id and a per-process counter so
//! that concurrent writers never collide; it is removed if writing fails.
use crate::OutputError;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_owned());
    // pid + a per-process counter: distinct for concurrent writers, threads included.
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    path.with_file_name(format!(".{name}.tmp-{}-{n}", std::process::id()))
}

/// Write `path` atomically by calling `fill` on a temporary file, then renaming it into place.
///
/// Parent directories are created. On any error (or a panic in `fill`) the temporary file is
/// removed and `path` is left untouched.
pub fn write_atomic_with<F>(path: &Path, fill: F) -> Result<(), OutputError>
where
    F: FnOnce(&mut File) -> Result<(), OutputError>,
{
    let io = |action: &'static str, source: std::io::Error| OutputError::Io {
        path: path.to_path_buf(),
        action,
        source,
    };
    if let Some(parent) = path.parent() {
        if !parent.as_os_str().is_empty() {
            std::fs::create_dir_all(parent).map_err(|e| io("create directory", e))?;
        }
    }
    let tmp = TempFile::new(temp_path(path));
    {
        let mut file = File::create(&tmp.0).map_err(|e| io("create", e))?;
        fill(&mut file)?;
        file.flush().map_err(|e| io("write", e))?;
        file.sync_all().map_err(|e| io("sync", e))?;
    }
    std::fs::rename(&tmp.0, path).map_err(|e| io("rename", e))?;
    tmp.disarm();
    Ok(())
}

/// A temporary file removed when dropped — on an error return and also when `fill` panics —
/// unless [`TempFile::disarm`]ed after the rename.
struct TempFile(PathBuf, bool);

impl TempFile {
    fn new(path: PathBuf) -> Self {
        TempFile(path, true)
    }

    fn disarm(mut self) {
        self.1 = false;
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        if self.1 {
            let _ = std::fs::remove_file(&self.0);
        }
    }
}

/// Write `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    write_atomic_with(path, |file| {
        file.write_all(bytes).map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            action: "write",
            source,
        })
    })
}
