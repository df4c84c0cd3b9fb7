//! The fragility methods beyond the thesis' cloud and cloud-to-IDA, run on the structures of
//! `[fragility_methods]` (issue 11), all on the same records:
//!
//! * **censored cloud** — the power-law demand model fitted by maximum likelihood with collapsed,
//!   overturned and non-converged runs right-censored at DCR = 1 (they are known to exceed the
//!   limit state) instead of excluded, and optionally every run above `censoring_dcr` censored
//!   there and runs below `lower_dcr` dropped (Jalayer et al. 2017; oq-vmtk's
//!   `do_cloud_analysis`); fragility median (1/a)^(1/b), β/b with β·√(N/(N − 2)) (the
//!   least-squares β of eq 7.52 when nothing is censored);
//! * **GLM** probit and logit on ln IM of the cloud's binary outcomes (DCR ≥ 1 or collapse; a
//!   non-converged run is left out);
//! * **MSA** — every record scaled to each stripe of the IM's ladder, binomial maximum
//!   likelihood (Baker 2015), with the empirical exceedance fraction per stripe; MSA needs an
//!   amplitude-proportional IM (not t_uni);
//! * **IDA** — each record traced by hunt-and-fill (Vamvatsikos & Cornell 2004) up the ladder of
//!   the limit state's first proportional IM (PGA for a t_uni-only limit state) to its cap, the
//!   capacity at the first crossing of DCR = 1; the lognormal of the capacities by moments
//!   (N − 1) or, when some records reached the cap without crossing, by censored maximum
//!   likelihood. For t_uni the capacity is the t_uni of the record scaled to the capacity scale.
//!
//! Every scaled run goes through [`RecordRunner::run`], so a record at a scale already run by
//! another method (the IDA hunt climbs the MSA stripes exactly) comes from the cache.
use super::fragilities_stage::{dcr_of, im_unit, mle_status, outcome_columns, row, snake};
use super::rerun_subject::RecordRunner;
use super::LimitState;
use crate::methods::{FragilityMethods, IntensityLadder};
use crate::study::Study;
use rayon::prelude::*;
use rockfrag_fragility::{FragilityFit, HuntFillSettings, IdaStatus, Link, MleSettings, RerunOutcome, Stripe};
use rockfrag_outputs::tables::fragilities::FragilityRow;
use rockfrag_outputs::tables::fragility_comparison::ComparisonRow;
use rockfrag_outputs::tables::ida_capacities::IdaCapacityRow;
use rockfrag_outputs::tables::ida_points::IdaPointRow;
use rockfrag_outputs::tables::msa_stripes::MsaStripeRow;
use rockfrag_outputs::tables::vulnerability::VulnerabilityRow;

/// The rows one limit-state task adds to the stage's tables.
#[derive(Debug, Default)]
pub struct MethodOutputs {
    /// Fragility rows.
    pub fragilities: Vec<FragilityRow>,
    /// IDA-curve points of reruns.
    pub points: Vec<IdaPointRow>,
    /// IM(DCR = 1) per record.
    pub capacities: Vec<IdaCapacityRow>,
    /// MSA stripes.
    pub stripes: Vec<MsaStripeRow>,
}

impl MethodOutputs {
    /// Append another task's rows.
    pub fn extend(&mut self, other: MethodOutputs) {
        self.fragilities.extend(other.fragilities);
        self.points.extend(other.points);
        self.capacities.extend(other.capacities);
        self.stripes.extend(other.stripes);
    }
}

/// Methods listed in the comparison, in table order.
pub const COMPARED: [&str; 7] = ["cloud", "censored_cloud", "cloud_to_ida", "msa", "glm_probit", "glm_logit", "ida"];

/// The progress units of one structure × configuration × limit state whose configuration has
/// `records` runs at scale 1: one per cloud-to-IDA fit (on all records, and on the methods'
/// records when they are fewer), one per MSA stripe × record, one per IDA record trace — what
/// `limit_state` counts with [`RecordRunner::traced`].
pub(crate) fn trace_units(study: &Study, structure: &str, records: usize, ls: &LimitState) -> usize {
    let ims = ls.cloud_to_ida_ims();
    let mut units = ims.len();
    let Some(methods) = study.fragility_methods.as_ref().filter(|m| m.covers(structure)) else { return units };
    let n = methods.records.map_or(records, |n| n.min(records));
    if n < 2 {
        return units;
    }
    if n != records {
        units += ims.len();
    }
    for im in &ims {
        units += methods.ladders.get(*im).map_or(0, |l| l.stripes().len() * n);
    }
    if methods.ladders.contains_key(hunt_im(&ims, methods)) {
        units += n;
    }
    units
}

/// Run censored cloud, GLM, MSA and IDA for one limit state on `runner`'s records.
pub(crate) fn run_methods(runner: &RecordRunner<'_>, ls: &LimitState, methods: &FragilityMethods, record_set: &str, out: &mut MethodOutputs) -> anyhow::Result<()> {
    let model = runner.group.first().map_or("", |r| r.model.as_str());
    let ims = ls.cloud_to_ida_ims();
    for &im in &ims {
        let unit = im_unit(model, im);
        out.fragilities.push(censored_cloud(runner, ls, im, unit, methods, record_set));
        for link in [Link::Probit, Link::Logit] {
            out.fragilities.push(glm(runner, ls, im, unit, link, record_set));
        }
        msa(runner, ls, im, unit, methods, record_set, out)?;
    }
    ida(runner, ls, &ims, methods, record_set, out)
}

fn censored_cloud(runner: &RecordRunner<'_>, ls: &LimitState, im: &str, unit: &str, methods: &FragilityMethods, record_set: &str) -> FragilityRow {
    use rockfrag_cloud::{fit_power_law_censored, CensoredPoint, CensoredSettings};
    let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, unit, "censored_cloud", record_set);
    let mut points = Vec::new();
    for g in runner.group {
        let x = g.ims.get(im).copied().unwrap_or(f64::NAN);
        if !(x.is_finite() && x > 0.0) {
            continue;
        }
        let failed = g.overturned || g.status != "completed";
        let d = dcr_of(ls, g);
        if failed {
            points.push(CensoredPoint { im: x, edp: 1.0, censored: true });
        } else if d > 0.0 && d.is_finite() {
            match methods.censoring_dcr {
                Some(c) if d >= c => points.push(CensoredPoint { im: x, edp: c, censored: true }),
                _ => points.push(CensoredPoint { im: x, edp: d, censored: false }),
            }
        }
    }
    let settings = match CensoredSettings::new(None, methods.lower_dcr, 200, 1e-10) {
        Ok(s) => s,
        Err(e) => {
            (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string());
            return r;
        }
    };
    match fit_power_law_censored(&points, &settings) {
        Ok(m) => {
            // β with the N − 2 correction (`beta_unbiased`), so that with nothing censored the
            // censored cloud is exactly the cloud fragility (like for like in the comparison)
            let (median, _) = m.fragility_median_beta(1.0);
            r.median = median;
            r.beta = m.beta_unbiased / m.b.abs();
            r.n_records = m.n as u64;
            r.n_censored = m.n_censored as u64;
            let debug = format!("{:?}", m.status);
            r.status = snake(&debug);
            r.status_detail = debug.find('(').map_or(String::new(), |i| debug[i + 1..].trim_end_matches(')').to_owned());
        }
        Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
    }
    r
}

/// The binary outcome of a scale-1 run: `Some(exceeded)`, `None` for a non-converged run.
fn exceeded(ls: &LimitState, g: &super::demand_models_stage::Run) -> Option<bool> {
    if g.overturned {
        Some(true)
    } else if g.status != "completed" {
        None
    } else {
        Some(dcr_of(ls, g) >= 1.0)
    }
}

fn glm(runner: &RecordRunner<'_>, ls: &LimitState, im: &str, unit: &str, link: Link, record_set: &str) -> FragilityRow {
    let method = match link {
        Link::Probit => "glm_probit",
        _ => "glm_logit",
    };
    let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, unit, method, record_set);
    let data: Vec<Stripe> = runner
        .group
        .iter()
        .filter_map(|g| {
            let x = g.ims.get(im).copied().filter(|x| x.is_finite() && *x > 0.0)?;
            let z = exceeded(ls, g)?;
            Some(Stripe { im: x, trials: 1, exceedances: u32::from(z) })
        })
        .collect();
    r.n_records = data.len() as u64;
    match rockfrag_fragility::fit_glm(&data, link, &rockfrag_fragility::GlmSettings::default()) {
        Ok(fit) => {
            r.median = fit.median.unwrap_or(f64::NAN);
            r.beta = fit.beta.unwrap_or(f64::NAN);
            let debug = format!("{:?}", fit.status);
            r.status = snake(&debug);
            r.status_detail = debug.find('(').map_or(String::new(), |i| snake(&debug[i + 1..]));
        }
        Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
    }
    r
}

/// The point row of a run of record `i` (`ida_points.parquet`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn point(runner: &RecordRunner<'_>, ls: &LimitState, method: &str, record_set: &str, i: usize, iteration: u64, phase: &str, scale: f64, outcome: &RerunOutcome, im: &str, unit: &str, im_value: f64) -> IdaPointRow {
    let (text, dcr) = outcome_columns(outcome);
    IdaPointRow {
        structure: runner.subject.name().to_owned(),
        configuration: runner.configuration.to_owned(),
        limit_state: ls.name(),
        method: method.to_owned(),
        record_set: record_set.to_owned(),
        record_id: runner.group[i].record_id.clone(),
        iteration,
        phase: phase.to_owned(),
        scale_factor: scale,
        im_name: im.to_owned(),
        im_unit: unit.to_owned(),
        im_value,
        dcr,
        outcome: text.to_owned(),
    }
}

/// Run record `i` at `scale` for limit state `ls`.
fn outcome_at(runner: &RecordRunner<'_>, ls: &LimitState, i: usize, scale: f64) -> anyhow::Result<RerunOutcome> {
    Ok(runner.run(i, scale)?.outcome(ls))
}

fn msa(runner: &RecordRunner<'_>, ls: &LimitState, im: &str, unit: &str, methods: &FragilityMethods, record_set: &str, out: &mut MethodOutputs) -> anyhow::Result<()> {
    let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, unit, "msa", record_set);
    let Some(ladder) = methods.ladders.get(im) else {
        r.status = "not_applicable".to_owned();
        r.status_detail = if im == "t_uni_s" {
            "MSA needs stripes at fixed IM levels of an amplitude-proportional IM; t_uni is not proportional to the scale".to_owned()
        } else {
            format!("no ladder for `{im}` in [fragility_methods.ladders]")
        };
        out.fragilities.push(r);
        return Ok(());
    };
    let levels = ladder.stripes();
    let n = runner.group.len();
    let jobs: Vec<(usize, usize)> = (0..levels.len()).flat_map(|k| (0..n).map(move |i| (k, i))).collect();
    let results: Vec<anyhow::Result<Option<RerunOutcome>>> = jobs
        .par_iter()
        .map(|&(k, i)| {
            let im1 = runner.group[i].ims.get(im).copied().unwrap_or(f64::NAN);
            if !(im1.is_finite() && im1 > 0.0) {
                runner.traced();
                return Ok(None);
            }
            let outcome = outcome_at(runner, ls, i, levels[k] / im1).map(Some);
            runner.traced();
            outcome
        })
        .collect();
    let mut stripes: Vec<(Stripe, u64, u64)> = levels.iter().map(|&x| (Stripe { im: x, trials: 0, exceedances: 0 }, 0, 0)).collect();
    for (&(k, i), result) in jobs.iter().zip(results) {
        let Some(outcome) = result? else { continue };
        let im1 = runner.group[i].ims[im];
        out.points.push(point(runner, ls, "msa", record_set, i, k as u64 + 1, "stripe", levels[k] / im1, &outcome, im, unit, levels[k]));
        let (stripe, collapses, not_converged) = &mut stripes[k];
        match outcome {
            // DCR = 0 (no uplift, no demand) is a trial below the limit state
            RerunOutcome::Dcr(d) if d.is_finite() && d >= 0.0 => {
                stripe.trials += 1;
                stripe.exceedances += u32::from(d >= 1.0);
            }
            RerunOutcome::Collapse => {
                stripe.trials += 1;
                stripe.exceedances += 1;
                *collapses += 1;
            }
            _ => *not_converged += 1,
        }
    }
    let data: Vec<Stripe> = stripes.iter().map(|s| s.0).filter(|s| s.trials > 0).collect();
    let fit = rockfrag_fragility::fit_msa(&data, &MleSettings::default());
    let fitted = |x: f64| fit.as_ref().ok().and_then(|f| f.probability(x)).unwrap_or(f64::NAN);
    let empirical = rockfrag_fragility::empirical_exceedance(&data);
    for (s, collapses, not_converged) in &stripes {
        let e = empirical.iter().find(|e| e.im == s.im);
        out.stripes.push(MsaStripeRow {
            structure: runner.subject.name().to_owned(),
            configuration: runner.configuration.to_owned(),
            limit_state: ls.name(),
            im_name: im.to_owned(),
            im_unit: unit.to_owned(),
            im_value: s.im,
            trials: u64::from(s.trials),
            exceedances: u64::from(s.exceedances),
            collapses: *collapses,
            not_converged: *not_converged,
            fraction: e.map_or(f64::NAN, |e| e.fraction),
            standard_error: e.map_or(f64::NAN, |e| e.standard_error),
            fitted_probability: fitted(s.im),
        });
    }
    r.n_records = n as u64;
    match fit {
        Ok(f) => fill_mle(&mut r, &f),
        Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
    }
    out.fragilities.push(r);
    Ok(())
}

fn fill_mle(r: &mut FragilityRow, f: &FragilityFit) {
    r.median = f.median.unwrap_or(f64::NAN);
    r.beta = f.beta.unwrap_or(f64::NAN);
    (r.status, r.status_detail) = mle_status(&f.status);
}

/// The DCR a run without any demand (DCR = 0: no uplift) enters the IDA trace with: the trace
/// interpolates in ln DCR, and such a run is below every limit state. Within the final bracket
/// (5 % wide by default) the interpolated capacity then sits near the bracket's upper end.
pub const NO_DEMAND_DCR: f64 = 1e-12;

/// The IM whose ladder the IDA of a limit state climbs: its first amplitude-proportional IM with
/// a ladder, else `pga_g`.
fn hunt_im<'a>(ims: &[&'a str], methods: &FragilityMethods) -> &'a str {
    ims.iter().copied().find(|im| methods.ladders.contains_key(*im)).unwrap_or("pga_g")
}

/// Record `i`'s hunt-and-fill settings on `ladder` (IM levels / the record's IM at scale 1).
fn hunt_settings(ladder: &IntensityLadder, im1: f64, methods: &FragilityMethods) -> Result<HuntFillSettings, rockfrag_fragility::FragilityError> {
    HuntFillSettings::new(ladder.first / im1, ladder.step / im1, ladder.increment / im1, methods.ida.max_runs, ladder.cap / im1, methods.ida.tolerance)
}

/// One record's IDA trace.
struct RecordTrace {
    record: usize,
    trace: Option<rockfrag_fragility::IdaTrace>,
    error: Option<String>,
}

fn ida(runner: &RecordRunner<'_>, ls: &LimitState, ims: &[&str], methods: &FragilityMethods, record_set: &str, out: &mut MethodOutputs) -> anyhow::Result<()> {
    let model = runner.group.first().map_or("", |r| r.model.as_str());
    let hunt = hunt_im(ims, methods);
    let Some(ladder) = methods.ladders.get(hunt) else {
        for &im in ims {
            let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, im_unit(model, im), "ida", record_set);
            r.status = "not_applicable".to_owned();
            r.status_detail = format!("no ladder for `{hunt}` in [fragility_methods.ladders]");
            out.fragilities.push(r);
        }
        return Ok(());
    };
    let failure = std::sync::Mutex::new(None::<anyhow::Error>);
    // one record's trace (progress: one unit, whatever its outcome)
    let trace_record = |i: usize| -> RecordTrace {
        let im1 = runner.group[i].ims.get(hunt).copied().unwrap_or(f64::NAN);
        if !(im1.is_finite() && im1 > 0.0) {
            return RecordTrace { record: i, trace: None, error: Some(format!("{hunt} of the record is {im1}")) };
        }
        let settings = match hunt_settings(ladder, im1, methods) {
            Ok(s) => s,
            Err(e) => return RecordTrace { record: i, trace: None, error: Some(e.to_string()) },
        };
        // the ladder's exact scales, so that the hunt reuses the MSA stripes' cached runs
        let ladder_scales: Vec<f64> = (0..).map(|k| ladder.level(k)).take_while(|x| *x <= ladder.cap * (1.0 + 1e-12)).map(|x| x / im1).collect();
        let snap = |s: f64| ladder_scales.iter().copied().find(|l| ((l - s) / l).abs() < 1e-9).unwrap_or(s);
        let trace = rockfrag_fragility::trace_ida(&settings, |s| match outcome_at(runner, ls, i, snap(s)) {
            // no demand at all (a rocking wall that does not uplift): below the limit
            // state; the trace works in ln DCR, so it enters as NO_DEMAND_DCR
            Ok(RerunOutcome::Dcr(d)) if d == 0.0 => RerunOutcome::Dcr(NO_DEMAND_DCR),
            Ok(o) => o,
            Err(e) => {
                let message = format!("{e:#}");
                if let Ok(mut f) = failure.lock() {
                    f.get_or_insert(e);
                }
                RerunOutcome::NotConverged(message)
            }
        });
        RecordTrace { record: i, trace: Some(trace), error: None }
    };
    let traces: Vec<RecordTrace> = (0..runner.group.len())
        .into_par_iter()
        .map(|i| {
            let t = trace_record(i);
            runner.traced();
            t
        })
        .collect();
    if let Some(e) = failure.into_inner().ok().flatten() {
        return Err(e.context(format!("IDA run of `{}` / `{}`", runner.subject.name(), runner.configuration)));
    }
    for &im in ims {
        let unit = im_unit(model, im);
        let mut r = row(runner.subject.name(), runner.configuration, Some(ls), im, unit, "ida", record_set);
        let (mut values, mut censored) = (Vec::new(), Vec::new());
        let (mut failed, mut unconverged) = (0u64, 0u64);
        for t in &traces {
            let i = t.record;
            let mut cap = IdaCapacityRow {
                structure: runner.subject.name().to_owned(),
                configuration: runner.configuration.to_owned(),
                limit_state: ls.name(),
                method: "ida".to_owned(),
                im_name: im.to_owned(),
                im_unit: unit.to_owned(),
                record_set: record_set.to_owned(),
                record_id: runner.group[i].record_id.clone(),
                im_at_dcr1: f64::NAN,
                scale_at_dcr1: f64::NAN,
                reruns: 0,
                residual: f64::NAN,
                status: String::new(),
                status_detail: String::new(),
            };
            let Some(trace) = &t.trace else {
                cap.status = "excluded_no_trace".to_owned();
                cap.status_detail = t.error.clone().unwrap_or_default();
                out.capacities.push(cap);
                failed += 1;
                continue;
            };
            let g = runner.group[i];
            out.points.push(point(runner, ls, "ida", record_set, i, 0, "cloud", 1.0, &RerunOutcome::Dcr(dcr_of(ls, g)), im, unit, g.ims.get(im).copied().unwrap_or(f64::NAN)));
            for (k, run) in trace.runs.iter().enumerate() {
                let phase = snake(&format!("{:?}", run.phase));
                let value = runner.im_at(i, im, run.scale).unwrap_or(f64::NAN);
                out.points.push(point(runner, ls, "ida", record_set, i, k as u64 + 1, &phase, run.scale, &run.outcome, im, unit, value));
            }
            cap.reruns = trace.runs.len() as u64;
            match (&trace.status, trace.capacity_scale) {
                (IdaStatus::CapReached, _) => {
                    let cap_scale = ladder.cap / g.ims[hunt];
                    cap.im_at_dcr1 = runner.im_at(i, im, cap_scale).unwrap_or(f64::NAN);
                    cap.scale_at_dcr1 = cap_scale;
                    cap.status = "censored_at_cap".to_owned();
                    cap.status_detail = format!("no crossing of DCR = 1 up to {hunt} = {}", ladder.cap);
                    values.push(cap.im_at_dcr1);
                    censored.push(true);
                }
                (status, Some(s)) => {
                    cap.scale_at_dcr1 = s;
                    cap.im_at_dcr1 = runner.im_at(i, im, s).unwrap_or(f64::NAN);
                    cap.residual = bracket_width(trace, s);
                    cap.status = if matches!(status, IdaStatus::Bracketed) { "converged" } else { "not_within_tolerance" }.to_owned();
                    unconverged += u64::from(!matches!(status, IdaStatus::Bracketed));
                    cap.status_detail = if matches!(status, IdaStatus::Bracketed) { String::new() } else { snake(&format!("{status:?}")) };
                    if cap.im_at_dcr1.is_finite() && cap.im_at_dcr1 > 0.0 {
                        values.push(cap.im_at_dcr1);
                        censored.push(false);
                    } else {
                        failed += 1;
                    }
                }
                (status, None) => {
                    cap.status = "excluded_failed".to_owned();
                    cap.status_detail = format!("{status:?}");
                    failed += 1;
                }
            }
            out.capacities.push(cap);
        }
        r.n_records = values.len() as u64;
        r.n_censored = censored.iter().filter(|c| **c).count() as u64;
        r.unconverged = Some(unconverged);
        fit_capacities(&mut r, &values, &censored);
        if failed > 0 {
            r.status_detail = format!("{failed} record(s) without a capacity (see ida_capacities)");
        }
        out.fragilities.push(r);
    }
    Ok(())
}

/// Relative width of the bracket around capacity scale `s`: the nearest runs below and above.
fn bracket_width(trace: &rockfrag_fragility::IdaTrace, s: f64) -> f64 {
    let below = trace.runs.iter().filter(|r| r.scale <= s).map(|r| r.scale).fold(f64::NAN, f64::max);
    let above = trace.runs.iter().filter(|r| r.scale > s).map(|r| r.scale).fold(f64::NAN, f64::min);
    (above - below) / below
}

/// The IDA fragility of the capacities: moments (mean ln, N − 1) without censoring, censored
/// maximum likelihood with it.
fn fit_capacities(r: &mut FragilityRow, values: &[f64], censored: &[bool]) {
    if values.len() < 2 {
        r.status = "too_few_estimates".to_owned();
        return;
    }
    if censored.iter().any(|c| *c) {
        match rockfrag_fragility::fit_lognormal_censored(values, censored, &MleSettings::default()) {
            Ok(f) => {
                fill_mle(r, &f);
                r.status_detail = format!("censored maximum likelihood ({} at the cap)", r.n_censored);
            }
            Err(e) => (r.status, r.status_detail) = ("not_fitted".to_owned(), e.to_string()),
        }
        return;
    }
    let ln: Vec<f64> = values.iter().map(|v| v.ln()).collect();
    let n = ln.len() as f64;
    let mean = ln.iter().sum::<f64>() / n;
    let var = ln.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    r.median = mean.exp();
    r.beta = var.sqrt();
    r.status = "complete".to_owned();
}

/// Every method's median and β beside IDA's, for each (structure, configuration, limit state,
/// IM, record set) that has an IDA fragility.
pub fn comparison(rows: &[FragilityRow]) -> Vec<ComparisonRow> {
    let mut out = Vec::new();
    for ida in rows.iter().filter(|r| r.method == "ida") {
        let same = |r: &&FragilityRow| r.structure == ida.structure && r.configuration == ida.configuration && r.limit_state == ida.limit_state && r.im_name == ida.im_name && r.record_set == ida.record_set;
        for method in COMPARED {
            let Some(r) = rows.iter().filter(same).find(|r| r.method == method) else { continue };
            out.push(ComparisonRow {
                structure: r.structure.clone(),
                configuration: r.configuration.clone(),
                limit_state: r.limit_state.clone(),
                im_name: r.im_name.clone(),
                im_unit: r.im_unit.clone(),
                method: method.to_owned(),
                record_set: r.record_set.clone(),
                median: r.median,
                beta: r.beta,
                n_records: r.n_records,
                median_over_ida: r.median / ida.median,
                beta_minus_ida: r.beta - ida.beta,
                status: r.status.clone(),
            });
        }
    }
    out
}

/// The vulnerability functions of the study's `[[vulnerability]]` consequence models, from the
/// fragilities with β_total (and the rotated median): one table row per configuration × IM
/// level; NaN where a damage state has no finite fragility.
pub fn vulnerability(rows: &[FragilityRow], study: &Study) -> Vec<VulnerabilityRow> {
    let mut out = Vec::new();
    for v in &study.vulnerability {
        let mut configurations: Vec<&str> = Vec::new();
        for r in rows.iter().filter(|r| r.structure == v.structure && r.im_name == v.im && r.method == v.method) {
            if !configurations.contains(&r.configuration.as_str()) {
                configurations.push(&r.configuration);
            }
        }
        for c in configurations {
            let states = v.damage_states(|ls| {
                let matches = |r: &&FragilityRow| r.structure == v.structure && r.configuration == c && r.limit_state == ls && r.im_name == v.im && r.method == v.method;
                let r = rows.iter().filter(matches).find(|r| r.record_set == "all").or_else(|| rows.iter().find(matches))?;
                Some((r.median_total, r.beta_total))
            });
            let unit = rows.iter().find(|r| r.structure == v.structure && r.im_name == v.im).map_or("", |r| r.im_unit.as_str());
            for x in v.im_levels.levels() {
                let loss = states.as_ref().and_then(|s| rockfrag_fragility::mean_loss_ratio(s, x).ok()).unwrap_or(f64::NAN);
                out.push(VulnerabilityRow {
                    structure: v.structure.clone(),
                    configuration: c.to_owned(),
                    method: v.method.clone(),
                    im_name: v.im.clone(),
                    im_unit: unit.to_owned(),
                    im_value: x,
                    mean_loss_ratio: loss,
                });
            }
        }
    }
    out
}
