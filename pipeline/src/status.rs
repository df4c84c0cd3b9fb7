//! `rockfrag status`: is each stage fresh, and if not, why.
use crate::cache::Cache;
use crate::plan;
use crate::stages::{ImsStage, PerRecordStage, RecordSummary, RecordsStage, ResponsesStage, SpectraStage, GRAPH};
use crate::state::RunState;
use crate::study::Study;
use rockfrag_catalogue::Catalogue;
use std::path::Path;

/// Freshness of one stage.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StageStatus {
    /// Stage name.
    pub name: &'static str,
    /// Why it would rerun; empty when fresh.
    pub reasons: Vec<String>,
    /// Of a per-record stage (wave 0 of a sharded run): its units in the cache, of all.
    pub units: Option<(usize, usize)>,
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

fn outputs_of(name: &str) -> Vec<&'static str> {
    GRAPH.iter().find(|n| n.name == name).map(|n| n.outputs.to_vec()).unwrap_or_default()
}

/// Status of every stage of `study` in `out`, without computing anything.
pub fn status(study: &Study, out: &Path) -> anyhow::Result<Vec<StageStatus>> {
    let catalogue = Catalogue::shipped()?;
    let inputs = crate::inputs::load_study_inputs(&study.record_paths, study.selection.scale)?.files;
    let cache = Cache::in_output_dir(out);
    let state = RunState::load(out);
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
        let mut shown = unread.iter().take(5).cloned().collect::<Vec<_>>().join(", ");
        if unread.len() > 5 {
            shown.push_str(&format!(" and {} more", unread.len() - 5));
        }
        let first = StageStatus {
            name: RecordsStage::NAME,
            reasons: vec![format!("{} input file(s) new, changed or never read: {shown}", unread.len())],
            units: None,
        };
        let mut all = vec![first];
        let statistics = [ResponsesStage::NAME, crate::stages::WallResponsesStage::NAME, crate::stages::demand_models_stage::NAME, crate::stages::fragilities_stage::NAME];
        let has_structures = !study.structures.is_empty() || !study.walls.is_empty();
        for node in GRAPH.iter().skip(1).filter(|n| has_structures || !statistics.contains(&n.name))
            .filter(|n| n.name != "hazard" || study.hazard.is_some())
            .filter(|n| n.name != crate::stages::wall_profiles_stage::NAME || study.wall_profiles.is_some())
            .filter(|n| n.name != crate::stages::flexible_sweep_stage::NAME || !study.flexible_sweeps.is_empty()) {
            all.push(StageStatus { name: node.name, reasons: vec!["upstream stage `records` is stale".to_owned()], units: None });
        }
        return Ok(all);
    }
    let records = plan::plan_records(study, &catalogue, &inputs, &summaries);
    let mut all = vec![StageStatus {
        name: RecordsStage::NAME,
        reasons: plan::stale_reasons(RecordsStage::NAME, &records.state, &state, out, &outputs_of(RecordsStage::NAME)),
        units: None,
    }];
    let (_, ims) = plan::plan_per_record(&ImsStage { params: study.ims.clone() }, &records);
    all.push(StageStatus {
        name: ImsStage::NAME,
        reasons: plan::stale_reasons(ImsStage::NAME, &ims, &state, out, &outputs_of(ImsStage::NAME)),
        units: units_cached(&cache, ImsStage::NAME, &ims),
    });
    let (_, spectra) = plan::plan_per_record(&SpectraStage { params: study.spectra.clone() }, &records);
    all.push(StageStatus {
        name: SpectraStage::NAME,
        reasons: plan::stale_reasons(SpectraStage::NAME, &spectra, &state, out, &outputs_of(SpectraStage::NAME)),
        units: units_cached(&cache, SpectraStage::NAME, &spectra),
    });
    if let Some(flexible) = crate::stages::flexible_sweep_stage::plan(study, &records) {
        let name = crate::stages::flexible_sweep_stage::NAME;
        all.push(StageStatus { name, reasons: plan::stale_reasons(name, &flexible, &state, out, &outputs_of(name)), units: units_cached(&cache, name, &flexible) });
    }
    if !study.structures.is_empty() || !study.walls.is_empty() {
        let plan = plan::plan_statistics(study, &records, &ims)?;
        use crate::stages::{demand_models_stage as dm, fragilities_stage as fr, WallResponsesStage};
        let mut planned = vec![
            (ResponsesStage::NAME, &plan.responses),
            (WallResponsesStage::NAME, &plan.wall_responses),
            (dm::NAME, &plan.demand_models),
            (fr::NAME, &plan.fragilities),
        ];
        let profiles = crate::stages::wall_profiles_stage::plan(study, &records)?;
        if let Some(p) = &profiles {
            planned.insert(2, (crate::stages::wall_profiles_stage::NAME, p));
        }
        if let Some(h) = &plan.hazard {
            planned.push((crate::run::HAZARD_STAGE, h));
        }
        for (name, stage) in planned {
            // only the per-record stages' units are known before running (the reruns follow
            // from the fits)
            let units = if [ResponsesStage::NAME, WallResponsesStage::NAME].contains(&name) { units_cached(&cache, name, stage) } else { None };
            all.push(StageStatus { name, reasons: plan::stale_reasons(name, stage, &state, out, &outputs_of(name)), units });
        }
    }
    Ok(all)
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
