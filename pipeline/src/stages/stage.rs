//! [`Stage`]: one node of the stage graph — its name, code version, parameters, units and wave,
//! execution and outputs — and the contexts a stage is planned and executed in.
//!
//! A stage is planned before anything is computed ([`Stage::plan`]: the expected
//! [`StageState`], whose key is `H(name, version, params, upstream keys, unit keys)`), so that
//! `rockfrag run`, a shard and `rockfrag status` agree on what is fresh. The executor
//! (`crate::run`) writes a stage's tables only when its planned key differs from the recorded
//! one or an output is missing or modified; the tables come from [`Stage::execute`], which
//! takes every unit from the cache or computes it.
use super::demand_models_stage::Run;
use super::ExecutionCounts;
use crate::cache::Cache;
use crate::inputs::InputFile;
use crate::plan::{Planned, RecordsPlan};
use crate::progress::Progress;
use crate::state::StageState;
use crate::study::Study;
use rockfrag_outputs::Table;
use std::path::Path;
use std::sync::OnceLock;

/// Where a stage's units are computed in a sharded run (`rockfrag run --shard K/N --wave W`,
/// see [`crate::shard`]): a shard of wave W executes every stage of an earlier wave (all units
/// cached by then: it only reads them), shares out the units of its own wave, and leaves the
/// later waves alone. A plain run executes every wave in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Wave {
    /// Wave 0: one unit per record (or per structure × record), independent of every fit.
    PerRecord,
    /// Wave 1: units that need wave 0's tables — each record's cloud-to-IDA, MSA and IDA rerun
    /// trace of one structure × configuration, and the wall-profile runs.
    Reruns,
    /// The aggregates (fits, tables drawn from every unit): the merge's, or a plain run's.
    Merge,
}

impl Wave {
    /// The wave's number in `--wave` (the merge has none).
    pub fn number(self) -> Option<u32> {
        match self {
            Wave::PerRecord => Some(0),
            Wave::Reruns => Some(1),
            Wave::Merge => None,
        }
    }
}

/// What a stage is planned from: the study and its selected records.
#[derive(Debug, Clone, Copy)]
pub struct PlanContext<'a> {
    /// The study.
    pub study: &'a Study,
    /// The records stage's plan (selected records and their unit keys).
    pub records: &'a RecordsPlan,
}

/// What a stage executes with.
pub struct StageContext<'a> {
    /// The study.
    pub study: &'a Study,
    /// Every input file, in input order.
    pub inputs: &'a [InputFile],
    /// The selected records.
    pub records: &'a RecordsPlan,
    /// What the records stage found while reading the inputs (its tables' rows).
    pub ingest: &'a super::records_stage::Ingest,
    /// The folder the tables go to (a shard's scratch folder in a sharded run).
    pub out: &'a Path,
    /// The unit cache.
    pub cache: &'a Cache,
    /// Progress reporting.
    pub progress: &'a Progress,
    runs: OnceLock<Vec<Run>>,
}

impl<'a> StageContext<'a> {
    /// A context whose joined runs are read on first use.
    pub fn new(study: &'a Study, inputs: &'a [InputFile], records: &'a RecordsPlan, ingest: &'a super::records_stage::Ingest, out: &'a Path, cache: &'a Cache, progress: &'a Progress) -> Self {
        Self { study, inputs, records, ingest, out, cache, progress, runs: OnceLock::new() }
    }

    /// Every run (analytical structures and fibre walls) joined with its IMs, read back from the
    /// `responses`, `wall_responses` and `intensity_measures` tables in [`StageContext::out`] on
    /// first use and kept for the later stages.
    pub fn runs(&self) -> anyhow::Result<&[Run]> {
        if let Some(runs) = self.runs.get() {
            return Ok(runs);
        }
        let mut all = super::demand_models_stage::runs(self.out)?;
        all.extend(super::demand_models_stage::wall_runs(self.out)?);
        Ok(self.runs.get_or_init(|| all))
    }
}

/// What the graph knows of a stage without a study: one constant per stage file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StageInfo {
    /// Stage name (its cache folder, its key in `state.json` and `manifest.json`).
    pub name: &'static str,
    /// Code version, bumped whenever its results would change.
    pub version: u32,
    /// Stages whose tables or units it reads.
    pub depends_on: &'static [&'static str],
    /// Tables it writes (file names in the output folder).
    pub outputs: &'static [&'static str],
    /// The wave its units belong to.
    pub wave: Wave,
}

/// One stage of the graph. Implementations are unit structs listed in [`super::GRAPH`]; what a
/// stage needs of the study comes through its contexts.
pub trait Stage: Sync {
    /// Name, code version, inputs, outputs and wave.
    fn info(&self) -> &'static StageInfo;
    /// Stage name: its cache folder and its key in `state.json` and `manifest.json`.
    fn name(&self) -> &'static str {
        self.info().name
    }
    /// Code version, bumped whenever its results would change.
    fn version(&self) -> u32 {
        self.info().version
    }
    /// Stages whose tables or units it reads.
    fn depends_on(&self) -> &'static [&'static str] {
        self.info().depends_on
    }
    /// Tables it writes (file names in the output folder).
    fn outputs(&self) -> &'static [&'static str] {
        self.info().outputs
    }
    /// The wave its units belong to.
    fn wave(&self) -> Wave {
        self.info().wave
    }
    /// Whether the study has this stage at all (e.g. `hazard` only with `[hazard]`).
    fn in_study(&self, study: &Study) -> bool;
    /// The expected state (key, parameters, units) given the upstream stages planned before it.
    fn plan(&self, ctx: &PlanContext<'_>, upstream: &Planned) -> anyhow::Result<StageState>;
    /// Whether [`Stage::plan`] lists the stage's units (so `rockfrag status` can count them in
    /// the cache): those of wave 0; reruns follow from the fits and are not known before running.
    fn units_known_before_running(&self) -> bool {
        self.wave() == Wave::PerRecord
    }
    /// The stage's tables, every unit taken from the cache or computed (and cached at once);
    /// `counts` receives how many of each. A shard leaves a unit another shard owns alone and
    /// returns [`crate::shard::LeftToOtherShards`].
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>>;
    /// A shard's work in the stage's own wave when the tables need every shard's units (the
    /// fragility methods' rerun traces): compute this shard's units into the cache and return
    /// `true`. `false` (the default): the shard executes the stage like any other.
    fn shard_units(&self, _ctx: &StageContext<'_>) -> anyhow::Result<bool> {
        Ok(false)
    }
    /// After a plain run executed or checked the stage (`wrote` = its tables were rewritten):
    /// files derived from the tables, e.g. plots.
    fn after(&self, _ctx: &StageContext<'_>, _wrote: bool) -> anyhow::Result<()> {
        Ok(())
    }
}

impl std::fmt::Debug for dyn Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stage").field("name", &self.name()).field("version", &self.version()).field("wave", &self.wave()).finish()
    }
}
