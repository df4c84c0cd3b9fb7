//! The stage graph, its stages and the per-record executor.
//!
//! ```text
//!   record files ──► records ──► ims      ──► intensity_measures.parquet
//!                       │    ├──► spectra  ──► spectra.parquet
//!                       │    ├──► responses ─► responses.parquet (analytical rocking models)
//!                       │    ├──► wall_responses ─► wall_responses.parquet, wall_storey_peaks.parquet
//!                       │    │         (fibre walls; both feed the statistics stages below)
//!                       │    ├──► flexible_sweeps ─► flexible_responses.parquet (with [[flexible_sweeps]]:
//!                       │    │         the Ch. 5 flexible oscillator over an omega_n grid, study 4)
//!                       │    └──► wall_profiles ─► wall_selection.parquet, wall_profiles.parquet,
//!                       │              wall_profile_records.parquet (with [wall_profiles]: 7
//!                       │              spectrum-compatible records per wall, thesis §7.5/§7.7)
//!                       │              ├──► demand_models ─► demand_models.parquet (+ ims)
//!                       │              └──► fragilities ─► fragilities.parquet, ida_points.parquet,
//!                       │                   ida_capacities, msa_stripes, fragility_comparison,
//!                       │                   vulnerability (MLE, cloud, cloud-to-IDA; with
//!                       │                   [fragility_methods] censored cloud, GLM, MSA, IDA;
//!                       │                   every rerun cached)
//!                       │                        └──► hazard ─► hazard_results.parquet,
//!                       │                                       demand_hazard.parquet (+ demand_models)
//!                       └──► records.parquet, rejected_records.parquet, missing_records.parquet
//! ```
//! Every stage is one type in its own file implementing [`Stage`] ([`stage`]): name, code version
//! (bumped when its results would change), JSON parameters, units and wave, execution and
//! outputs; [`GRAPH`] lists them in execution order, `crate::plan` plans them and `crate::run`
//! executes them. The per-record units of a stage implement [`PerRecordUnits`] and run through
//! [`execute`] (parallel, cache-first, results in record-id order). Work that is per record is cached per record under a *unit key*
//! `H(stage, version, params, upstream unit key)`; the stage key is
//! `H(stage, version, params, upstream stage keys, all unit keys)`. Adding one record therefore
//! recomputes only that record, and changing a stage's parameters recomputes only that stage
//! and what depends on it.
pub mod demand_models_stage;
pub mod flexible_sweeps_stage;
pub mod fragilities_stage;
pub mod fragility_methods;
pub mod hazard_stage;
mod ims_stage;
pub mod records_stage;
mod rerun_subject;
mod responses_stage;
mod spectra_stage;
pub mod stage;
pub mod stripe_demands;
pub mod wall_profiles_stage;
pub mod wall_responses_stage;

pub use demand_models_stage::DemandModelsStage;
pub use flexible_sweeps_stage::FlexibleSweepsStage;
pub use fragilities_stage::FragilitiesStage;
pub use hazard_stage::HazardStage;
pub use ims_stage::{ImsStage, ImsUnits};
pub use records_stage::{quantity_name, RecordSummary, RecordsStage};
pub use responses_stage::{run_one, solver_settings, status_name, Configuration, LimitState, ResponsesStage, Structure, StructureRuns};
pub use spectra_stage::{SpectraStage, SpectraUnits};
pub use stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
pub use wall_profiles_stage::WallProfilesStage;
pub use wall_responses_stage::{WallResponsesStage, WallRuns};

use crate::cache::Cache;
use crate::hash::stage_key;
use crate::inputs::InputFile;
use crate::plan::{RecordsPlan, SelectedRecord};
use crate::progress::Progress;
use rayon::prelude::*;
use serde::{de::DeserializeOwned, Serialize};

/// The stage graph in execution (topological) order: every stage a study can have.
pub const GRAPH: &[&dyn Stage] = &[
    &RecordsStage,
    &ImsStage,
    &SpectraStage,
    &ResponsesStage,
    &WallResponsesStage,
    &FlexibleSweepsStage,
    &WallProfilesStage,
    &DemandModelsStage,
    &FragilitiesStage,
    &HazardStage,
];

/// Whether the study has analytical structures or fibre walls, hence the response and
/// statistics stages.
pub fn has_structures(study: &crate::study::Study) -> bool {
    !study.structures.is_empty() || !study.walls.is_empty()
}

/// The graph's stage called `name`.
pub fn stage_named(name: &str) -> Option<&'static dyn Stage> {
    GRAPH.iter().copied().find(|s| s.name() == name)
}

/// The units of a per-record stage: one independent computation per record, cached under its
/// unit key (the types implementing it are the units of one structure, wall or sweep, or of
/// the IMs or spectra).
pub trait PerRecordUnits: Sync {
    /// Stage name.
    const NAME: &'static str;
    /// Code version.
    const VERSION: u32;
    /// What is cached per record.
    type Output: Serialize + DeserializeOwned + Send;
    /// Parameters entering the key.
    fn params(&self) -> serde_json::Value;
    /// The computation for one record.
    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<Self::Output>;
}

/// Unit key of a per-record stage for a record whose upstream unit key is `upstream`.
pub fn unit_key<S: PerRecordUnits>(stage: &S, upstream: &str) -> String {
    stage_key(S::NAME, S::VERSION, &stage.params(), &[upstream])
}

/// One unit of work: record id, upstream unit key, and a way to get the record.
pub struct Unit<'a> {
    /// Record id.
    pub record_id: &'a str,
    /// Upstream (records-stage) unit key.
    pub upstream_key: &'a str,
    /// The input, parsed on demand.
    pub input: &'a crate::inputs::InputFile,
}

/// Counts of a stage execution.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ExecutionCounts {
    /// Units taken from the cache.
    pub cached: usize,
    /// Units computed.
    pub computed: usize,
}

/// Run a per-record stage over `units` in parallel, cache-first. Results keep `units` order, so
/// the output never depends on the thread count. Each computed unit is cached as soon as it is
/// done, so work finished before an interruption is kept.
pub fn execute<S: PerRecordUnits>(
    stage: &S,
    units: &[Unit<'_>],
    cache: &Cache,
    progress: &Progress,
) -> anyhow::Result<(Vec<(String, S::Output)>, ExecutionCounts)> {
    let bar = progress.bar(S::NAME, units.len());
    let share = cache.share();
    // the unit list's name for the shard partition: the stage and its parameters (one list
    // per structure of a stage)
    let list = share.map(|_| format!("{}:{}", S::NAME, crate::hash::sha256_hex(stage.params().to_string().as_bytes()))).unwrap_or_default();
    let results: Vec<anyhow::Result<Option<(String, S::Output, bool)>>> = units
        .par_iter()
        .enumerate()
        .map(|(i, unit)| {
            let key = unit_key(stage, unit.upstream_key);
            if let Some(value) = cache.get::<S::Output>(S::NAME, &key) {
                bar.inc(1);
                share.inspect(|s| s.cached());
                return Ok(Some((key, value, true)));
            }
            if let Some(s) = share.filter(|s| !s.owns(&list, i)) {
                // another shard's unit: never computed here
                s.left();
                bar.inc(1);
                return Ok(None);
            }
            let record = unit.input.record()?;
            let value = stage.compute(record).map_err(|e| e.context(format!("stage `{}`, record `{}`", S::NAME, unit.record_id)))?;
            cache.put(S::NAME, &key, &value)?;
            share.inspect(|s| s.computed());
            bar.inc(1);
            Ok(Some((key, value, false)))
        })
        .collect();
    bar.finish_and_clear();
    let mut counts = ExecutionCounts::default();
    let mut out = Vec::with_capacity(results.len());
    let mut left = 0;
    for r in results {
        match r? {
            Some((key, value, hit)) => {
                if hit {
                    counts.cached += 1;
                } else {
                    counts.computed += 1;
                }
                out.push((key, value));
            }
            None => left += 1,
        }
    }
    if left > 0 {
        return Err(crate::shard::LeftToOtherShards { stage: S::NAME.to_owned(), units: left }.into());
    }
    Ok((out, counts))
}

/// The units of a per-record stage over `records`: the selected records, in record-id order.
pub fn units_of<'a>(records: &'a RecordsPlan, inputs: &'a [InputFile]) -> Vec<Unit<'a>> {
    records
        .selected
        .iter()
        .map(|s| Unit { record_id: &s.record_id, upstream_key: &s.unit_key, input: &inputs[s.input] })
        .collect()
}

/// Execute the units of several parts of one stage (one structure, wall or sweep each, over its
/// own records), in part order, handing every record's output to `each`; counts add up. In a
/// shard every part is gone through even when another shard owns some units of an earlier one,
/// and the stage is then [`crate::shard::LeftToOtherShards`].
pub fn execute_parts<S: PerRecordUnits>(
    parts: &[(S, RecordsPlan)],
    ctx: &StageContext<'_>,
    counts: &mut ExecutionCounts,
    mut each: impl FnMut(&SelectedRecord, S::Output),
) -> anyhow::Result<()> {
    let mut tally = crate::shard::LeftTally::default();
    for (stage, records) in parts {
        let units = units_of(records, ctx.inputs);
        let Some((values, c)) = tally.take(execute(stage, &units, ctx.cache, ctx.progress))? else { continue };
        counts.cached += c.cached;
        counts.computed += c.computed;
        for (s, (_, value)) in records.selected.iter().zip(values) {
            each(s, value);
        }
    }
    tally.finish()
}
