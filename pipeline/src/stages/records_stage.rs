//! The `records` stage: read and validate every input file, summarise its header, match it to
//! the pulse-like catalogue and select the study's records ([`ingest`]); its tables are
//! `records`, `rejected_records` and `missing_records`.
//!
//! Invariant: every input is validated before anything is written — an invalid file (or a file
//! a PEER search report lists that the download lacks) stops the run with the file and line
//! named, unless `--keep-going`.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::ExecutionCounts;
use crate::cache::Cache;
use crate::hash::stage_key;
use crate::inputs::{load_study_inputs, InputFile};
use crate::plan::{Planned, RecordsPlan, SelectedRecord};
use crate::state::StageState;
use crate::study::Study;
use anyhow::bail;
use rayon::prelude::*;
use rockfrag_catalogue::Catalogue;
use rockfrag_outputs::tables::missing_records::{missing_records_table, MissingRecordRow};
use rockfrag_outputs::tables::records::{records_table, CatalogueFields, PeerReportFields, RecordRow};
use rockfrag_outputs::tables::rejected::{rejected_table, RejectedRow};
use rockfrag_outputs::Table;
use rockfrag_records::{Quantity, Record, RecordError};
use serde::{Deserialize, Serialize};

/// What the records stage keeps of a valid file (the samples are re-read on demand).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordSummary {
    /// `acceleration`, `velocity` or `displacement`.
    pub quantity: String,
    /// Header dialect (Debug name of `rockfrag_records::Dialect`).
    pub dialect: String,
    /// Event from header line 2.
    pub event: Option<String>,
    /// Date from header line 2.
    pub date: Option<String>,
    /// Station from header line 2.
    pub station: Option<String>,
    /// Component from header line 2.
    pub component: Option<String>,
    /// Time step (s).
    pub dt_s: f64,
    /// Number of samples.
    pub npts: u64,
    /// (npts − 1)·dt (s).
    pub duration_s: f64,
}

/// The records stage.
#[derive(Debug, Clone, Copy, Default)]
pub struct RecordsStage;

/// Name of a quantity in tables.
pub fn quantity_name(q: Quantity) -> &'static str {
    match q {
        Quantity::Acceleration => "acceleration",
        Quantity::Velocity => "velocity",
        Quantity::Displacement => "displacement",
    }
}

impl RecordsStage {
    /// Stage name.
    pub const NAME: &'static str = "records";
    /// Code version.
    pub const VERSION: u32 = 1;

    /// Unit key of one input file: depends on its bytes (never its path or mtime) and, when the
    /// study scales it (`[selection] scale = "peer_search_report"`), on the scale factor — so
    /// every downstream unit key, which chains on this one, follows the scaling. An unscaled
    /// file keeps the key it had before scaling existed.
    pub fn unit_key(input: &InputFile) -> String {
        let params = match input.scale_factor {
            Some(factor) => serde_json::json!({ "scale_factor": factor }),
            None => serde_json::json!({}),
        };
        stage_key(Self::NAME, Self::VERSION, &params, &[&input.sha256])
    }

    fn summarise(record: &Record) -> RecordSummary {
        RecordSummary {
            quantity: quantity_name(record.quantity).to_owned(),
            dialect: format!("{:?}", record.header.dialect),
            event: record.header.event.clone(),
            date: record.header.date.clone(),
            station: record.header.station.clone(),
            component: record.header.component.clone(),
            dt_s: record.dt,
            npts: record.values.len() as u64,
            duration_s: record.duration(),
        }
    }

    /// Summaries of every input (cache-first), in input order; an invalid file gives its error.
    /// Nothing is written to the cache here: see [`RecordsStage::store`].
    pub fn run(inputs: &[InputFile], cache: &Cache) -> Vec<(String, Result<(RecordSummary, bool), RecordError>)> {
        inputs
            .par_iter()
            .map(|input| {
                let key = Self::unit_key(input);
                if let Some(summary) = cache.get::<RecordSummary>(Self::NAME, &key) {
                    return (key, Ok((summary, true)));
                }
                let result = input.record().map(|r| (Self::summarise(r), false));
                (key, result)
            })
            .collect()
    }

    /// Cache the summaries computed by [`RecordsStage::run`] (called once the batch is accepted).
    pub fn store(results: &[(String, Result<(RecordSummary, bool), RecordError>)], cache: &Cache) -> anyhow::Result<()> {
        for (key, result) in results {
            if let Ok((summary, false)) = result {
                cache.put(Self::NAME, key, summary)?;
            }
        }
        Ok(())
    }
}

fn record_row(input: &InputFile, s: &SelectedRecord, catalogue: &Catalogue) -> RecordRow {
    let entry = s.matched.rsn().and_then(|r| catalogue.get(r));
    RecordRow {
        record_id: s.record_id.clone(),
        file: input.file.file_name.clone(),
        file_sha256: input.sha256.clone(),
        quantity: s.summary.quantity.clone(),
        dialect: s.summary.dialect.clone(),
        rsn: s.matched.rsn().map(i64::from),
        event: s.summary.event.clone(),
        date: s.summary.date.clone(),
        station: s.summary.station.clone(),
        component: s.summary.component.clone(),
        orientation: s.orientation.code().to_owned(),
        dt_s: s.summary.dt_s,
        npts: s.summary.npts,
        duration_s: s.summary.duration_s,
        catalogue: entry.map(|e| CatalogueFields {
            in_thesis_set: e.in_thesis_set,
            earthquake: e.earthquake.clone(),
            year: i64::from(e.year),
            station: e.station.clone(),
            magnitude: e.magnitude,
            rrup_km: e.rrup_km,
            rhypo_km: e.rhypo_km,
            tp_s: e.tp_s,
            pulse_pgv_m_s: e.pgv_cm_s / 100.0,
            pulse_orientation_north_deg: e.orientation_wrt_north_deg,
            pulse_orientation_fault_parallel_deg: e.orientation_wrt_fault_parallel_deg,
            fault_normal_pulse: e.fault_normal_pulse,
            directivity_effect: e.directivity_effect,
        }),
        scale_factor_applied: input.applied_scale_factor(),
        peer: input.listing.as_ref().map(|l| {
            let r = &l.row;
            PeerReportFields {
                report: l.report_file.clone(),
                scale_factor: r.scale_factor,
                spectral_ordinate: r.spectral_ordinate.clone(),
                mean_squared_error: r.mean_squared_error,
                tp_s: r.tp_s,
                d5_75_s: r.d5_75_s,
                d5_95_s: r.d5_95_s,
                arias_m_s: r.arias_m_s,
                earthquake: r.earthquake.clone(),
                year: r.year.map(i64::from),
                station: r.station.clone(),
                magnitude: r.magnitude,
                mechanism: r.mechanism.clone(),
                rjb_km: r.rjb_km,
                rrup_km: r.rrup_km,
                vs30_m_s: r.vs30_m_s,
                lowest_usable_frequency_hz: r.lowest_usable_frequency_hz,
                horizontal_1_file: r.horizontal_1_file.clone(),
                horizontal_2_file: r.horizontal_2_file.clone(),
                vertical_file: r.vertical_file.clone(),
            }
        }),
    }
}

/// A listed-but-absent file as a message (`report: line N: RSN R: FILE (column) is listed but
/// not in the download`) and as a `missing_records` row.
fn missing_row(m: &rockfrag_catalogue::ListedFile) -> (String, MissingRecordRow) {
    let component = match m.component {
        rockfrag_catalogue::ListedComponent::Horizontal1 => "horizontal_1",
        rockfrag_catalogue::ListedComponent::Horizontal2 => "horizontal_2",
        rockfrag_catalogue::ListedComponent::Vertical => "vertical",
    };
    let message = format!("{}: line {}: RSN {}: `{}` ({}) is listed but not in the download", m.report, m.line, m.rsn, m.file_name, m.component.column());
    let row = MissingRecordRow {
        report: m.report.clone(),
        line: m.line as u64,
        rsn: u64::from(m.rsn),
        component: component.to_owned(),
        file: m.file_name.clone(),
        quantity: crate::stages::quantity_name(m.quantity).to_owned(),
    };
    (message, row)
}


/// What the records stage found in the study's inputs.
#[derive(Debug)]
pub struct Ingest {
    /// The shipped pulse-like catalogue the records were matched to.
    pub catalogue: Catalogue,
    /// Invalid files (only with `keep_going`), as messages naming file and line.
    pub rejected: Vec<String>,
    /// Their `rejected_records` rows.
    pub rejected_rows: Vec<RejectedRow>,
    /// Files a PEER search report lists that the downloads lack (only with `keep_going`).
    pub missing: Vec<String>,
    /// Their `missing_records` rows.
    pub missing_rows: Vec<MissingRecordRow>,
    /// Headers read from the cache / parsed.
    pub counts: ExecutionCounts,
}

/// Read, validate, match and select the study's inputs: everything is validated before anything
/// is written (an invalid or missing file is an error naming it unless `keep_going`). Returns
/// the inputs, the records plan and what was found. Caches the new header summaries.
pub fn ingest(study: &Study, cache: &Cache, keep_going: bool) -> anyhow::Result<(Vec<InputFile>, RecordsPlan, Ingest)> {
    let catalogue = Catalogue::shipped()?;
    let loaded = load_study_inputs(&study.record_paths, study.selection.scale)?;
    let (missing, missing_rows): (Vec<String>, Vec<MissingRecordRow>) = loaded.missing.iter().map(missing_row).unzip();
    if !missing.is_empty() && !keep_going {
        bail!(
            "{} file(s) listed by the PEER search report are not in the download; nothing was written (use --keep-going to run on the files present):\n  {}",
            missing.len(),
            missing.join("\n  ")
        );
    }
    let inputs = loaded.files;
    if inputs.is_empty() {
        bail!(
            "no PEER record files (.AT2/.VT2/.DT2, optionally .gz) found in {}",
            study.record_paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
        );
    }
    let ingested = RecordsStage::run(&inputs, cache);
    let mut rejected = Vec::new();
    let mut rejected_rows = Vec::new();
    for (input, (_, result)) in inputs.iter().zip(&ingested) {
        if let Err(e) = result {
            rejected.push(e.to_string());
            rejected_rows.push(RejectedRow {
                file: input.file.file_name.clone(),
                line: e.line().map(|l| l as i64),
                reason: format!("{}: {}", input.file.file_name, e.reason()),
            });
        }
    }
    if !rejected.is_empty() && !keep_going {
        bail!(
            "{} invalid record file(s); nothing was written (use --keep-going to process the valid files):\n  {}",
            rejected.len(),
            rejected.join("\n  ")
        );
    }
    RecordsStage::store(&ingested, cache)?;
    let counts = ExecutionCounts {
        cached: ingested.iter().filter(|(_, r)| matches!(r, Ok((_, true)))).count(),
        computed: ingested.iter().filter(|(_, r)| matches!(r, Ok((_, false)))).count(),
    };
    let summaries: Vec<_> = ingested.into_iter().map(|(_, r)| r.ok().map(|(s, _)| s)).collect();
    let records = crate::plan::plan_records(study, &catalogue, &inputs, &summaries);
    if records.selected.is_empty() {
        bail!("the study's selection keeps no acceleration record of the {} input files", inputs.len());
    }
    if study.selection.scale == rockfrag_catalogue::RecordScaling::PeerSearchReport {
        let unlisted: Vec<&str> = records.selected.iter().filter(|s| inputs[s.input].scale_factor.is_none()).map(|s| s.record_id.as_str()).collect();
        if !unlisted.is_empty() {
            bail!(
                "[selection] scale = \"peer_search_report\": {} selected record(s) are listed by no PEER search report (_SearchResults.csv), so they have no scale factor: {}",
                unlisted.len(),
                unlisted.join(", ")
            );
        }
    }
    Ok((inputs, records, Ingest { catalogue, rejected, rejected_rows, missing, missing_rows, counts }))
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: RecordsStage::NAME,
    version: RecordsStage::VERSION,
    depends_on: &[],
    outputs: &["records.parquet", "rejected_records.parquet", "missing_records.parquet"],
    wave: Wave::PerRecord,
};

impl Stage for RecordsStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, _study: &Study) -> bool {
        true
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(ctx.records.state.clone())
    }
    /// Its units are the input files' header summaries, not computations to count.
    fn units_known_before_running(&self) -> bool {
        false
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        *counts = ctx.ingest.counts;
        let rows: Vec<RecordRow> = ctx.records.selected.iter().map(|s| record_row(&ctx.inputs[s.input], s, &ctx.ingest.catalogue)).collect();
        Ok(vec![records_table(&rows), rejected_table(&ctx.ingest.rejected_rows), missing_records_table(&ctx.ingest.missing_rows)])
    }
}
