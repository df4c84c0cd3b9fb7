//! `rockfrag run`: execute the stage graph of a study into an output directory.
use crate::cache::Cache;
use crate::inputs::{load_study_inputs, InputFile};
use crate::plan::{self, RecordsPlan, SelectedRecord};
use crate::progress::Progress;
use crate::stages::{execute, ExecutionCounts, ImsStage, PerRecordStage, RecordsStage, ResponsesStage, SpectraStage, Unit, WallResponsesStage, GRAPH};
use crate::stages::demand_models_stage::Run;
use rockfrag_outputs::tables::responses::{responses_table, ResponseRow};
use crate::state::{OutputState, RunState, StageState};
use crate::study::Study;
use crate::stages::Structure;
use anyhow::{bail, Context};
use rockfrag_catalogue::Catalogue;
use rockfrag_outputs::tables::intensity_measures::{intensity_measures_table, ImRow, PeriodColumn, ThresholdColumn};
use rockfrag_outputs::tables::missing_records::{missing_records_table, MissingRecordRow};
use rockfrag_outputs::tables::records::{records_table, CatalogueFields, PeerReportFields, RecordRow};
use rockfrag_outputs::tables::rejected::{rejected_table, RejectedRow};
use rockfrag_outputs::tables::spectra::{spectra_table, SpectrumRow};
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

/// `Ok(None)` for a stage left incomplete because other shards own some of its units (its
/// name goes to `left`), the stage's report otherwise.
fn unless_left(r: anyhow::Result<StageReport>, name: &str, left: &mut Vec<String>) -> anyhow::Result<Option<StageReport>> {
    match r {
        Err(e) if crate::shard::is_left(&e) => {
            left.push(name.to_owned());
            Ok(None)
        }
        r => r.map(Some),
    }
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
}

/// Write the stage's tables unless its key and outputs are already current; then record the
/// new state (key last).
pub(crate) fn write_stage(out: &Path, run_state: &mut RunState, name: &str, mut state: StageState, tables: impl FnOnce() -> anyhow::Result<Vec<Table>>) -> anyhow::Result<bool> {
    let expected: Vec<&str> = GRAPH.iter().find(|n| n.name == name).map(|n| n.outputs.to_vec()).unwrap_or_default();
    if plan::stale_reasons(name, &state, run_state, out, &expected).is_empty() {
        return Ok(false);
    }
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
    run_state.stages.insert(name.to_owned(), state);
    run_state.save(out)?;
    Ok(true)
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

/// The units of work of a per-record stage: the selected records.
fn units_of<'a>(records: &'a RecordsPlan, inputs: &'a [InputFile]) -> Vec<Unit<'a>> {
    records
        .selected
        .iter()
        .map(|s| Unit { record_id: &s.record_id, upstream_key: &s.unit_key, input: &inputs[s.input] })
        .collect()
}

/// Run a per-record stage if stale, building its table from cached or computed units.
fn run_per_record<S: PerRecordStage>(
    stage: &S,
    inputs: &[InputFile],
    records: &RecordsPlan,
    out: &Path,
    cache: &Cache,
    progress: &Progress,
    run_state: &mut RunState,
    build: impl FnOnce(&[SelectedRecord], Vec<S::Output>) -> Vec<Table>,
) -> anyhow::Result<StageReport> {
    let (_, state) = plan::plan_per_record(stage, records);
    let mut counts = ExecutionCounts::default();
    let wrote = write_stage(out, run_state, S::NAME, state, || {
        let units = units_of(records, inputs);
        let (values, c) = execute(stage, &units, cache, progress)?;
        counts = c;
        Ok(build(&records.selected, values.into_iter().map(|(_, v)| v).collect()))
    })?;
    Ok(StageReport {
        name: S::NAME,
        wrote,
        counts,
    })
}

/// Run `study` into `options.out`.
pub fn run(study: &Study, options: &RunOptions) -> anyhow::Result<RunReport> {
    let Some(share) = &options.share else {
        return run_into(study, options, &options.out, Cache::in_output_dir(&options.out));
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
    let mut left = Vec::new();
    let catalogue = Catalogue::shipped()?;
    let loaded = load_study_inputs(&study.record_paths, study.selection.scale)?;
    let (missing, missing_rows): (Vec<String>, Vec<MissingRecordRow>) = loaded.missing.iter().map(missing_row).unzip();
    if !missing.is_empty() && !options.keep_going {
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

    // records: validate everything before writing anything
    let ingested = RecordsStage::run(&inputs, &cache);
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
    if !rejected.is_empty() && !options.keep_going {
        bail!(
            "{} invalid record file(s); nothing was written (use --keep-going to process the valid files):\n  {}",
            rejected.len(),
            rejected.join("\n  ")
        );
    }
    RecordsStage::store(&ingested, &cache)?;
    let read_from_cache = ingested.iter().filter(|(_, r)| matches!(r, Ok((_, true)))).count();
    let parsed = ingested.iter().filter(|(_, r)| matches!(r, Ok((_, false)))).count();
    let summaries: Vec<_> = ingested.into_iter().map(|(_, r)| r.ok().map(|(s, _)| s)).collect();
    let records = plan::plan_records(study, &catalogue, &inputs, &summaries);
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

    let mut run_state = RunState::load(out);
    let mut stages = Vec::new();
    let wrote = write_stage(out, &mut run_state, RecordsStage::NAME, records.state.clone(), || {
        let rows: Vec<RecordRow> = records.selected.iter().map(|s| record_row(&inputs[s.input], s, &catalogue)).collect();
        Ok(vec![records_table(&rows), rejected_table(&rejected_rows), missing_records_table(&missing_rows)])
    })?;
    stages.push(StageReport {
        name: RecordsStage::NAME,
        wrote,
        counts: ExecutionCounts { cached: read_from_cache, computed: parsed },
    });

    let ims = ImsStage { params: study.ims.clone() };
    let thresholds: Vec<ThresholdColumn> = study
        .ims
        .t_uni
        .iter()
        .map(|t| ThresholdColumn { name: t.name.clone(), threshold_g: t.threshold_g })
        .collect();
    let periods: Vec<PeriodColumn> = study
        .ims
        .sa
        .iter()
        .map(|s| PeriodColumn { name: s.name.clone(), period_s: s.period_s, damping: s.damping })
        .collect();
    stages.extend(unless_left(run_per_record(&ims, &inputs, &records, out, &cache, &options.progress, &mut run_state, |selected, values| {
        let rows: Vec<ImRow> = selected
            .iter()
            .zip(values)
            .map(|(s, values)| ImRow { record_id: s.record_id.clone(), values })
            .collect();
        vec![intensity_measures_table(&rows, &thresholds, &periods)]
    }), ImsStage::NAME, &mut left)?);

    let spectra = SpectraStage { params: study.spectra.clone() };
    stages.extend(unless_left(run_per_record(&spectra, &inputs, &records, out, &cache, &options.progress, &mut run_state, |selected, values| {
        let mut rows = Vec::new();
        for (s, v) in selected.iter().zip(values) {
            for i in 0..v.period_s.len() {
                rows.push(SpectrumRow {
                    record_id: s.record_id.clone(),
                    damping: v.damping[i],
                    period_s: v.period_s[i],
                    sa_g: v.sa_g[i],
                    sd_m: v.sd_m[i],
                    psv_m_s: v.psv_m_s[i],
                });
            }
        }
        vec![spectra_table(&rows)]
    }), SpectraStage::NAME, &mut left)?);

    // thesis study 4: flexible-oscillator sweeps (before the summary, which reports them)
    if let Some(state) = crate::stages::flexible_sweep_stage::plan(study, &records) {
        use crate::stages::flexible_sweep_stage as fs;
        let mut counts = ExecutionCounts::default();
        let wrote = write_stage(out, &mut run_state, fs::NAME, state, || {
            let (tables, c) = fs::tables(study, &inputs, &records, &cache, &options.progress)?;
            counts = c;
            Ok(tables)
        });
        if let Some(report) = unless_left(wrote.map(|wrote| StageReport { name: fs::NAME, wrote, counts }), fs::NAME, &mut left)? {
            if share.is_none() && (report.wrote || fs::plot_files(out).iter().any(|f| !f.is_file())) {
                fs::write_plots(out)?;
            }
            stages.push(report);
        }
    }

    if !study.structures.is_empty() || !study.walls.is_empty() {
        // the ims stage's planned key (a shard of wave 0 may have left the stage unwritten)
        let (_, ims_state) = plan::plan_per_record(&ims, &records);
        let plan = plan::plan_statistics(study, &records, &ims_state)?;
        let ctx = StageContext { study, inputs: &inputs, records: &records, out, cache: &cache, progress: &options.progress };
        stages.extend(unless_left(run_responses(&ctx, &plan, &mut run_state), ResponsesStage::NAME, &mut left)?);
        stages.extend(unless_left(run_wall_responses(&ctx, &plan, &mut run_state), WallResponsesStage::NAME, &mut left)?);
        if share.is_some_and(|s| s.wave == 0) {
            return Ok(RunReport { inputs: inputs.len(), selected: records.selected.len(), rejected, missing, stages, left_to_other_shards: left });
        }
        if !left.is_empty() {
            bail!("wave 0 is incomplete (units of {} are missing, owned by other shards): run wave 0 to the end first", left.join(", "));
        }
        if let (Some(profiles), Some(state)) = (&study.wall_profiles, crate::stages::wall_profiles_stage::plan(study, &records)?) {
            let mut counts = ExecutionCounts::default();
            let wrote = write_stage(out, &mut run_state, crate::stages::wall_profiles_stage::NAME, state, || {
                let (tables, c) = crate::stages::wall_profiles_stage::tables(study, profiles, &inputs, &records, &cache, &options.progress)?;
                counts = c;
                Ok(tables)
            });
            let report = wrote.map(|wrote| StageReport { name: crate::stages::wall_profiles_stage::NAME, wrote, counts });
            stages.extend(unless_left(report, crate::stages::wall_profiles_stage::NAME, &mut left)?);
        }
        // both statistics stages read the same joined runs: load them at most once
        let mut runs = None;
        if share.is_some() {
            // wave 1 of a shard: this shard's record traces of the fragility methods, into the
            // cache; the fits are the merge's
            crate::stages::fragilities_stage::limit_states(study, joined_runs(out, &mut runs)?, &records, &inputs, &cache, &options.progress)?;
            return Ok(RunReport { inputs: inputs.len(), selected: records.selected.len(), rejected, missing, stages, left_to_other_shards: left });
        }
        stages.push(run_demand_models(&plan, out, &mut run_state, &mut runs)?);
        stages.push(run_fragilities(&ctx, &plan, &mut run_state, &mut runs)?);
        if let (Some(hazard), Some(state)) = (&study.hazard, &plan.hazard) {
            stages.push(run_hazard(hazard, state.clone(), study, out, &mut run_state)?);
        }
        crate::summary::write_summary(study, out)?;
        // plots are a pure function of the tables: redraw them only when a table was rewritten
        // (or the folder is missing)
        if stages.iter().any(|s| s.wrote) || !out.join("plots").is_dir() {
            crate::plots::write_plots(study, out, joined_runs(out, &mut runs)?)?;
        }
    }

    write_manifest(study, out, &inputs, &records, &run_state)?;
    // report.html: the study, the tables that matter, every plot and summary.md on one page
    crate::report::write_report(out)?;
    Ok(RunReport {
        inputs: inputs.len(),
        selected: records.selected.len(),
        rejected,
        missing,
        stages,
        left_to_other_shards: left,
    })
}

/// What the statistics stages share.
struct StageContext<'a> {
    study: &'a Study,
    inputs: &'a [InputFile],
    records: &'a RecordsPlan,
    out: &'a Path,
    cache: &'a Cache,
    progress: &'a Progress,
}

/// The responses stage: one cached per-record stage per analytical structure, one table.
fn run_responses(ctx: &StageContext<'_>, plan: &plan::StatisticsPlan, run_state: &mut RunState) -> anyhow::Result<StageReport> {
    let stages: Vec<ResponsesStage> = ctx.study.structures.iter().map(|s| ResponsesStage { structure: s.clone() }).collect();
    let mut counts = ExecutionCounts::default();
    let wrote = write_stage(ctx.out, run_state, ResponsesStage::NAME, plan.responses.clone(), || {
        let units = units_of(ctx.records, ctx.inputs);
        let mut rows: Vec<ResponseRow> = Vec::new();
        let mut tally = crate::shard::LeftTally::default();
        for stage in &stages {
            let Some((values, c)) = tally.take(execute(stage, &units, ctx.cache, ctx.progress))? else { continue };
            counts.cached += c.cached;
            counts.computed += c.computed;
            for (s, (_, runs)) in ctx.records.selected.iter().zip(values) {
                rows.extend(runs.into_iter().map(|mut r| {
                    r.record_id = s.record_id.clone();
                    r
                }));
            }
        }
        tally.finish()?;
        Ok(vec![responses_table(&rows)])
    })?;
    Ok(StageReport { name: ResponsesStage::NAME, wrote, counts })
}

/// The wall-responses stage: one cached per-record stage per fibre wall (over its records), two
/// tables.
fn run_wall_responses(ctx: &StageContext<'_>, plan: &plan::StatisticsPlan, run_state: &mut RunState) -> anyhow::Result<StageReport> {
    use rockfrag_outputs::tables::wall_responses::{wall_responses_table, wall_storey_peaks_table, WallResponseRow};
    let mut counts = ExecutionCounts::default();
    let wrote = write_stage(ctx.out, run_state, WallResponsesStage::NAME, plan.wall_responses.clone(), || {
        let mut rows: Vec<WallResponseRow> = Vec::new();
        let mut tally = crate::shard::LeftTally::default();
        for wall in &ctx.study.walls {
            let stage = WallResponsesStage::new(wall.clone());
            let subset = plan::limited(ctx.records, wall.max_records);
            let units = units_of(&subset, ctx.inputs);
            let Some((values, c)) = tally.take(execute(&stage, &units, ctx.cache, ctx.progress))? else { continue };
            counts.cached += c.cached;
            counts.computed += c.computed;
            for (s, (_, runs)) in subset.selected.iter().zip(values) {
                rows.extend(runs.into_iter().map(|mut r| {
                    r.record_id = s.record_id.clone();
                    r
                }));
            }
        }
        tally.finish()?;
        Ok(vec![wall_responses_table(&rows), wall_storey_peaks_table(&rows)])
    })?;
    Ok(StageReport { name: WallResponsesStage::NAME, wrote, counts })
}

/// All runs (analytical and fibre walls) joined with their IMs, read back from `out`'s
/// `responses`, `wall_responses` and `intensity_measures` tables on first use.
fn joined_runs<'a>(out: &Path, runs: &'a mut Option<Vec<Run>>) -> anyhow::Result<&'a [Run]> {
    if runs.is_none() {
        let mut all = crate::stages::demand_models_stage::runs(out)?;
        all.extend(crate::stages::demand_models_stage::wall_runs(out)?);
        *runs = Some(all);
    }
    Ok(runs.as_deref().unwrap_or_default())
}

/// The demand-models stage.
fn run_demand_models(plan: &plan::StatisticsPlan, out: &Path, run_state: &mut RunState, runs: &mut Option<Vec<Run>>) -> anyhow::Result<StageReport> {
    use crate::stages::demand_models_stage as dm;
    let mut computed = 0;
    let wrote = write_stage(out, run_state, dm::NAME, plan.demand_models.clone(), || {
        let rows = dm::demand_models(joined_runs(out, runs)?);
        computed = rows.len();
        Ok(vec![rockfrag_outputs::tables::demand_models::demand_models_table(&rows)])
    })?;
    Ok(StageReport { name: dm::NAME, wrote, counts: ExecutionCounts { cached: 0, computed } })
}

/// Parameters of the fragilities stage.
pub fn fragilities_params(study: &Study) -> serde_json::Value {
    let mut limit_states: BTreeMap<String, serde_json::Value> =
        study.structures.iter().map(|s| (s.name.clone(), serde_json::to_value(&s.limit_states).unwrap_or_default())).collect();
    for w in &study.walls {
        limit_states.insert(w.name.clone(), serde_json::to_value(&w.limit_states).unwrap_or_default());
    }
    serde_json::json!({
        "limit_states": limit_states,
        "cloud_to_ida": serde_json::to_value(&study.cloud_to_ida).unwrap_or_default(),
        "mle": serde_json::to_value(rockfrag_fragility::MleSettings::default()).unwrap_or_default(),
        "fragility_methods": serde_json::to_value(&study.fragility_methods).unwrap_or_default(),
        "vulnerability": serde_json::to_value(&study.vulnerability).unwrap_or_default(),
        // the return-period levels of `stripe_demands`
        "hazard": serde_json::to_value(&study.hazard).unwrap_or_default(),
    })
}

/// The fragilities stage: overturning MLE, cloud and cloud-to-IDA (with cached reruns), the
/// methods of `[fragility_methods]`, the comparison and the vulnerability functions.
fn run_fragilities(ctx: &StageContext<'_>, plan: &plan::StatisticsPlan, run_state: &mut RunState, runs: &mut Option<Vec<Run>>) -> anyhow::Result<StageReport> {
    use crate::stages::fragilities_stage as fr;
    use rockfrag_outputs::tables as t;
    let mut computed = 0;
    let wrote = write_stage(ctx.out, run_state, fr::NAME, plan.fragilities.clone(), || {
        let runs = joined_runs(ctx.out, runs)?;
        let mut rows = fr::overturning(runs);
        let out = fr::limit_states(ctx.study, runs, ctx.records, ctx.inputs, ctx.cache, ctx.progress)?;
        rows.extend(out.tables.fragilities);
        let stripe_demands = crate::stages::stripe_demands::stripe_demands(ctx.study, runs, ctx.records, ctx.inputs, ctx.cache)?;
        computed = out.tables.points.len();
        Ok(vec![
            t::fragilities::fragilities_table(&rows),
            t::ida_points::ida_points_table(&out.tables.points),
            t::ida_capacities::ida_capacities_table(&out.tables.capacities),
            t::msa_stripes::msa_stripes_table(&out.tables.stripes),
            t::stripe_demands::stripe_demands_table(&stripe_demands),
            t::fragility_comparison::fragility_comparison_table(&out.comparison),
            t::vulnerability::vulnerability_table(&out.vulnerability),
        ])
    })?;
    Ok(StageReport { name: fr::NAME, wrote, counts: ExecutionCounts { cached: 0, computed } })
}

/// Name of the hazard stage.
pub const HAZARD_STAGE: &str = "hazard";
/// Code version of the hazard stage.
pub const HAZARD_VERSION: u32 = 3;

/// Parameters of the hazard stage.
pub fn hazard_params(hazard: &crate::study::Hazard, study: &Study) -> serde_json::Value {
    serde_json::json!({
        "hazard": hazard,
        "demand_levels": DEMAND_HAZARD_LEVELS,
        "limit_states": capacities_by_edp(&study.structures, &study.walls).into_iter().collect::<Vec<_>>(),
        "vulnerability": serde_json::to_value(&study.vulnerability).unwrap_or_default(),
    })
}

/// The hazard stage: every fragility on the hazard curve's IM convolved with it (eq 7.50), and
/// every demand model on that IM at EDP levels (λ(EDP > edp)).
fn run_hazard(hazard: &crate::study::Hazard, state: StageState, study: &Study, out: &Path, run_state: &mut RunState) -> anyhow::Result<StageReport> {
    let mut computed = 0;
    let wrote = write_stage(out, run_state, HAZARD_STAGE, state, || {
        let curve = rockfrag_cloud::HazardCurve::new(hazard.im_levels.clone(), hazard.mafe.clone())?;
        let limit_rows = limit_state_hazard(hazard, &curve, out)?;
        let demand_rows = demand_hazard(hazard, &curve, &study.structures, &study.walls, out)?;
        let loss_rows = annual_losses(study, hazard, &curve, out)?;
        computed = limit_rows.len() + demand_rows.len();
        Ok(vec![
            rockfrag_outputs::tables::hazard_results::hazard_results_table(&limit_rows),
            rockfrag_outputs::tables::demand_hazard::demand_hazard_table(&demand_rows),
            rockfrag_outputs::tables::hazard_results::annual_losses_table(&loss_rows),
        ])
    })?;
    Ok(StageReport { name: HAZARD_STAGE, wrote, counts: ExecutionCounts { cached: 0, computed } })
}

/// Number of log-spaced EDP levels of `demand_hazard.parquet`.
const DEMAND_HAZARD_LEVELS: usize = 25;

/// Limit-state capacities per (structure, EDP), in study order.
pub(crate) fn capacities_by_edp(structures: &[Structure], walls: &[crate::walls::WallStructure]) -> BTreeMap<(String, String), Vec<f64>> {
    let mut map: BTreeMap<(String, String), Vec<f64>> = BTreeMap::new();
    let all = structures.iter().map(|s| (&s.name, &s.limit_states)).chain(walls.iter().map(|w| (&w.name, &w.limit_states)));
    for (name, limit_states) in all {
        for ls in limit_states {
            map.entry((name.clone(), ls.edp.clone())).or_default().push(ls.capacity);
        }
    }
    map
}

/// Every fragility on the curve's IM: mean annual frequency of exceeding its limit state, with
/// the fragility's β_total and median_total (equal to the record-to-record values without
/// modelling uncertainty).
fn limit_state_hazard(hazard: &crate::study::Hazard, curve: &rockfrag_cloud::HazardCurve, out: &Path) -> anyhow::Result<Vec<rockfrag_outputs::tables::hazard_results::HazardResultRow>> {
    let t = crate::frames::read(out, "fragilities")?;
    let (s, c, l, m, im) = (t.strs("structure")?, t.strs("configuration")?, t.strs("limit_state")?, t.strs("method")?, t.strs("im_name")?);
    let (set, unit) = (t.strs("record_set")?, t.strs("im_unit")?);
    let (median, beta) = (t.f64s("median_total")?, t.f64s("beta_total")?);
    let mut rows = Vec::new();
    for i in 0..t.num_rows() {
        if im[i] != hazard.im || !(median[i] > 0.0 && beta[i] > 0.0) {
            continue;
        }
        let (theta, b) = (median[i], beta[i]);
        let maf = rockfrag_cloud::mean_annual_frequency(curve, |x| rockfrag_cloud::standard_normal_cdf((x / theta).ln() / b));
        rows.push(rockfrag_outputs::tables::hazard_results::HazardResultRow {
            structure: s[i].clone(),
            configuration: c[i].clone(),
            limit_state: l[i].clone(),
            method: m[i].clone(),
            record_set: set[i].clone(),
            im: im[i].clone(),
            im_unit: unit[i].clone(),
            median: theta,
            beta: b,
            mean_annual_frequency: maf,
        });
    }
    Ok(rows)
}

/// The average annual loss ratio of every `[[vulnerability]]` function on the curve's IM:
/// ∫ E[L | IM] |dλ| with E[L | IM] from the damage states' fragilities (β_total, median_total).
fn annual_losses(study: &Study, hazard: &crate::study::Hazard, curve: &rockfrag_cloud::HazardCurve, out: &Path) -> anyhow::Result<Vec<rockfrag_outputs::tables::hazard_results::AnnualLossRow>> {
    let t = crate::frames::read(out, "fragilities")?;
    let (s, c, l, m, im) = (t.strs("structure")?, t.strs("configuration")?, t.strs("limit_state")?, t.strs("method")?, t.strs("im_name")?);
    let (set, median, beta) = (t.strs("record_set")?, t.f64s("median_total")?, t.f64s("beta_total")?);
    let mut rows = Vec::new();
    for v in study.vulnerability.iter().filter(|v| v.im == hazard.im) {
        let mut configurations: Vec<&str> = Vec::new();
        for i in 0..t.num_rows() {
            if s[i] == v.structure && m[i] == v.method && im[i] == v.im && !configurations.contains(&c[i].as_str()) {
                configurations.push(&c[i]);
            }
        }
        for conf in configurations {
            let states = v.damage_states(|ls| {
                let matches = |i: &usize| s[*i] == v.structure && c[*i] == conf && l[*i] == ls && im[*i] == v.im && m[*i] == v.method;
                let i = (0..t.num_rows()).filter(matches).find(|i| set[*i] == "all").or_else(|| (0..t.num_rows()).find(matches))?;
                Some((median[i], beta[i]))
            });
            let aal = match states {
                Some(states) => rockfrag_cloud::mean_annual_frequency(curve, |x| rockfrag_fragility::mean_loss_ratio(&states, x).unwrap_or(f64::NAN)),
                None => f64::NAN,
            };
            rows.push(rockfrag_outputs::tables::hazard_results::AnnualLossRow {
                structure: v.structure.clone(),
                configuration: conf.to_owned(),
                method: v.method.clone(),
                im: v.im.clone(),
                average_annual_loss_ratio: aal,
            });
        }
    }
    Ok(rows)
}

/// Every fitted demand model on the curve's IM at [`DEMAND_HAZARD_LEVELS`] log-spaced EDP levels
/// (its median demand at the curve's lowest and highest IM) plus the limit-state capacities.
fn demand_hazard(
    hazard: &crate::study::Hazard,
    curve: &rockfrag_cloud::HazardCurve,
    structures: &[Structure],
    walls: &[crate::walls::WallStructure],
    out: &Path,
) -> anyhow::Result<Vec<rockfrag_outputs::tables::demand_hazard::DemandHazardRow>> {
    let t = crate::frames::read(out, "demand_models")?;
    let (s, c, e, im, status) = (t.strs("structure")?, t.strs("configuration")?, t.strs("edp")?, t.strs("im_name")?, t.strs("status")?);
    let (a, b, beta, r2) = (t.f64s("a")?, t.f64s("b")?, t.f64s("beta")?, t.f64s("r_squared")?);
    let capacities = capacities_by_edp(structures, walls);
    let (lo, hi) = (curve.im()[0], curve.im()[curve.im().len() - 1]);
    let mut rows = Vec::new();
    for i in 0..t.num_rows() {
        if im[i] != hazard.im || status[i] != "fitted" || !(a[i] > 0.0 && beta[i] > 0.0 && b[i].is_finite()) {
            continue;
        }
        let model = rockfrag_cloud::DemandModel { a: a[i], b: b[i], beta: beta[i], r_squared: r2[i], n: 0, excluded_overturned: 0, excluded_not_converged: 0, excluded_non_positive: 0 };
        let (e0, e1) = (model.median(lo).min(model.median(hi)), model.median(lo).max(model.median(hi)));
        let mut levels: Vec<f64> = (0..DEMAND_HAZARD_LEVELS)
            .map(|k| e0 * (e1 / e0).powf(k as f64 / (DEMAND_HAZARD_LEVELS - 1) as f64))
            .collect();
        levels.extend(capacities.get(&(s[i].clone(), e[i].clone())).into_iter().flatten().copied());
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let mafs = rockfrag_cloud::demand_hazard(&model, curve, &levels);
        for (level, maf) in levels.into_iter().zip(mafs) {
            rows.push(rockfrag_outputs::tables::demand_hazard::DemandHazardRow {
                structure: s[i].clone(),
                configuration: c[i].clone(),
                edp: e[i].clone(),
                im: im[i].clone(),
                edp_level: level,
                mean_annual_frequency: maf,
            });
        }
    }
    Ok(rows)
}

fn write_manifest(study: &Study, out: &Path, inputs: &[InputFile], records: &RecordsPlan, run_state: &RunState) -> anyhow::Result<()> {
    let mut tables = Vec::new();
    let mut stage_entries = Vec::new();
    for node in GRAPH {
        if let Some(s) = run_state.stages.get(node.name) {
            stage_entries.push(StageEntry { name: node.name.to_owned(), version: s.version, key: s.key.clone() });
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
