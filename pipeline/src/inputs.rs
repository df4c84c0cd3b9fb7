//! Input discovery: the record files of a study, read and hashed once per run.
use crate::hash::sha256_hex;
use anyhow::Context;
use rayon::prelude::*;
use rockfrag_catalogue::{discover, RecordFile};
use rockfrag_records::Record;
use std::path::PathBuf;
use std::sync::OnceLock;

/// One input file with its bytes and content hash.
#[derive(Debug)]
pub struct InputFile {
    /// The discovered file.
    pub file: RecordFile,
    /// File bytes as stored (possibly gzip).
    pub bytes: Vec<u8>,
    /// SHA-256 of `bytes`.
    pub sha256: String,
    parsed: OnceLock<Record>,
}

impl InputFile {
    /// Parse the record (once per run; later calls reuse the result).
    pub fn record(&self) -> Result<&Record, rockfrag_records::RecordError> {
        if let Some(record) = self.parsed.get() {
            return Ok(record);
        }
        let record = rockfrag_records::parse_bytes(&self.file.path, &self.bytes)?;
        Ok(self.parsed.get_or_init(|| record))
    }
}

/// Discover, read and hash the study's record files (in parallel; order = record id, quantity).
pub fn load_inputs(paths: &[PathBuf]) -> anyhow::Result<Vec<InputFile>> {
    let files = discover(paths)?;
    files
        .into_par_iter()
        .map(|file| {
            let bytes = std::fs::read(&file.path).with_context(|| format!("{}: cannot read", file.path.display()))?;
            let sha256 = sha256_hex(&bytes);
            Ok(InputFile {
                file,
                bytes,
                sha256,
                parsed: OnceLock::new(),
            })
        })
        .collect()
}
