//! The `fragilities` stage: lognormal fragility functions from the analytical runs.
//!
//! * **Overturning** of blocks by maximum likelihood (thesis eq 3.39) on binary outcomes with the
//!   IM p·PGV/(g·tanα) (thesis §3.7.3).
//! * **Cloud** fragilities P(DCR > 1 | IM) of each study limit state (DCR = EDP/capacity) from the
//!   power-law fit of DCR on t_uni and on PGA: median = (1/a)^(1/b), β/b.
//! * **Cloud-to-IDA** (Miano et al. 2018, thesis §7.9.3, eq 7.54) of each limit state with each
//!   of its IMs (`im = "pga_g"` or a list): records selected around IM(DCR = 1) are *rerun*
//!   through the model at scale 1/DCR, then at interpolated scales, every rerun cached like any
//!   other model run; a lognormal is fitted to the IM(DCR = 1) values. For an
//!   amplitude-proportional IM (PGA, PGV, Sa(T1)) a rerun's IM is scale × IM(1). For t_uni
//!   (thesis Fig 4.16, the Ch. 4 wall), which is not proportional to the scale, the trace is
//!   still carried out in (ln scale, ln DCR) and every rerun's IM, and IM(DCR = 1), is the t_uni
//!   of the scaled record above the model's own uplift acceleration (eq 4.21), computed exactly
//!   as for the cloud; the selection box is drawn on the scale-1 cloud as for any IM.
use super::demand_models_stage::{groups, Run};
use super::wall_responses_stage::run_wall;
use super::{run_one, solver_settings, LimitState, ResponsesStage, Structure, WallResponsesStage};
use crate::cache::Cache;
use crate::hash::stage_key;
use crate::inputs::InputFile;
use crate::plan::{RecordsPlan, SelectedRecord};
use crate::study::Study;
use crate::walls::WallStructure;
use rockfrag_outputs::tables::wall_responses::WallResponseRow;
use crate::stages::PerRecordStage;
use rockfrag_cloud::{fit_power_law, CloudPoint as DemandPoint};
use rockfrag_fragility::{cloud_to_ida, CloudFit, CloudPoint, CloudToIdaSettings, MleSettings, RerunOutcome, RerunWithIm};
use rockfrag_outputs::tables::fragilities::FragilityRow;
use rockfrag_outputs::tables::ida_capacities::IdaCapacityRow;
use rockfrag_outputs::tables::ida_points::IdaPointRow;
use rockfrag_outputs::tables::responses::ResponseRow;
use rayon::prelude::*;
use std::collections::HashMap;

/// Stage name.
pub const NAME: &str = "fragilities";
/// Code version.
pub const VERSION: u32 = 3;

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

/// A structure whose records can be rerun at a scale factor: analytical or a fibre wall.
enum Subject<'a> {
    Analytical { structure: &'a Structure, settings: rockfrag_rocking::SolverSettings, params: serde_json::Value },
    Wall { wall: &'a WallStructure, params: serde_json::Value },
}

/// The model of one configuration, built once per configuration.
enum Built {
    Analytical(rockfrag_rocking::Model),
    Wall(rockfrag_fibre::FibreWall),
}

/// A rerun's row, cached under `reruns` (analytical) or `wall_reruns` (walls).
enum Rerun {
    Analytical(ResponseRow),
    Wall(WallResponseRow),
}

impl Rerun {
    fn outcome(self, ls: &LimitState) -> RerunOutcome {
        match self {
            Rerun::Analytical(r) if r.overturned => RerunOutcome::Collapse,
            Rerun::Analytical(r) if r.status != "completed" => RerunOutcome::NotConverged(r.status_detail.unwrap_or(r.status)),
            Rerun::Analytical(r) => RerunOutcome::Dcr(ls.edp_of(&r).unwrap_or(f64::NAN) / ls.capacity),
            Rerun::Wall(r) if r.status != "completed" => RerunOutcome::NotConverged(r.status_detail.unwrap_or(r.status)),
            Rerun::Wall(r) => RerunOutcome::Dcr(wall_edp(&r, &ls.edp) / ls.capacity),
        }
    }
}

/// An EDP of a wall run by its `wall_responses` column name.
fn wall_edp(r: &WallResponseRow, edp: &str) -> f64 {
    match edp {
        "max_interstorey_drift" => r.max_interstorey_drift,
        "max_floor_acceleration_g" => r.max_floor_acceleration_g,
        "peak_roof_drift" => r.peak_roof_drift,
        "peak_base_rotation_rad" => r.peak_base_rotation_rad,
        _ => f64::NAN,
    }
}

impl Subject<'_> {
    fn name(&self) -> &str {
        match self {
            Subject::Analytical { structure, .. } => &structure.name,
            Subject::Wall { wall, .. } => &wall.name,
        }
    }
    fn configurations(&self) -> Vec<String> {
        match self {
            Subject::Analytical { structure, .. } => structure.configurations.iter().map(|c| c.name.clone()).collect(),
            Subject::Wall { wall, .. } => wall.configurations.clone(),
        }
    }
    fn limit_states(&self) -> &[LimitState] {
        match self {
            Subject::Analytical { structure, .. } => &structure.limit_states,
            Subject::Wall { wall, .. } => &wall.limit_states,
        }
    }
    /// IMs of the plain cloud fragilities.
    fn cloud_ims(&self) -> &'static [(&'static str, &'static str)] {
        match self {
            Subject::Analytical { .. } => &[("t_uni_s", "s"), ("pga_g", "g")],
            Subject::Wall { .. } => &crate::walls::WALL_IMS,
        }
    }
    fn build(&self, index: usize) -> anyhow::Result<Built> {
        Ok(match self {
            Subject::Analytical { structure, .. } => Built::Analytical(structure.model_of(&structure.configurations[index]).map_err(anyhow::Error::msg)?),
            Subject::Wall { wall, .. } => Built::Wall(rockfrag_fibre::FibreWall::new(&wall.archetype, &wall.configurations[index])?),
        })
    }
    /// Rerun configuration `index` (model `built`) under `sel` scaled by `scale`, cache-first.
    fn rerun(&self, index: usize, built: &Built, sel: &SelectedRecord, record_id: &str, inputs: &[InputFile], cache: &Cache, scale: f64) -> anyhow::Result<Rerun> {
        let scale_key = format!("{:016x}", scale.to_bits());
        match (self, built) {
            (Subject::Analytical { structure, settings, params }, Built::Analytical(model)) => {
                let c = &structure.configurations[index];
                let key = stage_key("reruns", 1, &serde_json::json!({ "structure": params, "configuration": c }), &[&sel.unit_key, &scale_key]);
                cache
                    .get_or_put("reruns", &key, || {
                        let mut r = run_one(structure, c, model, inputs[sel.input].record()?, scale, settings)?;
                        r.record_id = record_id.to_owned();
                        Ok(r)
                    })
                    .map(Rerun::Analytical)
            }
            (Subject::Wall { wall, params }, Built::Wall(model)) => {
                let c = &wall.configurations[index];
                let key = stage_key("wall_reruns", WallResponsesStage::VERSION, &serde_json::json!({ "wall": params, "configuration": c }), &[&sel.unit_key, &scale_key]);
                cache
                    .get_or_put("wall_reruns", &key, || {
                        let mut r = run_wall(wall, model, c, inputs[sel.input].record()?, scale)?;
                        r.record_id = record_id.to_owned();
                        Ok(r)
                    })
                    .map(Rerun::Wall)
            }
            _ => anyhow::bail!("internal: model kind does not match structure `{}`", self.name()),
        }
    }
}

/// Cloud and cloud-to-IDA fragilities of the study's limit states, with every rerun.
pub fn limit_states(
    study: &Study,
    runs: &[Run],
    records: &RecordsPlan,
    inputs: &[InputFile],
    cache: &Cache,
) -> anyhow::Result<(Vec<FragilityRow>, Vec<IdaPointRow>, Vec<IdaCapacityRow>)> {
    let selected: HashMap<&str, &SelectedRecord> = records.selected.iter().map(|s| (s.record_id.as_str(), s)).collect();
    let mut subjects = Vec::new();
    for structure in study.structures.iter().filter(|s| !s.limit_states.is_empty()) {
        let params = ResponsesStage { structure: structure.clone() }.params();
        subjects.push(Subject::Analytical { structure, settings: solver_settings(structure)?, params });
    }
    for wall in study.walls.iter().filter(|w| !w.limit_states.is_empty()) {
        subjects.push(Subject::Wall { wall, params: WallResponsesStage::new(wall.clone()).params() });
    }
    let grouped = groups(runs);
    // one task per structure × configuration × limit state, run in parallel (each task's reruns
    // are sequential: cloud-to-IDA decides the next scale from the previous results); results
    // are concatenated in task order, so the tables do not depend on the thread count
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
    let results: Vec<anyhow::Result<Outputs>> = tasks
        .par_iter()
        .map(|(subject, index, c, group, ls)| limit_state(subject, *index, c, group, ls, &selected, inputs, cache))
        .collect();
    let (mut rows, mut ida, mut capacities) = (Vec::new(), Vec::new(), Vec::new());
    for r in results {
        let (a, b, c) = r?;
        rows.extend(a);
        ida.extend(b);
        capacities.extend(c);
    }
    Ok((rows, ida, capacities))
}

/// Fragility rows, IDA reruns and IDA capacities of one task.
type Outputs = (Vec<FragilityRow>, Vec<IdaPointRow>, Vec<IdaCapacityRow>);

/// Cloud and cloud-to-IDA fragilities of one limit state of configuration `index` (`c`) of a
/// structure, over its runs `group`, with the reruns.
#[allow(clippy::too_many_arguments)]
fn limit_state(
    subject: &Subject<'_>,
    index: usize,
    c: &str,
    group: &[&Run],
    ls: &LimitState,
    selected: &HashMap<&str, &SelectedRecord>,
    inputs: &[InputFile],
    cache: &Cache,
) -> anyhow::Result<Outputs> {
    let (mut rows, mut ida, mut capacities) = (Vec::new(), Vec::new(), Vec::new());
    let built = subject.build(index)?;
    let name = ls.name();
    let dcr = |r: &Run| dcr_of(ls, r);
    // plain cloud fragilities
    for (im, unit) in subject.cloud_ims() {
        let mut out = row(subject.name(), c, &name, im, unit, "cloud");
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
    // cloud-to-IDA with real reruns, one fragility per IM of the limit state
    for im in ls.cloud_to_ida_ims() {
        let (r, p, k) = cloud_to_ida_of(subject, index, &built, c, group, ls, im, selected, inputs, cache)?;
        rows.push(r);
        ida.extend(p);
        capacities.extend(k);
    }
    Ok((rows, ida, capacities))
}

/// The critical demand-to-capacity ratio EDP/capacity of a run (eq 7.54).
fn dcr_of(ls: &LimitState, r: &Run) -> f64 {
    r.edps.get(ls.edp.as_str()).copied().unwrap_or(f64::NAN) / ls.capacity
}

/// The cloud-to-IDA fragility of one limit state with IM `im`, its reruns and IM(DCR = 1)
/// values. For `t_uni_s` (not proportional to the scale) every rerun's IM, and IM(DCR = 1), is
/// the t_uni of the scaled record above the model's own uplift acceleration (eq 4.21 for the
/// Ch. 4 wall), computed as for the cloud ([`RerunWithIm`]).
#[allow(clippy::too_many_arguments)]
fn cloud_to_ida_of(
    subject: &Subject<'_>,
    index: usize,
    built: &Built,
    c: &str,
    group: &[&Run],
    ls: &LimitState,
    im: &str,
    selected: &HashMap<&str, &SelectedRecord>,
    inputs: &[InputFile],
    cache: &Cache,
) -> anyhow::Result<(FragilityRow, Vec<IdaPointRow>, Vec<IdaCapacityRow>)> {
    let (mut ida, mut capacities) = (Vec::new(), Vec::new());
    let name = ls.name();
    let dcr = |r: &Run| dcr_of(ls, r);
    let model = group.first().map_or("", |r| r.model.as_str());
    let unit = super::demand_models_stage::ims_of(model).iter().find(|(name, _)| *name == im).map_or("g", |(_, u)| *u);
    let mut out = row(subject.name(), c, &name, im, unit, "cloud_to_ida");
    let points: Vec<CloudPoint> = group
        .iter()
        .enumerate()
        .filter(|(_, r)| r.status == "completed" && !r.overturned && dcr(r) > 0.0 && r.ims.get(im).is_some_and(|x| *x > 0.0))
        .map(|(i, r)| CloudPoint { record: i, im: r.ims[im], dcr: dcr(r) })
        .collect();
    let fit = match CloudFit::from_points(&points) {
        Ok(f) => f,
        Err(e) => {
            out.status = format!("not fitted: {e}");
            return Ok((out, ida, capacities));
        }
    };
    let failure: std::cell::RefCell<Option<anyhow::Error>> = std::cell::RefCell::new(None);
    let fail = |e: anyhow::Error| -> String {
        let message = e.to_string();
        failure.borrow_mut().get_or_insert(e);
        message
    };
    let selected_of = |i: usize| -> anyhow::Result<&SelectedRecord> {
        let id = group[i].record_id.as_str();
        selected.get(id).copied().ok_or_else(|| anyhow::anyhow!("record `{id}` not selected"))
    };
    let rerun = |i: usize, scale: f64| -> RerunOutcome {
        let result = selected_of(i).and_then(|sel| subject.rerun(index, built, sel, &group[i].record_id, inputs, cache, scale));
        match result {
            Ok(r) => r.outcome(ls),
            Err(e) => RerunOutcome::NotConverged(fail(e)),
        }
    };
    let settings = CloudToIdaSettings::default();
    let result = match (im, subject, built) {
        ("t_uni_s", Subject::Analytical { .. }, Built::Analytical(model)) => {
            let threshold = model.uplift_threshold();
            let scaled_t_uni = |i: usize, scale: f64| -> f64 {
                let value = selected_of(i).and_then(|sel| super::responses_stage::t_uni(inputs[sel.input].record()?, scale, threshold));
                value.unwrap_or_else(|e| {
                    fail(e);
                    f64::NAN
                })
            };
            cloud_to_ida(&points, &fit, &settings, &mut RerunWithIm { dcr: rerun, im: scaled_t_uni })
        }
        ("t_uni_s", _, _) => anyhow::bail!("cloud-to-IDA on t_uni is available for analytical structures only (`{}`)", subject.name()),
        _ => cloud_to_ida(&points, &fit, &settings, &mut { rerun }),
    };
    if let Some(e) = failure.into_inner() {
        return Err(e.context(format!("cloud-to-IDA rerun of `{}` / `{c}`", subject.name())));
    }
    match result {
        Ok(res) => {
            out.median = res.median.unwrap_or(f64::NAN);
            out.beta = res.beta.unwrap_or(f64::NAN);
            out.n_records = res.im_at_dcr1.len() as u64;
            out.status = format!("{:?}", res.status);
            for &(record, x) in &res.im_at_dcr1 {
                capacities.push(IdaCapacityRow {
                    structure: subject.name().to_owned(),
                    configuration: c.to_owned(),
                    limit_state: name.clone(),
                    im_name: im.to_owned(),
                    im_unit: unit.to_owned(),
                    record_id: group[record].record_id.clone(),
                    im_at_dcr1: x,
                });
            }
            for p in &res.points {
                ida.push(IdaPointRow {
                    structure: subject.name().to_owned(),
                    configuration: c.to_owned(),
                    limit_state: name.clone(),
                    record_id: group[p.record].record_id.clone(),
                    scale_factor: p.scale,
                    im_name: im.to_owned(),
                    im_unit: unit.to_owned(),
                    im: p.im,
                    dcr: p.dcr,
                });
            }
        }
        Err(e) => out.status = format!("not fitted: {e}"),
    }
    Ok((out, ida, capacities))
}
