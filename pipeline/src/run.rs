//! `rockfrag run`: the generic executor of the stage graph.
//!
//! The records stage reads and validates every input first (nothing is written when one is
//! invalid); the planner ([`crate::plan::plan_graph`]) then gives every stage of the study its
//! expected state, and each stage, in graph order, has its tables written only when that state
//! differs from the recorded one (or an output is missing or modified) — tables to temporary
//! files renamed into place, the state (key last) after them. A shard of wave W
//! ([`crate::shard`]) runs the same loop: the stages of earlier waves (their units all cached),
//! its share of wave W's units, nothing later. A plain run then writes `summary.md`, the plots,
//! `manifest.json` and `report.html`.
use crate::cache::Cache;
use crate::inputs::InputFile;
use crate::plan::{self, RecordsPlan};
use crate::progress::Progress;
use crate::stages::{ExecutionCounts, Stage, StageContext, Wave};
use crate::state::{OutputState, RunState, StageState};
use crate::study::Study;
use anyhow::{bail, Context};
use rockfrag_outputs::{InputEntry, RunManifest, StageEntry, Table, TableEntry};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Options of a run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Process the valid files when some are invalid (default: reject the batch).
    pub keep_going: bool,
    /// Progress policy.
    pub progress: Progress,
    /// Compute only this shard's units of one wave (`rockfrag run --shard K/N --wave W`): the
    /// tables go to the shard's scratch folder, only the cache under `out` is shared, and
    /// nothing past the wave is computed (see [`crate::shard`]).
    pub share: Option<crate::shard::Share>,
}

/// What a stage did in a run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StageReport {
    /// Stage name.
    pub name: &'static str,
    /// False when its outputs were already up to date (no work at all).
    pub wrote: bool,
    /// Units from the cache / computed.
    pub counts: ExecutionCounts,
}

/// Summary of a run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunReport {
    /// Input files found.
    pub inputs: usize,
    /// Records selected.
    pub selected: usize,
    /// Files rejected (only with `keep_going`), with reasons.
    pub rejected: Vec<String>,
    /// Files a PEER search report lists that the downloads lack (only with `keep_going`; see
    /// `missing_records.parquet`).
    pub missing: Vec<String>,
    /// Per stage.
    pub stages: Vec<StageReport>,
    /// Stages a shard left incomplete because other shards own some of their units.
    pub left_to_other_shards: Vec<String>,
    /// Temporary files of killed writers removed before a plain run ([`crate::orphans`]).
    pub orphans_removed: usize,
}

/// Write the stage's tables unless its key and outputs are already current; then record the
/// new state (key last) with the seconds it took. Returns whether it wrote.
fn write_stage(out: &Path, run_state: &mut RunState, stage: &dyn Stage, mut state: StageState, tables: impl FnOnce() -> anyhow::Result<Vec<Table>>) -> anyhow::Result<bool> {
    if plan::stale_reasons(stage.name(), &state, run_state, out, stage.outputs()).is_empty() {
        return Ok(false);
    }
    let started = std::time::Instant::now();
    for table in tables()? {
        let file = format!("{}.parquet", table.name);
        let path = out.join(&file);
        let bytes = rockfrag_outputs::table_to_parquet_bytes(&table, &path)?;
        rockfrag_outputs::write_atomic(&path, &bytes)?;
        state.outputs.insert(
            file,
            OutputState {
                sha256: crate::hash::sha256_hex(&bytes),
                rows: table.num_rows() as u64,
            },
        );
    }
    state.seconds = Some(started.elapsed().as_secs_f64());
    run_state.stages.insert(stage.name().to_owned(), state);
    run_state.save(out)?;
    Ok(true)
}

/// What a stage of the graph does in this run.
enum Step {
    /// Execute it (write its tables if stale).
    Execute,
    /// A shard's share of the stage's units only ([`Stage::shard_units`]).
    ShardUnits,
    /// Not in this shard's wave.
    Skip,
}

/// The step of a stage of wave `wave` in a run of `share` (`None`: a plain run, every stage).
fn step(wave: Wave, share: Option<&crate::shard::Share>) -> Step {
    let Some(share) = share else { return Step::Execute };
    match wave.number() {
        Some(w) if w < share.wave => Step::Execute,
        Some(w) if w == share.wave => Step::ShardUnits,
        _ => Step::Skip,
    }
}

/// Run `study` into `options.out`.
pub fn run(study: &Study, options: &RunOptions) -> anyhow::Result<RunReport> {
    let Some(share) = &options.share else {
        // temporary files of writers killed in an earlier run (never read; see crate::orphans)
        let orphans = crate::orphans::remove_orphans(&options.out, crate::orphans::ORPHAN_AGE)?;
        let mut report = run_into(study, options, &options.out, Cache::in_output_dir(&options.out))?;
        report.orphans_removed = orphans;
        return Ok(report);
    };
    // a shard: its marker says what it is doing, its tables go to its scratch folder
    let started = std::time::Instant::now();
    let mut marker = crate::shard::Marker::running(share);
    marker.write(share, &options.out)?;
    let cache = Cache::in_output_dir(&options.out).with_share(share.clone());
    let result = run_into(study, options, &share.scratch_dir(&options.out), cache);
    marker.counts = share.counts();
    marker.seconds = Some(started.elapsed().as_secs_f64());
    match &result {
        Ok(report) => {
            marker.state = crate::shard::MarkerState::Completed;
            marker.stages_left = report.left_to_other_shards.clone();
        }
        Err(e) => {
            marker.state = crate::shard::MarkerState::Failed;
            marker.error = Some(format!("{e:#}"));
        }
    }
    marker.write(share, &options.out)?;
    result
}

/// Run `study`, writing tables into `out` and units into `cache`.
fn run_into(study: &Study, options: &RunOptions, out: &Path, cache: Cache) -> anyhow::Result<RunReport> {
    let share = options.share.as_ref();
    let (inputs, records, ingest) = crate::stages::records_stage::ingest(study, &cache, options.keep_going)?;
    let planned = plan::plan_graph(study, &records)?;
    let ctx = StageContext::new(study, &inputs, &records, &ingest, out, &cache, &options.progress);
    let mut run_state = RunState::load(out);
    let mut stages = Vec::new();
    // stages left incomplete (other shards own some of their units), with their wave
    let mut left: Vec<(Wave, String)> = Vec::new();
    for (stage, state) in planned.iter() {
        let step = step(stage.wave(), share);
        if matches!(step, Step::Skip) {
            continue;
        }
        let earlier: Vec<&str> = left.iter().filter(|(w, _)| *w < stage.wave()).map(|(_, n)| n.as_str()).collect();
        if !earlier.is_empty() {
            bail!("an earlier wave is incomplete (units of {} are missing, owned by other shards): run it to the end first", earlier.join(", "));
        }
        if matches!(step, Step::ShardUnits) && stage.shard_units(&ctx)? {
            continue;
        }
        let mut counts = ExecutionCounts::default();
        match write_stage(out, &mut run_state, stage, state.clone(), || stage.execute(&ctx, &mut counts)) {
            Err(e) if crate::shard::is_left(&e) => left.push((stage.wave(), stage.name().to_owned())),
            Err(e) => return Err(e),
            Ok(wrote) => {
                if share.is_none() {
                    stage.after(&ctx, wrote)?;
                }
                stages.push(StageReport { name: stage.name(), wrote, counts });
            }
        }
    }
    let report = RunReport { inputs: inputs.len(), selected: records.selected.len(), rejected: ingest.rejected.clone(), missing: ingest.missing.clone(), stages, left_to_other_shards: left.into_iter().map(|(_, n)| n).collect(), orphans_removed: 0 };
    if share.is_some() {
        return Ok(report);
    }
    if crate::stages::has_structures(study) {
        crate::summary::write_summary(study, out)?;
        // plots are a pure function of the tables: redraw them only when a table was rewritten
        // (or the folder is missing)
        if report.stages.iter().any(|s| s.wrote) || !out.join("plots").is_dir() {
            crate::plots::write_plots(study, out, ctx.runs()?)?;
        }
    }
    write_manifest(study, out, &inputs, &records, &run_state)?;
    // report.html: the study, the tables that matter, every plot and summary.md on one page
    crate::report::write_report(out)?;
    Ok(report)
}

fn write_manifest(study: &Study, out: &Path, inputs: &[InputFile], records: &RecordsPlan, run_state: &RunState) -> anyhow::Result<()> {
    let mut tables = Vec::new();
    let mut stage_entries = Vec::new();
    for stage in crate::stages::GRAPH {
        if let Some(s) = run_state.stages.get(stage.name()) {
            stage_entries.push(StageEntry { name: stage.name().to_owned(), version: s.version, key: s.key.clone(), seconds: s.seconds });
            for (file, o) in &s.outputs {
                tables.push(TableEntry { file: file.clone(), rows: o.rows, sha256: o.sha256.clone(), stage_key: s.key.clone() });
            }
        }
    }
    tables.sort_by(|a, b| a.file.cmp(&b.file));
    let manifest = RunManifest {
        rockfrag_version: env!("CARGO_PKG_VERSION").to_owned(),
        study: study.name.clone(),
        study_sha256: study.text_sha256.clone(),
        parameters: study.parameters_json(),
        versions: BTreeMap::from([
            ("rockfrag".to_owned(), env!("CARGO_PKG_VERSION").to_owned()),
            ("rockfrag-records".to_owned(), env!("CARGO_PKG_VERSION").to_owned()),
            ("rockfrag-ims".to_owned(), env!("CARGO_PKG_VERSION").to_owned()),
            ("rockfrag-outputs".to_owned(), env!("CARGO_PKG_VERSION").to_owned()),
            ("rockfrag-rocking".to_owned(), env!("CARGO_PKG_VERSION").to_owned()),
            ("parquet-created-by".to_owned(), rockfrag_outputs::CREATED_BY.to_owned()),
        ]),
        stages: stage_entries,
        inputs: inputs
            .iter()
            .zip(&records.input_status)
            .map(|(i, status)| InputEntry {
                file: i.file.file_name.clone(),
                sha256: i.sha256.clone(),
                bytes: i.bytes.len() as u64,
                status: (*status).to_owned(),
            })
            .collect(),
        tables,
    };
    let path = out.join("manifest.json");
    if let Ok(existing) = RunManifest::read(&path) {
        if existing == manifest {
            return Ok(());
        }
    }
    manifest.write(&path).context("writing the run manifest")?;
    Ok(())
}
