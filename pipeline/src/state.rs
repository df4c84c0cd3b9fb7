//! `<out>/.rockfrag/state.json`: what each stage last wrote, under which key.
//!
//! The state is written after a stage's tables are in place (key last), so an interrupted run
//! leaves either the old key (the stage reruns) or the new one (its outputs are complete).
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One output file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutputState {
    /// SHA-256 of the file.
    pub sha256: String,
    /// Rows in the table.
    pub rows: u64,
}

/// A stage as last completed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageState {
    /// Code version.
    pub version: u32,
    /// Stage key.
    pub key: String,
    /// Parameters.
    pub params: serde_json::Value,
    /// Upstream stage keys.
    pub upstream: BTreeMap<String, String>,
    /// Unit keys by record id (per-record stages) or by file (records stage).
    pub units: BTreeMap<String, String>,
    /// Output files (name in the output directory → state).
    pub outputs: BTreeMap<String, OutputState>,
    /// Seconds the stage took when it last wrote its tables (computing or reading its units,
    /// fitting, writing); not part of the key.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

/// The run state of an output directory.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    /// Stages by name.
    pub stages: BTreeMap<String, StageState>,
}

/// Path of the state file.
pub fn state_path(out: &Path) -> PathBuf {
    out.join(".rockfrag").join("state.json")
}

impl RunState {
    /// The state of `out`, or empty when none (or unreadable: then every stage reruns).
    pub fn load(out: &Path) -> RunState {
        std::fs::read(state_path(out))
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .unwrap_or_default()
    }

    /// Save atomically.
    pub fn save(&self, out: &Path) -> anyhow::Result<()> {
        let bytes = serde_json::to_vec_pretty(self)?;
        rockfrag_outputs::write_atomic(&state_path(out), &bytes)?;
        Ok(())
    }
}
