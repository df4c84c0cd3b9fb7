//! The `demand_models` stage: cloud power-law fits of every EDP on every IM, per structure and
//! configuration (thesis eq 3.37–3.38, 4.32, 7.51–7.52), from the `responses` and
//! `intensity_measures` tables.
//!
//! EDPs and IMs by model (thesis §3.7, §4.4.2): blocks — θmax/α and θ̈max/(p²α) on p·t_uni,
//! p·PGV/(g·tanα), t_uni, PGV, PGA; walls and flexible oscillators — θmax and R·θ̈max (g) on t_uni,
//! PGV, PGA. Overturned and non-completed runs are excluded and counted; runs without uplift
//! (EDP = 0) are excluded as non-positive. A fit that cannot be made is a row with its reason.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::ExecutionCounts;
use crate::plan::{plan_aggregate, Planned};
use crate::state::StageState;
use crate::study::{Study, G};
use rockfrag_outputs::Table;
use rockfrag_cloud::{fit_power_law, CloudPoint, ExclusionReason};
use rockfrag_outputs::tables::demand_models::DemandModelRow;
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// Stage name.
pub const NAME: &str = "demand_models";
/// Code version.
/// (3: `edp_unit`, `a_unit`, `im_name`.)
pub const VERSION: u32 = 3;

/// The `demand_models` stage (an aggregate): every run joined with its IMs, fitted per
/// structure × configuration × EDP × IM; one table (`demand_models`).
#[derive(Debug, Clone, Copy, Default)]
pub struct DemandModelsStage;

/// The stages whose tables the statistics stages read (the runs and their IMs).
pub const RUN_TABLES: &[&str] = &[
    <super::StructureRuns as super::PerRecordUnits>::NAME,
    <super::WallRuns as super::PerRecordUnits>::NAME,
    <super::ImsUnits as super::PerRecordUnits>::NAME,
];

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: NAME,
    version: VERSION,
    depends_on: RUN_TABLES,
    outputs: &["demand_models.parquet"],
    wave: Wave::Merge,
};

impl Stage for DemandModelsStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &Study) -> bool {
        super::has_structures(study)
    }
    fn plan(&self, _ctx: &PlanContext<'_>, upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(plan_aggregate(NAME, VERSION, serde_json::json!({}), &upstream.of(RUN_TABLES)?))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        let rows = demand_models(ctx.runs()?);
        counts.computed = rows.len();
        Ok(vec![rockfrag_outputs::tables::demand_models::demand_models_table(&rows)])
    }
}

/// One analytical run with its IMs, as the statistics stages see it.
#[derive(Debug, Clone)]
pub struct Run {
    /// Structure.
    pub structure: String,
    /// Configuration.
    pub configuration: String,
    /// Model kind.
    pub model: String,
    /// Record id.
    pub record_id: String,
    /// Solver status name.
    pub status: String,
    /// Overturned.
    pub overturned: bool,
    /// EDP values by responses column name.
    pub edps: BTreeMap<&'static str, f64>,
    /// IM values by IM name.
    pub ims: BTreeMap<&'static str, f64>,
}

/// EDP columns of `responses` used for a model kind, with their names.
pub fn edps_of(model: &str) -> &'static [&'static str] {
    match model {
        "rigid_block" => &["peak_rotation_over_alpha", "peak_angular_acceleration_over_p2_alpha"],
        "fibre_wall" => &crate::walls::WALL_EDPS,
        _ => &["peak_rotation_rad", "peak_r_theta_ddot_g"],
    }
}

/// Unit of an EDP column (`responses`, `wall_responses`).
pub fn edp_unit(edp: &str) -> &'static str {
    match edp {
        "peak_rotation_rad" | "peak_base_rotation_rad" => "rad",
        "peak_r_theta_ddot_g" | "max_floor_acceleration_g" => "g",
        _ => "1",
    }
}

/// IMs used for a model kind, with their units.
pub fn ims_of(model: &str) -> &'static [(&'static str, &'static str)] {
    match model {
        "rigid_block" => &[("p_t_uni", "1"), ("p_pgv_over_g_tan_alpha", "1"), ("t_uni_s", "s"), ("pgv_m_s", "m/s"), ("pga_g", "g")],
        "fibre_wall" => &crate::walls::WALL_IMS,
        _ => &[("t_uni_s", "s"), ("pgv_m_s", "m/s"), ("pga_g", "g")],
    }
}

/// The analytical runs of the run folder `out`: `responses` left-joined with
/// `intensity_measures` by record id in polars (`frames::join_scaled_peaks`; scale factor applied
/// to PGA/PGV), in the table's row order.
pub fn runs(out: &Path) -> anyhow::Result<Vec<Run>> {
    let t = crate::frames::join_scaled_peaks(out, "responses")?;
    let (structure, configuration, model, record, status) = (t.strs("structure")?, t.strs("configuration")?, t.strs("model")?, t.strs("record_id")?, t.strs("status")?);
    let overturned = t.bools("overturned")?;
    let (p, alpha, t_uni, p_t_uni) = (t.f64s("p_rad_s")?, t.f64s("alpha_rad")?, t.f64s("t_uni_s")?, t.f64s("p_t_uni")?);
    let (pga, pgv) = (t.f64s("pga_g_scaled")?, t.f64s("pgv_m_s_scaled")?);
    let mut edp_columns: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
    for name in edps_of("rigid_block").iter().chain(edps_of("post_tensioned_wall")) {
        edp_columns.insert(name, t.f64s(name)?);
    }
    let mut out = Vec::with_capacity(record.len());
    for (i, record_id) in record.into_iter().enumerate() {
        let ims = BTreeMap::from([
            ("p_t_uni", p_t_uni[i]),
            ("p_pgv_over_g_tan_alpha", rockfrag_cloud::p_pgv_over_g_tan_alpha(p[i], pgv[i], alpha[i])),
            ("t_uni_s", t_uni[i]),
            ("pgv_m_s", pgv[i]),
            ("pga_g", pga[i]),
        ]);
        let edps = edp_columns.iter().map(|(k, v)| (*k, v[i])).collect();
        out.push(Run {
            structure: structure[i].clone(),
            configuration: configuration[i].clone(),
            model: model[i].clone(),
            record_id,
            status: status[i].clone(),
            overturned: overturned[i],
            edps,
            ims,
        });
    }
    Ok(out)
}

/// The fibre-wall runs of the run folder `out`: `wall_responses` left-joined with
/// `intensity_measures` in polars (scale factor applied to PGA/PGV; t_uni and Sa(T1) are per run
/// already), in the table's row order.
pub fn wall_runs(out: &Path) -> anyhow::Result<Vec<Run>> {
    let t = crate::frames::join_scaled_peaks(out, "wall_responses")?;
    let (structure, configuration, record, status) = (t.strs("structure")?, t.strs("configuration")?, t.strs("record_id")?, t.strs("status")?);
    let (t_uni, sa, pga, pgv) = (t.f64s("t_uni_s")?, t.f64s("sa_t1_g")?, t.f64s("pga_g_scaled")?, t.f64s("pgv_m_s_scaled")?);
    let mut edp_columns: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
    for name in crate::walls::WALL_EDPS {
        edp_columns.insert(name, t.f64s(name)?);
    }
    let mut out = Vec::with_capacity(record.len());
    for (i, record_id) in record.into_iter().enumerate() {
        let ims = BTreeMap::from([("t_uni_s", t_uni[i]), ("pgv_m_s", pgv[i]), ("pga_g", pga[i]), ("sa_t1_g", sa[i])]);
        out.push(Run {
            structure: structure[i].clone(),
            configuration: configuration[i].clone(),
            model: "fibre_wall".to_owned(),
            record_id,
            status: status[i].clone(),
            overturned: false,
            edps: edp_columns.iter().map(|(k, v)| (*k, v[i])).collect(),
            ims,
        });
    }
    Ok(out)
}

/// Group runs by (structure, configuration), in first-appearance order.
pub fn groups(runs: &[Run]) -> Vec<((String, String), Vec<&Run>)> {
    let mut order: Vec<(String, String)> = Vec::new();
    let mut map: HashMap<(String, String), Vec<&Run>> = HashMap::new();
    for r in runs {
        let key = (r.structure.clone(), r.configuration.clone());
        if !map.contains_key(&key) {
            order.push(key.clone());
        }
        map.entry(key).or_default().push(r);
    }
    order.into_iter().map(|k| {
        let v = map.remove(&k).unwrap_or_default();
        (k, v)
    }).collect()
}

/// Cloud point of one run for an EDP/IM pair, with the exclusion rule of the module docs.
pub fn cloud_point(run: &Run, edp: &str, im: &str) -> CloudPoint {
    cloud_point_dcr(run, run.edps.get(edp).copied().unwrap_or(f64::NAN), im)
}

/// Cloud point of one run with demand value `e` (an EDP or a DCR) on IM `im`.
pub fn cloud_point_dcr(run: &Run, e: f64, im: &str) -> CloudPoint {
    let x = run.ims.get(im).copied().unwrap_or(f64::NAN);
    if run.overturned {
        CloudPoint::excluded(x, e, ExclusionReason::Overturned)
    } else if run.status != "completed" {
        CloudPoint::excluded(x, e, ExclusionReason::NotConverged)
    } else if !(e > 0.0 && x > 0.0) {
        CloudPoint::excluded(x, e, ExclusionReason::NonPositive)
    } else {
        CloudPoint::new(x, e)
    }
}

/// Fit every EDP on every IM for every structure × configuration.
pub fn demand_models(runs: &[Run]) -> Vec<DemandModelRow> {
    let _ = G;
    let mut rows = Vec::new();
    for ((structure, configuration), group) in groups(runs) {
        let model = group.first().map(|r| r.model.clone()).unwrap_or_default();
        for edp in edps_of(&model) {
            for (im, unit) in ims_of(&model) {
                let points: Vec<CloudPoint> = group.iter().map(|r| cloud_point(r, edp, im)).collect();
                let count = |reason: ExclusionReason| points.iter().filter(|p| p.excluded == Some(reason)).count() as u64;
                let mut row = DemandModelRow {
                    structure: structure.clone(),
                    configuration: configuration.clone(),
                    edp: (*edp).to_owned(),
                    edp_unit: edp_unit(edp).to_owned(),
                    im: (*im).to_owned(),
                    im_unit: (*unit).to_owned(),
                    a: f64::NAN,
                    b: f64::NAN,
                    beta: f64::NAN,
                    r_squared: f64::NAN,
                    n: 0,
                    excluded_overturned: count(ExclusionReason::Overturned),
                    excluded_not_converged: count(ExclusionReason::NotConverged),
                    excluded_non_positive: count(ExclusionReason::NonPositive),
                    status: String::new(),
                    status_detail: String::new(),
                };
                match fit_power_law(&points) {
                    Ok(m) => {
                        row.a = m.a;
                        row.b = m.b;
                        row.beta = m.beta;
                        row.r_squared = m.r_squared;
                        row.n = m.n as u64;
                        row.status = "fitted".to_owned();
                    }
                    Err(e) => (row.status, row.status_detail) = ("not_fitted".to_owned(), e.to_string()),
                }
                rows.push(row);
            }
        }
    }
    rows
}
