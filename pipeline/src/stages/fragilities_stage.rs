//! The `fragilities` stage: lognormal fragility functions from the analytical runs.
//!
//! * **Overturning** of blocks by maximum likelihood (thesis eq 3.39) on binary outcomes with the
//!   IM p·PGV/(g·tanα) (thesis §3.7.3).
//! * **Cloud** fragilities P(DCR > 1 | IM) of each study limit state (DCR = EDP/capacity) from the
//!   power-law fit of DCR on t_uni and on PGA: median = (1/a)^(1/b), β/b.
//! * **Cloud-to-IDA** (Miano et al. 2018, thesis §7.9.3, eq 7.54) of each limit state with PGA:
//!   records selected around IM(DCR = 1) are *rerun* through the model at scale 1/DCR, then at
//!   interpolated scales, every rerun cached like any other model run; a lognormal is fitted to
//!   the IM(DCR = 1) values. The procedure interpolates IM = scale × IM(scale 1), which holds for
//!   amplitude-proportional IMs (PGA, PGV, Sa) but not for t_uni, hence PGA (the thesis also
//!   derives its Ch. 7 cloud-to-IDA fragilities with Sa(T1) and PGA for this reason).
use super::demand_models_stage::{groups, Run};
use super::{run_one, solver_settings, ResponsesStage, Structure};
use crate::cache::Cache;
use crate::hash::stage_key;
use crate::inputs::InputFile;
use crate::plan::RecordsPlan;
use crate::stages::PerRecordStage;
use rockfrag_cloud::{fit_power_law, CloudPoint as DemandPoint};
use rockfrag_fragility::{cloud_to_ida, CloudFit, CloudPoint, CloudToIdaSettings, MleSettings, RerunOutcome};
use rockfrag_outputs::tables::fragilities::FragilityRow;
use rockfrag_outputs::tables::ida_points::IdaPointRow;
use rockfrag_outputs::tables::responses::ResponseRow;
use std::collections::HashMap;

/// Stage name.
pub const NAME: &str = "fragilities";
/// Code version.
pub const VERSION: u32 = 1;

fn row(structure: &str, configuration: &str, limit_state: &str, im: &str, unit: &str, method: &str) -> FragilityRow {
    FragilityRow {
        structure: structure.to_owned(),
        configuration: configuration.to_owned(),
        limit_state: limit_state.to_owned(),
        im: im.to_owned(),
        im_unit: unit.to_owned(),
        method: method.to_owned(),
        median: f64::NAN,
        beta: f64::NAN,
        n_records: 0,
        status: String::new(),
    }
}

/// Overturning fragilities (MLE, eq 3.39) of every block structure × configuration.
pub fn overturning(runs: &[Run]) -> Vec<FragilityRow> {
    let mut rows = Vec::new();
    for ((structure, configuration), group) in groups(runs) {
        if group.first().is_none_or(|r| r.model != "rigid_block") {
            continue;
        }
        let im = "p_pgv_over_g_tan_alpha";
        let mut r = row(&structure, &configuration, "overturning", im, "1", "mle");
        let used: Vec<&&Run> = group.iter().filter(|g| g.overturned || g.status == "completed").collect();
        let ims: Vec<f64> = used.iter().map(|g| g.ims[im]).collect();
        let outcomes: Vec<u8> = used.iter().map(|g| u8::from(g.overturned)).collect();
        r.n_records = used.len() as u64;
        match rockfrag_fragility::fit_lognormal(&ims, &outcomes, &MleSettings::default()) {
            Ok(fit) => {
                r.median = fit.median.unwrap_or(f64::NAN);
                r.beta = fit.beta.unwrap_or(f64::NAN);
                r.status = format!("{:?}", fit.status).to_lowercase();
            }
            Err(e) => r.status = format!("not fitted: {e}"),
        }
        rows.push(r);
    }
    rows
}

/// Cloud and cloud-to-IDA fragilities of the study's limit states, with every rerun.
pub fn limit_states(
    structures: &[Structure],
    runs: &[Run],
    records: &RecordsPlan,
    inputs: &[InputFile],
    cache: &Cache,
) -> anyhow::Result<(Vec<FragilityRow>, Vec<IdaPointRow>)> {
    let selected: HashMap<&str, &crate::plan::SelectedRecord> = records.selected.iter().map(|s| (s.record_id.as_str(), s)).collect();
    let mut rows = Vec::new();
    let mut ida = Vec::new();
    let grouped = groups(runs);
    for structure in structures.iter().filter(|s| !s.limit_states.is_empty()) {
        let settings = solver_settings(structure)?;
        let params = ResponsesStage { structure: structure.clone() }.params();
        for c in &structure.configurations {
            let Some((_, group)) = grouped.iter().find(|((s, k), _)| *s == structure.name && *k == c.name) else {
                continue;
            };
            let group: Vec<&Run> = group.iter().copied().filter(|r| selected.contains_key(r.record_id.as_str())).collect();
            let model = structure.model_of(c).map_err(anyhow::Error::msg)?;
            for ls in &structure.limit_states {
                let name = ls.name();
                let dcr = |r: &Run| r.edps.get(ls.edp.as_str()).copied().unwrap_or(f64::NAN) / ls.capacity;
                // plain cloud fragilities
                for (im, unit) in [("t_uni_s", "s"), ("pga_g", "g")] {
                    let mut out = row(&structure.name, &c.name, &name, im, unit, "cloud");
                    let points: Vec<DemandPoint> = group.iter().map(|r| super::demand_models_stage::cloud_point_dcr(r, dcr(r), im)).collect();
                    match fit_power_law(&points) {
                        Ok(m) => {
                            let (median, beta) = m.cloud_fragility_median_beta(1.0);
                            out.median = median;
                            out.beta = beta;
                            out.n_records = m.n as u64;
                            out.status = "fitted".to_owned();
                        }
                        Err(e) => out.status = format!("not fitted: {e}"),
                    }
                    rows.push(out);
                }
                // cloud-to-IDA with PGA and real reruns
                let mut out = row(&structure.name, &c.name, &name, "pga_g", "g", "cloud_to_ida");
                let points: Vec<CloudPoint> = group
                    .iter()
                    .enumerate()
                    .filter(|(_, r)| r.status == "completed" && !r.overturned && dcr(r) > 0.0 && r.ims["pga_g"] > 0.0)
                    .map(|(i, r)| CloudPoint { record: i, im: r.ims["pga_g"], dcr: dcr(r) })
                    .collect();
                let fit = match CloudFit::from_points(&points) {
                    Ok(f) => f,
                    Err(e) => {
                        out.status = format!("not fitted: {e}");
                        rows.push(out);
                        continue;
                    }
                };
                let mut failure: Option<anyhow::Error> = None;
                let mut rerun = |index: usize, scale: f64| -> RerunOutcome {
                    let run = group[index];
                    let result = (|| -> anyhow::Result<ResponseRow> {
                        let sel = selected.get(run.record_id.as_str()).ok_or_else(|| anyhow::anyhow!("record `{}` not selected", run.record_id))?;
                        let key = stage_key("reruns", 1, &serde_json::json!({ "structure": params, "configuration": c }), &[&sel.unit_key, &format!("{:016x}", scale.to_bits())]);
                        if let Some(hit) = cache.get::<ResponseRow>("reruns", &key) {
                            return Ok(hit);
                        }
                        let record = inputs[sel.input].record()?;
                        let mut r = run_one(structure, c, &model, record, scale, &settings)?;
                        r.record_id = run.record_id.clone();
                        cache.put("reruns", &key, &r)?;
                        Ok(r)
                    })();
                    match result {
                        Ok(r) if r.overturned => RerunOutcome::Collapse,
                        Ok(r) if r.status != "completed" => RerunOutcome::NotConverged(r.status_detail.unwrap_or(r.status)),
                        Ok(r) => RerunOutcome::Dcr(ls.edp_of(&r).unwrap_or(f64::NAN) / ls.capacity),
                        Err(e) => {
                            let message = e.to_string();
                            failure.get_or_insert(e);
                            RerunOutcome::NotConverged(message)
                        }
                    }
                };
                let result = cloud_to_ida(&points, &fit, &CloudToIdaSettings::default(), &mut rerun);
                if let Some(e) = failure {
                    return Err(e.context(format!("cloud-to-IDA rerun of `{}` / `{}`", structure.name, c.name)));
                }
                match result {
                    Ok(res) => {
                        out.median = res.median.unwrap_or(f64::NAN);
                        out.beta = res.beta.unwrap_or(f64::NAN);
                        out.n_records = res.im_at_dcr1.len() as u64;
                        out.status = format!("{:?}", res.status);
                        for p in &res.points {
                            ida.push(IdaPointRow {
                                structure: structure.name.clone(),
                                configuration: c.name.clone(),
                                limit_state: name.clone(),
                                record_id: group[p.record].record_id.clone(),
                                scale_factor: p.scale,
                                im: p.im,
                                dcr: p.dcr,
                            });
                        }
                    }
                    Err(e) => out.status = format!("not fitted: {e}"),
                }
                rows.push(out);
            }
        }
    }
    Ok((rows, ida))
}

