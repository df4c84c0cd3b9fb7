//! Shards and waves: one study's units spread over many processes (e.g. a Slurm array job).
//!
//! A study's expensive work is a set of *units*, each cached under a content key (see
//! [`crate::cache`]):
//!
//! * **wave 0** — the per-record units of the per-record stages (`ims`, `spectra`,
//!   `responses`, `wall_responses`, `flexible_sweeps`): they depend on the records only;
//! * **wave 1** — the units that depend on wave 0's tables: the record traces of the
//!   fragility methods (every cloud-to-IDA, MSA and IDA rerun of one record of one
//!   structure × configuration, sequential within the record because each scale follows from
//!   the previous results) and the `wall_profiles` runs (their records are selected from the
//!   spectra).
//!
//! `rockfrag run --shard K/N --wave W` computes shard K's share of wave W: of every stage's
//! unit list (in its deterministic order), unit `i` belongs to shard `(i + o) mod N`, where the
//! offset `o` is a hash of the stage (and structure × configuration for record traces), so that
//! shard 0 does not take record 0 of every list. A unit another shard owns is never computed;
//! a stage that lacks such a unit is left unwritten (`LeftToOtherShards`), and the shard goes
//! on with the stages that do not need it. Tables of a shard go to a private scratch folder
//! (`<out>/.rockfrag/shards/wave<W>/task<K>of<N>/`); only the cache is shared. The aggregates
//! (fits, tables, plots, summary, manifest) are written once, by a plain `rockfrag run` after
//! the last wave (the *merge*), which finds every unit in the cache — so the outputs are the
//! bytes a single-machine run writes, whatever N.
//!
//! Faults: a unit is cached as soon as it is done (atomic rename), so a task killed mid-unit
//! loses only its unfinished units, and running the same shard again computes exactly those.
//! Two writers of the same unit write the same bytes to distinct temporary files and rename
//! them in turn; a reader sees either no file or a whole one. Each shard leaves a marker
//! (`<out>/.rockfrag/shards/wave<W>/task<K>of<N>.json`: running, completed or failed, with
//! counts and the Slurm job) that `rockfrag status` reports.
use anyhow::{bail, Context};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The waves of a study, in order.
pub const WAVES: &[(u32, &str)] = &[(0, "per-record model runs"), (1, "record traces of the fragility methods and wall-profile runs")];

/// Shard K of N of one wave, with the counts of what it did.
#[derive(Debug, Clone)]
pub struct Share {
    /// Shard index K (0-based).
    pub index: usize,
    /// Number of shards N.
    pub count: usize,
    /// Wave.
    pub wave: u32,
    counters: Arc<Counters>,
}

#[derive(Debug, Default)]
struct Counters {
    computed: AtomicUsize,
    cached: AtomicUsize,
    left: AtomicUsize,
}

/// Counts of a shard's units.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShareCounts {
    /// Units this shard computed.
    pub computed: usize,
    /// Units it found in the cache.
    pub cached: usize,
    /// Units it left to other shards (not cached when it looked).
    pub left_to_others: usize,
}

/// A stage could not be completed because units it needs belong to other shards.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LeftToOtherShards {
    /// Stage.
    pub stage: String,
    /// Units left.
    pub units: usize,
}

impl std::fmt::Display for LeftToOtherShards {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "stage `{}`: {} unit(s) belong to other shards", self.stage, self.units)
    }
}

impl std::error::Error for LeftToOtherShards {}

/// Whether `e` (or an error it wraps) is [`LeftToOtherShards`].
pub fn is_left(e: &anyhow::Error) -> bool {
    e.chain().any(|c| c.is::<LeftToOtherShards>())
}

/// The lists of a stage (one per structure) run in turn: in a shard, a list with units left to
/// other shards does not stop the next lists (each shard must reach all its units); the stage
/// still ends with [`LeftToOtherShards`] after the last list.
#[derive(Debug, Default)]
pub struct LeftTally {
    left: Option<LeftToOtherShards>,
}

impl LeftTally {
    /// `Ok(None)` for a list left (partly) to other shards, the list's result otherwise.
    pub fn take<T>(&mut self, result: anyhow::Result<T>) -> anyhow::Result<Option<T>> {
        match result {
            Err(e) if is_left(&e) => {
                let units = e.chain().find_map(|c| c.downcast_ref::<LeftToOtherShards>()).map_or(0, |l| l.units);
                let stage = e.chain().find_map(|c| c.downcast_ref::<LeftToOtherShards>()).map(|l| l.stage.clone()).unwrap_or_default();
                let entry = self.left.get_or_insert(LeftToOtherShards { stage, units: 0 });
                entry.units += units;
                Ok(None)
            }
            r => r.map(Some),
        }
    }

    /// `Err(LeftToOtherShards)` when any list was left.
    pub fn finish(self) -> anyhow::Result<()> {
        match self.left {
            Some(l) => Err(l.into()),
            None => Ok(()),
        }
    }
}

/// FNV-1a of a text (a stable, platform-independent offset).
fn offset_of(text: &str) -> usize {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    (h % (1 << 31)) as usize
}

impl Share {
    /// Parse `K/N` (0 ≤ K < N) for `wave`.
    pub fn parse(text: &str, wave: u32) -> anyhow::Result<Share> {
        let (k, n) = text.split_once('/').with_context(|| format!("--shard `{text}`: expected K/N, e.g. 0/4"))?;
        let index: usize = k.trim().parse().with_context(|| format!("--shard `{text}`: K is not a number"))?;
        let count: usize = n.trim().parse().with_context(|| format!("--shard `{text}`: N is not a number"))?;
        if count == 0 || index >= count {
            bail!("--shard `{text}`: need 0 ≤ K < N");
        }
        if !WAVES.iter().any(|(w, _)| *w == wave) {
            bail!("--wave {wave}: the waves are {}", WAVES.iter().map(|(w, _)| w.to_string()).collect::<Vec<_>>().join(", "));
        }
        Ok(Share { index, count, wave, counters: Arc::default() })
    }

    /// Whether unit `position` of the list `list` (a stage, or a structure × configuration)
    /// belongs to this shard.
    pub fn owns(&self, list: &str, position: usize) -> bool {
        (position.wrapping_add(offset_of(list))) % self.count == self.index
    }

    /// Count a computed unit.
    pub fn computed(&self) {
        self.counters.computed.fetch_add(1, Ordering::Relaxed);
    }

    /// Count a unit found in the cache.
    pub fn cached(&self) {
        self.counters.cached.fetch_add(1, Ordering::Relaxed);
    }

    /// Count a unit left to another shard.
    pub fn left(&self) {
        self.counters.left.fetch_add(1, Ordering::Relaxed);
    }

    /// The counts so far.
    pub fn counts(&self) -> ShareCounts {
        ShareCounts {
            computed: self.counters.computed.load(Ordering::Relaxed),
            cached: self.counters.cached.load(Ordering::Relaxed),
            left_to_others: self.counters.left.load(Ordering::Relaxed),
        }
    }

    /// `task<K>of<N>`.
    pub fn label(&self) -> String {
        format!("task{}of{}", self.index, self.count)
    }

    /// The shard's private folder for its tables.
    pub fn scratch_dir(&self, out: &Path) -> PathBuf {
        shards_dir(out).join(format!("wave{}", self.wave)).join(self.label())
    }

    /// The shard's marker file.
    pub fn marker_path(&self, out: &Path) -> PathBuf {
        shards_dir(out).join(format!("wave{}", self.wave)).join(format!("{}.json", self.label()))
    }
}

/// `<out>/.rockfrag/shards`.
pub fn shards_dir(out: &Path) -> PathBuf {
    out.join(".rockfrag").join("shards")
}

/// State of a shard, as its marker records it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MarkerState {
    /// Started and not finished: still running, or killed (node failure, time limit, scancel).
    Running,
    /// Finished.
    Completed,
    /// Stopped by an error.
    Failed,
}

/// A shard's marker: what it is doing or did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    /// Wave.
    pub wave: u32,
    /// Shard index.
    pub index: usize,
    /// Shard count.
    pub count: usize,
    /// State.
    pub state: MarkerState,
    /// Counts (at the end).
    pub counts: ShareCounts,
    /// Stages left incomplete because other shards own some of their units.
    pub stages_left: Vec<String>,
    /// Error of a failed shard.
    pub error: Option<String>,
    /// Slurm job (`SLURM_ARRAY_JOB_ID_SLURM_ARRAY_TASK_ID` or `SLURM_JOB_ID`) when under Slurm.
    pub slurm_job: Option<String>,
    /// Host name.
    pub host: Option<String>,
    /// Wall time in seconds (at the end).
    pub seconds: Option<f64>,
}

impl Marker {
    /// A running marker of `share`.
    pub fn running(share: &Share) -> Marker {
        let slurm_job = match (std::env::var("SLURM_ARRAY_JOB_ID"), std::env::var("SLURM_ARRAY_TASK_ID"), std::env::var("SLURM_JOB_ID")) {
            (Ok(a), Ok(t), _) => Some(format!("{a}_{t}")),
            (_, _, Ok(j)) => Some(j),
            _ => None,
        };
        let host = std::fs::read_to_string("/proc/sys/kernel/hostname").ok().map(|h| h.trim().to_owned());
        Marker {
            wave: share.wave,
            index: share.index,
            count: share.count,
            state: MarkerState::Running,
            counts: ShareCounts::default(),
            stages_left: Vec::new(),
            error: None,
            slurm_job,
            host,
            seconds: None,
        }
    }

    /// Write the marker of `share` atomically.
    pub fn write(&self, share: &Share, out: &Path) -> anyhow::Result<()> {
        let bytes = serde_json::to_vec_pretty(self).context("encoding a shard marker")?;
        rockfrag_outputs::write_atomic(&share.marker_path(out), &bytes)?;
        Ok(())
    }
}

/// Every shard marker under `out`, by wave then task.
pub fn markers(out: &Path) -> Vec<Marker> {
    let mut all = Vec::new();
    for (wave, _) in WAVES {
        let dir = shards_dir(out).join(format!("wave{wave}"));
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for e in entries.flatten() {
            let path = e.path();
            if path.extension().is_some_and(|x| x == "json") {
                if let Some(m) = std::fs::read(&path).ok().and_then(|b| serde_json::from_slice::<Marker>(&b).ok()) {
                    all.push(m);
                }
            }
        }
    }
    all.sort_by_key(|m| (m.wave, m.count, m.index));
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    // Every position belongs to exactly one of N shards (a partition), whatever the list.
    #[test]
    fn shares_partition_every_list() {
        for n in 1..6 {
            let shares: Vec<Share> = (0..n).map(|k| Share::parse(&format!("{k}/{n}"), 0).unwrap()).collect();
            for list in ["ims", "wall_3/clutched", ""] {
                for i in 0..50 {
                    assert_eq!(shares.iter().filter(|s| s.owns(list, i)).count(), 1);
                }
            }
        }
    }

    #[test]
    fn bad_shards_are_rejected() {
        for bad in ["4/4", "1", "a/2", "0/0", "-1/3"] {
            assert!(Share::parse(bad, 0).is_err(), "{bad}");
        }
        assert!(Share::parse("0/2", 7).is_err());
    }
}
