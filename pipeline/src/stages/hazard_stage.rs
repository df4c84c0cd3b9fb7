//! The `hazard` stage (with `[hazard]`): every fragility on the hazard curve's IM convolved with
//! it (thesis eq 7.50, `hazard_results`), every demand model on that IM at EDP levels
//! (λ(EDP > edp), `demand_hazard`), and the average annual loss ratio of every
//! `[[vulnerability]]` function (`annual_losses`).
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{ExecutionCounts, Structure};
use crate::plan::{plan_aggregate, Planned};
use crate::state::StageState;
use crate::study::Study;
use anyhow::Context;
use rockfrag_outputs::Table;
use std::collections::BTreeMap;
use std::path::Path;

/// The hazard stage.
#[derive(Debug, Clone, Copy, Default)]
pub struct HazardStage;

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: NAME,
    version: VERSION,
    depends_on: &[super::fragilities_stage::NAME, super::demand_models_stage::NAME],
    outputs: &["hazard_results.parquet", "demand_hazard.parquet", "annual_losses.parquet"],
    wave: Wave::Merge,
};

impl Stage for HazardStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &Study) -> bool {
        super::has_structures(study) && study.hazard.is_some()
    }
    fn plan(&self, ctx: &PlanContext<'_>, upstream: &Planned) -> anyhow::Result<StageState> {
        let hazard = ctx.study.hazard.as_ref().context("[hazard] is missing")?;
        Ok(plan_aggregate(NAME, VERSION, params(hazard, ctx.study), &upstream.of(self.depends_on())?))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        let hazard = ctx.study.hazard.as_ref().context("[hazard] is missing")?;
        let curve = rockfrag_cloud::HazardCurve::new(hazard.im_levels.clone(), hazard.mafe.clone())?;
        let limit_rows = limit_state_hazard(hazard, &curve, ctx.out)?;
        let demand_rows = demand_hazard(hazard, &curve, &ctx.study.structures, &ctx.study.walls, ctx.out)?;
        let loss_rows = annual_losses(ctx.study, hazard, &curve, ctx.out)?;
        counts.computed = limit_rows.len() + demand_rows.len();
        Ok(vec![
            rockfrag_outputs::tables::hazard_results::hazard_results_table(&limit_rows),
            rockfrag_outputs::tables::demand_hazard::demand_hazard_table(&demand_rows),
            rockfrag_outputs::tables::hazard_results::annual_losses_table(&loss_rows),
        ])
    }
}

/// Name of the hazard stage.
pub const NAME: &str = "hazard";
/// Code version of the hazard stage.
pub const VERSION: u32 = 3;

/// Parameters of the hazard stage.
pub fn params(hazard: &crate::study::Hazard, study: &Study) -> serde_json::Value {
    serde_json::json!({
        "hazard": hazard,
        "demand_levels": DEMAND_HAZARD_LEVELS,
        "limit_states": capacities_by_edp(&study.structures, &study.walls).into_iter().collect::<Vec<_>>(),
        "vulnerability": serde_json::to_value(&study.vulnerability).unwrap_or_default(),
    })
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

