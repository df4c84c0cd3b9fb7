//! `rockfrag bench --study`: the default study's cold wall time, per-stage times and peak
//! resident memory (issue 14), and the no-op rerun's time — measured, never asserted in tests.
//!
//! The study runs in a child process (this executable, `rockfrag -q run`) on a fresh output
//! folder, so its peak resident set is the child's own (`getrusage(RUSAGE_CHILDREN)`, the
//! largest `ru_maxrss` among the waited-for children — the only child is the run), and the
//! per-stage seconds are those the run recorded in its `manifest.json`.
use anyhow::{bail, Context};
use std::fmt::Write;
use std::process::Command;
use std::time::Instant;

/// Peak resident set size (bytes) of the largest waited-for child process so far.
fn children_peak_rss_bytes() -> Option<u64> {
    // SAFETY: getrusage only writes the struct it is given; a zeroed rusage is a valid value.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let rc = unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) };
    // ru_maxrss is in kilobytes on Linux
    (rc == 0).then(|| u64::try_from(usage.ru_maxrss).unwrap_or(0) * 1024)
}

/// Run the default study cold (`--wall-records N` when given) with `jobs` threads in a temporary
/// folder, then once more (the no-op rerun); returns the printed report.
pub fn bench_study(wall_records: Option<usize>, jobs: usize) -> anyhow::Result<String> {
    let exe = std::env::current_exe().context("locating the rockfrag executable")?;
    let tmp = crate::bench_sharding::Scratch(std::env::temp_dir().join(format!("rockfrag-bench-study-{}", std::process::id())));
    let out = tmp.path().join("out");
    let run = || -> anyhow::Result<f64> {
        let mut cmd = Command::new(&exe);
        cmd.args(["-q", "-j", &jobs.to_string(), "run", "--out"]).arg(&out);
        if let Some(n) = wall_records {
            cmd.args(["--wall-records", &n.to_string()]);
        }
        let t = Instant::now();
        let status = cmd.stdout(std::process::Stdio::null()).status().context("starting the study")?;
        if !status.success() {
            bail!("the default study failed ({status})");
        }
        Ok(t.elapsed().as_secs_f64())
    };
    let cold = run()?;
    let peak = children_peak_rss_bytes();
    let noop = run()?;
    let manifest = rockfrag_outputs::RunManifest::read(&out.join("manifest.json"))?;
    let mut s = String::new();
    let what = wall_records.map_or("the default study".to_owned(), |n| format!("the default study with --wall-records {n}"));
    writeln!(s, "{what}, {jobs} thread(s), cold cache:")?;
    writeln!(s, "  wall time            {:>9.1} s ({})", cold, crate::progress::duration_text(cold))?;
    match peak {
        Some(b) => writeln!(s, "  peak resident memory {:>9.1} MB", b as f64 / 1e6)?,
        None => writeln!(s, "  peak resident memory unavailable (getrusage failed)")?,
    }
    writeln!(s, "  no-op rerun          {noop:>9.2} s")?;
    writeln!(s, "  per stage (seconds recorded in manifest.json):")?;
    for stage in &manifest.stages {
        let t = stage.seconds.unwrap_or(f64::NAN);
        writeln!(s, "    {:<16} {:>9.1} s  {:>5.1} %", stage.name, t, 100.0 * t / cold)?;
    }
    let tables: u64 = manifest.tables.iter().map(|t| t.rows).sum();
    writeln!(s, "  {} tables, {tables} rows", manifest.tables.len())?;
    Ok(s)
}
