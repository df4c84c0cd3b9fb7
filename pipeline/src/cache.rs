//! The content-addressed cache of per-record stage results.
//!
//! Layout: `<out>/.rockfrag/cache/<stage>/<key[..2]>/<key>.json`. An entry is written atomically
//! (temporary file + rename) and is immutable: the key is a hash of everything the value depends
//! on, so a hit is always valid. A missing or unreadable entry is a miss, never an error.
use anyhow::Context;
use serde::{de::DeserializeOwned, Serialize};
use std::path::{Path, PathBuf};

/// Handle to a cache directory, and the share of its units this process computes (all of
/// them, unless the process is a shard of a wave: see [`crate::shard`]).
#[derive(Debug, Clone)]
pub struct Cache {
    root: PathBuf,
    share: Option<crate::shard::Share>,
}

impl Cache {
    /// The cache under an output directory.
    pub fn in_output_dir(out: &Path) -> Cache {
        Cache {
            root: out.join(".rockfrag").join("cache"),
            share: None,
        }
    }

    /// The same cache, computing only `share`'s units.
    pub fn with_share(self, share: crate::shard::Share) -> Cache {
        Cache { share: Some(share), ..self }
    }

    /// The share of units this process computes (`None`: every unit).
    pub fn share(&self) -> Option<&crate::shard::Share> {
        self.share.as_ref()
    }

    /// Number of entries of `stage` (for `rockfrag status`).
    pub fn count(&self, stage: &str) -> usize {
        let Ok(shards) = std::fs::read_dir(self.root.join(stage)) else { return 0 };
        shards
            .flatten()
            .filter_map(|d| std::fs::read_dir(d.path()).ok())
            .map(|entries| entries.flatten().filter(|e| e.path().extension().is_some_and(|x| x == "json")).count())
            .sum()
    }

    fn entry(&self, stage: &str, key: &str) -> PathBuf {
        let shard = key.get(..2).unwrap_or("00");
        self.root.join(stage).join(shard).join(format!("{key}.json"))
    }

    /// The value stored under `stage`/`key`, if present and decodable.
    pub fn get<T: DeserializeOwned>(&self, stage: &str, key: &str) -> Option<T> {
        let text = std::fs::read(self.entry(stage, key)).ok()?;
        serde_json::from_slice(&text).ok()
    }

    /// Whether an entry exists (without decoding it).
    pub fn contains(&self, stage: &str, key: &str) -> bool {
        self.entry(stage, key).is_file()
    }
    /// The cached value under `key`, or `compute()` stored under it (atomically) and returned.
    pub fn get_or_put<T: Serialize + DeserializeOwned>(&self, stage: &str, key: &str, compute: impl FnOnce() -> anyhow::Result<T>) -> anyhow::Result<T> {
        if let Some(hit) = self.get(stage, key) {
            return Ok(hit);
        }
        let value = compute()?;
        self.put(stage, key, &value)?;
        Ok(value)
    }


    /// Store `value` under `stage`/`key`, atomically.
    pub fn put<T: Serialize>(&self, stage: &str, key: &str, value: &T) -> anyhow::Result<()> {
        let path = self.entry(stage, key);
        let bytes = serde_json::to_vec(value).context("encoding a cache entry")?;
        rockfrag_outputs::write_atomic(&path, &bytes)?;
        Ok(())
    }
}
