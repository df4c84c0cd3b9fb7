//! `rockfrag bench --sharding`: what sharding a study costs (issue 12), measured.
//!
//! * **Per-unit overhead** on a synthetic study of 10⁵ units: the ownership decision
//!   ([`Share::owns`]), a cache miss (the existence check a shard makes before computing or
//!   leaving a unit), a cache write (atomic rename) and a cache hit (read and decode) of a
//!   unit the size of a fibre-wall run's row — to be set against a 0.1–0.3 s model run.
//! * **Throughput** of wave 0 of the reduced default study (`--wall-records N`) on this
//!   machine: one process with one shard, two shards as two concurrent processes, and one
//!   process on every core, each from a cold cache (units per second, ratio to one process).
use crate::cache::Cache;
use crate::shard::Share;
use anyhow::{bail, Context};
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Synthetic units of the overhead measurement.
pub const SYNTHETIC_UNITS: usize = 100_000;

/// A unit of the size of a fibre-wall run's cached row (≈ 1 kB of JSON).
#[derive(serde::Serialize, serde::Deserialize)]
struct SyntheticUnit {
    record_id: String,
    values: Vec<f64>,
}

/// A scratch folder removed when dropped.
/// A scratch folder removed when dropped.
pub(crate) struct Scratch(pub(crate) std::path::PathBuf);

impl Scratch {
    /// The folder.
    pub(crate) fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The report text.
pub fn bench_sharding(wall_records: usize) -> anyhow::Result<String> {
    let mut s = String::new();
    let tmp = Scratch(std::env::temp_dir().join(format!("rockfrag-bench-sharding-{}", std::process::id())));
    std::fs::create_dir_all(tmp.path()).with_context(|| format!("creating {}", tmp.path().display()))?;
    let cache = Cache::in_output_dir(tmp.path());
    let keys: Vec<String> = (0..SYNTHETIC_UNITS).map(|i| crate::hash::sha256_hex(format!("unit {i}").as_bytes())).collect();
    let share = Share::parse("1/4", 0)?;
    let per_unit = |t: Instant, n: usize| t.elapsed().as_secs_f64() / n as f64 * 1e6;

    let t = Instant::now();
    let owned = (0..SYNTHETIC_UNITS).filter(|&i| share.owns("wall_responses:0123", i)).count();
    let owns_us = per_unit(t, SYNTHETIC_UNITS);
    let t = Instant::now();
    let hits = keys.iter().filter(|k| cache.contains("synthetic", k)).count();
    let miss_us = per_unit(t, SYNTHETIC_UNITS);
    if hits != 0 {
        bail!("a fresh cache has {hits} entries");
    }
    let unit = SyntheticUnit { record_id: "RSN1106_KOBE_KJM000".to_owned(), values: (0..48).map(|k| (k as f64).sqrt() * 1.234_567_891_234e-3).collect() };
    let n_io = SYNTHETIC_UNITS / 10;
    let t = Instant::now();
    for k in &keys[..n_io] {
        cache.put("synthetic", k, &unit)?;
    }
    let put_us = per_unit(t, n_io);
    let t = Instant::now();
    let mut read = 0;
    for k in &keys[..n_io] {
        read += cache.get::<SyntheticUnit>("synthetic", k).map_or(0, |u| u.values.len());
    }
    let get_us = per_unit(t, n_io);
    if read != n_io * unit.values.len() {
        bail!("cache read back {read} values, expected {}", n_io * unit.values.len());
    }
    writeln!(s, "sharding overhead per unit ({SYNTHETIC_UNITS} synthetic units; shard 1/4 owns {owned}):")?;
    writeln!(s, "  ownership decision     {owns_us:>9.3} µs")?;
    writeln!(s, "  cache miss (lookup)    {miss_us:>9.3} µs")?;
    writeln!(s, "  cache write (atomic)   {put_us:>9.3} µs   ({n_io} units of {} bytes)", serde_json::to_vec(&unit)?.len())?;
    writeln!(s, "  cache hit (read+parse) {get_us:>9.3} µs")?;
    let total = owns_us + miss_us + put_us + get_us;
    writeln!(s, "  sum {total:.1} µs = {:.3} % of a 0.1 s unit, {:.3} % of a 0.3 s unit", total / 1e3, total / 3e3)?;

    // throughput of wave 0, cold, by spawning this executable
    let exe = std::env::current_exe().context("locating the rockfrag executable")?;
    let wr = wall_records.to_string();
    let wave0 = |out: &Path, shard: &str, jobs: &str| -> anyhow::Result<std::process::Child> {
        Command::new(&exe)
            .args(["-q", "-j", jobs, "run", "--out"])
            .arg(out)
            .args(["--wall-records", &wr, "--shard", shard, "--wave", "0"])
            .spawn()
            .context("starting a shard")
    };
    let finish = |children: Vec<std::process::Child>| -> anyhow::Result<()> {
        for mut c in children {
            if !c.wait()?.success() {
                bail!("a shard failed");
            }
        }
        Ok(())
    };
    let mut runs = Vec::new();
    for (label, shards, jobs) in [("1 process, 1 shard, 1 thread", 1usize, "1"), ("2 processes, 2 shards, 1 thread each", 2, "1"), ("1 process, 1 shard, 2 threads", 1, "2")] {
        let dir = tmp.path().join(format!("wave0-{shards}-{jobs}"));
        let t = Instant::now();
        let children = (0..shards).map(|k| wave0(&dir, &format!("{k}/{shards}"), jobs)).collect::<anyhow::Result<Vec<_>>>()?;
        finish(children)?;
        let secs = t.elapsed().as_secs_f64();
        let units = crate::shard::markers(&dir).iter().map(|m| m.counts.computed).sum::<usize>();
        runs.push((label, secs, units));
    }
    writeln!(s, "wave 0 of the default study with --wall-records {wall_records}, cold cache:")?;
    let base = runs[0].1;
    for (label, secs, units) in &runs {
        writeln!(s, "  {label:<38} {secs:>7.2} s  {units:>5} units  {:>7.1} units/s  speed-up {:.2}×", *units as f64 / secs, base / secs)?;
    }
    Ok(s)
}
