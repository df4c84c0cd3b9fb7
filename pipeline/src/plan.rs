//! The planner: every stage's expected state (key, parameters, units) computed without doing
//! the work — shared by a plain run, a shard of any wave and `rockfrag status`, so all three
//! agree on what is fresh — and why a stage is stale.
use crate::hash::{sha256_hex, stage_key};
use crate::inputs::InputFile;
use crate::stages::{unit_key, PerRecordUnits, PlanContext, RecordSummary, RecordsStage, Stage, GRAPH};
use crate::state::{OutputState, RunState, StageState};
use crate::study::Study;
use rockfrag_catalogue::{orientation_of, Catalogue, MatchOutcome, Orientation};
use std::collections::BTreeMap;
use std::path::Path;

/// A record selected for the study's analysis stages.
#[derive(Debug, Clone)]
pub struct SelectedRecord {
    /// Index into the inputs.
    pub input: usize,
    /// Record id.
    pub record_id: String,
    /// Records-stage unit key.
    pub unit_key: String,
    /// Header summary.
    pub summary: RecordSummary,
    /// Catalogue match.
    pub matched: MatchOutcome,
    /// H or V.
    pub orientation: Orientation,
}

/// The records stage's plan: which inputs are selected, and the stage key.
#[derive(Debug, Clone)]
pub struct RecordsPlan {
    /// Selected acceleration records, in record-id order.
    pub selected: Vec<SelectedRecord>,
    /// Manifest status of every input (`used`, `excluded`, `rejected`), in input order.
    pub input_status: Vec<&'static str>,
    /// Expected stage state (outputs filled after writing).
    pub state: StageState,
}

/// SHA-256 of the catalogue text the study matches against.
pub fn catalogue_sha256() -> String {
    sha256_hex(rockfrag_catalogue::SHIPPED_CATALOGUE_CSV.as_bytes())
}

/// Plan the records stage from the inputs and their summaries (`None` = invalid file).
pub fn plan_records(study: &Study, catalogue: &Catalogue, inputs: &[InputFile], summaries: &[Option<RecordSummary>]) -> RecordsPlan {
    let mut params = serde_json::json!({
        "selection": study.selection,
        "catalogue_sha256": catalogue_sha256(),
    });
    // the PEER search reports whose metadata records.parquet carries (absent without reports,
    // so the key of a study without one is unchanged)
    let reports: std::collections::BTreeSet<&str> = inputs.iter().filter_map(|i| i.listing.as_ref()).map(|l| l.report_sha256.as_str()).collect();
    if let (false, Some(map)) = (reports.is_empty(), params.as_object_mut()) {
        map.insert("search_reports_sha256".to_owned(), serde_json::json!(reports));
    }
    let mut selected = Vec::new();
    let mut input_status = Vec::with_capacity(inputs.len());
    let mut units = BTreeMap::new();
    for (i, (input, summary)) in inputs.iter().zip(summaries).enumerate() {
        let file_key = input.file.file_name.clone();
        let key = RecordsStage::unit_key(input);
        let Some(summary) = summary else {
            units.insert(file_key, format!("rejected:{key}"));
            input_status.push("rejected");
            continue;
        };
        units.insert(file_key, key.clone());
        if summary.quantity != "acceleration" {
            input_status.push("excluded");
            continue;
        }
        let matched = catalogue.match_station(input.file.rsn_from_name, summary.station.as_deref(), summary.date.as_deref());
        let in_set = matched.rsn().and_then(|r| catalogue.get(r)).map(|e| e.in_thesis_set);
        let orientation = orientation_of(summary.component.as_deref(), &input.file.record_id);
        if study.selection.accepts(matched.rsn(), in_set, orientation) {
            input_status.push("used");
            selected.push(SelectedRecord {
                input: i,
                record_id: input.file.record_id.clone(),
                unit_key: key,
                summary: summary.clone(),
                matched,
                orientation,
            });
        } else {
            input_status.push("excluded");
        }
    }
    let selected_ids: Vec<String> = selected.iter().map(|s| format!("{}:{}", s.record_id, s.unit_key)).collect();
    let mut upstream: Vec<&str> = units.values().map(String::as_str).collect();
    upstream.extend(selected_ids.iter().map(String::as_str));
    let key = stage_key(RecordsStage::NAME, RecordsStage::VERSION, &params, &upstream);
    RecordsPlan {
        selected,
        input_status,
        state: StageState {
            version: RecordsStage::VERSION,
            key,
            params,
            upstream: BTreeMap::new(),
            units,
            outputs: BTreeMap::new(),
            seconds: None,
        },
    }
}

/// Plan a per-record stage over the selected records.
pub fn plan_per_record<S: PerRecordUnits>(stage: &S, records: &RecordsPlan) -> (Vec<String>, StageState) {
    let unit_keys: Vec<String> = records.selected.iter().map(|s| unit_key(stage, &s.unit_key)).collect();
    let units: BTreeMap<String, String> = records
        .selected
        .iter()
        .zip(&unit_keys)
        .map(|(s, k)| (s.record_id.clone(), k.clone()))
        .collect();
    let mut upstream_keys = vec![records.state.key.as_str()];
    upstream_keys.extend(unit_keys.iter().map(String::as_str));
    let params = stage.params();
    let key = stage_key(S::NAME, S::VERSION, &params, &upstream_keys);
    let state = StageState {
        version: S::VERSION,
        key,
        params,
        upstream: BTreeMap::from([(RecordsStage::NAME.to_owned(), records.state.key.clone())]),
        units,
        outputs: BTreeMap::new(),
        seconds: None,
    };
    (unit_keys, state)
}

/// Whether the outputs recorded for a stage are present and unmodified.
pub fn outputs_intact(out: &Path, outputs: &BTreeMap<String, OutputState>) -> Result<(), String> {
    for (file, expected) in outputs {
        match std::fs::read(out.join(file)) {
            Err(_) => return Err(format!("output `{file}` is missing")),
            Ok(bytes) if sha256_hex(&bytes) != expected.sha256 => {
                return Err(format!("output `{file}` was modified after it was written"))
            }
            Ok(_) => {}
        }
    }
    Ok(())
}

fn shorten(v: &serde_json::Value) -> String {
    const MAX: usize = 160;
    let text = v.to_string();
    match text.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text,
    }
}

fn list(items: &[String]) -> String {
    const SHOWN: usize = 5;
    let mut s = items.iter().take(SHOWN).cloned().collect::<Vec<_>>().join(", ");
    if items.len() > SHOWN {
        s.push_str(&format!(" and {} more", items.len() - SHOWN));
    }
    s
}

/// Why a stage whose expected state is `new` is stale given `state`, or empty when fresh.
pub fn stale_reasons(name: &str, new: &StageState, state: &RunState, out: &Path, expected_outputs: &[&str]) -> Vec<String> {
    let Some(old) = state.stages.get(name) else {
        return vec!["never run in this output directory".to_owned()];
    };
    if old.key == new.key {
        return match outputs_intact(out, &old.outputs) {
            Err(why) => vec![why],
            Ok(()) if expected_outputs.iter().any(|f| !old.outputs.contains_key(*f)) => {
                vec!["an expected output was never recorded".to_owned()]
            }
            Ok(()) => Vec::new(),
        };
    }
    let mut reasons = Vec::new();
    if old.version != new.version {
        reasons.push(format!("stage code version changed ({} -> {})", old.version, new.version));
    }
    if let (Some(o), Some(n)) = (old.params.as_object(), new.params.as_object()) {
        for (k, v) in n {
            match o.get(k) {
                Some(ov) if ov == v => {}
                Some(ov) => reasons.push(format!("parameter `{k}` changed: {} -> {}", shorten(ov), shorten(v))),
                None => reasons.push(format!("parameter `{k}` added: {}", shorten(v))),
            }
        }
        for k in o.keys().filter(|k| !n.contains_key(*k)) {
            reasons.push(format!("parameter `{k}` removed"));
        }
    }
    let added: Vec<String> = new.units.keys().filter(|k| !old.units.contains_key(*k)).cloned().collect();
    let removed: Vec<String> = old.units.keys().filter(|k| !new.units.contains_key(*k)).cloned().collect();
    let changed: Vec<String> = new
        .units
        .iter()
        .filter(|(k, v)| old.units.get(*k).is_some_and(|ov| ov != *v))
        .map(|(k, _)| k.clone())
        .collect();
    if !added.is_empty() {
        reasons.push(format!("{} record(s) added: {}", added.len(), list(&added)));
    }
    if !removed.is_empty() {
        reasons.push(format!("{} record(s) removed: {}", removed.len(), list(&removed)));
    }
    // When the version or the parameters changed every unit key changes; listing them is noise.
    let params_or_version_changed = !reasons.is_empty();
    if !changed.is_empty() && !params_or_version_changed {
        reasons.push(format!("{} record(s) changed: {}", changed.len(), list(&changed)));
    }
    for (up, key) in &new.upstream {
        if old.upstream.get(up) != Some(key) {
            reasons.push(format!("upstream stage `{up}` changed"));
        }
    }
    if reasons.is_empty() {
        reasons.push("inputs changed".to_owned());
    }
    reasons
}

/// Plan a stage made of the units of several parts (one structure, wall or sweep each, named by
/// `name`), each over its own records, combined into one stage state (units keyed
/// `part/record_id`).
pub fn plan_structures<S: PerRecordUnits>(parts: &[(S, RecordsPlan)], name: impl Fn(&S) -> &str, records: &RecordsPlan) -> StageState {
    let mut units = BTreeMap::new();
    let mut params = serde_json::Map::new();
    for (stage, subset) in parts {
        let name = name(stage);
        let (keys, _) = plan_per_record(stage, subset);
        for (s, k) in subset.selected.iter().zip(keys) {
            units.insert(format!("{name}/{}", s.record_id), k);
        }
        params.insert(name.to_owned(), stage.params());
    }
    let params = serde_json::Value::Object(params);
    let mut upstream_keys = vec![records.state.key.as_str()];
    upstream_keys.extend(units.values().map(String::as_str));
    let key = stage_key(S::NAME, S::VERSION, &params, &upstream_keys);
    StageState {
        version: S::VERSION,
        key,
        params,
        upstream: BTreeMap::from([(RecordsStage::NAME.to_owned(), records.state.key.clone())]),
        units,
        outputs: BTreeMap::new(),
        seconds: None,
    }
}

/// The records of a wall: the first `max` selected records (record-id order), or all.
pub fn limited(records: &RecordsPlan, max: Option<usize>) -> RecordsPlan {
    let mut subset = records.clone();
    if let Some(max) = max {
        subset.selected.truncate(max);
    }
    subset
}

/// Every stage of a study, planned (the expected state of each, in graph order): what a plain
/// run, a shard and `rockfrag status` compare with the recorded states.
#[derive(Debug, Default)]
pub struct Planned {
    stages: Vec<(&'static dyn Stage, StageState)>,
}

impl Planned {
    /// The planned stages, in graph order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static dyn Stage, &StageState)> {
        self.stages.iter().map(|(s, st)| (*s, st))
    }

    /// The planned state of stage `name`, if the study has it.
    pub fn get(&self, name: &str) -> Option<&StageState> {
        self.stages.iter().find(|(s, _)| s.name() == name).map(|(_, st)| st)
    }

    /// The planned states of `names` (upstream of a stage), each with its name; an error names
    /// a stage that is not planned before it (a graph-order fault).
    pub fn of<'a>(&'a self, names: &[&'a str]) -> anyhow::Result<Vec<(&'a str, &'a StageState)>> {
        names.iter().map(|n| self.get(n).map(|s| (*n, s)).ok_or_else(|| anyhow::anyhow!("stage `{n}` is not planned before the stages that read it"))).collect()
    }
}

/// Plan every stage of `study` over `records`, in graph order, without computing anything.
pub fn plan_graph(study: &Study, records: &RecordsPlan) -> anyhow::Result<Planned> {
    let ctx = PlanContext { study, records };
    let mut planned = Planned::default();
    for stage in GRAPH.iter().copied().filter(|s| s.in_study(study)) {
        let state = stage.plan(&ctx, &planned)?;
        planned.stages.push((stage, state));
    }
    Ok(planned)
}

/// Plan an aggregate stage (no per-record units) that reads the tables of `upstream` stages.
pub fn plan_aggregate(name: &str, version: u32, params: serde_json::Value, upstream: &[(&str, &StageState)]) -> StageState {
    let keys: Vec<&str> = upstream.iter().map(|(_, s)| s.key.as_str()).collect();
    StageState {
        version,
        key: stage_key(name, version, &params, &keys),
        params,
        upstream: upstream.iter().map(|(n, s)| ((*n).to_owned(), s.key.clone())).collect(),
        units: BTreeMap::new(),
        outputs: BTreeMap::new(),
        seconds: None,
    }
}
