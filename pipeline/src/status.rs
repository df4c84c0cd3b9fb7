//! `rockfrag status`: is each stage fresh, and if not, why; how many of its units are cached;
//! how long it took when it last ran.
use crate::cache::Cache;
use crate::plan;
use crate::stages::{RecordSummary, RecordsStage, GRAPH};
use crate::state::RunState;
use crate::study::Study;
use rockfrag_catalogue::Catalogue;
use std::path::Path;

/// Freshness of one stage.
#[derive(Debug, Clone, PartialEq)]
pub struct StageStatus {
    /// Stage name.
    pub name: &'static str,
    /// Why it would rerun; empty when fresh.
    pub reasons: Vec<String>,
    /// Of a stage whose units are known before running (wave 0 of a sharded run): its units in
    /// the cache, of all.
    pub units: Option<(usize, usize)>,
    /// Seconds it took when it last wrote its tables in this output folder.
    pub seconds: Option<f64>,
}

/// Units of a planned per-record stage found in the cache, of all (`None` for an aggregate).
fn units_cached(cache: &Cache, name: &str, planned: &crate::state::StageState) -> Option<(usize, usize)> {
    (!planned.units.is_empty()).then(|| (planned.units.values().filter(|k| cache.contains(name, k)).count(), planned.units.len()))
}

impl StageStatus {
    /// True when `rockfrag run` would do no work for this stage.
    pub fn is_fresh(&self) -> bool {
        self.reasons.is_empty()
    }
}

/// Status of every stage of `study` in `out`, without computing anything.
pub fn status(study: &Study, out: &Path) -> anyhow::Result<Vec<StageStatus>> {
    let catalogue = Catalogue::shipped()?;
    let inputs = crate::inputs::load_study_inputs(&study.record_paths, study.selection.scale)?.files;
    let cache = Cache::in_output_dir(out);
    let state = RunState::load(out);
    let seconds = |name: &str| state.stages.get(name).and_then(|s| s.seconds);
    let summaries: Vec<Option<RecordSummary>> = inputs
        .iter()
        .map(|i| cache.get::<RecordSummary>(RecordsStage::NAME, &RecordsStage::unit_key(i)))
        .collect();
    let unread: Vec<String> = inputs
        .iter()
        .zip(&summaries)
        .filter(|(_, s)| s.is_none())
        .map(|(i, _)| i.file.file_name.clone())
        .collect();
    if !unread.is_empty() {
        // the records are not known, so neither are the keys: every stage is stale
        let mut shown = unread.iter().take(5).cloned().collect::<Vec<_>>().join(", ");
        if unread.len() > 5 {
            shown.push_str(&format!(" and {} more", unread.len() - 5));
        }
        let mut all = Vec::new();
        for stage in GRAPH.iter().filter(|s| s.in_study(study)) {
            let reason = if stage.name() == RecordsStage::NAME {
                format!("{} input file(s) new, changed or never read: {shown}", unread.len())
            } else {
                "upstream stage `records` is stale".to_owned()
            };
            all.push(StageStatus { name: stage.name(), reasons: vec![reason], units: None, seconds: seconds(stage.name()) });
        }
        return Ok(all);
    }
    let records = plan::plan_records(study, &catalogue, &inputs, &summaries);
    let planned = plan::plan_graph(study, &records)?;
    Ok(planned
        .iter()
        .map(|(stage, planned)| StageStatus {
            name: stage.name(),
            reasons: plan::stale_reasons(stage.name(), planned, &state, out, stage.outputs()),
            // only the per-record stages' units are known before running (the reruns follow
            // from the fits)
            units: if stage.units_known_before_running() { units_cached(&cache, stage.name(), planned) } else { None },
            seconds: seconds(stage.name()),
        })
        .collect())
}

/// Temporary files left under `out` by killed writers, if any: how many, and how many are old
/// enough for the next plain run to remove ([`crate::orphans::ORPHAN_AGE`]).
pub fn orphan_line(out: &Path) -> Option<String> {
    let found = crate::orphans::temporary_files(out);
    if found.is_empty() {
        return None;
    }
    let old = found.iter().filter(|(_, a)| crate::orphans::is_orphan(*a, crate::orphans::ORPHAN_AGE)).count();
    Some(format!(
        "{} temporary file(s) of interrupted writers (never read as outputs); {old} older than {} s, removed by the next plain `rockfrag run`",
        found.len(),
        crate::orphans::ORPHAN_AGE.as_secs()
    ))
}

/// The shards of a sharded run (from their markers): per wave, how many tasks completed,
/// are running or were killed, and failed, with the units they computed, and which task failed.
pub fn shard_lines(out: &Path) -> Vec<String> {
    use crate::shard::MarkerState;
    let markers = crate::shard::markers(out);
    let mut lines = Vec::new();
    for (wave, what) in crate::shard::WAVES {
        let of_wave: Vec<_> = markers.iter().filter(|m| m.wave == *wave).collect();
        if of_wave.is_empty() {
            continue;
        }
        let count = |s: MarkerState| of_wave.iter().filter(|m| m.state == s).count();
        let computed: usize = of_wave.iter().map(|m| m.counts.computed).sum();
        lines.push(format!(
            "wave {wave} ({what}): {} shard(s) completed, {} running or killed, {} failed; {computed} unit(s) computed by them",
            count(MarkerState::Completed),
            count(MarkerState::Running),
            count(MarkerState::Failed)
        ));
        for m in of_wave.iter().filter(|m| m.state != MarkerState::Completed) {
            let job = m.slurm_job.as_deref().map(|j| format!(", Slurm job {j}")).unwrap_or_default();
            let why = match (&m.state, &m.error) {
                (MarkerState::Failed, Some(e)) => format!("failed: {e}"),
                _ => "started and not finished (still running, or killed: rerun the shard)".to_owned(),
            };
            lines.push(format!("         - task {}/{}{job}: {why}", m.index, m.count));
        }
    }
    lines
}
