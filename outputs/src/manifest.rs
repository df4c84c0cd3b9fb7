//! `manifest.json`: what a run read, with which parameters and code, and what it wrote.
//!
//! The manifest holds no wall-clock time or absolute path, so two runs of the same study on the
//! same inputs write byte-identical manifests (the reproducibility check in CI compares them).
use crate::{write_atomic, OutputError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// One input file of the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputEntry {
    /// File name relative to its records directory.
    pub file: String,
    /// SHA-256 of its bytes (hex).
    pub sha256: String,
    /// Size in bytes.
    pub bytes: u64,
    /// `used`, `excluded` (by the study's selection) or `rejected` (invalid, `--keep-going`).
    pub status: String,
}

/// One stage of the graph and the cache key its outputs were computed under.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageEntry {
    /// Stage name.
    pub name: String,
    /// Stage code version (bumped when its results would change).
    pub version: u32,
    /// Content hash of version, parameters and upstream keys (hex).
    pub key: String,
    /// Wall-clock seconds the stage took when it last wrote its tables (absent for a manifest
    /// written before timings were recorded). The one field of the manifest that differs
    /// between two runs of the same study.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

/// One table written by the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableEntry {
    /// File name inside the output directory.
    pub file: String,
    /// Number of rows.
    pub rows: u64,
    /// SHA-256 of the file bytes (hex).
    pub sha256: String,
    /// Key of the stage that produced it.
    pub stage_key: String,
}

/// The run manifest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunManifest {
    /// rockfrag version that wrote it.
    pub rockfrag_version: String,
    /// Study name.
    pub study: String,
    /// SHA-256 of the study file text (or of the built-in default study).
    pub study_sha256: String,
    /// Study parameters as resolved (defaults filled in).
    pub parameters: serde_json::Value,
    /// Crate versions of the stage implementations.
    pub versions: BTreeMap<String, String>,
    /// Stages with their keys, in execution order.
    pub stages: Vec<StageEntry>,
    /// Input files, sorted by name.
    pub inputs: Vec<InputEntry>,
    /// Tables written, sorted by file name.
    pub tables: Vec<TableEntry>,
}

impl RunManifest {
    /// Write as pretty JSON, atomically.
    pub fn write(&self, path: &Path) -> Result<(), OutputError> {
        let mut text = serde_json::to_string_pretty(self).map_err(|source| OutputError::Json {
            path: path.to_path_buf(),
            source,
        })?;
        text.push('\n');
        write_atomic(path, text.as_bytes())
    }

    /// Read a manifest written by [`RunManifest::write`].
    pub fn read(path: &Path) -> Result<RunManifest, OutputError> {
        let text = std::fs::read_to_string(path).map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            action: "read",
            source,
        })?;
        serde_json::from_str(&text).map_err(|source| OutputError::Json {
            path: path.to_path_buf(),
            source,
        })
    }
}
