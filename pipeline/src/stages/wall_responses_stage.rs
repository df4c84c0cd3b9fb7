//! The `wall_responses` stage: every fibre wall × configuration × scale factor under each
//! selected record component (thesis Ch. 7, study 5), with the IMs of §7.9.2 computed per run:
//! t_uni at the uplift acceleration of eq 7.53, PGA, PGV and Sa(T1, 5 %) at the wall's first
//! fixed-base period.
//!
//! One stage instance per wall, so editing one wall reruns only its runs; the unit key covers the
//! archetype (every parameter), configurations, scale factors and solver settings, chained on
//! the record's bytes. A run that fails to converge is a row with `status = failed` and its step
//! and reason, never an error.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{execute_parts, ExecutionCounts, PerRecordUnits};
use crate::plan::{limited, plan_structures, Planned, RecordsPlan};
use crate::state::StageState;
use crate::study::Study;
use crate::walls::{WallStructure, WALL_M_RATIO};
use rockfrag_outputs::tables::wall_responses::{wall_responses_table, wall_storey_peaks_table, WallResponseRow};
use rockfrag_outputs::Table;
use rockfrag_outputs::STANDARD_GRAVITY as G;

/// The `wall_responses` stage: the units of every fibre wall ([`WallRuns`]) over its records
/// (the first `max_records` selected, or all), two tables (`wall_responses`,
/// `wall_storey_peaks`).
#[derive(Debug, Clone, Copy, Default)]
pub struct WallResponsesStage;

impl WallResponsesStage {
    fn parts(study: &Study, records: &RecordsPlan) -> Vec<(WallRuns, RecordsPlan)> {
        study.walls.iter().map(|w| (WallRuns::new(w.clone()), limited(records, w.max_records))).collect()
    }
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: WallRuns::NAME,
    version: WallRuns::VERSION,
    depends_on: &[super::RecordsStage::NAME],
    outputs: &["wall_responses.parquet", "wall_storey_peaks.parquet"],
    wave: Wave::PerRecord,
};

impl Stage for WallResponsesStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &Study) -> bool {
        super::has_structures(study)
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(plan_structures(&Self::parts(ctx.study, ctx.records), |s| s.wall.name.as_str(), ctx.records))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        let mut rows: Vec<WallResponseRow> = Vec::new();
        execute_parts(&Self::parts(ctx.study, ctx.records), ctx, counts, |s, runs| {
            rows.extend(runs.into_iter().map(|mut r| {
                r.record_id = s.record_id.clone();
                r
            }))
        })?;
        Ok(vec![wall_responses_table(&rows), wall_storey_peaks_table(&rows)])
    }
}

/// The units of the wall-responses stage for one wall. Its fibre models (gravity, prestress and eigen analyses of every
/// configuration) are built once, on the first record computed, and shared by all records.
#[derive(Debug, Clone)]
pub struct WallRuns {
    /// The wall.
    pub wall: WallStructure,
    models: std::sync::OnceLock<Result<Vec<(String, rockfrag_fibre::FibreWall)>, String>>,
}

impl WallRuns {
    /// The stage of `wall`.
    pub fn new(wall: WallStructure) -> Self {
        Self { wall, models: std::sync::OnceLock::new() }
    }

    fn models(&self) -> anyhow::Result<&[(String, rockfrag_fibre::FibreWall)]> {
        self.models.get_or_init(|| models(&self.wall).map_err(|e| format!("{e:#}"))).as_deref().map_err(|e| anyhow::anyhow!("wall `{}`: {e}", self.wall.name))
    }
}

/// Uplift acceleration of eq 7.53 (m/s²): (P0/W + 1)·(g/m_ratio)·tan α_cg, with P0 = T_pt0, W the
/// wall's total gravity load and tan α_cg = (l_w/2)/h_cg, h_cg the seismic-mass centroid height.
pub fn uplift_acceleration(archetype: &rockfrag_fibre::WallArchetype) -> f64 {
    let masses = archetype.seismic_masses();
    let heights = archetype.floor_heights();
    let total: f64 = masses.iter().sum();
    let h_cg = masses.iter().zip(&heights).map(|(m, h)| m * h).sum::<f64>() / total;
    let alpha_cg_deg = (archetype.geometry().wall_length_m / 2.0 / h_cg).atan().to_degrees();
    let p0_over_w = archetype.post_tensioning().target_force_kn / archetype.total_gravity_load();
    crate::study::post_tensioned_wall_uplift_g(alpha_cg_deg, p0_over_w, WALL_M_RATIO) * G
}

/// One run of configuration `configuration` of `wall` under `record` scaled by `scale`; the row's
/// `record_id` is left empty for the caller.
pub fn run_wall(
    wall: &WallStructure,
    model: &rockfrag_fibre::FibreWall,
    configuration: &str,
    record: &rockfrag_records::Record,
    scale: f64,
) -> anyhow::Result<WallResponseRow> {
    let archetype = &wall.archetype;
    let c = archetype.configuration(configuration)?;
    let t1 = model.fixed_base_periods().first().copied().unwrap_or(f64::NAN);
    let gm = rockfrag_ims::GroundMotion::new(&record.values, record.dt)?;
    let sa = rockfrag_ims::sa_at_period(&gm, t1, 0.05)? / G;
    let threshold = uplift_acceleration(archetype);
    let t_uni = rockfrag_ims::uniform_duration(&gm, threshold / scale)?;
    let r = rockfrag_fibre::run_transient(model, &record.values, record.dt, scale, &wall.settings);
    let (status, status_detail) = match &r.status {
        rockfrag_fibre::TransientStatus::Completed => ("completed", None),
        rockfrag_fibre::TransientStatus::Failed { step, time, reason } => ("failed", Some(format!("step {step} at t = {time:.4} s: {reason}"))),
        #[allow(unreachable_patterns)]
        other => ("failed", Some(format!("{other:?}"))),
    };
    let n = archetype.n_storeys();
    let storeys = (0..n)
        .map(|k| {
            let at = |v: &Vec<f64>| v.get(k).copied().unwrap_or(f64::NAN);
            [at(&r.peak_interstorey_drift), at(&r.peak_floor_acceleration_g), at(&r.peak_storey_shear_kn), at(&r.peak_storey_moment_kn_m)]
        })
        .collect();
    Ok(WallResponseRow {
        structure: wall.name.clone(),
        configuration: configuration.to_owned(),
        record_id: String::new(),
        scale_factor: scale,
        archetype: archetype.name().to_owned(),
        n_storeys: n as u64,
        sigma: c.apparent_mass_ratio,
        clutched: c.clutched,
        dt_s: wall.settings.dt(),
        status: status.to_owned(),
        status_detail,
        max_interstorey_drift: r.max_interstorey_drift,
        peak_roof_drift: r.peak_roof_drift,
        max_floor_acceleration_g: r.max_floor_acceleration_g,
        peak_base_rotation_rad: r.peak_base_rotation_rad,
        peak_base_shear_kn: r.peak_storey_shear_kn.first().copied().unwrap_or(f64::NAN),
        peak_base_moment_kn_m: r.peak_storey_moment_kn_m.first().copied().unwrap_or(f64::NAN),
        peak_inerter_force_kn: r.peak_inerter_force_kn,
        fuse_yielded: r.fuse_yielded,
        uplift_fraction: r.uplift_fraction,
        t1_s: t1,
        sa_t1_g: sa * scale,
        uplift_acceleration_g: threshold / G,
        t_uni_s: t_uni,
        steps: r.stats.steps as u64,
        newton_iterations: r.stats.newton_iterations as u64,
        substeps: r.stats.substeps as u64,
        storeys,
    })
}

/// The fibre models of a wall's configurations (gravity, prestress and eigen analyses done).
pub fn models(wall: &WallStructure) -> anyhow::Result<Vec<(String, rockfrag_fibre::FibreWall)>> {
    wall.configurations
        .iter()
        .map(|c| Ok((c.clone(), rockfrag_fibre::FibreWall::new(&wall.archetype, c)?)))
        .collect()
}

impl PerRecordUnits for WallRuns {
    const NAME: &'static str = "wall_responses";
    /// 2: fused clutched inerter re-engages from the terminal's reset state (fuse force 0), floor
    /// accelerations in g of 9.80665 m/s² (the fibre runs changed; also keys `wall_reruns`).
    /// 3: faster fibre transient (force tolerance 1e-2 kN, extrapolated predictor, uplift
    /// fraction weighted by step length; issue 14): results change within the tolerances.
    const VERSION: u32 = 3;
    type Output = Vec<WallResponseRow>;

    fn params(&self) -> serde_json::Value {
        // limit states and the record limit do not change a record's runs: keep them out
        let wall = WallStructure { limit_states: Vec::new(), max_records: None, ..self.wall.clone() };
        serde_json::to_value(&wall).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<Vec<WallResponseRow>> {
        let mut rows = Vec::new();
        for (name, model) in self.models()? {
            for &scale in &self.wall.scale_factors {
                rows.push(run_wall(&self.wall, model, name, record, scale)?);
            }
        }
        Ok(rows)
    }
}
