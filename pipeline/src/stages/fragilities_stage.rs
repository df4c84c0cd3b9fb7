//! The `fragilities` stage: lognormal fragility functions from the analytical and wall runs.
//!
//! * **Overturning** of blocks by maximum likelihood (thesis eq 3.39) on binary outcomes with the
//!   IM p·PGV/(g·tanα) (thesis §3.7.3).
//! * **Cloud** fragilities P(DCR > 1 | IM) of each study limit state (DCR = EDP/capacity) from the
//!   power-law fit of DCR on t_uni and on PGA: median = (1/a)^(1/b), β/b.
//! * **Cloud-to-IDA** (Miano et al. 2018, thesis §7.9.3, eq 7.54) of each limit state with each
//!   of its IMs (`im = "pga_g"` or a list): records selected around IM(DCR = 1) are *rerun*
//!   through the model at scale 1/DCR, then at interpolated scales (first crossing, no scale run
//!   twice), every rerun cached like any other model run; a lognormal is fitted to the
//!   IM(DCR = 1) values. For t_uni (thesis Fig 4.16, the Ch. 4 wall), which is not proportional to
//!   the scale, the trace is carried out in (ln scale, ln DCR) and every rerun's IM is the t_uni
//!   of the scaled record above the model's own uplift acceleration (eq 4.21).
//! * **Every other method** on the structures of `[fragility_methods]`
//!   ([`super::fragility_methods`]): censored cloud, GLM probit/logit, multiple-stripe analysis
//!   and IDA, with the comparison table of all methods against IDA.
//! * **Modelling uncertainty**: each row reports β_total = √(β_RR² + β_U²) with the limit
//!   state's `beta_modelling`, and the median rotated about `rotation_percentile` (Porter 2017).
//! * **Vulnerability** (`[[vulnerability]]`): E[loss ratio | IM] from sequential damage states.
use super::demand_models_stage::{edp_unit, groups, ims_of, Run, RUN_TABLES};
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::ExecutionCounts;
use crate::plan::{plan_aggregate, Planned};
use crate::state::StageState;
use rockfrag_outputs::Table;
use super::fragility_methods::{self, MethodOutputs};
use super::rerun_subject::{RecordRunner, Subject};
use super::LimitState;
use crate::cache::Cache;
use crate::inputs::InputFile;
use crate::plan::{RecordsPlan, SelectedRecord};
use crate::study::Study;
use rayon::prelude::*;
use rockfrag_cloud::{fit_power_law, CloudPoint as DemandPoint};
use rockfrag_fragility::{CloudFit, CloudPoint, CloudToIdaSettings, CloudToIdaStatus, ExclusionReason, MleSettings, Rerun, RerunOutcome};
use rockfrag_outputs::tables::fragilities::FragilityRow;
use rockfrag_outputs::tables::fragility_comparison::ComparisonRow;
use rockfrag_outputs::tables::ida_capacities::IdaCapacityRow;
use rockfrag_outputs::tables::vulnerability::VulnerabilityRow;
use std::collections::HashMap;

/// Stage name.
pub const NAME: &str = "fragilities";
/// Code version (4: first-crossing cloud-to-IDA, analysts' columns, the methods of issue 11;
/// 5: `stripe_demands`, the demands at the MSA stripes and the hazard's return periods).
pub const VERSION: u32 = 5;
/// Tables the stage writes.
pub const OUTPUTS: &[&str] = &[
    "fragilities.parquet",
    "ida_points.parquet",
    "ida_capacities.parquet",
    "msa_stripes.parquet",
    "stripe_demands.parquet",
    "fragility_comparison.parquet",
    "vulnerability.parquet",
];

/// The `fragilities` stage (an aggregate whose rerun traces are the units of wave 1 of a sharded
/// run): overturning MLE, cloud and cloud-to-IDA with cached reruns, the methods of
/// `[fragility_methods]`, the demands at the stripes, the comparison and the vulnerability
/// functions; the tables of [`OUTPUTS`].
#[derive(Debug, Clone, Copy, Default)]
pub struct FragilitiesStage;

/// Parameters of the fragilities stage: every limit state, the cloud-to-IDA, MLE, methods and
/// vulnerability settings, and the hazard's return periods (the levels of `stripe_demands`).
pub fn params(study: &Study) -> serde_json::Value {
    let mut limit_states: std::collections::BTreeMap<String, serde_json::Value> =
        study.structures.iter().map(|s| (s.name.clone(), serde_json::to_value(&s.limit_states).unwrap_or_default())).collect();
    for w in &study.walls {
        limit_states.insert(w.name.clone(), serde_json::to_value(&w.limit_states).unwrap_or_default());
    }
    serde_json::json!({
        "limit_states": limit_states,
        "cloud_to_ida": serde_json::to_value(&study.cloud_to_ida).unwrap_or_default(),
        "mle": serde_json::to_value(MleSettings::default()).unwrap_or_default(),
        "fragility_methods": serde_json::to_value(&study.fragility_methods).unwrap_or_default(),
        "vulnerability": serde_json::to_value(&study.vulnerability).unwrap_or_default(),
        // the return-period levels of `stripe_demands`
        "hazard": serde_json::to_value(&study.hazard).unwrap_or_default(),
    })
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: NAME,
    version: VERSION,
    depends_on: RUN_TABLES,
    outputs: OUTPUTS,
    wave: Wave::Reruns,
};

impl Stage for FragilitiesStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &Study) -> bool {
        super::has_structures(study)
    }
    fn plan(&self, ctx: &PlanContext<'_>, upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(plan_aggregate(NAME, VERSION, params(ctx.study), &upstream.of(RUN_TABLES)?))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        use rockfrag_outputs::tables as t;
        let runs = ctx.runs()?;
        let mut rows = overturning(runs);
        let out = limit_states(ctx.study, runs, ctx.records, ctx.inputs, ctx.cache, ctx.progress)?;
        rows.extend(out.tables.fragilities);
        let stripe_demands = super::stripe_demands::stripe_demands(ctx.study, runs, ctx.records, ctx.inputs, ctx.cache)?;
        counts.computed = out.tables.points.len();
        Ok(vec![
            t::fragilities::fragilities_table(&rows),
            t::ida_points::ida_points_table(&out.tables.points),
            t::ida_capacities::ida_capacities_table(&out.tables.capacities),
            t::msa_stripes::msa_stripes_table(&out.tables.stripes),
            t::stripe_demands::stripe_demands_table(&stripe_demands),
            t::fragility_comparison::fragility_comparison_table(&out.comparison),
            t::vulnerability::vulnerability_table(&out.vulnerability),
        ])
    }
    /// A shard of wave 1 traces its share of the records (cloud-to-IDA, MSA, IDA reruns) into
    /// the cache; the fits are the merge's.
    fn shard_units(&self, ctx: &StageContext<'_>) -> anyhow::Result<bool> {
        limit_states(ctx.study, ctx.runs()?, ctx.records, ctx.inputs, ctx.cache, ctx.progress)?;
        Ok(true)
    }
}

/// Everything the stage computes: the per-task tables, concatenated in task order, and the
/// two tables drawn from all of them.
#[derive(Debug, Default)]
pub struct FragilityOutputs {
    /// `fragilities`, `ida_points`, `ida_capacities` and `msa_stripes` rows.
    pub tables: MethodOutputs,
    /// `fragility_comparison.parquet`.
    pub comparison: Vec<ComparisonRow>,
    /// `vulnerability.parquet`.
    pub vulnerability: Vec<VulnerabilityRow>,
}

/// A fragility row with its identification filled in and the values empty (NaN, 0, "").
pub(crate) fn row(structure: &str, configuration: &str, ls: Option<&LimitState>, im: &str, unit: &str, method: &str, record_set: &str) -> FragilityRow {
    FragilityRow {
        structure: structure.to_owned(),
        configuration: configuration.to_owned(),
        limit_state: ls.map_or_else(|| "overturning".to_owned(), LimitState::name),
        edp: ls.map_or_else(|| "overturning".to_owned(), |l| l.edp.clone()),
        capacity: ls.map_or(f64::NAN, |l| l.capacity),
        capacity_unit: ls.map_or("1", |l| edp_unit(&l.edp)).to_owned(),
        im_name: im.to_owned(),
        im_unit: unit.to_owned(),
        method: method.to_owned(),
        record_set: record_set.to_owned(),
        median: f64::NAN,
        beta: f64::NAN,
        beta_modelling: 0.0,
        beta_total: f64::NAN,
        median_total: f64::NAN,
        n_records: 0,
        n_censored: 0,
        selected: None,
        required: None,
        unconverged: None,
        status: String::new(),
        status_detail: String::new(),
    }
}

/// The unit of IM `im` for a model kind.
pub(crate) fn im_unit(model: &str, im: &str) -> &'static str {
    ims_of(model).iter().find(|(name, _)| *name == im).map_or("g", |(_, u)| *u)
}

/// snake_case of a status' debug name (`TooFewSelected { … }` → `too_few_selected`).
pub(crate) fn snake(debug: &str) -> String {
    let head = debug.split(|c: char| !c.is_alphanumeric()).next().unwrap_or(debug);
    let mut out = String::new();
    for (i, c) in head.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.extend(c.to_lowercase());
    }
    out
}

/// `status` and `status_detail` of a maximum-likelihood fit.
pub(crate) fn mle_status(status: &rockfrag_fragility::FitStatus) -> (String, String) {
    let debug = format!("{status:?}");
    let detail = debug.find('(').map_or(String::new(), |i| snake(&debug[i + 1..]));
    (snake(&debug), detail)
}

/// Fill β_total and the rotated median of a row from its limit state (Porter 2017).
pub(crate) fn apply_uncertainty(r: &mut FragilityRow, ls: Option<&LimitState>) {
    let beta_u = ls.and_then(|l| l.beta_modelling).unwrap_or(0.0);
    r.beta_modelling = beta_u;
    r.beta_total = if r.beta.is_finite() { rockfrag_fragility::total_beta(r.beta, beta_u) } else { f64::NAN };
    r.median_total = match ls.and_then(|l| l.rotation_percentile) {
        Some(p) if r.median.is_finite() && r.beta.is_finite() => rockfrag_fragility::rotate_about_percentile(r.median, r.beta, r.beta_total, p).unwrap_or(f64::NAN),
        _ => r.median,
    };
}

/// Overturning fragilities (MLE, eq 3.39) of every block structure × configuration.
pub fn overturning(runs: &[Run]) -> Vec<FragilityRow> {
    let mut rows = Vec::new();
    for ((structure, configuration), group) in groups(runs) {
        if group.first().is_none_or(|r| r.model != "rigid_block") {
            continue;
        }
        let im = "p_pgv_over_g_tan_alpha";
        let mut r = row(&structure, &configuration, None, im, "1", "mle", "all");
        let used: Vec<&&Run> = group.iter().filter(|g| g.overturned || g.status == "completed").collect();
        let ims: Vec<f64> = used.iter().map(|g| g.ims[im]).collect();
        let outcomes: Vec<u8> = used.iter().map(|g| u8::from(g.overturned)).collect();
        r.n_records = used.len() as u64;
        match rockfrag_fragility::fit_lognormal(&ims, &outcomes, &MleSettings::default()) {
            Ok(fit) => {
                r.median = fit.median.unwrap_or(f64::NAN);
                r.beta = fit.beta.unwrap_or(f64::NAN);
                (r.status, r.status_detail) = mle_status(&fit.status);
            }
            Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
        }
        apply_uncertainty(&mut r, None);
        rows.push(r);
    }
    rows
}

/// Cloud, cloud-to-IDA and (on `[fragility_methods]` structures) every other fragility method of
/// the study's limit states, with every rerun, the method comparison and the vulnerability
/// functions.
pub fn limit_states(study: &Study, runs: &[Run], records: &RecordsPlan, inputs: &[InputFile], cache: &Cache, progress: &crate::progress::Progress) -> anyhow::Result<FragilityOutputs> {
    let selected: HashMap<&str, &SelectedRecord> = records.selected.iter().map(|s| (s.record_id.as_str(), s)).collect();
    let mut subjects = Vec::new();
    for structure in study.structures.iter().filter(|s| !s.limit_states.is_empty()) {
        subjects.push(Subject::analytical(structure)?);
    }
    for wall in study.walls.iter().filter(|w| !w.limit_states.is_empty()) {
        subjects.push(Subject::wall(wall));
    }
    let grouped = groups(runs);
    // one task per structure × configuration × limit state, run in parallel (a record's reruns
    // are sequential: each decides the next scale from the previous results); results are
    // concatenated in task order, so the tables do not depend on the thread count
    let mut tasks = Vec::new();
    for subject in &subjects {
        for (index, c) in subject.configurations().iter().enumerate() {
            let Some((_, group)) = grouped.iter().find(|((s, k), _)| s == subject.name() && k == c) else {
                continue;
            };
            let group: Vec<&Run> = group.iter().copied().filter(|r| selected.contains_key(r.record_id.as_str())).collect();
            for ls in subject.limit_states() {
                tasks.push((subject, index, c.clone(), group.clone(), ls));
            }
        }
    }
    // progress in record traces: each cloud-to-IDA fit, MSA stripe run and IDA record trace
    let total: usize = tasks.iter().map(|(subject, _, _, group, ls)| fragility_methods::trace_units(study, subject.name(), group.len(), ls)).sum();
    let bar = progress.bar(NAME, total);
    let results: Vec<anyhow::Result<MethodOutputs>> = tasks
        .par_iter()
        .map(|(subject, index, c, group, ls)| {
            let built = subject.build(*index)?;
            let runner = RecordRunner { subject, index: *index, configuration: c, built: &built, group, selected: &selected, inputs, cache, progress: Some(&bar) };
            limit_state(study, &runner, ls)
        })
        .collect();
    bar.finish_and_clear();
    let mut out = FragilityOutputs::default();
    for r in results {
        out.tables.extend(r?);
    }
    out.comparison = fragility_methods::comparison(&out.tables.fragilities);
    out.vulnerability = fragility_methods::vulnerability(&out.tables.fragilities, study);
    Ok(out)
}

/// Every fragility of one limit state of one configuration.
fn limit_state(study: &Study, runner: &RecordRunner<'_>, ls: &LimitState) -> anyhow::Result<MethodOutputs> {
    let mut out = MethodOutputs::default();
    cloud_rows(runner, ls, "all", &mut out);
    for im in ls.cloud_to_ida_ims() {
        cloud_to_ida_of(runner, ls, im, &study.cloud_to_ida, "all", &mut out)?;
        runner.traced();
    }
    if let Some(methods) = study.fragility_methods.as_ref().filter(|m| m.covers(runner.subject.name())) {
        let n = methods.records.map_or(runner.group.len(), |n| n.min(runner.group.len()));
        // no fragility can be fitted on fewer than 2 records (`--wall-records 0` or 1)
        if n >= 2 {
            methods_on_subset(study, runner, ls, methods, n, &mut out)?;
        }
    }
    for r in &mut out.fragilities {
        apply_uncertainty(r, Some(ls));
    }
    Ok(out)
}

/// The `[fragility_methods]` of one limit state on the first `n` records of `runner`.
fn methods_on_subset(study: &Study, runner: &RecordRunner<'_>, ls: &LimitState, methods: &crate::methods::FragilityMethods, n: usize, out: &mut MethodOutputs) -> anyhow::Result<()> {
    let record_set = if n == runner.group.len() { "all".to_owned() } else { format!("first_{n}") };
    let sub = RecordRunner { group: &runner.group[..n], ..*runner };
    if record_set != "all" {
        // like for like: the thesis' methods on the methods' records too
        cloud_rows(&sub, ls, &record_set, out);
        for im in ls.cloud_to_ida_ims() {
            cloud_to_ida_of(&sub, ls, im, &study.cloud_to_ida, &record_set, out)?;
            sub.traced();
        }
    }
    fragility_methods::run_methods(&sub, ls, methods, &record_set, out)
}

/// The critical demand-to-capacity ratio EDP/capacity of a run (eq 7.54).
pub(crate) fn dcr_of(ls: &LimitState, r: &Run) -> f64 {
    r.edps.get(ls.edp.as_str()).copied().unwrap_or(f64::NAN) / ls.capacity
}

/// Plain cloud fragilities of one limit state on the subject's cloud IMs.
fn cloud_rows(runner: &RecordRunner<'_>, ls: &LimitState, record_set: &str, out: &mut MethodOutputs) {
    for (im, unit) in runner.subject.cloud_ims() {
        let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, unit, "cloud", record_set);
        let points: Vec<DemandPoint> = runner.group.iter().map(|g| super::demand_models_stage::cloud_point_dcr(g, dcr_of(ls, g), im)).collect();
        match fit_power_law(&points) {
            Ok(m) => {
                let (median, beta) = m.cloud_fragility_median_beta(1.0);
                r.median = median;
                r.beta = beta;
                r.n_records = m.n as u64;
                r.status = "fitted".to_owned();
            }
            Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
        }
        out.fragilities.push(r);
    }
}

/// Text of a rerun outcome in `ida_points.outcome`, and its DCR (NaN unless completed).
pub(crate) fn outcome_columns(o: &RerunOutcome) -> (&'static str, f64) {
    match o {
        RerunOutcome::Dcr(d) if d.is_finite() && *d >= 0.0 => ("completed", *d),
        RerunOutcome::Dcr(_) => ("invalid_dcr", f64::NAN),
        RerunOutcome::Collapse => ("collapse", f64::NAN),
        RerunOutcome::NotConverged(_) => ("not_converged", f64::NAN),
    }
}

/// A [`Rerun`] over a [`RecordRunner`]: every call is logged (with its outcome, failed or not),
/// errors of the cache or record reading are kept to be returned after the procedure.
struct LoggedRerun<'r, 'a> {
    runner: &'r RecordRunner<'a>,
    ls: &'r LimitState,
    im: &'r str,
    log: Vec<(usize, f64, RerunOutcome, f64)>,
    failure: Option<anyhow::Error>,
}

impl LoggedRerun<'_, '_> {
    fn fail(&mut self, e: anyhow::Error) -> String {
        let message = format!("{e:#}");
        self.failure.get_or_insert(e);
        message
    }
}

impl Rerun for LoggedRerun<'_, '_> {
    fn dcr(&mut self, record: usize, scale: f64) -> RerunOutcome {
        let outcome = match self.runner.run(record, scale) {
            Ok(r) => r.outcome(self.ls),
            Err(e) => RerunOutcome::NotConverged(self.fail(e)),
        };
        let im = self.runner.im_at(record, self.im, scale).unwrap_or(f64::NAN);
        self.log.push((record, scale, outcome.clone(), im));
        outcome
    }
    fn im(&mut self, record: usize, scale: f64) -> Option<f64> {
        if self.im != "t_uni_s" {
            return None;
        }
        // the procedure asks for the IM of a scale it has just run: reuse the logged value
        // (t_uni of a scaled record scans the whole record)
        let logged = self.log.iter().rev().find(|(i, s, ..)| *i == record && s.to_bits() == scale.to_bits()).map(|l| l.3);
        if let Some(v) = logged.filter(|v| v.is_finite()) {
            return Some(v);
        }
        Some(match self.runner.im_at(record, self.im, scale) {
            Ok(v) => v,
            Err(e) => {
                self.fail(e);
                f64::NAN
            }
        })
    }
}

/// `ida_capacities.status` of an exclusion.
fn exclusion_status(reason: &ExclusionReason) -> (String, String) {
    let debug = format!("{reason:?}");
    let detail = match reason {
        ExclusionReason::NotConverged { message } => message.clone(),
        ExclusionReason::InvalidDcr { value } => format!("dcr {value}"),
        ExclusionReason::NonPositiveIm { value } => format!("im {value}"),
        _ => String::new(),
    };
    (format!("excluded_{}", snake(&debug)), detail)
}

/// The cloud-to-IDA fragility of one limit state with IM `im`, its reruns (with the scale-1
/// point of every selected record) and IM(DCR = 1) values.
fn cloud_to_ida_of(runner: &RecordRunner<'_>, ls: &LimitState, im: &str, settings: &CloudToIdaSettings, record_set: &str, out: &mut MethodOutputs) -> anyhow::Result<()> {
    let name = ls.name();
    let model = runner.group.first().map_or("", |r| r.model.as_str());
    let unit = im_unit(model, im);
    let (structure, c) = (runner.subject.name(), runner.configuration);
    let mut frag = row(structure, c, Some(ls), im, unit, "cloud_to_ida", record_set);
    if im == "t_uni_s" && runner.subject.is_wall() {
        anyhow::bail!("cloud-to-IDA on t_uni is available for analytical structures only (`{structure}`)");
    }
    let points: Vec<CloudPoint> = runner
        .group
        .iter()
        .enumerate()
        .filter(|(_, r)| r.status == "completed" && !r.overturned && dcr_of(ls, r) > 0.0 && r.ims.get(im).is_some_and(|x| *x > 0.0))
        .map(|(i, r)| CloudPoint { record: i, im: r.ims[im], dcr: dcr_of(ls, r) })
        .collect();
    let fit = match CloudFit::from_points(&points) {
        Ok(f) => f,
        Err(e) => {
            (frag.status, frag.status_detail) = ("not_fitted".to_owned(), e.to_string());
            out.fragilities.push(frag);
            return Ok(());
        }
    };
    // the selected records' traces are independent: traced in parallel, each with its own log,
    // the logs joined in selection order (the result does not depend on the thread count)
    let mut rerun = LoggedRerun { runner, ls, im, log: Vec::new(), failure: None };
    let result = rockfrag_fragility::cloud_to_ida_with(&points, &fit, settings, |selected| {
        let traced: Vec<_> = selected
            .par_iter()
            .map(|p| {
                let mut own = LoggedRerun { runner, ls, im, log: Vec::new(), failure: None };
                let t = rockfrag_fragility::trace_record(*p, settings, &mut own);
                (t, own)
            })
            .collect();
        traced
            .into_iter()
            .map(|(t, own)| {
                rerun.log.extend(own.log);
                if rerun.failure.is_none() {
                    rerun.failure = own.failure;
                }
                t
            })
            .collect()
    });
    if let Some(e) = rerun.failure {
        return Err(e.context(format!("cloud-to-IDA rerun of `{structure}` / `{c}`")));
    }
    let res = match result {
        Ok(res) => res,
        Err(e) => {
            (frag.status, frag.status_detail) = ("not_fitted".to_owned(), e.to_string());
            out.fragilities.push(frag);
            return Ok(());
        }
    };
    frag.median = res.median.unwrap_or(f64::NAN);
    frag.beta = res.beta.unwrap_or(f64::NAN);
    frag.n_records = res.im_at_dcr1.len() as u64;
    frag.selected = Some(res.selected.len() as u64);
    frag.required = Some(settings.min_records() as u64);
    frag.unconverged = Some(res.unconverged() as u64);
    frag.status = snake(&format!("{:?}", res.status));
    frag.status_detail = match res.status {
        CloudToIdaStatus::Complete => String::new(),
        status => status.advice().unwrap_or_default(),
    };
    out.fragilities.push(frag);
    // every selected record: its scale-1 point, then its reruns in order
    for &record in &res.selected {
        let r = runner.group[record];
        let point = |iteration: u64, phase: &str, scale: f64, outcome: &RerunOutcome, im_value: f64| {
            fragility_methods::point(runner, ls, "cloud_to_ida", record_set, record, iteration, phase, scale, outcome, im, unit, im_value)
        };
        out.points.push(point(0, "cloud", 1.0, &RerunOutcome::Dcr(dcr_of(ls, r)), r.ims[im]));
        let mut iteration = 0;
        for (_, scale, outcome, im_value) in rerun.log.iter().filter(|(i, ..)| *i == record) {
            iteration += 1;
            out.points.push(point(iteration, "rerun", *scale, outcome, *im_value));
        }
        let trace = res.traces.iter().find(|t| t.record == record);
        let mut cap = IdaCapacityRow {
            structure: structure.to_owned(),
            configuration: c.to_owned(),
            limit_state: name.clone(),
            method: "cloud_to_ida".to_owned(),
            im_name: im.to_owned(),
            im_unit: unit.to_owned(),
            record_set: record_set.to_owned(),
            record_id: r.record_id.clone(),
            im_at_dcr1: f64::NAN,
            scale_at_dcr1: trace.and_then(|t| t.estimate_scale).unwrap_or(f64::NAN),
            reruns: iteration,
            residual: trace.map_or(f64::NAN, |t| t.final_abs_ln_dcr),
            status: String::new(),
            status_detail: String::new(),
        };
        if let Some(&(_, x)) = res.im_at_dcr1.iter().find(|(i, _)| *i == record) {
            cap.im_at_dcr1 = x;
            cap.status = if trace.is_none_or(|t| t.converged) { "converged" } else { "not_within_tolerance" }.to_owned();
        } else if let Some(e) = res.excluded.iter().find(|e| e.record == record) {
            (cap.status, cap.status_detail) = exclusion_status(&e.reason);
        }
        out.capacities.push(cap);
    }
    Ok(())
}
