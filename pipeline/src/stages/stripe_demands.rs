//! `stripe_demands.parquet`: the demands of the `[fragility_methods]` structures' records scaled
//! to fixed IM levels (issue 15), so that a loss assessment gets demand samples *at an
//! intensity* instead of the unscaled records:
//!
//! * **MSA stripes** — the stripes of each ladder IM of the structure's limit states
//!   (`[fragility_methods.ladders]`, level k = first + k·step + k(k−1)/2·increment): exactly the
//!   runs the multiple-stripe analysis made (same scale bits, so they come from the rerun cache —
//!   no new model runs);
//! * **return periods** — with a `[hazard]` curve on an amplitude-proportional IM, each study
//!   return period T (`[hazard] return_periods`) at the IM level with λ(IM) = 1/T on the curve's
//!   piecewise log-log interpolation ([`rockfrag_cloud::HazardCurve::im_at_mafe`], no
//!   extrapolation: a T outside the curve's MAFE range has no rows), every record scaled to that
//!   level and *rerun* through the model ([`RecordRunner::run`], cached like every rerun) — a
//!   single-stripe analysis at the hazard level, not an interpolation between stripes (the
//!   demand distribution at an IM is not a power law of the stripes' samples record by record
//!   once the response is nonlinear).
//!
//! Records: the methods' records (`[fragility_methods] records`, `record_set`), each scaled by
//! level / its IM at scale 1 (records without a positive IM are skipped, as in MSA).
//! Every run has a row per storey, failed and overturned ones too (with their status): the
//! export decides what to keep.
use super::demand_models_stage::{groups, Run};
use super::fragilities_stage::im_unit;
use super::rerun_subject::{RecordRunner, Rerun, Subject};
use crate::cache::Cache;
use crate::inputs::InputFile;
use crate::plan::{RecordsPlan, SelectedRecord};
use crate::study::Study;
use rayon::prelude::*;
use rockfrag_outputs::tables::stripe_demands::StripeDemandRow;
use std::collections::HashMap;

/// One IM level the records are scaled to.
#[derive(Debug, Clone, PartialEq)]
struct Level {
    kind: &'static str,
    im: String,
    value: f64,
    return_period_yr: f64,
    mafe: f64,
}

/// The IM levels of a subject: its MSA stripes, then the study's return periods.
fn levels(study: &Study, subject: &Subject<'_>, methods: &crate::methods::FragilityMethods) -> anyhow::Result<Vec<Level>> {
    let mut ims: Vec<&str> = Vec::new();
    for ls in subject.limit_states() {
        for im in ls.cloud_to_ida_ims() {
            if methods.ladders.contains_key(im) && !ims.contains(&im) {
                ims.push(im);
            }
        }
    }
    let mut out = Vec::new();
    for im in ims {
        for value in methods.ladders[im].stripes() {
            out.push(Level { kind: "msa_stripe", im: im.to_owned(), value, return_period_yr: f64::NAN, mafe: f64::NAN });
        }
    }
    if let Some(h) = study.hazard.as_ref().filter(|h| crate::methods::LADDER_IMS.contains(&h.im.as_str())) {
        let curve = rockfrag_cloud::HazardCurve::new(h.im_levels.clone(), h.mafe.clone())?;
        for &t in &h.return_periods_yr {
            if let Some(value) = curve.im_at_mafe(1.0 / t) {
                out.push(Level { kind: "return_period", im: h.im.clone(), value, return_period_yr: t, mafe: 1.0 / t });
            }
        }
    }
    Ok(out)
}

/// The storey rows of one run of record `i` at `level`.
fn rows_of(runner: &RecordRunner<'_>, record_set: &str, level: &Level, i: usize, scale: f64, run: &Rerun) -> Vec<StripeDemandRow> {
    let g = runner.group[i];
    let pga = scale * g.ims.get("pga_g").copied().unwrap_or(f64::NAN);
    let base = |model: &str, status: &str, detail: &Option<String>| StripeDemandRow {
        structure: runner.subject.name().to_owned(),
        configuration: runner.configuration.to_owned(),
        model: model.to_owned(),
        level_kind: level.kind.to_owned(),
        return_period_yr: level.return_period_yr,
        mafe_per_yr: level.mafe,
        im_name: level.im.clone(),
        im_unit: im_unit(&g.model, &level.im).to_owned(),
        im_value: level.value,
        record_set: record_set.to_owned(),
        record_id: g.record_id.clone(),
        scale_factor: scale,
        status: status.to_owned(),
        status_detail: detail.clone().unwrap_or_default(),
        overturned: false,
        n_storeys: 1,
        storey: 1,
        interstorey_drift: f64::NAN,
        floor_acceleration_g: f64::NAN,
        peak_roof_drift: f64::NAN,
        peak_base_rotation_rad: f64::NAN,
        pga_g: pga,
        sa_t1_g: f64::NAN,
        t1_s: f64::NAN,
    };
    match run {
        Rerun::Analytical(r) => vec![StripeDemandRow {
            overturned: r.overturned,
            interstorey_drift: r.peak_rotation_rad,
            floor_acceleration_g: r.half_diagonal_m * r.peak_angular_acceleration_rad_s2 / rockfrag_outputs::STANDARD_GRAVITY,
            peak_base_rotation_rad: r.peak_rotation_rad,
            ..base(&r.model, &r.status, &r.status_detail)
        }],
        Rerun::Wall(r) => {
            let n = r.n_storeys.max(1);
            (1..=n)
                .map(|k| {
                    let storey = r.storeys.get(k as usize - 1);
                    StripeDemandRow {
                        n_storeys: n,
                        storey: k,
                        interstorey_drift: storey.map_or(f64::NAN, |s| s[0]),
                        floor_acceleration_g: storey.map_or(f64::NAN, |s| s[1]),
                        peak_roof_drift: r.peak_roof_drift,
                        peak_base_rotation_rad: r.peak_base_rotation_rad,
                        sa_t1_g: r.sa_t1_g,
                        t1_s: r.t1_s,
                        ..base("fibre_wall", &r.status, &r.status_detail)
                    }
                })
                .collect()
        }
        // a sharded wave's run owned by another process: its rows come with the wave that has it
        Rerun::LeftToOtherShard => Vec::new(),
    }
}

/// Every `stripe_demands` row of the study, in structure, configuration, level, record and
/// storey order (independent of the thread count).
pub fn stripe_demands(study: &Study, runs: &[Run], records: &RecordsPlan, inputs: &[InputFile], cache: &Cache) -> anyhow::Result<Vec<StripeDemandRow>> {
    let Some(methods) = study.fragility_methods.as_ref() else { return Ok(Vec::new()) };
    let selected: HashMap<&str, &SelectedRecord> = records.selected.iter().map(|s| (s.record_id.as_str(), s)).collect();
    let mut subjects = Vec::new();
    for structure in study.structures.iter().filter(|s| !s.limit_states.is_empty() && methods.covers(&s.name)) {
        subjects.push(Subject::analytical(structure)?);
    }
    for wall in study.walls.iter().filter(|w| !w.limit_states.is_empty() && methods.covers(&w.name)) {
        subjects.push(Subject::wall(wall));
    }
    let grouped = groups(runs);
    let mut out = Vec::new();
    for subject in &subjects {
        let levels = levels(study, subject, methods)?;
        if levels.is_empty() {
            continue;
        }
        for (index, c) in subject.configurations().iter().enumerate() {
            let Some((_, group)) = grouped.iter().find(|((s, k), _)| s == subject.name() && k == c) else {
                continue;
            };
            let group: Vec<&Run> = group.iter().copied().filter(|r| selected.contains_key(r.record_id.as_str())).collect();
            // the methods' records, as in `fragilities_stage::methods_on_subset`
            let n = methods.records.map_or(group.len(), |n| n.min(group.len()));
            if n < 2 {
                continue;
            }
            let record_set = if n == group.len() { "all".to_owned() } else { format!("first_{n}") };
            let built = subject.build(index)?;
            let runner = RecordRunner { subject, index, configuration: c, built: &built, group: &group[..n], selected: &selected, inputs, cache, progress: None };
            let jobs: Vec<(usize, usize)> = (0..levels.len()).flat_map(|k| (0..n).map(move |i| (k, i))).collect();
            let rows: Vec<anyhow::Result<Vec<StripeDemandRow>>> = jobs
                .par_iter()
                .map(|&(k, i)| {
                    let level = &levels[k];
                    let im1 = runner.group[i].ims.get(level.im.as_str()).copied().unwrap_or(f64::NAN);
                    if !(im1.is_finite() && im1 > 0.0) {
                        return Ok(Vec::new());
                    }
                    // the scale exactly as MSA computes it, so a stripe's run is MSA's cached run
                    let scale = level.value / im1;
                    let run = runner.run(i, scale)?;
                    Ok(rows_of(&runner, &record_set, level, i, scale, &run))
                })
                .collect();
            for r in rows {
                out.extend(r.map_err(|e| e.context(format!("stripe demands of `{}` / `{c}`", subject.name())))?);
            }
        }
    }
    Ok(out)
}
